"""Kinematics and dynamics against the tests' own references (finite differences, energies).

Independent of Pinocchio: positions, energies and Jacobians are recomputed here from the
parameters. Central differences with step ``h = 1e-6`` have truncation error ~h^2 and round-off
~1e-16 / h, both orders of magnitude below the tolerances used (1e-7 relative).
"""

from __future__ import annotations

import numpy as np
import pytest

NS = (3, 4, 6)
DRAWS = 20
H = 1e-6
FD_TOL = 1e-7
EXACT_TOL = 1e-12


def _cases(rng, n, draw_params, draw_state, draws=DRAWS):
    for _ in range(draws):
        params = draw_params(rng, n)
        q, qd = draw_state(rng, n)
        yield params, params.robot(), q, qd


def _central(f, x, direction, h=H):
    return (np.asarray(f(x + h * direction)) - np.asarray(f(x - h * direction))) / (2 * h)


def _jacobian_fd(f, q, h=H):
    """Columns d f / d q_k by central differences."""
    n = len(q)
    return np.column_stack([_central(f, q, np.eye(n)[k], h) for k in range(n)])


def _gradient(f, x, h=H):
    """Gradient of a scalar function by central differences."""
    n = len(x)
    return np.array([float(_central(f, x, np.eye(n)[k], h)) for k in range(n)])


def _christoffel_fd(robot, q, qd):
    """C_ij = 1/2 sum_k (dH_ij/dq_k + dH_ik/dq_j - dH_jk/dq_i) qd_k, dH/dq_k by differences."""
    n = len(q)
    d_h = np.array([_central(robot.mass_matrix, q, np.eye(n)[k]) for k in range(n)])  # [k, i, j]
    gamma = 0.5 * (
        np.einsum("kij->ijk", d_h) + np.einsum("jik->ijk", d_h) - np.einsum("ijk->ijk", d_h)
    )
    return gamma @ qd


# ---- kinematics ----
@pytest.mark.parametrize("n", NS)
def test_positions_match_own_forward_kinematics(n, rng, draw_params, draw_state, reference):
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        points = reference.joint_points(params, q)
        np.testing.assert_allclose(robot.joint_positions(q), points, rtol=0, atol=1e-14)
        np.testing.assert_allclose(robot.tcp_position(q), points[-1], rtol=0, atol=1e-14)
        assert robot.joint_positions(q).shape == (n + 1, 2)
        assert np.all(robot.joint_positions(q)[0] == 0.0)


@pytest.mark.parametrize("n", NS)
def test_jacobian_matches_differences_of_tcp(
    n, rng, draw_params, draw_state, reference, assert_rel
):
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        expected = _jacobian_fd(lambda x, p=params: reference.joint_points(p, x)[-1], q)
        assert_rel(robot.jacobian(q), expected, FD_TOL, "J vs FD of tcp")


@pytest.mark.parametrize("n", NS)
def test_point_jacobian_matches_differences(n, rng, draw_params, draw_state, assert_rel):
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        for link in range(n):
            distance = rng.uniform(-0.5, 1.5) * params.lengths[link]

            def point(x, link=link, distance=distance, robot=robot, params=params):
                joints = robot.joint_positions(x)
                direction = (joints[link + 1] - joints[link]) / params.lengths[link]
                return joints[link] + distance * direction

            expected = _jacobian_fd(point, q)
            actual = robot.point_jacobian(q, link, distance)
            assert_rel(actual, expected, FD_TOL, f"point_jacobian link {link}")
            assert np.all(actual[:, link + 1 :] == 0.0)
        # The point at the end of the last link is the TCP.
        assert_rel(
            robot.point_jacobian(q, n - 1, params.lengths[-1]), robot.jacobian(q), EXACT_TOL, "tcp"
        )


@pytest.mark.parametrize("n", NS)
def test_jacobian_dot_matches_time_differences(n, rng, draw_params, draw_state, assert_rel):
    for _, robot, q, qd in _cases(rng, n, draw_params, draw_state):
        expected = _central(robot.jacobian, q, qd)
        assert_rel(robot.jacobian_dot(q, qd), expected, FD_TOL, "Jdot vs FD")


@pytest.mark.parametrize("n", NS)
def test_jacobian_derivatives_match_differences(n, rng, draw_params, draw_state, assert_rel):
    for _, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        derivatives = robot.jacobian_derivatives(q)
        assert derivatives.shape == (n, 2, n)
        for k in range(n):
            expected = _central(robot.jacobian, q, np.eye(n)[k])
            assert_rel(derivatives[k], expected, FD_TOL, f"dJ/dq_{k}")


# ---- mass matrix and kinetic energy ----
@pytest.mark.parametrize("n", NS)
def test_mass_matrix_gives_kinetic_energy(n, rng, draw_params, draw_state, reference, assert_rel):
    for params, robot, q, qd in _cases(rng, n, draw_params, draw_state):
        energy = reference.kinetic_energy(params, q, qd)
        assert_rel(qd @ robot.mass_matrix(q) @ qd, 2.0 * energy, FD_TOL, "qd^T H qd = 2T")
        assert_rel(robot.kinetic_energy(q, qd), energy, FD_TOL, "kinetic_energy")


@pytest.mark.parametrize("n", NS)
def test_mass_matrix_is_hessian_of_kinetic_energy(
    n, rng, draw_params, draw_state, reference, assert_rel
):
    # T(v) = v^T H v / 2 is quadratic, so by polarisation H_ij = T(e_i + e_j) - T(e_i) - T(e_j).
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state, draws=10):
        eye = np.eye(n)
        single = [reference.kinetic_energy(params, q, eye[i]) for i in range(n)]
        expected = np.array(
            [
                [
                    reference.kinetic_energy(params, q, eye[i] + eye[j]) - single[i] - single[j]
                    for j in range(n)
                ]
                for i in range(n)
            ]
        )
        mass = robot.mass_matrix(q)
        assert_rel(mass, expected, FD_TOL, "H vs polarisation of T")
        # Symmetric to round-off (the closed form is not bit-symmetric).
        assert np.linalg.norm(mass - mass.T) <= 1e-14 * np.linalg.norm(mass)
        assert np.linalg.eigvalsh(mass).min() > 0.0


