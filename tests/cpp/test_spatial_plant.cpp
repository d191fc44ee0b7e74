// Checks of nsforce/spatial_plant.hpp (docs/method.md#the-spatial-plant): the mechanical energy of
// the Panda and of a random 7-joint chain without torque and contacts, kept by the RK4 step to
// 1e-8 of the largest kinetic energy over 1 s at 0.1 ms; the fourth order of the step, without
// contacts and in sustained contact with a soft table; the acceleration against SpatialRobot's
// forward dynamics plus H^-1 tau_E (the environment's torque, a dynamic-size solve here); a static
// press into the table whose penetration is F / k whatever the contact damping; a pole's force
// applied as H^-1 J_c^T f (J_c by central differences of the material point); the elastic energy
// of an undamped contact; the stable step of the default table (docs' figure: bounded below it,
// bouncing off above it); every refused field; non-finite inputs and wrong sizes refused with the
// state unchanged; and no allocation in step(), acceleration() and contacts() for N = 7 and
// kRuntimeJoints, in contact.
//
// Built with EIGEN_RUNTIME_NO_MALLOC and an aborting eigen_assert (realtime_eigen_assert.hpp,
// force-included: see tests/cpp/CMakeLists.txt), and with a counter of operator new (std::vector
// allocates through it), so that the allocation check sees both kinds.
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "check.hpp"
#include "nsforce/spatial_plant.hpp"
#include "spatial_support.hpp"

// ---- The operator new counter (new_counter.hpp). ----------------------------------------------

#include "new_counter.hpp"

using nsforce_check::g_news;

// Every member compiles (under the strict warnings) for both joint-count kinds.
template class nsforce::SpatialPlant<7>;
template class nsforce::SpatialPlant<nsforce::kRuntimeJoints>;

