"""The one episode runner: any policy with SB3's ``predict`` on any subsearch env, one table out.

``run_episodes(env, policy, seeds)`` runs one deterministic episode per seed and returns an
:class:`EpisodeOutcomes`, the episodes in the seeds' order. It drives, through one loop:

- a Gymnasium vector env (:class:`~subsearch_env.envs.SubSearchVectorEnv`): ``num_envs``
  episodes at a time, one ``predict`` call for all of them;
- a Stable-Baselines3 ``VecEnv`` (``SubSearchVecEnvSB3``, ``MultiSearchVecEnvSB3``, or one
  wrapped): ``num_envs / A`` episodes of A devices at a time, one ``predict`` call for every
  device of every episode (one policy shared by the fleet); an episode's figures are its
  first slot's, the team's. Its episodes are seeded in runs (``venv.seed(s)`` seeds episode
  e with ``s + e``), so the seeds of a batch must be consecutive;
- a PettingZoo ``ParallelEnv`` (multi_search_v0): one episode at a time, every live device
  acting each step, ``policy`` either one policy for all or a mapping of agent to policy.

A batch of episodes runs until each has ended once: an episode that has ended is ignored
(its env restarts it, which the runner never reads); the spare envs of the last batch are
ignored too. Episode k draws from ``seeds[k]`` alone, so the outcomes do not depend on how
many episodes step together (common random numbers across policies and batch sizes). A policy
that draws random numbers of its own learns each row's episode seed before a batch starts
through an optional ``seed_episodes(seeds)`` method (one seed per row of ``predict``'s batch),
so that its draws, too, depend on the episode alone (:class:`baselines.RandomWalk`).
"""

from __future__ import annotations

import sys
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Protocol

import numpy as np
from gymnasium.vector import VectorEnv
from numpy.typing import ArrayLike, NDArray
from pettingzoo import ParallelEnv
from tqdm.auto import tqdm

from baselines import Policy

if TYPE_CHECKING:
    from stable_baselines3.common.vec_env import VecEnv

__all__ = ["EpisodeOutcomes", "agents_per_episode", "episodes_per_batch", "run_episodes"]


@dataclass(frozen=True, eq=False)
class EpisodeOutcomes:
    """n episodes' outcomes, in seed order (episode k drew from the k-th seed); K targets.

    Times are on the mission clock (seconds since the host ship began to deploy the device).
    """

    found: NDArray[np.bool_]  # (n,) every target found: the episode terminated
    time_s: NDArray[np.float64]  # (n,) at the episode's end: the last find, or truncation
    found_at_s: NDArray[np.float64]  # (n, K) each target's find; inf: never; nan: not reported
    cost_usd: NDArray[np.float64]  # (n,) at the episode's end
    pos: NDArray[np.float64]  # (n,) the belief's probability of success at the end
    episode_return: NDArray[np.float64]  # (n,) sum of the env's rewards, shaping included
    unshaped_return: NDArray[np.float64]  # (n,) sum of reward_time + reward_cost: the objective
    wall_s: float  # the run's wall-clock time

    @property
    def episodes(self) -> int:
        return int(self.found.size)

    @property
    def first_find_s(self) -> NDArray[np.float64]:
        """(n,) the first target's find (inf where none)."""
        return self.found_at_s.min(axis=1)

    @property
    def all_found_s(self) -> NDArray[np.float64]:
        """(n,) the last target's find (inf where some target is never found)."""
        return self.found_at_s.max(axis=1)

    def found_by(self, times_s: ArrayLike) -> NDArray[np.bool_]:
        """(T, n) each episode's detection curve: every target found by each time."""
        return self.all_found_s[None, :] <= np.asarray(times_s, dtype=float)[:, None]

    def pt(self, times_s: ArrayLike) -> NDArray[np.float64]:
        """(T,) P(t): the share of episodes with every target found by each time."""
        return self.found_by(times_s).mean(axis=1)


def agents_per_episode(venv: VecEnv) -> int:
    """SB3 envs per episode of ``venv``: the devices of a multi-device env, else 1."""
    return int(getattr(venv.unwrapped, "n_agents", 1))


def _is_sb3_vec_env(env: Any) -> bool:
    # SB3 (and torch) load only where an SB3 env exists: an env can be one only once they have
    base = sys.modules.get("stable_baselines3.common.vec_env.base_vec_env")
    return base is not None and isinstance(env, base.VecEnv)


def episodes_per_batch(env: Any) -> int:
    """How many episodes :func:`run_episodes` steps together on ``env``."""
    if _is_sb3_vec_env(env):
        return env.num_envs // agents_per_episode(env)
    if isinstance(env, VectorEnv):
        return env.num_envs
    return 1


