#!/usr/bin/env python3
"""Writes the measured numbers of docs/ and the README from fresh runs, and checks them.

A number the docs quote from a run sits in a generated block,

    <!-- numbers: NAME (tools/doc_numbers.py; do not edit) -->
    ... text and tables ...
    <!-- /numbers: NAME -->

that a measurement below renders from what it flies. `--write` flies and rewrites the blocks;
`--check` flies the cheap measurements again and fails (exit 1) when a block's text differs
from the committed one beyond the tolerance:

- the words must be the same, and so must every whole number (counts, seeds, runs);
- a decimal number may differ by one unit in its last printed digit, or by 0.5 % of its value,
  whichever is larger (floating point on another CPU or compiler can move the last digit of a
  chaotic flight; a change to the code moves more).

Blocks of timings (wall or CPU time, speed) say so, name the machine and its load, and are
rewritten by --write only, never checked. Measurements marked slow take minutes; --check leaves
them to `--write` (tools/regenerate_docs.sh runs them all).

Usage:
  tools/doc_numbers.py [--uavsim BIN] [--jobs 2] --write [NAME ...] [--fast]
  tools/doc_numbers.py [--uavsim BIN] [--jobs 2] --check [NAME ...]
  tools/doc_numbers.py --list
"""
import argparse
import concurrent.futures
import copy
import csv
import json
import math
import os
import pathlib
import platform
import re
import resource
import subprocess
import sys
import tempfile
import time

import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent
DOCS = [ROOT / "README.md"] + sorted((ROOT / "docs").glob("*.md"))
BLOCK = re.compile(r"<!-- numbers: (?P<name>[\w-]+) \(tools/doc_numbers\.py; do not edit\) -->\n"
                   r"(?P<body>.*?)<!-- /numbers: (?P=name) -->", re.S)
NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w])")
RELATIVE_TOLERANCE = 0.005

MEASUREMENTS = []


class Measurement:
    def __init__(self, func, blocks, cheap, timing_blocks=()):
        self.func, self.name = func, func.__name__
        self.blocks, self.cheap, self.timing_blocks = blocks, cheap, set(timing_blocks)


def measurement(blocks, cheap=True, timing=()):
    """Registers a function(ctx) returning {block name: markdown} for the named blocks."""
    def register(func):
        MEASUREMENTS.append(Measurement(func, blocks, cheap, timing))
        return func
    return register


# ---- running uavsim ------------------------------------------------------------------------

class Context:
    def __init__(self, uavsim, jobs, work):
        self.uavsim, self.jobs, self.work = uavsim, jobs, pathlib.Path(work)
        self.build = pathlib.Path(uavsim).resolve().parent.parent
        self.cpu_s = 0.0

    def path(self, name):
        p = self.work / name
        p.parent.mkdir(parents=True, exist_ok=True)
        return p

    def uav(self, *args):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        out = subprocess.run([self.uavsim, *map(str, args)], check=True, capture_output=True,
                             text=True, cwd=ROOT)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        wall = time.perf_counter() - start
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        self.cpu_s += cpu
        return out.stdout, wall, cpu

    def run(self, scenario, name, sets=(), seed=None, batch_run=None, trajectory=False,
            extra=()):
        out = self.path(name)
        args = ["run", scenario, "--out", out, "--quiet", "--no-scene", *extra]
        if seed is not None:
            args += ["--seed", seed]
        if batch_run is not None:
            args += ["--batch-run", batch_run]
        for s in sets:
            args += ["--set", s]
        _, wall, cpu = self.uav(*args)
        summary = json.loads((out / "summary.json").read_text())
        summary["_wall_s"], summary["_cpu_s"] = wall, cpu
        if trajectory:
            with open(out / "trajectory.csv", newline="") as f:
                summary["_rows"] = [{k: float(v) if v else None for k, v in r.items()}
                                    for r in csv.DictReader(f)]
        return summary

    def runs(self, jobs):
        """Flies [(scenario, name, kwargs)] `self.jobs` at a time; the summaries in order."""
        with concurrent.futures.ThreadPoolExecutor(self.jobs) as pool:
            return list(pool.map(lambda j: self.run(j[0], j[1], **j[2]), jobs))

    def batch(self, scenario, name, runs=None, sets=(), seed=None, jobs=None):
        out = self.path(name)
        args = ["batch", scenario, "--out", out, "--quiet", "--no-scene", "--jobs",
                jobs or self.jobs]
        if runs is not None:
            args += ["--runs", runs]
        if seed is not None:
            args += ["--seed", seed]
        for s in sets:
            args += ["--set", s]
        _, wall, cpu = self.uav(*args)
        summary = json.loads((out / "summary.json").read_text())
        summary["_dir"], summary["_wall_s"], summary["_cpu_s"] = out, wall, cpu
        with open(out / "runs.csv", newline="") as f:
            summary["_runs"] = list(csv.DictReader(f))
        return summary

    def compare(self, a, b, name):
        out = self.path(name)
        _, wall, _ = self.uav("compare", a["_dir"], b["_dir"], "--out", out, "--quiet")
        result = json.loads((out / "compare.json").read_text())
        result["_wall_s"] = wall
        return result

    def scenario_copy(self, scenario, name, change):
        """A copy of a shipped scenario with `change(document)` applied, its world made absolute."""
        src = ROOT / scenario
        doc = yaml.safe_load(src.read_text())
        doc["scenario"]["world"] = str((src.parent / doc["scenario"]["world"]).resolve())
        change(doc["scenario"])
        out = self.path(name + ".yaml")
        out.write_text(yaml.safe_dump(doc, sort_keys=False))
        return out


def machine(ctx):
    """The machine a timing was taken on, for the timing blocks."""
    model = "an unknown CPU"
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = re.sub(r"\s+", " ", line.split(":", 1)[1]).strip()
                break
    except OSError:
        pass
    load = os.getloadavg()[0]
    return f"{os.cpu_count()} cores of {model}, load average {load:.1f} at the end"


def f(v, digits):
    return "-" if v is None else f"{v:.{digits}f}"


def commit():
    try:
        return subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


# ---- docs/batch.md -------------------------------------------------------------------------

FOREST = "scenarios/batch_forest.yaml"


TEST_NAMES = {"wilcoxon_signed_rank": "the signed-rank test's", "mann_whitney_u": "Mann-Whitney's"}


def metric(cmp, name):
    return cmp["metrics"][name]


def ci(pair, digits):
    return f"{pair[0]:.{digits}f} to {pair[1]:.{digits}f}"


