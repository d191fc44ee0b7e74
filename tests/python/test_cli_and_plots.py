"""The command line (``nsforce run``, ``compare``, the stubs, the errors) and the plotting module.

The CLI is called in-process through ``cli.main([...])``; each expensive run (the paper run, the
comparison of the variants) happens once per module, in a fixture.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import cli, plotting
from nsforce.scenarios import variants
from nsforce.simulation import METRIC_NAMES
from PIL import Image

PAPER_FILES = (
    *plotting.PAPER_FIGURES,
    "log.npz",
    "metrics.json",
    "scenario.toml",
)
RESULT_ARRAYS = (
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
    "controller_status",
)


def run_cli(*argv: str) -> tuple[int, str, str]:
    """``cli.main(argv)`` with stdout and stderr captured (usable in module-scoped fixtures)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


def check_png(path: Path, min_size: tuple[int, int] = (600, 400)) -> tuple[int, int]:
    assert path.is_file(), f"{path} missing"
    assert path.stat().st_size > 10_000, f"{path} suspiciously small"
    with Image.open(path) as image:
        assert image.format == "PNG"
        image.verify()
    with Image.open(path) as image:
        width, height = image.size
        # A real plot: not one flat colour.
        extrema = image.convert("L").getextrema()
    assert width >= min_size[0], f"{path}: {image.size}"
    assert height >= min_size[1], f"{path}: {image.size}"
    assert extrema[1] - extrema[0] > 100, f"{path} looks blank"
    return width, height


# ---- module fixtures: one paper run, one comparison, the reference result ----
@pytest.fixture(scope="module")
def paper_scenario() -> nf.Scenario:
    return nf.paper_scenario()


@pytest.fixture(scope="module")
def paper_result(paper_scenario: nf.Scenario) -> nf.SimulationResult:
    return nf.simulate(paper_scenario)


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("paper")
    code, stdout, stderr = run_cli("run", "paper", "--out", str(out), "--no-animation")
    return out, code, stdout, stderr


@pytest.fixture(scope="module")
def compare_run(tmp_path_factory: pytest.TempPathFactory):
    out = tmp_path_factory.mktemp("compare")
    code, stdout, stderr = run_cli("compare", "--out", str(out))
    return out, code, stdout, stderr


@pytest.fixture(scope="module")
def compare_rows(compare_run) -> dict[str, dict[str, str]]:
    out = compare_run[0]
    with (out / "metrics.csv").open(newline="", encoding="utf-8") as stream:
        reader = csv.DictReader(stream)
        assert reader.fieldnames == ["variant", *METRIC_NAMES]
        rows = list(reader)
    return {row["variant"]: row for row in rows}


def value(row: dict[str, str], name: str) -> float:
    return float(row[name])


# ---- nsforce run paper ----
def test_run_paper_succeeds_and_prints_the_metrics(paper_run, paper_result):
    _, code, stdout, stderr = paper_run
    assert code == 0, stderr
    for name in METRIC_NAMES:
        assert name in stdout
    assert f"{paper_result.metrics()['force_error_rms_n']:.4g}" in stdout
    assert "Traceback" not in stderr


def test_run_paper_writes_every_file(paper_run):
    out = paper_run[0]
    for name in PAPER_FILES:
        assert (out / name).is_file(), name
        assert (out / name).stat().st_size > 0, name
    assert not (out / "animation.gif").exists()  # --no-animation
    sizes = {name: check_png(out / name) for name in plotting.PAPER_FIGURES}
    # dpi 150: Figs. 2-4 are 6.4 x 3.6 in, Fig. 5 6.4 x 5.4 in (tight layout may trim a little).
    for name in plotting.PAPER_FIGURES[:3]:
        assert 800 <= sizes[name][0] <= 1000
        assert 450 <= sizes[name][1] <= 560
    assert sizes["fig5_poses.png"][1] > sizes["fig2_tcp_error.png"][1]


def test_run_paper_metrics_json_matches_a_fresh_simulation(paper_run, paper_result):
    metrics = json.loads((paper_run[0] / "metrics.json").read_text(encoding="utf-8"))
    expected = paper_result.metrics()
    assert list(metrics) == list(METRIC_NAMES)
    assert metrics == expected
    assert metrics["stable"] is True


