// Checks of nsforce/drive.hpp, friction.hpp and drive_plant.hpp (docs/real_robot.md#the-drive):
// the transmission's maps against the explicit matrix T; the drive's energy balance (the motors'
// work = the links' and motors' kinetic energy + the belts' potential energy + what damping and
// friction dissipated) with damping and friction off and on; the rigid drive's acceleration
// against (H + T^T r^2 B T)^-1 T^T r tau_m computed here; the rest state holding the arm on a wall;
// the friction and the compensator against hand computations; every refused field; no
// allocation in step(); and the closed loop simulate_real_robot(): its allocations do not grow
// with its length (none in its loop), its delay line applies the command of k at k + delay, and a
// diverging drive stops the run with a finite log.
//
// Built with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert (realtime_eigen_assert.hpp,
// force-included: see tests/cpp/CMakeLists.txt), and with a counter of operator new.
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

#include "check.hpp"
#include "new_counter.hpp"
#include "nsforce/drive_plant.hpp"
#include "nsforce/real_robot_simulation.hpp"
#include "nsforce/spatial_plant.hpp"
#include "nsforce/task_path.hpp"

template class nsforce::DrivePlant<nsforce::Plant<4>>;
template class nsforce::DrivePlant<nsforce::Plant<nsforce::kRuntimeJoints>>;
template class nsforce::DrivePlant<nsforce::SpatialPlant<7>>;

namespace {

using nsforce::DriveParameters;
template <typename RigidPlant>
using DrivePlantOf = nsforce::DrivePlant<RigidPlant>;
using DrivePlant4 = nsforce::DrivePlant<nsforce::Plant<4>>;
using nsforce::DriveState;
using nsforce::FrictionCompensator;
using nsforce::FrictionParameters;
using nsforce::PlanarRobot;
using nsforce::Plant;
using nsforce::Status;
using nsforce::Transmission;
using Vector4 = Eigen::Vector4d;
using Matrix4 = Eigen::Matrix4d;

constexpr double kInf = std::numeric_limits<double>::infinity();

Matrix4 transmission_matrix(Transmission transmission) {
  Matrix4 t = Matrix4::Identity();
  if (transmission == Transmission::absolute) t = Matrix4::Ones().triangularView<Eigen::Lower>();
  return t;
}

Plant<4> free_plant(double dt) {
  return Plant<4>(PlanarRobot<4>::paper(), nsforce::Environment{}, dt);
}

DriveParameters<4> test_drive(Transmission transmission) {
  DriveParameters<4> drive;
  drive.transmission = transmission;
  drive.gear_ratio << 6.0, 5.0, 4.0, 3.0;
  drive.motor_inertia << 2e-4, 3e-4, 1.5e-4, 1e-4;
  drive.stiffness << 300.0, 250.0, 200.0, 150.0;
  drive.damping.setZero();
  drive.torque_limit.setConstant(kInf);
  return drive;
}

/// The arm's mechanical energy (J): kinetic (the paper's arm has no gravity) or the spatial
/// plant's kinetic + potential.
double arm_energy(const Plant<4>& plant, const Vector4& q, const Vector4& dq) {
  return plant.robot().kinetic_energy(q, dq);
}
double arm_energy(const nsforce::SpatialPlant<7>& plant, const nsforce::VectorN<7>& q,
                  const nsforce::VectorN<7>& dq) {
  return plant.mechanical_energy(q, dq);
}

/// The total energy of the drive's state: the arm's, the motors' kinetic, the belts' (J).
template <typename P>
double total_energy(const DrivePlantOf<P>& plant, const DriveState<DrivePlantOf<P>::N>& state) {
  return arm_energy(plant.plant(), state.q, state.dq) + plant.motor_kinetic_energy(state) +
         plant.belt_energy(state);
}

/// T as a matrix, n x n.
Eigen::MatrixXd transmission_of(Transmission transmission, int n) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Identity(n, n);
  if (transmission == Transmission::absolute) {
    t = Eigen::MatrixXd::Ones(n, n).triangularView<Eigen::Lower>();
  }
  return t;
}

