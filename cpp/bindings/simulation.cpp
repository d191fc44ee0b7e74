// Bindings of the closed loop (simulation.hpp): path, simulate, metrics, initial pose.
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

py::dict metrics_dict(const Metrics& m) {
  py::dict out;
  out["tangential_error_rms_mm"] = m.tangential_error_rms_mm;
  out["tangential_error_max_mm"] = m.tangential_error_max_mm;
  out["force_error_rms_n"] = m.force_error_rms_n;
  out["force_error_max_n"] = m.force_error_max_n;
  out["obstacle_force_peak_n"] = m.obstacle_force_peak_n;
  out["obstacle_force_mean_contact_n"] = m.obstacle_force_mean_contact_n;
  out["contact_time_s"] = m.contact_time_s;
  out["wall_contact_lost_s"] = m.wall_contact_lost_s;
  out["null_space_error_rms"] = m.null_space_error_rms;
  out["min_manipulability"] = m.min_manipulability;
  out["stable"] = m.stable;
  return out;
}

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
      [](Controller<N>& controller, Plant<N>& plant, const Path& path, const Vector& q0,
         const Vector& dq0, double duration, int decimation, double max_joint_speed) {
        SimulationSettings settings;
        settings.duration = duration;
        settings.control_decimation = decimation;
        settings.max_joint_speed = max_joint_speed;
        Log log;
        {
          py::gil_scoped_release release;
          simulate(controller, plant, path, q0, dq0, settings, log);
        }
        return log;
      },
      py::arg("controller"), py::arg("plant"), py::arg("path"), py::arg("q0"), py::arg("dq0"),
      py::arg("duration"), py::arg("control_decimation"), py::arg("max_joint_speed"));
  module.def(
      "compute_metrics",
      [](const Log& log, const Path& path, double control_period, double start) {
        return metrics_dict(compute_metrics(log, path, control_period, start));
      },
      py::arg("log"), py::arg("path"), py::arg("control_period"), py::arg("start"));
  module.def(
      "initial_pose",
      [](Controller<N>& controller, const Vector2& target, const Vector& seed, double gain,
         double tolerance, int max_iterations) {
        const InitialPose<N> pose =
            initial_pose(controller, target, seed, gain, tolerance, max_iterations);
        return py::make_tuple(pose.q, pose.converged, pose.iterations,
                              pose.null_space_velocity_norm, pose.position_error,
                              std::string(pose.message));
      },
      py::arg("controller"), py::arg("target"), py::arg("seed"), py::arg("gain"),
      py::arg("tolerance"), py::arg("max_iterations"));
}

}  // namespace

void bind_simulation(py::module_& module) {
  py::class_<Path>(module, "Path", "Rest-to-rest path along x (compiled).")
      .def(py::init([](double x_start, double x_end, double y, double speed, double ramp_time,
                       double wait, double hold, const Vector2& force) {
             Path path{x_start, x_end, y, speed, ramp_time, wait, hold, force};
             path.validate();
             return path;
           }),
           py::arg("x_start"), py::arg("x_end"), py::arg("y"), py::arg("speed"),
           py::arg("ramp_time"), py::arg("wait"), py::arg("hold"), py::arg("force"))
      .def_readonly("x_start", &Path::x_start)
      .def_readonly("x_end", &Path::x_end)
      .def_readonly("y", &Path::y)
      .def_readonly("speed", &Path::speed)
      .def_readonly("ramp_time", &Path::ramp_time)
      .def_readonly("wait", &Path::wait)
      .def_readonly("hold", &Path::hold)
      .def_readonly("force", &Path::force)
      .def("duration", &Path::duration)
      .def("travel_time", &Path::travel_time)
      .def("reference", &Path::reference, py::arg("t"));
  module.def("plant_step_count", &plant_step_count, py::arg("duration"), py::arg("dt"));
  module.def("control_decimation", &control_decimation, py::arg("control_period"), py::arg("dt"));
  for_each_joint_count(
      [&module](auto joints) { bind_simulation_n<decltype(joints)::value>(module); });
}

}  // namespace nsforce::bindings
