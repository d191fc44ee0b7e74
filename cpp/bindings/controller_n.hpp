// Bindings of Controller<N>, its options and command, and the secondary-task functions for N
// joints (controller.hpp, objectives.hpp).
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include "arguments.hpp"
#include "bindings.hpp"
#include "robot_n.hpp"

namespace nsforce::bindings {

template <int N>
void bind_controller_n(py::module_& module) {
  using Ctrl = Controller<N>;
  using Command = ControlCommand<N>;
  using Vector = VectorN<N>;
  py::class_<Command>(module, "ControlCommand",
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
  py::class_<Options>(module, "ControllerOptions",
                      "Controller options (compiled) for an arm of `joints` joints; the "
                      "controller validates them.")
      .def(py::init<int>(), py::arg("joints"))
      .def_readwrite("inverse", &Options::inverse)
      .def_readwrite("null_space_law", &Options::null_space_law)
      .def_readwrite("control_period", &Options::control_period)
      .def_property("posture", joint_vector_getter(&Options::posture),
                    joint_vector_setter(&Options::posture, "posture"))
      .def_readwrite("posture_stiffness", &Options::posture_stiffness)
      .def_readwrite("posture_damping", &Options::posture_damping)
      .def_readwrite("singularity_warning", &Options::singularity_warning)
      .def_readwrite("regularization_onset", &Options::regularization_onset)
      .def_readwrite("safe_mode", &Options::safe_mode)
      .def_readwrite("safe_damping", &Options::safe_damping)
      .def_readwrite("hold_cycles", &Options::hold_cycles)
      .def_readwrite("input_limits", &Options::input_limits)
      .def_property("torque_limit", joint_vector_getter(&Options::torque_limit),
                    joint_vector_setter(&Options::torque_limit, "torque_limit"))
      .def_property("torque_rate_limit", joint_vector_getter(&Options::torque_rate_limit),
                    joint_vector_setter(&Options::torque_rate_limit, "torque_rate_limit"))
      .def(
          "validate",
          [](const Options& options, const std::string& name) {
            options.validate(name, static_cast<int>(options.posture.size()));
          },
          py::arg("name") = std::string(),
          "Raises ValueError naming the field (bare by default: `torque_limit[2]`) and the value.");

  py::class_<Ctrl>(module, "Controller",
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
            return c.step(
                vector_argument<Vector>(q, "q", Finite::allowed, c.joint_count()),
                vector_argument<Vector>(dq, "dq", Finite::allowed, c.joint_count()), reference,
                vector_argument<Vector2>(measured_force, "measured_force", Finite::allowed));
          },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"))
      .def(
          "noop_step",
          [](Ctrl& /*controller*/, py::handle /*q*/, py::handle /*dq*/,
             const TaskReference& /*reference*/,
             py::handle /*measured_force*/) -> Command { return Command(); },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"),
          "Does nothing, with step's signature and return type: the binding's own cost, for "
          "benchmarks.")
      .def(
          "timed_steps",
          [](Ctrl& c, py::handle q, py::handle dq, const TaskReference& reference,
             py::handle measured_force, std::size_t count) {
            const Vector q_in = vector_argument<Vector>(q, "q", Finite::allowed, c.joint_count());
            const Vector dq_in =
                vector_argument<Vector>(dq, "dq", Finite::allowed, c.joint_count());
            const Vector2 force_in =
                vector_argument<Vector2>(measured_force, "measured_force", Finite::allowed);
            return timed_calls(count, [&] { c.step(q_in, dq_in, reference, force_in); });
          },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"),
          py::arg("count"),
          "step() `count` times in C++ on the same input (converted once, outside the timed "
          "loop); returns the seconds they took: the C++ step's own cost, for benchmarks.")
      .def(
          "set_gains",
          [](Ctrl& c, const ControllerGains& gains) {
            return static_cast<std::uint32_t>(c.set_gains(gains));
          },
          py::arg("gains"))
      .def(
          "reset",
          [](Ctrl& c, py::handle applied_torque) {
            c.reset(vector_argument<Vector>(applied_torque, "applied_torque", Finite::allowed,
                                            c.joint_count()));
          },
          py::arg("applied_torque"))
      .def_property_readonly("options", &Ctrl::options)
      .def_property_readonly("gains", &Ctrl::gains)
      .def_property_readonly("secondary", &Ctrl::secondary)
      .def_property_readonly("robot", &Ctrl::robot)
      .def(
          "desired_null_space_velocity",
          [](Ctrl& c, py::handle q) { return c.desired_null_space_velocity(angles(c.robot(), q)); },
          py::arg("q"))
      .def(
          "desired_null_space_acceleration",
          [](Ctrl& c, py::handle q, py::handle dq) {
            return c.desired_null_space_acceleration(angles(c.robot(), q), rates(c.robot(), dq));
          },
          py::arg("q"), py::arg("dq"));

  using Robot = PlanarRobot<N>;
  module.def(
      "torque_cost_gradient",
      [](const Robot& robot, py::handle q, const Vector2& force) {
        return torque_cost_gradient(robot, angles(robot, q), force);
      },
      py::arg("robot"), py::arg("q"), py::arg("force"));
  module.def(
      "torque_cost",
      [](const Robot& robot, py::handle q, const Vector2& force) {
        return torque_cost(robot, angles(robot, q), force);
      },
      py::arg("robot"), py::arg("q"), py::arg("force"));
  module.def(
      "manipulability",
      [](const Robot& robot, py::handle q) { return manipulability(robot, angles(robot, q)); },
      py::arg("robot"), py::arg("q"));
  module.def(
      "manipulability_gradient",
      [](const Robot& robot, py::handle q) {
        return manipulability_gradient(robot, angles(robot, q));
      },
      py::arg("robot"), py::arg("q"));
}

}  // namespace nsforce::bindings
