// Checks of nsforce/orientation.hpp against independent references: the trace-and-skew formula of
// the rotation angle and axis, the left Jacobian of SO(3) written out, central differences in time
// along rotations turning at constant angular velocities.
#include <algorithm>
#include <cmath>
#include <random>

#include "check.hpp"
#include "nsforce/orientation.hpp"

namespace {

using nsforce::kPi;
using nsforce::Matrix3;
using nsforce::Vector3;

constexpr int kSamples = 200;  // random draws per check (fixed seeds)

Vector3 random_unit(std::mt19937& generator) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector3 v(normal(generator), normal(generator), normal(generator));
  return v.normalized();
}

/// A rotation by `angle` (rad) about `axis`, built with Eigen's AngleAxis (not the code under
/// test).
Matrix3 rotation(const Vector3& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Matrix3 random_rotation(std::mt19937& generator) {
  std::uniform_real_distribution<double> angle(0.0, kPi);
  return rotation(random_unit(generator), angle(generator));
}

/// The rotation vector by the textbook formulas: angle from the trace, axis from the skew part
/// (valid away from 0 and pi, where the test uses it).
Vector3 reference_log(const Matrix3& r) {
  const double angle = std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0));
  const Vector3 skew_part(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return angle / (2.0 * std::sin(angle)) * skew_part;
}

/// SO(3)'s left Jacobian, J_l(e) = I + (1 - cos t) / t^2 [e]x + (t - sin t) / t^3 [e]x^2.
Matrix3 left_jacobian(const Vector3& e) {
  const double t = e.norm();
  const Matrix3 k = nsforce::skew(e);
  return Matrix3::Identity() + (1.0 - std::cos(t)) / (t * t) * k +
         (t - std::sin(t)) / (t * t * t) * k * k;
}

/// exp(t [omega]x) start: the orientation at time t (s) of a frame turning at omega (rad/s).
Matrix3 turned(const Matrix3& start, const Vector3& omega, double t) {
  const double speed = omega.norm();
  return speed == 0.0 ? start : rotation(omega, speed * t) * start;
}

}  // namespace

TEST(orientation, wrap_angle_lands_in_the_half_open_interval_and_differs_by_whole_turns) {
  CHECK_NEAR(nsforce::wrap_angle(kPi), kPi, 0.0);
  CHECK_NEAR(nsforce::wrap_angle(-kPi), kPi, 0.0);
  CHECK_NEAR(nsforce::wrap_angle(3.0 * kPi), kPi, 1e-15);
  CHECK_NEAR(nsforce::wrap_angle(2.0 * kPi), 0.0, 1e-15);
  CHECK_NEAR(nsforce::wrap_angle(0.25), 0.25, 0.0);
  CHECK_NEAR(nsforce::wrap_angle(-0.25 - 4.0 * kPi), -0.25, 1e-14);
  std::mt19937 generator(11);
  std::uniform_real_distribution<double> angle(-40.0, 40.0);
  for (int k = 0; k < kSamples; ++k) {
    const double x = angle(generator);
    const double wrapped = nsforce::wrap_angle(x);
    SCOPED_CONTEXT("x = ", x);
    CHECK(wrapped > -kPi);
    CHECK(wrapped <= kPi);
    const double turns = (x - wrapped) / (2.0 * kPi);
    CHECK_NEAR(turns, std::round(turns), 1e-12);
  }
}

TEST(orientation, rotation_log_matches_the_trace_and_skew_formulas) {
  std::mt19937 generator(12);
  std::uniform_real_distribution<double> angle(0.05, kPi - 0.05);
  for (int k = 0; k < kSamples; ++k) {
    const Vector3 axis = random_unit(generator);
    const double theta = angle(generator);
    const Matrix3 r = rotation(axis, theta);
    SCOPED_CONTEXT("sample ", k, ", angle ", theta);
    EXPECT_EIGEN_NEAR(nsforce::rotation_log(r), reference_log(r), 1e-12);
    EXPECT_EIGEN_NEAR(nsforce::rotation_log(r), Vector3(theta * axis), 1e-12);
    EXPECT_EIGEN_NEAR(nsforce::rotation_exp(nsforce::rotation_log(r)), r, 1e-14);
  }
}

TEST(orientation, rotation_log_keeps_its_precision_near_zero_and_near_pi) {
  std::mt19937 generator(13);
  for (const double theta : {0.0, 1e-300, 1e-12, 1e-6, kPi - 1e-6, kPi - 1e-10}) {
    const Vector3 axis = random_unit(generator);
    SCOPED_CONTEXT("angle ", theta);
    const Vector3 expected = theta * axis;
    const Vector3 log = nsforce::rotation_log(rotation(axis, theta));
    // Relative to the angle: the rotation matrix holds the angle to about 1e-16 absolute, the
    // axis to 1e-16 / sin(angle) near pi.
    const double tolerance = theta > 3.0 ? 1e-16 / std::sin(theta) + 1e-15 : 1e-15;
    CHECK((log - expected).norm() <= tolerance * std::max(theta, 1e-300));
  }
  // At pi: either axis (the same rotation), length pi.
  const Vector3 axis = Vector3(1.0, 2.0, 2.0) / 3.0;
  const Vector3 at_pi = nsforce::rotation_log(rotation(axis, kPi));
  CHECK_NEAR(at_pi.norm(), kPi, 1e-14);
  CHECK_NEAR(std::abs(at_pi.normalized().dot(axis)), 1.0, 1e-14);
}

