"""Closed-loop simulation of a spatial scenario (one call into C++), its result and metrics."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._tables import format_value, html_table, summary_repr
from nsforce._validation import FloatArray
from nsforce.run_status import run_status
from nsforce.scenarios.spatial import SpatialScenario

SPATIAL_METRIC_NAMES: tuple[str, ...] = (
    "tangential_error_rms_mm",
    "tangential_error_max_mm",
    "orientation_error_rms_mrad",
    "orientation_error_max_mrad",
    "force_error_rms_n",
    "force_error_max_n",
    "obstacle_force_peak_n",
    "obstacle_force_mean_contact_n",
    "obstacle_force_sustained_n",
    "contact_time_s",
    "wall_contact_lost_s",
    "null_space_error_rms",
    "min_manipulability",
    "joint_limit_margin_min_rad",
    "stable",
)
"""The metrics of a spatial run (``docs/scenarios.md#panda-metrics``), over ``t >= metrics_start``:
the planar names, with the table for the wall and the poles for the bars, plus the orientation
error and the closest approach to the joint limits."""

LOGGED_ARRAYS: tuple[str, ...] = (
    "t",
    "q",
    "dq",
    "torque",
    "x",
    "x_desired",
    "orientation_error",
    "wrench",
    "obstacle_force",
    "null_space_error",
    "manipulability",
    "task_conditioning",
    "controller_status",
)
"""The arrays of a :class:`SpatialSimulationResult` (what a spatial closed loop logs), in order."""
_KEY_METRICS = (
    "tangential_error_max_mm",
    "orientation_error_max_mrad",
    "force_error_max_n",
    "obstacle_force_mean_contact_n",
)


def spatial_metrics(
    t: FloatArray,
    x: FloatArray,
    x_desired: FloatArray,
    orientation_error: FloatArray,
    wrench: FloatArray,
    obstacle_force: FloatArray,
    null_space_error: FloatArray,
    manipulability: FloatArray,
    q: FloatArray,
    *,
    normal: FloatArray | None,
    desired_normal_force: float,
    lower_limits: FloatArray,
    upper_limits: FloatArray,
    metrics_start: float,
    diverged: bool,
) -> dict[str, Any]:
    """The metrics of a spatial log (keys :data:`SPATIAL_METRIC_NAMES`).

    The path error is the TCP's position error in the table's plane (its normal part is force
    controlled), or the whole position error without a table; the force error is
    ``F_d,n - F_n`` along the table's normal (N); the orientation error ``|log(R_d R^T)|``
    (mrad). ``contact_time_s`` and the mean pole force count the samples with a non-zero pole
    force, ``wall_contact_lost_s`` those with no table force while one is desired.
    ``obstacle_force_sustained_n`` is the pole's impulse over the contact's span (from the first to
    the last sample in contact): the force the arm keeps on the pole, a brief bounce counting only
    for its share of the span (the mean in contact weighs an impact like a sustained push).
    ``joint_limit_margin_min_rad`` is the smallest ``min(q - lower, upper - q)`` over the joints
    and the whole run (infinite for a model without limits).
    """
    window = np.asarray(t) >= metrics_start
    if not window.any():
        window = np.ones_like(np.asarray(t), dtype=bool)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    error = np.asarray(x_desired) - np.asarray(x)
    if normal is not None:
        error = error - np.outer(error @ normal, normal)
        normal_force = -np.asarray(wrench)[:, :3] @ normal
    else:
        normal_force = np.zeros(len(t))
    path_error = np.linalg.norm(error, axis=1)[window] * 1e3
    angle = np.linalg.norm(orientation_error, axis=1)[window] * 1e3
    force_error = np.abs(desired_normal_force - normal_force)[window]
    pole = np.linalg.norm(obstacle_force, axis=1)[window]
    in_contact = pole > 0.0
    lost = (normal_force[window] <= 0.0) if desired_normal_force > 0.0 else np.zeros(0, bool)
    margins = np.minimum(np.asarray(q) - lower_limits, upper_limits - np.asarray(q))

    def rms(values: np.ndarray) -> float:
        return float(np.sqrt(np.mean(values**2))) if values.size else 0.0

    def peak(values: np.ndarray) -> float:
        return float(values.max()) if values.size else 0.0

    return {
        "tangential_error_rms_mm": rms(path_error),
        "tangential_error_max_mm": peak(path_error),
        "orientation_error_rms_mrad": rms(angle),
        "orientation_error_max_mrad": peak(angle),
        "force_error_rms_n": rms(force_error),
        "force_error_max_n": peak(force_error),
        "obstacle_force_peak_n": peak(pole),
        "obstacle_force_mean_contact_n": float(pole[in_contact].mean())
        if in_contact.any()
        else 0.0,
        "obstacle_force_sustained_n": _sustained(pole, in_contact),
        "contact_time_s": float(in_contact.sum()) * dt,
        "wall_contact_lost_s": float(lost.sum()) * dt,
        "null_space_error_rms": rms(np.asarray(null_space_error)[window]),
        "min_manipulability": float(np.min(np.asarray(manipulability)[window])),
        "joint_limit_margin_min_rad": float(margins.min()) if margins.size else float("inf"),
        "stable": not diverged and bool(np.all(np.isfinite(q))),
    }


def _sustained(force: np.ndarray, in_contact: np.ndarray) -> float:
    """Mean of ``force`` from the first to the last sample in contact (0 without contact)."""
    indices = np.flatnonzero(in_contact)
    if indices.size == 0:
        return 0.0
    return float(force[indices[0] : indices[-1] + 1].mean())


@dataclass(frozen=True)
class SpatialSimulationResult:
    """The log of one spatial closed-loop run, at the controller rate (K samples).

    Attributes
    ----------
    status : str
        ``"ok"``, ``"left_wall"`` (off the table), ``"left_path"`` or ``"diverged"``, as
        :class:`SimulationResult`'s.
    t : ndarray (K,)
        Time (s).
    q, dq, torque : ndarray (K, n)
        Joint angles (rad), velocities (rad/s), commanded torques (N m).
    x, x_desired : ndarray (K, 3)
        TCP position and its reference (m, world).
    orientation_error : ndarray (K, 3)
        ``log(R_d R^T)`` (rad, world axes); zero for the position task.
    wrench : ndarray (K, 6)
        What the TCP exerts on the table, (force (N); moment (N m)), world axes: the wrist
        sensor's reading.
    obstacle_force : ndarray (K, 3)
        The poles' force on the robot, summed (N).
    null_space_error : ndarray (K,)
        ``|en_dot|`` (rad/s).
    manipulability : ndarray (K,)
        ``w`` of the task (with its unit scaling).
    task_conditioning : ndarray (K,)
        sigma_min / sigma_max of the scaled ``J H^-1 J^T``.
    controller_status : ndarray (K,) of uint32
        The controller's status bits.
    scenario : dict
        The scenario that produced the run (:meth:`SpatialScenario.to_dict`).
    """

    status: str
    t: FloatArray
    q: FloatArray
    dq: FloatArray
    torque: FloatArray
    x: FloatArray
    x_desired: FloatArray
    orientation_error: FloatArray
    wrench: FloatArray
    obstacle_force: FloatArray
    null_space_error: FloatArray
    manipulability: FloatArray
    task_conditioning: FloatArray
    controller_status: np.ndarray
    scenario: dict[str, Any] = field(repr=False)
    _metrics: dict[str, Any] = field(repr=False)
    plant_steps: int = 0

    def __repr__(self) -> str:
        """A one-line summary: status, samples, duration, joints and the key metrics."""
        return summary_repr(type(self).__name__, self._summary(_KEY_METRICS))

    def _repr_html_(self) -> str:
        """A small HTML table for notebooks: the summary and every metric."""
        return html_table("nsforce.SpatialSimulationResult", self._summary(tuple(self._metrics)))

    def _summary(self, metrics: tuple[str, ...]) -> list[tuple[str, str]]:
        t = np.asarray(self.t, dtype=float)
        items = [
            ("status", repr(self.status)),
            ("samples", str(t.size)),
            ("duration", f"{float(t[-1] - t[0]) if t.size else 0.0:.4g} s"),
            ("dof", str(np.shape(self.q)[1] if np.ndim(self.q) == 2 else 0)),
            ("task", str(self.scenario.get("task", "?"))),
        ]
        return items + [(k, format_value(self._metrics[k])) for k in metrics if k in self._metrics]

    @property
    def normal_force(self) -> FloatArray:
        """The TCP's force along the table's normal (N), (K,): zero without a table."""
        table = self.scenario.get("table")
        if not table:
            return np.zeros(len(self.t))
        normal = np.asarray(table["normal"], dtype=float)
        return -np.asarray(self.wrench)[:, :3] @ (normal / np.linalg.norm(normal))

    def metrics(self) -> dict[str, Any]:
        """The run's metrics (:data:`SPATIAL_METRIC_NAMES`)."""
        return dict(self._metrics)

    def save(self, path: str | FilePath) -> None:
        """Save as a compressed ``.npz`` (arrays, status, metrics and scenario as JSON)."""
        np.savez_compressed(
            FilePath(path),
            **{name: getattr(self, name) for name in LOGGED_ARRAYS},
            kind=np.array("spatial"),
            status=np.array(self.status),
            plant_steps=np.array(self.plant_steps),
            metrics_json=np.array(json.dumps(self._metrics)),
            scenario_json=np.array(json.dumps(self.scenario)),
        )


def load_spatial_result(path: str | FilePath) -> SpatialSimulationResult:
    """Read a result written by :meth:`SpatialSimulationResult.save`."""
    with np.load(FilePath(path), allow_pickle=False) as data:
        missing = [name for name in (*LOGGED_ARRAYS, "status", "metrics_json") if name not in data]
        if missing or str(data.get("kind", "")) != "spatial":
            raise ValueError(f"{path} is not an nsforce spatial result (missing {missing})")
        return SpatialSimulationResult(
            status=str(data["status"]),
            scenario=json.loads(str(data["scenario_json"])),
            _metrics=json.loads(str(data["metrics_json"])),
            plant_steps=int(data["plant_steps"]),
            **{name: np.array(data[name]) for name in LOGGED_ARRAYS},
        )


def spatial_result(
    scenario: SpatialScenario,
    arrays: Mapping[str, Any],
    *,
    diverged: bool,
    plant_steps: int,
    plant: str | None = None,
) -> SpatialSimulationResult:
    """The result of a spatial run from its logged arrays (:data:`LOGGED_ARRAYS`).

    With its metrics, its status (the one rule of :func:`~nsforce.run_status.run_status`) and the
    scenario's record, whose ``plant`` is ``plant`` when given (the plant that really ran it).
    """
    table = scenario.table
    metrics = spatial_metrics(
        arrays["t"],
        arrays["x"],
        arrays["x_desired"],
        arrays["orientation_error"],
        arrays["wrench"],
        arrays["obstacle_force"],
        arrays["null_space_error"],
        arrays["manipulability"],
        arrays["q"],
        normal=None if table is None else table.unit_normal,
        desired_normal_force=scenario.desired_normal_force,
        lower_limits=scenario.robot.lower_limits,
        upper_limits=scenario.robot.upper_limits,
        metrics_start=scenario.metrics_start,
        diverged=diverged,
    )
    description = scenario.to_dict()
    if plant is not None:
        description["plant"] = plant
    return SpatialSimulationResult(
        status=run_status(diverged, metrics, scenario.presses_table),
        scenario=description,
        _metrics=metrics,
        plant_steps=plant_steps,
        **{name: arrays[name] for name in LOGGED_ARRAYS},
    )


def simulate_spatial(scenario: SpatialScenario) -> SpatialSimulationResult:
    """Run a spatial scenario's closed loop in C++ (one call; the GIL is released).

    A new controller and plant are built for the run; the controller runs every
    ``control_decimation`` plant steps with its torque held in between, the wrist sensor's wrench
    sampled at the controller instants. A run whose state stops being finite or whose joint speed
    reaches ``scenario.max_joint_speed`` ends ``"diverged"`` with the log up to that point.
    """
    if not isinstance(scenario, SpatialScenario):
        raise TypeError(
            f"scenario must be a nsforce.SpatialScenario, got {type(scenario).__name__}"
        )
    if scenario.plant != "nsforce":
        raise ValueError(
            f"simulate_spatial runs our plant, but the scenario's plant is {scenario.plant!r}: "
            "run it with nsforce.simulate (or nsforce.mujoco_plant.simulate_mujoco)"
        )
    controller = scenario.controller()
    log = _core.simulate_spatial(
        controller._core,
        scenario.core_plant(),
        scenario.path._core,
        scenario.initial_q,
        np.zeros(scenario.dof),
        scenario.settings(),
    )
    arrays = {
        "t": np.array(log.time),
        "q": np.array(log.q),
        "dq": np.array(log.dq),
        "torque": np.array(log.torque),
        "x": np.array(log.tcp_position),
        "x_desired": np.array(log.desired_position),
        "orientation_error": np.array(log.orientation_error),
        "wrench": np.array(log.wrench),
        "obstacle_force": np.array(log.pole_force),
        "null_space_error": np.array(log.null_space_error),
        "manipulability": np.array(log.manipulability),
        "task_conditioning": np.array(log.task_conditioning),
        "controller_status": np.array(log.status, dtype=np.uint32),
    }
    return spatial_result(
        scenario, arrays, diverged=bool(log.diverged), plant_steps=int(log.plant_steps)
    )


__all__ = [
    "LOGGED_ARRAYS",
    "SPATIAL_METRIC_NAMES",
    "SpatialSimulationResult",
    "load_spatial_result",
    "simulate_spatial",
    "spatial_metrics",
    "spatial_result",
]
