"""The paper's figures (Figs. 2-5) of one run, and comparisons of several runs.

The single-plot functions take an optional ``ax`` and return the axes they drew on (a new figure
when ``ax`` is ``None``; reach it through ``ax.figure``). Times are in s, the tangential error in
mm, forces in N and positions in m.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce._validation import FloatArray
from nsforce.plotting._figure import new_axes, new_figure, save_figure
from nsforce.plotting._scene import CONTACT_COLOR, draw_scene, scene_limits

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from nsforce.scenarios import Scenario
    from nsforce.simulation import SimulationResult

PAPER_FIGURES: tuple[str, ...] = (
    "fig2_tcp_error.png",
    "fig3_tcp_force.png",
    "fig4_obstacle_force.png",
    "fig5_poses.png",
)
"""File names written by :func:`save_paper_figures`, in the order of the paper's Figs. 2-5."""

TITLES: dict[str, str] = {
    "tracking_error": "Fig. 2 — TCP tangential tracking error",
    "tcp_force": "Fig. 3 — TCP normal force",
    "obstacle_force": "Fig. 4 — Obstacle contact force",
    "poses": "Fig. 5 — Poses of the robot",
}
"""Titles of the paper's figures, by plot."""

NO_OBSTACLE_TEXT = "no obstacle in this scenario"
"""What Fig. 4 says when the scenario has no bar."""

_TIME_LABEL = "time $t$ (s)"
_TCP_PATH_COLOR = "magenta"
_ERROR_LABEL = r"tangential error $e_x = x_d - x$ (mm)"
_FORCE_LABEL = r"normal force $F_{E,y}$ (N)"
_OBSTACLE_LABEL = r"obstacle force $|f_{obs}|$ (N)"


# ---- data: what each figure plots (also used by the tests) ----
def tracking_error_mm(result: SimulationResult) -> FloatArray:
    """Tangential tracking error ``e_x = x_d - x`` (mm), shape (K,)."""
    return 1000.0 * (np.asarray(result.x_desired)[:, 0] - np.asarray(result.x)[:, 0])


def normal_force(result: SimulationResult) -> FloatArray:
    """Normal TCP force ``F_E,y`` (N), shape (K,)."""
    return np.asarray(result.force)[:, 1].astype(float)


def obstacle_force_magnitude(result: SimulationResult) -> FloatArray:
    """Magnitude of the summed obstacle force ``|f_obs|`` (N), shape (K,)."""
    return np.linalg.norm(np.asarray(result.obstacle_force), axis=1)


def desired_normal_force(result: SimulationResult) -> float | None:
    """The desired normal force ``F_d,y`` (N) recorded in the result's scenario, if any."""
    try:
        return float(result.scenario["path"]["force"][1])
    except (KeyError, IndexError, TypeError, ValueError):
        return None


def pose_indices(t: FloatArray, interval: float = 0.1) -> np.ndarray:
    """Indices of the samples nearest to ``t[0], t[0] + interval, ...`` up to ``t[-1]``.

    Parameters
    ----------
    t : ndarray (K,)
        Sample times (s), increasing.
    interval : float
        Time between drawn poses (s), > 0.

    Returns
    -------
    ndarray of int
        Unique, increasing sample indices.
    """
    if not interval > 0.0:
        raise ValueError(f"interval must be > 0 s, got {interval!r}")
    t = np.asarray(t, dtype=float)
    if t.size == 0:
        return np.zeros(0, dtype=int)
    count = int(np.floor((t[-1] - t[0]) / interval + 1e-9)) + 1
    targets = t[0] + interval * np.arange(count)
    after = np.clip(np.searchsorted(t, targets), 0, t.size - 1)
    before = np.clip(after - 1, 0, t.size - 1)
    nearest = np.where(np.abs(t[before] - targets) <= np.abs(t[after] - targets), before, after)
    return np.unique(nearest)


