"""The peers, Pinocchio and MuJoCo from Python: their models of the paper's arm and benchmarks.

Each peer is checked against nsforce before it is timed (where the two compute the same thing).
"""

from __future__ import annotations

import importlib
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from types import ModuleType
from typing import Any

import numpy as np

from nsforce import _core
from nsforce.bench.inputs import OSC_DAMPING, State, namespace
from nsforce.bench.timing import Benchmark, make_benchmark
from nsforce.control import Controller, ControllerGains
from nsforce.plant import Plant
from nsforce.robot import PlanarRobot

INSTALL_HINT = "pip install 'nsforce[bench]'"
AGREEMENT_TOLERANCE = 1e-9
"""Largest norm-wise relative difference a peer may show where it computes what nsforce does."""

# The peers' arm, from the paper's numbers (the paper's experiment, docs/method.md#defaults), not
# from nsforce: 4 links of 0.25 m, masses 1, 0.8, 0.6, 0.5 kg, centre of mass mid-link,
# I = m l^2 / 12 (gravity is read from PlanarRobot.paper().gravity).
PAPER_LENGTHS: tuple[float, ...] = (0.25, 0.25, 0.25, 0.25)
PAPER_MASSES: tuple[float, ...] = (1.0, 0.8, 0.6, 0.5)
PAPER_COM_DISTANCES: tuple[float, ...] = tuple(0.5 * length for length in PAPER_LENGTHS)
PAPER_INERTIAS: tuple[float, ...] = tuple(
    mass * length**2 / 12.0 for mass, length in zip(PAPER_MASSES, PAPER_LENGTHS, strict=True)
)

PEER_BENCHMARKS: dict[str, tuple[str, ...]] = {
    "pinocchio": (
        "dynamics/mass_matrix/pinocchio",
        "dynamics/coriolis_matrix/pinocchio",
        "dynamics/inverse_dynamics/pinocchio",
        "dynamics/forward_dynamics/pinocchio",
        "controller/basic_osc_step/pinocchio",
    ),
    "mujoco": (
        "plant/step/mujoco",
        "plant/mj_step/mujoco",
    ),
}
"""Ids of each peer's benchmarks (run when the peer is importable)."""
PEER_MODULES: dict[str, str] = {"pinocchio": "pinocchio", "mujoco": "mujoco"}
"""The module each peer is imported from (``pinocchio`` comes with the ``pin`` wheel)."""


@dataclass(frozen=True)
class AgreementCheck:
    """Worst norm-wise relative difference ``|a - b| / max(|a|, |b|)`` over the states."""

    quantity: str
    peer: str
    worst: float
    states: int
    tolerance: float = AGREEMENT_TOLERANCE

    @property
    def passed(self) -> bool:
        """Whether the worst difference is within the tolerance (NaN fails)."""
        return bool(self.worst <= self.tolerance)


def _relative(a: Any, b: Any) -> float:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    scale = max(float(np.linalg.norm(a)), float(np.linalg.norm(b)))
    difference = float(np.linalg.norm(a - b))
    return difference / scale if scale > 0.0 else difference


def check_agreement(
    quantity: str, peer: str, pairs: Iterable[tuple[Any, Any]], checks: list[AgreementCheck]
) -> None:
    """Append to ``checks`` the worst relative difference of the ``(peer, nsforce)`` pairs."""
    values = [_relative(a, b) for a, b in pairs]
    worst = max(values, key=lambda v: math.inf if math.isnan(v) else v)
    checks.append(AgreementCheck(quantity, peer, worst, len(values)))


def import_peer(name: str, notes: list[str]) -> ModuleType | None:
    """The peer's module, or ``None`` with a note when it cannot be imported."""
    try:
        return importlib.import_module(PEER_MODULES[name])
    except ImportError as error:
        if isinstance(error, ModuleNotFoundError) and error.name == PEER_MODULES[name]:
            notes.append(f"{name} not installed: {INSTALL_HINT} (its benchmarks are skipped)")
        else:
            notes.append(
                f"{name} not importable ({error}): {INSTALL_HINT} (its benchmarks are skipped)"
            )
        return None


