// nsforce: TaskController<N, M>, the paper's controller (eq. 11, 16, 17) for N joints and an
// M-dimensional task, fed each step with the model terms of a TaskModel from any model.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nsforce/control_law.hpp"
#include "nsforce/controller_options.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/output_stage.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/task_objectives.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// The paper's law of Controller<N> (docs/method.md#equations), written for an M-dimensional
/// task and fed with the model terms of a TaskModel<N, M> each step, so any model can drive it:
/// the spatial arm (RobotTaskController), the planar pose task, or a user's own model terms
/// (docs/spatial.md#the-model-terms-the-controller-needs). The task error is the model's kind
/// (TaskError: a difference, a wrapped planar angle, or the orientation error log(R_d R^T)).
///
/// Construction validates and throws std::invalid_argument; step() is noexcept and
/// allocation-free, and returns the same Status bits and safe torques as Controller<N>.
template <int N, int M>
class TaskController {
  static_assert(M >= 2 && M <= 6, "TaskController<N, M>: the task has 2 to 6 dimensions");

 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;
  using TaskVector = VectorM<M>;
  using Model = TaskModel<N, M>;
  using Reference = TaskReferenceOf<M>;
  using Command = ControlCommand<N, M>;
  using Gains = ControllerGainsOf<M>;
  using Secondary = SecondaryTaskOf<M>;
  static constexpr int task_dim = M;

  /// For an arm of `joints` joints (N, or 1 to kMaxRuntimeJoints for kRuntimeJoints; at least M:
  /// with N = M there is no null space and the law is the operational-space one).
  TaskController(int joints, const Gains& gains, const Secondary& secondary,
                 const ControllerOptions<N>& options);

  int joint_count() const noexcept { return joints_; }
  const Gains& gains() const noexcept { return gains_; }
  const Secondary& secondary() const noexcept { return secondary_; }
  const ControllerOptions<N>& options() const noexcept { return options_; }
  const Command& command() const noexcept { return command_; }
  /// The dynamically consistent decomposition of the last step that computed one.
  const Decomposition<N, M>& decomposition() const noexcept { return work_.consistent; }

  /// Replaces the gains if they are valid (Status::ok); otherwise keeps them and returns
  /// Status::invalid_input. noexcept, no allocation.
  Status set_gains(const Gains& gains) noexcept;

  /// Forgets the history (Controller<N>::reset()).
  void reset() noexcept { reset(Vector::Zero(joints_)); }
  void reset(const Vector& applied_torque) noexcept {
    command_ = Command(joints_);
    output_.reset(applied_torque);
  }

  /// One step at the measured state (q, dq) with the model terms `model` of that state and the
  /// measured TCP force (or wrench) F_E. As Controller<N>::step(); in addition, a reference
  /// orientation that is not a rotation (`|R^T R - I| > 1e-9` or `det R <= 0`, or not finite), a
  /// model of another size, or a missing term the configured law needs (the Jacobian derivatives
  /// of an active secondary task) is invalid input.
  const Command& step(const Vector& q, const Vector& dq, const Model& model,
                      const Reference& reference, const TaskVector& measured_force) noexcept;

 private:
  static int checked_joints(int joints) {
    if (joints < M || (N != kRuntimeJoints && joints != N) || joints > max_joints<N>) {
      throw std::invalid_argument(
          "joints must be at least the task's dimension " + std::to_string(M) +
          (N == kRuntimeJoints ? " and at most " + std::to_string(kMaxRuntimeJoints)
                               : " and equal to the controller's " + std::to_string(N)) +
          ", got " + std::to_string(joints));
    }
    return joints;
  }

  static bool is_rotation(const Eigen::Matrix3d& rotation) noexcept {
    if (!rotation.allFinite()) return false;
    const Eigen::Matrix3d defect = rotation.transpose() * rotation - Eigen::Matrix3d::Identity();
    return defect.cwiseAbs().maxCoeff() <= 1e-9 && rotation.determinant() > 0.0;
  }

  bool input_valid(const Vector& q, const Vector& dq, const Model& model,
                   const Reference& reference, const TaskVector& measured_force) const noexcept {
    if (q.size() != joints_ || dq.size() != joints_ || model.joints() != joints_) return false;
    const InputLimits& l = options_.input_limits;
    using detail::all_within;
    if (!(all_within(q, l.joint_angle) && all_within(dq, l.joint_velocity) &&
          all_within(reference.position, l.position) &&
          all_within(reference.velocity, l.velocity) &&
          all_within(reference.acceleration, l.acceleration) &&
          all_within(reference.force, l.force) && all_within(measured_force, l.force))) {
      return false;
    }
    if constexpr (M == 6) {
      // The 6-row task is the spatial pose: its error needs a rotation.
      if (model.error != TaskError::rotation || !is_rotation(reference.orientation)) return false;
    } else {
      if (model.error == TaskError::rotation) return false;
    }
    if (secondary_.active() && options_.null_space_law == NullSpaceLaw::velocity &&
        !model.has_jacobian_derivatives) {
      return false;
    }
    return true;
  }

  int joints_;
  Gains gains_;
  Secondary secondary_;
  ControllerOptions<N> options_;
  ControlLawWorkspace<N, M> work_{};
  Command command_;
  OutputStage<N> output_;
};

// The construction and the step are defined out of the class: not inline, so that a translation
// unit that sees an explicit instantiation declaration (extern template) of the class does not
// instantiate them again (docs/developing.md#build-time).

template <int N, int M>
TaskController<N, M>::TaskController(int joints, const Gains& gains, const Secondary& secondary,
                                     const ControllerOptions<N>& options)
    : joints_(checked_joints(joints)),
      gains_(gains),
      secondary_(secondary),
      options_(options),
      command_(joints_),
      output_(joints_) {
  gains.validate("gains");
  secondary.validate("secondary");
  options.validate("", joints_);
}

template <int N, int M>
Status TaskController<N, M>::set_gains(const Gains& gains) noexcept {
  if (detail::gains_problem<M>(gains) != nullptr) return Status::invalid_input;
  gains_ = gains;
  return Status::ok;
}

template <int N, int M>
auto TaskController<N, M>::step(const Vector& q, const Vector& dq, const Model& model,
                                const Reference& reference,
                                const TaskVector& measured_force) noexcept -> const Command& {
  Command& out = command_;
  out.status = Status::ok;
  if (!input_valid(q, dq, model, reference, measured_force)) {
    out = Command(joints_);
    out.status = Status::invalid_input;
    out.status |= output_.safe_torque(options_, out.torque);
    return out;
  }
  output_.accept_velocity(dq);
  const Status law_status = control_law(model, q, dq, reference, measured_force, gains_, secondary_,
                                        options_, work_, out);
  out.status |= law_status;
  if (has(law_status, Status::factorization_failed)) {
    out.status |= output_.safe_torque(options_, out.torque);
    return out;
  }
  output_.accept_torque(out.torque);
  out.status |= output_.limit(options_, out.torque);
  return out;
}

}  // namespace nsforce
