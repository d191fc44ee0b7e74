"""Scenarios: one closed-loop run (model), its TOML schema, and the paper's experiment."""

from nsforce.initial_pose import InitialPoseError, InitialPoseSettings
from nsforce.scenarios.model import (
    Scenario,
    StiffContactWarning,
    load_scenario,
    scenario_from_dict,
)
from nsforce.scenarios.paper import paper_scenario

__all__ = [
    "InitialPoseError",
    "InitialPoseSettings",
    "Scenario",
    "StiffContactWarning",
    "load_scenario",
    "paper_scenario",
    "scenario_from_dict",
]
