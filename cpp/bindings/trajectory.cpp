// Bindings of the references of one's own and of the one reference the loop tracks
// (trajectory.hpp): Waypoints, SampledTrajectory and Trajectory, planar (M = 2).
#include <optional>
#include <vector>

#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

using Points = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

std::vector<Vector2> to_points(const Points& rows) {
  std::vector<Vector2> out;
  out.reserve(static_cast<std::size_t>(rows.rows()));
  for (Eigen::Index i = 0; i < rows.rows(); ++i) out.emplace_back(rows(i, 0), rows(i, 1));
  return out;
}

std::vector<Vector2> to_points(const std::optional<Points>& rows) {
  return rows ? to_points(*rows) : std::vector<Vector2>{};
}

Points from_points(const std::vector<Vector2>& points) {
  Points out(static_cast<Eigen::Index>(points.size()), 2);
  for (std::size_t i = 0; i < points.size(); ++i) {
    out.row(static_cast<Eigen::Index>(i)) = points[i].transpose();
  }
  return out;
}

std::optional<Points> optional_points(const std::vector<Vector2>& points) {
  if (points.empty()) return std::nullopt;
  return from_points(points);
}

TaskReference to_reference(const TaskSample<2>& sample) {
  return TaskReference{{}, sample.position, sample.velocity, sample.acceleration, sample.force};
}

}  // namespace

void bind_trajectory(py::module_& module) {
  using Polyline = Waypoints<2>;
  using Samples = SampledTrajectory<2>;
  py::class_<Polyline>(module, "Waypoints",
                       "Polyline through points, each segment rest-to-rest with the line's time "
                       "law (compiled, planar). Default-construct, set the fields, validate(); the "
                       "keyword constructor validates as 'path'.")
      .def(py::init<>())
      .def(py::init([](const Points& points, double speed, double ramp_time, double wait,
                       double hold, double dwell, const Vector2& force) {
             Polyline path;
             path.points = to_points(points);
             path.speed = speed;
             path.ramp_time = ramp_time;
             path.wait = wait;
             path.hold = hold;
             path.dwell = dwell;
             path.force = force;
             path.validate();
             return path;
           }),
           py::arg("points"), py::arg("speed"), py::arg("ramp_time"), py::arg("wait"),
           py::arg("hold"), py::arg("dwell"), py::arg("force"))
      .def_property(
          "points", [](const Polyline& path) { return from_points(path.points); },
          [](Polyline& path, const Points& points) { path.points = to_points(points); },
          "(K, 2) points (m).")
      .def_readwrite("speed", &Polyline::speed)
      .def_readwrite("ramp_time", &Polyline::ramp_time)
      .def_readwrite("wait", &Polyline::wait)
      .def_readwrite("hold", &Polyline::hold)
      .def_readwrite("dwell", &Polyline::dwell)
      .def_readwrite("force", &Polyline::force)
      .def("validate", &Polyline::validate, py::arg("name") = std::string("path"),
           "Raises ValueError naming the field (`<name>.points[1]`) and the value.")
      .def("duration", &Polyline::duration, "wait + travel_time() + hold (s).")
      .def("travel_time", &Polyline::travel_time,
           "The segments' rest-to-rest times plus the dwells at the interior points (s).")
      .def("start", &Polyline::start, "points[0] (m).")
      .def(
          "reference",
          [](const Polyline& path, double t) { return to_reference(path.reference(t)); },
          py::arg("t"), "The TaskReference at time t (s).");
  py::class_<Samples>(module, "SampledTrajectory",
                      "Reference sampled at times, interpolated (compiled, planar): quintic or "
                      "cubic Hermite, or a C2 spline clamped at rest. The keyword constructor "
                      "validates as 'path'.")
      .def(py::init<>())
      .def(py::init([](const std::vector<double>& times, const Points& positions,
                       const std::optional<Points>& velocities,
                       const std::optional<Points>& accelerations,
                       const std::optional<Points>& forces, const Vector2& force) {
             Samples path(times, to_points(positions), to_points(velocities),
                          to_points(accelerations), to_points(forces), force);
             path.validate();
             return path;
           }),
           py::arg("times"), py::arg("positions"), py::arg("velocities") = py::none(),
           py::arg("accelerations") = py::none(), py::arg("forces") = py::none(),
           py::arg("force") = Samples().force())
      .def_property_readonly("times", &Samples::times, "(K,) times (s).")
      .def_property_readonly(
          "positions", [](const Samples& path) { return from_points(path.positions()); },
          "(K, 2) positions (m).")
      .def_property_readonly(
          "velocities", [](const Samples& path) { return optional_points(path.velocities()); },
          "(K, 2) velocities (m/s) or None.")
      .def_property_readonly(
          "accelerations",
          [](const Samples& path) { return optional_points(path.accelerations()); },
          "(K, 2) accelerations (m/s^2) or None.")
      .def_property_readonly(
          "forces", [](const Samples& path) { return optional_points(path.forces()); },
          "(K, 2) desired forces (N) or None.")
      .def_property_readonly("force", &Samples::force,
                             "The constant desired force without forces (N).")
      .def_property_readonly("interpolation", &Samples::interpolation,
                             "'quintic', 'cubic' or 'spline'.")
      .def("validate", &Samples::validate, py::arg("name") = std::string("path"),
           "Raises ValueError naming the field (`<name>.times[3]`) and the value.")
      .def("duration", &Samples::duration, "The last time (s).")
      .def("start", &Samples::start, "The first position (m).")
      .def(
          "reference",
          [](const Samples& path, double t) { return to_reference(path.reference(t)); },
          py::arg("t"), "The TaskReference at time t (s).");
  py::class_<Trajectory>(module, "Trajectory",
                         "The reference a run tracks: a TaskPath, Waypoints or SampledTrajectory "
                         "(compiled; each converts implicitly).")
      .def(py::init<>())
      .def(py::init<TaskPath>(), py::arg("path"))
      .def(py::init<Polyline>(), py::arg("path"))
      .def(py::init<Samples>(), py::arg("path"))
      .def_property_readonly("kind", &Trajectory::kind, "'line', 'waypoints' or 'samples'.")
      .def("validate", &Trajectory::validate, py::arg("name") = std::string("path"),
           "The held reference's validate(name).")
      .def("duration", &Trajectory::duration, "Duration (s).")
      .def("start", &Trajectory::start, "Where the reference starts (m).")
      .def("reference", &Trajectory::reference, py::arg("t"), "The TaskReference at time t (s).");
  py::implicitly_convertible<TaskPath, Trajectory>();
  py::implicitly_convertible<Polyline, Trajectory>();
  py::implicitly_convertible<Samples, Trajectory>();
}

}  // namespace nsforce::bindings
