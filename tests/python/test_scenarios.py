"""Scenarios: the paper's defaults (docs/method.md#defaults), TOML files, bad input, stiffness and
divergence handling."""

from __future__ import annotations

import math
import re
import warnings

import nsforce as nf
import numpy as np
import pytest
import tomli_w
from nsforce.initial_pose import find_initial_pose

LOG_ARRAYS = (
    "t",
    "q",
    "dq",
    "torque",
    "x",
    "x_desired",
    "force",
    "obstacle_force",
    "null_space_error",
    "manipulability",
)


def nrm(v):
    return float(np.linalg.norm(v))


@pytest.fixture(scope="module")
def paper():
    return nf.paper_scenario()


@pytest.fixture(scope="module")
def paper_result(paper):
    return nf.simulate(paper)


# ---------------------------------------------------------------------------------------------
# The defaults (docs/method.md#defaults).


def test_paper_scenario_defaults(paper):
    robot = paper.robot
    np.testing.assert_array_equal(robot.lengths, [0.25] * 4)
    np.testing.assert_array_equal(robot.masses, [1.0, 0.8, 0.6, 0.5])
    np.testing.assert_array_equal(robot.com_distances, [0.125] * 4)
    np.testing.assert_allclose(robot.inertias, robot.masses * 0.25**2 / 12, rtol=1e-15)
    np.testing.assert_array_equal(robot.gravity, [0.0, 0.0])
    assert paper.controller_robot is None
    assert paper.model == robot
    wall = paper.wall
    assert (wall.y, wall.stiffness, wall.damping, wall.friction) == (0.65, 1e4, 20.0, 0.0)
    assert len(paper.obstacles) == 1
    bar = paper.obstacles[0]
    np.testing.assert_array_equal(bar.center, [-0.085, 0.085])
    assert (bar.radius, bar.stiffness, bar.damping) == (0.02, 2e4, 20.0)
    path = paper.path
    assert (path.x_start, path.x_end, path.y) == (-0.35, 0.25, 0.65)
    assert (path.speed, path.ramp_time, path.wait, path.hold) == (0.45, 0.15, 0.2, 0.5)
    np.testing.assert_array_equal(path.force, [0.0, 10.0])
    gains = paper.gains
    np.testing.assert_array_equal(gains.kp, np.diag([2500.0, 0.0]))
    np.testing.assert_array_equal(gains.kv, np.diag([100.0, 120.0]))
    np.testing.assert_array_equal(gains.kf, np.diag([0.0, 1.0]))
    assert gains.kn == 5.0
    secondary = paper.secondary
    assert (secondary.w_tau, secondary.w_man, secondary.k_o) == (1.0, 1000.0, 0.002)
    np.testing.assert_array_equal(secondary.force, path.force)  # the torque cost uses F_d
    assert paper.inverse == "dynamically_consistent"
    assert paper.null_space_law == "velocity"
    assert paper.control_rate == 1000.0
    assert paper.plant_dt == 1e-4
    assert paper.control_decimation == 10
    # 0.2 s wait + 0.6 / 0.45 + 0.15 s travel + 0.5 s hold.
    assert paper.duration == pytest.approx(0.2 + 0.6 / 0.45 + 0.15 + 0.5, rel=1e-15)
    assert paper.duration == pytest.approx(2.18333, abs=5e-6)


def test_paper_variants():
    assert nf.paper_scenario(obstacle=False).obstacles == ()
    assert nf.paper_scenario(inverse="moore_penrose").inverse == "moore_penrose"
    assert nf.paper_scenario(kn=1.0).gains.kn == 1.0
    assert nf.paper_scenario(null_space_law="none").null_space_law == "none"
    assert nf.paper_scenario(control_rate=500.0).control_decimation == 20
    with pytest.raises(ValueError, match="inverse"):
        nf.paper_scenario(inverse="pseudo")


def test_paper_initial_pose(paper):
    # On the wall at the static penetration F_d / k_w = 1 mm, at the optimum of the secondary task.
    q0 = paper.initial_q
    np.testing.assert_allclose(paper.robot.tcp_position(q0), [-0.35, 0.651], rtol=0, atol=1e-12)
    phid = paper.controller().desired_null_space_velocity(q0)
    assert nrm(phid) < 1e-7
    # The optimum is a real one: the seed of the search is far from it.
    seed_phid = paper.controller().desired_null_space_velocity([1.2, 0.9, -0.6, -0.9])
    assert nrm(seed_phid) > 1e3 * nrm(phid)
    # The static wall force is F_d.
    contacts = paper.plant().contacts(q0, np.zeros(4))
    np.testing.assert_allclose(contacts.tcp_force, [0.0, 10.0], rtol=1e-9)
    assert not contacts.obstacle_contact


