// Checks of nsforce/decomposition.hpp: the paper's identities (eq. 7, 8, 10 and
// docs/method.md#equations), with references computed in the test from H and J by Eigen's own dense
// LU (no Cholesky), and the exact time derivatives against central differences in time along q(t) =
// q0 + t dq0.
#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "check.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/planar_robot.hpp"
#include "support.hpp"

namespace {

using nsforce::InverseType;
using nsforce::Status;
using nsforce_test::MatrixX;
using nsforce_test::text;
using nsforce_test::VectorX;

constexpr int kArmsPerDof = 4;
constexpr int kStatesPerArm = 3;
constexpr double kTimeStep = 1e-5;             // s, central differences in time
constexpr double kDerivativeTolerance = 1e-6;  // relative

const char* name(InverseType inverse) {
  return inverse == InverseType::dynamically_consistent ? "dynamically_consistent"
                                                        : "moore_penrose";
}

/// Everything a Decomposition<N> exposes after compute(), as dynamic-size copies.
struct Result {
  Status status = Status::ok;
  bool valid = false;
  bool regularized = false;
  InverseType inverse = InverseType::dynamically_consistent;
  MatrixX jbar, nbar, task_inertia, task_inertia_inverse, null_space_inertia,
      null_space_inertia_inverse, jbar_dot, nbar_dot, mass_inverse, mass_inverse_jacobian_t,
      mass_dot;
  double task_conditioning = 0.0;
};

/// A robot and its decomposition behind a dynamic-size facade (compiled once per N; only what
/// these checks need, to keep the compile time down).
struct Subject {
  int dof = 0;
  /// PlanarRobot<N>::compute(q, dq, data): H, J, C, ... (checked in test_planar_robot).
  std::function<nsforce_test::RobotState(const VectorX& q, const VectorX& dq)> robot_state;
  /// compute(robot.compute(q, dq), inverse, onset) on a fresh Decomposition<N>.
  std::function<Result(const VectorX& q, const VectorX& dq, InverseType inverse, double onset)>
      decompose_with_onset;
  /// The same, exact (default regularization onset).
  Result decompose(const VectorX& q, const VectorX& dq, InverseType inverse) const {
    return decompose_with_onset(q, dq, inverse, 0.0);
  }
  /// The same Decomposition<N> object computed at each state in turn (workspace reuse).
  std::function<std::vector<Result>(const std::vector<VectorX>& poses, const VectorX& dq,
                                    InverseType inverse)>
      decompose_sequence;
};

template <int N>
Result copy_out(Status status, const nsforce::Decomposition<N>& dec) {
  Result r;
  r.status = status;
  r.valid = dec.valid();
  r.regularized = dec.regularized();
  r.inverse = dec.inverse();
  r.jbar = dec.jbar();
  r.nbar = dec.nbar();
  r.task_inertia = dec.task_inertia();
  r.task_inertia_inverse = dec.task_inertia_inverse();
  r.null_space_inertia = dec.null_space_inertia();
  r.null_space_inertia_inverse = dec.null_space_inertia_inverse();
  r.jbar_dot = dec.jbar_dot();
  r.nbar_dot = dec.nbar_dot();
  r.mass_inverse = dec.mass_inverse();
  r.mass_inverse_jacobian_t = dec.mass_inverse_jacobian_t();
  r.mass_dot = dec.mass_dot();
  r.task_conditioning = dec.task_conditioning();
  return r;
}

template <int N>
Subject make_subject(const nsforce_test::ArmParameters& p) {
  using V = nsforce::VectorN<N>;
  const auto robot =
      std::make_shared<const nsforce::PlanarRobot<N>>(nsforce_test::make_robot<N>(p));
  Subject subject;
  subject.dof = N;
  subject.robot_state = [robot](const VectorX& q, const VectorX& dq) {
    nsforce::RobotData<N> data;
    robot->compute(V(q), V(dq), data);
    return nsforce_test::RobotState{data.absolute_angles, data.absolute_rates, data.tcp_position,
                                    data.jacobian,        data.jacobian_dot,   data.mass_matrix,
                                    data.coriolis_matrix, data.gravity_torque};
  };
  subject.decompose_with_onset = [robot](const VectorX& q, const VectorX& dq, InverseType inverse,
                                         double onset) {
    nsforce::RobotData<N> data;
    robot->compute(V(q), V(dq), data);
    nsforce::Decomposition<N> dec;
    const Status status = dec.compute(data, inverse, onset);
    return copy_out<N>(status, dec);
  };
  subject.decompose_sequence = [robot](const std::vector<VectorX>& poses, const VectorX& dq,
                                       InverseType inverse) {
    nsforce::RobotData<N> data;
    nsforce::Decomposition<N> dec;
    std::vector<Result> results;
    for (const VectorX& q : poses) {
      robot->compute(V(q), V(dq), data);
      const Status status = dec.compute(data, inverse);
      results.push_back(copy_out<N>(status, dec));
    }
    return results;
  };
  return subject;
}

/// Default argument: compute(data) without an inverse type must be the dynamically consistent one.
template <int N>
Result decompose_default(const nsforce_test::ArmParameters& p, const VectorX& q,
                         const VectorX& dq) {
  using V = nsforce::VectorN<N>;
  const auto robot = nsforce_test::make_robot<N>(p);
  nsforce::RobotData<N> data;
  robot.compute(V(q), V(dq), data);
  nsforce::Decomposition<N> dec;
  const Status status = dec.compute(data);
  return copy_out<N>(status, dec);
}

/// The test's own references at one state, from H and J with LU inverses.
struct Reference {
  MatrixX mass, mass_inverse, jacobian, task_inertia, jbar, pseudo_inverse;
};

Reference make_reference(const Subject& subject, const VectorX& q, const VectorX& dq) {
  const auto state = subject.robot_state(q, dq);
  Reference ref;
  ref.mass = state.mass_matrix;
  ref.mass_inverse = nsforce_test::inverse(ref.mass);
  ref.jacobian = state.jacobian;
  const MatrixX& jac = ref.jacobian;
  ref.task_inertia = nsforce_test::inverse(jac * ref.mass_inverse * jac.transpose());
  ref.jbar = ref.mass_inverse * jac.transpose() * ref.task_inertia;  // H^-1 J^T M
  ref.pseudo_inverse = jac.transpose() * nsforce_test::inverse(jac * jac.transpose());
  return ref;
}

/// Smallest over largest eigenvalue of a symmetric positive semi-definite matrix (test side).
double eigenvalue_ratio(const MatrixX& gram) {
  const VectorX values = nsforce_test::symmetric_eigenvalues(gram);
  return values(0) / values(values.size() - 1);
}

std::vector<Subject> random_subjects(unsigned seed) {
  std::vector<Subject> subjects;
  nsforce_test::for_each_dof<3, 4, 6>([&](auto dof) {
    constexpr int N = decltype(dof)::value;
    std::mt19937 generator(seed + static_cast<unsigned>(N));
    for (int k = 0; k < kArmsPerDof; ++k) {
      subjects.push_back(make_subject<N>(nsforce_test::random_parameters(generator, N, false)));
    }
  });
  return subjects;
}

/// Runs `body(subject, q, dq)` over random arms and states for N = 3, 4, 6 (fixed seeds), skipping
/// poses near a singularity (J J^T with an eigenvalue ratio below 1e-4: finite differences and
/// round-off lose digits there; the checks are about the identities, not about conditioning).
using StateCheck = std::function<void(const Subject&, const VectorX&, const VectorX&)>;

void for_random_states(unsigned seed, const StateCheck& body) {
  std::mt19937 generator(seed);
  int index = 0;
  for (const Subject& subject : random_subjects(seed)) {
    const int n = subject.dof;
    int state = 0;
    while (state < kStatesPerArm) {
      const VectorX q = nsforce_test::random_angles(generator, n);
      const VectorX dq = nsforce_test::random_rates(generator, n);
      const MatrixX jac = subject.robot_state(q, dq).jacobian;
      if (eigenvalue_ratio(jac * jac.transpose()) < 1e-4) continue;
      SCOPED_CONTEXT("N = ", n, ", arm ", index, ", state ", state, ", q = ", text(q),
                     ", dq = ", text(dq));
      body(subject, q, dq);
      ++state;
    }
    ++index;
  }
}

TEST(decomposition, generalized_inverses_are_right_inverses_of_j) {
  for_random_states(10, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const Result dc = s.decompose(q, dq, InverseType::dynamically_consistent);
    const Result mp = s.decompose(q, dq, InverseType::moore_penrose);
    REQUIRE(dc.status == Status::ok);
    REQUIRE(mp.status == Status::ok);
    CHECK(dc.valid);
    CHECK(mp.valid);
    CHECK(!dc.regularized);  // exact by default
    CHECK(!mp.regularized);
    CHECK(dc.inverse == InverseType::dynamically_consistent);
    CHECK(mp.inverse == InverseType::moore_penrose);
    const MatrixX identity = MatrixX::Identity(2, 2);
    EXPECT_EIGEN_NEAR(ref.jacobian * dc.jbar, identity, 1e-12);  // J Jbar = I
    EXPECT_EIGEN_NEAR(ref.jacobian * mp.jbar, identity, 1e-12);  // J J+ = I
    EXPECT_EIGEN_NEAR_FLOOR(mp.jbar, ref.pseudo_inverse, 1e-12, 0.0);
    // Jbar = H^-1 J^T M (implied by J Jbar = I and Nbar H^-1 J^T = 0; checked directly too).
    EXPECT_EIGEN_NEAR_FLOOR(dc.jbar, ref.jbar, 1e-10, 0.0);
  });
}