namespace {

using nsforce::Pole;
using nsforce::SpatialEnvironment;
using nsforce::SpatialFrame;
using nsforce::SpatialJoint;
using nsforce::Status;
using nsforce::Table;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using VectorX = Eigen::VectorXd;
using MatrixX = Eigen::MatrixXd;
constexpr int kRuntime = nsforce::kRuntimeJoints;
template <int N>
using Plant = nsforce::SpatialPlant<N>;
template <int N>
using Robot = nsforce::SpatialRobot<N>;

constexpr double kPi = 3.14159265358979323846;

// The unoptimised Debug build (NaN-initialised; some 300 times slower than Release here) runs the
// long integrations shortened or fewer: the energy runs for 0.1 s, one table stiffness in the
// order check, one contact damping in the static press (settling for 0.5 s, not 1 s). Release runs
// them all at full length.
#ifdef NDEBUG
constexpr bool kFullLength = true;
#else
constexpr bool kFullLength = false;
#endif

// noexcept of the per-step functions (the build stops here if one is not).
template <int N>
constexpr bool per_step_functions_are_noexcept() {
  Plant<N>* p = nullptr;
  const Plant<N>* c = nullptr;
  typename Plant<N>::Vector* v = nullptr;
  const typename Plant<N>::Forces* f = nullptr;
  return noexcept(p->step(*v, *v, *v)) && noexcept(p->acceleration(*v, *v, *v, *v)) &&
         noexcept(p->contacts(*v, *v)) && noexcept(c->mechanical_energy(*v, *v)) &&
         noexcept(c->elastic_energy(*f));
}
static_assert(per_step_functions_are_noexcept<7>(), "SpatialPlant<7>: a per-step function throws");
static_assert(per_step_functions_are_noexcept<kRuntime>(),
              "SpatialPlant<kRuntimeJoints>: a per-step function throws");

// ---- Random parameters and states (spatial_support.hpp, as test_spatial_robot.cpp makes them). --

using nsforce_test::uniform;

/// A random chain of `dof` joints, its TCP and a random gravity vector.
template <int N>
Robot<N> random_robot(std::mt19937& generator, int dof) {
  const nsforce_test::SpatialParameters p = nsforce_test::random_spatial_parameters(generator, dof);
  return Robot<N>(p.joints, p.tcp, p.gravity);
}

template <int N>
nsforce::VectorN<N> random_vector(std::mt19937& generator, int size, double low, double high) {
  return nsforce::VectorN<N>(nsforce_test::uniform_vector(generator, size, low, high));
}

/// The Panda's ready pose (rad).
template <int N>
nsforce::VectorN<N> ready_pose() {
  nsforce::VectorN<N> q(7);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  return q;
}

/// The state (q; dq) as one dynamic vector.
template <int N>
VectorX stacked(const nsforce::VectorN<N>& q, const nsforce::VectorN<N>& dq) {
  VectorX x(q.size() + dq.size());
  x << VectorX(q), VectorX(dq);
  return x;
}

/// `steps` RK4 steps of `plant` at constant `tau`, each required ok.
template <int N>
void run(Plant<N>& plant, nsforce::VectorN<N>& q, nsforce::VectorN<N>& dq,
         const nsforce::VectorN<N>& tau, int steps) {
  int failures = 0;
  for (int k = 0; k < steps; ++k) failures += plant.step(q, dq, tau) == Status::ok ? 0 : 1;
  REQUIRE(failures == 0);
}

/// A table with its normal along +z through `point`, of stiffness `k` and damping `b`.
Table table_at(const Vector3& point, double k, double b) {
  Table table;
  table.point = point;
  table.stiffness = k;
  table.damping = b;
  return table;
}

[[maybe_unused]] Pole make_pole(const Vector3& point, const Vector3& axis, double radius, double k,
                                double b) {
  Pole pole;
  pole.point = point;
  pole.axis = axis;
  pole.radius = radius;
  pole.stiffness = k;
  pole.damping = b;
  return pole;
}

// ---- Energy. -----------------------------------------------------------------------------------

/// Runs `plant` without torque for `duration` s from (q, dq); returns max |E(t) - E(0)| over the
/// largest kinetic energy of the run, E = kinetic + potential (every step).
template <int N>
double energy_drift(Plant<N>& plant, nsforce::VectorN<N> q, nsforce::VectorN<N> dq,
                    double duration) {
  const int n = plant.robot().joint_count();
  const nsforce::VectorN<N> tau = nsforce::VectorN<N>::Zero(n);
  const double start = plant.mechanical_energy(q, dq);
  double largest_kinetic = plant.robot().kinetic_energy(q, dq);
  double largest_change = 0.0;
  const int steps = static_cast<int>(std::lround(duration / plant.dt()));
  for (int k = 0; k < steps; ++k) {
    if (plant.step(q, dq, tau) != Status::ok) return std::numeric_limits<double>::infinity();
    largest_change = std::max(largest_change, std::abs(plant.mechanical_energy(q, dq) - start));
    largest_kinetic = std::max(largest_kinetic, plant.robot().kinetic_energy(q, dq));
  }
  std::printf("    energy: largest |E - E0| = %.3g J, largest kinetic energy %.3g J, |dq| %.3g\n",
              largest_change, largest_kinetic, dq.cwiseAbs().maxCoeff());
  return largest_change / largest_kinetic;
}

TEST(spatial_plant, energy_is_kept_without_torque_and_contacts) {
  const SpatialEnvironment free_space;
  std::mt19937 generator(20261222);
  // The Panda from its ready pose, moved and moving (gravity on), N = 7 and kRuntimeJoints.
  nsforce::VectorN<7> q = ready_pose<7>();
  for (int i = 0; i < 7; ++i) q(i) += 0.3 * std::sin(1.0 + i);
  const nsforce::VectorN<7> dq = random_vector<7>(generator, 7, -1.0, 1.0);
  Plant<7> panda(Robot<7>::panda(), free_space, 1e-4);
  const double duration = kFullLength ? 1.0 : 0.1;  // s
  const double panda_drift = energy_drift(panda, q, dq, duration);
  CHECK(panda_drift < 1e-8);
  Plant<kRuntime> runtime_panda(Robot<kRuntime>::panda(), free_space, 1e-4);
  const double runtime_drift = energy_drift(runtime_panda, nsforce::VectorN<kRuntime>(q),
                                            nsforce::VectorN<kRuntime>(dq), duration);
  CHECK(runtime_drift < 1e-8);
  // A random 7-joint chain with a random gravity vector.
  Plant<7> chain(random_robot<7>(generator, 7), free_space, 1e-4);
  const double chain_drift = energy_drift(chain, random_vector<7>(generator, 7, -kPi, kPi),
                                          random_vector<7>(generator, 7, -1.0, 1.0), duration);
  CHECK(chain_drift < 1e-8);
  std::printf("    drift / largest kinetic energy: Panda %.3g, runtime Panda %.3g, chain %.3g\n",
              panda_drift, runtime_drift, chain_drift);
}

}  // namespace

