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
from nsforce.simulation import FINISHED_STATUSES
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
    "wall.y": "wall position $y_w$ (m)",
    "path.force[0]": "desired force $F_{d,x}$ (N)",
    "path.force[1]": "desired force $F_{d,y}$ (N)",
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


_FIELD_LABELS: dict[str, tuple[str, str]] = {  # field -> (words, unit) of a sweep axis
    "center[0]": ("x position", "m"),
    "center[1]": ("y position", "m"),
    "radius": ("radius", "m"),
    "stiffness": ("stiffness", "N/m"),
    "damping": ("damping", "N s/m"),
    "friction": ("friction coefficient", ""),
    "y": ("$y$", "m"),
    "x_start": ("start $x$", "m"),
    "x_end": ("end $x$", "m"),
    "speed": ("speed", "m/s"),
    "ramp_time": ("ramp time", "s"),
    "masses": ("mass", "kg"),
    "lengths": ("length", "m"),
    "com_distances": ("centre of mass distance", "m"),
    "inertias": ("inertia", "kg m$^2$"),
    "plant_dt": ("plant step", "s"),
}
_OWNERS: dict[str, str] = {
    "wall": "wall",
    "path": "path",
    "robot": "link",
    "controller_robot": "model link",
    "rates": "",
}


def _axis_label(name: str) -> str:
    """A human label with its unit for a sweep axis column (the column name if unknown)."""
    if name in _AXIS_LABELS:
        return _AXIS_LABELS[name]
    match = re.fullmatch(r"obstacles\[(\d+)\]\.(.+)", name)
    if match:
        index, field = int(match[1]), match[2]
        owner = "bar" if index == 0 else f"bar {index + 1}"
    else:
        match = re.fullmatch(r"(\w+)\.(\w+)(\[(\d+)\])?", name)
        if match is None or match[1] not in _OWNERS:
            return name
        owner, field = _OWNERS[match[1]], match[2]
        if match[4] is not None:
            if match[1] in ("robot", "controller_robot"):
                owner = f"{owner} {int(match[4]) + 1}"
            else:
                field = f"{field}[{match[4]}]"
    if field not in _FIELD_LABELS:
        return name
    words, unit = _FIELD_LABELS[field]
    text = f"{owner} {words}".strip()
    return f"{text} ({unit})" if unit else text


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
    force error (max solid, RMS dashed) against ``axis``, each only when the table has its metrics
    (a sweep that keeps neither gets no empty panel). The points are labelled with their ``axis``
    value, except where a label would overlap another. Rows that are not ``ok`` are left out.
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
    ok = frame[frame["status"].isin(FINISHED_STATUSES)]
    others = [c for c in _axis_columns(frame) if c != axis]
    panels = [
        (prefix, ylabel)
        for prefix, ylabel in (
            ("tangential_error", "path error (mm)"),
            ("force_error", "force error (N)"),
        )
        if _has_values(ok, _side_metrics(prefix))
    ]
    figure = _constrained_figure((5.6 + 3.6 * len(panels), 4.4))
    grid = figure.add_gridspec(1, 1 + len(panels), width_ratios=(1.6, *([1.0] * len(panels))))
    main = figure.add_subplot(grid[0, 0])
    sides = {
        prefix: (figure.add_subplot(grid[0, 1 + number]), prefix, ylabel)
        for number, (prefix, ylabel) in enumerate(panels)
    }
    labelled: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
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
            labelled = (x, y, keys)
        for ax, prefix, _ in sides.values():
            pairs = (("max", "-"), ("rms", "--"))
            for (suffix, style), metric in zip(pairs, _side_metrics(prefix), strict=True):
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
    if labelled is not None:
        _annotate(main, *labelled)
    return figure


def _side_metrics(prefix: str) -> tuple[str, str]:
    """The max and RMS metric columns of a side panel of the trade-off."""
    unit = "mm" if prefix.startswith("t") else "n"
    return f"{prefix}_max_{unit}", f"{prefix}_rms_{unit}"


