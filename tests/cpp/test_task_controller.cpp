// Checks of the general controller (TaskController<N, M>, RobotTaskController): against the
// planar Controller<N> on the same terms (an independently tested implementation of the same
// law), the closed-loop identities of the paper's law on the Panda with the pose and the position
// task (task acceleration = xdd_c, xdd - xdd_c = J H^-1 tau_obs, null-space torques move no task
// acceleration), the Jacobian derivatives and the secondary task against central differences, the
// N = M case, and bad input.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "check.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/task_controller.hpp"
#include "support.hpp"

namespace {

using nsforce::kRuntimeJoints;
using nsforce::NullSpaceLaw;
using nsforce::Status;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Panda = nsforce::SpatialRobot<7>;
template <int M>
using PandaController = nsforce::RobotTaskController<nsforce::SpatialRobot, 7, M>;

constexpr int kStates = 30;

/// A state of the Panda well inside its limits (rad, rad/s).
void panda_state(std::mt19937& generator, nsforce::VectorN<7>& q, nsforce::VectorN<7>& dq) {
  const nsforce::VectorN<7> ready =
      (nsforce::VectorN<7>() << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785).finished();
  std::uniform_real_distribution<double> angle(-0.4, 0.4);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  for (int i = 0; i < 7; ++i) {
    q(i) = ready(i) + angle(generator);
    dq(i) = rate(generator);
  }
}

/// A reference near the TCP pose at q (offsets of a few cm and a tenth of a radian).
template <int M>
nsforce::TaskReferenceOf<M> reference_near(const Panda& robot, const nsforce::VectorN<7>& q,
                                           std::mt19937& generator) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  nsforce::TaskReferenceOf<M> reference;
  reference.position =
      robot.tcp_position(q) + 0.03 * Vector3(unit(generator), unit(generator), unit(generator));
  for (int i = 0; i < M; ++i) {
    reference.velocity(i) = 0.2 * unit(generator);
    reference.acceleration(i) = unit(generator);
    reference.force(i) = 5.0 * unit(generator);
  }
  if constexpr (M == 6) {
    const Vector3 turn = 0.1 * Vector3(unit(generator), unit(generator), unit(generator));
    reference.orientation = nsforce::rotation_exp(turn) * robot.tcp_rotation(q);
  }
  return reference;
}

template <int M>
nsforce::ControllerGainsOf<M> spatial_gains() {
  nsforce::ControllerGainsOf<M> gains;
  gains.kf = 0.01 * nsforce::MatrixMM<M>::Identity();
  return gains;
}

template <int M>
nsforce::SecondaryTaskOf<M> spatial_secondary() {
  nsforce::SecondaryTaskOf<M> secondary;
  secondary.force.setZero();
  secondary.force(2) = -10.0;
  secondary.manipulability_weight = 5.0;
  return secondary;
}

/// The TCP's task acceleration J qdd + Jdot dq (task rows) under the torque `tau` (+ tau_obs).
template <int M>
nsforce::VectorM<M> task_acceleration(const Panda& robot, const nsforce::VectorN<7>& q,
                                      const nsforce::VectorN<7>& dq,
                                      const nsforce::VectorN<7>& tau) {
  const nsforce::VectorN<7> qdd = robot.forward_dynamics(q, dq, tau);
  const Eigen::Matrix<double, 6, 1> full = robot.jacobian(q) * qdd + robot.jacobian_dot(q, dq) * dq;
  return full.template head<M>();
}

