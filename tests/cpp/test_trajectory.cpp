// Checks of trajectory.hpp: the waypoints reproduce the line to the bit, the samples are
// interpolated as documented for any task dimension, and validate() names the field.
#include <Eigen/Core>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "check.hpp"
#include "nsforce/nsforce.hpp"

namespace {

using nsforce::SampledTrajectory;
using nsforce::TaskPath;
using nsforce::Trajectory;
using nsforce::Vector2;
using nsforce::Waypoints;
using Vector3 = Eigen::Vector3d;

static_assert(noexcept(std::declval<const Trajectory&>().reference(0.0)));
static_assert(noexcept(std::declval<const Waypoints<3>&>().reference(0.0)));
static_assert(noexcept(std::declval<const SampledTrajectory<3>&>().reference(0.0)));
static_assert(std::is_convertible_v<TaskPath, Trajectory>);
static_assert(std::is_convertible_v<Waypoints<2>, Trajectory>);
static_assert(std::is_convertible_v<SampledTrajectory<2>, Trajectory>);

Waypoints<2> line_waypoints(const TaskPath& line) {
  Waypoints<2> path;
  path.points = {line.start(), Vector2(line.x_end, line.y)};
  path.speed = line.speed;
  path.ramp_time = line.ramp_time;
  path.wait = line.wait;
  path.hold = line.hold;
  path.force = line.force;
  return path;
}

TEST(trajectory, waypoints_reproduce_the_line_bit_for_bit) {
  for (const double x_end : {0.25, -0.6}) {
    TaskPath line;
    line.x_end = x_end;
    const Trajectory a = line;
    const Trajectory b = line_waypoints(line);
    CHECK_NOTHROW(b.validate());
    CHECK(a.duration() == b.duration());
    for (int k = -10; k < 2600; ++k) {
      const double t = k * 1e-3 + 1.7e-5;
      const nsforce::TaskReference ra = a.reference(t);
      const nsforce::TaskReference rb = b.reference(t);
      SCOPED_CONTEXT("x_end = ", x_end, ", t = ", t);
      CHECK(ra.position == rb.position);
      CHECK(ra.velocity == rb.velocity);
      CHECK(ra.acceleration == rb.acceleration);
      CHECK(ra.force == rb.force);
    }
  }
}

TEST(trajectory, waypoints_in_three_dimensions) {
  Waypoints<3> path;
  path.points = {Vector3(0.0, 0.0, 0.0), Vector3(0.3, 0.0, 0.4), Vector3(0.3, 0.0, 0.0)};
  path.speed = 0.5;
  path.ramp_time = 0.2;
  path.wait = 0.1;
  path.dwell = 0.3;
  CHECK_NEAR(path.travel_time(), 1.2 + 0.3 + 1.0, 1e-15);
  CHECK_NOTHROW(path.validate());
  // Mid-first segment: on the line from points[0] to points[1], at the cruise speed.
  const auto mid = path.reference(0.1 + 0.6);
  EXPECT_EIGEN_NEAR(mid.position, Vector3(0.15, 0.0, 0.2), 1e-12);
  EXPECT_EIGEN_NEAR(mid.velocity, Vector3(0.3, 0.0, 0.4), 1e-12);
  // Dwelling at points[1].
  const auto dwell = path.reference(0.1 + 1.2 + 0.15);
  EXPECT_EIGEN_NEAR(dwell.position, path.points[1], 0.0);
  CHECK(dwell.velocity.isZero(0.0));
  EXPECT_EIGEN_NEAR(path.reference(10.0).position, path.points[2], 0.0);
}

TEST(trajectory, the_spline_rests_at_the_ends_and_is_c2) {
  const std::vector<double> times = {0.0, 0.4, 0.7, 1.3, 1.6};
  const std::vector<Vector3> positions = {Vector3(0.0, 0.1, 0.2), Vector3(0.2, 0.0, 0.1),
                                          Vector3(0.1, 0.3, 0.0), Vector3(-0.1, 0.2, 0.2),
                                          Vector3(0.0, 0.0, 0.0)};
  const SampledTrajectory<3> path(times, positions);
  CHECK_NOTHROW(path.validate());
  CHECK(std::string(path.interpolation()) == "spline");
  CHECK(path.reference(1e-12).velocity.norm() < 1e-9);
  CHECK(path.reference(1.6 - 1e-12).velocity.norm() < 1e-9);
  for (std::size_t k = 1; k + 1 < times.size(); ++k) {
    SCOPED_CONTEXT("sample ", k);
    const auto left = path.reference(times[k] - 1e-9);
    const auto right = path.reference(times[k] + 1e-9);
    EXPECT_EIGEN_NEAR(path.reference(times[k]).position, positions[k], 0.0);
    EXPECT_EIGEN_NEAR(left.velocity, right.velocity, 1e-6);
    EXPECT_EIGEN_NEAR(left.acceleration, right.acceleration, 1e-5);
  }
  // Before and after: at rest at the first and the last position.
  CHECK(path.reference(-1.0).position == positions.front());
  CHECK(path.reference(-1.0).velocity.isZero(0.0));
  CHECK(path.reference(2.0).position == positions.back());
}

TEST(trajectory, validate_names_the_field) {
  SampledTrajectory<2> bad({0.0, 1.0, 1.0}, {Vector2::Zero(), Vector2::Zero(), Vector2::Zero()});
  CHECK_THROWS_WITH(bad.validate("path"), std::invalid_argument,
                    "path.times[2] must be greater than path.times[1] = 1, got 1");
  const Trajectory held = bad;
  CHECK_THROWS_WITH(held.validate("p"), std::invalid_argument, "p.times[2] must be greater");
  Waypoints<2> one;
  one.points = {Vector2::Zero()};
  CHECK_THROWS_WITH(one.validate(), std::invalid_argument,
                    "path.points must have at least 2 points, got 1");
  CHECK_THROWS_WITH(nsforce::checked_decimation(one, nsforce::SimulationSettings{}, 1e-4),
                    std::invalid_argument, "path.points must have at least 2 points");
}

}  // namespace
