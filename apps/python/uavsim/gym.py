"""Gymnasium environments on uavsim's flights, for reinforcement learning (needs gymnasium).

Importing this module registers, with ``gymnasium.register``::

    uavsim/Goto-v0        track the planned reference to a goal        scenarios/gym_goto.yaml
    uavsim/HoverWind-v0   hold a point in gusty wind                   scenarios/gym_hover_wind.yaml
    uavsim/Landing-v0     touch down on a 1 m pad                      scenarios/gym_landing.yaml
    uavsim/Avoid-v0       reach a goal through trees, seen by a lidar  scenarios/gym_avoid.yaml

so that ``gymnasium.make("uavsim/Goto-v0")`` and ``gymnasium.make_vec("uavsim/Goto-v0",
num_envs=8)`` (a vector environment stepping the flights on C++ threads, the GIL released)
work. One step is one control period of the flight (``action_repeat`` periods with it set),
the physics exactly the flight `uavsim run` flies. Each reset draws a new episode from the
scenario's ``monte_carlo`` block (its variations and random obstacles: a batch's distribution
is the training distribution); ``options={"batch_run": k}`` flies run k of the batch exactly.
Any scenario can be given instead of the task's own (``scenario=``). docs/python.md documents
the observations, actions and rewards.
"""
from __future__ import annotations

import os
from typing import Any

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.utils import seeding
    from gymnasium.vector import AutoresetMode, VectorEnv
    from gymnasium.vector.utils import batch_space
except ImportError as error:  # pragma: no cover - depends on the interpreter's packages
    raise ImportError(
        "uavsim.gym needs gymnasium 1.x (pip install gymnasium, or its package on sys.path); "
        "the rest of uavsim works without it") from error

from . import _core
from ._data import DATA_DIR
from ._render import TopView, frame_shape

__all__ = ["FlightEnv", "FlightVectorEnv", "GotoEnv", "HoverWindEnv", "LandingEnv", "AvoidEnv",
           "GotoVectorEnv", "HoverWindVectorEnv", "LandingVectorEnv", "AvoidVectorEnv",
           "scenario_path", "ENV_IDS"]


def scenario_path(name: str) -> str:
    """The path of one of the package's scenarios (scenarios/NAME)."""
    return os.path.join(DATA_DIR, "scenarios", name)


def _scenario(scenario, set_values) -> _core.Scenario:
    if isinstance(scenario, _core.Scenario):
        if set_values:
            scenario = _core.load_scenario(scenario.file, set={**scenario.sets, **set_values})
        return scenario
    return _core.load_scenario(os.fspath(scenario), set=dict(set_values or {}))


def _episode_seed(rng: np.random.Generator) -> int:
    return int(rng.integers(0, 2**64, dtype=np.uint64))


def _merge_infos(env_infos, num_envs: int) -> dict[str, Any]:
    """Per-environment dicts (or None) as gymnasium's vector infos: one array per key and
    a "_key" mask of the environments that have it."""
    infos: dict[str, Any] = {}
    for i, info in enumerate(env_infos):
        for key, value in (info or {}).items():
            if key not in infos:
                dtype = {"t": np.float64, "success": bool, "seed": np.uint64}.get(key, object)
                infos[key] = np.zeros(num_envs, dtype=dtype)
                if dtype is object:
                    infos[key][:] = None
                infos["_" + key] = np.zeros(num_envs, dtype=bool)
            infos[key][i] = value
            infos["_" + key][i] = True
    return infos


class _Spaces:
    """What the task's core says of its observation and action (shared by both kinds of env)."""

    def _set_spaces(self, core) -> None:
        layout = core.observation_layout
        self.observation_names: tuple[str, ...] = tuple(layout["names"])
        self.observation_scale: np.ndarray = layout["scale"]
        self._single_observation_space = spaces.Box(
            low=layout["low"].astype(np.float32), high=layout["high"].astype(np.float32),
            dtype=np.float32)
        self._single_action_space = spaces.Box(-1.0, 1.0, (4,), np.float32)

    @property
    def action_scale(self) -> dict:
        """The action's physical meaning this episode: names (with units) and the values of
        a = -1 (low) and a = +1 (high); linear in between (clipped outside [-1, 1])."""
        return self._core.action_layout

    def physical_action(self, action) -> np.ndarray:
        """The physical command (action_scale's units) an action in [-1, 1] stands for."""
        scale = self.action_scale
        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        return scale["low"] + (a + 1.0) / 2.0 * (scale["high"] - scale["low"])

    @property
    def scenario(self) -> _core.Scenario:
        """The scenario episodes are drawn from (as loaded)."""
        return self._core.scenario

    @property
    def vehicle(self) -> dict:
        """The vehicle's constants (mass, hover and maximum thrust, ...): Scenario.vehicle."""
        return self._core.scenario.vehicle