def _has_values(frame: pd.DataFrame, columns: Sequence[str]) -> bool:
    """True when one of ``columns`` is in ``frame`` with a finite value."""
    return any(
        column in frame.columns and bool(np.isfinite(frame[column].to_numpy(dtype=float)).any())
        for column in columns
    )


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


def _annotate(ax: Axes, x: np.ndarray, y: np.ndarray, keys: np.ndarray, pad: float = 4.0) -> None:
    """Label the points with their keys, leaving out a label that would overlap a kept one.

    The figure is laid out first, so the labels are compared in display space (their boxes grown
    by ``pad`` pixels on each side); the first point is always labelled.
    """
    labels = [
        ax.annotate(_short(key), (xi, yi), textcoords="offset points", xytext=(5, 5), fontsize=7)
        for xi, yi, key in zip(x, y, keys, strict=True)
        if np.isfinite(xi) and np.isfinite(yi)
    ]
    figure = ax.figure
    figure.draw_without_rendering()
    renderer = figure.canvas.get_renderer()
    kept: list[Any] = []
    for label in labels:
        box = label.get_window_extent(renderer).padded(pad)
        if any(box.overlaps(other) for other in kept):
            label.remove()
        else:
            kept.append(box)


def plot_heatmap(
    frame: pd.DataFrame, x: str, y: str, metrics: Sequence[str] = HEATMAP_METRICS
) -> Figure:
    """Heat maps of ``metrics`` over two axes (one panel each); not-``ok`` cells are grey.

    Further axes (other grid axes, random samples) are reduced to the median over the ``ok`` runs
    of each cell; the title and the colorbars say over how many runs. The axes are labelled with
    their meaning and unit (``obstacles[0].center[0]`` is "bar x position (m)"). The cells are
    laid out by value order (tick labels give the values), so log and irregular grids show evenly.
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
    masked.loc[~masked["status"].isin(FINISHED_STATUSES), metrics] = np.nan
    cmap = colormaps["magma"].with_extremes(bad="0.8")
    per_cell = _cell_note(frame.groupby([y, x]).size().to_numpy())
    for number, metric in enumerate(metrics):
        ax = figure.add_subplot(rows, columns, number + 1)
        table = masked.pivot_table(
            index=y, columns=x, values=metric, aggfunc="median", dropna=False
        )
        table = table.reindex(index=ys, columns=xs)
        data = np.ma.masked_invalid(table.to_numpy(dtype=float))
        mesh = ax.pcolormesh(data, cmap=cmap, shading="flat")
        figure.colorbar(mesh, ax=ax, label=f"{_label(metric)}, {per_cell[0]}")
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
    figure.suptitle(
        f"{_axis_label(y)} x {_axis_label(x)}: {per_cell[1]}\n({_summary(frame)}; grey: no ok run)"
    )
    return figure


def _cell_note(sizes: np.ndarray) -> tuple[str, str]:
    """How a heat map's cells aggregate the runs: (colorbar note, title note)."""
    low, high = (int(sizes.min()), int(sizes.max())) if sizes.size else (1, 1)
    if high <= 1:
        return "one run per cell", "one run per cell"
    runs = f"{low}" if low == high else f"{low}-{high}"
    return f"median of {runs} runs", f"median over the {runs} runs of each cell (finished runs)"


def _ticks(set_ticks: Callable[..., Any], set_labels: Callable[..., Any], values: Any) -> None:
    step = max(1, math.ceil(len(values) / 10))
    positions = np.arange(0, len(values), step)
    set_ticks(positions + 0.5)
    set_labels([_short(values[i]) for i in positions], fontsize=7)


