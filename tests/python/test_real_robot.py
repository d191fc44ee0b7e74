"""The real robot (docs/real_robot.md): its promises against independent references.

- With every effect off the compiled loop is simulate()'s, to the bit.
- The rigid limit: as the belts stiffen a decade at a time (constant damping ratio, the step the
  drive asks for), the metrics approach the rigid drive's; the plant warns when the step is too
  long for the belts.
- A compensator that knows the friction cancels it (to 5 %); the default one helps.
- The default real-robot run: ok, its errors at least twice the ideal run's, and the bar's effect
  on the TCP error and force at least three times the ideal run's.
- The noise is seeded; the controller's model has the drive's reflected inertia; bad input is
  refused naming the key; files and logs round-trip.
"""

from __future__ import annotations

import itertools
import math
import warnings

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core
from nsforce.real_robot import StiffDriveWarning

KEYS = (
    "tangential_error_max_mm",
    "tangential_error_rms_mm",
    "force_error_max_n",
    "force_error_rms_n",
    "obstacle_force_peak_n",
    "obstacle_force_mean_contact_n",
)
FLOORS = {key: 0.05 for key in KEYS}  # 0.05 mm, 0.05 N


def metrics(scenario: nf.Scenario) -> dict[str, float]:
    result = nf.simulate(scenario)
    assert result.status == "ok"
    return {key: float(result.metrics()[key]) for key in KEYS}


def close(a: dict[str, float], b: dict[str, float], relative: float = 0.05) -> list[str]:
    """The metrics of ``a`` farther from ``b`` than ``relative`` (or the floors)."""
    return [k for k in KEYS if abs(a[k] - b[k]) > max(relative * abs(b[k]), FLOORS[k])]


def test_every_effect_off_is_the_ideal_loop_to_the_bit():
    scenario = nf.paper_scenario()
    assert scenario._effects is None  # no effect: simulate() takes the ideal loop
    controller, plant, path, q0, dq0, settings = scenario._core_job()
    ideal = _core.simulate(controller, plant, path, q0, dq0, settings)
    real = _core.simulate_real_robot(
        controller, plant, _core.RealRobotEffects(), path, q0, settings
    )
    for name in ("time", "q", "dq", "torque", "x", "force", "obstacle_force", "status"):
        assert np.array_equal(np.array(getattr(real.base, name)), np.array(getattr(ideal, name)))
    assert real.base.plant_steps == ideal.plant_steps


def _belt(stiffness: float) -> tuple[nf.Drive, float]:
    """A drive of that stiffness at the default drive's damping ratio, and its plant step."""
    default = nf.Drive()
    reflected = default.gear_ratio**2 * default.motor_inertia
    zeta = default.damping / (2.0 * math.sqrt(default.stiffness * reflected))
    damping = 2.0 * zeta * math.sqrt(stiffness * reflected)
    step = min(1e-4, 0.4 / math.sqrt(stiffness / reflected), 0.4 * reflected / damping)
    return nf.Drive(stiffness=stiffness, damping=damping), 1e-3 / math.ceil(1e-3 / step)


def test_the_rigid_limit():
    rigid = metrics(nf.paper_scenario().with_changes(drive=nf.Drive(stiffness=math.inf)))
    differences = []
    for stiffness in (1e3, 1e4, 1e5, 1e6):
        drive, step = _belt(stiffness)
        with warnings.catch_warnings():
            warnings.simplefilter("error", StiffDriveWarning)  # the step suits the belts
            scenario = nf.paper_scenario().with_changes(drive=drive, plant_dt=step)
        m = metrics(scenario)
        differences.append({k: abs(m[k] - rigid[k]) for k in KEYS})
    assert not close(m, rigid), (m, rigid)
    for before, after in itertools.pairwise(differences[1:]):
        for key in KEYS:  # falls at least 2x a decade over the last two decades
            assert after[key] <= before[key] / 2, (key, before[key], after[key])
    # The plant warns when its step is too long for the belts.
    with pytest.warns(StiffDriveWarning, match="plant_dt"):
        nf.paper_scenario().with_changes(drive=_belt(1e8)[0])


def test_a_compensator_that_knows_the_friction_cancels_it():
    friction = nf.Friction(stribeck=0.0)  # the compensator's model has no Stribeck term
    base = nf.paper_scenario().with_changes(drive=nf.Drive())
    frictionless = metrics(base)
    compensated = metrics(
        base.with_changes(friction=friction, compensator=nf.FrictionCompensator.exact(friction))
    )
    assert not close(compensated, frictionless), (compensated, frictionless)
    # The default compensator (80 % of the default friction, a wider dead-band) helps.
    rigid = base.with_changes(drive=nf.Drive(stiffness=math.inf), friction=nf.Friction())
    plain = metrics(rigid)
    helped = metrics(rigid.with_changes(compensator=nf.FrictionCompensator()))
    assert helped["tangential_error_max_mm"] < plain["tangential_error_max_mm"]


