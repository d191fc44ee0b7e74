// nsforce: references of one's own (waypoints, sampled arrays) and the one type the loop tracks.
//
// Waypoints<M> and SampledTrajectory<M> are written for any task dimension M (fixed-size points);
// the planar task instantiates M = 2, and Trajectory holds one of TaskPath, Waypoints<2> and
// SampledTrajectory<2> for simulate(), simulate_batch() and compute_metrics().
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "nsforce/task_path.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// A task reference of dimension M: position, velocity, acceleration and desired force.
template <int M>
struct TaskSample {
  Eigen::Matrix<double, M, 1> position = Eigen::Matrix<double, M, 1>::Zero();
  Eigen::Matrix<double, M, 1> velocity = Eigen::Matrix<double, M, 1>::Zero();
  Eigen::Matrix<double, M, 1> acceleration = Eigen::Matrix<double, M, 1>::Zero();
  Eigen::Matrix<double, M, 1> force = Eigen::Matrix<double, M, 1>::Zero();
};

namespace detail {

/// The default desired force of a task of dimension M: 10 N along the second axis (the wall's
/// normal of the planar task, as TaskPath::force), zero for M < 2.
template <int M>
Eigen::Matrix<double, M, 1> default_task_force() {
  Eigen::Matrix<double, M, 1> force = Eigen::Matrix<double, M, 1>::Zero();
  if constexpr (M >= 2) force(1) = TaskPath{}.force(1);
  return force;
}

/// A point as `[x, y]` (shortest round-trip entries).
template <typename Vector>
std::string format_point(const Vector& point) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < point.size(); ++i) {
    text += (i > 0 ? ", " : "") + format_number(point(i));
  }
  return text + "]";
}

/// `rows` as "must have <expected> rows (<why>), got <rows>".
inline void require_rows(std::size_t rows, std::size_t expected, const std::string& field,
                         const std::string& why) {
  if (rows != expected) {
    throw std::invalid_argument(field + " must have " + std::to_string(expected) + " rows (" + why +
                                "), got " + std::to_string(rows));
  }
}

}  // namespace detail

/// A polyline through `points` (at least 2), each segment travelled rest-to-rest with the line's
/// time law (rest_to_rest(): `speed`, cosine ramps of `ramp_time`), `wait` s before the first
/// segment, `dwell` s at rest at each interior point and `hold` s after the last. The desired
/// force is constant. Evaluation walks the segments (no allocation).
template <int M>
struct Waypoints {
  using Point = Eigen::Matrix<double, M, 1>;

  std::vector<Point> points;                      ///< m, at least 2, consecutive ones distinct
  double speed = TaskPath{}.speed;                ///< m/s, on every segment
  double ramp_time = TaskPath{}.ramp_time;        ///< s, at both ends of every segment
  double wait = TaskPath{}.wait;                  ///< s before the motion
  double hold = TaskPath{}.hold;                  ///< s after the motion
  double dwell = 0.0;                             ///< s at rest at each interior point
  Point force = detail::default_task_force<M>();  ///< F_d (N)

