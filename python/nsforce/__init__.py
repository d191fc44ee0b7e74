"""nsforce: force and impedance control of redundant robots in unstructured environments.

Implements Nemec and Zlajpah, "Force Control of Redundant Robots in Unstructured Environment":
the dynamically consistent split of the motion into a task part and a null-space part, each with
its own dynamics. The numeric core is header-only C++17 (Eigen), bound as ``nsforce._core``.
"""

from __future__ import annotations

from nsforce._core import __version__
from nsforce.robot import Decomposition, PlanarRobot, decompose
from nsforce.status import Status

__all__ = [
    "Decomposition",
    "PlanarRobot",
    "Status",
    "__version__",
    "decompose",
]
