// nsforce check harness: a small gtest-like test framework for tests/cpp (standard library and
// Eigen only).
//
//   #include "check.hpp"
//   TEST(planar_robot, jacobian_matches_finite_differences) {
//     CHECK(robot.dof == 4);
//     CHECK_EQ(status, nsforce::Status::ok);
//     CHECK_NEAR(energy, expected, 1e-12);
//     CHECK_THROWS_AS(make_bad_robot(), std::invalid_argument);
//     CHECK_THROWS_WITH(make_bad_robot(), std::invalid_argument, "lengths[2]");
//     EXPECT_EIGEN_NEAR(jacobian, finite_difference, 1e-8);
//     CHECK_NOTHROW(make_good_robot());
//     REQUIRE(status == nsforce::Status::ok);  // fatal: ends this test on failure
//     SCOPED_CONTEXT("N = ", N, ", sample ", k);  // printed under every failure in this scope
//   }
//
// Every CHECK_* is non-fatal: the failure (file:line, the expression and the values) is printed and
// the test continues; REQUIRE / REQUIRE_EIGEN_NEAR end the test. A test that executes no check at
// all fails (it cannot have tested anything). An exception escaping a test fails it.
//
// The runner (`nsforce_check::run_all`, or the `NSFORCE_CHECK_MAIN` macro that defines `main`, or
// check_main.cpp that CMake links into every check) accepts
//   --filter SUBSTRING   run only the tests whose "suite.name" contains SUBSTRING (repeatable: any)
//   --list               print the test names and exit
// prints one line per test (its failure messages indented below it; "[CRASH ]" and the test's name
// if a fatal signal, e.g. an assertion, kills the process) and closes with the line
// "N passed, M failed". The exit code is 0 only if every selected test passed (and at least one
// was selected).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <initializer_list>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace nsforce_check {

/// One registered test.
struct TestCase {
  const char* suite;
  const char* name;
  void (*body)();
  const char* file;
  int line;
};

inline std::vector<TestCase>& registry() {
  static std::vector<TestCase> tests;
  return tests;
}

/// Registers a test at static-initialisation time (used by the TEST macro).
struct Registrar {
  Registrar(const char* suite, const char* name, void (*body)(), const char* file, int line) {
    registry().push_back(TestCase{suite, name, body, file, line});
  }
};

/// Counters of the test being run.
struct CurrentTest {
  int checks = 0;
  int failures = 0;
  std::vector<std::string> context;  ///< SCOPED_CONTEXT messages, outermost first
  std::string log;                   ///< failure messages, printed under the test's result line
};

inline CurrentTest& current() {
  static CurrentTest state;
  return state;
}

/// Thrown by REQUIRE* to end the current test after a fatal failure.
struct AbortTest {};

/// Concatenates the printable forms of its arguments (doubles with 17 digits).
template <typename... Args>
std::string cat(const Args&... args) {
  std::ostringstream out;
  out.precision(17);
  (out << ... << args);
  return out.str();
}

/// Adds a line ("while: ...") to every failure message reported during its lifetime.
class ScopedContext {
 public:
  explicit ScopedContext(std::string message) { current().context.push_back(std::move(message)); }
  ~ScopedContext() { current().context.pop_back(); }
  ScopedContext(const ScopedContext&) = delete;
  ScopedContext& operator=(const ScopedContext&) = delete;
};

