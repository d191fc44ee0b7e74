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
  F_m) + ...``): ``m_n yddot = m_n u + F_m - F``, :func:`normal_loop_matrix`.
- ``"joint"`` (a drive, or a controller model that differs from the plant): the joint-space
  linear plant (links, and with a drive the motors behind belts), the controller linearised by
  finite differences of its own step at the start pose, :func:`joint_loop_matrix`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce._validation import FloatArray

__all__ = [
    "ForceLoopStability",
    "ForceLoopWarning",
    "butterworth_lowpass",
    "force_loop_stability",
    "joint_loop_matrix",
    "normal_loop_matrix",
    "spectral_radius",
    "zero_order_hold",
]

_MAX_DELAY_SEARCHED = 200  # periods: the delay margin's search stops there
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
        D = 0 is; capped at 200 (searched up to there).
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


# ---- building blocks ----


def butterworth_lowpass(
    order: int, cutoff_hz: float, sample_rate: float
) -> tuple[FloatArray, FloatArray]:
    """Discrete Butterworth low-pass of order 1 or 2: bilinear transform pre-warped at the cutoff.

    Parameters
    ----------
    order : int
        1 or 2.
    cutoff_hz : float
        Cutoff ``f_f`` (Hz), ``0 < f_f < sample_rate / 2``.
    sample_rate : float
        Update rate (Hz), here the control rate.

    Returns
    -------
    b, a : ndarray, shape (order + 1,)
        ``H(z) = (b0 + b1 z^-1 + ...) / (1 + a1 z^-1 + ...)``, ``a[0] = 1``; unit gain at DC,
        ``|H| = 1/sqrt(2)`` at the cutoff.

    Raises
    ------
    ValueError
        An order other than 1, 2, or a cutoff outside (0, sample_rate / 2).
    """
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order not in (1, 2):
        raise ValueError(f"filter order must be 1 or 2, got {order!r}")
    fs = _positive("sample_rate", sample_rate)
    fc = _positive("cutoff_hz", cutoff_hz)
    if not fc < 0.5 * fs:
        raise ValueError(f"cutoff_hz must be below half the rate ({0.5 * fs} Hz), got {fc}")
    k = math.tan(math.pi * fc / fs)  # the pre-warped cutoff times T / 2
    if order == 1:
        den = 1.0 + k
        return np.array([k, k]) / den, np.array([1.0, (k - 1.0) / den])
    s2 = math.sqrt(2.0)
    den = 1.0 + s2 * k + k * k
    b = np.array([1.0, 2.0, 1.0]) * (k * k / den)
    a = np.array([1.0, 2.0 * (k * k - 1.0) / den, (1.0 - s2 * k + k * k) / den])
    return b, a


