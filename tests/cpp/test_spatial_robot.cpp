// Checks of nsforce/spatial_robot.hpp against independent references: forward kinematics written in
// the test with Eigen's AngleAxis, central finite differences of the pose, of J and of H, the
// Christoffel symbols of H, the kinetic energy of the links from differentiated positions and
// orientations, the potential energy, the power balance. Random chains of 6, 7 and 8 joints
// (compile-time N) and of 1 to kMaxRuntimeJoints (kRuntimeJoints), and the Panda.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "check.hpp"
#include "nsforce/spatial_robot.hpp"
#include "spatial_support.hpp"

namespace {

using nsforce::SpatialFrame;
using nsforce::SpatialJoint;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 1e-6;  // central differences in q (rad) or in time (s)

/// A robot's parameters as the test keeps them.
using Parameters = nsforce_test::SpatialParameters;

/// The library's SpatialRobot<N> behind a dynamic-size facade (compiled once per N).
struct Model {
  Parameters parameters;
  int dof = 0;
  std::string name;
  std::function<Vector3(const VectorX&)> tcp_position;
  std::function<Matrix3(const VectorX&)> tcp_rotation;
  std::function<MatrixX(const VectorX&)> jacobian;
  std::function<MatrixX(const VectorX&, const VectorX&)> jacobian_dot;
  std::function<std::vector<MatrixX>(const VectorX&)> jacobian_derivatives;
  std::function<MatrixX(const VectorX&)> mass_matrix;
  std::function<MatrixX(const VectorX&, const VectorX&)> coriolis_matrix;
  std::function<VectorX(const VectorX&, const VectorX&)> coriolis_torque;
  std::function<VectorX(const VectorX&)> gravity_torque;
  std::function<VectorX(const VectorX&, const VectorX&, const VectorX&)> forward_dynamics;
  std::function<double(const VectorX&, const VectorX&)> kinetic_energy;
  std::function<double(const VectorX&)> potential_energy;
  /// compute() in one pass: J, Jdot, H, C, C dq, g, TCP position stacked for comparison.
  std::function<std::vector<MatrixX>(const VectorX&, const VectorX&)> compute;
};

template <int N>
Model make_model(const Parameters& p, const std::string& name) {
  using Robot = nsforce::SpatialRobot<N>;
  using V = typename Robot::Vector;
  auto robot = std::make_shared<const Robot>(p.joints, p.tcp, p.gravity);
  Model m;
  m.parameters = p;
  m.dof = robot->joint_count();
  m.name = name;
  const auto v = [](const VectorX& x) { return V(x); };
  m.tcp_position = [robot, v](const VectorX& q) { return robot->tcp_position(v(q)); };
  m.tcp_rotation = [robot, v](const VectorX& q) { return robot->tcp_rotation(v(q)); };
  m.jacobian = [robot, v](const VectorX& q) { return MatrixX(robot->jacobian(v(q))); };
  m.jacobian_dot = [robot, v](const VectorX& q, const VectorX& dq) {
    return MatrixX(robot->jacobian_dot(v(q), v(dq)));
  };
  m.jacobian_derivatives = [robot, v](const VectorX& q) {
    const auto all = robot->jacobian_derivatives(v(q));
    std::vector<MatrixX> out;
    for (int k = 0; k < robot->joint_count(); ++k) {
      out.emplace_back(all[static_cast<std::size_t>(k)]);
    }
    return out;
  };
  m.mass_matrix = [robot, v](const VectorX& q) { return MatrixX(robot->mass_matrix(v(q))); };
  m.coriolis_matrix = [robot, v](const VectorX& q, const VectorX& dq) {
    return MatrixX(robot->coriolis_matrix(v(q), v(dq)));
  };
  m.coriolis_torque = [robot, v](const VectorX& q, const VectorX& dq) {
    return VectorX(robot->coriolis_torque(v(q), v(dq)));
  };
  m.gravity_torque = [robot, v](const VectorX& q) { return VectorX(robot->gravity_torque(v(q))); };
  m.forward_dynamics = [robot, v](const VectorX& q, const VectorX& dq, const VectorX& tau) {
    return VectorX(robot->forward_dynamics(v(q), v(dq), v(tau)));
  };
  m.kinetic_energy = [robot, v](const VectorX& q, const VectorX& dq) {
    return robot->kinetic_energy(v(q), v(dq));
  };
  m.potential_energy = [robot, v](const VectorX& q) { return robot->potential_energy(v(q)); };
  m.compute = [robot, v](const VectorX& q, const VectorX& dq) {
    typename Robot::Data data(robot->joint_count());
    robot->compute(v(q), v(dq), data);
    return std::vector<MatrixX>{MatrixX(data.jacobian),        MatrixX(data.jacobian_dot),
                                MatrixX(data.mass_matrix),     MatrixX(data.coriolis_matrix),
                                MatrixX(data.coriolis_torque), MatrixX(data.gravity_torque),
                                MatrixX(data.tcp_position),    MatrixX(data.tcp_rotation)};
  };
  return m;
}

// ---- Random parameters and states. --------------------------------------------------------------

using nsforce_test::uniform;
using nsforce_test::uniform_vector3;

Parameters random_parameters(std::mt19937& generator, int dof) {
  return nsforce_test::random_spatial_parameters(generator, dof);
}

VectorX random_vector(std::mt19937& generator, int size, double low, double high) {
  return nsforce_test::uniform_vector(generator, size, low, high);
}

/// The Panda's table as the brief gives it, written here again (not read from the library).
Parameters panda_parameters() {
  const double h = kPi / 2.0;
  const double table[7][18] = {
      {0, 0, 0.333, 0, 0, 0, 4.970684, 0.003875, 0.002081, -0.04762, 0.70337, 0.70661, 0.009117,
       -0.000139, 0.006772, 0.019169},
      {0, 0, 0, -h, 0, 0, 0.646926, -0.003141, -0.02872, 0.003495, 0.007962, 0.02811, 0.025995,
       -0.003925, 0.010254, 0.000704},
      {0, -0.316, 0, h, 0, 0, 3.228604, 0.027518, 0.039252, -0.066502, 0.037242, 0.036155, 0.01083,
       -0.004761, -0.011396, -0.012805},
      {0.0825, 0, 0, h, 0, 0, 3.587895, -0.05317, 0.104419, 0.027454, 0.025853, 0.019552, 0.028323,
       0.007796, -0.001332, 0.008641},
      {-0.0825, 0.384, 0, -h, 0, 0, 1.225946, -0.011953, 0.041065, -0.038437, 0.035549, 0.029474,
       0.008627, -0.002117, -0.004037, 0.000229},
      {0, 0, 0, h, 0, 0, 1.666555, 0.060149, -0.014117, -0.010517, 0.001964, 0.004354, 0.005433,
       0.000109, -0.001158, 0.000341},
      {0.088, 0, 0, h, 0, 0, 0.735522, 0.010517, -0.004252, 0.061597, 0.012516, 0.010027, 0.004815,
       -0.000428, -0.001196, -0.000741},
  };
  Parameters p;
  for (const auto& row : table) {
    SpatialJoint joint;
    joint.origin_xyz = Vector3(row[0], row[1], row[2]);
    joint.origin_rpy = Vector3(row[3], row[4], row[5]);
    joint.axis = Vector3::UnitZ();
    joint.mass = row[6];
    joint.com = Vector3(row[7], row[8], row[9]);
    joint.inertia << row[10], row[13], row[14], row[13], row[11], row[15], row[14], row[15],
        row[12];
    p.joints.push_back(joint);
  }
  p.tcp.xyz = Vector3(0.0, 0.0, 0.107);
  return p;
}

/// The models of the checks: random chains of 6, 7 and 8 joints (compile-time N), of 6 and 7 and a
/// few shorter ones (kRuntimeJoints), and the Panda under both.
const std::vector<Model>& models() {
  static const std::vector<Model> all = [] {
    std::vector<Model> out;
    std::mt19937 generator(20261218);
    for (int k = 0; k < 2; ++k) {
      out.push_back(make_model<6>(random_parameters(generator, 6), "random N=6"));
      out.push_back(make_model<7>(random_parameters(generator, 7), "random N=7"));
      out.push_back(make_model<8>(random_parameters(generator, 8), "random N=8"));
    }
    for (int dof = 1; dof <= nsforce::kMaxRuntimeJoints; ++dof) {
      out.push_back(make_model<nsforce::kRuntimeJoints>(random_parameters(generator, dof),
                                                        "random runtime " + std::to_string(dof)));
    }
    out.push_back(make_model<nsforce::kRuntimeJoints>(random_parameters(generator, 6),
                                                      "random runtime 6 (second)"));
    out.push_back(make_model<7>(panda_parameters(), "panda N=7"));
    out.push_back(make_model<nsforce::kRuntimeJoints>(panda_parameters(), "panda runtime"));
    return out;
  }();
  return all;
}

constexpr int kStatesPerModel = 4;

/// Runs `body(model, q, dq)` over every model and a few random states (fixed seeds).
template <typename Body>
void for_random_states(unsigned seed, Body&& body) {
  std::mt19937 generator(seed);
  for (const Model& model : models()) {
    for (int state = 0; state < kStatesPerModel; ++state) {
      const VectorX q = random_vector(generator, model.dof, -kPi, kPi);
      const VectorX dq = random_vector(generator, model.dof, -2.0, 2.0);
      SCOPED_CONTEXT(model.name, ", state ", state);
      body(model, q, dq);
    }
  }
}

// ---- Test-side kinematics (Eigen's AngleAxis and Isometry3d). -----------------------------------

Eigen::Isometry3d origin_transform(const Vector3& xyz, const Vector3& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(xyz);
  t.rotate(Eigen::AngleAxisd(rpy(2), Vector3::UnitZ()) *
           Eigen::AngleAxisd(rpy(1), Vector3::UnitY()) *
           Eigen::AngleAxisd(rpy(0), Vector3::UnitX()));
  return t;
}

/// The joint frames F_i (after q_i) and, last, the TCP frame.
std::vector<Eigen::Isometry3d> reference_frames(const Parameters& p, const VectorX& q) {
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  for (int i = 0; i < p.dof(); ++i) {
    const SpatialJoint& joint = p.joints[static_cast<std::size_t>(i)];
    frame = frame * origin_transform(joint.origin_xyz, joint.origin_rpy) *
            Eigen::AngleAxisd(q(i), joint.axis.normalized());
    frames.push_back(frame);
  }
  frames.push_back(frame * origin_transform(p.tcp.xyz, p.tcp.rpy));
  return frames;
}

/// The rotation vector of R (axis times angle, rad).
Vector3 rotation_log(const Matrix3& r) {
  const Eigen::AngleAxisd angle_axis(r);
  return angle_axis.angle() * angle_axis.axis();
}

/// Angular velocity (rad/s, world) of a frame R(t) from R(t + h) R(t - h)^T.
Vector3 angular_rate(const Matrix3& after, const Matrix3& before, double h) {
  return rotation_log(after * before.transpose()) / (2.0 * h);
}

/// Kinetic energy (J) from the test's frames: centre-of-mass velocities and angular velocities by
/// central differences in time along dq.
double reference_kinetic_energy(const Parameters& p, const VectorX& q, const VectorX& dq) {
  const auto after = reference_frames(p, q + kStep * dq);
  const auto before = reference_frames(p, q - kStep * dq);
  double energy = 0.0;
  for (int i = 0; i < p.dof(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    const SpatialJoint& joint = p.joints[k];
    const Vector3 velocity = (after[k] * joint.com - before[k] * joint.com) / (2.0 * kStep);
    const Vector3 omega = angular_rate(after[k].linear(), before[k].linear(), kStep);
    const Matrix3 r = reference_frames(p, q)[k].linear();
    const Matrix3 world_inertia = r * joint.inertia * r.transpose();
    energy += 0.5 * joint.mass * velocity.squaredNorm() + 0.5 * omega.dot(world_inertia * omega);
  }
  return energy;
}

double reference_potential_energy(const Parameters& p, const VectorX& q) {
  const auto frames = reference_frames(p, q);
  double energy = 0.0;
  for (int i = 0; i < p.dof(); ++i) {
    const SpatialJoint& joint = p.joints[static_cast<std::size_t>(i)];
    energy -= joint.mass * p.gravity.dot(frames[static_cast<std::size_t>(i)] * joint.com);
  }
  return energy;
}

VectorX unit(int size, int k) { return VectorX::Unit(size, k); }

/// dH/dq_k by central differences of the model's H.
std::vector<MatrixX> mass_matrix_derivatives(const Model& model, const VectorX& q, double h) {
  std::vector<MatrixX> out;
  for (int k = 0; k < model.dof; ++k) {
    out.push_back((model.mass_matrix(q + h * unit(model.dof, k)) -
                   model.mass_matrix(q - h * unit(model.dof, k))) /
                  (2.0 * h));
  }
  return out;
}

// ---- Kinematics. ------------------------------------------------------------------------------

TEST(spatial_robot, tcp_pose_matches_independent_kinematics) {
  for_random_states(1, [](const Model& model, const VectorX& q, const VectorX&) {
    const Eigen::Isometry3d tcp = reference_frames(model.parameters, q).back();
    EXPECT_EIGEN_NEAR(model.tcp_position(q), tcp.translation(), 1e-14);
    EXPECT_EIGEN_NEAR(model.tcp_rotation(q), tcp.linear(), 1e-14);
  });
}

TEST(spatial_robot, panda_flange_at_zero_is_the_known_pose) {
  // At q = 0 the Panda's flange is 0.088 m forward and 0.333 + 0.316 + 0.384 - 0.107 = 0.926 m up,
  // pointing down (x along world x, z along -z).
  for (const Model& model : models()) {
    if (model.name.rfind("panda", 0) != 0) continue;
    SCOPED_CONTEXT(model.name);
    const VectorX q = VectorX::Zero(7);
    EXPECT_EIGEN_NEAR(model.tcp_position(q), Vector3(0.088, 0.0, 0.926), 1e-15);
    EXPECT_EIGEN_NEAR(model.tcp_rotation(q), Vector3(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix(),
                      1e-15);
  }
}

TEST(spatial_robot, jacobian_matches_finite_differences_of_the_pose) {
  for_random_states(2, [](const Model& model, const VectorX& q, const VectorX&) {
    MatrixX reference(6, model.dof);
    for (int k = 0; k < model.dof; ++k) {
      const VectorX plus = q + kStep * unit(model.dof, k);
      const VectorX minus = q - kStep * unit(model.dof, k);
      reference.block(0, k, 3, 1) =
          (model.tcp_position(plus) - model.tcp_position(minus)) / (2.0 * kStep);
      reference.block(3, k, 3, 1) =
          angular_rate(model.tcp_rotation(plus), model.tcp_rotation(minus), kStep);
    }
    EXPECT_EIGEN_NEAR(model.jacobian(q), reference, 1e-8);
  });
}

TEST(spatial_robot, jacobian_dot_matches_finite_differences_along_dq) {
  for_random_states(3, [](const Model& model, const VectorX& q, const VectorX& dq) {
    const MatrixX reference =
        (model.jacobian(q + kStep * dq) - model.jacobian(q - kStep * dq)) / (2.0 * kStep);
    EXPECT_EIGEN_NEAR(model.jacobian_dot(q, dq), reference, 1e-8);
  });
}

TEST(spatial_robot, jacobian_derivatives_match_finite_differences) {
  for_random_states(4, [](const Model& model, const VectorX& q, const VectorX& dq) {
    const std::vector<MatrixX> derivatives = model.jacobian_derivatives(q);
    REQUIRE(static_cast<int>(derivatives.size()) == model.dof);
    MatrixX along = MatrixX::Zero(6, model.dof);
    for (int k = 0; k < model.dof; ++k) {
      SCOPED_CONTEXT("k = ", k);
      const MatrixX reference = (model.jacobian(q + kStep * unit(model.dof, k)) -
                                 model.jacobian(q - kStep * unit(model.dof, k))) /
                                (2.0 * kStep);
      EXPECT_EIGEN_NEAR(derivatives[static_cast<std::size_t>(k)], reference, 1e-8);
      along += derivatives[static_cast<std::size_t>(k)] * dq(k);
    }
    // Jdot = sum_k dJ/dq_k dq_k: the two functions agree with each other too.
    EXPECT_EIGEN_NEAR(model.jacobian_dot(q, dq), along, 1e-12);
  });
}

// ---- Dynamics. --------------------------------------------------------------------------------

TEST(spatial_robot, mass_matrix_is_the_kinetic_energy_of_the_links) {
  for_random_states(5, [](const Model& model, const VectorX& q, const VectorX&) {
    const int n = model.dof;
    const MatrixX h = model.mass_matrix(q);
    // H_ij by polarisation of the test's kinetic energy: T(e_i + e_j) - T(e_i) - T(e_j).
    MatrixX reference(n, n);
    for (int i = 0; i < n; ++i) {
      reference(i, i) = 2.0 * reference_kinetic_energy(model.parameters, q, unit(n, i));
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        if (i == j) continue;
        reference(i, j) = reference_kinetic_energy(model.parameters, q, unit(n, i) + unit(n, j)) -
                          0.5 * (reference(i, i) + reference(j, j));
      }
    }
    EXPECT_EIGEN_NEAR(h, reference, 1e-8);
    CHECK((h - h.transpose()).norm() == 0.0);
    const Eigen::LLT<MatrixX> factor(h);
    CHECK(factor.info() == Eigen::Success);
    CHECK(h.diagonal().minCoeff() > 0.0);
  });
}

TEST(spatial_robot, kinetic_and_potential_energy_match_the_links) {
  for_random_states(6, [](const Model& model, const VectorX& q, const VectorX& dq) {
    const double kinetic = model.kinetic_energy(q, dq);
    CHECK_NEAR(kinetic, reference_kinetic_energy(model.parameters, q, dq), 1e-8 * (1.0 + kinetic));
    CHECK_NEAR(kinetic, 0.5 * dq.dot(model.mass_matrix(q) * dq), 1e-12 * (1.0 + kinetic));
    const double potential = model.potential_energy(q);
    CHECK_NEAR(potential, reference_potential_energy(model.parameters, q),
               1e-12 * (1.0 + std::abs(potential)));
  });
}

TEST(spatial_robot, gravity_torque_is_the_gradient_of_the_potential_energy) {
  for_random_states(7, [](const Model& model, const VectorX& q, const VectorX&) {
    VectorX reference(model.dof);
    for (int k = 0; k < model.dof; ++k) {
      reference(k) =
          (reference_potential_energy(model.parameters, q + kStep * unit(model.dof, k)) -
           reference_potential_energy(model.parameters, q - kStep * unit(model.dof, k))) /
          (2.0 * kStep);
    }
    EXPECT_EIGEN_NEAR(model.gravity_torque(q), reference, 1e-8);
  });
}

TEST(spatial_robot, coriolis_matrix_is_the_christoffel_matrix_of_h) {
  for_random_states(8, [](const Model& model, const VectorX& q, const VectorX& dq) {
    const int n = model.dof;
    const std::vector<MatrixX> dh = mass_matrix_derivatives(model, q, 1e-5);
    // C_ij = sum_k 1/2 (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) dq_k.
    MatrixX reference = MatrixX::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          const auto uk = static_cast<std::size_t>(k);
          const auto uj = static_cast<std::size_t>(j);
          const auto ui = static_cast<std::size_t>(i);
          reference(i, j) += 0.5 * (dh[uk](i, j) + dh[uj](i, k) - dh[ui](j, k)) * dq(k);
        }
      }
    }
    const MatrixX c = model.coriolis_matrix(q, dq);
    EXPECT_EIGEN_NEAR(c, reference, 1e-8);
    // Hdot - 2 C is skew-symmetric, Hdot by central differences of H along dq.
    const MatrixX h_dot =
        (model.mass_matrix(q + kStep * dq) - model.mass_matrix(q - kStep * dq)) / (2.0 * kStep);
    const MatrixX n_matrix = h_dot - 2.0 * c;
    EXPECT_EIGEN_NEAR_FLOOR(n_matrix + n_matrix.transpose(), MatrixX::Zero(n, n), 1e-8,
                            1.0 + c.norm());
    // The Coriolis torque of the Newton-Euler pass is C dq.
    EXPECT_EIGEN_NEAR(model.coriolis_torque(q, dq), c * dq, 1e-12);
  });
}

