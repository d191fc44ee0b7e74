"""The force loop's stability check (nsforce.force_loop_stability) against its references.

- the model itself: ZOH against closed forms, the filter against the bilinear transform evaluated
  on the analog prototype, the continuous-time limit against the normal loop's characteristic
  polynomial, the one-period map against a direct time-domain simulation of the described loop,
  the joint-space model against the normal one and against the one-period linearisation of the
  C++ controller and plant themselves;
- the verdict against closed-loop runs on both sides of the model's boundary: run_is_stable()
  takes any scenario (the gains in RUN_CASES; the delay with and without a drive, the wall
  stiffness with a delay and a filter, the filter's cutoff and the real robot's friction below).
"""

from __future__ import annotations

import dataclasses
import math
from types import SimpleNamespace

import nsforce as nf
import numpy as np
import pytest
from nsforce.force_loop_model import (
    butterworth_lowpass,
    joint_loop_matrix,
    normal_loop_matrix,
    sampled_loop_matrix,
    spectral_radius,
    zero_order_hold,
)
from nsforce.force_loop_stability import (
    ForceLoopWarning,
    controller_linearisation,
    force_loop_stability,
)
from nsforce.status import Status

# Scenarios beyond the check are built on purpose: their warning is what the check says.
pytestmark = pytest.mark.filterwarnings("ignore::nsforce.ForceLoopWarning")

# A stroke of 0.1 mm, held: the loop stays at the start pose, where the model is linearised (along
# the paper's 0.6 m the normal mass, and with it the boundary, changes).
SHORT_PATH = nf.TaskPath(x_end=-0.3499, speed=1e-3, ramp_time=0.05, wait=0.05, hold=0.4)
SATURATED = int(Status.SATURATED)
MASS = 0.41  # kg, about the paper arm's normal mass at its start pose


def short_scenario(**changes: object) -> nf.Scenario:
    return nf.Scenario(obstacles=(), path=SHORT_PATH, **changes)


class WithExtras:
    """A scenario with the attributes the loop does not have yet (control_delay, sensor, drive)."""

    def __init__(self, scenario: nf.Scenario, **extras: object) -> None:
        self._scenario = scenario
        self.__dict__.update(extras)

    def __getattr__(self, name: str) -> object:
        return getattr(self._scenario, name)


# ---- the closed-loop runs ----


def run_is_stable(scenario: nf.Scenario, kick: float = -0.2) -> bool:
    """Whether the closed-loop run of `scenario` is stable.

    The run starts off its equilibrium by `kick` N of wall force (the pose moved along the
    normal), so that an unstable mode starts well above round-off. Stable: status "ok" and the
    force's envelope about its mean over the last 0.1 s below half of that over the first 0.05 s
    (it decays; about the final mean, not F_d, because a drive leaves a static force error of its
    own), and the same of the motor torques with a drive, and no torque limit reached; an unstable
    loop diverges, leaves the wall, keeps oscillating or buzzes its motors at their limit.
    """
    q0 = np.asarray(scenario.initial_q)
    jn = scenario.robot.jacobian(q0)[1]
    shift = jn * (kick / scenario.wall.stiffness) / float(jn @ jn)
    kicked = scenario.with_changes(
        initial=dataclasses.replace(scenario.initial, q=tuple(q0 + shift))
    )
    result = nf.simulate(kicked)
    if result.status != "ok":
        return False
    if np.any(result.controller_status & SATURATED):
        return False
    last = result.t > result.t[-1] - 0.1
    first = result.t < result.t[0] + 0.05
    signals = [result.force[:, 1:2]]
    if result.motor_torque is not None:  # a motor mode barely moves the links
        signals.append(result.motor_torque)
    for signal in signals:
        error = np.abs(signal - signal[last].mean(axis=0)).max(axis=1)
        if not error[last].max() < 0.5 * error[first].max():
            return False
    return True


def boundary(radius_of: object, low: float, high: float) -> float:
    """The value where radius_of(value) crosses 1, by bisection (stable at low, not at high)."""
    assert radius_of(low) < 1.0 <= radius_of(high)
    for _ in range(50):
        mid = math.sqrt(low * high)
        low, high = (mid, high) if radius_of(mid) < 1.0 else (low, mid)
    return low