namespace detail {

template <typename T, typename = void>
struct is_streamable : std::false_type {};
template <typename T>
struct is_streamable<
    T, std::void_t<decltype(std::declval<std::ostream&>() << std::declval<const T&>())>>
    : std::true_type {};

/// Printable form of a value: operator<< where it exists, the underlying value of an enum,
/// "<unprintable>" otherwise. Doubles with 17 significant digits.
template <typename T>
std::string to_string(const T& value) {
  std::ostringstream out;
  out.precision(17);
  if constexpr (std::is_enum_v<T>) {
    out << static_cast<long long>(static_cast<std::underlying_type_t<T>>(value));
  } else if constexpr (std::is_same_v<T, bool>) {
    out << (value ? "true" : "false");
  } else if constexpr (is_streamable<T>::value) {
    out << value;
  } else {
    out << "<unprintable>";
  }
  return out.str();
}

inline void record_check() { ++current().checks; }

inline void record_failure(const char* file, int line, const std::string& message) {
  ++current().failures;
  std::string& log = current().log;
  log += "    " + std::string(file) + ':' + std::to_string(line) + ": FAILED " + message + '\n';
  for (const std::string& context : current().context) log += "      while: " + context + '\n';
}

/// Name of the test being run, for the crash report.
inline const char*& running_test() {
  static const char* name = nullptr;
  return name;
}

/// On a fatal signal (an assertion's abort, a segmentation fault), names the test that crashed.
inline void report_crash(int signal_number) {
  std::fflush(stdout);
  std::fputs("[CRASH ] ", stdout);
  std::fputs(running_test() != nullptr ? running_test() : "(outside any test)", stdout);
  std::fputs(" (fatal signal)\n", stdout);
  std::fflush(stdout);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

/// The "what()" of the exception being handled (call inside a catch block only).
inline std::string current_exception_description() {
  try {
    throw;
  } catch (const std::exception& error) {
    return std::string("std::exception with what() = \"") + error.what() + "\"";
  } catch (...) {
    return "an exception not derived from std::exception";
  }
}

inline void check_bool(bool passed, const char* expression, const char* file, int line,
                       bool fatal) {
  record_check();
  if (passed) return;
  record_failure(file, line, std::string(fatal ? "REQUIRE(" : "CHECK(") + expression + ")");
  if (fatal) throw AbortTest{};
}

template <typename A, typename B>
void check_eq(const A& a, const B& b, const char* a_text, const char* b_text, const char* file,
              int line) {
  record_check();
  if (a == b) return;
  record_failure(file, line,
                 std::string("CHECK_EQ(") + a_text + ", " + b_text +
                     ")\n      left:  " + to_string(a) + "\n      right: " + to_string(b));
}

inline void check_near(double a, double b, double tol, const char* a_text, const char* b_text,
                       const char* file, int line) {
  record_check();
  const double difference = std::abs(a - b);
  if (difference <= tol) return;  // false for NaN
  record_failure(file, line,
                 std::string("CHECK_NEAR(") + a_text + ", " + b_text +
                     ")\n      left:  " + to_string(a) + "\n      right: " + to_string(b) +
                     "\n      |left - right| = " + to_string(difference) +
                     " > tol = " + to_string(tol));
}

/// Norm-wise comparison of two matrices of equal shape:
///   ||a - b|| <= tol * max(||a||, ||b||, floor)
/// (Frobenius norms). Relative for matrices of norm above `floor`, absolute (tol * floor) below it,
/// so a comparison with zero works (isApprox fails there). NaN anywhere fails. Works on
/// dynamic-size copies, so that it is compiled once, whatever the operand types.
inline bool check_matrix_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tol,
                              double floor, const char* a_text, const char* b_text,
                              const char* file, int line, bool fatal) {
  record_check();
  std::ostringstream out;
  out.precision(17);
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    out << "EXPECT_EIGEN_NEAR(" << a_text << ", " << b_text << "): shapes differ, " << a.rows()
        << "x" << a.cols() << " vs " << b.rows() << "x" << b.cols();
    record_failure(file, line, out.str());
    if (fatal) throw AbortTest{};
    return false;
  }
  const double error = (a - b).norm();
  const double scale = std::max({a.norm(), b.norm(), floor});
  const bool finite = a.allFinite() && b.allFinite();
  if (finite && error <= tol * scale) return true;
  out << "EXPECT_EIGEN_NEAR(" << a_text << ", " << b_text << ")\n      ||left - right|| = " << error
      << " > tol * max(||left||, ||right||, floor) = " << tol << " * " << scale << " = "
      << tol * scale << " (relative error " << error / scale << ")"
      << "\n      left =\n"
      << a << "\n      right =\n"
      << b << "\n      left - right =\n"
      << (a - b);
  record_failure(file, line, out.str());
  if (fatal) throw AbortTest{};
  return false;
}

template <typename A, typename B>
bool check_eigen_near(const A& a, const B& b, double tol, double floor, const char* a_text,
                      const char* b_text, const char* file, int line, bool fatal) {
  return check_matrix_near(Eigen::MatrixXd(a), Eigen::MatrixXd(b), tol, floor, a_text, b_text, file,
                           line, fatal);
}

inline bool matches_filters(const std::string& full_name, const std::vector<std::string>& filters) {
  if (filters.empty()) return true;
  for (const std::string& filter : filters) {
    if (full_name.find(filter) != std::string::npos) return true;
  }
  return false;
}

}  // namespace detail

