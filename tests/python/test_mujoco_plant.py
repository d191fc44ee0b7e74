"""MuJoCo as the plant (docs/spatial.md#mujoco-as-the-plant), against independent references.

The scene's dynamics against our model (MuJoCo computes them from the bodies the scene writes);
its contacts against our plant's contact laws (geometry, which pairs exist, MuJoCo's own
constraint numbers, static presses); the Python loop against the compiled one on our plant (so
that the loop is not what differs); the loop with MuJoCo really closed (a push changes the next
torque); and the Panda experiment on both plants.
"""

from __future__ import annotations

import sys

import nsforce as nf
import numpy as np
import pytest
from nsforce.mujoco_calibration import pole_press, table_press
from nsforce.mujoco_plant import (
    MujocoPlant,
    NsforcePlant,
    closed_loop,
    reference_function,
    result_from_arrays,
    simulate_mujoco,
)
from nsforce.mujoco_scene import (
    SceneIds,
    build_mujoco_scene,
    pair_inverse_weight,
    scene_contacts,
)
from nsforce.pose_path import PoseWaypoints
from nsforce.scenarios.panda import panda_scenario
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.spatial_environment import Pole, Table
from nsforce.spatial_simulation import simulate_spatial

mujoco = pytest.importorskip("mujoco")

TOL = 1e-10
LOGGED = (
    "t", "q", "dq", "torque", "x", "x_desired", "orientation_error", "wrench", "obstacle_force",
    "null_space_error", "manipulability", "task_conditioning", "controller_status",
)  # fmt: skip


@pytest.fixture(scope="module", params=["pose", "position"])
def runs(request):
    """The default Panda experiment of one task on both plants (MuJoCo's through nf.simulate)."""
    task = request.param
    ours = nf.simulate(panda_scenario(task=task))
    theirs = nf.simulate(panda_scenario(task=task, plant="mujoco"))
    return task, ours, theirs


def _random_chain_scenario(random_spatial_table) -> SpatialScenario:
    """A random 7-joint chain (random rpy, axes, full inertias, gravity) holding a short path."""
    table = random_spatial_table(np.random.default_rng(5), 7)
    robot = nf.SpatialRobot(**table)
    seed = np.random.default_rng(6).uniform(-1.0, 1.0, 7)
    position, rotation = robot.tcp_pose(seed)
    path = PoseWaypoints(
        positions=[position, position + np.array([0.0, 0.0, 0.01])],
        orientations=rotation,
        ramp_time=0.01,
        force=np.zeros(6),
    )
    return SpatialScenario(path=path, robot=robot, table=None, seed=seed)


def _assert_rel(actual, expected, what: str) -> None:
    scale = max(1.0, float(np.abs(expected).max()))
    error = float(np.abs(np.asarray(actual) - expected).max()) / scale
    assert error <= TOL, f"{what}: relative error {error:.3g}"


@pytest.mark.parametrize("chain", ["panda", "random7"])
def test_the_scene_has_our_dynamics(chain, random_spatial_table):
    scenario = (
        panda_scenario() if chain == "panda" else _random_chain_scenario(random_spatial_table)
    )
    robot = scenario.robot
    model = build_mujoco_scene(scenario)
    data = mujoco.MjData(model)
    ids = SceneIds.of(model, robot.dof, len(scenario.poles))
    assert (model.nv, model.nu) == (robot.dof, robot.dof)
    for name in ("dof_damping", "dof_armature", "dof_frictionloss", "jnt_limited"):
        assert not np.any(getattr(model, name)), name
    np.testing.assert_array_equal(model.opt.gravity, robot.gravity)
    rng = np.random.default_rng(3)
    for _ in range(20):
        q, dq = rng.uniform(-np.pi, np.pi, robot.dof), rng.uniform(-2.0, 2.0, robot.dof)
        data.qpos[:], data.qvel[:] = q, dq
        mujoco.mj_forward(model, data)
        mass = np.zeros((robot.dof, robot.dof))
        mujoco.mj_fullM(model, data, mass)
        _assert_rel(mass, robot.mass_matrix(q), "qM vs H")
        bias = robot.coriolis_torque(q, dq) + robot.gravity_torque(q)
        _assert_rel(data.qfrc_bias, bias, "qfrc_bias vs C dq + g")
        position, rotation = robot.tcp_pose(q)
        _assert_rel(data.site_xpos[ids.tcp_site], position, "TCP site position")
        _assert_rel(data.site_xmat[ids.tcp_site].reshape(3, 3), rotation, "TCP site rotation")
        # The motors are torques: ctrl enters qfrc_actuator one to one.
        data.ctrl[:] = rng.uniform(-5.0, 5.0, robot.dof)
        mujoco.mj_forward(model, data)
        np.testing.assert_allclose(data.qfrc_actuator, data.ctrl, rtol=0, atol=1e-12)


