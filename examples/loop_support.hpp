// What the two real-time examples share: absolute deadlines on a monotonic clock and the
// per-status counters of the loop (plain counters, no allocation).
#pragma once

#include <ctime>

#include "nsforce/types.hpp"

namespace example {

/// t + `nanoseconds` (ns), normalised.
inline timespec add_nanoseconds(timespec t, long nanoseconds) {
  t.tv_nsec += nanoseconds;
  while (t.tv_nsec >= 1000000000L) {
    t.tv_nsec -= 1000000000L;
    ++t.tv_sec;
  }
  return t;
}

/// Whether `a` is after `b`.
inline bool later(const timespec& a, const timespec& b) {
  return a.tv_sec != b.tv_sec ? a.tv_sec > b.tv_sec : a.tv_nsec > b.tv_nsec;
}

/// How often each status bit was seen: plain counters, updated in the loop without allocation.
struct StatusCounts {
  long checked = 0;  ///< cycles whose status was inspected (all of them)
  long ok = 0;
  long near_singular = 0;         ///< warning: the task inertia is ill-conditioned
  long saturated = 0;             ///< warning: a torque or rate limit was active
  long invalid_input = 0;         ///< failure: the safe torque was commanded
  long factorization_failed = 0;  ///< failure: the safe torque was commanded

  void count(nsforce::Status status) {
    ++checked;
    if (status == nsforce::Status::ok) ++ok;
    if (nsforce::has(status, nsforce::Status::near_singular)) ++near_singular;
    if (nsforce::has(status, nsforce::Status::saturated)) ++saturated;
    if (nsforce::has(status, nsforce::Status::invalid_input)) ++invalid_input;
    if (nsforce::has(status, nsforce::Status::factorization_failed)) ++factorization_failed;
  }
  long failures() const { return invalid_input + factorization_failed; }
};

}  // namespace example