def plot_distributions(
    frame: pd.DataFrame,
    metrics: Sequence[str] = DISTRIBUTION_METRICS,
    by: str | None = None,
    *,
    grid: Sequence[str] | None = None,
) -> Figure:
    """The distribution of ``metrics`` over the ``ok`` runs (random-parameter sweeps).

    Without ``by``: one histogram per metric, with the median (solid) and the 5 % and 95 %
    quantiles (dotted). With ``by`` (a grid-axis column, at most 12 values): per metric, one box
    per value of ``by`` (median, quartiles, whiskers to the 5 % and 95 % quantiles) over the runs
    drawn as points, so tunings whose spreads lie far apart stay readable.

    Parameters
    ----------
    frame : pandas.DataFrame
        The table of :func:`nsforce.run_sweep`.
    metrics : sequence of str
        The metric columns, one panel each (those missing from ``frame`` are skipped).
    by : str, optional
        A grid-axis column to split the runs by.
    grid : sequence of str, optional
        The grid-axis (not random) columns of the sweep. Those other than ``by`` are held fixed at
        their middle grid point, so that each distribution is over the random parameters only; the
        title says at which values. Without ``grid``, every axis column but ``by`` is pooled, and
        the title names them.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.ticker import MaxNLocator

    metrics = [m for m in metrics if m in frame.columns]
    if not metrics:
        raise ValueError("plot_distributions: none of the metrics is in the table")
    grid_columns = [c for c in (grid or ()) if c in frame.columns and c != by]
    held = _middle_grid_point(frame, grid_columns)
    ok = frame[frame["status"].isin(FINISHED_STATUSES)]
    for column, value in held.items():
        ok = ok[ok[column] == value]
    pooled = [c for c in _axis_columns(frame) if c != by and c not in grid_columns]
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
    title = f"distribution over {_pooled_text(pooled)}"
    if by is not None:
        title += f", per {_axis_label(by)}"
    if held:
        fixed = ", ".join(f"{_axis_label(c)} = {_short(v)}" for c, v in held.items())
        title += f"; held fixed: {fixed}"
    figure.suptitle(f"{title}\n({len(ok)} finished runs shown of {_summary(frame)}; {note})")
    return figure


def _middle_grid_point(frame: pd.DataFrame, columns: Sequence[str]) -> dict[str, Any]:
    """The middle one of the sorted grid points over ``columns`` ({} without columns)."""
    if not columns:
        return {}
    points = frame[list(columns)].drop_duplicates().sort_values(list(columns))
    middle = points.iloc[len(points) // 2]
    return {column: middle[column] for column in columns}


def _pooled_text(columns: Sequence[str]) -> str:
    """What a distribution pools: the random parameters, named (vector entries merged)."""
    names = list(dict.fromkeys(re.sub(r"\[\d+\]$", "", column) for column in columns))
    if not names:
        return "the runs"
    shown = ", ".join(names[:3]) + (f" and {len(names) - 3} more" if len(names) > 3 else "")
    return f"the random parameters ({shown})"


def save_sweep_plots(
    frame: pd.DataFrame, sweep: Sweep, directory: str | FilePath
) -> list[FilePath]:
    """The plots that suit the sweep's axes; returns the paths written.

    ``tradeoff_kn.png`` when ``gains.kn`` is an axis; ``heatmap_<x>_<y>.png`` over the first two
    scalar grid axes when there are two or more; ``distributions.png`` when an axis is random:
    over the random parameters only, split by the first scalar grid axis with at most 12 values
    and with the other grid axes held fixed at their middle grid point (never pooled).
    """
    out = FilePath(directory)
    out.mkdir(parents=True, exist_ok=True)
    written: list[FilePath] = []
    if not frame["status"].isin(FINISHED_STATUSES).any():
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
        by = next((name for name in grid if frame[name].nunique() <= 12), None)
        fixed = [c for axis in sweep.axes if not axis.is_random for c in axis.columns()]
        figure = plot_distributions(frame, by=by, grid=fixed)
        written.append(save_figure(figure, out / "distributions.png"))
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
