"""Parameter sweeps: many closed-loop runs on a C++ thread pool or on a Dask cluster.

A :class:`Sweep` is a base scenario plus axes (:mod:`nsforce.sweeps.spec`); :func:`run_sweep` runs
every point (:mod:`nsforce.sweeps.backends`) and returns a pandas DataFrame with one row per
scenario: the axis values, a ``status`` and the metrics (:mod:`nsforce.sweeps.results`). The
engine is :func:`nsforce.simulate_batch` (:mod:`nsforce.batch`). The sweep plots are in
:mod:`nsforce.plotting` (``plot_tradeoff``, ``plot_heatmap``, ``plot_distributions``,
``save_sweep_plots``). With ``checkpoint=DIR`` the finished rows are kept in ``DIR`` as the sweep
runs, and ``resume=True`` runs only the missing ones (:mod:`nsforce.sweeps.checkpoint`); Ctrl-C
raises :class:`SweepInterrupted`, which holds the rows finished so far.

pandas (and dask.distributed for ``backend="dask"``) are optional dependencies: ``pip install
'nsforce[sweep]'``.
"""

from nsforce.batch import default_threads, simulate_batch, simulate_batch_metrics
from nsforce.sweeps.backends import BACKENDS, run_chunk, run_sweep
from nsforce.sweeps.checkpoint import SweepInterrupted, read_checkpoint
from nsforce.sweeps.results import STATUSES, save_results, status_counts
from nsforce.sweeps.spec import COMBINE_MODES, DISTRIBUTIONS, SCALES, Sweep, SweepAxis, load_sweep

__all__ = [
    "BACKENDS",
    "COMBINE_MODES",
    "DISTRIBUTIONS",
    "SCALES",
    "STATUSES",
    "Sweep",
    "SweepAxis",
    "SweepInterrupted",
    "default_threads",
    "load_sweep",
    "read_checkpoint",
    "run_chunk",
    "run_sweep",
    "save_results",
    "simulate_batch",
    "simulate_batch_metrics",
    "status_counts",
]
