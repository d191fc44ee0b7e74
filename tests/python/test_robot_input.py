"""Input checks of PlanarRobot and decompose; defaults and the paper's robot
(docs/method.md#defaults)."""

from __future__ import annotations

import re

import nsforce as nf
import numpy as np
import pytest

LENGTHS = [0.5, 0.4, 0.3, 0.2]
MASSES = [2.0, 1.5, 1.0, 0.5]
Q = np.array([0.3, -0.7, 1.1, 0.4])
DQ = np.array([1.0, -2.0, 0.5, 3.0])
TAU = np.array([1.0, -0.5, 0.25, 0.1])


@pytest.fixture
def robot():
    return nf.PlanarRobot(LENGTHS, MASSES, gravity=(0.0, -9.81))


def _kwargs(**changes):
    base = {
        "lengths": list(LENGTHS),
        "masses": list(MASSES),
        "com_distances": [0.25, 0.2, 0.15, 0.1],
        "inertias": [0.04, 0.02, 0.01, 0.005],
        "gravity": [0.0, -9.81],
    }
    base.update(changes)
    return base


def _replace(values, index, value):
    values = list(values)
    values[index] = value
    return values


# ---- PlanarRobot construction ----
@pytest.mark.parametrize(
    "name", ["lengths", "masses", "com_distances", "inertias"], ids=lambda name: name
)
@pytest.mark.parametrize("size", [3, 5])
def test_wrong_parameter_length(name, size):
    if name == "lengths":
        # A different length of `lengths` changes n: the other arrays no longer match it.
        with pytest.raises(ValueError, match=r"masses must have shape \(\d,\)"):
            nf.PlanarRobot(**_kwargs(lengths=[0.3] * size))
        return
    bad = [0.1] * size
    with pytest.raises(ValueError, match=rf"{name} must have shape \(4,\), got shape \({size},\)"):
        nf.PlanarRobot(**_kwargs(**{name: bad}))


@pytest.mark.parametrize("gravity", [[0.0], [0.0, -9.81, 0.0], [[0.0, -9.81]]])
def test_wrong_gravity_shape(gravity):
    with pytest.raises(ValueError, match=r"gravity must have shape \(2,\)"):
        nf.PlanarRobot(**_kwargs(gravity=gravity))


@pytest.mark.parametrize("n", [0, 1, 2, 8, 12])
def test_unsupported_number_of_joints(n):
    with pytest.raises(ValueError, match=rf"lengths must have 3 to 7 entries.*got {n}\b"):
        nf.PlanarRobot([0.3] * n, [1.0] * n)


@pytest.mark.parametrize("n", [3, 4, 5, 6, 7])
def test_supported_number_of_joints(n):
    robot = nf.PlanarRobot([0.3] * n, [1.0] * n)
    assert robot.dof == n
    assert robot.jacobian(np.zeros(n)).shape == (2, n)
    assert robot.mass_matrix(np.zeros(n)).shape == (n, n)


@pytest.mark.parametrize("name", ["lengths", "masses", "inertias"])
@pytest.mark.parametrize(("value", "shown"), [(0.0, "0"), (-0.5, "-0.5"), (-2.0, "-2")])
def test_non_positive_parameter(name, value, shown):
    values = _kwargs()[name]
    with pytest.raises(
        ValueError, match=rf"^{name}\[1\] must be positive.*got {re.escape(shown)}$"
    ):
        nf.PlanarRobot(**_kwargs(**{name: _replace(values, 1, value)}))


@pytest.mark.parametrize("name", ["lengths", "masses", "com_distances", "inertias"])
@pytest.mark.parametrize(("value", "shown"), [(np.nan, "nan"), (np.inf, "inf"), (-np.inf, "-inf")])
def test_non_finite_parameter(name, value, shown):
    values = _kwargs()[name]
    with pytest.raises(ValueError, match=rf"{name} must be finite.*{re.escape(shown)}"):
        nf.PlanarRobot(**_kwargs(**{name: _replace(values, 2, value)}))


@pytest.mark.parametrize(("value", "shown"), [(np.nan, "nan"), (np.inf, "inf")])
def test_non_finite_gravity(value, shown):
    with pytest.raises(ValueError, match=rf"gravity must be finite.*{shown}"):
        nf.PlanarRobot(**_kwargs(gravity=[value, -9.81]))


