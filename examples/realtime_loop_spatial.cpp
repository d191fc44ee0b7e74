// The intended embedding of the general controller on a 7-joint arm with the 6-D pose task, fed
// each cycle with model terms the user's own robot library computes.
//
// A real robot's library (the vendor's, Pinocchio, ...) gives H, C, g, J and Jdot every cycle;
// here nsforce's SpatialRobot<7>::panda() stands in for it, and the same model integrated with
// RK4 stands in for the arm. What the controller needs from a model, and what it does when a term
// is missing: docs/spatial.md#the-model-terms-the-controller-needs.
//
// Everything that allocates or may throw happens before the loop. Inside the loop: read the
// state, fill the TaskModel from the library's terms, one noexcept controller step, check the
// status, write the torque, sleep until the next period on a monotonic clock.
//
// Usage: realtime_loop_spatial [cycles] [period_us]     (defaults: 1000 cycles at 1000 us)
//
// The reference moves the TCP 3 cm along x and 2 cm up with a smooth (cosine) time law over the
// first 0.5 s, holding the orientation of the ready pose; no contact. It ends with one line, e.g.
//   realtime_loop_spatial: 1000 cycles, status checked 1000 times: 1000 ok, 0 near_singular,
//   0 saturated, 0 invalid_input, 0 factorization_failed; 0 deadlines missed; largest position
//   error 0.00123 mm, largest orientation error 0.00456 mrad
// (the largest over the cycles, measured before each step) and exits with 1 if any cycle
// commanded the safe torque.
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "loop_support.hpp"
#include "nsforce/nsforce.hpp"

namespace {

constexpr int kJoints = 7;
constexpr int kTask = 6;
using Vector = nsforce::VectorN<kJoints>;

/// The simulated arm: one RK4 step of `dt` (s) of the rigid model under the torque `tau` (N m).
void integrate(const nsforce::SpatialRobot<kJoints>& arm, double dt, const Vector& tau, Vector& q,
               Vector& dq) {
  const Vector a1 = arm.forward_dynamics(q, dq, tau);
  const Vector v2 = dq + 0.5 * dt * a1;
  const Vector a2 = arm.forward_dynamics(q + 0.5 * dt * dq, v2, tau);
  const Vector v3 = dq + 0.5 * dt * a2;
  const Vector a3 = arm.forward_dynamics(q + 0.5 * dt * v2, v3, tau);
  const Vector v4 = dq + dt * a3;
  const Vector a4 = arm.forward_dynamics(q + dt * v3, v4, tau);
  q += dt / 6.0 * (dq + 2.0 * v2 + 2.0 * v3 + v4);
  dq += dt / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
}

/// The reference at t (s): the start position plus `offset` (m) scaled by the cosine time law
/// s(t) = (1 - cos(pi t / T)) / 2 over T = 0.5 s, its velocity and acceleration; the orientation
/// held.
nsforce::TaskReferenceOf<kTask> reference_at(double t, const Eigen::Vector3d& start,
                                             const Eigen::Vector3d& offset,
                                             const Eigen::Matrix3d& orientation) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kMoveTime = 0.5;  // s
  const double phase = std::min(t, kMoveTime) * kPi / kMoveTime;
  const bool moving = t < kMoveTime;
  nsforce::TaskReferenceOf<kTask> reference;
  reference.position = start + 0.5 * (1.0 - std::cos(phase)) * offset;
  const double rate = moving ? 0.5 * std::sin(phase) * kPi / kMoveTime : 0.0;  // ds/dt (1/s)
  const double curvature =
      moving ? 0.5 * std::cos(phase) * (kPi / kMoveTime) * (kPi / kMoveTime) : 0.0;  // 1/s^2
  reference.velocity.head<3>() = rate * offset;
  reference.acceleration.head<3>() = curvature * offset;
  reference.orientation = orientation;
  return reference;
}

}  // namespace

