"""A MuJoCo model's kinematic tree as the joint table of ``SpatialRobot`` (``from_mujoco``).

Reads the compiled ``mujoco.MjModel`` arrays, never the XML (``docs/spatial.md#from-mujoco``):
the chain of bodies from the world to the body carrying the TCP site, its hinge joints, the bodies
welded to them (lumped into the link they hang from) and the site's frame. MuJoCo is needed only
here and imported when called.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from nsforce._validation import FloatArray

# The joint terms the spatial model has no counterpart for: refused when non-zero, never dropped.
# (MjModel array, MJCF attribute, what it is); an array this MuJoCo lacks is skipped.
_PASSIVE_TERMS = (
    ("dof_armature", "armature", "rotor inertia"),
    ("dof_damping", "damping", "viscous friction"),
    ("dof_dampingpoly", "dampingpoly", "viscous friction"),
    ("dof_frictionloss", "frictionloss", "dry friction"),
    ("jnt_stiffness", "stiffness", "joint spring"),
    ("jnt_stiffnesspoly", "stiffnesspoly", "joint spring"),
)
_TRIANGLE_TOLERANCE = 1e-9  # the C++ constructor's (docs/spatial.md#conventions)


def _import_mujoco() -> Any:
    try:
        import mujoco
    except ImportError as error:
        raise ImportError(
            "SpatialRobot.from_mujoco needs MuJoCo's Python bindings: pip install mujoco"
        ) from error
    return mujoco


def quaternion_matrix(quaternion: FloatArray) -> FloatArray:
    """The rotation matrix of a MuJoCo quaternion ``(w, x, y, z)`` (normalised here)."""
    w, x, y, z = np.asarray(quaternion, dtype=float) / np.linalg.norm(quaternion)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])  # fmt: skip


def _axis_rotation(axis: FloatArray, angle: float) -> FloatArray:
    """Rodrigues' rotation by ``angle`` (rad) about the unit vector ``axis``."""
    k = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]], [-axis[1], axis[0], 0.0]])
    return np.eye(3) + np.sin(angle) * k + (1.0 - np.cos(angle)) * (k @ k)


def matrix_rpy(rotation: FloatArray) -> FloatArray:
    """Roll, pitch, yaw of ``rotation = Rz(yaw) Ry(pitch) Rx(roll)``, well conditioned everywhere.

    The yaw comes from the first column; the rest of ``Rz(-yaw) R = Ry(pitch) Rx(roll)`` then
    gives pitch and roll from unit vectors, so that the round trip is exact to rounding even at
    pitch = +-pi/2 (where the yaw/roll split is arbitrary).
    """
    yaw = np.arctan2(rotation[1, 0], rotation[0, 0])
    c, s = np.cos(yaw), np.sin(yaw)
    rest = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]) @ rotation
    pitch = np.arctan2(-rest[2, 0], rest[0, 0])
    roll = np.arctan2(-rest[1, 2], rest[1, 1])
    return np.array([roll, pitch, yaw])


@dataclass
class _Frame:
    """A rigid transform: ``x_parent = rotation @ x_child + translation``."""

    rotation: FloatArray = field(default_factory=lambda: np.eye(3))
    translation: FloatArray = field(default_factory=lambda: np.zeros(3))

    def then(self, other: _Frame) -> _Frame:
        return _Frame(
            self.rotation @ other.rotation, self.rotation @ other.translation + self.translation
        )


def _names(mujoco: Any, model: Any, kind: Any, count: int, label: str) -> list[str]:
    return [mujoco.mj_id2name(model, kind, i) or f"<unnamed {label} {i}>" for i in range(count)]


