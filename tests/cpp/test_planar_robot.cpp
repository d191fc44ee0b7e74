// Checks of nsforce/planar_robot.hpp against independent references: kinematics written in the
// test, central finite differences, the kinetic energy of the links, the potential energy.
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/planar_robot.hpp"
#include "support.hpp"

namespace {

using nsforce_test::Arm;
using nsforce_test::ArmParameters;
using nsforce_test::MatrixX;
using nsforce_test::text;
using nsforce_test::Vector2;
using nsforce_test::VectorX;

constexpr int kArmsPerDof = 4;    // random parameter sets per N
constexpr int kStatesPerArm = 3;  // random (q, dq) per parameter set
constexpr double kStep = 1e-6;    // central differences in q (rad) or in time (s)

/// The arms of N = 3, 4, 6 with random parameters (fixed seed).
std::vector<Arm> random_arms(unsigned seed, bool with_gravity) {
  std::vector<Arm> arms;
  nsforce_test::for_each_dof<3, 4, 6>([&](auto dof) {
    constexpr int N = decltype(dof)::value;
    std::mt19937 generator(seed + static_cast<unsigned>(N));
    for (int k = 0; k < kArmsPerDof; ++k) {
      arms.push_back(
          nsforce_test::make_arm<N>(nsforce_test::random_parameters(generator, N, with_gravity)));
    }
  });
  return arms;
}

/// Runs `body(arm, q, dq)` over random arms and states (fixed seeds).
using StateCheck = std::function<void(const Arm&, const VectorX&, const VectorX&)>;

void for_random_states(unsigned seed, bool with_gravity, const StateCheck& body) {
  std::mt19937 generator(seed);
  int arm_index = 0;
  for (const Arm& arm : random_arms(seed, with_gravity)) {
    for (int state = 0; state < kStatesPerArm; ++state) {
      const VectorX q = nsforce_test::random_angles(generator, arm.dof);
      const VectorX dq = nsforce_test::random_rates(generator, arm.dof);
      SCOPED_CONTEXT("N = ", arm.dof, ", arm ", arm_index, ", state ", state, ", q = ", text(q),
                     ", dq = ", text(dq));
      body(arm, q, dq);
    }
    ++arm_index;
  }
}

/// Angular velocity of link i: thd_i = dq_0 + ... + dq_i.
double link_rate(const VectorX& dq, int link) { return dq.head(link + 1).sum(); }

/// Test-side kinetic energy (J): sum_i 1/2 m_i |v_ci|^2 + 1/2 I_i thd_i^2, with the centre-of-mass
/// velocities v_ci from central differences in time of the test's own centre-of-mass positions.
double reference_kinetic_energy(const ArmParameters& p, const VectorX& q, const VectorX& dq) {
  double energy = 0.0;
  for (int i = 0; i < p.dof(); ++i) {
    const auto com = [&](const VectorX& angles) -> MatrixX {
      return nsforce_test::com_position(p, angles, i);
    };
    const Vector2 velocity = nsforce_test::directional_difference(com, q, dq, kStep);
    energy += 0.5 * p.masses(i) * velocity.squaredNorm() +
              0.5 * p.inertias(i) * link_rate(dq, i) * link_rate(dq, i);
  }
  return energy;
}

/// Test-side potential energy (J): -sum_i m_i g_vec . p_ci.
double reference_potential_energy(const ArmParameters& p, const VectorX& q) {
  double energy = 0.0;
  for (int i = 0; i < p.dof(); ++i) {
    energy -= p.masses(i) * p.gravity.dot(nsforce_test::com_position(p, q, i));
  }
  return energy;
}

// ---- Construction. ------------------------------------------------------------------------------

template <int N>
void check_invalid_parameters() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ArmParameters good{VectorX::Constant(N, 0.3), VectorX::Constant(N, 1.0),
                     VectorX::Constant(N, 0.15), VectorX::Constant(N, 0.01), Vector2(0.0, -9.81)};
  struct Bad {
    double value;
    const char* shown;  // what the message must show
  };
  const std::vector<Bad> not_positive = {
      {0.0, "got 0"}, {-1.0, "got -1"}, {nan, "got nan"}, {inf, "got inf"}};
  const std::vector<Bad> not_finite = {{nan, "got nan"}, {inf, "got inf"}, {-inf, "got -inf"}};
  struct Field {
    const char* name;
    VectorX ArmParameters::* member;
    const std::vector<Bad>* bad;  // com_distances may be any finite value
  };
  const Field fields[] = {{"lengths", &ArmParameters::lengths, &not_positive},
                          {"masses", &ArmParameters::masses, &not_positive},
                          {"com_distances", &ArmParameters::com_distances, &not_finite},
                          {"inertias", &ArmParameters::inertias, &not_positive}};
  CHECK_NOTHROW(nsforce_test::make_robot<N>(good));
  for (const Field& field : fields) {
    for (int i = 0; i < N; ++i) {
      for (const Bad& bad : *field.bad) {
        SCOPED_CONTEXT("N = ", N, ", ", field.name, "[", i, "] = ", bad.value);
        ArmParameters p = good;
        (p.*field.member)(i) = bad.value;
        const std::string name = std::string(field.name) + "[" + std::to_string(i) + "]";
        CHECK_THROWS_WITH(nsforce_test::make_robot<N>(p), std::invalid_argument, name.c_str());
        CHECK_THROWS_WITH(nsforce_test::make_robot<N>(p), std::invalid_argument, bad.shown);
      }
    }
  }
  for (int k = 0; k < 2; ++k) {
    for (const Bad& bad : not_finite) {
      SCOPED_CONTEXT("N = ", N, ", gravity[", k, "] = ", bad.value);
      ArmParameters p = good;
      p.gravity(k) = bad.value;
      const std::string name = "gravity[" + std::to_string(k) + "]";
      CHECK_THROWS_WITH(nsforce_test::make_robot<N>(p), std::invalid_argument, name.c_str());
      CHECK_THROWS_WITH(nsforce_test::make_robot<N>(p), std::invalid_argument, bad.shown);
    }
  }
  // The centre of mass may lie anywhere on the line of the link (signed, beyond either end).
  for (const double distance : {0.0, -0.2, 0.3, 0.9}) {
    SCOPED_CONTEXT("N = ", N, ", com distance ", distance);
    ArmParameters p = good;
    p.com_distances.setConstant(distance);
    CHECK_NOTHROW(nsforce_test::make_robot<N>(p));
  }
}

