// nsforce benchmarks: a small timing harness (header-only, no dependency beyond the standard
// library and Linux's /proc).
//
// Each benchmark is a callable `f(i)` doing one call on input number i (benchmarks cycle through a
// fixed set of inputs with `i & mask`). The runner
//   1. warms it up (--warmup seconds) and picks a batch size: the smallest power of two whose batch
//      takes at least --batch-ns nanoseconds (and 100 times the cost of one clock read), so the
//      clock adds under 1 % to a batch;
//   2. times batches with std::chrono::steady_clock, in --repetitions short rounds that visit every
//      benchmark in turn (a change of machine load hits all of them alike; the benchmarks of one
//      quantity, nsforce's and its peers', run back to back), each round running a benchmark for
//      --min-time seconds and at least --min-batches batches (at most --max-time s);
//   3. reports per-call nanoseconds (batch time / batch size): median, p90, p99, p99.9 and max over
//      all batches of all rounds, the median of each round (and the best of them), and how much of
//      the CPU other processes took meanwhile (from /proc/stat: the busy time of the CPU we are
//      pinned to minus our own, sampled at the kernel's tick, so coarse for short rounds).
// Percentiles are of batch means (a batch of many short calls smooths single-call outliers).
#pragma once

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace nsforce_bench {

// ---- Optimisation barriers
// ------------------------------------------------------------------------

/// Makes the compiler assume `value` is read: its address escapes into an asm statement that
/// clobbers memory, so the value must be materialised and cannot be optimised away.
template <typename T>
inline void do_not_optimize(const T& value) noexcept {
  asm volatile("" : : "r"(&value) : "memory");
}

/// Makes the compiler assume any memory may have been read or written (forces loads to be redone).
inline void clobber_memory() noexcept { asm volatile("" : : : "memory"); }

// ---- Statistics -------------------------------------------------------------------------------

/// Linear-interpolation quantile (numpy's default) of sorted values; p in [0, 1].
inline double quantile_sorted(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double position = p * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

struct Summary {
  double median = 0.0;
  double p90 = 0.0;
  double p99 = 0.0;
  double p999 = 0.0;
  double max = 0.0;
  double min = 0.0;
};

inline Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return Summary{nan, nan, nan, nan, nan, nan};
  }
  std::sort(values.begin(), values.end());
  s.median = quantile_sorted(values, 0.5);
  s.p90 = quantile_sorted(values, 0.9);
  s.p99 = quantile_sorted(values, 0.99);
  s.p999 = quantile_sorted(values, 0.999);
  s.max = values.back();
  s.min = values.front();
  return s;
}

// ---- JSON output (a minimal writer: objects keep the order fields were added) -----------------

inline std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

/// Finite numbers with 6 significant digits (timings) or 17 (`exact`); NaN and inf become null.
inline std::string json_number(double value, bool exact = false) {
  if (!std::isfinite(value)) return "null";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), exact ? "%.17g" : "%.6g", value);
  return buffer;
}
inline std::string json_integer(long long value) { return std::to_string(value); }
inline std::string json_bool(bool value) { return value ? "true" : "false"; }

/// An object under construction: add(key, already-serialised value).
class JsonObject {
 public:
  JsonObject& add(const std::string& key, const std::string& serialized) {
    fields_.emplace_back(key, serialized);
    return *this;
  }
  JsonObject& add_string(const std::string& key, const std::string& value) {
    return add(key, json_string(value));
  }
  JsonObject& add_number(const std::string& key, double value, bool exact = false) {
    return add(key, json_number(value, exact));
  }
  std::string str(int indent = 0) const {
    if (fields_.empty()) return "{}";
    const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
    std::string out = "{\n";
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      out += pad + json_string(fields_[i].first) + ": " + fields_[i].second;
      out += (i + 1 < fields_.size()) ? ",\n" : "\n";
    }
    return out + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  }

 private:
  std::vector<std::pair<std::string, std::string>> fields_;
};

inline std::string json_array(const std::vector<std::string>& serialized, int indent = 0) {
  if (serialized.empty()) return "[]";
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  std::string out = "[\n";
  for (std::size_t i = 0; i < serialized.size(); ++i) {
    out += pad + serialized[i] + ((i + 1 < serialized.size()) ? ",\n" : "\n");
  }
  return out + std::string(static_cast<std::size_t>(indent), ' ') + "]";
}

