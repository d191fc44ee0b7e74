"""The ``nsforce`` command line (parser and handlers only): run, compare, sweep, bench.

::

    nsforce run paper [--out DIR] [--no-animation]     the paper's experiment (Figs. 2-5)
    nsforce run panda [--task pose|position] [--out DIR] [--no-animation]
    nsforce run real-robot [--out DIR]                 the paper's real robot (Figs. 6-8)
                                                       the experiment on a Franka Panda
    nsforce run FILE.toml [--out DIR] [--no-animation] a scenario file
    nsforce compare [paper | panda | real-robot] [--out DIR]
                                                       the variants side by side (real-robot:
                                                       the ablation of its effects)
    nsforce sweep FILE [--out DIR | --resume DIR] [--threads N | --dask-workers N | ...]
                                                       a parameter sweep (table and plots)
    nsforce bench [--quick] [--json FILE] [--cpp-json FILE] [--rounds N] [--min-time S]
                                                       the Python benchmarks (and the C++ ones'
                                                       JSON) as a table

Exit codes: 0 success; 1 the run (``nsforce run``) diverged (its outputs are still written), or a
benchmark peer disagrees with nsforce (``nsforce bench``; the table is still printed); 2 a usage
error, an unreadable or invalid scenario or C++ benchmark file; 130 interrupted (Ctrl-C: ``nsforce
sweep`` writes the rows finished so far, and ``--resume DIR`` runs the rest).
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import math
import shlex
import signal
import sys
import threading
import warnings
from collections.abc import Iterator, Sequence
from pathlib import Path as FilePath
from typing import TYPE_CHECKING, Any, TextIO

from nsforce._cli_panda import compare_panda, run_panda, run_spatial
from nsforce._cli_real_robot import compare_real_robot, run_real_robot
from nsforce._cli_support import (
    DEFAULT_COMPARE_OUT,
    DEFAULT_PANDA_COMPARE_OUT,
    DEFAULT_PANDA_OUT,
    DEFAULT_REAL_ROBOT_COMPARE_OUT,
    DEFAULT_REAL_ROBOT_OUT,
    DEFAULT_RUN_OUT,
    DEFAULT_SWEEP_OUT,
    EXIT_DIVERGED,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_TERMINATED,
    EXIT_USAGE,
    PROG,
    CliError,
    progress,
    report_comparison,
    report_status,
    write_comparison_tables,
    write_metrics_json,
)
from nsforce._tables import metrics_table
from nsforce.scenarios.spatial import SpatialScenario
from nsforce.scenarios.variants import (
    COMPARISON_FIGURES,
    VARIANTS,
    figure_runs,
    run_variants,
)

if TYPE_CHECKING:
    from nsforce.scenarios import Scenario
    from nsforce.simulation import SimulationResult


# ---- scenario loading ----
def _load(spec: str) -> Scenario | SpatialScenario:
    """The scenario ``paper`` or a TOML file; user errors become :class:`CliError`."""
    import nsforce as nf

    if spec == "paper":
        return nf.paper_scenario()
    path = FilePath(spec)
    if not path.is_file():
        what = "is a directory" if path.is_dir() else "does not exist"
        raise CliError(f"scenario file '{spec}' {what} (give 'paper' or a TOML file)")
    try:
        return nf.load_scenario(path)
    except (TypeError, ValueError) as error:
        message = str(error)
        raise CliError(message if spec in message else f"{spec}: {message}") from error


def _simulate(scenario: Scenario) -> SimulationResult:
    import nsforce as nf

    return nf.simulate(scenario)


# ---- commands ----
def _run(args: argparse.Namespace) -> int:
    from nsforce import plotting

    if args.scenario == "panda":
        return run_panda(args)
    if args.task is not None or args.plant != "nsforce":
        raise CliError("--task and --plant apply to 'nsforce run panda' only")
    if args.scenario == "real-robot":
        return run_real_robot(args)
    scenario = _load(args.scenario)
    out = FilePath(args.out if args.out is not None else DEFAULT_RUN_OUT)
    if isinstance(scenario, SpatialScenario):
        return run_spatial(scenario, args.scenario, out, animation=not args.no_animation)
    out.mkdir(parents=True, exist_ok=True)
    result = _simulate(scenario)
    metrics = result.metrics()
    written = plotting.save_paper_figures(result, scenario, out)
    result.save(out / "log.npz")
    write_metrics_json(metrics, out / "metrics.json")
    scenario.to_toml(out / "scenario.toml")
    written += [out / "log.npz", out / "metrics.json", out / "scenario.toml"]
    if not args.no_animation:
        written.append(plotting.animate(result, scenario, out / "animation.gif"))
    print(f"nsforce run {args.scenario}: status {result.status}, {len(result.t)} samples")
    print(metrics_table(metrics))
    print(f"wrote {len(written)} files to {out}")
    return report_status(result.status, metrics, result.t)


def _compare(args: argparse.Namespace) -> int:
    from nsforce import plotting
    from nsforce.simulation import METRIC_NAMES

    if args.experiment == "panda":
        return compare_panda(args)
    if args.experiment == "real-robot":
        return compare_real_robot(args)
    out = FilePath(args.out if args.out is not None else DEFAULT_COMPARE_OUT)
    out.mkdir(parents=True, exist_ok=True)
    results = run_variants(progress=lambda items: progress(items, sys.stderr))
    rows = [{"variant": name, **result.metrics()} for name, result in results.items()]
    table, written = write_comparison_tables(rows, ("variant", *METRIC_NAMES), out)
    for file_name in COMPARISON_FIGURES:
        title, selected, styles = figure_runs(file_name, results)
        figure = plotting.plot_comparison(selected, title=title, styles=styles)
        written.append(plotting.save_figure(figure, out / file_name))
    return report_comparison(table, results, written, out)


def _sweep(args: argparse.Namespace) -> int:
    import time

    try:
        import pandas  # noqa: F401

        from nsforce import sweeps
        from nsforce.plotting import save_sweep_plots
    except ImportError as error:
        raise CliError(f"{error}; 'nsforce sweep' needs pip install 'nsforce[sweep]'") from error
    file = FilePath(args.file)
    if not file.is_file():
        what = "is a directory" if file.is_dir() else "does not exist"
        raise CliError(f"sweep file '{args.file}' {what}")
    try:
        sweep = sweeps.load_sweep(file)
    except (TypeError, ValueError) as error:
        raise CliError(str(error)) from error
    options: dict[str, Any] = {"backend": "threads", "threads": args.threads}
    threads = args.threads or sweeps.default_threads()
    where = f"{threads} thread{'s' if threads != 1 else ''}"
    if args.dask_workers is not None or args.scheduler is not None:
        options = {
            "backend": "dask",
            "dask_workers": args.dask_workers,
            "scheduler": args.scheduler,
        }
        where = (
            f"Dask scheduler {args.scheduler}"
            if args.scheduler is not None
            else f"a local Dask cluster of {args.dask_workers} workers"
        )
    resume = args.resume is not None
    out = FilePath(args.resume if resume else (args.out or DEFAULT_SWEEP_OUT))
    already = 0
    if resume:
        try:
            already = len(sweeps.read_checkpoint(out, sweep))
        except ValueError as error:
            raise CliError(f"cannot resume: {error}") from error
        print(
            f"nsforce sweep {args.file}: resuming {out}: {len(sweep) - already} of {len(sweep)} "
            f"scenarios to run ({already} already done) on {where}",
            file=sys.stderr,
        )
    else:
        left = sweeps.checkpoint.unfinished(out)
        if left is not None:
            done, total = left
            again = f"{PROG} sweep {shlex.quote(args.file)} --resume {shlex.quote(str(out))}"
            raise CliError(
                f"{out} holds an unfinished sweep ({done} of {total} scenarios done): resume it "
                f"with `{again}`, or write to another --out (or delete {out})"
            )
        print(f"nsforce sweep {args.file}: {len(sweep)} scenarios on {where}", file=sys.stderr)
    start = time.perf_counter()
    try:
        frame = sweeps.run_sweep(
            sweep,
            chunk_size=args.chunk_size,
            progress=True,
            checkpoint=out,
            resume=resume,
            **options,
        )
    except ImportError as error:
        raise CliError(f"{error}") from error
    except sweeps.SweepInterrupted as interrupted:
        saved = sweeps.save_results(interrupted.results, out)
        again = f"{PROG} sweep {shlex.quote(args.file)} --resume {shlex.quote(str(out))}"
        print(
            f"{PROG}: interrupted: {interrupted.done} of {interrupted.total} scenarios done; "
            f"results so far in {saved[0]} (resume with: {again})",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    elapsed = time.perf_counter() - start
    written = sweeps.save_results(frame, out)
    written += [out / sweeps.checkpoint.SWEEP_FILE, out / sweeps.checkpoint.CHECKPOINT_FILE]
    if not args.no_plots:
        written += save_sweep_plots(frame, sweep, out)
    counts = sweeps.status_counts(frame)
    summary = ", ".join(f"{count} {status}" for status, count in counts.items())
    if resume:
        print(
            f"ran {len(frame) - already} scenarios in {elapsed:.3g} s ({already} were already "
            f"done); {len(frame)} scenarios: {summary}"
        )
    else:
        print(f"{len(frame)} scenarios in {elapsed:.3g} s: {summary}")
    print(f"wrote {len(written)} files to {out}: {', '.join(path.name for path in written)}")
    if counts.get("ok", 0) != len(frame):
        print(
            f"{PROG}: warning: not every run is ok ({summary}); see the status and message "
            f"columns of {written[0]}",
            file=sys.stderr,
        )
    return EXIT_OK


def _bench(args: argparse.Namespace) -> int:
    from nsforce import bench

    cpp = bench.load_cpp_results(args.cpp_json) if args.cpp_json is not None else None
    if args.json is not None:
        target = FilePath(args.json)
        if target.is_dir() or not target.parent.is_dir():
            what = "is a directory" if target.is_dir() else "is in a directory that does not exist"
            raise CliError(f"--json {args.json} {what}")
    settings = bench.BenchSettings.quick() if args.quick else bench.BenchSettings()
    changes = {"rounds": args.rounds, "min_time": args.min_time}
    settings = dataclasses.replace(settings, **{k: v for k, v in changes.items() if v is not None})
    report = bench.run_benchmarks(settings, cpp=cpp, log=sys.stderr)
    print(report.table())
    if args.json is not None:
        bench.write_json(report, args.json)
        print(f"wrote {args.json}")
    if not report.agreement_passed:
        print(f"{PROG}: warning: a benchmark peer disagrees with nsforce", file=sys.stderr)
        return EXIT_DIVERGED
    return EXIT_OK


def _non_negative_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number of seconds, got {text!r}") from None
    if not math.isfinite(value) or value < 0.0:
        raise argparse.ArgumentTypeError(f"expected a number of seconds >= 0, got {text!r}")
    return value


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of the ``nsforce`` command."""
    import nsforce as nf

    parser = argparse.ArgumentParser(
        prog=PROG,
        description=(
            "Force control of a redundant arm along a wall or a table, with an unknown obstacle "
            "(Nemec and Zlajpah): run the paper's experiment, the same on a Franka Panda, or a "
            "scenario file, compare the variants, run parameter sweeps and time the library."
        ),
        epilog=(
            "exit codes: 0 success, 1 the run diverged (outputs still written), "
            "2 usage or scenario error"
        ),
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {nf.__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)

    run = commands.add_parser(
        "run",
        help="run the paper's experiment or a scenario file",
        description=(
            "Simulate one scenario and write fig2_tcp_error.png, fig3_tcp_force.png, "
            "fig4_obstacle_force.png, fig5_poses.png, log.npz, metrics.json, scenario.toml "
            "and animation.gif; print the metrics. 'panda' (or a spatial scenario file) writes "
            "tcp_error.png, tcp_force.png, obstacle_force.png, poses.png and the same others. "
            "'real-robot' (the paper's Figs. 6-8: belts, friction and its compensator, noisy "
            "filtered sensors, 500 Hz with one period of delay) writes fig6_tcp_error.png, "
            "fig7_tcp_force.png, fig8_obstacle_force.png (each over the ideal run), log.npz, "
            "metrics.json and scenario.toml."
        ),
    )
    run.add_argument(
        "scenario",
        metavar="SCENARIO",
        help="'paper', 'panda', 'real-robot' or a scenario TOML file",
    )
    run.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help=(
            f"output directory ({DEFAULT_RUN_OUT}; {DEFAULT_PANDA_OUT} for panda, "
            f"{DEFAULT_REAL_ROBOT_OUT} for real-robot)"
        ),
    )
    run.add_argument(
        "--no-animation", action="store_true", help="do not write animation.gif (faster)"
    )
    run.add_argument(
        "--task",
        choices=("pose", "position"),
        default=None,
        help="panda only: the pose task (m = 6, the default) or the position task (m = 3)",
    )
    run.add_argument(
        "--plant",
        default="nsforce",
        metavar="PLANT",
        help="panda only: the plant that runs it, nsforce (default) or mujoco (nsforce[mujoco])",
    )
    run.set_defaults(handler=_run)

    compare = commands.add_parser(
        "compare",
        help="run the variants side by side",
        description=(
            "Simulate the variants ("
            + ", ".join(variant.name for variant in VARIANTS)
            + ") and write metrics.csv, metrics.md and the figures "
            + ", ".join(COMPARISON_FIGURES)
            + "; print the table. 'compare panda' runs the Panda experiment's variants "
            + "(pole, projection, kn, null-space law, task, and MuJoCo's plant when installed); "
            + "'compare real-robot' the ablation of the real robot's effects (each alone and all, "
            + "at 0.5x, 1x and 2x their defaults: metrics.csv, metrics.md, ablation.png)."
        ),
    )
    compare.add_argument(
        "experiment",
        nargs="?",
        choices=("paper", "panda", "real-robot"),
        default="paper",
        help="the planar paper experiment (default), the Panda experiment or the real robot",
    )
    compare.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help=(
            f"output directory ({DEFAULT_COMPARE_OUT}; {DEFAULT_PANDA_COMPARE_OUT} for panda, "
            f"{DEFAULT_REAL_ROBOT_COMPARE_OUT} for real-robot)"
        ),
    )
    compare.set_defaults(handler=_compare)

    sweep = commands.add_parser(
        "sweep",
        help="run a parameter sweep file (a table and its plots)",
        description=(
            "Run every scenario of a sweep TOML file (a base scenario plus axes) on C++ threads "
            "(default: all cores) or on Dask, with a progress bar on stderr; write results.csv "
            "(and results.parquet when pyarrow is installed), sweep.toml and the plots that "
            "suit the axes: tradeoff_kn.png (a gains.kn axis), heatmap_<x>_<y>.png (two grid "
            "axes), distributions.png (random axes). Exit code 0 even when some runs diverge "
            "(their rows say so). The finished rows are kept in checkpoint.jsonl as the sweep "
            "runs; Ctrl-C stops after the chunk in flight and writes the rows finished so far "
            "(exit code 130), and --resume DIR runs the rest."
        ),
    )
    sweep.add_argument("file", metavar="FILE", help="a sweep TOML file")
    into = sweep.add_mutually_exclusive_group()
    into.add_argument(
        "--out",
        metavar="DIR",
        help=f"output directory ({DEFAULT_SWEEP_OUT}); the finished rows are kept there as the "
        "sweep runs (checkpoint.jsonl)",
    )
    into.add_argument(
        "--resume",
        metavar="DIR",
        help="run only the scenarios missing from DIR, the output directory of an interrupted "
        "run of the same sweep, and write the complete results there",
    )
    where = sweep.add_mutually_exclusive_group()
    where.add_argument(
        "--threads", type=_positive_int, metavar="N", help="C++ threads (default: all cores)"
    )
    where.add_argument(
        "--dask-workers",
        type=_positive_int,
        metavar="N",
        help="run on an embedded Dask LocalCluster of N single-threaded worker processes",
    )
    where.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="run on the Dask cluster at ADDRESS (e.g. tcp://10.0.0.5:8786)",
    )
    sweep.add_argument(
        "--chunk-size",
        type=_positive_int,
        metavar="N",
        help="scenarios per chunk (Dask task); threads default: about 0.5 s of runs per chunk, "
        "as Ctrl-C waits for the chunk in flight",
    )
    sweep.add_argument("--no-plots", action="store_true", help="write the table only")
    sweep.set_defaults(handler=_sweep)

    bench = commands.add_parser(
        "bench",
        help="time the public API (beside Pinocchio and MuJoCo when installed)",
        description=(
            "Time the public API per call (Controller.step and the do-nothing binding, "
            "PlanarRobot.mass_matrix, decompose, Plant.step, simulate of the paper scenario, ...) "
            "beside Pinocchio and MuJoCo from Python when they are installed (pip install "
            "'nsforce[bench]'), and print a table: median, p10, p90, min and the peer / nsforce "
            "ratio. Peers are checked against nsforce before they are timed."
        ),
        epilog=(
            "exit codes: 0 success, 1 a peer disagrees with nsforce (table still printed), "
            "2 usage error or an invalid --cpp-json file"
        ),
    )
    bench.add_argument(
        "--quick", action="store_true", help="a few batches of each benchmark (a smoke run)"
    )
    bench.add_argument("--json", metavar="FILE", help="write every figure and the metadata")
    bench.add_argument(
        "--cpp-json",
        metavar="FILE",
        help="add the rows of the C++ benchmark's JSON (nsforce_bench --json FILE) to the table",
    )
    bench.add_argument(
        "--rounds", type=_positive_int, metavar="N", help="rounds over all benchmarks (5)"
    )
    bench.add_argument(
        "--min-time",
        type=_non_negative_float,
        metavar="S",
        help="least seconds per benchmark and round (0.2)",
    )
    bench.set_defaults(handler=_bench)
    return parser


