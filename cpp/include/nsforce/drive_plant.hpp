// nsforce: the drive as a layer over the rigid plant: motors, belts and gear friction between the
// commanded motor torques and the links, integrated with the arm by classic RK4
// (docs/real_robot.md#the-drive).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "nsforce/drive.hpp"
#include "nsforce/friction.hpp"
#include "nsforce/plant.hpp"
#include "nsforce/types.hpp"

namespace nsforce {

/// The state of an arm behind its drives.
template <int N>
struct DriveState {
  DriveState() : DriveState(default_joints<N>) {}
  explicit DriveState(int joints)
      : q(VectorN<N>::Zero(joints)),
        dq(VectorN<N>::Zero(joints)),
        motor_angle(VectorN<N>::Zero(joints)),
        motor_velocity(VectorN<N>::Zero(joints)) {}

  VectorN<N> q;               ///< link angles (rad)
  VectorN<N> dq;              ///< link velocities (rad/s)
  VectorN<N> motor_angle;     ///< theta_m, motor side (rad); r T q for a rigid drive
  VectorN<N> motor_velocity;  ///< thetadot_m, motor side (rad/s)
};

namespace detail {
/// Whether a plant's robot carries a rotor inertia of its own (PlanarRobot can; others cannot).
template <int N>
bool has_rotor_inertia(const PlanarRobot<N>& robot) noexcept {
  return robot.has_rotor_inertia();
}
template <typename Robot>
bool has_rotor_inertia(const Robot& /*robot*/) noexcept {
  return false;
}
}  // namespace detail

/// A rigid plant (the arm and its environment: Plant<N>, SpatialPlant<N>, any type with their
/// `acceleration(q, dq, tau, added_inertia, qdd)`, `holding_torque(q)`, `contacts(q, dq)`,
/// `robot()` and `dt()`) driven through DriveParameters and, optionally, FrictionParameters:
/// step() takes the motor torques tau_m (N m, motor side, held over the step). An elastic drive
/// integrates (q, qd, theta_m, thetadot_m); a rigid one (every stiffness infinite) integrates
/// (q, qd) with the reflected inertia `T^T r^2 B T` and friction. step() is noexcept and
/// allocation-free.
template <typename RigidPlant>
class DrivePlant {
 public:
  using Vector = typename RigidPlant::Vector;
  static constexpr int N = Vector::RowsAtCompileTime;

  /// Throws std::invalid_argument naming the field (`drive.stiffness[0]`, `friction.coulomb[1]`).
  DrivePlant(const RigidPlant& plant, const DriveParameters<N>& drive,
             const std::optional<FrictionParameters<N>>& friction);

  const RigidPlant& plant() const noexcept { return plant_; }
  const DriveParameters<N>& drive() const noexcept { return drive_; }
  bool has_friction() const noexcept { return friction_.has_value(); }
  double dt() const noexcept { return plant_.dt(); }
  int joint_count() const noexcept { return plant_.robot().joint_count(); }

  /// At rest at the link angles q: the belts deflected by the torque that holds the arm there
  /// (Plant::holding_torque: gravity and the contacts), the motors still.
  DriveState<N> rest_state(const Vector& q) noexcept;

  /// What the encoders read: q and qd on the side of drive().measure (for the motors,
  /// `T^-1 theta_m / r` and `T^-1 thetadot_m / r`).
  void measure(const DriveState<N>& state, Vector& q, Vector& dq) const noexcept;

  /// The motor torques `T^-T tau / r` that give the joint torques tau at rest, through the gear.
  void motor_torque_of(const Vector& joint_torque, Vector& motor_torque) const noexcept {
    drive_.from_joint_torques(joint_torque, scratch_);
    motor_torque = scratch_.cwiseQuotient(drive_.gear_ratio);
  }

  /// The motor torques that hold the arm at rest at q (motor_torque_of(Plant::holding_torque)).
  void holding_motor_torque(const Vector& q, Vector& motor_torque) noexcept {
    motor_torque_of(plant_.holding_torque(q), motor_torque);
  }

  /// The belt torques s (N m, link side, one per motor axis); zero for a rigid drive.
  void belt_torque(const DriveState<N>& state, Vector& torque) const noexcept;
  /// The gear friction f(thetadot_m) (N m, motor side); zero without friction.
  void friction_torque(const DriveState<N>& state, Vector& torque) const noexcept;
  /// Kinetic energy of the motors `1/2 thetadot_m^T B thetadot_m` (J).
  double motor_kinetic_energy(const DriveState<N>& state) const noexcept {
    return 0.5 * state.motor_velocity.dot(drive_.motor_inertia.cwiseProduct(state.motor_velocity));
  }
  /// Potential energy of the belts `1/2 k (theta_m / r - T q)^2` summed (J); zero when rigid.
  double belt_energy(const DriveState<N>& state) const noexcept;

