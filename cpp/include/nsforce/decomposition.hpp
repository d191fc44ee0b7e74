// nsforce: the task / null-space decomposition of paper sections III-IV (eq. 7, 8, 10).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nsforce/cholesky.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

namespace detail {

/// Inverse of a symmetric 2 x 2 matrix; false when its determinant is not positive and finite.
inline bool invert_symmetric_2x2(const Matrix2& matrix, Matrix2& inverse) noexcept {
  const double det = matrix(0, 0) * matrix(1, 1) - matrix(0, 1) * matrix(1, 0);
  if (!(det > 0.0) || !std::isfinite(det)) return false;
  const double off = 0.5 * (matrix(0, 1) + matrix(1, 0));
  inverse(0, 0) = matrix(1, 1) / det;
  inverse(1, 1) = matrix(0, 0) / det;
  inverse(0, 1) = -off / det;
  inverse(1, 0) = -off / det;
  return true;
}

/// Ratio of the smallest to the largest eigenvalue of a symmetric positive semi-definite 2 x 2
/// matrix (its singular values): 1 for isotropic, 0 at a singularity. Scale-free.
inline double conditioning_2x2(const Matrix2& matrix) noexcept {
  const double half_trace = 0.5 * (matrix(0, 0) + matrix(1, 1));
  const double off = 0.5 * (matrix(0, 1) + matrix(1, 0));
  const double half_gap = 0.5 * (matrix(0, 0) - matrix(1, 1));
  const double radius = std::sqrt(half_gap * half_gap + off * off);
  const double largest = half_trace + radius;
  if (!(largest > 0.0)) return 0.0;
  // smallest = det / largest avoids the cancellation of half_trace - radius.
  const double det = matrix(0, 0) * matrix(1, 1) - off * off;
  return std::max(0.0, det / largest) / largest;
}

/// Regularised inverse of a symmetric positive semi-definite 2 x 2 matrix A with eigenvalues
/// `l_max >= l_min >= 0` and ratio `r = l_min / l_max`. At or above `onset` it is the exact
/// inverse. Below, it is the damped inverse `A (A^2 + mu^2 I)^-1` with the variable damping `mu^2 =
/// (1 - (r / onset)^2) (onset l_max)^2`: continuous at the onset, bounded by `1 / (2 mu)`, and zero
/// along the singular direction at `r = 0`. `damped` tells whether it was active. With onset = 0
/// this is the exact inverse (and fails on a singular matrix).
inline bool regularized_inverse_2x2(const Matrix2& matrix, double onset, Matrix2& inverse,
                                    bool& damped) noexcept {
  damped = false;
  if (!(onset > 0.0)) return invert_symmetric_2x2(matrix, inverse);
  const double a = matrix(0, 0);
  const double c = matrix(1, 1);
  const double b = 0.5 * (matrix(0, 1) + matrix(1, 0));
  const double half_trace = 0.5 * (a + c);
  const double radius = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double largest = half_trace + radius;
  if (!(largest > 0.0) || !std::isfinite(largest)) return false;
  const double smallest = std::max(0.0, (a * c - b * b) / largest);
  const double ratio = smallest / largest;
  if (ratio >= onset) return invert_symmetric_2x2(matrix, inverse);
  damped = true;
  const double relative = ratio / onset;
  const double scale = onset * largest;
  const double damping_sq = (1.0 - relative * relative) * scale * scale;
  // Eigenvector of the largest eigenvalue: (cos t, sin t), t = atan2(2b, a - c) / 2.
  const double angle = 0.5 * std::atan2(2.0 * b, a - c);
  const Vector2 major(std::cos(angle), std::sin(angle));
  const Vector2 minor(-major(1), major(0));
  inverse.noalias() = (largest / (largest * largest + damping_sq)) * major * major.transpose();
  inverse.noalias() += (smallest / (smallest * smallest + damping_sq)) * minor * minor.transpose();
  return inverse.allFinite();
}

}  // namespace detail

