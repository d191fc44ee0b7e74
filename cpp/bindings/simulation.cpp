// Bindings of the closed loop's settings and metrics (simulation.hpp, metrics.hpp), independent of
// the joint count (per N, the log and the runs: simulation_n.hpp).
#include <cstddef>

#include "bindings.hpp"

namespace nsforce::bindings {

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
}

}  // namespace nsforce::bindings
