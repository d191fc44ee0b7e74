// Real-time guarantees of the per-step functions (README "Real-time use (C++)"): no heap
// allocation after construction, on every path, and noexcept.
//
// Every path runs kStepsPerPath steps under two independent checks at once:
// 1. Eigen's own: this executable is built with EIGEN_RUNTIME_NO_MALLOC and an eigen_assert that
//    aborts in Release too (realtime_eigen_assert.hpp, force-included into every translation unit);
//    the steps run between set_is_malloc_allowed(false) and (true), so an allocation by Eigen
//    aborts the process (the harness prints "[CRASH ]" and the test's name).
// 2. A counter of every call to malloc, calloc, realloc, aligned_alloc, posix_memalign, memalign,
//    valloc, pvalloc and every form of operator new, defined below: this executable replaces the
//    global operator new / delete and interposes the C allocation functions, forwarding to glibc's
//    __libc_* implementations. It also sees what Eigen cannot: std::vector, std::string, a thrown
//    exception (__cxa_allocate_exception allocates with malloc).
// Control tests show that both checks do detect an allocation, so that a pass means something.
//
// Each path also counts, inside the bracket, the statuses it produced, and checks afterwards that
// it really took the path it is named after (saturated, near-singular, invalid input, ...).
#ifndef NSFORCE_CHECK_REALTIME_EIGEN_ASSERT
#error "force-include realtime_eigen_assert.hpp (see tests/cpp/CMakeLists.txt)"
#endif
#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "test_realtime_alloc needs EIGEN_RUNTIME_NO_MALLOC"
#endif

#include <malloc.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Core>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "check.hpp"
#include "nsforce/controller.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/trajectory.hpp"
#include "realtime_support.hpp"

// ---- The allocation counter. -------------------------------------------------------------------

namespace {

/// Kinds of allocation call the counter tells apart (every form of operator new is one kind).
enum AllocationKind : int {
  kMalloc,
  kCalloc,
  kRealloc,
  kAlignedAlloc,
  kPosixMemalign,
  kMemalign,
  kValloc,
  kPvalloc,
  kOperatorNew,
  kAllocationKinds
};

const char* const kAllocationKindNames[kAllocationKinds] = {
    "malloc",   "calloc", "realloc", "aligned_alloc", "posix_memalign",
    "memalign", "valloc", "pvalloc", "operator new"};

/// Calls of each kind since the start of the process. Static storage: zero before any dynamic
/// initialisation, so allocations made before main() are counted safely. Relaxed atomics: the
/// checks are single-threaded; atomics only keep the counter well-defined if a library thread
/// allocates.
std::atomic<std::uint64_t> g_allocation_calls[kAllocationKinds];

inline void count_call(AllocationKind kind) noexcept {
  g_allocation_calls[kind].fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

// glibc's own allocator (exported, undeclared in its headers): the interposed functions forward to
// it, so memory from either side can be freed by the other.
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void* __libc_calloc(std::size_t count, std::size_t size) noexcept;
void* __libc_realloc(void* pointer, std::size_t size) noexcept;
void* __libc_memalign(std::size_t alignment, std::size_t size) noexcept;
void* __libc_valloc(std::size_t size) noexcept;
void* __libc_pvalloc(std::size_t size) noexcept;
void __libc_free(void* pointer) noexcept;
}

// The interposed C allocation functions (the executable's definitions take precedence over libc's
// for every caller in the process, libstdc++ included).
extern "C" {
void* malloc(std::size_t size) noexcept {
  count_call(kMalloc);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_call(kCalloc);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) noexcept {
  count_call(kRealloc);
  return __libc_realloc(pointer, size);
}
void free(void* pointer) noexcept { __libc_free(pointer); }
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_call(kAlignedAlloc);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_call(kPosixMemalign);
  const bool power_of_two = alignment != 0 && (alignment & (alignment - 1)) == 0;
  if (!power_of_two || alignment % sizeof(void*) != 0) return EINVAL;
  void* const pointer = __libc_memalign(alignment, size);
  if (pointer == nullptr) return ENOMEM;
  *out = pointer;
  return 0;
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_call(kMemalign);
  return __libc_memalign(alignment, size);
}
void* valloc(std::size_t size) noexcept {
  count_call(kValloc);
  return __libc_valloc(size);
}
void* pvalloc(std::size_t size) noexcept {
  count_call(kPvalloc);
  return __libc_pvalloc(size);
}
}

// The replaced global operator new / delete, every form (C++17: plain, array, nothrow, aligned).
namespace {

void* counted_new(std::size_t size, std::size_t alignment, bool nothrow) {
  count_call(kOperatorNew);
  if (size == 0) size = 1;
  alignment = std::max(alignment, alignof(std::max_align_t));
  for (;;) {
    void* const pointer = alignment <= alignof(std::max_align_t) ? __libc_malloc(size)
                                                                 : __libc_memalign(alignment, size);
    if (pointer != nullptr) return pointer;
    const std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) {
      if (nothrow) return nullptr;
      throw std::bad_alloc();
    }
    handler();
  }
}

void* counted_new_nothrow(std::size_t size, std::size_t alignment) noexcept {
  try {
    return counted_new(size, alignment, true);
  } catch (...) {  // a new_handler may throw
    return nullptr;
  }
}

