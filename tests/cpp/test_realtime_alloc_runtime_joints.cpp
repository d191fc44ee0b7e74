// The allocation checks of test_realtime_alloc.cpp for the joint count chosen at run time: the
// same paths, the same two checks, on the paper's 4-joint arm as PlanarRobot<kRuntimeJoints>,
// Controller<kRuntimeJoints> and Plant<kRuntimeJoints> (the types the Python extension runs).
#include <type_traits>

#define NSFORCE_REALTIME_RUNTIME_JOINTS
#include "test_realtime_alloc.cpp"  // NOLINT(bugprone-suspicious-include)

// The included checks really ran on the runtime joint count (the macro above took effect).
static_assert(nsforce_realtime::kCompiledJoints == nsforce::kRuntimeJoints,
              "test_realtime_alloc_runtime_joints must compile the checks for kRuntimeJoints");
static_assert(
    std::is_same_v<nsforce_realtime::Controller, nsforce::Controller<nsforce::kRuntimeJoints>>,
    "the checked controller must be Controller<kRuntimeJoints>");

TEST(realtime_alloc_runtime_joints, the_checked_types_have_the_runtime_joint_count) {
  const nsforce_realtime::Controller controller = nsforce_realtime::paper_controller();
  CHECK_EQ(controller.joint_count(), nsforce_realtime::kJoints);
  CHECK(nsforce_realtime::Robot::dof == nsforce::kRuntimeJoints);
}
