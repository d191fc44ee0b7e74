"""Static presses on either plant: the penetration a contact settles at under a steady push.

The check of the MuJoCo contact mapping (``docs/spatial.md#mujoco-as-the-plant``): the same press
run on our plant and on MuJoCo's scene must settle at the same penetration. :func:`table_press`
is the experiment's own: the scenario's controller holds the path's start pose and presses the
table with ``F_d``. :func:`pole_press` pushes a link into a pole with a joint-space spring
around a pose past the contact (gravity compensated, the arm much softer than the pole, so that
the force is set by the arm and the penetration by the contact's stiffness).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nsforce._validation import FloatArray
from nsforce.mujoco_plant import MujocoPlant, NsforcePlant, Plant, closed_loop, reference_function
from nsforce.scenarios.spatial import SpatialScenario

PLANT_NAMES = ("nsforce", "mujoco")


@dataclass(frozen=True)
class StaticPress:
    """Where a press settled on one plant.

    Attributes
    ----------
    plant : str
        ``"nsforce"`` or ``"mujoco"``.
    contact : str
        ``"table"`` or ``"pole"``.
    penetration : float
        The contact's penetration at the end (m): our plant's ``pen``, MuJoCo's ``-dist``.
    force : float
        The magnitude of the contact's force on the robot at the end (N).
    contacts : int
        The number of contacts of that kind at the end (one for a clean press).
    """

    plant: str
    contact: str
    penetration: float
    force: float
    contacts: int


def make_plant(scenario: SpatialScenario, plant: str, q0: FloatArray, dq0: FloatArray) -> Plant:
    """A plant of ``scenario`` at ``(q0, dq0)``: ours (``"nsforce"``) or MuJoCo's scene."""
    if plant == "nsforce":
        return NsforcePlant(scenario, q0, dq0)
    if plant == "mujoco":
        return MujocoPlant(scenario, q0, dq0)
    raise ValueError(f"plant must be one of {PLANT_NAMES}, got {plant!r}")


def _settled(plant: Plant, plant_name: str, kind: str, link: int | None = None) -> StaticPress:
    found = [c for c in plant.contacts() if c.kind == kind and (link is None or c.link == link)]
    if not found:
        raise ValueError(f"the {kind} press on the {plant_name} plant ended without contact")
    deepest = max(found, key=lambda contact: contact.penetration)
    return StaticPress(
        plant_name,
        kind,
        deepest.penetration,
        float(np.linalg.norm(deepest.force)),
        len(found),
    )


def table_press(scenario: SpatialScenario, plant: str, *, duration: float = 0.4) -> StaticPress:
    """The scenario's controller pressing the table at the path's start, held for ``duration`` s.

    The reference is the path's at ``t = 0`` (the start pose, at rest, with ``F_d``), the run
    starts at ``scenario.initial_q`` at rest; the force loop (no position gain along the normal)
    settles where the sensed force is ``F_d``, so the penetration is what the plant's contact
    needs for that force: ``F_d / k`` on ours.
    """
    if not scenario.presses_table:
        raise ValueError("table_press needs a scenario whose TCP presses a table (F_d into it)")
    instance = make_plant(scenario, plant, scenario.initial_q, np.zeros(scenario.dof))
    start = reference_function(scenario)(0.0)
    log = closed_loop(scenario, instance, lambda _t: start, duration)
    if log["diverged"]:
        raise ValueError(f"the table press on the {plant} plant diverged")
    return _settled(instance, plant, "table")


def _closest_point(
    start: FloatArray, end: FloatArray, point: FloatArray, axis: FloatArray
) -> tuple[float, FloatArray]:
    """``(s, c)``: the point ``c = start + s (end - start)`` of the segment nearest to the line."""
    along = end - start
    offset = start - point
    along_perp = along - (along @ axis) * axis
    offset_perp = offset - (offset @ axis) * axis
    length2 = float(along_perp @ along_perp)
    s = 0.5 if length2 < 1e-18 else float(np.clip(-(offset_perp @ along_perp) / length2, 0, 1))
    return s, start + s * along


def _point_jacobian(scenario: SpatialScenario, q: FloatArray, link: int, s: float) -> FloatArray:
    """The 3 x n Jacobian of the point at fraction ``s`` of link ``link`` (central differences)."""
    robot = scenario.robot

    def point(angles: FloatArray) -> FloatArray:
        origins = robot.joint_origins(angles)
        return origins[link] + s * (origins[link + 1] - origins[link])

    step = 1e-6
    columns = []
    for j in range(robot.dof):
        dq = np.zeros(robot.dof)
        dq[j] = step
        columns.append((point(q + dq) - point(q - dq)) / (2.0 * step))
    return np.array(columns).T


def pole_press(
    scenario: SpatialScenario,
    plant: str,
    *,
    link: int | None = None,
    push: float = 5e-3,
    bandwidth: float = 15.0,
    duration: float = 1.5,
) -> StaticPress:
    """Push a link into the scenario's first pole with a joint-space spring; settle.

    At ``scenario.initial_q`` the point ``c`` of link ``link`` (default: the link nearest to the
    pole) closest to the pole's axis is ``gap`` m from the pole's surface along the normal ``n``.
    The target pose ``q_t = q0 - J_c^+ n (gap + push)`` moves ``c`` ``push`` m past the surface;
    the torque ``g(q) + H(q0) (w^2 (q_t - q) - 2 w dq)`` (our model's ``g`` and ``H``, ``w`` =
    ``bandwidth`` rad/s, critically damped) holds the arm around it for ``duration`` s from
    rest. Both plants run the same torque law at the plant step.
    """
    if not scenario.poles:
        raise ValueError("pole_press needs a scenario with a pole")
    pole = scenario.poles[0]
    robot = scenario.robot
    q0 = np.array(scenario.initial_q)
    origins = robot.joint_origins(q0)
    axis = np.asarray(pole.axis) / np.linalg.norm(pole.axis)
    best: tuple[float, int, float, FloatArray] | None = None
    for index in range(robot.dof) if link is None else (link,):
        s, c = _closest_point(origins[index], origins[index + 1], np.asarray(pole.point), axis)
        offset = c - pole.point
        radial = offset - (offset @ axis) * axis
        gap = float(np.linalg.norm(radial)) - pole.radius - float(scenario.link_radii[index])
        if best is None or gap < best[0]:
            best = (gap, index, s, radial / np.linalg.norm(radial))
    assert best is not None
    gap, index, s, normal = best
    jacobian = _point_jacobian(scenario, q0, index, s)
    target = q0 - np.linalg.pinv(jacobian) @ (normal * (gap + push))
    inertia = robot.mass_matrix(q0)
    instance = make_plant(scenario, plant, q0, np.zeros(robot.dof))
    steps = round(duration / instance.dt)
    for _ in range(steps):
        q, dq = instance.state()
        torque = robot.gravity_torque(q) + inertia @ (
            bandwidth**2 * (target - q) - 2.0 * bandwidth * dq
        )
        instance.step(torque)
    return _settled(instance, plant, "pole", index)


__all__ = ["PLANT_NAMES", "StaticPress", "make_plant", "pole_press", "table_press"]