@dataclass(frozen=True, eq=False)
class _Step:
    """One step of a batch of episodes (width w)."""

    ended: NDArray[np.bool_]  # (w,) the episode ended at this step
    reward: NDArray[np.float64]  # (w,) the env's reward
    unshaped: NDArray[np.float64]  # (w,) reward_time + reward_cost


@dataclass(frozen=True, eq=False)
class _End:
    """The figures of the episodes that ended at a step (m of them)."""

    found: NDArray[np.bool_]  # (m,)
    time_s: NDArray[np.float64]  # (m,)
    found_at_s: NDArray[np.float64] | None  # (m, K); None where the env does not report it
    cost_usd: NDArray[np.float64]  # (m,)
    pos: NDArray[np.float64]  # (m,)


class _Driver(Protocol):
    width: int  # episodes stepped together
    n_targets: int

    def reset(self, seeds: list[int]) -> None: ...

    def step(self) -> _Step: ...

    def end(self, rows: NDArray[np.intp]) -> _End: ...


def _seed_episodes(policy: Any, seeds: Sequence[int]) -> None:
    """Tell a policy with draws of its own the seed of each row's next episode."""
    hook = getattr(policy, "seed_episodes", None)
    if callable(hook):
        hook(list(seeds))


def _n_targets(env: Any) -> int:
    engine = getattr(getattr(env, "unwrapped", env), "engine", None)
    return int(getattr(engine, "n_targets", 1))


class _VectorDriver:
    """A Gymnasium vector env: the spare envs of a short batch repeat its first seed."""

    def __init__(self, env: VectorEnv, policy: Policy) -> None:
        self.env, self.policy = env, policy
        self.width, self.n_targets = env.num_envs, _n_targets(env)

    def reset(self, seeds: list[int]) -> None:
        row_seeds = seeds + [seeds[0]] * (self.width - len(seeds))
        _seed_episodes(self.policy, row_seeds)
        self.obs, _ = self.env.reset(seed=row_seeds)
        self.state: Any = None
        self.starts = np.ones(self.width, dtype=bool)

    def step(self) -> _Step:
        actions, self.state = self.policy.predict(
            self.obs, state=self.state, episode_start=self.starts, deterministic=True
        )
        self.obs, reward, self.terminated, truncated, self.info = self.env.step(actions)
        self.starts = self.terminated | truncated
        unshaped = self.info["reward_time"] + self.info["reward_cost"]
        return _Step(self.starts, np.asarray(reward, dtype=np.float64), unshaped)

    def end(self, rows: NDArray[np.intp]) -> _End:
        info = self.info
        found_at = info.get("found_at_s")
        return _End(
            found=self.terminated[rows],
            time_s=info["elapsed_s"][rows],
            found_at_s=None if found_at is None else np.asarray(found_at)[rows],
            cost_usd=info["cost_usd"][rows],
            pos=info["probability_of_success"][rows],
        )


class _SB3Driver:
    """An SB3 VecEnv of episodes x A device slots; an episode's figures are its first slot's."""

    def __init__(self, venv: VecEnv, policy: Policy) -> None:
        self.venv, self.policy = venv, policy
        self.agents = agents_per_episode(venv)
        self.width, self.n_targets = venv.num_envs // self.agents, _n_targets(venv)

    def reset(self, seeds: list[int]) -> None:
        if seeds != list(range(seeds[0], seeds[0] + len(seeds))):
            raise ValueError(
                f"seeds: an SB3 VecEnv seeds its episodes s, s + 1, ...: a batch's seeds must "
                f"be consecutive, got {seeds}"
            )
        # slot e A + a: device a of episode e, seeded seeds[0] + e
        _seed_episodes(self.policy, np.repeat(np.arange(self.width) + seeds[0], self.agents))
        self.venv.seed(seeds[0])
        self.obs = self.venv.reset()
        self.state: Any = None
        self.starts = np.ones(self.venv.num_envs, dtype=bool)

    def step(self) -> _Step:
        actions, self.state = self.policy.predict(
            self.obs, state=self.state, episode_start=self.starts, deterministic=True
        )
        self.obs, reward, dones, infos = self.venv.step(actions)
        self.starts = dones
        self.infos = infos[:: self.agents]  # an episode's first slot: the team's
        unshaped = np.array([i["reward_time"] + i["reward_cost"] for i in self.infos])
        return _Step(dones[:: self.agents], reward[:: self.agents].astype(np.float64), unshaped)

    def end(self, rows: NDArray[np.intp]) -> _End:
        infos = [self.infos[i] for i in rows]
        found_at = [i.get("found_at_s") for i in infos]
        return _End(
            found=np.array([i["found"] for i in infos], dtype=bool),
            time_s=np.array([i["elapsed_s"] for i in infos]),
            found_at_s=None if None in found_at else np.array(found_at, dtype=np.float64),
            cost_usd=np.array([i["cost_usd"] for i in infos]),
            pos=np.array([i["probability_of_success"] for i in infos]),
        )