def test_run_paper_log_loads_back_with_the_arrays(paper_run, paper_result):
    log = nf.load_result(paper_run[0] / "log.npz")
    assert log.status == paper_result.status == "ok"
    for name in RESULT_ARRAYS:
        np.testing.assert_array_equal(getattr(log, name), getattr(paper_result, name), name)
    assert log.metrics() == paper_result.metrics()
    assert log.scenario == paper_result.scenario


def test_run_paper_scenario_toml_round_trips(paper_run, paper_scenario):
    loaded = nf.load_scenario(paper_run[0] / "scenario.toml")
    assert loaded.to_dict() == paper_scenario.to_dict()
    np.testing.assert_array_equal(loaded.initial_q, paper_scenario.initial_q)


# ---- nsforce run FILE.toml, with the animation, on a short path ----
@pytest.fixture(scope="module")
def short_scenario() -> nf.Scenario:
    return nf.paper_scenario().with_changes(path=nf.TaskPath(x_start=-0.35, x_end=-0.2, hold=0.1))


def test_run_scenario_file_writes_the_animation(tmp_path, short_scenario):
    file = tmp_path / "short.toml"
    short_scenario.to_toml(file)
    out = tmp_path / "out"
    code, stdout, stderr = run_cli("run", str(file), "--out", str(out))
    assert code == 0, stderr
    assert "tangential_error_rms_mm" in stdout
    for name in (*PAPER_FILES, "animation.gif"):
        assert (out / name).is_file(), name
    for name in plotting.PAPER_FIGURES:
        check_png(out / name)
    result = nf.simulate(short_scenario)
    assert json.loads((out / "metrics.json").read_text(encoding="utf-8")) == result.metrics()
    with Image.open(out / "animation.gif") as gif:
        assert gif.format == "GIF"
        assert gif.size[0] >= 400
        assert gif.size[1] >= 300
        frames = gif.n_frames
        gif.seek(frames - 1)
        last = gif.convert("L").getextrema()
    assert frames > 10
    # 30 frames per simulated second, first and last sample included.
    assert frames == len(plotting.frame_indices(result.t, 30))
    assert abs(frames - 30 * result.t[-1]) <= 2
    assert last[1] - last[0] > 100


def test_run_a_diverged_scenario_exits_1_and_still_writes(tmp_path):
    file = tmp_path / "fragile.toml"
    nf.paper_scenario().with_changes(max_joint_speed=0.05).to_toml(file)
    out = tmp_path / "out"
    code, stdout, stderr = run_cli("run", str(file), "--out", str(out), "--no-animation")
    assert code == 1
    assert "diverged" in stdout
    assert "nsforce: warning: the run diverged" in stderr
    for name in PAPER_FILES:
        assert (out / name).is_file(), name
    assert json.loads((out / "metrics.json").read_text(encoding="utf-8"))["stable"] is False


# ---- nsforce compare ----
def test_compare_writes_the_table_and_the_figures(compare_run):
    out, code, stdout, stderr = compare_run
    assert code == 0, stderr
    for name in ("metrics.csv", "metrics.md", *variants.COMPARISON_FIGURES):
        assert (out / name).is_file(), name
    for name in variants.COMPARISON_FIGURES:
        check_png(out / name, min_size=(900, 1100))
    markdown = (out / "metrics.md").read_text(encoding="utf-8").splitlines()
    assert len(markdown) == 2 + len(variants.VARIANTS)
    assert markdown[0].startswith("| variant")
    assert set(markdown[1]) <= {"|", "-"}
    for line, variant in zip(markdown[2:], variants.VARIANTS, strict=True):
        assert line.split("|")[1].strip() == variant.name
    assert stdout.splitlines()[: len(markdown)] == markdown
    assert "Traceback" not in stderr


def test_compare_csv_has_one_row_per_variant(compare_rows, paper_result):
    assert list(compare_rows) == [variant.name for variant in variants.VARIANTS]
    assert {"paper", "no_obstacle", "moore_penrose", "moore_penrose_no_obstacle"} <= set(
        compare_rows
    )
    assert {"kn_1", "kn_5", "kn_20", "law_posture", "law_none"} <= set(compare_rows)
    expected = paper_result.metrics()
    for name in METRIC_NAMES:
        if name == "stable":
            assert compare_rows["paper"][name] == str(expected[name])
        else:
            assert value(compare_rows["paper"], name) == expected[name], name
    for row in compare_rows.values():
        for name in METRIC_NAMES[:-1]:
            assert math.isfinite(value(row, name)), (row["variant"], name)