def mujoco_table(model: Any, site: str) -> tuple[dict[str, Any], list[str]]:
    """The keyword arguments of ``SpatialRobot(...)`` for the chain to ``site``, and its bodies.

    Returns the table (``origin_xyz`` ... ``torque_limits``) and, per joint, the name of the
    MuJoCo body that joint moves (for messages). See ``SpatialRobot.from_mujoco`` for the rules.
    """
    mujoco = _import_mujoco()
    if not isinstance(model, mujoco.MjModel):
        raise TypeError(f"model must be a mujoco.MjModel, got {type(model).__name__}")
    bodies = _names(mujoco, model, mujoco.mjtObj.mjOBJ_BODY, model.nbody, "body")
    joints = _names(mujoco, model, mujoco.mjtObj.mjOBJ_JOINT, model.njnt, "joint")
    site_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site)
    if site_id < 0:
        sites = _names(mujoco, model, mujoco.mjtObj.mjOBJ_SITE, model.nsite, "site")
        raise ValueError(f"site {site!r} is not in the MuJoCo model; its sites are {sites}")
    path = [int(model.site_bodyid[site_id])]
    while path[-1] != 0:
        path.append(int(model.body_parentid[path[-1]]))
    path = path[-2::-1]  # world's child .. the site's body
    for body in path:
        if model.body_mocapid[body] >= 0:
            raise ValueError(
                f"MuJoCo body {bodies[body]!r} on the chain to site {site!r} is a mocap body: "
                "SpatialRobot's chain is fixed to the world"
            )
    hinges = {body: _chain_joint(mujoco, model, body, bodies, joints, site) for body in path}
    moving = [body for body in path if hinges[body] is not None]
    if not moving:
        raise ValueError(f"no hinge joint between the world and site {site!r}: nothing moves")

    children: dict[int, list[int]] = {}
    for body in range(1, model.nbody):
        children.setdefault(int(model.body_parentid[body]), []).append(body)
    rows: dict[str, list[Any]] = {
        key: []
        for key in ("xyz", "rpy", "axis", "mass", "com", "inertia", "lower", "upper", "torque")
    }
    ignored: list[str] = []
    torque = _torque_limits(mujoco, model)
    link_to_body = _Frame()  # the current link's joint frame (the world first) -> the body
    for body in path:
        local = _Frame(quaternion_matrix(model.body_quat[body]), np.array(model.body_pos[body]))
        joint = hinges[body]
        if joint is None:
            link_to_body = link_to_body.then(local)
            continue
        axis = np.array(model.jnt_axis[joint], dtype=float)
        length = float(np.linalg.norm(axis))
        axis = axis / length if length > 0.0 else axis  # a zero axis: the constructor refuses it
        anchor = np.array(model.jnt_pos[joint], dtype=float)
        # MuJoCo turns the body by qpos - qpos0 about the anchor; q = qpos needs -qpos0 here.
        offset = float(model.qpos0[model.jnt_qposadr[joint]])
        origin = link_to_body.then(local).then(_Frame(_axis_rotation(axis, -offset), anchor))
        rows["xyz"].append(origin.translation)
        rows["rpy"].append(matrix_rpy(origin.rotation))
        rows["axis"].append(axis)
        link_to_body = _Frame(np.eye(3), -anchor)  # the body in its joint's frame
        mass, com, inertia = _lumped_link(model, body, link_to_body, children, bodies)
        ignored += _ignored_below(model, body, children, path, bodies)
        if not mass > 0.0:
            raise ValueError(
                f"link of MuJoCo body {bodies[body]!r} (joint {joints[joint]!r}) has mass {mass} "
                "with its welded bodies: a moving link needs a positive mass"
            )
        rows["mass"].append(mass)
        rows["com"].append(com)
        rows["inertia"].append(inertia)
        if model.jnt_limited[joint]:
            rows["lower"].append(float(model.jnt_range[joint, 0]))
            rows["upper"].append(float(model.jnt_range[joint, 1]))
        else:
            rows["lower"].append(-np.inf)
            rows["upper"].append(np.inf)
        rows["torque"].append(torque[joint])
    tcp = link_to_body.then(
        _Frame(quaternion_matrix(model.site_quat[site_id]), np.array(model.site_pos[site_id]))
    )
    if ignored:
        warnings.warn(
            f"SpatialRobot.from_mujoco: bodies off the chain to site {site!r} are left out of "
            f"the model (their mass and motion included): {ignored}",
            UserWarning,
            stacklevel=3,
        )
    gravity = np.array(model.opt.gravity, dtype=float)
    if model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_GRAVITY:
        gravity = np.zeros(3)
    table = {
        "origin_xyz": np.array(rows["xyz"]),
        "origin_rpy": np.array(rows["rpy"]),
        "axis": np.array(rows["axis"]),
        "mass": np.array(rows["mass"]),
        "com": np.array(rows["com"]),
        "inertia": np.array(rows["inertia"]),
        "tcp_xyz": tcp.translation,
        "tcp_rpy": matrix_rpy(tcp.rotation),
        "gravity": gravity,
        "lower_limits": np.array(rows["lower"]),
        "upper_limits": np.array(rows["upper"]),
        "torque_limits": np.array(rows["torque"]),
    }
    return table, [bodies[body] for body in moving]


