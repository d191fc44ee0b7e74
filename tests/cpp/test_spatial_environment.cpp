// Checks of nsforce/spatial_environment.hpp (docs/method.md#the-spatial-environment): hand
// computations of a capsule pressed into a pole and of the TCP sphere pressed into the table
// (normal force, damping, friction and its moment); the spring energy V = sum 1/2 k pen^2 of random
// 6- and 7-joint chains in contact, whose central differences give the joint torque (the distance
// recomputed here by a search of its own, so the closest-point geometry and the point Jacobian are
// both checked); the damping and friction against contact-point velocities from finite differences
// of the material point; the shared-point rule (two capsules, a zero-length capsule between two,
// differing radii), a pole touching a segment's middle, a pole parallel to the links; no contact
// far away; every refused field; the size mismatch; no allocation in evaluate() for N = 7 and
// kRuntimeJoints; and the Panda with a pole at its elbow.
//
// Built with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert (realtime_eigen_assert.hpp,
// force-included: see tests/cpp/CMakeLists.txt), and with a counter of operator new (std::vector
// and std::string allocate through it), so that the allocation check sees both kinds.
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/spatial_environment.hpp"
#include "support.hpp"

// ---- The operator new counter (new_counter.hpp). ----------------------------------------------

#include "new_counter.hpp"

using nsforce_check::g_news;

namespace {

using nsforce::Pole;
using nsforce::SpatialEnvironment;
using nsforce::SpatialFrame;
using nsforce::SpatialJoint;
using nsforce::Table;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
constexpr int kRuntime = nsforce::kRuntimeJoints;
using Robot = nsforce::SpatialRobot<kRuntime>;
using Data = nsforce::SpatialRobotData<kRuntime>;
using Forces = nsforce::SpatialContactForces<kRuntime>;

constexpr double kPi = 3.14159265358979323846;

// ---- Robots and states. ------------------------------------------------------------------------

/// One joint of a hand-made chain: its origin in the previous frame (m) and its axis.
struct Link {
  Vector3 xyz;
  Vector3 axis;
};

std::vector<SpatialJoint> joints_of(const std::vector<Link>& links) {
  std::vector<SpatialJoint> joints;
  for (const Link& link : links) {
    SpatialJoint joint;
    joint.origin_xyz = link.xyz;
    joint.axis = link.axis;
    joint.mass = 1.0;
    joint.inertia = 0.01 * Matrix3::Identity();
    joints.push_back(joint);
  }
  return joints;
}

/// A chain with zero origin rotations (so every frame is the world's at q = 0).
Robot chain(const std::vector<Link>& links, const Vector3& tcp) {
  SpatialFrame frame;
  frame.xyz = tcp;
  return Robot(joints_of(links), frame);
}

template <int N>
nsforce::SpatialRobotData<N> state(const nsforce::SpatialRobot<N>& robot, const VectorX& q,
                                   const VectorX& dq) {
  nsforce::SpatialRobotData<N> data(robot.joint_count());
  robot.compute_forward_terms(nsforce::VectorN<N>(q), nsforce::VectorN<N>(dq), data);
  return data;
}

template <int N>
nsforce::SpatialContactForces<N> evaluate(const SpatialEnvironment& environment,
                                          const nsforce::SpatialRobot<N>& robot, const VectorX& q,
                                          const VectorX& dq) {
  const nsforce::SpatialRobotData<N> data = state(robot, q, dq);
  nsforce::SpatialContactForces<N> forces =
      environment.template make_forces<N>(robot.joint_count());
  environment.evaluate(robot, data, forces);
  return forces;
}

Pole make_pole(const Vector3& point, const Vector3& axis, double radius, double stiffness = 2e4,
               double damping = 0.0) {
  Pole pole;
  pole.point = point;
  pole.axis = axis;
  pole.radius = radius;
  pole.stiffness = stiffness;
  pole.damping = damping;
  return pole;
}

SpatialEnvironment poles_only(const std::vector<double>& radii, const std::vector<Pole>& poles) {
  return SpatialEnvironment(false, Table{}, 0.0, radii, poles);
}

VectorX zeros(int n) { return VectorX::Zero(n); }

using nsforce_test::uniform;

Vector3 random_unit(std::mt19937& generator) {
  for (;;) {
    const Vector3 v(uniform(generator, -1, 1), uniform(generator, -1, 1),
                    uniform(generator, -1, 1));
    const double norm = v.norm();
    if (norm > 0.2 && norm < 1.0) return v / norm;
  }
}

VectorX random_vector(std::mt19937& generator, int size, double low, double high) {
  return nsforce_test::uniform_vector(generator, size, low, high);
}

std::vector<SpatialJoint> random_joints(std::mt19937& generator, int dof) {
  std::vector<SpatialJoint> joints;
  for (int i = 0; i < dof; ++i) {
    SpatialJoint joint;
    joint.origin_xyz = Vector3(uniform(generator, -0.3, 0.3), uniform(generator, -0.3, 0.3),
                               uniform(generator, -0.3, 0.3));
    joint.origin_rpy = Vector3(uniform(generator, -kPi, kPi), uniform(generator, -kPi, kPi),
                               uniform(generator, -kPi, kPi));
    joint.axis = random_unit(generator);
    joint.mass = 1.0;
    joint.inertia = 0.01 * Matrix3::Identity();
    joints.push_back(joint);
  }
  return joints;
}

SpatialFrame random_tcp(std::mt19937& generator) {
  SpatialFrame tcp;
  tcp.xyz = Vector3(uniform(generator, -0.2, 0.2), uniform(generator, -0.2, 0.2),
                    uniform(generator, -0.2, 0.2));
  return tcp;
}

// ---- Independent geometry. ---------------------------------------------------------------------

/// The end of link `link` (joint origin link + 1, or the TCP).
template <int N>
Vector3 link_end(const nsforce::SpatialRobotData<N>& data, int link, int joints) {
  return link + 1 < joints ? data.origins[static_cast<std::size_t>(link + 1)] : data.tcp_position;
}

/// Distance (m) from the segment [a, b] to the line (c, unit u), by a ternary search on the
/// convex distance along the segment (not the library's closed form).
double segment_line_distance(const Vector3& a, const Vector3& b, const Vector3& c,
                             const Vector3& u) {
  const auto distance = [&](double s) {
    const Vector3 w = a + s * (b - a) - c;
    return (w - u * u.dot(w)).norm();
  };
  double low = 0.0;
  double high = 1.0;
  for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
    const double m1 = low + (high - low) / 3.0;
    const double m2 = high - (high - low) / 3.0;
    if (distance(m1) < distance(m2)) {
      high = m2;
    } else {
      low = m1;
    }
  }
  return std::min({distance(0.0), distance(1.0), distance(0.5 * (low + high))});
}

