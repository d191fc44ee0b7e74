// nsforce benchmarks, MuJoCo peer (the `mujoco` wheel's libmujoco and headers; built with
// NSFORCE_BENCH_MUJOCO=ON).
//
// The same arm as MJCF, written in code from the parameters (every number printed with 17
// significant digits, so it is the same double): nested bodies with one hinge about z each, the
// inertial at (lc_i, 0, 0) with mass m_i and diaginertia (I_i, I_i, I_i) (only z enters planar
// motion), no geoms, no joint damping, armature, friction loss or limits, contacts disabled,
// gravity (g_x, g_y, 0), timestep 0.1 ms, integrator RK4 (and a copy with Euler). The torque is
// applied as qfrc_applied (held over the step, as in nsforce's Plant).
#include <mujoco/mujoco.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "timing.hpp"

namespace nsforce_bench {
namespace {

std::string number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  return buffer;
}

/// The MJCF text of the arm.
std::string arm_mjcf(const ArmParameters& arm, double timestep, const char* integrator) {
  std::string xml = "<mujoco model=\"nsforce_planar_arm\">\n";
  xml += "  <compiler angle=\"radian\"/>\n";
  xml += "  <option timestep=\"" + number(timestep) + "\" integrator=\"" + integrator +
         "\" gravity=\"" + number(arm.gravity(0)) + " " + number(arm.gravity(1)) + " 0\">\n";
  xml += "    <flag contact=\"disable\"/>\n";
  xml += "  </option>\n";
  xml += "  <worldbody>\n";
  std::string indent = "    ";
  for (int i = 0; i < kJoints; ++i) {
    const double offset = i == 0 ? 0.0 : arm.lengths(i - 1);
    const std::string inertia = number(arm.inertias(i));
    xml += indent + "<body name=\"link" + std::to_string(i + 1) + "\" pos=\"" + number(offset) +
           " 0 0\">\n";
    xml += indent + "  <joint name=\"joint" + std::to_string(i + 1) +
           "\" type=\"hinge\" axis=\"0 0 1\" damping=\"0\" armature=\"0\" frictionloss=\"0\"/>\n";
    xml += indent + "  <inertial pos=\"" + number(arm.com_distances(i)) + " 0 0\" mass=\"" +
           number(arm.masses(i)) + "\" diaginertia=\"" + inertia + " " + inertia + " " + inertia +
           "\"/>\n";
    indent += "  ";
  }
  xml += indent + "<site name=\"tcp\" pos=\"" + number(arm.lengths(kJoints - 1)) + " 0 0\"/>\n";
  for (int i = kJoints - 1; i >= 0; --i) {
    indent.resize(indent.size() - 2);
    xml += indent + "</body>\n";
  }
  xml += "  </worldbody>\n</mujoco>\n";
  return xml;
}

/// An mjModel and its mjData.
class MujocoArm {
 public:
  MujocoArm(const ArmParameters& arm, double timestep, const char* integrator)
      : xml_(arm_mjcf(arm, timestep, integrator)) {
    char error[1024] = "";
    mjSpec* spec = mj_parseXMLString(xml_.c_str(), nullptr, error, sizeof(error));
    if (spec == nullptr) throw std::runtime_error(std::string("MuJoCo: cannot parse: ") + error);
    model_ = mj_compile(spec, nullptr);
    const std::string compile_error = model_ == nullptr ? mjs_getError(spec) : "";
    mj_deleteSpec(spec);
    if (model_ == nullptr) throw std::runtime_error("MuJoCo: cannot compile: " + compile_error);
    if (model_->nq != kJoints || model_->nv != kJoints) {
      throw std::runtime_error("MuJoCo: the model has nq = " + std::to_string(model_->nq));
    }
    data_ = mj_makeData(model_);
    if (data_ == nullptr) throw std::runtime_error("MuJoCo: mj_makeData failed");
  }
  ~MujocoArm() {
    if (data_ != nullptr) mj_deleteData(data_);
    if (model_ != nullptr) mj_deleteModel(model_);
  }
  MujocoArm(const MujocoArm&) = delete;
  MujocoArm& operator=(const MujocoArm&) = delete;

  /// (q, dq) and the applied joint torque; time 0.
  void set_state(const State& s) noexcept {
    for (int i = 0; i < kJoints; ++i) {
      data_->qpos[i] = s.q(i);
      data_->qvel[i] = s.dq(i);
      data_->qfrc_applied[i] = s.tau(i);
    }
    data_->time = 0.0;
  }
  void forward() noexcept { mj_forward(model_, data_); }
  void step() noexcept { mj_step(model_, data_); }

