// nsforce: the environment the controller does not know: a wall at the TCP and circular bars that
// may touch any link (penalty contacts, docs/method.md#equations).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// A wall occupying `y > y`, touched at the TCP. Normal force `fn = max(0, k pen + b ydot)` where
/// `pen = y_tcp - y > 0`; optional Coulomb-like friction `ft = -mu fn tanh(xdot / v_eps)`.
struct Wall {
  double y = 0.65;         ///< m
  double stiffness = 1e4;  ///< N/m
  double damping = 20.0;   ///< N s/m
  double friction = 0.0;   ///< mu (dimensionless)
  double v_eps = 1e-3;     ///< m/s, smoothing of the friction sign

  /// Throws std::invalid_argument naming the field (`<name>.stiffness`) and the value.
  void validate(const std::string& name = "wall") const {
    detail::require(std::isfinite(y), detail::field_name(name, "y"), -1, "finite", y);
    detail::require(detail::is_non_negative_finite(stiffness),
                    detail::field_name(name, "stiffness"), -1, "finite and non-negative",
                    stiffness);
    detail::require(detail::is_non_negative_finite(damping), detail::field_name(name, "damping"),
                    -1, "finite and non-negative", damping);
    detail::require(detail::is_non_negative_finite(friction), detail::field_name(name, "friction"),
                    -1, "finite and non-negative", friction);
    detail::require(detail::is_positive_finite(v_eps), detail::field_name(name, "v_eps"), -1,
                    "positive and finite", v_eps);
  }
};

/// A circular bar (an obstacle the controller does not know). Each link touches it at the point of
/// the link segment closest to the centre; where `pen = radius - dist > 0`,
/// `fn = max(0, k pen - b (n . v_c))` along the outward normal n (centre to point).
struct Obstacle {
  Vector2 center = Vector2(-0.085, 0.085);  ///< m
  double radius = 0.02;                     ///< m
  double stiffness = 2e4;                   ///< N/m
  double damping = 20.0;                    ///< N s/m

  /// Throws std::invalid_argument naming the field (`<name>.radius`, `<name>.center[1]`) and the
  /// value. The Environment validates bar i as `obstacles[i]`.
  void validate(const std::string& name = "obstacle") const {
    detail::require_each(center, detail::is_finite, detail::field_name(name, "center"), "finite");
    detail::require(detail::is_positive_finite(radius), detail::field_name(name, "radius"), -1,
                    "positive and finite", radius);
    detail::require(detail::is_non_negative_finite(stiffness),
                    detail::field_name(name, "stiffness"), -1, "finite and non-negative",
                    stiffness);
    detail::require(detail::is_non_negative_finite(damping), detail::field_name(name, "damping"),
                    -1, "finite and non-negative", damping);
  }
};

/// Contact forces at one state. Sized once for an environment; evaluate() never reallocates.
template <int N>
struct ContactForces {
  VectorN<N> joint_torque = VectorN<N>::Zero(default_joints<N>);  ///< tau_E = sum J_c^T f_c (N m)
  Vector2 tcp_force = Vector2::Zero();       ///< F_E: the force the TCP exerts ON the wall (N)
  Vector2 obstacle_force = Vector2::Zero();  ///< sum of the forces on the robot from every bar (N)
  std::vector<Vector2> obstacle_forces;      ///< force on the robot from each bar (N)
  bool wall_contact = false;
  bool obstacle_contact = false;

  ContactForces() = default;
  /// Zeros for `obstacle_count` bars and an arm of `joints` joints (N, or its count for
  /// kRuntimeJoints).
  explicit ContactForces(std::size_t obstacle_count, int joints = default_joints<N>)
      : joint_torque(VectorN<N>::Zero(joints)), obstacle_forces(obstacle_count, Vector2::Zero()) {}
};