def _gains(kv: float = 120.0, kf: float = 1.0) -> nf.ControllerGains:
    return nf.ControllerGains(kv=np.diag([100.0, kv]), kf=np.diag([0.0, kf]))


# Each case: (name, the scenario at a value, the value's stable and unstable bracket).
RUN_CASES = [
    ("Kv normal, 1 kHz", lambda v: short_scenario(gains=_gains(kv=v)), (500.0, 5000.0)),
    (
        "Kv normal, 500 Hz",
        lambda v: short_scenario(gains=_gains(kv=v), control_rate=500.0),
        (200.0, 5000.0),
    ),
    ("Kf normal, default wall", lambda v: short_scenario(gains=_gains(kf=v)), (1.0, 500.0)),
    (
        "Kf normal, wall 1e5 N/m",
        lambda v: short_scenario(gains=_gains(kf=v), wall=nf.Wall(stiffness=1e5)),
        (1.0, 50.0),
    ),
    (
        "wall stiffness, Kf 3",
        lambda v: short_scenario(gains=_gains(kf=3.0), wall=nf.Wall(stiffness=v)),
        (1e4, 2e6),
    ),
]


@pytest.mark.parametrize(("name", "make", "bracket"), RUN_CASES, ids=[c[0] for c in RUN_CASES])
def test_verdict_matches_runs_across_the_boundary(name, make, bracket):
    # The boundary from the model alone (the low-level normal loop at the scenario's numbers)...
    reference = force_loop_stability(make(bracket[0]))
    assert reference.model == "normal"

    def radius(value: float) -> float:
        s = make(value)
        return spectral_radius(
            normal_loop_matrix(
                reference.normal_mass,
                s.gains.kv[1][1],
                s.gains.kf[1][1],
                s.wall.stiffness,
                s.wall.damping,
                s.control_period,
            )
        )

    edge = boundary(radius, *bracket)
    # ...then the scenario's verdict and its run just inside and just outside.
    inside, outside = make(0.8 * edge), make(1.25 * edge)
    assert force_loop_stability(inside).stable
    assert not force_loop_stability(outside).stable
    assert run_is_stable(inside), f"{name}: the run at 0.8 x the boundary {edge:.4g} is unstable"
    assert not run_is_stable(outside), f"{name}: the run at 1.25 x {edge:.4g} is stable"


# ---- the real robot's loop: delay, drive, filter (the verdict against runs) ----


def _quiet(cutoff_hz: float) -> nf.ForceSensor:
    return nf.ForceSensor(noise_std=0.0, resolution=0.0, cutoff_hz=cutoff_hz)


@pytest.mark.parametrize(
    ("name", "scenario", "lowest_unstable"),
    [
        # The drive's motor mode (the Kv rows on the motor encoders through r^2 B): D = 5.
        ("default drive, 1 kHz", short_scenario(drive=nf.Drive()), 5),
        # The rigid normal loop: unstable from D = 12 (0.8 x / 1.25 x: 9 and 14).
        ("rigid, 1 kHz", short_scenario(), 12),
    ],
)
def test_delay_boundary_matches_runs(name, scenario, lowest_unstable):
    verdict = force_loop_stability(scenario)
    assert verdict.delay_margin == lowest_unstable - 1
    sides = (lowest_unstable - 1, lowest_unstable) if lowest_unstable < 10 else (9, 14)
    stable, unstable = (scenario.with_changes(control_delay=d) for d in sides)
    assert force_loop_stability(stable).stable
    assert not force_loop_stability(unstable).stable
    assert run_is_stable(stable), f"{name}: the run at delay {sides[0]} is unstable"
    assert not run_is_stable(unstable), f"{name}: the run at delay {sides[1]} is stable"


