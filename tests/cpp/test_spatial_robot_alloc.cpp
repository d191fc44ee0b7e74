// Real-time guarantees of SpatialRobot's per-state functions and of the spatial controller's step
// (RobotTaskController on the Panda, pose and position tasks): noexcept, and no heap allocation
// after construction, for a compile-time N and for kRuntimeJoints, at finite and non-finite states,
// near singularities, under the output limits; and the step's statuses and safe torques on each
// of those paths (the README's real-time promises, as test_realtime_alloc.cpp checks them for the
// planar controller). Then promises 3 and 6 of docs/realtime.md on the same controllers, as
// test_realtime_input.cpp and test_realtime_limits.cpp check them for the planar one: every
// invalid input field gives the exact safe torque of each safe mode, bit for bit
// (spatial_controller_input.*), and the torque and rate limits hold after every step of seeded
// random closed-loop sequences (spatial_controller_limits.*).
//
// Two independent checks at once, as in test_realtime_alloc.cpp: Eigen's own (this executable is
// built with EIGEN_RUNTIME_NO_MALLOC and an eigen_assert that aborts in every build type,
// realtime_eigen_assert.hpp, force-included), and a counter of the C allocation functions and of
// every form of operator new, defined below (it also sees std::vector, std::string, exceptions).
// A control test shows that the counter does detect an allocation.
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <iostream>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "bit_checks.hpp"
#include "check.hpp"
#include "nsforce/robot_task_controller.hpp"
#include "nsforce/spatial_robot.hpp"

// ---- The allocation counter. -------------------------------------------------------------------

namespace {
std::atomic<std::uint64_t> g_allocations{0};
inline void count_allocation() noexcept { g_allocations.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* pointer, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void __libc_free(void* pointer) noexcept;

void* malloc(std::size_t size) noexcept {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  count_allocation();
  return __libc_realloc(pointer, size);
}
void free(void* pointer) noexcept { __libc_free(pointer); }
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_allocation();
  if (alignment == 0 || (alignment & (alignment - 1)) != 0 || alignment % sizeof(void*) != 0) {
    return EINVAL;
  }
  void* const pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}
}

namespace {
void* counted_new(std::size_t size, std::size_t alignment) {
  count_allocation();
  if (size == 0) size = 1;
  void* const pointer = alignment <= alignof(std::max_align_t) ? __libc_malloc(size)
                                                               : __libc_memalign(alignment, size);
  if (pointer == nullptr) throw std::bad_alloc();
  return pointer;
}
void* counted_new_nothrow(std::size_t size, std::size_t alignment) noexcept {
  try {
    return counted_new(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
constexpr std::size_t kDefault = alignof(std::max_align_t);
}  // namespace

void* operator new(std::size_t size) { return counted_new(size, kDefault); }
void* operator new[](std::size_t size) { return counted_new(size, kDefault); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, kDefault);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, kDefault);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return counted_new(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return counted_new(size, static_cast<std::size_t>(alignment));
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, static_cast<std::size_t>(alignment));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, static_cast<std::size_t>(alignment));
}
void operator delete(void* pointer) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer, std::size_t) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::size_t, std::align_val_t) noexcept {
  __libc_free(pointer);
}
void operator delete[](void* pointer, std::size_t, std::align_val_t) noexcept {
  __libc_free(pointer);
}
void operator delete(void* pointer, const std::nothrow_t&) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { __libc_free(pointer); }

