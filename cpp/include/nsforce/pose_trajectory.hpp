// nsforce: the spatial pose references: PoseWaypoints (waypoints of a TCP pose, each segment
// travelled rest to rest with one progress shared by the position and the orientation) and
// SampledPoseTrajectory (samples of a TCP pose, the orientation a C1 cubic in rotation vectors),
// and PoseTrajectory, the one of them a spatial run tracks.
//
// Both give the pose task's reference (TaskReferenceOf<6>) and the position task's
// (TaskReferenceOf<3>, its position rows); docs/spatial.md#pose-waypoints.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "nsforce/orientation.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/trajectory.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

namespace detail {

/// Throws std::invalid_argument unless `rotation` is finite and a rotation as the controller
/// checks its reference orientation: `|R^T R - I| <= 1e-9` entrywise and `det R > 0`.
inline void require_rotation(const Matrix3& rotation, const std::string& field) {
  if (!rotation.allFinite()) {
    throw std::invalid_argument(field + " must be finite, got " + format_matrix(rotation));
  }
  const double defect =
      (rotation.transpose() * rotation - Matrix3::Identity()).cwiseAbs().maxCoeff();
  const double determinant = rotation.determinant();
  if (!(defect <= 1e-9 && determinant > 0.0)) {
    throw std::invalid_argument(
        field + " must be a rotation matrix (|R^T R - I| <= 1e-9, det R > 0), got " +
        format_matrix(rotation) + " (|R^T R - I| = " + format_number(defect) +
        ", det R = " + format_number(determinant) + ")");
  }
}

/// Throws std::invalid_argument unless the rotation from `previous` to `field` turns by less than
/// `max_angle` (pi - 1e-6 rad): at pi the geodesic is ambiguous.
inline void require_turn(double angle, double max_angle, const std::string& field,
                         const std::string& previous) {
  if (!(angle < max_angle)) {
    throw std::invalid_argument(field + " must turn from " + previous +
                                " by less than pi - 1e-6 rad (the geodesic is ambiguous at pi: " +
                                "add a waypoint between), got an angle of " + format_number(angle) +
                                " rad");
  }
}

}  // namespace detail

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
    double distance = 0.0;      ///< the decisive quantity's length (m or rad); s = travelled / it
    double rate = 0.0;          ///< the decisive quantity's limit (speed or angular_speed)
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
      detail::require_rotation(orientations[i], indexed("orientations", i));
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
      if (!(s.length > 0.0) && !(s.angle > 0.0)) {
        throw std::invalid_argument(indexed("positions", i + 1) + " and " +
                                    indexed("orientations", i + 1) + " must differ from waypoint " +
                                    std::to_string(i) +
                                    " (no segment without motion), got the same pose at " +
                                    detail::format_point(positions[i + 1]));
      }
      detail::require_turn(s.angle, kMaxSegmentAngle, indexed("orientations", i + 1),
                           indexed("orientations", i));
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

