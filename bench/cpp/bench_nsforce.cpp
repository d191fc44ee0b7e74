// nsforce C++ benchmarks (issue 5): the paper's arm, PlanarRobot<4>::paper(), and the Franka Panda,
// SpatialRobot<7>::panda() (group "panda": compute() and its terms one by one, and the 6-D pose
// task's controller step RobotTaskController<SpatialRobot, 7, 6>::step() (pose_law), against the
// same Panda built in Pinocchio by bench_pinocchio_panda.cpp and the same law on its terms).
//
// nsforce side: the dynamics (compute: H, C, g, J, Jdot in one call; and each convenience
// function), Decomposition<4>::compute, secondary_task_terms, Controller<4>::step with the paper's
// defaults, a basic operational-space step, Plant<4>::step (RK4) contact-free and with the wall and
// a bar in contact, and the whole paper scenario through simulate(). Peers (bench_pinocchio.cpp,
// bench_mujoco.cpp) are compiled in when enabled and run in the same process: the same states, the
// rounds interleaved, their results compared for agreement (1e-10 relative) before any timing.
//
//   nsforce_bench [--json FILE] [--filter REGEX] [--min-time S] [--repetitions R] ... (--help)
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "bench_common.hpp"
#include "bench_spatial.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/drive.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/friction.hpp"
#include "nsforce/initial_pose.hpp"
#include "nsforce/low_pass_filter.hpp"
#include "nsforce/metrics.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/robot_task_model.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce_bench_build_info.hpp"
#include "reference_law.hpp"
#include "timing.hpp"

namespace nsforce_bench {
namespace {

using Robot = nsforce::PlanarRobot<kJoints>;
constexpr double kTolerance = 1e-10;
constexpr std::size_t kStateCount = 64;  // a power of two: inputs cycle with i & 63
constexpr std::uint64_t kSeed = 20240605;

// ---- Inputs -------------------------------------------------------------------------------------

/// SplitMix64: the same numbers with every compiler and standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  double uniform(double low, double high) {
    return low + (high - low) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
  }

 private:
  std::uint64_t state_;
};

ArmParameters parameters_of(const Robot& robot) {
  ArmParameters arm;
  arm.lengths = robot.lengths();
  arm.masses = robot.masses();
  arm.com_distances = robot.com_distances();
  arm.inertias = robot.inertias();
  arm.gravity = robot.gravity();
  return arm;
}

/// The paper's settings (docs/method.md#defaults; nsforce.scenarios.paper_scenario()).
struct PaperSettings {
  Robot robot = Robot::paper();
  nsforce::TaskPath path{};
  nsforce::ControllerGains gains{};
  nsforce::SecondaryTask secondary{};
  nsforce::ControllerOptions<kJoints> options{};
  nsforce::Wall wall{};
  nsforce::Obstacle bar{};
  double plant_dt = nsforce::kDefaultPlantStep;
  double control_rate = 1000.0;

  PaperSettings() {
    secondary.force = path.force;  // the torque cost uses F_d (docs/method.md#equations)
    options.control_period = 1.0 / control_rate;
  }
  nsforce::Environment environment() const { return nsforce::Environment(true, wall, {bar}); }
};

LawSettings law_settings(const PaperSettings& paper) {
  LawSettings law;
  law.kp = paper.gains.kp;
  law.kv = paper.gains.kv;
  law.kf = paper.gains.kf;
  law.kn = paper.gains.kn;
  law.torque_weight = paper.secondary.torque_weight;
  law.manipulability_weight = paper.secondary.manipulability_weight;
  law.step = paper.secondary.step;
  law.secondary_force = paper.secondary.force;
  law.osc_damping = paper.options.posture_damping;
  return law;
}

/// Smallest over largest eigenvalue of a symmetric positive semi-definite 2 x 2 matrix.
double eigen_ratio(const Mat2& m) {
  const Eigen::SelfAdjointEigenSolver<Mat2> solver(m);
  const Vec2 values = solver.eigenvalues();
  return values(1) > 0.0 ? std::max(0.0, values(0)) / values(1) : 0.0;
}

/// kStateCount seeded states away from singularities (both J H^-1 J^T and J J^T have an eigenvalue
/// ratio >= 0.1, so no regularisation or warning is involved), with a reference near the TCP.
std::vector<State> make_states(const PaperSettings& paper) {
  Random random(kSeed);
  std::vector<State> states;
  nsforce::RobotData<kJoints> data;
  nsforce::Decomposition<kJoints> decomposition;
  const double pi = 3.14159265358979323846;
  while (states.size() < kStateCount) {
    State s;
    s.q(0) = random.uniform(-pi, pi);
    for (int i = 1; i < kJoints; ++i) s.q(i) = random.uniform(-2.4, 2.4);
    for (int i = 0; i < kJoints; ++i) s.dq(i) = random.uniform(-2.0, 2.0);
    for (int i = 0; i < kJoints; ++i) s.tau(i) = random.uniform(-1.5, 1.5);
    paper.robot.compute(s.q, s.dq, data);
    if (decomposition.compute(data) != nsforce::Status::ok) continue;
    if (decomposition.task_conditioning() < 0.1) continue;
    if (eigen_ratio(data.jacobian * data.jacobian.transpose()) < 0.1) continue;
    s.input.position =
        data.tcp_position + Vec2(random.uniform(-0.02, 0.02), random.uniform(-0.02, 0.02));
    s.input.velocity = Vec2(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3));
    s.input.acceleration = Vec2(random.uniform(-2.0, 2.0), random.uniform(-2.0, 2.0));
    s.input.force = paper.path.force;
    s.input.measured_force =
        paper.path.force + Vec2(random.uniform(-1.0, 1.0), random.uniform(-3.0, 3.0));
    states.push_back(s);
  }
  return states;
}

nsforce::TaskReference reference_of(const LawInput& in) {
  nsforce::TaskReference ref;
  ref.position = in.position;
  ref.velocity = in.velocity;
  ref.acceleration = in.acceleration;
  ref.force = in.force;
  return ref;
}

/// nsforce's values at every state of `model` (the agreement check's reference).
std::vector<Expected> expected_values(const Robot& robot, const PaperSettings& paper,
                                      const LawSettings& law, const std::vector<State>& states) {
  std::vector<Expected> out;
  nsforce::RobotData<kJoints> data;
  nsforce::Controller<kJoints> controller(robot, paper.gains, paper.secondary, paper.options);
  nsforce::Plant<kJoints> plant(robot, nsforce::Environment(), paper.plant_dt);
  for (const State& s : states) {
    Expected e;
    robot.compute(s.q, s.dq, data);
    e.mass_matrix = data.mass_matrix;
    e.coriolis_matrix = data.coriolis_matrix;
    e.mass_matrix_dot = data.coriolis_matrix + data.coriolis_matrix.transpose();
    e.coriolis_times_dq = data.coriolis_matrix * s.dq;
    e.gravity_torque = data.gravity_torque;
    e.jacobian = data.jacobian;
    e.jacobian_dot = data.jacobian_dot;
    e.jacobian_dot_times_dq = data.jacobian_dot * s.dq;
    e.tcp_position = data.tcp_position;
    const auto derivatives = robot.jacobian_derivatives(s.q);
    for (int k = 0; k < kJoints; ++k) {
      e.jacobian_derivatives[static_cast<std::size_t>(k)] =
          derivatives[static_cast<std::size_t>(k)];
    }
    e.forward_dynamics = robot.forward_dynamics(s.q, s.dq, s.tau);
    controller.reset();
    const auto& command = controller.step(s.q, s.dq, reference_of(s.input), s.input.measured_force);
    if (command.status != nsforce::Status::ok) {
      throw std::runtime_error("a benchmark state gave controller status " +
                               std::to_string(static_cast<unsigned>(command.status)));
    }
    e.full_torque = command.torque;
    e.null_space_velocity = command.null_space_velocity;
    e.null_space_acceleration = command.null_space_acceleration;
    e.osc_torque =
        basic_osc_step<kJoints>(data.mass_matrix, e.coriolis_times_dq + data.gravity_torque,
                                data.jacobian, data.jacobian_dot, data.tcp_position, s.dq, s.input,
                                law);
    e.next_q = s.q;
    e.next_dq = s.dq;
    plant.step(e.next_q, e.next_dq, s.tau);
    out.push_back(e);
  }
  return out;
}

