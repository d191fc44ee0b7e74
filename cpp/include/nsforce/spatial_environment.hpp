// nsforce: the environment of a spatial arm that the controller does not know: a table touched at
// the TCP and infinite cylinders (poles) that may touch any link, penalty contacts generalising
// the planar wall and bars of environment.hpp (docs/method.md#the-spatial-environment).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "nsforce/spatial_algebra.hpp"
#include "nsforce/spatial_joint.hpp"
#include "nsforce/spatial_robot.hpp"
#include "nsforce/spatial_robot_data.hpp"
#include "nsforce/types.hpp"
#include "nsforce/validation.hpp"

namespace nsforce {

/// A plane touched at the TCP: the free side is the one its normal points to. The TCP carries a
/// sphere of radius `tip_radius` (SpatialEnvironment); with `pen = tip_radius - n . (p_tcp -
/// point) > 0`, the normal force is `fn = max(0, k pen - b n . v_c)` on the robot along +n, and an
/// optional friction `f_t = -mu fn tanh(|v_t| / v_eps) v_t / |v_t|` (zero where `v_t = 0`), v_c
/// the velocity of the sphere's contact point `p_tcp - tip_radius n` and v_t its part
/// perpendicular to n.
struct Table {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< a point on the plane (m)
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward (free side); any non-zero length
  double stiffness = 1e4;                             ///< N/m
  double damping = 20.0;                              ///< N s/m
  double friction = 0.0;                              ///< mu (dimensionless)
  double v_eps = 1e-3;                                ///< m/s, smoothing of the friction direction

  /// Throws std::invalid_argument naming the field (`<name>.normal[2]`, `<name>.stiffness`) and
  /// the value. The normal need not be unit: SpatialEnvironment stores it normalised.
  void validate(const std::string& name = "table") const {
    detail::require_finite_vector(point, detail::field_name(name, "point"));
    detail::require_finite_vector(normal, detail::field_name(name, "normal"));
    detail::require_text(normal.squaredNorm() > 0.0, detail::field_name(name, "normal"), "non-zero",
                         "(0, 0, 0)");
    detail::require(detail::is_non_negative_finite(stiffness),
                    detail::field_name(name, "stiffness"), -1, "finite and non-negative",
                    stiffness);
    detail::require(detail::is_non_negative_finite(damping), detail::field_name(name, "damping"),
                    -1, "finite and non-negative", damping);
    detail::require(detail::is_non_negative_finite(friction), detail::field_name(name, "friction"),
                    -1, "finite and non-negative", friction);
    detail::require(detail::is_positive_finite(v_eps), detail::field_name(name, "v_eps"), -1,
                    "positive and finite", v_eps);
  }
};

/// An infinite cylinder (an obstacle the controller does not know), touched by any link's capsule
/// at the capsule segment's point closest to the axis; where `pen = radius + link radius - dist >
/// 0`, `fn = max(0, k pen - b n . v_c)` on the robot along the outward normal n (from the axis to
/// the point, perpendicular to the axis), v_c the velocity of that point of the link.
struct Pole {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< a point on the axis (m)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< direction; any non-zero length
  double radius = 0.02;                             ///< m
  double stiffness = 2e4;                           ///< N/m
  double damping = 20.0;                            ///< N s/m

