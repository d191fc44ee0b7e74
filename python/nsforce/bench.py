"""The Python benchmarks (``nsforce bench``): per-call cost of the public API, beside its peers.

What is timed, on the paper's arm (:meth:`PlanarRobot.paper`) at a few states of the paper run:

- ``Controller.step`` with the paper defaults, the do-nothing binding with its signature and
  return type (``controller._core.noop_step``: the cost of a call into the extension) and the
  difference of their medians ("``Controller.step`` above do-nothing", the cost of the work);
- ``Controller.step`` with the basic operational-space law (posture law with zero stiffness: joint
  damping projected into the null space), ``PlanarRobot.mass_matrix``, ``coriolis_matrix``,
  ``forward_dynamics``, ``decompose``, ``Plant.step`` in contact with the paper's wall and bar and
  without contact, and ``simulate(scenario)`` of the paper scenario (built once, outside the
  timing; with its real-time factor);
- the peers, when installed (``pip install 'nsforce[bench]'``), from Python on the same arm built
  from the paper's numbers: Pinocchio (``pin.crba``, ``pin.computeCoriolisMatrix``, ``pin.rnea``,
  ``pin.aba`` and an operational-space step on Pinocchio + numpy) and MuJoCo (``mj_step``, RK4 at
  0.1 ms, contacts off). Each peer is checked against nsforce before it is timed (where the two
  compute the same thing).

Timing is timeit's: the statement is compiled into a loop and run in batches with the garbage
collector off; each benchmark is warmed up, its batch size chosen so that a batch lasts at least
``batch_time``; the rounds visit every benchmark in turn (a change of machine load hits them alike).
Per-call times are batch time / batch size; the report gives their median, p10 and p90 (and the
quartiles and min in the JSON). Nothing here asserts a speed: the figures are measured, not tested.

The C++ benchmark (``bench/cpp/``, a CMake target of the source tree) writes a JSON file that
:func:`load_cpp_results` reads and validates, so that its rows join the table.
"""

from __future__ import annotations

import datetime
import importlib
import json
import math
import os
import platform
import sys
import timeit
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from types import ModuleType
from typing import Any, TextIO

import numpy as np

from nsforce.control import Controller, ControllerGains, SecondaryTask, TaskReference
from nsforce.decomposition import decompose
from nsforce.environment import Environment
from nsforce.plant import Plant
from nsforce.robot import PlanarRobot
from nsforce.scenarios import Scenario, paper_scenario
from nsforce.simulation import simulate
from nsforce.status import Status

SCHEMA = "nsforce-bench-python/1"
"""The ``schema`` field of the JSON written by :func:`write_json`."""
CPP_SCHEMA_FIELDS: tuple[str, ...] = (
    "name",
    "group",
    "side",
    "unit",
    "median",
    "p90",
    "p99",
    "p999",
    "max",
    "iterations",
)
"""Fields every entry of the C++ benchmark JSON's ``benchmarks`` list must have."""
INSTALL_HINT = "pip install 'nsforce[bench]'"
AGREEMENT_TOLERANCE = 1e-9
"""Largest norm-wise relative difference a peer may show where it computes what nsforce does."""
CONTROLLER_STEP_TARGET_NS = 1500.0
"""Target of ``Controller.step`` above the do-nothing binding (ns)."""
SIMULATE_TARGET_MS = 25.0
"""Target of ``simulate`` of the paper scenario (ms)."""
REAL_TIME_FACTOR_TARGET = 85.0
"""Target real-time factor of the paper scenario (simulated duration / wall time)."""
OSC_DAMPING = 2.0
"""Joint damping of the basic operational-space law's null space (N m s/rad)."""
STATE_COUNT = 8
"""States of the paper run the per-step benchmarks cycle through (one per batch)."""

# The peers' arm, from the paper's numbers (design section 4), not from nsforce: 4 links of
# 0.25 m, masses 1, 0.8, 0.6, 0.5 kg, centre of mass mid-link, I = m l^2 / 12 (gravity is read from
# PlanarRobot.paper().gravity).
PAPER_LENGTHS: tuple[float, ...] = (0.25, 0.25, 0.25, 0.25)
PAPER_MASSES: tuple[float, ...] = (1.0, 0.8, 0.6, 0.5)
PAPER_COM_DISTANCES: tuple[float, ...] = tuple(0.5 * length for length in PAPER_LENGTHS)
PAPER_INERTIAS: tuple[float, ...] = tuple(
    mass * length**2 / 12.0 for mass, length in zip(PAPER_MASSES, PAPER_LENGTHS, strict=True)
)

NSFORCE_BENCHMARKS: tuple[str, ...] = (
    "controller/step/nsforce",
    "controller/noop_step/nsforce",
    "controller/basic_osc_step/nsforce",
    "dynamics/mass_matrix/nsforce",
    "dynamics/coriolis_matrix/nsforce",
    "dynamics/forward_dynamics/nsforce",
    "decomposition/decompose/nsforce",
    "plant/step_contacts/nsforce",
    "plant/step/nsforce",
    "simulation/paper_scenario/nsforce",
)
"""Ids (``group/quantity/side``) of the nsforce benchmarks, always run."""
PEER_BENCHMARKS: dict[str, tuple[str, ...]] = {
    "pinocchio": (
        "dynamics/mass_matrix/pinocchio",
        "dynamics/coriolis_matrix/pinocchio",
        "dynamics/inverse_dynamics/pinocchio",
        "dynamics/forward_dynamics/pinocchio",
        "controller/basic_osc_step/pinocchio",
    ),
    "mujoco": (
        "plant/step/mujoco",
        "plant/mj_step/mujoco",
    ),
}
"""Ids of each peer's benchmarks (run when the peer is importable)."""
PEER_MODULES: dict[str, str] = {"pinocchio": "pinocchio", "mujoco": "mujoco"}
"""The module each peer is imported from (``pinocchio`` comes with the ``pin`` wheel)."""