namespace {

/// Runs `body` with Eigen's heap allocation forbidden (an Eigen allocation aborts) and returns the
/// number of allocation calls it made.
template <typename Body>
std::uint64_t count_allocations(Body&& body) {
  const std::uint64_t before = g_allocations.load();
  Eigen::internal::set_is_malloc_allowed(false);
  body();
  Eigen::internal::set_is_malloc_allowed(true);
  return g_allocations.load() - before;
}

inline void escape(const void* pointer) { asm volatile("" : : "g"(pointer) : "memory"); }

constexpr int kStates = 50;

template <int N>
using Robot = nsforce::SpatialRobot<N>;

// noexcept of every per-state function (the build stops here if one is not).
template <int N>
constexpr bool per_state_functions_are_noexcept() {
  using R = Robot<N>;
  using V = typename R::Vector;
  const R* r = nullptr;
  const V* v = nullptr;
  typename R::Data* d = nullptr;
  return noexcept(r->compute(*v, *v, *d)) && noexcept(r->compute_forward_terms(*v, *v, *d)) &&
         noexcept(r->tcp_position(*v)) && noexcept(r->tcp_rotation(*v)) &&
         noexcept(r->jacobian(*v)) && noexcept(r->jacobian_dot(*v, *v)) &&
         noexcept(r->jacobian_derivatives(*v)) && noexcept(r->mass_matrix(*v)) &&
         noexcept(r->coriolis_matrix(*v, *v)) && noexcept(r->coriolis_torque(*v, *v)) &&
         noexcept(r->gravity_torque(*v)) && noexcept(r->forward_dynamics(*v, *v, *v)) &&
         noexcept(r->forward_dynamics(*d, *v)) && noexcept(r->kinetic_energy(*v, *v)) &&
         noexcept(r->potential_energy(*v));
}
static_assert(per_state_functions_are_noexcept<7>(),
              "SpatialRobot<7>: a per-state function throws");
static_assert(per_state_functions_are_noexcept<nsforce::kRuntimeJoints>(),
              "SpatialRobot<kRuntimeJoints>: a per-state function throws");

/// Every per-state function at kStates states (every fifth with a NaN angle, every fifth with an
/// infinite rate): no allocation.
template <int N>
void check_no_allocation() {
  const Robot<N> robot = Robot<N>::panda();
  using V = typename Robot<N>::Vector;
  typename Robot<N>::Data data(7);
  typename Robot<N>::Data empty;  // a kRuntimeJoints workspace of another size is fitted in place
  double sink = 0.0;
  const std::uint64_t calls = count_allocations([&] {
    for (int k = 0; k < kStates; ++k) {
      V q(7);
      V dq(7);
      V tau(7);
      for (int i = 0; i < 7; ++i) {
        q(i) = std::sin(0.1 * k + i);
        dq(i) = std::cos(0.3 * k - i);
        tau(i) = 3.0 * std::sin(0.2 * k * i);
      }
      if (k % 5 == 1) q(k % 7) = std::numeric_limits<double>::quiet_NaN();
      if (k % 5 == 2) dq(k % 7) = -std::numeric_limits<double>::infinity();
      robot.compute(q, dq, data);
      robot.compute_forward_terms(q, dq, empty);
      sink += robot.tcp_position(q).sum() + robot.tcp_rotation(q).sum();
      sink += robot.jacobian(q).sum() + robot.jacobian_dot(q, dq).sum();
      sink += robot.jacobian_derivatives(q)[3].sum();
      sink += robot.mass_matrix(q).sum() + robot.coriolis_matrix(q, dq).sum();
      sink += robot.coriolis_torque(q, dq).sum() + robot.gravity_torque(q).sum();
      sink += robot.forward_dynamics(q, dq, tau).sum() + robot.forward_dynamics(data, tau).sum();
      sink += robot.kinetic_energy(q, dq) + robot.potential_energy(q);
    }
  });
  escape(&sink);
  CHECK_EQ(calls, std::uint64_t{0});
  CHECK_EQ(empty.joints(), 7);
}

TEST(spatial_robot_alloc, counter_counts_a_vector_push_back) {
  const std::uint64_t calls = g_allocations.load();
  std::vector<int> values;
  values.push_back(1);
  escape(values.data());
  CHECK(g_allocations.load() > calls);
}

TEST(spatial_robot_alloc, per_state_functions_are_noexcept) {
  CHECK(per_state_functions_are_noexcept<7>());
  CHECK(per_state_functions_are_noexcept<nsforce::kRuntimeJoints>());
}

TEST(spatial_robot_alloc, fixed_joint_count_allocates_nothing) { check_no_allocation<7>(); }

TEST(spatial_robot_alloc, runtime_joint_count_allocates_nothing) {
  check_no_allocation<nsforce::kRuntimeJoints>();
}

// ---- The spatial controller's step. -----------------------------------------------------------

template <int N, int M>
using SpatialController = nsforce::RobotTaskController<nsforce::SpatialRobot, N, M>;

template <int N, int M>
constexpr bool step_is_noexcept() {
  using C = SpatialController<N, M>;
  C* c = nullptr;
  const typename C::Vector* v = nullptr;
  const typename C::Reference* r = nullptr;
  const typename C::TaskVector* f = nullptr;
  const nsforce::ControllerGainsOf<M>* g = nullptr;
  return noexcept(c->step(*v, *v, *r, *f)) && noexcept(c->reset()) && noexcept(c->reset(*v)) &&
         noexcept(c->set_gains(*g));
}
static_assert(step_is_noexcept<7, 6>() && step_is_noexcept<7, 3>() &&
                  step_is_noexcept<nsforce::kRuntimeJoints, 6>() &&
                  step_is_noexcept<nsforce::kRuntimeJoints, 3>(),
              "the spatial controller's step throws");

/// The Panda's ready pose and a state near it (rad, rad/s).
template <int N>
typename Robot<N>::Vector ready_pose() {
  typename Robot<N>::Vector q(7);
  q << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;
  return q;
}

/// A reference a few cm and a tenth of a radian from the TCP pose at q.
template <int N, int M>
nsforce::TaskReferenceOf<M> reference_at(const Robot<N>& robot,
                                         const typename Robot<N>::Vector& q) {
  nsforce::TaskReferenceOf<M> reference;
  reference.position = robot.tcp_position(q) + Eigen::Vector3d(0.02, -0.03, 0.01);
  reference.velocity.setConstant(0.05);
  reference.force.setConstant(1.0);
  if constexpr (M == 6) {
    reference.orientation =
        nsforce::rotation_exp(Eigen::Vector3d(0.05, -0.1, 0.02)) * robot.tcp_rotation(q);
  }
  return reference;
}

/// The statuses the paths produced, counted inside the allocation bracket.
struct PathStatuses {
  int ok = 0;
  int near_singular = 0;
  int invalid_input = 0;
  int saturated = 0;
  int non_finite_torque = 0;
  void count(const nsforce::Status status, bool finite) {
    if (status == nsforce::Status::ok) ++ok;
    if (has(status, nsforce::Status::near_singular)) ++near_singular;
    if (has(status, nsforce::Status::invalid_input)) ++invalid_input;
    if (has(status, nsforce::Status::saturated)) ++saturated;
    if (!finite) ++non_finite_torque;
  }
};

/// Every path of the step, kStates steps each, allocation-free: nominal states near the ready
/// pose; the stretched arm (all joints 0) and the nearly straight elbow (joint 4 at -0.37); each
/// input field non-finite in turn (the orientation included, and an orientation that is not a
/// rotation); the torque limit active.
template <int N, int M>
void check_controller_paths(nsforce::SafeMode safe_mode) {
  using Vector = typename Robot<N>::Vector;
  using TaskVector = nsforce::VectorM<M>;
  const Robot<N> robot = Robot<N>::panda();
  nsforce::ControllerOptions<N> options = nsforce::pose_task_options<N>(7);
  options.safe_mode = safe_mode;
  SpatialController<N, M> controller(robot, nsforce::ControllerGainsOf<M>{},
                                     nsforce::SecondaryTaskOf<M>{}, options);
  nsforce::ControllerOptions<N> limited_options = options;
  limited_options.torque_limit.setConstant(5.0);
  SpatialController<N, M> limited(robot, nsforce::ControllerGainsOf<M>{},
                                  nsforce::SecondaryTaskOf<M>{}, limited_options);
  const Vector ready = ready_pose<N>();
  const auto reference = reference_at<N, M>(robot, ready);
  const TaskVector measured = TaskVector::Constant(0.5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  PathStatuses nominal;
  PathStatuses singular;
  PathStatuses invalid;
  PathStatuses saturated;
  double largest_singular_torque = 0.0;
  double largest_invalid_torque = 0.0;
  const std::uint64_t calls = count_allocations([&] {
    for (int k = 0; k < kStates; ++k) {
      Vector q = ready;
      Vector dq(7);
      for (int i = 0; i < 7; ++i) {
        q(i) += 0.2 * std::sin(0.37 * k + i);
        dq(i) = 0.5 * std::cos(0.21 * k - i);
      }
      const auto& command = controller.step(q, dq, reference, measured);
      nominal.count(command.status, command.torque.allFinite());
      // The stretched arm and the nearly straight elbow, moving.
      Vector stretched = Vector::Zero(7);
      stretched(3) = (k % 2 == 0) ? 0.0 : -0.37;
      const auto& near = controller.step(stretched, dq, reference, measured);
      singular.count(near.status, near.torque.allFinite());
      largest_singular_torque =
          std::max(largest_singular_torque, near.torque.cwiseAbs().maxCoeff());
      // Each field non-finite in turn.
      const int field = k % 7;
      const double bad = (k % 2 == 0) ? nan : -inf;
      Vector bad_q = q;
      Vector bad_dq = dq;
      auto bad_reference = reference;
      TaskVector bad_measured = measured;
      switch (field) {
        case 0:
          bad_q(k % 7) = bad;
          break;
        case 1:
          bad_dq(k % 7) = bad;
          break;
        case 2:
          bad_reference.position(k % 3) = bad;
          break;
        case 3:
          bad_reference.velocity(k % M) = bad;
          break;
        case 4:
          bad_reference.acceleration(k % M) = bad;
          break;
        case 5:
          bad_reference.force(k % M) = bad;
          break;
        default:
          bad_measured(k % M) = bad;
          break;
      }
      const auto& refused = controller.step(bad_q, bad_dq, bad_reference, bad_measured);
      invalid.count(refused.status, refused.torque.allFinite());
      largest_invalid_torque =
          std::max(largest_invalid_torque, refused.torque.cwiseAbs().maxCoeff());
      if constexpr (M == 6) {
        auto turned = reference;
        turned.orientation(k % 3, (k + 1) % 3) = (k % 3 == 0) ? nan : 2.0;  // or not a rotation
        const auto& not_rotation = controller.step(q, dq, turned, measured);
        invalid.count(not_rotation.status, not_rotation.torque.allFinite());
      }
      const auto& clamped = limited.step(q, dq, reference, measured);
      saturated.count(clamped.status, clamped.torque.allFinite());
      CHECK(clamped.torque.cwiseAbs().maxCoeff() <= 5.0);
    }
  });
  CHECK_EQ(calls, std::uint64_t{0});
  CHECK_EQ(nominal.ok, kStates);  // well-conditioned poses report OK and are not regularised
  // Singular for the pose task (ratios 0 and 7e-4); the position task is not (0.1 and 0.08).
  if constexpr (M == 6) CHECK_EQ(singular.near_singular, kStates);
  CHECK_EQ(singular.non_finite_torque, 0);
  CHECK(largest_singular_torque < 1e4);  // bounded (N m) through the singularity
  CHECK_EQ(invalid.invalid_input, M == 6 ? 2 * kStates : kStates);
  CHECK_EQ(invalid.non_finite_torque, 0);
  if (safe_mode == nsforce::SafeMode::zero) CHECK_EQ(largest_invalid_torque, 0.0);
  CHECK_EQ(saturated.saturated, kStates);
}

TEST(spatial_controller_realtime, step_is_noexcept) {
  CHECK((step_is_noexcept<7, 6>()));
  CHECK((step_is_noexcept<nsforce::kRuntimeJoints, 3>()));
}

TEST(spatial_controller_realtime, every_path_of_the_pose_task_allocates_nothing) {
  for (const auto mode :
       {nsforce::SafeMode::zero, nsforce::SafeMode::damping, nsforce::SafeMode::hold}) {
    SCOPED_CONTEXT("safe mode ", static_cast<int>(mode));
    check_controller_paths<7, 6>(mode);
    check_controller_paths<nsforce::kRuntimeJoints, 6>(mode);
  }
}

TEST(spatial_controller_realtime, every_path_of_the_position_task_allocates_nothing) {
  check_controller_paths<7, 3>(nsforce::SafeMode::zero);
  check_controller_paths<nsforce::kRuntimeJoints, 3>(nsforce::SafeMode::damping);
}

// ---- Promise 3 on the spatial controller: invalid input gives the exact safe torque. ----------
//
// As test_realtime_input.cpp checks it for the planar controller (docs/realtime.md, "Input limits
// and safe modes"), on the Panda's pose and position tasks, N = 7 and kRuntimeJoints: every input
// component (q, dq, the reference's position, velocity, acceleration and force, the measured force
// or wrench and, for the pose task, each entry of the reference orientation) x every invalid value
// x every SafeMode, limits off, returns the safe torque of the mode bit for bit and exactly
// Status::invalid_input; so does every finite reference orientation that is not a rotation
// (docs/spatial.md#tasks: `|R^T R - I| > 1e-9` or `det R <= 0`). The expected torques are written
// from docs/realtime.md (zero; `-d dq_last`, zero before any valid cycle; the last valid torque for
// `hold_cycles` cycles, then damping), not taken from the output stage.

using nsforce::SafeMode;
using nsforce::Status;
using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

using nsforce_realtime::bits_of;
using nsforce_realtime::bits_text;
using nsforce_realtime::invalid_values;
using nsforce_realtime::InvalidValue;
using nsforce_realtime::kSafeModes;
using nsforce_realtime::mode_name;

/// Non-default safe-mode settings (test_realtime_input.cpp's), so that a safe torque using the
/// default instead shows.
constexpr int kHoldCycles = 3;
constexpr double kSafeDamping = 2.5;

/// The pose tasks' options (pose_task_options) with the safe mode `mode`; output limits off.
template <int N>
nsforce::ControllerOptions<N> safe_mode_options(SafeMode mode) {
  nsforce::ControllerOptions<N> options = nsforce::pose_task_options<N>(7);
  options.safe_mode = mode;
  options.hold_cycles = kHoldCycles;
  options.safe_damping = kSafeDamping;
  return options;
}

/// The default gains (Kp = 2500 I, Kv = 100 I) with force feedback Kf = 0.01 I, so that the
/// desired force too changes the torque (eq. 16).
template <int M>
nsforce::ControllerGainsOf<M> force_feedback_gains() {
  nsforce::ControllerGainsOf<M> gains;
  gains.kf = 0.01 * nsforce::MatrixMM<M>::Identity();
  return gains;
}

/// The controller of these checks: `gains`, the default secondary task, `options`.
template <int N, int M>
SpatialController<N, M> make_controller(
    const Robot<N>& robot, const nsforce::ControllerOptions<N>& options,
    const nsforce::ControllerGainsOf<M>& gains = force_feedback_gains<M>()) {
  return SpatialController<N, M>(robot, gains, nsforce::SecondaryTaskOf<M>{}, options);
}

/// One input of the spatial controller's step(q, dq, reference, measured_force).
template <int N, int M>
struct SpatialInputs {
  nsforce::VectorN<N> q = nsforce::VectorN<N>::Zero(7);
  nsforce::VectorN<N> dq = nsforce::VectorN<N>::Zero(7);
  nsforce::TaskReferenceOf<M> reference{};
  nsforce::VectorM<M> measured_force = nsforce::VectorM<M>::Zero();
};

template <int N, int M>
const typename SpatialController<N, M>::Command& step_with(SpatialController<N, M>& controller,
                                                           const SpatialInputs<N, M>& in) {
  return controller.step(in.q, in.dq, in.reference, in.measured_force);
}

/// A valid input near the ready pose: every joint off the ready pose and moving, every reference
/// component and every measured one non-zero. The pose task's reference orientation is the ready
/// pose's TCP axes turned about the vertical (the TCP points down), `[[c, s, 0], [s, -c, 0],
/// [0, 0, -1]]` at angle -0.7 rad (-0.785 at the ready pose): a rotation with four exact zeros.
template <int N, int M>
SpatialInputs<N, M> nominal_inputs(const Robot<N>& robot) {
  SpatialInputs<N, M> in;
  const double offsets[7] = {0.05, -0.04, 0.03, 0.06, -0.05, 0.04, -0.03};
  const double rates[7] = {0.3, -0.2, 0.25, -0.15, 0.2, -0.3, 0.1};
  in.q = ready_pose<N>();
  for (int i = 0; i < 7; ++i) {
    in.q(i) += offsets[i];
    in.dq(i) = rates[i];
  }
  in.reference.position = robot.tcp_position(in.q) + Vector3(0.02, -0.03, 0.01);
  const double velocity[6] = {0.05, -0.02, 0.03, 0.1, -0.05, 0.08};  // m/s, rad/s
  const double acceleration[6] = {0.2, -0.1, 0.3, 0.5, -0.4, 0.2};   // m/s^2, rad/s^2
  const double force[6] = {1.0, -2.0, -10.0, 0.3, -0.2, 0.1};        // N, N m
  const double measured[6] = {0.8, -1.5, -9.0, 0.2, -0.1, 0.05};     // N, N m
  for (int i = 0; i < M; ++i) {
    in.reference.velocity(i) = velocity[i];
    in.reference.acceleration(i) = acceleration[i];
    in.reference.force(i) = force[i];
    in.measured_force(i) = measured[i];
  }
  if constexpr (M == 6) {
    const double c = std::cos(-0.7);
    const double s = std::sin(-0.7);
    in.reference.orientation << c, s, 0.0, s, -c, 0.0, 0.0, 0.0, -1.0;
  }
  return in;
}

/// The input fields of step(), each component addressable by (field, index).
enum class InputField : int {
  q,
  dq,
  position,
  velocity,
  acceleration,
  force,
  measured_force,
  orientation,  ///< the pose task's R_d, entry (index / 3, index % 3)
};

constexpr InputField kInputFields[] = {InputField::q,
                                       InputField::dq,
                                       InputField::position,
                                       InputField::velocity,
                                       InputField::acceleration,
                                       InputField::force,
                                       InputField::measured_force,
                                       InputField::orientation};

const char* input_field_name(InputField field) {
  switch (field) {
    case InputField::q:
      return "q";
    case InputField::dq:
      return "dq";
    case InputField::position:
      return "reference.position";
    case InputField::velocity:
      return "reference.velocity";
    case InputField::acceleration:
      return "reference.acceleration";
    case InputField::force:
      return "reference.force";
    case InputField::measured_force:
      return "measured_force";
    case InputField::orientation:
      return "reference.orientation";
  }
  return "?";
}

/// Components of `field` in an input of the M-dimensional task (the position has 3, the pose
/// task's orientation 9, the position task none).
template <int M>
int input_field_size(InputField field) {
  switch (field) {
    case InputField::q:
    case InputField::dq:
      return 7;
    case InputField::position:
      return 3;
    case InputField::orientation:
      return M == 6 ? 9 : 0;
    default:
      return M;
  }
}

/// The `index`-th component of `field` in `in`.
template <int N, int M>
double& input_component(SpatialInputs<N, M>& in, InputField field, int index) {
  switch (field) {
    case InputField::q:
      return in.q(index);
    case InputField::dq:
      return in.dq(index);
    case InputField::position:
      return in.reference.position(index);
    case InputField::velocity:
      return in.reference.velocity(index);
    case InputField::acceleration:
      return in.reference.acceleration(index);
    case InputField::force:
      return in.reference.force(index);
    case InputField::orientation:
      if constexpr (M == 6) return in.reference.orientation(index / 3, index % 3);
      break;
    case InputField::measured_force:
      break;
  }
  return in.measured_force(index);
}

struct InputComponent {
  InputField field;
  int index;
};

/// Every (field, index) of an input: 7 + 7 + 3 + 4 * 6 + 9 = 50 for the pose task, 7 + 7 + 3 +
/// 4 * 3 = 29 for the position task.
template <int M>
std::vector<InputComponent> input_components() {
  std::vector<InputComponent> components;
  for (const InputField field : kInputFields) {
    for (int i = 0; i < input_field_size<M>(field); ++i) components.push_back({field, i});
  }
  return components;
}

/// A finite matrix made from a rotation R that is not a rotation (docs/spatial.md#tasks).
struct NotARotation {
  const char* name;
  Matrix3 (*make)(const Matrix3& rotation);
};

const NotARotation kNotRotations[] = {
    {"a reflection (R with one axis negated: orthonormal, det -1)",
     [](const Matrix3& r) -> Matrix3 {
       Matrix3 m = r;
       m.col(0) = -r.col(0);
       return m;
     }},
    {"-R (orthonormal, det -1)", [](const Matrix3& r) -> Matrix3 { return -r; }},
    {"(1 + 1e-8) R (det > 0, |R^T R - I| = 2e-8)",
     [](const Matrix3& r) -> Matrix3 { return (1.0 + 1e-8) * r; }},
    {"R sheared by 0.01 (det 1, not orthonormal)",
     [](const Matrix3& r) -> Matrix3 {
       Matrix3 shear = Matrix3::Identity();
       shear(0, 1) = 0.01;
       return r * shear;
     }},
    {"the zero matrix (det 0)", [](const Matrix3&) -> Matrix3 { return Matrix3::Zero(); }},
};

/// One invalid input: a component set to an invalid value, or (index -1) the reference orientation
/// replaced by a matrix that is not a rotation.
struct InvalidInput {
  std::string name;
  InputField field;
  int index;
  double value;
  const NotARotation* matrix;
};

/// Every invalid input of the M-dimensional task: each component x each invalid value (pose task
/// 50 x 6 + 5 matrices = 305, position task 29 x 6 = 174).
template <int M>
std::vector<InvalidInput> invalid_inputs() {
  std::vector<InvalidInput> inputs;
  for (const InputComponent& target : input_components<M>()) {
    for (const InvalidValue& invalid : invalid_values()) {
      inputs.push_back({std::string(input_field_name(target.field)) + "[" +
                            std::to_string(target.index) + "] = " + invalid.name,
                        target.field, target.index, invalid.value, nullptr});
    }
  }
  if constexpr (M == 6) {
    for (const NotARotation& matrix : kNotRotations) {
      inputs.push_back({std::string("reference.orientation = ") + matrix.name,
                        InputField::orientation, -1, 0.0, &matrix});
    }
  }
  return inputs;
}

template <int N, int M>
void apply(const InvalidInput& invalid, SpatialInputs<N, M>& in) {
  if (invalid.matrix != nullptr) {
    if constexpr (M == 6) in.reference.orientation = invalid.matrix->make(in.reference.orientation);
    return;
  }
  input_component(in, invalid.field, invalid.index) = invalid.value;
}

/// `-d dq_last`, element by element (docs/realtime.md: the damping safe torque).
template <int N>
nsforce::VectorN<N> damping_torque(const nsforce::VectorN<N>& last_valid_velocity) {
  nsforce::VectorN<N> torque(7);
  for (int i = 0; i < 7; ++i) torque(i) = -kSafeDamping * last_valid_velocity(i);
  return torque;
}

/// The diagnostics of a command that computed nothing are cleared (docs/realtime.md).
template <int N, int M>
bool diagnostics_cleared(const nsforce::ControlCommand<N, M>& command) {
  return command.task_acceleration.isZero(0.0) && command.null_space_velocity.isZero(0.0) &&
         command.null_space_acceleration.isZero(0.0) && command.null_space_error.isZero(0.0) &&
         command.task_conditioning == 0.0 && command.manipulability == 0.0;
}

/// Every invalid input of the N-joint controller's M-dimensional task in every safe mode (before
/// any valid cycle, after valid ones through the hold -> damping transition, after the recovery
/// and after a reset); returns the number of cases.
template <int N, int M>
int check_every_invalid_input(const Robot<N>& robot) {
  using Vector = nsforce::VectorN<N>;
  constexpr std::uint64_t kQuietBit = std::uint64_t{1} << 51;
  const SpatialInputs<N, M> first_valid = nominal_inputs<N, M>(robot);
  SpatialInputs<N, M> last_valid = first_valid;
  last_valid.q(1) += 0.01;
  last_valid.dq(6) = -0.45;  // every rate non-zero: -d dq has no signed zeros
  SpatialInputs<N, M> recovered = first_valid;
  recovered.q(3) -= 0.02;
  recovered.dq(0) = -0.3;
  const Vector zero = Vector::Zero(7);
  const std::vector<InvalidInput> cases = invalid_inputs<M>();
  int count = 0;
  for (const SafeMode mode : kSafeModes) {
    const nsforce::ControllerOptions<N> options = safe_mode_options<N>(mode);
    // The normal torque at `recovered`, of a fresh controller (the control law keeps no state of
    // its own, so a recovered controller must give it bit for bit).
    SpatialController<N, M> fresh = make_controller<N, M>(robot, options);
    const auto recovered_reference = step_with(fresh, recovered);
    REQUIRE(recovered_reference.status == Status::ok);
    for (const InvalidInput& invalid : cases) {
      SCOPED_CONTEXT("safe mode ", mode_name(mode), ", ", invalid.name);
      ++count;
      SpatialController<N, M> controller = make_controller<N, M>(robot, options);
      SpatialInputs<N, M> bad = last_valid;
      apply(invalid, bad);
      if (invalid.matrix == nullptr && std::isnan(invalid.value) &&
          (bits_of(invalid.value) & kQuietBit) == 0) {
        // The signalling NaN reaches the controller as one: the copies did not quiet it.
        CHECK((bits_of(input_component(bad, invalid.field, invalid.index)) & kQuietBit) == 0);
      }
      // Before any valid cycle: zero in every mode.
      {
        const auto& command = step_with(controller, bad);
        CHECK_SAME_BITS(command.torque, zero);
        CHECK_EQ(command.status, Status::invalid_input);
      }
      // After valid cycles: the mode's safe torque from the *last* valid cycle, through the
      // hold -> damping transition (hold_cycles = 3).
      REQUIRE(step_with(controller, first_valid).status == Status::ok);
      const Vector last_valid_torque = step_with(controller, last_valid).torque;
      const Vector damping = damping_torque<N>(last_valid.dq);
      for (int cycle = 1; cycle <= kHoldCycles + 2; ++cycle) {
        SCOPED_CONTEXT("invalid cycle ", cycle, " after a valid one");
        const auto& command = step_with(controller, bad);
        Vector expected = zero;
        if (mode == SafeMode::damping) expected = damping;
        if (mode == SafeMode::hold) expected = cycle <= kHoldCycles ? last_valid_torque : damping;
        CHECK_SAME_BITS(command.torque, expected);
        CHECK_EQ(command.status, Status::invalid_input);
        CHECK(diagnostics_cleared(command));
      }
      // Recovery: the next valid cycle is the normal torque, bit for bit a fresh controller's.
      {
        const auto& command = step_with(controller, recovered);
        CHECK_SAME_BITS(command.torque, recovered_reference.torque);
        CHECK_EQ(command.status, recovered_reference.status);
      }
      // The hold count starts again after the recovery.
      {
        const auto& again = step_with(controller, bad);
        Vector expected = zero;
        if (mode == SafeMode::damping) expected = damping_torque<N>(recovered.dq);
        if (mode == SafeMode::hold) expected = recovered_reference.torque;
        CHECK_SAME_BITS(again.torque, expected);
        CHECK_EQ(again.status, Status::invalid_input);
      }
      // reset() forgets the last valid velocity and torque: zero again, in every mode.
      controller.reset();
      {
        const auto& after_reset = step_with(controller, bad);
        CHECK_SAME_BITS(after_reset.torque, zero);
        CHECK_EQ(after_reset.status, Status::invalid_input);
      }
    }
  }
  return count;
}

TEST(spatial_controller_input, every_invalid_field_gives_the_exact_safe_torque) {
  const Robot<7> panda = Robot<7>::panda();
  const Robot<nsforce::kRuntimeJoints> runtime_panda = Robot<nsforce::kRuntimeJoints>::panda();
  // 1e300 is finite, and beyond every documented input limit.
  const nsforce::InputLimits limits;
  for (const double limit : {limits.joint_angle, limits.joint_velocity, limits.position,
                             limits.velocity, limits.acceleration, limits.force}) {
    CHECK(1e300 > limit);
  }
  CHECK_EQ(input_components<6>().size(), std::size_t{50});
  CHECK_EQ(input_components<3>().size(), std::size_t{29});
  // Pose task: 50 components x 6 values + 5 matrices that are not rotations, x 3 modes.
  CHECK_EQ((check_every_invalid_input<7, 6>(panda)), 3 * (50 * 6 + 5));
  CHECK_EQ((check_every_invalid_input<nsforce::kRuntimeJoints, 6>(runtime_panda)),
           3 * (50 * 6 + 5));
  // Position task: 29 components x 6 values x 3 modes.
  CHECK_EQ((check_every_invalid_input<7, 3>(panda)), 3 * 29 * 6);
  CHECK_EQ((check_every_invalid_input<nsforce::kRuntimeJoints, 3>(runtime_panda)), 3 * 29 * 6);
}

/// Invalid M x M gains, each a valid set with one defect (controller_options.hpp: Kp, Kf
/// symmetric positive semi-definite, Kv symmetric positive definite, kn >= 0, all finite).
template <int M>
std::vector<std::pair<const char*, nsforce::ControllerGainsOf<M>>> invalid_task_gains() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::pair<const char*, nsforce::ControllerGainsOf<M>>> cases;
  auto add = [&cases](const char* name, auto change) {
    nsforce::ControllerGainsOf<M> gains;
    change(gains);
    cases.emplace_back(name, gains);
  };
  add("kp NaN", [nan](auto& g) { g.kp(M - 1, M - 1) = nan; });
  add("kp asymmetric", [](auto& g) { g.kp(0, M - 1) = 10.0; });
  add("kp indefinite", [](auto& g) {  // symmetric, positive diagonal, a negative eigenvalue
    g.kp(0, 1) = 5000.0;
    g.kp(1, 0) = 5000.0;
  });
  add("kv only semi-definite", [](auto& g) { g.kv(M - 1, M - 1) = 0.0; });
  add("kv +Inf", [inf](auto& g) { g.kv(1, 1) = inf; });
  add("kf not PSD", [](auto& g) { g.kf(2, 2) = -1.0; });
  add("kn negative", [](auto& g) { g.kn = -1.0; });
  add("kn NaN", [nan](auto& g) { g.kn = nan; });
  return cases;
}

/// set_gains() refuses each invalid set with Status::invalid_input and keeps the old gains: the
/// next step's torque is bit for bit the one before; valid new gains are taken.
template <int N, int M>
void check_set_gains(const Robot<N>& robot) {
  const nsforce::ControllerOptions<N> options = safe_mode_options<N>(SafeMode::zero);
  const SpatialInputs<N, M> in = nominal_inputs<N, M>(robot);
  nsforce::ControllerGainsOf<M> current = force_feedback_gains<M>();  // not the defaults
  current.kp *= 0.64;
  current.kn = 7.0;
  for (const auto& [name, bad] : invalid_task_gains<M>()) {
    SCOPED_CONTEXT(name);
    SpatialController<N, M> controller = make_controller<N, M>(robot, options, current);
    const nsforce::VectorN<N> before = step_with(controller, in).torque;
    CHECK_EQ(controller.set_gains(bad), Status::invalid_input);
    CHECK(controller.law().gains().kp == current.kp && controller.law().gains().kv == current.kv &&
          controller.law().gains().kf == current.kf && controller.law().gains().kn == current.kn);
    const auto& after = step_with(controller, in);
    CHECK_SAME_BITS(after.torque, before);
    CHECK_EQ(after.status, Status::ok);
  }
  // Control: valid new gains are taken and change the torque (the checks above can fail).
  SpatialController<N, M> controller = make_controller<N, M>(robot, options, current);
  const nsforce::VectorN<N> before = step_with(controller, in).torque;
  nsforce::ControllerGainsOf<M> other = current;
  other.kp(0, 0) *= 2.0;
  CHECK_EQ(controller.set_gains(other), Status::ok);
  CHECK(controller.law().gains().kp == other.kp);
  CHECK(step_with(controller, in).torque != before);
}

TEST(spatial_controller_input, set_gains_refuses_invalid_gains_and_keeps_the_old_ones) {
  const Robot<7> panda = Robot<7>::panda();
  const Robot<nsforce::kRuntimeJoints> runtime_panda = Robot<nsforce::kRuntimeJoints>::panda();
  check_set_gains<7, 6>(panda);
  check_set_gains<nsforce::kRuntimeJoints, 6>(runtime_panda);
  check_set_gains<7, 3>(panda);
  check_set_gains<nsforce::kRuntimeJoints, 3>(runtime_panda);
}

/// A subnormal value in place of a zero is valid input and gives the torque with 0 there, up to
/// round-off; returns the largest relative change of the torque. For the pose task's orientation,
/// the four exact zeros of the nominal R_d (a subnormal keeps it a rotation to 1e-300).
template <int N, int M>
double check_subnormal_inputs(const Robot<N>& robot) {
  const double subnormals[] = {std::numeric_limits<double>::denorm_min(),  // 4.9e-324
                               -std::numeric_limits<double>::denorm_min(), 1e-310};
  const nsforce::ControllerOptions<N> options = nsforce::pose_task_options<N>(7);
  double largest_relative_difference = 0.0;
  for (const double subnormal : subnormals) {
    CHECK_EQ(std::fpclassify(subnormal), FP_SUBNORMAL);
    for (const InputComponent& target : input_components<M>()) {
      SpatialInputs<N, M> with_zero = nominal_inputs<N, M>(robot);
      if (target.field == InputField::orientation) {
        if (input_component(with_zero, target.field, target.index) != 0.0) continue;
      } else {
        input_component(with_zero, target.field, target.index) = 0.0;
      }
      SCOPED_CONTEXT(input_field_name(target.field), "[", target.index, "] = ", subnormal);
      SpatialInputs<N, M> with_subnormal = with_zero;
      input_component(with_subnormal, target.field, target.index) = subnormal;
      SpatialController<N, M> zero_controller = make_controller<N, M>(robot, options);
      SpatialController<N, M> subnormal_controller = make_controller<N, M>(robot, options);
      const auto& expected = step_with(zero_controller, with_zero);
      const auto& command = step_with(subnormal_controller, with_subnormal);
      CHECK(!has(command.status, Status::invalid_input));
      CHECK_EQ(command.status, expected.status);
      CHECK(command.torque.allFinite());
      EXPECT_EIGEN_NEAR(command.torque, expected.torque, 1e-14);
      largest_relative_difference =
          std::max(largest_relative_difference, (command.torque - expected.torque).norm() /
                                                    std::max(1.0, expected.torque.norm()));
    }
  }
  return largest_relative_difference;
}

TEST(spatial_controller_input, subnormal_values_are_valid_input) {
  const Robot<7> panda = Robot<7>::panda();
  const Robot<nsforce::kRuntimeJoints> runtime_panda = Robot<nsforce::kRuntimeJoints>::panda();
  const double largest =
      std::max({check_subnormal_inputs<7, 6>(panda),
                check_subnormal_inputs<nsforce::kRuntimeJoints, 6>(runtime_panda),
                check_subnormal_inputs<7, 3>(panda),
                check_subnormal_inputs<nsforce::kRuntimeJoints, 3>(runtime_panda)});
  std::cout << "    (largest relative torque change from a subnormal input: " << largest << ")\n";
}

/// |value| <= limit is valid, the next double beyond it is not (docs/realtime.md, per-field
/// limits), for every component; the pose task's orientation tolerance `|R^T R - I| <= 1e-9`
/// (docs/spatial.md#tasks) accepts 0.9e-9 and refuses 1.1e-9.
template <int N, int M>
void check_inclusive_limits(const Robot<N>& robot) {
  const nsforce::InputLimits limits;
  const auto limit_of = [&limits](InputField field) {
    switch (field) {
      case InputField::q:
        return limits.joint_angle;
      case InputField::dq:
        return limits.joint_velocity;
      case InputField::position:
        return limits.position;
      case InputField::velocity:
        return limits.velocity;
      case InputField::acceleration:
        return limits.acceleration;
      default:
        return limits.force;
    }
  };
  const nsforce::ControllerOptions<N> options = nsforce::pose_task_options<N>(7);
  SpatialController<N, M> controller = make_controller<N, M>(robot, options);
  for (const InputComponent& target : input_components<M>()) {
    if (target.field == InputField::orientation) continue;  // no magnitude limit: below
    const double limit = limit_of(target.field);
    for (const double sign : {1.0, -1.0}) {
      SCOPED_CONTEXT(input_field_name(target.field), "[", target.index, "], sign ", sign);
      SpatialInputs<N, M> at_limit = nominal_inputs<N, M>(robot);
      input_component(at_limit, target.field, target.index) = sign * limit;
      CHECK(!has(step_with(controller, at_limit).status, Status::invalid_input));
      SpatialInputs<N, M> beyond = at_limit;
      input_component(beyond, target.field, target.index) =
          sign * std::nextafter(limit, std::numeric_limits<double>::infinity());
      CHECK_EQ(step_with(controller, beyond).status, Status::invalid_input);
    }
  }
  if constexpr (M == 6) {
    // (1 + s) R_d: R^T R - I = (2 s + s^2) I, det > 0.
    SpatialInputs<N, M> within = nominal_inputs<N, M>(robot);
    within.reference.orientation *= 1.0 + 4.5e-10;
    CHECK_EQ(step_with(controller, within).status, Status::ok);
    SpatialInputs<N, M> outside = nominal_inputs<N, M>(robot);
    outside.reference.orientation *= 1.0 + 5.5e-10;
    CHECK_EQ(step_with(controller, outside).status, Status::invalid_input);
  }
}

TEST(spatial_controller_input, documented_limits_are_inclusive) {
  const nsforce::InputLimits limits;
  CHECK_EQ(limits.joint_angle, 1e3);
  CHECK_EQ(limits.joint_velocity, 1e3);
  CHECK_EQ(limits.position, 1e3);
  CHECK_EQ(limits.velocity, 1e3);
  CHECK_EQ(limits.acceleration, 1e6);
  CHECK_EQ(limits.force, 1e6);
  const Robot<7> panda = Robot<7>::panda();
  const Robot<nsforce::kRuntimeJoints> runtime_panda = Robot<nsforce::kRuntimeJoints>::panda();
  check_inclusive_limits<7, 6>(panda);
  check_inclusive_limits<nsforce::kRuntimeJoints, 6>(runtime_panda);
  check_inclusive_limits<7, 3>(panda);
  check_inclusive_limits<nsforce::kRuntimeJoints, 3>(runtime_panda);
}

// ---- Promise 6 on the spatial controller: the output limits hold after every step. -----------
//
// As test_realtime_limits.cpp checks it for the planar controller (docs/realtime.md, "Output
// limits and bumpless reset"): seeded random closed-loop sequences of the Panda with its pose and
// position tasks, N = 7 and kRuntimeJoints, torque and rate limits on, with 10 cm jumps of the
// target position (and 0.3 rad turns of its orientation, pose task), NaN / Inf / out-of-range
// spikes in every input component and orientations that are not rotations, the stretched arm
// (q = 0) and the nearly straight elbow (q_4 = -0.37), and resets. After every step:
//   |tau_i| <= tau_max_i,   |tau_i - tau_prev_i| <= rate_i dt (+ round-off),   tau finite,
// the output is the limiter applied to what the same controller without limits commands (for an
// invalid input: the safe torque, approached through the limiter), and Status::saturated is set
// exactly when the limiter changed the torque.

constexpr double kPeriod = 1e-3;  // s, control_period (the default)

/// Round-off allowance of the rate check, relative to |tau_prev_i| + rate_i dt
/// (test_realtime_limits.cpp's kRoundOff: one rounding in the limiter's bounds, one in the check's
/// difference, a factor of 8 to spare).
constexpr double kRoundOff = 8.0 * std::numeric_limits<double>::epsilon();

/// Per-joint limits, all different (a mixed-up index shows): torque limits near the Panda's own
/// (87 N m on joints 1 to 4, 12 N m on 5 to 7), and, as in test_realtime_limits.cpp, rate limits
/// of 100 tau_max_i per second (each joint crosses its range in 10 cycles: 8.7 to 0.8 N m a
/// cycle).
template <int N>
struct OutputLimits {
  nsforce::VectorN<N> torque = nsforce::VectorN<N>::Zero(7);  // N m
  nsforce::VectorN<N> rate = nsforce::VectorN<N>::Zero(7);    // N m / s
};

template <int N>
OutputLimits<N> panda_output_limits() {
  OutputLimits<N> limits;
  limits.torque << 87.0, 80.0, 70.0, 60.0, 12.0, 10.0, 8.0;
  limits.rate = 100.0 * limits.torque;
  return limits;
}

template <int N>
nsforce::ControllerOptions<N> limited_options(SafeMode mode, const OutputLimits<N>& limits) {
  nsforce::ControllerOptions<N> options = nsforce::pose_task_options<N>(7);
  options.control_period = kPeriod;
  options.torque_limit = limits.torque;
  options.torque_rate_limit = limits.rate;
  options.safe_mode = mode;
  options.hold_cycles = 5;
  options.safe_damping = 2.0;
  return options;
}

/// The same controller with the limits off: its torque is what the limited one must limit.
template <int N>
nsforce::ControllerOptions<N> unlimited_options(SafeMode mode, const OutputLimits<N>& limits) {
  nsforce::ControllerOptions<N> options = limited_options<N>(mode, limits);
  options.torque_limit.setConstant(std::numeric_limits<double>::infinity());
  options.torque_rate_limit.setConstant(std::numeric_limits<double>::infinity());
  return options;
}

/// The limiter as docs/realtime.md states it: the rate bound around the previous output, then the
/// magnitude bound (which therefore always holds).
template <int N>
nsforce::VectorN<N> limited(const nsforce::VectorN<N>& wanted, const nsforce::VectorN<N>& previous,
                            const OutputLimits<N>& limits) {
  nsforce::VectorN<N> out(7);
  for (int i = 0; i < 7; ++i) {
    const double step = limits.rate(i) * kPeriod;
    const double rate_limited =
        std::min(std::max(wanted(i), previous(i) - step), previous(i) + step);
    out(i) = std::min(std::max(rate_limited, -limits.torque(i)), limits.torque(i));
  }
  return out;
}

/// Records property violations of one sequence; the first few are kept as text.
class Violations {
 public:
  void add(int step, const std::string& what) {
    ++count_;
    if (count_ <= 5) messages_ += "step " + std::to_string(step) + ": " + what + "\n";
  }
  int count() const { return count_; }
  const std::string& first() const { return messages_; }

