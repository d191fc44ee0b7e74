"""The Python boundary, example by example (README "Real-time use"; docs/realtime.md).

Promise 8, the per-call entry points: ``Controller.step`` (``q``, ``dq``, ``measured_force`` and the
``TaskReference`` fields), the controller's other per-state calls, ``Plant.step`` /
``.acceleration`` / ``.contacts``, the secondary-task functions and the ``Obstacle`` centre. Every
array argument either gives bitwise the result of its C-contiguous float64 copy (lists, tuples,
strided, negative-stride and Fortran-ordered views, big-endian and read-only arrays, integer and
float32 dtypes) or is refused with a ``TypeError`` (strings, ``None``, objects, complex,
booleans) or a ``ValueError`` (any other shape, ragged sequences) whose message starts with the
argument's name. Non-finite or out-of-limit values reach the controller, which flags them
(``Status.INVALID_INPUT``, safe torque) exactly as in C++; every other entry point refuses them.
The robot's own methods and ``decompose`` are covered in ``test_robot_input.py``; only the
big-endian and read-only layouts are added here.

Promise 9, construction: ``ControllerGains``, ``SecondaryTask``, the ``Controller`` options,
``Wall``, ``Obstacle`` and ``Plant`` refuse every invalid value with a ``ValueError`` naming the
field AND the value; the C++ validators behind them (reached directly through ``nsforce._core``)
name both as well. (``PlanarRobot`` parameters: ``test_robot_input.py``.)
"""

from __future__ import annotations

import re

import nsforce as nf
import numpy as np
import pytest
from nsforce import _core

N = 4
LENGTHS = [0.5, 0.4, 0.3, 0.2]
MASSES = [2.0, 1.5, 1.0, 0.5]
Q = np.array([0.3, -0.7, 1.1, 0.4])  # task conditioning 0.093: no status bit at the defaults
DQ = np.array([1.0, -2.0, 0.5, 3.0])
TAU = np.array([1.0, -0.5, 0.25, 0.1])
FORCE = np.array([0.5, 9.0])  # measured F_E (N)
REF = {
    "position": np.array([0.01, -0.02]),  # offset from the TCP (m)
    "velocity": np.array([0.1, 0.0]),
    "acceleration": np.array([0.5, -0.3]),
    "force": np.array([0.0, 10.0]),
}
COMMAND_FIELDS = (
    "torque",
    "task_acceleration",
    "null_space_velocity",
    "null_space_acceleration",
    "null_space_error",
    "task_conditioning",
    "manipulability",
    "status",
)


@pytest.fixture(scope="module")
def robot():
    return nf.PlanarRobot(LENGTHS, MASSES, gravity=(0.0, -9.81))


def _reference(robot, **fields):
    """The test's reference, with ``fields`` replaced (as given, any layout or dtype)."""
    values = dict(REF, position=robot.tcp_position(Q) + REF["position"])
    values.update(fields)
    return nf.TaskReference(**values)


def _environment():
    return nf.Environment(nf.Wall(), (nf.Obstacle(),))


def _assert_same_command(actual, expected):
    for name in COMMAND_FIELDS:
        np.testing.assert_array_equal(getattr(actual, name), getattr(expected, name), err_msg=name)


# ---------------------------------------------------------------------------------------------
# Promise 8: shapes and dtypes refused, naming the argument.


def _bad_vectors(size):
    """(value, error, message after the argument's name) for a vector argument of ``size``."""
    shape = rf"\({size},\)"
    return {
        "short": (np.zeros(size - 1), ValueError, rf"must have shape {shape}, got shape"),
        "long": (np.zeros(size + 1), ValueError, rf"must have shape {shape}, got shape"),
        "empty": ([], ValueError, rf"must have shape {shape}, got shape \(0,\)"),
        "row": (np.zeros((1, size)), ValueError, rf"must have shape {shape}, got shape \(1, "),
        "column": (np.zeros((size, 1)), ValueError, rf"must have shape {shape}, got shape"),
        "scalar": (0.5, ValueError, rf"must have shape {shape}, got shape \(\): 0\.5"),
        "ragged": ([0.1, [0.2, 0.3]] + [0.0] * (size - 2), ValueError, "must be a numeric array"),
        "string": ("ab", TypeError, "must be a numeric array"),
        "strings": (["a"] * size, TypeError, "must be a real numeric array.*dtype <U1"),
        "complex": (np.ones(size, dtype=complex), TypeError, "must be a real numeric.*complex128"),
        "objects": ([object()] * size, TypeError, "must be a real numeric array.*dtype object"),
        "none": (None, TypeError, "must be a real numeric array.*dtype object"),
        "bool": (np.ones(size, dtype=bool), TypeError, "must be a real numeric array.*dtype bool"),
    }


BAD = list(_bad_vectors(N))


def _step_call(robot, controller, *, q=Q, dq=DQ, measured_force=FORCE, **reference):
    return controller.step(q, dq, _reference(robot, **reference), measured_force)


@pytest.mark.parametrize("bad", BAD)
@pytest.mark.parametrize(
    "name", ["q", "dq", "measured_force", "position", "velocity", "acceleration", "force"]
)
def test_step_refuses_bad_arrays_by_name(robot, name, bad):
    size = N if name in ("q", "dq") else 2
    value, error, message = _bad_vectors(size)[bad]
    # A rate limit makes the controller's state visible: a refused call must not touch it.
    controller = nf.Controller(robot, torque_rate_limit=50.0)
    with pytest.raises(error, match=rf"^{name} {message}"):
        _step_call(robot, controller, **{name: value})
    fresh = nf.Controller(robot, torque_rate_limit=50.0)
    _assert_same_command(_step_call(robot, controller), _step_call(robot, fresh))


@pytest.mark.parametrize("reference", [None, (0.0, 0.0), {"position": (0.0, 0.0)}])
def test_step_refuses_a_reference_of_another_type(robot, reference):
    controller = nf.Controller(robot)
    with pytest.raises(TypeError, match=r"^reference must be a nsforce\.TaskReference"):
        controller.step(Q, DQ, reference, FORCE)


