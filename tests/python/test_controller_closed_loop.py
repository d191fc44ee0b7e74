"""The closed loop of the controller with the exact model, at one instant
(docs/method.md#equations).

Controller robot == plant robot; ``qdd`` comes from ``robot.forward_dynamics(q, dq, tau + tau_E)``
with ``tau_E = -J^T F_E + tau_obs``. Every expected value is computed here with numpy from ``H``,
``J``, ``Jdot``, ``C``, ``g`` and ``nf.decompose`` (all checked against Pinocchio and finite
differences in the other test files), never by replaying the controller's own output.

Random arms (n = 3, 4, 6, random parameters, gravity, references, forces and gains; states with a
task conditioning below 0.05 are redrawn) reach cond(H) ~ 1e5; the observed round-off of every
identity below is <= 1e-11 relative, so ``TOL = 1e-9`` leaves a wide margin while a wrong term
gives an O(1) error.
"""

from __future__ import annotations

import dataclasses

import nsforce as nf
import numpy as np
import pytest

NS = (3, 4, 6)
STATES = 20  # per n: 60 random states per test
TOL = 1e-9
DC = "dynamically_consistent"
MP = "moore_penrose"
LAWS = ("velocity", "posture", "none")
MIN_CONDITIONING = 0.05  # 5x the controller's default singularity warning
nrm = np.linalg.norm


@dataclasses.dataclass
class Case:
    robot: nf.PlanarRobot
    q: np.ndarray
    dq: np.ndarray
    gains: nf.ControllerGains
    secondary: nf.SecondaryTask
    reference: nf.TaskReference
    force: np.ndarray  # measured F_E

    @property
    def n(self) -> int:
        return self.robot.dof

    def controller(self, inverse=DC, law="velocity", **kwargs) -> nf.Controller:
        return nf.Controller(
            self.robot, self.gains, self.secondary, inverse=inverse, null_space_law=law, **kwargs
        )


def _random_gains(rng) -> nf.ControllerGains:
    # Random symmetric PSD Kp, Kf and PD Kv, full 2x2 (not only diagonal).
    def spd(scale, floor):
        a = rng.normal(size=(2, 2))
        return scale * (a @ a.T) + floor * np.eye(2)

    return nf.ControllerGains(
        kp=spd(rng.uniform(10.0, 2000.0), 0.0),
        kv=spd(rng.uniform(1.0, 100.0), 1.0),
        kf=spd(rng.uniform(0.01, 2.0), 0.0),
        kn=rng.uniform(0.5, 20.0),
    )


def _task_conditioning(robot, q):
    """sigma_min / sigma_max of J H^-1 J^T, in numpy."""
    jac = robot.jacobian(q)
    sigma = np.linalg.svd(jac @ np.linalg.solve(robot.mass_matrix(q), jac.T), compute_uv=False)
    return sigma[-1] / sigma[0]


def _cases(rng, n, draw_params, draw_state, count=STATES):
    drawn = 0
    while drawn < count:
        params = draw_params(rng, n)
        robot = params.robot()
        q, dq = draw_state(rng, n)
        # Away from singularities (docs/method.md#defaults): there the controller is the exact law
        # (eq. 11 with 16 and 17); nearer, it flags NEAR_SINGULAR and may regularise the task
        # inertia.
        if _task_conditioning(robot, q) < MIN_CONDITIONING:
            continue
        drawn += 1
        x = robot.tcp_position(q)
        reference = nf.TaskReference(
            position=x + rng.normal(0.0, 0.05, 2),
            velocity=rng.normal(0.0, 0.5, 2),
            acceleration=rng.normal(0.0, 3.0, 2),
            force=rng.normal(0.0, 20.0, 2),
        )
        secondary = nf.SecondaryTask(
            w_tau=rng.uniform(0.1, 2.0),
            w_man=rng.uniform(10.0, 2000.0),
            k_o=rng.uniform(1e-3, 1e-2),
            force=rng.normal(0.0, 20.0, 2),
        )
        yield Case(robot, q, dq, _random_gains(rng), secondary, reference, rng.normal(0.0, 20.0, 2))


