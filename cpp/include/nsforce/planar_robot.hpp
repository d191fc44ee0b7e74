// nsforce: the planar serial arm with N revolute joints about z (model and closed-form dynamics).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "nsforce/cholesky.hpp"
#include "nsforce/robot_data.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// Planar serial arm: N revolute joints about z moving in the x-y plane
/// (docs/method.md#conventions). N is a compile-time count, or kRuntimeJoints for a count taken
/// from the parameters' length (2 to kMaxRuntimeJoints).
///
/// `q_i` are relative angles, `th_i = q_1 + ... + q_i`, the base is at the origin and `q = 0` is
/// the arm stretched along +x. Link i has length `l_i > 0` (m), mass `m_i > 0` (kg), centre of mass
/// at signed distance `lc_i` along the link (m) and rotational inertia `I_i > 0` about it (kg m^2).
/// Gravity is an in-plane acceleration vector (m/s^2), `g(q) = -sum_i m_i Jc_i^T g_vec`.
///
/// The model is constant after construction (validated once, throws std::invalid_argument naming
/// the field). Every per-state function is allocation-free and noexcept.
///
/// Closed forms: with `E_ab(th) = P_ab cos(th_a - th_b) + delta_ab I_a` (the mass matrix in
/// absolute angles) and `S` the upper-triangular matrix of ones (`dq -> thd` is `S^T`), `H = S E
/// S^T` and the Christoffel matrix is `C = S F S^T` with `F_ab = P_ab sin(th_a - th_b) thd_b`.
template <int N>
class PlanarRobot {
  static_assert(N == kRuntimeJoints || (N >= 2 && N <= 16),
                "PlanarRobot<N>: N must be between 2 and 16, or kRuntimeJoints");

 public:
  using Vector = VectorN<N>;
  using Matrix = MatrixNN<N>;
  using Jacobian = Matrix2N<N>;
  using Data = RobotData<N>;
  /// Rows of joint_positions(): the base and every joint's end (N + 1, at run time for
  /// kRuntimeJoints). A named constant: GCC 12 does not emit joint_positions() in an explicit
  /// instantiation when this conditional is written inside the template argument list.
  static constexpr int kPositionRows = N == kRuntimeJoints ? Eigen::Dynamic : N + 1;
  using JointPositions =
      Eigen::Matrix<double, kPositionRows, 2, Eigen::ColMajor, max_joints<N> + 1, 2>;
  /// The compile-time joint count: N, or kRuntimeJoints (see joint_count()).
  static constexpr int dof = N;

  /// Validates and stores the parameters. Throws std::invalid_argument naming the field and the
  /// value.
  PlanarRobot(const Vector& lengths, const Vector& masses, const Vector& com_distances,
              const Vector& inertias, const Vector2& gravity = Vector2::Zero())
      : lengths_(lengths),
        masses_(masses),
        com_distances_(com_distances),
        inertias_(inertias),
        gravity_(gravity) {
    const auto joints = lengths.size();
    detail::require_entries(joints >= 2 && joints <= max_joints<N>, "lengths",
                            "2 to " + std::to_string(max_joints<N>) + " entries (one per joint)",
                            joints);
    detail::require_joint_entries(masses, joints, "masses");
    detail::require_joint_entries(com_distances, joints, "com_distances");
    detail::require_joint_entries(inertias, joints, "inertias");
    coupling_.resize(joints, joints);
    first_moment_.resize(joints);
    for (int i = 0; i < static_cast<int>(joints); ++i) {
      detail::require(std::isfinite(lengths(i)) && lengths(i) > 0.0, "lengths", i,
                      "positive and finite", lengths(i));
      detail::require(std::isfinite(masses(i)) && masses(i) > 0.0, "masses", i,
                      "positive and finite", masses(i));
      detail::require(std::isfinite(com_distances(i)), "com_distances", i, "finite",
                      com_distances(i));
      detail::require(std::isfinite(inertias(i)) && inertias(i) > 0.0, "inertias", i,
                      "positive and finite", inertias(i));
    }
    for (int k = 0; k < 2; ++k) {
      detail::require(std::isfinite(gravity(k)), "gravity", k, "finite", gravity(k));
    }
    precompute();
  }