constexpr std::size_t kDefaultAlignment = alignof(std::max_align_t);

}  // namespace

void* operator new(std::size_t size) { return counted_new(size, kDefaultAlignment, false); }
void* operator new[](std::size_t size) { return counted_new(size, kDefaultAlignment, false); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, kDefaultAlignment);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_new_nothrow(size, kDefaultAlignment);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return counted_new(size, static_cast<std::size_t>(alignment), false);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return counted_new(size, static_cast<std::size_t>(alignment), false);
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
void operator delete(void* pointer, const std::nothrow_t&) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer, const std::nothrow_t&) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::align_val_t) noexcept { __libc_free(pointer); }
void operator delete[](void* pointer, std::align_val_t) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::size_t, std::align_val_t) noexcept {
  __libc_free(pointer);
}
void operator delete[](void* pointer, std::size_t, std::align_val_t) noexcept {
  __libc_free(pointer);
}
void operator delete(void* pointer, std::align_val_t, const std::nothrow_t&) noexcept {
  __libc_free(pointer);
}
void operator delete[](void* pointer, std::align_val_t, const std::nothrow_t&) noexcept {
  __libc_free(pointer);
}

namespace {

using namespace nsforce_realtime;  // NOLINT(google-build-using-namespace): the fixtures of this
                                   // file

/// Steps of every allocation path (the number: many cycles, every branch repeated).
constexpr int kStepsPerPath = 10000;

/// Allocation calls of each kind (a difference of two readings of the counter).
struct AllocationCounts {
  std::uint64_t calls[kAllocationKinds] = {};

