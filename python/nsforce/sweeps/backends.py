"""Sweep back ends: the points of a sweep run in chunks on C++ threads or as Dask tasks.

Both back ends share the unit of work, :func:`run_chunk` (build each point's scenario, run the
chunk on the C++ batch engine, :mod:`nsforce.batch`); :func:`run_sweep` gathers the chunks into
one table (:mod:`nsforce.sweeps.results`), keeps each chunk's rows in a checkpoint folder when
asked (:mod:`nsforce.sweeps.checkpoint`) and turns Ctrl-C into :class:`SweepInterrupted` with the
rows finished so far. dask.distributed is an optional dependency of
``backend="dask"`` (``pip install 'nsforce[sweep]'``), imported only there.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import contextlib
import math
import os
import signal
import sys
import threading
import time
import uuid
import warnings
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce.batch import BATCH_DIVERGED, BATCH_FAILED, by_dof, compile_jobs, thread_count
from nsforce.scenarios import InitialPoseError, Scenario, StiffContactWarning
from nsforce.scenarios.spatial_schema import spatial_scenario_from_dict
from nsforce.simulation import METRIC_NAMES, presses_wall, run_status, status_note
from nsforce.sweeps._paths import apply_point
from nsforce.sweeps.checkpoint import Checkpoint, SweepInterrupted
from nsforce.sweeps.kinds import execute_scenarios, is_spatial, metric_names, runs_one_by_one
from nsforce.sweeps.results import results_frame
from nsforce.sweeps.spec import Sweep, load_sweep

if TYPE_CHECKING:
    import pandas as pd

BACKENDS: tuple[str, ...] = ("threads", "dask")


@dataclass
class _Prepared:
    """A chunk whose scenarios are built: compiled job lists and the rows that did not build.

    For a spatial sweep, or one with the real robot's effects, each group holds the built
    scenarios instead of compiled jobs (``one_by_one``: their metric names), run one call each on
    a Python thread pool (the C++ loops release the GIL).
    """

    size: int
    status: list[str]
    message: list[str]
    groups: list[tuple[list[int], Any]]
    presses_wall: list[bool]  # per row: the status rule's question (simulation.run_status)
    one_by_one: tuple[str, ...] = ()


def _build(data: Mapping[str, Any]) -> tuple[Any, str, str]:
    """``(scenario or None, status, message)``; warnings go into the message, not to the user."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            scenario: Any = (
                spatial_scenario_from_dict(data) if is_spatial(data) else Scenario.from_dict(data)
            )
            status = "ok"
            problem = ""
        except InitialPoseError as error:
            scenario, status, problem = None, "initial_pose_failed", str(error)
        except (TypeError, ValueError) as error:
            scenario, status, problem = None, "invalid_scenario", str(error)
    notes = [problem] if problem else []
    notes += [f"{w.category.__name__}: {w.message}" for w in caught]
    return scenario, status, "; ".join(notes)


def _prepare(
    base: Mapping[str, Any], paths: Sequence[Sequence[str | int]], points: Sequence[Any]
) -> _Prepared:
    """Build each point's scenario (initial pose included) and its compiled job."""
    size = len(points)
    status = ["ok"] * size
    message = [""] * size
    built: list[tuple[int, Any]] = []
    for row, values in enumerate(points):
        scenario, status[row], message[row] = _build(apply_point(base, paths, values))
        if scenario is not None:
            built.append((row, scenario))
    if runs_one_by_one(base, [scenario for _, scenario in built]):
        rows = [row for row, _ in built]
        groups = [(rows, [scenario for _, scenario in built])] if built else []
        names = metric_names(base)
        return _Prepared(size, status, message, groups, [False] * size, one_by_one=names)
    groups: list[tuple[list[int], Any]] = []
    scenarios = [scenario for _, scenario in built]
    for indices in by_dof(scenarios).values():
        rows = [built[i][0] for i in indices]
        groups.append((rows, compile_jobs([scenarios[i] for i in indices])))
    pressing = [False] * size
    for row, scenario in built:
        pressing[row] = presses_wall(scenario)
    return _Prepared(size, status, message, groups, pressing)


