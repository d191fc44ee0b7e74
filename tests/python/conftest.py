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
  joint and torque limits too with ``limits``).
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
import zlib
from dataclasses import dataclass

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
