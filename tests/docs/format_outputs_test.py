#!/usr/bin/env python3
"""docs/format.md's "Outputs" against what the program writes: every column of trajectory.csv,
clearance.csv, detail.csv and runs.csv, in order, and every key of a run's and a batch's
summary.json, plan.json, manifest.json, compare.json and planner_bench.json, is in the page, and
the page lists nothing they lack. The runs: a hover with the MPC and the detail log, a bird
strike, a landing, a re-planning flight with its map saved (unknown objects, replans), a small
batch of each of two settings compared, a plan, and a Moving AI benchmark on a map written here.

Usage: format_outputs_test.py --uavsim BIN [--source DIR]
"""
import argparse
import csv
import json
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def documented(doc):
    """{heading: [names]} of the tables under '## Outputs'."""
    section = doc.split("\n## Outputs\n", 1)[1]
    tables, heading = {}, None
    for line in section.splitlines():
        if line.startswith("### "):
            heading = line[4:].strip()
            tables[heading] = []
        elif heading and line.startswith("| `"):
            first = line.split("|")[1]
            tables[heading] += re.findall(r"`([^`]+)`", first)
    return tables


def flatten(value, prefix="", dynamic=()):
    """Dotted key paths of a JSON value's leaves; list elements as [], the keys of the maps named
    in `dynamic` (whose keys are data) as <...>. An empty list or a null block is a leaf until
    another value gives it children (containers()); lists of numbers are leaves."""
    out = set()
    if isinstance(value, dict):
        for k, v in value.items():
            placeholder = next((p for d, p in dynamic if prefix == d), None)
            name = prefix + (placeholder or k)
            nested = isinstance(v, dict) and v or isinstance(v, list) and v and isinstance(
                v[0], dict)
            out |= flatten(v, name + ".", dynamic) if nested else {name}
    elif isinstance(value, list):
        for element in value:
            out |= flatten(element, prefix[:-1] + "[].", dynamic)
    return out


def leaves(keys):
    """The keys without those that other keys show to be containers (a null block, [])."""
    return {k for k in keys if not any(o.startswith(k + ".") or o.startswith(k + "[].")
                                       for o in keys)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavsim", required=True)
    ap.add_argument("--source", default=str(ROOT))
    args = ap.parse_args()
    args.uavsim = str(pathlib.Path(args.uavsim).resolve())
    src = pathlib.Path(args.source).resolve()
    tables = documented((src / "docs" / "format.md").read_text())
    failures = []

    with tempfile.TemporaryDirectory(prefix="format_outputs_") as tmp:
        tmp = pathlib.Path(tmp)

        def uav(*a):
            subprocess.run([args.uavsim, *map(str, a), "--quiet"], check=True, cwd=tmp,
                           stdout=subprocess.DEVNULL)

        def run(name, scenario, *sets, scene=False):
            cmd = ["run", src / "scenarios" / scenario, "--out", tmp / name]
            if not scene:
                cmd.append("--no-scene")
            for s in sets:
                cmd += ["--set", s]
            uav(*cmd)
            return json.loads((tmp / name / "summary.json").read_text())

        summaries = [
            run("hover", "hover.yaml", "controller.preset=mpc", "sim.detail_log=true"),
            run("strike", "bird_crossing.yaml", "controller.reactive=false"),
            run("land", "landing_apf_aco.yaml"),
            run("replan", "replan_forest.yaml", "sim.save_map=true"),
            run("camera", "line_inspection.yaml", "vehicle.payload.camera.rate_hz=2",
                "sim.max_time=20"),
        ]
        for name in ("trajectory.csv", "clearance.csv", "detail.csv"):
            header = (tmp / "hover" / name).read_text().splitlines()[0].split(",")
            want = tables.get(f"`{name}` of a run", [])
            if header != want:
                failures.append(f"{name}: the program writes {header}, the page lists {want}")
        keys = leaves(set().union(*(flatten(s) for s in summaries)))
        want = set(tables.get("`summary.json` of a run", []))
        for k in sorted(keys - want):
            failures.append(f"summary.json of a run: '{k}' is written, not documented")
        for k in sorted(want - keys):
            failures.append(f"summary.json of a run: '{k}' is documented, not written")

        forest = src / "scenarios" / "batch_forest.yaml"
        uav("batch", forest, "--runs", 3, "--jobs", 2, "--no-scene", "--out", tmp / "a")
        # B's runs time out, so that its summary has failed runs.
        uav("batch", forest, "--runs", 3, "--jobs", 2, "--no-scene", "--out", tmp / "b",
            "--set", "trajectory.max_speed=6", "--set", "sim.max_time=5")
        uav("compare", tmp / "a", tmp / "b", "--out", tmp / "cmp")
        uav("plan", src / "scenarios" / "landing_approach.yaml", "--out", tmp / "plan")
        (tmp / "tiny.3dmap").write_text("voxel 4 4 4\n1 1 1\n")
        (tmp / "tiny.3dmap.3dscen").write_text(
            "version 1\ntiny.3dmap\n0 0 0 3 3 3 5.196152422706632 1\n")
        uav("bench-planner", "--map", tmp / "tiny.3dmap", "--scen", tmp / "tiny.3dmap.3dscen",
            "--out", tmp / "bench")

        with open(tmp / "a" / "runs.csv", newline="") as f:
            header = next(csv.reader(f))
        doc = tables.get("`runs.csv` of a batch", [])
        pattern = [re.escape(c) if c != "sample:<path>" else r"(sample:[^,]+,)*" for c in doc]
        regex = "".join(p if p.startswith("(sample") else p + "," for p in pattern)
        if not re.fullmatch(regex, ",".join(header) + ","):
            failures.append(f"runs.csv: the program writes {header}, the page lists {doc}")

        checks = [
            ("`summary.json` of a batch", tmp / "b" / "summary.json",
             [("failures.", "<reason>"), ("metrics.", "<column>")]),
            ("`compare.json` of `uavsim compare`", tmp / "cmp" / "compare.json",
             [("metrics.", "<column>")]),
            ("`plan.json` of `uavsim plan`", tmp / "plan" / "plan.json", []),
            ("`manifest.json` of a batch", tmp / "a" / "manifest.json", []),
            ("`planner_bench.json` of `uavsim bench-planner --map`",
             next((tmp / "bench").glob("**/planner_bench.json")), []),
        ]
        for heading, path, dynamic in checks:
            value = json.loads(path.read_text())
            written = leaves(flatten(value, "", dynamic))
            # compare.json's per-metric blocks are documented one level deep.
            if heading.startswith("`compare.json"):
                written = {k for k in written if not re.match(r"metrics\.<column>\.(a|b|test)\.", k)}
                written |= {f"metrics.<column>.{k}" for k in ("a", "b", "test")}
            want = set(tables.get(heading, []))
            for k in sorted(written - want):
                failures.append(f"{heading}: '{k}' is written, not documented")
            for k in sorted(want - written):
                failures.append(f"{heading}: '{k}' is documented, not written")

    for f in failures:
        print(f)
    print(f"format outputs: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
