"""How a closed-loop run ended (``ok``, ``left_wall``, ``left_path``, ``diverged``): the one rule.

Every run (planar and spatial, ``simulate``, the batch and the sweeps) takes its status from
:func:`run_status`, with the bounds :data:`LEFT_PATH_MM` and :data:`LEFT_WALL_S`
(``docs/scenarios.md#feasibility``).
"""

from __future__ import annotations

from typing import Any

LEFT_PATH_MM: float = 50.0
"""A finished run whose path error (max, over the metrics window) exceeds this is ``left_path``."""
LEFT_WALL_S: float = 0.1
"""A finished run with a wall and a desired normal force that spends longer than this off the wall
(``wall_contact_lost_s``, over the metrics window) is ``left_wall``."""
RUN_STATUSES: tuple[str, ...] = ("ok", "left_wall", "left_path", "diverged")
"""How a closed-loop run ended: ``ok``; finished, but off the wall (``left_wall``) or off the path
(``left_path``), its log and metrics complete; or ``diverged`` (stopped early, partial metrics)."""
FINISHED_STATUSES: tuple[str, ...] = ("ok", "left_wall", "left_path")
"""The statuses of the runs that reached the end (their metrics cover the whole window)."""


def run_status(diverged: bool, metrics: dict[str, Any], presses_wall: bool) -> str:
    """The status of a run (:data:`RUN_STATUSES`): the one rule, for simulate, batch and sweeps.

    Parameters
    ----------
    diverged : bool
        The run stopped early (non-finite state, or joint speed at ``max_joint_speed``).
    metrics : dict
        Its metrics (:data:`METRIC_NAMES`).
    presses_wall : bool
        The scenario has a wall and a positive desired normal force (``path.force[1] > 0``).

    Returns
    -------
    str
        ``diverged``, else ``left_path`` when the path error exceeds :data:`LEFT_PATH_MM`, else
        ``left_wall`` when the TCP was off the wall longer than :data:`LEFT_WALL_S`, else ``ok``.
    """
    if diverged:
        return "diverged"
    if float(metrics["tangential_error_max_mm"]) > LEFT_PATH_MM:
        return "left_path"
    if presses_wall and float(metrics["wall_contact_lost_s"]) > LEFT_WALL_S:
        return "left_wall"
    return "ok"


_STATUS_NOTES = {
    "left_path": "left the path: path error max {tangential_error_max_mm:.4g} mm "
    "(more than {path:g} mm)",
    "left_wall": "left the wall: no contact for {wall_contact_lost_s:.4g} s (more than {wall:g} s)",
}


def status_note(status: str, metrics: dict[str, Any]) -> str:
    """What ``left_path`` and ``left_wall`` mean for a run, with its measured value ("" else)."""
    note = _STATUS_NOTES.get(status)
    return "" if note is None else note.format(**metrics, path=LEFT_PATH_MM, wall=LEFT_WALL_S)


__all__ = [
    "FINISHED_STATUSES",
    "LEFT_PATH_MM",
    "LEFT_WALL_S",
    "RUN_STATUSES",
    "run_status",
    "status_note",
]
