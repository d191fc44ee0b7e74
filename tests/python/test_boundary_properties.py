"""Properties of the Python boundary, checked with Hypothesis (promise 8; README "Real-time use").

For random arms (the ranges of ``conftest.draw_params``), states, references, gains and options,
with non-finite, huge (1e300) and limit-straddling values injected anywhere:

- ``Controller.step`` never raises for well-shaped input and never returns a non-finite torque;
  ``INVALID_INPUT`` is set exactly when some input is non-finite or beyond ``input_limits`` (and
  then no other bit but ``SATURATED``); the safe torque is the one the README documents for each
  ``safe_mode`` (a reference model of its history below); the torque and torque-rate limits are
  the documented clamp of the unlimited controller's torque, ``SATURATED`` exactly when it bites;
  ``NEAR_SINGULAR`` agrees with an independent numpy conditioning of ``J H^-1 J^T``.
- the memory layout of an argument never changes the command;
- ``ControllerGains`` accepts exactly what the C++ controller accepts, and names every refusal;
- ``PlanarRobot`` accepts exactly the physically valid parameters, naming the bad one;
- ``Plant.step`` returns a finite state or raises ``FloatingPointError``, and refuses non-finite
  input by name; the robot's methods accept any finite input.

Examples are derandomised with a fixed count (the ``ci`` profile of conftest.py).
"""

from __future__ import annotations

import math
import re
from decimal import Decimal

import nsforce as nf
import numpy as np
from hypothesis import event, given, note, settings
from hypothesis import strategies as st

NS = st.sampled_from([3, 4, 5, 6, 7])
LIMITS = {
    "joint_angle": 1e3,
    "joint_velocity": 1e3,
    "position": 1e3,
    "velocity": 1e3,
    "acceleration": 1e6,
    "force": 1e6,
}
ARGUMENT_LIMIT = {  # step argument -> InputLimits field
    "q": "joint_angle",
    "dq": "joint_velocity",
    "position": "position",
    "velocity": "velocity",
    "acceleration": "acceleration",
    "force": "force",
    "measured_force": "force",
}
OK_BITS = nf.Status.NEAR_SINGULAR | nf.Status.SATURATED | nf.Status.FACTORIZATION_FAILED


def _edges(limit):
    return [limit, -limit, np.nextafter(limit, np.inf), -np.nextafter(limit, np.inf)]


# Anything a float can be: non-finite, huge, tiny, the limits and just past them.
WILD = st.one_of(
    st.sampled_from(
        [np.nan, np.inf, -np.inf, 1e300, -1e300, 5e-324, -0.0, *_edges(1e3), *_edges(1e6)]
    ),
    st.floats(allow_nan=True, allow_infinity=True),
)


def _vector(size, low, high):
    return st.lists(st.floats(low, high), min_size=size, max_size=size).map(np.array)


def _spd(draw, scale_high, floor_low):
    """A symmetric 2x2 gain: a diagonal (zeros allowed when ``floor_low`` is 0), or
    ``s A A^T + f I`` with ``f >= 1e-3 s`` (robustly definite: clear of the C++ tolerances)."""
    if draw(st.booleans()):
        return np.diag(draw(_vector(2, floor_low, scale_high)))
    a = draw(_vector(4, -1.0, 1.0)).reshape(2, 2)
    scale = draw(st.floats(0.0, scale_high))
    floor = draw(st.floats(max(floor_low, 1e-3 * scale), max(floor_low, 1e-3 * scale, scale)))
    return scale * (a @ a.T) + floor * np.eye(2)


@st.composite
def gains(draw):
    """Valid gains: moderate ones, or (``wide``) diagonals from 1e-3 up to 1e300."""
    if draw(st.booleans()):
        kp, kv, kf = (_spd(draw, high, low) for high, low in ((5e3, 0.0), (300.0, 0.5), (5.0, 0.0)))
        return nf.ControllerGains(kp, kv, kf, draw(st.floats(0.0, 50.0))), False
    wide = st.floats(1e-3, 1e300)
    kp, kv, kf = (np.diag([draw(wide), draw(wide)]) for _ in range(3))
    return nf.ControllerGains(kp, kv, kf, draw(wide)), True


