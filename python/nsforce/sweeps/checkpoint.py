"""Sweep checkpoints: the finished rows of a sweep, kept in its output folder as it runs.

A checkpoint folder holds ``sweep.toml`` (the sweep, written before anything runs) and
``checkpoint.jsonl``: a header line, then one JSON line per finished scenario (its index, status,
message, ``t_end_s`` and every metric), appended after each chunk and flushed to disk. Floats are
written with ``repr`` (JSON ``NaN`` for a missing value), so a row read back is the row computed,
bit for bit. A line cut short by a hard kill is dropped when the file is read (and cut off before
more rows are appended): a kill loses at most the chunk in flight.
"""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce.sweeps.spec import Sweep, load_sweep

if TYPE_CHECKING:
    import pandas as pd

SWEEP_FILE = "sweep.toml"
CHECKPOINT_FILE = "checkpoint.jsonl"
_FORMAT = "nsforce-sweep-checkpoint"
_VERSION = 1


class SweepInterrupted(KeyboardInterrupt):
    """:func:`nsforce.run_sweep` was interrupted (Ctrl-C): the rows finished so far.

    A :class:`KeyboardInterrupt`, so an interrupted sweep still stops a script or a notebook cell;
    catch it to keep what was done.

    Attributes
    ----------
    results : pandas.DataFrame
        The finished rows (the columns of a full run, indexed by scenario number).
    done, total : int
        Scenarios finished (resumed ones included) and scenarios of the sweep.
    directory : pathlib.Path or None
        The checkpoint folder (``run_sweep(..., checkpoint=DIR)``), None without one.
    """

    def __init__(
        self, results: pd.DataFrame, done: int, total: int, directory: FilePath | None
    ) -> None:
        super().__init__(f"sweep interrupted: {done} of {total} scenarios done")
        self.results = results
        self.done = done
        self.total = total
        self.directory = directory


@dataclass(frozen=True)
class Row:
    """One finished scenario as the checkpoint keeps it (``metrics``: every metric, in order)."""

    status: str
    message: str
    t_end_s: float
    metrics: tuple[float, ...]


def _header(sweep: Sweep) -> dict[str, Any]:
    return {
        "format": _FORMAT,
        "version": _VERSION,
        "scenarios": len(sweep),
        "metric_names": list(sweep.metric_names),
    }


def _same_sweep(stored: FilePath, sweep: Sweep) -> bool:
    """Whether ``stored`` (a sweep.toml) describes ``sweep``: equal once both are normalised."""
    try:
        again = load_sweep(stored)
    except (TypeError, ValueError):
        return False
    return again.to_dict() == sweep.to_dict() and again.points() == sweep.points()


def _complete_lines(path: FilePath) -> tuple[list[str], int]:
    """The lines of ``path`` that end in a newline, and the byte length they take."""
    data = path.read_bytes()
    end = data.rfind(b"\n") + 1
    return data[:end].decode("utf-8").splitlines(), end


def read_checkpoint(directory: str | os.PathLike[str], sweep: Sweep) -> dict[int, Row]:
    """The finished rows of ``sweep`` kept in ``directory``, by scenario index.

    Raises ``ValueError`` when ``directory`` holds no sweep (no ``sweep.toml``), another sweep
    than ``sweep``, or a checkpoint it cannot read. A folder with ``sweep.toml`` but no checkpoint
    yet (killed before its first chunk finished) has no rows.
    """
    folder = FilePath(directory)
    stored = folder / SWEEP_FILE
    if not stored.is_file():
        raise ValueError(f"{folder} holds no sweep to resume (no {SWEEP_FILE})")
    if not _same_sweep(stored, sweep):
        raise ValueError(
            f"{stored} is another sweep (its base, axes, metrics or combine differ); resume "
            "with the sweep file that made it, or run into a new output folder"
        )
    path = folder / CHECKPOINT_FILE
    if not path.is_file():
        return {}
    lines, _ = _complete_lines(path)
    if not lines:
        return {}
    try:
        header = json.loads(lines[0])
    except json.JSONDecodeError:
        header = None
    expected = _header(sweep)
    if header != expected:
        raise ValueError(
            f"{path} is not a checkpoint of this sweep with this version of nsforce (header "
            f"{lines[0][:200]!r})"
        )
    rows: dict[int, Row] = {}
    for number, line in enumerate(lines[1:], start=2):
        try:
            item = json.loads(line)
            index = int(item["scenario"])
            metrics = tuple(float(value) for value in item["metrics"])
            row = Row(str(item["status"]), str(item["message"]), float(item["t_end_s"]), metrics)
        except (json.JSONDecodeError, KeyError, TypeError, ValueError) as error:
            raise ValueError(f"{path}, line {number}: not a checkpoint row ({error})") from None
        if not 0 <= index < len(sweep) or len(metrics) != len(sweep.metric_names):
            raise ValueError(f"{path}, line {number}: not a row of this sweep")
        rows.setdefault(index, row)
    return rows