def _other_calls(robot):
    """Per-state calls besides step: name -> (call(q, dq, tau, force), the arguments it takes)."""
    controller = nf.Controller(robot)
    plant = nf.Plant(robot, _environment(), 1e-4)
    return {
        "phid": (lambda q, dq, tau, f: controller.desired_null_space_velocity(q), "q"),
        "phidd": (lambda q, dq, tau, f: controller.desired_null_space_acceleration(q, dq), "q dq"),
        "reset": (lambda q, dq, tau, f: controller.reset(tau), "applied_torque"),
        "plant_step": (lambda q, dq, tau, f: plant.step(q, dq, tau), "q dq tau"),
        "plant_acceleration": (lambda q, dq, tau, f: plant.acceleration(q, dq, tau), "q dq tau"),
        "plant_contacts": (lambda q, dq, tau, f: plant.contacts(q, dq).joint_torque, "q dq"),
        "torque_cost_gradient": (lambda q, dq, tau, f: nf.torque_cost_gradient(robot, q, f), "q"),
        "torque_cost_force": (lambda q, dq, tau, f: nf.torque_cost_gradient(robot, Q, f), "force"),
        "manipulability": (lambda q, dq, tau, f: nf.manipulability(robot, q), "q"),
        "manipulability_gradient": (
            lambda q, dq, tau, f: nf.manipulability_gradient(robot, q),
            "q",
        ),
    }


OTHER_CALLS = list(_other_calls(nf.PlanarRobot.paper()))
NON_FINITE = {
    "nan": (np.nan, "nan"),
    "inf": (np.inf, "inf"),
    "-inf": (-np.inf, "-inf"),
}


def _call_with(call, takes_name, value):
    args = {"q": Q, "dq": DQ, "tau": TAU, "applied_torque": TAU, "force": FORCE, takes_name: value}
    tau = args["applied_torque"] if takes_name == "applied_torque" else args["tau"]
    return call(args["q"], args["dq"], tau, args["force"])


@pytest.mark.parametrize(
    ("call", "bad"),
    [
        (call, bad)
        for call in OTHER_CALLS
        for bad in [*BAD, *NON_FINITE]
        if (call, bad) != ("reset", "none")  # reset(None) is reset(): zero applied torque
    ],
)
def test_other_per_state_calls_refuse_bad_arrays_by_name(robot, call, bad):
    function, takes = _other_calls(robot)[call]
    for name in takes.split():
        size = 2 if name == "force" else N
        if bad in NON_FINITE:
            number, shown = NON_FINITE[bad]
            value = np.array([0.1] * size)
            value[1] = number
            error, message = ValueError, rf"must be finite, got .*{re.escape(shown)}"
        else:
            value, error, message = _bad_vectors(size)[bad]
        with pytest.raises(error, match=rf"^{name} {message}"):
            _call_with(function, name, value)


# ---------------------------------------------------------------------------------------------
# Promise 8: every layout and dtype numpy can turn into the float64 values gives the same result.


def _layouts(vector):
    """The values of ``vector`` in other memory layouts and containers (all equal to it)."""
    vector = np.asarray(vector, dtype=float)
    n = len(vector)
    wide = np.zeros(3 * n)
    wide[1::3] = vector
    readonly = vector.copy()
    readonly.setflags(write=False)
    return {
        "fortran_row": np.asfortranarray(np.tile(vector, (3, 1)))[1],
        "strided": wide[1::3],
        "reversed": np.ascontiguousarray(vector[::-1])[::-1],
        "fortran_column": np.asfortranarray(np.column_stack([-vector, vector]))[:, 1],
        "big_endian": vector.astype(">f8"),
        "readonly": readonly,
        "list": vector.tolist(),
        "tuple": tuple(vector.tolist()),
    }


LAYOUTS = list(_layouts(Q))


def test_layouts_are_what_they_claim():
    layouts = _layouts(Q)
    assert not layouts["fortran_row"].flags.c_contiguous
    assert not layouts["strided"].flags.c_contiguous
    assert layouts["reversed"].strides[0] < 0
    assert layouts["big_endian"].dtype.byteorder == ">"
    assert not layouts["readonly"].flags.writeable
    for layout in layouts.values():
        np.testing.assert_array_equal(np.asarray(layout, dtype=float), Q)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_step_layouts_give_the_same_command(robot, layout):
    expected = _step_call(robot, nf.Controller(robot))
    assert expected.status == nf.Status.OK
    x = robot.tcp_position(Q) + REF["position"]
    arrays = {"q": Q, "dq": DQ, "measured_force": FORCE, **REF, "position": x}
    for name, value in arrays.items():
        command = _step_call(robot, nf.Controller(robot), **{name: _layouts(value)[layout]})
        for field in COMMAND_FIELDS:
            np.testing.assert_array_equal(
                getattr(command, field), getattr(expected, field), err_msg=f"{name}: {field}"
            )


def _value_of(name):
    return {"q": Q, "dq": DQ, "tau": TAU, "applied_torque": TAU, "force": FORCE}[name]


@pytest.mark.parametrize("layout", LAYOUTS)
def test_other_call_layouts_give_the_same_result(robot, layout):
    for call, (function, takes) in _other_calls(robot).items():
        if call == "reset":
            continue  # returns nothing; its effect is checked below
        expected = np.asarray(_call_with(function, takes.split()[0], _value_of(takes.split()[0])))
        for name in takes.split():
            actual = _call_with(function, name, _layouts(_value_of(name))[layout])
            np.testing.assert_array_equal(np.asarray(actual), expected, err_msg=f"{call}({name})")
    # reset(applied_torque) seeds the rate limiter: the next command shows it.
    commands = []
    for torque in (TAU, _layouts(TAU)[layout]):
        controller = nf.Controller(robot, torque_rate_limit=10.0)
        controller.reset(torque)
        commands.append(_step_call(robot, controller))
    assert commands[0].status == nf.Status.SATURATED
    _assert_same_command(commands[1], commands[0])


@pytest.mark.parametrize("layout", ["big_endian", "readonly"])
def test_robot_methods_accept_big_endian_and_readonly(robot, layout):
    # The other layouts of the robot's methods and decompose: test_robot_input.py.
    q, dq, tau = (_layouts(v)[layout] for v in (Q, DQ, TAU))
    np.testing.assert_array_equal(robot.jacobian(q), robot.jacobian(Q))
    np.testing.assert_array_equal(robot.coriolis_matrix(q, dq), robot.coriolis_matrix(Q, DQ))
    np.testing.assert_array_equal(
        robot.forward_dynamics(q, dq, tau), robot.forward_dynamics(Q, DQ, TAU)
    )
    np.testing.assert_array_equal(
        nf.decompose(robot, q, dq).nbar_dot, nf.decompose(robot, Q, DQ).nbar_dot
    )


