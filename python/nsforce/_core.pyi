# Type stubs of the compiled module nsforce._core (generated; do not edit by hand).
# Regenerate after changing cpp/bindings/ (tests/python/test_stubs.py fails when this is stale):
#   pybind11-stubgen nsforce._core -o /tmp/stubs --numpy-array-use-type-var
#   sed -E 's/(\b(q|dq|tau|measured_force): )typing\.Any/\1numpy.typing.ArrayLike/g' \
#       /tmp/stubs/nsforce/_core.pyi > python/nsforce/_core.pyi   (then restore this header)
"""
Compiled core of nsforce (C++17, Eigen). Use the public names of the nsforce package; the classes here are instantiated per number of joints (suffix 3..7).
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BatchJobs3', 'BatchJobs4', 'BatchJobs5', 'BatchJobs6', 'BatchJobs7', 'BatchResults3', 'BatchResults4', 'BatchResults5', 'BatchResults6', 'BatchResults7', 'BatchStatus', 'ContactForces3', 'ContactForces4', 'ContactForces5', 'ContactForces6', 'ContactForces7', 'ControlCommand3', 'ControlCommand4', 'ControlCommand5', 'ControlCommand6', 'ControlCommand7', 'Controller3', 'Controller4', 'Controller5', 'Controller6', 'Controller7', 'ControllerGains', 'ControllerOptions3', 'ControllerOptions4', 'ControllerOptions5', 'ControllerOptions6', 'ControllerOptions7', 'DEFAULT_PLANT_STEP', 'Decomposition3', 'Decomposition4', 'Decomposition5', 'Decomposition6', 'Decomposition7', 'Environment', 'InitialPose3', 'InitialPose4', 'InitialPose5', 'InitialPose6', 'InitialPose7', 'InitialPoseError', 'InitialPoseSettings', 'InputLimits', 'InverseType', 'MAX_JOINTS', 'METRIC_NAMES', 'MIN_JOINTS', 'Metrics', 'NullSpaceLaw', 'Obstacle', 'PlanarRobot3', 'PlanarRobot4', 'PlanarRobot5', 'PlanarRobot6', 'PlanarRobot7', 'Plant3', 'Plant4', 'Plant5', 'Plant6', 'Plant7', 'STATUS_FLAGS', 'SafeMode', 'SampledTrajectory', 'SecondaryTask', 'SimulationLog3', 'SimulationLog4', 'SimulationLog5', 'SimulationLog6', 'SimulationLog7', 'SimulationSettings', 'TaskPath', 'TaskReference', 'Trajectory', 'Wall', 'Waypoints', 'as_array', 'batch_thread_count', 'compute_metrics', 'control_decimation', 'decompose', 'find_initial_pose', 'gains_problem', 'initial_pose', 'manipulability', 'manipulability_gradient', 'plant_step_count', 'simulate', 'torque_cost', 'torque_cost_gradient']
class PlanarRobot3:
    """
    Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.
    """
    dof: typing.ClassVar[int] = 3
    def __init__(self, lengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], masses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], com_distances: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], inertias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 3]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class PlanarRobot4:
    """
    Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.
    """
    dof: typing.ClassVar[int] = 4
    def __init__(self, lengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], masses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], com_distances: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], inertias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 4]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 4]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 4]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
class PlanarRobot5:
    """
    Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.
    """
    dof: typing.ClassVar[int] = 5
    def __init__(self, lengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], masses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], com_distances: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], inertias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 5]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 5]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 5]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
class PlanarRobot6:
    """
    Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.
    """
    dof: typing.ClassVar[int] = 6
    def __init__(self, lengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], masses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], com_distances: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], inertias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 6]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class PlanarRobot7:
    """
    Planar serial arm (compiled, fixed number of joints). Use nsforce.PlanarRobot.
    """
    dof: typing.ClassVar[int] = 7
    def __init__(self, lengths: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], masses: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], com_distances: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], inertias: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], gravity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def coriolis_matrix(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    def forward_dynamics(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def gravity_torque(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def jacobian(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 7]"]:
        ...
    def jacobian_derivatives(self, q: numpy.typing.ArrayLike) -> numpy.typing.NDArray[numpy.float64]:
        ...
    def jacobian_dot(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 7]"]:
        ...
    def joint_positions(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[8, 2]"]:
        ...
    def kinetic_energy(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike) -> float:
        ...
    def mass_matrix(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    def point_jacobian(self, q: numpy.typing.ArrayLike, link: typing.SupportsInt | typing.SupportsIndex, distance: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 7]"]:
        ...
    def potential_energy(self, q: numpy.typing.ArrayLike) -> float:
        ...
    def tcp_position(self, q: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def com_distances(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def inertias(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def lengths(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def masses(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class Decomposition3:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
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
class Decomposition4:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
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
class Decomposition5:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 5]"]:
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
class Decomposition6:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 6]"]:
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
class Decomposition7:
    """
    Task / null-space decomposition at one state. Use nsforce.decompose.
    """
    @property
    def inverse(self) -> str:
        ...
    @property
    def jbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 2]"]:
        ...
    @property
    def jbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 2]"]:
        ...
    @property
    def mass_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def mass_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def nbar(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def nbar_dot(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def null_space_inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
        ...
    @property
    def null_space_inertia_inverse(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 7]"]:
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
class ControlCommand3:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class ControllerOptions3:
    """
    Controller options (compiled); the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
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
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @posture.setter
    def posture(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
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
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class Controller3:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot3, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions3) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def desired_null_space_velocity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand3:
        ...
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions3:
        ...
    @property
    def robot(self) -> PlanarRobot3:
        ...
    @property
    def secondary(self) -> SecondaryTask:
        ...
