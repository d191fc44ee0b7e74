// nsforce benchmarks: the paper's control law written straight from its equations
// (docs/method.md#equations), in generic fixed-size Eigen, from model quantities computed by anyone
// (here: Pinocchio).
//
// Nothing of nsforce is used: no closed forms of the planar arm, no O(N) contractions of the chain,
// only the equations on dense matrices and tensors, as a user of a general rigid-body library would
// write them. The law is written for a task of M rows (task_law<N, M>): M = 2 for the planar arm's
// TCP position (full_law<N>), M = 6 for a spatial arm's pose (rows (v; omega), the error
// (p_d - p; log(R_d R^T)) given by the caller). The basic operational-space step is shared by both
// sides of its comparison.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <cmath>

#include "bench_common.hpp"

namespace nsforce_bench {

/// Model quantities at (q, dq) for an arm with N joints and a task of M rows: M = 2, the TCP's
/// (x, y) (tcp_position a 2-vector), or M = 6, the TCP's pose (rows (v; omega); tcp_position a
/// 3-vector and tcp_rotation).
template <int N, int M = 2>
struct ModelQuantities {
  using TaskJacobian = Eigen::Matrix<double, M, N>;
  using Position = Eigen::Matrix<double, (M == 2 ? 2 : 3), 1>;
  Eigen::Matrix<double, N, N> mass_matrix = Eigen::Matrix<double, N, N>::Identity();  ///< H
  Eigen::Matrix<double, N, N> coriolis_matrix = Eigen::Matrix<double, N, N>::Zero();  ///< C
  Eigen::Matrix<double, N, 1> gravity_torque = Eigen::Matrix<double, N, 1>::Zero();   ///< g
  TaskJacobian jacobian = TaskJacobian::Zero();                                       ///< J
  TaskJacobian jacobian_dot = TaskJacobian::Zero();                                   ///< Jdot
  Position tcp_position = Position::Zero();                                           ///< x
  Eigen::Matrix3d tcp_rotation = Eigen::Matrix3d::Identity();  ///< (M = 6) TCP axes in the world
  std::array<TaskJacobian, N> jacobian_derivatives{};          ///< dJ/dq_k
  std::array<TaskJacobian, N> jacobian_derivative_rates{};     ///< d/dt dJ/dq_k
};

template <int N>
struct FullLawResult {
  Eigen::Matrix<double, N, 1> torque = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> null_space_velocity = Eigen::Matrix<double, N, 1>::Zero();  ///< phid
  Eigen::Matrix<double, N, 1> null_space_acceleration =
      Eigen::Matrix<double, N, 1>::Zero();  ///< phidd
};

/// The full law of eq. (11), (16), (17) with the secondary task of eq. (25)-(28):
/// \code
///   M = (J H^-1 J^T)^-1, Jbar = H^-1 J^T M, Nbar = I - Jbar J, Hdot = C + C^T
///   Bdot = H^-1 (Jdot^T - Hdot H^-1 J^T), Adot = Jdot H^-1 J^T + J Bdot
///   Jbar_dot = (Bdot - Jbar Adot) M, Nbar_dot = -(Jbar_dot J + Jbar Jdot)
///   psi = -w_tau grad p + w_man grad w,  p = |J^T F|^2,  w = sqrt(det D J J^T D)
///   phid = k_o Nbar H^-1 psi,  phidd = k_o (Nbar_dot y + Nbar H^-1 (psi_dot - Hdot y)), y = H^-1
///   psi xdd_c = xdd_d + Kv (xd_d - J dq) + Kp (x_d - x) + Kf (F_d - F_E) en = Nbar (phid - dq),
///   phi = Nbar phidd + Nbar_dot phid + kn en + H^-1 C en tau = J^T (M (xdd_c - Jdot dq) + F_E) +
///   Nbar^T H (phi + Jbar_dot J dq) + C dq + g
/// \endcode
/// (exact inverses: the benchmark states stay away from singularities). False if H or J H^-1 J^T
/// cannot be inverted or J J^T is singular.
///
/// task_law<N, M> is that law for a task of M rows: J, Jdot, dJ/dq_k are M x N, the gains M x M,
/// the forces M-vectors, and `error` is the task's position error (x_d - x in full_law; for a pose
/// (p_d - p; log(R_d R^T)), rows (v; omega) as J's). `Input` has M-vectors velocity, acceleration,
/// force, measured_force; `Settings` has M x M kp, kv, kf, the M-vector secondary_force and kn,
/// torque_weight, manipulability_weight, step (LawInput and LawSettings for M = 2). The task
/// inertia M of the equations is `Lambda` in the code (M there is the row count).
///
/// `task_scale` is the diagonal of D, the unit of the task's rows in the manipulability of mixed
/// units (docs/spatial.md#mixed-units; D = diag(1, 1, 1, L, L, L) for the pose, L the
/// characteristic length; ones by default): w = sqrt(det(D J J^T D)) = det(D) sqrt(det(J J^T)), so
/// grad w = w tr(J+ dJ/dq_k) with J+ = J^T (J J^T)^-1 unscaled. D changes nothing else.
template <int N, int M, typename Input, typename Settings>
bool task_law(const ModelQuantities<N, M>& m, const Eigen::Matrix<double, M, 1>& error,
              const Eigen::Matrix<double, N, 1>& dq, const Input& in, const Settings& s,
              FullLawResult<N>& out,
              const Eigen::Matrix<double, M, 1>& task_scale = Eigen::Matrix<double, M, 1>::Ones()) {
  using Vector = Eigen::Matrix<double, N, 1>;
  using Matrix = Eigen::Matrix<double, N, N>;
  using MatrixNM = Eigen::Matrix<double, N, M>;
  using MatrixMN = Eigen::Matrix<double, M, N>;
  using MatrixM = Eigen::Matrix<double, M, M>;
  using VectorM = Eigen::Matrix<double, M, 1>;
  const Matrix& H = m.mass_matrix;
  const Matrix& C = m.coriolis_matrix;
  const MatrixMN& J = m.jacobian;
  const MatrixMN& Jdot = m.jacobian_dot;

  // Decomposition.
  const Eigen::LLT<Matrix> llt(H);
  if (llt.info() != Eigen::Success) return false;
  const Matrix Hinv = llt.solve(Matrix::Identity());
  const MatrixNM HinvJt = Hinv * J.transpose();
  const MatrixM lambda_inverse = J * HinvJt;
  if (!(lambda_inverse.determinant() > 0.0)) return false;
  const MatrixM Lambda = lambda_inverse.inverse();
  const MatrixNM Jbar = HinvJt * Lambda;
  const Matrix Nbar = Matrix::Identity() - Jbar * J;
  const Matrix Hdot = C + C.transpose();
  const MatrixNM Bdot = Hinv * (Jdot.transpose() - Hdot * HinvJt);
  const MatrixM Adot = Jdot * HinvJt + J * Bdot;
  const MatrixNM Jbar_dot = (Bdot - Jbar * Adot) * Lambda;
  const Matrix Nbar_dot = -(Jbar_dot * J + Jbar * Jdot);

  // Secondary task and its rate (full tensors dJ/dq_k and d/dt dJ/dq_k).
  const VectorM& F = s.secondary_force;
  const Vector tau_F = J.transpose() * F;
  const Vector tau_F_dot = Jdot.transpose() * F;
  const MatrixM A = J * J.transpose();
  const MatrixM scaled_A = task_scale.asDiagonal() * A * task_scale.asDiagonal();  // D A D
  const double det_A = scaled_A.determinant();
  if (!(det_A > 0.0)) return false;
  const double w = std::sqrt(det_A);
  const MatrixM A_inverse = A.inverse();
  const MatrixNM Jplus = J.transpose() * A_inverse;
  const double w_dot = w * (Jplus * Jdot).trace();
  const MatrixM A_dot = Jdot * J.transpose() + J * Jdot.transpose();
  const MatrixNM Jplus_dot = (Jdot.transpose() - Jplus * A_dot) * A_inverse;
  Vector psi;
  Vector psi_dot;
  for (int k = 0; k < N; ++k) {
    const MatrixMN& dJ = m.jacobian_derivatives[static_cast<std::size_t>(k)];
    const MatrixMN& dJ_rate = m.jacobian_derivative_rates[static_cast<std::size_t>(k)];
    const double grad_p = 2.0 * F.dot(dJ * tau_F);
    const double grad_p_rate = 2.0 * (F.dot(dJ_rate * tau_F) + F.dot(dJ * tau_F_dot));
    const double trace = (Jplus * dJ).trace();
    const double grad_w = w * trace;
    const double grad_w_rate =
        w_dot * trace + w * ((Jplus_dot * dJ).trace() + (Jplus * dJ_rate).trace());
    psi(k) = -s.torque_weight * grad_p + s.manipulability_weight * grad_w;
    psi_dot(k) = -s.torque_weight * grad_p_rate + s.manipulability_weight * grad_w_rate;
  }
  const Vector y = Hinv * psi;
  out.null_space_velocity = s.step * (Nbar * y);
  out.null_space_acceleration = s.step * (Nbar_dot * y + Nbar * (Hinv * (psi_dot - Hdot * y)));

  // Task space and null space.
  const VectorM velocity = J * dq;
  const VectorM xdd_c = in.acceleration + s.kv * (in.velocity - velocity) + s.kp * error +
                        s.kf * (in.force - in.measured_force);
  const Vector& phid = out.null_space_velocity;
  const Vector en = Nbar * (phid - dq);
  const Vector phi =
      Nbar * out.null_space_acceleration + Nbar_dot * phid + s.kn * en + Hinv * (C * en);
  out.torque = J.transpose() * (Lambda * (xdd_c - Jdot * dq) + in.measured_force) +
               Nbar.transpose() * (H * (phi + Jbar_dot * velocity)) + C * dq + m.gravity_torque;
  return true;
}

/// The planar arm's law: task_law with M = 2 and the error x_d - x.
template <int N>
bool full_law(const ModelQuantities<N>& m, const Eigen::Matrix<double, N, 1>& dq,
              const LawInput& in, const LawSettings& s, FullLawResult<N>& out) {
  const Vec2 error = in.position - m.tcp_position;
  return task_law<N, 2>(m, error, dq, in, s, out);
}

/// A basic operational-space step (the usual OSC with joint damping in the null space):
/// \code
///   tau = J^T (M (xdd_c - Jdot dq) + F_E) + b + Nbar^T (-d dq),  b = C dq + g,
///   M = (J H^-1 J^T)^-1, Nbar^T = I - J^T Jbar^T, xdd_c as in the full law.
/// \endcode
/// Both sides of the comparison use this function; only H, b, J, Jdot and x come from each.
template <int N>
Eigen::Matrix<double, N, 1> basic_osc_step(const Eigen::Matrix<double, N, N>& H,
                                           const Eigen::Matrix<double, N, 1>& b,
                                           const Eigen::Matrix<double, 2, N>& J,
                                           const Eigen::Matrix<double, 2, N>& Jdot, const Vec2& x,
                                           const Eigen::Matrix<double, N, 1>& dq,
                                           const LawInput& in, const LawSettings& s) {
  using Vector = Eigen::Matrix<double, N, 1>;
  using MatrixN2 = Eigen::Matrix<double, N, 2>;
  const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(H);
  const MatrixN2 HinvJt = llt.solve(J.transpose());
  const Mat2 M = (J * HinvJt).inverse();
  const MatrixN2 Jbar = HinvJt * M;
  const Vec2 xdd_c = in.acceleration + s.kv * (in.velocity - J * dq) + s.kp * (in.position - x) +
                     s.kf * (in.force - in.measured_force);
  const Vector tau0 = -s.osc_damping * dq;
  return J.transpose() * (M * (xdd_c - Jdot * dq) + in.measured_force - Jbar.transpose() * tau0) +
         b + tau0;
}

}  // namespace nsforce_bench
