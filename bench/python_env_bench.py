#!/usr/bin/env python3
"""Stepping flights from Python: the cost of a step over a long episode, against uavsim.run,
and the vector environment against one environment.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python_env_bench.py [SECONDS]
(uavsim.gym needs gymnasium on sys.path: ../shared/external/gymnasium is added when present).
Prints, for a hover of SECONDS (default 400) simulated seconds, one step a control period:
- uavsim.Env with the built-in cascade (the flight of uavsim.run, bit for bit): steps per
  second over the first and the last 50k steps, and the whole episode's wall time against
  uavsim.run's (run, Env, run again: the median of the two runs);
- a uavsim.gym environment (GotoEnv on the same hover, "position" actions holding the
  position) the same way, and with action_repeat 5 and 10 (whole episode only);
- uavsim.gym's GotoVectorEnv with 4 environments (on one thread per core, and on one thread)
  against one GotoEnv on it: environment steps per second, the same number of steps each
  (40k), in the order one, four, four on one thread, one.
Times are wall clock and this thread's CPU time (time.thread_time: the C++ runs on the calling
thread, so on a loaded machine CPU time is the steadier figure). The machine's load
(os.getloadavg) is printed with the figures.
"""
import os
import pathlib
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT.parent / "shared/external/gymnasium"))

import numpy as np  # noqa: E402

import uavsim  # noqa: E402
import uavsim.gym  # noqa: E402

seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 400.0
BLOCK = 50_000
hover = uavsim.load_scenario(str(ROOT / "scenarios/hover.yaml"),
                             set={"sim.max_time": seconds, "success.settle_time": 2 * seconds})


def blocks(step, steps):
    """Wall and thread CPU seconds of each BLOCK steps of step(), and their totals."""
    walls, cpus = [], []
    w0, c0 = time.perf_counter(), time.thread_time()
    start_w, start_c = w0, c0
    for k in range(1, steps + 1):
        step()
        if k % BLOCK == 0:
            w, c = time.perf_counter(), time.thread_time()
            walls.append(w - w0)
            cpus.append(c - c0)
            w0, c0 = w, c
    return walls, cpus, time.perf_counter() - start_w, time.thread_time() - start_c


def report(name, measured, steps, run):
    walls, cpus, wall, cpu = measured
    for label, times, total, reference in (("wall", walls, wall, run[0]),
                                           ("cpu", cpus, cpu, run[1])):
        first, last = BLOCK / times[0], BLOCK / times[-1]
        print(f"{name} [{label}]: {steps} steps in {total:.2f} s; first 50k {first:,.0f} "
              f"steps/s, last 50k {last:,.0f} steps/s (last/first {last / first:.3f}); "
              f"uavsim.run {reference:.3f} s, ratio {total / reference:.2f}")


def run_s():
    """uavsim.run of the hover: (wall, thread CPU) seconds."""
    w, c = time.perf_counter(), time.thread_time()
    uavsim.run(hover)
    return time.perf_counter() - w, time.thread_time() - c


def mean(a, b):
    return tuple((x + y) / 2 for x, y in zip(a, b))


print(f"load before: {os.getloadavg()}")
steps = int(round(seconds * hover.control_hz))

before = run_s()
env = uavsim.Env(hover)
env.reset(options={"sample": False})
measured = blocks(lambda: env.step(None), steps)
report("uavsim.Env (reference)", measured, steps, mean(before, run_s()))

gym_env = uavsim.gym.GotoEnv(hover)
gym_env.reset(options={"sample": False})
hold = np.zeros(4, np.float32)  # a setpoint where the vehicle is
before = run_s()
measured = blocks(lambda: gym_env.step(hold), steps)
report("uavsim.gym GotoEnv (position)", measured, steps, mean(before, run_s()))
for repeat in (5, 10):
    repeated = uavsim.gym.GotoEnv(hover, action_repeat=repeat)
    repeated.reset(options={"sample": False})
    before = run_s()
    measured = blocks(lambda: repeated.step(hold), steps // repeat)
    w, c = measured[2], measured[3]
    run = mean(before, run_s())
    print(f"uavsim.gym GotoEnv, action_repeat {repeat}: {steps // repeat} steps, {w:.2f} s wall "
          f"({w / run[0]:.2f}x uavsim.run), {c:.2f} s CPU ({c / run[1]:.2f}x)")

N, STEPS = 4, 40_000
one = uavsim.gym.GotoEnv(hover)
four = uavsim.gym.GotoVectorEnv(num_envs=N, scenario=hover)
alone = uavsim.gym.GotoVectorEnv(num_envs=N, scenario=hover, threads=1)
actions = np.zeros((N, 4), np.float32)


def one_rate():
    one.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(STEPS):
        one.step(hold)
    return STEPS / (time.perf_counter() - t0)


def vector_rate(vec):
    vec.reset(seed=0)
    t0 = time.perf_counter()
    for _ in range(STEPS // N):
        vec.step(actions)
    return STEPS / (time.perf_counter() - t0)


rates = [one_rate(), vector_rate(four), vector_rate(alone), one_rate()]
single = (rates[0] + rates[3]) / 2
print(f"vector env, {N} envs on {four.threads} threads: {rates[1]:,.0f} env steps/s (the other "
      f"threads ran {four.helped_share:.0%} of the flights' steps); on 1 thread "
      f"{rates[2]:,.0f}; one env {single:,.0f} steps/s ({rates[0]:,.0f}, {rates[3]:,.0f}); "
      f"speed-up {rates[1] / single:.2f}x ({rates[2] / single:.2f}x on 1 thread)")
print(f"load after: {os.getloadavg()}")
