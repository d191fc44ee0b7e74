// Shared by the spatial checks: random 3-D chains (URDF-like joint tables with random origins,
// axes, masses, centres of mass and inertias that satisfy the triangle inequality) and the draws
// they are made of, on top of support.hpp's uniform().
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "nsforce/spatial_joint.hpp"
#include "support.hpp"

namespace nsforce_test {

/// A spatial robot's parameters as the checks keep them: the SpatialRobot constructor's arguments.
struct SpatialParameters {
  std::vector<nsforce::SpatialJoint> joints;
  nsforce::SpatialFrame tcp;
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);
  int dof() const { return static_cast<int>(joints.size()); }
};

inline Eigen::Vector3d uniform_vector3(std::mt19937& generator, double low, double high) {
  return Eigen::Vector3d(uniform(generator, low, high), uniform(generator, low, high),
                         uniform(generator, low, high));
}

/// A rotation from a normalised random quaternion.
inline Eigen::Matrix3d random_rotation(std::mt19937& generator) {
  Eigen::Quaterniond quaternion(uniform(generator, -1, 1), uniform(generator, -1, 1),
                                uniform(generator, -1, 1), uniform(generator, -1, 1));
  quaternion.normalize();
  return quaternion.toRotationMatrix();
}

/// Principal moments (a, b, c) with c within [|a - b|, a + b], in a random orientation (kg m^2).
inline Eigen::Matrix3d random_inertia(std::mt19937& generator) {
  const double a = uniform(generator, 0.005, 0.1);
  const double b = uniform(generator, 0.005, 0.1);
  const double c = uniform(generator, std::abs(a - b) + 1e-3, a + b - 1e-3);
  const Eigen::Matrix3d r = random_rotation(generator);
  Eigen::Matrix3d inertia = r * Eigen::Vector3d(a, b, c).asDiagonal() * r.transpose();
  return 0.5 * (inertia + inertia.transpose());
}

/// A random chain of `dof` joints (origins within 0.3 m, any rotation, unnormalised axes, masses
/// 0.3 to 4 kg, centres of mass within 0.15 m), its TCP and a random gravity vector.
inline SpatialParameters random_spatial_parameters(std::mt19937& generator, int dof) {
  SpatialParameters p;
  for (int i = 0; i < dof; ++i) {
    nsforce::SpatialJoint joint;
    joint.origin_xyz = uniform_vector3(generator, -0.3, 0.3);
    joint.origin_rpy = uniform_vector3(generator, -kPi, kPi);
    joint.axis = uniform_vector3(generator, -1.0, 1.0);  // not normalised: the robot does it
    joint.mass = uniform(generator, 0.3, 4.0);
    joint.com = uniform_vector3(generator, -0.15, 0.15);
    joint.inertia = random_inertia(generator);
    p.joints.push_back(joint);
  }
  p.tcp.xyz = uniform_vector3(generator, -0.2, 0.2);
  p.tcp.rpy = uniform_vector3(generator, -kPi, kPi);
  p.gravity = uniform_vector3(generator, -10.0, 10.0);
  return p;
}

}  // namespace nsforce_test
