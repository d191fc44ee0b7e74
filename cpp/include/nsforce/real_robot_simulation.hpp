// nsforce: the closed loop on a real robot's imperfections: drives (elastic belts, gear friction,
// torque limits), the controller's friction compensator, noisy quantised force sensors with the
// controller's low-pass filter, and whole control periods of delay (docs/real_robot.md).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nsforce/controller.hpp"
#include "nsforce/drive_plant.hpp"
#include "nsforce/force_sensor.hpp"
#include "nsforce/low_pass_filter.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/trajectory.hpp"

namespace nsforce {

/// The largest delay of simulate_real_robot() (control periods).
inline constexpr int kMaxControlDelay = 100;

/// The effects of a real robot, each optional (absent: off). With none and no delay, the loop is
/// simulate()'s, to the bit.
template <int N>
struct RealRobotEffects {
  std::optional<DriveParameters<N>> drive;            ///< motors and belts
  std::optional<FrictionParameters<N>> friction;      ///< gear friction (needs the drive)
  std::optional<FrictionCompensator<N>> compensator;  ///< the controller's (needs the drive)
  std::optional<ForceSensorSettings> sensor;          ///< noise of both force sensors
  std::optional<LowPassFilterSettings> filter;        ///< the controller's filter of both readings
  int control_delay = 0;  ///< whole control periods from measurement to applied torque

  /// Throws std::invalid_argument naming the field (`drive.gear_ratio[0]`, `sensor.cutoff_hz`,
  /// `rates.control_delay`).
  void validate(int joints, double control_period) const {
    if (drive) drive->validate(joints, "drive");
    if (friction) {
      friction->validate(joints, "friction");
      if (!drive) {
        throw std::invalid_argument(
            "friction acts on the motors: it needs a drive (a rigid one: drive.stiffness = inf)");
      }
    }
    if (compensator) {
      compensator->validate(joints, "compensator");
      if (!drive) {
        throw std::invalid_argument(
            "compensator reads the motors: it needs a drive (a rigid one: drive.stiffness = inf)");
      }
    }
    if (sensor) sensor->validate("sensor");
    if (filter) filter->validate(1.0 / control_period, "sensor");
    detail::require(
        control_delay >= 0 && control_delay <= kMaxControlDelay, "rates.control_delay", -1,
        "a whole number of control periods from 0 to " + std::to_string(kMaxControlDelay),
        control_delay);
  }
};

/// The log of simulate_real_robot(): simulate()'s (true link angles, true forces) and what the
/// controller and the sensors saw.
template <int N>
struct RealRobotLog {
  using RowsN = typename SimulationLog<N>::RowsN;
  using Rows2 = typename SimulationLog<N>::Rows2;
  SimulationLog<N> base;          ///< the true state and forces, the commanded joint torques
  Rows2 measured_force;           ///< the TCP force the controller used (filtered reading) (N)
  Rows2 measured_obstacle_force;  ///< the bar sensor's filtered reading (N)
  RowsN motor_torque;             ///< tau_m applied at the sample (N m, motor side)
  RowsN measured_q;               ///< q the controller used (rad)