def _matrix_layouts(matrix):
    matrix = np.asarray(matrix, dtype=float)
    big = np.zeros((4, 4))
    big[::2, ::2] = matrix
    return {
        "fortran": np.asfortranarray(matrix),
        "transposed_view": np.ascontiguousarray(matrix.T).T,
        "strided": big[::2, ::2],
        "big_endian": matrix.astype(">f8"),
        "nested_lists": matrix.tolist(),
        "nested_tuples": tuple(map(tuple, matrix.tolist())),
    }


@pytest.mark.parametrize("layout", list(_matrix_layouts(np.eye(2))))
def test_gain_layouts_give_the_same_gains(robot, layout):
    # Full symmetric gains with distinct entries; a transposed read shows in the refusal of an
    # asymmetric matrix, whose message quotes it as given.
    kp = np.array([[900.0, 30.0], [30.0, 400.0]])
    kv = np.array([[80.0, -5.0], [-5.0, 60.0]])
    kf = np.array([[0.2, 0.05], [0.05, 1.5]])
    expected = nf.ControllerGains(kp, kv, kf, 3.0)
    gains = nf.ControllerGains(*(_matrix_layouts(m)[layout] for m in (kp, kv, kf)), kn=3.0)
    assert gains == expected
    for name in ("kp", "kv", "kf"):
        assert getattr(gains, name).flags.c_contiguous
    _assert_same_command(
        _step_call(robot, nf.Controller(robot, gains)),
        _step_call(robot, nf.Controller(robot, expected)),
    )
    asymmetric = _matrix_layouts(np.array([[900.0, 30.0], [0.0, 400.0]]))[layout]
    with pytest.raises(
        ValueError,
        match=r"^gains\.kp must be symmetric.*got \[\[900, 30\], \[0, 400\]\] \(not symmetric",
    ):
        nf.ControllerGains(kp=asymmetric)


@pytest.mark.parametrize("layout", LAYOUTS)
def test_option_and_obstacle_layouts(robot, layout):
    posture = np.array([0.2, -0.1, 0.4, 0.0])
    limit = np.array([40.0, 20.0, 2.0, 1.0])
    options = {"null_space_law": "posture", "posture": posture, "torque_limit": limit}
    expected = _step_call(robot, nf.Controller(robot, **options))
    assert expected.status == nf.Status.SATURATED
    changed = {
        name: _layouts(value)[layout] for name, value in options.items() if name != "null_space_law"
    }
    _assert_same_command(
        _step_call(robot, nf.Controller(robot, null_space_law="posture", **changed)), expected
    )
    center = np.array([0.3, 0.2])
    assert nf.Obstacle(_layouts(center)[layout]) == nf.Obstacle(center)


def test_integer_and_float32_arrays_are_converted(robot):
    q_int = np.array([1, -1, 2, 0], dtype=np.int32)
    dq_int = np.array([2, 0, 3, 1], dtype=np.uint8)
    force_int = [0, 10]
    plant = nf.Plant(robot, _environment(), 1e-4)
    q, dq = q_int.astype(float), dq_int.astype(float)
    reference = _reference(robot, force=np.array([0, 10], dtype=np.int16))
    as_float = _reference(robot, force=np.array([0.0, 10.0]))
    _assert_same_command(
        nf.Controller(robot).step(q_int, dq_int, reference, force_int),
        nf.Controller(robot).step(q, dq, as_float, [0.0, 10.0]),
    )
    np.testing.assert_array_equal(
        np.array(plant.step(q_int, dq_int, [1, 2, 3, 4])),
        np.array(plant.step(q, dq, [1.0, 2.0, 3.0, 4.0])),
    )
    q32 = Q.astype(np.float32)
    _assert_same_command(
        _step_call(robot, nf.Controller(robot), q=q32),
        _step_call(robot, nf.Controller(robot), q=q32.astype(np.float64)),
    )
    assert nf.ControllerGains(kp=[4, 1], kn=2) == nf.ControllerGains(kp=[4.0, 1.0], kn=2.0)
    assert nf.Obstacle(np.array([1, -1], dtype=np.int8)) == nf.Obstacle((1.0, -1.0))


# ---------------------------------------------------------------------------------------------
# Promise 8: non-finite and out-of-limit input reaches the controller's status bits.


LIMITS = {  # the documented defaults (README "Real-time use", Controller docstring)
    "joint_angle": 1e3,
    "joint_velocity": 1e3,
    "position": 1e3,
    "velocity": 1e3,
    "acceleration": 1e6,
    "force": 1e6,
}
FIELD_LIMIT = {  # step argument -> the InputLimits field that bounds it
    "q": "joint_angle",
    "dq": "joint_velocity",
    "position": "position",
    "velocity": "velocity",
    "acceleration": "acceleration",
    "force": "force",
    "measured_force": "force",
}


def _with_entry(name, value, robot):
    base = {
        "q": Q,
        "dq": DQ,
        "measured_force": FORCE,
        **REF,
        "position": robot.tcp_position(Q) + REF["position"],
    }[name].copy()
    base[1] = value
    return base


def test_documented_input_limits_are_the_defaults():
    limits = _core.InputLimits()
    assert {name: getattr(limits, name) for name in nf.control.INPUT_LIMIT_FIELDS} == LIMITS
    # The docstring names every limit with its unit and leaves the values to the one place
    # they live (the C++ InputLimits defaults, checked above).
    doc = " ".join(nf.Controller.__doc__.split())
    for name in LIMITS:
        assert re.search(rf"``{name}`` \([^)]+\)", doc), name


@pytest.mark.parametrize("name", list(FIELD_LIMIT))
def test_limit_is_inclusive_and_beyond_it_is_invalid(robot, name):
    limit = LIMITS[FIELD_LIMIT[name]]
    for value, valid in (
        (limit, True),
        (-limit, True),
        (np.nextafter(limit, np.inf), False),
        (-np.nextafter(limit, np.inf), False),
        (1e300, False),
        (np.nan, False),
        (np.inf, False),
    ):
        controller = nf.Controller(robot)
        command = _step_call(robot, controller, **{name: _with_entry(name, value, robot)})
        assert np.all(np.isfinite(command.torque)), (name, value)
        assert bool(command.status & nf.Status.INVALID_INPUT) == (not valid), (name, value)
        if not valid:
            assert command.status == nf.Status.INVALID_INPUT
            np.testing.assert_array_equal(command.torque, np.zeros(N))


