"""Shared helpers for the nsforce pytest suite.

The suite runs with ``--import-mode=importlib``, so test modules cannot import this file; the
helpers are handed out as fixtures instead:

- ``rng``: a numpy Generator seeded from the test's own name (deterministic, independent per test).
- ``draw_params(rng, n)``: random physical parameters of an ``n``-link arm (:class:`RobotParams`).
- ``draw_state(rng, n)``: a random state ``(q, qd)``.
- ``pin_model(params)``: a Pinocchio model built from the PARAMETERS (never from nsforce output).
- ``assert_rel(a, b, tol)``: norm-wise relative agreement.
- ``reference``: the test's own forward kinematics and energies, computed from the parameters.
- ``random_spatial_table(rng, n, limits=False)``: the keyword parameters of a random ``n``-joint
  ``nsforce.SpatialRobot`` (random origins, axes, masses, centres of mass, inertias and gravity;
  joint and torque limits too with ``limits``); any ``n`` >= 1, also above the binding's
  ``kMaxRuntimeJoints`` (the 8-joint chains of ``tests/cpp/spatial_terms_tool.cpp``).
- ``spatial_pinocchio``: such a table as a URDF file (``write_urdf``), Pinocchio's model of it
  (``model``), random states (``states``), Pinocchio's terms at a state (``terms``) and their
  comparison with a spatial model's to a relative 1e-10 (``assert_terms``, ``assert_rel``), shared
  by ``test_spatial_robot.py`` (the binding) and ``test_cpp_checks.py`` (the 8-joint tool).
- ``robot_params_strategy(n)``: a Hypothesis strategy of :class:`RobotParams` in the same ranges as
  ``draw_params`` (for ``@given`` tests, drawn with ``data.draw``).

Hypothesis runs under one settings profile, registered here: ``ci`` (the default) is derandomised
with a fixed example count and no example database, so every run tries the same examples; ``dev``
explores (random, 2000 examples). Choose with ``pytest --hypothesis-profile=dev`` or the
``HYPOTHESIS_PROFILE`` environment variable.
"""

from __future__ import annotations

import os
import types
import xml.etree.ElementTree as ET
import zlib
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from hypothesis import settings
from hypothesis import strategies as st

settings.register_profile(
    "ci", derandomize=True, max_examples=100, deadline=None, database=None, print_blob=True
)
settings.register_profile("dev", max_examples=2000, deadline=None, print_blob=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))

GRAVITY_NORM = 9.81
TINY = 1e-300
# Ranges of the random arms (draw_params and robot_params_strategy).
LENGTH_RANGE = (0.1, 1.0)  # m
MASS_RANGE = (0.1, 5.0)  # kg
COM_FRACTION_RANGE = (0.05, 1.0)  # lc / l