template <int M>
void check_closed_loop_identities(NullSpaceLaw law) {
  const Panda robot = Panda::panda();
  nsforce::ControllerOptions<7> options = nsforce::pose_task_options<7>();
  options.null_space_law = law;
  PandaController<M> controller(robot, spatial_gains<M>(), spatial_secondary<M>(), options);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < kStates; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    const auto reference = reference_near<M>(robot, q, generator);
    nsforce::VectorM<M> measured = nsforce::VectorM<M>::Zero();
    for (int i = 0; i < M; ++i) measured(i) = 3.0 * unit(generator);
    const auto& command = controller.step(q, dq, reference, measured);
    SCOPED_CONTEXT("state ", s);
    REQUIRE(command.status == Status::ok);
    // The environment's reaction: -J^T F_E. The law adds J^T F_E, so the plant sees tau - J^T F_E.
    const nsforce::MatrixMN<6, 7> jac6 = robot.jacobian(q);
    const nsforce::VectorN<7> reaction = -jac6.template topRows<M>().transpose() * measured;
    const nsforce::VectorM<M> achieved =
        task_acceleration<M>(robot, q, dq, command.torque + reaction);
    EXPECT_EIGEN_NEAR(achieved, command.task_acceleration, 1e-9);
    // An unknown obstacle torque tau_obs moves the task by exactly J H^-1 tau_obs.
    nsforce::VectorN<7> obstacle;
    for (int i = 0; i < 7; ++i) obstacle(i) = 2.0 * unit(generator);
    const nsforce::VectorM<M> disturbed =
        task_acceleration<M>(robot, q, dq, command.torque + reaction + obstacle);
    const nsforce::MatrixNN<7> mass = robot.mass_matrix(q);
    const nsforce::VectorM<M> expected = jac6.template topRows<M>() * mass.llt().solve(obstacle);
    EXPECT_EIGEN_NEAR(disturbed - command.task_acceleration, expected, 1e-9);
  }
}

}  // namespace

TEST(task_controller, matches_the_planar_controller_on_the_planar_arm) {
  // TaskController<N, 2> on the planar arm's TaskModel (the general secondary task from
  // dJ/dq_k, the general decomposition path disabled only by M = 2's closed forms) against
  // Controller<N> (the O(N) contractions of the chain): the same law, two implementations.
  std::mt19937 generator(3);
  for (const NullSpaceLaw law :
       {NullSpaceLaw::velocity, NullSpaceLaw::posture, NullSpaceLaw::none}) {
    for (const auto inverse :
         {nsforce::InverseType::dynamically_consistent, nsforce::InverseType::moore_penrose}) {
      const auto parameters = nsforce_test::random_parameters(generator, 5, true);
      const nsforce::PlanarRobot<5> robot = nsforce_test::make_robot<5>(parameters);
      nsforce::ControllerOptions<5> options;
      options.null_space_law = law;
      options.inverse = inverse;
      nsforce::Controller<5> planar(robot, nsforce::ControllerGains{}, nsforce::SecondaryTask{},
                                    options);
      nsforce::TaskController<5, 2> general(5, nsforce::ControllerGains{}, nsforce::SecondaryTask{},
                                            options);
      nsforce::RobotData<5> data;
      nsforce::TaskModel<5, 2> model;
      for (int s = 0; s < kStates; ++s) {
        const nsforce_test::VectorX qx = nsforce_test::random_angles(generator, 5);
        const nsforce_test::VectorX dqx = nsforce_test::random_rates(generator, 5);
        const nsforce::VectorN<5> q = qx;
        const nsforce::VectorN<5> dq = dqx;
        nsforce::TaskReference reference;
        reference.position = robot.tcp_position(q) + nsforce::Vector2(0.02, -0.01);
        reference.velocity = nsforce::Vector2(0.1, 0.05);
        reference.acceleration = nsforce::Vector2(0.3, -0.2);
        reference.force = nsforce::Vector2(0.0, 10.0);
        const nsforce::Vector2 measured(0.5, 7.0);
        robot.compute(q, dq, data);
        nsforce::fill_task_model(data, model, true);
        const auto& expected = planar.step(q, dq, reference, measured);
        const auto& actual = general.step(q, dq, model, reference, measured);
        SCOPED_CONTEXT("law ", static_cast<int>(law), ", inverse ", static_cast<int>(inverse),
                       ", state ", s);
        CHECK_EQ(static_cast<int>(actual.status), static_cast<int>(expected.status));
        EXPECT_EIGEN_NEAR(actual.torque, expected.torque, 1e-10);
        EXPECT_EIGEN_NEAR(actual.task_acceleration, expected.task_acceleration, 1e-12);
        EXPECT_EIGEN_NEAR(actual.null_space_velocity, expected.null_space_velocity, 1e-10);
        EXPECT_EIGEN_NEAR(actual.null_space_acceleration, expected.null_space_acceleration, 1e-9);
        EXPECT_EIGEN_NEAR(actual.null_space_error, expected.null_space_error, 1e-10);
        CHECK_NEAR(actual.task_conditioning, expected.task_conditioning, 1e-12);
        CHECK_NEAR(actual.manipulability, expected.manipulability, 1e-12);
      }
    }
  }
}

