"""The paper's controller from Python (``Controller``), its options and its command.

The gains and the secondary task (``nsforce.gains``) and the reference (``nsforce.reference``) are
re-exported here.
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, as_int
from nsforce.decomposition import INVERSES, check_inverse
from nsforce.gains import ControllerGains, SecondaryTask, is_scalar
from nsforce.reference import TaskReference, check_rotation
from nsforce.robot import PlanarRobot
from nsforce.spatial_robot import SpatialRobot
from nsforce.status import Status
from nsforce.tasks import TASK_DIMS, TASKS, TaskName, task_dimension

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
_OPTIONS = _core.ControllerOptions(4)  # the defaults do not depend on the number of joints
_LIMITS = _core.InputLimits()


class ControlCommand:
    """What one controller step produced.

    Attributes
    ----------
    torque : ndarray, shape (n,)
        Joint torque (N m).
    status : Status
        What happened (``Status.OK`` when nothing is to report).
    task_acceleration : ndarray, shape (m,)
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
        """``xdd_c`` of eq. (16) (m/s^2; rad/s^2), shape (m,)."""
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
    if is_scalar(value):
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


_TASK_CONTROLLERS = {
    (False, 3): _core.PlanarPoseController,
    (True, 3): _core.SpatialPositionController,
    (True, 6): _core.SpatialPoseController,
}


