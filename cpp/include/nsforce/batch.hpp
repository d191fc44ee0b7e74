// nsforce: many closed-loop runs on a pool of threads (parameter sweeps).
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "nsforce/controller.hpp"
#include "nsforce/metrics.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/simulation.hpp"
#include "nsforce/simulation_log.hpp"
#include "nsforce/task_path.hpp"
#include "nsforce/trajectory.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// One scenario of a batch: everything simulate() needs, owned by the job. The batch never
/// modifies a job: each run works on its own copies of the controller and the plant, so a job list
/// can be run again with the same result.
template <int N>
struct BatchJob {
  Controller<N> controller;  ///< copied as is for each run (not reset): give a fresh one
  Plant<N> plant;            ///< the plant with its environment
  Trajectory path;           ///< the reference (a TaskPath, Waypoints<2>, samples)
  VectorN<N> q0 = VectorN<N>::Zero(default_joints<N>);   ///< initial joint angles (rad)
  VectorN<N> dq0 = VectorN<N>::Zero(default_joints<N>);  ///< initial joint velocities (rad/s)
  SimulationSettings settings;  ///< duration, control period, divergence speed, metrics window
};

/// How a batch job ended.
enum class BatchStatus : std::uint8_t {
  ok = 0,        ///< ran to the end
  diverged = 1,  ///< stopped early (non-finite state or |dq| >= max_joint_speed); metrics partial
  failed = 2,    ///< threw before or while running (see BatchResult::error); no metrics
};

/// What a batch job produced. `log` is filled only when BatchOptions::keep_logs is set.
template <int N>
struct BatchResult {
  BatchStatus status = BatchStatus::failed;
  Metrics metrics{};            ///< over the logged samples (partial for a diverged run)
  std::size_t samples = 0;      ///< controller samples logged
  std::size_t plant_steps = 0;  ///< plant steps taken
  double end_time = 0.0;        ///< time of the last logged sample (s)
  SimulationLog<N> log{};       ///< the full log (keep_logs) or empty
  std::string error;            ///< what() of the exception of a failed job
};

/// Options of simulate_batch().
struct BatchOptions {
  unsigned threads = 0;   ///< worker threads; 0 = std::thread::hardware_concurrency()
  bool keep_logs = true;  ///< false: metrics only (one scratch log per thread, reused)
};

/// The number of threads simulate_batch() uses for `jobs` jobs: `requested` (0 = the hardware
/// concurrency, at least 1), at most one per job.
inline unsigned batch_thread_count(unsigned requested, std::size_t jobs) noexcept {
  unsigned threads = requested != 0U ? requested : std::thread::hardware_concurrency();
  if (threads == 0U) threads = 1U;
  if (jobs < threads) threads = jobs == 0U ? 1U : static_cast<unsigned>(jobs);
  return threads;
}

namespace detail {

/// Runs one job on copies of its controller and plant, logging into `log` (`result.log` or a
/// thread's scratch log); fills `result`. Never throws.
template <int N>
void run_batch_job(const BatchJob<N>& job, BatchResult<N>& result, SimulationLog<N>& log) noexcept {
  try {
    Controller<N> controller = job.controller;
    Plant<N> plant = job.plant;
    simulate(controller, plant, job.path, job.q0, job.dq0, job.settings, log);
    result.metrics = compute_metrics(log, job.path, job.settings);
    result.samples = log.samples;
    result.plant_steps = log.plant_steps;
    result.end_time = log.samples > 0 ? log.time(static_cast<Eigen::Index>(log.samples) - 1) : 0.0;
    result.status = log.diverged ? BatchStatus::diverged : BatchStatus::ok;
  } catch (const std::exception& error) {
    result = BatchResult<N>{};
    try {
      result.error = error.what();
    } catch (...) {  // the message could not be copied (out of memory): keep the status
    }
  } catch (...) {
    result = BatchResult<N>{};
  }
}

}  // namespace detail

/// Runs every job of `jobs` on a pool of `options.threads` threads (the calling thread is one of
/// them) and writes `results[i]` for `jobs[i]`. Work is handed out one job at a time through an
/// atomic counter, so threads that draw short jobs take more of them; each thread owns its
/// controller, plant and log copies, and nothing mutable is shared but the counter and each job's
/// own result slot. A job that throws is reported as BatchStatus::failed, never rethrown, so one
/// bad scenario cannot stop the batch. Each result is bit-identical to simulate() +
/// compute_metrics() on a copy of the same job, whatever the number of threads.
///
/// Not real-time: allocates the results and, with keep_logs, a log per job. If the system refuses
/// to start a thread, the batch runs on the threads it has (at least the calling one).
template <int N>
void simulate_batch(const std::vector<BatchJob<N>>& jobs, std::vector<BatchResult<N>>& results,
                    const BatchOptions& options = {}) {
  results.clear();
  results.resize(jobs.size());
  const unsigned threads = batch_thread_count(options.threads, jobs.size());
  std::atomic<std::size_t> next{0};
  auto work = [&jobs, &results, &next, keep_logs = options.keep_logs]() noexcept {
    SimulationLog<N> scratch;
    for (;;) {
      const std::size_t index = next.fetch_add(1, std::memory_order_relaxed);
      if (index >= jobs.size()) break;
      BatchResult<N>& result = results[index];
      detail::run_batch_job(jobs[index], result, keep_logs ? result.log : scratch);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1U);
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads available: the ones running (and this one) share the work
    }
  }
  work();
  for (std::thread& thread : pool) thread.join();
}

}  // namespace nsforce
