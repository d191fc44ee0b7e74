"""MuJoCo as the plant of a spatial scenario: the closed loop and its result.

:func:`simulate_mujoco` runs a :class:`~nsforce.SpatialScenario`'s controller on the MuJoCo scene
of :func:`nsforce.mujoco_scene.build_mujoco_scene` (``docs/spatial.md#mujoco-as-the-plant``),
with the timing, log and metrics of our plant's run (``docs/method.md#the-spatial-closed-loop``):
the controller every ``control_decimation`` plant steps, its torque held in ``data.ctrl``, one
``mj_step`` per plant step. The loop is written once for both plants (:class:`MujocoPlant`,
:class:`NsforcePlant`), so that it can be checked against the compiled loop on ours.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

import numpy as np

from nsforce import _core
from nsforce._validation import FloatArray
from nsforce.mujoco_scene import (
    SceneContact,
    SceneIds,
    build_mujoco_scene,
    import_mujoco,
    scene_contacts,
    sensed_forces,
)
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.spatial_simulation import (
    LOGGED_ARRAYS,
    SpatialSimulationResult,
    simulate_spatial,
    spatial_result,
)


class Plant(Protocol):
    """What the closed loop needs of a plant: its state, its sensors and one step."""

    dt: float

    def state(self) -> tuple[FloatArray, FloatArray]:
        """``(q, dq)`` now."""
        ...

    def sense(self) -> tuple[FloatArray, FloatArray]:
        """``(wrench, pole_force)`` now: what the TCP exerts on the table, the poles' force."""
        ...

    def step(self, torque: FloatArray) -> bool:
        """One plant step with ``torque`` held; False when the plant itself gave up."""
        ...

    def contacts(self) -> list[SceneContact]:
        """Every contact now: kind, pole, link, penetration, point, force on the robot."""
        ...


class NsforcePlant:
    """Our C++ ``SpatialPlant`` behind the :class:`Plant` interface."""

    def __init__(self, scenario: SpatialScenario, q0: FloatArray, dq0: FloatArray) -> None:
        self._plant = scenario.core_plant()
        self.dt = float(self._plant.dt)
        self._q, self._dq = np.array(q0, dtype=float), np.array(dq0, dtype=float)

    def state(self) -> tuple[FloatArray, FloatArray]:
        """``(q, dq)`` now."""
        return self._q, self._dq

    def sense(self) -> tuple[FloatArray, FloatArray]:
        """The plant's ``tcp_wrench`` and summed ``pole_force`` at the state."""
        contacts = self._plant.contacts(self._q, self._dq)
        return np.asarray(contacts.tcp_wrench), np.asarray(contacts.pole_force)

    def step(self, torque: FloatArray) -> bool:
        """One RK4 step."""
        self._q, self._dq, status = self._plant.step(self._q, self._dq, torque)
        return int(status) == 0

    def contacts(self) -> list[SceneContact]:
        """The plant's table and pole-link contacts at the state (points on the capsules' axes)."""
        forces = self._plant.contacts(self._q, self._dq)
        found = []
        if forces.table_contact:
            found.append(
                SceneContact(
                    "table",
                    -1,
                    -1,
                    float(forces.table_penetration),
                    np.array(forces.table_point),
                    -np.array(forces.tcp_wrench)[:3],
                )
            )
        for contact in forces.link_contacts:
            found.append(
                SceneContact(
                    "pole",
                    int(contact["pole"]),
                    int(contact["link"]),
                    float(contact["penetration"]),
                    np.array(contact["point"]),
                    np.array(contact["force"]),
                )
            )
        return found


class MujocoPlant:
    """The scenario's MuJoCo scene behind the :class:`Plant` interface.

    ``data.xfrc_applied`` (and any other ``MjData`` input) may be set between steps through
    :attr:`data`; ``model`` is the compiled scene (``impedance``: that of
    :func:`~nsforce.mujoco_scene.build_mujoco_scene`).
    """

    def __init__(
        self,
        scenario: SpatialScenario,
        q0: FloatArray,
        dq0: FloatArray,
        *,
        impedance: float | None = None,
    ) -> None:
        self._mujoco = import_mujoco()
        self.model = build_mujoco_scene(scenario, impedance=impedance)
        self.data = self._mujoco.MjData(self.model)
        self.ids = SceneIds.of(self.model, scenario.dof, len(scenario.poles))
        self.dt = float(self.model.opt.timestep)
        self.data.qpos[:] = q0
        self.data.qvel[:] = dq0

    def state(self) -> tuple[FloatArray, FloatArray]:
        """``(qpos, qvel)`` now (copies)."""
        return np.array(self.data.qpos), np.array(self.data.qvel)

    def sense(self) -> tuple[FloatArray, FloatArray]:
        """The contact forces at the state, with the torque held since the last control instant.

        ``mj_forward`` at the current state: after an RK4 ``mj_step`` MuJoCo's contact arrays
        belong to its last stage, not to the new state.
        """
        self._mujoco.mj_forward(self.model, self.data)
        return sensed_forces(self._mujoco, self.model, self.data, self.ids)

    def step(self, torque: FloatArray) -> bool:
        """One ``mj_step`` with ``ctrl = torque``; False if MuJoCo reset a bad acceleration."""
        self.data.ctrl[:] = torque
        self._mujoco.mj_step(self.model, self.data)
        return self.data.warning[self._mujoco.mjtWarning.mjWARN_BADQACC].number == 0

    def contacts(self) -> list[SceneContact]:
        """MuJoCo's contacts at the state (``mj_forward`` first; points midway between surfaces)."""
        self._mujoco.mj_forward(self.model, self.data)
        return scene_contacts(self._mujoco, self.model, self.data, self.ids)


