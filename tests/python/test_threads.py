"""The Python module under threads, signals and hostile arguments (issue 41: crashes, hangs).

Each threaded case runs in a child interpreter with a 60 s timeout, so that a crash (SIGSEGV,
SIGABRT) or a deadlock fails the case instead of the whole session.
"""
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import uavsim

ROOT = pathlib.Path(os.environ.get("UAVSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
HOVER = str(ROOT / "scenarios/hover.yaml")
FOREST = str(ROOT / "scenarios/batch_forest.yaml")


def child(code, timeout=60, env=None):
    """Runs code in a fresh interpreter: its exit code and output (a hang fails the test)."""
    prelude = f"import sys, threading\nimport uavsim\nHOVER = {HOVER!r}\nFOREST = {FOREST!r}\n"
    try:
        p = subprocess.run([sys.executable, "-c", prelude + textwrap.dedent(code)],
                           capture_output=True, text=True, timeout=timeout,
                           env=None if env is None else {**os.environ, **env})
    except subprocess.TimeoutExpired:
        pytest.fail(f"hung past {timeout} s")
    return p.returncode, p.stdout + p.stderr


def test_batch_with_more_jobs_than_runs_flies_them():
    # jobs=600 on 1 run: aborted the interpreter (600 threads, one failing to start).
    # Address space for the interpreter and some threads' stacks (8 MiB each), not for 600.
    rc, out = child("""
        import resource
        s = uavsim.load_scenario(HOVER, set={"sim.max_time": 0.05})
        resource.setrlimit(resource.RLIMIT_AS, (2 << 30, resource.getrlimit(resource.RLIMIT_AS)[1]))
        items = list(uavsim.batch(s, runs=1, jobs=600))
        print("runs", len(items), items[0]["run"])
        # More runs than threads can be made: the batch flies on the threads it has.
        items = list(uavsim.batch(s, runs=700, jobs=600))
        print("runs", len(items), sorted(i["run"] for i in items) == list(range(700)))
    """, env={"MALLOC_ARENA_MAX": "2"})
    # glibc reserves 64 MiB of address space for each malloc arena it adds when threads contend
    # (up to 8 a core): under the limit, how many it had added could decide whether a flight's
    # allocation failed (std::bad_alloc, about one run in eight under load). Two arenas leave the
    # limit to the threads' stacks, which is what this test is about.
    assert rc == 0, out  # was -6: std::terminate, joinable threads left by a failed start
    assert "runs 1 0" in out and "runs 700 True" in out


def test_a_thousand_concurrent_operations_on_shared_objects():
    # set() against run()/plan() on one Scenario, reset()/step() from two threads on one Env,
    # one Batch iterated from three threads: no crash, no hang, no corrupt result. Each thread
    # checks what it got against what one thread alone gets.
    rc, out = child("""
        import collections
        # A forest (meshes, A*): the flight depends on the speed limit set() changes, so each
        # flight must be one of those flown alone at the speeds set() writes.
        s = uavsim.load_scenario(FOREST, set={"sim.max_time": 0.3})
        speeds = [1.0 + k for k in range(5)]
        alone = []
        for v in speeds:
            s.set("trajectory.max_speed", v)
            alone.append(uavsim.run(s).summary["tracking"])
        path_m = uavsim.plan(s)["path_length_m"]
        errors = []
        counts = collections.Counter()
        lock = threading.Lock()

        def note(kind):
            with lock:
                counts[kind] += 1

        def setter():
            for i in range(300):
                s.set("trajectory.max_speed", speeds[i % 5])
                note("set")

        def runner():
            for _ in range(100):
                d = uavsim.run(s).summary["tracking"]
                if d not in alone:
                    errors.append(f"run: tracking {d} is none of {alone}")
                note("run")

        def planner():
            for _ in range(200):
                p = uavsim.plan(s)
                if p["status"] != "found" or p["path_length_m"] != path_m:
                    errors.append(f"plan: {p['status']} {p['path_length_m']} != {path_m}")
                note("plan")

        env = uavsim.Env(uavsim.load_scenario(HOVER), action="position")
        env.reset(seed=1)

        def stepper(resets):
            for i in range(200):
                try:
                    if resets and i % 10 == 0:
                        obs, _ = env.reset()
                    else:
                        obs, *_ = env.step(np.array([50.0, 50.0, 10.0, 0.0]))
                    if not np.all(np.isfinite(obs)):
                        errors.append("env: observation not finite")
                except RuntimeError as e:
                    if "in use by another thread" not in str(e) and "episode has ended" not in str(e):
                        errors.append(f"env: {e}")
                note("env")

        batch = uavsim.batch(uavsim.load_scenario(HOVER, set={"sim.max_time": 0.2}), runs=40,
                             jobs=2)
        seen = []

        def iterate():
            for item in batch:
                with lock:
                    seen.append(item["run"])
                note("batch")

        import numpy as np
        threads = [threading.Thread(target=f) for f in (setter, runner, planner)]
        threads += [threading.Thread(target=stepper, args=(r,)) for r in (False, True)]
        threads += [threading.Thread(target=iterate) for _ in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        if sorted(seen) != list(range(40)):
            errors.append(f"batch: runs {sorted(seen)}")
        print("operations", sum(counts.values()), dict(counts))
        print("errors", len(errors), errors[:5])
    """)
    assert rc == 0, out
    assert "errors 0 []" in out, out
    total = int(out.split("operations ")[1].split()[0])
    assert total >= 1000, out


def test_one_batch_iterated_from_three_threads_gives_each_run_once():
    rc, out = child("""
        b = uavsim.batch(uavsim.load_scenario(HOVER, set={"sim.max_time": 0.2}), runs=12, jobs=2)
        seen, lock = [], threading.Lock()
        def it():
            for item in b:
                with lock:
                    seen.append(item["run"])
        ts = [threading.Thread(target=it) for _ in range(3)]
        [t.start() for t in ts]
        [t.join() for t in ts]
        print("seen", sorted(seen))
    """)
    assert rc == 0, out
    assert f"seen {list(range(12))}" in out


def test_first_numpy_use_from_two_threads():
    # Two Env(...).reset() at once in a fresh interpreter that never imported numpy itself.
    rc, out = child("""
        s = uavsim.load_scenario(HOVER)
        out = []
        def go():
            e = uavsim.Env(s)
            obs, _ = e.reset()
            out.append(float(obs[2]))
        ts = [threading.Thread(target=go) for _ in range(2)]
        [t.start() for t in ts]
        [t.join() for t in ts]
        print("z", out)
    """, timeout=30)
    assert rc == 0, out
    assert "z [10.0, 10.0]" in out


def test_vector_cores_dropped_as_soon_as_made_end_their_threads():
    # A pool thread that started only after its pool began to close took the closing signal
    # for its starting point and waited for the next job for ever: the destructor's join hung.
    rc, out = child("""
        s = uavsim.load_scenario(HOVER)
        for _ in range(200):
            uavsim._core._VectorCore(s, 2, "goto", "position", "truth", 2.0, 1, 2, None, None)
        print("dropped 200")
    """, timeout=30)
    assert rc == 0, out
    assert "dropped 200" in out


def test_a_daemon_thread_stepping_at_exit_ends_cleanly():
    rc, out = child("""
        import numpy as np
        s = uavsim.load_scenario(HOVER)
        env = uavsim.Env(s, action="position")
        env.reset()
        started = threading.Event()
        def steps():
            started.set()
            while True:
                _, _, term, trunc, _ = env.step(np.array([50.0, 50.0, 10.0, 0.0]))
                if term or trunc:
                    env.reset()
        threading.Thread(target=steps, daemon=True).start()
        started.wait()
        print("exiting")
    """)
    assert rc == 0, out  # was -6 (SIGABRT)
    assert "exiting" in out


@pytest.mark.parametrize("what", ["run", "batch"])
def test_ctrl_c_interrupts_a_flight_and_a_batch_wait(what):
    call = {"run": "uavsim.run(s)",
            "batch": "list(uavsim.batch(s, runs=2, jobs=1))"}[what]
    # SIGINT is Python's (a shell may have started this session with it ignored). A flight of
    # 3600 s at 4 kHz: about a minute of CPU.
    code = f"""
        import signal
        signal.signal(signal.SIGINT, signal.default_int_handler)
        s = uavsim.load_scenario(HOVER, set={{"sim.max_time": 3600, "success.settle_time": 3599,
                                             "vehicle.battery.capacity_mah": 1000000,
                                             "sim.physics_hz": 4000, "sim.control_hz": 1000}})
        print("flying", flush=True)
        try:
            {call}
        except KeyboardInterrupt:
            print("interrupted", flush=True)
    """
    prelude = f"import sys, threading\nimport uavsim\nHOVER = {HOVER!r}\n"
    p = subprocess.Popen([sys.executable, "-c", prelude + textwrap.dedent(code)],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    assert p.stdout.readline().strip() == "flying"
    time.sleep(1.0)
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    try:
        out, _ = p.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        p.kill()
        pytest.fail("Ctrl-C not honoured within 20 s (a 3600 s flight)")
    assert "interrupted" in out, out
    assert time.monotonic() - sent < 10
    assert p.returncode == 0


def test_estimate_observation_at_reset_is_the_start():
    s = uavsim.load_scenario(HOVER)
    obs, _ = uavsim.Env(s, observation="estimate").reset()
    np.testing.assert_allclose(obs[:3], s.start)  # was (0, 0, 0)


def test_a_scenario_keeps_the_text_it_read(tmp_path):
    world = tmp_path / "open_field.yaml"
    shutil.copy(ROOT / "worlds/open_field.yaml", world)
    path = tmp_path / "hover.yaml"
    path.write_text(pathlib.Path(HOVER).read_text().replace("../worlds/", ""))
    s = uavsim.load_scenario(path, set={"sim.max_time": 0.2})  # a pathlib.Path
    path.write_text(path.read_text().replace("name: hover", "name: edited"))
    s.set("sim.seed", np.int64(7))  # numpy's integers are ints
    assert s.seed == 7 and s.name == "hover"
    path.unlink()
    s.set("trajectory.max_speed", np.float32(2.0))
    assert s.max_speed_mps == 2.0
    assert len(list(uavsim.batch(s, runs=2, jobs=1))) == 2
    obs, _ = uavsim.Env(s).reset(seed=3)
    np.testing.assert_allclose(obs[:3], s.start)
    assert uavsim.run(s).summary["scenario"] == "hover"


def test_result_write_checks_the_folder(tmp_path):
    s = uavsim.load_scenario(HOVER, set={"sim.max_time": 0.2})
    batch_dir = tmp_path / "b"
    subprocess.run([os.environ.get("UAVSIM_BINARY", str(ROOT / "build/release/apps/uavsim")),
                    "batch", HOVER, "--runs", "1", "--set", "sim.max_time=0.2", "--out",
                    str(batch_dir), "-q"], check=True)
    r = uavsim.run(s)
    with pytest.raises(uavsim.LoadError, match="holds a batch"):
        r.write(batch_dir)
    with pytest.raises(uavsim.LoadError, match="cannot write into this folder"):
        r.write("/proc")
    (tmp_path / "fifo").mkdir()
    os.mkfifo(tmp_path / "fifo" / "summary.json")
    with pytest.raises(uavsim.LoadError, match="is a FIFO"):
        r.write(tmp_path / "fifo")


def test_hostile_arguments_get_clear_errors():
    s = uavsim.load_scenario(HOVER)
    with pytest.raises(uavsim.LoadError, match=r"sim\\0\.\.\.: error: a --set key cannot hold a NUL"):
        s.set("sim\0.seed", 3)
    with pytest.raises(uavsim.LoadError) as e:
        s.set("sim.max_time", "9" * 10_000_000)
    assert len(str(e.value)) < 600 and "(10000000 bytes)" in str(e.value)
    env = uavsim.Env(s, action="position")
    env.reset()
    for bad in ("abc", None, [1, 2], {"x": 1}):
        with pytest.raises((ValueError, TypeError)) as e:
            env.step(bad)
        assert "Unable to cast" not in str(e.value)
