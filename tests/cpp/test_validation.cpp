// Checks of the one validation idiom (validation.hpp): every configuration struct's validate(name)
// refuses each field in turn with std::invalid_argument, and the message is exactly
// "<name>.<field>[<index>] must be <what>, got <value>" with the value in its shortest round-trip
// form. The same cases are checked from Python in tests/python/test_validation_messages.py; the
// bindings pass these messages through unchanged.
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "check.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/controller_options.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/validation.hpp"

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// what() of the std::invalid_argument `action` throws; "(no exception)" or "(another type)".
std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::invalid_argument& error) {
    return error.what();
  } catch (...) {
    return "(another type)";
  }
  return "(no exception)";
}

/// One refused field: what to do, and the exact message expected.
struct Case {
  std::string label;
  std::function<void()> action;
  std::string expected;
};

void check_cases(const std::vector<Case>& cases) {
  for (const Case& c : cases) {
    SCOPED_CONTEXT(c.label);
    CHECK_EQ(message_of(c.action), c.expected);
  }
}

/// A case that validates a copy of `value` after `change` under `name`.
template <typename Struct, typename Change>
Case field_case(const std::string& label, Change change, const std::string& expected,
                const std::string& name) {
  return {label,
          [change, name] {
            Struct value{};
            change(value);
            value.validate(name);
          },
          expected};
}

TEST(validation, numbers_print_in_their_shortest_round_trip_form) {
  using nsforce::detail::format_number;
  CHECK_EQ(format_number(0.1), std::string("0.1"));
  CHECK_EQ(format_number(-20000.0), std::string("-20000"));
  CHECK_EQ(format_number(1e300), std::string("1e+300"));
  CHECK_EQ(format_number(-1e-7), std::string("-1e-07"));
  CHECK_EQ(format_number(kNan), std::string("nan"));
  CHECK_EQ(format_number(-kInf), std::string("-inf"));
  CHECK_EQ(format_number(1.0 / 3.0), std::string("0.3333333333333333"));
  CHECK_EQ(std::stod(format_number(0.1 + 0.2)), 0.1 + 0.2);
  using nsforce::detail::format_python_float;
  CHECK_EQ(format_python_float(0.0), std::string("0.0"));
  CHECK_EQ(format_python_float(2500.0), std::string("2500.0"));
  CHECK_EQ(format_python_float(1e-5), std::string("1e-05"));
  CHECK_EQ(format_python_float(1.5e16), std::string("1.5e+16"));
  CHECK_EQ(format_python_float(-0.001), std::string("-0.001"));
}

TEST(validation, defaults_are_valid) {
  CHECK_NOTHROW(nsforce::Wall{}.validate());
  CHECK_NOTHROW(nsforce::Obstacle{}.validate());
  CHECK_NOTHROW(nsforce::ControllerGains{}.validate());
  CHECK_NOTHROW(nsforce::SecondaryTask{}.validate());
  CHECK_NOTHROW(nsforce::InputLimits{}.validate());
  CHECK_NOTHROW(nsforce::ControllerOptions<4>{}.validate());
  CHECK_NOTHROW(nsforce::TaskPath{}.validate());
  CHECK_NOTHROW(nsforce::SimulationSettings{}.validate());
  CHECK_NOTHROW(nsforce::InitialPoseSettings{}.validate());
}

TEST(validation, wall_names_each_field) {
  using nsforce::Wall;
  check_cases({
      field_case<Wall>(
          "y", [](Wall& w) { w.y = kNan; }, "wall.y must be finite, got nan", "wall"),
      field_case<Wall>(
          "stiffness", [](Wall& w) { w.stiffness = -1.0; },
          "wall.stiffness must be finite and non-negative, got -1", "wall"),
      field_case<Wall>(
          "damping", [](Wall& w) { w.damping = kInf; },
          "wall.damping must be finite and non-negative, got inf", "wall"),
      field_case<Wall>(
          "friction", [](Wall& w) { w.friction = -0.1; },
          "wall.friction must be finite and non-negative, got -0.1", "wall"),
      field_case<Wall>(
          "v_eps", [](Wall& w) { w.v_eps = 0.0; }, "wall.v_eps must be positive and finite, got 0",
          "wall"),
      field_case<Wall>(
          "unnamed", [](Wall& w) { w.v_eps = 0.0; }, "v_eps must be positive and finite, got 0",
          ""),
  });
}