TEST(spatial_robot, forward_dynamics_inverts_the_equation_of_motion) {
  std::mt19937 generator(9);
  for_random_states(9, [&](const Model& model, const VectorX& q, const VectorX& dq) {
    const VectorX tau = random_vector(generator, model.dof, -20.0, 20.0);
    const VectorX qdd = model.forward_dynamics(q, dq, tau);
    const VectorX residual =
        model.mass_matrix(q) * qdd + model.coriolis_matrix(q, dq) * dq + model.gravity_torque(q);
    EXPECT_EIGEN_NEAR(residual, tau, 1e-10);
  });
}

TEST(spatial_robot, power_balance_along_forward_dynamics) {
  // d/dt T = dq^T (tau - g) along q(t), dq(t) with qdd = forward_dynamics(q, dq, tau): the time
  // derivative of the test's own kinetic energy by central differences of the second-order
  // Taylor expansion of the motion.
  std::mt19937 generator(10);
  for_random_states(10, [&](const Model& model, const VectorX& q, const VectorX& dq) {
    const VectorX tau = random_vector(generator, model.dof, -20.0, 20.0);
    const VectorX qdd = model.forward_dynamics(q, dq, tau);
    const double h = 1e-5;
    const double after = model.kinetic_energy(q + h * dq + 0.5 * h * h * qdd, dq + h * qdd);
    const double before = model.kinetic_energy(q - h * dq + 0.5 * h * h * qdd, dq - h * qdd);
    const double power = dq.dot(tau - model.gravity_torque(q));
    CHECK_NEAR((after - before) / (2.0 * h), power,
               1e-6 * (1.0 + std::abs(power) + qdd.norm() * dq.norm()));
  });
}