/// Decomposition of the motion into task and null space at one state (docs/method.md#equations).
///
/// For the dynamically consistent inverse (paper eq. 8)
/// \f$ M = (J H^{-1} J^T)^{-1},\ \bar J = H^{-1} J^T M,\ \bar N = I - \bar J J,
///     H_n = \bar N^T H \bar N = H - J^T M J,\ H_n^+ = \bar N H^{-1} \bar N^T = \bar N H^{-1} \f$
/// and the exact time derivatives of \f$\bar J\f$ and \f$\bar N\f$ (with \f$\dot H = C + C^T\f$).
/// For the Moore-Penrose inverse `jbar` is \f$J^+ = J^T (J J^T)^{-1}\f$, `nbar` is \f$I - J^+ J\f$,
/// the task inertia is still `M`, and the null-space inertias are \f$N^T H N\f$ and \f$N H^{-1}
/// N^T\f$.
///
/// compute() is exact by default (`regularization_onset = 0`), noexcept and allocation-free: one
/// Cholesky factorisation of H per state. It reports `factorization_failed` when H is not positive
/// definite, J H^-1 J^T is singular, or a result is not finite, and exposes `task_conditioning()`
/// (smallest / largest singular value of `J H^-1 J^T`).
///
/// With `regularization_onset = r > 0` (the controller's choice, never `nsforce.decompose`'s), the
/// inverse of `J H^-1 J^T` (and of `J J^T` for the Moore-Penrose inverse) becomes a damped inverse
/// when the ratio of its eigenvalues falls below `r` (detail::regularized_inverse_2x2), so M stays
/// bounded through singularities. The price: where the damping is active, `Jbar` is no longer the
/// exact dynamically consistent inverse
/// (`J Jbar != I` along the singular direction, `J H^-1 Nbar^T != 0`), and the derivatives are
/// those of the regularised expressions only approximately. `regularized()` says when it was
/// active.
template <int N>
class Decomposition {
 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;

  Decomposition() = default;

  /// Computes every quantity from a workspace filled by PlanarRobot::compute().
  Status compute(const RobotData<N>& data,
                 InverseType inverse = InverseType::dynamically_consistent,
                 double regularization_onset = 0.0) noexcept {
    inverse_ = inverse;
    regularized_ = false;
    const Matrix& mass = data.mass_matrix;
    const Matrix2N<N>& jac = data.jacobian;
    const Matrix2N<N>& jac_dot = data.jacobian_dot;

    if (!mass_factor_.compute(mass)) return fail();
    mass_factor_.inverse(mass_inverse_);
    mass_inverse_jacobian_t_.noalias() = mass_inverse_ * jac.transpose();  // H^-1 J^T
    task_inertia_inverse_.noalias() = jac * mass_inverse_jacobian_t_;      // J H^-1 J^T
    task_conditioning_ = detail::conditioning_2x2(task_inertia_inverse_);
    bool clamped = false;
    if (!detail::regularized_inverse_2x2(task_inertia_inverse_, regularization_onset, task_inertia_,
                                         clamped)) {
      return fail();
    }
    regularized_ = clamped;

    mass_dot_ = data.coriolis_matrix + data.coriolis_matrix.transpose();  // Hdot = C + C^T

    // B = W^-1 J^T, A = J B, Jsharp = B A^-1 and their time derivatives.
    Matrix2 weighted_inverse;  // A^-1
    if (inverse == InverseType::dynamically_consistent) {
      weighted_right_ = mass_inverse_jacobian_t_;
      weighted_inverse = task_inertia_;
      // Bdot = -H^-1 Hdot H^-1 J^T + H^-1 Jdot^T = H^-1 (Jdot^T - Hdot B)
      work_n2_ = jac_dot.transpose();
      work_n2_.noalias() -= mass_dot_ * weighted_right_;
      weighted_right_dot_.noalias() = mass_inverse_ * work_n2_;
    } else {
      weighted_right_ = jac.transpose();
      Matrix2 gram;
      gram.noalias() = jac * jac.transpose();
      if (!detail::regularized_inverse_2x2(gram, regularization_onset, weighted_inverse, clamped)) {
        return fail();
      }
      regularized_ = regularized_ || clamped;
      weighted_right_dot_ = jac_dot.transpose();
    }
    jbar_.noalias() = weighted_right_ * weighted_inverse;
    Matrix2 weighted_gram_dot;  // Adot = Jdot B + J Bdot
    weighted_gram_dot.noalias() = jac_dot * weighted_right_;
    weighted_gram_dot.noalias() += jac * weighted_right_dot_;
    work_n2_ = weighted_right_dot_;
    work_n2_.noalias() -= jbar_ * weighted_gram_dot;
    jbar_dot_.noalias() = work_n2_ * weighted_inverse;

    nbar_.setIdentity(jac.cols(), jac.cols());
    nbar_.noalias() -= jbar_ * jac;
    nbar_dot_.noalias() = -jbar_dot_ * jac;
    nbar_dot_.noalias() -= jbar_ * jac_dot;

    if (inverse == InverseType::dynamically_consistent) {
      // H_n = H - J^T M J ;  H_n^+ = H^-1 - Jbar (H^-1 J^T)^T = Nbar H^-1
      work_n2_.noalias() = jac.transpose() * task_inertia_;
      null_space_inertia_ = mass;
      null_space_inertia_.noalias() -= work_n2_ * jac;
      null_space_inertia_inverse_ = mass_inverse_;
      null_space_inertia_inverse_.noalias() -= jbar_ * mass_inverse_jacobian_t_.transpose();
    } else {
      Matrix product(jac.cols(), jac.cols());
      product.noalias() = mass * nbar_;
      null_space_inertia_.noalias() = nbar_.transpose() * product;
      product.noalias() = mass_inverse_ * nbar_.transpose();
      null_space_inertia_inverse_.noalias() = nbar_ * product;
    }
    if (!all_finite()) return fail();
    valid_ = true;
    return Status::ok;
  }