inline std::string json_number_array(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    out += json_number(values[i]) + (i + 1 < values.size() ? ", " : "");
  }
  return out + "]";
}

// ---- Machine information
// --------------------------------------------------------------------------

/// First "model name" of /proc/cpuinfo (empty if unavailable).
inline std::string cpu_model() {
  std::ifstream file("/proc/cpuinfo");
  std::string line;
  while (std::getline(file, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        std::string name = line.substr(colon + 1);
        name.erase(0, name.find_first_not_of(" \t"));
        return name;
      }
    }
  }
  return "";
}

/// The whole /proc/loadavg line (1, 5, 15-minute load averages, runnable/total tasks, last pid).
inline std::string load_average() {
  std::ifstream file("/proc/loadavg");
  std::string line;
  std::getline(file, line);
  return line;
}

/// The CPUs this process may run on, e.g. "1" or "0-1" (as taskset would print them).
inline std::vector<int> allowed_cpus() {
  std::vector<int> cpus;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
      if (CPU_ISSET(cpu, &set)) cpus.push_back(cpu);
    }
  }
  return cpus;
}

inline std::string cpu_list(const std::vector<int>& cpus) {
  std::string out;
  for (std::size_t i = 0; i < cpus.size(); ++i) out += (i ? "," : "") + std::to_string(cpus[i]);
  return out;
}

/// UTC date and time, ISO 8601.
inline std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

/// CPU accounting from /proc: busy and total ticks of one CPU (or of all, `cpu < 0`) and this
/// process's own user + system ticks.
struct CpuTicks {
  long long busy = 0;
  long long total = 0;
  long long own = 0;
  bool valid = false;
};

