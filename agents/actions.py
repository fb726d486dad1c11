"""What the action kinds of ``ppo.actions`` share: a point of the belief to head for.

A waypoint policy names the point; a cell policy names a cell of its observation
(:mod:`agents.cells`). Either way the device heads for a point at cruise speed, so each kind
is a way to turn (observation, action) into the env's velocity commands, ``commands``. That
one method makes both the training env's wrapper (:class:`CommandActions`) and the saved
policy's ``predict`` (:class:`CommandPolicy`), so a saved model drives the unwrapped env.
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from subsearch_env.envs.types import Own

__all__ = ["AT_WAYPOINT", "CommandActions", "CommandPolicy", "waypoint_commands"]

AT_WAYPOINT = 1e-6  # grid half-extents


def waypoint_commands(obs: np.ndarray, waypoints: np.ndarray) -> np.ndarray:
    """Velocity commands (N, 2) of unit norm toward ``waypoints`` (N, 2), from ``obs`` (N, D).

    Both positions are in the observation's frame (``Own.X``, ``Own.Y``: grid half-extents from
    the belief grid's centre); a device already at its waypoint (within ``AT_WAYPOINT``, a few
    millimetres: the float32 observation's resolution) holds (zero command).
    """
    offset = np.asarray(waypoints, dtype=np.float64) - obs[:, Own.X : Own.Y + 1]
    norm = np.linalg.norm(offset, axis=1, keepdims=True)
    return np.divide(offset, norm, out=np.zeros_like(offset), where=norm > AT_WAYPOINT).astype(
        np.float32
    )


class CommandActions(VecEnvWrapper):
    """A SubSearch-v0 SB3 VecEnv whose actions are turned into velocity commands by
    ``commands``. It keeps each env's latest observation (after an autoreset, the new
    episode's first) to turn the next action."""

    def __init__(self, venv: VecEnv, action_space: spaces.Space | None = None) -> None:
        super().__init__(venv, action_space=action_space)
        self._obs = np.zeros((venv.num_envs, *venv.observation_space.shape), dtype=np.float32)

    @abstractmethod
    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Velocity commands (N, 2) for ``actions`` taken at ``obs`` (N, D)."""

    @abstractmethod
    def action_toward(self, obs: np.ndarray, aim_xy: np.ndarray) -> np.ndarray:
        """The actions (N, ...) that come nearest to heading for ``aim_xy`` (N, 2), metres."""

    def reset(self) -> np.ndarray:
        self._obs = self.venv.reset()
        return self._obs

    def step_async(self, actions: np.ndarray) -> None:
        self.venv.step_async(self.commands(self._obs, actions))

    def step_wait(self):  # noqa: ANN201 - SB3's VecEnvStepReturn
        obs, rewards, dones, infos = self.venv.step_wait()
        self._obs = obs
        return obs, rewards, dones, infos


class CommandPolicy(ActorCriticPolicy):
    """An MLP actor-critic whose ``predict`` returns the env's velocity commands.

    Training samples the policy's own actions through ``forward`` (the env wrapped in a
    :class:`CommandActions`); inference goes through ``predict``, which converts them.
    """

    # what predict returns: the env's velocity commands
    env_action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)

    @abstractmethod
    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Velocity commands (N, 2) for the policy's ``actions`` taken at ``obs`` (N, D)."""

    def predict(
        self,
        observation: np.ndarray,
        state: tuple[np.ndarray, ...] | None = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
    ) -> tuple[np.ndarray, tuple[np.ndarray, ...] | None]:
        actions, state = super().predict(observation, state, episode_start, deterministic)
        obs = np.asarray(observation, dtype=np.float32)
        if obs.ndim == 1:  # one observation, one action, as SB3's predict takes them
            return self.commands(obs[None], np.asarray(actions)[None])[0], state
        return self.commands(obs, actions), state
