// Bindings of the spatial experiment's C++ parts: the table and poles (spatial_environment.hpp),
// the plant (spatial_plant.hpp), the pose references (pose_trajectory.hpp) and the closed loop
// (spatial_simulation.hpp). The glue only: the templates are compiled, for the runtime joint
// count, in instances_spatial.cpp (docs/developing.md#build-time).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

using Vector = VectorN<kRuntimeJoints>;
using Plant = SpatialPlant<kRuntimeJoints>;
using Forces = SpatialContactForces<kRuntimeJoints>;
using Log = SpatialSimulationLog<kRuntimeJoints>;
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Vector6 = spatial::Vector6;

std::vector<Vector3> to_vectors(const Positions& rows) {
  std::vector<Vector3> out(static_cast<std::size_t>(rows.rows()));
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    out[static_cast<std::size_t>(i)] = rows.row(i).transpose();
  }
  return out;
}

Positions from_vectors(const std::vector<Vector3>& vectors) {
  Positions rows(static_cast<Eigen::Index>(vectors.size()), 3);
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    rows.row(static_cast<Eigen::Index>(i)) = vectors[i].transpose();
  }
  return rows;
}

void bind_environment_types(py::module_& module) {
  py::class_<Table>(module, "Table",
                    "A plane touched at the TCP's sphere (compiled). The keyword constructor "
                    "validates as 'table'.")
      .def(py::init<>())
      .def(py::init([](const Vector3& point, const Vector3& normal, double stiffness,
                       double damping, double friction, double v_eps) {
             Table table{point, normal, stiffness, damping, friction, v_eps};
             table.validate();
             return table;
           }),
           py::arg("point"), py::arg("normal"), py::arg("stiffness"), py::arg("damping"),
           py::arg("friction"), py::arg("v_eps"))
      .def_readwrite("point", &Table::point)
      .def_readwrite("normal", &Table::normal)
      .def_readwrite("stiffness", &Table::stiffness)
      .def_readwrite("damping", &Table::damping)
      .def_readwrite("friction", &Table::friction)
      .def_readwrite("v_eps", &Table::v_eps)
      .def("validate", &Table::validate, py::arg("name") = std::string("table"),
           "Raises ValueError naming the field (`<name>.normal`) and the value.");
  py::class_<Pole>(module, "Pole",
                   "An infinite cylinder touched by the links' capsules (compiled). The keyword "
                   "constructor validates as 'pole'.")
      .def(py::init<>())
      .def(py::init([](const Vector3& point, const Vector3& axis, double radius, double stiffness,
                       double damping) {
             Pole pole{point, axis, radius, stiffness, damping};
             pole.validate();
             return pole;
           }),
           py::arg("point"), py::arg("axis"), py::arg("radius"), py::arg("stiffness"),
           py::arg("damping"))
      .def_readwrite("point", &Pole::point)
      .def_readwrite("axis", &Pole::axis)
      .def_readwrite("radius", &Pole::radius)
      .def_readwrite("stiffness", &Pole::stiffness)
      .def_readwrite("damping", &Pole::damping)
      .def("validate", &Pole::validate, py::arg("name") = std::string("pole"),
           "Raises ValueError naming the field (`<name>.radius`) and the value.");
  py::class_<SpatialEnvironment>(module, "SpatialEnvironment",
                                 "Table, poles and the links' capsule radii (compiled).")
      .def(py::init<bool, const Table&, double, std::vector<double>, std::vector<Pole>>(),
           py::arg("has_table"), py::arg("table"), py::arg("tip_radius"), py::arg("link_radii"),
           py::arg("poles"),
           "Validates the table (if any) as 'table', tip_radius, link_radii[i] and pole i as "
           "'poles[i]'.")
      .def_property_readonly("has_table", &SpatialEnvironment::has_table)
      .def_property_readonly("table", &SpatialEnvironment::table)
      .def_property_readonly("tip_radius", &SpatialEnvironment::tip_radius)
      .def_property_readonly("link_radii", &SpatialEnvironment::link_radii)
      .def_property_readonly("poles", &SpatialEnvironment::poles);
  py::class_<Forces>(module, "SpatialContactForces",
                     "Contact forces at one state (compiled, read-only copies).")
      .def_readonly("joint_torque", &Forces::joint_torque, "tau_E (N m).")
      .def_readonly("tcp_wrench", &Forces::tcp_wrench,
                    "What the TCP exerts on the table, (force (N); moment (N m)), world axes.")
      .def_readonly("table_point", &Forces::table_point, "The TCP sphere's contact point (m).")
      .def_readonly("table_penetration", &Forces::table_penetration, "m, > 0 in contact.")
      .def_readonly("pole_force", &Forces::pole_force, "Sum over the poles, on the robot (N).")
      .def_readonly("pole_forces", &Forces::pole_forces, "Each pole's force on the robot (N).")
      .def_readonly("table_contact", &Forces::table_contact)
      .def_readonly("pole_contact", &Forces::pole_contact)
      .def_property_readonly(
          "link_contacts",
          [](const Forces& forces) {
            py::list out;
            for (std::size_t i = 0; i < forces.link_contact_count; ++i) {
              const SpatialLinkContact& c = forces.link_contacts[i];
              py::dict contact;
              contact["pole"] = c.pole;
              contact["link"] = c.link;
              contact["point"] = Vector3(c.point);
              contact["normal"] = Vector3(c.normal);
              contact["penetration"] = c.penetration;
              contact["force"] = Vector3(c.force);
              out.append(contact);
            }
            return out;
          },
          "The pole-link contacts: dicts of pole, link, point (m), normal, penetration (m) and "
          "force on the robot (N).");
}

