// Self-test of the check harness (not a check of nsforce): one test passes, every other one fails
// in a known way. tests/python/test_cpp_checks.py runs it and asserts on its output and exit code,
// so that a harness that cannot fail is caught. Not matched by the test_*.cpp glob.
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "check.hpp"

namespace {

int returns_normally() { return 1; }
int throws_invalid_argument() { throw std::invalid_argument("lengths[2] must be positive"); }
int throws_runtime_error() { throw std::runtime_error("boom"); }

TEST(selftest, every_check_passes) {
  CHECK(true);
  REQUIRE(1 + 1 == 2);
  CHECK_EQ(3, 3);
  CHECK_NEAR(1.0, 1.0 + 1e-13, 1e-12);
  EXPECT_EIGEN_NEAR(Eigen::Matrix2d::Identity(),
                    (Eigen::Matrix2d::Identity() * (1.0 + 1e-13)).eval(), 1e-12);
  // Near zero: relative to the floor, where isApprox would fail.
  EXPECT_EIGEN_NEAR_FLOOR(Eigen::Vector3d::Constant(1e-14), Eigen::Vector3d::Zero(), 1e-12, 1.0);
  CHECK_THROWS_AS(throws_invalid_argument(), std::invalid_argument);
  CHECK_THROWS_AS(throws_invalid_argument(), std::logic_error);  // a base class
  CHECK_THROWS_WITH(throws_invalid_argument(), std::invalid_argument, "lengths[2]");
  CHECK_NOTHROW(returns_normally());
}

TEST(selftest, fails_check) { CHECK(1 + 1 == 3); }
TEST(selftest, fails_check_eq) { CHECK_EQ(2, 3); }
TEST(selftest, fails_check_near) { CHECK_NEAR(1.0, 1.1, 1e-3); }
TEST(selftest, fails_check_near_on_nan) {
  CHECK_NEAR(std::numeric_limits<double>::quiet_NaN(), 0.0, 1e300);
}
TEST(selftest, fails_eigen_near) {
  EXPECT_EIGEN_NEAR(Eigen::Matrix2d::Identity(), (2.0 * Eigen::Matrix2d::Identity()).eval(), 1e-6);
}
TEST(selftest, fails_eigen_near_on_nan) {
  EXPECT_EIGEN_NEAR(Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0),
                    Eigen::Vector2d::Zero(), 1e300);
}
TEST(selftest, fails_eigen_near_on_shape) {
  EXPECT_EIGEN_NEAR(Eigen::MatrixXd::Zero(2, 3), Eigen::MatrixXd::Zero(3, 2), 1.0);
}
TEST(selftest, fails_throws_when_nothing_is_thrown) {
  CHECK_THROWS_AS(returns_normally(), std::invalid_argument);
}
TEST(selftest, fails_throws_on_another_type) {
  CHECK_THROWS_AS(throws_runtime_error(), std::invalid_argument);
}
TEST(selftest, fails_throws_with_on_the_message) {
  CHECK_THROWS_WITH(throws_invalid_argument(), std::invalid_argument, "masses[0]");
}
TEST(selftest, fails_nothrow) { CHECK_NOTHROW(throws_runtime_error()); }
TEST(selftest, fails_require_and_stops) {
  REQUIRE(false);
  CHECK(false);  // never reached: the test reports one failure, not two
}
TEST(selftest, fails_without_any_check) {}
TEST(selftest, fails_on_an_escaping_exception) {
  CHECK(true);
  throws_runtime_error();
}
TEST(selftest, fails_with_context) {
  SCOPED_CONTEXT("context ", 42);
  CHECK(false);
}

// Crashes on request only (NSFORCE_CHECK_SELFTEST_CRASH set): the runner must name the test.
TEST(crash, aborts_on_request) {
  CHECK(true);
  if (std::getenv("NSFORCE_CHECK_SELFTEST_CRASH") != nullptr) std::abort();
}

}  // namespace
