"""The README's snippets, as written: every Python block runs, every TOML block loads, and every
C++ block builds against an nsforce installed with the README's commands and runs with exit code 0.

The C++ route is the README's, with nothing added: the install command (`cmake -S . -B build
-DCMAKE_INSTALL_PREFIX=$HOME/.local && cmake --install build`) with `$HOME` a temporary directory
and `build` a temporary build directory, then the consumer's `CMakeLists.txt` block and its
configure-and-build command (`-DCMAKE_PREFIX_PATH=$HOME/.local`, no Eigen prefix), per snippet.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

try:
    import tomllib
except ModuleNotFoundError:  # Python 3.10
    import tomli as tomllib

import nsforce as nf

ROOT = Path(__file__).resolve().parents[2]
README = (ROOT / "README.md").read_text(encoding="utf-8")
BLOCK = re.compile(r"^```(\w*)\n(.*?)^```$", re.MULTILINE | re.DOTALL)
TIMEOUT_S = 900


def _blocks(language: str) -> list[str]:
    return [body for lang, body in BLOCK.findall(README) if lang == language]


def _one_line_command(starts: str) -> str:
    """The README's bash line that starts with ``starts`` (exactly one such line)."""
    lines = [
        line.strip()
        for body in _blocks("bash")
        for line in body.splitlines()
        if line.strip().startswith(starts)
    ]
    assert len(lines) == 1, f"expected one README command starting {starts!r}, got {lines}"
    return lines[0]


def _shell(command: str, cwd: Path, home: Path) -> subprocess.CompletedProcess[str]:
    environment = {**os.environ, "HOME": str(home)}
    # The README's `cmake` is the one on PATH; the test extra's PyPI copy when there is none.
    try:
        import cmake

        environment["PATH"] = f"{os.environ.get('PATH', '')}{os.pathsep}{cmake.CMAKE_BIN_DIR}"
    except ImportError:  # pragma: no cover - the test extra installs cmake
        pass
    ran = subprocess.run(
        command,
        shell=True,
        cwd=cwd,
        env=environment,
        capture_output=True,
        text=True,
        timeout=TIMEOUT_S,
        check=False,
    )
    assert ran.returncode == 0, f"$ {command}\n{ran.stdout}\n{ran.stderr}"
    return ran


# ---- Python and TOML ---------------------------------------------------------------------------


PYTHON_BLOCKS = _blocks("python")


def test_the_readme_has_python_cpp_and_toml_snippets():
    assert len(PYTHON_BLOCKS) >= 2
    assert len(_blocks("cpp")) >= 2
    assert len(_blocks("toml")) >= 2


@pytest.mark.parametrize("index", range(len(PYTHON_BLOCKS)))
def test_python_snippet_runs(index, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    namespace: dict[str, object] = {"__name__": "__readme__"}
    exec(compile(PYTHON_BLOCKS[index], f"README.md python block {index}", "exec"), namespace)


def test_toml_snippets_load(tmp_path):
    scenario_blocks = [b for b in _blocks("toml") if "[[axes]]" not in b]
    sweep_blocks = [b for b in _blocks("toml") if "[[axes]]" in b]
    assert scenario_blocks
    assert sweep_blocks
    for block in scenario_blocks:
        scenario = nf.Scenario.from_dict(tomllib.loads(block))
        assert scenario.initial_q.shape == (scenario.dof,)
    for block in sweep_blocks:
        file = tmp_path / "sweep.toml"
        file.write_text(block, encoding="utf-8")
        sweep = nf.load_sweep(file)
        assert len(sweep) > 1


# ---- C++ --------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def installed_home(tmp_path_factory) -> Path:
    """``$HOME`` after the README's install command (nsforce in ``$HOME/.local``)."""
    if not any(shutil.which(c) for c in (os.environ.get("CXX", ""), "c++", "g++") if c):
        pytest.fail("no C++ compiler found (set CXX, or install g++)", pytrace=False)
    home = tmp_path_factory.mktemp("home")
    build = tmp_path_factory.mktemp("build")
    command = _one_line_command("cmake -S . -B build ")
    assert command == (
        "cmake -S . -B build -DCMAKE_INSTALL_PREFIX=$HOME/.local && cmake --install build"
    ), command
    # Only the build directory is moved out of the source tree; every argument stays.
    _shell(command.replace(" build", f" {build}"), cwd=ROOT, home=home)
    assert (home / ".local" / "share" / "nsforce" / "cmake" / "nsforceConfig.cmake").is_file()
    return home


CPP_BLOCKS = _blocks("cpp")


@pytest.mark.parametrize("index", range(len(CPP_BLOCKS)))
def test_cpp_snippet_builds_and_runs(index, installed_home, tmp_path):
    (cmake_block,) = [b for b in _blocks("cmake") if "find_package(nsforce" in b]
    app = tmp_path / "my_app"
    app.mkdir()
    (app / "CMakeLists.txt").write_text(cmake_block, encoding="utf-8")
    (app / "main.cpp").write_text(CPP_BLOCKS[index], encoding="utf-8")
    command = _one_line_command("cmake -S my_app")
    _shell(command, cwd=tmp_path, home=installed_home)
    binary = app / "build" / "app"
    ran = subprocess.run([binary], capture_output=True, text=True, timeout=TIMEOUT_S, check=False)
    assert ran.returncode == 0, f"README C++ block {index} exited {ran.returncode}\n{ran.stderr}"
