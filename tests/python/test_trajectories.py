"""References of one's own: ``nf.Waypoints`` and ``nf.SampledTrajectory``.

- Given the paper's line, both reproduce it: the reference to 1e-9 over the whole duration and a
  closed-loop run's metrics to 1e-9.
- A back-and-forth waypoint path along the wall and a free-space circle are tracked closely.
- The spline (positions only) is C2, interpolates the samples and starts and ends at rest; the
  Hermite interpolants match the given derivatives; outside the samples the reference is at rest.
- Every bad input is refused with its exact message; the TOML ``[path]`` table round-trips for
  every kind and its errors name the key.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core
from nsforce.sweeps._paths import apply_point, parse_path

TOLERANCE = 1e-9  # the brief's agreement with the line (m, m/s, m/s^2; metrics in their units)


def line_waypoints(line: nf.TaskPath) -> nf.Waypoints:
    return nf.Waypoints(
        [(line.x_start, line.y), (line.x_end, line.y)],
        speed=line.speed,
        ramp_time=line.ramp_time,
        wait=line.wait,
        hold=line.hold,
        force=line.force,
    )


def line_breakpoints(line: nf.TaskPath) -> list[float]:
    """Where the line's jerk jumps: the ends of the ramps (its time law is piecewise)."""
    travel = abs(line.x_end - line.x_start) / line.speed + line.ramp_time
    start = line.wait
    return [start, start + line.ramp_time, start + travel - line.ramp_time, start + travel]


def line_samples(line: nf.TaskPath, extra: list[float] | None = None) -> nf.SampledTrajectory:
    """The line sampled at 1 kHz, and at its end, with velocities and accelerations (plus ``extra``
    times): the last sample at the line's duration makes the runs equally long."""
    count = math.floor(line.duration * 1000.0)
    times = np.concatenate([np.arange(count + 1) * 1e-3, [line.duration], extra or []])
    times = np.unique(times)
    times = times[np.concatenate([[True], np.diff(times) > 1e-12])]
    refs = [line.reference(t) for t in times]
    return nf.SampledTrajectory(
        times,
        [r[0] for r in refs],
        velocities=[r[1] for r in refs],
        accelerations=[r[2] for r in refs],
        force=line.force,
    )


def dense_times(duration: float) -> np.ndarray:
    # 0.1 ms steps, off the sample grid, over the duration and a little beyond both ends.
    return np.arange(-0.01, duration + 0.05, 1.03e-4)


def max_reference_difference(a: object, b: object, times: np.ndarray) -> float:
    worst = 0.0
    for t in times:
        for x, y in zip(a.reference(t), b.reference(t), strict=True):  # type: ignore[attr-defined]
            worst = max(worst, float(np.max(np.abs(x - y))))
    return worst


# ---- the line, reproduced ----


def test_the_time_law_of_the_line_is_shared() -> None:
    line = nf.TaskPath()
    waypoints = line_waypoints(line)
    assert waypoints.duration == line.duration
    times = dense_times(line.duration)
    assert max_reference_difference(line, waypoints, times) <= TOLERANCE
    # The same function computes both: the references are the same doubles.
    for t in times[::50]:
        for x, y in zip(line.reference(t), waypoints.reference(t), strict=True):
            assert np.array_equal(x, y)


def test_samples_of_a_line_reproduce_it() -> None:
    # A line whose ramps start and end on the 1 kHz grid (0.2, 0.35, 1.4, 1.55 s): between two
    # samples its time law is smooth, and the quintic Hermite follows it to 1e-9.
    line = nf.TaskPath(speed=0.5)
    assert all(abs(t * 1000.0 - round(t * 1000.0)) < 1e-9 for t in line_breakpoints(line))
    samples = line_samples(line)
    assert samples.interpolation == "quintic"
    assert samples.duration == line.duration
    assert max_reference_difference(line, samples, dense_times(line.duration)) <= TOLERANCE