def _xdd_c(case: Case) -> np.ndarray:
    """Eq. (16) in numpy: xdd_d + Kv (xd_d - J qd) + Kp (x_d - x) + Kf (F_d - F_E)."""
    g = case.gains
    ref = case.reference
    jac = case.robot.jacobian(case.q)
    x = case.robot.tcp_position(case.q)
    return (
        ref.acceleration
        + g.kv @ (ref.velocity - jac @ case.dq)
        + g.kp @ (ref.position - x)
        + g.kf @ (ref.force - case.force)
    )


def _qdd(case: Case, tau, tau_obs=None) -> np.ndarray:
    """Plant acceleration with tau_E = -J^T F_E + tau_obs."""
    jac = case.robot.jacobian(case.q)
    tau_e = -jac.T @ case.force
    if tau_obs is not None:
        tau_e = tau_e + tau_obs
    return case.robot.forward_dynamics(case.q, case.dq, tau + tau_e)


def _task_acceleration(case: Case, qdd) -> np.ndarray:
    robot = case.robot
    return robot.jacobian(case.q) @ qdd + robot.jacobian_dot(case.q, case.dq) @ case.dq


def _reference_torque(case: Case, controller: nf.Controller, inverse: str, law: str):
    """The control law of docs/method.md#equations, in numpy (eq. 11 with 16 and 17)."""
    robot, q, dq = case.robot, case.q, case.dq
    n = case.n
    mass = robot.mass_matrix(q)
    coriolis = robot.coriolis_matrix(q, dq)
    jac = robot.jacobian(q)
    jac_dot = robot.jacobian_dot(q, dq)
    consistent = nf.decompose(robot, q, dq, DC)
    proj = nf.decompose(robot, q, dq, inverse)
    # M from J and H directly (the Moore-Penrose variant keeps M).
    task_inertia = np.linalg.inv(jac @ np.linalg.solve(mass, jac.T))
    np.testing.assert_allclose(consistent.task_inertia, task_inertia, rtol=1e-9)
    nbar, nbar_dot, jbar_dot = proj.nbar, proj.nbar_dot, proj.jbar_dot
    tau = (
        jac.T @ task_inertia @ (_xdd_c(case) - jac_dot @ dq)
        + coriolis @ dq
        + robot.gravity_torque(q)
        + jac.T @ case.force
    )
    if law == "velocity":
        phid = controller.desired_null_space_velocity(q)
        phidd = controller.desired_null_space_acceleration(q, dq)
        en_dot = nbar @ (phid - dq)
        phi = (
            nbar @ phidd
            + nbar_dot @ phid
            + case.gains.kn * en_dot
            + np.linalg.solve(mass, coriolis @ en_dot)
        )
        tau = tau + nbar.T @ mass @ (phi + jbar_dot @ jac @ dq)
    elif law == "none":
        tau = tau + nbar.T @ mass @ (jbar_dot @ jac @ dq)
    elif law == "posture":
        posture = _posture_options(n)
        posture_torque = posture["posture_stiffness"] * (posture["posture"] - q)
        posture_torque -= posture["posture_damping"] * dq
        tau = tau + nbar.T @ posture_torque
    return tau


def _posture_options(n):
    """Non-default options of the posture law (target, stiffness, damping)."""
    return {"posture": np.linspace(-0.5, 0.5, n), "posture_stiffness": 13.0, "posture_damping": 1.7}


def _law_kwargs(law, n):
    return _posture_options(n) if law == "posture" else {}