  /// Defaults of the design: `lc = l / 2`, `I = m l^2 / 12`.
  static PlanarRobot uniform_rods(const Vector& lengths, const Vector& masses,
                                  const Vector2& gravity = Vector2::Zero()) {
    return PlanarRobot(lengths, masses, 0.5 * lengths,
                       (masses.array() * lengths.array().square() / 12.0).matrix(), gravity);
  }

  /// The paper's robot (docs/method.md#defaults): 4 links of 0.25 m, masses (1.0, 0.8, 0.6, 0.5)
  /// kg, uniform rods, no gravity (the arm moves in a horizontal plane).
  template <int Joints = N, typename = std::enable_if_t<Joints == 4>>
  static PlanarRobot paper() {
    static_assert(Joints == N, "PlanarRobot<N>::paper() exists for N = 4 only");
    Vector lengths = Vector::Constant(0.25);
    Vector masses;
    masses << 1.0, 0.8, 0.6, 0.5;
    return uniform_rods(lengths, masses);
  }

  /// The number of joints: N, or the parameters' length for kRuntimeJoints.
  int joint_count() const noexcept { return joint_count_of<N>(lengths_.size()); }

  const Vector& lengths() const noexcept { return lengths_; }
  const Vector& masses() const noexcept { return masses_; }
  const Vector& com_distances() const noexcept { return com_distances_; }
  const Vector& inertias() const noexcept { return inertias_; }
  const Vector2& gravity() const noexcept { return gravity_; }
  /// The constant inertia added to H(q) (kg m^2; only with has_rotor_inertia()).
  const Matrix& rotor_inertia() const noexcept { return rotor_inertia_; }
  bool has_rotor_inertia() const noexcept { return has_rotor_inertia_; }
  /// A copy whose H adds the constant `rotor_inertia` (n x n, kg m^2): motors reflected through
  /// their gears (docs/real_robot.md#the-controllers-model). Throws naming `rotor_inertia`.
  PlanarRobot with_rotor_inertia(const Matrix& rotor_inertia) const {
    detail::require_joint_inertia(rotor_inertia, joint_count(), "rotor_inertia");
    PlanarRobot out = *this;
    out.rotor_inertia_ = rotor_inertia;
    out.has_rotor_inertia_ = true;
    return out;
  }

  /// Fills every quantity of `data` at (q, dq): kinematics, J, Jdot, H, C, C dq, g. One sin/cos
  /// per joint.
  const RobotData<N>& compute(const Vector& q, const Vector& dq,
                              RobotData<N>& data) const noexcept {
    compute_kinematics(q, dq, data);
    compute_dynamics(data);
    return data;
  }

  /// What forward dynamics and the contact model need, and nothing more: the kinematics without
  /// Jdot, H, g and the Coriolis torque C dq, without the matrix C (`jacobian_dot` and
  /// `coriolis_matrix` are left as they were). The plant calls it at each of its RK4 stages.
  const RobotData<N>& compute_forward_terms(const Vector& q, const Vector& dq,
                                            RobotData<N>& data) const noexcept {
    compute_trigonometry(q, dq, data);
    return forward_terms_from_trigonometry(data);
  }

  /// compute_forward_terms() at (q, dq) for a q close to `near.joint_angles` (a workspace filled at
  /// another state): the sines and cosines of the absolute angles come from `near`'s by the
  /// angle-addition formulas, those of the offsets from their Taylor series while an offset is at
  /// most 1e-2 rad (truncation below 3e-22 relative: exact to round-off), from std::sin/cos
  /// beyond. The RK4 plant's later stages sit within h dq of the first: this removes three
  /// quarters of its sine and cosine evaluations, a third of its cost.
  const RobotData<N>& compute_forward_terms_near(const RobotData<N>& near, const Vector& q,
                                                 const Vector& dq,
                                                 RobotData<N>& data) const noexcept {
    const int n = joint_count();
    fit(data);
    data.joint_angles = q;
    data.joint_velocities = dq;
    double offset = 0.0;
    double rate = 0.0;
    for (int a = 0; a < n; ++a) {
      offset += q(a) - near.joint_angles(a);
      rate += dq(a);
      data.absolute_angles(a) = near.absolute_angles(a) + offset;
      data.absolute_rates(a) = rate;
      double sine;
      double cosine;
      small_angle_sin_cos(offset, sine, cosine);
      data.cos_absolute(a) = near.cos_absolute(a) * cosine - near.sin_absolute(a) * sine;
      data.sin_absolute(a) = near.sin_absolute(a) * cosine + near.cos_absolute(a) * sine;
    }
    relative_trigonometry(data);
    return forward_terms_from_trigonometry(data);
  }

