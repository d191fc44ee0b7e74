"""The scenario (``nsforce.Scenario``): everything one closed-loop run needs, and its files.

A scenario holds the plant's robot, the controller's own model of it (default: the same), the
environment, the path, the gains, the secondary task, the rates and the variants. Building one
validates every value (in C++, once), finds the initial pose (the arm starts on the wall at the
optimum of the secondary cost; ``docs/method.md#defaults``) and keeps the C++ objects of the run
(:meth:`Scenario._core_job`), so that a simulation never builds or checks them again.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path as FilePath
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._tables import html_table, summary_repr
from nsforce._validation import FloatArray, as_float, validated
from nsforce.control import Controller, ControllerGains, SecondaryTask, controller_options
from nsforce.environment import Environment, Obstacle, Wall
from nsforce.force_loop_stability import warn_if_unstable
from nsforce.initial_pose import InitialPoseError, InitialPoseSettings, find_initial_pose
from nsforce.path import PathLike, SampledTrajectory, TaskPath, Waypoints
from nsforce.plant import Plant
from nsforce.real_robot import (
    Drive,
    ForceSensor,
    Friction,
    FrictionCompensator,
    RealRobot,
    check_control_delay,
    drive_step_check,
)
from nsforce.robot import PlanarRobot
from nsforce.scenarios.schema import path_table, read_toml, robot_table, scenario_arguments
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.scenarios.spatial_schema import spatial_scenario_from_dict
from nsforce.scenarios.warnings import StiffContactWarning

PAPER_SEED: tuple[float, ...] = (1.2, 0.9, -0.6, -0.9)
_GENERIC_SEED: tuple[float, ...] = (1.2, 0.9, -0.6, -0.9, 0.6, -0.6, 0.3)

# The defaults, read once from the extension (one place per value: the C++ structs).
_SETTINGS = _core.SimulationSettings()
_OPTIONS = _core.ControllerOptions(4)  # the defaults do not depend on the number of joints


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
    path : TaskPath, Waypoints or SampledTrajectory
        The reference: the line along the wall, a polyline, or sampled arrays.
    gains : ControllerGains
    secondary : SecondaryTask
        Weights ``w_tau``, ``w_man`` and step ``k_o``; its force is set to the path's desired
        force at t = 0.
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
    drive, friction, compensator, sensor : Drive, Friction, FrictionCompensator, ForceSensor
        The real robot's effects (``docs/real_robot.md``); ``None``: that effect is off.
    control_delay : int
        Whole control periods between a measurement and its torque (0: none).

    Building a scenario validates it (every value in C++: ``ValueError`` naming the field and the
    value), finds the initial pose (``initial_q``; raises :class:`InitialPoseError`), builds the
    C++ controller, plant, path and settings of the run once (:meth:`_core_job`) and warns with
    :class:`StiffContactWarning` when a contact is stiffer than the RK4 step can carry. The
    defaults are the C++ structs' (``docs/method.md#defaults``).
    """

    robot: PlanarRobot = field(default_factory=PlanarRobot.paper)
    controller_robot: PlanarRobot | None = None
    wall: Wall | None = field(default_factory=Wall)
    obstacles: tuple[Obstacle, ...] = (Obstacle(),)
    path: PathLike = field(default_factory=TaskPath)
    gains: ControllerGains = field(default_factory=ControllerGains)
    secondary: SecondaryTask = field(default_factory=SecondaryTask)
    inverse: str = _OPTIONS.inverse.name
    null_space_law: str = _OPTIONS.null_space_law.name
    control_rate: float = 1.0 / _SETTINGS.control_period
    plant_dt: float = _core.DEFAULT_PLANT_STEP
    posture_stiffness: float = _OPTIONS.posture_stiffness
    posture_damping: float = _OPTIONS.posture_damping
    singularity_warning: float = _OPTIONS.singularity_warning
    regularization_onset: float = _OPTIONS.regularization_onset
    initial: InitialPoseSettings = field(default_factory=InitialPoseSettings)
    max_joint_speed: float = _SETTINGS.max_joint_speed
    drive: Drive | None = None
    friction: Friction | None = None
    compensator: FrictionCompensator | None = None
    sensor: ForceSensor | None = None
    control_delay: int = 0
    initial_q: FloatArray = field(init=False, repr=False, compare=False)
    initial_pose_iterations: int = field(init=False, repr=False, compare=False)
    _job: tuple[Any, ...] = field(init=False, repr=False, compare=False)
    _plant: Plant = field(init=False, repr=False, compare=False)
    _effects: Any = field(init=False, repr=False, compare=False)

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
        _check_type("path", self.path, (TaskPath, Waypoints, SampledTrajectory))
        _check_type("gains", self.gains, ControllerGains)
        _check_type("secondary", self.secondary, SecondaryTask)
        _check_type("initial", self.initial, InitialPoseSettings)
        for name in (
            "control_rate",
            "plant_dt",
            "posture_stiffness",
            "posture_damping",
            "singularity_warning",
            "regularization_onset",
            "max_joint_speed",
        ):
            object.__setattr__(self, name, as_float(name, getattr(self, name)))
        # The torque cost uses the desired force (docs/method.md#equations, eq. 25).
        force = self.desired_force
        if not np.array_equal(self.secondary.force, force):
            object.__setattr__(self, "secondary", replace(self.secondary, force=force))
        # Every value is checked here, in C++, before the (longer) initial-pose search.
        options = self._options(posture=None)
        options.validate("controller")
        settings = validated(
            _core.SimulationSettings,
            "settings",
            {
                "duration": self.path.duration,
                "control_period": self.control_period,
                "max_joint_speed": self.max_joint_speed,
            },
        )
        plant = Plant(self.robot, self.environment(), self.plant_dt)
        try:
            _core.control_decimation(self.control_period, self.plant_dt)
        except ValueError as error:
            raise ValueError(
                f"rates.control_rate: the control period 1/{self.control_rate} s must be a whole "
                f"multiple of rates.plant_dt = {self.plant_dt} s ({error})"
            ) from error
        if self.initial.q is not None and len(self.initial.q) != self.dof:
            raise ValueError(f"initial.q must have {self.dof} entries, got {len(self.initial.q)}")
        for name, kind in (("drive", Drive), ("friction", Friction), ("sensor", ForceSensor)):
            if getattr(self, name) is not None:
                _check_type(name, getattr(self, name), kind)
        if self.compensator is not None:
            _check_type("compensator", self.compensator, FrictionCompensator)
        object.__setattr__(self, "control_delay", check_control_delay(self.control_delay))
        real = self.real_robot
        effects = real.effects(self.dof, self.control_rate) if real.any else None
        if self.drive is not None:
            drive_step_check(self.drive, self.robot, self.plant_dt)
        self._seed()  # checks the length of initial.seed
        self._check_reach()
        self._check_stiffness()
        q0, iterations = self._find_initial_pose()
        q0.setflags(write=False)
        object.__setattr__(self, "initial_q", q0)
        object.__setattr__(self, "initial_pose_iterations", iterations)
        options.posture = q0
        controller = _core.Controller(
            self.model._core, self.gains._core, self.secondary._core, options
        )
        dq0 = np.zeros(self.dof)
        dq0.setflags(write=False)
        object.__setattr__(self, "_plant", plant)
        object.__setattr__(self, "_effects", effects)
        if effects is not None and self.wall is not None:
            warn_if_unstable(self)  # docs/real_robot.md#the-force-loops-stability-check
        object.__setattr__(
            self, "_job", (controller, plant._core, self.path._core, q0, dq0, settings)
        )

    # ---- derived quantities ----
    @property
    def dof(self) -> int:
        """Number of joints."""
        return self.robot.dof

    @property
    def real_robot(self) -> RealRobot:
        """The real robot's effects of this scenario (``.any``: whether one is on)."""
        return RealRobot(
            self.drive, self.friction, self.compensator, self.sensor, self.control_delay
        )

    @property
    def control_period(self) -> float:
        """Controller period (s)."""
        return 1.0 / self.control_rate if self.control_rate != 0.0 else math.inf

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
        """The controller's model: ``controller_robot``, else the plant's robot.

        With a drive and no ``controller_robot``, the plant's robot with the drive's reflected
        motor inertia (``docs/real_robot.md#the-controllers-model``).
        """
        if self.controller_robot is not None:
            return self.controller_robot
        if self.drive is not None:
            return self.robot.with_rotor_inertia(self.drive.reflected_inertia(self.dof))
        return self.robot

    @property
    def desired_force(self) -> FloatArray:
        """The path's desired force ``F_d`` at t = 0 (N).

        Its constant ``force``, or the sampled forces' value at the start.
        """
        if isinstance(self.path, SampledTrajectory) and self.path.forces is not None:
            force = self.path.desired_force(0.0)
            force.setflags(write=False)
            return force
        return self.path.force  # type: ignore[no-any-return]

    @property
    def start_point(self) -> FloatArray:
        """Where the TCP starts: the path's position at t = 0.

        With a wall, on the wall at the static penetration that gives ``F_d``.
        """
        x, y = (float(v) for v in self.path.reference(0.0)[0])
        if self.wall is not None and self.wall.stiffness > 0.0:
            y = self.wall.y + max(0.0, float(self.desired_force[1])) / self.wall.stiffness
        return np.array([x, y])

    def environment(self) -> Environment:
        """The scenario's environment."""
        return Environment(self.wall, self.obstacles)

    def _options(self, posture: ArrayLike | None, inverse: str | None = None) -> Any:
        """The C++ controller options of this scenario (not yet validated)."""
        return controller_options(
            self.dof,
            self.inverse if inverse is None else inverse,
            self.null_space_law,  # type: ignore[arg-type]
            self.control_period,
            posture=posture,
            posture_stiffness=self.posture_stiffness,
            posture_damping=self.posture_damping,
            singularity_warning=self.singularity_warning,
            regularization_onset=self.regularization_onset,
        )

    def controller(self, inverse: str | None = None) -> Controller:
        """A new controller for this scenario (``inverse`` overrides the scenario's)."""
        return Controller(
            self.model,
            self.gains,
            self.secondary,
            inverse=self.inverse if inverse is None else inverse,
            null_space_law=self.null_space_law,  # type: ignore[arg-type]
            control_period=self.control_period,
            posture=self.initial_q,
            posture_stiffness=self.posture_stiffness,
            posture_damping=self.posture_damping,
            singularity_warning=self.singularity_warning,
            regularization_onset=self.regularization_onset,
        )

    def plant(self) -> Plant:
        """The scenario's plant (built once; a plant keeps no state between steps)."""
        return self._plant

    def _core_job(self) -> tuple[Any, Any, Any, FloatArray, FloatArray, Any]:
        """The run as C++ objects: ``(controller, plant, path, q0, dq0, settings)``.

        Built and validated once, when the scenario is; ``_core.simulate(*job)`` and
        ``BatchJobs.add(*job)`` run on copies of the controller and the plant, so the same tuple
        serves every run of the scenario.
        """
        return self._job  # type: ignore[return-value]

    # ---- display ----
    def __repr__(self) -> str:
        """A one-line summary: joints, wall, bars, path, inverse, null-space law and rates."""
        return summary_repr(type(self).__name__, self._summary())

    def _repr_html_(self) -> str:
        """A small HTML table for notebooks (the summary of :meth:`__repr__`)."""
        return html_table("nsforce.Scenario", self._summary())

    def _summary(self) -> list[tuple[str, str]]:
        wall = self.wall
        bars = ", ".join(
            f"({bar.center[0]:.4g}, {bar.center[1]:.4g}) m r {bar.radius:.4g} m"
            for bar in self.obstacles
        )
        return [
            ("dof", str(self.dof)),
            ("wall", "none" if wall is None else f"y {wall.y:.4g} m, {wall.stiffness:.4g} N/m"),
            ("bars", f"{len(self.obstacles)}" + (f" [{bars}]" if bars else "")),
            ("path", self._path_summary()),
            ("inverse", repr(self.inverse)),
            ("null_space_law", repr(self.null_space_law)),
            ("kn", f"{self.gains.kn:.4g}"),
            ("control_rate", f"{self.control_rate:.4g} Hz"),
            *([("real robot", self.real_robot.summary())] if self.real_robot.any else []),
        ]

    def _path_summary(self) -> str:
        p = self.path
        force = f"F_d {self.desired_force[1]:.4g} N, {self.duration:.4g} s"
        if isinstance(p, TaskPath):
            return f"x {p.x_start:.4g} -> {p.x_end:.4g} m at {p.speed:.4g} m/s, {force}"
        if isinstance(p, Waypoints):
            return f"{len(p.points)} waypoints at {p.speed:.4g} m/s, {force}"
        varying = ", varying" if p.forces is not None else ""
        return f"{len(p.times)} samples ({p.interpolation}), {force}{varying}"

    def with_changes(self, **changes: Any) -> Scenario:
        """A copy with some fields replaced (validated and its initial pose found again)."""
        return replace(self, **changes)

    # ---- checks ----
    def _check_reach(self) -> None:
        """Refuse a scenario whose path or wall lies beyond the arm's reach.

        The TCP can reach the points closer to the base than the sum of the link lengths. With a
        wall and a desired normal force the TCP runs along the wall (at the penetration that gives
        ``F_d``), else along ``path.y``; both ends of the line must be within reach, and so must
        the wall itself (``docs/scenarios.md#feasibility``).
        """
        reach = float(np.sum(self.robot.lengths))
        if self.wall is not None and abs(self.wall.y) >= reach:
            raise ValueError(
                f"wall.y = {self.wall.y} m: the TCP can never touch the wall, {abs(self.wall.y)} m "
                f"from the base, beyond the arm's reach of {reach} m"
            )
        if not isinstance(self.path, TaskPath):
            # Every waypoint or sample (a polyline stays within reach when its corners do), and
            # the start at t = 0.
            name = "points" if isinstance(self.path, Waypoints) else "positions"
            rows = [(f"path.{name}[{i}]", p) for i, p in enumerate(self.path_points())]
            for label, point in [*rows, ("the start point", self.start_point)]:
                x, y = float(point[0]), float(point[1])
                distance = math.hypot(x, y)
                if distance >= reach:
                    raise ValueError(
                        f"{label} = ({x}, {y}) m is {distance:.6g} m from the base, beyond the "
                        f"arm's reach of {reach} m"
                    )
            return
        height = float(self.start_point[1])
        along = "the wall" if height != self.path.y else "path.y"
        for name in ("x_start", "x_end"):
            x = float(getattr(self.path, name))
            distance = math.hypot(x, height)
            if distance >= reach:
                raise ValueError(
                    f"path.{name} = {x} m: the TCP would be at ({x}, {height:.6g}) m along "
                    f"{along}, {distance:.6g} m from the base, beyond the arm's reach of {reach} m"
                )

    def path_points(self) -> FloatArray:
        """The points the path passes through, ``(K, 2)`` (m).

        Both ends of the line, the waypoints, or the sampled positions.
        """
        p = self.path
        if isinstance(p, TaskPath):
            return np.array([[p.x_start, p.y], [p.x_end, p.y]])
        if isinstance(p, Waypoints):
            return np.array(p.points)
        return np.array(p.positions)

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
            return np.array(self.initial.q, dtype=float), 0
        # The pose optimises the dynamically consistent phid of the controller's model.
        return find_initial_pose(
            self.model, self.secondary, self.start_point, self._seed(), self.initial
        )

    # ---- files ----
    def to_dict(self) -> dict[str, Any]:
        """The scenario as a plain dictionary (the TOML schema)."""
        data: dict[str, Any] = {"robot": robot_table(self.robot)}
        if self.controller_robot is not None:
            data["controller_robot"] = robot_table(self.controller_robot)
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
        data["path"] = path_table(self.path)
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
        if self.control_delay:
            data["rates"]["control_delay"] = self.control_delay
        for name in ("drive", "friction", "compensator", "sensor"):
            table = getattr(self, name)
            if table is not None:
                data[name] = table.to_dict()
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
    def from_dict(cls, data: Mapping[str, Any], base: str | FilePath | None = None) -> Scenario:
        """Build a scenario from the TOML schema (a parsed file); errors name the offending key.

        ``base`` is the folder a ``path.file`` is relative to (default: the working directory).
        """
        return cls(**scenario_arguments(data, base))