# (nsforce id, peer id, like for like, note): ratio = peer median / nsforce median.
_COMPARISONS: tuple[tuple[str, str, bool, str], ...] = (
    ("dynamics/mass_matrix/nsforce", "dynamics/mass_matrix/pinocchio", True, ""),
    ("dynamics/coriolis_matrix/nsforce", "dynamics/coriolis_matrix/pinocchio", True, ""),
    ("dynamics/forward_dynamics/nsforce", "dynamics/forward_dynamics/pinocchio", True, ""),
    ("controller/basic_osc_step/nsforce", "controller/basic_osc_step/pinocchio", True, ""),
    (
        "controller/step/nsforce",
        "controller/basic_osc_step/pinocchio",
        False,
        "different laws: the peer's OSC has no secondary task, phid or phidd",
    ),
    (
        "plant/step/nsforce",
        "plant/step/mujoco",
        True,
        "state in and out of each call on both sides",
    ),
    (
        "plant/step/nsforce",
        "plant/mj_step/mujoco",
        False,
        "MuJoCo's state stays in MjData: no arrays in or out",
    ),
)


# ---- settings and results ----
@dataclass(frozen=True)
class BenchSettings:
    """How long and how often each benchmark is timed.

    Parameters
    ----------
    rounds : int
        Rounds over all benchmarks (each round times every benchmark in turn).
    min_time : float
        Least time (s) each benchmark is timed in each round.
    min_batches : int
        Least number of timed batches of each benchmark in each round.
    batch_time : float
        Least duration (s) of one batch: the batch size is the smallest of 1, 2, 5, 10, 20, ...
        calls whose batch lasts that long.
    warmup : float
        Untimed running (s) of each benchmark before its first round.
    """

    rounds: int = 5
    min_time: float = 0.2
    min_batches: int = 20
    batch_time: float = 2e-3
    warmup: float = 0.1

    def __post_init__(self) -> None:
        for name in ("rounds", "min_batches"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise ValueError(f"{name} must be a positive integer, got {value!r}")
        for name in ("min_time", "batch_time", "warmup"):
            value = getattr(self, name)
            if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
                raise ValueError(f"{name} must be a non-negative number of seconds, got {value!r}")

    @classmethod
    def quick(cls) -> BenchSettings:
        """A few batches of every benchmark, one round: a smoke run (tests), not a measurement."""
        return cls(rounds=1, min_time=0.0, min_batches=3, batch_time=2e-4, warmup=0.0)


@dataclass(frozen=True)
class Measurement:
    """The timings of one benchmark.

    Attributes
    ----------
    group, quantity, side : str
        ``side`` is ``"nsforce"`` or a peer (``"pinocchio"``, ``"mujoco"``).
    label : str
        A short name for the table.
    description : str
        What one call does.
    samples_ns : tuple of float
        Per-call time (ns) of every timed batch (batch time / batch size).
    batch_size : int
        Calls per batch.
    others_cpu_share : float or None
        Median over the rounds of the CPU share other processes took meanwhile (of the one CPU this
        process is pinned to, or a number of CPUs when unpinned); ``None`` without ``/proc``.
    """

    group: str
    quantity: str
    side: str
    label: str
    description: str
    samples_ns: tuple[float, ...]
    batch_size: int
    others_cpu_share: float | None = None

    @property
    def id(self) -> str:
        """``group/quantity/side``."""
        return f"{self.group}/{self.quantity}/{self.side}"

    def quantile(self, p: float) -> float:
        """Per-call time (ns) at quantile ``p`` in [0, 1] (linear interpolation)."""
        return float(np.quantile(np.asarray(self.samples_ns), p))

    @property
    def median(self) -> float:
        """Median per-call time (ns)."""
        return self.quantile(0.5)

    @property
    def minimum(self) -> float:
        """Fastest batch's per-call time (ns)."""
        return float(min(self.samples_ns))

    @property
    def iterations(self) -> int:
        """Timed calls in all."""
        return len(self.samples_ns) * self.batch_size

    def summary(self) -> dict[str, Any]:
        """The figures as a JSON-ready dict (ns)."""
        p10, p25, median, p75, p90 = (self.quantile(p) for p in (0.1, 0.25, 0.5, 0.75, 0.9))
        return {
            "name": self.quantity,
            "group": self.group,
            "side": self.side,
            "id": self.id,
            "label": self.label,
            "description": self.description,
            "unit": "ns",
            "median": median,
            "p10": p10,
            "p25": p25,
            "p75": p75,
            "p90": p90,
            "iqr": p75 - p25,
            "min": self.minimum,
            "max": float(max(self.samples_ns)),
            "iterations": self.iterations,
            "batches": len(self.samples_ns),
            "batch_size": self.batch_size,
            "others_cpu_share": self.others_cpu_share,
        }


@dataclass(frozen=True)
class Comparison:
    """A peer's median over nsforce's (``> 1``: nsforce is faster), and the ratio of the minima."""

    nsforce: str
    peer: str
    ratio: float
    ratio_min: float
    like_for_like: bool
    note: str = ""


@dataclass(frozen=True)
class AgreementCheck:
    """Worst norm-wise relative difference ``|a - b| / max(|a|, |b|)`` over the states."""

    quantity: str
    peer: str
    worst: float
    states: int
    tolerance: float = AGREEMENT_TOLERANCE

    @property
    def passed(self) -> bool:
        """Whether the worst difference is within the tolerance (NaN fails)."""
        return bool(self.worst <= self.tolerance)


@dataclass(frozen=True)
class CppBenchmark:
    """One row of the C++ benchmark JSON (per-call ns)."""

    group: str
    name: str
    side: str
    median: float
    p90: float | None
    p99: float | None
    p999: float | None
    max: float | None
    iterations: int

    @property
    def id(self) -> str:
        """``group/name/side``."""
        return f"{self.group}/{self.name}/{self.side}"


@dataclass(frozen=True)
class CppResults:
    """The validated content of a C++ benchmark JSON file."""

    path: str
    metadata: dict[str, Any]
    benchmarks: tuple[CppBenchmark, ...]

    def ratios(self) -> list[dict[str, Any]]:
        """Peer median / nsforce median for every (group, name) measured on both sides."""
        ours = {(b.group, b.name): b for b in self.benchmarks if b.side == "nsforce"}
        rows = []
        for bench in self.benchmarks:
            base = ours.get((bench.group, bench.name))
            if bench.side != "nsforce" and base is not None:
                rows.append(
                    {"nsforce": base.id, "peer": bench.id, "ratio": bench.median / base.median}
                )
        return rows

    def table(self) -> str:
        """The rows grouped by group, with peer / nsforce ratios of the same (group, name)."""
        meta = self.metadata
        described = ", ".join(
            f"{key} {meta[key]}"
            for key in ("cpu_model", "compiler", "flags", "date")
            if isinstance(meta.get(key), str) and meta[key]
        )
        ratio = {row["peer"]: row["ratio"] for row in self.ratios()}
        rows = []
        order = list(dict.fromkeys(b.group for b in self.benchmarks))
        for group in order:
            for bench in (b for b in self.benchmarks if b.group == group):
                rows.append(
                    (
                        group,
                        bench.side,
                        bench.name,
                        format_ns(bench.median),
                        format_ns(bench.p90),
                        format_ns(bench.p99),
                        f"x{ratio[bench.id]:.2f}" if bench.id in ratio else "",
                    )
                )
        header = ("group", "side", "benchmark", "median", "p90", "p99", "peer/nsforce")
        title = f"C++ benchmarks from {self.path}" + (f" ({described})" if described else "")
        return title + "\n" + _render(header, rows)

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the source, its metadata, the rows and the ratios."""
        return {
            "source": self.path,
            "metadata": self.metadata,
            "benchmarks": [
                {
                    "name": b.name,
                    "group": b.group,
                    "side": b.side,
                    "id": b.id,
                    "unit": "ns",
                    "median": b.median,
                    "p90": b.p90,
                    "p99": b.p99,
                    "p999": b.p999,
                    "max": b.max,
                    "iterations": b.iterations,
                }
                for b in self.benchmarks
            ],
            "ratios": self.ratios(),
        }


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
        lines.append(_render(header, rows))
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
        lines += _derived_lines(self.derived)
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


# ---- formatting ----
def format_ns(ns: float | None) -> str:
    """A per-call time in ns, us or ms (``-`` for a missing or non-finite value)."""
    if ns is None or not math.isfinite(ns):
        return "-"
    if abs(ns) < 1e3:
        return f"{ns:.0f} ns"
    if abs(ns) < 1e6:
        return f"{ns / 1e3:.2f} us"
    return f"{ns / 1e6:.2f} ms"


def _render(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """Columns padded to align; text columns left, numbers (from the 4th) right."""
    widths = [max(len(h), *(len(row[i]) for row in rows)) for i, h in enumerate(header)]

    def line(cells: Sequence[str]) -> str:
        return "  ".join(
            f"{c:<{w}}" if i < 3 else f"{c:>{w}}"
            for i, (c, w) in enumerate(zip(cells, widths, strict=True))
        ).rstrip()

    return "\n".join([line(header), line(["-" * w for w in widths]), *(line(r) for r in rows)])


def _derived_lines(derived: Mapping[str, Any]) -> list[str]:
    lines = []
    above = derived.get("controller_step_above_noop_ns")
    if above is not None:
        verdict = "met" if above <= CONTROLLER_STEP_TARGET_NS else "missed"
        lines.append(
            f"Controller.step above do-nothing (difference of medians): {format_ns(above)}, of "
            f"mins {format_ns(derived['controller_step_above_noop_min_ns'])} "
            f"(target <= {format_ns(CONTROLLER_STEP_TARGET_NS)}: {verdict})"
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


# ---- the C++ benchmark's JSON ----
class CppResultsError(ValueError):
    """The C++ benchmark JSON is unreadable or does not follow its schema."""


def _number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def load_cpp_results(path: str | os.PathLike[str]) -> CppResults:
    """Read and validate the JSON written by the C++ benchmark (``nsforce_bench --json FILE``).

    Parameters
    ----------
    path : str or path-like
        The file: a top-level object with ``metadata`` (an object) and ``benchmarks``, a
        non-empty list of objects with the fields of :data:`CPP_SCHEMA_FIELDS` (``unit`` is
        ``"ns"``; ``median`` a positive finite number; ``p90``, ``p99``, ``p999``, ``max`` numbers
        or ``null``; ``iterations`` a non-negative integer). Other fields are ignored.

    Returns
    -------
    CppResults

    Raises
    ------
    CppResultsError
        A missing or unreadable file, invalid JSON, or a schema violation; the message names the
        file and the offending entry.
    """
    where = os.fspath(path)
    try:
        text = FilePath(where).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        reason = error.strerror if isinstance(error, OSError) and error.strerror else str(error)
        raise CppResultsError(f"--cpp-json {where}: cannot read the file ({reason})") from error
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise CppResultsError(f"--cpp-json {where}: not valid JSON ({error})") from error

    def fail(message: str) -> CppResultsError:
        return CppResultsError(
            f"--cpp-json {where}: {message} (expected the JSON of the C++ benchmark: "
            "{'metadata': {...}, 'benchmarks': [{'name', 'group', 'side', 'unit': 'ns', "
            "'median', 'p90', 'p99', 'p999', 'max', 'iterations'}, ...]})"
        )

    if not isinstance(data, dict):
        raise fail(f"the top level must be an object, got {type(data).__name__}")
    for key in ("metadata", "benchmarks"):
        if key not in data:
            raise fail(f"no '{key}' field")
    metadata, entries = data["metadata"], data["benchmarks"]
    if not isinstance(metadata, dict):
        raise fail(f"'metadata' must be an object, got {type(metadata).__name__}")
    if not isinstance(entries, list) or not entries:
        raise fail("'benchmarks' must be a non-empty list")
    rows: list[CppBenchmark] = []
    seen: set[str] = set()
    for index, entry in enumerate(entries):
        if not isinstance(entry, dict):
            raise fail(f"benchmarks[{index}] must be an object, got {type(entry).__name__}")
        missing = [key for key in CPP_SCHEMA_FIELDS if key not in entry]
        label = f"benchmarks[{index}]"
        if isinstance(entry.get("group"), str) and isinstance(entry.get("name"), str):
            label += f" ({entry['group']}/{entry['name']})"
        if missing:
            raise fail(f"{label} lacks {', '.join(repr(key) for key in missing)}")
        for key in ("name", "group", "side"):
            if not isinstance(entry[key], str) or not entry[key]:
                raise fail(f"{label}: '{key}' must be a non-empty string, got {entry[key]!r}")
        if entry["unit"] != "ns":
            raise fail(f"{label}: 'unit' must be 'ns', got {entry['unit']!r}")
        median = entry["median"]
        if not _number(median) or not math.isfinite(median) or median <= 0:
            raise fail(f"{label}: 'median' must be a positive finite number, got {median!r}")
        for key in ("p90", "p99", "p999", "max"):
            value = entry[key]
            if value is not None and (not _number(value) or not math.isfinite(value)):
                raise fail(f"{label}: '{key}' must be a finite number or null, got {value!r}")
        iterations = entry["iterations"]
        if isinstance(iterations, bool) or not isinstance(iterations, int) or iterations < 0:
            raise fail(f"{label}: 'iterations' must be a non-negative integer, got {iterations!r}")
        row = CppBenchmark(
            group=entry["group"],
            name=entry["name"],
            side=entry["side"],
            median=float(median),
            p90=None if entry["p90"] is None else float(entry["p90"]),
            p99=None if entry["p99"] is None else float(entry["p99"]),
            p999=None if entry["p999"] is None else float(entry["p999"]),
            max=None if entry["max"] is None else float(entry["max"]),
            iterations=iterations,
        )
        if row.id in seen:
            raise fail(f"{label}: {row.id} appears twice")
        seen.add(row.id)
        rows.append(row)
    return CppResults(path=where, metadata=metadata, benchmarks=tuple(rows))


# ---- machine information ----
def cpu_model() -> str:
    """The first ``model name`` of ``/proc/cpuinfo`` (else :func:`platform.processor`)."""
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("model name") and ":" in line:
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown"


def _load_average() -> str:
    try:
        return " ".join(f"{value:.2f}" for value in os.getloadavg())
    except OSError:  # pragma: no cover - not on Linux
        return "unknown"


def _allowed_cpus() -> list[int]:
    try:
        return sorted(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # pragma: no cover - not on Linux
        return list(range(os.cpu_count() or 1))


def _cpu_ticks(cpu: int | None) -> tuple[int, int, int] | None:
    """(busy ticks, all ticks) of ``cpu`` (all CPUs for ``None``) and this process's own ticks."""
    wanted = "cpu" if cpu is None else f"cpu{cpu}"
    try:
        with open("/proc/stat", encoding="utf-8") as stream:
            fields = next(line.split() for line in stream if line.split()[0] == wanted)
        with open("/proc/self/stat", encoding="utf-8") as stream:
            own = stream.read().rsplit(")", 1)[1].split()
    except (OSError, StopIteration, IndexError):
        return None
    # user nice system idle iowait irq softirq steal; own: utime, stime are fields 14, 15.
    values = [int(v) for v in fields[1:9]]
    busy = values[0] + values[1] + values[2] + values[5] + values[6] + values[7]
    return busy, busy + values[3] + values[4], int(own[11]) + int(own[12])


def _others_share(
    before: tuple[int, int, int] | None, after: tuple[int, int, int] | None, cpus: int
) -> float | None:
    if before is None or after is None or after[1] <= before[1]:
        return None
    others = (after[0] - before[0]) - (after[2] - before[2])
    return max(0.0, others / (after[1] - before[1]) * cpus)


def _peer(name: str, notes: list[str]) -> ModuleType | None:
    """The peer's module, or ``None`` with a note when it cannot be imported."""
    try:
        return importlib.import_module(PEER_MODULES[name])
    except ImportError as error:
        if isinstance(error, ModuleNotFoundError) and error.name == PEER_MODULES[name]:
            notes.append(f"{name} not installed: {INSTALL_HINT} (its benchmarks are skipped)")
        else:
            notes.append(
                f"{name} not importable ({error}): {INSTALL_HINT} (its benchmarks are skipped)"
            )
        return None


# ---- the timing harness ----
_BATCH_SIZES = tuple(k * 10**e for e in range(8) for k in (1, 2, 5))


@dataclass
class _Benchmark:
    group: str
    quantity: str
    side: str
    label: str
    description: str
    timers: list[timeit.Timer]
    number: int = 1
    batches: int = 0
    samples_ns: list[float] = field(default_factory=list)
    others: list[float] = field(default_factory=list)

    @property
    def id(self) -> str:
        return f"{self.group}/{self.quantity}/{self.side}"

    def batch(self) -> float:
        """One batch on the next state; seconds."""
        timer = self.timers[self.batches % len(self.timers)]
        self.batches += 1
        return timer.timeit(self.number)

    def calibrate(self, settings: BenchSettings) -> None:
        # The best of three batches (one slow batch, preempted, must not pick a tiny size).
        for number in _BATCH_SIZES:
            self.number = number
            if min(self.batch() for _ in range(3)) >= settings.batch_time:
                break
        deadline = timeit.default_timer() + settings.warmup
        while timeit.default_timer() < deadline:
            self.batch()

    def round(self, settings: BenchSettings, cpu: int | None, cpus: int) -> None:
        self.batch()  # re-warm caches after the other benchmarks ran
        before = _cpu_ticks(cpu)
        start = timeit.default_timer()
        count = 0
        while count < settings.min_batches or timeit.default_timer() - start < settings.min_time:
            self.samples_ns.append(self.batch() / self.number * 1e9)
            count += 1
        share = _others_share(before, _cpu_ticks(cpu), cpus)
        if share is not None:
            self.others.append(share)

    def measurement(self) -> Measurement:
        return Measurement(
            group=self.group,
            quantity=self.quantity,
            side=self.side,
            label=self.label,
            description=self.description,
            samples_ns=tuple(self.samples_ns),
            batch_size=self.number,
            others_cpu_share=float(np.median(self.others)) if self.others else None,
        )


def _relative(a: Any, b: Any) -> float:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    scale = max(float(np.linalg.norm(a)), float(np.linalg.norm(b)))
    difference = float(np.linalg.norm(a - b))
    return difference / scale if scale > 0.0 else difference


def _check(
    quantity: str, peer: str, pairs: Iterable[tuple[Any, Any]], checks: list[AgreementCheck]
) -> None:
    values = [_relative(a, b) for a, b in pairs]
    worst = max(values, key=lambda v: math.inf if math.isnan(v) else v)
    checks.append(AgreementCheck(quantity, peer, worst, len(values)))


# ---- inputs: states of the paper run ----
@dataclass(frozen=True)
class _State:
    q: np.ndarray
    dq: np.ndarray
    tau: np.ndarray
    reference: TaskReference
    position: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    force: np.ndarray
    measured_force: np.ndarray


def _states(scenario: Scenario, count: int) -> tuple[list[_State], list[_State]]:
    """``count`` states of the paper run after the wait, and ``count`` with wall and bar contact."""
    result = simulate(scenario)
    plant = scenario.plant()
    desired_force = np.array(scenario.path.force, dtype=float)

    def state(k: int) -> _State:
        position, velocity, acceleration = scenario.path.reference(float(result.t[k]))
        return _State(
            q=np.array(result.q[k]),
            dq=np.array(result.dq[k]),
            tau=np.array(result.torque[k]),
            reference=TaskReference(position, velocity, acceleration, desired_force),
            position=position,
            velocity=velocity,
            acceleration=acceleration,
            force=desired_force,
            measured_force=np.array(result.force[k]),
        )

    moving = np.flatnonzero(result.t >= 0.2)
    if result.status != "ok" or len(moving) < count:
        raise RuntimeError(f"the paper run is not usable for the benchmark ({result.status})")
    chosen = moving[np.linspace(0, len(moving) - 1, count).round().astype(int)]
    touching = [
        k
        for k in range(len(result.t))
        if (c := plant.contacts(result.q[k], result.dq[k])).wall_contact and c.obstacle_contact
    ]
    if not touching:
        raise RuntimeError("the paper run has no state with wall and bar contact")
    contact = [touching[i] for i in np.linspace(0, len(touching) - 1, count).round().astype(int)]
    return [state(int(k)) for k in chosen], [state(int(k)) for k in contact]


# ---- peers ----
def pinocchio_model(pin: ModuleType, gravity: Sequence[float]) -> tuple[Any, Any, int]:
    """The paper's arm in Pinocchio, from the paper's numbers: ``(model, data, tcp frame id)``.

    Four revolute-z joints in series, joint ``i`` at ``(l_{i-1}, 0, 0)`` of joint ``i - 1``; link
    ``i`` of mass ``m_i`` with its centre of mass at ``(l_i / 2, 0, 0)`` and rotational inertia
    ``m_i l_i^2 / 12`` about z; the TCP an operational frame at ``(l_4, 0, 0)`` of joint 4;
    ``model.gravity`` = ``(g_x, g_y, 0)``.
    """
    model = pin.Model()
    parent = 0
    for i in range(len(PAPER_LENGTHS)):
        offset = 0.0 if i == 0 else PAPER_LENGTHS[i - 1]
        placement = pin.SE3(np.eye(3), np.array([offset, 0.0, 0.0]))
        parent = model.addJoint(parent, pin.JointModelRZ(), placement, f"joint{i + 1}")
        lever = np.array([PAPER_COM_DISTANCES[i], 0.0, 0.0])
        inertia = pin.Inertia(PAPER_MASSES[i], lever, PAPER_INERTIAS[i] * np.eye(3))
        model.appendBodyToJoint(parent, inertia, pin.SE3.Identity())
    tcp = pin.SE3(np.eye(3), np.array([PAPER_LENGTHS[-1], 0.0, 0.0]))
    frame = model.addFrame(pin.Frame("tcp", parent, tcp, pin.FrameType.OP_FRAME))
    model.gravity.linear = np.array([float(gravity[0]), float(gravity[1]), 0.0])
    return model, model.createData(), frame


def pinocchio_osc_step(
    pin: ModuleType, model: Any, data: Any, frame: int, gains: ControllerGains, damping: float
) -> Callable[..., np.ndarray]:
    """An operational-space step in Python on Pinocchio and numpy (the peer of the basic law).

    Returns ``step(q, dq, position, velocity, acceleration, force, measured_force) -> tau``::

        H, C, g   crba, computeCoriolisMatrix, computeGeneralizedGravity
        J, Jdot   computeJointJacobiansTimeVariation + frame Jacobian and its time variation
                  (LOCAL_WORLD_ALIGNED, rows x, y); x from the frame placement
        M       = (J H^-1 J^T)^-1,  Jbar = H^-1 J^T M
        xdd_c   = xdd_d + Kv (xd_d - J qd) + Kp (x_d - x) + Kf (F_d - F_E)
        tau_0   = -d qd
        tau     = J^T (M (xdd_c - Jdot qd) + F_E) + C qd + g + (I - J^T Jbar^T) tau_0

    the basic law of nsforce's ``Controller`` with ``null_space_law="posture"`` and zero posture
    stiffness (``J^T F_E`` is the force feed-forward of eq. 11).
    """
    kp, kv, kf = (np.array(matrix) for matrix in (gains.kp, gains.kv, gains.kf))
    world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    crba = pin.crba
    coriolis = pin.computeCoriolisMatrix
    gravity = pin.computeGeneralizedGravity
    jacobians_dot = pin.computeJointJacobiansTimeVariation
    frame_placement = pin.updateFramePlacement
    frame_jacobian = pin.getFrameJacobian
    frame_jacobian_dot = pin.getFrameJacobianTimeVariation
    solve = np.linalg.solve

    def step(
        q: np.ndarray,
        dq: np.ndarray,
        position: np.ndarray,
        velocity: np.ndarray,
        acceleration: np.ndarray,
        force: np.ndarray,
        measured_force: np.ndarray,
    ) -> np.ndarray:
        h = crba(model, data, q)
        c = coriolis(model, data, q, dq)
        g = gravity(model, data, q)
        jacobians_dot(model, data, q, dq)
        x = frame_placement(model, data, frame).translation[:2]
        j = frame_jacobian(model, data, frame, world)[:2]
        j_dot = frame_jacobian_dot(model, data, frame, world)[:2]
        h_inv_jt = solve(h, j.T)
        task_inertia = solve(j @ h_inv_jt, np.eye(2))
        jbar = h_inv_jt @ task_inertia
        xdd_c = (
            acceleration
            + kv @ (velocity - j @ dq)
            + kp @ (position - x)
            + kf @ (force - measured_force)
        )
        tau_0 = -damping * dq
        task_force = task_inertia @ (xdd_c - j_dot @ dq) + measured_force - jbar.T @ tau_0
        return j.T @ task_force + c @ dq + g + tau_0

    return step


def mujoco_mjcf(gravity: Sequence[float], timestep: float = 1e-4) -> str:
    """The paper's arm as MJCF, from the paper's numbers (every number as Python's ``repr``).

    Nested bodies with one hinge about z each, the inertial at ``(l_i / 2, 0, 0)`` with mass ``m_i``
    and ``diaginertia`` ``(I_i, I_i, I_i)`` (only z enters planar motion); no geoms, joint damping,
    armature, friction loss or limits; contacts disabled; gravity ``(g_x, g_y, 0)``; integrator
    RK4 at ``timestep`` (the torque goes in ``qfrc_applied``, held over the step as in ``Plant``).
    """
    body = []
    for i, (length, mass, com, inertia) in enumerate(
        zip(PAPER_LENGTHS, PAPER_MASSES, PAPER_COM_DISTANCES, PAPER_INERTIAS, strict=True)
    ):
        offset = 0.0 if i == 0 else PAPER_LENGTHS[i - 1]
        pad = "  " * (i + 2)
        body.append(
            f'{pad}<body name="link{i + 1}" pos="{offset!r} 0 0">\n'
            f'{pad}  <joint name="joint{i + 1}" type="hinge" axis="0 0 1" damping="0" '
            f'armature="0" frictionloss="0"/>\n'
            f'{pad}  <inertial pos="{com!r} 0 0" mass="{mass!r}" '
            f'diaginertia="{inertia!r} {inertia!r} {inertia!r}"/>\n'
        )
        if i == len(PAPER_LENGTHS) - 1:
            body.append(f'{pad}  <site name="tcp" pos="{length!r} 0 0"/>\n')
    closing = "".join("  " * (i + 2) + "</body>\n" for i in reversed(range(len(PAPER_LENGTHS))))
    return (
        '<mujoco model="nsforce_paper_arm">\n'
        '  <compiler angle="radian"/>\n'
        f'  <option timestep="{float(timestep)!r}" integrator="RK4" '
        f'gravity="{float(gravity[0])!r} {float(gravity[1])!r} 0">\n'
        '    <flag contact="disable"/>\n'
        "  </option>\n"
        "  <worldbody>\n" + "".join(body) + closing + "  </worldbody>\n</mujoco>\n"
    )


# ---- the benchmarks ----
def _make(
    benchmark_id: str,
    label: str,
    description: str,
    stmt: str,
    namespaces: Iterable[dict[str, Any]],
    setup: str = "pass",
) -> _Benchmark:
    """A benchmark timing ``stmt`` (timeit) in each namespace in turn, one namespace a batch."""
    group, quantity, side = benchmark_id.split("/")
    timers = [timeit.Timer(stmt, setup=setup, globals=namespace) for namespace in namespaces]
    return _Benchmark(group, quantity, side, label, description, timers)


def _namespace(s: _State, **extra: Any) -> dict[str, Any]:
    return {"q": s.q, "dq": s.dq, "tau": s.tau, "reference": s.reference, **extra}


def _nsforce_benchmarks(
    robot: PlanarRobot, scenario: Scenario, states: list[_State], contacts: list[_State]
) -> tuple[list[_Benchmark], Controller, Plant]:
    controller = Controller(PlanarRobot.paper(), ControllerGains(), SecondaryTask())
    osc = Controller(
        PlanarRobot.paper(),
        ControllerGains(),
        SecondaryTask(),
        null_space_law="posture",
        posture_stiffness=0.0,
        posture_damping=OSC_DAMPING,
    )
    free_plant = Plant(robot, Environment(), scenario.plant_dt)
    contact_plant = scenario.plant()
    for name, law in (("Controller.step", controller), ("the basic OSC law", osc)):
        for s in states:
            status = law.step(s.q, s.dq, s.reference, s.measured_force).status
            if status != Status.OK:
                raise RuntimeError(f"{name} reports {status!r} at a benchmark state")

    def each(states: list[_State], **extra: Any) -> list[dict[str, Any]]:
        return [_namespace(s, force=s.measured_force, **extra) for s in states]

    benchmarks = [
        _make(
            "controller/step/nsforce",
            "Controller.step (paper defaults)",
            "controller.step(q, dq, reference, measured_force): PlanarRobot.paper(), "
            "ControllerGains(), SecondaryTask(); velocity law with the secondary task",
            "controller.step(q, dq, reference, force)",
            each(states, controller=controller),
        ),
        _make(
            "controller/noop_step/nsforce",
            "_core.noop_step (do-nothing)",
            "controller._core.noop_step(q, dq, reference._core, measured_force): the binding's "
            "call with step's signature and return type, no work",
            "controller._core.noop_step(q, dq, reference._core, force)",
            each(states, controller=controller),
        ),
        _make(
            "controller/basic_osc_step/nsforce",
            "Controller.step (basic OSC law)",
            "Controller.step, null_space_law='posture', posture_stiffness 0, posture_damping "
            f"{OSC_DAMPING:g}: tau = J^T (M (xdd_c - Jdot qd) + F_E) + C qd + g + Nbar^T (-d qd)",
            "osc.step(q, dq, reference, force)",
            each(states, osc=osc),
        ),
        _make(
            "dynamics/mass_matrix/nsforce",
            "PlanarRobot.mass_matrix",
            "robot.mass_matrix(q) (4 x 4)",
            "robot.mass_matrix(q)",
            each(states, robot=robot),
        ),
        _make(
            "dynamics/coriolis_matrix/nsforce",
            "PlanarRobot.coriolis_matrix",
            "robot.coriolis_matrix(q, dq) (Christoffel, 4 x 4)",
            "robot.coriolis_matrix(q, dq)",
            each(states, robot=robot),
        ),
        _make(
            "dynamics/forward_dynamics/nsforce",
            "PlanarRobot.forward_dynamics",
            "robot.forward_dynamics(q, dq, tau)",
            "robot.forward_dynamics(q, dq, tau)",
            each(states, robot=robot),
        ),
        _make(
            "decomposition/decompose/nsforce",
            "decompose",
            "nf.decompose(robot, q, dq) (dynamically consistent)",
            "decompose(robot, q, dq)",
            each(states, robot=robot, decompose=decompose),
        ),
        _make(
            "plant/step_contacts/nsforce",
            "Plant.step (wall + bar contact)",
            "plant.step(q, dq, tau): RK4 0.1 ms, the paper scenario's environment, at states of "
            "the paper run with wall and bar contact",
            "plant.step(q, dq, tau)",
            each(contacts, plant=contact_plant),
        ),
        _make(
            "plant/step/nsforce",
            "Plant.step (no contact)",
            "plant.step(q, dq, tau): RK4 0.1 ms, empty Environment()",
            "plant.step(q, dq, tau)",
            each(states, plant=free_plant),
        ),
        _make(
            "simulation/paper_scenario/nsforce",
            "simulate(paper_scenario())",
            "nf.simulate(scenario): the paper scenario (built once, outside the timing), "
            f"{scenario.duration:.4g} s simulated, RK4 0.1 ms, controller 1 kHz",
            "simulate(scenario)",
            [{"simulate": simulate, "scenario": scenario}],
        ),
    ]
    return benchmarks, osc, free_plant


def _pinocchio_benchmarks(
    pin: ModuleType,
    robot: PlanarRobot,
    states: list[_State],
    osc: Controller,
    checks: list[AgreementCheck],
) -> list[_Benchmark]:
    model, data, frame = pinocchio_model(pin, robot.gravity)
    osc_step = pinocchio_osc_step(pin, model, data, frame, ControllerGains(), OSC_DAMPING)
    qdd = [robot.forward_dynamics(s.q, s.dq, s.tau) for s in states]
    peer = "pinocchio"
    _check(
        "H: pin.crba vs mass_matrix",
        peer,
        ((pin.crba(model, data, s.q), robot.mass_matrix(s.q)) for s in states),
        checks,
    )
    _check(
        "C: computeCoriolisMatrix vs coriolis_matrix",
        peer,
        (
            (pin.computeCoriolisMatrix(model, data, s.q, s.dq), robot.coriolis_matrix(s.q, s.dq))
            for s in states
        ),
        checks,
    )
    inverse_dynamics = [
        robot.mass_matrix(s.q) @ a
        + robot.coriolis_matrix(s.q, s.dq) @ s.dq
        + robot.gravity_torque(s.q)
        for s, a in zip(states, qdd, strict=True)
    ]
    _check(
        "pin.rnea vs H qdd + C qd + g",
        peer,
        (
            (pin.rnea(model, data, s.q, s.dq, a), tau)
            for s, a, tau in zip(states, qdd, inverse_dynamics, strict=True)
        ),
        checks,
    )
    _check(
        "qdd: pin.aba vs forward_dynamics",
        peer,
        ((pin.aba(model, data, s.q, s.dq, s.tau), a) for s, a in zip(states, qdd, strict=True)),
        checks,
    )
    _check(
        "basic OSC torque vs Controller.step (posture law)",
        peer,
        (
            (
                osc_step(
                    s.q, s.dq, s.position, s.velocity, s.acceleration, s.force, s.measured_force
                ),
                osc.step(s.q, s.dq, s.reference, s.measured_force).torque,
            )
            for s in states
        ),
        checks,
    )
    spaces = [
        _namespace(
            s,
            pin=pin,
            model=model,
            data=data,
            qdd=a,
            osc_step=osc_step,
            x_d=s.position,
            v_d=s.velocity,
            a_d=s.acceleration,
            f_d=s.force,
            f_e=s.measured_force,
        )
        for s, a in zip(states, qdd, strict=True)
    ]
    return [
        _make(
            "dynamics/mass_matrix/pinocchio",
            "pin.crba",
            "pin.crba(model, data, q)",
            "pin.crba(model, data, q)",
            spaces,
        ),
        _make(
            "dynamics/coriolis_matrix/pinocchio",
            "pin.computeCoriolisMatrix",
            "pin.computeCoriolisMatrix(model, data, q, dq)",
            "pin.computeCoriolisMatrix(model, data, q, dq)",
            spaces,
        ),
        _make(
            "dynamics/inverse_dynamics/pinocchio",
            "pin.rnea",
            "pin.rnea(model, data, q, dq, qdd) (no nsforce counterpart in Python)",
            "pin.rnea(model, data, q, dq, qdd)",
            spaces,
        ),
        _make(
            "dynamics/forward_dynamics/pinocchio",
            "pin.aba",
            "pin.aba(model, data, q, dq, tau)",
            "pin.aba(model, data, q, dq, tau)",
            spaces,
        ),
        _make(
            "controller/basic_osc_step/pinocchio",
            "OSC step, Pinocchio + numpy",
            "pinocchio_osc_step: crba, computeCoriolisMatrix, computeGeneralizedGravity, "
            "computeJointJacobiansTimeVariation, frame J and Jdot, then the law in numpy",
            "osc_step(q, dq, x_d, v_d, a_d, f_d, f_e)",
            spaces,
        ),
    ]


def _mujoco_benchmarks(
    mujoco: ModuleType,
    robot: PlanarRobot,
    states: list[_State],
    free_plant: Plant,
    checks: list[AgreementCheck],
) -> tuple[list[_Benchmark], str]:
    xml = mujoco_mjcf(robot.gravity, free_plant.dt)
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)

    def mj_next(s: _State) -> np.ndarray:
        data.qpos[:] = s.q
        data.qvel[:] = s.dq
        data.qfrc_applied[:] = s.tau
        mujoco.mj_step(model, data)
        return np.concatenate([data.qpos, data.qvel])

    _check(
        "RK4 step: mj_step vs Plant.step (no contact)",
        "mujoco",
        ((mj_next(s), np.concatenate(free_plant.step(s.q, s.dq, s.tau))) for s in states),
        checks,
    )
    spaces = [_namespace(s, mujoco=mujoco, model=model, data=data) for s in states]
    load = "data.qpos[:] = q; data.qvel[:] = dq; data.qfrc_applied[:] = tau"
    return [
        _make(
            "plant/step/mujoco",
            "mj_step, state in and out",
            "set qpos, qvel, qfrc_applied from numpy, mujoco.mj_step (RK4 0.1 ms, contacts "
            "off), copy qpos and qvel out: Plant.step's inputs and outputs",
            f"{load}; mujoco.mj_step(model, data); q1 = data.qpos.copy(); dq1 = data.qvel.copy()",
            spaces,
        ),
        _make(
            "plant/mj_step/mujoco",
            "mj_step alone",
            "mujoco.mj_step(model, data) (RK4 0.1 ms, contacts off), the state kept in MjData "
            "(set, with qfrc_applied, before each batch, untimed)",
            "mujoco.mj_step(model, data)",
            spaces,
            setup=load,
        ),
    ], xml


