#!/usr/bin/env python3
"""Stepping flights from Python: the cost of a step over a long episode, against uavsim.run,
and the vector environment against one environment.

Usage: PYTHONPATH=build/release/python /usr/bin/python3 bench/python_env_bench.py \
           [SECONDS [REPEATS]]
(uavsim.gym needs gymnasium on sys.path: ../shared/external/gymnasium is added when present).
Prints, for a hover of SECONDS (default 400) simulated seconds, one step a control period:
- uavsim.Env with the built-in cascade (the flight of uavsim.run, bit for bit): steps per
  second over the first and the last 50k steps, and the whole episode's time against
  uavsim.run's;
- a uavsim.gym environment (GotoEnv on the same hover, "position" actions holding the
  position) the same way, and with action_repeat 5 and 10 (whole episode only);
- uavsim.gym's GotoVectorEnv with 4 environments (on one thread per core, the same with
  copy=False, and on one thread) against one GotoEnv on it: environment steps per second, the
  same number of steps each (40k), in the order one, four, four without copy, four on one
  thread, one environment of the vector class on one thread, ..., one, REPEATS times; and,
  from this thread's CPU time (steady on a loaded machine, where the other threads' share is
  not), a flight's step and what a step adds to it in one env and in the vector env (its
  calling thread's own part: the call, the output arrays, the copy-out, the GIL).
- the same hover flown as a batch of 4 long runs (uavsim.batch) on 2 threads against 1: the
  threads share nothing during a flight, so this is what two threads of the machine give at that
  moment, the ceiling of the vector environment's speed-up (on a virtual machine it moves from
  sitting to sitting; a sitting whose ceiling is low says nothing of the vector environment).
Each episode is flown REPEATS times (default 3), interleaved with uavsim.run (run, episode,
run, ..., run), and each figure is the least time over the repeats (per block for the 50k
blocks; the highest rate for the vector environment): on a shared machine another program
running for a while slows whichever block it overlaps (a step's cost does not depend on how
far into the flight it is), and the least time is the one it overlapped least. Times are wall
clock and this thread's CPU time (time.thread_time: the C++ runs on the calling thread, so on
a loaded machine CPU time is the steadier figure; the vector environment's other threads are
not in it). The machine's load (os.getloadavg) is printed with the figures.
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
REPEATS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
BLOCK = 50_000
hover = uavsim.load_scenario(str(ROOT / "scenarios/hover.yaml"),
                             set={"sim.max_time": seconds, "success.settle_time": 2 * seconds})


def blocks(step, action, steps):
    """Wall and thread CPU seconds of each BLOCK steps of step(action), and their totals."""
    walls, cpus = [], []
    w0, c0 = time.perf_counter(), time.thread_time()
    start_w, start_c = w0, c0
    for k in range(1, steps + 1):
        step(action)
        if k % BLOCK == 0:
            w, c = time.perf_counter(), time.thread_time()
            walls.append(w - w0)
            cpus.append(c - c0)
            w0, c0 = w, c
    return walls, cpus, time.perf_counter() - start_w, time.thread_time() - start_c


def least(measured):
    """Per block and in total, the least of the repeats' times."""
    return tuple([min(m[i][b] for m in measured) for b in range(len(measured[0][i]))]
                 for i in (0, 1)) + tuple(min(m[i] for m in measured) for i in (2, 3))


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


def interleaved(episode):
    """REPEATS episodes between uavsim.runs: the least times of both."""
    runs, measured = [run_s()], []
    for _ in range(REPEATS):
        measured.append(episode())
        runs.append(run_s())
    return least(measured), tuple(min(r[i] for r in runs) for i in (0, 1))


def env_episode(env, action, steps):
    def episode():
        env.reset(options={"sample": False})
        return blocks(env.step, action, steps)
    return episode


print(f"load before: {os.getloadavg()}")
steps = int(round(seconds * hover.control_hz))

measured, run = interleaved(env_episode(uavsim.Env(hover), None, steps))
report("uavsim.Env (reference)", measured, steps, run)

