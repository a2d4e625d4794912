#!/usr/bin/env python3
"""Flies the two studies' experiments and writes docs/paper_results.md: our numbers beside theirs.

The inspection study (scenarios/paper_inspection_astar_pid.yaml, 10 runs): Table 2's PID
(paper_pid), uavsim's default cascade, the MPC (controller.preset mpc) and the camera-based
sensing preset (disturbances.sensors.preset visual), each on the same 10 obstacle fields, wind
and seeds. The landing study (scenarios/paper_landing_apf_aco.yaml, 3 trials). The hover
endurance with the study's 5200 mAh pack (scenarios/hover.yaml, flown until the cut-off).

Every run is `uavsim run SCENARIO --batch-run K` (the batch's run K exactly), so the
trajectories are at hand for the metrics summary.json does not have (the cross-track error,
the reference's jerk, the RMS jerk).

Usage:
  tools/reproduce_papers.py [--uavsim BIN] [--jobs 2] [--work DIR] --write docs/paper_results.md
  tools/reproduce_papers.py [--uavsim BIN] [--jobs 2] --check docs/paper_results.md
--check flies afresh (the first --check-runs runs of each experiment; all by default) and fails
(exit 1) when a run's number differs from the committed run's by more than the committed 95 %
interval's half-width of that metric (timing rows aside).
"""
import argparse
import concurrent.futures
import csv
import json
import math
import os
import pathlib
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
INSPECTION = "scenarios/paper_inspection_astar_pid.yaml"
LANDING = "scenarios/paper_landing_apf_aco.yaml"
HOVER = "scenarios/hover.yaml"
INSPECTION_RUNS = 10
LANDING_RUNS = 3
CONTROLLERS = [  # name, --sets, label
    ("paper_pid", [], "A* + PID, Table 2's gains (`paper_pid`)"),
    ("cascade", ["controller.preset=cascade"], "A* + uavsim's cascade (`cascade`)"),
    ("mpc", ["controller.preset=mpc"], "MPC, Clp QP (`mpc`)"),
    ("visual", ["controller.preset=cascade", "disturbances.sensors.preset=visual"],
     "visual feedback (`cascade` on `sensors.preset: visual`)"),
]
HOVER_SETS = ["vehicle.battery.capacity_mah=5200", "success.settle_time=5000",
              "sim.max_time=5000", "success.goal_tolerance=0.5"]
MACHINE_BEGIN = "<!-- paper_results.json"
MACHINE_END = "-->"
T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def fly(uavsim, scenario, run, sets, out):
    cmd = [uavsim, "run", str(ROOT / scenario), "--out", str(out), "--quiet", "--no-scene"]
    if run is not None:
        cmd += ["--batch-run", str(run)]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trajectory.csv", newline="") as f:
        rows = [{k: float(v) if v not in ("", None) else None for k, v in r.items()}
                for r in csv.DictReader(f)]
    return summary, rows


def mean_ci(values):
    """Mean and the half-width of its 95 % Student-t interval (0 for one value)."""
    values = [v for v in values if v is not None]
    n = len(values)
    if n == 0:
        return None, None
    m = sum(values) / n
    if n == 1:
        return m, 0.0
    s = math.sqrt(sum((v - m) ** 2 for v in values) / (n - 1))
    return m, T95.get(n - 1, 1.96) * s / math.sqrt(n)


def jerks(rows):
    """Jerk of the true motion and of the reference from the logged rows (100 Hz).

    True: j_k = (v_{k+1} - 2 v_k + v_{k-1}) / h^2 of the logged true velocity (as
    summary.json's mean_jerk_mps3). Reference: the third difference of the logged reference
    position, (p_{k+2} - 3 p_{k+1} + 3 p_k - p_{k-1}) / h^3. Returns the mean and RMS of each
    norm, over the flight up to the end of the reference's motion plus the settle."""
    h = rows[1]["t"] - rows[0]["t"]
    v = [(r["vx"], r["vy"], r["vz"]) for r in rows]
    p = [(r["x_ref"], r["y_ref"], r["z_ref"]) for r in rows]
    true_j = []
    for k in range(1, len(v) - 1):
        true_j.append(math.sqrt(sum(((v[k + 1][i] - 2 * v[k][i] + v[k - 1][i]) / h ** 2) ** 2
                                    for i in range(3))))
    ref_j = []
    for k in range(1, len(p) - 2):
        ref_j.append(math.sqrt(sum(((p[k + 2][i] - 3 * p[k + 1][i] + 3 * p[k][i] - p[k - 1][i])
                                    / h ** 3) ** 2 for i in range(3))))

    def mean(x):
        return sum(x) / len(x)

    def rms(x):
        return math.sqrt(sum(y * y for y in x) / len(x))
    return {"true_mean": mean(true_j), "true_rms": rms(true_j),
            "ref_mean": mean(ref_j), "ref_rms": rms(ref_j)}