def _contacts_at(model, scenario, q):
    data = mujoco.MjData(model)
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    return scene_contacts(
        mujoco, model, data, SceneIds.of(model, scenario.dof, len(scenario.poles))
    )


def test_only_the_tcp_table_and_link_pole_pairs_exist():
    scenario = panda_scenario()
    model = build_mujoco_scene(scenario)
    assert not np.any(model.geom_contype)
    assert not np.any(model.geom_conaffinity)
    names = {mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_PAIR, i) for i in range(model.npair)}
    assert names == {"table"} | {f"pole0_link{i}" for i in range(7)}
    # At the start only the TCP touches the table.
    assert [c.kind for c in _contacts_at(model, scenario, scenario.initial_q)] == ["table"]

    # The table turned over, its free side below z = 0.45: links 1 to 4 are deep in it, the TCP
    # (z = 0.099) is not, and nothing touches; with the arm upright the TCP is in it too: one.
    flipped = panda_scenario(
        table=Table(point=(0.0, 0.0, 0.45), normal=(0.0, 0.0, -1.0)),
        path=PoseWaypoints(
            positions=[(0.45, -0.15, 0.1), (0.45, 0.15, 0.1)],
            orientations=np.diag([1.0, -1.0, -1.0]),
            force=np.zeros(6),
        ),
        obstacle=False,
    )
    origins = flipped.robot.joint_origins(flipped.initial_q)
    assert origins[2, 2] > 0.5
    assert origins[-1, 2] < 0.45
    model = build_mujoco_scene(flipped)
    assert _contacts_at(model, flipped, flipped.initial_q) == []
    upright = _contacts_at(model, flipped, np.zeros(7))
    assert [c.kind for c in upright] == ["table"]
    ours = flipped.core_plant().contacts(np.zeros(7), np.zeros(7))
    assert ours.table_contact
    assert upright[0].penetration == pytest.approx(ours.table_penetration, abs=1e-12)

    # A horizontal pole through the TCP's sphere (radius 0.1 m), 1 cm below the last link's
    # capsule: no contact; the same pole moved 2 cm up, into that capsule: one, on the last link.
    tip = panda_scenario(table=None, obstacle=False, tip_radius=0.1)
    tcp, _ = tip.robot.tcp_pose(tip.initial_q)
    pole = Pole(point=tcp + np.array([0.0, 0.0, -0.08]), axis=(1.0, 0.0, 0.0), radius=0.01)
    scene = tip.with_changes(poles=(pole,))
    model = build_mujoco_scene(scene)
    assert _contacts_at(model, scene, scene.initial_q) == []
    model.geom_pos[SceneIds.of(model, 7, 1).poles[0], 2] += 0.02
    found = _contacts_at(model, scene, scene.initial_q)
    assert [(c.kind, c.link) for c in found] == [("pole", 6)]
    assert found[0].penetration == pytest.approx(0.01, abs=1e-9)


@pytest.mark.parametrize("task", ["pose", "position"])
def test_the_pole_geometry_is_ours_along_the_run(task):
    scenario = panda_scenario(task=task)
    ours = nf.simulate(scenario)
    model = build_mujoco_scene(scenario)
    plant = scenario.core_plant()
    in_contact = np.flatnonzero(np.linalg.norm(ours.obstacle_force, axis=1) > 0.0)
    assert in_contact.size > 100
    for index in in_contact[::25]:
        q, dq = ours.q[index], ours.dq[index]
        expected = sorted(
            (c["link"], c["penetration"]) for c in plant.contacts(q, dq).link_contacts
        )
        found = sorted((c.link, c.penetration) for c in _contacts_at(model, scenario, q) if
                       c.kind == "pole")  # fmt: skip
        assert [link for link, _ in found] == [link for link, _ in expected]
        for (_, mine), (_, theirs) in zip(found, expected, strict=True):
            assert mine == pytest.approx(theirs, rel=0.0, abs=1e-9)  # GJK/EPA: ~1e-12 m