@pytest.mark.parametrize("name", list(FIELD_LIMIT))
def test_custom_input_limits_bound_their_field_only(robot, name):
    field = FIELD_LIMIT[name]
    # Both forces share the ``force`` limit.
    names = [n for n, f in FIELD_LIMIT.items() if f == field]

    def step(entry):
        values = {n: np.full(N if n in ("q", "dq") else 2, 0.25) for n in names}
        values[name][1] = entry
        return _step_call(robot, controller, **values).status

    controller = nf.Controller(robot, input_limits={field: 0.5})
    assert step(0.75) == nf.Status.INVALID_INPUT
    assert step(-0.5) & nf.Status.INVALID_INPUT == 0
    # Every other field keeps its default: the test's Q, DQ, forces exceed 0.5 there.
    assert step(0.5) & nf.Status.INVALID_INPUT == 0


def test_safe_torque_damping_mode(robot):
    controller = nf.Controller(robot, safe_mode="damping", safe_damping=2.5)
    bad_q = _with_entry("q", np.nan, robot)
    # Before any valid cycle there is no velocity to damp: zero.
    first = _step_call(robot, controller, q=bad_q)
    assert first.status == nf.Status.INVALID_INPUT
    np.testing.assert_array_equal(first.torque, np.zeros(N))
    assert _step_call(robot, controller).status == nf.Status.OK
    for _ in range(3):
        command = _step_call(robot, controller, q=bad_q)
        assert command.status == nf.Status.INVALID_INPUT
        np.testing.assert_array_equal(command.torque, -2.5 * DQ)


def test_safe_torque_hold_mode(robot):
    controller = nf.Controller(robot, safe_mode="hold", hold_cycles=2, safe_damping=0.5)
    valid = _step_call(robot, controller)
    assert valid.status == nf.Status.OK
    held = valid.torque.copy()
    bad_force = _with_entry("measured_force", np.inf, robot)
    torques = [_step_call(robot, controller, measured_force=bad_force).torque for _ in range(4)]
    np.testing.assert_array_equal(torques[0], held)
    np.testing.assert_array_equal(torques[1], held)
    np.testing.assert_array_equal(torques[2], -0.5 * DQ)  # hold_cycles spent: damping
    np.testing.assert_array_equal(torques[3], -0.5 * DQ)
    # A valid cycle restarts the count.
    assert _step_call(robot, controller).status == nf.Status.OK
    np.testing.assert_array_equal(
        _step_call(robot, controller, measured_force=bad_force).torque, held
    )


def test_safe_torque_obeys_the_torque_limit(robot):
    controller = nf.Controller(robot, safe_mode="damping", safe_damping=10.0, torque_limit=4.0)
    _step_call(robot, controller)
    command = _step_call(robot, controller, dq=_with_entry("dq", -np.inf, robot))
    assert command.status == nf.Status.INVALID_INPUT | nf.Status.SATURATED
    np.testing.assert_array_equal(command.torque, np.clip(-10.0 * DQ, -4.0, 4.0))


def test_reference_keeps_non_finite_values_for_the_controller():
    reference = nf.TaskReference([np.nan, 0.0], [np.inf, 0.0], [0.0, -np.inf], [1e300, 0.0])
    np.testing.assert_array_equal(reference.position, [np.nan, 0.0])
    np.testing.assert_array_equal(reference.velocity, [np.inf, 0.0])
    np.testing.assert_array_equal(reference.acceleration, [0.0, -np.inf])
    np.testing.assert_array_equal(reference.force, [1e300, 0.0])


def test_plant_step_reports_a_non_finite_result(robot):
    plant = nf.Plant(robot, _environment(), 1e-4)
    with pytest.raises(FloatingPointError, match="non-finite state"):
        plant.step(Q, DQ, np.full(N, 1e300))
    # The plant is unharmed.
    fresh = nf.Plant(robot, _environment(), 1e-4)
    np.testing.assert_array_equal(
        np.array(plant.step(Q, DQ, TAU)), np.array(fresh.step(Q, DQ, TAU))
    )


# ---------------------------------------------------------------------------------------------
# Promise 9: construction validates once; every refusal names the field and the value.


def _shown(value):
    """How the value appears in a C++ message (shortest round-trip form: ``-1``, ``0.5``)."""
    number = float(value)
    if not np.isfinite(number):
        return re.escape(str(number))
    return re.escape(repr(number).removesuffix(".0").replace("e-0", "e-").replace("e+0", "e+"))


GAIN_CASES = {
    "kp_asymmetric": (
        "kp",
        [[100.0, 5.0], [0.0, 100.0]],
        r"symmetric.*\[\[100, 5\], \[0, 100\]\] \(not symmetric: 5 != 0\)$",
    ),
    "kp_negative": (
        "kp",
        [[-1.0, 0.0], [0.0, 100.0]],
        r"semi-definite, got \[\[-1, 0\], \[0, 100\]\] \(eigenvalues -1, 100\)$",
    ),
    "kp_tiny_negative": ("kp", [[-1e-13, 0.0], [0.0, 1.0]], r"semi-definite, got \[\[-1e-13, 0\]"),
    "kf_indefinite": (
        "kf",
        [[1.0, 2.0], [2.0, 1.0]],
        r"semi-definite, got \[\[1, 2\], \[2, 1\]\] \(eigenvalues -1, 3\)$",
    ),
    "kf_negative_diagonal": (
        "kf",
        [0.0, -0.5],
        r"semi-definite, got \[\[0, 0\], \[0, -0\.5\]\]",
    ),
    "kv_semidefinite": (
        "kv",
        [[100.0, 0.0], [0.0, 0.0]],
        r" definite, got \[\[100, 0\], \[0, 0\]\] \(eigenvalues 0, 100\)$",
    ),
    "kv_indefinite": (
        "kv",
        [[10.0, 20.0], [20.0, 10.0]],
        r" definite, got \[\[10, 20\], \[20, 10\]\]",
    ),
    "kv_negative_scalar": ("kv", -3.0, r" definite, got \[\[-3, -?0\], \[-?0, -3\]\]"),
    "kv_zero": ("kv", 0.0, r" definite, got \[\[0, 0\], \[0, 0\]\] \(eigenvalues 0, 0\)$"),
    "kn_negative": ("kn", -1.0, r"finite and >= 0, got -1$"),
    "kn_tiny_negative": ("kn", -1e-300, r"finite and >= 0, got -1e-300$"),
    "kn_nan": ("kn", np.nan, r"finite and >= 0, got nan$"),
    "kn_inf": ("kn", np.inf, r"finite and >= 0, got inf$"),
}


