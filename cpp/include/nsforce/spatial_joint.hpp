// nsforce: the parameters of one joint of a spatial arm (URDF-like) and their construction-time
// checks.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nsforce/spatial_algebra.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// One revolute joint of a SpatialRobot and the link it moves, as a URDF `<joint>` and the
/// `<inertial>` of its child link write them (docs/spatial.md#conventions).
struct SpatialJoint {
  /// Translation of the joint frame from the previous joint's frame (the base for the first
  /// joint), in the previous frame (m): URDF `origin xyz`.
  Eigen::Vector3d origin_xyz = Eigen::Vector3d::Zero();
  /// Rotation of the joint frame, `R = Rz(yaw) Ry(pitch) Rx(roll)` of (roll, pitch, yaw) (rad):
  /// URDF `origin rpy`.
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();
  /// Rotation axis in the joint frame (dimensionless; any non-zero length, normalised on
  /// construction).
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Mass of the link (kg), positive.
  double mass = 0.0;
  /// Centre of mass of the link in the joint frame (m).
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  /// Rotational inertia of the link about its centre of mass, axes of the joint frame (kg m^2):
  /// symmetric positive definite, principal moments obeying the triangle inequality.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  /// Joint position limits (rad), lower <= upper; infinite by default (reported, not enforced).
  double lower_limit = -std::numeric_limits<double>::infinity();
  double upper_limit = std::numeric_limits<double>::infinity();
  /// Joint torque limit (N m), positive; infinite by default (reported, not enforced).
  double torque_limit = std::numeric_limits<double>::infinity();
};

/// A fixed frame on a link (the TCP on the last one): translation (m) and roll-pitch-yaw (rad)
/// relative to the link's joint frame, as a URDF fixed joint's `origin`.
struct SpatialFrame {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();  ///< (m)
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  ///< (rad)
};

namespace detail {

/// Throws std::invalid_argument("<field> must be <what>, got <got>") unless `condition` holds.
inline void require_text(bool condition, const std::string& field, const std::string& what,
                         const std::string& got) {
  if (!condition) throw std::invalid_argument(field + " must be " + what + ", got " + got);
}

/// require() for each of the three entries of `v`: `field[k] must be finite, got <value>`.
inline void require_finite_vector(const Eigen::Vector3d& v, const std::string& field) {
  for (int k = 0; k < 3; ++k) require(std::isfinite(v(k)), field, k, "finite", v(k));
}

/// The inertia checks: finite, symmetric (to 1e-9 of its largest entry), positive definite, and
/// principal moments within the triangle inequality (to 1e-9 of their sum).
inline void require_valid_inertia(const Eigen::Matrix3d& inertia, const std::string& field) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      require(std::isfinite(inertia(r, c)), field, 3 * r + c, "finite (row-major index)",
              inertia(r, c));
    }
  }
  const double scale = inertia.cwiseAbs().maxCoeff();
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  require_text(asymmetry <= 1e-9 * scale, field, "symmetric",
               "a largest |I_rc - I_cr| of " + format_number(asymmetry));
  const Eigen::Vector3d moments =
      spatial::symmetric_eigenvalues(0.5 * (inertia + inertia.transpose()));
  require_text(moments(0) > 0.0, field, "positive definite",
               "a smallest principal moment of " + format_number(moments(0)));
  const double excess = moments(2) - moments(0) - moments(1);
  require_text(excess <= 1e-9 * moments.sum(), field,
               "within the triangle inequality (each principal moment at most the sum of the "
               "other two)",
               "principal moments " + format_number(moments(0)) + ", " + format_number(moments(1)) +
                   ", " + format_number(moments(2)));
}

/// The checks of one joint of the table (construction only): throws std::invalid_argument naming
/// `joints[<index>].<field>`.
inline void validate_spatial_joint(const SpatialJoint& joint, int index) {
  const std::string name = "joints[" + std::to_string(index) + "].";
  require_finite_vector(joint.origin_xyz, name + "origin_xyz");
  require_finite_vector(joint.origin_rpy, name + "origin_rpy");
  require_finite_vector(joint.axis, name + "axis");
  require_finite_vector(joint.com, name + "com");
  require_text(joint.axis.norm() > 0.0, name + "axis", "non-zero", "(0, 0, 0)");
  require(is_positive_finite(joint.mass), name + "mass", -1, "positive and finite", joint.mass);
  require_valid_inertia(joint.inertia, name + "inertia");
  require(!std::isnan(joint.lower_limit), name + "lower_limit", -1, "a number", joint.lower_limit);
  require(!std::isnan(joint.upper_limit) && joint.upper_limit >= joint.lower_limit,
          name + "upper_limit", -1,
          "at least lower_limit (" + format_number(joint.lower_limit) + ")", joint.upper_limit);
  require(!std::isnan(joint.torque_limit) && joint.torque_limit > 0.0, name + "torque_limit", -1,
          "positive", joint.torque_limit);
}

}  // namespace detail

}  // namespace nsforce
