// nsforce: the task / null-space decomposition of paper sections III-IV (eq. 7, 8, 10), for an
// N-joint arm and an M-dimensional task.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "nsforce/cholesky.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/symmetric_eigen.hpp"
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

/// The inverse of a symmetric positive semi-definite M x M task matrix A (any M) with the
/// regularisation of regularized_inverse_2x2, measured on the scaled matrix `D A D`, D =
/// diag(`scale`): a task that mixes units (metres and radians) compares its eigenvalues in one
/// unit (docs/method.md#tasks-of-any-dimension). `conditioning` is the ratio of the smallest to
/// the largest eigenvalue of `D A D`. At or above `onset` (or with onset = 0) the result is the
/// exact inverse (a Cholesky solve of A); below, `D V diag(l / (l^2 + mu^2)) V^T D` with `D A D = V
/// diag(l) V^T` and the same variable damping mu. False when A is not positive definite (exact
/// inverse) or a result is not finite. Fixed-size, no allocation (symmetric_eigenvalues(), and
/// symmetric_eigen() where the damping is active).
template <int M>
bool regularized_inverse(const MatrixMM<M>& matrix, const VectorM<M>& scale, double onset,
                         MatrixMM<M>& inverse, bool& damped, double& conditioning) noexcept {
  damped = false;
  conditioning = 0.0;
  MatrixMM<M> scaled = scale.asDiagonal() * matrix * scale.asDiagonal();
  scaled = (0.5 * (scaled + scaled.transpose())).eval();
  if (!scaled.allFinite()) return false;
  // The eigenvalues first (symmetric_eigenvalues(): the cheap way); the eigenvectors only where
  // the damped inverse needs them.
  VectorM<M> values;  // ascending
  if (!symmetric_eigenvalues<M>(scaled, values)) return false;
  const bool regularizing = onset > 0.0;
  const double largest = values(M - 1);
  if (!(largest > 0.0) || !std::isfinite(largest)) return false;
  const double smallest = std::max(0.0, values(0));
  conditioning = smallest / largest;
  if (!regularizing || conditioning >= onset) {
    // Cholesky<M>, not Eigen::LLT: LLT brings its blocked matrix kernels into every source that
    // instantiates it (docs/developing.md#build-time).
    const MatrixMM<M> symmetric = 0.5 * (matrix + matrix.transpose());
    Cholesky<M> factor;
    if (!factor.compute(symmetric)) return false;
    factor.inverse(inverse);
    return inverse.allFinite();
  }
  damped = true;
  // The eigenvectors, and with them the values again (equal to round-off of the norm; the
  // conditioning and the largest value that set the damping stay those above, so that the
  // damping is never negative).
  MatrixMM<M> vectors;
  if (!symmetric_eigen<M>(scaled, values, &vectors)) return false;
  const double relative = conditioning / onset;
  const double damping_scale = onset * largest;
  const double damping_sq = (1.0 - relative * relative) * damping_scale * damping_scale;
  VectorM<M> gains;
  for (int i = 0; i < M; ++i) {
    const double value = std::max(0.0, values(i));
    gains(i) = value / (value * value + damping_sq);
  }
  const MatrixMM<M> scaled_inverse = vectors * gains.asDiagonal() * vectors.transpose();
  inverse = scale.asDiagonal() * scaled_inverse * scale.asDiagonal();
  return inverse.allFinite();
}

}  // namespace detail

/// Decomposition of the motion into task and null space at one state (docs/method.md#equations),
/// for N joints (a compile-time count or kRuntimeJoints) and an M-dimensional task: M = 2 is the
/// planar position task (closed-form 2 x 2 inverses), any other M (the planar pose, 3; spatial
/// position, 3; spatial pose, 6) takes the general path (detail::regularized_inverse, its
/// eigenvalues measured in the units set_task_scale() chooses).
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
/// when the ratio of its eigenvalues falls below `r` (detail::regularized_inverse_2x2 and
/// detail::regularized_inverse), so M stays
/// bounded through singularities. The price: where the damping is active, `Jbar` is no longer the
/// exact dynamically consistent inverse
/// (`J Jbar != I` along the singular direction, `J H^-1 Nbar^T != 0`), and the derivatives are
/// those of the regularised expressions only approximately. `regularized()` says when it was
/// active.
template <int N, int M = kTaskDim>
class Decomposition {
  static_assert(M >= 2 && M <= 6, "Decomposition<N, M>: the task has 2 to 6 dimensions");

 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;
  using TaskVector = VectorM<M>;
  using TaskMatrix = MatrixMM<M>;
  /// M x N (the task Jacobian) and N x M (its generalized inverses).
  using Jacobian = MatrixMN<M, N>;
  using Inverse = MatrixNM<N, M>;
  static constexpr int task_dim = M;

  Decomposition() = default;