TEST(planar_robot, construction_rejects_each_invalid_field_and_names_it) {
  check_invalid_parameters<3>();
  check_invalid_parameters<4>();
  check_invalid_parameters<6>();
}

TEST(planar_robot, accessors_return_the_given_parameters) {
  for (const Arm& arm : random_arms(1, true)) {
    SCOPED_CONTEXT("N = ", arm.dof);
    const ArmParameters read = arm.accessors();
    CHECK(read.lengths == arm.parameters.lengths);
    CHECK(read.masses == arm.parameters.masses);
    CHECK(read.com_distances == arm.parameters.com_distances);
    CHECK(read.inertias == arm.parameters.inertias);
    CHECK(read.gravity == arm.parameters.gravity);
  }
  CHECK_EQ(nsforce::PlanarRobot<3>::dof, 3);
  CHECK_EQ(nsforce::PlanarRobot<6>::dof, 6);
}

TEST(planar_robot, paper_parameters) {
  const auto robot = nsforce::PlanarRobot<4>::paper();
  const double masses[] = {1.0, 0.8, 0.6, 0.5};
  for (int i = 0; i < 4; ++i) {
    SCOPED_CONTEXT("link ", i);
    CHECK_EQ(robot.lengths()(i), 0.25);
    CHECK_EQ(robot.masses()(i), masses[i]);
    CHECK_NEAR(robot.com_distances()(i), 0.125, 1e-16);
    CHECK_NEAR(robot.inertias()(i), masses[i] * 0.25 * 0.25 / 12.0, 1e-17);
  }
  CHECK(robot.gravity().isZero(0.0));
  CHECK_EQ(robot.gravity_torque(nsforce::VectorN<4>(0.3, -0.2, 1.0, 0.5)).norm(), 0.0);
  CHECK_EQ(robot.potential_energy(nsforce::VectorN<4>(0.3, -0.2, 1.0, 0.5)), 0.0);
}

