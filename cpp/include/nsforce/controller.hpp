// nsforce: the paper's force / impedance controller with null-space dynamics (eq. 11, 16, 17).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "nsforce/decomposition.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// Task-space gains of eq. (16) (2 x 2 each, not n x n: design slip 2) and the null-space damping kn
/// of eq. (17). `Kp`, `Kf` symmetric positive semi-definite, `Kv` symmetric positive definite,
/// `kn >= 0`. Units: Kp 1/s^2, Kv 1/s, Kf m/(N s^2), kn 1/s.
struct ControllerGains {
  Matrix2 kp = (Matrix2() << 2500.0, 0.0, 0.0, 0.0).finished();
  Matrix2 kv = (Matrix2() << 100.0, 0.0, 0.0, 120.0).finished();
  Matrix2 kf = (Matrix2() << 0.0, 0.0, 0.0, 1.0).finished();
  double kn = 5.0;
};

namespace detail {

inline bool symmetric_2x2(const Matrix2& m) noexcept {
  return std::abs(m(0, 1) - m(1, 0)) <= 1e-12 * (1.0 + m.cwiseAbs().maxCoeff());
}
// Both tests work on m / max|m_ij|, so they are scale-free: neither the determinant's round-off
// (about 1e-16 max^2 for a rank-one gain k v v^T along a tilted direction) nor its underflow or
// overflow (1e-300 I, 1e300 I) decides.
inline bool positive_semidefinite_2x2(const Matrix2& m) noexcept {
  const double scale = m.cwiseAbs().maxCoeff();
  if (scale == 0.0) return true;
  const Matrix2 unit = m / scale;
  const double tolerance = 1e-12 * (1.0 + scale) / scale;
  // The diagonal is given, not computed: a negative entry is the user's, refused exactly.
  return unit(0, 0) >= 0.0 && unit(1, 1) >= 0.0 &&
         unit(0, 0) * unit(1, 1) - unit(0, 1) * unit(1, 0) >= -tolerance;
}
inline bool positive_definite_2x2(const Matrix2& m) noexcept {
  const double scale = m.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return false;
  const Matrix2 unit = m / scale;
  return unit(0, 0) > 0.0 && unit(0, 0) * unit(1, 1) - unit(0, 1) * unit(1, 0) > 0.0;
}

/// Why gains are refused: the message (a static string: no allocation) and the refused gain
/// matrix (nullptr when it is kn); `message` is nullptr when the gains are valid.
struct GainsProblem {
  const char* message = nullptr;
  const Matrix2* matrix = nullptr;
};

inline GainsProblem find_gains_problem(const ControllerGains& gains) noexcept {
  if (!gains.kp.allFinite()) return {"gains.kp must be finite", &gains.kp};
  if (!gains.kv.allFinite()) return {"gains.kv must be finite", &gains.kv};
  if (!gains.kf.allFinite()) return {"gains.kf must be finite", &gains.kf};
  if (!symmetric_2x2(gains.kp) || !positive_semidefinite_2x2(gains.kp))
    return {"gains.kp must be symmetric positive semi-definite", &gains.kp};
  if (!symmetric_2x2(gains.kv) || !positive_definite_2x2(gains.kv))
    return {"gains.kv must be symmetric positive definite", &gains.kv};
  if (!symmetric_2x2(gains.kf) || !positive_semidefinite_2x2(gains.kf))
    return {"gains.kf must be symmetric positive semi-definite", &gains.kf};
  if (!std::isfinite(gains.kn) || gains.kn < 0.0) return {"gains.kn must be finite and >= 0"};
  return {};
}

/// Why gains are refused, or nullptr when they are valid (no allocation: static strings).
inline const char* gains_problem(const ControllerGains& gains) noexcept {
  return find_gains_problem(gains).message;
}

/// The problem followed by the refused value: ", got [[a, b], [c, d]]" for a matrix, ", got x"
/// for kn. For construction only (allocates).
inline std::string gains_message(const ControllerGains& gains, const GainsProblem& problem) {
  std::ostringstream out;
  out.precision(17);
  out << problem.message << ", got ";
  if (problem.matrix == nullptr) {
    out << gains.kn;
  } else {
    const Matrix2& m = *problem.matrix;
    out << "[[" << m(0, 0) << ", " << m(0, 1) << "], [" << m(1, 0) << ", " << m(1, 1) << "]]";
  }
  return out.str();
}

}  // namespace detail

