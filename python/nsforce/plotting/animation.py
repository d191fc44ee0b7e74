"""An animation of the arm (a GIF in real time) with the wall, the bars and a time label."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce._validation import FloatArray
from nsforce.plotting._figure import new_figure
from nsforce.plotting._scene import CONTACT_COLOR, draw_scene, scene_limits
from nsforce.plotting.paper import obstacle_force_magnitude, pose_indices

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from nsforce.scenarios import Scenario
    from nsforce.simulation import SimulationResult


def frame_indices(t: Sequence[float] | FloatArray, fps: float) -> np.ndarray:
    """Sample indices for an animation at ``fps`` frames per second of simulated time.

    Always includes the first and the last sample.
    """
    if not fps > 0.0:
        raise ValueError(f"fps must be > 0, got {fps!r}")
    t = np.asarray(t, dtype=float)
    if t.size == 0:
        return np.zeros(0, dtype=int)
    indices = pose_indices(t, 1.0 / fps)
    if indices[-1] != t.size - 1:
        indices = np.append(indices, t.size - 1)
    return indices


def _gif_writer(fps: float) -> Any:
    """A :class:`~matplotlib.animation.PillowWriter` that grabs the canvas as it is.

    matplotlib's writer re-renders the whole figure for every frame (``savefig``), which costs
    ~0.1 s a frame, mostly tick labels. This one takes the canvas's pixels after the caller
    has blitted the moving artists onto a cached background, and quantises each frame itself.
    """
    from matplotlib.animation import PillowWriter
    from PIL import Image

    class _CanvasPillowWriter(PillowWriter):
        def setup(self, fig: Figure, outfile: str | FilePath, dpi: float | None = None) -> None:
            super().setup(fig, outfile, dpi=dpi)
            self._images: list[Any] = []

        def grab_frame(self, **savefig_kwargs: Any) -> None:
            canvas = self.fig.canvas
            image = Image.frombuffer(
                "RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1
            )
            # Fast octree quantisation without dithering: clean line art, ~5x faster than the
            # default median cut.
            self._images.append(
                image.convert("RGB").quantize(
                    256, method=Image.Quantize.FASTOCTREE, dither=Image.Dither.NONE
                )
            )

        def finish(self) -> None:
            self._images[0].save(
                self.outfile,
                save_all=True,
                append_images=self._images[1:],
                duration=round(1000 / self.fps),
                loop=0,
            )

    return _CanvasPillowWriter(fps=fps)


def animate(
    result: SimulationResult,
    scenario: Scenario,
    path: str | FilePath,
    fps: int = 30,
    *,
    dpi: int = 100,
) -> FilePath:
    """Write a GIF of the moving arm, in real time, with the wall, the bars and a time label.

    The log is subsampled to ``fps`` frames per simulated second (the first and last samples
    always included). The TCP's path so far is a grey line; a bar turns orange while it touches
    the arm. Frames are blitted onto a cached background and written by a
    :class:`~matplotlib.animation.PillowWriter`.

    Parameters
    ----------
    result : SimulationResult
        A run (``t``, ``q``, ``x``, ``obstacle_force``).
    scenario : Scenario
        The scenario that produced it.
    path : str or pathlib.Path
        Output file (``.gif``).
    fps : int
        Frames per second (of simulated time: the GIF plays in real time).
    dpi : int
        Resolution of the frames (a 6 x 5 inch figure).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    t = np.asarray(result.t, dtype=float)
    if t.size == 0:
        raise ValueError("cannot animate an empty result")
    frames = frame_indices(t, fps)
    robot = scenario.robot
    poses = np.stack([np.asarray(robot.joint_positions(result.q[i])) for i in frames])
    points = np.vstack([poses.reshape(-1, 2), np.asarray(result.x), np.zeros((1, 2))])
    (x_lo, x_hi), (y_lo, y_hi) = scene_limits(points, scenario)

    figure = new_figure((6.0, 5.0))
    figure.set_dpi(dpi)
    ax = figure.add_subplot()
    bars = draw_scene(ax, scenario, y_hi)
    touching = obstacle_force_magnitude(result) > 0.0
    (trace,) = ax.plot([], [], color="0.4", linewidth=0.8, zorder=2)
    (arm,) = ax.plot([], [], color="tab:blue", linewidth=2.5, marker="o", markersize=5.0, zorder=5)
    label = ax.text(0.02, 0.97, "", transform=ax.transAxes, va="top", zorder=6)
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("$x$ (m)")
    ax.set_ylabel("$y$ (m)")
    ax.set_title("nsforce — TCP pressing on the wall, unknown bar")
    ax.grid(True, alpha=0.4)
    moving = [*bars, trace, arm, label]
    for artist in moving:
        artist.set_animated(True)
    canvas = figure.canvas
    canvas.draw()  # the background, laid out once, without the moving artists
    figure.set_layout_engine("none")
    background = canvas.copy_from_bbox(figure.bbox)  # type: ignore[attr-defined]

    out = FilePath(path)
    writer = _gif_writer(fps)
    with writer.saving(figure, out, dpi):
        for frame, index in enumerate(frames):
            arm.set_data(poses[frame][:, 0], poses[frame][:, 1])
            trace.set_data(result.x[: index + 1, 0], result.x[: index + 1, 1])
            label.set_text(f"t = {t[index]:.2f} s")
            for bar in bars:
                bar.set_facecolor(CONTACT_COLOR if touching[index] else "tab:red")
            canvas.restore_region(background)  # type: ignore[attr-defined]
            for artist in moving:
                ax.draw_artist(artist)
            writer.grab_frame()
    return out


__all__ = ["animate", "frame_indices"]