TEST(task_controller, pose_task_gives_the_commanded_task_acceleration_on_the_panda) {
  for (const NullSpaceLaw law :
       {NullSpaceLaw::velocity, NullSpaceLaw::posture, NullSpaceLaw::none}) {
    SCOPED_CONTEXT("law ", static_cast<int>(law));
    check_closed_loop_identities<6>(law);
  }
}

TEST(task_controller, position_task_gives_the_commanded_task_acceleration_on_the_panda) {
  for (const NullSpaceLaw law :
       {NullSpaceLaw::velocity, NullSpaceLaw::posture, NullSpaceLaw::none}) {
    SCOPED_CONTEXT("law ", static_cast<int>(law));
    check_closed_loop_identities<3>(law);
  }
}

TEST(task_controller, null_space_laws_differ_only_in_the_null_space) {
  // The three null-space laws give different torques but the same task acceleration: their
  // difference is a null-space torque, J H^-1 (tau_a - tau_b) = 0.
  const Panda robot = Panda::panda();
  std::mt19937 generator(5);
  for (int s = 0; s < kStates; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    const auto reference = reference_near<6>(robot, q, generator);
    std::vector<nsforce::VectorN<7>> torques;
    for (const NullSpaceLaw law :
         {NullSpaceLaw::velocity, NullSpaceLaw::posture, NullSpaceLaw::none}) {
      nsforce::ControllerOptions<7> options = nsforce::pose_task_options<7>();
      options.null_space_law = law;
      options.posture.setConstant(0.3);
      PandaController<6> controller(robot, spatial_gains<6>(), spatial_secondary<6>(), options);
      torques.push_back(controller.step(q, dq, reference, Vector6::Zero()).torque);
    }
    const nsforce::MatrixNN<7> mass = robot.mass_matrix(q);
    const nsforce::MatrixMN<6, 7> jac = robot.jacobian(q);
    SCOPED_CONTEXT("state ", s);
    for (int k = 1; k < 3; ++k) {
      const nsforce::VectorN<7> difference = torques[static_cast<std::size_t>(k)] - torques[0];
      CHECK(difference.norm() > 1e-6);  // the laws do differ
      const Vector6 moved = jac * mass.llt().solve(difference);
      EXPECT_EIGEN_NEAR_FLOOR(moved, Vector6::Zero(), 1e-10,
                              jac.norm() * mass.inverse().norm() * difference.norm());
    }
  }
}

TEST(task_controller, the_reported_manipulability_is_that_of_the_state_for_every_law) {
  // The command's w = sqrt(det(D J J^T D)) (the secondary task's, where it ran; computed afresh
  // otherwise): against a dynamic-size determinant, for the three laws and an inactive secondary
  // task, on the Panda's pose task (D = diag(1, 1, 1, L, L, L)).
  const Panda robot = Panda::panda();
  std::mt19937 generator(6);
  const double length = nsforce::kDefaultCharacteristicLength;
  for (int s = 0; s < kStates; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    const auto reference = reference_near<6>(robot, q, generator);
    const nsforce_test::MatrixX jac = robot.jacobian(q);
    nsforce_test::VectorX scale(6);
    scale << 1.0, 1.0, 1.0, length, length, length;
    const nsforce_test::MatrixX gram =
        scale.asDiagonal() * jac * jac.transpose() * scale.asDiagonal();
    const double expected = std::sqrt(gram.determinant());
    for (int variant = 0; variant < 4; ++variant) {
      nsforce::ControllerOptions<7> options = nsforce::pose_task_options<7>();
      options.null_space_law = variant == 1   ? NullSpaceLaw::posture
                               : variant == 2 ? NullSpaceLaw::none
                                              : NullSpaceLaw::velocity;
      auto secondary = spatial_secondary<6>();
      if (variant == 3) secondary.step = 0.0;  // inactive: nothing computed w
      PandaController<6> controller(robot, spatial_gains<6>(), secondary, options);
      const auto& command = controller.step(q, dq, reference, Vector6::Zero());
      SCOPED_CONTEXT("state ", s, ", variant ", variant);
      CHECK(command.manipulability > 0.0);
      CHECK_NEAR(command.manipulability / expected, 1.0, 1e-12);
    }
  }
}

