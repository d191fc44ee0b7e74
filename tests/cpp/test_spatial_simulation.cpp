// Checks of nsforce/spatial_simulation.hpp (docs/method.md#the-spatial-closed-loop): the Panda
// holding its pose (and, with the position task, its position) in free space with the model
// the controller shares with the plant, the log's rows at the controller instants; a press into
// the table that settles where the law's task-space balance `Kp (x_d - x) + Kf (F_d - F_E) = 0`
// and the table's `F = k pen` both hold (10 N at 1 mm: numbers worked out in the test); an early
// stop marked diverged; the PoseTrajectory overload, which runs the reference() (pose) or
// position_reference() (position) of the path it holds and refuses a bad path by name; the
// refused settings and sizes; and a loop that allocates nothing (Eigen's
// guard, force-included realtime_eigen_assert.hpp: see tests/cpp/CMakeLists.txt).
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "check.hpp"
#include "nsforce/pose_trajectory.hpp"
#include "nsforce/spatial_simulation.hpp"

namespace {

using nsforce::kRuntimeJoints;
using nsforce::SpatialRobot;
using Vector6 = Eigen::Matrix<double, 6, 1>;
template <int N, int M>
using Controller = nsforce::RobotTaskController<SpatialRobot, N, M>;

/// The Panda's ready pose (rad).
nsforce::VectorN<7> ready_pose() {
  nsforce::VectorN<7> q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  return q;
}

/// The TCP pose at q as a constant reference of the pose (M = 6) or position (M = 3) task, F_d
/// `force` (its first M entries).
template <int M>
nsforce::TaskReferenceOf<M> hold_reference(const SpatialRobot<7>& robot,
                                           const nsforce::VectorN<7>& q, const Vector6& force) {
  nsforce::TaskReferenceOf<M> reference;
  reference.position = robot.tcp_position(q);
  if constexpr (M == 6) reference.orientation = robot.tcp_rotation(q);
  reference.force = force.head<M>();
  return reference;
}

nsforce::SimulationSettings settings_for(double duration) {
  nsforce::SimulationSettings settings;
  settings.duration = duration;
  settings.control_period = 1e-3;
  return settings;
}

template <int M>
void check_free_space_hold() {
  const SpatialRobot<7> robot = SpatialRobot<7>::panda();
  const nsforce::VectorN<7> q0 = ready_pose();
  const auto reference = hold_reference<M>(robot, q0, Vector6::Zero());
  Controller<7, M> controller(robot, nsforce::ControllerGainsOf<M>{}, nsforce::SecondaryTaskOf<M>{},
                              M == 6 ? nsforce::pose_task_options<7>()
                                     : nsforce::ControllerOptions<7>{});
  nsforce::SpatialPlant<7> plant(robot, nsforce::SpatialEnvironment{}, 1e-4);
  nsforce::SpatialSimulationLog<7> log;
  nsforce::simulate_spatial(
      controller, plant, [&](double) { return reference; }, q0, nsforce::VectorN<7>::Zero(),
      settings_for(0.5), log);
  REQUIRE(log.samples == std::size_t{500});
  CHECK_EQ(log.plant_steps, std::size_t{5000});
  CHECK(!log.diverged);
  CHECK_EQ(log.time.size(), Eigen::Index{500});
  CHECK_NEAR(log.time(0), 0.0, 0.0);
  CHECK_NEAR(log.time(499), 0.499, 1e-12);
  EXPECT_EIGEN_NEAR(Eigen::VectorXd(log.q.row(0).transpose()), Eigen::VectorXd(q0), 0.0);
  double position_error = 0.0;
  double orientation_error = 0.0;
  for (Eigen::Index k = 0; k < log.time.size(); ++k) {
    CHECK_EQ(log.status(k), 0U);
    position_error =
        std::max(position_error, (log.tcp_position.row(k) - log.desired_position.row(k)).norm());
    orientation_error = std::max(orientation_error, log.orientation_error.row(k).norm());
    // The logged TCP is the model's at the logged q.
    const Eigen::Vector3d tcp = robot.tcp_position(nsforce::VectorN<7>(log.q.row(k).transpose()));
    EXPECT_EIGEN_NEAR(Eigen::Vector3d(log.tcp_position.row(k).transpose()), tcp, 1e-14);
  }
  // At rest on the reference, with the plant's own model: gravity is cancelled, nothing moves
  // the TCP (the null space may: the secondary task moves the elbow).
  CHECK(position_error < 1e-6);
  CHECK(orientation_error < 1e-5);
  CHECK(log.wrench.cwiseAbs().maxCoeff() == 0.0);
  CHECK(log.pole_force.cwiseAbs().maxCoeff() == 0.0);
}

}  // namespace

