"""Stable-Baselines3 ``VecEnv`` adapters over one engine (this module imports SB3 and torch).

One adapter serves both envs: E episodes of A devices are E A SB3 envs, slot e A + a being
device a of episode e, so a policy shared by every device trains on them all. SubSearch-v0's
adapter is the case A = 1.

SB3's autoreset: ``done`` = the episode's end (terminated or truncated), for all its slots at
once; the episode is reset at once and its last observation goes to
``info["terminal_observation"]``, with ``info["TimeLimit.truncated"]``. Every slot receives
its episode's team reward. A spent device's slot stays until its episode ends (its actions do
nothing, it observes its time left as 0 and keeps the team reward), so its earlier actions are
credited with the team's later outcome: SB3 needs a fixed number of envs. Episode e draws from
``seed + e``.

A slot's finished episode is reported as SB3's ``Monitor`` and ``VecMonitor`` report it,
``info["episode"] = {"r": return, "l": length, "t": seconds since the VecEnv was built}``, so
SB3 logs ``rollout/ep_rew_mean`` and ``ep_len_mean`` without a wrapper (a ``VecMonitor``
around it writes the same keys over them).
"""

from __future__ import annotations

import time
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvStepReturn

from ..drift.interaction import ConvoyConfig
from ..scenario import Scenario
from .engine import SearchEngine
from .inputs import as_seed, check_actions
from .multi_env import DEFAULT_FLEET, env_config, make_engine
from .search_env import make_config

__all__ = ["EngineVecEnv", "MultiSearchVecEnvSB3", "OneObjectVecEnv", "SubSearchVecEnvSB3"]


class OneObjectVecEnv(VecEnv):
    """A ``VecEnv`` whose envs are one object: attributes and methods are its own, for every
    index; nothing wraps the envs inside."""

    def get_attr(self, attr_name: str, indices: Any = None) -> list[Any]:
        return [getattr(self, attr_name)] * len(self._indices(indices))

    def set_attr(self, attr_name: str, value: Any, indices: Any = None) -> None:
        setattr(self, attr_name, value)

    def env_method(
        self, method_name: str, *args: Any, indices: Any = None, **kwargs: Any
    ) -> list[Any]:
        return [getattr(self, method_name)(*args, **kwargs)] * len(self._indices(indices))

    def env_is_wrapped(self, wrapper_class: type, indices: Any = None) -> list[bool]:
        return [False] * len(self._indices(indices))

    def _indices(self, indices: Any) -> list[int]:
        if indices is None:
            return list(range(self.num_envs))
        return [indices] if isinstance(indices, int) else list(indices)


class EngineVecEnv(OneObjectVecEnv):
    """The SB3 ``VecEnv`` of an engine's E episodes x A devices (module docstring)."""

    def __init__(self, engine: SearchEngine, seed: int = 0) -> None:
        self.engine = engine
        self.config = engine.config
        self.n_episodes, self.n_agents = engine.n_episodes, engine.n_agents
        self.render_mode = None
        super().__init__(
            self.n_episodes * self.n_agents,
            engine.single_observation_space,
            engine.single_action_space,
        )
        self.seed(seed)
        self._actions: np.ndarray | None = None
        self._discrete = self.config.action_type == "discrete"
        # SB3's batch of actions: one per slot
        self._actions_shape = (self.num_envs, *engine.single_action_space.shape)
        self._started = False
        # Monitor's figures of each slot's running episode (what it sums: the rewards SB3 gets)
        self._t_start = time.time()
        self._episode_return = np.zeros(self.num_envs)
        self._episode_length = np.zeros(self.num_envs, dtype=np.int64)

    def _reset_rows(self, mask: np.ndarray) -> np.ndarray:
        return self.engine.reset(mask, self._rngs).reshape(self.num_envs, -1)

    def reset(self) -> np.ndarray:
        self._started = True
        self._episode_return[:] = 0.0
        self._episode_length[:] = 0
        return self._reset_rows(np.ones(self.n_episodes, dtype=bool))

    def seed(self, seed: int | None = None) -> list[int | None]:
        """Seed episode e with ``seed + e`` from the next reset; None draws a seed from numpy's
        global generator, as SB3's own VecEnvs do (so ``set_random_seed`` fixes it)."""
        base = as_seed(seed)
        if base is None:
            # numpy's global generator, which SB3's set_random_seed seeds
            base = int(np.random.randint(0, np.iinfo(np.uint32).max, dtype=np.uint32))  # noqa: NPY002
        self._rngs = [np.random.default_rng(base + e) for e in range(self.n_episodes)]
        return [base + e for e in range(self.n_episodes)]

    def step_async(self, actions: np.ndarray) -> None:
        if not self._started:
            raise RuntimeError("step() called before reset(): call reset() first")
        self._actions = check_actions(actions, self._actions_shape, self._discrete)

    def step_wait(self) -> VecEnvStepReturn:
        engine, agents = self.engine, self.n_agents
        actions = self._actions
        engine.advance(actions.reshape((self.n_episodes, agents) + actions.shape[1:]))
        # the step's outputs are read from the engine's buffers, copied once each
        s = engine.state
        ended = s.terminated | s.truncated
        # One dict per episode from whole columns, then a copy per slot (a slot's dict is its
        # own: wrappers add keys): E A dicts of numpy scalars would cost more than the step.
        infos = engine.info_rows()
        reward = s.reward.astype(np.float32)
        if agents > 1:
            infos = [dict(row) for row in infos for _ in range(agents)]
            reward, done = np.repeat(reward, agents), np.repeat(ended, agents)
        else:
            done = ended
        self._episode_return += reward
        self._episode_length += 1
        if not ended.any():
            return s.obs.reshape(self.num_envs, -1).copy(), reward, done, infos
        obs = s.obs.reshape(self.num_envs, -1)  # the ended episodes' last observations
        elapsed_s = round(time.time() - self._t_start, 6)
        for slot in np.flatnonzero(done):
            e = slot // agents
            infos[slot]["terminal_observation"] = obs[slot].copy()
            infos[slot]["TimeLimit.truncated"] = bool(s.truncated[e] and not s.terminated[e])
            infos[slot]["episode"] = {
                "r": float(self._episode_return[slot]),
                "l": int(self._episode_length[slot]),
                "t": elapsed_s,
            }
        self._episode_return[done] = 0.0
        self._episode_length[done] = 0
        return self._reset_rows(ended), reward, done, infos

    def close(self) -> None:
        pass


class SubSearchVecEnvSB3(EngineVecEnv):
    """SubSearch-v0 as an SB3 ``VecEnv`` of ``num_envs`` episodes, one compiled step for all."""

    def __init__(
        self,
        num_envs: int = 1,
        scenario: Scenario | str | Path = "ionian",
        seed: int = 0,
        **config: Any,
    ) -> None:
        super().__init__(SearchEngine(scenario, make_config(**config), n_episodes=num_envs), seed)


class MultiSearchVecEnvSB3(EngineVecEnv):
    """The multi-device env as an SB3 ``VecEnv`` of ``n_episodes`` x devices slots."""

    def __init__(
        self,
        n_episodes: int = 1,
        scenario: Scenario | str | Path = "ionian",
        devices: Sequence[str] = DEFAULT_FLEET,
        n_targets: int = 1,
        convoy: ConvoyConfig | Mapping[str, Any] | None = None,
        seed: int = 0,
        **config: Any,
    ) -> None:
        engine = make_engine(scenario, env_config(config), n_episodes, devices, n_targets, convoy)
        super().__init__(engine, seed)