# ---- Coriolis matrix ----
@pytest.mark.parametrize("n", NS)
def test_mass_matrix_derivative_is_c_plus_ct(n, rng, draw_params, draw_state, assert_rel):
    for _, robot, q, qd in _cases(rng, n, draw_params, draw_state):
        h_dot = _central(robot.mass_matrix, q, qd)
        coriolis = robot.coriolis_matrix(q, qd)
        assert_rel(coriolis + coriolis.T, h_dot, FD_TOL, "Hdot vs C + C^T")
        skew = h_dot - 2.0 * coriolis
        assert np.linalg.norm(skew + skew.T) <= FD_TOL * np.linalg.norm(h_dot)


@pytest.mark.parametrize("n", NS)
def test_coriolis_matrix_is_christoffel(n, rng, draw_params, draw_state, assert_rel):
    for _, robot, q, qd in _cases(rng, n, draw_params, draw_state, draws=10):
        assert_rel(robot.coriolis_matrix(q, qd), _christoffel_fd(robot, q, qd), FD_TOL, "C")


@pytest.mark.parametrize("n", NS)
def test_coriolis_vector_matches_lagrange(n, rng, draw_params, draw_state, reference, assert_rel):
    # Lagrange: C qd = d/dt (dT/dqd) - dT/dq, from the test's own kinetic energy T(q, v) alone.
    # The COM velocities inside T are complex-step derivatives (exact to round-off), so T is
    # exactly quadratic in v (dT/dv by central differences with a unit step is exact) and smooth
    # in q for the outer central differences (step 1e-5).

    def energy(params, x, v):
        return reference.kinetic_energy(params, x, v, h=None)

    for params, robot, q, qd in _cases(rng, n, draw_params, draw_state, draws=10):

        def momentum(x, params=params, qd=qd):
            return _gradient(lambda v: energy(params, x, v), qd, h=1.0)

        d_momentum = _central(momentum, q, qd, h=1e-5)
        d_energy = _gradient(lambda x, p=params, qd=qd: energy(p, x, qd), q, h=1e-5)
        assert_rel(robot.coriolis_matrix(q, qd) @ qd, d_momentum - d_energy, 1e-6, "Lagrange")


# ---- gravity and energy ----
@pytest.mark.parametrize("n", NS)
def test_potential_energy_matches_com_sum(n, rng, draw_params, draw_state, reference, assert_rel):
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        assert_rel(robot.potential_energy(q), reference.potential_energy(params, q), EXACT_TOL, "V")


@pytest.mark.parametrize("n", NS)
def test_gravity_torque_is_gradient_of_potential(
    n, rng, draw_params, draw_state, reference, assert_rel
):
    for params, robot, q, _ in _cases(rng, n, draw_params, draw_state):
        expected = _gradient(lambda x, p=params: reference.potential_energy(p, x), q)
        assert np.linalg.norm(expected) > 1e-3
        assert_rel(robot.gravity_torque(q), expected, FD_TOL, "g vs grad V (reference)")
        own = _gradient(robot.potential_energy, q)
        assert_rel(robot.gravity_torque(q), own, FD_TOL, "g vs grad potential_energy")


def test_no_gravity_by_default(rng, draw_params, draw_state):
    import nsforce as nf

    params = draw_params(rng, 4)
    robot = nf.PlanarRobot(params.lengths, params.masses)
    q, _ = draw_state(rng, 4)
    assert robot.potential_energy(q) == 0.0
    assert np.all(robot.gravity_torque(q) == 0.0)


# ---- forward dynamics ----
@pytest.mark.parametrize("n", NS)
def test_forward_dynamics_solves_equation_of_motion(n, rng, draw_params, draw_state, assert_rel):
    for _, robot, q, qd in _cases(rng, n, draw_params, draw_state):
        tau = rng.uniform(-20.0, 20.0, n)
        qdd = robot.forward_dynamics(q, qd, tau)
        lhs = robot.mass_matrix(q) @ qdd + robot.coriolis_matrix(q, qd) @ qd
        lhs = lhs + robot.gravity_torque(q)
        assert_rel(lhs, tau, 1e-10, "H qdd + C qd + g = tau")


@pytest.mark.parametrize("n", NS)
def test_energy_balance_along_free_motion(n, rng, draw_params, draw_state, reference):
    # d/dt (T + V) = qd^T tau along qdd = forward_dynamics(q, qd, tau), checked by a central
    # difference in time (step 1e-6) of the reference energies along the second-order Taylor
    # trajectory; the COM velocities inside T are complex-step derivatives, exact to round-off.
    for params, robot, q, qd in _cases(rng, n, draw_params, draw_state, draws=10):
        tau = rng.uniform(-20.0, 20.0, n)
        qdd = robot.forward_dynamics(q, qd, tau)
        h = 1e-6

        def energy(t, params=params, q=q, qd=qd, qdd=qdd):
            q_t = q + t * qd + 0.5 * t * t * qdd
            return reference.kinetic_energy(params, q_t, qd + t * qdd, h=None) + (
                reference.potential_energy(params, q_t)
            )

        power = (energy(h) - energy(-h)) / (2 * h)
        scale = max(abs(qd @ tau), reference.kinetic_energy(params, q, qd), 1.0)
        assert abs(power - qd @ tau) <= 1e-6 * scale