namespace {

// ---- Order of convergence. ---------------------------------------------------------------------

/// The state (q; dq) after `duration` s at the step `dt`, from (q, dq) at constant tau; with
/// `smallest_force`, the smallest normal force of the table (N) after each step.
template <int N>
VectorX state_after(const Robot<N>& robot, const SpatialEnvironment& environment, double dt,
                    double duration, nsforce::VectorN<N> q, nsforce::VectorN<N> dq,
                    const nsforce::VectorN<N>& tau, double* smallest_force = nullptr) {
  Plant<N> plant(robot, environment, dt);
  const int steps = static_cast<int>(std::lround(duration / dt));
  if (smallest_force == nullptr) {
    run(plant, q, dq, tau, steps);
    return stacked<N>(q, dq);
  }
  *smallest_force = std::numeric_limits<double>::infinity();
  int failures = 0;
  for (int k = 0; k < steps; ++k) {
    failures += plant.step(q, dq, tau) == Status::ok ? 0 : 1;
    *smallest_force = std::min(*smallest_force, -plant.contacts(q, dq).tcp_wrench(2));
  }
  REQUIRE(failures == 0);
  return stacked<N>(q, dq);
}

/// The errors at `duration` of the steps dt0, dt0/2, dt0/4, dt0/8 against dt0/128 (the finest
/// step over 16), and the ratios of successive errors (16 for a fourth-order method). With
/// `smallest_force`, the reference run's smallest normal force of the table (N).
template <int N>
std::vector<double> error_ratios(const Robot<N>& robot, const SpatialEnvironment& environment,
                                 double dt0, double duration, const nsforce::VectorN<N>& q,
                                 const nsforce::VectorN<N>& dq, const nsforce::VectorN<N>& tau,
                                 double* smallest_force = nullptr) {
  const VectorX reference =
      state_after(robot, environment, dt0 / 128.0, duration, q, dq, tau, smallest_force);
  std::vector<double> errors;
  for (int halvings = 0; halvings < 4; ++halvings) {
    const double dt = dt0 / static_cast<double>(1 << halvings);
    errors.push_back((state_after(robot, environment, dt, duration, q, dq, tau) - reference)
                         .cwiseAbs()
                         .maxCoeff());
  }
  std::vector<double> ratios;
  for (std::size_t k = 0; k + 1 < errors.size(); ++k) ratios.push_back(errors[k] / errors[k + 1]);
  std::printf("    errors %.3g %.3g %.3g %.3g, ratios %.3f %.3f %.3f\n", errors[0], errors[1],
              errors[2], errors[3], ratios[0], ratios[1], ratios[2]);
  return ratios;
}

TEST(spatial_plant, fourth_order_without_contacts) {
  const auto panda = Robot<7>::panda();
  nsforce::VectorN<7> q = ready_pose<7>();
  for (int i = 0; i < 7; ++i) q(i) += 0.3 * std::sin(1.0 + i);
  std::mt19937 generator(7);
  const nsforce::VectorN<7> dq = random_vector<7>(generator, 7, -1.0, 1.0);
  const nsforce::VectorN<7> tau = 0.5 * panda.gravity_torque(q);
  const std::vector<double> ratios =
      error_ratios(panda, SpatialEnvironment{}, 0.01, 0.2, q, dq, tau);
  for (double ratio : ratios) CHECK(std::abs(ratio / 16.0 - 1.0) < 0.15);
}

/// The Panda at its ready pose, moving at dq, held by a constant torque tau = g(q0) + J(q0)^T
/// (0, 0, -k pen0, 0, 0, 0) against a table of stiffness k (N/m) and damping b (N s/m) that its TCP
/// sphere (radius 1 cm) penetrates by pen0 (m) at the start.
struct PressedPanda {
  Robot<7> robot = Robot<7>::panda();
  nsforce::VectorN<7> q = ready_pose<7>();
  nsforce::VectorN<7> dq;
  nsforce::VectorN<7> tau;
  SpatialEnvironment environment;

  PressedPanda(double k, double b, double pen0, const nsforce::VectorN<7>& velocity)
      : dq(velocity) {
    nsforce::SpatialRobotData<7> data;
    robot.compute_forward_terms(q, dq, data);
    const double tip = 0.01;
    environment = SpatialEnvironment(
        true, table_at(data.tcp_position - Vector3(0, 0, tip - pen0), k, b), tip, {}, {});
    Eigen::Matrix<double, 6, 1> push = Eigen::Matrix<double, 6, 1>::Zero();
    push(2) = -k * pen0;
    tau = data.gravity_torque + data.jacobian.transpose() * push;
  }
};

TEST(spatial_plant, fourth_order_in_sustained_contact) {
  // Pressed 5 mm into the default table (1e4 N/m) and into a soft one (2e3 N/m), moving at up to
  // 0.2 rad/s: the normal force stays positive over the 0.2 s (the max() of the contact law never
  // acts), so the right-hand side is smooth and the order is RK4's own.
  std::mt19937 generator(8);
  const nsforce::VectorN<7> dq = random_vector<7>(generator, 7, -0.2, 0.2);
  constexpr double kDt0 = 0.005;  // s: 5, 2.5, 1.25 and 0.625 ms against 39 us
  for (const double k : {1e4, 2e3}) {
    if (!kFullLength && k != 1e4) continue;
    SCOPED_CONTEXT("k = ", k);
    const PressedPanda pressed(k, 20.0, 5e-3, dq);
    double smallest = 0.0;
    std::printf("    k = %g N/m, pressed 5 mm:\n", k);
    const std::vector<double> ratios = error_ratios(pressed.robot, pressed.environment, kDt0, 0.2,
                                                    pressed.q, pressed.dq, pressed.tau, &smallest);
    std::printf("      normal force >= %.3g N\n", smallest);
    CHECK(smallest > 1.0);
    for (double ratio : ratios) CHECK(std::abs(ratio / 16.0 - 1.0) < 0.15);
  }
  if (!kFullLength) return;
  // Pressed 1 mm only: the TCP leaves the table and comes back within the 0.2 s, and the kink of
  // the force at each switch costs the order (ratios 2.4, 3.4, 5.2 from 10 ms at 2e3 N/m when this
  // was written): only that the error falls is checked.
  const PressedPanda light(2e3, 20.0, 1e-3, dq);
  double smallest = 0.0;
  std::printf("    k = 2e3 N/m, pressed 1 mm:\n");
  const std::vector<double> ratios = error_ratios(light.robot, light.environment, 0.01, 0.2,
                                                  light.q, light.dq, light.tau, &smallest);
  std::printf("      normal force >= %.3g N\n", smallest);
  CHECK(smallest == 0.0);
  CHECK(ratios[0] * ratios[1] * ratios[2] > 16.0);
}

}  // namespace

