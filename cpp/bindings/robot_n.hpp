// Bindings of PlanarRobot<N> (planar_robot.hpp).
// Included by joint_count.hpp: compiled once per joint count, in joints_<N>.cpp.
#pragma once

#include <cmath>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

// Robot quantities exist only at finite states: non-finite q, dq or tau raise ValueError.
template <int N>
VectorN<N> angles(py::handle q) {
  return vector_argument<VectorN<N>>(q, "q", Finite::required);
}
template <int N>
VectorN<N> rates(py::handle dq) {
  return vector_argument<VectorN<N>>(dq, "dq", Finite::required);
}

template <int N>
void bind_robot_n(py::module_& module) {
  using Robot = PlanarRobot<N>;
  using Vector = typename Robot::Vector;
  py::class_<Robot>(
      module, suffixed("PlanarRobot", N).c_str(),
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
      .def(
          "tcp_position",
          [](const Robot& robot, py::handle q) { return robot.tcp_position(angles<N>(q)); },
          py::arg("q"))
      .def(
          "joint_positions",
          [](const Robot& robot, py::handle q) { return robot.joint_positions(angles<N>(q)); },
          py::arg("q"))
      .def(
          "point_jacobian",
          [](const Robot& robot, py::handle q, int link, double distance) {
            detail::require(std::isfinite(distance), "distance", -1, "finite", distance);
            return robot.point_jacobian(angles<N>(q), link, distance);
          },
          py::arg("q"), py::arg("link"), py::arg("distance"))
      .def(
          "jacobian", [](const Robot& robot, py::handle q) { return robot.jacobian(angles<N>(q)); },
          py::arg("q"))
      .def(
          "jacobian_dot",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.jacobian_dot(angles<N>(q), rates<N>(dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "jacobian_derivatives",
          [](const Robot& robot, py::handle q) {
            const auto derivatives = robot.jacobian_derivatives(angles<N>(q));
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
      .def(
          "mass_matrix",
          [](const Robot& robot, py::handle q) { return robot.mass_matrix(angles<N>(q)); },
          py::arg("q"))
      .def(
          "coriolis_matrix",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.coriolis_matrix(angles<N>(q), rates<N>(dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "gravity_torque",
          [](const Robot& robot, py::handle q) { return robot.gravity_torque(angles<N>(q)); },
          py::arg("q"))
      .def(
          "forward_dynamics",
          [](const Robot& robot, py::handle q, py::handle dq, py::handle tau) {
            return robot.forward_dynamics(angles<N>(q), rates<N>(dq),
                                          vector_argument<Vector>(tau, "tau", Finite::required));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "kinetic_energy",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.kinetic_energy(angles<N>(q), rates<N>(dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "potential_energy",
          [](const Robot& robot, py::handle q) { return robot.potential_energy(angles<N>(q)); },
          py::arg("q"));
}

}  // namespace nsforce::bindings
