"""What a sweep's base scenario is: planar (the paper's arm) or spatial (``kind = "spatial"``).

The two differ in how a point's scenario is built and run, and in their metrics; everything
else of a sweep (axes, chunks, checkpoints, Ctrl-C, the table) is the same.
"""

from __future__ import annotations

import concurrent.futures
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from nsforce.run_status import status_note
from nsforce.simulation import METRIC_NAMES, simulate
from nsforce.spatial_simulation import SPATIAL_METRIC_NAMES


def is_spatial(base: Mapping[str, Any]) -> bool:
    """Whether the scenario dictionary ``base`` is a spatial scenario's."""
    return base.get("kind") == "spatial"


def metric_names(base: Mapping[str, Any]) -> tuple[str, ...]:
    """The metrics of a run of ``base``, in column order."""
    return SPATIAL_METRIC_NAMES if is_spatial(base) else METRIC_NAMES


def runs_one_by_one(base: Mapping[str, Any], scenarios: Sequence[Any]) -> bool:
    """Whether a chunk's scenarios run one call each (:func:`execute_scenarios`).

    Spatial ones, and planar ones with the real robot's effects, do (the compiled batch runs the
    ideal planar loop only).
    """
    return is_spatial(base) or any(getattr(s, "_effects", None) is not None for s in scenarios)


def execute_scenarios(
    size: int,
    built_status: Sequence[str],
    built_message: Sequence[str],
    groups: Sequence[tuple[list[int], list[Any]]],
    threads: int,
    names: Sequence[str] = SPATIAL_METRIC_NAMES,
) -> dict[str, Any]:
    """Run a chunk's built scenarios on ``threads`` Python threads; return its columns.

    ``groups`` holds (rows, scenarios); the rows that did not build keep their status and
    message. Each run is :func:`nsforce.simulate` (a spatial scenario on its plant; the C++ loops
    release the GIL); an exception in a run is that row's ``error``. ``names`` are the metric
    columns, :data:`SPATIAL_METRIC_NAMES` or :data:`METRIC_NAMES`.
    """
    metrics = np.full((size, len(names)), np.nan)
    t_end = np.full(size, np.nan)
    status = list(built_status)
    message = list(built_message)

    def run(scenario: Any) -> Any:
        try:
            return simulate(scenario)
        except Exception as error:
            return error

    for rows, scenarios in groups:
        with concurrent.futures.ThreadPoolExecutor(max_workers=threads) as pool:
            results = list(pool.map(run, scenarios))
        for row, result in zip(rows, results, strict=True):
            if isinstance(result, Exception):
                status[row], message[row] = "error", f"{type(result).__name__}: {result}"
                continue
            row_metrics = result.metrics()
            metrics[row] = [float(row_metrics[name]) for name in names]
            t_end[row] = float(result.t[-1]) if len(result.t) else 0.0
            status[row] = result.status
            note = status_note(result.status, row_metrics)
            if result.status == "diverged":
                note = f"diverged at t = {t_end[row]:.6g} s"
            if note:
                message[row] = f"{note}; {message[row]}" if message[row] else note
    return {"status": status, "message": message, "t_end_s": t_end, "metrics": metrics}


__all__ = ["execute_scenarios", "is_spatial", "metric_names", "runs_one_by_one"]