def _inertia_bounds(rod: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Range of I for ``rod = m l^2``: 1 % of a uniform rod's ``m l^2 / 12`` to ``m l^2 / 3``."""
    return 0.01 * rod / 12.0, rod / 3.0


@dataclass(frozen=True)
class RobotParams:
    """Physical parameters of a planar arm, as drawn by the tests (SI units)."""

    lengths: np.ndarray
    masses: np.ndarray
    com_distances: np.ndarray
    inertias: np.ndarray
    gravity: np.ndarray

    @property
    def n(self) -> int:
        return len(self.lengths)

    def robot(self) -> nf.PlanarRobot:
        return nf.PlanarRobot(
            self.lengths, self.masses, self.com_distances, self.inertias, self.gravity
        )


def _draw_params(rng: np.random.Generator, n: int) -> RobotParams:
    lengths = rng.uniform(*LENGTH_RANGE, n)
    masses = rng.uniform(*MASS_RANGE, n)
    com_distances = rng.uniform(*COM_FRACTION_RANGE, n) * lengths
    rod = masses * lengths**2
    inertias = rng.uniform(*_inertia_bounds(rod))
    angle = rng.uniform(-np.pi, np.pi)
    gravity = GRAVITY_NORM * np.array([np.cos(angle), np.sin(angle)])
    return RobotParams(lengths, masses, com_distances, inertias, gravity)


def _robot_params_strategy(n: int) -> st.SearchStrategy[RobotParams]:
    """Hypothesis strategy of an ``n``-link arm in the ranges of :func:`_draw_params`."""

    def vector(low: float, high: float) -> st.SearchStrategy[np.ndarray]:
        return st.lists(st.floats(low, high), min_size=n, max_size=n).map(np.array)

    @st.composite
    def params(draw: st.DrawFn) -> RobotParams:
        lengths = draw(vector(*LENGTH_RANGE))
        masses = draw(vector(*MASS_RANGE))
        com_distances = draw(vector(*COM_FRACTION_RANGE)) * lengths
        low, high = _inertia_bounds(masses * lengths**2)
        inertias = low + draw(vector(0.0, 1.0)) * (high - low)
        angle = draw(st.floats(-np.pi, np.pi))
        gravity = GRAVITY_NORM * np.array([np.cos(angle), np.sin(angle)])
        return RobotParams(lengths, masses, com_distances, inertias, gravity)

    return params()


def _draw_state(rng: np.random.Generator, n: int) -> tuple[np.ndarray, np.ndarray]:
    return rng.uniform(-np.pi, np.pi, n), rng.uniform(-5.0, 5.0, n)


def _assert_rel(actual, expected, tol: float, what: str = "") -> None:
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} != {expected.shape}"
    error = np.linalg.norm(actual - expected)
    scale = max(np.linalg.norm(expected), TINY)
    assert error <= tol * scale, (
        f"{what}: relative error {error / scale:.3e} > {tol:.1e}\n"
        f"actual=\n{actual}\nexpected=\n{expected}"
    )


def _pin_model(params: RobotParams):
    """Pinocchio model of the arm from its parameters: revolute-z chain with a "tcp" frame."""
    import pinocchio as pin

    model = pin.Model()
    parent = 0
    for i in range(params.n):
        offset = 0.0 if i == 0 else params.lengths[i - 1]
        placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        inertia = pin.Inertia(
            params.masses[i],
            np.array([params.com_distances[i], 0.0, 0.0]),
            params.inertias[i] * np.eye(3),
        )
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    tcp = pin.SE3(np.eye(3), np.array([params.lengths[-1], 0.0, 0.0]))
    frame_id = model.addFrame(pin.Frame("tcp", parent, tcp, pin.FrameType.OP_FRAME))
    model.gravity.linear = np.array([params.gravity[0], params.gravity[1], 0.0])
    return model, frame_id


# ---- the tests' own reference kinematics, computed from the parameters only ----
def _absolute_angles(q) -> np.ndarray:
    return np.cumsum(q)


def _joint_points(params: RobotParams, q) -> np.ndarray:
    """Base, joints and TCP, shape (n + 1, 2); real or complex ``q`` (for complex steps)."""
    th = _absolute_angles(q)
    steps = params.lengths[:, None] * np.column_stack([np.cos(th), np.sin(th)])
    return np.vstack([np.zeros((1, 2), dtype=steps.dtype), np.cumsum(steps, axis=0)])


def _com_positions(params: RobotParams, q) -> np.ndarray:
    """Centres of mass of the links, shape (n, 2)."""
    th = _absolute_angles(q)
    direction = np.column_stack([np.cos(th), np.sin(th)])
    return _joint_points(params, q)[:-1] + params.com_distances[:, None] * direction


def _com_velocities(params: RobotParams, q, qd, h: float | None = 1e-6) -> np.ndarray:
    """COM velocities d p_c(q + t qd) / dt at t = 0, by differences of the COM positions.

    ``h`` > 0: central difference (truncation ~h^2, round-off ~1e-16 / h). ``h = None``: complex
    step ``Im p_c(q + i 1e-30 qd) / 1e-30``, free of cancellation, for nested differences.
    """
    q = np.asarray(q, dtype=float)
    qd = np.asarray(qd, dtype=float)
    if h is None:
        step = 1e-30
        return np.imag(_com_positions(params, q + 1j * step * qd)) / step
    return (_com_positions(params, q + h * qd) - _com_positions(params, q - h * qd)) / (2 * h)


