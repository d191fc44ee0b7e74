"""``nsforce run panda`` and ``nsforce compare panda``: their files, figures and errors.

The runs happen once per module (fixtures); the figures' data are checked against the log.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import cli
from nsforce.plotting import spatial as spatial_plots
from nsforce.scenarios.panda import panda_scenario
from nsforce.scenarios.spatial_variants import (
    MUJOCO_VARIANTS,
    PANDA_COMPARISON_FIGURES,
    PANDA_VARIANTS,
)
from nsforce.spatial_simulation import SPATIAL_METRIC_NAMES
from PIL import Image


def run_cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def panda_run(tmp_path_factory) -> tuple[Path, int, str]:
    out = tmp_path_factory.mktemp("panda")
    code, stdout, _ = run_cli("run", "panda", "--out", str(out))
    return out, code, stdout


def test_run_panda_writes_its_figures_log_metrics_and_animation(panda_run) -> None:
    out, code, stdout = panda_run
    assert code == 0
    names = {*spatial_plots.SPATIAL_FIGURES, "log.npz", "metrics.json", "scenario.toml"}
    names.add("animation.gif")
    assert {path.name for path in out.iterdir()} == names
    assert f"wrote {len(names)} files" in stdout
    assert "pose task, nsforce plant): status ok" in stdout
    for name in spatial_plots.SPATIAL_FIGURES:
        with Image.open(out / name) as image:
            assert image.format == "PNG"
            assert image.size[0] >= 900
    with Image.open(out / "animation.gif") as gif:
        assert gif.n_frames >= 30  # 15 fps over 2.35 s
    metrics = json.loads((out / "metrics.json").read_text())
    assert list(metrics) == list(SPATIAL_METRIC_NAMES)
    result = nf.load_result(out / "log.npz")
    assert result.metrics() == pytest.approx(metrics)


def test_the_figures_plot_the_logged_errors_and_forces(panda_run) -> None:
    out, _, _ = panda_run
    result = nf.load_result(out / "log.npz")
    scenario = panda_scenario()
    error = spatial_plots.path_error_mm(result)
    window = result.t >= scenario.metrics_start
    assert error[window].max() == pytest.approx(result.metrics()["tangential_error_max_mm"])
    np.testing.assert_allclose(
        spatial_plots.orientation_error_mrad(result),
        1e3 * np.linalg.norm(result.orientation_error, axis=1),
    )
    np.testing.assert_array_equal(result.normal_force, -result.wrench[:, 2])
    ax = spatial_plots.plot_spatial_obstacle_force(result)
    (line,) = ax.get_lines()
    np.testing.assert_array_equal(line.get_ydata(), np.linalg.norm(result.obstacle_force, axis=1))
    poses = spatial_plots.plot_spatial_poses(result, scenario)
    assert len(poses.get_lines()) >= 12  # a snapshot every 0.2 s and the TCP's path


def test_the_position_task_and_the_errors_of_run_panda(tmp_path) -> None:
    code, stdout, _ = run_cli(
        "run", "panda", "--task", "position", "--out", str(tmp_path), "--no-animation"
    )
    assert code == 0
    assert "position task" in stdout
    assert not (tmp_path / "animation.gif").exists()
    code, _, stderr = run_cli("run", "panda", "--plant", "bullet", "--out", str(tmp_path))
    assert code == 2
    assert "plant must be one of ('nsforce', 'mujoco'), got 'bullet'" in stderr
    code, _, stderr = run_cli("run", "paper", "--task", "pose", "--out", str(tmp_path))
    assert code == 2
    assert "--task and --plant apply to 'nsforce run panda' only" in stderr


def test_run_panda_on_mujoco(tmp_path) -> None:
    pytest.importorskip("mujoco")
    code, stdout, _ = run_cli(
        "run", "panda", "--plant", "mujoco", "--out", str(tmp_path), "--no-animation"
    )
    assert code == 0
    assert "(pose task, mujoco plant): status ok" in stdout
    result = nf.load_result(tmp_path / "log.npz")
    assert result.scenario["plant"] == "mujoco"
    assert nf.load_scenario(tmp_path / "scenario.toml").plant == "mujoco"


def test_compare_panda_writes_the_table_and_the_figures(tmp_path) -> None:
    pytest.importorskip("mujoco")  # the test extra has it: every variant and figure
    code, stdout, _ = run_cli("compare", "panda", "--out", str(tmp_path))
    assert code == 0
    figures = set(PANDA_COMPARISON_FIGURES)
    assert {path.name for path in tmp_path.iterdir()} == {"metrics.csv", "metrics.md", *figures}
    assert f"wrote {2 + len(figures)} files" in stdout
    with (tmp_path / "metrics.csv").open() as stream:
        rows = list(csv.DictReader(stream))
    names = [variant.name for variant in (*PANDA_VARIANTS, *MUJOCO_VARIANTS)]
    assert [row["variant"] for row in rows] == names
    by_name = {row["variant"]: row for row in rows}
    assert float(by_name["no_pole"]["contact_time_s"]) == 0.0
    assert float(by_name["pole"]["contact_time_s"]) > 0.3
    assert float(by_name["mujoco"]["obstacle_force_mean_contact_n"]) == pytest.approx(
        float(by_name["pole"]["obstacle_force_mean_contact_n"]), rel=0.25
    )


def test_run_of_the_written_scenario_file_repeats_the_run(panda_run, tmp_path) -> None:
    out, _, _ = panda_run
    code, stdout, _ = run_cli(
        "run", str(out / "scenario.toml"), "--out", str(tmp_path), "--no-animation"
    )
    assert code == 0
    assert "(pose task, nsforce plant): status ok" in stdout
    first = json.loads((out / "metrics.json").read_text())
    assert json.loads((tmp_path / "metrics.json").read_text()) == first
