"""nsforce.SpatialRobot against Pinocchio, on the Panda and random chains written as URDF files."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import nsforce as nf
import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

HALF_PI = np.pi / 2

# The Panda's arm (example-robot-data 6.0.0's panda.urdf), written here from its table: origin
# xyz, origin rpy, mass, com, (ixx, iyy, izz, ixy, ixz, iyz).
PANDA = [
    ((0, 0, 0.333), (0, 0, 0), 4.970684, (0.003875, 0.002081, -0.04762),
     (0.70337, 0.70661, 0.009117, -0.000139, 0.006772, 0.019169)),
    ((0, 0, 0), (-HALF_PI, 0, 0), 0.646926, (-0.003141, -0.02872, 0.003495),
     (0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 0.000704)),
    ((0, -0.316, 0), (HALF_PI, 0, 0), 3.228604, (0.027518, 0.039252, -0.066502),
     (0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805)),
    ((0.0825, 0, 0), (HALF_PI, 0, 0), 3.587895, (-0.05317, 0.104419, 0.027454),
     (0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641)),
    ((-0.0825, 0.384, 0), (-HALF_PI, 0, 0), 1.225946, (-0.011953, 0.041065, -0.038437),
     (0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 0.000229)),
    ((0, 0, 0), (HALF_PI, 0, 0), 1.666555, (0.060149, -0.014117, -0.010517),
     (0.001964, 0.004354, 0.005433, 0.000109, -0.001158, 0.000341)),
    ((0.088, 0, 0), (HALF_PI, 0, 0), 0.735522, (0.010517, -0.004252, 0.061597),
     (0.012516, 0.010027, 0.004815, -0.000428, -0.001196, -0.000741)),
]  # fmt: skip
PANDA_LOWER = (-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973)
PANDA_UPPER = (2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973)
PANDA_TORQUE = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)


def _matrix(six) -> np.ndarray:
    ixx, iyy, izz, ixy, ixz, iyz = six
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]], dtype=float)


def panda_table() -> dict:
    return {
        "origin_xyz": np.array([row[0] for row in PANDA], dtype=float),
        "origin_rpy": np.array([row[1] for row in PANDA], dtype=float),
        "axis": np.tile([0.0, 0.0, 1.0], (7, 1)),
        "mass": np.array([row[2] for row in PANDA]),
        "com": np.array([row[3] for row in PANDA], dtype=float),
        "inertia": np.array([_matrix(row[4]) for row in PANDA]),
        "tcp_xyz": np.array([0.0, 0.0, 0.107]),
        "tcp_rpy": np.zeros(3),
        "gravity": np.array([0.0, 0.0, -9.81]),
        "lower_limits": np.array(PANDA_LOWER),
        "upper_limits": np.array(PANDA_UPPER),
        "torque_limits": np.array(PANDA_TORQUE),
    }


def make_robot(table: dict) -> nf.SpatialRobot:
    return nf.SpatialRobot(**table)


CASES = {
    "panda": lambda random_table: panda_table(),
    "random6a": lambda random_table: random_table(np.random.default_rng(61), 6),
    "random6b": lambda random_table: random_table(np.random.default_rng(62), 6),
    "random7a": lambda random_table: random_table(np.random.default_rng(71), 7),
    "random7b": lambda random_table: random_table(np.random.default_rng(72), 7),
}


@pytest.fixture(params=sorted(CASES))
def case(request, tmp_path, random_spatial_table, spatial_pinocchio):
    table = CASES[request.param](random_spatial_table)
    path = spatial_pinocchio.write_urdf(tmp_path / f"{request.param}.urdf", table)
    model, frame = spatial_pinocchio.model(path, table["gravity"])
    return request.param, table, path, model, frame


def robot_terms(robot: nf.SpatialRobot, q, dq, tau) -> dict[str, np.ndarray]:
    """The robot's terms at one state, named as spatial_pinocchio.terms names Pinocchio's."""
    position, rotation = robot.tcp_pose(q)
    return {
        "tcp_position": position,
        "tcp_rotation": rotation,
        "mass_matrix": robot.mass_matrix(q),
        "coriolis_matrix": robot.coriolis_matrix(q, dq),
        "gravity_torque": robot.gravity_torque(q),
        "jacobian": robot.jacobian(q),
        "jacobian_dot": robot.jacobian_dot(q, dq),
        "forward_dynamics": robot.forward_dynamics(q, dq, tau),
        "coriolis_torque": robot.coriolis_torque(q, dq),
        "kinetic_energy": robot.kinetic_energy(q, dq),
    }


def test_pinocchio_reads_the_urdf_as_the_intended_chain(case):
    _, table, _, model, _ = case
    assert model.nq == model.nv == len(table["mass"])
    for i in range(model.nv):
        np.testing.assert_allclose(model.inertias[i + 1].mass, table["mass"][i], rtol=1e-15)


def test_every_term_matches_pinocchio(case, spatial_pinocchio):
    name, table, _, model, frame = case
    robot = make_robot(table)
    data = model.createData()
    for k, (q, dq, tau) in enumerate(spatial_pinocchio.states(robot.dof, seed=robot.dof)):
        spatial_pinocchio.assert_terms(
            robot_terms(robot, q, dq, tau),
            spatial_pinocchio.terms(model, data, frame, q, dq, tau),
            f"{name}, state {k}",
        )


def test_from_urdf_gives_the_constructors_robot(case, spatial_pinocchio):
    _, table, path, _, _ = case
    robot = make_robot(table)
    loaded = nf.SpatialRobot.from_urdf(path, tip="tcp", gravity=table["gravity"])
    assert loaded.dof == robot.dof
    np.testing.assert_allclose(loaded.mass, robot.mass, rtol=1e-15)
    np.testing.assert_allclose(loaded.axis, robot.axis, rtol=0, atol=1e-15)
    for q, dq, tau in spatial_pinocchio.states(robot.dof, seed=5):
        spatial_pinocchio.assert_rel(loaded.mass_matrix(q), robot.mass_matrix(q), "H", 1e-12)
        spatial_pinocchio.assert_rel(
            loaded.coriolis_matrix(q, dq), robot.coriolis_matrix(q, dq), "C", 1e-12
        )
        spatial_pinocchio.assert_rel(loaded.gravity_torque(q), robot.gravity_torque(q), "g", 1e-12)
        spatial_pinocchio.assert_rel(loaded.jacobian(q), robot.jacobian(q), "J", 1e-12)
        spatial_pinocchio.assert_rel(
            loaded.forward_dynamics(q, dq, tau), robot.forward_dynamics(q, dq, tau), "qdd", 1e-12
        )


def test_the_builtin_panda_is_the_table(tmp_path, spatial_pinocchio):
    panda = nf.SpatialRobot.panda()
    table = make_robot(panda_table())
    for q, dq, _ in spatial_pinocchio.states(7, seed=3):
        np.testing.assert_array_equal(panda.mass_matrix(q), table.mass_matrix(q))
        np.testing.assert_array_equal(panda.coriolis_matrix(q, dq), table.coriolis_matrix(q, dq))
        np.testing.assert_array_equal(panda.jacobian(q), table.jacobian(q))
    np.testing.assert_array_equal(panda.lower_limits, PANDA_LOWER)
    np.testing.assert_array_equal(panda.upper_limits, PANDA_UPPER)
    np.testing.assert_array_equal(panda.torque_limits, PANDA_TORQUE)
    loaded = nf.SpatialRobot.from_urdf(
        spatial_pinocchio.write_urdf(tmp_path / "p.urdf", panda_table()), "tcp"
    )
    np.testing.assert_allclose(loaded.lower_limits, PANDA_LOWER, rtol=1e-15)
    np.testing.assert_allclose(loaded.torque_limits, PANDA_TORQUE, rtol=1e-15)
    position, rotation = panda.tcp_pose(np.zeros(7))
    np.testing.assert_allclose(position, [0.088, 0.0, 0.926], rtol=0, atol=1e-15)
    np.testing.assert_allclose(rotation, np.diag([1.0, -1.0, -1.0]), rtol=0, atol=1e-15)


def test_inertia_rows_of_six_are_ixx_iyy_izz_ixy_ixz_iyz():
    table = panda_table()
    six = dict(table, inertia=np.array([row[4] for row in PANDA]))
    q = np.linspace(-1.0, 1.0, 7)
    np.testing.assert_array_equal(make_robot(six).mass_matrix(q), make_robot(table).mass_matrix(q))
    assert make_robot(table).jacobian_derivatives(q).shape == (7, 6, 7)


def _add_fixed_mass(robot_element):
    link = ET.SubElement(robot_element, "link", name="payload")
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "origin", xyz="0.05 0.0 0.02", rpy="0 0 0")
    ET.SubElement(inertial, "mass", value="0.7")
    ET.SubElement(
        inertial, "inertia", ixx="0.002", iyy="0.003", izz="0.004", ixy="0", ixz="0", iyz="0"
    )
    joint = ET.SubElement(robot_element, "joint", name="payload_joint", type="fixed")
    ET.SubElement(joint, "parent", link="link3")
    ET.SubElement(joint, "child", link="payload")
    ET.SubElement(joint, "origin", xyz="0.1 0.0 0.0", rpy="0.3 0 0")


def _add_branch(robot_element):
    link = ET.SubElement(robot_element, "link", name="branch")
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "mass", value="2.0")
    ET.SubElement(inertial, "inertia", ixx="0.1", iyy="0.1", izz="0.1", ixy="0", ixz="0", iyz="0")
    joint = ET.SubElement(robot_element, "joint", name="branch_joint", type="revolute")
    ET.SubElement(joint, "parent", link="link2")
    ET.SubElement(joint, "child", link="branch")
    ET.SubElement(joint, "axis", xyz="1 0 0")
    ET.SubElement(joint, "limit", lower="-1", upper="1", effort="1", velocity="1")


def test_from_urdf_lumps_fixed_links_and_ignores_branches(
    tmp_path, random_spatial_table, spatial_pinocchio
):
    table = random_spatial_table(np.random.default_rng(9), 6)
    plain = nf.SpatialRobot.from_urdf(
        spatial_pinocchio.write_urdf(tmp_path / "a.urdf", table), "tcp"
    )
    lumped_path = spatial_pinocchio.write_urdf(tmp_path / "b.urdf", table, _add_fixed_mass)
    lumped = nf.SpatialRobot.from_urdf(lumped_path, "tcp", gravity=table["gravity"])
    branched = nf.SpatialRobot.from_urdf(
        spatial_pinocchio.write_urdf(tmp_path / "c.urdf", table, _add_branch), "tcp"
    )
    np.testing.assert_allclose(lumped.mass[2], table["mass"][2] + 0.7, rtol=1e-15)
    model, _ = spatial_pinocchio.model(lumped_path, table["gravity"])
    data = model.createData()
    for q, _, _ in spatial_pinocchio.states(6, seed=11):
        mass = pin.crba(model, data, q).copy()
        spatial_pinocchio.assert_rel(
            lumped.mass_matrix(q), np.triu(mass) + np.triu(mass, 1).T, "lumped H"
        )
        spatial_pinocchio.assert_rel(
            lumped.gravity_torque(q), pin.computeGeneralizedGravity(model, data, q), "g"
        )
        np.testing.assert_array_equal(branched.mass_matrix(q), plain.mass_matrix(q))
        np.testing.assert_array_equal(branched.jacobian(q), plain.jacobian(q))


def test_from_urdf_refuses_what_it_cannot_model(tmp_path, random_spatial_table, spatial_pinocchio):
    table = random_spatial_table(np.random.default_rng(10), 6)
    path = spatial_pinocchio.write_urdf(tmp_path / "a.urdf", table)
    with pytest.raises(ValueError, match="tip 'nowhere' is not a link or frame"):
        nf.SpatialRobot.from_urdf(path, "nowhere")

    def prismatic(robot_element):
        for joint in robot_element.iter("joint"):
            if joint.get("name") == "joint4":
                joint.set("type", "prismatic")

    path = spatial_pinocchio.write_urdf(tmp_path / "b.urdf", table, prismatic)
    with pytest.raises(ValueError, match="joint 'joint4' on the chain to 'tcp' is not revolute"):
        nf.SpatialRobot.from_urdf(path, "tcp")
    # A base below the root: the chain starts after it, its joint's frame as the world.
    path = spatial_pinocchio.write_urdf(tmp_path / "c.urdf", table)
    sub = nf.SpatialRobot.from_urdf(path, "tcp", base="link2")
    assert sub.dof == 4
    model, frame = spatial_pinocchio.model(path, table["gravity"])
    data = model.createData()
    for q, _, _ in spatial_pinocchio.states(6, seed=13):
        pin.framesForwardKinematics(model, data, q)
        relative = data.oMf[model.getFrameId("link2")].inverse() * data.oMf[frame]
        position, rotation = sub.tcp_pose(q[2:])
        spatial_pinocchio.assert_rel(position, relative.translation, "TCP position from link2")
        spatial_pinocchio.assert_rel(rotation, relative.rotation, "TCP rotation from link2")


@pytest.mark.parametrize(
    ("field", "change", "message"),
    [
        ("mass", lambda t: t["mass"].__setitem__(2, -1.0), "joints[2].mass must be positive"),
        ("axis", lambda t: t["axis"].__setitem__(1, 0.0), "joints[1].axis must be non-zero"),
        ("com", lambda t: t["com"].__setitem__((3, 0), np.nan), "joints[3].com[0] must be finite"),
        ("origin_xyz", lambda t: t["origin_xyz"].__setitem__((0, 2), np.inf),
         "joints[0].origin_xyz[2] must be finite"),
        ("inertia", lambda t: t["inertia"].__setitem__((4, 0, 1), 0.5),
         "joints[4].inertia must be symmetric"),
        ("inertia", lambda t: t["inertia"].__setitem__(5, np.diag([0.1, 0.1, -0.1])),
         "joints[5].inertia must be positive definite"),
        ("inertia", lambda t: t["inertia"].__setitem__(5, np.diag([0.1, 0.02, 0.3])),
         "joints[5].inertia must be within the triangle inequality"),
        ("gravity", lambda t: t.__setitem__("gravity", np.array([0.0, np.nan, 0.0])),
         r"gravity\[1\] must be finite"),
    ],
)  # fmt: skip
def test_validation_names_the_field(field, change, message, random_spatial_table):
    table = random_spatial_table(np.random.default_rng(12), 6)
    change(table)
    with pytest.raises(ValueError, match=message.replace("[", r"\[").replace("]", r"\]")
                       if field != "gravity" else message):  # fmt: skip
        make_robot(table)


def test_shapes_are_checked():
    table = panda_table()
    with pytest.raises(ValueError, match="com"):
        make_robot(dict(table, com=np.zeros((6, 3))))
    with pytest.raises(ValueError, match="mass must have 1 to"):
        make_robot(dict(table, mass=np.ones(8)))
    robot = make_robot(table)
    with pytest.raises(ValueError, match="q"):
        robot.mass_matrix(np.zeros(6))
