// nsforce: the eigenvalues (and eigenvectors) of a small symmetric matrix: the eigenvalues alone by
// Householder tridiagonalisation and implicit QR steps, the eigenvectors with them by cyclic Jacobi
// rotations (Eigen's JacobiRotation); fixed-size, noexcept, allocation-free.
//
// Why not Eigen::SelfAdjointEigenSolver: for the task and gain matrices here (M = 3 to 6) it
// gives the same values, but instantiating it costs about 11 s of compile time in every
// translation unit that uses it (its Householder tridiagonalisation brings the blocked,
// dynamic-size kernels along), the largest single item of the install time
// (docs/developing.md#build-time). These loops cost well under a second and need nothing beyond
// Eigen/Jacobi.
#pragma once

#include <Eigen/Core>
#include <Eigen/Jacobi>
#include <algorithm>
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

/// The eigenvalues of the symmetric M x M `matrix` (its lower triangle is mirrored), ascending, in
/// `values`: what the controller's conditioning needs every step, at less than half the cost of
/// symmetric_eigen() (the Panda's 6 x 6 task matrix: about 6,000 instructions against 14,000).
/// Householder reflections reduce the matrix to a tridiagonal one (the same eigenvalues), then
/// implicit symmetric QR steps with the Wilkinson shift (each a chase of plane rotations down the
/// diagonal) converge on its eigenvalues from the bottom up, splitting the matrix wherever an
/// off-diagonal entry falls below round-off of its neighbours. Backward stable: the eigenvalues
/// are accurate to round-off of the matrix's norm, like symmetric_eigen()'s, but not bit for bit
/// the same. False (values undefined) when an entry is not finite or the steps did not converge.
template <int M>
bool symmetric_eigenvalues(const MatrixMM<M>& matrix, VectorM<M>& values) noexcept {
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  MatrixMM<M> a = matrix.template selfadjointView<Eigen::Lower>();
  if (!a.allFinite()) return false;
  // Scaled by a power of two (exact) to entries of at most 1 in magnitude, so that the plane
  // rotations below can take sqrt(x^2 + z^2) where std::hypot would cost a third of the time.
  const double largest_entry = a.template lpNorm<Eigen::Infinity>();
  if (largest_entry == 0.0) {
    values.setZero();
    return true;
  }
  int exponent = std::ilogb(largest_entry) + 1;  // -1073 (subnormal) .. 1024
  double unscale = 1.0;
  if (exponent < -1000) {  // 2^-exponent itself would overflow: two steps
    a *= 0x1p+600;
    unscale = 0x1p-600;
    exponent += 600;
  }
  a *= std::ldexp(1.0, -exponent);
  // Householder: column k below the subdiagonal to zero by P = I - beta v v^T on rows and columns
  // k + 1 ..; only the lower triangle of the trailing block is kept up to date.
  VectorM<M> diagonal;
  VectorM<M> off_diagonal = VectorM<M>::Zero();  // off_diagonal(k): entry (k + 1, k); last unused
  for (int k = 0; k < M - 2; ++k) {
    const int size = M - k - 1;
    VectorM<M> v = VectorM<M>::Zero();  // the column below the diagonal, then the reflector
    double tail_norm_sq = 0.0;
    for (int i = 0; i < size; ++i) {
      v(i) = a(k + 1 + i, k);
      if (i > 0) tail_norm_sq += v(i) * v(i);
    }
    const double head = v(0);
    if (tail_norm_sq == 0.0) {
      off_diagonal(k) = head;
      continue;
    }
    const double norm = std::sqrt(head * head + tail_norm_sq);
    const double alpha = head > 0.0 ? -norm : norm;  // the reflected column is (alpha, 0, ..)
    v(0) -= alpha;
    const double beta = 2.0 / (v(0) * v(0) + tail_norm_sq);
    // P A P = A - v w^T - w v^T with p = beta A v, w = p - (beta / 2) (v^T p) v, on the trailing
    // block (rows and columns k + 1 ..), its lower triangle read and written (plain loops: no
    // dynamic-size product kernels).
    const int first = k + 1;
    VectorM<M> w = VectorM<M>::Zero();
    for (int i = 0; i < size; ++i) {
      double sum = 0.0;
      for (int j = 0; j < size; ++j) {
        sum += (i >= j ? a(first + i, first + j) : a(first + j, first + i)) * v(j);
      }
      w(i) = beta * sum;
    }
    double v_dot_p = 0.0;
    for (int i = 0; i < size; ++i) v_dot_p += v(i) * w(i);
    for (int i = 0; i < size; ++i) w(i) -= 0.5 * beta * v_dot_p * v(i);
    for (int j = 0; j < size; ++j) {
      for (int i = j; i < size; ++i) a(first + i, first + j) -= v(i) * w(j) + w(i) * v(j);
    }
    off_diagonal(k) = alpha;
  }
  if (M >= 2) off_diagonal(M - 2) = a(M - 1, M - 2);
  diagonal = a.diagonal();
  const double floor = kEpsilon * kEpsilon;  // of the scaled matrix's largest entry, 1 / 2 .. 1
  const auto negligible = [&](int i) {
    const double e = std::abs(off_diagonal(i));
    return e <= kEpsilon * (std::abs(diagonal(i)) + std::abs(diagonal(i + 1))) || e <= floor;
  };
  // QR steps on the unreduced block [start, end] at the bottom until it splits off its last row.
  int steps_left = 30 * M;
  int end = M - 1;
  while (end > 0) {
    if (negligible(end - 1)) {
      off_diagonal(end - 1) = 0.0;
      --end;
      continue;
    }
    if (steps_left-- == 0) return false;
    int start = end - 1;
    while (start > 0 && !negligible(start - 1)) --start;
    // Wilkinson shift: the eigenvalue of the trailing 2 x 2 block nearer its last diagonal entry.
    const double half_gap = 0.5 * (diagonal(end - 1) - diagonal(end));
    const double coupling = off_diagonal(end - 1);
    const double radius = std::sqrt(half_gap * half_gap + coupling * coupling);
    const double shift =
        diagonal(end) - coupling * coupling / (half_gap + (half_gap >= 0.0 ? radius : -radius));
    // The first rotation carries the shift; each next one chases the bulge it made one row down.
    double x = diagonal(start) - shift;
    double z = off_diagonal(start);
    for (int k = start; k < end; ++k) {
      const double r = std::sqrt(x * x + z * z);
      if (r == 0.0) break;
      const double c = x / r;
      const double s = z / r;
      if (k > start) off_diagonal(k - 1) = r;
      const double dk = diagonal(k);
      const double ek = off_diagonal(k);
      const double dk1 = diagonal(k + 1);
      diagonal(k) = c * c * dk + 2.0 * c * s * ek + s * s * dk1;
      diagonal(k + 1) = s * s * dk - 2.0 * c * s * ek + c * c * dk1;
      off_diagonal(k) = c * s * (dk1 - dk) + (c * c - s * s) * ek;
      if (k + 1 < end) {
        z = s * off_diagonal(k + 1);
        off_diagonal(k + 1) *= c;
      }
      x = off_diagonal(k);
    }
  }
  // (2^exponent in two factors: 2^1024 itself is not a double.)
  values = (diagonal * std::ldexp(1.0, exponent - 1)) * (2.0 * unscale);
  std::sort(values.data(), values.data() + M);
  return values.allFinite();
}

}  // namespace nsforce
