"""The scene of Fig. 5 and of the animation: the wall, the bars and the robot's base."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from nsforce._validation import FloatArray

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.patches import Circle

    from nsforce.scenarios import Scenario

CONTACT_COLOR = "tab:orange"
"""Colour of a bar in contact (the animation) and of the contact intervals (Figs. 2-3)."""
_WALL_THICKNESS = 0.06  # m of wall band drawn above the surface


def scene_limits(points: FloatArray, scenario: Scenario) -> tuple[tuple[float, float], ...]:
    """Axis limits (m) holding the drawn points, the bars and a band of the wall."""
    xs = [points[:, 0]]
    ys = [points[:, 1]]
    for bar in scenario.obstacles:
        xs.append(np.array([bar.center[0] - bar.radius, bar.center[0] + bar.radius]))
        ys.append(np.array([bar.center[1] - bar.radius, bar.center[1] + bar.radius]))
    x = np.concatenate(xs)
    y = np.concatenate(ys)
    margin = 0.05 * max(float(np.ptp(x)), float(np.ptp(y)), 0.1)
    top = float(y.max()) + margin
    if scenario.wall is not None:
        top = max(top, scenario.wall.y + _WALL_THICKNESS)
    return (float(x.min()) - margin, float(x.max()) + margin), (float(y.min()) - margin, top)


def draw_scene(ax: Axes, scenario: Scenario, top: float) -> list[Circle]:
    """Draw the wall (a hatched band ``y > y_w``), each bar (a circle) and the robot's base.

    Returns the bars' circles.
    """
    from matplotlib.patches import Circle

    circles = []

    if scenario.wall is not None:
        y_w = scenario.wall.y
        ax.axhspan(
            y_w,
            max(top, y_w) + 1.0,
            facecolor="0.88",
            edgecolor="0.45",
            hatch="///",
            linewidth=0.0,
            zorder=0,
            label="wall",
        )
        ax.axhline(y_w, color="0.25", linewidth=1.5, zorder=1)
    for index, bar in enumerate(scenario.obstacles):
        circle = ax.add_patch(
            Circle(
                tuple(bar.center),
                bar.radius,
                facecolor="tab:red",
                edgecolor="black",
                linewidth=0.8,
                alpha=0.85,
                zorder=3,
                label="obstacle bar" if index == 0 else None,
            )
        )
        circles.append(circle)
    ax.plot([0.0], [0.0], marker="s", color="black", markersize=7, linestyle="none", zorder=4)
    return circles