TEST(decomposition, task_inertia_and_mass_inverse) {
  for_random_states(20, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const auto state = s.robot_state(q, dq);
    const int n = s.dof;
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      SCOPED_CONTEXT("inverse ", name(inverse));
      const Result r = s.decompose(q, dq, inverse);
      REQUIRE(r.status == Status::ok);
      EXPECT_EIGEN_NEAR_FLOOR(r.task_inertia, ref.task_inertia, 1e-10, 0.0);  // M for both
      EXPECT_EIGEN_NEAR_FLOOR(r.task_inertia * r.task_inertia_inverse, MatrixX::Identity(2, 2),
                              1e-10, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(r.mass_inverse, ref.mass_inverse, 1e-10, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(r.mass_inverse * ref.mass, MatrixX::Identity(n, n), 1e-10, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(r.mass_inverse_jacobian_t,
                              ref.mass_inverse * ref.jacobian.transpose(), 1e-10, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(r.mass_dot, state.coriolis_matrix + state.coriolis_matrix.transpose(),
                              1e-14, 0.0);
    }
  });
}

TEST(decomposition, null_space_projector_identities) {
  for_random_states(30, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const int n = s.dof;
    const Result dc = s.decompose(q, dq, InverseType::dynamically_consistent);
    const Result mp = s.decompose(q, dq, InverseType::moore_penrose);
    REQUIRE(dc.status == Status::ok);
    REQUIRE(mp.status == Status::ok);
    const MatrixX identity = MatrixX::Identity(n, n);
    const MatrixX hinv_jt = ref.mass_inverse * ref.jacobian.transpose();
    // Nbar = I - Jbar J and N = I - J+ J, both idempotent.
    EXPECT_EIGEN_NEAR_FLOOR(dc.nbar, identity - ref.jbar * ref.jacobian, 1e-10, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(mp.nbar, identity - ref.pseudo_inverse * ref.jacobian, 1e-12, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(dc.nbar * dc.nbar, dc.nbar, 1e-12, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(mp.nbar * mp.nbar, mp.nbar, 1e-12, 1.0);
    // A null-space torque makes no task acceleration: Nbar H^-1 J^T = 0 and J H^-1 Nbar^T = 0
    // (floors: the product of the operand norms, the size of the round-off) ...
    EXPECT_EIGEN_NEAR_FLOOR(dc.nbar * hinv_jt, MatrixX::Zero(n, 2), 1e-12,
                            dc.nbar.norm() * hinv_jt.norm());
    const MatrixX j_hinv = ref.jacobian * ref.mass_inverse;
    EXPECT_EIGEN_NEAR_FLOOR(j_hinv * dc.nbar.transpose(), MatrixX::Zero(2, n), 1e-12,
                            j_hinv.norm() * dc.nbar.norm());
    // ... which the Moore-Penrose projector violates.
    CHECK((mp.nbar * hinv_jt).norm() > 1e-3 * mp.nbar.norm() * hinv_jt.norm());
    CHECK((j_hinv * mp.nbar.transpose()).norm() > 1e-3 * j_hinv.norm() * mp.nbar.norm());
  });
}

TEST(decomposition, null_space_inertia_and_its_reflexive_inverse) {
  for_random_states(40, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const int n = s.dof;
    const Result dc = s.decompose(q, dq, InverseType::dynamically_consistent);
    REQUIRE(dc.status == Status::ok);
    const MatrixX& nbar = dc.nbar;
    const MatrixX& hn = dc.null_space_inertia;
    const MatrixX& hn_plus = dc.null_space_inertia_inverse;
    const double mass_scale = ref.mass.norm();
    const double inverse_scale = ref.mass_inverse.norm();
    // H_n = H - J^T M J = Nbar^T H Nbar.
    const MatrixX reduced = ref.mass - ref.jacobian.transpose() * ref.task_inertia * ref.jacobian;
    EXPECT_EIGEN_NEAR_FLOOR(hn, reduced, 1e-10, mass_scale);
    EXPECT_EIGEN_NEAR_FLOOR(hn, nbar.transpose() * ref.mass * nbar, 1e-10, mass_scale);
    // H_n^+ = Nbar H^-1 Nbar^T = Nbar H^-1 (a reflexive generalized inverse, not pinv(H_n)).
    EXPECT_EIGEN_NEAR_FLOOR(hn_plus, nbar * ref.mass_inverse * nbar.transpose(), 1e-10,
                            inverse_scale);
    EXPECT_EIGEN_NEAR_FLOOR(hn_plus, nbar * ref.mass_inverse, 1e-10, inverse_scale);
    EXPECT_EIGEN_NEAR_FLOOR(hn * hn_plus * hn, hn, 1e-10, mass_scale);
    EXPECT_EIGEN_NEAR_FLOOR(hn_plus * hn * hn_plus, hn_plus, 1e-10, inverse_scale);
    // H_n is symmetric positive semi-definite of rank N - 2.
    EXPECT_EIGEN_NEAR_FLOOR(hn, hn.transpose(), 1e-14, mass_scale);
    const VectorX values = nsforce_test::symmetric_eigenvalues(hn);  // ascending
    CHECK(std::abs(values(0)) < 1e-10 * values(n - 1));
    CHECK(std::abs(values(1)) < 1e-10 * values(n - 1));
    CHECK(values(2) > 1e-8 * values(n - 1));
  });
}

TEST(decomposition, moore_penrose_null_space_inertias) {
  for_random_states(50, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const int n = s.dof;
    const Result mp = s.decompose(q, dq, InverseType::moore_penrose);
    REQUIRE(mp.status == Status::ok);
    const MatrixX projector = MatrixX::Identity(n, n) - ref.pseudo_inverse * ref.jacobian;
    EXPECT_EIGEN_NEAR_FLOOR(mp.null_space_inertia, projector.transpose() * ref.mass * projector,
                            1e-10, ref.mass.norm());
    EXPECT_EIGEN_NEAR_FLOOR(mp.null_space_inertia_inverse,
                            projector * ref.mass_inverse * projector.transpose(), 1e-10,
                            ref.mass_inverse.norm());
  });
}

TEST(decomposition, time_derivatives_match_central_differences_along_the_motion) {
  // Along q(t) = q0 + t dq0 the velocity stays dq0: compare jbar_dot / nbar_dot at (q0, dq0) with
  // (X(q0 + h dq0) - X(q0 - h dq0)) / (2 h), h = kTimeStep, relative kDerivativeTolerance.
  for_random_states(60, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      SCOPED_CONTEXT("inverse ", name(inverse));
      const Result at = s.decompose(q, dq, inverse);
      const Result forward = s.decompose(q + kTimeStep * dq, dq, inverse);
      const Result backward = s.decompose(q - kTimeStep * dq, dq, inverse);
      REQUIRE(at.status == Status::ok);
      REQUIRE(forward.status == Status::ok);
      REQUIRE(backward.status == Status::ok);
      const MatrixX jbar_rate = (forward.jbar - backward.jbar) / (2.0 * kTimeStep);
      const MatrixX nbar_rate = (forward.nbar - backward.nbar) / (2.0 * kTimeStep);
      // Floors far below the typical size of the derivatives (|X| |dq|): in effect relative.
      EXPECT_EIGEN_NEAR_FLOOR(at.jbar_dot, jbar_rate, kDerivativeTolerance,
                              1e-3 * at.jbar.norm() * dq.norm());
      EXPECT_EIGEN_NEAR_FLOOR(at.nbar_dot, nbar_rate, kDerivativeTolerance, 1e-3 * dq.norm());
    }
  });
}

