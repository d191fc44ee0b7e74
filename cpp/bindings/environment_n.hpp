// Bindings of ContactForces<N> and Plant<N> (environment.hpp, plant.hpp).
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include "arguments.hpp"
#include "bindings.hpp"
#include "robot_n.hpp"

namespace nsforce::bindings {

template <int N>
void bind_plant_n(py::module_& module) {
  using PlantN = Plant<N>;
  using Forces = ContactForces<N>;
  using Vector = VectorN<N>;
  py::class_<Forces>(module, "ContactForces", "Contact forces at one state.")
      .def_readonly("joint_torque", &Forces::joint_torque)
      .def_readonly("tcp_force", &Forces::tcp_force)
      .def_readonly("obstacle_force", &Forces::obstacle_force)
      .def_property_readonly("obstacle_forces",
                             [](const Forces& f) {
                               py::array_t<double> out(
                                   {static_cast<py::ssize_t>(f.obstacle_forces.size()),
                                    static_cast<py::ssize_t>(2)});
                               auto view = out.template mutable_unchecked<2>();
                               for (std::size_t i = 0; i < f.obstacle_forces.size(); ++i) {
                                 const auto row = static_cast<py::ssize_t>(i);
                                 view(row, 0) = f.obstacle_forces[i](0);
                                 view(row, 1) = f.obstacle_forces[i](1);
                               }
                               return out;
                             })
      .def_readonly("wall_contact", &Forces::wall_contact)
      .def_readonly("obstacle_contact", &Forces::obstacle_contact);
  py::class_<PlantN>(module, "Plant", "RK4 plant (compiled).")
      .def(py::init<const PlanarRobot<N>&, const Environment&, double>(), py::arg("robot"),
           py::arg("environment"), py::arg("dt"), "Validates dt ('dt').")
      .def_property_readonly("dt", &PlantN::dt)
      .def(
          "step",
          [](PlantN& plant, py::handle q, py::handle dq, py::handle tau) {
            const int n = plant.robot().joint_count();
            Vector q_next = vector_argument<Vector>(q, "q", Finite::required, n);
            Vector dq_next = vector_argument<Vector>(dq, "dq", Finite::required, n);
            const Status status = plant.step(
                q_next, dq_next, vector_argument<Vector>(tau, "tau", Finite::required, n));
            return py::make_tuple(q_next, dq_next, to_int(status));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "acceleration",
          [](PlantN& plant, py::handle q, py::handle dq, py::handle tau) {
            const PlanarRobot<N>& robot = plant.robot();
            Vector qdd = Vector::Zero(robot.joint_count());
            plant.acceleration(
                angles(robot, q), rates(robot, dq),
                vector_argument<Vector>(tau, "tau", Finite::required, robot.joint_count()), qdd);
            return qdd;
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "contacts",
          [](PlantN& plant, py::handle q, py::handle dq) -> Forces {
            return plant.contacts(angles(plant.robot(), q), rates(plant.robot(), dq));
          },
          py::arg("q"), py::arg("dq"));
}

}  // namespace nsforce::bindings