@measurement(["batch-summary", "batch-compare"], timing=["batch-compare-timing"])
def batch_compare(ctx):
    """docs/batch.md: a 200-run forest batch, the same faster and with the straight planner,
    compared."""
    a = ctx.batch(FOREST, "forest_a", runs=200)
    b = ctx.batch(FOREST, "forest_b", runs=200, sets=["trajectory.max_speed=6"])
    c = ctx.batch(FOREST, "forest_c", runs=200, sets=["planner.type=straight"])
    ab = ctx.compare(a, b, "compare_ab")
    ac = ctx.compare(a, c, "compare_ac")
    m = a["metrics"]["tracking.rmse_m"]
    failed = a["failed_runs"][:1]
    failed_text = "[]" if not failed else (
        '[{"run": %d, "seed": %d, "failure": "%s",\n                  "detail": "%s",\n'
        '                  "replay": "%s"}, ...]' % (failed[0]["run"], failed[0]["seed"],
                                                    failed[0]["failure"], failed[0]["detail"],
                                                    failed[0]["replay"]))
    failures = ", ".join(f'"{k}": {v}' for k, v in a["failures"].items())
    summary = (
        "```json\n"
        f'{{"scenario": "{a["scenario"]}", "seed": {a["seed"]}, "shard": {json.dumps(a["shard"])}, '
        f'"runs": {a["runs"]},\n'
        f' "successes": {a["successes"]}, "success_rate": {a["success_rate"]:.4g}, '
        f'"success_rate_ci95": [{a["success_rate_ci95"][0]:.4f}, {a["success_rate_ci95"][1]:.4f}],\n'
        f' "failures": {{{failures}}},\n'
        f' "metrics": {{"tracking.rmse_m": {{"count": {m["count"]}, "mean": {m["mean"]:.4f}, '
        f'"std": {m["std"]:.4f}, "min": {m["min"]:.4f},\n'
        f'                                 "p50": {m["p50"]:.4f}, "p95": {m["p95"]:.4f}, '
        f'"max": {m["max"]:.4f}}}, ...}},\n'
        f' "failed_runs": {failed_text}}}\n'
        "```\n"
        f"(`uavsim batch {FOREST} --runs 200`, numbers rounded here.)\n")

    def rate(batch):
        return f"{batch['successes']} of {batch['runs']}"

    def diff_points(cmp):
        d = cmp["success_rate_difference"]
        return (f"B - A {100 * d['b_minus_a']:.1f} points ({100 * d['ci95'][0]:.3f} to "
                f"{100 * d['ci95'][1]:.3f})")

    ft = metric(ab, "flight.sim_time_s")
    tr = metric(ab, "tracking.rmse_m")
    cl = metric(ab, "clearance.min_m")
    compare = (
        f"Measured: `uavsim batch {FOREST} --runs 200` against the same with\n"
        f"`--set trajectory.max_speed=6` ({'paired' if ab['paired'] else 'independent'}): "
        f"{rate(a)} against {rate(b)}, {diff_points(ab)};\n"
        f"flight time {ft['a']['median']:.2f} s against {ft['b']['median']:.2f} s (medians), "
        f"B - A {ft['median_difference']:.2f} s ({ci(ft['median_difference_ci95'], 3)}),\n"
        f"p {ft['test']['p_value']:.2g}; tracking RMSE {tr['a']['median']:.4f} m against "
        f"{tr['b']['median']:.4f} m; the minimum clearance {cl['a']['median']:.3f} m\n"
        f"against {cl['b']['median']:.3f} m, a difference of medians of "
        f"{cl['median_difference']:.3f} m ({ci(cl['median_difference_ci95'], 3)}), "
        f"{TEST_NAMES.get(cl['test']['name'], cl['test']['name'])} p {cl['test']['p_value']:.2g}.\n"
        f"Two planners, `--set planner.type=straight` against A* "
        f"({'paired' if ac['paired'] else 'independent'}: the obstacles do not\n"
        f"depend on the planner): {rate(a)} against {rate(c)}, {diff_points(ac)}.\n")
    timing = (f"A comparison of two 200-run batches took {ab['_wall_s']:.2f} s (timing: "
              f"{machine(ctx)}, commit {commit()}); it grows linearly with the runs, mostly the "
              "bootstrap (2000 resamples of each metric with values).\n")
    return {"batch-summary": summary, "batch-compare": compare, "batch-compare-timing": timing}


@measurement(["batch-figures"], cheap=False, timing=["batch-figures"])
def batch_figures(ctx):
    """docs/batch.md "Figures": the scenario's 1000 runs on one and two threads (timings)."""
    one = ctx.batch(FOREST, "forest_1000_j1", jobs=1)
    two = ctx.batch(FOREST, "forest_1000_j2", jobs=2)
    lines = [
        f"`uavsim batch {FOREST}` ({one['runs']} runs), timed by tools/doc_numbers.py "
        f"(timing: {machine(ctx)}, commit {commit()}):", "",
        "| | wall | CPU (all threads) | success |", "|---|---|---|---|"]
    for label, b in [("`--jobs 1`", one), ("`--jobs 2`", two)]:
        lo, hi = b["success_rate_ci95"]
        lines.append(f"| {label} | {b['_wall_s']:.1f} s | {b['_cpu_s']:.1f} s | "
                     f"{b['successes']}/{b['runs']} (Wilson 95%: {100 * lo:.1f}% to "
                     f"{100 * hi:.1f}%) |")
    lines += ["", f"{1000 * one['_cpu_s'] / one['runs']:.0f} ms of CPU per run on one thread, "
              f"{1000 * two['_cpu_s'] / two['runs']:.0f} ms on two; `--jobs 2` took "
              f"{one['_wall_s'] / two['_wall_s']:.2f}x less wall time than `--jobs 1`."]
    return {"batch-figures": "\n".join(lines) + "\n"}


# ---- docs/dynamic_obstacles.md -------------------------------------------------------------

BIRDS = "scenarios/corridor_birds.yaml"
CROSSING = "scenarios/bird_crossing.yaml"


def per_object(summary, name):
    for o in summary["clearance"]["per_object"]:
        if o["name"] == name:
            return o
    return None


def outcome(s, digits=3):
    if s["success"]:
        return f"success at {s['flight']['sim_time_s']:.{digits}f} s"
    c = s["collisions"][0] if s["collisions"] else None
    if s["failure"] == "collision" and c:
        return f"`collision` with `{c['object']}` at {c['time_s']:.{digits}f} s"
    return f"`{s['failure']}`"


def batch_outcome(b):
    failures = {k: v for k, v in b["failures"].items() if v}
    words = [f"{b['successes']} / {b['runs']}"]
    for reason, n in failures.items():
        rows = [r for r in b["_runs"] if r["failure"] == reason]
        detail = ""
        if reason == "clearance" and rows:
            mins = sorted(float(r["clearance.min_m"]) for r in rows)
            objects = sorted({r["clearance.min_object"] for r in rows})
            span = f"{mins[0]:.2f}" if len(mins) == 1 else f"{mins[0]:.2f} to {mins[-1]:.2f}"
            detail = f" ({span} m to {', '.join(f'`{o}`' for o in objects)})"
        if reason == "collision" and rows:
            objects = sorted({r["detail"].removeprefix("touched ") for r in rows})
            detail = f" (with {', '.join(f'`{o}`' for o in objects)})"
        words.append(f"{n} `{reason}`{detail}")
    if "collision" not in failures:
        words.append("no collision")
    return "; ".join(words)


@measurement(["birds-runs", "birds-batches"])
def corridor_birds(ctx):
    """docs/dynamic_obstacles.md: corridor_birds with and without the reactive layer, and its
    batches with the dodge free and level."""
    on, off = ctx.runs([(BIRDS, "birds_true", {"sets": ["controller.reactive=true"]}),
                        (BIRDS, "birds_false", {"sets": ["controller.reactive=false"]})])
    names = ["bird_crossing", "bird_wandering", "truck"]
    lines = ["| `controller.reactive` | result | clearance min: `bird_crossing`, `bird_wandering`, "
             "`truck` | tracking RMSE / max | estimate RMSE |", "|---|---|---|---|---|"]
    for label, s in [("true", on), ("false", off)]:
        mins = ", ".join(f"{per_object(s, n)['min_m']:.3f} m" for n in names)
        lines.append(f"| {label} | {outcome(s)} | {mins} | {s['tracking']['rmse_m']:.3f} m / "
                     f"{s['tracking']['max_m']:.3f} m | {s['tracking']['estimate_rmse_m']:.4f} m |")
    lines += ["", f"With the layer on, the smallest clearance of the flight is "
              f"{on['clearance']['min_m']:.3f} m, to `{on['clearance']['min_object']}`."]
    runs_text = "\n".join(lines) + "\n"

    seeds = {v: ctx.batch(BIRDS, f"birds_seeds_{v}", runs=40,
                          sets=[f"controller.avoidance.vertical={v}"]) for v in ("true", "false")}
    lines = ["| 40 seeds, crossing on time | `vertical: true` | `vertical: false` |", "|---|---|---|",
             f"| outcome | {batch_outcome(seeds['true'])} | {batch_outcome(seeds['false'])} |"]
    return {"birds-runs": runs_text, "birds-batches": "\n".join(lines) + "\n"}


@measurement(["birds-varied"], cheap=False)
def corridor_birds_varied(ctx):
    """docs/dynamic_obstacles.md: corridor_birds with the crossing time varied, 60 runs each way."""
    varied = ctx.scenario_copy(BIRDS, "birds_varied", lambda s: s.update(monte_carlo={
        "runs": 60, "variations": [{"path": "disturbances.dynamic_obstacles.0.start",
                                    "uniform": [11.8, 14.8]}]}))
    b = {v: ctx.batch(varied, f"birds_varied_{v}", sets=[f"controller.avoidance.vertical={v}"])
         for v in ("true", "false")}
    lines = ["| 60 runs, crossing time varied | `vertical: true` | `vertical: false` |",
             "|---|---|---|", f"| outcome | {batch_outcome(b['true'])} | {batch_outcome(b['false'])} |"]
    return {"birds-varied": "\n".join(lines) + "\n"}