namespace {

// ---- The acceleration and the contact forces. --------------------------------------------------

/// The Panda's pose with its forearm beside a vertical pole (tests/cpp/test_spatial_environment.cpp
/// uses it too): the arm lies in the x-z plane.
template <int N>
nsforce::VectorN<N> elbow_pose() {
  nsforce::VectorN<N> q(7);
  q << 0.0, 0.8, 0.0, -1.0, 0.0, 1.8, 0.785;
  return q;
}

/// At elbow_pose(): a vertical pole of radius 3 cm that the forearm's 6 cm capsule penetrates by
/// 1 cm, 5 cm past the elbow, and (with `table`) a table 2 mm into the TCP's 1 cm sphere.
SpatialEnvironment elbow_environment(bool table) {
  const auto panda = Robot<7>::panda();
  nsforce::SpatialRobotData<7> data;
  panda.compute_forward_terms(elbow_pose<7>(), nsforce::VectorN<7>::Zero(), data);
  const Vector3 elbow = data.origins[3];
  const Vector3 forearm = (data.origins[4] - elbow).normalized();
  const Vector3 beside = elbow + 0.05 * forearm + Vector3(0, 0.08, 0);
  return SpatialEnvironment(table, table_at(data.tcp_position - Vector3(0, 0, 0.008), 1e4, 20.0),
                            0.01, std::vector<double>(7, 0.06),
                            {make_pole(beside, Vector3::UnitZ(), 0.03, 2e4, 20.0)});
}

/// qdd from SpatialRobot::forward_dynamics plus H^-1 tau_E, tau_E from the environment at a
/// workspace of its own, H^-1 by a dynamic-size LU solve.
template <int N>
VectorX independent_acceleration(const Robot<N>& robot, const SpatialEnvironment& environment,
                                 const nsforce::VectorN<N>& q, const nsforce::VectorN<N>& dq,
                                 const nsforce::VectorN<N>& tau, bool& touching) {
  nsforce::SpatialRobotData<N> data(robot.joint_count());
  robot.compute(q, dq, data);
  nsforce::SpatialContactForces<N> forces =
      environment.template make_forces<N>(robot.joint_count());
  environment.evaluate(robot, data, forces);
  touching = forces.table_contact || forces.pole_contact;
  const MatrixX h = robot.mass_matrix(q);
  return VectorX(robot.forward_dynamics(q, dq, tau)) +
         h.partialPivLu().solve(VectorX(forces.joint_torque));
}

template <int N>
void check_acceleration(const Robot<N>& robot, const SpatialEnvironment& environment,
                        const nsforce::VectorN<N>& center, std::mt19937& generator, int states,
                        int& touching_states) {
  Plant<N> plant(robot, environment, 1e-4);
  const int n = robot.joint_count();
  for (int sample = 0; sample < states; ++sample) {
    SCOPED_CONTEXT("sample ", sample);
    const nsforce::VectorN<N> q = center + random_vector<N>(generator, n, -0.01, 0.01);
    const nsforce::VectorN<N> dq = random_vector<N>(generator, n, -0.5, 0.5);
    const nsforce::VectorN<N> tau = random_vector<N>(generator, n, -20.0, 20.0);
    nsforce::VectorN<N> qdd(n);
    REQUIRE(plant.acceleration(q, dq, tau, qdd));
    bool touching = false;
    const VectorX expected = independent_acceleration(robot, environment, q, dq, tau, touching);
    EXPECT_EIGEN_NEAR(VectorX(qdd), expected, 1e-10);
    if (touching) ++touching_states;
  }
}

TEST(spatial_plant, acceleration_is_forward_dynamics_plus_the_contact_torque) {
  std::mt19937 generator(11);
  int touching = 0;
  // The Panda at its elbow pose against the table and the pole, N = 7 and kRuntimeJoints.
  const SpatialEnvironment environment = elbow_environment(true);
  check_acceleration(Robot<7>::panda(), environment, elbow_pose<7>(), generator, 20, touching);
  check_acceleration(Robot<kRuntime>::panda(), environment, elbow_pose<kRuntime>(), generator, 20,
                     touching);
  CHECK(touching >= 30);
  // A random 6-joint chain whose TCP sphere sits 5 mm into a table, and free.
  const Robot<kRuntime> chain = random_robot<kRuntime>(generator, 6);
  const nsforce::VectorN<kRuntime> q = random_vector<kRuntime>(generator, 6, -kPi, kPi);
  const Vector3 tcp = chain.tcp_position(q);
  const SpatialEnvironment table(true, table_at(tcp + Vector3(0, 0, 0.005), 1e4, 20.0), 0.0, {},
                                 {});
  int chain_touching = 0;
  check_acceleration(chain, table, q, generator, 20, chain_touching);
  CHECK(chain_touching >= 10);
  check_acceleration(chain, SpatialEnvironment{}, q, generator, 5, chain_touching);
}

TEST(spatial_plant, a_pole_force_enters_as_h_inverse_jc_transpose_f) {
  // The plant with the pole and without: the accelerations differ by H^-1 J_c^T f, J_c the
  // Jacobian of the contact's material point by central differences of its position.
  const auto panda = Robot<7>::panda();
  const nsforce::VectorN<7> q = elbow_pose<7>();
  nsforce::VectorN<7> dq;
  dq << 0.1, -0.2, 0.3, 0.1, -0.3, 0.2, 0.5;
  const nsforce::VectorN<7> tau = nsforce::VectorN<7>::Constant(1.5);
  Plant<7> with_pole(panda, elbow_environment(false), 1e-4);
  Plant<7> free(panda, SpatialEnvironment{}, 1e-4);
  const nsforce::SpatialContactForces<7> forces = with_pole.contacts(q, dq);
  REQUIRE(forces.link_contact_count == 1U);
  CHECK(!forces.table_contact);
  const nsforce::SpatialLinkContact contact = forces.link_contacts[0];
  CHECK_EQ(contact.link, 3);
  CHECK(contact.force.norm() > 100.0);
  EXPECT_EIGEN_NEAR(forces.pole_forces[0], contact.force, 1e-15);
  // The material point: fixed in link 3's frame.
  nsforce::SpatialRobotData<7> data;
  panda.compute_forward_terms(q, dq, data);
  const Vector3 local = data.rotations[3].transpose() * (contact.point - data.origins[3]);
  const auto position = [&](const nsforce::VectorN<7>& angles) {
    nsforce::SpatialRobotData<7> moved;
    panda.compute_forward_terms(angles, dq, moved);
    return Vector3(moved.origins[3] + moved.rotations[3] * local);
  };
  Eigen::Matrix<double, 3, 7> jc;
  constexpr double h = 1e-6;
  for (int j = 0; j < 7; ++j) {
    nsforce::VectorN<7> plus = q;
    nsforce::VectorN<7> minus = q;
    plus(j) += h;
    minus(j) -= h;
    jc.col(j) = (position(plus) - position(minus)) / (2.0 * h);
  }
  const VectorX torque = jc.transpose() * contact.force;
  nsforce::VectorN<7> qdd_pole;
  nsforce::VectorN<7> qdd_free;
  REQUIRE(with_pole.acceleration(q, dq, tau, qdd_pole));
  REQUIRE(free.acceleration(q, dq, tau, qdd_free));
  const VectorX change = MatrixX(panda.mass_matrix(q)).partialPivLu().solve(torque);
  EXPECT_EIGEN_NEAR(VectorX(qdd_pole - qdd_free), change, 1e-8);
  CHECK(change.norm() > 1.0);
}

// ---- A static press. ---------------------------------------------------------------------------

/// The Panda at its ready pose pressed into a table (1e4 N/m, damping b) by tau = g(q) + J^T (0, 0,
/// -F, 0, 0, 0) - c H dq, recomputed every plant step (the damping c = kJointDamping brings every
/// joint to rest); returns the settled penetration's relative error from F / k after `duration` s,
/// and the settled TCP wrench.
constexpr double kJointDamping = 60.0;  // 1/s

double settled_press(double b, double force, double duration, Eigen::Matrix<double, 6, 1>& wrench) {
  const auto panda = Robot<7>::panda();
  nsforce::VectorN<7> q = ready_pose<7>();
  nsforce::VectorN<7> dq = nsforce::VectorN<7>::Zero();
  const Vector3 tcp = panda.tcp_position(q);
  const double k = 1e4;
  const SpatialEnvironment environment(true, table_at(tcp - Vector3(0, 0, 0.01), k, b), 0.01, {},
                                       {});
  Plant<7> plant(panda, environment, 1e-4);
  nsforce::SpatialRobotData<7> data;
  Eigen::Matrix<double, 6, 1> push = Eigen::Matrix<double, 6, 1>::Zero();
  push(2) = -force;
  const int steps = static_cast<int>(std::lround(duration / plant.dt()));
  for (int step = 0; step < steps; ++step) {
    panda.compute_forward_terms(q, dq, data);
    const nsforce::VectorN<7> tau = data.gravity_torque + data.jacobian.transpose() * push -
                                    kJointDamping * data.mass_matrix * dq;
    if (plant.step(q, dq, tau) != Status::ok) return std::numeric_limits<double>::infinity();
  }
  const auto& forces = plant.contacts(q, dq);
  wrench = forces.tcp_wrench;
  std::printf("    b = %g N s/m: penetration %.12g mm (F / k = %.12g mm), |dq| %.3g rad/s\n", b,
              1e3 * forces.table_penetration, 1e3 * force / k, dq.cwiseAbs().maxCoeff());
  return std::abs(forces.table_penetration - force / k) / (force / k);
}

TEST(spatial_plant, a_static_press_settles_at_force_over_stiffness) {
  constexpr double kForce = 10.0;  // N: 1 mm into 1e4 N/m
  for (const double b : {20.0, 200.0}) {
    if (!kFullLength && b != 20.0) continue;
    SCOPED_CONTEXT("b = ", b);
    Eigen::Matrix<double, 6, 1> wrench;
    const double error = settled_press(b, kForce, kFullLength ? 1.0 : 0.5, wrench);
    CHECK(error < 1e-6);
    // What the TCP exerts on the table: F down, no moment (the normal passes through the TCP).
    Eigen::Matrix<double, 6, 1> expected = Eigen::Matrix<double, 6, 1>::Zero();
    expected(2) = -kForce;
    EXPECT_EIGEN_NEAR_FLOOR(wrench, expected, 1e-6, kForce);
    std::printf("    relative penetration error %.3g\n", error);
  }
}

}  // namespace

