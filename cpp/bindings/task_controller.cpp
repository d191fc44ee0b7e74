// Bindings of the general controller for the tasks of 3 and 6 dimensions (task_controller.hpp,
// robot_task_controller.hpp): their gains, secondary task, reference, command and decomposition,
// and the three controllers (planar pose, spatial position, spatial pose). The glue only: the
// templates are compiled in instances_task.cpp (docs/developing.md#build-time).
#include <cstdint>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

using Vector = VectorN<kRuntimeJoints>;

template <int M>
std::string suffix() {
  return std::to_string(M);
}

/// ControllerGains{M}, SecondaryTask{M}, TaskReference{M}, ControlCommand{M}, Decomposition{M}.
template <int M>
void bind_task_types(py::module_& module) {
  using Gains = ControllerGainsOf<M>;
  using Matrix = MatrixMM<M>;
  using TaskVector = VectorM<M>;
  py::class_<Gains>(module, ("ControllerGains" + suffix<M>()).c_str(),
                    "Task gains (M x M) and kn (compiled). The keyword constructor does not "
                    "validate: validate() or the controller does.")
      .def(py::init<>())
      .def(py::init([](const Matrix& kp, const Matrix& kv, const Matrix& kf, double kn) {
             Gains gains;
             gains.kp = kp;
             gains.kv = kv;
             gains.kf = kf;
             gains.kn = kn;
             return gains;
           }),
           py::arg("kp"), py::arg("kv"), py::arg("kf"), py::arg("kn"))
      .def_readwrite("kp", &Gains::kp)
      .def_readwrite("kv", &Gains::kv)
      .def_readwrite("kf", &Gains::kf)
      .def_readwrite("kn", &Gains::kn)
      .def("validate", &Gains::validate, py::arg("name") = std::string("gains"),
           "Raises ValueError naming the gain, its value and why it is refused.");
  module.def(
      "gains_problem",
      [](const Gains& gains) -> py::object {
        const char* problem = detail::gains_problem<M>(gains);
        if (problem == nullptr) return py::none();
        return py::str(problem);
      },
      py::arg("gains"));

  using Secondary = SecondaryTaskOf<M>;
  py::class_<Secondary>(module, ("SecondaryTask" + suffix<M>()).c_str(),
                        "Secondary-task weights of an M-dimensional task (compiled).")
      .def(py::init<>())
      .def(py::init([](double w_tau, double w_man, double k_o, const TaskVector& force) {
             Secondary task;
             task.torque_weight = w_tau;
             task.manipulability_weight = w_man;
             task.step = k_o;
             task.force = force;
             task.validate();
             return task;
           }),
           py::arg("w_tau"), py::arg("w_man"), py::arg("k_o"), py::arg("force"))
      .def_readwrite("w_tau", &Secondary::torque_weight)
      .def_readwrite("w_man", &Secondary::manipulability_weight)
      .def_readwrite("k_o", &Secondary::step)
      .def_readwrite("w_lim", &Secondary::joint_limit_weight)
      .def_readwrite("force", &Secondary::force)
      .def("validate", &Secondary::validate, py::arg("name") = std::string("secondary"));

  using Reference = TaskReferenceOf<M>;
  using Position = VectorM<task_position_dim<M>>;
  py::class_<Reference> reference(module, ("TaskReference" + suffix<M>()).c_str(),
                                  "Reference of an M-dimensional task at one instant (compiled).");
  reference.def(py::init<>())
      .def_readwrite("position", &Reference::position)
      .def_readwrite("velocity", &Reference::velocity)
      .def_readwrite("acceleration", &Reference::acceleration)
      .def_readwrite("force", &Reference::force);
  if constexpr (M == 6) {
    reference
        .def(py::init([](const Position& position, const TaskVector& velocity,
                         const TaskVector& acceleration, const TaskVector& force,
                         const Eigen::Matrix3d& orientation) {
               Reference r;
               r.position = position;
               r.velocity = velocity;
               r.acceleration = acceleration;
               r.force = force;
               r.orientation = orientation;
               return r;
             }),
             py::arg("position"), py::arg("velocity"), py::arg("acceleration"), py::arg("force"),
             py::arg("orientation"))
        .def_readwrite("orientation", &Reference::orientation);
  } else {
    reference.def(py::init([](const Position& position, const TaskVector& velocity,
                              const TaskVector& acceleration, const TaskVector& force) {
                    Reference r;
                    r.position = position;
                    r.velocity = velocity;
                    r.acceleration = acceleration;
                    r.force = force;
                    return r;
                  }),
                  py::arg("position"), py::arg("velocity"), py::arg("acceleration"),
                  py::arg("force"));
  }

  using Command = ControlCommand<kRuntimeJoints, M>;
  py::class_<Command>(module, ("ControlCommand" + suffix<M>()).c_str(),
                      "Result of one step of an M-dimensional task's controller.")
      .def_readonly("torque", &Command::torque)
      .def_property_readonly("status",
                             [](const Command& c) { return static_cast<std::uint32_t>(c.status); })
      .def_readonly("task_acceleration", &Command::task_acceleration)
      .def_readonly("null_space_velocity", &Command::null_space_velocity)
      .def_readonly("null_space_acceleration", &Command::null_space_acceleration)
      .def_readonly("null_space_error", &Command::null_space_error)
      .def_readonly("task_conditioning", &Command::task_conditioning)
      .def_readonly("manipulability", &Command::manipulability);

  using Decomp = Decomposition<kRuntimeJoints, M>;
  const auto copy = py::return_value_policy::copy;
  py::class_<Decomp>(module, ("Decomposition" + suffix<M>()).c_str(),
                     "Task / null-space decomposition of an M-dimensional task at one state.")
      .def_property_readonly("jbar", &Decomp::jbar, copy)
      .def_property_readonly("nbar", &Decomp::nbar, copy)
      .def_property_readonly("task_inertia", &Decomp::task_inertia, copy)
      .def_property_readonly("task_inertia_inverse", &Decomp::task_inertia_inverse, copy)
      .def_property_readonly("null_space_inertia", &Decomp::null_space_inertia, copy)
      .def_property_readonly("null_space_inertia_inverse", &Decomp::null_space_inertia_inverse,
                             copy)
      .def_property_readonly("jbar_dot", &Decomp::jbar_dot, copy)
      .def_property_readonly("nbar_dot", &Decomp::nbar_dot, copy)
      .def_property_readonly("mass_inverse", &Decomp::mass_inverse, copy)
      .def_property_readonly("mass_dot", &Decomp::mass_dot, copy)
      .def_property_readonly("task_conditioning", &Decomp::task_conditioning)
      .def_property_readonly("inverse", [](const Decomp& d) {
        return d.inverse() == InverseType::dynamically_consistent ? "dynamically_consistent"
                                                                  : "moore_penrose";
      });
}

