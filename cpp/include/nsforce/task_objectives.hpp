// nsforce: the secondary task of paper section VI (eq. 25-28) for any model and task, from the
// model terms of a TaskModel (dJ/dq_k and their rates), with unit-aware manipulability.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "nsforce/cholesky.hpp"
#include "nsforce/decomposition.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

namespace detail {

/// `w = sqrt(det(D A D))` from the `L D' L^T` factor of `A = J J^T`: `sqrt(prod d'_i) prod D`;
/// 0 unless positive and finite.
template <int M>
double manipulability_of_factor(const Cholesky<M>& gram_factor, const VectorM<M>& scale) noexcept {
  const double root = std::sqrt(gram_factor.diagonal().prod()) * scale.prod();
  return std::isfinite(root) && root > 0.0 ? root : 0.0;
}

/// `-w_lim d p_lim / dq` added to `gradient`: `-2 w_lim (q_i - c_i) / h_i^2` for each joint with
/// finite limits (c_i the middle of its range, h_i the half-width; SecondaryTaskOf::
/// joint_limit_weight).
template <int N, int M>
void add_joint_limit_gradient(const TaskModel<N, M>& model, const SecondaryTaskOf<M>& task,
                              VectorN<N>& gradient) noexcept {
  for (int i = 0; i < model.joints(); ++i) {
    const double lower = model.lower_limits(i);
    const double upper = model.upper_limits(i);
    if (!(std::isfinite(lower) && std::isfinite(upper) && upper > lower)) continue;
    const double half = 0.5 * (upper - lower);
    gradient(i) -= 2.0 * task.joint_limit_weight * (model.joint_angles(i) - 0.5 * (upper + lower)) /
                   (half * half);
  }
}

/// The rate of add_joint_limit_gradient()'s term along dq: `-2 w_lim dq_i / h_i^2`.
template <int N, int M>
void add_joint_limit_gradient_rate(const TaskModel<N, M>& model, const SecondaryTaskOf<M>& task,
                                   VectorN<N>& gradient_rate) noexcept {
  for (int i = 0; i < model.joints(); ++i) {
    const double lower = model.lower_limits(i);
    const double upper = model.upper_limits(i);
    if (!(std::isfinite(lower) && std::isfinite(upper) && upper > lower)) continue;
    const double half = 0.5 * (upper - lower);
    gradient_rate(i) -= 2.0 * task.joint_limit_weight * model.joint_velocities(i) / (half * half);
  }
}

}  // namespace detail

/// Yoshikawa's manipulability of the scaled task Jacobian, `w = sqrt(det(D J J^T D))`, D =
/// diag(`scale`) (m^M with the scale of TaskModel::task_scale); 0 where J J^T is singular.
template <int M, int N>
double task_manipulability(const MatrixMN<M, N>& jacobian, const VectorM<M>& scale) noexcept {
  MatrixMM<M> gram;
  gram.noalias() = jacobian * jacobian.transpose();
  Cholesky<M> gram_factor;
  if (!gram_factor.compute(gram)) return 0.0;
  return detail::manipulability_of_factor<M>(gram_factor, scale);
}