/// The world position at (q + t dq) of the material point of link `link` that is at `point` at q.
template <int N>
std::function<Vector3(double)> material_point(const nsforce::SpatialRobot<N>& robot,
                                              const VectorX& q, const VectorX& dq, int link,
                                              const Vector3& point) {
  const nsforce::SpatialRobotData<N> data = state(robot, q, dq);
  const auto k = static_cast<std::size_t>(link);
  const Vector3 local = data.rotations[k].transpose() * (point - data.origins[k]);
  return [&robot, q, dq, k, local](double t) {
    const nsforce::SpatialRobotData<N> moved = state(robot, VectorX(q + t * dq), dq);
    return Vector3(moved.origins[k] + moved.rotations[k] * local);
  };
}

/// Velocity (m/s) of that material point by a central difference in time.
template <int N>
Vector3 point_velocity_fd(const nsforce::SpatialRobot<N>& robot, const VectorX& q,
                          const VectorX& dq, int link, const Vector3& point) {
  const auto position = material_point(robot, q, dq, link, point);
  constexpr double h = 1e-6;
  return (position(h) - position(-h)) / (2.0 * h);
}

// ---- Hand computations. ------------------------------------------------------------------------

// Three joints along x at q = 0: origins (0,0,0), (1,0,0), (2,0,0), TCP (2.5,0,0); axes z, y, y.
// A pole along y through (1.5, 0, 0.1), radius 0.05; link 1's capsule (radius 0.08) has its
// closest point (1.5, 0, 0) at 0.1 from the axis: pen = 0.05 + 0.08 - 0.1 = 0.03 m, normal
// (0, 0, -1). Point velocity at dq = (0.3, 1, 5): joint 0 gives z x (1.5,0,0) 0.3 = (0, 0.45, 0),
// joint 1 gives y x (0.5,0,0) 1 = (0, 0, -0.5), joint 2 (after link 1) nothing (it would add
// y x (-0.5,0,0) 5 = (0, 0, 2.5)); n . v = 0.5 m/s.
// fn = 2e4 0.03 - 20 0.5 = 590 N; f = (0, 0, -590). tau_0 = z . ((1.5,0,0) x f) = 0, tau_1 =
// y . ((0.5,0,0) x f) = 0.5 590 = 295, tau_2 = 0.
TEST(spatial_environment, capsule_pressed_into_a_pole_by_hand) {
  const Robot robot = chain({{Vector3::Zero(), Vector3::UnitZ()},
                             {Vector3(1, 0, 0), Vector3::UnitY()},
                             {Vector3(1, 0, 0), Vector3::UnitY()}},
                            Vector3(0.5, 0, 0));
  const SpatialEnvironment environment = poles_only(
      {0.02, 0.08, 0.08}, {make_pole(Vector3(1.5, 0, 0.1), Vector3(0, 3, 0), 0.05, 2e4, 20.0)});
  VectorX dq(3);
  dq << 0.3, 1.0, 5.0;
  const Forces forces = evaluate(environment, robot, zeros(3), dq);
  REQUIRE(forces.link_contact_count == 1U);
  const nsforce::SpatialLinkContact& contact = forces.link_contacts[0];
  CHECK_EQ(contact.pole, 0);
  CHECK_EQ(contact.link, 1);
  EXPECT_EIGEN_NEAR(contact.point, Vector3(1.5, 0, 0), 1e-15);
  EXPECT_EIGEN_NEAR(contact.normal, Vector3(0, 0, -1), 1e-15);
  CHECK_NEAR(contact.penetration, 0.03, 1e-15);
  EXPECT_EIGEN_NEAR(contact.force, Vector3(0, 0, -590), 1e-13);
  EXPECT_EIGEN_NEAR(forces.pole_forces[0], Vector3(0, 0, -590), 1e-13);
  EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, 0, -590), 1e-13);
  EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Eigen::Vector3d(0, 295, 0), 1e-13);
  CHECK(forces.pole_contact);
  CHECK(!forces.table_contact);
  CHECK(!forces.size_mismatch);
  EXPECT_EIGEN_NEAR(forces.tcp_wrench, (Eigen::Matrix<double, 6, 1>::Zero()), 0.0);
}