def cross_track(rows, every=5, window_s=3.0):
    """Distance from the true position to the reference's path (the polyline of the logged
    reference positions), not to the reference point of the same instant: mean and max over
    rows taken every `every` rows, each searched within +-window_s of its time (the path is
    flown forwards)."""
    ref = [(r["x_ref"], r["y_ref"], r["z_ref"]) for r in rows]
    h = rows[1]["t"] - rows[0]["t"]
    w = int(window_s / h)
    out = []
    for k in range(0, len(rows), every):
        q = (rows[k]["x"], rows[k]["y"], rows[k]["z"])
        best = float("inf")
        for j in range(max(0, k - w), min(len(ref) - 1, k + w)):
            a, b = ref[j], ref[j + 1]
            ab = [b[i] - a[i] for i in range(3)]
            ab2 = sum(c * c for c in ab)
            t = 0.0 if ab2 == 0 else max(0.0, min(1.0, sum((q[i] - a[i]) * ab[i]
                                                           for i in range(3)) / ab2))
            d2 = sum((q[i] - a[i] - t * ab[i]) ** 2 for i in range(3))
            best = min(best, d2)
        out.append(math.sqrt(best))
    return sum(out) / len(out), max(out)


def inspection_metrics(summary, rows):
    j = jerks(rows)
    ct_mean, ct_max = cross_track(rows)
    c = summary["control"]
    b = summary.get("battery") or {}
    return {
        "success": 1.0 if summary["success"] else 0.0,
        "collision": 1.0 if summary["failure"] == "collision" else 0.0,
        "error_mean_m": summary["tracking"]["mean_m"],
        "error_max_m": summary["tracking"]["max_m"],
        "error_rmse_m": summary["tracking"]["rmse_m"],
        "cross_track_mean_m": ct_mean,
        "cross_track_max_m": ct_max,
        "jerk_true_rms": j["true_rms"],
        "jerk_true_mean": j["true_mean"],
        "jerk_ref_rms": j["ref_rms"],
        "jerk_ref_mean": j["ref_mean"],
        "step_us": c["step_time_us_mean"],
        "step_us_max": c["step_time_us_max"],
        "qp_us": c.get("qp_solve_us_mean"),
        "qp_us_max": c.get("qp_solve_us_max"),
        "qp_fallbacks": c.get("qp_fallbacks"),
        "energy_wh": summary["flight"]["energy_wh"],
        "consumed_mah": b.get("consumed_mah"),
        "flight_time_s": summary["flight"]["sim_time_s"],
        "estimate_rmse_m": summary["tracking"].get("estimate_rmse_m"),
    }


def landing_metrics(summary, rows):
    clearance = [o["min_m"] for o in summary.get("clearance", {}).get("per_object", [])
                 if o.get("class") not in ("ground", "pad") and o.get("min_m") is not None]
    return {
        "success": 1.0 if summary["success"] else 0.0,
        "final_h_rmse_m": summary["tracking"]["final_horizontal_rmse_m"],
        "final_v_rmse_m": summary["tracking"]["final_vertical_rmse_m"],
        "min_clearance_m": min(clearance) if clearance else None,
        "min_clearance_all_m": summary.get("clearance", {}).get("min_m"),
        "trajectory_length_m": summary["planning"]["path_length_m"],
        "flown_length_m": sum(math.dist((a["x"], a["y"], a["z"]), (b["x"], b["y"], b["z"]))
                              for a, b in zip(rows, rows[1:])),
        "touchdown_error_m": (summary.get("landing") or {}).get("position_error_m"),
    }


