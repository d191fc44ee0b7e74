// The output limiter (README "Real-time use (C++)": SATURATED, bumpless reset), as a stateful
// property test: seeded random closed-loop sequences with 10 cm jumps of the target, NaN / Inf /
// out-of-range spikes in the inputs and stretched (singular) poses, torque and rate limits on.
// After every step:
//   |tau_i| <= tau_max_i,   |tau_i - tau_prev_i| <= rate_i dt (+ round-off),   tau finite,
// the output is the limiter applied to what the same controller without limits commands (for an
// invalid input: the safe torque, approached through the limiter), Status::saturated is set exactly
// when the limiter changed the torque, and the first command after reset(applied) is within
// rate_i dt of the applied torque (beyond the magnitude limit, the limit wins).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"
#include "realtime_support.hpp"

namespace {

using namespace nsforce_realtime;  // NOLINT(google-build-using-namespace): the fixtures of this
                                   // file
using nsforce::has;

constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 1e-3;  // s, control_period (the default)

/// Per-joint limits, all different, so that a mixed-up index shows.
const Vector kTorqueLimit = vector_of(30.0, 20.0, 10.0, 5.0);  // N m
const Vector kRateLimit = vector_of(3e3, 2e3, 1e3, 5e2);       // N m / s: 3, 2, 1, 0.5 N m a cycle

/// Round-off allowance of the rate check, relative to |tau_prev_i| + rate_i dt. The limiter forms
/// the bounds tau_prev_i +- rate_i dt in floating point (one rounding, at most half an ulp, i.e.
/// eps / 2 relative to that sum) and the check's own difference tau_i - tau_prev_i rounds once
/// more: at most eps of the sum in all. 8 eps (1.8e-15) leaves a factor of 8 and is still 14
/// orders of magnitude below a step of the limiter: no real violation can hide in it.
constexpr double kRoundOff = 8.0 * std::numeric_limits<double>::epsilon();

Options limited_options(SafeMode mode) {
  Options options;
  options.control_period = kPeriod;
  options.torque_limit = kTorqueLimit;
  options.torque_rate_limit = kRateLimit;
  options.safe_mode = mode;
  options.hold_cycles = 5;
  options.safe_damping = 2.0;
  return options;
}

/// The same controller with the limits off: its torque is what the limited one must limit.
Options unlimited_options(SafeMode mode) {
  Options options = limited_options(mode);
  options.torque_limit = Vector::Constant(std::numeric_limits<double>::infinity());
  options.torque_rate_limit = Vector::Constant(std::numeric_limits<double>::infinity());
  return options;
}

/// The limiter as README states it: the rate bound around the previous output, then the
/// magnitude bound (which therefore always holds).
Vector limited(const Vector& wanted, const Vector& previous) {
  Vector out;
  for (int i = 0; i < kJoints; ++i) {
    const double step = kRateLimit(i) * kPeriod;
    const double rate_limited =
        std::min(std::max(wanted(i), previous(i) - step), previous(i) + step);
    out(i) = std::min(std::max(rate_limited, -kTorqueLimit(i)), kTorqueLimit(i));
  }
  return out;
}

/// nominal_inputs() with the reference 5 cm away: a torque of several N m in every joint, so that
/// the rate limit acts for several cycles.
Inputs demanding_inputs() {
  Inputs in = nominal_inputs();
  in.reference.position += Vector2(0.05, -0.03);
  return in;
}

/// Records property violations of one sequence; the first few are kept as text.
class Violations {
 public:
  void add(int step, const std::string& what) {
    ++count_;
    if (messages_.size() < 5) messages_ += "step " + std::to_string(step) + ": " + what + "\n";
  }
  int count() const { return count_; }
  const std::string& first() const { return messages_; }