TEST(planar_robot, uniform_rods_defaults) {
  std::mt19937 generator(5);
  const nsforce::VectorN<5> l(nsforce_test::uniform_vector(generator, 5, 0.1, 1.0));
  const nsforce::VectorN<5> m(nsforce_test::uniform_vector(generator, 5, 0.1, 5.0));
  const auto robot = nsforce::PlanarRobot<5>::uniform_rods(l, m, Vector2(0.0, -9.81));
  for (int i = 0; i < 5; ++i) {
    SCOPED_CONTEXT("link ", i);
    CHECK_EQ(robot.lengths()(i), l(i));
    CHECK_EQ(robot.masses()(i), m(i));
    CHECK_NEAR(robot.com_distances()(i), 0.5 * l(i), 1e-15);
    CHECK_NEAR(robot.inertias()(i), m(i) * l(i) * l(i) / 12.0, 1e-15 * m(i));
  }
  CHECK_EQ(robot.gravity()(1), -9.81);
}

// ---- Kinematics. ------------------------------------------------------------------------------

TEST(planar_robot, positions_match_independent_kinematics) {
  for_random_states(100, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const ArmParameters& p = arm.parameters;
    const int n = arm.dof;
    const Vector2 tcp = nsforce_test::point_position(p.lengths, q, n - 1, p.lengths(n - 1));
    EXPECT_EIGEN_NEAR(arm.tcp_position(q), tcp, 1e-14);
    const MatrixX joints = arm.joint_positions(q);
    REQUIRE(joints.rows() == n + 1);
    CHECK(joints.row(0).isZero(0.0));
    for (int a = 0; a < n; ++a) {
      const Vector2 joint = nsforce_test::point_position(p.lengths, q, a, p.lengths(a));
      EXPECT_EIGEN_NEAR(joints.row(a + 1).transpose(), joint, 1e-14);
    }
    const auto state = arm.compute(q, dq);
    EXPECT_EIGEN_NEAR(state.tcp_position, tcp, 1e-14);
    for (int a = 0; a < n; ++a) {
      CHECK_NEAR(state.absolute_angles(a), q.head(a + 1).sum(), 1e-14);
      CHECK_NEAR(state.absolute_rates(a), link_rate(dq, a), 1e-13);
    }
  });
}

TEST(planar_robot, jacobian_matches_central_differences_of_tcp_position) {
  for_random_states(200, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const auto tcp = [&](const VectorX& angles) -> MatrixX { return arm.tcp_position(angles); };
    const MatrixX expected = nsforce_test::difference_jacobian(tcp, q, kStep);
    const double reach = arm.parameters.lengths.sum();
    EXPECT_EIGEN_NEAR_FLOOR(arm.jacobian(q), expected, 1e-8, reach);
    EXPECT_EIGEN_NEAR_FLOOR(arm.compute(q, dq).jacobian, expected, 1e-8, reach);
  });
}

TEST(planar_robot, point_jacobian_matches_central_differences) {
  std::mt19937 generator(7);
  for_random_states(300, false, [&](const Arm& arm, const VectorX& q, const VectorX&) {
    const ArmParameters& p = arm.parameters;
    for (int link = 0; link < arm.dof; ++link) {
      const double distance =
          nsforce_test::uniform(generator, -p.lengths(link), 2.0 * p.lengths(link));
      SCOPED_CONTEXT("link ", link, ", distance ", distance);
      const auto point = [&](const VectorX& angles) -> MatrixX {
        return nsforce_test::point_position(p.lengths, angles, link, distance);
      };
      const MatrixX expected = nsforce_test::difference_jacobian(point, q, kStep);
      EXPECT_EIGEN_NEAR_FLOOR(arm.point_jacobian(q, link, distance), expected, 1e-8,
                              p.lengths.sum());
    }
    // The TCP is the end of the last link; a link outside [0, N) gives zero (documented).
    EXPECT_EIGEN_NEAR_FLOOR(arm.point_jacobian(q, arm.dof - 1, p.lengths(arm.dof - 1)),
                            arm.jacobian(q), 1e-14, p.lengths.sum());
    CHECK(arm.point_jacobian(q, -1, 0.1).isZero(0.0));
    CHECK(arm.point_jacobian(q, arm.dof, 0.1).isZero(0.0));
  });
}

