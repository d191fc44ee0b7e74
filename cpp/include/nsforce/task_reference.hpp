// nsforce: the task reference the controller tracks at one instant.
#pragma once

#include <Eigen/Core>

#include "nsforce/types.hpp"

namespace nsforce {

/// Entries of a task's position: M, except for the spatial pose task (M = 6), whose position is
/// the TCP's 3 coordinates and whose orientation is a rotation matrix (docs/spatial.md#tasks).
template <int M>
inline constexpr int task_position_dim = M == 6 ? 3 : M;

namespace detail {
/// The orientation member of a reference: only the spatial pose task (M = 6) has one.
template <int M>
struct TaskOrientation {};
template <>
struct TaskOrientation<6> {
  /// R_d: the desired TCP axes in the world (a rotation matrix; identity by default).
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
};
}  // namespace detail

/// The reference of an M-dimensional task at one instant: the desired position x_d (planar
/// position: (x, y) in m; planar pose: (x, y, phi) in m and rad; spatial: the TCP's (x, y, z) in m,
/// plus `orientation` for the pose task), velocity xd_d (m/s, rad/s), acceleration xdd_d (m/s^2,
/// rad/s^2) and the desired force F_d (N, N m) the TCP exerts on the environment.
template <int M>
struct TaskReferenceOf : detail::TaskOrientation<M> {
  VectorM<task_position_dim<M>> position = VectorM<task_position_dim<M>>::Zero();
  VectorM<M> velocity = VectorM<M>::Zero();
  VectorM<M> acceleration = VectorM<M>::Zero();
  VectorM<M> force = VectorM<M>::Zero();
};

/// The planar position task's reference: TCP position (m), velocity (m/s), acceleration (m/s^2)
/// and F_d (N).
using TaskReference = TaskReferenceOf<kTaskDim>;

}  // namespace nsforce
