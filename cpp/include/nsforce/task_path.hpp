// nsforce: the reference path of the paper's experiment (a rest-to-rest line along the wall).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Distance s (m), speed v (m/s) and acceleration a (m/s^2) along a rest-to-rest move.
struct RestToRest {
  double s = 0.0;
  double v = 0.0;
  double a = 0.0;
};

/// Duration (s) of a rest-to-rest move of `distance` (m) at `speed` (m/s) with ramps of
/// `ramp_time` (s): distance / speed + ramp_time, zero for a move of no distance.
inline double rest_to_rest_time(double distance, double speed, double ramp_time) noexcept {
  return distance > 0.0 ? distance / speed + ramp_time : 0.0;
}

/// The time law of every path made of rest-to-rest moves (TaskPath, Waypoints): at time `t` (s),
/// a move of `distance` (m) that starts at rest at `start` (s), reaches `speed` (m/s) through the
/// cosine ramp `v (1 - cos(pi tau / ramp_time)) / 2`, cruises, and ramps down symmetrically to rest
/// after rest_to_rest_time() s. Before `start` it is at s = 0, after the end at s = distance, at
/// rest. Requires `ramp_time <= distance / speed` (validated by the callers).
inline RestToRest rest_to_rest(double t, double start, double distance, double speed,
                               double ramp_time) noexcept {
  RestToRest out;
  const double total = rest_to_rest_time(distance, speed, ramp_time);
  const double tau = std::clamp(t - start, 0.0, total);
  if (total > 0.0 && t > start && t < start + total) {
    const double r = ramp_time;
    const double pi = 3.14159265358979323846;
    if (r > 0.0 && tau < r) {
      out.s = 0.5 * speed * (tau - r / pi * std::sin(pi * tau / r));
      out.v = 0.5 * speed * (1.0 - std::cos(pi * tau / r));
      out.a = 0.5 * speed * pi / r * std::sin(pi * tau / r);
    } else if (r > 0.0 && tau > total - r) {
      const double sigma = total - tau;
      out.s = distance - 0.5 * speed * (sigma - r / pi * std::sin(pi * sigma / r));
      out.v = 0.5 * speed * (1.0 - std::cos(pi * sigma / r));
      out.a = -0.5 * speed * pi / r * std::sin(pi * sigma / r);
    } else {
      out.s = 0.5 * speed * r + speed * (tau - r);
      out.v = speed;
    }
  } else if (t >= start + total) {
    out.s = distance;
  }
  return out;
}

/// Rest-to-rest straight path along x at height y: wait, move from x_start to x_end at `speed` with
/// cosine velocity ramps `v (1 - cos(pi t / ramp_time)) / 2` at both ends (rest_to_rest()), then
/// hold. The desired
/// force is constant (the paper's experiment: docs/method.md#defaults).
struct TaskPath {
  double x_start = -0.35;              ///< m
  double x_end = 0.25;                 ///< m
  double y = 0.65;                     ///< m (the wall surface)
  double speed = 0.45;                 ///< m/s
  double ramp_time = 0.15;             ///< s
  double wait = 0.2;                   ///< s before the motion
  double hold = 0.5;                   ///< s after the motion
  Vector2 force = Vector2(0.0, 10.0);  ///< F_d (N)

  /// Throws std::invalid_argument naming the field (`<name>.speed`, `<name>.force[1]`) and the
  /// value; the ramps must fit in the distance (`ramp_time <= |x_end - x_start| / speed`).
  void validate(const std::string& name = "path") const {
    const auto field = [&name](const char* field_name) {
      return detail::field_name(name, field_name);
    };
    detail::require(std::isfinite(x_start), field("x_start"), -1, "finite", x_start);
    detail::require(std::isfinite(x_end), field("x_end"), -1, "finite", x_end);
    detail::require(std::isfinite(y), field("y"), -1, "finite", y);
    detail::require(detail::is_positive_finite(speed), field("speed"), -1, "positive and finite",
                    speed);
    detail::require(detail::is_non_negative_finite(ramp_time), field("ramp_time"), -1,
                    "finite and non-negative", ramp_time);
    detail::require(detail::is_non_negative_finite(wait), field("wait"), -1,
                    "finite and non-negative", wait);
    detail::require(detail::is_non_negative_finite(hold), field("hold"), -1,
                    "finite and non-negative", hold);
    detail::require_each(force, detail::is_finite, field("force"), "finite");
    detail::require(std::abs(x_end - x_start) >= speed * ramp_time, field("ramp_time"), -1,
                    "at most |x_end - x_start| / speed = " +
                        detail::format_number(std::abs(x_end - x_start) / speed),
                    ramp_time);
  }

  double distance() const noexcept { return std::abs(x_end - x_start); }
  /// Travel time distance / speed + ramp_time (s); zero for a path that does not move.
  double travel_time() const noexcept { return rest_to_rest_time(distance(), speed, ramp_time); }
  double duration() const noexcept { return wait + travel_time() + hold; }
  Vector2 start() const noexcept { return Vector2(x_start, y); }

  /// The reference at time t (s).
  TaskReference reference(double t) const noexcept {
    TaskReference ref;
    ref.force = force;
    const double direction = x_end >= x_start ? 1.0 : -1.0;
    const RestToRest move = rest_to_rest(t, wait, distance(), speed, ramp_time);
    ref.position = Vector2(x_start + direction * move.s, y);
    ref.velocity = Vector2(direction * move.v, 0.0);
    ref.acceleration = Vector2(direction * move.a, 0.0);
    return ref;
  }
};

}  // namespace nsforce
