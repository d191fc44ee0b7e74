"""The controller's gains and secondary task (``nsforce.ControllerGains``, ``SecondaryTask``)."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, validated
from nsforce.tasks import TASK_DIMS

_GAINS_TYPES = {2: _core.ControllerGains, 3: _core.ControllerGains3, 6: _core.ControllerGains6}
_SECONDARY_TYPES = {2: _core.SecondaryTask, 3: _core.SecondaryTask3, 6: _core.SecondaryTask6}

# The defaults, read once from the extension (one place per value: the C++ structs).
_GAINS = _core.ControllerGains()
_SECONDARY = _core.SecondaryTask()


class _TaskDefault:
    """The default of a field that depends on the task's dimension (the C++ struct's)."""

    def __repr__(self) -> str:
        return "<the task's default>"


#: The default of :class:`ControllerGains`' matrices and :class:`SecondaryTask`'s force.
TASK_DEFAULT: Any = _TaskDefault()


def is_scalar(value: Any) -> bool:
    """True for a real or integer number, a numpy scalar or a 0-d array."""
    return isinstance(value, (numbers.Number, np.generic)) or (
        isinstance(value, np.ndarray) and value.ndim == 0
    )


def _gain_matrix(name: str, value: ArrayLike, m: int) -> FloatArray:
    """An m x m gain from an m x m array, a diagonal of length m, or a scalar (isotropic)."""
    try:
        shape = np.shape(value)
    except ValueError:  # ragged: as_array names it
        shape = None
    if shape == ():
        return np.diag([as_float(name, value)] * m)  # (zeros off the diagonal, never -0.0)
    if shape == (m,):
        return np.diag(as_array(name, value, (m,), finite=False))
    return as_array(name, value, (m, m), finite=False)


def _task_dim(name: str, dim: Any) -> int:
    if isinstance(dim, bool) or not isinstance(dim, (int, np.integer)) or dim not in TASK_DIMS:
        raise ValueError(f"{name} must be one of {TASK_DIMS} (the task's dimension), got {dim!r}")
    return int(dim)


@dataclass(frozen=True)
class ControllerGains:
    """Task-space gains of eq. (16) and the null-space damping of eq. (17) of an m-dimensional task.

    The values are checked by the C++ ``ControllerGains::validate`` (``ValueError`` naming
    ``gains.<field>``, with the matrix and why it is refused). Defaults: the C++ struct's
    (``docs/method.md#defaults``): for the planar position task (m = 2) position control along the
    wall and force control normal to it; for every other task ``Kp = 2500 I``, ``Kv = 100 I``,
    ``Kf = 0`` (``docs/spatial.md#tasks``).

    Parameters
    ----------
    kp : array_like, (m, m) or (m,) or scalar, optional
        Position gain ``Kp`` (1/s^2), symmetric positive semi-definite.
    kv : array_like, optional
        Velocity gain ``Kv`` (1/s), symmetric positive definite.
    kf : array_like, optional
        Force gain ``Kf`` (m / (N s^2); rad / (N m s^2) on a moment's rows), symmetric positive
        semi-definite.
    kn : float
        Null-space damping ``kn >= 0`` (1/s). Low values make the arm yield to obstacles.
    dim : {2, 3, 6}
        The task's dimension m (2: the planar position task; 3: the planar pose and the spatial
        position tasks; 6: the spatial pose task).
    """

    kp: Any = TASK_DEFAULT
    kv: Any = TASK_DEFAULT
    kf: Any = TASK_DEFAULT
    kn: float = _GAINS.kn
    dim: int = 2
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        m = _task_dim("gains.dim", self.dim)
        names = ("kp", "kv", "kf")
        defaults = _GAINS_TYPES[m]()
        values: dict[str, Any] = {}
        for name in names:
            given = getattr(self, name)
            values[name] = _gain_matrix(
                f"gains.{name}", getattr(defaults, name) if given is TASK_DEFAULT else given, m
            )
        values["kn"] = as_float("gains.kn", self.kn)
        core = validated(_GAINS_TYPES[m], "gains", values)
        for name in names:
            values[name].setflags(write=False)
            object.__setattr__(self, name, values[name])
        object.__setattr__(self, "kn", values["kn"])
        object.__setattr__(self, "dim", m)
        object.__setattr__(self, "_core", core)

    def _to_core(self) -> Any:
        """The validated C++ gains (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ControllerGains):
            return NotImplemented
        return (
            self.dim == other.dim
            and all(np.array_equal(getattr(self, n), getattr(other, n)) for n in ("kp", "kv", "kf"))
            and self.kn == other.kn
        )

    __hash__ = None  # type: ignore[assignment]


@dataclass(frozen=True)
class SecondaryTask:
    """Secondary task of paper section VI: ``psi = -w_tau grad p + w_man grad w``.

    The values are checked by the C++ ``SecondaryTask::validate`` (``ValueError`` naming
    ``secondary.<field>``).

    Parameters
    ----------
    w_tau : float
        Weight of the joint-torque cost ``p = |J^T F_d|^2``.
    w_man : float
        Weight of the manipulability ``w = sqrt(det(D J J^T D))`` (``D`` the task's unit scaling,
        ones for a task in metres; ``docs/spatial.md#mixed-units``).
    k_o : float
        Optimisation step of ``phid = k_o Nbar H^-1 psi`` (eq. 27).
    w_lim : float
        Weight of the joint-limit cost ``p_lim = sum_i ((q_i - c_i) / h_i)^2`` (``c_i`` the
        middle of joint i's range, ``h_i`` its half-width; ``psi`` gains ``-w_lim grad p_lim``),
        for the arms with joint limits (the spatial ones); 0, off, by default.
    force : array_like, shape (m,), optional
        The TCP force (wrench) of the torque cost (N; N m on a moment's rows); the scenario sets it
        to ``F_d``. Default: the planar position task's 10 N along y, zero for other tasks.
    dim : {2, 3, 6}
        The task's dimension m (as :class:`ControllerGains`').
    """

    w_tau: float = _SECONDARY.w_tau
    w_man: float = _SECONDARY.w_man
    k_o: float = _SECONDARY.k_o
    force: Any = TASK_DEFAULT
    dim: int = 2
    w_lim: float = _SECONDARY.w_lim
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        m = _task_dim("secondary.dim", self.dim)
        values: dict[str, Any] = {}
        for name in ("w_tau", "w_man", "k_o", "w_lim"):
            values[name] = as_float(f"secondary.{name}", getattr(self, name))
            object.__setattr__(self, name, values[name])
        given = _SECONDARY_TYPES[m]().force if self.force is TASK_DEFAULT else self.force
        force = as_array("secondary.force", given, (m,), finite=False)
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        object.__setattr__(self, "dim", m)
        values["force"] = force
        object.__setattr__(self, "_core", validated(_SECONDARY_TYPES[m], "secondary", values))

    def _to_core(self) -> Any:
        """The validated C++ secondary task (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SecondaryTask):
            return NotImplemented
        return (self.w_tau, self.w_man, self.k_o, self.w_lim, self.dim) == (
            other.w_tau,
            other.w_man,
            other.k_o,
            other.w_lim,
            other.dim,
        ) and np.array_equal(self.force, other.force)

    __hash__ = None  # type: ignore[assignment]


__all__ = ["TASK_DEFAULT", "ControllerGains", "SecondaryTask", "is_scalar"]
