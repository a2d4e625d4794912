#!/usr/bin/env python3
"""Checks that two builds of uavsim give the same results on every shipped scenario.

Usage: tools/same_outputs.py BEFORE_BINARY AFTER_BINARY [--runs N] [--work DIR] [--set K=V]...

Flies every scenarios/*.yaml with both binaries and compares, bit for bit,
summary.json (timing and version fields aside), trajectory.csv and clearance.csv;
then flies a batch of scenarios/batch_forest.yaml (N runs, default 40) with both and
compares runs.csv (timing columns aside). Exits 0 when everything agrees, 1 otherwise,
printing the first differences. A refactoring that must not change behaviour is
checked with it against the build before the change. `--set K=V` (repeatable) is passed to
the AFTER binary only: a change that adds behaviour behind a switch is checked with the
switch off (e.g. --set vehicle.aero.model=body_drag_only --set vehicle.battery=none). A
summary key that only AFTER has and whose value is null (a block not applicable to the run)
is not a difference. `--added NAME` (repeatable) names an output a change adds on purpose: a
summary key (a dotted path, and the keys under it), a runs.csv column or a trajectory.csv
column that only AFTER has; it is not a difference, and trajectory.csv is then compared on the
columns both have (appended columns only: the rows must agree on BEFORE's columns, in order).
"""
import argparse
import csv
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent

# Keys that measure the machine, not the simulation, or name the build.
TIMING_KEYS = {
    "planning.time_ms", "flight.wall_time_s", "flight.real_time_factor",
    "control.step_time_us_mean", "control.step_time_us_max",
    "replanning.time_ms_mean", "replanning.time_ms_max", "replanning.time_ms",
    "replanning.plan_time_ms_mean", "replanning.plan_time_ms_max",
    "uavsim", "uavsim_version", "git_commit",
    "control.solve_time_us_mean", "control.solve_time_us_max",
    "mapping.scan_time_us_mean",
}


def timing_column(name):
    base = name.split(":", 1)[-1]
    return (name in TIMING_KEYS or base in TIMING_KEYS or name.endswith("wall_time_s")
            or name.endswith("real_time_factor") or "time_ms" in name
            or "step_time_us" in name or "solve_time_us" in name)


def strip(value, prefix=""):
    if isinstance(value, dict):
        return {k: strip(v, f"{prefix}.{k}" if prefix else k) for k, v in value.items()
                if not timing_column(f"{prefix}.{k}" if prefix else k)}
    if isinstance(value, list):
        return [strip(v, prefix) for v in value]
    return value


ADDED = []  # --added: outputs only AFTER has, on purpose


def added(name):
    return any(name == a or name.startswith(a + ".") for a in ADDED)


def differences(a, b, prefix=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            p = f"{prefix}.{k}" if prefix else k
            if k not in a and b[k] is None:
                continue  # a newer block, not applicable to this run
            if k not in a and (added(p) or added(k)):
                continue  # added on purpose (--added)
            if k not in a or k not in b:
                yield f"{p}: only in {'after' if k not in a else 'before'}"
            else:
                yield from differences(a[k], b[k], p)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            yield from differences(x, y, f"{prefix}[{i}]")
    elif a != b:
        yield f"{prefix}: {a!r} != {b!r}"


def run(binary, args):
    proc = subprocess.run([str(binary), *args, "--quiet"], capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"{binary} {' '.join(args)} exited {proc.returncode}: {proc.stderr.strip()}")


def compare_files(name, before, after):
    if before.read_bytes() == after.read_bytes():
        return []
    lines_a = before.read_text().splitlines()
    lines_b = after.read_text().splitlines()
    if name.endswith("trajectory.csv") and lines_a and lines_b:
        head_a, head_b = lines_a[0].split(","), lines_b[0].split(",")
        extra = head_b[len(head_a):]
        if head_b[:len(head_a)] == head_a and extra and all(added(c) for c in extra):
            # Appended columns: every row cut to BEFORE's columns must be BEFORE's row.
            lines_b = [",".join(line.split(",")[:len(head_a)]) for line in lines_b]
    for i, (x, y) in enumerate(zip(lines_a, lines_b)):
        if x != y:
            return [f"{name} line {i + 1}:\n  before {x}\n  after  {y}"]
    return [f"{name}: {len(lines_a)} lines before, {len(lines_b)} after"]


def compare_runs_csv(before, after):
    def rows(path):
        with open(path, newline="") as f:
            table = list(csv.DictReader(f))
        return [{k: v for k, v in r.items() if not timing_column(k)} for r in table]
    a, b = rows(before), rows(after)
    if len(a) != len(b):
        return [f"runs.csv: {len(a)} rows before, {len(b)} after"]
    out = []
    for ra, rb in zip(a, b):
        for d in differences(ra, rb, f"runs.csv run {ra.get('run')}"):
            out.append(d)
    return out[:20]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--runs", type=int, default=40)
    parser.add_argument("--work", help="folder for the outputs (default: a temporary one)")
    parser.add_argument("--set", action="append", default=[], metavar="K=V",
                        help="passed to the AFTER binary only (repeatable)")
    parser.add_argument("--added", action="append", default=[], metavar="NAME",
                        help="a summary key or a CSV column only AFTER has, on purpose")
    args = parser.parse_args()
    ADDED.extend(args.added)
    after_sets = [x for kv in args.set for x in ("--set", kv)]
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="same_outputs_"))
    problems = []
    scenarios = sorted((ROOT / "scenarios").glob("*.yaml"))
    for scenario in scenarios:
        # A scenario newer than BEFORE (one it cannot validate) has nothing to compare with.
        check = subprocess.run([str(args.before), "validate", str(scenario)], capture_output=True)
        if check.returncode == 2:
            print(f"{scenario.stem}: new (BEFORE cannot load it), skipped")
            continue
        outs = []
        for side, binary in (("before", args.before), ("after", args.after)):
            out = work / side / scenario.stem
            shutil.rmtree(out, ignore_errors=True)
            extra = after_sets if side == "after" else []
            run(binary, ["run", str(scenario), "--out", str(out), *extra])
            outs.append(out)
        a = strip(json.loads((outs[0] / "summary.json").read_text()))
        b = strip(json.loads((outs[1] / "summary.json").read_text()))
        found = [f"{scenario.stem}/summary.json {d}" for d in differences(a, b)]
        for name in ("trajectory.csv", "clearance.csv"):
            found += compare_files(f"{scenario.stem}/{name}", outs[0] / name, outs[1] / name)
        print(f"{scenario.stem}: {'same' if not found else 'DIFFERENT'}")
        problems += found
    batch = ROOT / "scenarios" / "batch_forest.yaml"
    outs = []
    for side, binary in (("before", args.before), ("after", args.after)):
        out = work / side / "batch"
        shutil.rmtree(out, ignore_errors=True)
        extra = after_sets if side == "after" else []
        run(binary, ["batch", str(batch), "--runs", str(args.runs), "--jobs", "2",
                     "--out", str(out), *extra])
        outs.append(out)
    found = compare_runs_csv(outs[0] / "runs.csv", outs[1] / "runs.csv")
    print(f"batch_forest --runs {args.runs}: {'same' if not found else 'DIFFERENT'}")
    problems += found
    for p in problems[:40]:
        print(p)
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