/// Runs the registered tests (see the top of this file for the arguments). Returns the exit code.
inline int run_all(int argc, char** argv) {
  std::vector<std::string> filters;
  bool list_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--filter" && i + 1 < argc) {
      filters.emplace_back(argv[++i]);
    } else if (argument.rfind("--filter=", 0) == 0) {
      filters.push_back(argument.substr(std::strlen("--filter=")));
    } else if (argument == "--list") {
      list_only = true;
    } else {
      std::cerr << "usage: " << argv[0] << " [--filter SUBSTRING]... [--list]\n"
                << "unknown argument: " << argument << '\n';
      return 2;
    }
  }
  for (const int signal_number : {SIGABRT, SIGSEGV, SIGFPE, SIGILL}) {
    std::signal(signal_number, &detail::report_crash);
  }
  int passed = 0;
  int failed = 0;
  for (const TestCase& test : registry()) {
    const std::string full_name = std::string(test.suite) + "." + test.name;
    if (!detail::matches_filters(full_name, filters)) continue;
    if (list_only) {
      std::cout << full_name << '\n';
      continue;
    }
    current() = CurrentTest{};
    detail::running_test() = full_name.c_str();
    const auto start = std::chrono::steady_clock::now();
    try {
      test.body();
    } catch (const AbortTest&) {
      // A fatal check already recorded the failure.
    } catch (...) {
      detail::record_failure(test.file, test.line,
                             "unexpected exception escaped the test: " +
                                 detail::current_exception_description());
    }
    const double elapsed_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (current().failures == 0 && current().checks == 0) {
      detail::record_failure(test.file, test.line, "the test executed no check");
    }
    const bool ok = current().failures == 0;
    (ok ? passed : failed) += 1;
    std::ostringstream line;
    line.precision(3);
    line << std::fixed << (ok ? "[ PASS ] " : "[ FAIL ] ") << full_name << " (" << current().checks
         << " checks";
    if (!ok) line << ", " << current().failures << " failed";
    line << ", " << elapsed_ms << " ms)";
    std::cout << line.str() << '\n' << current().log << std::flush;
    detail::running_test() = nullptr;
  }
  if (list_only) return 0;
  if (passed + failed == 0) {
    std::cout << "no test matches the filter\n";
  }
  std::cout << passed << " passed, " << failed << " failed" << std::endl;
  return (failed == 0 && passed > 0) ? 0 : 1;
}

}  // namespace nsforce_check

namespace nsforce_check::detail {
/// what() of a caught exception when it has one, "" otherwise.
template <typename E>
std::string what_of(const E& error) {
  if constexpr (std::is_base_of_v<std::exception, E>) {
    return error.what();
  } else {
    return std::string();
  }
}
}  // namespace nsforce_check::detail

// ---- Registration. ------------------------------------------------------------------------------
#define NSFORCE_CHECK_TEST_FN(suite, name) nsforce_check_test_##suite##_##name
#define NSFORCE_CHECK_TEST_REG(suite, name) nsforce_check_registrar_##suite##_##name