def scenario_from_dict(data: Mapping[str, Any]) -> Scenario:
    """Build a scenario from the TOML schema (a parsed file); errors name the offending key."""
    return Scenario.from_dict(data)


def load_scenario(path: str | FilePath) -> Scenario | SpatialScenario:
    """Read a scenario from a TOML file (``docs/scenarios.md``); errors name the offending key.

    A file with ``kind = "spatial"`` is a :class:`SpatialScenario`
    (``docs/scenarios.md#spatial-scenario-files``). An empty file is refused (it would run the
    defaults, not what its author meant).
    """
    data = read_toml(path)
    if not data:
        raise ValueError(
            f"{path}: the scenario file is empty (give at least one table, see "
            "docs/scenarios.md; the paper's experiment is `nsforce run paper`)"
        )
    if data.get("kind") == "spatial":
        return spatial_scenario_from_dict(data, FilePath(path).parent)
    return Scenario.from_dict(data, FilePath(path).parent)


def _check_type(name: str, value: Any, expected: type | tuple[type, ...]) -> None:
    if not isinstance(value, expected):
        kinds = expected if isinstance(expected, tuple) else (expected,)
        names = " or ".join(kind.__name__ for kind in kinds)
        raise TypeError(f"{name} must be a {names}, got {type(value).__name__}")


__all__ = [
    "InitialPoseError",
    "InitialPoseSettings",
    "Scenario",
    "StiffContactWarning",
    "load_scenario",
    "scenario_from_dict",
]
