// Bindings of Controller<N>, its options and command, and the secondary-task functions for N
// joints (controller.hpp, objectives.hpp).
// Included by joint_count.hpp: compiled once per joint count, in joints_<N>.cpp.
#pragma once

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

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

}  // namespace nsforce::bindings