/// Defines and registers the test `suite.name` (both plain identifiers).
#define TEST(suite, name)                                                                          \
  static void NSFORCE_CHECK_TEST_FN(suite, name)();                                                \
  [[maybe_unused]] static const ::nsforce_check::Registrar NSFORCE_CHECK_TEST_REG(suite, name)(    \
      #suite, #name, &NSFORCE_CHECK_TEST_FN(suite, name), __FILE__, __LINE__);                     \
  static void NSFORCE_CHECK_TEST_FN(suite, name)()

#define NSFORCE_CHECK_CONCAT_INNER(a, b) a##b
#define NSFORCE_CHECK_CONCAT(a, b) NSFORCE_CHECK_CONCAT_INNER(a, b)

/// Labels the failures of the enclosing scope, e.g. SCOPED_CONTEXT("N = ", N, ", sample ", k).
#define SCOPED_CONTEXT(...)                                                                        \
  const ::nsforce_check::ScopedContext NSFORCE_CHECK_CONCAT(nsforce_check_context_, __LINE__)(     \
      ::nsforce_check::cat(__VA_ARGS__))

/// Defines main() running every registered test. Use in exactly one translation unit of a check.
#define NSFORCE_CHECK_MAIN                                                                         \
  int main(int argc, char** argv) { return ::nsforce_check::run_all(argc, argv); }

// ---- Checks. --------------------------------------------------------------------------------
#define CHECK(condition)                                                                           \
  ::nsforce_check::detail::check_bool(static_cast<bool>(condition), #condition, __FILE__,          \
                                      __LINE__, false)

/// Fatal: ends the test when the condition is false.
#define REQUIRE(condition)                                                                         \
  ::nsforce_check::detail::check_bool(static_cast<bool>(condition), #condition, __FILE__,          \
                                      __LINE__, true)

#define CHECK_EQ(a, b) ::nsforce_check::detail::check_eq((a), (b), #a, #b, __FILE__, __LINE__)

/// |a - b| <= tol (absolute; NaN fails).
#define CHECK_NEAR(a, b, tol)                                                                      \
  ::nsforce_check::detail::check_near((a), (b), (tol), #a, #b, __FILE__, __LINE__)

/// ||a - b|| <= tol * max(||a||, ||b||, 1): relative, with an absolute floor of 1.
#define EXPECT_EIGEN_NEAR(a, b, tol)                                                               \
  ::nsforce_check::detail::check_eigen_near((a), (b), (tol), 1.0, #a, #b, __FILE__, __LINE__, false)

/// ||a - b|| <= tol * max(||a||, ||b||, floor): choose `floor` as the natural scale of the quantity
/// (e.g. the product of the operand norms when `b` is an exact zero).
#define EXPECT_EIGEN_NEAR_FLOOR(a, b, tol, floor)                                                  \
  ::nsforce_check::detail::check_eigen_near((a), (b), (tol), (floor), #a, #b, __FILE__, __LINE__,  \
                                            false)

/// Fatal form of EXPECT_EIGEN_NEAR_FLOOR.
#define REQUIRE_EIGEN_NEAR(a, b, tol, floor)                                                       \
  ::nsforce_check::detail::check_eigen_near((a), (b), (tol), (floor), #a, #b, __FILE__, __LINE__,  \
                                            true)

/// `expr` must not throw.
#define CHECK_NOTHROW(expr)                                                                        \
  do {                                                                                             \
    ::nsforce_check::detail::record_check();                                                       \
    try {                                                                                          \
      static_cast<void>(expr);                                                                     \
    } catch (...) {                                                                                \
      ::nsforce_check::detail::record_failure(                                                     \
          __FILE__, __LINE__,                                                                      \
          std::string("CHECK_NOTHROW(" #expr "): threw ") +                                        \
              ::nsforce_check::detail::current_exception_description());                           \
    }                                                                                              \
  } while (false)

/// `expr` must throw an exception of type `type` (or derived from it).
#define CHECK_THROWS_AS(expr, type)                                                                \
  NSFORCE_CHECK_THROWS_IMPL(expr, type, nullptr, "CHECK_THROWS_AS(" #expr ", " #type ")")

/// As CHECK_THROWS_AS, and what() must contain the C string `substring`.
#define CHECK_THROWS_WITH(expr, type, substring)                                                   \
  NSFORCE_CHECK_THROWS_IMPL(expr, type, substring, "CHECK_THROWS_WITH(" #expr ", " #type ", ...)")

#define NSFORCE_CHECK_THROWS_IMPL(expr, type, substring, check_text)                               \
  do {                                                                                             \
    ::nsforce_check::detail::record_check();                                                       \
    const char* nsforce_check_substring = (substring);                                             \
    std::string nsforce_check_problem = "did not throw";                                           \
    try {                                                                                          \
      static_cast<void>(expr);                                                                     \
    } catch (const type& nsforce_check_error) {                                                    \
      const std::string nsforce_check_what =                                                       \
          ::nsforce_check::detail::what_of(nsforce_check_error);                                   \
      if (nsforce_check_substring == nullptr ||                                                    \
          nsforce_check_what.find(nsforce_check_substring) != std::string::npos) {                 \
        nsforce_check_problem.clear();                                                             \
      } else {                                                                                     \
        nsforce_check_problem = std::string("threw with what() = \"") + nsforce_check_what +       \
                                "\", which does not contain \"" + nsforce_check_substring + "\"";  \
      }                                                                                            \
    } catch (...) {                                                                                \
      nsforce_check_problem =                                                                      \
          "threw " + ::nsforce_check::detail::current_exception_description() + " instead";        \
    }                                                                                              \
    if (!nsforce_check_problem.empty()) {                                                          \
      ::nsforce_check::detail::record_failure(                                                     \
          __FILE__, __LINE__, std::string(check_text) + ": " + nsforce_check_problem);             \
    }                                                                                              \
  } while (false)
