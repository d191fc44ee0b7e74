// nsforce: the spatial serial arm with N revolute joints given by URDF-like parameters (kinematics,
// Jacobians and rigid-body dynamics by recursive passes over the chain).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "nsforce/cholesky.hpp"
#include "nsforce/panda.hpp"
#include "nsforce/spatial_algebra.hpp"
#include "nsforce/spatial_joint.hpp"
#include "nsforce/spatial_robot_data.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Spatial serial arm: N revolute joints, each with a fixed origin relative to the previous joint's
/// frame and an axis in its own frame, as URDF writes them (docs/spatial.md#conventions). N is a
/// compile-time count, or kRuntimeJoints for the count of the joint table (1 to
/// kMaxRuntimeJoints).
///
/// Conventions. World z is up; gravity is an acceleration vector (m/s^2), `(0, 0, -9.81)` unless
/// given. Joint frame i is `F_i = F_{i-1} * T(origin_xyz_i, R(origin_rpy_i)) * Rot(axis_i, q_i)`
/// with `F_0` the base (the world) and `R(rpy) = Rz(yaw) Ry(pitch) Rx(roll)`. Link i moves with
/// joint i; its mass, centre of mass and inertia about the centre of mass are expressed in F_i.
/// The TCP is a fixed frame on the last link. The Jacobian J (6 x N) maps dq to the TCP origin's
/// linear velocity (rows 0-2, m/s) and angular velocity (rows 3-5, rad/s), both along the world
/// axes. `tau = H(q) qdd + C(q, dq) dq + g(q)`, with C the Christoffel matrix (`Hdot - 2 C` skew).
///
/// The model is constant after construction (validated once, throws std::invalid_argument naming
/// the field and the joint). Every per-state function is allocation-free and noexcept.
///
/// Algorithms: one forward pass gives the frames (the constant origin rotations are precomputed);
/// H by composite rigid bodies, C by the composite form of `sum_i J_i^T (I_i Jdot_i + B_i J_i)`
/// with `B_i = 1/2 (v_i x* I_i - I_i v_i x + (I_i v_i) xbar*)` (a Coriolis factorisation whose
/// result is the Christoffel matrix), C dq by a recursive Newton-Euler pass, g from the composite
/// first moments, all in world coordinates at the world origin.
template <int N>
class SpatialRobot {
  static_assert(N == kRuntimeJoints || (N >= 1 && N <= 16),
                "SpatialRobot<N>: N must be between 1 and 16, or kRuntimeJoints");
  static constexpr int kStorage = max_joints<N>;

 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;
  using Jacobian = Matrix6N<N>;
  using Data = SpatialRobotData<N>;
  using Vector3 = Eigen::Vector3d;
  using Matrix3 = Eigen::Matrix3d;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  /// The compile-time joint count: N, or kRuntimeJoints (see joint_count()).
  static constexpr int dof = N;

  /// Validates and stores the joint table, the TCP frame on the last link and the gravity vector
  /// (m/s^2). Throws std::invalid_argument naming the field and the joint, e.g.
  /// `joints[2].mass must be positive and finite, got -1`.
  SpatialRobot(const std::vector<SpatialJoint>& joints, const SpatialFrame& tcp = SpatialFrame{},
               const Vector3& gravity = Vector3(0.0, 0.0, -9.81))
      : gravity_(gravity) {
    const auto count = static_cast<Eigen::Index>(joints.size());
    if constexpr (N == kRuntimeJoints) {
      detail::require_entries(
          count >= 1 && count <= kMaxRuntimeJoints, "joints",
          "1 to " + std::to_string(kMaxRuntimeJoints) + " entries (one per joint)", count);
    } else {
      detail::require_entries(count == N, "joints", std::to_string(N) + " entries (one per joint)",
                              count);
    }
    const int n = static_cast<int>(count);
    lower_limits_.resize(n);
    upper_limits_.resize(n);
    torque_limits_.resize(n);
    for (int i = 0; i < n; ++i) {
      const SpatialJoint& joint = joints[static_cast<std::size_t>(i)];
      detail::validate_spatial_joint(joint, i);
      const auto k = static_cast<std::size_t>(i);
      origin_translation_[k] = joint.origin_xyz;
      origin_rotation_[k] = spatial::rpy_rotation(joint.origin_rpy);
      axis_[k] = joint.axis.normalized();
      mass_[k] = joint.mass;
      com_[k] = joint.com;
      inertia_[k] = 0.5 * (joint.inertia + joint.inertia.transpose());
      lower_limits_(i) = joint.lower_limit;
      upper_limits_(i) = joint.upper_limit;
      torque_limits_(i) = joint.torque_limit;
    }
    for (int k = 0; k < kStorage; ++k) {  // unused entries of a kRuntimeJoints table
      if (k >= n) {
        const auto u = static_cast<std::size_t>(k);
        origin_translation_[u].setZero();
        origin_rotation_[u].setIdentity();
        axis_[u] = Vector3::UnitZ();
        mass_[u] = 0.0;
        com_[u].setZero();
        inertia_[u].setZero();
      }
    }
    detail::require_finite_vector(tcp.xyz, "tcp.xyz");
    detail::require_finite_vector(tcp.rpy, "tcp.rpy");
    detail::require_finite_vector(gravity, "gravity");
    tcp_translation_ = tcp.xyz;
    tcp_rotation_ = spatial::rpy_rotation(tcp.rpy);
    tcp_ = tcp;
    joints_ = joints;
    for (auto& joint : joints_) joint.axis.normalize();
  }

