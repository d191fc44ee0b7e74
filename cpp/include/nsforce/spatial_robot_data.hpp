// nsforce: SpatialRobotData<N>, the per-state workspace of a SpatialRobot<N>.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "nsforce/types.hpp"

namespace nsforce {

/// 6 x N: a spatial Jacobian, rows (v; omega).
template <int N>
using Matrix6N = Eigen::Matrix<double, 6, N, Eigen::ColMajor, 6, max_joints<N>>;

/// Per-state workspace of a SpatialRobot: the frames of the chain at one (q, dq) and every
/// quantity SpatialRobot::compute() fills. Fixed or bounded storage: reused, never reallocated.
///
/// Spatial vectors are 6-vectors (angular; linear) in world coordinates, taken at the world
/// origin: a motion (omega (rad/s); velocity of the body point at the origin (m/s)) or a force
/// (moment about the origin (N m); force (N)).
template <int N>
struct SpatialRobotData {
  static constexpr int kStorage = max_joints<N>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;

  SpatialRobotData() : SpatialRobotData(default_joints<N>) {}
  /// Zeros (H = I) for an arm of `joints` joints: N, or up to kMaxRuntimeJoints for
  /// kRuntimeJoints.
  explicit SpatialRobotData(int joints)
      : joint_angles(VectorN<N>::Zero(joints)),
        joint_velocities(VectorN<N>::Zero(joints)),
        jacobian(Matrix6N<N>::Zero(6, joints)),
        jacobian_dot(Matrix6N<N>::Zero(6, joints)),
        mass_matrix(MatrixNN<N>::Identity(joints, joints)),
        coriolis_matrix(MatrixNN<N>::Zero(joints, joints)),
        coriolis_torque(VectorN<N>::Zero(joints)),
        gravity_torque(VectorN<N>::Zero(joints)) {
    for (int i = 0; i < kStorage; ++i) {
      const auto k = static_cast<std::size_t>(i);
      rotations[k].setIdentity();
      origins[k].setZero();
      axes[k] = Eigen::Vector3d::UnitZ();
      coms[k].setZero();
      motion[k].setZero();
      motion_rate[k].setZero();
      velocity[k].setZero();
      inertia[k].setZero();
    }
  }

  VectorN<N> joint_angles;                          ///< q (rad)
  VectorN<N> joint_velocities;                      ///< dq (rad/s)
  std::array<Eigen::Matrix3d, kStorage> rotations;  ///< R_i: joint frame i in the world (after q_i)
  std::array<Eigen::Vector3d, kStorage> origins;    ///< p_i: joint frame i's origin (m)
  std::array<Eigen::Vector3d, kStorage> axes;       ///< z_i: joint i's unit axis in the world
  std::array<Eigen::Vector3d, kStorage> coms;       ///< c_i: link i's centre of mass (m)
  /// S_i = (z_i; p_i x z_i): joint i's motion per unit rate ((rad/s; m/s) per rad/s).
  std::array<Vector6, kStorage> motion;
  /// dS_i/dt = v_i x S_i ((rad/s^2; m/s^2) per rad/s).
  std::array<Vector6, kStorage> motion_rate;
  /// v_i = sum_{k <= i} S_k dq_k: link i's spatial velocity (rad/s; m/s).
  std::array<Vector6, kStorage> velocity;
  /// Link i's spatial inertia at the world origin, world axes (kg m^2, kg m; kg).
  std::array<Matrix6, kStorage> inertia;
  Eigen::Vector3d tcp_position = Eigen::Vector3d::Zero();      ///< (m)
  Eigen::Matrix3d tcp_rotation = Eigen::Matrix3d::Identity();  ///< TCP axes in the world
  Matrix6N<N> jacobian;         ///< J: TCP (v (m/rad); omega (1)) per joint rate, world axes
  Matrix6N<N> jacobian_dot;     ///< dJ/dt (m/(rad s); 1/s)
  MatrixNN<N> mass_matrix;      ///< H(q) (kg m^2)
  MatrixNN<N> coriolis_matrix;  ///< Christoffel C(q, dq) (kg m^2/s)
  VectorN<N> coriolis_torque;   ///< C(q, dq) dq (N m)
  VectorN<N> gravity_torque;    ///< g(q) (N m)

  /// The joint count this workspace is sized for.
  int joints() const noexcept { return joint_count_of<N>(joint_angles.size()); }
};

}  // namespace nsforce
