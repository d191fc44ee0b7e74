// nsforce: the closed loop: the controller at its period with zero-order hold, the plant at its
// step, logged at the controller instants.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

#include "nsforce/controller.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/trajectory.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Closed-loop settings: how long to run, the controller period (a whole multiple of the plant
/// step), the joint speed that counts as divergence, and where the metrics window starts.
struct SimulationSettings {
  double duration = 0.0;           ///< simulated time (s)
  double control_period = 1e-3;    ///< controller period (s)
  double max_joint_speed = 200.0;  ///< |dq_i| at which a run counts as diverged (rad/s)
  double metrics_start = 0.2;      ///< the metrics use the samples with t >= metrics_start (s)

  /// Throws std::invalid_argument naming the field (`<name>.duration`) and the value.
  void validate(const std::string& name = "settings") const {
    detail::require(detail::is_non_negative_finite(duration), detail::field_name(name, "duration"),
                    -1, "finite and non-negative", duration);
    detail::require(detail::is_positive_finite(control_period),
                    detail::field_name(name, "control_period"), -1, "positive and finite",
                    control_period);
    detail::require(detail::is_positive_finite(max_joint_speed),
                    detail::field_name(name, "max_joint_speed"), -1, "positive and finite",
                    max_joint_speed);
    detail::require(std::isfinite(metrics_start), detail::field_name(name, "metrics_start"), -1,
                    "finite", metrics_start);
  }

  /// The closed loops' one divergence rule: a state that is not finite, or a joint speed at
  /// max_joint_speed or above, stops a run (the planar and the spatial loop alike).
  template <typename Vector>
  bool diverged(const Vector& q, const Vector& dq) const noexcept {
    return !(q.allFinite() && dq.allFinite()) || dq.cwiseAbs().maxCoeff() >= max_joint_speed;
  }
};

/// Number of plant steps `floor(duration / dt + 1e-9)` (the 1e-9 absorbs the round-off of
/// `duration / dt` for a duration that is a whole number of steps: docs/method.md#defaults).
inline std::size_t plant_step_count(double duration, double dt) noexcept {
  return static_cast<std::size_t>(std::floor(duration / dt + 1e-9));
}

namespace detail {

/// control_decimation() naming the period `field` in its messages.
inline int control_decimation(double control_period, double dt, const std::string& field) {
  require(is_positive_finite(control_period), field, -1, "positive and finite", control_period);
  require(is_positive_finite(dt), "dt", -1, "positive and finite", dt);
  const double ratio = control_period / dt;
  const double whole = std::round(ratio);
  require(whole >= 1.0 && std::abs(ratio - whole) <= 1e-9 * ratio, field, -1,
          "a whole multiple of the plant step dt = " + format_number(dt), control_period);
  return static_cast<int>(whole);
}

}  // namespace detail

/// Plant steps per control period; throws std::invalid_argument unless the control period is a
/// whole multiple of the plant step to 1e-9 relative.
inline int control_decimation(double control_period, double dt) {
  return detail::control_decimation(control_period, dt, "control_period");
}

/// Validates what a run is given besides its controller and plant (`path` as "path", `settings`
/// as "settings") and returns its decimation, control_decimation(settings.control_period, dt).
/// simulate() calls it; so can a caller that wants the errors before it runs (the batch).
inline int checked_decimation(const Trajectory& path, const SimulationSettings& settings,
                              double dt) {
  path.validate("path");
  settings.validate("settings");
  return detail::control_decimation(settings.control_period, dt, "settings.control_period");
}

