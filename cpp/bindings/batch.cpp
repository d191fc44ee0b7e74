// Bindings of the batch runner (batch.hpp) that do not depend on the joint count: BatchStatus and
// batch_thread_count (the per-N classes: batch_n.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace nsforce::bindings {

void bind_batch(py::module_& module) {
  py::enum_<BatchStatus>(module, "BatchStatus", "How a batch job ended (BatchResults.status).")
      .value("ok", BatchStatus::ok)
      .value("diverged", BatchStatus::diverged)
      .value("failed", BatchStatus::failed);
  module.def("batch_thread_count", &batch_thread_count, py::arg("requested"), py::arg("jobs"));
}

}  // namespace nsforce::bindings