def _bar_effect(real_robot: bool) -> tuple[float, float]:
    """The bar's effect: max over time of the TCP error's and force's change by the bar."""
    runs = [
        nf.simulate(nf.paper_scenario(real_robot=real_robot, obstacle=obstacle))
        for obstacle in (True, False)
    ]
    n = min(len(r.t) for r in runs)
    window = runs[0].t[:n] >= 0.2
    error = [(r.x_desired - r.x)[:n, 0][window] for r in runs]
    force = [r.force[:n, 1][window] for r in runs]
    return 1e3 * float(np.max(np.abs(error[0] - error[1]))), float(
        np.max(np.abs(force[0] - force[1]))
    )


def test_the_default_real_robot_degrades_as_the_paper_describes():
    ideal = nf.simulate(nf.paper_scenario())
    real = nf.simulate(nf.paper_scenario(real_robot=True))
    assert real.status == "ok"
    for key in ("tangential_error_max_mm", "force_error_max_n"):
        assert real.metrics()[key] >= 2.0 * ideal.metrics()[key], key
    ideal_error, ideal_force = _bar_effect(False)
    real_error, real_force = _bar_effect(True)
    assert real_error >= 3.0 * ideal_error, (real_error, ideal_error)
    assert real_force >= 3.0 * ideal_force, (real_force, ideal_force)


def test_the_real_robot_is_500_hz_with_every_effect():
    scenario = nf.paper_scenario(real_robot=True)
    assert scenario.control_rate == 500.0
    assert scenario.control_delay == 1
    for name in ("drive", "friction", "compensator", "sensor"):
        assert getattr(scenario, name) is not None
    result = nf.simulate(scenario)
    assert result.t[1] - result.t[0] == pytest.approx(2e-3)
    # The controller saw the filtered reading, not the true force.
    assert not np.array_equal(result.measured_force, result.force)
    lag = result.measured_force[:, 1] - result.force[:, 1]
    assert 0.0 < float(np.sqrt(np.mean(lag**2))) < 0.5  # it follows, a little late


def test_the_noise_is_seeded():
    base = nf.paper_scenario(obstacle=False).with_changes(sensor=nf.ForceSensor(seed=7))
    first, again = nf.simulate(base), nf.simulate(base)
    other = nf.simulate(base.with_changes(sensor=nf.ForceSensor(seed=8)))
    assert np.array_equal(first.measured_force, again.measured_force)
    assert np.array_equal(first.q, again.q)
    assert not np.array_equal(first.measured_force, other.measured_force)
    # The readings sit on the sensor's grid before the filter: the filtered ones do not.
    resolution = nf.ForceSensor().resolution
    assert not np.allclose(
        first.measured_force / resolution, np.round(first.measured_force / resolution)
    )


def test_the_controller_models_the_reflected_motor_inertia():
    for transmission in ("joint", "absolute"):
        drive = nf.Drive(transmission=transmission, gear_ratio=(6.0, 5.0, 4.0, 3.0))
        scenario = nf.paper_scenario().with_changes(drive=drive)
        q = np.asarray(scenario.initial_q)
        t = np.tril(np.ones((4, 4))) if transmission == "absolute" else np.eye(4)
        reflected = t.T @ np.diag(np.array([6.0, 5.0, 4.0, 3.0]) ** 2 * drive.motor_inertia) @ t
        np.testing.assert_allclose(
            scenario.model.mass_matrix(q), scenario.robot.mass_matrix(q) + reflected, atol=1e-15
        )
        assert np.array_equal(scenario.robot.rotor_inertia, np.zeros((4, 4)))
    # The plant's robot may not have one under a drive (the drive models the motors).
    robot = nf.PlanarRobot.paper().with_rotor_inertia(0.01 * np.eye(4))
    with pytest.raises(ValueError, match="rotor_inertia"):
        nf.paper_scenario().with_changes(robot=robot, drive=nf.Drive())


@pytest.mark.parametrize(
    ("changes", "key"),
    [
        (lambda: {"drive": nf.Drive(stiffness=-300.0)}, "drive.stiffness[0]"),
        (
            lambda: {"drive": nf.Drive(motor_inertia=(3e-3, -1e-3, 3e-3, 3e-3))},
            "drive.motor_inertia[1]",
        ),
        (lambda: {"drive": nf.Drive(gear_ratio=0.0)}, "drive.gear_ratio[0]"),
        (lambda: {"drive": nf.Drive(damping=(0.5, 0.5))}, "drive.damping"),
        (lambda: {"sensor": nf.ForceSensor(cutoff_hz=500.0)}, "sensor.cutoff_hz"),
        (
            lambda: {"control_rate": 500.0, "sensor": nf.ForceSensor(cutoff_hz=250.0)},
            "sensor.cutoff_hz",
        ),
        (lambda: {"control_delay": 1.5}, "rates.control_delay"),
        (lambda: {"control_delay": -1}, "rates.control_delay"),
        (lambda: {"sensor": nf.ForceSensor(noise_std=-0.1)}, "sensor.noise_std"),
        (lambda: {"sensor": nf.ForceSensor(order=3)}, "sensor.order"),
        (lambda: {"friction": nf.Friction()}, "[friction]"),
        (lambda: {"compensator": nf.FrictionCompensator()}, "[compensator]"),
        (
            lambda: {"drive": nf.Drive(), "friction": nf.Friction(smoothing_velocity=0.0)},
            "friction.smoothing_velocity[0]",
        ),
    ],
)
def test_bad_input_names_the_key(changes, key):
    """Refused where it is given: the table (a value of its own) or the scenario (with the rate,
    the joint count or another table)."""
    with pytest.raises(ValueError, match=key.replace("[", r"\[").replace("]", r"\]")):
        nf.paper_scenario().with_changes(**changes())


