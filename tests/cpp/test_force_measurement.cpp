// Checks of nsforce/low_pass_filter.hpp and nsforce/force_sensor.hpp, the force measurement chain
// of the real-robot simulation: the filter's gain and phase, fitted by least squares to its
// steady-state output for sinusoids of 1 Hz to 200 Hz at 500 Hz, against response(); response()
// against the Butterworth prototype transformed by the bilinear transform with pre-warping,
// computed here independently, and the Butterworth magnitude in warped frequency; -3 dB at the
// cutoff and unit DC gain; reset() as a steady state and the step response; a non-finite input
// refused with the state unchanged; the sensor's noise reproducible per (seed, stream), of the
// set standard deviation and zero mean, quantised to multiples of the resolution; every refused
// field; and no operator new in update(), reset() and measure() for Dim = 2 and 6.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "check.hpp"
#include "nsforce/force_sensor.hpp"
#include "nsforce/low_pass_filter.hpp"
#include "nsforce/types.hpp"

// ---- The operator new counter (new_counter.hpp). ----------------------------------------------

#include "new_counter.hpp"

using nsforce_check::g_news;

// Every member compiles (under the strict warnings) for the planar and the spatial wrench.
template class nsforce::LowPassFilter<2>;
template class nsforce::LowPassFilter<6>;
template class nsforce::SimulatedForceSensor<2>;
template class nsforce::SimulatedForceSensor<6>;

namespace {

using nsforce::ForceSensorSettings;
using nsforce::LowPassFilter;
using nsforce::LowPassFilterSettings;
using nsforce::SimulatedForceSensor;
using nsforce::Status;
using Complex = std::complex<double>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRate = 500.0;          // Hz, the control rate
constexpr double kPeriod = 1.0 / kRate;  // s
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// noexcept of the per-sample functions (the build stops here if one is not).
template <int Dim>
constexpr bool per_sample_functions_are_noexcept() {
  LowPassFilter<Dim>* filter = nullptr;
  SimulatedForceSensor<Dim>* sensor = nullptr;
  const typename LowPassFilter<Dim>::Vector* v = nullptr;
  return noexcept(filter->update(*v)) && noexcept(filter->reset(*v)) &&
         noexcept(filter->output()) && noexcept(filter->response(1.0)) &&
         noexcept(sensor->measure(*v));
}
static_assert(per_sample_functions_are_noexcept<2>(), "Dim = 2: a per-sample function throws");
static_assert(per_sample_functions_are_noexcept<6>(), "Dim = 6: a per-sample function throws");

LowPassFilterSettings filter_settings(double cutoff_hz, int order) {
  LowPassFilterSettings settings;
  settings.cutoff_hz = cutoff_hz;
  settings.order = order;
  return settings;
}

ForceSensorSettings sensor_settings(double noise_std, double resolution, std::uint64_t seed) {
  ForceSensorSettings settings;
  settings.noise_std = noise_std;
  settings.resolution = resolution;
  settings.seed = seed;
  return settings;
}

/// The Butterworth prototype of `order` at s, cutoff wc (rad/s).
Complex analogue_butterworth(Complex s, double wc, int order) {
  const Complex u = s / wc;
  return order == 1 ? 1.0 / (1.0 + u) : 1.0 / (1.0 + std::sqrt(2.0) * u + u * u);
}

/// The tolerance of a comparison of the filter of `cutoff_hz` at `period` with the ideal
/// Butterworth response: 1e-12, plus the rounding of a1 and a2 (a few eps) amplified by 1/K^order,
/// K = tan(pi fc T), the conditioning of the direct form at a cutoff far below the sample rate.
/// (It is 1e-12 + 2e-14 at 31.25 Hz and 500 Hz, 1e-12 + 4e-13 for the second order at 7.81 Hz.)
double ideal_tolerance(double cutoff_hz, double period, int order) {
  const double k = std::tan(kPi * cutoff_hz * period);
  return 1e-12 + 4.0 * std::numeric_limits<double>::epsilon() / std::pow(k, order);
}

/// The largest amplification of a rounding error in the recursion: max over f of 1/|A(f)|, A the
/// denominator (1 + a1 z^-1 + a2 z^-2).
double roundoff_gain(const LowPassFilter<2>& filter) {
  const std::array<double, 3>& a = filter.denominator();
  double gain = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const Complex w = std::polar(1.0, -kPi * i / 1000.0);
    gain = std::max(gain, 1.0 / std::abs(a[0] + a[1] * w + a[2] * w * w));
  }
  return gain;
}