  /// One RK4 step in place. Status::ok; Status::invalid_input (nothing done) for a vector of the
  /// wrong size; Status::factorization_failed (state non-finite) when a stage fails.
  Status step(DriveState<N>& state, const Vector& motor_torque) noexcept;

  /// The contact forces at the state (the rigid plant's contacts()).
  decltype(auto) contacts(const DriveState<N>& state) noexcept {
    return plant_.contacts(state.q, state.dq);
  }

 private:
  /// The derivative of (q, qd, theta_m, thetadot_m) for the elastic drive; of (q, qd) when rigid.
  bool derivative(const DriveState<N>& state, const Vector& motor_torque,
                  DriveState<N>& rate) noexcept;

  RigidPlant plant_;
  DriveParameters<N> drive_;
  std::optional<FrictionParameters<N>> friction_;
  MatrixNN<N> reflected_inertia_;  ///< T^T r^2 B T (kg m^2), used when rigid
  mutable Vector scratch_;
  mutable Vector scratch2_;
  bool rigid_;  ///< drive_.rigid(), fixed at construction (every stage asks)
  DriveState<N> k1_, k2_, k3_, k4_, stage_, work_;
};

template <typename RigidPlant>
DrivePlant<RigidPlant>::DrivePlant(const RigidPlant& plant, const DriveParameters<N>& drive,
                                   const std::optional<FrictionParameters<N>>& friction)
    : plant_(plant),
      drive_(drive),
      friction_(friction),
      reflected_inertia_(
          MatrixNN<N>::Zero(plant.robot().joint_count(), plant.robot().joint_count())),
      scratch_(Vector::Zero(plant.robot().joint_count())),
      scratch2_(Vector::Zero(plant.robot().joint_count())),
      rigid_(drive.rigid()),
      k1_(plant.robot().joint_count()),
      k2_(plant.robot().joint_count()),
      k3_(plant.robot().joint_count()),
      k4_(plant.robot().joint_count()),
      stage_(plant.robot().joint_count()),
      work_(plant.robot().joint_count()) {
  const int n = plant.robot().joint_count();
  if (detail::has_rotor_inertia(plant.robot())) {
    throw std::invalid_argument(
        "plant: its robot has a rotor_inertia, but the drive models the motors itself (give the "
        "plant the links alone; the controller's model may have it)");
  }
  drive_.validate(n, "drive");
  if (friction_) friction_->validate(n, "friction");
  // T^T diag(r^2 B) T: entry (i, j) sums r_k^2 B_k over the motors k that move both joints.
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      double sum = 0.0;
      for (int k = 0; k < n; ++k) {
        const bool moves_i = drive_.transmission == Transmission::absolute ? k >= i : k == i;
        const bool moves_j = drive_.transmission == Transmission::absolute ? k >= j : k == j;
        if (moves_i && moves_j) {
          sum += drive_.gear_ratio(k) * drive_.gear_ratio(k) * drive_.motor_inertia(k);
        }
      }
      reflected_inertia_(i, j) = sum;
    }
  }
}

template <typename RigidPlant>
auto DrivePlant<RigidPlant>::rest_state(const Vector& q) noexcept -> DriveState<N> {
  DriveState<N> state(joint_count());
  state.q = q;
  drive_.to_motor_axes(q, scratch_);  // T q
  if (!rigid_) {
    drive_.from_joint_torques(plant_.holding_torque(q), scratch2_);  // s = T^-T tau_hold
    scratch_ += scratch2_.cwiseQuotient(drive_.stiffness);
  }
  state.motor_angle = scratch_.cwiseProduct(drive_.gear_ratio);
  return state;
}

template <typename RigidPlant>
void DrivePlant<RigidPlant>::measure(const DriveState<N>& state, Vector& q,
                                     Vector& dq) const noexcept {
  if (drive_.measure == EncoderSide::link) {
    q = state.q;
    dq = state.dq;
    return;
  }
  scratch_ = state.motor_angle.cwiseQuotient(drive_.gear_ratio);
  drive_.from_motor_axes(scratch_, q);
  scratch_ = state.motor_velocity.cwiseQuotient(drive_.gear_ratio);
  drive_.from_motor_axes(scratch_, dq);
}

template <typename RigidPlant>
void DrivePlant<RigidPlant>::belt_torque(const DriveState<N>& state,
                                         Vector& torque) const noexcept {
  if (rigid_) {
    torque.setZero(joint_count());
    return;
  }
  drive_.to_motor_axes(state.q, scratch_);
  drive_.to_motor_axes(state.dq, scratch2_);
  torque =
      drive_.stiffness.cwiseProduct(state.motor_angle.cwiseQuotient(drive_.gear_ratio) - scratch_) +
      drive_.damping.cwiseProduct(state.motor_velocity.cwiseQuotient(drive_.gear_ratio) -
                                  scratch2_);
}