  std::uint64_t total() const {
    std::uint64_t sum = 0;
    for (const std::uint64_t count : calls) sum += count;
    return sum;
  }
  /// "none", or e.g. "operator new: 3, malloc: 1" (built after the bracket, never inside it).
  std::string describe() const {
    std::string text;
    for (int kind = 0; kind < kAllocationKinds; ++kind) {
      if (calls[kind] == 0) continue;
      if (!text.empty()) text += ", ";
      text += std::string(kAllocationKindNames[kind]) + ": " + std::to_string(calls[kind]);
    }
    return text.empty() ? "none" : text;
  }
};

AllocationCounts read_counter() {
  AllocationCounts counts;
  for (int kind = 0; kind < kAllocationKinds; ++kind) {
    counts.calls[kind] = g_allocation_calls[kind].load(std::memory_order_relaxed);
  }
  return counts;
}

AllocationCounts operator-(const AllocationCounts& after, const AllocationCounts& before) {
  AllocationCounts difference;
  for (int kind = 0; kind < kAllocationKinds; ++kind) {
    difference.calls[kind] = after.calls[kind] - before.calls[kind];
  }
  return difference;
}

AllocationCounts operator+(const AllocationCounts& a, const AllocationCounts& b) {
  AllocationCounts sum;
  for (int kind = 0; kind < kAllocationKinds; ++kind) {
    sum.calls[kind] = a.calls[kind] + b.calls[kind];
  }
  return sum;
}

/// Runs `body` with Eigen's heap allocation forbidden (an Eigen allocation aborts, in every build
/// type) and returns the allocation calls it made. `body` is a template parameter, not a
/// std::function, so that the bracket itself allocates nothing.
template <typename Body>
AllocationCounts count_allocations(Body&& body) {
  const AllocationCounts before = read_counter();
  Eigen::internal::set_is_malloc_allowed(false);
  body();
  Eigen::internal::set_is_malloc_allowed(true);
  return read_counter() - before;
}

/// The optimiser may remove an allocation whose result is unused (new/delete and malloc/free
/// pairs can be elided): this makes the pointer escape, at no cost.
inline void escape(const void* pointer) { asm volatile("" : : "g"(pointer) : "memory"); }

#define CHECK_NO_ALLOCATION(counts) CHECK_EQ((counts).describe(), std::string("none"))

// ---- Death tests: a child process that must die. -----------------------------------------------

struct ChildOutcome {
  bool killed_by_signal = false;
  int signal = 0;
  int exit_code = -1;
  std::string standard_error;
};

/// Runs `body` in a forked child (stderr captured, stdout discarded, no core file, default
/// SIGABRT action so the harness' crash report stays out of it) and reports how the child ended.
template <typename Body>
ChildOutcome run_in_child(Body&& body) {
  std::cout.flush();
  std::fflush(nullptr);  // or the child would print the parent's buffered output again
  int pipe_ends[2] = {-1, -1};
  if (pipe(pipe_ends) != 0) return {};
  const pid_t child = fork();
  if (child < 0) return {};
  if (child == 0) {
    const rlimit no_core{0, 0};
    setrlimit(RLIMIT_CORE, &no_core);
    std::signal(SIGABRT, SIG_DFL);
    dup2(pipe_ends[1], STDERR_FILENO);
    close(pipe_ends[0]);
    close(pipe_ends[1]);
    std::FILE* const null = std::freopen("/dev/null", "w", stdout);
    static_cast<void>(null);
    body();
    _exit(0);
  }
  close(pipe_ends[1]);
  ChildOutcome outcome;
  char buffer[512];
  for (;;) {
    const ssize_t got = read(pipe_ends[0], buffer, sizeof buffer);
    if (got <= 0) break;
    outcome.standard_error.append(buffer, static_cast<std::size_t>(got));
  }
  close(pipe_ends[0]);
  int status = 0;
  waitpid(child, &status, 0);
  if (WIFSIGNALED(status)) {
    outcome.killed_by_signal = true;
    outcome.signal = WTERMSIG(status);
  } else if (WIFEXITED(status)) {
    outcome.exit_code = WEXITSTATUS(status);
  }
  return outcome;
}

/// An index the optimiser cannot see through (for the out-of-range death test).
[[maybe_unused]] Eigen::Index opaque_index(Eigen::Index value) {
  volatile Eigen::Index copy = value;
  return copy;
}

// ---- Control tests: both checks can fail. ------------------------------------------------------
// (Once: they do not depend on the joint count, and test_realtime_alloc_runtime_joints.cpp
// includes this file.)
#ifndef NSFORCE_REALTIME_RUNTIME_JOINTS

TEST(realtime_alloc_control, counter_counts_a_vector_push_back) {
  const AllocationCounts counts = count_allocations([] {
    std::vector<double> values;
    values.push_back(1.0);
    escape(values.data());
  });
  CHECK(counts.calls[kOperatorNew] >= 1);
  CHECK(counts.total() >= 1);
  std::cout << "    (a std::vector push_back inside the bracket: " << counts.describe() << ")\n";
}

TEST(realtime_alloc_control, counter_counts_a_string_and_a_throw) {
  const AllocationCounts string_counts = count_allocations([] {
    std::string text(100, 'x');  // beyond the small-string buffer
    escape(text.data());
  });
  CHECK(string_counts.calls[kOperatorNew] >= 1);
  const AllocationCounts throw_counts = count_allocations([] {
    try {
      throw std::runtime_error("thrown inside the bracket");
    } catch (const std::exception& error) {
      escape(error.what());
    }
  });
  // __cxa_allocate_exception takes the exception object from malloc; the message's copy is an
  // operator new: at least one call either way.
  CHECK(throw_counts.total() >= 1);
}

TEST(realtime_alloc_control, counter_counts_every_c_allocation_function) {
  const AllocationCounts counts = count_allocations([] {
    void* const a = std::malloc(64);
    escape(a);
    void* const b = std::calloc(8, 8);
    escape(b);
    void* const c = std::realloc(a, 256);
    escape(c);
    void* const d = std::aligned_alloc(64, 128);
    escape(d);
    void* e = nullptr;
    const int failed = posix_memalign(&e, 64, 128);
    escape(e);
    void* const f = memalign(64, 128);
    escape(f);
    void* const g = valloc(128);
    escape(g);
    void* const h = pvalloc(128);
    escape(h);
    std::free(b);
    std::free(c);
    std::free(d);
    if (failed == 0) std::free(e);
    std::free(f);
    std::free(g);
    std::free(h);
  });
  for (int kind = 0; kind < kOperatorNew; ++kind) {
    SCOPED_CONTEXT(kAllocationKindNames[kind]);
    CHECK_EQ(counts.calls[kind], std::uint64_t{1});
  }
  CHECK_EQ(counts.calls[kOperatorNew], std::uint64_t{0});
}

TEST(realtime_alloc_control, counter_counts_every_form_of_operator_new) {
  const AllocationCounts counts = count_allocations([] {
    struct alignas(64) Overaligned {
      double value[8];
    };
    int* const plain = new int(1);
    escape(plain);
    int* const array = new int[4];
    escape(array);
    int* const nothrow = new (std::nothrow) int(2);
    escape(nothrow);
    Overaligned* const aligned = new Overaligned();
    escape(aligned);
    Overaligned* const aligned_array = new Overaligned[2];
    escape(aligned_array);
    delete plain;
    delete[] array;
    delete nothrow;
    delete aligned;
    delete[] aligned_array;
  });
  CHECK_EQ(counts.calls[kOperatorNew], std::uint64_t{5});
}

TEST(realtime_alloc_control, counter_counts_an_eigen_heap_matrix) {
  // Eigen's aligned_malloc uses std::malloc: the counter sees Eigen too (Eigen's own check is off
  // here, or it would abort; see the death test below).
  const AllocationCounts before = read_counter();
  {
    Eigen::VectorXd heap_vector = Eigen::VectorXd::Zero(64);
    escape(heap_vector.data());
  }
  const AllocationCounts counts = read_counter() - before;
  CHECK(counts.total() >= 1);
}

TEST(realtime_alloc_control, eigen_no_malloc_aborts_in_every_build_type) {
#ifdef NDEBUG
  std::cout
      << "    (NDEBUG is defined: eigen_assert still aborts, see realtime_eigen_assert.hpp)\n";
#endif
  const ChildOutcome outcome = run_in_child([] {
    static_cast<void>(count_allocations([] {
      Eigen::VectorXd heap_vector(64);  // forbidden: a dynamic-size Eigen allocation
      escape(heap_vector.data());
    }));
  });
  CHECK(outcome.killed_by_signal);
  CHECK_EQ(outcome.signal, SIGABRT);
  CHECK(outcome.standard_error.find("heap allocation is forbidden") != std::string::npos);
  // Outside the bracket the same allocation is allowed (the bracket restores the state).
  CHECK(Eigen::internal::is_malloc_allowed());
  const ChildOutcome allowed = run_in_child([] {
    Eigen::VectorXd heap_vector(64);
    escape(heap_vector.data());
  });
  CHECK(!allowed.killed_by_signal);
  CHECK_EQ(allowed.exit_code, 0);
}

TEST(realtime_alloc_control, eigen_assert_is_active_in_every_build_type) {
  const ChildOutcome outcome = run_in_child([] {
    Eigen::Vector4d values = Eigen::Vector4d::Zero();
    escape(&values(opaque_index(7)));  // out of range: operator() must fail its eigen_assert
  });
  CHECK(outcome.killed_by_signal);
  CHECK_EQ(outcome.signal, SIGABRT);
  CHECK(outcome.standard_error.find("eigen_assert(") != std::string::npos);
}

#endif  // NSFORCE_REALTIME_RUNTIME_JOINTS

// ---- noexcept (compile time, and reported at run time). ----------------------------------------

using nsforce::ControllerGains;
using nsforce::Decomposition;
using nsforce::Environment;
using nsforce::InverseType;
using nsforce::RobotData;
using nsforce::TaskReference;

/// std::declval for an lvalue: never defined (unevaluated operands only), and noexcept itself, so
/// that noexcept(...) below is about the member function alone.
template <typename T>
T& lvalue() noexcept;

constexpr bool kStepIsNoexcept =
    noexcept(lvalue<Controller>().step(lvalue<const Vector>(), lvalue<const Vector>(),
                                       lvalue<const TaskReference>(), lvalue<const Vector2>()));
constexpr bool kSetGainsIsNoexcept =
    noexcept(lvalue<Controller>().set_gains(lvalue<const ControllerGains>()));
// Both forms of reset(). (On HEAD 1cfbe60 reset() was `reset(const Vector& = Vector::Zero())`: a
// default argument is evaluated by the caller, Eigen's constructors are not noexcept, so the
// expression `controller.reset()` was not noexcept. Fixed by a reset() overload.)
constexpr bool kResetIsNoexcept = noexcept(lvalue<Controller>().reset()) &&
                                  noexcept(lvalue<Controller>().reset(lvalue<const Vector>()));
constexpr bool kPlantStepIsNoexcept =
    noexcept(lvalue<Plant>().step(lvalue<Vector>(), lvalue<Vector>(), lvalue<const Vector>()));
constexpr bool kPlantContactsIsNoexcept =
    noexcept(lvalue<Plant>().contacts(lvalue<const Vector>(), lvalue<const Vector>()));
constexpr bool kDecompositionIsNoexcept = noexcept(lvalue<Decomposition<kCompiledJoints>>().compute(
    lvalue<const RobotData<kCompiledJoints>>(), InverseType::moore_penrose, 0.0));
constexpr bool kRobotComputeIsNoexcept = noexcept(lvalue<const Robot>().compute(
    lvalue<const Vector>(), lvalue<const Vector>(), lvalue<RobotData<kCompiledJoints>>()));
constexpr bool kEnvironmentIsNoexcept = noexcept(lvalue<const Environment>().evaluate(
    lvalue<const Robot>(), lvalue<const RobotData<kCompiledJoints>>(),
    lvalue<nsforce::ContactForces<kCompiledJoints>>()));

static_assert(kStepIsNoexcept, "Controller::step must be noexcept");
static_assert(kSetGainsIsNoexcept, "Controller::set_gains must be noexcept");
static_assert(kResetIsNoexcept, "Controller::reset must be noexcept");
static_assert(kPlantStepIsNoexcept, "Plant::step must be noexcept");
static_assert(kPlantContactsIsNoexcept, "Plant::contacts must be noexcept");
static_assert(kDecompositionIsNoexcept, "Decomposition::compute must be noexcept");
static_assert(kRobotComputeIsNoexcept, "PlanarRobot::compute must be noexcept");
static_assert(kEnvironmentIsNoexcept, "Environment::evaluate must be noexcept");

TEST(realtime_contract, per_step_functions_are_noexcept) {
  // The static_asserts above stop the build; these report the same facts in the test output.
  CHECK(kStepIsNoexcept);
  CHECK(kSetGainsIsNoexcept);
  CHECK(kResetIsNoexcept);
  CHECK(kPlantStepIsNoexcept);
  CHECK(kPlantContactsIsNoexcept);
  CHECK(kDecompositionIsNoexcept);
  CHECK(kRobotComputeIsNoexcept);
  CHECK(kEnvironmentIsNoexcept);
}

// ---- Inputs of the paths. ----------------------------------------------------------------------

constexpr double kPeriod = 1e-3;  // s, the controller's default control_period
constexpr double kPi = 3.14159265358979323846;

/// nominal_inputs(), made once before main(): making it builds a PlanarRobot, whose validation
/// builds std::strings (construction may allocate; only the steps are under test).
const Inputs kNominalInputs = nominal_inputs();

/// A smooth valid motion about the start pose (0.02 rad, 2 Hz): the nominal path.
Inputs moving_inputs(int k) {
  Inputs in = kNominalInputs;
  const double phase = 2.0 * kPi * 2.0 * kPeriod * k;
  for (int i = 0; i < kJoints; ++i) {
    in.q(i) += 0.02 * std::sin(phase + i);
    in.dq(i) = 0.25 * std::cos(phase + i);
  }
  in.measured_force(1) += std::sin(3.0 * phase);
  return in;
}

/// The arm almost stretched along -y (away from the wall and the bars): J H^-1 J^T has a
/// conditioning ratio far below regularization_onset; every 7th cycle the relative angles are
/// exactly zero.
Inputs stretched_inputs(int k) {
  Inputs in = kNominalInputs;
  const double wiggle = (k % 7 == 0) ? 0.0 : 1e-3 * std::sin(0.01 * k);
  in.q = vector_of(-0.5 * kPi + wiggle, wiggle, -wiggle, 0.5 * wiggle);
  in.dq = vector_of(0.1, -0.05, 0.02, 0.01);
  in.reference.position = Vector2(0.05, -0.9);  // pulls the TCP inwards
  return in;
}

/// Every input component and every invalid value, made before main() (both are std::vectors).
const std::vector<FieldComponent> kComponents = all_components();
const std::vector<InvalidValue> kInvalidValues = invalid_values();

/// Invalid input number k: field component k % 18, invalid value (k / 18) % 6.
Inputs invalid_inputs(int k) {
  Inputs in = moving_inputs(k);
  const std::size_t index = static_cast<std::size_t>(k);
  const FieldComponent& target = kComponents[index % kComponents.size()];
  component(in, target.field, target.index) =
      kInvalidValues[(index / kComponents.size()) % kInvalidValues.size()].value;
  return in;
}

Options limited_options(double torque_limit, double rate_limit) {
  Options options(kJoints);
  options.torque_limit = Vector::Constant(kJoints, torque_limit);
  options.torque_rate_limit = Vector::Constant(kJoints, rate_limit);
  return options;
}

/// Statuses seen over a path, counted inside the bracket (plain integers: no allocation).
struct StatusCounts {
  int steps = 0;
  int ok = 0;
  int invalid_input = 0;
  int near_singular = 0;
  int saturated = 0;
  int factorization_failed = 0;
  int non_finite_torque = 0;

