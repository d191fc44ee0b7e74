"""Run the benchmarks: nsforce's always, the peers' when installed; the report's figures."""

from __future__ import annotations

import datetime
import os
import platform
import timeit
from typing import Any, TextIO

import numpy as np

from nsforce.bench.cpp_results import CppResults
from nsforce.bench.inputs import (
    OSC_DAMPING,
    STATE_COUNT,
    State,
    namespace,
    panda_states,
    paper_states,
)
from nsforce.bench.peers import (
    AgreementCheck,
    import_peer,
    mujoco_benchmarks,
    pinocchio_benchmarks,
)
from nsforce.bench.report import (
    BINDING_COST_TARGET_NS,
    CONTROLLER_STEP_TARGET_NS,
    REAL_TIME_FACTOR_TARGET,
    SIMULATE_TARGET_MS,
    BenchReport,
    Comparison,
)
from nsforce.bench.timing import (
    Benchmark,
    BenchSettings,
    allowed_cpus,
    cpu_model,
    load_average,
    make_benchmark,
)
from nsforce.control import Controller, ControllerGains, SecondaryTask
from nsforce.decomposition import decompose
from nsforce.environment import Environment
from nsforce.plant import Plant
from nsforce.robot import PlanarRobot
from nsforce.scenarios import Scenario, paper_scenario
from nsforce.simulation import simulate
from nsforce.spatial_robot import SpatialRobot
from nsforce.status import Status

NSFORCE_BENCHMARKS: tuple[str, ...] = (
    "controller/step/nsforce",
    "controller/noop_step/nsforce",
    "controller/basic_osc_step/nsforce",
    "controller/panda_pose_step/nsforce",
    "controller/panda_pose_noop_step/nsforce",
    "controller/cpp_step/nsforce",
    "controller/panda_pose_cpp_step/nsforce",
    "dynamics/mass_matrix/nsforce",
    "dynamics/coriolis_matrix/nsforce",
    "dynamics/forward_dynamics/nsforce",
    "decomposition/decompose/nsforce",
    "plant/step_contacts/nsforce",
    "plant/step/nsforce",
    "simulation/paper_scenario/nsforce",
)
"""Ids (``group/quantity/side``) of the nsforce benchmarks, always run."""
# (nsforce id, peer id, like for like, note): ratio = peer median / nsforce median.
_COMPARISONS: tuple[tuple[str, str, bool, str], ...] = (
    ("dynamics/mass_matrix/nsforce", "dynamics/mass_matrix/pinocchio", True, ""),
    ("dynamics/coriolis_matrix/nsforce", "dynamics/coriolis_matrix/pinocchio", True, ""),
    ("dynamics/forward_dynamics/nsforce", "dynamics/forward_dynamics/pinocchio", True, ""),
    ("controller/basic_osc_step/nsforce", "controller/basic_osc_step/pinocchio", True, ""),
    (
        "controller/step/nsforce",
        "controller/basic_osc_step/pinocchio",
        False,
        "different laws: the peer's OSC has no secondary task, phid or phidd",
    ),
    (
        "plant/step/nsforce",
        "plant/step/mujoco",
        True,
        "state in and out of each call on both sides",
    ),
    (
        "plant/step/nsforce",
        "plant/mj_step/mujoco",
        False,
        "MuJoCo's state stays in MjData: no arrays in or out",
    ),
)


class _TimedInCpp:
    """A ``timeit.Timer`` look-alike for :class:`Benchmark`: the C++ step alone.

    ``timeit(number)`` runs the controller's C++ step ``number`` times inside the extension on one
    state and returns the seconds (``Controller._core.timed_steps``): the step without the
    binding's call.
    """

    def __init__(self, controller: Controller, state: State) -> None:
        self._timed = controller._core.timed_steps
        self._arguments = (state.q, state.dq, state.reference._core, state.measured_force)

    def timeit(self, number: int) -> float:
        """Seconds for ``number`` C++ steps."""
        return float(self._timed(*self._arguments, number))


def _timed_in_cpp(
    benchmark_id: str, label: str, description: str, controller: Controller, states: list[State]
) -> Benchmark:
    group, quantity, side = benchmark_id.split("/")
    timers: list[Any] = [_TimedInCpp(controller, s) for s in states]
    return Benchmark(group, quantity, side, label, description, timers)