  /// Throws std::invalid_argument naming the field (`<name>.points[3][0]`, `<name>.speed`) and
  /// the value: at least 2 points, finite, no zero-length segment, ramps that fit in every
  /// segment (`ramp_time <= |points[i + 1] - points[i]| / speed`).
  void validate(const std::string& name = "path") const {
    const auto field = [&name](const char* field_name) {
      return detail::field_name(name, field_name);
    };
    if (points.size() < 2) {
      throw std::invalid_argument(field("points") + " must have at least 2 points, got " +
                                  std::to_string(points.size()));
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      detail::require_each(points[i], detail::is_finite,
                           field("points") + "[" + std::to_string(i) + "]", "finite");
    }
    detail::require(detail::is_positive_finite(speed), field("speed"), -1, "positive and finite",
                    speed);
    detail::require(detail::is_non_negative_finite(ramp_time), field("ramp_time"), -1,
                    "finite and non-negative", ramp_time);
    detail::require(detail::is_non_negative_finite(wait), field("wait"), -1,
                    "finite and non-negative", wait);
    detail::require(detail::is_non_negative_finite(hold), field("hold"), -1,
                    "finite and non-negative", hold);
    detail::require(detail::is_non_negative_finite(dwell), field("dwell"), -1,
                    "finite and non-negative", dwell);
    detail::require_each(force, detail::is_finite, field("force"), "finite");
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const double length = (points[i + 1] - points[i]).norm();
      const std::string segment = field("points") + "[" + std::to_string(i + 1) + "]";
      if (!(length > 0.0)) {
        throw std::invalid_argument(segment + " must differ from " + field("points") + "[" +
                                    std::to_string(i) + "] (no segment of zero length), got " +
                                    detail::format_point(points[i + 1]));
      }
      detail::require(length >= speed * ramp_time, field("ramp_time"), -1,
                      "at most |" + segment + " - " + field("points") + "[" + std::to_string(i) +
                          "]| / speed = " + detail::format_number(length / speed),
                      ramp_time);
    }
  }

  /// Number of segments (points - 1; 0 without points).
  std::size_t segments() const noexcept { return points.empty() ? 0 : points.size() - 1; }
  /// Time on the segments and at the interior points (s).
  double travel_time() const noexcept {
    double total = 0.0;
    for (std::size_t i = 0; i < segments(); ++i) {
      if (i > 0) total += dwell;
      total += rest_to_rest_time((points[i + 1] - points[i]).norm(), speed, ramp_time);
    }
    return total;
  }
  double duration() const noexcept { return wait + travel_time() + hold; }
  Point start() const noexcept { return points.empty() ? Point::Zero() : points.front(); }

  /// The reference at time t (s).
  TaskSample<M> reference(double t) const noexcept {
    TaskSample<M> ref;
    ref.force = force;
    if (points.empty()) return ref;
    ref.position = points.front();
    double begin = wait;
    for (std::size_t i = 0; i < segments(); ++i) {
      if (i > 0) begin += dwell;
      const Point delta = points[i + 1] - points[i];
      const double length = delta.norm();
      const double time = rest_to_rest_time(length, speed, ramp_time);
      if (t < begin + time || i + 1 == segments()) {
        if (!(length > 0.0)) return ref;
        const Point direction = delta / length;
        const RestToRest move = rest_to_rest(t, begin, length, speed, ramp_time);
        ref.position = points[i] + direction * move.s;
        ref.velocity = direction * move.v;
        ref.acceleration = direction * move.a;
        return ref;
      }
      ref.position = points[i + 1];
      begin += time;
      if (t < begin + dwell) return ref;  // dwelling at points[i + 1]
    }
    return ref;
  }
};

/// A reference sampled at `times` (s, at least 2, strictly increasing): positions (m), and
/// optionally velocities (m/s), accelerations (m/s^2) and desired forces (N), one row per time.
/// Between samples the position is a quintic Hermite interpolant when velocities and
/// accelerations are given, a cubic Hermite one when only velocities are, and otherwise a C2
/// cubic spline clamped at rest (zero velocity at the first and last sample), computed at
/// construction. Forces are interpolated linearly (without them the constant `force`). Before
/// the first time the reference is the first position at rest, from the last time on the last
/// position at rest (the forces: the first and the last); at the other samples it is the sample.
/// Evaluation is a binary search (no allocation).
template <int M>
class SampledTrajectory {
 public:
  using Point = Eigen::Matrix<double, M, 1>;

  /// Two samples at rest at the origin, 0 and 1 s (a placeholder; the defaults of `force`).
  SampledTrajectory() : SampledTrajectory({0.0, 1.0}, {Point::Zero(), Point::Zero()}) {}

  /// Stores the samples; empty `velocities`, `accelerations` or `forces` mean "not given". The
  /// spline (positions only) is computed here when the shapes agree; call validate() for the
  /// values (simulate() does).
  SampledTrajectory(std::vector<double> times, std::vector<Point> positions,
                    std::vector<Point> velocities = {}, std::vector<Point> accelerations = {},
                    std::vector<Point> forces = {}, Point force = detail::default_task_force<M>())
      : times_(std::move(times)),
        positions_(std::move(positions)),
        velocities_(std::move(velocities)),
        accelerations_(std::move(accelerations)),
        forces_(std::move(forces)),
        force_(std::move(force)) {
    if (velocities_.empty() && !accelerations_.empty()) return;  // refused by validate()
    if (velocities_.empty() && times_.size() >= 2 && positions_.size() == times_.size()) {
      spline_velocities_ = clamped_spline_velocities(times_, positions_);
    }
  }

  const std::vector<double>& times() const noexcept { return times_; }
  const std::vector<Point>& positions() const noexcept { return positions_; }
  const std::vector<Point>& velocities() const noexcept { return velocities_; }
  const std::vector<Point>& accelerations() const noexcept { return accelerations_; }
  const std::vector<Point>& forces() const noexcept { return forces_; }
  const Point& force() const noexcept { return force_; }
  /// "quintic", "cubic" or "spline" (what interpolates the positions).
  const char* interpolation() const noexcept {
    if (!velocities_.empty()) return accelerations_.empty() ? "cubic" : "quintic";
    return "spline";
  }