inline CpuTicks read_cpu_ticks(int cpu) {
  CpuTicks ticks;
  std::ifstream stat("/proc/stat");
  const std::string wanted = cpu < 0 ? "cpu" : "cpu" + std::to_string(cpu);
  std::string line;
  while (std::getline(stat, line)) {
    std::istringstream fields(line);
    std::string name;
    fields >> name;
    if (name != wanted) continue;
    // user nice system idle iowait irq softirq steal
    long long value[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    for (long long& v : value) fields >> v;
    ticks.busy = value[0] + value[1] + value[2] + value[5] + value[6] + value[7];
    ticks.total = ticks.busy + value[3] + value[4];
    ticks.valid = true;
    break;
  }
  std::ifstream self("/proc/self/stat");
  std::string content((std::istreambuf_iterator<char>(self)), std::istreambuf_iterator<char>());
  const auto close = content.rfind(')');
  if (close != std::string::npos) {
    std::istringstream rest(content.substr(close + 2));
    std::string field;
    // Fields after the command: state(3) ... utime(14) stime(15); rest starts at field 3.
    long long utime = 0;
    long long stime = 0;
    for (int index = 3; index <= 15 && rest >> field; ++index) {
      if (index == 14) utime = std::atoll(field.c_str());
      if (index == 15) stime = std::atoll(field.c_str());
    }
    ticks.own = utime + stime;
  } else {
    ticks.valid = false;
  }
  return ticks;
}

/// Share of the watched CPU(s) that other processes used between two readings: a fraction of the
/// one CPU we are pinned to, or a number of CPUs when unpinned (NaN when /proc is unreadable).
inline double others_load(const CpuTicks& before, const CpuTicks& after, int cpu, int cpu_count) {
  if (!before.valid || !after.valid) return std::numeric_limits<double>::quiet_NaN();
  const double total = static_cast<double>(after.total - before.total);
  if (!(total > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double others = static_cast<double>((after.busy - before.busy) - (after.own - before.own));
  const double cpus = cpu < 0 ? static_cast<double>(std::max(cpu_count, 1)) : 1.0;
  return std::max(0.0, others / total * cpus);
}

// ---- Options ------------------------------------------------------------------------------------

struct Options {
  std::string json_path;     ///< --json FILE: write every result there
  std::string filter;        ///< --filter REGEX: run the benchmarks whose id matches (ECMAScript)
  double min_time = 0.05;    ///< --min-time S: per benchmark and round
  double max_time = 2.0;     ///< --max-time S: per benchmark and round (caps --min-batches)
  double warmup = 0.1;       ///< --warmup S: before the first round
  double batch_ns = 2000.0;  ///< --batch-ns NS: least duration of one timed batch
  std::size_t min_batches = 3;  ///< --min-batches K: per benchmark and round
  int repetitions = 20;         ///< --repetitions R: rounds over all benchmarks
  bool list = false;            ///< --list: print the benchmark ids and exit
  bool check = true;            ///< --no-check: skip the agreement check
  std::string profile;  ///< --profile ID: run exactly --calls calls of one benchmark, no timing
  std::size_t profile_calls = 10000;  ///< --calls K
};

inline const char* usage() {
  return "usage: nsforce_bench [--json FILE] [--filter REGEX] [--min-time S] [--max-time S]\n"
         "                     [--warmup S] [--batch-ns NS] [--min-batches K] [--repetitions R]\n"
         "                     [--list] [--no-check] [--profile ID [--calls K]]\n"
         "  Benchmark ids are group/quantity/side, e.g. controller/full_step/nsforce;\n"
         "  --filter selects with a regular expression searched in the id.\n"
         "  --profile runs K calls of the one benchmark with that exact id inside\n"
         "  nsforce_bench_profile_region() (for valgrind --toggle-collect), untimed.\n";
}

inline Options parse_options(int argc, char** argv) {
  Options options;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(argv[i]) + " needs a value");
    return argv[++i];
  };
  auto positive = [](const std::string& name, const std::string& text) {
    char* end = nullptr;
    const double number = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(number > 0.0) || !std::isfinite(number)) {
      throw std::invalid_argument(name + " must be a positive number, got '" + text + "'");
    }
    return number;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--json") {
      options.json_path = value(i);
    } else if (arg == "--filter") {
      options.filter = value(i);
    } else if (arg == "--min-time") {
      options.min_time = positive(arg, value(i));
    } else if (arg == "--max-time") {
      options.max_time = positive(arg, value(i));
    } else if (arg == "--warmup") {
      options.warmup = positive(arg, value(i));
    } else if (arg == "--batch-ns") {
      options.batch_ns = positive(arg, value(i));
    } else if (arg == "--min-batches") {
      options.min_batches = static_cast<std::size_t>(positive(arg, value(i)));
    } else if (arg == "--repetitions") {
      options.repetitions = static_cast<int>(positive(arg, value(i)));
    } else if (arg == "--list") {
      options.list = true;
    } else if (arg == "--no-check") {
      options.check = false;
    } else if (arg == "--profile") {
      options.profile = value(i);
    } else if (arg == "--calls") {
      options.profile_calls = static_cast<std::size_t>(positive(arg, value(i)));
    } else if (arg == "--help" || arg == "-h") {
      std::cout << usage();
      std::exit(0);
    } else {
      throw std::invalid_argument("unknown argument '" + arg + "'");
    }
  }
  options.max_time = std::max(options.max_time, options.min_time);
  if (!options.filter.empty()) {
    try {
      std::regex check(options.filter);
    } catch (const std::regex_error& error) {
      throw std::invalid_argument("--filter is not a valid regular expression: " + options.filter);
    }
  }
  return options;
}

// ---- Benchmarks and the runner
// ---------------------------------------------------------------------

using Clock = std::chrono::steady_clock;

/// Runs `count` calls starting at call number `cursor` (advanced by count).
using BatchFunction = std::function<void(std::size_t count, std::size_t& cursor)>;

struct Benchmark {
  std::string group;
  std::string quantity;
  std::string side;         ///< "nsforce", "pinocchio" or "mujoco"
  std::string description;  ///< what one call does
  BatchFunction batch;
  std::size_t batch_size = 1;
  std::size_t cursor = 0;
  std::vector<double> samples;             ///< per-call ns of every timed batch
  std::vector<double> repetition_medians;  ///< per-call ns, one per round
  std::vector<double> repetition_others;   ///< others' CPU share during each round
  std::size_t iterations = 0;              ///< timed calls in all
  double timed_seconds = 0.0;

