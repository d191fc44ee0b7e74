// nsforce: the construction-time checks every configuration struct shares (never used per step).
//
// The idiom: each configuration struct has `void validate(const std::string& name = "<default>")
// const`, which throws std::invalid_argument with the message
// `<name>.<field>[<index>] must be <what>, got <value>` (no `<name>.` when `name` is empty, no
// `[<index>]` for a scalar field). Values are printed in their shortest round-trip form
// (`0.1`, `-20000`, `1e+300`, `nan`, `inf`), so a message shows exactly the value that was given.
#pragma once

#include <Eigen/Core>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace nsforce::detail {

/// `value` in the shortest form that reads back to the same double (std::to_chars): `0.1`,
/// `-20000`, `1e+300`, `nan`, `-inf`.
inline std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (result.ec != std::errc{}) return std::to_string(value);  // (never: 32 characters suffice)
  return std::string(buffer, result.ptr);
}

/// `value` as Python's repr() of a float prints it: the shortest round-trip digits, in positional
/// notation for decimal exponents in [-4, 16) (always with a fractional part: `0.0`, `2500.0`),
/// otherwise in scientific notation with at least two exponent digits (`1e-05`, `1.5e+16`).
inline std::string format_python_float(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0.0 ? "inf" : "-inf";
  char buffer[40];
  const std::to_chars_result result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::scientific);
  if (result.ec != std::errc{}) return std::to_string(value);
  const std::string text(buffer, result.ptr);  // [-]d[.ddd]e(+|-)XX
  const std::size_t e = text.find('e');
  const bool negative = text[0] == '-';
  std::string digits;
  for (std::size_t i = negative ? 1U : 0U; i < e; ++i) {
    if (text[i] != '.') digits += text[i];
  }
  const int exponent = std::stoi(text.substr(e + 1));
  std::string out = negative ? "-" : "";
  if (exponent < -4 || exponent >= 16) {
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    const std::string magnitude = std::to_string(std::abs(exponent));
    return out + (exponent < 0 ? "e-" : "e+") + (magnitude.size() < 2 ? "0" : "") + magnitude;
  }
  if (exponent < 0) {
    return out + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  }
  const auto whole = static_cast<std::size_t>(exponent) + 1U;
  if (digits.size() <= whole) return out + digits + std::string(whole - digits.size(), '0') + ".0";
  return out + digits.substr(0, whole) + "." + digits.substr(whole);
}

/// A matrix as `[[a, b], [c, d]]`, row by row (shortest round-trip entries).
template <typename Derived>
std::string format_matrix(const Eigen::MatrixBase<Derived>& m) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    text += i > 0 ? ", [" : "[";
    for (Eigen::Index j = 0; j < m.cols(); ++j) {
      text += (j > 0 ? ", " : "") + format_number(m(i, j));
    }
    text += "]";
  }
  return text + "]";
}

/// `name.field`, or `field` alone when `name` is empty.
inline std::string field_name(const std::string& name, const char* field) {
  return name.empty() ? std::string(field) : name + "." + field;
}

/// Builds the message "<field>[<index>] must be <what>, got <value>" (no index when index < 0).
inline std::string field_message(const std::string& field, int index, const std::string& what,
                                 double value) {
  std::string text = field;
  if (index >= 0) text += "[" + std::to_string(index) + "]";
  return text + " must be " + what + ", got " + format_number(value);
}

/// Throws std::invalid_argument(field_message(...)) unless `condition` holds.
inline void require(bool condition, const std::string& field, int index, const std::string& what,
                    double value) {
  if (!condition) throw std::invalid_argument(field_message(field, index, what, value));
}

/// Throws std::invalid_argument("<field> must have <expected>, got <size>") unless `condition`
/// holds: the size check of a vector whose length is the arm's joint count (`expected` says
/// which, e.g. "4 entries (one per joint)" or "2 to 7 entries (one per joint)").
inline void require_entries(bool condition, const std::string& field, const std::string& expected,
                            Eigen::Index size) {
  if (!condition) {
    throw std::invalid_argument(field + " must have " + expected + ", got " + std::to_string(size));
  }
}

/// require_entries() for `values` of a `joints`-joint arm: one entry per joint.
template <typename Vector>
void require_joint_entries(const Vector& values, Eigen::Index joints, const std::string& field) {
  require_entries(values.size() == joints, field,
                  std::to_string(joints) + " entries (one per joint)", values.size());
}

/// require() for every entry of a fixed-size vector: `field[i]` names the first refused entry.
template <typename Vector, typename Predicate>
void require_each(const Vector& values, Predicate&& accepted, const std::string& field,
                  const std::string& what) {
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    require(accepted(values(i)), field, static_cast<int>(i), what, values(i));
  }
}

/// require_joint_entries() and require_each() of the per-joint field `<name>.<field>` of a
/// `joints`-joint arm: one entry per joint, each `accepted` (`what` says how).
template <typename Vector, typename Predicate>
void require_joint_field(const Vector& values, Eigen::Index joints, const std::string& name,
                         const char* field, Predicate&& accepted, const std::string& what) {
  const std::string full = field_name(name, field);
  require_joint_entries(values, joints, full);
  require_each(values, std::forward<Predicate>(accepted), full, what);
}

/// A constant joint-space inertia (`joints` x `joints`, kg m^2): finite, symmetric, with a
/// non-negative diagonal; throws std::invalid_argument naming `field` otherwise.
template <typename Matrix>
void require_joint_inertia(const Matrix& inertia, int joints, const std::string& field) {
  require_entries(inertia.rows() == joints && inertia.cols() == joints, field,
                  std::to_string(joints) + " x " + std::to_string(joints) +
                      " entries (joints x joints)",
                  inertia.size());
  require(inertia.allFinite(), field, -1, "finite", inertia.sum());
  const double asymmetry = (inertia - inertia.transpose()).cwiseAbs().maxCoeff();
  require(asymmetry <= 1e-12 * (1.0 + inertia.cwiseAbs().maxCoeff()), field, -1, "symmetric",
          asymmetry);
  for (int i = 0; i < joints; ++i) {
    require(inertia(i, i) >= 0.0, field, i, "non-negative on the diagonal", inertia(i, i));
  }
}

/// Predicates shared by the validate() functions.
inline bool is_finite(double v) noexcept { return std::isfinite(v); }
inline bool is_positive_finite(double v) noexcept { return std::isfinite(v) && v > 0.0; }
inline bool is_non_negative_finite(double v) noexcept { return std::isfinite(v) && v >= 0.0; }

}  // namespace nsforce::detail