@pytest.mark.parametrize("case", list(GAIN_CASES))
def test_invalid_gains_name_field_and_value(case):
    name, value, message = GAIN_CASES[case]
    with pytest.raises(ValueError, match=rf"^gains\.{name} must be .*{message}"):
        nf.ControllerGains(**{name: value})


@pytest.mark.parametrize("entry", [(0, 0), (0, 1), (1, 0), (1, 1)])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("name", ["kp", "kv", "kf"])
def test_non_finite_gain_entry_is_named(name, value, entry):
    matrix = np.array(getattr(nf.ControllerGains(), name))
    matrix[entry] = value
    with pytest.raises(
        ValueError, match=rf"^gains\.{name} must be finite, got .*{_shown(value)}\b"
    ):
        nf.ControllerGains(**{name: matrix})


@pytest.mark.parametrize(
    ("value", "error", "message"),
    [
        ("fast", TypeError, r"must be a real number, got 'fast'"),
        (True, TypeError, r"must be a real number, got True"),
        (1 + 2j, TypeError, r"must be a real number, got \(1\+2j\)"),
        ([1.0, 2.0, 3.0], ValueError, r"must have shape \(2, 2\), got shape \(3,\)"),
        (np.zeros((2, 2, 1)), ValueError, r"must have shape \(2, 2\), got shape \(2, 2, 1\)"),
        ([[1.0, 0.0], [0.0]], ValueError, r"must be a numeric array of shape \(2, 2\)"),
        ([True, False], TypeError, r"must be a real numeric array .*dtype bool"),
        (None, TypeError, r"must be a real number, got None"),
    ],
    ids=["string", "bool", "complex", "length_3", "3d", "ragged", "bool_diagonal", "none"],
)
@pytest.mark.parametrize("name", ["kp", "kv", "kf"])
def test_gain_of_wrong_type_or_shape_is_named(name, value, error, message):
    with pytest.raises(error, match=rf"^gains\.{name} {message}"):
        nf.ControllerGains(**{name: value})


def test_gains_accepted_in_python_are_accepted_by_the_controller(robot):
    # One check (C++ ControllerGains::validate, the one set_gains uses without its message): a
    # ControllerGains never fails later in Controller() or in set_gains.
    edge = nf.ControllerGains(kp=[[0.0, 1e-13], [1e-13, 0.0]], kf=[[1e-300, 0.0], [0.0, 0.0]])
    edge._core.validate()
    controller = nf.Controller(robot, edge)
    assert controller.set_gains(edge) == nf.Status.OK
    with pytest.raises(ValueError, match=r"^gains\.kp must be symmetric positive semi-definite"):
        nf.ControllerGains(kp=[[-1e-13, 0.0], [0.0, 1.0]])  # C++ refuses it: so does Python


@pytest.mark.parametrize("scale", [1e-300, 1e300])
def test_scaled_positive_definite_kv_is_accepted(scale):
    kv = scale * np.array([[1.0, 0.5], [0.5, 1.0]])  # eigenvalues 0.5 scale and 1.5 scale
    assert np.linalg.eigvalsh(kv).min() > 0.0
    assert nf.ControllerGains(kv=kv).kv[0, 0] == kv[0, 0]


@pytest.mark.parametrize("name", ["kp", "kf"])
def test_rank_one_gain_along_a_tilted_direction_is_accepted(name):
    # Position control along a wall tilted by 86.66 degrees: Kp = 2500 v v^T (PSD, rank 1).
    angle = 1.5125313912717886
    direction = np.array([np.cos(angle), np.sin(angle)])
    gain = 2500.0 * np.outer(direction, direction)
    assert np.linalg.eigvalsh(gain).min() >= -1e-12 * 2500.0
    assert np.array_equal(getattr(nf.ControllerGains(**{name: gain}), name), gain)


SECONDARY_CASES = {
    "w_tau_negative": ("w_tau", -0.5, ValueError, r"must be finite and non-negative, got -0\.5$"),
    "w_man_negative": ("w_man", -1e3, ValueError, r"must be finite and non-negative, got -1000$"),
    "k_o_negative": ("k_o", -2e-3, ValueError, r"must be finite and non-negative, got -0\.002$"),
    "w_tau_nan": ("w_tau", np.nan, ValueError, r"must be finite and non-negative, got nan$"),
    "w_man_inf": ("w_man", np.inf, ValueError, r"must be finite and non-negative, got inf$"),
    "k_o_minus_inf": ("k_o", -np.inf, ValueError, r"must be finite and non-negative, got -inf$"),
    "k_o_string": ("k_o", "0.002", TypeError, r"must be a real number, got '0\.002'$"),
    "w_tau_bool": ("w_tau", True, TypeError, r"must be a real number, got True$"),
    "force_nan": ("force", [np.nan, 10.0], ValueError, r"\[0\] must be finite, got nan$"),
    "force_inf": ("force", [0.0, -np.inf], ValueError, r"\[1\] must be finite, got -inf$"),
    "force_shape": ("force", [0.0, 10.0, 0.0], ValueError, r"must have shape \(2,\), got shape"),
    "force_bool": ("force", [False, True], TypeError, r"must be a real numeric array"),
}


@pytest.mark.parametrize("case", list(SECONDARY_CASES))
def test_invalid_secondary_task_names_field_and_value(case):
    name, value, error, message = SECONDARY_CASES[case]
    with pytest.raises(error, match=rf"^secondary\.{name} ?{message}"):
        nf.SecondaryTask(**{name: value})


