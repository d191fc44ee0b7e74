# Type stubs of the compiled module nsforce._core (generated; do not edit by hand).
# Regenerate after changing cpp/bindings/ (tests/python/test_stubs.py fails when this is stale):
#   pybind11-stubgen nsforce._core -o /tmp/stubs --numpy-array-use-type-var
#   sed -E 's/(\b(q|dq|tau|measured_force|lengths|masses|com_distances|inertias|gravity|seed|q0|dq0|applied_torque|seed_value|q0_value|dq0_value|arg1): )typing\.Any/\1numpy.typing.ArrayLike/g' \
#       /tmp/stubs/nsforce/_core.pyi > python/nsforce/_core.pyi   (then restore this header)
"""
Compiled core of nsforce (C++17, Eigen). Use the public names of the nsforce package; the classes here take the joint count from the robot (MIN_JOINTS to MAX_JOINTS).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
M = typing.TypeVar("M", bound=int)
N = typing.TypeVar("N", bound=int)
__all__: list[str] = ['BatchJobs', 'BatchResults', 'BatchStatus', 'ContactForces', 'ControlCommand', 'ControlCommand3', 'ControlCommand6', 'Controller', 'ControllerGains', 'ControllerGains3', 'ControllerGains6', 'ControllerOptions', 'DEFAULT_CHARACTERISTIC_LENGTH', 'DEFAULT_PLANT_STEP', 'Decomposition', 'Decomposition3', 'Decomposition6', 'Environment', 'InitialPose', 'InitialPoseError', 'InitialPoseSettings', 'InputLimits', 'InverseType', 'MAX_JOINTS', 'METRIC_NAMES', 'MIN_JOINTS', 'Metrics', 'NullSpaceLaw', 'Obstacle', 'POSE_REGULARIZATION_ONSET', 'POSE_SINGULARITY_WARNING', 'PlanarPoseController', 'PlanarRobot', 'Plant', 'STATUS_FLAGS', 'SafeMode', 'SampledTrajectory', 'SecondaryTask', 'SecondaryTask3', 'SecondaryTask6', 'SimulationLog', 'SimulationSettings', 'SpatialPoseController', 'SpatialPositionController', 'SpatialRobot', 'TaskPath', 'TaskReference', 'TaskReference3', 'TaskReference6', 'Trajectory', 'Wall', 'Waypoints', 'as_array', 'batch_thread_count', 'compute_metrics', 'control_decimation', 'decompose', 'decompose_task3', 'decompose_task6', 'find_initial_pose', 'gains_problem', 'initial_pose', 'manipulability', 'manipulability_gradient', 'plant_step_count', 'simulate', 'torque_cost', 'torque_cost_gradient']
class InverseType:
    """
    Members:
    
      dynamically_consistent
    
      moore_penrose
    """
    __members__: typing.ClassVar[dict[str, InverseType]]
    dynamically_consistent: typing.ClassVar[InverseType]
    moore_penrose: typing.ClassVar[InverseType]
    @typing.overload
    def __eq__(self, other: InverseType) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: InverseType) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    @typing.overload
    def __eq__(self, other: NullSpaceLaw) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: NullSpaceLaw) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    @typing.overload
    def __eq__(self, other: SafeMode) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: SafeMode) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'input_limits') -> None:
        """
        Raises ValueError naming the field (`<name>.force`) and the value.
        """
    @property
    def acceleration(self) -> float:
        ...
    @acceleration.setter
    def acceleration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def force(self) -> float:
        ...
    @force.setter
    def force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def joint_angle(self) -> float:
        ...
    @joint_angle.setter
    def joint_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def joint_velocity(self) -> float:
        ...
    @joint_velocity.setter
    def joint_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def position(self) -> float:
        ...
    @position.setter
    def position(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity(self) -> float:
        ...
    @velocity.setter
    def velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ControllerGains:
    """
    Task gains (2x2) and kn (compiled). The keyword constructor does not validate: validate() or the controller does.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, kp: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kv: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kf: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kn: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def validate(self, name: str = 'gains') -> None:
        """
        Raises ValueError naming the gain, its value and why it is refused.
        """
    @property
    def kf(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @kf.setter
    def kf(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> None:
        ...
    @property
    def kn(self) -> float:
        ...
    @kn.setter
    def kn(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @kp.setter
    def kp(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> None:
        ...
    @property
    def kv(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @kv.setter
    def kv(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"]) -> None:
        ...
class SecondaryTask:
    """
    Secondary-task weights (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'secondary'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, w_tau: typing.SupportsFloat | typing.SupportsIndex, w_man: typing.SupportsFloat | typing.SupportsIndex, k_o: typing.SupportsFloat | typing.SupportsIndex, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def validate(self, name: str = 'secondary') -> None:
        """
        Raises ValueError naming the field (`<name>.w_man`) and the value.
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @force.setter
    def force(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def k_o(self) -> float:
        ...
    @k_o.setter
    def k_o(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_man(self) -> float:
        ...
    @w_man.setter
    def w_man(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def w_tau(self) -> float:
        ...
    @w_tau.setter
    def w_tau(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TaskReference:
    """
    Task reference at one instant (compiled).
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], velocity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], acceleration: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @acceleration.setter
    def acceleration(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @force.setter
    def force(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @velocity.setter
    def velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
class Wall:
    """
    Wall y > y_w touched at the TCP (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'wall'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, y: typing.SupportsFloat | typing.SupportsIndex, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, friction: typing.SupportsFloat | typing.SupportsIndex, v_eps: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def validate(self, name: str = 'wall') -> None:
        """
        Raises ValueError naming the field (`<name>.damping`) and the value.
        """
    @property
    def damping(self) -> float:
        ...
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def friction(self) -> float:
        ...
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stiffness(self) -> float:
        ...
    @stiffness.setter
    def stiffness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def v_eps(self) -> float:
        ...
    @v_eps.setter
    def v_eps(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Obstacle:
    """
    Circular bar (compiled). Default-construct, set the fields, validate(); the keyword constructor validates as 'obstacle'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius: typing.SupportsFloat | typing.SupportsIndex, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def validate(self, name: str = 'obstacle') -> None:
        """
        Raises ValueError naming the field (`<name>.radius`) and the value.
        """
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @center.setter
    def center(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def damping(self) -> float:
        ...
    @damping.setter
    def damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        ...
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stiffness(self) -> float:
        ...
    @stiffness.setter
    def stiffness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Environment:
    """
    Wall and bars (compiled).
    """
    def __init__(self, has_wall: bool, wall: Wall, obstacles: collections.abc.Sequence[Obstacle]) -> None:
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
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, x_start: typing.SupportsFloat | typing.SupportsIndex, x_end: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex, ramp_time: typing.SupportsFloat | typing.SupportsIndex, wait: typing.SupportsFloat | typing.SupportsIndex, hold: typing.SupportsFloat | typing.SupportsIndex, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def distance(self) -> float:
        """
        |x_end - x_start| (m).
        """
    def duration(self) -> float:
        """
        wait + travel_time() + hold (s).
        """
    def reference(self, t: typing.SupportsFloat | typing.SupportsIndex) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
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
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @force.setter
    def force(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def hold(self) -> float:
        ...
    @hold.setter
    def hold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ramp_time(self) -> float:
        ...
    @ramp_time.setter
    def ramp_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        ...
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wait(self) -> float:
        ...
    @wait.setter
    def wait(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_end(self) -> float:
        ...
    @x_end.setter
    def x_end(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def x_start(self) -> float:
        ...
    @x_start.setter
    def x_start(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def y(self) -> float:
        ...
    @y.setter
    def y(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Waypoints:
    """
    Polyline through points, each segment rest-to-rest with the line's time law (compiled, planar). Default-construct, set the fields, validate(); the keyword constructor validates as 'path'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, points: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"], speed: typing.SupportsFloat | typing.SupportsIndex, ramp_time: typing.SupportsFloat | typing.SupportsIndex, wait: typing.SupportsFloat | typing.SupportsIndex, hold: typing.SupportsFloat | typing.SupportsIndex, dwell: typing.SupportsFloat | typing.SupportsIndex, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def duration(self) -> float:
        """
        wait + travel_time() + hold (s).
        """
    def reference(self, t: typing.SupportsFloat | typing.SupportsIndex) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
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
    def dwell(self) -> float:
        ...
    @dwell.setter
    def dwell(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @force.setter
    def force(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def hold(self) -> float:
        ...
    @hold.setter
    def hold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def points(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) points (m).
        """
    @points.setter
    def points(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"]) -> None:
        ...
    @property
    def ramp_time(self) -> float:
        ...
    @ramp_time.setter
    def ramp_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        ...
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wait(self) -> float:
        ...
    @wait.setter
    def wait(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SampledTrajectory:
    """
    Reference sampled at times, interpolated (compiled, planar): quintic or cubic Hermite, or a C2 spline clamped at rest. The keyword constructor validates as 'path'.
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, times: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], positions: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"], velocities: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"] | None = None, accelerations: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"] | None = None, forces: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 2]"] | None = None, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"] = ...) -> None:
        ...
    def duration(self) -> float:
        """
        The last time (s).
        """
    def reference(self, t: typing.SupportsFloat | typing.SupportsIndex) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The first position (m).
        """
    def validate(self, name: str = 'path') -> None:
        """
        Raises ValueError naming the field (`<name>.times[3]`) and the value.
        """
    @property
    def accelerations(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"] | None:
        """
        (K, 2) accelerations (m/s^2) or None.
        """
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        """
        The constant desired force without forces (N).
        """
    @property
    def forces(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"] | None:
        """
        (K, 2) desired forces (N) or None.
        """
    @property
    def interpolation(self) -> str:
        """
        'quintic', 'cubic' or 'spline'.
        """
    @property
    def positions(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        """
        (K, 2) positions (m).
        """
    @property
    def times(self) -> list[float]:
        """
        (K,) times (s).
        """
    @property
    def velocities(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"] | None:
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
    def reference(self, t: typing.SupportsFloat | typing.SupportsIndex) -> TaskReference:
        """
        The TaskReference at time t (s).
        """
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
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
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'settings') -> None:
        """
        Raises ValueError naming the field (`<name>.duration`) and the value.
        """
    @property
    def control_period(self) -> float:
        ...
    @control_period.setter
    def control_period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def duration(self) -> float:
        ...
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_joint_speed(self) -> float:
        ...
    @max_joint_speed.setter
    def max_joint_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def metrics_start(self) -> float:
        ...
    @metrics_start.setter
    def metrics_start(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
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
    def __init__(self) -> None:
        ...
    def validate(self, name: str = 'initial') -> None:
        """
        Raises ValueError naming the field (`<name>.gain`) and the value.
        """
    @property
    def gain(self) -> float:
        ...
    @gain.setter
    def gain(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_iterations(self) -> int:
        ...
    @max_iterations.setter
    def max_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        ...
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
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
    @typing.overload
    def __eq__(self, other: BatchStatus) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: BatchStatus) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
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
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, n]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, n]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, n]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def dof(self) -> int:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class SpatialRobot:
    """
    Spatial serial arm of revolute joints from a URDF-like table (compiled; 1 to MAX_JOINTS joints). Use nsforce.SpatialRobot.
    """
    @staticmethod
    def panda(gravity: numpy.typing.ArrayLike) -> SpatialRobot:
        ...
    def __init__(self, origin_xyz: numpy.typing.ArrayLike, origin_rpy: numpy.typing.ArrayLike, axis: numpy.typing.ArrayLike, mass: numpy.typing.ArrayLike, com: numpy.typing.ArrayLike, inertia: numpy.typing.ArrayLike, tcp_xyz: numpy.typing.ArrayLike, tcp_rpy: numpy.typing.ArrayLike, gravity: numpy.typing.ArrayLike, lower_limits: numpy.typing.ArrayLike = None, upper_limits: numpy.typing.ArrayLike = None, torque_limits: numpy.typing.ArrayLike = None) -> None:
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
class Decomposition:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def task_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def task_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
class ControlCommand:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def status(self) -> int:
        ...
    @property
    def task_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def task_conditioning(self) -> float:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class ControllerOptions:
    """
    Controller options (compiled) for an arm of `joints` joints; the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self, joints: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def validate(self, name: str = '') -> None:
        """
        Raises ValueError naming the field (bare by default: `torque_limit[2]`) and the value.
        """
    @property
    def control_period(self) -> float:
        ...
    @control_period.setter
    def control_period(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_cycles(self) -> int:
        ...
    @hold_cycles.setter
    def hold_cycles(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @posture.setter
    def posture(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def posture_damping(self) -> float:
        ...
    @posture_damping.setter
    def posture_damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def posture_stiffness(self) -> float:
        ...
    @posture_stiffness.setter
    def posture_stiffness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def regularization_onset(self) -> float:
        ...
    @regularization_onset.setter
    def regularization_onset(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def safe_damping(self) -> float:
        ...
    @safe_damping.setter
    def safe_damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def singularity_warning(self) -> float:
        ...
    @singularity_warning.setter
    def singularity_warning(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg1: numpy.typing.ArrayLike) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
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
    def desired_null_space_acceleration(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def desired_null_space_velocity(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike, count: typing.SupportsInt) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    def reset(self, applied_torque: numpy.typing.ArrayLike) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand:
        ...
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
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def obstacle_contact(self) -> bool:
        ...
    @property
    def obstacle_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def obstacle_forces(self) -> numpy.typing.NDArray[numpy.float64]:
        ...
    @property
    def tcp_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def wall_contact(self) -> bool:
        ...
class Plant:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    def contacts(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> ContactForces:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], int]:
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
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def manipulability(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def obstacle_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def plant_steps(self) -> int:
        ...
    @property
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def status(self) -> typing.Annotated[numpy.typing.NDArray[numpy.uint32], "[m, 1]"]:
        ...
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class BatchResults:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog:
        """
        The log of job `index` (a view kept alive by these results).
        """
    @property
    def end_time(self) -> numpy.typing.NDArray[numpy.float64]:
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
    def metrics(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        (K, 11) float64 in the order of METRIC_NAMES (stable as 0/1); NaN for failed jobs.
        """
    @property
    def plant_steps(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        (K,) uint64: plant steps taken.
        """
    @property
    def samples(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        (K,) uint64: controller samples logged.
        """
    @property
    def status(self) -> numpy.typing.NDArray[numpy.uint8]:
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
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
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
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike, count: typing.SupportsInt) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Any) -> None:
        ...
    def set_gains(self, gains: ControllerGains3) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        ...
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
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike, count: typing.SupportsInt) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Any) -> None:
        ...
    def set_gains(self, gains: ControllerGains3) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference3, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        ...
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
    def timed_steps(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference6, measured_force: numpy.typing.ArrayLike, count: typing.SupportsInt) -> float:
        """
        step() `count` times in C++ on the same input (converted once, outside the timed loop); returns the seconds they took: the C++ step's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Any) -> None:
        ...
    def set_gains(self, gains: ControllerGains6) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference6, measured_force: numpy.typing.ArrayLike) -> ControlCommand6:
        ...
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
def as_array(name: str, value: typing.Any, shape: typing.Any, finite: bool = True) -> typing.Any:
    """
    `value` as a C-contiguous float64 array of `shape`. Raises TypeError for values that are not real numeric arrays (str, None, objects, complex, booleans) and ValueError for a ragged or other shape or, with `finite`, a non-finite entry; each message names `name`.
    """
def batch_thread_count(requested: typing.SupportsInt | typing.SupportsIndex, jobs: typing.SupportsInt | typing.SupportsIndex) -> int:
    ...
def compute_metrics(log: SimulationLog, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
def control_decimation(control_period: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> int:
    ...
def decompose(robot: PlanarRobot, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition, int]:
    """
    Returns (decomposition, status bits).
    """
def find_initial_pose(robot: PlanarRobot, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: numpy.typing.ArrayLike, settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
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
def initial_pose(robot: PlanarRobot, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: numpy.typing.ArrayLike, settings: InitialPoseSettings) -> InitialPose:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
def manipulability(robot: PlanarRobot, q: numpy.typing.ArrayLike) -> float:
    ...
def manipulability_gradient(robot: PlanarRobot, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    ...
def plant_step_count(duration: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> int:
    ...
def simulate(controller: Controller, plant: Plant, path: Trajectory, q0: numpy.typing.ArrayLike, dq0: numpy.typing.ArrayLike, settings: SimulationSettings) -> SimulationLog:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
def torque_cost(robot: PlanarRobot, q: numpy.typing.ArrayLike, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
def torque_cost_gradient(robot: PlanarRobot, q: numpy.typing.ArrayLike, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    ...
DEFAULT_PLANT_STEP: float = 0.0001
MAX_JOINTS: int = 7
METRIC_NAMES: tuple = ('tangential_error_rms_mm', 'tangential_error_max_mm', 'force_error_rms_n', 'force_error_max_n', 'obstacle_force_peak_n', 'obstacle_force_mean_contact_n', 'contact_time_s', 'wall_contact_lost_s', 'null_space_error_rms', 'min_manipulability', 'stable')
MIN_JOINTS: int = 3
STATUS_FLAGS: tuple = (('ok', 0), ('invalid_input', 1), ('near_singular', 2), ('saturated', 4), ('factorization_failed', 8))
__version__: str = '0.1.0'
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
DEFAULT_CHARACTERISTIC_LENGTH: float = 0.1
POSE_REGULARIZATION_ONSET: float = 0.003
POSE_SINGULARITY_WARNING: float = 0.005