TEST(task_controller, jacobian_derivatives_match_central_differences) {
  const Panda robot = Panda::panda();
  std::mt19937 generator(7);
  const double h = 1e-6;
  for (int s = 0; s < 10; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    Panda::Data data;
    robot.compute(q, dq, data);
    nsforce::TaskModel<7, 6> model;
    nsforce::fill_task_model(data, model, true);
    for (int k = 0; k < 7; ++k) {
      nsforce::VectorN<7> step = nsforce::VectorN<7>::Zero();
      step(k) = h;
      const nsforce::MatrixMN<6, 7> derivative =
          (robot.jacobian(q + step) - robot.jacobian(q - step)) / (2.0 * h);
      SCOPED_CONTEXT("state ", s, ", joint ", k);
      EXPECT_EIGEN_NEAR(model.jacobian_derivatives[static_cast<std::size_t>(k)], derivative, 1e-8);
      // d/dt dJ/dq_k along dq.
      nsforce::TaskModel<7, 6> ahead;
      nsforce::TaskModel<7, 6> behind;
      robot.compute(q + h * dq, dq, data);
      nsforce::fill_task_model(data, ahead, true);
      robot.compute(q - h * dq, dq, data);
      nsforce::fill_task_model(data, behind, true);
      const auto kk = static_cast<std::size_t>(k);
      EXPECT_EIGEN_NEAR(
          model.jacobian_derivative_rates[kk],
          (ahead.jacobian_derivatives[kk] - behind.jacobian_derivatives[kk]) / (2.0 * h), 1e-7);
    }
  }
}

TEST(task_controller, secondary_gradient_and_its_rate_match_central_differences) {
  // psi = -w_tau grad p + w_man grad w against central differences of p = |J^T F|^2 and w =
  // sqrt(det(D J J^T D)) computed from J alone; its rate against a central difference along dq.
  const Panda robot = Panda::panda();
  const auto secondary = spatial_secondary<6>();
  std::mt19937 generator(9);
  const double h = 1e-6;
  nsforce::VectorM<6> scale;
  scale << 1.0, 1.0, 1.0, 0.5, 0.5, 0.5;
  const auto cost = [&](const nsforce::VectorN<7>& q) {
    const nsforce::MatrixMN<6, 7> jac = robot.jacobian(q);
    const double p = (jac.transpose() * secondary.force).squaredNorm();
    const nsforce::MatrixMM<6> gram =
        scale.asDiagonal() * jac * jac.transpose() * scale.asDiagonal();
    const double w = std::sqrt(gram.determinant());
    return -secondary.torque_weight * p + secondary.manipulability_weight * w;
  };
  for (int s = 0; s < 10; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    Panda::Data data;
    const auto terms_at = [&](const nsforce::VectorN<7>& at) {
      robot.compute(at, dq, data);
      nsforce::TaskModel<7, 6> model;
      nsforce::fill_task_model(data, model, true, 0.5);
      nsforce::SecondaryTaskTerms<7> terms;
      REQUIRE(nsforce::secondary_task_terms(model, secondary.force, secondary, true, terms));
      return terms;
    };
    const nsforce::SecondaryTaskTerms<7> terms = terms_at(q);
    nsforce::VectorN<7> gradient;
    for (int k = 0; k < 7; ++k) {
      nsforce::VectorN<7> step = nsforce::VectorN<7>::Zero();
      step(k) = h;
      gradient(k) = (cost(q + step) - cost(q - step)) / (2.0 * h);
    }
    SCOPED_CONTEXT("state ", s);
    EXPECT_EIGEN_NEAR(terms.gradient, gradient, 1e-7);
    const nsforce::VectorN<7> rate =
        (terms_at(q + h * dq).gradient - terms_at(q - h * dq).gradient) / (2.0 * h);
    EXPECT_EIGEN_NEAR(terms.gradient_rate, rate, 1e-6);
  }
}