/// Self-consistency of nsforce's own law pieces (its full law against the reference law fed with
/// nsforce's model quantities): separates a model disagreement from a law disagreement.
void check_reference_law(const Robot& robot, const ModelCase& model, const LawSettings& law,
                         Agreement& agreement) {
  nsforce::RobotData<kJoints> data;
  for (std::size_t i = 0; i < model.states.size(); ++i) {
    const State& s = model.states[i];
    const Expected& e = model.expected[i];
    robot.compute(s.q, s.dq, data);
    ModelQuantities<kJoints> m;
    m.mass_matrix = data.mass_matrix;
    m.coriolis_matrix = data.coriolis_matrix;
    m.gravity_torque = data.gravity_torque;
    m.jacobian = data.jacobian;
    m.jacobian_dot = data.jacobian_dot;
    m.tcp_position = data.tcp_position;
    // d/dt dJ/dq_k by a central difference along dq (the reference law's only use of it here).
    const double h = 1e-6;
    const auto plus = robot.jacobian_derivatives(s.q + h * s.dq);
    const auto minus = robot.jacobian_derivatives(s.q - h * s.dq);
    for (std::size_t k = 0; k < static_cast<std::size_t>(kJoints); ++k) {
      m.jacobian_derivatives[k] = e.jacobian_derivatives[k];
      m.jacobian_derivative_rates[k] = (plus[k] - minus[k]) / (2.0 * h);
    }
    FullLawResult<kJoints> result;
    full_law<kJoints>(m, s.dq, s.input, law, result);
    const int state = static_cast<int>(i);
    agreement.record("full-law torque, reference law (FD rate)", "nsforce", model.label, state,
                     relative_difference(result.torque, e.full_torque), false,
                     "reference_law.hpp on nsforce's model; d/dt dJ/dq by central difference");
    agreement.record("phid, reference law", "nsforce", model.label, state,
                     relative_difference(result.null_space_velocity, e.null_space_velocity), false);
  }
}

// ---- The paper scenario
// ---------------------------------------------------------------------------

struct Scenario {
  PaperSettings paper{};
  nsforce::VectorN<kJoints> q0 = nsforce::VectorN<kJoints>::Zero();
  int initial_pose_iterations = 0;
  nsforce::SimulationSettings settings{};
  std::unique_ptr<nsforce::Controller<kJoints>> controller;
  std::unique_ptr<nsforce::Plant<kJoints>> plant;
  nsforce::SimulationLog<kJoints> log{};
};

/// Builds the paper scenario as nsforce.paper_scenario() does (initial pose included) and runs it.
std::shared_ptr<Scenario> paper_scenario() {
  auto scenario = std::make_shared<Scenario>();
  PaperSettings& p = scenario->paper;
  // The initial pose: at the optimum of the secondary task on the start of the path.
  const Vec2 start(p.path.x_start, p.wall.y + std::max(0.0, p.path.force(1)) / p.wall.stiffness);
  nsforce::VectorN<kJoints> seed;
  seed << 1.2, 0.9, -0.6, -0.9;
  const auto pose = nsforce::initial_pose(p.robot, p.secondary, start, seed);
  if (!pose.converged) throw std::runtime_error(std::string("initial pose: ") + pose.message);
  scenario->q0 = pose.q;
  scenario->initial_pose_iterations = pose.iterations;
  p.options.posture = pose.q;
  scenario->settings.duration = p.path.duration();
  scenario->settings.control_period = p.options.control_period;
  scenario->controller =
      std::make_unique<nsforce::Controller<kJoints>>(p.robot, p.gains, p.secondary, p.options);
  scenario->plant = std::make_unique<nsforce::Plant<kJoints>>(p.robot, p.environment(), p.plant_dt);
  const nsforce::VectorN<kJoints> at_rest = nsforce::VectorN<kJoints>::Zero();
  nsforce::simulate(*scenario->controller, *scenario->plant, p.path, scenario->q0, at_rest,
                    scenario->settings, scenario->log);
  return scenario;
}

/// States of the paper run with both the wall and the bar in contact (with the logged torque).
std::vector<State> contact_states(const Scenario& scenario, std::size_t wanted) {
  nsforce::Plant<kJoints> probe(scenario.paper.robot, scenario.paper.environment(),
                                scenario.paper.plant_dt);
  std::vector<State> candidates;
  const auto& log = scenario.log;
  for (Eigen::Index r = 0; r < static_cast<Eigen::Index>(log.samples); ++r) {
    State s;
    s.q = log.q.row(r).transpose();
    s.dq = log.dq.row(r).transpose();
    s.tau = log.torque.row(r).transpose();
    const auto& contacts = probe.contacts(s.q, s.dq);
    if (contacts.wall_contact && contacts.obstacle_contact) candidates.push_back(s);
  }
  std::size_t count = 1;
  while (count * 2 <= std::min(wanted, candidates.size())) count *= 2;
  std::vector<State> chosen;
  if (candidates.empty()) return chosen;
  for (std::size_t k = 0; k < count; ++k) {
    chosen.push_back(candidates[k * candidates.size() / count]);
  }
  return chosen;
}

// ---- nsforce benchmarks
// -----------------------------------------------------------------------------

struct NsforceBench {
  PaperSettings paper{};
  LawSettings law{};
  std::vector<State> states;
  std::vector<State> contacts;
  std::vector<nsforce::RobotData<kJoints>> data_per_state;
  nsforce::RobotData<kJoints> data{};
  nsforce::Decomposition<kJoints> decomposition{};
  nsforce::SecondaryTaskTerms<kJoints> terms{};
  std::unique_ptr<nsforce::Controller<kJoints>> controller;
  /// The real robot's controller side: its model with the drive's reflected motor inertia, the
  /// force filter (500 Hz), the friction compensator and the drive's motor map.
  std::unique_ptr<nsforce::Controller<kJoints>> real_controller;
  std::unique_ptr<nsforce::LowPassFilter<2>> force_filter;
  nsforce::FrictionCompensator<kJoints> compensator{};
  nsforce::DriveParameters<kJoints> drive{};
  std::unique_ptr<nsforce::Plant<kJoints>> free_plant;
  std::unique_ptr<nsforce::Plant<kJoints>> contact_plant;
  std::vector<nsforce::TaskReference> references;
};