@st.composite
def options(draw, n):
    onset = draw(st.sampled_from([0.0, 3e-2]) | st.floats(0.0, 5e-2))
    values = {
        "inverse": draw(st.sampled_from(nf.control.INVERSES)),
        "null_space_law": draw(st.sampled_from(nf.control.NULL_SPACE_LAWS)),
        "control_period": draw(st.floats(1e-4, 1e-2)),
        "regularization_onset": onset,
        "singularity_warning": draw(st.floats(onset, 0.5)),
        "safe_mode": draw(st.sampled_from(nf.control.SAFE_MODES)),
        "safe_damping": draw(st.floats(0.0, 10.0)),
        "hold_cycles": draw(st.integers(0, 3)),
        "posture": draw(_vector(n, -np.pi, np.pi)),
    }
    if draw(st.booleans()):  # custom limits, some tight enough to refuse physical values
        values["input_limits"] = draw(
            st.dictionaries(st.sampled_from(list(LIMITS)), st.floats(0.1, 1e7), max_size=3)
        )
    return values


# A multiple of the argument's own limit: on it, just inside, just past, or well past it.
LIMIT_FACTORS = st.sampled_from([1.0, np.nextafter(1.0, 0.0), np.nextafter(1.0, 2.0), 2.0, 0.5])


@st.composite
def step_inputs(draw, robot, limits=LIMITS):
    """One step's arguments: physical values, then up to three entries replaced by WILD values or
    by values at (a multiple of) the entry's input limit."""
    n = robot.dof
    q = draw(_vector(n, -np.pi, np.pi))
    values = {
        "q": q,
        "dq": draw(_vector(n, -5.0, 5.0)),
        "position": robot.tcp_position(q) + draw(_vector(2, -0.1, 0.1)),
        "velocity": draw(_vector(2, -1.0, 1.0)),
        "acceleration": draw(_vector(2, -10.0, 10.0)),
        "force": draw(_vector(2, -50.0, 50.0)),
        "measured_force": draw(_vector(2, -50.0, 50.0)),
    }
    count = draw(st.integers(0, 3))
    for _ in range(count):
        name = draw(st.sampled_from(list(values)))
        if draw(st.booleans()):
            value = draw(WILD)
        else:
            value = draw(st.sampled_from([-1.0, 1.0])) * draw(LIMIT_FACTORS)
            value *= limits[ARGUMENT_LIMIT[name]]
        values[name][draw(st.integers(0, len(values[name]) - 1))] = value
    return values, count > 0


def _outcome(call):
    """``(result, None)`` or ``(None, the ValueError / FloatingPointError it raised)``."""
    try:
        return call(), None
    except (ValueError, FloatingPointError) as error:
        return None, error


def _invalid(values, limits):
    # |v| <= limit is False for NaN: the C++ rule, written out.
    return any(
        not np.all(np.abs(values[name]) <= limits[field]) for name, field in ARGUMENT_LIMIT.items()
    )


def _step(controller, values):
    reference = nf.TaskReference(
        values["position"], values["velocity"], values["acceleration"], values["force"]
    )
    return controller.step(values["q"], values["dq"], reference, values["measured_force"])


def _conditioning(robot, q):
    """sigma_min / sigma_max of J H^-1 J^T, in numpy."""
    jac = robot.jacobian(q)
    sigma = np.linalg.svd(jac @ np.linalg.solve(robot.mass_matrix(q), jac.T), compute_uv=False)
    return sigma[-1] / sigma[0]


class SafeTorqueModel:
    """The README's safe-torque rules, with the history they need."""

    def __init__(self, n, mode, damping, hold_cycles):
        self.mode, self.damping, self.hold_cycles = mode, damping, hold_cycles
        self.velocity = None  # last valid dq
        self.torque = None  # last torque of a successful control law
        self.cycles = 0  # consecutive safe-torque cycles
        self.n = n

    def valid_input(self, dq):
        self.velocity = np.array(dq)

    def success(self, torque):
        self.torque = np.array(torque)
        self.cycles = 0

    def safe_torque(self):
        self.cycles += 1
        damping = np.zeros(self.n) if self.velocity is None else -self.damping * self.velocity
        if self.mode == "zero":
            return np.zeros(self.n)
        if self.mode == "hold" and self.torque is not None and self.cycles <= self.hold_cycles:
            return self.torque
        return damping


def _clamp(torque, previous, limit, rate, period):
    """The output limits (README): ``|tau - tau_prev| <= rate period``, then ``|tau| <= limit``."""
    step = rate * period
    rate_limited = np.minimum(np.maximum(torque, previous - step), previous + step)
    return np.minimum(np.maximum(rate_limited, -limit), limit)


