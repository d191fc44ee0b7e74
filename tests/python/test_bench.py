"""``nsforce bench`` (python/nsforce/bench/): it runs, writes its JSON, reads the C++ JSON.

Smoke runs only (``--quick``): nothing here asserts a speed; the figures are measured by the
benchmark itself, never in a timed test.
"""

from __future__ import annotations

import contextlib
import copy
import importlib.util
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import bench, cli

ROOT = Path(__file__).resolve().parents[2]
CPP_RESULTS = {
    "schema": "nsforce-bench/1",
    "metadata": {"cpu_model": "Test CPU", "flags": "-O3", "date": "2025-01-01T00:00:00Z"},
    "benchmarks": [
        {
            "name": "full_step",
            "group": "controller",
            "side": "nsforce",
            "id": "controller/full_step/nsforce",
            "unit": "ns",
            "median": 400.0,
            "p90": 410.0,
            "p99": 450.0,
            "p999": None,
            "max": 900.0,
            "iterations": 1000,
        },
        {
            "name": "full_step",
            "group": "controller",
            "side": "pinocchio",
            "unit": "ns",
            "median": 1000.0,
            "p90": 1100.0,
            "p99": 1200.0,
            "p999": 1300.0,
            "max": 2000.0,
            "iterations": 500,
        },
        {
            "name": "rk4_step",
            "group": "plant",
            "side": "mujoco",
            "unit": "ns",
            "median": 2500,
            "p90": 2600,
            "p99": 2700,
            "p999": 2800,
            "max": 5000,
            "iterations": 100,
        },
    ],
}


