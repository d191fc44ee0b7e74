// Bindings of the force measurement chain's settings (low_pass_filter.hpp, force_sensor.hpp): the
// controller's low-pass filter and the simulated sensors of the real-robot loop. The filter and
// the sensor themselves run inside the loop; their checks are C++ (test_force_measurement.cpp),
// and they are not bound (each bound class costs the install's longest source time).
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

void bind_force_measurement(py::module_& module) {
  py::class_<LowPassFilterSettings>(module, "LowPassFilterSettings",
                                    "The controller's Butterworth low-pass filter on the measured "
                                    "force: cutoff_hz (Hz), order (1 or 2).")
      .def(py::init<>())
      .def_readwrite("cutoff_hz", &LowPassFilterSettings::cutoff_hz)
      .def_readwrite("order", &LowPassFilterSettings::order)
      .def("validate", &LowPassFilterSettings::validate, py::arg("sample_rate_hz"),
           py::arg("name") = std::string("sensor"),
           "Raises ValueError naming the field (`<name>.cutoff_hz`: positive, finite and below "
           "half of sample_rate_hz; `<name>.order`: 1 or 2) and the value.");
  py::class_<ForceSensorSettings>(module, "ForceSensorSettings",
                                  "The simulated force sensor: noise_std (N, per axis), "
                                  "resolution (N, 0 = none), seed.")
      .def(py::init<>())
      .def_readwrite("noise_std", &ForceSensorSettings::noise_std)
      .def_readwrite("resolution", &ForceSensorSettings::resolution)
      .def_readwrite("seed", &ForceSensorSettings::seed)
      .def("validate", &ForceSensorSettings::validate, py::arg("name") = std::string("sensor"),
           "Raises ValueError naming the field (`<name>.noise_std`, `<name>.resolution`: finite "
           "and non-negative) and the value.");
}

}  // namespace nsforce::bindings
