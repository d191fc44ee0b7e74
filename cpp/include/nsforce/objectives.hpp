// nsforce: the secondary task of paper section VI (eq. 25-28): joint-torque cost and
// manipulability.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "nsforce/decomposition.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Weights of the secondary task of an M-dimensional task: `psi = -w_tau grad p + w_man grad w`
/// and the optimisation step `k_o` of `phid = k_o Nbar H^-1 psi` (paper eq. 27,
/// docs/method.md#equations).
template <int M>
struct SecondaryTaskOf {
  double torque_weight = 1.0;           ///< w_tau (1/(N m)^2 scale, dimensionless weight)
  double manipulability_weight = 1000;  ///< w_man
  double step = 0.002;                  ///< k_o
  /// w_lim: weight of the joint-limit cost `p_lim = sum_i ((q_i - c_i) / h_i)^2` (c_i the middle
  /// of joint i's range, h_i its half-width; joints without finite limits count nothing), for the
  /// tasks of TaskModel (docs/method.md#the-secondary-task-eq-25-28); 0 (off) by default.
  double joint_limit_weight = 0.0;
  /// The TCP force F of the torque cost p = |J^T F|^2 (N; N m on a moment's rows): the desired
  /// force F_d, so that phid is a function of q alone ("brought to the optimal pose before
  /// contact"). The planar position task's default is the paper's 10 N along y; other tasks' is
  /// zero.
  VectorM<M> force = default_force();

  /// Throws std::invalid_argument naming the field (`<name>.w_man`, `<name>.w_lim`,
  /// `<name>.force[1]`) and the value unless the weights and the step are finite and >= 0 and the
  /// force is finite.
  void validate(const std::string& name = "secondary") const {
    detail::require(detail::is_non_negative_finite(torque_weight),
                    detail::field_name(name, "w_tau"), -1, "finite and non-negative",
                    torque_weight);
    detail::require(detail::is_non_negative_finite(manipulability_weight),
                    detail::field_name(name, "w_man"), -1, "finite and non-negative",
                    manipulability_weight);
    detail::require(detail::is_non_negative_finite(step), detail::field_name(name, "k_o"), -1,
                    "finite and non-negative", step);
    detail::require(detail::is_non_negative_finite(joint_limit_weight),
                    detail::field_name(name, "w_lim"), -1, "finite and non-negative",
                    joint_limit_weight);
    detail::require_each(force, detail::is_finite, detail::field_name(name, "force"), "finite");
  }

  /// True when the secondary task changes anything (a step and a weight are non-zero).
  bool active() const noexcept {
    return step != 0.0 &&
           (torque_weight != 0.0 || manipulability_weight != 0.0 || joint_limit_weight != 0.0);
  }

 private:
  static VectorM<M> default_force() {
    VectorM<M> value = VectorM<M>::Zero();
    if constexpr (M == kTaskDim) value(1) = 10.0;
    return value;
  }
};

/// The planar position task's secondary task.
using SecondaryTask = SecondaryTaskOf<kTaskDim>;

/// The gradient vector psi of the secondary cost and its rate along dq, at one state.
template <int N>
struct SecondaryTaskTerms {
  VectorN<N> gradient = VectorN<N>::Zero(default_joints<N>);       ///< psi (eq. 28)
  VectorN<N> gradient_rate = VectorN<N>::Zero(default_joints<N>);  ///< (d psi / dq) dq
  double torque_cost = 0.0;                                        ///< p = |J^T F|^2 (N^2 m^2)
  double manipulability = 0.0;                                     ///< w = sqrt(det(J J^T)) (m^2)
};

