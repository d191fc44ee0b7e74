"""Interrupted sweeps: Ctrl-C on ``nsforce sweep`` (one line, exit code 130, the rows finished so
far), ``--resume`` (only the missing scenarios; the table of an uninterrupted run, bit for bit),
a checkpoint cut short by a hard kill, ``nf.SweepInterrupted`` from Python, on threads and Dask."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import nsforce as nf
import pytest
from nsforce import cli, sweeps
from nsforce.sweeps.backends import _ChunkSizes
from nsforce.sweeps.checkpoint import CHECKPOINT_FILE, Checkpoint

pd = pytest.importorskip("pandas")

SCENARIOS = 300
# Short runs (0.41 s of simulated time each), so that the whole file stays quick on two cores.
SHORT_SWEEP = f"""
metrics = ["null_space_error_rms", "tangential_error_max_mm", "stable"]
[base]
file = "paper"
[base.path]
x_end = -0.30
ramp_time = 0.05
hold = 0.05
[[axes]]
name = "gains.kn"
start = 1.0
stop = 20.0
num = {SCENARIOS // 10}
[[axes]]
name = "obstacles[0].center[0]"
start = -0.12
stop = -0.05
num = 10
"""


@pytest.fixture(scope="module")
def sweep_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    file = tmp_path_factory.mktemp("sweep") / "short.toml"
    file.write_text(SHORT_SWEEP, encoding="utf-8")
    return file


@pytest.fixture(scope="module")
def uninterrupted(sweep_file: Path) -> pd.DataFrame:
    frame = nf.run_sweep(sweep_file, threads=2)
    assert len(frame) == SCENARIOS
    assert (frame["status"] == "ok").all()
    return frame


def checkpoint_rows(folder: Path) -> list[int]:
    """Scenario indices of the complete rows of the checkpoint (the header line skipped)."""
    path = folder / CHECKPOINT_FILE
    if not path.is_file():
        return []
    lines = path.read_bytes().split(b"\n")[1:-1]  # the last piece: "" or a line cut short
    return [json.loads(line)["scenario"] for line in lines]


def csv_text(frame: pd.DataFrame, folder: Path) -> str:
    return sweeps.save_results(frame, folder)[0].read_text(encoding="utf-8")


def start_sweep(file: Path, out: Path, *where: str) -> subprocess.Popen[str]:
    """``nsforce sweep`` in a process group of its own (Ctrl-C in a terminal: the whole group)."""
    command = ["sweep", str(file), "--out", str(out), "--no-plots", *(where or ("--threads", "2"))]
    return subprocess.Popen(
        [sys.executable, "-m", "nsforce", *command],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        # A shell that started pytest in the background may have it ignore SIGINT; the child
        # would inherit that. Ctrl-C in a terminal reaches the command with the default action.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def ctrl_c(process: subprocess.Popen[str]) -> tuple[str, str]:
    os.killpg(process.pid, signal.SIGINT)  # the command and any worker process it started
    return process.communicate(timeout=120)


def check_interrupted(stderr: str, sweep_file: Path, out: Path) -> int:
    """Check the one line of an interrupted sweep (and nothing else); return its count."""
    assert "Traceback" not in stderr
    lines = stderr.splitlines()
    assert lines[0].startswith(f"nsforce sweep {sweep_file}: {SCENARIOS} scenarios")
    interrupted = [line for line in lines if line.startswith("nsforce: interrupted")]
    assert len(interrupted) == 1, stderr
    assert len(lines) == 2, stderr  # the start line and that one
    match = re.fullmatch(
        rf"nsforce: interrupted: (\d+) of {SCENARIOS} scenarios done; results so far in "
        rf"(.+) \(resume with: nsforce sweep (.+) --resume (.+)\)",
        interrupted[0],
    )
    assert match, interrupted[0]
    done = int(match.group(1))
    assert 0 < done < SCENARIOS
    assert Path(match.group(2)) == out / "results.csv"
    assert (Path(match.group(3)), Path(match.group(4))) == (sweep_file, out)
    return done


def check_partial(out: Path, done: int, uninterrupted: pd.DataFrame, scratch: Path) -> list[int]:
    """The checkpoint and results.csv hold the same ``done`` rows, those of a full run."""
    rows = checkpoint_rows(out)
    assert len(rows) == len(set(rows)) == done
    partial = pd.read_csv(out / "results.csv", index_col="scenario")
    assert list(partial.columns) == list(uninterrupted.columns)
    assert sorted(partial.index) == sorted(rows)
    expected = uninterrupted.loc[sorted(rows)]
    assert csv_text(partial.sort_index(), scratch / "a") == csv_text(expected, scratch / "b")
    return rows


def wait_for_rows(process: subprocess.Popen[str], out: Path, timeout: float = 120.0) -> None:
    """Return as soon as the checkpoint holds a finished row (poll every 20 ms)."""
    deadline = time.monotonic() + timeout
    while not checkpoint_rows(out):
        assert process.poll() is None, process.communicate()
        assert time.monotonic() < deadline, "no checkpoint row appeared"
        time.sleep(0.02)


def test_ctrl_c_keeps_the_finished_rows_and_resume_runs_the_rest(
    sweep_file, uninterrupted, tmp_path, capsys
):
    out = tmp_path / "out"
    process = start_sweep(sweep_file, out)
    wait_for_rows(process, out)
    stdout, stderr = ctrl_c(process)
    assert process.returncode == cli.EXIT_INTERRUPTED == 130
    done = check_interrupted(stderr, sweep_file, out)
    assert stdout == ""
    rows = check_partial(out, done, uninterrupted, tmp_path)

    assert cli.main(["sweep", str(sweep_file), "--resume", str(out), "--no-plots"]) == 0
    report = capsys.readouterr()
    assert f"resuming {out}: {SCENARIOS - done} of {SCENARIOS} scenarios to run" in report.err
    assert f"ran {SCENARIOS - done} scenarios in " in report.out
    assert f"({done} were already done)" in report.out
    after = checkpoint_rows(out)
    assert after[:done] == rows  # the finished rows are kept, not run again
    assert sorted(after) == list(range(SCENARIOS))  # and every missing one ran once
    resumed = (out / "results.csv").read_text(encoding="utf-8")
    assert resumed == csv_text(uninterrupted, tmp_path / "c")  # bit for bit (floats as repr)
    assert sweeps.checkpoint.unfinished(out) is None  # finished: a new --out run may overwrite


def test_sigterm_stops_as_ctrl_c_does(sweep_file, uninterrupted, tmp_path, capsys):
    """`kill PID` (a job scheduler, a container stop): the same line and rows, exit code 143."""
    out = tmp_path / "out"
    process = start_sweep(sweep_file, out)
    wait_for_rows(process, out)
    process.send_signal(signal.SIGTERM)  # the command only, not its process group
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == cli.EXIT_TERMINATED == 143
    done = check_interrupted(stderr, sweep_file, out)
    assert stdout == ""
    check_partial(out, done, uninterrupted, tmp_path)
    assert cli.main(["sweep", str(sweep_file), "--resume", str(out), "--no-plots"]) == 0
    assert f"ran {SCENARIOS - done} scenarios in " in capsys.readouterr().out
    assert sorted(checkpoint_rows(out)) == list(range(SCENARIOS))
    resumed = (out / "results.csv").read_text(encoding="utf-8")
    assert resumed == csv_text(uninterrupted, tmp_path / "c")


def test_ctrl_c_on_a_dask_cluster(sweep_file, uninterrupted, tmp_path):
    """Its worker processes get the Ctrl-C too: still one line, no traceback, no Dask logs."""
    pytest.importorskip("distributed")
    out = tmp_path / "out"
    process = start_sweep(sweep_file, out, "--dask-workers", "2", "--chunk-size", "10")
    wait_for_rows(process, out)
    _, stderr = ctrl_c(process)
    assert process.returncode == 130
    done = check_interrupted(stderr, sweep_file, out)
    check_partial(out, done, uninterrupted, tmp_path)


def test_a_hard_kill_loses_at_most_the_chunk_in_flight(sweep_file, uninterrupted, tmp_path):
    out = tmp_path / "out"
    process = start_sweep(sweep_file, out)
    wait_for_rows(process, out)
    process.kill()
    process.communicate(timeout=60)
    done = checkpoint_rows(out)
    assert 0 < len(done) < SCENARIOS
    with (out / CHECKPOINT_FILE).open("a", encoding="utf-8") as stream:
        stream.write('{"scenario": 299, "status": "ok", "mess')  # a row cut short by the kill
    sweep = nf.load_sweep(sweep_file)
    assert sorted(sweeps.read_checkpoint(out, sweep)) == sorted(done)
    seen: list[tuple[int, int]] = []
    frame = nf.run_sweep(
        sweep,
        threads=2,
        checkpoint=out,
        resume=True,
        progress=lambda count, total: seen.append((count, total)),
    )
    assert seen[-1] == (SCENARIOS - len(done), SCENARIOS - len(done))
    pd.testing.assert_frame_equal(frame, uninterrupted, check_exact=True)
    assert sorted(checkpoint_rows(out)) == list(range(SCENARIOS))  # the cut line is gone


def stop_after_first_chunk(count: int, total: int) -> None:
    raise KeyboardInterrupt  # what Ctrl-C raises in the main thread


@pytest.mark.parametrize("backend", ["threads", "dask"])
def test_run_sweep_interrupted_from_python_resumes(sweep_file, uninterrupted, tmp_path, backend):
    if backend == "dask":
        pytest.importorskip("distributed")
        options = {"backend": "dask", "dask_workers": 2}
    else:
        options = {"threads": 2}
    sweep = nf.load_sweep(sweep_file)
    with pytest.raises(nf.SweepInterrupted) as caught:
        nf.run_sweep(
            sweep,
            chunk_size=40,
            progress=stop_after_first_chunk,
            checkpoint=tmp_path,
            **options,
        )
    interrupted = caught.value
    assert isinstance(interrupted, KeyboardInterrupt)
    assert interrupted.total == SCENARIOS
    assert interrupted.directory == tmp_path
    assert interrupted.done == len(interrupted.results) == 40
    assert sorted(checkpoint_rows(tmp_path)) == list(interrupted.results.index)
    expected = uninterrupted.loc[interrupted.results.index]
    pd.testing.assert_frame_equal(interrupted.results, expected, check_exact=True)
    frame = nf.run_sweep(sweep, checkpoint=tmp_path, resume=True, threads=2)
    pd.testing.assert_frame_equal(frame, uninterrupted, check_exact=True)


def test_an_interrupt_within_an_append_leaves_the_rows_it_reports(
    sweep_file, uninterrupted, tmp_path, monkeypatch
):
    """Ctrl-C can land while a chunk's rows are being written: the checkpoint is then rewritten
    to hold exactly the rows the interrupt reports (the race the command's test once hit)."""
    original = Checkpoint.append
    calls: list[int] = []

    def append_cut_short(self, indices, part):
        calls.append(len(indices))
        if len(calls) < 3:
            return original(self, indices, part)
        with self.path.open("a", encoding="utf-8") as stream:
            stream.write('{"scenario": ')  # the rows half written, then Ctrl-C
        raise KeyboardInterrupt

    monkeypatch.setattr(Checkpoint, "append", append_cut_short)
    sweep = nf.load_sweep(sweep_file)
    with pytest.raises(nf.SweepInterrupted) as caught:
        nf.run_sweep(sweep, threads=2, chunk_size=25, checkpoint=tmp_path)
    assert caught.value.done == 75  # the third chunk was computed: its rows are reported
    assert checkpoint_rows(tmp_path) == list(caught.value.results.index) == list(range(75))
    monkeypatch.setattr(Checkpoint, "append", original)
    frame = nf.run_sweep(sweep, threads=2, checkpoint=tmp_path, resume=True)
    pd.testing.assert_frame_equal(frame, uninterrupted, check_exact=True)


def test_threads_chunks_are_sized_to_answer_ctrl_c_quickly():
    sizes = _ChunkSizes(None, threads=2)
    assert sizes.next() == 4  # before any timing: two scenarios per thread
    sizes.record(runs=10, seconds=0.2)  # 20 ms per run: 25 runs make half a second
    assert sizes.next() == 25
    sizes.record(runs=4, seconds=8.0)  # slow runs: one per thread, never fewer
    assert sizes.next() == 2
    sizes.record(runs=256, seconds=0.01)  # very quick runs: at most 256 per chunk
    assert sizes.next() == 256
    fixed = _ChunkSizes(7, threads=2)
    fixed.record(runs=7, seconds=100.0)
    assert fixed.next() == 7  # --chunk-size is kept as given


def test_resume_refuses_another_sweep(sweep_file, tmp_path, capsys):
    sweep = nf.load_sweep(sweep_file)
    Checkpoint(tmp_path / "out", sweep, resume=False)  # sweep.toml and an empty checkpoint
    assert sweeps.read_checkpoint(tmp_path / "out", sweep) == {}
    other = tmp_path / "other.toml"
    other.write_text(SHORT_SWEEP.replace("hold = 0.05", "hold = 0.06"), encoding="utf-8")
    assert cli.main(["sweep", str(other), "--resume", str(tmp_path / "out")]) == 2
    assert "out/sweep.toml is another sweep" in capsys.readouterr().err
    with pytest.raises(ValueError, match="another sweep"):
        nf.run_sweep(other, checkpoint=tmp_path / "out", resume=True)
    assert cli.main(["sweep", str(sweep_file), "--resume", str(tmp_path / "none")]) == 2
    assert "holds no sweep to resume (no sweep.toml)" in capsys.readouterr().err
    with pytest.raises(ValueError, match="resume needs the checkpoint"):
        nf.run_sweep(sweep, resume=True)
    assert cli.main(["sweep", str(sweep_file), "--out", "a", "--resume", "b"]) == 2
    assert not os.path.exists("a")


def test_out_over_an_unfinished_sweep_is_refused_and_points_to_resume(sweep_file, tmp_path, capsys):
    sweep = nf.load_sweep(sweep_file)
    out = tmp_path / "out"
    Checkpoint(out, sweep, resume=False)  # sweep.toml and a checkpoint with no rows yet
    assert sweeps.checkpoint.unfinished(out) == (0, len(sweep))
    assert cli.main(["sweep", str(sweep_file), "--out", str(out), "--no-plots"]) == 2
    error = capsys.readouterr().err
    assert f"{out} holds an unfinished sweep (0 of {len(sweep)} scenarios done)" in error
    assert f"--resume {out}" in error
    assert not (out / "results.csv").exists()  # nothing was run or overwritten
    # A folder without a checkpoint, or a finished one, is no obstacle.
    assert sweeps.checkpoint.unfinished(tmp_path / "elsewhere") is None