def test_wall_stiffness_boundary_with_delay_and_filter_matches_runs():
    s = short_scenario(control_delay=2, sensor=_quiet(100.0))
    edge = s.wall.stiffness * force_loop_stability(s).stiffness_margin
    assert 1e5 < edge < 1.5e5  # 1.20e5 N/m
    inside, outside = (s.with_changes(wall=nf.Wall(stiffness=f * edge)) for f in (0.8, 1.25))
    assert force_loop_stability(inside).stable
    assert not force_loop_stability(outside).stable
    assert run_is_stable(inside)
    assert not run_is_stable(outside)


def test_filter_cutoff_window_matches_runs():
    """At Kf 3 and a 3e5 N/m wall the loop is unstable for cutoffs between about 164 and 261 Hz
    (the filter's lag meets the wall's resonance); the runs agree on both edges."""

    def make(cutoff: float) -> nf.Scenario:
        return short_scenario(
            gains=_gains(kf=3.0), wall=nf.Wall(stiffness=3e5), sensor=_quiet(cutoff)
        )

    def radius(cutoff: float) -> float:
        return force_loop_stability(make(cutoff)).spectral_radius

    low = boundary(radius, 100.0, 200.0)
    high = 1.0 / boundary(lambda inverse: radius(1.0 / inverse), 1.0 / 400.0, 1.0 / 200.0)
    assert 150.0 < low < 180.0
    assert 240.0 < high < 280.0
    for cutoff, stable in ((0.8 * low, True), (1.25 * low, False)):
        assert force_loop_stability(make(cutoff)).stable == stable
        assert run_is_stable(make(cutoff)) == stable, f"cutoff {cutoff:.4g} Hz"
    for cutoff, stable in ((0.8 * high, False), (1.25 * high, True)):
        assert force_loop_stability(make(cutoff)).stable == stable
        assert run_is_stable(make(cutoff)) == stable, f"cutoff {cutoff:.4g} Hz"


def test_real_robot_at_rest_is_stable_by_its_friction():
    """The paper's real robot (500 Hz, one period of delay) with lighter motors (1e-3 kg m^2, a
    third of the default): without friction the drive's motor mode grows (radius about 1.2, the
    motor torques buzz at their limit); the gear friction's slope at rest damps it, and the run
    held at the start pose settles. At the default motors both are stable."""
    default = nf.paper_scenario(real_robot=True, obstacle=False).with_changes(
        path=SHORT_PATH, sensor=_quiet(31.25)
    )
    for friction in (True, False):
        changes = {} if friction else {"friction": None, "compensator": None}
        assert force_loop_stability(default.with_changes(**changes)).stable
        assert run_is_stable(default.with_changes(**changes))
    real = default.with_changes(drive=nf.Drive(motor_inertia=1e-3))
    assert force_loop_stability(real).stable
    assert run_is_stable(real)
    bare = real.with_changes(friction=None, compensator=None)
    verdict = force_loop_stability(bare)
    assert not verdict.stable
    assert verdict.spectral_radius > 1.05
    assert not run_is_stable(bare)


