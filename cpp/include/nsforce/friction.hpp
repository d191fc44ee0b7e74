// nsforce: gear friction on the motor side of a drive, and the controller's compensator of it
// (docs/real_robot.md#friction).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <string>

#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

namespace detail {
/// The checks of the terms friction and compensator share: `coulomb` and `viscous` finite and
/// non-negative, `smoothing_velocity` positive and finite, one entry per motor.
template <typename Terms>
void require_friction_terms(const Terms& terms, int joints, const std::string& name) {
  require_joint_field(terms.coulomb, joints, name, "coulomb", is_non_negative_finite,
                      "finite and non-negative");
  require_joint_field(terms.viscous, joints, name, "viscous", is_non_negative_finite,
                      "finite and non-negative");
  require_joint_field(terms.smoothing_velocity, joints, name, "smoothing_velocity",
                      is_positive_finite, "positive and finite");
}
}  // namespace detail

/// Gear friction per motor, opposing the motor's velocity w (rad/s, motor side):
/// `f(w) = (coulomb + stribeck exp(-(w / stribeck_velocity)^2)) tanh(w / smoothing_velocity)
///  + viscous w` (N m, motor side). The tanh is the smoothed sign, so that RK4 can carry it; the
/// default values are our choice for a small brushless servo with a belt stage (the paper gives
/// none): docs/real_robot.md#defaults.
template <int N>
struct FrictionParameters {
  using Vector = VectorN<N>;
  FrictionParameters() : FrictionParameters(default_joints<N>) {}
  /// The defaults for an arm of `joints` motors.
  explicit FrictionParameters(int joints)
      : coulomb(Vector::Constant(joints, 0.02)),
        viscous(Vector::Constant(joints, 1e-3)),
        stribeck(Vector::Constant(joints, 0.01)),
        stribeck_velocity(Vector::Constant(joints, 0.5)),
        smoothing_velocity(Vector::Constant(joints, 0.05)) {}

  Vector coulomb;             ///< N m, the sliding friction
  Vector viscous;             ///< N m s/rad
  Vector stribeck;            ///< N m, the break-away torque's excess over coulomb
  Vector stribeck_velocity;   ///< rad/s, where the Stribeck excess has fallen to 1/e
  Vector smoothing_velocity;  ///< rad/s, the tanh's velocity scale

  int joint_count() const noexcept { return joint_count_of<N>(coulomb.size()); }

  /// Throws std::invalid_argument naming the field (`<name>.coulomb[2]`) and the value: every
  /// entry finite and non-negative, the velocities positive, one entry per motor.
  void validate(int joints, const std::string& name = "friction") const {
    detail::require_friction_terms(*this, joints, name);
    detail::require_joint_field(stribeck, joints, name, "stribeck", detail::is_non_negative_finite,
                                "finite and non-negative");
    detail::require_joint_field(stribeck_velocity, joints, name, "stribeck_velocity",
                                detail::is_positive_finite, "positive and finite");
  }

  /// f(w) for every motor (N m), `out` sized like `velocity`.
  void torque(const Vector& velocity, Vector& out) const noexcept {
    for (Eigen::Index i = 0; i < velocity.size(); ++i) {
      const double w = velocity(i);
      const double ratio = w / stribeck_velocity(i);
      out(i) = (coulomb(i) + stribeck(i) * std::exp(-ratio * ratio)) *
                   std::tanh(w / smoothing_velocity(i)) +
               viscous(i) * w;
    }
  }
};

/// The controller's friction compensator: a model-based feedforward with its own (possibly
/// wrong) parameters, `fhat(w) = coulomb tanh(w / smoothing_velocity) + viscous w` (N m, motor
/// side), added to the commanded motor torque. The smoothing velocity is its dead-band: below it
/// the compensator fades out, so that encoder noise around standstill does not chatter the
/// torque. Defaults: 80 % of the default friction's Coulomb and viscous terms (under-compensation,
/// the usual choice against limit cycles) and a ten times wider smoothing.
template <int N>
struct FrictionCompensator {
  using Vector = VectorN<N>;
  FrictionCompensator() : FrictionCompensator(default_joints<N>) {}
  /// The defaults for an arm of `joints` motors.
  explicit FrictionCompensator(int joints)
      : coulomb(Vector::Constant(joints, 0.016)),
        viscous(Vector::Constant(joints, 0.8e-3)),
        smoothing_velocity(Vector::Constant(joints, 0.5)) {}

  Vector coulomb;             ///< N m
  Vector viscous;             ///< N m s/rad
  Vector smoothing_velocity;  ///< rad/s

  int joint_count() const noexcept { return joint_count_of<N>(coulomb.size()); }

  /// Throws std::invalid_argument naming the field (`<name>.viscous[0]`) and the value.
  void validate(int joints, const std::string& name = "compensator") const {
    detail::require_friction_terms(*this, joints, name);
  }

  /// fhat(w) for every motor (N m); a non-finite velocity gives no compensation on that motor.
  void torque(const Vector& velocity, Vector& out) const noexcept {
    for (Eigen::Index i = 0; i < velocity.size(); ++i) {
      const double w = velocity(i);
      out(i) = std::isfinite(w) ? coulomb(i) * std::tanh(w / smoothing_velocity(i)) + viscous(i) * w
                                : 0.0;
    }
  }
};

}  // namespace nsforce