  /// The arm of the Franka Emika Panda (7 joints, no hand; TCP at the flange, panda_link8), with
  /// its joint and torque limits; gravity (0, 0, -9.81) m/s^2 unless given. For N = 7 and
  /// kRuntimeJoints only.
  template <int Joints = N, typename = std::enable_if_t<Joints == 7 || Joints == kRuntimeJoints>>
  static SpatialRobot panda(const Vector3& gravity = Vector3(0.0, 0.0, -9.81)) {
    static_assert(Joints == N, "SpatialRobot<N>::panda() exists for N = 7 and kRuntimeJoints");
    const PandaArm arm = panda_arm();
    return SpatialRobot(arm.joints, arm.flange, gravity);
  }

  /// The number of joints: N, or the table's length for kRuntimeJoints.
  int joint_count() const noexcept { return joint_count_of<N>(lower_limits_.size()); }

  /// The validated joint table (axes normalised), the TCP frame and gravity (m/s^2).
  const std::vector<SpatialJoint>& joints() const noexcept { return joints_; }
  const SpatialFrame& tcp() const noexcept { return tcp_; }
  const Vector3& gravity() const noexcept { return gravity_; }
  /// Joint position limits (rad) and torque limits (N m) of the model (not enforced here).
  const Vector& lower_limits() const noexcept { return lower_limits_; }
  const Vector& upper_limits() const noexcept { return upper_limits_; }
  const Vector& torque_limits() const noexcept { return torque_limits_; }

  // ---- The one-pass workspace. ----------------------------------------------------------------

  /// Fills every quantity of `data` at (q (rad), dq (rad/s)): the frames, the TCP pose, J, Jdot,
  /// H, C, C dq and g.
  const Data& compute(const Vector& q, const Vector& dq, Data& data) const noexcept;

  /// What forward dynamics needs, and no more: the frames, the TCP pose, J, H, C dq and g
  /// (`jacobian_dot` and `coriolis_matrix` are left as they were).
  const Data& compute_forward_terms(const Vector& q, const Vector& dq, Data& data) const noexcept;

  // ---- Per-quantity functions (each computes what it needs; bounded storage, no allocation). --