@given(data=st.data(), n=NS)
def test_step_never_raises_and_its_status_tells_the_truth(data, n, robot_params_strategy):
    robot = data.draw(robot_params_strategy(n)).robot()
    gain_set, wide_gains = data.draw(gains())
    secondary = nf.SecondaryTask(
        data.draw(st.floats(0.0, 2.0)),
        data.draw(st.floats(0.0, 2000.0)),
        data.draw(st.floats(0.0, 1e-2)),
        data.draw(_vector(2, -50.0, 50.0)),
    )
    config = data.draw(options(n))
    limits = {**LIMITS, **config.get("input_limits", {})}
    torque_limit = data.draw(st.none() | _vector(n, 0.1, 100.0))
    rate_limit = data.draw(st.none() | _vector(n, 1.0, 1e5))
    free = nf.Controller(robot, gain_set, secondary, **config)
    limited = nf.Controller(
        robot,
        gain_set,
        secondary,
        **config,
        torque_limit=torque_limit,
        torque_rate_limit=rate_limit,
    )
    limit = np.full(n, np.inf) if torque_limit is None else torque_limit
    rate = np.full(n, np.inf) if rate_limit is None else rate_limit
    model = SafeTorqueModel(n, config["safe_mode"], config["safe_damping"], config["hold_cycles"])
    previous = np.zeros(n)
    for _ in range(data.draw(st.integers(1, 4))):
        values, injected = data.draw(step_inputs(robot, limits))
        note(f"inputs {values}")
        invalid = _invalid(values, limits)
        command = _step(free, values)
        status = command.status
        torque = np.array(command.torque)
        assert np.all(np.isfinite(torque)), (status, torque)
        for flag in nf.Status:
            if flag and status & flag:
                event(f"{flag.name} ({config['safe_mode']})")
        assert not status & nf.Status.SATURATED  # no limits: nothing to saturate
        assert bool(status & nf.Status.INVALID_INPUT) == invalid
        if invalid:
            assert status == nf.Status.INVALID_INPUT
        else:
            model.valid_input(values["dq"])
        if invalid or status & nf.Status.FACTORIZATION_FAILED:
            np.testing.assert_array_equal(torque, model.safe_torque())
        else:
            model.success(torque)
            ratio = _conditioning(robot, values["q"])
            near = bool(status & nf.Status.NEAR_SINGULAR)
            assert near == (command.task_conditioning < config["singularity_warning"])
            # (numpy's SVD resolves ratios down to ~1e-15 only: no lower check below that)
            if ratio < 0.5 * config["singularity_warning"] and config["singularity_warning"] > 1e-8:
                assert near, ratio
            if ratio > 2.0 * config["singularity_warning"]:
                assert not near, ratio
        if not (invalid or injected or wide_gains) and config["regularization_onset"] >= 1e-4:
            # Physical input, moderate gains: the regularised law always exists.
            assert not status & nf.Status.FACTORIZATION_FAILED
        # The limited twin: the same command, clamped.
        clamped = _step(limited, values)
        expected = _clamp(torque, previous, limit, rate, config["control_period"])
        np.testing.assert_array_equal(clamped.torque, expected)
        assert np.all(np.abs(clamped.torque) <= limit)
        saturated = bool(np.any(expected != torque))
        if saturated:
            event("SATURATED (limited twin)")
        assert clamped.status == (status | nf.Status.SATURATED if saturated else status)
        previous = expected


LAYOUTS = {
    "contiguous": lambda v: v,
    "strided": lambda v: np.repeat(v, 3)[1::3],
    "reversed": lambda v: np.ascontiguousarray(v[::-1])[::-1],
    "fortran_row": lambda v: np.asfortranarray(np.tile(v, (2, 1)))[1],
    "big_endian": lambda v: v.astype(">f8"),
    "list": lambda v: v.tolist(),
}


@given(data=st.data(), n=NS)
def test_layout_never_changes_the_command(data, n, robot_params_strategy):
    robot = data.draw(robot_params_strategy(n)).robot()
    values, _ = data.draw(step_inputs(robot))
    laid_out = {
        name: LAYOUTS[data.draw(st.sampled_from(list(LAYOUTS)), label=name)](value)
        for name, value in values.items()
    }
    expected = _step(nf.Controller(robot), values)
    actual = _step(nf.Controller(robot), laid_out)
    assert actual.status == expected.status
    for name in ("torque", "task_acceleration", "null_space_velocity", "null_space_error"):
        np.testing.assert_array_equal(getattr(actual, name), getattr(expected, name), name)


