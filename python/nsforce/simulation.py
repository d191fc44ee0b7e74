"""Closed-loop simulation of a scenario (one call into C++) and its result."""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path as FilePath
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._tables import format_value, html_table, summary_repr
from nsforce._validation import FloatArray
from nsforce.mujoco_plant import simulate_on_its_plant
from nsforce.run_status import (  # re-exported: the status rule lives in run_status
    FINISHED_STATUSES,
    LEFT_PATH_MM,
    LEFT_WALL_S,
    RUN_STATUSES,
    run_status,
    status_note,
)
from nsforce.scenarios.model import Scenario
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.spatial_simulation import load_spatial_result

METRIC_NAMES: tuple[str, ...] = tuple(_core.METRIC_NAMES)  # the one list, in column order


def presses_wall(scenario: Scenario) -> bool:
    """Whether ``scenario`` asks the TCP to press a wall (a wall and ``F_d,y > 0`` at t = 0)."""
    return scenario.wall is not None and float(scenario.desired_force[1]) > 0.0


_ARRAYS = (
    "t",
    "q",
    "dq",
    "torque",
    "x",
    "x_desired",
    "force",
    "obstacle_force",
    "null_space_error",
    "manipulability",
    "controller_status",
)
# What a real-robot run adds (docs/real_robot.md): what the controller and the sensors saw.
_REAL_ROBOT_ARRAYS = ("measured_force", "measured_obstacle_force", "motor_torque", "measured_q")
_KEY_METRICS = (  # shown by the repr
    "tangential_error_rms_mm",
    "force_error_rms_n",
    "obstacle_force_peak_n",
    "null_space_error_rms",
)


@dataclass(frozen=True)
class SimulationResult:
    """The log of one closed-loop run, at the controller rate (K samples).

    Attributes
    ----------
    status : str
        One of :data:`RUN_STATUSES`: ``"ok"``; ``"left_wall"`` or ``"left_path"`` (the run
        finished, off the wall or the path by more than the documented bound); ``"diverged"``
        (the log then stops where the run did).
    t : ndarray (K,)
        Time (s).
    q, dq, torque : ndarray (K, n)
        Joint angles (rad), velocities (rad/s), commanded torques (N m).
    x, x_desired : ndarray (K, 2)
        TCP position and its reference (m).
    force : ndarray (K, 2)
        ``F_E`` sampled at the controller instants (N).
    obstacle_force : ndarray (K, 2)
        Force of the bars on the robot, summed (N).
    null_space_error : ndarray (K,)
        ``|en_dot|`` (rad/s).
    manipulability : ndarray (K,)
        ``w`` (m^2).
    controller_status : ndarray (K,) of uint32
        The controller's status bits at each sample.
    scenario : dict
        The scenario (TOML schema) that produced the run.
    measured_force, measured_obstacle_force : ndarray (K, 2) or None
        A real-robot run's filtered sensor readings (N): the TCP force the controller used and
        the bar's (``force`` and ``obstacle_force`` are the true ones); ``None`` for an ideal run.
    motor_torque : ndarray (K, n) or None
        A real-robot run with a drive: the motor torques applied at the samples (N m, motor side).
    measured_q : ndarray (K, n) or None
        A real-robot run's joint angles as the controller read them (rad).
    """

    status: str
    t: FloatArray
    q: FloatArray
    dq: FloatArray
    torque: FloatArray
    x: FloatArray
    x_desired: FloatArray
    force: FloatArray
    obstacle_force: FloatArray
    null_space_error: FloatArray
    manipulability: FloatArray
    controller_status: np.ndarray
    scenario: dict[str, Any] = field(repr=False)
    _metrics: dict[str, Any] = field(repr=False)
    plant_steps: int = 0
    measured_force: FloatArray | None = None
    measured_obstacle_force: FloatArray | None = None
    motor_torque: FloatArray | None = None
    measured_q: FloatArray | None = None

    def __repr__(self) -> str:
        """A one-line summary: status, samples, duration, joints and the key metrics."""
        return summary_repr(type(self).__name__, self._summary(_KEY_METRICS))

    def _repr_html_(self) -> str:
        """A small HTML table for notebooks: the summary and every metric."""
        return html_table("nsforce.SimulationResult", self._summary(tuple(self._metrics)))

    def _summary(self, metrics: tuple[str, ...]) -> list[tuple[str, str]]:
        t = np.asarray(self.t, dtype=float)
        duration = float(t[-1] - t[0]) if t.size else 0.0
        items = [
            ("status", repr(self.status)),
            ("samples", str(t.size)),
            ("duration", f"{duration:.4g} s"),
            ("dof", str(np.shape(self.q)[1] if np.ndim(self.q) == 2 else 0)),
        ]
        items += [
            (name, format_value(self._metrics[name])) for name in metrics if name in self._metrics
        ]
        return items

    def metrics(self) -> dict[str, Any]:
        """The run's metrics (keys :data:`METRIC_NAMES`, errors max unless named RMS).

        Over ``t >= metrics_start`` of the C++ ``SimulationSettings`` (``docs/method.md#defaults``).
        """
        return dict(self._metrics)

    def save(self, path: str | FilePath) -> None:
        """Save as a compressed ``.npz`` (arrays, status, metrics and scenario as JSON)."""
        arrays = {name: getattr(self, name) for name in _ARRAYS}
        for name in _REAL_ROBOT_ARRAYS:
            if getattr(self, name) is not None:
                arrays[name] = getattr(self, name)
        np.savez_compressed(
            FilePath(path),
            **arrays,
            status=np.array(self.status),
            plant_steps=np.array(self.plant_steps),
            metrics_json=np.array(json.dumps(self._metrics)),
            scenario_json=np.array(json.dumps(self.scenario)),
        )


