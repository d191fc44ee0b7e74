"""Figures of a parameter sweep's result table: the trade-off, heat maps, distributions.

Each takes the DataFrame of :func:`nsforce.run_sweep`; :func:`save_sweep_plots` writes the ones that
suit the sweep's axes.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce.plotting._figure import new_figure, save_figure
from nsforce.sweeps.results import status_counts

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from nsforce.sweeps.spec import Sweep

_LABELS: dict[str, str] = {
    "obstacle_force_mean_contact_n": "sustained bar force (N)",
    "obstacle_force_peak_n": "peak bar force (N)",
    "null_space_error_rms": "null-space error RMS (rad/s)",
    "tangential_error_max_mm": "path error max (mm)",
    "tangential_error_rms_mm": "path error RMS (mm)",
    "force_error_max_n": "force error max (N)",
    "force_error_rms_n": "force error RMS (N)",
    "contact_time_s": "bar contact time (s)",
    "wall_contact_lost_s": "wall contact lost (s)",
    "min_manipulability": "min manipulability (m$^2$)",
}
_AXIS_LABELS: dict[str, str] = {
    "gains.kn": "$k_n$ (1/s)",
    "wall.stiffness": "$k_w$ (N/m)",
    "rates.control_rate": "control rate (Hz)",
}
DISTRIBUTION_METRICS: tuple[str, ...] = (
    "obstacle_force_mean_contact_n",
    "null_space_error_rms",
    "tangential_error_max_mm",
    "force_error_max_n",
    "obstacle_force_peak_n",
    "tangential_error_rms_mm",
)
HEATMAP_METRICS: tuple[str, ...] = (
    "obstacle_force_mean_contact_n",
    "null_space_error_rms",
    "tangential_error_max_mm",
    "force_error_max_n",
)


def _constrained_figure(figsize: tuple[float, float]) -> Figure:
    return new_figure(figsize, layout="constrained")


def _label(metric: str) -> str:
    return _LABELS.get(metric, metric)


def _axis_label(name: str) -> str:
    return _AXIS_LABELS.get(name, name)


def _log_scale(values: np.ndarray) -> bool:
    values = values[np.isfinite(values)]
    return values.size > 1 and bool(np.all(values > 0.0)) and values.max() / values.min() >= 20.0


def _summary(frame: pd.DataFrame) -> str:
    counts = status_counts(frame)
    return ", ".join(f"{count} {status}" for status, count in counts.items())


def plot_tradeoff(frame: pd.DataFrame, axis: str = "gains.kn") -> Figure:
    """The null-space damping trade-off: sustained bar force against null-space tracking error.

    Main panel: ``obstacle_force_mean_contact_n`` against ``null_space_error_rms``, one point per
    value of ``axis`` (coloured by it, joined in its order); side panels: the path error and the
    force error (max solid, RMS dashed) against ``axis``. Rows that are not ``ok`` are left out.
    Other axes are shown as separate curves (up to 6 combinations of at most 2 columns), else as
    the median over them with 5-95 % bars (always for random vector axes). Needs the columns
    ``axis``, ``obstacle_force_mean_contact_n`` and ``null_space_error_rms``.
    """
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import LogNorm, Normalize

    for column in (axis, "obstacle_force_mean_contact_n", "null_space_error_rms"):
        if column not in frame.columns:
            raise ValueError(f"plot_tradeoff needs the column {column!r}")
    ok = frame[frame["status"] == "ok"]
    others = [c for c in _axis_columns(frame) if c != axis]
    figure = _constrained_figure((12.8, 4.4))
    grid = figure.add_gridspec(1, 3, width_ratios=(1.6, 1.0, 1.0))
    main = figure.add_subplot(grid[0, 0])
    sides = {
        "path": (figure.add_subplot(grid[0, 1]), "tangential_error", "path error (mm)"),
        "force": (figure.add_subplot(grid[0, 2]), "force_error", "force error (N)"),
    }
    log = _log_scale(frame[axis].to_numpy(dtype=float))
    values = ok[axis].to_numpy(dtype=float)
    values = values[np.isfinite(values)]
    low, high = (values.min(), values.max()) if values.size else (1.0, 10.0)
    if high <= low:
        high = low * 1.01 + 1e-12 if low > 0 else low + 1.0
    norm = LogNorm(low, high) if log and low > 0 else Normalize(low, high)
    cmap = colormaps["viridis"]
    groups = _curve_groups(ok, axis, others)
    colors = colormaps["tab10"].colors
    for number, (label, curve, q05, q95) in enumerate(groups):
        x = curve["null_space_error_rms"].to_numpy()
        y = curve["obstacle_force_mean_contact_n"].to_numpy()
        keys = curve[axis].to_numpy(dtype=float)
        line = colors[number % len(colors)] if len(groups) > 1 else "0.55"
        main.plot(x, y, color=line, linewidth=1.2, zorder=1, label=label or None)
        main.scatter(x, y, c=keys, cmap=cmap, norm=norm, s=36, zorder=2, edgecolors="k")
        if q05 is not None and q95 is not None:
            main.errorbar(
                x,
                y,
                xerr=_bars(x, q05["null_space_error_rms"], q95["null_space_error_rms"]),
                yerr=_bars(
                    y, q05["obstacle_force_mean_contact_n"], q95["obstacle_force_mean_contact_n"]
                ),
                fmt="none",
                ecolor="0.75",
                zorder=0,
            )
        if number == 0:
            _annotate(main, x, y, keys)
        for ax, prefix, _ in sides.values():
            for suffix, style in (("max", "-"), ("rms", "--")):
                metric = f"{prefix}_{suffix}_{'mm' if prefix.startswith('t') else 'n'}"
                if metric not in curve.columns:
                    continue
                ax.plot(
                    keys,
                    curve[metric].to_numpy(),
                    linestyle=style,
                    marker="o",
                    markersize=3,
                    color=colors[number % len(colors)] if len(groups) > 1 else None,
                    label=("max" if suffix == "max" else "RMS") if number == 0 else None,
                )
                if q05 is not None and q95 is not None and suffix == "max":
                    ax.fill_between(keys, q05[metric], q95[metric], alpha=0.2, linewidth=0)
    main.margins(x=0.08, y=0.06)
    figure.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=main, label=_axis_label(axis))
    main.set_xlabel(_label("null_space_error_rms") + " (worse tracking ->)")
    main.set_ylabel(_label("obstacle_force_mean_contact_n"))
    main.set_title("bar force vs null-space tracking")
    if any(label for label, *_ in groups):
        main.legend(fontsize="x-small")
    for ax, _, ylabel in sides.values():
        ax.set_xlabel(_axis_label(axis))
        ax.set_ylabel(ylabel)
        ax.set_title(ylabel.split(" (")[0])
        if log:
            ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
        if ax.lines:
            ax.legend(fontsize="small")
    main.grid(True, alpha=0.3)
    figure.suptitle(f"{_axis_label(axis)} trade-off ({_summary(frame)})")
    return figure


def _bars(center: np.ndarray, low: Any, high: Any) -> np.ndarray:
    """Asymmetric error bars from quantiles (never negative)."""
    low, high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
    return np.vstack([np.maximum(center - low, 0.0), np.maximum(high - center, 0.0)])


def _axis_columns(frame: pd.DataFrame) -> list[str]:
    end = list(frame.columns).index("status")
    return list(frame.columns[:end])


_Curve = tuple[str, "pd.DataFrame", "pd.DataFrame | None", "pd.DataFrame | None"]


def _curve_groups(ok: pd.DataFrame, axis: str, others: Sequence[str]) -> list[_Curve]:
    """``(label, curve, q05, q95)`` per curve, each sorted by ``axis``."""
    if not others:
        return [("", ok.sort_values(axis), None, None)]
    combos = ok.groupby(list(others), sort=True)
    if (
        len(others) <= 2
        and combos.ngroups <= 6
        and all(len(group) == ok[axis].nunique() for _, group in combos)
    ):
        out: list[_Curve] = []
        for key, group in combos:
            keys = key if isinstance(key, tuple) else (key,)
            label = ", ".join(f"{c} = {_short(v)}" for c, v in zip(others, keys, strict=True))
            out.append((label, group.sort_values(axis), None, None))
        return out
    numeric = [c for c in ok.select_dtypes("number").columns if c != axis]
    grouped = ok[numeric].groupby(ok[axis], sort=True)
    median, q05, q95 = (
        table.reset_index()
        for table in (grouped.median(), grouped.quantile(0.05), grouped.quantile(0.95))
    )
    return [("median over the other axes, bars 5-95 %", median, q05, q95)]


def _short(value: Any) -> str:
    return f"{value:.3g}" if isinstance(value, (float, np.floating)) else str(value)


def _annotate(ax: Axes, x: np.ndarray, y: np.ndarray, keys: np.ndarray) -> None:
    step = max(1, len(keys) // 6)
    for i in range(0, len(keys), step):
        ax.annotate(
            _short(keys[i]), (x[i], y[i]), textcoords="offset points", xytext=(5, 5), fontsize=7
        )


def plot_heatmap(
    frame: pd.DataFrame, x: str, y: str, metrics: Sequence[str] = HEATMAP_METRICS
) -> Figure:
    """Heat maps of ``metrics`` over two axes (one panel each); not-``ok`` cells are grey.

    Further axes are reduced to their median per cell. The cells are laid out by value order (tick
    labels give the values), so log and irregular grids show evenly.
    """
    from matplotlib import colormaps

    metrics = [m for m in metrics if m in frame.columns]
    if not metrics:
        raise ValueError("plot_heatmap: none of the metrics is in the table")
    for column in (x, y):
        if column not in frame.columns:
            raise ValueError(f"plot_heatmap needs the column {column!r}")
    xs = np.sort(frame[x].unique())
    ys = np.sort(frame[y].unique())
    columns = 2 if len(metrics) > 1 else 1
    rows = math.ceil(len(metrics) / columns)
    figure = _constrained_figure((5.2 * columns, 4.0 * rows))
    masked = frame.copy()
    masked.loc[masked["status"] != "ok", metrics] = np.nan
    cmap = colormaps["magma"].with_extremes(bad="0.8")
    for number, metric in enumerate(metrics):
        ax = figure.add_subplot(rows, columns, number + 1)
        table = masked.pivot_table(
            index=y, columns=x, values=metric, aggfunc="median", dropna=False
        )
        table = table.reindex(index=ys, columns=xs)
        data = np.ma.masked_invalid(table.to_numpy(dtype=float))
        mesh = ax.pcolormesh(data, cmap=cmap, shading="flat")
        figure.colorbar(mesh, ax=ax, label=_label(metric))
        if data.size <= 144:
            for (i, j), value in np.ndenumerate(data.filled(np.nan)):
                if np.isfinite(value):
                    ax.text(
                        j + 0.5,
                        i + 0.5,
                        f"{value:.3g}",
                        ha="center",
                        va="center",
                        fontsize=6,
                        color="k" if mesh.norm(value) > 0.6 else "w",
                    )
        _ticks(ax.set_xticks, ax.set_xticklabels, xs)
        _ticks(ax.set_yticks, ax.set_yticklabels, ys)
        ax.set_xlabel(_axis_label(x))
        ax.set_ylabel(_axis_label(y))
        ax.set_title(_label(metric))
    figure.suptitle(f"{_axis_label(y)} x {_axis_label(x)} ({_summary(frame)}; grey: no ok run)")
    return figure


def _ticks(set_ticks: Callable[..., Any], set_labels: Callable[..., Any], values: Any) -> None:
    step = max(1, math.ceil(len(values) / 10))
    positions = np.arange(0, len(values), step)
    set_ticks(positions + 0.5)
    set_labels([_short(values[i]) for i in positions], fontsize=7)


def plot_distributions(
    frame: pd.DataFrame, metrics: Sequence[str] = DISTRIBUTION_METRICS, by: str | None = None
) -> Figure:
    """The distribution of ``metrics`` over the ``ok`` runs (random-parameter sweeps).

    Without ``by``: one histogram per metric, with the median (solid) and the 5 % and 95 %
    quantiles (dotted). With ``by`` (a grid-axis column, at most 12 values): per metric, one box
    per value of ``by`` (median, quartiles, whiskers to the 5 % and 95 % quantiles) over the runs
    drawn as points, so tunings whose spreads lie far apart stay readable.
    """
    from matplotlib.ticker import MaxNLocator

    metrics = [m for m in metrics if m in frame.columns]
    if not metrics:
        raise ValueError("plot_distributions: none of the metrics is in the table")
    ok = frame[frame["status"] == "ok"]
    keys = None
    if by is not None:
        keys = np.sort(ok[by].unique())
        if len(keys) > 12:
            raise ValueError(f"plot_distributions: {by!r} has {len(keys)} values (at most 12)")
    columns = 3 if len(metrics) > 4 else 2 if len(metrics) > 1 else 1
    rows = math.ceil(len(metrics) / columns)
    figure = _constrained_figure((4.2 * columns, 3.3 * rows))
    rng = np.random.default_rng(0)  # jitter of the points only
    for number, metric in enumerate(metrics):
        ax = figure.add_subplot(rows, columns, number + 1)
        ax.grid(True, alpha=0.3)
        if keys is None:
            values = ok[metric].to_numpy(dtype=float)
            values = values[np.isfinite(values)]
            if values.size:
                bins = np.histogram_bin_edges(values, bins="auto")
                if not 12 <= len(bins) - 1 <= 40:
                    bins = np.linspace(bins[0], bins[-1], min(41, max(13, len(bins))))
                ax.hist(values, bins=bins, alpha=0.7)
                ax.axvline(float(np.median(values)), color="k", linewidth=1.0)
                for q in np.quantile(values, (0.05, 0.95)):
                    ax.axvline(float(q), color="k", linestyle=":", linewidth=1.0)
            ax.set_xlabel(_label(metric))
            ax.set_ylabel("runs")
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            continue
        data = []
        for key in keys:
            values = ok.loc[ok[by] == key, metric].to_numpy(dtype=float)
            data.append(values[np.isfinite(values)])
        positions = np.arange(len(keys))
        for position, values in zip(positions, data, strict=True):
            jitter = rng.uniform(-0.18, 0.18, values.size)
            ax.plot(position + jitter, values, ".", color="tab:blue", alpha=0.35, markersize=3)
        ax.boxplot(
            data,
            positions=positions,
            widths=0.5,
            whis=(5, 95),
            showfliers=False,
            medianprops={"color": "k"},
        )
        ax.set_xticks(positions, [_short(key) for key in keys])
        ax.set_xlabel(_axis_label(by))
        ax.set_ylabel(_label(metric))
    note = (
        "median solid, 5 % / 95 % dotted"
        if keys is None
        else "boxes: quartiles, whiskers 5-95 %, points: runs"
    )
    figure.suptitle(f"distribution over the random parameters ({_summary(frame)}; {note})")
    return figure


def save_sweep_plots(frame: pd.DataFrame, sweep: Sweep, directory: str | FilePath) -> list:
    """The plots that suit the sweep's axes; returns the paths written.

    ``tradeoff_kn.png`` when ``gains.kn`` is an axis; ``heatmap_<x>_<y>.png`` over the first two
    scalar grid axes when there are two or more; ``distributions.png`` when an axis is random
    (grouped by the grid axis when there is exactly one with at most 12 values).
    """
    out = FilePath(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    if not (frame["status"] == "ok").any():
        return written
    grid = [a.name for a in sweep.axes if not a.is_random and a.columns() == [a.name]]
    grid = [name for name in grid if _is_numeric_column(frame, name)]
    names = {axis.name for axis in sweep.axes}
    if "gains.kn" in names and {"obstacle_force_mean_contact_n", "null_space_error_rms"} <= set(
        frame.columns
    ):
        written.append(save_figure(plot_tradeoff(frame, "gains.kn"), out / "tradeoff_kn.png"))
    if len(grid) >= 2 and any(m in frame.columns for m in HEATMAP_METRICS):
        x, y = grid[0], grid[1]
        name = f"heatmap_{_file_part(x)}_{_file_part(y)}.png"
        written.append(save_figure(plot_heatmap(frame, x, y), out / name))
    if any(axis.is_random for axis in sweep.axes) and any(
        m in frame.columns for m in DISTRIBUTION_METRICS
    ):
        by = grid[0] if len(grid) == 1 and frame[grid[0]].nunique() <= 12 else None
        written.append(save_figure(plot_distributions(frame, by=by), out / "distributions.png"))
    return written


def _is_numeric_column(frame: pd.DataFrame, column: str) -> bool:
    import pandas as pd

    return bool(pd.api.types.is_numeric_dtype(frame[column]))


def _file_part(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")


__all__ = [
    "DISTRIBUTION_METRICS",
    "HEATMAP_METRICS",
    "plot_distributions",
    "plot_heatmap",
    "plot_tradeoff",
    "save_sweep_plots",
]