/// The task reference at one instant: desired TCP position (m), velocity (m/s), acceleration
/// (m/s^2) and the desired force F_d (N) the TCP exerts on the environment.
struct TaskReference {
  Vector2 position = Vector2::Zero();
  Vector2 velocity = Vector2::Zero();
  Vector2 acceleration = Vector2::Zero();
  Vector2 force = Vector2::Zero();
};

/// Null-space law (design section 4): the paper's velocity controller (eq. 17), a joint-posture PD
/// projected with Nbar^T (what most peer libraries do), or none (phi = 0).
enum class NullSpaceLaw : std::uint8_t { velocity = 0, posture = 1, none = 2 };

/// What the step returns when it cannot compute the control law (invalid input, failed
/// factorisation): zero torque; damping `-d qd_last` from the last valid velocity (zero before any
/// valid cycle); or the last valid torque for at most `hold_cycles` cycles, then damping.
enum class SafeMode : std::uint8_t { zero = 0, damping = 1, hold = 2 };

/// Magnitudes beyond which an input counts as invalid (documented per field; all > 0).
struct InputLimits {
  double joint_angle = 1e3;     ///< |q_i| (rad)
  double joint_velocity = 1e3;  ///< |qd_i| (rad/s)
  double position = 1e3;        ///< |x_d| components (m)
  double velocity = 1e3;        ///< |xd_d| components (m/s)
  double acceleration = 1e6;    ///< |xdd_d| components (m/s^2)
  double force = 1e6;           ///< |F_d|, |F_E| components (N)
};

/// Configuration that is not a gain: variants, rate, posture law, singularity handling, safe mode,
/// input limits and output limits.
template <int N>
struct ControllerOptions {
  InverseType inverse = InverseType::dynamically_consistent;
  NullSpaceLaw null_space_law = NullSpaceLaw::velocity;
  double control_period = 1e-3;  ///< s (used by the torque-rate limit)
  /// Posture law: tau_0 = posture_stiffness (posture - q) - posture_damping qd, projected by Nbar^T.
  VectorN<N> posture = VectorN<N>::Zero();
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
  VectorN<N> torque_limit = VectorN<N>::Constant(std::numeric_limits<double>::infinity());
  /// Per-joint |tau_i - tau_prev_i| / control_period limit (N m / s); +inf = off.
  VectorN<N> torque_rate_limit = VectorN<N>::Constant(std::numeric_limits<double>::infinity());

  void validate() const {
    // Enumerators set by a cast (from a configuration integer, or pybind11 enums, which accept
    // any integer) must name a case: an unknown one would silently match no branch of the step.
    detail::require(static_cast<int>(inverse) <= 1, "inverse", -1,
                    "dynamically_consistent (0) or moore_penrose (1)", static_cast<int>(inverse));
    detail::require(static_cast<int>(null_space_law) <= 2, "null_space_law", -1,
                    "velocity (0), posture (1) or none (2)", static_cast<int>(null_space_law));
    detail::require(static_cast<int>(safe_mode) <= 2, "safe_mode", -1,
                    "zero (0), damping (1) or hold (2)", static_cast<int>(safe_mode));
    detail::require(std::isfinite(control_period) && control_period > 0.0, "control_period", -1,
                    "positive and finite", control_period);
    for (int i = 0; i < N; ++i) {
      detail::require(std::isfinite(posture(i)), "posture", i, "finite", posture(i));
      detail::require(torque_limit(i) > 0.0, "torque_limit", i, "positive (inf = off)",
                      torque_limit(i));
      detail::require(torque_rate_limit(i) > 0.0, "torque_rate_limit", i, "positive (inf = off)",
                      torque_rate_limit(i));
    }
    detail::require(std::isfinite(posture_stiffness) && posture_stiffness >= 0.0,
                    "posture_stiffness", -1, "finite and non-negative", posture_stiffness);
    detail::require(std::isfinite(posture_damping) && posture_damping >= 0.0, "posture_damping", -1,
                    "finite and non-negative", posture_damping);
    detail::require(std::isfinite(singularity_warning) && singularity_warning >= 0.0 &&
                        singularity_warning < 1.0,
                    "singularity_warning", -1, "in [0, 1)", singularity_warning);
    detail::require(std::isfinite(regularization_onset) && regularization_onset >= 0.0 &&
                        regularization_onset <= singularity_warning,
                    "regularization_onset", -1, "in [0, singularity_warning]",
                    regularization_onset);
    detail::require(std::isfinite(safe_damping) && safe_damping >= 0.0, "safe_damping", -1,
                    "finite and non-negative", safe_damping);
    detail::require(hold_cycles >= 0, "hold_cycles", -1, "non-negative", hold_cycles);
    const InputLimits& l = input_limits;
    detail::require(l.joint_angle > 0.0, "input_limits.joint_angle", -1, "positive", l.joint_angle);
    detail::require(l.joint_velocity > 0.0, "input_limits.joint_velocity", -1, "positive",
                    l.joint_velocity);
    detail::require(l.position > 0.0, "input_limits.position", -1, "positive", l.position);
    detail::require(l.velocity > 0.0, "input_limits.velocity", -1, "positive", l.velocity);
    detail::require(l.acceleration > 0.0, "input_limits.acceleration", -1, "positive",
                    l.acceleration);
    detail::require(l.force > 0.0, "input_limits.force", -1, "positive", l.force);
  }
};