def test_com_distances_may_be_zero_or_negative():
    robot = nf.PlanarRobot(**_kwargs(com_distances=[0.0, -0.1, 0.5, 0.0]))
    np.testing.assert_array_equal(robot.com_distances, [0.0, -0.1, 0.5, 0.0])
    assert np.linalg.eigvalsh(robot.mass_matrix(Q)).min() > 0.0


@pytest.mark.parametrize("name", ["lengths", "masses", "com_distances", "inertias", "gravity"])
def test_string_parameter(name):
    with pytest.raises(TypeError, match=name):
        nf.PlanarRobot(**_kwargs(**{name: "abc"}))


@pytest.mark.parametrize("name", ["lengths", "masses", "com_distances", "inertias", "gravity"])
@pytest.mark.parametrize(
    "bad",
    [["a", "b", "c", "d"], [1 + 1j, 1.0, 1.0, 1.0], [object()] * 4],
    ids=["strings", "complex", "objects"],
)
def test_non_numeric_parameter(name, bad):
    if name == "gravity":
        bad = bad[:2]
    with pytest.raises(TypeError, match=name):
        nf.PlanarRobot(**_kwargs(**{name: bad}))


@pytest.mark.parametrize("name", ["masses", "com_distances", "inertias"])
def test_two_dimensional_parameter(name):
    values = np.asarray(_kwargs()[name])[None, :]
    with pytest.raises(ValueError, match=rf"{name} must have shape \(4,\), got shape \(1, 4\)"):
        nf.PlanarRobot(**_kwargs(**{name: values}))


def test_two_dimensional_lengths():
    with pytest.raises(ValueError, match=r"lengths must be a 1-D array, got shape \(1, 4\)"):
        nf.PlanarRobot(**_kwargs(lengths=np.asarray(LENGTHS)[None, :]))


def test_parameters_are_read_only_copies(robot):
    with pytest.raises(AttributeError):
        robot.lengths = np.ones(4)
    lengths = robot.lengths
    lengths[0] = 100.0
    np.testing.assert_array_equal(robot.lengths, LENGTHS)


# ---- per-state methods ----
def _methods(robot):
    """(name, call(q, dq, tau), parameters it takes) for every per-state method."""
    return {
        "tcp_position": (lambda q, dq, tau: robot.tcp_position(q), "q"),
        "joint_positions": (lambda q, dq, tau: robot.joint_positions(q), "q"),
        "point_jacobian": (lambda q, dq, tau: robot.point_jacobian(q, 1, 0.1), "q"),
        "jacobian": (lambda q, dq, tau: robot.jacobian(q), "q"),
        "jacobian_dot": (lambda q, dq, tau: robot.jacobian_dot(q, dq), "q dq"),
        "jacobian_derivatives": (lambda q, dq, tau: robot.jacobian_derivatives(q), "q"),
        "mass_matrix": (lambda q, dq, tau: robot.mass_matrix(q), "q"),
        "coriolis_matrix": (lambda q, dq, tau: robot.coriolis_matrix(q, dq), "q dq"),
        "gravity_torque": (lambda q, dq, tau: robot.gravity_torque(q), "q"),
        "forward_dynamics": (lambda q, dq, tau: robot.forward_dynamics(q, dq, tau), "q dq tau"),
        "kinetic_energy": (lambda q, dq, tau: robot.kinetic_energy(q, dq), "q dq"),
        "potential_energy": (lambda q, dq, tau: robot.potential_energy(q), "q"),
        "decompose": (lambda q, dq, tau: nf.decompose(robot, q, dq).nbar, "q dq"),
        "decompose_mp": (
            lambda q, dq, tau: nf.decompose(robot, q, dq, "moore_penrose").nbar,
            "q dq",
        ),
    }


