"""The spatial experiment's Python layer: table, poles, pose paths, the plant binding, scenarios.

Independent references: contact forces worked out by hand from the joint origins, the energy of
the free arm (RK4 keeps it), the orientation error's identities, and metrics of logs built by
hand. The refusals name what is wrong (docs/scenarios.md#panda).
"""

from __future__ import annotations

import math
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core
from nsforce.pose_path import PoseWaypoints, SampledPoseTrajectory, pose_path_from_dict
from nsforce.scenarios.panda import panda_path, panda_scenario
from nsforce.scenarios.spatial import FLANGE_DOWN, SpatialScenario, solve_pose, table_gains
from nsforce.spatial_environment import Pole, Table, spatial_environment
from nsforce.spatial_simulation import load_spatial_result, simulate_spatial, spatial_metrics

READY = np.array([0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4])


@pytest.fixture(scope="module")
def panda() -> nf.SpatialRobot:
    return nf.SpatialRobot.panda()


# ---- table and poles ----
@pytest.mark.parametrize(
    ("make", "field"),
    [
        (lambda: Table(normal=(0.0, 0.0, 0.0)), "table.normal"),
        (lambda: Table(stiffness=-1.0), "table.stiffness"),
        (lambda: Table(v_eps=0.0), "table.v_eps"),
        (lambda: Pole(radius=0.0), "pole.radius"),
        (lambda: Pole(axis=(0.0, 0.0, 0.0)), "pole.axis"),
        (lambda: Pole(damping=-2.0), "pole.damping"),
    ],
)
def test_table_and_pole_refuse_a_bad_field_by_name(make, field) -> None:
    with pytest.raises(ValueError, match=field.replace(".", r"\.")):
        make()


def test_link_radii_are_checked_against_the_robot(panda) -> None:
    environment = spatial_environment(None, [Pole()], [0.06] * 6, 0.0)
    with pytest.raises(ValueError, match="link_radii"):
        _core.SpatialPlant(panda._core, environment, 1e-3)
    with pytest.raises(ValueError, match=r"link_radii"):
        spatial_environment(None, [Pole()], [0.06, -0.01, 0.06, 0.06, 0.06, 0.06, 0.06], 0.0)


def test_a_pole_pressed_into_the_forearm_gives_the_hand_computed_force(panda) -> None:
    """A vertical pole beside the forearm's midpoint: f = k (r + r_link - d) along the normal."""
    origins = panda.joint_origins(READY)
    elbow, wrist = origins[3], origins[4]
    middle = (elbow + wrist) / 2.0
    along = (wrist - elbow) / np.linalg.norm(wrist - elbow)
    # Horizontal, perpendicular to the forearm: the pole's axis (vertical) is then at distance
    # `distance` from the segment's middle, the closest point of the segment.
    side = np.cross(along, (0.0, 0.0, 1.0))
    side /= np.linalg.norm(side)
    distance, radius, link_radius, stiffness = 0.07, 0.02, 0.06, 2e4
    pole = Pole(point=middle + distance * side, radius=radius, stiffness=stiffness, damping=0.0)
    radii = [0.0] * 7
    radii[3] = link_radius  # only the forearm (link 4) has a capsule
    plant = _core.SpatialPlant(panda._core, spatial_environment(None, [pole], radii, 0.0), 1e-3)
    forces = plant.contacts(READY, np.zeros(7))
    (contact,) = forces.link_contacts
    assert contact["link"] == 3
    depth = radius + link_radius - distance
    assert contact["penetration"] == pytest.approx(depth, abs=1e-12)
    np.testing.assert_allclose(contact["force"], -stiffness * depth * side, atol=1e-9)
    np.testing.assert_allclose(forces.pole_force, -stiffness * depth * side, atol=1e-9)
    # tau_E = J_c^T f with the point's Jacobian from finite differences of the joint origins.
    u = float((contact["point"] - elbow) @ along) / np.linalg.norm(wrist - elbow)
    eps = 1e-6
    jac = np.zeros((3, 7))
    for i in range(7):
        step = np.zeros(7)
        step[i] = eps
        ahead, behind = panda.joint_origins(READY + step), panda.joint_origins(READY - step)
        jac[:, i] = ((1 - u) * (ahead[3] - behind[3]) + u * (ahead[4] - behind[4])) / (2 * eps)
    np.testing.assert_allclose(forces.joint_torque, jac.T @ contact["force"], atol=1e-6)


