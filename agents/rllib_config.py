"""The config of an RLlib training run: env, RLlib PPO and run-keeping sections, validated.

A YAML file maps 1:1 onto :class:`RLlibTrainConfig` (``configs/rllib_generalist.yaml``, the
default of ``subsearch train --backend rllib``, and ``configs/rllib_fleet.yaml``). The ``env``
section is the SB3 configs' own (:class:`~agents.config.EnvSection`), so one sea, fleet or
generator is written the same for both backends. Errors name the dotted field, e.g.
``rllib.minibatch_size = 4096: must be <= rllib.train_batch_size = 2048``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Literal

from subsearch_env.config import Config, ConfigError, bounded, from_mapping, load_yaml
from subsearch_env.resources import check_threads

from .config import EnvSection

__all__ = [
    "DEFAULT_RLLIB_CONFIG",
    "RLlibRunSection",
    "RLlibSection",
    "RLlibTrainConfig",
    "load_rllib_config",
]

DEFAULT_RLLIB_CONFIG = Path(
    str(resources.files("subsearch_env") / "configs" / "rllib_generalist.yaml")
)


@dataclass(frozen=True)
class RLlibSection(Config):
    """RLlib's PPO (its new API stack): actions, network, hyper-parameters and env runners.

    ``actions``: ``cell`` (one device: a cell of its observation to head for,
    :mod:`agents.cells`) or ``waypoint`` (a point of the belief grid in half-extents; the
    fleet's). ``net_arch``: the hidden layers of the separate policy and value MLPs.

    One iteration samples ``train_batch_size`` decisions from ``env_runners`` env runners
    (each ``envs_per_env_runner`` envs, ``rollout_fragment_length`` decisions per env per
    sample, or ``auto``) and makes ``num_epochs`` passes over them in minibatches of
    ``minibatch_size``. Each env runner asks Ray for ``cpus_per_env_runner`` CPUs: fractions
    let a 2-core machine hold the driver, the learner and two runners. ``learners`` = 0 trains
    on the driver; more start that many learner actors of ``cpus_per_learner`` CPUs (and
    ``gpus_per_learner`` GPUs each, on a cluster that has them). ``seed`` seeds torch, the
    env runners' episodes and the generator scenes each env holds.

    Each env holds ``env.pool_size`` scenes and replaces ``env.pool_refresh`` of them after
    every ``refresh_every_episodes`` episodes, drifting the new ones in its own runner: a
    drift costs ~1 s of CPU, some fifty episodes' worth, so a scene serves hundreds.
    """

    actions: Literal["cell", "waypoint"] = "cell"
    net_arch: tuple[int, ...] = bounded((256, 256), ge=1)
    activation: Literal["tanh", "relu"] = "tanh"
    learning_rate: float = bounded(1e-4, gt=0.0)
    gamma: float = bounded(0.995, gt=0.0, le=1.0)
    gae_lambda: float = bounded(0.95, ge=0.0, le=1.0)
    clip_range: float = bounded(0.2, gt=0.0)
    ent_coef: float = bounded(0.0, ge=0.0)
    vf_coef: float = bounded(0.5, ge=0.0)
    max_grad_norm: float = bounded(0.5, gt=0.0)
    train_batch_size: int = bounded(4096, ge=2)
    minibatch_size: int = bounded(1024, ge=1)
    num_epochs: int = bounded(5, ge=1)
    iterations: int = bounded(500, ge=1)
    env_runners: int = bounded(2, ge=0)
    cpus_per_env_runner: float = bounded(0.5, gt=0.0)
    envs_per_env_runner: int = bounded(4, ge=1)
    refresh_every_episodes: int = bounded(256, ge=1)
    rollout_fragment_length: int | Literal["auto"] = "auto"
    learners: int = bounded(0, ge=0)
    cpus_per_learner: float = bounded(1.0, gt=0.0)
    gpus_per_learner: float = bounded(0.0, ge=0.0)
    seed: int = bounded(1_000_000, ge=0)

    def validate(self) -> None:
        if not self.net_arch:
            raise ConfigError("net_arch = (): must list at least one hidden layer")
        if self.minibatch_size > self.train_batch_size:
            raise ConfigError(
                f"minibatch_size = {self.minibatch_size}: must be <= train_batch_size = "
                f"{self.train_batch_size}"
            )
        if isinstance(self.rollout_fragment_length, int) and self.rollout_fragment_length < 1:
            raise ConfigError(
                f"rollout_fragment_length = {self.rollout_fragment_length}: must be >= 1 or 'auto'"
            )


@dataclass(frozen=True)
class RLlibRunSection(Config):
    """Run keeping: a checkpoint every ``checkpoint_every`` iterations (and at the end), the
    newest ``keep_checkpoints`` kept; threads of each process (the network's torch threads,
    the env's numba threads)."""

    checkpoint_every: int = bounded(10, ge=1)
    keep_checkpoints: int = bounded(2, ge=1)
    torch_threads: int = bounded(1, ge=1)
    env_threads: int = bounded(1, ge=1)

    def validate(self) -> None:
        check_threads("torch_threads", self.torch_threads)
        check_threads("env_threads", self.env_threads)


@dataclass(frozen=True)
class RLlibTrainConfig(Config):
    """Everything ``subsearch train --backend rllib`` takes: ``env``, ``rllib``, ``train``.

    Two kinds of run: one device on the generator's seas (``env.generator``, cell actions,
    SubSearch-v1's observation) or a fleet on multi_search_v0 (``env.devices``, waypoint
    actions, one policy shared by every device through RLlib's PettingZoo wrapper)."""

    env: EnvSection = field(default_factory=lambda: EnvSection(generator="shipped"))
    rllib: RLlibSection = field(default_factory=RLlibSection)
    train: RLlibRunSection = field(default_factory=RLlibRunSection)

    @property
    def fleet(self) -> bool:
        return self.env.devices is not None

    def validate(self) -> None:
        env = self.env
        if env.fleet:
            raise ConfigError(
                "env.fleet = True: RLlib trains the generator's single devices or a fleet named "
                "by env.devices; leave fleet out"
            )
        if env.generator is None and env.devices is None:
            raise ConfigError(
                "env: set generator (one device on the generator's seas) or devices (a fleet "
                "on multi_search_v0)"
            )
        wanted = "waypoint" if self.fleet else "cell"
        if self.rllib.actions != wanted:
            kind = "a fleet (env.devices)" if self.fleet else "a generator run"
            raise ConfigError(
                f"rllib.actions = {self.rllib.actions!r}: {kind} takes {wanted!r} actions"
            )
        if env.config.action_type != "continuous":
            raise ConfigError(
                f"env.config.action_type = {env.config.action_type!r}: must be 'continuous' "
                "(cells and waypoints become velocity commands)"
            )
        reward = env.config.reward
        if reward.shaping_scale > 0.0 and reward.shaping_gamma != self.rllib.gamma:
            raise ConfigError(
                f"env.config.reward.shaping_gamma = {reward.shaping_gamma}: must equal "
                f"rllib.gamma = {self.rllib.gamma} (potential-based shaping leaves the optimal "
                "policy unchanged only for the learner's own discount)"
            )


def load_rllib_config(path: str | Path = DEFAULT_RLLIB_CONFIG) -> RLlibTrainConfig:
    """Read and validate an RLlib training YAML; errors name the file and the dotted field."""
    data = load_yaml(path)
    try:
        return from_mapping(RLlibTrainConfig, {} if data is None else data)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