def run_benchmarks(
    settings: BenchSettings | None = None,
    *,
    cpp: CppResults | None = None,
    log: TextIO | None = None,
) -> BenchReport:
    """Run every benchmark (and the available peers') and return the report.

    Parameters
    ----------
    settings : BenchSettings, optional
        Rounds and durations; default :class:`BenchSettings` (about 20 s on a laptop core),
        :meth:`BenchSettings.quick` for a smoke run.
    cpp : CppResults, optional
        Rows of the C++ benchmark to attach to the report (:func:`load_cpp_results`).
    log : text stream, optional
        Where to print progress (one line per round).

    Returns
    -------
    BenchReport
    """
    settings = BenchSettings() if settings is None else settings
    load_start = _load_average()
    date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    notes: list[str] = []
    checks: list[AgreementCheck] = []
    robot = PlanarRobot.paper()
    scenario = paper_scenario()
    states, contacts = _states(scenario, STATE_COUNT)
    benchmarks, osc, free_plant = _nsforce_benchmarks(robot, scenario, states, contacts)
    peers: dict[str, str] = {}
    peer_details: dict[str, Any] = {}
    pin = _peer("pinocchio", notes)
    if pin is not None:
        peers["pinocchio"] = str(getattr(pin, "__version__", "unknown"))
        benchmarks += _pinocchio_benchmarks(pin, robot, states, osc, checks)
        peer_details["pinocchio"] = {
            "version": peers["pinocchio"],
            "model": "4 JointModelRZ in series, link inertia (m_i, lever (l_i/2, 0, 0), "
            "m_i l_i^2/12 I3), TCP an OP_FRAME at (l_4, 0, 0), gravity (g_x, g_y, 0)",
        }
    mujoco = _peer("mujoco", notes)
    if mujoco is not None:
        peers["mujoco"] = str(getattr(mujoco, "__version__", "unknown"))
        mujoco_benchmarks, xml = _mujoco_benchmarks(mujoco, robot, states, free_plant, checks)
        benchmarks += mujoco_benchmarks
        peer_details["mujoco"] = {"version": peers["mujoco"], "mjcf": xml}
    order = {"controller": 0, "dynamics": 1, "decomposition": 2, "plant": 3, "simulation": 4}
    benchmarks.sort(key=lambda b: order.get(b.group, len(order)))  # stable: nsforce first
    for check in checks:
        if not check.passed:
            notes.append(
                f"{check.peer} disagrees with nsforce on {check.quantity}: {check.worst:.3g} > "
                f"{check.tolerance:g} (its timings are shown, but it does not compute the same)"
            )

    allowed = _allowed_cpus()
    cpu = allowed[0] if len(allowed) == 1 else None
    loop = timeit.Timer("pass")
    loop_overhead_ns = min(loop.repeat(5, 100_000)) / 100_000 * 1e9
    for bench in benchmarks:
        bench.calibrate(settings)
    for index in range(settings.rounds):
        if log is not None:
            print(f"round {index + 1}/{settings.rounds} ({len(benchmarks)} benchmarks)", file=log)
        for bench in benchmarks:
            bench.round(settings, cpu, 1 if cpu is not None else len(allowed))
    measurements = [bench.measurement() for bench in benchmarks]
    by_id = {m.id: m for m in measurements}
    comparisons = [
        Comparison(
            ours,
            peer,
            by_id[peer].median / by_id[ours].median,
            by_id[peer].minimum / by_id[ours].minimum,
            like,
            note,
        )
        for ours, peer, like, note in _COMPARISONS
        if ours in by_id and peer in by_id
    ]
    step, noop = by_id["controller/step/nsforce"], by_id["controller/noop_step/nsforce"]
    sim = by_id["simulation/paper_scenario/nsforce"]
    derived = {
        "controller_step_above_noop_ns": step.median - noop.median,
        "controller_step_above_noop_min_ns": step.minimum - noop.minimum,
        "controller_step_above_noop_target_ns": CONTROLLER_STEP_TARGET_NS,
        "simulated_s": scenario.duration,
        "simulate_ms": sim.median / 1e6,
        "simulate_best_ms": sim.minimum / 1e6,
        "simulate_target_ms": SIMULATE_TARGET_MS,
        "real_time_factor": scenario.duration / (sim.median / 1e9),
        "real_time_factor_best": scenario.duration / (sim.minimum / 1e9),
        "real_time_factor_target": REAL_TIME_FACTOR_TARGET,
    }
    metadata = {
        "date": date,
        "nsforce_version": _nsforce_version(),
        "python_version": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "numpy_version": np.__version__,
        "peers": peers,
        "peer_details": peer_details,
        "cpu_model": cpu_model(),
        "cpu_count": os.cpu_count(),
        "cpus_allowed": ",".join(str(c) for c in allowed),
        "platform": platform.platform(),
        "load_average_start": load_start,
        "load_average_end": _load_average(),
        "loop_overhead_ns": loop_overhead_ns,
        "settings": {
            "rounds": settings.rounds,
            "min_time_s": settings.min_time,
            "min_batches": settings.min_batches,
            "batch_time_s": settings.batch_time,
            "warmup_s": settings.warmup,
        },
        "states": STATE_COUNT,
        "statistics": "per-call ns = batch time / batch size (timeit, garbage collector off, "
        "the loop's own overhead included); quantiles over all batches of all rounds; "
        "others_cpu_share = CPU time other processes took during each round (of the pinned CPU "
        "when pinned to one, else a number of CPUs), median over the rounds",
    }
    return BenchReport(measurements, comparisons, checks, notes, metadata, derived, cpp)


