// The intended embedding of the nsforce controller in a fixed-rate real-time loop.
//
// Everything that allocates or may throw happens before the loop: the model, the controller, the
// (here simulated) robot. Inside the loop: read the state, one noexcept controller step, check the
// status, write the torque, sleep until the next period on a monotonic clock. On a real robot,
// replace the Plant by the drive interface and run the process with a real-time scheduling policy.
//
// Usage: realtime_loop [cycles] [period_us]     (defaults: 1000 cycles at 1000 us)
//
// It ends with one summary line, e.g.
//   realtime_loop: 1000 cycles, status checked 1000 times: 1000 ok, 0 near_singular,
//   0 saturated, 0 invalid_input, 0 factorization_failed; 0 deadlines missed; TCP (...) m
// and exits with 1 if any cycle commanded the safe torque (invalid input or failed factorisation).
#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>

#include "loop_support.hpp"
#include "nsforce/nsforce.hpp"

int main(int argc, char** argv) {
  const long cycles = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 1000;
  const long period_us = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 1000;
  if (cycles <= 0 || period_us <= 0) {
    std::fprintf(stderr, "usage: realtime_loop [cycles > 0] [period_us > 0]\n");
    return 2;
  }

  // Lock current and future pages so the loop never page-faults. Failure is reported, not fatal
  // (unprivileged users usually lack CAP_IPC_LOCK / RLIMIT_MEMLOCK).
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    std::fprintf(stderr, "realtime_loop: mlockall failed (%s); continuing without locked memory\n",
                 std::strerror(errno));
  }

  // ---- Set-up: may allocate and throw. ----
  using Robot = nsforce::PlanarRobot<4>;
  const Robot robot = Robot::paper();
  nsforce::ControllerOptions<4> options;
  options.control_period = static_cast<double>(period_us) * 1e-6;
  options.safe_mode = nsforce::SafeMode::damping;
  options.torque_limit = nsforce::VectorN<4>::Constant(50.0);      // N m
  options.torque_rate_limit = nsforce::VectorN<4>::Constant(2e4);  // N m / s
  nsforce::Controller<4> controller(robot, nsforce::ControllerGains{}, nsforce::SecondaryTask{},
                                    options);
  const nsforce::Wall wall{};
  nsforce::Environment environment(true, wall, {nsforce::Obstacle{}});
  const double plant_dt = nsforce::kDefaultPlantStep;
  const int substeps = static_cast<int>(options.control_period / plant_dt + 0.5);
  nsforce::Plant<4> plant(robot, environment, plant_dt);  // stands in for the real robot
  const nsforce::TaskPath path{};
  nsforce::VectorN<4> seed;
  seed << 1.2, 0.9, -0.6, -0.9;
  const nsforce::Vector2 start(path.x_start, wall.y + path.force(1) / wall.stiffness);
  const nsforce::InitialPose<4> pose =
      nsforce::initial_pose(robot, nsforce::SecondaryTask{}, start, seed);
  if (!pose.converged) {
    std::fprintf(stderr, "realtime_loop: initial pose: %s\n", pose.message);
    return 1;
  }
  nsforce::VectorN<4> q = pose.q;
  nsforce::VectorN<4> dq = nsforce::VectorN<4>::Zero();
  controller.reset();

  // ---- The loop: no allocation, no exception, no lock, no I/O. ----
  example::StatusCounts statuses;
  long missed_deadlines = 0;
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  for (long k = 0; k < cycles; ++k) {
    const double t = static_cast<double>(k) * options.control_period;
    const nsforce::Vector2 measured_force = plant.contacts(q, dq).tcp_force;  // sensor read
    const nsforce::ControlCommand<4>& command =
        controller.step(q, dq, path.reference(t), measured_force);
    // Check the status every cycle: INVALID_INPUT or FACTORIZATION_FAILED mean the safe torque
    // was commanded (a real application would raise an alarm or stop); NEAR_SINGULAR and SATURATED
    // are warnings.
    statuses.count(command.status);
    for (int s = 0; s < substeps; ++s) plant.step(q, dq, command.torque);  // drive write
    next = example::add_nanoseconds(next, period_us * 1000L);
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (example::later(now, next)) ++missed_deadlines;  // this cycle overran its period
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }

  // ---- After the loop: report (I/O is allowed again). ----
  const nsforce::Vector2 tcp = robot.tcp_position(q);
  std::printf(
      "realtime_loop: %ld cycles, status checked %ld times: %ld ok, %ld near_singular, "
      "%ld saturated, %ld invalid_input, %ld factorization_failed; %ld deadlines missed; "
      "TCP (%.4f, %.4f) m\n",
      cycles, statuses.checked, statuses.ok, statuses.near_singular, statuses.saturated,
      statuses.invalid_input, statuses.factorization_failed, missed_deadlines, tcp(0), tcp(1));
  return statuses.failures() == 0 && q.allFinite() ? 0 : 1;
}
