"""The spatial scenario files (``kind = "spatial"``, ``docs/scenarios.md#spatial-scenario-files``).

Python checks the keys and the types of the values (errors name the key); the values themselves
are checked by the C++ ``validate`` of each struct and by :class:`SpatialScenario`.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path as FilePath
from typing import Any

from nsforce.control import SecondaryTask
from nsforce.gains import ControllerGains
from nsforce.pose_path import PosePathLike, PoseWaypoints, SampledPoseTrajectory
from nsforce.scenarios.spatial import SpatialScenario, table_gains
from nsforce.spatial_environment import Pole, Table
from nsforce.spatial_robot import SpatialRobot

_ANY = "any"  # a number, a list or a nested list (checked where it is used)
_SCHEMA: dict[str, dict[str, type | tuple[type, ...] | str]] = {
    "": {
        "kind": str,
        "task": str,
        "plant": str,
        "robot": dict,
        "table": dict,
        "poles": list,
        "path": dict,
        "gains": dict,
        "secondary": dict,
        "controller": dict,
        "rates": dict,
        "initial": dict,
    },
    "robot": {
        "model": str,
        "urdf": str,
        "tip": str,
        "base": str,
        "mjcf": str,
        "site": str,
        "gravity": list,
        "link_radii": list,
        "tip_radius": (int, float),
    },
    "table": {
        "point": list,
        "normal": list,
        "stiffness": (int, float),
        "damping": (int, float),
        "friction": (int, float),
        "v_eps": (int, float),
    },
    "pole": {
        "point": list,
        "axis": list,
        "radius": (int, float),
        "stiffness": (int, float),
        "damping": (int, float),
    },
    "path.waypoints": {
        "kind": str,
        "positions": list,
        "orientation": list,
        "orientations": list,
        "speed": (int, float),
        "angular_speed": (int, float),
        "ramp_time": (int, float),
        "wait": (int, float),
        "hold": (int, float),
        "dwell": (int, float),
        "force": list,
    },
    "path.samples": {
        "kind": str,
        "times": list,
        "positions": list,
        "orientation": list,
        "orientations": list,
        "force": list,
    },
    "gains": {"kp": _ANY, "kv": _ANY, "kf": _ANY, "kn": (int, float)},
    "secondary": {
        "w_tau": (int, float),
        "w_man": (int, float),
        "k_o": (int, float),
        "w_lim": (int, float),
    },
    "controller": {
        "inverse": str,
        "null_space_law": str,
        "posture_stiffness": (int, float),
        "posture_damping": (int, float),
        "characteristic_length": (int, float),
        "max_joint_speed": (int, float),
        "metrics_start": (int, float),
    },
    "rates": {"control_rate": (int, float), "plant_dt": (int, float)},
    "initial": {"seed": list},
}
_TYPE_NAMES = {str: "a string", dict: "a table", list: "an array", (int, float): "a number"}


def _checked(table: Any, name: str, schema: str) -> dict[str, Any]:
    """``table``'s keys and value types checked against ``_SCHEMA[schema]`` (errors name them)."""
    if not isinstance(table, Mapping):
        raise TypeError(f"{name or 'a scenario'} must be a table, got {table!r}")
    known = _SCHEMA[schema]
    prefix = f"{name}." if name else ""
    for key, value in table.items():
        if key not in known:
            raise ValueError(f"unknown key '{prefix}{key}' (known: {', '.join(sorted(known))})")
        expected = known[key]
        if expected == _ANY:
            continue
        wrong = isinstance(value, bool) or not isinstance(value, expected)  # type: ignore[arg-type]
        if wrong:
            what = _TYPE_NAMES.get(expected, str(expected))  # type: ignore[call-overload]
            raise TypeError(f"{prefix}{key} must be {what}, got {value!r}")
    return dict(table)


def _robot(table: dict[str, Any], base: FilePath | None) -> SpatialRobot:
    sources = [key for key in ("model", "urdf", "mjcf") if key in table]
    if len(sources) != 1:
        raise ValueError(
            "robot needs exactly one of 'robot.model' (\"panda\"), 'robot.urdf' (with "
            f"'robot.tip') or 'robot.mjcf' (with 'robot.site'), got {sources or 'none'}"
        )
    gravity = table.get("gravity", (0.0, 0.0, -9.81))

    def file(key: str) -> FilePath:
        path = FilePath(table[key])
        return path if path.is_absolute() or base is None else base / path

    if "model" in table:
        if table["model"] != "panda":
            raise ValueError(f'robot.model must be "panda", got {table["model"]!r}')
        return SpatialRobot.panda(gravity)
    if "urdf" in table:
        if "tip" not in table:
            raise ValueError("robot.urdf needs 'robot.tip' (the TCP frame's name)")
        return SpatialRobot.from_urdf(file("urdf"), table["tip"], table.get("base"), gravity)
    if "site" not in table:
        raise ValueError("robot.mjcf needs 'robot.site' (the TCP site's name)")
    try:
        import mujoco
    except ImportError as error:
        raise ValueError("robot.mjcf needs MuJoCo: pip install 'nsforce[mujoco]'") from error
    return SpatialRobot.from_mujoco(mujoco.MjModel.from_xml_path(str(file("mjcf"))), table["site"])


