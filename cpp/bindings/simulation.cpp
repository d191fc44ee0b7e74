// Bindings of the closed loop (simulation.hpp, simulation_log.hpp, metrics.hpp).
#include <cstddef>

#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

template <int N>
void bind_simulation_n(py::module_& module) {
  using Log = SimulationLog<N>;
  using Vector = VectorN<N>;
  py::class_<Log>(module, suffixed("SimulationLog", N).c_str(), "Closed-loop log (compiled).")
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
         const Vector& q0, const Vector& dq0, const SimulationSettings& settings) {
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

}  // namespace

void bind_simulation(py::module_& module) {
  py::class_<SimulationSettings>(module, "SimulationSettings",
                                 "Closed-loop settings (compiled): default-construct, set the "
                                 "fields, validate().")
      .def(py::init<>())
      .def_readwrite("duration", &SimulationSettings::duration)
      .def_readwrite("control_period", &SimulationSettings::control_period)
      .def_readwrite("max_joint_speed", &SimulationSettings::max_joint_speed)
      .def_readwrite("metrics_start", &SimulationSettings::metrics_start)
      .def("validate", &SimulationSettings::validate, py::arg("name") = std::string("settings"),
           "Raises ValueError naming the field (`<name>.duration`) and the value.");
  py::class_<Metrics>(module, "Metrics", "Closed-loop metrics of a run (compiled, read-only).")
      .def_readonly("tangential_error_rms_mm", &Metrics::tangential_error_rms_mm)
      .def_readonly("tangential_error_max_mm", &Metrics::tangential_error_max_mm)
      .def_readonly("force_error_rms_n", &Metrics::force_error_rms_n)
      .def_readonly("force_error_max_n", &Metrics::force_error_max_n)
      .def_readonly("obstacle_force_peak_n", &Metrics::obstacle_force_peak_n)
      .def_readonly("obstacle_force_mean_contact_n", &Metrics::obstacle_force_mean_contact_n)
      .def_readonly("contact_time_s", &Metrics::contact_time_s)
      .def_readonly("wall_contact_lost_s", &Metrics::wall_contact_lost_s)
      .def_readonly("null_space_error_rms", &Metrics::null_space_error_rms)
      .def_readonly("min_manipulability", &Metrics::min_manipulability)
      .def_readonly("stable", &Metrics::stable)
      .def(
          "as_dict",
          [](const Metrics& metrics) {
            const auto values = metric_values(metrics);
            py::dict out;
            for (std::size_t i = 0; i + 1 < metric_names.size(); ++i) {
              out[py::str(metric_names[i])] = values[i];
            }
            out[py::str(metric_names.back())] = metrics.stable;
            return out;
          },
          "The metrics by name in METRIC_NAMES order (floats; `stable` a bool).");
  py::tuple names(metric_names.size());
  for (std::size_t i = 0; i < metric_names.size(); ++i) names[i] = py::str(metric_names[i]);
  module.attr("METRIC_NAMES") = names;
  module.def("plant_step_count", &plant_step_count, py::arg("duration"), py::arg("dt"));
  module.def("control_decimation", py::overload_cast<double, double>(&control_decimation),
             py::arg("control_period"), py::arg("dt"));
  for_each_joint_count(
      [&module](auto joints) { bind_simulation_n<decltype(joints)::value>(module); });
}

}  // namespace nsforce::bindings