class Controller:
    """The paper's force / impedance controller (eq. 11, 16, 17; ``docs/method.md#equations``).

    Every value is checked once, by the C++ controller's constructor (``ValueError`` naming
    ``gains.<field>``, ``secondary.<field>`` or the option, e.g. ``torque_limit[2]``); the
    defaults are the C++ ``ControllerOptions``' (``docs/method.md#defaults``).

    Parameters
    ----------
    robot : PlanarRobot or SpatialRobot
        The controller's model of the robot.
    gains : ControllerGains, optional
        m x m gains of the task (default: the task's C++ defaults).
    secondary : SecondaryTask, optional
        Its force has m entries (default: the task's C++ defaults).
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
    task : {"position", "pose"}, optional
        The task (``docs/spatial.md#tasks``): ``None`` is ``"position"`` for a planar arm (x, y; m
        = 2) and ``"pose"`` for a spatial one (position and orientation; m = 6). The planar pose
        task is (x, y, phi) (m = 3), the spatial position task the TCP origin (m = 3).
    characteristic_length : float, optional
        The unit (m) of a pose task's angular rows in the conditioning, the regularisation and the
        manipulability (default 0.1 m; ``docs/spatial.md#mixed-units``). Not used by position
        tasks.

    Notes
    -----
    ``singularity_warning`` and ``regularization_onset`` default to the task's thresholds: those
    of ``docs/method.md#defaults`` (0.05, 0.03), and for the pose tasks (planar and spatial) 0.005
    and 0.003, measured on the Panda and the paper's arm (``docs/spatial.md#mixed-units``).
    """

    def __init__(
        self,
        robot: PlanarRobot | SpatialRobot,
        gains: ControllerGains | None = None,
        secondary: SecondaryTask | None = None,
        inverse: str = _OPTIONS.inverse.name,
        null_space_law: NullSpaceLawName = _OPTIONS.null_space_law.name,  # type: ignore[assignment]
        control_period: float = _OPTIONS.control_period,
        *,
        posture: ArrayLike | None = None,
        posture_stiffness: float = _OPTIONS.posture_stiffness,
        posture_damping: float = _OPTIONS.posture_damping,
        singularity_warning: float | None = None,
        regularization_onset: float | None = None,
        safe_mode: SafeModeName = _OPTIONS.safe_mode.name,  # type: ignore[assignment]
        safe_damping: float = _OPTIONS.safe_damping,
        hold_cycles: int = _OPTIONS.hold_cycles,
        input_limits: dict[str, float] | None = None,
        torque_limit: ArrayLike | None = None,
        torque_rate_limit: ArrayLike | None = None,
        task: TaskName | None = None,
        characteristic_length: float | None = None,
    ) -> None:
        task_name, m = task_dimension(robot, task)
        gains = ControllerGains(dim=m) if gains is None else gains
        secondary = SecondaryTask(dim=m) if secondary is None else secondary
        if not isinstance(gains, ControllerGains):
            raise TypeError(f"gains must be a ControllerGains, got {type(gains).__name__}")
        if not isinstance(secondary, SecondaryTask):
            raise TypeError(f"secondary must be a SecondaryTask, got {type(secondary).__name__}")
        for name, value in (("gains", gains), ("secondary", secondary)):
            if value.dim != m:
                raise ValueError(
                    f"{name} are for a task of {value.dim} dimensions, the {task_name} task has "
                    f"{m}: build them with dim={m}"
                )
        pose_thresholds = task_name == "pose"
        if singularity_warning is None:
            singularity_warning = (
                _core.POSE_SINGULARITY_WARNING if pose_thresholds else _OPTIONS.singularity_warning
            )
        if regularization_onset is None:
            regularization_onset = (
                _core.POSE_REGULARIZATION_ONSET
                if pose_thresholds
                else _OPTIONS.regularization_onset
            )
        length = (
            _core.DEFAULT_CHARACTERISTIC_LENGTH
            if characteristic_length is None
            else as_float("characteristic_length", characteristic_length)
        )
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
        self.task = task_name
        self.task_dim = m
        self.characteristic_length = length
        self._n = n
        if m == 2:
            self._core = _core.Controller(robot._core, gains._core, secondary._core, options)
        else:
            controller_type = _TASK_CONTROLLERS[(isinstance(robot, SpatialRobot), m)]
            self._core = controller_type(robot._core, gains._core, secondary._core, options, length)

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
            Of the controller's task (``reference.dim == task_dim``).
        measured_force : array_like, shape (m,)
            ``F_E``, the force (wrench) the TCP exerts on the environment (N; N m).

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
        if reference._dim != self.task_dim:
            raise ValueError(
                f"reference is for a task of {reference._dim} dimensions, the controller's "
                f"{self.task} task has {self.task_dim}"
            )
        return ControlCommand(self._core.step(q, dq, reference._core, measured_force))

    def set_gains(self, gains: ControllerGains) -> Status:
        """Replace the gains; invalid gains are refused (old ones kept) with INVALID_INPUT."""
        if not isinstance(gains, ControllerGains):
            raise TypeError(f"gains must be a ControllerGains, got {type(gains).__name__}")
        if gains.dim != self.task_dim:
            raise ValueError(
                f"gains are for a task of {gains.dim} dimensions, the controller's has "
                f"{self.task_dim}"
            )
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

    def _planar_position_only(self, name: str) -> None:
        if self.task_dim != 2:
            raise ValueError(
                f"{name} is available for the planar position task; for the {self.task} task read "
                "ControlCommand.null_space_velocity / null_space_acceleration of a step"
            )

    def desired_null_space_velocity(self, q: ArrayLike) -> FloatArray:
        """``phid(q) = k_o Nbar H^-1 psi(q)`` (rad/s), shape (n,) (planar position task)."""
        self._planar_position_only("desired_null_space_velocity")
        return self._core.desired_null_space_velocity(as_array("q", q, (self._n,)))

    def desired_null_space_acceleration(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """``phidd = (d phid / dq) dq`` (rad/s^2), shape (n,), exact (planar position task)."""
        self._planar_position_only("desired_null_space_acceleration")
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
    "TASKS",
    "TASK_DIMS",
    "ControlCommand",
    "Controller",
    "ControllerGains",
    "SecondaryTask",
    "TaskReference",
    "check_rotation",
    "controller_options",
    "manipulability",
    "manipulability_gradient",
    "task_dimension",
    "torque_cost_gradient",
]
