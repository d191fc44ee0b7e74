// Bindings of the environment (environment.hpp): wall, bars and their container (per N, the contact
// forces and the plant: environment_n.hpp).
#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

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
}

}  // namespace nsforce::bindings
