// Bindings of SimulationLog<N>, simulate and compute_metrics for N joints (simulation.hpp,
// simulation_log.hpp, metrics.hpp).
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include <cstddef>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

template <int N>
void bind_simulation_n(py::module_& module) {
  using Log = SimulationLog<N>;
  using Vector = VectorN<N>;
  py::class_<Log>(module, "SimulationLog", "Closed-loop log (compiled).")
      .def_readonly("time", &Log::time)
      .def_readonly("q", &Log::q)
      .def_readonly("dq", &Log::dq)
      .def_readonly("torque", &Log::torque)
      .def_readonly("x", &Log::x)
      .def_readonly("x_desired", &Log::x_desired)
      .def_readonly("force", &Log::force)
      .def_readonly("obstacle_force", &Log::obstacle_force)
      .def_readonly("null_space_error", &Log::null_space_error)
      .def_readonly("manipulability", &Log::manipulability)
      .def_readonly("status", &Log::status)
      .def_readonly("samples", &Log::samples)
      .def_readonly("plant_steps", &Log::plant_steps)
      .def_readonly("diverged", &Log::diverged);
  module.def(
      "simulate",
      [](const Controller<N>& controller, const Plant<N>& plant, const Trajectory& path,
         py::handle q0_value, py::handle dq0_value, const SimulationSettings& settings) {
        const int n = controller.joint_count();
        const Vector q0 = vector_argument<Vector>(q0_value, "q0", Finite::allowed, n);
        const Vector dq0 = vector_argument<Vector>(dq0_value, "dq0", Finite::allowed, n);
        Log log;
        {
          py::gil_scoped_release release;
          // Copies, as the batch runs them: the caller's prototypes stay as they are.
          Controller<N> running_controller = controller;
          Plant<N> running_plant = plant;
          simulate(running_controller, running_plant, path, q0, dq0, settings, log);
        }
        return log;
      },
      py::arg("controller"), py::arg("plant"), py::arg("path"), py::arg("q0"), py::arg("dq0"),
      py::arg("settings"),
      "Runs the closed loop on copies of the controller and the plant (GIL released); raises "
      "ValueError for an invalid path ('path') or settings ('settings').");
  module.def(
      "compute_metrics",
      [](const Log& log, const Trajectory& path, const SimulationSettings& settings) {
        return compute_metrics(log, path, settings);
      },
      py::arg("log"), py::arg("path"), py::arg("settings"),
      "The metrics of a log over t >= settings.metrics_start.");
}

}  // namespace nsforce::bindings