@measurement(["bird-crossing"])
def bird_crossing(ctx):
    """docs/dynamic_obstacles.md: the reactive layer's test case, flown both ways."""
    off, on, alone = ctx.runs([
        (CROSSING, "crossing_false", {"sets": ["controller.reactive=false"]}),
        (CROSSING, "crossing_true", {"sets": ["controller.reactive=true"]}),
        # The undisturbed flight: the bird held at its first waypoint, off the path.
        (CROSSING, "crossing_alone", {"sets": ["disturbances.dynamic_obstacles.0.start=1000"],
                                      "trajectory": True})])
    passes = next(r["t"] for r in alone["_rows"] if r["x"] >= 25.0)
    start = yaml.safe_load((ROOT / CROSSING).read_text())["scenario"]["disturbances"][
        "dynamic_obstacles"][0]["start"]
    lines = [f"The undisturbed flight passes x = 25 at {passes:.2f} s (its `trajectory.csv`); the "
             f"bird starts at {start:g} s, {passes - start:.2f} s before.", "",
             "| `controller.reactive` | result | bird clearance min | tracking RMSE | tracking max |",
             "|---|---|---|---|---|"]
    for label, s in [("false", off), ("true", on)]:
        bird = per_object(s, "bird_1")
        res = outcome(s)
        if s["collisions"]:
            res += f", depth {s['collisions'][0]['depth_m']:.3f} m"
        at = "" if s["collisions"] else f" at {bird['time_s']:.2f} s"
        lines.append(f"| {label} | {res} | {bird['min_m']:.3f} m{at} | "
                     f"{s['tracking']['rmse_m']:.3f} m | {s['tracking']['max_m']:.3f} m |")
    bird = per_object(on, "bird_1")
    verdict = "stays above" if bird["min_m"] > 2.0 else "falls below"
    lines += ["", f"With the layer, the bird's clearance {verdict} the 2.0 m safety radius. The "
              f"dodge costs {on['tracking']['max_m']:.1f} m of tracking error at its peak, "
              f"{'below' if on['tracking']['max_m'] < 4.0 else 'above'} the 4.0 m clamp on the "
              f"offset. The flight ends at {on['flight']['sim_time_s']:.3f} s, the undisturbed one at "
              f"{alone['flight']['sim_time_s']:.3f} s."]
    return {"bird-crossing": "\n".join(lines) + "\n"}


# ---- docs/landing.md and docs/sensing.md ---------------------------------------------------

LANDING = "scenarios/landing_apf_aco.yaml"
TARGET_H, TARGET_V, TARGET_SPEED = 0.010, 0.005, 0.3


@measurement(["landing-seeds", "landing-seeds-text", "landing-estimate"],
             timing=["landing-seeds-timing"])
