// nsforce: the initial pose of the paper's experiment: on the target, at the optimum of the
// secondary task (|phid| = 0), found without a controller.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <string>

#include "nsforce/null_space_reference.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// How initial_pose() searches: the step gain on phid, the |phid| that counts as converged
/// (rad/s) and the most iterations.
struct InitialPoseSettings {
  double gain = 0.02;
  double tolerance = 1e-7;
  int max_iterations = 20000;

  /// Throws std::invalid_argument naming the field (`<name>.gain`) and the value.
  void validate(const std::string& name = "initial") const {
    detail::require(detail::is_positive_finite(gain), detail::field_name(name, "gain"), -1,
                    "positive and finite", gain);
    detail::require(detail::is_positive_finite(tolerance), detail::field_name(name, "tolerance"),
                    -1, "positive and finite", tolerance);
    detail::require(max_iterations >= 1, detail::field_name(name, "max_iterations"), -1,
                    "at least 1", max_iterations);
  }
};

/// Outcome of initial_pose().
template <int N>
struct InitialPose {
  VectorN<N> q = VectorN<N>::Zero(default_joints<N>);
  bool converged = false;
  int iterations = 0;
  double null_space_velocity_norm = 0.0;  ///< |phid| at the end (rad/s)
  double position_error = 0.0;            ///< |x(q) - target| at the end (m)
  const char* message = "";
};

namespace detail {

/// The search of initial_pose() with `phid(q)` given by `null_space_velocity` (a callable
/// `VectorN<N>(const VectorN<N>&)`); `settings` already validated.
template <int N, typename NullSpaceVelocity>
InitialPose<N> initial_pose_search(const PlanarRobot<N>& robot,
                                   NullSpaceVelocity&& null_space_velocity, const Vector2& target,
                                   const VectorN<N>& seed, const InitialPoseSettings& settings) {
  const double gain = settings.gain;
  const double tolerance = settings.tolerance;
  const int max_iterations = settings.max_iterations;
  InitialPose<N> result;
  result.q = seed;
  if (!target.allFinite() || !seed.allFinite()) {
    result.message = "the target and the seed must be finite";
    return result;
  }
  if (target.norm() >= robot.lengths().sum()) {
    result.message = "the target is out of reach (|target| >= sum of the link lengths)";
    return result;
  }
  auto ik_correction = [&robot, &target](VectorN<N>& q) {
    const Matrix2N<N> jac = robot.jacobian(q);
    const Matrix2 gram = jac * jac.transpose();
    const Vector2 error = target - robot.tcp_position(q);
    // Damped least squares: robust near singular seeds, Gauss-Newton away from them.
    const double damping = 1e-6 * (1.0 + gram.trace());
    const Vector2 solved = (gram + damping * Matrix2::Identity()).ldlt().solve(error);
    q.noalias() += jac.transpose() * solved;
  };
  int iteration = 0;
  double phid_norm = std::numeric_limits<double>::infinity();
  for (; iteration < max_iterations; ++iteration) {
    ik_correction(result.q);
    const VectorN<N> phid = null_space_velocity(result.q);
    phid_norm = phid.norm();
    if (!std::isfinite(phid_norm)) break;
    if (phid_norm < tolerance) break;
    result.q += gain * phid;
  }
  for (int polish = 0; polish < 100; ++polish) {
    ik_correction(result.q);
    if ((target - robot.tcp_position(result.q)).norm() < 1e-14) break;
  }
  result.iterations = iteration;
  result.null_space_velocity_norm = null_space_velocity(result.q).norm();
  result.position_error = (target - robot.tcp_position(result.q)).norm();
  if (!result.q.allFinite() || !std::isfinite(phid_norm)) {
    result.message = "the iteration produced a non-finite pose";
  } else if (!(phid_norm < tolerance)) {
    result.message = "the secondary-task optimisation did not converge within max_iterations";
  } else if (!(result.position_error < 1e-9)) {
    result.message = "the inverse kinematics did not converge onto the target";
  } else if (null_space_velocity(result.q).norm() >= 10.0 * tolerance) {
    result.message = "the IK polish moved the pose away from the optimum";
  } else {
    result.converged = true;
    result.message = "converged";
  }
  return result;
}

}  // namespace detail

/// The initial pose of docs/method.md#defaults: from `seed`, alternate a damped Gauss-Newton IK
/// correction onto `target` with steps `q += gain phid(q)` until |phid| < tolerance (at most
/// `max_iterations`), then polish the IK, so the arm starts at the optimum of the secondary cost
/// ("brought to the optimal pose before contact"). phid is the controller's (eq. 27, the same
/// function: desired_null_space_velocity()) for `robot` and `secondary`, without a controller.
/// Throws std::invalid_argument for invalid `secondary` ("secondary") or `settings` ("initial"),
/// or a `seed` without one entry per joint;
/// a search that fails is reported in the result (`converged`, `message`), never thrown.
template <int N>
InitialPose<N> initial_pose(const PlanarRobot<N>& robot, const SecondaryTask& secondary,
                            const Vector2& target, const VectorN<N>& seed,
                            const InitialPoseSettings& settings = {}) {
  secondary.validate("secondary");
  settings.validate("initial");
  detail::require_joint_entries(seed, robot.joint_count(), "seed");
  NullSpaceReference<N> workspace(robot.joint_count());
  auto null_space_velocity = [&robot, &secondary, &workspace](const VectorN<N>& q) {
    return workspace.velocity(robot, secondary, q);
  };
  return detail::initial_pose_search(robot, null_space_velocity, target, seed, settings);
}

}  // namespace nsforce