  void add(const Command& command) {
    ++steps;
    if (command.status == Status::ok) ++ok;
    if (nsforce::has(command.status, Status::invalid_input)) ++invalid_input;
    if (nsforce::has(command.status, Status::near_singular)) ++near_singular;
    if (nsforce::has(command.status, Status::saturated)) ++saturated;
    if (nsforce::has(command.status, Status::factorization_failed)) ++factorization_failed;
    if (!command.torque.allFinite()) ++non_finite_torque;
  }
};

// ---- Controller<4>::step. ----------------------------------------------------------------------

TEST(realtime_alloc, controller_nominal_every_variant) {
  for (const InverseType inverse :
       {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
    for (const nsforce::NullSpaceLaw law :
         {nsforce::NullSpaceLaw::velocity, nsforce::NullSpaceLaw::posture,
          nsforce::NullSpaceLaw::none}) {
      SCOPED_CONTEXT("inverse ", static_cast<int>(inverse), ", null-space law ",
                     static_cast<int>(law));
      Options options(kJoints);
      options.inverse = inverse;
      options.null_space_law = law;
      Controller controller = paper_controller(options);
      StatusCounts seen;
      const AllocationCounts counts = count_allocations([&] {
        for (int k = 0; k < kStepsPerPath; ++k) seen.add(step(controller, moving_inputs(k)));
      });
      CHECK_NO_ALLOCATION(counts);
      CHECK_EQ(seen.ok, kStepsPerPath);  // the whole law, every cycle
      CHECK_EQ(seen.non_finite_torque, 0);
    }
  }
}

TEST(realtime_alloc, controller_first_cycle_after_construction) {
  // Each cycle is the first of a new controller (constructed outside the bracket: construction
  // may allocate). Valid input with limits off and on (the limiter starts from zero), and invalid
  // input (the safe torque before any valid cycle).
  struct Case {
    const char* name;
    Options options;
    bool invalid;
  };
  Options limited = limited_options(5.0, 1e3);
  Options damping = limited;
  damping.safe_mode = SafeMode::damping;
  const Case cases[] = {{"valid, limits off", Options(kJoints), false},
                        {"valid, limits on", limited, false},
                        {"invalid, damping mode, limits on", damping, true}};
  for (const Case& c : cases) {
    SCOPED_CONTEXT(c.name);
    std::optional<Controller> controller;
    StatusCounts seen;
    AllocationCounts counts;
    for (int k = 0; k < kStepsPerPath; ++k) {
      controller.emplace(paper_controller(c.options));
      const Inputs in = c.invalid ? invalid_inputs(k) : moving_inputs(k);
      counts = counts + count_allocations([&] { seen.add(step(*controller, in)); });
    }
    CHECK_NO_ALLOCATION(counts);
    CHECK_EQ(seen.invalid_input, c.invalid ? kStepsPerPath : 0);
    CHECK_EQ(seen.non_finite_torque, 0);
  }
}

TEST(realtime_alloc, controller_first_cycle_after_reset) {
  Controller controller = paper_controller(limited_options(5.0, 1e3));
  const Vector applied_torques[] = {Vector::Zero(kJoints), vector_of(1.0, -2.0, 0.5, 3.0),
                                    Vector::Constant(kJoints,
                                                     std::numeric_limits<double>::quiet_NaN())};
  StatusCounts seen;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      controller.reset(applied_torques[k % 3]);
      seen.add(step(controller, moving_inputs(k)));
    }
    controller.reset();  // the default argument
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(seen.invalid_input, 0);
  CHECK(seen.saturated > 0);  // the rate limiter started from the applied torque
}

TEST(realtime_alloc, controller_saturated) {
  // 2 N m and 0.2 N m per cycle, the reference jumping by 5 cm every 25 cycles: both limits are
  // active, each in some cycles (told apart from the torques).
  constexpr double kTorqueLimit = 2.0;  // N m
  constexpr double kRateLimit = 200.0;  // N m / s
  constexpr double kRateStep = kRateLimit * kPeriod;
  Controller controller = paper_controller(limited_options(kTorqueLimit, kRateLimit));
  StatusCounts seen;
  int magnitude_limited = 0;
  int rate_limited = 0;
  Vector previous = Vector::Zero(kJoints);
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      Inputs in = moving_inputs(k);
      if ((k / 25) % 2 == 1) in.reference.position(0) += 0.05;
      const Command& command = step(controller, in);
      seen.add(command);
      for (int i = 0; i < kJoints; ++i) {
        if (std::abs(command.torque(i)) == kTorqueLimit) ++magnitude_limited;
        if (std::abs(std::abs(command.torque(i) - previous(i)) - kRateStep) < 1e-12) {
          ++rate_limited;
        }
      }
      previous = command.torque;
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK(seen.saturated >= kStepsPerPath * 9 / 10);
  CHECK(magnitude_limited > 0);
  CHECK(rate_limited > 0);
  CHECK_EQ(seen.non_finite_torque, 0);
}

TEST(realtime_alloc, controller_near_singular_regularised) {
  for (const InverseType inverse :
       {InverseType::dynamically_consistent, InverseType::moore_penrose}) {
    SCOPED_CONTEXT("inverse ", static_cast<int>(inverse));
    Options options(kJoints);
    options.inverse = inverse;
    Controller controller = paper_controller(options);
    StatusCounts seen;
    int regularised = 0;
    const AllocationCounts counts = count_allocations([&] {
      for (int k = 0; k < kStepsPerPath; ++k) {
        const Command& command = step(controller, stretched_inputs(k));
        seen.add(command);
        if (command.task_conditioning < options.regularization_onset) ++regularised;
      }
    });
    CHECK_NO_ALLOCATION(counts);
    CHECK_EQ(seen.near_singular, kStepsPerPath);
    CHECK_EQ(regularised, kStepsPerPath);
    CHECK_EQ(seen.factorization_failed, 0);
    CHECK_EQ(seen.non_finite_torque, 0);
  }
}

TEST(realtime_alloc, controller_invalid_input_every_safe_mode) {
  // Runs of 14 invalid cycles (longer than hold_cycles = 10: hold, then damping) between valid
  // ones; every field component and invalid value in turn; limits off and on.
  for (const bool limits : {false, true}) {
    for (const SafeMode mode : kSafeModes) {
      SCOPED_CONTEXT(mode_name(mode), limits ? ", limits on" : ", limits off");
      Options options = limits ? limited_options(5.0, 1e3) : Options(kJoints);
      options.safe_mode = mode;
      Controller controller = paper_controller(options);
      StatusCounts seen;
      const AllocationCounts counts = count_allocations([&] {
        for (int k = 0; k < kStepsPerPath; ++k) {
          const bool valid = k % 15 == 0;
          seen.add(step(controller, valid ? moving_inputs(k) : invalid_inputs(k)));
        }
      });
      CHECK_NO_ALLOCATION(counts);
      CHECK_EQ(seen.invalid_input, kStepsPerPath - (kStepsPerPath + 14) / 15);
      CHECK_EQ(seen.non_finite_torque, 0);
    }
  }
}

TEST(realtime_alloc, controller_factorisation_failure) {
  // With every input limit at +inf, a finite but huge velocity overflows the law (C dq, Jdot dq):
  // the step reports factorization_failed and returns the safe torque. Alternating with valid
  // cycles, in hold mode (the last valid torque is held).
  Options options = limited_options(5.0, 1e3);
  options.safe_mode = SafeMode::hold;
  const double inf = std::numeric_limits<double>::infinity();
  options.input_limits = nsforce::InputLimits{inf, inf, inf, inf, inf, inf};
  Controller controller = paper_controller(options);
  StatusCounts seen;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      Inputs in = moving_inputs(k);
      if (k % 4 != 0) in.dq *= 1e300;
      seen.add(step(controller, in));
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(seen.factorization_failed, kStepsPerPath - kStepsPerPath / 4);
  CHECK_EQ(seen.invalid_input, 0);
  CHECK_EQ(seen.non_finite_torque, 0);
}

TEST(realtime_alloc, controller_set_gains_and_reset) {
  Controller controller = paper_controller();
  ControllerGains valid;
  valid.kn = 3.0;
  ControllerGains invalid;
  invalid.kv(1, 1) = -1.0;  // not positive definite
  int refused = 0;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      if (controller.set_gains(k % 2 == 0 ? valid : invalid) == Status::invalid_input) ++refused;
      if (k % 100 == 0) controller.reset();
      step(controller, moving_inputs(k));
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(refused, kStepsPerPath / 2);
}

TEST(realtime_alloc, controller_null_space_references) {
  // desired_null_space_velocity / _acceleration are noexcept per-state calls too.
  Controller controller = paper_controller();
  int finite = 0;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      const Inputs in = (k % 3 == 0) ? stretched_inputs(k) : moving_inputs(k);
      if (controller.desired_null_space_velocity(in.q).allFinite() &&
          controller.desired_null_space_acceleration(in.q, in.dq).allFinite()) {
        ++finite;
      }
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(finite, kStepsPerPath);
}

// ---- Decomposition<4>::compute and PlanarRobot<4>::compute. ------------------------------------

TEST(realtime_alloc, decomposition_every_path) {
  const Robot robot = paper_robot();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* name;
    InverseType inverse;
    double onset;
    int kind;  // 0 nominal, 1 near-singular, 2 exactly singular, 3 NaN state, 4 non-SPD H
  };
  const Case cases[] = {
      {"nominal, dynamically consistent", InverseType::dynamically_consistent, 0.0, 0},
      {"nominal, Moore-Penrose", InverseType::moore_penrose, 0.0, 0},
      {"near-singular, regularised, dynamically consistent", InverseType::dynamically_consistent,
       3e-2, 1},
      {"near-singular, regularised, Moore-Penrose", InverseType::moore_penrose, 3e-2, 1},
      {"exactly singular, exact inverse (fails)", InverseType::dynamically_consistent, 0.0, 2},
      {"NaN state (fails)", InverseType::moore_penrose, 3e-2, 3},
      {"H not positive definite (fails)", InverseType::dynamically_consistent, 0.0, 4},
  };
  for (const Case& c : cases) {
    SCOPED_CONTEXT(c.name);
    nsforce::RobotData<kCompiledJoints> data(kJoints);
    Decomposition<kCompiledJoints> decomposition;
    int failed = 0;
    int regularised = 0;
    const AllocationCounts counts = count_allocations([&] {
      for (int k = 0; k < kStepsPerPath; ++k) {
        Inputs in = c.kind == 1 ? stretched_inputs(k) : moving_inputs(k);
        if (c.kind == 2) in.q.setZero();  // stretched along +x: a zero row of J, exactly
        if (c.kind == 3) in.q(k % kJoints) = nan;
        robot.compute(in.q, in.dq, data);
        if (c.kind == 4) data.mass_matrix = -data.mass_matrix;
        if (decomposition.compute(data, c.inverse, c.onset) != Status::ok) ++failed;
        if (decomposition.regularized()) ++regularised;
      }
    });
    CHECK_NO_ALLOCATION(counts);
    CHECK_EQ(failed, c.kind >= 2 ? kStepsPerPath : 0);
    CHECK_EQ(regularised, c.kind == 1 ? kStepsPerPath : 0);
  }
}

