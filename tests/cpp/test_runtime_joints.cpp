// The joint count chosen at run time (kRuntimeJoints, docs/developing.md#the-runtime-joint-count):
// every class template instantiated explicitly for it (so all of its members compile under the
// strict warnings), each result equal to the fixed-N code's for N = 2..7 (model, decomposition,
// controller, plant, a closed-loop run), and every joint-count mismatch named in an error or
// refused by the step with a status.
#include <random>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/nsforce.hpp"
#include "support.hpp"

template class nsforce::PlanarRobot<nsforce::kRuntimeJoints>;
template struct nsforce::RobotData<nsforce::kRuntimeJoints>;
template class nsforce::Cholesky<nsforce::kRuntimeJoints>;
template class nsforce::Decomposition<nsforce::kRuntimeJoints>;
template struct nsforce::SecondaryTaskTerms<nsforce::kRuntimeJoints>;
template struct nsforce::NullSpaceReference<nsforce::kRuntimeJoints>;
template struct nsforce::ControllerOptions<nsforce::kRuntimeJoints>;
template struct nsforce::ControlCommand<nsforce::kRuntimeJoints>;
template class nsforce::Controller<nsforce::kRuntimeJoints>;
template struct nsforce::ContactForces<nsforce::kRuntimeJoints>;
template class nsforce::Plant<nsforce::kRuntimeJoints>;
template struct nsforce::SimulationLog<nsforce::kRuntimeJoints>;
template struct nsforce::InitialPose<nsforce::kRuntimeJoints>;
template struct nsforce::BatchResult<nsforce::kRuntimeJoints>;

