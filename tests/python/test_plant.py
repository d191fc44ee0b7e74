"""The plant (eq. 9, classic RK4) and the penalty contacts of the environment
(docs/method.md#equations).

References: energy (``kinetic_energy + potential_energy``) for the free arm, a run with a step 20 to
80 times smaller for the order of RK4, and the contact laws written out here in numpy with the
geometry from the parameters (``reference.joint_points``) and ``robot.point_jacobian`` /
``robot.jacobian`` (checked against Pinocchio elsewhere).
"""

from __future__ import annotations

import itertools
import types

import nsforce as nf
import numpy as np
import pytest

NS = (3, 4, 6)
nrm = np.linalg.norm


def _free_arm(rng, draw_params, n, gravity):
    """Parameters and robot of a free arm.

    Without gravity: the fixture's random arm. With gravity: the paper's links (0.25 m, masses
    1.0 to 0.5 kg, uniform rods) under 9.81 m/s^2 in a random direction. Random heavy arms falling
    from a random pose reach 130 rad/s, where the RK4 truncation at dt = 1e-4 (it falls 15x when
    dt halves: truncation, not a defect) approaches 1e-8 of the kinetic energy.
    """
    if not gravity:
        params = draw_params(rng, n)
        params = types.SimpleNamespace(**{**vars(params), "gravity": np.zeros(2)})
    else:
        lengths = np.full(n, 0.25)
        masses = np.linspace(1.0, 0.5, n)
        angle = rng.uniform(-np.pi, np.pi)
        params = types.SimpleNamespace(
            lengths=lengths,
            masses=masses,
            com_distances=lengths / 2,
            inertias=masses * lengths**2 / 12,
            gravity=9.81 * np.array([np.cos(angle), np.sin(angle)]),
        )
    robot = nf.PlanarRobot(
        params.lengths, params.masses, params.com_distances, params.inertias, params.gravity
    )
    return params, robot


def _start(rng, n):
    q = rng.uniform(-np.pi, np.pi, n)
    dq = rng.normal(size=n)
    return q, 3.0 * dq / nrm(dq)


def _run(plant, q, dq, steps):
    tau = np.zeros(len(q))
    for _ in range(steps):
        q, dq = plant.step(q, dq, tau)
    return q, dq


# ---------------------------------------------------------------------------------------------
# Free motion: energy and order.


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("gravity", [False, True], ids=["no_gravity", "gravity"])
def test_energy_is_conserved_without_torque_or_contact(n, gravity, rng, draw_params, reference):
    # 1 s at dt = 1e-4 (10,000 RK4 steps). Drift limit 1e-8 of the kinetic-energy scale: the
    # initial kinetic energy without gravity (where it is constant; observed drift <= 1e-10 of
    # it); with gravity the arm falls, its kinetic energy grows 10-400x and its joint speeds reach
    # ~150 rad/s, so the scale is the largest kinetic energy of the run (observed <= 1e-9 of it).
    params, robot = _free_arm(rng, draw_params, n, gravity)
    plant = nf.Plant(robot, nf.Environment(), 1e-4)
    q, dq = _start(rng, n)
    # The energies themselves against the test's own, from the parameters.
    assert robot.kinetic_energy(q, dq) == pytest.approx(
        reference.kinetic_energy(params, q, dq), rel=1e-8
    )
    if gravity:
        assert robot.potential_energy(q) == pytest.approx(
            reference.potential_energy(params, q), rel=1e-9, abs=1e-12
        )
    kinetic0 = robot.kinetic_energy(q, dq)
    energy0 = kinetic0 + robot.potential_energy(q)
    drift = 0.0
    kinetic_max = kinetic0
    for _ in range(1000):
        q, dq = _run(plant, q, dq, 10)
        kinetic = robot.kinetic_energy(q, dq)
        kinetic_max = max(kinetic_max, kinetic)
        drift = max(drift, abs(kinetic + robot.potential_energy(q) - energy0))
    assert drift <= 1e-8 * kinetic_max, f"drift {drift:.3e} J, K0 {kinetic0:.3e} J"
    if not gravity:
        assert drift <= 1e-8 * kinetic0
    else:
        # Gravity really did work on the arm (the check is not a trivial constant).
        assert kinetic_max > 2.0 * kinetic0


