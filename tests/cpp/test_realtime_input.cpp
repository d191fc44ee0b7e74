// What the controller does with input it must refuse (README "Real-time use (C++)"), and the
// validation at construction:
// - every input component of step() x every invalid value x every SafeMode, limits off: the exact
//   safe torque, bit for bit, and Status::invalid_input; before any valid cycle, after valid ones,
//   through the hold -> damping transition, after a reset, and the recovery;
// - subnormal values are valid input; the documented per-field limits are inclusive;
// - set_gains refuses invalid gains and keeps the old ones;
// - every invalid field of the robot, gains, options, secondary task, wall, bar and plant throws
//   std::invalid_argument naming the field.
// The expected torques are written from the documentation (realtime_support.hpp), not from the
// implementation.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <stdexcept>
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
using nsforce::ControllerGains;
using nsforce::has;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Non-default safe-mode settings, so that a safe torque using the default instead shows.
constexpr int kHoldCycles = 3;
constexpr double kSafeDamping = 2.5;

Options safe_mode_options(SafeMode mode) {
  Options options;  // limits off (the default)
  options.safe_mode = mode;
  options.hold_cycles = kHoldCycles;
  options.safe_damping = kSafeDamping;
  return options;
}

TEST(realtime_input, the_invalid_values_are_what_they_claim) {
  // The signalling NaN must reach the controller as a signalling NaN (quiet bit, the top bit of
  // the mantissa, clear): copies through the input structs must not quiet it.
  constexpr std::uint64_t kQuietBit = std::uint64_t{1} << 51;
  Inputs in = nominal_inputs();
  in.dq(2) = std::numeric_limits<double>::signaling_NaN();
  CHECK(std::isnan(in.dq(2)));
  CHECK((bits_of(in.dq(2)) & kQuietBit) == 0);
  const Inputs copy = in;
  CHECK((bits_of(copy.dq(2)) & kQuietBit) == 0);
  CHECK((bits_of(kNaN) & kQuietBit) != 0);
  // 18 components: q (4), dq (4), and 2 for each of the five 2-vectors.
  CHECK_EQ(all_components().size(), std::size_t{18});
  // 1e300 is finite, and beyond every documented input limit.
  const nsforce::InputLimits limits;
  for (const double limit : {limits.joint_angle, limits.joint_velocity, limits.position,
                             limits.velocity, limits.acceleration, limits.force}) {
    CHECK(1e300 > limit);
  }
}

