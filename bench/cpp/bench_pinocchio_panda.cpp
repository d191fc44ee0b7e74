// nsforce benchmarks, Pinocchio peer on the Franka Panda (header-only use of the `pin` wheel's
// Pinocchio; built with NSFORCE_BENCH_PINOCCHIO=ON).
//
// The arm is built in code from nsforce's own Panda parameters (SpatialRobot<7>::panda()'s joint
// table, handed over in SpatialArmParameters, not read from a URDF file): joint i is a
// JointModelRZ (every Panda axis is the joint frame's z) placed at SE3(rpyToMatrix(origin_rpy),
// origin_xyz) in joint i-1's frame; link i is Inertia(m_i, com_i, I_i about the COM); the TCP is
// an OP_FRAME at SE3(rpyToMatrix(tcp_rpy), tcp_xyz) = 0.107 m along joint 7's z; model.gravity is
// the arm's gravity (0, 0, -9.81).
//
// Timed, each against the same terms of nsforce (group "panda", checked first at every benchmark
// state; the benchmark exits non-zero above 1e-10 relative):
//   all_terms                    crba (+ the upper triangle copied to the lower) +
//                                computeCoriolisMatrix (+ C dq = C * dq) +
//                                computeGeneralizedGravity
//                                + computeJointJacobiansTimeVariation + getFrameJacobian +
//                                getFrameJacobianTimeVariation (LOCAL_WORLD_ALIGNED; these two
//                                also update oMf of the TCP: the pose), i.e. H, C, C dq, g, J,
//                                Jdot, pose = what SpatialRobot<7>::compute() fills;
//   all_terms_reuse              the same without computeJointJacobiansTimeVariation: the frame
//                                getters read data.J, data.dJ, data.oMi and data.v that
//                                computeCoriolisMatrix's forward pass already filled;
//   all_terms_compute_all_terms  computeAllTerms (M, nle, g, joint J and dJ in one pass; no C) +
//                                computeCoriolisMatrix + the frame getters, C dq = nle - g;
//   forward_terms                computeAllTerms + getFrameJacobian: H, C dq = nle - g, g, J, pose
//                                (= SpatialRobot<7>::compute_forward_terms(): no C, no Jdot);
//   and each group alone: mass_matrix (crba + copy), coriolis_matrix (computeCoriolisMatrix),
//   gravity_torque (computeGeneralizedGravity), jacobian (computeFrameJacobian, LWA),
//   jacobian_dot (computeJointJacobiansTimeVariation + getFrameJacobianTimeVariation, LWA),
//   tcp_pose (forwardKinematics + updateFramePlacement).
//
// And pose_law, against nsforce's RobotTaskController<SpatialRobot, 7, 6>::step(): the full law of
// reference_law.hpp (task_law<7, 6>, written from the equations) for the 6-D pose task (rows
// (v; omega), error (p_d - p; log3(R_d R^T)), manipulability sqrt(det(D J J^T D)), D = diag(1, 1,
// 1, L, L, L)) with nsforce's settings (SpatialPeerContext::pose_settings) at the pose states, on
// Pinocchio's terms: all_terms, dJ/dq_k from computeJointKinematicHessians +
// getFrameKinematicHessian (LWA; checked against nsforce's jacobian_derivatives) and d/dt dJ/dq_k
// from data.J, data.dJ with pinocchio::Motion::cross (no Pinocchio function gives it; checked
// against a central difference of Pinocchio's Hessian). Its torque, phid and phidd are checked
// against nsforce's step at every pose state (gated, 1e-10 relative).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

// clang-format off
#include <pinocchio/multibody.hpp>
#include <pinocchio/math.hpp>
#include <pinocchio/spatial.hpp>
#include <pinocchio/algorithm/compute-all-terms.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics-derivatives.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea.hpp>
// clang-format on

#include "bench_common.hpp"
#include "bench_spatial.hpp"
#include "reference_law.hpp"
#include "timing.hpp"

