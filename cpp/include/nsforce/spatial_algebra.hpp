// nsforce: spatial vector algebra of the spatial arm: 3-vector cross products, rotations (axis
// angle, URDF roll-pitch-yaw), the cross products of 6-vector motions and forces and the Coriolis
// factor of a rigid body. Spatial 6-vectors are (angular; linear), in world coordinates at the
// world origin (docs/spatial.md#conventions).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace nsforce::spatial {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// a x b (written out: Eigen's cross() needs the Geometry module, which costs compile time).
inline Vector3 cross(const Vector3& a, const Vector3& b) noexcept {
  return Vector3(a(1) * b(2) - a(2) * b(1), a(2) * b(0) - a(0) * b(2), a(0) * b(1) - a(1) * b(0));
}

inline Matrix3 skew(const Vector3& v) noexcept {
  Matrix3 s;
  s << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return s;
}

/// Rotation by `angle` (rad) about the unit `axis` (Rodrigues).
inline Matrix3 axis_rotation(const Vector3& axis, double angle) noexcept {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const Matrix3 k = skew(axis);
  return Matrix3::Identity() + s * k + (1.0 - c) * (k * k);
}

/// v x m for motions: (w x a; w x b + u x a).
inline Vector6 motion_cross(const Vector6& v, const Vector6& m) noexcept {
  Vector6 out;
  const Vector3 w = v.template head<3>();
  const Vector3 u = v.template tail<3>();
  const Vector3 a = m.template head<3>();
  const Vector3 b = m.template tail<3>();
  out.template head<3>() = cross(w, a);
  out.template tail<3>() = cross(w, b) + cross(u, a);
  return out;
}

/// v x* f for a force f = (n; f): (w x n + u x f; w x f).
inline Vector6 force_cross(const Vector6& v, const Vector6& f) noexcept {
  Vector6 out;
  const Vector3 w = v.template head<3>();
  const Vector3 u = v.template tail<3>();
  const Vector3 moment = f.template head<3>();
  const Vector3 linear = f.template tail<3>();
  out.template head<3>() = cross(w, moment) + cross(u, linear);
  out.template tail<3>() = cross(w, linear);
  return out;
}

/// B(I, v) = 1/2 ((v x*) I - I (v x) + (I v) xbar*), where (f xbar*) v = v x* f.
inline Matrix6 coriolis_factor(const Matrix6& inertia, const Vector6& v) noexcept {
  const Matrix3 w = skew(v.template head<3>());
  const Matrix3 u = skew(v.template tail<3>());
  Matrix6 motion;  // v x
  motion << w, Matrix3::Zero(), u, w;
  Matrix6 force;  // v x* = -(v x)^T
  force << w, u, Matrix3::Zero(), w;
  const Vector6 momentum = inertia * v;
  const Matrix3 n = skew(momentum.template head<3>());
  const Matrix3 f = skew(momentum.template tail<3>());
  Matrix6 bar;  // f xbar*
  bar << -n, -f, -f, Matrix3::Zero();
  Matrix6 out;
  out.noalias() = force * inertia;
  out.noalias() -= inertia * motion;
  out += bar;
  return 0.5 * out;
}

/// `Rz(rpy(2)) Ry(rpy(1)) Rx(rpy(0))` (rpy in rad): the URDF rotation of an origin.
inline Matrix3 rpy_rotation(const Vector3& rpy) noexcept {
  const double cr = std::cos(rpy(0));
  const double sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1));
  const double sp = std::sin(rpy(1));
  const double cy = std::cos(rpy(2));
  const double sy = std::sin(rpy(2));
  Matrix3 r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

/// Eigenvalues of a symmetric 3 x 3 matrix, ascending (closed form, to round-off of its norm).
inline Vector3 symmetric_eigenvalues(const Matrix3& a) noexcept {
  const double off = a(0, 1) * a(0, 1) + a(0, 2) * a(0, 2) + a(1, 2) * a(1, 2);
  const double mean = a.trace() / 3.0;
  const double spread = (a(0, 0) - mean) * (a(0, 0) - mean) + (a(1, 1) - mean) * (a(1, 1) - mean) +
                        (a(2, 2) - mean) * (a(2, 2) - mean) + 2.0 * off;
  const double p = std::sqrt(spread / 6.0);
  if (!(p > 0.0)) return Vector3::Constant(mean);
  const Matrix3 b = (a - mean * Matrix3::Identity()) / p;
  const double det = b(0, 0) * (b(1, 1) * b(2, 2) - b(1, 2) * b(2, 1)) -
                     b(0, 1) * (b(1, 0) * b(2, 2) - b(1, 2) * b(2, 0)) +
                     b(0, 2) * (b(1, 0) * b(2, 1) - b(1, 1) * b(2, 0));
  const double r = std::max(-1.0, std::min(1.0, 0.5 * det));
  const double phi = std::acos(r) / 3.0;
  constexpr double third_turn = 2.09439510239319549231;  // 2 pi / 3
  const double largest = mean + 2.0 * p * std::cos(phi);
  const double smallest = mean + 2.0 * p * std::cos(phi + third_turn);
  return Vector3(smallest, 3.0 * mean - largest - smallest, largest);
}

}  // namespace nsforce::spatial
