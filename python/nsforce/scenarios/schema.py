"""The scenario TOML schema (``docs/scenarios.md``): reading a file, errors naming the key.

Python checks the keys and the types of the values; the values themselves are checked by the C++
``validate`` of each struct, under the table's name (``wall.stiffness``, ``obstacles[1].radius``).
"""

from __future__ import annotations

import sys
from collections.abc import Mapping
from pathlib import Path as FilePath
from typing import Any

from nsforce.control import ControllerGains, SecondaryTask
from nsforce.environment import Obstacle, Wall
from nsforce.initial_pose import InitialPoseSettings
from nsforce.path import PathLike, SampledTrajectory, TaskPath, Waypoints
from nsforce.real_robot import Drive, ForceSensor, Friction, FrictionCompensator
from nsforce.robot import PlanarRobot

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - exercised on Python 3.10 only
    import tomli as tomllib

# ---- TOML loading with key-naming errors ----

_SCHEMA: dict[str, dict[str, str]] = {
    "robot": {
        "lengths": "vector",
        "masses": "vector",
        "com_distances": "vector",
        "inertias": "vector",
        "gravity": "vector",
        "rotor_inertia": "square",
    },
    "wall": {
        "y": "number",
        "stiffness": "number",
        "damping": "number",
        "friction": "number",
        "v_eps": "number",
    },
    "obstacle": {
        "center": "vector",
        "radius": "number",
        "stiffness": "number",
        "damping": "number",
    },
    "path": {
        "x_start": "number",
        "x_end": "number",
        "y": "number",
        "speed": "number",
        "ramp_time": "number",
        "wait": "number",
        "hold": "number",
        "force": "vector",
        "kind": "string",
    },
    "path.waypoints": {
        "kind": "string",
        "points": "matrix",
        "speed": "number",
        "ramp_time": "number",
        "wait": "number",
        "hold": "number",
        "dwell": "number",
        "force": "vector",
    },
    "path.samples": {
        "kind": "string",
        "file": "string",
        "times": "vector",
        "positions": "matrix",
        "velocities": "matrix",
        "accelerations": "matrix",
        "forces": "matrix",
        "force": "vector",
    },
    "gains": {"kp": "gain", "kv": "gain", "kf": "gain", "kn": "number"},
    "secondary": {"w_tau": "number", "w_man": "number", "k_o": "number"},
    "controller": {
        "inverse": "string",
        "null_space_law": "string",
        "posture_stiffness": "number",
        "posture_damping": "number",
        "singularity_warning": "number",
        "regularization_onset": "number",
        "max_joint_speed": "number",
    },
    "rates": {"control_rate": "number", "plant_dt": "number", "control_delay": "number"},
    "drive": {
        "gear_ratio": "joint",
        "motor_inertia": "joint",
        "stiffness": "joint",
        "damping": "joint",
        "torque_limit": "joint",
        "transmission": "string",
        "measure": "string",
    },
    "friction": {
        "coulomb": "joint",
        "viscous": "joint",
        "stribeck": "joint",
        "stribeck_velocity": "joint",
        "smoothing_velocity": "joint",
    },
    "compensator": {"coulomb": "joint", "viscous": "joint", "smoothing_velocity": "joint"},
    "sensor": {
        "noise_std": "number",
        "resolution": "number",
        "cutoff_hz": "number",
        "order": "integer",
        "seed": "integer",
    },
    "initial": {
        "seed": "vector",
        "q": "vector",
        "gain": "number",
        "tolerance": "number",
        "max_iterations": "integer",
    },
}
_TOP_LEVEL = (
    "robot",
    "controller_robot",
    "wall",
    "obstacles",
    "path",
    "gains",
    "secondary",
    "controller",
    "rates",
    "initial",
    "drive",
    "friction",
    "compensator",
    "sensor",
)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_value(key: str, kind: str, value: Any) -> Any:
    if kind == "number":
        if not _is_number(value):
            raise TypeError(f"{key} must be a number, got {value!r}")
        return float(value)  # its range is checked in C++, by the struct's validate
    if kind == "integer":
        if isinstance(value, bool) or not isinstance(value, int):
            raise TypeError(f"{key} must be an integer, got {value!r}")
        return value
    if kind == "string":
        if not isinstance(value, str):
            raise TypeError(f"{key} must be a string, got {value!r}")
        return value
    if kind == "vector":
        if not isinstance(value, list) or not all(_is_number(v) for v in value):
            raise TypeError(f"{key} must be a list of numbers, got {value!r}")
        return [float(v) for v in value]
    if kind == "joint":  # one value for every joint, or one per joint
        if _is_number(value):
            return float(value)
        if isinstance(value, list) and value and all(_is_number(v) for v in value):
            return tuple(float(v) for v in value)
        raise TypeError(f"{key} must be a number or a list of one number per joint, got {value!r}")
    if kind == "square":  # a joints x joints matrix (its size is checked with the robot)
        if not isinstance(value, list) or not all(
            isinstance(row, list) and all(_is_number(v) for v in row) for row in value
        ):
            raise TypeError(f"{key} must be a list of rows of numbers, got {value!r}")
        return [[float(v) for v in row] for row in value]
    if kind == "matrix":
        if (
            not isinstance(value, list)
            or not all(isinstance(row, list) for row in value)
            or not all(_is_number(v) for row in value for v in row)
        ):
            raise TypeError(f"{key} must be a list of [x, y] lists of numbers, got {value!r}")
        return [[float(v) for v in row] for row in value]
    if kind == "gain":
        if _is_number(value):
            return float(value)
        if isinstance(value, list) and all(_is_number(v) for v in value):
            return [float(v) for v in value]
        if (
            isinstance(value, list)
            and all(isinstance(row, list) for row in value)
            and all(_is_number(v) for row in value for v in row)
        ):
            return [[float(v) for v in row] for row in value]
        raise TypeError(f"{key} must be a number, a list of 2 or a 2x2 nested list, got {value!r}")
    raise AssertionError(kind)  # pragma: no cover


