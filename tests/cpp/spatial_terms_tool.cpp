// spatial_terms_tool: the model terms of nsforce::SpatialRobot<8> at given states, printed for a
// reference to compare with. The Python binding holds at most kMaxRuntimeJoints (7) joints, so
// tests/python/test_cpp_checks.py checks the 8-joint chains against Pinocchio through this program:
// it writes a random chain as a URDF file for Pinocchio and as this program's input, runs it and
// compares every term. Built with the checks (same strict flags), but not a check itself (no
// test_ prefix, not registered with CTest).
//
// Usage: spatial_terms_tool <input file>
//
// Input: whitespace-separated numbers (line breaks anywhere), SI units, angles in rad:
//   n                                 the joint count (this program models exactly 8 joints)
//   n rows, one per joint, as nsforce::SpatialJoint holds them:
//     origin_xyz (3, m)  origin_rpy (3, rad)  axis (3)  mass (1, kg)  com (3, m)
//     inertia (6, kg m^2: ixx iyy izz ixy ixz iyz, about the centre of mass, joint frame axes)
//   tcp_xyz (3, m)  tcp_rpy (3, rad)      the TCP frame on the last link (nsforce::SpatialFrame)
//   gravity (3, m/s^2)
//   s                                 the state count
//   s rows:  q (n, rad)  dq (n, rad/s)  tau (n, N m)
// Nothing may follow the last state.
//
// Output (stdout), per state k = 0 .. s-1: a line `state k`, then one line per term,
//   <name> <rows> <cols> <entries, row-major, %.17g>
// with the names tcp_position (3 x 1, m), tcp_rotation (3 x 3), mass_matrix H (n x n),
// coriolis_matrix C (n x n, the Christoffel matrix), coriolis_torque C dq (n x 1, N m),
// gravity_torque g (n x 1, N m), jacobian J (6 x n, rows v then omega along the world axes at the
// TCP origin: Pinocchio's LOCAL_WORLD_ALIGNED), jacobian_dot (6 x n), forward_dynamics qdd
// (n x 1, rad/s^2) and kinetic_energy (1 x 1, J); finally a line `end s`.
//
// A file that cannot be read, a malformed number, too few or too many numbers, or a table the
// constructor refuses (e.g. another joint count) is reported on stderr with exit code 2; a wrong
// command line with exit code 1.
#include <Eigen/Core>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nsforce/spatial_robot.hpp"

namespace {

constexpr int kJoints = 8;
using Robot = nsforce::SpatialRobot<kJoints>;

/// The input's numbers, read one at a time; every failure names what was being read.
class NumberReader {
 public:
  explicit NumberReader(std::istream& input) : input_(input) {}

  double number(const std::string& what) {
    std::string token;
    if (!(input_ >> token)) {
      throw std::runtime_error("the file ends before " + what);
    }
    std::istringstream parse(token);
    double value = 0.0;
    if (!(parse >> value) || !parse.eof()) {
      throw std::runtime_error("'" + token + "' is not a number (" + what + ")");
    }
    return value;
  }

  int count(const std::string& what) {
    const double value = number(what);
    if (!(value >= 0.0 && value <= 1e6) || value != static_cast<double>(static_cast<int>(value))) {
      throw std::runtime_error(what + " must be a whole number from 0 to 1e6");
    }
    return static_cast<int>(value);
  }

  Eigen::Vector3d vector3(const std::string& what) {
    Eigen::Vector3d values;
    for (int k = 0; k < 3; ++k) values(k) = number(what + "[" + std::to_string(k) + "]");
    return values;
  }

  Robot::Vector joint_vector(const std::string& what) {
    Robot::Vector values;
    for (int k = 0; k < kJoints; ++k) values(k) = number(what + "[" + std::to_string(k) + "]");
    return values;
  }

  void require_end() {
    std::string token;
    if (input_ >> token) {
      throw std::runtime_error("unexpected '" + token + "' after the last state");
    }
  }

 private:
  std::istream& input_;
};

nsforce::SpatialJoint read_joint(NumberReader& reader, int index) {
  const std::string name = "joints[" + std::to_string(index) + "].";
  nsforce::SpatialJoint joint;
  joint.origin_xyz = reader.vector3(name + "origin_xyz");
  joint.origin_rpy = reader.vector3(name + "origin_rpy");
  joint.axis = reader.vector3(name + "axis");
  joint.mass = reader.number(name + "mass");
  joint.com = reader.vector3(name + "com");
  const double ixx = reader.number(name + "ixx");
  const double iyy = reader.number(name + "iyy");
  const double izz = reader.number(name + "izz");
  const double ixy = reader.number(name + "ixy");
  const double ixz = reader.number(name + "ixz");
  const double iyz = reader.number(name + "iyz");
  joint.inertia << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return joint;
}

/// One term: `<name> <rows> <cols> <entries row-major>`, every entry at full precision.
template <typename Derived>
void print_term(const char* name, const Eigen::MatrixBase<Derived>& term) {
  std::printf("%s %d %d", name, static_cast<int>(term.rows()), static_cast<int>(term.cols()));
  for (Eigen::Index row = 0; row < term.rows(); ++row) {
    for (Eigen::Index col = 0; col < term.cols(); ++col) std::printf(" %.17g", term(row, col));
  }
  std::printf("\n");
}

int run(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot open the file");
  NumberReader reader(file);
  const int joint_count = reader.count("the joint count");
  std::vector<nsforce::SpatialJoint> joints;
  for (int i = 0; i < joint_count; ++i) joints.push_back(read_joint(reader, i));
  nsforce::SpatialFrame tcp;
  tcp.xyz = reader.vector3("tcp_xyz");
  tcp.rpy = reader.vector3("tcp_rpy");
  const Eigen::Vector3d gravity = reader.vector3("gravity");
  const Robot robot(joints, tcp, gravity);  // throws std::invalid_argument on a refused table

  struct State {
    Robot::Vector q, dq, tau;  // (rad), (rad/s), (N m)
  };
  const int state_count = reader.count("the state count");
  std::vector<State> states;
  for (int state = 0; state < state_count; ++state) {
    const std::string name = "state " + std::to_string(state) + ": ";
    State read;
    read.q = reader.joint_vector(name + "q");
    read.dq = reader.joint_vector(name + "dq");
    read.tau = reader.joint_vector(name + "tau");
    states.push_back(read);
  }
  reader.require_end();  // the whole file is read before anything is printed

  for (int state = 0; state < state_count; ++state) {
    const auto& [q, dq, tau] = states[static_cast<std::size_t>(state)];
    std::printf("state %d\n", state);
    print_term("tcp_position", robot.tcp_position(q));
    print_term("tcp_rotation", robot.tcp_rotation(q));
    print_term("mass_matrix", robot.mass_matrix(q));
    print_term("coriolis_matrix", robot.coriolis_matrix(q, dq));
    print_term("coriolis_torque", robot.coriolis_torque(q, dq));
    print_term("gravity_torque", robot.gravity_torque(q));
    print_term("jacobian", robot.jacobian(q));
    print_term("jacobian_dot", robot.jacobian_dot(q, dq));
    print_term("forward_dynamics", robot.forward_dynamics(q, dq, tau));
    print_term("kinetic_energy", Eigen::Matrix<double, 1, 1>(robot.kinetic_energy(q, dq)));
  }
  std::printf("end %d\n", state_count);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: spatial_terms_tool <input file> (format: see its source)\n");
    return 1;
  }
  const std::string path = argv[1];
  try {
    return run(path);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "spatial_terms_tool: %s: %s\n", path.c_str(), error.what());
    return 2;
  }
}