TEST(orientation, error_is_zero_at_the_reference_antisymmetric_and_at_most_pi) {
  std::mt19937 generator(14);
  for (int k = 0; k < kSamples; ++k) {
    const Matrix3 desired = random_rotation(generator);
    const Matrix3 actual = random_rotation(generator);
    SCOPED_CONTEXT("sample ", k);
    EXPECT_EIGEN_NEAR_FLOOR(nsforce::orientation_error(desired, desired), Vector3::Zero(), 1e-15,
                            1.0);
    const Vector3 e = nsforce::orientation_error(desired, actual);
    CHECK(e.norm() <= kPi + 1e-15);
    if (e.norm() < kPi - 1e-6) {
      EXPECT_EIGEN_NEAR(nsforce::orientation_error(actual, desired), Vector3(-e), 1e-12);
    }
    // The error rotates the actual orientation into the desired one, in world axes.
    EXPECT_EIGEN_NEAR(nsforce::rotation_exp(e) * actual, desired, 1e-13);
  }
}

TEST(orientation, error_turns_the_short_way_across_pi) {
  const Vector3 axis = Vector3(0.0, 0.6, 0.8);
  const Matrix3 actual = Matrix3::Identity();
  for (const double delta : {1e-3, 0.1, 0.5}) {
    SCOPED_CONTEXT("delta ", delta);
    const Vector3 below = nsforce::orientation_error(rotation(axis, kPi - delta), actual);
    const Vector3 beyond = nsforce::orientation_error(rotation(axis, kPi + delta), actual);
    EXPECT_EIGEN_NEAR(below, Vector3((kPi - delta) * axis), 1e-12);
    EXPECT_EIGEN_NEAR(beyond, Vector3(-(kPi - delta) * axis), 1e-12);
  }
}

TEST(orientation, left_jacobian_inverse_inverts_the_left_jacobian) {
  std::mt19937 generator(15);
  for (const double theta : {1e-5, 9.9e-5, 1.01e-4, 1e-3, 0.5, 2.0, 3.0, kPi - 1e-4}) {
    const Vector3 e = theta * random_unit(generator);
    SCOPED_CONTEXT("angle ", theta);
    EXPECT_EIGEN_NEAR(Matrix3(nsforce::so3_left_jacobian_inverse(e) * left_jacobian(e)),
                      Matrix3::Identity(), 1e-12);
  }
  EXPECT_EIGEN_NEAR(nsforce::so3_left_jacobian_inverse(Vector3::Zero()), Matrix3::Identity(), 0.0);
  // Finite at pi: the coefficient of [e]x^2 is 1 / pi^2 there.
  const Vector3 at_pi(0.0, 0.0, kPi);
  const Matrix3 k = nsforce::skew(at_pi);
  EXPECT_EIGEN_NEAR(nsforce::so3_left_jacobian_inverse(at_pi),
                    Matrix3(Matrix3::Identity() - 0.5 * k + k * k / (kPi * kPi)), 1e-14);
}

TEST(orientation,
     error_rate_matches_central_differences_and_is_the_velocity_error_at_the_reference) {
  std::mt19937 generator(16);
  std::normal_distribution<double> rate(0.0, 1.0);
  constexpr double kStep = 1e-6;  // s
  for (int k = 0; k < kSamples; ++k) {
    const Matrix3 desired = random_rotation(generator);
    const Matrix3 actual = k % 4 == 0 ? desired : random_rotation(generator);
    const Vector3 omega_d(rate(generator), rate(generator), rate(generator));
    const Vector3 omega(rate(generator), rate(generator), rate(generator));
    if (nsforce::orientation_error(desired, actual).norm() > kPi - 0.05) continue;
    SCOPED_CONTEXT("sample ", k);
    const Vector3 forward =
        nsforce::orientation_error(turned(desired, omega_d, kStep), turned(actual, omega, kStep));
    const Vector3 backward =
        nsforce::orientation_error(turned(desired, omega_d, -kStep), turned(actual, omega, -kStep));
    const Vector3 difference = (forward - backward) / (2.0 * kStep);
    const Vector3 analytic = nsforce::orientation_error_rate(desired, actual, omega_d, omega);
    EXPECT_EIGEN_NEAR(analytic, difference, 1e-7);
    if (k % 4 == 0) EXPECT_EIGEN_NEAR(analytic, Vector3(omega_d - omega), 1e-14);
  }
}

TEST(orientation, error_rate_is_within_order_error_times_rate_of_the_velocity_error_nearby) {
  std::mt19937 generator(17);
  std::normal_distribution<double> rate(0.0, 1.0);
  for (const double size : {1e-4, 1e-3, 1e-2, 1e-1}) {
    for (int k = 0; k < kSamples / 4; ++k) {
      const Matrix3 desired = random_rotation(generator);
      const Matrix3 actual = rotation(random_unit(generator), size) * desired;
      const Vector3 omega_d(rate(generator), rate(generator), rate(generator));
      const Vector3 omega(rate(generator), rate(generator), rate(generator));
      SCOPED_CONTEXT("|e| ", size, ", sample ", k);
      const Vector3 gap =
          nsforce::orientation_error_rate(desired, actual, omega_d, omega) - (omega_d - omega);
      // (J_l^-1 - I) contributes |e| |omega_d - R_e omega| / 2 to first order, R_e omega - omega
      // at most |e| |omega|.
      CHECK(gap.norm() <= 1.05 * size * (0.5 * (omega_d.norm() + omega.norm()) + omega.norm()));
    }
  }
}
