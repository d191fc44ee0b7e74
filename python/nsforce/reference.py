"""The task reference at one instant (``nsforce.TaskReference``), of any task."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array

_REFERENCE_TYPES = {2: _core.TaskReference, 3: _core.TaskReference3, 6: _core.TaskReference6}
_ROTATION_TOLERANCE = 1e-9  # |R^T R - I| of an orientation, as the C++ step checks it


class _Zeros:
    """The default of a reference's vector: zeros of the task's length."""

    def __repr__(self) -> str:
        return "<zeros>"


ZEROS: Any = _Zeros()


def check_rotation(name: str, value: ArrayLike) -> FloatArray:
    """``value`` as a 3 x 3 rotation matrix, or ``ValueError`` naming ``name``.

    A rotation has ``R^T R = I`` within 1e-9 and ``det R > 0``. Non-finite entries pass (the
    controller's step flags them as ``Status.INVALID_INPUT``).
    """
    rotation = as_array(name, value, (3, 3), finite=False)
    if np.all(np.isfinite(rotation)):
        defect = float(np.max(np.abs(rotation.T @ rotation - np.eye(3))))
        if defect > _ROTATION_TOLERANCE:
            raise ValueError(
                f"{name} must be a rotation matrix (R^T R = I within {_ROTATION_TOLERANCE:g}), "
                f"got |R^T R - I| = {defect:.3g}"
            )
        if np.linalg.det(rotation) <= 0.0:
            raise ValueError(f"{name} must be a rotation matrix (det R > 0), got a reflection")
    return rotation


def _is_shaped(value: Any) -> bool:
    try:
        np.shape(value)
    except ValueError:
        return False
    return True


def _is_three_vector(value: Any) -> bool:
    try:
        return np.shape(value) == (3,)
    except ValueError:  # ragged: as_array names it
        return False


class TaskReference:
    """The reference of an m-dimensional task at one instant (``docs/spatial.md#tasks``).

    - planar position task (m = 2): TCP position (m), velocity (m/s), acceleration (m/s^2) and
      force ``F_d`` (N);
    - planar pose task (m = 3): ``position`` is ``(x, y, phi)`` (m, rad);
    - spatial position task (m = 3): the TCP origin;
    - spatial pose task (m = 6): ``position`` is the TCP origin (3,), ``orientation`` the desired
      TCP axes (a 3 x 3 rotation matrix), and velocity, acceleration and force have 6 entries
      ``(linear; angular)`` in world axes.

    m is 6 when an orientation is given, else the position's length (2 or 3; a 3-entry position
    with vectors of 2 entries is a wrong planar position). Non-finite values
    are accepted here on purpose: the controller flags them as ``Status.INVALID_INPUT`` and
    returns its safe torque. A finite ``orientation`` that is not a rotation is refused.

    Parameters
    ----------
    position : array_like, shape (2,) or (3,)
    velocity, acceleration, force : array_like, shape (m,), optional
        Default zeros.
    orientation : array_like, shape (3, 3), optional
        The spatial pose task's desired orientation.

    Raises
    ------
    ValueError
        A shape that is not the task's, or a finite orientation that is not a rotation.
    """

    __slots__ = ("_core", "_dim")

    def __init__(
        self,
        position: ArrayLike,
        velocity: ArrayLike = ZEROS,
        acceleration: ArrayLike = ZEROS,
        force: ArrayLike = ZEROS,
        orientation: ArrayLike | None = None,
    ) -> None:
        m = self._dimension(position, (velocity, acceleration, force), orientation)
        size = 3 if m == 6 else m

        def vector(name: str, value: ArrayLike, length: int) -> FloatArray:
            given = np.zeros(length) if value is ZEROS else value
            return as_array(name, given, (length,), finite=False)

        fields = [
            vector("position", position, size),
            vector("velocity", velocity, m),
            vector("acceleration", acceleration, m),
            vector("force", force, m),
        ]
        if orientation is not None:
            fields.append(check_rotation("orientation", orientation))
        self._core = _REFERENCE_TYPES[m](*fields)
        self._dim = m

    @staticmethod
    def _dimension(position: ArrayLike, vectors: tuple, orientation: ArrayLike | None) -> int:
        """The task's dimension m the arguments give.

        6 with an orientation; 3 for a position of 3 entries unless every vector given has another
        length (then the position is the one at fault); else 2.
        """
        if orientation is not None:
            return 6
        given = [np.shape(v) for v in vectors if v is not ZEROS and _is_shaped(v)]
        if _is_three_vector(position) and (not given or (3,) in given):
            return 3
        return 2

    @property
    def dim(self) -> int:
        """The task's dimension m."""
        return self._dim

    @property
    def position(self) -> FloatArray:
        """Desired task position (m; rad for the planar pose task's angle), shape (2,) or (3,)."""
        return np.array(self._core.position)

    @property
    def velocity(self) -> FloatArray:
        """Desired task velocity (m/s; rad/s), shape (m,)."""
        return np.array(self._core.velocity)

    @property
    def acceleration(self) -> FloatArray:
        """Desired task acceleration (m/s^2; rad/s^2), shape (m,)."""
        return np.array(self._core.acceleration)

    @property
    def force(self) -> FloatArray:
        """Desired TCP force (wrench) on the environment (N; N m), shape (m,)."""
        return np.array(self._core.force)

    @property
    def orientation(self) -> FloatArray | None:
        """Desired TCP orientation (3, 3) of the spatial pose task; None for other tasks."""
        return np.array(self._core.orientation) if self._dim == 6 else None

    def __repr__(self) -> str:
        text = (
            f"TaskReference(position={self.position.tolist()}, velocity={self.velocity.tolist()}, "
            f"acceleration={self.acceleration.tolist()}, force={self.force.tolist()}"
        )
        if self._dim == 6:
            text += f", orientation={np.asarray(self.orientation).tolist()}"
        return text + ")"


__all__ = ["ZEROS", "TaskReference", "check_rotation"]