METHODS = list(_methods(None))
BAD_VECTORS = {
    "short": (np.zeros(3), ValueError, r"must have shape \(4,\), got shape \(3,\)"),
    "long": (np.zeros(5), ValueError, r"must have shape \(4,\), got shape \(5,\)"),
    "matrix": (np.zeros((1, 4)), ValueError, r"must have shape \(4,\), got shape \(1, 4\)"),
    "scalar": (0.5, ValueError, r"must have shape \(4,\), got shape .*0\.5"),
    "nan": (np.array([0.1, np.nan, 0.2, 0.3]), ValueError, r"must be finite, got .*nan"),
    "inf": (np.array([0.1, 0.2, np.inf, 0.3]), ValueError, r"must be finite, got .*inf"),
    "string": ("abcd", TypeError, r"must be a numeric array"),
    "strings": (["a", "b", "c", "d"], TypeError, r"must be a real numeric array"),
    "complex": (np.ones(4, dtype=complex), TypeError, r"must be a real numeric array"),
    "none": (None, TypeError, r"must be a real numeric array"),
}


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("bad", list(BAD_VECTORS))
def test_bad_state_vector(robot, method, bad):
    call, takes = _methods(robot)[method]
    value, error, message = BAD_VECTORS[bad]
    for name in takes.split():
        args = {"q": Q, "dq": DQ, "tau": TAU, name: value}
        with pytest.raises(error, match=rf"^{name} {message}"):
            call(args["q"], args["dq"], args["tau"])
    # The robot is unharmed by the refused calls.
    np.testing.assert_array_equal(
        np.asarray(call(Q, DQ, TAU)), np.asarray(_methods(robot)[method][0](Q, DQ, TAU))
    )


def test_scalar_state_reports_its_own_shape(robot):
    # A scalar has shape (), and the message must say so (not the shape of a converted copy).
    with pytest.raises(ValueError, match=r"^q must have shape \(4,\), got shape \(\): 0\.5$"):
        robot.jacobian(0.5)


@pytest.mark.parametrize("link", [-1, 4, 100])
def test_point_jacobian_bad_link(robot, link):
    with pytest.raises(ValueError, match=rf"link must be in \[0, 4\), got {link}"):
        robot.point_jacobian(Q, link, 0.1)


@pytest.mark.parametrize("link", [1.0, 1.5, True, "1", None])
def test_point_jacobian_non_integer_link(robot, link):
    with pytest.raises(TypeError, match=f"link must be an integer, got {re.escape(repr(link))}"):
        robot.point_jacobian(Q, link, 0.1)


def test_point_jacobian_numpy_integer_link(robot):
    np.testing.assert_array_equal(
        robot.point_jacobian(Q, np.int64(2), 0.1), robot.point_jacobian(Q, 2, 0.1)
    )


@pytest.mark.parametrize("distance", [np.nan, np.inf, -np.inf])
def test_point_jacobian_non_finite_distance(robot, distance):
    with pytest.raises(ValueError, match=f"distance must be finite, got {distance!r}"):
        robot.point_jacobian(Q, 1, distance)


@pytest.mark.parametrize("distance", ["abc", None, [0.1, 0.2]], ids=["string", "none", "list"])
def test_point_jacobian_non_numeric_distance(robot, distance):
    # The error must name the parameter, like every other argument check.
    with pytest.raises((TypeError, ValueError), match="distance"):
        robot.point_jacobian(Q, 1, distance)


# ---- decompose ----
@pytest.mark.parametrize("inverse", ["pseudo", "Moore_Penrose", "", None, 1])
def test_decompose_unknown_inverse(robot, inverse):
    with pytest.raises(
        ValueError, match=f"inverse must be one of .*got {re.escape(repr(inverse))}"
    ):
        nf.decompose(robot, Q, DQ, inverse)


def test_decompose_needs_a_robot(robot):
    with pytest.raises(
        TypeError, match=r"robot must be a nsforce\.PlanarRobot or nsforce\.SpatialRobot, got list"
    ):
        nf.decompose([1, 2, 3], Q, DQ)


# ---- memory layouts and dtypes ----
def _layouts(vector):
    """The same values as a row of a Fortran-ordered matrix, a strided view, a negative-stride view,
    a column of a Fortran-ordered matrix, a list and a tuple: every one must give bitwise the same
    results as the contiguous array."""
    n = len(vector)
    fortran = np.asfortranarray(np.tile(vector, (3, 1)))  # rows are strided in Fortran order
    wide = np.zeros(3 * n)
    wide[::3] = vector
    reversed_storage = np.ascontiguousarray(vector[::-1])[::-1]
    column = np.asfortranarray(np.column_stack([vector, -vector]))[:, 0]
    return {
        "fortran_row": fortran[1],
        "strided": wide[::3],
        "reversed": reversed_storage,
        "fortran_column": column,
        "list": list(vector),
        "tuple": tuple(vector),
    }