def reference_function(scenario: SpatialScenario) -> Callable[[float], Any]:
    """The scenario's reference at ``t`` for its task: the path's pose or position reference."""
    path = scenario.path._core
    return path.reference if scenario.task == "pose" else path.position_reference


def closed_loop(
    scenario: SpatialScenario,
    plant: Plant,
    reference_at: Callable[[float], Any],
    duration: float,
    *,
    before_step: Callable[[int], None] | None = None,
) -> dict[str, Any]:
    """The scenario's controller on ``plant`` for ``duration`` s: the log as arrays.

    As the compiled loop (``docs/method.md#the-spatial-closed-loop``): at every
    ``control_decimation``-th plant step, at ``t = step * dt``, the controller gets the state and
    the sensed wrench (its first m entries) and the reference ``reference_at(t)``; its torque is
    held until the next instant. After each step a non-finite state or ``|dq| >=
    max_joint_speed`` (or the plant giving up) stops the run, ``diverged``. ``before_step(step)``,
    if given, runs before each plant step (to push the arm, say).

    Returns the arrays of :class:`SpatialSimulationResult` (``t`` ... ``controller_status``),
    ``diverged`` and ``plant_steps``.
    """
    controller = scenario.controller()._core
    model = scenario.model._core
    m, n = scenario.task_dim, scenario.dof
    steps = int(_core.plant_step_count(duration, plant.dt))
    decimation = int(_core.control_decimation(scenario.control_period, plant.dt))
    rows = (steps + decimation - 1) // decimation
    widths = {"q": n, "dq": n, "torque": n, "x": 3, "x_desired": 3, "orientation_error": 3}
    widths |= {"wrench": 6, "obstacle_force": 3}
    log: dict[str, Any] = {
        name: np.zeros((rows, widths[name]) if name in widths else rows) for name in LOGGED_ARRAYS
    }
    log["controller_status"] = np.zeros(rows, dtype=np.uint32)
    torque = np.zeros(n)
    diverged = False
    row = step = 0
    while step < steps:
        if step % decimation == 0:
            t = step * plant.dt
            q, dq = plant.state()
            wrench, pole_force = plant.sense()
            reference = reference_at(t)
            command = controller.step(q, dq, reference, wrench[:m])
            torque = np.array(command.torque)
            position, rotation = model.tcp_pose(q)
            if m == 6:
                log["orientation_error"][row] = _core.orientation_error(
                    reference.orientation, rotation
                )
            log["t"][row] = t
            log["q"][row] = q
            log["dq"][row] = dq
            log["torque"][row] = torque
            log["x"][row] = position
            log["x_desired"][row] = reference.position
            log["wrench"][row] = wrench
            log["obstacle_force"][row] = pole_force
            log["null_space_error"][row] = np.linalg.norm(command.null_space_error)
            log["manipulability"][row] = command.manipulability
            log["task_conditioning"][row] = command.task_conditioning
            log["controller_status"][row] = int(command.status)
            row += 1
        if before_step is not None:
            before_step(step)
        healthy = plant.step(torque)
        step += 1
        q, dq = plant.state()
        speed = float(np.max(np.abs(dq)))
        if not (healthy and speed < scenario.max_joint_speed and np.isfinite(q).all()):
            diverged = True  # a NaN speed fails the comparison too
            break
    for name in LOGGED_ARRAYS:
        log[name] = log[name][:row]
    log["diverged"] = diverged
    log["plant_steps"] = step
    return log


def result_from_arrays(
    scenario: SpatialScenario, log: dict[str, Any], plant: str
) -> SpatialSimulationResult:
    """The :class:`SpatialSimulationResult` of a :func:`closed_loop` log, with its metrics."""
    return spatial_result(
        scenario,
        log,
        diverged=bool(log["diverged"]),
        plant_steps=int(log["plant_steps"]),
        plant=plant,
    )


def simulate_mujoco(scenario: SpatialScenario) -> SpatialSimulationResult:
    """Run a spatial scenario's closed loop with MuJoCo as the plant.

    The scene is :func:`~nsforce.mujoco_scene.build_mujoco_scene`'s, started at
    ``scenario.initial_q`` at rest; everything else (controller, reference, rates, log, metrics,
    status) is as :func:`~nsforce.spatial_simulation.simulate_spatial`'s on our plant, whatever
    ``scenario.plant`` says; the result's ``scenario["plant"]`` is ``"mujoco"``. The loop runs in
    Python (one ``mj_step`` per plant step).

    Raises
    ------
    TypeError
        ``scenario`` is not a :class:`~nsforce.SpatialScenario`.
    ValueError
        MuJoCo is not installed (``pip install 'nsforce[mujoco]'``), or the scenario has
        something the scene cannot hold (a table with friction, a link of radius 0 with poles).
    """
    if not isinstance(scenario, SpatialScenario):
        raise TypeError(
            f"scenario must be a nsforce.SpatialScenario, got {type(scenario).__name__}"
        )
    plant = MujocoPlant(scenario, scenario.initial_q, np.zeros(scenario.dof))
    log = closed_loop(scenario, plant, reference_function(scenario), scenario.duration)
    return result_from_arrays(scenario, log, "mujoco")


def simulate_on_its_plant(scenario: SpatialScenario) -> SpatialSimulationResult:
    """A spatial scenario on the plant it names: MuJoCo for ``"mujoco"``, else ours."""
    if scenario.plant == "mujoco":
        return simulate_mujoco(scenario)
    return simulate_spatial(scenario)


__all__ = [
    "MujocoPlant",
    "NsforcePlant",
    "Plant",
    "closed_loop",
    "reference_function",
    "result_from_arrays",
    "simulate_mujoco",
    "simulate_on_its_plant",
]
