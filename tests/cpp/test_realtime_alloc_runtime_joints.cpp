// The allocation checks of test_realtime_alloc.cpp for the joint count chosen at run time: the
// same paths, the same two checks, on the paper's 4-joint arm as PlanarRobot<kRuntimeJoints>,
// Controller<kRuntimeJoints> and Plant<kRuntimeJoints> (the types the Python extension runs).
#define NSFORCE_REALTIME_RUNTIME_JOINTS
#include "test_realtime_alloc.cpp"  // NOLINT(bugprone-suspicious-include)
