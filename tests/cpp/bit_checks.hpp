// What the real-time checks of both controllers share (test_realtime_*.cpp through
// realtime_support.hpp, test_spatial_robot_alloc.cpp): the invalid values every input component is
// given, the safe modes, and bitwise comparison of torques. Nothing here depends on a robot.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/controller_options.hpp"

namespace nsforce_realtime {

using nsforce::SafeMode;

/// A value the controller must refuse (non-finite, or finite and beyond every documented limit).
struct InvalidValue {
  const char* name;
  double value;
};

inline const std::vector<InvalidValue>& invalid_values() {
  static const std::vector<InvalidValue> values = {
      {"quiet NaN", std::numeric_limits<double>::quiet_NaN()},
      {"signalling NaN", std::numeric_limits<double>::signaling_NaN()},
      {"+Inf", std::numeric_limits<double>::infinity()},
      {"-Inf", -std::numeric_limits<double>::infinity()},
      {"+1e300", 1e300},
      {"-1e300", -1e300},
  };
  return values;
}

inline const char* mode_name(SafeMode mode) {
  switch (mode) {
    case SafeMode::zero:
      return "zero";
    case SafeMode::damping:
      return "damping";
    case SafeMode::hold:
      return "hold";
  }
  return "?";
}

inline constexpr SafeMode kSafeModes[] = {SafeMode::zero, SafeMode::damping, SafeMode::hold};

/// The bit pattern of a double (memcpy: the only portable, well-defined way).
inline std::uint64_t bits_of(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

/// "(1.5 [0x3ff8000000000000], ...)": values and bit patterns, so that a failed bitwise comparison
/// shows where the vectors differ (-0.0 against 0.0, two NaN payloads).
template <typename Derived>
std::string bits_text(const Eigen::MatrixBase<Derived>& values) {
  std::ostringstream out;
  out.precision(17);
  out << '(';
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    out << (i > 0 ? ", " : "") << values(i) << " [0x" << std::hex << bits_of(values(i)) << std::dec
        << ']';
  }
  out << ')';
  return out.str();
}

}  // namespace nsforce_realtime

/// Bitwise equality of two torques, with both printed (values and bit patterns) on failure.
#define CHECK_SAME_BITS(actual, expected)                                                          \
  CHECK_EQ(nsforce_realtime::bits_text(actual), nsforce_realtime::bits_text(expected))
