"""Is the force loop stable? A linear model of the sampled loop along the wall normal.

The model is the closed loop around the start pose (the TCP on the wall pressing ``F_d``),
discretised exactly over one control period: the plant between two samples under a zero-order
hold, the delay of ``D`` whole periods, the discrete force filter and the controller's linear
feedback. The loop is stable iff the spectral radius of the one-period map is below one
(``docs/real_robot.md#the-force-loops-stability-check``).

Two models, chosen by :func:`force_loop_stability`:

- ``"normal"`` (rigid joints, the controller's model equal to the plant's): the controller's
  law is exactly decoupled along the normal; the normal loop is a mass ``m_n = 1 /
  (e_y^T J H^-1 J^T e_y)`` (the plant's) with the wall spring-damper, the commanded acceleration
  ``u = -Kv ydot - Kf (F_m - F_d)`` and the measured force fed forward (``tau = J^T (Lambda u +
  F_m) + ...``): ``m_n yddot = m_n u + F_m - F``
  (:func:`nsforce.force_loop_model.normal_loop_matrix`).
- ``"joint"`` (a drive, or a controller model that differs from the plant): the joint-space
  linear plant (links, and with a drive the motors behind belts), the controller linearised by
  finite differences of its own step at the start pose
  (:func:`nsforce.force_loop_model.joint_loop_matrix`).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from nsforce._validation import FloatArray
from nsforce.force_loop_model import (
    _delay,
    _positive,
    _reflected_inertia,
    _rigid_drive,
    butterworth_lowpass,
    friction_slope,
    joint_loop_matrix,
    normal_loop_matrix,
    spectral_radius,
)

__all__ = [
    "ForceLoopStability",
    "ForceLoopWarning",
    "controller_linearisation",
    "force_loop_stability",
    "loop_stability",
    "warn_if_unstable",
]

_MAX_DELAY_SEARCHED = 100  # periods: the delay margin's search stops there (the loop's limit)
_MAX_JOINT_DELAY_SEARCHED = 16  # in the joint model (its state grows by n a period: kept fast)
_MAX_STIFFNESS_FACTOR = 2.0**20  # the wall-stiffness margin's search stops there


class ForceLoopWarning(UserWarning):
    """A scenario whose force loop the linear model finds unstable (spectral radius >= 1)."""


@dataclass(frozen=True)
class ForceLoopStability:
    """The verdict of :func:`force_loop_stability`.

    Attributes
    ----------
    stable : bool
        ``spectral_radius < 1``.
    spectral_radius : float
        Largest eigenvalue magnitude of the one-period closed-loop map (dimensionless).
    model : str
        ``"normal"`` (the decoupled normal loop) or ``"joint"`` (the joint-space model).
    normal_mass : float
        Effective plant mass along the wall normal at the start pose, ``1 / (e_y^T J H^-1 J^T
        e_y)`` (kg; with a rigid drive, of ``H + reflected motor inertia``).
    control_period : float
        T (s).
    delay : int
        D, whole control periods.
    delay_margin : int
        The largest delay (periods) still stable with everything else as given; -1 when not even
        D = 0 is; capped at 100 (the loop's largest), at 16 in the joint model (searched up to
        there).
    stiffness_margin : float
        Factor on the wall stiffness at which the loop becomes unstable (> 1 while stable, < 1
        when unstable; ``inf`` when none up to 2^20 (resp. none below) was found).
    causes : tuple of str
        When unstable: the effects that, each removed alone, make it stable (e.g. ``"delay"``,
        ``"filter"``, ``"drive"``); empty when stable or when no single one does.
    """

    stable: bool
    spectral_radius: float
    model: str
    normal_mass: float
    control_period: float
    delay: int
    delay_margin: int
    stiffness_margin: float
    causes: tuple[str, ...] = ()

    def message(self) -> str:
        """A one-line description, naming what makes the loop unstable."""
        head = (
            f"force loop {'stable' if self.stable else 'UNSTABLE'}: spectral radius "
            f"{self.spectral_radius:.4g} ({self.model} model, T = {self.control_period:g} s, "
            f"delay {self.delay} periods)"
        )
        if self.stable:
            return (
                f"{head}; stable up to a delay of {self.delay_margin} periods and a wall "
                f"{self.stiffness_margin:.3g} x stiffer"
            )
        cause = (
            f"stable without the {' or without the '.join(self.causes)}"
            if self.causes
            else "no single effect (delay, filter, drive) alone makes it unstable"
        )
        return (
            f"{head}; {cause}; the wall would have to be {self.stiffness_margin:.3g} x as stiff, "
            f"the delay at most {self.delay_margin} periods"
        )


# ---- the scenario's loop ----


@dataclass(frozen=True)
class _Loop:
    """Everything the verdict varies: the model's numbers at the start pose."""

    period: float
    delay: int
    filt: tuple[FloatArray, FloatArray] | None
    drive: Any
    wall_stiffness: float
    wall_damping: float
    normal_mass: float
    gains: tuple[float, float, float]  # kp, kv, kf of the normal row
    joint: tuple[FloatArray, ...] | None  # H, j_n, G, K_q, K_dq, k_F; None: the normal model
    slopes: tuple[FloatArray, FloatArray] | None = None  # friction's, compensator's at rest

    def radius(
        self, delay: int | None = None, factor: float = 1.0, filt: bool = True, drive: bool = True
    ) -> float:
        d = self.delay if delay is None else delay
        f = self.filt if filt else None
        kw = self.wall_stiffness * factor
        if self.joint is None:
            kp, kv, kf = self.gains
            matrix = normal_loop_matrix(
                self.normal_mass, kv, kf, kw, self.wall_damping, self.period, d, f, kp
            )
        else:
            h, jn, g, kq, kd, kfv = self.joint
            # The wall's share of G does not scale with k_w (it is F_d's).
            matrix = joint_loop_matrix(
                h,
                jn,
                g,
                kq,
                kd,
                kfv,
                kw,
                self.wall_damping,
                self.period,
                d,
                f,
                self.drive if drive else None,
                *((0.0, 0.0) if self.slopes is None else self.slopes),
            )
        return spectral_radius(matrix)