def run_cli(*argv: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = cli.main(list(argv))
    return code, out.getvalue(), err.getvalue()


def strict_json(path: Path) -> dict:
    def refuse(constant: str) -> None:
        raise AssertionError(f"non-finite number {constant} in {path}")

    return json.loads(path.read_text(encoding="utf-8"), parse_constant=refuse)


def available_peers() -> list[str]:
    return [peer for peer, module in bench.PEER_MODULES.items() if importlib.util.find_spec(module)]


def write_cpp(tmp_path: Path, data: object, name: str = "cpp.json") -> Path:
    path = tmp_path / name
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("bench") / "out.json"
    code, stdout, stderr = run_cli("bench", "--quick", "--json", str(out))
    return code, stdout, stderr, out


def test_quick_run_writes_every_benchmark(quick_run):
    code, stdout, stderr, out = quick_run
    assert code == 0, stderr
    data = strict_json(out)
    assert data["schema"] == bench.SCHEMA
    expected = list(bench.NSFORCE_BENCHMARKS)
    for peer in available_peers():
        expected += bench.PEER_BENCHMARKS[peer]
    ids = [entry["id"] for entry in data["benchmarks"]]
    assert sorted(ids) == sorted(expected)
    for entry in data["benchmarks"]:
        assert entry["unit"] == "ns"
        assert entry["id"] == f"{entry['group']}/{entry['name']}/{entry['side']}"
        for key in ("median", "p10", "p25", "p75", "p90", "min", "max"):
            assert math.isfinite(entry[key]), (entry["id"], key)
            assert entry[key] > 0, (entry["id"], key)
        assert entry["p10"] <= entry["median"] <= entry["p90"]
        assert entry["iterations"] >= entry["batches"] >= 3
    for entry in data["benchmarks"]:
        assert entry["label"] in stdout


def test_quick_run_metadata_and_derived_figures(quick_run):
    _, stdout, _, out = quick_run
    data = strict_json(out)
    meta = data["metadata"]
    assert meta["nsforce_version"] == nf.__version__
    assert meta["python_version"] == ".".join(map(str, sys.version_info[:3]))
    assert meta["numpy_version"]
    assert meta["cpu_model"]
    assert meta["date"]
    assert set(meta["peers"]) == set(available_peers())
    derived = data["derived"]
    for key in (
        "controller_step_above_noop_ns",
        "controller_step_binding_cost_ns",
        "panda_pose_step_binding_cost_ns",
        "simulate_ms",
        "real_time_factor",
    ):
        assert math.isfinite(derived[key])
    assert derived["simulated_s"] == pytest.approx(nf.paper_scenario().duration)
    assert "Controller.step above do-nothing" in stdout
    assert "above do-nothing plus the C++ step timed inside the extension" in stdout
    assert "real-time factor" in stdout
    assert f"wrote {out}" in stdout


def test_quick_run_checks_the_peers_it_times(quick_run):
    code, stdout, _, out = quick_run
    data = strict_json(out)
    peers = {entry["peer"] for entry in data["agreement"]["entries"]}
    assert peers == set(available_peers())
    assert data["agreement"]["passed"] is (code == 0)
    assert all(entry["passed"] for entry in data["agreement"]["entries"])
    for comparison in data["comparisons"]:
        assert comparison["ratio_median"] > 0
    if available_peers():
        assert "agreement with nsforce" in stdout


def test_missing_peers_are_skipped_with_a_note(monkeypatch, tmp_path):
    for module in bench.PEER_MODULES.values():
        monkeypatch.setitem(sys.modules, module, None)  # import fails: "not installed"
    out = tmp_path / "out.json"
    code, stdout, stderr = run_cli("bench", "--quick", "--json", str(out))
    assert code == 0, stderr
    for peer in bench.PEER_MODULES:
        assert f"{peer} not installed: pip install 'nsforce[bench]'" in stdout
    data = strict_json(out)
    assert sorted(entry["id"] for entry in data["benchmarks"]) == sorted(bench.NSFORCE_BENCHMARKS)
    assert data["metadata"]["peers"] == {}
    assert data["comparisons"] == []
    assert len(data["notes"]) == len(bench.PEER_MODULES)


def test_cpp_json_rows_join_the_table(monkeypatch, tmp_path):
    for module in bench.PEER_MODULES.values():  # faster, and the C++ rows are what is tested
        monkeypatch.setitem(sys.modules, module, None)
    cpp = write_cpp(tmp_path, CPP_RESULTS)
    out = tmp_path / "out.json"
    code, stdout, stderr = run_cli("bench", "--quick", "--cpp-json", str(cpp), "--json", str(out))
    assert code == 0, stderr
    table = stdout[stdout.index("C++ benchmarks from") :]
    assert "Test CPU" in table
    lines = table.splitlines()
    row = next(line for line in lines if "pinocchio" in line and "full_step" in line)
    assert "1.00 us" in row
    assert "x2.50" in row  # 1000 ns / 400 ns
    assert any("rk4_step" in line and "2.50 us" in line for line in lines)
    data = strict_json(out)
    assert data["cpp"]["source"] == str(cpp)
    assert [entry["id"] for entry in data["cpp"]["benchmarks"]] == [
        "controller/full_step/nsforce",
        "controller/full_step/pinocchio",
        "plant/rk4_step/mujoco",
    ]
    assert data["cpp"]["ratios"] == [
        {
            "nsforce": "controller/full_step/nsforce",
            "peer": "controller/full_step/pinocchio",
            "ratio": 2.5,
        }
    ]


def _broken(change) -> dict:
    data = copy.deepcopy(CPP_RESULTS)
    change(data)
    return data


MALFORMED = {
    "not_json": ("{ not json", "not valid JSON"),
    "top_level_list": ([1, 2], "the top level must be an object"),
    "no_benchmarks": ({"metadata": {}}, "no 'benchmarks' field"),
    "no_metadata": ({"benchmarks": CPP_RESULTS["benchmarks"]}, "no 'metadata' field"),
    "empty_benchmarks": ({"metadata": {}, "benchmarks": []}, "must be a non-empty list"),
    "missing_field": (
        _broken(lambda d: d["benchmarks"][1].pop("p99")),
        "benchmarks[1] (controller/full_step) lacks 'p99'",
    ),
    "median_text": (
        _broken(lambda d: d["benchmarks"][0].update(median="fast")),
        "'median' must be a positive finite number, got 'fast'",
    ),
    "median_null": (
        _broken(lambda d: d["benchmarks"][2].update(median=None)),
        "'median' must be a positive finite number, got None",
    ),
    "unit": (
        _broken(lambda d: d["benchmarks"][0].update(unit="ms")),
        "'unit' must be 'ns', got 'ms'",
    ),
    "iterations": (
        _broken(lambda d: d["benchmarks"][0].update(iterations=1.5)),
        "'iterations' must be a non-negative integer",
    ),
    "duplicate": (
        _broken(lambda d: d["benchmarks"].append(d["benchmarks"][0])),
        "controller/full_step/nsforce appears twice",
    ),
}


@pytest.mark.parametrize("case", sorted(MALFORMED))
def test_malformed_cpp_json_is_a_clear_error(tmp_path, case):
    content, message = MALFORMED[case]
    path = tmp_path / "cpp.json"
    path.write_text(content if isinstance(content, str) else json.dumps(content), encoding="utf-8")
    code, stdout, stderr = run_cli("bench", "--quick", "--cpp-json", str(path))
    assert code == 2
    assert stderr.startswith(f"nsforce: error: --cpp-json {path}: ")
    assert message in stderr
    assert stdout == ""  # refused before any benchmark ran


def test_missing_cpp_json_and_bad_output_directory(tmp_path):
    code, _, stderr = run_cli("bench", "--cpp-json", str(tmp_path / "absent.json"))
    assert code == 2
    assert "cannot read the file" in stderr
    code, _, stderr = run_cli("bench", "--json", str(tmp_path / "absent" / "out.json"))
    assert code == 2
    assert "directory that does not exist" in stderr


def test_load_cpp_results_accepts_nulls_and_extra_fields(tmp_path):
    results = bench.load_cpp_results(write_cpp(tmp_path, CPP_RESULTS))
    assert results.benchmarks[0].id == "controller/full_step/nsforce"
    assert results.benchmarks[0].p999 is None
    assert results.benchmarks[2].median == 2500.0
    assert results.metadata["cpu_model"] == "Test CPU"
    with pytest.raises(bench.CppResultsError, match="median"):
        bench.load_cpp_results(
            write_cpp(tmp_path, _broken(lambda d: d["benchmarks"][0].update(median=0)), "z.json")
        )


def test_agreement_check_fails_on_nan_and_large_differences():
    assert bench.AgreementCheck("x", "peer", 1e-12, 3).passed
    assert not bench.AgreementCheck("x", "peer", 1e-3, 3).passed
    assert not bench.AgreementCheck("x", "peer", math.nan, 3).passed


def test_settings_are_validated():
    with pytest.raises(ValueError, match="rounds"):
        bench.BenchSettings(rounds=0)
    with pytest.raises(ValueError, match="min_time"):
        bench.BenchSettings(min_time=-1.0)
    assert bench.BenchSettings.quick().rounds == 1


def test_format_ns():
    assert bench.format_ns(12.3) == "12 ns"
    assert bench.format_ns(1234.0) == "1.23 us"
    assert bench.format_ns(2.5e7) == "25.00 ms"
    assert bench.format_ns(None) == "-"
    assert bench.format_ns(math.inf) == "-"


def test_mjcf_is_the_papers_arm():
    xml = bench.mujoco_mjcf((0.0, -9.81), 1e-4)
    assert 'integrator="RK4"' in xml
    assert 'timestep="0.0001"' in xml
    assert 'gravity="0.0 -9.81 0"' in xml
    assert '<flag contact="disable"/>' in xml
    assert xml.count("<body ") == 4
    assert 'mass="0.8"' in xml
    robot = nf.PlanarRobot.paper()
    assert robot.lengths.tolist() == list(bench.PAPER_LENGTHS)
    assert robot.masses.tolist() == list(bench.PAPER_MASSES)
    assert robot.inertias.tolist() == pytest.approx(bench.PAPER_INERTIAS, rel=1e-15)


def test_source_tree_script_runs():
    done = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "bench_python.py"), "--help"],
        capture_output=True,
        text=True,
        check=False,
        timeout=60,
    )
    assert done.returncode == 0, done.stderr
    assert "usage: nsforce bench" in done.stdout