# ---- helpers ----
def _contact_intervals(result: SimulationResult) -> list[tuple[float, float]]:
    """Time intervals (s) in which a bar touches the arm."""
    t = np.asarray(result.t, dtype=float)
    touching = obstacle_force_magnitude(result) > 0.0
    if t.size == 0 or not touching.any():
        return []
    padded = np.concatenate([[0], touching.astype(np.int8), [0]])
    changes = np.flatnonzero(np.diff(padded))
    starts, stops = changes[::2], changes[1::2] - 1
    return [(float(t[a]), float(t[b])) for a, b in zip(starts, stops, strict=True)]


def _shade_contact(ax: Axes, result: SimulationResult) -> None:
    for index, (start, stop) in enumerate(_contact_intervals(result)):
        ax.axvspan(
            start,
            stop,
            color=CONTACT_COLOR,
            alpha=0.12,
            linewidth=0,
            label="bar contact" if index == 0 else None,
        )


def _finish(ax: Axes, title: str | None, ylabel: str) -> None:
    ax.set_xlabel(_TIME_LABEL)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(True, alpha=0.4)


# ---- Figs. 2-4: time series ----
def plot_tracking_error(
    result: SimulationResult,
    ax: Axes | None = None,
    *,
    shade_contact: bool = True,
    **line_kwargs: Any,
) -> Axes:
    """Fig. 2: TCP tangential tracking error ``e_x = x_d - x`` (mm) over time (s).

    Parameters
    ----------
    result : SimulationResult
        A run (``t``, ``x``, ``x_desired``).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    shade_contact : bool
        Shade the intervals in which the bar touches the arm.
    **line_kwargs
        Passed to :meth:`~matplotlib.axes.Axes.plot` (``label``, ``color``, ...).

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    line_kwargs.setdefault("label", "$e_x$")
    line_kwargs.setdefault("linewidth", 1.2)
    ax.plot(result.t, tracking_error_mm(result), **line_kwargs)
    if shade_contact:
        _shade_contact(ax, result)
    _finish(ax, TITLES["tracking_error"], _ERROR_LABEL)
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_tcp_force(
    result: SimulationResult,
    ax: Axes | None = None,
    *,
    desired_force: float | None = None,
    shade_contact: bool = True,
    **line_kwargs: Any,
) -> Axes:
    """Fig. 3: normal TCP force ``F_E,y`` (N) over time (s), with the desired ``F_d`` dashed.

    Parameters
    ----------
    result : SimulationResult
        A run (``t``, ``force``).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    desired_force : float, optional
        ``F_d,y`` (N); by default the one recorded in ``result.scenario`` (no line if none).
    shade_contact : bool
        Shade the intervals in which the bar touches the arm.
    **line_kwargs
        Passed to :meth:`~matplotlib.axes.Axes.plot`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    line_kwargs.setdefault("label", "$F_{E,y}$")
    line_kwargs.setdefault("linewidth", 1.2)
    ax.plot(result.t, normal_force(result), **line_kwargs)
    desired = desired_normal_force(result) if desired_force is None else float(desired_force)
    if desired is not None:
        ax.axhline(desired, color="black", linestyle="--", linewidth=1.0, label="$F_d$")
    if shade_contact:
        _shade_contact(ax, result)
    _finish(ax, TITLES["tcp_force"], _FORCE_LABEL)
    ax.legend(loc="best", fontsize="small")
    return ax


