// Bindings of the controller (controller.hpp) and the secondary task (objectives.hpp).
#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

template <int N>
void bind_controller_n(py::module_& module) {
  using Ctrl = Controller<N>;
  using Command = ControlCommand<N>;
  using Vector = VectorN<N>;
  py::class_<Command>(module, suffixed("ControlCommand", N).c_str(),
                      "Result of one controller step: torque (n,) N m and status bits.")
      .def_readonly("torque", &Command::torque)
      .def_property_readonly("status",
                             [](const Command& c) { return static_cast<std::uint32_t>(c.status); })
      .def_readonly("task_acceleration", &Command::task_acceleration)
      .def_readonly("null_space_velocity", &Command::null_space_velocity)
      .def_readonly("null_space_acceleration", &Command::null_space_acceleration)
      .def_readonly("null_space_error", &Command::null_space_error)
      .def_readonly("task_conditioning", &Command::task_conditioning)
      .def_readonly("manipulability", &Command::manipulability);

  using Options = ControllerOptions<N>;
  py::class_<Options>(module, suffixed("ControllerOptions", N).c_str(),
                      "Controller options (compiled); the controller validates them.")
      .def(py::init<>())
      .def_readwrite("inverse", &Options::inverse)
      .def_readwrite("null_space_law", &Options::null_space_law)
      .def_readwrite("control_period", &Options::control_period)
      .def_readwrite("posture", &Options::posture)
      .def_readwrite("posture_stiffness", &Options::posture_stiffness)
      .def_readwrite("posture_damping", &Options::posture_damping)
      .def_readwrite("singularity_warning", &Options::singularity_warning)
      .def_readwrite("regularization_onset", &Options::regularization_onset)
      .def_readwrite("safe_mode", &Options::safe_mode)
      .def_readwrite("safe_damping", &Options::safe_damping)
      .def_readwrite("hold_cycles", &Options::hold_cycles)
      .def_readwrite("input_limits", &Options::input_limits)
      .def_readwrite("torque_limit", &Options::torque_limit)
      .def_readwrite("torque_rate_limit", &Options::torque_rate_limit)
      .def(
          "validate", &Options::validate, py::arg("name") = std::string(),
          "Raises ValueError naming the field (bare by default: `torque_limit[2]`) and the value.");

  py::class_<Ctrl>(module, suffixed("Controller", N).c_str(),
                   "The paper's controller (compiled). Use nsforce.Controller.")
      .def(py::init<const PlanarRobot<N>&, const ControllerGains&, const SecondaryTask&,
                    const ControllerOptions<N>&>(),
           py::arg("robot"), py::arg("gains"), py::arg("secondary"), py::arg("options"),
           "Validates the gains ('gains'), the secondary task ('secondary') and the options "
           "(bare field names).")
      .def(
          "step",
          [](Ctrl& c, py::handle q, py::handle dq, const TaskReference& reference,
             py::handle measured_force) -> Command {
            // Non-finite values pass: the step flags them (Status::invalid_input).
            return c.step(vector_argument<Vector>(q, "q", Finite::allowed),
                          vector_argument<Vector>(dq, "dq", Finite::allowed), reference,
                          vector_argument<Vector2>(measured_force, "measured_force",
                                                   Finite::allowed));
          },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"))
      .def(
          "noop_step",
          [](Ctrl& /*controller*/, py::handle /*q*/, py::handle /*dq*/,
             const TaskReference& /*reference*/,
             py::handle /*measured_force*/) -> Command { return Command{}; },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"),
          "Does nothing, with step's signature and return type: the binding's own cost, for "
          "benchmarks.")
      .def(
          "set_gains",
          [](Ctrl& c, const ControllerGains& gains) {
            return static_cast<std::uint32_t>(c.set_gains(gains));
          },
          py::arg("gains"))
      .def("reset", py::overload_cast<const Vector&>(&Ctrl::reset), py::arg("applied_torque"))
      .def_property_readonly("options", &Ctrl::options)
      .def_property_readonly("gains", &Ctrl::gains)
      .def_property_readonly("secondary", &Ctrl::secondary)
      .def_property_readonly("robot", &Ctrl::robot)
      .def("desired_null_space_velocity", &Ctrl::desired_null_space_velocity, py::arg("q"))
      .def("desired_null_space_acceleration", &Ctrl::desired_null_space_acceleration, py::arg("q"),
           py::arg("dq"));

  module.def("torque_cost_gradient", &torque_cost_gradient<N>, py::arg("robot"), py::arg("q"),
             py::arg("force"));
  module.def("torque_cost", &torque_cost<N>, py::arg("robot"), py::arg("q"), py::arg("force"));
  module.def("manipulability", &manipulability<N>, py::arg("robot"), py::arg("q"));
  module.def("manipulability_gradient", &manipulability_gradient<N>, py::arg("robot"),
             py::arg("q"));
}

}  // namespace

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
      .def_readwrite("force", &SecondaryTask::force)
      .def("validate", &SecondaryTask::validate, py::arg("name") = std::string("secondary"),
           "Raises ValueError naming the field (`<name>.w_man`) and the value.");
  py::class_<TaskReference>(module, "TaskReference", "Task reference at one instant (compiled).")
      .def(py::init<>())
      .def(py::init([](const Vector2& position, const Vector2& velocity,
                       const Vector2& acceleration, const Vector2& force) {
             return TaskReference{position, velocity, acceleration, force};
           }),
           py::arg("position"), py::arg("velocity"), py::arg("acceleration"), py::arg("force"))
      .def_readwrite("position", &TaskReference::position)
      .def_readwrite("velocity", &TaskReference::velocity)
      .def_readwrite("acceleration", &TaskReference::acceleration)
      .def_readwrite("force", &TaskReference::force);
  for_each_joint_count(
      [&module](auto joints) { bind_controller_n<decltype(joints)::value>(module); });
}

}  // namespace nsforce::bindings