// Two joints: origins (0,0,0), (1,0,0), TCP (2,0,0); axes z and y. The table z > 0 side free
// (normal (0, 0, 2), normalised), tip radius 0.01: TCP on the plane, pen = 0.01 m. At dq =
// (0, 0.1): v_tcp = y x (1,0,0) 0.1 = (0, 0, -0.1), omega = (0, 0.1, 0), contact point velocity
// v_tcp + omega x (0, 0, -0.01) = (-0.001, 0, -0.1); n . v = -0.1. fn = 1e4 0.01 + 20 0.1 = 102 N
// up; contact point (2, 0, -0.01); tau_0 = 0, tau_1 = y . ((1, 0, -0.01) x (0, 0, 102)) = -102.
// The TCP exerts (0, 0, -102) N on the table, no moment about the TCP.
TEST(spatial_environment, tcp_sphere_pressed_into_the_table_by_hand) {
  const Robot robot =
      chain({{Vector3::Zero(), Vector3::UnitZ()}, {Vector3(1, 0, 0), Vector3::UnitY()}},
            Vector3(1, 0, 0));
  Table table;
  table.normal = Vector3(0, 0, 2);
  const SpatialEnvironment environment(true, table, 0.01, {}, {});
  CHECK_EQ(environment.table().normal, Vector3(0, 0, 1));
  const Forces forces = evaluate(environment, robot, zeros(2), Eigen::Vector2d(0.0, 0.1));
  CHECK(forces.table_contact);
  CHECK(!forces.pole_contact);
  CHECK_NEAR(forces.table_penetration, 0.01, 1e-17);
  EXPECT_EIGEN_NEAR(forces.table_point, Vector3(2, 0, -0.01), 1e-16);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << 0, 0, -102, 0, 0, 0;
  EXPECT_EIGEN_NEAR(forces.tcp_wrench, wrench, 1e-15);
  EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Eigen::Vector2d(0, -102), 1e-15);
}

// Friction and its moment. Axes z and x (joint 1 rolls the last link about its own length):
// origins (0,0,0), (1,0,0), TCP (2,0,0), tip radius 0.01 on the table z = 0. At dq = (0, 0.05) the
// TCP does not move but the sphere rolls: the contact point moves at omega x (0,0,-0.01) =
// (0, 5e-4, 0) m/s. fn = 1e4 0.01 = 100 N, friction mu = 0.5, v_eps = 1e-3:
// f_t = -0.5 100 tanh(0.5) (0, 1, 0) = (0, -T, 0), T = 50 tanh(0.5). f = (0, -T, 100) at
// (2, 0, -0.01): its moment about the TCP is (0,0,-0.01) x f = (-0.01 T, 0, 0). tau_0 =
// z . ((2,0,-0.01) x f) = -2 T; tau_1 = x . ((1,0,-0.01) x f) = -0.01 T, from the moment alone.
TEST(spatial_environment, table_friction_and_its_moment_by_hand) {
  const Robot robot =
      chain({{Vector3::Zero(), Vector3::UnitZ()}, {Vector3(1, 0, 0), Vector3::UnitX()}},
            Vector3(1, 0, 0));
  Table table;
  table.damping = 20.0;
  table.friction = 0.5;
  table.v_eps = 1e-3;
  const SpatialEnvironment environment(true, table, 0.01, {}, {});
  const Forces forces = evaluate(environment, robot, zeros(2), Eigen::Vector2d(0.0, 0.05));
  const double t = 50.0 * std::tanh(0.5);
  Eigen::Matrix<double, 6, 1> wrench;
  wrench << 0, t, -100, 0.01 * t, 0, 0;
  EXPECT_EIGEN_NEAR(forces.tcp_wrench, wrench, 1e-14);
  EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Eigen::Vector2d(-2.0 * t, -0.01 * t), 1e-14);
  CHECK_NEAR(forces.joint_torque(1), -0.01 * t, 1e-14);
  // No tangential velocity: no friction (and no NaN from v_t / |v_t|).
  const Forces still = evaluate(environment, robot, zeros(2), zeros(2));
  wrench << 0, 0, -100, 0, 0, 0;
  EXPECT_EIGEN_NEAR(still.tcp_wrench, wrench, 1e-15);
  CHECK(still.joint_torque.allFinite());
}

// ---- The shared-point rule. --------------------------------------------------------------------

// Origins (0,0,0), (0.5,0,0), (1,0,0), TCP (1.5,0,0). A vertical pole through (0.5, 0.1, 0),
// radius 0.06: the closest point of links 0 and 1 is their shared origin (0.5, 0, 0), at 0.1.
Robot three_links() {
  return chain({{Vector3::Zero(), Vector3::UnitZ()},
                {Vector3(0.5, 0, 0), Vector3::UnitY()},
                {Vector3(0.5, 0, 0), Vector3::UnitZ()}},
               Vector3(0.5, 0, 0));
}

TEST(spatial_environment, two_capsules_sharing_the_touched_origin_give_one_contact) {
  const Robot robot = three_links();
  const Pole pole = make_pole(Vector3(0.5, 0.1, 0), Vector3::UnitZ(), 0.06);
  struct Case {
    std::vector<double> radii;
    int link;       // the link counted
    double normal;  // fn = 2e4 (0.06 + max radius - 0.1)
  };
  const Case cases[] = {
      {{0.05, 0.05, 0.05}, 0, 200.0},  // equal radii: the earlier link, as in the planar model
      {{0.03, 0.05, 0.05}, 1, 200.0},  // the larger radius, the deeper surface
      {{0.05, 0.03, 0.03}, 0, 200.0},
  };
  for (const Case& c : cases) {
    SCOPED_CONTEXT("radii ", c.radii[0], ", ", c.radii[1]);
    const Forces forces = evaluate(poles_only(c.radii, {pole}), robot, zeros(3), zeros(3));
    REQUIRE(forces.link_contact_count == 1U);
    CHECK_EQ(forces.link_contacts[0].link, c.link);
    EXPECT_EIGEN_NEAR(forces.link_contacts[0].point, Vector3(0.5, 0, 0), 1e-16);
    EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, -c.normal, 0), 1e-12);
    // tau_0 = z . ((0.5,0,0) x (0,-fn,0)) = -0.5 fn; joint 1 sits at the point, joint 2 after it.
    EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Vector3(-0.5 * c.normal, 0, 0), 1e-12);
  }
}

