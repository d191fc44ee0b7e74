"""References of a TCP pose for the spatial tasks, evaluated in C++ during ``simulate``.

:class:`PoseWaypoints` travels waypoints of a pose rest to rest, the position along straight
segments and the orientation along the geodesic, both with one cosine-ramped progress;
:class:`SampledPoseTrajectory` interpolates samples (a C2 spline for the positions, a C1 cubic in
rotation vectors for the orientation). ``docs/spatial.md#pose-waypoints`` gives the laws. The
position task uses their position rows only.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float

_DEFAULT = _core.PoseWaypoints(
    positions=np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0]]),
    orientations=[np.eye(3), np.eye(3)],
    speed=_core.TaskPath().speed,
    angular_speed=1.0,
    ramp_time=_core.TaskPath().ramp_time,
    wait=_core.TaskPath().wait,
    hold=_core.TaskPath().hold,
    dwell=0.0,
    force=np.array([0.0, 0.0, -10.0, 0.0, 0.0, 0.0]),
)
"""Read once for the defaults (the C++ struct's, through TaskPath's)."""


def _positions(name: str, value: ArrayLike) -> FloatArray:
    raw = np.asarray(value)
    if raw.ndim != 2 or raw.shape[1] != 3:
        raise ValueError(f"{name} must have shape (K, 3), got {raw.shape}")
    array = as_array(name, value, raw.shape, finite=False)
    array.setflags(write=False)
    return array


def _orientations(name: str, value: ArrayLike, count: int) -> FloatArray:
    raw = np.asarray(value)
    if raw.shape == (3, 3):
        raw = np.broadcast_to(raw, (count, 3, 3))
    if raw.shape != (count, 3, 3):
        raise ValueError(
            f"{name} must be one 3 x 3 rotation or {count} of them, shape ({count}, 3, 3); "
            f"got shape {np.asarray(value).shape}"
        )
    array = as_array(name, raw, (count, 3, 3), finite=False)
    array.setflags(write=False)
    return array


def _wrench(value: ArrayLike) -> FloatArray:
    array = as_array("path.force", value, (6,), finite=False)
    array.setflags(write=False)
    return array


class _PosePath:
    """What both pose references give: duration, start and the reference at a time.

    Subclasses hold ``positions`` (K, 3), ``orientations`` (K, 3, 3) and the compiled ``_core``.
    """

    positions: Any
    orientations: Any
    _core: Any

    @property
    def duration(self) -> float:
        """The reference's duration (s)."""
        return float(self._core.duration())

    @property
    def start_position(self) -> FloatArray:
        """The first position (m)."""
        return np.array(self.positions[0])

    @property
    def start_orientation(self) -> FloatArray:
        """The first orientation."""
        return np.array(self.orientations[0])

    def reference(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
        """``(position (3,), rotation (3, 3), (v; omega) (6,), (a; omegadot) (6,))`` at t (s)."""
        ref = self._core.reference(as_float("t", t))
        return (
            np.array(ref.position),
            np.array(ref.orientation),
            np.array(ref.velocity),
            np.array(ref.acceleration),
        )


@dataclass(frozen=True, eq=False)
class PoseWaypoints(_PosePath):
    """Waypoints of the TCP pose, each segment travelled rest to rest.

    Parameters
    ----------
    positions : array_like, shape (K, 3)
        TCP positions (m, world), at least 2.
    orientations : array_like, shape (K, 3, 3) or (3, 3)
        TCP rotation matrices (world), one per waypoint or one for all.
    speed : float
        The position's speed limit (m/s) on every segment.
    angular_speed : float
        The rotation's speed limit (rad/s) on every segment.
    ramp_time : float
        Cosine velocity ramps at both ends of every segment (s).
    wait, hold, dwell : float
        At rest before the motion, after it, and at each interior waypoint (s).
    force : array_like, shape (6,)
        The desired wrench ``F_d`` (N; N m), what the TCP exerts on the environment, world axes
        (default 10 N down). The position task uses its first three entries.

    Each segment takes ``max(length / speed, angle / angular_speed) + ramp_time`` s; a segment
    turns by less than pi. ``ValueError`` names the field (``path.positions[1]``, ...).
    """

    positions: Any
    orientations: Any
    speed: float = _DEFAULT.speed
    angular_speed: float = _DEFAULT.angular_speed
    ramp_time: float = _DEFAULT.ramp_time
    wait: float = _DEFAULT.wait
    hold: float = _DEFAULT.hold
    dwell: float = _DEFAULT.dwell
    force: Any = tuple(_DEFAULT.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        positions = _positions("path.positions", self.positions)
        orientations = _orientations("path.orientations", self.orientations, positions.shape[0])
        object.__setattr__(self, "positions", positions)
        object.__setattr__(self, "orientations", orientations)
        scalars = {}
        for name in ("speed", "angular_speed", "ramp_time", "wait", "hold", "dwell"):
            scalars[name] = as_float(f"path.{name}", getattr(self, name))
            object.__setattr__(self, name, scalars[name])
        force = _wrench(self.force)
        object.__setattr__(self, "force", force)
        core = _core.PoseWaypoints(
            positions=positions, orientations=list(orientations), force=force, **scalars
        )
        object.__setattr__(self, "_core", core)

    def to_dict(self) -> dict[str, Any]:
        """The path as plain values (the scenario files' ``[path]``, ``kind = "waypoints"``)."""
        return {
            "kind": "waypoints",
            "positions": self.positions.tolist(),
            "orientations": self.orientations.tolist(),
            "speed": self.speed,
            "angular_speed": self.angular_speed,
            "ramp_time": self.ramp_time,
            "wait": self.wait,
            "hold": self.hold,
            "dwell": self.dwell,
            "force": self.force.tolist(),
        }


@dataclass(frozen=True, eq=False)
class SampledPoseTrajectory(_PosePath):
    """A TCP pose sampled at given times, interpolated in C++.

    Parameters
    ----------
    times : array_like, shape (K,)
        Strictly increasing times (s), at least 2.
    positions : array_like, shape (K, 3)
        TCP positions (m), a C2 cubic spline clamped at rest.
    orientations : array_like, shape (K, 3, 3) or (3, 3)
        TCP rotations, a C1 cubic in rotation vectors; consecutive samples turn by less than pi.
    force : array_like, shape (6,)
        The constant desired wrench (N; N m).
    """

    times: Any
    positions: Any
    orientations: Any
    force: Any = tuple(_DEFAULT.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        raw = np.asarray(self.times)
        if raw.ndim != 1:
            raise ValueError(f"path.times must be a 1-D array, got shape {raw.shape}")
        times = as_array("path.times", self.times, raw.shape, finite=False)
        times.setflags(write=False)
        positions = _positions("path.positions", self.positions)
        orientations = _orientations("path.orientations", self.orientations, positions.shape[0])
        force = _wrench(self.force)
        for name, value in (
            ("times", times),
            ("positions", positions),
            ("orientations", orientations),
            ("force", force),
        ):
            object.__setattr__(self, name, value)
        core = _core.SampledPoseTrajectory(
            times=[float(t) for t in times],
            positions=positions,
            orientations=list(orientations),
            force=force,
        )
        object.__setattr__(self, "_core", core)

    def to_dict(self) -> dict[str, Any]:
        """The path as plain values (``kind = "samples"``)."""
        return {
            "kind": "samples",
            "times": self.times.tolist(),
            "positions": self.positions.tolist(),
            "orientations": self.orientations.tolist(),
            "force": self.force.tolist(),
        }


PosePathLike = PoseWaypoints | SampledPoseTrajectory


def pose_path_from_dict(data: dict[str, Any]) -> PosePathLike:
    """A pose path from its ``to_dict()`` (``kind`` ``"waypoints"`` or ``"samples"``)."""
    values = dict(data)
    kind = values.pop("kind", "waypoints")
    if kind == "waypoints":
        return PoseWaypoints(**values)
    if kind == "samples":
        return SampledPoseTrajectory(**values)
    raise ValueError(f'path.kind must be "waypoints" or "samples", got {kind!r}')


__all__ = ["PosePathLike", "PoseWaypoints", "SampledPoseTrajectory", "pose_path_from_dict"]