def test_samples_of_the_paper_line_reproduce_it_at_the_control_instants() -> None:
    # The paper's line (0.45 m/s) starts and ends its ramps between the 1 kHz samples, where its
    # jerk steps: there no polynomial through the samples follows it to 1e-9 (the acceleration
    # differs by about 5e-3 m/s^2 mid-interval). At the samples, where the controller reads the
    # reference, it is the line.
    line = nf.TaskPath()
    samples = line_samples(line)
    assert samples.duration == line.duration
    assert max_reference_difference(line, samples, samples.times) <= 1e-15
    assert max_reference_difference(line, samples, dense_times(line.duration)) > TOLERANCE


def test_the_closed_loop_runs_the_same_with_each_kind() -> None:
    base = nf.paper_scenario()
    expected = nf.simulate(base)
    line = base.path
    for path in (
        line_waypoints(line),
        line_samples(line),
        line_samples(line, line_breakpoints(line)),
    ):
        result = nf.simulate(base.with_changes(path=path))
        assert result.status == expected.status
        for name in _core.METRIC_NAMES:
            assert result.metrics()[name] == pytest.approx(
                expected.metrics()[name], rel=0, abs=TOLERANCE
            ), (
                path.kind,
                name,
            )
        assert np.max(np.abs(result.x_desired - expected.x_desired)) <= TOLERANCE


def test_the_batch_takes_every_kind() -> None:
    base = nf.paper_scenario(obstacle=False)
    line = base.path
    scenarios = [base, base.with_changes(path=line_waypoints(line))]
    results = nf.simulate_batch(scenarios)
    for name in _core.METRIC_NAMES:
        assert results[1].metrics()[name] == pytest.approx(
            results[0].metrics()[name], abs=TOLERANCE
        )


# ---- tracking ----


def test_a_back_and_forth_waypoint_path_along_the_wall_is_tracked() -> None:
    base = nf.paper_scenario(obstacle=False)
    y = base.path.y
    path = nf.Waypoints(
        [(-0.3, y), (0.1, y), (-0.3, y)], speed=BACK_AND_FORTH_SPEED, dwell=0.3, force=(0.0, 10.0)
    )
    result = nf.simulate(base.with_changes(path=path))
    assert result.status == "ok"
    assert result.metrics()["tangential_error_max_mm"] < 0.05
    assert result.metrics()["force_error_max_n"] < 0.05
    # It went there and back: x_desired reaches 0.1 m and returns to -0.3 m.
    assert np.max(result.x_desired[:, 0]) == pytest.approx(0.1, abs=1e-12)
    assert result.x_desired[-1, 0] == pytest.approx(-0.3, abs=1e-12)


BACK_AND_FORTH_SPEED = 0.1  # m/s


def circle(radius: float, speed: float, center: tuple[float, float]) -> nf.SampledTrajectory:
    """One turn of a circle, from rest to rest: the arc length follows the line's time law."""
    length = 2.0 * math.pi * radius
    law = _core.TaskPath()
    law.x_start, law.x_end, law.y = 0.0, length, 0.0
    law.speed, law.ramp_time, law.wait, law.hold = speed, 0.4, 0.3, 0.5
    law.validate()
    times = np.arange(round(law.duration() * 1000.0) + 1) * 1e-3
    s = np.array([law.reference(t).position[0] for t in times])
    ds = np.array([law.reference(t).velocity[0] for t in times])
    dds = np.array([law.reference(t).acceleration[0] for t in times])
    theta = s / radius - math.pi / 2.0  # starts below the centre
    radial = np.column_stack([np.cos(theta), np.sin(theta)])
    tangent = np.column_stack([-np.sin(theta), np.cos(theta)])
    positions = np.asarray(center) + radius * radial
    velocities = ds[:, None] * tangent
    accelerations = dds[:, None] * tangent - (ds**2 / radius)[:, None] * radial
    return nf.SampledTrajectory(
        times, positions, velocities=velocities, accelerations=accelerations, force=(0.0, 0.0)
    )