  void allocate(std::size_t rows, int joints) {
    base.allocate(rows, joints);
    const auto k = static_cast<Eigen::Index>(rows);
    measured_force.setZero(k, 2);
    measured_obstacle_force.setZero(k, 2);
    motor_torque.setZero(k, joints);
    measured_q.setZero(k, joints);
  }
  void truncate(std::size_t rows) {
    base.truncate(rows);
    const auto k = static_cast<Eigen::Index>(rows);
    measured_force.conservativeResize(k, 2);
    measured_obstacle_force.conservativeResize(k, 2);
    motor_torque.conservativeResize(k, motor_torque.cols());
    measured_q.conservativeResize(k, measured_q.cols());
  }
};

namespace detail {

/// The loop's view of a rigid plant: the applied command is the joint torque.
template <int N>
struct RigidLoopPlant {
  using Vector = VectorN<N>;
  Plant<N>& plant;
  Vector q, dq;
  const Vector& link_q() const noexcept { return q; }
  const Vector& link_dq() const noexcept { return dq; }
  void measure(Vector& q_out, Vector& dq_out) const noexcept {
    q_out = q;
    dq_out = dq;
  }
  const ContactForces<N>& contacts() noexcept { return plant.contacts(q, dq); }
  /// The applied command of a joint torque; false when nothing limited it.
  bool command(const Vector& joint_torque, Vector& applied) const noexcept {
    applied = joint_torque;
    return false;
  }
  void holding_command(Vector& applied) noexcept { applied = plant.holding_torque(q); }
  void step(const Vector& applied) noexcept { plant.step(q, dq, applied); }
  const PlanarRobot<N>& robot() const noexcept { return plant.robot(); }
  double dt() const noexcept { return plant.dt(); }
};

/// The loop's view of a drive: the applied command is the motor torque
/// `sat(T^-T tau / r + fhat(thetadot_m), torque_limit)`.
template <int N>
struct DriveLoopPlant {
  using Vector = VectorN<N>;
  DrivePlant<Plant<N>>& plant;
  const std::optional<FrictionCompensator<N>>& compensator;
  DriveState<N> state;
  Vector scratch;
  const Vector& link_q() const noexcept { return state.q; }
  const Vector& link_dq() const noexcept { return state.dq; }
  void measure(Vector& q_out, Vector& dq_out) const noexcept {
    plant.measure(state, q_out, dq_out);
  }
  const ContactForces<N>& contacts() noexcept { return plant.contacts(state); }
  bool command(const Vector& joint_torque, Vector& applied) noexcept {
    plant.motor_torque_of(joint_torque, applied);
    if (compensator) {
      compensator->torque(state.motor_velocity, scratch);
      applied += scratch;
    }
    const Vector& limit = plant.drive().torque_limit;
    bool limited = false;
    for (Eigen::Index i = 0; i < applied.size(); ++i) {
      const double clipped = std::clamp(applied(i), -limit(i), limit(i));
      limited = limited || clipped != applied(i);
      applied(i) = clipped;
    }
    return limited;
  }
  void holding_command(Vector& applied) noexcept { plant.holding_motor_torque(state.q, applied); }
  void step(const Vector& applied) noexcept { plant.step(state, applied); }
  const PlanarRobot<N>& robot() const noexcept { return plant.plant().robot(); }
  double dt() const noexcept { return plant.dt(); }
};

/// The loop of simulate_real_robot() on either view of the plant. The order of operations with no
/// effect is closed_loop()'s, so that its bits are simulate()'s.
template <int N, typename LoopPlant>
void real_robot_loop(Controller<N>& controller, LoopPlant& plant,
                     const RealRobotEffects<N>& effects, const Trajectory& path,
                     const SimulationSettings& settings, std::size_t steps, std::size_t decimation,
                     RealRobotLog<N>& log) {
  using Vector = VectorN<N>;
  const int n = controller.joint_count();
  const auto delay = static_cast<std::size_t>(effects.control_delay);
  // The delay line: the command computed at instant k is applied from instant k + delay. Before
  // t = 0 the robot held its pose (the experiment starts at rest on the wall).
  std::vector<Vector> line(delay + 1, Vector::Zero(n));
  Vector applied = Vector::Zero(n);
  if (delay > 0) {
    plant.holding_command(applied);
    std::fill(line.begin(), line.end(), applied);
  }
  std::optional<SimulatedForceSensor<2>> tcp_sensor;
  std::optional<SimulatedForceSensor<2>> bar_sensor;
  if (effects.sensor) {
    tcp_sensor.emplace(*effects.sensor, 0);
    bar_sensor.emplace(*effects.sensor, 1);
  }
  std::optional<LowPassFilter<2>> tcp_filter;
  std::optional<LowPassFilter<2>> bar_filter;
  if (effects.filter) {
    const ContactForces<N>& start = plant.contacts();
    tcp_filter.emplace(*effects.filter, settings.control_period);
    bar_filter.emplace(*effects.filter, settings.control_period);
    tcp_filter->reset(start.tcp_force);
    bar_filter->reset(start.obstacle_force);
  }
  Vector q_measured = Vector::Zero(n);
  Vector dq_measured = Vector::Zero(n);
  SimulationLog<N>& base = log.base;
  std::size_t row = 0;
  std::size_t step = 0;
  for (; step < steps; ++step) {
    if (step % decimation == 0) {
      const double t = static_cast<double>(step) * plant.dt();
      const ContactForces<N>& contacts = plant.contacts();
      const Vector2 true_force = contacts.tcp_force;
      const Vector2 obstacle_force = contacts.obstacle_force;
      Vector2 measured_force = tcp_sensor ? tcp_sensor->measure(true_force) : true_force;
      Vector2 measured_obstacle = bar_sensor ? bar_sensor->measure(obstacle_force) : obstacle_force;
      if (tcp_filter) {
        tcp_filter->update(measured_force);
        bar_filter->update(measured_obstacle);
        measured_force = tcp_filter->output();
        measured_obstacle = bar_filter->output();
      }
      plant.measure(q_measured, dq_measured);
      const TaskReference reference = path.reference(t);
      const ControlCommand<N>& command =
          controller.step(q_measured, dq_measured, reference, measured_force);
      Vector& slot = line[row % line.size()];
      const bool limited = plant.command(command.torque, slot);
      applied = line[(row + 1) % line.size()];
      if (delay == 0) applied = slot;
      const auto r = static_cast<Eigen::Index>(row);
      base.time(r) = t;
      base.q.row(r) = plant.link_q().transpose();
      base.dq.row(r) = plant.link_dq().transpose();
      base.torque.row(r) = command.torque.transpose();
      base.x.row(r) = plant.robot().tcp_position(plant.link_q()).transpose();
      base.x_desired.row(r) = reference.position.transpose();
      base.force.row(r) = true_force.transpose();
      base.obstacle_force.row(r) = obstacle_force.transpose();
      base.null_space_error(r) = command.null_space_error.norm();
      base.manipulability(r) = command.manipulability;
      Status status = command.status;
      if (limited) status |= Status::saturated;
      base.status(r) = static_cast<std::uint32_t>(status);
      log.measured_force.row(r) = measured_force.transpose();
      log.measured_obstacle_force.row(r) = measured_obstacle.transpose();
      log.motor_torque.row(r) = applied.transpose();
      log.measured_q.row(r) = q_measured.transpose();
      ++row;
    }
    plant.step(applied);
    if (settings.diverged(plant.link_q(), plant.link_dq())) {
      base.diverged = true;
      ++step;
      break;
    }
  }
  base.plant_steps = step;
  base.samples = row;
  if (row != static_cast<std::size_t>(base.time.size())) log.truncate(row);
}

}  // namespace detail

/// Runs the closed loop of simulate() on a real robot's imperfections (RealRobotEffects), from
/// rest at q0 (a drive starts with its belts holding the arm there; the filters at the forces
/// there; a delay line at the torque that holds the pose). The controller sees the encoders
/// (DriveParameters::measure) and the filtered sensor reading; the log holds the true state and
/// forces (`log.base`, for compute_metrics()) and what the controller saw. Throws
/// std::invalid_argument for invalid effects, path or settings (naming the field).
template <int N>
void simulate_real_robot(Controller<N>& controller, const Plant<N>& plant,
                         const RealRobotEffects<N>& effects, const Trajectory& path,
                         const VectorN<N>& q0, const SimulationSettings& settings,
                         RealRobotLog<N>& log) {
  const std::size_t steps = plant_step_count(settings.duration, plant.dt());
  const auto decimation = static_cast<std::size_t>(checked_decimation(path, settings, plant.dt()));
  const int joints = controller.joint_count();
  detail::require(plant.robot().joint_count() == joints, "plant", -1,
                  "a model of as many joints as the controller's (" + std::to_string(joints) + ")",
                  plant.robot().joint_count());
  detail::require_joint_entries(q0, joints, "q0");
  effects.validate(joints, settings.control_period);
  log.allocate((steps + decimation - 1) / decimation, joints);
  log.base.diverged = false;
  Plant<N> rigid = plant;
  if (!effects.drive) {
    detail::RigidLoopPlant<N> loop{rigid, q0, VectorN<N>::Zero(joints)};
    detail::real_robot_loop(controller, loop, effects, path, settings, steps, decimation, log);
    return;
  }
  DrivePlant<Plant<N>> drive(rigid, *effects.drive, effects.friction);
  detail::DriveLoopPlant<N> loop{drive, effects.compensator, drive.rest_state(q0),
                                 VectorN<N>::Zero(joints)};
  detail::real_robot_loop(controller, loop, effects, path, settings, steps, decimation, log);
}

}  // namespace nsforce