TEST(spatial_robot, compute_fills_the_same_values_as_the_functions) {
  for_random_states(11, [](const Model& model, const VectorX& q, const VectorX& dq) {
    const std::vector<MatrixX> all = model.compute(q, dq);
    CHECK(all[0] == model.jacobian(q));
    CHECK(all[1] == model.jacobian_dot(q, dq));
    CHECK(all[2] == model.mass_matrix(q));
    CHECK(all[3] == model.coriolis_matrix(q, dq));
    CHECK(MatrixX(all[4]) == MatrixX(model.coriolis_torque(q, dq)));
    CHECK(MatrixX(all[5]) == MatrixX(model.gravity_torque(q)));
    CHECK(MatrixX(all[6]) == MatrixX(model.tcp_position(q)));
    CHECK(all[7] == MatrixX(model.tcp_rotation(q)));
  });
}

// ---- Construction. ------------------------------------------------------------------------------

TEST(spatial_robot, panda_matches_its_table_and_limits) {
  const auto robot = nsforce::SpatialRobot<7>::panda();
  const auto runtime = nsforce::SpatialRobot<nsforce::kRuntimeJoints>::panda();
  const Model reference = make_model<7>(panda_parameters(), "panda table");
  std::mt19937 generator(12);
  for (int state = 0; state < 5; ++state) {
    const VectorX q = random_vector(generator, 7, -kPi, kPi);
    const VectorX dq = random_vector(generator, 7, -2.0, 2.0);
    const nsforce::VectorN<7> qv(q);
    const nsforce::VectorN<7> dqv(dq);
    CHECK(MatrixX(robot.mass_matrix(qv)) == reference.mass_matrix(q));
    CHECK(MatrixX(robot.coriolis_matrix(qv, dqv)) == reference.coriolis_matrix(q, dq));
    CHECK(VectorX(robot.gravity_torque(qv)) == reference.gravity_torque(q));
    CHECK(MatrixX(robot.jacobian(qv)) == reference.jacobian(q));
    CHECK(MatrixX(runtime.mass_matrix(nsforce::VectorN<nsforce::kRuntimeJoints>(q))) ==
          reference.mass_matrix(q));
  }
  const double lower[] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double upper[] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  const double torque[] = {87, 87, 87, 87, 12, 12, 12};
  for (int i = 0; i < 7; ++i) {
    SCOPED_CONTEXT("joint ", i);
    CHECK_EQ(robot.lower_limits()(i), lower[i]);
    CHECK_EQ(robot.upper_limits()(i), upper[i]);
    CHECK_EQ(robot.torque_limits()(i), torque[i]);
    CHECK_EQ(runtime.torque_limits()(i), torque[i]);
  }
  CHECK_EQ(runtime.joint_count(), 7);
  CHECK(robot.gravity() == Vector3(0.0, 0.0, -9.81));
  CHECK_EQ(nsforce::SpatialRobot<7>::dof, 7);
}