 private:
  int count_ = 0;
  std::string messages_;
};

std::string text(const Vector& v) { return bits_text(v); }

/// How often each situation occurred in a sequence (the test checks that each one did).
struct Coverage {
  int steps = 0;
  int invalid = 0;
  int saturated = 0;
  int rate_active = 0;       // a joint moved by exactly its rate step
  int magnitude_active = 0;  // a joint sat at its torque limit
  int near_singular = 0;
  int regularised = 0;
  int jumps = 0;
  int stretched_episodes = 0;
  int resets = 0;
  int approach_steps = 0;  // invalid cycles where the safe torque was still out of one step
};

/// Checks every property of one step. `previous` is the output before it (or the applied torque
/// after a reset), `unlimited` the unlimited controller's torque at the same input.
void check_step(int step_index, const Command& command, const Vector& previous,
                const Command& unlimited, Violations& violations, Coverage& coverage) {
  const Vector& tau = command.torque;
  if (!tau.allFinite()) violations.add(step_index, "torque not finite: " + text(tau));
  bool differs_from_unlimited = false;
  for (int i = 0; i < kJoints; ++i) {
    const double step = kRateLimit(i) * kPeriod;
    const double allowance = kRoundOff * (std::abs(previous(i)) + step);
    if (!(std::abs(tau(i)) <= kTorqueLimit(i))) {
      violations.add(step_index, "|tau_" + std::to_string(i) + "| > limit: " + text(tau));
    }
    const double change = std::abs(tau(i) - previous(i));
    if (!(change <= step + allowance)) {
      violations.add(step_index, "rate of joint " + std::to_string(i) + ": |" + text(tau) + " - " +
                                     text(previous) + "| > " + std::to_string(step));
    }
    if (std::abs(change - step) <= allowance) ++coverage.rate_active;
    if (std::abs(tau(i)) == kTorqueLimit(i)) ++coverage.magnitude_active;
    if (tau(i) != unlimited.torque(i)) differs_from_unlimited = true;
  }
  // The output is the limiter applied to the unlimited torque (for invalid input: the safe torque).
  const Vector expected = limited(unlimited.torque, previous);
  for (int i = 0; i < kJoints; ++i) {
    const double allowance = kRoundOff * (std::abs(previous(i)) + kRateLimit(i) * kPeriod);
    if (!(std::abs(tau(i) - expected(i)) <= allowance)) {
      violations.add(step_index, "not the limited unlimited torque: " + text(tau) + " != limit(" +
                                     text(unlimited.torque) + ")");
      break;
    }
  }
  // The same status bits, apart from saturated, which is set exactly when the limiter acted.
  const Status without_saturation = static_cast<Status>(
      static_cast<std::uint32_t>(command.status) & ~static_cast<std::uint32_t>(Status::saturated));
  if (without_saturation != unlimited.status || has(unlimited.status, Status::saturated)) {
    violations.add(step_index, "status " + std::to_string(static_cast<int>(command.status)) +
                                   " vs unlimited " +
                                   std::to_string(static_cast<int>(unlimited.status)));
  }
  if (has(command.status, Status::saturated) != differs_from_unlimited) {
    violations.add(step_index, "saturated flag does not match the limiter's action");
  }
  // An invalid step approaches the safe torque through the limiter: never away from it.
  if (has(command.status, Status::invalid_input)) {
    bool still_approaching = false;
    for (int i = 0; i < kJoints; ++i) {
      const double safe = unlimited.torque(i);
      const double allowance = kRoundOff * (std::abs(previous(i)) + kRateLimit(i) * kPeriod);
      if (!(std::abs(tau(i) - safe) <= std::abs(previous(i) - safe) + allowance)) {
        violations.add(step_index, "moved away from the safe torque " + text(unlimited.torque));
      }
      if (tau(i) != safe) still_approaching = true;
    }
    if (still_approaching) ++coverage.approach_steps;
  }
  ++coverage.steps;
  if (has(command.status, Status::invalid_input)) ++coverage.invalid;
  if (has(command.status, Status::saturated)) ++coverage.saturated;
  if (has(command.status, Status::near_singular)) ++coverage.near_singular;
  if (has(command.status, Status::near_singular) &&
      command.task_conditioning < limited_options(SafeMode::zero).regularization_onset) {
    ++coverage.regularised;
  }
}

/// One seeded closed-loop sequence: the limited controller drives the plant (wall and bar), an
/// unlimited twin sees the same inputs.
void run_sequence(unsigned seed, int steps) {
  const SafeMode mode = kSafeModes[seed % 3];
  SCOPED_CONTEXT("seed ", seed, ", safe mode ", mode_name(mode));
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Robot robot = Robot::paper();
  Controller controller = paper_controller(limited_options(mode));
  Controller unlimited = paper_controller(unlimited_options(mode));
  Plant plant(robot, contact_environment(), kPeriod);  // one RK4 step a cycle: cheap, stable
  const std::vector<FieldComponent> components = all_components();
  const std::vector<InvalidValue>& invalid = invalid_values();

  Vector q = start_pose();
  Vector dq = Vector::Zero();
  const Vector2 home = robot.tcp_position(q);
  Vector2 target = home;
  Vector previous = Vector::Zero();  // the limiter starts from zero after construction
  Violations violations;
  Coverage coverage;

  for (int k = 0; k < steps; ++k) {
    // Events (each with a small probability per cycle).
    if (unit(random) < 1.0 / 150.0) {  // the target jumps by 10 cm in a random direction
      const double angle = 2.0 * kPi * unit(random);
      target += 0.1 * Vector2(std::cos(angle), std::sin(angle));
      if (target.norm() > 1.1) target = home;  // well out of reach: back home
      ++coverage.jumps;
    }
    if (unit(random) < 1.0 / 400.0) {  // the arm stretched (a singular pose), at rest
      const double base = -kPi + 0.8 * kPi * unit(random);  // below the wall
      q = vector_of(base, 1e-4 * (unit(random) - 0.5), 1e-4 * (unit(random) - 0.5), 0.0);
      dq.setZero();
      target = 0.9 * robot.tcp_position(q);
      ++coverage.stretched_episodes;
    }
    if (unit(random) < 1.0 / 500.0) {  // a restart: bumpless from the torque the drives apply
      const double kind = unit(random);
      Vector applied = previous;  // the torque applied now
      if (kind < 0.4) {
        for (int i = 0; i < kJoints; ++i) applied(i) = kTorqueLimit(i) * (2.0 * unit(random) - 1.0);
      } else if (kind < 0.6) {
        applied(0) = std::numeric_limits<double>::quiet_NaN();  // unknown: from zero
      }
      controller.reset(applied);
      unlimited.reset(applied);
      previous = applied.allFinite() ? applied : Vector::Zero();
      ++coverage.resets;
    }

    Inputs in;
    in.q = q;
    in.dq = dq;
    in.reference.position = target;
    in.reference.force = Vector2(0.0, 10.0);
    in.measured_force = plant.contacts(q, dq).tcp_force;
    if (unit(random) < 1.0 / 50.0) {  // a spike in one input component
      const FieldComponent& where = components[random() % components.size()];
      component(in, where.field, where.index) = invalid[random() % invalid.size()].value;
    }

    const Command& command = step(controller, in);
    const Command& reference = step(unlimited, in);
    check_step(k, command, previous, reference, violations, coverage);
    previous = command.torque;
    REQUIRE(plant.step(q, dq, command.torque) == Status::ok);  // else the test is not meaningful
  }

  CHECK_EQ(violations.count(), 0);
  CHECK_EQ(violations.first(), std::string());
  // The sequence did exercise what it is about.
  CHECK_EQ(coverage.steps, steps);
  CHECK(coverage.invalid > 0);
  CHECK(coverage.approach_steps > 0);
  CHECK(coverage.saturated > 0);
  CHECK(coverage.rate_active > 0);
  CHECK(coverage.magnitude_active > 0);
  CHECK(coverage.near_singular > 0);
  CHECK(coverage.regularised > 0);
  CHECK(coverage.jumps > 0);
  CHECK(coverage.stretched_episodes > 0);
  CHECK(coverage.resets > 0);
  std::cout << "    (seed " << seed << ": " << coverage.steps << " steps, " << coverage.invalid
            << " invalid, " << coverage.saturated << " saturated, " << coverage.near_singular
            << " near-singular, " << coverage.jumps << " jumps, " << coverage.stretched_episodes
            << " stretched, " << coverage.resets << " resets)\n";
}

TEST(realtime_limits, property_random_sequences) {
  for (unsigned seed = 1; seed <= 6; ++seed) run_sequence(seed, 2000);
}

TEST(realtime_limits, the_checks_can_fail) {
  // The property checks flag a torque beyond the limit, a jump beyond the rate, a non-finite
  // torque and a wrong saturated flag.
  Controller controller = paper_controller(limited_options(SafeMode::zero));
  const Command& base = step(controller, nominal_inputs());
  Command bad = base;
  Violations violations;
  Coverage coverage;
  bad.torque(3) = kTorqueLimit(3) * 1.01;
  check_step(0, bad, base.torque, base, violations, coverage);
  CHECK(violations.count() >= 2);  // magnitude and rate
  Violations nan_violations;
  bad = base;
  bad.torque(0) = std::numeric_limits<double>::quiet_NaN();
  check_step(0, bad, base.torque, base, nan_violations, coverage);
  CHECK(nan_violations.count() >= 1);
  Violations flag_violations;
  bad = base;
  bad.status = Status::saturated;  // the torque equals the unlimited one: no saturation
  check_step(0, bad, base.torque, base, flag_violations, coverage);
  CHECK(flag_violations.count() >= 1);
}

TEST(realtime_limits, first_command_after_construction_and_reset_is_bumpless) {
  const Inputs in = demanding_inputs();
  Controller unlimited = paper_controller(unlimited_options(SafeMode::zero));
  const Vector wanted = step(unlimited, in).torque;
  REQUIRE((wanted.array().abs() > kRateLimit.array() * kPeriod).all());  // the limit will act
  // After construction: within rate dt of zero.
  Controller controller = paper_controller(limited_options(SafeMode::zero));
  {
    const Command& first = step(controller, in);
    CHECK((first.torque.array().abs() <= kRateLimit.array() * kPeriod).all());
    CHECK(has(first.status, Status::saturated));
    EXPECT_EIGEN_NEAR(first.torque, limited(wanted, Vector::Zero()), 1e-15);
  }
  // After reset(applied): within rate dt of the applied torque, towards the wanted one.
  const Vector applied = vector_of(-12.0, 15.0, -4.0, 2.5);
  for (const SafeMode mode : kSafeModes) {
    SCOPED_CONTEXT("safe mode ", mode_name(mode));
    Controller restarted = paper_controller(limited_options(mode));
    for (int k = 0; k < 20; ++k) step(restarted, in);
    restarted.reset(applied);
    const Command& first = step(restarted, in);
    for (int i = 0; i < kJoints; ++i) {
      const double step_limit = kRateLimit(i) * kPeriod;
      CHECK(std::abs(first.torque(i) - applied(i)) <= step_limit * (1.0 + kRoundOff));
    }
    EXPECT_EIGEN_NEAR(first.torque, limited(wanted, applied), 1e-15);
    // An invalid first cycle after the reset: the safe torque (zero: nothing is valid after a
    // reset), reached from the applied torque through the limiter, in every mode.
    restarted.reset(applied);
    Inputs bad = in;
    bad.q(0) = std::numeric_limits<double>::quiet_NaN();
    const Command& safe = step(restarted, bad);
    CHECK_EQ(safe.status, Status::invalid_input | Status::saturated);
    EXPECT_EIGEN_NEAR(safe.torque, limited(Vector::Zero(), applied), 1e-15);
  }
  // reset() with a non-finite applied torque starts from zero.
  controller.reset(Vector::Constant(std::numeric_limits<double>::infinity()));
  CHECK((step(controller, in).torque.array().abs() <= kRateLimit.array() * kPeriod).all());
}

TEST(realtime_limits, safe_torque_is_reached_at_the_rate_limit) {
  // After valid cycles have built up the torque, invalid ones move every joint towards the safe
  // torque by exactly rate_i dt a cycle, reach it bit for bit, and stay (README: the limits also
  // apply to the safe torque). Hold mode: the held torque, then the ramp to damping.
  for (const SafeMode mode : kSafeModes) {
    SCOPED_CONTEXT("safe mode ", mode_name(mode));
    Controller controller = paper_controller(limited_options(mode));
    Controller unlimited = paper_controller(unlimited_options(mode));
    const Inputs in = demanding_inputs();
    Vector previous = Vector::Zero();
    for (int k = 0; k < 40; ++k) {
      previous = step(controller, in).torque;
      step(unlimited, in);
    }
    REQUIRE(previous.cwiseAbs().maxCoeff() > 1.0);  // something to ramp down
    Inputs bad = in;
    bad.measured_force(1) = -std::numeric_limits<double>::infinity();
    int limited_cycles = 0;  // invalid cycles still on the way to the safe torque
    Vector target = Vector::Zero();
    for (int k = 0; k < 200; ++k) {
      const Command& command = step(controller, bad);
      const Vector safe = step(unlimited, bad).torque;  // the exact safe torque (unlimited)
      CHECK_EQ(command.status & Status::invalid_input, Status::invalid_input);
      // Where the safe torque is beyond the magnitude limit (a held torque may be), the limit.
      target = safe.cwiseMax(-kTorqueLimit).cwiseMin(kTorqueLimit);
      for (int i = 0; i < kJoints; ++i) {
        const double step_limit = kRateLimit(i) * kPeriod;
        const double distance = std::abs(previous(i) - target(i));
        const double allowance = kRoundOff * (std::abs(previous(i)) + step_limit);
        if (distance > step_limit) {  // a full step towards the target
          CHECK(std::abs(std::abs(command.torque(i) - previous(i)) - step_limit) <= allowance);
          CHECK(std::abs(command.torque(i) - target(i)) < distance);
        } else {  // within a step: exactly there
          CHECK_EQ(command.torque(i), target(i));
        }
      }
      if (command.torque != target) ++limited_cycles;
      previous = command.torque;
    }
    CHECK(limited_cycles > 1);                         // the limiter acted for several cycles ...
    CHECK_EQ(bits_text(previous), bits_text(target));  // ... and the safe torque was reached
  }
}

// Found by this check: on HEAD 1cfbe60, Controller::limit_output clamped tau_i into
// [max(prev_i - step_i, -tau_max_i), min(prev_i + step_i, tau_max_i)], an empty interval when
// reset(applied) put prev_i below -tau_max_i - step_i; min(max(tau, low), high) then returned
// prev_i + step_i < -tau_max_i: the magnitude limit broken by up to |applied_i| - tau_max_i
// (reset(-1e300) commanded -1e300 N m), while above +tau_max_i + step_i it returned +tau_max_i.
// Fixed by clamping the magnitude last (rate window first, then +-tau_max).
TEST(realtime_limits, magnitude_limit_holds_after_a_reset_beyond_it) {
  // reset(applied) with |applied_i| > tau_max_i + rate_i dt (the drives apply more than this
  // controller may command, e.g. after a switch from another controller): bumpless and the
  // magnitude limit cannot both hold; the magnitude limit (the actuators' protection) must, from
  // the first command on, for either sign. From then on the rate limit holds again.
  const Inputs in = demanding_inputs();
  const Vector beyond = vector_of(45.0, 35.0, 12.0, 9.0);  // every joint beyond limit + step
  for (const double sign : {1.0, -1.0}) {
    SCOPED_CONTEXT("applied torque ", (sign * beyond).transpose());
    Controller controller = paper_controller(limited_options(SafeMode::zero));
    controller.reset(sign * beyond);
    Vector previous = step(controller, in).torque;
    SCOPED_CONTEXT("first command ", previous.transpose());
    for (int i = 0; i < kJoints; ++i) CHECK(std::abs(previous(i)) <= kTorqueLimit(i));
    int violating_steps = 0;  // of the next 50
    for (int k = 0; k < 50; ++k) {
      const Vector tau = step(controller, in).torque;
      for (int i = 0; i < kJoints; ++i) {
        const double allowance = kRoundOff * (std::abs(previous(i)) + kRateLimit(i) * kPeriod);
        if (!(std::abs(tau(i)) <= kTorqueLimit(i) &&
              std::abs(tau(i) - previous(i)) <= kRateLimit(i) * kPeriod + allowance)) {
          ++violating_steps;
          break;
        }
      }
      previous = tau;
    }
    CHECK_EQ(violating_steps, 0);
  }
  // An absurd (finite) applied torque: the command must still be within the limit.
  Controller controller = paper_controller(limited_options(SafeMode::zero));
  controller.reset(Vector::Constant(-1e300));
  const Vector first = step(controller, in).torque;
  SCOPED_CONTEXT("first command after reset(-1e300) ", first.transpose());
  CHECK((first.array().abs() <= kTorqueLimit.array()).all());
}

}  // namespace
