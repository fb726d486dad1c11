"""A suite entry as every scorer runs it: its env, its horizon, its bound, its episodes' times.

``subsearch benchmark`` (:mod:`.benchmark`) and the validation during training
(:mod:`.suite_eval`) score an entry alike from these, so that a validation figure and a
leaderboard figure are the same statistic of the same episodes.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from baselines.base import search_setup
from subsearch_env.envs.instances import Instance

from .bounds import fleet_bound_s, stone_reference

__all__ = ["MAX_BATCH", "entry_bound_s", "entry_env", "found_every_target", "restricted_h"]

MAX_BATCH = 128  # episodes of a single-device entry stepped together


def entry_env(instance: Instance, episodes: int, cloud_particles: int, traits: bool = False) -> Any:
    """The entry's env: SubSearch-v0's vector env of its device, or the fleet env; with
    ``traits`` (a model that reads them) SubSearch-v1's observation, teammates in fixed slots:
    the same episodes, seed for seed."""
    env = instance.env
    if env.fleet:
        from subsearch_env.envs.multi_env import MultiSearchEnv
        from subsearch_env.envs.types import FLEET_SLOTS

        observation = {"device_traits": True, "teammate_slots": FLEET_SLOTS} if traits else {}
        return MultiSearchEnv(
            instance.scenario, env.devices, env.n_targets, cloud_particles=cloud_particles,
            observation=observation,
        )  # fmt: skip
    from subsearch_env.envs import SubSearchVectorEnv
    from subsearch_env.envs.search_env import v1_config

    width = min(episodes, MAX_BATCH)
    config = {"device": env.device, "cloud_particles": cloud_particles}
    return SubSearchVectorEnv(width, instance.scenario, **(v1_config(config) if traits else config))


def entry_bound_s(env: Any, fleet: bool) -> tuple[float, float]:
    """(horizon, bound on the restricted mean), seconds: the device's horizon and Stone's
    bound, or the latest device's horizon and the fleet's bound (:func:`.bounds.fleet_bound_s`)."""
    if fleet:
        engine = env.engine
        horizon_s = max(search_setup(engine, agent=a).horizon_s for a in range(engine.n_agents))
        return horizon_s, fleet_bound_s(env)
    setup = search_setup(env)
    bound = stone_reference(setup, np.array([0.0, setup.horizon_s]))
    return setup.horizon_s, bound.mean_time_lower_bound_s


def restricted_h(outcome: Any, horizon_s: float, fleet: bool) -> np.ndarray:
    """Each episode's min(time to find (every target, for a fleet), horizon), hours."""
    times_s = outcome.all_found_s if fleet else np.where(outcome.found, outcome.time_s, np.inf)
    return np.minimum(times_s, horizon_s) / 3600.0


def found_every_target(outcome: Any, fleet: bool) -> np.ndarray:
    """Each episode: were all its targets found within the horizon."""
    return np.isfinite(outcome.all_found_s) if fleet else outcome.found.copy()