void register_nsforce(Runner& runner, const std::shared_ptr<NsforceBench>& b,
                      const std::shared_ptr<Scenario>& scenario) {
  const std::size_t mask = b->states.size() - 1;
  const std::size_t contact_mask = b->contacts.size() - 1;
  auto state = [b, mask](std::size_t i) -> const State& { return b->states[i & mask]; };

  runner.add("dynamics", "all_terms", "nsforce",
             "PlanarRobot<4>::compute(q, dq, data): x, J, Jdot, H, C, g in one call",
             [b, state](std::size_t i) {
               const State& s = state(i);
               do_not_optimize(b->paper.robot.compute(s.q, s.dq, b->data));
             });
  runner.add("dynamics", "kinematics", "nsforce",
             "PlanarRobot<4>::compute_kinematics(q, dq, data): x, J, Jdot",
             [b, state](std::size_t i) {
               const State& s = state(i);
               b->paper.robot.compute_kinematics(s.q, s.dq, b->data);
               do_not_optimize(b->data);
             });
  runner.add("dynamics", "dynamics_from_kinematics", "nsforce",
             "PlanarRobot<4>::compute_dynamics(data): H, C, g from a filled kinematic part",
             [b, mask](std::size_t i) {
               nsforce::RobotData<kJoints>& d = b->data_per_state[i & mask];
               b->paper.robot.compute_dynamics(d);
               do_not_optimize(d);
             });
  runner.add("dynamics", "mass_matrix", "nsforce",
             "PlanarRobot<4>::mass_matrix(q) (computes every term, returns H)",
             [b, state](std::size_t i) {
               do_not_optimize(b->paper.robot.mass_matrix(state(i).q));
             });
  runner.add("dynamics", "coriolis_matrix", "nsforce", "PlanarRobot<4>::coriolis_matrix(q, dq)",
             [b, state](std::size_t i) {
               const State& s = state(i);
               do_not_optimize(b->paper.robot.coriolis_matrix(s.q, s.dq));
             });
  runner.add("dynamics", "gravity_torque", "nsforce", "PlanarRobot<4>::gravity_torque(q)",
             [b, state](std::size_t i) {
               do_not_optimize(b->paper.robot.gravity_torque(state(i).q));
             });
  runner.add("dynamics", "jacobian", "nsforce", "PlanarRobot<4>::jacobian(q) (TCP, 2 x 4)",
             [b, state](std::size_t i) { do_not_optimize(b->paper.robot.jacobian(state(i).q)); });
  runner.add("dynamics", "jacobian_dot", "nsforce", "PlanarRobot<4>::jacobian_dot(q, dq)",
             [b, state](std::size_t i) {
               const State& s = state(i);
               do_not_optimize(b->paper.robot.jacobian_dot(s.q, s.dq));
             });
  runner.add("dynamics", "jacobian_derivatives", "nsforce",
             "PlanarRobot<4>::jacobian_derivatives(q): dJ/dq_k, k = 1..4",
             [b, state](std::size_t i) {
               do_not_optimize(b->paper.robot.jacobian_derivatives(state(i).q));
             });
  runner.add("dynamics", "forward_dynamics", "nsforce",
             "PlanarRobot<4>::forward_dynamics(q, dq, tau): compute + LLT solve",
             [b, state](std::size_t i) {
               const State& s = state(i);
               do_not_optimize(b->paper.robot.forward_dynamics(s.q, s.dq, s.tau));
             });
  runner.add("decomposition", "compute", "nsforce",
             "Decomposition<4>::compute(data, dynamically_consistent, onset 3e-2)",
             [b, mask](std::size_t i) {
               const nsforce::RobotData<kJoints>& d = b->data_per_state[i & mask];
               do_not_optimize(
                   b->decomposition.compute(d, nsforce::InverseType::dynamically_consistent, 3e-2));
               do_not_optimize(b->decomposition);
             });
  runner.add("objectives", "secondary_task_terms", "nsforce",
             "secondary_task_terms(data, F_d, paper weights, with rate): psi and psi_dot",
             [b, mask](std::size_t i) {
               const nsforce::RobotData<kJoints>& d = b->data_per_state[i & mask];
               do_not_optimize(nsforce::secondary_task_terms(d, b->paper.secondary.force,
                                                             b->paper.secondary, true, b->terms));
               do_not_optimize(b->terms);
             });
  runner.add("controller", "full_step", "nsforce",
             "Controller<4>::step: paper defaults, velocity null-space law with the secondary task",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               const auto& command =
                   b->controller->step(s.q, s.dq, b->references[i & mask], s.input.measured_force);
               do_not_optimize(command);
             });
  runner.add(
      "controller", "real_robot_step", "nsforce",
      "the real robot's control step: LowPassFilter<2>::update of the force reading, "
      "Controller<4>::step (model with the reflected motor inertia), "
      "FrictionCompensator<4>::torque, the drive's motor map T^-T tau / r and its limit",
      [b, mask](std::size_t i) {
        const State& s = b->states[i & mask];
        b->force_filter->update(s.input.measured_force);
        const auto& command =
            b->real_controller->step(s.q, s.dq, b->references[i & mask], b->force_filter->output());
        Vec4 motor;
        b->drive.from_joint_torques(command.torque, motor);
        motor = motor.cwiseQuotient(b->drive.gear_ratio);
        Vec4 friction;
        b->compensator.torque(b->drive.gear_ratio.cwiseProduct(s.dq), friction);
        motor = (motor + friction).cwiseMax(-b->drive.torque_limit).cwiseMin(b->drive.torque_limit);
        do_not_optimize(motor);
      });
  runner.add(
      "controller", "basic_osc_step", "nsforce",
      "compute + basic OSC law (reference_law.hpp basic_osc_step)", [b, state](std::size_t i) {
        const State& s = state(i);
        const auto& d = b->paper.robot.compute(s.q, s.dq, b->data);
        const Vec4 bias = d.coriolis_matrix * s.dq + d.gravity_torque;
        do_not_optimize(basic_osc_step<kJoints>(d.mass_matrix, bias, d.jacobian, d.jacobian_dot,
                                                d.tcp_position, s.dq, s.input, b->law));
      });
  runner.add("plant", "rk4_step", "nsforce",
             "Plant<4>::step, RK4 dt 0.1 ms, no contact (empty environment)",
             [b, state](std::size_t i) {
               const State& s = state(i);
               Vec4 q = s.q;
               Vec4 dq = s.dq;
               do_not_optimize(b->free_plant->step(q, dq, s.tau));
               do_not_optimize(q);
               do_not_optimize(dq);
             });
  runner.add("plant", "rk4_step_two_contacts", "nsforce",
             "Plant<4>::step, RK4 dt 0.1 ms, wall and bar contacts active (paper run states)",
             [b, contact_mask](std::size_t i) {
               const State& s = b->contacts[i & contact_mask];
               Vec4 q = s.q;
               Vec4 dq = s.dq;
               do_not_optimize(b->contact_plant->step(q, dq, s.tau));
               do_not_optimize(q);
               do_not_optimize(dq);
             });
  runner.add("plant", "one_stage", "nsforce",
             "Plant<4>::acceleration (one RK4 stage: compute, contacts, LLT solve), no contact",
             [b, state](std::size_t i) {
               const State& s = state(i);
               Vec4 qdd;
               do_not_optimize(b->free_plant->acceleration(s.q, s.dq, s.tau, qdd));
               do_not_optimize(qdd);
             });
  runner.add("simulation", "paper_scenario", "nsforce",
             "simulate(): the paper scenario, 2.18 s, 21,833 RK4 steps, 2,184 controller steps",
             [scenario](std::size_t) {
               Scenario& sc = *scenario;
               const nsforce::VectorN<kJoints> at_rest = nsforce::VectorN<kJoints>::Zero();
               sc.controller->reset();
               nsforce::simulate(*sc.controller, *sc.plant, sc.paper.path, sc.q0, at_rest,
                                 sc.settings, sc.log);
               do_not_optimize(sc.log);
             });
}