// Panda-like: origins (0,0,0), (0.5,0,0), (0.5,0,0), (1,0,0), TCP (1.5,0,0): link 1 has zero
// length (a sphere at (0.5,0,0)), between link 0's end and link 2's start. Every radius case gives
// one contact at the shared point, of the largest radius there.
TEST(spatial_environment, a_zero_length_capsule_between_two_gives_one_contact) {
  const Robot robot = chain({{Vector3::Zero(), Vector3::UnitZ()},
                             {Vector3(0.5, 0, 0), Vector3::UnitY()},
                             {Vector3::Zero(), Vector3::UnitX()},
                             {Vector3(0.5, 0, 0), Vector3::UnitZ()}},
                            Vector3(0.5, 0, 0));
  const Pole pole = make_pole(Vector3(0.5, 0.1, 0), Vector3::UnitZ(), 0.06);
  struct Case {
    std::vector<double> radii;
    int link;
  };
  const Case cases[] = {
      {{0.05, 0.05, 0.05, 0.05}, 0},  // all equal: the earliest
      {{0.03, 0.07, 0.05, 0.05}, 1},  // the sphere is the largest
      {{0.05, 0.03, 0.07, 0.05}, 2},  // the small sphere between two larger capsules
      {{0.07, 0.03, 0.05, 0.05}, 0},
      {{0.045, 0.02, 0.045, 0.09}, 0},  // link 3 does not reach the point: not a competitor
  };
  for (const Case& c : cases) {
    SCOPED_CONTEXT("radii ", c.radii[0], ", ", c.radii[1], ", ", c.radii[2]);
    const Forces forces = evaluate(poles_only(c.radii, {pole}), robot, zeros(4), zeros(4));
    REQUIRE(forces.link_contact_count == 1U);
    const nsforce::SpatialLinkContact& contact = forces.link_contacts[0];
    CHECK_EQ(contact.link, c.link);
    const double radius = c.radii[static_cast<std::size_t>(c.link)];
    const double normal = 2e4 * (0.06 + radius - 0.1);
    CHECK_NEAR(contact.penetration, 0.06 + radius - 0.1, 1e-16);
    EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, -normal, 0), 1e-12);
    Eigen::Vector4d torque(-0.5 * normal, 0, 0, 0);
    EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), torque, 1e-12);
  }
}

TEST(spatial_environment, a_pole_at_a_segment_middle_gives_that_contact) {
  // The vertical pole through (0.25, 0.1, 0) touches link 0 at its middle; links 1 and 2 are far.
  const Robot robot = three_links();
  const Forces forces = evaluate(
      poles_only({0.05, 0.05, 0.05}, {make_pole(Vector3(0.25, 0.1, 0), Vector3(0, 0, -1), 0.06)}),
      robot, zeros(3), zeros(3));
  REQUIRE(forces.link_contact_count == 1U);
  CHECK_EQ(forces.link_contacts[0].link, 0);
  EXPECT_EIGEN_NEAR(forces.link_contacts[0].point, Vector3(0.25, 0, 0), 1e-16);
  EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, -200, 0), 1e-12);
  EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Vector3(-50, 0, 0), 1e-12);
}

TEST(spatial_environment, a_pole_parallel_to_the_links_touches_each_at_its_middle) {
  // The pole along x through (0, 0.1, 0): every link at 0.1 from its axis, pen 0.01 m, 200 N on
  // each, at the segments' midpoints (0.25, 0.75, 1.25); tau_0 = -0.5 sum x_c fn = -225, joint 1
  // (axis y) nothing from forces along y... y . (r x (0,-200,0)) = 0; joint 2 (z at x = 1):
  // -0.25 200 = -50.
  const Robot robot = three_links();
  const SpatialEnvironment environment =
      poles_only({0.05, 0.05, 0.05}, {make_pole(Vector3(0, 0.1, 0), Vector3::UnitX(), 0.06)});
  const Forces forces = evaluate(environment, robot, zeros(3), zeros(3));
  REQUIRE(forces.link_contact_count == 3U);
  const double middles[] = {0.25, 0.75, 1.25};
  for (int i = 0; i < 3; ++i) {
    const nsforce::SpatialLinkContact& contact = forces.link_contacts[static_cast<std::size_t>(i)];
    CHECK_EQ(contact.link, i);
    EXPECT_EIGEN_NEAR(contact.point, Vector3(middles[i], 0, 0), 1e-15);
    EXPECT_EIGEN_NEAR(contact.force, Vector3(0, -200, 0), 1e-12);
  }
  EXPECT_EIGEN_NEAR(VectorX(forces.joint_torque), Vector3(-450, 0, -50), 1e-12);
  // Tilted by 1e-6 rad either way in the x-y plane, the contacts go to the segments' nearer ends
  // and the total force stays 600 N to within the 1e-6 m change of distance (no contact dropped).
  for (const double tilt : {1e-6, -1e-6}) {
    SCOPED_CONTEXT("tilt ", tilt);
    const SpatialEnvironment tilted =
        poles_only({0.05, 0.05, 0.05}, {make_pole(Vector3(0.75, 0.1, 0), Vector3(1, tilt, 0),
                                                  0.06)});  // pivot at the middle
    const Forces f = evaluate(tilted, robot, zeros(3), zeros(3));
    CHECK_EQ(f.link_contact_count, 3U);
    CHECK_NEAR(f.pole_force(1), -600.0, 2e4 * 3 * 1e-6);
  }
}

TEST(spatial_environment, nothing_far_away) {
  const Robot robot = three_links();
  Table table;
  table.point = Vector3(0, 0, -1);  // the TCP is 1 m above
  table.friction = 0.3;
  const SpatialEnvironment environment(
      true, table, 0.05, {0.05, 0.05, 0.05},
      {make_pole(Vector3(0.5, 2.0, 0), Vector3::UnitZ(), 0.06, 2e4, 20.0),
       make_pole(Vector3(0, 0, 3.0), Vector3::UnitX(), 0.5)});
  const Forces forces = evaluate(environment, robot, zeros(3), Vector3(1, -2, 3));
  CHECK(!forces.table_contact);
  CHECK(!forces.pole_contact);
  CHECK(!forces.size_mismatch);
  CHECK_EQ(forces.link_contact_count, 0U);
  CHECK(forces.joint_torque.isZero(0.0));
  CHECK(forces.tcp_wrench.isZero(0.0));
  CHECK(forces.pole_force.isZero(0.0));
  CHECK(forces.pole_forces[0].isZero(0.0) && forces.pole_forces[1].isZero(0.0));
  CHECK_EQ(forces.table_penetration, 0.0);
}