namespace nsforce_bench {
namespace {

constexpr pinocchio::ReferenceFrame kWorldAligned = pinocchio::LOCAL_WORLD_ALIGNED;
using PoseQuantities = ModelQuantities<kPandaJoints, 6>;

/// The Pinocchio terms at one state, in nsforce's layout (H full, J rows (v; omega)).
struct PandaTerms {
  Mat7 mass_matrix = Mat7::Zero();
  Mat7 coriolis_matrix = Mat7::Zero();
  Vec7 coriolis_torque = Vec7::Zero();
  Vec7 gravity_torque = Vec7::Zero();
  Mat67 jacobian = Mat67::Zero();
  Mat67 jacobian_dot = Mat67::Zero();
  Eigen::Vector3d tcp_position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d tcp_rotation = Eigen::Matrix3d::Identity();
};

/// The Panda in Pinocchio with its Data and preallocated outputs.
class PinocchioPanda {
 public:
  explicit PinocchioPanda(const SpatialArmParameters& arm)
      : hessian_(6, kPandaJoints, kPandaJoints) {
    if (arm.joints.size() != static_cast<std::size_t>(kPandaJoints)) {
      throw std::invalid_argument("the Pinocchio Panda needs 7 joints");
    }
    pinocchio::JointIndex parent = 0;
    for (std::size_t i = 0; i < arm.joints.size(); ++i) {
      const SpatialJointParameters& joint = arm.joints[i];
      if (!joint.axis.isApprox(Eigen::Vector3d::UnitZ(), 1e-15)) {
        throw std::invalid_argument("the Pinocchio Panda expects every axis to be z");
      }
      const pinocchio::SE3 placement(pinocchio::rpy::rpyToMatrix(joint.origin_rpy),
                                     joint.origin_xyz);
      parent = model_.addJoint(parent, pinocchio::JointModelRZ(), placement,
                               "panda_joint" + std::to_string(i + 1));
      model_.appendBodyToJoint(parent, pinocchio::Inertia(joint.mass, joint.com, joint.inertia));
    }
    const pinocchio::SE3 tcp_placement(pinocchio::rpy::rpyToMatrix(arm.tcp_rpy), arm.tcp_xyz);
    tcp_ = model_.addFrame(pinocchio::Frame("tcp", parent, tcp_placement, pinocchio::OP_FRAME));
    model_.gravity.setZero();
    model_.gravity.linear() = arm.gravity;
    data_ = std::make_unique<pinocchio::Data>(model_);
    hessian_.setZero();
    // precedes_(i, k): joint i is on the path from the base to joint k (dS_k/dq_i = S_i x S_k).
    for (int k = 0; k < kPandaJoints; ++k) {
      for (pinocchio::JointIndex j = model_.parents[static_cast<std::size_t>(k + 1)]; j > 0;
           j = model_.parents[j]) {
        precedes_(model_.idx_vs[j], k) = true;
      }
    }
  }

  const pinocchio::Data& data() const noexcept { return *data_; }

