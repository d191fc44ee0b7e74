"""The real robot's ablation (``nsforce compare real-robot``, ``docs/real_robot.md#ablation``).

Each effect of the real robot alone on the ideal experiment (1 kHz, no delay), and all of them
together, at 0.5x, 1x and 2x its default: which effect degrades the run, and how much.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace
from typing import Any

from nsforce.real_robot import Drive, ForceSensor, Friction, FrictionCompensator
from nsforce.scenarios.model import Scenario
from nsforce.scenarios.paper import (
    REAL_ROBOT_CONTROL_DELAY,
    REAL_ROBOT_CONTROL_RATE,
    paper_scenario,
)
from nsforce.simulation import SimulationResult, simulate

FACTORS: tuple[float, ...] = (0.5, 1.0, 2.0)
"""The factors on each effect's default of the ablation."""

_DRIVE = Drive()
_FRICTION = Friction()
_COMPENSATOR = FrictionCompensator()
_SENSOR = ForceSensor()
_DELAY_S = REAL_ROBOT_CONTROL_DELAY / REAL_ROBOT_CONTROL_RATE  # the default delay (s)


def _scaled(table: Any, factor: float, *names: str) -> Any:
    return replace(table, **{n: _times(getattr(table, n), factor) for n in names})


def _times(value: Any, factor: float) -> Any:
    return tuple(v * factor for v in value) if isinstance(value, tuple) else value * factor


def _rigid(factor: float = 1.0) -> Drive:
    return replace(_scaled(_DRIVE, factor, "motor_inertia"), stiffness=math.inf)


def _friction(factor: float) -> dict[str, Any]:
    return {
        "drive": _rigid(),
        "friction": _scaled(_FRICTION, factor, "coulomb", "viscous", "stribeck"),
    }


def _sensor(factor: float) -> ForceSensor:
    # Worse by the factor: noise and quantisation times it, the cutoff divided by it.
    return replace(
        _scaled(_SENSOR, factor, "noise_std", "resolution"), cutoff_hz=_SENSOR.cutoff_hz / factor
    )


def _delay_periods(factor: float) -> int:
    # The default delay (one 500 Hz period, 2 ms) at the ideal 1 kHz: 2 periods; times the factor.
    return round(_DELAY_S * factor * 1000.0)


EFFECTS: dict[str, Callable[[float], dict[str, Any]]] = {
    "motor inertia": lambda f: {"drive": _rigid(f)},
    "elasticity": lambda f: {"drive": _scaled(_DRIVE, 1.0 / f, "stiffness")},
    "friction": _friction,
    "friction + compensator": lambda f: {
        **_friction(f),
        "compensator": _scaled(_COMPENSATOR, f, "coulomb", "viscous"),
    },
    "sensor noise + filter": lambda f: {"sensor": _sensor(f)},
    "500 Hz": lambda f: {"control_rate": REAL_ROBOT_CONTROL_RATE / f},
    "delay": lambda f: {"control_delay": _delay_periods(f)},
    "all": lambda f: {
        "drive": _scaled(_DRIVE, 1.0 / f, "stiffness"),
        "friction": _scaled(_FRICTION, f, "coulomb", "viscous", "stribeck"),
        "compensator": _scaled(_COMPENSATOR, f, "coulomb", "viscous"),
        "sensor": _sensor(f),
        "control_rate": REAL_ROBOT_CONTROL_RATE / f,
        "control_delay": max(1, round(REAL_ROBOT_CONTROL_DELAY * f)),
    },
}
"""Each effect of the ablation: factor -> the scenario changes of it alone on the ideal run.

"Worse by the factor" throughout: the belt's stiffness divided by it, the motor inertia,
friction, the compensator's terms (with the friction), the sensor's noise and resolution times
it and its filter's cutoff divided by it, the control period and the delay times it. "elasticity"
includes the motor inertia (the belts connect the motors); compare it with "motor inertia" (the
rigid drive) to see the belts' own share; "friction" runs on the rigid drive."""


def ablation_scenario(effect: str, factor: float, *, obstacle: bool = True) -> Scenario:
    """The ideal experiment with ``effect`` alone at ``factor`` times its default."""
    if effect not in EFFECTS:
        raise ValueError(f"unknown effect {effect!r} (known: {', '.join(map(repr, EFFECTS))})")
    return paper_scenario(obstacle=obstacle).with_changes(**EFFECTS[effect](factor))


def run_ablation(
    effects: Iterable[str] = tuple(EFFECTS),
    factors: Sequence[float] = FACTORS,
    *,
    obstacle: bool = True,
    progress: Callable[[Sequence[tuple[str, float]]], Iterable[tuple[str, float]]] | None = None,
) -> tuple[SimulationResult, dict[tuple[str, float], SimulationResult]]:
    """The ideal run and each ``(effect, factor)``'s run."""
    items = [(effect, float(factor)) for effect in effects for factor in factors]
    ideal = simulate(paper_scenario(obstacle=obstacle))
    results = {}
    for effect, factor in progress(items) if progress is not None else items:
        results[(effect, factor)] = simulate(ablation_scenario(effect, factor, obstacle=obstacle))
    return ideal, results


def ablation_rows(
    ideal: SimulationResult, results: dict[tuple[str, float], SimulationResult]
) -> list[dict[str, Any]]:
    """One table row per run (the ideal first): effect, factor, status and the metrics."""
    rows = [{"effect": "ideal", "factor": 1.0, "status": ideal.status, **ideal.metrics()}]
    for (effect, factor), result in results.items():
        rows.append(
            {"effect": effect, "factor": factor, "status": result.status, **result.metrics()}
        )
    return rows


def dominant_effect(rows: Sequence[dict[str, Any]], metric: str) -> str:
    """The single effect (not "all") whose default run has the largest ``metric``."""
    candidates = [r for r in rows if r["factor"] == 1.0 and r["effect"] not in ("ideal", "all")]
    return str(max(candidates, key=lambda r: float(r[metric]))["effect"])


__all__ = [
    "EFFECTS",
    "FACTORS",
    "ablation_rows",
    "ablation_scenario",
    "dominant_effect",
    "run_ablation",
]