  /// The planar position task (M = 2) from a workspace filled by PlanarRobot::compute(): H, Hdot =
  /// C + C^T, J and Jdot. For another M a planar workspace has the wrong Jacobian: use the overload
  /// below (this one reports invalid_input).
  Status compute(const RobotData<N>& data,
                 InverseType inverse = InverseType::dynamically_consistent,
                 double regularization_onset = 0.0) noexcept {
    if constexpr (M == kTaskDim) {
      mass_dot_ = data.coriolis_matrix + data.coriolis_matrix.transpose();  // Hdot = C + C^T
      return compute_with_mass_dot(data.mass_matrix, data.jacobian, data.jacobian_dot, inverse,
                                   regularization_onset);
    } else {
      static_cast<void>(data);
      static_cast<void>(inverse);
      static_cast<void>(regularization_onset);
      valid_ = false;
      return Status::invalid_input;
    }
  }

  /// Every quantity from the model terms of any model (docs/method.md#tasks-of-any-dimension):
  /// the mass matrix H (N x N), its time derivative Hdot (N x N; `C + C^T` for a Christoffel C),
  /// the task Jacobian J (M x N) and its time derivative Jdot (M x N).
  Status compute(const Matrix& mass, const Matrix& mass_dot, const Jacobian& jacobian,
                 const Jacobian& jacobian_dot,
                 InverseType inverse = InverseType::dynamically_consistent,
                 double regularization_onset = 0.0) noexcept {
    mass_dot_ = mass_dot;
    return compute_with_mass_dot(mass, jacobian, jacobian_dot, inverse, regularization_onset);
  }

  /// The unit of the task rows in the conditioning and the regularisation (M entries, positive):
  /// `D = diag(scale)` turns `J H^-1 J^T` into `D J H^-1 J^T D` before its eigenvalues are
  /// compared. Ones (the default) for a task in one unit; a characteristic length (m) on the
  /// angular rows of a pose task. Non-finite or non-positive entries are ignored (ones stay).
  void set_task_scale(const TaskVector& scale) noexcept {
    if (scale.allFinite() && (scale.array() > 0.0).all()) task_scale_ = scale;
    unit_scale_ = (task_scale_.array() == 1.0).all();
  }
  const TaskVector& task_scale() const noexcept { return task_scale_; }

 private:
  /// compute() with mass_dot_ already set (defined out of the class: not inline, so that an extern
  /// template declaration of the class keeps it out of the units that only call it).
  Status compute_with_mass_dot(const Matrix& mass, const Jacobian& jac, const Jacobian& jac_dot,
                               InverseType inverse, double regularization_onset) noexcept;

  /// The (regularised) inverse of a task matrix and its conditioning: the closed forms for the
  /// planar position task in one unit, the general path otherwise.
  bool task_inverse(const TaskMatrix& matrix, double onset, TaskMatrix& inverse, bool& damped,
                    double& conditioning) const noexcept {
    if constexpr (M == kTaskDim) {
      if (unit_scale_) {
        conditioning = detail::conditioning_2x2(matrix);
        return detail::regularized_inverse_2x2(matrix, onset, inverse, damped);
      }
      // (D A D)^-1 = D^-1 A^-1 D^-1: the closed forms on the scaled matrix, scaled back.
      const TaskMatrix scaled = task_scale_.asDiagonal() * matrix * task_scale_.asDiagonal();
      conditioning = detail::conditioning_2x2(scaled);
      TaskMatrix scaled_inverse;
      if (!detail::regularized_inverse_2x2(scaled, onset, scaled_inverse, damped)) return false;
      inverse = task_scale_.asDiagonal() * scaled_inverse * task_scale_.asDiagonal();
      return true;
    } else {
      return detail::regularized_inverse<M>(matrix, task_scale_, onset, inverse, damped,
                                            conditioning);
    }
  }

 public:
  /// True after a successful compute().
  bool valid() const noexcept { return valid_; }
  InverseType inverse() const noexcept { return inverse_; }
  /// True when the last compute() used the damped inverse (see regularization_onset).
  bool regularized() const noexcept { return regularized_; }

