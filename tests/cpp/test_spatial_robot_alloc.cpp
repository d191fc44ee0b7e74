// Real-time guarantees of SpatialRobot's per-state functions and of the spatial controller's step
// (RobotTaskController on the Panda, pose and position tasks): noexcept, and no heap allocation
// after construction, for a compile-time N and for kRuntimeJoints, at finite and non-finite states,
// near singularities, under the output limits; and the step's statuses and safe torques on each
// of those paths (the README's real-time promises, as test_realtime_alloc.cpp checks them for the
// planar controller).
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
#include <limits>
#include <new>
#include <utility>
#include <vector>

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

}  // namespace
