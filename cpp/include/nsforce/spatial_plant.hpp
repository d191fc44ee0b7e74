// nsforce: the simulated spatial arm: the rigid-body dynamics of a SpatialRobot with the contacts
// of a SpatialEnvironment, classic RK4 at a fixed step (docs/method.md#the-spatial-plant).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

#include "nsforce/cholesky.hpp"
#include "nsforce/spatial_environment.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/spatial_robot_data.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// `H(q) qdd + C(q, dq) dq + g(q) = tau + tau_E(q, dq)`, integrated by classic fourth-order
/// Runge-Kutta at a fixed step `dt` (s) with `tau` held over the step and the contacts evaluated in
/// every stage: Plant<N> for a SpatialRobot<N> and a SpatialEnvironment. SpatialRobot has no joint
/// damping, armature or friction (from_mujoco refuses a model with them), so the equation has none
/// either. The plant owns copies of its robot and environment (the controller may use another
/// model). acceleration(), step() and contacts() are noexcept and allocation-free and reuse one
/// workspace.
template <int N>
class SpatialPlant {
 public:
  using Vector = VectorN<N>;
  using Robot = SpatialRobot<N>;
  using Forces = SpatialContactForces<N>;

  /// Copies the robot and the environment. Throws std::invalid_argument naming the field: `dt`
  /// (positive and finite), `link_radii` (one entry per joint of the robot when the environment has
  /// poles).
  SpatialPlant(const SpatialRobot<N>& robot, const SpatialEnvironment& environment, double dt);

  const SpatialRobot<N>& robot() const noexcept { return robot_; }
  const SpatialEnvironment& environment() const noexcept { return environment_; }
  double dt() const noexcept { return dt_; }