def _execute(prepared: _Prepared, threads: int) -> dict[str, Any]:
    """Run a prepared chunk (metrics only) and return its columns."""
    if prepared.one_by_one:
        return execute_scenarios(
            prepared.size,
            prepared.status,
            prepared.message,
            prepared.groups,
            threads,
            prepared.one_by_one,
        )
    metrics = np.full((prepared.size, len(METRIC_NAMES)), np.nan)
    t_end = np.full(prepared.size, np.nan)
    status = list(prepared.status)
    message = list(prepared.message)
    for rows, jobs in prepared.groups:
        out = jobs.run(threads, False)
        codes, values, ends, errors = out.status, out.metrics, out.end_time, out.errors
        for k, row in enumerate(rows):
            if codes[k] == BATCH_FAILED:
                status[row], message[row] = "error", errors[k]
                continue
            metrics[row] = values[k]
            t_end[row] = ends[k]
            row_metrics = dict(zip(METRIC_NAMES, values[k], strict=True))
            status[row] = run_status(
                codes[k] == BATCH_DIVERGED, row_metrics, prepared.presses_wall[row]
            )
            note = status_note(status[row], row_metrics)
            if status[row] == "diverged":
                note = f"diverged at t = {ends[k]:.6g} s"
            if note:
                message[row] = f"{note}; {message[row]}" if message[row] else note
    return {"status": status, "message": message, "t_end_s": t_end, "metrics": metrics}


def run_chunk(
    base: Mapping[str, Any],
    paths: Sequence[Sequence[str | int]],
    points: Sequence[Any],
    threads: int = 1,
) -> dict[str, Any]:
    """Run one chunk of sweep points: the unit of work of a Dask task.

    Builds each point's scenario and runs the chunk on ``threads`` C++ threads (1 in a Dask
    worker, so a worker process uses one core). Never raises for a bad point: its status says
    what happened. Returns the columns ``status``, ``message``, ``t_end_s`` (K,) and ``metrics``
    (K, 11) in the order of :data:`nsforce.simulation.METRIC_NAMES` (a spatial base's: (K, 15),
    :data:`nsforce.spatial_simulation.SPATIAL_METRIC_NAMES`).
    """
    return _execute(_prepare(base, paths, points), threads)


def _lost(size: int, status: str, reason: str, metric_count: int) -> dict[str, Any]:
    return {
        "status": [status] * size,
        "message": [reason] * size,
        "t_end_s": np.full(size, np.nan),
        "metrics": np.full((size, metric_count), np.nan),
    }


def _chunk_size(chunk_size: int | None, default: int) -> int:
    if chunk_size is None:
        return max(1, default)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)):
        raise ValueError(f"chunk_size must be a positive integer or None, got {chunk_size!r}")
    if chunk_size < 1:
        raise ValueError(f"chunk_size must be a positive integer or None, got {chunk_size!r}")
    return int(chunk_size)


class _Progress:
    """Progress reporting: nothing, a tqdm bar on stderr, or a callback ``f(done, total)``."""

    def __init__(self, progress: bool | Callable[[int, int], Any], total: int) -> None:
        self.total = total
        self.done = 0
        self._callback: Callable[[int, int], Any] | None = None
        self._bar: Any = None
        if callable(progress):
            self._callback = progress
        elif progress:
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc="sweep", unit="run", file=sys.stderr, disable=None)

    def update(self, count: int) -> None:
        self.done += count
        if self._bar is not None:
            self._bar.update(count)
        if self._callback is not None:
            self._callback(self.done, self.total)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


_CHUNK_SECONDS = 0.5
"""The run time a threads chunk is sized for: Ctrl-C waits for the chunk in flight, at most this."""
_MAX_CHUNK = 256


class _ChunkSizes:
    """Chunk sizes of the threads back end: fixed, or sized from the last chunk's run time."""

    def __init__(self, fixed: int | None, threads: int) -> None:
        self.fixed = fixed
        self.threads = threads
        self.per_run: float | None = None

    def next(self) -> int:
        if self.fixed is not None:
            return self.fixed
        if self.per_run is None or self.per_run <= 0.0:
            return 2 * self.threads
        return int(min(_MAX_CHUNK, max(self.threads, _CHUNK_SECONDS / self.per_run)))

    def record(self, runs: int, seconds: float) -> None:
        self.per_run = seconds / max(1, runs)


def _timed(prepared: _Prepared, threads: int) -> tuple[dict[str, Any], float]:
    start = time.perf_counter()
    part = _execute(prepared, threads)
    return part, time.perf_counter() - start


