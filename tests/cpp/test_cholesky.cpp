// Checks of nsforce/cholesky.hpp (the mass matrix's factorisation) by its defining identities
// (L D L^T = H, H H^-1 = I, H x = b), and of PlanarRobot::compute_forward_terms (the plant's
// reduced dynamics) against compute(). No Eigen decomposition here: they would triple the compile
// time.
#include <cmath>
#include <limits>
#include <random>

#include "check.hpp"
#include "nsforce/cholesky.hpp"
#include "nsforce/planar_robot.hpp"
#include "support.hpp"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A random symmetric positive definite matrix `B B^T + 1e-3 I` (condition number up to ~1e4).
template <int N>
nsforce::MatrixNN<N> random_spd(std::mt19937& generator) {
  using Matrix = nsforce::MatrixNN<N>;
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Matrix basis;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) basis(i, j) = entry(generator);
  }
  return basis * basis.transpose() + 1e-3 * Matrix::Identity();
}

template <int N>
void check_factor_solve_inverse() {
  using Matrix = nsforce::MatrixNN<N>;
  using Vector = nsforce::VectorN<N>;
  std::mt19937 generator(100 + N);
  nsforce::Cholesky<N> cholesky;
  for (int sample = 0; sample < 200; ++sample) {
    SCOPED_CONTEXT("N = ", N, ", sample ", sample);
    const Matrix matrix = random_spd<N>(generator);
    REQUIRE(cholesky.compute(matrix));
    CHECK(cholesky.valid());
    const Matrix lower = cholesky.lower().template triangularView<Eigen::UnitLower>();
    CHECK((cholesky.diagonal().array() > 0.0).all());
    EXPECT_EIGEN_NEAR(lower * cholesky.diagonal().asDiagonal() * lower.transpose(), matrix,
                      1e-14 * matrix.norm());
    Matrix inverse;
    cholesky.inverse(inverse);
    // Both products: the round-off scales with ||H|| ||H^-1|| (the condition number, <= ~1e4).
    const double condition = matrix.norm() * inverse.norm();
    EXPECT_EIGEN_NEAR(matrix * inverse, Matrix::Identity(), 1e-14 * condition);
    EXPECT_EIGEN_NEAR(inverse * matrix, Matrix::Identity(), 1e-14 * condition);
    CHECK((inverse - inverse.transpose()).norm() == 0.0);  // symmetric by construction
    const Vector rhs = Vector::Random();
    Vector solution = rhs;
    cholesky.solve_in_place(solution);
    CHECK((matrix * solution - rhs).norm() <= 1e-12 * matrix.norm() * solution.norm());
  }
}

TEST(cholesky, factor_solve_and_inverse_satisfy_their_identities) {
  check_factor_solve_inverse<3>();
  check_factor_solve_inverse<4>();
  check_factor_solve_inverse<5>();
  check_factor_solve_inverse<6>();
  check_factor_solve_inverse<7>();
}

TEST(cholesky, refuses_indefinite_singular_and_non_finite_matrices) {
  using Matrix = nsforce::MatrixNN<4>;
  std::mt19937 generator(3);
  const Matrix good = random_spd<4>(generator);
  nsforce::Cholesky<4> cholesky;
  REQUIRE(cholesky.compute(good));
  Matrix indefinite = good;
  indefinite(2, 2) = -1.0;
  CHECK(!cholesky.compute(indefinite));
  CHECK(!cholesky.valid());
  CHECK(!cholesky.compute(Matrix::Zero()));
  Matrix singular = Matrix::Ones();  // rank one
  CHECK(!cholesky.compute(singular));
  // Every entry of the lower triangle (the part that is read), NaN and +-Inf: Eigen's LLT reports
  // success for some of these; this factorisation must not.
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j <= i; ++j) {
      for (const double bad : {kNaN, kInf, -kInf}) {
        SCOPED_CONTEXT("entry (", i, ", ", j, ") = ", bad);
        Matrix poisoned = good;
        poisoned(i, j) = bad;
        CHECK(!cholesky.compute(poisoned));
      }
    }
  }
  CHECK(cholesky.compute(good));  // and it recovers
}

