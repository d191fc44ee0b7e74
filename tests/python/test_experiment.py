"""The sampled closed loop: the force loop settling, and the paper's experiment
(docs/method.md#defaults).

These are end-to-end runs (controller at 1 kHz with zero-order hold, RK4 plant at 0.1 ms). The
limits are ours (docs/method.md#defaults; "error" means the max unless named RMS); the docstrings
give the values observed, so the margin is visible.
"""

from __future__ import annotations

import nsforce as nf
import numpy as np
import pytest

SETTLE_S = 0.3


def _ik(robot, q, target):
    """Newton steps with the pseudo-inverse (minimum-norm corrections) onto ``target``."""
    q = np.array(q, dtype=float)
    for _ in range(50):
        error = target - robot.tcp_position(q)
        if np.linalg.norm(error) < 1e-15:
            break
        q = q + np.linalg.pinv(robot.jacobian(q)) @ error
    assert np.linalg.norm(target - robot.tcp_position(q)) < 1e-13
    return q


@pytest.fixture(scope="module")
def runs():
    """The experiment's runs, each simulated once (~50 ms each)."""
    cache = {}

    def get(obstacle=True, inverse="dynamically_consistent", kn=5.0):
        key = (obstacle, inverse, kn)
        if key not in cache:
            result = nf.simulate(nf.paper_scenario(obstacle=obstacle, inverse=inverse, kn=kn))
            cache[key] = (result, result.metrics())
        return cache[key]

    return get


# ---------------------------------------------------------------------------------------------
# The force loop alone: hold still on the wall, start off the static penetration.


@pytest.mark.parametrize("penetration", [0.0, 0.002])
def test_force_settles_to_the_desired_force(penetration):
    # Normal loop ydd + (Kv_y + kf b_w) ydot + kf k_w pen = kf F_d: 100 rad/s, damping 0.7, so
    # |F_E,y - 10| < 1e-3 N is reached after ~0.12 s; observed ~1e-5 N from 0.3 s on.
    base = nf.paper_scenario(obstacle=False)
    target = np.array([-0.35, 0.65 + penetration])
    q0 = _ik(base.robot, base.initial_q, target)
    # A path that does not move (x_end == x_start needs ramp_time = 0): 0.5 s of holding still.
    path = nf.TaskPath(x_start=-0.35, x_end=-0.35, ramp_time=0.0, wait=0.0, hold=0.5)
    scenario = base.with_changes(path=path, initial=nf.InitialPoseSettings(q=tuple(q0)))
    np.testing.assert_array_equal(scenario.initial_q, q0)
    result = nf.simulate(scenario)
    assert result.status == "ok"
    assert len(result.t) == 500
    force = result.force[:, 1]
    # It starts where it should: 0 N on the surface, k_w * 2 mm = 20 N pressed in.
    assert force[0] == pytest.approx(1e4 * penetration, abs=1e-9)
    late = result.t >= SETTLE_S - 1e-12
    error = np.abs(force[late] - 10.0)
    assert error.max() < 1e-3, f"|F_E,y - 10| = {error.max():.3e} N after {SETTLE_S} s"
    assert np.all(result.force[:, 0] == 0.0)  # no friction, no tangential force
    # Holding still: the TCP stays at x_start and at the static penetration of 1 mm.
    assert np.abs(result.x[late, 0] + 0.35).max() < 1e-6
    assert np.abs(result.x[late, 1] - 0.651).max() < 1e-6
    assert result.metrics()["stable"] is True


# ---------------------------------------------------------------------------------------------
# The experiment.


def test_without_obstacle_tracks_path_and_force(runs):
    # Observed: tangential max 0.020 mm, force max 0.015 N.
    result, metrics = runs(obstacle=False)
    assert result.status == "ok"
    assert metrics["stable"] is True
    assert metrics["tangential_error_max_mm"] < 0.1
    assert metrics["force_error_max_n"] < 0.1
    assert metrics["obstacle_force_peak_n"] == 0.0
    assert metrics["contact_time_s"] == 0.0
    assert metrics["wall_contact_lost_s"] == 0.0
    # The TCP really travelled the path.
    assert result.x[-1, 0] == pytest.approx(0.25, abs=1e-4)
    assert result.x[:, 0].min() == pytest.approx(-0.35, abs=1e-4)


def test_with_obstacle_yields_and_keeps_the_task(runs):
    # Observed: tangential max 0.84 mm, force max 1.08 N, bar peak 24.9 N, contact 0.92 s.
    result, metrics = runs(obstacle=True)
    assert result.status == "ok"
    assert metrics["stable"] is True
    assert metrics["contact_time_s"] > 0.1  # the bar is really touched
    assert 0.0 < metrics["obstacle_force_peak_n"] < 100.0
    assert metrics["tangential_error_max_mm"] < 2.0
    assert metrics["force_error_max_n"] < 2.0
    assert metrics["wall_contact_lost_s"] == 0.0
    # The metrics agree with the log they summarise (t >= 0.2 s).
    used = result.t >= 0.2 - 1e-12
    bar = np.linalg.norm(result.obstacle_force[used], axis=1)
    assert metrics["obstacle_force_peak_n"] == pytest.approx(bar.max(), rel=1e-12)
    assert metrics["contact_time_s"] == pytest.approx(1e-3 * np.count_nonzero(bar > 0), rel=1e-9)
    force_error = np.abs(10.0 - result.force[used, 1])
    assert metrics["force_error_max_n"] == pytest.approx(force_error.max(), rel=1e-12)
    tangential = 1e3 * np.abs(result.x_desired[used, 0] - result.x[used, 0])
    assert metrics["tangential_error_max_mm"] == pytest.approx(tangential.max(), rel=1e-12)


@pytest.mark.parametrize("obstacle", [True, False], ids=["obstacle", "no_obstacle"])
def test_moore_penrose_projection_degrades_the_force(runs, obstacle):
    # Observed force_error_rms_n: obstacle 6.66 N (MP) vs 0.345 N (19x); no obstacle 1.67 N vs
    # 0.0068 N (250x).
    _, consistent = runs(obstacle=obstacle)
    _, moore_penrose = runs(obstacle=obstacle, inverse="moore_penrose")
    assert consistent["stable"] is True
    assert moore_penrose["stable"] is True
    assert moore_penrose["force_error_rms_n"] >= 5.0 * consistent["force_error_rms_n"]


def test_obstacle_force_grows_with_null_space_damping(runs):
    # Observed mean contact force 5.7 N (kn = 1), 13.8 N (kn = 5), 43.6 N (kn = 20): a low kn
    # is what makes the arm yield to the bar it does not know.
    means = []
    for kn in (1.0, 5.0, 20.0):
        result, metrics = runs(kn=kn)
        assert result.status == "ok"
        assert metrics["stable"] is True
        assert metrics["contact_time_s"] > 0.1
        means.append(metrics["obstacle_force_mean_contact_n"])
    assert means[0] < means[1] < means[2], means