// ---- Energy and velocities on random chains. ---------------------------------------------------

/// A random environment in contact with `robot` at (q, dq): a table under the TCP (pressed in by
/// 2 to 10 mm) and three poles, each pressed 2 to 10 mm into the middle part of a random link.
template <int N>
SpatialEnvironment random_contact(std::mt19937& generator, const nsforce::SpatialRobot<N>& robot,
                                  const VectorX& q, double damping, double friction) {
  const int n = robot.joint_count();
  const nsforce::SpatialRobotData<N> data = state(robot, q, zeros(n));
  std::vector<double> radii;
  for (int i = 0; i < n; ++i) radii.push_back(uniform(generator, 0.02, 0.06));
  std::vector<Pole> poles;
  while (poles.size() < 3) {
    const int link = std::uniform_int_distribution<int>(0, n - 1)(generator);
    const Vector3 start = data.origins[static_cast<std::size_t>(link)];
    const Vector3 end = link_end(data, link, n);
    if ((end - start).norm() < 0.05) continue;
    const Vector3 point = start + uniform(generator, 0.2, 0.8) * (end - start);
    const Vector3 axis = random_unit(generator);
    Vector3 normal = random_unit(generator);
    normal = (normal - axis * axis.dot(normal)).normalized();
    const double radius = uniform(generator, 0.02, 0.08);
    const double depth = uniform(generator, 0.002, 0.01);
    const double distance = radius + radii[static_cast<std::size_t>(link)] - depth;
    poles.push_back(make_pole(point - distance * normal + uniform(generator, -1, 1) * axis,
                              uniform(generator, 0.5, 2.0) * axis, radius,
                              uniform(generator, 1e4, 3e4), damping));
  }
  Table table;
  const double tip = uniform(generator, 0.0, 0.03);
  table.normal = random_unit(generator);
  table.point = data.tcp_position - (tip - uniform(generator, 0.002, 0.01)) * table.normal;
  table.stiffness = uniform(generator, 5e3, 2e4);
  table.damping = damping;
  table.friction = friction;
  table.v_eps = 0.05;
  return SpatialEnvironment(true, table, tip, radii, poles);
}

/// V(q) = sum over the contacts found at q0 of 1/2 k pen(q)^2 (pen from segment_line_distance),
/// plus the table's 1/2 k pen(q)^2.
template <int N>
double spring_energy(const SpatialEnvironment& environment, const nsforce::SpatialRobot<N>& robot,
                     const nsforce::SpatialContactForces<N>& at_q0, const VectorX& q) {
  const int n = robot.joint_count();
  const nsforce::SpatialRobotData<N> data = state(robot, q, zeros(n));
  double energy = 0.0;
  for (std::size_t c = 0; c < at_q0.link_contact_count; ++c) {
    const nsforce::SpatialLinkContact& contact = at_q0.link_contacts[c];
    const Pole& pole = environment.poles()[static_cast<std::size_t>(contact.pole)];
    const double distance =
        segment_line_distance(data.origins[static_cast<std::size_t>(contact.link)],
                              link_end(data, contact.link, n), pole.point, pole.axis);
    const double pen =
        pole.radius + environment.link_radii()[static_cast<std::size_t>(contact.link)] - distance;
    energy += 0.5 * pole.stiffness * pen * pen;
  }
  const Table& table = environment.table();
  const double pen = environment.tip_radius() - table.normal.dot(data.tcp_position - table.point);
  if (pen > 0.0) energy += 0.5 * table.stiffness * pen * pen;
  return energy;
}

/// joint_torque = -dV/dq (central differences) at random contact states; returns the worst error
/// relative to the torque's norm.
template <int N>
double virtual_work_check(const nsforce::SpatialRobot<N>& robot, std::mt19937& generator,
                          int states) {
  const int n = robot.joint_count();
  double worst = 0.0;
  int contacts = 0;
  for (int sample = 0; sample < states; ++sample) {
    SCOPED_CONTEXT("joints ", n, ", state ", sample);
    const VectorX q = random_vector(generator, n, -kPi, kPi);
    const SpatialEnvironment environment = random_contact(generator, robot, q, 0.0, 0.0);
    const nsforce::SpatialContactForces<N> forces =
        evaluate(environment, robot, q, random_vector(generator, n, -1, 1));
    CHECK(forces.table_contact);
    CHECK(forces.pole_contact);
    contacts += static_cast<int>(forces.link_contact_count);
    // The library's penetrations agree with the distances found here.
    const nsforce::SpatialRobotData<N> data = state(robot, q, zeros(n));
    for (std::size_t c = 0; c < forces.link_contact_count; ++c) {
      const nsforce::SpatialLinkContact& contact = forces.link_contacts[c];
      const Pole& pole = environment.poles()[static_cast<std::size_t>(contact.pole)];
      const double distance =
          segment_line_distance(data.origins[static_cast<std::size_t>(contact.link)],
                                link_end(data, contact.link, n), pole.point, pole.axis);
      CHECK_NEAR(contact.penetration,
                 pole.radius + environment.link_radii()[static_cast<std::size_t>(contact.link)] -
                     distance,
                 1e-12);
    }
    VectorX gradient(n);
    constexpr double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      VectorX plus = q;
      VectorX minus = q;
      plus(j) += h;
      minus(j) -= h;
      gradient(j) = (spring_energy(environment, robot, forces, plus) -
                     spring_energy(environment, robot, forces, minus)) /
                    (2.0 * h);
    }
    const VectorX torque(forces.joint_torque);
    EXPECT_EIGEN_NEAR(torque, VectorX(-gradient), 1e-6);
    worst = std::max(worst, (torque + gradient).norm() / std::max(1.0, torque.norm()));
  }
  CHECK(contacts >= states);  // every state has contacts on links, not only the table
  return worst;
}

