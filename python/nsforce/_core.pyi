# Type stubs of the compiled module nsforce._core (generated; do not edit by hand).
# Regenerate after changing cpp/bindings/ (tests/python/test_stubs.py fails when this is stale):
#   pybind11-stubgen nsforce._core -o /tmp/stubs --numpy-array-use-type-var
#   sed -E 's/(\b(q|dq|tau|measured_force|lengths|masses|com_distances|inertias|gravity|seed|q0|dq0|applied_torque|seed_value|q0_value|dq0_value|arg1): )typing\.Any/\1numpy.typing.ArrayLike/g' \
#       /tmp/stubs/nsforce/_core.pyi > python/nsforce/_core.pyi   (then restore this header)
"""
Compiled core of nsforce (C++17, Eigen). Use the public names of the nsforce package; the classes here take the joint count from the robot (MIN_JOINTS to MAX_JOINTS).
"""
from __future__ import annotations
import numpy
import typing
__all__: list[str] = ['BatchJobs', 'BatchResults', 'BatchStatus', 'ContactForces', 'ControlCommand', 'ControlCommand3', 'ControlCommand6', 'Controller', 'ControllerGains', 'ControllerGains3', 'ControllerGains6', 'ControllerOptions', 'DEFAULT_CHARACTERISTIC_LENGTH', 'DEFAULT_PLANT_STEP', 'Decomposition', 'Decomposition3', 'Decomposition6', 'DriveParameters', 'EncoderSide', 'Environment', 'ForceSensorSettings', 'FrictionCompensator', 'FrictionParameters', 'InitialPose', 'InitialPoseError', 'InitialPoseSettings', 'InputLimits', 'InverseType', 'LowPassFilterSettings', 'MAX_CONTROL_DELAY', 'MAX_JOINTS', 'METRIC_NAMES', 'MIN_JOINTS', 'Metrics', 'NullSpaceLaw', 'Obstacle', 'POSE_REGULARIZATION_ONSET', 'POSE_SINGULARITY_WARNING', 'PlanarPoseController', 'PlanarRobot', 'Plant', 'Pole', 'PoseTrajectory', 'PoseWaypoints', 'RealRobotEffects', 'RealRobotLog', 'STATUS_FLAGS', 'SafeMode', 'SampledPoseTrajectory', 'SampledTrajectory', 'SecondaryTask', 'SecondaryTask3', 'SecondaryTask6', 'SimulationLog', 'SimulationSettings', 'SpatialContactForces', 'SpatialEnvironment', 'SpatialPlant', 'SpatialPoseController', 'SpatialPositionController', 'SpatialRobot', 'SpatialSimulationLog', 'Table', 'TaskPath', 'TaskReference', 'TaskReference3', 'TaskReference6', 'Trajectory', 'Transmission', 'Wall', 'Waypoints', 'as_array', 'batch_thread_count', 'compute_metrics', 'control_decimation', 'decompose', 'decompose_task3', 'decompose_task6', 'find_initial_pose', 'gains_problem', 'initial_pose', 'manipulability', 'manipulability_gradient', 'orientation_error', 'plant_step_count', 'rotation_exp', 'simulate', 'simulate_real_robot', 'simulate_spatial', 'torque_cost', 'torque_cost_gradient']
M = typing.TypeVar("M", bound=int)
N = typing.TypeVar("N", bound=int)
class InverseType:
    """
    Members:
    
      dynamically_consistent
    
      moore_penrose
    """
    __members__: typing.ClassVar[dict[str, InverseType]]
    dynamically_consistent: typing.ClassVar[InverseType]
    moore_penrose: typing.ClassVar[InverseType]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class NullSpaceLaw:
    """
    Members:
    
      velocity
    
      posture
    
      none
    """
    __members__: typing.ClassVar[dict[str, NullSpaceLaw]]
    none: typing.ClassVar[NullSpaceLaw]
    posture: typing.ClassVar[NullSpaceLaw]
    velocity: typing.ClassVar[NullSpaceLaw]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class SafeMode:
    """
    Members:
    
      zero
    
      damping
    
      hold
    """
    __members__: typing.ClassVar[dict[str, SafeMode]]
    damping: typing.ClassVar[SafeMode]
    hold: typing.ClassVar[SafeMode]
    zero: typing.ClassVar[SafeMode]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class InputLimits:
    """
    Per-field input magnitude limits (compiled).
    """
    acceleration: float
    force: float
    joint_angle: float
    joint_velocity: float
    position: float
    velocity: float
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'input_limits') -> None:
        """
        Raises ValueError naming the field (`<name>.force`) and the value.
        """
class ControllerGains:
    """
    Task gains (2x2) and kn (compiled). The keyword constructor does not validate: validate() or the controller does.
    """
    kf: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]
    kn: float
    kp: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]
    kv: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, kp: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]], kv: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]], kf: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]], kn: float) -> None:
        ...
    def validate(self, name: str = 'gains') -> None:
        """
        Raises ValueError naming the gain, its value and why it is refused.
        """
