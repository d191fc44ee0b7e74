"""A spatial scenario as a MuJoCo scene, and the contact forces read back from it.

:func:`build_mujoco_scene` writes the scenario's arm, table and poles with ``mujoco.MjSpec``
(``docs/spatial.md#mujoco-as-the-plant``): one body and one hinge per joint of the
``SpatialRobot`` table, a torque motor on each, the links' capsules, the TCP's sphere, the table
as a plane and each pole as a long cylinder. Only the TCP-table and link-pole pairs collide, and
their ``solref`` and ``solimp`` are chosen (:func:`contact_solref`) so that MuJoCo's soft
constraint gives our penalty law ``fn = k pen - b n.v``. MuJoCo is imported when called
(``pip install 'nsforce[mujoco]'``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce._validation import FloatArray

if TYPE_CHECKING:
    import mujoco

    from nsforce.scenarios.spatial import SpatialScenario

TIP_SPHERE_RADIUS = 3e-3
"""The TCP sphere's radius in the scene (m) when the scenario's ``tip_radius`` is 0 (a point
contact): the table's plane is then moved that far along its normal, into the table, so that the
sphere's penetration equals the point's."""
POLE_OVERHANG = 0.3
"""How far (m) each pole's cylinder reaches beyond the farthest point the arm can touch, along
its axis: its flat ends are never met, so it acts as the infinite pole."""
_CAPSULE_MIN_LENGTH = 1e-9  # consecutive origins closer than this: a sphere (the C++ rule)

TABLE_GEOM = "table"
TIP_GEOM = "tcp_sphere"
TCP_SITE = "tcp"


def link_geom(index: int) -> str:
    """The name of link ``index``'s capsule (or sphere) geom."""
    return f"link{index}"


def pole_geom(index: int) -> str:
    """The name of pole ``index``'s cylinder geom."""
    return f"pole{index}"


def import_mujoco() -> Any:
    """MuJoCo's Python bindings, or a ``ValueError`` that says how to install them."""
    try:
        import mujoco
    except ImportError as error:
        raise ValueError(
            "the MuJoCo plant needs MuJoCo's Python bindings, which are not installed: "
            "pip install 'nsforce[mujoco]'"
        ) from error
    return mujoco


def rpy_quaternion(rpy: FloatArray) -> FloatArray:
    """MuJoCo's quaternion ``(w, x, y, z)`` of ``Rz(yaw) Ry(pitch) Rx(roll)`` (the URDF rule)."""
    roll, pitch, yaw = (0.5 * float(v) for v in rpy)
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    return np.array([
        cy * cp * cr + sy * sp * sr,
        cy * cp * sr - sy * sp * cr,
        cy * sp * cr + sy * cp * sr,
        sy * cp * cr - cy * sp * sr,
    ])  # fmt: skip


def contact_solref(
    stiffness: float, damping: float, inverse_weight: float, impedance: float
) -> tuple[float, float]:
    """MuJoCo's direct ``solref = (-s, -c)`` that gives the penalty law ``fn = k pen - b v``.

    With a constant impedance ``d`` (``solimp = (d, d, ...)``) MuJoCo's normal force is
    ``f = (K d pen - B v - a) / R`` with ``K = s / d^2``, ``B = c / d``, the regulariser
    ``R = (1 - d) / d * A`` and ``a`` the contact's normal acceleration, where ``A`` is MuJoCo's
    fixed approximation of the contact's inverse effective mass (the sum of its bodies'
    ``body_invweight0``, computed at ``qpos0``). So ``s = k (1 - d) A`` and ``c = b (1 - d) A``
    give ``f = k pen - b v - a / R``: our law plus an added mass ``1 / R = d / ((1 - d) A)``,
    which the smallest impedance (``mujoco.mjMINIMP``) makes 1e-4 of MuJoCo's effective mass.

    Parameters
    ----------
    stiffness, damping : float
        Our contact's ``k`` (N/m) and ``b`` (N s/m).
    inverse_weight : float
        ``A`` (1/kg), the pair's ``efc_diagA`` in MuJoCo.
    impedance : float
        ``d``, in ``[mjMINIMP, mjMAXIMP]``.
    """
    scale = (1.0 - impedance) * inverse_weight
    return (-stiffness * scale, -damping * scale)


def _reach(scenario: SpatialScenario) -> float:
    """A bound (m) on the distance of every point of the arm's collision shapes from the base."""
    robot = scenario.robot
    lengths = np.linalg.norm(robot.origin_xyz, axis=1).sum() + np.linalg.norm(robot.tcp_xyz)
    radii = max(float(np.max(scenario.link_radii)), scenario.tip_radius, TIP_SPHERE_RADIUS)
    return float(lengths) + radii


