"""The spatial serial arm (``nsforce.SpatialRobot``): URDF-like chains of revolute joints, in C++.

Conventions (``docs/spatial.md#conventions``): world z up; joint ``i``'s frame is the previous one
moved by ``origin_xyz[i]``, rotated by ``Rz(yaw) Ry(pitch) Rx(roll)`` of ``origin_rpy[i]`` and
then by ``q[i]`` about ``axis[i]``; link ``i`` moves with joint ``i``. The Jacobian's rows are the
TCP origin's linear and angular velocity along the world axes (Pinocchio's LOCAL_WORLD_ALIGNED).
"""

from __future__ import annotations

from os import PathLike
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from nsforce import _core
from nsforce._mujoco_model import mujoco_table
from nsforce._validation import FloatArray, as_array, vector_length

if TYPE_CHECKING:
    import mujoco

_REVOLUTE_AXES = {
    "JointModelRX": (1.0, 0.0, 0.0),
    "JointModelRY": (0.0, 1.0, 0.0),
    "JointModelRZ": (0.0, 0.0, 1.0),
}
_CONTINUOUS_AXES = {
    "JointModelRUBX": (1.0, 0.0, 0.0),
    "JointModelRUBY": (0.0, 1.0, 0.0),
    "JointModelRUBZ": (0.0, 0.0, 1.0),
}