namespace detail {

/// Tails of the chain, `T_m = sum_{a>=m} l_a u_a`, as columns: `J[:, m] = R90 T_m`, and
/// `dJ/dq_k[:, j] = -T_{max(j,k)}`. Their rates `Tdot_m = sum_{a>=m} l_a u_perp_a thd_a`.
template <int N>
void chain_tails(const RobotData<N>& data, Matrix2N<N>& tails, Matrix2N<N>& tail_rates) noexcept {
  tails.resize(kTaskDim, data.joints());
  tail_rates.resize(kTaskDim, data.joints());
  tails.row(0) = data.jacobian.row(1);
  tails.row(1) = -data.jacobian.row(0);
  tail_rates.row(0) = data.jacobian_dot.row(1);
  tail_rates.row(1) = -data.jacobian_dot.row(0);
}

/// out_k = sum_j X.row(j) . tails.col(max(j, k)) = tr(X^T-weighted dJ/dq_k) up to sign, in O(N).
template <int N>
void contract_with_tails(const MatrixN2<N>& rows, const Matrix2N<N>& tails,
                         VectorN<N>& out) noexcept {
  const int n = joint_count_of<N>(rows.rows());
  out.resize(n);
  double suffix = 0.0;
  for (int k = n - 1; k >= 0; --k) {
    suffix += rows.row(k).dot(tails.col(k).transpose());
    out(k) = suffix;
  }
  Eigen::Matrix<double, 1, 2> prefix = Eigen::Matrix<double, 1, 2>::Zero();
  for (int k = 1; k < n; ++k) {
    prefix += rows.row(k - 1);
    out(k) += prefix.dot(tails.col(k).transpose());
  }
}

}  // namespace detail

/// Computes psi (and, with `with_rate`, its rate along dq) from a filled workspace.
///
/// Torque cost (eq. 25-26, with the design's correction): `p = |J^T F|^2`,
/// `dp/dq_k = 2 (J^T F)^T (dJ/dq_k)^T F`. Manipulability (Yoshikawa): `w = sqrt(det(J J^T))`,
/// `dw/dq_k = w tr(J+ dJ/dq_k)`. `psi = -w_tau grad p + w_man grad w`. The rate is exact: it
/// differentiates the closed forms along dq (no finite difference).
/// Returns false (and zeros) where J J^T is singular (w = 0), where grad w does not exist.
///
/// With `regularization_onset > 0` (the controller's), `(J J^T)^-1` in `J+` becomes the damped
/// inverse of detail::regularized_inverse_2x2 when the eigenvalue ratio of `J J^T` falls below the
/// onset: the rate of `grad w` otherwise grows like 1 / sigma_min near a singularity.
template <int N>
bool secondary_task_terms(const RobotData<N>& data, const Vector2& force, const SecondaryTask& task,
                          bool with_rate, SecondaryTaskTerms<N>& terms,
                          double regularization_onset = 0.0) noexcept {
  Matrix2N<N> tails;
  Matrix2N<N> tail_rates;
  detail::chain_tails(data, tails, tail_rates);
  const Matrix2N<N>& jac = data.jacobian;
  const Matrix2N<N>& jac_dot = data.jacobian_dot;

  // ---- torque cost ----
  const VectorN<N> torque = jac.transpose() * force;  // tau = J^T F
  terms.torque_cost = torque.squaredNorm();
  MatrixN2<N> rows = torque * force.transpose();
  VectorN<N> contraction;
  detail::contract_with_tails(rows, tails, contraction);
  const VectorN<N> torque_gradient = -2.0 * contraction;

  // ---- manipulability ----
  Matrix2 gram;
  gram.noalias() = jac * jac.transpose();
  const double det = gram.determinant();
  if (!(det > 0.0) || !std::isfinite(det)) {
    terms.gradient.setZero(data.joints());
    terms.gradient_rate.setZero(data.joints());
    terms.manipulability = 0.0;
    return false;
  }
  const double manip = std::sqrt(det);
  terms.manipulability = manip;
  Matrix2 gram_inverse;
  bool damped = false;
  if (!detail::regularized_inverse_2x2(gram, regularization_onset, gram_inverse, damped)) {
    terms.gradient.setZero(data.joints());
    terms.gradient_rate.setZero(data.joints());
    return false;
  }
  const MatrixN2<N> pinv = jac.transpose() * gram_inverse;
  VectorN<N> pinv_contraction;
  detail::contract_with_tails(pinv, tails, pinv_contraction);
  const VectorN<N> manip_gradient = -manip * pinv_contraction;

  terms.gradient =
      -task.torque_weight * torque_gradient + task.manipulability_weight * manip_gradient;
  if (!with_rate) {
    terms.gradient_rate.setZero(data.joints());
    return true;
  }

  // ---- rates along dq ----
  // d/dt dp/dq_k = 2 [ (Jdot^T F) . (dJ_k^T F) + tau . (dJ_k_dot^T F) ]
  const VectorN<N> torque_rate = jac_dot.transpose() * force;
  rows = torque_rate * force.transpose();
  VectorN<N> part;
  detail::contract_with_tails(rows, tails, part);
  rows = torque * force.transpose();
  VectorN<N> part_rate;
  detail::contract_with_tails(rows, tail_rates, part_rate);
  const VectorN<N> torque_gradient_rate = -2.0 * (part + part_rate);

  // wdot = w tr(J+ Jdot);  J+dot = (Jdot^T - J+ Adot) A^-1,  Adot = Jdot J^T + J Jdot^T
  const double manip_rate = manip * (pinv.transpose().cwiseProduct(jac_dot)).sum();
  Matrix2 gram_rate;
  gram_rate.noalias() = jac_dot * jac.transpose();
  gram_rate += gram_rate.transpose().eval();
  MatrixN2<N> pinv_rate = jac_dot.transpose();
  pinv_rate.noalias() -= pinv * gram_rate;
  pinv_rate = (pinv_rate * gram_inverse).eval();
  detail::contract_with_tails(pinv_rate, tails, part);
  detail::contract_with_tails(pinv, tail_rates, part_rate);
  const VectorN<N> manip_gradient_rate =
      -manip_rate * pinv_contraction - manip * (part + part_rate);

  terms.gradient_rate =
      -task.torque_weight * torque_gradient_rate + task.manipulability_weight * manip_gradient_rate;
  return true;
}

