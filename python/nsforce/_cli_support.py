"""What the ``nsforce`` commands share: the program name, exit codes, errors and outputs."""

from __future__ import annotations

import csv
import json
import sys
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path as FilePath
from typing import Any, TextIO

from nsforce._tables import json_ready, markdown_table
from nsforce.run_status import status_note
from nsforce.scenarios.variants import Variant

PROG = "nsforce"
DEFAULT_RUN_OUT = "./nsforce-paper"
DEFAULT_PANDA_OUT = "./nsforce-panda"
DEFAULT_COMPARE_OUT = "./nsforce-compare"
DEFAULT_PANDA_COMPARE_OUT = "./nsforce-compare-panda"
DEFAULT_SWEEP_OUT = "./nsforce-sweep"
DEFAULT_REAL_ROBOT_OUT = "./nsforce-real-robot"
DEFAULT_REAL_ROBOT_COMPARE_OUT = "./nsforce-compare-real-robot"
EXIT_OK = 0
EXIT_DIVERGED = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as a shell reports a process stopped by Ctrl-C
EXIT_TERMINATED = 143  # 128 + SIGTERM: stopped by `kill`, a job scheduler or a container stop


class CliError(Exception):
    """A user error: printed as ``nsforce: error: <message>``, exit code 2."""


def write_metrics_json(metrics: dict[str, Any], path: FilePath) -> None:
    data = {name: json_ready(value) for name, value in metrics.items()}
    path.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8")


def progress(items: Sequence[Variant], stream: TextIO) -> Iterator[Variant]:
    """Iterate with a tqdm progress bar on ``stream`` (off when it is not a terminal)."""
    try:
        from tqdm import tqdm
    except ImportError:  # pragma: no cover - tqdm is a dependency
        yield from items
        return
    with tqdm(items, desc="variants", unit="run", file=stream, disable=None) as bar:
        for item in bar:
            bar.set_postfix_str(item.name)
            yield item


def report_status(status: str, metrics: dict[str, Any], t: Any) -> int:
    """The warning of a run that is not ``ok`` and the exit code of its status."""
    if status == "diverged":
        end = float(t[-1]) if len(t) else 0.0
        print(f"{PROG}: warning: the run diverged at t = {end:.4g} s", file=sys.stderr)
        return EXIT_DIVERGED
    if status != "ok":
        note = status_note(status, metrics)
        print(f"{PROG}: warning: the run {note} (status {status})", file=sys.stderr)
    return EXIT_OK


def write_comparison_tables(
    rows: list[dict[str, Any]], columns: Sequence[str], out: FilePath
) -> tuple[str, list[FilePath]]:
    with (out / "metrics.csv").open("w", newline="", encoding="utf-8") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(columns), extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    table = markdown_table(rows, columns)
    (out / "metrics.md").write_text(table + "\n", encoding="utf-8")
    return table, [out / "metrics.csv", out / "metrics.md"]


def report_comparison(
    table: str, results: Mapping[str, Any], written: Sequence[FilePath], out: FilePath
) -> int:
    """Print a comparison's table, warn about the runs that are not ``ok``, list the files."""
    print(table)
    not_ok = [f"{name} ({run.status})" for name, run in results.items() if run.status != "ok"]
    if not_ok:
        print(f"{PROG}: warning: not ok: {', '.join(not_ok)}", file=sys.stderr)
    print(f"wrote {len(written)} files to {out}: {', '.join(path.name for path in written)}")
    return EXIT_OK
