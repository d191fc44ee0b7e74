// Checks of nsforce/pose_trajectory.hpp: with constant orientation PoseWaypoints is Waypoints<3>
// to the bit; the velocity and acceleration (linear and angular) against central differences of
// the position and of the orientation at many times, in the ramps and across the wait, dwell and
// hold boundaries, with the limits respected; the orientation on the geodesic, sharing the
// position's progress, reaching each waypoint's at the segment's end (slerp as the independent
// formula); the durations (the slower quantity decides, a pure rotation, a pure translation);
// every refused field. SampledPoseTrajectory: through every sample, omega against central
// differences of the orientation and omegadot against those of omega (at small angles too, across
// the switch of the Jacobian's series), omega continuous across the samples (C1), at rest at the
// ends, two samples on the geodesic (slerp), the positions SampledTrajectory<3>'s to the bit,
// every refused field. No allocation in either reference().
//
// Built with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert (realtime_eigen_assert.hpp,
// force-included: see tests/cpp/CMakeLists.txt), and with a counter of operator new.
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "nsforce/pose_trajectory.hpp"

// ---- The operator new counter (new_counter.hpp). ----------------------------------------------

#include "new_counter.hpp"

using nsforce_check::g_news;

namespace {

using nsforce::PoseWaypoints;
using nsforce::rotation_exp;
using nsforce::rotation_log;
using nsforce::SampledPoseTrajectory;
using nsforce::Waypoints;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Pose = nsforce::TaskReferenceOf<6>;

static_assert(noexcept(std::declval<const PoseWaypoints&>().reference(0.0)));
static_assert(noexcept(std::declval<const PoseWaypoints&>().position_reference(0.0)));
static_assert(noexcept(std::declval<const SampledPoseTrajectory&>().reference(0.0)));
static_assert(noexcept(std::declval<const SampledPoseTrajectory&>().position_reference(0.0)));

constexpr double kPi = 3.14159265358979323846;

/// The rotation vectors phi_i of the mixed path (R_{i+1} = exp(phi_i) R_i).
const std::vector<Vector3>& mixed_rotations() {
  static const std::vector<Vector3> phi = {Vector3(0.5, 0.3, -0.4), Vector3(0.0, 0.9, 0.6),
                                           Vector3(-1.2, 0.4, 0.8), Vector3::Zero()};
  return phi;
}

/// Four segments: the position decides (0), the rotation decides (1), a pure rotation (2), a pure
/// translation at constant orientation (3); wait, dwell and hold.
PoseWaypoints mixed_path() {
  PoseWaypoints path;
  path.positions = {Vector3(0.4, 0.0, 0.3), Vector3(0.5, 0.1, 0.2), Vector3(0.5, 0.15, 0.2),
                    Vector3(0.5, 0.15, 0.2), Vector3(0.3, 0.0, 0.25)};
  Matrix3 r = rotation_exp(Vector3(0.1, -0.2, 0.3));
  path.orientations = {r};
  for (std::size_t i = 0; i < 3; ++i) {
    r = rotation_exp(mixed_rotations()[i]) * r;
    path.orientations.push_back(r);
  }
  path.orientations.push_back(r);  // the same matrix: no rotation on segment 3
  path.speed = 0.25;
  path.angular_speed = 1.5;
  path.ramp_time = 0.15;
  path.wait = 0.2;
  path.dwell = 0.25;
  path.hold = 0.3;
  return path;
}

/// The times at which something starts or stops: each segment's start, end and ramp boundaries
/// (and the dwell's ends, which are segments' ends and starts), the end of the hold.
std::vector<double> boundaries(const PoseWaypoints& path) {
  std::vector<double> times;
  double begin = path.wait;
  for (std::size_t i = 0; i < path.segments(); ++i) {
    if (i > 0) begin += path.dwell;
    const double time = path.segment(i).time;
    for (const double t :
         {begin, begin + path.ramp_time, begin + time - path.ramp_time, begin + time}) {
      times.push_back(t);
    }
    begin += time;
  }
  times.push_back(path.duration());
  return times;
}

/// Many times: a grid over [-0.1, duration + 0.1] and, around every boundary, offsets from 1e-9 to
/// 1e-2 s on both sides.
std::vector<double> sample_times(const PoseWaypoints& path) {
  std::vector<double> times;
  const double end = path.duration() + 0.1;
  for (double t = -0.1; t < end; t += 1.37e-3) times.push_back(t);
  for (const double b : boundaries(path)) {
    for (const double d : {0.0, 1e-9, 1e-7, 3e-6, 1e-4, 1e-3, 1e-2}) {
      times.push_back(b - d);
      times.push_back(b + d);
    }
  }
  return times;
}

TEST(pose_trajectory, constant_orientation_is_waypoints_to_the_bit) {
  Waypoints<3> points;
  points.points = {Vector3(0.0, 0.0, 0.0), Vector3(0.3, 0.0, 0.4), Vector3(0.3, 0.0, 0.0),
                   Vector3(-0.1, 0.2, 0.05)};
  points.speed = 0.5;
  points.ramp_time = 0.2;
  points.wait = 0.1;
  points.dwell = 0.3;
  points.hold = 0.4;
  points.force = Vector3(1.0, -2.0, -10.0);
  PoseWaypoints pose;
  pose.positions = points.points;
  const Matrix3 r = rotation_exp(Vector3(0.3, -0.7, 1.1));
  pose.orientations.assign(points.points.size(), r);
  pose.speed = points.speed;
  pose.angular_speed = 1e-3;  // any: the orientation does not turn
  pose.ramp_time = points.ramp_time;
  pose.wait = points.wait;
  pose.dwell = points.dwell;
  pose.hold = points.hold;
  pose.force << points.force, 0.5, -0.25, 0.125;
  CHECK_NOTHROW(pose.validate());
  CHECK(pose.duration() == points.duration());
  std::vector<double> times = sample_times(pose);
  for (int k = -10; k < 4000; ++k) times.push_back(k * 1e-3 + 1.7e-5);
  int compared = 0;
  for (const double t : times) {
    const nsforce::TaskSample<3> expected = points.reference(t);
    const Pose got = pose.reference(t);
    const nsforce::TaskReferenceOf<3> position = pose.position_reference(t);
    SCOPED_CONTEXT("t = ", t);
    CHECK(got.position == expected.position);
    CHECK(got.velocity.head<3>() == expected.velocity);
    CHECK(got.acceleration.head<3>() == expected.acceleration);
    CHECK(got.force == pose.force);
    CHECK(got.orientation == r);
    CHECK(got.velocity.tail<3>().isZero(0.0));
    CHECK(got.acceleration.tail<3>().isZero(0.0));
    CHECK(position.position == expected.position);
    CHECK(position.velocity == expected.velocity);
    CHECK(position.acceleration == expected.acceleration);
    CHECK(position.force == expected.force);
    ++compared;
  }
  CHECK(compared > 4000);
}

/// The worst of a figure over the samples, and where.
struct Worst {
  double value = 0.0;
  double t = 0.0;
  void update(double v, double at) {
    if (!(v <= value)) {
      value = v;
      t = at;
    }
  }
};

TEST(pose_trajectory, derivatives_match_central_differences) {
  const PoseWaypoints path = mixed_path();
  REQUIRE(path.segments() == 4);
  CHECK_NOTHROW(path.validate());
  const std::vector<double> starts_and_stops = boundaries(path);
  const double h = 1e-6;
  const double delta = 1e-12;
  // The ramps' peak acceleration is rate pi / (2 ramp_time), their jerk at most
  // rate pi^2 / (2 ramp_time^2); the jerk jumps at every boundary.
  const double ramp_peak = kPi / (2.0 * path.ramp_time);
  const double ramp_jerk = kPi * kPi / (2.0 * path.ramp_time * path.ramp_time);
  Worst v_error, a_error, omega_error, omegadot_error, v_max, omega_max, a_max, omegadot_max;
  Worst a_error_across, omegadot_error_across, position_jump, orientation_jump;
  int across = 0;
  for (const double t : sample_times(path)) {
    const Pose before = path.reference(t - h);
    const Pose here = path.reference(t);
    const Pose after = path.reference(t + h);
    const Vector3 v = (after.position - before.position) / (2.0 * h);
    const Vector3 omega =
        rotation_log(after.orientation * before.orientation.transpose()) / (2.0 * h);
    const Vector6 acceleration = (after.velocity - before.velocity) / (2.0 * h);
    v_error.update((here.velocity.head<3>() - v).norm(), t);
    omega_error.update((here.velocity.tail<3>() - omega).norm(), t);
    // The velocity is C2 between boundaries (an O(h^2) difference), C1 across one (O(h jerk)).
    const bool straddles = std::any_of(starts_and_stops.begin(), starts_and_stops.end(),
                                       [&](double b) { return std::abs(b - t) < 1.5 * h; });
    across += straddles ? 1 : 0;
    (straddles ? a_error_across : a_error)
        .update((here.acceleration.head<3>() - acceleration.head<3>()).norm(), t);
    (straddles ? omegadot_error_across : omegadot_error)
        .update((here.acceleration.tail<3>() - acceleration.tail<3>()).norm(), t);
    v_max.update(here.velocity.head<3>().norm(), t);
    omega_max.update(here.velocity.tail<3>().norm(), t);
    a_max.update(here.acceleration.head<3>().norm(), t);
    omegadot_max.update(here.acceleration.tail<3>().norm(), t);
    // Continuity of the pose: within delta it moves by at most (speed) delta.
    const Pose near = path.reference(t + delta);
    position_jump.update((near.position - here.position).norm() - path.speed * delta, t);
    orientation_jump.update(rotation_log(near.orientation * here.orientation.transpose()).norm() -
                                path.angular_speed * delta,
                            t);
  }
  CHECK(across >= 2 * 4 * 4);  // every boundary is straddled by samples on both sides
  SCOPED_CONTEXT("worst velocity at t = ", v_error.t, ", angular velocity at t = ", omega_error.t,
                 ", acceleration at t = ", a_error.t,
                 ", angular acceleration at t = ", omegadot_error.t);
  CHECK(v_error.value < 1e-9);
  CHECK(omega_error.value < 1e-9);
  CHECK(a_error.value < 1e-7);
  CHECK(omegadot_error.value < 1e-7);
  CHECK(a_error_across.value < path.speed * ramp_jerk * h);
  CHECK(omegadot_error_across.value < path.angular_speed * ramp_jerk * h);
  // The limits: the cruise speeds and the ramps' peak accelerations.
  CHECK(v_max.value <= path.speed * (1.0 + 1e-15));
  CHECK(omega_max.value <= path.angular_speed * (1.0 + 1e-15));
  CHECK(a_max.value <= path.speed * ramp_peak * (1.0 + 1e-15));
  CHECK(omegadot_max.value <= path.angular_speed * ramp_peak * (1.0 + 1e-15));
  // Each limit is reached (some segment's decisive quantity cruises at it).
  CHECK(v_max.value >= path.speed * (1.0 - 1e-15));
  CHECK(omega_max.value >= path.angular_speed * (1.0 - 1e-15));
  CHECK(a_max.value >= path.speed * ramp_peak * (1.0 - 1e-5));
  CHECK(omegadot_max.value >= path.angular_speed * ramp_peak * (1.0 - 1e-5));
  CHECK(position_jump.value < 1e-15);
  CHECK(orientation_jump.value < 1e-15);
}

TEST(pose_trajectory, the_orientation_follows_the_geodesic) {
  const PoseWaypoints path = mixed_path();
  double begin = path.wait;
  for (std::size_t i = 0; i < path.segments(); ++i) {
    SCOPED_CONTEXT("segment ", i);
    if (i > 0) begin += path.dwell;
    const PoseWaypoints::Segment segment = path.segment(i);
    const Matrix3& r0 = path.orientations[i];
    const Matrix3& r1 = path.orientations[i + 1];
    EXPECT_EIGEN_NEAR(segment.rotation, mixed_rotations()[i], 1e-15);
    // The geodesic's end is the next waypoint, and the reference is that waypoint from then on.
    EXPECT_EIGEN_NEAR(Matrix3(rotation_exp(segment.rotation) * r0), r1, 1e-15);
    const double end = begin + segment.time;
    CHECK(path.reference(end).orientation == r1);
    CHECK(path.reference(end + 0.5 * path.dwell).orientation == r1);
    CHECK(nsforce::orientation_error(path.reference(end - 1e-12).orientation, r1).norm() < 1e-12);
    CHECK(path.reference(begin).orientation == r0);
    // Independently: slerp between the waypoints' quaternions at the progress s, s taken from the
    // position (segments that translate) or from the rotation angle (the pure rotation).
    const Eigen::Quaterniond q0(r0);
    const Eigen::Quaterniond q1(r1);
    double worst_geodesic = 0.0;
    double worst_axis = 0.0;
    double worst_shared = 0.0;
    for (int k = 0; k <= 400; ++k) {
      const double t = begin + segment.time * k / 400.0;
      const Pose ref = path.reference(t);
      const Vector3 turned = rotation_log(ref.orientation * r0.transpose());
      const double s = segment.length > 0.0
                           ? (ref.position - path.positions[i]).norm() / segment.length
                           : turned.norm() / segment.angle;
      const Matrix3 slerp = q0.slerp(s, q1).toRotationMatrix();
      worst_geodesic =
          std::max(worst_geodesic, nsforce::orientation_error(slerp, ref.orientation).norm());
      if (segment.angle > 0.0) {
        // The axis of R(t) R_i^T is the segment's, and the position and orientation share s.
        if (turned.norm() > 1e-3) {
          worst_axis = std::max(worst_axis,
                                turned.normalized().cross(segment.rotation).norm() / segment.angle);
          CHECK(turned.dot(segment.rotation) > 0.0);
        }
        worst_shared = std::max(worst_shared, (turned - s * segment.rotation).norm());
      }
    }
    CHECK(worst_geodesic < 1e-12);
    CHECK(worst_axis < 1e-12);
    CHECK(worst_shared < 1e-12);
    begin = end;
  }
}

TEST(pose_trajectory, the_slower_quantity_sets_the_duration) {
  const PoseWaypoints path = mixed_path();
  const double r = path.ramp_time;
  std::vector<double> expected;
  for (std::size_t i = 0; i < path.segments(); ++i) {
    const double linear = (path.positions[i + 1] - path.positions[i]).norm() / path.speed;
    const double angular = mixed_rotations()[i].norm() / path.angular_speed;
    expected.push_back(std::max(linear, angular) + r);
  }
  // Which decides: the position (0, 3), the rotation (1, 2).
  CHECK(expected[0] - r == (path.positions[1] - path.positions[0]).norm() / path.speed);
  CHECK(expected[1] - r > (path.positions[2] - path.positions[1]).norm() / path.speed);
  double total = 0.0;
  double begin = path.wait;
  for (std::size_t i = 0; i < path.segments(); ++i) {
    SCOPED_CONTEXT("segment ", i);
    const PoseWaypoints::Segment segment = path.segment(i);
    CHECK_NEAR(segment.time, expected[i], 1e-15);
    total += expected[i] + (i > 0 ? path.dwell : 0.0);
    if (i > 0) begin += path.dwell;
    // Mid-segment (cruising): the decisive quantity at its limit, the other in proportion.
    const Pose mid = path.reference(begin + 0.5 * segment.time);
    const double cruise = 1.0 / (segment.time - r);  // ds/dt
    CHECK_NEAR(mid.velocity.head<3>().norm(), cruise * segment.length, 1e-14);
    CHECK_NEAR(mid.velocity.tail<3>().norm(), cruise * segment.angle, 1e-14);
    CHECK(mid.acceleration.isZero(0.0));
    // Still moving just before the end, at rest (and at the next waypoint) from the end on.
    const double end = begin + segment.time;
    CHECK(path.reference(end - 1e-6).velocity.norm() > 0.0);
    CHECK(path.reference(end).velocity.isZero(0.0));
    EXPECT_EIGEN_NEAR(path.reference(end).position, path.positions[i + 1], 1e-15);
    begin = end;
  }
  CHECK_NEAR(path.travel_time(), total, 1e-14);
  CHECK(path.duration() == path.wait + path.travel_time() + path.hold);
  // The pure rotation stays at its position; the pure translation at its orientation.
  const double rotating = path.wait + expected[0] + expected[1] + 2.0 * path.dwell + 0.5;
  CHECK(path.reference(rotating).position == path.positions[2]);
  CHECK(path.reference(rotating).velocity.head<3>().isZero(0.0));
  CHECK(path.reference(rotating).velocity.tail<3>().norm() > 0.0);
  CHECK(path.reference(path.duration() - 0.5 * path.hold - 0.4).orientation ==
        path.orientations[3]);
  // At rest before and after.
  CHECK(path.reference(0.0).position == path.positions[0]);
  CHECK(path.reference(0.0).orientation == path.orientations[0]);
  CHECK(path.reference(0.0).velocity.isZero(0.0));
  CHECK(path.reference(path.duration() + 1.0).orientation == path.orientations.back());
  CHECK(path.reference(path.duration() + 1.0).acceleration.isZero(0.0));
  // The default wrench presses down with 10 N.
  CHECK(PoseWaypoints{}.force == (Vector6() << 0.0, 0.0, -10.0, 0.0, 0.0, 0.0).finished());
}

TEST(pose_trajectory, validate_names_the_field) {
  const PoseWaypoints good = mixed_path();
  CHECK_NOTHROW(good.validate());
  const auto refused = [](PoseWaypoints path, auto change) {
    change(path);
    return path;
  };
  CHECK_THROWS_WITH(refused(good,
                            [](PoseWaypoints& p) {
                              p.positions.resize(1);
                              p.orientations.resize(1);
                            })
                        .validate("pose"),
                    std::invalid_argument, "pose.positions must have at least 2 waypoints, got 1");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.orientations.pop_back(); }).validate(),
                    std::invalid_argument,
                    "path.orientations must have 5 rows (one per position), got 4");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.positions[1].y() = NAN; }).validate(),
                    std::invalid_argument, "path.positions[1][1] must be finite, got nan");
  CHECK_THROWS_WITH(
      refused(good, [](PoseWaypoints& p) { p.orientations[2](0, 1) = INFINITY; }).validate(),
      std::invalid_argument, "path.orientations[2] must be finite, got [[");
  // Not orthonormal (a 2e-9 stretch), a reflection; a 5e-10 defect is within the tolerance.
  CHECK_THROWS_WITH(
      refused(good, [](PoseWaypoints& p) { p.orientations[2] *= 1.0 + 1e-9; }).validate(),
      std::invalid_argument,
      "path.orientations[2] must be a rotation matrix (|R^T R - I| <= 1e-9, det R > 0), got [[");
  CHECK_NOTHROW(
      refused(good, [](PoseWaypoints& p) { p.orientations[2] *= 1.0 + 2.5e-10; }).validate());
  CHECK_THROWS_WITH(refused(good,
                            [](PoseWaypoints& p) {
                              p.orientations[3] = Eigen::Vector3d(1.0, 1.0, -1.0).asDiagonal();
                            })
                        .validate(),
                    std::invalid_argument,
                    "path.orientations[3] must be a rotation matrix (|R^T R - I| <= 1e-9, det R > "
                    "0), got [[1, 0, 0], [0, 1, 0], [0, 0, -1]] (|R^T R - I| = 0, det R = -1)");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.speed = -0.1; }).validate(),
                    std::invalid_argument, "path.speed must be positive and finite, got -0.1");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.angular_speed = 0.0; }).validate(),
                    std::invalid_argument, "path.angular_speed must be positive and finite, got 0");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.ramp_time = -1.0; }).validate(),
                    std::invalid_argument,
                    "path.ramp_time must be finite and non-negative, got -1");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.wait = NAN; }).validate(),
                    std::invalid_argument, "path.wait must be finite and non-negative, got nan");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.hold = -0.5; }).validate(),
                    std::invalid_argument, "path.hold must be finite and non-negative, got -0.5");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.dwell = INFINITY; }).validate(),
                    std::invalid_argument, "path.dwell must be finite and non-negative, got inf");
  CHECK_THROWS_WITH(refused(good, [](PoseWaypoints& p) { p.force(4) = -INFINITY; }).validate(),
                    std::invalid_argument, "path.force[4] must be finite, got -inf");
  // The same pose twice (segment 3 then moves nowhere).
  CHECK_THROWS_WITH(
      refused(good, [](PoseWaypoints& p) { p.positions[4] = p.positions[3]; }).validate(),
      std::invalid_argument,
      "path.positions[4] and path.orientations[4] must differ from waypoint 3 (no segment "
      "without motion), got the same pose at [0.5, 0.15, 0.2]");
  // Half a turn is refused; just less is accepted.
  const auto turned = [](double angle) {
    PoseWaypoints p;
    p.positions = {Vector3::Zero(), Vector3::Zero()};
    p.orientations = {Matrix3::Identity(), rotation_exp(Vector3(0.0, 0.6, 0.8) * angle)};
    return p;
  };
  CHECK_THROWS_WITH(turned(kPi).validate(), std::invalid_argument,
                    "path.orientations[1] must turn from path.orientations[0] by less than pi - "
                    "1e-6 rad (the geodesic is ambiguous at pi: add a waypoint between), got an "
                    "angle of 3.14159");
  CHECK_THROWS_WITH(turned(kPi - 0.5e-6).validate(), std::invalid_argument,
                    "by less than pi - 1e-6 rad");
  CHECK_NOTHROW(turned(kPi - 2e-6).validate());
  // The ramps must fit in the slower quantity: 0.5 s fits in segment 1, where the rotation decides
  // (its position alone would allow 0.2 s), and in the others; segment 0 (the position decides)
  // allows 0.6928 s, the least.
  CHECK_NOTHROW(refused(good, [](PoseWaypoints& p) { p.ramp_time = 0.5; }).validate());
  const double fit = (good.positions[1] - good.positions[0]).norm() / good.speed;
  CHECK_NOTHROW(refused(good, [fit](PoseWaypoints& p) { p.ramp_time = fit; }).validate());
  const std::string too_long =
      "path.ramp_time must be at most max(|path.positions[1] - path.positions[0]| / speed, "
      "angle(path.orientations[1] path.orientations[0]^T) / angular_speed) = " +
      nsforce::detail::format_number(fit);
  CHECK_THROWS_WITH(
      refused(good, [fit](PoseWaypoints& p) { p.ramp_time = fit * (1.0 + 1e-12); }).validate(),
      std::invalid_argument, too_long.c_str());
  // A pure rotation of 0.3 rad at 1.5 rad/s allows ramps of 0.2 s.
  PoseWaypoints rotation = turned(0.3);
  rotation.angular_speed = 1.5;
  rotation.ramp_time = 0.3 / 1.5;
  CHECK_NOTHROW(rotation.validate());
  rotation.ramp_time *= 1.0 + 1e-12;
  const std::string rotation_too_long =
      "path.ramp_time must be at most max(|path.positions[1] - path.positions[0]| / speed, "
      "angle(path.orientations[1] path.orientations[0]^T) / angular_speed) = " +
      nsforce::detail::format_number(rotation.segment(0).angle / 1.5);
  CHECK_NEAR(rotation.segment(0).angle, 0.3, 1e-15);
  CHECK_THROWS_WITH(rotation.validate(), std::invalid_argument, rotation_too_long.c_str());
}