TEST(decomposition, stretched_pose_is_a_factorization_failure) {
  // At q = 0 the arm is stretched along +x: the first row of J vanishes, J H^-1 J^T is singular.
  for (const Subject& s : random_subjects(70)) {
    const int n = s.dof;
    const VectorX stretched = VectorX::Zero(n);
    const VectorX bent = VectorX::LinSpaced(n, 0.4, 0.9);
    const VectorX dq = VectorX::LinSpaced(n, -1.0, 2.0);
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      SCOPED_CONTEXT("N = ", n, ", inverse ", name(inverse));
      const Result r = s.decompose(stretched, dq, inverse);
      CHECK_EQ(r.status, Status::factorization_failed);
      CHECK(!r.valid);
      CHECK_NEAR(r.task_conditioning, 0.0, 1e-12);
      // The same workspace: ok, then failed, then ok again.
      const auto sequence = s.decompose_sequence({bent, stretched, bent}, dq, inverse);
      REQUIRE(sequence.size() == 3);
      CHECK_EQ(sequence[0].status, Status::ok);
      CHECK(sequence[0].valid);
      CHECK_EQ(sequence[1].status, Status::factorization_failed);
      CHECK(!sequence[1].valid);
      CHECK_EQ(sequence[2].status, Status::ok);
      CHECK(sequence[2].valid);
      EXPECT_EIGEN_NEAR_FLOOR(sequence[2].jbar, s.decompose(bent, dq, inverse).jbar, 1e-15, 0.0);
    }
  }
}