/// psi (and, with `with_rate`, its exact rate along dq) of the secondary task at the state of
/// `model` (the general form of the planar secondary_task_terms()):
/// \code
///   dp/dq_k   = 2 F^T (dJ/dq_k) (J^T F)                 p = |J^T F|^2
///   dw/dq_k   = w tr(J+ dJ/dq_k),  J+ = J^T (J J^T)^-1   w = task_manipulability()
///   psi       = -w_tau grad p + w_man grad w - w_lim grad p_lim
///   p_lim     = sum_i ((q_i - c_i) / h_i)^2          over the joints with finite limits
/// \endcode
/// and their rates by the product rule, with `d/dt dJ/dq_k` from the model and
/// `d/dt J+ = (Jdot^T - J+ Adot) A^-1`, `A = J J^T`. The scaling D of the task rows leaves
/// `tr(J+ dJ/dq_k)` unchanged and multiplies w by det D. With `regularization_onset > 0`, `A^-1`
/// is the damped inverse of detail::regularized_inverse (eigenvalues of D A D). Returns false (and
/// zeros) without the model's Jacobian derivatives, or where J J^T is singular (w = 0).
template <int N, int M>
bool secondary_task_terms(const TaskModel<N, M>& model, const VectorM<M>& force,
                          const SecondaryTaskOf<M>& task, bool with_rate,
                          SecondaryTaskTerms<N>& terms,
                          double regularization_onset = 0.0) noexcept {
  const int n = model.joints();
  const auto fail = [&terms, n]() {
    terms.gradient.setZero(n);
    terms.gradient_rate.setZero(n);
    terms.manipulability = 0.0;
    return false;
  };
  if (!model.has_jacobian_derivatives) return fail();
  const MatrixMN<M, N>& jac = model.jacobian;
  const MatrixMN<M, N>& jac_dot = model.jacobian_dot;
  const auto& derivative = [&model](int k) -> const MatrixMN<M, N>& {
    return model.jacobian_derivatives[static_cast<std::size_t>(k)];
  };
  const auto& derivative_rate = [&model](int k) -> const MatrixMN<M, N>& {
    return model.jacobian_derivative_rates[static_cast<std::size_t>(k)];
  };

  // ---- torque cost ----
  const VectorN<N> torque = jac.transpose() * force;  // tau = J^T F
  terms.torque_cost = torque.squaredNorm();
  VectorN<N> torque_gradient(n);
  for (int k = 0; k < n; ++k) torque_gradient(k) = 2.0 * force.dot(derivative(k) * torque);

  // ---- manipulability ----
  MatrixMM<M> gram;  // A = J J^T, factorised once for w and (unregularised) for A^-1
  gram.noalias() = jac * jac.transpose();
  Cholesky<M> gram_factor;
  if (!gram_factor.compute(gram)) return fail();
  const double manip = detail::manipulability_of_factor<M>(gram_factor, model.task_scale);
  if (!(manip > 0.0)) return fail();
  terms.manipulability = manip;
  MatrixMM<M> gram_inverse;
  if (regularization_onset > 0.0) {
    bool damped = false;
    double conditioning = 0.0;
    if (!detail::regularized_inverse<M>(gram, model.task_scale, regularization_onset, gram_inverse,
                                        damped, conditioning)) {
      return fail();
    }
  } else {
    // Exact: the factor's inverse, without the eigenvalues only the regularisation needs.
    gram_factor.inverse(gram_inverse);
    if (!gram_inverse.allFinite()) return fail();
  }
  const MatrixNM<N, M> pinv = jac.transpose() * gram_inverse;
  VectorN<N> traces(n);  // tr(J+ dJ/dq_k)
  for (int k = 0; k < n; ++k) {
    traces(k) = (pinv.transpose().cwiseProduct(derivative(k))).sum();
  }
  const VectorN<N> manip_gradient = manip * traces;

  terms.gradient =
      -task.torque_weight * torque_gradient + task.manipulability_weight * manip_gradient;
  if (task.joint_limit_weight != 0.0) detail::add_joint_limit_gradient(model, task, terms.gradient);
  if (!with_rate) {
    terms.gradient_rate.setZero(n);
    return true;
  }

  // ---- rates along dq ----
  const VectorN<N> torque_rate = jac_dot.transpose() * force;
  VectorN<N> torque_gradient_rate(n);
  for (int k = 0; k < n; ++k) {
    torque_gradient_rate(k) =
        2.0 * (force.dot(derivative_rate(k) * torque) + force.dot(derivative(k) * torque_rate));
  }
  const double manip_rate = manip * (pinv.transpose().cwiseProduct(jac_dot)).sum();
  MatrixMM<M> gram_rate;
  gram_rate.noalias() = jac_dot * jac.transpose();
  gram_rate += gram_rate.transpose().eval();
  MatrixNM<N, M> pinv_rate = jac_dot.transpose();
  pinv_rate.noalias() -= pinv * gram_rate;
  pinv_rate = (pinv_rate * gram_inverse).eval();
  VectorN<N> manip_gradient_rate(n);
  for (int k = 0; k < n; ++k) {
    const double trace_rate = (pinv_rate.transpose().cwiseProduct(derivative(k))).sum() +
                              (pinv.transpose().cwiseProduct(derivative_rate(k))).sum();
    manip_gradient_rate(k) = manip_rate * traces(k) + manip * trace_rate;
  }
  terms.gradient_rate =
      -task.torque_weight * torque_gradient_rate + task.manipulability_weight * manip_gradient_rate;
  if (task.joint_limit_weight != 0.0) {
    detail::add_joint_limit_gradient_rate(model, task, terms.gradient_rate);
  }
  return true;
}

}  // namespace nsforce