def test_the_tcp_sphere_pressed_into_the_table_gives_the_hand_computed_wrench(panda) -> None:
    position, _ = panda.tcp_pose(READY)
    tip_radius, depth, stiffness = 0.01, 0.002, 1e4
    table = Table(point=(0.0, 0.0, position[2] - tip_radius + depth), stiffness=stiffness)
    plant = _core.SpatialPlant(
        panda._core, spatial_environment(table, [], [0.06] * 7, tip_radius), 1e-3
    )
    forces = plant.contacts(READY, np.zeros(7))
    assert forces.table_penetration == pytest.approx(depth, abs=1e-12)
    # The TCP exerts k pen downward; the moment about the TCP of a force at the sphere's bottom,
    # straight below it, is zero.
    np.testing.assert_allclose(forces.tcp_wrench, [0, 0, -stiffness * depth, 0, 0, 0], atol=1e-9)
    np.testing.assert_allclose(
        forces.joint_torque,
        panda.jacobian(READY)[:3].T @ np.array([0.0, 0.0, stiffness * depth]),
        atol=1e-9,
    )


def test_rk4_keeps_the_free_arms_energy_with_gravity(panda) -> None:
    """Zero torque, gravity, no contact: |E(t) - E(0)| < 1e-8 of the largest kinetic energy."""
    dt = 5e-4  # the Panda experiment's step
    plant = _core.SpatialPlant(panda._core, spatial_environment(None, [], [0.06] * 7, 0.0), dt)
    q = np.array([0.3, -0.5, 0.2, -2.0, 0.4, 1.5, 0.1])
    dq = np.array([1.0, -0.5, 0.8, 0.6, -1.2, 0.9, 1.5])
    start = plant.mechanical_energy(q, dq)
    largest, drift = 0.0, 0.0
    for _ in range(round(1.0 / dt)):
        q, dq, status = plant.step(q, dq, np.zeros(7))
        assert status == 0
        largest = max(largest, panda.kinetic_energy(q, dq))
        drift = max(drift, abs(plant.mechanical_energy(q, dq) - start))
    assert largest > 10.0  # it really moved
    assert drift < 1e-8 * largest


# ---- the orientation error and pose paths ----
def test_the_orientation_error_is_the_rotation_vector_between_them() -> None:
    rng = np.random.default_rng(3)
    for _ in range(20):
        a, b = rng.normal(size=3), rng.normal(size=3) * 0.5
        r_a, r_b = _core.rotation_exp(a), _core.rotation_exp(b)
        error = _core.orientation_error(r_a, r_b)
        np.testing.assert_allclose(_core.rotation_exp(error) @ r_b, r_a, atol=1e-12)
        np.testing.assert_allclose(_core.orientation_error(r_b, r_a), -error, atol=1e-12)
        assert np.linalg.norm(error) <= math.pi + 1e-12
    np.testing.assert_allclose(_core.orientation_error(r_a, r_a), np.zeros(3), atol=1e-15)


def test_pose_waypoints_start_end_and_shapes() -> None:
    path = panda_path()
    position, rotation, velocity, _ = path.reference(0.0)
    np.testing.assert_array_equal(position, path.positions[0])
    np.testing.assert_array_equal(rotation, np.array(FLANGE_DOWN))
    np.testing.assert_array_equal(velocity, np.zeros(6))
    end, _, velocity, _ = path.reference(path.duration)
    np.testing.assert_allclose(end, path.positions[1], atol=1e-15)
    np.testing.assert_allclose(velocity, np.zeros(6), atol=1e-15)
    # 0.3 m at 0.2 m/s with 0.15 s ramps, 0.2 s wait and 0.5 s hold.
    assert path.duration == pytest.approx(0.2 + 0.3 / 0.2 + 0.15 + 0.5, abs=1e-12)
    assert pose_path_from_dict(path.to_dict()).duration == path.duration
    with pytest.raises(ValueError, match=r"path\.positions must have shape \(K, 3\)"):
        PoseWaypoints(positions=[[0.0, 0.0]], orientations=np.eye(3))
    with pytest.raises(ValueError, match=r"path\.orientations must be one 3 x 3 rotation"):
        PoseWaypoints(positions=[[0, 0, 0], [1, 0, 0]], orientations=np.zeros((3, 3, 3)))
    with pytest.raises(ValueError, match=r"path\.orientations\[1\] must be a rotation"):
        PoseWaypoints(positions=[[0, 0, 0], [1, 0, 0]], orientations=[np.eye(3), 2 * np.eye(3)])
    with pytest.raises(ValueError, match=r"path\.speed"):
        PoseWaypoints(positions=[[0, 0, 0], [1, 0, 0]], orientations=np.eye(3), speed=0.0)