def pinocchio_model(pin: ModuleType, gravity: Sequence[float]) -> tuple[Any, Any, int]:
    """The paper's arm in Pinocchio, from the paper's numbers: ``(model, data, tcp frame id)``.

    Four revolute-z joints in series, joint ``i`` at ``(l_{i-1}, 0, 0)`` of joint ``i - 1``; link
    ``i`` of mass ``m_i`` with its centre of mass at ``(l_i / 2, 0, 0)`` and rotational inertia
    ``m_i l_i^2 / 12`` about z; the TCP an operational frame at ``(l_4, 0, 0)`` of joint 4;
    ``model.gravity`` = ``(g_x, g_y, 0)``.
    """
    model = pin.Model()
    parent = 0
    for i in range(len(PAPER_LENGTHS)):
        offset = 0.0 if i == 0 else PAPER_LENGTHS[i - 1]
        placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        lever = np.array([PAPER_COM_DISTANCES[i], 0.0, 0.0])
        inertia = pin.Inertia(PAPER_MASSES[i], lever, PAPER_INERTIAS[i] * np.eye(3))
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    tcp = pin.SE3(np.eye(3), np.array([PAPER_LENGTHS[-1], 0.0, 0.0]))
    frame = model.addFrame(pin.Frame("tcp", parent, tcp, pin.FrameType.OP_FRAME))
    model.gravity.linear = np.array([float(gravity[0]), float(gravity[1]), 0.0])
    return model, model.createData(), frame


def pinocchio_osc_step(
    pin: ModuleType, model: Any, data: Any, frame: int, gains: ControllerGains, damping: float
) -> Callable[..., np.ndarray]:
    """An operational-space step in Python on Pinocchio and numpy (the peer of the basic law).

    Returns ``step(q, dq, position, velocity, acceleration, force, measured_force) -> tau``::

        H, C, g   crba, computeCoriolisMatrix, computeGeneralizedGravity
        J, Jdot   computeJointJacobiansTimeVariation + frame Jacobian and its time variation
                  (LOCAL_WORLD_ALIGNED, rows x, y); x from the frame placement
        M       = (J H^-1 J^T)^-1,  Jbar = H^-1 J^T M
        xdd_c   = xdd_d + Kv (xd_d - J dq) + Kp (x_d - x) + Kf (F_d - F_E)
        tau_0   = -d dq
        tau     = J^T (M (xdd_c - Jdot dq) + F_E) + C dq + g + (I - J^T Jbar^T) tau_0

    the basic law of nsforce's ``Controller`` with ``null_space_law="posture"`` and zero posture
    stiffness (``J^T F_E`` is the force feed-forward of eq. 11).
    """
    kp, kv, kf = (np.array(matrix) for matrix in (gains.kp, gains.kv, gains.kf))
    world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    crba = pin.crba
    coriolis = pin.computeCoriolisMatrix
    gravity = pin.computeGeneralizedGravity
    jacobians_dot = pin.computeJointJacobiansTimeVariation
    frame_placement = pin.updateFramePlacement
    frame_jacobian = pin.getFrameJacobian
    frame_jacobian_dot = pin.getFrameJacobianTimeVariation
    solve = np.linalg.solve

    def step(
        q: np.ndarray,
        dq: np.ndarray,
        position: np.ndarray,
        velocity: np.ndarray,
        acceleration: np.ndarray,
        force: np.ndarray,
        measured_force: np.ndarray,
    ) -> np.ndarray:
        h = crba(model, data, q)
        c = coriolis(model, data, q, dq)
        g = gravity(model, data, q)
        jacobians_dot(model, data, q, dq)
        x = frame_placement(model, data, frame).translation[:2]
        j = frame_jacobian(model, data, frame, world)[:2]
        j_dot = frame_jacobian_dot(model, data, frame, world)[:2]
        h_inv_jt = solve(h, j.T)
        task_inertia = solve(j @ h_inv_jt, np.eye(2))
        jbar = h_inv_jt @ task_inertia
        xdd_c = (
            acceleration
            + kv @ (velocity - j @ dq)
            + kp @ (position - x)
            + kf @ (force - measured_force)
        )
        tau_0 = -damping * dq
        task_force = task_inertia @ (xdd_c - j_dot @ dq) + measured_force - jbar.T @ tau_0
        return j.T @ task_force + c @ dq + g + tau_0

    return step