TEST(realtime_alloc, planar_robot_every_path) {
  const Robot robot =
      Robot::uniform_rods(Vector::Constant(kJoints, 0.25), vector_of(1.0, 0.8, 0.6, 0.5),
                          Vector2(0.0, -9.81));  // the gravity branch too
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  nsforce::RobotData<kCompiledJoints> data(kJoints);
  int finite_mass = 0;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath; ++k) {
      Inputs in = (k % 2 == 0) ? moving_inputs(k) : stretched_inputs(k);
      if (k % 5 == 1) in.q(k % kJoints) = nan;
      if (k % 5 == 2) in.dq(k % kJoints) = -inf;
      if (k % 5 == 3) in.dq(k % kJoints) = 1e300;
      robot.compute(in.q, in.dq, data);
      if (data.mass_matrix.allFinite()) ++finite_mass;
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(finite_mass, kStepsPerPath - kStepsPerPath / 5);  // NaN angles give a NaN H only
}

// ---- Plant<4> with the wall and a bar in contact. ----------------------------------------------

TEST(realtime_alloc, plant_in_contact_every_path) {
  const Robot robot = paper_robot();
  const nsforce::Environment environment = contact_environment();
  Plant plant(robot, environment, 1e-4);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    int kind;  // 0 nominal, 1 NaN or +-Inf torque, 2 NaN state, 3 free run (no reset)
  };
  const Case cases[] = {
      {"in contact", 0}, {"non-finite torque", 1}, {"NaN velocity", 2}, {"free run", 3}};
  const Vector holding_torque = vector_of(0.5, -0.2, 0.1, 0.05);
  for (const Case& c : cases) {
    SCOPED_CONTEXT(c.name);
    Vector q = kNominalInputs.q;
    Vector dq = Vector::Zero(kJoints);
    int both_contacts = 0;
    int failed = 0;
    const AllocationCounts counts = count_allocations([&] {
      for (int k = 0; k < kStepsPerPath; ++k) {
        if (c.kind != 3) {  // every step from the contact state: every step is in contact
          q = kNominalInputs.q;
          dq = Vector::Constant(kJoints, 0.01 * std::sin(0.1 * k));
        }
        Vector torque = holding_torque;
        if (c.kind == 1) torque(k % kJoints) = (k % 3 == 0) ? nan : (k % 3 == 1 ? inf : -inf);
        if (c.kind == 2) dq(k % kJoints) = nan;
        const nsforce::ContactForces<kCompiledJoints>& forces = plant.contacts(q, dq);
        if (forces.wall_contact && forces.obstacle_contact) ++both_contacts;
        if (plant.step(q, dq, torque) != Status::ok) ++failed;
      }
    });
    CHECK_NO_ALLOCATION(counts);
    if (c.kind == 0 || c.kind == 3) CHECK_EQ(failed, 0);
    if (c.kind == 1 || c.kind == 2) CHECK_EQ(failed, kStepsPerPath);
    // (A NaN velocity makes the contact forces NaN-free zeros: max(0, NaN) is 0.)
    if (c.kind == 0 || c.kind == 1) CHECK_EQ(both_contacts, kStepsPerPath);
    if (c.kind == 3) CHECK(both_contacts > 0);
  }
}