TEST(validation, obstacles_are_named_with_their_index_by_the_environment) {
  using nsforce::Obstacle;
  check_cases({
      field_case<Obstacle>(
          "center", [](Obstacle& o) { o.center(1) = kNan; },
          "obstacle.center[1] must be finite, got nan", "obstacle"),
      field_case<Obstacle>(
          "radius", [](Obstacle& o) { o.radius = 0.0; },
          "obstacle.radius must be positive and finite, got 0", "obstacle"),
      field_case<Obstacle>(
          "stiffness", [](Obstacle& o) { o.stiffness = -kInf; },
          "obstacle.stiffness must be finite and non-negative, got -inf", "obstacle"),
      field_case<Obstacle>(
          "damping", [](Obstacle& o) { o.damping = -1e300; },
          "obstacle.damping must be finite and non-negative, got -1e+300", "obstacle"),
  });
  Obstacle bad{};
  bad.radius = -0.5;
  check_cases({
      {"second bar", [bad] { nsforce::Environment(true, nsforce::Wall{}, {Obstacle{}, bad}); },
       "obstacles[1].radius must be positive and finite, got -0.5"},
      {"wall of the environment",
       [] {
         nsforce::Wall wall{};
         wall.damping = -2.0;
         nsforce::Environment(true, wall, {});
       },
       "wall.damping must be finite and non-negative, got -2"},
  });
  nsforce::Wall ignored{};
  ignored.y = kNan;
  CHECK_NOTHROW(nsforce::Environment(false, ignored, {}));  // no wall: its fields are not used
}

TEST(validation, gains_show_the_matrix_and_why) {
  using nsforce::ControllerGains;
  check_cases({
      field_case<ControllerGains>(
          "kp indefinite", [](ControllerGains& g) { g.kp << 1.0, 0.0, 0.0, -1.0; },
          "gains.kp must be symmetric positive semi-definite, got [[1, 0], [0, -1]] "
          "(eigenvalues -1, 1)",
          "gains"),
      field_case<ControllerGains>(
          "kv not symmetric", [](ControllerGains& g) { g.kv << 1.0, 2.0, 3.0, 1.0; },
          "gains.kv must be symmetric positive definite, got [[1, 2], [3, 1]] "
          "(not symmetric: 2 != 3)",
          "gains"),
      field_case<ControllerGains>(
          "kv singular", [](ControllerGains& g) { g.kv.setZero(); },
          "gains.kv must be symmetric positive definite, got [[0, 0], [0, 0]] (eigenvalues 0, 0)",
          "gains"),
      field_case<ControllerGains>(
          "kf non-finite", [](ControllerGains& g) { g.kf(1, 1) = kNan; },
          "gains.kf must be finite, got [[0, 0], [0, nan]]", "gains"),
      field_case<ControllerGains>(
          "kn", [](ControllerGains& g) { g.kn = -0.5; },
          "gains.kn must be finite and >= 0, got -0.5", "gains"),
  });
}

TEST(validation, secondary_task_names_each_field) {
  using nsforce::SecondaryTask;
  check_cases({
      field_case<SecondaryTask>(
          "w_tau", [](SecondaryTask& s) { s.torque_weight = -1.0; },
          "secondary.w_tau must be finite and non-negative, got -1", "secondary"),
      field_case<SecondaryTask>(
          "w_man", [](SecondaryTask& s) { s.manipulability_weight = kNan; },
          "secondary.w_man must be finite and non-negative, got nan", "secondary"),
      field_case<SecondaryTask>(
          "k_o", [](SecondaryTask& s) { s.step = -0.002; },
          "secondary.k_o must be finite and non-negative, got -0.002", "secondary"),
      field_case<SecondaryTask>(
          "force", [](SecondaryTask& s) { s.force(0) = kNan; },
          "secondary.force[0] must be finite, got nan", "secondary"),
  });
}

