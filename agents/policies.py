"""Policies by name for the evaluation: a baseline's name, or ``ppo:PATH`` (an SB3 PPO zip).

A model is read weights-only (:func:`agents.model_files.load_weights_only`: nothing in the zip
is unpickled, its layout is verified, its spaces must be the env's) before any episode runs, so
a wrong or foreign model fails with a line naming it, not deep inside a step or by running its
code. Its predictions are ``PPO.load``'s, bit for bit.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from baselines import Policy, make_policy
from baselines.base import search_setup
from subsearch_env.config import ConfigError
from subsearch_env.envs import SubSearchVectorEnv

__all__ = [
    "PPO_PREFIX",
    "load_policy",
    "load_team",
    "policy_names",
    "reads_traits",
    "short_name",
]

PPO_PREFIX = "ppo:"


def load_policy(name: str, env: SubSearchVectorEnv, seed: int = 0) -> Policy:
    """A baseline by name, or ``ppo:PATH``: an SB3 PPO model, checked against the env."""
    if not name.startswith(PPO_PREFIX):
        return make_policy(name, env, seed=seed)
    from dataclasses import asdict

    from .cells import CellGeometry

    # a cell policy's cells are this env's observation's
    cells = asdict(CellGeometry.of(search_setup(env)))
    return _load_ppo(name, env.single_observation_space, env.single_action_space, cells)


def load_team(name: str, env: Any) -> dict[str, Policy]:
    """A fleet baseline by name (:func:`baselines.multi.make_team`), or ``ppo:PATH``: one SB3
    model shared by every agent, checked against the env (a multi_search_v0 ParallelEnv)."""
    from baselines.multi import make_team

    if not name.startswith(PPO_PREFIX):
        return make_team(name, env)
    agent = env.possible_agents[0]
    model = _load_ppo(name, env.observation_space(agent), env.action_space(agent))
    return dict.fromkeys(env.possible_agents, model)


def reads_traits(spec: str) -> bool:
    """Whether the policy ``spec`` reads SubSearch-v1's observation (the device's traits; in
    a fleet, teammates in :data:`~subsearch_env.envs.types.FLEET_SLOTS` slots): a model
    ``ppo:PATH`` whose declared observation has that length (its zip's JSON is read, nothing
    unpickled); a baseline reads either."""
    if not spec.startswith(PPO_PREFIX):
        return False
    from subsearch_env.envs.types import FLEET_SLOTS, ObservationConfig, ObsLayout

    from .model_files import model_layout

    path = Path(spec[len(PPO_PREFIX) :].strip())
    if not path.is_file():
        return False  # the loader says so, in its one line
    layout = model_layout(path.read_bytes(), f"policy {spec!r}")
    shape = layout.observation_space.get("_shape")
    cells = layout.policy_kwargs.get("cells")
    default = ObservationConfig()
    coarse, window = default.coarse_cells, default.window_cells
    if isinstance(cells, dict) and isinstance(cells.get("block_x"), list):
        coarse, window = len(cells["block_x"]) - 1, int(cells["window_cells"])
    single = ObsLayout.of(coarse, window, traits=True).size
    fleet = ObsLayout.of(coarse, window, traits=True, teammate_slots=FLEET_SLOTS).size
    return shape in ([single], [fleet])


def short_name(policy: str) -> str:
    """A policy's name in every report (JSON keys, tables, plots): the spec as given, a model's
    path reduced to its file name (``ppo:runs/a/model.zip`` -> ``ppo:model.zip``)."""
    if not policy.startswith(PPO_PREFIX):
        return policy
    return PPO_PREFIX + Path(policy[len(PPO_PREFIX) :].strip()).name


def policy_names(policies: Sequence[str]) -> dict[str, str]:
    """Each spec's :func:`short_name`; ConfigError where two specs would share one."""
    names: dict[str, str] = {}
    for spec in policies:
        name = short_name(spec)
        twin = next((other for other, n in names.items() if n == name), None)
        if twin is not None:
            raise ConfigError(
                f"policies {twin!r} and {spec!r}: both would be reported as {name!r}; "
                "give the models different file names"
            )
        names[spec] = name
    return names


def _load_ppo(
    name: str, observation_space: Any, action_space: Any, cells: dict[str, Any] | None = None
) -> Any:
    """``ppo:PATH``: an SB3 PPO model read weights-only, checked against the env's spaces."""
    path = Path(name[len(PPO_PREFIX) :])
    if not path.is_file():
        raise FileNotFoundError(f"policy {name!r}: no such model file {str(path)!r}")
    from stable_baselines3.common.policies import ActorCriticPolicy

    from .cells import CellPolicy
    from .model_files import load_weights_only
    from .train import WaypointPolicy

    classes = {c.__name__: c for c in (ActorCriticPolicy, CellPolicy, WaypointPolicy)}
    return load_weights_only(path, observation_space, action_space, classes, cells, name=name)
