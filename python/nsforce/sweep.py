"""Parameter sweeps: many closed-loop runs on a C++ thread pool or on a Dask cluster.

A :class:`Sweep` is a base scenario plus axes; each axis is a dotted path into the scenario's TOML
schema (:meth:`Scenario.to_dict`), such as ``gains.kn``, ``obstacles[0].center``,
``wall.stiffness``, ``rates.control_rate`` or ``controller_robot.masses``, with grid values, a
range, or random samples drawn with a seed. :func:`run_sweep` runs every point and returns a
pandas DataFrame with one row per scenario: the axis values, a ``status`` and the metrics.

:func:`simulate_batch` is the engine: it runs scenarios on C++ threads with the GIL released and
gives results identical, bit for bit, to :func:`nsforce.simulate` run one by one (the same compiled
loop on the same inputs; the threads share nothing mutable).

pandas (and dask.distributed for ``backend="dask"``) are optional dependencies: ``pip install
'nsforce[sweep]'``. matplotlib is imported inside the plotting functions.
"""

from __future__ import annotations

import asyncio
import concurrent.futures
import copy
import itertools
import math
import os
import re
import sys
import uuid
import warnings
from collections.abc import Callable, Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any

import numpy as np

from nsforce import _core
from nsforce.scenarios import (
    InitialPoseError,
    Scenario,
    StiffContactWarning,
    load_scenario,
    paper_scenario,
)
from nsforce.simulation import METRIC_NAMES, METRICS_START_S, SimulationResult, result_from_log

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

STATUSES: tuple[str, ...] = (
    "ok",
    "diverged",
    "initial_pose_failed",
    "invalid_scenario",
    "error",
    "worker_lost",
)
"""Values of the ``status`` column of :func:`run_sweep`.

``ok``: the run reached the end. ``diverged``: it stopped early (non-finite state or joint speed at
``max_joint_speed``); its metrics cover the samples before that. ``initial_pose_failed``: the
scenario's initial pose could not be found (:class:`~nsforce.InitialPoseError`); no run.
``invalid_scenario``: the point's scenario is invalid (for example a control period that is not a
whole multiple of the plant step); no run. ``error``: an unexpected exception in the run or its
task. ``worker_lost``: the Dask worker running the chunk died and Dask gave up retrying it. The
``message`` column says why for every status but ``ok`` (and records warnings such as
:class:`~nsforce.StiffContactWarning`).
"""
BACKENDS: tuple[str, ...] = ("threads", "dask")
COMBINE_MODES: tuple[str, ...] = ("grid", "zip")
DISTRIBUTIONS: tuple[str, ...] = ("uniform", "normal", "loguniform")
SCALES: tuple[str, ...] = ("linear", "log")

if tuple(_core.BATCH_METRIC_NAMES) != METRIC_NAMES:  # pragma: no cover - a build mismatch
    raise ImportError("nsforce._core.BATCH_METRIC_NAMES does not match nsforce.simulation")

_BATCH_OK, _BATCH_DIVERGED, _BATCH_FAILED = 0, 1, 2
_AXIS_KEYS: dict[str, tuple[str, ...]] = {
    "values": ("name", "values"),
    "range": ("name", "start", "stop", "num", "scale"),
    "random": ("name", "distribution", "samples", "seed", "relative", "low", "high", "std"),
}
_TOKEN = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)")
_INDEX = re.compile(r"\[([0-9]+)\]")


