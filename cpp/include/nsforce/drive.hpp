// nsforce: the drives of a real arm: gear ratio, motor inertia, belt elasticity, torque limit, how
// the motors reach the joints and which side the encoders read (docs/real_robot.md#the-drive).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <string>

#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// How the motors reach the joints.
enum class Transmission : std::uint8_t {
  joint = 0,     ///< motor i drives joint i
  absolute = 1,  ///< base-mounted motors: motor i sets the absolute angle q_1 + ... + q_i
};

/// Which side the controller's encoders read.
enum class EncoderSide : std::uint8_t {
  motor = 0,  ///< q = T^-1 theta_m / r (the motor encoders: the belt's deflection is not seen)
  link = 1,   ///< q read on the links
};

/// The drive of every joint (docs/real_robot.md#the-drive): `B thetaddot_m = tau_m - f(thetadot_m)
/// - s / r`, `H qdd + C qd + g = T^T s + tau_E`, the belt's torque `s = k (theta_m / r - T q) + d
/// (thetadot_m / r - T qd)`, with T the identity (Transmission::joint) or the lower triangle of
/// ones (Transmission::absolute). An infinite stiffness on every motor is the rigid drive: a
/// rigid arm of inertia `H + T^T r^2 B T` with the friction reflected through the gear.
/// Defaults: the paper's gear ratio 6; the rest our choice for a belt-driven arm of this size
/// (docs/real_robot.md#defaults).
template <int N>
struct DriveParameters {
  using Vector = VectorN<N>;
  DriveParameters() : DriveParameters(default_joints<N>) {}
  /// The defaults for an arm of `joints` joints.
  explicit DriveParameters(int joints)
      : gear_ratio(Vector::Constant(joints, 6.0)),
        motor_inertia(Vector::Constant(joints, 3e-3)),
        stiffness(Vector::Constant(joints, 300.0)),
        damping(Vector::Constant(joints, 0.5)),
        torque_limit(Vector::Constant(joints, 3.0)) {}

  Vector gear_ratio;     ///< r = motor angle / link angle (dimensionless, > 0)
  Vector motor_inertia;  ///< B, rotor and pulley, motor side (kg m^2)
  Vector stiffness;      ///< k, belt, link side (N m/rad); infinite on every motor: rigid
  Vector damping;        ///< d, belt, link side (N m s/rad)
  Vector torque_limit;   ///< |tau_m| limit, motor side (N m); infinite: none
  Transmission transmission = Transmission::absolute;
  EncoderSide measure = EncoderSide::motor;

  int joint_count() const noexcept { return joint_count_of<N>(gear_ratio.size()); }
  /// Whether the belts are rigid (every stiffness infinite).
  bool rigid() const noexcept { return stiffness.size() > 0 && stiffness.array().isInf().all(); }

  /// Throws std::invalid_argument naming the field (`<name>.stiffness[1]`) and the value.
  void validate(int joints, const std::string& name = "drive") const {
    const auto positive_or_infinite = [](double v) { return v > 0.0 && !std::isnan(v); };
    using detail::require_joint_field;
    require_joint_field(gear_ratio, joints, name, "gear_ratio", detail::is_positive_finite,
                        "positive and finite");
    require_joint_field(motor_inertia, joints, name, "motor_inertia", detail::is_positive_finite,
                        "positive and finite");
    require_joint_field(stiffness, joints, name, "stiffness", positive_or_infinite,
                        "positive (inf: a rigid belt)");
    require_joint_field(damping, joints, name, "damping", detail::is_non_negative_finite,
                        "finite and non-negative");
    require_joint_field(torque_limit, joints, name, "torque_limit", positive_or_infinite,
                        "positive (inf: none)");
    const bool all_infinite = stiffness.array().isInf().all();
    const bool none_infinite = !stiffness.array().isInf().any();
    detail::require(all_infinite || none_infinite, detail::field_name(name, "stiffness"), -1,
                    "finite on every joint or infinite on every joint",
                    stiffness.array().isInf().count());
    detail::require(transmission == Transmission::joint || transmission == Transmission::absolute,
                    detail::field_name(name, "transmission"), -1, "joint or absolute",
                    static_cast<double>(transmission));
    detail::require(measure == EncoderSide::motor || measure == EncoderSide::link,
                    detail::field_name(name, "measure"), -1, "motor or link",
                    static_cast<double>(measure));
  }

  // The transmission's map T (link angles -> the motors' angles over the gear) and its inverse,
  // for vectors: noexcept, allocation-free, `out` may not alias `in`.

  /// out = T in (motor-axis angles of link angles).
  void to_motor_axes(const Vector& in, Vector& out) const noexcept {
    double sum = 0.0;
    for (Eigen::Index i = 0; i < in.size(); ++i) {
      sum = transmission == Transmission::absolute ? sum + in(i) : in(i);
      out(i) = sum;
    }
  }
  /// out = T^-1 in (link angles of motor-axis angles).
  void from_motor_axes(const Vector& in, Vector& out) const noexcept {
    for (Eigen::Index i = 0; i < in.size(); ++i) {
      out(i) = transmission == Transmission::absolute && i > 0 ? in(i)-in(i - 1) : in(i);
    }
  }
  /// out = T^T in (joint torques of motor-axis torques).
  void to_joint_torques(const Vector& in, Vector& out) const noexcept {
    double sum = 0.0;
    for (Eigen::Index i = in.size() - 1; i >= 0; --i) {
      sum = transmission == Transmission::absolute ? sum + in(i) : in(i);
      out(i) = sum;
    }
  }
  /// out = T^-T in (motor-axis torques of joint torques).
  void from_joint_torques(const Vector& in, Vector& out) const noexcept {
    const Eigen::Index n = in.size();
    for (Eigen::Index i = 0; i < n; ++i) {
      out(i) = transmission == Transmission::absolute && i + 1 < n ? in(i)-in(i + 1) : in(i);
    }
  }
};

}  // namespace nsforce