  /// Throws std::invalid_argument naming the field (`<name>.times[3]`, `<name>.positions[2][1]`)
  /// and the value: at least 2 finite, strictly increasing times with a positive last one, one
  /// row per time in every array given, accelerations only with velocities, finite entries.
  void validate(const std::string& name = "path") const {
    const auto field = [&name](const char* field_name) {
      return detail::field_name(name, field_name);
    };
    const std::string times_field = field("times");
    if (times_.size() < 2) {
      throw std::invalid_argument(times_field + " must have at least 2 samples, got " +
                                  std::to_string(times_.size()));
    }
    for (std::size_t i = 0; i < times_.size(); ++i) {
      detail::require(std::isfinite(times_[i]), times_field, static_cast<int>(i), "finite",
                      times_[i]);
      if (i > 0) {
        detail::require(times_[i] > times_[i - 1], times_field, static_cast<int>(i),
                        "greater than " + times_field + "[" + std::to_string(i - 1) +
                            "] = " + detail::format_number(times_[i - 1]),
                        times_[i]);
      }
    }
    detail::require(times_.back() > 0.0, times_field, static_cast<int>(times_.size() - 1),
                    "positive (the last time is the duration)", times_.back());
    const std::string per_time = "one per time in " + times_field;
    detail::require_rows(positions_.size(), times_.size(), field("positions"), per_time);
    if (!velocities_.empty()) {
      detail::require_rows(velocities_.size(), times_.size(), field("velocities"), per_time);
    }
    if (!accelerations_.empty()) {
      if (velocities_.empty()) {
        throw std::invalid_argument(field("accelerations") + " need " + field("velocities") +
                                    " (quintic Hermite interpolation)");
      }
      detail::require_rows(accelerations_.size(), times_.size(), field("accelerations"), per_time);
    }
    if (!forces_.empty()) {
      detail::require_rows(forces_.size(), times_.size(), field("forces"), per_time);
    }
    require_finite(positions_, field("positions"));
    require_finite(velocities_, field("velocities"));
    require_finite(accelerations_, field("accelerations"));
    require_finite(forces_, field("forces"));
    detail::require_each(force_, detail::is_finite, field("force"), "finite");
  }

  double duration() const noexcept { return times_.empty() ? 0.0 : times_.back(); }
  Point start() const noexcept { return positions_.empty() ? Point::Zero() : positions_.front(); }

  /// The reference at time t (s).
  TaskSample<M> reference(double t) const noexcept {
    TaskSample<M> ref;
    ref.force = force_;
    const std::size_t count = std::min(times_.size(), positions_.size());
    if (count == 0) return ref;
    if (!(t >= times_.front())) {  // before the first sample (and NaN): at rest
      ref.position = positions_.front();
      if (!forces_.empty()) ref.force = forces_.front();
      return ref;
    }
    if (t >= times_[count - 1]) {
      ref.position = positions_[count - 1];
      if (forces_.size() >= count) ref.force = forces_[count - 1];
      return ref;
    }
    const auto upper = std::upper_bound(times_.begin(), times_.begin() + count, t);
    const auto i = static_cast<std::size_t>(upper - times_.begin()) - 1;
    const double h = times_[i + 1] - times_[i];
    const double u = (t - times_[i]) / h;
    const Point& p0 = positions_[i];
    const Point& p1 = positions_[i + 1];
    const std::vector<Point>& v = velocities_.empty() ? spline_velocities_ : velocities_;
    if (v.size() < count) return ref;
    const Point v0 = v[i] * h;
    const Point v1 = v[i + 1] * h;
    if (accelerations_.size() >= count) {  // quintic Hermite
      const Point a0 = accelerations_[i] * (h * h);
      const Point a1 = accelerations_[i + 1] * (h * h);
      const Point dp = p1 - p0;
      const Point c2 = 0.5 * a0;
      const Point c3 = 10.0 * dp - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
      const Point c4 = -15.0 * dp + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
      const Point c5 = 6.0 * dp - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
      ref.position = p0 + u * (v0 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
      ref.velocity = (v0 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)))) / h;
      ref.acceleration = (2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))) / (h * h);
    } else {  // cubic Hermite (given or spline velocities)
      const Point c2 = 3.0 * (p1 - p0) - 2.0 * v0 - v1;
      const Point c3 = 2.0 * (p0 - p1) + v0 + v1;
      ref.position = p0 + u * (v0 + u * (c2 + u * c3));
      ref.velocity = (v0 + u * (2.0 * c2 + u * 3.0 * c3)) / h;
      ref.acceleration = (2.0 * c2 + u * 6.0 * c3) / (h * h);
    }
    if (forces_.size() >= count) ref.force = forces_[i] + u * (forces_[i + 1] - forces_[i]);
    return ref;
  }

 private:
  static void require_finite(const std::vector<Point>& rows, const std::string& field) {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      detail::require_each(rows[i], detail::is_finite, field + "[" + std::to_string(i) + "]",
                           "finite");
    }
  }

  /// The knot velocities of the C2 cubic spline through `positions` with zero end velocities:
  /// continuity of the second derivative at each interior knot i (h = knot spacing),
  /// v[i-1] / h[i-1] + 2 (1 / h[i-1] + 1 / h[i]) v[i] + v[i+1] / h[i]
  ///   = 3 ((p[i] - p[i-1]) / h[i-1]^2 + (p[i+1] - p[i]) / h[i]^2),
  /// solved by the Thomas algorithm (the matrix is diagonally dominant).
  static std::vector<Point> clamped_spline_velocities(const std::vector<double>& t,
                                                      const std::vector<Point>& p) {
    const std::size_t n = t.size();
    std::vector<Point> v(n, Point::Zero());
    if (n < 3) return v;
    std::vector<double> upper(n, 0.0);
    std::vector<Point> rhs(n, Point::Zero());
    // Unknowns v[1..n-2]; v[0] = v[n-1] = 0.
    double previous_upper = 0.0;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double h0 = t[i] - t[i - 1];
      const double h1 = t[i + 1] - t[i];
      const double lower = i > 1 ? 1.0 / h0 : 0.0;
      const double diagonal = 2.0 * (1.0 / h0 + 1.0 / h1) - lower * previous_upper;
      const double up = i + 2 < n ? 1.0 / h1 : 0.0;
      Point r = 3.0 * ((p[i] - p[i - 1]) / (h0 * h0) + (p[i + 1] - p[i]) / (h1 * h1));
      if (i > 1) r -= lower * rhs[i - 1];
      upper[i] = up / diagonal;
      rhs[i] = r / diagonal;
      previous_upper = upper[i];
    }
    for (std::size_t i = n - 2; i >= 1; --i) {
      v[i] = rhs[i] - upper[i] * (i + 2 < n ? v[i + 1] : Point::Zero());
      if (i == 1) break;
    }
    return v;
  }

  std::vector<double> times_;
  std::vector<Point> positions_;
  std::vector<Point> velocities_;
  std::vector<Point> accelerations_;
  std::vector<Point> forces_;
  Point force_;
  std::vector<Point> spline_velocities_;
};