def test_timed_steps_runs_the_step_in_cpp_and_checks_its_input():
    panda = nf.SpatialRobot.panda()
    controllers = (
        (nf.Controller(nf.PlanarRobot.paper(), nf.ControllerGains(), nf.SecondaryTask()), 4, 2),
        (nf.Controller(panda), 7, 6),
    )
    for controller, joints, dim in controllers:
        q = np.full(joints, 0.3)
        command = controller.step(q, np.zeros(joints), _a_reference(controller), np.zeros(dim))
        assert command.status == nf.Status.OK
        core_reference = _a_reference(controller)._core
        seconds = controller._core.timed_steps(
            q, np.zeros(joints), core_reference, np.zeros(dim), 50
        )
        assert isinstance(seconds, float)
        assert 0.0 < seconds < 1.0
        assert (
            controller._core.timed_steps(q, np.zeros(joints), core_reference, np.zeros(dim), 0)
            < 1e-3
        )
        with pytest.raises(ValueError, match="q"):
            controller._core.timed_steps(q[:-1], np.zeros(joints), core_reference, np.zeros(dim), 1)


def _a_reference(controller: nf.Controller) -> nf.TaskReference:
    dim = controller.task_dim
    if dim == 2:
        return nf.TaskReference(np.array([0.3, 0.4]), np.zeros(2), np.zeros(2), np.zeros(2))
    return nf.TaskReference(
        np.array([0.4, 0.0, 0.5]), np.zeros(6), np.zeros(6), np.zeros(6), orientation=np.eye(3)
    )