def _run_threads(
    sweep: Sweep,
    points: list[Any],
    todo: list[int],
    threads: int,
    chunk_size: int | None,
    report: _Progress,
) -> Iterator[tuple[list[int], dict[str, Any]]]:
    """Chunks on the C++ pool; the next chunk's scenarios are built while the current one runs.

    On ``KeyboardInterrupt`` the chunk in flight (the C++ pool cannot be stopped) is waited for
    and yielded before the interrupt goes on.
    """
    paths = [axis.path for axis in sweep.axes]
    sizes = _ChunkSizes(chunk_size, threads)
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as executor:
        pending: tuple[list[int], concurrent.futures.Future[Any]] | None = None
        start = 0
        try:
            while start < len(todo) or pending is not None:
                following = None
                if start < len(todo):
                    chunk = todo[start : start + sizes.next()]
                    start += len(chunk)
                    following = (chunk, _prepare(sweep.base, paths, [points[i] for i in chunk]))
                if pending is not None:
                    finished, future = pending
                    part, seconds = future.result()
                    pending = None
                    sizes.record(len(finished), seconds)
                    yield finished, part
                    report.update(len(finished))
                if following is not None:
                    pending = (following[0], executor.submit(_timed, following[1], threads))
        except KeyboardInterrupt:
            if pending is not None:
                yield pending[0], pending[1].result()[0]
            raise


def _is_worker_loss(error: BaseException) -> bool:
    from distributed.comm.core import CommClosedError
    from distributed.scheduler import KilledWorker

    return isinstance(
        error,
        (
            KilledWorker,
            CommClosedError,
            asyncio.CancelledError,
            concurrent.futures.CancelledError,
        ),
    )


@contextlib.contextmanager
def _workers_ignore_ctrl_c() -> Iterator[None]:
    """Worker processes started within ignore SIGINT (they inherit the disposition).

    Ctrl-C in a terminal reaches the whole process group: the embedded cluster's workers would
    each print a traceback. They are closed by this process instead. A Ctrl-C while they start
    is ignored too. Nothing changes outside the main thread.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _distributed_loggers() -> list[Any]:
    """dask.distributed's loggers and those of tornado, its event loop.

    tornado logs an exception raised in a callback ("Exception in callback ... Traceback") on
    ``tornado.application``: a cluster closed by Ctrl-C while a callback runs prints one (seen
    once in CI under load).
    """
    import logging

    prefixes = ("distributed", "tornado")
    names = [*prefixes] + [
        name
        for name in logging.root.manager.loggerDict
        if name.startswith(tuple(f"{prefix}." for prefix in prefixes))
    ]
    return [logging.getLogger(name) for name in names]


def _mute_distributed_logs() -> None:
    """dask.distributed's and tornado's loggers at CRITICAL (workers of a closing cluster)."""
    for logger in _distributed_loggers():
        logger.setLevel("CRITICAL")


@contextlib.contextmanager
def _quiet_distributed_logs() -> Iterator[None]:
    """dask.distributed's and tornado's loggers at CRITICAL within (levels put back after)."""
    loggers = _distributed_loggers()
    levels = [logger.level for logger in loggers]
    _mute_distributed_logs()
    try:
        yield
    finally:
        for logger, level in zip(loggers, levels, strict=True):
            logger.setLevel(level)


def _run_dask(
    sweep: Sweep,
    points: list[Any],
    todo: list[int],
    dask_workers: int | None,
    scheduler: Any,
    chunk_size: int | None,
    report: _Progress,
) -> Iterator[tuple[list[int], dict[str, Any]]]:
    """Chunks as Dask tasks (each runs the C++ batch on one thread); cancelled on Ctrl-C."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as error:
        raise ImportError(
            "backend='dask' needs dask.distributed: pip install 'nsforce[sweep]'"
        ) from error

    paths = [list(axis.path) for axis in sweep.axes]
    with contextlib.ExitStack() as stack:
        if scheduler is None:
            workers = thread_count(dask_workers, "dask_workers")
            # The embedded cluster's scheduler runs in this process: its log lines (e.g. the keys
            # it could not gather when Ctrl-C cancels a gather) are internals the user never
            # asked for; what happens to a chunk is in its rows (status and message).
            stack.enter_context(_quiet_distributed_logs())
            with _workers_ignore_ctrl_c():
                cluster = stack.enter_context(
                    LocalCluster(
                        n_workers=workers,
                        threads_per_worker=1,
                        processes=True,
                        host="127.0.0.1",
                        dashboard_address=None,
                        # Its HTTP server (metrics, no dashboard) on a free port: on 8787, the
                        # default, it warns whenever another cluster on the machine has it.
                        scheduler_kwargs={"dashboard": False, "dashboard_address": "127.0.0.1:0"},
                    )
                )
            client = stack.enter_context(Client(cluster))
        elif isinstance(scheduler, Client):
            client = scheduler
        else:
            client = stack.enter_context(Client(scheduler))
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = _chunk_size(chunk_size, min(64, math.ceil(len(todo) / (16 * workers))))
        chunks = [todo[start : start + size] for start in range(0, len(todo), size)]
        token = uuid.uuid4().hex[:12]
        futures = {}
        for number, chunk in enumerate(chunks):
            future = client.submit(
                run_chunk,
                sweep.base,
                paths,
                [points[i] for i in chunk],
                1,
                key=f"nsforce-sweep-{token}-{number}",
                pure=False,
                retries=1,
            )
            futures[future.key] = (chunk, future)
        try:
            for future in as_completed([future for _, future in futures.values()]):
                chunk = futures[future.key][0]
                try:
                    part = future.result()
                except (Exception, asyncio.CancelledError) as error:
                    status = "worker_lost" if _is_worker_loss(error) else "error"
                    reason = f"{type(error).__name__}: {error}"
                    part = _lost(len(chunk), status, reason, len(sweep.metric_names))
                finally:
                    future.release()
                yield chunk, part
                report.update(len(chunk))
        except (KeyboardInterrupt, GeneratorExit):  # Ctrl-C here, or where the rows are kept
            if scheduler is not None:
                with contextlib.suppress(Exception):
                    client.cancel([future for _, future in futures.values()])
                raise
            # The embedded cluster is closed with its tasks running: quietly (its scheduler runs
            # here, its workers are told first; they log the tasks they lose as warnings).
            with contextlib.suppress(Exception):
                client.run(_mute_distributed_logs)
            with _quiet_distributed_logs():
                stack.close()
            raise


