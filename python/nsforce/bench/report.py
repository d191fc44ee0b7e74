"""The report of a benchmark run: the table, the derived figures and targets, the JSON."""

from __future__ import annotations

import json
import os
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

from nsforce._tables import aligned_table, format_ns, json_ready
from nsforce.bench.peers import AGREEMENT_TOLERANCE, AgreementCheck
from nsforce.bench.timing import Measurement

if TYPE_CHECKING:
    from nsforce.bench.cpp_results import CppResults

SCHEMA = "nsforce-bench-python/1"
"""The ``schema`` field of the JSON written by :func:`write_json`."""
CONTROLLER_STEP_TARGET_NS = 1500.0
"""Target of ``Controller.step`` above the do-nothing binding (ns)."""
BINDING_COST_TARGET_NS = 1000.0
"""Target of ``Controller.step`` above the do-nothing binding plus the C++ step timed inside the
extension, on the same states (ns): what Python adds to the step."""
SIMULATE_TARGET_MS = 25.0
"""Target of ``simulate`` of the paper scenario (ms)."""
REAL_TIME_FACTOR_TARGET = 85.0
"""Target real-time factor of the paper scenario (simulated duration / wall time)."""


@dataclass(frozen=True)
class Comparison:
    """A peer's median over nsforce's (``> 1``: nsforce is faster), and the ratio of the minima."""

    nsforce: str
    peer: str
    ratio: float
    ratio_min: float
    like_for_like: bool
    note: str = ""