def test_paper_run_sizes(paper_result):
    result = paper_result
    assert result.status == "ok"
    assert result.plant_steps == 21833  # floor(T / dt + 1e-9)
    assert len(result.t) == 2184
    for name in LOG_ARRAYS:
        assert len(getattr(result, name)) == 2184, name
    assert result.q.shape == (2184, 4)
    assert result.force.shape == (2184, 2)
    np.testing.assert_allclose(result.t, np.arange(2184) * 1e-3, rtol=0, atol=1e-12)
    assert result.metrics()["stable"] is True


# ---------------------------------------------------------------------------------------------
# TOML round trip.


def test_toml_round_trip_is_bit_identical(paper, paper_result, tmp_path):
    file = tmp_path / "paper.toml"
    paper.to_toml(file)
    loaded = nf.load_scenario(file)
    assert loaded.to_dict() == paper.to_dict()
    np.testing.assert_array_equal(loaded.initial_q, paper.initial_q)
    again = nf.simulate(loaded)
    assert again.status == paper_result.status
    assert again.plant_steps == paper_result.plant_steps
    for name in LOG_ARRAYS:
        assert np.array_equal(getattr(again, name), getattr(paper_result, name)), name
    assert again.metrics() == paper_result.metrics()


def test_toml_round_trip_of_a_changed_scenario(tmp_path):
    # Every section away from its default, including a controller robot and two bars.
    scenario = nf.paper_scenario().with_changes(
        robot=nf.PlanarRobot([0.25] * 4, [1.1, 0.8, 0.6, 0.5], gravity=(0.0, -1.0)),
        controller_robot=nf.PlanarRobot([0.25] * 4, [1.0, 0.8, 0.6, 0.5]),
        wall=nf.Wall(0.65, 2e4, 30.0, 0.1, 2e-3),
        obstacles=(nf.Obstacle(), nf.Obstacle((0.3, 0.1), 0.03, 1e4, 10.0)),
        gains=nf.ControllerGains(kp=[2000.0, 0.0], kn=3.0),
        secondary=nf.SecondaryTask(0.5, 800.0, 0.003),
        control_rate=500.0,
    )
    file = tmp_path / "changed.toml"
    scenario.to_toml(file)
    loaded = nf.load_scenario(file)
    assert loaded.to_dict() == scenario.to_dict()
    a, b = nf.simulate(scenario), nf.simulate(loaded)
    for name in LOG_ARRAYS:
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


# ---------------------------------------------------------------------------------------------
# Bad scenario files: each error names the key.


def _set(*keys, value):
    def mutate(data):
        target = data
        for key in keys[:-1]:
            target = target[key]
        target[keys[-1]] = value

    return mutate