namespace detail {

/// The coefficients of SO(3)'s left Jacobian `J_l(r) = I + a [r]x + b [r]x^2`,
/// `a = (1 - cos theta) / theta^2`, `b = (theta - sin theta) / theta^3` (`theta = |r|`), and their
/// derivatives with respect to `x = theta^2`, `a_x = (theta sin theta - 2 (1 - cos theta)) / (2
/// theta^4)` and `b_x = (theta (1 - cos theta) - 3 (theta - sin theta)) / (2 theta^5)`. Below
/// 0.5 rad, where these formulas cancel, the Taylor series in x,
/// `a = sum_n (-x)^n / (2n + 2)!`, `b = sum_n (-x)^n / (2n + 3)!` and their derivatives, to n = 7
/// (truncation below 1e-19).
struct LeftJacobianCoefficients {
  double a = 0.5;
  double b = 1.0 / 6.0;
  double a_x = -1.0 / 24.0;
  double b_x = -1.0 / 120.0;
};

inline LeftJacobianCoefficients left_jacobian_coefficients(double theta) noexcept {
  LeftJacobianCoefficients c;
  const double x = theta * theta;
  if (theta < 0.5) {
    c = LeftJacobianCoefficients{0.0, 0.0, 0.0, 0.0};
    double power = 1.0;         // (-x)^n
    double power_before = 0.0;  // n (-x)^(n-1) (-1): the derivative of (-x)^n in x
    double even = 0.5;          // 1 / (2n + 2)!
    double odd = 1.0 / 6.0;     // 1 / (2n + 3)!
    for (int n = 0; n <= 7; ++n) {
      c.a += power * even;
      c.b += power * odd;
      c.a_x += power_before * even;
      c.b_x += power_before * odd;
      power_before = -(n + 1) * power;  // d/dx (-x)^(n+1) = -(n + 1) (-x)^n
      power *= -x;
      even /= (2.0 * n + 3.0) * (2.0 * n + 4.0);
      odd /= (2.0 * n + 4.0) * (2.0 * n + 5.0);
    }
    return c;
  }
  const double sine = std::sin(theta);
  const double half_sine = std::sin(0.5 * theta);
  const double versine = 2.0 * half_sine * half_sine;  // 1 - cos theta
  c.a = versine / x;
  c.b = (theta - sine) / (x * theta);
  c.a_x = (theta * sine - 2.0 * versine) / (2.0 * x * x);
  c.b_x = (theta * versine - 3.0 * (theta - sine)) / (2.0 * x * x * theta);
  return c;
}

}  // namespace detail

