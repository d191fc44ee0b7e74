// Bindings of the initial-pose settings (initial_pose.hpp) and InitialPoseError (per N, the search:
// initial_pose_n.hpp).
#include <string>

#include "bindings.hpp"
#include "initial_pose_n.hpp"

namespace nsforce::bindings {

void bind_initial_pose(py::module_& module) {
  py::register_exception<InitialPoseFailure>(module, "InitialPoseError", PyExc_ValueError);
  module.attr("InitialPoseError").attr("__doc__") =
      "The initial pose could not be found (unreachable start, or no convergence).";
  py::class_<InitialPoseSettings>(module, "InitialPoseSettings",
                                  "How the initial pose is searched (compiled): default-construct, "
                                  "set the fields, validate().")
      .def(py::init<>())
      .def_readwrite("gain", &InitialPoseSettings::gain)
      .def_readwrite("tolerance", &InitialPoseSettings::tolerance)
      .def_readwrite("max_iterations", &InitialPoseSettings::max_iterations)
      .def("validate", &InitialPoseSettings::validate, py::arg("name") = std::string("initial"),
           "Raises ValueError naming the field (`<name>.gain`) and the value.");
}

}  // namespace nsforce::bindings