TEST(spatial_environment, joint_torque_is_minus_the_spring_energy_gradient) {
  std::mt19937 generator(2024);
  double worst = 0.0;
  for (const int dof : {6, 7}) {
    const Robot robot(random_joints(generator, dof), random_tcp(generator));
    worst = std::max(worst, virtual_work_check(robot, generator, 30));
  }
  const nsforce::SpatialRobot<7> fixed(random_joints(generator, 7), random_tcp(generator));
  worst = std::max(worst, virtual_work_check(fixed, generator, 30));
  worst = std::max(worst, virtual_work_check(nsforce::SpatialRobot<7>::panda(), generator, 30));
  std::printf("    worst |tau + dV/dq| / max(1, |tau|) = %.3g\n", worst);
}

/// Damping and friction: at random states, each link contact's force is
/// `max(0, k pen - b n . v) n` with v the material point's velocity by finite differences, and
/// the table's force is the normal law plus `-mu fn tanh(|v_t| / v_eps) v_t / |v_t|`, its torque
/// `J_c^T f` with J_c the material point's Jacobian by finite differences (which checks the moment
/// of the offset contact point). Returns the worst relative error.
template <int N>
double velocity_check(const nsforce::SpatialRobot<N>& robot, std::mt19937& generator, int states) {
  const int n = robot.joint_count();
  double worst = 0.0;
  for (int sample = 0; sample < states; ++sample) {
    SCOPED_CONTEXT("joints ", n, ", state ", sample);
    const VectorX q = random_vector(generator, n, -kPi, kPi);
    const VectorX dq = random_vector(generator, n, -0.5, 0.5);
    const SpatialEnvironment environment = random_contact(generator, robot, q, 20.0, 0.4);
    const nsforce::SpatialContactForces<N> forces = evaluate(environment, robot, q, dq);
    for (std::size_t c = 0; c < forces.link_contact_count; ++c) {
      const nsforce::SpatialLinkContact& contact = forces.link_contacts[c];
      const Pole& pole = environment.poles()[static_cast<std::size_t>(contact.pole)];
      const Vector3 v = point_velocity_fd(robot, q, dq, contact.link, contact.point);
      const double fn = std::max(0.0, pole.stiffness * contact.penetration -
                                          pole.damping * contact.normal.dot(v));
      EXPECT_EIGEN_NEAR(contact.force, Vector3(fn * contact.normal), 1e-8);
      worst = std::max(worst, (contact.force - fn * contact.normal).norm() / std::max(1.0, fn));
    }
    // The table alone (the poles' torques would hide its share of joint_torque).
    const SpatialEnvironment table_only(true, environment.table(), environment.tip_radius(), {},
                                        {});
    const nsforce::SpatialContactForces<N> table = evaluate(table_only, robot, q, dq);
    REQUIRE(table.table_penetration > 0.0);
    const Table& t = environment.table();
    const Vector3 v = point_velocity_fd(robot, q, dq, n - 1, table.table_point);
    const double fn =
        std::max(0.0, t.stiffness * table.table_penetration - t.damping * t.normal.dot(v));
    const Vector3 vt = v - t.normal * t.normal.dot(v);
    const Vector3 expected =
        fn * t.normal - t.friction * fn * std::tanh(vt.norm() / t.v_eps) * vt / vt.norm();
    const Vector3 on_robot = -table.tcp_wrench.template head<3>();
    EXPECT_EIGEN_NEAR(on_robot, expected, 1e-8);
    // The moment about the TCP, and the torque through the contact point's own Jacobian.
    const nsforce::SpatialRobotData<N> data = state(robot, q, dq);
    EXPECT_EIGEN_NEAR(Vector3(-table.tcp_wrench.template tail<3>()),
                      nsforce::spatial::cross(table.table_point - data.tcp_position, on_robot),
                      1e-12);
    MatrixX jacobian(3, n);
    for (int j = 0; j < n; ++j) {
      VectorX unit = VectorX::Zero(n);
      unit(j) = 1.0;
      jacobian.col(j) = point_velocity_fd(robot, q, unit, n - 1, table.table_point);
    }
    const VectorX torque(table.joint_torque);
    EXPECT_EIGEN_NEAR(torque, VectorX(jacobian.transpose() * on_robot), 1e-8);
    worst = std::max(worst, (expected - on_robot).norm() / std::max(1.0, fn));
    worst = std::max(worst, (torque - jacobian.transpose() * on_robot).norm() /
                                std::max(1.0, torque.norm()));
  }
  return worst;
}

TEST(spatial_environment, damping_and_friction_use_the_contact_point_velocity) {
  std::mt19937 generator(77);
  double worst = 0.0;
  const Robot robot(random_joints(generator, 6), random_tcp(generator));
  worst = std::max(worst, velocity_check(robot, generator, 20));
  const nsforce::SpatialRobot<7> fixed(random_joints(generator, 7), random_tcp(generator));
  worst = std::max(worst, velocity_check(fixed, generator, 20));
  std::printf("    worst relative force/torque error = %.3g\n", worst);
}

// ---- The Panda. --------------------------------------------------------------------------------