/// A pose reference sampled at `times` (s, at least 2, strictly increasing): `positions` (m) and
/// `orientations` (rotation matrices), one per time. The positions are SampledTrajectory<3>'s C2
/// cubic spline clamped at rest. The orientation is C1: on `[t_k, t_{k+1}]`,
/// `R(t) = exp([r(u)]x) R_k`, `u = (t - t_k) / h_k`, with `r` the cubic Hermite curve in the
/// rotation vectors from `r(0) = 0` to `r(1) = phi_k = log(R_{k+1} R_k^T)` (world axes) whose end
/// slopes make the angular velocity `omega = J_l(r) rdot` equal the knot velocities `omega_k` and
/// `omega_{k+1}` (`rdot(0) = omega_k`, `rdot(1) = J_l(phi_k)^-1 omega_{k+1}`);
/// `omegadot = J_l(r) rddot + (d/dt J_l(r)) rdot`, continuous inside an interval, not across a
/// sample (the orientation is C1, not C2). The knot velocities are zero at the first and the last
/// sample (at rest, as the positions) and the three-point estimate
/// `(h_k phi_{k-1} / h_{k-1} + h_{k-1} phi_k / h_k) / (h_{k-1} + h_k)` in between. With two samples
/// (or zero knot velocities) `r(u) = (3 u^2 - 2 u^3) phi_k`: the geodesic. Consecutive samples
/// must turn by less than `pi - 1e-6` rad (PoseWaypoints::kMaxSegmentAngle). Before the first time
/// the reference is the first sample at rest, from the last time on the last at rest. The wrench
/// `force` is constant. Evaluation is a binary search (no allocation).
class SampledPoseTrajectory {
 public:
  /// Stores the samples and computes the spline and the knot velocities when the shapes agree;
  /// call validate() for the values.
  SampledPoseTrajectory(std::vector<double> times, std::vector<Vector3> positions,
                        std::vector<Matrix3> orientations,
                        const spatial::Vector6& force = PoseWaypoints{}.force)
      : positions_(times, std::move(positions), {}, {}, {}, force.head<3>()),
        times_(std::move(times)),
        orientations_(std::move(orientations)),
        force_(force) {
    const std::size_t n = times_.size();
    if (n < 2 || orientations_.size() != n) return;
    rotations_.assign(n - 1, Vector3::Zero());
    for (std::size_t k = 0; k + 1 < n; ++k) {
      if (orientations_[k + 1] != orientations_[k]) {
        rotations_[k] = rotation_log(orientations_[k + 1] * orientations_[k].transpose());
      }
    }
    knot_rates_.assign(n, Vector3::Zero());
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double h0 = times_[k] - times_[k - 1];
      const double h1 = times_[k + 1] - times_[k];
      knot_rates_[k] = (h1 * rotations_[k - 1] / h0 + h0 * rotations_[k] / h1) / (h0 + h1);
    }
    end_slopes_.assign(n - 1, Vector3::Zero());
    for (std::size_t k = 0; k + 1 < n; ++k) {
      end_slopes_[k] = so3_left_jacobian_inverse(rotations_[k]) * knot_rates_[k + 1];
    }
  }

  const std::vector<double>& times() const noexcept { return times_; }
  const std::vector<Vector3>& positions() const noexcept { return positions_.positions(); }
  const std::vector<Matrix3>& orientations() const noexcept { return orientations_; }
  const spatial::Vector6& force() const noexcept { return force_; }
  /// The knot angular velocities omega_k (rad/s, world axes).
  const std::vector<Vector3>& knot_rates() const noexcept { return knot_rates_; }

  /// Throws std::invalid_argument naming the field: the times and positions as
  /// SampledTrajectory<3>::validate() (`<name>.times[3]`, `<name>.positions[2][1]`), one
  /// orientation per time, each a rotation (as PoseWaypoints), consecutive ones turning by less
  /// than pi - 1e-6 rad, a finite wrench.
  void validate(const std::string& name = "path") const {
    positions_.validate(name);
    const auto indexed = [&name](const char* field_name, std::size_t i) {
      return detail::field_name(name, field_name) + "[" + std::to_string(i) + "]";
    };
    detail::require_rows(orientations_.size(), times_.size(),
                         detail::field_name(name, "orientations"),
                         "one per time in " + detail::field_name(name, "times"));
    for (std::size_t k = 0; k < orientations_.size(); ++k) {
      detail::require_rotation(orientations_[k], indexed("orientations", k));
    }
    for (std::size_t k = 0; k < rotations_.size(); ++k) {
      detail::require_turn(rotations_[k].norm(), PoseWaypoints::kMaxSegmentAngle,
                           indexed("orientations", k + 1), indexed("orientations", k));
    }
    detail::require_each(force_, detail::is_finite, detail::field_name(name, "force"), "finite");
  }

  double duration() const noexcept { return positions_.duration(); }

  /// The pose task's reference at time t (s).
  TaskReferenceOf<6> reference(double t) const noexcept {
    TaskReferenceOf<6> ref;
    const TaskSample<3> linear = positions_.reference(t);
    ref.position = linear.position;
    ref.velocity.head<3>() = linear.velocity;
    ref.acceleration.head<3>() = linear.acceleration;
    ref.force = force_;
    const std::size_t count = std::min(times_.size(), orientations_.size());
    if (count < 2 || rotations_.size() + 1 != count) return ref;
    if (!(t >= times_.front())) {  // before the first sample (and NaN): at rest
      ref.orientation = orientations_.front();
      return ref;
    }
    if (t >= times_[count - 1]) {
      ref.orientation = orientations_[count - 1];
      return ref;
    }
    const auto upper = std::upper_bound(times_.begin(), times_.begin() + count, t);
    const auto k = static_cast<std::size_t>(upper - times_.begin()) - 1;
    const double h = times_[k + 1] - times_[k];
    const double u = (t - times_[k]) / h;
    // Cubic Hermite in u: r = m0 u + c2 u^2 + c3 u^3 (r(0) = 0, r(1) = phi), slopes in units of u.
    const Vector3 m0 = knot_rates_[k] * h;
    const Vector3 m1 = end_slopes_[k] * h;
    const Vector3& phi = rotations_[k];
    const Vector3 c2 = 3.0 * phi - 2.0 * m0 - m1;
    const Vector3 c3 = m0 + m1 - 2.0 * phi;
    const Vector3 r = u * (m0 + u * (c2 + u * c3));
    const Vector3 rdot = (m0 + u * (2.0 * c2 + u * 3.0 * c3)) / h;
    const Vector3 rddot = (2.0 * c2 + u * 6.0 * c3) / (h * h);
    const detail::LeftJacobianCoefficients c = detail::left_jacobian_coefficients(r.norm());
    const Vector3 r_rdot = r.cross(rdot);
    const double x_dot = 2.0 * r.dot(rdot);  // d/dt |r|^2
    ref.orientation = rotation_exp(r) * orientations_[k];
    ref.velocity.tail<3>() = rdot + c.a * r_rdot + c.b * r.cross(r_rdot);
    ref.acceleration.tail<3>() = rddot + c.a * r.cross(rddot) + c.b * r.cross(r.cross(rddot)) +
                                 (c.a_x * x_dot) * r_rdot + (c.b_x * x_dot) * r.cross(r_rdot) +
                                 c.b * rdot.cross(r_rdot);
    return ref;
  }

  /// The position task's reference at time t (s): reference(t)'s position rows and force.
  TaskReferenceOf<3> position_reference(double t) const noexcept {
    const TaskSample<3> linear = positions_.reference(t);
    TaskReferenceOf<3> ref;
    ref.position = linear.position;
    ref.velocity = linear.velocity;
    ref.acceleration = linear.acceleration;
    ref.force = force_.head<3>();
    return ref;
  }

 private:
  SampledTrajectory<3> positions_;
  std::vector<double> times_;
  std::vector<Matrix3> orientations_;
  spatial::Vector6 force_;
  std::vector<Vector3> rotations_;   ///< phi_k = log(R_{k+1} R_k^T)
  std::vector<Vector3> knot_rates_;  ///< omega_k
  std::vector<Vector3> end_slopes_;  ///< J_l(phi_k)^-1 omega_{k+1}
};