/// The prototype through the bilinear transform s = (2/T)(z - 1)/(z + 1), wc pre-warped to
/// (2/T) tan(pi fc T), at z = exp(j 2 pi f T).
Complex bilinear_butterworth(double f, double fc, double period, int order) {
  const Complex z = std::polar(1.0, 2.0 * kPi * f * period);
  const Complex s = (2.0 / period) * (z - 1.0) / (z + 1.0);
  const double wc = (2.0 / period) * std::tan(kPi * fc * period);
  return analogue_butterworth(s, wc, order);
}

// ---- The filter's frequency response. ---------------------------------------------------------

/// The steady-state response of `filter` (component `axis`) to sin(2 pi f t), as the complex
/// amplitude A + jB of the least-squares fit y_k = A sin(theta_k) + B cos(theta_k): H(f) itself.
template <int Dim>
Complex fitted_response(LowPassFilter<Dim>& filter, double f, int axis) {
  using Vector = typename LowPassFilter<Dim>::Vector;
  filter.reset(Vector::Zero());
  const int transient = 1000;  // the slowest pole (1 Hz cutoff) decays to 1e-12 in ~ 700 samples
  const int samples = 2000;
  double ss = 0.0, sc = 0.0, cc = 0.0, ys = 0.0, yc = 0.0;
  for (int k = 0; k < transient + samples; ++k) {
    const double theta = 2.0 * kPi * f * k * filter.sample_period();
    Vector input = Vector::Zero();
    input(axis) = std::sin(theta);
    if (filter.update(input) != Status::ok) return Complex(kNan, kNan);
    if (k < transient) continue;
    const double s = std::sin(theta);
    const double c = std::cos(theta);
    const double y = filter.output()(axis);
    ss += s * s;
    sc += s * c;
    cc += c * c;
    ys += y * s;
    yc += y * c;
  }
  const double det = ss * cc - sc * sc;
  return Complex((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det);
}

TEST(low_pass_filter, fitted_gain_and_phase_match_the_transfer_function) {
  for (const int order : {1, 2}) {
    for (const double cutoff : {31.25, 5.0, 100.0}) {
      LowPassFilter<2> filter(filter_settings(cutoff, order), kPeriod);
      for (const double f : {1.0, 10.0, cutoff, 100.0, 200.0}) {
        SCOPED_CONTEXT("order ", order, ", cutoff ", cutoff, " Hz, f = ", f, " Hz");
        const Complex expected = filter.response(f);
        for (const int axis : {0, 1}) {
          const Complex fitted = fitted_response(filter, f, axis);
          CHECK(std::abs(fitted - expected) <= 1e-9 * std::abs(expected));
        }
      }
    }
  }
  // The spatial filter the same, axis by axis (axis 5 of a 6-vector).
  LowPassFilter<6> spatial(filter_settings(31.25, 2), kPeriod);
  CHECK(std::abs(fitted_response(spatial, 10.0, 5) - spatial.response(10.0)) <=
        1e-9 * std::abs(spatial.response(10.0)));
}

TEST(low_pass_filter, response_is_the_prewarped_bilinear_butterworth) {
  for (const double period : {kPeriod, 1e-3, 1.25e-4}) {
    const double nyquist = 0.5 / period;
    for (const int order : {1, 2}) {
      for (const double cutoff : {31.25, 1.0, 7.81, 0.4 * nyquist, 0.99 * nyquist}) {
        SCOPED_CONTEXT("T = ", period, " s, order ", order, ", cutoff ", cutoff, " Hz");
        const LowPassFilter<2> filter(filter_settings(cutoff, order), period);
        const double tolerance = ideal_tolerance(cutoff, period, order);
        // -3 dB at the cutoff, unit DC gain.
        CHECK_NEAR(std::abs(filter.response(cutoff)), 1.0 / std::sqrt(2.0), tolerance);
        CHECK_NEAR(filter.response(0.0).real(), 1.0, 1e-15);
        CHECK_NEAR(filter.response(0.0).imag(), 0.0, 1e-15);
        const std::array<double, 3>& b = filter.numerator();
        const std::array<double, 3>& a = filter.denominator();
        CHECK_NEAR((b[0] + b[1] + b[2]) / (a[0] + a[1] + a[2]), 1.0, 1e-15);
        CHECK_EQ(a[0], 1.0);
        if (order == 1) {
          CHECK_EQ(b[2], 0.0);
          CHECK_EQ(a[2], 0.0);
        }
        const double wc = (2.0 / period) * std::tan(kPi * cutoff * period);
        for (int i = 0; i < 100; ++i) {
          const double f = nyquist * i / 100.0;
          const Complex h = filter.response(f);
          const Complex expected = bilinear_butterworth(f, cutoff, period, order);
          CHECK(std::abs(h - expected) <= tolerance * std::max(std::abs(expected), 1e-6));
          // Butterworth in warped frequency: |H| = 1 / sqrt(1 + (wa / wc)^(2 order)).
          const double wa = (2.0 / period) * std::tan(kPi * f * period);
          const double magnitude = 1.0 / std::sqrt(1.0 + std::pow(wa / wc, 2 * order));
          CHECK(std::abs(std::abs(h) - magnitude) <= tolerance * std::max(magnitude, 1e-6));
        }
      }
    }
  }
  // The default: 31.25 Hz, second order, a ~21 degree lag at the task's ~8 Hz.
  const LowPassFilter<2> standard(LowPassFilterSettings{}, kPeriod);
  CHECK_EQ(standard.settings().cutoff_hz, 31.25);
  CHECK_EQ(standard.settings().order, 2);
  CHECK_EQ(standard.sample_period(), kPeriod);
  const double lag = -std::arg(standard.response(8.0)) * 180.0 / kPi;
  CHECK(lag > 20.0 && lag < 22.0);
}

// ---- Reset, step response and non-finite input. -------------------------------------------------

TEST(low_pass_filter, reset_is_a_steady_state_and_the_step_settles_to_one) {
  using Vector = LowPassFilter<2>::Vector;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  for (const int order : {1, 2}) {
    for (const double cutoff : {31.25, 1.0, 240.0}) {
      SCOPED_CONTEXT("order ", order, ", cutoff ", cutoff, " Hz");
      LowPassFilter<2> filter(filter_settings(cutoff, order), kPeriod);
      CHECK_EQ(filter.output(), Vector::Zero());
      // The recursion's rounding, amplified by up to roundoff_gain() (8 for the default filter,
      // 6e3 for the second order at 1 Hz): 1e-15 relative for the default cutoff.
      const double gain = roundoff_gain(filter);
      const double tolerance = cutoff == 31.25 ? 1e-15 : 4.0 * kEps * gain;
      const Vector value(3.7, -12.25);
      filter.reset(value);
      CHECK_EQ(filter.output(), value);
      double worst = 0.0;
      for (int k = 0; k < 5000; ++k) {
        REQUIRE(filter.update(value) == Status::ok);
        worst = std::max(worst, (filter.output() - value).cwiseAbs().maxCoeff());
      }
      CHECK(worst <= tolerance * value.cwiseAbs().maxCoeff());
      // Step from 0 to 1: settles to 1. Below a quarter of the rate (K < 1, the poles on the
      // positive real side) the first order does not overshoot and the second overshoots by the
      // Butterworth's few per cent (4.3 % for the analogue prototype); above it the bilinear
      // transform's poles near z = -1 ring.
      filter.reset(Vector::Zero());
      double peak = 0.0;
      for (int k = 0; k < 5000; ++k) {
        filter.update(Vector::Ones());
        peak = std::max(peak, filter.output()(0));
      }
      CHECK_NEAR(filter.output()(0), 1.0, 1e-13 + 4.0 * kEps * gain);
      CHECK_NEAR(filter.output()(1), 1.0, 1e-13 + 4.0 * kEps * gain);
      if (cutoff < 0.25 * kRate) {
        if (order == 1) {
          CHECK(peak <= 1.0 + 4.0 * kEps * gain);
        } else {
          CHECK(peak > 1.035 && peak < 1.05);
        }
      }
    }
  }
}

TEST(low_pass_filter, a_non_finite_input_is_refused_and_changes_nothing) {
  using Vector = LowPassFilter<6>::Vector;
  for (const int order : {1, 2}) {
    SCOPED_CONTEXT("order ", order);
    LowPassFilter<6> refused(filter_settings(31.25, order), kPeriod);
    LowPassFilter<6> clean(filter_settings(31.25, order), kPeriod);
    int mismatches = 0;
    int wrong_status = 0;
    for (int k = 0; k < 400; ++k) {
      Vector input;
      for (int i = 0; i < 6; ++i) input(i) = std::sin(0.05 * k + i) + 0.1 * i;
      if (k % 7 == 3) {
        Vector bad = input;
        bad(k % 6) = k % 2 == 0 ? kNan : (k % 3 == 0 ? -kInf : kInf);
        const Vector before = refused.output();
        wrong_status += refused.update(bad) == Status::invalid_input ? 0 : 1;
        mismatches += refused.output() == before ? 0 : 1;
      }
      wrong_status += refused.update(input) == Status::ok ? 0 : 1;
      clean.update(input);
      mismatches += refused.output() == clean.output() ? 0 : 1;  // bitwise
    }
    CHECK_EQ(wrong_status, 0);
    CHECK_EQ(mismatches, 0);
    CHECK(refused.output().allFinite());
  }
}

// ---- The sensor. --------------------------------------------------------------------------------

template <int Dim>
std::vector<typename SimulatedForceSensor<Dim>::Vector> readings(
    SimulatedForceSensor<Dim>& sensor, int count,
    const typename SimulatedForceSensor<Dim>::Vector& force) {
  std::vector<typename SimulatedForceSensor<Dim>::Vector> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) out.push_back(sensor.measure(force));
  return out;
}

