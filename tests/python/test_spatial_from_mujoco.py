"""SpatialRobot.from_mujoco against the constructor's robot and against MuJoCo's own dynamics.

The Panda and random chains are written as MJCF with body frames that are not the joint frames:
every body's axes are turned by a random rotation from its joint's frame, its joint sits at a
non-zero ``pos`` inside it, its inertial frame has a ``quat``, and the random chains' joints have
a non-zero ``ref`` (so MuJoCo's bodies are given at ``qpos = ref``).
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ET

import nsforce as nf
import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

TOL = 1e-10
STATES = 50
FIELDS = ("origin_xyz", "origin_rpy", "axis", "mass", "com", "inertia", "tcp_xyz", "tcp_rpy")


def _rotation(rng: np.random.Generator) -> np.ndarray:
    """A random rotation: a random unit quaternion, turned into a matrix by MuJoCo."""
    quaternion = rng.normal(size=4)
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, quaternion / np.linalg.norm(quaternion))
    return matrix.reshape(3, 3)


def _rpy(rpy) -> np.ndarray:
    (cr, cp, cy), (sr, sp, sy) = np.cos(rpy), np.sin(rpy)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def _about(axis, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


def _pose(rotation=None, translation=(0.0, 0.0, 0.0)) -> np.ndarray:
    pose = np.eye(4)
    pose[:3, :3] = np.eye(3) if rotation is None else rotation
    pose[:3, 3] = translation
    return pose


def _text(values) -> str:
    return " ".join(repr(float(v)) for v in np.ravel(values))


def _quat(rotation: np.ndarray) -> str:
    quaternion = np.zeros(4)
    mujoco.mju_mat2Quat(quaternion, np.ascontiguousarray(rotation).ravel())
    return _text(quaternion)


def panda_table() -> dict:
    panda = nf.SpatialRobot.panda()
    names = (*FIELDS, "gravity", "lower_limits", "upper_limits", "torque_limits")
    return {name: getattr(panda, name) for name in names}


def _inertial(body, mass: float, com, inertia: np.ndarray) -> None:
    """``<inertial>`` with a quat: the principal axes of ``inertia`` (body axes)."""
    moments, axes = np.linalg.eigh(inertia)
    if np.linalg.det(axes) < 0:
        axes[:, 0] = -axes[:, 0]
    ET.SubElement(
        body, "inertial", pos=_text(com), quat=_quat(axes), mass=repr(float(mass)),
        diaginertia=_text(moments),
    )  # fmt: skip


def write_mjcf(table: dict, rng, ref: bool, hand: bool = False, payload: bool = False):
    """MJCF of the chain: bodies link1 .. linkN, hinges joint1 .. jointN, the TCP site ``tcp``.

    ``hand`` hangs a welded body ``hand`` (with mass) from the last link and puts the site on it;
    ``payload`` welds a body ``payload`` to link3 (both change the dynamics from the table's).
    """
    n = len(table["mass"])
    root = ET.Element("mujoco", model="chain")
    ET.SubElement(root, "compiler", angle="radian", autolimits="true")
    ET.SubElement(root, "option", gravity=_text(table["gravity"]))
    parent, parent_pose = ET.SubElement(root, "worldbody"), np.eye(4)
    joint_pose = np.eye(4)  # F_i at q = ref, in the world
    refs = rng.uniform(-1.0, 1.0, n) if ref else np.zeros(n)
    for i in range(n):
        axis = table["axis"][i]
        joint_pose = (
            joint_pose
            @ _pose(_rpy(table["origin_rpy"][i]), table["origin_xyz"][i])
            @ _pose(_about(axis, refs[i]))
        )
        spin, anchor = _rotation(rng), rng.uniform(-0.1, 0.1, 3)
        body_pose = joint_pose @ _pose(spin) @ _pose(None, -anchor)
        local = np.linalg.inv(parent_pose) @ body_pose
        body = ET.SubElement(
            parent, "body", name=f"link{i + 1}", pos=_text(local[:3, 3]), quat=_quat(local[:3, :3])
        )
        _inertial(
            body,
            table["mass"][i],
            spin.T @ table["com"][i] + anchor,
            spin.T @ table["inertia"][i] @ spin,
        )
        ET.SubElement(
            body, "joint", name=f"joint{i + 1}", type="hinge", pos=_text(anchor),
            axis=_text(spin.T @ axis), ref=repr(float(refs[i])),
            range=_text((table["lower_limits"][i], table["upper_limits"][i])),
            actuatorfrcrange=_text((-table["torque_limits"][i], table["torque_limits"][i])),
        )  # fmt: skip
        if payload and i == 2:
            weld = _pose(_rotation(rng), rng.uniform(-0.2, 0.2, 3))
            welded = ET.SubElement(
                body, "body", name="payload", pos=_text(weld[:3, 3]), quat=_quat(weld[:3, :3])
            )
            _inertial(welded, 0.7, rng.uniform(-0.05, 0.05, 3), np.diag([0.002, 0.003, 0.004]))
        parent, parent_pose = body, body_pose
    site_pose = (
        np.linalg.inv(parent_pose) @ joint_pose @ _pose(_rpy(table["tcp_rpy"]), table["tcp_xyz"])
    )
    if hand:
        weld = _pose(_rotation(rng), rng.uniform(-0.1, 0.1, 3))
        parent = ET.SubElement(
            parent, "body", name="hand", pos=_text(weld[:3, 3]), quat=_quat(weld[:3, :3])
        )
        _inertial(parent, 0.6, (0.0, 0.0, 0.03), np.diag([0.003, 0.0025, 0.0017]))
        site_pose = np.linalg.inv(weld) @ site_pose
    ET.SubElement(
        parent, "site", name="tcp", pos=_text(site_pose[:3, 3]), quat=_quat(site_pose[:3, :3])
    )
    return root


def add_fingers(root: ET.Element) -> None:
    """Two fingers (slide joints, with mass) on the hand, and a welded pad on one of them."""
    hand = next(body for body in root.iter("body") if body.get("name") == "hand")
    for side in (1, -1):
        finger = ET.SubElement(hand, "body", name=f"finger{side:+d}", pos=f"0 {0.04 * side} 0.06")
        ET.SubElement(finger, "joint", name=f"slide{side:+d}", type="slide", axis=f"0 {side} 0")
        _inertial(finger, 0.015, (0, 0, 0.01), np.diag([2e-6, 2e-6, 1e-6]))
    pad = ET.SubElement(finger, "body", name="pad", pos="0 0 0.02")
    _inertial(pad, 0.005, (0, 0, 0), np.diag([1e-7, 1e-7, 1e-7]))


def load(root: ET.Element):
    return mujoco.MjModel.from_xml_string(ET.tostring(root, encoding="unicode"))


def assert_rel(actual, expected, what: str, tol: float = TOL, worst=None) -> None:
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} != {expected.shape}"
    error = np.linalg.norm(actual - expected)
    scale = max(np.linalg.norm(expected), np.linalg.norm(actual))
    if worst is not None:
        worst[what] = max(worst.get(what, 0.0), error / scale)
    assert error <= tol * scale, f"{what}: relative error {error / scale:.3e} > {tol:.0e}"


def _states(n: int, seed: int):
    rng = np.random.default_rng(seed)
    for _ in range(STATES):
        yield rng.uniform(-np.pi, np.pi, n), rng.uniform(-3.0, 3.0, n), rng.uniform(-20, 20, n)


def check_against_mujoco(robot: nf.SpatialRobot, model, seed: int, worst=None) -> None:
    """H vs mj_fullM, C dq + g vs qfrc_bias, J vs mj_jacSite, Jdot vs mj_jacDot, the TCP pose vs
    site_xpos / site_xmat, forward dynamics vs qacc_smooth (no actuators, no passive forces).
    """
    data = mujoco.MjData(model)
    site = model.site("tcp").id
    n = model.nv
    assert robot.dof == n
    for q, dq, tau in _states(n, seed):
        data.qpos[:], data.qvel[:], data.qfrc_applied[:] = q, dq, tau
        mujoco.mj_forward(model, data)
        mass = np.zeros((n, n))
        mujoco.mj_fullM(model, data, mass)
        assert_rel(robot.mass_matrix(q), mass, "H vs mj_fullM", worst=worst)
        bias = robot.coriolis_torque(q, dq) + robot.gravity_torque(q)
        assert_rel(bias, data.qfrc_bias, "C dq + g vs qfrc_bias", worst=worst)
        assert_rel(
            robot.coriolis_matrix(q, dq) @ dq + robot.gravity_torque(q),
            data.qfrc_bias,
            "C(q, dq) dq + g vs qfrc_bias",
            worst=worst,
        )
        jacp, jacr = np.zeros((3, n)), np.zeros((3, n))
        mujoco.mj_jacSite(model, data, jacp, jacr, site)
        assert_rel(robot.jacobian(q), np.vstack([jacp, jacr]), "J vs mj_jacSite", worst=worst)
        mujoco.mj_jacDot(model, data, jacp, jacr, data.site_xpos[site], model.site_bodyid[site])
        assert_rel(
            robot.jacobian_dot(q, dq), np.vstack([jacp, jacr]), "Jdot vs mj_jacDot", worst=worst
        )
        position, rotation = robot.tcp_pose(q)
        assert_rel(position, data.site_xpos[site], "TCP position", worst=worst)
        assert_rel(rotation, data.site_xmat[site].reshape(3, 3), "TCP rotation", worst=worst)
        assert_rel(
            robot.forward_dynamics(q, dq, tau), data.qacc_smooth, "qdd vs qacc_smooth", worst=worst
        )


def check_against_constructor(loaded: nf.SpatialRobot, robot: nf.SpatialRobot, seed: int) -> None:
    assert loaded.dof == robot.dof
    for q, dq, tau in _states(robot.dof, seed):
        assert_rel(loaded.mass_matrix(q), robot.mass_matrix(q), "H")
        assert_rel(loaded.coriolis_matrix(q, dq), robot.coriolis_matrix(q, dq), "C")
        assert_rel(loaded.coriolis_torque(q, dq), robot.coriolis_torque(q, dq), "C dq")
        assert_rel(loaded.gravity_torque(q), robot.gravity_torque(q), "g")
        assert_rel(loaded.jacobian(q), robot.jacobian(q), "J")
        assert_rel(loaded.jacobian_dot(q, dq), robot.jacobian_dot(q, dq), "Jdot")
        for got, want, what in zip(loaded.tcp_pose(q), robot.tcp_pose(q), ("p", "R"), strict=True):
            assert_rel(got, want, f"TCP {what}")
        assert_rel(loaded.forward_dynamics(q, dq, tau), robot.forward_dynamics(q, dq, tau), "qdd")


def _random_case(random_table, seed: int, n: int, frames_seed: int):
    table = random_table(np.random.default_rng(seed), n, limits=True)
    return table, np.random.default_rng(frames_seed), True


# name -> (table, the generator of the MJCF's body frames, whether the joints have a ref), from
# the random_spatial_table fixture
CASES = {
    "panda": lambda random_table: (panda_table(), np.random.default_rng(1), False),
    "random6a": lambda random_table: _random_case(random_table, 61, 6, 2),
    "random6b": lambda random_table: _random_case(random_table, 62, 6, 3),
    "random7a": lambda random_table: _random_case(random_table, 71, 7, 4),
    "random7b": lambda random_table: _random_case(random_table, 72, 7, 5),
}


@pytest.fixture(params=sorted(CASES))
def case(request, random_spatial_table):
    table, rng, ref = CASES[request.param](random_spatial_table)
    return table, load(write_mjcf(table, rng, ref=ref))


def test_from_mujoco_gives_the_constructors_robot(case):
    table, model = case
    loaded = nf.SpatialRobot.from_mujoco(model, "tcp")
    check_against_constructor(loaded, nf.SpatialRobot(**table), seed=loaded.dof)
    np.testing.assert_allclose(loaded.mass, table["mass"], rtol=1e-15)
    np.testing.assert_allclose(loaded.gravity, table["gravity"], rtol=1e-15)
    for limit in ("lower_limits", "upper_limits", "torque_limits"):
        np.testing.assert_allclose(getattr(loaded, limit), table[limit], rtol=1e-15)


def test_from_mujoco_matches_mujocos_dynamics(case):
    _, model = case
    check_against_mujoco(nf.SpatialRobot.from_mujoco(model, "tcp"), model, seed=7)


def test_the_table_matches_mujocos_dynamics(case):
    """The MJCF writer's check: the constructor's robot is MuJoCo's model of the same file."""
    table, model = case
    check_against_mujoco(nf.SpatialRobot(**table), model, seed=8)


def test_welded_bodies_are_lumped_into_their_link(random_spatial_table):
    table = random_spatial_table(np.random.default_rng(9), 6, limits=True)
    model = load(write_mjcf(table, np.random.default_rng(6), ref=True, hand=True, payload=True))
    lumped = nf.SpatialRobot.from_mujoco(model, "tcp")
    np.testing.assert_allclose(lumped.mass[2], table["mass"][2] + 0.7, rtol=1e-15)
    np.testing.assert_allclose(lumped.mass[5], table["mass"][5] + 0.6, rtol=1e-15)
    check_against_mujoco(lumped, model, seed=10)


def test_side_branches_are_ignored_and_named(random_spatial_table):
    table = random_spatial_table(np.random.default_rng(11), 7, limits=True)
    plain = write_mjcf(table, np.random.default_rng(7), ref=True, hand=True)
    branched = write_mjcf(table, np.random.default_rng(7), ref=True, hand=True)
    add_fingers(branched)
    robot = nf.SpatialRobot.from_mujoco(load(plain), "tcp")
    with pytest.warns(UserWarning, match=r"left out.*'finger\+1'.*'finger-1'.*'pad'"):
        fingered = nf.SpatialRobot.from_mujoco(load(branched), "tcp")
    for field in (*FIELDS, "gravity", "lower_limits", "upper_limits", "torque_limits"):
        np.testing.assert_array_equal(getattr(fingered, field), getattr(robot, field), field)
    check_against_mujoco(robot, load(plain), seed=12)


# A hand-written arm as MJCF is usually written: degrees, defaults, inertias from geoms (and one
# fullinertia), euler angles, quaternions that turn by 90 degrees about y (rpy's gimbal lock), a
# welded base on the world and a welded flange carrying the site.
UR_LIKE = """
<mujoco model="ur-like">
  <compiler angle="degree"/>
  <option gravity="0.3 -0.2 -9.81"/>
  <default>
    <joint axis="0 0 1" range="-360 360"/>
    <geom type="capsule" size="0.05" density="800"/>
  </default>
  <worldbody>
    <body name="base" pos="0 0 0.1">
      <geom type="cylinder" size="0.08 0.05"/>
      <body name="shoulder" pos="0 0 0.163">
        <joint name="j1"/>
        <geom fromto="0 0 0 0 0.1 0"/>
        <body name="upper" pos="0 0.138 0" quat="0.707107 0 0.707107 0">
          <joint name="j2" axis="0 1 0" pos="0 0 0.01"/>
          <geom fromto="0 0 0 0 0 0.425"/>
          <body name="fore" pos="0 -0.131 0.425" euler="10 20 30">
            <joint name="j3" axis="0 1 0"/>
            <geom fromto="0 0 0 0 0 0.392" size="0.04"/>
            <body name="wrist1" pos="0 0 0.392" quat="0.707107 0 0.707107 0">
              <joint name="j4" axis="0 1 0"/>
              <inertial pos="0 0.1 0" mass="1.2"
                        fullinertia="0.003 0.002 0.0025 0.0001 -0.0002 0.00005"/>
              <body name="wrist2" pos="0 0.127 0">
                <joint name="j5"/>
                <geom type="box" size="0.03 0.04 0.05" euler="0 45 0"/>
                <body name="wrist3" pos="0 0 0.1">
                  <joint name="j6" axis="0 1 0"/>
                  <geom type="sphere" size="0.04"/>
                  <body name="flange" pos="0 0.1 0" quat="0.707107 -0.707107 0 0">
                    <geom type="box" size="0.02 0.02 0.01"/>
                    <site name="tcp" pos="0 0 0.05" euler="0 0 90"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>
"""


def test_a_hand_written_arm_matches_mujoco():
    model = mujoco.MjModel.from_xml_string(UR_LIKE)
    robot = nf.SpatialRobot.from_mujoco(model, "tcp")
    np.testing.assert_allclose(robot.lower_limits, np.full(6, -2 * np.pi), rtol=1e-15)
    np.testing.assert_allclose(robot.gravity, [0.3, -0.2, -9.81], rtol=1e-15)
    check_against_mujoco(robot, model, seed=14)


def test_actuator_force_ranges_are_torque_limits():
    root = write_mjcf(panda_table(), np.random.default_rng(1), ref=False)
    for joint in root.iter("joint"):
        del joint.attrib["actuatorfrcrange"]
    actuators = ET.SubElement(root, "actuator")
    ET.SubElement(actuators, "motor", joint="joint1", gear="2", forcerange="-30 40")
    ET.SubElement(actuators, "motor", joint="joint2", forcerange="-5 5")
    ET.SubElement(actuators, "motor", joint="joint2", forcerange="-7 7")
    ET.SubElement(actuators, "motor", joint="joint3")
    robot = nf.SpatialRobot.from_mujoco(load(root), "tcp")
    np.testing.assert_array_equal(robot.torque_limits, [60.0, 12.0, *[np.inf] * 5])


def test_a_model_without_gravity_gives_none():
    root = write_mjcf(panda_table(), np.random.default_rng(1), ref=False)
    ET.SubElement(root.find("option"), "flag", gravity="disable")
    robot = nf.SpatialRobot.from_mujoco(load(root), "tcp")
    np.testing.assert_array_equal(robot.gravity, np.zeros(3))


def _chain(random_table, change=None):
    table = random_table(np.random.default_rng(13), 6, limits=True)
    root = write_mjcf(table, np.random.default_rng(8), True)
    if change is not None:
        change({body.get("name"): body for body in root.iter("body")}, root)
    return load(root)


def _set_joint(name: str, **attributes):
    def change(bodies, root):
        next(j for j in root.iter("joint") if j.get("name") == name).attrib.update(attributes)

    return change


def _free_base(bodies, root):
    world = root.find("worldbody")
    base = ET.SubElement(world, "body", name="base", pos="0 0 0.5")
    ET.SubElement(base, "freejoint", name="root")
    _inertial(base, 3.0, (0, 0, 0), np.diag([0.1, 0.1, 0.1]))
    world.remove(bodies["link1"])
    base.append(bodies["link1"])


def _second_hinge(bodies, root):
    ET.SubElement(bodies["link2"], "joint", name="extra", type="hinge", axis="1 0 0")


def _mocap_base(bodies, root):
    world = root.find("worldbody")
    base = ET.SubElement(world, "body", name="base", mocap="true", pos="0 0 0.5")
    world.remove(bodies["link1"])
    base.append(bodies["link1"])


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (_set_joint("joint3", type="slide"),
         "joint 'joint3' of MuJoCo body 'link3' on the chain to site 'tcp' is a slide joint"),
        (_set_joint("joint4", type="ball", range="0 1"),
         "joint 'joint4' of MuJoCo body 'link4' .* ball joint"),
        (_free_base, "joint 'root' of MuJoCo body 'base' .* free joint"),
        (_second_hinge, r"MuJoCo body 'link2' .* has 2 joints \['joint2', 'extra'\]"),
        (_mocap_base, "MuJoCo body 'base' on the chain to site 'tcp' is a mocap body"),
        (lambda bodies, root: bodies["link4"].set("gravcomp", "1"),
         "MuJoCo body 'link4' has gravcomp=1.0"),
        (_set_joint("joint2", armature="0.1"),
         r"joint 'joint2' has armature=0.1: SpatialRobot has no rotor inertia term"),
        (_set_joint("joint5", damping="0.5"), "joint 'joint5' has damping=0.5"),
        (_set_joint("joint1", frictionloss="0.2"), "joint 'joint1' has frictionloss=0.2"),
        (_set_joint("joint6", stiffness="3"), "joint 'joint6' has stiffness=3.0"),
    ],
)  # fmt: skip
def test_what_the_model_cannot_hold_is_refused(change, message, random_spatial_table):
    model = _chain(random_spatial_table, change)
    with pytest.raises(ValueError, match=message):
        nf.SpatialRobot.from_mujoco(model, "tcp")