  // ---- The whole set (H, C, C dq, g, J, Jdot, pose) ----
  void all_terms(const Vec7& q, const Vec7& dq) {
    pinocchio::Data& d = *data_;
    pinocchio::crba(model_, d, q);
    symmetrise_mass(d);
    pinocchio::computeCoriolisMatrix(model_, d, q, dq);
    coriolis_torque_.noalias() = d.C * dq;
    pinocchio::computeGeneralizedGravity(model_, d, q);
    pinocchio::computeJointJacobiansTimeVariation(model_, d, q, dq);
    pinocchio::getFrameJacobian(model_, d, tcp_, kWorldAligned, jacobian_);
    pinocchio::getFrameJacobianTimeVariation(model_, d, tcp_, kWorldAligned, jacobian_dot_);
  }
  void all_terms_reuse(const Vec7& q, const Vec7& dq) {
    pinocchio::Data& d = *data_;
    pinocchio::crba(model_, d, q);
    symmetrise_mass(d);
    pinocchio::computeGeneralizedGravity(model_, d, q);
    pinocchio::computeCoriolisMatrix(model_, d, q, dq);  // also data.J, dJ, oMi, v (last)
    coriolis_torque_.noalias() = d.C * dq;
    pinocchio::getFrameJacobian(model_, d, tcp_, kWorldAligned, jacobian_);
    pinocchio::getFrameJacobianTimeVariation(model_, d, tcp_, kWorldAligned, jacobian_dot_);
  }
  void all_terms_compute_all_terms(const Vec7& q, const Vec7& dq) {
    pinocchio::Data& d = *data_;
    pinocchio::computeAllTerms(model_, d, q, dq);
    symmetrise_mass(d);
    coriolis_torque_ = d.nle - d.g;
    pinocchio::computeCoriolisMatrix(model_, d, q, dq);
    pinocchio::getFrameJacobian(model_, d, tcp_, kWorldAligned, jacobian_);
    pinocchio::getFrameJacobianTimeVariation(model_, d, tcp_, kWorldAligned, jacobian_dot_);
  }
  /// H, C dq, g, J, pose (no C, no Jdot).
  void forward_terms(const Vec7& q, const Vec7& dq) {
    pinocchio::Data& d = *data_;
    pinocchio::computeAllTerms(model_, d, q, dq);
    symmetrise_mass(d);
    coriolis_torque_ = d.nle - d.g;
    pinocchio::getFrameJacobian(model_, d, tcp_, kWorldAligned, jacobian_);
  }

  // ---- One group each ----
  const Mat7& mass_matrix(const Vec7& q) {
    pinocchio::crba(model_, *data_, q);
    symmetrise_mass(*data_);
    return mass_;
  }
  const Eigen::MatrixXd& coriolis_matrix(const Vec7& q, const Vec7& dq) {
    return pinocchio::computeCoriolisMatrix(model_, *data_, q, dq);
  }
  const Eigen::VectorXd& gravity_torque(const Vec7& q) {
    return pinocchio::computeGeneralizedGravity(model_, *data_, q);
  }
  const Mat67& jacobian(const Vec7& q) {
    pinocchio::computeFrameJacobian(model_, *data_, q, tcp_, kWorldAligned, jacobian_);
    return jacobian_;
  }
  const Mat67& jacobian_dot(const Vec7& q, const Vec7& dq) {
    pinocchio::computeJointJacobiansTimeVariation(model_, *data_, q, dq);
    pinocchio::getFrameJacobianTimeVariation(model_, *data_, tcp_, kWorldAligned, jacobian_dot_);
    return jacobian_dot_;
  }
  const pinocchio::SE3& tcp_pose(const Vec7& q) {
    pinocchio::forwardKinematics(model_, *data_, q);
    return pinocchio::updateFramePlacement(model_, *data_, tcp_);
  }

  // ---- The pose law's model terms ----
  const pinocchio::Tensor<double, 3>& kinematic_hessian(const Vec7& q) {
    pinocchio::computeJointJacobians(model_, *data_, q);
    pinocchio::computeJointKinematicHessians(model_, *data_);
    pinocchio::getFrameKinematicHessian(model_, *data_, tcp_, kWorldAligned, hessian_);
    return hessian_;
  }
  /// all_terms, then dJ/dq_k and d/dt dJ/dq_k, into quantities().
  const PoseQuantities& pose_law_terms(const Vec7& q, const Vec7& dq) {
    all_terms(q, dq);
    pinocchio::Data& d = *data_;
    PoseQuantities& m = quantities_;
    m.mass_matrix = mass_;
    m.coriolis_matrix = d.C;
    m.gravity_torque = d.g;
    m.jacobian = jacobian_;
    m.jacobian_dot = jacobian_dot_;
    m.tcp_position = d.oMf[tcp_].translation();
    m.tcp_rotation = d.oMf[tcp_].rotation();
    pinocchio::computeJointKinematicHessians(model_, d);  // from all_terms()' data.J
    pinocchio::getFrameKinematicHessian(model_, d, tcp_, kWorldAligned, hessian_);
    for (int k = 0; k < kPandaJoints; ++k) {
      // Slice k of the (6, nv, nv) tensor is dJ/dq_k (6 x nv, column-major).
      m.jacobian_derivatives[static_cast<std::size_t>(k)] =
          Eigen::Map<const Mat67>(hessian_.data() + 6 * kPandaJoints * k);
    }
    hessian_rates(dq);
    return m;
  }
  /// The full law for the pose task on pose_law_terms(), rows scaled by D in the manipulability.
  bool pose_law(const SpatialState& s, const PoseLawInput& in, const PoseLawSettings& law,
                FullLawResult<kPandaJoints>& out) {
    const PoseQuantities& m = pose_law_terms(s.q, s.dq);
    Vec6 error;
    error.head<3>() = in.position - m.tcp_position;
    error.tail<3>() = pinocchio::log3(Eigen::Matrix3d(in.rotation * m.tcp_rotation.transpose()));
    return task_law<kPandaJoints, 6>(m, error, s.dq, in, law, out, law.task_scale());
  }
  const PoseQuantities& quantities() const noexcept { return quantities_; }