/// The fraction of entries of `a` and `b` that differ.
template <typename Vector>
double differing(const std::vector<Vector>& a, const std::vector<Vector>& b) {
  int differ = 0;
  int total = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (Eigen::Index i = 0; i < a[k].size(); ++i, ++total) differ += a[k](i) != b[k](i) ? 1 : 0;
  }
  return static_cast<double>(differ) / total;
}

TEST(force_sensor, same_seed_and_stream_same_noise_otherwise_different) {
  using Vector = SimulatedForceSensor<6>::Vector;
  const Vector force = (Vector() << 1.0, -2.0, 30.0, 0.5, 0.0, -4.0).finished();
  for (const double resolution : {0.0, 0.01}) {
    SCOPED_CONTEXT("resolution ", resolution);
    const ForceSensorSettings settings = sensor_settings(0.1, resolution, 7);
    SimulatedForceSensor<6> first(settings), again(settings);
    SimulatedForceSensor<6> other_stream(settings, 1);
    SimulatedForceSensor<6> other_seed(sensor_settings(0.1, resolution, 8));
    const auto a = readings(first, 1000, force);
    const auto b = readings(again, 1000, force);
    const auto c = readings(other_stream, 1000, force);
    const auto d = readings(other_seed, 1000, force);
    CHECK_EQ(differing(a, b), 0.0);  // bitwise equal
    CHECK(differing(a, c) > 0.9);
    CHECK(differing(a, d) > 0.9);
    CHECK(differing(c, d) > 0.9);
    // A copy continues the same sequence.
    SimulatedForceSensor<6> copy = first;
    CHECK(first.measure(force) == copy.measure(force));
  }
  // (seed, stream) pairs that a plain seed ^ stream would confuse: (2, 0) against (3, 1).
  SimulatedForceSensor<6> two(sensor_settings(0.1, 0.0, 2), 0);
  SimulatedForceSensor<6> three(sensor_settings(0.1, 0.0, 3), 1);
  CHECK(differing(readings(two, 100, force), readings(three, 100, force)) > 0.9);
}