@pytest.mark.parametrize(
    ("table", "key"),
    [
        ('[drive]\ntransmission = "belt"\n', "drive.transmission"),
        ('[drive]\nmeasure = "tcp"\n', "drive.measure"),
        ("[drive]\nstiffness = -1.0\n", "drive.stiffness[0]"),
        ('[drive]\nstiffness = "stiff"\n', "drive.stiffness"),
        ("[drive]\nspring = 1.0\n", "spring"),
        ("[sensor]\nseed = 1.5\n", "sensor.seed"),
        ("[rates]\ncontrol_delay = 0.5\n", "rates.control_delay"),
    ],
)
def test_bad_files_name_the_key(tmp_path, table, key):
    path = tmp_path / "bad.toml"
    path.write_text("[wall]\ny = 0.65\n" + table, encoding="utf-8")
    with pytest.raises((ValueError, TypeError), match=key.replace("[", r"\[").replace("]", r"\]")):
        nf.load_scenario(path)


def test_the_real_robot_file_repeats_the_run(tmp_path):
    scenario = nf.paper_scenario(real_robot=True)
    scenario.to_toml(tmp_path / "real.toml")
    loaded = nf.load_scenario(tmp_path / "real.toml")
    assert loaded == scenario
    first, second = nf.simulate(scenario), nf.simulate(loaded)
    assert np.array_equal(first.q, second.q)
    assert np.array_equal(first.measured_force, second.measured_force)
    first.save(tmp_path / "log.npz")
    back = nf.load_result(tmp_path / "log.npz")
    assert np.array_equal(back.motor_torque, first.motor_torque)
    assert np.array_equal(back.measured_obstacle_force, first.measured_obstacle_force)
    assert nf.load_result(tmp_path / "log.npz").metrics() == first.metrics()


def test_a_rigid_drive_file_takes_infinity(tmp_path):
    path = tmp_path / "rigid.toml"
    path.write_text("[wall]\ny = 0.65\n[drive]\nstiffness = inf\n", encoding="utf-8")
    scenario = nf.load_scenario(path)
    assert scenario.drive is not None
    assert scenario.drive.rigid
    assert nf.simulate(scenario).status == "ok"


def test_a_scenario_beyond_the_stability_check_warns():
    with warnings.catch_warnings():
        warnings.simplefilter("error", nf.ForceLoopWarning)
        nf.paper_scenario(real_robot=True)  # the default is within it
    light = nf.Drive(motor_inertia=1e-3)  # the motor mode with 2 ms of delay and no friction
    with pytest.warns(nf.ForceLoopWarning, match="UNSTABLE"):
        scenario = nf.paper_scenario(real_robot=True).with_changes(
            drive=light, friction=None, compensator=None
        )
    # ... and the run says so: the motor torques oscillate at their limit.
    result = nf.simulate(scenario)
    assert np.max(np.abs(result.motor_torque)) >= nf.Drive().torque_limit


def test_a_sweep_of_the_real_robot_runs_its_effects():
    """Each row of a real-robot sweep is nf.simulate of its point (the effects on), not the ideal
    loop the compiled batch runs; the batch refuses such a scenario by name."""
    base = nf.paper_scenario(real_robot=True, obstacle=False)
    sweep = nf.Sweep(base, [{"name": "drive.stiffness", "values": [300.0, 3000.0]}])
    table = nf.run_sweep(sweep, threads=2)
    assert list(table["status"]) == ["ok", "ok"]
    for index in range(len(sweep)):
        scenario = sweep.scenario(index)
        assert scenario.drive.stiffness == (300.0, 3000.0)[index]
        expected = nf.simulate(scenario).metrics()
        assert table.loc[index, "tangential_error_max_mm"] == pytest.approx(
            expected["tangential_error_max_mm"], rel=1e-12
        )
    ideal = nf.simulate(nf.paper_scenario(obstacle=False)).metrics()["tangential_error_max_mm"]
    assert table.loc[0, "tangential_error_max_mm"] > 10 * ideal
    with pytest.raises(ValueError, match="real robot's effects"):
        nf.simulate_batch([base])
