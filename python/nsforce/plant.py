"""The simulated robot: eq. (9) with the environment's contacts, classic RK4 (``nsforce.Plant``)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float
from nsforce.environment import Environment
from nsforce.robot import PlanarRobot


@dataclass(frozen=True)
class Contacts:
    """Contact forces at one state.

    Attributes
    ----------
    joint_torque : ndarray, shape (n,)
        ``tau_E``: the contact forces mapped to the joints (N m).
    tcp_force : ndarray, shape (2,)
        ``F_E``: the force the TCP exerts on the wall, as a sensor under the wall reads it (N).
    obstacle_force : ndarray, shape (2,)
        Sum of the forces of every bar on the robot (N).
    obstacle_forces : ndarray, shape (k, 2)
        Force of each bar on the robot (N).
    wall_contact, obstacle_contact : bool
    """

    joint_torque: FloatArray
    tcp_force: FloatArray
    obstacle_force: FloatArray
    obstacle_forces: FloatArray
    wall_contact: bool
    obstacle_contact: bool


class Plant:
    """The simulated robot: eq. (9) with the environment's contacts, classic RK4 at step ``dt``.

    Parameters
    ----------
    robot : PlanarRobot
        The true robot (a controller may use another model).
    environment : Environment
    dt : float
        Integration step (s), positive and finite (checked in C++; ``ValueError`` naming ``dt``).
    """

    def __init__(self, robot: PlanarRobot, environment: Environment, dt: float) -> None:
        if not isinstance(robot, PlanarRobot):
            raise TypeError(f"robot must be a nsforce.PlanarRobot, got {type(robot).__name__}")
        if not isinstance(environment, Environment):
            raise TypeError(
                f"environment must be a nsforce.Environment, got {type(environment).__name__}"
            )
        self.robot = robot
        self.environment = environment
        self.dt = as_float("dt", dt)
        self._n = robot.dof
        self._core = _core.Plant(robot._core, environment._core, self.dt)

    def step(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Advance one RK4 step with ``tau`` held; returns the new ``(q, dq)``.

        Raises
        ------
        FloatingPointError
            When the step produced a non-finite state (the contact is too stiff for ``dt``, or the
            torque too large).
        """
        q_next, dq_next, status = self._core.step(q, dq, tau)
        if status != 0:  # (an int: building a Status flag would cost more than the step)
            raise FloatingPointError(
                "Plant.step produced a non-finite state; reduce dt or the contact stiffness"
            )
        return q_next, dq_next

    def acceleration(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> FloatArray:
        """``qdd = H^-1 (tau - C dq - g + tau_E)`` at ``(q, dq)`` (rad/s^2)."""
        n = self._n
        return self._core.acceleration(
            as_array("q", q, (n,)), as_array("dq", dq, (n,)), as_array("tau", tau, (n,))
        )

    def contacts(self, q: ArrayLike, dq: ArrayLike) -> Contacts:
        """The contact forces at ``(q, dq)``."""
        n = self._n
        core = self._core.contacts(as_array("q", q, (n,)), as_array("dq", dq, (n,)))
        return Contacts(
            joint_torque=np.array(core.joint_torque),
            tcp_force=np.array(core.tcp_force),
            obstacle_force=np.array(core.obstacle_force),
            obstacle_forces=np.array(core.obstacle_forces),
            wall_contact=bool(core.wall_contact),
            obstacle_contact=bool(core.obstacle_contact),
        )


__all__ = ["Contacts", "Plant"]