def test_compare_moore_penrose_tracks_the_force_far_worse(compare_rows):
    dc = value(compare_rows["paper"], "force_error_rms_n")
    mp = value(compare_rows["moore_penrose"], "force_error_rms_n")
    assert mp >= 5.0 * dc, (mp, dc)
    dc_free = value(compare_rows["no_obstacle"], "force_error_rms_n")
    mp_free = value(compare_rows["moore_penrose_no_obstacle"], "force_error_rms_n")
    assert mp_free >= 5.0 * dc_free, (mp_free, dc_free)


def test_compare_obstacle_force_grows_with_kn(compare_rows):
    forces = [
        value(compare_rows[name], "obstacle_force_mean_contact_n")
        for name in ("kn_1", "kn_5", "kn_20")
    ]
    assert forces[0] < forces[1] < forces[2], forces
    assert value(compare_rows["no_obstacle"], "obstacle_force_peak_n") == 0.0


def test_run_variants_shares_runs_with_equal_options():
    calls = []
    pair = (
        variants.Variant("a", "a", {"kn": 5.0}),
        variants.Variant("b", "b", {"kn": 5.0}),
    )
    results = variants.run_variants(pair, progress=lambda items: calls.append(items) or items)
    assert calls == [pair]
    assert results["a"] is results["b"]


# ---- version, help, errors ----
def test_bench_refuses_unknown_arguments():
    # `nsforce bench` itself is tested in test_bench.py
    code, _, stderr = run_cli("bench", "anything.toml", "--threads", "4")
    assert code == 2
    assert "unrecognized arguments: anything.toml --threads 4" in stderr


def test_help_lists_every_command(capsys):
    assert cli.main(["--help"]) == 0
    text = capsys.readouterr().out
    for command in ("run", "compare", "sweep", "bench"):
        assert command in text


def test_version(capsys):
    assert cli.main(["--version"]) == 0
    assert nf.__version__ in capsys.readouterr().out


def test_python_dash_m_nsforce():
    done = subprocess.run(
        [sys.executable, "-m", "nsforce", "--version"],
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"nsforce {nf.__version__}"


def test_missing_scenario_file_exits_2(tmp_path):
    missing = tmp_path / "nope.toml"
    code, _, stderr = run_cli("run", str(missing), "--out", str(tmp_path / "out"))
    assert code == 2
    assert stderr.startswith("nsforce: error:")
    assert str(missing) in stderr
    assert "Traceback" not in stderr
    assert not (tmp_path / "out").exists()


def test_unknown_toml_key_exits_2_naming_the_key(tmp_path):
    file = tmp_path / "bad.toml"
    file.write_text("[path]\nspeeed = 0.45\n", encoding="utf-8")
    code, _, stderr = run_cli("run", str(file), "--out", str(tmp_path / "out"))
    assert code == 2
    assert stderr.startswith("nsforce: error:")
    assert "path.speeed" in stderr
    assert "Traceback" not in stderr


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("[path\n", "not valid TOML"),
        ('[path]\nspeed = "fast"\n', "path.speed"),
        ("[path]\nspeed = -1.0\n", "path.speed"),
        ('[controller]\ninverse = "magic"\n', "inverse"),
    ],
)
def test_invalid_scenarios_exit_2_with_a_message(tmp_path, text, needle):
    file = tmp_path / "bad.toml"
    file.write_text(text, encoding="utf-8")
    code, _, stderr = run_cli("run", str(file), "--out", str(tmp_path / "out"))
    assert code == 2
    assert stderr.startswith("nsforce: error:")
    assert needle in stderr
    assert stderr.count("\n") == 1


@pytest.mark.parametrize(
    "argv", [[], ["run"], ["frobnicate"], ["compare", "--bogus"], ["run", "paper", "-x"]]
)
def test_usage_errors_exit_2(argv, capsys):
    assert cli.main(argv) == 2
    assert "error:" in capsys.readouterr().err


# ---- plotting: labels and data ----
def line_with_label(ax, label: str):
    matches = [line for line in ax.get_lines() if line.get_label() == label]
    assert len(matches) == 1, [line.get_label() for line in ax.get_lines()]
    return matches[0]