  std::string id() const { return group + "/" + quantity + "/" + side; }
};

/// The region valgrind's --toggle-collect=nsforce_bench_profile_region names (never inlined).
extern "C" __attribute__((noinline)) inline void nsforce_bench_profile_region(
    const BatchFunction* batch, std::size_t count) {
  std::size_t cursor = 0;
  (*batch)(count, cursor);
  clobber_memory();
}

class Runner {
 public:
  explicit Runner(Options options) : options_(std::move(options)) {
    const std::vector<int> cpus = allowed_cpus();
    cpu_count_ = static_cast<int>(std::max<std::size_t>(cpus.size(), 1));
    watched_cpu_ = cpus.size() == 1 ? cpus.front() : -1;
    timer_ns_ = measure_timer_ns();
  }

  const Options& options() const noexcept { return options_; }
  double timer_ns() const noexcept { return timer_ns_; }
  int watched_cpu() const noexcept { return watched_cpu_; }

  /// Registers `call(i)` (one call on input number i) unless the filter excludes it.
  template <typename Call>
  void add(const std::string& group, const std::string& quantity, const std::string& side,
           const std::string& description, Call call) {
    Benchmark bench;
    bench.group = group;
    bench.quantity = quantity;
    bench.side = side;
    bench.description = description;
    if (!selected(bench.id())) return;
    bench.batch = [call](std::size_t count, std::size_t& cursor) mutable {
      for (std::size_t k = 0; k < count; ++k) {
        call(cursor + k);
        clobber_memory();
      }
      cursor += count;
    };
    benchmarks_.push_back(std::move(bench));
  }

  bool selected(const std::string& id) const {
    if (!options_.profile.empty()) return id == options_.profile;
    if (options_.filter.empty()) return true;
    return std::regex_search(id, std::regex(options_.filter));
  }

  std::vector<Benchmark>& benchmarks() noexcept { return benchmarks_; }
  const std::vector<Benchmark>& benchmarks() const noexcept { return benchmarks_; }

  const Benchmark* find(const std::string& group, const std::string& quantity,
                        const std::string& side) const {
    for (const Benchmark& b : benchmarks_) {
      if (b.group == group && b.quantity == quantity && b.side == side) return &b;
    }
    return nullptr;
  }

  /// --profile: exactly profile_calls calls of the selected benchmark, untimed.
  bool profile() {
    if (benchmarks_.size() != 1) {
      std::cerr << "--profile " << options_.profile << ": no benchmark has this id (see --list)\n";
      return false;
    }
    std::size_t cursor = 0;
    benchmarks_.front().batch(16, cursor);  // first touch outside the region
    nsforce_bench_profile_region(&benchmarks_.front().batch, options_.profile_calls);
    std::cout << "profiled " << options_.profile_calls << " calls of " << options_.profile << "\n";
    return true;
  }

  /// Warm-up and calibration of every benchmark, then the timed rounds. Within a round the
  /// benchmarks of one (group, quantity) run back to back (nsforce next to its peers), so the
  /// ratio of their round medians compares them under nearly the same machine conditions.
  void run() {
    for (Benchmark& b : benchmarks_) calibrate(b);
    const std::vector<std::size_t> order = run_order();
    for (int round = 0; round < options_.repetitions; ++round) {
      if (round == 0 || (round + 1) % 10 == 0 || round + 1 == options_.repetitions) {
        std::cout << "round " << (round + 1) << "/" << options_.repetitions << " ("
                  << benchmarks_.size() << " benchmarks)" << std::endl;
      }
      for (std::size_t index : order) time_round(benchmarks_[index]);
    }
  }

 private:
  /// Registration order, with each (group, quantity) gathered where it first appears.
  std::vector<std::size_t> run_order() const {
    std::vector<std::size_t> order;
    std::vector<bool> taken(benchmarks_.size(), false);
    for (std::size_t i = 0; i < benchmarks_.size(); ++i) {
      if (taken[i]) continue;
      for (std::size_t j = i; j < benchmarks_.size(); ++j) {
        if (!taken[j] && benchmarks_[j].group == benchmarks_[i].group &&
            benchmarks_[j].quantity == benchmarks_[i].quantity) {
          order.push_back(j);
          taken[j] = true;
        }
      }
    }
    return order;
  }

