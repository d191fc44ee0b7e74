"""The planar redundant arm (``nsforce.PlanarRobot``): kinematics and dynamics, in C++."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, vector_length


class PlanarRobot:
    """Planar serial arm with ``n`` revolute joints about z (``n`` = 3..7).

    Joint angles are relative; ``q = 0`` is the arm stretched along +x; the base is at the origin.
    All quantities are SI: m, kg, kg m^2, rad, s, N, N m.

    Parameters
    ----------
    lengths : array_like, shape (n,)
        Link lengths ``l_i > 0`` (m).
    masses : array_like, shape (n,)
        Link masses ``m_i > 0`` (kg).
    com_distances : array_like, shape (n,), optional
        Signed distance ``lc_i`` of each centre of mass along its link (m); default ``l / 2``.
    inertias : array_like, shape (n,), optional
        Rotational inertia ``I_i > 0`` of each link about its centre of mass (kg m^2); default
        ``m l^2 / 12`` (uniform rods).
    gravity : array_like, shape (2,)
        In-plane gravitational acceleration (m/s^2), e.g. ``(0, -9.81)``; default zero.

    Raises
    ------
    ValueError
        A wrong length or a non-finite, non-positive length, mass or inertia; the message names the
        parameter and the value.
    """

    def __init__(
        self,
        lengths: ArrayLike,
        masses: ArrayLike,
        com_distances: ArrayLike | None = None,
        inertias: ArrayLike | None = None,
        gravity: ArrayLike = (0.0, 0.0),
    ) -> None:
        n = vector_length("lengths", lengths)
        if not _core.MIN_JOINTS <= n <= _core.MAX_JOINTS:
            raise ValueError(
                f"lengths must have {_core.MIN_JOINTS} to {_core.MAX_JOINTS} entries (one per "
                f"joint), got {n}"
            )
        lengths_array = as_array("lengths", lengths, (n,))
        masses_array = as_array("masses", masses, (n,))
        com_array = (
            0.5 * lengths_array
            if com_distances is None
            else as_array("com_distances", com_distances, (n,))
        )
        inertia_array = (
            masses_array * lengths_array**2 / 12.0
            if inertias is None
            else as_array("inertias", inertias, (n,))
        )
        gravity_array = as_array("gravity", gravity, (2,))
        core_class = _core.PlanarRobot
        self._core = core_class(
            lengths_array, masses_array, com_array, inertia_array, gravity_array
        )
        self._n = n

    @classmethod
    def paper(cls) -> PlanarRobot:
        """The paper's 4-link robot with our parameters (``docs/method.md#defaults``).

        Links of 0.25 m, masses (1.0, 0.8, 0.6, 0.5) kg, uniform rods, no gravity.
        """
        return cls([0.25] * 4, [1.0, 0.8, 0.6, 0.5])

    @classmethod
    def _from_core(cls, core: Any) -> PlanarRobot:
        robot = cls.__new__(cls)
        robot._core = core
        robot._n = int(core.dof)
        return robot

    # ---- parameters ----
    @property
    def dof(self) -> int:
        """Number of joints ``n``."""
        return self._n

    @property
    def lengths(self) -> FloatArray:
        """Link lengths (m), shape (n,)."""
        return np.array(self._core.lengths)

    @property
    def masses(self) -> FloatArray:
        """Link masses (kg), shape (n,)."""
        return np.array(self._core.masses)

    @property
    def com_distances(self) -> FloatArray:
        """Centre-of-mass distances along each link (m), shape (n,)."""
        return np.array(self._core.com_distances)

    @property
    def inertias(self) -> FloatArray:
        """Rotational inertias about each centre of mass (kg m^2), shape (n,)."""
        return np.array(self._core.inertias)

    @property
    def gravity(self) -> FloatArray:
        """In-plane gravity vector (m/s^2), shape (2,)."""
        return np.array(self._core.gravity)

    @property
    def rotor_inertia(self) -> FloatArray:
        """The constant joint-space inertia added to ``H(q)`` (kg m^2), shape (n, n).

        Zeros unless :meth:`with_rotor_inertia` gave it.
        """
        return np.array(self._core.rotor_inertia)

    def with_rotor_inertia(self, rotor_inertia: ArrayLike) -> PlanarRobot:
        """A copy whose mass matrix adds the constant ``rotor_inertia`` (kg m^2, shape (n, n)).

        The motors' inertia reflected through their gears (symmetric, non-negative diagonal),
        which a controller of a geared arm models (``docs/real_robot.md#the-controllers-model``);
        ``ValueError`` naming ``rotor_inertia`` otherwise.
        """
        matrix = as_array("rotor_inertia", rotor_inertia, (self._n, self._n))
        return PlanarRobot._from_core(self._core.with_rotor_inertia(matrix))

    def __repr__(self) -> str:
        extra = (
            f", rotor_inertia={self.rotor_inertia.tolist()}" if np.any(self.rotor_inertia) else ""
        )
        return (
            f"PlanarRobot(lengths={self.lengths.tolist()}, masses={self.masses.tolist()}, "
            f"com_distances={self.com_distances.tolist()}, inertias={self.inertias.tolist()}, "
            f"gravity={self.gravity.tolist()}{extra})"
        )

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, PlanarRobot):
            return NotImplemented
        return self._n == other._n and all(
            np.array_equal(getattr(self, name), getattr(other, name))
            for name in (
                "lengths",
                "masses",
                "com_distances",
                "inertias",
                "gravity",
                "rotor_inertia",
            )
        )

    __hash__ = None  # type: ignore[assignment]

    # ---- argument checks ----
    def _q(self, q: ArrayLike, name: str = "q") -> FloatArray:
        return as_array(name, q, (self._n,))

    # ---- kinematics ----
    def tcp_position(self, q: ArrayLike) -> FloatArray:
        """TCP position ``x(q)`` (m), shape (2,)."""
        return self._core.tcp_position(q)

    def joint_positions(self, q: ArrayLike) -> FloatArray:
        """Positions of the base, every joint and the TCP (m), shape (n + 1, 2)."""
        return self._core.joint_positions(q)

    def point_jacobian(self, q: ArrayLike, link: int, distance: float) -> FloatArray:
        """Jacobian (2, n) of the point at signed ``distance`` (m) along ``link`` (0-based)."""
        if isinstance(link, bool) or not isinstance(link, (int, np.integer)):
            raise TypeError(f"link must be an integer, got {link!r}")
        if not 0 <= int(link) < self._n:
            raise ValueError(f"link must be in [0, {self._n}), got {link}")
        distance_value = as_float("distance", distance)
        return self._core.point_jacobian(q, int(link), distance_value)

    def jacobian(self, q: ArrayLike) -> FloatArray:
        """TCP Jacobian ``J(q)`` (m/rad), shape (2, n) (paper eq. 1)."""
        return self._core.jacobian(q)

    def jacobian_dot(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """Time derivative of the TCP Jacobian along ``dq``, shape (2, n)."""
        return self._core.jacobian_dot(q, dq)

    def jacobian_derivatives(self, q: ArrayLike) -> FloatArray:
        """Partial derivatives ``dJ/dq_k``, shape (n, 2, n): entry ``[k]`` is ``dJ/dq_k``."""
        return self._core.jacobian_derivatives(q)

    # ---- dynamics ----
    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia ``H(q)`` (kg m^2), shape (n, n), symmetric positive definite."""
        return self._core.mass_matrix(q)

    def coriolis_matrix(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """Christoffel Coriolis matrix ``C(q, dq)``, shape (n, n), with ``Hdot = C + C^T``."""
        return self._core.coriolis_matrix(q, dq)

    def gravity_torque(self, q: ArrayLike) -> FloatArray:
        """Gravity torque ``g(q)`` (N m), shape (n,)."""
        return self._core.gravity_torque(q)

    def forward_dynamics(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> FloatArray:
        """Joint accelerations ``H^-1 (tau - C dq - g)`` (rad/s^2), shape (n,)."""
        return self._core.forward_dynamics(q, dq, tau)

    def kinetic_energy(self, q: ArrayLike, dq: ArrayLike) -> float:
        """Kinetic energy ``dq^T H dq / 2`` (J)."""
        return float(self._core.kinetic_energy(q, dq))

    def potential_energy(self, q: ArrayLike) -> float:
        """Gravitational potential energy (J); zero without gravity."""
        return float(self._core.potential_energy(q))