namespace {

// ---- The stable step of a stiff contact. -------------------------------------------------------

/// The Panda at its ready pose on the default table (1e4 N/m, undamped here), pressed 1 mm in by
/// tau = g(q0) + J(q0)^T (0, 0, -10 N, 0, 0, 0) held constant, moving down at 1 cm/s (the joint
/// rates of that TCP velocity of least kinetic energy): for 1 s at dt, returns the smallest and the
/// largest penetration (m). Sets `stable_step` to 2.8 / sqrt(k / m), m the TCP's effective mass
/// along the table's normal, 1 / (n^T J H^-1 J^T n) (docs/method.md#the-spatial-plant).
Vector3 oscillation_at(double dt_fraction, double& mass, double& stable_step) {
  const auto panda = Robot<7>::panda();
  const nsforce::VectorN<7> q0 = ready_pose<7>();
  nsforce::SpatialRobotData<7> data;
  panda.compute_forward_terms(q0, nsforce::VectorN<7>::Zero(), data);
  const VectorX jz = data.jacobian.row(2).transpose();
  const VectorX h_inverse_jz = MatrixX(data.mass_matrix).partialPivLu().solve(jz);
  mass = 1.0 / jz.dot(h_inverse_jz);
  const double k = 1e4;
  const double force = 10.0;
  stable_step = 2.8 / std::sqrt(k / mass);
  const Vector3 top = data.tcp_position + Vector3(0, 0, force / k);
  const SpatialEnvironment environment(true, table_at(top, k, 0.0), 0.0, {}, {});
  Eigen::Matrix<double, 6, 1> push = Eigen::Matrix<double, 6, 1>::Zero();
  push(2) = -force;
  const nsforce::VectorN<7> tau = data.gravity_torque + data.jacobian.transpose() * push;
  Plant<7> plant(panda, environment, dt_fraction * stable_step);
  nsforce::VectorN<7> q = q0;
  nsforce::VectorN<7> dq = nsforce::VectorN<7>(-0.01 * mass * h_inverse_jz);
  Vector3 range(std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                0.0);
  const int steps = static_cast<int>(1.0 / plant.dt());
  for (int step = 0; step < steps; ++step) {
    if (plant.step(q, dq, tau) != Status::ok) return Vector3::Constant(std::nan(""));
    const double penetration = top.z() - plant.robot().tcp_position(q).z();
    range(0) = std::min(range(0), penetration);
    range(1) = std::max(range(1), penetration);
  }
  range(2) = steps;
  return range;
}

TEST(spatial_plant, the_stable_step_of_the_default_table_is_as_documented) {
  // The docs' figures for the Panda at its ready pose: m = 2.97 kg, dt < 2.8 / sqrt(1e4 / m) = 48
  // ms. At 0.9 of that step the contact's oscillation (0.17 mm about 1 mm) stays bounded (RK4 damps
  // it); at 1.2 it grows until the TCP bounces off the table (the growth stops there: the contact
  // cannot pull). Between the two, at 1.02 to 1.05 of 2.83 / sqrt(k / m), it grew to 0.6 mm.
  double mass = 0.0;
  double stable_step = 0.0;
  const Vector3 below = oscillation_at(0.9, mass, stable_step);
  const Vector3 above = oscillation_at(1.2, mass, stable_step);
  std::printf(
      "    m = %.4f kg, stable step %.4g s; at 0.9 of it the penetration stays within "
      "%.4g..%.4g mm, at 1.2 it reaches %.4g..%.4g mm\n",
      mass, stable_step, 1e3 * below(0), 1e3 * below(1), 1e3 * above(0), 1e3 * above(1));
  CHECK_NEAR(mass, 2.97, 0.005);
  CHECK_NEAR(stable_step, 0.048, 0.0005);
  CHECK(below(2) > 20.0);  // steps
  CHECK(below(0) > 0.8e-3 && below(1) < 1.2e-3);
  CHECK(above(0) < 0.0);  // the TCP bounced off the table
}

// ---- The elastic energy. -----------------------------------------------------------------------

TEST(spatial_plant, an_undamped_press_keeps_the_energy_with_the_springs) {
  // Without contact damping, a constant torque (whose potential is -tau . q) and a sustained
  // contact, T + V + 1/2 k pen^2 - tau . q is kept as the free arm's energy is.
  std::mt19937 generator(8);
  const PressedPanda pressed(2e3, 0.0, 5e-3, random_vector<7>(generator, 7, -0.2, 0.2));
  Plant<7> plant(pressed.robot, pressed.environment, 1e-4);
  nsforce::VectorN<7> q = pressed.q;
  nsforce::VectorN<7> dq = pressed.dq;
  const auto energy = [&] {
    return plant.mechanical_energy(q, dq) + plant.elastic_energy(plant.contacts(q, dq)) -
           pressed.tau.dot(q);
  };
  const double start = energy();
  double largest_change = 0.0;
  double largest_kinetic = 0.0;
  double smallest_penetration = std::numeric_limits<double>::infinity();
  double largest_elastic = 0.0;
  for (int step = 0; step < 2000; ++step) {  // 0.2 s
    REQUIRE(plant.step(q, dq, pressed.tau) == Status::ok);
    largest_change = std::max(largest_change, std::abs(energy() - start));
    largest_kinetic = std::max(largest_kinetic, pressed.robot.kinetic_energy(q, dq));
    const auto& forces = plant.contacts(q, dq);
    smallest_penetration = std::min(smallest_penetration, forces.table_penetration);
    largest_elastic = std::max(largest_elastic, plant.elastic_energy(forces));
  }
  std::printf(
      "    undamped press: |E - E0| <= %.3g J, largest kinetic %.3g J, elastic %.3g J, "
      "penetration >= %.3g mm\n",
      largest_change, largest_kinetic, largest_elastic, 1e3 * smallest_penetration);
  CHECK(smallest_penetration > 0.0);  // in contact throughout
  CHECK(largest_elastic > 0.01);
  CHECK(largest_change < 1e-8 * largest_kinetic);
  // The helper's sum: 1/2 k pen^2 of the table and of each pole-link contact.
  const SpatialEnvironment environment = elbow_environment(true);
  Plant<7> elbow(Robot<7>::panda(), environment, 1e-4);
  const auto& forces = elbow.contacts(elbow_pose<7>(), nsforce::VectorN<7>::Zero());
  REQUIRE(forces.link_contact_count == 1U);
  CHECK_NEAR(forces.table_penetration, 2e-3, 1e-12);
  CHECK_NEAR(forces.link_contacts[0].penetration, 1e-2, 1e-12);
  CHECK_NEAR(elbow.elastic_energy(forces), 0.5 * 1e4 * 4e-6 + 0.5 * 2e4 * 1e-4, 1e-12);
}

// ---- Refused construction and input. -----------------------------------------------------------

TEST(spatial_plant, every_field_is_refused_by_name) {
  const auto panda = Robot<7>::panda();
  const SpatialEnvironment free_space;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_NOTHROW(Plant<7>(panda, free_space, 1e-4));
  CHECK_THROWS_WITH(Plant<7>(panda, free_space, 0.0), std::invalid_argument,
                    "dt must be positive and finite, got 0");
  CHECK_THROWS_WITH(Plant<7>(panda, free_space, -1e-4), std::invalid_argument,
                    "dt must be positive and finite, got -1e-04");
  CHECK_THROWS_WITH(Plant<7>(panda, free_space, nan), std::invalid_argument,
                    "dt must be positive and finite, got nan");
  CHECK_THROWS_WITH(Plant<7>(panda, free_space, inf), std::invalid_argument,
                    "dt must be positive and finite, got inf");
  // With poles, one link radius per joint of the robot.
  const SpatialEnvironment four(true, Table{}, 0.0, {0.05, 0.05, 0.05, 0.05}, {Pole{}});
  CHECK_THROWS_WITH(Plant<7>(panda, four, 1e-4), std::invalid_argument,
                    "link_radii must have 7 entries (one per joint of the robot, the environment "
                    "has poles), got 4");
  const SpatialEnvironment seven(true, Table{}, 0.0, std::vector<double>(7, 0.05), {Pole{}});
  CHECK_NOTHROW(Plant<7>(panda, seven, 1e-4));
  std::mt19937 generator(3);
  const Robot<kRuntime> six = random_robot<kRuntime>(generator, 6);
  CHECK_THROWS_WITH(Plant<kRuntime>(six, seven, 1e-4), std::invalid_argument,
                    "link_radii must have 6 entries");
  // Without poles the radii are not used: any count.
  const SpatialEnvironment no_poles(true, Table{}, 0.0, {0.05, 0.05}, {});
  CHECK_NOTHROW(Plant<7>(panda, no_poles, 1e-4));
  CHECK_NOTHROW(Plant<kRuntime>(six, no_poles, 1e-4));
  // The accessors give back what was built.
  const Plant<7> plant(panda, seven, 2.5e-4);
  CHECK_EQ(plant.dt(), 2.5e-4);
  CHECK_EQ(plant.environment().poles().size(), std::size_t{1});
  CHECK_EQ(plant.robot().joint_count(), 7);
}

/// Bit equality of two vectors (NaN included).
template <int N>
bool same_bits(const nsforce::VectorN<N>& a, const nsforce::VectorN<N>& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    const double x = a(i);
    const double y = b(i);
    if (std::memcmp(&x, &y, sizeof(double)) != 0) return false;
  }
  return true;
}

