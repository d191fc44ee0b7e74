"""The paper's experiment (section VII) with our defaults: ``nsforce.paper_scenario``."""

from __future__ import annotations

from nsforce import _core
from nsforce.control import ControllerGains
from nsforce.environment import Obstacle
from nsforce.real_robot import Drive, ForceSensor, Friction, FrictionCompensator
from nsforce.scenarios.model import Scenario

_OPTIONS = _core.ControllerOptions(4)  # the defaults, read once from the extension

REAL_ROBOT_CONTROL_RATE = 500.0
"""The paper's real robot ran its controller at 500 Hz (section VII)."""
REAL_ROBOT_CONTROL_DELAY = 1
"""Control periods of delay of the default real robot (docs/real_robot.md#defaults)."""


def paper_scenario(
    obstacle: bool = True,
    inverse: str = _OPTIONS.inverse.name,
    kn: float = _core.ControllerGains().kn,
    null_space_law: str = _OPTIONS.null_space_law.name,
    control_rate: float | None = None,
    real_robot: bool = False,
) -> Scenario:
    """The experiment of paper section VII with our defaults (``docs/method.md#defaults``).

    The 4-link arm presses on a wall while its TCP moves along it; a bar, which the controller does
    not know, is in the way of its links (the defaults of ``Wall``, ``TaskPath``, ``Obstacle``).

    ``real_robot=True`` is the paper's second run (its Figs. 6-8) on our model of the real arm
    (``docs/real_robot.md``): every effect at its default (belt-driven base motors, gear friction
    and the controller's compensator, noisy sensors and their filter), control at
    ``REAL_ROBOT_CONTROL_RATE`` with ``REAL_ROBOT_CONTROL_DELAY`` period of delay.
    ``control_rate`` (Hz) overrides the rate of either (default 1 kHz ideal, 500 Hz real).
    """
    if not real_robot:
        rate = 1.0 / _core.SimulationSettings().control_period
        return Scenario(
            obstacles=(Obstacle(),) if obstacle else (),
            gains=ControllerGains(kn=kn),
            inverse=inverse,
            null_space_law=null_space_law,
            control_rate=rate if control_rate is None else control_rate,
        )
    return Scenario(
        obstacles=(Obstacle(),) if obstacle else (),
        gains=ControllerGains(kn=kn),
        inverse=inverse,
        null_space_law=null_space_law,
        control_rate=REAL_ROBOT_CONTROL_RATE if control_rate is None else control_rate,
        drive=Drive(),
        friction=Friction(),
        compensator=FrictionCompensator(),
        sensor=ForceSensor(),
        control_delay=REAL_ROBOT_CONTROL_DELAY,
    )


__all__ = ["REAL_ROBOT_CONTROL_DELAY", "REAL_ROBOT_CONTROL_RATE", "paper_scenario"]
