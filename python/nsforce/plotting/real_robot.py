"""The real robot's figures (the paper's Figs. 6-8) and its ablation's (``docs/real_robot.md``).

Each of Figs. 6-8 draws the real-robot run over the ideal run of Figs. 2-4 (grey, dashed), so that
the degradation shows; Fig. 7 adds the force the controller used (the filtered sensor reading)
and Fig. 8 the bar sensor's filtered reading.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce.plotting._figure import new_figure, save_figure
from nsforce.plotting.paper import (
    obstacle_force_magnitude,
    plot_obstacle_force,
    plot_tcp_force,
    plot_tracking_error,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from nsforce.simulation import SimulationResult

REAL_ROBOT_FIGURES: tuple[str, ...] = (
    "fig6_tcp_error.png",
    "fig7_tcp_force.png",
    "fig8_obstacle_force.png",
)
"""The file names of Figs. 6-8, in order."""

REAL_ROBOT_TITLES: dict[str, str] = {
    "tracking_error": "Fig. 6 — TCP tracking error, real robot",
    "tcp_force": "Fig. 7 — TCP force, real robot",
    "obstacle_force": "Fig. 8 — Obstacle force, real robot",
}
"""Titles of Figs. 6-8, by plot."""

_IDEAL_STYLE: dict[str, Any] = {"color": "0.55", "linestyle": "--", "linewidth": 1.0}
_REAL_LABEL = "real robot"
_IDEAL_LABEL = "ideal (Figs. 2-4)"


def _titled(ax: Axes, name: str) -> Axes:
    """The figure's title and one legend entry a label (both runs draw ``F_d``)."""
    ax.set_title(REAL_ROBOT_TITLES[name])
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles, strict=True))
    ax.legend(list(unique.values()), list(unique), loc="best", fontsize="small")
    return ax


def plot_real_tracking_error(real: SimulationResult, ideal: SimulationResult) -> Axes:
    """Fig. 6: the real robot's tangential error (mm) over the ideal run's."""
    ax = plot_tracking_error(ideal, shade_contact=False, label=_IDEAL_LABEL, **_IDEAL_STYLE)
    plot_tracking_error(real, ax, label=_REAL_LABEL, color="tab:blue")
    return _titled(ax, "tracking_error")


def plot_real_tcp_force(real: SimulationResult, ideal: SimulationResult) -> Axes:
    """Fig. 7: the real robot's normal force (N), its filtered reading, the ideal run's."""
    ax = plot_tcp_force(ideal, shade_contact=False, label=_IDEAL_LABEL, **_IDEAL_STYLE)
    plot_tcp_force(real, ax, label=f"{_REAL_LABEL}, true", color="tab:blue")
    if real.measured_force is not None:
        ax.plot(
            real.t,
            real.measured_force[:, 1],
            color="tab:orange",
            linewidth=0.7,
            alpha=0.8,
            label="filtered sensor reading",
        )
    return _titled(ax, "tcp_force")


def plot_real_obstacle_force(real: SimulationResult, ideal: SimulationResult) -> Axes:
    """Fig. 8: the bar's force on the real robot (N), its sensor's reading, the ideal run's."""
    ax = plot_obstacle_force(ideal, label=_IDEAL_LABEL, **_IDEAL_STYLE)
    if not ax.lines:  # no bar: the axes say so
        ax.set_title(REAL_ROBOT_TITLES["obstacle_force"])
        return ax
    plot_obstacle_force(real, ax, label=f"{_REAL_LABEL}, true", color="tab:red")
    if real.measured_obstacle_force is not None:
        ax.plot(
            real.t,
            np.linalg.norm(real.measured_obstacle_force, axis=1),
            color="tab:purple",
            linewidth=0.7,
            alpha=0.8,
            label="bar sensor, filtered",
        )
    ax.set_ylim(bottom=0.0, top=1.1 * float(np.max(obstacle_force_magnitude(real))) + 1.0)
    return _titled(ax, "obstacle_force")


def save_real_robot_figures(
    real: SimulationResult, ideal: SimulationResult, out_dir: str | FilePath
) -> list[FilePath]:
    """Write Figs. 6-8 (:data:`REAL_ROBOT_FIGURES`) into ``out_dir`` (created)."""
    out = FilePath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    axes = (
        plot_real_tracking_error(real, ideal),
        plot_real_tcp_force(real, ideal),
        plot_real_obstacle_force(real, ideal),
    )
    return [
        save_figure(ax.figure, out / name)
        for ax, name in zip(axes, REAL_ROBOT_FIGURES, strict=True)
    ]


def plot_ablation(
    rows: Sequence[Mapping[str, Any]],
    *,
    ideal: Mapping[str, Any],
    factors: Sequence[float] | None = None,
) -> Figure:
    """The ablation: path, force and bar-force metrics of each effect at each factor (bars).

    Parameters
    ----------
    rows : sequence of mapping
        One per run: ``effect``, ``factor`` and the metrics (``tangential_error_max_mm``,
        ``force_error_max_n``, ``obstacle_force_peak_n``).
    ideal : mapping
        The ideal run's metrics, drawn as a dashed line on each axes.
    factors : sequence of float, optional
        The factors, one bar each per effect, in this order; default: the rows', as they come.
    """
    effects = list(dict.fromkeys(str(row["effect"]) for row in rows))
    if factors is None:
        factors = list(dict.fromkeys(float(row["factor"]) for row in rows))
    figure = new_figure((8.0, 8.6), layout="constrained")
    axes = figure.subplots(3, 1, sharex=True)
    metrics = (
        ("tangential_error_max_mm", "path error max (mm)"),
        ("force_error_max_n", "force error max (N)"),
        ("obstacle_force_peak_n", "bar force peak (N)"),
    )
    width = 0.8 / len(factors)
    positions = np.arange(len(effects))
    for ax, (key, label) in zip(axes, metrics, strict=True):
        for index, factor in enumerate(factors):
            values = [
                next(
                    (float(r[key]) for r in rows if r["effect"] == e and r["factor"] == factor),
                    np.nan,
                )
                for e in effects
            ]
            ax.bar(
                positions + (index - (len(factors) - 1) / 2) * width,
                values,
                width,
                label=f"{factor:g} x default",
            )
        ax.axhline(float(ideal[key]), color="black", linestyle="--", linewidth=1.0, label="ideal")
        ax.set_ylabel(label)
        ax.grid(True, axis="y", alpha=0.4)
    axes[-1].set_xticks(positions, effects, rotation=25, ha="right")
    axes[0].legend(loc="upper left", fontsize="small", ncols=len(factors) + 1)
    figure.suptitle("Which effect degrades the real robot, and how much")
    return figure


__all__ = [
    "REAL_ROBOT_FIGURES",
    "REAL_ROBOT_TITLES",
    "plot_ablation",
    "plot_real_obstacle_force",
    "plot_real_tcp_force",
    "plot_real_tracking_error",
    "save_real_robot_figures",
]