  /// Throws std::invalid_argument naming the field (`<name>.radius`, `<name>.axis[0]`) and the
  /// value. SpatialEnvironment validates pole i as `poles[i]` and stores its axis normalised.
  void validate(const std::string& name = "pole") const {
    detail::require_finite_vector(point, detail::field_name(name, "point"));
    detail::require_finite_vector(axis, detail::field_name(name, "axis"));
    detail::require_text(axis.squaredNorm() > 0.0, detail::field_name(name, "axis"), "non-zero",
                         "(0, 0, 0)");
    detail::require(detail::is_positive_finite(radius), detail::field_name(name, "radius"), -1,
                    "positive and finite", radius);
    detail::require(detail::is_non_negative_finite(stiffness),
                    detail::field_name(name, "stiffness"), -1, "finite and non-negative",
                    stiffness);
    detail::require(detail::is_non_negative_finite(damping), detail::field_name(name, "damping"),
                    -1, "finite and non-negative", damping);
  }
};

/// One pole-link contact of an evaluation: where the pole's surface overlaps a link's capsule
/// (`penetration > 0`; `force` may still be zero when the link leaves the pole fast).
struct SpatialLinkContact {
  int pole = -1;                                     ///< index into SpatialEnvironment::poles()
  int link = -1;                                     ///< the link (moves with joint `link`)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< on the capsule's segment (m)
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< unit, from the axis to `point`
  double penetration = 0.0;                          ///< m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the robot at `point` (N)
};

/// Contact forces at one state. Sized once for an environment (SpatialEnvironment::make_forces);
/// evaluate() never reallocates.
template <int N>
struct SpatialContactForces {
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  /// tau_E = sum_c J_c^T f_c (N m), f_c the force on the robot at contact point c.
  VectorN<N> joint_torque = VectorN<N>::Zero(default_joints<N>);
  /// What the TCP exerts ON the table, (force (N); moment about the TCP (N m)), world axes: what a
  /// wrist force/torque sensor at the TCP reads (the sign of the planar ContactForces::tcp_force).
  Vector6 tcp_wrench = Vector6::Zero();
  /// The TCP sphere's contact point with the table, `p_tcp - tip_radius n` (m; valid while
  /// `table_penetration > 0`).
  Eigen::Vector3d table_point = Eigen::Vector3d::Zero();
  double table_penetration = 0.0;                        ///< m, > 0 in contact
  Eigen::Vector3d pole_force = Eigen::Vector3d::Zero();  ///< sum over the poles, on the robot (N)
  std::vector<Eigen::Vector3d> pole_forces;              ///< force on the robot from each pole (N)
  /// The pole-link contacts, the first `link_contact_count` entries (capacity: poles x links).
  std::vector<SpatialLinkContact> link_contacts;
  std::size_t link_contact_count = 0;
  bool table_contact = false;  ///< the table's normal force is positive
  bool pole_contact = false;   ///< some pole's normal force on some link is positive
  /// The robot's joint count differs from the environment's link radii (with poles), or these
  /// forces were not made for this environment: nothing was evaluated, every force is zero.
  bool size_mismatch = false;

  SpatialContactForces() = default;
  /// Zeros for `pole_count` poles, room for `pole_count x link_count` link contacts, and an arm of
  /// `joints` joints (N, or its count for kRuntimeJoints).
  SpatialContactForces(std::size_t pole_count, std::size_t link_count,
                       int joints = default_joints<N>)
      : joint_torque(VectorN<N>::Zero(joints)),
        pole_forces(pole_count, Eigen::Vector3d::Zero()),
        link_contacts(pole_count * link_count) {}
};

namespace spatial {

/// The parameter s in [0, 1] of the point `a + s (b - a)` of the segment [a, b] closest to the
/// line through `c` along the unit `u` (m; dimensionless s). The distance to the line is convex in
/// s, so the unconstrained minimiser clamped to [0, 1] is the constrained one. A segment parallel
/// to the line (within 1e-9 rad), whose points are all equally far, gives its midpoint, s = 1/2;
/// a zero-length segment gives 0.
inline double segment_line_closest(const Vector3& a, const Vector3& b, const Vector3& c,
                                   const Vector3& u) noexcept {
  const Vector3 d = b - a;
  const Vector3 w = a - c;
  const Vector3 d_perp = d - u * u.dot(d);  // components perpendicular to the line
  const Vector3 w_perp = w - u * u.dot(w);
  const double length2 = d.squaredNorm();
  const double perp2 = d_perp.squaredNorm();
  if (!(length2 > 0.0)) return 0.0;
  if (perp2 <= 1e-18 * length2) return 0.5;
  return std::clamp(-w_perp.dot(d_perp) / perp2, 0.0, 1.0);
}

/// A unit vector perpendicular to the unit `u` (any one, chosen from u's smallest component).
inline Vector3 any_perpendicular(const Vector3& u) noexcept {
  Eigen::Index smallest = 0;
  u.cwiseAbs().minCoeff(&smallest);
  const Vector3 p = cross(u, Vector3::Unit(smallest));
  return p / p.norm();
}

}  // namespace spatial

/// The velocity (m/s) of the point `point` (m, world) carried by link `link` of the arm whose
/// state `data` holds (after forward_kinematics and forward_velocities): `sum_{j <= link} (z_j x
/// (point - p_j)) dq_j`, i.e. the point Jacobian's columns `z_j x (point - p_j)` for `j <= link`
/// and zero after, applied to dq.
template <int N>
Eigen::Vector3d link_point_velocity(const SpatialRobotData<N>& data, int link,
                                    const Eigen::Vector3d& point) noexcept {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  for (int j = 0; j <= link; ++j) {
    const auto k = static_cast<std::size_t>(j);
    velocity += spatial::cross(data.axes[k], point - data.origins[k]) * data.joint_velocities(j);
  }
  return velocity;
}

/// Adds J_c^T force (N m) to `torque`, J_c the Jacobian of the point `point` (m, world) carried by
/// link `link`: joint j <= link gains `z_j . ((point - p_j) x force)`, the later joints nothing.
template <int N>
void add_link_point_torque(const SpatialRobotData<N>& data, int link, const Eigen::Vector3d& point,
                           const Eigen::Vector3d& force, VectorN<N>& torque) noexcept {
  for (int j = 0; j <= link; ++j) {
    const auto k = static_cast<std::size_t>(j);
    torque(j) += data.axes[k].dot(spatial::cross(point - data.origins[k], force));
  }
}

/// The table (optional) and any number of poles, with the arm's collision shapes: link i is a
/// capsule of radius `link_radii[i]` around the segment from joint origin i to joint origin i + 1
/// (the last link's to the TCP), and the TCP carries a sphere of radius `tip_radius`. Configured
/// once (validated, throws std::invalid_argument naming the field); evaluate() is noexcept and
/// allocation-free. docs/method.md#the-spatial-environment states the laws and the rules.
class SpatialEnvironment {
 public:
  /// Two joint origins closer than this (m) are one point: the link between them is a sphere; a
  /// segment's closest point this close to an end is at that end.
  static constexpr double kCoincident = 1e-9;