TEST(force_sensor, without_noise_and_resolution_the_input_passes_exactly) {
  using Vector = SimulatedForceSensor<2>::Vector;
  SimulatedForceSensor<2> sensor(sensor_settings(0.0, 0.0, 1));
  int mismatches = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector force(std::sin(1.3 * k) * std::pow(10.0, k % 9 - 4), 0.1 * k - 3.33);
    mismatches += sensor.measure(force) == force ? 0 : 1;
  }
  CHECK_EQ(mismatches, 0);
  const Vector inf_force(kInf, -kInf);
  CHECK(sensor.measure(inf_force) == inf_force);
  CHECK(std::isnan(sensor.measure(Vector(kNan, 0.0))(0)));
  CHECK_EQ(sensor.settings().noise_std, 0.0);
}

TEST(force_sensor, readings_are_multiples_of_the_resolution_near_the_noisy_force) {
  using Vector = SimulatedForceSensor<6>::Vector;
  for (const double resolution : {0.01, 0.25, 1e-3}) {
    SCOPED_CONTEXT("resolution ", resolution);
    // Without noise: the nearest multiple of the input.
    SimulatedForceSensor<6> exact(sensor_settings(0.0, resolution, 1));
    // With noise: the quantised reading against the same noise unquantised (same seed, stream).
    SimulatedForceSensor<6> quantised(sensor_settings(0.1, resolution, 5), 1);
    SimulatedForceSensor<6> raw(sensor_settings(0.1, 0.0, 5), 1);
    int off_grid = 0;
    int too_far = 0;
    int nonzero_error = 0;
    for (int k = 0; k < 2000; ++k) {
      Vector force;
      for (int i = 0; i < 6; ++i) force(i) = 20.0 * std::sin(0.37 * k + 1.1 * i);
      const Vector reading = exact.measure(force);
      const Vector noisy = quantised.measure(force);
      const Vector reference = raw.measure(force);
      for (int i = 0; i < 6; ++i) {
        for (const double value : {reading(i), noisy(i)}) {
          const double steps = value / resolution;
          off_grid += std::abs(steps - std::round(steps)) <= 1e-9 ? 0 : 1;
        }
        too_far += std::abs(reading(i) - force(i)) <= 0.5 * resolution * (1.0 + 1e-9) ? 0 : 1;
        too_far += std::abs(noisy(i) - reference(i)) <= 0.5 * resolution * (1.0 + 1e-9) ? 0 : 1;
        nonzero_error += reading(i) != force(i) ? 1 : 0;
      }
    }
    CHECK_EQ(off_grid, 0);
    CHECK_EQ(too_far, 0);
    CHECK(nonzero_error > 6000);  // (it does quantise)
  }
  // A non-finite force passes through the quantiser.
  SimulatedForceSensor<2> sensor(ForceSensorSettings{});
  const SimulatedForceSensor<2>::Vector reading = sensor.measure({kInf, kNan});
  CHECK(std::isinf(reading(0)) && reading(0) > 0.0);
  CHECK(std::isnan(reading(1)));
}

