"""Identities of the task / null-space decomposition (paper eq. 7, 8, 10;
docs/method.md#equations).

Every reference is computed here with numpy from ``H``, ``J`` (both checked against Pinocchio and
finite differences elsewhere) and ``inv`` / ``pinv`` / ``svd``. Random arms reach cond(H) ~ 1e5 and
task conditioning ~ 1e-4, where the observed round-off of the identities is ~1e-12 relative:
``TOL = 1e-9`` leaves a wide margin without hiding a wrong formula (those give O(1) errors).
"""

from __future__ import annotations

import nsforce as nf
import numpy as np
import pytest

NS = (3, 4, 6)
DRAWS = 20
DERIVATIVE_STATES = 50
TOL = 1e-9
DC = "dynamically_consistent"
MP = "moore_penrose"
INVERSES = (DC, MP)
nrm = np.linalg.norm


def _states(rng, n, draw_params, draw_state, draws=DRAWS):
    for _ in range(draws):
        params = draw_params(rng, n)
        q, qd = draw_state(rng, n)
        robot = params.robot()
        yield robot, q, qd, robot.mass_matrix(q), robot.jacobian(q)


def _assert_zero(value, scale, tol, what):
    """||value|| <= tol * scale, scale being the product of the norms of the factors."""
    assert nrm(value) <= tol * scale, f"{what}: |value| = {nrm(value):.3e}, scale = {scale:.3e}"


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("inverse", INVERSES)
def test_generalized_inverse_property(n, inverse, rng, draw_params, draw_state, assert_rel):
    # eq. (7): J Jsharp = I, so Nbar projects onto the null space of J.
    for robot, q, qd, _, jac in _states(rng, n, draw_params, draw_state):
        d = nf.decompose(robot, q, qd, inverse)
        assert d.inverse == inverse
        assert d.jbar.shape == (n, 2)
        assert d.nbar.shape == (n, n)
        assert_rel(jac @ d.jbar, np.eye(2), TOL, "J Jsharp = I")
        _assert_zero(jac @ d.nbar, nrm(jac) * nrm(d.nbar), TOL, "J Nbar = 0")
        assert_rel(d.nbar @ d.nbar, d.nbar, TOL, "Nbar idempotent")
        assert_rel(d.nbar, np.eye(n) - d.jbar @ jac, TOL, "Nbar = I - Jsharp J")


