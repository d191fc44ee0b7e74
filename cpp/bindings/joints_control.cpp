// The bindings of the controller and the closed loop, for every joint count the package offers
// (kRuntimeJoints): Controller and its options, the secondary-task functions, Plant, simulate,
// the batch. The controller and the loop themselves are compiled in instances_control.cpp
// (docs/developing.md#build-time).
#include "batch_n.hpp"
#include "bindings.hpp"
#include "controller_n.hpp"
#include "environment_n.hpp"
#include "simulation_n.hpp"

namespace nsforce::bindings {

void bind_control(py::module_& module) {
  bind_controller_n<kRuntimeJoints>(module);
  bind_plant_n<kRuntimeJoints>(module);
  bind_simulation_n<kRuntimeJoints>(module);
  bind_batch_n<kRuntimeJoints>(module);
}

}  // namespace nsforce::bindings