def nsforce_benchmarks(
    robot: PlanarRobot, scenario: Scenario, states: list[State], contacts: list[State]
) -> tuple[list[Benchmark], Controller, Plant]:
    controller = Controller(PlanarRobot.paper(), ControllerGains(), SecondaryTask())
    osc = Controller(
        PlanarRobot.paper(),
        ControllerGains(),
        SecondaryTask(),
        null_space_law="posture",
        posture_stiffness=0.0,
        posture_damping=OSC_DAMPING,
    )
    panda = SpatialRobot.panda()
    panda_controller = Controller(
        panda, secondary=SecondaryTask(force=np.r_[0.0, 0.0, -10.0, 0.0, 0.0, 0.0], dim=6)
    )
    panda_states_ = panda_states(panda, len(states))
    for s in panda_states_:
        status = panda_controller.step(s.q, s.dq, s.reference, s.measured_force).status
        if status != Status.OK:
            raise RuntimeError(f"the Panda's Controller.step reports {status!r} at a bench state")
    free_plant = Plant(robot, Environment(), scenario.plant_dt)
    contact_plant = scenario.plant()
    for name, law in (("Controller.step", controller), ("the basic OSC law", osc)):
        for s in states:
            status = law.step(s.q, s.dq, s.reference, s.measured_force).status
            if status != Status.OK:
                raise RuntimeError(f"{name} reports {status!r} at a benchmark state")

    def each(states: list[State], **extra: Any) -> list[dict[str, Any]]:
        return [namespace(s, force=s.measured_force, **extra) for s in states]

    benchmarks = [
        make_benchmark(
            "controller/step/nsforce",
            "Controller.step (paper defaults)",
            "controller.step(q, dq, reference, measured_force): PlanarRobot.paper(), "
            "ControllerGains(), SecondaryTask(); velocity law with the secondary task",
            "controller.step(q, dq, reference, force)",
            each(states, controller=controller),
        ),
        make_benchmark(
            "controller/noop_step/nsforce",
            "_core.noop_step (do-nothing)",
            "controller._core.noop_step(q, dq, reference._core, measured_force): the binding's "
            "call with step's signature and return type, no work",
            "controller._core.noop_step(q, dq, reference._core, force)",
            each(states, controller=controller),
        ),
        make_benchmark(
            "controller/basic_osc_step/nsforce",
            "Controller.step (basic OSC law)",
            "Controller.step, null_space_law='posture', posture_stiffness 0, posture_damping "
            f"{OSC_DAMPING:g}: tau = J^T (M (xdd_c - Jdot dq) + F_E) + C dq + g + Nbar^T (-d dq)",
            "osc.step(q, dq, reference, force)",
            each(states, osc=osc),
        ),
        make_benchmark(
            "controller/panda_pose_step/nsforce",
            "Controller.step (Panda, pose task)",
            "controller.step(q, dq, reference, measured_force): SpatialRobot.panda(), the pose "
            "task (m = 6) with its default gains, SecondaryTask(force=(0, 0, -10, 0, 0, 0), "
            "dim=6); velocity law with the secondary task",
            "controller.step(q, dq, reference, force)",
            each(panda_states_, controller=panda_controller),
        ),
        make_benchmark(
            "controller/panda_pose_noop_step/nsforce",
            "_core.noop_step (Panda, pose task)",
            "panda_controller._core.noop_step(q, dq, reference._core, measured_force): the "
            "binding's call with step's signature and return type, no work",
            "controller._core.noop_step(q, dq, reference._core, force)",
            each(panda_states_, controller=panda_controller),
        ),
        _timed_in_cpp(
            "controller/cpp_step/nsforce",
            "C++ step in the extension",
            "controller._core.timed_steps(q, dq, reference._core, measured_force, k) / k: the "
            "paper controller's C++ step timed inside the extension (input converted once), the "
            "same states as Controller.step",
            controller,
            states,
        ),
        _timed_in_cpp(
            "controller/panda_pose_cpp_step/nsforce",
            "C++ step in the extension (Panda)",
            "panda_controller._core.timed_steps(...) / k: the Panda pose controller's C++ step "
            "timed inside the extension, the same states as its Controller.step",
            panda_controller,
            panda_states_,
        ),
        make_benchmark(
            "dynamics/mass_matrix/nsforce",
            "PlanarRobot.mass_matrix",
            "robot.mass_matrix(q) (4 x 4)",
            "robot.mass_matrix(q)",
            each(states, robot=robot),
        ),
        make_benchmark(
            "dynamics/coriolis_matrix/nsforce",
            "PlanarRobot.coriolis_matrix",
            "robot.coriolis_matrix(q, dq) (Christoffel, 4 x 4)",
            "robot.coriolis_matrix(q, dq)",
            each(states, robot=robot),
        ),
        make_benchmark(
            "dynamics/forward_dynamics/nsforce",
            "PlanarRobot.forward_dynamics",
            "robot.forward_dynamics(q, dq, tau)",
            "robot.forward_dynamics(q, dq, tau)",
            each(states, robot=robot),
        ),
        make_benchmark(
            "decomposition/decompose/nsforce",
            "decompose",
            "nf.decompose(robot, q, dq) (dynamically consistent)",
            "decompose(robot, q, dq)",
            each(states, robot=robot, decompose=decompose),
        ),
        make_benchmark(
            "plant/step_contacts/nsforce",
            "Plant.step (wall + bar contact)",
            "plant.step(q, dq, tau): RK4 0.1 ms, the paper scenario's environment, at states of "
            "the paper run with wall and bar contact",
            "plant.step(q, dq, tau)",
            each(contacts, plant=contact_plant),
        ),
        make_benchmark(
            "plant/step/nsforce",
            "Plant.step (no contact)",
            "plant.step(q, dq, tau): RK4 0.1 ms, empty Environment()",
            "plant.step(q, dq, tau)",
            each(states, plant=free_plant),
        ),
        make_benchmark(
            "simulation/paper_scenario/nsforce",
            "simulate(paper_scenario())",
            "nf.simulate(scenario): the paper scenario (built once, outside the timing), "
            f"{scenario.duration:.4g} s simulated, RK4 0.1 ms, controller 1 kHz",
            "simulate(scenario)",
            [{"simulate": simulate, "scenario": scenario}],
        ),
    ]
    return benchmarks, osc, free_plant


