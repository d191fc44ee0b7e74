// Checks of the controller's behaviour at and through singularities (issue 4, promise 4):
// - the regularised task inertia obeys its documented bound ||M|| <= 1 / (onset l_max), with l_max
//   the largest eigenvalue of J H^-1 J^T, and is the exact inverse above the onset;
// - the near-singular status comes at the warning threshold, before regularisation starts;
// - at well-conditioned poses nothing is regularised and J H^-1 Nbar^T stays at round-off;
// - a closed loop that drives the TCP reference beyond reach and back keeps |tau| under the
//   documented bound, finite, and returns to the start.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "check.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"

namespace {

using nsforce::Controller;
using nsforce::ControllerGains;
using nsforce::ControllerOptions;
using nsforce::Decomposition;
using nsforce::Environment;
using nsforce::InverseType;
using nsforce::Plant;
using nsforce::RobotData;
using nsforce::SecondaryTask;
using nsforce::Status;
using nsforce::TaskReference;
using Robot = nsforce::PlanarRobot<4>;
using Vector4 = Eigen::Vector4d;
using Vector2 = Eigen::Vector2d;
using Matrix2 = Eigen::Matrix2d;

/// The documented bound of the closed-loop stretch test (README, "Real-time use"): with
/// Kp = 400 I, Kv = 40 I and a reference that leaves the workspace by up to 1 m within 1 s, the
/// paper robot's largest joint torque stays below this (measured: 359 N m, reference (0, -2) m).
constexpr double kStretchTorqueBound = 500.0;  // N m

/// Poses close to full stretch: small relative angles, random base angle.
Vector4 near_stretched_pose(std::mt19937& generator, double spread) {
  std::uniform_real_distribution<double> base(-3.0, 3.0);
  std::uniform_real_distribution<double> relative(-spread, spread);
  return Vector4(base(generator), relative(generator), relative(generator), relative(generator));
}

TEST(singularity, regularised_task_inertia_obeys_its_bound) {
  const Robot robot = Robot::paper();
  std::mt19937 generator(20261215);
  RobotData<4> data;
  Decomposition<4> exact;
  Decomposition<4> regularised;
  int damped_poses = 0;
  for (const double onset : {1e-2, 3e-2, 1e-1}) {
    for (int sample = 0; sample < 400; ++sample) {
      SCOPED_CONTEXT("onset ", onset, ", sample ", sample);
      const double spread = sample % 2 == 0 ? 0.05 : 0.5;
      robot.compute(near_stretched_pose(generator, spread), Vector4::Zero(), data);
      REQUIRE(regularised.compute(data, InverseType::dynamically_consistent, onset) == Status::ok);
      const Matrix2& inverse_inertia = regularised.task_inertia_inverse();  // J H^-1 J^T
      const Eigen::SelfAdjointEigenSolver<Matrix2> eigen(inverse_inertia);
      const double largest = eigen.eigenvalues()(1);
      const double ratio = eigen.eigenvalues()(0) / largest;
      const double norm = Eigen::SelfAdjointEigenSolver<Matrix2>(regularised.task_inertia())
                              .eigenvalues()
                              .cwiseAbs()
                              .maxCoeff();
      CHECK(norm <= (1.0 + 1e-9) / (onset * largest));
      CHECK_NEAR(regularised.task_conditioning(), ratio, 1e-9);
      CHECK_EQ(regularised.regularized(), ratio < onset);
      if (ratio < onset) {
        ++damped_poses;
      } else if (exact.compute(data) == Status::ok) {
        // Above the onset the regularised decomposition is the exact one.
        EXPECT_EIGEN_NEAR(regularised.task_inertia(), exact.task_inertia(), 1e-12);
      }
    }
  }
  CHECK(damped_poses > 100);  // the samples did reach the damped region
}

TEST(singularity, warning_comes_before_regularisation_and_good_poses_are_exact) {
  const Robot robot = Robot::paper();
  ControllerGains gains;
  ControllerOptions<4> options;  // warning 5e-2, onset 3e-2
  Controller<4> controller(robot, gains, SecondaryTask{}, options);
  std::mt19937 generator(7);
  RobotData<4> data;
  Decomposition<4> regularised;
  int warned_only = 0;
  int well_conditioned = 0;
  for (int sample = 0; sample < 2000; ++sample) {
    SCOPED_CONTEXT("sample ", sample);
    const Vector4 q = near_stretched_pose(generator, 0.02 + 1.5 * (sample % 10) / 10.0);
    const Vector4 dq = Vector4::Random();
    TaskReference reference;
    robot.compute(q, dq, data);
    reference.position = data.tcp_position;
    const Status status = controller.step(q, dq, reference, Vector2::Zero()).status;
    const double ratio = controller.command().task_conditioning;
    CHECK_EQ(nsforce::has(status, Status::near_singular), ratio < options.singularity_warning);
    CHECK(!nsforce::has(status, Status::factorization_failed));
    CHECK(controller.command().torque.allFinite());
    REQUIRE(regularised.compute(data, InverseType::dynamically_consistent,
                                options.regularization_onset) == Status::ok);
    CHECK_EQ(regularised.regularized(), ratio < options.regularization_onset);
    if (ratio < options.singularity_warning && ratio >= options.regularization_onset) ++warned_only;
    if (ratio >= options.regularization_onset) {
      ++well_conditioned;
      // Dynamic consistency: J H^-1 Nbar^T = 0 to round-off.
      const Eigen::Matrix<double, 2, 4> leak =
          data.jacobian * regularised.mass_inverse() * regularised.nbar().transpose();
      CHECK(leak.norm() <= 1e-12 * (data.jacobian * regularised.mass_inverse()).norm() *
                               regularised.nbar().norm());
    }
  }
  CHECK(warned_only > 10);  // poses between the two thresholds: warned, not regularised
  CHECK(well_conditioned > 100);
}

/// Drives the TCP reference from the start pose to `target` over 1 s, back over 1 s, then holds
/// it for 1 s; returns the largest |tau_i| and checks the loop's health on the way.
double stretch_and_back(const Vector2& target, bool with_secondary_task) {
  const Robot robot = Robot::paper();
  ControllerGains gains;
  gains.kp = 400.0 * Matrix2::Identity();
  gains.kv = 40.0 * Matrix2::Identity();
  gains.kf.setZero();
  SecondaryTask secondary;  // the paper's torque and manipulability objectives
  if (!with_secondary_task) secondary.step = 0.0;
  Controller<4> controller(robot, gains, secondary, ControllerOptions<4>{});
  constexpr double plant_dt = 1e-4;
  constexpr int decimation = 10;  // 1 kHz control
  Plant<4> plant(robot, Environment{}, plant_dt);
  Vector4 q(0.5, 0.4, -0.3, -0.4);
  Vector4 dq = Vector4::Zero();
  RobotData<4> data;
  robot.compute(q, dq, data);
  const Vector2 start = data.tcp_position;
  Vector4 tau = Vector4::Zero();
  double largest_torque = 0.0;
  bool warned = false;
  bool healthy = true;
  for (int k = 0; k < 30000; ++k) {
    const double t = k * plant_dt;
    if (k % decimation == 0) {
      const double out = t < 1.0 ? t : (t < 2.0 ? 2.0 - t : 0.0);
      const double direction = t < 1.0 ? 1.0 : (t < 2.0 ? -1.0 : 0.0);
      TaskReference reference;
      reference.position = start + out * (target - start);
      reference.velocity = direction * (target - start);
      const auto& command = controller.step(q, dq, reference, Vector2::Zero());
      warned = warned || nsforce::has(command.status, Status::near_singular);
      healthy = healthy && !nsforce::has(command.status, Status::factorization_failed) &&
                !nsforce::has(command.status, Status::invalid_input) && command.torque.allFinite();
      tau = command.torque;
      largest_torque = std::max(largest_torque, tau.cwiseAbs().maxCoeff());
    }
    healthy = healthy && plant.step(q, dq, tau) == Status::ok;
    if (!healthy) break;
  }
  CHECK(healthy);
  CHECK(warned);  // the reference was out of reach: the status said so
  robot.compute(q, dq, data);
  CHECK((data.tcp_position - start).norm() < 1e-6);  // back where it started, at rest
  CHECK(dq.norm() < 0.1);
  return largest_torque;
}

TEST(singularity, reference_beyond_reach_and_back_keeps_the_torque_bounded) {
  // The reach of the paper robot is 1 m; each target is 0.2 to 1 m beyond it.
  const Vector2 targets[] = {{1.2, 0.3},  {1.5, 1.5}, {0.0, 1.2},  {-1.2, 0.2},
                             {0.3, -1.3}, {2.0, 0.0}, {0.0, -2.0}, {-0.5, 1.5}};
  for (const Vector2& target : targets) {
    for (const bool with_secondary_task : {true, false}) {
      SCOPED_CONTEXT("target (", target(0), ", ", target(1), "), secondary task ",
                     with_secondary_task);
      const double largest_torque = stretch_and_back(target, with_secondary_task);
      CHECK(std::isfinite(largest_torque));
      CHECK(largest_torque < kStretchTorqueBound);
    }
  }
}

}  // namespace
