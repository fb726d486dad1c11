"""Behaviour cloning of the greedy belief search, the start of a PPO run (``ppo.pretrain_steps``).

PPO from scratch learns to run to the densest part of the cloud and search there, then
plateaus above the greedy baseline (docs/benchmarks.md). Cloning greedy first gives PPO a
policy that already goes where the belief is, and a value function fitted to that policy's
returns, so that PPO's updates start from greedy's level rather than re-learn it.

The demonstrations are greedy's choices in the policy's own action space: the cell of the
observation it would head for (``ppo.actions: cell``, :mod:`agents.cells`: its window cell, or
the coarse block holding it) or that cell's centre as a waypoint. A cloned policy drifts: its
small errors take it to states greedy never visited. So the cloning is DAgger (Ross, Gordon &
Bagnell 2011): the first round is driven by greedy, and each later round lets the clone so far
drive, labels the states it meets with greedy's choices, and fits the clone again to all
rounds' data. The episodes come from the training env's own stream, which keeps them off the
held-out seeds.

Cells clone, waypoints do not. Greedy's choice is an argmax over cells, and a categorical
policy can be that sharp. A continuous waypoint from an MLP is a smooth function of the
observation: even at a mean squared error of 0.001 half-extents², the waypoint clone found 52 %
of 256 held-out targets where greedy finds 91 %, against 88 % for the cell clone
(docs/benchmarks.md).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch
from gymnasium import spaces
from stable_baselines3 import PPO

from baselines.base import search_setup
from baselines.greedy import GreedyBelief

from .actions import CommandActions

__all__ = [
    "Demonstrations",
    "clone",
    "dagger",
    "decisions_per_round",
    "greedy_demonstrations",
    "policy_actions",
    "pool",
]


@dataclass(frozen=True)
class Demonstrations:
    """N decisions of the greedy search: what it saw, what it chose, what followed."""

    obs: np.ndarray  # (N, D) float32
    actions: np.ndarray  # (N, 2) float32 waypoints (half-extents), or (N,) int64 cell actions
    returns: np.ndarray  # (N,) discounted returns from each decision (truncated at the end)
    episode_returns: np.ndarray  # (M,) undiscounted returns of the episodes that ended


def policy_actions(model: PPO, obs: np.ndarray) -> np.ndarray:
    """``model``'s deterministic actions in its own space (waypoints clipped to the grid)."""
    with torch.no_grad():
        dist = model.policy.get_distribution(model.policy.obs_to_tensor(obs)[0])
        actions = dist.get_actions(deterministic=True).cpu().numpy()
    if isinstance(model.action_space, spaces.Box):
        return np.clip(actions, model.action_space.low, model.action_space.high)
    return actions