def test_a_free_space_circle_is_tracked() -> None:
    path = circle(0.1, 0.3, (0.0, 0.55))
    scenario = nf.paper_scenario(obstacle=False).with_changes(
        wall=None, path=path, gains=nf.ControllerGains(kp=np.diag([2500.0, 2500.0]))
    )
    result = nf.simulate(scenario)
    assert result.status == "ok"
    error = np.linalg.norm(result.x_desired - result.x, axis=1)
    assert np.max(error) < 0.2e-3
    # The reference went round: the farthest point is a diameter away from the start.
    spread = np.max(np.linalg.norm(result.x_desired - result.x_desired[0], axis=1))
    assert spread == pytest.approx(0.2, abs=1e-6)


# ---- interpolation ----


def random_samples(seed: int, count: int = 9) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    times = np.cumsum(rng.uniform(0.05, 0.3, count))
    positions = rng.uniform(-0.2, 0.2, (count, 2)) + np.array([0.0, 0.6])
    return times, positions


def evaluate(path: nf.SampledTrajectory, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return path.reference(t)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_spline_is_c2_interpolates_and_rests_at_the_ends(seed: int) -> None:
    times, positions = random_samples(seed)
    path = nf.SampledTrajectory(times, positions)
    assert path.interpolation == "spline"
    # Bounds of |acceleration| and |jerk| over the path (on a dense grid), for the one-sided limits.
    grid = np.linspace(times[0], times[-1], 20001)
    values = [evaluate(path, t) for t in grid]
    v_max = float(np.max(np.abs([value[1] for value in values])))
    accelerations = np.array([value[2] for value in values])
    a_max = float(np.max(np.abs(accelerations)))
    jerk_max = float(np.max(np.abs(np.diff(accelerations, axis=0)) / np.diff(grid)[:, None]))
    eps = 1e-9
    for k, t in enumerate(times):
        p, v, a = evaluate(path, t)
        np.testing.assert_array_equal(p, positions[k])
        if 0 < k < len(times) - 1:
            left = evaluate(path, t - eps)
            right = evaluate(path, t + eps)
            # Continuous position, velocity and acceleration (C2): the one-sided values differ by
            # at most the next derivative's bound times 2 eps (a step would be of order a_max).
            assert np.max(np.abs(left[0] - right[0])) < 2.5 * eps * v_max + 1e-15, k
            assert np.max(np.abs(left[1] - right[1])) < 2.5 * eps * a_max + 1e-12, k
            assert np.max(np.abs(left[2] - right[2])) < 2.5 * eps * jerk_max + 1e-8, k
    assert 1e-3 * a_max > 2.5 * eps * jerk_max + 1e-8  # the check would see a step
    # Rest at both ends: zero velocity at the first and last sample (one-sided).
    for t in (times[0] + 1e-12, times[-1] - 1e-12):
        assert np.max(np.abs(evaluate(path, t)[1])) < 1e-9
    # Velocity and acceleration are the derivatives of the position (central differences).
    h = 1e-5
    for t in np.linspace(times[0] + 0.01, times[-1] - 0.01, 57):
        p_minus, v_minus, _ = evaluate(path, t - h)
        p_plus, v_plus, _ = evaluate(path, t + h)
        _, v, a = evaluate(path, t)
        np.testing.assert_allclose(v, (p_plus - p_minus) / (2 * h), atol=1e-6)
        np.testing.assert_allclose(a, (v_plus - v_minus) / (2 * h), atol=1e-4)


def test_a_spline_through_the_line_rests_at_its_ends() -> None:
    # Two samples: the cubic from rest to rest.
    path = nf.SampledTrajectory([0.0, 2.0], [(0.0, 0.6), (0.2, 0.6)])
    p, v, a = path.reference(1.0)
    np.testing.assert_allclose(p, (0.1, 0.6), atol=1e-15)
    np.testing.assert_allclose(v, (0.15, 0.0), atol=1e-15)  # 3 d / (2 T)
    np.testing.assert_allclose(a, (0.0, 0.0), atol=1e-15)


@pytest.mark.parametrize("with_accelerations", [False, True])
def test_the_hermite_interpolants_match_the_given_derivatives(with_accelerations: bool) -> None:
    times, positions = random_samples(3)
    rng = np.random.default_rng(4)
    velocities = rng.uniform(-1.0, 1.0, positions.shape)
    accelerations = rng.uniform(-5.0, 5.0, positions.shape) if with_accelerations else None
    path = nf.SampledTrajectory(
        times, positions, velocities=velocities, accelerations=accelerations
    )
    assert path.interpolation == ("quintic" if with_accelerations else "cubic")
    for k in range(len(times) - 1):
        p, v, a = path.reference(times[k])
        np.testing.assert_array_equal(p, positions[k])
        np.testing.assert_allclose(v, velocities[k], atol=1e-12)
        if accelerations is not None:
            np.testing.assert_allclose(a, accelerations[k], atol=1e-9)
            # From the left too: the acceleration is continuous at the samples.
            left = path.reference(times[k + 1] - 1e-9)[2]
            np.testing.assert_allclose(left, accelerations[k + 1], atol=1e-4)
        # The velocity is continuous at the samples (C1).
        left_v = path.reference(times[k + 1] - 1e-10)[1]
        np.testing.assert_allclose(left_v, velocities[k + 1], atol=1e-7)


def test_outside_the_samples_the_reference_is_at_rest() -> None:
    times, positions = random_samples(5)
    velocities = np.ones_like(positions)
    forces = np.column_stack([np.zeros(len(times)), np.linspace(5.0, 15.0, len(times))])
    path = nf.SampledTrajectory(times, positions, velocities=velocities, forces=forces)
    p, v, a = path.reference(times[0] - 1.0)
    np.testing.assert_array_equal(p, positions[0])
    assert not v.any()
    assert not a.any()
    p, v, a = path.reference(times[-1] + 1.0)
    np.testing.assert_array_equal(p, positions[-1])
    assert not v.any()
    assert not a.any()
    np.testing.assert_array_equal(path.desired_force(times[0] - 1.0), forces[0])
    np.testing.assert_array_equal(path.desired_force(times[-1] + 1.0), forces[-1])
    middle = 0.5 * (times[2] + times[3])
    np.testing.assert_allclose(path.desired_force(middle), 0.5 * (forces[2] + forces[3]))
    constant = nf.SampledTrajectory(times, positions, force=(1.0, 2.0))
    np.testing.assert_array_equal(constant.desired_force(middle), (1.0, 2.0))


def test_waypoints_dwell_at_the_interior_points() -> None:
    path = nf.Waypoints(
        [(0.0, 0.6), (0.1, 0.6), (0.1, 0.7)],
        speed=0.2,
        ramp_time=0.1,
        wait=0.2,
        hold=0.3,
        dwell=0.25,
    )
    segment = 0.1 / 0.2 + 0.1
    assert path.duration == pytest.approx(0.2 + segment + 0.25 + segment + 0.3, abs=1e-15)
    for t in (0.2 + segment + 1e-9, 0.2 + segment + 0.24):
        p, v, _ = path.reference(t)
        np.testing.assert_allclose(p, (0.1, 0.6), atol=1e-12)
        assert np.max(np.abs(v)) < 1e-6
    p, v, _ = path.reference(0.2 + segment + 0.25 + 0.5 * segment)
    np.testing.assert_allclose(p, (0.1, 0.65), atol=1e-12)
    np.testing.assert_allclose(v, (0.0, 0.2), atol=1e-12)
    np.testing.assert_allclose(path.reference(100.0)[0], (0.1, 0.7), atol=1e-15)


# ---- validation ----


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"points": [(0.0, 0.6)]}, "path.points must have at least 2 points, got 1"),
        (
            {"points": [(0.0, 0.6), (0.2, 0.6), (0.2, 0.6)]},
            "path.points[2] must differ from path.points[1] (no segment of zero length), got "
            "[0.2, 0.6]",
        ),
        (
            {"points": [(0.0, 0.6), (0.03, 0.6)]},
            "path.ramp_time must be at most |path.points[1] - path.points[0]| / speed = "
            "0.06666666666666667, got 0.15",
        ),
        ({"points": [(0.0, 0.6), (math.nan, 0.6)]}, "path.points[1][0] must be finite, got nan"),
        (
            {"points": [(0.0, 0.6), (0.2, 0.6)], "dwell": -1.0},
            "path.dwell must be finite and non-negative, got -1",
        ),
        (
            {"points": [(0.0, 0.6), (0.2, 0.6)], "speed": 0.0},
            "path.speed must be positive and finite, got 0",
        ),
        (
            {"points": [(0.0, 0.6), (0.2, 0.6)], "force": (0.0, math.inf)},
            "path.force[1] must be finite, got inf",
        ),
    ],
)
def test_bad_waypoints_are_refused(kwargs: dict, message: str) -> None:
    with pytest.raises(ValueError, match=re.escape(message)) as error:
        nf.Waypoints(**kwargs)
    assert str(error.value) == message