class SecondaryTask:
    """
    Secondary-task weights (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'secondary'.
    """
    force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    k_o: float
    w_man: float
    w_tau: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, w_tau: float, w_man: float, k_o: float, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def validate(self, name: str = 'secondary') -> None:
        """
        Raises ValueError naming the field (`<name>.w_man`) and the value.
        """
    @property
    def w_lim(self) -> float:
        """
        The joint-limit cost's weight (no effect on the planar arm: no limits).
        """
    @w_lim.setter
    def w_lim(self, arg0: float) -> None:
        ...
class TaskReference:
    """
    Task reference at one instant (compiled).
    """
    acceleration: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    position: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    velocity: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, position: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], velocity: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], acceleration: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class Wall:
    """
    Wall y > y_w touched at the TCP (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'wall'.
    """
    damping: float
    friction: float
    stiffness: float
    v_eps: float
    y: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, y: float, stiffness: float, damping: float, friction: float, v_eps: float) -> None:
        ...
    def validate(self, name: str = 'wall') -> None:
        """
        Raises ValueError naming the field (`<name>.damping`) and the value.
        """
class Obstacle:
    """
    Circular bar (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'obstacle'.
    """
    center: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    damping: float
    radius: float
    stiffness: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, center: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], radius: float, stiffness: float, damping: float) -> None:
        ...
    def validate(self, name: str = 'obstacle') -> None:
        """
        Raises ValueError naming the field (`<name>.radius`) and the value.
        """
class Environment:
    """
    Wall and bars (compiled).
    """
    def __init__(self, has_wall: bool, wall: Wall, obstacles: list[Obstacle]) -> None:
        """
        Validates the wall (if any) as 'wall' and bar i as 'obstacles[i]'.
        """
    @property
    def has_wall(self) -> bool:
        ...
    @property
    def obstacles(self) -> list[Obstacle]:
        ...
    @property
    def wall(self) -> Wall:
        ...
class TaskPath:
    """
    Rest-to-rest path along x (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'path'.
    """
    force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    hold: float
    ramp_time: float
    speed: float
    wait: float
    x_end: float
    x_start: float
    y: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, x_start: float, x_end: float, y: float, speed: float, ramp_time: float, wait: float, hold: float, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def distance(self) -> float:
        """
        |x_end - x_start| (m).
        """
    def duration(self) -> float:
        """
        wait + travel_time() + hold (s).
        """
    def reference(self, t: float) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        (x_start, y) (m).
        """
    def travel_time(self) -> float:
        """
        |x_end - x_start| / speed + ramp_time (s); 0 for a path that does not move.
        """
    def validate(self, name: str = 'path') -> None:
        """
        Raises ValueError naming the field (`<name>.speed`) and the value.
        """
class Waypoints:
    """
    Polyline through points, each segment rest-to-rest with the line's time law (compiled, planar). Default-construct, set the fields, validate(); the keyword constructor validates as 'path'.
    """
    dwell: float
    force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]
    hold: float
    ramp_time: float
    speed: float
    wait: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, points: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]], speed: float, ramp_time: float, wait: float, hold: float, dwell: float, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def duration(self) -> float:
        """
        wait + travel_time() + hold (s).
        """
    def reference(self, t: float) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        points[0] (m).
        """
    def travel_time(self) -> float:
        """
        The segments' rest-to-rest times plus the dwells at the interior points (s).
        """
    def validate(self, name: str = 'path') -> None:
        """
        Raises ValueError naming the field (`<name>.points[1]`) and the value.
        """
    @property
    def points(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        """
        (K, 2) points (m).
        """
    @points.setter
    def points(self, arg1: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]) -> None:
        ...
