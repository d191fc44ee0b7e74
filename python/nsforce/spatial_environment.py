"""The spatial environment the controller does not know: a table and poles, validated in C++.

The laws (``docs/method.md#the-spatial-environment``): the TCP carries a sphere of
``tip_radius`` that touches the table (a plane); every link is a capsule between consecutive
joint origins (the last one ending at the TCP) with its own radius, and touches the poles
(infinite cylinders). Both contacts are penalty springs with damping.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, validated

_TABLE = _core.Table()  # the defaults, read once from the extension
_POLE = _core.Pole()


def _vector(name: str, value: ArrayLike) -> FloatArray:
    array = as_array(name, value, (3,), finite=False)
    array.setflags(write=False)
    return array


@dataclass(frozen=True, eq=False)
class Table:
    """A plane touched by the TCP's sphere (penalty contact, optional friction).

    The values are checked by the C++ ``Table::validate`` (``ValueError`` naming
    ``table.<field>``).

    Parameters
    ----------
    point : array_like, shape (3,)
        A point on the plane (m, world).
    normal : array_like, shape (3,)
        Outward normal, towards the free side (any non-zero length).
    stiffness, damping : float
        Contact stiffness (N/m) and damping (N s/m), non-negative.
    friction : float
        Coulomb coefficient ``mu >= 0`` of the smoothed friction ``-mu fn tanh(|v_t| / v_eps)``.
    v_eps : float
        Velocity scale of the friction's smoothing (m/s), > 0.
    """

    point: Any = tuple(_TABLE.point)
    normal: Any = tuple(_TABLE.normal)
    stiffness: float = _TABLE.stiffness
    damping: float = _TABLE.damping
    friction: float = _TABLE.friction
    v_eps: float = _TABLE.v_eps
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        values: dict[str, Any] = {}
        for name in ("point", "normal"):
            values[name] = _vector(f"table.{name}", getattr(self, name))
        for name in ("stiffness", "damping", "friction", "v_eps"):
            values[name] = as_float(f"table.{name}", getattr(self, name))
        for name, value in values.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_core", validated(_core.Table, "table", values))

    @property
    def unit_normal(self) -> FloatArray:
        """The normal scaled to unit length."""
        return np.asarray(self.normal) / float(np.linalg.norm(self.normal))

    def height(self, point: ArrayLike) -> float:
        """Signed distance (m) of ``point`` from the plane, positive on the free side."""
        return float(self.unit_normal @ (np.asarray(point, dtype=float) - self.point))

    def to_dict(self) -> dict[str, Any]:
        """The table as plain values (the scenario files' ``[table]``)."""
        return {
            "point": [float(v) for v in self.point],
            "normal": [float(v) for v in self.normal],
            "stiffness": self.stiffness,
            "damping": self.damping,
            "friction": self.friction,
            "v_eps": self.v_eps,
        }


@dataclass(frozen=True, eq=False)
class Pole:
    """An infinite cylinder that any link's capsule may touch (the controller never sees it).

    Parameters
    ----------
    point : array_like, shape (3,)
        A point on the axis (m, world).
    axis : array_like, shape (3,)
        The axis' direction (any non-zero length); default vertical.
    radius : float
        Radius (m), > 0.
    stiffness, damping : float
        Contact stiffness (N/m) and damping (N s/m), non-negative.
    """

    point: Any = tuple(_POLE.point)
    axis: Any = tuple(_POLE.axis)
    radius: float = _POLE.radius
    stiffness: float = _POLE.stiffness
    damping: float = _POLE.damping
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        values: dict[str, Any] = {}
        for name in ("point", "axis"):
            values[name] = _vector(f"pole.{name}", getattr(self, name))
        for name in ("radius", "stiffness", "damping"):
            values[name] = as_float(f"pole.{name}", getattr(self, name))
        for name, value in values.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "_core", validated(_core.Pole, "pole", values))

    def distance(self, point: ArrayLike) -> float:
        """Distance (m) of ``point`` from the axis."""
        axis = np.asarray(self.axis) / float(np.linalg.norm(self.axis))
        offset = np.asarray(point, dtype=float) - self.point
        return float(np.linalg.norm(offset - (offset @ axis) * axis))

    def to_dict(self) -> dict[str, Any]:
        """The pole as plain values (an entry of the scenario files' ``[[poles]]``)."""
        return {
            "point": [float(v) for v in self.point],
            "axis": [float(v) for v in self.axis],
            "radius": self.radius,
            "stiffness": self.stiffness,
            "damping": self.damping,
        }


def spatial_environment(
    table: Table | None, poles: Sequence[Pole], link_radii: ArrayLike, tip_radius: float
) -> Any:
    """The validated C++ ``SpatialEnvironment`` (``ValueError`` naming ``poles[1].radius``, ...).

    Parameters
    ----------
    table : Table or None
    poles : sequence of Pole
    link_radii : array_like, shape (n,)
        Capsule radius of each link (m), non-negative.
    tip_radius : float
        Radius of the TCP's sphere (m), non-negative.
    """
    radii = np.asarray(link_radii, dtype=float).reshape(-1)
    core_table = table._core if table is not None else _core.Table()
    return _core.SpatialEnvironment(
        table is not None,
        core_table,
        as_float("tip_radius", tip_radius),
        [float(r) for r in radii],
        [pole._core for pole in poles],
    )


__all__ = ["Pole", "Table", "spatial_environment"]