@dataclass
class BenchReport:
    """Everything one run measured: timings, peer ratios, agreement checks, notes, metadata."""

    measurements: list[Measurement]
    comparisons: list[Comparison]
    agreement: list[AgreementCheck]
    notes: list[str]
    metadata: dict[str, Any]
    derived: dict[str, Any]
    cpp: CppResults | None = None

    def find(self, benchmark_id: str) -> Measurement | None:
        """The measurement with this ``group/quantity/side`` id, if it was run."""
        return next((m for m in self.measurements if m.id == benchmark_id), None)

    @property
    def agreement_passed(self) -> bool:
        """Whether every peer agreed with nsforce within the tolerance."""
        return all(check.passed for check in self.agreement)

    def table(self) -> str:
        """The report as plain text: the table, the derived figures, agreement and notes."""
        meta = self.metadata
        peers = ", ".join(f"{name} {version}" for name, version in meta["peers"].items())
        lines = [
            f"nsforce {meta['nsforce_version']} Python benchmarks: {meta['cpu_model']}, "
            f"CPUs {meta['cpus_allowed']} of {meta['cpu_count']}, Python {meta['python_version']}, "
            f"numpy {meta['numpy_version']}" + (f", {peers}" if peers else ""),
            f"load average {meta['load_average_start']} at start, {meta['load_average_end']} at "
            f"end; rounds: {meta['settings']['rounds']}; per-call time = batch time / batch size "
            f"(timeit loop, {meta['loop_overhead_ns']:.0f} ns per call included)",
            "",
        ]
        ratios = {c.peer: c for c in self.comparisons if c.like_for_like}
        rows = []
        for m in self.measurements:
            comparison = ratios.get(m.id)
            rows.append(
                (
                    m.group,
                    m.side,
                    m.label,
                    format_ns(m.median),
                    format_ns(m.quantile(0.1)),
                    format_ns(m.quantile(0.9)),
                    format_ns(m.minimum),
                    "-" if m.others_cpu_share is None else f"{m.others_cpu_share:.2f}",
                    f"x{comparison.ratio:.2f}" if comparison is not None else "",
                    f"x{comparison.ratio_min:.2f}" if comparison is not None else "",
                )
            )
        header = (
            "group",
            "side",
            "benchmark",
            "median",
            "p10",
            "p90",
            "min",
            "others",
            "peer/nsforce",
            "(of mins)",
        )
        lines.append(aligned_table(header, rows))
        lines.append(
            "peer/nsforce = peer median / nsforce median (> 1: nsforce is faster; of mins: the "
            "same with the fastest batches); others = CPU share other processes took meanwhile"
        )
        others = [c for c in self.comparisons if not c.like_for_like]
        if others:
            lines.append("other ratios (not like for like):")
            lines += [
                f"  {c.peer} / {c.nsforce} = {c.ratio:.2f} (of mins {c.ratio_min:.2f}; {c.note})"
                for c in others
            ]
        lines.append("")
        lines += derived_lines(self.derived)
        if self.agreement:
            lines.append("")
            lines.append(
                "agreement with nsforce before timing (norm-wise relative difference, worst over "
                f"the states, gate {AGREEMENT_TOLERANCE:g}):"
            )
            width = max(len(check.quantity) for check in self.agreement)
            for check in self.agreement:
                verdict = "ok" if check.passed else "FAIL"
                lines.append(
                    f"  {check.quantity:<{width}}  {check.peer:<9}  {check.worst:.2e}  "
                    f"({check.states} states)  {verdict}"
                )
        if self.notes:
            lines.append("")
            lines += [f"note: {note}" for note in self.notes]
        if self.cpp is not None:
            lines += ["", self.cpp.table()]
        return "\n".join(lines)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: every figure and the metadata."""
        data: dict[str, Any] = {
            "schema": SCHEMA,
            "metadata": self.metadata,
            "benchmarks": [m.summary() for m in self.measurements],
            "comparisons": [
                {
                    "nsforce": c.nsforce,
                    "peer": c.peer,
                    "ratio_median": c.ratio,
                    "ratio_min": c.ratio_min,
                    "like_for_like": c.like_for_like,
                    "note": c.note,
                    "ratio_meaning": "peer / nsforce (> 1: nsforce is faster)",
                }
                for c in self.comparisons
            ],
            "derived": self.derived,
            "agreement": {
                "tolerance": AGREEMENT_TOLERANCE,
                "passed": self.agreement_passed,
                "entries": [
                    {
                        "quantity": c.quantity,
                        "peer": c.peer,
                        "worst_relative": c.worst,
                        "states": c.states,
                        "passed": c.passed,
                    }
                    for c in self.agreement
                ],
            },
            "notes": self.notes,
        }
        if self.cpp is not None:
            data["cpp"] = self.cpp.to_dict()
        return data


def derived_lines(derived: Mapping[str, Any]) -> list[str]:
    lines = []
    above = derived.get("controller_step_above_noop_ns")
    if above is not None:
        verdict = "met" if above <= CONTROLLER_STEP_TARGET_NS else "missed"
        lines.append(
            f"Controller.step above do-nothing (difference of medians): {format_ns(above)}, of "
            f"mins {format_ns(derived['controller_step_above_noop_min_ns'])} "
            f"(target <= {format_ns(CONTROLLER_STEP_TARGET_NS)}: {verdict})"
        )
    panda = derived.get("panda_pose_step_above_noop_ns")
    if panda is not None:
        lines.append(
            f"Controller.step (Panda, pose task) above do-nothing (difference of medians): "
            f"{format_ns(panda)}, of mins {format_ns(derived['panda_pose_step_above_noop_min_ns'])}"
        )
    for key, name in (
        ("controller_step_binding_cost_ns", "Controller.step"),
        ("panda_pose_step_binding_cost_ns", "Controller.step (Panda, pose task)"),
    ):
        cost = derived.get(key)
        if cost is None:
            continue
        verdict = "met" if cost <= BINDING_COST_TARGET_NS else "missed"
        lines.append(
            f"{name} above do-nothing plus the C++ step timed inside the extension "
            f"(medians): {format_ns(cost)} (target <= {format_ns(BINDING_COST_TARGET_NS)}: "
            f"{verdict})"
        )
    sim = derived.get("simulate_ms")
    if sim is not None:
        met = sim <= SIMULATE_TARGET_MS and derived["real_time_factor"] >= REAL_TIME_FACTOR_TARGET
        lines.append(
            f"simulate(paper scenario), {derived['simulated_s']:.4g} s simulated: "
            f"{sim:.2f} ms median (best {derived['simulate_best_ms']:.2f} ms), real-time factor "
            f"{derived['real_time_factor']:.1f}x (best {derived['real_time_factor_best']:.1f}x) "
            f"(targets <= {SIMULATE_TARGET_MS:g} ms, >= {REAL_TIME_FACTOR_TARGET:g}x: "
            f"{'met' if met else 'missed'})"
        )
    return lines


def write_json(report: BenchReport, path: str | os.PathLike[str]) -> None:
    """Write the report's figures and metadata as strict JSON (non-finite numbers as ``null``)."""
    text = json.dumps(json_ready(report.to_dict()), indent=2, allow_nan=False)
    FilePath(path).write_text(text + "\n", encoding="utf-8")


__all__ = [
    "BINDING_COST_TARGET_NS",
    "CONTROLLER_STEP_TARGET_NS",
    "REAL_TIME_FACTOR_TARGET",
    "SCHEMA",
    "SIMULATE_TARGET_MS",
    "BenchReport",
    "Comparison",
    "write_json",
]