/// The controller of `Robot`'s M-dimensional task, as `name`.
template <template <int> class Robot, int M>
void bind_task_controller(py::module_& module, const char* name) {
  using Ctrl = RobotTaskController<Robot, kRuntimeJoints, M>;
  using Command = typename Ctrl::Command;
  using Reference = typename Ctrl::Reference;
  using TaskVector = typename Ctrl::TaskVector;
  py::class_<Ctrl>(module, name, "The paper's controller for this task (compiled).")
      .def(py::init<const Robot<kRuntimeJoints>&, const ControllerGainsOf<M>&,
                    const SecondaryTaskOf<M>&, const ControllerOptions<kRuntimeJoints>&, double>(),
           py::arg("robot"), py::arg("gains"), py::arg("secondary"), py::arg("options"),
           py::arg("characteristic_length"),
           "Validates the gains ('gains'), the secondary task ('secondary'), the options (bare "
           "field names) and characteristic_length.")
      .def(
          "step",
          [](Ctrl& c, py::handle q, py::handle dq, const Reference& reference,
             py::handle measured_force) -> Command {
            return c.step(
                vector_argument<Vector>(q, "q", Finite::allowed, c.joint_count()),
                vector_argument<Vector>(dq, "dq", Finite::allowed, c.joint_count()), reference,
                vector_argument<TaskVector>(measured_force, "measured_force", Finite::allowed));
          },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"))
      .def(
          "noop_step",
          [](Ctrl& /*controller*/, py::handle /*q*/, py::handle /*dq*/,
             const Reference& /*reference*/,
             py::handle /*measured_force*/) -> Command { return Command(); },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"),
          "Does nothing, with step's signature and return type: the binding's own cost.")
      .def(
          "timed_steps",
          [](Ctrl& c, py::handle q, py::handle dq, const Reference& reference,
             py::handle measured_force, std::size_t count) {
            const Vector q_in = vector_argument<Vector>(q, "q", Finite::allowed, c.joint_count());
            const Vector dq_in =
                vector_argument<Vector>(dq, "dq", Finite::allowed, c.joint_count());
            const TaskVector force_in =
                vector_argument<TaskVector>(measured_force, "measured_force", Finite::allowed);
            return timed_calls(count, [&] { c.step(q_in, dq_in, reference, force_in); });
          },
          py::arg("q"), py::arg("dq"), py::arg("reference"), py::arg("measured_force"),
          py::arg("count"),
          "step() `count` times in C++ on the same input (converted once, outside the timed "
          "loop); returns the seconds they took: the C++ step's own cost, for benchmarks.")
      .def(
          "set_gains",
          [](Ctrl& c, const ControllerGainsOf<M>& gains) {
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
      .def_property_readonly("options", [](const Ctrl& c) { return c.law().options(); })
      .def_property_readonly("gains", [](const Ctrl& c) { return c.law().gains(); })
      .def_property_readonly("secondary", [](const Ctrl& c) { return c.law().secondary(); })
      .def_property_readonly("characteristic_length", &Ctrl::characteristic_length);
}

/// decompose_task(robot, q, dq, dynamically_consistent, characteristic_length): the
/// decomposition of `Robot`'s M-dimensional task (never regularised), with its status bits.
template <template <int> class Robot, int M>
void bind_decompose_task(py::module_& module) {
  module.def(("decompose_task" + suffix<M>()).c_str(),
             [](const Robot<kRuntimeJoints>& robot, py::handle q, py::handle dq,
                bool dynamically_consistent, double characteristic_length) {
               const int n = robot.joint_count();
               typename Robot<kRuntimeJoints>::Data data(n);
               robot.compute(vector_argument<Vector>(q, "q", Finite::required, n),
                             vector_argument<Vector>(dq, "dq", Finite::required, n), data);
               TaskModel<kRuntimeJoints, M> model(n);
               fill_task_model(data, model, false, characteristic_length);
               Decomposition<kRuntimeJoints, M> decomposition;
               decomposition.set_task_scale(model.task_scale);
               const MatrixNN<kRuntimeJoints> mass_dot =
                   model.coriolis_matrix + model.coriolis_matrix.transpose();
               const Status status = decomposition.compute(model.mass_matrix, mass_dot,
                                                           model.jacobian, model.jacobian_dot,
                                                           dynamically_consistent
                                                               ? InverseType::dynamically_consistent
                                                               : InverseType::moore_penrose);
               return py::make_tuple(decomposition, to_int(status));
             },
             py::arg("robot"), py::arg("q"), py::arg("dq"), py::arg("dynamically_consistent"),
             py::arg("characteristic_length"), "Returns (decomposition, status bits).");
}

}  // namespace

void bind_task_control(py::module_& module) {
  bind_task_types<3>(module);
  bind_task_types<6>(module);
  bind_task_controller<PlanarRobot, 3>(module, "PlanarPoseController");
  bind_task_controller<SpatialRobot, 3>(module, "SpatialPositionController");
  bind_task_controller<SpatialRobot, 6>(module, "SpatialPoseController");
  bind_decompose_task<PlanarRobot, 3>(module);
  bind_decompose_task<SpatialRobot, 3>(module);
  bind_decompose_task<SpatialRobot, 6>(module);
  module.attr("DEFAULT_CHARACTERISTIC_LENGTH") = kDefaultCharacteristicLength;
  module.attr("POSE_SINGULARITY_WARNING") = kPoseSingularityWarning;
  module.attr("POSE_REGULARIZATION_ONSET") = kPoseRegularizationOnset;
}

}  // namespace nsforce::bindings