TEST(validation, controller_options_name_each_field_and_index) {
  using Options = nsforce::ControllerOptions<4>;
  check_cases({
      field_case<Options>(
          "inverse", [](Options& o) { o.inverse = static_cast<nsforce::InverseType>(7); },
          "inverse must be dynamically_consistent (0) or moore_penrose (1), got 7", ""),
      field_case<Options>(
          "null_space_law",
          [](Options& o) { o.null_space_law = static_cast<nsforce::NullSpaceLaw>(3); },
          "null_space_law must be velocity (0), posture (1) or none (2), got 3", ""),
      field_case<Options>(
          "safe_mode", [](Options& o) { o.safe_mode = static_cast<nsforce::SafeMode>(9); },
          "safe_mode must be zero (0), damping (1) or hold (2), got 9", ""),
      field_case<Options>(
          "control_period", [](Options& o) { o.control_period = 0.0; },
          "control_period must be positive and finite, got 0", ""),
      field_case<Options>(
          "posture", [](Options& o) { o.posture(3) = kInf; }, "posture[3] must be finite, got inf",
          ""),
      field_case<Options>(
          "posture_stiffness", [](Options& o) { o.posture_stiffness = -20.0; },
          "posture_stiffness must be finite and non-negative, got -20", ""),
      field_case<Options>(
          "posture_damping", [](Options& o) { o.posture_damping = kNan; },
          "posture_damping must be finite and non-negative, got nan", ""),
      field_case<Options>(
          "singularity_warning", [](Options& o) { o.singularity_warning = 1.0; },
          "singularity_warning must be in [0, 1), got 1", ""),
      field_case<Options>(
          "regularization_onset", [](Options& o) { o.regularization_onset = 0.06; },
          "regularization_onset must be in [0, singularity_warning], got 0.06", ""),
      field_case<Options>(
          "safe_damping", [](Options& o) { o.safe_damping = -1.0; },
          "safe_damping must be finite and non-negative, got -1", ""),
      field_case<Options>(
          "hold_cycles", [](Options& o) { o.hold_cycles = -1; },
          "hold_cycles must be non-negative, got -1", ""),
      field_case<Options>(
          "torque_limit", [](Options& o) { o.torque_limit(2) = 0.0; },
          "torque_limit[2] must be positive (inf = off), got 0", ""),
      field_case<Options>(
          "torque_rate_limit", [](Options& o) { o.torque_rate_limit(0) = -5.0; },
          "torque_rate_limit[0] must be positive (inf = off), got -5", ""),
      field_case<Options>(
          "input_limits", [](Options& o) { o.input_limits.force = 0.0; },
          "input_limits.force must be positive, got 0", ""),
      field_case<Options>(
          "named", [](Options& o) { o.hold_cycles = -1; },
          "options.hold_cycles must be non-negative, got -1", "options"),
  });
}

TEST(validation, input_limits_name_each_field) {
  using nsforce::InputLimits;
  check_cases({
      field_case<InputLimits>(
          "joint_angle", [](InputLimits& l) { l.joint_angle = 0.0; },
          "input_limits.joint_angle must be positive, got 0", "input_limits"),
      field_case<InputLimits>(
          "joint_velocity", [](InputLimits& l) { l.joint_velocity = -1.0; },
          "input_limits.joint_velocity must be positive, got -1", "input_limits"),
      field_case<InputLimits>(
          "position", [](InputLimits& l) { l.position = kNan; },
          "input_limits.position must be positive, got nan", "input_limits"),
      field_case<InputLimits>(
          "velocity", [](InputLimits& l) { l.velocity = -kInf; },
          "input_limits.velocity must be positive, got -inf", "input_limits"),
      field_case<InputLimits>(
          "acceleration", [](InputLimits& l) { l.acceleration = 0.0; },
          "input_limits.acceleration must be positive, got 0", "input_limits"),
      field_case<InputLimits>(
          "force", [](InputLimits& l) { l.force = -1e6; },
          "input_limits.force must be positive, got -1e+06", "input_limits"),
  });
}