def _chain_joint(
    mujoco: Any, model: Any, body: int, bodies: list[str], joints: list[str], site: str
) -> int | None:
    """The hinge of a body on the chain (None if welded); anything else is refused."""
    first, count = int(model.body_jntadr[body]), int(model.body_jntnum[body])
    if count == 0:
        return None
    if count > 1:
        names = joints[first : first + count]
        raise ValueError(
            f"MuJoCo body {bodies[body]!r} on the chain to site {site!r} has {count} joints "
            f"{names}: SpatialRobot takes one hinge per body"
        )
    kind = mujoco.mjtJoint(int(model.jnt_type[first]))
    if kind != mujoco.mjtJoint.mjJNT_HINGE:
        raise ValueError(
            f"joint {joints[first]!r} of MuJoCo body {bodies[body]!r} on the chain to site "
            f"{site!r} is a {kind.name.removeprefix('mjJNT_').lower()} joint: SpatialRobot takes "
            "hinge joints only (and a chain fixed to the world)"
        )
    dof = int(model.jnt_dofadr[first])
    for array, attribute, what in _PASSIVE_TERMS:
        values = getattr(model, array, None)
        if values is None:
            continue
        value = np.asarray(values[dof if array.startswith("dof_") else first])
        if np.any(value != 0.0):
            raise ValueError(
                f"joint {joints[first]!r} has {attribute}={value.tolist()}: SpatialRobot has no "
                f"{what} term, so it cannot model it; set {attribute} to 0 in the MuJoCo model"
            )
    return first


def _body_inertia(
    model: Any, body: int, pose: _Frame, name: str
) -> tuple[float, FloatArray, FloatArray]:
    """Mass, centre of mass and inertia about it of one MuJoCo body, in the frame ``pose`` maps.

    ``pose`` maps the body's coordinates into the link's; the principal moments (and a non-zero
    ``gravcomp``) are checked here so that a refusal names the MuJoCo body.
    """
    gravcomp = float(model.body_gravcomp[body])
    if gravcomp != 0.0:
        raise ValueError(
            f"MuJoCo body {name!r} has gravcomp={gravcomp}: MuJoCo would cancel part of its "
            "weight, which SpatialRobot's gravity torque cannot know; set gravcomp to 0"
        )
    mass = float(model.body_mass[body])
    moments = np.array(model.body_inertia[body], dtype=float)
    if mass == 0.0 and not np.any(moments):
        return 0.0, np.zeros(3), np.zeros((3, 3))
    if not (np.all(np.isfinite(moments)) and np.isfinite(mass) and mass >= 0.0):
        raise ValueError(f"MuJoCo body {name!r}: mass {mass} or inertia {moments} is not finite")
    if not np.all(moments > 0.0):
        raise ValueError(
            f"MuJoCo body {name!r}: inertia (principal moments {moments.tolist()}) is not positive "
            "definite"
        )
    excess = float(np.max(2.0 * moments - moments.sum()))
    if excess > _TRIANGLE_TOLERANCE * moments.sum():
        raise ValueError(
            f"MuJoCo body {name!r}: inertia (principal moments {moments.tolist()}) breaks the "
            "triangle inequality (each principal moment at most the sum of the other two)"
        )
    inertial = pose.then(
        _Frame(quaternion_matrix(model.body_iquat[body]), np.array(model.body_ipos[body]))
    )
    inertia = inertial.rotation @ np.diag(moments) @ inertial.rotation.T
    return mass, inertial.translation, 0.5 * (inertia + inertia.T)


