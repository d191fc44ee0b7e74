"""Figures of the paper (Figs. 2-5), comparisons of variants, sweep figures, and an animation.

Every function draws with matplotlib's object-oriented API: figures are created as
:class:`matplotlib.figure.Figure` with an Agg canvas, so no pyplot state is touched and no display
is needed. matplotlib is imported inside the functions, so ``import nsforce`` stays fast.

- :mod:`nsforce.plotting.paper`: Figs. 2-5 of one run and :func:`plot_comparison` of several;
- :mod:`nsforce.plotting.animation`: :func:`animate`, a GIF of the moving arm;
- :mod:`nsforce.plotting.sweep`: the trade-off, heat maps and distributions of a sweep's table.

The single-plot functions take an optional ``ax`` and return the axes they drew on (a new figure
when ``ax`` is ``None``; reach it through ``ax.figure``). Times are in s, the tangential error in
mm, forces in N and positions in m.
"""

from nsforce.plotting._figure import DPI, save_figure
from nsforce.plotting.animation import animate, frame_indices
from nsforce.plotting.paper import (
    NO_OBSTACLE_TEXT,
    PAPER_FIGURES,
    TITLES,
    desired_normal_force,
    normal_force,
    obstacle_force_magnitude,
    plot_comparison,
    plot_obstacle_force,
    plot_poses,
    plot_tcp_force,
    plot_tracking_error,
    pose_indices,
    save_paper_figures,
    tracking_error_mm,
)
from nsforce.plotting.sweep import (
    DISTRIBUTION_METRICS,
    HEATMAP_METRICS,
    plot_distributions,
    plot_heatmap,
    plot_tradeoff,
    save_sweep_plots,
)

__all__ = [
    "DISTRIBUTION_METRICS",
    "DPI",
    "HEATMAP_METRICS",
    "NO_OBSTACLE_TEXT",
    "PAPER_FIGURES",
    "TITLES",
    "animate",
    "desired_normal_force",
    "frame_indices",
    "normal_force",
    "obstacle_force_magnitude",
    "plot_comparison",
    "plot_distributions",
    "plot_heatmap",
    "plot_obstacle_force",
    "plot_poses",
    "plot_tcp_force",
    "plot_tracking_error",
    "plot_tradeoff",
    "pose_indices",
    "save_figure",
    "save_paper_figures",
    "save_sweep_plots",
    "tracking_error_mm",
]
