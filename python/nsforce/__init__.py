"""nsforce: force and impedance control of redundant robots in unstructured environments.

Implements Nemec and Zlajpah, "Force Control of Redundant Robots in Unstructured Environment":
the dynamically consistent split of the motion into a task part and a null-space part, each with
its own dynamics. The numeric core is header-only C++17 (Eigen), bound as ``nsforce._core``.
"""

from __future__ import annotations

import warnings
from typing import Any

from nsforce._core import __version__
from nsforce.batch import simulate_batch, simulate_batch_metrics
from nsforce.control import (
    ControlCommand,
    Controller,
    ControllerGains,
    SecondaryTask,
    TaskReference,
    manipulability,
    manipulability_gradient,
    torque_cost_gradient,
)
from nsforce.decomposition import Decomposition, decompose
from nsforce.environment import Environment, Obstacle, Wall
from nsforce.force_loop_stability import ForceLoopStability, ForceLoopWarning, force_loop_stability
from nsforce.path import SampledTrajectory, TaskPath, Waypoints
from nsforce.plant import Contacts, Plant
from nsforce.pose_path import PoseWaypoints, SampledPoseTrajectory
from nsforce.real_robot import Drive, ForceSensor, Friction, FrictionCompensator, StiffDriveWarning
from nsforce.robot import PlanarRobot
from nsforce.scenarios import (
    InitialPoseError,
    InitialPoseSettings,
    Scenario,
    StiffContactWarning,
    load_scenario,
    paper_scenario,
)
from nsforce.scenarios.panda import panda_scenario
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.simulation import SimulationResult, load_result, simulate
from nsforce.spatial_environment import Pole, Table
from nsforce.spatial_robot import SpatialRobot
from nsforce.spatial_simulation import SpatialSimulationResult
from nsforce.status import Status
from nsforce.sweeps import Sweep, SweepAxis, SweepInterrupted, load_sweep, run_sweep

__all__ = [
    "Contacts",
    "ControlCommand",
    "Controller",
    "ControllerGains",
    "Decomposition",
    "Drive",
    "Environment",
    "ForceLoopStability",
    "ForceLoopWarning",
    "ForceSensor",
    "Friction",
    "FrictionCompensator",
    "InitialPoseError",
    "InitialPoseSettings",
    "Obstacle",
    "PlanarRobot",
    "Plant",
    "Pole",
    "PoseWaypoints",
    "SampledPoseTrajectory",
    "SampledTrajectory",
    "Scenario",
    "SecondaryTask",
    "SimulationResult",
    "SpatialRobot",
    "SpatialScenario",
    "SpatialSimulationResult",
    "Status",
    "StiffContactWarning",
    "StiffDriveWarning",
    "Sweep",
    "SweepAxis",
    "SweepInterrupted",
    "Table",
    "TaskPath",
    "TaskReference",
    "Wall",
    "Waypoints",
    "__version__",
    "decompose",
    "force_loop_stability",
    "load_result",
    "load_scenario",
    "load_sweep",
    "manipulability",
    "manipulability_gradient",
    "panda_scenario",
    "paper_scenario",
    "run_sweep",
    "simulate",
    "simulate_batch",
    "simulate_batch_metrics",
    "torque_cost_gradient",
]


def __getattr__(name: str) -> Any:
    """``nsforce.Path``: the deprecated name of :class:`TaskPath` (kept for one release)."""
    if name == "Path":
        warnings.warn(
            "nsforce.Path is deprecated; use nsforce.TaskPath (the same class)",
            DeprecationWarning,
            stacklevel=2,
        )
        return TaskPath
    raise AttributeError(f"module 'nsforce' has no attribute {name!r}")
