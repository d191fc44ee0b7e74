// Checks of Decomposition<N, M> for tasks of any dimension (M = 2, 3, 6; N = M to 8, and the
// runtime joint count) fed by model terms of no particular model: random positive definite H,
// random full-rank J, and their derivatives along a random quadratic path in time. References:
// the paper's identities, dynamic-size Eigen inverses, central differences in time, the 2 x 2
// closed forms against the general path, and no heap allocation in compute(). symmetric_eigen() and
// symmetric_eigenvalues() (the eigenvalues behind the damped inverse and the conditioning) against
// Eigen's SelfAdjointEigenSolver and its own identities. Force-includes realtime_eigen_assert.hpp
// (tests/cpp/CMakeLists.txt): Eigen's assertions and its allocation guard are live in Release too.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "check.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/symmetric_eigen.hpp"

#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "test_task_decomposition needs realtime_eigen_assert.hpp force-included"
#endif

namespace {

using nsforce::InverseType;
using nsforce::Status;
using MatrixX = Eigen::MatrixXd;
using VectorX = Eigen::VectorXd;

constexpr int kSamples = 20;    // random model terms per (N, M)
constexpr double kStep = 1e-6;  // central differences in time (s)

/// Model terms along a path in time: H(t) = H0 + t H1 + t^2 H2, J(t) = J0 + t J1 + t^2 J2.
struct TermsPath {
  MatrixX h0, h1, h2, j0, j1, j2;
  MatrixX mass(double t) const { return h0 + t * h1 + t * t * h2; }
  MatrixX mass_dot(double t) const { return h1 + 2.0 * t * h2; }
  MatrixX jacobian(double t) const { return j0 + t * j1 + t * t * j2; }
  MatrixX jacobian_dot(double t) const { return j1 + 2.0 * t * j2; }
};

MatrixX random_matrix(std::mt19937& generator, int rows, int cols) {
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixX out(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) out(r, c) = normal(generator);
  }
  return out;
}

MatrixX random_symmetric(std::mt19937& generator, int n) {
  const MatrixX a = random_matrix(generator, n, n);
  return 0.5 * (a + a.transpose());
}

/// A random orthonormal n x n matrix (the Q of a Gaussian matrix).
MatrixX random_orthonormal(std::mt19937& generator, int n) {
  const Eigen::HouseholderQR<MatrixX> qr(random_matrix(generator, n, n));
  return qr.householderQ();
}

/// A random `task` x `joints` Jacobian with singular values in [0.5, 2] (well conditioned: the
/// near-singular case has a check of its own).
MatrixX random_jacobian(std::mt19937& generator, int task, int joints) {
  std::uniform_real_distribution<double> singular(0.5, 2.0);
  MatrixX values = MatrixX::Zero(task, joints);
  for (int i = 0; i < task; ++i) values(i, i) = singular(generator);
  return random_orthonormal(generator, task) * values * random_orthonormal(generator, joints);
}

TermsPath random_path(std::mt19937& generator, int joints, int task) {
  TermsPath path;
  const MatrixX a = random_matrix(generator, joints, joints);
  path.h0 = a * a.transpose() + joints * MatrixX::Identity(joints, joints);
  path.h1 = random_symmetric(generator, joints);
  path.h2 = random_symmetric(generator, joints);
  path.j0 = random_jacobian(generator, task, joints);
  path.j1 = random_matrix(generator, task, joints);
  path.j2 = random_matrix(generator, task, joints);
  return path;
}

template <int N, int M>
Status compute_at(nsforce::Decomposition<N, M>& dec, const TermsPath& path, double t,
                  InverseType inverse, double onset = 0.0) {
  using Dec = nsforce::Decomposition<N, M>;
  const typename Dec::Matrix mass = path.mass(t);
  const typename Dec::Matrix mass_dot = path.mass_dot(t);
  const typename Dec::Jacobian jacobian = path.jacobian(t);
  const typename Dec::Jacobian jacobian_dot = path.jacobian_dot(t);
  return dec.compute(mass, mass_dot, jacobian, jacobian_dot, inverse, onset);
}

