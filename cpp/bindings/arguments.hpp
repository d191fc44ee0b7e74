// nsforce bindings: array arguments read without a detour through Python.
//
// Every per-call binding (robot kinematics and dynamics, decompose, Controller.step, Plant.step)
// takes its vectors as plain Python objects and reads them here. The common case, a 1-D float64
// numpy array of the right length (any stride), is read straight from its buffer; everything
// else (lists, integer arrays, wrong shapes or dtypes, non-finite values where they are refused)
// goes to nsforce._validation.as_array, which converts what it can and raises the package's
// ValueError / TypeError naming the argument. One rule for every entry point, and the fast path
// costs a few tens of nanoseconds instead of the microseconds of a Python-level check.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstring>
#include <string>

#include "nsforce/types.hpp"

namespace nsforce::bindings {

namespace py = pybind11;

/// Whether an argument must be finite (robot quantities) or may carry NaN / Inf to the controller,
/// which flags it (Status::invalid_input) instead of raising.
enum class Finite : bool { required = true, allowed = false };

namespace detail_arguments {

/// Reads a 1-D native float64 array of `size` entries into `out`; false when `value` is not one.
inline bool read_float64_vector(py::handle value, int size, double* out) {
  if (!py::detail::npy_api::get().PyArray_Check_(value.ptr())) return false;
  const auto* array = py::detail::array_proxy(value.ptr());
  const auto* descriptor = py::detail::array_descriptor_proxy(array->descr);
  if (array->nd != 1 || array->dimensions[0] != size ||
      descriptor->type_num != py::detail::npy_api::NPY_DOUBLE_ || descriptor->byteorder == '>') {
    return false;
  }
  const char* data = array->data;
  const ssize_t stride = array->strides[0];
  for (int i = 0; i < size; ++i) std::memcpy(out + i, data + i * stride, sizeof(double));
  return true;
}

/// nsforce._validation.as_array (imported once, kept for the life of the process).
inline py::handle validator() {
  static py::handle function = [] {
    // Deliberately leaked: a static py::object would be destroyed after the interpreter.
    py::object as_array = py::module_::import("nsforce._validation").attr("as_array");
    return as_array.release();
  }();
  return function;
}

}  // namespace detail_arguments

/// `value` as a fixed-size vector of `size` entries, named `name` in any error.
template <typename Vector>
Vector vector_argument(py::handle value, const char* name, Finite finite) {
  constexpr int size = static_cast<int>(Vector::SizeAtCompileTime);
  Vector out;
  if (detail_arguments::read_float64_vector(value, size, out.data()) &&
      (finite == Finite::allowed || out.allFinite())) {
    return out;
  }
  // Slow path: converts what it can, raises the package's error for everything else.
  const py::object checked = detail_arguments::validator()(
      name, value, py::make_tuple(size), py::arg("finite") = finite == Finite::required);
  if (!detail_arguments::read_float64_vector(checked, size, out.data())) {
    throw py::type_error(std::string(name) + ": the validator returned an unexpected value");
  }
  return out;
}

}  // namespace nsforce::bindings