TEST(realtime_input, every_invalid_component_gives_the_exact_safe_torque) {
  const Inputs first_valid = nominal_inputs();
  Inputs last_valid = nominal_inputs();
  last_valid.q(1) += 0.01;
  last_valid.dq = vector_of(0.4, -0.1, 0.2, -0.35);  // non-zero: -d dq has no signed zeros
  int cases = 0;
  for (const SafeMode mode : kSafeModes) {
    for (const FieldComponent& target : all_components()) {
      for (const InvalidValue& invalid : invalid_values()) {
        SCOPED_CONTEXT("safe mode ", mode_name(mode), ", ", field_name(target.field), "[",
                       target.index, "] = ", invalid.name);
        ++cases;
        Controller controller = paper_controller(safe_mode_options(mode));
        Inputs bad = last_valid;
        component(bad, target.field, target.index) = invalid.value;

        // Before any valid cycle: zero in every mode.
        {
          const Command& command = step(controller, bad);
          CHECK_SAME_BITS(command.torque, Vector::Zero());
          CHECK_EQ(command.status, Status::invalid_input);
        }
        // After valid cycles: the mode's safe torque from the *last* valid cycle, through the
        // hold -> damping transition (hold_cycles = 3).
        step(controller, first_valid);
        const Vector last_valid_torque = step(controller, last_valid).torque;
        const Vector damping = damping_torque(kSafeDamping, last_valid.dq);
        for (int cycle = 1; cycle <= kHoldCycles + 2; ++cycle) {
          SCOPED_CONTEXT("invalid cycle ", cycle, " after a valid one");
          const Command& command = step(controller, bad);
          Vector expected = Vector::Zero();
          if (mode == SafeMode::damping) expected = damping;
          if (mode == SafeMode::hold) expected = cycle <= kHoldCycles ? last_valid_torque : damping;
          CHECK_SAME_BITS(command.torque, expected);
          CHECK_EQ(command.status, Status::invalid_input);
        }
        // Recovery: the next valid cycle is the normal torque, bit for bit the one of a fresh
        // controller at the same input (the control law keeps no state of its own).
        Inputs recovered = first_valid;
        recovered.q(3) -= 0.02;
        recovered.dq(0) = -0.3;
        Controller fresh = paper_controller(safe_mode_options(mode));
        const Command& reference = step(fresh, recovered);
        const Command& command = step(controller, recovered);
        CHECK_SAME_BITS(command.torque, reference.torque);
        CHECK_EQ(command.status, reference.status);
        CHECK(!has(command.status, Status::invalid_input));
        CHECK(command.torque.allFinite());
        const Vector recovered_torque = command.torque;
        // The hold count starts again after the recovery.
        {
          const Command& again = step(controller, bad);
          Vector expected = Vector::Zero();
          if (mode == SafeMode::damping) expected = damping_torque(kSafeDamping, recovered.dq);
          if (mode == SafeMode::hold) expected = recovered_torque;
          CHECK_SAME_BITS(again.torque, expected);
          CHECK_EQ(again.status, Status::invalid_input);
        }
        // reset() forgets the last valid velocity and torque: zero again, in every mode.
        controller.reset();
        {
          const Command& after_reset = step(controller, bad);
          CHECK_SAME_BITS(after_reset.torque, Vector::Zero());
          CHECK_EQ(after_reset.status, Status::invalid_input);
        }
      }
    }
  }
  CHECK_EQ(cases, 3 * 18 * 6);
}

TEST(realtime_input, invalid_input_is_not_a_valid_velocity) {
  // Damping mode: invalid cycles do not update "the last valid velocity", even when only another
  // field is invalid and dq itself is finite.
  Controller controller = paper_controller(safe_mode_options(SafeMode::damping));
  const Inputs valid = nominal_inputs();
  step(controller, valid);
  Inputs bad = valid;
  bad.dq = vector_of(5.0, 5.0, 5.0, 5.0);
  bad.measured_force(0) = kNaN;
  step(controller, bad);
  const Command& command = step(controller, bad);
  CHECK_SAME_BITS(command.torque, damping_torque(kSafeDamping, valid.dq));
}

TEST(realtime_input, subnormal_values_are_valid_input) {
  // A subnormal value is finite and within every limit: the normal torque, equal to the torque
  // with 0 in its place up to round-off (the perturbation is below 1e-307 of every term).
  const double subnormals[] = {std::numeric_limits<double>::denorm_min(),  // 4.9e-324
                               -std::numeric_limits<double>::denorm_min(), 1e-310};
  double largest_relative_difference = 0.0;
  for (const double subnormal : subnormals) {
    CHECK_EQ(std::fpclassify(subnormal), FP_SUBNORMAL);
    for (const FieldComponent& target : all_components()) {
      SCOPED_CONTEXT(field_name(target.field), "[", target.index, "] = ", subnormal);
      Inputs with_zero = nominal_inputs();
      component(with_zero, target.field, target.index) = 0.0;
      Inputs with_subnormal = with_zero;
      component(with_subnormal, target.field, target.index) = subnormal;
      Controller zero_controller = paper_controller();
      Controller subnormal_controller = paper_controller();
      const Command& expected = step(zero_controller, with_zero);
      const Command& command = step(subnormal_controller, with_subnormal);
      CHECK(!has(command.status, Status::invalid_input));
      CHECK_EQ(command.status, expected.status);
      CHECK(command.torque.allFinite());
      EXPECT_EIGEN_NEAR(command.torque, expected.torque, 1e-14);
      largest_relative_difference =
          std::max(largest_relative_difference, (command.torque - expected.torque).norm() /
                                                    std::max(1.0, expected.torque.norm()));
    }
  }
  std::cout << "    (largest relative torque change from a subnormal input: "
            << largest_relative_difference << ")\n";
}

