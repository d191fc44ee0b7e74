"""The real robot's effects (``docs/real_robot.md``): drive, friction, compensator, force sensor.

Each is a frozen dataclass whose defaults are the C++ structs' (one place per value); a scenario
holds any of them (absent: that effect is off) and ``control_delay``. A per-joint value is a
scalar (every joint) or one value per joint; the C++ ``validate`` checks them under the table's
name (``drive.stiffness[1]``).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from nsforce import _core
from nsforce.scenarios.warnings import StiffContactWarning

JointValue = float | tuple[float, ...]
"""A per-joint parameter: one value for every joint, or one per joint."""

TRANSMISSIONS: tuple[str, ...] = tuple(_core.Transmission.__members__)
MEASURES: tuple[str, ...] = tuple(_core.EncoderSide.__members__)

# The defaults, read once from the extension (the C++ structs: docs/real_robot.md#defaults).
_DRIVE = _core.DriveParameters(1)
_FRICTION = _core.FrictionParameters(1)
_COMPENSATOR = _core.FrictionCompensator(1)
_SENSOR = _core.ForceSensorSettings()
_FILTER = _core.LowPassFilterSettings()


class StiffDriveWarning(StiffContactWarning):
    """A drive's belts are stiffer than the RK4 step can integrate accurately."""


def _joint_value(name: str, value: Any) -> JointValue:
    """A scalar or a tuple of floats (``TypeError`` naming ``name`` otherwise)."""
    if isinstance(value, bool | str):
        raise TypeError(f"{name} must be a number or one number per joint, got {value!r}")
    if np.ndim(value) == 0:
        try:
            return float(value)
        except (TypeError, ValueError) as error:
            raise TypeError(f"{name} must be a number, got {value!r}") from error
    array = np.asarray(value)
    if array.ndim != 1 or not np.issubdtype(array.dtype, np.number):
        raise TypeError(f"{name} must be a number or one number per joint, got {value!r}")
    return tuple(float(v) for v in array)


def _per_joint(name: str, value: JointValue, joints: int) -> np.ndarray:
    """``value`` as ``(joints,)`` (``ValueError`` naming ``name`` for another length)."""
    if isinstance(value, float):
        return np.full(joints, value)
    if len(value) != joints:
        raise ValueError(f"{name} must have {joints} entries (one per joint), got {len(value)}")
    return np.array(value, dtype=float)


