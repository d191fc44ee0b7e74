"""Figure creation and saving shared by every plot: stand-alone Agg figures, no pyplot state."""

from __future__ import annotations

from pathlib import Path as FilePath
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

DPI = 150
"""Resolution of the saved figures (dots per inch)."""


def new_figure(figsize: tuple[float, float], layout: str = "tight") -> Figure:
    """A stand-alone figure with an Agg canvas and a layout engine (no pyplot state)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    figure = Figure(figsize=figsize, dpi=DPI, layout=layout)
    FigureCanvasAgg(figure)
    return figure


def new_axes(ax: Axes | None, figsize: tuple[float, float] = (6.4, 3.6)) -> Axes:
    """``ax``, or the axes of a new figure when it is ``None``."""
    return new_figure(figsize).add_subplot() if ax is None else ax


def save_figure(figure: Figure, path: str | FilePath) -> FilePath:
    """Save ``figure`` at :data:`DPI` and return the path."""
    path = FilePath(path)
    figure.savefig(path, dpi=DPI)
    return path