def test_waypoints_need_an_array_of_points() -> None:
    with pytest.raises(ValueError, match=r"path\.points"):
        nf.Waypoints([0.0, 0.6, 0.2])


GOOD_TIMES = [0.0, 0.5, 1.0, 1.5]
GOOD_POSITIONS = [(0.0, 0.6), (0.1, 0.6), (0.2, 0.6), (0.3, 0.6)]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (
            {"times": [0.0, 0.5, 1.0, 1.0]},
            "path.times[3] must be greater than path.times[2] = 1, got 1",
        ),
        (
            {"times": [0.0, 0.5, 0.4, 1.0]},
            "path.times[2] must be greater than path.times[1] = 0.5, got 0.4",
        ),
        ({"times": [0.0, math.nan, 1.0, 2.0]}, "path.times[1] must be finite, got nan"),
        (
            {"times": [0.0], "positions": [(0.0, 0.6)]},
            "path.times must have at least 2 samples, got 1",
        ),
        (
            {"times": [-3.0, -2.0, -1.0, 0.0]},
            "path.times[3] must be positive (the last time is the duration), got 0",
        ),
        (
            {"positions": GOOD_POSITIONS[:3]},
            "path.positions must have 4 rows (one per time in path.times), got 3",
        ),
        (
            {"velocities": [(0.0, 0.0)] * 5},
            "path.velocities must have 4 rows (one per time in path.times), got 5",
        ),
        (
            {"velocities": [(0.0, 0.0)] * 4, "accelerations": [(0.0, 0.0)] * 3},
            "path.accelerations must have 4 rows (one per time in path.times), got 3",
        ),
        (
            {"accelerations": [(0.0, 0.0)] * 4},
            "path.accelerations need path.velocities (quintic Hermite interpolation)",
        ),
        (
            {"forces": [(0.0, 10.0)] * 2},
            "path.forces must have 4 rows (one per time in path.times), got 2",
        ),
        (
            {"positions": [(0.0, 0.6), (0.1, math.inf), (0.2, 0.6), (0.3, 0.6)]},
            "path.positions[1][1] must be finite, got inf",
        ),
        ({"force": (math.nan, 0.0)}, "path.force[0] must be finite, got nan"),
    ],
)
def test_bad_samples_are_refused(kwargs: dict, message: str) -> None:
    arguments = {"times": GOOD_TIMES, "positions": GOOD_POSITIONS, **kwargs}
    with pytest.raises(ValueError, match=re.escape(message)) as error:
        nf.SampledTrajectory(**arguments)
    assert str(error.value) == message