  /// qdd = H^-1 (tau - C dq - g + tau_E) at (q, dq) (rad/s^2). False, qdd NaN, if H cannot be
  /// factorised (a non-finite state) or the result is not finite; false, qdd NaN of the robot's
  /// joint count, when a kRuntimeJoints vector does not have that count.
  bool acceleration(const Vector& q, const Vector& dq, const Vector& tau, Vector& qdd) noexcept {
    if (!fits(q) || !fits(dq) || !fits(tau)) {
      qdd.setConstant(robot_.joint_count(), std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    robot_.compute_forward_terms(q, dq, data_);  // H, C dq, g, J: not Jdot, not C itself
    return acceleration_from(tau, qdd);
  }

  /// qdd of the arm with `added_inertia` (a drive's reflected motor inertia) added to H(q):
  /// `(H + added_inertia) qdd = tau - C dq - g + tau_E` (the drive layer, drive_plant.hpp).
  bool acceleration(const Vector& q, const Vector& dq, const Vector& tau,
                    const MatrixNN<N>& added_inertia, Vector& qdd) noexcept {
    if (!fits(q) || !fits(dq) || !fits(tau)) {
      qdd.setConstant(robot_.joint_count(), std::numeric_limits<double>::quiet_NaN());
      return false;
    }
    robot_.compute_forward_terms(q, dq, data_);
    data_.mass_matrix += added_inertia;
    return acceleration_from(tau, qdd);
  }

  /// `g(q) - tau_E(q, 0)`: the joint torque that holds the arm at rest at q (N m).
  const Vector& holding_torque(const Vector& q) noexcept {
    robot_.compute_forward_terms(q, Vector::Zero(robot_.joint_count()), data_);
    environment_.evaluate(robot_, data_, forces_);
    holding_ = data_.gravity_torque - forces_.joint_torque;
    return holding_;
  }

  /// One RK4 step in place. Returns Status::ok; Status::invalid_input (nothing done) when a
  /// kRuntimeJoints vector does not have the robot's joint count or an entry of q, dq or tau is
  /// not finite; or Status::factorization_failed (state left as the non-finite result, for the
  /// caller to detect divergence) when a stage fails.
  Status step(Vector& q, Vector& dq, const Vector& tau) noexcept;

  /// The contact forces at (q, dq): `tcp_wrench` is what a force/torque sensor at the TCP reads,
  /// `pole_forces` each pole's force on the robot. The kinematics only (no dynamics terms). A
  /// kRuntimeJoints vector of another size gives zero forces with `size_mismatch` set. The forces
  /// are the plant's own: the next acceleration(), step() or contacts() overwrites them.
  const Forces& contacts(const Vector& q, const Vector& dq) noexcept {
    if (!fits(q) || !fits(dq)) {
      environment_.evaluate(robot_, SpatialRobotData<N>{}, forces_);  // zeros, size_mismatch
      return forces_;
    }
    robot_.forward_kinematics(q, data_);
    robot_.forward_velocities(dq, data_);
    robot_.fill_jacobian(data_);
    environment_.evaluate(robot_, data_, forces_);
    return forces_;
  }

  /// The arm's mechanical energy `kinetic + potential` (J) at (q, dq): conserved by the exact
  /// motion without torque and contacts.
  double mechanical_energy(const Vector& q, const Vector& dq) const noexcept {
    return robot_.kinetic_energy(q, dq) + robot_.potential_energy(q);
  }

  /// The elastic energy (J) of the penalty springs in `forces` (from contacts() of this plant):
  /// `1/2 k pen^2` for the table and for each pole-link contact, with the stiffness of the table or
  /// of that contact's pole. Without damping and friction, `mechanical_energy + elastic_energy` is
  /// conserved while the contact set does not change (docs/method.md#the-spatial-plant).
  double elastic_energy(const Forces& forces) const noexcept {
    double energy = 0.0;
    if (environment_.has_table() && forces.table_penetration > 0.0) {
      energy += 0.5 * environment_.table().stiffness * forces.table_penetration *
                forces.table_penetration;
    }
    const std::size_t count = std::min(forces.link_contact_count, forces.link_contacts.size());
    for (std::size_t c = 0; c < count; ++c) {
      const SpatialLinkContact& contact = forces.link_contacts[c];
      const auto pole = static_cast<std::size_t>(contact.pole);
      if (contact.pole >= 0 && pole < environment_.poles().size()) {
        const double k = environment_.poles()[pole].stiffness;
        energy += 0.5 * k * contact.penetration * contact.penetration;
      }
    }
    return energy;
  }

 private:
  /// Whether `v` has the robot's joint count (always, for a fixed N).
  bool fits(const Vector& v) const noexcept { return v.size() == robot_.joint_count(); }

  /// qdd at the state of data_, filled by compute_forward_terms.
  bool acceleration_from(const Vector& tau, Vector& qdd) noexcept {
    environment_.evaluate(robot_, data_, forces_);
    if (!factor_.compute(data_.mass_matrix)) {
      qdd.setConstant(data_.joints(),
                      std::numeric_limits<double>::quiet_NaN());  // shows in the state
      return false;
    }
    qdd = tau + forces_.joint_torque - data_.gravity_torque - data_.coriolis_torque;
    factor_.solve_in_place(qdd);
    return std::isfinite(qdd.sum());
  }

  SpatialRobot<N> robot_;
  SpatialEnvironment environment_;
  double dt_;
  SpatialRobotData<N> data_;
  Forces forces_;
  Vector holding_ = Vector::Zero(default_joints<N>);
  Cholesky<N> factor_{};
};

// The construction and the RK4 step are defined out of the class: not inline, so that a translation
// unit that sees an explicit instantiation declaration (extern template) of the class does not
// instantiate them again (docs/developing.md#build-time).

template <int N>
SpatialPlant<N>::SpatialPlant(const SpatialRobot<N>& robot, const SpatialEnvironment& environment,
                              double dt)
    : robot_(robot),
      environment_(environment),
      dt_(dt),
      data_(robot.joint_count()),
      forces_(environment.template make_forces<N>(robot.joint_count())) {
  detail::require(std::isfinite(dt) && dt > 0.0, "dt", -1, "positive and finite", dt);
  const int joints = robot.joint_count();
  if (!environment.poles().empty()) {
    detail::require_entries(
        environment.link_radii().size() == static_cast<std::size_t>(joints), "link_radii",
        std::to_string(joints) + " entries (one per joint of the robot, the environment has poles)",
        static_cast<Eigen::Index>(environment.link_radii().size()));
  }
}

template <int N>
Status SpatialPlant<N>::step(Vector& q, Vector& dq, const Vector& tau) noexcept {
  if (!fits(q) || !fits(dq) || !fits(tau)) return Status::invalid_input;
  if (!q.allFinite() || !dq.allFinite() || !tau.allFinite()) return Status::invalid_input;
  const int n = robot_.joint_count();
  const double h = dt_;
  const Vector k1q = dq;
  Vector k1v(n);
  robot_.compute_forward_terms(q, dq, data_);
  bool ok = acceleration_from(tau, k1v);
  const Vector k2q = dq + 0.5 * h * k1v;
  Vector k2v(n);
  robot_.compute_forward_terms(q + 0.5 * h * k1q, k2q, data_);
  ok = acceleration_from(tau, k2v) && ok;
  const Vector k3q = dq + 0.5 * h * k2v;
  Vector k3v(n);
  robot_.compute_forward_terms(q + 0.5 * h * k2q, k3q, data_);
  ok = acceleration_from(tau, k3v) && ok;
  const Vector k4q = dq + h * k3v;
  Vector k4v(n);
  robot_.compute_forward_terms(q + h * k3q, k4q, data_);
  ok = acceleration_from(tau, k4v) && ok;
  q += (h / 6.0) * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  dq += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  return ok && q.allFinite() && dq.allFinite() ? Status::ok : Status::factorization_failed;
}

}  // namespace nsforce
