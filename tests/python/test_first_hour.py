"""What a new user meets in the first hour: command-line warnings, help, reprs and figures."""

from __future__ import annotations

import contextlib
import io
import subprocess
import sys
import warnings
from pathlib import Path

import nsforce as nf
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