TEST(decomposition, status_ok_and_task_conditioning_elsewhere) {
  // No singularity filter here: every random pose (generically non-singular) must be ok.
  nsforce_test::for_each_dof<3, 4, 6>([](auto dof) {
    constexpr int N = decltype(dof)::value;
    std::mt19937 generator(80 + N);
    for (int sample = 0; sample < 20; ++sample) {
      const auto p = nsforce_test::random_parameters(generator, N, sample % 2 == 0);
      const VectorX q = nsforce_test::random_angles(generator, N);
      const VectorX dq = nsforce_test::random_rates(generator, N);
      SCOPED_CONTEXT("N = ", N, ", sample ", sample, ", q = ", text(q));
      const Result r = decompose_default<N>(p, q, dq);
      CHECK_EQ(r.status, Status::ok);
      CHECK(r.valid);
      CHECK(r.inverse == InverseType::dynamically_consistent);
      CHECK(r.task_conditioning > 0.0);
      CHECK(r.task_conditioning <= 1.0);
      const Reference ref = make_reference(make_subject<N>(p), q, dq);
      const MatrixX gram = ref.jacobian * ref.mass_inverse * ref.jacobian.transpose();
      CHECK_NEAR(r.task_conditioning, eigenvalue_ratio(gram), 1e-9);
    }
  });
}

