"""The benchmarks' inputs: states of the paper run (moving, and in contact with wall and bar)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from nsforce.control import TaskReference
from nsforce.scenarios import Scenario
from nsforce.simulation import simulate
from nsforce.spatial_robot import SpatialRobot

OSC_DAMPING = 2.0
"""Joint damping of the basic operational-space law's null space (N m s/rad)."""
STATE_COUNT = 8
"""States of the paper run the per-step benchmarks cycle through (one per batch)."""


@dataclass(frozen=True)
class State:
    """One state of the paper run and the task reference at its time."""

    q: np.ndarray
    dq: np.ndarray
    tau: np.ndarray
    reference: TaskReference
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    force: np.ndarray
    measured_force: np.ndarray


def paper_states(scenario: Scenario, count: int) -> tuple[list[State], list[State]]:
    """``count`` states of the paper run after the wait, and ``count`` with wall and bar contact."""
    result = simulate(scenario)
    plant = scenario.plant()
    desired_force = np.array(scenario.path.force, dtype=float)

    def state(k: int) -> State:
        position, velocity, acceleration = scenario.path.reference(float(result.t[k]))
        return State(
            q=np.array(result.q[k]),
            dq=np.array(result.dq[k]),
            tau=np.array(result.torque[k]),
            reference=TaskReference(position, velocity, acceleration, desired_force),
            position=position,
            velocity=velocity,
            acceleration=acceleration,
            force=desired_force,
            measured_force=np.array(result.force[k]),
        )

    moving = np.flatnonzero(result.t >= scenario.path.wait)  # the path starts moving
    if result.status != "ok" or len(moving) < count:
        raise RuntimeError(f"the paper run is not usable for the benchmark ({result.status})")
    chosen = moving[np.linspace(0, len(moving) - 1, count).round().astype(int)]
    touching = [
        k
        for k in range(len(result.t))
        if (c := plant.contacts(result.q[k], result.dq[k])).wall_contact and c.obstacle_contact
    ]
    if not touching:
        raise RuntimeError("the paper run has no state with wall and bar contact")
    contact = [touching[i] for i in np.linspace(0, len(touching) - 1, count).round().astype(int)]
    return [state(int(k)) for k in chosen], [state(int(k)) for k in contact]


PANDA_READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])
"""The Panda's ready pose (rad): the spatial benchmarks' states are around it."""


def panda_states(robot: SpatialRobot, count: int) -> list[State]:
    """``count`` states of the Panda near its ready pose, with pose-task references nearby.

    Each reference is a few cm and a tenth of a radian from the TCP's pose (fixed seed: the same
    states in every run).
    """
    rng = np.random.default_rng(7)
    states = []
    for _ in range(count):
        q = PANDA_READY + rng.uniform(-0.3, 0.3, 7)
        dq = rng.uniform(-0.5, 0.5, 7)
        position, rotation = robot.tcp_pose(q)
        turn = _rotation(rng.uniform(-0.1, 0.1, 3))
        target = position + rng.uniform(-0.03, 0.03, 3)
        velocity = rng.uniform(-0.1, 0.1, 6)
        acceleration = rng.uniform(-0.5, 0.5, 6)
        force = np.r_[0.0, 0.0, -10.0, 0.0, 0.0, 0.0]
        states.append(
            State(
                q=q,
                dq=dq,
                tau=rng.uniform(-5.0, 5.0, 7),
                reference=TaskReference(
                    target, velocity, acceleration, force, orientation=turn @ rotation
                ),
                position=target,
                velocity=velocity,
                acceleration=acceleration,
                force=force,
                measured_force=force + rng.uniform(-1.0, 1.0, 6),
            )
        )
    return states


def _rotation(v: np.ndarray) -> np.ndarray:
    """exp([v]x), Rodrigues' formula (v non-zero)."""
    angle = float(np.linalg.norm(v))
    k = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]]) / angle
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * k @ k


def namespace(s: State, **extra: Any) -> dict[str, Any]:
    """The names a benchmark statement sees at state ``s`` (``q``, ``dq``, ``tau``, ...)."""
    return {"q": s.q, "dq": s.dq, "tau": s.tau, "reference": s.reference, **extra}