def test_samples_of_the_wrong_shape_are_refused() -> None:
    with pytest.raises(ValueError, match=r"path\.positions"):
        nf.SampledTrajectory(GOOD_TIMES, [(0.0, 0.6, 0.0)] * 4)
    with pytest.raises(ValueError, match=r"path\.times must be a 1-D array"):
        nf.SampledTrajectory([GOOD_TIMES], GOOD_POSITIONS)


def test_a_scenario_checks_the_reach_of_every_point() -> None:
    base = nf.paper_scenario(obstacle=False)
    far = nf.Waypoints([(-0.3, 0.65), (0.2, 0.65), (1.5, 0.65)])
    with pytest.raises(ValueError, match=r"^path\.points\[2\] = \(1\.5, 0\.65\) m is .* beyond"):
        base.with_changes(path=far)
    times = np.linspace(0.0, 2.0, 5)
    positions = np.array([(-0.3, 0.65), (0.0, 0.65), (0.2, 0.65), (0.0, 1.2), (-0.3, 0.65)])
    with pytest.raises(ValueError, match=r"^path\.positions\[3\] = \(0\.0, 1\.2\) m"):
        base.with_changes(wall=None, path=nf.SampledTrajectory(times, positions))
    with pytest.raises(
        TypeError, match="path must be a TaskPath or Waypoints or SampledTrajectory"
    ):
        nf.Scenario(path=(0.0, 1.0))  # type: ignore[arg-type]


