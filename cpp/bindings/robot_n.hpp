// Bindings of PlanarRobot<N> (planar_robot.hpp).
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include <cmath>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

// Robot quantities exist only at finite states: non-finite q, dq or tau raise ValueError.
template <int N>
VectorN<N> angles(const PlanarRobot<N>& robot, py::handle q) {
  return vector_argument<VectorN<N>>(q, "q", Finite::required, robot.joint_count());
}
template <int N>
VectorN<N> rates(const PlanarRobot<N>& robot, py::handle dq) {
  return vector_argument<VectorN<N>>(dq, "dq", Finite::required, robot.joint_count());
}

template <int N>
void bind_robot_n(py::module_& module) {
  using Robot = PlanarRobot<N>;
  using Vector = typename Robot::Vector;
  py::class_<Robot>(
      module, "PlanarRobot",
      "Planar serial arm (compiled; as many joints as lengths has). Use nsforce.PlanarRobot.")
      .def(py::init([](py::handle lengths, py::handle masses, py::handle com_distances,
                       py::handle inertias, py::handle gravity) {
             const int joints = joint_count_argument(lengths, "lengths");
             const auto entries = [joints](py::handle value, const char* name) {
               return vector_argument<Vector>(value, name, Finite::allowed, joints);
             };
             return Robot(entries(lengths, "lengths"), entries(masses, "masses"),
                          entries(com_distances, "com_distances"), entries(inertias, "inertias"),
                          vector_argument<Vector2>(gravity, "gravity", Finite::allowed));
           }),
           py::arg("lengths"), py::arg("masses"), py::arg("com_distances"), py::arg("inertias"),
           py::arg("gravity"))
      .def_property_readonly("dof", &Robot::joint_count)
      .def_property_readonly("lengths", &Robot::lengths)
      .def_property_readonly("masses", &Robot::masses)
      .def_property_readonly("com_distances", &Robot::com_distances)
      .def_property_readonly("inertias", &Robot::inertias)
      .def_property_readonly("gravity", &Robot::gravity)
      .def_property_readonly("rotor_inertia",
                             [](const Robot& robot) -> typename Robot::Matrix {
                               if (robot.has_rotor_inertia()) return robot.rotor_inertia();
                               const int n = robot.joint_count();
                               return Robot::Matrix::Zero(n, n);
                             })
      .def(
          "with_rotor_inertia",
          [](const Robot& robot, const Eigen::MatrixXd& inertia) {
            const int n = robot.joint_count();
            detail::require_entries(inertia.rows() == n && inertia.cols() == n, "rotor_inertia",
                                    std::to_string(n) + " x " + std::to_string(n) +
                                        " entries (joints x joints)",
                                    inertia.size());
            return robot.with_rotor_inertia(typename Robot::Matrix(inertia));
          },
          py::arg("rotor_inertia"),
          "A copy whose mass matrix adds the constant rotor_inertia (n x n, kg m^2).")
      .def(
          "tcp_position",
          [](const Robot& robot, py::handle q) { return robot.tcp_position(angles(robot, q)); },
          py::arg("q"))
      .def(
          "joint_positions",
          [](const Robot& robot, py::handle q) { return robot.joint_positions(angles(robot, q)); },
          py::arg("q"))
      .def(
          "point_jacobian",
          [](const Robot& robot, py::handle q, int link, double distance) {
            detail::require(std::isfinite(distance), "distance", -1, "finite", distance);
            return robot.point_jacobian(angles(robot, q), link, distance);
          },
          py::arg("q"), py::arg("link"), py::arg("distance"))
      .def(
          "jacobian",
          [](const Robot& robot, py::handle q) { return robot.jacobian(angles(robot, q)); },
          py::arg("q"))
      .def(
          "jacobian_dot",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.jacobian_dot(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "jacobian_derivatives",
          [](const Robot& robot, py::handle q) {
            const auto derivatives = robot.jacobian_derivatives(angles(robot, q));
            const int n = robot.joint_count();
            py::array_t<double> out({n, 2, n});
            auto view = out.template mutable_unchecked<3>();
            for (int k = 0; k < n; ++k) {
              for (int r = 0; r < 2; ++r) {
                for (int c = 0; c < n; ++c) view(k, r, c) = derivatives[k](r, c);
              }
            }
            return out;
          },
          py::arg("q"))
      .def(
          "mass_matrix",
          [](const Robot& robot, py::handle q) { return robot.mass_matrix(angles(robot, q)); },
          py::arg("q"))
      .def(
          "coriolis_matrix",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.coriolis_matrix(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "gravity_torque",
          [](const Robot& robot, py::handle q) { return robot.gravity_torque(angles(robot, q)); },
          py::arg("q"))
      .def(
          "forward_dynamics",
          [](const Robot& robot, py::handle q, py::handle dq, py::handle tau) {
            return robot.forward_dynamics(angles(robot, q), rates(robot, dq),
                                          vector_argument<Vector>(tau, "tau", Finite::required,
                                                                  robot.joint_count()));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "kinetic_energy",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.kinetic_energy(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "potential_energy",
          [](const Robot& robot, py::handle q) { return robot.potential_energy(angles(robot, q)); },
          py::arg("q"));
}

}  // namespace nsforce::bindings
