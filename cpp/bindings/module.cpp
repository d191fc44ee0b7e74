// nsforce._core: the compiled core of the nsforce Python package.
#include <cstdint>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"

PYBIND11_MODULE(_core, module) {
  namespace nb = nsforce::bindings;
  module.doc() =
      "Compiled core of nsforce (C++17, Eigen). Use the public names of the nsforce package; the "
      "classes here take the joint count from the robot (MIN_JOINTS to MAX_JOINTS).";
  module.attr("__version__") = NSFORCE_VERSION;
  module.attr("MIN_JOINTS") = nb::kMinJoints;
  module.attr("MAX_JOINTS") = nb::kMaxJoints;
  nb::py::tuple flags(nsforce::status_flags.size());
  for (std::size_t i = 0; i < nsforce::status_flags.size(); ++i) {
    const nsforce::StatusFlag& flag = nsforce::status_flags[i];
    flags[i] = nb::py::make_tuple(flag.name, static_cast<std::uint32_t>(flag.value));
  }
  module.attr("STATUS_FLAGS") = flags;
  module.def("as_array", &nb::as_array, nb::py::arg("name"), nb::py::arg("value"),
             nb::py::arg("shape"), nb::py::arg("finite") = true,
             "`value` as a C-contiguous float64 array of `shape`. Raises TypeError for values "
             "that are not real numeric arrays (str, None, objects, complex, booleans) and "
             "ValueError for a ragged or other shape or, with `finite`, a non-finite entry; each "
             "message names `name`.");
  nb::bind_controller(module);
  nb::bind_environment(module);
  nb::bind_task_path(module);
  nb::bind_trajectory(module);
  nb::bind_simulation(module);
  nb::bind_initial_pose(module);
  nb::bind_batch(module);
  nb::bind_model(module);
  nb::bind_control(module);
  nb::bind_spatial_robot(module);
  nb::bind_task_control(module);
  nb::bind_spatial_simulation(module);
  nb::bind_force_measurement(module);
  nb::bind_real_robot(module);
}