def mujoco_mjcf(gravity: Sequence[float], timestep: float = _core.DEFAULT_PLANT_STEP) -> str:
    """The paper's arm as MJCF, from the paper's numbers (every number as Python's ``repr``).

    Nested bodies with one hinge about z each, the inertial at ``(l_i / 2, 0, 0)`` with mass ``m_i``
    and ``diaginertia`` ``(I_i, I_i, I_i)`` (only z enters planar motion); no geoms, joint damping,
    armature, friction loss or limits; contacts disabled; gravity ``(g_x, g_y, 0)``; integrator
    RK4 at ``timestep`` (the torque goes in ``qfrc_applied``, held over the step as in ``Plant``).
    """
    body = []
    for i, (length, mass, com, inertia) in enumerate(
        zip(PAPER_LENGTHS, PAPER_MASSES, PAPER_COM_DISTANCES, PAPER_INERTIAS, strict=True)
    ):
        offset = 0.0 if i == 0 else PAPER_LENGTHS[i - 1]
        pad = "  " * (i + 2)
        body.append(
            f'{pad}<body name="link{i + 1}" pos="{offset!r} 0 0">\n'
            f'{pad}  <joint name="joint{i + 1}" type="hinge" axis="0 0 1" damping="0" '
            f'armature="0" frictionloss="0"/>\n'
            f'{pad}  <inertial pos="{com!r} 0 0" mass="{mass!r}" '
            f'diaginertia="{inertia!r} {inertia!r} {inertia!r}"/>\n'
        )
        if i == len(PAPER_LENGTHS) - 1:
            body.append(f'{pad}  <site name="tcp" pos="{length!r} 0 0"/>\n')
    closing = "".join("  " * (i + 2) + "</body>\n" for i in reversed(range(len(PAPER_LENGTHS))))
    return (
        '<mujoco model="nsforce_paper_arm">\n'
        '  <compiler angle="radian"/>\n'
        f'  <option timestep="{float(timestep)!r}" integrator="RK4" '
        f'gravity="{float(gravity[0])!r} {float(gravity[1])!r} 0">\n'
        '    <flag contact="disable"/>\n'
        "  </option>\n"
        "  <worldbody>\n" + "".join(body) + closing + "  </worldbody>\n</mujoco>\n"
    )


def pinocchio_benchmarks(
    pin: ModuleType,
    robot: PlanarRobot,
    states: list[State],
    osc: Controller,
    checks: list[AgreementCheck],
) -> list[Benchmark]:
    model, data, frame = pinocchio_model(pin, robot.gravity)
    osc_step = pinocchio_osc_step(pin, model, data, frame, ControllerGains(), OSC_DAMPING)
    qdd = [robot.forward_dynamics(s.q, s.dq, s.tau) for s in states]
    peer = "pinocchio"
    check_agreement(
        "H: pin.crba vs mass_matrix",
        peer,
        ((pin.crba(model, data, s.q), robot.mass_matrix(s.q)) for s in states),
        checks,
    )
    check_agreement(
        "C: computeCoriolisMatrix vs coriolis_matrix",
        peer,
        (
            (pin.computeCoriolisMatrix(model, data, s.q, s.dq), robot.coriolis_matrix(s.q, s.dq))
            for s in states
        ),
        checks,
    )
    inverse_dynamics = [
        robot.mass_matrix(s.q) @ a
        + robot.coriolis_matrix(s.q, s.dq) @ s.dq
        + robot.gravity_torque(s.q)
        for s, a in zip(states, qdd, strict=True)
    ]
    check_agreement(
        "pin.rnea vs H qdd + C dq + g",
        peer,
        (
            (pin.rnea(model, data, s.q, s.dq, a), tau)
            for s, a, tau in zip(states, qdd, inverse_dynamics, strict=True)
        ),
        checks,
    )
    check_agreement(
        "qdd: pin.aba vs forward_dynamics",
        peer,
        ((pin.aba(model, data, s.q, s.dq, s.tau), a) for s, a in zip(states, qdd, strict=True)),
        checks,
    )
    check_agreement(
        "basic OSC torque vs Controller.step (posture law)",
        peer,
        (
            (
                osc_step(
                    s.q, s.dq, s.position, s.velocity, s.acceleration, s.force, s.measured_force
                ),
                osc.step(s.q, s.dq, s.reference, s.measured_force).torque,
            )
            for s in states
        ),
        checks,
    )
    spaces = [
        namespace(
            s,
            pin=pin,
            model=model,
            data=data,
            qdd=a,
            osc_step=osc_step,
            x_d=s.position,
            v_d=s.velocity,
            a_d=s.acceleration,
            f_d=s.force,
            f_e=s.measured_force,
        )
        for s, a in zip(states, qdd, strict=True)
    ]
    return [
        make_benchmark(
            "dynamics/mass_matrix/pinocchio",
            "pin.crba",
            "pin.crba(model, data, q)",
            "pin.crba(model, data, q)",
            spaces,
        ),
        make_benchmark(
            "dynamics/coriolis_matrix/pinocchio",
            "pin.computeCoriolisMatrix",
            "pin.computeCoriolisMatrix(model, data, q, dq)",
            "pin.computeCoriolisMatrix(model, data, q, dq)",
            spaces,
        ),
        make_benchmark(
            "dynamics/inverse_dynamics/pinocchio",
            "pin.rnea",
            "pin.rnea(model, data, q, dq, qdd) (no nsforce counterpart in Python)",
            "pin.rnea(model, data, q, dq, qdd)",
            spaces,
        ),
        make_benchmark(
            "dynamics/forward_dynamics/pinocchio",
            "pin.aba",
            "pin.aba(model, data, q, dq, tau)",
            "pin.aba(model, data, q, dq, tau)",
            spaces,
        ),
        make_benchmark(
            "controller/basic_osc_step/pinocchio",
            "OSC step, Pinocchio + numpy",
            "pinocchio_osc_step: crba, computeCoriolisMatrix, computeGeneralizedGravity, "
            "computeJointJacobiansTimeVariation, frame J and Jdot, then the law in numpy",
            "osc_step(q, dq, x_d, v_d, a_d, f_d, f_e)",
            spaces,
        ),
    ]