BAD_FILES = [
    # id, mutation, error type, the key the message must name (a regex)
    ("unknown_top_level", _set("colour", value="red"), ValueError, r"colour"),
    ("unknown_wall_key", _set("wall", "stifness", value=1e4), ValueError, r"wall\.stifness"),
    ("unknown_gains_key", _set("gains", "kd", value=1.0), ValueError, r"gains\.kd"),
    ("unknown_rates_key", _set("rates", "rate", value=1.0), ValueError, r"rates\.rate"),
    (
        "unknown_obstacle_key",
        _set("obstacles", 0, "radious", value=0.02),
        ValueError,
        r"obstacles\[0\]\.radious",
    ),
    (
        "type_wall_stiffness",
        _set("wall", "stiffness", value="stiff"),
        TypeError,
        r"wall\.stiffness",
    ),
    (
        "type_control_rate",
        _set("rates", "control_rate", value="1 kHz"),
        TypeError,
        r"rates\.control_rate",
    ),
    ("type_path_force", _set("path", "force", value="ten"), TypeError, r"path\.force"),
    ("type_kn", _set("gains", "kn", value=[5.0]), TypeError, r"gains\.kn"),
    ("type_bool_number", _set("path", "speed", value=True), TypeError, r"path\.speed"),
    (
        "type_max_iterations",
        _set("initial", "max_iterations", value=1.5),
        TypeError,
        r"initial\.max_iterations",
    ),
    ("type_inverse", _set("controller", "inverse", value=1), TypeError, r"controller\.inverse"),
    ("type_wall_table", _set("wall", value=1.0), TypeError, r"wall"),
    (
        "negative_wall_stiffness",
        _set("wall", "stiffness", value=-1e4),
        ValueError,
        r"^wall\.stiffness must be finite and non-negative, got -10000$",
    ),
    (
        "negative_obstacle_stiffness",
        _set("obstacles", 0, "stiffness", value=-2e4),
        ValueError,
        r"^obstacles\[0\]\.stiffness must be finite and non-negative, got -20000$",
    ),
    (
        "second_obstacle_radius",
        _set("obstacles", value=[{"radius": 0.02}, {"radius": -1.0}]),
        ValueError,
        r"^obstacles\[1\]\.radius must be positive and finite, got -1$",
    ),
    (
        "nan_path_speed",
        _set("path", "speed", value=math.nan),
        ValueError,
        r"^path\.speed must be positive and finite, got nan$",
    ),
    (
        "inf_wall_y",
        _set("wall", "y", value=math.inf),
        ValueError,
        r"^wall\.y must be finite, got inf$",
    ),
    # The rates are checked in C++, by the controller's period and the plant's step: the messages
    # name those (control_period = 1 / rates.control_rate, dt = rates.plant_dt).
    (
        "zero_control_rate",
        _set("rates", "control_rate", value=0.0),
        ValueError,
        r"^controller\.control_period must be positive and finite, got inf$",
    ),
    (
        "negative_control_rate",
        _set("rates", "control_rate", value=-1000.0),
        ValueError,
        r"^controller\.control_period must be positive and finite, got -0\.001$",
    ),
    (
        "zero_plant_dt",
        _set("rates", "plant_dt", value=0.0),
        ValueError,
        r"^dt must be positive and finite, got 0$",
    ),
    (
        "negative_plant_dt",
        _set("rates", "plant_dt", value=-1e-4),
        ValueError,
        r"^dt must be positive and finite, got -1e-04$",
    ),
    (
        "inf_plant_dt",
        _set("rates", "plant_dt", value=math.inf),
        ValueError,
        r"^dt must be positive and finite, got inf$",
    ),
    (
        "nan_max_joint_speed",
        _set("controller", "max_joint_speed", value=math.nan),
        ValueError,
        r"^settings\.max_joint_speed must be positive and finite, got nan$",
    ),
    (
        "regularization_above_warning",
        _set("controller", "regularization_onset", value=0.06),
        ValueError,
        r"^controller\.regularization_onset must be in \[0, singularity_warning\], got 0\.06$",
    ),
    (
        "wrong_length_initial_q",
        _set("initial", "q", value=[1.0, 0.5, -0.4]),
        ValueError,
        r"initial\.q",
    ),
    (
        "wrong_length_initial_seed",
        _set("initial", "seed", value=[1.0, 0.5, -0.4]),
        ValueError,
        r"initial\.seed",
    ),
    ("unknown_inverse", _set("controller", "inverse", value="pinv"), ValueError, r"inverse"),
]


@pytest.mark.parametrize(
    ("mutate", "error", "key"),
    [case[1:] for case in BAD_FILES],
    ids=[case[0] for case in BAD_FILES],
)
def test_bad_scenario_file_names_the_key(mutate, error, key, paper, tmp_path):
    data = paper.to_dict()
    mutate(data)
    file = tmp_path / "bad.toml"
    file.write_text(tomli_w.dumps(data), encoding="utf-8")
    with pytest.raises(error) as caught:
        nf.load_scenario(file)
    assert re.search(key, str(caught.value)), f"{key!r} not in {str(caught.value)!r}"


def test_bad_toml_syntax_and_missing_file(tmp_path):
    file = tmp_path / "broken.toml"
    file.write_text("[wall\nstiffness = 1", encoding="utf-8")
    with pytest.raises(ValueError, match="TOML"):
        nf.load_scenario(file)
    with pytest.raises(ValueError, match="cannot read"):
        nf.load_scenario(tmp_path / "missing.toml")


def test_control_period_must_be_a_whole_multiple_of_the_plant_step(paper):
    with pytest.raises(ValueError, match="whole multiple"):
        paper.with_changes(plant_dt=3e-4)
    with pytest.raises(ValueError, match="whole multiple"):
        paper.with_changes(control_rate=1500.0)
    # Within 1e-9 relative it is a multiple; beyond it is not.
    assert paper.with_changes(plant_dt=1e-4 * (1 + 1e-11)).control_decimation == 10
    with pytest.raises(ValueError, match="whole multiple"):
        paper.with_changes(plant_dt=1e-4 * (1 + 1e-7))
    # A plant step longer than the control period is no multiple either.
    with pytest.raises(ValueError, match="whole multiple"):
        paper.with_changes(plant_dt=2e-3)