def run_benchmarks(
    settings: BenchSettings | None = None,
    *,
    cpp: CppResults | None = None,
    log: TextIO | None = None,
) -> BenchReport:
    """Run every benchmark (and the available peers') and return the report.

    Parameters
    ----------
    settings : BenchSettings, optional
        Rounds and durations; default :class:`BenchSettings` (about 20 s on a laptop core),
        :meth:`BenchSettings.quick` for a smoke run.
    cpp : CppResults, optional
        Rows of the C++ benchmark to attach to the report (:func:`load_cpp_results`).
    log : text stream, optional
        Where to print progress (one line per round).

    Returns
    -------
    BenchReport
    """
    settings = BenchSettings() if settings is None else settings
    load_start = load_average()
    date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    notes: list[str] = []
    checks: list[AgreementCheck] = []
    robot = PlanarRobot.paper()
    scenario = paper_scenario()
    states, contacts = paper_states(scenario, STATE_COUNT)
    benchmarks, osc, free_plant = nsforce_benchmarks(robot, scenario, states, contacts)
    peers: dict[str, str] = {}
    peer_details: dict[str, Any] = {}
    pin = import_peer("pinocchio", notes)
    if pin is not None:
        peers["pinocchio"] = str(getattr(pin, "__version__", "unknown"))
        benchmarks += pinocchio_benchmarks(pin, robot, states, osc, checks)
        peer_details["pinocchio"] = {
            "version": peers["pinocchio"],
            "model": "4 JointModelRZ in series, link inertia (m_i, lever (l_i/2, 0, 0), "
            "m_i l_i^2/12 I3), TCP an OP_FRAME at (l_4, 0, 0), gravity (g_x, g_y, 0)",
        }
    mujoco = import_peer("mujoco", notes)
    if mujoco is not None:
        peers["mujoco"] = str(getattr(mujoco, "__version__", "unknown"))
        mujoco_rows, xml = mujoco_benchmarks(mujoco, robot, states, free_plant, checks)
        benchmarks += mujoco_rows
        peer_details["mujoco"] = {"version": peers["mujoco"], "mjcf": xml}
    order = {"controller": 0, "dynamics": 1, "decomposition": 2, "plant": 3, "simulation": 4}
    benchmarks.sort(key=lambda b: order.get(b.group, len(order)))  # stable: nsforce first
    for check in checks:
        if not check.passed:
            notes.append(
                f"{check.peer} disagrees with nsforce on {check.quantity}: {check.worst:.3g} > "
                f"{check.tolerance:g} (its timings are shown, but it does not compute the same)"
            )

    allowed = allowed_cpus()
    cpu = allowed[0] if len(allowed) == 1 else None
    loop = timeit.Timer("pass")
    loop_overhead_ns = min(loop.repeat(5, 100_000)) / 100_000 * 1e9
    for bench in benchmarks:
        bench.calibrate(settings)
    for index in range(settings.rounds):
        if log is not None:
            print(f"round {index + 1}/{settings.rounds} ({len(benchmarks)} benchmarks)", file=log)
        for bench in benchmarks:
            bench.round(settings, cpu, 1 if cpu is not None else len(allowed))
    measurements = [bench.measurement() for bench in benchmarks]
    by_id = {m.id: m for m in measurements}
    comparisons = [
        Comparison(
            ours,
            peer,
            by_id[peer].median / by_id[ours].median,
            by_id[peer].minimum / by_id[ours].minimum,
            like,
            note,
        )
        for ours, peer, like, note in _COMPARISONS
        if ours in by_id and peer in by_id
    ]
    step, noop = by_id["controller/step/nsforce"], by_id["controller/noop_step/nsforce"]
    panda_step = by_id["controller/panda_pose_step/nsforce"]
    panda_noop = by_id["controller/panda_pose_noop_step/nsforce"]
    cpp_step = by_id["controller/cpp_step/nsforce"]
    panda_cpp = by_id["controller/panda_pose_cpp_step/nsforce"]
    sim = by_id["simulation/paper_scenario/nsforce"]
    derived = {
        "controller_step_above_noop_ns": step.median - noop.median,
        "controller_step_above_noop_min_ns": step.minimum - noop.minimum,
        "controller_step_above_noop_target_ns": CONTROLLER_STEP_TARGET_NS,
        "panda_pose_step_above_noop_ns": panda_step.median - panda_noop.median,
        "panda_pose_step_above_noop_min_ns": panda_step.minimum - panda_noop.minimum,
        "controller_step_binding_cost_ns": step.median - noop.median - cpp_step.median,
        "panda_pose_step_binding_cost_ns": panda_step.median - panda_noop.median - panda_cpp.median,
        "binding_cost_target_ns": BINDING_COST_TARGET_NS,
        "simulated_s": scenario.duration,
        "simulate_ms": sim.median / 1e6,
        "simulate_best_ms": sim.minimum / 1e6,
        "simulate_target_ms": SIMULATE_TARGET_MS,
        "real_time_factor": scenario.duration / (sim.median / 1e9),
        "real_time_factor_best": scenario.duration / (sim.minimum / 1e9),
        "real_time_factor_target": REAL_TIME_FACTOR_TARGET,
    }
    metadata = {
        "date": date,
        "nsforce_version": _nsforce_version(),
        "python_version": platform.python_version(),
        "python_implementation": platform.python_implementation(),
        "numpy_version": np.__version__,
        "peers": peers,
        "peer_details": peer_details,
        "cpu_model": cpu_model(),
        "cpu_count": os.cpu_count(),
        "cpus_allowed": ",".join(str(c) for c in allowed),
        "platform": platform.platform(),
        "load_average_start": load_start,
        "load_average_end": load_average(),
        "loop_overhead_ns": loop_overhead_ns,
        "settings": {
            "rounds": settings.rounds,
            "min_time_s": settings.min_time,
            "min_batches": settings.min_batches,
            "batch_time_s": settings.batch_time,
            "warmup_s": settings.warmup,
        },
        "states": STATE_COUNT,
        "statistics": "per-call ns = batch time / batch size (timeit, garbage collector off, "
        "the loop's own overhead included); quantiles over all batches of all rounds; "
        "others_cpu_share = CPU time other processes took during each round (of the pinned CPU "
        "when pinned to one, else a number of CPUs), median over the rounds",
    }
    return BenchReport(measurements, comparisons, checks, notes, metadata, derived, cpp)


def _nsforce_version() -> str:
    from nsforce import __version__

    return str(__version__)


__all__ = ["NSFORCE_BENCHMARKS", "run_benchmarks"]