// ---- SampledPoseTrajectory.
// ----------------------------------------------------------------------

/// Samples whose orientations turn by `angles` (rad) about changing axes, at uneven times.
SampledPoseTrajectory sampled_path(const std::vector<double>& angles = {0.6, 1.1, 0.4, 1.3}) {
  const std::vector<Vector3> axes = {Vector3(0.0, 0.6, 0.8), Vector3(1.0, 0.0, 0.0),
                                     Vector3(0.48, -0.6, 0.64), Vector3(0.0, 0.8, -0.6)};
  std::vector<double> times = {0.0};
  std::vector<Vector3> positions = {Vector3(0.4, 0.0, 0.3)};
  std::vector<Matrix3> orientations = {rotation_exp(Vector3(0.1, -0.2, 0.3))};
  for (std::size_t k = 0; k < angles.size(); ++k) {
    times.push_back(times.back() + 0.35 + 0.15 * static_cast<double>(k % 3));
    positions.push_back(positions.back() + 0.05 * axes[k % axes.size()]);
    orientations.push_back(rotation_exp(angles[k] * axes[k % axes.size()]) * orientations.back());
  }
  return SampledPoseTrajectory(times, positions, orientations);
}

/// The central-difference checks of a sampled path: omega against log(R(t + h) R(t - h)^T) / 2h
/// everywhere, omegadot against differences of omega away from the samples (it jumps at them),
/// omega continuous across the samples, at rest at both ends. Returns the worst omegadot error.
double check_sampled_derivatives(const SampledPoseTrajectory& path) {
  const std::vector<double>& times = path.times();
  std::vector<double> samples;
  for (double t = -0.05; t < path.duration() + 0.05; t += 1.37e-3) samples.push_back(t);
  for (const double b : times) {
    for (const double d : {0.0, 1e-9, 1e-7, 3e-6, 1e-4, 1e-2}) {
      samples.push_back(b - d);
      samples.push_back(b + d);
    }
  }
  const double h = 1e-6;
  Worst omega_error, omegadot_error, linear_error, omega_across, linear_across;
  for (const double t : samples) {
    const Pose before = path.reference(t - h);
    const Pose here = path.reference(t);
    const Pose after = path.reference(t + h);
    const Vector3 omega =
        rotation_log(after.orientation * before.orientation.transpose()) / (2.0 * h);
    const Vector3 v = (after.position - before.position) / (2.0 * h);
    // At a sample the angular acceleration jumps (the orientation is C1, not C2), and at the first
    // and the last one the acceleration too (from rest to the spline's): across a sample the
    // velocity's difference is within h max |acceleration| of it (O(h^2) elsewhere).
    const auto sample = std::find_if(times.begin(), times.end(),
                                     [&](double b) { return std::abs(b - t) < 1.5 * h; });
    if (sample != times.end()) {
      const Pose left = path.reference(*sample - 1e-12);
      const Pose right = path.reference(*sample + 1e-12);
      const double angular =
          std::max(left.acceleration.tail<3>().norm(), right.acceleration.tail<3>().norm());
      const double linear =
          std::max(left.acceleration.head<3>().norm(), right.acceleration.head<3>().norm());
      omega_across.update((here.velocity.tail<3>() - omega).norm() / (h * angular), t);
      linear_across.update((here.velocity.head<3>() - v).norm() / (h * linear), t);
    } else {
      omega_error.update((here.velocity.tail<3>() - omega).norm(), t);
      linear_error.update((here.velocity.head<3>() - v).norm(), t);
    }
    if (sample == times.end()) {
      const Vector3 omegadot = (after.velocity.tail<3>() - before.velocity.tail<3>()) / (2.0 * h);
      omegadot_error.update((here.acceleration.tail<3>() - omegadot).norm(), t);
    }
  }
  SCOPED_CONTEXT("worst omega at t = ", omega_error.t, ", omegadot at t = ", omegadot_error.t);
  CHECK(omega_error.value < 1e-9);
  CHECK(linear_error.value < 1e-9);
  CHECK(omegadot_error.value < 1e-7);
  CHECK(omega_across.value < 1.0);
  CHECK(linear_across.value < 1.0);
  // C1: omega continuous across every sample, equal to the knot velocity there.
  for (std::size_t k = 0; k < times.size(); ++k) {
    SCOPED_CONTEXT("sample ", k);
    const Pose left = path.reference(times[k] - 1e-9);
    const Pose right = path.reference(times[k] + 1e-9);
    const Pose at = path.reference(times[k]);
    CHECK(nsforce::orientation_error(at.orientation, path.orientations()[k]).norm() < 1e-12);
    CHECK(nsforce::orientation_error(left.orientation, path.orientations()[k]).norm() < 1e-8);
    EXPECT_EIGEN_NEAR_FLOOR(left.velocity.tail<3>(), path.knot_rates()[k], 1e-7, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(right.velocity.tail<3>(), path.knot_rates()[k], 1e-7, 1.0);
  }
  CHECK(path.knot_rates().front().isZero(0.0));
  CHECK(path.knot_rates().back().isZero(0.0));
  CHECK(path.reference(times.front()).velocity.isZero(0.0));
  CHECK(path.reference(times.back()).velocity.isZero(0.0));
  CHECK(path.reference(times.back() + 1.0).orientation == path.orientations().back());
  CHECK(path.reference(-1.0).orientation == path.orientations().front());
  return omegadot_error.value;
}

TEST(sampled_pose_trajectory, c1_through_the_samples) {
  const SampledPoseTrajectory path = sampled_path();
  CHECK_NOTHROW(path.validate());
  check_sampled_derivatives(path);
  // The knot velocities are non-zero inside (the path does not stop at the samples).
  for (std::size_t k = 1; k + 1 < path.times().size(); ++k) {
    CHECK(path.knot_rates()[k].norm() > 0.5);
  }
  // The positions are SampledTrajectory<3>'s spline, to the bit.
  const nsforce::SampledTrajectory<3> spline(path.times(), path.positions());
  for (int k = -10; k < 2200; ++k) {
    const double t = k * 1e-3 + 1.7e-5;
    const nsforce::TaskSample<3> expected = spline.reference(t);
    const Pose got = path.reference(t);
    const nsforce::TaskReferenceOf<3> position = path.position_reference(t);
    SCOPED_CONTEXT("t = ", t);
    CHECK(got.position == expected.position);
    CHECK(got.velocity.head<3>() == expected.velocity);
    CHECK(got.acceleration.head<3>() == expected.acceleration);
    CHECK(position.position == expected.position);
    CHECK(position.velocity == expected.velocity);
    CHECK(position.acceleration == expected.acceleration);
    CHECK(position.force == got.force.head<3>());
  }
}

TEST(sampled_pose_trajectory, small_angles_and_the_series) {
  // Rotations below, across and above the 0.5 rad switch of the Jacobian's coefficients.
  const SampledPoseTrajectory path = sampled_path({0.03, 0.6, 0.45, 0.3});
  CHECK_NOTHROW(path.validate());
  check_sampled_derivatives(path);
  // The coefficients agree across the switch, and J_l is J_l^-1's inverse at every angle.
  const auto below = nsforce::detail::left_jacobian_coefficients(0.5 - 1e-15);
  const auto above = nsforce::detail::left_jacobian_coefficients(0.5);
  CHECK_NEAR(below.a, above.a, 1e-15);
  CHECK_NEAR(below.b, above.b, 1e-15);
  CHECK_NEAR(below.a_x, above.a_x, 1e-13);
  CHECK_NEAR(below.b_x, above.b_x, 1e-13);
  for (const double theta : {0.0, 1e-8, 1e-3, 0.05, 0.3, 0.4999, 0.5, 1.5, 3.0}) {
    SCOPED_CONTEXT("theta = ", theta);
    const Vector3 r = theta * Vector3(0.48, -0.6, 0.64);
    const auto c = nsforce::detail::left_jacobian_coefficients(theta);
    const Matrix3 k = nsforce::skew(r);
    const Matrix3 jacobian = Matrix3::Identity() + c.a * k + c.b * k * k;
    EXPECT_EIGEN_NEAR(Matrix3(jacobian * nsforce::so3_left_jacobian_inverse(r)),
                      Matrix3::Identity(), 1e-14);
    // a_x and b_x: the derivatives of a and b in theta^2 (central differences).
    if (theta > 1e-3) {
      const double dx = 1e-6 * theta * theta;
      const double t1 = std::sqrt(theta * theta + dx);
      const double t0 = std::sqrt(theta * theta - dx);
      const auto c1 = nsforce::detail::left_jacobian_coefficients(t1);
      const auto c0 = nsforce::detail::left_jacobian_coefficients(t0);
      CHECK_NEAR(c.a_x, (c1.a - c0.a) / (2.0 * dx), 1e-6);
      CHECK_NEAR(c.b_x, (c1.b - c0.b) / (2.0 * dx), 1e-6);
    }
  }
}

TEST(sampled_pose_trajectory, two_samples_are_the_geodesic) {
  const Matrix3 r0 = rotation_exp(Vector3(0.1, -0.2, 0.3));
  const Matrix3 r1 = rotation_exp(Vector3(-1.0, 2.0, 0.5)) * r0;
  const SampledPoseTrajectory path({0.5, 1.7}, {Vector3::Zero(), Vector3(0.1, 0.0, 0.0)}, {r0, r1});
  CHECK_NOTHROW(path.validate());
  const Eigen::Quaterniond q0(r0);
  const Eigen::Quaterniond q1(r1);
  double worst = 0.0;
  for (int k = 0; k <= 500; ++k) {
    const double u = k / 500.0;
    const double s = u * u * (3.0 - 2.0 * u);
    const Pose ref = path.reference(0.5 + 1.2 * u);
    worst = std::max(
        worst,
        nsforce::orientation_error(q0.slerp(s, q1).toRotationMatrix(), ref.orientation).norm());
  }
  CHECK(worst < 1e-12);
  check_sampled_derivatives(path);
  // Constant orientation: no angular motion at all.
  const SampledPoseTrajectory still(
      {0.0, 1.0, 2.0}, {Vector3::Zero(), Vector3::UnitX(), Vector3::Zero()}, {r0, r0, r0});
  for (const double t : {0.3, 1.0, 1.6}) {
    CHECK(still.reference(t).orientation == r0);
    CHECK(still.reference(t).velocity.tail<3>().isZero(0.0));
    CHECK(still.reference(t).acceleration.tail<3>().isZero(0.0));
  }
}

TEST(sampled_pose_trajectory, validate_names_the_field) {
  const SampledPoseTrajectory good = sampled_path();
  CHECK_NOTHROW(good.validate("samples"));
  std::vector<Matrix3> orientations = good.orientations();
  const auto with = [&good](std::vector<double> times, std::vector<Matrix3> rotations) {
    return SampledPoseTrajectory(std::move(times), good.positions(), std::move(rotations));
  };
  std::vector<double> times = good.times();
  times[2] = times[1];
  CHECK_THROWS_WITH(with(times, orientations).validate("samples"), std::invalid_argument,
                    "samples.times[2] must be greater than samples.times[1]");
  CHECK_THROWS_WITH(with(good.times(), {orientations.begin(), orientations.end() - 1}).validate(),
                    std::invalid_argument,
                    "path.orientations must have 5 rows (one per time in path.times), got 4");
  std::vector<Matrix3> bad = orientations;
  bad[3] = Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal();
  CHECK_THROWS_WITH(with(good.times(), bad).validate(), std::invalid_argument,
                    "path.orientations[3] must be a rotation matrix (|R^T R - I| <= 1e-9, det R > "
                    "0), got [[1, 0, 0], [0, -1, 0], [0, 0, 1]] (|R^T R - I| = 0, det R = -1)");
  bad = orientations;
  bad[2] = rotation_exp(Vector3(0.0, 0.0, kPi)) * bad[1];
  CHECK_THROWS_WITH(with(good.times(), bad).validate(), std::invalid_argument,
                    "path.orientations[2] must turn from path.orientations[1] by less than pi - "
                    "1e-6 rad");
  nsforce::spatial::Vector6 force = good.force();
  force(5) = NAN;
  CHECK_THROWS_WITH(
      SampledPoseTrajectory(good.times(), good.positions(), orientations, force).validate(),
      std::invalid_argument, "path.force[5] must be finite, got nan");
}

TEST(pose_trajectory, reference_does_not_allocate) {
  const PoseWaypoints path = mixed_path();
  const std::vector<double> times = sample_times(path);
  const SampledPoseTrajectory samples = sampled_path();
  double sum = 0.0;
  const std::uint64_t before = g_news.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (const double t : times) {
    const Pose pose = path.reference(t);
    const nsforce::TaskReferenceOf<3> position = path.position_reference(t);
    sum += pose.orientation(0, 1) + position.velocity(2);
  }
  for (const double t : times) {
    const Pose pose = samples.reference(0.4 * t);
    sum += pose.acceleration(4) + samples.position_reference(0.4 * t).acceleration(0);
  }
  const Pose nan_time = path.reference(NAN);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_EQ(g_news.load() - before, 0U);
  CHECK(std::isfinite(sum));
  CHECK(nan_time.orientation.allFinite());
  // The counter counts (a control).
  const std::uint64_t control = g_news.load();
  const std::vector<double>* allocated = new std::vector<double>(3, 1.0);
  CHECK(g_news.load() - control >= 2U);
  delete allocated;
}

}  // namespace