def unfinished(directory: str | os.PathLike[str]) -> tuple[int, int] | None:
    """``(done, total)`` when ``directory`` holds an unfinished sweep's checkpoint, else ``None``.

    Unfinished: a ``sweep.toml`` and a checkpoint whose header counts more scenarios than it has
    rows (whatever the sweep; an unreadable checkpoint counts as unfinished with 0 rows).
    """
    folder = FilePath(directory)
    path = folder / CHECKPOINT_FILE
    if not (folder / SWEEP_FILE).is_file() or not path.is_file():
        return None
    lines, _ = _complete_lines(path)
    try:
        total = int(json.loads(lines[0])["scenarios"])
    except (IndexError, json.JSONDecodeError, KeyError, TypeError, ValueError):
        return (0, 0)
    indices = set()
    for line in lines[1:]:
        try:
            indices.add(int(json.loads(line)["scenario"]))
        except (json.JSONDecodeError, KeyError, TypeError, ValueError):
            continue
    done = len(indices)
    return (done, total) if done < total else None


class Checkpoint:
    """An open checkpoint folder: :meth:`append` writes each finished chunk's rows.

    ``resume=False`` starts afresh (writes ``sweep.toml`` and an empty checkpoint, replacing any
    there); ``resume=True`` keeps the rows already there (:func:`read_checkpoint`, in
    :attr:`rows`) and appends after them.
    """

    def __init__(self, directory: str | os.PathLike[str], sweep: Sweep, resume: bool) -> None:
        self.directory = FilePath(directory)
        self.path = self.directory / CHECKPOINT_FILE
        header = json.dumps(_header(sweep)) + "\n"
        if resume:
            self.rows = read_checkpoint(self.directory, sweep)
            if self.path.is_file() and self.path.stat().st_size > 0:
                _, end = _complete_lines(self.path)
                with self.path.open("r+b") as stream:
                    stream.truncate(end)  # drop a row cut short by a kill
            if not self.path.is_file() or self.path.stat().st_size == 0:
                self.path.write_text(header, encoding="utf-8")
        else:
            self.rows = {}
            self.directory.mkdir(parents=True, exist_ok=True)
            sweep.to_toml(self.directory / SWEEP_FILE)
            self.path.write_text(header, encoding="utf-8")

    def append(self, indices: Sequence[int], part: dict[str, Any]) -> None:
        """Append the rows of a finished chunk (the columns of ``run_chunk``) and sync them."""
        with self.path.open("a", encoding="utf-8") as stream:
            stream.write(_lines(indices, part))
            stream.flush()
            os.fsync(stream.fileno())

    def rewrite(self, indices: Sequence[int], part: dict[str, Any]) -> None:
        """Replace the rows by exactly these (after an interrupt that may have cut an append).

        The new file is written beside the old one and moved over it, so a second interrupt
        leaves one or the other.
        """
        header = self.path.read_text(encoding="utf-8").split("\n", 1)[0] + "\n"
        fresh = self.path.with_name(self.path.name + ".new")
        with fresh.open("w", encoding="utf-8") as stream:
            stream.write(header + _lines(indices, part))
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(fresh, self.path)


def _lines(indices: Sequence[int], part: dict[str, Any]) -> str:
    lines = []
    for k, index in enumerate(indices):
        item = {
            "scenario": int(index),
            "status": part["status"][k],
            "message": part["message"][k],
            "t_end_s": float(part["t_end_s"][k]),
            "metrics": np.asarray(part["metrics"][k], dtype=float).tolist(),
        }
        lines.append(json.dumps(item) + "\n")
    return "".join(lines)


__all__ = [
    "CHECKPOINT_FILE",
    "SWEEP_FILE",
    "Checkpoint",
    "Row",
    "SweepInterrupted",
    "read_checkpoint",
]
