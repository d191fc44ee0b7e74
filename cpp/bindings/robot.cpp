// Bindings of PlanarRobot<N> (planar_robot.hpp).
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

template <int N>
void bind_robot_n(py::module_& module) {
  using Robot = PlanarRobot<N>;
  using Vector = typename Robot::Vector;
  py::class_<Robot>(module, suffixed("PlanarRobot", N).c_str(),
                    "Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.")
      .def(py::init<const Vector&, const Vector&, const Vector&, const Vector&, const Vector2&>(),
           py::arg("lengths"), py::arg("masses"), py::arg("com_distances"), py::arg("inertias"),
           py::arg("gravity"))
      .def_property_readonly_static("dof", [](const py::object&) { return N; })
      .def_property_readonly("lengths", &Robot::lengths)
      .def_property_readonly("masses", &Robot::masses)
      .def_property_readonly("com_distances", &Robot::com_distances)
      .def_property_readonly("inertias", &Robot::inertias)
      .def_property_readonly("gravity", &Robot::gravity)
      .def("tcp_position", &Robot::tcp_position, py::arg("q"))
      .def("joint_positions", &Robot::joint_positions, py::arg("q"))
      .def("point_jacobian", &Robot::point_jacobian, py::arg("q"), py::arg("link"),
           py::arg("distance"))
      .def("jacobian", &Robot::jacobian, py::arg("q"))
      .def("jacobian_dot", &Robot::jacobian_dot, py::arg("q"), py::arg("dq"))
      .def(
          "jacobian_derivatives",
          [](const Robot& robot, const Vector& q) {
            const auto derivatives = robot.jacobian_derivatives(q);
            py::array_t<double> out({N, 2, N});
            auto view = out.template mutable_unchecked<3>();
            for (int k = 0; k < N; ++k) {
              for (int r = 0; r < 2; ++r) {
                for (int c = 0; c < N; ++c) view(k, r, c) = derivatives[k](r, c);
              }
            }
            return out;
          },
          py::arg("q"))
      .def("mass_matrix", &Robot::mass_matrix, py::arg("q"))
      .def("coriolis_matrix", &Robot::coriolis_matrix, py::arg("q"), py::arg("dq"))
      .def("gravity_torque", &Robot::gravity_torque, py::arg("q"))
      .def("forward_dynamics",
           py::overload_cast<const Vector&, const Vector&, const Vector&>(
               &Robot::forward_dynamics, py::const_),
           py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def("kinetic_energy", &Robot::kinetic_energy, py::arg("q"), py::arg("dq"))
      .def("potential_energy", &Robot::potential_energy, py::arg("q"));
}

}  // namespace

void bind_robot(py::module_& module) {
  for_each_joint_count([&module](auto joints) { bind_robot_n<decltype(joints)::value>(module); });
}

}  // namespace nsforce::bindings