TEST(spatial_robot, axes_are_normalised) {
  std::mt19937 generator(13);
  Parameters p = random_parameters(generator, 6);
  Parameters scaled = p;
  for (auto& joint : scaled.joints) joint.axis *= 3.5;
  const Model a = make_model<6>(p, "given");
  const Model b = make_model<6>(scaled, "scaled");
  const VectorX q = random_vector(generator, 6, -kPi, kPi);
  EXPECT_EIGEN_NEAR(a.mass_matrix(q), b.mass_matrix(q), 1e-13);  // normalisation round-off
  EXPECT_EIGEN_NEAR(a.jacobian(q), b.jacobian(q), 1e-13);
  const nsforce::SpatialRobot<6> robot(scaled.joints, scaled.tcp, scaled.gravity);
  CHECK_NEAR(robot.joints()[2].axis.norm(), 1.0, 1e-15);
}

/// `body(parameters)` must throw std::invalid_argument whose message contains every fragment.
void check_refused(const Parameters& p, const std::vector<std::string>& fragments) {
  for (const std::string& fragment : fragments) {
    SCOPED_CONTEXT("expected fragment: ", fragment);
    CHECK_THROWS_WITH(nsforce::SpatialRobot<6>(p.joints, p.tcp, p.gravity), std::invalid_argument,
                      fragment.c_str());
    CHECK_THROWS_WITH(nsforce::SpatialRobot<nsforce::kRuntimeJoints>(p.joints, p.tcp, p.gravity),
                      std::invalid_argument, fragment.c_str());
  }
}

