// Bindings of the reference path (task_path.hpp).
#include "bindings.hpp"

namespace nsforce::bindings {

void bind_task_path(py::module_& module) {
  py::class_<TaskPath>(module, "TaskPath",
                       "Rest-to-rest path along x (compiled). Default-construct, set the fields, "
                       "validate(); the keyword constructor validates as 'path'.")
      .def(py::init<>())
      .def(py::init([](double x_start, double x_end, double y, double speed, double ramp_time,
                       double wait, double hold, const Vector2& force) {
             TaskPath path{x_start, x_end, y, speed, ramp_time, wait, hold, force};
             path.validate();
             return path;
           }),
           py::arg("x_start"), py::arg("x_end"), py::arg("y"), py::arg("speed"),
           py::arg("ramp_time"), py::arg("wait"), py::arg("hold"), py::arg("force"))
      .def_readwrite("x_start", &TaskPath::x_start)
      .def_readwrite("x_end", &TaskPath::x_end)
      .def_readwrite("y", &TaskPath::y)
      .def_readwrite("speed", &TaskPath::speed)
      .def_readwrite("ramp_time", &TaskPath::ramp_time)
      .def_readwrite("wait", &TaskPath::wait)
      .def_readwrite("hold", &TaskPath::hold)
      .def_readwrite("force", &TaskPath::force)
      .def("validate", &TaskPath::validate, py::arg("name") = std::string("path"),
           "Raises ValueError naming the field (`<name>.speed`) and the value.")
      .def("duration", &TaskPath::duration, "wait + travel_time() + hold (s).")
      .def("travel_time", &TaskPath::travel_time,
           "|x_end - x_start| / speed + ramp_time (s); 0 for a path that does not move.")
      .def("distance", &TaskPath::distance, "|x_end - x_start| (m).")
      .def("start", &TaskPath::start, "(x_start, y) (m).")
      .def("reference", &TaskPath::reference, py::arg("t"), "The TaskReference at time t (s).");
}

}  // namespace nsforce::bindings
