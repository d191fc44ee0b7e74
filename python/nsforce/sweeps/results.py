"""Sweep results: the statuses of a row, the result table, and writing it.

:func:`nsforce.run_sweep` returns a pandas DataFrame with one row per scenario: the axis values, a
``status`` (one of :data:`STATUSES`), the metrics, ``t_end_s`` and a ``message``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    import pandas as pd

    from nsforce.sweeps.spec import Sweep

STATUSES: tuple[str, ...] = (
    "ok",
    "left_wall",
    "left_path",
    "diverged",
    "initial_pose_failed",
    "invalid_scenario",
    "error",
    "worker_lost",
)
"""Values of the ``status`` column of :func:`nsforce.run_sweep`.

``ok``: the run reached the end. ``left_wall``, ``left_path``: it reached the end off the wall
or the path by more than the documented bounds (:func:`nsforce.simulation.run_status`); its
metrics are complete. ``diverged``: it stopped early (non-finite state or joint speed at
``max_joint_speed``); its metrics cover the samples before that. ``initial_pose_failed``: the
scenario's initial pose could not be found (:class:`~nsforce.InitialPoseError`); no run.
``invalid_scenario``: the point's scenario is invalid (for example a control period that is not a
whole multiple of the plant step); no run. ``error``: an unexpected exception in the run or its
task. ``worker_lost``: the Dask worker running the chunk died and Dask gave up retrying it. The
``message`` column says why for every status but ``ok`` (and records warnings such as
:class:`~nsforce.StiffContactWarning`).
"""


def results_frame(
    sweep: Sweep,
    status: Sequence[str],
    message: Sequence[str],
    t_end: np.ndarray,
    metrics: np.ndarray,
) -> pd.DataFrame:
    """The result table of ``sweep`` from its columns (``metrics``: (K, M), all its metrics).

    The axis columns (vectors split into ``name[i]``), ``status``, the sweep's kept metrics
    (``stable`` as a nullable boolean), ``t_end_s`` and ``message``; indexed ``0..K-1`` (index
    name ``scenario``).
    """
    import pandas as pd

    columns: dict[str, Any] = dict(sweep.axis_table())
    columns["status"] = status
    for metric in sweep.metrics:
        values = metrics[:, sweep.metric_names.index(metric)]
        if metric == "stable":
            columns[metric] = pd.array(
                [None if np.isnan(v) else bool(v) for v in values], dtype="boolean"
            )
        else:
            columns[metric] = values
    columns["t_end_s"] = t_end
    columns["message"] = message
    return pd.DataFrame(columns, index=pd.RangeIndex(len(status), name="scenario"))


def save_results(frame: pd.DataFrame, directory: str | FilePath, name: str = "results") -> list:
    """Write ``name.csv`` and, when pyarrow is importable, ``name.parquet``; return the paths."""
    out = FilePath(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / f"{name}.csv"]
    frame.to_csv(written[0])
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return written
    written.append(out / f"{name}.parquet")
    frame.to_parquet(written[-1])
    return written


def status_counts(frame: pd.DataFrame) -> dict[str, int]:
    """Rows per status, in the order of :data:`STATUSES` (statuses with rows only)."""
    counts = frame["status"].value_counts()
    return {status: int(counts[status]) for status in STATUSES if status in counts}


__all__ = ["STATUSES", "results_frame", "save_results", "status_counts"]