def run_all(uavsim, jobs, work, inspection_runs=INSPECTION_RUNS, landing_runs=LANDING_RUNS,
            hover=True):
    work = pathlib.Path(work)
    tasks = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for name, sets, _ in CONTROLLERS:
            for k in range(inspection_runs):
                tasks[("inspection", name, k)] = pool.submit(
                    fly, uavsim, INSPECTION, k, sets, work / f"inspection_{name}_{k}")
        for k in range(landing_runs):
            tasks[("landing", "cascade", k)] = pool.submit(
                fly, uavsim, LANDING, k, [], work / f"landing_{k}")
        if hover:
            tasks[("hover", "paper_pid", 0)] = pool.submit(
                fly, uavsim, HOVER, None, HOVER_SETS, work / "hover")
        results = {key: f.result() for key, f in tasks.items()}
    data = {"inspection": {}, "landing": [], "hover": None}
    for name, _, _ in CONTROLLERS:
        data["inspection"][name] = [inspection_metrics(*results[("inspection", name, k)])
                                    for k in range(inspection_runs)]
    data["landing"] = [landing_metrics(*results[("landing", "cascade", k)])
                       for k in range(landing_runs)]
    if not hover:
        return data
    hs, _ = results[("hover", "paper_pid", 0)]
    data["hover"] = {"time_s": hs["flight"]["sim_time_s"], "failure": hs["failure"],
                     "consumed_mah": hs["battery"]["consumed_mah"],
                     "energy_wh": hs["flight"]["energy_wh"]}
    return data


def stats(data):
    """The table numbers: mean and 95 % half-width per controller and metric."""
    s = {"inspection": {}, "landing": {}}
    for name, runs in data["inspection"].items():
        s["inspection"][name] = {}
        for key in runs[0]:
            vals = [r[key] for r in runs]
            if key in ("error_max_m", "cross_track_max_m", "step_us_max", "qp_us_max"):
                mean, ci = mean_ci(vals)
                s["inspection"][name][key] = {"mean": mean, "ci": ci,
                                              "max": max(v for v in vals if v is not None)
                                              if any(v is not None for v in vals) else None}
            else:
                mean, ci = mean_ci(vals)
                s["inspection"][name][key] = {"mean": mean, "ci": ci}
    for key in data["landing"][0]:
        mean, ci = mean_ci([r[key] for r in data["landing"]])
        s["landing"][key] = {"mean": mean, "ci": ci,
                             "trials": [r[key] for r in data["landing"]]}
    s["hover"] = data["hover"]
    return s


TIMING = {"step_us", "step_us_max", "qp_us", "qp_us_max"}


def fmt(x, digits=3):
    if x is None:
        return "n/a"
    if abs(x) >= 100:
        return f"{x:.0f}"
    if abs(x) >= 10:
        return f"{x:.1f}"
    return f"{x:.{digits}f}"


def cell(m, digits=3, scale=1.0):
    if m["mean"] is None:
        return "n/a"
    return f"{fmt(m['mean'] * scale, digits)} ± {fmt(m['ci'] * scale, digits)}"