/// Joint-torque cost `p = |J^T F|^2` at q for the TCP force F (N^2 m^2).
template <int N>
double torque_cost(const PlanarRobot<N>& robot, const VectorN<N>& q,
                   const Vector2& force) noexcept {
  return (robot.jacobian(q).transpose() * force).squaredNorm();
}

/// Gradient of the torque cost, `dp/dq_k = 2 (J^T F)^T (dJ/dq_k)^T F` (paper eq. 25-26).
template <int N>
VectorN<N> torque_cost_gradient(const PlanarRobot<N>& robot, const VectorN<N>& q,
                                const Vector2& force) noexcept {
  RobotData<N> data(robot.joint_count());
  robot.compute_kinematics(q, VectorN<N>::Zero(robot.joint_count()), data);
  Matrix2N<N> tails;
  Matrix2N<N> tail_rates;
  detail::chain_tails(data, tails, tail_rates);
  const VectorN<N> torque = data.jacobian.transpose() * force;
  const MatrixN2<N> rows = torque * force.transpose();
  VectorN<N> contraction;
  detail::contract_with_tails(rows, tails, contraction);
  return -2.0 * contraction;
}

/// Yoshikawa manipulability `w = sqrt(det(J J^T))` (m^2).
template <int N>
double manipulability(const PlanarRobot<N>& robot, const VectorN<N>& q) noexcept {
  const Matrix2N<N> jac = robot.jacobian(q);
  const Matrix2 gram = jac * jac.transpose();
  return std::sqrt(std::max(0.0, gram.determinant()));
}

/// Gradient `dw/dq_k = w tr(J+ dJ/dq_k)`; zero at a singularity (w = 0).
template <int N>
VectorN<N> manipulability_gradient(const PlanarRobot<N>& robot, const VectorN<N>& q) noexcept {
  RobotData<N> data(robot.joint_count());
  robot.compute_kinematics(q, VectorN<N>::Zero(robot.joint_count()), data);
  SecondaryTask only_manipulability;
  only_manipulability.torque_weight = 0.0;
  only_manipulability.manipulability_weight = 1.0;
  SecondaryTaskTerms<N> terms;
  secondary_task_terms(data, Vector2::Zero(), only_manipulability, false, terms);
  return terms.gradient;
}

}  // namespace nsforce