  /// True after a successful compute().
  bool valid() const noexcept { return valid_; }
  InverseType inverse() const noexcept { return inverse_; }
  /// True when the last compute() used the damped inverse (see regularization_onset).
  bool regularized() const noexcept { return regularized_; }

  /// Generalized inverse of J (N x 2): Jbar (eq. 8) or J+.
  const MatrixN2<N>& jbar() const noexcept { return jbar_; }
  /// Null-space projector I - Jbar J (N x N), idempotent.
  const Matrix& nbar() const noexcept { return nbar_; }
  /// Task-space inertia M = (J H^-1 J^T)^-1 (2 x 2, kg), for both inverses.
  const Matrix2& task_inertia() const noexcept { return task_inertia_; }
  /// J H^-1 J^T (2 x 2, 1/kg).
  const Matrix2& task_inertia_inverse() const noexcept { return task_inertia_inverse_; }
  /// Null-space effective inertia H_n (N x N, rank N - 2).
  const Matrix& null_space_inertia() const noexcept { return null_space_inertia_; }
  /// Reflexive generalized inverse H_n^+ of H_n (N x N); not the Moore-Penrose pinv(H_n).
  const Matrix& null_space_inertia_inverse() const noexcept { return null_space_inertia_inverse_; }
  /// d(Jbar)/dt (N x 2), exact.
  const MatrixN2<N>& jbar_dot() const noexcept { return jbar_dot_; }
  /// d(Nbar)/dt (N x N), exact.
  const Matrix& nbar_dot() const noexcept { return nbar_dot_; }
  /// H^-1 (N x N) and H^-1 J^T (N x 2), from the one Cholesky factor.
  const Matrix& mass_inverse() const noexcept { return mass_inverse_; }
  const MatrixN2<N>& mass_inverse_jacobian_t() const noexcept { return mass_inverse_jacobian_t_; }
  /// Hdot = C + C^T (N x N).
  const Matrix& mass_dot() const noexcept { return mass_dot_; }
  /// The Cholesky factor of H, for solves that must reuse it.
  const Cholesky<N>& mass_factor() const noexcept { return mass_factor_; }
  /// Smallest over largest singular value of J H^-1 J^T (0 at a singularity, 1 when isotropic).
  double task_conditioning() const noexcept { return task_conditioning_; }

 private:
  Status fail() noexcept {
    valid_ = false;
    return Status::factorization_failed;
  }

  /// One finite sum per result: a NaN or an infinity in any entry makes it non-finite (so does an
  /// overflow of the sum, a failure worth reporting too). A fifth of the cost of allFinite().
  bool all_finite() const noexcept {
    const double sum = jbar_.sum() + nbar_.sum() + jbar_dot_.sum() + nbar_dot_.sum() +
                       null_space_inertia_.sum() + null_space_inertia_inverse_.sum() +
                       task_inertia_.sum();
    return std::isfinite(sum);
  }

  Cholesky<N> mass_factor_{};
  Matrix mass_inverse_ = Matrix::Identity(default_joints<N>, default_joints<N>);
  Matrix mass_dot_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  MatrixN2<N> mass_inverse_jacobian_t_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  MatrixN2<N> weighted_right_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  MatrixN2<N> weighted_right_dot_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  MatrixN2<N> work_n2_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  Matrix2 task_inertia_inverse_ = Matrix2::Identity();
  Matrix2 task_inertia_ = Matrix2::Identity();
  MatrixN2<N> jbar_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  MatrixN2<N> jbar_dot_ = MatrixN2<N>::Zero(default_joints<N>, kTaskDim);
  Matrix nbar_ = Matrix::Identity(default_joints<N>, default_joints<N>);
  Matrix nbar_dot_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  Matrix null_space_inertia_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  Matrix null_space_inertia_inverse_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  double task_conditioning_ = 0.0;
  InverseType inverse_ = InverseType::dynamically_consistent;
  bool valid_ = false;
  bool regularized_ = false;
};

}  // namespace nsforce