def landing_seeds(ctx):
    """docs/landing.md: landing_apf_aco over seeds 1 to 10; docs/sensing.md: its estimate."""
    seeds = list(range(1, 11))
    runs = ctx.runs([(LANDING, f"land_s{n}", {"seed": n}) for n in seeds])
    lines = ["| seed | success | final horizontal RMSE (m) | final vertical RMSE (m) | touchdown "
             "speed (m/s) | position error (m) | clearance min (m) | estimate RMSE (m) | meets "
             "the targets |", "|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for n, s in zip(seeds, runs):
        t, land = s["tracking"], s["landing"]
        h, v = t["final_horizontal_rmse_m"], t["final_vertical_rmse_m"]
        speed = land["touchdown_speed_mps"]
        misses = [w for w, ok in [("horizontal", h is not None and h <= TARGET_H),
                                  ("vertical", v is not None and v <= TARGET_V),
                                  ("speed", speed is not None and speed <= TARGET_SPEED)] if not ok]
        meets = "yes" if not misses else f"**no** ({', '.join(misses)})"
        rows.append({"seed": n, "ok": s["success"], "h": h, "v": v, "speed": speed,
                     "err": land["position_error_m"], "clear": s["clearance"]["min_m"],
                     "obj": s["clearance"]["min_object"], "est": t["estimate_rmse_m"],
                     "misses": misses})
        lines.append(f"| {n} | {'yes' if s['success'] else 'no'} | {f(h, 4)} | {f(v, 5)} | "
                     f"{f(speed, 3)} | {f(land['position_error_m'], 4)} | "
                     f"{s['clearance']['min_m']:.3f} ({s['clearance']['min_object']}) | "
                     f"{f(t['estimate_rmse_m'], 4)} | {meets} |")

    def mean(k):
        vals = [r[k] for r in rows if r[k] is not None]
        return sum(vals) / len(vals) if vals else None
    ok = sum(r["ok"] for r in rows)
    meet = sum(not r["misses"] for r in rows)
    lines.append(f"| mean | {ok} / {len(rows)} | {f(mean('h'), 4)} | {f(mean('v'), 4)} | "
                 f"{f(mean('speed'), 3)} | {f(mean('err'), 4)} | min "
                 f"{min(r['clear'] for r in rows):.3f} | {f(mean('est'), 4)} | {meet} / {len(rows)} |")

    hs = [r["h"] for r in rows if r["h"] is not None]
    vs = [r["v"] for r in rows if r["v"] is not None]
    speeds = [r["speed"] for r in rows if r["speed"] is not None]
    ests = [r["est"] for r in rows if r["est"] is not None]
    missed = {w: [r["seed"] for r in rows if w in r["misses"]]
              for w in ("horizontal", "vertical", "speed")}

    def seeds_text(ns):
        if len(ns) == 1:
            return f"seed {ns[0]}"
        return "seeds " + ", ".join(map(str, ns[:-1])) + f" and {ns[-1]}"
    sentences = [f"{ok} of the {len(rows)} seeds land on the pad and succeed."]
    for w, target, values, digits in [("horizontal", TARGET_H, hs, 4), ("vertical", TARGET_V, vs, 5),
                                      ("speed", TARGET_SPEED, speeds, 3)]:
        what = {"horizontal": "the horizontal target", "vertical": "the vertical target",
                "speed": "the touchdown-speed target"}[w]
        unit = "m/s" if w == "speed" else "m"
        if not missed[w]:
            sentences.append(f"All meet {what} (at most {max(values):.{digits}f} {unit}).")
        else:
            sentences.append(f"{seeds_text(missed[w]).capitalize()} miss{'es' if len(missed[w]) == 1 else ''} "
                             f"{what} (at most {max(values):.{digits}f} {unit}).")
    sentences.append(f"So {meet} of {len(rows)} seeds meet all three targets.")
    beat = sum(1 for r in rows if r["h"] is not None and r["h"] < 0.018 and r["v"] < 0.008)
    sentences.append(f"{beat} of {len(rows)} seeds beat the study's figures (0.018 m and 0.008 m).")
    text = (" ".join(sentences) + "\n\nThe touchdown speed "
            f"({min(speeds):.3f} to {max(speeds):.3f} m/s) is close to the 0.25 m/s descent speed, as "
            "the 0.3 m overshoot of the reference intends. The estimate's error "
            f"({min(ests):.4f} to {max(ests):.4f} m) is of the same order as the final RMSEs. "
            "Tracking is measured against the truth, so the estimate's error is part of those "
            "RMSEs.\n")
    estimate = (f"In the shipped landing scenario (`{LANDING}`: motion capture, 5 mm\n"
                f"at 100 Hz, same IMU), `tracking.estimate_rmse_m` is {min(ests):.4f} to "
                f"{max(ests):.4f} m over seeds 1 to\n10 ([`landing.md`](landing.md)).\n")
    s1 = runs[0]
    timing = (f"(`--out` per seed, so that the runs do not overwrite each other. Seed 1 took "
              f"{s1['flight']['wall_time_s']:.3f} s of flight-loop wall time, `flight.wall_time_s`, "
              f"for {s1['flight']['sim_time_s']:.1f} s simulated; timing: {machine(ctx)}.)\n")
    return {"landing-seeds": "\n".join(lines) + "\n", "landing-seeds-text": text,
            "landing-estimate": estimate, "landing-seeds-timing": timing}


@measurement(["landing-approach"])
def landing_approach(ctx):
    """docs/landing.md: where the planned landing path ends (the lowered approach point)."""
    out = ctx.path("land_plan")
    ctx.uav("plan", LANDING, "--out", out, "--quiet")
    end = json.loads((out / "plan.json").read_text())["smoothed"][-1]
    text = (f"```sh\nbuild/release/apps/uavsim plan {LANDING} --out /tmp/doc_land/plan   "
            f"# \"smoothed\" ends at [{end[0]:.1f}, {end[1]:.1f}, {end[2]:.2f}]\n```\n")
    return {"landing-approach": text}


def gtest_output(ctx, binary, test_filter):
    exe = ctx.build / "tests" / binary
    out = subprocess.run([str(exe), f"--gtest_filter={test_filter}"], check=True,
                         capture_output=True, text=True)
    return out.stdout


@measurement(["ekf-alone"])
def ekf_alone(ctx):
    """docs/sensing.md: the filter on its own (the EKF tests print their figures)."""
    out = gtest_output(ctx, "control_tests", "EkfEstimator.BeatsRawGpsWithRealisticNoise:"
                       "EkfEstimator.DelayedFixesAreFusedAtTheirMeasurementTime")
    m = re.search(r"EKF position RMSE ([\d.]+) m 3D \(([\d.]+) m per axis\), raw GPS ([\d.]+) m 3D "
                  r"\(([\d.]+) per axis, sigma [\d.]+\), velocity RMSE ([\d.]+) m/s, max attitude "
                  r"error ([\d.]+) rad", out)
    lat = re.search(r"0.1 s latency: position RMSE ([\d.]+) m with the buffer, ([\d.]+) m without",
                    out)
    if not m or not lat:
        raise RuntimeError("the EKF tests did not print their figures:\n" + out)
    e3, e1, g3, g1, vel, att = (float(x) for x in m.groups())
    buf, naive = float(lat.group(1)), float(lat.group(2))
    text = (
        "```sh\nbuild/release/tests/control_tests --gtest_filter='EkfEstimator.BeatsRawGpsWithRealisticNoise:"
        "EkfEstimator.DelayedFixesAreFusedAtTheirMeasurementTime'\n```\n\n"
        "| case (seed) | EKF position RMSE | raw GPS RMSE |\n|---|---|---|\n"
        f"| no latency (2024) | {e1:.3f} m per axis, {e3:.3f} m 3D | {g1:.3f} m per axis, "
        f"{g3:.3f} m 3D |\n\n"
        "| 0.1 s GPS latency (seed 99) | position RMSE, 3D |\n|---|---|\n"
        f"| fixes fused at their measurement time (the buffer) | {buf:.3f} m |\n"
        f"| fixes fused as if taken on arrival | {naive:.3f} m |\n\n"
        f"The same run reports a velocity RMSE of {vel:.3f} m/s and a largest attitude error of\n"
        f"{att:.3f} rad. Ignoring the latency costs "
        f"{'more' if naive - buf > g3 - e3 else 'less'} than the GPS noise itself.\n")
    return {"ekf-alone": text}


# ---- docs/control.md -----------------------------------------------------------------------

@measurement(["mpc-rates"], timing=["mpc-rates-timing"])
def mpc_rates(ctx):
    """docs/control.md: the MPC solved at 50 Hz and at every control step (500 Hz)."""
    rates = [50, 500]
    runs = ctx.runs([("scenarios/paper_inspection_astar_pid.yaml", f"mpc_{hz}",
                      {"batch_run": 0, "sets": ["controller.preset=mpc",
                                                f"controller.mpc.solve_hz={hz}"]})
                     for hz in rates])
    parts = [f"at {hz} Hz mean error {s['tracking']['mean_m']:.4f} m, max {s['tracking']['max_m']:.3f} m"
             for hz, s in zip(rates, runs)]
    gain = runs[0]["tracking"]["mean_m"] / runs[1]["tracking"]["mean_m"]
    text = (f"  {parts[0]}; {parts[1]} (every step). Solving ten times as often changes the mean "
            f"error by a factor of {gain:.2f}.\n")
    timing = ("  Timing (" + machine(ctx) + f", commit {commit()}): " + "; ".join(
        f"at {hz} Hz Clp {s['control']['qp_solve_us_mean']:.0f} us per solve, {s['_cpu_s']:.1f} s of "
        f"CPU for the whole {s['flight']['sim_time_s']:.0f} s flight" for hz, s in zip(rates, runs))
        + ".\n")
    return {"mpc-rates": text, "mpc-rates-timing": timing}


# ---- docs/vehicle.md -----------------------------------------------------------------------

@measurement(["battery-hover"])
def battery_hover(ctx):
    """docs/vehicle.md: the f450's pack at a hover's constant power (the battery test prints it)."""
    out = gtest_output(ctx, "sim_physics_tests", "BatteryTest.HoverEnduranceAgainstTheEnergyInThePack")
    m = re.search(r"shaft ([\d.]+) W, from the pack ([\d.]+) W with the avionics, ([\d.]+) A at "
                  r"first; cut off after ([\d.]+) s, ([\d.]+) Ah drawn \(([\d.]+) % of the charge\), "
                  r"([\d.]+) Wh delivered of the rated ([\d.]+) Wh", out)
    if not m:
        raise RuntimeError("the battery test did not print its figures:\n" + out)
    shaft, pack, amps, t, ah, pct, wh, rated = (float(x) for x in m.groups())
    text = (f"Hover: 4 km w_h^3 = {shaft:.1f} W of shaft power is {pack - 15.0:.1f} W from the pack, "
            f"plus 15 W of avionics:\n{pack:.1f} W, {amps:.1f} A at first. The pack reaches its "
            f"cut-off after {t:.1f} s ({t / 60:.1f} minutes), having\ngiven {ah:.2f} Ah ({pct:.1f} % of "
            f"its charge) and delivered {wh:.1f} Wh, {100 * wh / rated:.0f} % of its rated 5 Ah x "
            f"14.8 V\n= {rated:.0f} Wh (the rest is left below the cut-off at that current).\n")
    return {"battery-hover": text}


PRESETS = ("f450", "hummingbird", "crazyflie", "x500")
# The makers' hover endurance, where they publish one (docs/vehicle.md "Presets").
MAKER_ENDURANCE_MIN = {"hummingbird": 20.0, "crazyflie": 7.0}
PRESET_FLIGHTS = [("tests/sim/presets/lab_goto.yaml", "lab goto"),
                  ("tests/sim/presets/lab_hover.yaml", "lab hover"),
                  ("tests/sim/presets/lab_landing.yaml", "lab landing"),
                  ("scenarios/goto_straight.yaml", "goto_straight"),
                  ("scenarios/yard_landing.yaml", "yard_landing"),
                  ("scenarios/line_inspection.yaml", "line_inspection")]
# Shipped inspections of minutes of flight per preset: a slow measurement of their own.
PRESET_SORTIES = "scenarios/vaduz_220kv_inspection.yaml"


def preset_flight_rows(ctx, jobs):
    """The table rows of [(scenario, output name, {"sets": [...]}, label)] flown."""
    summaries = ctx.runs([j[:3] for j in jobs])
    rows = ["| preset | scenario | success | tracking RMSE / max | energy | battery used |",
            "|---|---|---|---|---|---|"]
    for (_, out_name, _, label), s in zip(jobs, summaries):
        name = out_name.split("/")[1].split("_")[0]
        t, b = s["tracking"], s["battery"]
        extra = ""
        if s.get("landing") and s["landing"].get("touchdown_speed_mps") is not None:
            extra = f", touchdown {s['landing']['touchdown_speed_mps']:.2f} m/s"
        if s.get("sortie"):
            o = s["sortie"]
            extra = (f", sortie {o['sortie']} of {o['of']} ({o['length_m']:.0f} m, estimated "
                     f"{o['estimated_time_s']:.0f} s, flown {s['flight']['sim_time_s']:.0f} s)")
        if s["clearance"].get("min_m") is not None and "inspection" in label:
            extra += f", clearance {s['clearance']['min_m']:.2f} m"
        rows.append(f"| `{name}` | {label} | {'yes' if s['success'] else s['failure']}{extra} | "
                    f"{1e3 * t['rmse_m']:.1f} / {1e3 * t['max_m']:.1f} mm | "
                    f"{s['flight']['energy_wh']:.3g} Wh | {100 - b['remaining_pct']:.1f} % |")
    return "\n".join(rows) + "\n"


@measurement(["vehicle-presets", "vehicle-preset-flights"])
def vehicle_presets(ctx):
    """docs/vehicle.md: each preset's hover closed forms and endurance (the preset test prints
    them), and each flying the lab and the shipped goto, landing and line inspection scenarios
    with its default gains."""
    out = gtest_output(ctx, "sim_physics_tests", "Each/VehiclePreset.HoverPower*")
    rows = ["| preset | mass kg | hover rotor speed | thrust per rotor (of max) | shaft power | "
            "from the pack | endurance (model) | maker's figure |",
            "|---|---|---|---|---|---|---|---|"]
    for name in PRESETS:
        m = re.search(rf"preset {name} \(([\d.]+) kg\): hover ([\d.]+) rad/s \((\d+) rpm\), ([\d.e-]+) N per "
                      rf"rotor of ([\d.e-]+), shaft ([\d.]+) W, from the pack ([\d.]+) W; "
                      rf"endurance ([\d.]+) s", out)
        if not m:
            raise RuntimeError(f"the preset test printed nothing for {name}:\n" + out)
        mass, w, rpm, t, t_max, shaft, pack, end_s = m.groups()
        minutes = float(end_s) / 60.0
        maker = MAKER_ENDURANCE_MIN.get(name)
        versus = (f"{maker:.0f} min ({100 * (minutes / maker - 1):+.0f} %)" if maker else "none")
        rows.append(f"| `{name}` | {mass} | {float(w):.1f} rad/s ({rpm} rpm) | {float(t):.3g} N "
                    f"({100 * float(t) / float(t_max):.0f} %) | {float(shaft):.3g} W | "
                    f"{float(pack):.3g} W | {minutes:.1f} min | {versus} |")
    jobs = [(path, f"presets/{name}_{label.replace(' ', '_')}",
             {"sets": [f"vehicle.preset={name}"]}, label)
            for name in PRESETS for path, label in PRESET_FLIGHTS]
    flights = preset_flight_rows(ctx, jobs)
    return {"vehicle-presets": "\n".join(rows) + "\n",
            "vehicle-preset-flights": flights}


@measurement(["vehicle-preset-sorties"], cheap=False)
def vehicle_preset_sorties(ctx):
    """docs/vehicle.md: each preset flying the shipped vaduz_220kv_inspection (its first sortie)
    with its default gains."""
    label = pathlib.Path(PRESET_SORTIES).stem
    jobs = [(PRESET_SORTIES, f"presets/{name}_sortie", {"sets": [f"vehicle.preset={name}"]},
             label) for name in PRESETS]
    return {"vehicle-preset-sorties": preset_flight_rows(ctx, jobs)}


@measurement(["peer-check"], cheap=False)
def peer_check(ctx):
    """docs/vehicle.md: the replay through RotorPy (tests/peer; needs shared/external/rotorpy)."""
    rotorpy = ROOT.parent / "shared" / "external" / "rotorpy"
    out = subprocess.run(["/usr/bin/python3", str(ROOT / "tests/peer/rotorpy_peer_test.py"),
                          ctx.uavsim, str(ROOT), str(rotorpy)], capture_output=True, text=True,
                         check=True).stdout
    windows = re.findall(r"^(\S+?)_\S+\s+[\d.]+-\s*[\d.]+\s+([\d.]+)\s+([\d.]+)\s+([\d.]+) m/s",
                         out, re.M)
    parts = []
    for vehicle in ("f450", "hummingbird"):
        mine = [w for w in windows if w[0] == vehicle]
        worst = re.search(rf"worst {vehicle}: ([\d.]+) mm, ([\d.]+) deg", out)
        speeds = [float(w[3]) for w in mine]
        parts.append(f"{vehicle} {len(mine)} windows, airspeeds {min(speeds):.0f} to "
                     f"{max(speeds):.0f} m/s, worst {float(worst.group(1)):.2f} mm and "
                     f"{float(worst.group(2)):.3f} degrees")
    text = "Measured: " + "; ".join(parts) + ".\n"
    return {"peer-check": text}


# ---- docs/report.md ------------------------------------------------------------------------

def mb(n):
    return f"{n / 1e6:.2f} MB"


@measurement(["report-long", "report-sizes"])
def report_sizes(ctx):
    """docs/report.md: the sizes of a synthetic 10-minute report (the report tests print them)
    and of the inspection_astar run's report and scene."""
    out = gtest_output(ctx, "sim_report_tests", "ReportHtml.ATen*")
    plain = int(re.search(r"report of a 10-minute flight: (\d+) bytes", out).group(1))
    m = re.search(r"with the 3D view: (\d+) bytes \(scene.glb (\d+) bytes\)", out)
    full, glb = int(m.group(1)), int(m.group(2))
    viewer = (ROOT / "sim/report/viewer/viewer.min.js").stat().st_size
    flat = ctx.path("inspection_flat")
    _, _, _ = ctx.uav("run", "scenarios/inspection_astar.yaml", "--out", flat, "--quiet",
                      "--no-scene")
    scene = ctx.path("inspection_scene")
    ctx.uav("run", "scenarios/inspection_astar.yaml", "--out", scene, "--quiet")
    sim_s = json.loads((scene / "summary.json").read_text())["flight"]["sim_time_s"]
    hill = sum(max(0, len(line.split()) - 3) for line in (ROOT / "meshes/hill.obj").read_text()
               .splitlines() if line.startswith("f "))
    hill_count = f"{hill:,}".replace(",", " ")
    long_text = (
        f"Measured: the report of a synthetic 10-minute flight with noise on every channel (the "
        f"worst case for decimation) is {mb(plain)} (`report_html_test`, which asserts < 5 MB and "
        f"that the 3 m spike at 300 s is still the marked maximum); the real `inspection_astar` run "
        f"({sim_s:.0f} s) gives {mb((flat / 'report.html').stat().st_size)}.\n")
    sizes = (
        f"Sizes, measured (`sim_report_tests --gtest_filter='ReportHtml.ATen*'`): a synthetic\n"
        f"10-minute flight (60 001 rows, noise on every channel) in the shipped `inspection_area`\n"
        f"world is {mb(full)} with the 3D view (scene.glb {mb(glb)}, base64 "
        f"{mb(4 * ((glb + 2) // 3))}, viewer {mb(viewer)},\nthe 2D report {mb(plain)}), asserted "
        f"under 3 MB; the real `inspection_astar` run ({sim_s:.0f} s) gives a\n"
        f"{mb((scene / 'scene.glb').stat().st_size)} scene.glb and a "
        f"{mb((scene / 'report.html').stat().st_size)} report. The largest single piece of a "
        f"scene is the\nhill mesh of `meshes/hill.obj` ({hill_count} triangles).\n")
    return {"report-long": long_text, "report-sizes": sizes}


# ---- docs/replanning.md --------------------------------------------------------------------

def struck(s):
    if s["failure"] == "collision" and s["collisions"]:
        c = s["collisions"][0]
        return f"hits `{c['object']}` at {c['time_s']:.1f} s"
    return outcome(s, 1)


@measurement(["replan-runs"], timing=["replan-runs-timing"])
def replan_runs(ctx):
    """docs/replanning.md: the forest and crane scenarios with re-planning on and off."""
    names = ["replan_forest", "replan_crane"]
    jobs = [(f"scenarios/{n}.yaml", f"{n}_{on}", {"sets": [f"replanning.enabled={on}"]})
            for n in names for on in ("true", "false")]
    runs = dict(zip([(n, on) for n in names for on in ("true", "false")], ctx.runs(jobs)))
    lines, timing = [], []
    for n in names:
        on, off = runs[(n, "true")], runs[(n, "false")]
        r = on["replanning"]
        lines.append(
            f"- `scenarios/{n}.yaml` (`uavsim run scenarios/{n}.yaml`): {outcome(on, 1)}, "
            f"{r['count']} re-plans of {r['attempts']} attempts, {r['extra_distance_m']:.1f} m flown "
            f"beyond the original plan's {on['planning']['path_length_m']:.1f} m; with `--set "
            f"replanning.enabled=false` it {struck(off)}.")
        timing.append(f"`{n}` {r['plan_time_ms_mean']:.1f} ms mean and "
                      f"{r['plan_time_ms_max']:.1f} ms max, real-time factor "
                      f"{on['flight']['real_time_factor']:.0f}")
    text = "\n".join(lines) + "\n"
    timing_text = (f"Their re-plans' planning times and the flights' real-time factors (timing: "
                   f"{machine(ctx)}, commit {commit()}): " + "; ".join(timing) + ".\n")
    return {"replan-runs": text, "replan-runs-timing": timing_text}


def flight_times(b):
    """Flight time p50 and p95 (linear between order statistics, as summary.json) and the largest
    replanning.stalled_s of a re-planning batch's runs, with the runs stalled above 2 s."""
    m = b["metrics"]["flight.sim_time_s"]
    stalls = [float(r["replanning.stalled_s"]) for r in b["_runs"] if r["replanning.stalled_s"]]
    return (f"flight time p50 {m['p50']:.1f} s, p95 {m['p95']:.1f} s ({m['p95'] / m['p50']:.2f} x "
            f"the median), max {m['max']:.1f} s; `replanning.stalled_s` at most "
            f"{max(stalls):.2f} s, {sum(s > 2.0 for s in stalls)} runs above 2 s")


# ---- docs/mapping.md -----------------------------------------------------------------------

# (label, scenario, --set values, further arguments)
RANGE_RUNS = [
    ("`replan_forest`: 64 x 16 lidar, 30 m", "scenarios/replan_forest.yaml", [], []),
    ("`replan_forest_meshes`: the default lidar (16 x 180, 100 m)",
     "scenarios/replan_forest_meshes.yaml", [], []),
    ("`replan_forest_meshes`, `preset: vlp16` (16 x 1800)", "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.preset=vlp16"], []),
    ("`replan_forest_meshes`, `preset: vlp16, discretize: false`",
     "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.preset=vlp16", "disturbances.sensors.range.discretize=false"],
     []),
    # 9.2 million beams a second: its cost from the flight's first 5 s (the whole flight takes
    # minutes, and over the scenario's 120 s limit is above the input bound on beams cast).
    ("`replan_forest_meshes`, `type: depth, preset: d435` (640 x 480, 10 m), the first 5 s",
     "scenarios/replan_forest_meshes.yaml",
     ["disturbances.sensors.range.type=depth", "disturbances.sensors.range.preset=d435",
      "sim.max_time=5"], []),
]
RANGE_BENCH = {"BM_CastEmbree": "cast, Embree (what flights use)",
               "BM_CastBullet": "cast, Bullet (the caster before)",
               "BM_MapInsertScan": "map update",
               "BM_Scan64x16CastAndInsert": "a scan, cast and map update"}


