// nsforce benchmarks: what the nsforce side hands to the spatial peer (the Franka Panda in
// Pinocchio, bench_pinocchio_panda.cpp).
//
// Plain Eigen data only, as bench_common.hpp does for the planar arm: the arm's joint table (taken
// from SpatialRobot<7>::panda(), i.e. nsforce's own Panda parameters), the benchmark states and,
// per state, the terms SpatialRobot<7>::compute() gave there (the agreement check's reference);
// and the pose law's states, references and settings, with what nsforce's RobotTaskController<
// SpatialRobot, 7, 6>::step() gave there.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "timing.hpp"

namespace nsforce_bench {

constexpr int kPandaJoints = 7;
using Vec7 = Eigen::Matrix<double, kPandaJoints, 1>;
using Mat7 = Eigen::Matrix<double, kPandaJoints, kPandaJoints>;
using Mat67 = Eigen::Matrix<double, 6, kPandaJoints>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

/// One revolute joint and its link, as URDF writes them (nsforce::SpatialJoint's fields).
struct SpatialJointParameters {
  Eigen::Vector3d origin_xyz = Eigen::Vector3d::Zero();  ///< in the previous joint's frame (m)
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();  ///< R = Rz(yaw) Ry(pitch) Rx(roll) (rad)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       ///< unit, in the joint frame
  double mass = 0.0;                                     ///< (kg)
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< in the joint frame (m)
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     ///< about the COM, joint axes (kg m^2)
};

/// A spatial serial arm: its joints, the TCP frame on the last link and gravity (m/s^2).
struct SpatialArmParameters {
  std::vector<SpatialJointParameters> joints;
  Eigen::Vector3d tcp_xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d tcp_rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();
};

struct SpatialState {
  Vec7 q = Vec7::Zero();
  Vec7 dq = Vec7::Zero();
};

/// What SpatialRobot<7>::compute() gave at one state.
struct SpatialExpected {
  Mat7 mass_matrix = Mat7::Zero();
  Mat7 coriolis_matrix = Mat7::Zero();
  Vec7 coriolis_torque = Vec7::Zero();  ///< C dq
  Vec7 gravity_torque = Vec7::Zero();
  Mat67 jacobian = Mat67::Zero();      ///< rows (v; omega), world axes, at the TCP
  Mat67 jacobian_dot = Mat67::Zero();  ///< its time derivative
  Eigen::Vector3d tcp_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tcp_rotation = Eigen::Matrix3d::Identity();
  std::array<Mat67, kPandaJoints> jacobian_derivatives{};  ///< dJ/dq_k (jacobian_derivatives(q))
};

/// The pose task's reference and the measured wrench at one state (rows (v; omega)).
struct PoseLawInput {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_d, the TCP axes in the world
  Vec6 velocity = Vec6::Zero();
  Vec6 acceleration = Vec6::Zero();
  Vec6 force = Vec6::Zero();           ///< F_d (force; moment)
  Vec6 measured_force = Vec6::Zero();  ///< F_E
};

/// The pose law's settings, the same on both sides: the gains (6 x 6), kn, the secondary task
/// (w_tau, w_man, k_o and its force F) and the characteristic length L of the task's unit scaling
/// D = diag(1, 1, 1, L, L, L) (docs/spatial.md#mixed-units).
struct PoseLawSettings {
  Mat6 kp = Vec6(400, 400, 400, 100, 100, 100).asDiagonal();
  Mat6 kv = Vec6(40, 40, 40, 20, 20, 20).asDiagonal();
  Mat6 kf = Vec6(0, 0, 0.5, 0, 0, 0).asDiagonal();
  double kn = 20.0;
  double torque_weight = 0.01;
  double manipulability_weight = 1000.0;
  double step = 1.0;
  Vec6 secondary_force = (Vec6() << 0, 0, -10, 0, 0, 0).finished();
  double characteristic_length = 0.1;  ///< L (m)

  /// The diagonal of D.
  Vec6 task_scale() const {
    Vec6 scale = Vec6::Ones();
    scale.tail<3>().setConstant(characteristic_length);
    return scale;
  }
};

/// What nsforce's pose-task controller step gave at one pose state.
struct PoseLawExpected {
  Vec7 torque = Vec7::Zero();
  Vec7 null_space_velocity = Vec7::Zero();      ///< phid
  Vec7 null_space_acceleration = Vec7::Zero();  ///< phidd
};

struct SpatialPeerContext {
  std::string label;  ///< "panda"
  SpatialArmParameters arm{};
  std::vector<SpatialState> states;
  std::vector<SpatialExpected> expected;
  std::size_t state_mask = 0;  ///< states.size() - 1 (a power of two)
  /// The pose law's states (near the ready pose, away from the regularised region), one reference
  /// each, the settings and nsforce's step there; pose_states.size() is states.size().
  std::vector<SpatialState> pose_states;
  std::vector<PoseLawInput> pose_inputs;
  PoseLawSettings pose_settings{};
  std::vector<PoseLawExpected> pose_expected;
};

/// Checks the Pinocchio Panda against `context` (into `agreement`) and registers its benchmarks
/// (group "panda") in `runner`; returns metadata for the JSON. Defined in
/// bench_pinocchio_panda.cpp.
JsonObject register_pinocchio_panda(const SpatialPeerContext& context, Runner& runner,
                                    Agreement& agreement);

}  // namespace nsforce_bench