class _JointTable:
    """Shared by the per-joint tables: the coercion of every field, the C++ struct."""

    _table: str = ""
    _core_type: Any = None
    _fields: tuple[str, ...] = ()

    def _coerce(self) -> None:
        """Each field as a float or a tuple, then the C++ check.

        The check runs for as many joints as the longest per-joint field, so that a refused value
        is named where it is given (the scenario checks the joint count).
        """
        for name in self._fields:
            object.__setattr__(
                self, name, _joint_value(f"{self._table}.{name}", getattr(self, name))
            )
        lengths = {len(v) for n in self._fields if isinstance(v := getattr(self, n), tuple)}
        self.core(max(lengths, default=1))

    def core(self, joints: int) -> Any:
        """The C++ struct for an arm of ``joints`` joints, validated under the table's name."""
        out = self._core_type(joints)
        for name in self._fields:
            setattr(out, name, _per_joint(f"{self._table}.{name}", getattr(self, name), joints))
        self._set_extra(out)
        try:
            out.validate(joints, self._table)
        except ValueError as error:
            raise ValueError(str(error)) from None
        return out

    def _set_extra(self, out: Any) -> None:
        """Set fields other than the per-joint vectors (the drive's enums)."""

    def to_dict(self) -> dict[str, Any]:
        """The table of the TOML schema (``math.inf`` where a value is infinite)."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}  # type: ignore[call-overload]


@dataclass(frozen=True)
class Drive(_JointTable):
    """The drives: gear, motor, belt and torque limit of every joint (``docs/real_robot.md``).

    Parameters
    ----------
    gear_ratio : float or tuple of float
        ``r`` = motor angle / link angle (dimensionless).
    motor_inertia : float or tuple of float
        ``B``, rotor and pulley, motor side (kg m^2).
    stiffness : float or tuple of float
        ``k``, belt, link side (N m/rad); ``math.inf`` on every joint is a rigid drive (the
        reflected inertia ``H + T^T r^2 B T`` and friction, no belt).
    damping : float or tuple of float
        ``d``, belt, link side (N m s/rad).
    torque_limit : float or tuple of float
        ``|tau_m|`` limit, motor side (N m); ``math.inf``: none.
    transmission : {"absolute", "joint"}
        ``"absolute"``: base-mounted motors, motor i sets ``q_1 + ... + q_i`` (the paper's arm);
        ``"joint"``: each motor drives its own joint.
    measure : {"motor", "link"}
        Which encoders the controller reads.
    """

    gear_ratio: JointValue = float(_DRIVE.gear_ratio[0])
    motor_inertia: JointValue = float(_DRIVE.motor_inertia[0])
    stiffness: JointValue = float(_DRIVE.stiffness[0])
    damping: JointValue = float(_DRIVE.damping[0])
    torque_limit: JointValue = float(_DRIVE.torque_limit[0])
    transmission: str = _DRIVE.transmission.name
    measure: str = _DRIVE.measure.name

    _table = "drive"
    _core_type = _core.DriveParameters
    _fields = ("gear_ratio", "motor_inertia", "stiffness", "damping", "torque_limit")

    def __post_init__(self) -> None:
        for name, allowed in (("transmission", TRANSMISSIONS), ("measure", MEASURES)):
            value = getattr(self, name)
            if value not in allowed:
                raise ValueError(
                    f"drive.{name} must be one of {', '.join(map(repr, allowed))}, got {value!r}"
                )
        self._coerce()

    def _set_extra(self, out: Any) -> None:
        out.transmission = _core.Transmission.__members__[self.transmission]
        out.measure = _core.EncoderSide.__members__[self.measure]

    def reflected_inertia(self, joints: int) -> np.ndarray:
        """``T^T diag(r^2 B) T`` (kg m^2), shape (joints, joints): the motors seen by the links."""
        reflected = _per_joint("drive.gear_ratio", self.gear_ratio, joints) ** 2 * _per_joint(
            "drive.motor_inertia", self.motor_inertia, joints
        )
        t = (
            np.tril(np.ones((joints, joints)))
            if self.transmission == "absolute"
            else np.eye(joints)
        )
        return t.T @ np.diag(reflected) @ t

    @property
    def rigid(self) -> bool:
        """Whether the belts are rigid (infinite stiffness)."""
        values = self.stiffness if isinstance(self.stiffness, tuple) else (self.stiffness,)
        return all(math.isinf(v) for v in values)


@dataclass(frozen=True)
class Friction(_JointTable):
    """Gear friction on the motor side, ``f(w)`` (``docs/real_robot.md#friction``).

    ``f(w) = (coulomb + stribeck exp(-(w / stribeck_velocity)^2)) tanh(w / smoothing_velocity)
    + viscous w`` (N m) at the motor velocity ``w`` (rad/s).
    """

    coulomb: JointValue = float(_FRICTION.coulomb[0])
    viscous: JointValue = float(_FRICTION.viscous[0])
    stribeck: JointValue = float(_FRICTION.stribeck[0])
    stribeck_velocity: JointValue = float(_FRICTION.stribeck_velocity[0])
    smoothing_velocity: JointValue = float(_FRICTION.smoothing_velocity[0])

    _table = "friction"
    _core_type = _core.FrictionParameters
    _fields = ("coulomb", "viscous", "stribeck", "stribeck_velocity", "smoothing_velocity")

    def __post_init__(self) -> None:
        self._coerce()


@dataclass(frozen=True)
class FrictionCompensator(_JointTable):
    """The controller's friction feedforward, ``coulomb tanh(w / smoothing_velocity) + viscous w``.

    Its own parameters (N m, N m s/rad, rad/s; motor side), possibly wrong; added to the
    commanded motor torque at the measured motor velocity (``docs/real_robot.md#friction``).
    """

    coulomb: JointValue = float(_COMPENSATOR.coulomb[0])
    viscous: JointValue = float(_COMPENSATOR.viscous[0])
    smoothing_velocity: JointValue = float(_COMPENSATOR.smoothing_velocity[0])

    _table = "compensator"
    _core_type = _core.FrictionCompensator
    _fields = ("coulomb", "viscous", "smoothing_velocity")

    def __post_init__(self) -> None:
        self._coerce()

    @classmethod
    def exact(cls, friction: Friction) -> FrictionCompensator:
        """The compensator that knows ``friction`` (its Coulomb, viscous and smoothing terms)."""
        return cls(friction.coulomb, friction.viscous, friction.smoothing_velocity)


@dataclass(frozen=True)
class ForceSensor:
    """Both force sensors (TCP and bar) and the controller's low-pass filter of their readings.

    Parameters
    ----------
    noise_std : float
        White Gaussian noise per axis (N).
    resolution : float
        Quantisation step (N); 0: none.
    cutoff_hz : float
        The filter's -3 dB frequency (Hz), below half the control rate.
    order : {1, 2}
        Butterworth order.
    seed : int
        The noise's seed (the same seed gives the same noise; the bar's sensor draws its own).
    """

    noise_std: float = _SENSOR.noise_std
    resolution: float = _SENSOR.resolution
    cutoff_hz: float = _FILTER.cutoff_hz
    order: int = _FILTER.order
    seed: int = _SENSOR.seed

    def __post_init__(self) -> None:
        for name in ("noise_std", "resolution", "cutoff_hz"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TypeError(f"sensor.{name} must be a number, got {value!r}")
            object.__setattr__(self, name, float(value))
        for name in ("order", "seed"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | np.integer):
                raise TypeError(f"sensor.{name} must be an integer, got {value!r}")
        if self.seed < 0:
            raise ValueError(f"sensor.seed must be a non-negative integer, got {self.seed}")
        sensor = _core.ForceSensorSettings()
        sensor.noise_std, sensor.resolution = self.noise_std, self.resolution
        try:
            sensor.validate("sensor")  # the filter's cutoff and order: with the control rate
        except ValueError as error:
            raise ValueError(str(error)) from None

    def core(self, control_rate: float) -> tuple[Any, Any]:
        """The C++ sensor and filter settings, validated as ``sensor``."""
        sensor = _core.ForceSensorSettings()
        sensor.noise_std = self.noise_std
        sensor.resolution = self.resolution
        sensor.seed = int(self.seed)
        low_pass = _core.LowPassFilterSettings()
        low_pass.cutoff_hz = self.cutoff_hz
        low_pass.order = int(self.order)
        try:
            sensor.validate("sensor")
            low_pass.validate(control_rate, "sensor")
        except ValueError as error:
            raise ValueError(str(error)) from None
        return sensor, low_pass

    def to_dict(self) -> dict[str, Any]:
        """The ``[sensor]`` table of the TOML schema."""
        return asdict(self)


@dataclass(frozen=True)
class RealRobot:
    """The effects of a scenario, each ``None`` (off) or its table, and the delay.

    ``effects(joints, control_rate)`` is the validated C++ ``RealRobotEffects``.
    """

    drive: Drive | None = None
    friction: Friction | None = None
    compensator: FrictionCompensator | None = None
    sensor: ForceSensor | None = None
    control_delay: int = 0

    @property
    def any(self) -> bool:
        """Whether any effect is on (else the run is the ideal loop's)."""
        parts = (self.drive, self.friction, self.compensator, self.sensor)
        return any(p is not None for p in parts) or self.control_delay != 0

    def summary(self) -> str:
        """The effects that are on, in a few words (the scenario's repr)."""
        parts = [
            name for name in ("drive", "friction", "compensator", "sensor") if getattr(self, name)
        ]
        if self.drive is not None and self.drive.rigid:
            parts[0] = "rigid drive"
        if self.control_delay:
            parts.append(f"delay {self.control_delay}")
        return ", ".join(parts)

    def effects(self, joints: int, control_rate: float) -> Any:
        """The C++ effects, validated (``ValueError`` naming the key)."""
        out = _core.RealRobotEffects()
        for name in ("friction", "compensator"):
            if getattr(self, name) is not None and self.drive is None:
                raise ValueError(
                    f"[{name}] acts on the motors: it needs a [drive] table (a rigid one: "
                    "drive.stiffness = inf)"
                )
        if self.drive is not None:
            out.drive = self.drive.core(joints)
        if self.friction is not None:
            out.friction = self.friction.core(joints)
        if self.compensator is not None:
            out.compensator = self.compensator.core(joints)
        if self.sensor is not None:
            out.sensor, out.filter = self.sensor.core(control_rate)
        out.control_delay = self.control_delay
        try:
            out.validate(joints, 1.0 / control_rate)
        except ValueError as error:
            raise ValueError(str(error)) from None
        return out


def check_control_delay(value: Any) -> int:
    """``rates.control_delay`` as an int: whole control periods from 0 to ``MAX_CONTROL_DELAY``."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"rates.control_delay must be a whole number of periods, got {value!r}")
    if not float(value).is_integer() or not 0 <= value <= _core.MAX_CONTROL_DELAY:
        raise ValueError(
            "rates.control_delay must be a whole number of control periods from 0 to "
            f"{_core.MAX_CONTROL_DELAY}, got {value!r}"
        )
    return int(value)


def drive_step_check(drive: Drive, robot: Any, plant_dt: float, stacklevel: int = 4) -> None:
    """Check the plant of a drive: no rotor inertia of its own, a step that suits the belts.

    Raises ``ValueError`` for a plant robot with a rotor inertia (the drive models the motors);
    warns (:class:`StiffDriveWarning`) when a belt's mode is too fast for the RK4 step.

    The motor on its belt is a spring-mass of frequency ``sqrt(k / (r^2 B))`` (the link side is
    heavier); RK4 loses accuracy well before its limit ``omega dt = 2.78``, so the warning fires at
    ``omega dt > 0.5`` or ``(d / (r^2 B)) dt > 0.5``.
    """
    if np.any(robot.rotor_inertia):
        raise ValueError(
            "robot.rotor_inertia: the plant's robot has one, but the drive models the motors "
            "itself (give the plant the links alone; the controller's model gets the drive's)"
        )
    joints = robot.dof
    if drive.rigid:
        return
    reflected = _per_joint("drive.gear_ratio", drive.gear_ratio, joints) ** 2 * _per_joint(
        "drive.motor_inertia", drive.motor_inertia, joints
    )
    stiffness = _per_joint("drive.stiffness", drive.stiffness, joints)
    damping = _per_joint("drive.damping", drive.damping, joints)
    omega_dt = float(np.max(np.sqrt(stiffness / reflected))) * plant_dt
    damping_dt = float(np.max(damping / reflected)) * plant_dt
    if omega_dt > 0.5 or damping_dt > 0.5:
        largest = 0.5 / max(omega_dt, damping_dt) * plant_dt
        warnings.warn(
            f"drive: belt stiffness up to {float(np.max(stiffness)):.4g} N m/rad on "
            f"{float(np.min(reflected)):.4g} kg m^2 of reflected motor inertia gives omega*dt = "
            f"{omega_dt:.3g} and (d/(r^2 B))*dt = {damping_dt:.3g} at plant_dt = {plant_dt} s; "
            f"RK4 needs both well below 1 (a plant_dt of {largest:.3g} s or less)",
            StiffDriveWarning,
            stacklevel=stacklevel,
        )


__all__ = [
    "MEASURES",
    "TRANSMISSIONS",
    "Drive",
    "ForceSensor",
    "Friction",
    "FrictionCompensator",
    "RealRobot",
    "StiffDriveWarning",
    "check_control_delay",
    "drive_step_check",
]