hold = np.zeros(4, np.float32)  # a setpoint where the vehicle is
measured, run = interleaved(env_episode(uavsim.gym.GotoEnv(hover), hold, steps))
report("uavsim.gym GotoEnv (position)", measured, steps, run)
for repeat in (5, 10):
    repeated = uavsim.gym.GotoEnv(hover, action_repeat=repeat)
    measured, run = interleaved(env_episode(repeated, hold, steps // repeat))
    w, c = measured[2], measured[3]
    print(f"uavsim.gym GotoEnv, action_repeat {repeat}: {steps // repeat} steps, {w:.2f} s wall "
          f"({w / run[0]:.2f}x uavsim.run), {c:.2f} s CPU ({c / run[1]:.2f}x)")

N, STEPS = 4, 40_000
one = uavsim.gym.GotoEnv(hover)
four = uavsim.gym.GotoVectorEnv(num_envs=N, scenario=hover)
try:
    shared = uavsim.gym.GotoVectorEnv(num_envs=N, scenario=hover, copy=False)
except TypeError:  # a build from before copy=False, measured for comparison
    shared = None
alone = uavsim.gym.GotoVectorEnv(num_envs=N, scenario=hover, threads=1)
single_vector = uavsim.gym.GotoVectorEnv(num_envs=1, scenario=hover, threads=1)
actions = np.zeros((N, 4), np.float32)
# The same flights as N runs of a batch, with no hand-over between the threads: what two
# threads of this machine give at this moment, the ceiling of any vector environment's speed-up.
# Each run is BATCH_STEPS control periods, so that a run's set-up is small against its flight.
BATCH_STEPS = 5 * STEPS
batch_hover = uavsim.load_scenario(
    str(ROOT / "scenarios/hover.yaml"),
    set={"sim.max_time": BATCH_STEPS / hover.control_hz, "success.settle_time": 2 * seconds})


def rate(env, action, calls):
    """Environment steps per second: wall, and this thread's CPU."""
    env.reset(seed=0)
    step = env.step
    w, c = time.perf_counter(), time.thread_time()
    for _ in range(calls):
        step(action)
    return STEPS / (time.perf_counter() - w), STEPS / (time.thread_time() - c)


def batch_rate(jobs):
    """Flight steps per second of the batch on `jobs` threads (wall; CPU not comparable)."""
    w = time.perf_counter()
    for _ in uavsim.batch(batch_hover, runs=N, jobs=jobs):
        pass
    rate = N * BATCH_STEPS / (time.perf_counter() - w)
    return rate, rate


rates = {"one": [], "four": [], "shared": [], "alone": [], "single_vector": [], "batch1": [],
         "batch2": []}
for _ in range(REPEATS):
    rates["batch1"].append(batch_rate(1))
    rates["batch2"].append(batch_rate(2))
    rates["one"].append(rate(one, hold, STEPS))
    rates["four"].append(rate(four, actions, STEPS // N))
    if shared is not None:
        rates["shared"].append(rate(shared, actions, STEPS // N))
    rates["alone"].append(rate(alone, actions, STEPS // N))
    rates["single_vector"].append(rate(single_vector, actions[:1], STEPS))
rates["one"].append(rate(one, hold, STEPS))
best = {k: (max(r[0] for r in v), max(r[1] for r in v)) for k, v in rates.items() if v}
without_copy = (f"{best['shared'][0]:,.0f} ({best['shared'][0] / best['one'][0]:.2f}x)"
                if shared is not None else "not in this build")
single, vector, one_thread = best["one"][0], best["four"][0], best["alone"][0]
print(f"vector env, {N} envs on {four.threads} threads: {vector:,.0f} env steps/s (the other "
      f"threads ran {four.helped_share:.0%} of the flights' steps; this thread's CPU "
      f"{best['four'][1]:,.0f} steps/s); on 1 thread {one_thread:,.0f}; one env "
      f"{single:,.0f} steps/s (CPU {best['one'][1]:,.0f}); speed-up {vector / single:.2f}x "
      f"({one_thread / single:.2f}x on 1 thread); with copy=False {without_copy}")
ceiling = best["batch2"][0] / best["batch1"][0]
print(f"two threads without a hand-over: a batch of the same flights ({N} runs of {BATCH_STEPS} "
      f"steps) on 2 threads {best['batch2'][0]:,.0f} flight steps/s, {ceiling:.2f}x its "
      f"{best['batch1'][0]:,.0f} on 1; the vector env's speed-up is "
      f"{vector / single / ceiling:.0%} of that")
# CPU seconds a call: N flights' steps plus the vector step's own part (on one thread), one
# flight's plus that part, one flight's plus the single env's part.
flight_us = (N / best["alone"][1] - 1 / best["single_vector"][1]) / (N - 1) * 1e6
print(f"CPU time: a flight's step {flight_us:.3f} us; a step's own part in the vector env "
      f"{1e6 / best['single_vector'][1] - flight_us:.3f} us, in one env "
      f"{1e6 / best['one'][1] - flight_us:.3f} us")
print(f"load after: {os.getloadavg()}")
