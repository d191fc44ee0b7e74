// nsforce: the controller's configuration: gains (eq. 16, 17), null-space law, safe mode, input
// and output limits, each with its validate().
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "nsforce/symmetric_eigen.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

namespace detail {
/// The default gains of an M-dimensional task (Kp, Kv, Kf; 1/s^2, 1/s, m/(N s^2)). The planar
/// position task (M = 2) has the paper experiment's: position control along x, force control along
/// y. Any other task: position control on every row (Kp = 2500 I, Kv = 100 I, critically damped),
/// no force control (Kf = 0).
template <int M>
MatrixMM<M> default_kp() {
  if constexpr (M == kTaskDim) {
    return (Matrix2() << 2500.0, 0.0, 0.0, 0.0).finished();
  } else {
    return 2500.0 * MatrixMM<M>::Identity();
  }
}
template <int M>
MatrixMM<M> default_kv() {
  if constexpr (M == kTaskDim) {
    return (Matrix2() << 100.0, 0.0, 0.0, 120.0).finished();
  } else {
    return 100.0 * MatrixMM<M>::Identity();
  }
}
template <int M>
MatrixMM<M> default_kf() {
  if constexpr (M == kTaskDim) {
    return (Matrix2() << 0.0, 0.0, 0.0, 1.0).finished();
  } else {
    return MatrixMM<M>::Zero();
  }
}
}  // namespace detail

/// Task-space gains of eq. (16) and the null-space damping kn of eq. (17) for an M-dimensional
/// task. The task gains are M x M (task-space), not n x n as the paper prints them
/// (docs/method.md#corrections-to-the-paper, item 2). `Kp`, `Kf` symmetric positive semi-definite,
/// `Kv` symmetric positive definite, `kn >= 0`. Units: Kp 1/s^2, Kv 1/s, Kf m/(N s^2) (rad/(N m
/// s^2) on the rows of a moment), kn 1/s.
template <int M>
struct ControllerGainsOf {
  MatrixMM<M> kp = detail::default_kp<M>();
  MatrixMM<M> kv = detail::default_kv<M>();
  MatrixMM<M> kf = detail::default_kf<M>();
  double kn = 5.0;

  /// Throws std::invalid_argument naming the gain and showing its value and why it is refused:
  /// `gains.kp must be symmetric positive semi-definite, got [[1, 0], [0, -1]] (eigenvalues -1,
  /// 1)`.
  void validate(const std::string& name = "gains") const;
};

/// The planar position task's gains (2 x 2).
using ControllerGains = ControllerGainsOf<kTaskDim>;