def greedy_demonstrations(
    venv: CommandActions | Any,
    n_decisions: int,
    gamma: float,
    driver: PPO | None = None,
    bar: Any = None,
) -> Demonstrations:
    """The teacher's choices on ``venv`` (a SubSearch SB3 VecEnv wrapped in waypoint or cell
    actions: greedy; or a :class:`~agents.scene_pool.PoolVecEnv`: its slots' teachers) for
    about ``n_decisions`` decisions in all (a whole number of steps of every env), with the
    teacher or, given, ``driver``'s deterministic policy choosing where to go; ``bar`` (a
    tqdm bar) counts the decisions."""
    teacher = _teacher(venv)
    n_envs = venv.num_envs
    n_steps = max(1, -(-n_decisions // n_envs))
    obs_size = venv.observation_space.shape[0]
    all_obs = np.empty((n_steps, n_envs, obs_size), dtype=np.float32)
    space = venv.action_space
    chosen = np.empty((n_steps, n_envs, *space.shape), dtype=space.dtype)
    rewards = np.empty((n_steps, n_envs))
    dones = np.empty((n_steps, n_envs), dtype=bool)
    obs = venv.reset()
    running = np.zeros(n_envs)
    finished: list[float] = []
    for t in range(n_steps):
        chosen[t] = teacher(obs)
        all_obs[t] = obs
        driven = chosen[t] if driver is None else policy_actions(driver, obs)
        obs, rewards[t], dones[t], _ = venv.step(driven)
        running += rewards[t]
        finished.extend(running[dones[t]].tolist())
        running[dones[t]] = 0.0
        if bar is not None:
            bar.update(n_envs)
    returns = np.empty_like(rewards)
    following = np.zeros(n_envs)
    for t in range(n_steps - 1, -1, -1):
        following = rewards[t] + gamma * following * ~dones[t]
        returns[t] = following
    return Demonstrations(
        all_obs.reshape(-1, obs_size),
        chosen.reshape(n_steps * n_envs, *chosen.shape[2:]),
        returns.reshape(-1).astype(np.float32),
        np.asarray(finished),
    )


def _teacher(venv: Any) -> Callable[[np.ndarray], np.ndarray]:
    """The teacher's choices at a batch of observations, in ``venv``'s own actions: the
    env's own teachers where it has them (a pool of scenes, each slot its own), else greedy's
    on the env's one scene."""
    if hasattr(venv, "teacher_actions"):
        return venv.teacher_actions
    greedy = GreedyBelief(search_setup(venv))
    return lambda obs: venv.action_toward(obs, greedy.aim(greedy.setup.decode(obs)[0], obs))


def pool(rounds: list[Demonstrations]) -> Demonstrations:
    """The rounds' demonstrations as one set."""
    return Demonstrations(
        *(np.concatenate([getattr(r, f) for r in rounds]) for f in Demonstrations.__annotations__)
    )


def decisions_per_round(n_envs: int, n_decisions: int) -> int:
    """The decisions a round of :func:`greedy_demonstrations` takes: whole steps of every env."""
    return max(1, -(-n_decisions // n_envs)) * n_envs


def dagger(
    model: PPO,
    venv: CommandActions,
    n_decisions: int,
    rounds: int,
    epochs: int,
    progress: bool = False,
) -> dict[str, float]:
    """Clone the greedy search into ``model`` by DAgger (module docstring): ``rounds`` rounds
    of ``n_decisions`` decisions each, with a progress bar over their decisions if
    ``progress``. Returns the last fit's losses and the rounds' figures."""
    from tqdm.auto import tqdm

    data: list[Demonstrations] = []
    report: dict[str, float] = {}
    total = rounds * decisions_per_round(venv.num_envs, n_decisions)
    with tqdm(total=total, desc="cloning the teacher", unit="decision", unit_scale=True,
              dynamic_ncols=True, disable=not progress) as bar:  # fmt: skip
        for k in range(rounds):
            bar.set_postfix_str(f"round {k + 1}/{rounds}: collecting")
            driver = model if k else None
            data.append(greedy_demonstrations(venv, n_decisions, model.gamma, driver, bar))
            report[f"round_{k}_mean_return"] = float(np.mean(data[-1].episode_returns))
            bar.set_postfix_str(f"round {k + 1}/{rounds}: fitting, {epochs} epochs")
            report.update(clone(model, pool(data), epochs, model.batch_size, model.vf_coef))
    report["decisions"] = sum(d.obs.shape[0] for d in data)
    return report


def clone(
    model: PPO, demos: Demonstrations, epochs: int, batch_size: int, vf_coef: float
) -> dict[str, float]:
    """Fit ``model``'s policy to the demonstrated choices (cells: their log-likelihood;
    waypoints: the mean's squared error) and its value to their returns (squared error), with
    the policy's own optimizer; returns the final losses."""
    policy = model.policy
    policy.set_training_mode(True)
    obs = torch.as_tensor(demos.obs, device=policy.device)
    target = torch.as_tensor(demos.actions, device=policy.device)
    returns = torch.as_tensor(demos.returns, device=policy.device)
    cells = isinstance(model.action_space, spaces.Discrete)
    generator = torch.Generator().manual_seed(0)
    started = time.perf_counter()
    action_loss = value_loss = torch.zeros(())
    for _ in range(epochs):
        order = torch.randperm(obs.shape[0], generator=generator)
        for batch in order.split(batch_size):
            dist = policy.get_distribution(obs[batch])
            if cells:
                action_loss = -dist.log_prob(target[batch]).mean()
            else:
                action_loss = torch.nn.functional.mse_loss(dist.distribution.mean, target[batch])
            values = policy.predict_values(obs[batch]).flatten()
            value_loss = torch.nn.functional.mse_loss(values, returns[batch])
            policy.optimizer.zero_grad()
            (action_loss + vf_coef * value_loss).backward()
            torch.nn.utils.clip_grad_norm_(policy.parameters(), model.max_grad_norm)
            policy.optimizer.step()
    policy.set_training_mode(False)
    return {
        "action_loss": action_loss.item(),
        "value_mse": value_loss.item(),
        "clone_s": round(time.perf_counter() - started, 1),
    }