TEST(spatial_environment, panda_elbow_touches_a_vertical_pole) {
  const auto panda = nsforce::SpatialRobot<7>::panda();
  VectorX q(7);
  q << 0.0, 0.8, 0.0, -1.0, 0.0, 1.8, 0.785;
  const nsforce::SpatialRobotData<7> data = state(panda, q, zeros(7));
  // The elbow is joint 4's origin (index 3), where link 2 ends and link 3 (the forearm) starts;
  // the arm lies in the x-z plane. A vertical pole of radius 0.03, 0.08 m beside the forearm
  // (+y), 0.05 m past the elbow: the forearm's 0.06 m capsule penetrates it by 0.01 m there, and
  // no other capsule reaches it (link 2's end, the elbow, is sqrt(0.05^2 + 0.08^2) = 0.094 m away).
  const Vector3 elbow = data.origins[3];
  const Vector3 forearm = (data.origins[4] - elbow).normalized();
  const Vector3 beside = elbow + 0.05 * forearm + Vector3(0, 0.08, 0);
  const SpatialEnvironment environment(false, Table{}, 0.0, std::vector<double>(7, 0.06),
                                       {make_pole(beside, Vector3::UnitZ(), 0.03, 2e4, 20.0)});
  const nsforce::SpatialContactForces<7> forces = evaluate(environment, panda, q, zeros(7));
  CHECK(forces.pole_contact);
  REQUIRE(forces.link_contact_count == 1U);
  const nsforce::SpatialLinkContact& contact = forces.link_contacts[0];
  CHECK_EQ(contact.link, 3);
  EXPECT_EIGEN_NEAR(contact.point, Vector3(beside - Vector3(0, 0.08, 0)), 1e-12);
  EXPECT_EIGEN_NEAR(contact.normal, Vector3(0, -1, 0), 1e-12);  // away from the pole
  CHECK_NEAR(contact.penetration, 0.01, 1e-12);
  EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, -200, 0), 1e-9);
  // Joint 0's axis is vertical through the origin: tau_0 = z . (p x f) = -200 x_p. Joints 4 to 6
  // come after the forearm: no torque.
  CHECK_NEAR(forces.joint_torque(0), -200.0 * contact.point(0), 1e-9);
  CHECK_EQ(forces.joint_torque.tail<3>(), Vector3::Zero());
  std::printf(
      "    panda: contact on link %d at (%.4f, %.4f, %.4f), tau = (%.2f, %.2f, %.2f, %.2f)\n",
      contact.link, contact.point(0), contact.point(1), contact.point(2), forces.joint_torque(0),
      forces.joint_torque(1), forces.joint_torque(2), forces.joint_torque(3));
}

TEST(spatial_environment, panda_pole_at_the_elbow_itself_gives_one_contact) {
  // The same pose, the pole 0.08 m beside the elbow origin itself, perpendicular to the forearm
  // there: the closest points of link 2 (its end) and link 3 (its start) are the elbow, up to
  // round-off; one contact, pen 0.01 m, 200 N, on link 2 (equal radii: the earlier link).
  const auto panda = nsforce::SpatialRobot<7>::panda();
  VectorX q(7);
  q << 0.0, 0.8, 0.0, -1.0, 0.0, 1.8, 0.785;
  const nsforce::SpatialRobotData<7> data = state(panda, q, zeros(7));
  const Vector3 elbow = data.origins[3];
  const SpatialEnvironment environment(
      false, Table{}, 0.0, std::vector<double>(7, 0.06),
      {make_pole(elbow + Vector3(0, 0.08, 0), Vector3::UnitZ(), 0.03, 2e4, 20.0)});
  const nsforce::SpatialContactForces<7> forces = evaluate(environment, panda, q, zeros(7));
  REQUIRE(forces.link_contact_count == 1U);
  CHECK_EQ(forces.link_contacts[0].link, 2);
  EXPECT_EIGEN_NEAR(forces.link_contacts[0].point, elbow, 1e-15);
  EXPECT_EIGEN_NEAR(forces.pole_force, Vector3(0, -200, 0), 1e-9);
}

// ---- Validation and sizes. ---------------------------------------------------------------------

TEST(spatial_environment, every_field_is_refused_by_name) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> radii = {0.05, 0.05, 0.05, 0.05};
  const std::vector<Pole> poles = {Pole{}, Pole{}};
  const auto build_table = [&](const std::function<void(Table&)>& change) {
    Table table;
    change(table);
    return SpatialEnvironment(true, table, 0.0, radii, poles);
  };
  const auto build_pole = [&](const std::function<void(Pole&)>& change) {
    std::vector<Pole> p = poles;
    change(p[1]);
    return SpatialEnvironment(true, Table{}, 0.0, radii, p);
  };
  CHECK_NOTHROW(SpatialEnvironment(true, Table{}, 0.0, radii, poles));
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.point(0) = nan; }), std::invalid_argument,
                    "table.point[0] must be finite, got nan");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.normal(1) = inf; }), std::invalid_argument,
                    "table.normal[1] must be finite, got inf");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.normal.setZero(); }), std::invalid_argument,
                    "table.normal must be non-zero");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.stiffness = -1.0; }), std::invalid_argument,
                    "table.stiffness must be finite and non-negative, got -1");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.damping = nan; }), std::invalid_argument,
                    "table.damping must be finite and non-negative, got nan");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.friction = -0.1; }), std::invalid_argument,
                    "table.friction must be finite and non-negative, got -0.1");
  CHECK_THROWS_WITH(build_table([&](Table& t) { t.v_eps = 0.0; }), std::invalid_argument,
                    "table.v_eps must be positive and finite, got 0");
  // Without a table, its fields are not looked at (as the planar wall's).
  Table broken;
  broken.normal.setZero();
  CHECK_NOTHROW(SpatialEnvironment(false, broken, 0.0, radii, poles));
  CHECK_THROWS_WITH(SpatialEnvironment(true, Table{}, -0.01, radii, poles), std::invalid_argument,
                    "tip_radius must be finite and non-negative, got -0.01");
  CHECK_THROWS_WITH(SpatialEnvironment(true, Table{}, inf, radii, poles), std::invalid_argument,
                    "tip_radius must be finite and non-negative, got inf");
  CHECK_THROWS_WITH(SpatialEnvironment(true, Table{}, 0.0, {0.05, 0.05, 0.05, -1.0}, poles),
                    std::invalid_argument, "link_radii[3] must be finite and non-negative, got -1");
  CHECK_THROWS_WITH(SpatialEnvironment(true, Table{}, 0.0, {0.05, nan}, poles),
                    std::invalid_argument,
                    "link_radii[1] must be finite and non-negative, got nan");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.point(2) = nan; }), std::invalid_argument,
                    "poles[1].point[2] must be finite, got nan");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.axis(0) = -inf; }), std::invalid_argument,
                    "poles[1].axis[0] must be finite, got -inf");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.axis.setZero(); }), std::invalid_argument,
                    "poles[1].axis must be non-zero");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.radius = 0.0; }), std::invalid_argument,
                    "poles[1].radius must be positive and finite, got 0");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.stiffness = -2e4; }), std::invalid_argument,
                    "poles[1].stiffness must be finite and non-negative, got -20000");
  CHECK_THROWS_WITH(build_pole([&](Pole& p) { p.damping = inf; }), std::invalid_argument,
                    "poles[1].damping must be finite and non-negative, got inf");
  // Axes are stored normalised.
  const SpatialEnvironment e = build_pole([&](Pole& p) { p.axis = Vector3(0, 0, -4); });
  CHECK_EQ(e.poles()[1].axis, Vector3(0, 0, -1));
}