OPTION_CASES = {
    "control_period_zero": ({"control_period": 0.0}, r"^control_period must be .*, got 0$"),
    "control_period_negative": ({"control_period": -1e-3}, r"^control_period .*got -0\.001$"),
    "control_period_nan": (
        {"control_period": np.nan},
        r"^control_period must be positive and finite, got nan$",
    ),
    "control_period_inf": (
        {"control_period": np.inf},
        r"^control_period must be positive and finite, got inf$",
    ),
    "torque_limit_zero": (
        {"torque_limit": 0.0},
        r"^torque_limit\[0\] must be positive \(inf = off\), got 0$",
    ),
    "torque_limit_negative_entry": (
        {"torque_limit": [10.0, -1.0, 10.0, 10.0]},
        r"^torque_limit\[1\] must be positive \(inf = off\), got -1$",
    ),
    "torque_limit_nan": (
        {"torque_limit": np.nan},
        r"^torque_limit\[0\] must be positive.*got nan$",
    ),
    "torque_rate_limit_negative": (
        {"torque_rate_limit": -5.0},
        r"^torque_rate_limit\[0\] must be positive .*got -5$",
    ),
    "torque_rate_limit_nan_entry": (
        {"torque_rate_limit": [1.0, 1.0, np.nan, 1.0]},
        r"^torque_rate_limit\[2\] must be positive \(inf = off\), got nan$",
    ),
    "regularization_above_warning": (
        {"singularity_warning": 0.05, "regularization_onset": 0.1},
        r"^regularization_onset must be in \[0, singularity_warning\], got 0\.1$",
    ),
    "regularization_negative": (
        {"regularization_onset": -0.01},
        r"^regularization_onset must be in \[0, singularity_warning\], got -0\.01$",
    ),
    "regularization_nan": ({"regularization_onset": np.nan}, r"^regularization_onset .* nan$"),
    "warning_one": (
        {"singularity_warning": 1.0},
        r"^singularity_warning must be in \[0, 1\), got 1$",
    ),
    "warning_negative": (
        {"singularity_warning": -0.5, "regularization_onset": 0.0},
        r"^singularity_warning must be in \[0, 1\), got -0\.5$",
    ),
    "posture_stiffness_negative": (
        {"posture_stiffness": -20.0},
        r"^posture_stiffness must be finite and non-negative, got -20$",
    ),
    "posture_damping_inf": (
        {"posture_damping": np.inf},
        r"^posture_damping must be finite and non-negative, got inf$",
    ),
    "safe_damping_negative": (
        {"safe_damping": -1.0},
        r"^safe_damping must be finite and non-negative, got -1$",
    ),
    "hold_cycles_negative": ({"hold_cycles": -1}, r"^hold_cycles must be non-negative, got -1$"),
    "posture_nan": (
        {"posture": [0.0, np.nan, 0.0, 0.0]},
        r"^posture\[1\] must be finite, got nan$",
    ),
    "posture_shape": (
        {"posture": [0.0, 0.0]},
        r"^posture must have shape \(4,\), got shape \(2,\)",
    ),
    "input_limit_zero": (
        {"input_limits": {"force": 0.0}},
        r"^input_limits\.force must be positive, got 0$",
    ),
    "input_limit_negative": (
        {"input_limits": {"joint_angle": -3.0}},
        r"^input_limits\.joint_angle must be positive, got -3$",
    ),
    "input_limit_nan": (
        {"input_limits": {"velocity": np.nan}},
        r"^input_limits\.velocity must be positive, got nan$",
    ),
    "input_limit_unknown": (
        {"input_limits": {"torque": 1.0}},
        r"^unknown input limit 'torque' \(known: joint_angle, ",
    ),
    "safe_mode_unknown": ({"safe_mode": "brake"}, r"^safe_mode must be one of .*, got 'brake'$"),
    "inverse_unknown": ({"inverse": "pinv"}, r"^inverse must be one of .*, got 'pinv'$"),
    "law_unknown": ({"null_space_law": "impedance"}, r"^null_space_law .*, got 'impedance'$"),
}


@pytest.mark.parametrize("case", list(OPTION_CASES))
def test_invalid_controller_options_name_field_and_value(robot, case):
    options, message = OPTION_CASES[case]
    with pytest.raises(ValueError, match=message):
        nf.Controller(robot, **options)


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"hold_cycles": 1.5}, r"^hold_cycles must be an integer, got 1\.5$"),
        ({"hold_cycles": True}, r"^hold_cycles must be an integer, got True$"),
        ({"torque_limit": True}, r"^torque_limit must be a positive number .*got True$"),
        ({"torque_limit": 1j}, r"^torque_limit must be a positive number .*got 1j$"),
        ({"torque_limit": "10"}, r"^torque_limit must be a numeric array .*got '10'$"),
        ({"torque_rate_limit": [1.0] * 4 + [None]}, r"^torque_rate_limit must be a real numeric"),
        ({"control_period": "1ms"}, r"^control_period must be a real number, got '1ms'$"),
        ({"input_limits": {"force": "1e6"}}, r"^input_limits\.force must be a real number"),
        ({"gains": {"kp": 1.0}}, r"^gains must be a ControllerGains, got dict$"),
        ({"secondary": None, "gains": 1.0}, r"^gains must be a ControllerGains, got float$"),
    ],
)
def test_controller_options_of_the_wrong_type_are_named(robot, options, message):
    with pytest.raises(TypeError, match=message):
        nf.Controller(robot, **options)


def test_controller_needs_a_robot():
    with pytest.raises(
        TypeError,
        match=r"^robot must be a nsforce\.PlanarRobot or nsforce\.SpatialRobot, got str$",
    ):
        nf.Controller("paper")


def test_numpy_scalars_and_zero_dimensional_arrays_are_numbers(robot):
    # Decision (nsforce._validation): numpy scalars and 0-d arrays count as numbers; bool does not.
    assert nf.Wall(np.float32(0.5), np.int64(10000), np.array(20.0)) == nf.Wall(0.5, 1e4, 20.0)
    assert nf.ControllerGains(kp=np.array(50.0), kn=np.array(2)) == nf.ControllerGains(
        kp=np.diag([50.0, 50.0]), kn=2.0
    )
    controller = nf.Controller(robot, control_period=np.float64(2e-3), torque_limit=np.array(7.0))
    assert controller.control_period == 2e-3
    np.testing.assert_array_equal(controller._core.options.torque_limit, np.full(N, 7.0))
    with pytest.raises(TypeError, match=r"^wall\.damping must be a real number, got True$"):
        nf.Wall(damping=True)
    with pytest.raises(TypeError, match=r"^gains\.kn must be a real number, got array\(True\)$"):
        nf.ControllerGains(kn=np.array(True))


