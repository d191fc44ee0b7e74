"""Figures of a spatial run (the Panda experiment): TCP errors, forces, 3-D poses, animation.

Times are in s, position errors in mm, orientation errors in mrad, forces in N, positions in m.
The single-plot functions take an optional ``ax`` (the poses a 3-D one) and return the axes they
drew on.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce._validation import FloatArray
from nsforce.plotting._figure import new_axes, new_figure, save_figure
from nsforce.plotting._scene import CONTACT_COLOR

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from nsforce.scenarios.spatial import SpatialScenario
    from nsforce.spatial_simulation import SpatialSimulationResult

SPATIAL_FIGURES: tuple[str, ...] = (
    "tcp_error.png",
    "tcp_force.png",
    "obstacle_force.png",
    "poses.png",
)
"""File names written by :func:`save_spatial_figures`."""

NO_POLE_TEXT = "no pole in this scenario"
POSE_INTERVAL = 0.2
"""Time between the snapshots of :func:`plot_spatial_poses` (s)."""
_TIME_LABEL = "time $t$ (s)"


# ---- data (also used by the tests) ----
def path_error_mm(result: SpatialSimulationResult) -> FloatArray:
    """The TCP's position error in the table's plane (mm), (K,): the metric's path error."""
    error = np.asarray(result.x_desired) - np.asarray(result.x)
    table = result.scenario.get("table")
    if table:
        normal = np.asarray(table["normal"], dtype=float)
        normal = normal / np.linalg.norm(normal)
        error = error - np.outer(error @ normal, normal)
    return 1000.0 * np.linalg.norm(error, axis=1)


def orientation_error_mrad(result: SpatialSimulationResult) -> FloatArray:
    """``|log(R_d R^T)|`` (mrad), (K,)."""
    return 1000.0 * np.linalg.norm(np.asarray(result.orientation_error), axis=1)


def pole_force_magnitude(result: SpatialSimulationResult) -> FloatArray:
    """``|f_pole|`` summed over the poles (N), (K,)."""
    return np.linalg.norm(np.asarray(result.obstacle_force), axis=1)


def _desired_force(result: SpatialSimulationResult) -> float:
    table = result.scenario.get("table")
    if not table:
        return 0.0
    normal = np.asarray(table["normal"], dtype=float)
    force = np.asarray(result.scenario["path"]["force"], dtype=float)[:3]
    return float(-force @ (normal / np.linalg.norm(normal)))


def _has_poles(result: SpatialSimulationResult) -> bool:
    return bool(result.scenario.get("poles"))


def _shade_contact(ax: Axes, result: SpatialSimulationResult) -> None:
    touching = pole_force_magnitude(result) > 0.0
    if not touching.any():
        return
    t = np.asarray(result.t)
    edges = np.flatnonzero(np.diff(np.concatenate([[0], touching.astype(int), [0]])))
    for start, stop in zip(edges[::2], edges[1::2], strict=True):
        ax.axvspan(t[start], t[stop - 1], color=CONTACT_COLOR, alpha=0.15, linewidth=0)


def plot_spatial_tcp_error(result: SpatialSimulationResult, figure: Figure | None = None) -> Figure:
    """Two panels over time: the path error (mm) and the orientation error (mrad).

    The pole's contact intervals are shaded. Returns the figure.
    """
    figure = new_figure((6.4, 5.0)) if figure is None else figure
    top, bottom = figure.subplots(2, 1, sharex=True)
    t = np.asarray(result.t)
    top.plot(t, path_error_mm(result), color="tab:blue", linewidth=1.2)
    top.set_ylabel("path error (mm)")
    top.set_title("TCP tracking error: position in the table plane, orientation")
    bottom.plot(t, orientation_error_mrad(result), color="tab:purple", linewidth=1.2)
    bottom.set_ylabel("orientation error (mrad)")
    bottom.set_xlabel(_TIME_LABEL)
    if result.scenario.get("task") == "position":
        bottom.text(
            0.5, 0.5, "orientation free (position task)", transform=bottom.transAxes, ha="center"
        )
    for ax in (top, bottom):
        _shade_contact(ax, result)
        ax.grid(True, alpha=0.4)
    return figure


def plot_spatial_tcp_force(result: SpatialSimulationResult, ax: Axes | None = None) -> Axes:
    """The TCP's force along the table's normal (N) with the desired force."""
    ax = new_axes(ax)
    t = np.asarray(result.t)
    ax.plot(t, result.normal_force, color="tab:blue", linewidth=1.2, label="measured $F_n$")
    desired = _desired_force(result)
    ax.axhline(
        desired, color="black", linestyle="--", linewidth=1.0, label=f"$F_d$ = {desired:g} N"
    )
    _shade_contact(ax, result)
    ax.set_xlabel(_TIME_LABEL)
    ax.set_ylabel("TCP force on the table (N)")
    ax.set_title("TCP normal force (wrist sensor)")
    ax.grid(True, alpha=0.4)
    ax.legend(loc="lower right")
    return ax


