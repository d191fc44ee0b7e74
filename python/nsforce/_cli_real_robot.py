"""The ``nsforce`` commands of the real robot: ``run real-robot`` and ``compare real-robot``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path as FilePath
from typing import Any

from nsforce._cli_support import (
    DEFAULT_REAL_ROBOT_COMPARE_OUT,
    DEFAULT_REAL_ROBOT_OUT,
    PROG,
    report_status,
    write_comparison_tables,
    write_metrics_json,
)
from nsforce._tables import metrics_table

ABLATION_COLUMNS: tuple[str, ...] = (
    "effect",
    "factor",
    "status",
    "tangential_error_max_mm",
    "tangential_error_rms_mm",
    "force_error_max_n",
    "force_error_rms_n",
    "obstacle_force_peak_n",
    "obstacle_force_mean_contact_n",
    "contact_time_s",
)
"""The columns of the ablation's table (``metrics.csv``, ``metrics.md``)."""


def run_real_robot(args: argparse.Namespace) -> int:
    """``nsforce run real-robot``: Figs. 6-8 over the ideal run, the log, metrics, scenario."""
    import nsforce as nf
    from nsforce.plotting.real_robot import save_real_robot_figures

    out = FilePath(args.out if args.out is not None else DEFAULT_REAL_ROBOT_OUT)
    out.mkdir(parents=True, exist_ok=True)
    scenario = nf.paper_scenario(real_robot=True)
    result = nf.simulate(scenario)
    ideal = nf.simulate(nf.paper_scenario())
    written = save_real_robot_figures(result, ideal, out)
    metrics = result.metrics()
    result.save(out / "log.npz")
    write_metrics_json(metrics, out / "metrics.json")
    scenario.to_toml(out / "scenario.toml")
    written += [out / "log.npz", out / "metrics.json", out / "scenario.toml"]
    print(f"nsforce run real-robot: status {result.status}, {len(result.t)} samples")
    print(metrics_table(metrics))
    print(f"wrote {len(written)} files to {out}")
    return report_status(result.status, metrics, result.t)


def compare_real_robot(args: argparse.Namespace) -> int:
    """``nsforce compare real-robot``: the ablation (each effect alone and all, 0.5x-2x)."""
    from nsforce import plotting
    from nsforce.plotting.real_robot import plot_ablation
    from nsforce.scenarios.real_robot_ablation import (
        ablation_rows,
        dominant_effect,
        run_ablation,
    )

    out = FilePath(args.out if args.out is not None else DEFAULT_REAL_ROBOT_COMPARE_OUT)
    out.mkdir(parents=True, exist_ok=True)
    ideal, results = run_ablation(progress=_progress)
    rows = ablation_rows(ideal, results)
    table, written = write_comparison_tables(rows, ABLATION_COLUMNS, out)
    figure = plot_ablation(rows[1:], ideal=rows[0])
    written.append(plotting.save_figure(figure, out / "ablation.png"))
    print(table)
    for metric in ("tangential_error_max_mm", "force_error_max_n"):
        print(f"largest {metric} of one effect alone: {dominant_effect(rows, metric)}")
    not_ok = [f"{e} x{f:g} ({r.status})" for (e, f), r in results.items() if r.status != "ok"]
    if not_ok:
        print(f"{PROG}: warning: not ok: {', '.join(not_ok)}", file=sys.stderr)
    print(f"wrote {len(written)} files to {out}: {', '.join(path.name for path in written)}")
    return 0


def _progress(items: Any) -> Any:
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        return items
    return tqdm(items, desc="ablation", unit="run", file=sys.stderr, disable=None)


__all__ = ["ABLATION_COLUMNS", "compare_real_robot", "run_real_robot"]