TEST(realtime_input, documented_limits_are_inclusive) {
  // |value| <= limit is valid, the next double beyond it is not (README per-field limits).
  const nsforce::InputLimits limits;
  auto limit_of = [&limits](Field field) {
    switch (field) {
      case Field::q:
        return limits.joint_angle;
      case Field::dq:
        return limits.joint_velocity;
      case Field::position:
        return limits.position;
      case Field::velocity:
        return limits.velocity;
      case Field::acceleration:
        return limits.acceleration;
      case Field::force:
      case Field::measured_force:
        break;
    }
    return limits.force;
  };
  CHECK_EQ(limits.joint_angle, 1e3);
  CHECK_EQ(limits.joint_velocity, 1e3);
  CHECK_EQ(limits.position, 1e3);
  CHECK_EQ(limits.velocity, 1e3);
  CHECK_EQ(limits.acceleration, 1e6);
  CHECK_EQ(limits.force, 1e6);
  for (const FieldComponent& target : all_components()) {
    const double limit = limit_of(target.field);
    for (const double sign : {1.0, -1.0}) {
      SCOPED_CONTEXT(field_name(target.field), "[", target.index, "], sign ", sign);
      Controller controller = paper_controller();
      Inputs at_limit = nominal_inputs();
      component(at_limit, target.field, target.index) = sign * limit;
      CHECK(!has(step(controller, at_limit).status, Status::invalid_input));
      Inputs beyond = at_limit;
      component(beyond, target.field, target.index) = sign * std::nextafter(limit, kInf);
      CHECK_EQ(step(controller, beyond).status, Status::invalid_input);
    }
  }
  // The limits are configurable: a tighter joint-velocity limit refuses 0.5 rad/s.
  Options tight;
  tight.input_limits.joint_velocity = 0.45;
  Controller controller = paper_controller(tight);
  CHECK_EQ(step(controller, nominal_inputs()).status, Status::ok);  // |dq| <= 0.3
  Inputs fast = nominal_inputs();
  fast.dq(1) = -0.5;
  CHECK_EQ(step(controller, fast).status, Status::invalid_input);
}

// ---- set_gains. --------------------------------------------------------------------------------

bool same_gains(const ControllerGains& a, const ControllerGains& b) {
  return std::memcmp(a.kp.data(), b.kp.data(), sizeof(double) * 4) == 0 &&
         std::memcmp(a.kv.data(), b.kv.data(), sizeof(double) * 4) == 0 &&
         std::memcmp(a.kf.data(), b.kf.data(), sizeof(double) * 4) == 0 &&
         bits_of(a.kn) == bits_of(b.kn);
}

struct GainsCase {
  const char* name;
  ControllerGains gains;
};

