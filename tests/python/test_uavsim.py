"""The Python module against the command line and the file's validation (pytest, label python).

Run by CTest with PYTHONPATH at the build's python/ folder and UAVSIM_BINARY, UAVSIM_SOURCE_DIR
set; or by hand: PYTHONPATH=build/release/python python3 -m pytest tests/python
"""
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pandas as pd
import pytest

import uavsim

ROOT = pathlib.Path(os.environ.get("UAVSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("UAVSIM_BINARY", str(ROOT / "build/release/apps/uavsim"))
HOVER = str(ROOT / "scenarios/hover.yaml")
GOTO = str(ROOT / "scenarios/goto_straight.yaml")
FOREST = str(ROOT / "scenarios/batch_forest.yaml")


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
    assert list(trajectory) == header
    assert len(trajectory["t"]) == len(data)
    # The CSV holds 10 significant digits; the arrays the doubles themselves.
    for i, name in enumerate(header):
        column = np.array([float(r[i]) if r[i] else np.nan for r in data])
        np.testing.assert_allclose(trajectory[name], column, rtol=1e-9, atol=1e-9, equal_nan=True)
    frame = pd.DataFrame(trajectory)
    assert frame.shape == (len(data), len(header))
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
            assert row["sample:" + path] == value


def test_env_flying_the_cascade_is_uavsim_run_bit_for_bit(tmp_path):
    s = uavsim.load_scenario(GOTO, set={"sim.seed": 2})
    env = uavsim.Env(s, action="reference")
    obs, info = env.reset()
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
