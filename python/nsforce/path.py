"""The reference path of the paper's experiment (``nsforce.Path``), evaluated in C++."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float


@dataclass(frozen=True)
class Path:
    """Rest-to-rest straight path along x at height ``y`` (design section 4).

    Waits ``wait`` s, moves from ``x_start`` to ``x_end`` at ``speed`` with cosine velocity ramps of
    ``ramp_time`` s at both ends (travel time ``|x_end - x_start| / speed + ramp_time``), then holds
    ``hold`` s. ``force`` is the desired force ``F_d`` (N) the TCP exerts on the wall.
    """

    x_start: float = -0.35
    x_end: float = 0.25
    y: float = 0.65
    speed: float = 0.45
    ramp_time: float = 0.15
    wait: float = 0.2
    hold: float = 0.5
    force: Any = (0.0, 10.0)

    def __post_init__(self) -> None:
        for name in ("x_start", "x_end", "y"):
            object.__setattr__(self, name, as_float(f"path.{name}", getattr(self, name)))
        object.__setattr__(
            self, "speed", as_float("path.speed", self.speed, minimum=0.0, strict=True)
        )
        for name in ("ramp_time", "wait", "hold"):
            object.__setattr__(
                self, name, as_float(f"path.{name}", getattr(self, name), minimum=0.0)
            )
        force = as_array("path.force", self.force, (2,))
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        if abs(self.x_end - self.x_start) < self.speed * self.ramp_time:
            raise ValueError(
                f"path.ramp_time must be at most |x_end - x_start| / speed = "
                f"{abs(self.x_end - self.x_start) / self.speed}, got {self.ramp_time}"
            )

    @property
    def duration(self) -> float:
        """Total duration (s)."""
        return float(self._to_core().duration())

    def reference(self, t: float) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Desired position, velocity and acceleration at time ``t`` (s)."""
        ref = self._to_core().reference(float(t))
        return np.array(ref.position), np.array(ref.velocity), np.array(ref.acceleration)

    def _to_core(self) -> Any:
        return _core.Path(
            self.x_start,
            self.x_end,
            self.y,
            self.speed,
            self.ramp_time,
            self.wait,
            self.hold,
            self.force,
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Path):
            return NotImplemented
        return _fields(self) == _fields(other)

    __hash__ = None  # type: ignore[assignment]


def _fields(obj: Any) -> tuple[Any, ...]:
    return tuple(
        tuple(np.asarray(v).ravel().tolist()) if isinstance(v, np.ndarray) else v
        for v in obj.__dict__.values()
    )


__all__ = ["Path"]
