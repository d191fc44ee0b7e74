// The bindings of the arm model, for every joint count the package offers (kRuntimeJoints):
// PlanarRobot, Decomposition and decompose, the initial pose. The model itself is compiled in
// instances_model.cpp (docs/developing.md#build-time).
#include "bindings.hpp"
#include "decomposition_n.hpp"
#include "initial_pose_n.hpp"
#include "robot_n.hpp"

namespace nsforce::bindings {

void bind_model(py::module_& module) {
  bind_robot_n<kRuntimeJoints>(module);
  bind_decomposition_n<kRuntimeJoints>(module);
  bind_initial_pose_n<kRuntimeJoints>(module);
}

}  // namespace nsforce::bindings
