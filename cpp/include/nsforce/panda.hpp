// nsforce: the parameters of the Franka Emika Panda's arm, for SpatialRobot<N>::panda().
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "nsforce/spatial_joint.hpp"

namespace nsforce {

/// The Panda's arm: its seven revolute joints with their links (no hand), the TCP at the flange
/// (panda_link8) and the joint and torque limits.
struct PandaArm {
  std::vector<SpatialJoint> joints;
  SpatialFrame flange;
};

/// The Panda's arm as example-robot-data 6.0.0 gives it (axes (0, 0, 1), inertial rpy zero).
inline PandaArm panda_arm() {
  using Vector3 = Eigen::Vector3d;
  // Source: example-robot-data 6.0.0, robots/panda_description/urdf/panda.urdf (the arm's seven
  // revolute joints panda_joint1..7, the <inertial> of panda_link1..7, and the fixed joint
  // panda_joint8 to the flange panda_link8). m, rad, kg, kg m^2; ixx iyy izz ixy ixz iyz.
  constexpr double half_pi = 1.57079632679489661923;
  struct Row {
    double xyz[3];
    double rpy[3];
    double mass;
    double com[3];
    double inertia[6];
    double lower;
    double upper;
    double torque;
  };
  static constexpr Row rows[7] = {
      {{0, 0, 0.333},
       {0, 0, 0},
       4.970684,
       {0.003875, 0.002081, -0.04762},
       {0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169},
       -2.8973,
       2.8973,
       87.0},
      {{0, 0, 0},
       {-half_pi, 0, 0},
       0.646926,
       {-0.003141, -0.02872, 0.003495},
       {0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704},
       -1.7628,
       1.7628,
       87.0},
      {{0, -0.316, 0},
       {half_pi, 0, 0},
       3.228604,
       {0.027518, 0.039252, -0.066502},
       {0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805},
       -2.8973,
       2.8973,
       87.0},
      {{0.0825, 0, 0},
       {half_pi, 0, 0},
       3.587895,
       {-0.05317, 0.104419, 0.027454},
       {0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641},
       -3.0718,
       -0.0698,
       87.0},
      {{-0.0825, 0.384, 0},
       {-half_pi, 0, 0},
       1.225946,
       {-0.011953, 0.041065, -0.038437},
       {0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229},
       -2.8973,
       2.8973,
       12.0},
      {{0, 0, 0},
       {half_pi, 0, 0},
       1.666555,
       {0.060149, -0.014117, -0.010517},
       {0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341},
       -0.0175,
       3.7525,
       12.0},
      {{0.088, 0, 0},
       {half_pi, 0, 0},
       0.735522,
       {0.010517, -0.004252, 0.061597},
       {0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741},
       -2.8973,
       2.8973,
       12.0},
  };
  std::vector<SpatialJoint> joints(7);
  for (std::size_t i = 0; i < 7; ++i) {
    const Row& row = rows[i];
    SpatialJoint& joint = joints[i];
    joint.origin_xyz = Vector3(row.xyz[0], row.xyz[1], row.xyz[2]);
    joint.origin_rpy = Vector3(row.rpy[0], row.rpy[1], row.rpy[2]);
    joint.axis = Vector3::UnitZ();
    joint.mass = row.mass;
    joint.com = Vector3(row.com[0], row.com[1], row.com[2]);
    const double* in = row.inertia;
    joint.inertia << in[0], in[3], in[4], in[3], in[1], in[5], in[4], in[5], in[2];
    joint.lower_limit = row.lower;
    joint.upper_limit = row.upper;
    joint.torque_limit = row.torque;
  }
  SpatialFrame flange;
  flange.xyz = Vector3(0.0, 0.0, 0.107);
  return PandaArm{joints, flange};
}

}  // namespace nsforce