def plot_obstacle_force(
    result: SimulationResult,
    ax: Axes | None = None,
    **line_kwargs: Any,
) -> Axes:
    """Fig. 4: magnitude of the obstacle contact force ``|f_obs|`` (N) over time (s).

    The force is the bars' force on the arm summed over the links (the controller never sees it).
    When the result's scenario has no bar, the axes say :data:`NO_OBSTACLE_TEXT` instead (a text
    with ``gid == "no_obstacle"``, no line and no legend).

    Parameters
    ----------
    result : SimulationResult
        A run (``t``, ``obstacle_force``).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    **line_kwargs
        Passed to :meth:`~matplotlib.axes.Axes.plot`.

    Returns
    -------
    matplotlib.axes.Axes
    """
    ax = new_axes(ax)
    if not _has_obstacles(result):
        # Nothing to draw: say so on the axes rather than show a flat line at 0.
        ax.text(
            0.5,
            0.5,
            NO_OBSTACLE_TEXT,
            transform=ax.transAxes,
            ha="center",
            va="center",
            color="0.3",
            gid="no_obstacle",
        )
        t = np.asarray(result.t, dtype=float)
        if t.size > 1:
            ax.set_xlim(float(t[0]), float(t[-1]))
        ax.set_ylim(0.0, 1.0)
        ax.set_yticks([])
        _finish(ax, TITLES["obstacle_force"], _OBSTACLE_LABEL)
        return ax
    line_kwargs.setdefault("label", "$|f_{obs}|$")
    line_kwargs.setdefault("linewidth", 1.2)
    line_kwargs.setdefault("color", "tab:red")
    ax.plot(result.t, obstacle_force_magnitude(result), **line_kwargs)
    _finish(ax, TITLES["obstacle_force"], _OBSTACLE_LABEL)
    ax.set_ylim(bottom=0.0)
    ax.legend(loc="best", fontsize="small")
    return ax


def _has_obstacles(result: SimulationResult) -> bool:
    """False when the result's scenario is known and has no bar (an unknown one may have)."""
    return not result.scenario or bool(result.scenario.get("obstacles"))


# ---- Fig. 5: poses ----
def plot_poses(
    result: SimulationResult,
    scenario: Scenario,
    ax: Axes | None = None,
    interval: float = 0.1,
    *,
    cmap: str = "viridis",
) -> Axes:
    """Fig. 5: the arm drawn every ``interval`` s, coloured by time, with the wall and the bars.

    Links are lines and joints dots (the base is a black square); a colorbar gives the time. The
    wall is the hatched band ``y > y_w``; each bar is a circle. The TCP's path is a dashed magenta
    line (``gid == "tcp_path"``) drawn above the wall's surface and the poses. The aspect ratio is
    equal; the legend lists what is drawn (the wall, the bar, the TCP path).

    Parameters
    ----------
    result : SimulationResult
        A run (``t``, ``q``, ``x``).
    scenario : Scenario
        The scenario that produced it (robot, wall, obstacles).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    interval : float
        Time between drawn poses (s).
    cmap : str
        Colormap of the time.

    Returns
    -------
    matplotlib.axes.Axes
        The axes; each pose is a line with ``gid == "pose"``.
    """
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize

    ax = new_axes(ax, figsize=(6.4, 5.4))
    t = np.asarray(result.t, dtype=float)
    indices = pose_indices(t, interval)
    robot = scenario.robot
    poses = [np.asarray(robot.joint_positions(result.q[i])) for i in indices]
    points = np.vstack([*poses, np.asarray(result.x), np.zeros((1, 2))])
    (x_lo, x_hi), (y_lo, y_hi) = scene_limits(points, scenario)
    draw_scene(ax, scenario, y_hi)
    colormap = colormaps[cmap]
    norm = Normalize(vmin=float(t[0]) if t.size else 0.0, vmax=float(t[-1]) if t.size else 1.0)
    for i, pose in zip(indices, poses, strict=True):
        ax.plot(
            pose[:, 0],
            pose[:, 1],
            color=colormap(norm(t[i])),
            linewidth=1.4,
            marker="o",
            markersize=3.0,
            alpha=0.9,
            zorder=2,
            gid="pose",
        )
    # Above the wall's surface line and the poses (the TCP runs along the wall): a visible line.
    ax.plot(
        result.x[:, 0],
        result.x[:, 1],
        color=_TCP_PATH_COLOR,
        linestyle="--",
        linewidth=1.6,
        label="TCP path",
        zorder=5,
        gid="tcp_path",
    )
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("$x$ (m)")
    ax.set_ylabel("$y$ (m)")
    ax.set_title(f"{TITLES['poses']} (every {interval:g} s)")
    ax.grid(True, alpha=0.4)
    ax.figure.colorbar(
        ScalarMappable(norm=norm, cmap=colormap), ax=ax, label=_TIME_LABEL, shrink=0.85
    )
    ax.legend(loc="lower right", fontsize="small")
    return ax


