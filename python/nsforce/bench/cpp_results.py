"""The C++ benchmark's JSON (``nsforce_bench --json FILE``): read, validate, tabulate."""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import Any

from nsforce._tables import aligned_table, format_ns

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
        return title + "\n" + aligned_table(header, rows)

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


__all__ = ["CPP_SCHEMA_FIELDS", "CppBenchmark", "CppResults", "CppResultsError", "load_cpp_results"]
