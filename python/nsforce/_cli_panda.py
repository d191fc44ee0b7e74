"""The ``nsforce`` commands of the Panda experiment: ``run panda`` and ``compare panda``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path as FilePath

from nsforce._cli_support import (
    DEFAULT_PANDA_COMPARE_OUT,
    DEFAULT_PANDA_OUT,
    PROG,
    CliError,
    progress,
    report_comparison,
    report_status,
    write_comparison_tables,
    write_metrics_json,
)
from nsforce._tables import metrics_table
from nsforce.scenarios.spatial import SpatialScenario


def run_panda(args: argparse.Namespace) -> int:
    """``nsforce run panda``: the Panda experiment (its task and plant from the options)."""
    from nsforce.scenarios.panda import panda_scenario

    try:
        scenario = panda_scenario(task=args.task or "pose", plant=args.plant)
    except (TypeError, ValueError) as error:
        raise CliError(f"panda: {error}") from error
    out = FilePath(args.out if args.out is not None else DEFAULT_PANDA_OUT)
    return run_spatial(scenario, "panda", out, animation=not args.no_animation)


def run_spatial(scenario: SpatialScenario, label: str, out: FilePath, *, animation: bool) -> int:
    """Simulate a spatial scenario and write its figures, log, metrics (and scenario file)."""
    from nsforce.mujoco_plant import simulate_on_its_plant
    from nsforce.plotting.spatial import animate_spatial, save_spatial_figures

    out.mkdir(parents=True, exist_ok=True)
    result = simulate_on_its_plant(scenario)
    metrics = result.metrics()
    written = save_spatial_figures(result, scenario, out)
    result.save(out / "log.npz")
    write_metrics_json(metrics, out / "metrics.json")
    written += [out / "log.npz", out / "metrics.json"]
    if scenario.has_file_form:
        scenario.to_toml(out / "scenario.toml")
        written.append(out / "scenario.toml")
    if animation:
        written.append(animate_spatial(result, scenario, out / "animation.gif"))
    print(
        f"nsforce run {label} ({scenario.task} task, {scenario.plant} plant): status "
        f"{result.status}, {len(result.t)} samples"
    )
    print(metrics_table(metrics))
    print(f"wrote {len(written)} files to {out}")
    return report_status(result.status, metrics, result.t)


def compare_panda(args: argparse.Namespace) -> int:
    """``nsforce compare panda``: the variants, on MuJoCo too when it is installed."""
    import importlib.util

    from nsforce import plotting
    from nsforce.plotting.spatial import plot_spatial_comparison
    from nsforce.scenarios.spatial_variants import (
        MUJOCO_VARIANTS,
        PANDA_COMPARISON_FIGURES,
        PANDA_VARIANTS,
        run_panda_variants,
    )
    from nsforce.spatial_simulation import SPATIAL_METRIC_NAMES

    out = FilePath(args.out if args.out is not None else DEFAULT_PANDA_COMPARE_OUT)
    out.mkdir(parents=True, exist_ok=True)
    variants = PANDA_VARIANTS
    if importlib.util.find_spec("mujoco") is not None:
        variants = (*PANDA_VARIANTS, *MUJOCO_VARIANTS)
    else:
        print(
            f"{PROG}: warning: MuJoCo is not installed: the variants on its plant are left out "
            "(pip install 'nsforce[mujoco]')",
            file=sys.stderr,
        )
    results = run_panda_variants(variants, progress=lambda items: progress(items, sys.stderr))
    rows = [{"variant": name, **result.metrics()} for name, result in results.items()]
    table, written = write_comparison_tables(rows, ("variant", *SPATIAL_METRIC_NAMES), out)
    labels = {variant.name: variant.label for variant in variants}
    dashed = {v.label: {"linestyle": "--", "linewidth": 1.6} for v in MUJOCO_VARIANTS}
    for file_name, (title, names) in PANDA_COMPARISON_FIGURES.items():
        if not all(name in results for name in names):
            continue
        runs = {labels[name]: results[name] for name in names}
        figure = plot_spatial_comparison(runs, title=title, styles=dashed)
        written.append(plotting.save_figure(figure, out / file_name))
    return report_comparison(table, results, written, out)


__all__ = ["compare_panda", "run_panda", "run_spatial"]
