"""The linear models of the force loop (:mod:`nsforce.force_loop_stability`'s building blocks).

The discrete Butterworth filter, the exact zero-order-hold discretisation, the one-period map of a
sampled loop with delay and filter, and the two plants: the normal loop and the joint-space model
with an optional drive (``docs/real_robot.md#the-force-loops-stability-check``).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce._validation import FloatArray

__all__ = [
    "butterworth_lowpass",
    "friction_slope",
    "joint_loop_matrix",
    "normal_loop_matrix",
    "sampled_loop_matrix",
    "spectral_radius",
    "zero_order_hold",
]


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
    friction: ArrayLike = 0.0,
    compensation: ArrayLike = 0.0,
) -> FloatArray:
    """The one-period map of the joint-space model (the ``"joint"`` model).

    Links ``H qdd = tau_link - j_n^T F - G q`` (``j_n`` the normal row of J, ``G`` the stiffness
    of ``g(q) + J(q)^T e_y F_d``); without a drive ``tau_link = tau_cmd``; with one, per motor
    (link-side angle ``p = theta_m / r``) ``r^2 B pdd = T^-T tau_cmd - tau_s``, ``tau_s = k (p - T
    q) + d (pdot - T qd)``, ``tau_link = T^T tau_s`` (T = I for ``"joint"``, the lower-triangular
    ones for ``"absolute"``); an infinite stiffness is a rigid drive, ``H + T^T r^2 B T``. The
    controller ``tau_cmd = K_q q_m + K_dq qd_m + k_F F_m`` reads ``q_m = T^-1 p`` (``"motor"``) or
    ``q`` (``"link"``). The gear friction and the compensator enter by their slopes at rest
    (motor side, ``c_f = f'(0)``, ``c_c = fhat'(0)``): the motors feel ``- r^2 c_f pdot``
    (link side) and the command, sampled and delayed with it, adds ``r^2 c_c pdot(t_k)``.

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
    friction, compensation : float or array_like, shape (n,)
        ``c_f``, ``c_c``: the slopes at zero velocity of the gear friction and of the controller's
        compensator (N m s/rad, motor side; :func:`friction_slope`); only with a drive.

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
    gains = np.hstack([kq, kd])
    if drive is None or _rigid_drive(drive, n):
        inertia = h if drive is None else h + _reflected_inertia(drive, n)
        hi = np.linalg.inv(inertia)
        # The friction and the compensator reflected through the gear: T^T r^2 c T qd.
        reflect = zero if drive is None else _reflected(drive, n, friction)
        a = np.block([[zero, eye], [-hi @ wall_k, -hi @ (wall_b + reflect)]])
        b = np.vstack([zero, hi])
        measured = np.eye(2 * n)
        if drive is not None:
            gains = np.hstack([kq, kd + _reflected(drive, n, compensation)])
        force = np.concatenate([kw * jn, bw * jn])
    else:
        t, r2b, k, d = _drive_matrices(drive, n)
        r2 = _drive_field(drive, "gear_ratio", n) ** 2
        c_f = r2 * _slope("friction", friction, n)
        c_c = r2 * _slope("compensation", compensation, n)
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
                [mi @ k @ t, mi @ d @ t, -mi @ k, -mi @ (d + np.diag(c_f))],
            ]
        )
        b = np.vstack([zero, zero, zero, mi @ np.linalg.inv(tt)])
        force = np.concatenate([kw * jn, bw * jn, np.zeros(2 * n)])
        if _measure(drive) == "motor":
            ti = np.linalg.inv(t)
            measured = np.block([[zero, zero, ti, zero], [zero, zero, zero, ti]])
        else:
            measured = np.block([[eye, zero, zero, zero], [zero, eye, zero, zero]])
        # The compensator reads the motor velocities: a command T^T r^2 c_c pdot (as tau_cmd).
        measured = np.vstack([measured, np.block([[zero, zero, zero, eye]])])
        gains = np.hstack([gains, tt @ np.diag(c_c)])
    return sampled_loop_matrix(a, b, measured, force, gains, kfv, period, delay, filt)


def friction_slope(friction: Any = None, compensator: Any = None, joints: int = 1) -> FloatArray:
    """The slope at zero velocity of a gear friction or of a compensator (motor side).

    ``f'(0) = (coulomb + stribeck) / smoothing_velocity + viscous`` (the smoothed sign's slope;
    a compensator has no ``stribeck``).

    Parameters
    ----------
    friction : object or None
        ``coulomb`` (N m), ``viscous`` (N m s/rad), ``smoothing_velocity`` (rad/s) and, for a
        friction, ``stribeck`` (N m): scalars or shape (joints,).
    compensator : object or None
        Used when ``friction`` is None (the same fields without ``stribeck``).
    joints : int

    Returns
    -------
    ndarray, shape (joints,)
        N m s/rad; zeros for None.
    """
    table = friction if friction is not None else compensator
    if table is None:
        return np.zeros(joints)
    peak = _drive_field(table, "coulomb", joints)
    if hasattr(table, "stribeck"):
        peak = peak + _drive_field(table, "stribeck", joints)
    smoothing = _drive_field(table, "smoothing_velocity", joints)
    if np.any(smoothing <= 0.0):
        raise ValueError(f"smoothing_velocity must be positive, got {smoothing}")
    return peak / smoothing + _drive_field(table, "viscous", joints)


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


def _slope(name: str, value: ArrayLike, n: int) -> FloatArray:
    slope = np.array(np.broadcast_to(np.asarray(value, dtype=float), (n,)))
    if not np.all(np.isfinite(slope)):
        raise ValueError(f"{name} slope must be finite, got {slope}")
    return slope


def _reflected(drive: Any, n: int, slope: ArrayLike) -> FloatArray:
    """``T^T diag(r^2 c) T``: a motor-side damping ``c`` as a joint-side one (rigid drive)."""
    t = _transmission(drive, n)
    r = _drive_field(drive, "gear_ratio", n)
    return t.T @ np.diag(r**2 * _slope("friction", slope, n)) @ t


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
