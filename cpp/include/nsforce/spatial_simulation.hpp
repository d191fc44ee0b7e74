// nsforce: the closed loop of a spatial arm: the controller of a pose (M = 6) or position (M = 3)
// task at its period with zero-order hold, the SpatialPlant at its step, logged at the controller
// instants (docs/method.md#the-spatial-closed-loop).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "nsforce/orientation.hpp"
#include "nsforce/pose_trajectory.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/spatial_plant.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Log of a spatial closed-loop run, one row per controller sample (K rows), preallocated: the
/// same for both tasks (the position task's orientation error is zero).
template <int N>
struct SpatialSimulationLog {
  using RowsN = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor>;
  using Rows3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  using Rows6 = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;
  Eigen::VectorXd time;                  ///< t (s)
  RowsN q, dq, torque;                   ///< rad, rad/s, N m
  Rows3 tcp_position, desired_position;  ///< TCP origin and its reference (m)
  /// `log(R_d R^T)` (rad, world axes) of the pose task; zero for the position task.
  Rows3 orientation_error;
  /// What the TCP exerts on the table, (force (N); moment about the TCP (N m)), world axes: the
  /// wrist force/torque sensor's reading at the controller instants, as the controller got it.
  Rows6 wrench;
  Rows3 pole_force;                                        ///< summed pole force on the robot (N)
  Eigen::VectorXd null_space_error;                        ///< |en_dot| (rad/s)
  Eigen::VectorXd manipulability;                          ///< w (m^M with the task scale)
  Eigen::VectorXd task_conditioning;                       ///< of D J H^-1 J^T D
  Eigen::Matrix<std::uint32_t, Eigen::Dynamic, 1> status;  ///< controller Status bits
  std::size_t samples = 0;                                 ///< rows filled
  std::size_t plant_steps = 0;                             ///< plant steps taken
  bool diverged = false;  ///< non-finite state or |dq| >= max_joint_speed

  /// Zeros for `rows` samples of an arm of `joints` joints (N, or its count for kRuntimeJoints).
  void allocate(std::size_t rows, int joints = default_joints<N>) {
    const auto k = static_cast<Eigen::Index>(rows);
    time.setZero(k);
    q.setZero(k, joints);
    dq.setZero(k, joints);
    torque.setZero(k, joints);
    tcp_position.setZero(k, 3);
    desired_position.setZero(k, 3);
    orientation_error.setZero(k, 3);
    wrench.setZero(k, 6);
    pole_force.setZero(k, 3);
    null_space_error.setZero(k);
    manipulability.setZero(k);
    task_conditioning.setZero(k);
    status.setZero(k);
    samples = 0;
    plant_steps = 0;
    diverged = false;
  }

  /// Keeps the first `rows` samples.
  void truncate(std::size_t rows) {
    const auto k = static_cast<Eigen::Index>(rows);
    const Eigen::Index joints = q.cols();
    time.conservativeResize(k);
    q.conservativeResize(k, joints);
    dq.conservativeResize(k, joints);
    torque.conservativeResize(k, joints);
    tcp_position.conservativeResize(k, 3);
    desired_position.conservativeResize(k, 3);
    orientation_error.conservativeResize(k, 3);
    wrench.conservativeResize(k, 6);
    pole_force.conservativeResize(k, 3);
    null_space_error.conservativeResize(k);
    manipulability.conservativeResize(k);
    task_conditioning.conservativeResize(k);
    status.conservativeResize(k);
  }
};