TEST(task_controller, the_joint_limit_term_matches_central_differences_of_its_cost) {
  // psi with w_lim alone: -w_lim grad p_lim, p_lim = sum_i ((q_i - c_i) / h_i)^2 over the joints
  // with finite limits (joint 3 given none), against central differences of p_lim written out
  // here; its rate along dq against a central difference; zero with w_lim = 0.
  const Panda robot = Panda::panda();
  nsforce::SecondaryTaskOf<6> secondary;
  secondary.torque_weight = 0.0;
  secondary.manipulability_weight = 0.0;
  secondary.joint_limit_weight = 3.0;
  nsforce::VectorN<7> lower = robot.lower_limits();
  nsforce::VectorN<7> upper = robot.upper_limits();
  lower(2) = -std::numeric_limits<double>::infinity();
  const auto cost = [&](const nsforce::VectorN<7>& q) {
    double p = 0.0;
    for (int i = 0; i < 7; ++i) {
      if (!std::isfinite(lower(i))) continue;
      const double u = (q(i) - 0.5 * (upper(i) + lower(i))) / (0.5 * (upper(i) - lower(i)));
      p += u * u;
    }
    return -secondary.joint_limit_weight * p;
  };
  std::mt19937 generator(21);
  const double h = 1e-6;
  for (int s = 0; s < 10; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    Panda::Data data;
    const auto terms_at = [&](const nsforce::VectorN<7>& at,
                              const nsforce::SecondaryTaskOf<6>& task) {
      robot.compute(at, dq, data);
      nsforce::TaskModel<7, 6> model;
      nsforce::fill_task_model(data, model, true, 0.5);
      model.lower_limits = lower;
      model.upper_limits = upper;
      nsforce::SecondaryTaskTerms<7> terms;
      REQUIRE(nsforce::secondary_task_terms(model, task.force, task, true, terms));
      return terms;
    };
    const nsforce::SecondaryTaskTerms<7> terms = terms_at(q, secondary);
    nsforce::VectorN<7> gradient;
    for (int k = 0; k < 7; ++k) {
      nsforce::VectorN<7> step = nsforce::VectorN<7>::Zero();
      step(k) = h;
      gradient(k) = (cost(q + step) - cost(q - step)) / (2.0 * h);
    }
    SCOPED_CONTEXT("state ", s);
    EXPECT_EIGEN_NEAR(terms.gradient, gradient, 1e-7);
    CHECK(terms.gradient(2) == 0.0);  // no limits: not in the cost
    const nsforce::VectorN<7> rate =
        (terms_at(q + h * dq, secondary).gradient - terms_at(q - h * dq, secondary).gradient) /
        (2.0 * h);
    EXPECT_EIGEN_NEAR(terms.gradient_rate, rate, 1e-6);
    nsforce::SecondaryTaskOf<6> off = secondary;
    off.joint_limit_weight = 0.0;
    CHECK(terms_at(q, off).gradient.isZero(0.0));
  }
}

TEST(task_controller, the_controller_takes_the_robots_joint_limits_for_the_secondary_task) {
  const Panda robot = Panda::panda();
  PandaController<6> controller(robot, spatial_gains<6>(), spatial_secondary<6>(),
                                nsforce::pose_task_options<7>());
  std::mt19937 generator(4);
  nsforce::VectorN<7> q;
  nsforce::VectorN<7> dq;
  panda_state(generator, q, dq);
  controller.step(q, dq, reference_near<6>(robot, q, generator), nsforce::VectorM<6>::Zero());
  CHECK(controller.model().lower_limits == robot.lower_limits());
  CHECK(controller.model().upper_limits == robot.upper_limits());
  CHECK(controller.model().joint_angles == q);
  CHECK(controller.model().joint_velocities == dq);
  nsforce::SecondaryTaskOf<6> bad;
  bad.joint_limit_weight = -1.0;
  CHECK_THROWS_WITH(bad.validate(), std::invalid_argument, "secondary.w_lim");
}

