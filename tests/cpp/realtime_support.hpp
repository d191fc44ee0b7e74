// Shared fixtures of the real-time checks (test_realtime_alloc.cpp, test_realtime_input.cpp,
// test_realtime_limits.cpp): the paper robot at the paper's start pose, one valid controller input
// and a way to address every input component, and a contact environment; the invalid values and
// the bitwise comparison of torques come from bit_checks.hpp.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "bit_checks.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/types.hpp"

namespace nsforce_realtime {

/// The arm's joint count: the paper's four.
inline constexpr int kJoints = 4;
/// The joint count the checks compile for: 4, or the runtime count (kRuntimeJoints) when the
/// file that includes this defines NSFORCE_REALTIME_RUNTIME_JOINTS (the allocation checks run
/// for both).
#ifdef NSFORCE_REALTIME_RUNTIME_JOINTS
inline constexpr int kCompiledJoints = nsforce::kRuntimeJoints;
#else
inline constexpr int kCompiledJoints = kJoints;
#endif

using Vector = nsforce::VectorN<kCompiledJoints>;
using Vector2 = nsforce::Vector2;
using Robot = nsforce::PlanarRobot<kCompiledJoints>;
using Controller = nsforce::Controller<kCompiledJoints>;
using Options = nsforce::ControllerOptions<kCompiledJoints>;
using Command = nsforce::ControlCommand<kCompiledJoints>;
using Plant = nsforce::Plant<kCompiledJoints>;
using nsforce::SafeMode;
using nsforce::Status;

inline Vector vector_of(double a, double b, double c, double d);

/// The paper's robot (PlanarRobot<4>::paper(), built from its parameters for any compiled count).
inline Robot paper_robot() {
  return Robot::uniform_rods(Vector::Constant(kJoints, 0.25), vector_of(1.0, 0.8, 0.6, 0.5));
}

inline Vector vector_of(double a, double b, double c, double d) {
  Vector v(kJoints);
  v << a, b, c, d;
  return v;
}

/// The paper scenario's start pose (nf.paper_scenario().initial_q): TCP at (-0.35, 0.651) m,
/// 1 mm into the wall at y = 0.65, at the optimum of the secondary task; J H^-1 J^T well
/// conditioned (ratio above 0.1).
inline Vector start_pose() {
  return vector_of(2.9200200124454767, -0.3086646349341757, -1.0023856995322444,
                   -0.5347338038141018);
}

/// The gains, secondary task and options used unless a check says otherwise: the defaults, with
/// limits off.
inline Controller paper_controller(const Options& options = Options(kJoints)) {
  return Controller(paper_robot(), nsforce::ControllerGains{}, nsforce::SecondaryTask{}, options);
}

/// One input of Controller::step(q, dq, reference, measured_force).
struct Inputs {
  Vector q = Vector::Zero(kJoints);
  Vector dq = Vector::Zero(kJoints);
  nsforce::TaskReference reference{};
  Vector2 measured_force = Vector2::Zero();
};

/// A valid input at the start pose: every joint moving, every reference field non-zero, the
/// measured force 1 N off the desired one. Every field matters to the torque (so a change of any
/// component changes it).
inline Inputs nominal_inputs() {
  Inputs in;
  in.q = start_pose();
  in.dq = vector_of(0.3, -0.2, 0.25, -0.15);
  const Vector2 tcp = paper_robot().tcp_position(in.q);
  in.reference.position = tcp + Vector2(0.002, -0.001);
  in.reference.velocity = Vector2(0.05, 0.01);
  in.reference.acceleration = Vector2(0.2, -0.1);
  in.reference.force = Vector2(0.5, 10.0);
  in.measured_force = Vector2(0.3, 9.0);
  return in;
}

inline const Command& step(Controller& controller, const Inputs& in) {
  return controller.step(in.q, in.dq, in.reference, in.measured_force);
}

/// The input fields of step(), each component addressable by (field, index).
enum class Field : int { q, dq, position, velocity, acceleration, force, measured_force };

inline constexpr Field kFields[] = {Field::q,
                                    Field::dq,
                                    Field::position,
                                    Field::velocity,
                                    Field::acceleration,
                                    Field::force,
                                    Field::measured_force};

inline const char* field_name(Field field) {
  switch (field) {
    case Field::q:
      return "q";
    case Field::dq:
      return "dq";
    case Field::position:
      return "reference.position";
    case Field::velocity:
      return "reference.velocity";
    case Field::acceleration:
      return "reference.acceleration";
    case Field::force:
      return "reference.force";
    case Field::measured_force:
      return "measured_force";
  }
  return "?";
}

inline int field_size(Field field) {
  return (field == Field::q || field == Field::dq) ? kJoints : 2;
}

/// The `index`-th component of `field` in `in`.
inline double& component(Inputs& in, Field field, int index) {
  switch (field) {
    case Field::q:
      return in.q(index);
    case Field::dq:
      return in.dq(index);
    case Field::position:
      return in.reference.position(index);
    case Field::velocity:
      return in.reference.velocity(index);
    case Field::acceleration:
      return in.reference.acceleration(index);
    case Field::force:
      return in.reference.force(index);
    case Field::measured_force:
      break;
  }
  return in.measured_force(index);
}

/// Every (field, index) of an input: 4 + 4 + 2 * 5 = 18 components.
struct FieldComponent {
  Field field;
  int index;
};

inline std::vector<FieldComponent> all_components() {
  std::vector<FieldComponent> components;
  for (const Field field : kFields) {
    for (int i = 0; i < field_size(field); ++i) components.push_back({field, i});
  }
  return components;
}

/// Safe-torque expectations of the checks, written from the documentation (README "Real-time
/// use"), not from the implementation: `-safe_damping * dq_last`, evaluated element by element.
inline Vector damping_torque(double safe_damping, const Vector& last_valid_velocity) {
  Vector torque(kJoints);
  for (int i = 0; i < kJoints; ++i) torque(i) = -safe_damping * last_valid_velocity(i);
  return torque;
}

/// The wall of the paper (the start pose's TCP is 1 mm into it) and a bar pressing 5 mm into the
/// middle of link 2 at the start pose: both contacts are active there.
inline nsforce::Environment contact_environment() {
  const Robot robot = paper_robot();
  const auto joints = robot.joint_positions(start_pose());
  const Vector2 start = joints.row(1).transpose();
  const Vector2 end = joints.row(2).transpose();
  const Vector2 along = (end - start).normalized();
  const Vector2 normal(-along(1), along(0));
  nsforce::Obstacle bar;
  bar.radius = 0.02;
  bar.center = 0.5 * (start + end) + (bar.radius - 0.005) * normal;
  return nsforce::Environment(true, nsforce::Wall{}, {bar});
}

}  // namespace nsforce_realtime