namespace detail {

template <int M>
bool symmetric_gain(const MatrixMM<M>& m) noexcept {
  const double tolerance = 1e-12 * (1.0 + m.cwiseAbs().maxCoeff());
  for (int i = 0; i < M; ++i) {
    for (int j = 0; j < i; ++j) {
      if (!(std::abs(m(i, j) - m(j, i)) <= tolerance)) return false;
    }
  }
  return true;
}
/// The ascending eigenvalues of m / max|m_ij| (a symmetric, finite m; no allocation). NaN where
/// they cannot be found, so that every comparison with them refuses the gain.
template <int M>
VectorM<M> unit_eigenvalues(const MatrixMM<M>& m, double scale) noexcept {
  const MatrixMM<M> unit = m / scale;
  VectorM<M> values;
  if (!symmetric_eigen<M>(unit, values))
    values.setConstant(std::numeric_limits<double>::quiet_NaN());
  return values;
}
// Both tests work on m / max|m_ij|, so they are scale-free: neither the determinant's round-off
// (about 1e-16 max^2 for a rank-one gain k v v^T along a tilted direction) nor its underflow or
// overflow (1e-300 I, 1e300 I) decides. The 2 x 2 case uses the closed forms.
template <int M>
bool positive_semidefinite_gain(const MatrixMM<M>& m) noexcept {
  const double scale = m.cwiseAbs().maxCoeff();
  if (scale == 0.0) return true;
  const double tolerance = 1e-12 * (1.0 + scale) / scale;
  // The diagonal is given, not computed: a negative entry is the user's, refused exactly.
  if ((m.diagonal().array() < 0.0).any()) return false;
  if constexpr (M == 2) {
    const MatrixMM<M> unit = m / scale;
    return unit(0, 0) * unit(1, 1) - unit(0, 1) * unit(1, 0) >= -tolerance;
  } else {
    return unit_eigenvalues<M>(m, scale)(0) >= -tolerance;
  }
}
template <int M>
bool positive_definite_gain(const MatrixMM<M>& m) noexcept {
  const double scale = m.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return false;
  const MatrixMM<M> unit = m / scale;
  if constexpr (M == 2) {
    return unit(0, 0) > 0.0 && unit(0, 0) * unit(1, 1) - unit(0, 1) * unit(1, 0) > 0.0;
  } else {
    return (unit.diagonal().array() > 0.0).all() && unit_eigenvalues<M>(m, scale)(0) > 0.0;
  }
}

/// Why gains are refused: `message` is the whole message under the default name (a static
/// string: no allocation; nullptr when the gains are valid), `field` and `what` its parts, and
/// `matrix` the refused gain matrix (nullptr when it is kn).
template <int M>
struct GainsProblem {
  const char* message = nullptr;
  const char* field = nullptr;
  const char* what = nullptr;
  const MatrixMM<M>* matrix = nullptr;
};

template <int M>
GainsProblem<M> find_gains_problem(const ControllerGainsOf<M>& gains) noexcept {
  if (!gains.kp.allFinite()) return {"gains.kp must be finite", "kp", "finite", &gains.kp};
  if (!gains.kv.allFinite()) return {"gains.kv must be finite", "kv", "finite", &gains.kv};
  if (!gains.kf.allFinite()) return {"gains.kf must be finite", "kf", "finite", &gains.kf};
  if (!symmetric_gain<M>(gains.kp) || !positive_semidefinite_gain<M>(gains.kp)) {
    return {"gains.kp must be symmetric positive semi-definite", "kp",
            "symmetric positive semi-definite", &gains.kp};
  }
  if (!symmetric_gain<M>(gains.kv) || !positive_definite_gain<M>(gains.kv)) {
    return {"gains.kv must be symmetric positive definite", "kv", "symmetric positive definite",
            &gains.kv};
  }
  if (!symmetric_gain<M>(gains.kf) || !positive_semidefinite_gain<M>(gains.kf)) {
    return {"gains.kf must be symmetric positive semi-definite", "kf",
            "symmetric positive semi-definite", &gains.kf};
  }
  if (!std::isfinite(gains.kn) || gains.kn < 0.0) {
    return {"gains.kn must be finite and >= 0", "kn", "finite and >= 0", nullptr};
  }
  return {};
}

/// Why gains are refused, or nullptr when they are valid (no allocation: static strings).
template <int M>
const char* gains_problem(const ControllerGainsOf<M>& gains) noexcept {
  return find_gains_problem<M>(gains).message;
}

/// The whole message of a refused gain under `name`: the problem, the refused value
/// (`[[a, b], [c, d]]` for a matrix, `x` for kn) and, for a finite matrix, why:
/// `(not symmetric: b != c)` (the first asymmetric pair) or `(eigenvalues l1, l2, ...)`
/// (ascending). Construction only (allocates).
template <int M>
std::string gains_message(const ControllerGainsOf<M>& gains, const GainsProblem<M>& problem,
                          const std::string& name = "gains") {
  std::string text = field_name(name, problem.field) + " must be " + problem.what + ", got ";
  if (problem.matrix == nullptr) return text + format_number(gains.kn);
  const MatrixMM<M>& m = *problem.matrix;
  text += format_matrix(m);
  if (!m.allFinite()) return text;
  if (!symmetric_gain<M>(m)) {
    for (int i = 0; i < M; ++i) {
      for (int j = i + 1; j < M; ++j) {
        if (!(std::abs(m(i, j) - m(j, i)) <= 1e-12 * (1.0 + m.cwiseAbs().maxCoeff()))) {
          return text + " (not symmetric: " + format_number(m(i, j)) +
                 " != " + format_number(m(j, i)) + ")";
        }
      }
    }
  }
  VectorM<M> values;
  if constexpr (M == 2) {
    // Eigenvalues of the symmetric matrix from its lower triangle, mean -/+ radius.
    const double mean = 0.5 * (m(0, 0) + m(1, 1));
    const double radius = std::hypot(0.5 * (m(0, 0) - m(1, 1)), m(1, 0));
    values << mean - radius, mean + radius;
  } else {
    if (!symmetric_eigen<M>(m, values)) return text;
  }
  text += " (eigenvalues ";
  for (int i = 0; i < M; ++i) text += (i > 0 ? ", " : "") + format_number(values(i));
  return text + ")";
}

}  // namespace detail