def mujoco_benchmarks(
    mujoco: ModuleType,
    robot: PlanarRobot,
    states: list[State],
    free_plant: Plant,
    checks: list[AgreementCheck],
) -> tuple[list[Benchmark], str]:
    xml = mujoco_mjcf(robot.gravity, free_plant.dt)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)

    def mj_next(s: State) -> np.ndarray:
        data.qpos[:] = s.q
        data.qvel[:] = s.dq
        data.qfrc_applied[:] = s.tau
        mujoco.mj_step(model, data)
        return np.concatenate([data.qpos, data.qvel])

    check_agreement(
        "RK4 step: mj_step vs Plant.step (no contact)",
        "mujoco",
        ((mj_next(s), np.concatenate(free_plant.step(s.q, s.dq, s.tau))) for s in states),
        checks,
    )
    spaces = [namespace(s, mujoco=mujoco, model=model, data=data) for s in states]
    load = "data.qpos[:] = q; data.qvel[:] = dq; data.qfrc_applied[:] = tau"
    return [
        make_benchmark(
            "plant/step/mujoco",
            "mj_step, state in and out",
            "set qpos, qvel, qfrc_applied from numpy, mujoco.mj_step (RK4 0.1 ms, contacts "
            "off), copy qpos and qvel out: Plant.step's inputs and outputs",
            f"{load}; mujoco.mj_step(model, data); q1 = data.qpos.copy(); dq1 = data.qvel.copy()",
            spaces,
        ),
        make_benchmark(
            "plant/mj_step/mujoco",
            "mj_step alone",
            "mujoco.mj_step(model, data) (RK4 0.1 ms, contacts off), the state kept in MjData "
            "(set, with qfrc_applied, before each batch, untimed)",
            "mujoco.mj_step(model, data)",
            spaces,
            setup=load,
        ),
    ], xml


__all__ = [
    "AGREEMENT_TOLERANCE",
    "INSTALL_HINT",
    "PAPER_COM_DISTANCES",
    "PAPER_INERTIAS",
    "PAPER_LENGTHS",
    "PAPER_MASSES",
    "PEER_BENCHMARKS",
    "PEER_MODULES",
    "AgreementCheck",
    "mujoco_mjcf",
    "pinocchio_model",
    "pinocchio_osc_step",
]