/// The wall (optional) and any number of bars. Configured once (validated, throws
/// std::invalid_argument naming the field); evaluate() is noexcept and allocation-free.
class Environment {
 public:
  Environment() = default;
  Environment(bool has_wall, const Wall& wall, std::vector<Obstacle> obstacles)
      : has_wall_(has_wall), wall_(wall), obstacles_(std::move(obstacles)) {
    if (has_wall_) wall_.validate("wall");
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      obstacles_[i].validate("obstacles[" + std::to_string(i) + "]");
    }
  }

  bool has_wall() const noexcept { return has_wall_; }
  const Wall& wall() const noexcept { return wall_; }
  const std::vector<Obstacle>& obstacles() const noexcept { return obstacles_; }

  /// A ContactForces sized for this environment and an arm of `joints` joints.
  template <int N>
  ContactForces<N> make_forces(int joints = default_joints<N>) const {
    return ContactForces<N>(obstacles_.size(), joints);
  }

  /// Contact forces at the state in `data` (kinematics filled). `forces` must come from
  /// make_forces() of this environment (its per-bar vector is used, not resized).
  template <int N>
  void evaluate(const PlanarRobot<N>& robot, const RobotData<N>& data,
                ContactForces<N>& forces) const noexcept {
    forces.joint_torque.setZero(robot.joint_count());
    forces.tcp_force.setZero();
    forces.obstacle_force.setZero();
    forces.wall_contact = false;
    forces.obstacle_contact = false;
    const VectorN<N>& dq = data.joint_velocities;

    if (has_wall_) {
      const double penetration = data.tcp_position(1) - wall_.y;
      if (penetration > 0.0) {
        const Vector2 tcp_velocity = data.jacobian * dq;
        const double normal =
            std::max(0.0, wall_.stiffness * penetration + wall_.damping * tcp_velocity(1));
        // (tanh is the dearest operation of the contact model: skipped without friction.)
        const double tangential =
            wall_.friction == 0.0
                ? 0.0
                : -wall_.friction * normal * std::tanh(tcp_velocity(0) / wall_.v_eps);
        const Vector2 on_robot(tangential, -normal);
        forces.joint_torque.noalias() += data.jacobian.transpose() * on_robot;
        forces.tcp_force = -on_robot;
        forces.wall_contact = normal > 0.0;
      }
    }

    const std::size_t count = std::min(obstacles_.size(), forces.obstacle_forces.size());
    for (std::size_t index = 0; index < count; ++index) {
      const Obstacle& bar = obstacles_[index];
      Vector2 total = Vector2::Zero();
      Vector2 joint = Vector2::Zero();
      for (int link = 0; link < robot.joint_count(); ++link) {
        const Vector2 direction(data.cos_absolute(link), data.sin_absolute(link));
        const double length = robot.lengths()(link);
        const double along = std::clamp((bar.center - joint).dot(direction), 0.0, length);
        const Vector2 point = joint + along * direction;
        joint += length * direction;
        // The start of link i > 0 is the end of link i - 1: one contact, counted there.
        if (link > 0 && along <= 0.0) continue;
        const Vector2 offset = point - bar.center;
        const double distance = offset.norm();
        const double penetration = bar.radius - distance;
        if (!(penetration > 0.0)) continue;
        const Vector2 normal =
            distance < 1e-12 ? Vector2(-direction(1), direction(0)) : Vector2(offset / distance);
        const Matrix2N<N> point_jacobian =
            robot.point_jacobian_from_trig(data.cos_absolute, data.sin_absolute, link, along);
        const Vector2 point_velocity = point_jacobian * dq;
        const double magnitude =
            std::max(0.0, bar.stiffness * penetration - bar.damping * normal.dot(point_velocity));
        const Vector2 on_robot = magnitude * normal;
        forces.joint_torque.noalias() += point_jacobian.transpose() * on_robot;
        total += on_robot;
        if (magnitude > 0.0) forces.obstacle_contact = true;
      }
      forces.obstacle_forces[index] = total;
      forces.obstacle_force += total;
    }
  }

 private:
  bool has_wall_ = false;
  Wall wall_{};
  std::vector<Obstacle> obstacles_{};
};

}  // namespace nsforce