 private:
  /// Sizes a kRuntimeJoints workspace made for another arm (or default-constructed, empty) for
  /// this one; nothing for a fixed N. No allocation: the storage is bounded.
  void fit(RobotData<N>& data) const noexcept {
    if constexpr (N == kRuntimeJoints) {
      if (data.joints() != joint_count()) data = RobotData<N>(joint_count());
    }
  }

  /// sin and cos of `angle`: Taylor polynomials (to x^7 and x^8) for |angle| <= 1e-2, else libm.
  static void small_angle_sin_cos(double angle, double& sine, double& cosine) noexcept {
    if (!(std::abs(angle) <= 1e-2)) {
      sine = std::sin(angle);
      cosine = std::cos(angle);
      return;
    }
    const double square = angle * angle;
    sine = angle * (1.0 - square / 6.0 * (1.0 - square / 20.0 * (1.0 - square / 42.0)));
    cosine =
        1.0 - square / 2.0 * (1.0 - square / 12.0 * (1.0 - square / 30.0 * (1.0 - square / 56.0)));
  }

  /// H, C dq, g, the TCP and J from the trigonometry of `data`.
  const RobotData<N>& forward_terms_from_trigonometry(RobotData<N>& data) const noexcept {
    compute_jacobian<false>(data);
    const int n = joint_count();
    Matrix absolute_mass(n, n);
    Vector absolute_coriolis_torque(n);  // F thd, with F_ab = P_ab sin(th_a - th_b) thd_b
    for (int a = 0; a < n; ++a) {
      double torque = 0.0;
      for (int b = 0; b < n; ++b) {
        absolute_mass(a, b) = coupling_(a, b) * data.cos_relative(a, b);
        torque += coupling_(a, b) * data.sin_relative(a, b) * data.absolute_rates(b) *
                  data.absolute_rates(b);
      }
      absolute_mass(a, a) += inertias_(a);
      absolute_coriolis_torque(a) = torque;
    }
    suffix_sandwich(absolute_mass, data.mass_matrix);
    if (has_rotor_inertia_) data.mass_matrix += rotor_inertia_;
    // C dq = S F S^T dq = S (F thd): suffix sums.
    double accumulated = 0.0;
    for (int j = n - 1; j >= 0; --j) {
      accumulated += absolute_coriolis_torque(j);
      data.coriolis_torque(j) = accumulated;
    }
    compute_gravity(data);
    return data;
  }

 public:
  /// Fills the kinematic part of `data` (angles, trigonometry, TCP, J, Jdot).
  void compute_kinematics(const Vector& q, const Vector& dq, RobotData<N>& data) const noexcept {
    compute_trigonometry(q, dq, data);
    compute_jacobian<true>(data);
  }

 private:
  /// Angles, rates, their sines and cosines (absolute and relative).
  void compute_trigonometry(const Vector& q, const Vector& dq, RobotData<N>& data) const noexcept {
    const int n = joint_count();
    fit(data);
    data.joint_angles = q;
    data.joint_velocities = dq;
    double angle = 0.0;
    double rate = 0.0;
    for (int a = 0; a < n; ++a) {
      angle += q(a);
      rate += dq(a);
      data.absolute_angles(a) = angle;
      data.absolute_rates(a) = rate;
      data.cos_absolute(a) = std::cos(angle);
      data.sin_absolute(a) = std::sin(angle);
    }
    relative_trigonometry(data);
  }

  /// cos(th_a - th_b) is symmetric, sin(th_a - th_b) antisymmetric: half of each, mirrored.
  static void relative_trigonometry(RobotData<N>& data) noexcept {
    const int n = data.joints();
    for (int a = 0; a < n; ++a) {
      data.cos_relative(a, a) = 1.0;
      data.sin_relative(a, a) = 0.0;
      for (int b = a + 1; b < n; ++b) {
        const double cosine = data.cos_absolute(a) * data.cos_absolute(b) +
                              data.sin_absolute(a) * data.sin_absolute(b);
        const double sine = data.sin_absolute(a) * data.cos_absolute(b) -
                            data.cos_absolute(a) * data.sin_absolute(b);
        data.cos_relative(a, b) = cosine;
        data.cos_relative(b, a) = cosine;
        data.sin_relative(a, b) = sine;
        data.sin_relative(b, a) = -sine;
      }
    }
  }