// ---- The optional regularisation (regularization_onset > 0, the controller's choice). ----------

/// R(angle) diag(largest, ratio * largest) R(angle)^T.
nsforce::Matrix2 symmetric_2x2(double angle, double largest, double ratio) {
  nsforce::Matrix2 rotation;
  rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return rotation * nsforce::Vector2(largest, ratio * largest).asDiagonal() * rotation.transpose();
}

TEST(decomposition, regularized_inverse_2x2_follows_its_documented_formula) {
  std::mt19937 generator(90);
  constexpr double kOnset = 0.1;
  for (int sample = 0; sample < 20; ++sample) {
    const double angle = nsforce_test::uniform(generator, -nsforce_test::kPi, nsforce_test::kPi);
    const double largest = nsforce_test::uniform(generator, 0.1, 10.0);
    SCOPED_CONTEXT("sample ", sample, ", angle ", angle, ", largest eigenvalue ", largest);
    const nsforce::Vector2 major(std::cos(angle), std::sin(angle));
    const nsforce::Vector2 minor(-std::sin(angle), std::cos(angle));
    nsforce::Matrix2 inverse;
    bool damped = true;
    // At or above the onset: the exact inverse, not damped.
    const nsforce::Matrix2 regular = symmetric_2x2(angle, largest, 0.5);
    REQUIRE(nsforce::detail::regularized_inverse_2x2(regular, kOnset, inverse, damped));
    CHECK(!damped);
    EXPECT_EIGEN_NEAR_FLOOR(inverse, nsforce_test::inverse(regular), 1e-12, 0.0);
    // Just below: damped, and continuous with the exact inverse.
    const nsforce::Matrix2 edge = symmetric_2x2(angle, largest, kOnset * (1.0 - 1e-8));
    REQUIRE(nsforce::detail::regularized_inverse_2x2(edge, kOnset, inverse, damped));
    CHECK(damped);
    EXPECT_EIGEN_NEAR_FLOOR(inverse, nsforce_test::inverse(edge), 1e-6, 0.0);
    // Well below: A (A^2 + mu^2 I)^-1 with mu^2 = (1 - (r / onset)^2) (onset l_max)^2, bounded by
    // 1 / (2 mu).
    for (const double ratio : {0.03, 1e-6, 0.0}) {
      SCOPED_CONTEXT("ratio ", ratio);
      const nsforce::Matrix2 matrix = symmetric_2x2(angle, largest, ratio);
      REQUIRE(nsforce::detail::regularized_inverse_2x2(matrix, kOnset, inverse, damped));
      CHECK(damped);
      const double mu_sq =
          (1.0 - (ratio / kOnset) * (ratio / kOnset)) * kOnset * kOnset * largest * largest;
      const double smallest = ratio * largest;
      const nsforce::Matrix2 expected =
          largest / (largest * largest + mu_sq) * major * major.transpose() +
          smallest / (smallest * smallest + mu_sq) * minor * minor.transpose();
      EXPECT_EIGEN_NEAR_FLOOR(inverse, expected, 1e-9, 0.0);
      const VectorX values = nsforce_test::symmetric_eigenvalues(inverse);
      CHECK(values.cwiseAbs().maxCoeff() <= (1.0 + 1e-12) / (2.0 * std::sqrt(mu_sq)));
    }
    // Singular: zero along the singular direction. Without regularisation it fails.
    const nsforce::Matrix2 singular = symmetric_2x2(angle, largest, 0.0);
    REQUIRE(nsforce::detail::regularized_inverse_2x2(singular, kOnset, inverse, damped));
    EXPECT_EIGEN_NEAR_FLOOR(inverse * minor, nsforce::Vector2::Zero(), 1e-9, 1.0 / largest);
    CHECK(
        !nsforce::detail::regularized_inverse_2x2(nsforce::Matrix2::Zero(), 0.0, inverse, damped));
  }
}