# ---- the batch engine ----
def default_threads() -> int:
    """The cores this process may use (``os.sched_getaffinity``, else ``os.cpu_count()``)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


def _thread_count(threads: int | None, name: str = "threads") -> int:
    if threads is None:
        return default_threads()
    if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) or threads < 1:
        raise ValueError(f"{name} must be a positive integer or None, got {threads!r}")
    return int(threads)


def _jobs_for(scenarios: Sequence[Scenario]) -> Any:
    """A compiled job list for scenarios of one joint count (controllers and plants are fresh)."""
    dof = scenarios[0].dof
    jobs = getattr(_core, f"BatchJobs{dof}")()
    for scenario in scenarios:
        jobs.add(
            scenario.controller()._core,
            scenario.plant()._core,
            scenario.path._to_core(),
            scenario.initial_q,
            np.zeros(dof),
            scenario.duration,
            scenario.control_decimation,
            scenario.max_joint_speed,
            scenario.control_period,
            METRICS_START_S,
        )
    return jobs


def _by_dof(scenarios: Sequence[Scenario]) -> dict[int, list[int]]:
    groups: dict[int, list[int]] = {}
    for index, scenario in enumerate(scenarios):
        groups.setdefault(scenario.dof, []).append(index)
    return groups


def _metrics_dict(row: np.ndarray) -> dict[str, Any]:
    metrics: dict[str, Any] = {
        name: float(value) for name, value in zip(METRIC_NAMES, row, strict=True)
    }
    metrics["stable"] = bool(row[METRIC_NAMES.index("stable")] != 0.0)
    return metrics


def simulate_batch(
    scenarios: Iterable[Scenario], threads: int | None = None
) -> list[SimulationResult]:
    """Run many scenarios on C++ threads (the GIL is released) and return their results.

    Each result equals ``nf.simulate(scenario)`` bit for bit, whatever ``threads`` is: every job
    runs the same compiled closed loop on its own fresh controller and plant, and the threads share
    nothing mutable (work is handed out one scenario at a time through an atomic counter).

    Parameters
    ----------
    scenarios : iterable of Scenario
        Any mix of joint counts.
    threads : int, optional
        Worker threads; default all cores (:func:`default_threads`).

    Returns
    -------
    list of SimulationResult
        In the order of ``scenarios``. Every full log is kept (about 0.4 MB per default-length
        scenario); for large sweeps use :func:`run_sweep`, which keeps the metrics only.
    """
    scenarios = list(scenarios)
    for index, scenario in enumerate(scenarios):
        if not isinstance(scenario, Scenario):
            raise TypeError(
                f"scenarios[{index}] must be a nsforce.Scenario, got {type(scenario).__name__}"
            )
    count = _thread_count(threads)
    results: list[SimulationResult | None] = [None] * len(scenarios)
    for indices in _by_dof(scenarios).values():
        group = [scenarios[i] for i in indices]
        out = _jobs_for(group).run(count, True)
        status, metrics, errors = out.status, out.metrics, out.errors
        for k, index in enumerate(indices):
            if status[k] == _BATCH_FAILED:
                raise RuntimeError(f"scenarios[{index}]: the run failed: {errors[k]}")
            results[index] = result_from_log(group[k], out.log(k), _metrics_dict(metrics[k]))
    return [result for result in results if result is not None]


def simulate_batch_metrics(
    scenarios: Iterable[Scenario], threads: int | None = None
) -> dict[str, np.ndarray]:
    """The metrics-only fast path of :func:`simulate_batch`: no logs are kept.

    Each thread reuses one log buffer, so memory stays flat however many scenarios there are.
    The numbers equal ``nf.simulate(scenario).metrics()`` bit for bit.

    Returns
    -------
    dict of ndarray, each (K,)
        ``status`` (``"ok"`` or ``"diverged"``), ``t_end_s`` (time of the last sample, s) and
        one array per name of :data:`nsforce.simulation.METRIC_NAMES` (``stable`` as bool).
    """
    scenarios = list(scenarios)
    for index, scenario in enumerate(scenarios):
        if not isinstance(scenario, Scenario):
            raise TypeError(
                f"scenarios[{index}] must be a nsforce.Scenario, got {type(scenario).__name__}"
            )
    count = _thread_count(threads)
    size = len(scenarios)
    metrics = np.full((size, len(METRIC_NAMES)), np.nan)
    t_end = np.full(size, np.nan)
    status = np.full(size, "ok", dtype=object)
    for indices in _by_dof(scenarios).values():
        out = _jobs_for([scenarios[i] for i in indices]).run(count, False)
        codes, errors = out.status, out.errors
        for k, index in enumerate(indices):
            if codes[k] == _BATCH_FAILED:
                raise RuntimeError(f"scenarios[{index}]: the run failed: {errors[k]}")
            status[index] = "diverged" if codes[k] == _BATCH_DIVERGED else "ok"
        metrics[indices] = out.metrics
        t_end[indices] = out.end_time
    columns: dict[str, np.ndarray] = {"status": status.astype(str), "t_end_s": t_end}
    for number, name in enumerate(METRIC_NAMES):
        column = metrics[:, number]
        columns[name] = column != 0.0 if name == "stable" else column
    return columns


# ---- axes ----
def _parse_path(name: Any) -> tuple[str | int, ...]:
    """``'obstacles[0].center'`` -> ``('obstacles', 0, 'center')``."""
    if not isinstance(name, str) or not name:
        raise ValueError(f"an axis name must be a dotted scenario path, got {name!r}")
    path: list[str | int] = []
    for part in name.split("."):
        match = _TOKEN.fullmatch(part)
        if match is None:
            raise ValueError(
                f"axis name {name!r} is not a dotted scenario path such as 'gains.kn' or "
                "'obstacles[0].center'"
            )
        path.append(match.group(1))
        path.extend(int(index) for index in _INDEX.findall(match.group(2)))
    return tuple(path)


def _lookup(data: Any, path: Sequence[str | int], name: str) -> Any:
    node = data
    for depth, key in enumerate(path):
        where = _format_path(path[:depth]) or "the scenario"
        if isinstance(key, str):
            if not isinstance(node, Mapping) or key not in node:
                known = ", ".join(sorted(node)) if isinstance(node, Mapping) else "none"
                raise ValueError(
                    f"unknown axis name {name!r}: {where} has no key {key!r} (known: {known})"
                )
        elif not isinstance(node, list) or key >= len(node):
            size = len(node) if isinstance(node, list) else 0
            raise ValueError(
                f"unknown axis name {name!r}: {where} has no entry [{key}] ({size} "
                f"{'entry' if size == 1 else 'entries'})"
            )
        node = node[key]
    if isinstance(node, Mapping):
        raise ValueError(
            f"unknown axis name {name!r}: it names a table, not a value (keys: "
            f"{', '.join(sorted(node))})"
        )
    return node


def _assign(data: Any, path: Sequence[str | int], value: Any) -> None:
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def _format_path(path: Sequence[str | int]) -> str:
    text = ""
    for key in path:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else key)
    return text


def _plain(value: Any) -> Any:
    """Numbers, strings and nested lists of them as plain Python values (TOML-ready)."""
    if isinstance(value, (str, bool)):
        return value
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (np.ndarray, list, tuple)):
        return [_plain(v) for v in value]
    return value


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float, np.integer, np.floating)) and not isinstance(
        value, (bool, np.bool_)
    )


def _numeric_array(name: str, key: str, value: Any) -> np.ndarray:
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"axis {name!r}: {key} must be a number or a list of numbers") from None
    if isinstance(value, (str, bool)) or not np.all(np.isfinite(array)):
        raise ValueError(f"axis {name!r}: {key} must be finite numbers, got {value!r}")
    return array


def _shape_of(value: Any) -> tuple[int, ...] | None:
    """The nested-list shape of a value (``()`` for a scalar); None for ragged lists."""
    if isinstance(value, list):
        shapes = {_shape_of(v) for v in value}
        if len(shapes) > 1 or None in shapes:
            return None
        inner = shapes.pop() if shapes else ()
        return (len(value), *inner)
    return ()


def _flatten(name: str, value: Any) -> Iterator[tuple[str, Any]]:
    if isinstance(value, list):
        for index, item in enumerate(value):
            yield from _flatten(f"{name}[{index}]", item)
    else:
        yield name, value


def _positive_int(name: str, key: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise ValueError(f"axis {name!r}: {key} must be a positive integer, got {value!r}")
    if value < 1:
        what = "empty range" if key == "num" else f"{key} must be a positive integer"
        raise ValueError(f"axis {name!r}: {what} ({key} = {value}); give {key} >= 1")
    return int(value)


def _finite(name: str, key: str, value: Any, *, positive: bool = False) -> float:
    if not _is_number(value) or not math.isfinite(float(value)):
        raise ValueError(f"axis {name!r}: {key} must be a finite number, got {value!r}")
    if positive and not float(value) > 0.0:
        raise ValueError(f"axis {name!r}: {key} must be positive, got {value!r}")
    return float(value)


@dataclass(frozen=True)
class SweepAxis:
    """One axis of a sweep: a dotted scenario path and the values it takes.

    Build axes with :meth:`from_spec` (or let :class:`Sweep` do it from dictionaries):

    - grid values: ``{"name": "gains.kn", "values": [1, 5, 20]}``;
    - a range: ``{"name": "wall.stiffness", "start": 1e3, "stop": 1e5, "num": 9, "scale": "log"}``
      (``scale`` ``"linear"`` by default; ``start``/``stop`` may be vectors for a vector value,
      e.g. to move a bar along a line);
    - random samples: ``{"name": "controller_robot.masses", "distribution": "uniform",
      "relative": 0.1, "samples": 100, "seed": 1}`` draws every entry independently as
      ``base * (1 + U(-0.1, 0.1))`` (a +-10 % model error). ``"uniform"`` also takes absolute
      ``low``/``high``; ``"normal"`` takes ``relative`` (``base * (1 + N(0, r))``) or ``std``
      (``base + N(0, std)``); ``"loguniform"`` takes ``low``/``high`` > 0. ``seed`` defaults to 0,
      so a sweep is always reproducible; two random axes of the same shape and seed draw the same
      factors (sweep ``robot.masses`` and ``robot.inertias`` with one seed to scale both alike).

    Attributes
    ----------
    name : str
        The dotted path, e.g. ``"obstacles[0].center"`` or ``"obstacles[0].center[0]"``.
    values : tuple
        One scenario value per point (numbers, strings or nested lists).
    kind : {"values", "range", "random"}
    spec : dict
        The specification the axis was built from (TOML-ready).
    """

    name: str
    values: tuple[Any, ...]
    kind: str = "values"
    spec: dict[str, Any] = field(default_factory=dict, compare=False, repr=False)

    @property
    def path(self) -> tuple[str | int, ...]:
        """The parsed path (keys and list indices)."""
        return _parse_path(self.name)

    @property
    def is_random(self) -> bool:
        """True for random samples (distribution plots), False for grid values and ranges."""
        return self.kind == "random"

    def __len__(self) -> int:
        return len(self.values)

    def columns(self) -> list[str]:
        """Result-table columns of this axis: the name, or ``name[i]`` per entry of a vector."""
        return [column for column, _ in _flatten(self.name, self.values[0])]

    @classmethod
    def from_spec(cls, spec: Mapping[str, Any] | SweepAxis, base: Mapping[str, Any]) -> SweepAxis:
        """An axis from its specification, checked against the base scenario's dictionary.

        Raises ``ValueError`` naming the axis for an unknown name, an unknown key, an empty list
        or range, a non-positive sample count, or an unknown distribution.
        """
        if isinstance(spec, SweepAxis):
            spec = spec.spec or {"name": spec.name, "values": list(spec.values)}
        if not isinstance(spec, Mapping):
            raise TypeError(f"an axis must be a table (mapping), got {type(spec).__name__}")
        name = spec.get("name")
        path = _parse_path(name)
        base_value = _lookup(base, path, name)
        kinds = [
            kind
            for kind, marker in (("values", "values"), ("range", "num"), ("random", "samples"))
            if marker in spec
        ]
        if "distribution" in spec and "random" not in kinds:
            kinds.append("random")
        if ("start" in spec or "stop" in spec) and "range" not in kinds:
            kinds.append("range")
        if len(kinds) != 1:
            raise ValueError(
                f"axis {name!r}: give exactly one of 'values' (grid), 'start'/'stop'/'num' "
                "(range) or 'distribution'/'samples' (random samples)"
            )
        kind = kinds[0]
        for key in spec:
            if key not in _AXIS_KEYS[kind]:
                raise ValueError(
                    f"axis {name!r}: unknown key {key!r} for {kind} axes (known: "
                    f"{', '.join(_AXIS_KEYS[kind])})"
                )
        if kind == "values":
            values = _grid_values(name, spec["values"])
        elif kind == "range":
            values = _range_values(name, spec)
        else:
            values = _random_values(name, spec, base_value)
        shapes = {_shape_of(value) for value in values}
        if len(shapes) != 1 or None in shapes:
            raise ValueError(f"axis {name!r}: every value must have the same shape")
        clean = {key: _plain(value) for key, value in spec.items()}
        return cls(name=name, values=tuple(values), kind=kind, spec=clean)


def _grid_values(name: str, values: Any) -> list[Any]:
    if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
        raise ValueError(f"axis {name!r}: values must be a list, got {values!r}")
    if len(values) == 0:
        raise ValueError(f"axis {name!r}: values is empty; give at least one value")
    return [_plain(value) for value in values]


def _range_values(name: str, spec: Mapping[str, Any]) -> list[Any]:
    for key in ("start", "stop", "num"):
        if key not in spec:
            raise ValueError(f"axis {name!r}: a range needs 'start', 'stop' and 'num'")
    num = _positive_int(name, "num", spec["num"])
    start = _numeric_array(name, "start", spec["start"])
    stop = _numeric_array(name, "stop", spec["stop"])
    if start.shape != stop.shape:
        raise ValueError(f"axis {name!r}: start and stop must have the same shape")
    scale = spec.get("scale", "linear")
    if scale not in SCALES:
        raise ValueError(f"axis {name!r}: scale must be one of {SCALES}, got {scale!r}")
    if scale == "log":
        if not (np.all(start > 0.0) and np.all(stop > 0.0)):
            raise ValueError(f"axis {name!r}: a log range needs positive start and stop")
        values = np.geomspace(start, stop, num)
    else:
        values = np.linspace(start, stop, num)
    return [_plain(value) for value in values]


def _random_values(name: str, spec: Mapping[str, Any], base_value: Any) -> list[Any]:
    if "samples" not in spec:
        raise ValueError(f"axis {name!r}: random samples need 'samples' (a positive integer)")
    samples = _positive_int(name, "samples", spec["samples"])
    distribution = spec.get("distribution")
    if distribution not in DISTRIBUTIONS:
        raise ValueError(
            f"axis {name!r}: distribution must be one of {DISTRIBUTIONS}, got {distribution!r}"
        )
    seed = spec.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ValueError(f"axis {name!r}: seed must be a non-negative integer, got {seed!r}")
    base = _numeric_array(name, "the base value", base_value)
    rng = np.random.default_rng(int(seed))
    shape = (samples, *base.shape)
    given = {key for key in ("relative", "low", "high", "std") if key in spec}
    allowed = {
        "uniform": ({"relative"}, {"low", "high"}),
        "normal": ({"relative"}, {"std"}),
        "loguniform": ({"low", "high"},),
    }[distribution]
    if given not in allowed:
        options = " or ".join("/".join(sorted(option)) for option in allowed)
        raise ValueError(f"axis {name!r}: the {distribution} distribution needs {options}")
    if "relative" in given:
        relative = _finite(name, "relative", spec["relative"])
        if relative < 0.0:
            raise ValueError(f"axis {name!r}: relative must be at least 0, got {relative!r}")
        if distribution == "uniform":
            draws = base * (1.0 + rng.uniform(-relative, relative, shape))
        else:
            draws = base * (1.0 + rng.normal(0.0, relative, shape))
    elif "std" in given:
        std = _finite(name, "std", spec["std"])
        if std < 0.0:
            raise ValueError(f"axis {name!r}: std must be at least 0, got {std!r}")
        draws = base + rng.normal(0.0, std, shape)
    else:
        positive = distribution == "loguniform"
        low = _finite(name, "low", spec["low"], positive=positive)
        high = _finite(name, "high", spec["high"], positive=positive)
        if high < low:
            raise ValueError(f"axis {name!r}: low must be at most high, got {low} > {high}")
        if positive:
            draws = np.exp(rng.uniform(math.log(low), math.log(high), shape))
        else:
            draws = rng.uniform(low, high, shape)
    return [_plain(value) for value in draws]


# ---- the sweep ----
def _deep_merge(base: dict[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(base)
    for key, value in changes.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), dict):
            out[key] = _deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def _base_dict(base: Any) -> dict[str, Any]:
    if base is None:
        return paper_scenario().to_dict()
    if isinstance(base, Scenario):
        return base.to_dict()
    if isinstance(base, (str, os.PathLike)):
        return load_scenario(base).to_dict()
    if isinstance(base, Mapping):
        return Scenario.from_dict(base).to_dict()
    raise TypeError(
        "base must be a Scenario, a scenario TOML file, a scenario dictionary or None (the "
        f"paper's), got {type(base).__name__}"
    )


class Sweep:
    """A parameter sweep: a base scenario, axes, the metrics to keep, and how axes combine.

    Parameters
    ----------
    base : Scenario, str or path-like, mapping, or None
        The scenario every point starts from: a :class:`~nsforce.Scenario`, a scenario TOML
        file, a scenario dictionary (the TOML schema) or ``None`` for the paper's experiment.
    axes : sequence of mapping or SweepAxis
        Axis specifications (see :class:`SweepAxis`); each names a dotted path of the base
        scenario's dictionary (:meth:`Scenario.to_dict`). A ``controller_robot.*`` axis on a
        base without a controller model starts from a copy of the plant's robot, so it sweeps
        the model error (a ``robot.*`` axis changes the plant, and with it the exact model).
        Sweeping ``robot`` masses leaves the inertias as written in the base (they are explicit
        in the schema).
    metrics : sequence of str, optional
        Metric columns to keep (names of :data:`nsforce.simulation.METRIC_NAMES`); default all.
    combine : {"grid", "zip"}
        ``"grid"``: every combination of the axes (the first axis varies slowest); ``"zip"``: the
        axes advance together and must have the same length.

    Raises ``ValueError`` naming the axis or metric for an unknown axis name or metric, an empty
    range or value list, a non-positive sample count, or axes that overlap.
    """

    def __init__(
        self,
        base: Any = None,
        axes: Sequence[Mapping[str, Any] | SweepAxis] = (),
        metrics: Sequence[str] | None = None,
        combine: str = "grid",
    ) -> None:
        data = _base_dict(base)
        if isinstance(axes, (Mapping, str, bytes)):
            raise TypeError("axes must be a list of axis tables")
        specs = list(axes)
        names = [spec.name if isinstance(spec, SweepAxis) else _spec_name(spec) for spec in specs]
        if any(str(name).startswith("controller_robot") for name in names):
            data.setdefault("controller_robot", copy.deepcopy(data["robot"]))
        self.base: dict[str, Any] = data
        self.axes: tuple[SweepAxis, ...] = tuple(SweepAxis.from_spec(spec, data) for spec in specs)
        _check_overlaps(self.axes)
        if combine not in COMBINE_MODES:
            raise ValueError(f"combine must be one of {COMBINE_MODES}, got {combine!r}")
        self.combine = combine
        if combine == "zip" and len({len(axis) for axis in self.axes}) > 1:
            lengths = ", ".join(f"{axis.name}: {len(axis)}" for axis in self.axes)
            raise ValueError(f"combine = 'zip' needs axes of equal length, got {lengths}")
        if metrics is None:
            metrics = METRIC_NAMES
        if isinstance(metrics, (str, bytes)):
            raise TypeError("metrics must be a list of metric names")
        metrics = tuple(metrics)
        for metric in metrics:
            if metric not in METRIC_NAMES:
                raise ValueError(f"unknown metric {metric!r} (known: {', '.join(METRIC_NAMES)})")
        if len(set(metrics)) != len(metrics):
            raise ValueError(f"metrics are listed twice: {list(metrics)}")
        self.metrics: tuple[str, ...] = metrics

    # ---- points ----
    def __len__(self) -> int:
        if not self.axes:
            return 1
        if self.combine == "zip":
            return len(self.axes[0])
        return math.prod(len(axis) for axis in self.axes)

    def __repr__(self) -> str:
        axes = ", ".join(f"{axis.name} ({axis.kind}, {len(axis)})" for axis in self.axes)
        return f"Sweep({len(self)} scenarios, {self.combine}: {axes or 'no axes'})"

    @property
    def axis_names(self) -> tuple[str, ...]:
        """The axes' dotted paths."""
        return tuple(axis.name for axis in self.axes)

    def points(self) -> list[tuple[Any, ...]]:
        """Every point: one tuple of axis values per scenario, in row order."""
        if not self.axes:
            return [()]
        if self.combine == "zip":
            return list(zip(*(axis.values for axis in self.axes), strict=True))
        return list(itertools.product(*(axis.values for axis in self.axes)))

    def point(self, index: int) -> tuple[Any, ...]:
        """The axis values of point ``index`` (row ``index`` of the result table)."""
        size = len(self)
        if isinstance(index, bool) or not isinstance(index, (int, np.integer)):
            raise TypeError(f"index must be an integer, got {index!r}")
        if not -size <= index < size:
            raise IndexError(f"index {index} out of range for a sweep of {size} scenarios")
        index = int(index) % size
        if self.combine == "zip":
            return tuple(axis.values[index] for axis in self.axes)
        values = []
        for axis in reversed(self.axes):  # the last axis varies fastest
            index, position = divmod(index, len(axis))
            values.append(axis.values[position])
        return tuple(reversed(values))

    def scenario_dict(self, index: int) -> dict[str, Any]:
        """The scenario dictionary of point ``index``."""
        return _apply(self.base, [axis.path for axis in self.axes], self.point(index))

    def scenario(self, index: int) -> Scenario:
        """The scenario of point ``index`` (may raise, e.g. :class:`~nsforce.InitialPoseError`)."""
        return Scenario.from_dict(self.scenario_dict(index))

    def axis_table(self) -> dict[str, list[Any]]:
        """The axis columns of the result table (vectors split into ``name[i]`` columns)."""
        table: dict[str, list[Any]] = {}
        for axis in self.axes:
            for column in axis.columns():
                table[column] = []
        for point in self.points():
            for axis, value in zip(self.axes, point, strict=True):
                for column, item in _flatten(axis.name, value):
                    table[column].append(item)
        return table

    # ---- files ----
    def to_dict(self) -> dict[str, Any]:
        """The sweep as a plain dictionary (the sweep TOML schema, with the base inline)."""
        return {
            "combine": self.combine,
            "metrics": list(self.metrics),
            "base": copy.deepcopy(self.base),
            "axes": [copy.deepcopy(axis.spec) for axis in self.axes],
        }

    def to_toml(self, path: str | FilePath) -> None:
        """Write the sweep as a TOML file (:func:`load_sweep` reads it back)."""
        import tomli_w

        FilePath(path).write_text(tomli_w.dumps(self.to_dict()), encoding="utf-8")

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], directory: str | FilePath = ".") -> Sweep:
        """A sweep from the sweep TOML schema (see :func:`load_sweep`)."""
        if not isinstance(data, Mapping):
            raise TypeError(f"a sweep must be a table, got {type(data).__name__}")
        for key in data:
            if key not in ("base", "axes", "metrics", "combine"):
                raise ValueError(f"unknown key {key!r} (known: base, axes, metrics, combine)")
        axes = data.get("axes", [])
        if not isinstance(axes, list):
            raise TypeError("axes must be an array of tables ([[axes]])")
        return cls(
            base=_toml_base(data.get("base"), FilePath(directory)),
            axes=axes,
            metrics=data.get("metrics"),
            combine=data.get("combine", "grid"),
        )