// ---- The Franka Panda (SpatialRobot<7>)
// -----------------------------------------------------------

using Panda = nsforce::SpatialRobot<kPandaJoints>;
using PandaRuntime = nsforce::SpatialRobot<nsforce::kRuntimeJoints>;
using PoseController = nsforce::RobotTaskController<nsforce::SpatialRobot, kPandaJoints, 6>;
/// The same controller at the runtime joint count: the one the Python package's Controller runs.
using RuntimePoseController =
    nsforce::RobotTaskController<nsforce::SpatialRobot, nsforce::kRuntimeJoints, 6>;
constexpr std::uint64_t kPandaSeed = kSeed + 7;
constexpr std::uint64_t kPandaPoseSeed = kSeed + 8;

struct PandaBench {
  Panda robot = Panda::panda();
  PandaRuntime runtime_robot = PandaRuntime::panda();
  std::vector<SpatialState> states;
  std::vector<PandaRuntime::Vector> runtime_q;
  std::vector<PandaRuntime::Vector> runtime_dq;
  nsforce::SpatialRobotData<kPandaJoints> data{};
  nsforce::SpatialRobotData<nsforce::kRuntimeJoints> runtime_data{kPandaJoints};
  // The pose task (pose_law): its states, references, measured wrenches and controller.
  std::vector<SpatialState> pose_states;
  std::vector<nsforce::TaskReferenceOf<6>> pose_references;
  std::vector<Vec6> pose_wrenches;
  PoseLawSettings pose_settings{};
  std::unique_ptr<PoseController> pose_controller;
  std::vector<PandaRuntime::Vector> pose_runtime_q;
  std::vector<PandaRuntime::Vector> pose_runtime_dq;
  std::unique_ptr<RuntimePoseController> runtime_pose_controller;
};

/// kStateCount seeded states: q uniform within the Panda's joint limits, dq uniform in [-2, 2].
std::vector<SpatialState> make_panda_states(const Panda& robot) {
  Random random(kPandaSeed);
  std::vector<SpatialState> states(kStateCount);
  for (SpatialState& s : states) {
    for (int i = 0; i < kPandaJoints; ++i) {
      s.q(i) = random.uniform(robot.lower_limits()(i), robot.upper_limits()(i));
    }
    for (int i = 0; i < kPandaJoints; ++i) s.dq(i) = random.uniform(-2.0, 2.0);
  }
  return states;
}

/// kStateCount seeded states near the ready pose q_r = (0, -0.785, 0, -2.356, 0, 1.571, 0.785): q
/// uniform in q_r +- 0.3 rad, dq uniform in [-1, 1] rad/s (the pose task's conditioning stays
/// above its warning threshold there; check_pose_law() checks every step's status).
std::vector<SpatialState> make_pose_states() {
  Random random(kPandaPoseSeed);
  const Vec7 ready = (Vec7() << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785).finished();
  std::vector<SpatialState> states(kStateCount);
  for (SpatialState& s : states) {
    for (int i = 0; i < kPandaJoints; ++i) s.q(i) = ready(i) + random.uniform(-0.3, 0.3);
    for (int i = 0; i < kPandaJoints; ++i) s.dq(i) = random.uniform(-1.0, 1.0);
  }
  return states;
}

/// A pose reference near the TCP pose of each state (deterministic), with a wrench to track.
std::vector<PoseLawInput> make_pose_inputs(const Panda& robot,
                                           const std::vector<SpatialState>& states) {
  std::vector<PoseLawInput> inputs;
  nsforce::SpatialRobotData<kPandaJoints> data;
  for (std::size_t index = 0; index < states.size(); ++index) {
    robot.forward_kinematics(states[index].q, data);
    const double t = static_cast<double>(index);
    PoseLawInput in;
    in.position = data.tcp_position +
                  0.01 * Eigen::Vector3d(std::sin(1.3 * t), std::cos(0.7 * t), std::sin(2.1 * t));
    const Eigen::Vector3d turn =
        0.02 * Eigen::Vector3d(std::cos(1.1 * t), std::sin(0.5 * t), std::cos(1.7 * t));
    in.rotation = data.tcp_rotation * Eigen::AngleAxisd(turn.norm(), turn.normalized());
    for (int r = 0; r < 6; ++r) {
      const double u = static_cast<double>(r) + t;
      in.velocity(r) = 0.1 * std::sin(0.9 * u);
      in.acceleration(r) = 0.5 * std::cos(1.9 * u);
      in.measured_force(r) = 0.5 * std::sin(2.3 * u);
    }
    in.force << 0.0, 0.0, -10.0, 0.0, 0.0, 0.0;
    in.measured_force += in.force;
    inputs.push_back(in);
  }
  return inputs;
}

/// The pose law's gains kp, kv, kf (6 x 6) and kn.
nsforce::ControllerGainsOf<6> pose_gains(const PoseLawSettings& settings) {
  nsforce::ControllerGainsOf<6> gains;
  gains.kp = settings.kp;
  gains.kv = settings.kv;
  gains.kf = settings.kf;
  gains.kn = settings.kn;
  return gains;
}

/// The pose law's secondary task (w_tau, w_man, k_o, F).
nsforce::SecondaryTaskOf<6> pose_secondary(const PoseLawSettings& settings) {
  nsforce::SecondaryTaskOf<6> secondary;
  secondary.torque_weight = settings.torque_weight;
  secondary.manipulability_weight = settings.manipulability_weight;
  secondary.step = settings.step;
  secondary.force = settings.secondary_force;
  return secondary;
}

/// RobotTaskController<SpatialRobot, 7, 6> with the pose law's settings: pose_gains(),
/// pose_secondary(), pose_task_options() (the velocity null-space law, the dynamically consistent
/// inverse, the pose thresholds) and the characteristic length.
std::unique_ptr<PoseController> make_pose_controller(const Panda& robot,
                                                     const PoseLawSettings& settings) {
  return std::make_unique<PoseController>(robot, pose_gains(settings), pose_secondary(settings),
                                          nsforce::pose_task_options<kPandaJoints>(kPandaJoints),
                                          settings.characteristic_length);
}

/// The same at the runtime joint count (RuntimePoseController).
std::unique_ptr<RuntimePoseController> make_runtime_pose_controller(
    const PandaRuntime& robot, const PoseLawSettings& settings) {
  return std::make_unique<RuntimePoseController>(
      robot, pose_gains(settings), pose_secondary(settings),
      nsforce::pose_task_options<nsforce::kRuntimeJoints>(kPandaJoints),
      settings.characteristic_length);
}

nsforce::TaskReferenceOf<6> pose_reference(const PoseLawInput& in) {
  nsforce::TaskReferenceOf<6> reference;
  reference.position = in.position;
  reference.orientation = in.rotation;
  reference.velocity = in.velocity;
  reference.acceleration = in.acceleration;
  reference.force = in.force;
  return reference;
}

SpatialExpected spatial_expected(const Panda& robot,
                                 const nsforce::SpatialRobotData<kPandaJoints>& d) {
  SpatialExpected e;
  e.mass_matrix = d.mass_matrix;
  e.coriolis_matrix = d.coriolis_matrix;
  e.coriolis_torque = d.coriolis_torque;
  e.gravity_torque = d.gravity_torque;
  e.jacobian = d.jacobian;
  e.jacobian_dot = d.jacobian_dot;
  e.tcp_position = d.tcp_position;
  e.tcp_rotation = d.tcp_rotation;
  const auto derivatives = robot.jacobian_derivatives(d.joint_angles);
  for (std::size_t k = 0; k < static_cast<std::size_t>(kPandaJoints); ++k) {
    e.jacobian_derivatives[k] = derivatives[k];
  }
  return e;
}