GAIN_ENTRY = st.one_of(
    st.floats(-1e3, 1e3),
    st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 1e-13, -1e-13]),
    WILD,
)


@st.composite
def matrices(draw):
    entries = [draw(GAIN_ENTRY) for _ in range(3)]
    symmetric = draw(st.booleans())
    off = entries[1] if symmetric else draw(GAIN_ENTRY)
    return np.array([[entries[0], entries[1]], [off, entries[2]]])


_CORE_CONTROLLER = nf.Controller(nf.PlanarRobot.paper())._core


@given(name=st.sampled_from(["kp", "kv", "kf"]), matrix=matrices())
def test_gains_accepted_exactly_when_the_controller_accepts_them(name, matrix):
    core = nf._core.ControllerGains()
    setattr(core, name, matrix)
    # The real-time check (set_gains, no message) and the construction check (validate) agree.
    _CORE_CONTROLLER.set_gains(nf._core.ControllerGains())
    accepted_in_real_time = _CORE_CONTROLLER.set_gains(core) == nf.Status.OK
    _, problem = _outcome(core.validate)
    assert accepted_in_real_time == (problem is None), problem
    finite = bool(np.all(np.isfinite(matrix)))
    gains, error = _outcome(lambda: nf.ControllerGains(**{name: matrix}))
    if error is None:
        assert problem is None
        np.testing.assert_array_equal(getattr(gains, name), matrix)
    else:
        message = str(error)
        assert problem is not None, message
        assert message == str(problem)
        assert message.startswith(f"gains.{name} must be ")
        shown = "[[{}, {}], [{}, {}]]".format(*map(_cpp_number, matrix.ravel()))
        assert f", got {shown}" in message, message
    # Independent of either implementation, away from the boundary: the tolerance 1e-12 (1 + |m|)
    # is absolute below |m| ~ 1, and the unscaled determinant of C++ under/overflows far out.
    scale = np.abs(matrix).max() if finite else np.nan
    if finite and matrix[0, 1] == matrix[1, 0] and 1e-3 < scale < 1e100:
        smallest = np.linalg.eigvalsh(matrix).min()
        if smallest > 1e-6 * scale:
            assert problem is None
        if smallest < -1e-6 * scale:
            assert problem is not None


def _cpp_number(value):
    """``value`` as C++ ``std::to_chars`` prints it: the shortest round-trip digits, in fixed or
    scientific notation (two exponent digits at least), whichever is shorter (fixed on a tie);
    an integer in fixed notation with its exact digits.
    """
    value = float(value)
    if not np.isfinite(value):
        return str(value)
    sign = "-" if math.copysign(1.0, value) < 0 else ""
    if value == 0.0:
        return sign + "0"
    decimal = Decimal(repr(abs(value))).normalize().as_tuple()  # repr: the shortest digits
    digits = "".join(map(str, decimal.digits))
    power = len(digits) - 1 + decimal.exponent  # decimal exponent of the leading digit
    scientific = digits[0] + ("." + digits[1:] if len(digits) > 1 else "")
    scientific += f"e{'-' if power < 0 else '+'}{abs(power):02d}"
    if power >= len(digits) - 1:
        # An integer in fixed notation: to_chars prints its exact digits (beyond 2**53 they are
        # not the shortest digits padded with zeros); the length, hence the choice, is the same.
        fixed = str(int(abs(value)))
    elif power >= 0:
        fixed = digits[: power + 1] + "." + digits[power + 1 :]
    else:
        fixed = "0." + "0" * (-power - 1) + digits
    return sign + (fixed if len(fixed) <= len(scientific) else scientific)


POSITIVE = ("lengths", "masses", "inertias")
ROBOT_FIELDS = ("lengths", "masses", "com_distances", "inertias", "gravity")


