"""Policies by name for the evaluation: a baseline's name, ``ppo:PATH`` (an SB3 PPO zip) or
``rllib:DIR`` (an RLlib checkpoint of ``subsearch train --backend rllib``, or its run directory:
:mod:`agents.rllib_policy`, read weights-only too).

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

from .rllib_policy import RLLIB_PREFIX

__all__ = [
    "MODELS",
    "PPO_PREFIX",
    "RLLIB_PREFIX",
    "check_model_spec",
    "is_model",
    "load_policy",
    "load_team",
    "policy_names",
    "reads_traits",
    "short_name",
]

PPO_PREFIX = "ppo:"
MODELS = f"{PPO_PREFIX}PATH or {RLLIB_PREFIX}DIR"  # how a model is named, for error messages


def is_model(spec: str) -> bool:
    """Whether ``spec`` names a trained model (``ppo:PATH`` or ``rllib:DIR``), not a baseline."""
    return spec.startswith((PPO_PREFIX, RLLIB_PREFIX))


def check_model_spec(spec: str) -> None:
    """A model's spec must name a path: ConfigError for a bare ``ppo:`` or ``rllib:``."""
    prefix = PPO_PREFIX if spec.startswith(PPO_PREFIX) else RLLIB_PREFIX
    if not spec[len(prefix) :].strip():
        kind = "model's path, ppo:PATH" if prefix == PPO_PREFIX else "checkpoint, rllib:DIR"
        raise ConfigError(f"policy {spec!r}: give the {kind}")


def _rllib(spec: str, observation_space: Any, cells: Any = None) -> Policy:
    from .rllib_policy import load_rllib_policy

    return load_rllib_policy(spec, observation_space, cells)


def load_policy(name: str, env: SubSearchVectorEnv, seed: int = 0) -> Policy:
    """A baseline by name, or a model (``ppo:PATH``, ``rllib:DIR``) checked against the env."""
    if not is_model(name):
        return make_policy(name, env, seed=seed)
    from dataclasses import asdict

    from .cells import CellGeometry

    # a cell policy's cells are this env's observation's
    geometry = CellGeometry.of(search_setup(env))
    if name.startswith(RLLIB_PREFIX):
        return _rllib(name, env.single_observation_space, geometry)
    cells = asdict(geometry)
    return _load_ppo(name, env.single_observation_space, env.single_action_space, cells)


def load_team(name: str, env: Any) -> dict[str, Policy]:
    """A fleet baseline by name (:func:`baselines.multi.make_team`), or a model (``ppo:PATH``,
    ``rllib:DIR``) shared by every agent, checked against the env (a multi_search_v0
    ParallelEnv)."""
    from baselines.multi import make_team

    if not is_model(name):
        return make_team(name, env)
    agent = env.possible_agents[0]
    if name.startswith(RLLIB_PREFIX):
        model = _rllib(name, env.observation_space(agent))
    else:
        model = _load_ppo(name, env.observation_space(agent), env.action_space(agent))
    return dict.fromkeys(env.possible_agents, model)


def reads_traits(spec: str) -> bool:
    """Whether the policy ``spec`` reads SubSearch-v1's observation (the device's traits; in
    a fleet, teammates in :data:`~subsearch_env.envs.types.FLEET_SLOTS` slots): a model
    ``ppo:PATH`` whose declared observation has that length (its zip's JSON is read, nothing
    unpickled; an RLlib checkpoint's ``policy.json``); a baseline reads either."""
    if spec.startswith(RLLIB_PREFIX):
        from .rllib_policy import policy_dir, read_policy_json

        try:
            return bool(read_policy_json(policy_dir(spec), spec).get("traits"))
        except (OSError, ValueError):
            return False  # the loader says so, in its one line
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
    path reduced to its file name (``ppo:runs/a/model.zip`` -> ``ppo:model.zip``, an RLlib
    checkpoint to its directory's name)."""
    if not is_model(policy):
        return policy
    prefix = PPO_PREFIX if policy.startswith(PPO_PREFIX) else RLLIB_PREFIX
    return prefix + Path(policy[len(prefix) :].strip()).name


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