# ---- comparisons ----
def plot_comparison(
    results: Mapping[str, SimulationResult],
    *,
    title: str | None = None,
    styles: Mapping[str, Mapping[str, Any]] | None = None,
    desired_force: float | None = None,
) -> Figure:
    """Overlay several runs: tracking error, TCP force and obstacle force in 3 stacked axes.

    Parameters
    ----------
    results : mapping of str to SimulationResult
        The runs, by legend label (in drawing order).
    title : str, optional
        Title of the figure.
    styles : mapping of str to dict, optional
        Extra line keywords per label (``linestyle``, ``color``, ...).
    desired_force : float, optional
        ``F_d,y`` (N) drawn dashed on the force axes; by default that of the first run.

    Returns
    -------
    matplotlib.figure.Figure
        The figure; its axes are ``figure.axes[0:3]`` (error, force, obstacle force) and its
        one legend (``figure.legends[0]``) lists the runs and ``F_d``.
    """
    if not results:
        raise ValueError("plot_comparison needs at least one result")
    styles = styles or {}
    # Constrained layout: the tight layout's successor, it can place the legend outside the axes.
    figure = new_figure((7.0, 8.6), layout="constrained")
    error_ax, force_ax, obstacle_ax = figure.subplots(3, 1, sharex=True)
    for label, result in results.items():
        style = {"linewidth": 1.1, **styles.get(label, {}), "label": label}
        error_ax.plot(result.t, tracking_error_mm(result), **style)
        force_ax.plot(result.t, normal_force(result), **style)
        obstacle_ax.plot(result.t, obstacle_force_magnitude(result), **style)
    first = next(iter(results.values()))
    desired = desired_normal_force(first) if desired_force is None else float(desired_force)
    if desired is not None:
        force_ax.axhline(desired, color="black", linestyle="--", linewidth=1.0, label="$F_d$")
    for ax, name, ylabel in (
        (error_ax, "tracking_error", _ERROR_LABEL),
        (force_ax, "tcp_force", _FORCE_LABEL),
        (obstacle_ax, "obstacle_force", _OBSTACLE_LABEL),
    ):
        _finish(ax, TITLES[name].split(" — ", 1)[-1], ylabel)
        ax.label_outer()
    obstacle_ax.set_ylim(bottom=0.0)
    handles, labels = error_ax.get_legend_handles_labels()
    force_handles, force_labels = force_ax.get_legend_handles_labels()
    handles += force_handles[len(handles) :]
    labels += force_labels[len(labels) :]
    figure.legend(
        handles,
        labels,
        loc="outside lower center",
        ncols=2 if len(labels) > 3 else len(labels),
        fontsize="small",
    )
    if title:
        figure.suptitle(title)
    return figure


# ---- files ----
def save_paper_figures(
    result: SimulationResult,
    scenario: Scenario,
    out_dir: str | FilePath,
) -> list[FilePath]:
    """Write Figs. 2-5 as PNG files (:data:`nsforce.plotting.DPI`) into ``out_dir`` (created).

    Returns
    -------
    list of pathlib.Path
        ``fig2_tcp_error.png``, ``fig3_tcp_force.png``, ``fig4_obstacle_force.png`` and
        ``fig5_poses.png`` in ``out_dir``.
    """
    out = FilePath(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    axes = (
        plot_tracking_error(result),
        plot_tcp_force(result),
        plot_obstacle_force(result),
        plot_poses(result, scenario),
    )
    paths = []
    for ax, name in zip(axes, PAPER_FIGURES, strict=True):
        paths.append(save_figure(ax.figure, out / name))
    return paths


__all__ = [
    "NO_OBSTACLE_TEXT",
    "PAPER_FIGURES",
    "TITLES",
    "desired_normal_force",
    "normal_force",
    "obstacle_force_magnitude",
    "plot_comparison",
    "plot_obstacle_force",
    "plot_poses",
    "plot_tcp_force",
    "plot_tracking_error",
    "pose_indices",
    "save_paper_figures",
    "tracking_error_mm",
]