TEST(task_controller, null_space_acceleration_is_the_rate_of_the_null_space_velocity) {
  // phidd at (q, dq) against the central difference of phid(q) along dq (phid depends on q alone).
  const Panda robot = Panda::panda();
  PandaController<6> controller(robot, spatial_gains<6>(), spatial_secondary<6>(),
                                nsforce::pose_task_options<7>());
  std::mt19937 generator(13);
  const double h = 1e-6;
  for (int s = 0; s < 10; ++s) {
    nsforce::VectorN<7> q;
    nsforce::VectorN<7> dq;
    panda_state(generator, q, dq);
    const auto reference = reference_near<6>(robot, q, generator);
    const nsforce::VectorN<7> phidd =
        controller.step(q, dq, reference, Vector6::Zero()).null_space_acceleration;
    const nsforce::VectorN<7> phid = controller.command().null_space_velocity;
    const nsforce::VectorN<7> ahead =
        controller.step(q + h * dq, dq, reference, Vector6::Zero()).null_space_velocity;
    const nsforce::VectorN<7> behind =
        controller.step(q - h * dq, dq, reference, Vector6::Zero()).null_space_velocity;
    SCOPED_CONTEXT("state ", s);
    CHECK(phid.norm() > 1e-4);  // the secondary task is active
    EXPECT_EIGEN_NEAR_FLOOR(phidd, (ahead - behind) / (2.0 * h), 1e-6, phid.norm());
  }
}

TEST(task_controller, six_joints_and_the_pose_task_is_the_operational_space_law) {
  // N = M = 6: no null space (Nbar = 0): every null-space output is zero, and the torque is the
  // operational-space law J^T (Lambda (xdd_c - Jdot dq) + F_E) + C dq + g.
  const Panda panda = Panda::panda();
  std::vector<nsforce::SpatialJoint> joints(panda.joints().begin(), panda.joints().begin() + 6);
  const nsforce::SpatialRobot<6> robot(joints, panda.tcp(), panda.gravity());
  // Six of the Panda's joints are poorly conditioned for the pose task everywhere (0.001 to 0.004
  // at the poses below): thresholds under that, so the law is the exact one.
  nsforce::ControllerOptions<6> options;
  options.singularity_warning = 1e-4;
  options.regularization_onset = 5e-5;
  nsforce::RobotTaskController<nsforce::SpatialRobot, 6, 6> controller(
      robot, spatial_gains<6>(), spatial_secondary<6>(), options);
  const double base[6] = {0.3, -0.5, 0.4, -2.0, 0.6, 1.2};
  std::mt19937 generator(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int s = 0; s < kStates; ++s) {
    nsforce::VectorN<6> q;
    nsforce::VectorN<6> dq;
    for (int i = 0; i < 6; ++i) {
      q(i) = base[i] + 0.2 * unit(generator);
      dq(i) = unit(generator);
    }
    nsforce::TaskReferenceOf<6> reference;
    reference.position = robot.tcp_position(q) + Vector3(0.01, -0.02, 0.01);
    reference.orientation =
        nsforce::rotation_exp(Vector3(0.05, 0.0, -0.05)) * robot.tcp_rotation(q);
    const Vector6 measured = Vector6::Constant(0.5);
    const auto& command = controller.step(q, dq, reference, measured);
    SCOPED_CONTEXT("state ", s);
    REQUIRE(command.status == Status::ok);
    EXPECT_EIGEN_NEAR_FLOOR(command.null_space_velocity, nsforce::VectorN<6>::Zero(), 1e-9, 1.0);
    EXPECT_EIGEN_NEAR_FLOOR(command.null_space_error, nsforce::VectorN<6>::Zero(), 1e-9, 1.0);
    const nsforce::MatrixMN<6, 6> jac = robot.jacobian(q);
    const nsforce::MatrixNN<6> mass = robot.mass_matrix(q);
    const nsforce::MatrixMM<6> lambda = (jac * mass.inverse() * jac.transpose()).inverse();
    const nsforce::VectorN<6> expected =
        jac.transpose() *
            (lambda * (command.task_acceleration - robot.jacobian_dot(q, dq) * dq) + measured) +
        robot.coriolis_torque(q, dq) + robot.gravity_torque(q);
    EXPECT_EIGEN_NEAR(command.torque, expected, 1e-8);
  }
}

