"""The references a run tracks, evaluated in C++.

``TaskPath`` is the paper's line along the wall; ``Waypoints`` a polyline travelled with the
line's time law; ``SampledTrajectory`` arrays sampled in time and interpolated. A scenario's
``path`` is any of the three (:data:`PathLike`).
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, validated

_PATH = _core.TaskPath()  # the defaults, read once from the extension
_WAYPOINTS = _core.Waypoints()
_SAMPLES = _core.SampledTrajectory()


class _Reference:
    """What the three references share: the validated C++ object in ``_core`` and its queries.

    Each subclass is a frozen dataclass (``eq=False``) that builds ``_core`` in ``__post_init__``;
    two references are equal when they are of the same kind with equal fields.
    """

    _core: Any

    @property
    def duration(self) -> float:
        """Total duration (s): wait, the motion and hold."""
        return float(self._core.duration())

    def start(self) -> FloatArray:
        """Where the reference starts, its position at ``t = 0`` (m)."""
        return np.array(self._core.start())

    def reference(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Desired position, velocity and acceleration at time ``t`` (s)."""
        ref = self._core.reference(float(t))
        return np.array(ref.position), np.array(ref.velocity), np.array(ref.acceleration)

    def _to_core(self) -> Any:
        """The validated C++ path (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self):
            return NotImplemented
        return _fields(self) == _fields(other)

    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True, eq=False)
class TaskPath(_Reference):
    """Rest-to-rest straight path along x at height ``y`` (defaults: ``docs/method.md#defaults``).

    Waits ``wait`` s, moves from ``x_start`` to ``x_end`` at ``speed`` with cosine velocity ramps of
    ``ramp_time`` s at both ends (travel time ``|x_end - x_start| / speed + ramp_time``), then holds
    ``hold`` s. ``force`` is the desired force ``F_d`` (N) the TCP exerts on the wall. The values
    are checked by the C++ ``TaskPath::validate`` (``ValueError`` naming ``path.<field>``).
    """

    x_start: float = _PATH.x_start
    x_end: float = _PATH.x_end
    y: float = _PATH.y
    speed: float = _PATH.speed
    ramp_time: float = _PATH.ramp_time
    wait: float = _PATH.wait
    hold: float = _PATH.hold
    force: Any = tuple(_PATH.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("x_start", "x_end", "y", "speed", "ramp_time", "wait", "hold"):
            object.__setattr__(self, name, as_float(f"path.{name}", getattr(self, name)))
        force = as_array("path.force", self.force, (2,), finite=False)
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        values = {f.name: getattr(self, f.name) for f in fields(self) if f.init}
        object.__setattr__(self, "_core", validated(_core.TaskPath, "path", values))

    @property
    def kind(self) -> str:
        """``"line"`` (the scenario files' ``path.kind``)."""
        return "line"

    def points(self) -> FloatArray:
        """The points the reference passes through, ``(2, 2)`` (m): both ends of the line."""
        return np.array([[self.x_start, self.y], [self.x_end, self.y]])


@dataclass(frozen=True, eq=False)
class Waypoints(_Reference):
    """A polyline through ``points``, each segment travelled rest-to-rest with the line's time law.

    Parameters
    ----------
    points : array_like, shape (K, 2)
        The waypoints (m), ``K >= 2``; consecutive points must differ.
    speed : float
        Cruise speed on every segment (m/s).
    ramp_time : float
        Duration of the cosine velocity ramps at both ends of every segment (s); it must fit in
        the shortest segment (``ramp_time <= length / speed``).
    wait : float
        Time at rest at ``points[0]`` before the motion (s).
    hold : float
        Time at rest at ``points[-1]`` after the motion (s).
    dwell : float
        Time at rest at each interior point (s).
    force : array_like, shape (2,)
        The constant desired force ``F_d`` (N).

    Each segment of length ``L`` takes ``L / speed + ramp_time`` s with exactly the line's time
    law (``TaskPath``), so ``Waypoints([(x_start, y), (x_end, y)])`` with the line's speed, ramp,
    wait and hold is the line. The values are checked by the C++ ``Waypoints::validate``
    (``ValueError`` naming ``path.<field>``).
    """

    points: Any
    speed: float = _WAYPOINTS.speed
    ramp_time: float = _WAYPOINTS.ramp_time
    wait: float = _WAYPOINTS.wait
    hold: float = _WAYPOINTS.hold
    dwell: float = _WAYPOINTS.dwell
    force: Any = tuple(_WAYPOINTS.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        for name in ("speed", "ramp_time", "wait", "hold", "dwell"):
            object.__setattr__(self, name, as_float(f"path.{name}", getattr(self, name)))
        points = _rows("path.points", self.points)
        object.__setattr__(self, "points", points)
        force = as_array("path.force", self.force, (2,), finite=False)
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        values = {f.name: getattr(self, f.name) for f in fields(self) if f.init}
        object.__setattr__(self, "_core", validated(_core.Waypoints, "path", values))

    @property
    def kind(self) -> str:
        """``"waypoints"`` (the scenario files' ``path.kind``)."""
        return "waypoints"


@dataclass(frozen=True, eq=False)
class SampledTrajectory(_Reference):
    """A reference given as arrays sampled at ``times`` and interpolated.

    Parameters
    ----------
    times : array_like, shape (K,)
        Sample times (s), ``K >= 2``, finite and strictly increasing; the last one is the
        duration of the run.
    positions : array_like, shape (K, 2)
        Desired TCP positions (m).
    velocities : array_like, shape (K, 2), optional
        Desired velocities (m/s).
    accelerations : array_like, shape (K, 2), optional
        Desired accelerations (m/s^2); only with ``velocities``.
    forces : array_like, shape (K, 2), optional
        Desired forces ``F_d`` (N), interpolated linearly; without them the constant ``force``.
    force : array_like, shape (2,)
        The constant desired force (N) when ``forces`` is not given.

    Between samples the position is a quintic Hermite interpolant when velocities and
    accelerations are given, a cubic Hermite one when only velocities are, and otherwise a C2
    cubic spline that starts and ends at rest (clamped: zero velocity at the first and the last
    sample), computed once at construction. Before ``times[0]`` the reference is the first
    position at rest, after ``times[-1]`` the last position at rest. The values are checked by
    the C++ ``SampledTrajectory::validate`` (``ValueError`` naming ``path.<field>``).
    """

    times: Any
    positions: Any
    velocities: Any = None
    accelerations: Any = None
    forces: Any = None
    force: Any = tuple(_SAMPLES.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        times = np.asarray(self.times)
        if times.ndim != 1:
            raise ValueError(f"path.times must be a 1-D array, got shape {times.shape}")
        times = as_array("path.times", times, times.shape, finite=False)
        times.setflags(write=False)
        object.__setattr__(self, "times", times)
        for name in ("positions", "velocities", "accelerations", "forces"):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _rows(f"path.{name}", value))
        force = as_array("path.force", self.force, (2,), finite=False)
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        try:
            core = _core.SampledTrajectory(
                times=times,
                positions=self.positions,
                velocities=self.velocities,
                accelerations=self.accelerations,
                forces=self.forces,
                force=force,
            )
        except ValueError as error:
            message = str(error)
            named = message if message.startswith("path") else f"path: {message}"
            raise ValueError(named) from None
        object.__setattr__(self, "_core", core)

    @property
    def kind(self) -> str:
        """``"samples"`` (the scenario files' ``path.kind``)."""
        return "samples"

    @property
    def interpolation(self) -> str:
        """``"quintic"``, ``"cubic"`` or ``"spline"``: what interpolates the positions."""
        return str(self._core.interpolation)

    def desired_force(self, t: float) -> FloatArray:
        """The desired force at time ``t`` (N)."""
        return np.array(self._core.reference(float(t)).force)


PathLike = TaskPath | Waypoints | SampledTrajectory
"""What a scenario's ``path`` may be."""


def _rows(name: str, value: Any) -> FloatArray:
    """``value`` as a read-only ``(K, 2)`` float64 array (``K`` is checked in C++)."""
    raw = np.asarray(value)
    rows = raw.shape[0] if raw.ndim >= 1 else 0
    array = as_array(name, value, (rows, 2), finite=False)
    array.setflags(write=False)
    return array


def _fields(obj: Any) -> tuple[Any, ...]:
    """The compared fields of a dataclass, arrays as shape and entries (for ``__eq__``)."""
    return tuple(
        (v.shape, tuple(v.ravel().tolist())) if isinstance(v, np.ndarray) else v
        for v in (getattr(obj, f.name) for f in fields(obj) if f.compare)
    )


__all__ = ["PathLike", "SampledTrajectory", "TaskPath", "Waypoints"]
