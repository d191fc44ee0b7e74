// nsforce: the preallocated log of a closed-loop run, one row per controller sample.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

#include "nsforce/types.hpp"

namespace nsforce {

/// Log of a closed-loop run, one row per controller sample (K rows), preallocated.
template <int N>
struct SimulationLog {
  using RowsN = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor>;
  using Rows2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
  Eigen::VectorXd time;              ///< t (s)
  RowsN q, dq, torque;               ///< rad, rad/s, N m
  Rows2 x, x_desired;                ///< TCP and desired TCP position (m)
  Rows2 force;                       ///< F_E sampled at the controller instants (N)
  Rows2 obstacle_force;              ///< summed bar force on the robot (N)
  Eigen::VectorXd null_space_error;  ///< |en_dot| (rad/s)
  Eigen::VectorXd manipulability;    ///< w (m^2)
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
    x.setZero(k, 2);
    x_desired.setZero(k, 2);
    force.setZero(k, 2);
    obstacle_force.setZero(k, 2);
    null_space_error.setZero(k);
    manipulability.setZero(k);
    status.setZero(k);
  }

  void truncate(std::size_t rows) {
    const auto k = static_cast<Eigen::Index>(rows);
    const Eigen::Index joints = q.cols();
    time.conservativeResize(k);
    q.conservativeResize(k, joints);
    dq.conservativeResize(k, joints);
    torque.conservativeResize(k, joints);
    x.conservativeResize(k, 2);
    x_desired.conservativeResize(k, 2);
    force.conservativeResize(k, 2);
    obstacle_force.conservativeResize(k, 2);
    null_space_error.conservativeResize(k);
    manipulability.conservativeResize(k);
    status.conservativeResize(k);
  }
};

}  // namespace nsforce
