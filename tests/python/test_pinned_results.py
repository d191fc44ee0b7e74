"""The paper's experiment is pinned: a stored log, the stored metrics of every variant, the README.

`tests/data/paper_run.npz` is the log of ``simulate(paper_scenario())`` and
`tests/data/variant_metrics.json` the metrics of every variant of ``nsforce compare``, both
recorded on 2026-12-17 (Xeon, 2 vCPU, GCC 12.2, the portable -O3 build of ``pip install .``) before
the redesign of issue "The house", which had to leave them unchanged, and recorded again on
2026-12-18 when the Python package moved to the runtime joint count
(docs/developing.md#the-runtime-joint-count): Eigen sums some small products of bounded size in
another order than of fixed size, which moved the log by at most 7.3e-13 and the metrics by at most
6.9e-12 (relative), the controller's status bits not at all. A change that moves them moves a
figure the README promises: it must say so and record new data, never widen these tolerances.

The README's table of the experiment's numbers is checked digit for digit against the same runs,
so the figures a reader sees are the ones the code gives.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import nsforce as nf
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data"
RELATIVE = 1e-12

VARIANTS = {
    "paper": {},
    "no_obstacle": {"obstacle": False},
    "moore_penrose": {"inverse": "moore_penrose"},
    "moore_penrose_no_obstacle": {"inverse": "moore_penrose", "obstacle": False},
    "kn_1": {"kn": 1.0},
    "kn_5": {"kn": 5.0},
    "kn_20": {"kn": 20.0},
    "law_posture": {"null_space_law": "posture"},
    "law_none": {"null_space_law": "none"},
}
ARRAYS = (
    "t",
    "q",
    "dq",
    "torque",
    "x",
    "x_desired",
    "force",
    "obstacle_force",
    "null_space_error",
    "manipulability",
)


@pytest.fixture(scope="module")
def results():
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = nf.simulate(nf.paper_scenario(**VARIANTS[name]))
        return cache[name]

    return get


@pytest.fixture(scope="module")
def stored_metrics():
    return json.loads((DATA / "variant_metrics.json").read_text(encoding="utf-8"))


def _assert_relative(name, actual, expected):
    actual = np.asarray(actual, dtype=float)
    expected = np.asarray(expected, dtype=float)
    assert actual.shape == expected.shape, name
    scale = float(np.max(np.abs(expected))) if expected.size else 0.0
    error = float(np.max(np.abs(actual - expected))) if expected.size else 0.0
    assert error <= RELATIVE * scale, f"{name}: max difference {error:.3g}, scale {scale:.3g}"


def test_paper_run_matches_the_stored_log(results):
    stored = np.load(DATA / "paper_run.npz")
    result = results("paper")
    assert result.status == "ok"
    for name in ARRAYS:
        _assert_relative(name, getattr(result, name), stored[name])
    np.testing.assert_array_equal(result.controller_status, stored["controller_status"])
    _assert_relative("initial_q", nf.paper_scenario().initial_q, stored["initial_q"])


@pytest.mark.parametrize("variant", sorted(VARIANTS))
def test_variant_metrics_match_the_stored_ones(results, stored_metrics, variant):
    expected = stored_metrics[variant]
    result = results(variant)
    assert result.status == expected["status"]
    metrics = result.metrics()
    assert set(metrics) == set(expected) - {"status"}
    for name, value in metrics.items():
        if isinstance(value, bool):
            assert value == expected[name], name
        else:
            _assert_relative(f"{variant}.{name}", value, expected[name])


# The README's table: row label -> the variants it shows, in the order of the numbers in a cell.
README_ROWS = {
    "no bar": ("no_obstacle",),
    "with bar (`kn = 5`)": ("paper",),
    "with bar, Moore-Penrose projection": ("moore_penrose",),
    "with bar, `kn = 1` / `kn = 20`": ("kn_1", "kn_20"),
}
# Column -> the metrics each variant contributes to a cell, in order.
README_COLUMNS = (
    ("tangential_error_max_mm",),
    ("force_error_max_n",),
    ("force_error_rms_n",),
    ("obstacle_force_peak_n", "obstacle_force_mean_contact_n"),
)
NUMBER = re.compile(r"-?\d+(?:\.\d+)?")


def _readme_rows():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    rows = {}
    for line in text.splitlines():
        cells = [cell.strip() for cell in line.strip().strip("|").split("|")]
        if len(cells) == 1 + len(README_COLUMNS) and cells[0] in README_ROWS:
            rows[cells[0]] = cells[1:]
    return rows


def test_readme_table_prints_the_runs_digits(results):
    rows = _readme_rows()
    assert set(rows) == set(README_ROWS), "the README's table of the experiment's numbers changed"
    for label, variants in README_ROWS.items():
        for cell, metric_names in zip(rows[label], README_COLUMNS, strict=True):
            printed = NUMBER.findall(cell)
            wanted = [(v, m) for v in variants for m in metric_names]
            assert len(printed) == len(wanted), f"{label!r}: cell {cell!r}"
            for text, (variant, metric) in zip(printed, wanted, strict=True):
                decimals = len(text.split(".")[1]) if "." in text else 0
                value = results(variant).metrics()[metric]
                shown = f"{value:.{decimals}f}"
                where = f"{label!r}, {metric} of {variant}"
                assert shown == text, f"{where}: README {text}, run {shown}"
