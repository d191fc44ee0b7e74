// nsforce: the closed loop (controller at its rate with zero-order hold, plant at its step), the
// reference path of the paper's experiment, the initial pose and the metrics (design section 4).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "nsforce/controller.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// Rest-to-rest straight path along x at height y: wait, move from x_start to x_end at `speed` with
/// cosine velocity ramps `v (1 - cos(pi t / ramp_time)) / 2` at both ends, then hold. The desired
/// force is constant.
struct Path {
  double x_start = -0.35;  ///< m
  double x_end = 0.25;     ///< m
  double y = 0.65;         ///< m (the wall surface)
  double speed = 0.45;     ///< m/s
  double ramp_time = 0.15; ///< s
  double wait = 0.2;       ///< s before the motion
  double hold = 0.5;       ///< s after the motion
  Vector2 force = Vector2(0.0, 10.0);  ///< F_d (N)

  void validate() const {
    detail::require(std::isfinite(x_start), "path.x_start", -1, "finite", x_start);
    detail::require(std::isfinite(x_end), "path.x_end", -1, "finite", x_end);
    detail::require(std::isfinite(y), "path.y", -1, "finite", y);
    detail::require(std::isfinite(speed) && speed > 0.0, "path.speed", -1, "positive and finite",
                    speed);
    detail::require(std::isfinite(ramp_time) && ramp_time >= 0.0, "path.ramp_time", -1,
                    "finite and non-negative", ramp_time);
    detail::require(std::isfinite(wait) && wait >= 0.0, "path.wait", -1, "finite and non-negative",
                    wait);
    detail::require(std::isfinite(hold) && hold >= 0.0, "path.hold", -1, "finite and non-negative",
                    hold);
    detail::require(force.allFinite(), "path.force", -1, "finite", force.norm());
    detail::require(std::abs(x_end - x_start) >= speed * ramp_time, "path.ramp_time", -1,
                    "at most |x_end - x_start| / speed", ramp_time);
  }

  double distance() const noexcept { return std::abs(x_end - x_start); }
  /// Travel time distance / speed + ramp_time (s); zero for a path that does not move.
  double travel_time() const noexcept {
    return distance() > 0.0 ? distance() / speed + ramp_time : 0.0;
  }
  double duration() const noexcept { return wait + travel_time() + hold; }
  Vector2 start() const noexcept { return Vector2(x_start, y); }

  /// The reference at time t (s).
  TaskReference reference(double t) const noexcept {
    TaskReference ref;
    ref.force = force;
    const double total = travel_time();
    const double direction = x_end >= x_start ? 1.0 : -1.0;
    const double tau = std::clamp(t - wait, 0.0, total);
    double s = 0.0;
    double v = 0.0;
    double a = 0.0;
    if (total > 0.0 && t > wait && t < wait + total) {
      const double r = ramp_time;
      const double pi = 3.14159265358979323846;
      if (r > 0.0 && tau < r) {
        s = 0.5 * speed * (tau - r / pi * std::sin(pi * tau / r));
        v = 0.5 * speed * (1.0 - std::cos(pi * tau / r));
        a = 0.5 * speed * pi / r * std::sin(pi * tau / r);
      } else if (r > 0.0 && tau > total - r) {
        const double sigma = total - tau;
        s = distance() - 0.5 * speed * (sigma - r / pi * std::sin(pi * sigma / r));
        v = 0.5 * speed * (1.0 - std::cos(pi * sigma / r));
        a = -0.5 * speed * pi / r * std::sin(pi * sigma / r);
      } else {
        s = 0.5 * speed * r + speed * (tau - r);
        v = speed;
      }
    } else if (t >= wait + total) {
      s = distance();
    }
    ref.position = Vector2(x_start + direction * s, y);
    ref.velocity = Vector2(direction * v, 0.0);
    ref.acceleration = Vector2(direction * a, 0.0);
    return ref;
  }
};

/// Log of a closed-loop run, one row per controller sample (K rows), preallocated.
template <int N>
struct SimulationLog {
  using RowsN = Eigen::Matrix<double, Eigen::Dynamic, N, Eigen::RowMajor>;
  using Rows2 = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
  Eigen::VectorXd time;          ///< t (s)
  RowsN q, dq, torque;           ///< rad, rad/s, N m
  Rows2 x, x_desired;            ///< TCP and desired TCP position (m)
  Rows2 force;                   ///< F_E sampled at the controller instants (N)
  Rows2 obstacle_force;          ///< summed bar force on the robot (N)
  Eigen::VectorXd null_space_error;  ///< |en_dot| (rad/s)
  Eigen::VectorXd manipulability;    ///< w (m^2)
  Eigen::Matrix<std::uint32_t, Eigen::Dynamic, 1> status;  ///< controller Status bits
  std::size_t samples = 0;       ///< rows filled
  std::size_t plant_steps = 0;   ///< plant steps taken
  bool diverged = false;         ///< non-finite state or |qd| >= max_joint_speed