def _exit_code(error: SystemExit) -> int:
    code = error.code
    if code is None:
        return EXIT_OK
    return code if isinstance(code, int) else EXIT_USAGE


def _show_warning(
    message: Warning | str,
    category: type[Warning],
    filename: str,
    lineno: int,
    file: TextIO | None = None,
    line: str | None = None,
) -> None:
    """:func:`warnings.showwarning` of the command line: ``nsforce: warning: <message>``."""
    text = " ".join(str(message).split())
    print(f"{PROG}: warning: {text}", file=sys.stderr if file is None else file)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the ``nsforce`` command with ``argv`` (default ``sys.argv[1:]``); return the exit code.

    Never raises for user errors: they are printed as ``nsforce: error: <message>`` on stderr
    with exit code 2 (``--help`` and ``--version`` return 0). Warnings (e.g.
    :class:`~nsforce.scenarios.StiffContactWarning`) are printed as ``nsforce: warning:
    <message>`` on one line while the command runs; library users keep Python's format.
    """
    with warnings.catch_warnings(), _terminate_as_interrupt() as terminated:
        warnings.showwarning = _show_warning
        code = _main(argv)
        return EXIT_TERMINATED if terminated and code == EXIT_INTERRUPTED else code


@contextlib.contextmanager
def _terminate_as_interrupt() -> Iterator[list[int]]:
    """SIGTERM stops the command as Ctrl-C does: the same one line, the finished rows kept.

    Yields a list that holds the signal number once SIGTERM arrived (the command then exits with
    :data:`EXIT_TERMINATED`). Signal handlers belong to the main thread: elsewhere (the command
    run from a thread) nothing changes.
    """
    received: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield received
        return

    def interrupt(signum: int, _frame: object) -> None:
        received.append(signum)
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield received
    finally:
        signal.signal(signal.SIGTERM, previous)


def _main(argv: Sequence[str] | None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as error:
        return _exit_code(error)
    try:
        return int(args.handler(args))
    except CliError as error:
        message = str(error)
    except (ValueError, OSError) as error:
        message = str(error) or type(error).__name__
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return EXIT_USAGE


__all__ = ["CliError", "build_parser", "main"]