@pytest.mark.parametrize("n", NS)
@pytest.mark.parametrize("gravity", [False, True], ids=["no_gravity", "gravity"])
def test_rk4_is_fourth_order(n, gravity, rng, draw_params):
    # Errors at t = 0.2 s against a reference with dt = 5e-5 (its own error is ~1e-6 of the
    # smallest one below). Halving the step divides the error by ~16: observed 13.3 to 16.1.
    _, robot = _free_arm(rng, draw_params, n, gravity)
    q, dq = _start(rng, n)
    duration = 0.2

    def final(dt):
        plant = nf.Plant(robot, nf.Environment(), dt)
        q_end, dq_end = _run(plant, q, dq, round(duration / dt))
        return np.concatenate([q_end, dq_end])

    exact = final(5e-5)
    errors = [nrm(final(dt) - exact) for dt in (4e-3, 2e-3, 1e-3)]
    assert errors[-1] > 1e-13, f"errors {errors} at round-off: not a convergence measurement"
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    for ratio in ratios:
        assert 12.0 < ratio < 20.0, f"errors {errors}, ratios {ratios}"


def test_plant_matches_forward_dynamics_with_contact_torque(rng, draw_params, draw_state):
    # Plant.acceleration = robot.forward_dynamics(q, dq, tau + tau_E), tau_E from contacts().
    params = draw_params(rng, 4)
    robot = params.robot()
    q, dq = draw_state(rng, 4)
    tcp = robot.tcp_position(q)
    environment = nf.Environment(
        nf.Wall(y=tcp[1] - 0.002, stiffness=1e4, damping=20.0, friction=0.3),
        (nf.Obstacle(center=robot.joint_positions(q)[2] + [0.005, 0.0], radius=0.02),),
    )
    plant = nf.Plant(robot, environment, 1e-4)
    contacts = plant.contacts(q, dq)
    assert nrm(contacts.joint_torque) > 0.0
    tau = rng.normal(0.0, 5.0, 4)
    expected = robot.forward_dynamics(q, dq, tau + contacts.joint_torque)
    np.testing.assert_allclose(plant.acceleration(q, dq, tau), expected, rtol=1e-12, atol=0.0)


# ---------------------------------------------------------------------------------------------
# Wall contact at the TCP.


def _wall_case(rng, draw_params, draw_state, n=4, **wall):
    params = draw_params(rng, n)
    robot = params.robot()
    q, dq = draw_state(rng, n)
    y_tcp = robot.tcp_position(q)[1]
    return robot, q, dq, nf.Wall(y=y_tcp - 0.001, **wall)


@pytest.mark.parametrize("n", NS)
def test_wall_contact_at_rest(n, rng, draw_params, draw_state, assert_rel):
    robot, q, _, wall = _wall_case(rng, draw_params, draw_state, n, stiffness=1e4, damping=20.0)
    plant = nf.Plant(robot, nf.Environment(wall), 1e-4)
    contacts = plant.contacts(q, np.zeros(n))
    fn = 1e4 * 0.001  # k_w * penetration
    assert contacts.wall_contact
    assert not contacts.obstacle_contact
    # F_E is the force ON the wall: positive y, into the wall.
    assert_rel(contacts.tcp_force, [0.0, fn], 1e-9, "F_E")
    jac = robot.jacobian(q)
    assert_rel(contacts.joint_torque, jac.T @ [0.0, -fn], 1e-9, "tau_E = J^T (0, -fn)")


@pytest.mark.parametrize("n", NS)
def test_wall_contact_damping(n, rng, draw_params, draw_state, assert_rel):
    robot, q, dq, wall = _wall_case(rng, draw_params, draw_state, n, stiffness=1e4, damping=20.0)
    plant = nf.Plant(robot, nf.Environment(wall), 1e-4)
    jac = robot.jacobian(q)
    # Scale dq so that the TCP moves at 0.2 m/s along y (either sign): fn = k pen + b ydot.
    ydot = 0.2 * np.sign(rng.uniform(-1, 1))
    dq = dq * ydot / (jac[1] @ dq)
    contacts = plant.contacts(q, dq)
    fn = 1e4 * 0.001 + 20.0 * ydot
    assert_rel(contacts.tcp_force, [0.0, fn], 1e-9, "F_E with damping")
    assert_rel(contacts.joint_torque, jac.T @ [0.0, -fn], 1e-9, "tau_E with damping")
    # Leaving fast: k pen + b ydot < 0 is clamped to zero (no pulling).
    contacts = plant.contacts(q, -5.0 * dq * np.sign(ydot))
    assert not contacts.wall_contact
    np.testing.assert_array_equal(contacts.tcp_force, np.zeros(2))
    np.testing.assert_array_equal(contacts.joint_torque, np.zeros(n))


