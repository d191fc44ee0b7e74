"""The environment the controller does not know (wall, bars), validated in C++."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import InitVar, dataclass, field
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import as_array, as_float, validated

_WALL = _core.Wall()  # the defaults, read once from the extension
_OBSTACLE = _core.Obstacle()


@dataclass(frozen=True)
class Wall:
    """A wall occupying ``y > y_w``, touched at the TCP (penalty contact).

    The values are checked by the C++ ``Wall::validate`` (``ValueError`` naming ``wall.<field>``).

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

    y: float = _WALL.y
    stiffness: float = _WALL.stiffness
    damping: float = _WALL.damping
    friction: float = _WALL.friction
    v_eps: float = _WALL.v_eps
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        values = {}
        for name in ("y", "stiffness", "damping", "friction", "v_eps"):
            values[name] = as_float(f"wall.{name}", getattr(self, name))
            object.__setattr__(self, name, values[name])
        object.__setattr__(self, "_core", validated(_core.Wall, "wall", values))

    def _to_core(self) -> Any:
        """The validated C++ wall (built once)."""
        return self._core


@dataclass(frozen=True)
class Obstacle:
    """A circular bar that any link may touch (the controller never sees it).

    The values are checked by the C++ ``Obstacle::validate`` (``ValueError`` naming
    ``obstacle.<field>``; an :class:`Environment` names bar ``i`` ``obstacles[i]``).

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

    center: Any = tuple(_OBSTACLE.center)
    radius: float = _OBSTACLE.radius
    stiffness: float = _OBSTACLE.stiffness
    damping: float = _OBSTACLE.damping
    _name: InitVar[str] = "obstacle"  # how errors name it (a scenario file: "obstacles[i]")
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self, _name: str) -> None:
        object.__setattr__(self, "_core", _obstacle_core(self, _name))

    def _to_core(self) -> Any:
        """The validated C++ bar (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Obstacle):
            return NotImplemented
        return np.array_equal(self.center, other.center) and (
            self.radius,
            self.stiffness,
            self.damping,
        ) == (other.radius, other.stiffness, other.damping)

    __hash__ = None  # type: ignore[assignment]


def _obstacle_core(obstacle: Obstacle, name: str) -> Any:
    """Convert the fields of ``obstacle`` (types, shape) and validate them as ``name``."""
    center = as_array(f"{name}.center", obstacle.center, (2,), finite=False)
    center.setflags(write=False)
    object.__setattr__(obstacle, "center", center)
    values: dict[str, Any] = {"center": center}
    for key in ("radius", "stiffness", "damping"):
        values[key] = as_float(f"{name}.{key}", getattr(obstacle, key))
        object.__setattr__(obstacle, key, values[key])
    return validated(_core.Obstacle, name, values)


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
            wall._core if wall is not None else _WALL,
            [obstacle._core for obstacle in obstacles],
        )

    def __repr__(self) -> str:
        return f"Environment(wall={self.wall!r}, obstacles={list(self.obstacles)!r})"


__all__ = ["Environment", "Obstacle", "Wall"]