/// Gains that violate one documented requirement each (Kp, Kf symmetric PSD, Kv symmetric PD,
/// kn >= 0, everything finite).
std::vector<GainsCase> invalid_gains() {
  std::vector<GainsCase> cases;
  auto add = [&cases](const char* name, auto change) {
    ControllerGains gains;
    change(gains);
    cases.push_back({name, gains});
  };
  add("kp NaN", [](ControllerGains& g) { g.kp(0, 0) = kNaN; });
  add("kp +Inf", [](ControllerGains& g) { g.kp(1, 1) = kInf; });
  add("kp asymmetric", [](ControllerGains& g) { g.kp(0, 1) = 10.0; });
  add("kp not PSD", [](ControllerGains& g) { g.kp(1, 1) = -1.0; });
  add("kp indefinite", [](ControllerGains& g) {
    g.kp << 1.0, 5.0, 5.0, 1.0;  // symmetric, positive diagonal, determinant < 0
  });
  add("kv NaN", [](ControllerGains& g) { g.kv(1, 0) = kNaN; });
  add("kv asymmetric", [](ControllerGains& g) { g.kv(1, 0) = 1.0; });
  add("kv only semi-definite", [](ControllerGains& g) { g.kv(1, 1) = 0.0; });
  add("kv negative", [](ControllerGains& g) { g.kv(0, 0) = -100.0; });
  add("kv indefinite", [](ControllerGains& g) { g.kv << 100.0, 200.0, 200.0, 120.0; });
  add("kf -Inf", [](ControllerGains& g) { g.kf(0, 0) = -kInf; });
  add("kf asymmetric", [](ControllerGains& g) { g.kf(0, 1) = 0.5; });
  add("kf not PSD", [](ControllerGains& g) { g.kf(1, 1) = -1.0; });
  add("kn negative", [](ControllerGains& g) { g.kn = -1.0; });
  add("kn NaN", [](ControllerGains& g) { g.kn = kNaN; });
  add("kn +Inf", [](ControllerGains& g) { g.kn = kInf; });
  return cases;
}

TEST(realtime_input, set_gains_refuses_invalid_gains_and_keeps_the_old_ones) {
  ControllerGains current;  // valid, and not the defaults (so "kept" is not "reset")
  current.kp << 1600.0, 0.0, 0.0, 400.0;
  current.kv << 80.0, 5.0, 5.0, 90.0;
  current.kn = 7.0;
  const Inputs in = nominal_inputs();
  for (const GainsCase& bad : invalid_gains()) {
    SCOPED_CONTEXT(bad.name);
    Controller controller = paper_controller();
    REQUIRE(controller.set_gains(current) == Status::ok);
    const Vector before = step(controller, in).torque;
    CHECK_EQ(controller.set_gains(bad.gains), Status::invalid_input);
    CHECK(same_gains(controller.gains(), current));
    const Command& after = step(controller, in);
    CHECK_SAME_BITS(after.torque, before);
    CHECK_EQ(after.status, Status::ok);
  }
  // Control: valid new gains are taken and change the torque (the checks above can fail).
  Controller controller = paper_controller();
  REQUIRE(controller.set_gains(current) == Status::ok);
  const Vector before = step(controller, in).torque;
  ControllerGains other = current;
  other.kp(0, 0) = 900.0;
  CHECK_EQ(controller.set_gains(other), Status::ok);
  CHECK(same_gains(controller.gains(), other));
  CHECK(step(controller, in).torque != before);
}

// ---- Construction validation (std::invalid_argument naming the field). ------------------------

/// "<field> must be", the start of every validation message ("lengths[2] must be positive ...").
std::string names(const std::string& field) { return field + " must be"; }

/// CHECK_THROWS_WITH(expr, std::invalid_argument, "<field> must be"); the expected message is a
/// named string, alive for the whole check.
#define CHECK_THROWS_NAMING(expr, field)                                                           \
  do {                                                                                             \
    const std::string expected_message = names(field);                                             \
    CHECK_THROWS_WITH(expr, std::invalid_argument, expected_message.c_str());                      \
  } while (false)

Vector paper_lengths() { return Vector::Constant(0.25); }
Vector paper_masses() { return vector_of(1.0, 0.8, 0.6, 0.5); }
Vector paper_com_distances() { return Vector::Constant(0.125); }
Vector paper_inertias() { return (paper_masses().array() * 0.25 * 0.25 / 12.0).matrix(); }

