"""Many closed-loop runs on C++ threads (wraps ``batch.hpp``): :func:`simulate_batch`.

The engine of the parameter sweeps (:mod:`nsforce.sweeps`): it runs scenarios on C++ threads with
the GIL released and gives results identical, bit for bit, to :func:`nsforce.simulate` run one by
one (the same compiled loop on the same inputs; the threads share nothing mutable).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from nsforce import _core
from nsforce.scenarios import Scenario
from nsforce.simulation import (
    METRIC_NAMES,
    SimulationResult,
    presses_wall,
    result_from_log,
    run_status,
)

BATCH_OK, BATCH_DIVERGED, BATCH_FAILED = (
    int(code.value)
    for code in (_core.BatchStatus.ok, _core.BatchStatus.diverged, _core.BatchStatus.failed)
)
"""The status codes of ``BatchResults.status`` (C++ ``BatchStatus``): reached the end, stopped
early, failed."""


def default_threads() -> int:
    """The cores this process may use (``os.sched_getaffinity``, else ``os.cpu_count()``)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def thread_count(threads: int | None, name: str = "threads") -> int:
    """``threads`` checked (a positive integer), or :func:`default_threads` for ``None``."""
    if threads is None:
        return default_threads()
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"{name} must be a positive integer or None, got {threads!r}")
    return int(threads)


def _job_inputs(scenario: Scenario) -> tuple[Any, ...]:
    """The arguments of ``BatchJobs.add`` for one scenario (:meth:`Scenario._core_job`).

    Built and validated once, with the scenario; the job list copies the controller and plant.
    A scenario with the real robot's effects is refused: the batch runs the ideal loop only.
    """
    if getattr(scenario, "_effects", None) is not None:
        raise ValueError(
            "simulate_batch runs the ideal loop: this scenario has the real robot's effects "
            f"({scenario.real_robot.summary()}); run it with nf.simulate, or sweep it "
            "(nsforce sweep runs such points one call each)"
        )
    return scenario._core_job()


def compile_jobs(scenarios: Sequence[Scenario]) -> Any:
    """A compiled job list (``_core.BatchJobs<N>``) for scenarios of one joint count."""
    jobs = _core.BatchJobs()
    for scenario in scenarios:
        jobs.add(*_job_inputs(scenario))
    return jobs


def by_dof(scenarios: Sequence[Scenario]) -> dict[int, list[int]]:
    """The indices of ``scenarios`` grouped by joint count (one compiled job list each)."""
    groups: dict[int, list[int]] = {}
    for index, scenario in enumerate(scenarios):
        groups.setdefault(scenario.dof, []).append(index)
    return groups


def _metrics_dict(row: np.ndarray) -> dict[str, Any]:
    metrics: dict[str, Any] = {
        name: float(value) for name, value in zip(METRIC_NAMES, row, strict=True)
    }
    metrics["stable"] = bool(row[METRIC_NAMES.index("stable")] != 0.0)
    return metrics


def _checked(scenarios: Iterable[Scenario]) -> list[Scenario]:
    scenarios = list(scenarios)
    for index, scenario in enumerate(scenarios):
        if not isinstance(scenario, Scenario):
            raise TypeError(
                f"scenarios[{index}] must be a nsforce.Scenario, got {type(scenario).__name__}"
            )
    return scenarios


def simulate_batch(
    scenarios: Iterable[Scenario], threads: int | None = None
) -> list[SimulationResult]:
    """Run many scenarios on C++ threads (the GIL is released) and return their results.

    Each result equals ``nf.simulate(scenario)`` bit for bit, whatever ``threads`` is: every job
    runs the same compiled closed loop on its own fresh controller and plant, and the threads share
    nothing mutable (work is handed out one scenario at a time through an atomic counter).

    Parameters
    ----------
    scenarios : iterable of Scenario
        Any mix of joint counts.
    threads : int, optional
        Worker threads; default all cores (:func:`default_threads`).

    Returns
    -------
    list of SimulationResult
        In the order of ``scenarios``. Every full log is kept (about 0.4 MB per default-length
        scenario); for large sweeps use :func:`nsforce.run_sweep`, which keeps the metrics only.
    """
    scenarios = _checked(scenarios)
    count = thread_count(threads)
    results: list[SimulationResult | None] = [None] * len(scenarios)
    for indices in by_dof(scenarios).values():
        group = [scenarios[i] for i in indices]
        out = compile_jobs(group).run(count, True)
        status, metrics, errors = out.status, out.metrics, out.errors
        for k, index in enumerate(indices):
            if status[k] == BATCH_FAILED:
                raise RuntimeError(f"scenarios[{index}]: the run failed: {errors[k]}")
            results[index] = result_from_log(group[k], out.log(k), _metrics_dict(metrics[k]))
    return [result for result in results if result is not None]


def simulate_batch_metrics(
    scenarios: Iterable[Scenario], threads: int | None = None
) -> dict[str, np.ndarray]:
    """The metrics-only fast path of :func:`simulate_batch`: no logs are kept.

    Each thread reuses one log buffer, so memory stays flat however many scenarios there are.
    The numbers equal ``nf.simulate(scenario).metrics()`` bit for bit.

    Returns
    -------
    dict of ndarray, each (K,)
        ``status`` (:data:`nsforce.simulation.RUN_STATUSES`), ``t_end_s`` (time of the last
        sample, s) and one array per name of :data:`nsforce.simulation.METRIC_NAMES`
        (``stable`` as bool).
    """
    scenarios = _checked(scenarios)
    count = thread_count(threads)
    size = len(scenarios)
    metrics = np.full((size, len(METRIC_NAMES)), np.nan)
    t_end = np.full(size, np.nan)
    status = np.full(size, "ok", dtype=object)
    for indices in by_dof(scenarios).values():
        out = compile_jobs([scenarios[i] for i in indices]).run(count, False)
        codes, errors = out.status, out.errors
        for k, index in enumerate(indices):
            if codes[k] == BATCH_FAILED:
                raise RuntimeError(f"scenarios[{index}]: the run failed: {errors[k]}")
        metrics[indices] = out.metrics
        for k, index in enumerate(indices):
            row = dict(zip(METRIC_NAMES, out.metrics[k], strict=True))
            status[index] = run_status(
                codes[k] == BATCH_DIVERGED, row, presses_wall(scenarios[index])
            )
        t_end[indices] = out.end_time
    columns: dict[str, np.ndarray] = {"status": status.astype(str), "t_end_s": t_end}
    for number, name in enumerate(METRIC_NAMES):
        column = metrics[:, number]
        columns[name] = column != 0.0 if name == "stable" else column
    return columns


__all__ = ["default_threads", "simulate_batch", "simulate_batch_metrics"]