/// nsforce's own Panda parameters (the validated joint table of SpatialRobot<7>::panda()), its
/// states and its terms there, for the Pinocchio Panda.
SpatialPeerContext panda_context(const PandaBench& b) {
  SpatialPeerContext context;
  context.label = "panda";
  for (const nsforce::SpatialJoint& joint : b.robot.joints()) {
    SpatialJointParameters p;
    p.origin_xyz = joint.origin_xyz;
    p.origin_rpy = joint.origin_rpy;
    p.axis = joint.axis;
    p.mass = joint.mass;
    p.com = joint.com;
    p.inertia = joint.inertia;
    context.arm.joints.push_back(p);
  }
  context.arm.tcp_xyz = b.robot.tcp().xyz;
  context.arm.tcp_rpy = b.robot.tcp().rpy;
  context.arm.gravity = b.robot.gravity();
  context.states = b.states;
  nsforce::SpatialRobotData<kPandaJoints> data;
  for (const SpatialState& s : b.states) {
    b.robot.compute(s.q, s.dq, data);
    context.expected.push_back(spatial_expected(b.robot, data));
  }
  context.state_mask = b.states.size() - 1;
  // The pose law: nsforce's step at each pose state (a fresh controller: no history).
  context.pose_states = b.pose_states;
  context.pose_inputs = make_pose_inputs(b.robot, b.pose_states);
  context.pose_settings = b.pose_settings;
  for (std::size_t i = 0; i < b.pose_states.size(); ++i) {
    const std::unique_ptr<PoseController> controller =
        make_pose_controller(b.robot, b.pose_settings);
    const SpatialState& s = b.pose_states[i];
    const PoseLawInput& in = context.pose_inputs[i];
    const auto& command = controller->step(s.q, s.dq, pose_reference(in), in.measured_force);
    PoseLawExpected e;
    e.torque = command.torque;
    e.null_space_velocity = command.null_space_velocity;
    e.null_space_acceleration = command.null_space_acceleration;
    context.pose_expected.push_back(e);
  }
  return context;
}

/// Every pose-law step of the benchmark's controller is Status::ok (no regularisation, no
/// warning), the same as a fresh controller's (the step has no history without limits), and its
/// task conditioning (the smallest over the states in the note) is above the warning threshold.
void check_pose_law(const PandaBench& b, const SpatialPeerContext& context, Agreement& agreement) {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < b.pose_states.size(); ++i) {
    const SpatialState& s = b.pose_states[i];
    const auto& command =
        b.pose_controller->step(s.q, s.dq, b.pose_references[i], b.pose_wrenches[i]);
    smallest = std::min(smallest, command.task_conditioning);
    const int state = static_cast<int>(i);
    agreement.record("pose_law step status is ok", "nsforce", context.label, state,
                     command.status == nsforce::Status::ok ? 0.0 : 1.0, true,
                     "RobotTaskController<SpatialRobot, 7, 6>::step");
    agreement.record("pose_law torque, timed vs fresh controller", "nsforce", context.label, state,
                     relative_difference(Vec7(command.torque), context.pose_expected[i].torque));
  }
  char note[96];
  std::snprintf(note, sizeof(note), "smallest task conditioning %.3g (warning %.3g, onset %.3g)",
                smallest, nsforce::kPoseSingularityWarning, nsforce::kPoseRegularizationOnset);
  agreement.record("pose_law conditioning above the warning", "nsforce", context.label, 0,
                   smallest > nsforce::kPoseSingularityWarning ? 0.0 : 1.0, true, note);
  for (std::size_t i = 0; i < b.pose_states.size(); ++i) {
    const auto& command = b.runtime_pose_controller->step(b.pose_runtime_q[i], b.pose_runtime_dq[i],
                                                          b.pose_references[i], b.pose_wrenches[i]);
    agreement.record("pose_law_runtime torque vs pose_law's expected", "nsforce", context.label,
                     static_cast<int>(i),
                     relative_difference(Vec7(command.torque), context.pose_expected[i].torque));
  }
}

/// SpatialRobot<kRuntimeJoints>::panda() against SpatialRobot<7>::panda(): the same terms.
void check_panda_runtime(const PandaBench& b, const SpatialPeerContext& context,
                         Agreement& agreement) {
  nsforce::SpatialRobotData<nsforce::kRuntimeJoints> d(kPandaJoints);
  for (std::size_t i = 0; i < b.states.size(); ++i) {
    b.runtime_robot.compute(b.runtime_q[i], b.runtime_dq[i], d);
    const SpatialExpected& e = context.expected[i];
    const double worst = std::max({relative_difference(Mat7(d.mass_matrix), e.mass_matrix),
                                   relative_difference(Mat7(d.coriolis_matrix), e.coriolis_matrix),
                                   relative_difference(Vec7(d.coriolis_torque), e.coriolis_torque),
                                   relative_difference(Vec7(d.gravity_torque), e.gravity_torque),
                                   relative_difference(Mat67(d.jacobian), e.jacobian),
                                   relative_difference(Mat67(d.jacobian_dot), e.jacobian_dot),
                                   relative_difference(d.tcp_position, e.tcp_position),
                                   relative_difference(d.tcp_rotation, e.tcp_rotation)});
    agreement.record("all terms, kRuntimeJoints vs 7", "nsforce", context.label,
                     static_cast<int>(i), worst, true, "worst of H, C, C dq, g, J, Jdot, pose");
  }
}

void register_nsforce_panda(Runner& runner, const std::shared_ptr<PandaBench>& b) {
  const std::size_t mask = b->states.size() - 1;
  const char* group = "panda";
  const char* side = "nsforce";
  runner.add(group, "all_terms", side,
             "SpatialRobot<7>::compute(q, dq, data): TCP pose, J, Jdot, H, C, C dq, g in one call",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->robot.compute(s.q, s.dq, b->data));
             });
  runner.add(group, "all_terms_runtime", side,
             "SpatialRobot<kRuntimeJoints>::compute(q, dq, data), 7 joints: the same terms",
             [b, mask](std::size_t i) {
               const std::size_t k = i & mask;
               do_not_optimize(
                   b->runtime_robot.compute(b->runtime_q[k], b->runtime_dq[k], b->runtime_data));
             });
  runner.add(group, "forward_terms", side,
             "SpatialRobot<7>::compute_forward_terms(q, dq, data): TCP pose, J, H, C dq, g",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->robot.compute_forward_terms(s.q, s.dq, b->data));
             });
  runner.add(group, "mass_matrix", side, "SpatialRobot<7>::mass_matrix(q)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->robot.mass_matrix(b->states[i & mask].q));
             });
  runner.add(group, "coriolis_matrix", side, "SpatialRobot<7>::coriolis_matrix(q, dq)",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->robot.coriolis_matrix(s.q, s.dq));
             });
  runner.add(group, "gravity_torque", side, "SpatialRobot<7>::gravity_torque(q)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->robot.gravity_torque(b->states[i & mask].q));
             });
  runner.add(group, "jacobian", side, "SpatialRobot<7>::jacobian(q) (6 x 7)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->robot.jacobian(b->states[i & mask].q));
             });
  runner.add(group, "jacobian_dot", side, "SpatialRobot<7>::jacobian_dot(q, dq)",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->robot.jacobian_dot(s.q, s.dq));
             });
  runner.add(group, "tcp_pose", side,
             "SpatialRobot<7>::forward_kinematics(q, data): the frames and the TCP pose",
             [b, mask](std::size_t i) {
               b->robot.forward_kinematics(b->states[i & mask].q, b->data);
               do_not_optimize(b->data.tcp_position);
               do_not_optimize(b->data.tcp_rotation);
             });
  runner.add(group, "pose_law", side,
             "RobotTaskController<SpatialRobot, 7, 6>::step(q, dq, reference, F_E): the full law "
             "for the 6-D pose task (compute(), dJ/dq and their rates, the decomposition, the "
             "secondary task, the torque), at the pose states near the ready pose",
             [b, mask](std::size_t i) {
               const std::size_t k = i & mask;
               const SpatialState& s = b->pose_states[k];
               do_not_optimize(
                   b->pose_controller->step(s.q, s.dq, b->pose_references[k], b->pose_wrenches[k]));
             });
  runner.add(group, "pose_law_runtime", side,
             "RobotTaskController<SpatialRobot, kRuntimeJoints, 6>::step, 7 joints: the same law "
             "at the runtime joint count (what the Python package's Controller.step calls)",
             [b, mask](std::size_t i) {
               const std::size_t k = i & mask;
               do_not_optimize(
                   b->runtime_pose_controller->step(b->pose_runtime_q[k], b->pose_runtime_dq[k],
                                                    b->pose_references[k], b->pose_wrenches[k]));
             });
}

