"""The paper's experiment (section VII) with our defaults: ``nsforce.paper_scenario``."""

from __future__ import annotations

from nsforce import _core
from nsforce.control import ControllerGains
from nsforce.environment import Obstacle
from nsforce.scenarios.model import Scenario

_OPTIONS = _core.ControllerOptions(4)  # the defaults, read once from the extension


def paper_scenario(
    obstacle: bool = True,
    inverse: str = _OPTIONS.inverse.name,
    kn: float = _core.ControllerGains().kn,
    null_space_law: str = _OPTIONS.null_space_law.name,
    control_rate: float = 1.0 / _core.SimulationSettings().control_period,
) -> Scenario:
    """The experiment of paper section VII with our defaults (``docs/method.md#defaults``).

    The 4-link arm presses on a wall while its TCP moves along it; a bar, which the controller does
    not know, is in the way of its links (the defaults of ``Wall``, ``TaskPath``, ``Obstacle``).
    """
    return Scenario(
        obstacles=(Obstacle(),) if obstacle else (),
        gains=ControllerGains(kn=kn),
        inverse=inverse,
        null_space_law=null_space_law,
        control_rate=control_rate,
    )


__all__ = ["paper_scenario"]