def _unit_z_quaternion(mujoco: Any, direction: FloatArray) -> FloatArray:
    quaternion = np.zeros(4)
    mujoco.mju_quatZ2Vec(quaternion, np.asarray(direction, dtype=float))
    return quaternion


def _spec(
    mujoco: Any,
    scenario: SpatialScenario,
    solrefs: dict[str, tuple[float, float]],
    impedance: float,
) -> Any:
    """The scene's ``MjSpec``, with the pairs' ``solref`` taken from ``solrefs`` (name -> value)."""
    robot = scenario.robot
    n = robot.dof
    spec = mujoco.MjSpec()
    spec.modelname = "nsforce_spatial_scene"
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.autolimits = False
    spec.compiler.balanceinertia = False
    spec.option.timestep = scenario.plant_dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_RK4
    spec.option.gravity = robot.gravity
    origins, tcp = robot.origin_xyz, robot.tcp_xyz
    none = {"contype": 0, "conaffinity": 0}
    parent = spec.worldbody
    for i in range(n):
        body = parent.add_body(
            name=f"body{i}", pos=origins[i], quat=rpy_quaternion(robot.origin_rpy[i])
        )
        inertia = robot.inertia[i]
        body.mass = float(robot.mass[i])
        body.ipos = robot.com[i]
        body.fullinertia = [
            inertia[0, 0],
            inertia[1, 1],
            inertia[2, 2],
            inertia[0, 1],
            inertia[0, 2],
            inertia[1, 2],
        ]
        body.explicitinertial = True
        joint = body.add_joint(
            name=f"joint{i}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=robot.axis[i]
        )
        joint.limited = mujoco.mjtLimited.mjLIMITED_FALSE  # reported by the robot, not enforced
        end = origins[i + 1] if i + 1 < n else tcp
        # MuJoCo has no zero-size geom; without poles a link's geom never touches anything.
        radius = [float(scenario.link_radii[i]) or TIP_SPHERE_RADIUS, 0.0, 0.0]
        if np.linalg.norm(end) < _CAPSULE_MIN_LENGTH:
            body.add_geom(name=link_geom(i), type=mujoco.mjtGeom.mjGEOM_SPHERE, size=radius, **none)
        else:
            body.add_geom(
                name=link_geom(i),
                type=mujoco.mjtGeom.mjGEOM_CAPSULE,
                fromto=[0.0, 0.0, 0.0, *end],
                size=radius,
                **none,
            )
        parent = body
    parent.add_site(name=TCP_SITE, pos=tcp, quat=rpy_quaternion(robot.tcp_rpy))
    tip = scenario.tip_radius if scenario.tip_radius > 0.0 else TIP_SPHERE_RADIUS
    parent.add_geom(
        name=TIP_GEOM, type=mujoco.mjtGeom.mjGEOM_SPHERE, pos=tcp, size=[tip, 0, 0], **none
    )
    for i in range(n):
        actuator = spec.add_actuator(
            name=f"motor{i}", target=f"joint{i}", trntype=mujoco.mjtTrn.mjTRN_JOINT
        )
        actuator.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        actuator.gainprm[0] = 1.0
        actuator.biastype = mujoco.mjtBias.mjBIAS_NONE
        actuator.dyntype = mujoco.mjtDyn.mjDYN_NONE
        actuator.gear[0] = 1.0
        actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
        actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
    solimp = [impedance, impedance, 0.001, 0.5, 2.0]  # constant: the width does not matter
    table = scenario.table
    if table is not None:
        shift = tip - scenario.tip_radius  # 0, or the sphere that stands in for the point
        spec.worldbody.add_geom(
            name=TABLE_GEOM,
            type=mujoco.mjtGeom.mjGEOM_PLANE,
            pos=np.asarray(table.point) - shift * table.unit_normal,
            quat=_unit_z_quaternion(mujoco, table.unit_normal),
            size=[0.0, 0.0, 1.0],
            **none,
        )
        spec.add_pair(
            name=TABLE_GEOM,
            geomname1=TABLE_GEOM,
            geomname2=TIP_GEOM,
            condim=1,
            solref=solrefs.get(TABLE_GEOM, (-1.0, -1.0)),
            solimp=solimp,
        )
    half_length = _reach(scenario) + POLE_OVERHANG
    for k, pole in enumerate(scenario.poles):
        axis = np.asarray(pole.axis) / np.linalg.norm(pole.axis)
        point = np.asarray(pole.point)
        centre = point - (point @ axis) * axis  # the axis' point closest to the base
        spec.worldbody.add_geom(
            name=pole_geom(k),
            type=mujoco.mjtGeom.mjGEOM_CYLINDER,
            pos=centre,
            quat=_unit_z_quaternion(mujoco, axis),
            size=[pole.radius, half_length, 0.0],
            **none,
        )
        for i in range(n):
            name = f"{pole_geom(k)}_{link_geom(i)}"
            spec.add_pair(
                name=name,
                geomname1=link_geom(i),
                geomname2=pole_geom(k),
                condim=1,
                solref=solrefs.get(name, (-1.0, -1.0)),
                solimp=solimp,
            )
    return spec