def _orientations(values: dict[str, Any]) -> Any:
    if "orientation" in values and "orientations" in values:
        raise ValueError("path.orientation and path.orientations are both given: give one")
    if "orientations" in values:
        return values.pop("orientations")
    if "orientation" in values:
        return values.pop("orientation")
    raise ValueError(
        "path needs 'path.orientation' (one 3 x 3 rotation for every pose) or 'path.orientations'"
    )


def pose_path_from_table(table: Any) -> PosePathLike:
    """The pose path of a spatial ``[path]`` table (``kind = "waypoints"`` or ``"samples"``)."""
    if not isinstance(table, Mapping):
        raise TypeError(f"path must be a table, got {table!r}")
    kind = table.get("kind", "waypoints")
    if kind not in ("waypoints", "samples"):
        raise ValueError(f'path.kind must be "waypoints" or "samples", got {kind!r}')
    values = _checked(table, "path", f"path.{kind}")
    values.pop("kind", None)
    orientations = _orientations(values)
    for key in ("positions", *(("times",) if kind == "samples" else ())):
        if key not in values:
            raise ValueError(f"path needs the key 'path.{key}' (kind = {kind!r})")
    if kind == "waypoints":
        return PoseWaypoints(orientations=orientations, **values)
    return SampledPoseTrajectory(orientations=orientations, **values)


def spatial_scenario_arguments(
    data: Mapping[str, Any], base: str | FilePath | None = None
) -> dict[str, Any]:
    """The keyword arguments of :class:`SpatialScenario` from a parsed spatial scenario file."""
    top = _checked(data, "", "")
    folder = FilePath(base) if base is not None else None
    if "path" not in top:
        raise ValueError("a spatial scenario needs a [path] table")
    kwargs: dict[str, Any] = {}
    for key in ("task", "plant"):
        if key in top:
            kwargs[key] = top[key]
    robot = _checked(top.get("robot", {"model": "panda"}), "robot", "robot")
    if not any(key in robot for key in ("model", "urdf", "mjcf")):
        robot["model"] = "panda"
    kwargs["robot"] = _robot(robot, folder)
    for key in ("link_radii", "tip_radius"):
        if key in robot:
            kwargs[key] = robot[key]
    kwargs["table"] = Table(**_checked(top["table"], "table", "table")) if "table" in top else None
    poles = []
    for index, entry in enumerate(top.get("poles", [])):
        values = _checked(entry, f"poles[{index}]", "pole")
        try:
            poles.append(Pole(**values))
        except (TypeError, ValueError) as error:
            raise type(error)(str(error).replace("pole.", f"poles[{index}].", 1)) from error
    kwargs["poles"] = tuple(poles)
    kwargs["path"] = pose_path_from_table(top["path"])
    task = kwargs.get("task", "pose")
    m = 6 if task == "pose" else 3
    if "gains" in top:
        # The keys given replace those of table_gains() (the scenario's default).
        gains = _checked(top["gains"], "gains", "gains")
        table = kwargs["table"]
        normal = table.normal if table is not None else (0.0, 0.0, 1.0)
        base = table_gains(task, normal, **({"kn": gains["kn"]} if "kn" in gains else {}))
        values = {key: gains.get(key, getattr(base, key)) for key in ("kp", "kv", "kf", "kn")}
        kwargs["gains"] = ControllerGains(**values, dim=m)
    if "secondary" in top:
        kwargs["secondary"] = SecondaryTask(
            **_checked(top["secondary"], "secondary", "secondary"), dim=m
        )
    kwargs.update(_checked(top.get("controller", {}), "controller", "controller"))
    kwargs.update(_checked(top.get("rates", {}), "rates", "rates"))
    initial = _checked(top.get("initial", {}), "initial", "initial")
    if "seed" in initial:
        kwargs["seed"] = initial["seed"]
    return kwargs


def spatial_scenario_from_dict(
    data: Mapping[str, Any], base: str | FilePath | None = None
) -> SpatialScenario:
    """A :class:`SpatialScenario` from a parsed spatial scenario file; errors name the key."""
    return SpatialScenario(**spatial_scenario_arguments(data, base))


__all__ = [
    "pose_path_from_table",
    "spatial_scenario_arguments",
    "spatial_scenario_from_dict",
]
