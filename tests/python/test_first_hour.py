"""What a new user meets in the first hour: command-line warnings, help, reprs and figures."""

from __future__ import annotations

import contextlib
import io
import itertools
import subprocess
import sys
import warnings
from pathlib import Path

import nsforce as nf
import numpy as np
import pandas as pd
import pytest
import tomli_w
from nsforce import cli

COMMANDS = ("run", "compare", "sweep", "bench")


@pytest.fixture(scope="module")
def short_scenario() -> nf.Scenario:
    return nf.paper_scenario().with_changes(path=nf.TaskPath(x_start=-0.35, x_end=-0.2, hold=0.0))


@pytest.fixture(scope="module")
def short_result(short_scenario: nf.Scenario) -> nf.SimulationResult:
    return nf.simulate(short_scenario)


def stiff_file(scenario: nf.Scenario, directory: Path) -> Path:
    data = scenario.to_dict()
    data["wall"]["stiffness"] = 1e9
    file = directory / "stiff.toml"
    file.write_text(tomli_w.dumps(data), encoding="utf-8")
    return file


# ---- the command line ----
def test_the_command_line_prints_warnings_as_one_nsforce_line(tmp_path, short_scenario):
    file = stiff_file(short_scenario, tmp_path)
    out = tmp_path / "out"
    done = subprocess.run(
        [sys.executable, "-m", "nsforce", "run", str(file), "--out", str(out), "--no-animation"],
        capture_output=True,
        text=True,
        check=False,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    lines = done.stderr.splitlines()
    warning = [line for line in lines if "stiffness" in line]
    assert len(warning) == 1, done.stderr
    assert warning[0].startswith("nsforce: warning: wall: stiffness 1000000000.0 N/m")
    assert "StiffContactWarning" not in done.stderr
    assert "model.py" not in done.stderr
    assert "warnings.warn" not in done.stderr


def test_the_warning_hook_is_the_command_lines_only(tmp_path, short_scenario):
    file = stiff_file(short_scenario, tmp_path)
    before = warnings.showwarning
    out, err = io.StringIO(), io.StringIO()
    with (
        warnings.catch_warnings(),
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        warnings.simplefilter("always")  # the suite turns warnings into errors
        # --out is a file: the warning is printed when the scenario is read, then the usage error.
        code = cli.main(["run", str(file), "--out", str(file)])
    assert code == 2, err.getvalue()
    assert "nsforce: warning: wall: stiffness" in err.getvalue()
    assert warnings.showwarning is before
    with pytest.warns(nf.StiffContactWarning):
        nf.load_scenario(file)


def test_top_level_help_lists_every_command_with_a_description(capsys):
    assert cli.main(["--help"]) == 0
    text = capsys.readouterr().out
    described = {}
    for line in text.splitlines():
        words = line.split(maxsplit=1)
        if len(words) == 2 and words[0] in COMMANDS and line.startswith("    "):
            described[words[0]] = words[1]
    assert set(described) == set(COMMANDS), text
    assert all(len(description) > 10 for description in described.values())
    head = " ".join(text.split("positional arguments")[0].split())
    assert "sweep" in head
    assert "time the library" in head


# ---- reprs (a notebook's first look) ----
def test_result_repr_is_one_short_line(short_result):
    text = repr(short_result)
    assert "\n" not in text
    assert len(text) < 300, text
    assert text.startswith("SimulationResult(status='ok', samples=")
    assert f"samples={len(short_result.t)}" in text
    assert f"duration={short_result.t[-1] - short_result.t[0]:.4g} s" in text
    assert "dof=4" in text
    assert "tangential_error_rms_mm=" in text
    assert "array" not in text


def test_result_html_repr_is_a_small_table_of_every_metric(short_result):
    text = short_result._repr_html_()
    assert text.startswith("<table>")
    assert text.endswith("</table>")
    assert len(text) < 3000
    assert "&#x27;ok&#x27;" in text
    for name in short_result.metrics():
        assert f"<th style='text-align:left'>{name}</th>" in text


def test_scenario_repr_summarises_the_scenario(short_scenario):
    text = repr(short_scenario)
    assert "\n" not in text
    assert len(text) < 400, text
    assert text.startswith("Scenario(dof=4, wall=y 0.65 m")
    assert "bars=1 [(-0.085, 0.085) m r 0.02 m]" in text
    assert "path=x -0.35 -> -0.2 m" in text
    assert "bars=0," in repr(nf.paper_scenario(obstacle=False))
    assert "<table>" in short_scenario._repr_html_()
    assert "wall" in short_scenario._repr_html_()


def test_reprs_keep_dataclass_equality(short_scenario, short_result):
    assert short_scenario == nf.paper_scenario().with_changes(path=short_scenario.path)
    assert short_scenario != short_scenario.with_changes(gains=nf.ControllerGains(kn=1.0))
    assert short_result == short_result


# ---- the paper's figures ----
def test_fig4_of_a_scenario_without_a_bar_says_so(short_scenario):
    from nsforce import plotting

    result = nf.simulate(short_scenario.with_changes(obstacles=()))
    ax = plotting.plot_obstacle_force(result)
    assert [text.get_text() for text in ax.texts] == [plotting.NO_OBSTACLE_TEXT]
    assert not ax.get_lines()
    assert ax.get_legend() is None
    assert ax.get_title().startswith("Fig. 4")
    with_bar = plotting.plot_obstacle_force(nf.simulate(short_scenario))
    assert not with_bar.texts
    assert len(with_bar.get_lines()) == 1


def test_fig5_legend_lists_what_is_drawn(short_scenario, short_result):
    from nsforce import plotting

    ax = plotting.plot_poses(short_result, short_scenario)
    legend = ax.get_legend()
    labels = [text.get_text() for text in legend.get_texts()]
    assert labels == ["wall", "obstacle bar", "TCP path"]
    (path,) = [line for line in ax.get_lines() if line.get_label() == "TCP path"]
    assert path.get_visible()
    np.testing.assert_array_equal(path.get_xydata(), short_result.x)
    # Visible: above the wall's surface line and the poses, in a colour none of them has.
    others = [line for line in ax.get_lines() if line is not path]
    assert all(path.get_zorder() > line.get_zorder() for line in others)
    assert all(path.get_color() != line.get_color() for line in others)
    assert path.get_linewidth() >= max(line.get_linewidth() for line in others)
    (handle,) = [h for h, t in zip(legend.legend_handles, labels, strict=True) if t == "TCP path"]
    assert handle.get_color() == path.get_color()
    assert handle.get_linestyle() == path.get_linestyle()


# ---- the sweep figures, on tables made up for them ----
def made_up_table(axes: dict[str, list[float]], samples: int = 0) -> pd.DataFrame:
    """A run_sweep-like table: the grid ``axes`` (x ``samples`` random masses), all ok."""
    rows = []
    for values in itertools.product(*axes.values(), range(max(samples, 1))):
        row = dict(zip(axes, values[:-1], strict=True))
        if samples:
            row.update({f"controller_robot.masses[{j}]": 1.0 + 0.01 * values[-1] for j in range(4)})
        rows.append(row)
    frame = pd.DataFrame(rows)
    kn = frame.get("gains.kn", 1.0)
    spread = frame.get("controller_robot.masses[0]", 1.0)
    frame["status"] = "ok"
    frame["obstacle_force_mean_contact_n"] = 1.0 + kn / 10.0 + spread
    frame["null_space_error_rms"] = 0.02 + 0.01 * np.tanh(kn / 10.0)  # low kn: points crowd
    frame["tangential_error_max_mm"] = 2.0 + kn / 50.0
    frame["tangential_error_rms_mm"] = 1.0 + kn / 50.0
    frame["force_error_max_n"] = 0.5 + spread
    frame["force_error_rms_n"] = 0.2 + spread
    frame["t_end_s"] = 2.0
    frame["message"] = ""
    return frame


KN = list(np.geomspace(0.2, 100.0, 16))


def test_tradeoff_labels_never_overlap():
    from nsforce import plotting

    figure = plotting.plot_tradeoff(made_up_table({"gains.kn": KN}))
    figure.draw_without_rendering()
    renderer = figure.canvas.get_renderer()
    main = figure.axes[0]
    boxes = [text.get_window_extent(renderer) for text in main.texts]
    assert len(boxes) >= 4
    assert main.texts[0].get_text() == "0.2"
    for i, box in enumerate(boxes):
        for other in boxes[:i]:
            assert not box.overlaps(other), (main.texts[i].get_text(), box, other)


def test_tradeoff_draws_no_empty_panel():
    from nsforce import plotting

    table = made_up_table({"gains.kn": KN})
    assert len(plotting.plot_tradeoff(table).axes) == 4  # main, its colorbar, 2 panels
    no_path = table.drop(columns=["tangential_error_max_mm", "tangential_error_rms_mm"])
    figure = plotting.plot_tradeoff(no_path)
    assert len(figure.axes) == 3
    titles = [ax.get_title() for ax in figure.axes]
    assert "force error" in titles
    assert "path error" not in titles
    panels = [ax for ax in figure.axes if ax.get_title() in ("force error", "path error")]
    assert all(ax.has_data() for ax in panels)
    neither = no_path.drop(columns=["force_error_max_n", "force_error_rms_n"])
    assert len(plotting.plot_tradeoff(neither).axes) == 2


def test_heatmap_labels_bar_position_with_unit_and_says_how_cells_aggregate():
    from nsforce import plotting

    axes = {"gains.kn": [1.0, 5.0, 20.0], "obstacles[0].center[0]": [-0.12, -0.085, -0.05]}
    table = made_up_table(axes, samples=5)
    figure = plotting.plot_heatmap(
        table, "obstacles[0].center[0]", "gains.kn", metrics=["obstacle_force_mean_contact_n"]
    )
    panel, colorbar = figure.axes
    assert panel.get_xlabel() == "bar x position (m)"
    assert panel.get_ylabel() == "$k_n$ (1/s)"
    title = figure.get_suptitle()
    assert "median over the 5 runs of each cell (finished runs)" in title
    assert "obstacles[0]" not in title
    assert "median of 5 runs" in colorbar.get_ylabel()
    cell = table[(table["gains.kn"] == 5.0) & (table["obstacles[0].center[0]"] == -0.085)]
    median = float(np.median(cell["obstacle_force_mean_contact_n"]))
    assert f"{median:.3g}" in [text.get_text() for text in panel.texts]
    single = plotting.plot_heatmap(
        made_up_table(axes), "obstacles[0].center[0]", "gains.kn", metrics=["force_error_max_n"]
    )
    assert "one run per cell" in single.get_suptitle()


def test_distributions_hold_the_other_grid_axes_fixed():
    from nsforce import plotting

    bar_x = list(np.linspace(-0.12, -0.05, 7))
    table = made_up_table({"gains.kn": [1.0, 5.0, 20.0], "obstacles[0].center[0]": bar_x}, 5)
    figure = plotting.plot_distributions(
        table,
        metrics=["obstacle_force_mean_contact_n"],
        by="gains.kn",
        grid=["gains.kn", "obstacles[0].center[0]"],
    )
    points = [line for line in figure.axes[0].get_lines() if line.get_marker() == "."]
    assert [len(line.get_xdata()) for line in points] == [5, 5, 5]  # the random samples only
    title = figure.get_suptitle()
    assert "over the random parameters (controller_robot.masses), per $k_n$ (1/s)" in title
    assert f"held fixed: bar x position (m) = {bar_x[3]:.3g}" in title
    pooled = plotting.plot_distributions(table, metrics=["obstacle_force_mean_contact_n"])
    assert "obstacles[0].center, controller_robot.masses" in pooled.get_suptitle()


def test_sweep_plots_never_pool_the_grid_axes(tmp_path, monkeypatch):
    from nsforce import plotting
    from nsforce.plotting import sweep as sweep_plots

    axes = {"gains.kn": [1.0, 5.0, 20.0], "obstacles[0].center[0]": [-0.12, -0.085, -0.05]}
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [
            *({"name": name, "values": values} for name, values in axes.items()),
            {
                "name": "controller_robot.masses",
                "distribution": "uniform",
                "relative": 0.1,
                "samples": 4,
                "seed": 1,
            },
        ],
    )
    drawn = []
    original = sweep_plots.plot_distributions

    def spy(*args: object, **kwargs: object) -> object:
        drawn.append(original(*args, **kwargs))
        return drawn[-1]

    monkeypatch.setattr(sweep_plots, "plot_distributions", spy)
    written = plotting.save_sweep_plots(made_up_table(axes, samples=4), sweep, tmp_path)
    assert [path.name for path in written][-1] == "distributions.png"
    (figure,) = drawn
    points = [line for line in figure.axes[0].get_lines() if line.get_marker() == "."]
    assert [len(line.get_xdata()) for line in points] == [4, 4, 4]
    assert "held fixed: bar x position (m) = -0.085" in figure.get_suptitle()


# ---- the README's plotting example runs ----
def test_readme_plotting_example_runs(tmp_path, monkeypatch):
    text = (Path(__file__).resolve().parents[2] / "README.md").read_text(encoding="utf-8")
    section = text.split("### Figures from Python", 1)[1].split("\n## ", 1)[0]
    code = section.split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(tmp_path)
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, "README.md", "exec"), {})
    assert out.getvalue().startswith("SimulationResult(status='ok', samples=2184, duration=2.183 s")
    assert sorted(path.name for path in (tmp_path / "figures").iterdir()) == sorted(
        nf.plotting.PAPER_FIGURES
    )
    assert (tmp_path / "fig2.png").is_file()
    assert (tmp_path / "run.npz").is_file()