def test_joint_model_matches_the_codes_own_linearisation():
    """The one-period map of the C++ controller and plant, by finite differences, has the model's
    spectral radius (normal and joint-space models), on both sides of the boundary."""
    for kf in (10.0, 6.0):  # 1e5 N/m: unstable above Kf = 8
        s = short_scenario(gains=_gains(kf=kf), wall=nf.Wall(stiffness=1e5))
        plant, controller, q0, n = s.plant(), s.controller(), np.asarray(s.initial_q), s.dof
        reference = nf.TaskReference(position=s.robot.tcp_position(q0), force=s.desired_force)

        def one_period(z, plant=plant, controller=controller, reference=reference, n=n, s=s):
            q, dq = z[:n], z[n:]
            controller.reset()
            measured = np.asarray(plant.contacts(q, dq).tcp_force)
            tau = np.asarray(controller.step(q, dq, reference, measured).torque)
            for _ in range(s.control_decimation):
                q, dq = plant.step(q, dq, tau)
            return np.concatenate([q, dq])

        z0 = np.concatenate([q0, np.zeros(n)])
        columns = []
        for i in range(2 * n):
            dz = np.zeros(2 * n)
            dz[i] = 1e-7
            columns.append((one_period(z0 + dz) - one_period(z0 - dz)) / 2e-7)
        truth_map = np.stack(columns, axis=1)
        truth = spectral_radius(truth_map)
        # The normal loop's eigenvalues are among the whole loop's (the rest: the x and the
        # null-space loops, e.g. exp(-kn T) = 0.995).
        verdict = force_loop_stability(s)
        whole = np.linalg.eigvals(truth_map)
        normal = np.linalg.eigvals(
            normal_loop_matrix(verdict.normal_mass, 120.0, kf, 1e5, 20.0, s.control_period)
        )
        for value in normal:
            assert np.min(np.abs(whole - value)) < 1e-4
        assert verdict.stable == (kf < 8.0)
        # The joint-space model with the controller's linearisation: the same radius.
        jn = s.robot.jacobian(q0)[1]
        stiffness = np.zeros((n, n))
        for i in range(n):
            dq = np.zeros(n)
            dq[i] = 1e-6
            stiffness[:, i] = (s.robot.jacobian(q0 + dq)[1] - s.robot.jacobian(q0 - dq)[1]) / 2e-6
        gains = controller_linearisation(s, q0, np.asarray(s.desired_force))
        joint = joint_loop_matrix(
            s.robot.mass_matrix(q0), jn, 10.0 * stiffness, *gains, 1e5, 20.0, s.control_period
        )
        assert spectral_radius(joint) == pytest.approx(truth, rel=1e-4)


# ---- the model itself ----


def test_zero_order_hold_against_closed_forms():
    phi, gamma = zero_order_hold([[-3.0]], [[2.0]], 0.1)
    assert phi[0, 0] == pytest.approx(math.exp(-0.3), rel=1e-12)
    assert gamma[0, 0] == pytest.approx(2.0 * (1.0 - math.exp(-0.3)) / 3.0, rel=1e-10)
    phi, gamma = zero_order_hold([[0.0, 1.0], [0.0, 0.0]], [[0.0], [1.0]], 0.01)
    np.testing.assert_allclose(phi, [[1.0, 0.01], [0.0, 1.0]], atol=1e-15)
    np.testing.assert_allclose(gamma[:, 0], [0.5e-4, 0.01], rtol=1e-12)
    w = 200.0  # an undamped oscillator over many radians
    phi, _ = zero_order_hold([[0.0, 1.0], [-(w**2), 0.0]], [[0.0], [1.0]], 0.05)
    expected = [[math.cos(10.0), math.sin(10.0) / w], [-w * math.sin(10.0), math.cos(10.0)]]
    np.testing.assert_allclose(phi, expected, rtol=1e-8, atol=1e-10)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize(("cutoff", "rate"), [(50.0, 1000.0), (200.0, 500.0), (5.0, 1000.0)])
def test_filter_is_the_prewarped_bilinear_butterworth(order, cutoff, rate):
    b, a = butterworth_lowpass(order, cutoff, rate)
    period = 1.0 / rate
    warped = 2.0 / period * math.tan(math.pi * cutoff * period)

    def analog(s: complex) -> complex:  # the prototype at the pre-warped cutoff
        x = s / warped
        return 1.0 / (x + 1.0) if order == 1 else 1.0 / (x * x + math.sqrt(2.0) * x + 1.0)

    for f in (0.0, 0.3 * cutoff, cutoff, 2.0 * cutoff, 0.45 * rate):
        z = np.exp(2j * math.pi * f * period)
        digital = np.polyval(b[::-1], 1 / z) / np.polyval(a[::-1], 1 / z)
        s = 2.0 / period * (z - 1.0) / (z + 1.0)  # the bilinear map
        assert digital == pytest.approx(analog(s), rel=1e-9, abs=1e-12)
    at_cutoff = np.polyval(b[::-1], np.exp(-2j * math.pi * cutoff * period)) / np.polyval(
        a[::-1], np.exp(-2j * math.pi * cutoff * period)
    )
    assert abs(at_cutoff) == pytest.approx(1.0 / math.sqrt(2.0), rel=1e-9)
    assert b.sum() / a.sum() == pytest.approx(1.0, rel=1e-12)