  Vec4 qpos() const { return Eigen::Map<const Vec4>(data_->qpos); }
  Vec4 qvel() const { return Eigen::Map<const Vec4>(data_->qvel); }
  Vec4 qacc() const { return Eigen::Map<const Vec4>(data_->qacc); }
  /// Dense H after forward() (mj_fullM of the factorised-format qM; row-major == symmetric).
  Mat4 mass_matrix() const {
    Eigen::Matrix<double, kJoints, kJoints, Eigen::RowMajor> dense;
    mj_fullM(model_, data_, dense.data());
    return dense;
  }
  const mjData* data() const noexcept { return data_; }
  const std::string& xml() const noexcept { return xml_; }

 private:
  std::string xml_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

/// (q, dq) as one vector (fixed-size blocks: no comma initializer, whose dynamic-size blocks make
/// GCC 12 warn about unreachable AVX-512 code with -march=native).
Eigen::Matrix<double, 2 * kJoints, 1> stacked(const Vec4& q, const Vec4& dq) {
  Eigen::Matrix<double, 2 * kJoints, 1> out;
  out.head<kJoints>() = q;
  out.tail<kJoints>() = dq;
  return out;
}

void check_agreement(const PeerContext& context, Agreement& agreement) {
  const char* peer = "mujoco";
  for (const ModelCase& model : context.cases) {
    MujocoArm rk4(model.arm, context.plant_dt, "RK4");
    for (std::size_t index = 0; index < model.states.size(); ++index) {
      const State& s = model.states[index];
      const Expected& e = model.expected[index];
      const int i = static_cast<int>(index);
      rk4.set_state(s);
      rk4.forward();
      agreement.record("H (mj_fullM after mj_forward)", peer, model.label, i,
                       relative_difference(rk4.mass_matrix(), e.mass_matrix));
      agreement.record("forward dynamics (mj_forward qacc)", peer, model.label, i,
                       relative_difference(rk4.qacc(), e.forward_dynamics));
      rk4.set_state(s);
      rk4.step();
      const Eigen::Matrix<double, 2 * kJoints, 1> theirs = stacked(rk4.qpos(), rk4.qvel());
      const Eigen::Matrix<double, 2 * kJoints, 1> ours = stacked(e.next_q, e.next_dq);
      agreement.record("RK4 step state (q, dq) vs Plant<4>::step", peer, model.label, i,
                       relative_difference(theirs, ours));
      const Eigen::Matrix<double, 2 * kJoints, 1> start = stacked(s.q, s.dq);
      agreement.record("RK4 step increment (q1 - q0, dq1 - dq0)", peer, model.label, i,
                       relative_difference(Eigen::Matrix<double, 2 * kJoints, 1>(theirs - start),
                                           Eigen::Matrix<double, 2 * kJoints, 1>(ours - start)),
                       false, "stricter: no cancellation against the state; not gated");
    }
  }
}

}  // namespace

JsonObject register_mujoco(const PeerContext& context, Runner& runner, Agreement& agreement) {
  if (runner.options().check) check_agreement(context, agreement);

  struct Bench {
    Bench(const ArmParameters& arm, double dt) : rk4(arm, dt, "RK4"), euler(arm, dt, "Euler") {}
    MujocoArm rk4;
    MujocoArm euler;
    std::vector<State> states;
  };
  auto b = std::make_shared<Bench>(context.cases.front().arm, context.plant_dt);
  b->states = context.cases.front().states;
  const std::size_t mask = context.state_mask;
  const char* side = "mujoco";
  runner.add("dynamics", "forward_dynamics", side,
             "set qpos, qvel, qfrc_applied + mj_forward (qacc)", [b, mask](std::size_t i) {
               b->rk4.set_state(b->states[i & mask]);
               b->rk4.forward();
               do_not_optimize(b->rk4.data()->qacc[0]);
             });
  runner.add("plant", "rk4_step", side,
             "set qpos, qvel, qfrc_applied + mj_step, integrator RK4, dt 0.1 ms, contacts off",
             [b, mask](std::size_t i) {
               b->rk4.set_state(b->states[i & mask]);
               b->rk4.step();
               do_not_optimize(b->rk4.data()->qpos[0]);
             });
  runner.add("plant", "euler_step", side,
             "set qpos, qvel, qfrc_applied + mj_step, integrator Euler (semi-implicit), dt 0.1 ms",
             [b, mask](std::size_t i) {
               b->euler.set_state(b->states[i & mask]);
               b->euler.step();
               do_not_optimize(b->euler.data()->qpos[0]);
             });

  JsonObject meta;
  meta.add_string("version", mj_versionString())
      .add_string("library", "libmujoco.so from the mujoco wheel (prebuilt, its own flags)")
      .add_string("model",
                  "MJCF written in code: nested bodies, hinge z joints, inertial (lc_i, 0, 0), "
                  "mass m_i, diaginertia (I_i, I_i, I_i); no geoms, damping, armature, "
                  "frictionloss or limits; contact disabled; gravity (g_x, g_y, 0); timestep 1e-4; "
                  "torque as qfrc_applied")
      .add_string("mjcf", b->rk4.xml());
  return meta;
}

}  // namespace nsforce_bench