/// The reference a spatial run tracks: PoseWaypoints or SampledPoseTrajectory (the spatial
/// counterpart of Trajectory). Evaluation dispatches on the held alternative (no allocation).
class PoseTrajectory {
 public:
  using Variant = std::variant<PoseWaypoints, SampledPoseTrajectory>;

  PoseTrajectory(PoseWaypoints path)  // NOLINT(google-explicit-constructor)
      : reference_(std::move(path)) {}
  PoseTrajectory(SampledPoseTrajectory path)  // NOLINT(google-explicit-constructor)
      : reference_(std::move(path)) {}

  const Variant& variant() const noexcept { return reference_; }
  /// "waypoints" or "samples" (the scenario files' `kind`).
  const char* kind() const noexcept { return reference_.index() == 0 ? "waypoints" : "samples"; }

  /// The held reference's validate(name).
  void validate(const std::string& name = "path") const {
    std::visit([&name](const auto& path) { path.validate(name); }, reference_);
  }
  double duration() const noexcept {
    return std::visit([](const auto& path) { return path.duration(); }, reference_);
  }

  /// The pose task's reference at time t (s).
  TaskReferenceOf<6> reference(double t) const noexcept {
    if (const auto* points = std::get_if<PoseWaypoints>(&reference_)) return points->reference(t);
    return std::get_if<SampledPoseTrajectory>(&reference_)->reference(t);
  }
  /// The position task's reference at time t (s).
  TaskReferenceOf<3> position_reference(double t) const noexcept {
    if (const auto* points = std::get_if<PoseWaypoints>(&reference_)) {
      return points->position_reference(t);
    }
    return std::get_if<SampledPoseTrajectory>(&reference_)->position_reference(t);
  }

 private:
  Variant reference_;
};

}  // namespace nsforce
