// nsforce: orientation errors of the pose tasks: the planar angle wrapped to (-pi, pi] and the
// spatial rotation vector log(R_d R^T) (docs/method.md#orientation-errors).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "nsforce/spatial_algebra.hpp"

namespace nsforce {

using spatial::Matrix3;
using spatial::skew;
using spatial::Vector3;

inline constexpr double kPi = 3.14159265358979323846;

/// `angle` (rad) wrapped to (-pi, pi]: the planar pose task's angle error. -pi maps to pi.
inline double wrap_angle(double angle) noexcept {
  // std::remainder is exact: angle - 2 pi n with n the nearest integer, in [-pi, pi].
  const double wrapped = std::remainder(angle, 2.0 * kPi);
  return wrapped <= -kPi ? wrapped + 2.0 * kPi : wrapped;
}

/// The SO(3) logarithm: the rotation vector `theta * axis` (rad) of the rotation matrix `rotation`,
/// with `0 <= theta <= pi`. Through the unit quaternion (Eigen's conversion, accurate at every
/// angle) with a non-negative scalar part: `theta = 2 atan2(|v|, w)`, no loss of precision near 0
/// or near pi. At exactly pi the axis's sign is the conversion's choice (both name the same
/// rotation). A `rotation` that is not orthonormal gives the log of the nearest quaternion's
/// rotation: callers validate their inputs. Non-finite entries give non-finite results.
inline Vector3 rotation_log(const Matrix3& rotation) noexcept {
  Eigen::Quaterniond quaternion(rotation);
  quaternion.normalize();
  if (quaternion.w() < 0.0) quaternion.coeffs() = -quaternion.coeffs();
  const Vector3 vector_part = quaternion.vec();
  const double sine_half = vector_part.norm();
  if (sine_half == 0.0) return Vector3::Zero();
  const double angle = 2.0 * std::atan2(sine_half, quaternion.w());
  return (angle / sine_half) * vector_part;
}

/// The rotation matrix exp([v]x) of the rotation vector `v` (rad), Rodrigues' formula.
inline Matrix3 rotation_exp(const Vector3& v) noexcept {
  const double angle = v.norm();
  return angle > 0.0 ? spatial::axis_rotation(v / angle, angle) : Matrix3::Identity();
}

/// The spatial orientation error `e_o = log(R_d R^T)` (rad): the rotation vector, in world axes,
/// that turns the actual orientation `actual` (R) into the desired one `desired` (R_d) the short
/// way; `|e_o| <= pi`, zero at `R = R_d`, and `e(R_d, R) = -e(R, R_d)` below pi.
inline Vector3 orientation_error(const Matrix3& desired, const Matrix3& actual) noexcept {
  return rotation_log(desired * actual.transpose());
}

/// The inverse of SO(3)'s left Jacobian at the rotation vector `e` (rad):
/// `J_l^-1(e) = I - [e]x / 2 + (1 / theta^2 - (1 + cos theta) / (2 theta sin theta)) [e]x^2`,
/// `theta = |e|`, with `(1 + cos theta) / sin theta` written `cot(theta / 2)` (no 0 / 0 at pi,
/// where the coefficient is 1 / pi^2) and the series `1/12 + theta^2 / 720` below 1e-4 rad.
inline Matrix3 so3_left_jacobian_inverse(const Vector3& e) noexcept {
  const double theta = e.norm();
  const double half = 0.5 * theta;
  const double coefficient =
      theta < 1e-4 ? 1.0 / 12.0 + theta * theta / 720.0
                   : 1.0 / (theta * theta) - std::cos(half) / (2.0 * theta * std::sin(half));
  const Matrix3 e_cross = skew(e);
  return Matrix3::Identity() - 0.5 * e_cross + coefficient * e_cross * e_cross;
}

/// The time derivative of `e_o = orientation_error(desired, actual)` (rad/s) when the desired
/// frame turns at `desired_rate` (omega_d) and the actual one at `actual_rate` (omega), both world
/// angular velocities (rad/s): `d/dt e_o = J_l^-1(e_o) (omega_d - R_d R^T omega)`. At `R = R_d`
/// it is `omega_d - omega`, the velocity error the pose task uses; nearby the two differ by
/// O(|e_o| |omega|) (docs/method.md#orientation-errors).
inline Vector3 orientation_error_rate(const Matrix3& desired, const Matrix3& actual,
                                      const Vector3& desired_rate,
                                      const Vector3& actual_rate) noexcept {
  const Matrix3 error_rotation = desired * actual.transpose();
  return so3_left_jacobian_inverse(rotation_log(error_rotation)) *
         (desired_rate - error_rotation * actual_rate);
}

}  // namespace nsforce