# ---------------------------------------------------------------------------------------------
# Task space: xdd = xdd_c with no obstacle, whatever the null-space law.


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("law", LAWS)
def test_task_acceleration_equals_command(n, law, rng, draw_params, draw_state, assert_rel):
    for case in _cases(rng, n, draw_params, draw_state):
        controller = case.controller(DC, law, **_law_kwargs(law, n))
        command = controller.step(case.q, case.dq, case.reference, case.force)
        assert command.status == nf.Status.OK
        # xdd_c from eq. (16), computed here.
        assert_rel(command.task_acceleration, _xdd_c(case), TOL, "xdd_c (eq. 16)")
        xdd = _task_acceleration(case, _qdd(case, command.torque))
        assert_rel(xdd, _xdd_c(case), TOL, f"J qdd + Jdot qd = xdd_c ({law})")


@pytest.mark.parametrize("n", NS)
def test_null_space_torque_gives_no_task_acceleration(n, rng, draw_params, draw_state, assert_rel):
    for case in _cases(rng, n, draw_params, draw_state):
        command = case.controller().step(case.q, case.dq, case.reference, case.force)
        nbar = nf.decompose(case.robot, case.q, case.dq).nbar
        # A null-space torque as large as the controller's own torque, and a large one.
        for size in (nrm(command.torque), 100.0):
            tau_0 = rng.normal(size=n)
            tau_0 *= size / nrm(tau_0)
            xdd = _task_acceleration(case, _qdd(case, command.torque + nbar.T @ tau_0))
            assert_rel(xdd, _xdd_c(case), TOL, "xdd with Nbar^T tau_0")
            # ... while the same torque unprojected does disturb the task.
            disturbed = _task_acceleration(case, _qdd(case, command.torque + tau_0))
            assert nrm(disturbed - _xdd_c(case)) > 1e-6 * nrm(_xdd_c(case))


@pytest.mark.parametrize("n", NS)
def test_obstacle_torque_disturbs_task_by_j_hinv_tau_obs(
    n, rng, draw_params, draw_state, assert_rel
):
    for case in _cases(rng, n, draw_params, draw_state):
        command = case.controller().step(case.q, case.dq, case.reference, case.force)
        # A bar force on a random point of a random link, mapped by that point's Jacobian.
        link = int(rng.integers(n))
        point_jac = case.robot.point_jacobian(
            case.q, link, rng.uniform(0.0, 1.0) * case.robot.lengths[link]
        )
        tau_obs = point_jac.T @ rng.normal(size=2)
        mass = case.robot.mass_matrix(case.q)
        disturbance = case.robot.jacobian(case.q) @ np.linalg.solve(mass, tau_obs)
        # Scale the bar force so that the disturbance is 0.1 to 1 times xdd_c (not negligible).
        scale = rng.uniform(0.1, 1.0) * nrm(_xdd_c(case)) / nrm(disturbance)
        tau_obs, expected = scale * tau_obs, scale * disturbance
        xdd = _task_acceleration(case, _qdd(case, command.torque, tau_obs))
        assert_rel(xdd - _xdd_c(case), expected, 1e-8, "xdd - xdd_c = J H^-1 tau_obs")


