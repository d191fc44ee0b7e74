// Bindings of the environment (environment.hpp) and the plant (plant.hpp).
#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

template <int N>
void bind_plant_n(py::module_& module) {
  using PlantN = Plant<N>;
  using Forces = ContactForces<N>;
  using Vector = VectorN<N>;
  py::class_<Forces>(module, suffixed("ContactForces", N).c_str(), "Contact forces at one state.")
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
  py::class_<PlantN>(module, suffixed("Plant", N).c_str(), "RK4 plant (compiled).")
      .def(py::init<const PlanarRobot<N>&, const Environment&, double>(), py::arg("robot"),
           py::arg("environment"), py::arg("dt"), "Validates dt ('dt').")
      .def_property_readonly("dt", &PlantN::dt)
      .def(
          "step",
          [](PlantN& plant, py::handle q, py::handle dq, py::handle tau) {
            Vector q_next = vector_argument<Vector>(q, "q", Finite::required);
            Vector dq_next = vector_argument<Vector>(dq, "dq", Finite::required);
            const Status status =
                plant.step(q_next, dq_next, vector_argument<Vector>(tau, "tau", Finite::required));
            return py::make_tuple(q_next, dq_next, to_int(status));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "acceleration",
          [](PlantN& plant, const Vector& q, const Vector& dq, const Vector& tau) {
            Vector qdd = Vector::Zero();
            plant.acceleration(q, dq, tau, qdd);
            return qdd;
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def("contacts", &PlantN::contacts, py::arg("q"), py::arg("dq"),
           py::return_value_policy::copy);
}

}  // namespace

void bind_environment(py::module_& module) {
  py::class_<Wall>(module, "Wall",
                   "Wall y > y_w touched at the TCP (compiled). Default-construct, set the fields, "
                   "validate(); the keyword constructor validates as 'wall'.")
      .def(py::init<>())
      .def(py::init([](double y, double stiffness, double damping, double friction, double v_eps) {
             Wall wall{y, stiffness, damping, friction, v_eps};
             wall.validate();
             return wall;
           }),
           py::arg("y"), py::arg("stiffness"), py::arg("damping"), py::arg("friction"),
           py::arg("v_eps"))
      .def_readwrite("y", &Wall::y)
      .def_readwrite("stiffness", &Wall::stiffness)
      .def_readwrite("damping", &Wall::damping)
      .def_readwrite("friction", &Wall::friction)
      .def_readwrite("v_eps", &Wall::v_eps)
      .def("validate", &Wall::validate, py::arg("name") = std::string("wall"),
           "Raises ValueError naming the field (`<name>.damping`) and the value.");
  py::class_<Obstacle>(module, "Obstacle",
                       "Circular bar (compiled). Default-construct, set the fields, validate(); "
                       "the keyword constructor validates as 'obstacle'.")
      .def(py::init<>())
      .def(py::init([](const Vector2& center, double radius, double stiffness, double damping) {
             Obstacle bar{center, radius, stiffness, damping};
             bar.validate();
             return bar;
           }),
           py::arg("center"), py::arg("radius"), py::arg("stiffness"), py::arg("damping"))
      .def_readwrite("center", &Obstacle::center)
      .def_readwrite("radius", &Obstacle::radius)
      .def_readwrite("stiffness", &Obstacle::stiffness)
      .def_readwrite("damping", &Obstacle::damping)
      .def("validate", &Obstacle::validate, py::arg("name") = std::string("obstacle"),
           "Raises ValueError naming the field (`<name>.radius`) and the value.");
  py::class_<Environment>(module, "Environment", "Wall and bars (compiled).")
      .def(py::init<bool, const Wall&, std::vector<Obstacle>>(), py::arg("has_wall"),
           py::arg("wall"), py::arg("obstacles"),
           "Validates the wall (if any) as 'wall' and bar i as 'obstacles[i]'.")
      .def_property_readonly("has_wall", &Environment::has_wall)
      .def_property_readonly("wall", &Environment::wall)
      .def_property_readonly("obstacles", &Environment::obstacles);
  module.attr("DEFAULT_PLANT_STEP") = kDefaultPlantStep;
  for_each_joint_count([&module](auto joints) { bind_plant_n<decltype(joints)::value>(module); });
}

}  // namespace nsforce::bindings
