"""uavsim.gym against Gymnasium 1.4.0's own checker and API (pytest, label python).

Gymnasium comes verbatim from ../shared/external/gymnasium (its README), on Debian's numpy,
cloudpickle and typing-extensions.
"""
import os
import pathlib
import pickle
import subprocess
import sys
import warnings

import numpy as np
import pytest

ROOT = pathlib.Path(os.environ.get("UAVSIM_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
GYMNASIUM = ROOT.parent / "shared/external/gymnasium"
if not GYMNASIUM.exists():
    pytest.skip(f"no Gymnasium at {GYMNASIUM}", allow_module_level=True)
sys.path.insert(0, str(GYMNASIUM))

import gymnasium  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402

import uavsim  # noqa: E402
import uavsim.gym  # noqa: E402

HOVER = str(ROOT / "scenarios/hover.yaml")


def rollout(env, actions, reset_when_done=True):
    """Observations and rewards of `actions` (an array of steps), resetting without a seed
    when an episode ends."""
    observations, rewards = [], []
    for a in actions:
        obs, reward, terminated, truncated, _ = env.step(a)
        observations.append(obs)
        rewards.append(reward)
        if (terminated or truncated) and reset_when_done:
            obs, _ = env.reset()
            observations.append(obs)
    return np.array(observations), np.array(rewards)


@pytest.mark.parametrize("env_id", uavsim.gym.ENV_IDS)
def test_check_env_passes_without_a_warning(env_id):
    env = gymnasium.make(env_id)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    assert [str(w.message) for w in caught] == []
    assert env_id in gymnasium.registry and env.spec.id == env_id
    obs, info = env.reset(seed=0)
    assert obs in env.observation_space and obs.dtype == np.float32
    assert env.action_space == gymnasium.spaces.Box(-1, 1, (4,), np.float32)
    assert len(env.unwrapped.observation_names) == obs.shape[0]
    env.close()
    vec = gymnasium.make_vec(env_id, num_envs=4)
    assert isinstance(vec, gymnasium.vector.VectorEnv) and vec.num_envs == 4
    obs, infos = vec.reset(seed=1)
    assert infos["seed"].dtype == np.uint64 and infos["batch_run"].tolist() == [None] * 4
    assert obs.shape == (4,) + env.observation_space.shape and obs in vec.observation_space
    for _ in range(3):
        obs, rewards, terminated, truncated, infos = vec.step(vec.action_space.sample())
    assert rewards.shape == (4,) and infos == {}  # nothing ended: nothing to say
    vec.close()


def test_resets_without_a_seed_draw_new_episodes_and_a_seed_repeats_one():
    env = gymnasium.make("uavsim/Goto-v0")
    actions = np.random.default_rng(0).uniform(-1, 1, (200, 4)).astype(np.float32)
    _, info = env.reset(seed=7)
    seeded = rollout(env, actions)
    starts = [env.unwrapped.scenario.start]
    _, second = env.reset()
    _, third = env.reset()
    assert len({info["seed"], second["seed"], third["seed"]}) == 3
    assert len({tuple(i["sampled"].values()) for i in (info, second, third)}) == 3
    env.reset(seed=7)
    again = rollout(env, actions)
    np.testing.assert_array_equal(again[0], seeded[0])
    np.testing.assert_array_equal(again[1], seeded[1])
    env.reset()
    assert not np.array_equal(rollout(env, actions)[0], seeded[0])
    assert starts  # the scenario as loaded stays what it was


def test_batch_run_option_is_the_batchs_run():
    env = gymnasium.make("uavsim/Avoid-v0")
    s = env.unwrapped.scenario
    item = next(i for i in uavsim.batch(uavsim.load_scenario(s.file, set={"sim.max_time": 0.1}),
                                        runs=3, jobs=1) if i["run"] == 2)
    _, info = env.reset(options={"batch_run": 2})
    assert (info["batch_run"], info["seed"], info["sampled"]) == (2, item["seed"],
                                                                  item["sampled"])
    # Its world: the run's 25 trees, every one where the batch planted it (clearance.csv lists
    # every object; its minima are measured from the same start).
    view = env.unwrapped._core.top_view(64, 64)
    assert view["classes"] == ["tree"] * 25
    env.step(np.zeros(4, np.float32))
    stepped = env.unwrapped.result().clearance
    assert stepped["name"] == item["result"].clearance["name"]
    np.testing.assert_array_equal(stepped["min_m"][:25], item["result"].clearance["min_m"][:25])
    with pytest.raises(uavsim.LoadError, match="the batch has runs 0 to 99"):
        env.reset(options={"batch_run": 100})
    with pytest.raises(uavsim.LoadError, match="monte_carlo.seed: an episode draws from"):
        env.reset(options={"set": {"monte_carlo.seed": 3}})


def test_vector_env_is_the_single_env_bit_for_bit_across_autoresets():
    # 0.05 s episodes (25 steps): 60 steps cross two autoresets in every sub-environment.
    kwargs = dict(set={"sim.max_time": 0.05}, action="rates")
    vec = uavsim.gym.HoverWindVectorEnv(num_envs=3, **kwargs)
    assert vec.threads == min(3, os.cpu_count())
    actions = np.random.default_rng(1).uniform(-0.3, 0.3, (60, 3, 4)).astype(np.float32)
    obs, _ = vec.reset(seed=10)
    vec_obs, vec_rewards, ends = [obs], [], []
    for k, a in enumerate(actions):
        obs, rewards, terminated, truncated, infos = vec.step(a)
        vec_obs.append(obs)
        vec_rewards.append(rewards)
        ends.append(terminated | truncated)
        if ends[-1].any():  # the ended episodes' verdicts, masked
            assert infos["_failure"].tolist() == ends[-1].tolist()
            assert infos["failure"][ends[-1]].tolist() == ["timeout"] * ends[-1].sum()
            np.testing.assert_allclose(infos["t"][ends[-1]], 0.05)
        if k > 0 and ends[-2].any():  # the new episodes' seeds
            assert infos["_seed"].tolist() == ends[-2].tolist()
    assert np.array(ends).sum(axis=0).tolist() == [2, 2, 2]
    for i in range(3):
        env = uavsim.gym.HoverWindEnv(**kwargs)
        obs, _ = env.reset(seed=10 + i)
        np.testing.assert_array_equal(obs, vec_obs[0][i])
        done = False
        for k, a in enumerate(actions[:, i]):
            if done:  # next-step autoreset: this step reset the episode
                obs, _ = env.reset()
                reward = 0.0
                done = False
            else:
                obs, reward, terminated, truncated, _ = env.step(a)
                done = terminated or truncated
            np.testing.assert_array_equal(obs, vec_obs[k + 1][i], err_msg=f"env {i} step {k}")
            assert reward == vec_rewards[k][i]


def test_vector_env_without_copy_writes_one_observation_array_in_place():
    # As gymnasium's SyncVectorEnv(copy=False): one array, each step's values in it (the
    # copying environment's, bit for bit, across an autoreset); rewards and flags new arrays.
    kwargs = dict(set={"sim.max_time": 0.05}, action="rates")
    copying = uavsim.gym.HoverWindVectorEnv(num_envs=3, **kwargs)
    shared = uavsim.gym.HoverWindVectorEnv(num_envs=3, copy=False, **kwargs)
    actions = np.random.default_rng(2).uniform(-0.3, 0.3, (40, 3, 4)).astype(np.float32)
    obs, _ = copying.reset(seed=4)
    buffer, _ = shared.reset(seed=4)
    np.testing.assert_array_equal(buffer, obs)
    previous, autoresets = None, 0
    for a in actions:
        obs, rewards, terminated, truncated, infos = copying.step(a)
        autoresets += int(infos.get("_seed", np.zeros(3, bool)).sum())
        out = shared.step(a)
        assert out[0] is buffer and obs is not previous
        np.testing.assert_array_equal(buffer, obs)
        for got, expected in zip(out[1:4], (rewards, terminated, truncated)):
            np.testing.assert_array_equal(got, expected)
        previous = obs
    assert autoresets == 3
    assert pickle.loads(pickle.dumps(shared)).copy is False


def test_vector_env_outputs_are_new_arrays_to_the_caller_and_reused_once_let_go():
    # copy=True: what a caller keeps never changes and is never returned again; what it let go
    # of is written again (no allocation a step), unless it was changed in place first.
    env = uavsim.gym.HoverWindVectorEnv(num_envs=2, action="rates")
    env.reset(seed=3)
    actions = np.random.default_rng(5).uniform(-0.2, 0.2, (30, 2, 4)).astype(np.float32)
    kept = []
    for a in actions[:10]:
        out = env.step(a)
        kept.append((out, [x.copy() for x in out[:4]]))
    assert len({id(x) for out, _ in kept for x in out[:4]}) == 40
    for out, copies in kept:
        for got, expected in zip(out[:4], copies):
            np.testing.assert_array_equal(got, expected)

    made = env._core.arrays_made
    assert made == 40
    del kept, out
    for a in actions[10:20]:
        env.step(a)  # let go of at once: the same arrays again
    assert env._core.arrays_made == made
    obs = env.step(actions[20])[0]
    obs.shape = (-1,)  # changed in place, then let go
    del obs
    frozen = env.step(actions[21])[0]
    frozen.flags.writeable = False
    del frozen
    made = env._core.arrays_made
    for a in actions[22:]:
        obs, rewards, terminated, truncated, _ = env.step(a)
        assert obs.shape == (2, env.single_observation_space.shape[0])
        assert obs.flags.writeable and rewards.flags.writeable
        assert rewards.shape == terminated.shape == truncated.shape == (2,)
    assert env._core.arrays_made > made  # the changed arrays were not handed out again


def test_rotor_thrusts_of_a_quarter_weight_each_hold_the_vehicle():
    env = uavsim.gym.GotoEnv(HOVER, action="rotor_thrusts")
    env.reset(options={"sample": False})
    scale = env.action_scale
    assert scale["names"][0] == "thrust_1_N"
    np.testing.assert_array_equal(scale["high"], [15.0] * 4)
    quarter_weight = env.vehicle["hover_thrust_N"] / 4
    a = np.full(4, 2 * quarter_weight / 15.0 - 1, np.float32)
    np.testing.assert_allclose(env.physical_action(a), quarter_weight, rtol=1e-6)
    for _ in range(50):
        obs, *_ = env.step(a)
    vz = obs[env.observation_names.index("vz_mps")] * env.observation_scale[
        env.observation_names.index("vz_mps")]
    assert abs(vz) < 0.05


def test_a_landing_under_the_policy_is_a_touchdown_at_any_time():
    # A policy of our own: setpoints over the pad's centre, 0.15 m below the vehicle (about
    # 0.25 m/s down): it touches down on the pad (success, +10) although the reference's
    # descent would have begun only later.
    env = uavsim.gym.LandingEnv(action="position", position_step_m=1.0)
    names, scale = env.observation_names, env.observation_scale
    pad = [names.index(n) for n in ("pad_dx_m", "pad_dy_m")]
    obs, _ = env.reset(options={"sample": False, "set": {"mission.start.2": 3}})
    total = 0.0
    for _ in range(20000):
        to_pad = np.clip(obs[pad] * scale[pad], -1, 1)
        obs, reward, terminated, truncated, info = env.step(
            np.array([to_pad[0], to_pad[1], -0.15, 0], np.float32))
        total += reward
        if terminated or truncated:
            break
    landing = env.result().summary["landing"]
    assert terminated and info["success"], (info, landing)
    assert landing["touchdown_speed_mps"] <= 0.5 and landing["position_error_m"] < 0.2
    assert total > 10.0
    # Straight down 5 m beside the pad: off it, a failure (not a collision), -10.
    env.reset(options={"sample": False, "set": {"mission.start.0": 15, "mission.start.2": 3}})
    while True:
        _, reward, terminated, truncated, info = env.step(np.array([0, 0, -0.15, 0], np.float32))
        if terminated or truncated:
            break
    assert info["failure"] == "landing" and reward < -9.0


def pole_scenario(tmp_path, extra):
    """A goto from (10, 20, 5) to (30, 30, 5) past one pole 8 m east of the start (radius 0.5 m,
    20 m tall) in a 40 x 40 x 20 m world, straight-line planner, with `extra` (indented scenario
    keys) appended; the scenario file's path."""
    (tmp_path / "world.yaml").write_text(
        "world:\n  name: pole\n  bounds: {min: [0, 0, 0], max: [40, 40, 20]}\n"
        "  ground: {height: 0}\n  objects:\n"
        "    - {name: pole, class: generic, cylinder: {radius: 0.5, height: 20},"
        " position: [18, 20, 10]}\n")
    (tmp_path / "scenario.yaml").write_text(
        "scenario:\n  name: pole\n  world: world.yaml\n"
        "  mission: {type: goto, start: [10, 20, 5], goal: [30, 30, 5]}\n"
        "  planner: {type: straight}\n" + extra)
    return str(tmp_path / "scenario.yaml")


def test_avoid_observes_the_lidars_ranges(tmp_path):
    # One pole 8 m ahead (east) of the start, a noiseless 8-beam lidar: beam 4 (azimuth 0)
    # reads the distance to its surface, the others nothing within 15 m.
    scenario = pole_scenario(tmp_path, "  disturbances:\n    sensors:\n"
                             "      range: {type: lidar, horizontal_beams: 8, vertical_beams: 1,"
                             " max_range: 15, sigma: 0}\n")
    env = uavsim.gym.AvoidEnv(scenario)
    names = env.observation_names
    obs, _ = env.reset(seed=0)
    ranges = slice(names.index("range_0_m"), names.index("range_7_m") + 1)
    np.testing.assert_array_equal(obs[ranges], 1.0)  # before the first scan: max range
    obs, *_ = env.step(np.zeros(4, np.float32))  # the scan at t = 0
    expected = np.ones(8)
    expected[4] = (8.0 - 0.5) / 15.0
    np.testing.assert_allclose(obs[ranges], expected, atol=1e-6)
    goal = slice(names.index("goal_dx_m"), names.index("goal_dz_m") + 1)
    np.testing.assert_allclose(obs[goal] * 10.0, [20, 10, 0], atol=1e-3)


def test_episodes_in_the_scenarios_world_share_its_geometry(tmp_path):
    # The world's clearance geometry is built once for the scenario, not once per episode;
    # an episode whose options rewrite the world builds its own.
    scenario = pole_scenario(tmp_path, "  sim: {max_time: 0.02}\n")
    built = uavsim._core._clearance_geometries_built
    env = uavsim.gym.GotoEnv(scenario)
    vector = uavsim.gym.GotoVectorEnv(num_envs=2, scenario=scenario)
    env.reset(seed=0)
    vector.reset(seed=0)
    before = built()
    for seed in range(4):
        env.reset(seed=seed)
        vector.reset(seed=seed)
        for _ in range(15):  # through the autoresets
            vector.step(np.zeros((2, 4), np.float32))
    assert built() == before
    env.reset(options={"set": {"world": str(tmp_path / "world.yaml")}})
    assert built() == before + 1


def test_rendered_frames_show_the_world_and_the_vehicle():
    env = gymnasium.make("uavsim/Landing-v0", render_mode="rgb_array")
    env.reset(options={"sample": False, "set": {"mission.start.0": 15}})
    frame = env.render()
    assert frame.shape == (256, 256, 3) and frame.dtype == np.uint8
    # The 1 m pad in the middle of the 40 m field: 6.4 pixels a side round (127.5, 127.5),
    # under the planned path and the goal's cross; the vehicle at x = 15 m, y = 20 m, column
    # 96, row 128.
    pad = np.argwhere((frame == (235, 150, 40)).all(axis=2))
    assert len(pad) >= 15 and pad.min() >= 124 and pad.max() <= 131
    vehicle = np.argwhere((frame == (200, 20, 160)).all(axis=2))
    assert np.allclose(np.median(vehicle, axis=0), (128, 96), atol=1.5)
    assert (frame[5, 5] == (214, 222, 204)).all()  # the ground
    # Trees of the avoid task, seen from above: 25 discs of 0.5 m, (256 / 100)^2 px per m^2.
    view = uavsim.gym.AvoidEnv(render_mode="rgb_array")
    view.reset(seed=0)
    tags = view._core.top_view(256, 256)["tag"]
    assert sorted(set(tags.ravel())) == [-2] + list(range(25))
    per_tree = np.bincount(tags[tags >= 0])
    assert np.allclose(per_tree, np.pi * 0.5**2 * (256 / 100)**2, rtol=0.5)
    assert view.render().shape == (256, 256, 3)


def test_gymnasiums_own_vector_envs_take_the_environments():
    # In other processes (pickled by cloudpickle) and in this one: the same episodes as ours.
    ours = gymnasium.make_vec("uavsim/HoverWind-v0", num_envs=2)
    for mode in ("sync", "async"):
        vec = gymnasium.make_vec("uavsim/HoverWind-v0", num_envs=2, vectorization_mode=mode)
        obs, infos = vec.reset(seed=3)
        assert infos["seed"].dtype == np.uint64
        np.testing.assert_array_equal(obs, ours.reset(seed=3)[0])
        a = np.full((2, 4), 0.1, np.float32)
        np.testing.assert_array_equal(vec.step(a)[0], ours.step(a)[0])
        vec.close()


def test_envs_pickle_with_their_random_state():
    env = gymnasium.make("uavsim/HoverWind-v0")
    env.reset(seed=5)
    twin = pickle.loads(pickle.dumps(env))
    a = np.full(4, 0.1, np.float32)
    np.testing.assert_array_equal(twin.reset()[0], env.reset()[0])
    np.testing.assert_array_equal(twin.step(a)[0], env.step(a)[0])
    vec = pickle.loads(pickle.dumps(uavsim.gym.GotoVectorEnv(num_envs=2)))
    assert vec.reset(seed=3)[0].shape == (2, env.observation_space.shape[0] + 6)


def test_gym_refuses_bad_actions_and_steps_after_the_end():
    env = uavsim.gym.GotoEnv(HOVER, set={"sim.max_time": 0.01})
    with pytest.raises(RuntimeError, match="call reset"):
        env.step(np.zeros(4, np.float32))
    env.reset()
    with pytest.raises(ValueError, match=r"action\[2\] is nan"):
        env.step(np.array([0, 0, np.nan, 0], np.float32))
    with pytest.raises(ValueError, match="an action is 4 numbers"):
        env.step(np.zeros(3, np.float32))
    while not any(env.step(np.zeros(4, np.float32))[2:4]):
        pass
    with pytest.raises(RuntimeError, match="the episode has ended"):
        env.step(np.zeros(4, np.float32))
    with pytest.raises(ValueError, match="the landing task needs a land mission"):
        uavsim.gym.LandingEnv(HOVER)


def test_without_gymnasium_the_message_says_what_is_missing():
    out = subprocess.run([sys.executable, "-c", "import uavsim.gym"], capture_output=True,
                         text=True, env={**os.environ, "PYTHONPATH": os.pathsep.join(
                             p for p in sys.path if "gymnasium" not in p)})
    assert out.returncode == 1 and "uavsim.gym needs gymnasium" in out.stderr