def _pair_laws(scenario: SpatialScenario) -> dict[str, tuple[float, float]]:
    """Pair name -> our contact's (stiffness, damping)."""
    laws: dict[str, tuple[float, float]] = {}
    if scenario.table is not None:
        laws[TABLE_GEOM] = (scenario.table.stiffness, scenario.table.damping)
    for k, pole in enumerate(scenario.poles):
        for i in range(scenario.dof):
            laws[f"{pole_geom(k)}_{link_geom(i)}"] = (pole.stiffness, pole.damping)
    return laws


def build_mujoco_scene(
    scenario: SpatialScenario, *, impedance: float | None = None
) -> mujoco.MjModel:
    """The scenario's arm, table and poles as a compiled MuJoCo model.

    A chain of bodies ``body0`` ... with hinges ``joint0`` ... (the frames, masses, centres of mass
    and full inertias of ``scenario.robot``; ``qpos`` is our ``q``), unlimited as in our plant (the
    robot's joint limits are reported, never enforced) and without damping, armature or friction
    loss; a torque motor ``motor<i>`` on each (gear 1, no limits); link
    ``i``'s capsule ``link<i>`` between its joint origin and the next (the last to the TCP), of
    radius ``link_radii[i]`` (a sphere where the two coincide); the site ``tcp``; the TCP's sphere
    ``tcp_sphere`` of ``tip_radius`` (:data:`TIP_SPHERE_RADIUS` for a point, the table moved to
    match); the table ``table`` as a plane; pole ``k`` as a cylinder ``pole<k>`` reaching
    :data:`POLE_OVERHANG` beyond the arm. Every geom has ``contype = conaffinity = 0``; the only
    contacts are the explicit pairs ``table`` (table, TCP sphere) and ``pole<k>_link<i>``,
    frictionless (``condim`` 1), with ``solref`` from :func:`contact_solref` and a constant
    impedance ``d`` (default ``mjMINIMP``, the closest to our penalty law; a larger one adds more
    of MuJoCo's constraint mass). The step is ``plant_dt``, the integrator RK4, gravity the
    robot's.

    Raises
    ------
    ValueError
        MuJoCo is not installed, ``impedance`` is outside ``[mjMINIMP, mjMAXIMP]``, the table has
        friction (the scene's contacts are frictionless; our smoothed Coulomb law has no MuJoCo
        counterpart here), or a link has radius 0 while there are poles (MuJoCo has no segment
        geom; without poles such a link gets a :data:`TIP_SPHERE_RADIUS` geom that touches
        nothing).
    """
    mujoco = import_mujoco()
    if scenario.poles:
        for i, radius in enumerate(scenario.link_radii):
            if not radius > 0.0:
                raise ValueError(
                    f"link_radii[{i}] is {radius}: the MuJoCo plant needs a positive radius for "
                    "every link that a pole can touch (MuJoCo has no zero-size geom)"
                )
    if scenario.table is not None and scenario.table.friction != 0.0:
        raise ValueError(
            f"table.friction is {scenario.table.friction}: the MuJoCo plant's table is "
            "frictionless (condim 1); set table.friction to 0 to run it on MuJoCo"
        )
    low, high = float(mujoco.mjMINIMP), float(mujoco.mjMAXIMP)
    impedance = low if impedance is None else float(impedance)
    if not low <= impedance <= high:
        raise ValueError(f"impedance must be in [{low:g}, {high:g}] (MuJoCo's), got {impedance}")
    laws = _pair_laws(scenario)
    # body_invweight0 does not depend on solref: a first compile gives each pair's A.
    draft = _spec(mujoco, scenario, {}, impedance).compile()
    solrefs = {}
    for name, (stiffness, damping) in laws.items():
        pair = mujoco.mj_name2id(draft, mujoco.mjtObj.mjOBJ_PAIR, name)
        weight = pair_inverse_weight(draft, pair)
        solrefs[name] = contact_solref(stiffness, damping, weight, impedance)
    return _spec(mujoco, scenario, solrefs, impedance).compile()