# ---------------------------------------------------------------------------------------------
# Null space: the Lyapunov identity of eq. (20)-(22), corrected.


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("with_obstacle", [False, True])
def test_null_space_lyapunov_identity(n, with_obstacle, rng, draw_params, draw_state, assert_rel):
    for case in _cases(rng, n, draw_params, draw_state):
        robot, q, dq = case.robot, case.q, case.dq
        controller = case.controller()
        command = controller.step(q, dq, case.reference, case.force)
        tau_obs = rng.normal(0.0, 10.0, n) if with_obstacle else np.zeros(n)
        qdd = _qdd(case, command.torque, tau_obs)
        d = nf.decompose(robot, q, dq)
        mass = robot.mass_matrix(q)
        coriolis = robot.coriolis_matrix(q, dq)
        mass_dot = coriolis + coriolis.T
        phid = controller.desired_null_space_velocity(q)
        phidd = controller.desired_null_space_acceleration(q, dq)
        en_dot = d.nbar @ (phid - dq)
        en_ddot = d.nbar_dot @ (phid - dq) + d.nbar @ (phidd - qdd)
        assert_rel(command.null_space_error, en_dot, TOL, "command.null_space_error = en_dot")
        assert_rel(command.null_space_velocity, phid, TOL, "command phid")
        assert_rel(command.null_space_acceleration, phidd, TOL, "command phidd")
        vdot = en_dot @ mass @ en_ddot + 0.5 * en_dot @ mass_dot @ en_dot
        expected = -case.gains.kn * en_dot @ mass @ en_dot - en_dot @ tau_obs
        # Scale: the size of the two terms of vdot (each may be much larger than their sum).
        scale = abs(en_dot @ mass @ en_ddot) + abs(0.5 * en_dot @ mass_dot @ en_dot)
        assert abs(vdot - expected) <= TOL * max(scale, abs(expected)), (
            f"vdot = {vdot!r}, expected {expected!r} (scale {scale:.3e})"
        )
        assert en_dot @ mass @ en_dot > 0.0  # a real null-space error, not a trivial zero


# ---------------------------------------------------------------------------------------------
# The torque against an independent implementation of the control law.


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("inverse", [DC, MP])
@pytest.mark.parametrize("law", LAWS)
def test_torque_matches_numpy_control_law(
    n, inverse, law, rng, draw_params, draw_state, assert_rel
):
    for case in _cases(rng, n, draw_params, draw_state):
        controller = case.controller(inverse, law, **_law_kwargs(law, n))
        command = controller.step(case.q, case.dq, case.reference, case.force)
        assert command.status == nf.Status.OK
        expected = _reference_torque(case, controller, inverse, law)
        assert_rel(command.torque, expected, TOL, f"torque ({inverse}, {law})")
        if law == "velocity":
            nbar = nf.decompose(case.robot, case.q, case.dq, inverse).nbar
            phid = controller.desired_null_space_velocity(case.q)
            assert_rel(command.null_space_error, nbar @ (phid - case.dq), TOL, "en_dot")


@pytest.mark.parametrize("n", NS)
def test_moore_penrose_projection_breaks_the_task(n, rng, draw_params, draw_state, assert_rel):
    # With phi != 0, J H^-1 N+^T H phi != 0: the task acceleration leaves xdd_c; with Nbar it
    # does not. Observed relative departure >= 1e-3 over these states.
    departures = []
    for case in _cases(rng, n, draw_params, draw_state):
        for inverse in (DC, MP):
            command = case.controller(inverse).step(case.q, case.dq, case.reference, case.force)
            assert nrm(command.null_space_velocity) > 0.0
            xdd = _task_acceleration(case, _qdd(case, command.torque))
            if inverse == DC:
                assert_rel(xdd, _xdd_c(case), TOL, "dynamically consistent: xdd = xdd_c")
            else:
                departures.append(nrm(xdd - _xdd_c(case)) / nrm(_xdd_c(case)))
    assert min(departures) > 1e-6, f"Moore-Penrose departures {departures}"


# ---------------------------------------------------------------------------------------------
# Gains and input handling.


def _forced_gains(**bad):
    """ControllerGains carrying invalid values past the Python checks (what C++ must refuse)."""
    gains = nf.ControllerGains()
    core = nf.ControllerGains()._to_core()  # a fresh compiled struct, set without validate()
    for name, value in bad.items():
        value = np.asarray(value, dtype=float) if name != "kn" else float(value)
        object.__setattr__(gains, name, value)
        setattr(core, name, value)
    object.__setattr__(gains, "_core", core)
    return gains