TEST(force_sensor, the_noise_has_the_set_deviation_and_zero_mean) {
  using Vector = SimulatedForceSensor<6>::Vector;
  const int n = 20000;
  for (const double noise : {0.1, 2.5}) {
    SCOPED_CONTEXT("noise_std ", noise);
    SimulatedForceSensor<6> sensor(sensor_settings(noise, 0.0, 11), 0);
    const Vector force = (Vector() << 10.0, -5.0, 0.0, 100.0, -0.3, 1.0).finished();
    Vector sum = Vector::Zero();
    Vector squares = Vector::Zero();
    for (int k = 0; k < n; ++k) {
      const Vector error = sensor.measure(force) - force;
      sum += error;
      squares += error.cwiseProduct(error);
    }
    const Vector mean = sum / n;
    for (int i = 0; i < 6; ++i) {
      const double variance = (squares(i) - n * mean(i) * mean(i)) / (n - 1);
      CHECK(std::abs(std::sqrt(variance) - noise) <= 0.03 * noise);
      CHECK(std::abs(mean(i)) <= 4.0 * noise / std::sqrt(static_cast<double>(n)));
    }
  }
  // The default sensor (0.1 N, 0.01 N steps): the quantisation barely changes the deviation.
  SimulatedForceSensor<2> standard(ForceSensorSettings{});
  double squares = 0.0;
  for (int k = 0; k < n; ++k) squares += standard.measure({0.0, 0.0}).squaredNorm();
  CHECK(std::abs(std::sqrt(squares / (2.0 * n)) - 0.1) <= 0.03 * 0.1);
}

// ---- Refused settings. --------------------------------------------------------------------------

