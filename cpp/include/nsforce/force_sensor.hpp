// nsforce: the simulated force sensor of the real-robot simulation: the true force plus white
// Gaussian noise, quantised.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>

#include "nsforce/validation.hpp"

namespace nsforce {

/// A simulated force sensor: the true force plus white Gaussian noise, then quantised. The
/// defaults are chosen for our default real robot, not measured: JR3-class sensors of a 100 to
/// 200 N range show a noise of 0.05 to 0.2 N, and a 16-bit reading of a ~100 N range has a step
/// of ~0.006 N.
struct ForceSensorSettings {
  double noise_std = 0.1;    ///< N, per axis, the noise's standard deviation (0 = none)
  double resolution = 0.01;  ///< N, the quantisation step (0 = none)
  std::uint64_t seed = 1;    ///< the noise's seed (dimensionless): same seed, same noise

  /// Throws std::invalid_argument naming `<name>.noise_std` or `<name>.resolution` (each must be
  /// finite and non-negative) and the value.
  void validate(const std::string& name = "sensor") const {
    detail::require(detail::is_non_negative_finite(noise_std),
                    detail::field_name(name, "noise_std"), -1, "finite and non-negative",
                    noise_std);
    detail::require(detail::is_non_negative_finite(resolution),
                    detail::field_name(name, "resolution"), -1, "finite and non-negative",
                    resolution);
  }
};

/// A Dim-axis force sensor: measure() returns the true force plus independent zero-mean Gaussian
/// noise of standard deviation `noise_std` on every axis, rounded to the nearest multiple of
/// `resolution`. The noise comes from std::mt19937_64 seeded from (seed, stream) through
/// std::seed_seq and std::normal_distribution: reproducible for a given standard library.
/// Construction validates (throws std::invalid_argument); measure() neither throws nor allocates.
template <int Dim>
class SimulatedForceSensor {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  /// Validates `settings` as `sensor`. `stream` tells apart two sensors built from one settings
  /// (the TCP's sensor 0, the obstacle's 1): different noise, both reproducible.
  explicit SimulatedForceSensor(const ForceSensorSettings& settings, std::uint64_t stream = 0)
      : settings_(settings) {
    settings_.validate();
    std::seed_seq sequence{static_cast<std::uint32_t>(settings_.seed),
                           static_cast<std::uint32_t>(settings_.seed >> 32U),
                           static_cast<std::uint32_t>(stream),
                           static_cast<std::uint32_t>(stream >> 32U)};
    engine_.seed(sequence);
  }

  /// The reading of `true_force` (N): true + noise, rounded to the nearest multiple of
  /// `resolution` (when positive). A non-finite true force passes through (plus noise), so that a
  /// divergence still shows. No noise is drawn when noise_std is 0.
  Vector measure(const Vector& true_force) noexcept {
    Vector reading = true_force;
    if (settings_.noise_std > 0.0) {
      for (Eigen::Index i = 0; i < reading.size(); ++i) {
        reading(i) += settings_.noise_std * normal_(engine_);
      }
    }
    if (settings_.resolution > 0.0) {
      const double step = settings_.resolution;
      for (Eigen::Index i = 0; i < reading.size(); ++i) {
        reading(i) = step * std::round(reading(i) / step);
      }
    }
    return reading;
  }

  const ForceSensorSettings& settings() const noexcept { return settings_; }

 private:
  ForceSensorSettings settings_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace nsforce
