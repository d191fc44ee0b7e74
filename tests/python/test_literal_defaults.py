"""No Python file repeats a C++ default or tolerance as a numeric literal.

Defaults live in one place, the C++ structs; Python reads them from default-constructed
``_core`` instances at import (``_WALL = _core.Wall()``; ``stiffness: float = _WALL.stiffness``).
This test collects every number of those default instances and scans ``python/nsforce/`` (the
syntax tree, so comments and strings do not count) for a numeric literal equal to one of them
where a default or a setting is written: a parameter default, a module- or class-level
assignment (constants, dataclass fields), a keyword argument named like a C++ field
(``Wall(stiffness=...)``, ``hold=...``) and the fallback of ``.get(key, fallback)``. Arithmetic and
figure styling (``x / 2.0``, ``linewidth=2.0``) are not settings and are not scanned. A hit fails
unless it is in the allow-list below, each entry with its reason.
"""

from __future__ import annotations

import ast
import math
import pathlib
from functools import partial
from typing import Any

import numpy as np
from nsforce import _core

PACKAGE = pathlib.Path(__file__).resolve().parents[2] / "python" / "nsforce"

# Numbers too common to mean a default: zero and one (identities, signs, flags, indices).
TRIVIAL = {0.0, 1.0}

# (file relative to python/nsforce, value): why this literal is not a copy of the C++ default.
ALLOW: dict[tuple[str, float | int], str] = {
    ("scenarios/variants.py", 5.0): "the paper's k_n comparison (1, 5, 20 /s): experiment values",
    ("scenarios/variants.py", 20.0): "the paper's k_n comparison (1, 5, 20 /s): experiment values",
    ("scenarios/spatial_variants.py", 20.0): "the Panda's k_n comparison: experiment values",
    ("scenarios/panda.py", 0.45): "the Panda experiment's path, x (m): its geometry",
    ("scenarios/panda.py", 0.15): "the Panda experiment's path, y ends (m): its geometry",
    ("scenarios/panda.py", 0.2): "the Panda experiment's TCP speed (m/s)",
    ("scenarios/panda.py", 0.05): "the Panda experiment's pole, y (m): its geometry",
    ("plotting/spatial.py", 0.2): "the time between the Panda's pose snapshots (s)",
    ("bench/peers.py", 0.25): (
        "the paper's arm written out for the peers (Pinocchio, MuJoCo) so that they are an "
        "independent reference, not nsforce's model read back"
    ),
    ("bench/peers.py", 0.5): "the paper's arm for the peers (as above): centre of mass mid-link",
    ("bench/inputs.py", 2.0): "the joint damping of the peers' basic OSC law, not a C++ value",
    ("bench/timing.py", 0.2): "the timing harness: minimum time per round (s)",
    ("bench/timing.py", 0.002): "the timing harness: target time of one batch (s)",
    ("sweeps/backends.py", 0.5): "the run time a sweep chunk is sized for (Ctrl-C latency, s)",
    ("bench/timing.py", 10): "the timing harness: batch sizes 1, 2, 5 times powers of 10",
    ("bench/report.py", 1000.0): "the target of the binding's own cost per step (1 us, in ns)",
    ("scenarios/real_robot_ablation.py", 0.5): "the ablation's factors on each default (0.5x)",
    ("scenarios/real_robot_ablation.py", 2.0): "the ablation's factors on each default (2x)",
    ("force_loop_stability.py", 2.0): "the wall-stiffness margin's search bound, 2**20",
}


def _numbers(value: Any) -> list[float | int]:
    """The numbers of a value, each kept as int or float: an integer literal (a count, a code, an
    index) can repeat only an integer default (hold_cycles, max_iterations), a float literal only
    a floating-point one."""
    if isinstance(value, bool):
        return []
    if isinstance(value, (int, float)):
        return [value]
    if isinstance(value, np.ndarray) and value.dtype.kind in "iu":
        return [int(v) for v in value.ravel()]
    if isinstance(value, np.ndarray) and value.dtype.kind == "f":
        return [float(v) for v in value.ravel()]
    return []


def _key(value: float | int) -> tuple[type, float]:
    return (int if isinstance(value, int) else float, float(value))


def cpp_defaults() -> dict[tuple[type, float], list[str]]:
    """Every number of the extension's default instances: value -> where it is a default."""
    instances = {
        "Wall": _core.Wall(),
        "Obstacle": _core.Obstacle(),
        "ControllerGains": _core.ControllerGains(),
        "SecondaryTask": _core.SecondaryTask(),
        "InputLimits": _core.InputLimits(),
        "ControllerOptions": _core.ControllerOptions(4),
        "TaskPath": _core.TaskPath(),
        "Waypoints": _core.Waypoints(),
        "SampledTrajectory": _core.SampledTrajectory(),
        "SimulationSettings": _core.SimulationSettings(),
        "InitialPoseSettings": _core.InitialPoseSettings(),
    }
    found: dict[tuple[type, float], list[str]] = {}
    for struct, instance in instances.items():
        for name in dir(instance):
            if name.startswith("_"):
                continue
            value = getattr(instance, name)
            if callable(value):
                continue
            for number in _numbers(value):
                if math.isfinite(number) and number not in TRIVIAL:
                    found.setdefault(_key(number), []).append(f"{struct}.{name}")
    found.setdefault(_key(float(_core.DEFAULT_PLANT_STEP)), []).append("DEFAULT_PLANT_STEP")
    return found