class SampledTrajectory:
    """
    Reference sampled at times, interpolated (compiled, planar): quintic or cubic Hermite, or a C2 spline clamped at rest. The keyword constructor validates as 'path'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, times: list[float], positions: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]], velocities: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None = None, accelerations: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None = None, forces: numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None = None, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]] = ...) -> None:
        ...
    def duration(self) -> float:
        """
        The last time (s).
        """
    def reference(self, t: float) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        The first position (m).
        """
    def validate(self, name: str = 'path') -> None:
        """
        Raises ValueError naming the field (`<name>.times[3]`) and the value.
        """
    @property
    def accelerations(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None:
        """
        (K, 2) accelerations (m/s^2) or None.
        """
    @property
    def force(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        The constant desired force without forces (N).
        """
    @property
    def forces(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None:
        """
        (K, 2) desired forces (N) or None.
        """
    @property
    def interpolation(self) -> str:
        """
        'quintic', 'cubic' or 'spline'.
        """
    @property
    def positions(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        """
        (K, 2) positions (m).
        """
    @property
    def times(self) -> list[float]:
        """
        (K,) times (s).
        """
    @property
    def velocities(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]] | None:
        """
        (K, 2) velocities (m/s) or None.
        """
class Trajectory:
    """
    The reference a run tracks: a TaskPath, Waypoints or SampledTrajectory (compiled; each converts implicitly).
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, path: TaskPath) -> None:
        ...
    @typing.overload
    def __init__(self, path: Waypoints) -> None:
        ...
    @typing.overload
    def __init__(self, path: SampledTrajectory) -> None:
        ...
    def duration(self) -> float:
        """
        Duration (s).
        """
    def reference(self, t: float) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        Where the reference starts (m).
        """
    def validate(self, name: str = 'path') -> None:
        """
        The held reference's validate(name).
        """
    @property
    def kind(self) -> str:
        """
        'line', 'waypoints' or 'samples'.
        """
class SimulationSettings:
    """
    Closed-loop settings (compiled): default-construct, set the fields, validate().
    """
    control_period: float
    duration: float
    max_joint_speed: float
    metrics_start: float
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'settings') -> None:
        """
        Raises ValueError naming the field (`<name>.duration`) and the value.
        """
class Metrics:
    """
    Closed-loop metrics of a run (compiled, read-only).
    """
    def as_dict(self) -> dict:
        """
        The metrics by name in METRIC_NAMES order (floats; `stable` a bool).
        """
    @property
    def contact_time_s(self) -> float:
        ...
    @property
    def force_error_max_n(self) -> float:
        ...
    @property
    def force_error_rms_n(self) -> float:
        ...
    @property
    def min_manipulability(self) -> float:
        ...
    @property
    def null_space_error_rms(self) -> float:
        ...
    @property
    def obstacle_force_mean_contact_n(self) -> float:
        ...
    @property
    def obstacle_force_peak_n(self) -> float:
        ...
    @property
    def stable(self) -> bool:
        ...
    @property
    def tangential_error_max_mm(self) -> float:
        ...
    @property
    def tangential_error_rms_mm(self) -> float:
        ...
    @property
    def wall_contact_lost_s(self) -> float:
        ...
class InitialPoseError(ValueError):
    """
    The initial pose could not be found (unreachable start, or no convergence).
    """
class InitialPoseSettings:
    """
    How the initial pose is searched (compiled): default-construct, set the fields, validate().
    """
    gain: float
    max_iterations: int
    tolerance: float
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'initial') -> None:
        """
        Raises ValueError naming the field (`<name>.gain`) and the value.
        """
class BatchStatus:
    """
    How a batch job ended (BatchResults.status).
    
    Members:
    
      ok
    
      diverged
    
      failed
    """
    __members__: typing.ClassVar[dict[str, BatchStatus]]
    diverged: typing.ClassVar[BatchStatus]
    failed: typing.ClassVar[BatchStatus]
    ok: typing.ClassVar[BatchStatus]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class PlanarRobot:
    """
    Planar serial arm (compiled; as many joints as lengths has). Use nsforce.PlanarRobot.
    """
    def __init__(self, lengths: numpy.typing.ArrayLike, masses: numpy.typing.ArrayLike, com_distances: numpy.typing.ArrayLike, inertias: numpy.typing.ArrayLike, gravity: numpy.typing.ArrayLike) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[typing.Literal[2], N], numpy.dtype[numpy.float64]]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[typing.Literal[2], N], numpy.dtype[numpy.float64]]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: int, distance: float) -> numpy.ndarray[tuple[typing.Literal[2], N], numpy.dtype[numpy.float64]]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def with_rotor_inertia(self, rotor_inertia: numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]) -> PlanarRobot:
        """
        A copy whose mass matrix adds the constant rotor_inertia (n x n, kg m^2).
        """
    @property
    def com_distances(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def dof(self) -> int:
        ...
    @property
    def gravity(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def inertias(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def lengths(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def masses(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def rotor_inertia(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
class Decomposition:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def jbar_dot(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def task_inertia(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_inertia_inverse(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
class InitialPose:
    """
    Outcome of initial_pose (compiled, read-only).
    """
    @property
    def converged(self) -> bool:
        ...
    @property
    def iterations(self) -> int:
        ...
    @property
    def message(self) -> str:
        ...
    @property
    def null_space_velocity_norm(self) -> float:
        ...
    @property
    def position_error(self) -> float:
        ...
    @property
    def q(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class ControlCommand:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_error(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def status(self) -> int:
        ...
    @property
    def task_acceleration(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def torque(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class ControllerOptions:
    """
    Controller options (compiled) for an arm of `joints` joints; the controller validates them.
    """
    control_period: float
    hold_cycles: int
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    posture_damping: float
    posture_stiffness: float
    regularization_onset: float
    safe_damping: float
    safe_mode: SafeMode
    singularity_warning: float
    def __init__(self, joints: int) -> None:
        ...
    def validate(self, name: str = '') -> None:
        """
        Raises ValueError naming the field (bare by default: `torque_limit[2]`) and the value.
        """
    @property
    def posture(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @posture.setter
    def posture(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def torque_limit(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def torque_rate_limit(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class Controller:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def desired_null_space_velocity(self, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: numpy.typing.ArrayLike) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand:
        ...
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike, count: int) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions:
        ...
    @property
    def robot(self) -> PlanarRobot:
        ...
    @property
    def secondary(self) -> SecondaryTask:
        ...
class ContactForces:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def obstacle_contact(self) -> bool:
        ...
    @property
    def obstacle_force(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def obstacle_forces(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        ...
    @property
    def tcp_force(self) -> numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def wall_contact(self) -> bool:
        ...
class Plant:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot, environment: Environment, dt: float) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    def contacts(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> ContactForces:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple:
        ...
    @property
    def dt(self) -> float:
        ...
class SimulationLog:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def force(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def manipulability(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_error(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def obstacle_force(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def plant_steps(self) -> int:
        ...
    @property
    def q(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def status(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.uint32]]:
        ...
    @property
    def time(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def torque(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def x(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def x_desired(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
class BatchResults:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: int) -> SimulationLog:
        """
        The log of job `index` (a view kept alive by these results).
        """
    @property
    def end_time(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        (K,) float64: time of the last logged sample (s).
        """
    @property
    def errors(self) -> list[str]:
        """
        list of str: the exception message of each failed job ('' otherwise).
        """
    @property
    def keep_logs(self) -> bool:
        ...
    @property
    def metrics(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.float64]]:
        """
        (K, 11) float64 in the order of METRIC_NAMES (stable as 0/1); NaN for failed jobs.
        """
    @property
    def plant_steps(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.uint64]]:
        """
        (K,) uint64: plant steps taken.
        """
    @property
    def samples(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.uint64]]:
        """
        (K,) uint64: controller samples logged.
        """
    @property
    def status(self) -> numpy.ndarray[typing.Any, numpy.dtype[numpy.uint8]]:
        """
        (K,) uint8: 0 ok, 1 diverged, 2 failed (see errors).
        """
