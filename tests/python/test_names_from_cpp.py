"""Names and defaults come from the extension: one list, one place per value.

Status flags, enum names and metric names are read from ``_core``; every default of a Python
signature equals the default of the C++ struct it configures; ``nf.Path`` is the deprecated name of
``nf.TaskPath``; the initial-pose failure is the extension's exception.
"""

from __future__ import annotations

import dataclasses
import inspect

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core
from nsforce.simulation import METRIC_NAMES


def test_status_is_built_from_the_cpp_flags() -> None:
    assert [(flag.name, flag.value) for flag in nf.Status] == [
        (name.upper(), value) for name, value in _core.STATUS_FLAGS if value != 0
    ]
    assert nf.Status.OK == 0
    assert dict(_core.STATUS_FLAGS)["ok"] == 0
    assert nf.Status.INVALID_INPUT == 1
    assert nf.Status.NEAR_SINGULAR | nf.Status.SATURATED == 6
    assert issubclass(nf.Status, int)


def test_enum_and_metric_names_are_the_extensions() -> None:
    assert tuple(_core.InverseType.__members__) == nf.control.INVERSES
    assert tuple(_core.NullSpaceLaw.__members__) == nf.control.NULL_SPACE_LAWS
    assert tuple(_core.SafeMode.__members__) == nf.control.SAFE_MODES
    assert nf.control.INVERSES == ("dynamically_consistent", "moore_penrose")
    assert tuple(_core.METRIC_NAMES) == METRIC_NAMES
    assert len(METRIC_NAMES) == 11
    assert METRIC_NAMES[-1] == "stable"
    assert list(nf.simulate(nf.paper_scenario(obstacle=False)).metrics()) == list(METRIC_NAMES)


def test_initial_pose_error_is_the_extensions() -> None:
    assert nf.InitialPoseError is _core.InitialPoseError
    assert issubclass(nf.InitialPoseError, ValueError)
    assert nf.scenarios.InitialPoseError is _core.InitialPoseError


def test_path_is_a_deprecated_alias_of_task_path() -> None:
    with pytest.warns(
        DeprecationWarning, match=r"nsforce\.Path is deprecated; use nsforce\.TaskPath"
    ):
        alias = nf.Path
    assert alias is nf.TaskPath
    assert "Path" not in nf.__all__
    assert "TaskPath" in nf.__all__
    with pytest.raises(AttributeError, match="no attribute 'Nothing'"):
        _ = nf.Nothing  # type: ignore[attr-defined]


def _same(a: object, b: object) -> bool:
    return bool(np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float)))


@pytest.mark.parametrize(
    ("struct", "core"),
    [
        (nf.Wall, _core.Wall()),
        (nf.Obstacle, _core.Obstacle()),
        (nf.ControllerGains, _core.ControllerGains()),
        (nf.SecondaryTask, _core.SecondaryTask()),
        (nf.TaskPath, _core.TaskPath()),
        (nf.InitialPoseSettings, _core.InitialPoseSettings()),
    ],
    ids=lambda value: getattr(value, "__name__", ""),
)
def test_dataclass_defaults_are_the_cpp_defaults(struct: type, core: object) -> None:
    instance = struct()
    for field in dataclasses.fields(struct):
        if field.init and not field.name.startswith("_") and hasattr(core, field.name):
            assert _same(getattr(instance, field.name), getattr(core, field.name)), field.name


def test_controller_and_scenario_defaults_are_the_cpp_defaults() -> None:
    options = _core.ControllerOptions(4)
    signature = inspect.signature(nf.Controller)
    for name, parameter in signature.parameters.items():
        if parameter.default is inspect.Parameter.empty or parameter.default is None:
            continue
        expected = getattr(options, name)
        expected = getattr(expected, "name", expected)  # enums by name
        assert parameter.default == expected, name
    settings = _core.SimulationSettings()
    scenario = nf.Scenario.__dataclass_fields__
    assert scenario["control_rate"].default == 1.0 / settings.control_period
    assert scenario["plant_dt"].default == _core.DEFAULT_PLANT_STEP
    assert scenario["max_joint_speed"].default == settings.max_joint_speed
    for name in ("posture_stiffness", "posture_damping", "singularity_warning"):
        assert scenario[name].default == getattr(options, name), name
    assert scenario["regularization_onset"].default == options.regularization_onset
    assert scenario["inverse"].default == options.inverse.name
    assert scenario["null_space_law"].default == options.null_space_law.name
    paper = inspect.signature(nf.paper_scenario).parameters
    assert paper["kn"].default == _core.ControllerGains().kn
    # None: the experiment's own rate, the C++ default for the ideal run (500 Hz: the real robot).
    assert paper["control_rate"].default is None
    assert nf.paper_scenario().control_rate == 1.0 / settings.control_period
    reference = nf.TaskReference([0.0, 0.0])
    core_reference = _core.TaskReference()
    for name in ("velocity", "acceleration", "force"):
        assert _same(getattr(reference, name), getattr(core_reference, name)), name


def test_a_scenario_builds_its_job_once() -> None:
    scenario = nf.paper_scenario(obstacle=False)
    job = scenario._core_job()
    assert job is scenario._core_job()
    _controller, plant, path, q0, dq0, settings = job
    assert np.array_equal(q0, scenario.initial_q)
    assert not np.any(dq0)
    assert settings.duration == scenario.duration
    assert settings.control_period == scenario.control_period
    assert settings.max_joint_speed == scenario.max_joint_speed
    assert path is scenario.path._core
    assert plant is scenario.plant()._core
    # Two runs of the same job are the same run (simulate works on copies).
    first, second = nf.simulate(scenario), nf.simulate(scenario)
    assert np.array_equal(first.q, second.q)
    assert first.metrics() == second.metrics()
