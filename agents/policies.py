"""Policies by name for the evaluation: a baseline's name, ``ppo:PATH`` (an SB3 PPO zip) or
``rllib:DIR`` (an RLlib checkpoint of ``subsearch train --backend rllib``, or its run directory:
:mod:`agents.rllib_policy`, read weights-only too).

``PATH`` is a model file, or where no file is there, a shipped model by its short name, from
any directory: ``ppo:generalist`` is ``agents/models/ppo_generalist.zip`` (every shipped zip by
its stem without ``ppo_``, :func:`shipped_models`).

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
    "MODELS_DIR",
    "PPO_PREFIX",
    "RLLIB_PREFIX",
    "check_model_spec",
    "is_model",
    "load_policy",
    "model_path",
    "load_team",
    "policy_names",
    "reads_traits",
    "shipped_models",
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
MODELS_DIR = Path(__file__).resolve().parent / "models"


def shipped_models() -> dict[str, Path]:
    """The shipped models by short name: ``generalist`` -> ``.../ppo_generalist.zip``."""
    return {p.stem.removeprefix("ppo_"): p for p in sorted(MODELS_DIR.glob("ppo_*.zip"))}


def model_path(spec: str) -> Path:
    """The model file of ``ppo:PATH``: PATH where a file is there, else the shipped model of
    that short name, else PATH (which the loader reports missing)."""
    given = spec[len(PPO_PREFIX) :].strip()
    path = Path(given)
    if path.is_file():
        return path
    return shipped_models().get(given, path)


def load_policy(name: str, env: SubSearchVectorEnv, seed: int = 0) -> Policy:
    """A baseline by name, or a model (``ppo:PATH``, ``rllib:DIR``) checked against the env."""
    if not is_model(name):
        return make_policy(name, env, seed=seed)
    from dataclasses import asdict

    from .cells import CellGeometry
    from .model_files import ModelFileError

    # a cell policy's cells are this env's observation's
    # a cell policy's cells are this env's observation's
    geometry = CellGeometry.of(search_setup(env))
    if name.startswith(RLLIB_PREFIX):
        return _rllib(name, env.single_observation_space, geometry)
    cells = asdict(geometry)
    try:
        return _load_ppo(name, env.single_observation_space, env.single_action_space, cells)
    except ModelFileError as exc:
        if "observation space" not in str(exc) or not _is_fleet_model(name):
            raise
        raise ModelFileError(f"{exc}: a fleet model; evaluate it with --devices") from None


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
    from subsearch_env.envs.types import FLEET_SLOTS, ObsLayout

    declared = _declared_observation(spec)
    if declared is None:
        return False  # the loader says so, in its one line
    shape, coarse, window = declared
    single = ObsLayout.of(coarse, window, traits=True).size
    fleet = ObsLayout.of(coarse, window, traits=True, teammate_slots=FLEET_SLOTS).size
    return shape in ([single], [fleet])


def _declared_observation(spec: str) -> tuple[Any, int, int] | None:
    """A model's declared observation shape and the coarse and window cells it was trained
    on (its zip's JSON, nothing unpickled); None where there is no such file."""
    from subsearch_env.envs.types import ObservationConfig

    from .model_files import model_layout

    path = model_path(spec)
    if not path.is_file():
        return None
    layout = model_layout(path.read_bytes(), f"policy {spec!r}")
    cells = layout.policy_kwargs.get("cells")
    default = ObservationConfig()
    coarse, window = default.coarse_cells, default.window_cells
    if isinstance(cells, dict) and isinstance(cells.get("block_x"), list):
        coarse, window = len(cells["block_x"]) - 1, int(cells["window_cells"])
    return layout.observation_space.get("_shape"), coarse, window


def _is_fleet_model(spec: str) -> bool:
    """Whether a model observes teammates: its observation one device's plus 2 numbers a
    teammate (or 3 a teammate slot), with or without the device's traits."""
    from subsearch_env.envs.types import ObsLayout

    declared = _declared_observation(spec)
    if declared is None or not isinstance(declared[0], list) or len(declared[0]) != 1:
        return False
    (size,), coarse, window = declared
    alone = {ObsLayout.of(coarse, window, traits=t).size for t in (False, True)}
    teammates = {base + 2 * k for base in alone for k in range(1, 9)}
    teammates |= {base + 3 * k for base in alone for k in range(1, 9)}
    return size in teammates - alone


def short_name(policy: str) -> str:
    """A policy's name in every report (JSON keys, tables, plots): the spec as given, a model's
    path reduced to its file name (``ppo:runs/a/model.zip`` -> ``ppo:model.zip``; a shipped
    model's short name to its zip's, ``ppo:generalist`` -> ``ppo:ppo_generalist.zip``; an
    RLlib checkpoint to its directory's name)."""
    if policy.startswith(RLLIB_PREFIX):
        return RLLIB_PREFIX + Path(policy[len(RLLIB_PREFIX) :].strip()).name
    if not policy.startswith(PPO_PREFIX):
        return policy
    return PPO_PREFIX + model_path(policy).name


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
    path = model_path(name)
    if not path.is_file():
        shipped = ", ".join(shipped_models())
        raise FileNotFoundError(
            f"policy {name!r}: no such model file {str(path)!r} (shipped models: {shipped})"
        )
    from stable_baselines3.common.policies import ActorCriticPolicy

    from .cells import CellPolicy
    from .model_files import load_weights_only
    from .train import WaypointPolicy

    classes = {c.__name__: c for c in (ActorCriticPolicy, CellPolicy, WaypointPolicy)}
    return load_weights_only(path, observation_space, action_space, classes, cells, name=name)