def _table(data: Mapping[str, Any], name: str, schema: str) -> dict[str, Any]:
    table = data.get(name, {})
    return _checked_table(table, name, schema)


def _checked_table(table: Any, name: str, schema: str) -> dict[str, Any]:
    if not isinstance(table, Mapping):
        raise TypeError(f"{name} must be a table, got {table!r}")
    out: dict[str, Any] = {}
    for key, value in table.items():
        if key not in _SCHEMA[schema]:
            raise ValueError(
                f"unknown key '{name}.{key}' (known: {', '.join(sorted(_SCHEMA[schema]))})"
            )
        out[key] = _check_value(f"{name}.{key}", _SCHEMA[schema][key], value)
    return out


def _named(prefix: str, build: Any) -> Any:
    """Run ``build()``; re-raise its errors with ``prefix`` when they do not name a key already."""
    try:
        return build()
    except (TypeError, ValueError) as error:
        message = str(error)
        if message.startswith(prefix):
            raise
        raise type(error)(f"{prefix}: {message}") from error


def _robot_from(table: dict[str, Any], name: str) -> PlanarRobot:
    if "lengths" not in table or "masses" not in table:
        raise ValueError(f"{name} needs the keys '{name}.lengths' and '{name}.masses'")
    return _named(
        name,
        lambda: _with_rotor_inertia(
            PlanarRobot(
                table["lengths"],
                table["masses"],
                table.get("com_distances"),
                table.get("inertias"),
                table.get("gravity", (0.0, 0.0)),
            ),
            table.get("rotor_inertia"),
        ),
    )


def _with_rotor_inertia(robot: PlanarRobot, rotor_inertia: Any) -> PlanarRobot:
    return robot if rotor_inertia is None else robot.with_rotor_inertia(rotor_inertia)


PATH_KINDS: tuple[str, ...] = ("line", "waypoints", "samples")
"""The ``path.kind`` values: the line (default), a polyline, sampled arrays."""

_SAMPLE_ARRAYS = ("times", "positions", "velocities", "accelerations", "forces")
# The columns of a samples CSV file, by array (times, then x and y of each array).
_CSV_COLUMNS = {
    "times": ("t",),
    "positions": ("x", "y"),
    "velocities": ("vx", "vy"),
    "accelerations": ("ax", "ay"),
    "forces": ("fx", "fy"),
}