@measurement(["range-costs"], cheap=False, timing=["range-costs"])
def range_costs(ctx):
    """docs/mapping.md "Speed": range_bench's rays per second, and flights with each sensor."""
    out = subprocess.run(
        ["taskset", "-c", "0", str(ctx.build / "bench" / "range_bench"),
         "--benchmark_filter=" + "|".join(RANGE_BENCH), "--benchmark_repetitions=3",
         "--benchmark_min_time=0.5", "--benchmark_format=json"],
        check=True, capture_output=True, text=True).stdout
    rates = {}
    for b in json.loads(out)["benchmarks"]:
        if b.get("run_type") == "iteration":
            rates.setdefault(b["run_name"], []).append(b["items_per_second"] / 1e6)
    lines = [f"`build/release/bench/range_bench` on one core (`taskset -c 0`), the median of 3, "
             f"in CPU time (timing: {machine(ctx)}, commit {commit()}): a 64 x 16 beam lidar, "
             f"30 m, from 20 points along each mission.", "",
             "| M rays/s | forest (batch_forest run 0, 2 m cells) | line corridor "
             "(corridor_goto, 1 m cells) |", "|---|---|---|"]
    for key, label in RANGE_BENCH.items():
        cells = []
        for arg in ("0", "1"):
            v = sorted(rates.get(f"{key}/{arg}", []))
            cells.append(f"{v[len(v) // 2]:.1f}" if v else "-")
        lines.append(f"| {label} | {cells[0]} | {cells[1]} |")
    lines += ["", "`uavsim run` of the re-planning forests with each sensor, one at a time; "
              "real-time factors of the flight loop (wall time) and of the whole run (simulated "
              "time over the process's CPU time):", "",
              "| scenario and sensor | beams/s | scan (us, wall) | flight | whole run, CPU | "
              "result |", "|---|---|---|---|---|---|"]
    for i, (label, scenario, sets, extra) in enumerate(RANGE_RUNS):
        s = ctx.run(scenario, f"range_costs_{i}", sets=sets, extra=extra)
        m, fl = s["mapping"], s["flight"]
        lines.append(
            f"| {label} | {m['rays'] / fl['sim_time_s']:,.0f} | {m['scan_time_us_mean']:,.0f} | "
            f"{fl['real_time_factor']:.0f} | {fl['sim_time_s'] / s['_cpu_s']:.0f} | "
            f"{outcome(s, 1)}, {s['replanning']['count']} re-plans |")
    return {"range-costs": "\n".join(lines) + "\n"}


