"""The Python module against the command line and the file's validation (pytest, label python).

Run by CTest with PYTHONPATH at the build's python/ folder and UAVSIM_BINARY, UAVSIM_SOURCE_DIR,
UAVSIM_BUILD_DIR set; or by hand: PYTHONPATH=build/release/python python3 -m pytest tests/python
"""
import ast
import csv
import json
import os
import pathlib
import pickle
import re
import subprocess
import time

import numpy as np
import pandas as pd
import pytest

import uavsim

ROOT = pathlib.Path(os.environ.get("UAVSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("UAVSIM_BINARY", str(ROOT / "build/release/apps/uavsim"))
HOVER = str(ROOT / "scenarios/hover.yaml")
GOTO = str(ROOT / "scenarios/goto_straight.yaml")
FOREST = str(ROOT / "scenarios/batch_forest.yaml")
# Gymnasium 1.4.0, verbatim, beside the checkout (../shared/external/gymnasium/README.md).
GYMNASIUM = str(ROOT.parent / "shared/external/gymnasium")


def cli_run(scenario, out, *args):
    subprocess.run([BINARY, "run", scenario, "--out", str(out), "--quiet", *args], check=True,
                   capture_output=True)
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.reader(f))
    return json.loads((out / "summary.json").read_text()), rows


def strip_timing(summary):
    for section, key in (("planning", "time_ms"), ("flight", "wall_time_s"),
                         ("flight", "real_time_factor"), ("control", "step_time_us_mean"),
                         ("control", "step_time_us_max")):
        summary[section].pop(key)
    return summary


def test_version_is_the_builds():
    assert uavsim.__version__.startswith("0.")
    out = subprocess.run([BINARY, "--version"], capture_output=True, text=True, check=True).stdout
    assert uavsim.__version__ in out and uavsim.git_commit in out


def test_a_scenario_reads_and_changes_like_the_file():
    s = uavsim.load_scenario(GOTO, set={"trajectory.max_speed": 5, "sim.seed": 4})
    assert s.max_speed_mps == 5.0 and s.seed == 4
    assert s.sets == {"trajectory.max_speed": "5", "sim.seed": "4"}
    s.max_speed_mps = 2.5
    assert s.max_speed_mps == 2.5
    with pytest.raises(uavsim.LoadError, match=r"--set sim.max_time=-1.*scenario.sim.max_time"):
        s.set("sim.max_time", -1)
    assert s.max_time_s > 0  # a refused value leaves the scenario as it was
    with pytest.raises(uavsim.LoadError, match="did you mean 'seed'"):
        s.set("sim.sed", 3)
    with pytest.raises(uavsim.LoadError, match="file not found"):
        uavsim.load_scenario(str(ROOT / "scenarios/no_such.yaml"))
    # The file system would stop at a NUL and read the file named before it.
    with pytest.raises(uavsim.LoadError, match="a path cannot hold a NUL character"):
        uavsim.load_scenario(GOTO + "\x00junk")


def test_batch_takes_the_command_lines_limits():
    s = uavsim.load_scenario(FOREST)
    for runs in (0, 10_000_001, 2**63 - 1):
        with pytest.raises(uavsim.LoadError, match="runs must be 1 to 10000000"):
            uavsim.batch(s, runs=runs)
    with pytest.raises(uavsim.LoadError, match="jobs must be 0"):
        uavsim.batch(s, runs=2, jobs=-1)


def test_run_gives_the_command_lines_numbers(tmp_path):
    s = uavsim.load_scenario(GOTO, set={"sim.seed": 3})
    result = uavsim.run(s)
    cli_summary, rows = cli_run(GOTO, tmp_path / "cli", "--seed", "3")
    assert strip_timing(result.summary) == strip_timing(cli_summary)
    trajectory = result.trajectory
    header, data = rows[0], rows[1:]
    assert list(trajectory)[:len(header)] == header  # the CSV's columns first, in its order
    assert len(trajectory["t"]) == len(data)
    # The CSV holds 10 significant digits; the arrays the doubles themselves.
    for i, name in enumerate(header):
        column = np.array([float(r[i]) if r[i] else np.nan for r in data])
        np.testing.assert_allclose(trajectory[name], column, rtol=1e-9, atol=1e-9, equal_nan=True)
    frame = pd.DataFrame(trajectory)
    assert frame.shape == (len(data), len(trajectory))
    assert list(pd.DataFrame(result.clearance)["name"]) == [
        r[0] for r in csv.reader((tmp_path / "cli" / "clearance.csv").read_text().splitlines()[1:])]
    result.write(tmp_path / "py")
    assert (tmp_path / "py" / "trajectory.csv").read_text() == (
        tmp_path / "cli" / "trajectory.csv").read_text()
    assert (tmp_path / "py" / "report.html").exists()


def test_plan_is_plan_json(tmp_path):
    s = uavsim.load_scenario(GOTO)
    plan = uavsim.plan(s)
    subprocess.run([BINARY, "plan", GOTO, "--out", str(tmp_path), "--quiet"], check=True,
                   capture_output=True)
    cli = json.loads((tmp_path / "plan.json").read_text())
    for key in ("time_ms", "grid_ms"):
        plan.pop(key), cli.pop(key)
    assert plan == cli


def test_batch_yields_every_run_once_as_the_command_line_flies_it(tmp_path):
    s = uavsim.load_scenario(FOREST)
    items = list(uavsim.batch(s, runs=4, jobs=2))
    assert sorted(i["run"] for i in items) == [0, 1, 2, 3]
    subprocess.run([BINARY, "batch", FOREST, "--runs", "4", "--jobs", "2", "--out",
                    str(tmp_path), "--quiet"], check=True, capture_output=True)
    with open(tmp_path / "runs.csv", newline="") as f:
        by_run = {int(r["run"]): r for r in csv.DictReader(f)}
    for item in items:
        row = by_run[item["run"]]
        assert item["error"] is None
        assert str(item["seed"]) == row["seed"]
        summary = item["result"].summary
        assert float(row["tracking.rmse_m"]) == summary["tracking"]["rmse_m"]
        for path, value in item["sampled"].items():
            assert isinstance(value, float) and float(row["sample:" + path]) == value


def test_env_flying_the_cascade_is_uavsim_run_bit_for_bit(tmp_path):
    s = uavsim.load_scenario(GOTO, set={"sim.seed": 2})
    env = uavsim.Env(s, action="reference")
    obs, info = env.reset(options={"sample": False})  # the scenario as loaded: uavsim.run's
    assert obs.shape == (13,) and info["t"] == 0.0
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(None)
        steps += 1
        assert reward <= 0.0
        if terminated or truncated:
            break
    assert info["success"] and not truncated
    stepped = env.result()
    flown = uavsim.run(s)
    for name, column in flown.trajectory.items():
        np.testing.assert_array_equal(stepped.trajectory[name], column, err_msg=name)
    assert strip_timing(stepped.summary) == strip_timing(flown.summary)
    assert steps > 100


def test_env_position_rates_and_rotor_actions_fly():
    s = uavsim.load_scenario(HOVER, set={"sim.max_time": 6})
    env = uavsim.Env(s, action="position")
    obs, _ = env.reset(seed=5)
    start = obs[:3].copy()
    for _ in range(1500):  # 3 s of a setpoint 1 m above the start: a step the cascade settles
        obs, *_ = env.step([start[0], start[1], start[2] + 1.0, 0.0])
    assert abs(obs[2] - (start[2] + 1.0)) < 0.15
    assert np.linalg.norm(obs[:2] - start[:2]) < 0.05
    # Rotor thrusts: each a quarter of the weight holds the vehicle (about) in place.
    env = uavsim.Env(s, action="rotor_thrusts")
    obs, _ = env.reset()
    weight = 2.5 * 9.80665
    for _ in range(50):
        obs, *_ = env.step([weight / 4] * 4)
    assert abs(obs[5]) < 0.05  # vertical speed
    # Rates: zero rates and the weight as collective keep it level.
    env = uavsim.Env(s, action="rates")
    obs, _ = env.reset()
    for _ in range(50):
        obs, *_ = env.step([weight, 0.0, 0.0, 0.0])
    assert np.linalg.norm(obs[10:13]) < 1e-3
    with pytest.raises(ValueError):
        uavsim.Env(s, action="thrust_vectoring")


def flown(env, steps, action=None):
    """The observations of `steps` steps (fewer if the episode ends)."""
    observations = []
    for _ in range(steps):
        obs, _, terminated, truncated, _ = env.step(action)
        observations.append(obs)
        if terminated or truncated:
            break
    return np.array(observations)


def test_env_steps_cost_the_same_late_in_a_flight():
    # A step's info once rebuilt the flight's whole result (its log included): the 500th
    # second cost 7 times the first. CPU time of this thread, first against last 2000 steps of
    # a 60 s hover (6000 log rows by then); a ratio, not a speed.
    s = uavsim.load_scenario(HOVER, set={"sim.max_time": 60, "success.settle_time": 100})
    env = uavsim.Env(s)
    env.reset()
    blocks = []
    for block in range(15):
        t0 = time.thread_time()
        flown(env, 2000)
        blocks.append(time.thread_time() - t0)
    assert blocks[-1] < 2.0 * min(blocks[:3]), blocks


def test_env_reset_is_gymnasiums_and_draws_new_episodes():
    s = uavsim.load_scenario(FOREST, set={"sim.max_time": 2})
    env = uavsim.Env(s)
    _, first = env.reset(seed=1, options={})
    _, second = env.reset()
    _, third = env.reset()
    assert len({first["seed"], second["seed"], third["seed"]}) == 3
    assert first["sampled"] != second["sampled"] != third["sampled"]
    # The same seed: the same episode, bit for bit.
    env.reset(seed=1)
    a = flown(env, 300)
    env.reset(seed=1)
    np.testing.assert_array_equal(flown(env, 300), a)
    env.reset()
    assert not np.array_equal(flown(env, 300), a)


def test_env_flies_a_batch_run_exactly():
    # batch_forest's run 0 has its 30 random trees (31 objects with the ground), its wind and
    # mass: the Env once flew the scenario without them.
    s = uavsim.load_scenario(FOREST, set={"sim.max_time": 8})
    [item] = list(uavsim.batch(s, runs=1, jobs=1))
    env = uavsim.Env(s)
    _, info = env.reset(options={"batch_run": 0})
    assert info["batch_run"] == 0 and info["seed"] == item["seed"]
    assert info["sampled"] == item["sampled"]
    while not any(env.step(None)[2:4]):
        pass
    stepped, batched = env.result(), item["result"]
    assert len(stepped.clearance["name"]) == len(batched.clearance["name"]) == 31
    for name, column in batched.trajectory.items():
        np.testing.assert_array_equal(stepped.trajectory[name], column, err_msg=name)
    assert strip_timing(stepped.summary) == strip_timing(batched.summary)
    with pytest.raises(uavsim.LoadError, match="the batch has runs 0 to 999"):
        env.reset(options={"batch_run": 1000})
    with pytest.raises(ValueError, match="unknown reset option 'batchrun'"):
        env.reset(options={"batchrun": 1})


def test_env_first_step_is_one_control_period():
    s = uavsim.load_scenario(HOVER)
    env = uavsim.Env(s)
    _, info = env.reset()
    assert info["t"] == 0.0
    for k in range(1, 4):
        *_, info = env.step(None)
        assert info["t"] == pytest.approx(k / 500, abs=1e-12)  # control_hz 500


def test_env_refuses_bad_actions_and_steps_after_the_end():
    s = uavsim.load_scenario(HOVER, set={"sim.max_time": 0.01})
    env = uavsim.Env(s, action="position")
    with pytest.raises(ValueError, match="call reset"):
        env.step([0, 0, 10, 0])
    env.reset()
    with pytest.raises(ValueError, match=r"action 'position' takes 4 finite numbers \[x, y, z"):
        env.step(None)
    with pytest.raises(ValueError, match="takes 4 finite numbers"):
        env.step([50, 50, float("nan"), 0])
    with pytest.raises(ValueError, match="takes 4 finite numbers"):
        env.step([1, 2, 3])
    with pytest.raises(ValueError, match="takes 4 finite numbers"):
        env.step("up")
    while not any(env.step([50, 50, 10, 0])[2:4]):
        pass
    with pytest.raises(RuntimeError, match="the episode has ended"):
        env.step([50, 50, 10, 0])


def test_scenario_getters_and_setters():
    s = uavsim.load_scenario(GOTO)
    s.max_speed_mps = 5  # a Python int, as the file takes it
    s.max_time_s = 12
    assert (s.max_speed_mps, s.max_time_s) == (5.0, 12.0)
    for planner in ("rrt_star", "informed_rrt_star", "bit_star", "prm_star", "rrt_connect",
                    "astar", "straight"):
        s.set("planner.type", planner)
        assert s.planner == planner
    # What an RL user scales actions and observations by: the f450's 2.5 kg and 4 x 15 N.
    v = s.vehicle
    assert v["mass_kg"] == 2.5 and v["max_thrust_N"] == 60.0
    assert v["hover_thrust_N"] == pytest.approx(2.5 * 9.80665)
    assert s.bounds == ((0.0, 0.0, 0.0), (100.0, 100.0, 100.0))
    assert s.control_hz == 500 and s.physics_hz == 1000 and s.range_sensor is None


def test_scenario_and_env_pickle():
    s = uavsim.load_scenario(GOTO, set={"trajectory.max_speed": 2.5})
    copy = pickle.loads(pickle.dumps(s))
    assert (copy.file, copy.sets, copy.max_speed_mps) == (s.file, s.sets, 2.5)
    env = uavsim.Env(s, action="position")
    twin = pickle.loads(pickle.dumps(env))
    env.reset(seed=4)
    twin.reset(seed=4)
    hold = list(s.start) + [0.0]
    np.testing.assert_array_equal(flown(twin, 50, hold), flown(env, 50, hold))


def test_result_trajectory_and_detail_hold_the_state(tmp_path):
    s = uavsim.load_scenario(GOTO, set={"sim.detail_log": True, "sim.max_time": 3})
    result = uavsim.run(s)
    t = result.trajectory
    # The quaternion is the attitude the roll, pitch and yaw columns were taken from.
    qw, qx, qy, qz = t["qw"], t["qx"], t["qy"], t["qz"]
    np.testing.assert_allclose(qw**2 + qx**2 + qy**2 + qz**2, 1.0, atol=1e-12)
    np.testing.assert_allclose(np.arctan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy**2 + qz**2)),
                               t["yaw"], atol=1e-9)
    # A rotor's thrust is kf w^2 (the f450's kf = 1.25e-5 N/(rad/s)^2).
    for i in range(1, 5):
        np.testing.assert_allclose(1.25e-5 * t[f"rotor_{i}"]**2, t[f"thrust_{i}"], rtol=1e-12)
    written = result.write(tmp_path / "py", scene=False)
    assert "detail.csv" in written and written == result.files(scene=False)
    with open(tmp_path / "py" / "detail.csv", newline="") as f:
        rows = list(csv.reader(f))
    detail = result.detail
    assert list(detail) == rows[0] and len(detail["t"]) == len(rows) - 1 == 3000
    for i, name in enumerate(rows[0]):  # 17 significant digits: the doubles themselves
        np.testing.assert_array_equal(detail[name], [float(r[i]) for r in rows[1:]], name)


