// Bindings of the controller's configuration (controller.hpp, objectives.hpp) that does not depend
// on the joint count: enums, limits, gains, secondary task, task reference (per N:
// controller_n.hpp).
#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

void bind_controller(py::module_& module) {
  py::enum_<InverseType>(module, "InverseType")
      .value("dynamically_consistent", InverseType::dynamically_consistent)
      .value("moore_penrose", InverseType::moore_penrose);
  py::enum_<NullSpaceLaw>(module, "NullSpaceLaw")
      .value("velocity", NullSpaceLaw::velocity)
      .value("posture", NullSpaceLaw::posture)
      .value("none", NullSpaceLaw::none);
  py::enum_<SafeMode>(module, "SafeMode")
      .value("zero", SafeMode::zero)
      .value("damping", SafeMode::damping)
      .value("hold", SafeMode::hold);
  py::class_<InputLimits>(module, "InputLimits", "Per-field input magnitude limits (compiled).")
      .def(py::init<>())
      .def_readwrite("joint_angle", &InputLimits::joint_angle)
      .def_readwrite("joint_velocity", &InputLimits::joint_velocity)
      .def_readwrite("position", &InputLimits::position)
      .def_readwrite("velocity", &InputLimits::velocity)
      .def_readwrite("acceleration", &InputLimits::acceleration)
      .def_readwrite("force", &InputLimits::force)
      .def("validate", &InputLimits::validate, py::arg("name") = std::string("input_limits"),
           "Raises ValueError naming the field (`<name>.force`) and the value.");
  py::class_<ControllerGains>(module, "ControllerGains",
                              "Task gains (2x2) and kn (compiled). The keyword constructor does "
                              "not validate: validate() or the controller does.")
      .def(py::init<>())
      .def(py::init([](const Matrix2& kp, const Matrix2& kv, const Matrix2& kf, double kn) {
             ControllerGains gains;
             gains.kp = kp;
             gains.kv = kv;
             gains.kf = kf;
             gains.kn = kn;
             return gains;
           }),
           py::arg("kp"), py::arg("kv"), py::arg("kf"), py::arg("kn"))
      .def_readwrite("kp", &ControllerGains::kp)
      .def_readwrite("kv", &ControllerGains::kv)
      .def_readwrite("kf", &ControllerGains::kf)
      .def_readwrite("kn", &ControllerGains::kn)
      .def("validate", &ControllerGains::validate, py::arg("name") = std::string("gains"),
           "Raises ValueError naming the gain, its value and why it is refused.");
  module.def(
      "gains_problem",
      [](const ControllerGains& gains) -> py::object {
        const char* problem = detail::gains_problem(gains);
        if (problem == nullptr) return py::none();
        return py::str(problem);
      },
      py::arg("gains"),
      "The check of Controller.set_gains (no value in the message), or None for valid gains.");
  py::class_<SecondaryTask>(module, "SecondaryTask",
                            "Secondary-task weights (compiled). Default-construct, set the "
                            "fields, validate(); the keyword constructor validates as "
                            "'secondary'.")
      .def(py::init<>())
      .def(py::init([](double w_tau, double w_man, double k_o, const Vector2& force) {
             SecondaryTask task;
             task.torque_weight = w_tau;
             task.manipulability_weight = w_man;
             task.step = k_o;
             task.force = force;
             task.validate();
             return task;
           }),
           py::arg("w_tau"), py::arg("w_man"), py::arg("k_o"), py::arg("force"))
      .def_readwrite("w_tau", &SecondaryTask::torque_weight)
      .def_readwrite("w_man", &SecondaryTask::manipulability_weight)
      .def_readwrite("k_o", &SecondaryTask::step)
      .def_readwrite("w_lim", &SecondaryTask::joint_limit_weight,
                     "The joint-limit cost's weight (no effect on the planar arm: no limits).")
      .def_readwrite("force", &SecondaryTask::force)
      .def("validate", &SecondaryTask::validate, py::arg("name") = std::string("secondary"),
           "Raises ValueError naming the field (`<name>.w_man`) and the value.");
  py::class_<TaskReference>(module, "TaskReference", "Task reference at one instant (compiled).")
      .def(py::init<>())
      .def(py::init([](const Vector2& position, const Vector2& velocity,
                       const Vector2& acceleration, const Vector2& force) {
             return TaskReference{{}, position, velocity, acceleration, force};
           }),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration"), py::arg("force"))
      .def_readwrite("position", &TaskReference::position)
      .def_readwrite("velocity", &TaskReference::velocity)
      .def_readwrite("acceleration", &TaskReference::acceleration)
      .def_readwrite("force", &TaskReference::force);
}

}  // namespace nsforce::bindings
