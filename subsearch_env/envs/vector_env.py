"""The native batched SubSearch-v0 (Gymnasium VectorEnv); its SB3 twin is in :mod:`.sb3`.

Both wrap one :class:`~.engine.SearchEngine` of N envs: one compiled call steps them all.
Autoreset follows Gymnasium's NEXT_STEP mode: the step after an episode ends resets that env
(its reward 0, flags False) instead of moving it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ..scenario import Scenario
from .engine import SearchEngine
from .inputs import as_seed, check_actions
from .search_env import make_config, v1_config

__all__ = ["SubSearchVectorEnv", "make_vector_v1"]


def _one_device(actions: np.ndarray) -> np.ndarray:
    """(N, 2) or (N,) actions in the engine's (E, A = 1, ...) layout."""
    return actions.reshape((actions.shape[0], 1) + actions.shape[1:])


class SubSearchVectorEnv(VectorEnv):
    """N SubSearch-v0 episodes stepped together; same dynamics and seeds as N single envs.

    ``reset(seed=s)`` seeds env i with ``s + i``, exactly as N single envs reset with those
    seeds, so the two give the same trajectories.
    """

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(
        self, num_envs: int = 1, scenario: Scenario | str | Path = "ionian", **config: Any
    ) -> None:
        self.config = make_config(**config)
        self.engine = SearchEngine(scenario, self.config, n_episodes=num_envs)
        self.num_envs = num_envs
        self.single_observation_space = self.engine.single_observation_space
        self.single_action_space = self.engine.single_action_space
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self._rngs: list[np.random.Generator] = []
        self._needs_reset = np.zeros(num_envs, dtype=bool)

    def reset(
        self, *, seed: int | list[int | None] | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is None:
            seeds: list[int | None] = [None] * self.num_envs
        elif isinstance(seed, (list, tuple)) or (isinstance(seed, np.ndarray) and seed.ndim == 1):
            seeds = [as_seed(s, f"seed[{i}]") for i, s in enumerate(seed)]
        else:
            first = as_seed(seed)  # refuses all but an integer
            seeds = [first + i for i in range(self.num_envs)]
        if len(seeds) != self.num_envs:
            raise ValueError(f"seed: needs {self.num_envs} values, got {len(seeds)}")
        self._rngs = [np.random.default_rng(s) for s in seeds]
        self._needs_reset[:] = False
        obs = self._reset_rows(np.ones(self.num_envs, dtype=bool))
        return obs, self.engine.info()

    def _reset_rows(self, mask: np.ndarray) -> np.ndarray:
        # Each env draws from its own generator, as a single env seeded alike would.
        return self.engine.reset(mask, self._rngs)[:, 0]

    def step(
        self, actions: Any
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        if not self._rngs:
            raise RuntimeError("step() called before reset(): call reset() first")
        restart = self._needs_reset.copy()
        discrete = self.config.action_type == "discrete"
        actions = check_actions(actions, self.action_space.shape, discrete)
        if discrete:
            actions = np.where(restart, 8, actions)
        engine = self.engine
        engine.advance(_one_device(actions))
        s = engine.state
        reward = s.reward.copy()
        terminated, truncated = s.terminated.copy(), s.truncated.copy()
        # One copy of the observations a step, the reset's where episodes restart: at 1,024
        # envs a copy is ~1 MB, which malloc may map afresh page by page, and two made the
        # searching benchmark ~1.35x slower.
        if restart.any():
            obs = self._reset_rows(restart)
            reward[restart] = 0.0
            terminated[restart] = False
            truncated[restart] = False
        else:
            obs = s.obs[:, 0].copy()
        self._needs_reset = terminated | truncated
        return obs, reward, terminated, truncated, engine.info()


def make_vector_v1(
    num_envs: int = 1, scenario: Scenario | str | Path = "ionian", **config: Any
) -> SubSearchVectorEnv:
    """``gymnasium.make_vec("SubSearch-v1", num_envs, vectorization_mode="vector_entry_point")``."""
    return SubSearchVectorEnv(num_envs, scenario, **v1_config(config))