  SpatialEnvironment() = default;
  /// `link_radii` (m) has one entry per joint of the arms it will be evaluated with (it may be
  /// empty without poles). Throws std::invalid_argument naming the field: `table.normal`,
  /// `tip_radius`, `link_radii[3]`, `poles[1].radius`, ...
  SpatialEnvironment(bool has_table, const Table& table, double tip_radius,
                     std::vector<double> link_radii, std::vector<Pole> poles)
      : has_table_(has_table),
        table_(table),
        tip_radius_(tip_radius),
        link_radii_(std::move(link_radii)),
        poles_(std::move(poles)) {
    if (has_table_) {
      table_.validate("table");
      table_.normal.normalize();
    }
    detail::require(detail::is_non_negative_finite(tip_radius_), "tip_radius", -1,
                    "finite and non-negative", tip_radius_);
    for (std::size_t i = 0; i < link_radii_.size(); ++i) {
      detail::require(detail::is_non_negative_finite(link_radii_[i]), "link_radii",
                      static_cast<int>(i), "finite and non-negative", link_radii_[i]);
    }
    for (std::size_t i = 0; i < poles_.size(); ++i) {
      poles_[i].validate("poles[" + std::to_string(i) + "]");
      poles_[i].axis.normalize();
    }
  }

  bool has_table() const noexcept { return has_table_; }
  /// The table as given, its normal normalised.
  const Table& table() const noexcept { return table_; }
  double tip_radius() const noexcept { return tip_radius_; }
  const std::vector<double>& link_radii() const noexcept { return link_radii_; }
  /// The poles as given, their axes normalised.
  const std::vector<Pole>& poles() const noexcept { return poles_; }

  /// SpatialContactForces sized for this environment and an arm of `joints` joints.
  template <int N>
  SpatialContactForces<N> make_forces(int joints = default_joints<N>) const {
    return SpatialContactForces<N>(poles_.size(), link_radii_.size(), joints);
  }

  /// Contact forces at the state in `data` (after compute() or compute_forward_terms() of
  /// `robot`). `forces` must come from make_forces() of this environment; if it does not, or the
  /// robot's joint count differs from link_radii() while there are poles, every force is zero and
  /// `forces.size_mismatch` is set.
  template <int N>
  void evaluate(const SpatialRobot<N>& robot, const SpatialRobotData<N>& data,
                SpatialContactForces<N>& forces) const noexcept {
    const int joints = robot.joint_count();
    forces.joint_torque.setZero(joints);
    forces.tcp_wrench.setZero();
    forces.table_point.setZero();
    forces.table_penetration = 0.0;
    forces.pole_force.setZero();
    for (Eigen::Vector3d& f : forces.pole_forces) f.setZero();
    forces.link_contact_count = 0;
    forces.table_contact = false;
    forces.pole_contact = false;
    forces.size_mismatch =
        (!poles_.empty() && link_radii_.size() != static_cast<std::size_t>(joints)) ||
        forces.pole_forces.size() != poles_.size() ||
        forces.link_contacts.size() < poles_.size() * link_radii_.size() || data.joints() != joints;
    if (forces.size_mismatch) return;
    if (has_table_) evaluate_table(data, forces);
    for (std::size_t index = 0; index < poles_.size(); ++index) {
      evaluate_pole(data, static_cast<int>(index), joints, forces);
    }
  }

