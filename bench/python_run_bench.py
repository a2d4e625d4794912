#!/usr/bin/env python3
"""uavsim.run from Python against the command line: the flight's cost, the same sitting.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python_run_bench.py \
           build/release/apps/uavsim [SCENARIO] [REPEATS]
Flies SCENARIO (default scenarios/corridor_goto.yaml) REPEATS times (default 10) each way,
alternating, and prints the median wall time of the flight loop (summary flight.wall_time_s,
the same clock in both) and of the whole call (Python: load + run; CLI: the process).
"""
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import uavsim

binary = sys.argv[1]
scenario = sys.argv[2] if len(sys.argv) > 2 else "scenarios/corridor_goto.yaml"
repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 10
loop_py, loop_cli, call_py, call_cli = [], [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = uavsim.run(uavsim.load_scenario(scenario))
        call_py.append(time.perf_counter() - t0)
        loop_py.append(result.summary["flight"]["wall_time_s"])
        out = pathlib.Path(tmp) / "cli"
        t0 = time.perf_counter()
        subprocess.run([binary, "run", scenario, "--out", str(out), "--quiet", "--no-scene"],
                       check=True, capture_output=True)
        call_cli.append(time.perf_counter() - t0)
        loop_cli.append(json.loads((out / "summary.json").read_text())["flight"]["wall_time_s"])
m = statistics.median
print(f"{scenario}, {repeats} runs each, medians:")
print(f"  flight loop: python {m(loop_py) * 1e3:.2f} ms, cli {m(loop_cli) * 1e3:.2f} ms, "
      f"ratio {m(loop_py) / m(loop_cli):.3f}")
print(f"  whole call:  python {m(call_py) * 1e3:.2f} ms (load + run), "
      f"cli {m(call_cli) * 1e3:.2f} ms (process, writing its files)")