# ---------------------------------------------------------------------------------------------
# Stiff contacts, divergence, unreachable starts.


def test_default_scenario_does_not_warn():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        nf.paper_scenario()
        nf.paper_scenario(obstacle=False, control_rate=500.0)


def test_stiff_wall_warns(paper):
    with pytest.warns(nf.StiffContactWarning, match="wall"):
        paper.with_changes(wall=nf.Wall(stiffness=1e9))


def test_stiff_obstacle_warns(paper):
    with pytest.warns(nf.StiffContactWarning, match=r"obstacles\[0\]"):
        paper.with_changes(obstacles=(nf.Obstacle(stiffness=1e9),))


def test_stiff_scenario_file_warns(paper, tmp_path):
    data = paper.to_dict()
    data["wall"]["stiffness"] = 1e9
    file = tmp_path / "stiff.toml"
    file.write_text(tomli_w.dumps(data), encoding="utf-8")
    with pytest.warns(nf.StiffContactWarning):
        nf.load_scenario(file)


def _assert_diverged(result, full_steps, full_samples):
    assert result.status == "diverged"
    assert 0 < result.plant_steps < full_steps
    assert 0 < len(result.t) < full_samples
    for name in LOG_ARRAYS:
        values = getattr(result, name)
        assert len(values) == len(result.t), name
        assert np.all(np.isfinite(values)), f"{name} has non-finite entries"
    metrics = result.metrics()
    assert metrics["stable"] is False
    measured = result.t[-1] >= 0.2 - 1e-12  # the metrics window starts at t = 0.2 s
    for name, value in metrics.items():
        if measured or name in (
            "stable",
            "contact_time_s",
            "wall_contact_lost_s",
            "obstacle_force_mean_contact_n",
        ):
            assert math.isfinite(value), f"metric {name} = {value}"
        else:
            # Nothing was measured before the divergence: NaN, never a perfect-looking zero.
            assert math.isnan(value), f"metric {name} = {value}"


def test_stiff_wall_with_a_long_step_diverges(paper):
    with pytest.warns(nf.StiffContactWarning):
        scenario = paper.with_changes(wall=nf.Wall(stiffness=1e9), plant_dt=1e-3)
    result = nf.simulate(scenario)
    _assert_diverged(result, full_steps=2183, full_samples=2183)


def test_huge_gains_diverge(paper):
    scenario = paper.with_changes(gains=nf.ControllerGains(kv=np.diag([1e4, 1e4])))
    result = nf.simulate(scenario)
    _assert_diverged(result, full_steps=21833, full_samples=2184)
    # The run stopped at the joint-speed limit or at a non-finite state, not after the full run.
    assert result.plant_steps <= 10 * len(result.t)


def test_max_joint_speed_stops_the_run(paper):
    # A tiny joint-speed limit: the default run itself "diverges" at once by this rule.
    result = nf.simulate(paper.with_changes(max_joint_speed=1e-3))
    _assert_diverged(result, full_steps=21833, full_samples=2184)
    assert np.abs(result.dq).max() < 1e-3  # every logged state was below the limit


def test_unreachable_start_raises(paper):
    # Refused by the reach check, before the search, naming the field...
    with pytest.raises(ValueError, match=r"^path\.x_start = -2\.0 m: .* beyond the arm's reach"):
        paper.with_changes(path=nf.TaskPath(x_start=-2.0))
    # ... and the C++ search refuses an unreachable target by itself too.
    with pytest.raises(nf.InitialPoseError, match="out of reach"):
        find_initial_pose(
            paper.robot, paper.secondary, (-2.0, 0.65), paper.initial_q, nf.InitialPoseSettings()
        )
    assert issubclass(nf.InitialPoseError, ValueError)


def test_non_converging_initial_pose_raises(paper):
    with pytest.raises(nf.InitialPoseError):
        paper.with_changes(initial=nf.InitialPoseSettings(max_iterations=3))


def test_explicit_initial_pose_is_used_as_given(paper):
    q = (1.0, 0.5, -0.4, -0.8)
    scenario = paper.with_changes(initial=nf.InitialPoseSettings(q=q))
    np.testing.assert_array_equal(scenario.initial_q, q)
    assert scenario.initial_pose_iterations == 0
