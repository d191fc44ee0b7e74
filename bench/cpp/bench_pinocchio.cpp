// nsforce benchmarks, Pinocchio peer (header-only use of the `pin` wheel's Pinocchio; built with
// NSFORCE_BENCH_PINOCCHIO=ON).
//
// The arm is built in code as a serial chain of revolute-z joints (JointModelRZ): joint i sits at
// (l_{i-1}, 0, 0) in joint i-1's frame, link i has mass m_i, centre of mass (lc_i, 0, 0) and the
// rotational inertia diag(I_i, I_i, I_i) about it (only the z entry enters planar motion), the TCP
// is an operational frame at (l_4, 0, 0) of joint 4, and model.gravity is (g_x, g_y, 0).
//
// Every model quantity of the laws comes from Pinocchio:
//   H      crba (upper triangle, symmetrised),      C  computeCoriolisMatrix (Christoffel;
//   checked), g      computeGeneralizedGravity,               b = C dq + g  nonLinearEffects (basic
//   OSC), J, Jdot computeJointJacobiansTimeVariation + getFrameJacobian /
//   getFrameJacobianTimeVariation
//          (LOCAL_WORLD_ALIGNED, rows x and y),
//   dJ/dq_k computeJointKinematicHessians + getFrameKinematicHessian (LOCAL_WORLD_ALIGNED),
//   d/dt dJ/dq_k (what phidd needs; Pinocchio has no kinematic third derivative): the time
//          derivative of the point's kinematic Hessian written with Pinocchio's spatial algebra
//          (Motion::cross) from its world joint Jacobian data.J, its time variation data.dJ and the
//          frame's J, Jdot (see hessian_rates()); Hdot = C + C^T.
// The rest of the law is reference_law.hpp (the equations on dense fixed-size Eigen matrices).
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

// clang-format off
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics-derivatives.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
// clang-format on

#include "bench_common.hpp"
#include "reference_law.hpp"
#include "timing.hpp"

namespace nsforce_bench {
namespace {

using Matrix6x = Eigen::Matrix<double, 6, kJoints>;
constexpr pinocchio::ReferenceFrame kFrame = pinocchio::LOCAL_WORLD_ALIGNED;

/// The arm in Pinocchio with its Data and preallocated outputs.
class PinocchioArm {
 public:
  explicit PinocchioArm(const ArmParameters& arm) : hessian_(6, kJoints, kJoints) {
    pinocchio::JointIndex parent = 0;
    for (int i = 0; i < kJoints; ++i) {
      pinocchio::SE3 placement = pinocchio::SE3::Identity();
      if (i > 0) placement.translation() << arm.lengths(i - 1), 0.0, 0.0;
      parent = model_.addJoint(parent, pinocchio::JointModelRZ(), placement,
                               "joint" + std::to_string(i + 1));
      const double inertia = arm.inertias(i);
      const Eigen::Matrix3d rotational = Eigen::Vector3d::Constant(inertia).asDiagonal();
      model_.appendBodyToJoint(
          parent, pinocchio::Inertia(arm.masses(i), Eigen::Vector3d(arm.com_distances(i), 0, 0),
                                     rotational));
    }
    pinocchio::SE3 tcp_placement = pinocchio::SE3::Identity();
    tcp_placement.translation() << arm.lengths(kJoints - 1), 0.0, 0.0;
    tcp_ = model_.addFrame(pinocchio::Frame("tcp", parent, tcp_placement, pinocchio::OP_FRAME));
    model_.gravity.setZero();
    model_.gravity.linear() << arm.gravity(0), arm.gravity(1), 0.0;
    data_ = std::make_unique<pinocchio::Data>(model_);
    hessian_.setZero();
    // precedes_(i, k): joint i is on the path from the base to joint k (dS_k/dq_i = S_i x S_k).
    for (int k = 0; k < kJoints; ++k) {
      for (pinocchio::JointIndex j = model_.parents[static_cast<std::size_t>(k + 1)]; j > 0;
           j = model_.parents[j]) {
        precedes_(model_.idx_vs[j], k) = true;
      }
    }
  }