 private:
  /// The table at the TCP sphere (docs/method.md#the-spatial-environment).
  template <int N>
  void evaluate_table(const SpatialRobotData<N>& data,
                      SpatialContactForces<N>& forces) const noexcept {
    const Eigen::Vector3d& n = table_.normal;
    const double penetration = tip_radius_ - n.dot(data.tcp_position - table_.point);
    if (!(penetration > 0.0)) return;
    const Eigen::Vector3d lever = -tip_radius_ * n;  // contact point - TCP (m)
    const Eigen::Matrix<double, 6, 1> twist = data.jacobian * data.joint_velocities;
    const Eigen::Vector3d velocity =  // of the contact point (m/s)
        twist.template head<3>() + spatial::cross(twist.template tail<3>(), lever);
    const double normal =
        std::max(0.0, table_.stiffness * penetration - table_.damping * n.dot(velocity));
    Eigen::Vector3d on_robot = normal * n;
    // (tanh is the dearest operation of the contact model: skipped without friction.)
    if (table_.friction != 0.0) {
      const Eigen::Vector3d tangential = velocity - n * n.dot(velocity);
      const double speed = tangential.norm();
      if (speed > 0.0) {
        on_robot -=
            (table_.friction * normal * std::tanh(speed / table_.v_eps) / speed) * tangential;
      }
    }
    Eigen::Matrix<double, 6, 1> wrench;  // on the robot, about the TCP
    wrench.template head<3>() = on_robot;
    wrench.template tail<3>() = spatial::cross(lever, on_robot);
    forces.joint_torque.noalias() += data.jacobian.transpose() * wrench;
    forces.tcp_wrench = -wrench;
    forces.table_point = data.tcp_position + lever;
    forces.table_penetration = penetration;
    forces.table_contact = normal > 0.0;
  }

  /// The end of link `link`'s segment: joint origin link + 1, or the TCP for the last link.
  template <int N>
  static const Eigen::Vector3d& segment_end(const SpatialRobotData<N>& data, int link,
                                            int joints) noexcept {
    return link + 1 < joints ? data.origins[static_cast<std::size_t>(link + 1)] : data.tcp_position;
  }

  /// Whether joint origins `a` and `a + 1` (a + 1 < joints) are one point.
  template <int N>
  static bool coincide(const SpatialRobotData<N>& data, int a) noexcept {
    const auto k = static_cast<std::size_t>(a);
    return (data.origins[k + 1] - data.origins[k]).squaredNorm() <= kCoincident * kCoincident;
  }

  /// The shared point (the range first..last of consecutive coincident joint origins, 1 <= first
  /// <= last < joints) that joint origin `origin` (1 <= origin < joints) belongs to. The links
  /// meeting there are first - 1 (at its end), first..last - 1 (spheres) and last (at its start).
  template <int N>
  static std::pair<int, int> cluster(const SpatialRobotData<N>& data, int origin,
                                     int joints) noexcept {
    int first = origin;
    while (first > 1 && coincide(data, first - 1)) --first;
    int last = origin;
    while (last + 1 < joints && coincide(data, last)) ++last;
    return {first, last};
  }

