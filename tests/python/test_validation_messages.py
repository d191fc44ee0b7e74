"""Every validated struct, from Python: each field invalid in turn, the C++ message names it.

Values are checked once, in C++ (each struct's ``validate(name)``); Python converts types and
shapes only. For every field of every configuration struct (the Python dataclasses and the
``_core`` structs they wrap) a value the C++ check refuses gives a ``ValueError`` whose message
starts with the field's full name (``wall.stiffness``, ``obstacles[1].radius``,
``torque_limit[2]``) and shows the value in its shortest round-trip form. A wrong type is still
a ``TypeError`` from Python. The coverage checks fail when a struct gains a field without a case.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Callable
from functools import partial
from typing import Any

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core

NAN = math.nan
INF = math.inf


def _expect(build: Callable[[], Any], field: str, shown: str) -> str:
    """``build()`` raises ValueError ``<field> must be <what>, got <shown>...``; its message."""
    with pytest.raises(ValueError, match=rf"^{re.escape(field)} must be ") as info:
        build()
    message = str(info.value)
    assert re.search(rf", got {re.escape(shown)}($|[ (])", message), message
    return message


def _robot(n: int = 4) -> nf.PlanarRobot:
    return nf.PlanarRobot([0.25] * n, [1.0] * n)


# ---- the Python dataclasses: (struct, field, invalid value, field as named, value as shown) ----
PYTHON_CASES: list[tuple[type, str, Any, str, str]] = [
    (nf.Wall, "y", NAN, "wall.y", "nan"),
    (nf.Wall, "stiffness", -1.0, "wall.stiffness", "-1"),
    (nf.Wall, "damping", -20000.0, "wall.damping", "-20000"),
    (nf.Wall, "friction", -0.1, "wall.friction", "-0.1"),
    (nf.Wall, "v_eps", 0.0, "wall.v_eps", "0"),
    (nf.Obstacle, "center", (0.0, NAN), "obstacle.center[1]", "nan"),
    (nf.Obstacle, "radius", 0.0, "obstacle.radius", "0"),
    (nf.Obstacle, "stiffness", -INF, "obstacle.stiffness", "-inf"),
    (nf.Obstacle, "damping", -1e300, "obstacle.damping", "-1e+300"),
    (nf.ControllerGains, "kp", [[1.0, 0.0], [0.0, -1.0]], "gains.kp", "[[1, 0], [0, -1]]"),
    (nf.ControllerGains, "kv", [[1.0, 2.0], [3.0, 1.0]], "gains.kv", "[[1, 2], [3, 1]]"),
    (nf.ControllerGains, "kf", -1.0, "gains.kf", "[[-1, 0], [0, -1]]"),
    (nf.ControllerGains, "kn", -0.5, "gains.kn", "-0.5"),
    (nf.ControllerGains, "dim", 4, "gains.dim", "4"),
    (nf.SecondaryTask, "w_tau", -1.0, "secondary.w_tau", "-1"),
    (nf.SecondaryTask, "w_man", NAN, "secondary.w_man", "nan"),
    (nf.SecondaryTask, "k_o", -0.002, "secondary.k_o", "-0.002"),
    (nf.SecondaryTask, "w_lim", -3.0, "secondary.w_lim", "-3"),
    (nf.SecondaryTask, "force", (NAN, 10.0), "secondary.force[0]", "nan"),
    (nf.SecondaryTask, "dim", 5, "secondary.dim", "5"),
    (nf.TaskPath, "x_start", NAN, "path.x_start", "nan"),
    (nf.TaskPath, "x_end", INF, "path.x_end", "inf"),
    (nf.TaskPath, "y", NAN, "path.y", "nan"),
    (nf.TaskPath, "speed", 0.0, "path.speed", "0"),
    (nf.TaskPath, "ramp_time", -0.15, "path.ramp_time", "-0.15"),
    (nf.TaskPath, "wait", -1.0, "path.wait", "-1"),
    (nf.TaskPath, "hold", NAN, "path.hold", "nan"),
    (nf.TaskPath, "force", (0.0, INF), "path.force[1]", "inf"),
    (nf.InitialPoseSettings, "gain", 0.0, "initial.gain", "0"),
    (nf.InitialPoseSettings, "tolerance", -1e-7, "initial.tolerance", "-1e-07"),
    (nf.InitialPoseSettings, "max_iterations", 0, "initial.max_iterations", "0"),
    (nf.Drive, "gear_ratio", 0.0, "drive.gear_ratio[0]", "0"),
    (nf.Drive, "motor_inertia", (3e-3, -1e-3), "drive.motor_inertia[1]", "-0.001"),
    (nf.Drive, "stiffness", -300.0, "drive.stiffness[0]", "-300"),
    (nf.Drive, "damping", NAN, "drive.damping[0]", "nan"),
    (nf.Drive, "torque_limit", 0.0, "drive.torque_limit[0]", "0"),
    (nf.Friction, "coulomb", -0.02, "friction.coulomb[0]", "-0.02"),
    (nf.Friction, "viscous", NAN, "friction.viscous[0]", "nan"),
    (nf.Friction, "stribeck", -INF, "friction.stribeck[0]", "-inf"),
    (nf.Friction, "stribeck_velocity", 0.0, "friction.stribeck_velocity[0]", "0"),
    (nf.Friction, "smoothing_velocity", -0.05, "friction.smoothing_velocity[0]", "-0.05"),
    (nf.FrictionCompensator, "coulomb", -1.0, "compensator.coulomb[0]", "-1"),
    (nf.FrictionCompensator, "viscous", INF, "compensator.viscous[0]", "inf"),
    (nf.FrictionCompensator, "smoothing_velocity", 0.0, "compensator.smoothing_velocity[0]", "0"),
    (nf.ForceSensor, "noise_std", -0.1, "sensor.noise_std", "-0.1"),
    (nf.ForceSensor, "resolution", NAN, "sensor.resolution", "nan"),
]
# Fields that are not C++ values, checked here (the start and the explicit pose for shape; the
# drive's names; the sensor's seed), or checked where the control rate is known (the filter's
# cutoff and order: tests/python/test_real_robot.py).
PYTHON_ONLY_FIELDS = {
    (nf.InitialPoseSettings, "seed"),
    (nf.InitialPoseSettings, "q"),
    (nf.Drive, "transmission"),
    (nf.Drive, "measure"),
    (nf.ForceSensor, "seed"),
    (nf.ForceSensor, "cutoff_hz"),
    (nf.ForceSensor, "order"),
}


@pytest.mark.parametrize(
    ("struct", "name", "value", "field", "shown"),
    PYTHON_CASES,
    ids=[f"{case[0].__name__}.{case[1]}" for case in PYTHON_CASES],
)
def test_python_struct_names_the_field_and_value(
    struct: type, name: str, value: Any, field: str, shown: str
) -> None:
    _expect(lambda: struct(**{name: value}), field, shown)
    struct()  # the defaults (read from the extension) are valid


def test_every_python_struct_field_has_a_case() -> None:
    covered = {(case[0], case[1]) for case in PYTHON_CASES} | PYTHON_ONLY_FIELDS
    for struct in {case[0] for case in PYTHON_CASES}:
        names = {
            f.name for f in dataclasses.fields(struct) if f.init and not f.name.startswith("_")
        }
        assert names == {name for s, name in covered if s is struct}, struct


def test_gain_messages_show_why() -> None:
    message = _expect(
        lambda: nf.ControllerGains(kp=[[1, 0], [0, -1]]), "gains.kp", "[[1, 0], [0, -1]]"
    )
    assert message.endswith("(eigenvalues -1, 1)"), message
    message = _expect(
        lambda: nf.ControllerGains(kv=[[1, 2], [3, 1]]), "gains.kv", "[[1, 2], [3, 1]]"
    )
    assert message.endswith("(not symmetric: 2 != 3)"), message


def test_path_ramp_longer_than_the_travel() -> None:
    _expect(
        lambda: nf.TaskPath(x_start=0.0, x_end=0.01, speed=1.0, ramp_time=0.5),
        "path.ramp_time",
        "0.5",
    )


@pytest.mark.parametrize(
    ("struct", "name", "value"),
    [
        (nf.Wall, "stiffness", "1e4"),
        (nf.Wall, "y", True),
        (nf.Obstacle, "radius", None),
        (nf.Obstacle, "center", "ab"),
        (nf.ControllerGains, "kn", np.array(True)),
        (nf.ControllerGains, "kp", [[1j, 0], [0, 1]]),
        (nf.SecondaryTask, "w_man", [1.0]),
        (nf.TaskPath, "speed", "fast"),
        (nf.InitialPoseSettings, "max_iterations", 20000.0),
        (nf.InitialPoseSettings, "gain", False),
    ],
)
def test_python_struct_wrong_type_is_type_error(struct: type, name: str, value: Any) -> None:
    with pytest.raises(TypeError, match=rf"\b{name}\b"):
        struct(**{name: value})


# ---- the controller's options (bare names), its input limits and the plant step ----
CONTROLLER_CASES: list[tuple[dict[str, Any], str, str]] = [
    ({"control_period": 0.0}, "control_period", "0"),
    ({"posture": [0.0, 0.0, NAN, 0.0]}, "posture[2]", "nan"),
    ({"posture_stiffness": -1.0}, "posture_stiffness", "-1"),
    ({"posture_damping": -2.0}, "posture_damping", "-2"),
    ({"singularity_warning": 1.0}, "singularity_warning", "1"),
    ({"regularization_onset": 0.06}, "regularization_onset", "0.06"),
    ({"safe_damping": -1.0}, "safe_damping", "-1"),
    ({"hold_cycles": -1}, "hold_cycles", "-1"),
    ({"torque_limit": [1.0, 1.0, -3.0, 1.0]}, "torque_limit[2]", "-3"),
    ({"torque_rate_limit": 0.0}, "torque_rate_limit[0]", "0"),
    *(
        ({"input_limits": {key: 0.0}}, f"input_limits.{key}", "0")
        for key in nf.control.INPUT_LIMIT_FIELDS
    ),
]


@pytest.mark.parametrize(
    ("kwargs", "field", "shown"), CONTROLLER_CASES, ids=[case[1] for case in CONTROLLER_CASES]
)
def test_controller_option_names_the_field_and_value(
    kwargs: dict[str, Any], field: str, shown: str
) -> None:
    _expect(lambda: nf.Controller(_robot(), **kwargs), field, shown)


def test_every_controller_option_has_a_case() -> None:
    options = _core.ControllerOptions(4)
    fields = {name for name in dir(options) if not name.startswith("_") and name != "validate"}
    names = {re.sub(r"\[\d+\]$", "", case[1]).split(".")[0] for case in CONTROLLER_CASES}
    # The enums are set from their names (checked in Python, ValueError "must be one of").
    assert fields - names == {"inverse", "null_space_law", "safe_mode"}
    limits = {name for name in dir(_core.InputLimits()) if not name.startswith("_")} - {"validate"}
    assert set(nf.control.INPUT_LIMIT_FIELDS) == limits


def test_controller_enum_names_and_types() -> None:
    for key in ("inverse", "null_space_law", "safe_mode"):
        with pytest.raises(ValueError, match=rf"^{key} must be one of"):
            nf.Controller(_robot(), **{key: "nonsense"})
    with pytest.raises(TypeError, match=r"^hold_cycles must be an integer"):
        nf.Controller(_robot(), hold_cycles=2.5)
    with pytest.raises(TypeError, match=r"^posture_stiffness must be a real number"):
        nf.Controller(_robot(), posture_stiffness="20")


def test_plant_step() -> None:
    environment = nf.Environment(nf.Wall())
    _expect(lambda: nf.Plant(_robot(), environment, 0.0), "dt", "0")
    _expect(lambda: nf.Plant(_robot(), environment, NAN), "dt", "nan")
    with pytest.raises(TypeError, match=r"^dt must be a real number"):
        nf.Plant(_robot(), environment, "1e-4")


def test_environment_names_bar_i() -> None:
    good, bad = _core.Obstacle(), _core.Obstacle()
    bad.radius = -1.0
    _expect(
        lambda: _core.Environment(False, _core.Wall(), [good, bad]), "obstacles[1].radius", "-1"
    )
    wall = _core.Wall()
    wall.v_eps = 0.0
    _expect(lambda: _core.Environment(True, wall, [good]), "wall.v_eps", "0")
    _core.Environment(False, wall, [good])  # no wall: its values are not used


def test_scenario_names_the_field(tmp_path: Any) -> None:
    paper = nf.paper_scenario()
    _expect(lambda: paper.with_changes(max_joint_speed=0.0), "settings.max_joint_speed", "0")
    _expect(lambda: paper.with_changes(posture_damping=-1.0), "controller.posture_damping", "-1")
    _expect(
        lambda: paper.with_changes(regularization_onset=0.1),
        "controller.regularization_onset",
        "0.1",
    )
    _expect(lambda: paper.with_changes(plant_dt=-1e-4), "dt", "-1e-04")
    _expect(lambda: paper.with_changes(control_rate=-1000.0), "controller.control_period", "-0.001")
    file = tmp_path / "bars.toml"
    file.write_text(
        "[[obstacles]]\nradius = 0.02\n[[obstacles]]\nradius = -1.0\n", encoding="utf-8"
    )
    _expect(lambda: nf.load_scenario(file), "obstacles[1].radius", "-1")
    file.write_text("[wall]\nstiffness = -1.0\n", encoding="utf-8")
    _expect(lambda: nf.load_scenario(file), "wall.stiffness", "-1")
    file.write_text("[path]\nspeed = 0.0\n", encoding="utf-8")
    _expect(lambda: nf.load_scenario(file), "path.speed", "0")
    file.write_text("[initial]\ntolerance = 0.0\n", encoding="utf-8")
    _expect(lambda: nf.load_scenario(file), "initial.tolerance", "0")
    file.write_text("[gains]\nkn = -1.0\n", encoding="utf-8")
    _expect(lambda: nf.load_scenario(file), "gains.kn", "-1")
    file.write_text("[secondary]\nk_o = nan\n", encoding="utf-8")
    _expect(lambda: nf.load_scenario(file), "secondary.k_o", "nan")


# ---- the _core structs themselves: every field, default and custom names ----
def _float_fields(core: Any) -> list[tuple[str, int]]:
    """(field, index) of every float entry of a struct (index -1 for a scalar)."""
    out = []
    for name in sorted(dir(core)):
        if name.startswith("_") or callable(getattr(core, name)):
            continue
        value = getattr(core, name)
        if isinstance(value, float):
            out.append((name, -1))
        elif isinstance(value, np.ndarray) and value.ndim == 1:
            out.extend((name, i) for i in range(value.shape[0]))
    return out


CORE_STRUCTS = {
    "Wall": "wall",
    "Obstacle": "obstacle",
    "SecondaryTask": "secondary",
    "TaskPath": "path",
    "SimulationSettings": "settings",
    "InitialPoseSettings": "initial",
    "InputLimits": "input_limits",
    "ControllerOptions3": "",
    "ControllerOptions7": "",
}


def _core_struct_type(struct_name: str) -> Callable[[], Any]:
    """The default constructor of a ``_core`` struct; ``ControllerOptions<n>`` for n joints."""
    if struct_name.startswith("ControllerOptions"):
        return partial(_core.ControllerOptions, int(struct_name.removeprefix("ControllerOptions")))
    return getattr(_core, struct_name)


@pytest.mark.parametrize("struct_name", sorted(CORE_STRUCTS))
def test_core_struct_each_float_field_nan(struct_name: str) -> None:
    struct = _core_struct_type(struct_name)
    default = CORE_STRUCTS[struct_name]
    struct().validate()  # the defaults are valid
    fields = _float_fields(struct())
    assert fields, struct_name
    for name, index in fields:
        for prefix, shown_prefix in ((None, default), ("custom", "custom"), ("", "")):
            core = struct()
            if index < 0:
                setattr(core, name, NAN)
            else:
                array = np.array(getattr(core, name))
                array[index] = NAN
                setattr(core, name, array)
            field = name if index < 0 else f"{name}[{index}]"
            full = f"{shown_prefix}.{field}" if shown_prefix else field
            build = core.validate if prefix is None else (lambda c=core, p=prefix: c.validate(p))
            _expect(build, full, "nan")


@pytest.mark.parametrize(
    ("struct_name", "field", "value", "full"),
    [
        ("InitialPoseSettings", "max_iterations", 0, "initial.max_iterations"),
        ("ControllerOptions4", "hold_cycles", -1, "hold_cycles"),
    ],
)
def test_core_struct_integer_fields(struct_name: str, field: str, value: int, full: str) -> None:
    core = _core_struct_type(struct_name)()
    setattr(core, field, value)
    _expect(core.validate, full, str(value))


def test_core_gains_each_matrix() -> None:
    for name in ("kp", "kv", "kf"):
        core = _core.ControllerGains()
        setattr(core, name, np.array([[1.0, 0.0], [0.0, NAN]]))
        _expect(core.validate, f"gains.{name}", "[[1, 0], [0, nan]]")
        _expect(lambda c=core: c.validate("g"), f"g.{name}", "[[1, 0], [0, nan]]")
    core = _core.ControllerGains()
    core.kn = NAN
    _expect(core.validate, "gains.kn", "nan")
    _core.ControllerGains().validate()