  pinocchio::Data& data() noexcept { return *data_; }
  const ModelQuantities<kJoints>& quantities() const noexcept { return quantities_; }

  // ---- single quantities (what each benchmark times) ----
  const Eigen::MatrixXd& mass_matrix_upper(const Vec4& q) {
    return pinocchio::crba(model_, *data_, q);
  }
  const Eigen::MatrixXd& coriolis_matrix(const Vec4& q, const Vec4& dq) {
    return pinocchio::computeCoriolisMatrix(model_, *data_, q, dq);
  }
  const Eigen::VectorXd& gravity_torque(const Vec4& q) {
    return pinocchio::computeGeneralizedGravity(model_, *data_, q);
  }
  const Matrix6x& frame_jacobian(const Vec4& q) {
    pinocchio::computeFrameJacobian(model_, *data_, q, tcp_, kFrame, jacobian_);
    return jacobian_;
  }
  const Matrix6x& frame_jacobian_dot(const Vec4& q, const Vec4& dq) {
    pinocchio::computeJointJacobiansTimeVariation(model_, *data_, q, dq);
    pinocchio::getFrameJacobianTimeVariation(model_, *data_, tcp_, kFrame, jacobian_dot_);
    return jacobian_dot_;
  }
  const pinocchio::Tensor<double, 3>& kinematic_hessian(const Vec4& q) {
    pinocchio::computeJointJacobians(model_, *data_, q);
    pinocchio::computeJointKinematicHessians(model_, *data_);
    pinocchio::getFrameKinematicHessian(model_, *data_, tcp_, kFrame, hessian_);
    return hessian_;
  }
  const Eigen::VectorXd& forward_dynamics(const Vec4& q, const Vec4& dq, const Vec4& tau) {
    return pinocchio::aba(model_, *data_, q, dq, tau);
  }

  /// H, C, g, J, Jdot, x: the terms nsforce's compute() gives, from the Pinocchio calls one would
  /// make for them.
  void all_terms(const Vec4& q, const Vec4& dq) {
    pinocchio::Data& d = *data_;
    pinocchio::crba(model_, d, q);
    pinocchio::computeCoriolisMatrix(model_, d, q, dq);
    pinocchio::computeGeneralizedGravity(model_, d, q);
    pinocchio::computeJointJacobiansTimeVariation(model_, d, q, dq);
    pinocchio::getFrameJacobian(model_, d, tcp_, kFrame, jacobian_);
    pinocchio::getFrameJacobianTimeVariation(model_, d, tcp_, kFrame, jacobian_dot_);
  }

  /// Every model quantity of the full law into quantities().
  const ModelQuantities<kJoints>& full_law_terms(const Vec4& q, const Vec4& dq) {
    all_terms(q, dq);
    pinocchio::Data& d = *data_;
    ModelQuantities<kJoints>& m = quantities_;
    m.mass_matrix = d.M;
    m.mass_matrix.triangularView<Eigen::StrictlyLower>() = m.mass_matrix.transpose();
    m.coriolis_matrix = d.C;
    m.gravity_torque = d.g;
    m.jacobian = jacobian_.topRows<2>();
    m.jacobian_dot = jacobian_dot_.topRows<2>();
    m.tcp_position = d.oMf[tcp_].translation().head<2>();
    pinocchio::computeJointKinematicHessians(model_, d);  // from data.J of all_terms()
    pinocchio::getFrameKinematicHessian(model_, d, tcp_, kFrame, hessian_);
    for (int k = 0; k < kJoints; ++k) {
      // Slice k of the (6, nv, nv) tensor is dJ/dq_k (6 x nv, column-major).
      const Eigen::Map<const Matrix6x> slice(hessian_.data() + 6 * kJoints * k);
      m.jacobian_derivatives[static_cast<std::size_t>(k)] = slice.topRows<2>();
    }
    hessian_rates(dq);
    return m;
  }