def loop_stability(loop: _Loop) -> ForceLoopStability:
    """The verdict and the margins of a loop (:func:`force_loop_stability`'s second half)."""
    radius = loop.radius()
    stable = radius < 1.0
    causes: list[str] = []
    if not stable:
        if loop.delay > 0 and loop.radius(delay=0) < 1.0:
            causes.append(f"delay of {loop.delay} periods")
        if loop.filt is not None and loop.radius(filt=False) < 1.0:
            causes.append("force filter")
        if loop.drive is not None and loop.radius(drive=False) < 1.0:
            causes.append("drive (belts and motor inertia)")
    return ForceLoopStability(
        stable=stable,
        spectral_radius=radius,
        model="normal" if loop.joint is None else "joint",
        normal_mass=loop.normal_mass,
        control_period=loop.period,
        delay=loop.delay,
        delay_margin=_delay_margin(loop),
        stiffness_margin=_stiffness_margin(loop, stable),
        causes=tuple(causes),
    )


def _delay_margin(loop: _Loop) -> int:
    """The largest stable delay: doubling, then bisection (instability taken as persisting)."""
    if loop.radius(delay=0) >= 1.0:
        return -1
    cap = _MAX_DELAY_SEARCHED if loop.joint is None else _MAX_JOINT_DELAY_SEARCHED
    good, bad = 0, 1
    while loop.radius(delay=bad) < 1.0:
        if bad >= cap:
            return cap
        good, bad = bad, min(2 * bad, cap)
    while bad - good > 1:
        mid = (good + bad) // 2
        good, bad = (mid, bad) if loop.radius(delay=mid) < 1.0 else (good, mid)
    return good


def _stiffness_margin(loop: _Loop, stable: bool) -> float:
    """The wall-stiffness factor of the boundary (doubling or halving, then bisection)."""
    good, bad = 1.0, 1.0
    if stable:
        while loop.radius(factor=bad) < 1.0:
            good, bad = bad, 2.0 * bad
            if bad > _MAX_STIFFNESS_FACTOR:
                return math.inf
    else:
        while loop.radius(factor=good) >= 1.0:
            bad, good = good, 0.5 * good
            if good < 1.0 / _MAX_STIFFNESS_FACTOR:
                return math.inf
    for _ in range(40):
        mid = math.sqrt(good * bad)
        good, bad = (mid, bad) if loop.radius(factor=mid) < 1.0 else (good, mid)
        if bad / good < 1.0 + 1e-4:
            break
    return math.sqrt(good * bad)


def _central_difference(function: Any, x: FloatArray, step: float) -> FloatArray:
    """The derivative d function / d x, shape (len(function(x)), len(x)), by central differences."""
    columns = []
    for i in range(x.size):
        dx = np.zeros(x.size)
        dx[i] = step
        columns.append((np.asarray(function(x + dx)) - np.asarray(function(x - dx))) / (2 * step))
    return np.stack(columns, axis=-1)