def zero_order_hold(a: ArrayLike, b: ArrayLike, period: float) -> tuple[FloatArray, FloatArray]:
    """Exact discretisation of ``xdot = A x + B w`` with ``w`` held over one period.

    ``[Phi, Gamma] = [I, 0] exp([[A, B], [0, 0]] T)``, the exponential computed as the 2^k-th
    power of one classic RK4 step of ``T / 2^k`` (RK4 of a linear system is its fourth-order
    Taylor polynomial); the substep makes ``|M| h <= 1e-2``, so the result is exact to about
    1e-10 relative, with numpy alone.

    Parameters
    ----------
    a : array_like, shape (n, n)
    b : array_like, shape (n, m)
    period : float
        T (s).

    Returns
    -------
    phi : ndarray, shape (n, n)
    gamma : ndarray, shape (n, m)
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    t = _positive("period", period)
    n, m = b.shape
    if a.shape != (n, n):
        raise ValueError(f"a must be ({n}, {n}) to match b {b.shape}, got {a.shape}")
    big = np.zeros((n + m, n + m))
    big[:n, :n] = a
    big[:n, n:] = b
    norm = float(np.abs(big).sum(axis=1).max()) * t
    squarings = max(0, math.ceil(math.log2(max(norm, 1e-300) / 1e-2)))
    h = big * (t / 2.0**squarings)
    step = np.eye(n + m)
    term = np.eye(n + m)
    for i in range(1, 5):
        term = term @ h / i
        step = step + term
    for _ in range(squarings):
        step = step @ step
    return step[:n, :n], step[:n, n:]


def spectral_radius(matrix: ArrayLike) -> float:
    """``max |eig|`` of a square matrix (dimensionless)."""
    values = np.linalg.eigvals(np.asarray(matrix, dtype=float))
    return float(np.max(np.abs(values))) if values.size else 0.0


def _filter_state_space(
    filt: tuple[ArrayLike, ArrayLike] | None,
) -> tuple[FloatArray, FloatArray, FloatArray, float]:
    """(Af, Bf, Cf, Df) of the transposed direct form II of b / a; no filter: Df = 1."""
    if filt is None:
        return np.zeros((0, 0)), np.zeros(0), np.zeros(0), 1.0
    b = np.asarray(filt[0], dtype=float)
    a = np.asarray(filt[1], dtype=float)
    if b.shape != a.shape or b.ndim != 1 or a[0] != 1.0:
        raise ValueError("the filter must be (b, a) of equal length with a[0] = 1")
    order = b.size - 1
    af = np.zeros((order, order))
    af[:, 0] = -a[1:]
    af[: order - 1, 1:] = np.eye(order - 1)
    return af, b[1:] - a[1:] * b[0], np.eye(order)[0], float(b[0])


def sampled_loop_matrix(
    a: ArrayLike,
    b: ArrayLike,
    measured: ArrayLike,
    force: ArrayLike,
    gain_measured: ArrayLike,
    gain_force: ArrayLike,
    period: float,
    delay: int = 0,
    filt: tuple[ArrayLike, ArrayLike] | None = None,
) -> FloatArray:
    """The one-period map of a sampled loop: ZOH plant, delay, force filter, static controller.

    Plant ``xdot = A x + B w`` with ``w`` the command computed D periods earlier, held; the
    controller reads ``m_k = C_m x(t_k)`` and the filtered force ``F_m,k`` (the filter fed with
    ``f_k = c_f x(t_k)``, its output at t_k used at t_k) and commands ``v_k = K_m m_k + k_F F_m,k``.
    State ``[x, filter state, v_{k-D} ... v_{k-1}]``.

    Parameters
    ----------
    a : array_like, shape (nx, nx)
    b : array_like, shape (nx, nu)
    measured : array_like, shape (nm, nx)
        ``C_m``.
    force : array_like, shape (nx,)
        ``c_f``: the true contact force (deviation, N) from the state.
    gain_measured : array_like, shape (nu, nm)
    gain_force : array_like, shape (nu,)
    period : float
        T (s).
    delay : int
        D >= 0 (periods).
    filt : (b, a) or None
        The discrete force filter (:func:`butterworth_lowpass`); None: none.

    Returns
    -------
    ndarray, shape (nx + order + D nu, nx + order + D nu)
    """
    delay = _delay(delay)
    phi, gamma = zero_order_hold(a, b, period)
    nx, nu = gamma.shape
    cm = np.asarray(measured, dtype=float).reshape(-1, nx)
    cf = np.asarray(force, dtype=float).reshape(nx)
    km = np.asarray(gain_measured, dtype=float).reshape(nu, cm.shape[0])
    kf = np.asarray(gain_force, dtype=float).reshape(nu)
    af, bf, cfil, dfil = _filter_state_space(filt)
    nf = af.shape[0]
    size = nx + nf + delay * nu
    # v_k as a row map of the state: K_m C_m x + k_F (Cf s + Df c_f x)
    command = np.zeros((nu, size))
    command[:, :nx] = km @ cm + dfil * np.outer(kf, cf)
    command[:, nx : nx + nf] = np.outer(kf, cfil)
    out = np.zeros((size, size))
    applied = command if delay == 0 else np.eye(size)[nx + nf : nx + nf + nu]
    out[:nx] = gamma @ applied
    out[:nx, :nx] += phi
    out[nx : nx + nf, :nx] = np.outer(bf, cf)
    out[nx : nx + nf, nx : nx + nf] = af
    if delay > 0:
        start = nx + nf
        out[start : size - nu, start + nu : size] = np.eye((delay - 1) * nu)
        out[size - nu :] = command
    return out


def normal_loop_matrix(
    mass: float,
    kv: float,
    kf: float,
    wall_stiffness: float,
    wall_damping: float,
    period: float,
    delay: int = 0,
    filt: tuple[ArrayLike, ArrayLike] | None = None,
    kp: float = 0.0,
) -> FloatArray:
    """The one-period map of the rigid normal loop (the ``"normal"`` model).

    ``m_n yddot = v - F``, ``F = k_w y + b_w ydot`` (deviations from the start pose),
    ``v = m_n u + F_m``, ``u = -Kp y - Kv ydot - Kf F_m`` at the samples, held; ``F_m`` the
    filtered sample of F.

    Parameters
    ----------
    mass : float
        ``m_n`` (kg).
    kv, kf, kp : float
        The normal rows of Kv (1/s), Kf (m/(N s^2)) and Kp (1/s^2).
    wall_stiffness, wall_damping : float
        ``k_w`` (N/m), ``b_w`` (N s/m).
    period : float
        T (s).
    delay : int
        D (periods).
    filt : (b, a) or None

    Returns
    -------
    ndarray, shape (2 + order + D, 2 + order + D)
    """
    m = _positive("mass", mass)
    kw = _non_negative("wall_stiffness", wall_stiffness)
    bw = _non_negative("wall_damping", wall_damping)
    a = np.array([[0.0, 1.0], [-kw / m, -bw / m]])
    b = np.array([[0.0], [1.0 / m]])
    gains = np.array([[-m * float(kp), -m * float(kv)]])
    return sampled_loop_matrix(
        a, b, np.eye(2), [kw, bw], gains, [1.0 - m * float(kf)], period, delay, filt
    )


def joint_loop_matrix(
    mass_matrix: ArrayLike,
    normal_jacobian: ArrayLike,
    geometric_stiffness: ArrayLike,
    gain_q: ArrayLike,
    gain_dq: ArrayLike,
    gain_force: ArrayLike,
    wall_stiffness: float,
    wall_damping: float,
    period: float,
    delay: int = 0,
    filt: tuple[ArrayLike, ArrayLike] | None = None,
    drive: Any = None,
) -> FloatArray:
    """The one-period map of the joint-space model (the ``"joint"`` model).

    Links ``H qdd = tau_link - j_n^T F - G q`` (``j_n`` the normal row of J, ``G`` the stiffness
    of ``g(q) + J(q)^T e_y F_d``); without a drive ``tau_link = tau_cmd``; with one, per motor
    (link-side angle ``p = theta_m / r``) ``r^2 B pdd = T^-T tau_cmd - tau_s``, ``tau_s = k (p - T
    q) + d (pdot - T qd)``, ``tau_link = T^T tau_s`` (T = I for ``"joint"``, the lower-triangular
    ones for ``"absolute"``); an infinite stiffness is a rigid drive, ``H + T^T r^2 B T``. The
    controller ``tau_cmd = K_q q_m + K_dq qd_m + k_F F_m`` reads ``q_m = T^-1 p`` (``"motor"``) or
    ``q`` (``"link"``).

    Parameters
    ----------
    mass_matrix : array_like, shape (n, n)
        The plant's H at the start pose (kg m^2).
    normal_jacobian : array_like, shape (n,)
        ``e_y^T J`` (m/rad).
    geometric_stiffness : array_like, shape (n, n)
        G (N m/rad).
    gain_q, gain_dq : array_like, shape (n, n)
        The controller's ``d tau / d q`` (N m/rad), ``d tau / d qd`` (N m s/rad).
    gain_force : array_like, shape (n,)
        ``d tau / d F_m`` (m).
    wall_stiffness, wall_damping : float
        N/m, N s/m.
    period : float
        T (s).
    delay : int
    filt : (b, a) or None
    drive : object or None
        ``gear_ratio``, ``motor_inertia`` (kg m^2), ``stiffness`` (N m/rad), ``damping`` (N m
        s/rad): shape (n,) each; ``transmission``, ``measure``.

    Returns
    -------
    ndarray, square
    """
    h = np.asarray(mass_matrix, dtype=float)
    n = h.shape[0]
    jn = np.asarray(normal_jacobian, dtype=float).reshape(n)
    g = np.asarray(geometric_stiffness, dtype=float).reshape(n, n)
    kw = _non_negative("wall_stiffness", wall_stiffness)
    bw = _non_negative("wall_damping", wall_damping)
    kq = np.asarray(gain_q, dtype=float).reshape(n, n)
    kd = np.asarray(gain_dq, dtype=float).reshape(n, n)
    kfv = np.asarray(gain_force, dtype=float).reshape(n)
    wall_k = kw * np.outer(jn, jn) + g
    wall_b = bw * np.outer(jn, jn)
    eye, zero = np.eye(n), np.zeros((n, n))
    if drive is None or _rigid_drive(drive, n):
        inertia = h if drive is None else h + _reflected_inertia(drive, n)
        hi = np.linalg.inv(inertia)
        a = np.block([[zero, eye], [-hi @ wall_k, -hi @ wall_b]])
        b = np.vstack([zero, hi])
        measured = np.eye(2 * n)
        force = np.concatenate([kw * jn, bw * jn])
    else:
        t, r2b, k, d = _drive_matrices(drive, n)
        hi = np.linalg.inv(h)
        mi = np.linalg.inv(r2b)
        tt = t.T
        a = np.block(
            [
                [zero, eye, zero, zero],
                [
                    -hi @ (wall_k + tt @ k @ t),
                    -hi @ (wall_b + tt @ d @ t),
                    hi @ tt @ k,
                    hi @ tt @ d,
                ],
                [zero, zero, zero, eye],
                [mi @ k @ t, mi @ d @ t, -mi @ k, -mi @ d],
            ]
        )
        b = np.vstack([zero, zero, zero, mi @ np.linalg.inv(tt)])
        force = np.concatenate([kw * jn, bw * jn, np.zeros(2 * n)])
        if _measure(drive) == "motor":
            ti = np.linalg.inv(t)
            measured = np.block([[zero, zero, ti, zero], [zero, zero, zero, ti]])
        else:
            measured = np.block([[eye, zero, zero, zero], [zero, eye, zero, zero]])
    gains = np.hstack([kq, kd])
    return sampled_loop_matrix(a, b, measured, force, gains, kfv, period, delay, filt)


# ---- the drive's fields ----


def _drive_field(drive: Any, name: str, n: int) -> FloatArray:
    value = np.broadcast_to(np.asarray(getattr(drive, name), dtype=float), (n,))
    if np.any(np.isnan(value)) or np.any(value < 0.0):
        raise ValueError(f"drive.{name} must be non-negative, got {value}")
    return np.array(value)


def _transmission(drive: Any, n: int) -> FloatArray:
    kind = getattr(drive, "transmission", "joint")
    if kind == "joint":
        return np.eye(n)
    if kind == "absolute":
        return np.tril(np.ones((n, n)))
    raise ValueError(f"drive.transmission must be 'joint' or 'absolute', got {kind!r}")


def _measure(drive: Any) -> str:
    kind = getattr(drive, "measure", "motor")
    if kind not in ("motor", "link"):
        raise ValueError(f"drive.measure must be 'motor' or 'link', got {kind!r}")
    return str(kind)


def _rigid_drive(drive: Any, n: int) -> bool:
    return bool(np.all(np.isinf(_drive_field(drive, "stiffness", n))))


def _reflected_inertia(drive: Any, n: int) -> FloatArray:
    t = _transmission(drive, n)
    r = _drive_field(drive, "gear_ratio", n)
    return t.T @ np.diag(r**2 * _drive_field(drive, "motor_inertia", n)) @ t


def _drive_matrices(drive: Any, n: int) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    t = _transmission(drive, n)
    r = _drive_field(drive, "gear_ratio", n)
    r2b = r**2 * _drive_field(drive, "motor_inertia", n)
    stiffness = _drive_field(drive, "stiffness", n)
    if np.any(np.isinf(stiffness)) or np.any(r2b <= 0.0):
        raise ValueError(
            "a compliant drive needs finite stiffness and positive gear_ratio and motor_inertia "
            "on every joint (all stiffnesses infinite: a rigid drive)"
        )
    return t, np.diag(r2b), np.diag(stiffness), np.diag(_drive_field(drive, "damping", n))


# ---- small checks ----


def _positive(name: str, value: float) -> float:
    number = float(value)
    if not (math.isfinite(number) and number > 0.0):
        raise ValueError(f"{name} must be positive and finite, got {value!r}")
    return number


def _non_negative(name: str, value: float) -> float:
    number = float(value)
    if not (math.isfinite(number) and number >= 0.0):
        raise ValueError(f"{name} must be finite and non-negative, got {value!r}")
    return number


def _delay(delay: int) -> int:
    if isinstance(delay, bool) or not isinstance(delay, (int, np.integer)) or delay < 0:
        raise ValueError(f"control_delay must be a whole number of periods >= 0, got {delay!r}")
    return int(delay)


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
    good, bad = 0, 1
    while loop.radius(delay=bad) < 1.0:
        good, bad = bad, 2 * bad
        if good >= _MAX_DELAY_SEARCHED:
            return _MAX_DELAY_SEARCHED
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
    """d function / d x, shape (len(function(x)), len(x)), by central differences."""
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
    if drive is not None and _rigid_drive(drive, n):
        h_seen = h + _reflected_inertia(drive, n)
    else:
        h_seen = h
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
    )
    return loop_stability(loop)
