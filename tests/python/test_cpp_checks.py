"""Build and run the C++ check suite and the CMake install/consumer test from pytest.

The single ``pytest`` command covers the C++ side too:

- a session fixture configures the top-level project with ``NSFORCE_BUILD_TESTS=ON`` (Ninja) and
  builds it once per configuration (Debug and Release) into a temporary directory, with ``-j2`` and
  Ninja's keep-going mode, so that one broken check file does not hide the others;
- every ``tests/cpp/test_*.cpp`` becomes one pytest test per configuration, which runs the check
  executable (as registered with CTest) and asserts a zero exit code and the closing line
  ``N passed, 0 failed``; a new check file is picked up without editing this file;
- the Debug build is also the NaN-initialised one (``NSFORCE_CHECK_NAN_INIT``: every Eigen matrix
  starts as NaN, so a read before a write shows), without a third build; Release is the normal
  build; ``test_realtime_alloc`` has Eigen's ``EIGEN_RUNTIME_NO_MALLOC`` check with an
  ``eigen_assert`` that aborts in both (``tests/cpp/realtime_eigen_assert.hpp``);
  ``test_check_build_modes`` verifies all three in the compile commands;
- the harness self-test (``tests/cpp/check_selftest.cpp``) must fail exactly as designed;
- ``examples/realtime_loop.cpp`` and ``examples/realtime_loop_spatial.cpp`` (built with the
  checks) run 1000 cycles at 1 ms against a simulated arm and report every status they checked;
- ``tests/cpp/spatial_terms_tool.cpp`` (built with the checks, not a check) prints
  ``SpatialRobot<8>``'s model terms at given states; two random 8-joint chains (more joints than
  the Python binding holds) are compared with Pinocchio loading the same chains from URDF files,
  every term at 50 states within 1e-10 relative, and malformed inputs are refused by name;
- ``cmake --install`` of the top-level project into a temporary prefix, then ``tests/consumer``
  built against it with ``find_package(nsforce)``, checking the paper robot's mass matrix against
  one computed here from the kinetic energy of the links.

A missing CMake, Ninja or C++ compiler is a test failure with a clear message, never a skip. The
environment variable ``NSFORCE_CHECK_CONFIGURATIONS`` (default ``Debug,Release``) selects the
configurations, e.g. ``Release`` alone to halve the build time while iterating.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import json
import os
import re
import shutil
import subprocess
import sys
import time
import types
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CHECK_SOURCES = ROOT / "tests" / "cpp"
CONSUMER_SOURCES = ROOT / "tests" / "consumer"
# Both by default; NSFORCE_CHECK_CONFIGURATIONS=Release (comma-separated) narrows a quick run.
CONFIGURATIONS = tuple(
    name.strip()
    for name in os.environ.get("NSFORCE_CHECK_CONFIGURATIONS", "Debug,Release").split(",")
    if name.strip()
)
# The same rule as tests/cpp/CMakeLists.txt: one check executable per test_*.cpp file.
CHECK_NAMES = sorted(path.stem for path in CHECK_SOURCES.glob("test_*.cpp"))
CHECK_LABEL = "nsforce_check"
JOBS = "2"
BUILD_TIMEOUT_S = 3600.0
RUN_TIMEOUT_S = 600.0
CLOSING_LINE = re.compile(r"(\d+) passed, (\d+) failed")
LOG_LIMIT = 30_000  # characters of a log shown in a failure message


# ---- Tools. ------------------------------------------------------------------------------------


def _tool(name: str) -> str:
    """Path of ``cmake``, ``ctest`` or ``ninja``: the PyPI package's copy, else the one on PATH.

    Fails the test (never skips) when neither exists.
    """
    module_name, attribute = ("ninja", "BIN_DIR") if name == "ninja" else ("cmake", "CMAKE_BIN_DIR")
    try:
        bin_dir = getattr(importlib.import_module(module_name), attribute)
    except (ImportError, AttributeError):
        bin_dir = None
    found = shutil.which(name, path=bin_dir) if bin_dir else None
    found = found or shutil.which(name)
    if found is None:
        pytest.fail(
            f"`{name}` was not found, neither from the `{module_name}` Python package nor on PATH: "
            f"install the test extra (pip install -e '.[test]') or put {name} on PATH",
            pytrace=False,
        )
    return found


def _require_compiler() -> None:
    """Fail clearly when no C++ compiler can be found (CMake's own message is less direct)."""
    candidates = [os.environ.get("CXX", ""), "c++", "g++", "clang++"]
    if not any(candidate and shutil.which(candidate) for candidate in candidates):
        pytest.fail(
            "no C++ compiler found (set CXX, or install g++ or clang++): "
            "the C++ checks and the consumer test need one",
            pytrace=False,
        )


def _clip(text: str) -> str:
    if len(text) <= LOG_LIMIT:
        return text
    half = LOG_LIMIT // 2
    return f"{text[:half]}\n[... {len(text) - LOG_LIMIT} characters left out ...]\n{text[-half:]}"


@dataclasses.dataclass(frozen=True)
class Ran:
    """A finished command."""

    command: tuple[str, ...]
    returncode: int
    stdout: str
    stderr: str
    seconds: float

    @property
    def output(self) -> str:
        return self.stdout + (f"\n[stderr]\n{self.stderr}" if self.stderr.strip() else "")

    def describe(self) -> str:
        return (
            f"$ {' '.join(self.command)}\n(exit code {self.returncode}, {self.seconds:.1f} s)\n"
            f"{_clip(self.output)}"
        )


def _run(
    command: Sequence[str | os.PathLike[str]],
    *,
    cwd: Path | None = None,
    timeout: float = BUILD_TIMEOUT_S,
    env: dict[str, str] | None = None,
) -> Ran:
    arguments = tuple(str(part) for part in command)
    start = time.monotonic()
    try:
        completed = subprocess.run(
            arguments,
            cwd=cwd,
            env=env,
            capture_output=True,
            text=True,
            errors="replace",
            timeout=timeout,
            check=False,
        )
    except subprocess.TimeoutExpired as error:
        output = error.stdout if isinstance(error.stdout, str) else ""
        pytest.fail(f"timed out after {timeout} s: {' '.join(arguments)}\n{_clip(output)}")
    return Ran(
        arguments,
        completed.returncode,
        completed.stdout,
        completed.stderr,
        time.monotonic() - start,
    )


def _run_ok(command: Sequence[str | os.PathLike[str]], *, cwd: Path | None = None) -> Ran:
    ran = _run(command, cwd=cwd)
    if ran.returncode != 0:
        pytest.fail(f"command failed:\n{ran.describe()}", pytrace=False)
    return ran


def _configure_arguments(configuration: str) -> list[str]:
    """Generator, build type and flags shared by every configure step here."""
    arguments = [
        "-G",
        "Ninja",
        f"-DCMAKE_MAKE_PROGRAM={_tool('ninja')}",
        f"-DCMAKE_BUILD_TYPE={configuration}",
        "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF",  # only what the prefixes given here hold
    ]
    if configuration == "Debug":
        # CMake's Debug is "-g": debug information adds ~40 % to these Eigen-heavy compiles and
        # nobody debugs these temporary binaries. Still -O0 with assertions (no NDEBUG).
        arguments.append("-DCMAKE_CXX_FLAGS_DEBUG=-O0")
    return arguments


# ---- The check builds (one per configuration and session). -------------------------------------


@dataclasses.dataclass(frozen=True)
class RegisteredTest:
    """A test as CTest knows it."""

    command: tuple[str, ...]
    working_directory: Path | None
    labels: tuple[str, ...]


@dataclasses.dataclass(frozen=True)
class CheckBuild:
    """The outcome of configuring and building the check suite in one configuration."""

    configuration: str
    directory: Path
    configure: Ran
    build: Ran | None
    tests: dict[str, RegisteredTest]

    @property
    def configured(self) -> bool:
        return self.configure.returncode == 0

    def require_configured(self) -> None:
        if not self.configured:
            pytest.fail(
                f"configuring the C++ checks ({self.configuration}) failed:\n"
                f"{self.configure.describe()}",
                pytrace=False,
            )

    def errors_of(self, name: str) -> str:
        """The part of the build log about target `name` (the whole log if none is found)."""
        log = self.build.output if self.build else ""
        sections = re.split(r"\n(?=FAILED: )", log)
        relevant = [
            section
            for section in sections
            if section.startswith("FAILED: ") and f"/{name}.dir/" in section.splitlines()[0]
        ]
        return _clip("\n".join(relevant) if relevant else log)


def _registered_tests(build_dir: Path) -> dict[str, RegisteredTest]:
    ran = _run_ok([_tool("ctest"), "--show-only=json-v1"], cwd=build_dir)
    listing = json.loads(ran.stdout)
    tests = {}
    for test in listing.get("tests", []):
        properties = {item["name"]: item["value"] for item in test.get("properties", [])}
        directory = properties.get("WORKING_DIRECTORY")
        tests[test["name"]] = RegisteredTest(
            command=tuple(test.get("command", ())),
            working_directory=Path(directory) if directory else None,
            labels=tuple(properties.get("LABELS", ())),
        )
    return tests


# The Debug build of the checks is the NaN-initialised one too (EIGEN_INITIALIZE_MATRICES_BY_NAN:
# a matrix read before it is written is NaN, which the checks see): one build for both purposes,
# so the suite costs two builds, not three. Release stays the normal, optimised build.
NAN_INIT_CONFIGURATIONS = ("Debug",)


def _check_arguments(configuration: str) -> list[str]:
    """Configure flags of the check build only (not of the install / consumer builds)."""
    nan_init = "ON" if configuration in NAN_INIT_CONFIGURATIONS else "OFF"
    return [
        f"-DPython_EXECUTABLE={sys.executable}",  # locates cmeel-eigen's Eigen
        "-DNSFORCE_BUILD_TESTS=ON",
        "-DNSFORCE_BUILD_PYTHON=OFF",
        f"-DNSFORCE_CHECK_NAN_INIT={nan_init}",
    ]


def _build_checks(configuration: str, build_dir: Path) -> CheckBuild:
    _require_compiler()
    configure = _run(
        [
            _tool("cmake"),
            "-S",
            ROOT,
            "-B",
            build_dir,
            *_configure_arguments(configuration),
            *_check_arguments(configuration),
        ]
    )
    if configure.returncode != 0:
        return CheckBuild(configuration, build_dir, configure, None, {})
    # Keep going past a failing target (ninja -k 0): each check then reports its own errors.
    build = _run([_tool("cmake"), "--build", build_dir, "-j", JOBS, "--", "-k", "0"])
    return CheckBuild(configuration, build_dir, configure, build, _registered_tests(build_dir))


@pytest.fixture(scope="session")
def check_build(tmp_path_factory: pytest.TempPathFactory) -> Callable[[str], CheckBuild]:
    """``check_build(configuration)``: the check suite configured and built once per session."""

    @functools.cache
    def build(configuration: str) -> CheckBuild:
        return _build_checks(configuration, tmp_path_factory.mktemp(f"cpp-{configuration.lower()}"))

    return build


@pytest.mark.parametrize("configuration", CONFIGURATIONS)
def test_cpp_checks_build_cleanly(check_build: Callable[[str], CheckBuild], configuration: str):
    """Every target builds with -Wall -Wextra -Wpedantic -Werror, and every check is registered."""
    build = check_build(configuration)
    build.require_configured()
    assert build.build is not None
    assert build.build.returncode == 0, f"the build failed:\n{build.build.describe()}"
    registered = sorted(name for name, test in build.tests.items() if CHECK_LABEL in test.labels)
    assert registered == CHECK_NAMES, "CTest's checks differ from the tests/cpp/test_*.cpp files"


@pytest.mark.parametrize(
    ("configuration", "check"),
    [(configuration, check) for configuration in CONFIGURATIONS for check in CHECK_NAMES],
)
def test_cpp_check(check_build: Callable[[str], CheckBuild], configuration: str, check: str):
    """Runs one check executable: exit code 0 and the closing line ``N passed, 0 failed``."""
    build = check_build(configuration)
    build.require_configured()
    registered = build.tests.get(check)
    if registered is None:
        pytest.fail(f"{check} is not registered with CTest ({configuration})", pytrace=False)
    executable = Path(registered.command[0])
    if not executable.is_file():
        pytest.fail(
            f"{check} was not built ({configuration}):\n{build.errors_of(check)}", pytrace=False
        )
    ran = _run(
        registered.command,
        cwd=registered.working_directory or build.directory,
        timeout=RUN_TIMEOUT_S,
    )
    assert ran.returncode == 0, f"{check} ({configuration}) failed:\n{ran.describe()}"
    lines = ran.stdout.rstrip().splitlines()
    closing = CLOSING_LINE.fullmatch(lines[-1]) if lines else None
    assert closing is not None, f"no closing line 'N passed, M failed':\n{ran.describe()}"
    assert int(closing.group(1)) > 0, ran.describe()
    assert closing.group(2) == "0", ran.describe()


def _compile_commands(build: CheckBuild) -> list[dict[str, str]]:
    """The compile commands of the check build (CMAKE_EXPORT_COMPILE_COMMANDS is on)."""
    entries = json.loads((build.directory / "compile_commands.json").read_text())
    for entry in entries:
        if "command" not in entry:  # the "arguments" form
            entry["command"] = " ".join(entry["arguments"])
    return entries


REALTIME_ASSERT_HEADER = "realtime_eigen_assert.hpp"


@pytest.mark.parametrize("configuration", CONFIGURATIONS)
def test_check_build_modes(check_build: Callable[[str], CheckBuild], configuration: str):
    """Debug is NaN-initialised and Release is not, in every translation unit of the checks;
    test_realtime_alloc (and its runtime-joint-count twin), test_spatial_robot_alloc,
    test_spatial_environment, test_spatial_plant, test_spatial_simulation, test_pose_trajectory,
    test_task_decomposition and test_drive_plant force-include the aborting eigen_assert (with
    EIGEN_RUNTIME_NO_MALLOC) in each of their translation units, the harness main included, in
    both configurations, and no other target does (Eigen's inline functions must see the same
    macros in a whole executable)."""
    build = check_build(configuration)
    build.require_configured()
    cpp_checks = str(CHECK_SOURCES) + os.sep
    commands = [entry for entry in _compile_commands(build) if entry["file"].startswith(cpp_checks)]
    assert commands, "no compile command for tests/cpp"
    nan_init = configuration in NAN_INIT_CONFIGURATIONS
    for entry in commands:
        has_nan_init = "-DEIGEN_INITIALIZE_MATRICES_BY_NAN" in entry["command"].split()
        assert has_nan_init == nan_init, f"NaN init should be {nan_init}:\n{entry['command']}"
    alloc = []
    for target in (
        "test_realtime_alloc",
        "test_realtime_alloc_runtime_joints",
        "test_spatial_robot_alloc",
        "test_spatial_environment",
        "test_spatial_plant",
        "test_spatial_simulation",
        "test_task_decomposition",
        "test_pose_trajectory",
        "test_drive_plant",
    ):
        units = [entry for entry in commands if f"/{target}.dir/" in entry["command"]]
        assert sorted(Path(entry["file"]).name for entry in units) == [
            "check_main.cpp",
            f"{target}.cpp",
        ]
        alloc += units
    for entry in commands:
        forced = f"-include {CHECK_SOURCES / REALTIME_ASSERT_HEADER}" in entry["command"]
        assert forced == (entry in alloc), entry["command"]
    assert "EIGEN_RUNTIME_NO_MALLOC" in (CHECK_SOURCES / REALTIME_ASSERT_HEADER).read_text()


# examples/realtime_loop.cpp and realtime_loop_spatial.cpp: run once each, in Release (the build a
# real-time user runs) when built.
EXAMPLE_CONFIGURATION = "Release" if "Release" in CONFIGURATIONS else CONFIGURATIONS[0]
EXAMPLE_CYCLES = 1000
EXAMPLE_PERIOD_US = 1000  # 1000 cycles of 1 ms: about 1 s
# The status counts both examples print, then what each prints about the arm.
_STATUS_COUNTS = (
    r"(?P<cycles>\d+) cycles, status checked (?P<checked>\d+) times: "
    r"(?P<ok>\d+) ok, (?P<near_singular>\d+) near_singular, (?P<saturated>\d+) saturated, "
    r"(?P<invalid_input>\d+) invalid_input, (?P<factorization_failed>\d+) factorization_failed; "
    r"(?P<missed>\d+) deadlines missed; "
)
EXAMPLE_SUMMARY = re.compile(
    r"realtime_loop: " + _STATUS_COUNTS + r"TCP \((?P<x>\S+), (?P<y>\S+)\) m"
)
SPATIAL_EXAMPLE_SUMMARY = re.compile(
    r"realtime_loop_spatial: "
    + _STATUS_COUNTS
    + r"largest position error (?P<position_mm>\S+) mm, "
    r"largest orientation error (?P<orientation_mrad>\S+) mrad"
)
_COUNT_NAMES = ("cycles", "checked", "ok", "near_singular", "saturated", "invalid_input")


def _run_example(
    check_build: Callable[[str], CheckBuild], name: str, summary_line: re.Pattern[str]
) -> re.Match[str]:
    """Builds (with the checks) and runs the example `name` for EXAMPLE_CYCLES cycles of
    EXAMPLE_PERIOD_US; asserts that it exits with 0, checked the status of every cycle (its summary
    line says so, with a count per status bit), never needed the safe torque (no failure bit) and
    kept its rate; returns the summary line's match."""
    build = check_build(EXAMPLE_CONFIGURATION)
    build.require_configured()
    executable = build.directory / "examples" / name
    if not executable.is_file():
        pytest.fail(f"{name} was not built:\n{build.errors_of(name)}")
    ran = _run([executable, str(EXAMPLE_CYCLES), str(EXAMPLE_PERIOD_US)], timeout=RUN_TIMEOUT_S)
    assert ran.returncode == 0, ran.describe()
    summary = summary_line.search(ran.stdout)
    assert summary is not None, f"no summary line:\n{ran.describe()}"
    count = {field: int(summary[field]) for field in (*_COUNT_NAMES, "factorization_failed")}
    assert count["cycles"] == EXAMPLE_CYCLES, ran.describe()
    assert count["checked"] == EXAMPLE_CYCLES, "not every status was checked:\n" + ran.describe()
    assert count["invalid_input"] == 0, ran.describe()
    assert count["factorization_failed"] == 0, ran.describe()
    # Every cycle is ok or carries a warning bit (no failure bits, as asserted above).
    assert 0 < count["ok"] <= EXAMPLE_CYCLES, ran.describe()
    assert count["ok"] + count["near_singular"] + count["saturated"] >= EXAMPLE_CYCLES
    # The loop kept its rate (clock_nanosleep to absolute deadlines): at least the nominal time.
    assert ran.seconds >= 0.9 * EXAMPLE_CYCLES * EXAMPLE_PERIOD_US * 1e-6, ran.describe()
    return summary


def test_realtime_loop_example(check_build: Callable[[str], CheckBuild]):
    """The real-time example runs 1000 cycles against the plant, checks the status of every cycle,
    never needs the safe torque, keeps the TCP on the wall, and exits with 0."""
    summary = _run_example(check_build, "realtime_loop", EXAMPLE_SUMMARY)
    # It controlled the arm: the TCP is on the wall (y = 0.65 m) within 5 mm after 1 s.
    assert abs(float(summary["y"]) - 0.65) < 5e-3, summary.string


def test_realtime_loop_spatial_example(check_build: Callable[[str], CheckBuild]):
    """The spatial embedding example (TaskController<7, 6> fed with a TaskModel the loop fills
    from a robot library's terms, the Panda's pose task) runs 1000 cycles against its simulated
    arm, checks every status, never needs the safe torque, tracks the moving pose reference, and
    exits with 0."""
    summary = _run_example(check_build, "realtime_loop_spatial", SPATIAL_EXAMPLE_SUMMARY)
    # It controlled the arm: the TCP followed the 3.6 cm move within 0.1 mm and 1 mrad throughout.
    assert float(summary["position_mm"]) < 0.1, summary.string
    assert float(summary["orientation_mrad"]) < 1.0, summary.string


# ---- SpatialRobot<8> against Pinocchio, through tests/cpp/spatial_terms_tool.cpp. -------------
# The binding holds at most kMaxRuntimeJoints (7) joints: the 8-joint chains are checked in C++.
SPATIAL_TOOL = "spatial_terms_tool"
SPATIAL_TOOL_JOINTS = 8
SPATIAL_TOOL_CASES = {"random8a": 81, "random8b": 82}  # seeds of random_spatial_table


def _spatial_tool(check_build: Callable[[str], CheckBuild], configuration: str) -> Path:
    """The tool's executable in the check build of `configuration` (a failure if not built)."""
    build = check_build(configuration)
    build.require_configured()
    executable = build.directory / "tests" / "cpp" / SPATIAL_TOOL
    if not executable.is_file():
        pytest.fail(
            f"{SPATIAL_TOOL} was not built ({configuration}):\n{build.errors_of(SPATIAL_TOOL)}",
            pytrace=False,
        )
    return executable


def _numbers(*groups) -> str:
    """The numbers of `groups` on one line, each exactly (repr round-trips a double)."""
    return " ".join(repr(float(value)) for group in groups for value in np.ravel(group))


def _spatial_tool_input(table: dict, states: Sequence[tuple], inertia_six: Callable) -> str:
    """The tool's input (format: tests/cpp/spatial_terms_tool.cpp) for a joint table and states."""
    n = len(table["mass"])
    lines = [str(n)]
    for i in range(n):
        lines.append(
            _numbers(
                table["origin_xyz"][i], table["origin_rpy"][i], table["axis"][i],
                table["mass"][i], table["com"][i], inertia_six(table["inertia"][i]),
            )
        )  # fmt: skip
    lines += [_numbers(table["tcp_xyz"], table["tcp_rpy"]), _numbers(table["gravity"])]
    lines.append(str(len(states)))
    lines += [_numbers(q, dq, tau) for q, dq, tau in states]
    return "\n".join(lines) + "\n"


def _spatial_tool_terms(ran: Ran) -> list[dict[str, np.ndarray]]:
    """The terms the tool printed, one dict per state: vectors 1-D, matrices 2-D."""
    states: list[dict[str, np.ndarray]] = []
    ended = False
    for line in ran.stdout.splitlines():
        fields = line.split()
        assert not ended, f"a line after 'end': {line!r}:\n{ran.describe()}"
        assert fields, f"an empty line:\n{ran.describe()}"
        if fields[0] in ("state", "end"):
            assert fields[1:] == [str(len(states))], f"line {line!r}:\n{ran.describe()}"
            ended = fields[0] == "end"
            if not ended:
                states.append({})
            continue
        name, rows, cols = fields[0], int(fields[1]), int(fields[2])
        values = np.array([float(value) for value in fields[3:]])
        assert states, f"a term before 'state 0': {line!r}:\n{ran.describe()}"
        assert values.size == rows * cols, f"line {line!r}:\n{ran.describe()}"
        states[-1][name] = values if cols == 1 else values.reshape(rows, cols)
    assert ended, f"no closing line 'end N':\n{ran.describe()}"
    return states


@pytest.mark.parametrize("case", sorted(SPATIAL_TOOL_CASES))
@pytest.mark.parametrize("configuration", CONFIGURATIONS)
def test_spatial_robot_8_joints_matches_pinocchio(
    check_build: Callable[[str], CheckBuild],
    configuration: str,
    case: str,
    tmp_path: Path,
    random_spatial_table: Callable[..., dict],
    spatial_pinocchio: types.SimpleNamespace,
):
    """SpatialRobot<8> (plain constructor, in spatial_terms_tool) against Pinocchio loading the same
    random chain from a URDF file: the TCP pose, H, C, g, J, Jdot, forward dynamics, C dq and the
    kinetic energy at 50 random states, each within 1e-10 relative (the comparison of
    test_spatial_robot.py's test_every_term_matches_pinocchio)."""
    pytest.importorskip("pinocchio")
    tool = _spatial_tool(check_build, configuration)
    table = random_spatial_table(
        np.random.default_rng(SPATIAL_TOOL_CASES[case]), SPATIAL_TOOL_JOINTS
    )
    urdf = spatial_pinocchio.write_urdf(tmp_path / f"{case}.urdf", table)
    model, frame = spatial_pinocchio.model(urdf, table["gravity"])
    assert model.nq == model.nv == SPATIAL_TOOL_JOINTS
    np.testing.assert_allclose([inertia.mass for inertia in model.inertias[1:]], table["mass"],
                               rtol=1e-15)  # fmt: skip
    states = list(spatial_pinocchio.states(SPATIAL_TOOL_JOINTS, seed=SPATIAL_TOOL_JOINTS))
    assert len(states) == spatial_pinocchio.states_per_chain
    tool_input = tmp_path / f"{case}.txt"
    tool_input.write_text(_spatial_tool_input(table, states, spatial_pinocchio.inertia_six))
    ran = _run([tool, tool_input], timeout=RUN_TIMEOUT_S)
    assert ran.returncode == 0, ran.describe()
    printed = _spatial_tool_terms(ran)
    assert len(printed) == len(states), ran.describe()
    data = model.createData()
    for k, ((q, dq, tau), terms) in enumerate(zip(states, printed, strict=True)):
        expected = spatial_pinocchio.terms(model, data, frame, q, dq, tau)
        spatial_pinocchio.assert_terms(terms, expected, f"{case} ({configuration}), state {k}")


def _seven_joints(lines: list[str]) -> list[str]:
    """The input of a 7-joint chain: the count and one joint row fewer."""
    return ["7", *lines[1:8], *lines[9:]]


def _mass_not_a_number(lines: list[str]) -> list[str]:
    row = lines[1].split()
    row[9] = "heavy"  # joints[0].mass
    return [lines[0], " ".join(row), *lines[2:]]


def _negative_mass(lines: list[str]) -> list[str]:
    row = lines[3].split()
    row[9] = "-1.0"  # joints[2].mass
    return [*lines[:3], " ".join(row), *lines[4:]]


# Changes to a valid input (two states) and what the tool must say about each, exit code 2.
SPATIAL_TOOL_REFUSALS = {
    "seven joints": (_seven_joints, "joints must have 8 entries (one per joint), got 7"),
    "not a number": (_mass_not_a_number, "'heavy' is not a number (joints[0].mass)"),
    "refused mass": (_negative_mass, "joints[2].mass must be positive"),
    "truncated": (lambda lines: [*lines[:-1], *lines[-1].split()[:-1]],
                  "the file ends before state 1: tau[7]"),
    "trailing number": (lambda lines: [*lines, "0"], "unexpected '0' after the last state"),
    "state count": (lambda lines: [*lines[:-3], "2.5", *lines[-2:]],
                    "the state count must be a whole number"),
}  # fmt: skip


@pytest.mark.parametrize("refusal", sorted(SPATIAL_TOOL_REFUSALS))
@pytest.mark.parametrize("configuration", CONFIGURATIONS)
def test_spatial_terms_tool_refuses_malformed_input(
    check_build: Callable[[str], CheckBuild],
    configuration: str,
    refusal: str,
    tmp_path: Path,
    random_spatial_table: Callable[..., dict],
    spatial_pinocchio: types.SimpleNamespace,
):
    """A wrong joint count, a malformed or refused number, a short or long file: the tool names
    the problem on stderr, prints nothing, and exits with 2; the unchanged input is accepted."""
    tool = _spatial_tool(check_build, configuration)
    table = random_spatial_table(np.random.default_rng(80), SPATIAL_TOOL_JOINTS)
    states = list(spatial_pinocchio.states(SPATIAL_TOOL_JOINTS, seed=80))[:2]
    lines = _spatial_tool_input(table, states, spatial_pinocchio.inertia_six).splitlines()
    valid = tmp_path / "valid.txt"
    valid.write_text("\n".join(lines) + "\n")
    accepted = _run([tool, valid], timeout=RUN_TIMEOUT_S)
    assert accepted.returncode == 0, accepted.describe()
    assert len(_spatial_tool_terms(accepted)) == 2, accepted.describe()
    change, message = SPATIAL_TOOL_REFUSALS[refusal]
    refused = tmp_path / "refused.txt"
    refused.write_text("\n".join(change(lines)) + "\n")
    ran = _run([tool, refused], timeout=RUN_TIMEOUT_S)
    assert ran.returncode == 2, ran.describe()
    assert ran.stdout == "", ran.describe()
    assert f"{SPATIAL_TOOL}: {refused}: " in ran.stderr, ran.describe()
    assert message in ran.stderr, ran.describe()
    usage = _run([tool], timeout=RUN_TIMEOUT_S)
    assert usage.returncode == 1, usage.describe()
    assert "usage: spatial_terms_tool <input file>" in usage.stderr, usage.describe()


# The harness self-test: 2 tests pass, the others fail in the ways listed here.
SELFTEST_FAILURES = {
    "selftest.fails_check": "FAILED CHECK(1 + 1 == 3)",
    "selftest.fails_check_eq": "left:  2",
    "selftest.fails_check_near": "> tol = 0.001",
    "selftest.fails_check_near_on_nan": "left:  nan",
    "selftest.fails_eigen_near": "(relative error 0.5)",
    "selftest.fails_eigen_near_on_nan": "||left - right|| = nan",
    "selftest.fails_eigen_near_on_shape": "shapes differ, 2x3 vs 3x2",
    "selftest.fails_throws_when_nothing_is_thrown": "did not throw",
    "selftest.fails_throws_on_another_type": 'what() = "boom" instead',
    "selftest.fails_throws_with_on_the_message": 'does not contain "masses[0]"',
    "selftest.fails_nothrow": "CHECK_NOTHROW(throws_runtime_error()): threw",
    "selftest.fails_require_and_stops": "FAILED REQUIRE(false)",
    "selftest.fails_without_any_check": "the test executed no check",
    "selftest.fails_on_an_escaping_exception": "unexpected exception escaped the test",
    "selftest.fails_with_context": "while: context 42",
}


@pytest.mark.parametrize("configuration", CONFIGURATIONS)
def test_check_harness_reports_failures(
    check_build: Callable[[str], CheckBuild], configuration: str
):
    build = check_build(configuration)
    build.require_configured()
    executable = build.directory / "tests" / "cpp" / "check_selftest"
    if not executable.is_file():
        pytest.fail(f"check_selftest was not built:\n{build.errors_of('check_selftest')}")
    ran = _run([executable], timeout=RUN_TIMEOUT_S)
    assert ran.returncode == 1, ran.describe()
    lines = ran.stdout.rstrip().splitlines()
    assert lines[-1] == f"2 passed, {len(SELFTEST_FAILURES)} failed", ran.describe()
    # One result line per test, each failure message (file:line) under its own test's line.
    results = [line for line in lines if line.startswith("[ ")]
    assert len(results) == 2 + len(SELFTEST_FAILURES), ran.describe()
    blocks = re.split(r"\n(?=\[ )", ran.stdout)
    for name, message in SELFTEST_FAILURES.items():
        block = next((b for b in blocks if b.startswith(f"[ FAIL ] {name} (")), None)
        assert block is not None, f"no FAIL line for {name}:\n{ran.describe()}"
        assert re.search(r"check_selftest\.cpp:\d+: FAILED ", block), block
        assert message in block, block
    assert "[ PASS ] selftest.every_check_passes (10 checks" in ran.output, ran.describe()
    # --filter: a substring of "suite.name"; a filter that selects nothing is an error.
    only = _run([executable, "--filter", "every_check"], timeout=RUN_TIMEOUT_S)
    assert only.returncode == 0, only.describe()
    assert only.stdout.rstrip().splitlines()[-1] == "1 passed, 0 failed", only.describe()
    nothing = _run([executable, "--filter", "no such test"], timeout=RUN_TIMEOUT_S)
    assert nothing.returncode != 0, nothing.describe()
    # A crash (here an abort, as a failed assertion does) names the test that crashed.
    env = {**os.environ, "NSFORCE_CHECK_SELFTEST_CRASH": "1"}
    crash = _run([executable, "--filter", "crash."], timeout=RUN_TIMEOUT_S, env=env)
    assert crash.returncode != 0, crash.describe()
    assert "[CRASH ] crash.aborts_on_request" in crash.stdout, crash.describe()


# ---- Install and consumer. --------------------------------------------------------------------

PAPER_LENGTHS = np.full(4, 0.25)
PAPER_MASSES = np.array([1.0, 0.8, 0.6, 0.5])
CONSUMER_POSE = np.array([0.3, -0.7, 1.1, 0.4])


def _paper_com_positions(q: np.ndarray) -> np.ndarray:
    """Centres of mass (4, 2) of the paper's links at joint angles q (may be complex)."""
    theta = np.cumsum(q)
    directions = np.stack([np.cos(theta), np.sin(theta)], axis=1)
    ends = np.cumsum(PAPER_LENGTHS[:, None] * directions, axis=0)
    starts = np.vstack([np.zeros((1, 2)), ends[:-1]])
    return starts + (PAPER_LENGTHS / 2.0)[:, None] * directions


def paper_mass_matrix(q: np.ndarray) -> np.ndarray:
    """H(q) of the paper robot from its kinetic energy, independently of nsforce.

    ``T = 1/2 qd^T H qd = sum_i 1/2 m_i |Jc_i qd|^2 + 1/2 I_i (a_i . qd)^2`` with the COM Jacobians
    ``Jc_i`` by complex-step differentiation of the COM positions (exact to round-off), ``a_i`` the
    ones of joints 1..i, ``I_i = m_i l_i^2 / 12``.
    """
    n = q.size
    step = 1e-30
    com_jacobians = np.empty((n, 2, n))  # link, (x, y), joint
    for joint in range(n):
        shifted = q.astype(complex)
        shifted[joint] += 1j * step
        com_jacobians[:, :, joint] = _paper_com_positions(shifted).imag / step
    inertias = PAPER_MASSES * PAPER_LENGTHS**2 / 12.0
    ones = np.tril(np.ones((n, n)))  # row i: a_i
    return np.einsum("i,iaj,iak->jk", PAPER_MASSES, com_jacobians, com_jacobians) + np.einsum(
        "i,ij,ik->jk", inertias, ones, ones
    )


def test_paper_mass_matrix_reference():
    """The reference itself: symmetric positive definite, and closed forms of two entries."""
    mass = paper_mass_matrix(CONSUMER_POSE)
    np.testing.assert_allclose(mass, mass.T, rtol=0.0, atol=1e-15)
    assert np.all(np.linalg.eigvalsh(mass) > 0.0)
    m, lc = PAPER_MASSES[3], PAPER_LENGTHS[3] / 2.0
    inertia = m * PAPER_LENGTHS[3] ** 2 / 12.0
    assert mass[3, 3] == pytest.approx(m * lc**2 + inertia, rel=1e-14)  # last joint alone
    # Stretched (q = 0): H_00 = sum_i (m_i r_i^2 + I_i), r_i the distance of COM i from the base.
    stretched = paper_mass_matrix(np.zeros(4))
    radii = np.cumsum(PAPER_LENGTHS) - PAPER_LENGTHS / 2.0
    expected = np.sum(PAPER_MASSES * radii**2 + PAPER_MASSES * PAPER_LENGTHS**2 / 12.0)
    assert stretched[0, 0] == pytest.approx(expected, rel=1e-14)


def test_install_and_find_package_consumer(tmp_path: Path):
    """``cmake --install`` into a prefix, then tests/consumer finds it and agrees with numpy."""
    _require_compiler()
    cmake = _tool("cmake")
    build_dir, prefix = tmp_path / "build", tmp_path / "prefix"
    _run_ok(
        [
            cmake,
            "-S",
            ROOT,
            "-B",
            build_dir,
            *_configure_arguments("Release"),
            f"-DPython_EXECUTABLE={sys.executable}",
            "-DNSFORCE_BUILD_PYTHON=OFF",
            "-DNSFORCE_BUILD_TESTS=OFF",
            f"-DCMAKE_INSTALL_PREFIX={prefix}",
        ]
    )
    _run_ok([cmake, "--build", build_dir, "-j", JOBS])
    _run_ok([cmake, "--install", build_dir, "--prefix", prefix])

    config_dir = prefix / "share" / "nsforce" / "cmake"
    for name in ("nsforceConfig.cmake", "nsforceConfigVersion.cmake", "nsforceTargets.cmake"):
        assert (config_dir / name).is_file(), f"{name} not installed in {config_dir}"
    headers = sorted(p.name for p in (ROOT / "cpp" / "include" / "nsforce").glob("*.hpp"))
    installed = sorted(p.name for p in (prefix / "include" / "nsforce").glob("*.hpp"))
    assert installed == headers

    consumer_dir = tmp_path / "consumer"
    # The installed prefix only: the package finds Eigen by itself (where nsforce was configured).
    prefix_path = str(prefix)
    _run_ok(
        [
            cmake,
            "-S",
            CONSUMER_SOURCES,
            "-B",
            consumer_dir,
            *_configure_arguments("Release"),
            f"-DCMAKE_PREFIX_PATH={prefix_path}",
        ]
    )
    cache = (consumer_dir / "CMakeCache.txt").read_text()
    found = re.search(r"^nsforce_DIR:PATH=(.*)$", cache, re.MULTILINE)
    assert found is not None, "nsforce_DIR missing from the consumer's cache"
    assert Path(found.group(1)).resolve() == config_dir.resolve(), "found another nsforce"
    _run_ok([cmake, "--build", consumer_dir, "-j", JOBS])

    app = consumer_dir / "app"
    expected = paper_mass_matrix(CONSUMER_POSE)
    arguments = [repr(float(value)) for value in (*CONSUMER_POSE, *expected.ravel())]
    agreed = _run([app, *arguments], timeout=RUN_TIMEOUT_S)
    assert agreed.returncode == 0, f"the installed nsforce disagrees:\n{agreed.describe()}"
    # The consumer can fail: a 1e-9 relative change of one entry must be caught.
    perturbed = expected.copy()
    perturbed[2, 1] *= 1.0 + 1e-9
    arguments = [repr(float(value)) for value in (*CONSUMER_POSE, *perturbed.ravel())]
    differed = _run([app, *arguments], timeout=RUN_TIMEOUT_S)
    assert differed.returncode == 1, differed.describe()
    assert _run([app, "1.0"], timeout=RUN_TIMEOUT_S).returncode == 2
