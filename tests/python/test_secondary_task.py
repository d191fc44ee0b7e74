"""The secondary task (paper eq. 25-28; docs/method.md#equations): gradients, phid and phidd.

References are computed here in numpy: finite differences of ``|J(q)^T F|^2`` and
``sqrt(det(J J^T))`` built from ``robot.jacobian`` (checked against Pinocchio elsewhere), the
closed forms from ``robot.jacobian_derivatives`` (checked against differences elsewhere), and
``Nbar``, ``H^-1`` from ``robot.mass_matrix`` and ``robot.jacobian``.

Differences use the fourth-order stencil ``(-f(2h) + 8 f(h) - 8 f(-h) + f(-2h)) / (12 h)``:
truncation ~h^4 and round-off ~1e-16 / h; with ``h = 2e-4`` rad the observed error is <= 5e-11
(gradients) and <= 5e-10 (phidd) relative, well inside the tolerances below.
"""

from __future__ import annotations

import nsforce as nf
import numpy as np
import pytest

NS = (3, 4, 6)
STATES = 20  # per n: 60 random states per test
nrm = np.linalg.norm


def _derivative(f, x, direction, h):
    """Fourth-order central difference of f along ``direction`` at ``x``."""
    return (
        -f(x + 2 * h * direction)
        + 8 * f(x + h * direction)
        - 8 * f(x - h * direction)
        + f(x - 2 * h * direction)
    ) / (12 * h)


def _gradient(f, q, h=2e-4):
    eye = np.eye(len(q))
    return np.array([_derivative(f, q, eye[k], h) for k in range(len(q))])


def _states(rng, n, draw_params, draw_state, count=STATES):
    for _ in range(count):
        robot = draw_params(rng, n).robot()
        q, dq = draw_state(rng, n)
        yield robot, q, dq


def _random_task(rng):
    return nf.SecondaryTask(
        w_tau=rng.uniform(0.1, 2.0),
        w_man=rng.uniform(10.0, 2000.0),
        k_o=rng.uniform(1e-3, 1e-2),
        force=rng.normal(0.0, 20.0, 2),
    )


def _psi(robot, q, task):
    """psi = -w_tau grad p + w_man grad w from the closed forms, in numpy."""
    jac = robot.jacobian(q)
    d_jac = robot.jacobian_derivatives(q)  # (n, 2, n): d_jac[k] = dJ/dq_k
    force = np.asarray(task.force)
    torque = jac.T @ force
    grad_p = np.array([2.0 * torque @ (dj.T @ force) for dj in d_jac])
    w = np.sqrt(np.linalg.det(jac @ jac.T))
    j_plus = jac.T @ np.linalg.inv(jac @ jac.T)
    grad_w = np.array([w * np.trace(j_plus @ dj) for dj in d_jac])
    return -task.w_tau * grad_p + task.w_man * grad_w


def _phid(robot, q, task):
    """phid = k_o Nbar H^-1 psi, with Nbar = I - H^-1 J^T M J, in numpy."""
    mass = robot.mass_matrix(q)
    jac = robot.jacobian(q)
    h_inv_jt = np.linalg.solve(mass, jac.T)
    task_inertia = np.linalg.inv(jac @ h_inv_jt)
    nbar = np.eye(robot.dof) - h_inv_jt @ task_inertia @ jac
    return task.k_o * nbar @ np.linalg.solve(mass, _psi(robot, q, task))