def test_mujocos_constraint_numbers_give_our_penalty_law():
    """At a contact MuJoCo's own efc arrays: K imp / R = k, B / R = b, diagA = the pair's A."""
    scenario = panda_scenario()
    ours = nf.simulate(scenario)
    index = int(np.argmax(np.linalg.norm(ours.obstacle_force, axis=1)))
    model = build_mujoco_scene(scenario)
    data = mujoco.MjData(model)
    data.qpos[:] = ours.q[index]
    mujoco.mj_forward(model, data)
    assert data.nefc == 2
    laws = {"table": scenario.table, "pole0_link3": scenario.poles[0]}
    for row in range(data.nefc):
        contact = data.contact[int(data.efc_id[row])]
        pair = {int(contact.geom1), int(contact.geom2)}
        name = next(
            mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_PAIR, i)
            for i in range(model.npair)
            if {int(model.pair_geom1[i]), int(model.pair_geom2[i])} == pair
        )
        law = laws[name]
        stiffness, damping, impedance, _ = data.efc_KBIP[row]
        regulariser = data.efc_R[row]
        assert stiffness * impedance / regulariser == pytest.approx(law.stiffness, rel=1e-12)
        assert damping / regulariser == pytest.approx(law.damping, rel=1e-12)
        pair_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_PAIR, name)
        assert data.efc_diagA[row] == pytest.approx(pair_inverse_weight(model, pair_id), rel=1e-14)
    # At rest and unaccelerated (mj_inverse, qacc = 0), the force is k pen exactly.
    data.qvel[:] = 0.0
    data.qacc[:] = 0.0
    mujoco.mj_inverse(model, data)
    table = SceneIds.of(model, 7, 1).table
    for row in range(data.nefc):
        contact = data.contact[int(data.efc_id[row])]
        law = scenario.table if table in (contact.geom1, contact.geom2) else scenario.poles[0]
        assert data.efc_force[row] == pytest.approx(-law.stiffness * contact.dist, rel=1e-9)


def test_static_presses_settle_at_our_penetration():
    """The table pressed by the controller's 10 N, and a pole pressed into the forearm."""
    scenario = panda_scenario()
    ours, theirs = (table_press(scenario, plant) for plant in ("nsforce", "mujoco"))
    expected = scenario.desired_normal_force / scenario.table.stiffness  # 1 mm
    assert ours.penetration == pytest.approx(expected, rel=1e-3)
    assert theirs.contacts == ours.contacts == 1
    assert theirs.force == pytest.approx(scenario.desired_normal_force, rel=1e-3)
    assert theirs.penetration == pytest.approx(ours.penetration, rel=0.05)

    free = panda_scenario(table=None)
    ours, theirs = (pole_press(free, plant) for plant in ("nsforce", "mujoco"))
    assert ours.force > 5.0
    assert ours.contacts == theirs.contacts == 1
    assert ours.penetration == pytest.approx(ours.force / free.poles[0].stiffness, rel=1e-6)
    assert theirs.penetration == pytest.approx(ours.penetration, rel=0.05)
    assert theirs.force == pytest.approx(ours.force, rel=0.05)


def test_the_python_loop_is_the_compiled_loop_on_our_plant():
    scenario = panda_scenario()
    compiled = nf.simulate(scenario)
    plant = NsforcePlant(scenario, scenario.initial_q, np.zeros(7))
    log = closed_loop(scenario, plant, reference_function(scenario), scenario.duration)
    mine = result_from_arrays(scenario, log, "nsforce")
    assert mine.plant_steps == compiled.plant_steps
    for name in LOGGED:
        expected = np.asarray(getattr(compiled, name), dtype=float)
        found = np.asarray(getattr(mine, name), dtype=float)
        assert found.shape == expected.shape, name
        np.testing.assert_allclose(found, expected, rtol=1e-15, atol=1e-15, err_msg=name)


