// Real-time guarantees of SpatialRobot's per-state functions: noexcept, and no heap allocation
// after construction, for a compile-time N and for kRuntimeJoints, at finite and non-finite states.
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

}  // namespace