TEST(task_controller, pose_error_is_zero_at_the_reference_and_drives_toward_it) {
  // At the reference pose with zero velocities the commanded task acceleration is the reference
  // acceleration; a small rotation of the reference about a world axis commands an angular
  // acceleration about that axis (Kp times the rotation vector).
  const Panda robot = Panda::panda();
  nsforce::ControllerGainsOf<6> gains;  // Kp = 2500 I, Kf = 0
  PandaController<6> controller(robot, gains, spatial_secondary<6>(),
                                nsforce::pose_task_options<7>());
  nsforce::VectorN<7> q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  const nsforce::VectorN<7> dq = nsforce::VectorN<7>::Zero();
  nsforce::TaskReferenceOf<6> reference;
  reference.position = robot.tcp_position(q);
  reference.orientation = robot.tcp_rotation(q);
  reference.acceleration << 0.1, 0.2, 0.3, 0.4, 0.5, 0.6;
  EXPECT_EIGEN_NEAR(controller.step(q, dq, reference, Vector6::Zero()).task_acceleration,
                    reference.acceleration, 1e-12);
  reference.acceleration.setZero();
  const Vector3 turn(0.0, 0.0, 0.01);
  reference.orientation = nsforce::rotation_exp(turn) * robot.tcp_rotation(q);
  Vector6 expected = Vector6::Zero();
  expected.tail<3>() = 2500.0 * turn;
  EXPECT_EIGEN_NEAR(controller.step(q, dq, reference, Vector6::Zero()).task_acceleration, expected,
                    1e-12);
}

TEST(task_controller, a_reference_orientation_that_is_not_a_rotation_is_invalid_input) {
  const Panda robot = Panda::panda();
  nsforce::ControllerOptions<7> options = nsforce::pose_task_options<7>();
  options.safe_mode = nsforce::SafeMode::zero;
  PandaController<6> controller(robot, spatial_gains<6>(), spatial_secondary<6>(), options);
  nsforce::VectorN<7> q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  const nsforce::VectorN<7> dq = nsforce::VectorN<7>::Constant(0.1);
  nsforce::TaskReferenceOf<6> good;
  good.position = robot.tcp_position(q);
  good.orientation = robot.tcp_rotation(q);
  REQUIRE(controller.step(q, dq, good, Vector6::Zero()).status == Status::ok);
  std::vector<Matrix3> bad;
  bad.push_back(2.0 * good.orientation);                     // not orthonormal
  bad.push_back(-good.orientation);                          // det = -1
  bad.push_back(good.orientation + 1e-8 * Matrix3::Ones());  // beyond 1e-9
  Matrix3 nan = good.orientation;
  nan(1, 2) = std::nan("");
  bad.push_back(nan);
  Matrix3 inf = good.orientation;
  inf(0, 0) = HUGE_VAL;
  bad.push_back(inf);
  for (std::size_t i = 0; i < bad.size(); ++i) {
    nsforce::TaskReferenceOf<6> reference = good;
    reference.orientation = bad[i];
    const auto& command = controller.step(q, dq, reference, Vector6::Zero());
    SCOPED_CONTEXT("case ", static_cast<int>(i));
    CHECK(has(command.status, Status::invalid_input));
    CHECK(command.torque.isZero(0.0));
  }
  // Round-off well inside 1e-9 is a rotation.
  nsforce::TaskReferenceOf<6> rounded = good;
  rounded.orientation += 1e-13 * Matrix3::Ones();
  CHECK(controller.step(q, dq, rounded, Vector6::Zero()).status == Status::ok);
}

TEST(task_controller, construction_refuses_bad_sizes_and_gains) {
  const Panda robot = Panda::panda();
  CHECK_THROWS_WITH((nsforce::TaskController<kRuntimeJoints, 6>(
                        5, {}, {}, nsforce::ControllerOptions<kRuntimeJoints>(5))),
                    std::invalid_argument, "joints must be at least the task's dimension 6");
  nsforce::ControllerGainsOf<6> gains;
  gains.kv(2, 2) = -1.0;
  CHECK_THROWS_WITH(PandaController<6>(robot, gains, {}, nsforce::ControllerOptions<7>()),
                    std::invalid_argument, "gains.kv must be symmetric positive definite");
  gains = {};
  gains.kp(0, 5) = 1.0;
  CHECK_THROWS_WITH(PandaController<6>(robot, gains, {}, nsforce::ControllerOptions<7>()),
                    std::invalid_argument, "(not symmetric: 1 != 0)");
  CHECK_THROWS_WITH(PandaController<6>(robot, {}, {}, nsforce::pose_task_options<7>(), 0.0),
                    std::invalid_argument, "characteristic_length must be positive");
}
