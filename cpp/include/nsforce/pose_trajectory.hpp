// nsforce: the spatial pose reference: waypoints of a TCP pose (position and orientation), each
// segment travelled rest to rest with one progress shared by the position and the orientation.
//
// PoseWaypoints gives the pose task's reference (TaskReferenceOf<6>) and the position task's
// (TaskReferenceOf<3>, its position rows); docs/spatial.md#pose-waypoints.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "nsforce/orientation.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/trajectory.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// A polyline of TCP poses: `positions` (m, world) and `orientations` (R, the TCP axes in the
/// world, rotation matrices), one of each per waypoint, at least 2 waypoints. Each segment i is
/// travelled rest to rest by one progress s(t) in [0, 1] that the position and the orientation
/// share, so both start and stop together:
///
/// - the path: `p = p_i + s (p_{i+1} - p_i)` and the geodesic `R = exp(s [phi_i]x) R_i`,
///   `phi_i = log(R_{i+1} R_i^T)` (the world-axes rotation vector, the convention of
///   orientation_error()); `v = sdot (p_{i+1} - p_i)`, `a = sddot (p_{i+1} - p_i)`,
///   `omega = sdot phi_i`, `omegadot = sddot phi_i` (world axes; exact, the axis being constant);
/// - the time law: Waypoints' rest_to_rest() on the segment's decisive quantity. The position alone
///   would take `|p_{i+1} - p_i| / speed + ramp_time` s, the rotation alone
///   `|phi_i| / angular_speed + ramp_time` s; the slower decides: it moves at its own limit with
///   the cosine ramps of `ramp_time` at both ends, and s is its distance over its length. The
///   segment takes `max(|p_{i+1} - p_i| / speed, |phi_i| / angular_speed) + ramp_time` s, the other
///   quantity follows at a proportionally lower cruise speed through the same ramps (same shape,
///   same ramp time), and `ramp_time` must be at most that max (the ramps fit in the slower one;
///   a pure rotation, equal positions, is a segment of its own);
/// - `wait` s at rest before the first segment, `dwell` s at each interior waypoint, `hold` s after
///   the last, as Waypoints; the orientation is the waypoint's own at a segment's end.
///
/// With constant orientation the position rows are Waypoints<3>'s to the bit (the position decides,
/// the same operations). A segment must turn by less than `pi - 1e-6` rad (kMaxSegmentAngle): at
/// pi the geodesic is ambiguous (add a waypoint between). The desired wrench is constant. The
/// orientations are used as given (validated to 1e-9, as the controller checks its reference).
/// Evaluation walks the segments (no allocation).
struct PoseWaypoints {
  /// The largest rotation of one segment (rad): pi less a margin far above round-off.
  static constexpr double kMaxSegmentAngle = kPi - 1e-6;

  std::vector<Vector3> positions;           ///< m, world; at least 2
  std::vector<Matrix3> orientations;        ///< rotation matrices, world; one per position
  double speed = TaskPath{}.speed;          ///< m/s, the position's limit on every segment
  double angular_speed = 1.0;               ///< rad/s, the rotation's limit on every segment
  double ramp_time = TaskPath{}.ramp_time;  ///< s, at both ends of every segment
  double wait = TaskPath{}.wait;            ///< s before the motion
  double hold = TaskPath{}.hold;            ///< s after the motion
  double dwell = 0.0;                       ///< s at rest at each interior waypoint
  /// F_d: the wrench (force (N); moment (N m)) the TCP exerts on the environment, world axes;
  /// pressing down on a table with 10 N by default.
  spatial::Vector6 force = (spatial::Vector6() << 0.0, 0.0, -10.0, 0.0, 0.0, 0.0).finished();

  /// One segment's geometry and time law (what reference() evaluates).
  struct Segment {
    Vector3 direction = Vector3::Zero();  ///< unit, (p_{i+1} - p_i) / length; zero if length = 0
    double length = 0.0;                  ///< |p_{i+1} - p_i| (m)
    Vector3 rotation = Vector3::Zero();   ///< phi_i = log(R_{i+1} R_i^T) (rad, world axes)
    double angle = 0.0;                   ///< |phi_i| (rad)
    double distance = 0.0;  ///< the decisive quantity's length (m or rad): s = its distance / it
    double rate = 0.0;      ///< the decisive quantity's limit (speed or angular_speed)
    double linear_scale = 0.0;  ///< metres per unit of `distance` (exactly 1 when position decides)
    double time = 0.0;          ///< rest_to_rest_time(distance, rate, ramp_time) (s)
  };

