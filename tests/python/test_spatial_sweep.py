"""Sweeps of spatial scenarios: the same axis syntax over the Panda experiment's dictionary.

Each row is the run of its point's scenario (checked against ``nf.simulate`` of it), the spatial
metrics are the columns, and a checkpointed sweep resumes with nothing left to run.
"""

from __future__ import annotations

import nsforce as nf
import numpy as np
import pytest
from nsforce.spatial_simulation import SPATIAL_METRIC_NAMES

pytest.importorskip("pandas")

AXES = [
    {"name": "gains.kn", "values": [1.0, 20.0]},
    {"name": "poles[0].point[1]", "values": [0.04, 0.05]},
]


@pytest.fixture(scope="module")
def sweep() -> nf.Sweep:
    return nf.Sweep(nf.panda_scenario(), AXES)


def test_a_spatial_sweep_has_the_spatial_metrics(sweep) -> None:
    assert sweep.is_spatial
    assert sweep.metric_names == SPATIAL_METRIC_NAMES
    assert len(sweep) == 4
    with pytest.raises(ValueError, match=r"unknown metric 'bar_force' \(known: tangential_error"):
        nf.Sweep(nf.panda_scenario(), AXES, metrics=["bar_force"])
    with pytest.raises(ValueError, match="unknown metric 'orientation_error_max_mrad'"):
        nf.Sweep(
            None, [{"name": "gains.kn", "values": [1.0]}], metrics=["orientation_error_max_mrad"]
        )


def test_each_row_is_the_run_of_its_scenario(sweep) -> None:
    table = nf.run_sweep(sweep, threads=2)
    assert list(table["status"]) == ["ok"] * 4
    for index in range(len(sweep)):
        scenario = sweep.scenario(index)
        assert isinstance(scenario, nf.SpatialScenario)
        kn, y = sweep.point(index)
        assert scenario.gains.kn == kn
        assert scenario.poles[0].point[1] == y
        expected = nf.simulate(scenario).metrics()
        for name in SPATIAL_METRIC_NAMES:
            assert table.loc[index, name] == pytest.approx(float(expected[name]), rel=1e-12)
    # The axes really change the runs: kn moves the sustained pole force.
    force = table.set_index(["gains.kn", "poles[0].point[1]"])["obstacle_force_sustained_n"]
    assert force.loc[(20.0, 0.05)] > force.loc[(1.0, 0.05)]


def test_a_checkpointed_spatial_sweep_resumes_with_nothing_to_run(sweep, tmp_path) -> None:
    first = nf.run_sweep(sweep, threads=1, checkpoint=tmp_path)
    calls = []
    again = nf.run_sweep(
        sweep, threads=1, checkpoint=tmp_path, resume=True, progress=lambda *a: calls.append(a)
    )
    np.testing.assert_array_equal(
        again["tangential_error_max_mm"].to_numpy(), first["tangential_error_max_mm"].to_numpy()
    )
    assert all(done == 0 for done, *_ in calls) or not calls


def test_a_spatial_point_that_cannot_run_is_a_row_that_says_so() -> None:
    axis = {"name": "poles[0].point", "values": [[0.25, 0.0, 0.0], [0.295, 0.05, 0.0]]}
    bad = nf.Sweep(nf.panda_scenario(), [axis])
    table = nf.run_sweep(bad, threads=1)
    assert table.loc[0, "status"] == "invalid_scenario"
    assert "poles[0] starts inside link" in table.loc[0, "message"]
    assert table.loc[1, "status"] == "ok"


def test_the_docs_example_sweep_loads(tmp_path) -> None:
    from pathlib import Path

    docs = (Path(__file__).resolve().parents[2] / "docs" / "scenarios.md").read_text()
    section = docs[docs.index("### Sweeping spatial scenarios") :]
    text = section[section.index("```toml\n") + 8 : section.index("```\n", 10)]
    (tmp_path / "sweep.toml").write_text(text)
    sweep = nf.load_sweep(tmp_path / "sweep.toml")
    assert sweep.is_spatial
    assert len(sweep) == 9
    assert sweep.scenario(8).poles[0].point[1] == 0.06
