// Bindings of SpatialRobot<kRuntimeJoints> (spatial_robot.hpp): the glue only, the model itself is
// compiled in instances_model.cpp (docs/developing.md#build-time).
#include <pybind11/pybind11.h>

#include <cstddef>
#include <limits>
#include <string>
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

/// One (N, 3) array of a per-joint vector field of the table.
template <typename Field>
py::array_t<double> joint_rows(const Robot& robot, Field field) {
  const int n = robot.joint_count();
  py::array_t<double> out({n, 3});
  auto view = out.mutable_unchecked<2>();
  for (int i = 0; i < n; ++i) {
    const Vector3& value = field(robot.joints()[static_cast<std::size_t>(i)]);
    for (int k = 0; k < 3; ++k) view(i, k) = value(k);
  }
  return out;
}

}  // namespace

void bind_spatial_robot(py::module_& module) {
  py::class_<Robot>(module, "SpatialRobot",
                    "Spatial serial arm of revolute joints from a URDF-like table (compiled; 1 to "
                    "MAX_JOINTS joints). Use nsforce.SpatialRobot.")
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
      .def_property_readonly("gravity", &Robot::gravity)
      .def_property_readonly("lower_limits", &Robot::lower_limits)
      .def_property_readonly("upper_limits", &Robot::upper_limits)
      .def_property_readonly("torque_limits", &Robot::torque_limits)
      .def_property_readonly("origin_xyz",
                             [](const Robot& robot) {
                               return joint_rows(robot,
                                                 [](const SpatialJoint& j) -> const Vector3& {
                                                   return j.origin_xyz;
                                                 });
                             })
      .def_property_readonly("origin_rpy",
                             [](const Robot& robot) {
                               return joint_rows(robot,
                                                 [](const SpatialJoint& j) -> const Vector3& {
                                                   return j.origin_rpy;
                                                 });
                             })
      .def_property_readonly("axis",
                             [](const Robot& robot) {
                               return joint_rows(robot,
                                                 [](const SpatialJoint& j) -> const Vector3& {
                                                   return j.axis;
                                                 });
                             })
      .def_property_readonly(
          "com",
          [](const Robot& robot) {
            return joint_rows(robot, [](const SpatialJoint& j) -> const Vector3& { return j.com; });
          })
      .def_property_readonly("mass",
                             [](const Robot& robot) {
                               const int n = robot.joint_count();
                               py::array_t<double> out(n);
                               auto view = out.mutable_unchecked<1>();
                               for (int i = 0; i < n; ++i) {
                                 view(i) = robot.joints()[static_cast<std::size_t>(i)].mass;
                               }
                               return out;
                             })
      .def_property_readonly("inertia",
                             [](const Robot& robot) {
                               const int n = robot.joint_count();
                               py::array_t<double> out({n, 3, 3});
                               auto view = out.mutable_unchecked<3>();
                               for (int i = 0; i < n; ++i) {
                                 const auto& in =
                                     robot.joints()[static_cast<std::size_t>(i)].inertia;
                                 for (int r = 0; r < 3; ++r) {
                                   for (int c = 0; c < 3; ++c) view(i, r, c) = in(r, c);
                                 }
                               }
                               return out;
                             })
      .def_property_readonly("tcp_xyz", [](const Robot& robot) { return robot.tcp().xyz; })
      .def_property_readonly("tcp_rpy", [](const Robot& robot) { return robot.tcp().rpy; })
      .def(
          "tcp_pose",
          [](const Robot& robot, py::handle q) {
            Robot::Data data(robot.joint_count());
            robot.forward_kinematics(angles(robot, q), data);
            return py::make_tuple(Vector3(data.tcp_position), Eigen::Matrix3d(data.tcp_rotation));
          },
          py::arg("q"))
      .def(
          "jacobian",
          [](const Robot& robot, py::handle q) { return robot.jacobian(angles(robot, q)); },
          py::arg("q"))
      .def(
          "jacobian_dot",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.jacobian_dot(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "jacobian_derivatives",
          [](const Robot& robot, py::handle q) {
            const auto derivatives = robot.jacobian_derivatives(angles(robot, q));
            const int n = robot.joint_count();
            py::array_t<double> out({n, 6, n});
            auto view = out.mutable_unchecked<3>();
            for (int k = 0; k < n; ++k) {
              for (int r = 0; r < 6; ++r) {
                for (int c = 0; c < n; ++c) {
                  view(k, r, c) = derivatives[static_cast<std::size_t>(k)](r, c);
                }
              }
            }
            return out;
          },
          py::arg("q"))
      .def(
          "mass_matrix",
          [](const Robot& robot, py::handle q) { return robot.mass_matrix(angles(robot, q)); },
          py::arg("q"))
      .def(
          "coriolis_matrix",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.coriolis_matrix(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "coriolis_torque",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.coriolis_torque(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "gravity_torque",
          [](const Robot& robot, py::handle q) { return robot.gravity_torque(angles(robot, q)); },
          py::arg("q"))
      .def(
          "forward_dynamics",
          [](const Robot& robot, py::handle q, py::handle dq, py::handle tau) {
            return robot.forward_dynamics(angles(robot, q), rates(robot, dq),
                                          vector_argument<Vector>(tau, "tau", Finite::required,
                                                                  robot.joint_count()));
          },
          py::arg("q"), py::arg("dq"), py::arg("tau"))
      .def(
          "kinetic_energy",
          [](const Robot& robot, py::handle q, py::handle dq) {
            return robot.kinetic_energy(angles(robot, q), rates(robot, dq));
          },
          py::arg("q"), py::arg("dq"))
      .def(
          "potential_energy",
          [](const Robot& robot, py::handle q) { return robot.potential_energy(angles(robot, q)); },
          py::arg("q"));
}

}  // namespace nsforce::bindings
