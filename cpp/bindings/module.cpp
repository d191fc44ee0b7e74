// nsforce._core: the compiled core of the nsforce Python package.
#include "bindings.hpp"

PYBIND11_MODULE(_core, module) {
  module.doc() =
      "Compiled core of nsforce (C++17, Eigen). Use the public names of the nsforce package; the "
      "classes here are instantiated per number of joints (suffix 3..7).";
  module.attr("__version__") = NSFORCE_VERSION;
  module.attr("MIN_JOINTS") = nsforce::bindings::kMinJoints;
  module.attr("MAX_JOINTS") = nsforce::bindings::kMaxJoints;
  nsforce::bindings::bind_robot(module);
  nsforce::bindings::bind_decomposition(module);
  nsforce::bindings::bind_controller(module);
  nsforce::bindings::bind_environment(module);
  nsforce::bindings::bind_simulation(module);
  nsforce::bindings::bind_batch(module);
}