TEST(realtime_validation, planar_robot_parameters) {
  CHECK_NOTHROW(Robot(paper_lengths(), paper_masses(), paper_com_distances(), paper_inertias()));
  // com_distances may be negative or zero (signed, along the link): only finiteness is required.
  CHECK_NOTHROW(Robot(paper_lengths(), paper_masses(), Vector::Constant(-0.1), paper_inertias()));
  for (int i = 0; i < kJoints; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    for (const double bad : {0.0, -0.25, kNaN, kInf}) {
      SCOPED_CONTEXT("joint ", i, ", value ", bad);
      Vector lengths = paper_lengths();
      lengths(i) = bad;
      CHECK_THROWS_NAMING(Robot(lengths, paper_masses(), paper_com_distances(), paper_inertias()),
                          "lengths" + index);
      Vector masses = paper_masses();
      masses(i) = bad;
      CHECK_THROWS_NAMING(Robot(paper_lengths(), masses, paper_com_distances(), paper_inertias()),
                          "masses" + index);
      Vector inertias = paper_inertias();
      inertias(i) = bad;
      CHECK_THROWS_NAMING(Robot(paper_lengths(), paper_masses(), paper_com_distances(), inertias),
                          "inertias" + index);
    }
    for (const double bad : {kNaN, kInf, -kInf}) {
      SCOPED_CONTEXT("joint ", i, ", value ", bad);
      Vector com = paper_com_distances();
      com(i) = bad;
      CHECK_THROWS_NAMING(Robot(paper_lengths(), paper_masses(), com, paper_inertias()),
                          "com_distances" + index);
    }
  }
  for (int k = 0; k < 2; ++k) {
    for (const double bad : {kNaN, kInf}) {
      Vector2 gravity = Vector2::Zero();
      gravity(k) = bad;
      CHECK_THROWS_NAMING(Robot(paper_lengths(), paper_masses(), paper_com_distances(),
                                paper_inertias(), gravity),
                          "gravity[" + std::to_string(k) + "]");
    }
  }
}

TEST(realtime_validation, controller_gains) {
  CHECK_NOTHROW(paper_controller());
  // kp and kf may be zero (semi-definite); kn may be zero.
  ControllerGains semi;
  semi.kp.setZero();
  semi.kf.setZero();
  semi.kn = 0.0;
  CHECK_NOTHROW(Controller(Robot::paper(), semi, nsforce::SecondaryTask{}));
  for (const GainsCase& bad : invalid_gains()) {
    SCOPED_CONTEXT(bad.name);
    // The field is the first two letters of the case's name: "kp ...", "kv ...", ...
    const std::string field = "gains." + std::string(bad.name).substr(0, 2);
    CHECK_THROWS_NAMING(Controller(Robot::paper(), bad.gains, nsforce::SecondaryTask{}), field);
  }
}

/// Builds a controller with `change` applied to default options.
template <typename Change>
Controller controller_with_options(Change change) {
  Options options;
  change(options);
  return paper_controller(options);
}