class FlightEnv(_Spaces, gymnasium.Env):
    """A flight of ``scenario`` as a gymnasium environment of task ``task``.

    Args:
        scenario: a scenario file or a uavsim.Scenario (default: the task's own).
        task: goto, hover, landing or avoid (the subclasses fix it).
        action: "position" (a setpoint offset from the estimated position, +-position_step_m
            per axis, and a yaw offset of +-pi/2, for the cascade), "rates" (collective thrust
            from 4 min to 4 max rotor thrust, body rates up to the attitude loop's limits, for
            the rate loop and mixer) or "rotor_thrusts" (each rotor from min to max thrust);
            all normalised to [-1, 1]: ``action_scale`` says what -1 and +1 mean.
        observation: "truth" or "estimate" (the EKF's with controller.estimator ekf).
        render_mode: None or "rgb_array" (a top view of the world, north up).
        set: --set values applied to the scenario.
        position_step_m: the largest setpoint offset per axis of the "position" action.
        action_repeat: control periods one step holds its action for (rewards summed).
        render_size: the width of a rendered frame in pixels.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}
    task = "goto"
    default_scenario = "gym_goto.yaml"

    def __init__(self, scenario=None, *, task: str | None = None, action: str = "position",
                 observation: str = "truth", render_mode: str | None = None,
                 set: dict | None = None, position_step_m: float = 2.0,
                 action_repeat: int = 1, render_size: int = 256):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of "
                             f"{self.metadata['render_modes']}, got {render_mode!r}")
        self._args = dict(scenario=scenario, task=task, action=action, observation=observation,
                          render_mode=render_mode, set=set, position_step_m=position_step_m,
                          action_repeat=action_repeat, render_size=render_size)
        self.task = task or self.task
        loaded = _scenario(scenario if scenario is not None
                           else scenario_path(self.default_scenario), set)
        self._core = _core._GymCore(loaded, self.task, action, observation,
                                    float(position_step_m), int(action_repeat))
        self._set_spaces(self._core)
        self.observation_space = self._single_observation_space
        self.action_space = self._single_action_space
        self.render_mode = render_mode
        self._render_size = int(render_size)
        self._view: TopView | None = None
        self._started = False
        if render_mode is None and type(self).step is FlightEnv.step:
            # Nothing to record: step() is the core's, without a Python frame (a step's
            # C++ is a microsecond or two). A subclass's own step() is left as it is.
            self.step = self._core.step

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        """A new episode: a draw from the scenario's monte_carlo distribution (seed restarts
        np_random, whose next draws pick the episode). options: {"batch_run": k} flies run k of
        the batch exactly, {"sample": False} the scenario as loaded (its sim.seed: the flight
        of uavsim.run), {"set": {key: value}} --set values for this episode. The info says
        the episode's seed, batch_run and sampled values."""
        super().reset(seed=seed)
        obs, info = self._core.reset(_episode_seed(self.np_random), options)
        self._started = True
        self._view = None
        if self.render_mode is not None:
            self._new_view()
        return obs, info

    def step(self, action):
        """One step: (observation, reward, terminated, truncated, info), info holding t (s),
        success and failure (None, or the contract's name once the flight ended)."""
        out = self._core.step(action)
        if self._view is not None:
            self._view.record(self._core.vehicle_state())
        return out

    def render(self):
        """An RGB frame (height, width, 3) of the episode seen from above (rgb_array)."""
        if self.render_mode is None:
            gymnasium.logger.warn("render() without a render_mode: make the env with "
                                  "render_mode='rgb_array'")
            return None
        if not self._started:
            raise gymnasium.error.ResetNeeded("call reset() before render()")
        if self._view is None:
            self._new_view()
        return self._view.frame(self._core.vehicle_state())

    def close(self):
        self._view = None

    def result(self) -> _core.Result:
        """The episode's flight so far as a uavsim.Result (the whole once ended)."""
        return self._core.result()

    def _new_view(self) -> None:
        height, width = frame_shape(self.scenario.bounds, self._render_size)
        self._view = TopView(self._core.top_view(width, height), self._core.episode_geometry())
        self._view.record(self._core.vehicle_state())

    # Pickled as its arguments and its random state (not its episode: reset() after loading).
    def __getstate__(self):
        return {"args": self._args, "np_random": self._np_random, "spec": self.spec}

    def __setstate__(self, state):
        self.__init__(**state["args"])
        self._np_random = state["np_random"]
        self.spec = state["spec"]


