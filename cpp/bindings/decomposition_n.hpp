// Bindings of Decomposition<N> and decompose (decomposition.hpp).
// Compiled once, for N = kRuntimeJoints, in joints_model.cpp or joints_control.cpp.
#pragma once

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

template <int N>
void bind_decomposition_n(py::module_& module) {
  using Decomp = Decomposition<N>;
  using Vector = VectorN<N>;
  const auto copy = py::return_value_policy::copy;
  py::class_<Decomp>(module, "Decomposition",
                     "Task / null-space decomposition at one state. Use nsforce.decompose.")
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
  module.def(
      "decompose",
      [](const PlanarRobot<N>& robot, py::handle q, py::handle dq, bool dynamically_consistent) {
        RobotData<N> data(robot.joint_count());
        robot.compute(vector_argument<Vector>(q, "q", Finite::required, robot.joint_count()),
                      vector_argument<Vector>(dq, "dq", Finite::required, robot.joint_count()),
                      data);
        Decomp decomposition;
        const Status status =
            decomposition.compute(data, dynamically_consistent ? InverseType::dynamically_consistent
                                                               : InverseType::moore_penrose);
        return py::make_tuple(decomposition, to_int(status));
      },
      py::arg("robot"), py::arg("q"), py::arg("dq"), py::arg("dynamically_consistent"),
      "Returns (decomposition, status bits).");
}

}  // namespace nsforce::bindings