namespace {

/// A 5 cm move of the TCP along y from the ready pose, 10 N down (no table: the force loop only
/// sees the reference), as PoseWaypoints.
nsforce::PoseWaypoints short_move(const SpatialRobot<7>& robot) {
  nsforce::PoseWaypoints path;
  const Eigen::Vector3d start = robot.tcp_position(ready_pose());
  path.positions = {start, start + Eigen::Vector3d(0.0, 0.05, 0.0)};
  path.orientations = {robot.tcp_rotation(ready_pose()), robot.tcp_rotation(ready_pose())};
  path.ramp_time = 0.05;
  path.wait = 0.05;
  path.hold = 0.05;
  return path;
}

/// simulate_spatial with a PoseTrajectory gives, to the bit, the run with the callable that
/// evaluates the held path the way the overload documents (reference or position_reference).
template <int M>
void check_path_overload() {
  const SpatialRobot<7> robot = SpatialRobot<7>::panda();
  const nsforce::PoseWaypoints waypoints = short_move(robot);
  const nsforce::PoseTrajectory path(waypoints);
  const auto options = M == 6 ? nsforce::pose_task_options<7>() : nsforce::ControllerOptions<7>{};
  const auto run = [&](auto&& simulate) {
    Controller<7, M> controller(robot, nsforce::ControllerGainsOf<M>{},
                                nsforce::SecondaryTaskOf<M>{}, options);
    nsforce::SpatialPlant<7> plant(robot, nsforce::SpatialEnvironment{}, 5e-4);
    nsforce::SpatialSimulationLog<7> log;
    simulate(controller, plant, log);
    return log;
  };
  const auto with_path = run([&](auto& controller, auto& plant, auto& log) {
    nsforce::simulate_spatial(controller, plant, path, ready_pose(), nsforce::VectorN<7>::Zero(),
                              settings_for(0.3), log);
  });
  const auto with_callable = run([&](auto& controller, auto& plant, auto& log) {
    nsforce::simulate_spatial(
        controller, plant,
        [&](double t) {
          if constexpr (M == 6) {
            return waypoints.reference(t);
          } else {
            return waypoints.position_reference(t);
          }
        },
        ready_pose(), nsforce::VectorN<7>::Zero(), settings_for(0.3), log);
  });
  REQUIRE(with_path.samples == std::size_t{300});
  CHECK(with_path.q == with_callable.q);
  CHECK(with_path.torque == with_callable.torque);
  CHECK(with_path.desired_position == with_callable.desired_position);
  // The reference really moved (the overload did not hold the start).
  CHECK_NEAR(with_path.desired_position(299, 1) - with_path.desired_position(0, 1), 0.05, 1e-12);
}

}  // namespace

TEST(spatial_simulation, a_pose_trajectory_runs_the_pose_reference_of_its_path) {
  check_path_overload<6>();
}

TEST(spatial_simulation, a_pose_trajectory_runs_the_position_reference_for_the_position_task) {
  check_path_overload<3>();
}

TEST(spatial_simulation, a_bad_pose_trajectory_is_refused_by_name) {
  const SpatialRobot<7> robot = SpatialRobot<7>::panda();
  nsforce::PoseWaypoints waypoints = short_move(robot);
  waypoints.speed = -1.0;
  Controller<7, 6> controller(robot, nsforce::ControllerGainsOf<6>{}, nsforce::SecondaryTaskOf<6>{},
                              nsforce::pose_task_options<7>());
  nsforce::SpatialPlant<7> plant(robot, nsforce::SpatialEnvironment{}, 5e-4);
  nsforce::SpatialSimulationLog<7> log;
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, plant, nsforce::PoseTrajectory(waypoints),
                                              ready_pose(), nsforce::VectorN<7>::Zero(),
                                              settings_for(0.1), log),
                    std::invalid_argument, "path.speed");
}

TEST(spatial_simulation, the_pose_task_holds_the_panda_in_free_space) {
  check_free_space_hold<6>();
}

TEST(spatial_simulation, the_position_task_holds_the_panda_in_free_space) {
  check_free_space_hold<3>();
}