@measurement(["replan-batch"], cheap=False)
def replan_batch(ctx):
    """docs/replanning.md: batch_replan's 200 runs with re-planning on and off, and the yard's."""
    on = ctx.batch("scenarios/batch_replan.yaml", "replan_batch_on", runs=200)
    off = ctx.batch("scenarios/batch_replan.yaml", "replan_batch_off", runs=200,
                    sets=["replanning.enabled=false"])
    yard = ctx.batch("scenarios/batch_replan_yard.yaml", "replan_batch_yard", runs=200)

    def failures(b):
        words = [f"{n} {k.replace('_', ' ')}{'s' if n > 1 else ''}" for k, n in b["failures"].items()
                 if n]
        return ", ".join(words) or "no failure"

    def rate(b):
        lo, hi = b["success_rate_ci95"]
        return (f"{b['successes']} of {b['runs']} succeed ({100 * b['success_rate']:.1f}%, Wilson "
                f"95% interval {100 * lo:.1f}% to {100 * hi:.1f}%); failures: {failures(b)}")
    text = (f"- `scenarios/batch_replan.yaml` (14 unknown trees planted anew per run across the "
            f"line):\n  `uavsim batch scenarios/batch_replan.yaml --runs 200 --jobs 2`: "
            f"{rate(on)}; {flight_times(on)}.\n  With "
            f"`--set replanning.enabled=false`: {off['successes']} of {off['runs']} succeed; "
            f"failures: {failures(off)}.\n"
            f"- `scenarios/batch_replan_yard.yaml` (a yard of unknown objects of several shapes, "
            f"six unknown boxes planted per run, wind):\n  `uavsim batch "
            f"scenarios/batch_replan_yard.yaml --runs 200 --jobs 2`: {rate(yard)}; "
            f"{flight_times(yard)}.\n")
    return {"replan-batch": text}


# ---- docs/inspection.md --------------------------------------------------------------------

LINE_INSPECTION = "scenarios/line_inspection.yaml"
# Moderate turbulence in a 3 m/s crosswind, and eight 1.5 s gusts of 8 m/s across the line, to
# and fro every 4 s of the pass (which the calm flight flies from about 16 s to 50 s).
INSPECTION_GUSTS = {"mean": [0, 3, 0], "turbulence": "moderate",
                    "gusts": [{"start": 16 + 4 * k, "duration": 1.5,
                               "amplitude": [0, 8 * (-1) ** k, 0]} for k in range(8)]}
INSPECTION_RUNS = 20


INSPECTION_VARIANTS = [
    ("the default camera", {}),
    ("`gimbal.point_at: nearest_target`", {"gimbal": {"point_at": "nearest_target"}}),
    ("`exposure_s: 0.001`", {"exposure_s": 0.001}),
    ("the X4S's survey lens: `resolution: [5472, 3648]`, `hfov_deg: 73.74`",
     {"resolution": [5472, 3648], "hfov_deg": 73.74}),
]


def target_coverage(summary, name):
    return next(t for t in summary["inspection"]["per_target"] if t["name"] == name)


@measurement(["inspection-line"])
def inspection_line(ctx):
    """docs/inspection.md: the shipped line inspection in calm air, per span, with the default
    camera and with one of its choices undone."""
    def with_camera(camera):
        def change(sc):
            sc.setdefault("vehicle", {})["payload"] = {"camera": camera}
            sc["disturbances"] = {"wind": {"mean": [0, 0, 0], "turbulence": "none"}}
        return change
    jobs = [(ctx.scenario_copy(LINE_INSPECTION, f"inspection_line_{k}", with_camera(camera)),
             f"inspection_line_{k}", {}) for k, (_, camera) in enumerate(INSPECTION_VARIANTS)]
    runs = ctx.runs(jobs)
    lines = [f"{LINE_INSPECTION} in calm air (`disturbances.wind: {{mean: [0, 0, 0], turbulence: "
             "none}`), one run each; the coverage of each span at <= 3 mm and its best GSD's p95:",
             "", "| camera | `line_a` (3 phases) | `earth_wire` (2) | `line_a` p95 | blurred "
             "frames | frames |", "|---|---|---|---|---|---|"]
    for (label, _), r in zip(INSPECTION_VARIANTS, runs):
        a, e = target_coverage(r, "line_a"), target_coverage(r, "earth_wire")
        p95 = "-" if a["gsd_mm_p95"] is None else f"{a['gsd_mm_p95']:.2f} mm"
        lines.append(f"| {label} | {100 * a['coverage']:.1f} % | {100 * e['coverage']:.1f} % | "
                     f"{p95} | {r['inspection']['blurred_frames']} | "
                     f"{r['inspection']['frames']} |")
    return {"inspection-line": "\n".join(lines) + "\n"}


TOWER_INSPECTIONS = [("scenarios/tower_inspection.yaml", "tower_a"),
                     ("tests/sim/towers/lattice_yard_inspection.yaml", "mast"),
                     ("tests/sim/towers/squat_lattice_inspection.yaml", "pylon")]


