// nsforce: the paper's control law (eq. 11, 16, 17), written once for every controller: the
// planar Controller<N> runs it on its robot's workspace, TaskController<N, M> on a TaskModel.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nsforce/controller_options.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/task_objectives.hpp"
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
  double manipulability = 0.0;                        ///< w at the step's state (m^M)
};

/// The law's workspace: the two decompositions (dynamically consistent, and the Moore-Penrose
/// projection of that variant), the secondary task's terms, Hdot of a TaskModel.
template <int N, int M>
struct ControlLawWorkspace {
  Decomposition<N, M> consistent{};
  Decomposition<N, M> projection{};
  SecondaryTaskTerms<N> terms{};
  MatrixNN<N> mass_dot = MatrixNN<N>::Zero(max_joints<N>, max_joints<N>);
};

namespace detail {

// The three places where the planar workspace (RobotData, M = 2) and a TaskModel differ.

/// The decomposition of the workspace's task (Hdot = C + C^T).
template <int N>
Status decompose_for_law(const RobotData<N>& data, InverseType inverse, double onset,
                         ControlLawWorkspace<N, kTaskDim>& work,
                         Decomposition<N, kTaskDim>& decomposition) noexcept {
  static_cast<void>(work);
  return decomposition.compute(data, inverse, onset);
}
template <int N, int M>
Status decompose_for_law(const TaskModel<N, M>& model, InverseType inverse, double onset,
                         ControlLawWorkspace<N, M>& work,
                         Decomposition<N, M>& decomposition) noexcept {
  decomposition.set_task_scale(model.task_scale);
  return decomposition.compute(model.mass_matrix, work.mass_dot, model.jacobian, model.jacobian_dot,
                               inverse, onset);
}
template <int N>
void prepare_for_law(const RobotData<N>& /*data*/, ControlLawWorkspace<N, kTaskDim>& /*work*/) {}
template <int N, int M>
void prepare_for_law(const TaskModel<N, M>& model, ControlLawWorkspace<N, M>& work) noexcept {
  work.mass_dot = model.coriolis_matrix + model.coriolis_matrix.transpose();  // Hdot = C + C^T
}

/// The task error x_d (-) x.
template <int N>
Vector2 law_task_error(const RobotData<N>& data, const TaskReference& reference) noexcept {
  return reference.position - data.tcp_position;
}
template <int N, int M>
VectorM<M> law_task_error(const TaskModel<N, M>& model,
                          const TaskReferenceOf<M>& reference) noexcept {
  return task_error(model, reference);
}

/// The manipulability reported by the command. For a TaskModel, the secondary task's w where
/// `terms` hold it for this state (`computed`): the same operations on the same J, so the same
/// bits, without a second J J^T and its factor.
template <int N>
double law_manipulability(const RobotData<N>& data, const SecondaryTaskTerms<N>& /*terms*/,
                          bool /*computed*/) noexcept {
  const Matrix2 gram = data.jacobian * data.jacobian.transpose();
  return std::sqrt(std::max(0.0, gram.determinant()));
}
template <int N, int M>
double law_manipulability(const TaskModel<N, M>& model, const SecondaryTaskTerms<N>& terms,
                          bool computed) noexcept {
  if (computed) return terms.manipulability;
  return task_manipulability<M, N>(model.jacobian, model.task_scale);
}

}  // namespace detail

/// Factor on the secondary-task gain k_o: 1 where J H^-1 J^T is inverted exactly; inside the
/// regularised region (ratio r below the onset) (r / onset)^2, so at a singularity the null space
/// only damps. There phid = k_o Nbar H^-1 psi changes with q like 1/r, and its exact rate phidd
/// (which grows with dq) feeds back faster than a sampled loop can follow: unfaded, driving the
/// TCP reference beyond reach makes the null-space velocity grow without bound (measured: 2.5e5
/// N m, then NaN, at 1 kHz). The fade's own rate is left out of phidd (the regularised region has
/// already given up exact dynamic consistency); above the onset nothing changes.
template <int N, int M>
double secondary_fade(const Decomposition<N, M>& consistent, double onset) noexcept {
  if (!consistent.regularized()) return 1.0;
  const double relative = consistent.task_conditioning() / onset;
  return relative * relative;
}