TEST(spatial_simulation, a_press_into_the_table_settles_where_law_and_contact_balance) {
  // The table 2 mm below the TCP, the reference 3 mm below it (1 mm into the table), F_d = 10 N
  // down, Kp = 2500 I, Kf = 1 on z (the planar paper's normal gains). At rest, along z, with the
  // penetration u (m): 2500 (u - 0.001) + (-10 + 1e4 u) = 0, so u = 1 mm and the force is 10 N.
  const SpatialRobot<7> robot = SpatialRobot<7>::panda();
  const nsforce::VectorN<7> q0 = ready_pose();
  Vector6 force = Vector6::Zero();
  force(2) = -10.0;
  auto reference = hold_reference<6>(robot, q0, force);
  const double table_z = reference.position(2) - 0.002;
  reference.position(2) -= 0.003;
  nsforce::Table table;
  table.point = Eigen::Vector3d(0.0, 0.0, table_z);
  table.normal = Eigen::Vector3d::UnitZ();
  table.damping = 50.0;
  const nsforce::SpatialEnvironment environment(true, table, 0.0, {}, {});
  nsforce::ControllerGainsOf<6> gains;
  gains.kf(2, 2) = 1.0;
  Controller<7, 6> controller(robot, gains, nsforce::SecondaryTaskOf<6>{},
                              nsforce::pose_task_options<7>());
  nsforce::SpatialPlant<7> plant(robot, environment, 1e-4);
  nsforce::SpatialSimulationLog<7> log;
  nsforce::simulate_spatial(
      controller, plant, [&](double) { return reference; }, q0, nsforce::VectorN<7>::Zero(),
      settings_for(2.0), log);
  REQUIRE(!log.diverged);
  const Eigen::Index last = log.time.size() - 1;
  const double z = log.tcp_position(last, 2);
  const double penetration = table_z - z;
  const double measured = log.wrench(last, 2);  // what the TCP exerts on the table (down)
  SCOPED_CONTEXT("penetration ", penetration, " m, force ", measured, " N");
  CHECK_NEAR(penetration, 0.001, 1e-6);
  CHECK_NEAR(measured, -10.0, 1e-2);
  // The table's law at rest (no damping force): F = -k pen on the z row.
  CHECK_NEAR(measured, -table.stiffness * penetration, 1e-6);
  // The law's balance on z: Kp (z_d - z) + Kf (F_d - F_E) = 0 to round-off of its terms.
  const double balance = 2500.0 * (reference.position(2) - z) + (force(2) - measured);
  CHECK(std::abs(balance) < 1e-3);
  // Nothing else moved: the lateral position and the orientation stay on the reference.
  CHECK(std::abs(log.tcp_position(last, 0) - reference.position(0)) < 1e-6);
  CHECK(std::abs(log.tcp_position(last, 1) - reference.position(1)) < 1e-6);
  CHECK(log.orientation_error.row(last).norm() < 1e-5);
  CHECK(log.wrench.row(last).tail<3>().norm() < 1e-9);  // a point contact at the TCP: no moment
}

TEST(spatial_simulation, a_run_past_the_speed_limit_stops_marked_diverged) {
  const SpatialRobot<7> robot = SpatialRobot<7>::panda();
  const nsforce::VectorN<7> q0 = ready_pose();
  const auto reference = hold_reference<6>(robot, q0, Vector6::Zero());
  Controller<7, 6> controller(robot, nsforce::ControllerGainsOf<6>{}, nsforce::SecondaryTaskOf<6>{},
                              nsforce::pose_task_options<7>());
  nsforce::SpatialPlant<7> plant(robot, nsforce::SpatialEnvironment{}, 1e-4);
  nsforce::SpatialSimulationLog<7> log;
  nsforce::SimulationSettings settings = settings_for(0.1);
  settings.max_joint_speed = 0.5;
  nsforce::VectorN<7> dq0 = nsforce::VectorN<7>::Zero();
  dq0(0) = 1.0;  // already beyond the limit: one step, then the stop
  nsforce::simulate_spatial(
      controller, plant, [&](double) { return reference; }, q0, dq0, settings, log);
  CHECK(log.diverged);
  CHECK_EQ(log.plant_steps, std::size_t{1});
  CHECK_EQ(log.samples, std::size_t{1});
  CHECK_EQ(log.time.size(), Eigen::Index{1});
}