def _lumped_link(
    model: Any,
    body: int,
    pose: _Frame,
    children: dict[int, list[int]],
    bodies: list[str],
) -> tuple[float, FloatArray, FloatArray]:
    """A moving body and every body welded below it: mass, com, inertia about the com."""
    parts = []
    stack = [(body, pose)]
    while stack:
        current, current_pose = stack.pop()
        parts.append(_body_inertia(model, current, current_pose, bodies[current]))
        for child in children.get(current, []):
            if model.body_jntnum[child] == 0:
                local = _Frame(
                    quaternion_matrix(model.body_quat[child]), np.array(model.body_pos[child])
                )
                stack.append((child, current_pose.then(local)))
    mass = sum(part[0] for part in parts)
    if not mass > 0.0:
        return mass, np.zeros(3), np.zeros((3, 3))
    com = sum(part[0] * part[1] for part in parts) / mass
    inertia = np.zeros((3, 3))
    for part_mass, part_com, part_inertia in parts:
        d = part_com - com
        inertia += part_inertia + part_mass * (float(d @ d) * np.eye(3) - np.outer(d, d))
    return mass, com, inertia


def _ignored_below(
    model: Any,
    body: int,
    children: dict[int, list[int]],
    path: list[int],
    bodies: list[str],
) -> list[str]:
    """The bodies hanging from this link through a joint, off the chain: left out, named."""
    ignored = []
    stack = list(children.get(body, []))
    while stack:
        current = stack.pop()
        if model.body_jntnum[current] == 0:
            stack += children.get(current, [])  # welded (on the chain or not): look further down
            continue
        if current in path:
            continue  # the next link of the chain
        subtree = [current]
        for below in subtree:
            subtree += children.get(below, [])
        ignored += subtree
    return [bodies[b] for b in sorted(ignored)]


def _torque_limits(mujoco: Any, model: Any) -> FloatArray:
    """Per joint, the smallest of its ``actuatorfrcrange`` and its force-limited actuators' bounds.

    A range ``[lo, hi]`` gives ``min(-lo, hi)``; an actuator's bound is scaled by its gear, and
    the actuators of one joint add up (an unlimited one makes the joint's bound infinite).
    """
    limits = np.full(model.njnt, np.inf)
    for joint in range(model.njnt):
        if model.jnt_actfrclimited[joint]:
            low, high = model.jnt_actfrcrange[joint]
            limits[joint] = min(-float(low), float(high))
    driven: dict[int, float] = {}
    joint_transmissions = (mujoco.mjtTrn.mjTRN_JOINT, mujoco.mjtTrn.mjTRN_JOINTINPARENT)
    for actuator in range(model.nu):
        if mujoco.mjtTrn(int(model.actuator_trntype[actuator])) not in joint_transmissions:
            continue
        joint = int(model.actuator_trnid[actuator, 0])
        bound = np.inf
        if model.actuator_forcelimited[actuator]:
            low, high = model.actuator_forcerange[actuator]
            bound = abs(float(model.actuator_gear[actuator, 0])) * min(-float(low), float(high))
        driven[joint] = driven.get(joint, 0.0) + bound
    for joint, bound in driven.items():
        limits[joint] = min(limits[joint], bound)
    return limits