class BatchJobs:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller, plant: Plant, path: Trajectory, q0: numpy.typing.ArrayLike, dq0: numpy.typing.ArrayLike, settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: int, keep_logs: bool) -> BatchResults:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
class SpatialRobot:
    """
    Spatial serial arm of revolute joints from a URDF-like table (compiled; 1 to MAX_JOINTS joints). Use nsforce.SpatialRobot.
    """
    @staticmethod
    def panda(gravity: numpy.typing.ArrayLike) -> SpatialRobot:
        ...
    def __init__(self, origin_xyz: typing.Any, origin_rpy: typing.Any, axis: typing.Any, mass: typing.Any, com: typing.Any, inertia: typing.Any, tcp_xyz: typing.Any, tcp_rpy: typing.Any, gravity: numpy.typing.ArrayLike, lower_limits: typing.Any = None, upper_limits: typing.Any = None, torque_limits: typing.Any = None) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def coriolis_torque(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def joint_origins(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    def tcp_pose(self, q: numpy.typing.ArrayLike) -> typing.Any:
        ...
    @property
    def dof(self) -> int:
        ...
    @property
    def parameters(self) -> dict:
        """
        The validated table (axes normalised, inertias (n, 3, 3)), the TCP frame, gravity and the limits, as a dict of float64 arrays.
        """
class ControllerGains3:
    """
    Task gains (M x M) and kn (compiled). The keyword constructor does not validate: validate() or the controller does.
    """
    kf: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]
    kn: float
    kp: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]
    kv: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, kp: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]], kv: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]], kf: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]], kn: float) -> None:
        ...
    def validate(self, name: str = 'gains') -> None:
        """
        Raises ValueError naming the gain, its value and why it is refused.
        """
class SecondaryTask3:
    """
    Secondary-task weights of an M-dimensional task (compiled).
    """
    force: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    k_o: float
    w_lim: float
    w_man: float
    w_tau: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, w_tau: float, w_man: float, k_o: float, force: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def validate(self, name: str = 'secondary') -> None:
        ...
class TaskReference3:
    """
    Reference of an M-dimensional task at one instant (compiled).
    """
    acceleration: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    force: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    position: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    velocity: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, position: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], velocity: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], acceleration: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], force: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
class ControlCommand3:
    """
    Result of one step of an M-dimensional task's controller.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_error(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def status(self) -> int:
        ...
    @property
    def task_acceleration(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def torque(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class Decomposition3:
    """
    Task / null-space decomposition of an M-dimensional task at one state.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def jbar_dot(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def task_inertia(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_inertia_inverse(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
class ControllerGains6:
    """
    Task gains (M x M) and kn (compiled). The keyword constructor does not validate: validate() or the controller does.
    """
    kf: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]
    kn: float
    kp: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]
    kv: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, kp: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]], kv: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]], kf: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]], kn: float) -> None:
        ...
    def validate(self, name: str = 'gains') -> None:
        """
        Raises ValueError naming the gain, its value and why it is refused.
        """
class SecondaryTask6:
    """
    Secondary-task weights of an M-dimensional task (compiled).
    """
    force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]
    k_o: float
    w_lim: float
    w_man: float
    w_tau: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, w_tau: float, w_man: float, k_o: float, force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def validate(self, name: str = 'secondary') -> None:
        ...