/// The reference a closed-loop run tracks: one of the line (TaskPath), Waypoints<2> and
/// SampledTrajectory<2>, implicitly constructible from each (a TaskPath argument still works).
class Trajectory {
 public:
  using Variant = std::variant<TaskPath, Waypoints<2>, SampledTrajectory<2>>;

  Trajectory() = default;
  Trajectory(TaskPath path) : reference_(std::move(path)) {}  // NOLINT(google-explicit-constructor)
  Trajectory(Waypoints<2> path)                               // NOLINT(google-explicit-constructor)
      : reference_(std::move(path)) {}
  Trajectory(SampledTrajectory<2> path)  // NOLINT(google-explicit-constructor)
      : reference_(std::move(path)) {}

  const Variant& variant() const noexcept { return reference_; }
  /// "line", "waypoints" or "samples" (the scenario files' `kind`).
  const char* kind() const noexcept {
    switch (reference_.index()) {
      case 1:
        return "waypoints";
      case 2:
        return "samples";
      default:
        return "line";
    }
  }

  /// The held reference's validate(name).
  void validate(const std::string& name = "path") const {
    std::visit([&name](const auto& path) { path.validate(name); }, reference_);
  }
  double duration() const noexcept {
    if (const auto* line = std::get_if<TaskPath>(&reference_)) return line->duration();
    if (const auto* points = std::get_if<Waypoints<2>>(&reference_)) return points->duration();
    return std::get_if<SampledTrajectory<2>>(&reference_)->duration();
  }
  Vector2 start() const noexcept {
    if (const auto* line = std::get_if<TaskPath>(&reference_)) return line->start();
    if (const auto* points = std::get_if<Waypoints<2>>(&reference_)) return points->start();
    return std::get_if<SampledTrajectory<2>>(&reference_)->start();
  }

  /// The reference at time t (s).
  TaskReference reference(double t) const noexcept {
    if (const auto* line = std::get_if<TaskPath>(&reference_)) return line->reference(t);
    const TaskSample<2> sample = reference_.index() == 1
                                     ? std::get_if<Waypoints<2>>(&reference_)->reference(t)
                                     : std::get_if<SampledTrajectory<2>>(&reference_)->reference(t);
    return TaskReference{{}, sample.position, sample.velocity, sample.acceleration, sample.force};
  }

 private:
  Variant reference_;
};

}  // namespace nsforce