 private:
  int count_ = 0;
  std::string messages_;
};

/// How often each situation occurred in a sequence (the test checks that each one did).
struct LimitCoverage {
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
  int approach_steps = 0;       // invalid cycles where the safe torque was still out of one step
  int contact_steps = 0;        // the TCP pressed on the table
  unsigned limited_joints = 0;  // bit i: the limiter changed joint i's torque at some step
};

/// Checks every property of one step. `previous` is the output before it (or the applied torque
/// after a reset), `unlimited` the unlimited controller's command at the same input.
template <int N, int M>
void check_limited_step(int step_index, const nsforce::ControlCommand<N, M>& command,
                        const nsforce::VectorN<N>& previous,
                        const nsforce::ControlCommand<N, M>& unlimited,
                        const OutputLimits<N>& limits, Violations& violations,
                        LimitCoverage& coverage) {
  const nsforce::VectorN<N>& tau = command.torque;
  if (!tau.allFinite()) violations.add(step_index, "torque not finite: " + bits_text(tau));
  bool differs_from_unlimited = false;
  for (int i = 0; i < 7; ++i) {
    const double step = limits.rate(i) * kPeriod;
    const double allowance = kRoundOff * (std::abs(previous(i)) + step);
    if (!(std::abs(tau(i)) <= limits.torque(i))) {
      violations.add(step_index, "|tau_" + std::to_string(i) + "| > limit: " + bits_text(tau));
    }
    const double change = std::abs(tau(i) - previous(i));
    if (!(change <= step + allowance)) {
      violations.add(step_index, "rate of joint " + std::to_string(i) + ": |" + bits_text(tau) +
                                     " - " + bits_text(previous) + "| > " + std::to_string(step));
    }
    if (std::abs(change - step) <= allowance) ++coverage.rate_active;
    if (std::abs(tau(i)) == limits.torque(i)) ++coverage.magnitude_active;
    if (tau(i) != unlimited.torque(i)) {
      differs_from_unlimited = true;
      coverage.limited_joints |= 1u << i;
    }
  }
  // The output is the limiter applied to the unlimited torque (for invalid input: the safe torque).
  const nsforce::VectorN<N> expected = limited<N>(unlimited.torque, previous, limits);
  for (int i = 0; i < 7; ++i) {
    const double allowance = kRoundOff * (std::abs(previous(i)) + limits.rate(i) * kPeriod);
    if (!(std::abs(tau(i) - expected(i)) <= allowance)) {
      violations.add(step_index, "not the limited unlimited torque: " + bits_text(tau) +
                                     " != limit(" + bits_text(unlimited.torque) + ")");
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
    for (int i = 0; i < 7; ++i) {
      const double safe = unlimited.torque(i);
      const double allowance = kRoundOff * (std::abs(previous(i)) + limits.rate(i) * kPeriod);
      if (!(std::abs(tau(i) - safe) <= std::abs(previous(i) - safe) + allowance)) {
        violations.add(step_index,
                       "moved away from the safe torque " + bits_text(unlimited.torque));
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
      command.task_conditioning < nsforce::kPoseRegularizationOnset) {
    ++coverage.regularised;
  }
}

/// A uniformly distributed unit vector.
template <typename Random>
Vector3 random_direction(Random& random) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double z = 2.0 * unit(random) - 1.0;
  const double angle = 2.0 * nsforce::kPi * unit(random);
  const double radius = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vector3(radius * std::cos(angle), radius * std::sin(angle), z);
}

/// Viscous friction of the plant's joints (N m s / rad), unknown to the controller. Without it the
/// clipped arm was driven to joint rates beyond 100 rad/s in trials of these sequences.
constexpr double kJointFriction = 1.0;
/// The table's stiffness (N/m) and damping (N s/m).
constexpr double kTableStiffness = 5e3;
constexpr double kTableDamping = 50.0;

/// One seeded closed-loop sequence of `steps` cycles: the limited controller drives the Panda,
/// an unlimited twin sees the same inputs. The plant is SpatialRobot's forward dynamics with
/// viscous joint friction and the reaction of a table 1 mm above the ready pose's TCP (a
/// spring-damper on the TCP, whose force the sensor reads as F_E), one semi-implicit Euler step
/// per cycle with the torque held (Plant<N>, the planar checks' plant, has no spatial
/// counterpart).
template <int N, int M>
void run_limited_sequence(const Robot<N>& robot, unsigned seed, int steps) {
  using Vector = nsforce::VectorN<N>;
  const SafeMode mode = kSafeModes[seed % 3];
  SCOPED_CONTEXT(N == nsforce::kRuntimeJoints ? "N = kRuntimeJoints" : "N = 7", ", M = ", M,
                 ", seed ", seed, ", safe mode ", mode_name(mode));
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const OutputLimits<N> limits = panda_output_limits<N>();
  SpatialController<N, M> controller =
      make_controller<N, M>(robot, limited_options<N>(mode, limits));
  SpatialController<N, M> unlimited =
      make_controller<N, M>(robot, unlimited_options<N>(mode, limits));
  const std::vector<InvalidInput> spikes = invalid_inputs<M>();
  typename Robot<N>::Data plant(7);

  Vector q = ready_pose<N>();
  Vector dq = Vector::Zero(7);
  const Vector3 home = robot.tcp_position(q);
  const Matrix3 home_rotation = robot.tcp_rotation(q);
  const double table_height = home.z() + 0.001;  // the TCP starts 1 mm into it: 5 N, F_d
  Vector3 target = home;
  Matrix3 target_rotation = home_rotation;
  Vector previous = Vector::Zero(7);  // the limiter starts from zero after construction
  Violations violations;
  LimitCoverage coverage;
  double largest_rate = 0.0;  // rad/s, for the report

  for (int k = 0; k < steps; ++k) {
    // Events (each with a small probability per cycle).
    if (unit(random) < 1.0 / 100.0) {  // the target jumps by 10 cm (and turns by 0.3 rad)
      target += 0.1 * random_direction(random);
      if constexpr (M == 6) {
        target_rotation = nsforce::rotation_exp(0.3 * random_direction(random)) * target_rotation;
      }
      if ((target - home).norm() > 0.3) {  // too far: back home
        target = home;
        target_rotation = home_rotation;
      }
      ++coverage.jumps;
    }
    if (unit(random) < 1.0 / 200.0) {  // the stretched arm or the nearly straight elbow, at rest
      q.setZero();
      if (unit(random) < 0.5) q(3) = -0.37;
      dq.setZero();
      target = robot.tcp_position(q) + 0.05 * random_direction(random);
      target_rotation = robot.tcp_rotation(q);
      ++coverage.stretched_episodes;
    }
    if (unit(random) < 1.0 / 200.0) {  // a restart: bumpless from the torque the drives apply
      const double kind = unit(random);
      Vector applied = previous;  // the torque applied now
      if (kind < 0.4) {
        for (int i = 0; i < 7; ++i) applied(i) = limits.torque(i) * (2.0 * unit(random) - 1.0);
      } else if (kind < 0.6) {
        applied(0) = std::numeric_limits<double>::quiet_NaN();  // unknown: from zero
      }
      controller.reset(applied);
      unlimited.reset(applied);
      previous = applied.allFinite() ? applied : Vector::Zero(7);
      ++coverage.resets;
    }

    // The table's force on the TCP at this state: F_E, what the TCP exerts on it (down).
    robot.compute_forward_terms(q, dq, plant);
    const Vector3 tcp_velocity = plant.jacobian.template topRows<3>() * dq;
    const double depth = table_height - plant.tcp_position.z();
    const double pressure =
        depth > 0.0 ? std::max(0.0, kTableStiffness * depth - kTableDamping * tcp_velocity.z())
                    : 0.0;
    const Vector3 contact(0.0, 0.0, -pressure);
    if (pressure > 0.0) ++coverage.contact_steps;

    SpatialInputs<N, M> in;
    in.q = q;
    in.dq = dq;
    in.reference.position = target;
    if constexpr (M == 6) in.reference.orientation = target_rotation;
    in.reference.force(2) = -5.0;  // press 5 N on the table
    in.measured_force.template head<3>() = contact;
    if (unit(random) < 1.0 / 50.0) apply(spikes[random() % spikes.size()], in);

    const auto& command = step_with(controller, in);
    const auto& reference = step_with(unlimited, in);
    check_limited_step(k, command, previous, reference, limits, violations, coverage);
    previous = command.torque;
    // The plant: the torque, the table's reaction -J^T F_E and the friction, held over the cycle.
    const Vector applied = command.torque -
                           plant.jacobian.template topRows<3>().transpose() * contact -
                           kJointFriction * dq;
    const Vector acceleration = robot.forward_dynamics(plant, applied);
    dq += kPeriod * acceleration;
    q += kPeriod * dq;
    REQUIRE(q.allFinite() && dq.allFinite());  // else the test is not meaningful
    largest_rate = std::max(largest_rate, dq.cwiseAbs().maxCoeff());
  }

  CHECK_EQ(violations.count(), 0);
  CHECK_EQ(violations.first(), std::string());
  // The sequence did exercise what it is about.
  CHECK_EQ(coverage.steps, steps);
  CHECK(coverage.invalid > 0);
  CHECK(coverage.approach_steps > 0);
  CHECK(coverage.saturated > 0);
  CHECK(coverage.saturated < coverage.steps);  // the unsaturated path too
  CHECK(coverage.rate_active > 0);
  CHECK(coverage.magnitude_active > 0);
  CHECK_EQ(coverage.limited_joints, 0x7fu);  // every joint's limits acted (a mixed-up index shows)
  // The pose task is singular at both stretched poses (ratios 0 and 7e-4, below the onset 3e-3);
  // the position task is not (0.1 and 0.08): it warns nowhere on the way.
  if constexpr (M == 6) {
    CHECK(coverage.near_singular > 0);
    CHECK(coverage.regularised > 0);
  }
  CHECK(coverage.jumps > 0);
  CHECK(coverage.stretched_episodes > 0);
  CHECK(coverage.resets > 0);
  CHECK(coverage.contact_steps > 0);
  std::cout << "    (N = " << (N == nsforce::kRuntimeJoints ? "kRuntimeJoints" : "7")
            << ", M = " << M << ", seed " << seed << ": " << coverage.steps << " steps, "
            << coverage.invalid << " invalid, " << coverage.saturated << " saturated, "
            << coverage.near_singular << " near-singular, " << coverage.jumps << " jumps, "
            << coverage.stretched_episodes << " stretched, " << coverage.resets << " resets, "
            << coverage.contact_steps << " in contact, |dq| up to " << largest_rate << " rad/s)\n";
}

TEST(spatial_controller_limits, property_random_sequences) {
  // Three seeds per controller, one per safe mode (seed % 3), each its own sequence.
  constexpr int kSteps = 750;
  const Robot<7> panda = Robot<7>::panda();
  const Robot<nsforce::kRuntimeJoints> runtime_panda = Robot<nsforce::kRuntimeJoints>::panda();
  for (unsigned seed = 1; seed <= 3; ++seed) run_limited_sequence<7, 6>(panda, seed, kSteps);
  for (unsigned seed = 4; seed <= 6; ++seed) {
    run_limited_sequence<nsforce::kRuntimeJoints, 6>(runtime_panda, seed, kSteps);
  }
  for (unsigned seed = 7; seed <= 9; ++seed) run_limited_sequence<7, 3>(panda, seed, kSteps);
  for (unsigned seed = 10; seed <= 12; ++seed) {
    run_limited_sequence<nsforce::kRuntimeJoints, 3>(runtime_panda, seed, kSteps);
  }
}

/// The messages check_limited_step() records for `command` after `previous`, `unlimited` being
/// the unlimited controller's command.
template <int N, int M>
std::string violations_of(const nsforce::ControlCommand<N, M>& command,
                          const nsforce::VectorN<N>& previous,
                          const nsforce::ControlCommand<N, M>& unlimited) {
  Violations violations;
  LimitCoverage coverage;
  check_limited_step(0, command, previous, unlimited, panda_output_limits<N>(), violations,
                     coverage);
  return violations.first();
}

/// Each property check of check_limited_step() fires on the step that breaks it, and only the
/// intended one: a torque beyond the magnitude limit, a change beyond the rate limit, a non-finite
/// torque, a saturated flag without saturation, another status, a move away from the safe torque.
template <int N, int M>
void check_that_the_limit_checks_fire(const Robot<N>& robot) {
  const OutputLimits<N> limits = panda_output_limits<N>();
  SpatialController<N, M> controller =
      make_controller<N, M>(robot, unlimited_options<N>(SafeMode::zero, limits));
  auto good = step_with(controller, nominal_inputs<N, M>(robot));  // a command of the right type
  REQUIRE(good.status == Status::ok);
  good.torque = 0.5 * limits.torque;  // within the limits, unchanged from `previous`: correct
  const auto contains = [](const std::string& text, const char* part) {
    return text.find(part) != std::string::npos;
  };
  CHECK_EQ((violations_of<N, M>(good, good.torque, good)), std::string());
  {
    auto beyond = good;
    beyond.torque(3) = 1.01 * limits.torque(3);
    CHECK(contains(violations_of<N, M>(beyond, beyond.torque, beyond), "|tau_3| > limit"));
  }
  {
    nsforce::VectorN<N> previous = good.torque;
    previous(4) -= 2.0 * limits.rate(4) * kPeriod;
    CHECK(contains(violations_of<N, M>(good, previous, good), "rate of joint 4"));
  }
  {
    auto not_finite = good;
    not_finite.torque(0) = std::numeric_limits<double>::quiet_NaN();
    CHECK(contains(violations_of<N, M>(not_finite, good.torque, good), "torque not finite"));
  }
  {
    auto flagged = good;
    flagged.status = Status::saturated;  // the torque equals the unlimited one: no saturation
    CHECK(contains(violations_of<N, M>(flagged, good.torque, good), "saturated flag"));
    flagged.status = Status::near_singular;  // a bit the unlimited controller did not set
    CHECK(contains(violations_of<N, M>(flagged, good.torque, good), "vs unlimited 0"));
  }
  {
    // Invalid input, the safe torque zero: from 0.5 tau_max to 0.6 tau_max is away from it.
    auto safe = good;
    safe.status = Status::invalid_input;
    safe.torque.setZero();
    auto away = safe;
    away.status = Status::invalid_input | Status::saturated;
    away.torque = 0.6 * limits.torque;
    CHECK(contains(violations_of<N, M>(away, good.torque, safe), "moved away from the safe"));
  }
}

TEST(spatial_controller_limits, the_checks_can_fail) {
  check_that_the_limit_checks_fire<7, 6>(Robot<7>::panda());
  check_that_the_limit_checks_fire<nsforce::kRuntimeJoints, 3>(
      Robot<nsforce::kRuntimeJoints>::panda());
}

}  // namespace