def test_wall_not_touched_below_surface(rng, draw_params, draw_state):
    params = draw_params(rng, 4)
    robot = params.robot()
    q, dq = draw_state(rng, 4)
    wall = nf.Wall(y=robot.tcp_position(q)[1] + 1e-6)  # the TCP is 1 um below the surface
    contacts = nf.Plant(robot, nf.Environment(wall), 1e-4).contacts(q, dq)
    assert not contacts.wall_contact
    np.testing.assert_array_equal(contacts.joint_torque, np.zeros(4))


@pytest.mark.parametrize("direction", [1.0, -1.0])
def test_wall_friction_opposes_tangential_velocity(direction, rng, draw_params, draw_state):
    robot, q, dq, wall = _wall_case(
        rng, draw_params, draw_state, stiffness=1e4, damping=20.0, friction=0.4, v_eps=1e-3
    )
    plant = nf.Plant(robot, nf.Environment(wall), 1e-4)
    jac = robot.jacobian(q)
    # A TCP velocity of (0.01 direction, 0) m/s: the least-squares joint velocity.
    dq = np.linalg.pinv(jac) @ [0.01 * direction, 0.0]
    contacts = plant.contacts(q, dq)
    xdot, ydot = jac @ dq
    fn = 1e4 * 0.001 + 20.0 * ydot
    ft = -0.4 * fn * np.tanh(xdot / 1e-3)  # on the robot
    assert np.sign(ft) == -direction
    np.testing.assert_allclose(contacts.tcp_force, [-ft, fn], rtol=1e-9)
    np.testing.assert_allclose(contacts.joint_torque, jac.T @ [ft, -fn], rtol=1e-9)
    # The wall is dragged along with the TCP: F_E,x has the sign of the motion.
    assert np.sign(contacts.tcp_force[0]) == direction


# ---------------------------------------------------------------------------------------------
# Bar contacts on the links.


def _segment_distances(points, center):
    """Distance from ``center`` to each link segment, in numpy."""
    out = []
    for a, b in itertools.pairwise(points):
        s = np.clip((center - a) @ (b - a) / ((b - a) @ (b - a)), 0.0, 1.0)
        out.append(nrm(a + s * (b - a) - center))
    return np.array(out)


def _bar_on_link(rng, params, n, radius, penetration, joint_points):
    """A pose, a link, a distance along it and a bar centre touching only that link there."""
    for _ in range(1000):
        q = rng.uniform(-np.pi, np.pi, n)
        link = int(rng.integers(n))
        s = rng.uniform(0.2, 0.8) * params.lengths[link]
        th = np.cumsum(q)[link]
        u = np.array([np.cos(th), np.sin(th)])
        normal = rng.choice([-1.0, 1.0]) * np.array([-u[1], u[0]])  # outward, bar to point
        points = joint_points(params, q)
        point = points[link] + s * u
        center = point - (radius - penetration) * normal
        distances = _segment_distances(points, center)
        others = np.delete(distances, link)
        if others.size == 0 or others.min() > radius + 1e-3:
            return q, link, s, center, normal, point
    raise AssertionError("no isolated contact pose found")


@pytest.mark.parametrize("n", NS)
def test_bar_contact_on_a_link(n, rng, draw_params, assert_rel, reference):
    stiffness, damping, radius, penetration = 2e4, 20.0, 0.02, 0.003
    for _ in range(10):
        params = draw_params(rng, n)
        robot = params.robot()
        q, link, s, center, normal, _ = _bar_on_link(
            rng, params, n, radius, penetration, reference.joint_points
        )
        plant = nf.Plant(
            robot, nf.Environment(None, (nf.Obstacle(center, radius, stiffness, damping),)), 1e-4
        )
        point_jac = robot.point_jacobian(q, link, s)
        # At rest: k_b pen along the outward normal.
        contacts = plant.contacts(q, np.zeros(n))
        force = stiffness * penetration * normal
        assert contacts.obstacle_contact
        assert not contacts.wall_contact
        assert_rel(contacts.obstacle_force, force, 1e-9, "bar force")
        assert_rel(contacts.obstacle_forces, force[None, :], 1e-9, "per-bar force")
        assert_rel(contacts.joint_torque, point_jac.T @ force, 1e-9, "Jp^T f")
        np.testing.assert_array_equal(contacts.tcp_force, np.zeros(2))
        # Moving: fn = k pen - b (n . v_c), v_c the velocity of that material point.
        dq = rng.normal(0.0, 0.5, n)
        v_c = point_jac @ dq
        magnitude = max(0.0, stiffness * penetration - damping * normal @ v_c)
        contacts = plant.contacts(q, dq)
        assert_rel(contacts.obstacle_force, magnitude * normal, 1e-9, "bar force with damping")
        assert_rel(contacts.joint_torque, point_jac.T @ (magnitude * normal), 1e-9, "Jp^T f")