def path_from_table(table: Any, base: str | FilePath | None = None) -> PathLike:
    """The path of a ``[path]`` table.

    ``kind = "line"`` (default), ``"waypoints"`` or ``"samples"``; a samples ``file`` is read
    relative to ``base`` (default: the working folder).
    """
    if not isinstance(table, Mapping):
        raise TypeError(f"path must be a table, got {table!r}")
    kind = table.get("kind", "line")
    if kind not in PATH_KINDS:
        raise ValueError(
            f"path.kind must be one of {', '.join(repr(k) for k in PATH_KINDS)}, got {kind!r}"
        )
    schema = "path" if kind == "line" else f"path.{kind}"
    values = _checked_table(table, "path", schema)
    values.pop("kind", None)
    if kind == "line":
        return _named("path", lambda: TaskPath(**values))  # type: ignore[no-any-return]
    if kind == "waypoints":
        if "points" not in values:
            raise ValueError("path needs the key 'path.points' (kind = 'waypoints')")
        return _named("path", lambda: Waypoints(**values))  # type: ignore[no-any-return]
    if "file" in values:
        given = [name for name in _SAMPLE_ARRAYS if name in values]
        if given:
            raise ValueError(
                f"path.file and path.{given[0]} are both given: the samples come from one place"
            )
        file = FilePath(values.pop("file"))
        if not file.is_absolute() and base is not None:
            file = FilePath(base) / file
        values.update(read_samples(file))
    for name in ("times", "positions"):
        if name not in values:
            raise ValueError(f"path needs the key 'path.{name}' or 'path.file' (kind = 'samples')")
    return _named("path", lambda: SampledTrajectory(**values))  # type: ignore[no-any-return]


def read_samples(file: str | FilePath) -> dict[str, Any]:
    """The arrays of a samples file.

    ``.npz`` with ``times``, ``positions`` and optionally ``velocities``, ``accelerations``,
    ``forces``; or ``.csv`` with a header row naming the columns ``t, x, y`` and optionally
    ``vx, vy``, ``ax, ay``, ``fx, fy``. Unknown names are refused (``ValueError`` naming the file).
    """
    import numpy as np

    path = FilePath(file)
    if not path.is_file():
        raise ValueError(f"path.file: cannot read samples file {str(path)!r} (no such file)")
    suffix = path.suffix.lower()
    if suffix == ".npz":
        with np.load(path, allow_pickle=False) as data:
            unknown = sorted(set(data.files) - set(_SAMPLE_ARRAYS))
            if unknown:
                raise ValueError(
                    f"path.file {str(path)!r}: unknown array {unknown[0]!r} "
                    f"(known: {', '.join(_SAMPLE_ARRAYS)})"
                )
            return {name: np.array(data[name]) for name in data.files}
    if suffix == ".csv":
        with path.open(encoding="utf-8") as stream:
            header = [name.strip() for name in stream.readline().split(",")]
        known = [column for columns in _CSV_COLUMNS.values() for column in columns]
        unknown = [name for name in header if name not in known]
        if unknown:
            raise ValueError(
                f"path.file {str(path)!r}: unknown column {unknown[0]!r} "
                f"(known: {', '.join(known)})"
            )
        table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        if table.shape[1] != len(header):
            raise ValueError(
                f"path.file {str(path)!r}: {table.shape[1]} values a row for {len(header)} columns"
            )
        out: dict[str, Any] = {}
        for name, columns in _CSV_COLUMNS.items():
            present = [column in header for column in columns]
            if any(present) and not all(present):
                raise ValueError(
                    f"path.file {str(path)!r}: columns {', '.join(columns)} come together"
                )
            if all(present):
                picked = table[:, [header.index(column) for column in columns]]
                out[name] = picked[:, 0] if name == "times" else picked
        return out
    raise ValueError(f"path.file {str(path)!r}: samples files are .npz or .csv, got {suffix!r}")