def plot_spatial_obstacle_force(result: SpatialSimulationResult, ax: Axes | None = None) -> Axes:
    """The poles' force magnitude on the arm (N) over time."""
    ax = new_axes(ax)
    t = np.asarray(result.t)
    ax.set_xlabel(_TIME_LABEL)
    ax.set_ylabel(r"pole force $|f_{pole}|$ (N)")
    ax.set_title("Pole contact force")
    ax.grid(True, alpha=0.4)
    if not _has_poles(result):
        ax.text(0.5, 0.5, NO_POLE_TEXT, transform=ax.transAxes, ha="center", va="center")
        ax.set_xlim(float(t[0]), float(t[-1]))
        return ax
    ax.plot(t, pole_force_magnitude(result), color=CONTACT_COLOR, linewidth=1.2)
    return ax


def _table_corners(scenario: SpatialScenario, points: FloatArray) -> FloatArray | None:
    table = scenario.table
    if table is None:
        return None
    normal = table.unit_normal
    helper = np.array([1.0, 0.0, 0.0]) if abs(normal[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(normal, helper)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    offsets = points - table.point
    a = offsets @ u
    b = offsets @ v
    pad = 0.05
    lo_a, hi_a, lo_b, hi_b = a.min() - pad, a.max() + pad, b.min() - pad, b.max() + pad
    base = np.asarray(table.point)
    return np.array(
        [
            base + lo_a * u + lo_b * v,
            base + hi_a * u + lo_b * v,
            base + hi_a * u + hi_b * v,
            base + lo_a * u + hi_b * v,
        ]
    )


def _draw_scene_3d(ax: Any, scenario: SpatialScenario, points: FloatArray) -> None:
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    corners = _table_corners(scenario, points)
    if corners is not None:
        ax.add_collection3d(
            Poly3DCollection([corners], facecolor="tan", alpha=0.35, edgecolor="0.5")
        )
    z_lo, z_hi = float(points[:, 2].min()) - 0.05, float(points[:, 2].max()) + 0.05
    for pole in scenario.poles:
        axis = np.asarray(pole.axis) / np.linalg.norm(pole.axis)
        helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        u = np.cross(axis, helper)
        u /= np.linalg.norm(u)
        v = np.cross(axis, u)
        # The segment of the axis across the drawn heights (a vertical pole: z_lo to z_hi).
        s_lo = (z_lo - pole.point[2]) / axis[2] if abs(axis[2]) > 1e-9 else -0.5
        s_hi = (z_hi - pole.point[2]) / axis[2] if abs(axis[2]) > 1e-9 else 0.5
        angles = np.linspace(0.0, 2.0 * np.pi, 24)
        heights = np.array([s_lo, s_hi])
        ring = pole.radius * (np.outer(np.cos(angles), u) + np.outer(np.sin(angles), v))
        surface = pole.point + ring[None, :, :] + heights[:, None, None] * axis
        ax.plot_surface(
            surface[..., 0],
            surface[..., 1],
            surface[..., 2],
            color="tab:red",
            alpha=0.5,
            linewidth=0,
        )


def _set_equal_3d(ax: Any, points: FloatArray) -> None:
    center = (points.max(axis=0) + points.min(axis=0)) / 2.0
    half = float((points.max(axis=0) - points.min(axis=0)).max()) / 2.0 + 0.05
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)
    ax.set_zlim(max(center[2] - half, points[:, 2].min() - 0.1), center[2] + half)
    ax.set_box_aspect((1.0, 1.0, 1.0))
    ax.set_xlabel("$x$ (m)")
    ax.set_ylabel("$y$ (m)")
    ax.set_zlabel("$z$ (m)")


def plot_spatial_poses(
    result: SpatialSimulationResult,
    scenario: SpatialScenario,
    interval: float = POSE_INTERVAL,
    figure: Figure | None = None,
) -> Any:
    """3-D snapshots of the arm every ``interval`` s, coloured by time, with table and poles.

    The arm is drawn through its joint origins to the TCP (its collision capsules' axes); the
    TCP's path is a grey line. Returns the 3-D axes.
    """
    from matplotlib import cm
    from matplotlib.colors import Normalize

    figure = new_figure((6.4, 5.6)) if figure is None else figure
    ax = figure.add_subplot(projection="3d")
    t = np.asarray(result.t)
    indices = np.unique(np.searchsorted(t, np.arange(t[0], t[-1] + 1e-9, interval)))
    indices = indices[indices < t.size]
    poses = np.stack([scenario.robot.joint_origins(result.q[i]) for i in indices])
    points = np.vstack([poses.reshape(-1, 3), np.asarray(result.x)])
    _draw_scene_3d(ax, scenario, points)
    norm = Normalize(float(t[0]), float(t[-1]))
    colors = cm.viridis(norm(t[indices]))
    for pose, color in zip(poses, colors, strict=True):
        ax.plot(
            pose[:, 0],
            pose[:, 1],
            pose[:, 2],
            color=color,
            linewidth=1.6,
            marker="o",
            markersize=2.5,
        )
    x = np.asarray(result.x)
    ax.plot(x[:, 0], x[:, 1], x[:, 2], color="0.3", linewidth=1.0)
    mappable = cm.ScalarMappable(norm=norm, cmap="viridis")
    figure.colorbar(mappable, ax=ax, shrink=0.6, label=_TIME_LABEL)
    ax.set_title(f"Poses every {interval:g} s (capsule axes), table and pole")
    _set_equal_3d(ax, points)
    ax.view_init(elev=25.0, azim=-60.0)
    return ax


def animate_spatial(
    result: SpatialSimulationResult,
    scenario: SpatialScenario,
    path: str | FilePath,
    fps: int = 15,
    *,
    dpi: int = 80,
) -> FilePath:
    """A GIF of the moving arm in 3-D, in real time; the pole turns orange while touched.

    ``fps`` frames per simulated second (first and last samples included). Each frame is drawn
    in full (3-D axes do not blit), so the default is a modest 15 fps at 80 dpi.
    """
    from PIL import Image

    from nsforce.plotting.animation import frame_indices

    t = np.asarray(result.t)
    if t.size == 0:
        raise ValueError("cannot animate an empty result")
    frames = frame_indices(t, fps)
    poses = np.stack([scenario.robot.joint_origins(result.q[i]) for i in frames])
    points = np.vstack([poses.reshape(-1, 3), np.asarray(result.x)])
    touching = pole_force_magnitude(result) > 0.0
    figure = new_figure((5.0, 5.0))
    figure.set_dpi(dpi)
    ax = figure.add_subplot(projection="3d")
    _draw_scene_3d(ax, scenario, points)
    _set_equal_3d(ax, points)
    ax.view_init(elev=25.0, azim=-60.0)
    (arm,) = ax.plot([], [], [], color="tab:blue", linewidth=2.5, marker="o", markersize=4.0)
    (trace,) = ax.plot([], [], [], color="0.4", linewidth=0.8)
    label = ax.text2D(0.02, 0.95, "", transform=ax.transAxes)
    x = np.asarray(result.x)
    images = []
    canvas = figure.canvas
    for frame, index in enumerate(frames):
        arm.set_data_3d(poses[frame][:, 0], poses[frame][:, 1], poses[frame][:, 2])
        arm.set_color(CONTACT_COLOR if touching[index] else "tab:blue")
        trace.set_data_3d(x[: index + 1, 0], x[: index + 1, 1], x[: index + 1, 2])
        label.set_text(f"t = {t[index]:.2f} s" + ("  pole contact" if touching[index] else ""))
        canvas.draw()
        image = Image.frombuffer(
            "RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1
        )
        images.append(
            image.convert("RGB").quantize(
                256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE
            )
        )
    out = FilePath(path)
    images[0].save(out, save_all=True, append_images=images[1:], duration=round(1000 / fps), loop=0)
    return out


def plot_spatial_comparison(
    results: Mapping[str, SpatialSimulationResult],
    title: str | None = None,
    styles: Mapping[str, Mapping[str, Any]] | None = None,
) -> Figure:
    """Path error, orientation error, normal force and pole force of several runs, by name.

    ``styles`` maps a run's name to extra line keywords (e.g. ``{"linestyle": "--"}``).
    """
    figure = new_figure((7.5, 8.0))
    axes = figure.subplots(4, 1, sharex=True)
    for name, result in results.items():
        t = np.asarray(result.t)
        style = {"linewidth": 1.0, **dict((styles or {}).get(name, {}))}
        axes[0].plot(t, path_error_mm(result), label=name, **style)
        axes[1].plot(t, orientation_error_mrad(result), **style)
        axes[2].plot(t, result.normal_force, **style)
        axes[3].plot(t, pole_force_magnitude(result), **style)
    labels = ("path error (mm)", "orientation error (mrad)", "normal force (N)", "pole force (N)")
    for ax, ylabel in zip(axes, labels, strict=True):
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.4)
    axes[-1].set_xlabel(_TIME_LABEL)
    axes[0].legend(fontsize="small", ncol=2)
    if title:
        axes[0].set_title(title)
    return figure


def save_spatial_figures(
    result: SpatialSimulationResult, scenario: SpatialScenario, out: str | FilePath
) -> list[FilePath]:
    """Write :data:`SPATIAL_FIGURES` into ``out``; returns their paths."""
    out = FilePath(out)
    written = [save_figure(plot_spatial_tcp_error(result), out / SPATIAL_FIGURES[0])]
    written.append(save_figure(plot_spatial_tcp_force(result).figure, out / SPATIAL_FIGURES[1]))
    written.append(
        save_figure(plot_spatial_obstacle_force(result).figure, out / SPATIAL_FIGURES[2])
    )
    written.append(
        save_figure(plot_spatial_poses(result, scenario).figure, out / SPATIAL_FIGURES[3])
    )
    return written


__all__ = [
    "NO_POLE_TEXT",
    "SPATIAL_FIGURES",
    "animate_spatial",
    "orientation_error_mrad",
    "path_error_mm",
    "plot_spatial_comparison",
    "plot_spatial_obstacle_force",
    "plot_spatial_poses",
    "plot_spatial_tcp_error",
    "plot_spatial_tcp_force",
    "pole_force_magnitude",
    "save_spatial_figures",
]