/// The control law of eq. (11) (docs/method.md#equations) on the model terms `data` of the state
/// (q, dq): fills out.torque and the diagnostics, and returns the status bits of the model
/// computations (near_singular, factorization_failed). `Data` is a planar RobotData (M = 2) or a
/// TaskModel<N, M>. noexcept, no allocation.
template <int N, int M, typename Data>
Status control_law(const Data& data, const VectorN<N>& q, const VectorN<N>& dq,
                   const TaskReferenceOf<M>& reference, const VectorM<M>& measured_force,
                   const ControllerGainsOf<M>& gains, const SecondaryTaskOf<M>& secondary,
                   const ControllerOptions<N>& options, ControlLawWorkspace<N, M>& work,
                   ControlCommand<N, M>& out) noexcept {
  using Vector = VectorN<N>;
  using TaskVector = VectorM<M>;
  const int joints = joint_count_of<N>(q.size());
  Decomposition<N, M>& consistent = work.consistent;
  const double onset = options.regularization_onset;
  detail::prepare_for_law(data, work);
  Status status =
      detail::decompose_for_law(data, InverseType::dynamically_consistent, onset, work, consistent);
  const bool moore_penrose = options.inverse == InverseType::moore_penrose;
  // J J^T (Moore-Penrose projection, manipulability gradient) is regularised only where
  // J H^-1 J^T is: one trigger for the whole law.
  const double gram_onset = consistent.regularized() ? onset : 0.0;
  if (moore_penrose && status == Status::ok) {
    status |= detail::decompose_for_law(data, InverseType::moore_penrose, gram_onset, work,
                                        work.projection);
  }
  if (status != Status::ok) return status;
  const Decomposition<N, M>& proj = moore_penrose ? work.projection : consistent;
  out.task_conditioning = consistent.task_conditioning();
  if (out.task_conditioning < options.singularity_warning) status |= Status::near_singular;

  // Task space, eq. (16).
  const TaskVector velocity = data.jacobian * dq;
  out.task_acceleration = reference.acceleration;
  out.task_acceleration.noalias() += gains.kv * (reference.velocity - velocity);
  out.task_acceleration.noalias() += gains.kp * detail::law_task_error(data, reference);
  out.task_acceleration.noalias() += gains.kf * (reference.force - measured_force);
  TaskVector task_term = out.task_acceleration;
  task_term.noalias() -= data.jacobian_dot * dq;
  const TaskVector task_force = consistent.task_inertia() * task_term;

  Vector& tau = out.torque;
  tau.noalias() = data.jacobian.transpose() * (task_force + measured_force);
  tau += data.coriolis_torque;
  tau += data.gravity_torque;

  // Null space.
  Vector null_acceleration(joints);  // phi + Jbar_dot J dq
  null_acceleration.noalias() = proj.jbar_dot() * velocity;
  bool terms_computed = false;  // work.terms hold this state's secondary task
  switch (options.null_space_law) {
    case NullSpaceLaw::velocity: {
      terms_computed =
          null_space_reference(data, consistent, secondary, secondary_fade(consistent, onset), true,
                               gram_onset, work.terms, out.null_space_velocity,
                               out.null_space_acceleration);
      out.null_space_error.noalias() = proj.nbar() * (out.null_space_velocity - dq);
      null_acceleration.noalias() += proj.nbar() * out.null_space_acceleration;
      null_acceleration.noalias() += proj.nbar_dot() * out.null_space_velocity;
      null_acceleration += gains.kn * out.null_space_error;
      const Vector coriolis_error = data.coriolis_matrix * out.null_space_error;
      null_acceleration.noalias() += consistent.mass_inverse() * coriolis_error;
      const Vector null_force = data.mass_matrix * null_acceleration;
      tau.noalias() += proj.nbar().transpose() * null_force;
      break;
    }
    case NullSpaceLaw::posture: {
      out.null_space_velocity.setZero();
      out.null_space_acceleration.setZero();
      out.null_space_error.noalias() = -(proj.nbar() * dq);
      Vector posture_torque = options.posture_stiffness * (options.posture - q);
      posture_torque -= options.posture_damping * dq;
      tau.noalias() += proj.nbar().transpose() * posture_torque;
      break;
    }
    case NullSpaceLaw::none: {
      out.null_space_velocity.setZero();
      out.null_space_acceleration.setZero();
      out.null_space_error.noalias() = -(proj.nbar() * dq);
      const Vector null_force = data.mass_matrix * null_acceleration;
      tau.noalias() += proj.nbar().transpose() * null_force;
      break;
    }
  }
  out.manipulability = detail::law_manipulability(data, work.terms, terms_computed);
  if (!tau.allFinite()) status |= Status::factorization_failed;
  return status;
}

}  // namespace nsforce