def _as_sweep(sweep: Any) -> Sweep:
    if isinstance(sweep, Sweep):
        return sweep
    if isinstance(sweep, (str, os.PathLike)):
        return load_sweep(sweep)
    if isinstance(sweep, Mapping):
        return Sweep.from_dict(sweep)
    raise TypeError(
        f"sweep must be a Sweep, a sweep TOML file or a mapping, got {type(sweep).__name__}"
    )


def run_sweep(
    sweep: Sweep | str | os.PathLike[str] | Mapping[str, Any],
    backend: str = "threads",
    threads: int | None = None,
    dask_workers: int | None = None,
    scheduler: Any = None,
    chunk_size: int | None = None,
    progress: bool | Callable[[int, int], Any] = False,
    checkpoint: str | os.PathLike[str] | None = None,
    resume: bool = False,
) -> pd.DataFrame:
    """Run every scenario of a sweep and gather one table.

    Parameters
    ----------
    sweep : Sweep, path or mapping
        A :class:`Sweep`, a sweep TOML file (:func:`load_sweep`) or its dictionary.
    backend : {"threads", "dask"}
        ``"threads"``: the C++ thread pool of this process (the GIL is released; scenarios are
        built in chunks, the next chunk while the current one runs). ``"dask"``: chunks of
        scenarios as tasks on a dask.distributed cluster; each task builds its scenarios and runs
        them on one C++ thread, so a worker process uses one core.
    threads : int, optional
        Threads of the ``"threads"`` backend; default all cores.
    dask_workers : int, optional
        Worker processes of the embedded ``LocalCluster`` (one thread each, on 127.0.0.1 only);
        default all cores. Not with ``scheduler``.
    scheduler : str or distributed.Client or cluster, optional
        A running cluster instead of the embedded one: a scheduler address
        (``"tcp://10.0.0.5:8786"``), a ``distributed.Client`` (left open) or a cluster object.
        Its workers need nsforce installed.
    chunk_size : int, optional
        Scenarios per chunk (per Dask task). Default: for threads, chunks sized to run about half
        a second each (from the last chunk's run time; at most 256 scenarios), so that Ctrl-C,
        which waits for the chunk in flight, is answered within about a second; for Dask, 16
        chunks per worker, at most 64 scenarios each.
    progress : bool or callable, optional
        ``True``: a tqdm bar on stderr; a callable gets ``(done, total)`` after each chunk (counts
        of the scenarios this call runs).
    checkpoint : str or path-like, optional
        A folder that keeps the finished rows as the sweep runs (:mod:`nsforce.sweeps.checkpoint`:
        ``sweep.toml`` and ``checkpoint.jsonl``, appended after each chunk), so that an
        interrupted or killed sweep can be resumed. Without ``resume`` it starts afresh.
    resume : bool
        Run only the scenarios that ``checkpoint`` does not hold yet (``ValueError`` when it holds
        another sweep or none); the table is the same as an uninterrupted run's, bit for bit.

    Returns
    -------
    pandas.DataFrame
        One row per scenario, indexed ``0..len(sweep)-1`` (index name ``scenario``), in point
        order: the axis columns (a vector value split into ``name[i]``), ``status`` (one of
        :data:`~nsforce.sweeps.STATUSES`), the kept metrics (partial for ``diverged``, NaN for
        rows without a run; ``stable`` is a nullable boolean), ``t_end_s`` (time of the last
        sample) and ``message``. A failed or diverged run is a row, never an exception: a chunk
        whose Dask worker died is retried by Dask (``distributed.scheduler.allowed-failures``
        times), and if it still fails its rows are ``worker_lost``. A single
        :class:`~nsforce.StiffContactWarning` summarises the points whose contacts are too stiff
        for their plant step.
    """
    try:
        import pandas  # noqa: F401
    except ImportError as error:  # pragma: no cover - pandas is in the sweep extra
        raise ImportError("run_sweep needs pandas: pip install 'nsforce[sweep]'") from error
    sweep = _as_sweep(sweep)
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if backend == "threads" and (dask_workers is not None or scheduler is not None):
        raise ValueError("dask_workers and scheduler are options of backend='dask'")
    if backend == "dask" and threads is not None:
        raise ValueError("threads is an option of backend='threads' (Dask workers use one each)")
    if dask_workers is not None and scheduler is not None:
        raise ValueError("give dask_workers (embedded LocalCluster) or scheduler, not both")
    if resume and checkpoint is None:
        raise ValueError("resume needs the checkpoint folder to resume from")
    count = thread_count(threads)
    size = None if chunk_size is None else _chunk_size(chunk_size, 1)
    if dask_workers is not None:
        thread_count(dask_workers, "dask_workers")
    points = sweep.points()
    total = len(points)
    status: list[str] = [""] * total
    message: list[str] = [""] * total
    t_end = np.full(total, np.nan)
    metrics = np.full((total, len(sweep.metric_names)), np.nan)
    store = None if checkpoint is None else Checkpoint(checkpoint, sweep, resume)
    done: set[int] = set()
    for index, row in ({} if store is None else store.rows).items():
        status[index], message[index], t_end[index] = row.status, row.message, row.t_end_s
        metrics[index] = row.metrics
        done.add(index)
    todo = [index for index in range(total) if index not in done]
    report = _Progress(progress, len(todo))
    parts: Iterator[tuple[list[int], dict[str, Any]]] = iter(())
    try:
        if todo and backend == "threads":
            parts = _run_threads(sweep, points, todo, count, size, report)
        elif todo:
            parts = _run_dask(sweep, points, todo, dask_workers, scheduler, chunk_size, report)
        for chunk, part in parts:
            for k, row in enumerate(chunk):
                status[row] = part["status"][k]
                message[row] = part["message"][k]
            t_end[chunk] = part["t_end_s"]
            metrics[chunk] = part["metrics"]
            done.update(chunk)
            if store is not None:
                store.append(chunk, part)
    except KeyboardInterrupt:
        if hasattr(parts, "close"):
            parts.close()
        report.close()
        rows = sorted(done)
        if store is not None:  # the interrupt may have cut an append short
            kept = {
                "status": [status[i] for i in rows],
                "message": [message[i] for i in rows],
                "t_end_s": t_end[rows],
                "metrics": metrics[rows],
            }
            store.rewrite(rows, kept)
        frame = results_frame(sweep, status, message, t_end, metrics).loc[rows]
        where = None if store is None else store.directory
        raise SweepInterrupted(frame, len(done), total, where) from None
    finally:
        report.close()
    frame = results_frame(sweep, status, message, t_end, metrics)
    stiff = sum(StiffContactWarning.__name__ in text for text in message)
    if stiff:
        warnings.warn(
            f"{stiff} of {total} sweep scenarios have a contact too stiff for their plant_dt "
            "(see the message column)",
            StiffContactWarning,
            stacklevel=2,
        )
    return frame


__all__ = ["BACKENDS", "run_chunk", "run_sweep"]
