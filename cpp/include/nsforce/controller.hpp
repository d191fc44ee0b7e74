// nsforce: the paper's force / impedance controller with null-space dynamics (eq. 11, 16, 17).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "nsforce/control_law.hpp"
#include "nsforce/controller_options.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/output_stage.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// The paper's controller (eq. 11 with 16 and 17, corrected in docs/method.md#equations):
/// \code
///   xdd_c  = xdd_d + Kv (xd_d - J dq) + Kp (x_d - x) + Kf (F_d - F_E)
///   en_dot = Nbar (phid - dq)
///   phi    = Nbar phidd + Nbar_dot phid + kn en_dot + H^-1 C en_dot
///   tau    = J^T M (xdd_c - Jdot dq) + Nbar^T H (phi + Jbar_dot J dq) + C dq + g + J^T F_E
/// \endcode
/// with `phid = k_o Nbar H^-1 psi` (eq. 27) and `phidd` its exact rate along dq. The Moore-Penrose
/// variant uses J+ for Nbar, Nbar_dot, Jbar_dot and en_dot only; phid and phidd stay dynamically
/// consistent, so a comparison isolates the projection.
///
/// Construction validates and throws std::invalid_argument; step() is noexcept and allocation-free.
/// For kRuntimeJoints the joint count is the robot's, and the options' vectors must match it.
template <int N>
class Controller {
 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;

  Controller(const PlanarRobot<N>& robot, const ControllerGains& gains,
             const SecondaryTask& secondary, const ControllerOptions<N>& options = {});

  /// The number of joints (the robot's).
  int joint_count() const noexcept { return robot_.joint_count(); }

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
  void reset() noexcept { reset(Vector::Zero(joint_count())); }
  void reset(const Vector& applied_torque) noexcept {
    command_ = ControlCommand<N>(joint_count());
    output_.reset(applied_torque);
  }

  /// One control step at the measured state (q, dq) with the measured TCP force F_E (the force the
  /// robot exerts on the environment, N). Writes and returns the command; never throws, never
  /// allocates.
  ///
  /// Input that is not finite or beyond `input_limits` gives the safe torque of `safe_mode` with
  /// Status::invalid_input (nothing is repaired); a failed factorisation gives the safe torque with
  /// Status::factorization_failed. J H^-1 J^T below `singularity_warning` sets
  /// Status::near_singular; below `regularization_onset` its inverse is regularised. The torque
  /// and torque-rate limits are applied last (Status::saturated when active).
  const ControlCommand<N>& step(const Vector& q, const Vector& dq, const TaskReference& reference,
                                const Vector2& measured_force) noexcept;

  /// phid(q) = k_o Nbar H^-1 psi(q) (eq. 27 without its Jbar xdot term), dynamically consistent.
  /// Returns zeros where the decomposition does not exist.
  Vector desired_null_space_velocity(const Vector& q) noexcept {
    return nsforce::desired_null_space_velocity(robot_, secondary_, q, data_, work_.consistent,
                                                work_.terms);
  }

  /// phidd = d/dt phid(q(t)) = (d phid / dq) dq, exact.
  Vector desired_null_space_acceleration(const Vector& q, const Vector& dq) noexcept {
    robot_.compute(q, dq, data_);
    if (work_.consistent.compute(data_) != Status::ok) return Vector::Zero(joint_count());
    ControlCommand<N> scratch(joint_count());
    null_space_references(scratch, true);
    return scratch.null_space_acceleration;
  }

 private:
  bool input_valid(const Vector& q, const Vector& dq, const TaskReference& reference,
                   const Vector2& measured_force) const noexcept {
    // A kRuntimeJoints vector of another length is invalid input (a fixed N cannot have one).
    if (q.size() != joint_count() || dq.size() != joint_count()) return false;
    const InputLimits& l = options_.input_limits;
    using detail::all_within;
    return all_within(q, l.joint_angle) && all_within(dq, l.joint_velocity) &&
           all_within(reference.position, l.position) &&
           all_within(reference.velocity, l.velocity) &&
           all_within(reference.acceleration, l.acceleration) &&
           all_within(reference.force, l.force) && all_within(measured_force, l.force);
  }

  /// The safe torque of the configured mode, then the output limits.
  const ControlCommand<N>& finish_with_safe_torque(ControlCommand<N>& out) noexcept {
    out.status |= output_.safe_torque(options_, out.torque);
    return out;
  }

  /// The control law of eq. (11) on the robot's workspace at (q, dq) (control_law()).
  Status control_law(const Vector& q, const Vector& dq, const TaskReference& reference,
                     const Vector2& measured_force, ControlCommand<N>& out) noexcept {
    robot_.compute(q, dq, data_);
    return nsforce::control_law(data_, q, dq, reference, measured_force, gains_, secondary_,
                                options_, work_, out);
  }

  /// Fills phid and (optionally) phidd of `out` from data_ and the dynamically consistent
  /// decomposition (null_space_reference(), with the fade of secondary_fade()).
  void null_space_references(ControlCommand<N>& out, bool with_rate,
                             double gram_onset = 0.0) noexcept {
    null_space_reference(data_, work_.consistent, secondary_,
                         secondary_fade(work_.consistent, options_.regularization_onset), with_rate,
                         gram_onset, work_.terms, out.null_space_velocity,
                         out.null_space_acceleration);
  }

 private:
  PlanarRobot<N> robot_;
  ControllerGains gains_;
  SecondaryTask secondary_;
  ControllerOptions<N> options_;
  RobotData<N> data_;
  ControlLawWorkspace<N, kTaskDim> work_{};
  ControlCommand<N> command_;
  OutputStage<N> output_;
};

// The construction and the step are defined out of the class: not inline, so that a translation
// unit that sees an explicit instantiation declaration (extern template) of the class does not
// instantiate them again (docs/developing.md#build-time).

template <int N>
Controller<N>::Controller(const PlanarRobot<N>& robot, const ControllerGains& gains,
                          const SecondaryTask& secondary, const ControllerOptions<N>& options)
    : robot_(robot),
      gains_(gains),
      secondary_(secondary),
      options_(options),
      data_(robot.joint_count()),
      command_(robot.joint_count()),
      output_(robot.joint_count()) {
  gains.validate("gains");
  secondary.validate("secondary");
  options.validate("", robot.joint_count());
}

template <int N>
const ControlCommand<N>& Controller<N>::step(const Vector& q, const Vector& dq,
                                             const TaskReference& reference,
                                             const Vector2& measured_force) noexcept {
  ControlCommand<N>& out = command_;
  out.status = Status::ok;
  if (!input_valid(q, dq, reference, measured_force)) {
    // Nothing was computed at this state: no diagnostics left over from the last valid step.
    out = ControlCommand<N>(joint_count());
    out.status = Status::invalid_input;
    return finish_with_safe_torque(out);
  }
  output_.accept_velocity(dq);
  const Status law_status = control_law(q, dq, reference, measured_force, out);
  out.status |= law_status;
  if (has(law_status, Status::factorization_failed)) return finish_with_safe_torque(out);
  output_.accept_torque(out.torque);
  out.status |= output_.limit(options_, out.torque);
  return out;
}

}  // namespace nsforce
