"""The paper's controller from Python: gains, secondary task, references and ``Controller``."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, as_int, validated
from nsforce.decomposition import INVERSES, check_inverse
from nsforce.robot import PlanarRobot
from nsforce.status import Status

NullSpaceLawName = Literal["velocity", "posture", "none"]
NULL_SPACE_LAWS: tuple[str, ...] = tuple(_core.NullSpaceLaw.__members__)  # the C++ enum's names
SafeModeName = Literal["zero", "damping", "hold"]
SAFE_MODES: tuple[str, ...] = tuple(_core.SafeMode.__members__)
INPUT_LIMIT_FIELDS: tuple[str, ...] = (
    "joint_angle",
    "joint_velocity",
    "position",
    "velocity",
    "acceleration",
    "force",
)

# The defaults, read once from the extension (one place per value: the C++ structs).
_GAINS = _core.ControllerGains()
_SECONDARY = _core.SecondaryTask()
_REFERENCE = _core.TaskReference()
_OPTIONS = _core.ControllerOptions(4)  # the defaults do not depend on the number of joints
_LIMITS = _core.InputLimits()


def _is_scalar(value: Any) -> bool:
    return isinstance(value, (numbers.Number, np.generic)) or (
        isinstance(value, np.ndarray) and value.ndim == 0
    )


def _gain_matrix(name: str, value: ArrayLike) -> FloatArray:
    """A 2x2 gain from a 2x2 array, a diagonal of length 2, or a scalar (isotropic)."""
    try:
        shape = np.shape(value)
    except ValueError:  # ragged: as_array names it
        shape = None
    if shape == ():
        return np.diag([as_float(name, value)] * 2)  # (zeros off the diagonal, never -0.0)
    if shape == (2,):
        return np.diag(as_array(name, value, (2,), finite=False))
    return as_array(name, value, (2, 2), finite=False)


@dataclass(frozen=True)
class ControllerGains:
    """Task-space gains of eq. (16) and the null-space damping of eq. (17).

    The values are checked by the C++ ``ControllerGains::validate`` (``ValueError`` naming
    ``gains.<field>``, with the matrix and why it is refused). Defaults: the C++ struct's
    (``docs/method.md#defaults``).

    Parameters
    ----------
    kp : array_like, (2, 2) or (2,) or scalar
        Position gain ``Kp`` (1/s^2), symmetric positive semi-definite. Default: position control
        along the wall only.
    kv : array_like
        Velocity gain ``Kv`` (1/s), symmetric positive definite.
    kf : array_like
        Force gain ``Kf`` (m / (N s^2)), symmetric positive semi-definite. Default: force control
        normal to the wall.
    kn : float
        Null-space damping ``kn >= 0`` (1/s). Low values make the arm yield to obstacles.
    """

    kp: Any = field(default_factory=lambda: np.array(_GAINS.kp))
    kv: Any = field(default_factory=lambda: np.array(_GAINS.kv))
    kf: Any = field(default_factory=lambda: np.array(_GAINS.kf))
    kn: float = _GAINS.kn
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        values: dict[str, Any] = {
            name: _gain_matrix(f"gains.{name}", getattr(self, name)) for name in ("kp", "kv", "kf")
        }
        values["kn"] = as_float("gains.kn", self.kn)
        core = validated(_core.ControllerGains, "gains", values)
        for name in ("kp", "kv", "kf"):
            values[name].setflags(write=False)
            object.__setattr__(self, name, values[name])
        object.__setattr__(self, "kn", values["kn"])
        object.__setattr__(self, "_core", core)

    def _to_core(self) -> Any:
        """The validated C++ gains (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, ControllerGains):
            return NotImplemented
        return (
            all(np.array_equal(getattr(self, n), getattr(other, n)) for n in ("kp", "kv", "kf"))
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
        Weight of the manipulability ``w = sqrt(det(J J^T))``.
    k_o : float
        Optimisation step of ``phid = k_o Nbar H^-1 psi`` (eq. 27).
    force : array_like, shape (2,)
        The TCP force of the torque cost (N); the scenario sets it to ``F_d``.
    """

    w_tau: float = _SECONDARY.w_tau
    w_man: float = _SECONDARY.w_man
    k_o: float = _SECONDARY.k_o
    force: Any = tuple(_SECONDARY.force)
    _core: Any = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        values: dict[str, Any] = {}
        for name in ("w_tau", "w_man", "k_o"):
            values[name] = as_float(f"secondary.{name}", getattr(self, name))
            object.__setattr__(self, name, values[name])
        force = as_array("secondary.force", self.force, (2,), finite=False)
        force.setflags(write=False)
        object.__setattr__(self, "force", force)
        values["force"] = force
        object.__setattr__(self, "_core", validated(_core.SecondaryTask, "secondary", values))

    def _to_core(self) -> Any:
        """The validated C++ secondary task (built once)."""
        return self._core

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, SecondaryTask):
            return NotImplemented
        return (self.w_tau, self.w_man, self.k_o) == (
            other.w_tau,
            other.w_man,
            other.k_o,
        ) and np.array_equal(self.force, other.force)

    __hash__ = None  # type: ignore[assignment]


class TaskReference:
    """Desired TCP position (m), velocity (m/s), acceleration (m/s^2) and force ``F_d`` (N).

    Non-finite values are accepted here on purpose: the controller flags them as
    ``Status.INVALID_INPUT`` and returns its safe torque.
    """

    __slots__ = ("_core",)

    def __init__(
        self,
        position: ArrayLike,
        velocity: ArrayLike = tuple(_REFERENCE.velocity),
        acceleration: ArrayLike = tuple(_REFERENCE.acceleration),
        force: ArrayLike = tuple(_REFERENCE.force),
    ) -> None:
        self._core = _core.TaskReference(
            as_array("position", position, (2,), finite=False),
            as_array("velocity", velocity, (2,), finite=False),
            as_array("acceleration", acceleration, (2,), finite=False),
            as_array("force", force, (2,), finite=False),
        )

    @property
    def position(self) -> FloatArray:
        """Desired TCP position (m), shape (2,)."""
        return np.array(self._core.position)

    @property
    def velocity(self) -> FloatArray:
        """Desired TCP velocity (m/s), shape (2,)."""
        return np.array(self._core.velocity)

    @property
    def acceleration(self) -> FloatArray:
        """Desired TCP acceleration (m/s^2), shape (2,)."""
        return np.array(self._core.acceleration)

    @property
    def force(self) -> FloatArray:
        """Desired TCP force on the environment (N), shape (2,)."""
        return np.array(self._core.force)

    def __repr__(self) -> str:
        return (
            f"TaskReference(position={self.position.tolist()}, velocity={self.velocity.tolist()}, "
            f"acceleration={self.acceleration.tolist()}, force={self.force.tolist()})"
        )


class ControlCommand:
    """What one controller step produced.

    Attributes
    ----------
    torque : ndarray, shape (n,)
        Joint torque (N m).
    status : Status
        What happened (``Status.OK`` when nothing is to report).
    task_acceleration : ndarray, shape (2,)
        ``xdd_c`` of eq. (16) (m/s^2).
    null_space_velocity, null_space_acceleration, null_space_error : ndarray, shape (n,)
        ``phid``, ``phidd`` and ``en_dot = Nbar (phid - dq)``.
    task_conditioning : float
        sigma_min / sigma_max of ``J H^-1 J^T``.
    manipulability : float
        ``w`` at the step's state (m^2).
    """

    __slots__ = ("_core",)

    def __init__(self, core: Any) -> None:
        self._core = core

    @property
    def torque(self) -> FloatArray:
        """Joint torque (N m), shape (n,)."""
        return self._core.torque

    @property
    def status(self) -> Status:
        """What happened (``Status.OK`` when nothing is to report)."""
        return Status(self._core.status)

    @property
    def task_acceleration(self) -> FloatArray:
        """``xdd_c`` of eq. (16) (m/s^2), shape (2,)."""
        return self._core.task_acceleration

    @property
    def null_space_velocity(self) -> FloatArray:
        """``phid`` (rad/s), shape (n,)."""
        return self._core.null_space_velocity

    @property
    def null_space_acceleration(self) -> FloatArray:
        """``phidd`` (rad/s^2), shape (n,)."""
        return self._core.null_space_acceleration

    @property
    def null_space_error(self) -> FloatArray:
        """``en_dot = Nbar (phid - dq)`` (rad/s), shape (n,)."""
        return self._core.null_space_error

    @property
    def task_conditioning(self) -> float:
        """sigma_min / sigma_max of ``J H^-1 J^T``."""
        return float(self._core.task_conditioning)

    @property
    def manipulability(self) -> float:
        """``w`` at the step's state (m^2)."""
        return float(self._core.manipulability)

    def __repr__(self) -> str:
        return f"ControlCommand(torque={self.torque.tolist()}, status={self.status!r})"


def _limit_vector(name: str, value: ArrayLike, n: int) -> FloatArray:
    """A per-joint limit from a number (every joint) or an (n,) array; ``inf`` is off."""
    if _is_scalar(value):
        if isinstance(value, bool) or np.asarray(value).dtype.kind not in "iuf":
            raise TypeError(
                f"{name} must be a positive number or an array of shape ({n},), got {value!r}"
            )
        return np.full(n, float(value))
    return as_array(name, value, (n,), finite=False)


def controller_options(
    n: int,
    inverse: str = _OPTIONS.inverse.name,
    null_space_law: NullSpaceLawName = _OPTIONS.null_space_law.name,  # type: ignore[assignment]
    control_period: float = _OPTIONS.control_period,
    *,
    posture: ArrayLike | None = None,
    posture_stiffness: float = _OPTIONS.posture_stiffness,
    posture_damping: float = _OPTIONS.posture_damping,
    singularity_warning: float = _OPTIONS.singularity_warning,
    regularization_onset: float = _OPTIONS.regularization_onset,
    safe_mode: SafeModeName = _OPTIONS.safe_mode.name,  # type: ignore[assignment]
    safe_damping: float = _OPTIONS.safe_damping,
    hold_cycles: int = _OPTIONS.hold_cycles,
    input_limits: dict[str, float] | None = None,
    torque_limit: ArrayLike | None = None,
    torque_rate_limit: ArrayLike | None = None,
) -> Any:
    """The C++ ``ControllerOptions<n>`` of :class:`Controller`'s arguments (types and names only).

    The values are checked when the C++ controller is built (``ControllerOptions::validate``).
    """
    check_inverse(inverse)
    if null_space_law not in NULL_SPACE_LAWS:
        raise ValueError(f"null_space_law must be one of {NULL_SPACE_LAWS}, got {null_space_law!r}")
    if safe_mode not in SAFE_MODES:
        raise ValueError(f"safe_mode must be one of {SAFE_MODES}, got {safe_mode!r}")
    options = _core.ControllerOptions(n)
    options.inverse = _core.InverseType.__members__[inverse]
    options.null_space_law = _core.NullSpaceLaw.__members__[null_space_law]
    options.control_period = as_float("control_period", control_period)
    if posture is not None:
        options.posture = as_array("posture", posture, (n,), finite=False)
    options.posture_stiffness = as_float("posture_stiffness", posture_stiffness)
    options.posture_damping = as_float("posture_damping", posture_damping)
    options.singularity_warning = as_float("singularity_warning", singularity_warning)
    options.regularization_onset = as_float("regularization_onset", regularization_onset)
    options.safe_mode = _core.SafeMode.__members__[safe_mode]
    options.safe_damping = as_float("safe_damping", safe_damping)
    options.hold_cycles = as_int("hold_cycles", hold_cycles)
    limits = _core.InputLimits()
    for key, value in (input_limits or {}).items():
        if key not in INPUT_LIMIT_FIELDS:
            raise ValueError(
                f"unknown input limit {key!r} (known: {', '.join(INPUT_LIMIT_FIELDS)})"
            )
        setattr(limits, key, as_float(f"input_limits.{key}", value))
    options.input_limits = limits
    if torque_limit is not None:
        options.torque_limit = _limit_vector("torque_limit", torque_limit, n)
    if torque_rate_limit is not None:
        options.torque_rate_limit = _limit_vector("torque_rate_limit", torque_rate_limit, n)
    return options


class Controller:
    """The paper's force / impedance controller (eq. 11, 16, 17; ``docs/method.md#equations``).

    Every value is checked once, by the C++ controller's constructor (``ValueError`` naming
    ``gains.<field>``, ``secondary.<field>`` or the option, e.g. ``torque_limit[2]``); the
    defaults are the C++ ``ControllerOptions``' (``docs/method.md#defaults``).

    Parameters
    ----------
    robot : PlanarRobot
        The controller's model of the robot.
    gains : ControllerGains
    secondary : SecondaryTask
    inverse : {"dynamically_consistent", "moore_penrose"}
        The projection of the null-space part (the Moore-Penrose variant keeps the dynamically
        consistent ``phid`` and ``phidd``).
    null_space_law : {"velocity", "posture", "none"}
        The paper's velocity controller (eq. 17), a joint-posture PD projected with ``Nbar^T``, or
        nothing.
    control_period : float
        Sampling period (s); the torque-rate limit uses it.
    posture : array_like, shape (n,), optional
        Target of the posture law (rad); default zeros.
    posture_stiffness, posture_damping : float
        Gains of the posture law (N m/rad, N m s/rad).
    singularity_warning : float
        ``Status.NEAR_SINGULAR`` when sigma_min / sigma_max of ``J H^-1 J^T`` falls below it.
    regularization_onset : float
        Below this ratio (at most ``singularity_warning``) the task inertia is computed with a
        damped inverse, so the torque stays bounded through singularities at the price of dynamic
        consistency there; 0 disables it.
    safe_mode : {"zero", "damping", "hold"}
        Torque returned on invalid input or a failed factorisation: zero; ``-safe_damping *
        dq_last`` from the last valid velocity (zero before any valid cycle); or the last valid
        torque for ``hold_cycles`` cycles, then damping.
    safe_damping : float
        ``d`` of the damping safe torque (N m s/rad).
    hold_cycles : int
        Cycles the ``"hold"`` mode keeps the last valid torque.
    input_limits : mapping, optional
        Magnitudes beyond which an input is invalid: ``joint_angle`` (rad), ``joint_velocity``
        (rad/s), ``position`` (m), ``velocity`` (m/s), ``acceleration`` (m/s^2), ``force`` (N);
        the keys not given keep the C++ ``InputLimits`` defaults.
    torque_limit, torque_rate_limit : float or array_like (n,), optional
        Per-joint ``|tau_i|`` (N m) and ``|tau_i - tau_prev_i| / control_period`` (N m/s) limits;
        ``None`` (default) is off. ``Status.SATURATED`` when active.
    """

    def __init__(
        self,
        robot: PlanarRobot,
        gains: ControllerGains | None = None,
        secondary: SecondaryTask | None = None,
        inverse: str = _OPTIONS.inverse.name,
        null_space_law: NullSpaceLawName = _OPTIONS.null_space_law.name,  # type: ignore[assignment]
        control_period: float = _OPTIONS.control_period,
        *,
        posture: ArrayLike | None = None,
        posture_stiffness: float = _OPTIONS.posture_stiffness,
        posture_damping: float = _OPTIONS.posture_damping,
        singularity_warning: float = _OPTIONS.singularity_warning,
        regularization_onset: float = _OPTIONS.regularization_onset,
        safe_mode: SafeModeName = _OPTIONS.safe_mode.name,  # type: ignore[assignment]
        safe_damping: float = _OPTIONS.safe_damping,
        hold_cycles: int = _OPTIONS.hold_cycles,
        input_limits: dict[str, float] | None = None,
        torque_limit: ArrayLike | None = None,
        torque_rate_limit: ArrayLike | None = None,
    ) -> None:
        if not isinstance(robot, PlanarRobot):
            raise TypeError(f"robot must be a nsforce.PlanarRobot, got {type(robot).__name__}")
        gains = ControllerGains() if gains is None else gains
        secondary = SecondaryTask() if secondary is None else secondary
        if not isinstance(gains, ControllerGains):
            raise TypeError(f"gains must be a ControllerGains, got {type(gains).__name__}")
        if not isinstance(secondary, SecondaryTask):
            raise TypeError(f"secondary must be a SecondaryTask, got {type(secondary).__name__}")
        n = robot.dof
        options = controller_options(
            n,
            inverse,
            null_space_law,
            control_period,
            posture=posture,
            posture_stiffness=posture_stiffness,
            posture_damping=posture_damping,
            singularity_warning=singularity_warning,
            regularization_onset=regularization_onset,
            safe_mode=safe_mode,
            safe_damping=safe_damping,
            hold_cycles=hold_cycles,
            input_limits=input_limits,
            torque_limit=torque_limit,
            torque_rate_limit=torque_rate_limit,
        )
        self.robot = robot
        self.gains = gains
        self.secondary = secondary
        self.inverse = inverse
        self.null_space_law = null_space_law
        self.control_period = float(options.control_period)
        self.safe_mode = safe_mode
        self._n = n
        self._core = _core.Controller(robot._core, gains._core, secondary._core, options)

    def step(
        self,
        q: ArrayLike,
        dq: ArrayLike,
        reference: TaskReference,
        measured_force: ArrayLike,
    ) -> ControlCommand:
        """One control step at the measured state.

        Parameters
        ----------
        q, dq : array_like, shape (n,)
            Joint angles (rad) and velocities (rad/s).
        reference : TaskReference
        measured_force : array_like, shape (2,)
            ``F_E``, the force the TCP exerts on the environment (N).

        Returns
        -------
        ControlCommand
            ``.torque`` (n,) and ``.status``. Non-finite input gives the safe torque (zero) and
            ``Status.INVALID_INPUT``.
        """
        # The arrays are read (and, unless they are float64 of the right length, checked and
        # converted by _validation.as_array) in the binding: a few tens of ns, not microseconds.
        if type(reference) is not TaskReference and not isinstance(reference, TaskReference):
            raise TypeError(
                f"reference must be a nsforce.TaskReference, got {type(reference).__name__}"
            )
        return ControlCommand(self._core.step(q, dq, reference._core, measured_force))

    def set_gains(self, gains: ControllerGains) -> Status:
        """Replace the gains; invalid gains are refused (old ones kept) with INVALID_INPUT."""
        if not isinstance(gains, ControllerGains):
            raise TypeError(f"gains must be a ControllerGains, got {type(gains).__name__}")
        status = Status(self._core.set_gains(gains._to_core()))
        if status == Status.OK:
            self.gains = gains
        return status

    def reset(self, applied_torque: ArrayLike | None = None) -> None:
        """Forget the history (last valid velocity and torque).

        The torque-rate limiter restarts from ``applied_torque`` (default zero), the torque the
        drives apply now, so the first command after a reset is bumpless.
        """
        torque = (
            np.zeros(self._n)
            if applied_torque is None
            else as_array("applied_torque", applied_torque, (self._n,))
        )
        self._core.reset(torque)

    def desired_null_space_velocity(self, q: ArrayLike) -> FloatArray:
        """``phid(q) = k_o Nbar H^-1 psi(q)`` (rad/s), shape (n,)."""
        return self._core.desired_null_space_velocity(as_array("q", q, (self._n,)))

    def desired_null_space_acceleration(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """``phidd = (d phid / dq) dq`` (rad/s^2), shape (n,), exact."""
        return self._core.desired_null_space_acceleration(
            as_array("q", q, (self._n,)), as_array("dq", dq, (self._n,))
        )


def torque_cost_gradient(robot: PlanarRobot, q: ArrayLike, force: ArrayLike) -> FloatArray:
    """Gradient of ``p = |J^T F|^2``: ``dp/dq_k = 2 (J^T F)^T (dJ/dq_k)^T F`` (eq. 25-26)."""
    return _core.torque_cost_gradient(robot._core, robot._q(q), as_array("force", force, (2,)))


def manipulability(robot: PlanarRobot, q: ArrayLike) -> float:
    """Yoshikawa manipulability ``w = sqrt(det(J J^T))`` (m^2)."""
    return float(_core.manipulability(robot._core, robot._q(q)))


def manipulability_gradient(robot: PlanarRobot, q: ArrayLike) -> FloatArray:
    """Gradient ``dw/dq_k = w tr(J+ dJ/dq_k)``; zero at a singularity."""
    return _core.manipulability_gradient(robot._core, robot._q(q))


__all__ = [
    "INPUT_LIMIT_FIELDS",
    "INVERSES",
    "NULL_SPACE_LAWS",
    "SAFE_MODES",
    "ControlCommand",
    "Controller",
    "ControllerGains",
    "SecondaryTask",
    "TaskReference",
    "controller_options",
    "manipulability",
    "manipulability_gradient",
    "torque_cost_gradient",
]