  /// Throws std::invalid_argument naming the field (`<name>.orientations[2]`, `<name>.speed`) and
  /// the value: at least 2 waypoints, as many orientations as positions, finite positions,
  /// rotations (`|R^T R - I| <= 1e-9` entrywise, det R > 0), positive finite speeds, non-negative
  /// finite times and a finite wrench, no segment without motion (same position and orientation),
  /// no segment turning by kMaxSegmentAngle or more, and ramps that fit in every segment.
  void validate(const std::string& name = "path") const {
    const auto field = [&name](const char* field_name) {
      return detail::field_name(name, field_name);
    };
    const auto indexed = [&field](const char* field_name, std::size_t i) {
      return field(field_name) + "[" + std::to_string(i) + "]";
    };
    if (positions.size() < 2) {
      throw std::invalid_argument(field("positions") + " must have at least 2 waypoints, got " +
                                  std::to_string(positions.size()));
    }
    detail::require_rows(orientations.size(), positions.size(), field("orientations"),
                         "one per position");
    for (std::size_t i = 0; i < positions.size(); ++i) {
      detail::require_each(positions[i], detail::is_finite, indexed("positions", i), "finite");
    }
    for (std::size_t i = 0; i < orientations.size(); ++i) {
      const Matrix3& r = orientations[i];
      if (!r.allFinite()) {
        throw std::invalid_argument(indexed("orientations", i) + " must be finite, got " +
                                    detail::format_matrix(r));
      }
      const double defect = (r.transpose() * r - Matrix3::Identity()).cwiseAbs().maxCoeff();
      const double determinant = r.determinant();
      if (!(defect <= 1e-9 && determinant > 0.0)) {
        throw std::invalid_argument(
            indexed("orientations", i) +
            " must be a rotation matrix (|R^T R - I| <= 1e-9, det R > 0), got " +
            detail::format_matrix(r) + " (|R^T R - I| = " + detail::format_number(defect) +
            ", det R = " + detail::format_number(determinant) + ")");
      }
    }
    detail::require(detail::is_positive_finite(speed), field("speed"), -1, "positive and finite",
                    speed);
    detail::require(detail::is_positive_finite(angular_speed), field("angular_speed"), -1,
                    "positive and finite", angular_speed);
    detail::require(detail::is_non_negative_finite(ramp_time), field("ramp_time"), -1,
                    "finite and non-negative", ramp_time);
    detail::require(detail::is_non_negative_finite(wait), field("wait"), -1,
                    "finite and non-negative", wait);
    detail::require(detail::is_non_negative_finite(hold), field("hold"), -1,
                    "finite and non-negative", hold);
    detail::require(detail::is_non_negative_finite(dwell), field("dwell"), -1,
                    "finite and non-negative", dwell);
    detail::require_each(force, detail::is_finite, field("force"), "finite");
    for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
      const Segment s = segment(i);
      const std::string waypoint = std::to_string(i);
      if (!(s.length > 0.0) && !(s.angle > 0.0)) {
        throw std::invalid_argument(indexed("positions", i + 1) + " and " +
                                    indexed("orientations", i + 1) + " must differ from waypoint " +
                                    waypoint +
                                    " (no segment without motion), got the same pose at " +
                                    detail::format_point(positions[i + 1]));
      }
      if (!(s.angle < kMaxSegmentAngle)) {
        throw std::invalid_argument(
            indexed("orientations", i + 1) + " must turn from " + indexed("orientations", i) +
            " by less than pi - 1e-6 rad (the geodesic is ambiguous at pi: add a waypoint " +
            "between), got an angle of " + detail::format_number(s.angle) + " rad");
      }
      detail::require(s.distance >= s.rate * ramp_time, field("ramp_time"), -1,
                      "at most max(|" + indexed("positions", i + 1) + " - " +
                          indexed("positions", i) + "| / speed, angle(" +
                          indexed("orientations", i + 1) + " " + indexed("orientations", i) +
                          "^T) / angular_speed) = " + detail::format_number(s.distance / s.rate),
                      ramp_time);
    }
  }

  /// Number of segments (waypoints - 1; 0 without waypoints).
  std::size_t segments() const noexcept {
    const std::size_t count = std::min(positions.size(), orientations.size());
    return count == 0 ? 0 : count - 1;
  }

  /// Segment i's geometry and time law (0 <= i < segments()). The position decides when
  /// `length / speed >= angle / angular_speed` (always when the orientation does not turn: equal
  /// orientation matrices turn by exactly 0).
  Segment segment(std::size_t i) const noexcept {
    Segment s;
    const Vector3 delta = positions[i + 1] - positions[i];
    s.length = delta.norm();
    if (s.length > 0.0) s.direction = delta / s.length;
    // Equal matrices do not turn (their product's round-off would give a rotation of ~1e-17).
    if (orientations[i + 1] != orientations[i]) {
      s.rotation = rotation_log(orientations[i + 1] * orientations[i].transpose());
    }
    s.angle = s.rotation.norm();
    if (s.length / speed >= s.angle / angular_speed) {
      s.distance = s.length;
      s.rate = speed;
      s.linear_scale = 1.0;
    } else {
      s.distance = s.angle;
      s.rate = angular_speed;
      s.linear_scale = s.length / s.angle;
    }
    s.time = rest_to_rest_time(s.distance, s.rate, ramp_time);
    return s;
  }

  /// Time on the segments and at the interior waypoints (s).
  double travel_time() const noexcept {
    double total = 0.0;
    for (std::size_t i = 0; i < segments(); ++i) {
      if (i > 0) total += dwell;
      total += segment(i).time;
    }
    return total;
  }
  double duration() const noexcept { return wait + travel_time() + hold; }
  Vector3 start_position() const noexcept {
    return positions.empty() ? Vector3::Zero() : positions.front();
  }
  Matrix3 start_orientation() const noexcept {
    return orientations.empty() ? Matrix3::Identity() : orientations.front();
  }

  /// The pose task's reference at time t (s): position, orientation, (v; omega),
  /// (a; omegadot) and the wrench.
  TaskReferenceOf<6> reference(double t) const noexcept {
    TaskReferenceOf<6> ref;
    ref.force = force;
    if (segments() == 0) return ref;
    ref.position = positions.front();
    ref.orientation = orientations.front();
    double begin = wait;
    for (std::size_t i = 0; i < segments(); ++i) {
      if (i > 0) begin += dwell;
      const Segment s = segment(i);
      if (t < begin + s.time || i + 1 == segments()) {
        if (!(s.distance > 0.0)) return ref;
        const RestToRest move = rest_to_rest(t, begin, s.distance, s.rate, ramp_time);
        // The linear rows as Waypoints<3> computes them (linear_scale = 1 when position decides).
        ref.position = positions[i] + s.direction * (move.s * s.linear_scale);
        ref.velocity.head<3>() = s.direction * (move.v * s.linear_scale);
        ref.acceleration.head<3>() = s.direction * (move.a * s.linear_scale);
        const double progress = move.s / s.distance;
        ref.orientation = t >= begin + s.time
                              ? orientations[i + 1]
                              : Matrix3(rotation_exp(progress * s.rotation) * orientations[i]);
        ref.velocity.tail<3>() = (move.v / s.distance) * s.rotation;
        ref.acceleration.tail<3>() = (move.a / s.distance) * s.rotation;
        return ref;
      }
      ref.position = positions[i + 1];
      ref.orientation = orientations[i + 1];
      begin += s.time;
      if (t < begin + dwell) return ref;  // dwelling at waypoint i + 1
    }
    return ref;
  }

  /// The position task's reference at time t (s): reference(t)'s position rows and force.
  TaskReferenceOf<3> position_reference(double t) const noexcept {
    const TaskReferenceOf<6> pose = reference(t);
    TaskReferenceOf<3> ref;
    ref.position = pose.position;
    ref.velocity = pose.velocity.head<3>();
    ref.acceleration = pose.acceleration.head<3>();
    ref.force = pose.force.head<3>();
    return ref;
  }
};

}  // namespace nsforce
