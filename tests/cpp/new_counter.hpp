// The C++ checks' counter of operator new: the replaceable global operator new and delete,
// counting each call (std::vector, std::string and exceptions allocate through them; Eigen's own
// allocations are caught by EIGEN_RUNTIME_NO_MALLOC, realtime_eigen_assert.hpp). Include it in
// exactly one translation unit of a check executable, its test source: the replacements are
// definitions, one per program. test_spatial_robot_alloc.cpp has its own, fuller counter (every
// form of operator new, per kind).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <new>

namespace nsforce_check {
/// operator new calls so far (any size, any thread).
inline std::atomic<std::uint64_t> g_news{0};
}  // namespace nsforce_check

// glibc's own entry points (as test_spatial_robot_alloc.cpp uses them): a free() of operator new's
// memory would be a mismatched deallocation to the compiler.
extern "C" {
void* __libc_malloc(std::size_t size) noexcept;
void __libc_free(void* pointer) noexcept;
}

void* operator new(std::size_t size) {
  nsforce_check::g_news.fetch_add(1, std::memory_order_relaxed);
  if (void* pointer = __libc_malloc(size > 0 ? size : 1)) return pointer;
  throw std::bad_alloc();
}
void operator delete(void* pointer) noexcept { __libc_free(pointer); }
void operator delete(void* pointer, std::size_t) noexcept { __libc_free(pointer); }