TEST(spatial_simulation, bad_settings_and_sizes_are_refused_by_name) {
  const SpatialRobot<kRuntimeJoints> robot = SpatialRobot<kRuntimeJoints>::panda();
  const nsforce::VectorN<kRuntimeJoints> q0 = ready_pose();
  const nsforce::VectorN<kRuntimeJoints> dq0 = nsforce::VectorN<kRuntimeJoints>::Zero(7);
  nsforce::TaskReferenceOf<6> reference;
  reference.position = robot.tcp_position(q0);
  reference.orientation = robot.tcp_rotation(q0);
  const auto at = [&](double) { return reference; };
  Controller<kRuntimeJoints, 6> controller(robot, nsforce::ControllerGainsOf<6>{},
                                           nsforce::SecondaryTaskOf<6>{},
                                           nsforce::pose_task_options<kRuntimeJoints>(7));
  nsforce::SpatialPlant<kRuntimeJoints> plant(robot, nsforce::SpatialEnvironment{}, 1e-4);
  nsforce::SpatialSimulationLog<kRuntimeJoints> log;
  nsforce::SimulationSettings settings = settings_for(0.01);
  settings.control_period = 1.5e-4;
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, plant, at, q0, dq0, settings, log),
                    std::invalid_argument, "settings.control_period");
  settings = settings_for(-1.0);
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, plant, at, q0, dq0, settings, log),
                    std::invalid_argument, "settings.duration");
  settings = settings_for(0.01);
  const nsforce::VectorN<kRuntimeJoints> short_q = q0.head(6);
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, plant, at, short_q, dq0, settings, log),
                    std::invalid_argument, "q0");
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, plant, at, q0, short_q, settings, log),
                    std::invalid_argument, "dq0");
  // A plant of another arm: the Panda without its last joint.
  std::vector<nsforce::SpatialJoint> joints = robot.joints();
  joints.pop_back();
  const SpatialRobot<kRuntimeJoints> six(joints, robot.tcp(), robot.gravity());
  nsforce::SpatialPlant<kRuntimeJoints> six_plant(six, nsforce::SpatialEnvironment{}, 1e-4);
  CHECK_THROWS_WITH(nsforce::simulate_spatial(controller, six_plant, at, q0, dq0, settings, log),
                    std::invalid_argument, "plant");
  // And a valid run after the refusals works.
  CHECK_NOTHROW(nsforce::simulate_spatial(controller, plant, at, q0, dq0, settings, log));
  CHECK_EQ(log.samples, std::size_t{10});
}

TEST(spatial_simulation, the_loop_allocates_nothing) {
  // The log is allocated before; the loop (with a table contact, the pose task and the runtime
  // joint count, as Python will run it) then runs with Eigen's allocation guard on.
  const SpatialRobot<kRuntimeJoints> robot = SpatialRobot<kRuntimeJoints>::panda();
  const nsforce::VectorN<kRuntimeJoints> q0 = ready_pose();
  const nsforce::VectorN<kRuntimeJoints> dq0 = nsforce::VectorN<kRuntimeJoints>::Zero(7);
  nsforce::TaskReferenceOf<6> reference;
  reference.position = robot.tcp_position(q0) - Eigen::Vector3d(0.0, 0.0, 0.003);
  reference.orientation = robot.tcp_rotation(q0);
  reference.force(2) = -10.0;
  nsforce::Table table;
  table.point = robot.tcp_position(q0) - Eigen::Vector3d(0.0, 0.0, 0.002);
  nsforce::Pole pole;
  pole.point = Eigen::Vector3d(0.3, 0.0, 0.0);
  const nsforce::SpatialEnvironment environment(true, table, 0.01, std::vector<double>(7, 0.06),
                                                {pole});
  Controller<kRuntimeJoints, 6> controller(robot, nsforce::ControllerGainsOf<6>{},
                                           nsforce::SecondaryTaskOf<6>{},
                                           nsforce::pose_task_options<kRuntimeJoints>(7));
  nsforce::SpatialPlant<kRuntimeJoints> plant(robot, environment, 1e-4);
  nsforce::SpatialSimulationLog<kRuntimeJoints> log;
  const nsforce::SimulationSettings settings = settings_for(0.05);
  log.allocate(50, 7);
  const auto at = [&](double) { return reference; };
  Eigen::internal::set_is_malloc_allowed(false);
  nsforce::detail::spatial_closed_loop(controller, plant, at, q0, dq0, settings, 500, 10, log);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK_EQ(log.samples, std::size_t{50});
  CHECK(!log.diverged);
  CHECK(log.wrench.col(2).minCoeff() < 0.0);  // the table was touched
}