class ControlCommand4:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
class ControllerOptions4:
    """
    Controller options (compiled); the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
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
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @posture.setter
    def posture(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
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
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
class Controller4:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot4, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions4) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def desired_null_space_velocity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand4:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand4:
        ...
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions4:
        ...
    @property
    def robot(self) -> PlanarRobot4:
        ...
    @property
    def secondary(self) -> SecondaryTask:
        ...
class ControlCommand5:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
class ControllerOptions5:
    """
    Controller options (compiled); the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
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
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @posture.setter
    def posture(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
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
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
class Controller5:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot5, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions5) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    def desired_null_space_velocity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand5:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand5:
        ...
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions5:
        ...
    @property
    def robot(self) -> PlanarRobot5:
        ...
    @property
    def secondary(self) -> SecondaryTask:
        ...
class ControlCommand6:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class ControllerOptions6:
    """
    Controller options (compiled); the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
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
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @posture.setter
    def posture(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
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
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
        ...
class Controller6:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot6, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions6) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    def desired_null_space_velocity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand6:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand6:
        ...
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions6:
        ...
    @property
    def robot(self) -> PlanarRobot6:
        ...
    @property
    def secondary(self) -> SecondaryTask:
        ...
class ControlCommand7:
    """
    Result of one controller step: torque (n,) N m and status bits.
    """
    @property
    def manipulability(self) -> float:
        ...
    @property
    def null_space_acceleration(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def null_space_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @property
    def null_space_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
class ControllerOptions7:
    """
    Controller options (compiled); the controller validates them.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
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
    def posture(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @posture.setter
    def posture(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> None:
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
    def torque_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @torque_limit.setter
    def torque_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> None:
        ...
    @property
    def torque_rate_limit(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    @torque_rate_limit.setter
    def torque_rate_limit(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> None:
        ...
class Controller7:
    """
    The paper's controller (compiled). Use nsforce.Controller.
    """
    def __init__(self, robot: PlanarRobot7, gains: ControllerGains, secondary: SecondaryTask, options: ControllerOptions7) -> None:
        """
        Validates the gains ('gains'), the secondary task ('secondary') and the options (bare field names).
        """
    def desired_null_space_acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def desired_null_space_velocity(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def noop_step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand7:
        """
        Does nothing, with step's signature and return type: the binding's own cost, for benchmarks.
        """
    def reset(self, applied_torque: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> None:
        ...
    def set_gains(self, gains: ControllerGains) -> int:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, reference: TaskReference, measured_force: numpy.typing.ArrayLike) -> ControlCommand7:
        ...
    @property
    def gains(self) -> ControllerGains:
        ...
    @property
    def options(self) -> ControllerOptions7:
        ...
    @property
    def robot(self) -> PlanarRobot7:
        ...
    @property
    def secondary(self) -> SecondaryTask:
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
class ContactForces3:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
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
class Plant3:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot3, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> ContactForces3:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
        ...
class ContactForces4:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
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
class Plant4:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot4, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> ContactForces4:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
        ...
class ContactForces5:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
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
class Plant5:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot5, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> ContactForces5:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
        ...
class ContactForces6:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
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
class Plant6:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot6, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> ContactForces6:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
        ...
class ContactForces7:
    """
    Contact forces at one state.
    """
    @property
    def joint_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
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
class Plant7:
    """
    RK4 plant (compiled).
    """
    def __init__(self, robot: PlanarRobot7, environment: Environment, dt: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Validates dt ('dt').
        """
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> ContactForces7:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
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
class SimulationLog3:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 3]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
class SimulationLog4:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 4]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 4]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 4]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
class SimulationLog5:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 5]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 5]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 5]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
class SimulationLog6:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 6]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
class SimulationLog7:
    """
    Closed-loop log (compiled).
    """
    @property
    def diverged(self) -> bool:
        ...
    @property
    def dq(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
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
    def torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 7]"]:
        ...
    @property
    def x(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
        ...
    @property
    def x_desired(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 2]"]:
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
class InitialPose3:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        ...
class InitialPose4:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        ...
class InitialPose5:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        ...
class InitialPose6:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
        ...
class InitialPose7:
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
    def q(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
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
class BatchResults3:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog3:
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
class BatchJobs3:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller3, plant: Plant3, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults3:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
class BatchResults4:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog4:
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
class BatchJobs4:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller4, plant: Plant4, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults4:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
class BatchResults5:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog5:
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
class BatchJobs5:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller5, plant: Plant5, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults5:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
class BatchResults6:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog6:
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
class BatchJobs6:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller6, plant: Plant6, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults6:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
class BatchResults7:
    """
    Results of BatchJobs.run (compiled): one entry per job, in job order.
    """
    def __len__(self) -> int:
        ...
    def log(self, index: typing.SupportsInt | typing.SupportsIndex) -> SimulationLog7:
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
class BatchJobs7:
    """
    A list of closed-loop runs for the thread pool (compiled).
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        ...
    def add(self, controller: Controller7, plant: Plant7, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], settings: SimulationSettings) -> None:
        """
        Appends a job (copies of everything); raises ValueError for an invalid path or settings.
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults7:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
def as_array(name: str, value: typing.Any, shape: typing.Any, finite: bool = True) -> typing.Any:
    """
    `value` as a C-contiguous float64 array of `shape`. Raises TypeError for values that are not real numeric arrays (str, None, objects, complex, booleans) and ValueError for a ragged or other shape or, with `finite`, a non-finite entry; each message names `name`.
    """
def batch_thread_count(requested: typing.SupportsInt | typing.SupportsIndex, jobs: typing.SupportsInt | typing.SupportsIndex) -> int:
    ...
@typing.overload
def compute_metrics(log: SimulationLog3, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
@typing.overload
def compute_metrics(log: SimulationLog4, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
@typing.overload
def compute_metrics(log: SimulationLog5, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
@typing.overload
def compute_metrics(log: SimulationLog6, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
@typing.overload
def compute_metrics(log: SimulationLog7, path: Trajectory, settings: SimulationSettings) -> Metrics:
    """
    The metrics of a log over t >= settings.metrics_start.
    """
def control_decimation(control_period: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> int:
    ...
@typing.overload
def decompose(robot: PlanarRobot3, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition3, int]:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose(robot: PlanarRobot4, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition4, int]:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose(robot: PlanarRobot5, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition5, int]:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose(robot: PlanarRobot6, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition6, int]:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def decompose(robot: PlanarRobot7, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, dynamically_consistent: bool) -> tuple[Decomposition7, int]:
    """
    Returns (decomposition, status bits).
    """
@typing.overload
def find_initial_pose(robot: PlanarRobot3, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
@typing.overload
def find_initial_pose(robot: PlanarRobot4, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
@typing.overload
def find_initial_pose(robot: PlanarRobot5, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
@typing.overload
def find_initial_pose(robot: PlanarRobot6, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
@typing.overload
def find_initial_pose(robot: PlanarRobot7, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], settings: InitialPoseSettings) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
    """
    initial_pose(...).q; raises InitialPoseError when it fails.
    """
def gains_problem(gains: ControllerGains) -> typing.Any:
    """
    The check of Controller.set_gains (no value in the message), or None for valid gains.
    """
@typing.overload
def initial_pose(robot: PlanarRobot3, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], settings: InitialPoseSettings) -> InitialPose3:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
@typing.overload
def initial_pose(robot: PlanarRobot4, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], settings: InitialPoseSettings) -> InitialPose4:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
@typing.overload
def initial_pose(robot: PlanarRobot5, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], settings: InitialPoseSettings) -> InitialPose5:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
@typing.overload
def initial_pose(robot: PlanarRobot6, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], settings: InitialPoseSettings) -> InitialPose6:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
@typing.overload
def initial_pose(robot: PlanarRobot7, secondary: SecondaryTask, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], settings: InitialPoseSettings) -> InitialPose7:
    """
    The pose on `target` at the optimum of the secondary task, searched from `seed`; reports failure in the result. Raises ValueError for invalid secondary or settings.
    """
@typing.overload
def manipulability(robot: PlanarRobot3, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> float:
    ...
@typing.overload
def manipulability(robot: PlanarRobot4, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> float:
    ...
@typing.overload
def manipulability(robot: PlanarRobot5, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> float:
    ...
@typing.overload
def manipulability(robot: PlanarRobot6, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> float:
    ...
@typing.overload
def manipulability(robot: PlanarRobot7, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> float:
    ...
@typing.overload
def manipulability_gradient(robot: PlanarRobot3, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
@typing.overload
def manipulability_gradient(robot: PlanarRobot4, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    ...
@typing.overload
def manipulability_gradient(robot: PlanarRobot5, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
    ...
@typing.overload
def manipulability_gradient(robot: PlanarRobot6, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    ...
@typing.overload
def manipulability_gradient(robot: PlanarRobot7, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
    ...
def plant_step_count(duration: typing.SupportsFloat | typing.SupportsIndex, dt: typing.SupportsFloat | typing.SupportsIndex) -> int:
    ...
@typing.overload
def simulate(controller: Controller3, plant: Plant3, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], settings: SimulationSettings) -> SimulationLog3:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
@typing.overload
def simulate(controller: Controller4, plant: Plant4, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], settings: SimulationSettings) -> SimulationLog4:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
@typing.overload
def simulate(controller: Controller5, plant: Plant5, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], settings: SimulationSettings) -> SimulationLog5:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
@typing.overload
def simulate(controller: Controller6, plant: Plant6, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], settings: SimulationSettings) -> SimulationLog6:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
@typing.overload
def simulate(controller: Controller7, plant: Plant7, path: Trajectory, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], settings: SimulationSettings) -> SimulationLog7:
    """
    Runs the closed loop on copies of the controller and the plant (GIL released); raises ValueError for an invalid path ('path') or settings ('settings').
    """
@typing.overload
def torque_cost(robot: PlanarRobot3, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
@typing.overload
def torque_cost(robot: PlanarRobot4, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
@typing.overload
def torque_cost(robot: PlanarRobot5, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
@typing.overload
def torque_cost(robot: PlanarRobot6, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
@typing.overload
def torque_cost(robot: PlanarRobot7, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> float:
    ...
@typing.overload
def torque_cost_gradient(robot: PlanarRobot3, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
    ...
@typing.overload
def torque_cost_gradient(robot: PlanarRobot4, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
    ...
@typing.overload
def torque_cost_gradient(robot: PlanarRobot5, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
    ...
@typing.overload
def torque_cost_gradient(robot: PlanarRobot6, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"]:
    ...
@typing.overload
def torque_cost_gradient(robot: PlanarRobot7, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
    ...
DEFAULT_PLANT_STEP: float = 0.0001
MAX_JOINTS: int = 7
METRIC_NAMES: tuple = ('tangential_error_rms_mm', 'tangential_error_max_mm', 'force_error_rms_n', 'force_error_max_n', 'obstacle_force_peak_n', 'obstacle_force_mean_contact_n', 'contact_time_s', 'wall_contact_lost_s', 'null_space_error_rms', 'min_manipulability', 'stable')
MIN_JOINTS: int = 3
STATUS_FLAGS: tuple = (('ok', 0), ('invalid_input', 1), ('near_singular', 2), ('saturated', 4), ('factorization_failed', 8))
__version__: str = '0.1.0'
