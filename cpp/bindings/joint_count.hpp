// Every per-N binding for one joint count N, in the order the areas build on each other. Each
// joints_<N>.cpp instantiates bind_joint_count<N> once: the heavy templates of one N (robot,
// decomposition, controller, plant, closed loop, batch) are compiled in one translation unit, and
// the five units build in parallel (docs/developing.md#build-time).
#pragma once

#include "batch_n.hpp"
#include "bindings.hpp"
#include "controller_n.hpp"
#include "decomposition_n.hpp"
#include "environment_n.hpp"
#include "initial_pose_n.hpp"
#include "robot_n.hpp"
#include "simulation_n.hpp"

namespace nsforce::bindings {

template <int N>
void bind_joint_count(py::module_& module) {
  bind_robot_n<N>(module);
  bind_decomposition_n<N>(module);
  bind_controller_n<N>(module);
  bind_plant_n<N>(module);
  bind_simulation_n<N>(module);
  bind_initial_pose_n<N>(module);
  bind_batch_n<N>(module);
}

}  // namespace nsforce::bindings