/// Runs `steps` steps at a constant motor torque and returns (work in - stored energy change -
/// dissipated) relative to the work in, the dissipation integrated by the trapezoid rule.
template <typename P>
double energy_residual(DrivePlantOf<P>& plant, DriveState<DrivePlantOf<P>::N> state,
                       const typename DrivePlantOf<P>::Vector& torque, int steps) {
  using Vector = typename DrivePlantOf<P>::Vector;
  const double dt = plant.dt();
  const double start_energy = total_energy<P>(plant, state);
  const Vector start_angle = state.motor_angle;
  const Eigen::MatrixXd t = transmission_of(plant.drive().transmission, plant.joint_count());
  const auto dissipation = [&](const DriveState<DrivePlantOf<P>::N>& s) {
    Vector belt;
    Vector friction;
    plant.belt_torque(s, belt);
    plant.friction_torque(s, friction);
    const Eigen::VectorXd slip =
        s.motor_velocity.cwiseQuotient(plant.drive().gear_ratio) - t * s.dq;
    return slip.dot(Eigen::VectorXd(plant.drive().damping.cwiseProduct(slip))) +
           friction.dot(s.motor_velocity);
  };
  double dissipated = 0.0;
  double before = dissipation(state);
  for (int i = 0; i < steps; ++i) {
    REQUIRE(plant.step(state, torque) == Status::ok);
    const double after = dissipation(state);
    dissipated += 0.5 * dt * (before + after);
    before = after;
  }
  const double work = torque.dot(state.motor_angle - start_angle);
  const double stored = total_energy<P>(plant, state) - start_energy;
  CHECK(std::abs(work) > 1e-3);  // the check means something
  return (work - stored - dissipated) / std::abs(work);
}

}  // namespace

TEST(Drive, TransmissionMapsAreTheMatrixT) {
  for (const Transmission transmission : {Transmission::joint, Transmission::absolute}) {
    DriveParameters<4> drive;
    drive.transmission = transmission;
    const Matrix4 t = transmission_matrix(transmission);
    const Vector4 x(0.3, -1.2, 2.5, 0.7);
    Vector4 out;
    drive.to_motor_axes(x, out);
    EXPECT_EIGEN_NEAR(out, Vector4(t * x), 1e-15);
    drive.from_motor_axes(x, out);
    EXPECT_EIGEN_NEAR(out, Vector4(t.inverse() * x), 1e-14);
    drive.to_joint_torques(x, out);
    EXPECT_EIGEN_NEAR(out, Vector4(t.transpose() * x), 1e-15);
    drive.from_joint_torques(x, out);
    EXPECT_EIGEN_NEAR(out, Vector4(t.transpose().inverse() * x), 1e-14);
  }
}

TEST(Drive, EnergyBalanceWithoutAndWithDissipation) {
  const Vector4 torque(0.05, -0.04, 0.03, 0.02);
  for (const Transmission transmission : {Transmission::joint, Transmission::absolute}) {
    DriveParameters<4> drive = test_drive(transmission);
    DrivePlant4 lossless(free_plant(1e-5), drive, std::nullopt);
    DriveState<4> start = lossless.rest_state(Vector4(0.4, 0.6, -0.5, -0.8));
    // Without damping and friction the balance is the RK4 error alone.
    CHECK_NEAR(energy_residual<Plant<4>>(lossless, start, torque, 20000), 0.0, 1e-9);
    drive.damping << 0.2, 0.15, 0.1, 0.05;
    FrictionParameters<4> friction;
    DrivePlant4 lossy(free_plant(1e-5), drive, friction);
    // With them, the trapezoid rule's error on the dissipation (O(dt^2)) as well.
    CHECK_NEAR(energy_residual<Plant<4>>(lossy, start, torque, 20000), 0.0, 1e-6);
  }
}