def controller_linearisation(
    scenario: Any, q0: FloatArray, force: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """The controller's torque's derivatives at ``(q0, 0, F_d)`` from its own step.

    Returns
    -------
    gain_q : ndarray, shape (n, n)
        N m/rad.
    gain_dq : ndarray, shape (n, n)
        N m s/rad.
    gain_force : ndarray, shape (n,)
        ``d tau / d F_E,y`` (m).
    """
    from nsforce.reference import TaskReference

    controller = scenario.controller()
    n = q0.size
    reference = TaskReference(position=scenario.model.tcp_position(q0), force=force)

    def torque(q: FloatArray, dq: FloatArray, fy: float) -> FloatArray:
        controller.reset()
        measured = np.array([force[0], fy])
        return np.array(controller.step(q, dq, reference, measured).torque)

    zeros = np.zeros(n)
    gain_q = _central_difference(lambda q: torque(q, zeros, force[1]), q0, 1e-6)
    gain_dq = _central_difference(lambda dq: torque(q0, dq, force[1]), zeros, 1e-6)
    gain_force = _central_difference(lambda f: torque(q0, zeros, f[0]), force[1:2], 1e-3)
    return gain_q, gain_dq, gain_force[:, 0]


def force_loop_stability(scenario: Any) -> ForceLoopStability:
    """The stability of a scenario's force loop around its start pose.

    Reads ``control_rate``, ``control_delay`` (default 0), ``sensor`` (default None: no filter;
    else ``.cutoff_hz``, ``.order``), ``drive`` (default None: rigid joints), ``wall``,
    ``gains``, ``robot``, ``model`` and ``initial_q``. Rigid joints and an exact controller model
    use the ``"normal"`` model, anything else the ``"joint"`` model (module docstring).

    Parameters
    ----------
    scenario : nsforce.Scenario

    Returns
    -------
    ForceLoopStability

    Raises
    ------
    ValueError
        A scenario without a wall, or an invalid delay, filter or drive.
    """
    wall = getattr(scenario, "wall", None)
    if wall is None:
        raise ValueError("the force loop's stability needs a scenario with a wall")
    rate = _positive("control_rate", scenario.control_rate)
    delay = _delay(getattr(scenario, "control_delay", 0))
    sensor = getattr(scenario, "sensor", None)
    filt = None if sensor is None else butterworth_lowpass(sensor.order, sensor.cutoff_hz, rate)
    drive = getattr(scenario, "drive", None)
    robot = scenario.robot
    q0 = np.asarray(scenario.initial_q, dtype=float)
    n = q0.size
    h = np.asarray(robot.mass_matrix(q0), dtype=float)
    rigid_drive = drive is not None and _rigid_drive(drive, n)
    h_seen = h + _reflected_inertia(drive, n) if rigid_drive else h
    jn = np.asarray(robot.jacobian(q0), dtype=float)[1]
    normal_mass = 1.0 / float(jn @ np.linalg.solve(h_seen, jn))
    gains = scenario.gains
    normal = (float(gains.kp[1][1]), float(gains.kv[1][1]), float(gains.kf[1][1]))
    joint = None
    if drive is not None or scenario.model != robot:
        force = np.asarray(scenario.desired_force, dtype=float)
        geometric = force[1] * _central_difference(
            lambda q: np.asarray(robot.jacobian(q))[1], q0, 1e-6
        ) + _central_difference(lambda q: np.asarray(robot.gravity_torque(q)), q0, 1e-6)
        joint = (h, jn, geometric, *controller_linearisation(scenario, q0, force))
    slopes = None
    if drive is not None:
        slopes = (
            friction_slope(getattr(scenario, "friction", None), joints=n),
            friction_slope(compensator=getattr(scenario, "compensator", None), joints=n),
        )
    loop = _Loop(
        period=1.0 / rate,
        delay=delay,
        filt=filt,
        drive=drive,
        wall_stiffness=float(wall.stiffness),
        wall_damping=float(wall.damping),
        normal_mass=normal_mass,
        gains=normal,
        joint=joint,
        slopes=slopes,
    )
    return loop_stability(loop)


def warn_if_unstable(scenario: Any, stacklevel: int = 5) -> ForceLoopStability:
    """:func:`force_loop_stability` of ``scenario``, warning when the loop is unstable.

    The warning is a :class:`ForceLoopWarning` with the verdict's message; a scenario with
    real-robot effects calls it when it is built.
    """
    verdict = force_loop_stability(scenario)
    if not verdict.stable:
        warnings.warn(verdict.message(), ForceLoopWarning, stacklevel=stacklevel)
    return verdict