def _kinetic_energy(params: RobotParams, q, qd, h: float | None = 1e-6) -> float:
    """Sum of 1/2 m |v_c|^2 + 1/2 I thd^2, with v_c from differences of the COM positions."""
    v_c = _com_velocities(params, q, qd, h)
    thd = np.cumsum(np.asarray(qd, dtype=float))
    return float(
        0.5 * np.sum(params.masses * np.sum(v_c**2, axis=1))
        + 0.5 * np.sum(params.inertias * thd**2)
    )


def _potential_energy(params: RobotParams, q) -> float:
    """-sum_i m_i g . p_ci (zero reference at the base)."""
    return float(-np.sum(params.masses * (_com_positions(params, q) @ params.gravity)))


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    quaternion = rng.normal(size=4)
    w, x, y, z = quaternion / np.linalg.norm(quaternion)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])  # fmt: skip


def _random_spatial_table(rng: np.random.Generator, n: int, limits: bool = False) -> dict:
    """Keywords of nsforce.SpatialRobot for a random n-joint chain, with gravity (and limits)."""
    inertias = []
    for _ in range(n):
        a, b = rng.uniform(0.005, 0.1, 2)
        c = rng.uniform(abs(a - b) + 1e-3, a + b - 1e-3)
        rotation = _random_rotation(rng)
        inertia = rotation @ np.diag([a, b, c]) @ rotation.T
        inertias.append(0.5 * (inertia + inertia.T))
    axes = rng.uniform(-1.0, 1.0, (n, 3))
    table = {
        "origin_xyz": rng.uniform(-0.3, 0.3, (n, 3)),
        "origin_rpy": rng.uniform(-np.pi, np.pi, (n, 3)),
        "axis": axes / np.linalg.norm(axes, axis=1, keepdims=True),
        "mass": rng.uniform(0.3, 4.0, n),
        "com": rng.uniform(-0.15, 0.15, (n, 3)),
        "inertia": np.array(inertias),
        "tcp_xyz": rng.uniform(-0.2, 0.2, 3),
        "tcp_rpy": rng.uniform(-np.pi, np.pi, 3),
        "gravity": rng.uniform(-10.0, 10.0, 3),
    }
    if limits:
        table["lower_limits"] = rng.uniform(-3.0, -0.5, n)
        table["upper_limits"] = rng.uniform(0.5, 3.0, n)
        table["torque_limits"] = rng.uniform(5.0, 100.0, n)
    return table


# ---- Spatial chains against Pinocchio (test_spatial_robot.py, test_cpp_checks.py). ----
SPATIAL_TOL = 1e-10
SPATIAL_STATES = 50
# The spatial model's terms, as a dict's keys (the names spatial_terms_tool prints), and the label
# of each in a failure message.
SPATIAL_TERMS = {
    "tcp_position": "TCP position",
    "tcp_rotation": "TCP rotation",
    "mass_matrix": "H vs crba",
    "coriolis_matrix": "C vs computeCoriolisMatrix",
    "gravity_torque": "g",
    "jacobian": "J",
    "jacobian_dot": "Jdot",
    "forward_dynamics": "aba",
    "coriolis_torque": "C dq vs rnea - g",
    "kinetic_energy": "kinetic energy",
}


def _inertia_six(inertia: np.ndarray) -> tuple[float, ...]:
    """``(ixx, iyy, izz, ixy, ixz, iyz)`` of a 3 x 3 inertia (kg m^2), URDF's order."""
    return (
        inertia[0, 0],
        inertia[1, 1],
        inertia[2, 2],
        inertia[0, 1],
        inertia[0, 2],
        inertia[1, 2],
    )


def _text(values) -> str:
    return " ".join(repr(float(v)) for v in values)