@pytest.mark.parametrize("layout", list(_layouts(Q)))
def test_layouts_give_same_results(robot, layout):
    q = _layouts(Q)[layout]
    dq = _layouts(DQ)[layout]
    tau = _layouts(TAU)[layout]
    if isinstance(q, np.ndarray):
        assert not q.flags.c_contiguous or layout == "fortran_column"
    for method, (call, _) in _methods(robot).items():
        np.testing.assert_array_equal(
            np.asarray(call(q, dq, tau)), np.asarray(call(Q, DQ, TAU)), err_msg=method
        )


@pytest.mark.parametrize("layout", list(_layouts(np.asarray(LENGTHS))))
def test_parameter_layouts_give_same_robot(layout):
    params = {k: np.asarray(v, dtype=float) for k, v in _kwargs().items()}
    reference = nf.PlanarRobot(**params)
    robot = nf.PlanarRobot(**{k: _layouts(v)[layout] for k, v in params.items()})
    assert robot == reference
    np.testing.assert_array_equal(robot.mass_matrix(Q), reference.mass_matrix(Q))
    np.testing.assert_array_equal(robot.gravity_torque(Q), reference.gravity_torque(Q))


def test_integer_arrays_are_accepted():
    robot = nf.PlanarRobot([1, 2, 1], np.array([3, 2, 1]), [0, 1, 1], [1, 1, 1], (0, -10))
    reference = nf.PlanarRobot(
        [1.0, 2.0, 1.0], [3.0, 2.0, 1.0], [0.0, 1.0, 1.0], [1.0, 1.0, 1.0], (0.0, -10.0)
    )
    assert robot == reference
    assert robot.lengths.dtype == np.float64
    q_int = np.array([1, -1, 2], dtype=np.int32)
    dq_int = np.array([2, 0, -3], dtype=np.int64)
    tau_int = [1, 2, 3]
    q = q_int.astype(float)
    dq = dq_int.astype(float)
    np.testing.assert_array_equal(robot.jacobian(q_int), reference.jacobian(q))
    np.testing.assert_array_equal(robot.mass_matrix(q_int), reference.mass_matrix(q))
    np.testing.assert_array_equal(
        robot.forward_dynamics(q_int, dq_int, tau_int),
        reference.forward_dynamics(q, dq, [1.0, 2.0, 3.0]),
    )
    np.testing.assert_array_equal(
        nf.decompose(robot, q_int, dq_int).nbar_dot, nf.decompose(reference, q, dq).nbar_dot
    )


def test_float32_inputs_are_converted():
    q32 = Q.astype(np.float32)
    robot = nf.PlanarRobot(LENGTHS, MASSES)
    np.testing.assert_array_equal(robot.jacobian(q32), robot.jacobian(q32.astype(np.float64)))


# ---- defaults and the paper's robot ----
def test_default_com_distances_and_inertias():
    lengths = np.array([0.5, 0.4, 0.3])
    masses = np.array([2.0, 1.5, 1.0])
    robot = nf.PlanarRobot(lengths, masses)
    np.testing.assert_allclose(robot.com_distances, lengths / 2, rtol=1e-15, atol=0)
    np.testing.assert_allclose(robot.inertias, masses * lengths**2 / 12, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(robot.gravity, [0.0, 0.0])
    explicit = nf.PlanarRobot(lengths, masses, lengths / 2, masses * lengths**2 / 12)
    np.testing.assert_allclose(
        robot.mass_matrix([0.1, 0.2, 0.3]), explicit.mass_matrix([0.1, 0.2, 0.3]), rtol=1e-14
    )


def test_paper_robot():
    robot = nf.PlanarRobot.paper()
    lengths = np.full(4, 0.25)
    masses = np.array([1.0, 0.8, 0.6, 0.5])
    assert robot.dof == 4
    np.testing.assert_array_equal(robot.lengths, lengths)
    np.testing.assert_array_equal(robot.masses, masses)
    np.testing.assert_allclose(robot.com_distances, lengths / 2, rtol=1e-15, atol=0)
    np.testing.assert_allclose(robot.inertias, masses * lengths**2 / 12, rtol=1e-15, atol=0)
    np.testing.assert_array_equal(robot.gravity, [0.0, 0.0])
    # Stretched along +x at q = 0, one metre of arm.
    np.testing.assert_allclose(robot.tcp_position(np.zeros(4)), [1.0, 0.0], rtol=0, atol=1e-15)
    assert robot.potential_energy([0.3, 0.2, 0.1, 0.0]) == 0.0
