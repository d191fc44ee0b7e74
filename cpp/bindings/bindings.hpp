// nsforce bindings: one source per C++ area, joined in module.cpp into nsforce._core.
#pragma once

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <type_traits>
#include <utility>

#include "nsforce/nsforce.hpp"

namespace nsforce::bindings {

namespace py = pybind11;

/// The joint counts the Python package instantiates; Python picks one from the number of links.
inline constexpr int kMinJoints = 3;
inline constexpr int kMaxJoints = 7;

/// Calls `function(std::integral_constant<int, N>{})` for N = kMinJoints..kMaxJoints.
template <typename Function, int... Offsets>
void for_each_joint_count_impl(Function& function,
                               std::integer_sequence<int, Offsets...> /*unused*/) {
  (function(std::integral_constant<int, kMinJoints + Offsets>{}), ...);
}
template <typename Function>
void for_each_joint_count(Function&& function) {
  for_each_joint_count_impl(function,
                            std::make_integer_sequence<int, kMaxJoints - kMinJoints + 1>{});
}

inline std::string suffixed(const char* name, int joints) {
  return std::string(name) + std::to_string(joints);
}

inline std::uint32_t to_int(Status status) { return static_cast<std::uint32_t>(status); }

// The bindings that do not depend on the joint count, one source per area (module.cpp calls them
// first: the per-N classes refer to these types).
void bind_controller(py::module_& module);
void bind_environment(py::module_& module);
void bind_task_path(py::module_& module);
void bind_trajectory(py::module_& module);
void bind_simulation(py::module_& module);
void bind_initial_pose(py::module_& module);
void bind_batch(py::module_& module);

/// Every per-N class and function for N joints (joint_count.hpp), instantiated by joints_<N>.cpp
/// for N = kMinJoints..kMaxJoints.
template <int N>
void bind_joint_count(py::module_& module);

}  // namespace nsforce::bindings
