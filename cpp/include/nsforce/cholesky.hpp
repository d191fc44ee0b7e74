// nsforce: Cholesky factorisation of the small, fixed-size mass matrix.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "nsforce/types.hpp"

namespace nsforce {

/// `H = L D L^T` (L unit lower triangular, D diagonal: the square-root-free Cholesky
/// factorisation) of a symmetric positive definite N x N matrix (only its lower triangle is read),
/// with loops whose bounds are compile-time constants for a fixed N, so the compiler unrolls them
/// completely (for kRuntimeJoints the size is the matrix's).
///
/// Why not Eigen::LLT: for N = 3..7 its generic (blocked, runtime-sized inner loops) code costs
/// four times the instructions of this one (measured with callgrind on the RK4 plant step, which
/// factorises H four times), and it reports success on a matrix holding NaN. Why no square root:
/// each column's pivot waits for the previous column, so the factorisation is a chain of
/// dependent divisions, and a square root per column would lengthen it by as much again. Here
/// `compute` fails unless every pivot is positive and finite; a NaN or infinity anywhere in the
/// lower triangle reaches a later pivot, so it fails too. noexcept and allocation-free.
template <int N>
class Cholesky {
 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;

  /// Factorises `matrix`; false (and invalid until the next success) when it is not positive
  /// definite or not finite.
  bool compute(const Matrix& matrix) noexcept {
    valid_ = false;
    const int n = joint_count_of<N>(matrix.rows());
    if constexpr (N == kRuntimeJoints) {
      if (lower_.rows() != n) {  // a new size (no allocation: the storage is bounded)
        lower_.setIdentity(n, n);
        diagonal_.setOnes(n);
        inverse_diagonal_.setOnes(n);
      }
    }
    Matrix scaled;  // L D below the diagonal (entries are written before they are read)
    if constexpr (N == kRuntimeJoints) scaled.resize(n, n);
    for (int j = 0; j < n; ++j) {
      double pivot = matrix(j, j);
      for (int k = 0; k < j; ++k) pivot -= lower_(j, k) * scaled(j, k);
      if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
      diagonal_(j) = pivot;
      inverse_diagonal_(j) = 1.0 / pivot;
      for (int i = j + 1; i < n; ++i) {
        double entry = matrix(i, j);
        for (int k = 0; k < j; ++k) entry -= lower_(i, k) * scaled(j, k);
        scaled(i, j) = entry;  // L_ij d_j
        lower_(i, j) = entry * inverse_diagonal_(j);
      }
    }
    valid_ = true;
    return true;
  }

  bool valid() const noexcept { return valid_; }

  /// The unit lower triangular factor L (its diagonal and strict upper triangle are not used).
  const Matrix& lower() const noexcept { return lower_; }
  /// The diagonal D (the pivots, all positive after a successful compute).
  const Vector& diagonal() const noexcept { return diagonal_; }

  /// b <- H^-1 b.
  void solve_in_place(Vector& b) const noexcept {
    const int n = joint_count_of<N>(b.size());
    for (int i = 0; i < n; ++i) {  // L y = b
      double value = b(i);
      for (int k = 0; k < i; ++k) value -= lower_(i, k) * b(k);
      b(i) = value;
    }
    for (int i = n - 1; i >= 0; --i) {  // L^T x = D^-1 y
      double value = b(i) * inverse_diagonal_(i);
      for (int k = i + 1; k < n; ++k) value -= lower_(k, i) * b(k);
      b(i) = value;
    }
  }

  /// H^-1, symmetric: (L^-1)^T D^-1 L^-1.
  void inverse(Matrix& out) const noexcept {
    const int n = joint_count_of<N>(lower_.rows());
    out.resize(n, n);
    Matrix lower_inverse = Matrix::Identity(n, n);  // unit lower triangular
    for (int j = 0; j < n; ++j) {
      for (int i = j + 1; i < n; ++i) {
        double value = -lower_(i, j);
        for (int k = j + 1; k < i; ++k) value -= lower_(i, k) * lower_inverse(k, j);
        lower_inverse(i, j) = value;
      }
    }
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        double value = 0.0;
        for (int k = i; k < n; ++k) {
          value += lower_inverse(k, i) * inverse_diagonal_(k) * lower_inverse(k, j);
        }
        out(i, j) = value;
        out(j, i) = value;
      }
    }
  }

 private:
  Matrix lower_ = Matrix::Identity(default_joints<N>, default_joints<N>);
  Vector diagonal_ = Vector::Ones(default_joints<N>);
  Vector inverse_diagonal_ = Vector::Ones(default_joints<N>);
  bool valid_ = false;
};

}  // namespace nsforce