TEST(spatial_environment, a_size_mismatch_evaluates_nothing) {
  const Robot robot = three_links();
  const Pole pole = make_pole(Vector3(0.25, 0.1, 0), Vector3::UnitZ(), 0.06);
  Table table;
  table.point = Vector3(0, 0, 0.01);
  // Four link radii for a three-joint arm (the pole touches link 0, the table the TCP).
  const SpatialEnvironment four(true, table, 0.0, {0.05, 0.05, 0.05, 0.05}, {pole});
  const Forces forces = evaluate(four, robot, zeros(3), zeros(3));
  CHECK(forces.size_mismatch);
  CHECK(!forces.table_contact && !forces.pole_contact);
  CHECK(forces.joint_torque.isZero(0.0));
  CHECK_EQ(forces.joint_torque.size(), 3);
  CHECK(forces.tcp_wrench.isZero(0.0));
  // Forces made for another environment (no poles) are refused the same way.
  const SpatialEnvironment three(true, table, 0.0, {0.05, 0.05, 0.05}, {pole});
  const Data data = state(robot, zeros(3), zeros(3));
  Forces other = SpatialEnvironment().make_forces<kRuntime>(3);
  three.evaluate(robot, data, other);
  CHECK(other.size_mismatch);
  CHECK(other.joint_torque.isZero(0.0));
  Forces right = three.make_forces<kRuntime>(3);
  three.evaluate(robot, data, right);
  CHECK(!right.size_mismatch);
  CHECK(right.table_contact && right.pole_contact);
  // Without poles the link radii are not needed: the table works for any arm.
  const SpatialEnvironment table_only(true, table, 0.0, {}, {});
  Forces t = table_only.make_forces<kRuntime>(3);
  table_only.evaluate(robot, data, t);
  CHECK(!t.size_mismatch);
  CHECK(t.table_contact);
}

// ---- No allocation. ----------------------------------------------------------------------------

/// evaluate() at `states` random contact states of `robot`, with Eigen's allocation forbidden
/// (an Eigen allocation aborts) and operator new counted: returns the count.
template <int N>
std::uint64_t evaluate_allocations(const nsforce::SpatialRobot<N>& robot, std::mt19937& generator,
                                   int states, std::size_t& contacts) {
  const int n = robot.joint_count();
  std::uint64_t total = 0;
  for (int sample = 0; sample < states; ++sample) {
    const VectorX q = random_vector(generator, n, -kPi, kPi);
    const VectorX dq = random_vector(generator, n, -1, 1);
    const SpatialEnvironment environment = random_contact(generator, robot, q, 20.0, 0.4);
    const nsforce::SpatialRobotData<N> data = state(robot, q, dq);
    nsforce::SpatialContactForces<N> forces = environment.template make_forces<N>(n);
    const std::uint64_t before = g_news.load();
    Eigen::internal::set_is_malloc_allowed(false);
    environment.evaluate(robot, data, forces);
    environment.evaluate(robot, data, forces);
    Eigen::internal::set_is_malloc_allowed(true);
    total += g_news.load() - before;
    contacts += forces.link_contact_count;
    CHECK(forces.table_contact);
  }
  return total;
}

TEST(spatial_environment, evaluate_does_not_allocate) {
  std::mt19937 generator(5);
  std::size_t contacts = 0;
  const auto panda = nsforce::SpatialRobot<7>::panda();
  const auto runtime_panda = Robot::panda();
  const Robot runtime6(random_joints(generator, 6), random_tcp(generator));
  CHECK_EQ(evaluate_allocations(panda, generator, 20, contacts), 0U);
  CHECK_EQ(evaluate_allocations(runtime_panda, generator, 20, contacts), 0U);
  CHECK_EQ(evaluate_allocations(runtime6, generator, 20, contacts), 0U);
  CHECK(contacts >= 60U);
  // The mismatch path too (a 6-joint arm, radii for 7).
  const SpatialEnvironment environment =
      random_contact(generator, runtime_panda, random_vector(generator, 7, -1, 1), 20, 0);
  const Data data = state(runtime6, zeros(6), zeros(6));
  Forces forces = environment.make_forces<kRuntime>(6);
  const std::uint64_t before = g_news.load();
  Eigen::internal::set_is_malloc_allowed(false);
  environment.evaluate(runtime6, data, forces);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_EQ(g_news.load() - before, 0U);
  CHECK(forces.size_mismatch);
  // The counter counts (a control).
  const std::uint64_t control = g_news.load();
  const std::vector<double>* allocated = new std::vector<double>(3, 1.0);
  CHECK(g_news.load() - control >= 2U);
  delete allocated;
}

}  // namespace