/// The identities of the dynamically consistent decomposition (docs/method.md#equations) and its
/// derivatives against central differences, at `joints` joints (N, or the runtime count).
template <int N, int M>
void check_identities(int joints, unsigned seed) {
  std::mt19937 generator(seed);
  for (int k = 0; k < kSamples; ++k) {
    SCOPED_CONTEXT("N = ", joints, ", M = ", M, ", sample ", k);
    const TermsPath path = random_path(generator, joints, M);
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      const bool consistent = inverse == InverseType::dynamically_consistent;
      SCOPED_CONTEXT(consistent ? "dynamically consistent" : "Moore-Penrose");
      nsforce::Decomposition<N, M> dec;
      REQUIRE(compute_at(dec, path, 0.0, inverse) == Status::ok);
      const MatrixX h = path.mass(0.0);
      const MatrixX j = path.jacobian(0.0);
      const MatrixX h_inv = h.inverse();
      const MatrixX jbar = dec.jbar();
      const MatrixX nbar = dec.nbar();
      const MatrixX identity_m = MatrixX::Identity(M, M);
      EXPECT_EIGEN_NEAR(MatrixX(j * jbar), identity_m, 1e-11);
      EXPECT_EIGEN_NEAR(MatrixX(nbar * nbar), nbar, 1e-11);
      EXPECT_EIGEN_NEAR(MatrixX(dec.task_inertia()), MatrixX((j * h_inv * j.transpose()).inverse()),
                        1e-11);
      if (consistent) {
        EXPECT_EIGEN_NEAR(jbar, MatrixX(h_inv * j.transpose() * dec.task_inertia()), 1e-11);
        EXPECT_EIGEN_NEAR_FLOOR(MatrixX(j * h_inv * nbar.transpose()), MatrixX::Zero(M, joints),
                                1e-11, h_inv.norm() * j.norm());
      } else {
        EXPECT_EIGEN_NEAR(jbar, MatrixX(j.transpose() * (j * j.transpose()).inverse()), 1e-11);
      }
      const MatrixX h_n = dec.null_space_inertia();
      const MatrixX h_n_plus = dec.null_space_inertia_inverse();
      EXPECT_EIGEN_NEAR(h_n, MatrixX(nbar.transpose() * h * nbar), 1e-10);
      EXPECT_EIGEN_NEAR(h_n_plus, MatrixX(nbar * h_inv * nbar.transpose()), 1e-10);
      // The reflexive inverse (eq. 10) is the dynamically consistent inverse's: with the
      // symmetric projector of J+, N H^-1 N does not invert N H N.
      if (consistent) EXPECT_EIGEN_NEAR(MatrixX(h_n * h_n_plus * h_n), h_n, 1e-10);
      EXPECT_EIGEN_NEAR(MatrixX(dec.mass_dot()), path.mass_dot(0.0), 0.0);

      // Exact derivatives against central differences of the same decomposition in time.
      nsforce::Decomposition<N, M> ahead;
      nsforce::Decomposition<N, M> behind;
      REQUIRE(compute_at(ahead, path, kStep, inverse) == Status::ok);
      REQUIRE(compute_at(behind, path, -kStep, inverse) == Status::ok);
      const MatrixX jbar_rate = (MatrixX(ahead.jbar()) - MatrixX(behind.jbar())) / (2.0 * kStep);
      const MatrixX nbar_rate = (MatrixX(ahead.nbar()) - MatrixX(behind.nbar())) / (2.0 * kStep);
      EXPECT_EIGEN_NEAR(MatrixX(dec.jbar_dot()), jbar_rate, 1e-6);
      EXPECT_EIGEN_NEAR(MatrixX(dec.nbar_dot()), nbar_rate, 1e-6);
    }
  }
}

}  // namespace

TEST(task_decomposition, identities_and_derivatives_hold_for_the_planar_pose_and_spatial_tasks) {
  check_identities<3, 3>(3, 1);
  check_identities<7, 3>(7, 4);
  check_identities<6, 6>(6, 5);
  check_identities<7, 6>(7, 6);
  check_identities<8, 6>(8, 7);
  check_identities<4, 2>(4, 8);
}

TEST(task_decomposition, identities_hold_at_the_runtime_joint_count) {
  check_identities<nsforce::kRuntimeJoints, 3>(4, 11);
  check_identities<nsforce::kRuntimeJoints, 6>(7, 12);
  check_identities<nsforce::kRuntimeJoints, 6>(6, 13);
}