TEST(Drive, TheSameLayerDrivesThePandaUnderGravity) {
  // The drive over the spatial plant, unchanged: the energy balance of a Panda hanging in gravity
  // behind belts (both transmissions, with and without damping and friction).
  using SpatialPlant7 = nsforce::SpatialPlant<7>;
  using Vector7 = nsforce::VectorN<7>;
  const SpatialPlant7 panda(nsforce::SpatialRobot<7>::panda(), nsforce::SpatialEnvironment{}, 1e-5);
  Vector7 q;
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  Vector7 torque;
  torque << 0.5, -0.4, 0.3, 0.2, -0.1, 0.1, 0.05;
  for (const Transmission transmission : {Transmission::joint, Transmission::absolute}) {
    DriveParameters<7> drive;
    drive.transmission = transmission;
    drive.stiffness.setConstant(2000.0);
    drive.damping.setZero();
    drive.torque_limit.setConstant(kInf);
    DrivePlantOf<SpatialPlant7> lossless(panda, drive, std::nullopt);
    // From rest with the belts holding gravity: the arm stays (the holding torque), and moves
    // under an extra torque with the energy balanced.
    const DriveState<7> start = lossless.rest_state(q);
    Vector7 hold;
    lossless.holding_motor_torque(q, hold);
    CHECK(hold.norm() > 1.0);  // gravity: the check means something
    DriveState<7> held = start;
    for (int i = 0; i < 200; ++i) REQUIRE(lossless.step(held, hold) == Status::ok);
    EXPECT_EIGEN_NEAR(held.q, q, 1e-10);
    CHECK_NEAR(energy_residual<SpatialPlant7>(lossless, start, Vector7(hold + torque), 10000), 0.0,
               1e-8);
    drive.damping.setConstant(0.5);
    DrivePlantOf<SpatialPlant7> lossy(panda, drive, FrictionParameters<7>());
    CHECK_NEAR(energy_residual<SpatialPlant7>(lossy, start, Vector7(hold + torque), 10000), 0.0,
               1e-6);
  }
}

TEST(Drive, RigidDriveIsTheReflectedInertia) {
  for (const Transmission transmission : {Transmission::joint, Transmission::absolute}) {
    DriveParameters<4> drive = test_drive(transmission);
    drive.stiffness.setConstant(kInf);
    REQUIRE(drive.rigid());
    DrivePlant4 plant(free_plant(1e-6), drive, std::nullopt);
    DriveState<4> state = plant.rest_state(Vector4(0.4, 0.6, -0.5, -0.8));
    const Vector4 torque(0.05, -0.04, 0.03, 0.02);
    const DriveState<4> start = state;
    REQUIRE(plant.step(state, torque) == Status::ok);
    const Vector4 measured_acceleration = (state.dq - start.dq) / plant.dt();
    // Independently: (H + T^T R^2 B T) qdd = T^T R tau_m at rest (no gravity, no contact).
    const Matrix4 t = transmission_matrix(transmission);
    const Matrix4 r = drive.gear_ratio.asDiagonal();
    const Matrix4 b = drive.motor_inertia.asDiagonal();
    nsforce::RobotData<4> data;
    plant.plant().robot().compute_forward_terms(start.q, start.dq, data);
    const Matrix4 inertia = data.mass_matrix + t.transpose() * r * r * b * t;
    const Vector4 expected = inertia.inverse() * (t.transpose() * r * torque);
    EXPECT_EIGEN_NEAR(measured_acceleration, expected, 1e-5);
    // The motors follow the links through the gear.
    EXPECT_EIGEN_NEAR(state.motor_angle, Vector4(r * t * state.q), 1e-14);
  }
}

