// Bindings of InitialPose<N>, initial_pose and find_initial_pose (initial_pose.hpp), and the
// exception find_initial_pose throws.
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

/// Thrown by find_initial_pose; Python sees it as nsforce._core.InitialPoseError (a ValueError).
struct InitialPoseFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A vector as Python prints a list of floats: `[-0.35, 0.65]`.
template <typename Vector>
std::string python_list(const Vector& values) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0) text += ", ";
    text += detail::format_python_float(values(i));
  }
  return text + "]";
}

/// `value` as Python's format(value, ".3g").
inline std::string three_digits(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", value);
  return buffer;
}

template <int N>
void bind_initial_pose_n(py::module_& module) {
  using Pose = InitialPose<N>;
  using Vector = VectorN<N>;
  py::class_<Pose>(module, "InitialPose", "Outcome of initial_pose (compiled, read-only).")
      .def_readonly("q", &Pose::q)
      .def_readonly("converged", &Pose::converged)
      .def_readonly("iterations", &Pose::iterations)
      .def_readonly("null_space_velocity_norm", &Pose::null_space_velocity_norm)
      .def_readonly("position_error", &Pose::position_error)
      .def_property_readonly("message", [](const Pose& pose) { return std::string(pose.message); });
  module.def(
      "initial_pose",
      [](const PlanarRobot<N>& robot, const SecondaryTask& secondary, const Vector2& target,
         py::handle seed, const InitialPoseSettings& settings) {
        return initial_pose(
            robot, secondary, target,
            vector_argument<Vector>(seed, "seed", Finite::allowed, robot.joint_count()), settings);
      },
      py::arg("robot"), py::arg("secondary"), py::arg("target"), py::arg("seed"),
      py::arg("settings"),
      "The pose on `target` at the optimum of the secondary task, searched from `seed`; reports "
      "failure in the result. Raises ValueError for invalid secondary or settings.");
  module.def(
      "find_initial_pose",
      [](const PlanarRobot<N>& robot, const SecondaryTask& secondary, const Vector2& target,
         py::handle seed_value, const InitialPoseSettings& settings) -> Vector {
        const Vector seed =
            vector_argument<Vector>(seed_value, "seed", Finite::allowed, robot.joint_count());
        const Pose pose = initial_pose(robot, secondary, target, seed, settings);
        if (!pose.converged) {
          throw InitialPoseFailure(
              std::string("initial pose: ") + pose.message + " (start point " +
              python_list(target) + ", seed " + python_list(seed) + ", " +
              std::to_string(pose.iterations) +
              " iterations, |phid| = " + three_digits(pose.null_space_velocity_norm) +
              " rad/s, position error " + three_digits(pose.position_error) + " m)");
        }
        return pose.q;
      },
      py::arg("robot"), py::arg("secondary"), py::arg("target"), py::arg("seed"),
      py::arg("settings"), "initial_pose(...).q; raises InitialPoseError when it fails.");
}

}  // namespace nsforce::bindings