  /// TCP, J and (WithDot) Jdot from the trigonometry:
  /// J[:, j] = sum_{a>=j} l_a u_perp_a;  Jdot[:, j] = -sum_{a>=j} l_a u_a thd_a (suffix sums).
  template <bool WithDot>
  void compute_jacobian(RobotData<N>& data) const noexcept {
    const int n = joint_count();
    Vector2 column = Vector2::Zero();
    Vector2 column_dot = Vector2::Zero();
    for (int j = n - 1; j >= 0; --j) {
      const double c = data.cos_absolute(j);
      const double s = data.sin_absolute(j);
      column(0) -= lengths_(j) * s;
      column(1) += lengths_(j) * c;
      data.jacobian.col(j) = column;
      if (WithDot) {
        column_dot(0) -= lengths_(j) * c * data.absolute_rates(j);
        column_dot(1) -= lengths_(j) * s * data.absolute_rates(j);
        data.jacobian_dot.col(j) = column_dot;
      }
    }
    // The TCP is the first column's lever arm: x = (J_1y, -J_1x).
    data.tcp_position(0) = column(1);
    data.tcp_position(1) = -column(0);
  }

  /// g_j = -sum_{a>=j} G_a (u_perp_a . g_vec)
  void compute_gravity(RobotData<N>& data) const noexcept {
    const int n = joint_count();
    double accumulated = 0.0;
    for (int j = n - 1; j >= 0; --j) {
      const double perp_dot_gravity =
          -data.sin_absolute(j) * gravity_(0) + data.cos_absolute(j) * gravity_(1);
      accumulated -= first_moment_(j) * perp_dot_gravity;
      data.gravity_torque(j) = accumulated;
    }
  }

 public:
  /// Fills H, C and g of `data` from its kinematic part (call compute_kinematics first).
  void compute_dynamics(RobotData<N>& data) const noexcept {
    // E (absolute-angle mass matrix) and F (absolute-angle Christoffel matrix), then the suffix
    // sums H = S E S^T, C = S F S^T.
    const int n = joint_count();
    Matrix absolute_mass(n, n);
    Matrix absolute_coriolis(n, n);
    for (int b = 0; b < n; ++b) {
      for (int a = 0; a < n; ++a) {
        absolute_mass(a, b) = coupling_(a, b) * data.cos_relative(a, b);
        absolute_coriolis(a, b) =
            coupling_(a, b) * data.sin_relative(a, b) * data.absolute_rates(b);
      }
      absolute_mass(b, b) += inertias_(b);
    }
    suffix_sandwich(absolute_mass, data.mass_matrix);
    if (has_rotor_inertia_) data.mass_matrix += rotor_inertia_;
    suffix_sandwich(absolute_coriolis, data.coriolis_matrix);
    data.coriolis_torque.noalias() = data.coriolis_matrix * data.joint_velocities;
    compute_gravity(data);
  }

  // ---- Convenience functions (each computes what it needs; fixed size, no allocation). ----

  /// TCP position x(q) (m), shape (2,).
  Vector2 tcp_position(const Vector& q) const noexcept {
    const int n = joint_count();
    Vector2 position = Vector2::Zero();
    double angle = 0.0;
    for (int a = 0; a < n; ++a) {
      angle += q(a);
      position(0) += lengths_(a) * std::cos(angle);
      position(1) += lengths_(a) * std::sin(angle);
    }
    return position;
  }

  /// Base, joints and TCP positions (m), shape (N + 1, 2); row 0 is the base at the origin.
  JointPositions joint_positions(const Vector& q) const noexcept {
    const int n = joint_count();
    JointPositions positions(n + 1, 2);
    positions.row(0).setZero();
    double angle = 0.0;
    for (int a = 0; a < n; ++a) {
      angle += q(a);
      positions(a + 1, 0) = positions(a, 0) + lengths_(a) * std::cos(angle);
      positions(a + 1, 1) = positions(a, 1) + lengths_(a) * std::sin(angle);
    }
    return positions;
  }

