"""nsforce's kinematics and dynamics against Pinocchio, on random arms built from the parameters."""

from __future__ import annotations

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

NS = (3, 4, 6)
DRAWS = 100
TOL = 1e-10
LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def _cases(rng, n, draw_params, draw_state, pin_model):
    for _ in range(DRAWS):
        params = draw_params(rng, n)
        q, qd = draw_state(rng, n)
        model, frame_id = pin_model(params)
        yield params.robot(), model, model.createData(), frame_id, q, qd


def _symmetric_crba(model, data, q):
    upper = pin.crba(model, data, q).copy()
    return np.triu(upper) + np.triu(upper, 1).T


@pytest.mark.parametrize("n", NS)
def test_pinocchio_model_is_the_intended_arm(n, rng, draw_params, draw_state, pin_model):
    # Guard on the reference itself: Pinocchio's TCP is the sum of l_i u_i, computed here by hand.
    params = draw_params(rng, n)
    q, _ = draw_state(rng, n)
    model, frame_id = pin_model(params)
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    th = np.cumsum(q)
    expected = np.array([params.lengths @ np.cos(th), params.lengths @ np.sin(th), 0.0])
    np.testing.assert_allclose(data.oMf[frame_id].translation, expected, rtol=0, atol=1e-14)
    assert model.nq == n
    assert model.nv == n


@pytest.mark.parametrize("n", NS)
def test_mass_matrix_matches_crba(n, rng, draw_params, draw_state, pin_model, assert_rel):
    for robot, model, data, _, q, _ in _cases(rng, n, draw_params, draw_state, pin_model):
        assert_rel(robot.mass_matrix(q), _symmetric_crba(model, data, q), TOL, "H vs crba")


@pytest.mark.parametrize("n", NS)
def test_coriolis_vector_matches_rnea(n, rng, draw_params, draw_state, pin_model, assert_rel):
    for robot, model, data, _, q, qd in _cases(rng, n, draw_params, draw_state, pin_model):
        expected = pin.rnea(model, data, q, qd, np.zeros(n)) - pin.computeGeneralizedGravity(
            model, data, q
        )
        assert_rel(robot.coriolis_matrix(q, qd) @ qd, expected, TOL, "C qd vs rnea")


@pytest.mark.parametrize("n", NS)
def test_gravity_torque_matches_pinocchio(n, rng, draw_params, draw_state, pin_model, assert_rel):
    for robot, model, data, _, q, _ in _cases(rng, n, draw_params, draw_state, pin_model):
        expected = pin.computeGeneralizedGravity(model, data, q)
        assert np.linalg.norm(expected) > 1e-3  # gravity is really on
        assert_rel(robot.gravity_torque(q), expected, TOL, "g vs computeGeneralizedGravity")


@pytest.mark.parametrize("n", NS)
def test_jacobian_matches_frame_jacobian(n, rng, draw_params, draw_state, pin_model, assert_rel):
    for robot, model, data, frame_id, q, _ in _cases(rng, n, draw_params, draw_state, pin_model):
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        full = pin.getFrameJacobian(model, data, frame_id, LWA)
        assert_rel(robot.jacobian(q), full[:2], TOL, "J vs getFrameJacobian")
        # The planar arm has no out-of-plane linear motion.
        assert np.all(full[2] == 0.0)


@pytest.mark.parametrize("n", NS)
def test_jacobian_dot_matches_time_variation(
    n, rng, draw_params, draw_state, pin_model, assert_rel
):
    for robot, model, data, frame_id, q, qd in _cases(rng, n, draw_params, draw_state, pin_model):
        pin.computeJointJacobiansTimeVariation(model, data, q, qd)
        pin.updateFramePlacements(model, data)
        full = pin.getFrameJacobianTimeVariation(model, data, frame_id, LWA)
        assert_rel(robot.jacobian_dot(q, qd), full[:2], TOL, "Jdot vs time variation")


@pytest.mark.parametrize("n", NS)
def test_tcp_position_matches_frame_placement(
    n, rng, draw_params, draw_state, pin_model, assert_rel
):
    for robot, model, data, frame_id, q, _ in _cases(rng, n, draw_params, draw_state, pin_model):
        pin.framesForwardKinematics(model, data, q)
        translation = data.oMf[frame_id].translation
        assert_rel(robot.tcp_position(q), translation[:2], TOL, "tcp vs oMf")
        assert translation[2] == 0.0


@pytest.mark.parametrize("n", NS)
def test_forward_dynamics_matches_aba(n, rng, draw_params, draw_state, pin_model, assert_rel):
    for robot, model, data, _, q, qd in _cases(rng, n, draw_params, draw_state, pin_model):
        tau = rng.uniform(-20.0, 20.0, n)
        expected = pin.aba(model, data, q, qd, tau)
        assert_rel(robot.forward_dynamics(q, qd, tau), expected, TOL, "qdd vs aba")


@pytest.mark.parametrize("n", NS)
def test_mass_matrix_derivative_matches_pinocchio_coriolis(
    n, rng, draw_params, draw_state, pin_model, assert_rel
):
    # Hdot = C + C^T holds for any valid factorisation C of the Coriolis terms, so it is unique and
    # comparable with Pinocchio's computeCoriolisMatrix (which need not equal the Christoffel C).
    for robot, model, data, _, q, qd in _cases(rng, n, draw_params, draw_state, pin_model):
        coriolis = robot.coriolis_matrix(q, qd)
        reference = pin.computeCoriolisMatrix(model, data, q, qd).copy()
        assert_rel(coriolis + coriolis.T, reference + reference.T, TOL, "C + C^T vs Cp + Cp^T")
        assert_rel(coriolis @ qd, reference @ qd, TOL, "C qd vs Cp qd")


@pytest.mark.parametrize("n", NS)
def test_mass_matrix_derivative_matches_crba_differences(
    n, rng, draw_params, draw_state, pin_model, assert_rel
):
    # A second, Coriolis-free reference: dH/dt by central differences of Pinocchio's crba along
    # q(t) = q + t qd. Truncation ~h^2 |qd|^3 and round-off ~eps/h are both far below 1e-7.
    h = 1e-6
    for robot, model, data, _, q, qd in _cases(rng, n, draw_params, draw_state, pin_model):
        h_dot = (
            _symmetric_crba(model, data, q + h * qd) - _symmetric_crba(model, data, q - h * qd)
        ) / (2 * h)
        coriolis = robot.coriolis_matrix(q, qd)
        assert_rel(coriolis + coriolis.T, h_dot, 1e-7, "C + C^T vs d(crba)/dt")