def _spec_name(spec: Any) -> Any:
    return spec.get("name") if isinstance(spec, Mapping) else None


def _check_overlaps(axes: Sequence[SweepAxis]) -> None:
    for first, second in itertools.combinations(axes, 2):
        a, b = first.path, second.path
        if a[: len(b)] == b or b[: len(a)] == a:
            raise ValueError(f"axes {first.name!r} and {second.name!r} set the same value")


def _toml_base(base: Any, directory: FilePath) -> Any:
    if base is None:
        return None
    if not isinstance(base, Mapping):
        raise TypeError(f"base must be a table, got {base!r}")
    tables = {key: value for key, value in base.items() if key != "file"}
    if "file" not in base:
        return dict(tables)
    spec = base["file"]
    if not isinstance(spec, str):
        raise TypeError(f"base.file must be a string, got {spec!r}")
    if spec == "paper":
        data = paper_scenario().to_dict()
    else:
        file = FilePath(spec)
        data = load_scenario(file if file.is_absolute() else directory / file).to_dict()
    return _deep_merge(data, tables) if tables else data


def load_sweep(path: str | FilePath) -> Sweep:
    """Read a sweep TOML file.

    Schema::

        combine = "grid"                 # or "zip"
        metrics = ["obstacle_force_mean_contact_n", "null_space_error_rms"]  # default: all

        [base]                           # absent: the paper's experiment
        file = "paper"                   # "paper", or a scenario TOML (relative to this file)
        [base.gains]                     # inline scenario tables, merged over the file
        kn = 5.0                         # (without 'file' they are the whole scenario)

        [[axes]]
        name = "gains.kn"
        start = 0.5
        stop = 50.0
        num = 12
        scale = "log"

        [[axes]]
        name = "controller_robot.masses"
        distribution = "uniform"
        relative = 0.1
        samples = 100
        seed = 1

    Errors name the file and the offending key or axis.
    """
    file = FilePath(path)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as error:
        raise ValueError(f"cannot read sweep file {str(file)!r}: {error}") from error
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{file}: not valid TOML: {error}") from error
    try:
        return Sweep.from_dict(data, directory=file.parent)
    except (TypeError, ValueError) as error:
        raise type(error)(f"{file}: {error}") from error