template <typename RigidPlant>
void DrivePlant<RigidPlant>::friction_torque(const DriveState<N>& state,
                                             Vector& torque) const noexcept {
  if (friction_) {
    friction_->torque(state.motor_velocity, torque);
  } else {
    torque.setZero(joint_count());
  }
}

template <typename RigidPlant>
double DrivePlant<RigidPlant>::belt_energy(const DriveState<N>& state) const noexcept {
  if (rigid_) return 0.0;
  drive_.to_motor_axes(state.q, scratch_);
  scratch_ = state.motor_angle.cwiseQuotient(drive_.gear_ratio) - scratch_;
  return 0.5 * scratch_.dot(drive_.stiffness.cwiseProduct(scratch_));
}

template <typename RigidPlant>
bool DrivePlant<RigidPlant>::derivative(const DriveState<N>& state, const Vector& motor_torque,
                                        DriveState<N>& rate) noexcept {
  rate.q = state.dq;
  if (rigid_) {
    // theta_m = r T q: joint torque T^T r (tau_m - f(r T qd)), inertia H + T^T r^2 B T.
    drive_.to_motor_axes(state.dq, scratch_);
    work_.motor_velocity = scratch_.cwiseProduct(drive_.gear_ratio);
    friction_torque(work_, scratch2_);
    scratch_ = (motor_torque - scratch2_).cwiseProduct(drive_.gear_ratio);
    drive_.to_joint_torques(scratch_, scratch2_);
    return plant_.acceleration(state.q, state.dq, scratch2_, reflected_inertia_, rate.dq);
  }
  Vector& belt = work_.motor_angle;  // a workspace of the right size
  belt_torque(state, belt);
  friction_torque(state, work_.motor_velocity);
  rate.motor_angle = state.motor_velocity;
  rate.motor_velocity =
      (motor_torque - work_.motor_velocity - belt.cwiseQuotient(drive_.gear_ratio))
          .cwiseQuotient(drive_.motor_inertia);
  drive_.to_joint_torques(belt, scratch2_);
  return plant_.acceleration(state.q, state.dq, scratch2_, rate.dq);
}

template <typename RigidPlant>
Status DrivePlant<RigidPlant>::step(DriveState<N>& state, const Vector& motor_torque) noexcept {
  const int n = joint_count();
  if (state.q.size() != n || state.dq.size() != n || state.motor_angle.size() != n ||
      state.motor_velocity.size() != n || motor_torque.size() != n) {
    return Status::invalid_input;
  }
  const double h = dt();
  const bool rigid = rigid_;
  // The stages: y + c k, with the motor half skipped when rigid (theta_m follows q).
  const auto advance = [&](const DriveState<N>& k, double c, DriveState<N>& out) {
    out.q = state.q + c * k.q;
    out.dq = state.dq + c * k.dq;
    if (!rigid) {
      out.motor_angle = state.motor_angle + c * k.motor_angle;
      out.motor_velocity = state.motor_velocity + c * k.motor_velocity;
    }
  };
  DriveState<N>& stage = stage_;
  bool ok = derivative(state, motor_torque, k1_);
  advance(k1_, 0.5 * h, stage);
  ok = derivative(stage, motor_torque, k2_) && ok;
  advance(k2_, 0.5 * h, stage);
  ok = derivative(stage, motor_torque, k3_) && ok;
  advance(k3_, h, stage);
  ok = derivative(stage, motor_torque, k4_) && ok;
  state.q += (h / 6.0) * (k1_.q + 2.0 * k2_.q + 2.0 * k3_.q + k4_.q);
  state.dq += (h / 6.0) * (k1_.dq + 2.0 * k2_.dq + 2.0 * k3_.dq + k4_.dq);
  if (rigid) {
    drive_.to_motor_axes(state.q, scratch_);
    state.motor_angle = scratch_.cwiseProduct(drive_.gear_ratio);
    drive_.to_motor_axes(state.dq, scratch_);
    state.motor_velocity = scratch_.cwiseProduct(drive_.gear_ratio);
  } else {
    state.motor_angle += (h / 6.0) * (k1_.motor_angle + 2.0 * k2_.motor_angle +
                                      2.0 * k3_.motor_angle + k4_.motor_angle);
    state.motor_velocity += (h / 6.0) * (k1_.motor_velocity + 2.0 * k2_.motor_velocity +
                                         2.0 * k3_.motor_velocity + k4_.motor_velocity);
  }
  const bool finite = state.q.allFinite() && state.dq.allFinite() &&
                      state.motor_angle.allFinite() && state.motor_velocity.allFinite();
  return ok && finite ? Status::ok : Status::factorization_failed;
}

}  // namespace nsforce