  /// The outputs as they stand (fields the last call did not fill are stale).
  PandaTerms terms() const {
    const pinocchio::Data& d = *data_;
    PandaTerms t;
    t.mass_matrix = mass_;
    t.coriolis_matrix = d.C;
    t.coriolis_torque = coriolis_torque_;
    t.gravity_torque = d.g;
    t.jacobian = jacobian_;
    t.jacobian_dot = jacobian_dot_;
    t.tcp_position = d.oMf[tcp_].translation();
    t.tcp_rotation = d.oMf[tcp_].rotation();
    return t;
  }
  const Mat67& jacobian_out() const noexcept { return jacobian_; }
  const Mat67& jacobian_dot_out() const noexcept { return jacobian_dot_; }
  const Vec7& coriolis_torque_out() const noexcept { return coriolis_torque_; }
  const Mat7& mass_out() const noexcept { return mass_; }

 private:
  /// d/dt dJ/dq_i for the TCP, column k, with world quantities (S_k = data.J col k, Sdot_k =
  /// data.dJ col k, motions [linear; angular]; J_p, Jdot_p the frame's LWA linear rows, p the TCP):
  ///   J_k = (S_k.lin + S_k.ang x p; S_k.ang),
  ///   dJ_k/dq_i = ([i precedes k] ((S_i x S_k).lin + (S_i x S_k).ang x p) + S_k.ang x J_p,i;
  ///                [i precedes k] (S_i x S_k).ang),
  /// differentiated in time with d/dt (S_i x S_k) = Sdot_i x S_k + S_i x Sdot_k and pdot = J_p dq.
  void hessian_rates(const Vec7& dq) {
    const pinocchio::Data& d = *data_;
    const Eigen::Vector3d p = d.oMf[tcp_].translation();
    const Eigen::Matrix<double, 3, kPandaJoints> jp = jacobian_.topRows<3>();
    const Eigen::Matrix<double, 3, kPandaJoints> jp_dot = jacobian_dot_.topRows<3>();
    const Eigen::Vector3d p_dot = jp * dq;
    for (int k = 0; k < kPandaJoints; ++k) {
      const pinocchio::Motion s_k(d.J.col(k));
      const pinocchio::Motion s_k_dot(d.dJ.col(k));
      for (int i = 0; i < kPandaJoints; ++i) {
        Eigen::Vector3d linear =
            s_k_dot.angular().cross(jp.col(i)) + s_k.angular().cross(jp_dot.col(i));
        Eigen::Vector3d angular = Eigen::Vector3d::Zero();
        if (precedes_(i, k)) {
          const pinocchio::Motion s_i(d.J.col(i));
          const pinocchio::Motion s_i_dot(d.dJ.col(i));
          const pinocchio::Motion bracket = s_i.cross(s_k);
          const pinocchio::Motion bracket_rate = s_i_dot.cross(s_k) + s_i.cross(s_k_dot);
          linear += bracket_rate.linear() + bracket_rate.angular().cross(p) +
                    bracket.angular().cross(p_dot);
          angular = bracket_rate.angular();
        }
        Mat67& rate = quantities_.jacobian_derivative_rates[static_cast<std::size_t>(i)];
        rate.col(k).head<3>() = linear;
        rate.col(k).tail<3>() = angular;
      }
    }
  }