// ---- Report
// ---------------------------------------------------------------------------------------

std::string format_ns(double ns) {
  char buffer[32];
  if (!std::isfinite(ns)) return "-";
  if (ns < 1e4) {
    std::snprintf(buffer, sizeof(buffer), "%.1f ns", ns);
  } else if (ns < 1e7) {
    std::snprintf(buffer, sizeof(buffer), "%.2f us", ns / 1e3);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%.2f ms", ns / 1e6);
  }
  return buffer;
}

struct Comparison {
  std::string group;
  std::string quantity;  ///< nsforce's
  std::string peer;
  std::string peer_quantity;
  std::string note;
};

/// Median over the rounds of peer round median / nsforce round median (the rounds run the two back
/// to back), and the ratio of their best rounds.
double paired_ratio(const Benchmark& ours, const Benchmark& peer) {
  std::vector<double> ratios;
  const std::size_t rounds =
      std::min(ours.repetition_medians.size(), peer.repetition_medians.size());
  for (std::size_t r = 0; r < rounds; ++r) {
    ratios.push_back(peer.repetition_medians[r] / ours.repetition_medians[r]);
  }
  return summarize(ratios).median;
}
double best_round_ratio(const Benchmark& ours, const Benchmark& peer) {
  return summarize(peer.repetition_medians).min / summarize(ours.repetition_medians).min;
}

std::vector<Comparison> comparisons() {
  return {
      {"dynamics", "all_terms", "pinocchio", "all_terms", ""},
      {"dynamics", "mass_matrix", "pinocchio", "mass_matrix", ""},
      {"dynamics", "coriolis_matrix", "pinocchio", "coriolis_matrix", ""},
      {"dynamics", "gravity_torque", "pinocchio", "gravity_torque", ""},
      {"dynamics", "jacobian", "pinocchio", "jacobian", ""},
      {"dynamics", "jacobian_dot", "pinocchio", "jacobian_dot", ""},
      {"dynamics", "jacobian_derivatives", "pinocchio", "jacobian_derivatives", ""},
      {"dynamics", "forward_dynamics", "pinocchio", "forward_dynamics", ""},
      {"dynamics", "forward_dynamics", "mujoco", "forward_dynamics", ""},
      {"controller", "full_step", "pinocchio", "full_step", ""},
      {"controller", "basic_osc_step", "pinocchio", "basic_osc_step", ""},
      {"panda", "all_terms", "pinocchio", "all_terms", ""},
      {"panda", "all_terms", "pinocchio", "all_terms_reuse",
       "the same terms, the frame getters on computeCoriolisMatrix's data.J, data.dJ"},
      {"panda", "all_terms", "pinocchio", "all_terms_compute_all_terms",
       "the same terms from computeAllTerms + computeCoriolisMatrix + the frame getters"},
      {"panda", "all_terms_runtime", "pinocchio", "all_terms",
       "nsforce at the runtime joint count (kRuntimeJoints) against Pinocchio's all_terms"},
      {"panda", "forward_terms", "pinocchio", "forward_terms", ""},
      {"panda", "mass_matrix", "pinocchio", "mass_matrix", ""},
      {"panda", "coriolis_matrix", "pinocchio", "coriolis_matrix", ""},
      {"panda", "gravity_torque", "pinocchio", "gravity_torque", ""},
      {"panda", "jacobian", "pinocchio", "jacobian", ""},
      {"panda", "jacobian_dot", "pinocchio", "jacobian_dot", ""},
      {"panda", "tcp_pose", "pinocchio", "tcp_pose", ""},
      {"panda", "pose_law", "pinocchio", "pose_law", ""},
      {"panda", "pose_law", "pinocchio", "pose_law_model_terms",
       "nsforce's whole pose step against only the model terms of Pinocchio's pose law"},
      {"plant", "rk4_step", "mujoco", "rk4_step", ""},
      {"plant", "rk4_step_two_contacts", "mujoco", "rk4_step",
       "our two-contact step against MuJoCo's contact-free step"},
      {"plant", "one_stage", "mujoco", "euler_step",
       "one stage of our RK4 against one MuJoCo Euler step (one forward + update)"},
  };
}

void print_table(const Runner& runner) {
  // Columns: the three sides.
  // Rows: every (group, quantity), groups in the order they first appear, then registration order.
  std::vector<std::string> groups;
  for (const Benchmark& bench : runner.benchmarks()) {
    if (std::find(groups.begin(), groups.end(), bench.group) == groups.end()) {
      groups.push_back(bench.group);
    }
  }
  std::vector<std::pair<std::string, std::string>> rows;
  for (const std::string& group : groups) {
    for (const Benchmark& bench : runner.benchmarks()) {
      const auto key = std::make_pair(bench.group, bench.quantity);
      if (bench.group == group && std::find(rows.begin(), rows.end(), key) == rows.end()) {
        rows.push_back(key);
      }
    }
  }
  const char* sides[] = {"nsforce", "pinocchio", "mujoco"};
  std::cout << "\nPer-call time: median [p99] over all batches of all rounds; xR = peer median / "
               "nsforce median of the same quantity (> 1: nsforce is faster), (xP) = median over "
               "the rounds of the same ratio of round medians (paired)\n";
  std::cout << std::left << std::setw(36) << "group/quantity";
  for (const char* side : sides) std::cout << std::setw(side == sides[0] ? 24 : 40) << side;
  std::cout << "\n";
  for (const auto& row : rows) {
    std::cout << std::left << std::setw(36) << (row.first + "/" + row.second);
    const Benchmark* ours = runner.find(row.first, row.second, "nsforce");
    for (const char* side : sides) {
      const Benchmark* bench = runner.find(row.first, row.second, side);
      std::string cell = "";
      if (bench != nullptr) {
        const Summary s = summarize(bench->samples);
        cell = format_ns(s.median) + " [" + format_ns(s.p99) + "]";
        if (ours != nullptr && bench != ours) {
          char ratio[48];
          std::snprintf(ratio, sizeof(ratio), " x%.2f (x%.2f)",
                        s.median / summarize(ours->samples).median, paired_ratio(*ours, *bench));
          cell += ratio;
        }
      }
      std::cout << std::setw(side == sides[0] ? 24 : 40) << cell;
    }
    std::cout << "\n";
  }
  std::vector<double> others;
  for (const Benchmark& bench : runner.benchmarks()) {
    for (double share : bench.repetition_others) {
      if (std::isfinite(share)) others.push_back(share);
    }
  }
  const Summary share = summarize(others);
  std::cout << "\nCPU share other processes took on the watched CPU during the rounds: median "
            << std::setprecision(2) << share.median << ", max " << share.max << std::setprecision(6)
            << " (per benchmark and round in the JSON)\n";
  std::cout << "\nCross-quantity comparisons:\n";
  for (const Comparison& c : comparisons()) {
    if (c.note.empty()) continue;
    const Benchmark* ours = runner.find(c.group, c.quantity, "nsforce");
    const Benchmark* peer = runner.find(c.group, c.peer_quantity, c.peer);
    if (ours == nullptr || peer == nullptr) continue;
    const double ratio = summarize(peer->samples).median / summarize(ours->samples).median;
    std::cout << "  " << c.group << "/" << c.peer_quantity << "/" << c.peer << " / " << c.group
              << "/" << c.quantity << "/nsforce = " << std::fixed << std::setprecision(2) << ratio
              << " (best rounds " << best_round_ratio(*ours, *peer) << ")" << std::defaultfloat
              << "  (" << c.note << ")\n";
  }
}