@measurement(["inspection-tower"])
def inspection_tower(ctx):
    """docs/inspection.md: inspect_tower round the shipped lattice tower and round the tests'
    smaller, yawed one and squat, broad one, one run each."""
    runs = ctx.runs([(ROOT / path, f"inspection_tower_{k}", {})
                     for k, (path, _) in enumerate(TOWER_INSPECTIONS)])

    def estimate_s(path):  # the load's estimate, from its refusal at a max_time of 1 s
        out = subprocess.run([ctx.uavsim, "validate", str(ROOT / path), "--set",
                              "sim.max_time=1"], capture_output=True, text=True, cwd=ROOT)
        return float(re.search(r"takes about ([0-9.e+]+) s", out.stderr).group(1))

    lines = ["One run each (`uavsim run FILE`; the load's estimate from `uavsim validate FILE --set "
             "sim.max_time=1`); the tower's coverage at <= 3 mm:", "",
             "| scenario | outcome | estimated | flown | tower coverage | GSD p50 / p95 | "
             "battery left |", "|---|---|---|---|---|---|---|"]
    for (path, tower), r in zip(TOWER_INSPECTIONS, runs):
        t = target_coverage(r, tower)
        outcome = "success" if r["success"] else f"failure: {r['failure']}"
        lines.append(f"| `{path}` | {outcome} | {estimate_s(path):.1f} s | "
                     f"{r['flight']['sim_time_s']:.1f} s | "
                     f"{t['coverage']:.3f} | {t['gsd_mm_p50']:.2f} / {t['gsd_mm_p95']:.2f} mm | "
                     f"{r['battery']['remaining_pct']:.1f} % |")
    return {"inspection-tower": "\n".join(lines) + "\n"}


@measurement(["inspection-gusts"])
def inspection_gusts(ctx):
    """docs/inspection.md: the shipped line inspection with the default camera, a batch in calm
    air against one in gusts, compared."""
    def with_wind(wind):
        def change(sc):
            sc.setdefault("vehicle", {})["payload"] = {"camera": {}}
            sc["disturbances"] = {"wind": wind}
        return change
    calm = ctx.scenario_copy(LINE_INSPECTION, "inspection_calm",
                             with_wind({"mean": [0, 0, 0], "turbulence": "none"}))
    gusts = ctx.scenario_copy(LINE_INSPECTION, "inspection_gusts", with_wind(INSPECTION_GUSTS))
    # The spans alone are targets (the towers `inspect: false`), so that a batch's
    # inspection.coverage is the conductors'.
    world_path = ROOT / "worlds/line_corridor.yaml"
    world = yaml.safe_load(world_path.read_text())
    for o in world["world"]["objects"]:
        if "mesh" in o:
            o["mesh"] = str((world_path.parent / o["mesh"]).resolve())
        if o.get("class") == "tower":
            o["inspect"] = False
    spans_only = ctx.path("line_corridor_spans.yaml")
    spans_only.write_text(yaml.safe_dump(world, sort_keys=False))
    for path in (calm, gusts):
        doc = yaml.safe_load(path.read_text())
        doc["scenario"]["world"] = str(spans_only)
        path.write_text(yaml.safe_dump(doc, sort_keys=False))
    a = ctx.batch(calm, "inspection_calm_batch", runs=INSPECTION_RUNS)
    b = ctx.batch(gusts, "inspection_gusts_batch", runs=INSPECTION_RUNS)
    cmp = ctx.compare(a, b, "inspection_compare")

    def rate(batch):
        return f"{batch['successes']}/{batch['runs']}"

    def value(v, digits):
        return "-" if v is None else f"{v:.{digits}f}"

    lines = [f"`uavsim batch` of {LINE_INSPECTION} with `vehicle.payload.camera: {{}}` and its "
             "world's two spans alone as targets (the towers `inspect: false`), "
             f"{INSPECTION_RUNS} runs in calm air (A) and {INSPECTION_RUNS} in moderate "
             "turbulence with a 3 m/s crosswind and eight 1.5 s gusts of 8 m/s across the line, "
             "to and fro every 4 s of the pass (B); then `uavsim compare A B` "
             f"({'paired' if cmp['paired'] else 'independent'}): the batches' means and medians, "
             "the difference of medians with its bootstrap 95 % interval and the test's p:", "",
             "| metric | A: mean, median | B: mean, median | B - A (95 %), p |",
             "|---|---|---|---|",
             f"| success | {rate(a)} | {rate(b)} | |"]
    for name, label, digits in [("inspection.coverage", "conductor coverage", 4),
                                ("inspection.blurred_frames", "blurred frames", 2),
                                ("tracking.rmse_m", "tracking RMSE (m)", 3),
                                ("clearance.min_m", "minimum clearance (m)", 2)]:
        m = metric(cmp, name)
        mean_a, mean_b = a["metrics"][name]["mean"], b["metrics"][name]["mean"]
        lines.append(f"| {label} | {value(mean_a, digits)}, {value(m['a']['median'], digits)} | "
                     f"{value(mean_b, digits)}, {value(m['b']['median'], digits)} | "
                     f"{value(m['median_difference'], digits)} "
                     f"({ci(m['median_difference_ci95'], digits)}), "
                     f"{m['test']['p_value']:.2g} |")
    blurred = [int(r["inspection.blurred_frames"]) for r in b["_runs"]]
    covered = [float(r["inspection.coverage"]) for r in b["_runs"]]
    calm_cov = [float(r["inspection.coverage"]) for r in a["_runs"]]
    lines += ["", f"In gusts, {sum(1 for n in blurred if n)} of {len(blurred)} runs had blurred "
              f"frames (at most {max(blurred)}); the conductor coverage ranged {min(covered):.4f} "
              f"to {max(covered):.4f} (below 0.95 in {sum(1 for c in covered if c < 0.95)} of them), "
              f"against {min(calm_cov):.4f} to {max(calm_cov):.4f} in calm air."]
    return {"inspection-gusts": "\n".join(lines) + "\n"}


# ---- docs/osm.md: sorties along the imported line ------------------------------------------

EXTRACT = "../shared/external/osm/liechtenstein-2013-08-03.osm.pbf"


def sortie_table(plan, command):
    """The sorties of a stretch's plan.json as markdown: the split's model, then one row each."""
    m, sorties = plan["sortie_model"], plan["sorties"]
    # A span flown in pieces appears in each of its sorties: count it once.
    distinct = {(sp["from_tower"], sp["to_tower"]): sp["pass_m"] for s in sorties for sp in s["spans"]}
    spans, along = len(distinct), sum(distinct.values())
    reserves = [s["reserve_pct"] for s in sorties]
    pieces = sum(1 for s in sorties if s["piece"])
    lines = [f"`{command}`: {spans} spans, {along / 1000:.1f} km of pass, in **{len(sorties)} "
             f"sorties** at {m['speed_mps']:g} m/s and {m['power_w']:.0f} W; the pack gives "
             f"{m['endurance_wh']:.1f} Wh ({m['endurance_s']:.0f} s) at that power, a sortie may use "
             f"{m['usable_wh']:.1f} Wh (reserve_pct {m['reserve_pct']:g}). Reserve left: "
             f"{min(reserves):.1f} % to {max(reserves):.1f} % (mean "
             f"{sum(reserves) / len(reserves):.1f} %)."
             + (f" {pieces} sorties join or leave a span between its towers (a span too long for "
                "one sortie, flown in pieces from both ends)." if pieces else ""), "",
             "| sortie | take-off point | from | to | spans | length (m) | time (s) | energy (Wh) "
             "| reserve left (%) |", "|---|---|---|---|---|---|---|---|---|"]
    for s in sorties:
        piece, first, last = s["piece"], s["spans"][0], s["spans"][-1]
        start = (first["from_tower"] if not piece or piece["from_tower"]
                 else f"{first['from_tower']} + {piece['from_m']:.0f} m")
        end = (last["to_tower"] if not piece or piece["to_tower"]
               else f"{last['from_tower']} + {piece['to_m']:.0f} m")
        lines.append(f"| {s['sortie']} | {s['takeoff_point']['index'] + 1} | {start} | {end} | "
                     f"{len(s['spans'])} | {s['length_m']:.0f} | {s['time_s']:.0f} | "
                     f"{s['energy_wh']:.1f} | {s['reserve_pct']:.1f} |")
    return "\n".join(lines) + "\n"


@measurement(["osm-corridor-sorties"])
def osm_corridor(ctx):
    """docs/osm.md: the shipped corridor's inspection planned as sorties (uavsim plan)."""
    scenario = "scenarios/vaduz_220kv_inspection.yaml"
    out = ctx.path("osm_corridor")
    ctx.uav("plan", scenario, "--out", out, "--quiet")
    plan = json.loads((out / "plan.json").read_text())
    return {"osm-corridor-sorties": sortie_table(plan, f"uavsim plan {scenario}")}


