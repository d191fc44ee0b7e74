// nsforce: TaskModel<N, M>, the model terms the general controller needs at one state, from any
// model (ours, or a robot vendor's library), and the task error they define.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "nsforce/orientation.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// How the task error `e = x_d (-) x` is formed (docs/spatial.md#tasks).
enum class TaskError : std::uint8_t {
  /// `x_d - x` on every row: the planar position task (M = 2) and the spatial position task (M =
  /// 3).
  difference = 0,
  /// `x_d - x` with the last row, an angle, wrapped to (-pi, pi]: the planar pose task (x, y, phi).
  planar_angle = 1,
  /// `(p_d - p, log(R_d R^T))`: the spatial pose task (M = 6), the orientation error a rotation
  /// vector in world axes (docs/method.md#orientation-errors).
  rotation = 2,
};

/// The model terms of one state that TaskController<N, M>::step() needs, for N joints and an
/// M-dimensional task, in SI units. A plain struct: any model can fill it. Which term each part
/// of the law uses, and what happens without the optional ones:
/// docs/spatial.md#the-model-terms-the-controller-needs. Bounded storage, never reallocated.
template <int N, int M>
struct TaskModel {
  static constexpr int kStorage = max_joints<N>;
  using Jacobian = MatrixMN<M, N>;

  TaskModel() : TaskModel(default_joints<N>) {}
  /// Zeros (H = I) for an arm of `joints` joints.
  explicit TaskModel(int joints)
      : mass_matrix(MatrixNN<N>::Identity(joints, joints)),
        coriolis_matrix(MatrixNN<N>::Zero(joints, joints)),
        coriolis_torque(VectorN<N>::Zero(joints)),
        gravity_torque(VectorN<N>::Zero(joints)),
        jacobian(Jacobian::Zero(M, joints)),
        jacobian_dot(Jacobian::Zero(M, joints)),
        joint_angles(VectorN<N>::Zero(joints)),
        joint_velocities(VectorN<N>::Zero(joints)),
        lower_limits(VectorN<N>::Constant(joints, -std::numeric_limits<double>::infinity())),
        upper_limits(VectorN<N>::Constant(joints, std::numeric_limits<double>::infinity())) {
    for (std::size_t k = 0; k < jacobian_derivatives.size(); ++k) {
      jacobian_derivatives[k] = Jacobian::Zero(M, joints);
      jacobian_derivative_rates[k] = Jacobian::Zero(M, joints);
    }
  }

  MatrixNN<N> mass_matrix;      ///< H(q) (kg m^2), symmetric positive definite
  MatrixNN<N> coriolis_matrix;  ///< C(q, dq) with Hdot = C + C^T (kg m^2/s)
  VectorN<N> coriolis_torque;   ///< C(q, dq) dq (N m)
  VectorN<N> gravity_torque;    ///< g(q) (N m)
  Jacobian jacobian;            ///< J: task velocity per joint rate (m/rad; 1)
  Jacobian jacobian_dot;        ///< dJ/dt (m/(rad s); 1/s)
  /// x: the task position (m; rad for the planar pose task's angle); the TCP's origin for the
  /// spatial pose task.
  VectorM<task_position_dim<M>> position = VectorM<task_position_dim<M>>::Zero();
  /// R: the TCP's axes in the world (the spatial pose task only).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  TaskError error = TaskError::difference;
  /// The unit of each task row in the conditioning, the regularisation and the manipulability (m
  /// per row unit): ones for a task in metres; a characteristic length on the angular rows of a
  /// pose task (docs/spatial.md#mixed-units).
  VectorM<M> task_scale = VectorM<M>::Ones();
  /// dJ/dq_k (k < N) and their rates along dq, d/dt dJ/dq_k: needed only by the secondary task
  /// (the torque-cost and manipulability gradients and phidd). Set `has_jacobian_derivatives` when
  /// they are filled; without them an active secondary task makes the step invalid_input.
  std::array<Jacobian, kStorage> jacobian_derivatives;
  std::array<Jacobian, kStorage> jacobian_derivative_rates;
  bool has_jacobian_derivatives = false;
  /// q and dq of this state (rad, rad/s): the secondary task's joint-limit term reads them.
  VectorN<N> joint_angles;
  VectorN<N> joint_velocities;
  /// Joint limits (rad) of the secondary task's joint-limit term; a joint whose limits are not
  /// both finite (the default: -inf, +inf) is not in it. RobotTaskController copies a
  /// SpatialRobot's limits here once.
  VectorN<N> lower_limits;
  VectorN<N> upper_limits;

  /// The joint count this workspace is sized for.
  int joints() const noexcept { return joint_count_of<N>(mass_matrix.rows()); }
};

/// The task error `x_d (-) x` of `model`'s kind (TaskError) for the reference `reference`.
template <int N, int M>
VectorM<M> task_error(const TaskModel<N, M>& model, const TaskReferenceOf<M>& reference) noexcept {
  VectorM<M> error;
  if constexpr (M == 6) {
    if (model.error == TaskError::rotation) {
      error.template head<3>() = reference.position - model.position;
      error.template tail<3>() = orientation_error(reference.orientation, model.rotation);
      return error;
    }
    // A 6-row task without an orientation has no position of 6 entries: never filled this way.
    error.setZero();
    return error;
  } else {
    error = reference.position - model.position;
    if (model.error == TaskError::planar_angle) error(M - 1) = wrap_angle(error(M - 1));
    return error;
  }
}

}  // namespace nsforce