TEST(planar_robot, jacobian_dot_matches_central_differences_in_time) {
  for_random_states(400, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const MatrixX expected = nsforce_test::directional_difference(arm.jacobian, q, dq, kStep);
    const double scale = arm.parameters.lengths.sum() * dq.norm();
    EXPECT_EIGEN_NEAR_FLOOR(arm.jacobian_dot(q, dq), expected, 1e-8, scale);
    EXPECT_EIGEN_NEAR_FLOOR(arm.compute(q, dq).jacobian_dot, expected, 1e-8, scale);
  });
}

TEST(planar_robot, jacobian_derivatives_match_central_differences) {
  for_random_states(500, false, [](const Arm& arm, const VectorX& q, const VectorX&) {
    const std::vector<MatrixX> all = arm.jacobian_derivatives(q);
    REQUIRE(static_cast<int>(all.size()) == arm.dof);
    const double reach = arm.parameters.lengths.sum();
    for (int k = 0; k < arm.dof; ++k) {
      SCOPED_CONTEXT("k = ", k);
      const MatrixX expected =
          nsforce_test::directional_difference(arm.jacobian, q, VectorX::Unit(arm.dof, k), kStep);
      EXPECT_EIGEN_NEAR_FLOOR(arm.jacobian_derivative(q, k), expected, 1e-8, reach);
      EXPECT_EIGEN_NEAR_FLOOR(all[static_cast<std::size_t>(k)], expected, 1e-8, reach);
    }
  });
}

// ---- Dynamics. ----------------------------------------------------------------------------------

TEST(planar_robot, mass_matrix_is_symmetric_positive_definite) {
  for_random_states(600, false, [](const Arm& arm, const VectorX& q, const VectorX&) {
    const MatrixX mass = arm.mass_matrix(q);
    EXPECT_EIGEN_NEAR_FLOOR(mass, mass.transpose(), 1e-15, 0.0);
    const VectorX eigenvalues = nsforce_test::symmetric_eigenvalues(mass);
    CHECK(eigenvalues(0) > 0.0);
    EXPECT_EIGEN_NEAR_FLOOR(nsforce_test::inverse(mass) * mass, MatrixX::Identity(arm.dof, arm.dof),
                            1e-12 * eigenvalues(arm.dof - 1) / eigenvalues(0), 0.0);
  });
}

TEST(planar_robot, mass_matrix_gives_the_kinetic_energy_of_the_links) {
  for_random_states(700, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const double expected = reference_kinetic_energy(arm.parameters, q, dq);
    const double tol = 1e-8 * expected;
    CHECK_NEAR(dq.dot(arm.mass_matrix(q) * dq), 2.0 * expected, 2.0 * tol);
    CHECK_NEAR(arm.kinetic_energy(q, dq), expected, tol);
  });
}

TEST(planar_robot, mass_matrix_is_the_sum_of_link_inertias_through_com_jacobians) {
  // H = sum_i m_i Jc_i^T Jc_i + I_i a_i a_i^T, Jc_i by differences of the test's COM positions.
  for_random_states(800, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const ArmParameters& p = arm.parameters;
    MatrixX expected = MatrixX::Zero(arm.dof, arm.dof);
    for (int i = 0; i < arm.dof; ++i) {
      const auto com = [&](const VectorX& angles) -> MatrixX {
        return nsforce_test::com_position(p, angles, i);
      };
      const MatrixX com_jacobian = nsforce_test::difference_jacobian(com, q, kStep);
      VectorX ones = VectorX::Zero(arm.dof);
      ones.head(i + 1).setOnes();
      expected += p.masses(i) * com_jacobian.transpose() * com_jacobian +
                  p.inertias(i) * ones * ones.transpose();
    }
    EXPECT_EIGEN_NEAR_FLOOR(arm.mass_matrix(q), expected, 1e-8, 0.0);
    EXPECT_EIGEN_NEAR_FLOOR(arm.compute(q, dq).mass_matrix, expected, 1e-8, 0.0);
  });
}