def _apply(
    base: Mapping[str, Any], paths: Sequence[Sequence[str | int]], values: Sequence[Any]
) -> dict[str, Any]:
    data = copy.deepcopy(base)
    for path, value in zip(paths, values, strict=True):
        _assign(data, path, copy.deepcopy(value))
    return data


# ---- running chunks (threads and Dask tasks share this code) ----
@dataclass
class _Prepared:
    """A chunk whose scenarios are built: compiled job lists and the rows that did not build."""

    size: int
    status: list[str]
    message: list[str]
    groups: list[tuple[list[int], Any]]


def _build(data: Mapping[str, Any]) -> tuple[Scenario | None, str, str]:
    """``(scenario or None, status, message)``; warnings go into the message, not to the user."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            scenario: Scenario | None = Scenario.from_dict(data)
            status = "ok"
            problem = ""
        except InitialPoseError as error:
            scenario, status, problem = None, "initial_pose_failed", str(error)
        except (TypeError, ValueError) as error:
            scenario, status, problem = None, "invalid_scenario", str(error)
    notes = [problem] if problem else []
    notes += [f"{w.category.__name__}: {w.message}" for w in caught]
    return scenario, status, "; ".join(notes)


def _prepare(
    base: Mapping[str, Any], paths: Sequence[Sequence[str | int]], points: Sequence[Any]
) -> _Prepared:
    """Build each point's scenario (initial pose included) and its compiled job."""
    size = len(points)
    status = ["ok"] * size
    message = [""] * size
    built: list[tuple[int, Scenario]] = []
    for row, values in enumerate(points):
        scenario, status[row], message[row] = _build(_apply(base, paths, values))
        if scenario is not None:
            built.append((row, scenario))
    groups: list[tuple[list[int], Any]] = []
    scenarios = [scenario for _, scenario in built]
    for indices in _by_dof(scenarios).values():
        rows = [built[i][0] for i in indices]
        groups.append((rows, _jobs_for([scenarios[i] for i in indices])))
    return _Prepared(size, status, message, groups)