@pytest.mark.parametrize("n", NS)
def test_joint_touching_the_bar_counts_once(n, rng, draw_params, assert_rel, reference):
    # The bar on the outer side of a bent joint: the closest point of both links is the joint.
    stiffness, radius, offset = 2e4, 0.02, 0.012
    for joint in range(1, n):
        params = draw_params(rng, n)
        robot = params.robot()
        for _ in range(1000):
            q = rng.uniform(-np.pi, np.pi, n)
            q[joint] = rng.choice([-1.0, 1.0]) * rng.uniform(0.5, 2.5)
            th = np.cumsum(q)
            u_in = np.array([np.cos(th[joint - 1]), np.sin(th[joint - 1])])
            u_out = np.array([np.cos(th[joint]), np.sin(th[joint])])
            w = (u_in - u_out) / nrm(u_in - u_out)
            points = reference.joint_points(params, q)
            center = points[joint] + offset * w
            distances = _segment_distances(points, center)
            assert distances[joint - 1] == pytest.approx(offset)
            assert distances[joint] == pytest.approx(offset)
            if np.delete(distances, [joint - 1, joint]).min(initial=np.inf) > radius + 1e-3:
                break
        else:
            raise AssertionError("no pose found")
        bar = nf.Obstacle(center, radius, stiffness, 20.0)
        contacts = nf.Plant(robot, nf.Environment(None, (bar,)), 1e-4).contacts(q, np.zeros(n))
        force = stiffness * (radius - offset) * (-w)  # outward: from the centre to the joint
        # The single-link value: the joint as the end of the inner link (= start of the outer).
        point_jac = robot.point_jacobian(q, joint - 1, params.lengths[joint - 1])
        np.testing.assert_allclose(point_jac, robot.point_jacobian(q, joint, 0.0), atol=1e-14)
        assert_rel(contacts.obstacle_force, force, 1e-9, f"joint {joint}: once, not twice")
        assert_rel(contacts.joint_torque, point_jac.T @ force, 1e-9, f"joint {joint}: Jp^T f")


def test_bar_centre_on_the_link_uses_the_link_normal(rng, draw_params, assert_rel, reference):
    # dist < 1e-12: the normal is the link's u_perp = (-sin th, cos th), the penetration r.
    params = draw_params(rng, 4)
    robot = params.robot()
    q = np.array([0.4, -0.8, 1.1, 0.3])
    th = np.cumsum(q)[2]
    s = 0.5 * params.lengths[2]
    center = reference.joint_points(params, q)[2] + s * np.array([np.cos(th), np.sin(th)])
    radius = 0.005
    if _segment_distances(reference.joint_points(params, q), center)[[0, 1, 3]].min() <= radius:
        pytest.fail("pose chosen for the test touches other links")
    bar = nf.Obstacle(center, radius, 2e4, 20.0)
    contacts = nf.Plant(robot, nf.Environment(None, (bar,)), 1e-4).contacts(q, np.zeros(4))
    force = 2e4 * radius * np.array([-np.sin(th), np.cos(th)])
    assert_rel(contacts.obstacle_force, force, 1e-9, "normal u_perp")
    assert_rel(contacts.joint_torque, robot.point_jacobian(q, 2, s).T @ force, 1e-9, "Jp^T f")


def test_two_bars_are_summed(rng, draw_params, assert_rel, reference):
    params = draw_params(rng, 4)
    robot = params.robot()
    q, link, s, center, normal, _ = _bar_on_link(
        rng, params, 4, 0.02, 0.003, reference.joint_points
    )
    far = nf.Obstacle(center + np.array([10.0, 10.0]), 0.02, 2e4, 20.0)  # touches nothing
    near = nf.Obstacle(center, 0.02, 2e4, 20.0)
    contacts = nf.Plant(robot, nf.Environment(None, (far, near)), 1e-4).contacts(q, np.zeros(4))
    force = 2e4 * 0.003 * normal
    assert_rel(contacts.obstacle_forces, np.vstack([np.zeros(2), force]), 1e-9, "per bar")
    assert_rel(contacts.obstacle_force, force, 1e-9, "sum")
    assert_rel(contacts.joint_torque, robot.point_jacobian(q, link, s).T @ force, 1e-9, "Jp^T f")