TEST(planar_robot, coriolis_matrix_is_the_christoffel_matrix_of_h) {
  for_random_states(900, false, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const int n = arm.dof;
    const MatrixX coriolis = arm.coriolis_matrix(q, dq);
    const MatrixX mass_dot = nsforce_test::directional_difference(arm.mass_matrix, q, dq, kStep);
    const double scale = mass_dot.norm() + 2.0 * coriolis.norm();
    // Hdot = C + C^T, and Hdot - 2C skew symmetric (Hdot from differences in time).
    EXPECT_EIGEN_NEAR_FLOOR(coriolis + coriolis.transpose(), mass_dot, 1e-7, scale);
    const MatrixX skew = mass_dot - 2.0 * coriolis;
    EXPECT_EIGEN_NEAR_FLOOR(skew + skew.transpose(), MatrixX::Zero(n, n), 1e-7, scale);
    // Hdot = C + C^T leaves C free up to a skew matrix: pin it down with the Christoffel symbols,
    // C_ij = 1/2 sum_k (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) dq_k, partials by differences.
    std::vector<MatrixX> partial;
    for (int k = 0; k < n; ++k) {
      partial.push_back(
          nsforce_test::directional_difference(arm.mass_matrix, q, VectorX::Unit(n, k), kStep));
    }
    MatrixX christoffel = MatrixX::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        for (int k = 0; k < n; ++k) {
          const auto at = [&](int index) -> const MatrixX& {
            return partial[static_cast<std::size_t>(index)];
          };
          christoffel(i, j) += 0.5 * (at(k)(i, j) + at(j)(i, k) - at(i)(j, k)) * dq(k);
        }
      }
    }
    EXPECT_EIGEN_NEAR_FLOOR(coriolis, christoffel, 1e-7, scale);
    EXPECT_EIGEN_NEAR_FLOOR(arm.compute(q, dq).coriolis_matrix, christoffel, 1e-7, scale);
  });
}

TEST(planar_robot, gravity_torque_is_the_gradient_of_the_potential_energy) {
  for_random_states(1000, true, [](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const ArmParameters& p = arm.parameters;
    const double weight_scale = p.gravity.norm() * p.masses.sum() * p.lengths.sum();
    REQUIRE(weight_scale > 0.0);
    CHECK_NEAR(arm.potential_energy(q), reference_potential_energy(p, q), 1e-13 * weight_scale);
    const auto potential = [&](const VectorX& angles) {
      return reference_potential_energy(p, angles);
    };
    const VectorX expected = nsforce_test::difference_gradient(potential, q, kStep);
    EXPECT_EIGEN_NEAR_FLOOR(arm.gravity_torque(q), expected, 1e-8, weight_scale);
    EXPECT_EIGEN_NEAR_FLOOR(arm.compute(q, dq).gravity_torque, expected, 1e-8, weight_scale);
  });
}

TEST(planar_robot, forward_dynamics_satisfies_the_equation_of_motion) {
  std::mt19937 generator(17);
  for_random_states(1100, true, [&](const Arm& arm, const VectorX& q, const VectorX& dq) {
    const VectorX tau = nsforce_test::uniform_vector(generator, arm.dof, -10.0, 10.0);
    const MatrixX mass = arm.mass_matrix(q);
    const VectorX coriolis = arm.coriolis_matrix(q, dq) * dq;
    const VectorX gravity = arm.gravity_torque(q);
    for (const auto& dynamics : {arm.forward_dynamics, arm.forward_dynamics_from_data}) {
      const VectorX acceleration = dynamics(q, dq, tau);
      const double scale =
          (mass * acceleration).norm() + coriolis.norm() + gravity.norm() + tau.norm();
      EXPECT_EIGEN_NEAR_FLOOR(mass * acceleration + coriolis + gravity, tau, 1e-12, scale);
    }
  });
}

}  // namespace