def scenario_arguments(
    data: Mapping[str, Any], base: str | FilePath | None = None
) -> dict[str, Any]:
    """The keyword arguments of ``Scenario`` from the TOML schema (a parsed file).

    Every table becomes its object (``Wall``, ``TaskPath``, ...), validated under the table's
    name; an unknown key or a value of the wrong type raises an error naming it. A samples
    path's ``file`` is relative to ``base`` (the scenario file's folder).
    """
    if not isinstance(data, Mapping):
        raise TypeError(f"a scenario must be a table, got {type(data).__name__}")
    for key in data:
        if key not in _TOP_LEVEL:
            raise ValueError(f"unknown key '{key}' (known: {', '.join(_TOP_LEVEL)})")
    kwargs: dict[str, Any] = {}
    if "robot" in data:
        kwargs["robot"] = _robot_from(_table(data, "robot", "robot"), "robot")
    if "controller_robot" in data:
        kwargs["controller_robot"] = _robot_from(
            _table(data, "controller_robot", "robot"), "controller_robot"
        )
    if "wall" in data:
        wall = _table(data, "wall", "wall")
        kwargs["wall"] = _named("wall", lambda: Wall(**wall))
    else:
        kwargs["wall"] = None
    obstacles = data.get("obstacles", [])
    if not isinstance(obstacles, list):
        raise TypeError(f"obstacles must be an array of tables, got {obstacles!r}")
    bars = []
    for index, entry in enumerate(obstacles):
        name = f"obstacles[{index}]"
        table = _checked_table(entry, name, "obstacle")
        bars.append(_named(name, lambda table=table, name=name: Obstacle(**table, _name=name)))
    kwargs["obstacles"] = tuple(bars)
    if "path" in data:
        kwargs["path"] = path_from_table(data["path"], base)
    if "gains" in data:
        gains = _table(data, "gains", "gains")
        kwargs["gains"] = _named("gains", lambda: ControllerGains(**gains))
    if "secondary" in data:
        secondary = _table(data, "secondary", "secondary")
        kwargs["secondary"] = _named("secondary", lambda: SecondaryTask(**secondary))
    controller = _table(data, "controller", "controller")
    kwargs.update(controller)
    rates = _table(data, "rates", "rates")
    kwargs.update(rates)
    for name, kind in (
        ("drive", Drive),
        ("friction", Friction),
        ("compensator", FrictionCompensator),
        ("sensor", ForceSensor),
    ):
        if name in data:
            table = _table(data, name, name)
            kwargs[name] = _named(name, lambda table=table, kind=kind: kind(**table))
    if "initial" in data:
        initial = _table(data, "initial", "initial")
        for key in ("seed", "q"):
            if key in initial:
                initial[key] = tuple(initial[key])
        kwargs["initial"] = _named("initial", lambda: InitialPoseSettings(**initial))
    return kwargs


def path_table(p: PathLike) -> dict[str, Any]:
    """The ``[path]`` table of a path (``kind`` only for the waypoints and the samples)."""
    if isinstance(p, TaskPath):
        return {
            "x_start": p.x_start,
            "x_end": p.x_end,
            "y": p.y,
            "speed": p.speed,
            "ramp_time": p.ramp_time,
            "wait": p.wait,
            "hold": p.hold,
            "force": p.force.tolist(),
        }
    if isinstance(p, Waypoints):
        return {
            "kind": "waypoints",
            "points": p.points.tolist(),
            "speed": p.speed,
            "ramp_time": p.ramp_time,
            "wait": p.wait,
            "hold": p.hold,
            "dwell": p.dwell,
            "force": p.force.tolist(),
        }
    data: dict[str, Any] = {"kind": "samples", "times": p.times.tolist()}
    for name in ("positions", "velocities", "accelerations", "forces"):
        value = getattr(p, name)
        if value is not None:
            data[name] = value.tolist()
    data["force"] = p.force.tolist()
    return data


def robot_table(robot: PlanarRobot) -> dict[str, Any]:
    """The ``[robot]`` table of a robot."""
    return {
        "lengths": robot.lengths.tolist(),
        "masses": robot.masses.tolist(),
        "com_distances": robot.com_distances.tolist(),
        "inertias": robot.inertias.tolist(),
        "gravity": robot.gravity.tolist(),
        **({"rotor_inertia": robot.rotor_inertia.tolist()} if robot.rotor_inertia.any() else {}),
    }


def read_toml(path: str | FilePath, what: str = "scenario") -> dict[str, Any]:
    """The parsed TOML file at ``path``.

    ``ValueError`` naming the file when it cannot be read (``cannot read <what> file ...``) or is
    not valid TOML.
    """
    file = FilePath(path)
    try:
        text = file.read_text(encoding="utf-8")
    except OSError as error:
        raise ValueError(f"cannot read {what} file {str(file)!r}: {error}") from error
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise ValueError(f"{file}: not valid TOML: {error}") from error


__all__ = ["PATH_KINDS", "path_from_table", "read_samples", "read_toml", "scenario_arguments"]