template <int N>
void check_non_finite_input() {
  Plant<N> plant(Robot<N>::panda(), elbow_environment(true), 1e-4);
  const nsforce::VectorN<N> q0 = elbow_pose<N>();
  const nsforce::VectorN<N> dq0 = nsforce::VectorN<N>::Constant(7, 0.1);
  const nsforce::VectorN<N> tau0 = nsforce::VectorN<N>::Constant(7, 2.0);
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
        -std::numeric_limits<double>::infinity()}) {
    for (int field = 0; field < 3; ++field) {
      for (int joint : {0, 6}) {
        SCOPED_CONTEXT("field ", field, ", joint ", joint, ", value ", bad);
        nsforce::VectorN<N> q = q0;
        nsforce::VectorN<N> dq = dq0;
        nsforce::VectorN<N> tau = tau0;
        (field == 0 ? q : field == 1 ? dq : tau)(joint) = bad;
        const nsforce::VectorN<N> q_before = q;
        const nsforce::VectorN<N> dq_before = dq;
        CHECK_EQ(plant.step(q, dq, tau), Status::invalid_input);
        CHECK(same_bits<N>(q, q_before));
        CHECK(same_bits<N>(dq, dq_before));
      }
    }
  }
  // A finite state whose terms overflow: the stage fails, the state shows it.
  nsforce::VectorN<N> q = q0;
  nsforce::VectorN<N> dq = nsforce::VectorN<N>::Constant(7, 1e200);
  CHECK_EQ(plant.step(q, dq, tau0), Status::factorization_failed);
  CHECK(!(q.allFinite() && dq.allFinite()));
  nsforce::VectorN<N> qdd(7);
  CHECK(!plant.acceleration(q0, nsforce::VectorN<N>::Constant(7, 1e200), tau0, qdd));
  // And a good step after them.
  q = q0;
  dq = dq0;
  CHECK_EQ(plant.step(q, dq, tau0), Status::ok);
}

