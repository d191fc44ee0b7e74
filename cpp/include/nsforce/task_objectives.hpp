// nsforce: the secondary task of paper section VI (eq. 25-28) for any model and task, from the
// model terms of a TaskModel (dJ/dq_k and their rates), with unit-aware manipulability.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstddef>

#include "nsforce/decomposition.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// Yoshikawa's manipulability of the scaled task Jacobian, `w = sqrt(det(D J J^T D))`, D =
/// diag(`scale`) (m^M with the scale of TaskModel::task_scale); 0 where J J^T is singular.
template <int M, int N>
double task_manipulability(const MatrixMN<M, N>& jacobian, const VectorM<M>& scale) noexcept {
  MatrixMM<M> gram;
  gram.noalias() = jacobian * jacobian.transpose();
  const Eigen::LLT<MatrixMM<M>> factor(gram);
  if (factor.info() != Eigen::Success) return 0.0;
  const double root = factor.matrixLLT().diagonal().prod() * scale.prod();  // sqrt(det)
  return std::isfinite(root) && root > 0.0 ? root : 0.0;
}

/// psi (and, with `with_rate`, its exact rate along dq) of the secondary task at the state of
/// `model` (the general form of the planar secondary_task_terms()):
/// \code
///   dp/dq_k   = 2 F^T (dJ/dq_k) (J^T F)                 p = |J^T F|^2
///   dw/dq_k   = w tr(J+ dJ/dq_k),  J+ = J^T (J J^T)^-1   w = task_manipulability()
///   psi       = -w_tau grad p + w_man grad w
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
  const double manip = task_manipulability<M, N>(jac, model.task_scale);
  if (!(manip > 0.0)) return fail();
  terms.manipulability = manip;
  MatrixMM<M> gram;
  gram.noalias() = jac * jac.transpose();
  MatrixMM<M> gram_inverse;
  if (regularization_onset > 0.0) {
    bool damped = false;
    double conditioning = 0.0;
    if (!detail::regularized_inverse<M>(gram, model.task_scale, regularization_onset, gram_inverse,
                                        damped, conditioning)) {
      return fail();
    }
  } else {
    // Exact: a Cholesky solve, without the eigenvalues only the regularisation needs.
    const Eigen::LLT<MatrixMM<M>> gram_factor(gram);
    if (gram_factor.info() != Eigen::Success) return fail();
    gram_inverse = gram_factor.solve(MatrixMM<M>::Identity());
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
  return true;
}

}  // namespace nsforce