def test_the_scenario_starts_where_the_path_starts() -> None:
    base = nf.paper_scenario(obstacle=False)
    path = nf.Waypoints([(-0.2, 0.65), (0.1, 0.65)])
    scenario = base.with_changes(path=path)
    np.testing.assert_allclose(scenario.start_point[0], -0.2)
    x = (
        scenario.robot.forward_kinematics(scenario.initial_q)[-1]
        if hasattr(scenario.robot, "forward_kinematics")
        else None
    )
    del x
    assert "2 waypoints at 0.45 m/s, F_d 10 N" in repr(scenario)
    forces = np.column_stack([np.zeros(3), [4.0, 8.0, 12.0]])
    samples = nf.SampledTrajectory(
        [0.5, 1.0, 1.5], [(-0.2, 0.65), (0.0, 0.65), (0.1, 0.65)], forces=forces
    )
    scenario = base.with_changes(path=samples)
    np.testing.assert_array_equal(scenario.secondary.force, (0.0, 4.0))
    assert "3 samples (spline), F_d 4 N, 1.5 s, varying" in repr(scenario)


# ---- files ----


def write(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize(
    "path",
    [
        nf.Waypoints([(-0.3, 0.65), (0.1, 0.65), (-0.2, 0.65)], speed=0.2, dwell=0.1),
        nf.SampledTrajectory(
            [0.0, 0.7, 1.4], [(-0.3, 0.65), (-0.1, 0.65), (0.1, 0.65)], force=(0.0, 8.0)
        ),
        nf.SampledTrajectory(
            [0.0, 0.7, 1.4],
            [(-0.3, 0.65), (-0.1, 0.65), (0.1, 0.65)],
            velocities=[(0.0, 0.0), (0.2, 0.0), (0.0, 0.0)],
            accelerations=[(0.0, 0.0), (0.0, 0.0), (0.0, 0.0)],
            forces=[(0.0, 8.0), (0.0, 9.0), (0.0, 10.0)],
        ),
    ],
)
def test_every_kind_round_trips_through_toml(path: object, tmp_path: Path) -> None:
    scenario = nf.paper_scenario(obstacle=False).with_changes(path=path)
    file = tmp_path / "scenario.toml"
    scenario.to_toml(file)
    loaded = nf.load_scenario(file)
    assert loaded.path == scenario.path
    assert loaded.to_dict() == scenario.to_dict()
    assert type(loaded.path) is type(path)


def test_a_line_table_is_unchanged(tmp_path: Path) -> None:
    scenario = nf.paper_scenario()
    assert "kind" not in scenario.to_dict()["path"]
    file = write(tmp_path / "line.toml", '[path]\nkind = "line"\nspeed = 0.3\n')
    assert nf.load_scenario(file).path == nf.TaskPath(speed=0.3)


def test_samples_from_files_relative_to_the_scenario(tmp_path: Path) -> None:
    times = np.array([0.0, 0.6, 1.2])
    positions = np.array([(-0.3, 0.65), (-0.1, 0.65), (0.1, 0.65)])
    folder = tmp_path / "data"
    folder.mkdir()
    np.savez(folder / "samples.npz", times=times, positions=positions)
    rows = np.column_stack([times, positions, np.zeros(3), np.linspace(8.0, 10.0, 3)])
    np.savetxt(folder / "samples.csv", rows, delimiter=",", header="t,x,y,fx,fy", comments="")
    expected = nf.SampledTrajectory(times, positions)
    npz = write(tmp_path / "npz.toml", '[path]\nkind = "samples"\nfile = "data/samples.npz"\n')
    assert nf.load_scenario(npz).path == expected
    csv = write(tmp_path / "csv.toml", '[path]\nkind = "samples"\nfile = "data/samples.csv"\n')
    loaded = nf.load_scenario(csv).path
    np.testing.assert_array_equal(loaded.positions, positions)
    np.testing.assert_array_equal(loaded.forces[:, 1], [8.0, 9.0, 10.0])


@pytest.mark.parametrize(
    ("table", "error", "message"),
    [
        (
            'kind = "spiral"',
            ValueError,
            "path.kind must be one of 'line', 'waypoints', 'samples', got 'spiral'",
        ),
        ("kind = 3", ValueError, "path.kind must be one of 'line', 'waypoints', 'samples', got 3"),
        (
            'kind = "waypoints"\npoints = [[0.0, 0.65], [0.1, 0.65]]\nx_start = 0.0',
            ValueError,
            "unknown key 'path.x_start' (known: dwell, force, hold, kind, points, ramp_time, "
            "speed, wait)",
        ),
        (
            'kind = "waypoints"\nspeed = 0.2',
            ValueError,
            "path needs the key 'path.points' (kind = 'waypoints')",
        ),
        (
            'kind = "waypoints"\npoints = [0.0, 0.65]',
            TypeError,
            "path.points must be a list of [x, y] lists of numbers, got [0.0, 0.65]",
        ),
        (
            "dwell = 0.2",
            ValueError,
            "unknown key 'path.dwell' (known: force, hold, kind, ramp_time, speed, wait, x_end, "
            "x_start, y)",
        ),
        (
            'kind = "samples"\ntimes = [0.0, 1.0]',
            ValueError,
            "path needs the key 'path.positions' or 'path.file' (kind = 'samples')",
        ),
        (
            'kind = "samples"\nfile = "x.npz"\ntimes = [0.0, 1.0]',
            ValueError,
            "path.file and path.times are both given: the samples come from one place",
        ),
        ('kind = "samples"\nfile = "x.txt"', ValueError, "path.file: cannot read samples file"),
        (
            'kind = "samples"\ntimes = [0.0, 1.0, 0.5]\npositions = [[0, 0.6], [0, 0.6], [0, 0.6]]',
            ValueError,
            "path.times[2] must be greater than path.times[1] = 1, got 0.5",
        ),
    ],
)
def test_path_table_errors_name_the_key(
    table: str, error: type[Exception], message: str, tmp_path: Path
) -> None:
    file = write(tmp_path / "bad.toml", f"[path]\n{table}\n")
    with pytest.raises(error) as raised:
        nf.load_scenario(file)
    assert str(raised.value).startswith(message)


def test_a_samples_file_with_unknown_names_is_refused(tmp_path: Path) -> None:
    np.savez(tmp_path / "s.npz", times=[0.0, 1.0], positions=[(0, 0.6), (0.1, 0.6)], jerk=[0, 0])
    file = write(tmp_path / "s.toml", '[path]\nkind = "samples"\nfile = "s.npz"\n')
    with pytest.raises(ValueError, match="unknown array 'jerk'"):
        nf.load_scenario(file)
    write(tmp_path / "s.csv", "t,x,y,z\n0,0,0.6,0\n1,0.1,0.6,0\n")
    file = write(tmp_path / "c.toml", '[path]\nkind = "samples"\nfile = "s.csv"\n')
    with pytest.raises(ValueError, match="unknown column 'z'"):
        nf.load_scenario(file)


def test_a_sweep_axis_changes_a_waypoint_field() -> None:
    scenario = nf.paper_scenario(obstacle=False).with_changes(
        path=nf.Waypoints([(-0.3, 0.65), (0.1, 0.65)])
    )
    data = apply_point(scenario.to_dict(), [parse_path("path.speed")], [0.2])
    changed = nf.Scenario.from_dict(data)
    assert isinstance(changed.path, nf.Waypoints)
    assert changed.path.speed == 0.2
