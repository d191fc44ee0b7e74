"""`nsforce run real-robot` and `nsforce compare real-robot`: their files and their output."""

from __future__ import annotations

import contextlib
import csv
import io
import json
from pathlib import Path

import matplotlib.pyplot as plt
import nsforce as nf
import numpy as np
import pytest
from nsforce import cli
from nsforce._cli_real_robot import ABLATION_COLUMNS
from nsforce.plotting.real_robot import REAL_ROBOT_FIGURES, plot_real_tcp_force
from nsforce.scenarios.real_robot_ablation import EFFECTS, FACTORS, ablation_scenario
from PIL import Image

# The ablation's "all at 2x" is beyond the stability check on purpose (it loses the wall).
pytestmark = pytest.mark.filterwarnings("ignore::nsforce.ForceLoopWarning")


def run_cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def real_run(tmp_path_factory) -> tuple[Path, int, str]:
    out = tmp_path_factory.mktemp("real")
    code, stdout, _ = run_cli("run", "real-robot", "--out", str(out))
    return out, code, stdout


def test_run_real_robot_writes_figs_6_to_8_log_metrics_and_scenario(real_run) -> None:
    out, code, stdout = real_run
    assert code == 0
    names = {*REAL_ROBOT_FIGURES, "log.npz", "metrics.json", "scenario.toml"}
    assert {path.name for path in out.iterdir()} == names
    assert "nsforce run real-robot: status ok" in stdout
    for name in REAL_ROBOT_FIGURES:
        with Image.open(out / name) as image:
            assert image.format == "PNG"
    metrics = json.loads((out / "metrics.json").read_text())
    result = nf.load_result(out / "log.npz")
    assert result.metrics() == pytest.approx(metrics)
    assert result.measured_force is not None
    # The scenario file repeats the run.
    again = nf.simulate(nf.load_scenario(out / "scenario.toml"))
    assert np.array_equal(again.q, result.q)


def test_fig7_draws_the_real_and_the_ideal_force() -> None:
    real = nf.simulate(nf.paper_scenario(real_robot=True))
    ideal = nf.simulate(nf.paper_scenario())
    ax = plot_real_tcp_force(real, ideal)
    lines = {line.get_label(): line for line in ax.lines}
    assert np.array_equal(lines["real robot, true"].get_ydata(), real.force[:, 1])
    assert np.array_equal(lines["ideal (Figs. 2-4)"].get_ydata(), ideal.force[:, 1])
    assert np.array_equal(lines["filtered sensor reading"].get_ydata(), real.measured_force[:, 1])
    labels = [text.get_text() for text in ax.get_legend().get_texts()]
    assert labels.count("$F_d$") == 1
    plt.close(ax.figure)


def test_compare_real_robot_writes_the_ablation(tmp_path) -> None:
    code, stdout, _ = run_cli("compare", "real-robot", "--out", str(tmp_path))
    assert code == 0
    assert {p.name for p in tmp_path.iterdir()} == {"metrics.csv", "metrics.md", "ablation.png"}
    with (tmp_path / "metrics.csv").open(encoding="utf-8") as stream:
        rows = list(csv.DictReader(stream))
    assert list(rows[0]) == list(ABLATION_COLUMNS)
    assert len(rows) == 1 + len(EFFECTS) * len(FACTORS)
    assert rows[0]["effect"] == "ideal"
    # Each row is the run of its scenario.
    row = next(r for r in rows if r["effect"] == "elasticity" and float(r["factor"]) == 2.0)
    metrics = nf.simulate(ablation_scenario("elasticity", 2.0)).metrics()
    assert float(row["tangential_error_max_mm"]) == pytest.approx(
        metrics["tangential_error_max_mm"]
    )
    assert "largest tangential_error_max_mm of one effect alone: elasticity" in stdout


def test_the_ablation_scales_each_effect() -> None:
    default, doubled = ablation_scenario("elasticity", 1.0), ablation_scenario("elasticity", 2.0)
    assert doubled.drive.stiffness == default.drive.stiffness / 2
    assert ablation_scenario("500 Hz", 2.0).control_rate == 250.0
    assert ablation_scenario("delay", 1.0).control_delay == 2  # 2 ms at 1 kHz
    assert ablation_scenario("friction", 1.0).drive.rigid
    with pytest.raises(ValueError, match="unknown effect"):
        ablation_scenario("gravity", 1.0)


def test_help_names_the_real_robot() -> None:
    for command, expected in (("run", "fig6_tcp_error.png"), ("compare", "ablation.png")):
        out = io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.suppress(SystemExit):
            cli.main([command, "--help"])
        assert "real-robot" in out.getvalue()
        assert expected in out.getvalue()
