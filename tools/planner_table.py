#!/usr/bin/env python3
"""Writes docs/planner_comparison.md from `uavsim plan` runs on the shipped scenarios.

For every scenario in scenarios/ whose world is in worlds/ and whose mission is a goto with
distinct ends, it plans with A*, APF-ACO (both field heuristics), ACO and APF, by overriding
planner.type (and planner.apf_aco.field_heuristic) with --set, and tabulates what plan.json
says. A* and APF are deterministic: one run each. The ant colonies run once per seed
(sim.seed = 1..N, each giving the planner its own stream).

The paper's claim (the field heuristic reaches a good path in fewer iterations than the plain
colony) is measured per seed as the first iteration from which the best-so-far ant path stays
within 5% of the final best's length (the raw grid path, "path" in plan.json, which is what
the colony optimises). plan.json reports only the iteration at which the final best was found,
so the script walks back through the improvements: a run capped at K iterations
(--set planner.apf_aco.iterations=K) is, by determinism, exactly the first K iterations of the
uncapped run, so capping at (iteration of the best) - 1 gives the previous best, and so on,
until a best is more than 5% longer.

Usage: tools/planner_table.py [--uavsim build/release/apps/uavsim] [--seeds 30]
                              [--out docs/planner_comparison.md] [--scenario NAME ...]
                              [--cache runs.jsonl]
"""

import argparse
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

PLANNERS = [
    ("A*", "astar", {"planner.type": "astar"}),
    ("APF-ACO (intent)", "apf_aco",
     {"planner.type": "apf_aco", "planner.apf_aco.field_heuristic": "intent"}),
    ("APF-ACO (literal)", "apf_aco_literal",
     {"planner.type": "apf_aco", "planner.apf_aco.field_heuristic": "literal"}),
    ("ACO", "aco", {"planner.type": "aco"}),
    ("APF", "apf", {"planner.type": "apf"}),
]
STOCHASTIC = {"apf_aco", "apf_aco_literal", "aco"}
CLAIM = [("apf_aco", "APF-ACO (intent)"), ("aco", "ACO")]


def find_binary(given):
    if given:
        return given
    for candidate in sorted(glob.glob(os.path.join(ROOT, "build", "*", "apps", "uavsim"))):
        if os.access(candidate, os.X_OK):
            return candidate
    sys.exit("planner_table: no uavsim binary found; build it and pass --uavsim PATH")


def shipped_scenarios(only):
    worlds = {os.path.realpath(p) for p in glob.glob(os.path.join(ROOT, "worlds", "*.yaml"))}
    out = []
    for path in sorted(glob.glob(os.path.join(ROOT, "scenarios", "*.yaml"))):
        with open(path) as f:
            s = yaml.safe_load(f)["scenario"]
        world = os.path.realpath(os.path.join(os.path.dirname(path), s["world"]))
        mission = s["mission"]
        if world not in worlds or mission.get("type", "goto") != "goto":
            continue
        if mission["start"] == mission["goal"]:
            continue
        if only and s["name"] not in only:
            continue
        with open(world) as f:
            world_name = yaml.safe_load(f)["world"]["name"]
        out.append({"path": path, "name": s["name"], "world": world_name})
    return out


class Runner:
    def __init__(self, binary, work, cache_path=None):
        self.binary = binary
        self.work = work
        self.count = 0
        self.requests = 0
        # Plans are deterministic for a build and its inputs: a cache (one JSON line per run)
        # lets an interrupted table resume. Delete it after changing the code or the data.
        self.cache_path = cache_path
        self.cache = None
        if cache_path:
            self.cache = {}
            if os.path.exists(cache_path):
                with open(cache_path) as f:
                    for line in f:
                        key, plan = json.loads(line)
                        self.cache[key] = plan

    def plan(self, scenario, sets):
        self.requests += 1
        key = json.dumps([os.path.relpath(scenario, ROOT), sorted(sets.items())])
        if self.cache is not None and key in self.cache:
            return self.cache[key]
        plan = self._plan(scenario, sets)
        if self.cache is not None:
            self.cache[key] = plan
            with open(self.cache_path, "a") as f:
                f.write(json.dumps([key, plan]) + "\n")
        return plan

    def _plan(self, scenario, sets):
        self.count += 1
        out = os.path.join(self.work, "run%d" % self.count)
        cmd = [self.binary, "plan", scenario, "--out", out, "--quiet"]
        for key, value in sets.items():
            cmd += ["--set", "%s=%s" % (key, value)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(out, "plan.json")) as f:
            plan = json.load(f)
        plan["grid_length_m"] = polyline_length(plan["path"]) if plan["found"] else None
        for bulky in ("path", "shortcut", "smoothed"):
            plan.pop(bulky, None)
        return plan