def pair_inverse_weight(model: mujoco.MjModel, pair: int) -> float:
    """MuJoCo's approximate inverse effective mass ``A`` of a frictionless pair (1/kg).

    The sum of the translational ``body_invweight0`` of the pair's two bodies: the world's is 0.
    """
    bodies = (model.geom_bodyid[model.pair_geom1[pair]], model.geom_bodyid[model.pair_geom2[pair]])
    return float(sum(model.body_invweight0[body, 0] for body in bodies))


@dataclass(frozen=True)
class SceneIds:
    """The ids of a scene's named parts (:func:`build_mujoco_scene`)."""

    tcp_site: int
    tip: int
    table: int  # -1 without a table
    links: tuple[int, ...]
    poles: tuple[int, ...]

    @classmethod
    def of(cls, model: mujoco.MjModel, links: int, poles: int) -> SceneIds:
        """Look the names up in ``model``."""
        mujoco = import_mujoco()

        def geom(name: str) -> int:
            return int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name))

        return cls(
            tcp_site=int(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, TCP_SITE)),
            tip=geom(TIP_GEOM),
            table=geom(TABLE_GEOM),
            links=tuple(geom(link_geom(i)) for i in range(links)),
            poles=tuple(geom(pole_geom(k)) for k in range(poles)),
        )


@dataclass(frozen=True)
class SceneContact:
    """One contact of the scene, as our plant reports it."""

    kind: str  # "table" or "pole"
    pole: int  # the pole's index (-1 for the table)
    link: int  # the link's index (-1 for the table)
    penetration: float  # m, MuJoCo's -dist
    point: FloatArray  # MuJoCo's contact point (m, world)
    force: FloatArray  # the contact's force on the robot (N, world)


def scene_contacts(mujoco: Any, model: Any, data: Any, ids: SceneIds) -> list[SceneContact]:
    """The contacts of ``data`` (after ``mj_forward``) with their forces on the robot.

    MuJoCo's contact force (``mj_contactForce``, contact frame, normal first) acts from the
    contact's first geom towards its second along the frame's first row; the robot's geom is
    whichever of the two is not the table or a pole.
    """
    found = []
    raw = np.zeros(6)
    for index in range(data.ncon):
        contact = data.contact[index]
        first, second = int(contact.geom1), int(contact.geom2)
        mujoco.mj_contactForce(model, data, index, raw)
        normal = np.asarray(contact.frame[:3])
        on_second = raw[0] * normal  # condim 1: the normal force only
        if ids.table in (first, second):
            kind, pole, link = "table", -1, -1
            robot_is_second = second == ids.tip
        else:
            pole_id = first if first in ids.poles else second
            link_id = second if pole_id == first else first
            kind, pole, link = "pole", ids.poles.index(pole_id), ids.links.index(link_id)
            robot_is_second = second == link_id
        force = on_second if robot_is_second else -on_second
        found.append(
            SceneContact(kind, pole, link, -float(contact.dist), np.array(contact.pos), force)
        )
    return found


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """``a x b`` of two 3-vectors (numpy's cross costs 40 us a call)."""
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def sensed_forces(
    mujoco: Any, model: Any, data: Any, ids: SceneIds
) -> tuple[FloatArray, FloatArray]:
    """The wrench and the pole force as our plant reports them.

    ``wrench`` is what the TCP exerts on the table (force; moment about the TCP, world axes),
    ``pole_force`` the poles' summed force on the robot.
    """
    wrench = np.zeros(6)
    pole_force = np.zeros(3)
    tcp = np.asarray(data.site_xpos[ids.tcp_site])
    for contact in scene_contacts(mujoco, model, data, ids):
        if contact.kind == "table":
            wrench[:3] -= contact.force
            wrench[3:] -= _cross(contact.point - tcp, contact.force)
        else:
            pole_force += contact.force
    return wrench, pole_force


__all__ = [
    "POLE_OVERHANG",
    "TIP_SPHERE_RADIUS",
    "SceneContact",
    "SceneIds",
    "build_mujoco_scene",
    "contact_solref",
    "import_mujoco",
    "pair_inverse_weight",
    "scene_contacts",
    "sensed_forces",
]