namespace detail {

/// The loop of simulate_spatial() on a log allocated for `steps / decimation` samples (rounded
/// up): no allocation, no exception. `reference_at(t)` gives the TaskReferenceOf<M> at t (s).
template <int N, int M, typename ReferenceAt>
void spatial_closed_loop(RobotTaskController<SpatialRobot, N, M>& controller,
                         SpatialPlant<N>& plant, const ReferenceAt& reference_at,
                         const VectorN<N>& q0, const VectorN<N>& dq0,
                         const SimulationSettings& settings, std::size_t steps,
                         std::size_t decimation, SpatialSimulationLog<N>& log) noexcept {
  static_assert(M == 3 || M == 6, "spatial_closed_loop: the spatial position (3) or pose (6) task");
  VectorN<N> q = q0;
  VectorN<N> dq = dq0;
  VectorN<N> torque = VectorN<N>::Zero(controller.joint_count());
  std::size_t row = 0;
  std::size_t step = 0;
  for (; step < steps; ++step) {
    if (step % decimation == 0) {
      const double t = static_cast<double>(step) * plant.dt();
      // The plant's own forces: valid until its next step, after the log is written.
      const SpatialContactForces<N>& contacts = plant.contacts(q, dq);
      // The position task senses the force, the pose task the whole wrench.
      const VectorM<M> measured = contacts.tcp_wrench.template head<M>();
      const TaskReferenceOf<M> reference = reference_at(t);
      const auto& command = controller.step(q, dq, reference, measured);
      torque = command.torque;
      const auto r = static_cast<Eigen::Index>(row);
      log.time(r) = t;
      log.q.row(r) = q.transpose();
      log.dq.row(r) = dq.transpose();
      log.torque.row(r) = torque.transpose();
      log.tcp_position.row(r) = controller.model().position.transpose();
      log.desired_position.row(r) = reference.position.transpose();
      if constexpr (M == 6) {
        log.orientation_error.row(r) =
            orientation_error(reference.orientation, controller.model().rotation).transpose();
      }
      log.wrench.row(r) = contacts.tcp_wrench.transpose();
      log.pole_force.row(r) = contacts.pole_force.transpose();
      log.null_space_error(r) = command.null_space_error.norm();
      log.manipulability(r) = command.manipulability;
      log.task_conditioning(r) = command.task_conditioning;
      log.status(r) = static_cast<std::uint32_t>(command.status);
      ++row;
    }
    plant.step(q, dq, torque);
    if (settings.diverged(q, dq)) {
      log.diverged = true;
      ++step;
      break;
    }
  }
  log.plant_steps = step;
  log.samples = row;
}

}  // namespace detail

/// Runs the spatial closed loop from (q0, dq0) for `settings.duration`: the controller every
/// control_decimation(settings.control_period, plant.dt()) plant steps with its torque held in
/// between, the TCP wrench (`plant.contacts()`: what the wrist sensor reads) and the reference
/// `reference_at(t)` (a callable returning TaskReferenceOf<M>) sampled at the controller instants.
/// Stops early, with `diverged`, when the state is not finite or |dq| reaches
/// `settings.max_joint_speed`. Throws std::invalid_argument naming what is wrong: the settings,
/// a plant whose joint count is not the controller's (`plant`), or q0, dq0 of another length.
/// Runs on `controller` and `plant` as they are (not reset). The loop itself allocates nothing
/// (the log is allocated here, once). A PoseWaypoints or SampledPoseTrajectory is not a callable:
/// it takes the PoseTrajectory overload below.
template <int N, int M, typename ReferenceAt,
          std::enable_if_t<std::is_invocable_v<const ReferenceAt&, double>, int> = 0>
void simulate_spatial(RobotTaskController<SpatialRobot, N, M>& controller, SpatialPlant<N>& plant,
                      const ReferenceAt& reference_at, const typename SpatialPlant<N>::Vector& q0,
                      const typename SpatialPlant<N>::Vector& dq0,
                      const SimulationSettings& settings, SpatialSimulationLog<N>& log) {
  settings.validate("settings");
  const std::size_t steps = plant_step_count(settings.duration, plant.dt());
  const auto decimation = static_cast<std::size_t>(
      detail::control_decimation(settings.control_period, plant.dt(), "settings.control_period"));
  const int joints = controller.joint_count();
  detail::require(plant.robot().joint_count() == joints, "plant", -1,
                  "a model of as many joints as the controller's (" + std::to_string(joints) + ")",
                  plant.robot().joint_count());
  detail::require_joint_entries(q0, joints, "q0");
  detail::require_joint_entries(dq0, joints, "dq0");
  log.allocate((steps + decimation - 1) / decimation, joints);
  detail::spatial_closed_loop(controller, plant, reference_at, q0, dq0, settings, steps, decimation,
                              log);
  if (log.samples != static_cast<std::size_t>(log.time.size())) log.truncate(log.samples);
}

/// simulate_spatial() tracking `path`: its reference() for the pose task (M = 6), its
/// position_reference() for the position task (M = 3). Also validates `path` ("path").
template <int N, int M>
void simulate_spatial(RobotTaskController<SpatialRobot, N, M>& controller, SpatialPlant<N>& plant,
                      const PoseTrajectory& path, const typename SpatialPlant<N>::Vector& q0,
                      const typename SpatialPlant<N>::Vector& dq0,
                      const SimulationSettings& settings, SpatialSimulationLog<N>& log) {
  path.validate("path");
  if constexpr (M == 6) {
    simulate_spatial(
        controller, plant, [&path](double t) noexcept { return path.reference(t); }, q0, dq0,
        settings, log);
  } else {
    simulate_spatial(
        controller, plant, [&path](double t) noexcept { return path.position_reference(t); }, q0,
        dq0, settings, log);
  }
}

}  // namespace nsforce