def _write_urdf(path: Path, table: dict, extra=None) -> Path:
    """A URDF of the chain: links link0 (base) .. linkN, joints joint1 .. jointN, a fixed tcp."""
    robot = ET.Element("robot", name="chain")
    ET.SubElement(robot, "link", name="link0")
    n = len(table["mass"])
    for i in range(n):
        link = ET.SubElement(robot, "link", name=f"link{i + 1}")
        inertial = ET.SubElement(link, "inertial")
        ET.SubElement(inertial, "origin", xyz=_text(table["com"][i]), rpy="0 0 0")
        ET.SubElement(inertial, "mass", value=repr(float(table["mass"][i])))
        names = ("ixx", "iyy", "izz", "ixy", "ixz", "iyz")
        six = _inertia_six(table["inertia"][i])
        ET.SubElement(
            inertial, "inertia", {k: repr(float(v)) for k, v in zip(names, six, strict=True)}
        )
        joint = ET.SubElement(robot, "joint", name=f"joint{i + 1}", type="revolute")
        ET.SubElement(joint, "parent", link=f"link{i}")
        ET.SubElement(joint, "child", link=f"link{i + 1}")
        ET.SubElement(
            joint, "origin", xyz=_text(table["origin_xyz"][i]), rpy=_text(table["origin_rpy"][i])
        )
        ET.SubElement(joint, "axis", xyz=_text(table["axis"][i]))
        lower = table.get("lower_limits", np.full(n, -10.0))[i]
        upper = table.get("upper_limits", np.full(n, 10.0))[i]
        effort = table.get("torque_limits", np.full(n, 100.0))[i]
        ET.SubElement(
            joint, "limit", lower=repr(float(lower)), upper=repr(float(upper)),
            effort=repr(float(effort)), velocity="2.0",
        )  # fmt: skip
    ET.SubElement(robot, "link", name="tcp")
    joint = ET.SubElement(robot, "joint", name="tcp_joint", type="fixed")
    ET.SubElement(joint, "parent", link=f"link{n}")
    ET.SubElement(joint, "child", link="tcp")
    ET.SubElement(joint, "origin", xyz=_text(table["tcp_xyz"]), rpy=_text(table["tcp_rpy"]))
    if extra is not None:
        extra(robot)
    ET.ElementTree(robot).write(path)
    return path


def _pinocchio_spatial_model(path: Path, gravity) -> tuple:
    """Pinocchio's model of the URDF file with the given gravity (m/s^2), and its tcp frame id."""
    import pinocchio as pin

    model = pin.buildModelFromUrdf(str(path))
    model.gravity.linear = np.asarray(gravity, dtype=float)
    return model, model.getFrameId("tcp")