@given(data=st.data(), n=NS)
def test_robot_accepts_exactly_valid_parameters(data, n, robot_params_strategy):
    params = data.draw(robot_params_strategy(n))
    values = {name: np.array(getattr(params, name)) for name in ROBOT_FIELDS}
    for name, index, value in data.draw(
        st.lists(st.tuples(st.sampled_from(ROBOT_FIELDS), st.integers(0, 6), WILD), max_size=3)
    ):
        values[name][index % len(values[name])] = value

    def bad(name, value):
        return not np.isfinite(value) or (name in POSITIVE and not value > 0.0)

    invalid = {
        (name, i) for name in ROBOT_FIELDS for i, v in enumerate(values[name]) if bad(name, v)
    }
    robot, error = _outcome(lambda: nf.PlanarRobot(**values))
    if error is None:
        assert not invalid
        for name in ROBOT_FIELDS:
            np.testing.assert_array_equal(getattr(robot, name), values[name])
        return
    message = str(error)
    assert isinstance(error, ValueError), message
    assert invalid, message
    # C++: "<field>[i] must be positive and finite, got <value>" (finite values: the argument
    # conversion refuses the non-finite ones first, as "<field> must be finite, got [...]").
    match = re.match(r"^(\w+)(?:\[(\d)\])? must be ", message)
    assert match, message
    name = match.group(1)
    if match.group(2) is None:
        assert not np.all(np.isfinite(values[name])), message
    else:
        index = int(match.group(2))
        assert (name, index) in invalid, message
        assert message.endswith(f", got {_cpp_number(values[name][index])}"), message


@given(data=st.data(), n=NS)
def test_plant_step_is_finite_or_raises(data, n, robot_params_strategy):
    robot = data.draw(robot_params_strategy(n)).robot()
    plant = nf.Plant(robot, nf.Environment(nf.Wall(y=0.2), (nf.Obstacle((0.1, 0.1), 0.05),)), 1e-4)
    arrays = {
        "q": data.draw(_vector(n, -np.pi, np.pi)),
        "dq": data.draw(_vector(n, -5.0, 5.0)),
        "tau": data.draw(_vector(n, -50.0, 50.0)),
    }
    for name, index, value in data.draw(
        st.lists(st.tuples(st.sampled_from(list(arrays)), st.integers(0, 6), WILD), max_size=2)
    ):
        arrays[name][index % n] = value
    non_finite = [name for name, value in arrays.items() if not np.all(np.isfinite(value))]
    state, error = _outcome(lambda: plant.step(arrays["q"], arrays["dq"], arrays["tau"]))
    if non_finite:
        assert isinstance(error, ValueError), (arrays, error)
        assert re.match(rf"^({'|'.join(non_finite)}) must be finite, got ", str(error)), str(error)
    elif error is not None:
        event("plant step diverged")
        assert isinstance(error, FloatingPointError), str(error)
    else:
        assert np.all(np.isfinite(state[0]))
        assert np.all(np.isfinite(state[1]))


HUGE = st.one_of(st.floats(-1e3, 1e3), st.floats(allow_nan=False, allow_infinity=False))


@given(data=st.data(), n=NS)
def test_robot_methods_accept_any_finite_state(data, n, robot_params_strategy):
    robot = data.draw(robot_params_strategy(n)).robot()
    q, dq, tau = (np.array(data.draw(st.lists(HUGE, min_size=n, max_size=n))) for _ in range(3))
    assert robot.jacobian(q).shape == (2, n)
    assert robot.mass_matrix(q).shape == (n, n)
    assert robot.coriolis_matrix(q, dq).shape == (n, n)
    assert robot.forward_dynamics(q, dq, tau).shape == (n,)
    assert robot.jacobian_derivatives(q).shape == (n, 2, n)
    assert isinstance(robot.kinetic_energy(q, dq), float)
    decomposition, error = _outcome(lambda: nf.decompose(robot, q, dq))
    if error is None:
        assert decomposition.nbar.shape == (n, n)
    elif str(error).startswith("decompose: the kinematics are not finite at q="):
        event("decompose refused: kinematics overflow")
        with np.errstate(over="ignore"):
            assert np.isinf(np.cumsum(q)).any(), str(error)
    elif str(error).startswith("decompose: the Jacobian is singular at q="):
        event("decompose refused: singular")
        assert _conditioning(robot, q) < 1e-10, str(error)
    else:
        event("decompose refused: overflow")
        assert str(error).startswith("decompose: the velocity terms are not finite at q="), error
        assert np.abs(dq).max() > 1e100, str(error)
    # The controller's own per-state calls: finite results for any finite state.
    controller = nf.Controller(robot)
    phid = controller.desired_null_space_velocity(q)
    assert phid.shape == (n,)
    assert controller.desired_null_space_acceleration(q, dq).shape == (n,)


def test_the_ci_profile_is_derandomised():
    ci = settings.get_profile("ci")
    assert ci.derandomize
    assert ci.database is None
    assert ci.deadline is None
    assert ci.max_examples == 100
