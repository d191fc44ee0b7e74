// nsforce: the planar arm's per-state workspace (RobotData): every kinematic and dynamic quantity
// of a PlanarRobot at one (q, dq).
#pragma once

#include <Eigen/Core>

#include "nsforce/types.hpp"

namespace nsforce {

/// Per-state workspace of a PlanarRobot: every kinematic and dynamic quantity at one (q, dq).
/// Filled by PlanarRobot::compute(); reused every step, never reallocated.
template <int N>
struct RobotData {
  RobotData() : RobotData(default_joints<N>) {}
  /// Zeros (ones for the cosines, H = I) for an arm of `joints` joints: N, or any count up to
  /// kMaxRuntimeJoints for kRuntimeJoints.
  explicit RobotData(int joints)
      : joint_angles(VectorN<N>::Zero(joints)),
        joint_velocities(VectorN<N>::Zero(joints)),
        absolute_angles(VectorN<N>::Zero(joints)),
        absolute_rates(VectorN<N>::Zero(joints)),
        cos_absolute(VectorN<N>::Ones(joints)),
        sin_absolute(VectorN<N>::Zero(joints)),
        cos_relative(MatrixNN<N>::Ones(joints, joints)),
        sin_relative(MatrixNN<N>::Zero(joints, joints)),
        jacobian(Matrix2N<N>::Zero(kTaskDim, joints)),
        jacobian_dot(Matrix2N<N>::Zero(kTaskDim, joints)),
        mass_matrix(MatrixNN<N>::Identity(joints, joints)),
        coriolis_matrix(MatrixNN<N>::Zero(joints, joints)),
        coriolis_torque(VectorN<N>::Zero(joints)),
        gravity_torque(VectorN<N>::Zero(joints)) {}

  VectorN<N> joint_angles;                 ///< q (rad)
  VectorN<N> joint_velocities;             ///< dq (rad/s)
  VectorN<N> absolute_angles;              ///< th_i = q_1 + ... + q_i (rad)
  VectorN<N> absolute_rates;               ///< thd_i (rad/s)
  VectorN<N> cos_absolute;                 ///< cos th_i
  VectorN<N> sin_absolute;                 ///< sin th_i
  MatrixNN<N> cos_relative;                ///< cos(th_a - th_b)
  MatrixNN<N> sin_relative;                ///< sin(th_a - th_b)
  Vector2 tcp_position = Vector2::Zero();  ///< x (m)
  Matrix2N<N> jacobian;                    ///< J = dx/dq (m/rad)
  Matrix2N<N> jacobian_dot;                ///< dJ/dt (m/(rad s))
  MatrixNN<N> mass_matrix;                 ///< H(q) (kg m^2)
  MatrixNN<N> coriolis_matrix;             ///< Christoffel C(q, dq) (kg m^2/s)
  VectorN<N> coriolis_torque;              ///< C(q, dq) dq (N m)
  VectorN<N> gravity_torque;               ///< g(q) (N m)

  /// The joint count this workspace is sized for.
  int joints() const noexcept { return joint_count_of<N>(joint_angles.size()); }
};

}  // namespace nsforce
