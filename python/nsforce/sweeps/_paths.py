"""Dotted paths into a scenario dictionary (``obstacles[0].center``): parse, read, write.

The sweep axes name the values they change this way (:class:`nsforce.sweeps.SweepAxis`).
"""

from __future__ import annotations

import copy
import re
from collections.abc import Iterator, Mapping, Sequence
from typing import Any

import numpy as np

_TOKEN = re.compile(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[[0-9]+\])*)")
_INDEX = re.compile(r"\[([0-9]+)\]")


def parse_path(name: Any) -> tuple[str | int, ...]:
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


def lookup(data: Any, path: Sequence[str | int], name: str) -> Any:
    """The value at ``path``; ``ValueError`` naming the axis ``name`` when there is none."""
    node = data
    for depth, key in enumerate(path):
        where = format_path(path[:depth]) or "the scenario"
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


def assign(data: Any, path: Sequence[str | int], value: Any) -> None:
    """Set the value at ``path`` (which exists) in place."""
    node = data
    for key in path[:-1]:
        node = node[key]
    node[path[-1]] = value


def format_path(path: Sequence[str | int]) -> str:
    """``('obstacles', 0, 'center')`` -> ``'obstacles[0].center'``."""
    text = ""
    for key in path:
        text += f"[{key}]" if isinstance(key, int) else (f".{key}" if text else key)
    return text


def plain(value: Any) -> Any:
    """Numbers, strings and nested lists of them as plain Python values (TOML-ready)."""
    if isinstance(value, (str, bool)):
        return value
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, (np.ndarray, list, tuple)):
        return [plain(v) for v in value]
    return value


def shape_of(value: Any) -> tuple[int, ...] | None:
    """The nested-list shape of a value (``()`` for a scalar); None for ragged lists."""
    if isinstance(value, list):
        shapes = {shape_of(v) for v in value}
        if len(shapes) > 1 or None in shapes:
            return None
        inner = shapes.pop() if shapes else ()
        return (len(value), *inner)
    return ()


def flatten(name: str, value: Any) -> Iterator[tuple[str, Any]]:
    """``(name[i]..., scalar)`` per entry of a nested list; ``(name, value)`` for a scalar."""
    if isinstance(value, list):
        for index, item in enumerate(value):
            yield from flatten(f"{name}[{index}]", item)
    else:
        yield name, value


def apply_point(
    base: Mapping[str, Any], paths: Sequence[Sequence[str | int]], values: Sequence[Any]
) -> dict[str, Any]:
    """A copy of ``base`` with ``values[i]`` at ``paths[i]`` (one sweep point)."""
    data = copy.deepcopy(base)
    for path, value in zip(paths, values, strict=True):
        assign(data, path, copy.deepcopy(value))
    return data


def deep_merge(base: dict[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """A copy of ``base`` with the tables of ``changes`` merged in, key by key."""
    out = copy.deepcopy(base)
    for key, value in changes.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out
