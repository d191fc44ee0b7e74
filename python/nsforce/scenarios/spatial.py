"""Spatial scenarios (``nsforce.SpatialScenario``): one closed-loop run of a spatial arm.

A spatial scenario holds the plant's arm, the controller's model of it, the table and poles, the
links' capsule radii, the pose path, the gains and the rates of one closed-loop run of a spatial
arm. Building one validates every value (the C++ structs' ``validate``), checks that the run can
do what it says (a path inside the workspace, a table the TCP touches, no pole inside a link,
contacts the plant step can carry) and finds the initial pose (``docs/scenarios.md#panda``).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, replace
from pathlib import Path as FilePath
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._validation import FloatArray, as_array, as_float
from nsforce.control import Controller, ControllerGains, SecondaryTask
from nsforce.pose_path import PosePathLike, PoseWaypoints, SampledPoseTrajectory
from nsforce.scenarios.warnings import StiffContactWarning
from nsforce.spatial_environment import Pole, Table, spatial_environment
from nsforce.spatial_robot import SpatialRobot

PANDA_READY: tuple[float, ...] = (0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, 0.0)
"""The Panda's usual ready pose with joint 7 at zero (rad): the IK seed of its scenarios."""
FLANGE_DOWN: tuple[tuple[float, ...], ...] = ((1.0, 0.0, 0.0), (0.0, -1.0, 0.0), (0.0, 0.0, -1.0))
"""The flange pointing down, its x along the world's x: ``R = diag(1, -1, -1)``."""

SPATIAL_TASKS = ("pose", "position")
PLANTS = ("nsforce", "mujoco")
"""The plants a spatial scenario runs on: ours, or MuJoCo's scene
(``docs/spatial.md#mujoco-as-the-plant``)."""

_SETTINGS = _core.SimulationSettings()
_OPTIONS = _core.ControllerOptions(7)
_WALL_GAINS = _core.ControllerGains()  # the planar task's: along the wall, normal to it


def _robot_check(name: str, value: Any) -> None:
    if not isinstance(value, SpatialRobot):
        raise TypeError(f"{name} must be a nsforce.SpatialRobot, got {type(value).__name__}")


def table_gains(
    task: str,
    normal: ArrayLike = (0.0, 0.0, 1.0),
    *,
    kp: float = float(_WALL_GAINS.kp[0, 0]),
    kv: float = float(_WALL_GAINS.kv[0, 0]),
    kv_normal: float = float(_WALL_GAINS.kv[1, 1]),
    kf: float = float(_WALL_GAINS.kf[1, 1]),
    kp_rotation: float | None = None,
    kv_rotation: float | None = None,
    kn: float = float(_WALL_GAINS.kn),
) -> ControllerGains:
    """Gains of a task that moves along a table and presses it: the paper's split in 3-D.

    Position control in the table's plane (``kp``, ``kv``), force control along its normal
    (``kf``, damped by ``kv_normal``, no position gain), and for the pose task orientation control
    with ``kp_rotation``, ``kv_rotation`` (default ``kp``, ``kv``): the planar task's defaults
    (``docs/method.md#defaults``) with the wall's normal replaced by the table's.

    Parameters
    ----------
    task : {"pose", "position"}
        m = 6 or 3.
    normal : array_like, shape (3,)
        The table's normal (any non-zero length).
    kp, kv, kv_normal, kf, kp_rotation, kv_rotation, kn : float
        1/s^2, 1/s, 1/s, m/(N s^2), 1/s^2, 1/s, 1/s.

    Returns
    -------
    ControllerGains
        m x m gains, validated.
    """
    n = as_array("normal", normal, (3,))
    n = n / np.linalg.norm(n)
    along = np.outer(n, n)
    plane = np.eye(3) - along
    if task not in SPATIAL_TASKS:
        raise ValueError(f"task must be one of {SPATIAL_TASKS}, got {task!r}")
    m = 6 if task == "pose" else 3
    kp_m, kv_m, kf_m = (np.zeros((m, m)) for _ in range(3))
    kp_m[:3, :3] = kp * plane
    kv_m[:3, :3] = kv * plane + kv_normal * along
    kf_m[:3, :3] = kf * along
    if m == 6:
        kp_m[3:, 3:] = (kp if kp_rotation is None else kp_rotation) * np.eye(3)
        kv_m[3:, 3:] = (kv if kv_rotation is None else kv_rotation) * np.eye(3)
    return ControllerGains(kp=kp_m, kv=kv_m, kf=kf_m, kn=kn, dim=m)