WALL_CASES = {
    "stiffness_negative": ("stiffness", -1e4, r"must be finite and non-negative, got -10000$"),
    "damping_negative": ("damping", -20.0, r"must be finite and non-negative, got -20$"),
    "friction_negative": ("friction", -0.1, r"must be finite and non-negative, got -0\.1$"),
    "v_eps_zero": ("v_eps", 0.0, r"must be positive and finite, got 0$"),
    "v_eps_negative": ("v_eps", -1e-3, r"must be positive and finite, got -0\.001$"),
    "y_nan": ("y", np.nan, r"must be finite, got nan$"),
    "stiffness_inf": ("stiffness", np.inf, r"must be finite and non-negative, got inf$"),
    "damping_nan": ("damping", np.nan, r"must be finite and non-negative, got nan$"),
    "friction_inf": ("friction", np.inf, r"must be finite and non-negative, got inf$"),
}
OBSTACLE_CASES = {
    "stiffness_negative": ("stiffness", -2e4, r"must be finite and non-negative, got -20000$"),
    "damping_negative": ("damping", -2.5, r"must be finite and non-negative, got -2\.5$"),
    "radius_zero": ("radius", 0.0, r"must be positive and finite, got 0$"),
    "radius_negative": ("radius", -0.02, r"must be positive and finite, got -0\.02$"),
    "stiffness_nan": ("stiffness", np.nan, r"must be finite and non-negative, got nan$"),
    "damping_inf": ("damping", np.inf, r"must be finite and non-negative, got inf$"),
    "radius_inf": ("radius", np.inf, r"must be positive and finite, got inf$"),
    "center_nan": ("center", [np.nan, 0.1], r"\[0\] must be finite, got nan$"),
    "center_shape": ("center", [0.1, 0.2, 0.3], r" must have shape \(2,\), got shape \(3,\)"),
}


@pytest.mark.parametrize("case", list(WALL_CASES))
def test_invalid_wall_names_field_and_value(case):
    name, value, message = WALL_CASES[case]
    with pytest.raises(ValueError, match=rf"^wall\.{name} {message}"):
        nf.Wall(**{name: value})


@pytest.mark.parametrize("case", list(OBSTACLE_CASES))
def test_invalid_obstacle_names_field_and_value(case):
    name, value, message = OBSTACLE_CASES[case]
    with pytest.raises(ValueError, match=rf"^obstacle\.{name} ?{message}"):
        nf.Obstacle(**{name: value})


@pytest.mark.parametrize("value", ["stiff", None, 1j, [1.0], True], ids=repr)
@pytest.mark.parametrize(
    ("build", "prefix"),
    [
        (lambda v: nf.Wall(stiffness=v), "wall.stiffness"),
        (lambda v: nf.Wall(y=v), "wall.y"),
        (lambda v: nf.Obstacle(damping=v), "obstacle.damping"),
        (lambda v: nf.Obstacle(radius=v), "obstacle.radius"),
    ],
    ids=["wall.stiffness", "wall.y", "obstacle.damping", "obstacle.radius"],
)
def test_environment_parameters_of_the_wrong_type_are_named(build, prefix, value):
    with pytest.raises(TypeError, match=rf"^{re.escape(prefix)} must be a real number, got "):
        build(value)


@pytest.mark.parametrize(
    ("dt", "message"),
    [
        (0.0, r"^dt must be positive and finite, got 0$"),
        (-1e-4, r"^dt must be positive and finite, got -1e-04$"),
        (np.nan, r"^dt must be positive and finite, got nan$"),
        (np.inf, r"^dt must be positive and finite, got inf$"),
    ],
)
def test_invalid_plant_step_size_is_named(robot, dt, message):
    with pytest.raises(ValueError, match=message):
        nf.Plant(robot, _environment(), dt)


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda r: nf.Plant(r, None, 1e-4), r"^environment must be a nsforce\.Environment"),
        (lambda r: nf.Plant("arm", _environment(), 1e-4), r"^robot must be a nsforce\.Planar"),
        (lambda r: nf.Environment(wall=0.65), r"^wall must be a nsforce\.Wall or None, got float"),
        (lambda r: nf.Environment(obstacles=[nf.Obstacle(), (0, 0)]), r"^obstacles\[1\] must be"),
    ],
    ids=["plant_environment", "plant_robot", "wall", "obstacle"],
)
def test_environment_and_plant_need_their_types(robot, call, message):
    with pytest.raises(TypeError, match=message):
        call(robot)


# The C++ validators themselves (what C++ users see, and the Python layer's backstop), reached
# through nsforce._core past the Python checks: each message names the field and the value.
def _core_robot(**changes):
    values = {
        "lengths": [0.5, 0.4, 0.3, 0.2],
        "masses": [2.0, 1.5, 1.0, 0.5],
        "com_distances": [0.25, 0.2, 0.15, 0.1],
        "inertias": [0.04, 0.02, 0.01, 0.005],
        "gravity": [0.0, -9.81],
    }
    for name, (index, value) in changes.items():
        values[name][index] = value
    return _core.PlanarRobot(*(np.array(v) for v in values.values()))


def _core_controller(gains=None, **options):
    core_options = _core.ControllerOptions(4)
    for name, value in options.items():
        if name.startswith("input_limits."):
            limits = core_options.input_limits
            setattr(limits, name.split(".")[1], value)
            core_options.input_limits = limits
        else:
            setattr(core_options, name, value)
    gains = _core.ControllerGains() if gains is None else gains
    return _core.Controller(_core_robot(), gains, _core.SecondaryTask(), core_options)


def _core_struct(struct, **changes):
    """A default-constructed ``_core`` struct with some fields changed (not yet validated)."""
    core = struct()
    for name, value in changes.items():
        setattr(core, name, np.asarray(value, dtype=float) if isinstance(value, list) else value)
    return core


def _core_gains(**changes):
    return _core_struct(_core.ControllerGains, **changes)


def _validate(struct, name=None, **changes):
    """Build a ``_core`` struct with ``changes`` and run its validate (default or given name)."""
    core = _core_struct(struct, **changes)
    return lambda: core.validate() if name is None else core.validate(name)


