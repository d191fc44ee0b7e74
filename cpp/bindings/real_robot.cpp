// Bindings of the real robot's effects and its closed loop (drive.hpp, friction.hpp,
// real_robot_simulation.hpp), for kRuntimeJoints.
#include "arguments.hpp"
#include "bindings.hpp"
#include "nsforce/drive.hpp"
#include "nsforce/drive_plant.hpp"
#include "nsforce/friction.hpp"
#include "nsforce/real_robot_simulation.hpp"

namespace nsforce::bindings {

namespace {

constexpr int N = kRuntimeJoints;
using Vector = VectorN<N>;

template <typename Struct>
void bind_joint_field(py::class_<Struct>& cls, const char* name, Vector Struct::* member) {
  cls.def_property(name, joint_vector_getter(member), joint_vector_setter(member, name));
}

}  // namespace

void bind_real_robot(py::module_& module) {
  py::enum_<Transmission>(module, "Transmission", "How the motors reach the joints.")
      .value("joint", Transmission::joint)
      .value("absolute", Transmission::absolute);
  py::enum_<EncoderSide>(module, "EncoderSide", "Which side the controller's encoders read.")
      .value("motor", EncoderSide::motor)
      .value("link", EncoderSide::link);

  using Drive = DriveParameters<N>;
  py::class_<Drive> drive(module, "DriveParameters",
                          "The drives (compiled) of an arm of `joints` joints, at the defaults; "
                          "set the fields, validate().");
  drive.def(py::init<int>(), py::arg("joints"))
      .def_readwrite("transmission", &Drive::transmission)
      .def_readwrite("measure", &Drive::measure)
      .def_property_readonly("rigid", &Drive::rigid)
      .def("validate", &Drive::validate, py::arg("joints"), py::arg("name") = std::string("drive"),
           "Raises ValueError naming the field (`<name>.stiffness[0]`) and the value.");
  bind_joint_field(drive, "gear_ratio", &Drive::gear_ratio);
  bind_joint_field(drive, "motor_inertia", &Drive::motor_inertia);
  bind_joint_field(drive, "stiffness", &Drive::stiffness);
  bind_joint_field(drive, "damping", &Drive::damping);
  bind_joint_field(drive, "torque_limit", &Drive::torque_limit);

  using Friction = FrictionParameters<N>;
  py::class_<Friction> friction(module, "FrictionParameters",
                                "Gear friction per motor (compiled), at the defaults.");
  friction.def(py::init<int>(), py::arg("joints"))
      .def("validate", &Friction::validate, py::arg("joints"),
           py::arg("name") = std::string("friction"))
      .def(
          "torque",
          [](const Friction& self, py::handle velocity) {
            const Vector w =
                vector_argument<Vector>(velocity, "velocity", Finite::required, self.joint_count());
            Vector out = Vector::Zero(self.joint_count());
            self.torque(w, out);
            return out;
          },
          py::arg("velocity"), "f(w) (N m) at the motor velocities w (rad/s).");
  bind_joint_field(friction, "coulomb", &Friction::coulomb);
  bind_joint_field(friction, "viscous", &Friction::viscous);
  bind_joint_field(friction, "stribeck", &Friction::stribeck);
  bind_joint_field(friction, "stribeck_velocity", &Friction::stribeck_velocity);
  bind_joint_field(friction, "smoothing_velocity", &Friction::smoothing_velocity);

  using Compensator = FrictionCompensator<N>;
  py::class_<Compensator> compensator(module, "FrictionCompensator",
                                      "The controller's friction compensator (compiled), at the "
                                      "defaults.");
  compensator.def(py::init<int>(), py::arg("joints"))
      .def("validate", &Compensator::validate, py::arg("joints"),
           py::arg("name") = std::string("compensator"))
      .def(
          "torque",
          [](const Compensator& self, py::handle velocity) {
            const Vector w =
                vector_argument<Vector>(velocity, "velocity", Finite::allowed, self.joint_count());
            Vector out = Vector::Zero(self.joint_count());
            self.torque(w, out);
            return out;
          },
          py::arg("velocity"), "fhat(w) (N m) at the motor velocities w (rad/s).");
  bind_joint_field(compensator, "coulomb", &Compensator::coulomb);
  bind_joint_field(compensator, "viscous", &Compensator::viscous);
  bind_joint_field(compensator, "smoothing_velocity", &Compensator::smoothing_velocity);

  using Effects = RealRobotEffects<N>;
  py::class_<Effects>(module, "RealRobotEffects",
                      "The real robot's effects (compiled), each None (off) or its parameters.")
      .def(py::init<>())
      .def_readwrite("drive", &Effects::drive)
      .def_readwrite("friction", &Effects::friction)
      .def_readwrite("compensator", &Effects::compensator)
      .def_readwrite("sensor", &Effects::sensor)
      .def_readwrite("filter", &Effects::filter)
      .def_readwrite("control_delay", &Effects::control_delay)
      .def("validate", &Effects::validate, py::arg("joints"), py::arg("control_period"),
           "Raises ValueError naming the field (`drive.gear_ratio[0]`, `rates.control_delay`).");
  module.attr("MAX_CONTROL_DELAY") = kMaxControlDelay;

  using Log = RealRobotLog<N>;
  py::class_<Log>(module, "RealRobotLog", "The real robot's closed-loop log (compiled).")
      .def_readonly("base", &Log::base)
      .def_readonly("measured_force", &Log::measured_force)
      .def_readonly("measured_obstacle_force", &Log::measured_obstacle_force)
      .def_readonly("motor_torque", &Log::motor_torque)
      .def_readonly("measured_q", &Log::measured_q);
  module.def(
      "simulate_real_robot",
      [](const Controller<N>& controller, const Plant<N>& plant, const Effects& effects,
         const Trajectory& path, py::handle q0_value, const SimulationSettings& settings) {
        const Vector q0 =
            vector_argument<Vector>(q0_value, "q0", Finite::required, controller.joint_count());
        Log log;
        {
          py::gil_scoped_release release;
          Controller<N> running = controller;
          simulate_real_robot(running, plant, effects, path, q0, settings, log);
        }
        return log;
      },
      py::arg("controller"), py::arg("plant"), py::arg("effects"), py::arg("path"), py::arg("q0"),
      py::arg("settings"),
      "Runs the closed loop on the real robot's effects from rest at q0 (GIL released); raises "
      "ValueError naming an invalid field.");
}

}  // namespace nsforce::bindings
