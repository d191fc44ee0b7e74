// nsforce: the desired null-space velocity phid of eq. (27) and its rate phidd, shared by the
// controller and the initial-pose search (one function, so both get the same bits).
#pragma once

#include "nsforce/decomposition.hpp"
#include "nsforce/objectives.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// Fills `velocity` with `phid = k_o fade Nbar H^-1 psi` (eq. 27 without its `Jbar xdot` term,
/// which changes no torque: docs/method.md#corrections-to-the-paper, item 8) and, with `with_rate`,
/// `acceleration` with its exact rate along dq,
/// `phidd = k_o fade [ Nbar_dot y - H_n^+ (Hdot y) + H_n^+ psi_dot ]`, `y = H^-1 psi`.
///
/// `data` and `consistent` are a workspace filled at the state (PlanarRobot::compute() or a
/// TaskModel, and the dynamically consistent Decomposition::compute()); psi comes from the
/// secondary_task_terms() of that workspace's kind; `terms` receives psi and its rate;
/// `gram_onset` is the regularisation onset of `J J^T` in the manipulability gradient (0: exact).
/// Both outputs are zero when the secondary task is inactive or psi does not exist (w = 0); without
/// `with_rate`, `acceleration` is left as it was. True when `terms` were computed at this state
/// (the controller then reuses their manipulability). noexcept, no allocation.
template <int N, int M, typename Data>
bool null_space_reference(const Data& data, const Decomposition<N, M>& consistent,
                          const SecondaryTaskOf<M>& secondary, double fade, bool with_rate,
                          double gram_onset, SecondaryTaskTerms<N>& terms, VectorN<N>& velocity,
                          VectorN<N>& acceleration) noexcept {
  if (!secondary.active() ||
      !secondary_task_terms(data, secondary.force, secondary, with_rate, terms, gram_onset)) {
    velocity.setZero(data.joints());
    acceleration.setZero(data.joints());
    return false;
  }
  const MatrixNN<N>& projected_inverse = consistent.null_space_inertia_inverse();  // Nbar H^-1
  const double k_o = secondary.step * fade;
  velocity.noalias() = k_o * (projected_inverse * terms.gradient);
  if (!with_rate) return true;
  const VectorN<N> weighted = consistent.mass_inverse() * terms.gradient;  // y = H^-1 psi
  VectorN<N> rate = terms.gradient_rate;
  rate.noalias() -= consistent.mass_dot() * weighted;
  VectorN<N> rate_term;
  rate_term.noalias() = consistent.nbar_dot() * weighted;
  rate_term.noalias() += projected_inverse * rate;
  acceleration = k_o * rate_term;
  return true;
}

/// phid(q) = k_o Nbar H^-1 psi(q) at rest (dq = 0), from the exact dynamically consistent
/// decomposition (never regularised, so k_o is not faded); zero where the decomposition does not
/// exist. `data`, `consistent` and `terms` are the workspace it fills. noexcept, no allocation.
template <int N>
VectorN<N> desired_null_space_velocity(const PlanarRobot<N>& robot, const SecondaryTask& secondary,
                                       const VectorN<N>& q, RobotData<N>& data,
                                       Decomposition<N>& consistent,
                                       SecondaryTaskTerms<N>& terms) noexcept {
  const int n = robot.joint_count();
  robot.compute(q, VectorN<N>::Zero(n), data);
  if (consistent.compute(data) != Status::ok) return VectorN<N>::Zero(n);
  VectorN<N> velocity = VectorN<N>::Zero(n);
  VectorN<N> unused = VectorN<N>::Zero(n);
  null_space_reference(data, consistent, secondary, 1.0, false, 0.0, terms, velocity, unused);
  return velocity;
}

/// A workspace for desired_null_space_velocity() without a controller (the initial-pose search),
/// sized for a `joints`-joint arm.
template <int N>
struct NullSpaceReference {
  NullSpaceReference() : NullSpaceReference(default_joints<N>) {}
  explicit NullSpaceReference(int joints) : data(joints) {}

  RobotData<N> data;
  Decomposition<N> consistent{};
  SecondaryTaskTerms<N> terms{};

  /// phid(q) of `secondary` for `robot` (see desired_null_space_velocity()).
  VectorN<N> velocity(const PlanarRobot<N>& robot, const SecondaryTask& secondary,
                      const VectorN<N>& q) noexcept {
    return desired_null_space_velocity(robot, secondary, q, data, consistent, terms);
  }
};

}  // namespace nsforce