def _nsforce_version() -> str:
    from nsforce import __version__

    return str(__version__)


def _json_ready(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _json_ready(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_ready(item) for item in value]
    if isinstance(value, np.generic):
        return _json_ready(value.item())
    return value


def write_json(report: BenchReport, path: str | os.PathLike[str]) -> None:
    """Write the report's figures and metadata as strict JSON (non-finite numbers as ``null``)."""
    text = json.dumps(_json_ready(report.to_dict()), indent=2, allow_nan=False)
    FilePath(path).write_text(text + "\n", encoding="utf-8")


def main(argv: Sequence[str] | None = None) -> int:
    """``nsforce bench`` with ``argv`` (default ``sys.argv[1:]``); returns the exit code."""
    from nsforce import cli

    return cli.main(["bench", *(sys.argv[1:] if argv is None else argv)])


__all__ = [
    "AGREEMENT_TOLERANCE",
    "CPP_SCHEMA_FIELDS",
    "NSFORCE_BENCHMARKS",
    "PEER_BENCHMARKS",
    "PEER_MODULES",
    "SCHEMA",
    "AgreementCheck",
    "BenchReport",
    "BenchSettings",
    "Comparison",
    "CppBenchmark",
    "CppResults",
    "CppResultsError",
    "Measurement",
    "cpu_model",
    "format_ns",
    "load_cpp_results",
    "main",
    "mujoco_mjcf",
    "pinocchio_model",
    "pinocchio_osc_step",
    "run_benchmarks",
    "write_json",
]
