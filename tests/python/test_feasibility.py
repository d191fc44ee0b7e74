"""Scenarios that cannot do what they say are refused before they run; runs that do not do what
was asked finish under a status that says so (docs/scenarios.md#feasibility)."""

from __future__ import annotations

import subprocess
import sys

import nsforce as nf
import numpy as np
import pytest
from nsforce.simulation import LEFT_PATH_MM, LEFT_WALL_S, run_status


@pytest.fixture(scope="module")
def paper() -> nf.Scenario:
    return nf.paper_scenario()


# ---- refused before the run ----
def test_an_empty_scenario_file_is_refused(tmp_path):
    file = tmp_path / "empty.toml"
    file.write_text("# nothing here\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"empty\.toml: the scenario file is empty"):
        nf.load_scenario(file)


def test_the_command_line_refuses_an_empty_scenario_file(tmp_path):
    file = tmp_path / "empty.toml"
    file.write_text("", encoding="utf-8")
    ran = subprocess.run(
        [sys.executable, "-m", "nsforce", "run", str(file), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert ran.returncode != 0
    assert "the scenario file is empty" in ran.stderr
    assert "Traceback" not in ran.stderr
    assert not (tmp_path / "out" / "log.npz").exists()


def test_a_sweep_file_without_axes_is_refused(tmp_path):
    file = tmp_path / "sweep.toml"
    file.write_text("[base]\nfile = 'paper'\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"the sweep has no \[\[axes\]\]"):
        nf.load_sweep(file)
    file.write_text("", encoding="utf-8")
    with pytest.raises(ValueError, match=r"the sweep has no \[\[axes\]\]"):
        nf.load_sweep(file)


def test_a_path_beyond_the_reach_is_refused_naming_its_end(paper):
    with pytest.raises(
        ValueError,
        match=r"^path\.x_end = 3\.0 m: the TCP would be at \(3\.0, 0\.651\) m along the wall, "
        r"3\.06982 m from the base, beyond the arm's reach of 1\.0 m$",
    ):
        paper.with_changes(path=nf.TaskPath(x_end=3.0))


def test_a_path_beyond_the_reach_without_a_wall_is_measured_along_path_y(paper):
    with pytest.raises(ValueError, match=r"^path\.x_start = -0\.9 m: .* along path\.y"):
        paper.with_changes(wall=None, path=nf.TaskPath(x_start=-0.9, y=0.65, force=(0.0, 0.0)))
    # Within reach along path.y it builds.
    assert paper.with_changes(wall=None, path=nf.TaskPath(force=(0.0, 0.0))).dof == 4


def test_a_wall_beyond_the_reach_is_refused(paper):
    with pytest.raises(ValueError, match=r"^wall\.y = 1\.5 m: the TCP can never touch the wall"):
        paper.with_changes(wall=nf.Wall(y=1.5))
    with pytest.raises(ValueError, match=r"^wall\.y = -1\.0 m"):
        paper.with_changes(wall=nf.Wall(y=-1.0))


def test_the_reach_bound_is_the_sum_of_the_link_lengths(paper):
    # A path end just inside the reach along the wall builds (the start is searched, not the end).
    reach = float(np.sum(paper.robot.lengths))
    height = float(paper.start_point[1])
    inside = float(np.sqrt(reach**2 - height**2)) - 1e-6
    assert paper.with_changes(path=nf.TaskPath(x_end=inside)).dof == 4
    with pytest.raises(ValueError, match=r"^path\.x_end"):
        paper.with_changes(path=nf.TaskPath(x_end=inside + 2e-6))


# ---- finished, under a status that names what happened ----
def test_a_run_blocked_off_its_path_finishes_as_left_path(paper):
    blocked = paper.with_changes(obstacles=(nf.Obstacle(center=(-0.1, 0.62), radius=0.03),))
    result = nf.simulate(blocked)
    metrics = result.metrics()
    assert result.status == "left_path"
    assert metrics["tangential_error_max_mm"] > LEFT_PATH_MM
    assert metrics["stable"]
    # The whole log and the metrics are there: the run reached the end of the path's time.
    assert result.t[-1] == pytest.approx(blocked.duration, abs=blocked.control_period)
    assert np.all(np.isfinite(result.q))
    # The batch gives the same status.
    (batch,) = nf.simulate_batch([blocked])
    assert batch.status == "left_path"
    assert nf.simulate_batch_metrics([blocked])["status"][0] == "left_path"


def test_the_moore_penrose_projection_loses_the_wall_and_says_so(paper):
    result = nf.simulate(paper.with_changes(inverse="moore_penrose"))
    metrics = result.metrics()
    assert result.status == "left_wall"
    assert metrics["wall_contact_lost_s"] > LEFT_WALL_S
    assert metrics["stable"]
    assert nf.simulate(paper).status == "ok"


def test_the_status_rule_in_order():
    metrics = {"tangential_error_max_mm": 0.0, "wall_contact_lost_s": 0.0}
    assert run_status(False, metrics, True) == "ok"
    assert run_status(True, metrics, True) == "diverged"
    off_wall = {**metrics, "wall_contact_lost_s": LEFT_WALL_S * 1.01}
    assert run_status(False, off_wall, True) == "left_wall"
    assert run_status(False, off_wall, False) == "ok"  # no wall to press: nothing was lost
    off_path = {**off_wall, "tangential_error_max_mm": LEFT_PATH_MM * 1.01}
    assert run_status(False, off_path, True) == "left_path"
    assert run_status(True, off_path, True) == "diverged"
    at_bounds = {"tangential_error_max_mm": LEFT_PATH_MM, "wall_contact_lost_s": LEFT_WALL_S}
    assert run_status(False, at_bounds, True) == "ok"  # the bounds themselves are still ok


def test_a_sweep_row_says_left_wall_with_its_metrics():
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [{"name": "controller.inverse", "values": ["dynamically_consistent", "moore_penrose"]}],
        metrics=["wall_contact_lost_s", "tangential_error_max_mm"],
    )
    frame = nf.run_sweep(sweep, threads=2)
    assert list(frame["status"]) == ["ok", "left_wall"]
    assert frame.loc[1, "message"].startswith("left the wall: no contact for 0.767 s")
    assert frame.loc[1, "wall_contact_lost_s"] > LEFT_WALL_S
    assert np.isfinite(frame.loc[1, "tangential_error_max_mm"])