TEST(realtime_validation, controller_options) {
  CHECK_NOTHROW(controller_with_options([](Options&) {}));
  // Limits may be finite and positive, or +inf (off); thresholds may be zero.
  CHECK_NOTHROW(controller_with_options([](Options& o) {
    o.torque_limit = Vector::Constant(10.0);
    o.torque_rate_limit = Vector::Constant(1e3);
    o.singularity_warning = 0.0;
    o.regularization_onset = 0.0;
    o.hold_cycles = 0;
    o.safe_damping = 0.0;
  }));
  struct ScalarCase {
    const char* field;
    double Options::* member;
    std::vector<double> bad;
  };
  const ScalarCase scalars[] = {
      {"control_period", &Options::control_period, {0.0, -1e-3, kNaN, kInf}},
      {"posture_stiffness", &Options::posture_stiffness, {-1.0, kNaN, kInf}},
      {"posture_damping", &Options::posture_damping, {-1.0, kNaN, kInf}},
      {"singularity_warning", &Options::singularity_warning, {-0.01, 1.0, kNaN, kInf}},
      // Above singularity_warning (5e-2) is refused too: the warning must come first.
      {"regularization_onset", &Options::regularization_onset, {-0.01, 0.06, kNaN, kInf}},
      {"safe_damping", &Options::safe_damping, {-1.0, kNaN, kInf}},
  };
  for (const ScalarCase& c : scalars) {
    for (const double bad : c.bad) {
      SCOPED_CONTEXT(c.field, " = ", bad);
      CHECK_THROWS_NAMING(controller_with_options([&](Options& o) { o.*(c.member) = bad; }),
                          c.field);
    }
  }
  CHECK_THROWS_NAMING(controller_with_options([](Options& o) { o.hold_cycles = -1; }),
                      "hold_cycles");
  for (int i = 0; i < kJoints; ++i) {
    const std::string index = "[" + std::to_string(i) + "]";
    for (const double bad : {kNaN, kInf}) {
      CHECK_THROWS_NAMING(controller_with_options([&](Options& o) { o.posture(i) = bad; }),
                          "posture" + index);
    }
    for (const double bad : {0.0, -5.0, kNaN}) {
      SCOPED_CONTEXT("joint ", i, ", value ", bad);
      CHECK_THROWS_NAMING(controller_with_options([&](Options& o) { o.torque_limit(i) = bad; }),
                          "torque_limit" + index);
      CHECK_THROWS_NAMING(
          controller_with_options([&](Options& o) { o.torque_rate_limit(i) = bad; }),
          "torque_rate_limit" + index);
    }
  }
  struct LimitCase {
    const char* field;
    double nsforce::InputLimits::* member;
  };
  const LimitCase input_limits[] = {
      {"input_limits.joint_angle", &nsforce::InputLimits::joint_angle},
      {"input_limits.joint_velocity", &nsforce::InputLimits::joint_velocity},
      {"input_limits.position", &nsforce::InputLimits::position},
      {"input_limits.velocity", &nsforce::InputLimits::velocity},
      {"input_limits.acceleration", &nsforce::InputLimits::acceleration},
      {"input_limits.force", &nsforce::InputLimits::force},
  };
  for (const LimitCase& c : input_limits) {
    for (const double bad : {0.0, -1.0, kNaN}) {
      SCOPED_CONTEXT(c.field, " = ", bad);
      CHECK_THROWS_NAMING(
          controller_with_options([&](Options& o) { o.input_limits.*(c.member) = bad; }), c.field);
    }
  }
}

// Found by this check: on HEAD 1cfbe60, validate() did not look at the enumerators; with
// safe_mode out of range an invalid input repeated the previous command indefinitely (the step's
// switch matched no case), never the documented safe torque.
TEST(realtime_validation, out_of_range_enumerators) {
  // A cast from a configuration integer (or nsforce._core.SafeMode(7): pybind11 enums accept any
  // integer) can give an enumerator no case of the step handles.
  struct Case {
    const char* field;
    void (*corrupt)(Options&);
  };
  const Case cases[] = {
      {"safe_mode", [](Options& o) { o.safe_mode = static_cast<SafeMode>(3); }},
      {"null_space_law",
       [](Options& o) { o.null_space_law = static_cast<nsforce::NullSpaceLaw>(3); }},
      {"inverse", [](Options& o) { o.inverse = static_cast<nsforce::InverseType>(2); }},
  };
  for (const Case& c : cases) {
    SCOPED_CONTEXT(c.field);
    CHECK_THROWS_NAMING(controller_with_options(c.corrupt), c.field);
  }
}