TEST(spatial_plant, non_finite_input_is_refused_with_the_state_unchanged) {
  check_non_finite_input<7>();
  check_non_finite_input<kRuntime>();
}

TEST(spatial_plant, wrong_sizes_are_refused_for_the_runtime_joint_count) {
  using Vector = nsforce::VectorN<kRuntime>;
  Plant<kRuntime> plant(Robot<kRuntime>::panda(), elbow_environment(true), 1e-4);
  const Vector q0 = elbow_pose<kRuntime>();
  const Vector right = Vector::Constant(7, 0.1);
  for (const int size : {0, 6}) {
    SCOPED_CONTEXT("size ", size);
    const Vector wrong = Vector::Constant(size, 0.1);
    for (int field = 0; field < 3; ++field) {
      SCOPED_CONTEXT("field ", field);
      Vector q = field == 0 ? wrong : q0;
      Vector dq = field == 1 ? wrong : right;
      const Vector tau = field == 2 ? wrong : right;
      const Vector q_before = q;
      const Vector dq_before = dq;
      CHECK_EQ(plant.step(q, dq, tau), Status::invalid_input);
      CHECK(same_bits<kRuntime>(q, q_before));
      CHECK(same_bits<kRuntime>(dq, dq_before));
      Vector qdd;
      CHECK(!plant.acceleration(q, dq, tau, qdd));
      CHECK_EQ(qdd.size(), 7);
      CHECK(qdd.hasNaN());
      if (field < 2) {
        const auto& forces = plant.contacts(q, dq);
        CHECK(forces.size_mismatch);
        CHECK(!forces.table_contact && !forces.pole_contact);
        CHECK(forces.joint_torque.isZero(0.0));
      }
    }
  }
  // The right sizes touch the table and the pole.
  const auto& forces = plant.contacts(q0, right);
  CHECK(!forces.size_mismatch);
  CHECK(forces.table_contact && forces.pole_contact);
}