namespace {

using nsforce::kRuntimeJoints;
using nsforce::Status;
using nsforce::Vector2;
using nsforce_test::VectorX;
using Runtime = nsforce::PlanarRobot<kRuntimeJoints>;
using RuntimeVector = nsforce::VectorN<kRuntimeJoints>;

// The two codes run the same loops in the same order; Eigen may still sum a small product in
// another order for a bounded size than for a fixed one, hence a round-off tolerance, not 0.
constexpr double kRoundOff = 1e-13;

/// An environment in contact with the arm at q: the wall 1 mm below the TCP and a bar 5 mm into
/// the middle of the second link.
template <int N>
nsforce::Environment touching_environment(const nsforce::PlanarRobot<N>& robot,
                                          const nsforce::VectorN<N>& q) {
  const auto joints = robot.joint_positions(q);
  nsforce::Wall wall;
  wall.y = joints(joints.rows() - 1, 1) - 1e-3;
  const Vector2 start = joints.row(1).transpose();
  const Vector2 end = joints.row(2).transpose();
  const Vector2 along = (end - start).normalized();
  nsforce::Obstacle bar;
  bar.center = 0.5 * (start + end) + (bar.radius - 0.005) * Vector2(-along(1), along(0));
  return nsforce::Environment(true, wall, {bar});
}

TEST(runtime_joints, model_and_decomposition_equal_the_fixed_size_code) {
  nsforce_test::for_each_dof<2, 3, 4, 5, 6, 7>([](auto dof) {
    constexpr int N = decltype(dof)::value;
    SCOPED_CONTEXT("N = ", N);
    std::mt19937 generator(400 + N);
    const auto parameters = nsforce_test::random_parameters(generator, N, true);
    const auto fixed = nsforce_test::make_robot<N>(parameters);
    const auto runtime = nsforce_test::make_robot<kRuntimeJoints>(parameters);
    CHECK_EQ(runtime.joint_count(), N);
    const VectorX q = nsforce_test::random_angles(generator, N);
    const VectorX dq = nsforce_test::random_rates(generator, N);

    nsforce::RobotData<N> a;
    nsforce::RobotData<kRuntimeJoints> b;  // empty: compute() sizes it for the robot
    fixed.compute(nsforce::VectorN<N>(q), nsforce::VectorN<N>(dq), a);
    runtime.compute(RuntimeVector(q), RuntimeVector(dq), b);
    CHECK_EQ(b.joints(), N);
    EXPECT_EIGEN_NEAR(b.tcp_position, a.tcp_position, kRoundOff);
    EXPECT_EIGEN_NEAR(b.jacobian, a.jacobian, kRoundOff);
    EXPECT_EIGEN_NEAR(b.jacobian_dot, a.jacobian_dot, kRoundOff);
    EXPECT_EIGEN_NEAR(b.mass_matrix, a.mass_matrix, kRoundOff);
    EXPECT_EIGEN_NEAR(b.coriolis_matrix, a.coriolis_matrix, kRoundOff);
    EXPECT_EIGEN_NEAR(b.coriolis_torque, a.coriolis_torque, kRoundOff);
    EXPECT_EIGEN_NEAR(b.gravity_torque, a.gravity_torque, kRoundOff);
    EXPECT_EIGEN_NEAR(runtime.joint_positions(RuntimeVector(q)),
                      fixed.joint_positions(nsforce::VectorN<N>(q)), kRoundOff);
    const auto fixed_derivatives = fixed.jacobian_derivatives(nsforce::VectorN<N>(q));
    const auto runtime_derivatives = runtime.jacobian_derivatives(RuntimeVector(q));
    for (int k = 0; k < N; ++k) {
      EXPECT_EIGEN_NEAR(runtime_derivatives[static_cast<std::size_t>(k)],
                        fixed_derivatives[static_cast<std::size_t>(k)], kRoundOff);
    }

    for (const auto inverse :
         {nsforce::InverseType::dynamically_consistent, nsforce::InverseType::moore_penrose}) {
      nsforce::Decomposition<N> fixed_split;
      nsforce::Decomposition<kRuntimeJoints> runtime_split;
      REQUIRE(fixed_split.compute(a, inverse) == Status::ok);
      REQUIRE(runtime_split.compute(b, inverse) == Status::ok);
      EXPECT_EIGEN_NEAR(runtime_split.jbar(), fixed_split.jbar(), kRoundOff);
      EXPECT_EIGEN_NEAR(runtime_split.nbar(), fixed_split.nbar(), kRoundOff);
      EXPECT_EIGEN_NEAR(runtime_split.jbar_dot(), fixed_split.jbar_dot(), kRoundOff);
      EXPECT_EIGEN_NEAR(runtime_split.nbar_dot(), fixed_split.nbar_dot(), kRoundOff);
      EXPECT_EIGEN_NEAR(runtime_split.null_space_inertia(), fixed_split.null_space_inertia(),
                        kRoundOff);
      EXPECT_EIGEN_NEAR(runtime_split.null_space_inertia_inverse(),
                        fixed_split.null_space_inertia_inverse(), kRoundOff);
    }
  });
}

TEST(runtime_joints, controller_plant_and_closed_loop_equal_the_fixed_size_code) {
  nsforce_test::for_each_dof<3, 4, 7>([](auto dof) {
    constexpr int N = decltype(dof)::value;
    SCOPED_CONTEXT("N = ", N);
    std::mt19937 generator(500 + N);
    const auto parameters = nsforce_test::random_parameters(generator, N, false);
    const auto fixed_robot = nsforce_test::make_robot<N>(parameters);
    const auto runtime_robot = nsforce_test::make_robot<kRuntimeJoints>(parameters);
    const VectorX q0 = VectorX::Constant(N, 0.4);
    const nsforce::Environment environment =
        touching_environment(fixed_robot, nsforce::VectorN<N>(q0));

    nsforce::ControllerOptions<kRuntimeJoints> runtime_options(N);
    runtime_options.torque_limit.setConstant(40.0);
    nsforce::ControllerOptions<N> fixed_options;
    fixed_options.torque_limit.setConstant(40.0);
    nsforce::Controller<N> fixed_controller(fixed_robot, nsforce::ControllerGains{},
                                            nsforce::SecondaryTask{}, fixed_options);
    nsforce::Controller<kRuntimeJoints> runtime_controller(
        runtime_robot, nsforce::ControllerGains{}, nsforce::SecondaryTask{}, runtime_options);
    nsforce::Plant<N> fixed_plant(fixed_robot, environment, 1e-4);
    nsforce::Plant<kRuntimeJoints> runtime_plant(runtime_robot, environment, 1e-4);

    // Along the wall from the start, pressing with 5 N.
    const Vector2 tcp = fixed_robot.tcp_position(nsforce::VectorN<N>(q0));
    nsforce::TaskPath path;
    path.x_start = tcp(0);
    path.x_end = tcp(0) + 0.05;
    path.y = environment.wall().y;
    path.speed = 0.2;
    path.ramp_time = 0.1;
    path.wait = 0.05;
    path.hold = 0.1;
    path.force = Vector2(0.0, 5.0);
    nsforce::SimulationSettings settings;
    settings.duration = 0.5;
    nsforce::SimulationLog<N> fixed_log;
    nsforce::SimulationLog<kRuntimeJoints> runtime_log;
    nsforce::simulate(fixed_controller, fixed_plant, path, nsforce::VectorN<N>(q0),
                      nsforce::VectorN<N>(nsforce::VectorN<N>::Zero()), settings, fixed_log);
    nsforce::simulate(runtime_controller, runtime_plant, path, RuntimeVector(q0),
                      RuntimeVector(RuntimeVector::Zero(N)), settings, runtime_log);
    REQUIRE(!fixed_log.diverged);
    REQUIRE(fixed_log.samples == runtime_log.samples);
    CHECK(fixed_log.force.col(1).maxCoeff() > 1.0);  // the wall is touched: contacts are compared
    CHECK(fixed_log.obstacle_force.rowwise().norm().maxCoeff() > 0.0);
    // A closed loop over 5,000 plant steps amplifies round-off; 1e-9 is still far below any
    // difference a change of the law would make.
    EXPECT_EIGEN_NEAR(runtime_log.q, fixed_log.q, 1e-9);
    EXPECT_EIGEN_NEAR(runtime_log.torque, fixed_log.torque, 1e-7);
    EXPECT_EIGEN_NEAR(runtime_log.force, fixed_log.force, 1e-7);
    CHECK((runtime_log.status.array() == fixed_log.status.array()).all());
  });
}

TEST(runtime_joints, joint_count_mismatches_are_named) {
  const auto vector = [](int size, double value) -> RuntimeVector {
    return RuntimeVector::Constant(size, value);
  };
  // (More than kMaxRuntimeJoints entries cannot be held by these vectors at all; the Python
  // binding refuses them before building one.)
  CHECK_THROWS_WITH(Runtime(vector(1, 0.2), vector(1, 1.0), vector(1, 0.1), vector(1, 0.01)),
                    std::invalid_argument,
                    "lengths must have 2 to 7 entries (one per joint), got 1");
  CHECK_THROWS_WITH(Runtime(vector(4, 0.2), vector(3, 1.0), vector(4, 0.1), vector(4, 0.01)),
                    std::invalid_argument, "masses must have 4 entries (one per joint), got 3");
  CHECK_THROWS_WITH(Runtime(vector(4, 0.2), vector(4, 1.0), vector(5, 0.1), vector(4, 0.01)),
                    std::invalid_argument,
                    "com_distances must have 4 entries (one per joint), got 5");
  CHECK_THROWS_WITH(Runtime(vector(4, 0.2), vector(4, 1.0), vector(4, 0.1), vector(2, 0.01)),
                    std::invalid_argument, "inertias must have 4 entries (one per joint), got 2");

  const Runtime robot = Runtime::uniform_rods(vector(4, 0.25), vector(4, 1.0));
  // Options made for no arm (default-constructed: empty) or for another one are refused.
  CHECK_THROWS_WITH(nsforce::Controller<kRuntimeJoints>(robot, nsforce::ControllerGains{},
                                                        nsforce::SecondaryTask{}),
                    std::invalid_argument, "posture must have 4 entries (one per joint), got 0");
  nsforce::ControllerOptions<kRuntimeJoints> options(4);
  options.torque_rate_limit = vector(5, 1e3);
  CHECK_THROWS_WITH(nsforce::Controller<kRuntimeJoints>(robot, nsforce::ControllerGains{},
                                                        nsforce::SecondaryTask{}, options),
                    std::invalid_argument,
                    "torque_rate_limit must have 4 entries (one per joint), got 5");

  const nsforce::ControllerOptions<kRuntimeJoints> safe_damping = [] {
    nsforce::ControllerOptions<kRuntimeJoints> chosen(4);
    chosen.safe_mode = nsforce::SafeMode::damping;
    return chosen;
  }();
  nsforce::Controller<kRuntimeJoints> controller(robot, nsforce::ControllerGains{},
                                                 nsforce::SecondaryTask{}, safe_damping);
  const RuntimeVector q = vector(4, 0.3);
  const RuntimeVector dq = vector(4, 0.1);
  nsforce::TaskReference reference;
  reference.position = robot.tcp_position(q);
  REQUIRE(controller.step(q, dq, reference, Vector2::Zero()).status == Status::ok);
  // A q or dq of another length is invalid input: the safe torque (damping of the last valid
  // velocity), sized for the arm, and no read beyond the vectors.
  for (const auto& [bad_q, bad_dq] : {std::pair{vector(3, 0.3), dq}, std::pair{q, vector(5, 0.1)},
                                      std::pair{RuntimeVector(), dq}}) {
    const auto& command = controller.step(bad_q, bad_dq, reference, Vector2::Zero());
    CHECK(command.status == Status::invalid_input);
    REQUIRE(command.torque.size() == 4);
    EXPECT_EIGEN_NEAR(command.torque, RuntimeVector(-1.0 * dq), 0.0);
  }

  nsforce::Plant<kRuntimeJoints> plant(robot, nsforce::Environment{}, 1e-4);
  RuntimeVector state_q = q;
  RuntimeVector short_dq = vector(3, 0.0);
  CHECK(plant.step(state_q, short_dq, vector(4, 0.0)) == Status::invalid_input);
  EXPECT_EIGEN_NEAR(state_q, q, 0.0);  // untouched

  nsforce::SimulationLog<kRuntimeJoints> log;
  nsforce::SimulationSettings settings;
  settings.duration = 0.01;
  CHECK_THROWS_WITH(nsforce::simulate(controller, plant, nsforce::TaskPath{}, vector(5, 0.3),
                                      vector(4, 0.0), settings, log),
                    std::invalid_argument, "q0 must have 4 entries (one per joint), got 5");
  CHECK_THROWS_WITH(nsforce::simulate(controller, plant, nsforce::TaskPath{}, q, vector(3, 0.0),
                                      settings, log),
                    std::invalid_argument, "dq0 must have 4 entries (one per joint), got 3");
  nsforce::Plant<kRuntimeJoints> other_plant(Runtime::uniform_rods(vector(5, 0.2), vector(5, 1.0)),
                                             nsforce::Environment{}, 1e-4);
  CHECK_THROWS_WITH(nsforce::simulate(controller, other_plant, nsforce::TaskPath{}, q,
                                      vector(4, 0.0), settings, log),
                    std::invalid_argument,
                    "plant must be a model of as many joints as the controller's (4), got 5");
  CHECK_THROWS_WITH(nsforce::initial_pose(robot, nsforce::SecondaryTask{}, Vector2(0.3, 0.4),
                                          vector(6, 0.3)),
                    std::invalid_argument, "seed must have 4 entries (one per joint), got 6");
}

TEST(runtime_joints, a_workspace_made_for_another_arm_is_resized) {
  // One RobotData reused across arms of different sizes (no allocation: bounded storage).
  nsforce::RobotData<kRuntimeJoints> data(7);
  for (const int joints : {3, 7, 2, 5}) {
    SCOPED_CONTEXT("joints = ", joints);
    const Runtime robot = Runtime::uniform_rods(RuntimeVector::Constant(joints, 0.2),
                                                RuntimeVector::Constant(joints, 1.0));
    const RuntimeVector q = RuntimeVector::Constant(joints, 0.3);
    robot.compute(q, RuntimeVector::Zero(joints), data);
    CHECK_EQ(data.joints(), joints);
    EXPECT_EIGEN_NEAR(data.mass_matrix, robot.mass_matrix(q), 0.0);
  }
}

}  // namespace