TEST(decomposition, regularization_is_inactive_above_its_onset_and_continuous_at_it) {
  for_random_states(100, [](const Subject& s, const VectorX& q, const VectorX& dq) {
    const Reference ref = make_reference(s, q, dq);
    const double task_ratio =
        eigenvalue_ratio(ref.jacobian * ref.mass_inverse * ref.jacobian.transpose());
    const double gram_ratio = eigenvalue_ratio(ref.jacobian * ref.jacobian.transpose());
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      SCOPED_CONTEXT("inverse ", name(inverse));
      const double ratio = inverse == InverseType::dynamically_consistent
                               ? task_ratio
                               : std::min(task_ratio, gram_ratio);
      const Result exact = s.decompose(q, dq, inverse);
      const Result above = s.decompose_with_onset(q, dq, inverse, 0.5 * ratio);
      REQUIRE(exact.status == Status::ok);
      REQUIRE(above.status == Status::ok);
      CHECK(!above.regularized);
      EXPECT_EIGEN_NEAR_FLOOR(above.jbar, exact.jbar, 1e-14, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(above.task_inertia, exact.task_inertia, 1e-14, 0.0);
      const Result edge = s.decompose_with_onset(q, dq, inverse, ratio * (1.0 + 1e-8));
      REQUIRE(edge.status == Status::ok);
      CHECK(edge.regularized);
      EXPECT_EIGEN_NEAR_FLOOR(edge.jbar, exact.jbar, 1e-6, 0.0);
      EXPECT_EIGEN_NEAR_FLOOR(edge.task_inertia, exact.task_inertia, 1e-6, 0.0);
    }
  });
}