def test_the_loop_is_closed_a_push_changes_the_next_torque():
    scenario = panda_scenario()
    push_step, duration = 201, 0.15  # between the controller instants at 0.1 and 0.101 s

    def run(push: bool):
        plant = MujocoPlant(scenario, scenario.initial_q, np.zeros(7))
        link = plant.model.geom_bodyid[plant.ids.links[3]]

        def before_step(step: int) -> None:
            if push and step == push_step:
                plant.data.xfrc_applied[link, :3] = (0.0, 30.0, 0.0)

        return closed_loop(
            scenario, plant, reference_function(scenario), duration, before_step=before_step
        )

    quiet, pushed = run(False), run(True)
    first_after = int(np.searchsorted(quiet["t"], push_step * scenario.plant_dt))
    np.testing.assert_array_equal(pushed["torque"][:first_after], quiet["torque"][:first_after])
    change = np.abs(pushed["torque"][first_after] - quiet["torque"][first_after]).max()
    assert pushed["t"][first_after] - push_step * scenario.plant_dt <= scenario.control_period
    assert change > 1e-3, change


def test_the_panda_experiment_agrees_on_both_plants(runs):
    _, ours, theirs = runs
    assert (ours.scenario["plant"], theirs.scenario["plant"]) == ("nsforce", "mujoco")
    assert theirs.status == ours.status == "ok"
    assert (theirs.plant_steps, len(theirs.t)) == (ours.plant_steps, len(ours.t))
    mine, other = ours.metrics(), theirs.metrics()
    force_rms = np.sqrt(np.mean(np.sum((ours.wrench[:, :3] - theirs.wrench[:, :3]) ** 2, axis=1)))
    assert force_rms <= 0.5, force_rms
    assert theirs.wrench[:, 2].mean() < 0.0  # the TCP pushes the table down
    ratio = other["tangential_error_max_mm"] / mine["tangential_error_max_mm"]
    assert 0.5 <= ratio <= 2.0, ratio
    for name in ("obstacle_force_peak_n", "obstacle_force_mean_contact_n"):
        assert other[name] == pytest.approx(mine[name], rel=0.25), name
    assert other["contact_time_s"] > 0.3
    assert other["joint_limit_margin_min_rad"] >= 0.1


def test_mujoco_runs_through_nf_simulate_only(runs):
    task, _, theirs = runs
    scenario = panda_scenario(task=task, plant="mujoco")
    with pytest.raises(ValueError, match="simulate_spatial runs our plant, but the scenario's"):
        simulate_spatial(scenario)
    direct = simulate_mujoco(scenario.with_changes(plant="nsforce"))
    assert direct.scenario["plant"] == "mujoco"
    np.testing.assert_array_equal(direct.torque, theirs.torque)


def test_what_the_mujoco_plant_refuses(monkeypatch):
    with pytest.raises(ValueError, match=r"table.friction is 0.5: the MuJoCo plant's table"):
        build_mujoco_scene(panda_scenario(table=Table(point=(0.0, 0.0, 0.1), friction=0.5)))
    with pytest.raises(ValueError, match=r"link_radii\[2\] is 0.0: the MuJoCo plant needs a"):
        build_mujoco_scene(panda_scenario(link_radii=[0.06, 0.06, 0.0, 0.06, 0.06, 0.06, 0.06]))
    assert build_mujoco_scene(panda_scenario(obstacle=False, link_radii=[0.0] * 7)).npair == 1
    with pytest.raises(ValueError, match=r"impedance must be in \[0.0001, 0.9999\]"):
        build_mujoco_scene(panda_scenario(), impedance=1.0)
    with pytest.raises(TypeError, match=r"scenario must be a nsforce\.SpatialScenario"):
        simulate_mujoco(nf.paper_scenario())
    monkeypatch.setitem(sys.modules, "mujoco", None)  # import mujoco now raises ImportError
    with pytest.raises(ValueError, match=r"pip install 'nsforce\[mujoco\]'"):
        nf.simulate(panda_scenario(plant="mujoco"))