def _spatial_states(n: int, seed: int) -> Iterator[tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """SPATIAL_STATES random states ``(q (rad), dq (rad/s), tau (N m))`` of an n-joint chain."""
    rng = np.random.default_rng(seed)
    for _ in range(SPATIAL_STATES):
        yield rng.uniform(-np.pi, np.pi, n), rng.uniform(-3.0, 3.0, n), rng.uniform(-20, 20, n)


def _pinocchio_terms(model, data, frame: int, q, dq, tau) -> dict[str, np.ndarray]:
    """Pinocchio's values of the SPATIAL_TERMS at one state (copies, not views of ``data``).

    H is crba's upper triangle mirrored, J and Jdot are the TCP frame's in LOCAL_WORLD_ALIGNED,
    C dq is ``rnea(q, dq, 0) - g`` and qdd is ``aba``.
    """
    import pinocchio as pin

    lwa = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    pin.forwardKinematics(model, data, q, dq)
    pin.updateFramePlacements(model, data)
    terms = {
        "tcp_position": data.oMf[frame].translation.copy(),
        "tcp_rotation": data.oMf[frame].rotation.copy(),
    }
    mass = pin.crba(model, data, q).copy()
    terms["mass_matrix"] = np.triu(mass) + np.triu(mass, 1).T
    terms["coriolis_matrix"] = pin.computeCoriolisMatrix(model, data, q, dq).copy()
    terms["gravity_torque"] = pin.computeGeneralizedGravity(model, data, q).copy()
    terms["jacobian"] = pin.computeFrameJacobian(model, data, q, frame, lwa).copy()
    pin.computeJointJacobiansTimeVariation(model, data, q, dq)
    pin.updateFramePlacements(model, data)
    terms["jacobian_dot"] = pin.getFrameJacobianTimeVariation(model, data, frame, lwa).copy()
    terms["forward_dynamics"] = pin.aba(model, data, q, dq, tau).copy()
    bias = pin.rnea(model, data, q, dq, np.zeros(model.nv)).copy()
    terms["coriolis_torque"] = bias - pin.computeGeneralizedGravity(model, data, q)
    pin.computeAllTerms(model, data, q, dq)
    terms["kinetic_energy"] = np.array(pin.computeKineticEnergy(model, data, q, dq))
    return terms


def _spatial_assert_rel(actual, expected, what: str, tol: float = SPATIAL_TOL) -> None:
    """Norm-wise relative agreement, relative to the larger of the two norms."""
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, f"{what}: shape {actual.shape} != {expected.shape}"
    error = np.linalg.norm(actual - expected)
    scale = max(np.linalg.norm(expected), np.linalg.norm(actual))
    assert error <= tol * scale, f"{what}: relative error {error / scale:.3e} > {tol:.0e}"


def _assert_spatial_terms(
    actual: dict[str, np.ndarray], expected: dict[str, np.ndarray], where: str = ""
) -> None:
    """Every one of the SPATIAL_TERMS of ``actual`` within SPATIAL_TOL of ``expected``'s.

    Parameters
    ----------
    actual, expected
        The terms by name (keys of SPATIAL_TERMS, all of them); vectors 1-D, matrices 2-D, the
        kinetic energy a single number.
    where
        Prefixed to a failure's message (the chain and the state).
    """
    prefix = f"{where}: " if where else ""
    assert sorted(actual) == sorted(SPATIAL_TERMS), f"{prefix}terms {sorted(actual)}"
    for name, label in SPATIAL_TERMS.items():
        if name == "kinetic_energy":
            np.testing.assert_allclose(
                np.asarray(actual[name]).item(), expected[name], rtol=SPATIAL_TOL,
                err_msg=f"{prefix}{label}",
            )  # fmt: skip
        else:
            _spatial_assert_rel(actual[name], expected[name], prefix + label)


@pytest.fixture
def rng(request: pytest.FixtureRequest) -> np.random.Generator:
    seed = zlib.crc32(f"{request.node.path.name}::{request.node.name}".encode())
    return np.random.default_rng(seed)


@pytest.fixture(scope="session")
def draw_params():
    return _draw_params


@pytest.fixture(scope="session")
def draw_state():
    return _draw_state


@pytest.fixture(scope="session")
def robot_params_strategy():
    return _robot_params_strategy


@pytest.fixture(scope="session")
def pin_model():
    return _pin_model


@pytest.fixture(scope="session")
def assert_rel():
    return _assert_rel


@pytest.fixture(scope="session")
def reference():
    return types.SimpleNamespace(
        joint_points=_joint_points,
        com_positions=_com_positions,
        kinetic_energy=_kinetic_energy,
        potential_energy=_potential_energy,
    )


@pytest.fixture(scope="session")
def random_spatial_table():
    return _random_spatial_table


@pytest.fixture(scope="session")
def spatial_pinocchio():
    return types.SimpleNamespace(
        tol=SPATIAL_TOL,
        states_per_chain=SPATIAL_STATES,
        inertia_six=_inertia_six,
        write_urdf=_write_urdf,
        model=_pinocchio_spatial_model,
        states=_spatial_states,
        terms=_pinocchio_terms,
        assert_terms=_assert_spatial_terms,
        assert_rel=_spatial_assert_rel,
    )