TEST(force_measurement, every_refused_field_is_named) {
  using Sensor = SimulatedForceSensor<2>;
  using Filter = LowPassFilter<2>;
  CHECK_THROWS_WITH(Sensor(sensor_settings(-0.1, 0.01, 1)), std::invalid_argument,
                    "sensor.noise_std must be finite and non-negative, got -0.1");
  CHECK_THROWS_WITH(Sensor(sensor_settings(kInf, 0.01, 1)), std::invalid_argument,
                    "sensor.noise_std");
  CHECK_THROWS_WITH(Sensor(sensor_settings(0.1, kNan, 1)), std::invalid_argument,
                    "sensor.resolution must be finite and non-negative, got nan");
  CHECK_THROWS_WITH(Sensor(sensor_settings(0.1, -1e-3, 1)), std::invalid_argument,
                    "sensor.resolution");
  CHECK_THROWS_WITH(sensor_settings(0.1, -1.0, 1).validate("obstacle_sensor"),
                    std::invalid_argument, "obstacle_sensor.resolution");
  CHECK_THROWS_WITH(sensor_settings(0.1, -1.0, 1).validate(""), std::invalid_argument,
                    "resolution must be");
  CHECK_NOTHROW(Sensor(sensor_settings(0.0, 0.0, 0)));

  CHECK_THROWS_WITH(Filter(filter_settings(0.0, 2), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz must be positive, finite and below half the sample rate "
                    "(250 Hz at 500 Hz), got 0");
  CHECK_THROWS_WITH(Filter(filter_settings(-1.0, 2), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz");
  CHECK_THROWS_WITH(Filter(filter_settings(kNan, 2), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz");
  CHECK_THROWS_WITH(Filter(filter_settings(kInf, 1), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz");
  CHECK_THROWS_WITH(Filter(filter_settings(250.0, 2), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz must be positive, finite and below half the sample rate "
                    "(250 Hz at 500 Hz), got 250");
  CHECK_THROWS_WITH(Filter(filter_settings(300.0, 1), kPeriod), std::invalid_argument,
                    "sensor.cutoff_hz");
  CHECK_NOTHROW(Filter(filter_settings(249.9, 2), kPeriod));
  CHECK_NOTHROW(Filter(filter_settings(249.9, 1), kPeriod));
  CHECK_THROWS_WITH(filter_settings(250.0, 2).validate(500.0), std::invalid_argument,
                    "sensor.cutoff_hz");
  CHECK_NOTHROW(filter_settings(249.9, 2).validate(500.0));
  CHECK_THROWS_WITH(filter_settings(600.0, 2).validate(1000.0, "tcp_filter"), std::invalid_argument,
                    "tcp_filter.cutoff_hz");
  CHECK_THROWS_WITH(Filter(filter_settings(31.25, 0), kPeriod), std::invalid_argument,
                    "sensor.order must be 1 or 2, got 0");
  CHECK_THROWS_WITH(Filter(filter_settings(31.25, 3), kPeriod), std::invalid_argument,
                    "sensor.order must be 1 or 2, got 3");
  for (const double period : {0.0, -kPeriod, kNan, kInf}) {
    SCOPED_CONTEXT("sample_period ", period);
    CHECK_THROWS_WITH(Filter(LowPassFilterSettings{}, period), std::invalid_argument,
                      "sample_period must be positive and finite");
  }
}

// ---- No allocation. ----------------------------------------------------------------------------

/// update(), reset() and measure() 2000 times (refused inputs included): the operator new calls.
template <int Dim>
std::uint64_t measurement_allocations() {
  using Vector = typename LowPassFilter<Dim>::Vector;
  LowPassFilter<Dim> filter(LowPassFilterSettings{}, kPeriod);
  LowPassFilter<Dim> first_order(filter_settings(10.0, 1), kPeriod);
  SimulatedForceSensor<Dim> sensor(ForceSensorSettings{});
  SimulatedForceSensor<Dim> quiet(sensor_settings(0.0, 0.0, 1), 1);
  Vector bad = Vector::Zero();
  bad(0) = kNan;
  double sink = 0.0;
  const std::uint64_t before = g_news.load();
  for (int k = 0; k < 2000; ++k) {
    const Vector force = Vector::Constant(std::sin(0.01 * k));
    sink += static_cast<double>(filter.update(sensor.measure(force)));
    sink += static_cast<double>(first_order.update(quiet.measure(force)));
    sink += static_cast<double>(filter.update(bad));
    sink += filter.output().sum() + first_order.output().sum() + filter.response(k).real();
    if (k % 500 == 0) filter.reset(force);
  }
  const std::uint64_t calls = g_news.load() - before;
  CHECK(std::isfinite(sink));
  return calls;
}

TEST(force_measurement, update_reset_and_measure_do_not_allocate) {
  CHECK_EQ(measurement_allocations<2>(), 0U);
  CHECK_EQ(measurement_allocations<6>(), 0U);
  // The counter counts (a control).
  const std::uint64_t control = g_news.load();
  const std::vector<double>* allocated = new std::vector<double>(3, 1.0);
  CHECK(g_news.load() - control >= 2U);
  delete allocated;
}

}  // namespace