TEST(realtime_alloc, closed_loop_controller_and_plant) {
  // The intended embedding (examples/realtime_loop.cpp): sensor read, step, 10 plant substeps;
  // kStepsPerPath plant steps (the controller's paths are covered above, 10 times as many).
  const Robot robot = paper_robot();
  Options options = limited_options(50.0, 2e4);
  options.safe_mode = SafeMode::damping;
  Controller controller = paper_controller(options);
  Plant plant(robot, contact_environment(), 1e-4);
  Vector q = kNominalInputs.q;
  Vector dq = Vector::Zero(kJoints);
  StatusCounts seen;
  int plant_failures = 0;
  const AllocationCounts counts = count_allocations([&] {
    for (int k = 0; k < kStepsPerPath / 10; ++k) {
      Inputs in = kNominalInputs;
      in.q = q;
      in.dq = dq;
      in.reference.velocity.setZero();
      in.reference.acceleration.setZero();
      in.measured_force = plant.contacts(q, dq).tcp_force;
      const Command& command = step(controller, in);
      seen.add(command);
      for (int s = 0; s < 10; ++s) {
        if (plant.step(q, dq, command.torque) != Status::ok) ++plant_failures;
      }
    }
  });
  CHECK_NO_ALLOCATION(counts);
  CHECK_EQ(plant_failures, 0);
  CHECK_EQ(seen.invalid_input, 0);
  CHECK_EQ(seen.non_finite_torque, 0);
}

}  // namespace

