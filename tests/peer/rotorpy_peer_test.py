#!/usr/bin/env python3
"""Cross-check of uavsim's rigid body, body drag and rotor aerodynamics against RotorPy.

Usage: rotorpy_peer_test.py UAVSIM_BINARY SOURCE_DIR ROTORPY_DIR [--work DIR]

Flies short closed-loop flights in wind with `uavsim run` (vehicle.aero.model full, rotor
inertia 0: RotorPy has none) and sim.detail_log on, for two vehicles: the f450 (its parameters
written out below for both simulators) and the hummingbird preset, which is RotorPy's own
hummingbird_params.py (RotorPy is given that file's quad_params), then replays each 0.5 s window through
RotorPy's Multirotor (ROTORPY_DIR/rotorpy/vehicles/multirotor.py, unmodified) from the logged
state at the window's start: the logged rotor speeds are held over each physics step (command
equal to the speed, so RotorPy's single motor lag does nothing) with the logged wind. Both
sides are configured from the one parameter set. Asserts per window: position within
2 mm and attitude within 0.1 degrees. Exit 0 pass, 1 fail, 77 skip (no NumPy or SciPy).
"""
import argparse
import csv
import math
import pathlib
import subprocess
import sys
import tempfile

try:
    import numpy as np
except ImportError:
    print("skip: python3-numpy is not installed")
    sys.exit(77)
try:
    import scipy  # noqa: F401  (RotorPy integrates with scipy.integrate)
except ImportError:
    print("skip: python3-scipy is not installed")
    sys.exit(77)

G = 9.80665  # uavsim's standard gravity; RotorPy hard-codes 9.81
WINDOW_S = 0.5
MAX_POSITION_M = 2e-3
MAX_ANGLE_DEG = 0.1

# The f450 preset, written out so that both simulators get the same numbers.
VEHICLE = {
    "mass": 2.5, "arm_length": 0.225, "inertia": [0.0152, 0.0152, 0.0270],
    "kf": 1.25e-5, "km": 2.0e-7, "drag": [0.10, 0.10, 0.15],
    "rotor_drag": 2.44e-4, "induced_inflow": 4.75e-4, "translational_lift": 5.47e-3,
    "flapping": 7.3e-6,
}

# Short flights in wind: a goto through a gust, and a hover in turbulent wind with a yaw turn.
FLIGHTS = {
    "goto_gust": """
scenario:
  name: peer_goto_gust
  world: {world}
  vehicle: {vehicle}
  mission: {{type: goto, start: [20, 20, 10], goal: [32, 26, 13]}}
  planner: {{type: straight}}
  trajectory: {{max_speed: 4.0, max_accel: 2.5}}
  disturbances:
    wind: {{mean: [3.0, -1.5, 0.3], gusts: [{{start: 2, duration: 1.5, amplitude: [2, 1, 0]}}]}}
  sim: {{max_time: 6, seed: 3, detail_log: true}}
""",
    "turbulent_hover": """
scenario:
  name: peer_turbulent_hover
  world: {world}
  vehicle: {vehicle}
  mission: {{type: goto, start: [50, 50, 12], goal: [50, 50, 12]}}
  planner: {{type: straight}}
  disturbances:
    wind: {{mean: [5.0, 2.0, 0.0], turbulence: moderate}}
  sim: {{max_time: 4, seed: 7, detail_log: true}}
""",
}


def vehicle_yaml():
    """The scenario's vehicle block: VEHICLE, rotor inertia 0 (RotorPy has none), full aero."""
    v = VEHICLE
    aero = ", ".join(f"{k}: {v[k]!r}" for k in
                     ("rotor_drag", "induced_inflow", "translational_lift", "flapping"))
    return (f"{{preset: f450, mass: {v['mass']!r}, arm_length: {v['arm_length']!r}, "
            f"inertia: {v['inertia']!r}, kf: {v['kf']!r}, km: {v['km']!r}, "
            f"drag: {v['drag']!r}, rotor_inertia: 0, aero: {{model: full, {aero}}}}}")


