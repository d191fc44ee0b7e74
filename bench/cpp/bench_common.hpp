// nsforce benchmarks: what the nsforce side hands to the peers (Pinocchio, MuJoCo).
//
// Plain fixed-size Eigen data only, so the peer translation units include neither each other nor
// nsforce: the arm's parameters, the law's settings, the benchmark states and, per state, the
// values nsforce computed there (for the agreement check).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "timing.hpp"

namespace nsforce_bench {

constexpr int kJoints = 4;
using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Matrix<double, kJoints, 1>;
using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix<double, kJoints, kJoints>;
using Mat24 = Eigen::Matrix<double, 2, kJoints>;

/// A planar chain of revolute-z joints: link i has length l_i, mass m_i, centre of mass at lc_i
/// along the link, rotational inertia I_i about it (about z); in-plane gravity (m/s^2).
struct ArmParameters {
  Vec4 lengths = Vec4::Zero();
  Vec4 masses = Vec4::Zero();
  Vec4 com_distances = Vec4::Zero();
  Vec4 inertias = Vec4::Zero();
  Vec2 gravity = Vec2::Zero();
};

/// Everything the paper's law needs beyond the model (docs/method.md#defaults defaults).
struct LawSettings {
  Mat2 kp = Mat2::Zero();
  Mat2 kv = Mat2::Zero();
  Mat2 kf = Mat2::Zero();
  double kn = 0.0;
  double torque_weight = 0.0;           ///< w_tau
  double manipulability_weight = 0.0;   ///< w_man
  double step = 0.0;                    ///< k_o
  Vec2 secondary_force = Vec2::Zero();  ///< F of the torque cost (= F_d)
  double osc_damping = 0.0;             ///< joint damping of the basic OSC's null space (N m s/rad)
};

/// The task reference and the measured force at one state.
struct LawInput {
  Vec2 position = Vec2::Zero();
  Vec2 velocity = Vec2::Zero();
  Vec2 acceleration = Vec2::Zero();
  Vec2 force = Vec2::Zero();           ///< F_d
  Vec2 measured_force = Vec2::Zero();  ///< F_E
};

/// One benchmark state: (q, dq), a joint torque (plant and forward dynamics) and the law's input.
struct State {
  Vec4 q = Vec4::Zero();
  Vec4 dq = Vec4::Zero();
  Vec4 tau = Vec4::Zero();
  LawInput input{};
};

/// What nsforce computed at one state (the reference of the agreement check).
struct Expected {
  Mat4 mass_matrix = Mat4::Zero();
  Mat4 coriolis_matrix = Mat4::Zero();
  Mat4 mass_matrix_dot = Mat4::Zero();  ///< C + C^T
  Vec4 coriolis_times_dq = Vec4::Zero();
  Vec4 gravity_torque = Vec4::Zero();
  Mat24 jacobian = Mat24::Zero();
  Mat24 jacobian_dot = Mat24::Zero();
  Vec2 jacobian_dot_times_dq = Vec2::Zero();
  Vec2 tcp_position = Vec2::Zero();
  std::array<Mat24, kJoints> jacobian_derivatives{};  ///< dJ/dq_k
  Vec4 forward_dynamics = Vec4::Zero();               ///< qdd at (q, dq, tau)
  Vec4 full_torque = Vec4::Zero();                    ///< Controller::step torque
  Vec4 null_space_velocity = Vec4::Zero();            ///< phid
  Vec4 null_space_acceleration = Vec4::Zero();        ///< phidd
  Vec4 osc_torque = Vec4::Zero();                     ///< basic operational-space step
  Vec4 next_q = Vec4::Zero();                         ///< contact-free RK4 step from (q, dq, tau)
  Vec4 next_dq = Vec4::Zero();
};

/// One arm (the paper's, or a variant) with its states and nsforce's values there.
struct ModelCase {
  std::string label;  ///< "paper" (benchmarked) or a variant checked for agreement only
  ArmParameters arm{};
  std::vector<State> states;
  std::vector<Expected> expected;
};

/// Shared with the peers: case 0 is the paper's arm, whose states the benchmarks cycle through.
struct PeerContext {
  std::vector<ModelCase> cases;
  LawSettings law{};
  double plant_dt = 0.0;
  std::size_t state_mask = 0;  ///< states.size() - 1 (a power of two)
};

// ---- Agreement check
// ------------------------------------------------------------------------------

/// Norm-wise relative difference |a - b| / max(|a|, |b|) (Frobenius), 0 when both are zero.
template <typename A, typename B>
double relative_difference(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  const double scale = std::max(a.norm(), b.norm());
  const double difference = (a - b).norm();
  if (scale == 0.0) return difference;
  return difference / scale;
}

/// Largest discrepancy per (quantity, peer) over the states, and whether it is gated.
class Agreement {
 public:
  struct Entry {
    std::string quantity;
    std::string peer;
    std::string model;
    double worst = 0.0;
    int worst_state = -1;
    int states = 0;
    bool gated = true;
    std::string note;
  };

