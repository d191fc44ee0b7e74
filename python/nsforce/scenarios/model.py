"""Scenarios: everything one closed-loop run needs, the paper's experiment, and TOML files.

A scenario holds the plant's robot, the controller's own model of it (default: the same), the
environment, the path, the gains, the secondary task, the rates and the variants. Building one
finds the initial pose (design section 4): the arm starts on the wall at the optimum of the
secondary cost.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path as FilePath
from typing import Any

import numpy as np

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float, vector_length
from nsforce.control import NULL_SPACE_LAWS, Controller, ControllerGains, SecondaryTask
from nsforce.decomposition import INVERSES
from nsforce.environment import Environment, Obstacle, Wall
from nsforce.path import Path
from nsforce.plant import Plant
from nsforce.robot import PlanarRobot

PAPER_SEED: tuple[float, ...] = (1.2, 0.9, -0.6, -0.9)
_GENERIC_SEED: tuple[float, ...] = (1.2, 0.9, -0.6, -0.9, 0.6, -0.6, 0.3)


class InitialPoseError(ValueError):
    """The initial pose could not be found (unreachable start, or no convergence)."""


class StiffContactWarning(UserWarning):
    """A contact is stiffer than the RK4 step can integrate accurately."""


@dataclass(frozen=True)
class InitialPoseSettings:
    """How the initial pose is found (design section 4).

    From ``seed`` alternate an IK correction onto the start point with steps ``q += gain phid(q)``
    until ``|phid| < tolerance`` (at most ``max_iterations``), then polish the IK. An explicit ``q``
    skips the search (it must then be finite; it is used as given).
    """

    seed: tuple[float, ...] | None = None
    gain: float = 0.02
    tolerance: float = 1e-7
    max_iterations: int = 20000
    q: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        if self.seed is not None:
            seed = as_array("initial.seed", self.seed, (vector_length("initial.seed", self.seed),))
            object.__setattr__(self, "seed", tuple(seed.tolist()))
        if self.q is not None:
            q = as_array("initial.q", self.q, (vector_length("initial.q", self.q),))
            object.__setattr__(self, "q", tuple(q.tolist()))
        object.__setattr__(
            self, "gain", as_float("initial.gain", self.gain, minimum=0.0, strict=True)
        )
        object.__setattr__(
            self,
            "tolerance",
            as_float("initial.tolerance", self.tolerance, minimum=0.0, strict=True),
        )
        if (
            isinstance(self.max_iterations, bool)
            or not isinstance(self.max_iterations, (int, np.integer))
            or self.max_iterations < 1
        ):
            raise ValueError(
                f"initial.max_iterations must be a positive integer, got {self.max_iterations!r}"
            )


@dataclass(frozen=True)
class Scenario:
    """Everything one closed-loop run needs.

    Parameters
    ----------
    robot : PlanarRobot
        The plant (the true robot).
    controller_robot : PlanarRobot or None
        The controller's model of the robot; ``None`` means the plant's (exact model).
    wall : Wall or None
    obstacles : tuple of Obstacle
    path : Path
    gains : ControllerGains
    secondary : SecondaryTask
        Weights ``w_tau``, ``w_man`` and step ``k_o``; its force is set to ``path.force``.
    inverse : {"dynamically_consistent", "moore_penrose"}
    null_space_law : {"velocity", "posture", "none"}
    control_rate : float
        Controller rate (Hz); its period must be a whole multiple of ``plant_dt``.
    plant_dt : float
        RK4 step (s).
    posture_stiffness, posture_damping : float
        Gains of the posture law (its target is the initial pose).
    singularity_warning, regularization_onset : float
        Near-singular warning and damped-inverse onset on sigma_min / sigma_max of J H^-1 J^T.
    initial : InitialPoseSettings
    max_joint_speed : float
        A run whose joint speed reaches it is ``diverged`` (rad/s).

    Building a scenario validates it, finds the initial pose (``initial_q``; raises
    :class:`InitialPoseError`) and warns with :class:`StiffContactWarning` when a contact is
    stiffer than the RK4 step can carry.
    """

    robot: PlanarRobot = field(default_factory=PlanarRobot.paper)
    controller_robot: PlanarRobot | None = None
    wall: Wall | None = field(default_factory=Wall)
    obstacles: tuple[Obstacle, ...] = (Obstacle(),)
    path: Path = field(default_factory=Path)
    gains: ControllerGains = field(default_factory=ControllerGains)
    secondary: SecondaryTask = field(default_factory=SecondaryTask)
    inverse: str = "dynamically_consistent"
    null_space_law: str = "velocity"
    control_rate: float = 1000.0
    plant_dt: float = 1e-4
    posture_stiffness: float = 20.0
    posture_damping: float = 2.0
    singularity_warning: float = 5e-2
    regularization_onset: float = 3e-2
    initial: InitialPoseSettings = field(default_factory=InitialPoseSettings)
    max_joint_speed: float = 200.0
    initial_q: FloatArray = field(init=False, repr=False, compare=False)
    initial_pose_iterations: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        _check_type("robot", self.robot, PlanarRobot)
        if self.controller_robot is not None:
            _check_type("controller_robot", self.controller_robot, PlanarRobot)
            if self.controller_robot.dof != self.robot.dof:
                raise ValueError(
                    f"controller_robot must have as many joints as robot ({self.robot.dof}), "
                    f"got {self.controller_robot.dof}"
                )
        if self.wall is not None:
            _check_type("wall", self.wall, Wall)
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        for index, obstacle in enumerate(self.obstacles):
            _check_type(f"obstacles[{index}]", obstacle, Obstacle)
        _check_type("path", self.path, Path)
        _check_type("gains", self.gains, ControllerGains)
        _check_type("secondary", self.secondary, SecondaryTask)
        _check_type("initial", self.initial, InitialPoseSettings)
        if self.inverse not in INVERSES:
            raise ValueError(f"inverse must be one of {INVERSES}, got {self.inverse!r}")
        if self.null_space_law not in NULL_SPACE_LAWS:
            raise ValueError(
                f"null_space_law must be one of {NULL_SPACE_LAWS}, got {self.null_space_law!r}"
            )
        object.__setattr__(
            self,
            "control_rate",
            as_float("rates.control_rate", self.control_rate, minimum=0.0, strict=True),
        )
        object.__setattr__(
            self, "plant_dt", as_float("rates.plant_dt", self.plant_dt, minimum=0.0, strict=True)
        )
        for name in ("posture_stiffness", "posture_damping"):
            object.__setattr__(
                self, name, as_float(f"controller.{name}", getattr(self, name), minimum=0.0)
            )
        object.__setattr__(
            self,
            "singularity_warning",
            as_float("controller.singularity_warning", self.singularity_warning, minimum=0.0),
        )
        object.__setattr__(
            self,
            "regularization_onset",
            as_float("controller.regularization_onset", self.regularization_onset, minimum=0.0),
        )
        if self.regularization_onset > self.singularity_warning:
            raise ValueError(
                "controller.regularization_onset must not exceed controller.singularity_warning "
                f"({self.singularity_warning}), got {self.regularization_onset}"
            )
        object.__setattr__(
            self,
            "max_joint_speed",
            as_float("max_joint_speed", self.max_joint_speed, minimum=0.0, strict=True),
        )
        # The torque cost uses the desired force (design section 2).
        if not np.array_equal(self.secondary.force, self.path.force):
            object.__setattr__(self, "secondary", replace(self.secondary, force=self.path.force))
        try:
            _core.control_decimation(self.control_period, self.plant_dt)
        except ValueError as error:
            raise ValueError(
                f"rates.control_rate: the control period 1/{self.control_rate} s must be a whole "
                f"multiple of rates.plant_dt = {self.plant_dt} s"
            ) from error
        if self.initial.q is not None and len(self.initial.q) != self.dof:
            raise ValueError(f"initial.q must have {self.dof} entries, got {len(self.initial.q)}")
        self._seed()  # validates initial.seed
        self._check_stiffness()
        q0, iterations = self._find_initial_pose()
        q0.setflags(write=False)
        object.__setattr__(self, "initial_q", q0)
        object.__setattr__(self, "initial_pose_iterations", iterations)

    # ---- derived quantities ----
    @property
    def dof(self) -> int:
        """Number of joints."""
        return self.robot.dof

    @property
    def control_period(self) -> float:
        """Controller period (s)."""
        return 1.0 / self.control_rate

    @property
    def control_decimation(self) -> int:
        """Plant steps per controller period."""
        return int(_core.control_decimation(self.control_period, self.plant_dt))

    @property
    def duration(self) -> float:
        """Simulated time (s)."""
        return self.path.duration

    @property
    def model(self) -> PlanarRobot:
        """The controller's model (``controller_robot`` or the plant's robot)."""
        return self.controller_robot if self.controller_robot is not None else self.robot

    @property
    def start_point(self) -> FloatArray:
        """Where the TCP starts: on the wall at the static penetration that gives ``F_d``."""
        y = self.path.y
        if self.wall is not None and self.wall.stiffness > 0.0:
            y = self.wall.y + max(0.0, float(self.path.force[1])) / self.wall.stiffness
        return np.array([self.path.x_start, y])

    def environment(self) -> Environment:
        """The scenario's environment."""
        return Environment(self.wall, self.obstacles)

    def controller(self, inverse: str | None = None) -> Controller:
        """A controller for this scenario (``inverse`` overrides the scenario's)."""
        return Controller(
            self.model,
            self.gains,
            self.secondary,
            inverse=self.inverse if inverse is None else inverse,
            null_space_law=self.null_space_law,  # type: ignore[arg-type]
            control_period=self.control_period,
            posture=self.initial_q if hasattr(self, "initial_q") else None,
            posture_stiffness=self.posture_stiffness,
            posture_damping=self.posture_damping,
            singularity_warning=self.singularity_warning,
            regularization_onset=self.regularization_onset,
        )

    def plant(self) -> Plant:
        """The scenario's plant."""
        return Plant(self.robot, self.environment(), self.plant_dt)

    def with_changes(self, **changes: Any) -> Scenario:
        """A copy with some fields replaced (the initial pose is found again)."""
        return replace(self, **changes)

    # ---- checks ----
    def _check_stiffness(self) -> None:
        """Warn when a contact's natural frequency is too high for the RK4 step.

        Uses the lowest effective mass of the TCP (wall) or of any joint point (bars) at a few
        poses; RK4 is stable up to ``omega dt = 2.78`` but loses accuracy well before: the
        warning fires at ``omega dt > 0.5`` or ``(b / m) dt > 0.5``.
        """
        robot = self.robot
        q = np.asarray(self.initial.q or self._seed(), dtype=float)
        inverse_mass = np.linalg.inv(robot.mass_matrix(q))
        limits = []
        if self.wall is not None:
            jac = robot.jacobian(q)
            mobility = float(jac[1] @ inverse_mass @ jac[1])
            limits.append(("wall", self.wall.stiffness, self.wall.damping, mobility))
        if self.obstacles:
            mobility = 0.0
            for link in range(robot.dof):
                jac = robot.point_jacobian(q, link, float(robot.lengths[link]))
                mobility = max(mobility, float(np.linalg.eigvalsh(jac @ inverse_mass @ jac.T)[-1]))
            for index, bar in enumerate(self.obstacles):
                limits.append((f"obstacles[{index}]", bar.stiffness, bar.damping, mobility))
        for name, stiffness, damping, mobility in limits:
            omega_dt = math.sqrt(stiffness * mobility) * self.plant_dt
            damping_dt = damping * mobility * self.plant_dt
            if omega_dt > 0.5 or damping_dt > 0.5:
                warnings.warn(
                    f"{name}: stiffness {stiffness} N/m and damping {damping} N s/m give "
                    f"omega*dt = {omega_dt:.3g} and (b/m)*dt = {damping_dt:.3g} at "
                    f"plant_dt = {self.plant_dt} s; RK4 needs both well below 1 (reduce "
                    "rates.plant_dt)",
                    StiffContactWarning,
                    stacklevel=4,
                )

    def _seed(self) -> tuple[float, ...]:
        if self.initial.seed is not None:
            if len(self.initial.seed) != self.dof:
                raise ValueError(
                    f"initial.seed must have {self.dof} entries, got {len(self.initial.seed)}"
                )
            return self.initial.seed
        return PAPER_SEED if self.dof == 4 else _GENERIC_SEED[: self.dof]

    def _find_initial_pose(self) -> tuple[FloatArray, int]:
        if self.initial.q is not None:
            if len(self.initial.q) != self.dof:
                raise ValueError(
                    f"initial.q must have {self.dof} entries, got {len(self.initial.q)}"
                )
            return np.array(self.initial.q, dtype=float), 0
        seed = np.array(self._seed(), dtype=float)
        # The pose optimises the dynamically consistent phid of the controller's model.
        finder = Controller(self.model, self.gains, self.secondary, control_period=1.0)
        q, converged, iterations, phid_norm, position_error, message = _core.initial_pose(
            finder._core,
            self.start_point,
            seed,
            self.initial.gain,
            self.initial.tolerance,
            int(self.initial.max_iterations),
        )
        if not converged:
            raise InitialPoseError(
                f"initial pose: {message} (start point {self.start_point.tolist()}, seed "
                f"{seed.tolist()}, {iterations} iterations, |phid| = {phid_norm:.3g} rad/s, "
                f"position error {position_error:.3g} m)"
            )
        return np.array(q), int(iterations)

    # ---- files ----
    def to_dict(self) -> dict[str, Any]:
        """The scenario as a plain dictionary (the TOML schema)."""
        data: dict[str, Any] = {"robot": _robot_dict(self.robot)}
        if self.controller_robot is not None:
            data["controller_robot"] = _robot_dict(self.controller_robot)
        if self.wall is not None:
            data["wall"] = {
                "y": self.wall.y,
                "stiffness": self.wall.stiffness,
                "damping": self.wall.damping,
                "friction": self.wall.friction,
                "v_eps": self.wall.v_eps,
            }
        if self.obstacles:
            data["obstacles"] = [
                {
                    "center": bar.center.tolist(),
                    "radius": bar.radius,
                    "stiffness": bar.stiffness,
                    "damping": bar.damping,
                }
                for bar in self.obstacles
            ]
        p = self.path
        data["path"] = {
            "x_start": p.x_start,
            "x_end": p.x_end,
            "y": p.y,
            "speed": p.speed,
            "ramp_time": p.ramp_time,
            "wait": p.wait,
            "hold": p.hold,
            "force": p.force.tolist(),
        }
        data["gains"] = {
            "kp": self.gains.kp.tolist(),
            "kv": self.gains.kv.tolist(),
            "kf": self.gains.kf.tolist(),
            "kn": self.gains.kn,
        }
        data["secondary"] = {
            "w_tau": self.secondary.w_tau,
            "w_man": self.secondary.w_man,
            "k_o": self.secondary.k_o,
        }
        data["controller"] = {
            "inverse": self.inverse,
            "null_space_law": self.null_space_law,
            "posture_stiffness": self.posture_stiffness,
            "posture_damping": self.posture_damping,
            "singularity_warning": self.singularity_warning,
            "regularization_onset": self.regularization_onset,
            "max_joint_speed": self.max_joint_speed,
        }
        data["rates"] = {"control_rate": self.control_rate, "plant_dt": self.plant_dt}
        initial: dict[str, Any] = {
            "gain": self.initial.gain,
            "tolerance": self.initial.tolerance,
            "max_iterations": int(self.initial.max_iterations),
        }
        if self.initial.seed is not None:
            initial["seed"] = list(self.initial.seed)
        if self.initial.q is not None:
            initial["q"] = list(self.initial.q)
        data["initial"] = initial
        return data

    def to_toml(self, path: str | FilePath) -> None:
        """Write the scenario as a TOML file (floats round-trip exactly)."""
        import tomli_w

        FilePath(path).write_text(tomli_w.dumps(self.to_dict()), encoding="utf-8")

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Scenario:
        """Build a scenario from the TOML schema; errors name the offending key."""
        from nsforce.scenarios.schema import scenario_from_dict

        return scenario_from_dict(data)


def _check_type(name: str, value: Any, expected: type) -> None:
    if not isinstance(value, expected):
        raise TypeError(f"{name} must be a {expected.__name__}, got {type(value).__name__}")


def _robot_dict(robot: PlanarRobot) -> dict[str, Any]:
    return {
        "lengths": robot.lengths.tolist(),
        "masses": robot.masses.tolist(),
        "com_distances": robot.com_distances.tolist(),
        "inertias": robot.inertias.tolist(),
        "gravity": robot.gravity.tolist(),
    }


__all__ = ["InitialPoseError", "InitialPoseSettings", "Scenario", "StiffContactWarning"]