  /// Pole `index` against every link capsule, with the shared-point rule: of the links whose
  /// closest points are one shared joint origin, only the one of largest radius (the deepest
  /// penetration there; the earliest on a tie) has a contact
  /// (docs/method.md#the-spatial-environment).
  template <int N>
  void evaluate_pole(const SpatialRobotData<N>& data, int index, int joints,
                     SpatialContactForces<N>& forces) const noexcept {
    const Pole& pole = poles_[static_cast<std::size_t>(index)];
    // The closest point of each link's segment: its parameter, and where it sits. A zero-length
    // link (a sphere) sits at both its ends. The start of link 0 is the base's own point, the end
    // of the last link the TCP: neither is shared.
    std::array<double, SpatialRobotData<N>::kStorage> along{};
    std::array<bool, SpatialRobotData<N>::kStorage> at_start{};
    std::array<bool, SpatialRobotData<N>::kStorage> at_end{};
    for (int link = 0; link < joints; ++link) {
      const auto k = static_cast<std::size_t>(link);
      const Eigen::Vector3d& start = data.origins[k];
      const Eigen::Vector3d& end = segment_end(data, link, joints);
      const double length = (end - start).norm();
      const bool sphere = length <= kCoincident;
      double s = sphere ? 0.0 : spatial::segment_line_closest(start, end, pole.point, pole.axis);
      // Within kCoincident of an end is at that end: a closest point that round-off moved off a
      // shared origin must still meet the rule there (the distance changes by O(kCoincident^2)).
      if (s * length <= kCoincident) {
        s = 0.0;
      } else if ((1.0 - s) * length <= kCoincident) {
        s = 1.0;
      }
      along[k] = s;
      at_start[k] = link > 0 && (sphere || along[k] <= 0.0);
      at_end[k] = link + 1 < joints && (sphere || along[k] >= 1.0);
    }
    Eigen::Vector3d total = Eigen::Vector3d::Zero();
    for (int link = 0; link < joints; ++link) {
      const auto k = static_cast<std::size_t>(link);
      if (at_start[k] || at_end[k]) {
        const std::pair<int, int> shared = cluster(data, at_start[k] ? link : link + 1, joints);
        if (deepest(shared.first, shared.second, at_start, at_end) != link) continue;
      }
      const Eigen::Vector3d& start = data.origins[k];
      const Eigen::Vector3d& end = segment_end(data, link, joints);
      const Eigen::Vector3d point = start + along[k] * (end - start);
      const Eigen::Vector3d from_axis = point - pole.point;
      const Eigen::Vector3d offset = from_axis - pole.axis * pole.axis.dot(from_axis);
      const double distance = offset.norm();
      const double penetration = pole.radius + link_radii_[k] - distance;
      if (!(penetration > 0.0)) continue;
      Eigen::Vector3d normal;
      if (distance >= 1e-12) {
        normal = offset / distance;
      } else {  // the segment crosses the axis: push it off sideways
        const Eigen::Vector3d side = spatial::cross(pole.axis, end - start);
        normal = side.squaredNorm() > 1e-24 ? Eigen::Vector3d(side / side.norm())
                                            : spatial::any_perpendicular(pole.axis);
      }
      const Eigen::Vector3d velocity = link_point_velocity(data, link, point);
      const double magnitude =
          std::max(0.0, pole.stiffness * penetration - pole.damping * normal.dot(velocity));
      const Eigen::Vector3d on_robot = magnitude * normal;
      add_link_point_torque(data, link, point, on_robot, forces.joint_torque);
      total += on_robot;
      if (magnitude > 0.0) forces.pole_contact = true;
      SpatialLinkContact& contact = forces.link_contacts[forces.link_contact_count++];
      contact.pole = index;
      contact.link = link;
      contact.point = point;
      contact.normal = normal;
      contact.penetration = penetration;
      contact.force = on_robot;
    }
    forces.pole_forces[static_cast<std::size_t>(index)] = total;
    forces.pole_force += total;
  }

  /// Of the links whose closest points are the shared point first..last (see cluster()), the one
  /// of largest radius, the earliest on a tie.
  template <std::size_t S>
  int deepest(int first, int last, const std::array<bool, S>& at_start,
              const std::array<bool, S>& at_end) const noexcept {
    int best = -1;
    const auto consider = [&](int link) {
      if (best < 0 || link_radii_[static_cast<std::size_t>(link)] >
                          link_radii_[static_cast<std::size_t>(best)]) {
        best = link;
      }
    };
    if (at_end[static_cast<std::size_t>(first - 1)]) consider(first - 1);
    for (int link = first; link < last; ++link) consider(link);  // spheres
    if (at_start[static_cast<std::size_t>(last)]) consider(last);
    return best;
  }

  bool has_table_ = false;
  Table table_{};
  double tip_radius_ = 0.0;
  std::vector<double> link_radii_{};
  std::vector<Pole> poles_{};
};

}  // namespace nsforce
