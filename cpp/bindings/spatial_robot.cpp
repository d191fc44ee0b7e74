// Bindings of SpatialRobot<kRuntimeJoints> (spatial_robot.hpp): the glue only, the model itself is
// compiled in instances_model.cpp (docs/developing.md#build-time).
#include <pybind11/pybind11.h>

#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "arguments.hpp"
#include "bindings.hpp"

namespace nsforce::bindings {

namespace {

using Robot = SpatialRobot<kRuntimeJoints>;
using Vector = Robot::Vector;
using Vector3 = Eigen::Vector3d;

// Robot quantities exist only at finite states: non-finite q, dq or tau raise ValueError.
Vector angles(const Robot& robot, py::handle q) {
  return vector_argument<Vector>(q, "q", Finite::required, robot.joint_count());
}
Vector rates(const Robot& robot, py::handle dq) {
  return vector_argument<Vector>(dq, "dq", Finite::required, robot.joint_count());
}

/// `value` as a float64 array of `shape` (entries may be non-finite: the constructor names them).
py::array_t<double> table(const char* name, py::handle value, py::tuple shape) {
  return as_array(name, value, shape, false).cast<py::array_t<double>>();
}

/// The joint count of the table: the length of `mass` (ValueError unless 1-D).
int table_joints(py::handle mass) {
  const py::object array = py::module_::import("numpy").attr("asarray")(mass);
  const py::tuple shape = array.attr("shape");
  if (shape.size() != 1) {
    throw py::value_error("mass must be 1-D (one entry per joint), got shape " +
                          py::repr(shape).cast<std::string>());
  }
  return shape[0].cast<int>();
}

Robot make_robot(py::handle origin_xyz, py::handle origin_rpy, py::handle axis, py::handle mass,
                 py::handle com, py::handle inertia, py::handle tcp_xyz, py::handle tcp_rpy,
                 py::handle gravity, py::handle lower_limits, py::handle upper_limits,
                 py::handle torque_limits) {
  const int n = table_joints(mass);
  const auto rows3 = [n](const char* name, py::handle value) {
    return table(name, value, py::make_tuple(n, 3));
  };
  const auto xyz = rows3("origin_xyz", origin_xyz);
  const auto rpy = rows3("origin_rpy", origin_rpy);
  const auto axes = rows3("axis", axis);
  const auto centres = rows3("com", com);
  const auto masses = table("mass", mass, py::make_tuple(n));
  const int inertia_dims = py::module_::import("numpy").attr("ndim")(inertia).cast<int>();
  const auto inertias = inertia_dims == 2 ? table("inertia", inertia, py::make_tuple(n, 6))
                                          : table("inertia", inertia, py::make_tuple(n, 3, 3));
  const auto limit = [n](const char* name, py::handle value, double fallback) -> Vector {
    if (value.is_none()) return Vector::Constant(n, fallback);
    return vector_argument<Vector>(value, name, Finite::allowed, n);
  };
  const double inf = std::numeric_limits<double>::infinity();
  const Vector lower = limit("lower_limits", lower_limits, -inf);
  const Vector upper = limit("upper_limits", upper_limits, inf);
  const Vector torque = limit("torque_limits", torque_limits, inf);
  auto x = xyz.unchecked<2>();
  auto r = rpy.unchecked<2>();
  auto a = axes.unchecked<2>();
  auto c = centres.unchecked<2>();
  auto m = masses.unchecked<1>();
  std::vector<SpatialJoint> joints(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    SpatialJoint& joint = joints[static_cast<std::size_t>(i)];
    joint.origin_xyz = Vector3(x(i, 0), x(i, 1), x(i, 2));
    joint.origin_rpy = Vector3(r(i, 0), r(i, 1), r(i, 2));
    joint.axis = Vector3(a(i, 0), a(i, 1), a(i, 2));
    joint.com = Vector3(c(i, 0), c(i, 1), c(i, 2));
    joint.mass = m(i);
    if (inertia_dims == 2) {
      auto in = inertias.unchecked<2>();  // ixx iyy izz ixy ixz iyz
      joint.inertia << in(i, 0), in(i, 3), in(i, 4), in(i, 3), in(i, 1), in(i, 5), in(i, 4),
          in(i, 5), in(i, 2);
    } else {
      auto in = inertias.unchecked<3>();
      for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) joint.inertia(row, col) = in(i, row, col);
      }
    }
    joint.lower_limit = lower(i);
    joint.upper_limit = upper(i);
    joint.torque_limit = torque(i);
  }
  SpatialFrame tcp;
  tcp.xyz = vector_argument<Vector3>(tcp_xyz, "tcp_xyz", Finite::allowed);
  tcp.rpy = vector_argument<Vector3>(tcp_rpy, "tcp_rpy", Finite::allowed);
  return Robot(joints, tcp, vector_argument<Vector3>(gravity, "gravity", Finite::allowed));
}

