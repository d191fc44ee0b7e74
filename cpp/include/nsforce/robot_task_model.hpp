// nsforce: the TaskModel of our own models' workspaces: the planar arm's position and pose tasks,
// the spatial arm's position and pose tasks.
#pragma once

#include <Eigen/Core>

#include "nsforce/controller_options.hpp"
#include "nsforce/jacobian_derivatives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/spatial_robot_data.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// The characteristic length (m) of a pose task's angular rows when none is given: a rotation of
/// 1 rad counts as much as a TCP displacement of this length in the conditioning, the
/// regularisation and the manipulability. 0.1 m is about where the Panda's ready pose has the
/// best-conditioned scaled `J H^-1 J^T` (ratio 0.0185; 0.018 at 0.05 m, 0.0085 at 0.2 m,
/// 0.0017 at 0.5 m): docs/spatial.md#mixed-units.
inline constexpr double kDefaultCharacteristicLength = 0.1;
/// The pose tasks' default thresholds on that ratio (ControllerOptions' singularity_warning and
/// regularization_onset), chosen from measurements (docs/spatial.md#mixed-units): the Panda's
/// ready pose and the poses around it are at 0.015 to 0.04, its stretched arm at 5e-4, its elbow
/// within 0.7 rad of straight below 2e-3; the paper's planar arm with the pose task at 0.028
/// where its position task has 0.08. The inertia of the wrist, small beside the arm's mass, keeps
/// the ratio of a pose task below the position task's thresholds everywhere.
inline constexpr double kPoseSingularityWarning = 5e-3;
inline constexpr double kPoseRegularizationOnset = 3e-3;

/// ControllerOptions for `joints` joints with the pose tasks' thresholds.
template <int N>
ControllerOptions<N> pose_task_options(int joints = default_joints<N>) {
  ControllerOptions<N> options(joints);
  options.singularity_warning = kPoseSingularityWarning;
  options.regularization_onset = kPoseRegularizationOnset;
  return options;
}

namespace detail {
template <int N, int M>
void copy_dynamics(const MatrixNN<N>& mass, const MatrixNN<N>& coriolis,
                   const VectorN<N>& coriolis_torque, const VectorN<N>& gravity,
                   TaskModel<N, M>& model) noexcept {
  model.mass_matrix = mass;
  model.coriolis_matrix = coriolis;
  model.coriolis_torque = coriolis_torque;
  model.gravity_torque = gravity;
}
}  // namespace detail

/// The planar arm's task model from a workspace filled by PlanarRobot::compute(): M = 2 is the
/// position task (x, y), M = 3 the pose task (x, y, phi), phi = q_1 + ... + q_N (its Jacobian row
/// all ones, Jdot's zero), the angle error wrapped. With `with_derivatives` also dJ/dq_k and their
/// rates (the secondary task's). `characteristic_length` (m) scales the angle row.
template <int N, int M>
void fill_task_model(const RobotData<N>& data, TaskModel<N, M>& model, bool with_derivatives,
                     double characteristic_length = kDefaultCharacteristicLength) noexcept {
  static_assert(M == 2 || M == 3, "the planar arm's tasks: position (2) and pose (3)");
  const int n = data.joints();
  detail::copy_dynamics(data.mass_matrix, data.coriolis_matrix, data.coriolis_torque,
                        data.gravity_torque, model);
  model.jacobian.resize(M, n);
  model.jacobian_dot.resize(M, n);
  model.joint_angles = data.joint_angles;
  model.joint_velocities = data.joint_velocities;
  model.jacobian.template topRows<2>() = data.jacobian;
  model.jacobian_dot.template topRows<2>() = data.jacobian_dot;
  model.position.template head<2>() = data.tcp_position;
  if constexpr (M == 3) {
    model.jacobian.row(2).setOnes();
    model.jacobian_dot.row(2).setZero();
    model.position(2) = data.joint_angles.sum();
    model.error = TaskError::planar_angle;
    model.task_scale = VectorM<3>(1.0, 1.0, characteristic_length);
  } else {
    model.error = TaskError::difference;
    model.task_scale.setOnes();
  }
  model.has_jacobian_derivatives = false;
  if (with_derivatives) planar_chain_jacobian_derivatives(data.jacobian, data.jacobian_dot, model);
}

/// The spatial arm's task model from a workspace filled by SpatialRobot::compute(): M = 3 is the
/// position task (the TCP origin; J's linear rows), M = 6 the pose task (origin and orientation,
/// all rows; the angular ones scaled by `characteristic_length`, m). With `with_derivatives` also
/// dJ/dq_k and their rates (revolute_chain_jacobian_derivatives()).
template <int N, int M>
void fill_task_model(const SpatialRobotData<N>& data, TaskModel<N, M>& model, bool with_derivatives,
                     double characteristic_length = kDefaultCharacteristicLength) noexcept {
  static_assert(M == 3 || M == 6, "the spatial arm's tasks: position (3) and pose (6)");
  detail::copy_dynamics(data.mass_matrix, data.coriolis_matrix, data.coriolis_torque,
                        data.gravity_torque, model);
  model.joint_angles = data.joint_angles;
  model.joint_velocities = data.joint_velocities;
  model.jacobian = data.jacobian.template topRows<M>();
  model.jacobian_dot = data.jacobian_dot.template topRows<M>();
  model.position = data.tcp_position;
  model.rotation = data.tcp_rotation;
  if constexpr (M == 6) {
    model.error = TaskError::rotation;
    model.task_scale << 1.0, 1.0, 1.0, characteristic_length, characteristic_length,
        characteristic_length;
  } else {
    model.error = TaskError::difference;
    model.task_scale.setOnes();
  }
  model.has_jacobian_derivatives = false;
  if (with_derivatives) {
    revolute_chain_jacobian_derivatives(data.jacobian, data.jacobian_dot, model);
  }
}

/// A model's joint limits into `model` (lower_limits, upper_limits: the secondary task's
/// joint-limit term): a SpatialRobot's own; an arm without limits (PlanarRobot) leaves the
/// TaskModel's +-infinity.
template <int N, int M>
void copy_joint_limits(const SpatialRobot<N>& robot, TaskModel<N, M>& model) {
  model.lower_limits = robot.lower_limits();
  model.upper_limits = robot.upper_limits();
}
template <typename Robot, int N, int M>
void copy_joint_limits(const Robot& /*robot*/, TaskModel<N, M>& /*model*/) {}

}  // namespace nsforce