  void record(const std::string& quantity, const std::string& peer, const std::string& model,
              int state, double discrepancy, bool gated = true, const std::string& note = "") {
    for (Entry& e : entries_) {
      if (e.quantity == quantity && e.peer == peer && e.model == model) {
        ++e.states;
        if (!(discrepancy <= e.worst)) {  // NaN counts as worst
          e.worst = discrepancy;
          e.worst_state = state;
        }
        return;
      }
    }
    Entry e{quantity, peer, model, discrepancy, state, 1, gated, note};
    entries_.push_back(e);
  }

  bool passed(double tolerance) const {
    for (const Entry& e : entries_) {
      if (e.gated && !(e.worst <= tolerance)) return false;
    }
    return true;
  }

  const std::vector<Entry>& entries() const noexcept { return entries_; }

  void print(std::ostream& out, double tolerance) const {
    out << "\nAgreement check (norm-wise relative |a - b| / max(|a|, |b|), worst over the states; "
           "gate "
        << tolerance << ")\n";
    out << std::left << std::setw(44) << "quantity" << std::setw(11) << "peer" << std::setw(9)
        << "model" << std::right << std::setw(8) << "states" << std::setw(13) << "worst"
        << "  result\n";
    for (const Entry& e : entries_) {
      std::ostringstream worst;
      worst << std::scientific << std::setprecision(2) << e.worst;
      const char* verdict = !e.gated ? "info" : (e.worst <= tolerance ? "ok" : "FAIL");
      out << std::left << std::setw(44) << e.quantity << std::setw(11) << e.peer << std::setw(9)
          << e.model << std::right << std::setw(8) << e.states << std::setw(13) << worst.str()
          << "  " << verdict;
      if (!e.note.empty()) out << "  (" << e.note << ")";
      out << "\n";
    }
  }

  std::string json(double tolerance, int indent) const {
    std::vector<std::string> items;
    for (const Entry& e : entries_) {
      JsonObject o;
      o.add_string("quantity", e.quantity)
          .add_string("peer", e.peer)
          .add_string("model", e.model)
          .add("states", json_integer(e.states))
          .add("worst_relative", json_number(e.worst, true))
          .add("worst_state", json_integer(e.worst_state))
          .add("gated", json_bool(e.gated))
          .add("passed", json_bool(!e.gated || e.worst <= tolerance));
      if (!e.note.empty()) o.add_string("note", e.note);
      items.push_back(o.str(indent + 2));
    }
    return json_array(items, indent);
  }

 private:
  std::vector<Entry> entries_;
};

// ---- Peers (defined in bench_pinocchio.cpp / bench_mujoco.cpp when enabled) ------------------

/// Checks the peer against `context` (into `agreement`) and registers its benchmarks in `runner`.
/// Returns metadata to store in the JSON (version, what was used).
JsonObject register_pinocchio(const PeerContext& context, Runner& runner, Agreement& agreement);
JsonObject register_mujoco(const PeerContext& context, Runner& runner, Agreement& agreement);

}  // namespace nsforce_bench