TEST(decomposition, regularization_bounds_the_stretched_pose) {
  // q = 0: J = [0 ... 0; L_1 ... L_N] (suffix sums of the lengths), so J H^-1 J^T = diag(0, a) and
  // J J^T = diag(0, g): the damped inverses are diag(0, 1 / (a (1 + r^2))) and diag(0, 1 / (g (1 +
  // r^2))) for onset r, and M and Jbar stay finite.
  constexpr double kOnset = 0.01;
  for (const Subject& s : random_subjects(110)) {
    const int n = s.dof;
    const VectorX stretched = VectorX::Zero(n);
    const VectorX dq = VectorX::LinSpaced(n, 1.0, -2.0);
    const auto state = s.robot_state(stretched, dq);
    const MatrixX& jac = state.jacobian;
    const MatrixX mass_inverse = nsforce_test::inverse(state.mass_matrix);
    REQUIRE(jac.row(0).isZero(0.0));
    const double a = (jac * mass_inverse * jac.transpose())(1, 1);
    const double g = (jac * jac.transpose())(1, 1);
    MatrixX task_inertia = MatrixX::Zero(2, 2);
    task_inertia(1, 1) = 1.0 / (a * (1.0 + kOnset * kOnset));
    MatrixX gram_inverse = MatrixX::Zero(2, 2);
    gram_inverse(1, 1) = 1.0 / (g * (1.0 + kOnset * kOnset));
    for (const InverseType inverse :
         {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
      SCOPED_CONTEXT("N = ", n, ", inverse ", name(inverse));
      const Result r = s.decompose_with_onset(stretched, dq, inverse, kOnset);
      CHECK_EQ(r.status, Status::ok);
      CHECK(r.valid);
      CHECK(r.regularized);
      EXPECT_EIGEN_NEAR_FLOOR(r.task_inertia, task_inertia, 1e-12, 0.0);
      const MatrixX jbar = inverse == InverseType::dynamically_consistent
                               ? MatrixX(mass_inverse * jac.transpose() * task_inertia)
                               : MatrixX(jac.transpose() * gram_inverse);
      EXPECT_EIGEN_NEAR_FLOOR(r.jbar, jbar, 1e-12, 0.0);
      CHECK(r.jbar_dot.allFinite());
      CHECK(r.nbar_dot.allFinite());
      CHECK(r.null_space_inertia.allFinite());
    }
  }
}

}  // namespace
