// nsforce: the paper's force / impedance controller with null-space dynamics (eq. 11, 16, 17).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "nsforce/controller_options.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/output_stage.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// What one controller step produced: the joint torque and diagnostics (all at the step's state),
/// for N joints and an M-dimensional task.
template <int N, int M = kTaskDim>
struct ControlCommand {
  ControlCommand() : ControlCommand(default_joints<N>) {}
  /// Zeros for an arm of `joints` joints (N, or its count for kRuntimeJoints).
  explicit ControlCommand(int joints)
      : torque(VectorN<N>::Zero(joints)),
        null_space_velocity(VectorN<N>::Zero(joints)),
        null_space_acceleration(VectorN<N>::Zero(joints)),
        null_space_error(VectorN<N>::Zero(joints)) {}

  VectorN<N> torque;                                  ///< tau (N m)
  Status status = Status::ok;                         ///< what happened in this step
  VectorM<M> task_acceleration = VectorM<M>::Zero();  ///< xdd_c (m/s^2; rad/s^2), eq. (16)
  VectorN<N> null_space_velocity;                     ///< phid (rad/s), eq. (27)
  VectorN<N> null_space_acceleration;                 ///< phidd (rad/s^2)
  VectorN<N> null_space_error;                        ///< en_dot = Nbar (phid - dq) (rad/s)
  double task_conditioning = 0.0;                     ///< sigma_min/sigma_max of J H^-1 J^T
  double manipulability = 0.0;                        ///< w at the step's state (m^2)
};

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
             const SecondaryTask& secondary, const ControllerOptions<N>& options = {})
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

  /// phid(q) = k_o Nbar H^-1 psi(q) (eq. 27 without its Jbar xdot term), dynamically consistent.
  /// Returns zeros where the decomposition does not exist.
  Vector desired_null_space_velocity(const Vector& q) noexcept {
    return nsforce::desired_null_space_velocity(robot_, secondary_, q, data_, consistent_, terms_);
  }

  /// phidd = d/dt phid(q(t)) = (d phid / dq) dq, exact.
  Vector desired_null_space_acceleration(const Vector& q, const Vector& dq) noexcept {
    robot_.compute(q, dq, data_);
    if (consistent_.compute(data_) != Status::ok) return Vector::Zero(joint_count());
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

  /// The control law of eq. (11); fills out.torque and the diagnostics. Returns the status bits of
  /// the model computations (near_singular, factorization_failed).
  Status control_law(const Vector& q, const Vector& dq, const TaskReference& reference,
                     const Vector2& measured_force, ControlCommand<N>& out) noexcept {
    robot_.compute(q, dq, data_);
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
    const Vector2 velocity = data_.jacobian * dq;
    out.task_acceleration = reference.acceleration;
    out.task_acceleration.noalias() += gains_.kv * (reference.velocity - velocity);
    out.task_acceleration.noalias() += gains_.kp * (reference.position - data_.tcp_position);
    out.task_acceleration.noalias() += gains_.kf * (reference.force - measured_force);
    Vector2 task_term = out.task_acceleration;
    task_term.noalias() -= data_.jacobian_dot * dq;
    const Vector2 task_force = consistent_.task_inertia() * task_term;

    Vector& tau = out.torque;
    tau.noalias() = data_.jacobian.transpose() * (task_force + measured_force);
    tau += data_.coriolis_torque;
    tau += data_.gravity_torque;

    // Null space.
    Vector null_acceleration(joint_count());  // phi + Jbar_dot J dq
    null_acceleration.noalias() = proj.jbar_dot() * velocity;
    switch (options_.null_space_law) {
      case NullSpaceLaw::velocity: {
        null_space_references(out, true, gram_onset);
        out.null_space_error.noalias() = proj.nbar() * (out.null_space_velocity - dq);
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
        out.null_space_error.noalias() = -(proj.nbar() * dq);
        Vector posture_torque = options_.posture_stiffness * (options_.posture - q);
        posture_torque -= options_.posture_damping * dq;
        tau.noalias() += proj.nbar().transpose() * posture_torque;
        break;
      }
      case NullSpaceLaw::none: {
        out.null_space_velocity.setZero();
        out.null_space_acceleration.setZero();
        out.null_space_error.noalias() = -(proj.nbar() * dq);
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
  /// (which grows with dq) feeds back faster than a sampled loop can follow: unfaded, driving the
  /// TCP reference beyond reach makes the null-space velocity grow without bound (measured: 2.5e5
  /// N m, then NaN, at 1 kHz). The fade's own rate is left out of phidd (the regularised region has
  /// already given up exact dynamic consistency); above the onset nothing changes.
  double secondary_fade() const noexcept {
    if (!consistent_.regularized()) return 1.0;
    const double relative = consistent_.task_conditioning() / options_.regularization_onset;
    return relative * relative;
  }

  /// Fills phid and (optionally) phidd of `out` from data_ and consistent_
  /// (null_space_reference(), with the fade of secondary_fade()).
  void null_space_references(ControlCommand<N>& out, bool with_rate,
                             double gram_onset = 0.0) noexcept {
    null_space_reference(data_, consistent_, secondary_, secondary_fade(), with_rate, gram_onset,
                         terms_, out.null_space_velocity, out.null_space_acceleration);
  }

 private:
  PlanarRobot<N> robot_;
  ControllerGains gains_;
  SecondaryTask secondary_;
  ControllerOptions<N> options_;
  RobotData<N> data_;
  Decomposition<N> consistent_{};
  Decomposition<N> projection_{};
  SecondaryTaskTerms<N> terms_{};
  ControlCommand<N> command_;
  OutputStage<N> output_;
};

}  // namespace nsforce