int main(int argc, char** argv) {
  const long cycles = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 1000;
  const long period_us = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 1000;
  if (cycles <= 0 || period_us <= 0) {
    std::fprintf(stderr, "usage: realtime_loop_spatial [cycles > 0] [period_us > 0]\n");
    return 2;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    std::fprintf(stderr,
                 "realtime_loop_spatial: mlockall failed (%s); continuing without locked memory\n",
                 std::strerror(errno));
  }

  // ---- Set-up: may allocate and throw. ----
  // The robot's own library (here nsforce's model of the Panda) and its workspace.
  const nsforce::SpatialRobot<kJoints> library = nsforce::SpatialRobot<kJoints>::panda();
  nsforce::SpatialRobotData<kJoints> terms;
  // The controller: the pose task's thresholds, a damping safe torque, torque and rate limits.
  nsforce::ControllerOptions<kJoints> options = nsforce::pose_task_options<kJoints>();
  options.control_period = static_cast<double>(period_us) * 1e-6;
  options.safe_mode = nsforce::SafeMode::damping;
  options.torque_limit = library.torque_limits();     // N m
  options.torque_rate_limit = Vector::Constant(5e3);  // N m / s
  nsforce::TaskController<kJoints, kTask> controller(kJoints, nsforce::ControllerGainsOf<kTask>{},
                                                     nsforce::SecondaryTaskOf<kTask>{}, options);
  nsforce::TaskModel<kJoints, kTask> model;  // filled every cycle
  // The secondary task needs dJ/dq and their rates: fill_task_model() derives them from J and
  // Jdot of a revolute chain; a library that gives them can fill the TaskModel's fields instead.
  const bool derivatives = controller.secondary().active();
  // The arm, at rest in the Panda's ready pose.
  Vector q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  Vector dq = Vector::Zero();
  const Eigen::Vector3d start = library.tcp_position(q);
  const Eigen::Matrix3d orientation = library.tcp_rotation(q);
  const Eigen::Vector3d offset(0.03, 0.0, 0.02);  // m
  const double plant_dt = 1e-4;                   // s: the simulated arm's step
  const int substeps = static_cast<int>(options.control_period / plant_dt + 0.5);
  const nsforce::VectorM<kTask> measured_wrench = nsforce::VectorM<kTask>::Zero();  // free space
  // Bumpless start: the arm was holding itself against gravity before the loop took over.
  controller.reset(library.gravity_torque(q));

  // ---- The loop: no allocation, no exception, no lock, no I/O. ----
  example::StatusCounts statuses;
  long missed_deadlines = 0;
  nsforce::TaskReferenceOf<kTask> reference;
  double largest_position_error = 0.0;     // m, over every cycle
  double largest_orientation_error = 0.0;  // rad
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (long k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * options.control_period;
    library.compute(q, dq, terms);                        // the library's H, C, g, J, Jdot
    nsforce::fill_task_model(terms, model, derivatives);  // into the controller's struct
    reference = reference_at(t, start, offset, orientation);
    largest_position_error =
        std::max(largest_position_error, (reference.position - terms.tcp_position).norm());
    largest_orientation_error =
        std::max(largest_orientation_error,
                 nsforce::orientation_error(reference.orientation, terms.tcp_rotation).norm());
    const nsforce::ControlCommand<kJoints, kTask>& command =
        controller.step(q, dq, model, reference, measured_wrench);
    // Check the status every cycle: INVALID_INPUT or FACTORIZATION_FAILED mean the safe torque
    // was commanded; NEAR_SINGULAR and SATURATED are warnings.
    statuses.count(command.status);
    for (int s = 0; s < substeps; ++s) integrate(library, plant_dt, command.torque, q, dq);
    next = example::add_nanoseconds(next, period_us * 1000L);
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (example::later(now, next)) ++missed_deadlines;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }

  // ---- After the loop: report (I/O is allowed again). ----
  std::printf(
      "realtime_loop_spatial: %ld cycles, status checked %ld times: %ld ok, %ld near_singular, "
      "%ld saturated, %ld invalid_input, %ld factorization_failed; %ld deadlines missed; "
      "largest position error %.3g mm, largest orientation error %.3g mrad\n",
      cycles, statuses.checked, statuses.ok, statuses.near_singular, statuses.saturated,
      statuses.invalid_input, statuses.factorization_failed, missed_deadlines,
      1e3 * largest_position_error, 1e3 * largest_orientation_error);
  return statuses.failures() == 0 && q.allFinite() ? 0 : 1;
}