@pytest.mark.parametrize(
    ("kp", "kv", "kf", "kw", "bw"), [(0.0, 120.0, 1.0, 1e4, 20.0), (300.0, 50.0, 0.2, 3e4, 5.0)]
)
def test_continuous_limit_is_the_normal_loops_characteristic_polynomial(kp, kv, kf, kw, bw):
    # T -> 0: m yddot = m u + F - F, so yddot = -Kp y - Kv ydot - Kf (kw y + bw ydot).
    period = 1e-6
    poles = np.log(np.linalg.eigvals(normal_loop_matrix(MASS, kv, kf, kw, bw, period, kp=kp)))
    expected = np.roots([1.0, kv + kf * bw, kp + kf * kw])
    np.testing.assert_allclose(
        np.sort_complex(poles / period), np.sort_complex(expected), rtol=1e-3
    )


@pytest.mark.parametrize(("delay", "order"), [(0, 0), (2, 0), (1, 2), (3, 1)])
def test_one_period_map_is_the_described_sampled_loop(delay, order):
    """The map's y(t_k) against a direct simulation: fine RK4 of m yddot = v - F, the command
    from D periods earlier held, the filter's own recursion on the samples of F."""
    kv, kf, kw, bw, period = 120.0, 2.0, 2e4, 20.0, 1e-3
    filt = None if order == 0 else butterworth_lowpass(order, 80.0, 1.0 / period)
    matrix = normal_loop_matrix(MASS, kv, kf, kw, bw, period, delay, filt)
    state = np.zeros(matrix.shape[0])
    state[0] = 1e-3
    x = np.array([1e-3, 0.0])
    inputs, outputs = [0.0] * (order + 1), [0.0] * (order + 1)
    commands = [0.0] * delay
    substeps = 200
    h = period / substeps

    def rate(x, v):
        return np.array([x[1], (v - kw * x[0] - bw * x[1]) / MASS])

    for _ in range(60):
        np.testing.assert_allclose(state[0], x[0], rtol=1e-7, atol=1e-12)
        force = kw * x[0] + bw * x[1]
        if filt is None:
            measured = force
        else:
            b, a = filt
            inputs = [force, *inputs[:-1]]
            measured = float(np.dot(b, inputs) - np.dot(a[1:], outputs[:-1]))
            outputs = [measured, *outputs[:-1]]
        command = MASS * (-kv * x[1] - kf * measured) + measured
        commands.append(command)
        applied = commands.pop(0)
        for _ in range(substeps):
            k1 = rate(x, applied)
            k2 = rate(x + 0.5 * h * k1, applied)
            k3 = rate(x + 0.5 * h * k2, applied)
            k4 = rate(x + h * k3, applied)
            x = x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        state = matrix @ state


def test_rigid_and_stiff_drives_agree_and_a_massless_rigid_drive_is_no_drive():
    s = short_scenario()
    q0 = np.asarray(s.initial_q)
    gains = controller_linearisation(s, q0, np.asarray(s.desired_force))
    h, jn, g = s.robot.mass_matrix(q0), s.robot.jacobian(q0)[1], np.zeros((4, 4))

    def radius(drive: object, delay: int = 0) -> float:
        return spectral_radius(
            joint_loop_matrix(h, jn, g, *gains, 1e4, 20.0, 1e-3, delay, drive=drive)
        )

    for transmission in ("joint", "absolute"):
        base = dict(
            gear_ratio=np.full(4, 50.0),
            motor_inertia=np.full(4, 2e-6),
            damping=np.full(4, 5.0),
            transmission=transmission,
            measure="link",
        )
        rigid = SimpleNamespace(**base, stiffness=np.full(4, np.inf))
        stiff = SimpleNamespace(**base, stiffness=np.full(4, 1e7))
        assert radius(stiff, 1) == pytest.approx(radius(rigid, 1), abs=1e-4)
    massless = SimpleNamespace(
        gear_ratio=np.ones(4),
        motor_inertia=np.zeros(4),
        stiffness=np.full(4, np.inf),
        damping=np.zeros(4),
    )
    assert radius(massless) == pytest.approx(radius(None), rel=1e-12)


