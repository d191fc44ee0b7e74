// Bindings of the force measurement chain of the real-robot simulation: the controller's low-pass
// filter (low_pass_filter.hpp) and the simulated force sensor (force_sensor.hpp), both for the
// planar force (2 entries).
#include <pybind11/complex.h>

#include <cstdint>
#include <string>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

void bind_force_measurement(py::module_& module) {
  // (Block-scope names: the glue is one unity source, whose anonymous namespaces are shared.)
  using Force = Eigen::Vector2d;
  using Filter = LowPassFilter<2>;
  using Sensor = SimulatedForceSensor<2>;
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
  py::class_<Filter>(module, "LowPassFilter",
                     "Butterworth low-pass filter of a 2-vector (compiled): bilinear transform "
                     "pre-warped at the cutoff, direct form II transposed.")
      .def(py::init<const LowPassFilterSettings&, double>(), py::arg("settings"),
           py::arg("sample_period"),
           "Validates the settings as 'sensor' at the rate 1 / sample_period and sample_period "
           "(s). The output starts at zero.")
      .def(
          "reset",
          [](Filter& filter, py::handle value) {
            filter.reset(vector_argument<Force>(value, "value", Finite::required));
          },
          py::arg("value"), "The state as if `value` had always been the input.")
      .def(
          "update",
          [](Filter& filter, py::handle value) {
            return to_int(filter.update(vector_argument<Force>(value, "value", Finite::allowed)));
          },
          py::arg("value"),
          "One sample: returns the status bits (invalid_input, nothing changed, for a non-finite "
          "value).")
      .def_property_readonly("output", &Filter::output, "The filtered value.")
      .def_property_readonly("numerator", &Filter::numerator, "[b0, b1, b2].")
      .def_property_readonly("denominator", &Filter::denominator, "[1, a1, a2].")
      .def_property_readonly("settings", &Filter::settings)
      .def_property_readonly("sample_period", &Filter::sample_period)
      .def("response", &Filter::response, py::arg("frequency_hz"),
           "H(exp(j 2 pi f T)): the complex gain at frequency_hz (Hz).");
  py::class_<Sensor>(module, "ForceSensor",
                     "Simulated sensor of a 2-vector force (compiled): the true force plus white "
                     "Gaussian noise, quantised.")
      .def(py::init<const ForceSensorSettings&, std::uint64_t>(), py::arg("settings"),
           py::arg("stream") = 0,
           "Validates the settings as 'sensor'. `stream` tells apart sensors of one settings "
           "(the TCP's 0, the obstacle's 1).")
      .def(
          "measure",
          [](Sensor& sensor, py::handle force) {
            return sensor.measure(vector_argument<Force>(force, "force", Finite::allowed));
          },
          py::arg("force"), "The reading (N) of the true force (N).")
      .def_property_readonly("settings", &Sensor::settings);
}

}  // namespace nsforce::bindings