@measurement(["osm-line-sorties"], cheap=False)
def osm_line(ctx):
    """docs/osm.md: the whole 220 kV line (way 1016) imported with its inspection as sorties."""
    world = ctx.path("line/worlds/line_w1016.yaml")
    scenario = ctx.path("line/scenarios/w1016.yaml")
    args = ["import-osm", EXTRACT, "--along", "1016", "--buffer", "100", "--no-forest-trees",
            "--allow-large", "--out", world, "--scenario", scenario]
    command = ("uavsim import-osm " + EXTRACT + " --along 1016 --buffer 100 --no-forest-trees "
               "--allow-large --out worlds/line_w1016.yaml --scenario scenarios/w1016.yaml")
    done = subprocess.run([ctx.uavsim, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if done.returncode != 0:
        return {"osm-line-sorties": f"`{command}`: refused (exit {done.returncode}): "
                                    f"{done.stderr.strip().splitlines()[-1]}\n"}
    out = ctx.path("line/plan")
    ctx.uav("plan", scenario, "--out", out, "--allow-large", "--quiet")
    plan = json.loads((out / "plan.json").read_text())
    text = sortie_table(plan, command + "` then `uavsim plan scenarios/w1016.yaml --allow-large")
    head, table = text.split("\n\n", 1)
    return {"osm-line-sorties": f"{head}\n\n<details><summary>Every sortie of the line</summary>\n\n"
                                f"{table}\n</details>\n"}


# ---- README.md: the shipped data -----------------------------------------------------------

def description(path):
    """The first sentence of a file's leading comment."""
    words = []
    for line in path.read_text().splitlines():
        if line.startswith("# yaml-language-server"):
            continue
        if not line.startswith("#"):
            break
        words.append(line.lstrip("#").strip())
    text = " ".join(words)
    depth, quoted = 0, False
    for i, c in enumerate(text):
        quoted ^= c == "`"
        depth += (c == "(") - (c == ")")
        if c in ".:;" and not quoted and depth == 0 and (i + 1 == len(text) or text[i + 1] == " "):
            text = text[:i]
            break
    return text.replace("|", "\\|")


@measurement(["readme-data"])
def readme_data(ctx):
    """README.md: every shipped world with the scenarios that fly in it, from the files."""
    worlds = {}
    for w in sorted((ROOT / "worlds").glob("*.yaml")):
        doc = yaml.safe_load(w.read_text())["world"]
        worlds[w.name] = {"path": w, "doc": doc, "scenarios": []}
    for s in sorted((ROOT / "scenarios").glob("*.yaml")):
        doc = yaml.safe_load(s.read_text())["scenario"]
        path = (s.parent / doc["world"]).resolve()
        world = path.relative_to(ROOT / "worlds").as_posix()
        if world not in worlds:  # a world in a folder of worlds (worlds/landing_yards/)
            worlds[world] = {"path": path, "doc": yaml.safe_load(path.read_text())["world"],
                             "scenarios": []}
        worlds[world]["scenarios"].append((s, doc))
    lines = ["| world | holds | scenarios that fly in it |", "|---|---|---|"]
    for name, w in worlds.items():
        doc = w["doc"] or {}
        counts = {}
        for o in doc.get("objects") or []:
            c = o.get("class", "generic")
            counts[c] = counts.get(c, 0) + 1
        plural = {"generic": "other objects", "line": "line objects", "pad": "pad objects"}
        held = [f"{n} {c if n == 1 else plural.get(c, c + 's')}" for c, n in sorted(counts.items())]
        lines_n = len(doc.get("power_lines") or [])
        pads = len(doc.get("landing_pads") or [])
        if lines_n:
            held.append(f"{lines_n} power line{'s' if lines_n > 1 else ''}")
        if pads:
            held.append(f"{pads} pad{'s' if pads > 1 else ''}")
        b = doc.get("bounds", {})
        extent = " x ".join(f"{hi - lo:g}" for lo, hi in zip(b.get("min", []), b.get("max", [])))
        holds = f"{description(w['path'])}. {extent} m; " + (", ".join(held) or "no objects")
        flown = []
        for s, sdoc in w["scenarios"]:
            mission = sdoc["mission"]["type"]
            planner = (sdoc.get("planner") or {}).get("type", "astar")
            runs = (sdoc.get("monte_carlo") or {})
            batch = ", a batch" if "variations" in runs or "obstacles" in runs else ""
            flown.append(f"`scenarios/{s.name}` ({mission}, {planner}{batch}): {description(s)}")
        lines.append(f"| `worlds/{name}` | {holds} | " + "<br>".join(flown) + " |")
    return {"readme-data": "\n".join(lines) + "\n"}


# ---- the blocks ----------------------------------------------------------------------------

def committed_blocks():
    blocks = {}
    for path in DOCS:
        for m in BLOCK.finditer(path.read_text()):
            if m.group("name") in blocks:
                sys.exit(f"doc_numbers: block {m.group('name')} appears twice")
            blocks[m.group("name")] = (path, m.group("body"))
    return blocks


def write_blocks(fresh):
    for path in DOCS:
        text = path.read_text()

        def replace(m):
            name = m.group("name")
            if name not in fresh:
                return m.group(0)
            return (f"<!-- numbers: {name} (tools/doc_numbers.py; do not edit) -->\n{fresh[name]}"
                    f"<!-- /numbers: {name} -->")
        new = BLOCK.sub(replace, text)
        if new != text:
            path.write_text(new)
            print(f"doc_numbers: wrote {path.relative_to(ROOT)}")


def within(committed, fresh):
    """Whether a fresh number matches the committed one (the tolerance in the docstring)."""
    if not re.search(r"[.eE]", committed):
        return committed == fresh
    a, b = float(committed), float(fresh)
    decimals = len(committed.split(".")[1].split("e")[0].split("E")[0]) if "." in committed else 0
    return abs(a - b) <= max(10 ** -decimals * 1.0000001, RELATIVE_TOLERANCE * abs(a))


def drift(committed, fresh):
    """What differs beyond the tolerance between two renderings of a block; [] when nothing."""
    skeleton = NUMBER.sub("#", committed), NUMBER.sub("#", fresh)
    if skeleton[0] != skeleton[1]:
        import difflib
        return ["the words differ:\n" + "".join(difflib.unified_diff(
            committed.splitlines(True), fresh.splitlines(True), "committed", "fresh", n=0))]
    out = []
    for c, f_ in zip(NUMBER.findall(committed), NUMBER.findall(fresh)):
        if not within(c, f_):
            out.append(f"{c} is now {f_}")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--uavsim", default=str(ROOT / "build/release/apps/uavsim"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", help="keep the runs in this folder")
    ap.add_argument("--fast", action="store_true", help="with --write: the cheap ones only")
    mode = ap.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true")
    mode.add_argument("--check", action="store_true")
    mode.add_argument("--list", action="store_true")
    ap.add_argument("names", nargs="*", help="measurements to run (default: all)")
    args = ap.parse_args()
    if args.list:
        for m in MEASUREMENTS:
            print(f"{m.name:20s} {'cheap' if m.cheap else 'slow '} {', '.join(m.blocks)}  "
                  f"{m.func.__doc__.splitlines()[0]}")
        return 0
    chosen = [m for m in MEASUREMENTS if not args.names or m.name in args.names]
    if args.check or args.fast:
        chosen = [m for m in chosen if m.cheap or (args.names and m.name in args.names)]
    committed = committed_blocks()
    for m in chosen:
        for b in m.blocks + sorted(m.timing_blocks):
            if b not in committed:
                sys.exit(f"doc_numbers: no block '{b}' in the docs (measurement {m.name})")
    with tempfile.TemporaryDirectory(prefix="doc_numbers_") as tmp:
        ctx = Context(args.uavsim, args.jobs, args.work or tmp)
        fresh, problems = {}, []
        for m in chosen:
            start = time.perf_counter()
            blocks = m.func(ctx)
            print(f"doc_numbers: {m.name} in {time.perf_counter() - start:.1f} s", file=sys.stderr)
            for name, text in blocks.items():
                if args.write:
                    fresh[name] = text
                elif name not in m.timing_blocks:
                    path, old = committed[name]
                    for d in drift(old, text):
                        problems.append(f"{path.relative_to(ROOT)}, block {name}: {d}")
        if args.write:
            write_blocks(fresh)
            return 0
        for p in problems:
            print(p)
        if problems:
            print(f"doc_numbers: {len(problems)} differences from the committed docs; tools/doc_numbers.py --write "
                  f"{' '.join(m.name for m in chosen)} regenerates them")
            return 1
        print(f"doc_numbers: {len(chosen)} measurements match the docs "
              f"({ctx.cpu_s:.1f} s of CPU in uavsim)")
        return 0


if __name__ == "__main__":
    sys.exit(main())