  /// The basic OSC's terms: H (symmetrised), b = nonLinearEffects, J, Jdot and x.
  void osc_terms(const Vec4& q, const Vec4& dq, Mat4& mass, Vec4& bias, Mat24& jac, Mat24& jac_dot,
                 Vec2& x) {
    pinocchio::Data& d = *data_;
    pinocchio::crba(model_, d, q);
    pinocchio::nonLinearEffects(model_, d, q, dq);
    pinocchio::computeJointJacobiansTimeVariation(model_, d, q, dq);
    pinocchio::getFrameJacobian(model_, d, tcp_, kFrame, jacobian_);
    pinocchio::getFrameJacobianTimeVariation(model_, d, tcp_, kFrame, jacobian_dot_);
    mass = d.M;
    mass.triangularView<Eigen::StrictlyLower>() = mass.transpose();
    bias = d.nle;
    jac = jacobian_.topRows<2>();
    jac_dot = jacobian_dot_.topRows<2>();
    x = d.oMf[tcp_].translation().head<2>();
  }

  const Matrix6x& jacobian() const noexcept { return jacobian_; }
  const Matrix6x& jacobian_dot() const noexcept { return jacobian_dot_; }
  Vec2 tcp_position() const { return data_->oMf[tcp_].translation().head<2>(); }

 private:
  /// d/dt dJ_p/dq_i for the TCP point p, column k, with world quantities (S_k = data.J col k,
  /// Sdot_k = data.dJ col k, motions as [linear; angular], J_p = the frame's LWA linear rows):
  ///   J_p,k = S_k.lin + S_k.ang x p,
  ///   dJ_p,k/dq_i = [i precedes k] ((S_i x S_k).lin + (S_i x S_k).ang x p) + S_k.ang x J_p,i,
  /// differentiated in time, with d/dt (S_i x S_k) = Sdot_i x S_k + S_i x Sdot_k and pdot = J_p dq.
  void hessian_rates(const Vec4& dq) {
    const pinocchio::Data& d = *data_;
    const Eigen::Vector3d p = d.oMf[tcp_].translation();
    const Eigen::Matrix<double, 3, kJoints> jp = jacobian_.topRows<3>();
    const Eigen::Matrix<double, 3, kJoints> jp_dot = jacobian_dot_.topRows<3>();
    const Eigen::Vector3d p_dot = jp * dq;
    for (int k = 0; k < kJoints; ++k) {
      const pinocchio::Motion s_k(d.J.col(k));
      const pinocchio::Motion s_k_dot(d.dJ.col(k));
      for (int i = 0; i < kJoints; ++i) {
        Eigen::Vector3d rate =
            s_k_dot.angular().cross(jp.col(i)) + s_k.angular().cross(jp_dot.col(i));
        if (precedes_(i, k)) {
          const pinocchio::Motion s_i(d.J.col(i));
          const pinocchio::Motion s_i_dot(d.dJ.col(i));
          const pinocchio::Motion bracket = s_i.cross(s_k);
          const pinocchio::Motion bracket_rate = s_i_dot.cross(s_k) + s_i.cross(s_k_dot);
          rate += bracket_rate.linear() + bracket_rate.angular().cross(p) +
                  bracket.angular().cross(p_dot);
        }
        quantities_.jacobian_derivative_rates[static_cast<std::size_t>(i)].col(k) = rate.head<2>();
      }
    }
  }