def test_plot_tracking_error_draws_the_error_in_mm(paper_result):
    ax = plotting.plot_tracking_error(paper_result)
    assert "(mm)" in ax.get_ylabel()
    assert "(s)" in ax.get_xlabel()
    assert ax.get_title().startswith("Fig. 2")
    line = line_with_label(ax, "$e_x$")
    np.testing.assert_array_equal(line.get_xdata(), paper_result.t)
    expected = 1000.0 * (paper_result.x_desired[:, 0] - paper_result.x[:, 0])
    np.testing.assert_allclose(line.get_ydata(), expected, rtol=0, atol=1e-12)
    assert np.max(np.abs(expected)) == pytest.approx(
        paper_result.metrics()["tangential_error_max_mm"], rel=0.2
    )


def test_plot_tcp_force_draws_the_normal_force_and_the_desired_one(paper_result):
    ax = plotting.plot_tcp_force(paper_result)
    assert "(N)" in ax.get_ylabel()
    assert "(s)" in ax.get_xlabel()
    assert ax.get_title().startswith("Fig. 3")
    line = line_with_label(ax, "$F_{E,y}$")
    np.testing.assert_array_equal(line.get_ydata(), paper_result.force[:, 1])
    desired = line_with_label(ax, "$F_d$")
    assert desired.get_linestyle() == "--"
    np.testing.assert_array_equal(desired.get_ydata(), [10.0, 10.0])


def test_plot_obstacle_force_draws_the_magnitude(paper_result):
    ax = plotting.plot_obstacle_force(paper_result)
    assert "(N)" in ax.get_ylabel()
    assert ax.get_title().startswith("Fig. 4")
    line = line_with_label(ax, "$|f_{obs}|$")
    expected = np.hypot(paper_result.obstacle_force[:, 0], paper_result.obstacle_force[:, 1])
    np.testing.assert_allclose(line.get_ydata(), expected, rtol=1e-12, atol=0)
    assert line.get_ydata().max() == pytest.approx(
        paper_result.metrics()["obstacle_force_peak_n"], rel=1e-9
    )


def test_plot_poses_draws_the_arm_every_interval_with_the_wall_and_the_bar(
    paper_result, paper_scenario
):
    from matplotlib.patches import Circle

    ax = plotting.plot_poses(paper_result, paper_scenario)
    assert ax.get_title().startswith("Fig. 5")
    assert "(m)" in ax.get_xlabel()
    assert "(m)" in ax.get_ylabel()
    assert ax.get_aspect() == 1.0
    poses = [line for line in ax.get_lines() if line.get_gid() == "pose"]
    times = np.arange(0.0, paper_result.t[-1] + 1e-9, 0.1)
    assert len(poses) == len(times)
    robot = paper_scenario.robot
    for pose, time in zip(poses, times, strict=True):
        index = int(np.argmin(np.abs(paper_result.t - time)))
        points = robot.joint_positions(paper_result.q[index])
        np.testing.assert_allclose(pose.get_xydata(), points, atol=1e-12)
    colours = {tuple(pose.get_color()) for pose in poses}
    assert len(colours) == len(poses)  # coloured by time
    circles = [patch for patch in ax.patches if isinstance(patch, Circle)]
    assert len(circles) == 1
    bar = paper_scenario.obstacles[0]
    np.testing.assert_allclose(circles[0].center, bar.center)
    assert circles[0].radius == bar.radius
    wall = [patch for patch in ax.patches if patch.get_label() == "wall"]
    assert len(wall) == 1
    assert wall[0].get_hatch()
    assert ax.get_ylim()[1] > paper_scenario.wall.y
    colorbars = [other for other in ax.figure.axes if other is not ax]
    assert len(colorbars) == 1
    assert "(s)" in colorbars[0].get_ylabel()


def test_plots_draw_on_a_given_axes(paper_result, paper_scenario):
    from matplotlib.figure import Figure

    figure = Figure()
    axes = figure.subplots(2, 2).ravel()
    assert plotting.plot_tracking_error(paper_result, ax=axes[0]) is axes[0]
    assert plotting.plot_tcp_force(paper_result, ax=axes[1], desired_force=12.0) is axes[1]
    assert plotting.plot_obstacle_force(paper_result, ax=axes[2]) is axes[2]
    assert plotting.plot_poses(paper_result, paper_scenario, ax=axes[3], interval=0.5) is axes[3]
    np.testing.assert_array_equal(line_with_label(axes[1], "$F_d$").get_ydata(), [12.0, 12.0])
    assert len([line for line in axes[3].get_lines() if line.get_gid() == "pose"]) == 5


