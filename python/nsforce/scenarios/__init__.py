"""Scenarios: one closed-loop run (model), its TOML schema, and the paper's experiment."""

from nsforce.scenarios.model import (
    InitialPoseError,
    InitialPoseSettings,
    Scenario,
    StiffContactWarning,
)
from nsforce.scenarios.paper import paper_scenario
from nsforce.scenarios.schema import load_scenario, scenario_from_dict

__all__ = [
    "InitialPoseError",
    "InitialPoseSettings",
    "Scenario",
    "StiffContactWarning",
    "load_scenario",
    "paper_scenario",
    "scenario_from_dict",
]