/// What one controller step produced: the joint torque and diagnostics (all at the step's state).
template <int N>
struct ControlCommand {
  VectorN<N> torque = VectorN<N>::Zero();               ///< tau (N m)
  Status status = Status::ok;                           ///< what happened in this step
  Vector2 task_acceleration = Vector2::Zero();          ///< xdd_c (m/s^2), eq. (16)
  VectorN<N> null_space_velocity = VectorN<N>::Zero();  ///< phid (rad/s), eq. (27)
  VectorN<N> null_space_acceleration = VectorN<N>::Zero();  ///< phidd (rad/s^2)
  VectorN<N> null_space_error = VectorN<N>::Zero();     ///< en_dot = Nbar (phid - qd) (rad/s)
  double task_conditioning = 0.0;                       ///< sigma_min/sigma_max of J H^-1 J^T
  double manipulability = 0.0;                          ///< w at the step's state (m^2)
};

/// The paper's controller (eq. 11 with 16 and 17, corrected in design section 2):
/// \code
///   xdd_c  = xdd_d + Kv (xd_d - J qd) + Kp (x_d - x) + Kf (F_d - F_E)
///   en_dot = Nbar (phid - qd)
///   phi    = Nbar phidd + Nbar_dot phid + kn en_dot + H^-1 C en_dot
///   tau    = J^T M (xdd_c - Jdot qd) + Nbar^T H (phi + Jbar_dot J qd) + C qd + g + J^T F_E
/// \endcode
/// with `phid = k_o Nbar H^-1 psi` (eq. 27) and `phidd` its exact rate along qd. The Moore-Penrose
/// variant uses J+ for Nbar, Nbar_dot, Jbar_dot and en_dot only; phid and phidd stay dynamically
/// consistent, so a comparison isolates the projection.
///
/// Construction validates and throws std::invalid_argument; step() is noexcept and allocation-free.
template <int N>
class Controller {
 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;

  Controller(const PlanarRobot<N>& robot, const ControllerGains& gains,
             const SecondaryTask& secondary, const ControllerOptions<N>& options = {})
      : robot_(robot), gains_(gains), secondary_(secondary), options_(options) {
    if (const detail::GainsProblem problem = detail::find_gains_problem(gains); problem.message) {
      throw std::invalid_argument(detail::gains_message(gains, problem));
    }
    secondary.validate();
    options.validate();
  }

  const PlanarRobot<N>& robot() const noexcept { return robot_; }
  const ControllerGains& gains() const noexcept { return gains_; }
  const SecondaryTask& secondary() const noexcept { return secondary_; }
  const ControllerOptions<N>& options() const noexcept { return options_; }
  const ControlCommand<N>& command() const noexcept { return command_; }

  /// Replaces the gains if they are valid (returns Status::ok); otherwise keeps the old gains and
  /// returns Status::invalid_input. noexcept, no allocation.
  Status set_gains(const ControllerGains& gains) noexcept {
    if (detail::gains_problem(gains) != nullptr) return Status::invalid_input;
    gains_ = gains;
    return Status::ok;
  }