  void allocate(std::size_t rows) {
    const auto k = static_cast<Eigen::Index>(rows);
    time.setZero(k);
    q.setZero(k, N);
    dq.setZero(k, N);
    torque.setZero(k, N);
    x.setZero(k, 2);
    x_desired.setZero(k, 2);
    force.setZero(k, 2);
    obstacle_force.setZero(k, 2);
    null_space_error.setZero(k);
    manipulability.setZero(k);
    status.setZero(k);
  }

  void truncate(std::size_t rows) {
    const auto k = static_cast<Eigen::Index>(rows);
    time.conservativeResize(k);
    q.conservativeResize(k, N);
    dq.conservativeResize(k, N);
    torque.conservativeResize(k, N);
    x.conservativeResize(k, 2);
    x_desired.conservativeResize(k, 2);
    force.conservativeResize(k, 2);
    obstacle_force.conservativeResize(k, 2);
    null_space_error.conservativeResize(k);
    manipulability.conservativeResize(k);
    status.conservativeResize(k);
  }
};

/// Closed-loop settings: duration (s), controller decimation (plant steps per control period),
/// the joint speed that counts as divergence (rad/s).
struct SimulationSettings {
  double duration = 0.0;
  int control_decimation = 10;
  double max_joint_speed = 200.0;
};

/// Number of plant steps `floor(duration / dt + 1e-9)` (design section 4).
inline std::size_t plant_step_count(double duration, double dt) noexcept {
  return static_cast<std::size_t>(std::floor(duration / dt + 1e-9));
}

/// Plant steps per control period; throws std::invalid_argument unless the control period is a
/// whole multiple of the plant step to 1e-9 relative.
inline int control_decimation(double control_period, double dt) {
  detail::require(std::isfinite(control_period) && control_period > 0.0, "control_period", -1,
                  "positive and finite", control_period);
  detail::require(std::isfinite(dt) && dt > 0.0, "dt", -1, "positive and finite", dt);
  const double ratio = control_period / dt;
  const double whole = std::round(ratio);
  detail::require(whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * ratio, "control_period", -1,
                  "a whole multiple of the plant step dt", control_period);
  return static_cast<int>(whole);
}

/// Runs the closed loop from (q0, dq0): the controller every `control_decimation` plant steps, its
/// torque held in between; F_E is sampled at the controller instants. Stops early, with
/// `diverged`, when the state is not finite or |qd| reaches `max_joint_speed`.
template <int N>
void simulate(Controller<N>& controller, Plant<N>& plant, const Path& path, const VectorN<N>& q0,
              const VectorN<N>& dq0, const SimulationSettings& settings, SimulationLog<N>& log) {
  detail::require(settings.control_decimation >= 1, "control_decimation", -1, "at least 1",
                  settings.control_decimation);
  detail::require(std::isfinite(settings.duration) && settings.duration >= 0.0, "duration", -1,
                  "finite and non-negative", settings.duration);
  const std::size_t steps = plant_step_count(settings.duration, plant.dt());
  const auto decimation = static_cast<std::size_t>(settings.control_decimation);
  const std::size_t samples = (steps + decimation - 1) / decimation;
  log.allocate(samples);
  log.diverged = false;
  VectorN<N> q = q0;
  VectorN<N> dq = dq0;
  VectorN<N> torque = VectorN<N>::Zero();
  std::size_t row = 0;
  std::size_t step = 0;
  for (; step < steps; ++step) {
    if (step % decimation == 0) {
      const double t = static_cast<double>(step) * plant.dt();
      const ContactForces<N>& contacts = plant.contacts(q, dq);
      const Vector2 measured_force = contacts.tcp_force;
      const Vector2 obstacle_force = contacts.obstacle_force;
      const TaskReference reference = path.reference(t);
      const ControlCommand<N>& command = controller.step(q, dq, reference, measured_force);
      torque = command.torque;
      const auto r = static_cast<Eigen::Index>(row);
      log.time(r) = t;
      log.q.row(r) = q.transpose();
      log.dq.row(r) = dq.transpose();
      log.torque.row(r) = torque.transpose();
      log.x.row(r) = plant.robot().tcp_position(q).transpose();
      log.x_desired.row(r) = reference.position.transpose();
      log.force.row(r) = measured_force.transpose();
      log.obstacle_force.row(r) = obstacle_force.transpose();
      log.null_space_error(r) = command.null_space_error.norm();
      log.manipulability(r) = command.manipulability;
      log.status(r) = static_cast<std::uint32_t>(command.status);
      ++row;
    }
    plant.step(q, dq, torque);
    if (!(q.allFinite() && dq.allFinite()) ||
        dq.cwiseAbs().maxCoeff() >= settings.max_joint_speed) {
      log.diverged = true;
      ++step;
      break;
    }
  }
  log.plant_steps = step;
  log.samples = row;
  if (row != samples) log.truncate(row);
}