template <int M>
void ControllerGainsOf<M>::validate(const std::string& name) const {
  if (const detail::GainsProblem<M> problem = detail::find_gains_problem<M>(*this);
      problem.message) {
    throw std::invalid_argument(detail::gains_message<M>(*this, problem, name));
  }
}

/// Null-space law: the paper's velocity controller (eq. 17), a joint-posture PD projected with
/// Nbar^T (what most peer libraries do), or none (phi = 0).
enum class NullSpaceLaw : std::uint8_t { velocity = 0, posture = 1, none = 2 };

/// What the step returns when it cannot compute the control law (invalid input, failed
/// factorisation): zero torque; damping `-d dq_last` from the last valid velocity (zero before any
/// valid cycle); or the last valid torque for at most `hold_cycles` cycles, then damping.
enum class SafeMode : std::uint8_t { zero = 0, damping = 1, hold = 2 };

/// Magnitudes beyond which an input counts as invalid (documented per field; all > 0).
struct InputLimits {
  double joint_angle = 1e3;     ///< |q_i| (rad)
  double joint_velocity = 1e3;  ///< |dq_i| (rad/s)
  double position = 1e3;        ///< |x_d| components (m)
  double velocity = 1e3;        ///< |xd_d| components (m/s)
  double acceleration = 1e6;    ///< |xdd_d| components (m/s^2)
  double force = 1e6;           ///< |F_d|, |F_E| components (N)

  /// Throws std::invalid_argument naming the field unless every limit is positive (inf allowed).
  void validate(const std::string& name = "input_limits") const {
    const auto positive = [&name](double value, const char* field) {
      detail::require(value > 0.0, detail::field_name(name, field), -1, "positive", value);
    };
    positive(joint_angle, "joint_angle");
    positive(joint_velocity, "joint_velocity");
    positive(position, "position");
    positive(velocity, "velocity");
    positive(acceleration, "acceleration");
    positive(force, "force");
  }
};

/// Configuration that is not a gain: variants, rate, posture law, singularity handling, safe mode,
/// input limits and output limits.
template <int N>
struct ControllerOptions {
  ControllerOptions() : ControllerOptions(default_joints<N>) {}
  /// The defaults for an arm of `joints` joints (N, or its count for kRuntimeJoints): posture 0,
  /// no torque or torque-rate limit.
  explicit ControllerOptions(int joints)
      : posture(VectorN<N>::Zero(joints)),
        torque_limit(VectorN<N>::Constant(joints, std::numeric_limits<double>::infinity())),
        torque_rate_limit(VectorN<N>::Constant(joints, std::numeric_limits<double>::infinity())) {}