def test_plot_comparison_overlays_the_runs(paper_result):
    free = nf.simulate(nf.paper_scenario(obstacle=False))
    figure = plotting.plot_comparison(
        {"obstacle": paper_result, "free": free}, title="with and without"
    )
    error_ax, force_ax, obstacle_ax = figure.axes[:3]
    assert "(mm)" in error_ax.get_ylabel()
    assert "(N)" in force_ax.get_ylabel()
    assert "(N)" in obstacle_ax.get_ylabel()
    assert "(s)" in obstacle_ax.get_xlabel()
    for label, result in (("obstacle", paper_result), ("free", free)):
        np.testing.assert_allclose(
            line_with_label(error_ax, label).get_ydata(),
            1000.0 * (result.x_desired[:, 0] - result.x[:, 0]),
            atol=1e-12,
        )
        np.testing.assert_array_equal(
            line_with_label(force_ax, label).get_ydata(), result.force[:, 1]
        )
        np.testing.assert_allclose(
            line_with_label(obstacle_ax, label).get_ydata(),
            np.linalg.norm(result.obstacle_force, axis=1),
        )
    legend = [text.get_text() for text in figure.legends[0].get_texts()]
    assert legend == ["obstacle", "free", "$F_d$"]
    with pytest.raises(ValueError, match="at least one"):
        plotting.plot_comparison({})


def test_save_paper_figures_writes_exactly_the_four_files(tmp_path, paper_result, paper_scenario):
    out = tmp_path / "figures"
    paths = plotting.save_paper_figures(paper_result, paper_scenario, out)
    assert [path.name for path in paths] == [
        "fig2_tcp_error.png",
        "fig3_tcp_force.png",
        "fig4_obstacle_force.png",
        "fig5_poses.png",
    ]
    assert sorted(path.name for path in out.iterdir()) == sorted(path.name for path in paths)


def test_pose_and_frame_indices():
    t = np.arange(1001) * 1e-3  # 0 .. 1 s
    np.testing.assert_array_equal(plotting.pose_indices(t, 0.1), np.arange(0, 1001, 100))
    frames = plotting.frame_indices(t, 30)
    assert frames[0] == 0
    assert frames[-1] == 1000
    assert len(frames) == 31  # 0, 1/30, ..., 30/30 s (the last sample)
    assert np.all(np.diff(frames) > 0)
    with pytest.raises(ValueError, match="interval"):
        plotting.pose_indices(t, 0.0)
    with pytest.raises(ValueError, match="fps"):
        plotting.frame_indices(t, -1)


def test_the_plotting_api_is_the_package_namespace():
    # The paper figures, the animation and the sweep figures, all as nsforce.plotting.<name>.
    for name in (
        "DPI",
        "PAPER_FIGURES",
        "TITLES",
        "animate",
        "desired_normal_force",
        "frame_indices",
        "normal_force",
        "obstacle_force_magnitude",
        "plot_comparison",
        "plot_obstacle_force",
        "plot_poses",
        "plot_tcp_force",
        "plot_tracking_error",
        "pose_indices",
        "save_figure",
        "save_paper_figures",
        "tracking_error_mm",
        "plot_tradeoff",
        "plot_heatmap",
        "plot_distributions",
        "save_sweep_plots",
    ):
        assert name in plotting.__all__, name
        assert callable(getattr(plotting, name)) or name.isupper(), name


def test_importing_the_package_leaves_matplotlib_and_pandas_out():
    code = (
        "import sys, nsforce, nsforce.plotting, nsforce.sweeps, nsforce.bench, nsforce.cli; "
        "print(sorted({'matplotlib', 'pandas', 'distributed'} & set(sys.modules)))"
    )
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=60
    )
    assert done.stdout.strip() == "[]", done.stdout


def test_compare_counts_and_lists_the_files_it_wrote(compare_run):
    out, code, stdout, stderr = compare_run
    assert code == 0, stderr
    written = sorted(path.name for path in out.iterdir())
    line = stdout.splitlines()[-1]
    assert line == f"wrote {len(written)} files to {out}: " + ", ".join(
        ["metrics.csv", "metrics.md", *variants.COMPARISON_FIGURES]
    )
    assert len(written) == 2 + len(variants.COMPARISON_FIGURES)
