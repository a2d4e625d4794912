"""uavsim.tune() against `uavsim tune` with the same arguments (pytest, label python)."""
import json
import os
import pathlib
import subprocess

import pytest

import uavsim

ROOT = pathlib.Path(os.environ.get("UAVSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY = os.environ.get("UAVSIM_BINARY", str(ROOT / "build/release/apps/uavsim"))
GOTO = str(ROOT / "scenarios/goto_straight.yaml")
ARGS = dict(params=["trajectory.max_speed=1.5:4"], objective="metrics.flight.sim_time_s.mean",
            runs=1, budget=3, check_runs=0, set=["sim.max_time=40"])


def test_tune_is_the_commands_tune(tmp_path):
    t = uavsim.tune(GOTO, out=str(tmp_path / "py"), **ARGS)
    subprocess.run([BINARY, "tune", GOTO, "--param", ARGS["params"][0], "--objective",
                    ARGS["objective"], "--runs", "1", "--budget", "3", "--check-runs", "0",
                    "--set", "sim.max_time=40", "--quiet", "--out", str(tmp_path / "cli")],
                   check=True, capture_output=True)
    cli = json.loads((tmp_path / "cli" / "tune.json").read_text())
    # The same tune, but for the builds' commits (the module and the binary may differ by one).
    assert t.pop("uavsim")["git_commit"] == uavsim.git_commit
    cli.pop("uavsim")
    assert t == cli
    assert len(t["candidates"]) == 3 and t["finished"]
    # A faster reference flies the same straight line in less time.
    best = t["candidates"][t["best"]]
    assert best["objective"] == min(c["objective"] for c in t["candidates"])


def test_bad_input_raises_the_commands_message(tmp_path):
    with pytest.raises(uavsim.LoadError, match="expected LO < HI"):
        uavsim.tune(GOTO, out=str(tmp_path / "bad"), **dict(ARGS, params=["trajectory.max_speed=4:1"]))
    assert not (tmp_path / "bad").exists()
