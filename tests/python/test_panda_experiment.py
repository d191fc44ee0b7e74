"""The paper's experiment on a Panda (docs/scenarios.md#panda): what it must show, on our plant.

No pole: the TCP tracks its path and orientation and presses 10 N. With the pole, at three pole
positions 2 cm apart: the forearm really pushes it, the TCP keeps its path and force, the posture
law pushes several times harder, the Moore-Penrose projection has several times the force error,
and the sustained pole force rises with kn. The joints keep away from their limits. The position
task (four redundant joints) tracks and presses as well.
"""

from __future__ import annotations

import math

import nsforce as nf
import numpy as np
import pytest
from nsforce.scenarios.panda import PANDA_POLE, panda_scenario

STEP = 0.02 / math.sqrt(2.0)  # 2 cm along the diagonal x = y + 0.245 m
POLES = (
    (PANDA_POLE[0] - STEP, PANDA_POLE[1] - STEP),
    PANDA_POLE,
    (PANDA_POLE[0] + STEP, PANDA_POLE[1] + STEP),
)


def _metrics(**options) -> dict:
    result = nf.simulate(panda_scenario(**options))
    assert result.status == "ok", result
    return result.metrics()


@pytest.mark.parametrize("task", ["pose", "position"])
def test_without_the_pole_the_tcp_tracks_and_presses_10_n(task) -> None:
    metrics = _metrics(obstacle=False, task=task)
    assert metrics["tangential_error_max_mm"] < 0.5
    assert metrics["orientation_error_max_mrad"] < 5.0
    assert metrics["force_error_max_n"] < 0.5
    assert metrics["wall_contact_lost_s"] == 0.0
    assert metrics["contact_time_s"] == 0.0
    assert metrics["joint_limit_margin_min_rad"] >= 0.1


@pytest.mark.parametrize("pole", POLES, ids=["near", "default", "far"])
def test_with_the_pole_the_forearm_yields_and_the_tcp_keeps_its_task(pole) -> None:
    soft = _metrics(pole_position=pole)
    assert soft["contact_time_s"] >= 0.3
    assert soft["obstacle_force_mean_contact_n"] >= 5.0
    assert soft["tangential_error_max_mm"] < 3.0
    assert soft["force_error_max_n"] < 3.0
    assert soft["joint_limit_margin_min_rad"] >= 0.1
    posture = _metrics(pole_position=pole, null_space_law="posture")
    assert posture["obstacle_force_mean_contact_n"] >= 3.0 * soft["obstacle_force_mean_contact_n"]
    projection = _metrics(pole_position=pole, inverse="moore_penrose")
    assert projection["force_error_rms_n"] >= 3.0 * soft["force_error_rms_n"]
    sustained = [
        _metrics(pole_position=pole, kn=kn)["obstacle_force_sustained_n"] for kn in (1.0, 20.0)
    ]
    assert sustained[0] < soft["obstacle_force_sustained_n"] < sustained[1]


def test_the_position_task_keeps_its_path_and_force_with_the_pole() -> None:
    metrics = _metrics(task="position")
    assert metrics["contact_time_s"] > 0.0
    assert metrics["tangential_error_max_mm"] < 3.0
    assert metrics["force_error_max_n"] < 3.0
    assert metrics["orientation_error_max_mrad"] == 0.0  # the orientation is free


def test_the_logged_wrench_is_the_table_contact_at_the_logged_state() -> None:
    """The log's wrench is what the table's spring and damper give at the logged (q, dq)."""
    scenario = panda_scenario()
    result = nf.simulate(scenario)
    plant = scenario.core_plant()
    for k in np.linspace(0, len(result.t) - 1, 7).astype(int):
        forces = plant.contacts(result.q[k], result.dq[k])
        np.testing.assert_array_equal(forces.tcp_wrench, result.wrench[k])
        np.testing.assert_array_equal(forces.pole_force, result.obstacle_force[k])