namespace detail {

/// The loop of simulate() on a plant of M joints for a controller of N: M = N, or, for N =
/// kRuntimeJoints, a fixed M equal to the run-time count. The state lives in the plant's vectors
/// and goes to the controller and the log converted (no allocation: the sizes are bounded).
template <int N, int M>
void closed_loop(Controller<N>& controller, Plant<M>& plant, const Trajectory& path,
                 const VectorN<N>& q0, const VectorN<N>& dq0, const SimulationSettings& settings,
                 std::size_t steps, std::size_t decimation, SimulationLog<N>& log) {
  VectorN<M> q = q0;
  VectorN<M> dq = dq0;
  VectorN<M> torque = VectorN<M>::Zero(controller.joint_count());
  std::size_t row = 0;
  std::size_t step = 0;
  for (; step < steps; ++step) {
    if (step % decimation == 0) {
      const double t = static_cast<double>(step) * plant.dt();
      const ContactForces<M>& contacts = plant.contacts(q, dq);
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
    if (settings.diverged(q, dq)) {
      log.diverged = true;
      ++step;
      break;
    }
  }
  log.plant_steps = step;
  log.samples = row;
  if (row != static_cast<std::size_t>(log.time.size())) log.truncate(row);
}

/// The joint counts for which simulate() of a kRuntimeJoints controller runs its plant as fixed-
/// size code: the paper's arm. The RK4 plant steps are most of a run's time, and twice as fast
/// with their loop bounds known; each count costs about 9 s of compile time of the Python
/// extension (docs/developing.md#the-runtime-joint-count).
using FixedPlantJoints = std::integer_sequence<int, 4>;

/// closed_loop() on a copy of `plant` compiled for M joints (the same model, environment and
/// step), when the run-time count is M; false (nothing done) otherwise.
template <int M>
bool closed_loop_on_fixed_plant(Controller<kRuntimeJoints>& controller,
                                const Plant<kRuntimeJoints>& plant, const Trajectory& path,
                                const VectorN<kRuntimeJoints>& q0,
                                const VectorN<kRuntimeJoints>& dq0,
                                const SimulationSettings& settings, std::size_t steps,
                                std::size_t decimation, SimulationLog<kRuntimeJoints>& log) {
  const PlanarRobot<kRuntimeJoints>& robot = plant.robot();
  if (robot.joint_count() != M) return false;
  PlanarRobot<M> fixed_robot(robot.lengths(), robot.masses(), robot.com_distances(),
                             robot.inertias(), robot.gravity());
  if (robot.has_rotor_inertia()) {
    fixed_robot = fixed_robot.with_rotor_inertia(MatrixNN<M>(robot.rotor_inertia()));
  }
  Plant<M> fixed(fixed_robot, plant.environment(), plant.dt());
  closed_loop(controller, fixed, path, q0, dq0, settings, steps, decimation, log);
  return true;
}

template <int... Counts>
bool closed_loop_on_any_fixed_plant(std::integer_sequence<int, Counts...> /*counts*/,
                                    Controller<kRuntimeJoints>& controller,
                                    const Plant<kRuntimeJoints>& plant, const Trajectory& path,
                                    const VectorN<kRuntimeJoints>& q0,
                                    const VectorN<kRuntimeJoints>& dq0,
                                    const SimulationSettings& settings, std::size_t steps,
                                    std::size_t decimation, SimulationLog<kRuntimeJoints>& log) {
  return (closed_loop_on_fixed_plant<Counts>(controller, plant, path, q0, dq0, settings, steps,
                                             decimation, log) ||
          ...);
}

}  // namespace detail

/// Runs the closed loop from (q0, dq0): the controller every control_decimation(
/// settings.control_period, plant.dt()) plant steps, its torque held in between; F_E is sampled at
/// the controller instants. Stops early, with `diverged`, when the state is not finite or |dq|
/// reaches `settings.max_joint_speed`. Throws std::invalid_argument for an invalid path or
/// settings (checked_decimation()), or (kRuntimeJoints) a plant, q0 or dq0 whose joint count is
/// not the controller's; runs on `controller` and `plant` as they are (not reset). For
/// kRuntimeJoints and a joint count of detail::FixedPlantJoints (the paper's 4), the plant steps
/// run on a fixed-size copy of `plant` (the same model and the same bits), the controller as it
/// is.
template <int N>
void simulate(Controller<N>& controller, Plant<N>& plant, const Trajectory& path,
              const VectorN<N>& q0, const VectorN<N>& dq0, const SimulationSettings& settings,
              SimulationLog<N>& log) {
  const std::size_t steps = plant_step_count(settings.duration, plant.dt());
  const auto decimation = static_cast<std::size_t>(checked_decimation(path, settings, plant.dt()));
  const int joints = controller.joint_count();
  detail::require(plant.robot().joint_count() == joints, "plant", -1,
                  "a model of as many joints as the controller's (" + std::to_string(joints) + ")",
                  plant.robot().joint_count());
  detail::require_joint_entries(q0, joints, "q0");
  detail::require_joint_entries(dq0, joints, "dq0");
  const std::size_t samples = (steps + decimation - 1) / decimation;
  log.allocate(samples, joints);
  log.diverged = false;
  if constexpr (N == kRuntimeJoints) {
    if (detail::closed_loop_on_any_fixed_plant(detail::FixedPlantJoints{}, controller, plant, path,
                                               q0, dq0, settings, steps, decimation, log)) {
      return;
    }
  }
  detail::closed_loop(controller, plant, path, q0, dq0, settings, steps, decimation, log);
}

}  // namespace nsforce