def _execute(prepared: _Prepared, threads: int) -> dict[str, Any]:
    """Run a prepared chunk (metrics only) and return its columns."""
    metrics = np.full((prepared.size, len(METRIC_NAMES)), np.nan)
    t_end = np.full(prepared.size, np.nan)
    status = list(prepared.status)
    message = list(prepared.message)
    for rows, jobs in prepared.groups:
        out = jobs.run(threads, False)
        codes, values, ends, errors = out.status, out.metrics, out.end_time, out.errors
        for k, row in enumerate(rows):
            if codes[k] == _BATCH_FAILED:
                status[row], message[row] = "error", errors[k]
                continue
            metrics[row] = values[k]
            t_end[row] = ends[k]
            if codes[k] == _BATCH_DIVERGED:
                status[row] = "diverged"
                note = f"diverged at t = {ends[k]:.6g} s"
                message[row] = f"{note}; {message[row]}" if message[row] else note
    return {"status": status, "message": message, "t_end_s": t_end, "metrics": metrics}


def run_chunk(
    base: Mapping[str, Any],
    paths: Sequence[Sequence[str | int]],
    points: Sequence[Any],
    threads: int = 1,
) -> dict[str, Any]:
    """Run one chunk of sweep points: the unit of work of a Dask task.

    Builds each point's scenario and runs the chunk on ``threads`` C++ threads (1 in a Dask
    worker, so a worker process uses one core). Never raises for a bad point: its status says
    what happened. Returns the columns ``status``, ``message``, ``t_end_s`` (K,) and ``metrics``
    (K, 11) in the order of :data:`nsforce.simulation.METRIC_NAMES`.
    """
    return _execute(_prepare(base, paths, points), threads)


def _lost(size: int, status: str, reason: str) -> dict[str, Any]:
    return {
        "status": [status] * size,
        "message": [reason] * size,
        "t_end_s": np.full(size, np.nan),
        "metrics": np.full((size, len(METRIC_NAMES)), np.nan),
    }


def _chunks(size: int, chunk_size: int) -> list[range]:
    return [range(start, min(start + chunk_size, size)) for start in range(0, size, chunk_size)]


def _chunk_size(chunk_size: int | None, default: int) -> int:
    if chunk_size is None:
        return max(1, default)
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, (int, np.integer)):
        raise ValueError(f"chunk_size must be a positive integer or None, got {chunk_size!r}")
    if chunk_size < 1:
        raise ValueError(f"chunk_size must be a positive integer or None, got {chunk_size!r}")
    return int(chunk_size)


class _Progress:
    """Progress reporting: nothing, a tqdm bar on stderr, or a callback ``f(done, total)``."""

    def __init__(self, progress: bool | Callable[[int, int], Any], total: int) -> None:
        self.total = total
        self.done = 0
        self._callback: Callable[[int, int], Any] | None = None
        self._bar: Any = None
        if callable(progress):
            self._callback = progress
        elif progress:
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc="sweep", unit="run", file=sys.stderr, disable=None)

    def update(self, count: int) -> None:
        self.done += count
        if self._bar is not None:
            self._bar.update(count)
        if self._callback is not None:
            self._callback(self.done, self.total)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


def _run_threads(
    sweep: Sweep, points: list[Any], threads: int, chunk_size: int, report: _Progress
) -> Iterator[tuple[range, dict[str, Any]]]:
    """Chunks on the C++ pool; the next chunk's scenarios are built while the current one runs."""
    paths = [axis.path for axis in sweep.axes]
    chunks = _chunks(len(points), chunk_size)
    with concurrent.futures.ThreadPoolExecutor(max_workers=1) as executor:
        pending: tuple[range, concurrent.futures.Future[dict[str, Any]]] | None = None
        for chunk in chunks:
            prepared = _prepare(sweep.base, paths, [points[i] for i in chunk])
            if pending is not None:
                yield pending[0], pending[1].result()
                report.update(len(pending[0]))
            pending = (chunk, executor.submit(_execute, prepared, threads))
        if pending is not None:
            yield pending[0], pending[1].result()
            report.update(len(pending[0]))


def _is_worker_loss(error: BaseException) -> bool:
    from distributed.comm.core import CommClosedError
    from distributed.scheduler import KilledWorker

    return isinstance(
        error,
        (
            KilledWorker,
            CommClosedError,
            asyncio.CancelledError,
            concurrent.futures.CancelledError,
        ),
    )


