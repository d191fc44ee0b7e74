"""The reference path of the paper's experiment (``nsforce.TaskPath``), evaluated in C++."""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, validated

_PATH = _core.TaskPath()  # the defaults, read once from the extension


@dataclass(frozen=True)
class TaskPath:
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
    def duration(self) -> float:
        """Total duration (s)."""
        return float(self._core.duration())

    def reference(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Desired position, velocity and acceleration at time ``t`` (s)."""
        ref = self._core.reference(float(t))
        return np.array(ref.position), np.array(ref.velocity), np.array(ref.acceleration)

    def _to_core(self) -> Any:
        """The validated C++ path (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TaskPath):
            return NotImplemented
        return _fields(self) == _fields(other)

    __hash__ = None  # type: ignore[assignment]


def _fields(obj: Any) -> tuple[Any, ...]:
    """The compared fields of a dataclass, arrays as tuples (for ``__eq__``)."""
    return tuple(
        tuple(np.asarray(v).ravel().tolist()) if isinstance(v, np.ndarray) else v
        for v in (getattr(obj, f.name) for f in fields(obj) if f.compare)
    )


__all__ = ["TaskPath"]