def test_sampled_loop_without_feedback_is_the_plant():
    phi, _ = zero_order_hold([[0.0, 1.0], [-4.0, -0.5]], [[0.0], [1.0]], 0.01)
    matrix = sampled_loop_matrix(
        [[0.0, 1.0], [-4.0, -0.5]],
        [[0.0], [1.0]],
        np.eye(2),
        [0.0, 0.0],
        [[0.0, 0.0]],
        [0.0],
        0.01,
        delay=2,
    )
    np.testing.assert_allclose(
        np.sort(np.abs(np.linalg.eigvals(matrix)))[::-1][:2],
        np.sort(np.abs(np.linalg.eigvals(phi)))[::-1],
    )


# ---- the scenario's verdict ----


def test_delay_margin_and_stiffness_margin_are_boundaries():
    verdict = force_loop_stability(short_scenario())
    assert verdict.stable
    assert verdict.model == "normal"
    assert verdict.delay == 0
    m, t = verdict.normal_mass, verdict.control_period
    margin = verdict.delay_margin
    assert 0 < margin < 200
    assert spectral_radius(normal_loop_matrix(m, 120.0, 1.0, 1e4, 20.0, t, margin)) < 1.0
    assert spectral_radius(normal_loop_matrix(m, 120.0, 1.0, 1e4, 20.0, t, margin + 1)) >= 1.0
    stiff = force_loop_stability(short_scenario(gains=_gains(kf=3.0)))
    edge = 1e4 * stiff.stiffness_margin
    assert spectral_radius(normal_loop_matrix(m, 120.0, 3.0, 0.99 * edge, 20.0, t)) < 1.0
    assert spectral_radius(normal_loop_matrix(m, 120.0, 3.0, 1.01 * edge, 20.0, t)) >= 1.0


def test_extras_name_the_cause():
    s = short_scenario()
    delayed = force_loop_stability(WithExtras(s, control_delay=30))
    assert not delayed.stable
    assert delayed.model == "normal"
    assert any("delay" in cause for cause in delayed.causes)
    message = delayed.message()
    assert "UNSTABLE" in message
    assert f"{delayed.spectral_radius:.4g}" in message
    assert issubclass(ForceLoopWarning, UserWarning)
    sensor = SimpleNamespace(order=2, cutoff_hz=100.0)
    filtered = force_loop_stability(WithExtras(s, sensor=sensor))
    unfiltered = force_loop_stability(s)
    assert filtered.spectral_radius != unfiltered.spectral_radius
    drive = SimpleNamespace(
        gear_ratio=np.full(4, 100.0),
        motor_inertia=np.full(4, 1e-5),
        stiffness=np.full(4, 3e3),
        damping=np.full(4, 1.0),
        transmission="joint",
        measure="motor",
    )
    driven = force_loop_stability(WithExtras(s, drive=drive))
    assert driven.model == "joint"
    assert math.isfinite(driven.spectral_radius)


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="order"):
        butterworth_lowpass(3, 10.0, 1000.0)
    with pytest.raises(ValueError, match="cutoff"):
        butterworth_lowpass(1, 600.0, 1000.0)
    with pytest.raises(ValueError, match="control_delay"):
        force_loop_stability(WithExtras(short_scenario(), control_delay=-1))
    with pytest.raises(ValueError, match="control_delay"):
        force_loop_stability(WithExtras(short_scenario(), control_delay=1.5))
    with pytest.raises(ValueError, match="wall"):
        force_loop_stability(short_scenario(wall=None))
    drive = SimpleNamespace(
        gear_ratio=np.ones(4),
        motor_inertia=np.ones(4),
        stiffness=np.ones(4),
        damping=np.ones(4),
        transmission="belt",
    )
    with pytest.raises(ValueError, match="transmission"):
        force_loop_stability(WithExtras(short_scenario(), drive=drive))
