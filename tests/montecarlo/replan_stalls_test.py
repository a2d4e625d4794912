#!/usr/bin/env python3
"""The re-planning Monte Carlo of issue 38: scenarios/batch_replan.yaml and
scenarios/batch_replan_yard.yaml, 200 runs each, have no run whose reference stalled
(`replanning.stalled_s`) above 2 s and a flight-time p95 within 1.5 x the median; batch_replan
succeeds in at least 99.5 % of its runs. Hours of CPU, so it runs only with
UAVSIM_MONTE_CARLO_TEST=1 (`ctest -L montecarlo`; skipped, 77, otherwise). --out DIR keeps the
batches there, and a batch killed half-way resumes from it (uavsim batch's resume).

Usage: replan_stalls_test.py --uavsim BIN [--source DIR] [--out DIR] [--jobs N]
"""
import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
BATCHES = [("scenarios/batch_replan.yaml", 0.995), ("scenarios/batch_replan_yard.yaml", None)]
MAX_STALL_S = 2.0
MAX_P95_OVER_MEDIAN = 1.5


def check(folder, min_success_rate):
    summary = json.loads((folder / "summary.json").read_text())
    with open(folder / "runs.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    problems = []
    stalled = [(float(r["replanning.stalled_s"]), r["run"]) for r in rows
               if r["replanning.stalled_s"]]
    for s, run in stalled:
        if s > MAX_STALL_S:
            problems.append(f"run {run}: replanning.stalled_s {s:.2f} s > {MAX_STALL_S} s")
    if len(stalled) != len(rows):
        problems.append(f"{len(rows) - len(stalled)} runs have no replanning.stalled_s")
    t = summary["metrics"]["flight.sim_time_s"]
    if t["p95"] > MAX_P95_OVER_MEDIAN * t["p50"]:
        problems.append(f"flight time p95 {t['p95']:.2f} s > {MAX_P95_OVER_MEDIAN} x the median "
                        f"{t['p50']:.2f} s")
    if min_success_rate is not None and summary["success_rate"] < min_success_rate:
        problems.append(f"success rate {summary['success_rate']:.3f} < {min_success_rate}")
    print(f"{folder.name}: {summary['successes']}/{summary['runs']} succeed, flight time p50 "
          f"{t['p50']:.2f} s p95 {t['p95']:.2f} s ({t['p95'] / t['p50']:.3f} x), stalled_s max "
          f"{max(s for s, _ in stalled):.2f} s")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavsim", required=True)
    ap.add_argument("--source", default=str(ROOT))
    ap.add_argument("--out", help="keep (and resume) the batches in this folder")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    if os.environ.get("UAVSIM_MONTE_CARLO_TEST") != "1":
        print("skipped: hours of CPU; UAVSIM_MONTE_CARLO_TEST=1 runs it")
        return 77
    src = pathlib.Path(args.source).resolve()
    with tempfile.TemporaryDirectory(prefix="replan_stalls_") as tmp:
        out = pathlib.Path(args.out or tmp).resolve()
        problems = []
        for scenario, min_rate in BATCHES:
            folder = out / pathlib.Path(scenario).stem
            subprocess.run([args.uavsim, "batch", src / scenario, "--runs", "200", "--jobs",
                            str(args.jobs), "--no-scene", "--quiet", "--out", folder], check=True,
                           stdout=subprocess.DEVNULL)
            problems += [f"{scenario}: {p}" for p in check(folder, min_rate)]
    for p in problems:
        print("FAIL", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
