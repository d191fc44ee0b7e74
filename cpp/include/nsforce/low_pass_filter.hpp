// nsforce: the controller's low-pass filter on a measured force: a first- or second-order
// Butterworth filter, discretised by the bilinear transform with pre-warping at the cutoff.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <complex>
#include <string>

#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// The controller's low-pass filter on a measured force: Butterworth, first or second order. The
/// default of a configuration's `[sensor]` table.
///
/// The defaults (31.25 Hz, second order) are chosen for our default real robot, not measured:
/// they are inspired by the JR3 force/torque sensor's own low-pass stages (its DSP offers cascaded
/// filters at 500, 125, 31.25 and 7.81 Hz at its 8 kHz rate). 31.25 Hz lies a few times below
/// the Nyquist frequency of the 500 Hz control rate (250 Hz), so the sensor noise above it is
/// attenuated well before it folds back, and it passes the task's bandwidth of about 8 Hz with
/// little phase lag (some 21 degrees at 8 Hz for the second order).
struct LowPassFilterSettings {
  double cutoff_hz = 31.25;  ///< Hz, the -3 dB frequency; below half the sample rate
  int order = 2;             ///< 1 or 2 (dimensionless)

  /// Throws std::invalid_argument naming `<name>.cutoff_hz` (must be positive, finite and below
  /// half of `sample_rate_hz` (Hz); the message gives that limit) or `<name>.order` (1 or 2).
  void validate(double sample_rate_hz, const std::string& name = "sensor") const {
    const double nyquist = 0.5 * sample_rate_hz;
    detail::require(detail::is_positive_finite(cutoff_hz) && cutoff_hz < nyquist,
                    detail::field_name(name, "cutoff_hz"), -1,
                    "positive, finite and below half the sample rate (" +
                        detail::format_number(nyquist) + " Hz at " +
                        detail::format_number(sample_rate_hz) + " Hz)",
                    cutoff_hz);
    detail::require(order == 1 || order == 2, detail::field_name(name, "order"), -1, "1 or 2",
                    static_cast<double>(order));
  }
};

/// A Butterworth low-pass filter of every entry of a Dim-vector, sampled every `sample_period`
/// (s). The analogue prototype `H_a(s) = 1 / (1 + s / wc)` (order 1) or
/// `1 / (1 + sqrt(2) s / wc + (s / wc)^2)` (order 2) is discretised by the bilinear (Tustin)
/// transform `s = (2 / T) (z - 1) / (z + 1)` with `wc = (2 / T) tan(pi fc T)` pre-warped, so that
/// |H| at `cutoff_hz` is 1/sqrt(2) and the DC gain is 1:
/// `H(z) = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 + a2 z^-2)` (b2 = a2 = 0 for order 1), run in
/// direct form II transposed. Construction validates (throws std::invalid_argument); after it,
/// nothing throws or allocates.
template <int Dim>
class LowPassFilter {
 public:
  using Vector = Eigen::Matrix<double, Dim, 1>;

  /// Validates `settings` as `sensor` at the rate 1 / `sample_period` and `sample_period` (s,
  /// positive and finite, field `sample_period`). The state starts at zero (output() == 0).
  LowPassFilter(const LowPassFilterSettings& settings, double sample_period)
      : settings_(settings), sample_period_(sample_period) {
    detail::require(detail::is_positive_finite(sample_period), "sample_period", -1,
                    "positive and finite", sample_period);
    settings_.validate(1.0 / sample_period);
    constexpr double kPi = 3.14159265358979323846;
    // K = wc T / 2 with the pre-warped wc.
    const double k = std::tan(kPi * settings_.cutoff_hz * sample_period_);
    // (a cutoff just below the Nyquist frequency whose product with T rounds to 1/2)
    detail::require(std::isfinite(k) && k > 0.0, "sensor.cutoff_hz", -1,
                    "below half the sample rate", settings_.cutoff_hz);
    if (settings_.order == 1) {
      // H = K (1 + z^-1) / ((K + 1) + (K - 1) z^-1)
      const double a1 = (k - 1.0) / (k + 1.0);
      const double b0 = 0.5 * (1.0 + a1);  // = K / (K + 1); the DC gain is 1 by construction
      numerator_ = {b0, b0, 0.0};
      denominator_ = {1.0, a1, 0.0};
    } else {
      // H = K^2 (1 + z^-1)^2 / ((K^2 + sqrt2 K + 1) + 2 (K^2 - 1) z^-1 + (K^2 - sqrt2 K + 1) z^-2)
      const double sqrt2 = std::sqrt(2.0);
      const double norm = k * k + sqrt2 * k + 1.0;
      const double a1 = 2.0 * (k * k - 1.0) / norm;
      const double a2 = (k * k - sqrt2 * k + 1.0) / norm;
      const double b0 = 0.25 * (1.0 + a1 + a2);  // = K^2 / norm; the DC gain is 1 by construction
      numerator_ = {b0, 2.0 * b0, b0};
      denominator_ = {1.0, a1, a2};
    }
    reset(Vector::Zero());
  }

  /// The state as if `value` had been the input forever: output() == value, and a constant input
  /// `value` keeps it there.
  void reset(const Vector& value) noexcept {
    output_ = value;
    // y = b0 x + s1, s2 = b2 x - a2 y at x = y = value.
    state1_ = (1.0 - numerator_[0]) * value;
    state2_ = (numerator_[2] - denominator_[2]) * value;
  }

  /// One sample. Status::ok, or Status::invalid_input for a non-finite entry of `input` (state and
  /// output unchanged).
  Status update(const Vector& input) noexcept {
    if (!input.allFinite()) return Status::invalid_input;
    output_ = numerator_[0] * input + state1_;
    state1_ = numerator_[1] * input - denominator_[1] * output_ + state2_;
    state2_ = numerator_[2] * input - denominator_[2] * output_;
    return Status::ok;
  }

  /// The filtered value after the last update() or reset() (the unit of the input).
  const Vector& output() const noexcept { return output_; }
  /// b0, b1, b2 (b2 = 0 for order 1).
  const std::array<double, 3>& numerator() const noexcept { return numerator_; }
  /// 1, a1, a2 (a2 = 0 for order 1).
  const std::array<double, 3>& denominator() const noexcept { return denominator_; }

  /// H(exp(j 2 pi f T)) at `frequency_hz` (Hz): the gain and phase of the filter at f.
  std::complex<double> response(double frequency_hz) const noexcept {
    constexpr double kPi = 3.14159265358979323846;
    const std::complex<double> z1 = std::polar(1.0, -2.0 * kPi * frequency_hz * sample_period_);
    const std::complex<double> z2 = z1 * z1;
    return (numerator_[0] + numerator_[1] * z1 + numerator_[2] * z2) /
           (denominator_[0] + denominator_[1] * z1 + denominator_[2] * z2);
  }

  const LowPassFilterSettings& settings() const noexcept { return settings_; }
  /// s
  double sample_period() const noexcept { return sample_period_; }

 private:
  LowPassFilterSettings settings_;
  double sample_period_;
  std::array<double, 3> numerator_{};
  std::array<double, 3> denominator_{};
  Vector output_ = Vector::Zero();
  Vector state1_ = Vector::Zero();  ///< direct form II transposed: s1, s2
  Vector state2_ = Vector::Zero();
};

}  // namespace nsforce