/// A (rows, cols) float64 array from the column-major `values`: the model's results are returned
/// through these helpers, not through pybind11's Eigen conversion, which costs compile time per
/// matrix type.
py::array_t<double> column_major_array(const double* values, py::ssize_t rows, py::ssize_t cols) {
  py::array_t<double> out({rows, cols});
  auto view = out.mutable_unchecked<2>();
  for (py::ssize_t c = 0; c < cols; ++c) {
    for (py::ssize_t r = 0; r < rows; ++r) view(r, c) = values[c * rows + r];
  }
  return out;
}

template <typename Matrix>
py::array_t<double> matrix_array(const Matrix& m) {
  return column_major_array(m.data(), m.rows(), m.cols());
}

template <typename Vector>
py::array_t<double> vector_array(const Vector& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  auto view = out.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < v.size(); ++i) view(i) = v(i);
  return out;
}

/// The validated table as arrays: origin_xyz, origin_rpy, axis, com (n, 3), mass (n,), inertia
/// (n, 3, 3), tcp_xyz, tcp_rpy, gravity (3,), lower_limits, upper_limits, torque_limits (n,).
py::dict parameters(const Robot& robot) {
  const int n = robot.joint_count();
  py::array_t<double> xyz({n, 3});
  py::array_t<double> rpy({n, 3});
  py::array_t<double> axis({n, 3});
  py::array_t<double> com({n, 3});
  py::array_t<double> mass(n);
  py::array_t<double> inertia({n, 3, 3});
  auto x = xyz.mutable_unchecked<2>();
  auto r = rpy.mutable_unchecked<2>();
  auto a = axis.mutable_unchecked<2>();
  auto c = com.mutable_unchecked<2>();
  auto m = mass.mutable_unchecked<1>();
  auto in = inertia.mutable_unchecked<3>();
  for (int i = 0; i < n; ++i) {
    const SpatialJoint& joint = robot.joints()[static_cast<std::size_t>(i)];
    for (int k = 0; k < 3; ++k) {
      x(i, k) = joint.origin_xyz(k);
      r(i, k) = joint.origin_rpy(k);
      a(i, k) = joint.axis(k);
      c(i, k) = joint.com(k);
      for (int l = 0; l < 3; ++l) in(i, k, l) = joint.inertia(k, l);
    }
    m(i) = joint.mass;
  }
  py::dict out;
  out["origin_xyz"] = xyz;
  out["origin_rpy"] = rpy;
  out["axis"] = axis;
  out["mass"] = mass;
  out["com"] = com;
  out["inertia"] = inertia;
  out["tcp_xyz"] = vector_array(robot.tcp().xyz);
  out["tcp_rpy"] = vector_array(robot.tcp().rpy);
  out["gravity"] = vector_array(robot.gravity());
  out["lower_limits"] = vector_array(robot.lower_limits());
  out["upper_limits"] = vector_array(robot.upper_limits());
  out["torque_limits"] = vector_array(robot.torque_limits());
  return out;
}

// The methods: free functions of three signatures (not lambdas), so that pybind11 compiles its
// call machinery once per signature instead of once per method (compile time).
using Method1 = py::object (*)(const Robot&, py::handle);
using Method2 = py::object (*)(const Robot&, py::handle, py::handle);

