#!/usr/bin/env python3
"""The cost of range sensing, as docs/mapping.md ("Speed") gives it: prints its two tables.

1. bench/range_bench: rays per second of the cast (Embree, and Bullet's caster before it) and of
   the map update, on one core (taskset -c 0), in the forest and the line corridor.
2. `uavsim run` of the forest scenarios with each sensor (the default lidar, the VLP-16 and D435
   presets): beams a second, the mean cost of a scan (cast, measurement, map update), and the
   real-time factor of the flight and of the whole process (simulated time over its CPU time).

The machine's load average is printed with the figures: timings taken beside other work are
slower, ratios within one sitting less so.

Usage: tools/range_costs.py [--build build/release] [--repeat N]
"""
import argparse
import json
import os
import pathlib
import resource
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent

# (label, scenario, --set values, further arguments)
RUNS = [
    ("replan_forest: 64 x 16 lidar, 30 m", "scenarios/replan_forest.yaml", [], []),
    ("replan_forest_meshes: default lidar (16 x 180, 100 m)", "scenarios/replan_forest_meshes.yaml",
     [], []),
    ("replan_forest_meshes: `preset: vlp16` (16 x 1800)", "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.preset=vlp16"], []),
    ("replan_forest_meshes: `preset: vlp16, discretize: false`",
     "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.preset=vlp16", "disturbances.sensors.range.discretize=false"],
     []),
    # 9.2 million beams a second over the scenario's 120 s limit is above the input bound on
    # beams cast in a flight: --allow-large.
    ("replan_forest_meshes: `type: depth, preset: d435` (640 x 480, 10 m)",
     "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.type=depth", "disturbances.sensors.range.preset=d435"],
     ["--allow-large"]),
]


def bench_table(build, repeat):
    out = subprocess.run(
        ["taskset", "-c", "0", str(build / "bench" / "range_bench"),
         "--benchmark_filter=Cast(Embree|Bullet)|MapInsertScan|Scan64x16",
         f"--benchmark_repetitions={repeat}", "--benchmark_min_time=0.5",
         "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    rows = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        name = b["run_name"] if "run_name" in b else b["name"]
        rows.setdefault(name, []).append(b["items_per_second"] / 1e6)
    labels = {"BM_CastEmbree": "cast, Embree (RayCaster)", "BM_CastBullet": "cast, Bullet (before)",
              "BM_MapInsertScan": "map update", "BM_Scan64x16CastAndInsert": "a scan, cast and update"}
    print("| M rays/s, one core | forest (batch_forest run 0, 2 m cells) | "
          "line corridor (corridor_goto, 1 m cells) |")
    print("|---|---|---|")
    for key, label in labels.items():
        cells = []
        for arg in ("0", "1"):
            values = sorted(rows.get(f"{key}/{arg}", []))
            cells.append(f"{values[len(values) // 2]:.1f}" if values else "-")
        print(f"| {label} | {cells[0]} | {cells[1]} |")


def run_table(build):
    print("| scenario and sensor | beams/s | scan (us) | flight RTF | whole run, CPU RTF | "
          "result |")
    print("|---|---|---|---|---|---|")
    for label, scenario, sets, extra in RUNS:
        with tempfile.TemporaryDirectory() as out:
            args = [str(build / "apps" / "uavsim"), "run", str(ROOT / scenario), "--out", out,
                    "-q", "--no-scene"]
            for s in sets:
                args += ["--set", s]
            args += extra
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            subprocess.run(args, check=True)
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu_s = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
            summary = json.loads((pathlib.Path(out) / "summary.json").read_text())
        mapping = summary["mapping"]
        flight = summary["flight"]
        beams_per_s = mapping["rays"] / flight["sim_time_s"]
        result = "success" if summary["success"] else summary["failure"]
        print(f"| {label} | {beams_per_s:,.0f} | {mapping['scan_time_us_mean']:,.0f} | "
              f"{flight['real_time_factor']:.0f} | {flight['sim_time_s'] / cpu_s:.0f} | "
              f"{result}, {summary['replanning']['count']} re-plans |")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--build", default=str(ROOT / "build" / "release"))
    p.add_argument("--repeat", type=int, default=3, help="range_bench repetitions (median)")
    a = p.parse_args()
    build = pathlib.Path(a.build)
    print(f"load average before: {os.getloadavg()[0]:.1f}")
    bench_table(build, a.repeat)
    print()
    run_table(build)
    print(f"load average after: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
