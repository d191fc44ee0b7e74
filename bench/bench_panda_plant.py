"""Benchmark (not a test) of the Panda experiment's plant: our RK4 step and MuJoCo's ``mj_step``
on the same scene, in one process and run, and the whole experiment on each plant.

The scene is ``nf.panda_scenario()``'s: the Panda, the table (the TCP 1 mm into it: in contact)
and the pole (seven link-pole pairs evaluated every stage), RK4 at the scenario's 0.5 ms step.
Both plants start from the experiment's initial state with the gravity torque of that state held
and take ``--steps`` steps in their own C++ loop (``SpatialPlant.timed_steps``, ``mj_step`` with
``nstep``), so neither pays a Python call per step; their final states are compared (the same
scene, the same motion). The two are interleaved in each of ``--rounds`` rounds; the median and
the spread (min, max) per step are printed, with the ratio of the medians, and written as JSON
with ``--json``. Then ``nf.simulate`` of the experiment on our plant (one C++ call) and on
MuJoCo (the controller loop in Python), interleaved likewise.

    python bench/bench_panda_plant.py [--steps 2000] [--rounds 30] [--json out.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import time

import mujoco
import nsforce as nf
import numpy as np
from nsforce.mujoco_scene import build_mujoco_scene


def _cpu() -> str:
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as stream:
            for line in stream:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def _summary(values: list[float]) -> dict[str, float]:
    return {"median": statistics.median(values), "min": min(values), "max": max(values)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000, help="plant steps per timing")
    parser.add_argument("--rounds", type=int, default=30, help="interleaved rounds")
    parser.add_argument("--runs", type=int, default=10, help="rounds of the whole experiment")
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args()

    scenario = nf.panda_scenario()
    q0 = np.array(scenario.initial_q)
    dq0 = np.zeros(scenario.dof)
    torque = scenario.robot.gravity_torque(q0)
    ours = scenario.core_plant()
    model = build_mujoco_scene(scenario)
    data = mujoco.MjData(model)

    def ours_once() -> tuple[float, np.ndarray]:
        seconds, q, dq = ours.timed_steps(q0, dq0, torque, args.steps)
        return seconds / args.steps, np.concatenate([q, dq])

    def mujoco_once() -> tuple[float, np.ndarray]:
        mujoco.mj_resetData(model, data)
        data.qpos[:] = q0
        data.qvel[:] = dq0
        data.ctrl[:] = torque
        start = time.perf_counter()
        mujoco.mj_step(model, data, nstep=args.steps)
        seconds = time.perf_counter() - start
        return seconds / args.steps, np.concatenate([data.qpos, data.qvel])

    times: dict[str, list[float]] = {"nsforce": [], "mujoco": []}
    states = {}
    for _ in range(args.rounds):
        for name, run in (("nsforce", ours_once), ("mujoco", mujoco_once)):
            seconds, states[name] = run()
            times[name].append(seconds)
    difference = float(np.abs(states["nsforce"] - states["mujoco"]).max())

    runs: dict[str, list[float]] = {"nsforce": [], "mujoco": []}
    for _ in range(args.runs):
        for plant in ("nsforce", "mujoco"):
            run_scenario = scenario if plant == "nsforce" else nf.panda_scenario(plant="mujoco")
            start = time.perf_counter()
            nf.simulate(run_scenario)
            runs[plant].append(time.perf_counter() - start)

    steps = {name: _summary(values) for name, values in times.items()}
    experiment = {name: _summary(values) for name, values in runs.items()}
    out = {
        "date": time.strftime("%Y-%m-%d"),
        "cpu": _cpu(),
        "cpus": os.cpu_count(),
        "affinity": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
        "mujoco": mujoco.__version__,
        "nsforce": nf.__version__,
        "steps_per_timing": args.steps,
        "rounds": args.rounds,
        "step_seconds": steps,
        "step_ratio_mujoco_over_nsforce": steps["mujoco"]["median"] / steps["nsforce"]["median"],
        "final_state_difference": difference,
        "experiment_seconds": experiment,
        "experiment_duration_s": scenario.duration,
    }
    print(
        f"Panda plant step, table in contact, pole pairs, {args.steps} steps a timing, "
        f"{args.rounds} rounds ({out['cpu']}, MuJoCo {out['mujoco']}):"
    )
    for name, value in steps.items():
        print(
            f"  {name:8s} {value['median'] * 1e6:7.2f} us  "
            f"[{value['min'] * 1e6:.2f}, {value['max'] * 1e6:.2f}]"
        )
    print(
        f"  mj_step / ours: x{out['step_ratio_mujoco_over_nsforce']:.2f}; final states "
        f"differ by {difference:.2e}"
    )
    print(f"nf.simulate(panda_scenario()), {scenario.duration:.2f} s simulated, {args.runs} runs:")
    for name, value in experiment.items():
        print(
            f"  {name:8s} {value['median'] * 1e3:7.1f} ms  "
            f"[{value['min'] * 1e3:.1f}, {value['max'] * 1e3:.1f}], "
            f"{scenario.duration / value['median']:.1f}x real time"
        )
    if args.json:
        with open(args.json, "w", encoding="utf-8") as stream:
            json.dump(out, stream, indent=2)


if __name__ == "__main__":
    main()
