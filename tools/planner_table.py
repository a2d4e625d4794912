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

The sampling planners (OMPL's RRT*, Informed RRT*, BIT*, PRM*, RRT-Connect) are compared with
A* on the same scenarios through `uavsim bench-planner --scenario` (--ompl-runs seeds each, the
OMPL benchmark log read back here): success within the time limit, flown length relative to
A*'s, time to the first solution and to within 5% of the best cost any of them reached, and the
smallest clearance of the flown reference.

Usage: tools/planner_table.py [--uavsim build/release/apps/uavsim] [--seeds 30]
                              [--out docs/planner_comparison.md] [--scenario NAME ...]
                              [--cache runs.jsonl] [--ompl-runs 5] [--time-limit 10]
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
OMPL_HEADING = "## The sampling planners (OMPL) against A*"
SAMPLING = [("RRT*", "rrt_star"), ("Informed RRT*", "informed_rrt_star"), ("BIT*", "bit_star"),
            ("PRM*", "prm_star"), ("RRT-Connect", "rrt_connect")]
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
            world_doc = yaml.safe_load(f)["world"]
        world_name = world_doc["name"]
        # The colonies keep arrays over every cell, up to 2^25 cells (README, "Limits"): a larger
        # grid (the large site's 1e8 cells) is A*'s alone.
        resolution = s.get("planner", {}).get("resolution", 1.0)
        bounds = world_doc["bounds"]
        cells = 1
        for lo, hi in zip(bounds["min"], bounds["max"]):
            cells *= max(1, math.ceil((hi - lo) / resolution - 1e-9))
        if cells > 2 ** 25:
            continue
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


def read_ompl_log(path):
    """The planners of an OMPL benchmark log: {name: {"runs": [{property: value}],
    "progress": [[{property: value}]]}}, property names without their type."""
    with open(path) as f:
        lines = [line.rstrip("\n") for line in f]
    i = lines.index("1 enum type") + 2
    count = int(lines[i].split()[0])
    i += 1
    planners = {}
    for _ in range(count):
        name = lines[i]
        i += 1
        i += int(lines[i].split()[0]) + 1
        n = int(lines[i].split()[0])
        props = [p.rsplit(" ", 1)[0] for p in lines[i + 1:i + 1 + n]]
        i += n + 1
        runs_count = int(lines[i].split()[0])
        runs = []
        for line in lines[i + 1:i + 1 + runs_count]:
            values = line.split("; ")[:-1]
            runs.append({p: (float(v) if v not in ("",) else None) for p, v in zip(props, values)})
        i += runs_count + 1
        progress = []
        if lines[i] != ".":
            n = int(lines[i].split()[0])
            pprops = [p.rsplit(" ", 1)[0] for p in lines[i + 1:i + 1 + n]]
            i += n + 1
            runs_count = int(lines[i].split()[0])
            for line in lines[i + 1:i + 1 + runs_count]:
                points = [pt.split(",")[:-1] for pt in line.split(";")[:-1]]
                progress.append([{p: float(v) for p, v in zip(pprops, pt)} for pt in points])
            i += runs_count + 1
        assert lines[i] == ".", (path, i, lines[i])
        i += 1
        planners[name] = {"runs": runs, "progress": progress}
    return planners


def ompl_rows(binary, work, sc, runs, time_limit):
    """One bench-planner --scenario of A* and the sampling planners; rows of the OMPL table."""
    out = os.path.join(work, "ompl_" + sc["name"])
    names = ["astar"] + [key for _, key in SAMPLING]
    subprocess.run([binary, "bench-planner", "--scenario", sc["path"], "--planners", ",".join(names),
                    "--runs", str(runs), "--time-limit", str(time_limit), "--out", out, "--quiet"],
                   check=True, stdout=subprocess.DEVNULL)
    log = read_ompl_log(os.path.join(out, "planner_bench.log"))
    astar = [r for r in log["astar"]["runs"] if r["solved"]]
    astar_length = astar[0]["solution length"] if astar else None
    # The best cost any sampling planner reached on this scenario: the "best" of "within 5%".
    finals = [prog[-1]["best cost"] for _, key in SAMPLING for prog in log[key]["progress"] if prog]
    best = min(finals) if finals else None
    rows = []
    for label, key in [("A*", "astar")] + SAMPLING:
        entry = log[key]
        ok = [r for r in entry["runs"] if r["solved"] and r["time"] <= time_limit]
        within = []
        for run, prog in zip(entry["runs"], entry["progress"] or [[]] * len(entry["runs"])):
            hit = [p["time"] for p in prog if best is not None and p["best cost"] <= 1.05 * best]
            if hit:
                within.append(hit[0])
        length = median([r["solution length"] for r in ok])
        rows.append({
            "world": sc["world"], "scenario": sc["name"], "planner": label,
            "success": "%d/%d" % (len(ok), len(entry["runs"])),
            "length": length,
            "relative": (100.0 * (length / astar_length - 1.0)
                         if length is not None and astar_length else None),
            "first": median([r["time to first solution"] for r in ok]),
            "within": median(within) if key != "astar" else None,
            "within_n": len(within),
            "time": median([r["time"] for r in entry["runs"]]),
            "clearance": min([r["solution clearance"] for r in ok]) if ok else None,
            "states": median([r["graph states"] for r in entry["runs"]]),
        })
    return rows, best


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
    parser.add_argument("--ompl-runs", type=int, default=5, help="seeds per sampling planner")
    parser.add_argument("--ompl-only", action="store_true",
                        help="rerun only the sampling planners' section (a few minutes) and keep"
                             " the grid planners' tables of --out as they are (35 minutes)")
    parser.add_argument("--time-limit", type=float, default=10.0,
                        help="planner.ompl.time_limit of the sampling planners, s")
    args = parser.parse_args()
    binary = find_binary(args.uavsim)
    scenarios = shipped_scenarios(args.scenario)
    seeds = list(range(1, args.seeds + 1))

    rows, claims = [], []
    with tempfile.TemporaryDirectory(prefix="planner_table_") as work:
        runner = Runner(binary, work, args.cache)
        for sc in ([] if args.ompl_only else scenarios):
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
        ompl = []
        for sc in scenarios:
            print("planner_table: %s (sampling planners)" % sc["name"], file=sys.stderr)
            ompl.append(ompl_rows(binary, work, sc, args.ompl_runs, args.time_limit))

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
    if args.ompl_only:
        with open(args.out) as f:
            kept = f.read().split(OMPL_HEADING)[0].rstrip("\n")
        lines = kept.split("\n")
    lines += [
        "",
        OMPL_HEADING,
        "",
        "`uavsim bench-planner --scenario S --planners astar,rrt_star,informed_rrt_star,bit_star,"
        "prm_star,rrt_connect --runs %d --time-limit %g` on every scenario above (the OMPL"
        " benchmark log it writes, read back); `sim.seed` = the scenario's seed + 0..%d. Same start"
        " and goal, the same inflation (`safety_radius` + the vehicle's collision radius: a sphere"
        " against the exact geometry for OMPL's planners; A*'s grid adds half a cell to it), the"
        " same shortcut, smoothing and time parameterisation. The sampling planners ran with the"
        " default `planner.ompl` (3000 iterations, length objective). `inspection_astar` is the"
        " inspection study's area with its seed 1. Measured at commit %s; this section alone is"
        " rerun by `tools/planner_table.py --ompl-only` (a few minutes), the tables above only by"
        " a full run (about 35 minutes)."
        % (args.ompl_runs, args.time_limit, args.ompl_runs - 1, git_commit()),
        "",
        "- *success*: solved within the time limit.",
        "- *length*: of what is flown (shortcut and smoothed), m, median; *vs A\\**: relative to"
        " A*'s flown length, the optimum of its grid at the same inflation.",
        "- *first*: time to the first solution, ms; *within 5%*: time until the planner's best cost"
        " (its raw path) came within 5% of the best cost any sampling planner reached on the"
        " scenario (in brackets: runs that did; PRM* and RRT-Connect report one cost at the end).",
        "- *time*: the whole search, ms (the sampling planners search until their budget is spent;"
        " RRT-Connect stops at its first path).",
        "- *clearance*: the smallest over the runs of the flown reference's exact clearance (100 Hz,"
        " the vehicle's collision sphere), m.",
        "",
        "| world | scenario | planner | success | length m | vs A* | first ms | within 5% ms |"
        " time ms | clearance m | states |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for rows, _best in ompl:
        for r in rows:
            within = ("-" if r["within"] is None and r["planner"] == "A*" else
                      "%s (%d)" % (fmt(None if r["within"] is None else 1000.0 * r["within"],
                                       1), r["within_n"]))
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                r["world"], r["scenario"], r["planner"], r["success"], fmt(r["length"]),
                "-" if r["relative"] is None else "%+.1f%%" % r["relative"],
                fmt(None if r["first"] is None else 1000.0 * r["first"], 2),
                within, fmt(1000.0 * r["time"], 1), fmt(r["clearance"], 2),
                fmt(r["states"], 0)))
    lines.append("")
    with open(args.out, "w") as f:
        f.write("\n".join(lines))
    print("planner_table: wrote %s (%d runs, and the sampling planners)" % (args.out, total_runs),
          file=sys.stderr)


if __name__ == "__main__":
    main()