  /// Forgets the history: no last valid velocity or torque; the rate limiter starts from
  /// `applied_torque` (the torque the drives apply now; zero by default), so the first command
  /// after a reset is bumpless.
  void reset() noexcept { reset(Vector::Zero()); }
  void reset(const Vector& applied_torque) noexcept {
    command_ = ControlCommand<N>{};
    previous_output_ = applied_torque.allFinite() ? applied_torque : Vector::Zero();
    last_valid_velocity_.setZero();
    last_valid_torque_.setZero();
    has_valid_velocity_ = false;
    has_valid_torque_ = false;
    invalid_cycles_ = 0;
  }

  /// One control step at the measured state (q, qd) with the measured TCP force F_E (the force the
  /// robot exerts on the environment, N). Writes and returns the command; never throws, never
  /// allocates.
  ///
  /// Input that is not finite or beyond `input_limits` gives the safe torque of `safe_mode` with
  /// Status::invalid_input (nothing is repaired); a failed factorisation gives the safe torque with
  /// Status::factorization_failed. J H^-1 J^T below `singularity_warning` sets
  /// Status::near_singular; below `regularization_onset` its inverse is regularised. The torque
  /// and torque-rate limits are applied last (Status::saturated when active).
  const ControlCommand<N>& step(const Vector& q, const Vector& qd, const TaskReference& reference,
                                const Vector2& measured_force) noexcept {
    ControlCommand<N>& out = command_;
    out.status = Status::ok;
    if (!input_valid(q, qd, reference, measured_force)) {
      // Nothing was computed at this state: no diagnostics left over from the last valid step.
      out = ControlCommand<N>{};
      out.status = Status::invalid_input;
      return finish_with_safe_torque(out);
    }
    last_valid_velocity_ = qd;
    has_valid_velocity_ = true;
    const Status law_status = control_law(q, qd, reference, measured_force, out);
    out.status |= law_status;
    if (has(law_status, Status::factorization_failed)) return finish_with_safe_torque(out);
    invalid_cycles_ = 0;
    last_valid_torque_ = out.torque;
    has_valid_torque_ = true;
    limit_output(out);
    return out;
  }

  /// phid(q) = k_o Nbar H^-1 psi(q) (eq. 27 without its Jbar xdot term), dynamically consistent.
  /// Returns zeros where the decomposition does not exist.
  Vector desired_null_space_velocity(const Vector& q) noexcept {
    robot_.compute(q, Vector::Zero(), data_);
    if (consistent_.compute(data_) != Status::ok) return Vector::Zero();
    ControlCommand<N> scratch;
    null_space_references(scratch, false);
    return scratch.null_space_velocity;
  }

  /// phidd = d/dt phid(q(t)) = (d phid / dq) qd, exact.
  Vector desired_null_space_acceleration(const Vector& q, const Vector& qd) noexcept {
    robot_.compute(q, qd, data_);
    if (consistent_.compute(data_) != Status::ok) return Vector::Zero();
    ControlCommand<N> scratch;
    null_space_references(scratch, true);
    return scratch.null_space_acceleration;
  }

 private:
  bool input_valid(const Vector& q, const Vector& qd, const TaskReference& reference,
                   const Vector2& measured_force) const noexcept {
    const InputLimits& l = options_.input_limits;
    // `|v| <= limit` is false for NaN, so each check rejects non-finite values too.
    auto within = [](const auto& values, double limit) {
      return (values.array().abs() <= limit).all();
    };
    return within(q, l.joint_angle) && within(qd, l.joint_velocity) &&
           within(reference.position, l.position) && within(reference.velocity, l.velocity) &&
           within(reference.acceleration, l.acceleration) && within(reference.force, l.force) &&
           within(measured_force, l.force);
  }