TEST(validation, task_path_names_each_field) {
  using nsforce::TaskPath;
  check_cases({
      field_case<TaskPath>(
          "x_start", [](TaskPath& p) { p.x_start = kNan; }, "path.x_start must be finite, got nan",
          "path"),
      field_case<TaskPath>(
          "x_end", [](TaskPath& p) { p.x_end = kInf; }, "path.x_end must be finite, got inf",
          "path"),
      field_case<TaskPath>(
          "y", [](TaskPath& p) { p.y = kNan; }, "path.y must be finite, got nan", "path"),
      field_case<TaskPath>(
          "speed", [](TaskPath& p) { p.speed = 0.0; },
          "path.speed must be positive and finite, got 0", "path"),
      field_case<TaskPath>(
          "ramp_time", [](TaskPath& p) { p.ramp_time = -0.15; },
          "path.ramp_time must be finite and non-negative, got -0.15", "path"),
      field_case<TaskPath>(
          "wait", [](TaskPath& p) { p.wait = -1.0; },
          "path.wait must be finite and non-negative, got -1", "path"),
      field_case<TaskPath>(
          "hold", [](TaskPath& p) { p.hold = kNan; },
          "path.hold must be finite and non-negative, got nan", "path"),
      field_case<TaskPath>(
          "force", [](TaskPath& p) { p.force(1) = kInf; }, "path.force[1] must be finite, got inf",
          "path"),
      field_case<TaskPath>(
          "ramps longer than the path", [](TaskPath& p) { p.ramp_time = 2.0; },
          "path.ramp_time must be at most |x_end - x_start| / speed = 1.3333333333333333, got 2",
          "path"),
  });
}

TEST(validation, simulation_and_initial_pose_settings_name_each_field) {
  using nsforce::InitialPoseSettings;
  using nsforce::SimulationSettings;
  check_cases({
      field_case<SimulationSettings>(
          "duration", [](SimulationSettings& s) { s.duration = -1.0; },
          "settings.duration must be finite and non-negative, got -1", "settings"),
      field_case<SimulationSettings>(
          "control_period", [](SimulationSettings& s) { s.control_period = kNan; },
          "settings.control_period must be positive and finite, got nan", "settings"),
      field_case<SimulationSettings>(
          "max_joint_speed", [](SimulationSettings& s) { s.max_joint_speed = 0.0; },
          "settings.max_joint_speed must be positive and finite, got 0", "settings"),
      field_case<SimulationSettings>(
          "metrics_start", [](SimulationSettings& s) { s.metrics_start = kInf; },
          "settings.metrics_start must be finite, got inf", "settings"),
      field_case<InitialPoseSettings>(
          "gain", [](InitialPoseSettings& s) { s.gain = 0.0; },
          "initial.gain must be positive and finite, got 0", "initial"),
      field_case<InitialPoseSettings>(
          "tolerance", [](InitialPoseSettings& s) { s.tolerance = -1e-7; },
          "initial.tolerance must be positive and finite, got -1e-07", "initial"),
      field_case<InitialPoseSettings>(
          "max_iterations", [](InitialPoseSettings& s) { s.max_iterations = 0; },
          "initial.max_iterations must be at least 1, got 0", "initial"),
  });
}

TEST(validation, constructions_and_runs_name_what_they_check) {
  const auto robot = nsforce::PlanarRobot<4>::paper();
  check_cases({
      {"controller gains",
       [&robot] {
         nsforce::ControllerGains gains{};
         gains.kn = kNan;
         nsforce::Controller<4>(robot, gains, nsforce::SecondaryTask{});
       },
       "gains.kn must be finite and >= 0, got nan"},
      {"controller options",
       [&robot] {
         nsforce::ControllerOptions<4> options{};
         options.torque_limit(1) = 0.0;
         nsforce::Controller<4>(robot, nsforce::ControllerGains{}, nsforce::SecondaryTask{},
                                options);
       },
       "torque_limit[1] must be positive (inf = off), got 0"},
      {"plant step", [&robot] { nsforce::Plant<4>(robot, nsforce::Environment{}, -1e-4); },
       "dt must be positive and finite, got -1e-04"},
      {"decimation", [] { nsforce::control_decimation(1.5e-3, 1e-3); },
       "control_period must be a whole multiple of the plant step dt = 0.001, got 0.0015"},
      {"run settings",
       [] {
         nsforce::SimulationSettings settings{};
         settings.control_period = 2.5e-4;
         nsforce::checked_decimation(nsforce::TaskPath{}, settings, 1e-4);
       },
       "settings.control_period must be a whole multiple of the plant step dt = 1e-04, got "
       "0.00025"},
      {"initial-pose settings",
       [&robot] {
         nsforce::InitialPoseSettings settings{};
         settings.gain = -1.0;
         nsforce::initial_pose(robot, nsforce::SecondaryTask{}, nsforce::Vector2(0.3, 0.5),
                               nsforce::VectorN<4>(nsforce::VectorN<4>::Constant(0.3)), settings);
       },
       "initial.gain must be positive and finite, got -1"},
  });
}

}  // namespace
