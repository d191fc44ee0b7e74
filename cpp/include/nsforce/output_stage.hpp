// nsforce: the controller's last stage, shared by every controller: the input gate's limits, the
// safe torque of the configured safe mode and the torque / torque-rate limits.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>

#include "nsforce/controller_options.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

namespace detail {
/// True when every |value| is at most `limit` (false for NaN: each check rejects non-finite values
/// too).
template <typename Derived>
bool all_within(const Eigen::MatrixBase<Derived>& values, double limit) noexcept {
  return (values.array().abs() <= limit).all();
}
}  // namespace detail

/// The history a controller's output depends on, and the two rules that use it: the safe torque
/// (docs/realtime.md) and the output limits. Allocation-free, noexcept.
template <int N>
class OutputStage {
 public:
  using Vector = VectorN<N>;

  explicit OutputStage(int joints)
      : previous_output_(Vector::Zero(joints)),
        last_valid_velocity_(Vector::Zero(joints)),
        last_valid_torque_(Vector::Zero(joints)) {}

  /// Forgets the history; the rate limiter starts from `applied_torque` (zero when it has another
  /// length or is not finite).
  void reset(const Vector& applied_torque) noexcept {
    const int joints = joint_count_of<N>(previous_output_.size());
    const bool usable = applied_torque.size() == joints && applied_torque.allFinite();
    previous_output_ = usable ? applied_torque : Vector::Zero(joints);
    last_valid_velocity_.setZero();
    last_valid_torque_.setZero();
    has_valid_velocity_ = false;
    has_valid_torque_ = false;
    invalid_cycles_ = 0;
  }

  /// The velocity of a cycle whose input passed the gate (the damping safe torque's).
  void accept_velocity(const Vector& dq) noexcept {
    last_valid_velocity_ = dq;
    has_valid_velocity_ = true;
  }

  /// A torque the control law computed (the hold safe torque's); ends a run of invalid cycles.
  void accept_torque(const Vector& tau) noexcept {
    invalid_cycles_ = 0;
    last_valid_torque_ = tau;
    has_valid_torque_ = true;
  }

  /// Writes the safe torque of the configured mode into `tau`, then the output limits; returns
  /// Status::saturated when a limit was active.
  Status safe_torque(const ControllerOptions<N>& options, Vector& tau) noexcept {
    if (invalid_cycles_ < std::numeric_limits<int>::max()) ++invalid_cycles_;
    const int joints = joint_count_of<N>(previous_output_.size());
    const Vector damping = -options.safe_damping * last_valid_velocity_;
    switch (options.safe_mode) {
      case SafeMode::zero:
        tau.setZero(joints);
        break;
      case SafeMode::damping:
        tau = has_valid_velocity_ ? damping : Vector::Zero(joints);
        break;
      case SafeMode::hold:
        if (has_valid_torque_ && invalid_cycles_ <= options.hold_cycles) {
          tau = last_valid_torque_;
        } else {
          tau = has_valid_velocity_ ? damping : Vector::Zero(joints);
        }
        break;
    }
    return limit(options, tau);
  }

  /// |tau_i - tau_prev_i| <= rate_i dt, then |tau_i| <= tau_max_i. The magnitude is clamped last,
  /// so it always holds; the rate limit holds too whenever tau_prev obeys the magnitude limit,
  /// i.e. always except after reset(applied_torque) beyond it, where the first command jumps to
  /// the limit (the actuators' protection wins over bumplessness). Returns Status::saturated when
  /// a limit was active.
  Status limit(const ControllerOptions<N>& options, Vector& tau) noexcept {
    bool saturated = false;
    const int joints = joint_count_of<N>(tau.size());
    for (int i = 0; i < joints; ++i) {
      const double step_limit = options.torque_rate_limit(i) * options.control_period;
      const double rate_limited = std::min(std::max(tau(i), previous_output_(i) - step_limit),
                                           previous_output_(i) + step_limit);
      const double limited =
          std::min(std::max(rate_limited, -options.torque_limit(i)), options.torque_limit(i));
      if (limited != tau(i)) saturated = true;
      tau(i) = limited;
    }
    previous_output_ = tau;
    return saturated ? Status::saturated : Status::ok;
  }

 private:
  Vector previous_output_;
  Vector last_valid_velocity_;
  Vector last_valid_torque_;
  bool has_valid_velocity_ = false;
  bool has_valid_torque_ = false;
  int invalid_cycles_ = 0;
};

}  // namespace nsforce