  /// The safe torque of the configured mode, then the output limits.
  const ControlCommand<N>& finish_with_safe_torque(ControlCommand<N>& out) noexcept {
    if (invalid_cycles_ < std::numeric_limits<int>::max()) ++invalid_cycles_;
    Vector& tau = out.torque;
    const Vector damping = -options_.safe_damping * last_valid_velocity_;
    switch (options_.safe_mode) {
      case SafeMode::zero:
        tau.setZero();
        break;
      case SafeMode::damping:
        tau = has_valid_velocity_ ? damping : Vector::Zero();
        break;
      case SafeMode::hold:
        if (has_valid_torque_ && invalid_cycles_ <= options_.hold_cycles) {
          tau = last_valid_torque_;
        } else {
          tau = has_valid_velocity_ ? damping : Vector::Zero();
        }
        break;
    }
    limit_output(out);
    return out;
  }

  /// |tau_i - tau_prev_i| <= rate_i dt, then |tau_i| <= tau_max_i. The magnitude is clamped last,
  /// so it always holds; the rate limit holds too whenever tau_prev obeys the magnitude limit,
  /// i.e. always except after reset(applied_torque) beyond it, where the first command jumps to
  /// the limit (the actuators' protection wins over bumplessness).
  void limit_output(ControlCommand<N>& out) noexcept {
    Vector& tau = out.torque;
    bool saturated = false;
    for (int i = 0; i < N; ++i) {
      const double step_limit = options_.torque_rate_limit(i) * options_.control_period;
      const double rate_limited = std::min(std::max(tau(i), previous_output_(i) - step_limit),
                                           previous_output_(i) + step_limit);
      const double limited =
          std::min(std::max(rate_limited, -options_.torque_limit(i)), options_.torque_limit(i));
      if (limited != tau(i)) saturated = true;
      tau(i) = limited;
    }
    if (saturated) out.status |= Status::saturated;
    previous_output_ = tau;
  }

  /// The control law of eq. (11); fills out.torque and the diagnostics. Returns the status bits of
  /// the model computations (near_singular, factorization_failed).
  Status control_law(const Vector& q, const Vector& qd, const TaskReference& reference,
                     const Vector2& measured_force, ControlCommand<N>& out) noexcept {
    robot_.compute(q, qd, data_);
    const double onset = options_.regularization_onset;
    Status status = consistent_.compute(data_, InverseType::dynamically_consistent, onset);
    const bool moore_penrose = options_.inverse == InverseType::moore_penrose;
    // J J^T (Moore-Penrose projection, manipulability gradient) is regularised only where
    // J H^-1 J^T is: one trigger for the whole law.
    const double gram_onset = consistent_.regularized() ? onset : 0.0;
    if (moore_penrose && status == Status::ok) {
      status |= projection_.compute(data_, InverseType::moore_penrose, gram_onset);
    }
    if (status != Status::ok) return status;
    const Decomposition<N>& proj = moore_penrose ? projection_ : consistent_;
    out.task_conditioning = consistent_.task_conditioning();
    if (out.task_conditioning < options_.singularity_warning) status |= Status::near_singular;
    const Matrix2 gram = data_.jacobian * data_.jacobian.transpose();
    out.manipulability = std::sqrt(std::max(0.0, gram.determinant()));

    // Task space, eq. (16).
    const Vector2 velocity = data_.jacobian * qd;
    out.task_acceleration = reference.acceleration;
    out.task_acceleration.noalias() += gains_.kv * (reference.velocity - velocity);
    out.task_acceleration.noalias() += gains_.kp * (reference.position - data_.tcp_position);
    out.task_acceleration.noalias() += gains_.kf * (reference.force - measured_force);
    Vector2 task_term = out.task_acceleration;
    task_term.noalias() -= data_.jacobian_dot * qd;
    const Vector2 task_force = consistent_.task_inertia() * task_term;

    Vector& tau = out.torque;
    tau.noalias() = data_.jacobian.transpose() * (task_force + measured_force);
    tau += data_.coriolis_torque;
    tau += data_.gravity_torque;

    // Null space.
    Vector null_acceleration;  // phi + Jbar_dot J qd
    null_acceleration.noalias() = proj.jbar_dot() * velocity;
    switch (options_.null_space_law) {
      case NullSpaceLaw::velocity: {
        null_space_references(out, true, gram_onset);
        out.null_space_error.noalias() = proj.nbar() * (out.null_space_velocity - qd);
        null_acceleration.noalias() += proj.nbar() * out.null_space_acceleration;
        null_acceleration.noalias() += proj.nbar_dot() * out.null_space_velocity;
        null_acceleration += gains_.kn * out.null_space_error;
        const Vector coriolis_error = data_.coriolis_matrix * out.null_space_error;
        null_acceleration.noalias() += consistent_.mass_inverse() * coriolis_error;
        const Vector null_force = data_.mass_matrix * null_acceleration;
        tau.noalias() += proj.nbar().transpose() * null_force;
        break;
      }
      case NullSpaceLaw::posture: {
        out.null_space_velocity.setZero();
        out.null_space_acceleration.setZero();
        out.null_space_error.noalias() = -(proj.nbar() * qd);
        Vector posture_torque = options_.posture_stiffness * (options_.posture - q);
        posture_torque -= options_.posture_damping * qd;
        tau.noalias() += proj.nbar().transpose() * posture_torque;
        break;
      }
      case NullSpaceLaw::none: {
        out.null_space_velocity.setZero();
        out.null_space_acceleration.setZero();
        out.null_space_error.noalias() = -(proj.nbar() * qd);
        const Vector null_force = data_.mass_matrix * null_acceleration;
        tau.noalias() += proj.nbar().transpose() * null_force;
        break;
      }
    }
    if (!tau.allFinite()) status |= Status::factorization_failed;
    return status;
  }