TEST(Drive, RestStateHoldsTheArmOnAWall) {
  const PlanarRobot<4> robot = PlanarRobot<4>::paper();
  const Vector4 q(1.2, 0.9, -0.6, -0.9);
  nsforce::Wall wall;
  wall.y = robot.tcp_position(q)(1) - 1e-3;  // 1 mm deep: 10 N
  nsforce::Environment environment(true, wall, {});
  DrivePlant4 plant(Plant<4>(robot, environment, 1e-4), test_drive(Transmission::absolute),
                    std::nullopt);
  DriveState<4> state = plant.rest_state(q);
  Vector4 hold;
  plant.holding_motor_torque(q, hold);
  CHECK(hold.norm() > 0.1);  // the wall pushes
  for (int i = 0; i < 100; ++i) REQUIRE(plant.step(state, hold) == Status::ok);
  EXPECT_EIGEN_NEAR(state.q, q, 1e-12);
  CHECK(state.dq.norm() < 1e-10);
  Vector4 measured_q;
  Vector4 measured_dq;
  plant.measure(state, measured_q, measured_dq);
  // The motor encoders see the belts' deflection as a link angle error.
  CHECK((measured_q - q).norm() > 1e-4);
  DriveParameters<4> link_side = test_drive(Transmission::absolute);
  link_side.measure = nsforce::EncoderSide::link;
  DrivePlant4 link_plant(Plant<4>(robot, environment, 1e-4), link_side, std::nullopt);
  link_plant.measure(link_plant.rest_state(q), measured_q, measured_dq);
  EXPECT_EIGEN_NEAR(measured_q, q, 0.0);
}

TEST(Friction, AgainstHandComputations) {
  FrictionParameters<4> friction;
  friction.coulomb << 0.02, 0.03, 0.0, 0.01;
  friction.viscous << 1e-3, 0.0, 2e-3, 0.0;
  friction.stribeck << 0.01, 0.0, 0.0, 0.02;
  friction.stribeck_velocity.setConstant(0.5);
  friction.smoothing_velocity.setConstant(0.05);
  const Vector4 w(1.0, -0.05, 3.0, 0.25);
  Vector4 out;
  friction.torque(w, out);
  // 0.03 tanh(20) e^-4 ...: written out per motor.
  CHECK_NEAR(out(0), (0.02 + 0.01 * std::exp(-4.0)) * std::tanh(20.0) + 1e-3, 1e-15);
  CHECK_NEAR(out(1), 0.03 * std::tanh(-1.0), 1e-15);
  CHECK_NEAR(out(2), 6e-3, 1e-15);
  CHECK_NEAR(out(3), (0.01 + 0.02 * std::exp(-0.25)) * std::tanh(5.0), 1e-15);
  FrictionCompensator<4> compensator;
  compensator.coulomb << 0.016, 0.0, 0.02, 0.01;
  compensator.viscous << 8e-4, 1e-3, 0.0, 0.0;
  compensator.smoothing_velocity.setConstant(0.5);
  compensator.torque(w, out);
  CHECK_NEAR(out(0), 0.016 * std::tanh(2.0) + 8e-4, 1e-15);
  CHECK_NEAR(out(1), -5e-5, 1e-18);
  CHECK_NEAR(out(2), 0.02 * std::tanh(6.0), 1e-15);
  CHECK_NEAR(out(3), 0.01 * std::tanh(0.5), 1e-15);
  // A non-finite velocity: no compensation, no NaN torque.
  compensator.torque(Vector4(std::nan(""), 1.0, 1.0, 1.0), out);
  CHECK(out.allFinite());
  CHECK_EQ(out(0), 0.0);
}

