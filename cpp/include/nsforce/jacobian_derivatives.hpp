// nsforce: dJ/dq_k and its rate along dq for serial chains of revolute joints, from J and Jdot
// alone (what the secondary task needs: docs/spatial.md#the-model-terms-the-controller-needs).
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "nsforce/spatial_algebra.hpp"
#include "nsforce/task_model.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// Fills `model.jacobian_derivatives` and `model.jacobian_derivative_rates` (and sets
/// `has_jacobian_derivatives`) for a spatial chain of revolute joints from its 6 x N TCP Jacobian
/// `jacobian` (rows (v; omega), world axes, at the TCP origin) and its time derivative. Column j
/// of J is `(z_j x r_j; z_j)` with `r_j` from joint j's axis to the TCP, so
/// \code
///   dJ_j/dq_k = z_k x J_j             (k <= j, both halves)
///   dJ_j/dq_k = (z_j x J_v,k; 0)      (k > j)
/// \endcode
/// and their rates follow by the product rule, with `dz_k/dt` the angular half of Jdot's column
/// k. M = 6 keeps all rows; M = 3 the linear ones (the position task). O(N^2), no allocation.
template <int N, int M>
void revolute_chain_jacobian_derivatives(const MatrixMN<6, N>& jacobian,
                                         const MatrixMN<6, N>& jacobian_dot,
                                         TaskModel<N, M>& model) noexcept {
  static_assert(M == 3 || M == 6, "a spatial task has the 3 linear rows or all 6");
  using Vector3 = Eigen::Vector3d;
  const int n = joint_count_of<N>(jacobian.cols());
  for (int k = 0; k < n; ++k) {
    auto& d = model.jacobian_derivatives[static_cast<std::size_t>(k)];
    auto& rate = model.jacobian_derivative_rates[static_cast<std::size_t>(k)];
    d.setZero(M, n);
    rate.setZero(M, n);
    const Vector3 zk = jacobian.template block<3, 1>(3, k);
    const Vector3 zk_dot = jacobian_dot.template block<3, 1>(3, k);
    const Vector3 vk = jacobian.template block<3, 1>(0, k);
    const Vector3 vk_dot = jacobian_dot.template block<3, 1>(0, k);
    for (int j = 0; j < n; ++j) {
      const Vector3 zj = jacobian.template block<3, 1>(3, j);
      const Vector3 zj_dot = jacobian_dot.template block<3, 1>(3, j);
      if (k <= j) {
        const Vector3 vj = jacobian.template block<3, 1>(0, j);
        const Vector3 vj_dot = jacobian_dot.template block<3, 1>(0, j);
        d.template block<3, 1>(0, j) = spatial::cross(zk, vj);
        rate.template block<3, 1>(0, j) = spatial::cross(zk_dot, vj) + spatial::cross(zk, vj_dot);
        if constexpr (M == 6) {
          d.template block<3, 1>(3, j) = spatial::cross(zk, zj);
          rate.template block<3, 1>(3, j) = spatial::cross(zk_dot, zj) + spatial::cross(zk, zj_dot);
        }
      } else {
        d.template block<3, 1>(0, j) = spatial::cross(zj, vk);
        rate.template block<3, 1>(0, j) = spatial::cross(zj_dot, vk) + spatial::cross(zj, vk_dot);
      }
    }
  }
  model.has_jacobian_derivatives = true;
}

/// The same for the planar chain's position rows (x, y) from its 2 x N Jacobian and its rate:
/// `dJ/dq_k[:, j] = -T_{max(j, k)}` with the tail `T_m = (J(1, m), -J(0, m))`, the rates from
/// Jdot alike. With M = 3 (the planar pose task) the angle row, all ones, has zero derivatives.
template <int N, int M>
void planar_chain_jacobian_derivatives(const MatrixMN<2, N>& jacobian,
                                       const MatrixMN<2, N>& jacobian_dot,
                                       TaskModel<N, M>& model) noexcept {
  static_assert(M == 2 || M == 3, "a planar task has the position rows, or them and the angle");
  const int n = joint_count_of<N>(jacobian.cols());
  for (int k = 0; k < n; ++k) {
    auto& d = model.jacobian_derivatives[static_cast<std::size_t>(k)];
    auto& rate = model.jacobian_derivative_rates[static_cast<std::size_t>(k)];
    d.setZero(M, n);
    rate.setZero(M, n);
    for (int j = 0; j < n; ++j) {
      const int m = j > k ? j : k;
      d(0, j) = -jacobian(1, m);
      d(1, j) = jacobian(0, m);
      rate(0, j) = -jacobian_dot(1, m);
      rate(1, j) = jacobian_dot(0, m);
    }
  }
  model.has_jacobian_derivatives = true;
}

}  // namespace nsforce
