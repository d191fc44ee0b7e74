"""The type stubs of the compiled module (python/nsforce/_core.pyi) match the module."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

from nsforce import _core

STUB = Path(__file__).resolve().parents[2] / "python" / "nsforce" / "_core.pyi"


def _stub_tree() -> ast.Module:
    return ast.parse(STUB.read_text(), filename=str(STUB))


def _stub_classes() -> dict[str, set[str]]:
    """Class name -> the names of its methods and properties, as the stub declares them."""
    classes = {}
    for node in _stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = set()
            for item in node.body:
                if isinstance(item, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            classes[node.name] = members
    return classes


def _module_classes() -> dict[str, set[str]]:
    classes = {}
    for name, value in vars(_core).items():
        if name.startswith("_") or not inspect.isclass(value):
            continue
        classes[name] = {
            member
            for member in vars(value)
            if not member.startswith("_") or member in {"__init__", "__call__"}
        }
    return classes


def test_stub_declares_every_class_and_function_of_the_module():
    stub_names = {
        node.name for node in _stub_tree().body if isinstance(node, (ast.ClassDef, ast.FunctionDef))
    }
    module_names = {
        name
        for name, value in vars(_core).items()
        if not name.startswith("_") and (inspect.isclass(value) or callable(value))
    }
    assert stub_names == module_names, (
        f"stale python/nsforce/_core.pyi: missing {sorted(module_names - stub_names)}, "
        f"extra {sorted(stub_names - module_names)} (regenerate it: see its header)"
    )


def test_stub_declares_every_member():
    stub = _stub_classes()
    for name, members in _module_classes().items():
        declared = stub.get(name, set())
        missing = {m for m in members if m not in declared and not m.startswith("_")}
        assert not missing, f"_core.pyi: {name} lacks {sorted(missing)} (regenerate it)"


def test_array_arguments_are_typed_as_array_like():
    text = STUB.read_text()
    assert "q: numpy.typing.ArrayLike" in text
    for argument in ("q", "dq", "tau", "measured_force"):
        assert f"{argument}: typing.Any" not in text, argument
