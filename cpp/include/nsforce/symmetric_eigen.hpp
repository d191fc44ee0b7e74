// nsforce: the eigenvalues (and eigenvectors) of a small symmetric matrix, by cyclic Jacobi
// rotations (Eigen's JacobiRotation): fixed-size, noexcept, allocation-free.
//
// Why not Eigen::SelfAdjointEigenSolver: for the task and gain matrices here (M = 3 to 6) it
// gives the same values, but instantiating it costs about 11 s of compile time in every
// translation unit that uses it (its Householder tridiagonalisation brings the blocked,
// dynamic-size kernels along), the largest single item of the install time
// (docs/developing.md#build-time). The rotations cost well under a second and need nothing beyond
// Eigen/Jacobi.
#pragma once

#include <Eigen/Core>
#include <Eigen/Jacobi>
#include <cmath>
#include <limits>
#include <utility>

#include "nsforce/types.hpp"

namespace nsforce {

/// The eigenvalues of the symmetric M x M `matrix` (its lower triangle is mirrored), ascending, in
/// `values`; with `vectors` not null also the orthonormal eigenvectors (column i belongs to
/// values(i)). Cyclic Jacobi: sweeps of plane rotations that zero each off-diagonal entry in turn
/// until the off-diagonal part is below round-off of the matrix's norm (quadratic convergence;
/// at most `kMaxSweeps`). The eigenvalues are accurate to round-off of the norm, like those of a
/// Householder QR solver. False (values and vectors undefined) when an entry is not finite or the
/// sweeps did not converge.
template <int M>
bool symmetric_eigen(const MatrixMM<M>& matrix, VectorM<M>& values,
                     MatrixMM<M>* vectors = nullptr) noexcept {
  constexpr int kMaxSweeps = 50;
  MatrixMM<M> a = matrix.template selfadjointView<Eigen::Lower>();
  if (!a.allFinite()) return false;
  if (vectors != nullptr) vectors->setIdentity();
  const double tolerance = std::numeric_limits<double>::epsilon() * a.norm();
  bool converged = false;
  for (int sweep = 0; sweep < kMaxSweeps && !converged; ++sweep) {
    converged = true;
    for (int p = 0; p < M - 1; ++p) {
      for (int q = p + 1; q < M; ++q) {
        if (std::abs(a(q, p)) <= 0.5 * tolerance / M) continue;
        converged = false;
        Eigen::JacobiRotation<double> rotation;
        if (!rotation.makeJacobi(a, p, q)) continue;
        a.applyOnTheLeft(p, q, rotation.adjoint());
        a.applyOnTheRight(p, q, rotation);
        a(q, p) = 0.0;
        a(p, q) = 0.0;
        if (vectors != nullptr) vectors->applyOnTheRight(p, q, rotation);
      }
    }
  }
  if (!converged) return false;
  values = a.diagonal();
  // Ascending, with the eigenvectors along (selection sort: M <= 6).
  for (int i = 0; i < M - 1; ++i) {
    int smallest = i;
    for (int j = i + 1; j < M; ++j) {
      if (values(j) < values(smallest)) smallest = j;
    }
    if (smallest != i) {
      std::swap(values(i), values(smallest));
      if (vectors != nullptr) vectors->col(i).swap(vectors->col(smallest));
    }
  }
  return values.allFinite();
}

}  // namespace nsforce
