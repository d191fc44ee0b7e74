"""Benchmark (not a test) of parameter sweeps: 1,000 default-length paper scenarios.

A grid of null-space damping kn (40 values, log-spaced) by bar position x (25 values) is run with
``nf.run_sweep``

- on one C++ thread, and on all threads of the machine (``backend="threads"``);
- on a Dask LocalCluster of 2 single-threaded worker processes on 127.0.0.1 (started once; its
  start-up time is printed apart, not included);

and, to separate the two parts of the thread backend, the compiled batch alone on prebuilt jobs
(one thread and all threads) and the Python scenario building alone (initial pose search included).
The variants are interleaved within each round, so a change of machine load hits them alike, and
every timing records the CPU time that other processes took meanwhile (system-wide busy time from
psutil minus this process tree's own): a timing during which others used more than
``--max-interference`` cores (default 0.1) is reported but not counted, and rounds go on (up to
``--max-rounds``) until each variant has ``--repeat`` clean timings. The median, the spread
(min-max) and the speed-ups over one thread are printed (and written as JSON with ``--json``).

    python bench/bench_sweep.py [--scenarios 1000] [--repeat 3] [--json bench_sweep.json]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any

import nsforce as nf
import numpy as np
from nsforce import sweeps
from nsforce.simulation import METRIC_NAMES
from nsforce.sweeps import backends


def make_sweep(scenarios: int) -> nf.Sweep:
    kn_count = max(1, round(math.sqrt(scenarios * 40 / 25)))
    bar_count = max(1, scenarios // kn_count)
    return nf.Sweep(
        nf.paper_scenario(),
        [
            {"name": "gains.kn", "start": 0.2, "stop": 100.0, "num": kn_count, "scale": "log"},
            {"name": "obstacles[0].center[0]", "start": -0.12, "stop": -0.05, "num": bar_count},
        ],
    )


def once(function: Callable[[], Any]) -> tuple[float, Any]:
    start = time.perf_counter()
    result = function()
    return time.perf_counter() - start, result


def busy_seconds() -> tuple[float, float]:
    """(CPU seconds of the whole machine, CPU seconds of this process and its children)."""
    import psutil

    machine = psutil.cpu_times()
    total = sum(getattr(machine, f, 0.0) for f in ("user", "nice", "system", "irq", "softirq"))
    total += getattr(machine, "steal", 0.0)
    me = psutil.Process()
    own = 0.0
    for process in (me, *me.children(recursive=True)):
        try:
            times = process.cpu_times()
        except psutil.Error:
            continue
        own += times.user + times.system
    return total, own


def measured(function: Callable[[], Any]) -> tuple[float, float, Any]:
    """(wall seconds, cores used by other processes meanwhile, result)."""
    total0, own0 = busy_seconds()
    seconds, result = once(function)
    total1, own1 = busy_seconds()
    others = max(0.0, (total1 - total0) - (own1 - own0)) / seconds
    return seconds, others, result


def summary(times: list[float]) -> dict[str, float]:
    return {
        "median_s": statistics.median(times),
        "min_s": min(times),
        "max_s": max(times),
        "runs": len(times),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenarios", type=int, default=1000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--dask-workers", type=int, default=2)
    parser.add_argument("--max-interference", type=float, default=0.1)
    parser.add_argument("--max-rounds", type=int, default=12)
    parser.add_argument("--json", metavar="FILE")
    args = parser.parse_args(argv)

    from distributed import Client, LocalCluster

    sweep = make_sweep(args.scenarios)
    count = len(sweep)
    threads = sweeps.default_threads()
    print(f"nsforce {nf.__version__} sweep benchmark: {count} default-length paper scenarios")
    print(f"  {sweep!r}")
    print(
        f"machine: {platform.machine()}, {os.cpu_count()} logical cores ({threads} usable), "
        f"Python {platform.python_version()}, numpy {np.__version__}; extension built Release "
        "(-O3, no -march=native)"
    )
    points = sweep.points()
    paths = [axis.path for axis in sweep.axes]
    build_s, prepared = once(lambda: backends._prepare(sweep.base, paths, points))
    jobs = prepared.groups[0][1]
    print(
        f"Python scenario building (initial pose search in C++ included): {build_s:.2f} s = "
        f"{1e3 * build_s / count:.2f} ms per scenario (one core)"
    )

    start = time.perf_counter()
    with (
        LocalCluster(
            n_workers=args.dask_workers,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        Client(cluster) as client,
    ):
        client.wait_for_workers(args.dask_workers)
        client.run(lambda: __import__("nsforce.sweeps"))
        startup = time.perf_counter() - start
        print(f"Dask LocalCluster start-up ({args.dask_workers} workers): {startup:.2f} s")
        variants: dict[str, Callable[[], Any]] = {
            "batch_1_thread": lambda: jobs.run(1, False),
            "batch_all_threads": lambda: jobs.run(threads, False),
            "threads_1": lambda: nf.run_sweep(sweep, threads=1),
            "threads_all": lambda: nf.run_sweep(sweep, threads=threads),
            "dask": lambda: nf.run_sweep(sweep, backend="dask", scheduler=client),
        }
        times: dict[str, list[float]] = {name: [] for name in variants}
        rejected: dict[str, list[tuple[float, float]]] = {name: [] for name in variants}
        tables: dict[str, Any] = {}
        for round_number in range(args.max_rounds):
            if all(len(values) >= args.repeat for values in times.values()):
                break
            notes = []
            for name, run in variants.items():
                if len(times[name]) >= args.repeat:
                    continue
                seconds, others, result = measured(run)
                tables[name] = result
                if others <= args.max_interference:
                    times[name].append(seconds)
                    notes.append(f"{name} {seconds:.2f} s")
                else:
                    rejected[name].append((seconds, others))
                    notes.append(
                        f"{name} {seconds:.2f} s (not counted: others used {others:.2f} cores)"
                    )
            print(f"round {round_number + 1}: " + ", ".join(notes))
    clean = all(times.values())
    if not all(len(values) >= args.repeat for values in times.values()):
        print(f"warning: fewer than {args.repeat} clean timings for some variants")
    if not clean:
        print("warning: no clean timing for some variants; using the rejected ones as well")
        for name in times:
            times[name] += [seconds for seconds, _ in rejected[name]]

    results: dict[str, Any] = {
        "scenarios": count,
        "threads": threads,
        "cpu_count": os.cpu_count(),
        "python_build_s": build_s,
        "dask_startup_s": startup,
        "max_interference_cores": args.max_interference,
        "rejected": rejected,
    }
    labels = {
        "batch_1_thread": "C++ batch alone, 1 thread",
        "batch_all_threads": f"C++ batch alone, {threads} threads",
        "threads_1": "run_sweep, 1 thread",
        "threads_all": f"run_sweep, {threads} threads",
        "dask": f"run_sweep, Dask LocalCluster {args.dask_workers} workers",
    }
    print(f"\n{'variant':<40} {'median':>8} {'min':>8} {'max':>8}  per scenario")
    for name, values in times.items():
        results[name] = summary(values)
        median = statistics.median(values)
        print(
            f"{labels[name]:<40} {median:7.2f}s {min(values):7.2f}s {max(values):7.2f}s  "
            f"{1e3 * median / count:.1f} ms"
        )
    base = statistics.median(times["threads_1"])
    speedups = {
        "threads_all": base / statistics.median(times["threads_all"]),
        "dask": base / statistics.median(times["dask"]),
        "batch_all_threads": statistics.median(times["batch_1_thread"])
        / statistics.median(times["batch_all_threads"]),
    }
    results["speedups"] = speedups
    print(
        f"speed-up over 1 thread (medians): {threads} threads {speedups['threads_all']:.2f}x, "
        f"Dask {args.dask_workers} workers {speedups['dask']:.2f}x; C++ batch alone "
        f"{speedups['batch_all_threads']:.2f}x"
    )
    reference = tables["threads_1"]
    same = all(
        np.array_equal(tables[name][m].to_numpy(), reference[m].to_numpy(), equal_nan=True)
        for name in ("threads_all", "dask")
        for m in METRIC_NAMES
        if m != "stable"
    )
    results["tables_identical"] = same
    print(
        f"the three tables are identical, bit for bit: {same}; statuses "
        f"{sweeps.status_counts(reference)}"
    )
    if args.json:
        with open(args.json, "w", encoding="utf-8") as stream:
            json.dump(results, stream, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