py::object spatial_tcp_pose(const Robot& robot, py::handle q) {
  Robot::Data data(robot.joint_count());
  robot.forward_kinematics(angles(robot, q), data);
  return py::make_tuple(vector_array(data.tcp_position), matrix_array(data.tcp_rotation));
}
py::object spatial_joint_origins(const Robot& robot, py::handle q) {
  const int n = robot.joint_count();
  Robot::Data data(n);
  robot.forward_kinematics(angles(robot, q), data);
  py::array_t<double> out({n + 1, 3});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i <= n; ++i) {
    const Vector3& p =
        i < n ? data.origins[static_cast<std::size_t>(i)] : Vector3(data.tcp_position);
    for (int k = 0; k < 3; ++k) view(i, k) = p(k);
  }
  return std::move(out);
}
py::object spatial_jacobian(const Robot& robot, py::handle q) {
  return matrix_array(robot.jacobian(angles(robot, q)));
}
py::object spatial_jacobian_derivatives(const Robot& robot, py::handle q) {
  const auto derivatives = robot.jacobian_derivatives(angles(robot, q));
  const int n = robot.joint_count();
  py::array_t<double> out({n, 6, n});
  auto view = out.mutable_unchecked<3>();
  for (int k = 0; k < n; ++k) {
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < n; ++c) view(k, r, c) = derivatives[static_cast<std::size_t>(k)](r, c);
    }
  }
  return std::move(out);
}
py::object spatial_mass_matrix(const Robot& robot, py::handle q) {
  return matrix_array(robot.mass_matrix(angles(robot, q)));
}
py::object spatial_gravity_torque(const Robot& robot, py::handle q) {
  return vector_array(robot.gravity_torque(angles(robot, q)));
}
py::object spatial_potential_energy(const Robot& robot, py::handle q) {
  return py::float_(robot.potential_energy(angles(robot, q)));
}
py::object spatial_jacobian_dot(const Robot& robot, py::handle q, py::handle dq) {
  return matrix_array(robot.jacobian_dot(angles(robot, q), rates(robot, dq)));
}
py::object spatial_coriolis_matrix(const Robot& robot, py::handle q, py::handle dq) {
  return matrix_array(robot.coriolis_matrix(angles(robot, q), rates(robot, dq)));
}
py::object spatial_coriolis_torque(const Robot& robot, py::handle q, py::handle dq) {
  return vector_array(robot.coriolis_torque(angles(robot, q), rates(robot, dq)));
}
py::object spatial_kinetic_energy(const Robot& robot, py::handle q, py::handle dq) {
  return py::float_(robot.kinetic_energy(angles(robot, q), rates(robot, dq)));
}
py::object spatial_forward_dynamics(const Robot& robot, py::handle q, py::handle dq,
                                    py::handle tau) {
  const Vector torque = vector_argument<Vector>(tau, "tau", Finite::required, robot.joint_count());
  return vector_array(robot.forward_dynamics(angles(robot, q), rates(robot, dq), torque));
}

}  // namespace

void bind_spatial_robot(py::module_& module) {
  py::class_<Robot> spatial(module, "SpatialRobot",
                            "Spatial serial arm of revolute joints from a URDF-like table "
                            "(compiled; 1 to MAX_JOINTS joints). Use nsforce.SpatialRobot.");
  spatial
      .def(py::init(&make_robot), py::arg("origin_xyz"), py::arg("origin_rpy"), py::arg("axis"),
           py::arg("mass"), py::arg("com"), py::arg("inertia"), py::arg("tcp_xyz"),
           py::arg("tcp_rpy"), py::arg("gravity"), py::arg("lower_limits") = py::none(),
           py::arg("upper_limits") = py::none(), py::arg("torque_limits") = py::none())
      .def_static(
          "panda",
          [](py::handle gravity) {
            return Robot::panda(vector_argument<Vector3>(gravity, "gravity", Finite::allowed));
          },
          py::arg("gravity"))
      .def_property_readonly("dof", &Robot::joint_count)
      .def_property_readonly("parameters", &parameters,
                             "The validated table (axes normalised, inertias (n, 3, 3)), the TCP "
                             "frame, gravity and the limits, as a dict of float64 arrays.");
  const std::pair<const char*, Method1> of_q[] = {
      {"tcp_pose", &spatial_tcp_pose},
      {"joint_origins", &spatial_joint_origins},
      {"jacobian", &spatial_jacobian},
      {"jacobian_derivatives", &spatial_jacobian_derivatives},
      {"mass_matrix", &spatial_mass_matrix},
      {"gravity_torque", &spatial_gravity_torque},
      {"potential_energy", &spatial_potential_energy},
  };
  for (const auto& [name, method] : of_q) spatial.def(name, method, py::arg("q"));
  const std::pair<const char*, Method2> of_q_dq[] = {
      {"jacobian_dot", &spatial_jacobian_dot},
      {"coriolis_matrix", &spatial_coriolis_matrix},
      {"coriolis_torque", &spatial_coriolis_torque},
      {"kinetic_energy", &spatial_kinetic_energy},
  };
  for (const auto& [name, method] : of_q_dq) spatial.def(name, method, py::arg("q"), py::arg("dq"));
  spatial.def("forward_dynamics", &spatial_forward_dynamics, py::arg("q"), py::arg("dq"),
              py::arg("tau"));
}

}  // namespace nsforce::bindings