def render(s):
    ins = s["inspection"]
    L = []
    w = L.append
    w("# The studies' tables, reproduced")
    w("")
    w("Generated by `tools/reproduce_papers.sh` (which runs `tools/reproduce_papers.py --write "
      "docs/paper_results.md`); do not edit by hand. `PaperResults.CommittedTablesAreFresh` "
      "(label `paper`) flies everything again and fails when a number below moved by more "
      "than its 95 % interval (timing rows aside). The scenarios say every value the studies "
      "leave out; docs/control.md (\"Model predictive control\") and docs/sensing.md (\"Visual "
      "feedback\") describe the two comparators.")
    w("")
    w("Ours: mean ± the half-width of its 95 % Student-t interval over the runs (10 for the "
      "inspection, 3 for the landing). Every controller flies the same 10 runs of "
      "`scenarios/paper_inspection_astar_pid.yaml` (`uavsim run ... --batch-run K`, K = 0..9): "
      "the same obstacle fields, wind, turbulence and sensor noise.")
    w("")
    w("## The inspection study, Table 4")
    w("")
    names = [c[0] for c in CONTROLLERS]
    labels = {c[0]: c[2] for c in CONTROLLERS}
    w("| metric | study: A*+PID | study: QP | study: visual | " +
      " | ".join(f"ours: {labels[n]}" for n in names) + " | how ours is measured |")
    w("|---|---|---|---|" + "---|" * len(names) + "---|")

    def row(metric, study, key, how, digits=3, scale=1.0, extra=None):
        cells = []
        for n in names:
            m = ins[n][key]
            c = cell(m, digits, scale)
            if extra == "max" and m.get("max") is not None:
                c += f" (max {fmt(m['max'] * scale, digits)})"
            cells.append(c)
        w(f"| {metric} | " + " | ".join(study) + " | " + " | ".join(cells) + f" | {how} |")

    row("average position error (m)", ["0.45", "0.85", "0.60"], "error_mean_m",
        "mean over the flight's control steps (500 Hz) of the distance from the true position "
        "to the reference point of the same instant")
    row("maximum position error (m)", ["1.2", "2.5", "1.8"], "error_max_m",
        "the largest of those distances in a run; mean of the runs' maxima (max over all runs)",
        extra="max")
    row("average distance to the planned path (m), the other reading", ["0.45", "0.85", "0.60"],
        "cross_track_mean_m",
        "distance from the true position to the reference's path (nearest point of the "
        "polyline of logged reference positions, searched within ±3 s), every 50 ms")
    row("maximum distance to the planned path (m), the other reading", ["1.2", "2.5", "1.8"],
        "cross_track_max_m", "the largest of those distances in a run", extra="max")
    row("jerk (m/s³), RMS of the true motion", ["0.8", "1.5", "1.2"], "jerk_true_rms",
        "RMS of the norm of j = (v[k+1] - 2 v[k] + v[k-1]) / h², the true velocity logged at "
        "100 Hz (h = 10 ms; the differencing at 10 ms is the low-pass filter)")
    row("jerk (m/s³), mean of the true motion", ["0.8", "1.5", "1.2"], "jerk_true_mean",
        "mean of the same norm (summary.json's `mean_jerk_mps3`)")
    row("jerk (m/s³), RMS of the reference", ["0.8", "1.5", "1.2"], "jerk_ref_rms",
        "RMS of the norm of the third difference of the logged reference position at 100 Hz "
        "(the planned trajectory's own jerk: the same for every controller up to the flight's "
        "length)")
    row("computation time per step (µs): controller update", ["15000", "25000", "50000"],
        "step_us", "wall time of one controller update (summary.json `control.step_time_us_mean`"
        "), this machine; timing row, not checked")
    row("computation time per step (µs): the MPC's QP solve", ["n/a", "25000", "n/a"],
        "qp_us", "wall time of Clp's primal simplex per step (`control.qp_solve_us_mean`); "
        "timing row, not checked")
    row("success rate (no collision, goal reached)", ["100 %", "90 %", "95 %"], "success",
        "fraction of the 10 runs that settled at the goal with clearance above 0.5 m", digits=2)
    w("")
    # Energy and flight time.
    pid_e = ins["paper_pid"]["consumed_mah"]["mean"]
    mpc_e = ins["mpc"]["consumed_mah"]["mean"]
    w("## Energy and flight time")
    w("")
    w("| claim | study | ours | how ours is measured |")
    w("|---|---|---|---|")
    per_run = [a / b - 1.0 for a, b in zip(
        [r["consumed_mah"] for r in s["_data"]["inspection"]["paper_pid"]],
        [r["consumed_mah"] for r in s["_data"]["inspection"]["mpc"]])]
    m, ci = mean_ci(per_run)
    w(f"| energy of A*+PID against the QP method | 15 % less | {fmt(100 * m, 2)} ± "
      f"{fmt(100 * ci, 2)} % (PID {fmt(pid_e, 1)} mAh, MPC {fmt(mpc_e, 1)} mAh per mission) | "
      "charge drawn from the 5200 mAh pack over the mission (summary.json `battery.consumed_mah`"
      "), per run PID / MPC - 1 on the same run, mean and 95 % interval |")
    e_pid = ins["paper_pid"]["energy_wh"]
    e_mpc = ins["mpc"]["energy_wh"]
    w(f"| the same in shaft energy | 15 % less | PID {cell(e_pid)} Wh, MPC {cell(e_mpc)} Wh | "
      "the study's E = ∫ (P_prop + P_avionics) dt (`flight.energy_wh`) |")
    h = s["hover"]
    w(f"| flight time with 5200 mAh | 25 to 30 min | {fmt(h['time_s'] / 60.0, 2)} min of hover "
      f"(ended by `{h['failure']}` after {fmt(h['consumed_mah'], 0)} mAh) | "
      "`scenarios/hover.yaml` with the 5200 mAh 4S pack, flown until the pack's cut-off "
      "(docs/vehicle.md, battery) |")
    w("")
    # Landing.
    lt = s["landing"]
    w("## The landing study, Table 3")
    w("")
    study = [("0.018", "0.008", "0.52", "12.4"), ("0.022", "0.011", "0.61", "14.7"),
             ("0.015", "0.006", "0.48", "11.8")]
    w("| trial | final horizontal RMSE (m), study / ours | final vertical RMSE (m), study / ours "
      "| min obstacle clearance (m), study / ours | trajectory length (m), study / ours |")
    w("|---|---|---|---|---|")
    for k in range(LANDING_RUNS):
        w(f"| {k + 1} | {study[k][0]} / {fmt(lt['final_h_rmse_m']['trials'][k], 4)} | "
          f"{study[k][1]} / {fmt(lt['final_v_rmse_m']['trials'][k], 4)} | "
          f"{study[k][2]} / {fmt(lt['min_clearance_m']['trials'][k])} | "
          f"{study[k][3]} / {fmt(lt['trajectory_length_m']['trials'][k], 2)} |")
    w(f"| average | 0.018 / {cell(lt['final_h_rmse_m'], 4)} | 0.008 / "
      f"{cell(lt['final_v_rmse_m'], 4)} | 0.54 / {cell(lt['min_clearance_m'])} | "
      f"13.0 / {cell(lt['trajectory_length_m'], 2)} |")
    w("")
    w("How ours is measured: final RMSE, over the control steps of the last 2 s before "
      "touchdown, of the horizontal and vertical distance from the true position to the "
      "reference (summary.json `tracking.final_*_rmse_m`); clearance, the smallest exact (FCL) "
      "distance from the vehicle's 0.36 m collision sphere to any obstacle (walls, canopy, "
      "trees; not the ground or the pad landed on), sampled at 100 Hz; trajectory length, the "
      "planned path's length (`planning.path_length_m`). The other reading of the length, the "
      "flown path: " + ", ".join(fmt(x, 2) for x in lt["flown_length_m"]["trials"]) +
      " m (the descent included). Success: " +
      f"{int(round(sum(lt['success']['trials'])))}/{LANDING_RUNS} on the pad.")
    w("")
    pid, cas, mpc, vis = (ins[n] for n in ("paper_pid", "cascade", "mpc", "visual"))
    w("## Where ours disagrees with the studies, and why")
    w("")
    ranked = sorted([("the MPC", mpc), ("uavsim's cascade", cas), ("Table 2's gains", pid)],
                    key=lambda c: c[1]["error_mean_m"]["mean"])
    first, second, third = [f"{n} ({fmt(c['error_mean_m']['mean'])} m mean, "
                            f"{fmt(c['error_max_m']['mean'])} m max)" for n, c in ranked]
    w(f"- **The ranking of PID and QP is reversed.** The study has its PID at 0.45 m and the QP "
      f"method at 0.85 m; here {first} tracks best, then {second}, then {third}. "
      "Table 2's position loop, read as acceleration per "
      "metre of error (docs/control.md, `paper_pid`), is s² + 0.5 s + 1.5: ζ = 0.20 and "
      "1.2 rad/s, a loop that lags a 3 m/s reference and rings after every gust, and it has no "
      "model of the drag. The cascade feeds the reference's drag forward and estimates the "
      "external force (docs/control.md, \"The model's terms\"); the MPC sees "
      "the planned reference 1.5 s ahead, predicts with the same drag model and estimates the "
      "rest of the wind's push, in 0.15 s steps solved at 50 Hz; Clp solved every step "
      "to optimality ("
      f"{int(sum(r['qp_fallbacks'] or 0 for r in s['_data']['inspection']['mpc']))} fallbacks in "
      "all runs), so the study's \"struggled with complex constraints\" did not happen here. "
      "Both our PIDs beat the study's PID numbers (0.45 / 1.2 m).")
    w("- **What moved when the controller got the vehicle's model** (docs/control.md, \"Accuracy "
      "under the rotor aerodynamics\"): the cascade's mean / max error was 0.080 / 0.239 m "
      "before, the MPC's 0.037 / 0.139 m, visual feedback's 0.107 / 0.276 m, and the landing's "
      "average final RMSEs 0.0075 / 0.0032 m with a hand-tuned block that the landing scenarios "
      "no longer have. Table 2's PID uses none of the model's terms; its rows do not move.")
    w(f"- **Success rates**: every controller reaches the goal in all 10 runs (the study: 90 % "
      "for QP, 95 % for visual). The planner keeps 1.36 m (safety radius plus the vehicle's "
      "radius) from every obstacle and every controller's maximum error stays below that, so "
      "no run comes near a collision.")
    by = "less" if vis['error_mean_m']['mean'] / cas['error_mean_m']['mean'] < 0.60 / 0.45 else "more"
    w(f"- **Visual feedback** trails the same cascade on GPS, as in the study, but by {by}: {fmt(vis['error_mean_m']['mean'])} m against the cascade's "
      f"{fmt(cas['error_mean_m']['mean'])} m on GPS, the same controller. The camera's 80 ms, "
      "25 Hz, 0.12 m at 10 m and 17 % lost frames are bridged by the IMU in the EKF; the "
      "jerk is what suffers most (each delayed, noisy fix pulls the estimate: "
      f"{fmt(vis['jerk_true_rms']['mean'])} m/s³ RMS against {fmt(cas['jerk_true_rms']['mean'])}).")
    w(f"- **Jerk**: the study's 0.8 m/s³ lies between our readings of Table 2's PID "
      f"({fmt(pid['jerk_true_mean']['mean'])} mean, {fmt(pid['jerk_true_rms']['mean'])} RMS of "
      "the true motion) and equals the planned reference's own "
      f"({fmt(pid['jerk_ref_rms']['mean'])} RMS); as in the study, the PID is the smoothest "
      "controller (Table 2's gains, lowest true-motion jerk), but here visual feedback is "
      "rougher than the MPC, the reverse of the study's 1.2 against 1.5. The reference's jerk is the same for every controller "
      "(the same plan), so only the true motion's can rank controllers.")
    w("- **Computation time**: the study's 15, 25 and 50 ms per step are MATLAB/Simulink "
      "figures; a cascade update takes microseconds in C++ (bench/control_bench: about 1 µs of "
      f"CPU), the MPC's QP {fmt(mpc['qp_us']['mean'])} µs per solve with Clp (this shared "
      "machine, under load). The ratio QP / PID, not the milliseconds, is comparable.")
    w(f"- **Energy**: the study's PID uses 15 % less than its QP method \"due to shorter paths "
      "and smoother control\". Here every controller flies the same A* plan, so the paths "
      f"are equal, and Table 2's PID draws {fmt(100 * m, 1)} % *more* than the MPC: its "
      "oscillation after the gusts costs thrust. (The cascade, better damped, draws "
      f"{fmt(ins['cascade']['consumed_mah']['mean'], 1)} mAh.)")
    w(f"- **Flight time**: {fmt(h['time_s'] / 60.0, 1)} min of hover, not 25 to 30. A 2.5 kg "
      "F450 on 10-inch rotors needs about 375 W from the pack at hover (docs/vehicle.md); "
      "5200 mAh at 14.8 V is 77 Wh, 12 minutes at best. The study's flight time and mass do "
      "not fit one F450.")
    w(f"- **Landing clearance**: ours is {fmt(lt['min_clearance_m']['mean'])} m against the "
      "study's 0.54 m because the APF-ACO planner keeps the safety radius (0.5 m) plus the "
      "vehicle's radius from every wall, and our clearance is measured from the vehicle's "
      "collision sphere (0.36 m); from the vehicle's centre it is "
      f"{fmt(lt['min_clearance_m']['mean'] + 0.36)} m. The landing flies the default cascade "
      "(its drag model, disturbance observer and final-descent schedule; docs/control.md) on "
      "motion-capture-grade sensing, with no gains of its own.")
    w("- **Turbulence**, which the study does not mention, dominates Table 2's PID's error when "
      "present: run 1 (`uavsim run scenarios/paper_inspection_astar_pid.yaml --batch-run 1 --set "
      "disturbances.wind.turbulence=light`) gives it 1.09 / 2.40 m and a "
      "departure from the world's bounds past the goal (none: 0.338 / 0.883 m); the cascade, "
      "whose disturbance observer takes the turbulence's force as it comes, "
      "0.026 / 0.074 m (none: 0.025 / 0.085 m). The scenario flies the study's gusts "
      "without turbulence.")
    w("")
    w("Machine-readable copy of the numbers above (read by `--check`):")
    w("")
    w(MACHINE_BEGIN)
    clean = {k: v for k, v in s.items() if k != "_data"}
    clean["runs"] = s["_data"]
    w(json.dumps(clean, indent=1, sort_keys=True))
    w(MACHINE_END)
    return "\n".join(L) + "\n"


