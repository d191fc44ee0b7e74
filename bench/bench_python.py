"""Benchmark (not a test) of the Python API: ``nsforce bench`` from the source tree.

Times the public entry points per call (``Controller.step`` and the do-nothing binding,
``PlanarRobot.mass_matrix``, ``decompose``, ``Plant.step``, ``simulate`` of the paper scenario,
...) beside Pinocchio and MuJoCo from Python when they are installed (``pip install
'nsforce[bench]'``), and prints the table; the arguments are those of ``nsforce bench`` (see
the package ``nsforce.bench`` for what is measured and how):

    python bench/bench_python.py [--quick] [--json bench_python.json] [--cpp-json FILE]
    taskset -c 1 python bench/bench_python.py --json bench_python.json   # pinned to one core
"""

from __future__ import annotations

import sys

from nsforce.cli import main

if __name__ == "__main__":
    sys.exit(main(["bench", *sys.argv[1:]]))