def uavsim_rotor_layout(arm_length):
    """RotorPy's rotor_pos and rotor_directions for uavsim's rotor order and spins."""
    d = arm_length / math.sqrt(2.0)
    return {
        # uavsim's rotor k: front-left, rear-left, rear-right, front-right (FLU body axes).
        "rotor_pos": {"r1": np.array([d, d, 0.0]), "r2": np.array([-d, d, 0.0]),
                      "r3": np.array([-d, -d, 0.0]), "r4": np.array([d, -d, 0.0])},
        # RotorPy's yaw moment is +dir km w^2; uavsim's is -spin km w^2 (spin +1 for 0 and 2).
        "rotor_directions": np.array([-1, 1, -1, 1]),
    }


def multirotor(params):
    from rotorpy.vehicles.multirotor import Multirotor
    m = Multirotor(params, aero=True, integrator_kwargs={"method": "RK45", "rtol": 1e-9,
                                                          "atol": 1e-12})
    m.g = G
    m.weight = np.array([0.0, 0.0, -m.mass * G])
    return m


def hummingbird_vehicle(rotorpy_dir):
    """RotorPy's hummingbird_params.py as it stands, in uavsim's rotor order and spins.

    The file's rotors are the same four positions (arm 0.17 m on the diagonals); the real
    Hummingbird spins its front-left rotor the other way, a mirror image that changes nothing
    here (no flapping, no rotor inertia): each rotor's yaw torque is the one uavsim applies."""
    sys.path.insert(0, str(rotorpy_dir))
    from rotorpy.vehicles.hummingbird_params import d, quad_params
    params = dict(quad_params)
    params.update(uavsim_rotor_layout(d))
    params["rotor_speed_max"] = 1e5  # commands equal the logged speeds
    return multirotor(params)


def rotorpy_vehicle(rotorpy_dir):
    sys.path.insert(0, str(rotorpy_dir))
    v = VEHICLE
    d = v["arm_length"] / math.sqrt(2.0)
    params = {
        "mass": v["mass"], "Ixx": v["inertia"][0], "Iyy": v["inertia"][1],
        "Izz": v["inertia"][2], "Ixy": 0.0, "Ixz": 0.0, "Iyz": 0.0,
        "c_Dx": v["drag"][0], "c_Dy": v["drag"][1], "c_Dz": v["drag"][2],
        "num_rotors": 4,
        **uavsim_rotor_layout(v["arm_length"]),
        "k_eta": v["kf"], "k_m": v["km"],
        "k_d": v["rotor_drag"], "k_z": v["induced_inflow"], "k_h": v["translational_lift"],
        # RotorPy's flapping moment is -k_flap w (v x e_z); uavsim's is -k_flap w (e_z x v).
        "k_flap": -v["flapping"],
        "tau_m": 0.03, "rotor_speed_min": 0.0, "rotor_speed_max": 1e5,
    }
    return multirotor(params)