// ---- No allocation. ----------------------------------------------------------------------------

/// step(), acceleration(), contacts() and the energies at 50 states in contact with the table and
/// the pole, the refused inputs included, with Eigen's allocation forbidden (an Eigen allocation
/// aborts) and operator new counted: returns the count.
template <int N>
std::uint64_t plant_allocations(int& touching) {
  using Vector = nsforce::VectorN<N>;
  Plant<N> plant(Robot<N>::panda(), elbow_environment(true), 1e-4);
  const Vector q0 = elbow_pose<N>();
  Vector q = q0;
  Vector dq = Vector::Zero(7);
  const Vector tau = plant.robot().gravity_torque(q0);
  Vector qdd(7);
  Vector bad = Vector::Constant(7, std::numeric_limits<double>::quiet_NaN());
  Vector small = Vector::Zero(N == kRuntime ? 6 : 7);
  double sink = 0.0;
  const std::uint64_t before = g_news.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 50; ++k) {
    const bool stepped = plant.step(q, dq, tau) == Status::ok;
    const bool accelerated = plant.acceleration(q, dq, tau, qdd);
    const auto& forces = plant.contacts(q, dq);
    if (stepped && accelerated && forces.table_contact && forces.pole_contact) ++touching;
    sink += plant.mechanical_energy(q, dq) + plant.elastic_energy(forces) + qdd.sum();
    sink += static_cast<double>(plant.step(bad, dq, tau));
    sink += static_cast<double>(plant.step(q, bad, tau)) + (plant.acceleration(q, bad, tau, qdd));
    sink += static_cast<double>(plant.step(small, dq, tau));
    sink += static_cast<double>(plant.contacts(small, dq).size_mismatch);
  }
  Eigen::internal::set_is_malloc_allowed(true);
  const std::uint64_t calls = g_news.load() - before;
  CHECK(std::isfinite(sink) || std::isnan(sink));
  return calls;
}

TEST(spatial_plant, step_acceleration_and_contacts_do_not_allocate) {
  int touching = 0;
  CHECK_EQ(plant_allocations<7>(touching), 0U);
  CHECK_EQ(plant_allocations<kRuntime>(touching), 0U);
  CHECK(touching >= 90);
  // The counter counts (a control).
  const std::uint64_t control = g_news.load();
  const std::vector<double>* allocated = new std::vector<double>(3, 1.0);
  CHECK(g_news.load() - control >= 2U);
  delete allocated;
}

}  // namespace
