"""The Python benchmarks (``nsforce bench``): per-call cost of the public API, beside its peers.

What is timed, on the paper's arm (:meth:`PlanarRobot.paper`) at a few states of the paper run:

- ``Controller.step`` with the paper defaults, the do-nothing binding with its signature and
  return type (``controller._core.noop_step``: the cost of a call into the extension) and the
  difference of their medians ("``Controller.step`` above do-nothing", the cost of the work);
- ``Controller.step`` with the basic operational-space law (posture law with zero stiffness: joint
  damping projected into the null space), ``PlanarRobot.mass_matrix``, ``coriolis_matrix``,
  ``forward_dynamics``, ``decompose``, ``Plant.step`` in contact with the paper's wall and bar and
  without contact, and ``simulate(scenario)`` of the paper scenario (built once, outside the
  timing; with its real-time factor);
- the peers, when installed (``pip install 'nsforce[bench]'``), from Python on the same arm built
  from the paper's numbers: Pinocchio (``pin.crba``, ``pin.computeCoriolisMatrix``, ``pin.rnea``,
  ``pin.aba`` and an operational-space step on Pinocchio + numpy) and MuJoCo (``mj_step``, RK4 at
  0.1 ms, contacts off). Each peer is checked against nsforce before it is timed (where the two
  compute the same thing).

Timing is timeit's: the statement is compiled into a loop and run in batches with the garbage
collector off; each benchmark is warmed up, its batch size chosen so that a batch lasts at least
``batch_time``; the rounds visit every benchmark in turn (a change of machine load hits them alike).
Per-call times are batch time / batch size; the report gives their median, p10 and p90 (and the
quartiles and min in the JSON). Nothing here asserts a speed: the figures are measured, not tested.

The C++ benchmark (``bench/cpp/``, a CMake target of the source tree) writes a JSON file that
:func:`load_cpp_results` reads and validates, so that its rows join the table.

Modules: :mod:`~nsforce.bench.timing` (the harness), :mod:`~nsforce.bench.inputs` (the states
timed), :mod:`~nsforce.bench.peers` (Pinocchio and MuJoCo), :mod:`~nsforce.bench.report` (the
table and the JSON), :mod:`~nsforce.bench.cpp_results` (the C++ JSON reader),
:mod:`~nsforce.bench.runner` (:func:`run_benchmarks`). The command is ``nsforce bench``.
"""

from nsforce._tables import format_ns
from nsforce.bench.cpp_results import (
    CPP_SCHEMA_FIELDS,
    CppBenchmark,
    CppResults,
    CppResultsError,
    load_cpp_results,
)
from nsforce.bench.inputs import OSC_DAMPING, STATE_COUNT
from nsforce.bench.peers import (
    AGREEMENT_TOLERANCE,
    INSTALL_HINT,
    PAPER_COM_DISTANCES,
    PAPER_INERTIAS,
    PAPER_LENGTHS,
    PAPER_MASSES,
    PEER_BENCHMARKS,
    PEER_MODULES,
    AgreementCheck,
    mujoco_mjcf,
    pinocchio_model,
    pinocchio_osc_step,
)
from nsforce.bench.report import (
    CONTROLLER_STEP_TARGET_NS,
    REAL_TIME_FACTOR_TARGET,
    SCHEMA,
    SIMULATE_TARGET_MS,
    BenchReport,
    Comparison,
    write_json,
)
from nsforce.bench.runner import NSFORCE_BENCHMARKS, run_benchmarks
from nsforce.bench.timing import BenchSettings, Measurement, cpu_model

__all__ = [
    "AGREEMENT_TOLERANCE",
    "CONTROLLER_STEP_TARGET_NS",
    "CPP_SCHEMA_FIELDS",
    "INSTALL_HINT",
    "NSFORCE_BENCHMARKS",
    "OSC_DAMPING",
    "PAPER_COM_DISTANCES",
    "PAPER_INERTIAS",
    "PAPER_LENGTHS",
    "PAPER_MASSES",
    "PEER_BENCHMARKS",
    "PEER_MODULES",
    "REAL_TIME_FACTOR_TARGET",
    "SCHEMA",
    "SIMULATE_TARGET_MS",
    "STATE_COUNT",
    "AgreementCheck",
    "BenchReport",
    "BenchSettings",
    "Comparison",
    "CppBenchmark",
    "CppResults",
    "CppResultsError",
    "Measurement",
    "cpu_model",
    "format_ns",
    "load_cpp_results",
    "mujoco_mjcf",
    "pinocchio_model",
    "pinocchio_osc_step",
    "run_benchmarks",
    "write_json",
]
