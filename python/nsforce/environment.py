"""The environment the controller does not know (wall, bars) and the RK4 plant."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import as_array, as_float


@dataclass(frozen=True)
class Wall:
    """A wall occupying ``y > y_w``, touched at the TCP (penalty contact).

    Parameters
    ----------
    y : float
        Height of the wall surface (m).
    stiffness : float
        Contact stiffness ``k_w >= 0`` (N/m).
    damping : float
        Contact damping ``b_w >= 0`` (N s/m).
    friction : float
        Friction coefficient ``mu >= 0``; ``ft = -mu fn tanh(xdot / v_eps)``.
    v_eps : float
        Velocity scale of the smoothed friction sign (m/s), > 0.
    """

    y: float = 0.65
    stiffness: float = 1e4
    damping: float = 20.0
    friction: float = 0.0
    v_eps: float = 1e-3

    def __post_init__(self) -> None:
        object.__setattr__(self, "y", as_float("wall.y", self.y))
        object.__setattr__(self, "stiffness", as_float("wall.stiffness", self.stiffness, minimum=0))
        object.__setattr__(self, "damping", as_float("wall.damping", self.damping, minimum=0))
        object.__setattr__(self, "friction", as_float("wall.friction", self.friction, minimum=0))
        object.__setattr__(
            self, "v_eps", as_float("wall.v_eps", self.v_eps, minimum=0.0, strict=True)
        )

    def _to_core(self) -> Any:
        return _core.Wall(self.y, self.stiffness, self.damping, self.friction, self.v_eps)


@dataclass(frozen=True)
class Obstacle:
    """A circular bar that any link may touch (the controller never sees it).

    Parameters
    ----------
    center : array_like, shape (2,)
        Centre of the bar (m).
    radius : float
        Radius (m), > 0.
    stiffness : float
        Contact stiffness ``k_b >= 0`` (N/m).
    damping : float
        Contact damping ``b_b >= 0`` (N s/m).
    """

    center: Any = (-0.085, 0.085)
    radius: float = 0.02
    stiffness: float = 2e4
    damping: float = 20.0

    def __post_init__(self) -> None:
        center = as_array("obstacle.center", self.center, (2,))
        center.setflags(write=False)
        object.__setattr__(self, "center", center)
        object.__setattr__(
            self, "radius", as_float("obstacle.radius", self.radius, minimum=0.0, strict=True)
        )
        object.__setattr__(
            self, "stiffness", as_float("obstacle.stiffness", self.stiffness, minimum=0.0)
        )
        object.__setattr__(self, "damping", as_float("obstacle.damping", self.damping, minimum=0))

    def _to_core(self) -> Any:
        return _core.Obstacle(self.center, self.radius, self.stiffness, self.damping)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Obstacle):
            return NotImplemented
        return np.array_equal(self.center, other.center) and (
            self.radius,
            self.stiffness,
            self.damping,
        ) == (other.radius, other.stiffness, other.damping)

    __hash__ = None  # type: ignore[assignment]


class Environment:
    """A wall (optional) and any number of bars.

    Parameters
    ----------
    wall : Wall or None
    obstacles : sequence of Obstacle
    """

    def __init__(self, wall: Wall | None = None, obstacles: Sequence[Obstacle] = ()) -> None:
        if wall is not None and not isinstance(wall, Wall):
            raise TypeError(f"wall must be a nsforce.Wall or None, got {type(wall).__name__}")
        obstacles = tuple(obstacles)
        for index, obstacle in enumerate(obstacles):
            if not isinstance(obstacle, Obstacle):
                raise TypeError(
                    f"obstacles[{index}] must be a nsforce.Obstacle, got {type(obstacle).__name__}"
                )
        self.wall = wall
        self.obstacles = obstacles
        self._core = _core.Environment(
            wall is not None,
            (wall or Wall())._to_core(),
            [obstacle._to_core() for obstacle in obstacles],
        )

    def __repr__(self) -> str:
        return f"Environment(wall={self.wall!r}, obstacles={list(self.obstacles)!r})"


__all__ = ["Environment", "Obstacle", "Wall"]