#ifndef NSFORCE_REALTIME_RUNTIME_JOINTS  // (the trajectory does not depend on the joint count)
// ---- Trajectory::reference, evaluated every control cycle by simulate(). -----------------------

TEST(realtime_alloc, trajectory_reference_of_every_kind) {
  // Built outside the bracket: construction allocates (the points, the samples, the spline's
  // slopes). A line, waypoints there and back with a dwell, and samples of each interpolation
  // (positions only: the clamped spline; with velocities: cubic Hermite; with accelerations:
  // quintic Hermite), each evaluated at 1 kHz from before its start to after its end.
  using nsforce::SampledTrajectory;
  using nsforce::Trajectory;
  using nsforce::Waypoints;
  Waypoints<2> there_and_back;
  there_and_back.points = {Vector2(-0.3, 0.65), Vector2(0.1, 0.65), Vector2(-0.3, 0.65)};
  there_and_back.dwell = 0.3;
  std::vector<double> times;
  std::vector<Vector2> positions;
  std::vector<Vector2> velocities;
  std::vector<Vector2> accelerations;
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.1 * k;
    times.push_back(t);
    positions.emplace_back(0.3 * std::cos(t), 0.6 + 0.1 * std::sin(t));
    velocities.emplace_back(-0.3 * std::sin(t), 0.1 * std::cos(t));
    accelerations.emplace_back(-0.3 * std::cos(t), -0.1 * std::sin(t));
  }
  const std::vector<Trajectory> paths = {
      Trajectory(nsforce::TaskPath{}),
      Trajectory(there_and_back),
      Trajectory(SampledTrajectory<2>(times, positions)),
      Trajectory(SampledTrajectory<2>(times, positions, velocities)),
      Trajectory(SampledTrajectory<2>(times, positions, velocities, accelerations)),
  };
  for (std::size_t i = 0; i < paths.size(); ++i) {
    SCOPED_CONTEXT("path ", i);
    const Trajectory& path = paths[i];
    const int cycles = static_cast<int>(path.duration() / kPeriod) + 200;
    double sum = 0.0;
    const AllocationCounts counts = count_allocations([&] {
      for (int k = 0; k < cycles; ++k) {
        const nsforce::TaskReference reference = path.reference(kPeriod * (k - 100));
        sum += reference.position.sum() + reference.velocity.sum() + reference.acceleration.sum() +
               reference.force.sum();
      }
    });
    CHECK_NO_ALLOCATION(counts);
    CHECK(std::isfinite(sum));
  }
}

#endif  // NSFORCE_REALTIME_RUNTIME_JOINTS