template <int N>
void check_forward_terms() {
  std::mt19937 generator(40 + N);
  for (int sample = 0; sample < 50; ++sample) {
    SCOPED_CONTEXT("N = ", N, ", sample ", sample);
    const auto parameters = nsforce_test::random_parameters(generator, N, sample % 2 == 0);
    const auto robot = nsforce_test::make_robot<N>(parameters);
    const nsforce::VectorN<N> q = nsforce_test::random_angles(generator, N);
    const nsforce::VectorN<N> dq = nsforce_test::random_rates(generator, N);
    nsforce::RobotData<N> full;
    nsforce::RobotData<N> reduced;
    robot.compute(q, dq, full);
    robot.compute_forward_terms(q, dq, reduced);
    const double scale = full.mass_matrix.norm();
    EXPECT_EIGEN_NEAR(reduced.mass_matrix, full.mass_matrix, 1e-14 * scale);
    const nsforce::VectorN<N> coriolis_torque = full.coriolis_matrix * dq;
    EXPECT_EIGEN_NEAR(full.coriolis_torque, coriolis_torque,
                      1e-13 * (1.0 + coriolis_torque.norm()));
    EXPECT_EIGEN_NEAR(reduced.coriolis_torque, coriolis_torque,
                      1e-13 * (1.0 + coriolis_torque.norm()));
    EXPECT_EIGEN_NEAR(reduced.gravity_torque, full.gravity_torque,
                      1e-14 * (1.0 + full.gravity_torque.norm()));
    EXPECT_EIGEN_NEAR(reduced.jacobian, full.jacobian, 1e-15 * (1.0 + full.jacobian.norm()));
    EXPECT_EIGEN_NEAR(reduced.tcp_position, full.tcp_position,
                      1e-15 * (1.0 + parameters.lengths.sum()));
    // From a workspace at a nearby state (the RK4 stages): small offsets use the Taylor series,
    // offsets beyond 1e-2 rad std::sin/cos; both agree with the direct computation.
    for (const double spread : {1e-6, 3e-3, 0.2}) {
      SCOPED_CONTEXT("offsets up to ", spread, " rad");
      const nsforce::VectorN<N> q_near =
          q + nsforce_test::uniform_vector(generator, N, -spread, spread);
      nsforce::RobotData<N> near;
      nsforce::RobotData<N> from_near;
      nsforce::RobotData<N> direct;
      robot.compute_forward_terms(q_near, dq, near);
      robot.compute_forward_terms_near(near, q, dq, from_near);
      robot.compute_forward_terms(q, dq, direct);
      // The two ways sum the absolute angles differently: they differ by a few ulp of
      // sum |q_i| (up to ~1e-15 rad here), and so do their sines and cosines.
      const double angle_round_off = 4e-16 * (1.0 + q.cwiseAbs().sum() + q_near.cwiseAbs().sum());
      EXPECT_EIGEN_NEAR(from_near.absolute_angles, direct.absolute_angles, angle_round_off);
      EXPECT_EIGEN_NEAR(from_near.cos_absolute, direct.cos_absolute, angle_round_off);
      EXPECT_EIGEN_NEAR(from_near.sin_absolute, direct.sin_absolute, angle_round_off);
      EXPECT_EIGEN_NEAR(from_near.mass_matrix, direct.mass_matrix, 10.0 * angle_round_off * scale);
      EXPECT_EIGEN_NEAR(from_near.coriolis_torque, direct.coriolis_torque,
                        10.0 * angle_round_off * (1.0 + coriolis_torque.norm()));
      EXPECT_EIGEN_NEAR(from_near.jacobian, direct.jacobian,
                        10.0 * angle_round_off * (1.0 + direct.jacobian.norm()));
    }
    const nsforce::VectorN<N> tau = nsforce::VectorN<N>::Random();
    EXPECT_EIGEN_NEAR(robot.forward_dynamics(reduced, tau), robot.forward_dynamics(full, tau),
                      1e-9 * (1.0 + robot.forward_dynamics(full, tau).norm()));
  }
}

TEST(planar_robot, forward_terms_are_the_full_computation_without_jdot_and_c) {
  check_forward_terms<3>();
  check_forward_terms<4>();
  check_forward_terms<7>();
}

}  // namespace