INVALID_GAINS = {
    "kp_asymmetric": {"kp": [[100.0, 5.0], [0.0, 100.0]]},
    "kp_negative": {"kp": [[-1.0, 0.0], [0.0, 100.0]]},
    "kv_indefinite": {"kv": [[10.0, 20.0], [20.0, 10.0]]},
    "kv_semidefinite": {"kv": [[100.0, 0.0], [0.0, 0.0]]},
    "kv_negative": {"kv": [[-100.0, 0.0], [0.0, -120.0]]},
    "kf_asymmetric": {"kf": [[0.0, 1.0], [0.0, 1.0]]},
    "kn_negative": {"kn": -1.0},
    "kn_nan": {"kn": np.nan},
    "kp_nan": {"kp": [[np.nan, 0.0], [0.0, 0.0]]},
    "kv_inf": {"kv": [[np.inf, 0.0], [0.0, 120.0]]},
    "kf_nan": {"kf": [[0.0, 0.0], [0.0, np.nan]]},
}


@pytest.mark.parametrize("bad", INVALID_GAINS.values(), ids=INVALID_GAINS.keys())
def test_set_gains_refuses_invalid_gains(bad, rng, draw_params, draw_state):
    case = next(_cases(rng, 4, draw_params, draw_state, 1))
    controller = case.controller()
    before = controller.step(case.q, case.dq, case.reference, case.force).torque.copy()
    old_gains = controller.gains
    # The Python constructor refuses them first, naming the gain...
    name = next(iter(bad))
    with pytest.raises(ValueError, match=f"gains.{name}"):
        nf.ControllerGains(**{name: bad[name]})
    # ... and the controller refuses them too when they get past it.
    assert controller.set_gains(_forced_gains(**bad)) == nf.Status.INVALID_INPUT
    assert controller.gains is old_gains
    after = controller.step(case.q, case.dq, case.reference, case.force).torque
    np.testing.assert_array_equal(after, before)


def test_set_gains_accepts_valid_gains(rng, draw_params, draw_state, assert_rel):
    case = next(_cases(rng, 4, draw_params, draw_state, 1))
    controller = case.controller()
    before = controller.step(case.q, case.dq, case.reference, case.force).torque.copy()
    new = _random_gains(rng)
    assert controller.set_gains(new) == nf.Status.OK
    assert controller.gains == new
    after = controller.step(case.q, case.dq, case.reference, case.force)
    assert nrm(after.torque - before) > 1e-6 * nrm(before)
    # The new torque is the control law with the new gains.
    case.gains = new
    assert_rel(after.task_acceleration, _xdd_c(case), TOL, "xdd_c with the new gains")
    assert_rel(after.torque, _reference_torque(case, controller, DC, "velocity"), TOL, "torque")


NON_FINITE = ["q", "dq", "position", "velocity", "acceleration", "desired_force", "force"]


@pytest.mark.parametrize("where", NON_FINITE)
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("inverse", [DC, MP])
def test_non_finite_input_gives_zero_torque(where, value, inverse, rng, draw_params, draw_state):
    case = next(_cases(rng, 4, draw_params, draw_state, 1))
    controller = case.controller(inverse)
    # A valid step first, so that a stale torque would show.
    assert nrm(controller.step(case.q, case.dq, case.reference, case.force).torque) > 0.0
    q, dq, force = case.q.copy(), case.dq.copy(), case.force.copy()
    ref = {
        "position": case.reference.position,
        "velocity": case.reference.velocity,
        "acceleration": case.reference.acceleration,
        "desired_force": case.reference.force,
    }
    target = {"q": q, "dq": dq, "force": force}.get(where, ref.get(where))
    target[int(rng.integers(len(target)))] = value
    reference = nf.TaskReference(
        ref["position"], ref["velocity"], ref["acceleration"], ref["desired_force"]
    )
    command = controller.step(q, dq, reference, force)
    assert command.status == nf.Status.INVALID_INPUT
    np.testing.assert_array_equal(command.torque, np.zeros(4))
    # The controller recovers at the next valid step.
    again = controller.step(case.q, case.dq, case.reference, case.force)
    assert again.status == nf.Status.OK
    assert np.all(np.isfinite(again.torque))