TEST(Drive, RefusesBadParametersByName) {
  const auto refused = [](auto change, const char* field) {
    DriveParameters<4> drive;
    change(drive);
    CHECK_THROWS_WITH(drive.validate(4), std::invalid_argument, field);
  };
  refused([](DriveParameters<4>& d) { d.gear_ratio(0) = 0.0; }, "drive.gear_ratio[0]");
  refused([](DriveParameters<4>& d) { d.motor_inertia(2) = -1e-4; }, "drive.motor_inertia[2]");
  refused([](DriveParameters<4>& d) { d.stiffness(1) = -300.0; }, "drive.stiffness[1]");
  refused([](DriveParameters<4>& d) { d.stiffness(3) = kInf; }, "drive.stiffness");
  refused([](DriveParameters<4>& d) { d.damping(0) = std::nan(""); }, "drive.damping[0]");
  refused([](DriveParameters<4>& d) { d.torque_limit(0) = 0.0; }, "drive.torque_limit[0]");
  refused([](DriveParameters<4>& d) { d.transmission = static_cast<Transmission>(7); },
          "drive.transmission");
  refused([](DriveParameters<4>& d) { d.measure = static_cast<nsforce::EncoderSide>(3); },
          "drive.measure");
  FrictionParameters<4> friction;
  friction.smoothing_velocity(1) = 0.0;
  CHECK_THROWS_WITH(friction.validate(4), std::invalid_argument, "friction.smoothing_velocity[1]");
  FrictionCompensator<4> compensator;
  compensator.coulomb(0) = -0.1;
  CHECK_THROWS_WITH(compensator.validate(4), std::invalid_argument, "compensator.coulomb[0]");
  nsforce::RealRobotEffects<4> effects;
  effects.friction = FrictionParameters<4>();
  CHECK_THROWS_WITH(effects.validate(4, 2e-3), std::invalid_argument, "friction");
  effects.friction.reset();
  effects.control_delay = -1;
  CHECK_THROWS_WITH(effects.validate(4, 2e-3), std::invalid_argument, "rates.control_delay");
}

TEST(Drive, StepDoesNotAllocate) {
  static_assert(noexcept(std::declval<DrivePlant4&>().step(std::declval<DriveState<4>&>(),
                                                           std::declval<const Vector4&>())));
  for (const bool rigid : {false, true}) {
    DriveParameters<4> drive = test_drive(Transmission::absolute);
    if (rigid) drive.stiffness.setConstant(kInf);
    DrivePlant4 plant(free_plant(1e-4), drive, FrictionParameters<4>());
    DriveState<4> state = plant.rest_state(Vector4(0.4, 0.6, -0.5, -0.8));
    const Vector4 torque(0.05, -0.04, 0.03, 0.02);
    const std::uint64_t before = nsforce_check::g_news.load();
    Eigen::internal::set_is_malloc_allowed(false);
    for (int i = 0; i < 100; ++i) plant.step(state, torque);
    Eigen::internal::set_is_malloc_allowed(true);
    CHECK_EQ(nsforce_check::g_news.load() - before, std::uint64_t{0});
    CHECK(state.q.allFinite());
  }
}

namespace {

/// The paper's arm on a wall, every effect on, for `duration` s at 500 Hz with `delay` periods.
struct RealRobotRun {
  PlanarRobot<4> robot = PlanarRobot<4>::paper();
  Vector4 q0 = Vector4(1.2, 0.9, -0.6, -0.9);
  nsforce::Environment environment;
  nsforce::RealRobotEffects<4> effects;
  nsforce::TaskPath path;
  nsforce::SimulationSettings settings;

  explicit RealRobotRun(double duration, int delay = 1) {
    nsforce::Wall wall;
    wall.y = robot.tcp_position(q0)(1) - 1e-3;
    environment = nsforce::Environment(true, wall, {nsforce::Obstacle{}});
    effects.drive = DriveParameters<4>();
    effects.friction = FrictionParameters<4>();
    effects.compensator = FrictionCompensator<4>();
    effects.sensor = nsforce::ForceSensorSettings();
    effects.filter = nsforce::LowPassFilterSettings();
    effects.control_delay = delay;
    path.x_start = robot.tcp_position(q0)(0);
    path.x_end = path.x_start + 0.1;
    path.y = wall.y;
    path.speed = 0.2;
    path.ramp_time = 0.05;
    path.wait = 0.05;
    path.hold = 0.1;
    path.force = nsforce::Vector2(0.0, 10.0);
    settings.duration = duration;
    settings.control_period = 2e-3;
  }