class TaskReference6:
    """
    Reference of an M-dimensional task at one instant (compiled).
    """
    acceleration: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]
    force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]
    orientation: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]
    position: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    velocity: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, position: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], velocity: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], acceleration: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]], orientation: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]) -> None:
        ...
class ControlCommand6:
    """
    Result of one step of an M-dimensional task's controller.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_error(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def status(self) -> int:
        ...
    @property
    def task_acceleration(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def torque(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
class Decomposition6:
    """
    Task / null-space decomposition of an M-dimensional task at one state.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> numpy.ndarray[tuple[M, typing.Literal[6]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def jbar_dot(self) -> numpy.ndarray[tuple[M, typing.Literal[6]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def mass_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def nbar_dot(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_inertia_inverse(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def task_inertia(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def task_inertia_inverse(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[6]], numpy.dtype[numpy.float64]]:
        ...
class PlanarPoseController:
    """
    The paper's controller for this task (compiled).
    """
    def __init__(self, robot: PlanarRobot, gains: ControllerGains3, secondary: SecondaryTask3, options: ControllerOptions, characteristic_length: float) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary'), the options (bare field names) and characteristic_length.
        """
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        """
        Does nothing, with step's signature and return type: the binding's own cost.
        """
    def reset(self, applied_torque: numpy.typing.ArrayLike) -> None:
        ...
    def set_gains(self, gains: ControllerGains3) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        ...
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike, count: int) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def gains(self) -> ControllerGains3:
        ...
    @property
    def options(self) -> ControllerOptions:
        ...
    @property
    def secondary(self) -> SecondaryTask3:
        ...
class SpatialPositionController:
    """
    The paper's controller for this task (compiled).
    """
    def __init__(self, robot: SpatialRobot, gains: ControllerGains3, secondary: SecondaryTask3, options: ControllerOptions, characteristic_length: float) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary'), the options (bare field names) and characteristic_length.
        """
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        """
        Does nothing, with step's signature and return type: the binding's own cost.
        """
    def reset(self, applied_torque: numpy.typing.ArrayLike) -> None:
        ...
    def set_gains(self, gains: ControllerGains3) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        ...
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike, count: int) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def gains(self) -> ControllerGains3:
        ...
    @property
    def options(self) -> ControllerOptions:
        ...
    @property
    def secondary(self) -> SecondaryTask3:
        ...
class SpatialPoseController:
    """
    The paper's controller for this task (compiled).
    """
    def __init__(self, robot: SpatialRobot, gains: ControllerGains6, secondary: SecondaryTask6, options: ControllerOptions, characteristic_length: float) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary'), the options (bare field names) and characteristic_length.
        """
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference6, measured_force: numpy.typing.ArrayLike) -> ControlCommand6:
        """
        Does nothing, with step's signature and return type: the binding's own cost.
        """
    def reset(self, applied_torque: numpy.typing.ArrayLike) -> None:
        ...
    def set_gains(self, gains: ControllerGains6) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference6, measured_force: numpy.typing.ArrayLike) -> ControlCommand6:
        ...
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference6, measured_force: numpy.typing.ArrayLike, count: int) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    @property
    def characteristic_length(self) -> float:
        ...
    @property
    def gains(self) -> ControllerGains6:
        ...
    @property
    def options(self) -> ControllerOptions:
        ...
    @property
    def secondary(self) -> SecondaryTask6:
        ...
class Table:
    """
    A plane touched at the TCP's sphere (compiled). The keyword constructor validates as 'table'.
    """
    damping: float
    friction: float
    normal: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    point: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    stiffness: float
    v_eps: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, point: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], normal: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], stiffness: float, damping: float, friction: float, v_eps: float) -> None:
        ...
    def validate(self, name: str = 'table') -> None:
        """
        Raises ValueError naming the field (`<name>.normal`) and the value.
        """
class Pole:
    """
    An infinite cylinder touched by the links' capsules (compiled). The keyword constructor validates as 'pole'.
    """
    axis: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    damping: float
    point: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]
    radius: float
    stiffness: float
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, point: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], axis: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]], radius: float, stiffness: float, damping: float) -> None:
        ...
    def validate(self, name: str = 'pole') -> None:
        """
        Raises ValueError naming the field (`<name>.radius`) and the value.
        """
class SpatialEnvironment:
    """
    Table, poles and the links' capsule radii (compiled).
    """
    def __init__(self, has_table: bool, table: Table, tip_radius: float, link_radii: list[float], poles: list[Pole]) -> None:
        """
        Validates the table (if any) as 'table', tip_radius, link_radii[i] and pole i as 'poles[i]'.
        """
    @property
    def has_table(self) -> bool:
        ...
    @property
    def link_radii(self) -> list[float]:
        ...
    @property
    def poles(self) -> list[Pole]:
        ...
    @property
    def table(self) -> Table:
        ...
    @property
    def tip_radius(self) -> float:
        ...
class SpatialContactForces:
    """
    Contact forces at one state (compiled, read-only copies).
    """
    @property
    def joint_torque(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        tau_E (N m).
        """
    @property
    def link_contacts(self) -> list:
        """
        The pole-link contacts: dicts of pole, link, point (m), normal, penetration (m) and force on the robot (N).
        """
    @property
    def pole_contact(self) -> bool:
        ...
    @property
    def pole_force(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        Sum over the poles, on the robot (N).
        """
    @property
    def pole_forces(self) -> list[numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]]:
        """
        Each pole's force on the robot (N).
        """
    @property
    def table_contact(self) -> bool:
        ...
    @property
    def table_penetration(self) -> float:
        """
        m, > 0 in contact.
        """
    @property
    def table_point(self) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        The TCP sphere's contact point (m).
        """
    @property
    def tcp_wrench(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        What the TCP exerts on the table, (force (N); moment (N m)), world axes.
        """
class SpatialPlant:
    """
    RK4 of a SpatialRobot with the contacts of a SpatialEnvironment (compiled).
    """
    def __init__(self, robot: SpatialRobot, environment: SpatialEnvironment, dt: float) -> None:
        """
        Validates dt and the environment's link_radii against the robot.
        """
    def acceleration(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        qdd (rad/s^2) with the contacts.
        """
    def contacts(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> SpatialContactForces:
        """
        The contact forces at (q, dq) (a copy).
        """
    def elastic_energy(self, forces: SpatialContactForces) -> float:
        """
        The penalty springs' energy (J) of contacts() forces.
        """
    def mechanical_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        """
        Kinetic plus potential energy (J).
        """
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple:
        """
        One RK4 step: returns (q, dq, status bits).
        """
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike, count: int) -> tuple:
        """
        `count` RK4 steps in C++ from (q, dq) with tau held (the state carried from step to step); returns (seconds, q, dq): the step's own cost, for benchmarks.
        """
    @property
    def dt(self) -> float:
        ...
    @property
    def environment(self) -> SpatialEnvironment:
        ...
    @property
    def robot(self) -> SpatialRobot:
        ...
class PoseWaypoints:
    """
    Waypoints of a TCP pose, each segment rest to rest (compiled). The keyword constructor validates as 'path'.
    """
    def __init__(self, positions: numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]], orientations: list[numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]], speed: float, angular_speed: float, ramp_time: float, wait: float, hold: float, dwell: float, force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def duration(self) -> float:
        """
        wait + travel + hold (s).
        """
    def position_reference(self, t: float) -> TaskReference3:
        """
        The position task's TaskReference3 at time t (s).
        """
    def reference(self, t: float) -> TaskReference6:
        """
        The pose task's TaskReference6 at time t (s).
        """
    @property
    def angular_speed(self) -> float:
        ...
    @property
    def dwell(self) -> float:
        ...
    @property
    def force(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def hold(self) -> float:
        ...
    @property
    def orientations(self) -> list[numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]]:
        """
        K rotation matrices.
        """
    @property
    def positions(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        """
        (K, 3) positions (m).
        """
    @property
    def ramp_time(self) -> float:
        ...
    @property
    def speed(self) -> float:
        ...
    @property
    def wait(self) -> float:
        ...
class SampledPoseTrajectory:
    """
    A TCP pose sampled at times (compiled). The constructor validates as 'path'.
    """
    def __init__(self, times: list[float], positions: numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]], orientations: list[numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]], force: numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> None:
        ...
    def duration(self) -> float:
        """
        The last time (s).
        """
    def position_reference(self, t: float) -> TaskReference3:
        ...
    def reference(self, t: float) -> TaskReference6:
        ...
    @property
    def force(self) -> numpy.ndarray[tuple[typing.Literal[6], typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def orientations(self) -> list[numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]]:
        ...
    @property
    def positions(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def times(self) -> list[float]:
        ...
class PoseTrajectory:
    """
    The reference a spatial run tracks (compiled; PoseWaypoints and SampledPoseTrajectory convert implicitly).
    """
    @typing.overload
    def __init__(self, path: PoseWaypoints) -> None:
        ...
    @typing.overload
    def __init__(self, path: SampledPoseTrajectory) -> None:
        ...
    def duration(self) -> float:
        ...
    def position_reference(self, t: float) -> TaskReference3:
        ...
    def reference(self, t: float) -> TaskReference6:
        ...
    @property
    def kind(self) -> str:
        ...
class SpatialSimulationLog:
    """
    Log of a spatial run at the controller instants (compiled, read-only).
    """
    @property
    def desired_position(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def manipulability(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def null_space_error(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def orientation_error(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def plant_steps(self) -> int:
        ...
    @property
    def pole_force(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def q(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def status(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.uint32]]:
        ...
    @property
    def task_conditioning(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def tcp_position(self) -> numpy.ndarray[tuple[M, typing.Literal[3]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def time(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def torque(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def wrench(self) -> numpy.ndarray[tuple[M, typing.Literal[6]], numpy.dtype[numpy.float64]]:
        ...
class LowPassFilterSettings:
    """
    The controller's Butterworth low-pass filter on the measured force: cutoff_hz (Hz), order (1 or 2).
    """
    cutoff_hz: float
    order: int
    def __init__(self) -> None:
        ...
    def validate(self, sample_rate_hz: float, name: str = 'sensor') -> None:
        """
        Raises ValueError naming the field (`<name>.cutoff_hz`: positive, finite and below half of sample_rate_hz; `<name>.order`: 1 or 2) and the value.
        """
class ForceSensorSettings:
    """
    The simulated force sensor: noise_std (N, per axis), resolution (N, 0 = none), seed.
    """
    noise_std: float
    resolution: float
    seed: int
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'sensor') -> None:
        """
        Raises ValueError naming the field (`<name>.noise_std`, `<name>.resolution`: finite and non-negative) and the value.
        """
class Transmission:
    """
    How the motors reach the joints.
    
    Members:
    
      joint
    
      absolute
    """
    __members__: typing.ClassVar[dict[str, Transmission]]
    absolute: typing.ClassVar[Transmission]
    joint: typing.ClassVar[Transmission]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class EncoderSide:
    """
    Which side the controller's encoders read.
    
    Members:
    
      motor
    
      link
    """
    __members__: typing.ClassVar[dict[str, EncoderSide]]
    link: typing.ClassVar[EncoderSide]
    motor: typing.ClassVar[EncoderSide]
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: int) -> None:
        ...
    def __int__(self) -> int:
        ...
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: int) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class DriveParameters:
    """
    The drives (compiled) of an arm of `joints` joints, at the defaults; set the fields, validate().
    """
    measure: EncoderSide
    transmission: Transmission
    def __init__(self, joints: int) -> None:
        ...
    def validate(self, joints: int, name: str = 'drive') -> None:
        """
        Raises ValueError naming the field (`<name>.stiffness[0]`) and the value.
        """
    @property
    def damping(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @damping.setter
    def damping(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def gear_ratio(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @gear_ratio.setter
    def gear_ratio(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def motor_inertia(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @motor_inertia.setter
    def motor_inertia(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def rigid(self) -> bool:
        ...
    @property
    def stiffness(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @stiffness.setter
    def stiffness(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def torque_limit(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class FrictionParameters:
    """
    Gear friction per motor (compiled), at the defaults.
    """
    def __init__(self, joints: int) -> None:
        ...
    def torque(self, velocity: typing.Any) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        f(w) (N m) at the motor velocities w (rad/s).
        """
    def validate(self, joints: int, name: str = 'friction') -> None:
        ...
    @property
    def coulomb(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @coulomb.setter
    def coulomb(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def smoothing_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @smoothing_velocity.setter
    def smoothing_velocity(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def stribeck(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @stribeck.setter
    def stribeck(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def stribeck_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @stribeck_velocity.setter
    def stribeck_velocity(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def viscous(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @viscous.setter
    def viscous(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class FrictionCompensator:
    """
    The controller's friction compensator (compiled), at the defaults.
    """
    def __init__(self, joints: int) -> None:
        ...
    def torque(self, velocity: typing.Any) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        """
        fhat(w) (N m) at the motor velocities w (rad/s).
        """
    def validate(self, joints: int, name: str = 'compensator') -> None:
        ...
    @property
    def coulomb(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @coulomb.setter
    def coulomb(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def smoothing_velocity(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @smoothing_velocity.setter
    def smoothing_velocity(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def viscous(self) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
        ...
    @viscous.setter
    def viscous(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
class RealRobotEffects:
    """
    The real robot's effects (compiled), each None (off) or its parameters.
    """
    compensator: FrictionCompensator | None
    control_delay: int
    drive: DriveParameters | None
    filter: LowPassFilterSettings | None
    friction: FrictionParameters | None
    sensor: ForceSensorSettings | None
    def __init__(self) -> None:
        ...
    def validate(self, joints: int, control_period: float) -> None:
        """
        Raises ValueError naming the field (`drive.gear_ratio[0]`, `rates.control_delay`).
        """
class RealRobotLog:
    """
    The real robot's closed-loop log (compiled).
    """
    @property
    def base(self) -> SimulationLog:
        ...
    @property
    def measured_force(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def measured_obstacle_force(self) -> numpy.ndarray[tuple[M, typing.Literal[2]], numpy.dtype[numpy.float64]]:
        ...
    @property
    def measured_q(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
    @property
    def motor_torque(self) -> numpy.ndarray[tuple[M, N], numpy.dtype[numpy.float64]]:
        ...
def as_array(name: str, value: typing.Any, shape: typing.Any, finite: bool = True) -> typing.Any:
    """
    `value` as a C-contiguous float64 array of `shape`. Raises TypeError for values that are not real numeric arrays (str, None, objects, complex, booleans) and ValueError for a ragged or other shape or, with `finite`, a non-finite entry; each message names `name`.
    """
def batch_thread_count(requested: int, jobs: int) -> int:
    ...
def compute_metrics(log: SimulationLog, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
def control_decimation(control_period: float, dt: float) -> int:
    ...
def decompose(robot: PlanarRobot, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose_task3(robot: PlanarRobot, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool, characteristic_length: float) -> tuple:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose_task3(robot: SpatialRobot, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool, characteristic_length: float) -> tuple:
    """
    Returns (decomposition, status bits).
    """
def decompose_task6(robot: SpatialRobot, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool, characteristic_length: float) -> tuple:
    """
    Returns (decomposition, status bits).
    """
def find_initial_pose(robot: PlanarRobot, secondary: SecondaryTask, target: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], seed: numpy.typing.ArrayLike, settings: InitialPoseSettings) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
@typing.overload
def gains_problem(gains: ControllerGains) -> typing.Any:
    """
    The check of Controller.set_gains (no value in the message), or None for valid gains.
    """
@typing.overload
def gains_problem(gains: ControllerGains3) -> typing.Any:
    ...
@typing.overload
def gains_problem(gains: ControllerGains6) -> typing.Any:
    ...
def initial_pose(robot: PlanarRobot, secondary: SecondaryTask, target: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]], seed: numpy.typing.ArrayLike, settings: InitialPoseSettings) -> InitialPose:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
def manipulability(robot: PlanarRobot, q: numpy.typing.ArrayLike) -> float:
    ...
def manipulability_gradient(robot: PlanarRobot, q: numpy.typing.ArrayLike) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
    ...
def orientation_error(desired: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]], actual: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]:
    """
    log(R_d R^T) as a rotation vector in world axes (rad), |e| <= pi.
    """
def plant_step_count(duration: float, dt: float) -> int:
    ...
def rotation_exp(v: numpy.ndarray[tuple[typing.Literal[3], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> numpy.ndarray[tuple[typing.Literal[3], typing.Literal[3]], numpy.dtype[numpy.float64]]:
    """
    The rotation matrix exp([v]x) of a rotation vector (rad).
    """
def simulate(controller: Controller, plant: Plant, path: Trajectory, q0: numpy.typing.ArrayLike, dq0: numpy.typing.ArrayLike, settings: SimulationSettings) -> SimulationLog:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
def simulate_real_robot(controller: Controller, plant: Plant, effects: RealRobotEffects, path: Trajectory, q0: numpy.typing.ArrayLike, settings: SimulationSettings) -> RealRobotLog:
    """
    Runs the closed loop on the real robot's effects from rest at q0 (GIL released); raises ValueError naming an invalid field.
    """
@typing.overload
def simulate_spatial(controller: SpatialPositionController, plant: SpatialPlant, path: PoseTrajectory, q0: numpy.typing.ArrayLike, dq0: numpy.typing.ArrayLike, settings: SimulationSettings) -> SpatialSimulationLog:
    """
    Runs the closed loop (the GIL released) on the controller and plant as they are; returns the SpatialSimulationLog. Raises ValueError naming what is wrong.
    """
@typing.overload
def simulate_spatial(controller: SpatialPoseController, plant: SpatialPlant, path: PoseTrajectory, q0: numpy.typing.ArrayLike, dq0: numpy.typing.ArrayLike, settings: SimulationSettings) -> SpatialSimulationLog:
    """
    Runs the closed loop (the GIL released) on the controller and plant as they are; returns the SpatialSimulationLog. Raises ValueError naming what is wrong.
    """
def torque_cost(robot: PlanarRobot, q: numpy.typing.ArrayLike, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> float:
    ...
def torque_cost_gradient(robot: PlanarRobot, q: numpy.typing.ArrayLike, force: numpy.ndarray[tuple[typing.Literal[2], typing.Literal[1]], numpy.dtype[numpy.float64]]) -> numpy.ndarray[tuple[M, typing.Literal[1]], numpy.dtype[numpy.float64]]:
    ...
DEFAULT_CHARACTERISTIC_LENGTH: float = 0.1
DEFAULT_PLANT_STEP: float = 0.0001
MAX_CONTROL_DELAY: int = 100
MAX_JOINTS: int = 7
METRIC_NAMES: tuple = ('tangential_error_rms_mm', 'tangential_error_max_mm', 'force_error_rms_n', 'force_error_max_n', 'obstacle_force_peak_n', 'obstacle_force_mean_contact_n', 'contact_time_s', 'wall_contact_lost_s', 'null_space_error_rms', 'min_manipulability', 'stable')
MIN_JOINTS: int = 3
POSE_REGULARIZATION_ONSET: float = 0.003
POSE_SINGULARITY_WARNING: float = 0.005
STATUS_FLAGS: tuple = (('ok', 0), ('invalid_input', 1), ('near_singular', 2), ('saturated', 4), ('factorization_failed', 8))
__version__: str = '0.1.0'