class FlightVectorEnv(_Spaces, VectorEnv):
    """num_envs flights of a task stepped at once on C++ threads, the GIL released.

    The arguments are FlightEnv's, with threads (0: one per core) and copy (as gymnasium's
    SyncVectorEnv's: True, a new observation array each reset and step; False, one array
    written in place, which a later step overwrites). Sub-environment i of
    reset(seed=s) draws its episodes as FlightEnv(...).reset(seed=s + i) would, bit for bit. A
    finished episode is reset at the next step (gymnasium's next-step autoreset). Between
    steps the threads wait spinning for up to 50 microseconds, then sleep; where they hardly
    help (busy cores), the calling thread steps the flights alone for a while.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 25,
                "autoreset_mode": AutoresetMode.NEXT_STEP}
    task = "goto"
    default_scenario = "gym_goto.yaml"

    def __init__(self, num_envs: int = 1, scenario=None, *, task: str | None = None,
                 action: str = "position", observation: str = "truth",
                 render_mode: str | None = None, set: dict | None = None,
                 position_step_m: float = 2.0, action_repeat: int = 1, threads: int = 0,
                 render_size: int = 256, copy: bool = True):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be None or one of "
                             f"{self.metadata['render_modes']}, got {render_mode!r}")
        self._args = dict(num_envs=num_envs, scenario=scenario, task=task, action=action,
                          observation=observation, render_mode=render_mode, set=set,
                          position_step_m=position_step_m, action_repeat=action_repeat,
                          threads=threads, render_size=render_size, copy=copy)
        self.task = task or self.task
        loaded = _scenario(scenario if scenario is not None
                           else scenario_path(self.default_scenario), set)
        self._core = _core._VectorCore(loaded, int(num_envs), self.task, action, observation,
                                       float(position_step_m), int(action_repeat), int(threads),
                                       _episode_seed, _merge_infos, bool(copy))
        self.copy = bool(copy)
        self.num_envs = int(num_envs)
        self._set_spaces(self._core)
        self.single_observation_space = self._single_observation_space
        self.single_action_space = self._single_action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = render_mode
        self._render_size = int(render_size)
        self._rngs: list[np.random.Generator | None] = [None] * self.num_envs
        self._views: list[TopView | None] = [None] * self.num_envs
        self._started = False
        if render_mode is None and type(self).step is FlightVectorEnv.step:
            # Nothing to record: step() is the core's, without a Python frame.
            self.step = self._core.step

    @property
    def threads(self) -> int:
        """The C++ threads the flights are stepped on (the caller's included)."""
        return self._core.threads

    @property
    def helped_share(self) -> float:
        """The share of the flights' steps so far that the other threads ran (the calling
        thread runs what they have not started: on busy cores, most)."""
        return self._core.helped_share

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict | None = None):
        """Resets every environment; seed: an int s (environment i: s + i), a list of one per
        environment, or None. options as FlightEnv.reset's; "batch_run" may be an int k
        (environment i flies run k + i) or a list of one run per environment."""
        if seed is None or isinstance(seed, (int, np.integer)):
            seeds = [None if seed is None else int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed: one per environment ({self.num_envs}), got {len(seeds)}")
        for i, s in enumerate(seeds):
            if s is not None or self._rngs[i] is None:
                self._rngs[i], _ = seeding.np_random(s)
        self._np_random = self._rngs[0]
        per_env = self._options_per_env(options)
        episode_seeds = np.array([_episode_seed(rng) for rng in self._rngs], dtype=np.uint64)
        obs, env_infos = self._core.reset(episode_seeds, per_env, self._rngs)
        infos = _merge_infos(env_infos, self.num_envs)
        self._started = True
        self._views = [None] * self.num_envs
        return obs, infos

    def step(self, actions):
        """Steps every environment (those that finished at the last step are reset instead:
        their observation is the new episode's first, reward 0, its seed drawn from the
        environment's np_random). infos is empty unless an episode ended (its t, success,
        failure) or began (its seed, batch_run, sampled) at this step, each key with its
        "_key" mask."""
        out = self._core.step(actions)
        if self.render_mode is not None:
            began = out[4].get("_seed")
            for i, view in enumerate(self._views):
                if began is not None and began[i]:
                    self._views[i] = None
                elif view is not None:
                    view.record(self._core.vehicle_state(i))
        return out

    def render(self):
        """A tuple of one RGB frame per environment (rgb_array)."""
        if self.render_mode is None:
            return None
        if not self._started:
            raise gymnasium.error.ResetNeeded("call reset() before render()")
        frames = []
        for i in range(self.num_envs):
            if self._views[i] is None:
                height, width = frame_shape(self.scenario.bounds, self._render_size)
                self._views[i] = TopView(self._core.top_view(i, width, height),
                                         self._core.episode_geometry(i))
            frames.append(self._views[i].frame(self._core.vehicle_state(i)))
        return tuple(frames)

    def close_extras(self, **kwargs):
        self._views = [None] * self.num_envs

    def _options_per_env(self, options):
        if options is None:
            return [None] * self.num_envs
        runs = options.get("batch_run")
        if runs is None:
            return [options] * self.num_envs
        if isinstance(runs, (int, np.integer)):
            runs = [int(runs) + i for i in range(self.num_envs)]
        runs = list(runs)
        if len(runs) != self.num_envs:
            raise ValueError(f"batch_run: one per environment ({self.num_envs}), got {len(runs)}")
        return [{**options, "batch_run": run} for run in runs]

    def __getstate__(self):
        return {"args": self._args, "spec": self.spec}

    def __setstate__(self, state):
        self.__init__(**state["args"])
        self.spec = state["spec"]


def _task(name: str, task: str, scenario: str, doc: str):
    env = type(f"{name}Env", (FlightEnv,), {"task": task, "default_scenario": scenario,
                                           "__doc__": doc + "\n\n" + FlightEnv.__doc__})
    vector = type(f"{name}VectorEnv", (FlightVectorEnv,),
                  {"task": task, "default_scenario": scenario,
                   "__doc__": doc + " (vector)\n\n" + FlightVectorEnv.__doc__})
    env.__module__ = vector.__module__ = __name__
    return env, vector


GotoEnv, GotoVectorEnv = _task(
    "Goto", "goto", "gym_goto.yaml",
    "Track the planned reference from a random start to a random goal over open ground.")
HoverWindEnv, HoverWindVectorEnv = _task(
    "HoverWind", "hover", "gym_hover_wind.yaml",
    "Hold a point against a random mean wind with turbulence and a gust.")
LandingEnv, LandingVectorEnv = _task(
    "Landing", "landing", "gym_landing.yaml",
    "Touch down on a 1 m pad from a random point above and beside it.")
AvoidEnv, AvoidVectorEnv = _task(
    "Avoid", "avoid", "gym_avoid.yaml",
    "Reach the goal through randomly planted trees the planner does not know, seen by a "
    "32-beam lidar whose ranges are in the observation.")

ENV_IDS = ("uavsim/Goto-v0", "uavsim/HoverWind-v0", "uavsim/Landing-v0", "uavsim/Avoid-v0")
for _id, _env, _vector in zip(ENV_IDS, (GotoEnv, HoverWindEnv, LandingEnv, AvoidEnv),
                              (GotoVectorEnv, HoverWindVectorEnv, LandingVectorEnv,
                               AvoidVectorEnv)):
    if _id not in gymnasium.registry:
        gymnasium.register(id=_id, entry_point=f"{__name__}:{_env.__name__}",
                           vector_entry_point=f"{__name__}:{_vector.__name__}")