TEST(spatial_robot, construction_rejects_each_invalid_field_and_names_it) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937 generator(14);
  const Parameters good = random_parameters(generator, 6);
  CHECK_NOTHROW(nsforce::SpatialRobot<6>(good.joints, good.tcp, good.gravity));
  const auto edit = [&](auto&& change) {
    Parameters p = good;
    change(p.joints[2]);
    return p;
  };
  check_refused(edit([&](SpatialJoint& j) { j.mass = -1.0; }),
                {"joints[2].mass must be positive and finite, got -1"});
  check_refused(edit([&](SpatialJoint& j) { j.mass = 0.0; }), {"joints[2].mass", "got 0"});
  check_refused(edit([&](SpatialJoint& j) { j.mass = nan; }), {"joints[2].mass", "got nan"});
  check_refused(edit([&](SpatialJoint& j) { j.mass = inf; }), {"joints[2].mass", "got inf"});
  check_refused(edit([&](SpatialJoint& j) { j.axis.setZero(); }),
                {"joints[2].axis must be non-zero"});
  check_refused(edit([&](SpatialJoint& j) { j.axis(1) = nan; }),
                {"joints[2].axis[1] must be finite, got nan"});
  check_refused(edit([&](SpatialJoint& j) { j.origin_xyz(0) = inf; }),
                {"joints[2].origin_xyz[0] must be finite, got inf"});
  check_refused(edit([&](SpatialJoint& j) { j.origin_rpy(2) = nan; }),
                {"joints[2].origin_rpy[2] must be finite, got nan"});
  check_refused(edit([&](SpatialJoint& j) { j.com(2) = -inf; }),
                {"joints[2].com[2] must be finite, got -inf"});
  check_refused(edit([&](SpatialJoint& j) { j.inertia(1, 2) = nan; }),
                {"joints[2].inertia", "finite", "got nan"});
  check_refused(edit([&](SpatialJoint& j) { j.inertia(0, 1) += 1e-3; }),
                {"joints[2].inertia must be symmetric"});
  check_refused(edit([&](SpatialJoint& j) { j.inertia = Vector3(0.1, 0.1, -0.01).asDiagonal(); }),
                {"joints[2].inertia must be positive definite"});
  check_refused(edit([&](SpatialJoint& j) { j.inertia = Vector3(0.1, 0.02, 0.3).asDiagonal(); }),
                {"joints[2].inertia must be within the triangle inequality"});
  check_refused(edit([&](SpatialJoint& j) { j.lower_limit = nan; }),
                {"joints[2].lower_limit", "got nan"});
  check_refused(edit([&](SpatialJoint& j) {
                  j.lower_limit = 1.0;
                  j.upper_limit = 0.5;
                }),
                {"joints[2].upper_limit must be at least lower_limit (1), got 0.5"});
  check_refused(edit([&](SpatialJoint& j) { j.torque_limit = 0.0; }),
                {"joints[2].torque_limit must be positive, got 0"});
  Parameters bad_tcp = good;
  bad_tcp.tcp.xyz(1) = nan;
  check_refused(bad_tcp, {"tcp.xyz[1] must be finite, got nan"});
  Parameters bad_gravity = good;
  bad_gravity.gravity(2) = inf;
  check_refused(bad_gravity, {"gravity[2] must be finite, got inf"});
  // The triangle inequality holds with equality (a thin rod's moments (a, a, 0) are refused as not
  // positive definite; (a, b, a + b), a flat plate, is accepted).
  Parameters plate = good;
  plate.joints[2].inertia = Vector3(0.01, 0.02, 0.03).asDiagonal();
  CHECK_NOTHROW(nsforce::SpatialRobot<6>(plate.joints, plate.tcp, plate.gravity));
  // Joint counts.
  Parameters five = good;
  five.joints.pop_back();
  CHECK_THROWS_WITH(nsforce::SpatialRobot<6>(five.joints, five.tcp, five.gravity),
                    std::invalid_argument, "joints must have 6 entries (one per joint), got 5");
  Parameters many = random_parameters(generator, nsforce::kMaxRuntimeJoints + 1);
  CHECK_THROWS_WITH(
      nsforce::SpatialRobot<nsforce::kRuntimeJoints>(many.joints, many.tcp, many.gravity),
      std::invalid_argument, "joints must have 1 to 7 entries (one per joint), got 8");
  CHECK_THROWS_WITH(nsforce::SpatialRobot<nsforce::kRuntimeJoints>({}, good.tcp, good.gravity),
                    std::invalid_argument, "got 0");
}

}  // namespace
