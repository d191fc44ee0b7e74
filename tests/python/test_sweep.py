"""Sweeps: the C++ batch against nf.simulate (bit for bit), nf.Sweep, nf.run_sweep on threads and
on a Dask LocalCluster (loopback only), a killed worker, a diverged run, bad input, the command."""

from __future__ import annotations

import math
import os
import re
import signal
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest
from nsforce import batch, cli, plotting, sweeps
from nsforce.simulation import METRIC_NAMES

pd = pytest.importorskip("pandas")

ARRAYS = (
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
FLOAT_METRICS = tuple(name for name in METRIC_NAMES if name != "stable")
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "sweep_kn.toml"
KN_VALUES = [0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0]


def huge_gains() -> nf.ControllerGains:
    """A velocity gain far beyond what a 1 kHz zero-order hold can carry: the loop diverges."""
    return nf.ControllerGains(kv=[1e5, 1e5])


def same_value(a, b) -> bool:
    """Equal, bit for bit; NaN (a metric with nothing to measure) equals NaN."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return type(a) is type(b) and a == b


def assert_same_result(actual: nf.SimulationResult, expected: nf.SimulationResult) -> None:
    assert actual.status == expected.status
    assert actual.plant_steps == expected.plant_steps
    for name in ARRAYS:
        a, b = getattr(actual, name), getattr(expected, name)
        assert a.dtype == b.dtype, name
        assert np.array_equal(a, b), name
    got, want = actual.metrics(), expected.metrics()
    assert list(got) == list(want)
    for name in want:
        assert same_value(got[name], want[name]), name
    assert actual.scenario == expected.scenario


def assert_row_equals(row: pd.Series, metrics: dict) -> None:
    for name in FLOAT_METRICS:
        if name in row.index:
            assert same_value(float(row[name]), metrics[name]), name  # bit for bit
    if "stable" in row.index:
        assert bool(row["stable"]) == metrics["stable"]


@pytest.fixture(scope="module")
def batch_scenarios() -> list[nf.Scenario]:
    three_links = nf.PlanarRobot([0.35, 0.35, 0.3], [1.0, 0.8, 0.6])
    paper = nf.paper_scenario()
    model = nf.PlanarRobot(paper.robot.lengths, paper.robot.masses * 1.1)
    return [
        paper,
        nf.paper_scenario(obstacle=False),
        nf.paper_scenario(inverse="moore_penrose"),
        nf.paper_scenario(null_space_law="posture"),
        nf.paper_scenario(kn=1.0, control_rate=500.0),
        nf.Scenario(robot=three_links),
        paper.with_changes(controller_robot=model),
        paper.with_changes(gains=huge_gains()),
    ]


@pytest.fixture(scope="module")
def one_by_one(batch_scenarios: list[nf.Scenario]) -> list[nf.SimulationResult]:
    return [nf.simulate(scenario) for scenario in batch_scenarios]


@pytest.fixture(scope="module")
def kn_sweep() -> nf.Sweep:
    return nf.Sweep(nf.paper_scenario(), [{"name": "gains.kn", "values": KN_VALUES}])


@pytest.fixture(scope="module")
def kn_serial(kn_sweep: nf.Sweep) -> list[dict]:
    return [nf.simulate(kn_sweep.scenario(i)).metrics() for i in range(len(kn_sweep))]


# ---- the C++ batch ----
def test_batch_metric_names_match_simulate():
    assert tuple(nf._core.METRIC_NAMES) == METRIC_NAMES  # one list, in C++


@pytest.mark.parametrize("threads", [2, 1])
def test_batch_equals_simulate_bit_for_bit(batch_scenarios, one_by_one, threads):
    results = nf.simulate_batch(batch_scenarios, threads=threads)
    assert len(results) == len(batch_scenarios)
    assert one_by_one[-1].status == "diverged"  # the batch covers a diverged run too
    assert {result.q.shape[1] for result in results} == {3, 4}  # and two joint counts
    for actual, expected in zip(results, one_by_one, strict=True):
        assert_same_result(actual, expected)


def test_metrics_only_fast_path_equals_simulate(batch_scenarios, one_by_one):
    columns = nf.simulate_batch_metrics(batch_scenarios, threads=2)
    assert list(columns["status"]) == [result.status for result in one_by_one]
    for i, expected in enumerate(one_by_one):
        assert columns["t_end_s"][i] == expected.t[-1]
        for name, value in expected.metrics().items():
            assert same_value(columns[name][i].item(), value), name


def test_batch_jobs_are_not_modified_by_a_run(batch_scenarios):
    jobs = batch.compile_jobs(batch_scenarios[:2])
    first = jobs.run(2, False)
    second = jobs.run(1, False)
    assert np.array_equal(first.metrics, second.metrics)
    assert np.array_equal(first.status, second.status)
    assert first.metrics.shape == (2, len(METRIC_NAMES))
    with pytest.raises(ValueError, match="keep_logs"):
        first.log(0)


def test_simulate_batch_input():
    assert nf.simulate_batch([]) == []
    with pytest.raises(TypeError, match=r"scenarios\[0\]"):
        nf.simulate_batch([nf.paper_scenario().to_dict()])
    with pytest.raises(ValueError, match="threads"):
        nf.simulate_batch([nf.paper_scenario()], threads=0)


# ---- nf.Sweep ----
def test_axes_grid_range_random_and_columns():
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [
            {"name": "gains.kn", "values": [1, 5]},
            {"name": "wall.stiffness", "start": 1e3, "stop": 1e5, "num": 3, "scale": "log"},
            {
                "name": "controller_robot.masses",
                "distribution": "uniform",
                "relative": 0.1,
                "samples": 4,
                "seed": 7,
            },
        ],
    )
    assert len(sweep) == 2 * 3 * 4
    assert sweep.axes[1].values == pytest.approx((1e3, 1e4, 1e5))
    masses = np.array(sweep.axes[2].values)
    base = nf.paper_scenario().robot.masses
    assert masses.shape == (4, 4)
    assert np.all(np.abs(masses / base - 1.0) <= 0.1)
    again = nf.SweepAxis.from_spec(sweep.axes[2].spec, sweep.base)
    assert again.values == sweep.axes[2].values  # the seed makes it reproducible
    table = sweep.axis_table()
    assert list(table) == [
        "gains.kn",
        "wall.stiffness",
        *(f"controller_robot.masses[{i}]" for i in range(4)),
    ]
    assert [sweep.point(i) for i in range(len(sweep))] == sweep.points()
    data = sweep.scenario_dict(5)  # kn = 1, k_w = 1e4, sample 1: the first axis is slowest
    assert data["gains"]["kn"] == 1
    assert data["wall"]["stiffness"] == pytest.approx(1e4)
    assert data["controller_robot"]["masses"] == sweep.axes[2].values[1]
    assert data["robot"]["masses"] == nf.paper_scenario().to_dict()["robot"]["masses"]
    zipped = nf.Sweep(
        None,
        [
            {"name": "obstacles[0].center", "start": [-0.1, 0.08], "stop": [-0.05, 0.09], "num": 3},
            {"name": "gains.kn", "values": [1.0, 2.0, 3.0]},
        ],
        combine="zip",
    )
    assert len(zipped) == 3
    assert zipped.scenario_dict(2)["obstacles"][0]["center"] == pytest.approx([-0.05, 0.09])
    assert list(zipped.axis_table())[:2] == ["obstacles[0].center[0]", "obstacles[0].center[1]"]


def test_sweep_toml_round_trip_and_example(tmp_path):
    example = nf.load_sweep(EXAMPLE)
    assert len(example) == 16
    assert example.axis_names == ("gains.kn",)
    assert example.base == nf.paper_scenario().to_dict()
    example.to_toml(tmp_path / "sweep.toml")
    again = nf.load_sweep(tmp_path / "sweep.toml")
    assert again.points() == example.points()
    assert again.base == example.base
    assert again.metrics == example.metrics
    nf.paper_scenario(kn=2.0).to_toml(tmp_path / "base.toml")
    (tmp_path / "merged.toml").write_text(
        '[base]\nfile = "base.toml"\n[base.wall]\nstiffness = 2e4\n'
        '[[axes]]\nname = "gains.kn"\nvalues = [1.0]\n',
        encoding="utf-8",
    )
    merged = nf.load_sweep(tmp_path / "merged.toml")
    assert merged.base["wall"]["stiffness"] == 2e4
    assert merged.base["wall"]["damping"] == 20.0
    assert merged.base["gains"]["kn"] == 2.0


BAD_AXES = [
    ({"name": "gains.kx", "values": [1.0]}, "gains.kx"),
    ({"name": "obstacles[3].center", "values": [[0.0, 0.0]]}, r"obstacles\[3\]\.center"),
    ({"name": "gains", "values": [1.0]}, "gains"),
    ({"name": "gains.kn", "values": []}, "gains.kn.*empty"),
    ({"name": "gains.kn", "start": 1.0, "stop": 2.0, "num": 0}, "gains.kn.*empty range"),
    ({"name": "gains.kn", "start": 1.0, "stop": 2.0}, "gains.kn"),
    (
        {"name": "robot.masses", "distribution": "uniform", "relative": 0.1, "samples": 0},
        "robot.masses.*samples",
    ),
    (
        {"name": "robot.masses", "distribution": "normal", "relative": 0.1, "samples": -3},
        "robot.masses.*samples",
    ),
    (
        {"name": "robot.masses", "distribution": "cauchy", "relative": 0.1, "samples": 3},
        "robot.masses.*distribution",
    ),
    ({"name": "gains.kn", "values": [1.0], "seed": 1}, "gains.kn.*unknown key 'seed'"),
]


@pytest.mark.parametrize(("axis", "message"), BAD_AXES)
def test_bad_axes_name_the_problem(axis, message):
    with pytest.raises(ValueError, match=message):
        nf.Sweep(nf.paper_scenario(), [axis])


def test_bad_sweep_options_name_the_problem(tmp_path):
    axis = {"name": "gains.kn", "values": [1.0, 2.0]}
    with pytest.raises(ValueError, match="wall"):
        nf.Sweep(nf.Scenario(wall=None), [{"name": "wall.stiffness", "values": [1.0]}])
    with pytest.raises(ValueError, match="unknown metric 'force_rms'"):
        nf.Sweep(None, [axis], metrics=["force_rms"])
    with pytest.raises(ValueError, match="zip"):
        nf.Sweep(None, [axis, {"name": "wall.stiffness", "values": [1e4]}], combine="zip")
    with pytest.raises(ValueError, match="set the same value"):
        nf.Sweep(None, [axis, axis])
    with pytest.raises(ValueError, match="backend"):
        nf.run_sweep(nf.Sweep(None, [axis]), backend="mpi")
    with pytest.raises(ValueError, match="dask_workers"):
        nf.run_sweep(nf.Sweep(None, [axis]), dask_workers=2)
    bad = tmp_path / "bad.toml"
    bad.write_text('[[axes]]\nname = "gains.kn"\nstart = 1.0\nstop = 5.0\nnum = 0\n')
    with pytest.raises(ValueError, match=re.escape(str(bad)) + ".*gains.kn.*empty range"):
        nf.load_sweep(bad)


# ---- nf.run_sweep on threads ----
def test_run_sweep_threads_equals_serial(kn_sweep, kn_serial):
    frame = nf.run_sweep(kn_sweep, threads=2, chunk_size=3)  # 3 chunks: the pipeline is used
    assert list(frame.index) == list(range(len(kn_sweep)))
    assert list(frame["gains.kn"]) == KN_VALUES
    assert list(frame["status"]) == ["ok"] * len(KN_VALUES)
    assert list(frame.columns) == ["gains.kn", "status", *METRIC_NAMES, "t_end_s", "message"]
    for i, row in frame.iterrows():
        assert_row_equals(row, kn_serial[i])
    # The trade-off of the paper's last paragraph: a softer null space pushes the bar less.
    force = frame["obstacle_force_mean_contact_n"].to_numpy()
    assert force[0] < force[-1]


def test_failed_points_are_rows_not_exceptions():
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [
            {"name": "initial.max_iterations", "values": [20000, 3]},  # 3: no convergence
            {"name": "rates.control_rate", "values": [1000.0, 300.0]},  # 1/300 s: not k * 0.1 ms
        ],
        metrics=["tangential_error_max_mm", "stable"],
    )
    frame = nf.run_sweep(sweep, threads=2)
    assert list(frame["status"]) == [
        "ok",
        "invalid_scenario",
        "initial_pose_failed",
        "invalid_scenario",
    ]
    assert "rates.control_rate" in frame.loc[1, "message"]
    assert "did not converge" in frame.loc[2, "message"]
    assert np.isfinite(frame.loc[0, "tangential_error_max_mm"])
    assert frame.loc[1:, "tangential_error_max_mm"].isna().all()
    assert frame["stable"].dtype == "boolean"
    assert bool(frame.loc[0, "stable"])
    assert frame.loc[1:, "stable"].isna().all()


def test_diverged_runs_are_rows_with_partial_metrics():
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [
            {"name": "gains.kv", "values": [[100.0, 120.0], [1e5, 1e5], [100.0, 120.0]]},
            {"name": "controller.max_joint_speed", "values": [200.0, 200.0, 1.5]},
        ],
        combine="zip",
    )
    frame = nf.run_sweep(sweep, threads=2)
    assert list(frame["status"]) == ["ok", "diverged", "diverged"]
    assert list(frame.columns[:3]) == ["gains.kv[0]", "gains.kv[1]", "controller.max_joint_speed"]
    for i in (1, 2):
        row = frame.loc[i]
        assert not row["stable"]
        assert 0.0 < row["t_end_s"] < frame.loc[0, "t_end_s"]
        assert "diverged at t =" in row["message"]
        expected = nf.simulate(sweep.scenario(i))
        assert expected.status == "diverged"
        assert_row_equals(row, expected.metrics())  # the partial metrics of the same run
    # Huge gains blow up within milliseconds, before the metrics window (t >= 0.2 s) opens:
    # nothing measured is NaN. A joint-speed limit stops the run at 1.26 s: metrics up to there.
    assert frame.loc[1, "t_end_s"] < 0.2
    assert np.isnan(frame.loc[1, "tangential_error_max_mm"])
    assert frame.loc[2, "t_end_s"] > 1.0
    assert np.isfinite(frame.loc[2, ["tangential_error_max_mm", "force_error_max_n"]]).all()


def test_stiff_contacts_are_recorded_and_summarised():
    sweep = nf.Sweep(
        nf.paper_scenario(obstacle=False),
        [{"name": "wall.stiffness", "values": [1e4, 1e9]}],
        metrics=["force_error_max_n"],
    )
    with pytest.warns(nf.StiffContactWarning, match="1 of 2 sweep scenarios"):
        frame = nf.run_sweep(sweep, threads=1)
    assert frame.loc[0, "message"] == ""
    assert "StiffContactWarning" in frame.loc[1, "message"]


def test_random_model_error_sweep_and_plots(tmp_path):
    sweep = nf.Sweep(
        nf.paper_scenario(),
        [
            {"name": "gains.kn", "values": [1.0, 20.0]},
            {
                "name": "controller_robot.masses",
                "distribution": "uniform",
                "relative": 0.1,
                "samples": 3,
                "seed": 1,
            },
        ],
    )
    frame = nf.run_sweep(sweep, threads=2, progress=lambda done, total: None)
    assert (frame["status"] == "ok").all()
    assert frame["controller_robot.masses[0]"].nunique() == 3
    for i in (0, 4):
        assert_row_equals(frame.loc[i], nf.simulate(sweep.scenario(i)).metrics())
    written = plotting.save_sweep_plots(frame, sweep, tmp_path)
    assert sorted(path.name for path in written) == ["distributions.png", "tradeoff_kn.png"]
    assert all(path.stat().st_size > 10_000 for path in written)
    saved = sweeps.save_results(frame, tmp_path)
    again = pd.read_csv(saved[0], index_col="scenario")
    assert np.array_equal(
        again["null_space_error_rms"].to_numpy(), frame["null_space_error_rms"].to_numpy()
    )


# ---- nf.run_sweep on Dask (LocalCluster on 127.0.0.1) ----
def test_dask_local_cluster_equals_serial(kn_sweep, kn_serial):
    pytest.importorskip("distributed")
    done = []
    frame = nf.run_sweep(
        kn_sweep,
        backend="dask",
        dask_workers=2,
        chunk_size=3,
        progress=lambda count, total: done.append((count, total)),
    )
    assert [total for _, total in done] == [len(kn_sweep)] * 3
    assert done[-1][0] == len(kn_sweep)
    assert list(frame["status"]) == ["ok"] * len(KN_VALUES)
    for i, row in frame.iterrows():
        assert_row_equals(row, kn_serial[i])


@pytest.mark.parametrize("allowed_failures", [0, 3])
def test_dask_killed_worker_gives_one_row_per_scenario(kn_sweep, kn_serial, allowed_failures):
    """SIGKILL a busy worker once a chunk has completed. With retries (allowed_failures = 3) the
    lost chunk is recomputed; without (0) its rows are worker_lost; never a missing row."""
    dask = pytest.importorskip("dask")
    distributed = pytest.importorskip("distributed")
    killed: dict[str, int] = {}
    with (
        dask.config.set({"distributed.scheduler.allowed-failures": allowed_failures}),
        distributed.LocalCluster(
            n_workers=2,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        pids = client.run(os.getpid)

        def kill_a_busy_worker(done, total):
            if killed:
                return
            busy = [worker for worker, keys in client.processing().items() if keys]
            target = busy[0] if busy else next(iter(pids))
            os.kill(pids[target], signal.SIGKILL)
            killed[target] = pids[target]

        frame = nf.run_sweep(
            kn_sweep, backend="dask", scheduler=client, chunk_size=1, progress=kill_a_busy_worker
        )
        assert client.status == "running"  # a client we passed in is left open
    assert killed
    assert list(frame.index) == list(range(len(kn_sweep)))
    assert set(frame["status"]) <= {"ok", "worker_lost"}
    for i, row in frame.iterrows():
        if row["status"] == "ok":
            assert_row_equals(row, kn_serial[i])
        else:
            assert "KilledWorker" in row["message"]
            assert np.isnan(row["null_space_error_rms"])
    if allowed_failures > 0:
        assert (frame["status"] == "ok").all()


# ---- the command line ----
def test_cli_sweep_writes_table_and_plots(tmp_path, capsys):
    file = tmp_path / "sweep.toml"
    file.write_text(
        'metrics = ["obstacle_force_mean_contact_n", "null_space_error_rms", '
        '"tangential_error_max_mm", "tangential_error_rms_mm", "force_error_max_n", '
        '"force_error_rms_n"]\n'
        '[base]\nfile = "paper"\n'
        '[[axes]]\nname = "gains.kn"\nvalues = [1.0, 20.0]\n'
        '[[axes]]\nname = "obstacles[0].center[0]"\nvalues = [-0.1, -0.085]\n',
        encoding="utf-8",
    )
    out = tmp_path / "out"
    assert cli.main(["sweep", str(file), "--out", str(out), "--threads", "2"]) == 0
    expected = {
        "results.csv",
        "sweep.toml",
        "checkpoint.jsonl",
        "tradeoff_kn.png",
        "heatmap_gains_kn_obstacles_0_center_0.png",
    }
    if _has_pyarrow():
        expected.add("results.parquet")
    assert {path.name for path in out.iterdir()} == expected
    frame = pd.read_csv(out / "results.csv", index_col="scenario")
    assert len(frame) == 4
    assert (frame["status"] == "ok").all()
    assert "4 scenarios" in capsys.readouterr().out
    assert cli.main(["sweep", str(tmp_path / "missing.toml")]) == 2
    assert cli.main(["sweep", str(file), "--threads", "2", "--dask-workers", "2"]) == 2


def _has_pyarrow() -> bool:
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return False
    return True