@pytest.mark.parametrize("n", NS)
def test_dynamically_consistent_inverse(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, qd, mass, jac in _states(rng, n, draw_params, draw_state):
        d = nf.decompose(robot, q, qd)
        h_inv = np.linalg.inv(mass)
        task_inertia = np.linalg.inv(jac @ h_inv @ jac.T)
        assert_rel(d.task_inertia, task_inertia, TOL, "M = (J H^-1 J^T)^-1")
        assert_rel(d.jbar, h_inv @ jac.T @ task_inertia, TOL, "Jbar = H^-1 J^T M")
        assert_rel(d.mass_inverse, h_inv, TOL, "H^-1")


@pytest.mark.parametrize("n", NS)
def test_dynamic_consistency(n, rng, draw_params, draw_state):
    # eq. (10): a null-space torque Nbar^T tau0 gives no task acceleration, and a task force gives
    # no null-space motion: Nbar H^-1 J^T = 0, J H^-1 Nbar^T = 0, Nbar H^-1 J^T M = 0.
    for robot, q, qd, mass, jac in _states(rng, n, draw_params, draw_state):
        h_inv = np.linalg.inv(mass)
        d = nf.decompose(robot, q, qd)
        n_bar = d.nbar
        scale = nrm(n_bar) * nrm(h_inv @ jac.T)
        _assert_zero(n_bar @ h_inv @ jac.T, scale, TOL, "Nbar H^-1 J^T")
        _assert_zero(jac @ h_inv @ n_bar.T, scale, TOL, "J H^-1 Nbar^T")
        _assert_zero(
            n_bar @ h_inv @ jac.T @ d.task_inertia,
            nrm(n_bar) * nrm(h_inv @ jac.T) * nrm(d.task_inertia),
            TOL,
            "Nbar H^-1 J^T M",
        )
        _assert_zero(
            n_bar @ h_inv @ n_bar.T @ mass - n_bar,
            nrm(n_bar) ** 2 * nrm(h_inv) * nrm(mass),
            TOL,
            "Nbar H^-1 Nbar^T H - Nbar",
        )
        # The Moore-Penrose projector is not dynamically consistent: clearly non-zero.
        n_plus = nf.decompose(robot, q, qd, MP).nbar
        violation = nrm(n_plus @ h_inv @ jac.T) / (nrm(n_plus) * nrm(h_inv @ jac.T))
        assert violation > 1e-3, f"N+ H^-1 J^T unexpectedly ~0 ({violation:.2e})"


@pytest.mark.parametrize("n", NS)
def test_null_space_inertia(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, qd, mass, jac in _states(rng, n, draw_params, draw_state):
        d = nf.decompose(robot, q, qd)
        h_inv = np.linalg.inv(mass)
        n_bar = d.nbar
        h_n = d.null_space_inertia
        h_n_plus = d.null_space_inertia_inverse
        assert_rel(h_n, mass - jac.T @ d.task_inertia @ jac, TOL, "H_n = H - J^T M J")
        assert_rel(h_n, n_bar.T @ mass @ n_bar, TOL, "H_n = Nbar^T H Nbar")
        assert_rel(h_n_plus, n_bar @ h_inv @ n_bar.T, TOL, "H_n^+ = Nbar H^-1 Nbar^T")
        assert_rel(h_n_plus, n_bar @ h_inv, TOL, "H_n^+ = Nbar H^-1")
        # Reflexive generalized inverse (not Moore-Penrose: never compared with pinv).
        assert_rel(h_n @ h_n_plus @ h_n, h_n, TOL, "H_n H_n^+ H_n = H_n")
        assert_rel(h_n_plus @ h_n @ h_n_plus, h_n_plus, TOL, "H_n^+ H_n H_n^+ = H_n^+")
        # rank n - 2: observed non-zero singular values >= 1e-4 sigma_max, zero ones <= 1e-11.
        assert np.linalg.matrix_rank(h_n, tol=1e-8 * nrm(h_n, 2)) == n - 2
        assert np.linalg.matrix_rank(h_n_plus, tol=1e-8 * nrm(h_n_plus, 2)) == n - 2
        assert np.linalg.eigvalsh(0.5 * (h_n + h_n.T)).min() >= -TOL * nrm(h_n)


@pytest.mark.parametrize("n", NS)
def test_moore_penrose_variant(n, rng, draw_params, draw_state, assert_rel):
    for robot, q, qd, mass, jac in _states(rng, n, draw_params, draw_state):
        d = nf.decompose(robot, q, qd, MP)
        h_inv = np.linalg.inv(mass)
        j_plus = np.linalg.pinv(jac)
        n_plus = np.eye(n) - j_plus @ jac
        assert_rel(d.jbar, j_plus, TOL, "J+ = pinv(J)")
        assert_rel(d.jbar, jac.T @ np.linalg.inv(jac @ jac.T), TOL, "J+ = J^T (J J^T)^-1")
        assert_rel(d.nbar, n_plus, TOL, "N = I - J+ J")
        assert_rel(d.nbar, d.nbar.T, TOL, "N symmetric (orthogonal projector)")
        assert_rel(d.task_inertia, np.linalg.inv(jac @ h_inv @ jac.T), TOL, "M (MP)")
        assert_rel(d.null_space_inertia, n_plus.T @ mass @ n_plus, TOL, "N^T H N")
        assert_rel(d.null_space_inertia_inverse, n_plus @ h_inv @ n_plus.T, TOL, "N H^-1 N^T")
        # The dynamically consistent shortcut H - J^T M J does not hold for N: values differ.
        shortcut = mass - jac.T @ d.task_inertia @ jac
        assert nrm(d.null_space_inertia - shortcut) > 1e-3 * nrm(shortcut)


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("inverse", INVERSES)
def test_task_conditioning(n, inverse, rng, draw_params, draw_state):
    for robot, q, qd, mass, jac in _states(rng, n, draw_params, draw_state):
        d = nf.decompose(robot, q, qd, inverse)
        sigma = np.linalg.svd(jac @ np.linalg.solve(mass, jac.T), compute_uv=False)
        assert 0.0 < d.task_conditioning <= 1.0
        assert abs(d.task_conditioning - sigma[-1] / sigma[0]) <= TOL * sigma[-1] / sigma[0]


@pytest.mark.parametrize("inverse", INVERSES)
def test_task_conditioning_is_scale_free(inverse):
    # Scaling every mass and inertia by 10 scales J H^-1 J^T by 1/10: the ratio must not change,
    # while the task inertia scales by 10.
    lengths = [0.5, 0.4, 0.3]
    light = nf.PlanarRobot(lengths, [1.0, 2.0, 3.0])
    heavy = nf.PlanarRobot(lengths, [10.0, 20.0, 30.0])
    q = np.array([0.3, 1.1, -0.7])
    light_d = nf.decompose(light, q, np.zeros(3), inverse)
    heavy_d = nf.decompose(heavy, q, np.zeros(3), inverse)
    assert abs(light_d.task_conditioning - heavy_d.task_conditioning) <= 1e-12
    np.testing.assert_allclose(heavy_d.task_inertia, 10.0 * light_d.task_inertia, rtol=1e-12)
    assert light_d.task_conditioning < 1.0


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("inverse", INVERSES)
def test_singular_pose_raises(n, inverse, rng, draw_params):
    # q = 0: the arm stretched along +x, J's first row is exactly zero.
    robot = draw_params(rng, n).robot()
    with pytest.raises(ValueError, match="singular"):
        nf.decompose(robot, np.zeros(n), np.ones(n), inverse)


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("inverse", INVERSES)
def test_derivatives_match_time_differences(n, inverse, rng, draw_params, draw_state, assert_rel):
    # jbar_dot and nbar_dot against central differences along q(t) = q0 + t qd0 (step 1e-5);
    # Jsharp and Nsharp depend on q only. Observed truncation error <= 2e-7 relative.
    h = 1e-5
    for robot, q, qd, _, _ in _states(rng, n, draw_params, draw_state, DERIVATIVE_STATES):
        qd = qd / nrm(qd) * rng.uniform(1.0, 5.0)
        d = nf.decompose(robot, q, qd, inverse)
        plus = nf.decompose(robot, q + h * qd, qd, inverse)
        minus = nf.decompose(robot, q - h * qd, qd, inverse)
        assert_rel(d.jbar_dot, (plus.jbar - minus.jbar) / (2 * h), 1e-6, f"{inverse} jbar_dot")
        assert_rel(d.nbar_dot, (plus.nbar - minus.nbar) / (2 * h), 1e-6, f"{inverse} nbar_dot")


@pytest.mark.parametrize("inverse", INVERSES)
def test_derivatives_vanish_at_rest(inverse, rng, draw_params, draw_state):
    robot = draw_params(rng, 4).robot()
    q, _ = draw_state(rng, 4)
    d = nf.decompose(robot, q, np.zeros(4), inverse)
    assert np.all(d.jbar_dot == 0.0)
    assert np.all(d.nbar_dot == 0.0)
