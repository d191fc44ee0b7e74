// nsforce bindings: one source per C++ area, joined in module.cpp into nsforce._core.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>

#include "instances.hpp"
// What the bindings bind, not the umbrella nsforce.hpp: the glue is the longest source of the
// install, and each header it parses without binding it costs it time
// (docs/developing.md#build-time).
#include "nsforce/batch.hpp"
#include "nsforce/cholesky.hpp"
#include "nsforce/control_law.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/controller_options.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/drive.hpp"
#include "nsforce/drive_plant.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/friction.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/jacobian_derivatives.hpp"
#include "nsforce/low_pass_filter.hpp"
#include "nsforce/metrics.hpp"
#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/orientation.hpp"
#include "nsforce/output_stage.hpp"
#include "nsforce/panda.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/pose_trajectory.hpp"
#include "nsforce/real_robot_simulation.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/robot_task_model.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/spatial_algebra.hpp"
#include "nsforce/spatial_environment.hpp"
#include "nsforce/spatial_joint.hpp"
#include "nsforce/spatial_plant.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/spatial_robot_data.hpp"
#include "nsforce/spatial_simulation.hpp"
#include "nsforce/task_controller.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/task_objectives.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/task_reference.hpp"
#include "nsforce/trajectory.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

NSFORCE_MODEL_INSTANCES(extern);
NSFORCE_CONTROL_INSTANCES(extern);
NSFORCE_TASK_INSTANCES(extern);
NSFORCE_SPATIAL_INSTANCES(extern);
NSFORCE_REAL_ROBOT_INSTANCES(extern);

namespace nsforce::bindings {

namespace py = pybind11;

/// The joint counts the Python package offers: a redundant arm (more joints than the two task
/// coordinates) up to kMaxRuntimeJoints. Its classes are compiled once, for kRuntimeJoints
/// (docs/developing.md#build-time).
inline constexpr int kMinJoints = 3;
inline constexpr int kMaxJoints = kMaxRuntimeJoints;

inline std::uint32_t to_int(Status status) { return static_cast<std::uint32_t>(status); }

/// Runs `call` `count` times and returns the seconds they took (steady clock): a step's own C++
/// cost, timed inside the extension, for the benchmarks that compare it with the binding's.
template <typename Call>
double timed_calls(std::size_t count, const Call& call) {
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < count; ++i) call();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return elapsed.count();
}

// The bindings that do not depend on the joint count, one source per area (module.cpp calls them
// first: the joint-count classes refer to these types).
void bind_controller(py::module_& module);
void bind_environment(py::module_& module);
void bind_task_path(py::module_& module);
void bind_trajectory(py::module_& module);
void bind_simulation(py::module_& module);
void bind_initial_pose(py::module_& module);
void bind_batch(py::module_& module);
// SpatialRobot, compiled only for kRuntimeJoints (spatial_robot.cpp).
void bind_spatial_robot(py::module_& module);
void bind_task_control(py::module_& module);
// The table, poles, spatial plant, pose references and closed loop (spatial_simulation.cpp).
void bind_spatial_simulation(py::module_& module);
// The force sensor and the controller's low-pass filter of the real-robot simulation
// (force_measurement.cpp).
void bind_force_measurement(py::module_& module);
// The drive, friction, compensator and the real robot's closed loop (real_robot.cpp).
void bind_real_robot(py::module_& module);

// The bindings that depend on the joint count, compiled once for kRuntimeJoints: the model
// (joints_model.cpp) and the controller with the closed loop (joints_control.cpp), called in
// this order after the ones above.
void bind_model(py::module_& module);
void bind_control(py::module_& module);

}  // namespace nsforce::bindings
