"""The task / null-space decomposition at one state (``nsforce.decompose``): paper eq. 7, 8, 10."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_float
from nsforce.robot import PlanarRobot
from nsforce.spatial_robot import SpatialRobot
from nsforce.status import Status
from nsforce.tasks import TaskName, task_dimension

InverseName = Literal["dynamically_consistent", "moore_penrose"]
INVERSES: tuple[str, ...] = tuple(_core.InverseType.__members__)  # the names of the C++ enum


class Decomposition:
    """Task / null-space decomposition at one state; returned by :func:`decompose`.

    Attributes (numpy arrays, n joints, m task rows): ``jbar`` (n, m), ``nbar`` (n, n),
    ``task_inertia`` (m, m), ``null_space_inertia`` (n, n), ``null_space_inertia_inverse`` (n, n),
    ``jbar_dot`` (n, m), ``nbar_dot`` (n, n), ``mass_inverse`` (n, n), ``task_conditioning``
    (float) and ``inverse``.
    """

    __slots__ = ("_core", "_values")

    def __init__(self, core: Any) -> None:
        self._core = core
        self._values: dict[str, FloatArray] = {}  # each matrix converted once, when first read

    def _matrix(self, name: str) -> FloatArray:
        value = self._values.get(name)
        if value is None:
            value = getattr(self._core, name)
            value.flags.writeable = False  # shared by every read: nobody may change it
            self._values[name] = value
        return value

    @property
    def jbar(self) -> FloatArray:
        """Generalized inverse of J (n, m): ``Jbar = H^-1 J^T M`` or ``J+``."""
        return self._matrix("jbar")

    @property
    def nbar(self) -> FloatArray:
        """Null-space projector ``I - Jbar J`` (n, n)."""
        return self._matrix("nbar")

    @property
    def task_inertia(self) -> FloatArray:
        """Task-space inertia ``M = (J H^-1 J^T)^-1`` (2, 2), kg."""
        return self._matrix("task_inertia")

    @property
    def null_space_inertia(self) -> FloatArray:
        """Null-space inertia ``H_n`` (n, n), rank n - 2."""
        return self._matrix("null_space_inertia")

    @property
    def null_space_inertia_inverse(self) -> FloatArray:
        """Reflexive generalized inverse ``H_n^+`` (n, n)."""
        return self._matrix("null_space_inertia_inverse")

    @property
    def jbar_dot(self) -> FloatArray:
        """``d(Jbar)/dt`` (n, m), exact."""
        return self._matrix("jbar_dot")

    @property
    def nbar_dot(self) -> FloatArray:
        """``d(Nbar)/dt`` (n, n), exact."""
        return self._matrix("nbar_dot")

    @property
    def mass_inverse(self) -> FloatArray:
        """``H^-1`` (n, n)."""
        return self._matrix("mass_inverse")

    @property
    def task_conditioning(self) -> float:
        """sigma_min / sigma_max of ``J H^-1 J^T`` (0 at a singularity)."""
        return float(self._core.task_conditioning)

    @property
    def inverse(self) -> str:
        """``"dynamically_consistent"`` or ``"moore_penrose"``."""
        return str(self._core.inverse)

    def __repr__(self) -> str:
        return (
            f"Decomposition(inverse={self.inverse!r}, n={self.nbar.shape[0]}, "
            f"task_conditioning={self.task_conditioning:.3g})"
        )


def check_inverse(inverse: str) -> str:
    """Validate an inverse name (``"dynamically_consistent"`` or ``"moore_penrose"``)."""
    if not isinstance(inverse, str) or inverse not in INVERSES:
        raise ValueError(f"inverse must be one of {INVERSES}, got {inverse!r}")
    return inverse


def decompose(
    robot: PlanarRobot | SpatialRobot,
    q: ArrayLike,
    dq: ArrayLike,
    inverse: InverseName = "dynamically_consistent",
    task: TaskName | None = None,
    characteristic_length: float | None = None,
) -> Decomposition:
    """Decompose the motion at ``(q, dq)`` into task and null space (paper eq. 7, 8, 10).

    Exact, never regularised; ``task_conditioning`` reports the ratio of the smallest to the largest
    singular value of ``J H^-1 J^T``.

    Parameters
    ----------
    robot : PlanarRobot or SpatialRobot
    q, dq : array_like, shape (n,)
        Joint angles (rad) and velocities (rad/s).
    inverse : {"dynamically_consistent", "moore_penrose"}
        ``Jbar = H^-1 J^T M`` or ``J+ = J^T (J J^T)^-1``.
    task : {"position", "pose"}, optional
        As :class:`nsforce.Controller`'s: ``None`` is the planar position task (m = 2) or the
        spatial pose task (m = 6). The blocks are m-sized: ``jbar`` (n, m), ``task_inertia`` (m,
        m).
    characteristic_length : float, optional
        A pose task's unit of the angular rows (m) in ``task_conditioning``
        (``docs/spatial.md#mixed-units``); default 0.1 m.

    Raises
    ------
    ValueError
        Bad shapes or values, an unknown ``inverse``, a singular Jacobian (``J H^-1 J^T`` not
        invertible), where the decomposition does not exist, or a ``q`` or ``dq`` so large that
        the kinematics or the velocity terms overflow (the message says which).
    """
    _, m = task_dimension(robot, task)
    check_inverse(inverse)
    consistent = inverse == "dynamically_consistent"
    if m != 2:
        length = (
            _core.DEFAULT_CHARACTERISTIC_LENGTH
            if characteristic_length is None
            else as_float("characteristic_length", characteristic_length)
        )
        if not (np.isfinite(length) and length > 0.0):
            raise ValueError(f"characteristic_length must be positive and finite, got {length}")
        decompose_task = _core.decompose_task3 if m == 3 else _core.decompose_task6
        core, status = decompose_task(robot._core, q, dq, consistent, length)
        if status & Status.FACTORIZATION_FAILED.value:
            raise ValueError(
                f"decompose: the decomposition does not exist at q="
                f"{np.asarray(q, dtype=float).tolist()} (J H^-1 J^T is not invertible there, or "
                "the model's terms are not finite)"
            )
        return Decomposition(core)
    core, status = _core.decompose(robot._core, q, dq, consistent)
    if status & Status.FACTORIZATION_FAILED.value:
        q_list = np.asarray(q, dtype=float).tolist()
        if not np.all(np.isfinite(robot._core.jacobian(q))):
            # th_i = q_1 + ... + q_i overflowed: no kinematics at all.
            raise ValueError(
                f"decompose: the kinematics are not finite at q={q_list} (joint angles too large)"
            )
        _, at_rest = _core.decompose(robot._core, q, np.zeros(robot.dof), consistent)
        if not Status(at_rest) & Status.FACTORIZATION_FAILED:
            # Regular at rest: the velocity terms (Hdot, Jbar_dot, Nbar_dot) overflowed.
            raise ValueError(
                f"decompose: the velocity terms are not finite at q={q_list}, "
                f"dq={np.asarray(dq, dtype=float).tolist()} (dq too large); the decomposition "
                "exists at rest"
            )
        raise ValueError(
            f"decompose: the Jacobian is singular at q={q_list} (J H^-1 J^T is not "
            "invertible); the decomposition does not exist there"
        )
    return Decomposition(core)