  /// Jacobian (2 x N, m/rad) of the material point at signed distance `distance` (m) along link
  /// `link` (0-based). Columns beyond `link` are zero. `link` outside [0, N) gives a zero matrix.
  Jacobian point_jacobian(const Vector& q, int link, double distance) const noexcept {
    Vector cos_abs(joint_count());
    Vector sin_abs(joint_count());
    absolute_trig(q, cos_abs, sin_abs);
    return point_jacobian_from_trig(cos_abs, sin_abs, link, distance);
  }

  /// point_jacobian() from precomputed cos/sin of the absolute angles (e.g. RobotData's).
  Jacobian point_jacobian_from_trig(const Vector& cos_abs, const Vector& sin_abs, int link,
                                    double distance) const noexcept {
    const int n = joint_count();
    Jacobian jac = Jacobian::Zero(kTaskDim, n);
    if (link < 0 || link >= n) return jac;
    Vector2 column = Vector2::Zero();
    for (int j = link; j >= 0; --j) {
      const double effective = (j == link) ? distance : lengths_(j);
      column(0) -= effective * sin_abs(j);
      column(1) += effective * cos_abs(j);
      jac.col(j) = column;
    }
    return jac;
  }

  /// TCP Jacobian J(q) (2 x N, m/rad), paper eq. (1).
  Jacobian jacobian(const Vector& q) const noexcept {
    RobotData<N> data(joint_count());
    compute_kinematics(q, Vector::Zero(joint_count()), data);
    return data.jacobian;
  }

  /// Time derivative of the TCP Jacobian along dq (2 x N).
  Jacobian jacobian_dot(const Vector& q, const Vector& dq) const noexcept {
    RobotData<N> data(joint_count());
    compute_kinematics(q, dq, data);
    return data.jacobian_dot;
  }

  /// Partial derivative dJ/dq_k (2 x N): `dJ/dq_k[:, j] = -sum_{a >= max(j, k)} l_a u_a`.
  Jacobian jacobian_derivative(const Vector& q, int k) const noexcept {
    Vector cos_abs(joint_count());
    Vector sin_abs(joint_count());
    absolute_trig(q, cos_abs, sin_abs);
    return jacobian_derivative_from_trig(cos_abs, sin_abs, k);
  }

  /// All partial derivatives dJ/dq_k, k = 0..N-1 (the first joint_count() entries for
  /// kRuntimeJoints).
  std::array<Jacobian, max_joints<N>> jacobian_derivatives(const Vector& q) const noexcept {
    const int n = joint_count();
    Vector cos_abs(joint_count());
    Vector sin_abs(joint_count());
    absolute_trig(q, cos_abs, sin_abs);
    std::array<Jacobian, max_joints<N>> derivatives;
    for (int k = 0; k < n; ++k) {
      derivatives[static_cast<std::size_t>(k)] = jacobian_derivative_from_trig(cos_abs, sin_abs, k);
    }
    return derivatives;
  }

  /// dJ/dq_k from precomputed cos/sin of the absolute angles.
  Jacobian jacobian_derivative_from_trig(const Vector& cos_abs, const Vector& sin_abs,
                                         int k) const noexcept {
    const int n = joint_count();
    Jacobian derivative = Jacobian::Zero(kTaskDim, n);
    Vector2 tail = Vector2::Zero();
    for (int j = n - 1; j >= 0; --j) {
      if (j >= k) {
        tail(0) -= lengths_(j) * cos_abs(j);
        tail(1) -= lengths_(j) * sin_abs(j);
      }
      derivative.col(j) = tail;
    }
    return derivative;
  }

  /// Joint-space inertia H(q) (N x N, kg m^2), symmetric positive definite.
  Matrix mass_matrix(const Vector& q) const noexcept { return at_rest(q).mass_matrix; }

  /// Christoffel Coriolis/centrifugal matrix C(q, dq) (N x N): `Hdot = C + C^T`.
  Matrix coriolis_matrix(const Vector& q, const Vector& dq) const noexcept {
    RobotData<N> data(joint_count());
    compute(q, dq, data);
    return data.coriolis_matrix;
  }

  /// Gravity torque g(q) (N m), `g = -sum_i m_i Jc_i^T g_vec`.
  Vector gravity_torque(const Vector& q) const noexcept { return at_rest(q).gravity_torque; }