TEST(realtime_validation, secondary_task) {
  struct Case {
    const char* field;
    double nsforce::SecondaryTask::* member;
  };
  const Case cases[] = {{"secondary.w_tau", &nsforce::SecondaryTask::torque_weight},
                        {"secondary.w_man", &nsforce::SecondaryTask::manipulability_weight},
                        {"secondary.k_o", &nsforce::SecondaryTask::step}};
  nsforce::SecondaryTask off;  // zero weights and step are valid (the task off)
  off.torque_weight = 0.0;
  off.manipulability_weight = 0.0;
  off.step = 0.0;
  CHECK_NOTHROW(Controller(Robot::paper(), ControllerGains{}, off));
  for (const Case& c : cases) {
    for (const double bad : {-1.0, kNaN, kInf}) {
      SCOPED_CONTEXT(c.field, " = ", bad);
      nsforce::SecondaryTask task;
      task.*(c.member) = bad;
      CHECK_THROWS_NAMING(Controller(Robot::paper(), ControllerGains{}, task), c.field);
    }
  }
  for (int k = 0; k < 2; ++k) {
    for (const double bad : {kNaN, -kInf}) {
      nsforce::SecondaryTask task;
      task.force(k) = bad;
      CHECK_THROWS_NAMING(Controller(Robot::paper(), ControllerGains{}, task),
                          "secondary.force[" + std::to_string(k) + "]");
    }
  }
}

TEST(realtime_validation, wall_obstacles_and_plant) {
  using nsforce::Environment;
  using nsforce::Obstacle;
  using nsforce::Wall;
  // Non-negative stiffness and damping are valid: zero is allowed.
  Wall soft;
  soft.stiffness = 0.0;
  soft.damping = 0.0;
  Obstacle soft_bar;
  soft_bar.stiffness = 0.0;
  soft_bar.damping = 0.0;
  CHECK_NOTHROW(Environment(true, soft, {soft_bar}));
  struct WallCase {
    const char* field;
    double Wall::* member;
    std::vector<double> bad;
  };
  const WallCase walls[] = {
      {"wall.y", &Wall::y, {kNaN, kInf}},
      {"wall.stiffness", &Wall::stiffness, {-1.0, kNaN, kInf}},
      {"wall.damping", &Wall::damping, {-1.0, kNaN, kInf}},
      {"wall.friction", &Wall::friction, {-0.1, kNaN, kInf}},
      {"wall.v_eps", &Wall::v_eps, {0.0, -1e-3, kNaN, kInf}},
  };
  for (const WallCase& c : walls) {
    for (const double bad : c.bad) {
      SCOPED_CONTEXT(c.field, " = ", bad);
      Wall wall;
      wall.*(c.member) = bad;
      CHECK_THROWS_NAMING(Environment(true, wall, {}), c.field);
    }
  }
  struct BarCase {
    const char* field;
    double Obstacle::* member;
    std::vector<double> bad;
  };
  const BarCase bars[] = {
      {"radius", &Obstacle::radius, {0.0, -0.02, kNaN, kInf}},
      {"stiffness", &Obstacle::stiffness, {-1.0, kNaN, kInf}},
      {"damping", &Obstacle::damping, {-1.0, kNaN, kInf}},
  };
  for (const BarCase& c : bars) {
    for (const double bad : c.bad) {
      SCOPED_CONTEXT(c.field, " = ", bad);
      Obstacle bar;
      bar.*(c.member) = bad;
      // The second bar is the invalid one: the message names its index.
      CHECK_THROWS_NAMING(Environment(false, Wall{}, {Obstacle{}, bar}),
                          std::string("obstacles[1].") + c.field);
    }
  }
  for (int k = 0; k < 2; ++k) {
    Obstacle bar;
    bar.center(k) = kNaN;
    CHECK_THROWS_NAMING(Environment(false, Wall{}, {bar}),
                        "obstacles[0].center[" + std::to_string(k) + "]");
  }
  for (const double bad : {0.0, -1e-4, kNaN, kInf}) {
    SCOPED_CONTEXT("dt = ", bad);
    CHECK_THROWS_NAMING(Plant(Robot::paper(), Environment{}, bad), "dt");
  }
  CHECK_NOTHROW(Plant(Robot::paper(), contact_environment(), 1e-4));
}

}  // namespace
