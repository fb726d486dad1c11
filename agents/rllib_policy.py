"""An RLlib-trained policy as a :class:`~baselines.Policy`: ``rllib:DIR`` in every evaluation.

RLlib's own checkpoints are pickles (the algorithm's config, the modules' constructor
arguments and states, the optimizers'): loading one runs any code it holds. So every
checkpoint ``subsearch train --backend rllib`` writes also holds the policy alone, in two
files that nothing unpickles:

- ``policy.json``: what the network is (RLlib's PPO module, its hidden layers and
  activation), the spaces it reads and acts in, its action kind (``cell`` or ``waypoint``),
  a cell policy's default cells, and the run's iteration and env steps;
- ``policy.npz``: the module's weights, read with ``allow_pickle=False``.

:func:`load_rllib_policy` rebuilds RLlib's module from the JSON and loads the weights into
it (every tensor's name and shape must match), so its actions are RLlib's own
``forward_inference``, and :class:`RLlibPolicy` turns them into the env's velocity commands
through the same ``predict(obs, state, episode_start, deterministic)`` as every policy.
``rllib:DIR`` names such a checkpoint, or a run directory (its newest checkpoint).
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from gymnasium import spaces

from subsearch_env.config import ConfigError

if TYPE_CHECKING:
    from .cells import CellGeometry

__all__ = [
    "CHECKPOINT_PREFIX",
    "POLICY_JSON",
    "POLICY_WEIGHTS",
    "RLLIB_PREFIX",
    "RLlibPolicy",
    "checkpoints",
    "export_policy",
    "load_rllib_policy",
    "policy_dir",
    "read_policy_json",
]

RLLIB_PREFIX = "rllib:"
CHECKPOINT_PREFIX = "iter_"  # checkpoints/iter_<N>: after iteration N
POLICY_JSON = "policy.json"
POLICY_WEIGHTS = "policy.npz"
_FORMAT = "subsearch-rllib-policy"
_VERSION = 1


def module_config(net_arch: tuple[int, ...], activation: str) -> dict[str, Any]:
    """RLlib's ``model_config`` of the PPO module: separate policy and value MLPs."""
    return {"fcnet_hiddens": list(net_arch), "fcnet_activation": activation,
            "vf_share_layers": False}  # fmt: skip


def export_policy(
    weights: dict[str, Any], obs: spaces.Box, act: spaces.Space, directory: Path,
    meta: dict[str, Any],
) -> None:  # fmt: skip
    """Write a module's ``weights`` (the learner's: policy and value networks) and description
    into ``directory`` (module docstring); ``meta`` holds ``actions``, ``net_arch``,
    ``activation``, ``cells`` and the counters."""
    state = {name: np.asarray(w) for name, w in weights.items()}
    np.savez(directory / POLICY_WEIGHTS, **state)
    described = {
        "format": _FORMAT,
        "version": _VERSION,
        "observation_shape": list(obs.shape),
        "action": {"n": int(act.n)} if isinstance(act, spaces.Discrete)
        else {"shape": list(act.shape)},
        **meta,
    }  # fmt: skip
    (directory / POLICY_JSON).write_text(json.dumps(described, indent=2) + "\n")


def checkpoints(run_dir: Path) -> list[tuple[int, Path]]:
    """The checkpoints in ``run_dir/checkpoints`` (``iter_<N>``), by iteration N."""
    found = []
    for path in (run_dir / "checkpoints").glob(f"{CHECKPOINT_PREFIX}*"):
        digits = path.name[len(CHECKPOINT_PREFIX) :]
        if digits.isdigit() and path.is_dir():
            found.append((int(digits), path))
    return sorted(found)


def policy_dir(spec: str) -> Path:
    """The checkpoint directory ``rllib:DIR`` names: DIR itself, or a run's newest."""
    path = Path(spec[len(RLLIB_PREFIX) :].strip())
    if (path / POLICY_JSON).is_file():
        return path
    found = checkpoints(path) if path.is_dir() else []
    newest = found[-1][1] if found else None
    if newest is None:
        raise FileNotFoundError(
            f"policy {spec!r}: {str(path)!r} is neither an RLlib checkpoint of subsearch (with "
            f"{POLICY_JSON}) nor a run directory holding one"
        )
    return newest