def test_result_write_writes_what_run_writes(tmp_path):
    # A range sensor, its map saved, the detail log: every file `uavsim run` can write.
    sets = {"sim.max_time": 1, "sim.save_map": True, "sim.detail_log": True}
    s = uavsim.load_scenario(str(ROOT / "scenarios/replan_forest.yaml"), set=sets)
    cli_args = [a for k, v in sets.items() for a in ("--set", f"{k}={str(v).lower()}")]
    subprocess.run([BINARY, "run", s.file, "--out", str(tmp_path / "cli"), "--quiet",
                    "--seed", str(s.seed), *cli_args], check=True, capture_output=True)
    written = uavsim.run(s).write(tmp_path / "py")
    assert sorted(written) == sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert {"detail.csv", "map.bt", "scene.glb"} <= set(written)
    for name in ("trajectory.csv", "clearance.csv", "detail.csv", "map.bt"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_the_package_has_stubs_and_docstrings():
    package = pathlib.Path(uavsim.__file__).parent
    assert (package / "py.typed").exists()
    stub = ast.parse((package / "_core.pyi").read_text())
    stubbed = {n.name: n for n in stub.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    stubbed.update({n.target.id: None for n in stub.body
                    if isinstance(n, ast.AnnAssign) and not n.target.id.startswith("__")})
    public = {n for n in dir(uavsim._core) if not n.startswith("__")}
    assert public == set(stubbed), public ^ set(stubbed)
    for name, node in stubbed.items():
        value = getattr(uavsim._core, name)
        if isinstance(node, ast.ClassDef):
            members = {m for m in vars(value) if not m.startswith("_")}
            stub_members = {m.name for m in node.body if isinstance(m, ast.FunctionDef)} | {
                m.target.id for m in node.body if isinstance(m, ast.AnnAssign)}
            assert members <= stub_members, (name, members - stub_members)
            if not name.startswith("_"):
                assert value.__doc__ and len(value.__doc__) > 20, name
    for name in ("load_scenario", "run", "plan", "batch"):
        assert "\n\n" in getattr(uavsim, name).__doc__, name  # a sentence beyond the signature


def test_the_install_lands_on_the_interpreters_path(tmp_path):
    # Debian's python3 looks in /usr/local/lib/python3.X/dist-packages, not .../python3/...
    build = pathlib.Path(os.environ.get("UAVSIM_BUILD_DIR", ROOT / "build/release"))
    cache = (build / "CMakeCache.txt").read_text()
    site = re.search(r"^UAVSIM_PYTHON_SITE_DIR:STRING=(.*)$", cache, re.M).group(1)
    python = re.search(r"^UAVSIM_PYTHON_EXECUTABLE:INTERNAL=(.*)$", cache, re.M).group(1)
    paths = subprocess.run([python, "-c", "import sys; print('\\n'.join(sys.path))"],
                           capture_output=True, text=True, check=True).stdout.split()
    assert "/usr/local/" + site in paths
    subprocess.run(["cmake", "--install", str(build), "--prefix", str(tmp_path)], check=True,
                   capture_output=True)
    out = subprocess.run(
        [python, "-c", "import uavsim, uavsim.gym as g, os; print(uavsim.__file__); "
         "print(os.path.exists(g.scenario_path('gym_goto.yaml')))"],
        env={**os.environ, "PYTHONPATH": f"{tmp_path / site}:{GYMNASIUM}"},
        capture_output=True, text=True, check=True).stdout.split()
    assert out == [str(tmp_path / site / "uavsim" / "__init__.py"), "True"]
