// nsforce bindings: array arguments read without a detour through Python.
//
// Every per-call binding (robot kinematics and dynamics, decompose, Controller.step, Plant.step)
// takes its vectors as plain Python objects and reads them here. The common case, a 1-D float64
// numpy array of the right length (any stride), is read straight from its buffer; everything
// else (lists, integer arrays, wrong shapes or dtypes, non-finite values where they are refused)
// goes to as_array() below (also exposed as nsforce._core.as_array), which converts what it can
// and raises a ValueError / TypeError naming the argument. One rule for every entry point, and
// the fast path costs a few tens of nanoseconds instead of the microseconds of a full check.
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

/// The numpy module (imported once, kept for the life of the process).
inline py::handle numpy() {
  // Deliberately leaked: a static py::object would be destroyed after the interpreter.
  static py::handle module = py::module_::import("numpy").release();
  return module;
}

/// Whether numpy turns `value` into a float array (no TypeError or ValueError).
inline bool is_array(py::handle value) {
  try {
    numpy().attr("asarray")(value,
                            py::arg("dtype") = py::module_::import("builtins").attr("float"));
  } catch (py::error_already_set& error) {
    if (error.matches(PyExc_TypeError) || error.matches(PyExc_ValueError)) return false;
    throw;
  }
  return true;
}

/// `value` on one line for a message: numpy's printout (6 digits, summarised beyond 20 entries)
/// of an array-like, repr() otherwise, cut to 200 characters.
inline std::string describe(py::handle value) {
  py::object text;
  if (is_array(value)) {
    text = numpy().attr("array2string")(numpy().attr("asarray")(value), py::arg("precision") = 6,
                                        py::arg("threshold") = 20);
  } else {
    text = py::repr(value);
  }
  std::string line = py::str(" ").attr("join")(text.attr("split")()).cast<std::string>();
  // Python counts characters, not bytes: cut by code points as Python would.
  const py::str unicode(line);
  if (py::len(unicode) < 200) return line;
  return unicode[py::slice(0, 197, 1)].cast<std::string>() + "...";
}

[[noreturn]] inline void raise(PyObject* type, const std::string& message) {
  PyErr_SetString(type, message.c_str());
  throw py::error_already_set();
}

}  // namespace detail_arguments

/// `value` as a C-contiguous float64 numpy array of `shape` (a sequence of ints), named `name` in
/// every error: TypeError for a str or bytes, or what numpy reads as another dtype than integer or
/// floating (objects, complex, booleans); ValueError for a ragged sequence, another shape (no
/// broadcasting) or, with `finite`, a non-finite entry. The messages are those of the package's
/// documented boundary (python/nsforce/_validation.py).
inline py::object as_array(const std::string& name, py::handle value, py::handle shape,
                           bool finite = true) {
  namespace arg = detail_arguments;
  const py::handle np = arg::numpy();
  const py::tuple expected(py::reinterpret_borrow<py::object>(shape));
  const std::string shape_text = py::repr(expected).cast<std::string>();
  if (PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr())) {
    arg::raise(PyExc_TypeError, name + " must be a numeric array of shape " + shape_text +
                                    ", got " + py::repr(value).cast<std::string>());
  }
  py::object raw;
  try {
    raw = np.attr("asarray")(value);
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_ValueError)) throw;  // ragged nested sequences raise ValueError
    const std::string reason = py::str(error.value()).cast<std::string>();
    py::raise_from(error, PyExc_ValueError,
                   (name + " must be a numeric array of shape " + shape_text + ", got " +
                    arg::describe(value) + " (" + reason + ")")
                       .c_str());
    throw py::error_already_set();
  }
  const py::object dtype = raw.attr("dtype");
  const std::string kind = dtype.attr("kind").cast<std::string>();
  if (kind != "i" && kind != "u" && kind != "f") {
    arg::raise(PyExc_TypeError, name + " must be a real numeric array of shape " + shape_text +
                                    ", got dtype " + py::str(dtype).cast<std::string>());
  }
  const py::object actual = raw.attr("shape");
  if (!actual.equal(expected)) {
    arg::raise(PyExc_ValueError, name + " must have shape " + shape_text + ", got shape " +
                                     py::repr(actual).cast<std::string>() + ": " +
                                     arg::describe(value));
  }
  py::object array = np.attr("ascontiguousarray")(raw, py::arg("dtype") = np.attr("float64"));
  if (finite) {
    const py::object is_finite = np.attr("isfinite")(array);
    if (!np.attr("all")(is_finite).cast<bool>()) {
      const py::object bad = np.attr("flatnonzero")(is_finite.attr("__invert__")());
      arg::raise(PyExc_ValueError, name + " must be finite, got " + arg::describe(value) +
                                       " (non-finite at flat index " +
                                       py::str(bad.attr("tolist")()).cast<std::string>() + ")");
    }
  }
  return array;
}

/// `value` as a vector of `size` entries (a fixed-size one, or one of bounded size such as
/// VectorN<kRuntimeJoints>), named `name` in any error.
template <typename Vector>
Vector vector_argument(py::handle value, const char* name, Finite finite, int size) {
  Vector out;
  out.resize(size);
  if (detail_arguments::read_float64_vector(value, size, out.data()) &&
      (finite == Finite::allowed || out.allFinite())) {
    return out;
  }
  // Slow path: converts what it can, raises the documented error for everything else.
  const py::object checked =
      as_array(name, value, py::make_tuple(size), finite == Finite::required);
  if (!detail_arguments::read_float64_vector(checked, size, out.data())) {
    throw py::type_error(std::string(name) + ": the conversion returned an unexpected value");
  }
  return out;
}

/// vector_argument() of a fixed-size vector: its size is the type's.
template <typename Vector>
Vector vector_argument(py::handle value, const char* name, Finite finite) {
  static_assert(Vector::SizeAtCompileTime != Eigen::Dynamic, "give the size of a bounded vector");
  return vector_argument<Vector>(value, name, finite, static_cast<int>(Vector::SizeAtCompileTime));
}

/// The number of entries of `value`, the vector that sets an arm's joint count (its link
/// lengths): ValueError naming `name` unless it is 1-D with 2 to kMaxRuntimeJoints entries.
inline int joint_count_argument(py::handle value, const char* name) {
  const py::object array = detail_arguments::numpy().attr("asarray")(value);
  const py::tuple shape = array.attr("shape");
  const py::ssize_t entries = shape.size() == 1 ? shape[0].cast<py::ssize_t>() : -1;
  if (entries < 2 || entries > kMaxRuntimeJoints) {
    detail_arguments::raise(PyExc_ValueError,
                            std::string(name) + " must have 2 to " +
                                std::to_string(kMaxRuntimeJoints) +
                                " entries (one per joint), got shape " +
                                py::repr(array.attr("shape")).cast<std::string>());
  }
  return static_cast<int>(entries);
}

/// A getter and a setter of a per-joint vector field of a struct (the controller's options, a
/// drive's parameters): the new value must have as many entries as the struct was made for
/// (ValueError naming `name` otherwise); finiteness is the struct's validate()'s check.
template <typename Options, typename Vector>
auto joint_vector_getter(Vector Options::* member) {
  return [member](const Options& options) -> Vector { return options.*member; };
}
template <typename Options, typename Vector>
auto joint_vector_setter(Vector Options::* member, const char* name) {
  return [member, name](Options& options, py::handle value) {
    Vector& target = options.*member;
    target = vector_argument<Vector>(value, name, Finite::allowed, static_cast<int>(target.size()));
  };
}

}  // namespace nsforce::bindings