def polyline_length(points):
    return sum(math.dist(a, b) for a, b in zip(points, points[1:]))


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def iterations_to_within(runner, scenario, sets, final, tolerance=0.05):
    """First iteration from which the best-so-far grid path stays within `tolerance` of the
    final best: walks back through the improvements while they are within it."""
    target = (1.0 + tolerance) * final["grid_length_m"]
    since = final["iterations"]
    while since > 1:
        capped = runner.plan(scenario, dict(sets, **{"planner.apf_aco.iterations": since - 1}))
        if not capped["found"] or capped["grid_length_m"] > target:
            break
        assert capped["iterations"] < since
        since = capped["iterations"]
    return since


def mann_whitney_p(a, b):
    """Two-sided p-value of the Mann-Whitney U test (normal approximation, tie-corrected)."""
    n1, n2 = len(a), len(b)
    if n1 == 0 or n2 == 0:
        return None
    u = sum((x < y) + 0.5 * (x == y) for x in a for y in b)
    n = n1 + n2
    ties = {}
    for v in a + b:
        ties[v] = ties.get(v, 0) + 1
    correction = sum(t ** 3 - t for t in ties.values()) / (n * (n - 1))
    sd = math.sqrt(n1 * n2 / 12.0 * ((n + 1) - correction))
    if sd == 0:
        return 1.0
    z = (abs(u - n1 * n2 / 2.0) - 0.5) / sd
    return min(1.0, math.erfc(max(z, 0.0) / math.sqrt(2.0)))


def fmt(value, digits=1):
    if value is None:
        return "-"
    if isinstance(value, str):
        return value
    return ("%." + str(digits) + "f") % value