def read_policy_json(directory: Path, name: str) -> dict[str, Any]:
    """The checkpoint's ``policy.json``, checked for its format."""
    try:
        described = json.loads((directory / POLICY_JSON).read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(f"policy {name!r}: unreadable {POLICY_JSON}: {exc}") from None
    if not isinstance(described, dict) or described.get("format") != _FORMAT:
        raise ConfigError(f"policy {name!r}: {POLICY_JSON} is not a subsearch RLlib policy")
    if described.get("version") != _VERSION:
        raise ConfigError(
            f"policy {name!r}: {POLICY_JSON} version {described.get('version')!r}; this "
            f"subsearch reads version {_VERSION}"
        )
    return described


class RLlibPolicy:
    """An RLlib PPO module whose ``predict`` returns the env's velocity commands."""

    def __init__(self, module: Any, actions: str, geometry: CellGeometry | None) -> None:
        self.module = module
        self.actions = actions
        self.geometry = geometry

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
    ) -> tuple[np.ndarray, Any]:
        import torch

        from .actions import waypoint_commands  # Stable-Baselines3's import: only when acting

        obs = np.asarray(observation, dtype=np.float32)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        with torch.no_grad():
            out = self.module.forward_inference({"obs": torch.from_numpy(batch)})
            dist = self.module.get_inference_action_dist_cls().from_logits(
                out["action_dist_inputs"]
            )
            if deterministic:
                dist = dist.to_deterministic()
            actions = dist.sample().numpy()
        if self.actions == "cell":
            commands = waypoint_commands(batch, self.geometry.waypoints(batch, actions))
        else:  # RLlib clips a Box action to its bounds before the env sees it
            commands = waypoint_commands(batch, np.clip(actions, -1.0, 1.0))
        return (commands[0] if single else commands), state


def load_rllib_policy(
    spec: str, observation_space: spaces.Box, geometry: CellGeometry | None = None
) -> RLlibPolicy:
    """``rllib:DIR``'s policy, read weights-only and checked against the env's observation;
    a cell policy reads the cells on ``geometry`` (the env's own)."""
    import torch
    from ray.rllib.algorithms.ppo.torch.default_ppo_torch_rl_module import (
        DefaultPPOTorchRLModule,
    )

    from .cells import CellGeometry

    directory = policy_dir(spec)
    described = read_policy_json(directory, spec)
    shape = tuple(described["observation_shape"])
    if shape != tuple(observation_space.shape):
        raise ConfigError(
            f"policy {spec!r}: it reads observations of shape {shape}, the env gives "
            f"{tuple(observation_space.shape)}" + (
                "; a fleet model needs --devices" if described.get("fleet") else ""
            )
        )  # fmt: skip
    actions = described["actions"]
    if actions == "cell":
        action_space: spaces.Space = spaces.Discrete(int(described["action"]["n"]))
        geometry = geometry or CellGeometry(**described["cells"])
        if geometry.n_actions != action_space.n:
            raise ConfigError(
                f"policy {spec!r}: {action_space.n} cell actions, the env's observation shows "
                f"{geometry.n_actions} cells"
            )
    else:
        action_space = spaces.Box(-1.0, 1.0, tuple(described["action"]["shape"]), np.float32)
    # RLlib's module warns of a deprecation in its own constructor: not the user's to act on
    quiet = logging.getLogger("ray._common.deprecation")
    level = quiet.level
    quiet.setLevel(logging.ERROR)
    try:
        module = DefaultPPOTorchRLModule(
            observation_space=spaces.Box(-np.inf, np.inf, shape, np.float32),
            action_space=action_space,
            inference_only=False,
            model_config=module_config(tuple(described["net_arch"]), described["activation"]),
        )
    finally:
        quiet.setLevel(level)
    try:
        with np.load(directory / POLICY_WEIGHTS, allow_pickle=False) as weights:
            state = {name: torch.from_numpy(weights[name]) for name in weights.files}
    except (OSError, ValueError) as exc:
        raise ConfigError(f"policy {spec!r}: unreadable {POLICY_WEIGHTS}: {exc}") from None
    _check_fit(spec, {k: tuple(v.shape) for k, v in module.state_dict().items()}, state)
    module.load_state_dict(state, strict=True)
    module.eval()
    return RLlibPolicy(module, actions, geometry)


def _check_fit(spec: str, expected: dict[str, tuple[int, ...]], state: dict[str, Any]) -> None:
    """Every tensor the module has, of its shape, and no other: else one line naming one."""
    missing = sorted(set(expected) - set(state))
    extra = sorted(set(state) - set(expected))
    wrong = [k for k in expected if k in state and tuple(state[k].shape) != expected[k]]
    problem = (
        f"no tensor {missing[0]!r}" if missing
        else f"an unknown tensor {extra[0]!r}" if extra
        else f"{wrong[0]!r} of shape {tuple(state[wrong[0]].shape)}, the network's is "
        f"{expected[wrong[0]]}" if wrong
        else None
    )  # fmt: skip
    if problem is not None:
        raise ConfigError(f"policy {spec!r}: {POLICY_WEIGHTS} does not fit its {POLICY_JSON}: "
                          f"{problem}")  # fmt: skip