  /// Runs it; returns the operator new calls the run made.
  std::uint64_t run(nsforce::RealRobotLog<4>& log) const {
    nsforce::Controller<4> controller(robot, nsforce::ControllerGains{}, nsforce::SecondaryTask{},
                                      nsforce::ControllerOptions<4>{});
    const Plant<4> plant(robot, environment, 1e-4);
    const std::uint64_t before = nsforce_check::g_news.load();
    nsforce::simulate_real_robot(controller, plant, effects, path, q0, settings, log);
    return nsforce_check::g_news.load() - before;
  }
};

}  // namespace

TEST(RealRobotLoop, AllocatesOnlyBeforeItsLoop) {
  // The allocations of a run (its log, its delay line, its copies) do not grow with its length:
  // the loop itself allocates nothing, with every effect and a delay on.
  for (const int delay : {0, 1, 3}) {
    nsforce::RealRobotLog<4> short_log;
    nsforce::RealRobotLog<4> long_log;
    const std::uint64_t short_run = RealRobotRun(0.1, delay).run(short_log);
    const std::uint64_t long_run = RealRobotRun(0.5, delay).run(long_log);
    CHECK(short_run > 0U);  // the counter counts
    CHECK_EQ(short_run, long_run);
    CHECK_EQ(long_log.base.samples, std::size_t{250});
    CHECK(!long_log.base.diverged);
  }
}

TEST(RealRobotLoop, DelayShiftsTheAppliedTorque) {
  // The motor torque applied at sample k is the one commanded at sample k - delay (the first ones
  // the holding torque), with the same effects otherwise.
  for (const int delay : {1, 3}) {
    RealRobotRun setup(0.05, delay);
    setup.effects.compensator.reset();
    nsforce::RealRobotLog<4> log;
    setup.run(log);
    Vector4 hold;
    DrivePlant4 plant(Plant<4>(setup.robot, setup.environment, 1e-4), *setup.effects.drive,
                      setup.effects.friction);
    plant.holding_motor_torque(setup.q0, hold);
    for (int k = 0; k < delay; ++k) {
      EXPECT_EIGEN_NEAR(Vector4(log.motor_torque.row(k).transpose()), hold, 1e-12);
    }
    // Later: the command of sample k (joint torques, logged), mapped to the motors and clipped,
    // is what sample k + delay applies (no compensator here, so the map is the drive's alone).
    const auto rows = static_cast<int>(log.base.samples);
    REQUIRE(rows > delay + 10);
    const Vector4 limit = setup.effects.drive->torque_limit;
    for (int k = 0; k + delay < rows; ++k) {
      Vector4 expected;
      plant.motor_torque_of(Vector4(log.base.torque.row(k).transpose()), expected);
      expected = expected.cwiseMax(-limit).cwiseMin(limit);
      EXPECT_EIGEN_NEAR(Vector4(log.motor_torque.row(k + delay).transpose()), expected, 1e-12);
    }
  }
}

TEST(RealRobotLoop, NonFiniteStateStopsTheRun) {
  // A drive whose belts are far too stiff for the step diverges: the run stops, flagged, with a
  // finite log up to there and no NaN torque applied before it.
  RealRobotRun setup(0.5, 1);
  setup.effects.drive->stiffness.setConstant(1e9);
  setup.effects.drive->damping.setZero();
  nsforce::RealRobotLog<4> log;
  setup.run(log);
  CHECK(log.base.diverged);
  CHECK(log.base.samples < 250U);
  CHECK(log.motor_torque.topRows(static_cast<Eigen::Index>(log.base.samples)).allFinite());
}
