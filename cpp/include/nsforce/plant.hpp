// nsforce: the simulated robot: eq. (9) with the environment's contacts, classic RK4 at a fixed
// step.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nsforce/cholesky.hpp"
#include "nsforce/environment.hpp"
#include "nsforce/planar_robot.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// The default plant step (s): 10 RK4 steps per 1 ms control period.
inline constexpr double kDefaultPlantStep = 1e-4;

/// `H(q) qdd + C(q, dq) dq + g(q) = tau + tau_E(q, dq)`, integrated by classic fourth-order
/// Runge-Kutta at a fixed step `dt` (s) with `tau` held over the step and the contacts evaluated in
/// every stage. The plant owns copies of its robot and environment (the controller may use another
/// model). step() is noexcept and allocation-free.
template <int N>
class Plant {
 public:
  using Vector = VectorN<N>;

  Plant(const PlanarRobot<N>& robot, const Environment& environment, double dt);

  const PlanarRobot<N>& robot() const noexcept { return robot_; }
  const Environment& environment() const noexcept { return environment_; }
  double dt() const noexcept { return dt_; }

  /// qdd = H^-1 (tau - C dq - g + tau_E) at (q, dq). False if H cannot be factorised.
  bool acceleration(const Vector& q, const Vector& dq, const Vector& tau, Vector& qdd) noexcept {
    robot_.compute_forward_terms(q, dq, data_);  // H, C dq, g, J: not Jdot, not C itself
    return acceleration_from(data_, tau, qdd);
  }

  /// qdd of the arm with `added_inertia` (e.g. a drive's reflected rotor inertia) added to H(q):
  /// `(H + added_inertia) qdd = tau - C dq - g + tau_E`. False if it cannot be factorised.
  bool acceleration(const Vector& q, const Vector& dq, const Vector& tau,
                    const MatrixNN<N>& added_inertia, Vector& qdd) noexcept {
    robot_.compute_forward_terms(q, dq, data_);
    data_.mass_matrix += added_inertia;
    return acceleration_from(data_, tau, qdd);
  }

  /// `g(q) - tau_E(q, 0)`: the joint torque that holds the arm at rest at q (N m).
  const Vector& holding_torque(const Vector& q) noexcept {
    robot_.compute_forward_terms(q, Vector::Zero(robot_.joint_count()), data_);
    environment_.evaluate(robot_, data_, forces_);
    holding_ = data_.gravity_torque - forces_.joint_torque;
    return holding_;
  }

  /// One RK4 step in place. Returns Status::ok; Status::invalid_input (nothing done) when a
  /// kRuntimeJoints vector does not have the robot's joint count; or Status::factorization_failed
  /// (state left as the non-finite result, for the caller to detect divergence) when a stage fails.
  /// The later stages take their trigonometry from the first
  /// (PlanarRobot::compute_forward_terms_near).
  Status step(Vector& q, Vector& dq, const Vector& tau) noexcept;

  /// The contact forces at (q, dq) (what a sensor would read at that state).
  const ContactForces<N>& contacts(const Vector& q, const Vector& dq) noexcept {
    robot_.compute_kinematics(q, dq, data_);
    environment_.evaluate(robot_, data_, forces_);
    return forces_;
  }

 private:
  PlanarRobot<N> robot_;
  Environment environment_;
  double dt_;
  /// qdd at the state of a workspace filled by compute_forward_terms(_near).
  bool acceleration_from(const RobotData<N>& data, const Vector& tau, Vector& qdd) noexcept {
    environment_.evaluate(robot_, data, forces_);
    if (!factor_.compute(data.mass_matrix)) {
      qdd.setConstant(data.joints(),
                      std::numeric_limits<double>::quiet_NaN());  // shows in the state
      return false;
    }
    qdd = tau + forces_.joint_torque - data.gravity_torque - data.coriolis_torque;
    factor_.solve_in_place(qdd);
    return std::isfinite(qdd.sum());
  }

  RobotData<N> data_;
  RobotData<N> first_stage_;
  ContactForces<N> forces_;
  Vector holding_ = Vector::Zero(default_joints<N>);
  Cholesky<N> factor_{};
};

// The construction and the RK4 step are defined out of the class: not inline, so that a translation
// unit that sees an explicit instantiation declaration (extern template) of the class does not
// instantiate them again (docs/developing.md#build-time).

template <int N>
Plant<N>::Plant(const PlanarRobot<N>& robot, const Environment& environment, double dt)
    : robot_(robot),
      environment_(environment),
      dt_(dt),
      data_(robot.joint_count()),
      first_stage_(robot.joint_count()),
      forces_(environment.template make_forces<N>(robot.joint_count())) {
  detail::require(std::isfinite(dt) && dt > 0.0, "dt", -1, "positive and finite", dt);
}

template <int N>
Status Plant<N>::step(Vector& q, Vector& dq, const Vector& tau) noexcept {
  const int n = robot_.joint_count();
  if (q.size() != n || dq.size() != n || tau.size() != n) return Status::invalid_input;
  const double h = dt_;
  Vector k1q = dq;
  Vector k1v(n);
  robot_.compute_forward_terms(q, dq, first_stage_);
  bool ok = acceleration_from(first_stage_, tau, k1v);
  Vector k2q = dq + 0.5 * h * k1v;
  Vector k2v(n);
  robot_.compute_forward_terms_near(first_stage_, q + 0.5 * h * k1q, k2q, data_);
  ok = acceleration_from(data_, tau, k2v) && ok;
  Vector k3q = dq + 0.5 * h * k2v;
  Vector k3v(n);
  robot_.compute_forward_terms_near(first_stage_, q + 0.5 * h * k2q, k3q, data_);
  ok = acceleration_from(data_, tau, k3v) && ok;
  Vector k4q = dq + h * k3v;
  Vector k4v(n);
  robot_.compute_forward_terms_near(first_stage_, q + h * k3q, k4q, data_);
  ok = acceleration_from(data_, tau, k4v) && ok;
  q += (h / 6.0) * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
  dq += (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
  return ok && q.allFinite() && dq.allFinite() ? Status::ok : Status::factorization_failed;
}

}  // namespace nsforce
