// Force-included (`-include`, see tests/cpp/CMakeLists.txt) into every translation unit of
// test_realtime_alloc, its own copy of the harness main included, before anything else:
//
// - EIGEN_RUNTIME_NO_MALLOC, so that Eigen::internal::set_is_malloc_allowed(false) makes every heap
//   allocation of Eigen's a failed eigen_assert;
// - an eigen_assert that reports and aborts in every build type. Eigen's own eigen_assert is the C
//   assert(), which NDEBUG (CMake's Release) compiles away, and with it the NO_MALLOC check.
//
// Eigen's inline functions expand these macros, so they must be identical in every translation unit
// of the executable (one definition rule); a force-included header guarantees that, where a #define
// at the top of each source would not cover the harness main.
#pragma once

#if defined(EIGEN_CORE_H) || defined(EIGEN_MACROS_H)
#error "realtime_eigen_assert.hpp must come before any Eigen header (force-include it)"
#endif

#include <cstdio>
#include <cstdlib>

#ifndef EIGEN_RUNTIME_NO_MALLOC
#define EIGEN_RUNTIME_NO_MALLOC 1
#endif

namespace nsforce_check_realtime {

/// Reports a failed eigen_assert on stderr and aborts (the harness names the test that crashed).
[[noreturn]] inline void eigen_assert_failed(const char* expression, const char* file,
                                             int line) noexcept {
  std::fprintf(stderr, "%s:%d: eigen_assert(%s) failed\n", file, line, expression);
  std::fflush(stderr);
  std::abort();
}

}  // namespace nsforce_check_realtime

/// Lets the check sources verify that this header is in force.
#define NSFORCE_CHECK_REALTIME_EIGEN_ASSERT 1

#define eigen_assert(x)                                                                            \
  ((x) ? static_cast<void>(0)                                                                      \
       : ::nsforce_check_realtime::eigen_assert_failed(#x, __FILE__, __LINE__))