CORE_CASES = {
    "robot_length": (lambda: _core_robot(lengths=(1, -0.5)), r"^lengths\[1\] .*, got -0\.5$"),
    "robot_mass": (lambda: _core_robot(masses=(0, 0.0)), r"^masses\[0\] .*, got 0$"),
    "robot_inertia": (lambda: _core_robot(inertias=(3, -1e-3)), r"^inertias\[3\] .*, got -0\.001$"),
    "robot_com": (lambda: _core_robot(com_distances=(2, np.inf)), r"^com_distances\[2\] .*inf$"),
    "robot_gravity": (lambda: _core_robot(gravity=(1, np.nan)), r"^gravity\[1\] .*, got nan$"),
    "secondary": (
        _validate(_core.SecondaryTask, w_man=-3.0),
        r"^secondary\.w_man must be finite and non-negative, got -3$",
    ),
    "secondary_force": (
        _validate(_core.SecondaryTask, force=[0.0, np.inf]),
        r"^secondary\.force\[1\] must be finite, got inf$",
    ),
    "wall": (
        _validate(_core.Wall, damping=-20.0),
        r"^wall\.damping must be finite and non-negative, got -20$",
    ),
    "wall_named": (
        _validate(_core.Wall, "left_wall", v_eps=0.0),
        r"^left_wall\.v_eps must be positive and finite, got 0$",
    ),
    "obstacle": (
        _validate(_core.Obstacle, stiffness=-2e4),
        r"^obstacle\.stiffness must be finite and non-negative, got -20000$",
    ),
    "environment_bar_1": (
        lambda: _core.Environment(
            False, _core.Wall(), [_core.Obstacle(), _core_struct(_core.Obstacle, stiffness=-2e4)]
        ),
        r"^obstacles\[1\]\.stiffness must be finite and non-negative, got -20000$",
    ),
    "path": (
        _validate(_core.TaskPath, speed=-0.45),
        r"^path\.speed must be positive and finite, got -0\.45$",
    ),
    "settings": (
        _validate(_core.SimulationSettings, metrics_start=np.inf),
        r"^settings\.metrics_start must be finite, got inf$",
    ),
    "initial": (
        _validate(_core.InitialPoseSettings, max_iterations=-5),
        r"^initial\.max_iterations must be at least 1, got -5$",
    ),
    "gains": (
        _validate(_core.ControllerGains, kn=-1e300),
        r"^gains\.kn must be finite and >= 0, got -1e\+300$",
    ),
    "plant_dt": (
        lambda: _core.Plant(_core_robot(), nf.Environment()._core, -1e-4),
        r"^dt must be positive and finite, got -1e-04$",
    ),
    "control_period": (
        lambda: _core_controller(control_period=0.0),
        r"^control_period must be positive and finite, got 0$",
    ),
    "posture": (
        lambda: _core_controller(posture=np.array([0.0, 0.0, np.nan, 0.0])),
        r"^posture\[2\] must be finite, got nan$",
    ),
    "torque_limit": (
        lambda: _core_controller(torque_limit=np.array([1.0, 1.0, 1.0, -2.0])),
        r"^torque_limit\[3\] must be positive \(inf = off\), got -2$",
    ),
    "torque_rate_limit": (
        lambda: _core_controller(torque_rate_limit=np.array([0.0, 1.0, 1.0, 1.0])),
        r"^torque_rate_limit\[0\] must be positive \(inf = off\), got 0$",
    ),
    "posture_stiffness": (
        lambda: _core_controller(posture_stiffness=-1.0),
        r"^posture_stiffness must be finite and non-negative, got -1$",
    ),
    "singularity_warning": (
        lambda: _core_controller(singularity_warning=1.5),
        r"^singularity_warning must be in \[0, 1\), got 1\.5$",
    ),
    "regularization_onset": (
        lambda: _core_controller(regularization_onset=0.25),
        r"^regularization_onset must be in \[0, singularity_warning\], got 0\.25$",
    ),
    "safe_damping": (
        lambda: _core_controller(safe_damping=np.nan),
        r"^safe_damping must be finite and non-negative, got nan$",
    ),
    "hold_cycles": (lambda: _core_controller(hold_cycles=-4), r"^hold_cycles .*, got -4$"),
    "input_limit": (
        lambda: _core_controller(**{"input_limits.acceleration": -1.0}),
        r"^input_limits\.acceleration must be positive, got -1$",
    ),
}


@pytest.mark.parametrize("case", list(CORE_CASES))
def test_cpp_validators_name_field_and_value(case):
    build, message = CORE_CASES[case]
    with pytest.raises(ValueError, match=message):
        build()


@pytest.mark.parametrize(
    ("gains", "shown"),
    [
        ({"kp": [[100.0, 5.0], [0.0, 100.0]]}, r"100"),
        ({"kv": [[-7.0, 0.0], [0.0, 120.0]]}, r"-7"),
        ({"kn": -2.0}, r"-2"),
    ],
    ids=["kp_asymmetric", "kv_negative", "kn_negative"],
)
def test_cpp_controller_names_the_refused_gain_value(gains, shown):
    name = next(iter(gains))
    with pytest.raises(ValueError, match=rf"^gains\.{name} must be .*got .*{shown}"):
        _core_controller(_core_gains(**gains))


@pytest.mark.parametrize(
    ("q", "dq", "message"),
    [
        (Q, [1e308, 0.0, 0.0, 0.0], r"^decompose: the velocity terms are not finite at q=\[0\.3, "),
        ([0.0, 9e307, 9e307, 0.0], DQ, r"^decompose: the kinematics are not finite at q=\[0\.0, "),
        ([0.0, 0.0, 0.0, 0.0], DQ, r"^decompose: the Jacobian is singular at q=\[0\.0, 0\.0, "),
    ],
    ids=["huge_dq", "huge_q", "singular"],
)
def test_decompose_says_why_it_fails(robot, q, dq, message):
    # Finite but huge input overflows inside; only a truly singular J is called singular.
    with pytest.raises(ValueError, match=message):
        nf.decompose(robot, q, dq)


# simulate's arrays are the scenario's: checked when the scenario is built (test_scenarios.py);
# the initial pose's vectors are checked here.
@pytest.mark.parametrize(
    ("settings", "error", "message"),
    [
        ({"seed": 0.5}, ValueError, r"^initial\.seed must be a 1-D array, got shape \(\): 0\.5$"),
        ({"q": [[0.1, 0.2]]}, ValueError, r"^initial\.q must be a 1-D array, got shape \(1, 2\)"),
        ({"seed": "abcd"}, TypeError, r"^initial\.seed must be a 1-D numeric array, got 'abcd'$"),
        ({"q": [True] * 4}, TypeError, r"^initial\.q must be a real numeric array .*dtype bool$"),
        ({"seed": [0.1, np.nan, 0.1, 0.1]}, ValueError, r"^initial\.seed must be finite, got "),
        ({"gain": "0.02"}, TypeError, r"^initial\.gain must be a real number, got '0\.02'$"),
        ({"max_iterations": 2.0}, TypeError, r"^initial\.max_iterations must be an integer"),
    ],
)
def test_initial_pose_vectors_are_named(settings, error, message):
    with pytest.raises(error, match=message):
        nf.InitialPoseSettings(**settings)


def test_simulate_needs_a_scenario():
    with pytest.raises(
        TypeError, match=r"^scenario must be a nsforce\.Scenario or SpatialScenario, got dict$"
    ):
        nf.simulate({"robot": "paper"})