void bind_plant(py::module_& module) {
  py::class_<Plant>(module, "SpatialPlant",
                    "RK4 of a SpatialRobot with the contacts of a SpatialEnvironment (compiled).")
      .def(py::init<const SpatialRobot<kRuntimeJoints>&, const SpatialEnvironment&, double>(),
           py::arg("robot"), py::arg("environment"), py::arg("dt"),
           "Validates dt and the environment's link_radii against the robot.")
      .def_property_readonly("dt", &Plant::dt)
      .def_property_readonly("robot", &Plant::robot)
      .def_property_readonly("environment", &Plant::environment)
      .def(
          "step",
          [](Plant& plant, py::handle q, py::handle dq, py::handle tau) {
            const int n = plant.robot().joint_count();
            Vector q_out = vector_argument<Vector>(q, "q", Finite::allowed, n);
            Vector dq_out = vector_argument<Vector>(dq, "dq", Finite::allowed, n);
            const Status status =
                plant.step(q_out, dq_out, vector_argument<Vector>(tau, "tau", Finite::allowed, n));
            return py::make_tuple(q_out, dq_out, to_int(status));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"),
          "One RK4 step: returns (q, dq, status bits).")
      .def(
          "timed_steps",
          [](Plant& plant, py::handle q, py::handle dq, py::handle tau, std::size_t count) {
            const int n = plant.robot().joint_count();
            Vector q_out = vector_argument<Vector>(q, "q", Finite::required, n);
            Vector dq_out = vector_argument<Vector>(dq, "dq", Finite::required, n);
            const Vector torque = vector_argument<Vector>(tau, "tau", Finite::required, n);
            const double seconds = timed_calls(count, [&] { plant.step(q_out, dq_out, torque); });
            return py::make_tuple(seconds, q_out, dq_out);
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"), py::arg("count"),
          "`count` RK4 steps in C++ from (q, dq) with tau held (the state carried from step to "
          "step); returns (seconds, q, dq): the step's own cost, for benchmarks.")
      .def(
          "acceleration",
          [](Plant& plant, py::handle q, py::handle dq, py::handle tau) {
            const int n = plant.robot().joint_count();
            Vector qdd(n);
            plant.acceleration(vector_argument<Vector>(q, "q", Finite::allowed, n),
                               vector_argument<Vector>(dq, "dq", Finite::allowed, n),
                               vector_argument<Vector>(tau, "tau", Finite::allowed, n), qdd);
            return qdd;
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"), "qdd (rad/s^2) with the contacts.")
      .def(
          "contacts",
          [](Plant& plant, py::handle q, py::handle dq) {
            const int n = plant.robot().joint_count();
            return Forces(plant.contacts(vector_argument<Vector>(q, "q", Finite::allowed, n),
                                         vector_argument<Vector>(dq, "dq", Finite::allowed, n)));
          },
          py::arg("q"), py::arg("dq"), "The contact forces at (q, dq) (a copy).")
      .def(
          "mechanical_energy",
          [](const Plant& plant, py::handle q, py::handle dq) {
            const int n = plant.robot().joint_count();
            return plant.mechanical_energy(vector_argument<Vector>(q, "q", Finite::allowed, n),
                                           vector_argument<Vector>(dq, "dq", Finite::allowed, n));
          },
          py::arg("q"), py::arg("dq"), "Kinetic plus potential energy (J).")
      .def("elastic_energy", &Plant::elastic_energy, py::arg("forces"),
           "The penalty springs' energy (J) of contacts() forces.");
}

void bind_pose_references(py::module_& module) {
  py::class_<PoseWaypoints>(module, "PoseWaypoints",
                            "Waypoints of a TCP pose, each segment rest to rest (compiled). The "
                            "keyword constructor validates as 'path'.")
      .def(py::init([](const Positions& positions, const std::vector<Matrix3>& orientations,
                       double speed, double angular_speed, double ramp_time, double wait,
                       double hold, double dwell, const Vector6& force) {
             PoseWaypoints path;
             path.positions = to_vectors(positions);
             path.orientations = orientations;
             path.speed = speed;
             path.angular_speed = angular_speed;
             path.ramp_time = ramp_time;
             path.wait = wait;
             path.hold = hold;
             path.dwell = dwell;
             path.force = force;
             path.validate();
             return path;
           }),
           py::arg("positions"), py::arg("orientations"), py::arg("speed"),
           py::arg("angular_speed"), py::arg("ramp_time"), py::arg("wait"), py::arg("hold"),
           py::arg("dwell"), py::arg("force"))
      .def_property_readonly(
          "positions", [](const PoseWaypoints& path) { return from_vectors(path.positions); },
          "(K, 3) positions (m).")
      .def_readonly("orientations", &PoseWaypoints::orientations, "K rotation matrices.")
      .def_readonly("speed", &PoseWaypoints::speed)
      .def_readonly("angular_speed", &PoseWaypoints::angular_speed)
      .def_readonly("ramp_time", &PoseWaypoints::ramp_time)
      .def_readonly("wait", &PoseWaypoints::wait)
      .def_readonly("hold", &PoseWaypoints::hold)
      .def_readonly("dwell", &PoseWaypoints::dwell)
      .def_readonly("force", &PoseWaypoints::force)
      .def("duration", &PoseWaypoints::duration, "wait + travel + hold (s).")
      .def("reference", &PoseWaypoints::reference, py::arg("t"),
           "The pose task's TaskReference6 at time t (s).")
      .def("position_reference", &PoseWaypoints::position_reference, py::arg("t"),
           "The position task's TaskReference3 at time t (s).");
  py::class_<SampledPoseTrajectory>(module, "SampledPoseTrajectory",
                                    "A TCP pose sampled at times (compiled). The constructor "
                                    "validates as 'path'.")
      .def(py::init([](const std::vector<double>& times, const Positions& positions,
                       const std::vector<Matrix3>& orientations, const Vector6& force) {
             SampledPoseTrajectory path(times, to_vectors(positions), orientations, force);
             path.validate();
             return path;
           }),
           py::arg("times"), py::arg("positions"), py::arg("orientations"), py::arg("force"))
      .def_property_readonly("times", &SampledPoseTrajectory::times)
      .def_property_readonly("positions",
                             [](const SampledPoseTrajectory& path) {
                               return from_vectors(path.positions());
                             })
      .def_property_readonly("orientations", &SampledPoseTrajectory::orientations)
      .def_property_readonly("force", &SampledPoseTrajectory::force)
      .def("duration", &SampledPoseTrajectory::duration, "The last time (s).")
      .def("reference", &SampledPoseTrajectory::reference, py::arg("t"))
      .def("position_reference", &SampledPoseTrajectory::position_reference, py::arg("t"));
  py::class_<PoseTrajectory>(module, "PoseTrajectory",
                             "The reference a spatial run tracks (compiled; PoseWaypoints and "
                             "SampledPoseTrajectory convert implicitly).")
      .def(py::init<PoseWaypoints>(), py::arg("path"))
      .def(py::init<SampledPoseTrajectory>(), py::arg("path"))
      .def_property_readonly("kind", &PoseTrajectory::kind)
      .def("duration", &PoseTrajectory::duration)
      .def("reference", &PoseTrajectory::reference, py::arg("t"))
      .def("position_reference", &PoseTrajectory::position_reference, py::arg("t"));
  py::implicitly_convertible<PoseWaypoints, PoseTrajectory>();
  py::implicitly_convertible<SampledPoseTrajectory, PoseTrajectory>();
}

template <int M>
void bind_simulate(py::module_& module) {
  using Ctrl = RobotTaskController<SpatialRobot, kRuntimeJoints, M>;
  module.def(
      "simulate_spatial",
      [](Ctrl& controller, Plant& plant, const PoseTrajectory& path, py::handle q0, py::handle dq0,
         const SimulationSettings& settings) {
        const int n = controller.joint_count();
        const Vector q = vector_argument<Vector>(q0, "q0", Finite::required, n);
        const Vector dq = vector_argument<Vector>(dq0, "dq0", Finite::required, n);
        Log log;
        {
          py::gil_scoped_release release;
          simulate_spatial(controller, plant, path, q, dq, settings, log);
        }
        return log;
      },
      py::arg("controller"), py::arg("plant"), py::arg("path"), py::arg("q0"), py::arg("dq0"),
      py::arg("settings"),
      "Runs the closed loop (the GIL released) on the controller and plant as they are; returns "
      "the SpatialSimulationLog. Raises ValueError naming what is wrong.");
}

void bind_log(py::module_& module) {
  const auto copy = py::return_value_policy::copy;
  py::class_<Log>(module, "SpatialSimulationLog",
                  "Log of a spatial run at the controller instants (compiled, read-only).")
      .def_readonly("time", &Log::time)
      .def_readonly("q", &Log::q)
      .def_readonly("dq", &Log::dq)
      .def_readonly("torque", &Log::torque)
      .def_readonly("tcp_position", &Log::tcp_position)
      .def_readonly("desired_position", &Log::desired_position)
      .def_readonly("orientation_error", &Log::orientation_error)
      .def_readonly("wrench", &Log::wrench)
      .def_readonly("pole_force", &Log::pole_force)
      .def_readonly("null_space_error", &Log::null_space_error)
      .def_readonly("manipulability", &Log::manipulability)
      .def_readonly("task_conditioning", &Log::task_conditioning)
      .def_property_readonly(
          "status", [](const Log& log) { return log.status; }, copy)
      .def_readonly("samples", &Log::samples)
      .def_readonly("plant_steps", &Log::plant_steps)
      .def_readonly("diverged", &Log::diverged);
}

}  // namespace

void bind_spatial_simulation(py::module_& module) {
  module.def(
      "orientation_error",
      [](const Matrix3& desired, const Matrix3& actual) {
        return Vector3(orientation_error(desired, actual));
      },
      py::arg("desired"), py::arg("actual"),
      "log(R_d R^T) as a rotation vector in world axes (rad), |e| <= pi.");
  module.def(
      "rotation_exp", [](const Vector3& v) { return Matrix3(rotation_exp(v)); }, py::arg("v"),
      "The rotation matrix exp([v]x) of a rotation vector (rad).");
  bind_environment_types(module);
  bind_plant(module);
  bind_pose_references(module);
  bind_log(module);
  bind_simulate<3>(module);
  bind_simulate<6>(module);
}

}  // namespace nsforce::bindings