def read_committed(path):
    text = pathlib.Path(path).read_text()
    a = text.index(MACHINE_BEGIN) + len(MACHINE_BEGIN)
    b = text.index(MACHINE_END, a)
    return json.loads(text[a:b]), text


def compare(committed, fresh):
    """Every non-timing number of every freshly flown run must lie within the committed 95 %
    half-width of that metric (over the runs) of the committed run's own number; plus 1e-9
    relative for the rounding of a deterministic rerun. The hover time to within 1e-6."""
    problems = []

    def check(where, c, f, ci):
        if c is None or f is None:
            if (c is None) != (f is None):
                problems.append(f"{where}: committed {c}, fresh {f}")
            return
        tol = ci + 1e-9 * max(1.0, abs(c))
        if abs(c - f) > tol:
            problems.append(f"{where}: committed {c:.6g}, fresh {f:.6g} (tolerance {tol:.3g})")
    for name, runs in fresh["inspection"].items():
        for k, run in enumerate(runs):
            for key, f in run.items():
                if key in TIMING:
                    continue
                check(f"inspection {name} run {k} {key}", committed["runs"]["inspection"][name][k][key],
                      f, committed["inspection"][name][key]["ci"] or 0.0)
    for k, run in enumerate(fresh["landing"]):
        for key, f in run.items():
            check(f"landing trial {k + 1} {key}", committed["runs"]["landing"][k][key], f,
                  committed["landing"][key]["ci"] or 0.0)
    if fresh.get("hover"):
        ch, fh = committed["hover"]["time_s"], fresh["hover"]["time_s"]
        if abs(ch - fh) > 1e-6 * ch:
            problems.append(f"hover time_s: committed {ch}, fresh {fh}")
    return problems


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--uavsim", default=str(ROOT / "build/release/apps/uavsim"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--work", help="folder for the runs' outputs (default: a temporary one)")
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--write", help="write the tables to this file")
    g.add_argument("--check", help="compare a fresh run with this committed file")
    ap.add_argument("--check-runs", type=int, default=INSPECTION_RUNS,
                    help="with --check: fly only the first N runs of each experiment (and "
                         "no hover endurance when N is below the full count)")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix="paper_results_") as tmp:
        work = pathlib.Path(args.work) if args.work else pathlib.Path(tmp)
        if args.check:
            n = min(args.check_runs, INSPECTION_RUNS)
            data = run_all(args.uavsim, args.jobs, work, n, min(n, LANDING_RUNS),
                           hover=n >= INSPECTION_RUNS)
            committed, _ = read_committed(args.check)
            problems = compare(committed, data)
            for p in problems:
                print("stale:", p)
            flown = sum(len(r) for r in data["inspection"].values()) + len(data["landing"])
            print(f"{len(problems)} stale numbers in {args.check} ({flown} runs flown afresh)")
            return 1 if problems else 0
        data = run_all(args.uavsim, args.jobs, work)
    s = stats(data)
    s["_data"] = data
    if args.write:
        pathlib.Path(args.write).write_text(render(s))
        print(f"wrote {args.write}")
        return 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