def read_detail(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = lambda names: np.array([[float(r[n]) for n in names] for r in rows])
    return {
        "t": cols(["t"])[:, 0], "p": cols(["x", "y", "z"]), "v": cols(["vx", "vy", "vz"]),
        "q": cols(["qx", "qy", "qz", "qw"]), "w": cols(["wx", "wy", "wz"]),
        "rotor": cols([f"rotor_{k}" for k in range(1, 5)]),
        "factor": cols([f"thrust_factor_{k}" for k in range(1, 5)]),
        "wind": cols(["wind_x", "wind_y", "wind_z"]),
    }


def angle_deg(q1, q2):
    dot = abs(float(np.dot(q1 / np.linalg.norm(q1), q2 / np.linalg.norm(q2))))
    return math.degrees(2.0 * math.acos(min(1.0, dot)))


def replay(m, log, n0, steps, dt):
    state = {"x": log["p"][n0].copy(), "v": log["v"][n0].copy(), "q": log["q"][n0].copy(),
             "w": log["w"][n0].copy(), "wind": log["wind"][n0].copy(),
             "rotor_speeds": log["rotor"][n0].copy()}
    for n in range(n0, n0 + steps):
        state["wind"] = log["wind"][n].copy()
        state["rotor_speeds"] = log["rotor"][n].copy()
        state = m.step(state, {"cmd_motor_speeds": log["rotor"][n].copy()}, dt)
    return state


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("uavsim")
    parser.add_argument("source_dir")
    parser.add_argument("rotorpy_dir")
    parser.add_argument("--work")
    args = parser.parse_args()
    rotorpy_dir = pathlib.Path(args.rotorpy_dir)
    if not (rotorpy_dir / "rotorpy" / "vehicles" / "multirotor.py").is_file():
        print(f"skip: no RotorPy at {rotorpy_dir}")
        return 77
    # The hummingbird preset needs no override: it is RotorPy's file, rotor inertia 0 included.
    vehicles = {"f450": (vehicle_yaml(), rotorpy_vehicle(rotorpy_dir)),
                "hummingbird": ("{preset: hummingbird}", hummingbird_vehicle(rotorpy_dir))}
    world = pathlib.Path(args.source_dir).resolve() / "worlds" / "open_field.yaml"
    work = pathlib.Path(args.work or tempfile.mkdtemp(prefix="rotorpy_peer_"))
    work.mkdir(parents=True, exist_ok=True)
    failures = 0
    worst_p, worst_a = 0.0, 0.0
    per_vehicle = {v: [0.0, 0.0] for v in vehicles}
    print(f"{'flight':<28} {'window':>12} {'|dp| mm':>9} {'angle deg':>10} {'airspeed':>9}")
    runs = [(f"{vehicle}_{flight}", text, block, m)
            for vehicle, (block, m) in vehicles.items() for flight, text in FLIGHTS.items()]
    for name, text, block, m in runs:
        scenario = work / f"{name}.yaml"
        scenario.write_text(text.format(world=world, vehicle=block))
        out = work / name
        cmd = [args.uavsim, "run", str(scenario), "--out", str(out), "--quiet"]
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            print(f"{name}: uavsim exited {proc.returncode}: {proc.stderr.strip()}")
            return 1
        log = read_detail(out / "detail.csv")
        if np.any(np.abs(log["factor"] - 1.0) > 0.0):
            print(f"{name}: the ground effect acted; RotorPy has none (fly higher)")
            return 1
        dt = float(log["t"][1] - log["t"][0])
        steps = int(round(WINDOW_S / dt))
        for n0 in range(0, len(log["t"]) - steps, steps):
            s = replay(m, log, n0, steps, dt)
            n1 = n0 + steps
            dp_m = float(np.linalg.norm(s["x"] - log["p"][n1]))
            da_deg = angle_deg(s["q"], log["q"][n1])
            airspeed = float(np.max(np.linalg.norm(log["v"][n0:n1] - log["wind"][n0:n1], axis=1)))
            bad = dp_m > MAX_POSITION_M or da_deg > MAX_ANGLE_DEG
            failures += bad
            worst_p, worst_a = max(worst_p, dp_m), max(worst_a, da_deg)
            w = per_vehicle[name.split("_")[0]]
            w[0], w[1] = max(w[0], dp_m), max(w[1], da_deg)
            print(f"{name:<28} {log['t'][n0]:5.2f}-{log['t'][n1]:5.2f} {1e3 * dp_m:9.4f} "
                  f"{da_deg:10.5f} {airspeed:7.2f} m/s{'  FAIL' if bad else ''}")
    for vehicle, (p_m, a_deg) in per_vehicle.items():
        print(f"worst {vehicle}: {1e3 * p_m:.4f} mm, {a_deg:.5f} deg")
    print(f"worst: {1e3 * worst_p:.4f} mm, {worst_a:.5f} deg "
          f"(limits {1e3 * MAX_POSITION_M} mm, {MAX_ANGLE_DEG} deg)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