def solve_pose(
    robot: SpatialRobot,
    position: ArrayLike,
    rotation: ArrayLike,
    seed: ArrayLike,
    *,
    tolerance: float = 1e-10,
    iterations: int = 200,
) -> tuple[FloatArray, float]:
    """Joint angles that put the TCP at ``(position, rotation)``: damped least squares from seed.

    Returns ``(q, residual)``, the residual the norm of ``(p_d - p, log(R_d R^T))`` (m, rad) at
    the last iterate; the caller decides whether it is small enough.
    """
    target_p = np.asarray(position, dtype=float)
    target_r = np.asarray(rotation, dtype=float)
    q = np.array(seed, dtype=float)
    residual = math.inf
    damping = 1e-6
    for _ in range(iterations):
        p, r = robot.tcp_pose(q)
        error = np.concatenate([target_p - p, _core.orientation_error(target_r, r)])
        residual = float(np.linalg.norm(error))
        if residual < tolerance:
            break
        jac = robot.jacobian(q)
        step = jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), error)
        scale = min(1.0, 0.5 / max(float(np.abs(step).max()), 1e-300))  # at most 0.5 rad a step
        q = q + scale * step
    return q, residual


@dataclass(frozen=True, eq=False)
class SpatialScenario:
    """Everything one closed-loop run of a spatial arm needs.

    Parameters
    ----------
    path : PoseWaypoints or SampledPoseTrajectory
        The TCP's reference; its positions lie on the table's surface when the TCP presses it
        (the initial pose sinks the TCP by the static penetration that gives ``F_d``).
    robot : SpatialRobot
        The plant's arm (default the Panda).
    controller_robot : SpatialRobot or None
        The controller's model; ``None`` means the plant's.
    task : {"pose", "position"}
        Position and orientation (m = 6) or the position only (m = 3).
    table : Table or None
    poles : tuple of Pole
    link_radii : array_like, shape (n,), optional
        Capsule radius of each link (m); default 0.06 m each.
    tip_radius : float
        Radius of the TCP's sphere (m).
    gains : ControllerGains or None
        m x m gains; ``None``: :func:`table_gains` with ``kn``.
    kn : float
        Null-space damping when ``gains`` is ``None`` (1/s).
    secondary : SecondaryTask or None
        ``None``: the task's C++ defaults; its force is set to the path's ``F_d``.
    inverse : {"dynamically_consistent", "moore_penrose"}
    null_space_law : {"velocity", "posture", "none"}
    control_rate : float
        Controller rate (Hz); its period a whole multiple of ``plant_dt``.
    plant_dt : float
        RK4 step (s).
    posture_stiffness, posture_damping : float
        Gains of the posture law (N m/rad, N m s/rad); its target is the initial pose.
    characteristic_length : float or None
        The pose task's unit of angle rows (m); ``None``: the controller's default.
    seed : array_like, shape (n,), optional
        The initial-pose search's start (rad); default :data:`PANDA_READY` for 7 joints, zeros
        else.
    metrics_start : float
        Start of the metrics window (s).
    max_joint_speed : float
        A run reaching this joint speed is ``diverged`` (rad/s).
    plant : {"nsforce"}
        The plant that runs it.

    Raises
    ------
    ValueError
        A value the C++ structs refuse (named), a path outside the workspace, a table the TCP
        cannot touch, a pole that starts inside a link, an unknown task or plant.
    """

    path: PosePathLike
    robot: SpatialRobot = field(default_factory=SpatialRobot.panda)
    controller_robot: SpatialRobot | None = None
    task: str = "pose"
    table: Table | None = field(default_factory=Table)
    poles: tuple[Pole, ...] = ()
    link_radii: Any = None
    tip_radius: float = 0.0
    gains: ControllerGains | None = None
    kn: float = float(_WALL_GAINS.kn)
    secondary: SecondaryTask | None = None
    inverse: str = _OPTIONS.inverse.name
    null_space_law: str = _OPTIONS.null_space_law.name
    control_rate: float = 1.0 / _SETTINGS.control_period
    plant_dt: float = 5e-4
    posture_stiffness: float = _OPTIONS.posture_stiffness
    posture_damping: float = _OPTIONS.posture_damping
    characteristic_length: float | None = None
    seed: Any = None
    metrics_start: float = _SETTINGS.metrics_start
    max_joint_speed: float = _SETTINGS.max_joint_speed
    plant: str = "nsforce"
    initial_q: FloatArray = field(init=False, repr=False)
    start_residual: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        _robot_check("robot", self.robot)
        if self.controller_robot is not None:
            _robot_check("controller_robot", self.controller_robot)
            if self.controller_robot.dof != self.robot.dof:
                raise ValueError(
                    f"controller_robot must have as many joints as robot ({self.robot.dof}), "
                    f"got {self.controller_robot.dof}"
                )
        if not isinstance(self.path, (PoseWaypoints, SampledPoseTrajectory)):
            raise TypeError(
                "path must be a nsforce.PoseWaypoints or SampledPoseTrajectory, got "
                f"{type(self.path).__name__}"
            )
        if self.task not in SPATIAL_TASKS:
            raise ValueError(f"task must be one of {SPATIAL_TASKS}, got {self.task!r}")
        if self.plant not in PLANTS:
            raise ValueError(f"plant must be one of {PLANTS}, got {self.plant!r}")
        if self.table is not None and not isinstance(self.table, Table):
            raise TypeError(f"table must be a nsforce.Table, got {type(self.table).__name__}")
        object.__setattr__(self, "poles", tuple(self.poles))
        for index, pole in enumerate(self.poles):
            if not isinstance(pole, Pole):
                raise TypeError(f"poles[{index}] must be a nsforce.Pole, got {type(pole).__name__}")
        n = self.robot.dof
        radii = (0.06,) * n if self.link_radii is None else self.link_radii
        radii_array = as_array("link_radii", radii, (n,), finite=False)
        radii_array.setflags(write=False)
        object.__setattr__(self, "link_radii", radii_array)
        for name in (
            "tip_radius",
            "kn",
            "control_rate",
            "plant_dt",
            "posture_stiffness",
            "posture_damping",
            "metrics_start",
            "max_joint_speed",
        ):
            object.__setattr__(self, name, as_float(name, getattr(self, name)))
        m = self.task_dim
        if self.gains is None:
            normal = self.table.normal if self.table is not None else (0.0, 0.0, 1.0)
            object.__setattr__(self, "gains", table_gains(self.task, normal, kn=self.kn))
        elif not isinstance(self.gains, ControllerGains):
            raise TypeError(f"gains must be a ControllerGains, got {type(self.gains).__name__}")
        secondary = SecondaryTask(dim=m) if self.secondary is None else self.secondary
        force = np.asarray(self.path.force)[:m]
        object.__setattr__(self, "secondary", replace(secondary, force=force))
        seed = self.seed
        if seed is None:
            seed = PANDA_READY if n == len(PANDA_READY) else (0.0,) * n
        seed_array = as_array("seed", seed, (n,))
        object.__setattr__(self, "seed", tuple(float(v) for v in seed_array))
        self.environment()  # validates the table, poles and radii ("poles[1].radius", ...)
        self._controller_checked()
        self._check_path()
        q0, residual = solve_pose(
            self.robot, self.start_position, self.path.start_orientation, seed_array
        )
        if residual > 1e-8:
            raise ValueError(
                f"the path's start {self.path.start_position.tolist()} m with its orientation is "
                f"outside the arm's workspace (inverse kinematics from seed {list(self.seed)} "
                f"stops {residual:.3g} away)"
            )
        object.__setattr__(self, "initial_q", q0)
        object.__setattr__(self, "start_residual", residual)
        self._check_table()
        self._check_poles()
        self._check_stiffness()

    # ---- derived ----
    @property
    def dof(self) -> int:
        """Number of joints."""
        return self.robot.dof

    @property
    def task_dim(self) -> int:
        """m: 6 for the pose task, 3 for the position task."""
        return 6 if self.task == "pose" else 3

    @property
    def model(self) -> SpatialRobot:
        """The controller's model of the robot."""
        return self.controller_robot if self.controller_robot is not None else self.robot

    @property
    def control_period(self) -> float:
        """1 / control_rate (s)."""
        return 1.0 / self.control_rate

    @property
    def duration(self) -> float:
        """The path's duration (s)."""
        return self.path.duration

    @property
    def desired_normal_force(self) -> float:
        """The force (N) the TCP should press the table with, ``-F_d . n`` (0 without a table)."""
        if self.table is None:
            return 0.0
        return float(-np.asarray(self.path.force)[:3] @ self.table.unit_normal)

    @property
    def presses_table(self) -> bool:
        """Whether the TCP is asked to press a table (a table and a positive normal force)."""
        return self.desired_normal_force > 0.0

    @property
    def start_position(self) -> FloatArray:
        """Where the TCP starts (m): the path's start, sunk into the table by ``F_d / k``."""
        start = np.array(self.path.start_position)
        if self.presses_table and self.table is not None and self.table.stiffness > 0.0:
            start -= self.table.unit_normal * (self.desired_normal_force / self.table.stiffness)
        return start

    def environment(self) -> Any:
        """The C++ ``SpatialEnvironment`` of the plant."""
        return spatial_environment(self.table, self.poles, self.link_radii, self.tip_radius)

    def controller(self, inverse: str | None = None) -> Controller:
        """A new controller of this scenario (its posture target the initial pose)."""
        posture = getattr(self, "initial_q", None)
        return Controller(
            self.model,
            gains=self.gains,
            secondary=self.secondary,
            inverse=self.inverse if inverse is None else inverse,
            null_space_law=self.null_space_law,  # type: ignore[arg-type]
            control_period=self.control_period,
            posture=posture,
            posture_stiffness=self.posture_stiffness,
            posture_damping=self.posture_damping,
            task=self.task,  # type: ignore[arg-type]
            characteristic_length=self.characteristic_length,
        )

    def core_plant(self) -> Any:
        """A new C++ ``SpatialPlant`` of this scenario."""
        return _core.SpatialPlant(self.robot._core, self.environment(), self.plant_dt)

    def settings(self) -> Any:
        """The C++ ``SimulationSettings`` of the run."""
        settings = _core.SimulationSettings()
        settings.duration = self.duration
        settings.control_period = self.control_period
        settings.max_joint_speed = self.max_joint_speed
        settings.metrics_start = self.metrics_start
        settings.validate("settings")
        return settings

    def with_changes(self, **changes: Any) -> SpatialScenario:
        """A copy with some fields replaced (validated again)."""
        return replace(self, **changes)

    # ---- feasibility ----
    def _controller_checked(self) -> None:
        self.controller()
        _core.control_decimation(self.control_period, self.plant_dt)
        self.settings()

    def path_samples(self, count: int = 41) -> tuple[FloatArray, FloatArray]:
        """``count`` poses of the reference over its duration: positions (count, 3), rotations."""
        times = np.linspace(0.0, self.duration, count)
        poses = [self.path.reference(float(t)) for t in times]
        return np.array([p[0] for p in poses]), np.array([p[1] for p in poses])

    def _check_path(self) -> None:
        """Refuse a path the TCP cannot follow: inverse kinematics along it from the seed."""
        positions, rotations = self.path_samples()
        q = np.asarray(self.seed, dtype=float)
        for position, rotation in zip(positions, rotations, strict=True):
            q, residual = solve_pose(self.robot, position, rotation, q)
            if residual > 1e-6:
                raise ValueError(
                    f"the path passes {np.round(position, 6).tolist()} m, outside the arm's "
                    f"workspace with its orientation (inverse kinematics stops {residual:.3g} "
                    "away)"
                )

    def _check_table(self) -> None:
        """Refuse a table the TCP cannot touch where the path starts."""
        if not self.presses_table or self.table is None:
            return
        gap = self.table.height(self.path.start_position) - self.tip_radius
        if abs(gap) > 1e-3:
            side = "above" if gap > 0 else "below"
            raise ValueError(
                f"table: the path starts {abs(gap) * 1e3:.4g} mm {side} the table's surface, so "
                f"the TCP cannot press it with {self.desired_normal_force:g} N there; put the "
                "path's positions on the table (plus tip_radius)"
            )

    def _check_poles(self) -> None:
        """Refuse a pole that overlaps a link's capsule at the initial pose."""
        if not self.poles:
            return
        forces = self.core_plant().contacts(self.initial_q, np.zeros(self.dof))
        for contact in forces.link_contacts:
            raise ValueError(
                f"poles[{contact['pole']}] starts inside link {contact['link'] + 1} (overlap "
                f"{contact['penetration'] * 1e3:.4g} mm at {np.round(contact['point'], 4).tolist()}"
                " m): move the pole or start elsewhere"
            )

    def _check_stiffness(self) -> None:
        """Warn when a contact is stiffer than the RK4 step carries (as the planar scenarios).

        The TCP's largest mobility (the inverse of its lightest effective mass) bounds every
        contact point's at the initial pose: ``omega dt > 0.5`` or ``(b / m) dt > 0.5`` warns.
        """
        q = self.initial_q
        jac = self.robot.jacobian(q)[:3]
        mobility = float(
            np.linalg.eigvalsh(jac @ np.linalg.solve(self.robot.mass_matrix(q), jac.T))[-1]
        )
        contacts = [("table", self.table)] if self.table is not None else []
        contacts += [(f"poles[{i}]", pole) for i, pole in enumerate(self.poles)]
        for name, contact in contacts:
            assert contact is not None
            omega_dt = math.sqrt(contact.stiffness * mobility) * self.plant_dt
            damping_dt = contact.damping * mobility * self.plant_dt
            if omega_dt > 0.5 or damping_dt > 0.5:
                warnings.warn(
                    f"{name}: stiffness {contact.stiffness} N/m and damping {contact.damping} "
                    f"N s/m give omega*dt = {omega_dt:.3g} and (b/m)*dt = {damping_dt:.3g} at "
                    f"plant_dt = {self.plant_dt} s; RK4 needs both well below 1 (reduce "
                    "plant_dt)",
                    StiffContactWarning,
                    stacklevel=4,
                )

    # ---- files ----
    def to_dict(self) -> dict[str, Any]:
        """The scenario as plain values, the spatial scenario file's form.

        ``docs/scenarios.md#spatial-scenario-files`` gives the form. The built-in Panda is
        written as ``robot.model = "panda"``; another arm as its joint count (it came from a URDF
        or MJCF file, or a table in code: such a dictionary records the run but does not load).
        """
        gains, secondary = self.gains, self.secondary
        assert gains is not None
        assert secondary is not None
        robot: dict[str, Any] = {"model": "panda"} if self.has_file_form else {"dof": self.dof}
        robot.update(
            gravity=self.robot.gravity.tolist(),
            link_radii=self.link_radii.tolist(),
            tip_radius=self.tip_radius,
        )
        controller: dict[str, Any] = {
            "inverse": self.inverse,
            "null_space_law": self.null_space_law,
            "posture_stiffness": self.posture_stiffness,
            "posture_damping": self.posture_damping,
            "max_joint_speed": self.max_joint_speed,
            "metrics_start": self.metrics_start,
        }
        if self.characteristic_length is not None:
            controller["characteristic_length"] = self.characteristic_length
        out: dict[str, Any] = {
            "kind": "spatial",
            "task": self.task,
            "plant": self.plant,
            "robot": robot,
            "poles": [pole.to_dict() for pole in self.poles],
            "path": self.path.to_dict(),
            "gains": {
                "kp": gains.kp.tolist(),
                "kv": gains.kv.tolist(),
                "kf": gains.kf.tolist(),
                "kn": gains.kn,
            },
            "secondary": {
                "w_tau": secondary.w_tau,
                "w_man": secondary.w_man,
                "k_o": secondary.k_o,
                "w_lim": secondary.w_lim,
            },
            "controller": controller,
            "rates": {"control_rate": self.control_rate, "plant_dt": self.plant_dt},
            "initial": {"seed": list(self.seed)},
        }
        if self.table is not None:
            out["table"] = self.table.to_dict()
        return out

    def to_toml(self, path: str | FilePath) -> None:
        """Write the scenario as a spatial scenario file (the built-in Panda only)."""
        if not self.has_file_form:
            raise ValueError(
                "only a scenario of the built-in Panda has a file form (robot.model); an arm "
                "from a URDF or MJCF file is written by naming that file in [robot]"
            )
        import tomli_w

        FilePath(path).write_text(tomli_w.dumps(self.to_dict()), encoding="utf-8")

    @property
    def has_file_form(self) -> bool:
        """Whether the scenario can be written as a file (the built-in Panda, its own model)."""
        panda = SpatialRobot.panda(self.robot.gravity)
        return self.controller_robot is None and all(
            np.array_equal(getattr(self.robot, name), getattr(panda, name))
            for name in ("origin_xyz", "origin_rpy", "axis", "mass", "com", "inertia", "tcp_xyz")
        )


__all__ = [
    "FLANGE_DOWN",
    "PANDA_READY",
    "PLANTS",
    "SPATIAL_TASKS",
    "SpatialScenario",
    "solve_pose",
    "table_gains",
]