def _run_dask(
    sweep: Sweep,
    points: list[Any],
    dask_workers: int | None,
    scheduler: Any,
    chunk_size: int | None,
    report: _Progress,
) -> Iterator[tuple[range, dict[str, Any]]]:
    """Chunks as Dask tasks (each runs the C++ batch on one thread)."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as error:
        raise ImportError(
            "backend='dask' needs dask.distributed: pip install 'nsforce[sweep]'"
        ) from error
    from contextlib import ExitStack

    paths = [list(axis.path) for axis in sweep.axes]
    with ExitStack() as stack:
        if scheduler is None:
            workers = _thread_count(dask_workers, "dask_workers")
            cluster = stack.enter_context(
                LocalCluster(
                    n_workers=workers,
                    threads_per_worker=1,
                    processes=True,
                    host="127.0.0.1",
                    dashboard_address=None,
                )
            )
            client = stack.enter_context(Client(cluster))
        elif isinstance(scheduler, Client):
            client = scheduler
        else:
            client = stack.enter_context(Client(scheduler))
        workers = max(1, len(client.scheduler_info().get("workers", {})))
        size = _chunk_size(chunk_size, min(64, math.ceil(len(points) / (16 * workers))))
        chunks = _chunks(len(points), size)
        token = uuid.uuid4().hex[:12]
        futures = {}
        for number, chunk in enumerate(chunks):
            future = client.submit(
                run_chunk,
                sweep.base,
                paths,
                [points[i] for i in chunk],
                1,
                key=f"nsforce-sweep-{token}-{number}",
                pure=False,
                retries=1,
            )
            futures[future.key] = (chunk, future)
        for future in as_completed([future for _, future in futures.values()]):
            chunk = futures[future.key][0]
            try:
                part = future.result()
            except (Exception, asyncio.CancelledError) as error:
                status = "worker_lost" if _is_worker_loss(error) else "error"
                part = _lost(len(chunk), status, f"{type(error).__name__}: {error}")
            finally:
                future.release()
            yield chunk, part
            report.update(len(chunk))


def _as_sweep(sweep: Any) -> Sweep:
    if isinstance(sweep, Sweep):
        return sweep
    if isinstance(sweep, (str, os.PathLike)):
        return load_sweep(sweep)
    if isinstance(sweep, Mapping):
        return Sweep.from_dict(sweep)
    raise TypeError(
        f"sweep must be a Sweep, a sweep TOML file or a mapping, got {type(sweep).__name__}"
    )


def run_sweep(
    sweep: Sweep | str | os.PathLike[str] | Mapping[str, Any],
    backend: str = "threads",
    threads: int | None = None,
    dask_workers: int | None = None,
    scheduler: Any = None,
    chunk_size: int | None = None,
    progress: bool | Callable[[int, int], Any] = False,
) -> pd.DataFrame:
    """Run every scenario of a sweep and gather one table.

    Parameters
    ----------
    sweep : Sweep, path or mapping
        A :class:`Sweep`, a sweep TOML file (:func:`load_sweep`) or its dictionary.
    backend : {"threads", "dask"}
        ``"threads"``: the C++ thread pool of this process (the GIL is released; scenarios are
        built in chunks, the next chunk while the current one runs). ``"dask"``: chunks of
        scenarios as tasks on a dask.distributed cluster; each task builds its scenarios and runs
        them on one C++ thread, so a worker process uses one core.
    threads : int, optional
        Threads of the ``"threads"`` backend; default all cores.
    dask_workers : int, optional
        Worker processes of the embedded ``LocalCluster`` (one thread each, on 127.0.0.1 only);
        default all cores. Not with ``scheduler``.
    scheduler : str or distributed.Client or cluster, optional
        A running cluster instead of the embedded one: a scheduler address
        (``"tcp://10.0.0.5:8786"``), a ``distributed.Client`` (left open) or a cluster object.
        Its workers need nsforce installed.
    chunk_size : int, optional
        Scenarios per chunk (per Dask task). Default: about 25 chunks for threads; for Dask, 16
        chunks per worker, at most 64 scenarios each.
    progress : bool or callable, optional
        ``True``: a tqdm bar on stderr; a callable gets ``(done, total)`` after each chunk.

    Returns
    -------
    pandas.DataFrame
        One row per scenario, indexed ``0..len(sweep)-1`` (index name ``scenario``), in point
        order: the axis columns (a vector value split into ``name[i]``), ``status`` (one of
        :data:`STATUSES`), the kept metrics (partial for ``diverged``, NaN for rows without a run;
        ``stable`` is a nullable boolean), ``t_end_s`` (time of the last sample) and ``message``.
        A failed or diverged run is a row, never an exception: a chunk whose Dask worker died is
        retried by Dask (``distributed.scheduler.allowed-failures`` times), and if it still fails
        its rows are ``worker_lost``. A single :class:`~nsforce.StiffContactWarning` summarises the
        points whose contacts are too stiff for their plant step.
    """
    try:
        import pandas as pd
    except ImportError as error:  # pragma: no cover - pandas is in the sweep extra
        raise ImportError("run_sweep needs pandas: pip install 'nsforce[sweep]'") from error
    sweep = _as_sweep(sweep)
    if backend not in BACKENDS:
        raise ValueError(f"backend must be one of {BACKENDS}, got {backend!r}")
    if backend == "threads" and (dask_workers is not None or scheduler is not None):
        raise ValueError("dask_workers and scheduler are options of backend='dask'")
    if backend == "dask" and threads is not None:
        raise ValueError("threads is an option of backend='threads' (Dask workers use one each)")
    if dask_workers is not None and scheduler is not None:
        raise ValueError("give dask_workers (embedded LocalCluster) or scheduler, not both")
    points = sweep.points()
    total = len(points)
    status: list[str] = [""] * total
    message: list[str] = [""] * total
    t_end = np.full(total, np.nan)
    metrics = np.full((total, len(METRIC_NAMES)), np.nan)
    report = _Progress(progress, total)
    try:
        if backend == "threads":
            count = _thread_count(threads)
            size = _chunk_size(chunk_size, max(4 * count, min(256, math.ceil(total / 25))))
            parts = _run_threads(sweep, points, count, size, report)
        else:
            if dask_workers is not None:
                _thread_count(dask_workers, "dask_workers")
            parts = _run_dask(sweep, points, dask_workers, scheduler, chunk_size, report)
        for chunk, part in parts:
            for k, row in enumerate(chunk):
                status[row] = part["status"][k]
                message[row] = part["message"][k]
            t_end[chunk.start : chunk.stop] = part["t_end_s"]
            metrics[chunk.start : chunk.stop] = part["metrics"]
    finally:
        report.close()
    columns: dict[str, Any] = dict(sweep.axis_table())
    columns["status"] = status
    for metric in sweep.metrics:
        values = metrics[:, METRIC_NAMES.index(metric)]
        if metric == "stable":
            columns[metric] = pd.array(
                [None if np.isnan(v) else bool(v) for v in values], dtype="boolean"
            )
        else:
            columns[metric] = values
    columns["t_end_s"] = t_end
    columns["message"] = message
    frame = pd.DataFrame(columns, index=pd.RangeIndex(total, name="scenario"))
    stiff = sum(StiffContactWarning.__name__ in text for text in message)
    if stiff:
        warnings.warn(
            f"{stiff} of {total} sweep scenarios have a contact too stiff for their plant_dt "
            "(see the message column)",
            StiffContactWarning,
            stacklevel=2,
        )
    return frame


def save_results(frame: pd.DataFrame, directory: str | FilePath, name: str = "results") -> list:
    """Write ``name.csv`` and, when pyarrow is importable, ``name.parquet``; return the paths."""
    out = FilePath(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = [out / f"{name}.csv"]
    frame.to_csv(written[0])
    try:
        import pyarrow  # noqa: F401
    except ImportError:
        return written
    written.append(out / f"{name}.parquet")
    frame.to_parquet(written[-1])
    return written


def status_counts(frame: pd.DataFrame) -> dict[str, int]:
    """Rows per status, in the order of :data:`STATUSES` (statuses with rows only)."""
    counts = frame["status"].value_counts()
    return {status: int(counts[status]) for status in STATUSES if status in counts}


# ---- plots ----
_LABELS: dict[str, str] = {
    "obstacle_force_mean_contact_n": "sustained bar force (N)",
    "obstacle_force_peak_n": "peak bar force (N)",
    "null_space_error_rms": "null-space error RMS (rad/s)",
    "tangential_error_max_mm": "path error max (mm)",
    "tangential_error_rms_mm": "path error RMS (mm)",
    "force_error_max_n": "force error max (N)",
    "force_error_rms_n": "force error RMS (N)",
    "contact_time_s": "bar contact time (s)",
    "wall_contact_lost_s": "wall contact lost (s)",
    "min_manipulability": "min manipulability (m$^2$)",
}
_AXIS_LABELS: dict[str, str] = {
    "gains.kn": "$k_n$ (1/s)",
    "wall.stiffness": "$k_w$ (N/m)",
    "rates.control_rate": "control rate (Hz)",
}
DISTRIBUTION_METRICS: tuple[str, ...] = (
    "obstacle_force_mean_contact_n",
    "null_space_error_rms",
    "tangential_error_max_mm",
    "force_error_max_n",
    "obstacle_force_peak_n",
    "tangential_error_rms_mm",
)
HEATMAP_METRICS: tuple[str, ...] = (
    "obstacle_force_mean_contact_n",
    "null_space_error_rms",
    "tangential_error_max_mm",
    "force_error_max_n",
)


def _new_figure(figsize: tuple[float, float]) -> Figure:
    from nsforce.plotting import _new_figure as new_figure

    return new_figure(figsize, layout="constrained")


def _label(metric: str) -> str:
    return _LABELS.get(metric, metric)


def _axis_label(name: str) -> str:
    return _AXIS_LABELS.get(name, name)


def _log_scale(values: np.ndarray) -> bool:
    values = values[np.isfinite(values)]
    return values.size > 1 and bool(np.all(values > 0.0)) and values.max() / values.min() >= 20.0


def _summary(frame: pd.DataFrame) -> str:
    counts = status_counts(frame)
    return ", ".join(f"{count} {status}" for status, count in counts.items())


def plot_tradeoff(frame: pd.DataFrame, axis: str = "gains.kn") -> Figure:
    """The null-space damping trade-off: sustained bar force against null-space tracking error.

    Main panel: ``obstacle_force_mean_contact_n`` against ``null_space_error_rms``, one point per
    value of ``axis`` (coloured by it, joined in its order); side panels: the path error and the
    force error (max solid, RMS dashed) against ``axis``. Rows that are not ``ok`` are left out.
    Other axes are shown as separate curves (up to 6 combinations of at most 2 columns), else as
    the median over them with 5-95 % bars (always for random vector axes). Needs the columns
    ``axis``, ``obstacle_force_mean_contact_n`` and ``null_space_error_rms``.
    """
    from matplotlib import colormaps
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import LogNorm, Normalize

    for column in (axis, "obstacle_force_mean_contact_n", "null_space_error_rms"):
        if column not in frame.columns:
            raise ValueError(f"plot_tradeoff needs the column {column!r}")
    ok = frame[frame["status"] == "ok"]
    others = [c for c in _axis_columns(frame) if c != axis]
    figure = _new_figure((12.8, 4.4))
    grid = figure.add_gridspec(1, 3, width_ratios=(1.6, 1.0, 1.0))
    main = figure.add_subplot(grid[0, 0])
    sides = {
        "path": (figure.add_subplot(grid[0, 1]), "tangential_error", "path error (mm)"),
        "force": (figure.add_subplot(grid[0, 2]), "force_error", "force error (N)"),
    }
    log = _log_scale(frame[axis].to_numpy(dtype=float))
    values = ok[axis].to_numpy(dtype=float)
    values = values[np.isfinite(values)]
    low, high = (values.min(), values.max()) if values.size else (1.0, 10.0)
    if high <= low:
        high = low * 1.01 + 1e-12 if low > 0 else low + 1.0
    norm = LogNorm(low, high) if log and low > 0 else Normalize(low, high)
    cmap = colormaps["viridis"]
    groups = _curve_groups(ok, axis, others)
    colors = colormaps["tab10"].colors
    for number, (label, curve, q05, q95) in enumerate(groups):
        x = curve["null_space_error_rms"].to_numpy()
        y = curve["obstacle_force_mean_contact_n"].to_numpy()
        keys = curve[axis].to_numpy(dtype=float)
        line = colors[number % len(colors)] if len(groups) > 1 else "0.55"
        main.plot(x, y, color=line, linewidth=1.2, zorder=1, label=label or None)
        main.scatter(x, y, c=keys, cmap=cmap, norm=norm, s=36, zorder=2, edgecolors="k")
        if q05 is not None and q95 is not None:
            main.errorbar(
                x,
                y,
                xerr=_bars(x, q05["null_space_error_rms"], q95["null_space_error_rms"]),
                yerr=_bars(
                    y, q05["obstacle_force_mean_contact_n"], q95["obstacle_force_mean_contact_n"]
                ),
                fmt="none",
                ecolor="0.75",
                zorder=0,
            )
        if number == 0:
            _annotate(main, x, y, keys)
        for ax, prefix, _ in sides.values():
            for suffix, style in (("max", "-"), ("rms", "--")):
                metric = f"{prefix}_{suffix}_{'mm' if prefix.startswith('t') else 'n'}"
                if metric not in curve.columns:
                    continue
                ax.plot(
                    keys,
                    curve[metric].to_numpy(),
                    linestyle=style,
                    marker="o",
                    markersize=3,
                    color=colors[number % len(colors)] if len(groups) > 1 else None,
                    label=("max" if suffix == "max" else "RMS") if number == 0 else None,
                )
                if q05 is not None and q95 is not None and suffix == "max":
                    ax.fill_between(keys, q05[metric], q95[metric], alpha=0.2, linewidth=0)
    main.margins(x=0.08, y=0.06)
    figure.colorbar(ScalarMappable(norm=norm, cmap=cmap), ax=main, label=_axis_label(axis))
    main.set_xlabel(_label("null_space_error_rms") + " (worse tracking ->)")
    main.set_ylabel(_label("obstacle_force_mean_contact_n"))
    main.set_title("bar force vs null-space tracking")
    if any(label for label, *_ in groups):
        main.legend(fontsize="x-small")
    for ax, _, ylabel in sides.values():
        ax.set_xlabel(_axis_label(axis))
        ax.set_ylabel(ylabel)
        ax.set_title(ylabel.split(" (")[0])
        if log:
            ax.set_xscale("log")
        ax.grid(True, alpha=0.3)
        if ax.lines:
            ax.legend(fontsize="small")
    main.grid(True, alpha=0.3)
    figure.suptitle(f"{_axis_label(axis)} trade-off ({_summary(frame)})")
    return figure


def _bars(center: np.ndarray, low: Any, high: Any) -> np.ndarray:
    """Asymmetric error bars from quantiles (never negative)."""
    low, high = np.asarray(low, dtype=float), np.asarray(high, dtype=float)
    return np.vstack([np.maximum(center - low, 0.0), np.maximum(high - center, 0.0)])


def _axis_columns(frame: pd.DataFrame) -> list[str]:
    end = list(frame.columns).index("status")
    return list(frame.columns[:end])


_Curve = tuple[str, "pd.DataFrame", "pd.DataFrame | None", "pd.DataFrame | None"]


def _curve_groups(ok: pd.DataFrame, axis: str, others: Sequence[str]) -> list[_Curve]:
    """``(label, curve, q05, q95)`` per curve, each sorted by ``axis``."""
    if not others:
        return [("", ok.sort_values(axis), None, None)]
    combos = ok.groupby(list(others), sort=True)
    if (
        len(others) <= 2
        and combos.ngroups <= 6
        and all(len(group) == ok[axis].nunique() for _, group in combos)
    ):
        out: list[_Curve] = []
        for key, group in combos:
            keys = key if isinstance(key, tuple) else (key,)
            label = ", ".join(f"{c} = {_short(v)}" for c, v in zip(others, keys, strict=True))
            out.append((label, group.sort_values(axis), None, None))
        return out
    numeric = [c for c in ok.select_dtypes("number").columns if c != axis]
    grouped = ok[numeric].groupby(ok[axis], sort=True)
    median, q05, q95 = (
        table.reset_index()
        for table in (grouped.median(), grouped.quantile(0.05), grouped.quantile(0.95))
    )
    return [("median over the other axes, bars 5-95 %", median, q05, q95)]


def _short(value: Any) -> str:
    return f"{value:.3g}" if isinstance(value, (float, np.floating)) else str(value)


def _annotate(ax: Axes, x: np.ndarray, y: np.ndarray, keys: np.ndarray) -> None:
    step = max(1, len(keys) // 6)
    for i in range(0, len(keys), step):
        ax.annotate(
            _short(keys[i]), (x[i], y[i]), textcoords="offset points", xytext=(5, 5), fontsize=7
        )


def plot_heatmap(
    frame: pd.DataFrame, x: str, y: str, metrics: Sequence[str] = HEATMAP_METRICS
) -> Figure:
    """Heat maps of ``metrics`` over two axes (one panel each); not-``ok`` cells are grey.

    Further axes are reduced to their median per cell. The cells are laid out by value order (tick
    labels give the values), so log and irregular grids show evenly.
    """
    from matplotlib import colormaps

    metrics = [m for m in metrics if m in frame.columns]
    if not metrics:
        raise ValueError("plot_heatmap: none of the metrics is in the table")
    for column in (x, y):
        if column not in frame.columns:
            raise ValueError(f"plot_heatmap needs the column {column!r}")
    xs = np.sort(frame[x].unique())
    ys = np.sort(frame[y].unique())
    columns = 2 if len(metrics) > 1 else 1
    rows = math.ceil(len(metrics) / columns)
    figure = _new_figure((5.2 * columns, 4.0 * rows))
    masked = frame.copy()
    masked.loc[masked["status"] != "ok", metrics] = np.nan
    cmap = colormaps["magma"].with_extremes(bad="0.8")
    for number, metric in enumerate(metrics):
        ax = figure.add_subplot(rows, columns, number + 1)
        table = masked.pivot_table(
            index=y, columns=x, values=metric, aggfunc="median", dropna=False
        )
        table = table.reindex(index=ys, columns=xs)
        data = np.ma.masked_invalid(table.to_numpy(dtype=float))
        mesh = ax.pcolormesh(data, cmap=cmap, shading="flat")
        figure.colorbar(mesh, ax=ax, label=_label(metric))
        if data.size <= 144:
            for (i, j), value in np.ndenumerate(data.filled(np.nan)):
                if np.isfinite(value):
                    ax.text(
                        j + 0.5,
                        i + 0.5,
                        f"{value:.3g}",
                        ha="center",
                        va="center",
                        fontsize=6,
                        color="k" if mesh.norm(value) > 0.6 else "w",
                    )
        _ticks(ax.set_xticks, ax.set_xticklabels, xs)
        _ticks(ax.set_yticks, ax.set_yticklabels, ys)
        ax.set_xlabel(_axis_label(x))
        ax.set_ylabel(_axis_label(y))
        ax.set_title(_label(metric))
    figure.suptitle(f"{_axis_label(y)} x {_axis_label(x)} ({_summary(frame)}; grey: no ok run)")
    return figure


def _ticks(set_ticks: Callable[..., Any], set_labels: Callable[..., Any], values: Any) -> None:
    step = max(1, math.ceil(len(values) / 10))
    positions = np.arange(0, len(values), step)
    set_ticks(positions + 0.5)
    set_labels([_short(values[i]) for i in positions], fontsize=7)


def plot_distributions(
    frame: pd.DataFrame, metrics: Sequence[str] = DISTRIBUTION_METRICS, by: str | None = None
) -> Figure:
    """The distribution of ``metrics`` over the ``ok`` runs (random-parameter sweeps).

    Without ``by``: one histogram per metric, with the median (solid) and the 5 % and 95 %
    quantiles (dotted). With ``by`` (a grid-axis column, at most 12 values): per metric, one box
    per value of ``by`` (median, quartiles, whiskers to the 5 % and 95 % quantiles) over the runs
    drawn as points, so tunings whose spreads lie far apart stay readable.
    """
    from matplotlib.ticker import MaxNLocator

    metrics = [m for m in metrics if m in frame.columns]
    if not metrics:
        raise ValueError("plot_distributions: none of the metrics is in the table")
    ok = frame[frame["status"] == "ok"]
    keys = None
    if by is not None:
        keys = np.sort(ok[by].unique())
        if len(keys) > 12:
            raise ValueError(f"plot_distributions: {by!r} has {len(keys)} values (at most 12)")
    columns = 3 if len(metrics) > 4 else 2 if len(metrics) > 1 else 1
    rows = math.ceil(len(metrics) / columns)
    figure = _new_figure((4.2 * columns, 3.3 * rows))
    rng = np.random.default_rng(0)  # jitter of the points only
    for number, metric in enumerate(metrics):
        ax = figure.add_subplot(rows, columns, number + 1)
        ax.grid(True, alpha=0.3)
        if keys is None:
            values = ok[metric].to_numpy(dtype=float)
            values = values[np.isfinite(values)]
            if values.size:
                bins = np.histogram_bin_edges(values, bins="auto")
                if not 12 <= len(bins) - 1 <= 40:
                    bins = np.linspace(bins[0], bins[-1], min(41, max(13, len(bins))))
                ax.hist(values, bins=bins, alpha=0.7)
                ax.axvline(float(np.median(values)), color="k", linewidth=1.0)
                for q in np.quantile(values, (0.05, 0.95)):
                    ax.axvline(float(q), color="k", linestyle=":", linewidth=1.0)
            ax.set_xlabel(_label(metric))
            ax.set_ylabel("runs")
            ax.yaxis.set_major_locator(MaxNLocator(integer=True))
            continue
        data = []
        for key in keys:
            values = ok.loc[ok[by] == key, metric].to_numpy(dtype=float)
            data.append(values[np.isfinite(values)])
        positions = np.arange(len(keys))
        for position, values in zip(positions, data, strict=True):
            jitter = rng.uniform(-0.18, 0.18, values.size)
            ax.plot(position + jitter, values, ".", color="tab:blue", alpha=0.35, markersize=3)
        ax.boxplot(
            data,
            positions=positions,
            widths=0.5,
            whis=(5, 95),
            showfliers=False,
            medianprops={"color": "k"},
        )
        ax.set_xticks(positions, [_short(key) for key in keys])
        ax.set_xlabel(_axis_label(by))
        ax.set_ylabel(_label(metric))
    note = (
        "median solid, 5 % / 95 % dotted"
        if keys is None
        else "boxes: quartiles, whiskers 5-95 %, points: runs"
    )
    figure.suptitle(f"distribution over the random parameters ({_summary(frame)}; {note})")
    return figure


def save_sweep_plots(frame: pd.DataFrame, sweep: Sweep, directory: str | FilePath) -> list:
    """The plots that suit the sweep's axes; returns the paths written.

    ``tradeoff_kn.png`` when ``gains.kn`` is an axis; ``heatmap_<x>_<y>.png`` over the first two
    scalar grid axes when there are two or more; ``distributions.png`` when an axis is random
    (grouped by the grid axis when there is exactly one with at most 12 values).
    """
    from nsforce.plotting import save_figure

    out = FilePath(directory)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    if not (frame["status"] == "ok").any():
        return written
    grid = [a.name for a in sweep.axes if not a.is_random and a.columns() == [a.name]]
    grid = [name for name in grid if _is_numeric_column(frame, name)]
    names = {axis.name for axis in sweep.axes}
    if "gains.kn" in names and {"obstacle_force_mean_contact_n", "null_space_error_rms"} <= set(
        frame.columns
    ):
        written.append(save_figure(plot_tradeoff(frame, "gains.kn"), out / "tradeoff_kn.png"))
    if len(grid) >= 2 and any(m in frame.columns for m in HEATMAP_METRICS):
        x, y = grid[0], grid[1]
        name = f"heatmap_{_file_part(x)}_{_file_part(y)}.png"
        written.append(save_figure(plot_heatmap(frame, x, y), out / name))
    if any(axis.is_random for axis in sweep.axes) and any(
        m in frame.columns for m in DISTRIBUTION_METRICS
    ):
        by = grid[0] if len(grid) == 1 and frame[grid[0]].nunique() <= 12 else None
        written.append(save_figure(plot_distributions(frame, by=by), out / "distributions.png"))
    return written


def _is_numeric_column(frame: pd.DataFrame, column: str) -> bool:
    import pandas as pd

    return bool(pd.api.types.is_numeric_dtype(frame[column]))


def _file_part(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_")


__all__ = [
    "BACKENDS",
    "COMBINE_MODES",
    "DISTRIBUTIONS",
    "STATUSES",
    "Sweep",
    "SweepAxis",
    "default_threads",
    "load_sweep",
    "plot_distributions",
    "plot_heatmap",
    "plot_tradeoff",
    "run_chunk",
    "run_sweep",
    "save_results",
    "save_sweep_plots",
    "simulate_batch",
    "simulate_batch_metrics",
    "status_counts",
]
