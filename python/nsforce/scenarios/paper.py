"""The paper's experiment (section VII) with our defaults: ``nsforce.paper_scenario``."""

from __future__ import annotations

from nsforce.control import ControllerGains
from nsforce.environment import Obstacle
from nsforce.scenarios.model import Scenario


def paper_scenario(
    obstacle: bool = True,
    inverse: str = "dynamically_consistent",
    kn: float = 5.0,
    null_space_law: str = "velocity",
    control_rate: float = 1000.0,
) -> Scenario:
    """The experiment of paper section VII with the design's defaults (section 4).

    The 4-link arm presses 10 N on a wall at ``y = 0.65`` m while its TCP moves from
    ``x = -0.35`` to ``x = 0.25`` m at 0.45 m/s; a bar at ``(-0.085, 0.085)`` m, which the
    controller does not know, is in the way of its links.
    """
    return Scenario(
        obstacles=(Obstacle(),) if obstacle else (),
        gains=ControllerGains(kn=kn),
        inverse=inverse,
        null_space_law=null_space_law,
        control_rate=control_rate,
    )


__all__ = ["paper_scenario"]
