"""The environments RLlib's env runners build, by name, from a run's ``env`` section.

Ray starts each env runner in a process of its own and builds its envs there from a name and
a mapping (``env_config``), so both envs here are made from plain data:

- :class:`GeneratorSearchEnv` (``"subsearch-generator"``): one device searching the scenario
  generator's ``train`` seas, a Gymnasium env. It holds a small pool of scenes
  (:class:`~agents.scene_pool.ScenePool`, drifted in its own process: a runner's clouds land
  in the shared disk cache, so a second run, or a runner holding the same seeds, loads them)
  and plays each episode on a scene drawn from the pool, with SubSearch-v1's observation and
  cell actions on that scene's grid (:mod:`agents.cells`). Env ``k`` of the run (runner and
  vector index) holds the train seeds ``seed + k``, ``seed + k + K``, ... for K envs in all,
  so no two envs hold one scene; after every ``refresh_every_episodes`` episodes it replaces
  ``pool_refresh`` of its scenes by its next seeds.
- ``"subsearch-fleet"``: multi_search_v0 (``env.devices``) through RLlib's
  ``ParallelPettingZooEnv``, each agent's action a waypoint (:class:`WaypointFleet`).

Both turn the policy's actions into the engine's velocity commands the way the saved
policies' ``predict`` does (:mod:`agents.rllib_policy`), so a trained policy drives the
unwrapped envs of ``subsearch evaluate``.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from pettingzoo.utils.wrappers import BaseParallelWrapper

from subsearch_env.config import from_mapping
from subsearch_env.envs.generator_config import load_generator
from subsearch_env.envs.suites import TRAIN_SEEDS_FROM

from .actions import waypoint_commands
from .config import EnvSection

__all__ = [
    "FLEET_ENV",
    "GENERATOR_ENV",
    "GeneratorSearchEnv",
    "WaypointFleet",
    "make_fleet_env",
    "register_envs",
]

GENERATOR_ENV = "subsearch-generator"
FLEET_ENV = "subsearch-fleet"


def _context(env_config: Any) -> tuple[dict[str, Any], int, int]:
    """The run's env mapping, this env's index among all of the run's envs, and their count
    (RLlib's ``EnvContext``: ``worker_index`` 1..N for remote runners, 0 for the local one)."""
    mapping = dict(env_config)
    runners = max(int(getattr(env_config, "num_workers", 0)), 1)
    per_runner = int(mapping.pop("envs_per_env_runner", 1))
    runner = max(int(getattr(env_config, "worker_index", 1)), 1) - 1
    index = runner * per_runner + int(getattr(env_config, "vector_index", 0))
    return mapping, index, runners * per_runner


class GeneratorSearchEnv(gym.Env):
    """One device on the generator's train seas, a scene per episode (module docstring).

    ``env_config``: ``{"env": <EnvSection mapping>, "seed": int, "envs_per_env_runner": int,
    "refresh_every_episodes": int}`` (RLlib adds the runner's indices). Observation:
    SubSearch-v1's; actions: the cells of it.
    """

    metadata = {"render_modes": []}

    def __init__(self, env_config: Any) -> None:
        from .scene_pool import ScenePool

        mapping, index, count = _context(env_config)
        section = from_mapping(EnvSection, mapping["env"])
        name = "generator" if section.generator == "shipped" else section.generator
        self.pool = ScenePool(
            load_generator(name), section.config, section.pool_size,
            TRAIN_SEEDS_FROM + int(mapping.get("seed", 0)) + index,
            section.pool_refresh, workers=0, teacher="greedy", stride=count,
        )  # fmt: skip
        self._refresh_every = int(mapping.get("refresh_every_episodes", section.pool_size))
        engine = self.pool.layout_engine
        self.observation_space = engine.single_observation_space
        self.action_space = gym.spaces.Discrete(self.pool.scenes[0].geometry.n_actions)
        self._scene = None
        self._episodes = 0
        self._all = np.ones(1, dtype=bool)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        if self._scene is not None:
            self._scene.busy = False
            self._episodes += 1
            if self._episodes % self._refresh_every == 0:
                self.pool.refresh()
        self._scene = self.pool.take(self.np_random)
        obs = self._scene.engine.reset(self._all, self.np_random)[0, 0]
        self._obs = obs.copy()
        return self._obs, {}

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        scene = self._scene
        cell = np.asarray(action, dtype=np.int64).reshape(1)
        if not (0 <= cell[0] < self.action_space.n):
            raise ValueError(f"action = {action!r}: a cell index in [0, {self.action_space.n})")
        waypoint = scene.geometry.waypoints(self._obs[None], cell)
        command = waypoint_commands(self._obs[None], waypoint).astype(np.float64)
        engine = scene.engine
        engine.run(command.reshape(1, 1, 2))
        s = engine.state
        self._obs = s.obs[0, 0].copy()
        info = engine.info_rows()[0]
        return self._obs, float(s.reward[0]), bool(s.terminated[0]), bool(s.truncated[0]), info

    def close(self) -> None:
        self.pool.close()


class WaypointFleet(BaseParallelWrapper):
    """A fleet env whose agents' actions are waypoints (grid half-extents, in [-1, 1]) that
    each device heads for at cruise speed, as :class:`~agents.train.WaypointActions`."""

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None) -> Any:
        obs, infos = self.env.reset(seed=seed, options=options)
        self._obs = dict(obs)
        return obs, infos

    def step(self, actions: dict[str, Any]) -> Any:
        commands = {
            agent: waypoint_commands(
                self._obs[agent][None], np.clip(np.asarray(a, np.float64), -1, 1).reshape(1, 2)
            )[0]
            for agent, a in actions.items()
        }
        obs, rewards, terminations, truncations, infos = self.env.step(commands)
        self._obs.update(obs)
        return obs, rewards, terminations, truncations, infos


def make_fleet_env(env_config: Any) -> Any:
    """RLlib's multi-agent env of the run's fleet (``env_config`` as for the generator's)."""
    from ray.rllib.env.wrappers.pettingzoo_env import ParallelPettingZooEnv

    from subsearch_env import multi_search_v0

    mapping, _, _ = _context(env_config)
    section = from_mapping(EnvSection, mapping["env"])
    env = multi_search_v0.parallel_env(
        scenario=section.scenario, devices=section.devices, n_targets=section.n_targets,
        convoy=section.convoy, **section.kwargs(),
    )  # fmt: skip
    return ParallelPettingZooEnv(WaypointFleet(env))


def register_envs() -> None:
    """Register both envs with Ray (in the driver: Ray ships the creators to the runners)."""
    from ray.tune.registry import register_env

    register_env(GENERATOR_ENV, GeneratorSearchEnv)
    register_env(FLEET_ENV, make_fleet_env)
