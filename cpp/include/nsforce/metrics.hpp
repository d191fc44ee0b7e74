// nsforce: the metrics of a closed-loop run, and the one list of their names.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "nsforce/simulation.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/trajectory.hpp"

namespace nsforce {

/// Closed-loop metrics of a run (docs/method.md#defaults), over the samples with
/// t >= `settings.metrics_start` (s). A diverged run's metrics describe the samples before the
/// divergence; with no sample in the window the error metrics are NaN (nothing was measured),
/// never zero. The fields in column order are those of metric_names.
struct Metrics {
  double tangential_error_rms_mm = 0.0;
  double tangential_error_max_mm = 0.0;
  double force_error_rms_n = 0.0;
  double force_error_max_n = 0.0;
  double obstacle_force_peak_n = 0.0;
  double obstacle_force_mean_contact_n = 0.0;
  double contact_time_s = 0.0;
  double wall_contact_lost_s = 0.0;
  double null_space_error_rms = 0.0;
  double min_manipulability = 0.0;
  bool stable = true;
};

/// The metric names in column order (BatchResults.metrics, Python's METRIC_NAMES): one list.
inline constexpr std::array<const char*, 11> metric_names = {"tangential_error_rms_mm",
                                                             "tangential_error_max_mm",
                                                             "force_error_rms_n",
                                                             "force_error_max_n",
                                                             "obstacle_force_peak_n",
                                                             "obstacle_force_mean_contact_n",
                                                             "contact_time_s",
                                                             "wall_contact_lost_s",
                                                             "null_space_error_rms",
                                                             "min_manipulability",
                                                             "stable"};

/// The metrics as numbers in the order of metric_names (`stable` as 0 or 1).
inline std::array<double, metric_names.size()> metric_values(const Metrics& m) noexcept {
  return {m.tangential_error_rms_mm, m.tangential_error_max_mm, m.force_error_rms_n,
          m.force_error_max_n,       m.obstacle_force_peak_n,   m.obstacle_force_mean_contact_n,
          m.contact_time_s,          m.wall_contact_lost_s,     m.null_space_error_rms,
          m.min_manipulability,      m.stable ? 1.0 : 0.0};
}

/// The metrics of `log`, a run along `path`: the tangential error along x (the wall's direction),
/// the force error against the path's desired normal force at each logged time, times as sample
/// counts times `settings.control_period`, over t >= `settings.metrics_start`.
template <int N>
Metrics compute_metrics(const SimulationLog<N>& log, const Trajectory& path,
                        const SimulationSettings& settings) {
  const double control_period = settings.control_period;
  const double start = settings.metrics_start;
  Metrics metrics;
  metrics.stable =
      !log.diverged && log.q.allFinite() && log.dq.allFinite() && log.torque.allFinite();
  double tangential_sq = 0.0;
  double force_sq = 0.0;
  double null_sq = 0.0;
  double contact_force_sum = 0.0;
  std::size_t used = 0;
  std::size_t contact_samples = 0;
  std::size_t lost_samples = 0;
  double min_manip = std::numeric_limits<double>::infinity();
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(log.samples); ++r) {
    if (log.time(r) < start - 1e-12) continue;
    ++used;
    const double tangential = (log.x_desired(r, 0) - log.x(r, 0)) * 1e3;
    const double force_error = path.reference(log.time(r)).force(1) - log.force(r, 1);
    const double bar = log.obstacle_force.row(r).norm();
    tangential_sq += tangential * tangential;
    force_sq += force_error * force_error;
    null_sq += log.null_space_error(r) * log.null_space_error(r);
    metrics.tangential_error_max_mm =
        std::max(metrics.tangential_error_max_mm, std::abs(tangential));
    metrics.force_error_max_n = std::max(metrics.force_error_max_n, std::abs(force_error));
    metrics.obstacle_force_peak_n = std::max(metrics.obstacle_force_peak_n, bar);
    if (bar > 0.0) {
      ++contact_samples;
      contact_force_sum += bar;
    }
    if (log.force(r, 1) == 0.0) ++lost_samples;
    min_manip = std::min(min_manip, log.manipulability(r));
  }
  if (used > 0) {
    const auto count = static_cast<double>(used);
    metrics.tangential_error_rms_mm = std::sqrt(tangential_sq / count);
    metrics.force_error_rms_n = std::sqrt(force_sq / count);
    metrics.null_space_error_rms = std::sqrt(null_sq / count);
    metrics.min_manipulability = min_manip;
  }
  if (used == 0) {
    // No sample in the window (a run that diverged before `start`): no error was measured.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    metrics.tangential_error_rms_mm = metrics.tangential_error_max_mm = nan;
    metrics.force_error_rms_n = metrics.force_error_max_n = nan;
    metrics.obstacle_force_peak_n = metrics.null_space_error_rms = nan;
    metrics.min_manipulability = nan;
  }
  if (contact_samples > 0) {
    metrics.obstacle_force_mean_contact_n =
        contact_force_sum / static_cast<double>(contact_samples);
  }
  metrics.contact_time_s = static_cast<double>(contact_samples) * control_period;
  metrics.wall_contact_lost_s = static_cast<double>(lost_samples) * control_period;
  return metrics;
}

}  // namespace nsforce
