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
__all__: list[str] = ['BATCH_METRIC_NAMES', 'BatchJobs3', 'BatchJobs4', 'BatchJobs5', 'BatchJobs6', 'BatchJobs7', 'BatchResults3', 'BatchResults4', 'BatchResults5', 'BatchResults6', 'BatchResults7', 'ContactForces3', 'ContactForces4', 'ContactForces5', 'ContactForces6', 'ContactForces7', 'ControlCommand3', 'ControlCommand4', 'ControlCommand5', 'ControlCommand6', 'ControlCommand7', 'Controller3', 'Controller4', 'Controller5', 'Controller6', 'Controller7', 'ControllerGains', 'ControllerOptions3', 'ControllerOptions4', 'ControllerOptions5', 'ControllerOptions6', 'ControllerOptions7', 'Decomposition3', 'Decomposition4', 'Decomposition5', 'Decomposition6', 'Decomposition7', 'Environment', 'InputLimits', 'InverseType', 'MAX_JOINTS', 'MIN_JOINTS', 'NullSpaceLaw', 'Obstacle', 'Path', 'PlanarRobot3', 'PlanarRobot4', 'PlanarRobot5', 'PlanarRobot6', 'PlanarRobot7', 'Plant3', 'Plant4', 'Plant5', 'Plant6', 'Plant7', 'SafeMode', 'SecondaryTask', 'SimulationLog3', 'SimulationLog4', 'SimulationLog5', 'SimulationLog6', 'SimulationLog7', 'TaskReference', 'Wall', 'batch_thread_count', 'compute_metrics', 'control_decimation', 'decompose', 'gains_problem', 'initial_pose', 'manipulability', 'manipulability_gradient', 'plant_step_count', 'simulate', 'torque_cost', 'torque_cost_gradient']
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
    Task gains (2x2) and kn (compiled).
    """
    def __init__(self, kp: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kv: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kf: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 2]"], kn: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kf(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def kn(self) -> float:
        ...
    @property
    def kp(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def kv(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
class SecondaryTask:
    """
    Secondary-task weights (compiled).
    """
    def __init__(self, w_tau: typing.SupportsFloat | typing.SupportsIndex, w_man: typing.SupportsFloat | typing.SupportsIndex, k_o: typing.SupportsFloat | typing.SupportsIndex, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def k_o(self) -> float:
        ...
    @property
    def w_man(self) -> float:
        ...
    @property
    def w_tau(self) -> float:
        ...
class TaskReference:
    """
    Task reference at one instant (compiled).
    """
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
    Controller options (compiled); validated by the controller.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
        ...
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
        ...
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
    Controller options (compiled); validated by the controller.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
        ...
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
        ...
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
    Controller options (compiled); validated by the controller.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
        ...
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
        ...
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
    Controller options (compiled); validated by the controller.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
        ...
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
        ...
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
    Controller options (compiled); validated by the controller.
    """
    input_limits: InputLimits
    inverse: InverseType
    null_space_law: NullSpaceLaw
    safe_mode: SafeMode
    def __init__(self) -> None:
        ...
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
        ...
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
    Wall y > y_w touched at the TCP (compiled).
    """
    def __init__(self, y: typing.SupportsFloat | typing.SupportsIndex, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex, friction: typing.SupportsFloat | typing.SupportsIndex, v_eps: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def damping(self) -> float:
        ...
    @property
    def friction(self) -> float:
        ...
    @property
    def stiffness(self) -> float:
        ...
    @property
    def v_eps(self) -> float:
        ...
    @property
    def y(self) -> float:
        ...
class Obstacle:
    """
    Circular bar (compiled).
    """
    def __init__(self, center: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], radius: typing.SupportsFloat | typing.SupportsIndex, stiffness: typing.SupportsFloat | typing.SupportsIndex, damping: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def damping(self) -> float:
        ...
    @property
    def radius(self) -> float:
        ...
    @property
    def stiffness(self) -> float:
        ...
class Environment:
    """
    Wall and bars (compiled).
    """
    def __init__(self, has_wall: bool, wall: Wall, obstacles: collections.abc.Sequence[Obstacle]) -> None:
        ...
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
        ...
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
        ...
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
        ...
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
        ...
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
        ...
    def acceleration(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"]:
        ...
    def contacts(self, q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"]) -> ContactForces7:
        ...
    def step(self, q: numpy.typing.ArrayLike, dq: numpy.typing.ArrayLike, tau: numpy.typing.ArrayLike) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], int]:
        ...
    @property
    def dt(self) -> float:
        ...
class Path:
    """
    Rest-to-rest path along x (compiled).
    """
    def __init__(self, x_start: typing.SupportsFloat | typing.SupportsIndex, x_end: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, speed: typing.SupportsFloat | typing.SupportsIndex, ramp_time: typing.SupportsFloat | typing.SupportsIndex, wait: typing.SupportsFloat | typing.SupportsIndex, hold: typing.SupportsFloat | typing.SupportsIndex, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"]) -> None:
        ...
    def duration(self) -> float:
        ...
    def reference(self, t: typing.SupportsFloat | typing.SupportsIndex) -> TaskReference:
        ...
    def travel_time(self) -> float:
        ...
    @property
    def force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 1]"]:
        ...
    @property
    def hold(self) -> float:
        ...
    @property
    def ramp_time(self) -> float:
        ...
    @property
    def speed(self) -> float:
        ...
    @property
    def wait(self) -> float:
        ...
    @property
    def x_end(self) -> float:
        ...
    @property
    def x_start(self) -> float:
        ...
    @property
    def y(self) -> float:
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
    def add(self, controller: Controller3, plant: Plant3, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex, control_period: typing.SupportsFloat | typing.SupportsIndex, metrics_start: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a job; the controller and the plant are copied (use fresh ones).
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
    def add(self, controller: Controller4, plant: Plant4, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex, control_period: typing.SupportsFloat | typing.SupportsIndex, metrics_start: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a job; the controller and the plant are copied (use fresh ones).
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
    def add(self, controller: Controller5, plant: Plant5, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex, control_period: typing.SupportsFloat | typing.SupportsIndex, metrics_start: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a job; the controller and the plant are copied (use fresh ones).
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
    def add(self, controller: Controller6, plant: Plant6, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex, control_period: typing.SupportsFloat | typing.SupportsIndex, metrics_start: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a job; the controller and the plant are copied (use fresh ones).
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
    def add(self, controller: Controller7, plant: Plant7, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex, control_period: typing.SupportsFloat | typing.SupportsIndex, metrics_start: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Appends a job; the controller and the plant are copied (use fresh ones).
        """
    def run(self, threads: typing.SupportsInt | typing.SupportsIndex, keep_logs: bool) -> BatchResults7:
        """
        Runs every job on `threads` threads (0 = all hardware threads) with the GIL released; the jobs are not modified, so running again gives the same results.
        """
