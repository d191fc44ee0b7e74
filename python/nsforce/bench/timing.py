"""The timing harness: timeit batches, rounds over every benchmark, the machine's load.

Timing is timeit's: the statement is compiled into a loop and run in batches with the garbage
collector off; each benchmark is warmed up, its batch size chosen so that a batch lasts at least
``batch_time``; the rounds visit every benchmark in turn (a change of machine load hits them alike).
Per-call times are batch time / batch size. Nothing here asserts a speed.
"""

from __future__ import annotations

import math
import os
import platform
import timeit
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

import numpy as np


# ---- settings and measurements ----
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


def load_average() -> str:
    """The 1, 5 and 15 minute load averages (``unknown`` where there are none)."""
    try:
        return " ".join(f"{value:.2f}" for value in os.getloadavg())
    except OSError:  # pragma: no cover - not on Linux
        return "unknown"


def allowed_cpus() -> list[int]:
    """The CPUs this process may run on."""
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


# ---- the harness ----
_BATCH_SIZES = tuple(k * 10**e for e in range(8) for k in (1, 2, 5))


@dataclass
class Benchmark:
    """One benchmark: its timers (one per input state), its batch size and its samples."""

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
        """``group/quantity/side``."""
        return f"{self.group}/{self.quantity}/{self.side}"

    def batch(self) -> float:
        """One batch on the next state; seconds."""
        timer = self.timers[self.batches % len(self.timers)]
        self.batches += 1
        return timer.timeit(self.number)

    def calibrate(self, settings: BenchSettings) -> None:
        """Choose the batch size (the smallest lasting ``batch_time``), then warm up."""
        # The best of three batches (one slow batch, preempted, must not pick a tiny size).
        for number in _BATCH_SIZES:
            self.number = number
            if min(self.batch() for _ in range(3)) >= settings.batch_time:
                break
        deadline = timeit.default_timer() + settings.warmup
        while timeit.default_timer() < deadline:
            self.batch()

    def round(self, settings: BenchSettings, cpu: int | None, cpus: int) -> None:
        """Time batches for one round and record the CPU share other processes took."""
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
        """The samples so far as a :class:`Measurement`."""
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


def make_benchmark(
    benchmark_id: str,
    label: str,
    description: str,
    stmt: str,
    namespaces: Iterable[dict[str, Any]],
    setup: str = "pass",
) -> Benchmark:
    """A benchmark timing ``stmt`` (timeit) in each namespace in turn, one namespace a batch."""
    group, quantity, side = benchmark_id.split("/")
    timers = [timeit.Timer(stmt, setup=setup, globals=namespace) for namespace in namespaces]
    return Benchmark(group, quantity, side, label, description, timers)


__all__ = ["BenchSettings", "Measurement", "cpu_model"]
