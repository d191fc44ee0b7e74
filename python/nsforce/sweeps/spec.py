"""Sweep specifications: axes over a base scenario, and the sweep TOML files.

A :class:`Sweep` is a base scenario plus axes; each axis is a dotted path into the scenario's TOML
schema (:meth:`Scenario.to_dict`), such as ``gains.kn``, ``obstacles[0].center``,
``wall.stiffness``, ``rates.control_rate`` or ``controller_robot.masses``, with grid values, a
range, or random samples drawn with a seed (:class:`SweepAxis`). :func:`load_sweep` reads a sweep
TOML file (the schema is in ``docs/scenarios.md``).
"""

from __future__ import annotations

import copy
import itertools
import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path as FilePath
from typing import Any

import numpy as np

from nsforce.scenarios import Scenario, load_scenario, paper_scenario
from nsforce.scenarios.panda import panda_scenario
from nsforce.scenarios.schema import read_toml
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.scenarios.spatial_schema import spatial_scenario_from_dict
from nsforce.sweeps._paths import (
    apply_point,
    deep_merge,
    flatten,
    lookup,
    parse_path,
    plain,
    shape_of,
)
from nsforce.sweeps.kinds import is_spatial, metric_names

COMBINE_MODES: tuple[str, ...] = ("grid", "zip")
DISTRIBUTIONS: tuple[str, ...] = ("uniform", "normal", "loguniform")
SCALES: tuple[str, ...] = ("linear", "log")

_AXIS_KEYS: dict[str, tuple[str, ...]] = {
    "values": ("name", "values"),
    "range": ("name", "start", "stop", "num", "scale"),
    "random": ("name", "distribution", "samples", "seed", "relative", "low", "high", "std"),
}


# ---- checks of axis specifications ----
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
        return parse_path(self.name)

    @property
    def is_random(self) -> bool:
        """True for random samples (distribution plots), False for grid values and ranges."""
        return self.kind == "random"

    def __len__(self) -> int:
        return len(self.values)

    def columns(self) -> list[str]:
        """Result-table columns of this axis: the name, or ``name[i]`` per entry of a vector."""
        return [column for column, _ in flatten(self.name, self.values[0])]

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
        path = parse_path(name)
        base_value = lookup(base, path, name)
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
        shapes = {shape_of(value) for value in values}
        if len(shapes) != 1 or None in shapes:
            raise ValueError(f"axis {name!r}: every value must have the same shape")
        clean = {key: plain(value) for key, value in spec.items()}
        return cls(name=name, values=tuple(values), kind=kind, spec=clean)


def _grid_values(name: str, values: Any) -> list[Any]:
    if isinstance(values, (str, bytes)) or not isinstance(values, (Sequence, np.ndarray)):
        raise ValueError(f"axis {name!r}: values must be a list, got {values!r}")
    if len(values) == 0:
        raise ValueError(f"axis {name!r}: values is empty; give at least one value")
    return [plain(value) for value in values]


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
    return [plain(value) for value in values]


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
    return [plain(value) for value in draws]


# ---- the sweep ----
def _base_dict(base: Any) -> dict[str, Any]:
    if base is None:
        return paper_scenario().to_dict()
    if isinstance(base, (Scenario, SpatialScenario)):
        return base.to_dict()
    if isinstance(base, (str, os.PathLike)):
        return load_scenario(base).to_dict()
    if isinstance(base, Mapping):
        if is_spatial(base):
            return spatial_scenario_from_dict(base).to_dict()
        return Scenario.from_dict(base).to_dict()
    raise TypeError(
        "base must be a Scenario or SpatialScenario, a scenario TOML file, a scenario dictionary "
        f"or None (the paper's), got {type(base).__name__}"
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
        Metric columns to keep (names of :data:`nsforce.simulation.METRIC_NAMES`, or of
        :data:`nsforce.spatial_simulation.SPATIAL_METRIC_NAMES` for a spatial base); default all.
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
        known = metric_names(data)
        if metrics is None:
            metrics = known
        if isinstance(metrics, (str, bytes)):
            raise TypeError("metrics must be a list of metric names")
        metrics = tuple(metrics)
        for metric in metrics:
            if metric not in known:
                raise ValueError(f"unknown metric {metric!r} (known: {', '.join(known)})")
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
        return apply_point(self.base, [axis.path for axis in self.axes], self.point(index))

    @property
    def is_spatial(self) -> bool:
        """Whether the base is a spatial scenario (its points are :class:`SpatialScenario`)."""
        return is_spatial(self.base)

    @property
    def metric_names(self) -> tuple[str, ...]:
        """Every metric a run of this sweep gives, in column order (planar or spatial)."""
        return metric_names(self.base)

    def scenario(self, index: int) -> Scenario | SpatialScenario:
        """The scenario of point ``index`` (may raise, e.g. :class:`~nsforce.InitialPoseError`)."""
        data = self.scenario_dict(index)
        return spatial_scenario_from_dict(data) if self.is_spatial else Scenario.from_dict(data)

    def axis_table(self) -> dict[str, list[Any]]:
        """The axis columns of the result table (vectors split into ``name[i]`` columns)."""
        table: dict[str, list[Any]] = {}
        for axis in self.axes:
            for column in axis.columns():
                table[column] = []
        for point in self.points():
            for axis, value in zip(self.axes, point, strict=True):
                for column, item in flatten(axis.name, value):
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
    elif spec == "panda":
        data = panda_scenario().to_dict()
    else:
        file = FilePath(spec)
        data = load_scenario(file if file.is_absolute() else directory / file).to_dict()
    return deep_merge(data, tables) if tables else data


def load_sweep(path: str | FilePath) -> Sweep:
    """Read a sweep TOML file.

    Schema::

        combine = "grid"                 # or "zip"
        metrics = ["obstacle_force_mean_contact_n", "null_space_error_rms"]  # default: all

        [base]                           # absent: the paper's experiment
        file = "paper"                   # "paper", "panda", or a scenario TOML (relative to
                                         # this file; a spatial one sweeps spatial scenarios)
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
    data = read_toml(file, "sweep")
    if not data.get("axes"):
        raise ValueError(
            f"{file}: the sweep has no [[axes]] (an empty sweep file would run the base scenario "
            "once; see docs/scenarios.md#sweep-files)"
        )
    try:
        return Sweep.from_dict(data, directory=file.parent)
    except (TypeError, ValueError) as error:
        raise type(error)(f"{file}: {error}") from error


__all__ = ["COMBINE_MODES", "DISTRIBUTIONS", "SCALES", "Sweep", "SweepAxis", "load_sweep"]
