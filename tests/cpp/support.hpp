// Shared helpers of the nsforce C++ checks:
// - random arm parameters and states from a fixed-seed std::mt19937;
// - `Arm`, the library's fixed-size PlanarRobot<N> API behind a dynamic-size facade: the checks are
//   written once as ordinary functions of Eigen::MatrixXd / VectorXd, and only the facade is
//   compiled per N (Eigen's fixed-size code is expensive to compile: seconds per N and class);
// - kinematics written independently of the library (docs/method.md#conventions);
// - central finite differences.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "nsforce/planar_robot.hpp"

namespace nsforce_test {

inline constexpr double kPi = 3.14159265358979323846;

using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Vector2 = Eigen::Vector2d;

/// Calls `body(std::integral_constant<int, N>{})` for every N of the pack, in order.
template <int... Ns, typename Body>
void for_each_dof(Body&& body) {
  (body(std::integral_constant<int, Ns>{}), ...);
}

/// "(a, b, c)" with 17 significant digits, for failure contexts.
inline std::string text(const VectorX& values) {
  std::ostringstream out;
  out.precision(17);
  out << '(';
  for (Eigen::Index i = 0; i < values.size(); ++i) out << (i > 0 ? ", " : "") << values(i);
  out << ')';
  return out.str();
}

// ---- Random parameters and states. --------------------------------------------------------------

inline double uniform(std::mt19937& generator, double low, double high) {
  return std::uniform_real_distribution<double>(low, high)(generator);
}

inline VectorX uniform_vector(std::mt19937& generator, int size, double low, double high) {
  VectorX values(size);
  for (int i = 0; i < size; ++i) values(i) = uniform(generator, low, high);
  return values;
}

/// Random joint angles in [-pi, pi] (rad).
inline VectorX random_angles(std::mt19937& generator, int dof) {
  return uniform_vector(generator, dof, -kPi, kPi);
}

/// Random joint velocities in [-5, 5] (rad/s).
inline VectorX random_rates(std::mt19937& generator, int dof) {
  return uniform_vector(generator, dof, -5.0, 5.0);
}

/// The parameters of an arm, as the checks know them (never read back from the robot).
struct ArmParameters {
  VectorX lengths;
  VectorX masses;
  VectorX com_distances;
  VectorX inertias;
  Vector2 gravity = Vector2::Zero();
  int dof() const { return static_cast<int>(lengths.size()); }
};

/// Random parameters: l in [0.1, 1] m, m in [0.1, 5] kg, lc in [0.05 l, l], I in
/// [0.01 m l^2 / 12, m l^2 / 3] kg m^2; gravity of 9.81 m/s^2 in a random in-plane direction (or
/// none).
inline ArmParameters random_parameters(std::mt19937& generator, int dof, bool with_gravity) {
  ArmParameters p{VectorX(dof), VectorX(dof), VectorX(dof), VectorX(dof), Vector2::Zero()};
  for (int i = 0; i < dof; ++i) {
    p.lengths(i) = uniform(generator, 0.1, 1.0);
    p.masses(i) = uniform(generator, 0.1, 5.0);
    p.com_distances(i) = uniform(generator, 0.05 * p.lengths(i), p.lengths(i));
    const double rod = p.masses(i) * p.lengths(i) * p.lengths(i);
    p.inertias(i) = uniform(generator, 0.01 * rod / 12.0, rod / 3.0);
  }
  if (with_gravity) {
    const double direction = uniform(generator, -kPi, kPi);
    p.gravity << 9.81 * std::cos(direction), 9.81 * std::sin(direction);
  }
  return p;
}

// ---- The library behind a dynamic-size facade. --------------------------------------------------

/// What PlanarRobot<N>::compute() writes into RobotData<N>, as dynamic-size copies.
struct RobotState {
  VectorX absolute_angles;
  VectorX absolute_rates;
  Vector2 tcp_position;
  MatrixX jacobian;
  MatrixX jacobian_dot;
  MatrixX mass_matrix;
  MatrixX coriolis_matrix;
  VectorX gravity_torque;
};

/// One PlanarRobot<N>, every public per-state function wrapped (arguments converted to the fixed
/// sizes, results copied out). `dof` is N.
struct Arm {
  int dof = 0;
  ArmParameters parameters;
  std::function<ArmParameters()> accessors;  // lengths(), masses(), ... read back
  std::function<Vector2(const VectorX& q)> tcp_position;
  std::function<MatrixX(const VectorX& q)> joint_positions;  // (N + 1) x 2
  std::function<MatrixX(const VectorX& q)> jacobian;
  std::function<MatrixX(const VectorX& q, const VectorX& dq)> jacobian_dot;
  std::function<MatrixX(const VectorX& q, int link, double distance)> point_jacobian;
  std::function<MatrixX(const VectorX& q, int k)> jacobian_derivative;
  std::function<std::vector<MatrixX>(const VectorX& q)> jacobian_derivatives;
  std::function<MatrixX(const VectorX& q)> mass_matrix;
  std::function<MatrixX(const VectorX& q, const VectorX& dq)> coriolis_matrix;
  std::function<VectorX(const VectorX& q)> gravity_torque;
  std::function<VectorX(const VectorX& q, const VectorX& dq, const VectorX& tau)> forward_dynamics;
  /// forward_dynamics(data, tau) after compute(q, dq, data).
  std::function<VectorX(const VectorX& q, const VectorX& dq, const VectorX& tau)>
      forward_dynamics_from_data;
  std::function<double(const VectorX& q, const VectorX& dq)> kinetic_energy;
  std::function<double(const VectorX& q)> potential_energy;
  std::function<RobotState(const VectorX& q, const VectorX& dq)> compute;
};

template <int N>
nsforce::PlanarRobot<N> make_robot(const ArmParameters& p) {
  using V = nsforce::VectorN<N>;
  return nsforce::PlanarRobot<N>(V(p.lengths), V(p.masses), V(p.com_distances), V(p.inertias),
                                 p.gravity);
}

/// Builds the facade of PlanarRobot<N>(p) (throws as the constructor does).
template <int N>
Arm make_arm(const ArmParameters& p) {
  using V = nsforce::VectorN<N>;
  const auto robot = std::make_shared<const nsforce::PlanarRobot<N>>(make_robot<N>(p));
  Arm arm;
  arm.dof = robot->joint_count();
  arm.parameters = p;
  arm.accessors = [robot] {
    return ArmParameters{robot->lengths(), robot->masses(), robot->com_distances(),
                         robot->inertias(), robot->gravity()};
  };
  arm.tcp_position = [robot](const VectorX& q) -> Vector2 { return robot->tcp_position(V(q)); };
  arm.joint_positions = [robot](const VectorX& q) -> MatrixX {
    return robot->joint_positions(V(q));
  };
  arm.jacobian = [robot](const VectorX& q) -> MatrixX { return robot->jacobian(V(q)); };
  arm.jacobian_dot = [robot](const VectorX& q, const VectorX& dq) -> MatrixX {
    return robot->jacobian_dot(V(q), V(dq));
  };
  arm.point_jacobian = [robot](const VectorX& q, int link, double distance) -> MatrixX {
    return robot->point_jacobian(V(q), link, distance);
  };
  arm.jacobian_derivative = [robot](const VectorX& q, int k) -> MatrixX {
    return robot->jacobian_derivative(V(q), k);
  };
  arm.jacobian_derivatives = [robot](const VectorX& q) {
    const auto all = robot->jacobian_derivatives(V(q));
    return std::vector<MatrixX>(all.begin(), all.end());
  };
  arm.mass_matrix = [robot](const VectorX& q) -> MatrixX { return robot->mass_matrix(V(q)); };
  arm.coriolis_matrix = [robot](const VectorX& q, const VectorX& dq) -> MatrixX {
    return robot->coriolis_matrix(V(q), V(dq));
  };
  arm.gravity_torque = [robot](const VectorX& q) -> VectorX { return robot->gravity_torque(V(q)); };
  arm.forward_dynamics = [robot](const VectorX& q, const VectorX& dq,
                                 const VectorX& tau) -> VectorX {
    return robot->forward_dynamics(V(q), V(dq), V(tau));
  };
  arm.forward_dynamics_from_data = [robot](const VectorX& q, const VectorX& dq,
                                           const VectorX& tau) -> VectorX {
    nsforce::RobotData<N> data;
    robot->compute(V(q), V(dq), data);
    return robot->forward_dynamics(data, V(tau));
  };
  arm.kinetic_energy = [robot](const VectorX& q, const VectorX& dq) {
    return robot->kinetic_energy(V(q), V(dq));
  };
  arm.potential_energy = [robot](const VectorX& q) { return robot->potential_energy(V(q)); };
  arm.compute = [robot](const VectorX& q, const VectorX& dq) {
    nsforce::RobotData<N> data;
    const nsforce::RobotData<N>& filled = robot->compute(V(q), V(dq), data);
    return RobotState{filled.absolute_angles, filled.absolute_rates, filled.tcp_position,
                      filled.jacobian,        filled.jacobian_dot,   filled.mass_matrix,
                      filled.coriolis_matrix, filled.gravity_torque};
  };
  return arm;
}

// ---- Independent kinematics (written from docs/method.md#conventions, not from the library).
// ------------

/// Position (m) of the material point at signed distance `distance` along link `link` (0-based):
/// the sum over the links before it of l_a u_a, plus distance * u_link, u_a = (cos th_a, sin th_a).
inline Vector2 point_position(const VectorX& lengths, const VectorX& q, int link, double distance) {
  Vector2 position = Vector2::Zero();
  double angle = 0.0;
  for (int a = 0; a <= link; ++a) {
    angle += q(a);
    const double reach = (a < link) ? lengths(a) : distance;
    position += reach * Vector2(std::cos(angle), std::sin(angle));
  }
  return position;
}

/// Centre of mass of link i (m).
inline Vector2 com_position(const ArmParameters& p, const VectorX& q, int link) {
  return point_position(p.lengths, q, link, p.com_distances(link));
}

// ---- Small dense linear algebra written in the test. --------------------------------------------
// Independent of the library's Cholesky, and cheap to compile (Eigen's dynamic-size decompositions
// cost seconds of compile time each).

/// Inverse by Gauss-Jordan elimination with partial pivoting; throws on a singular matrix.
inline MatrixX inverse(const MatrixX& matrix) {
  const Eigen::Index n = matrix.rows();
  MatrixX left = matrix;
  MatrixX right = MatrixX::Identity(n, n);
  for (Eigen::Index column = 0; column < n; ++column) {
    Eigen::Index pivot = column;
    for (Eigen::Index row = column + 1; row < n; ++row) {
      if (std::abs(left(row, column)) > std::abs(left(pivot, column))) pivot = row;
    }
    if (!(std::abs(left(pivot, column)) > 0.0)) {
      throw std::runtime_error("inverse: singular matrix");
    }
    left.row(column).swap(left.row(pivot));
    right.row(column).swap(right.row(pivot));
    const double scale = 1.0 / left(column, column);
    left.row(column) *= scale;
    right.row(column) *= scale;
    for (Eigen::Index row = 0; row < n; ++row) {
      if (row == column) continue;
      const double factor = left(row, column);
      left.row(row) -= factor * left.row(column);
      right.row(row) -= factor * right.row(column);
    }
  }
  return right;
}

/// Eigenvalues of a symmetric matrix, ascending, by cyclic Jacobi rotations.
inline VectorX symmetric_eigenvalues(const MatrixX& matrix) {
  MatrixX a = 0.5 * (matrix + matrix.transpose());
  const Eigen::Index n = a.rows();
  for (int sweep = 0; sweep < 100; ++sweep) {
    double off = 0.0;
    for (Eigen::Index p = 0; p < n; ++p) {
      for (Eigen::Index q = p + 1; q < n; ++q) off += a(p, q) * a(p, q);
    }
    if (off <= 1e-34 * a.squaredNorm()) break;
    for (Eigen::Index p = 0; p < n; ++p) {
      for (Eigen::Index q = p + 1; q < n; ++q) {
        if (a(p, q) == 0.0) continue;
        // Rotation in the (p, q) plane that zeroes a(p, q).
        const double theta = (a(q, q) - a(p, p)) / (2.0 * a(p, q));
        const double t =
            (theta >= 0.0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0);
        const double s = t * c;
        for (Eigen::Index k = 0; k < n; ++k) {
          const double akp = a(k, p);
          const double akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (Eigen::Index k = 0; k < n; ++k) {
          const double apk = a(p, k);
          const double aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
      }
    }
  }
  VectorX values = a.diagonal();
  std::sort(values.data(), values.data() + values.size());
  return values;
}

// ---- Central differences. ----------------------------------------------------------------------

using MatrixFunction = std::function<MatrixX(const VectorX&)>;

/// (f(x + h v) - f(x - h v)) / (2 h): the derivative of f along v (or in time along x + t v).
inline MatrixX directional_difference(const MatrixFunction& f, const VectorX& x,
                                      const VectorX& direction, double step) {
  return (f(x + step * direction) - f(x - step * direction)) / (2.0 * step);
}

/// Jacobian (size of f) x (size of x) of a vector-valued f by central differences.
inline MatrixX difference_jacobian(const MatrixFunction& f, const VectorX& x, double step) {
  MatrixX jacobian;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const MatrixX column = directional_difference(f, x, VectorX::Unit(x.size(), j), step);
    if (j == 0) jacobian.resize(column.rows(), x.size());
    jacobian.col(j) = column.col(0);
  }
  return jacobian;
}

/// Gradient of a scalar f by central differences.
inline VectorX difference_gradient(const std::function<double(const VectorX&)>& f, const VectorX& x,
                                   double step) {
  VectorX gradient(x.size());
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const VectorX unit = VectorX::Unit(x.size(), j);
    gradient(j) = (f(x + step * unit) - f(x - step * unit)) / (2.0 * step);
  }
  return gradient;
}

}  // namespace nsforce_test