def batch_thread_count(requested: typing.SupportsInt | typing.SupportsIndex, jobs: typing.SupportsInt | typing.SupportsIndex) -> int:
    ...
@typing.overload
def compute_metrics(log: SimulationLog3, path: Path, control_period: typing.SupportsFloat | typing.SupportsIndex, start: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    ...
@typing.overload
def compute_metrics(log: SimulationLog4, path: Path, control_period: typing.SupportsFloat | typing.SupportsIndex, start: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    ...
@typing.overload
def compute_metrics(log: SimulationLog5, path: Path, control_period: typing.SupportsFloat | typing.SupportsIndex, start: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    ...
@typing.overload
def compute_metrics(log: SimulationLog6, path: Path, control_period: typing.SupportsFloat | typing.SupportsIndex, start: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    ...
@typing.overload
def compute_metrics(log: SimulationLog7, path: Path, control_period: typing.SupportsFloat | typing.SupportsIndex, start: typing.SupportsFloat | typing.SupportsIndex) -> dict:
    ...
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
def gains_problem(arg0: ControllerGains) -> typing.Any:
    ...
@typing.overload
def initial_pose(controller: Controller3, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], gain: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], bool, int, float, float, str]:
    ...
@typing.overload
def initial_pose(controller: Controller4, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], gain: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"], bool, int, float, float, str]:
    ...
@typing.overload
def initial_pose(controller: Controller5, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], gain: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"], bool, int, float, float, str]:
    ...
@typing.overload
def initial_pose(controller: Controller6, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], gain: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[6, 1]"], bool, int, float, float, str]:
    ...
@typing.overload
def initial_pose(controller: Controller7, target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[2, 1]"], seed: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], gain: typing.SupportsFloat | typing.SupportsIndex, tolerance: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[7, 1]"], bool, int, float, float, str]:
    ...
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
def simulate(controller: Controller3, plant: Plant3, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex) -> SimulationLog3:
    ...
@typing.overload
def simulate(controller: Controller4, plant: Plant4, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex) -> SimulationLog4:
    ...
@typing.overload
def simulate(controller: Controller5, plant: Plant5, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex) -> SimulationLog5:
    ...
@typing.overload
def simulate(controller: Controller6, plant: Plant6, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[6, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex) -> SimulationLog6:
    ...
@typing.overload
def simulate(controller: Controller7, plant: Plant7, path: Path, q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], dq0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], duration: typing.SupportsFloat | typing.SupportsIndex, control_decimation: typing.SupportsInt | typing.SupportsIndex, max_joint_speed: typing.SupportsFloat | typing.SupportsIndex) -> SimulationLog7:
    ...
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
BATCH_METRIC_NAMES: tuple = ('tangential_error_rms_mm', 'tangential_error_max_mm', 'force_error_rms_n', 'force_error_max_n', 'obstacle_force_peak_n', 'obstacle_force_mean_contact_n', 'contact_time_s', 'wall_contact_lost_s', 'null_space_error_rms', 'min_manipulability', 'stable')
MAX_JOINTS: int = 7
MIN_JOINTS: int = 3
__version__: str = '0.1.0'