def test_refusals_of_the_site_the_masses_and_the_inertias(random_spatial_table):
    model = _chain(random_spatial_table)
    with pytest.raises(ValueError, match=r"site 'nowhere' is not in the MuJoCo model; its sites "
                       r"are \['tcp'\]"):  # fmt: skip
        nf.SpatialRobot.from_mujoco(model, "nowhere")
    link = {name: model.body(name).id for name in ("link2", "link3", "link4", "link5")}
    model.body_inertia[link["link4"]] = (0.1, 0.1, -0.01)
    with pytest.raises(ValueError, match=r"MuJoCo body 'link4'.* is not positive definite"):
        nf.SpatialRobot.from_mujoco(model, "tcp")
    model = _chain(random_spatial_table)
    model.body_inertia[link["link5"]] = (0.1, 0.02, 0.3)
    with pytest.raises(ValueError, match=r"MuJoCo body 'link5'.* breaks the triangle inequality"):
        nf.SpatialRobot.from_mujoco(model, "tcp")
    model = _chain(random_spatial_table)
    model.body_inertia[link["link5"]] = (0.1, 0.2, 0.3 * (1 + 1e-10))  # within the tolerance
    nf.SpatialRobot.from_mujoco(model, "tcp")
    model.body_mass[link["link3"]] = 0.0
    model.body_inertia[link["link3"]] = 0.0
    with pytest.raises(ValueError, match=r"MuJoCo body 'link3' .* needs a positive mass"):
        nf.SpatialRobot.from_mujoco(model, "tcp")
    model = _chain(random_spatial_table)
    model.jnt_axis[model.joint("joint2").id] = 0.0
    with pytest.raises(ValueError, match=r"joints\[1\].axis must be non-zero.*"
                       r"joints\[1\] is body 'link2'"):  # fmt: skip
        nf.SpatialRobot.from_mujoco(model, "tcp")


def test_a_site_with_no_hinge_below_it_is_refused(random_spatial_table):
    root = write_mjcf(
        random_spatial_table(np.random.default_rng(14), 6, limits=True),
        np.random.default_rng(9),
        True,
    )
    ET.SubElement(root.find("worldbody"), "site", name="on_the_floor")
    with pytest.raises(ValueError, match="no hinge joint between the world and site 'on_the_"):
        nf.SpatialRobot.from_mujoco(load(root), "on_the_floor")
    with pytest.raises(TypeError, match=r"must be a mujoco\.MjModel"):
        nf.SpatialRobot.from_mujoco("chain.xml", "tcp")


def test_without_mujoco_the_message_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "mujoco", None)
    with pytest.raises(ImportError, match="pip install mujoco"):
        nf.SpatialRobot.from_mujoco(None, "tcp")