def test_sampled_pose_trajectory_passes_its_samples() -> None:
    times = [0.0, 0.5, 1.0]
    positions = [[0.4, 0.0, 0.3], [0.45, 0.05, 0.3], [0.5, 0.0, 0.3]]
    rotations = [np.array(FLANGE_DOWN), _core.rotation_exp([0, 0, 0.2]) @ np.array(FLANGE_DOWN)]
    rotations.append(rotations[0])
    path = SampledPoseTrajectory(times, positions, rotations)
    for t, p, r in zip(times, positions, rotations, strict=True):
        position, rotation, _, _ = path.reference(t)
        np.testing.assert_allclose(position, p, atol=1e-14)
        np.testing.assert_allclose(rotation, r, atol=1e-14)
    with pytest.raises(ValueError, match=r"path\.times"):
        SampledPoseTrajectory([0.0, 0.0, 1.0], positions, rotations)


# ---- scenarios: what they refuse, what they warn about ----
def test_the_initial_pose_puts_the_tcp_on_the_start_sunk_by_the_static_penetration() -> None:
    scenario = panda_scenario(obstacle=False)
    position, rotation = scenario.robot.tcp_pose(scenario.initial_q)
    np.testing.assert_allclose(position, scenario.path.start_position - [0, 0, 1e-3], atol=1e-10)
    np.testing.assert_allclose(rotation, np.array(FLANGE_DOWN), atol=1e-10)
    q, residual = solve_pose(scenario.robot, position, rotation, READY)
    assert residual < 1e-10
    np.testing.assert_allclose(scenario.robot.tcp_pose(q)[0], position, atol=1e-10)


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"path": panda_path(end=(0.45, 0.9, 0.10))}, r"the path passes .* outside the arm's"),
        (
            {"path": panda_path(start=(0.45, -0.15, 0.3), end=(0.45, 0.15, 0.3))},
            r"table: the path starts 200 mm above the table's surface",
        ),
        ({"pole_position": (0.25, 0.0)}, r"poles\[0\] starts inside link 3"),
        ({"plant": "bullet"}, r"plant must be one of \('nsforce', 'mujoco'\), got 'bullet'"),
        ({"task": "orientation"}, r"task must be one of \('pose', 'position'\)"),
        ({"link_radii": [0.06] * 6}, r"link_radii must have shape \(7,\)"),
        ({"plant_dt": 3e-4}, r"control_period"),
        ({"kn": -1.0}, r"gains\.kn"),
    ],
)
def test_a_scenario_that_cannot_run_is_refused_by_name(changes, message) -> None:
    with pytest.raises(ValueError, match=message):
        panda_scenario(**changes)


def test_wrong_types_are_refused() -> None:
    with pytest.raises(TypeError, match=r"path must be a nsforce\.PoseWaypoints"):
        SpatialScenario(path="line")
    with pytest.raises(TypeError, match=r"poles\[0\] must be a nsforce.Pole"):
        panda_scenario(poles=("pole",))
    with pytest.raises(TypeError, match=r"robot must be a nsforce\.SpatialRobot"):
        panda_scenario(robot=nf.PlanarRobot.paper())


def test_a_contact_too_stiff_for_the_step_warns() -> None:
    with pytest.warns(
        nf.StiffContactWarning, match=r"table: stiffness 100000000.0 N/m .* omega\*dt = 4\.0"
    ):
        panda_scenario(obstacle=False, table=Table(point=(0, 0, 0.1), stiffness=1e8))


