"""Policies by name for the evaluation: a baseline's name, or ``ppo:PATH`` (an SB3 PPO zip).

A model is checked against the env it is to drive (its spaces' types and shapes) before any
episode runs, so a wrong model fails with a line naming it, not deep inside a step.
"""

from __future__ import annotations

import zipfile
from pathlib import Path
from typing import Any

from baselines import Policy, make_policy
from baselines.base import search_setup
from subsearch_env.envs import SubSearchVectorEnv

__all__ = ["PPO_PREFIX", "load_policy", "load_team", "short_name"]

PPO_PREFIX = "ppo:"


def load_policy(name: str, env: SubSearchVectorEnv, seed: int = 0) -> Policy:
    """A baseline by name, or ``ppo:PATH``: an SB3 PPO model, checked against the env."""
    if not name.startswith(PPO_PREFIX):
        return make_policy(name, env, seed=seed)
    from .cells import CellGeometry, CellPolicy

    model = _load_ppo(name, env.single_observation_space, env.single_action_space)
    if isinstance(model.policy, CellPolicy):  # its cells are this env's observation's
        model.policy.bind(CellGeometry.of(search_setup(env)))
    return model


def load_team(name: str, env: Any) -> dict[str, Policy]:
    """A fleet baseline by name (:func:`baselines.multi.make_team`), or ``ppo:PATH``: one SB3
    model shared by every agent, checked against the env (a multi_search_v0 ParallelEnv)."""
    from baselines.multi import make_team

    if not name.startswith(PPO_PREFIX):
        return make_team(name, env)
    agent = env.possible_agents[0]
    model = _load_ppo(name, env.observation_space(agent), env.action_space(agent))
    return dict.fromkeys(env.possible_agents, model)


def short_name(policy: str) -> str:
    """A policy's name for plots and tables: a model by its file name (``ppo: model.zip``)."""
    kind, _, model = policy.partition(":")
    return f"{kind}: {Path(model).name}" if model else policy


def _check_spaces(name: str, model: Any, observation_space: Any, action_space: Any) -> None:
    """ValueError where an SB3 model's spaces are not the env's (by type and shape)."""
    # a waypoint or cell policy's predict speaks the env's actions, whatever it samples
    commands = getattr(model.policy, "env_action_space", model.action_space)
    for what, theirs, ours in (
        ("observation", model.observation_space, observation_space),
        ("action", commands, action_space),
    ):
        if type(theirs) is not type(ours) or theirs.shape != ours.shape:
            raise ValueError(
                f"policy {name!r}: incompatible with this env: the model's {what} space is "
                f"{theirs}, the env's {ours}"
            )


def _load_ppo(name: str, observation_space: Any, action_space: Any) -> Any:
    """``ppo:PATH``: an SB3 PPO model, checked against the env's spaces."""
    path = Path(name[len(PPO_PREFIX) :])
    if not path.is_file():
        raise FileNotFoundError(f"policy {name!r}: no such model file {str(path)!r}")
    from stable_baselines3 import PPO

    try:
        model = PPO.load(path, device="cpu")
    # SB3 reports an unreadable or foreign zip by any of these
    except (AssertionError, KeyError, TypeError, ValueError, RuntimeError, zipfile.BadZipFile):
        raise ValueError(f"policy {name!r}: not a stable-baselines3 PPO model file") from None
    _check_spaces(name, model, observation_space, action_space)
    return model
