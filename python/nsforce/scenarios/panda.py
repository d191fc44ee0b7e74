"""The paper's experiment on a Franka Panda: path, table, pole, :func:`panda_scenario`.

``docs/scenarios.md#panda`` describes it and what was chosen.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import as_array
from nsforce.pose_path import PoseWaypoints
from nsforce.scenarios.spatial import FLANGE_DOWN, SpatialScenario
from nsforce.spatial_environment import Pole, Table

_WALL_GAINS = _core.ControllerGains()  # the planar experiment's (kn)
_WALL_FORCE = float(_core.TaskPath().force[1])  # the planar experiment's F_d (N)

PANDA_TABLE_HEIGHT = 0.10
"""The table's surface in the Panda experiment (m above the base)."""
PANDA_PATH_START = (0.45, -0.15, PANDA_TABLE_HEIGHT)
PANDA_PATH_END = (0.45, 0.15, PANDA_TABLE_HEIGHT)
"""The Panda experiment's line on the table (m): 0.3 m across the front of the base."""
PANDA_SPEED = 0.2
"""The TCP's speed along it (m/s)."""


def panda_path(
    start: ArrayLike = PANDA_PATH_START,
    end: ArrayLike = PANDA_PATH_END,
    *,
    speed: float = PANDA_SPEED,
    force: float = _WALL_FORCE,
) -> PoseWaypoints:
    """The Panda experiment's path: a straight line on the table, the flange pointing down.

    With the planar experiment's cosine ramps, wait and hold (``docs/method.md#defaults``) and
    ``F_d`` = ``force`` N down (default the planar experiment's).
    """
    return PoseWaypoints(
        positions=[start, end],
        orientations=np.array(FLANGE_DOWN),
        speed=speed,
        force=(0.0, 0.0, -float(force), 0.0, 0.0, 0.0),
    )


PANDA_POLE = (0.295, 0.05)
"""Where the Panda experiment's vertical pole stands (x, y in m): the forearm sweeps into it from
about 0.9 s (``docs/scenarios.md#panda``)."""


def panda_scenario(
    obstacle: bool = True,
    inverse: str = "dynamically_consistent",
    kn: float = float(_WALL_GAINS.kn),
    null_space_law: str = "velocity",
    plant: str = "nsforce",
    *,
    task: str = "pose",
    pole_position: ArrayLike = PANDA_POLE,
    **changes: Any,
) -> SpatialScenario:
    """The paper's experiment on the Panda (``docs/scenarios.md#panda``).

    The flange presses a table with 10 N while the TCP moves along a straight line and the
    forearm meets a vertical pole.

    Parameters
    ----------
    obstacle : bool
        With the pole.
    inverse, kn, null_space_law, plant, task
        As :class:`SpatialScenario`.
    pole_position : array_like, shape (2,)
        The pole's (x, y) (m).
    **changes
        Other :class:`SpatialScenario` fields.
    """
    x, y = (float(v) for v in as_array("pole_position", pole_position, (2,)))
    values: dict[str, Any] = {
        "path": panda_path(),
        "table": Table(point=(0.0, 0.0, PANDA_TABLE_HEIGHT)),
        "poles": (Pole(point=(x, y, 0.0)),) if obstacle else (),
        "inverse": inverse,
        "kn": kn,
        "null_space_law": null_space_law,
        "plant": plant,
        "task": task,
    }
    values.update(changes)
    return SpatialScenario(**values)


__all__ = [
    "PANDA_PATH_END",
    "PANDA_PATH_START",
    "PANDA_POLE",
    "PANDA_SPEED",
    "PANDA_TABLE_HEIGHT",
    "panda_path",
    "panda_scenario",
]
