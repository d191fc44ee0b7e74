"""The tasks a controller can track, and their dimensions (``docs/spatial.md#tasks``)."""

from __future__ import annotations

from typing import Literal

from nsforce.robot import PlanarRobot
from nsforce.spatial_robot import SpatialRobot

TaskName = Literal["position", "pose"]
TASKS: tuple[str, ...] = ("position", "pose")
#: The task dimensions m the controller is compiled for: the planar position task (2), the planar
#: pose and the spatial position tasks (3), the spatial pose task (6).
TASK_DIMS: tuple[int, ...] = (2, 3, 6)


def task_dimension(robot: PlanarRobot | SpatialRobot, task: str | None) -> tuple[str, int]:
    """The task's name and dimension m for ``robot``.

    ``None`` is ``"position"`` for a planar arm (m = 2) and ``"pose"`` for a spatial one (m = 6);
    the planar pose task has m = 3, the spatial position task m = 3. ``ValueError`` for an unknown
    task or an arm with fewer joints than m.
    """
    spatial = isinstance(robot, SpatialRobot)
    if not spatial and not isinstance(robot, PlanarRobot):
        raise TypeError(
            f"robot must be a nsforce.PlanarRobot or nsforce.SpatialRobot, got "
            f"{type(robot).__name__}"
        )
    name = ("pose" if spatial else "position") if task is None else task
    if not isinstance(name, str) or name not in TASKS:
        raise ValueError(f"task must be one of {TASKS} or None, got {task!r}")
    m = {(False, "position"): 2, (False, "pose"): 3, (True, "position"): 3, (True, "pose"): 6}[
        (spatial, name)
    ]
    if robot.dof < m:
        kind = "spatial" if spatial else "planar"
        raise ValueError(
            f"the {kind} {name} task has {m} dimensions and needs at least {m} joints, the robot "
            f"has {robot.dof}"
        )
    return name, m


__all__ = ["TASKS", "TASK_DIMS", "TaskName", "task_dimension"]