  InverseType inverse = InverseType::dynamically_consistent;
  NullSpaceLaw null_space_law = NullSpaceLaw::velocity;
  double control_period = 1e-3;  ///< s (used by the torque-rate limit)
  /// Posture law: tau_0 = posture_stiffness (posture - q) - posture_damping dq, projected by
  /// Nbar^T.
  VectorN<N> posture;
  double posture_stiffness = 20.0;  ///< N m / rad
  double posture_damping = 2.0;     ///< N m s / rad
  /// Status::near_singular is raised when sigma_min / sigma_max of J H^-1 J^T falls below this.
  double singularity_warning = 5e-2;
  /// Below this ratio the eigenvalues of J H^-1 J^T are clamped before inversion (0: never). Must
  /// not exceed singularity_warning, so the warning comes before the regularisation.
  double regularization_onset = 3e-2;
  SafeMode safe_mode = SafeMode::zero;
  double safe_damping = 1.0;  ///< d of the damping safe torque (N m s / rad)
  int hold_cycles = 10;       ///< cycles the hold mode keeps the last valid torque
  InputLimits input_limits{};
  /// Per-joint |tau_i| limit (N m); +inf = off.
  VectorN<N> torque_limit;
  /// Per-joint |tau_i - tau_prev_i| / control_period limit (N m / s); +inf = off.
  VectorN<N> torque_rate_limit;

  /// Throws std::invalid_argument naming the field (bare names by default: `posture_stiffness`,
  /// `torque_limit[2]`, `input_limits.force`) and the value, or the per-joint vector that does
  /// not have `joints` entries (the arm's joint count; N by default).
  void validate(const std::string& name = "", int joints = default_joints<N>) const {
    const auto field = [&name](const char* field_name) {
      return detail::field_name(name, field_name);
    };
    // Enumerators set by a cast (from a configuration integer, or pybind11 enums, which accept
    // any integer) must name a case: an unknown one would silently match no branch of the step.
    detail::require(static_cast<int>(inverse) <= 1, field("inverse"), -1,
                    "dynamically_consistent (0) or moore_penrose (1)", static_cast<int>(inverse));
    detail::require(static_cast<int>(null_space_law) <= 2, field("null_space_law"), -1,
                    "velocity (0), posture (1) or none (2)", static_cast<int>(null_space_law));
    detail::require(static_cast<int>(safe_mode) <= 2, field("safe_mode"), -1,
                    "zero (0), damping (1) or hold (2)", static_cast<int>(safe_mode));
    detail::require(detail::is_positive_finite(control_period), field("control_period"), -1,
                    "positive and finite", control_period);
    detail::require_joint_entries(posture, joints, field("posture"));
    detail::require_joint_entries(torque_limit, joints, field("torque_limit"));
    detail::require_joint_entries(torque_rate_limit, joints, field("torque_rate_limit"));
    detail::require_each(posture, detail::is_finite, field("posture"), "finite");
    const auto positive = [](double value) { return value > 0.0; };
    detail::require_each(torque_limit, positive, field("torque_limit"), "positive (inf = off)");
    detail::require_each(torque_rate_limit, positive, field("torque_rate_limit"),
                         "positive (inf = off)");
    detail::require(detail::is_non_negative_finite(posture_stiffness), field("posture_stiffness"),
                    -1, "finite and non-negative", posture_stiffness);
    detail::require(detail::is_non_negative_finite(posture_damping), field("posture_damping"), -1,
                    "finite and non-negative", posture_damping);
    detail::require(std::isfinite(singularity_warning) && singularity_warning >= 0.0 &&
                        singularity_warning < 1.0,
                    field("singularity_warning"), -1, "in [0, 1)", singularity_warning);
    detail::require(std::isfinite(regularization_onset) && regularization_onset >= 0.0 &&
                        regularization_onset <= singularity_warning,
                    field("regularization_onset"), -1, "in [0, singularity_warning]",
                    regularization_onset);
    detail::require(detail::is_non_negative_finite(safe_damping), field("safe_damping"), -1,
                    "finite and non-negative", safe_damping);
    detail::require(hold_cycles >= 0, field("hold_cycles"), -1, "non-negative", hold_cycles);
    input_limits.validate(field("input_limits"));
  }
};

}  // namespace nsforce