TEST(task_decomposition, a_square_task_has_no_null_space) {
  std::mt19937 generator(21);
  for (int k = 0; k < kSamples; ++k) {
    const TermsPath path = random_path(generator, 6, 6);
    nsforce::Decomposition<6, 6> dec;
    REQUIRE(compute_at(dec, path, 0.0, InverseType::dynamically_consistent) == Status::ok);
    const MatrixX j = path.jacobian(0.0);
    EXPECT_EIGEN_NEAR(MatrixX(dec.jbar()), MatrixX(j.inverse()), 1e-10);
    EXPECT_EIGEN_NEAR_FLOOR(MatrixX(dec.nbar()), MatrixX::Zero(6, 6), 1e-10, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(MatrixX(dec.null_space_inertia()), MatrixX::Zero(6, 6), 1e-10,
                            path.mass(0.0).norm());
  }
}

TEST(task_decomposition, general_inverse_matches_the_two_by_two_closed_forms) {
  std::mt19937 generator(31);
  std::uniform_real_distribution<double> log_ratio(-6.0, 0.0);
  std::uniform_real_distribution<double> angle(0.0, 3.14159);
  for (int k = 0; k < 200; ++k) {
    // A symmetric positive definite 2 x 2 matrix with eigenvalue ratio 1e-6 to 1.
    const double ratio = std::pow(10.0, log_ratio(generator));
    const double theta = angle(generator);
    Eigen::Matrix2d rotation;
    rotation << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
    const Eigen::Matrix2d matrix =
        rotation * Eigen::Vector2d(2.5, 2.5 * ratio).asDiagonal() * rotation.transpose();
    for (const double onset : {0.0, 1e-3, 0.1}) {
      SCOPED_CONTEXT("ratio ", ratio, ", onset ", onset);
      Eigen::Matrix2d closed_form;
      Eigen::Matrix2d general;
      bool damped_closed = false;
      bool damped_general = false;
      double conditioning = 0.0;
      const bool ok_closed =
          nsforce::detail::regularized_inverse_2x2(matrix, onset, closed_form, damped_closed);
      const bool ok_general = nsforce::detail::regularized_inverse<2>(
          matrix, Eigen::Vector2d::Ones(), onset, general, damped_general, conditioning);
      CHECK(ok_closed);
      CHECK(ok_general);
      CHECK(damped_closed == damped_general);
      CHECK_NEAR(conditioning, nsforce::detail::conditioning_2x2(matrix), 1e-12);
      EXPECT_EIGEN_NEAR(general, closed_form, 1e-9);
    }
  }
}

TEST(task_decomposition, the_task_scale_weighs_rows_in_the_conditioning_but_not_the_exact_result) {
  std::mt19937 generator(41);
  for (int k = 0; k < kSamples; ++k) {
    SCOPED_CONTEXT("sample ", k);
    const TermsPath path = random_path(generator, 7, 6);
    nsforce::Decomposition<7, 6> unit;
    nsforce::Decomposition<7, 6> scaled;
    Eigen::Matrix<double, 6, 1> scale;
    scale << 1.0, 1.0, 1.0, 0.3, 0.3, 0.3;
    scaled.set_task_scale(scale);
    REQUIRE(compute_at(unit, path, 0.0, InverseType::dynamically_consistent) == Status::ok);
    REQUIRE(compute_at(scaled, path, 0.0, InverseType::dynamically_consistent) == Status::ok);
    EXPECT_EIGEN_NEAR(MatrixX(scaled.jbar()), MatrixX(unit.jbar()), 1e-12);
    // The conditioning is that of D A D, computed here with a dynamic-size eigen solver.
    const MatrixX a = unit.task_inertia_inverse();
    const MatrixX d = VectorX(scale).asDiagonal();
    const Eigen::SelfAdjointEigenSolver<MatrixX> eigen(d * a * d);
    const double expected = eigen.eigenvalues()(0) / eigen.eigenvalues()(5);
    CHECK_NEAR(scaled.task_conditioning(), expected, 1e-12);
    // A non-positive or non-finite scale is ignored.
    scale(4) = -1.0;
    unit.set_task_scale(scale);
    CHECK(unit.task_scale() == (Eigen::Matrix<double, 6, 1>::Ones()));
  }
  // M = 2 with a non-unit scale takes the closed forms on the scaled matrix: the same result.
  std::mt19937 planar(42);
  const TermsPath path = random_path(planar, 4, 2);
  nsforce::Decomposition<4, 2> unit;
  nsforce::Decomposition<4, 2> scaled;
  scaled.set_task_scale(Eigen::Vector2d(1.0, 4.0));
  REQUIRE(compute_at(unit, path, 0.0, InverseType::dynamically_consistent) == Status::ok);
  REQUIRE(compute_at(scaled, path, 0.0, InverseType::dynamically_consistent) == Status::ok);
  EXPECT_EIGEN_NEAR(MatrixX(scaled.jbar()), MatrixX(unit.jbar()), 1e-12);
}

TEST(task_decomposition, regularisation_bounds_the_task_inertia_at_a_singular_jacobian) {
  std::mt19937 generator(51);
  for (int k = 0; k < kSamples; ++k) {
    SCOPED_CONTEXT("sample ", k);
    TermsPath path = random_path(generator, 7, 6);
    // Make row 5 nearly a copy of row 4: J loses rank up to 1e-9.
    path.j0.row(5) = path.j0.row(4) + 1e-9 * path.j0.row(0);
    nsforce::Decomposition<7, 6> exact;
    nsforce::Decomposition<7, 6> damped;
    const double onset = 0.05;
    const Status exact_status = compute_at(exact, path, 0.0, InverseType::dynamically_consistent);
    REQUIRE(compute_at(damped, path, 0.0, InverseType::dynamically_consistent, onset) ==
            Status::ok);
    CHECK(damped.regularized());
    CHECK(damped.task_conditioning() < 1e-12);
    // Bounded by 1 / (2 mu) with mu = onset * largest eigenvalue at ratio 0.
    const Eigen::SelfAdjointEigenSolver<MatrixX> eigen(MatrixX(damped.task_inertia_inverse()));
    const double mu = onset * eigen.eigenvalues()(5);
    const Eigen::SelfAdjointEigenSolver<MatrixX> inertia(MatrixX(damped.task_inertia()));
    CHECK(inertia.eigenvalues().cwiseAbs().maxCoeff() <= 1.0 / (2.0 * mu) * (1.0 + 1e-9));
    // The exact decomposition either refuses or returns a huge task inertia.
    if (exact_status == Status::ok) CHECK(exact.task_inertia().norm() > 1e6);
  }
}

TEST(task_decomposition, wrong_sizes_and_planar_workspaces_of_another_task_report_invalid_input) {
  nsforce::Decomposition<nsforce::kRuntimeJoints, 6> dec;
  const MatrixX mass = MatrixX::Identity(7, 7);
  const nsforce::MatrixNN<nsforce::kRuntimeJoints> h = mass;
  const nsforce::MatrixNN<nsforce::kRuntimeJoints> h_short = MatrixX::Identity(6, 6);
  const nsforce::MatrixMN<6, nsforce::kRuntimeJoints> j = MatrixX::Identity(6, 7);
  CHECK(dec.compute(h, h, j, j) == Status::ok);
  CHECK(dec.compute(h_short, h_short, j, j) == Status::invalid_input);
  CHECK(!dec.valid());
  nsforce::Decomposition<4, 3> pose;
  const nsforce::RobotData<4> planar;
  CHECK(pose.compute(planar) == Status::invalid_input);
}

TEST(task_decomposition, compute_does_not_allocate) {
  std::mt19937 generator(61);
  const TermsPath path = random_path(generator, 7, 6);
  nsforce::Decomposition<nsforce::kRuntimeJoints, 6> runtime;
  nsforce::Decomposition<7, 6> fixed;
  const nsforce::MatrixNN<nsforce::kRuntimeJoints> h = path.mass(0.0);
  const nsforce::MatrixNN<nsforce::kRuntimeJoints> h_dot = path.mass_dot(0.0);
  const nsforce::MatrixMN<6, nsforce::kRuntimeJoints> j = path.jacobian(0.0);
  const nsforce::MatrixMN<6, nsforce::kRuntimeJoints> j_dot = path.jacobian_dot(0.0);
  const nsforce::MatrixNN<7> h7 = path.mass(0.0);
  const nsforce::MatrixNN<7> h7_dot = path.mass_dot(0.0);
  const nsforce::MatrixMN<6, 7> j7 = path.jacobian(0.0);
  const nsforce::MatrixMN<6, 7> j7_dot = path.jacobian_dot(0.0);
  Eigen::internal::set_is_malloc_allowed(false);
  Status statuses[4];
  statuses[0] = runtime.compute(h, h_dot, j, j_dot);
  statuses[1] = runtime.compute(h, h_dot, j, j_dot, InverseType::moore_penrose, 0.05);
  statuses[2] = fixed.compute(h7, h7_dot, j7, j7_dot, InverseType::dynamically_consistent, 0.5);
  statuses[3] = fixed.compute(h7, h7_dot, j7, j7_dot);
  Eigen::internal::set_is_malloc_allowed(true);
  for (const Status status : statuses) CHECK(status == Status::ok);
}

namespace {

/// symmetric_eigen<M> on `a` against Eigen's dynamic-size SelfAdjointEigenSolver and its own
/// identities: ascending values to round-off of the norm, A V = V diag(values), V^T V = I.
template <int M>
void check_symmetric_eigen(const MatrixX& a) {
  const nsforce::MatrixMM<M> matrix = a;
  nsforce::VectorM<M> values;
  nsforce::VectorM<M> values_only;
  nsforce::VectorM<M> tridiagonal;  // symmetric_eigenvalues()
  nsforce::MatrixMM<M> vectors;
  Eigen::internal::set_is_malloc_allowed(false);
  const bool found = nsforce::symmetric_eigen<M>(matrix, values, &vectors);
  const bool found_values = nsforce::symmetric_eigen<M>(matrix, values_only);
  const bool found_tridiagonal = nsforce::symmetric_eigenvalues<M>(matrix, tridiagonal);
  Eigen::internal::set_is_malloc_allowed(true);
  REQUIRE(found);
  REQUIRE(found_values);
  REQUIRE(found_tridiagonal);
  CHECK(values == values_only);  // the same rotations with or without the vectors
  const Eigen::SelfAdjointEigenSolver<MatrixX> reference(a);
  const double norm = std::max(1e-300, a.norm());
  EXPECT_EIGEN_NEAR(VectorX(values) / norm, reference.eigenvalues() / norm, 1e-13);
  EXPECT_EIGEN_NEAR(VectorX(tridiagonal) / norm, reference.eigenvalues() / norm, 1e-13);
  for (int i = 0; i + 1 < M; ++i) CHECK(values(i) <= values(i + 1));
  for (int i = 0; i + 1 < M; ++i) CHECK(tridiagonal(i) <= tridiagonal(i + 1));
  EXPECT_EIGEN_NEAR(MatrixX(matrix * vectors) / norm, MatrixX(vectors * values.asDiagonal()) / norm,
                    1e-13);
  EXPECT_EIGEN_NEAR(MatrixX(vectors.transpose() * vectors), MatrixX::Identity(M, M), 1e-13);
}

template <int M>
void check_symmetric_eigen_cases(std::mt19937& generator) {
  for (int k = 0; k < 200; ++k) {
    SCOPED_CONTEXT("M = ", M, ", random symmetric ", k);
    check_symmetric_eigen<M>(random_symmetric(generator, M));
  }
  for (int k = 0; k < 50; ++k) {
    SCOPED_CONTEXT("M = ", M, ", structured ", k);
    const MatrixX q = random_orthonormal(generator, M);
    VectorX spectrum = VectorX::LinSpaced(M, 1.0, 2.0);
    spectrum(0) = (k % 2 == 0) ? 0.0 : 1e-9;         // singular / near-singular
    if (M > 2) spectrum(2) = spectrum(1);            // a repeated eigenvalue
    const double scale = std::pow(10.0, k % 7 - 3);  // 1e-3 .. 1e3
    check_symmetric_eigen<M>(scale * q * spectrum.asDiagonal() * q.transpose());
  }
  check_symmetric_eigen<M>(MatrixX::Zero(M, M));
  check_symmetric_eigen<M>(VectorX::LinSpaced(M, 3.0, -2.0).asDiagonal().toDenseMatrix());
  // For the tridiagonal path: rank one (a repeated zero), already tridiagonal (Wilkinson's
  // matrix: pairs of nearly equal eigenvalues), graded over twelve decades with a small coupling,
  // and a column already reduced (a zero below the subdiagonal: the reflection is skipped).
  check_symmetric_eigen<M>(MatrixX::Ones(M, M));
  MatrixX wilkinson = MatrixX::Zero(M, M);
  for (int i = 0; i < M; ++i) {
    wilkinson(i, i) = std::abs(0.5 * (M - 1) - i);
    if (i + 1 < M) wilkinson(i, i + 1) = wilkinson(i + 1, i) = 1.0;
  }
  check_symmetric_eigen<M>(wilkinson);
  MatrixX graded = MatrixX::Constant(M, M, 1e-7);
  for (int i = 0; i < M; ++i) graded(i, i) = std::pow(10.0, 6 - 12 * i / std::max(1, M - 1));
  check_symmetric_eigen<M>(graded);
  MatrixX reduced = random_symmetric(generator, M);
  if (M > 2) reduced(M - 1, 0) = reduced(0, M - 1) = 0.0;
  if (M > 2) reduced(2, 0) = reduced(0, 2) = 0.0;
  check_symmetric_eigen<M>(reduced);
  // Entries near the ends of the double range (the scaling by a power of two before the
  // rotations): small integers times powers of two from the subnormal range to near the largest
  // double, exact inputs, against the same integers at unit scale.
  const MatrixX integers = (32.0 * random_symmetric(generator, M)).array().round().matrix();
  // Results in the subnormal range keep only the digits it has: there, an absolute tolerance of
  // a few dozen of its steps (2^-1074).
  for (const double scale : {0x1p-1065, 0x1p-1016, 0x1p-700, 0x1p+700, 0x1p+1000}) {
    SCOPED_CONTEXT("M = ", M, ", scale ", scale);
    const nsforce::MatrixMM<M> scaled = scale * integers;
    nsforce::VectorM<M> values;
    nsforce::VectorM<M> unit_values;
    REQUIRE(nsforce::symmetric_eigenvalues<M>(scaled, values));
    REQUIRE(nsforce::symmetric_eigenvalues<M>(nsforce::MatrixMM<M>(integers), unit_values));
    const double norm = std::max(1.0, integers.norm());
    const double tolerance = 1e-13 * norm * scale + 64.0 * 0x1p-1074;
    CHECK((VectorX(values) - scale * VectorX(unit_values)).cwiseAbs().maxCoeff() <= tolerance);
  }
}

}  // namespace

TEST(symmetric_eigen, both_agree_with_eigens_solver_on_random_and_structured_matrices) {
  std::mt19937 generator(97);
  check_symmetric_eigen_cases<2>(generator);
  check_symmetric_eigen_cases<3>(generator);
  check_symmetric_eigen_cases<4>(generator);
  check_symmetric_eigen_cases<5>(generator);
  check_symmetric_eigen_cases<6>(generator);
}

TEST(symmetric_eigen, refuses_non_finite_entries_and_reads_the_lower_triangle) {
  std::mt19937 generator(98);
  nsforce::MatrixMM<6> a = random_symmetric(generator, 6);
  nsforce::VectorM<6> values;
  nsforce::VectorM<6> mirrored_values;
  REQUIRE(nsforce::symmetric_eigen<6>(a, values));
  nsforce::MatrixMM<6> upper_garbage = a;
  upper_garbage(0, 5) = 123.0;  // only the lower triangle is read
  REQUIRE(nsforce::symmetric_eigen<6>(upper_garbage, mirrored_values));
  CHECK(values == mirrored_values);
  REQUIRE(nsforce::symmetric_eigenvalues<6>(a, values));
  REQUIRE(nsforce::symmetric_eigenvalues<6>(upper_garbage, mirrored_values));
  CHECK(values == mirrored_values);
  for (const double bad : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    nsforce::MatrixMM<6> broken = a;
    broken(4, 1) = bad;
    CHECK(!nsforce::symmetric_eigen<6>(broken, values));
    CHECK(!nsforce::symmetric_eigenvalues<6>(broken, values));
  }
}