def git_commit():
    try:
        return subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], check=True,
                              capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--uavsim")
    parser.add_argument("--seeds", type=int, default=30)
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "planner_comparison.md"))
    parser.add_argument("--scenario", action="append", default=[])
    parser.add_argument("--cache", help="JSON-lines file of finished runs, to resume")
    args = parser.parse_args()
    binary = find_binary(args.uavsim)
    scenarios = shipped_scenarios(args.scenario)
    seeds = list(range(1, args.seeds + 1))

    rows, claims = [], []
    with tempfile.TemporaryDirectory(prefix="planner_table_") as work:
        runner = Runner(binary, work, args.cache)
        for sc in scenarios:
            print("planner_table: %s" % sc["name"], file=sys.stderr)
            results = {}
            for label, key, sets in PLANNERS:
                runs = ([runner.plan(sc["path"], dict(sets, **{"sim.seed": s})) for s in seeds]
                        if key in STOCHASTIC else [runner.plan(sc["path"], sets)])
                results[key] = (sets, runs)
                found = [r for r in runs if r["found"]]
                statuses = sorted({r["status"] for r in runs if not r["found"]})
                rows.append({
                    "world": sc["world"], "scenario": sc["name"], "planner": label,
                    "success": "%d/%d" % (len(found), len(runs)),
                    "failure": ", ".join(statuses),
                    "length": median([r["path_length_m"] for r in found]),
                    "grid_length": median([r["grid_length_m"] for r in found]),
                    "time": median([r["time_ms"] for r in runs]),
                    "iterations": median([r["iterations"] for r in found]),
                    "nodes": median([r["nodes_expanded"] for r in runs]),
                })
            claim = {"world": sc["world"], "scenario": sc["name"]}
            for key, _ in CLAIM:
                sets, runs = results[key]
                per_seed = [iterations_to_within(runner, sc["path"], dict(sets, **{"sim.seed": r["seed"]}), r)
                            for r in runs if r["found"]]
                claim[key] = (median(per_seed), len(per_seed),
                              min(per_seed) if per_seed else None, max(per_seed) if per_seed else None)
                claim[key + "_all"] = per_seed
            claims.append(claim)
        total_runs = runner.requests

    lines = [
        "# Planner comparison",
        "",
        "Generated by `tools/planner_table.py` from `uavsim plan` outputs (%d runs, commit %s);"
        " do not edit by hand. How the planners work, and what these numbers mean:"
        " [planning.md](planning.md#potential-field-ant-colony-b-spline-smoothing-and-the-reference)."
        % (total_runs, git_commit()),
        "",
        "Every shipped scenario whose world is in `worlds/` and whose mission is a goto, planned"
        " with each planner through `--set planner.type=...`; the scenario's own resolution,"
        " safety radius and colony parameters (the paper's Table 1 unless the file says"
        " otherwise). A* and APF are deterministic (one run); the ant colonies ran with"
        " `sim.seed` = 1..%d. Medians over the runs that found a path." % args.seeds,
        "",
        "- *success*: runs that found a path; the others' status in brackets.",
        "- *length*: of what is flown, the B-spline (or the shortcut path with `smoothing: none`),"
        " m; *grid*: the planner's raw grid path before shortcutting, m.",
        "- *time*: the search alone (A* query, colony iterations, descent), ms; the grid and"
        " field set-up is `grid_ms` in plan.json and is not counted.",
        "- *iterations*: the colony iteration that found its final best (stall stop after"
        " `stall_iterations` without improvement, at most `iterations`).",
        "- *nodes*: A* expansions, cells entered by all ants, or cells of the descent.",
        "",
        "| world | scenario | planner | success | length m | grid m | time ms | iterations | nodes |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        success = r["success"] + (" (%s)" % r["failure"] if r["failure"] else "")
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["world"], r["scenario"], r["planner"], success, fmt(r["length"]),
            fmt(r["grid_length"]), fmt(r["time"], 1 if r["time"] >= 10 else 2),
            fmt(r["iterations"], 0), fmt(r["nodes"], 0)))
    lines += [
        "",
        "## The paper's claim: fewer iterations with the field heuristic",
        "",
        "Section 3.2 of the landing study: \"The incorporation of the field-based heuristic in"
        " the ACO significantly reduced the number of iterations needed to find a high-quality"
        " path compared to standard ACO.\" Measured per seed as the first iteration from which"
        " the best-so-far grid path stays within 5% of that run's final best (recovered exactly"
        " by re-running the seed capped at fewer iterations); median (min-max) over the seeds"
        " that found a path.",
        "",
        "| world | scenario | APF-ACO (intent) | ACO | p | fewer with the field? |",
        "|---|---|---|---|---|---|",
    ]
    fewer = more = 0
    for c in claims:
        a, b = c["apf_aco"], c["aco"]
        p = mann_whitney_p(c["apf_aco_all"], c["aco_all"])
        verdict = "-"
        if p is not None:
            if p >= 0.05:
                verdict = "no difference"
            elif a[0] < b[0]:
                verdict, fewer = "yes", fewer + 1
            else:
                verdict, more = "no: more", more + 1
        lines.append("| %s | %s | %s (%s-%s, n=%d) | %s (%s-%s, n=%d) | %s | %s |" % (
            c["world"], c["scenario"], fmt(a[0]), fmt(a[2], 0), fmt(a[3], 0), a[1],
            fmt(b[0]), fmt(b[2], 0), fmt(b[3], 0), b[1], fmt(p, 2), verdict))
    lines += [
        "",
        "*p*: two-sided Mann-Whitney U test of the two sets of per-seed iterations (normal"
        " approximation with ties); a difference counts at p < 0.05.",
        "",
        "The field heuristic needed significantly fewer iterations on %d of %d scenarios and"
        " significantly more on %d." % (fewer, len(claims), more),
    ]
    if fewer * 2 <= len(claims):
        lines.append(
            "The paper's claim does not hold on these worlds; planning.md explains why"
            " ([the note](planning.md#the-claim-and-why-it-does-not-hold-here)).")
    lines.append("")
    with open(args.out, "w") as f:
        f.write("\n".join(lines))
    print("planner_table: wrote %s (%d runs)" % (args.out, total_runs), file=sys.stderr)


if __name__ == "__main__":
    main()
