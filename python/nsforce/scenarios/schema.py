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
from nsforce.path import TaskPath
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
    "rates": {"control_rate": "number", "plant_dt": "number"},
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
        lambda: PlanarRobot(
            table["lengths"],
            table["masses"],
            table.get("com_distances"),
            table.get("inertias"),
            table.get("gravity", (0.0, 0.0)),
        ),
    )


def scenario_arguments(data: Mapping[str, Any]) -> dict[str, Any]:
    """The keyword arguments of ``Scenario`` from the TOML schema (a parsed file).

    Every table becomes its object (``Wall``, ``TaskPath``, ...), validated under the table's
    name; an unknown key or a value of the wrong type raises an error naming it.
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
        path = _table(data, "path", "path")
        kwargs["path"] = _named("path", lambda: TaskPath(**path))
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
    if "initial" in data:
        initial = _table(data, "initial", "initial")
        for key in ("seed", "q"):
            if key in initial:
                initial[key] = tuple(initial[key])
        kwargs["initial"] = _named("initial", lambda: InitialPoseSettings(**initial))
    return kwargs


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


__all__ = ["read_toml", "scenario_arguments"]