def test_table_gains_turn_the_planar_split_to_the_table() -> None:
    gains = table_gains("pose", normal=(0.0, 0.0, 2.0))
    planar = _core.ControllerGains()
    np.testing.assert_array_equal(
        np.diag(gains.kp), [planar.kp[0, 0]] * 2 + [0.0] + [planar.kp[0, 0]] * 3
    )
    np.testing.assert_array_equal(np.diag(gains.kf), [0, 0, planar.kf[1, 1], 0, 0, 0])
    assert gains.kv[2, 2] == planar.kv[1, 1]
    tilted = table_gains("position", normal=(0.0, 1.0, 1.0))
    n = np.array([0.0, 1.0, 1.0]) / math.sqrt(2.0)
    np.testing.assert_allclose(tilted.kp @ n, np.zeros(3), atol=1e-12)
    np.testing.assert_allclose(tilted.kf @ n, planar.kf[1, 1] * n, atol=1e-12)


# ---- metrics from logs built by hand ----
def test_spatial_metrics_of_a_log_built_by_hand() -> None:
    t = np.arange(10) * 0.1  # window from 0.2 s: samples 2..9
    x = np.zeros((10, 3))
    x_desired = np.zeros((10, 3))
    x_desired[5] = [0.003, 0.004, 0.5]  # 5 mm in the plane; the normal part is not path error
    orientation = np.zeros((10, 3))
    orientation[6] = [0.0, 0.002, 0.0]
    wrench = np.tile([0.0, 0.0, -10.0, 0, 0, 0], (10, 1))
    wrench[7, 2] = 0.0  # off the table for one sample
    pole = np.zeros((10, 3))
    pole[4:7] = [[3.0, 4.0, 0.0], [0.0, 0.0, 0.0], [6.0, 8.0, 0.0]]  # 5 N, a gap, 10 N
    lower, upper = -np.ones(2), np.ones(2)
    q = np.zeros((10, 2))
    q[3] = [0.9, 0.0]
    metrics = spatial_metrics(
        t, x, x_desired, orientation, wrench, pole, np.zeros(10), np.ones(10), q,
        normal=np.array([0.0, 0.0, 1.0]), desired_normal_force=10.0, lower_limits=lower,
        upper_limits=upper, metrics_start=0.2, diverged=False,
    )  # fmt: skip
    assert metrics["tangential_error_max_mm"] == pytest.approx(5.0)
    assert metrics["tangential_error_rms_mm"] == pytest.approx(math.sqrt(25.0 / 8))
    assert metrics["orientation_error_max_mrad"] == pytest.approx(2.0)
    assert metrics["force_error_max_n"] == pytest.approx(10.0)
    assert metrics["wall_contact_lost_s"] == pytest.approx(0.1)
    assert metrics["contact_time_s"] == pytest.approx(0.2)
    assert metrics["obstacle_force_peak_n"] == pytest.approx(10.0)
    assert metrics["obstacle_force_mean_contact_n"] == pytest.approx(7.5)
    assert metrics["obstacle_force_sustained_n"] == pytest.approx(5.0)  # 15 N over 3 samples
    assert metrics["joint_limit_margin_min_rad"] == pytest.approx(0.1)
    assert metrics["stable"] is True


# ---- a run, saved and read back ----
def test_simulate_runs_a_spatial_scenario_and_its_result_round_trips(tmp_path) -> None:
    scenario = panda_scenario(obstacle=False, path=panda_path(end=(0.45, -0.05, 0.10)))
    result = nf.simulate(scenario)
    assert isinstance(result, type(simulate_spatial(scenario)))
    assert result.status == "ok"
    assert len(result.t) == round(scenario.duration / scenario.control_period)
    assert "SpatialSimulationResult(status='ok'" in repr(result)
    assert "<table" in result._repr_html_()
    result.save(tmp_path / "log.npz")
    back = nf.load_result(tmp_path / "log.npz")
    assert back.metrics() == result.metrics()
    np.testing.assert_array_equal(back.q, result.q)
    np.testing.assert_array_equal(load_spatial_result(tmp_path / "log.npz").wrench, result.wrench)
    with pytest.raises(TypeError, match=r"must be a nsforce\.SpatialScenario"):
        simulate_spatial(nf.paper_scenario())


