"""No Python file repeats a C++ default or tolerance as a numeric literal.

Defaults live in one place, the C++ structs; Python reads them from default-constructed
``_core`` instances at import (``_WALL = _core.Wall()``; ``stiffness: float = _WALL.stiffness``).
This test collects every number of those default instances and scans the numeric literals of
``python/nsforce/`` (the syntax tree, so comments and strings do not count) for one equal to it.
A hit fails unless it is in the allow-list below, each entry with its reason.
"""

from __future__ import annotations

import ast
import math
import pathlib
from typing import Any

import numpy as np
from nsforce import _core

PACKAGE = pathlib.Path(__file__).resolve().parents[2] / "python" / "nsforce"

# Numbers too common to mean a default: zero and one (identities, signs, flags, indices).
TRIVIAL = {0.0, 1.0}

# (file relative to python/nsforce, value): why this literal is not a copy of the C++ default.
ALLOW: dict[tuple[str, float], str] = {
    ("robot.py", 0.5): "com_distances default l / 2: the centre of a uniform rod (physics)",
    ("robot.py", 0.25): "the paper's robot: four links of 0.25 m (paper section VII)",
    ("scenarios/model.py", 0.5): (
        "StiffContactWarning threshold on omega*dt and (b/m)*dt: a Python-only warning heuristic "
        "with no C++ counterpart"
    ),
}

# Files of the other Python areas on this branch that are being split into packages (their new
# files are scanned like every other); each is listed until it is gone.
PENDING = {"sweep.py", "bench.py", "cli.py", "plotting.py"}


def _numbers(value: Any) -> list[float]:
    if isinstance(value, bool):
        return []
    if isinstance(value, (int, float)):
        return [float(value)]
    if isinstance(value, np.ndarray) and value.dtype.kind in "iuf":
        return [float(v) for v in value.ravel()]
    return []


def cpp_defaults() -> dict[float, list[str]]:
    """Every number of the extension's default instances: value -> where it is a default."""
    instances = {
        "Wall": _core.Wall(),
        "Obstacle": _core.Obstacle(),
        "ControllerGains": _core.ControllerGains(),
        "SecondaryTask": _core.SecondaryTask(),
        "InputLimits": _core.InputLimits(),
        "ControllerOptions4": _core.ControllerOptions4(),
        "TaskPath": _core.TaskPath(),
        "SimulationSettings": _core.SimulationSettings(),
        "InitialPoseSettings": _core.InitialPoseSettings(),
    }
    found: dict[float, list[str]] = {}
    for struct, instance in instances.items():
        for name in dir(instance):
            if name.startswith("_"):
                continue
            value = getattr(instance, name)
            if callable(value):
                continue
            for number in _numbers(value):
                if math.isfinite(number) and number not in TRIVIAL:
                    found.setdefault(number, []).append(f"{struct}.{name}")
    found.setdefault(float(_core.DEFAULT_PLANT_STEP), []).append("DEFAULT_PLANT_STEP")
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


def scan() -> list[str]:
    defaults = cpp_defaults()
    hits = []
    for file in sorted(PACKAGE.rglob("*.py")):
        relative = file.relative_to(PACKAGE).as_posix()
        if relative in PENDING:
            continue
        for line, value in literals(ast.parse(file.read_text(encoding="utf-8"))):
            if value in defaults and (relative, value) not in ALLOW:
                hits.append(f"{relative}:{line}: {value!r} is the C++ default {defaults[value]}")
    return hits


def test_the_defaults_are_collected() -> None:
    defaults = cpp_defaults()
    # A few the package used to repeat: the scan must know them.
    for value in (_core.Wall().stiffness, _core.ControllerGains().kn, _core.DEFAULT_PLANT_STEP):
        assert float(value) in defaults
    assert len(defaults) >= 20


def test_the_scanner_finds_a_copied_default() -> None:
    stiffness = _core.Wall().stiffness
    tree = ast.parse(f"def f(stiffness=-{stiffness!r}, step={_core.DEFAULT_PLANT_STEP!r}): pass")
    values = {value for _, value in literals(tree)}
    assert {-stiffness, _core.DEFAULT_PLANT_STEP} <= values


def test_no_python_literal_repeats_a_cpp_default() -> None:
    hits = scan()
    assert not hits, "\n".join(hits)


def test_the_allow_list_is_used() -> None:
    defaults = cpp_defaults()
    for (relative, value), reason in ALLOW.items():
        assert reason
        assert value in defaults, f"{relative}: {value} is no longer a default; drop the entry"
        tree = ast.parse((PACKAGE / relative).read_text(encoding="utf-8"))
        assert value in {v for _, v in literals(tree)}, f"{relative}: {value} unused; drop it"