class _FleetDriver:
    """A PettingZoo ParallelEnv: one episode, each live agent predicting with its own policy."""

    width = 1

    def __init__(self, env: ParallelEnv, policy: Policy | Mapping[str, Policy]) -> None:
        self.env = env
        team = policy if isinstance(policy, Mapping) else dict.fromkeys(env.possible_agents, policy)
        missing = sorted(set(env.possible_agents) - set(team))
        if missing:
            raise ValueError(f"team: no policy for {missing}")
        self.team = team
        self.n_targets = _n_targets(env)

    def reset(self, seeds: list[int]) -> None:
        for policy in {id(p): p for p in self.team.values()}.values():
            _seed_episodes(policy, seeds[:1])
        self.obs, _ = self.env.reset(seed=seeds[0])
        self.states: dict[str, Any] = dict.fromkeys(self.env.agents)
        self.start = np.ones(1, dtype=bool)

    def step(self) -> _Step:
        env, obs, states = self.env, self.obs, self.states
        actions = {}
        for agent in env.agents:
            actions[agent], states[agent] = self.team[agent].predict(
                obs[agent], state=states[agent], episode_start=self.start, deterministic=True
            )
        self.obs, rewards, _, _, infos = env.step(actions)
        self.start = np.zeros(1, dtype=bool)
        self.info = info = next(iter(infos.values()))  # the team's figures, alike for every agent
        reward = next(iter(rewards.values()))  # the team's reward, the same for every agent
        return _Step(
            np.array([not env.agents]),
            np.array([reward], dtype=np.float64),
            np.array([info["reward_time"] + info["reward_cost"]]),
        )

    def end(self, rows: NDArray[np.intp]) -> _End:
        info = self.info
        return _End(
            found=np.array([info["found"]], dtype=bool),
            time_s=np.array([info["elapsed_s"]]),
            found_at_s=np.array([info["found_at_s"]], dtype=np.float64),
            cost_usd=np.array([info["cost_usd"]]),
            pos=np.array([info["probability_of_success"]]),
        )


def _driver(env: Any, policy: Any) -> _Driver:
    if _is_sb3_vec_env(env):
        return _SB3Driver(env, policy)
    if isinstance(env, VectorEnv):
        return _VectorDriver(env, policy)
    if isinstance(env, ParallelEnv):
        return _FleetDriver(env, policy)
    raise TypeError(
        f"env: a {type(env).__name__}; the runner drives a Gymnasium VectorEnv, an SB3 VecEnv "
        "or a PettingZoo ParallelEnv"
    )


def run_episodes(
    env: Any,
    policy: Policy | Mapping[str, Policy],
    seeds: Sequence[int],
    bar: tqdm | None = None,
) -> EpisodeOutcomes:
    """Run one deterministic episode per seed; outcomes in the seeds' order (module docstring).

    ``policy`` is anything with SB3's ``predict(obs, state, episode_start, deterministic)``;
    on a PettingZoo env it may map every agent to its own. ``bar`` counts finished episodes.
    """
    started = time.perf_counter()
    driver = _driver(env, policy)
    seeds = [int(s) for s in seeds]
    n, width = len(seeds), driver.width
    found = np.zeros(n, dtype=bool)
    time_s = np.zeros(n)
    found_at_s = np.full((n, driver.n_targets), np.nan)
    cost_usd, pos = np.zeros(n), np.zeros(n)
    episode_return, unshaped_return = np.zeros(n), np.zeros(n)
    for first in range(0, n, width):
        size = min(width, n - first)
        driver.reset(seeds[first : first + size])
        running = np.arange(width) < size
        summed, summed_unshaped = np.zeros(width), np.zeros(width)
        while running.any():
            step = driver.step()
            summed += np.where(running, step.reward, 0.0)
            summed_unshaped += np.where(running, step.unshaped, 0.0)
            rows = np.flatnonzero(step.ended & running)
            if rows.size:
                end, at = driver.end(rows), first + rows
                found[at], time_s[at] = end.found, end.time_s
                cost_usd[at], pos[at] = end.cost_usd, end.pos
                if end.found_at_s is not None:
                    found_at_s[at] = end.found_at_s
                elif driver.n_targets == 1:  # the one target's find ends the episode
                    found_at_s[at, 0] = np.where(end.found, end.time_s, np.inf)
                episode_return[at], unshaped_return[at] = summed[rows], summed_unshaped[rows]
                running[rows] = False
                if bar is not None:
                    bar.update(rows.size)
    return EpisodeOutcomes(
        found=found,
        time_s=time_s,
        found_at_s=found_at_s,
        cost_usd=cost_usd,
        pos=pos,
        episode_return=episode_return,
        unshaped_return=unshaped_return,
        wall_s=time.perf_counter() - started,
    )