  /// Factor on the secondary-task gain k_o: 1 where J H^-1 J^T is inverted exactly; inside the
  /// regularised region (ratio r below the onset) (r / onset)^2, so at a singularity the null space
  /// only damps. There phid = k_o Nbar H^-1 psi changes with q like 1/r, and its exact rate phidd
  /// (which grows with qd) feeds back faster than a sampled loop can follow: unfaded, driving the
  /// TCP reference beyond reach makes the null-space velocity grow without bound (measured: 2.5e5
  /// N m, then NaN, at 1 kHz). The fade's own rate is left out of phidd (the regularised region has
  /// already given up exact dynamic consistency); above the onset nothing changes.
  double secondary_fade() const noexcept {
    if (!consistent_.regularized()) return 1.0;
    const double relative = consistent_.task_conditioning() / options_.regularization_onset;
    return relative * relative;
  }

  /// Fills phid and (optionally) phidd of `out` from data_ and consistent_.
  /// phidd = k_o [ Nbar_dot y - H_n^+ (Hdot y) + H_n^+ psi_dot ],  y = H^-1 psi.
  void null_space_references(ControlCommand<N>& out, bool with_rate,
                             double gram_onset = 0.0) noexcept {
    const bool active = secondary_.step != 0.0 &&
                        (secondary_.torque_weight != 0.0 || secondary_.manipulability_weight != 0.0);
    if (!active || !secondary_task_terms(data_, secondary_.force, secondary_, with_rate, terms_,
                                         gram_onset)) {
      out.null_space_velocity.setZero();
      out.null_space_acceleration.setZero();
      return;
    }
    const Matrix& projected_inverse = consistent_.null_space_inertia_inverse();  // Nbar H^-1
    const double k_o = secondary_.step * secondary_fade();
    out.null_space_velocity.noalias() = k_o * (projected_inverse * terms_.gradient);
    if (!with_rate) return;
    const Vector weighted = consistent_.mass_inverse() * terms_.gradient;  // y = H^-1 psi
    Vector rate = terms_.gradient_rate;
    rate.noalias() -= consistent_.mass_dot() * weighted;
    Vector acceleration;
    acceleration.noalias() = consistent_.nbar_dot() * weighted;
    acceleration.noalias() += projected_inverse * rate;
    out.null_space_acceleration = k_o * acceleration;
  }

 private:
  PlanarRobot<N> robot_;
  ControllerGains gains_;
  SecondaryTask secondary_;
  ControllerOptions<N> options_;
  RobotData<N> data_{};
  Decomposition<N> consistent_{};
  Decomposition<N> projection_{};
  SecondaryTaskTerms<N> terms_{};
  ControlCommand<N> command_{};
  Vector previous_output_ = Vector::Zero();
  Vector last_valid_velocity_ = Vector::Zero();
  Vector last_valid_torque_ = Vector::Zero();
  bool has_valid_velocity_ = false;
  bool has_valid_torque_ = false;
  int invalid_cycles_ = 0;
};

}  // namespace nsforce