std::string comparisons_json(const Runner& runner) {
  std::vector<std::string> items;
  for (const Comparison& c : comparisons()) {
    const Benchmark* ours = runner.find(c.group, c.quantity, "nsforce");
    const Benchmark* peer = runner.find(c.group, c.peer_quantity, c.peer);
    if (ours == nullptr || peer == nullptr) continue;
    const Summary so = summarize(ours->samples);
    const Summary sp = summarize(peer->samples);
    JsonObject o;
    o.add_string("group", c.group)
        .add_string("nsforce", ours->id())
        .add_string("peer_side", c.peer)
        .add_string("peer", peer->id())
        .add_number("nsforce_median_ns", so.median)
        .add_number("peer_median_ns", sp.median)
        .add_number("ratio_median", sp.median / so.median)
        .add_number("ratio_p99", sp.p99 / so.p99)
        .add_number("ratio_paired_rounds", paired_ratio(*ours, *peer))
        .add_number("ratio_best_rounds", best_round_ratio(*ours, *peer))
        .add_string("ratio_meaning", "peer / nsforce (> 1: nsforce is faster)");
    if (!c.note.empty()) o.add_string("note", c.note);
    items.push_back(o.str(4));
  }
  return json_array(items, 2);
}

int run(int argc, char** argv) {
  Options options = parse_options(argc, argv);
  if (!options.profile.empty()) options.check = false;
  const std::string load_start = load_average();
  const std::string date = utc_now();
  Runner runner(options);

  // Inputs and nsforce's values.
  auto bench = std::make_shared<NsforceBench>();
  bench->law = law_settings(bench->paper);
  bench->states = make_states(bench->paper);
  PeerContext context;
  context.law = bench->law;
  context.plant_dt = bench->paper.plant_dt;
  context.state_mask = bench->states.size() - 1;
  {
    ModelCase paper_case;
    paper_case.label = "paper";
    paper_case.arm = parameters_of(bench->paper.robot);
    paper_case.states = bench->states;
    paper_case.expected =
        expected_values(bench->paper.robot, bench->paper, bench->law, bench->states);
    context.cases.push_back(paper_case);
    // The same arm under gravity (0, -9.81) m/s^2: makes g non-zero for the agreement check.
    const Robot& r = bench->paper.robot;
    const Robot heavy(r.lengths(), r.masses(), r.com_distances(), r.inertias(), Vec2(0.0, -9.81));
    ModelCase gravity_case;
    gravity_case.label = "gravity";
    gravity_case.arm = parameters_of(heavy);
    gravity_case.states = bench->states;
    gravity_case.expected = expected_values(heavy, bench->paper, bench->law, bench->states);
    context.cases.push_back(gravity_case);
  }
  for (const State& s : bench->states) {
    bench->references.push_back(reference_of(s.input));
    nsforce::RobotData<kJoints> d;
    bench->paper.robot.compute(s.q, s.dq, d);
    bench->data_per_state.push_back(d);
  }
  bench->controller = std::make_unique<nsforce::Controller<kJoints>>(
      bench->paper.robot, bench->paper.gains, bench->paper.secondary, bench->paper.options);
  {
    // T^T diag(r^2 B) T of the default (absolute) drive.
    Eigen::Matrix4d t = Eigen::Matrix4d::Ones().triangularView<Eigen::Lower>();
    const Eigen::Vector4d reflected = bench->drive.gear_ratio.cwiseProduct(bench->drive.gear_ratio)
                                          .cwiseProduct(bench->drive.motor_inertia);
    const Eigen::Matrix4d inertia = t.transpose() * reflected.asDiagonal() * t;
    bench->real_controller = std::make_unique<nsforce::Controller<kJoints>>(
        bench->paper.robot.with_rotor_inertia(inertia), bench->paper.gains, bench->paper.secondary,
        bench->paper.options);
    bench->force_filter =
        std::make_unique<nsforce::LowPassFilter<2>>(nsforce::LowPassFilterSettings{}, 2e-3);
    bench->force_filter->reset(Vec2(0.0, 10.0));
  }
  bench->free_plant = std::make_unique<nsforce::Plant<kJoints>>(
      bench->paper.robot, nsforce::Environment(), bench->paper.plant_dt);
  bench->contact_plant = std::make_unique<nsforce::Plant<kJoints>>(
      bench->paper.robot, bench->paper.environment(), bench->paper.plant_dt);

  // The paper scenario: its step counts, and the contact states of its run.
  const auto scenario = paper_scenario();
  const std::size_t expected_plant_steps = 21833;
  const std::size_t expected_samples = 2184;
  const bool counts_ok = scenario->log.plant_steps == expected_plant_steps &&
                         scenario->log.samples == expected_samples && !scenario->log.diverged;
  const nsforce::Metrics metrics =
      nsforce::compute_metrics(scenario->log, scenario->paper.path, scenario->settings);
  std::cout << "paper scenario: duration " << std::setprecision(6) << scenario->settings.duration
            << " s, " << scenario->log.plant_steps << " plant steps, " << scenario->log.samples
            << " controller steps (expected " << expected_plant_steps << ", " << expected_samples
            << "): " << (counts_ok ? "ok" : "MISMATCH") << "; initial pose after "
            << scenario->initial_pose_iterations << " iterations; tangential error rms "
            << metrics.tangential_error_rms_mm << " mm, force error rms "
            << metrics.force_error_rms_n << " N, bar force peak " << metrics.obstacle_force_peak_n
            << " N\n";
  bench->contacts = contact_states(*scenario, kStateCount);
  std::cout << "states: " << bench->states.size() << " seeded (seed " << kSeed << "), "
            << bench->contacts.size() << " with wall and bar contact from the paper run\n";
  if (bench->contacts.empty()) throw std::runtime_error("the paper run has no two-contact state");

  // The Franka Panda: its states and nsforce's terms there.
  auto panda = std::make_shared<PandaBench>();
  panda->states = make_panda_states(panda->robot);
  for (const SpatialState& s : panda->states) {
    panda->runtime_q.emplace_back(s.q);
    panda->runtime_dq.emplace_back(s.dq);
  }
  panda->pose_states = make_pose_states();
  panda->pose_controller = make_pose_controller(panda->robot, panda->pose_settings);
  panda->runtime_pose_controller =
      make_runtime_pose_controller(panda->runtime_robot, panda->pose_settings);
  for (const SpatialState& s : panda->pose_states) {
    panda->pose_runtime_q.emplace_back(s.q);
    panda->pose_runtime_dq.emplace_back(s.dq);
  }
  const SpatialPeerContext panda_peer = panda_context(*panda);
  for (const PoseLawInput& in : panda_peer.pose_inputs) {
    panda->pose_references.push_back(pose_reference(in));
    panda->pose_wrenches.push_back(in.measured_force);
  }
  std::cout << "panda: " << panda->states.size() << " seeded states (seed " << kPandaSeed
            << "), q uniform within the joint limits, dq uniform in [-2, 2] rad/s; pose law: "
            << panda->pose_states.size() << " states (seed " << kPandaPoseSeed
            << ") within +-0.3 rad of the ready pose, dq uniform in [-1, 1] rad/s\n";

  // Registration: nsforce, then the peers (which check their agreement first).
  Agreement agreement;
  JsonObject peers;
  register_nsforce(runner, bench, scenario);
  register_nsforce_panda(runner, panda);
  if (options.check) {
    check_reference_law(bench->paper.robot, context.cases[0], bench->law, agreement);
    check_panda_runtime(*panda, panda_peer, agreement);
    check_pose_law(*panda, panda_peer, agreement);
  }
#ifdef NSFORCE_BENCH_WITH_PINOCCHIO
  peers.add("pinocchio", register_pinocchio(context, runner, agreement).str(4));
  peers.add("pinocchio_panda", register_pinocchio_panda(panda_peer, runner, agreement).str(4));
#endif
#ifdef NSFORCE_BENCH_WITH_MUJOCO
  peers.add("mujoco", register_mujoco(context, runner, agreement).str(4));
#endif

  if (options.list) {
    for (const Benchmark& b : runner.benchmarks()) {
      std::cout << b.id() << "  -- " << b.description << "\n";
    }
    return 0;
  }
  if (!options.profile.empty()) return runner.profile() ? 0 : 2;

  bool agreement_ok = true;
  if (options.check) {
    agreement.print(std::cout, kTolerance);
    agreement_ok = agreement.passed(kTolerance);
    std::cout << "agreement: " << (agreement_ok ? "all gated quantities within " : "FAILED, gate ")
              << kTolerance << "\n";
  }

  std::cout << "\nbuild: " << NSFORCE_BENCH_COMPILER << ", flags '" << NSFORCE_BENCH_FLAGS
            << "', native " << (NSFORCE_BENCH_NATIVE ? "yes" : "no") << "; cpu " << cpu_model()
            << "; pinned to CPU(s) " << cpu_list(allowed_cpus()) << "; timer " << std::fixed
            << std::setprecision(1) << runner.timer_ns() << std::defaultfloat << " ns/read; load "
            << load_start << "\n";
  runner.run();
  const std::string load_end = load_average();
  print_table(runner);
  std::cout << "\nload average at start: " << load_start << "; at end: " << load_end << "\n";

  if (!options.json_path.empty()) {
    JsonObject meta;
    meta.add_string("date", date)
        .add_string("nsforce_version", NSFORCE_BENCH_VERSION)
        .add_string("compiler", NSFORCE_BENCH_COMPILER)
        .add_string("compiler_version_macro", __VERSION__)
        .add_string("flags", NSFORCE_BENCH_FLAGS)
        .add_string("flags_note",
                    "the same compile flags for every benchmark translation unit (nsforce and "
                    "Pinocchio, header-only); libmujoco.so is the wheel's prebuilt binary")
        .add_string("build_type", NSFORCE_BENCH_BUILD_TYPE)
        .add("native", json_bool(NSFORCE_BENCH_NATIVE != 0))
        .add_string("eigen_version", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                         std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                         std::to_string(EIGEN_MINOR_VERSION))
        .add_string("cpu_model", cpu_model())
        .add("cpus_online", json_integer(sysconf(_SC_NPROCESSORS_ONLN)))
        .add_string("cpus_allowed", cpu_list(allowed_cpus()))
        .add_string("load_average_start", load_start)
        .add_string("load_average_end", load_end)
        .add_number("timer_ns_per_read", runner.timer_ns())
        .add_number("min_time_s", options.min_time)
        .add_number("max_time_s", options.max_time)
        .add_number("warmup_s", options.warmup)
        .add_number("batch_ns", options.batch_ns)
        .add("min_batches", json_integer(static_cast<long long>(options.min_batches)))
        .add("repetitions", json_integer(options.repetitions))
        .add_string("filter", options.filter)
        .add("states", json_integer(static_cast<long long>(bench->states.size())))
        .add("contact_states", json_integer(static_cast<long long>(bench->contacts.size())))
        .add("state_seed", json_integer(static_cast<long long>(kSeed)))
        .add("panda_states", json_integer(static_cast<long long>(panda->states.size())))
        .add("panda_state_seed", json_integer(static_cast<long long>(kPandaSeed)))
        .add_string("statistics",
                    "per-call ns = batch time / batch size (steady_clock); percentiles over all "
                    "batches of all rounds; others_cpu_share = CPU time other processes took on "
                    "the pinned CPU during each round (fraction of that CPU)")
        .add("peers", peers.str(2));
    JsonObject scenario_check;
    scenario_check.add_number("duration_s", scenario->settings.duration, true)
        .add("plant_steps", json_integer(static_cast<long long>(scenario->log.plant_steps)))
        .add("controller_steps", json_integer(static_cast<long long>(scenario->log.samples)))
        .add("expected_plant_steps", json_integer(static_cast<long long>(expected_plant_steps)))
        .add("expected_controller_steps", json_integer(static_cast<long long>(expected_samples)))
        .add("passed", json_bool(counts_ok))
        .add("initial_pose_iterations", json_integer(scenario->initial_pose_iterations))
        .add_number("tangential_error_rms_mm", metrics.tangential_error_rms_mm, true)
        .add_number("force_error_rms_n", metrics.force_error_rms_n, true)
        .add_number("obstacle_force_peak_n", metrics.obstacle_force_peak_n, true);
    JsonObject agreement_json;
    agreement_json.add("tolerance", json_number(kTolerance, true))
        .add("checked", json_bool(options.check))
        .add("passed", json_bool(agreement_ok))
        .add("entries", agreement.json(kTolerance, 4));
    std::vector<std::string> benchmarks;
    for (const Benchmark& b : runner.benchmarks()) benchmarks.push_back(benchmark_json(b, 4));
    JsonObject root;
    root.add_string("schema", "nsforce-bench/1")
        .add("metadata", meta.str(2))
        .add("benchmarks", json_array(benchmarks, 2))
        .add("comparisons", comparisons_json(runner))
        .add("agreement", agreement_json.str(2))
        .add("paper_scenario", scenario_check.str(2));
    std::ofstream file(options.json_path);
    file << root.str() << "\n";
    if (!file) throw std::runtime_error("cannot write " + options.json_path);
    std::cout << "wrote " << options.json_path << "\n";
  }
  if (!counts_ok) {
    std::cerr << "error: the paper scenario's step counts differ from the expected ones\n";
    return 1;
  }
  if (!agreement_ok) {
    std::cerr << "error: a peer disagrees with nsforce by more than " << kTolerance << "\n";
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace nsforce_bench

int main(int argc, char** argv) {
  try {
    return nsforce_bench::run(argc, argv);
  } catch (const std::invalid_argument& error) {
    std::cerr << "error: " << error.what() << "\n" << nsforce_bench::usage();
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
    return 1;
  }
}