  static double measure_timer_ns() {
    constexpr int reads = 100000;
    double best = std::numeric_limits<double>::infinity();
    for (int attempt = 0; attempt < 5; ++attempt) {
      const auto start = Clock::now();
      Clock::time_point last = start;
      for (int i = 0; i < reads; ++i) {
        last = Clock::now();
        do_not_optimize(last);
      }
      const double ns = std::chrono::duration<double, std::nano>(last - start).count();
      best = std::min(best, ns / reads);
    }
    return best;
  }

  double time_batch(Benchmark& b, std::size_t count) {
    const auto start = Clock::now();
    b.batch(count, b.cursor);
    const auto stop = Clock::now();
    return std::chrono::duration<double, std::nano>(stop - start).count();
  }

  void calibrate(Benchmark& b) {
    const double target = std::max(options_.batch_ns, 100.0 * timer_ns_);
    std::size_t size = 1;
    const auto start = Clock::now();
    for (;;) {
      double best = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) best = std::min(best, time_batch(b, size));
      if (best >= target || size >= (std::size_t{1} << 24)) break;
      size *= 2;
    }
    b.batch_size = size;
    while (std::chrono::duration<double>(Clock::now() - start).count() < options_.warmup) {
      time_batch(b, size);
    }
  }

  void time_round(Benchmark& b) {
    // Re-warm caches and predictors after the other benchmarks ran: a few untimed batches.
    for (int k = 0; k < 3; ++k) time_batch(b, b.batch_size);
    std::vector<double> round;
    const CpuTicks before = read_cpu_ticks(watched_cpu_);
    const auto start = Clock::now();
    double elapsed = 0.0;
    while (elapsed < options_.max_time &&
           (elapsed < options_.min_time || round.size() < options_.min_batches)) {
      const double ns = time_batch(b, b.batch_size);
      round.push_back(ns / static_cast<double>(b.batch_size));
      elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    }
    const CpuTicks after = read_cpu_ticks(watched_cpu_);
    b.iterations += round.size() * b.batch_size;
    b.timed_seconds += elapsed;
    b.repetition_medians.push_back(summarize(round).median);
    b.repetition_others.push_back(others_load(before, after, watched_cpu_, cpu_count_));
    b.samples.insert(b.samples.end(), round.begin(), round.end());
  }

  Options options_;
  std::vector<Benchmark> benchmarks_;
  int watched_cpu_ = -1;
  int cpu_count_ = 1;
  double timer_ns_ = 0.0;
};

/// Median of the finite values (NaN if none).
inline double finite_median(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  return summarize(finite).median;
}

/// One benchmark's JSON record.
inline std::string benchmark_json(const Benchmark& b, int indent) {
  const Summary s = summarize(b.samples);
  const Summary reps = summarize(b.repetition_medians);
  JsonObject o;
  o.add_string("name", b.quantity)
      .add_string("group", b.group)
      .add_string("side", b.side)
      .add_string("id", b.id())
      .add_string("description", b.description)
      .add_string("unit", "ns")
      .add_number("median", s.median)
      .add_number("p90", s.p90)
      .add_number("p99", s.p99)
      .add_number("p999", s.p999)
      .add_number("max", s.max)
      .add_number("min", s.min)
      .add("iterations", json_integer(static_cast<long long>(b.iterations)))
      .add("batches", json_integer(static_cast<long long>(b.samples.size())))
      .add("batch_size", json_integer(static_cast<long long>(b.batch_size)))
      .add_number("timed_seconds", b.timed_seconds)
      .add("repetition_medians", json_number_array(b.repetition_medians))
      .add_number("best_round_median", reps.min)
      .add_number("repetition_median_spread", reps.max - reps.min)
      .add("others_cpu_share", json_number_array(b.repetition_others))
      .add_number("others_cpu_share_median", finite_median(b.repetition_others));
  return o.str(indent);
}

}  // namespace nsforce_bench