  pinocchio::Model model_;
  std::unique_ptr<pinocchio::Data> data_;
  pinocchio::FrameIndex tcp_ = 0;
  Matrix6x jacobian_ = Matrix6x::Zero();
  Matrix6x jacobian_dot_ = Matrix6x::Zero();
  pinocchio::Tensor<double, 3> hessian_;
  Eigen::Matrix<bool, kJoints, kJoints> precedes_ =
      Eigen::Matrix<bool, kJoints, kJoints>::Constant(false);
  ModelQuantities<kJoints> quantities_{};
};

Mat4 symmetrised(const Eigen::MatrixXd& upper) {
  Mat4 full = upper;
  full.triangularView<Eigen::StrictlyLower>() = full.transpose();
  return full;
}

/// dJ/dq_k stacked side by side (2 x 16).
Eigen::Matrix<double, 2, kJoints * kJoints> stacked(const std::array<Mat24, kJoints>& slices) {
  Eigen::Matrix<double, 2, kJoints * kJoints> out;
  for (int k = 0; k < kJoints; ++k) {
    out.middleCols<kJoints>(kJoints * k) = slices[static_cast<std::size_t>(k)];
  }
  return out;
}

void check_agreement(const PeerContext& context, Agreement& agreement) {
  const char* peer = "pinocchio";
  for (const ModelCase& model : context.cases) {
    PinocchioArm arm(model.arm);
    for (std::size_t index = 0; index < model.states.size(); ++index) {
      const State& s = model.states[index];
      const Expected& e = model.expected[index];
      const int i = static_cast<int>(index);
      const std::string& label = model.label;
      const Mat4 mass = symmetrised(arm.mass_matrix_upper(s.q));
      agreement.record("H (crba)", peer, label, i, relative_difference(mass, e.mass_matrix));
      const Mat4 coriolis = arm.coriolis_matrix(s.q, s.dq);
      agreement.record("C dq (computeCoriolisMatrix)", peer, label, i,
                       relative_difference(coriolis * s.dq, e.coriolis_times_dq));
      agreement.record("Hdot = C + C^T", peer, label, i,
                       relative_difference(Mat4(coriolis + coriolis.transpose()),
                                           e.mass_matrix_dot));
      agreement.record("C matrix (Christoffel)", peer, label, i,
                       relative_difference(coriolis, e.coriolis_matrix), true,
                       "the full law uses C en_dot, so C itself must match");
      const Vec4 gravity = arm.gravity_torque(s.q);
      agreement.record("g (computeGeneralizedGravity)", peer, label, i,
                       relative_difference(gravity, e.gravity_torque));
      const Mat24 jac = arm.frame_jacobian(s.q).topRows<2>();
      agreement.record("J (frame, LOCAL_WORLD_ALIGNED)", peer, label, i,
                       relative_difference(jac, e.jacobian));
      const Mat24 jac_dot = arm.frame_jacobian_dot(s.q, s.dq).topRows<2>();
      agreement.record("Jdot dq", peer, label, i,
                       relative_difference(Vec2(jac_dot * s.dq), e.jacobian_dot_times_dq));
      agreement.record("Jdot", peer, label, i, relative_difference(jac_dot, e.jacobian_dot));
      agreement.record("x (TCP)", peer, label, i,
                       relative_difference(arm.tcp_position(), e.tcp_position));
      const auto& hessian = arm.kinematic_hessian(s.q);
      std::array<Mat24, kJoints> slices;
      for (int k = 0; k < kJoints; ++k) {
        slices[static_cast<std::size_t>(k)] =
            Eigen::Map<const Matrix6x>(hessian.data() + 6 * kJoints * k).topRows<2>();
      }
      agreement.record("dJ/dq (getFrameKinematicHessian)", peer, label, i,
                       relative_difference(stacked(slices), stacked(e.jacobian_derivatives)));
      const Vec4 qdd = arm.forward_dynamics(s.q, s.dq, s.tau);
      agreement.record("forward dynamics (aba)", peer, label, i,
                       relative_difference(qdd, e.forward_dynamics));

      // Full law with Pinocchio's model quantities.
      const ModelQuantities<kJoints> m = arm.full_law_terms(s.q, s.dq);
      // Its Hessian rate against a central difference of Pinocchio's own Hessian along dq.
      {
        const double h = 1e-6;
        PinocchioArm& probe = arm;
        std::array<Mat24, kJoints> plus;
        std::array<Mat24, kJoints> minus;
        const auto& hp = probe.kinematic_hessian(s.q + h * s.dq);
        for (int k = 0; k < kJoints; ++k) {
          plus[static_cast<std::size_t>(k)] =
              Eigen::Map<const Matrix6x>(hp.data() + 6 * kJoints * k).topRows<2>();
        }
        const auto& hm = probe.kinematic_hessian(s.q - h * s.dq);
        for (int k = 0; k < kJoints; ++k) {
          minus[static_cast<std::size_t>(k)] =
              Eigen::Map<const Matrix6x>(hm.data() + 6 * kJoints * k).topRows<2>();
        }
        const Eigen::Matrix<double, 2, kJoints * kJoints> difference =
            (stacked(plus) - stacked(minus)) / (2.0 * h);
        agreement.record("d/dt dJ/dq vs central difference (h 1e-6)", peer, label, i,
                         relative_difference(stacked(m.jacobian_derivative_rates), difference),
                         false, "self-check of hessian_rates(); truncation ~1e-9");
      }
      FullLawResult<kJoints> law;
      if (!full_law<kJoints>(m, s.dq, s.input, context.law, law)) {
        agreement.record("full-law torque", peer, label, i, 1.0);
        continue;
      }
      agreement.record("phid", peer, label, i,
                       relative_difference(law.null_space_velocity, e.null_space_velocity));
      agreement.record("phidd", peer, label, i,
                       relative_difference(law.null_space_acceleration, e.null_space_acceleration));
      agreement.record("full-law torque (Controller::step)", peer, label, i,
                       relative_difference(law.torque, e.full_torque));
      Mat4 osc_mass;
      Vec4 bias;
      Mat24 osc_jac;
      Mat24 osc_jac_dot;
      Vec2 x;
      arm.osc_terms(s.q, s.dq, osc_mass, bias, osc_jac, osc_jac_dot, x);
      const Vec4 osc = basic_osc_step<kJoints>(osc_mass, bias, osc_jac, osc_jac_dot, x, s.dq,
                                               s.input, context.law);
      agreement.record("basic OSC torque", peer, label, i, relative_difference(osc, e.osc_torque));
    }
  }
}

}  // namespace

JsonObject register_pinocchio(const PeerContext& context, Runner& runner, Agreement& agreement) {
  if (runner.options().check) check_agreement(context, agreement);

  struct Bench {
    explicit Bench(const ArmParameters& parameters) : arm(parameters) {}
    PinocchioArm arm;
    std::vector<State> states;
    LawSettings law;
    FullLawResult<kJoints> result;
  };
  auto b = std::make_shared<Bench>(context.cases.front().arm);
  b->states = context.cases.front().states;
  b->law = context.law;
  const std::size_t mask = context.state_mask;
  const char* side = "pinocchio";

  runner.add("dynamics", "all_terms", side,
             "crba + computeCoriolisMatrix + computeGeneralizedGravity + "
             "computeJointJacobiansTimeVariation + getFrameJacobian + "
             "getFrameJacobianTimeVariation (LWA)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               b->arm.all_terms(s.q, s.dq);
               do_not_optimize(b->arm.data());
               do_not_optimize(b->arm.jacobian_dot());
             });
  runner.add("dynamics", "mass_matrix", side, "crba(model, data, q) (upper triangle, LOCAL)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.mass_matrix_upper(b->states[i & mask].q));
             });
  runner.add("dynamics", "coriolis_matrix", side, "computeCoriolisMatrix(model, data, q, v)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               do_not_optimize(b->arm.coriolis_matrix(s.q, s.dq));
             });
  runner.add("dynamics", "gravity_torque", side, "computeGeneralizedGravity(model, data, q)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.gravity_torque(b->states[i & mask].q));
             });
  runner.add("dynamics", "jacobian", side,
             "computeFrameJacobian(model, data, q, tcp, LOCAL_WORLD_ALIGNED, J) (6 x 4)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.frame_jacobian(b->states[i & mask].q));
             });
  runner.add("dynamics", "jacobian_dot", side,
             "computeJointJacobiansTimeVariation + getFrameJacobianTimeVariation (LWA)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               do_not_optimize(b->arm.frame_jacobian_dot(s.q, s.dq));
             });
  runner.add("dynamics", "jacobian_derivatives", side,
             "computeJointJacobians + computeJointKinematicHessians + getFrameKinematicHessian "
             "(LWA)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.kinematic_hessian(b->states[i & mask].q));
             });
  runner.add("dynamics", "forward_dynamics", side, "aba(model, data, q, v, tau) (LOCAL)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               do_not_optimize(b->arm.forward_dynamics(s.q, s.dq, s.tau));
             });
  runner.add("controller", "full_step", side,
             "the full law (reference_law.hpp full_law) on Pinocchio's H, C, g, J, Jdot, x, "
             "dJ/dq and d/dt dJ/dq",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               const ModelQuantities<kJoints>& m = b->arm.full_law_terms(s.q, s.dq);
               do_not_optimize(full_law<kJoints>(m, s.dq, s.input, b->law, b->result));
               do_not_optimize(b->result);
             });
  runner.add("controller", "full_step_model_terms", side,
             "only the Pinocchio part of full_step (its model quantities)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               do_not_optimize(b->arm.full_law_terms(s.q, s.dq));
             });
  runner.add("controller", "basic_osc_step", side,
             "crba + nonLinearEffects + computeJointJacobiansTimeVariation + frame J, Jdot + "
             "basic OSC law (reference_law.hpp basic_osc_step)",
             [b, mask](std::size_t i) {
               const State& s = b->states[i & mask];
               Mat4 mass;
               Vec4 bias;
               Mat24 jac;
               Mat24 jac_dot;
               Vec2 x;
               b->arm.osc_terms(s.q, s.dq, mass, bias, jac, jac_dot, x);
               do_not_optimize(
                   basic_osc_step<kJoints>(mass, bias, jac, jac_dot, x, s.dq, s.input, b->law));
             });

  JsonObject meta;
  meta.add_string("version", PINOCCHIO_VERSION)
      .add_string("use", "header-only (pinocchio::pinocchio_headers), no libpinocchio_default")
      .add_string("model",
                  "4 JointModelRZ in series at (l_{i-1}, 0, 0); link inertia (m_i, lever (lc_i, "
                  "0, 0), diag(I_i, I_i, I_i) at the COM); TCP = OP_FRAME at (l_4, 0, 0) of "
                  "joint 4; model.gravity = (g_x, g_y, 0)")
      .add_string("full_law_terms",
                  "H crba (symmetrised), C computeCoriolisMatrix, g computeGeneralizedGravity, "
                  "J/Jdot computeJointJacobiansTimeVariation + getFrameJacobian + "
                  "getFrameJacobianTimeVariation (LOCAL_WORLD_ALIGNED), dJ/dq "
                  "computeJointKinematicHessians + getFrameKinematicHessian (LWA), d/dt dJ/dq "
                  "from data.J, data.dJ with pinocchio::Motion::cross (no Pinocchio function "
                  "gives it), Hdot = C + C^T; the law itself: bench/cpp/reference_law.hpp")
      .add_string("basic_osc_terms",
                  "crba, nonLinearEffects, computeJointJacobiansTimeVariation, getFrameJacobian, "
                  "getFrameJacobianTimeVariation");
  return meta;
}

}  // namespace nsforce_bench