@pytest.mark.parametrize("n", NS)
def test_torque_cost_gradient_matches_differences(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, _ in _states(rng, n, draw_params, draw_state):
        force = rng.normal(0.0, 20.0, 2)

        def cost(x, robot=robot, force=force):
            return float(np.sum((robot.jacobian(x).T @ force) ** 2))

        gradient = nf.torque_cost_gradient(robot, q, force)
        assert gradient.shape == (n,)
        assert_rel(gradient, _gradient(cost, q), 1e-8, "grad |J^T F|^2")


@pytest.mark.parametrize("n", NS)
def test_manipulability_and_gradient(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, _ in _states(rng, n, draw_params, draw_state):

        def manip(x, robot=robot):
            jac = robot.jacobian(x)
            return float(np.sqrt(np.linalg.det(jac @ jac.T)))

        assert nf.manipulability(robot, q) == pytest.approx(manip(q), rel=1e-12)
        gradient = nf.manipulability_gradient(robot, q)
        assert gradient.shape == (n,)
        assert_rel(gradient, _gradient(manip, q), 1e-8, "grad sqrt(det(J J^T))")


@pytest.mark.parametrize("n", NS)
def test_manipulability_at_singularity(n, rng, draw_params):
    # q = 0: the arm stretched, J J^T singular: w = 0 and the gradient is reported as zero.
    robot = draw_params(rng, n).robot()
    assert nf.manipulability(robot, np.zeros(n)) == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_array_equal(nf.manipulability_gradient(robot, np.zeros(n)), np.zeros(n))


@pytest.mark.parametrize("n", NS)
def test_phid_is_k_o_nbar_hinv_psi(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, _ in _states(rng, n, draw_params, draw_state):
        task = _random_task(rng)
        controller = nf.Controller(robot, secondary=task)
        phid = controller.desired_null_space_velocity(q)
        expected = _phid(robot, q, task)
        assert_rel(phid, expected, 1e-9, "phid = k_o Nbar H^-1 psi")
        # phid lies in the null space of J.
        jac = robot.jacobian(q)
        assert nrm(jac @ phid) <= 1e-9 * nrm(jac) * nrm(phid)


@pytest.mark.parametrize("n", NS)
def test_phid_uses_the_secondary_task_force(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, dq in _states(rng, n, draw_params, draw_state, 10):
        task = _random_task(rng)
        other = nf.SecondaryTask(task.w_tau, task.w_man, task.k_o, force=-2.0 * task.force)
        controller = nf.Controller(robot, secondary=task)
        phid = controller.desired_null_space_velocity(q)
        phid_other = nf.Controller(robot, secondary=other).desired_null_space_velocity(q)
        assert_rel(phid_other, _phid(robot, q, other), 1e-9, "phid with another force")
        assert nrm(phid - phid_other) > 1e-6 * nrm(phid)
        # The measured force and the reference force of a step do not enter phid / phidd.
        phidd = controller.desired_null_space_acceleration(q, dq)
        x = robot.tcp_position(q)
        if nf.decompose(robot, q, dq).task_conditioning < 0.05:
            # Below the controller's regularisation onset (3e-2, with margin) the step uses the
            # damped inverse, not the exact phid; the exact law is compared everywhere else.
            continue
        for measured, desired in ((np.zeros(2), np.zeros(2)), rng.normal(0.0, 50.0, (2, 2))):
            reference = nf.TaskReference(x, force=desired)
            command = controller.step(q, dq, reference, measured)
            assert_rel(command.null_space_velocity, phid, 1e-12, "step phid")
            assert_rel(command.null_space_acceleration, phidd, 1e-12, "step phidd")


@pytest.mark.parametrize("n", NS)
def test_phidd_matches_time_difference_of_phid(n, rng, draw_params, draw_state):
    # phidd = d/dt phid(q0 + t dq) at t = 0, against a fourth-order difference in time
    # (h |dq| = 2e-4 rad). Tolerance 1e-6 relative with an absolute floor of 1e-9.
    worst = 0.0
    for robot, q, dq in _states(rng, n, draw_params, draw_state):
        task = _random_task(rng)
        controller = nf.Controller(robot, secondary=task)
        phidd = controller.desired_null_space_acceleration(q, dq)
        h = 2e-4 / nrm(dq)
        expected = _derivative(controller.desired_null_space_velocity, q, dq, h)
        error = nrm(phidd - expected)
        assert error <= 1e-6 * nrm(expected) + 1e-9, (
            f"phidd {phidd} vs difference {expected}: error {error:.3e}"
        )
        worst = max(worst, error / nrm(expected))
        # Linear in dq (a directional derivative): phidd(q, -2 dq) = -2 phidd(q, dq).
        np.testing.assert_allclose(
            controller.desired_null_space_acceleration(q, -2.0 * dq),
            -2.0 * phidd,
            rtol=1e-10,
            atol=1e-12 * nrm(phidd),
        )
    assert worst < 1e-6


def test_phidd_is_zero_at_rest(rng, draw_params, draw_state):
    robot = draw_params(rng, 4).robot()
    q, _ = draw_state(rng, 4)
    controller = nf.Controller(robot, secondary=_random_task(rng))
    phidd = controller.desired_null_space_acceleration(q, np.zeros(4))
    np.testing.assert_array_equal(phidd, np.zeros(4))


def test_paper_robot_phid_against_numpy(assert_rel):
    # The paper's arm and task at the seed of the initial-pose search (docs/method.md#defaults).
    robot = nf.PlanarRobot.paper()
    task = nf.SecondaryTask()
    q = np.array([1.2, 0.9, -0.6, -0.9])
    controller = nf.Controller(robot, secondary=task)
    np.testing.assert_array_equal(task.force, [0.0, 10.0])
    assert_rel(controller.desired_null_space_velocity(q), _phid(robot, q, task), 1e-10, "phid")