class SpatialRobot:
    """Serial arm of ``n`` revolute joints in space (``n`` = 1 to ``_core.MAX_JOINTS``).

    All quantities are SI: m, kg, kg m^2, rad, s, N, N m.

    Parameters
    ----------
    origin_xyz : array_like, shape (n, 3)
        Translation of each joint frame from the previous one (the base for the first), in the
        previous frame (m): URDF ``<origin xyz>``.
    origin_rpy : array_like, shape (n, 3)
        Roll, pitch, yaw of each joint frame relative to the previous one (rad): URDF
        ``<origin rpy>``, the rotation ``Rz(yaw) Ry(pitch) Rx(roll)``.
    axis : array_like, shape (n, 3)
        Rotation axis of each joint in its own frame (any non-zero length; normalised).
    mass : array_like, shape (n,)
        Link masses (kg), positive.
    com : array_like, shape (n, 3)
        Centre of mass of each link in its joint's frame (m).
    inertia : array_like, shape (n, 3, 3) or (n, 6)
        Rotational inertia of each link about its centre of mass, axes of its joint's frame
        (kg m^2); rows of 6 are ``(ixx, iyy, izz, ixy, ixz, iyz)``.
    tcp_xyz, tcp_rpy : array_like, shape (3,)
        The TCP frame on the last link (m, rad); default the last joint's frame.
    gravity : array_like, shape (3,)
        Gravitational acceleration (m/s^2); default ``(0, 0, -9.81)``.
    lower_limits, upper_limits : array_like, shape (n,), optional
        Joint position limits (rad), reported by the model and not enforced; default infinite.
    torque_limits : array_like, shape (n,), optional
        Joint torque limits (N m), reported and not enforced; default infinite.

    Raises
    ------
    ValueError
        A wrong shape, or a parameter the model refuses (non-finite, zero axis, non-positive mass,
        an inertia that is not symmetric positive definite or breaks the triangle inequality of its
        principal moments); the message names the field and the joint, e.g. ``joints[2].mass``.
    """

    def __init__(
        self,
        origin_xyz: ArrayLike,
        origin_rpy: ArrayLike,
        axis: ArrayLike,
        mass: ArrayLike,
        com: ArrayLike,
        inertia: ArrayLike,
        tcp_xyz: ArrayLike = (0.0, 0.0, 0.0),
        tcp_rpy: ArrayLike = (0.0, 0.0, 0.0),
        gravity: ArrayLike = (0.0, 0.0, -9.81),
        lower_limits: ArrayLike | None = None,
        upper_limits: ArrayLike | None = None,
        torque_limits: ArrayLike | None = None,
    ) -> None:
        n = vector_length("mass", mass)
        if not 1 <= n <= _core.MAX_JOINTS:
            raise ValueError(
                f"mass must have 1 to {_core.MAX_JOINTS} entries (one per joint), got {n}"
            )
        inertia_rows = np.asarray(inertia)
        inertia_shape = (n, 6) if inertia_rows.ndim == 2 else (n, 3, 3)

        def limits(name: str, value: ArrayLike | None) -> FloatArray | None:
            return None if value is None else as_array(name, value, (n,), finite=False)

        self._core = _core.SpatialRobot(
            as_array("origin_xyz", origin_xyz, (n, 3), finite=False),
            as_array("origin_rpy", origin_rpy, (n, 3), finite=False),
            as_array("axis", axis, (n, 3), finite=False),
            as_array("mass", mass, (n,), finite=False),
            as_array("com", com, (n, 3), finite=False),
            as_array("inertia", inertia, inertia_shape, finite=False),
            as_array("tcp_xyz", tcp_xyz, (3,), finite=False),
            as_array("tcp_rpy", tcp_rpy, (3,), finite=False),
            as_array("gravity", gravity, (3,), finite=False),
            limits("lower_limits", lower_limits),
            limits("upper_limits", upper_limits),
            limits("torque_limits", torque_limits),
        )
        self._n = n

    @classmethod
    def panda(cls, gravity: ArrayLike = (0.0, 0.0, -9.81)) -> SpatialRobot:
        """The Franka Emika Panda's arm (example-robot-data 6.0.0, no hand, TCP at the flange).

        With its joint limits (rad) and torque limits (87 N m for joints 1-4, 12 N m for 5-7),
        reported and not enforced (``docs/spatial.md#the-panda``).
        """
        return cls._from_core(_core.SpatialRobot.panda(as_array("gravity", gravity, (3,))))

    @classmethod
    def from_urdf(
        cls,
        path: str | PathLike[str],
        tip: str,
        base: str | None = None,
        gravity: ArrayLike = (0.0, 0.0, -9.81),
    ) -> SpatialRobot:
        """The chain from ``base`` (default the URDF's root) to the frame ``tip`` of a URDF file.

        Read with Pinocchio's URDF parser (``pinocchio`` must be installed). Fixed joints are
        merged, their links' masses lumped into the moving link they hang from (Pinocchio's
        rule); bodies off the chain are ignored; ``tip`` becomes the TCP frame. The joint and
        torque limits are the URDF's.

        Raises
        ------
        ValueError
            ``tip`` or ``base`` is not a frame of the model, ``tip`` is not below ``base``, or a
            joint on the chain is not revolute (the message names it).
        """
        import pinocchio  # optional dependency, needed here only

        model = pinocchio.buildModelFromUrdf(str(path))
        for name, value in (("tip", tip), ("base", base)):
            if value is not None and not model.existFrame(value):
                raise ValueError(f"{name} {value!r} is not a link or frame of {path}")
        tip_frame = model.frames[model.getFrameId(tip)]
        if base is None:
            base_joint, base_placement = 0, pinocchio.SE3.Identity()
        else:
            base_frame = model.frames[model.getFrameId(base)]
            base_joint, base_placement = _parent_joint(base_frame), base_frame.placement
        chain: list[int] = []
        joint = _parent_joint(tip_frame)
        while joint != base_joint:
            if joint == 0:
                raise ValueError(f"tip {tip!r} is not below base {base!r} in {path}")
            chain.append(joint)
            joint = model.parents[joint]
        chain.reverse()
        if not chain:
            raise ValueError(f"no moving joint between base {base!r} and tip {tip!r} in {path}")
        rows: dict[str, list[Any]] = {
            key: []
            for key in ("xyz", "rpy", "axis", "mass", "com", "inertia", "lower", "upper", "torque")
        }
        for position, joint in enumerate(chain):
            joint_model = model.joints[joint]
            kind = joint_model.shortname()
            if kind in _REVOLUTE_AXES:
                axis = np.array(_REVOLUTE_AXES[kind])
            elif kind in _CONTINUOUS_AXES:
                axis = np.array(_CONTINUOUS_AXES[kind])
            elif kind == "JointModelRevoluteUnaligned":
                axis = np.array(joint_model.extract().axis, dtype=float)
            else:
                raise ValueError(
                    f"joint {model.names[joint]!r} on the chain to {tip!r} is not revolute "
                    f"(Pinocchio's {kind})"
                )
            placement = model.jointPlacements[joint]
            if position == 0:
                placement = base_placement.inverse() * placement
            inertia = model.inertias[joint]
            rows["xyz"].append(np.array(placement.translation))
            rows["rpy"].append(np.array(pinocchio.rpy.matrixToRpy(placement.rotation)))
            rows["axis"].append(axis)
            rows["mass"].append(float(inertia.mass))
            rows["com"].append(np.array(inertia.lever))
            rows["inertia"].append(np.array(inertia.inertia))
            if kind in _CONTINUOUS_AXES:
                rows["lower"].append(-np.inf)
                rows["upper"].append(np.inf)
            else:
                q_index = model.idx_qs[joint]
                rows["lower"].append(float(model.lowerPositionLimit[q_index]))
                rows["upper"].append(float(model.upperPositionLimit[q_index]))
            effort = float(model.effortLimit[model.idx_vs[joint]])
            rows["torque"].append(effort if effort > 0.0 else np.inf)
        tcp = tip_frame.placement
        return cls(
            np.array(rows["xyz"]),
            np.array(rows["rpy"]),
            np.array(rows["axis"]),
            np.array(rows["mass"]),
            np.array(rows["com"]),
            np.array(rows["inertia"]),
            tcp_xyz=np.array(tcp.translation),
            tcp_rpy=np.array(pinocchio.rpy.matrixToRpy(tcp.rotation)),
            gravity=gravity,
            lower_limits=np.array(rows["lower"]),
            upper_limits=np.array(rows["upper"]),
            torque_limits=np.array(rows["torque"]),
        )

    @classmethod
    def from_mujoco(cls, model: mujoco.MjModel, site: str) -> SpatialRobot:
        """The chain from the world to the body carrying ``site`` of a compiled MuJoCo model.

        Read from the ``mujoco.MjModel`` arrays (``pip install mujoco``; see
        ``docs/spatial.md#from-mujoco``): each body on the chain with one hinge joint gives one
        joint, its frame at the joint's anchor with the body's axes, so that ``q`` is MuJoCo's
        ``qpos`` of those joints (a joint's ``ref`` included). Bodies without a joint are welded:
        their mass, centre of mass and inertia are lumped into the link they hang from (the site's
        body too). The site's frame is the TCP. Bodies hanging from the chain through a joint of
        their own (a hand's fingers) are left out, with a ``UserWarning`` naming them; bodies not
        attached to the chain (the scene) are not part of the robot. Joint limits are
        ``jnt_range`` where ``jnt_limited``; torque limits are the joint's ``actuatorfrcrange``
        and the force range (times the gear) of force-limited actuators driving the joint;
        gravity is ``model.opt.gravity`` (zero if the model disables gravity).

        The model has no joint armature, damping, friction loss or stiffness: a chain joint with a
        non-zero value of one of them is refused rather than dropped, and so is a link's body with
        a non-zero ``gravcomp`` (MuJoCo's gravity compensation).

        Parameters
        ----------
        model : mujoco.MjModel
            The compiled model (``mujoco.MjModel.from_xml_path`` or ``from_xml_string``).
        site : str
            Name of the site that is the TCP frame.

        Returns
        -------
        SpatialRobot
            The chain's model, one joint per hinge, in the chain's order.

        Raises
        ------
        ImportError
            MuJoCo's Python bindings are not installed.
        TypeError
            ``model`` is not a ``mujoco.MjModel``.
        ValueError
            ``site`` is not in the model (the message lists its sites); a joint on the chain is
            not a hinge (slide, ball, or a free joint at the root) or a body on it is a mocap
            body; a body on the chain has more than one joint; a chain joint has non-zero
            armature, damping, frictionloss or stiffness, or a link's body a non-zero gravcomp;
            a moving link has no mass; a body's inertia is not positive definite or
            breaks the triangle inequality of its principal moments (1e-9 relative); no hinge lies
            between the world and ``site``. The message names the MuJoCo joint or body.
        """
        table, link_bodies = mujoco_table(model, site)
        try:
            return cls(**table)
        except ValueError as error:
            names = ", ".join(f"joints[{i}] is body {name!r}" for i, name in enumerate(link_bodies))
            raise ValueError(f"{error} (MuJoCo model, site {site!r}: {names})") from error

    @classmethod
    def _from_core(cls, core: Any) -> SpatialRobot:
        robot = cls.__new__(cls)
        robot._core = core
        robot._n = int(core.dof)
        return robot

    # ---- parameters ----
    @property
    def dof(self) -> int:
        """Number of joints ``n``."""
        return self._n

    @property
    def origin_xyz(self) -> FloatArray:
        """Joint origin translations (m), shape (n, 3)."""
        return np.array(self._core.parameters["origin_xyz"])

    @property
    def origin_rpy(self) -> FloatArray:
        """Joint origin roll, pitch, yaw (rad), shape (n, 3)."""
        return np.array(self._core.parameters["origin_rpy"])

    @property
    def axis(self) -> FloatArray:
        """Unit joint axes in their joint frames, shape (n, 3)."""
        return np.array(self._core.parameters["axis"])

    @property
    def mass(self) -> FloatArray:
        """Link masses (kg), shape (n,)."""
        return np.array(self._core.parameters["mass"])

    @property
    def com(self) -> FloatArray:
        """Link centres of mass in their joint frames (m), shape (n, 3)."""
        return np.array(self._core.parameters["com"])

    @property
    def inertia(self) -> FloatArray:
        """Link inertias about their centres of mass (kg m^2), shape (n, 3, 3)."""
        return np.array(self._core.parameters["inertia"])

    @property
    def tcp_xyz(self) -> FloatArray:
        """TCP translation on the last link (m), shape (3,)."""
        return np.array(self._core.parameters["tcp_xyz"])

    @property
    def tcp_rpy(self) -> FloatArray:
        """TCP roll, pitch, yaw on the last link (rad), shape (3,)."""
        return np.array(self._core.parameters["tcp_rpy"])

    @property
    def gravity(self) -> FloatArray:
        """Gravitational acceleration (m/s^2), shape (3,)."""
        return np.array(self._core.parameters["gravity"])

    @property
    def lower_limits(self) -> FloatArray:
        """Lower joint limits (rad), shape (n,)."""
        return np.array(self._core.parameters["lower_limits"])

    @property
    def upper_limits(self) -> FloatArray:
        """Upper joint limits (rad), shape (n,)."""
        return np.array(self._core.parameters["upper_limits"])

    @property
    def torque_limits(self) -> FloatArray:
        """Joint torque limits (N m), shape (n,)."""
        return np.array(self._core.parameters["torque_limits"])

    def __repr__(self) -> str:
        return f"SpatialRobot(dof={self._n}, mass={self.mass.tolist()})"

    # ---- kinematics ----
    def tcp_pose(self, q: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """TCP position (m), shape (3,), and rotation matrix (TCP axes in the world), (3, 3)."""
        position, rotation = self._core.tcp_pose(q)
        return np.asarray(position), np.asarray(rotation)

    def joint_origins(self, q: ArrayLike) -> FloatArray:
        """The joint frames' origins and the TCP, shape (n + 1, 3) (m, world).

        Link ``i``'s collision capsule runs from row ``i`` to row ``i + 1``
        (``docs/method.md#the-spatial-environment``).
        """
        return self._core.joint_origins(q)

    def jacobian(self, q: ArrayLike) -> FloatArray:
        """TCP Jacobian, shape (6, n): rows (v (m/rad); omega (1)), world axes."""
        return self._core.jacobian(q)

    def jacobian_dot(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """Time derivative of the Jacobian along ``dq`` (rad/s), shape (6, n)."""
        return self._core.jacobian_dot(q, dq)

    def jacobian_derivatives(self, q: ArrayLike) -> FloatArray:
        """Partial derivatives ``dJ/dq_k``, shape (n, 6, n): entry ``[k]`` is ``dJ/dq_k``."""
        return self._core.jacobian_derivatives(q)

    # ---- dynamics ----
    def mass_matrix(self, q: ArrayLike) -> FloatArray:
        """Joint-space inertia ``H(q)`` (kg m^2), shape (n, n), symmetric positive definite."""
        return self._core.mass_matrix(q)

    def coriolis_matrix(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """Christoffel Coriolis matrix ``C(q, dq)`` (kg m^2/s), shape (n, n): ``Hdot = C + C^T``."""
        return self._core.coriolis_matrix(q, dq)

    def coriolis_torque(self, q: ArrayLike, dq: ArrayLike) -> FloatArray:
        """``C(q, dq) dq`` (N m), shape (n,)."""
        return self._core.coriolis_torque(q, dq)

    def gravity_torque(self, q: ArrayLike) -> FloatArray:
        """Gravity torque ``g(q)`` (N m), shape (n,): the torque that holds the arm still."""
        return self._core.gravity_torque(q)

    def forward_dynamics(self, q: ArrayLike, dq: ArrayLike, tau: ArrayLike) -> FloatArray:
        """Joint accelerations ``H^-1 (tau - C dq - g)`` (rad/s^2), shape (n,)."""
        return self._core.forward_dynamics(q, dq, tau)

    def kinetic_energy(self, q: ArrayLike, dq: ArrayLike) -> float:
        """Kinetic energy ``dq^T H dq / 2`` (J)."""
        return float(self._core.kinetic_energy(q, dq))

    def potential_energy(self, q: ArrayLike) -> float:
        """Gravitational potential energy ``-sum_i m_i gravity . c_i`` (J)."""
        return float(self._core.potential_energy(q))


def _parent_joint(frame: Any) -> int:
    """The joint a Pinocchio frame hangs from (``parentJoint``; ``parent`` before Pinocchio 3)."""
    return int(frame.parentJoint if hasattr(frame, "parentJoint") else frame.parent)