def load_result(path: str | FilePath) -> SimulationResult:
    """Read a result written by :meth:`SimulationResult.save` (or a spatial result's save)."""
    with np.load(FilePath(path), allow_pickle=False) as data:
        if "kind" in data and str(data["kind"]) == "spatial":
            return load_spatial_result(path)  # type: ignore[return-value]
        missing = [name for name in (*_ARRAYS, "status", "metrics_json") if name not in data]
        if missing:
            raise ValueError(f"{path} is not an nsforce result (missing {missing})")
        arrays = {name: np.array(data[name]) for name in _ARRAYS}
        arrays.update({name: np.array(data[name]) for name in _REAL_ROBOT_ARRAYS if name in data})
        return SimulationResult(
            status=str(data["status"]),
            scenario=json.loads(str(data["scenario_json"])) if "scenario_json" in data else {},
            _metrics=json.loads(str(data["metrics_json"])),
            plant_steps=int(data["plant_steps"]) if "plant_steps" in data else 0,
            **arrays,
        )


def simulate(scenario: Scenario) -> SimulationResult:
    """Run the scenario's closed loop in C++ (one call; the GIL is released).

    A :class:`~nsforce.SpatialScenario` runs on the plant it names and gives a
    :class:`~nsforce.spatial_simulation.SpatialSimulationResult`: ours through
    :func:`nsforce.spatial_simulation.simulate_spatial`, MuJoCo (``plant="mujoco"``) through
    :func:`nsforce.mujoco_plant.simulate_mujoco`.

    Runs the scenario's C++ objects, built and validated when the scenario was
    (:meth:`Scenario._core_job`). The controller runs every ``control_decimation`` plant steps
    with its torque held in between;
    ``F_E`` is sampled at the controller instants. A run whose state stops being finite or whose
    joint speed reaches ``scenario.max_joint_speed`` ends with ``status == "diverged"`` and the
    log up to that point.
    """
    if isinstance(scenario, SpatialScenario):
        return simulate_on_its_plant(scenario)  # type: ignore[return-value]
    if not isinstance(scenario, Scenario):
        raise TypeError(
            f"scenario must be a nsforce.Scenario or SpatialScenario, got {type(scenario).__name__}"
        )
    job = scenario._core_job()
    controller, plant, path, q0, _, settings = job
    effects = scenario._effects
    if effects is None:
        log = _core.simulate(*job)
        return result_from_log(scenario, log, _core.compute_metrics(log, path, settings).as_dict())
    real = _core.simulate_real_robot(controller, plant, effects, path, q0, settings)
    metrics = _core.compute_metrics(real.base, path, settings).as_dict()
    result = result_from_log(scenario, real.base, metrics)
    extra = {name: np.array(getattr(real, name)) for name in _REAL_ROBOT_ARRAYS}
    if effects.drive is None:
        extra["motor_torque"] = None
    return replace(result, **extra)


def result_from_log(scenario: Scenario, log: Any, metrics: dict[str, Any]) -> SimulationResult:
    """A :class:`SimulationResult` from a compiled log and its metrics (shared with the batch)."""
    return SimulationResult(
        status=run_status(bool(log.diverged), metrics, presses_wall(scenario)),
        t=np.array(log.time),
        q=np.array(log.q),
        dq=np.array(log.dq),
        torque=np.array(log.torque),
        x=np.array(log.x),
        x_desired=np.array(log.x_desired),
        force=np.array(log.force),
        obstacle_force=np.array(log.obstacle_force),
        null_space_error=np.array(log.null_space_error),
        manipulability=np.array(log.manipulability),
        controller_status=np.array(log.status, dtype=np.uint32),
        scenario=scenario.to_dict(),
        _metrics=metrics,
        plant_steps=int(log.plant_steps),
    )


__all__ = [
    "FINISHED_STATUSES",
    "LEFT_PATH_MM",
    "LEFT_WALL_S",
    "METRIC_NAMES",
    "RUN_STATUSES",
    "SimulationResult",
    "load_result",
    "presses_wall",
    "result_from_log",
    "run_status",
    "simulate",
    "status_note",
]