def literals(tree: ast.AST) -> list[tuple[int, float]]:
    """(line, value) of every int or float literal, a leading minus sign included."""
    negated: set[int] = set()
    out = []
    for node in ast.walk(tree):
        if (
            isinstance(node, ast.UnaryOp)
            and isinstance(node.op, ast.USub)
            and isinstance(node.operand, ast.Constant)
        ):
            negated.add(id(node.operand))
            out.extend((node.lineno, -v) for v in _numbers(node.operand.value))
        elif isinstance(node, ast.Constant) and id(node) not in negated:
            out.extend((node.lineno, v) for v in _numbers(node.value))
    # ast.walk visits a UnaryOp before its operand, so the set is filled in time.
    return out


def cpp_field_names() -> set[str]:
    """The field names of the extension's configuration structs (keywords that set a value)."""
    names: set[str] = set()
    for struct in (
        _core.Wall, _core.Obstacle, _core.ControllerGains, _core.SecondaryTask,
        _core.InputLimits, partial(_core.ControllerOptions, 4), _core.TaskPath, _core.Waypoints,
        _core.SampledTrajectory, _core.SimulationSettings, _core.InitialPoseSettings,
    ):  # fmt: skip
        instance = struct()
        names.update(n for n in dir(instance) if not n.startswith("_"))
    return names


def setting_expressions(tree: ast.AST, fields: set[str]) -> list[ast.AST]:
    """The expressions of ``tree`` that write a default or a setting (see the module docstring)."""
    found: list[ast.AST] = []
    bodies = [tree.body] if isinstance(tree, ast.Module) else []
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            found.extend(node.args.defaults)
            found.extend(d for d in node.args.kw_defaults if d is not None)
        elif isinstance(node, ast.ClassDef):
            bodies.append(node.body)
        elif isinstance(node, ast.Call):
            found.extend(k.value for k in node.keywords if k.arg in fields)
            function = node.func
            if (
                isinstance(function, ast.Attribute)
                and function.attr == "get"
                and len(node.args) > 1
            ):
                found.append(node.args[1])
    for body in bodies:
        for statement in body:
            if isinstance(statement, (ast.Assign, ast.AnnAssign)) and statement.value is not None:
                found.append(statement.value)
    return found


def setting_literals(tree: ast.AST, fields: set[str]) -> list[tuple[int, float]]:
    """(line, value) of the literals inside the setting expressions of ``tree``."""
    out: list[tuple[int, float]] = []
    for expression in setting_expressions(tree, fields):
        out.extend(literals(expression))
    return sorted(set(out))


def scan() -> list[str]:
    defaults = cpp_defaults()
    fields = cpp_field_names()
    hits = []
    for file in sorted(PACKAGE.rglob("*.py")):
        relative = file.relative_to(PACKAGE).as_posix()
        tree = ast.parse(file.read_text(encoding="utf-8"))
        for line, value in setting_literals(tree, fields):
            if _key(value) in defaults and (relative, value) not in ALLOW:
                where = defaults[_key(value)]
                hits.append(f"{relative}:{line}: {value!r} is the C++ default {where}")
    return hits


def test_the_defaults_are_collected() -> None:
    defaults = cpp_defaults()
    # A few the package used to repeat: the scan must know them.
    for value in (_core.Wall().stiffness, _core.ControllerGains().kn, _core.DEFAULT_PLANT_STEP):
        assert _key(float(value)) in defaults
    assert _key(_core.InitialPoseSettings().max_iterations) in defaults
    assert len(defaults) >= 20


def test_the_scanner_finds_a_copied_default() -> None:
    stiffness = _core.Wall().stiffness
    tree = ast.parse(
        f"def f(stiffness=-{stiffness!r}, step={_core.DEFAULT_PLANT_STEP!r}): pass\n"
        "LIMIT = 200.0\n"
        "class C:\n    kn: float = 5.0\n"
        "draw(Wall(damping=20.0), linewidth=2.5)\n"
        "hold = table.get('hold', 0.5)\n"
        "print(x / 2.0)\n"
    )
    values = {value for _, value in setting_literals(tree, cpp_field_names())}
    assert {-stiffness, _core.DEFAULT_PLANT_STEP, 200.0, 5.0, 20.0, 0.5} <= values
    assert not {2.5, 2.0} & values  # styling and arithmetic are not settings


def test_no_python_literal_repeats_a_cpp_default() -> None:
    hits = scan()
    assert not hits, "\n".join(hits)


def test_the_allow_list_is_used() -> None:
    defaults = cpp_defaults()
    for (relative, value), reason in ALLOW.items():
        assert reason
        assert _key(value) in defaults, f"{relative}: {value} is no longer a default; drop it"
        tree = ast.parse((PACKAGE / relative).read_text(encoding="utf-8"))
        used = {v for _, v in setting_literals(tree, cpp_field_names())}
        assert value in used, f"{relative}: {value} unused; drop it"