/// Closed-loop metrics of design section 4, over the samples with t >= `start` (s). A diverged run's
/// metrics describe the samples before the divergence; with no sample in the window the error
/// metrics are NaN (nothing was measured), never zero.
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

template <int N>
Metrics compute_metrics(const SimulationLog<N>& log, const Path& path, double control_period,
                        double start = 0.2) {
  Metrics metrics;
  metrics.stable = !log.diverged && log.q.allFinite() && log.dq.allFinite() &&
                   log.torque.allFinite();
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
    const double force_error = path.force(1) - log.force(r, 1);
    const double bar = log.obstacle_force.row(r).norm();
    tangential_sq += tangential * tangential;
    force_sq += force_error * force_error;
    null_sq += log.null_space_error(r) * log.null_space_error(r);
    metrics.tangential_error_max_mm = std::max(metrics.tangential_error_max_mm, std::abs(tangential));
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
    metrics.obstacle_force_mean_contact_n = contact_force_sum / static_cast<double>(contact_samples);
  }
  metrics.contact_time_s = static_cast<double>(contact_samples) * control_period;
  metrics.wall_contact_lost_s = static_cast<double>(lost_samples) * control_period;
  return metrics;
}

/// Outcome of initial_pose().
template <int N>
struct InitialPose {
  VectorN<N> q = VectorN<N>::Zero();
  bool converged = false;
  int iterations = 0;
  double null_space_velocity_norm = 0.0;  ///< |phid| at the end (rad/s)
  double position_error = 0.0;            ///< |x(q) - target| at the end (m)
  const char* message = "";
};

/// The design's initial pose: from `seed`, alternate a Gauss-Newton IK correction onto `target`
/// with steps `q += gain phid(q)` until |phid| < tolerance (at most `max_iterations`), then polish
/// the IK. The arm starts at the optimum of the secondary cost. Reports failure, never throws.
template <int N>
InitialPose<N> initial_pose(Controller<N>& controller, const Vector2& target,
                            const VectorN<N>& seed, double gain = 0.02, double tolerance = 1e-7,
                            int max_iterations = 20000) {
  const PlanarRobot<N>& robot = controller.robot();
  InitialPose<N> result;
  result.q = seed;
  if (!target.allFinite() || !seed.allFinite()) {
    result.message = "the target and the seed must be finite";
    return result;
  }
  if (target.norm() >= robot.lengths().sum()) {
    result.message = "the target is out of reach (|target| >= sum of the link lengths)";
    return result;
  }
  auto ik_correction = [&robot, &target](VectorN<N>& q) {
    const Matrix2N<N> jac = robot.jacobian(q);
    const Matrix2 gram = jac * jac.transpose();
    const Vector2 error = target - robot.tcp_position(q);
    // Damped least squares: robust near singular seeds, Gauss-Newton away from them.
    const double damping = 1e-6 * (1.0 + gram.trace());
    const Vector2 solved = (gram + damping * Matrix2::Identity()).ldlt().solve(error);
    q.noalias() += jac.transpose() * solved;
  };
  int iteration = 0;
  double phid_norm = std::numeric_limits<double>::infinity();
  for (; iteration < max_iterations; ++iteration) {
    ik_correction(result.q);
    const VectorN<N> phid = controller.desired_null_space_velocity(result.q);
    phid_norm = phid.norm();
    if (!std::isfinite(phid_norm)) break;
    if (phid_norm < tolerance) break;
    result.q += gain * phid;
  }
  for (int polish = 0; polish < 100; ++polish) {
    ik_correction(result.q);
    if ((target - robot.tcp_position(result.q)).norm() < 1e-14) break;
  }
  result.iterations = iteration;
  result.null_space_velocity_norm = controller.desired_null_space_velocity(result.q).norm();
  result.position_error = (target - robot.tcp_position(result.q)).norm();
  if (!result.q.allFinite() || !std::isfinite(phid_norm)) {
    result.message = "the iteration produced a non-finite pose";
  } else if (!(phid_norm < tolerance)) {
    result.message = "the secondary-task optimisation did not converge within max_iterations";
  } else if (!(result.position_error < 1e-9)) {
    result.message = "the inverse kinematics did not converge onto the target";
  } else if (controller.desired_null_space_velocity(result.q).norm() >= 10.0 * tolerance) {
    result.message = "the IK polish moved the pose away from the optimum";
  } else {
    result.converged = true;
    result.message = "converged";
  }
  return result;
}

}  // namespace nsforce