  /// Generalized inverse of J (N x M): Jbar (eq. 8) or J+.
  const Inverse& jbar() const noexcept { return jbar_; }
  /// Null-space projector I - Jbar J (N x N), idempotent.
  const Matrix& nbar() const noexcept { return nbar_; }
  /// Task-space inertia M = (J H^-1 J^T)^-1 (M x M; kg for positions, kg m^2 for angles), for
  /// both inverses.
  const TaskMatrix& task_inertia() const noexcept { return task_inertia_; }
  /// J H^-1 J^T (M x M; 1/kg for positions).
  const TaskMatrix& task_inertia_inverse() const noexcept { return task_inertia_inverse_; }
  /// Null-space effective inertia H_n (N x N, rank N - M).
  const Matrix& null_space_inertia() const noexcept { return null_space_inertia_; }
  /// Reflexive generalized inverse H_n^+ of H_n (N x N); not the Moore-Penrose pinv(H_n).
  const Matrix& null_space_inertia_inverse() const noexcept { return null_space_inertia_inverse_; }
  /// d(Jbar)/dt (N x M), exact.
  const Inverse& jbar_dot() const noexcept { return jbar_dot_; }
  /// d(Nbar)/dt (N x N), exact.
  const Matrix& nbar_dot() const noexcept { return nbar_dot_; }
  /// H^-1 (N x N) and H^-1 J^T (N x M), from the one Cholesky factor.
  const Matrix& mass_inverse() const noexcept { return mass_inverse_; }
  const Inverse& mass_inverse_jacobian_t() const noexcept { return mass_inverse_jacobian_t_; }
  /// Hdot (N x N): C + C^T from a planar workspace, or the one given.
  const Matrix& mass_dot() const noexcept { return mass_dot_; }
  /// The Cholesky factor of H, for solves that must reuse it.
  const Cholesky<N>& mass_factor() const noexcept { return mass_factor_; }
  /// Smallest over largest singular value of J H^-1 J^T (0 at a singularity, 1 when isotropic),
  /// of `D J H^-1 J^T D` with the task scale D.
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
  Inverse mass_inverse_jacobian_t_ = Inverse::Zero(default_joints<N>, M);
  Inverse weighted_right_ = Inverse::Zero(default_joints<N>, M);
  Inverse weighted_right_dot_ = Inverse::Zero(default_joints<N>, M);
  Inverse work_n2_ = Inverse::Zero(default_joints<N>, M);
  TaskMatrix task_inertia_inverse_ = TaskMatrix::Identity();
  TaskMatrix task_inertia_ = TaskMatrix::Identity();
  Inverse jbar_ = Inverse::Zero(default_joints<N>, M);
  Inverse jbar_dot_ = Inverse::Zero(default_joints<N>, M);
  Matrix nbar_ = Matrix::Identity(default_joints<N>, default_joints<N>);
  Matrix nbar_dot_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  Matrix null_space_inertia_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  Matrix null_space_inertia_inverse_ = Matrix::Zero(default_joints<N>, default_joints<N>);
  TaskVector task_scale_ = TaskVector::Ones();
  double task_conditioning_ = 0.0;
  InverseType inverse_ = InverseType::dynamically_consistent;
  bool unit_scale_ = true;
  bool valid_ = false;
  bool regularized_ = false;
};

template <int N, int M>
Status Decomposition<N, M>::compute_with_mass_dot(const Matrix& mass, const Jacobian& jac,
                                                  const Jacobian& jac_dot, InverseType inverse,
                                                  double regularization_onset) noexcept {
  inverse_ = inverse;
  regularized_ = false;
  if (mass.rows() != jac.cols() || jac_dot.cols() != jac.cols() || mass_dot_.rows() != jac.cols()) {
    valid_ = false;
    return Status::invalid_input;
  }

  if (!mass_factor_.compute(mass)) return fail();
  mass_factor_.inverse(mass_inverse_);
  mass_inverse_jacobian_t_.noalias() = mass_inverse_ * jac.transpose();  // H^-1 J^T
  task_inertia_inverse_.noalias() = jac * mass_inverse_jacobian_t_;      // J H^-1 J^T
  bool clamped = false;
  if (!task_inverse(task_inertia_inverse_, regularization_onset, task_inertia_, clamped,
                    task_conditioning_)) {
    return fail();
  }
  regularized_ = clamped;

  // B = W^-1 J^T, A = J B, Jsharp = B A^-1 and their time derivatives.
  TaskMatrix weighted_inverse;  // A^-1
  if (inverse == InverseType::dynamically_consistent) {
    weighted_right_ = mass_inverse_jacobian_t_;
    weighted_inverse = task_inertia_;
    // Bdot = -H^-1 Hdot H^-1 J^T + H^-1 Jdot^T = H^-1 (Jdot^T - Hdot B)
    work_n2_ = jac_dot.transpose();
    work_n2_.noalias() -= mass_dot_ * weighted_right_;
    weighted_right_dot_.noalias() = mass_inverse_ * work_n2_;
  } else {
    weighted_right_ = jac.transpose();
    TaskMatrix gram;
    gram.noalias() = jac * jac.transpose();
    double gram_conditioning = 0.0;
    if (!task_inverse(gram, regularization_onset, weighted_inverse, clamped, gram_conditioning)) {
      return fail();
    }
    regularized_ = regularized_ || clamped;
    weighted_right_dot_ = jac_dot.transpose();
  }
  jbar_.noalias() = weighted_right_ * weighted_inverse;
  TaskMatrix weighted_gram_dot;  // Adot = Jdot B + J Bdot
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

}  // namespace nsforce