  /// crba and computeAllTerms fill the upper triangle of data.M: H in full.
  void symmetrise_mass(const pinocchio::Data& d) {
    mass_ = d.M;
    mass_.triangularView<Eigen::StrictlyLower>() = mass_.transpose();
  }

  pinocchio::Model model_;
  std::unique_ptr<pinocchio::Data> data_;
  pinocchio::FrameIndex tcp_ = 0;
  Mat7 mass_ = Mat7::Zero();
  Vec7 coriolis_torque_ = Vec7::Zero();
  Mat67 jacobian_ = Mat67::Zero();
  Mat67 jacobian_dot_ = Mat67::Zero();
  pinocchio::Tensor<double, 3> hessian_;
  Eigen::Matrix<bool, kPandaJoints, kPandaJoints> precedes_ =
      Eigen::Matrix<bool, kPandaJoints, kPandaJoints>::Constant(false);
  PoseQuantities quantities_{};
};

/// dJ/dq_k stacked side by side (6 x 49).
Eigen::Matrix<double, 6, kPandaJoints * kPandaJoints> stacked(
    const std::array<Mat67, kPandaJoints>& slices) {
  Eigen::Matrix<double, 6, kPandaJoints * kPandaJoints> out;
  for (int k = 0; k < kPandaJoints; ++k) {
    out.middleCols<kPandaJoints>(kPandaJoints * k) = slices[static_cast<std::size_t>(k)];
  }
  return out;
}

std::array<Mat67, kPandaJoints> slices_of(const pinocchio::Tensor<double, 3>& hessian) {
  std::array<Mat67, kPandaJoints> slices;
  for (int k = 0; k < kPandaJoints; ++k) {
    slices[static_cast<std::size_t>(k)] =
        Eigen::Map<const Mat67>(hessian.data() + 6 * kPandaJoints * k);
  }
  return slices;
}

/// Which terms a sequence gives.
struct Gives {
  bool mass = false;
  bool coriolis = false;
  bool coriolis_torque = false;
  bool gravity = false;
  bool jacobian = false;
  bool jacobian_dot = false;
  bool pose = false;
};

void record_terms(Agreement& agreement, const std::string& sequence, const std::string& label,
                  int state, const PandaTerms& t, const SpatialExpected& e, const Gives& gives) {
  const char* peer = "pinocchio";
  auto name = [&sequence](const char* term) { return std::string(term) + " (" + sequence + ")"; };
  if (gives.mass) {
    agreement.record(name("H"), peer, label, state,
                     relative_difference(t.mass_matrix, e.mass_matrix));
  }
  if (gives.coriolis) {
    agreement.record(name("C"), peer, label, state,
                     relative_difference(t.coriolis_matrix, e.coriolis_matrix));
  }
  if (gives.coriolis_torque) {
    agreement.record(name("C dq"), peer, label, state,
                     relative_difference(t.coriolis_torque, e.coriolis_torque));
  }
  if (gives.gravity) {
    agreement.record(name("g"), peer, label, state,
                     relative_difference(t.gravity_torque, e.gravity_torque));
  }
  if (gives.jacobian) {
    agreement.record(name("J"), peer, label, state, relative_difference(t.jacobian, e.jacobian));
  }
  if (gives.jacobian_dot) {
    agreement.record(name("Jdot"), peer, label, state,
                     relative_difference(t.jacobian_dot, e.jacobian_dot));
  }
  if (gives.pose) {
    agreement.record(name("TCP position"), peer, label, state,
                     relative_difference(t.tcp_position, e.tcp_position));
    agreement.record(name("TCP rotation"), peer, label, state,
                     relative_difference(t.tcp_rotation, e.tcp_rotation));
  }
}

void check_agreement(const SpatialPeerContext& context, Agreement& agreement) {
  PinocchioPanda arm(context.arm);
  const std::string& label = context.label;
  const Gives everything{true, true, true, true, true, true, true};
  for (std::size_t index = 0; index < context.states.size(); ++index) {
    const SpatialState& s = context.states[index];
    const SpatialExpected& e = context.expected[index];
    const int i = static_cast<int>(index);
    arm.all_terms(s.q, s.dq);
    record_terms(agreement, "all_terms", label, i, arm.terms(), e, everything);
    arm.all_terms_reuse(s.q, s.dq);
    record_terms(agreement, "all_terms_reuse", label, i, arm.terms(), e, everything);
    arm.all_terms_compute_all_terms(s.q, s.dq);
    record_terms(agreement, "all_terms_compute_all_terms", label, i, arm.terms(), e, everything);
    {
      Gives forward;
      forward.mass = forward.coriolis_torque = forward.gravity = forward.jacobian = forward.pose =
          true;
      arm.forward_terms(s.q, s.dq);
      record_terms(agreement, "forward_terms", label, i, arm.terms(), e, forward);
    }
    // One group each: compare what each call returns.
    agreement.record("H (crba alone)", "pinocchio", label, i,
                     relative_difference(arm.mass_matrix(s.q), e.mass_matrix));
    agreement.record("C (computeCoriolisMatrix alone)", "pinocchio", label, i,
                     relative_difference(arm.coriolis_matrix(s.q, s.dq), e.coriolis_matrix));
    agreement.record("g (computeGeneralizedGravity alone)", "pinocchio", label, i,
                     relative_difference(arm.gravity_torque(s.q), e.gravity_torque));
    agreement.record("J (computeFrameJacobian alone)", "pinocchio", label, i,
                     relative_difference(arm.jacobian(s.q), e.jacobian));
    agreement.record("Jdot (JointJacobiansTimeVariation alone)", "pinocchio", label, i,
                     relative_difference(arm.jacobian_dot(s.q, s.dq), e.jacobian_dot));
    const pinocchio::SE3& pose = arm.tcp_pose(s.q);
    agreement.record("TCP pose (forwardKinematics alone)", "pinocchio", label, i,
                     std::max(relative_difference(pose.translation(), e.tcp_position),
                              relative_difference(pose.rotation(), e.tcp_rotation)));
    // The pose law's extra terms: dJ/dq_k against nsforce, d/dt dJ/dq_k against a central
    // difference of Pinocchio's own Hessian along dq, and a finite torque from the law.
    agreement.record("dJ/dq (getFrameKinematicHessian)", "pinocchio", label, i,
                     relative_difference(stacked(slices_of(arm.kinematic_hessian(s.q))),
                                         stacked(e.jacobian_derivatives)));
    const PoseQuantities m = arm.pose_law_terms(s.q, s.dq);
    agreement.record("dJ/dq (pose_law_terms)", "pinocchio", label, i,
                     relative_difference(stacked(m.jacobian_derivatives),
                                         stacked(e.jacobian_derivatives)));
    {
      const double h = 1e-6;
      const auto plus = stacked(slices_of(arm.kinematic_hessian(s.q + h * s.dq)));
      const auto minus = stacked(slices_of(arm.kinematic_hessian(s.q - h * s.dq)));
      const Eigen::Matrix<double, 6, kPandaJoints * kPandaJoints> difference =
          (plus - minus) / (2.0 * h);
      agreement.record("d/dt dJ/dq vs central difference (h 1e-6)", "pinocchio", label, i,
                       relative_difference(stacked(m.jacobian_derivative_rates), difference), false,
                       "self-check of hessian_rates(); truncation ~1e-9");
    }
  }
  // The pose law against nsforce's step at the pose states (same settings, same references).
  for (std::size_t index = 0; index < context.pose_states.size(); ++index) {
    const PoseLawExpected& e = context.pose_expected[index];
    const int i = static_cast<int>(index);
    FullLawResult<kPandaJoints> law;
    const bool ok = arm.pose_law(context.pose_states[index], context.pose_inputs[index],
                                 context.pose_settings, law);
    const char* note = "task_law<7, 6> vs RobotTaskController<SpatialRobot, 7, 6>::step";
    agreement.record("pose law torque (vs RobotTaskController)", "pinocchio", label, i,
                     ok ? relative_difference(law.torque, e.torque) : 1.0, true, note);
    agreement.record("pose law phid (vs RobotTaskController)", "pinocchio", label, i,
                     ok ? relative_difference(law.null_space_velocity, e.null_space_velocity) : 1.0,
                     true, note);
    agreement.record(
        "pose law phidd (vs RobotTaskController)", "pinocchio", label, i,
        ok ? relative_difference(law.null_space_acceleration, e.null_space_acceleration) : 1.0,
        true, note);
  }
}

}  // namespace

JsonObject register_pinocchio_panda(const SpatialPeerContext& context, Runner& runner,
                                    Agreement& agreement) {
  if (runner.options().check) check_agreement(context, agreement);

  struct Bench {
    explicit Bench(const SpatialArmParameters& parameters) : arm(parameters) {}
    PinocchioPanda arm;
    std::vector<SpatialState> states;
    std::vector<SpatialState> pose_states;
    std::vector<PoseLawInput> inputs;
    PoseLawSettings law{};
    FullLawResult<kPandaJoints> result;
  };
  auto b = std::make_shared<Bench>(context.arm);
  b->states = context.states;
  b->pose_states = context.pose_states;
  b->inputs = context.pose_inputs;
  b->law = context.pose_settings;
  const std::size_t mask = context.state_mask;
  const char* side = "pinocchio";
  const char* group = "panda";
  auto outputs = [b]() {
    do_not_optimize(b->arm.data());
    do_not_optimize(b->arm.mass_out());
    do_not_optimize(b->arm.coriolis_torque_out());
    do_not_optimize(b->arm.jacobian_out());
    do_not_optimize(b->arm.jacobian_dot_out());
  };

  runner.add(group, "all_terms", side,
             "crba + upper-to-lower copy, computeCoriolisMatrix + C dq (C * dq), "
             "computeGeneralizedGravity, computeJointJacobiansTimeVariation + getFrameJacobian + "
             "getFrameJacobianTimeVariation (LWA; oMf of the TCP): H, C, C dq, g, J, Jdot, pose",
             [b, mask, outputs](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               b->arm.all_terms(s.q, s.dq);
               outputs();
             });
  runner.add(group, "all_terms_reuse", side,
             "crba + copy, computeGeneralizedGravity, computeCoriolisMatrix + C * dq, then "
             "getFrameJacobian + getFrameJacobianTimeVariation (LWA) on the data.J, data.dJ "
             "computeCoriolisMatrix filled (no computeJointJacobiansTimeVariation)",
             [b, mask, outputs](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               b->arm.all_terms_reuse(s.q, s.dq);
               outputs();
             });
  runner.add(group, "all_terms_compute_all_terms", side,
             "computeAllTerms (M, nle, g, joint J, dJ) + copy, C dq = nle - g, "
             "computeCoriolisMatrix, getFrameJacobian + getFrameJacobianTimeVariation (LWA)",
             [b, mask, outputs](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               b->arm.all_terms_compute_all_terms(s.q, s.dq);
               outputs();
             });
  runner.add(group, "forward_terms", side,
             "computeAllTerms + copy, C dq = nle - g, getFrameJacobian (LWA): H, C dq, g, J, pose",
             [b, mask, outputs](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               b->arm.forward_terms(s.q, s.dq);
               outputs();
             });
  runner.add(group, "mass_matrix", side, "crba(model, data, q) + upper-to-lower copy",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.mass_matrix(b->states[i & mask].q));
             });
  runner.add(group, "coriolis_matrix", side, "computeCoriolisMatrix(model, data, q, v)",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->arm.coriolis_matrix(s.q, s.dq));
             });
  runner.add(group, "gravity_torque", side, "computeGeneralizedGravity(model, data, q)",
             [b, mask](std::size_t i) {
               do_not_optimize(b->arm.gravity_torque(b->states[i & mask].q));
             });
  runner.add(group, "jacobian", side,
             "computeFrameJacobian(model, data, q, tcp, LOCAL_WORLD_ALIGNED, J) (6 x 7)",
             [b, mask](std::size_t i) { do_not_optimize(b->arm.jacobian(b->states[i & mask].q)); });
  runner.add(group, "jacobian_dot", side,
             "computeJointJacobiansTimeVariation + getFrameJacobianTimeVariation (LWA)",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->states[i & mask];
               do_not_optimize(b->arm.jacobian_dot(s.q, s.dq));
             });
  runner.add(group, "tcp_pose", side, "forwardKinematics(model, data, q) + updateFramePlacement",
             [b, mask](std::size_t i) { do_not_optimize(b->arm.tcp_pose(b->states[i & mask].q)); });

  runner.add(group, "pose_law", side,
             "the full law for the 6-D pose task (reference_law.hpp task_law<7, 6>, nsforce's "
             "settings and unit scaling) on Pinocchio's all_terms, dJ/dq "
             "(computeJointKinematicHessians + getFrameKinematicHessian, LWA) and d/dt dJ/dq "
             "(Motion::cross), at the pose states",
             [b, mask](std::size_t i) {
               const std::size_t k = i & mask;
               do_not_optimize(b->arm.pose_law(b->pose_states[k], b->inputs[k], b->law, b->result));
               do_not_optimize(b->result);
             });
  runner.add(group, "pose_law_model_terms", side,
             "only the Pinocchio part of pose_law (all_terms, dJ/dq, d/dt dJ/dq), at the pose "
             "states",
             [b, mask](std::size_t i) {
               const SpatialState& s = b->pose_states[i & mask];
               do_not_optimize(b->arm.pose_law_terms(s.q, s.dq));
             });

  JsonObject meta;
  meta.add_string("model",
                  "7 JointModelRZ in series, built in code from SpatialRobot<7>::panda()'s joint "
                  "table (placement SE3(rpyToMatrix(origin_rpy), origin_xyz), Inertia(m, com, I "
                  "about the COM)); TCP = OP_FRAME SE3(rpyToMatrix(tcp_rpy), tcp_xyz) of joint 7; "
                  "model.gravity = (0, 0, -9.81)")
      .add_string("all_terms",
                  "crba + copy, computeCoriolisMatrix + C * dq, computeGeneralizedGravity, "
                  "computeJointJacobiansTimeVariation, getFrameJacobian, "
                  "getFrameJacobianTimeVariation (LOCAL_WORLD_ALIGNED)")
      .add_string("all_terms_reuse",
                  "crba + copy, computeGeneralizedGravity, computeCoriolisMatrix + C * dq, "
                  "getFrameJacobian, getFrameJacobianTimeVariation (on computeCoriolisMatrix's "
                  "data.J, data.dJ)")
      .add_string("all_terms_compute_all_terms",
                  "computeAllTerms + copy, C dq = nle - g, computeCoriolisMatrix, "
                  "getFrameJacobian, getFrameJacobianTimeVariation")
      .add_string("forward_terms", "computeAllTerms + copy, C dq = nle - g, getFrameJacobian")
      .add_string("pose_law",
                  "reference_law.hpp task_law<7, 6> (the full law, 6-D pose task, error (p_d - p; "
                  "log3(R_d R^T))) on all_terms + computeJointKinematicHessians + "
                  "getFrameKinematicHessian (LWA) + d/dt dJ/dq from data.J, data.dJ "
                  "(Motion::cross); kp diag(400, 400, 400, 100, 100, 100), kv diag(40, 40, 40, 20, "
                  "20, 20), kf 0.5 on z, kn 20, w_tau 0.01, w_man 1000, k_o 1, F = (0, 0, -10, 0, "
                  "0, 0), w = sqrt(det(D J J^T D)), D = diag(1, 1, 1, L, L, L), L = 0.1 m: the "
                  "settings of nsforce's panda/pose_law, checked against its step at every pose "
                  "state");
  return meta;
}

}  // namespace nsforce_bench