# ---- scenario files ----
def _docs_spatial_example() -> str:
    docs = (Path(__file__).resolve().parents[2] / "docs" / "scenarios.md").read_text()
    section = docs[docs.index("### Spatial scenario files") :]
    return section[section.index("```toml\n") + 8 : section.index("```\n", 10)]


def test_the_docs_example_is_the_panda_experiment(tmp_path) -> None:
    file = tmp_path / "panda.toml"
    file.write_text(_docs_spatial_example())
    scenario = nf.load_scenario(file)
    assert isinstance(scenario, SpatialScenario)
    reference = panda_scenario()
    np.testing.assert_array_equal(scenario.initial_q, reference.initial_q)
    assert scenario.to_dict() == reference.to_dict()


def test_a_scenario_file_round_trips(tmp_path) -> None:
    scenario = panda_scenario(task="position", kn=20.0, obstacle=False)
    scenario.to_toml(tmp_path / "s.toml")
    back = nf.load_scenario(tmp_path / "s.toml")
    assert back.to_dict() == scenario.to_dict()
    assert back.table is not None
    assert back.poles == ()


@pytest.mark.parametrize(
    ("text", "error", "message"),
    [
        ('kind = "spatial"\n', ValueError, r"a spatial scenario needs a \[path\] table"),
        ('kind = "spatial"\ncolour = 1\n[path]\n', ValueError, r"unknown key 'colour'"),
        (
            'kind = "spatial"\n[robot]\nmodel = "iiwa"\n[path]\n',
            ValueError,
            r'robot.model must be "panda"',
        ),
        (
            'kind = "spatial"\n[path]\npositions = [[0.45, 0, 0.1], [0.45, 0.1, 0.1]]\n',
            ValueError,
            r"path needs 'path.orientation'",
        ),
        (
            'kind = "spatial"\n[table]\nstiffness = "hard"\n[path]\n',
            TypeError,
            r"table.stiffness must be a number",
        ),
        (
            'kind = "spatial"\n[[poles]]\nradius = -1.0\n[path]\n'
            "positions = [[0.45, -0.15, 0.1], [0.45, 0.15, 0.1]]\n"
            "orientation = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]\n",
            ValueError,
            r"poles\[0\]\.radius",
        ),
    ],
)
def test_a_bad_scenario_file_names_the_key(tmp_path, text, error, message) -> None:
    file = tmp_path / "bad.toml"
    file.write_text(text)
    with pytest.raises(error, match=message):
        nf.load_scenario(file)


# ---- the secondary task's joint-limit term ----
def _limit_cost(q: np.ndarray, robot: nf.SpatialRobot) -> float:
    centre = (robot.upper_limits + robot.lower_limits) / 2.0
    half = (robot.upper_limits - robot.lower_limits) / 2.0
    return float(np.sum(((q - centre) / half) ** 2))


@pytest.mark.parametrize("weight", [0.0, 50.0])
def test_the_joint_limit_term_moves_the_arm_away_from_its_limits(panda, weight) -> None:
    """A still TCP, joint 1 near its limit: with w_lim the null space lowers p_lim (phid =
    k_o Nbar H^-1 psi makes dp/dt <= 0); without it (and no other term) nothing moves."""
    q0 = READY.copy()
    q0[0] = panda.upper_limits[0] - 0.05
    position, rotation = panda.tcp_pose(q0)
    path = SampledPoseTrajectory([0.0, 1.0], [position, position], rotation, force=np.zeros(6))
    secondary = nf.SecondaryTask(w_tau=0.0, w_man=0.0, w_lim=weight, dim=3)
    scenario = SpatialScenario(path=path, table=None, task="position", secondary=secondary, seed=q0)
    np.testing.assert_allclose(scenario.initial_q, q0, atol=1e-9)  # IK keeps the seed
    result = nf.simulate(scenario)
    assert result.status == "ok"
    start, end = _limit_cost(result.q[0], panda), _limit_cost(result.q[-1], panda)

    def margin(q: np.ndarray) -> float:
        return float(panda.upper_limits[0] - q[0])

    assert result.metrics()["tangential_error_max_mm"] < 0.1
    if weight == 0.0:
        assert end == pytest.approx(start, abs=1e-9)
    else:
        assert end < start - 0.05
        assert margin(result.q[-1]) > margin(result.q[0]) + 0.02