  /// compute() at (q, 0), in a new workspace.
  RobotData<N> at_rest(const Vector& q) const noexcept {
    RobotData<N> data(joint_count());
    compute(q, Vector::Zero(joint_count()), data);
    return data;
  }

  /// Forward dynamics `qdd = H^-1 (tau - C dq - g)` (paper eq. 9 without contacts), rad/s^2.
  Vector forward_dynamics(const Vector& q, const Vector& dq, const Vector& tau) const noexcept {
    RobotData<N> data(joint_count());
    compute(q, dq, data);
    return forward_dynamics(data, tau);
  }

  /// Forward dynamics from a workspace filled by compute() or compute_forward_terms(); NaN where
  /// H is not positive definite (never, for a validated robot and a finite state).
  Vector forward_dynamics(const RobotData<N>& data, const Vector& tau) const noexcept {
    Cholesky<N> factor;
    if (!factor.compute(data.mass_matrix)) {
      return Vector::Constant(joint_count(), std::numeric_limits<double>::quiet_NaN());
    }
    Vector acceleration = tau - data.coriolis_torque - data.gravity_torque;
    factor.solve_in_place(acceleration);
    return acceleration;
  }

  /// Kinetic energy `1/2 dq^T H dq` (J).
  double kinetic_energy(const Vector& q, const Vector& dq) const noexcept {
    return 0.5 * dq.dot(mass_matrix(q) * dq);
  }

  /// Potential energy `-sum_i m_i g_vec . p_ci` (J), zero without gravity.
  double potential_energy(const Vector& q) const noexcept {
    const int n = joint_count();
    double energy = 0.0;
    double angle = 0.0;
    Vector2 joint = Vector2::Zero();
    for (int i = 0; i < n; ++i) {
      angle += q(i);
      const Vector2 direction(std::cos(angle), std::sin(angle));
      const Vector2 centre = joint + com_distances_(i) * direction;
      energy -= masses_(i) * gravity_.dot(centre);
      joint += lengths_(i) * direction;
    }
    return energy;
  }

 private:
  void absolute_trig(const Vector& q, Vector& cos_abs, Vector& sin_abs) const noexcept {
    const int n = joint_count();
    double angle = 0.0;
    for (int a = 0; a < n; ++a) {
      angle += q(a);
      cos_abs(a) = std::cos(angle);
      sin_abs(a) = std::sin(angle);
    }
  }

  /// out = S in S^T with S upper-triangular ones: out_jk = sum_{a>=j, b>=k} in_ab.
  static void suffix_sandwich(const Matrix& in, Matrix& out) noexcept {
    const int n = joint_count_of<N>(in.rows());
    Matrix rows(n, n);
    for (int b = 0; b < n; ++b) {
      double sum = 0.0;
      for (int a = n - 1; a >= 0; --a) {
        sum += in(a, b);
        rows(a, b) = sum;
      }
    }
    for (int j = 0; j < n; ++j) {
      double sum = 0.0;
      for (int k = n - 1; k >= 0; --k) {
        sum += rows(j, k);
        out(j, k) = sum;
      }
    }
  }

  void precompute() noexcept {
    // Effective length of joint-axis-to-point segment a for the centre of mass of link i.
    auto effective = [this](int i, int a) {
      if (a < i) return lengths_(a);
      if (a == i) return com_distances_(i);
      return 0.0;
    };
    const int n = joint_count();
    for (int a = 0; a < n; ++a) {
      double moment = 0.0;
      for (int i = a; i < n; ++i) moment += masses_(i) * effective(i, a);
      first_moment_(a) = moment;
      for (int b = 0; b < n; ++b) {
        double coupling = 0.0;
        for (int i = std::max(a, b); i < n; ++i) {
          coupling += masses_(i) * effective(i, a) * effective(i, b);
        }
        coupling_(a, b) = coupling;
      }
    }
  }

  Vector lengths_;
  Vector masses_;
  Vector com_distances_;
  Vector inertias_;
  Vector2 gravity_;
  Matrix coupling_;      ///< P_ab = sum_{i >= max(a,b)} m_i L^i_a L^i_b (kg m^2)
  Vector first_moment_;  ///< G_a = sum_{i >= a} m_i L^i_a (kg m)
  Matrix rotor_inertia_ = Matrix::Zero(max_joints<N>, max_joints<N>);  ///< added to H (kg m^2)
  bool has_rotor_inertia_ = false;
};

}  // namespace nsforce
