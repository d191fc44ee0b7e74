"""The controller and the decomposition on spatial arms and on the planar pose task, from Python.

Independent references: the model's forward dynamics (the closed-loop identities of the paper's
law), the decomposition's identities with central differences, the operational-space law written
out in numpy for N = m, and the rotation checks of the reference.
"""

from __future__ import annotations

import nsforce as nf
import numpy as np
import pytest

READY = np.array([0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785])


def _rotation(vector) -> np.ndarray:
    """exp([v]x) by Rodrigues, written here (not the library's)."""
    v = np.asarray(vector, dtype=float)
    angle = np.linalg.norm(v)
    if angle == 0.0:
        return np.eye(3)
    k = v / angle
    skew = np.array([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
    return np.eye(3) + np.sin(angle) * skew + (1 - np.cos(angle)) * skew @ skew


def _panda_states(seed: int, count: int = 20):
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield READY + rng.uniform(-0.4, 0.4, 7), rng.uniform(-1.0, 1.0, 7)


def _reference(robot: nf.SpatialRobot, q, m: int, rng) -> nf.TaskReference:
    position, rotation = robot.tcp_pose(q)
    position = position + rng.uniform(-0.03, 0.03, 3)
    vectors = {key: rng.uniform(-1.0, 1.0, m) for key in ("velocity", "acceleration", "force")}
    if m == 6:
        orientation = _rotation(rng.uniform(-0.1, 0.1, 3)) @ rotation
        return nf.TaskReference(position, orientation=orientation, **vectors)
    return nf.TaskReference(position, **vectors)


@pytest.mark.parametrize(("task", "m"), [("pose", 6), ("position", 3)])
@pytest.mark.parametrize("law", ["velocity", "posture", "none"])
def test_task_acceleration_is_the_commanded_one_and_obstacles_move_it_by_j_hinv_tau(task, m, law):
    robot = nf.SpatialRobot.panda()
    gains = nf.ControllerGains(kf=0.01 * np.ones(m), dim=m)
    secondary = nf.SecondaryTask(force=np.r_[0.0, 0.0, -10.0, np.zeros(m - 3)], w_man=5.0, dim=m)
    controller = nf.Controller(robot, gains, secondary, task=task, null_space_law=law)
    rng = np.random.default_rng(1)
    for q, dq in _panda_states(2):
        reference = _reference(robot, q, m, rng)
        measured = rng.uniform(-3.0, 3.0, m)
        command = controller.step(q, dq, reference, measured)
        assert command.status == nf.Status.OK
        jacobian = robot.jacobian(q)[:m]
        jacobian_dot = robot.jacobian_dot(q, dq)[:m]
        tau = command.torque - jacobian.T @ measured  # the environment's reaction
        achieved = jacobian @ robot.forward_dynamics(q, dq, tau) + jacobian_dot @ dq
        np.testing.assert_allclose(achieved, command.task_acceleration, rtol=1e-9, atol=1e-9)
        obstacle = rng.uniform(-2.0, 2.0, 7)
        moved = jacobian @ robot.forward_dynamics(q, dq, tau + obstacle) + jacobian_dot @ dq
        expected = jacobian @ np.linalg.solve(robot.mass_matrix(q), obstacle)
        np.testing.assert_allclose(moved - command.task_acceleration, expected, atol=1e-9)


def test_six_joints_and_the_pose_task_is_the_operational_space_law(random_spatial_table):
    rng = np.random.default_rng(4)
    robot = nf.SpatialRobot(**random_spatial_table(rng, 6))
    controller = nf.Controller(robot, singularity_warning=1e-6, regularization_onset=1e-7)
    checked = 0
    for _ in range(10):
        q = rng.uniform(-np.pi, np.pi, 6)
        dq = rng.uniform(-1.0, 1.0, 6)
        position, rotation = robot.tcp_pose(q)
        reference = nf.TaskReference(
            position + 0.01, orientation=_rotation([0.02, 0, 0]) @ rotation
        )
        measured = np.full(6, 0.5)
        command = controller.step(q, dq, reference, measured)
        if command.status != nf.Status.OK:
            continue  # a random chain can be singular at a random state
        checked += 1
        np.testing.assert_allclose(command.null_space_velocity, 0.0, atol=1e-9)
        jacobian = robot.jacobian(q)
        mass = robot.mass_matrix(q)
        task_inertia = np.linalg.inv(jacobian @ np.linalg.solve(mass, jacobian.T))
        expected = (
            jacobian.T
            @ (
                task_inertia @ (command.task_acceleration - robot.jacobian_dot(q, dq) @ dq)
                + measured
            )
            + robot.coriolis_matrix(q, dq) @ dq
            + robot.gravity_torque(q)
        )
        np.testing.assert_allclose(command.torque, expected, rtol=1e-8, atol=1e-8)
    assert checked >= 5


@pytest.mark.parametrize(
    ("n", "task", "m"), [(6, "position", 3), (7, "pose", 6), (7, "position", 3)]
)
def test_decomposition_identities_on_random_chains(n, task, m, random_spatial_table):
    rng = np.random.default_rng(10 + n + m)
    robot = nf.SpatialRobot(**random_spatial_table(rng, n))
    h = 1e-6
    checked = 0
    for _ in range(20):
        q = rng.uniform(-np.pi, np.pi, n)
        dq = rng.uniform(-1.0, 1.0, n)
        d = nf.decompose(robot, q, dq, task=task)
        if d.task_conditioning < 1e-4:
            continue
        checked += 1
        jacobian = robot.jacobian(q)[:m]
        mass = robot.mass_matrix(q)
        np.testing.assert_allclose(jacobian @ d.jbar, np.eye(m), atol=1e-9)
        np.testing.assert_allclose(d.nbar @ d.nbar, d.nbar, atol=1e-9)
        np.testing.assert_allclose(
            jacobian @ np.linalg.solve(mass, d.nbar.T), 0.0, atol=1e-9 * np.linalg.norm(mass)
        )
        hn = d.null_space_inertia
        np.testing.assert_allclose(hn @ d.null_space_inertia_inverse @ hn, hn, atol=1e-9)
        ahead = nf.decompose(robot, q + h * dq, dq, task=task)
        behind = nf.decompose(robot, q - h * dq, dq, task=task)
        np.testing.assert_allclose(d.jbar_dot, (ahead.jbar - behind.jbar) / (2 * h), atol=1e-6)
        np.testing.assert_allclose(d.nbar_dot, (ahead.nbar - behind.nbar) / (2 * h), atol=1e-6)
    assert checked >= 10


def test_planar_pose_task_wraps_the_angle_error():
    # At rest at the reference position, with the reference angle 2 pi - 0.1 rad away, the
    # commanded angular acceleration is Kp * (-0.1): the error is wrapped to (-pi, pi].
    robot = nf.PlanarRobot.paper()
    kp = np.diag([2500.0, 2500.0, 400.0])
    controller = nf.Controller(robot, nf.ControllerGains(kp=kp, dim=3), task="pose")
    q = np.array([0.3, 0.5, -0.4, 0.2])
    position = robot.tcp_position(q)
    phi = q.sum()
    reference = nf.TaskReference(np.r_[position, phi + 2 * np.pi - 0.1])
    command = controller.step(q, np.zeros(4), reference, np.zeros(3))
    np.testing.assert_allclose(command.task_acceleration, [0.0, 0.0, -40.0], atol=1e-9)
    jacobian = np.vstack([robot.jacobian(q), np.ones(4)])
    achieved = jacobian @ robot.forward_dynamics(q, np.zeros(4), command.torque)
    np.testing.assert_allclose(achieved, command.task_acceleration, atol=1e-9)


def test_orientation_that_is_not_a_rotation_is_refused_or_invalid_input():
    robot = nf.SpatialRobot.panda()
    position, rotation = robot.tcp_pose(READY)
    with pytest.raises(ValueError, match=r"orientation must be a rotation matrix \(R\^T R = I"):
        nf.TaskReference(position, orientation=2.0 * rotation)
    with pytest.raises(ValueError, match=r"orientation must be a rotation matrix \(det R > 0\)"):
        nf.TaskReference(position, orientation=-rotation)
    with pytest.raises(ValueError, match="orientation"):
        nf.TaskReference(position, orientation=np.eye(2))
    nearly = rotation + 1e-12
    nf.TaskReference(position, orientation=nearly)  # round-off is a rotation
    controller = nf.Controller(robot)
    bad = rotation.copy()
    bad[1, 2] = np.nan
    command = controller.step(
        READY, np.zeros(7), nf.TaskReference(position, orientation=bad), np.zeros(6)
    )
    assert command.status & nf.Status.INVALID_INPUT
    np.testing.assert_array_equal(command.torque, 0.0)


def test_bad_tasks_gains_and_references_are_named(random_spatial_table):
    panda = nf.SpatialRobot.panda()
    with pytest.raises(ValueError, match="task must be one of"):
        nf.Controller(panda, task="orientation")
    five = nf.SpatialRobot(**random_spatial_table(np.random.default_rng(3), 5))
    with pytest.raises(ValueError, match="needs at least 6 joints, the robot has 5"):
        nf.Controller(five)
    nf.Controller(five, task="position")  # 5 >= 3
    with pytest.raises(
        ValueError,
        match="gains are for a task of 2 dimensions, the pose task has 6: build them with dim=6",
    ):
        nf.Controller(panda, nf.ControllerGains())
    with pytest.raises(ValueError, match=r"gains\.kv must be symmetric positive definite"):
        nf.Controller(panda, nf.ControllerGains(kv=np.r_[100.0, 100, 100, 100, 100, -1], dim=6))
    with pytest.raises(ValueError, match=r"gains\.kp must have shape \(2, 2\)"):
        nf.ControllerGains(kp=np.ones(6))  # dim says the shape: 2 unless given
    with pytest.raises(ValueError, match=r"gains\.dim must be one of"):
        nf.ControllerGains(dim=4)
    with pytest.raises(ValueError, match=r"secondary\.force must have shape \(6,\)"):
        nf.SecondaryTask(force=np.zeros(3), dim=6)
    gains = nf.ControllerGains(kp=np.ones(6), dim=6)
    assert gains.kv.shape == (6, 6)
    controller = nf.Controller(panda)
    position, rotation = panda.tcp_pose(READY)
    with pytest.raises(ValueError, match="reference is for a task of 3 dimensions"):
        controller.step(READY, np.zeros(7), nf.TaskReference(position), np.zeros(6))
    with pytest.raises(ValueError, match="measured_force"):
        controller.step(
            READY, np.zeros(7), nf.TaskReference(position, orientation=rotation), np.zeros(3)
        )
    with pytest.raises(ValueError, match=r"velocity must have shape \(6,\)"):
        nf.TaskReference(position, velocity=np.zeros(3), orientation=rotation)
    with pytest.raises(ValueError, match="desired_null_space_velocity is available for the planar"):
        controller.desired_null_space_velocity(READY)