  /// TCP position (m) in the world.
  Vector3 tcp_position(const Vector& q) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    return data.tcp_position;
  }

  /// TCP orientation: the TCP axes in world coordinates (a rotation matrix).
  Matrix3 tcp_rotation(const Vector& q) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    return data.tcp_rotation;
  }

  /// TCP Jacobian (6 x N): rows (v (m/rad); omega (1)), world axes.
  Jacobian jacobian(const Vector& q) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    fill_jacobian(data);
    return data.jacobian;
  }

  /// dJ/dt along dq (rad/s), 6 x N (m/(rad s); 1/s).
  Jacobian jacobian_dot(const Vector& q, const Vector& dq) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    forward_velocities(dq, data);
    fill_jacobian(data);
    fill_jacobian_dot(data);
    return data.jacobian_dot;
  }

  /// dJ/dq_k for k = 0..N-1 (the first joint_count() entries for kRuntimeJoints), each 6 x N
  /// (m/rad^2; 1/rad).
  std::array<Jacobian, kStorage> jacobian_derivatives(const Vector& q) const noexcept {
    const int n = joint_count();
    Data data(n);
    forward_kinematics(q, data);
    std::array<Jacobian, kStorage> derivatives;
    std::array<Vector3, kStorage> lever;   // p_t - p_j
    std::array<Vector3, kStorage> linear;  // z_j x (p_t - p_j)
    for (int j = 0; j < n; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      lever[uj] = data.tcp_position - data.origins[uj];
      linear[uj] = spatial::cross(data.axes[uj], lever[uj]);
    }
    for (int k = 0; k < n; ++k) {
      const auto uk = static_cast<std::size_t>(k);
      Jacobian& d = derivatives[uk];
      d.resize(6, n);
      const Vector3& zk = data.axes[uk];
      const Vector3 tcp_motion = spatial::cross(zk, lever[uk]);  // dp_t/dq_k
      for (int j = 0; j < n; ++j) {
        const auto uj = static_cast<std::size_t>(j);
        const Vector3& zj = data.axes[uj];
        if (k <= j) {
          d.template block<3, 1>(0, j) = spatial::cross(zk, linear[uj]);
          d.template block<3, 1>(3, j) = spatial::cross(zk, zj);
        } else {
          d.template block<3, 1>(0, j) = spatial::cross(zj, tcp_motion);
          d.template block<3, 1>(3, j).setZero();
        }
      }
    }
    return derivatives;
  }

  /// Joint-space inertia H(q) (N x N, kg m^2), symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    fill_mass_and_coriolis(data, false);
    return data.mass_matrix;
  }

  /// Christoffel Coriolis/centrifugal matrix C(q, dq) (N x N, kg m^2/s): `Hdot = C + C^T`.
  Matrix coriolis_matrix(const Vector& q, const Vector& dq) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    forward_velocities(dq, data);
    fill_mass_and_coriolis(data, true);
    return data.coriolis_matrix;
  }

  /// C(q, dq) dq (N m): the velocity-product torques.
  Vector coriolis_torque(const Vector& q, const Vector& dq) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    forward_velocities(dq, data);
    fill_coriolis_torque(data);
    return data.coriolis_torque;
  }

  /// Gravity torque g(q) (N m): the torque that holds the arm still, `g = dV/dq`.
  Vector gravity_torque(const Vector& q) const noexcept {
    Data data(joint_count());
    forward_kinematics(q, data);
    fill_gravity(data);
    return data.gravity_torque;
  }

  /// Forward dynamics `qdd = H^-1 (tau - C dq - g)` (rad/s^2) for tau (N m).
  Vector forward_dynamics(const Vector& q, const Vector& dq, const Vector& tau) const noexcept {
    Data data(joint_count());
    compute_forward_terms(q, dq, data);
    return forward_dynamics(data, tau);
  }

  /// Forward dynamics from a workspace filled by compute() or compute_forward_terms(); NaN where H
  /// is not positive definite (never, for a validated robot and a finite state).
  Vector forward_dynamics(const Data& data, const Vector& tau) const noexcept {
    Cholesky<N> factor;
    if (!factor.compute(data.mass_matrix)) {
      return Vector::Constant(joint_count(), std::numeric_limits<double>::quiet_NaN());
    }
    Vector acceleration = tau - data.coriolis_torque - data.gravity_torque;
    factor.solve_in_place(acceleration);
    return acceleration;
  }

  /// Kinetic energy `sum_i 1/2 m_i |v_ci|^2 + 1/2 omega_i^T I_i omega_i` (J).
  double kinetic_energy(const Vector& q, const Vector& dq) const noexcept {
    const int n = joint_count();
    Data data(n);
    forward_kinematics(q, data);
    forward_velocities(dq, data);
    double energy = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vector3 omega = data.velocity[k].template head<3>();
      const Vector3 com_velocity =
          data.velocity[k].template tail<3>() + spatial::cross(omega, data.coms[k]);
      const Matrix3& r = data.rotations[k];
      const Vector3 local_omega = r.transpose() * omega;
      energy += 0.5 * mass_[k] * com_velocity.squaredNorm() +
                0.5 * local_omega.dot(inertia_[k] * local_omega);
    }
    return energy;
  }

  /// Potential energy `-sum_i m_i gravity . c_i` (J), zero at the world origin's height.
  double potential_energy(const Vector& q) const noexcept {
    const int n = joint_count();
    Data data(n);
    forward_kinematics(q, data);
    double energy = 0.0;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      energy -= mass_[k] * gravity_.dot(data.coms[k]);
    }
    return energy;
  }

  // ---- The passes (public so that a caller can fill a workspace in parts). --------------------

  /// Frames, axes, centres of mass, spatial inertias, motion subspaces and the TCP pose at q.
  void forward_kinematics(const Vector& q, Data& data) const noexcept {
    const int n = joint_count();
    fit(data);
    data.joint_angles = q;
    Matrix3 rotation = Matrix3::Identity();
    Vector3 origin = Vector3::Zero();
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      origin += rotation * origin_translation_[k];
      const Matrix3 fixed = rotation * origin_rotation_[k];
      rotation.noalias() = fixed * spatial::axis_rotation(axis_[k], q(i));
      const Vector3 axis = fixed * axis_[k];
      data.rotations[k] = rotation;
      data.origins[k] = origin;
      data.axes[k] = axis;
      const Vector3 com = origin + rotation * com_[k];
      data.coms[k] = com;
      data.motion[k].template head<3>() = axis;
      data.motion[k].template tail<3>() = spatial::cross(origin, axis);
      // Spatial inertia at the world origin: [I_c + m [c]x [c]x^T, m [c]x; m [c]x^T, m 1].
      const double m = mass_[k];
      const Matrix3 com_skew = spatial::skew(com);
      Matrix6& inertia = data.inertia[k];
      inertia.template topLeftCorner<3, 3>().noalias() =
          rotation * inertia_[k] * rotation.transpose();
      inertia.template topLeftCorner<3, 3>() -= m * com_skew * com_skew;
      inertia.template topRightCorner<3, 3>() = m * com_skew;
      inertia.template bottomLeftCorner<3, 3>() = -m * com_skew;
      inertia.template bottomRightCorner<3, 3>() = m * Matrix3::Identity();
    }
    data.tcp_position = origin + rotation * tcp_translation_;
    data.tcp_rotation.noalias() = rotation * tcp_rotation_;
  }

  /// Link velocities and the rates of the motion subspaces at dq (after forward_kinematics).
  void forward_velocities(const Vector& dq, Data& data) const noexcept {
    const int n = joint_count();
    data.joint_velocities = dq;
    Vector6 velocity = Vector6::Zero();
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      velocity += data.motion[k] * dq(i);
      data.velocity[k] = velocity;
      data.motion_rate[k] = spatial::motion_cross(velocity, data.motion[k]);
    }
  }

  /// J from the frames: column j is (z_j x (p_t - p_j); z_j).
  void fill_jacobian(Data& data) const noexcept {
    const int n = joint_count();
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      data.jacobian.template block<3, 1>(0, j) =
          spatial::cross(data.axes[k], data.tcp_position - data.origins[k]);
      data.jacobian.template block<3, 1>(3, j) = data.axes[k];
    }
  }

  /// Jdot from the frames and velocities (after fill_jacobian): with omega_j the angular velocity
  /// of link j and w_j the velocity of p_j, column j is
  /// ((omega_j x z_j) x (p_t - p_j) + z_j x (v_t - w_j); omega_j x z_j).
  void fill_jacobian_dot(Data& data) const noexcept {
    const int n = joint_count();
    const Vector3 tcp_velocity = data.jacobian.template topRows<3>() * data.joint_velocities;
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const Vector3 omega = data.velocity[k].template head<3>();
      const Vector3 origin_velocity =
          data.velocity[k].template tail<3>() + spatial::cross(omega, data.origins[k]);
      const Vector3 axis_rate = spatial::cross(omega, data.axes[k]);
      data.jacobian_dot.template block<3, 1>(0, j) =
          spatial::cross(axis_rate, data.tcp_position - data.origins[k]) +
          spatial::cross(data.axes[k], tcp_velocity - origin_velocity);
      data.jacobian_dot.template block<3, 1>(3, j) = axis_rate;
    }
  }

  /// H (composite rigid bodies) and, with `with_coriolis`, the Christoffel C, in one backward
  /// pass (after forward_kinematics, and forward_velocities for C).
  void fill_mass_and_coriolis(Data& data, bool with_coriolis) const noexcept {
    const int n = joint_count();
    Matrix6 composite = Matrix6::Zero();
    Matrix6 composite_b = Matrix6::Zero();
    for (int i = n - 1; i >= 0; --i) {
      const auto k = static_cast<std::size_t>(i);
      composite += data.inertia[k];
      const Vector6 momentum = composite * data.motion[k];  // Ic_i S_i
      for (int j = 0; j <= i; ++j) {
        const double h = data.motion[static_cast<std::size_t>(j)].dot(momentum);
        data.mass_matrix(j, i) = h;
        data.mass_matrix(i, j) = h;
      }
      if (!with_coriolis) continue;
      composite_b += spatial::coriolis_factor(data.inertia[k], data.velocity[k]);
      // C_ji = S_j . (Ic_i dS_i + Bc_i S_i) for j <= i.
      const Vector6 column = composite * data.motion_rate[k] + composite_b * data.motion[k];
      for (int j = 0; j <= i; ++j) {
        data.coriolis_matrix(j, i) = data.motion[static_cast<std::size_t>(j)].dot(column);
      }
      // C_ij = (Ic_i S_i) . dS_j + (Bc_i^T S_i) . S_j for j < i.
      const Vector6 row = composite_b.transpose() * data.motion[k];
      for (int j = 0; j < i; ++j) {
        const auto u = static_cast<std::size_t>(j);
        data.coriolis_matrix(i, j) = momentum.dot(data.motion_rate[u]) + row.dot(data.motion[u]);
      }
    }
  }

  /// C dq by a Newton-Euler pass without gravity and with qdd = 0 (after forward_velocities).
  void fill_coriolis_torque(Data& data) const noexcept {
    const int n = joint_count();
    Vector6 acceleration = Vector6::Zero();
    std::array<Vector6, kStorage> force;
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      acceleration += data.motion_rate[k] * data.joint_velocities(i);
      const Vector6 momentum = data.inertia[k] * data.velocity[k];
      force[k] = data.inertia[k] * acceleration + spatial::force_cross(data.velocity[k], momentum);
    }
    Vector6 total = Vector6::Zero();
    for (int i = n - 1; i >= 0; --i) {
      const auto k = static_cast<std::size_t>(i);
      total += force[k];
      data.coriolis_torque(i) = data.motion[k].dot(total);
    }
  }

  /// g from the composite masses and first moments: `g_j = -z_j . ((s_j - M_j p_j) x gravity)`
  /// (after forward_kinematics).
  void fill_gravity(Data& data) const noexcept {
    const int n = joint_count();
    double mass = 0.0;
    Vector3 moment = Vector3::Zero();
    for (int i = n - 1; i >= 0; --i) {
      const auto k = static_cast<std::size_t>(i);
      mass += mass_[k];
      moment += mass_[k] * data.coms[k];
      data.gravity_torque(i) =
          -data.axes[k].dot(spatial::cross((moment - mass * data.origins[k]), gravity_));
    }
  }

 private:
  /// Sizes a kRuntimeJoints workspace made for another arm (or empty) for this one.
  void fit(Data& data) const noexcept {
    if constexpr (N == kRuntimeJoints) {
      if (data.joints() != joint_count()) data = Data(joint_count());
    }
  }

  std::array<Vector3, kStorage> origin_translation_;
  std::array<Matrix3, kStorage> origin_rotation_;
  std::array<Vector3, kStorage> axis_;     ///< unit, joint frame
  std::array<double, kStorage> mass_{};    ///< (kg)
  std::array<Vector3, kStorage> com_;      ///< (m), joint frame
  std::array<Matrix3, kStorage> inertia_;  ///< about the centre of mass (kg m^2), joint frame
  Vector3 tcp_translation_ = Vector3::Zero();
  Matrix3 tcp_rotation_ = Matrix3::Identity();
  Vector3 gravity_;
  Vector lower_limits_;
  Vector upper_limits_;
  Vector torque_limits_;
  SpatialFrame tcp_;
  std::vector<SpatialJoint> joints_;
};

// The one-pass workspace is defined out of the class: not inline, so that a translation unit that
// sees an explicit instantiation declaration (extern template) of the class calls it instead of
// instantiating it again (docs/developing.md#build-time).

template <int N>
auto SpatialRobot<N>::compute(const Vector& q, const Vector& dq, Data& data) const noexcept
    -> const Data& {
  forward_kinematics(q, data);
  forward_velocities(dq, data);
  fill_jacobian(data);
  fill_jacobian_dot(data);
  fill_mass_and_coriolis(data, true);
  fill_coriolis_torque(data);
  fill_gravity(data);
  return data;
}

template <int N>
auto SpatialRobot<N>::compute_forward_terms(const Vector& q, const Vector& dq,
                                            Data& data) const noexcept -> const Data& {
  forward_kinematics(q, data);
  forward_velocities(dq, data);
  fill_jacobian(data);
  fill_mass_and_coriolis(data, false);
  fill_coriolis_torque(data);
  fill_gravity(data);
  return data;
}

}  // namespace nsforce
