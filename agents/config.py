"""The config of a PPO training run: env, PPO and run-keeping sections, validated like every config.

A YAML file maps 1:1 onto :class:`TrainConfig` (``configs/ppo_ionian.yaml`` is the shipped
default); unknown keys, wrong types and out-of-range values raise
:class:`~subsearch_env.config.ConfigError` naming the dotted field, e.g.
``ppo.batch_size = 1000: must divide n_envs x n_steps = 16384``. The defaults are the
shipped file's, but for the env's reward shaping (the env's own default: none).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Literal

from subsearch_env.config import Config, ConfigError, bounded, from_mapping, load_yaml, to_mapping
from subsearch_env.drift.interaction import ConvoyConfig
from subsearch_env.envs.types import EnvConfig, ObsLayout
from subsearch_env.resources import check_bytes, check_threads

__all__ = [
    "DEFAULT_CONFIG",
    "EnvSection",
    "PPOSection",
    "RunSection",
    "TrainConfig",
    "check_resumable",
    "flat_mapping",
    "load_train_config",
]

# shipped with the package data of subsearch_env, like the scenarios
DEFAULT_CONFIG = Path(str(resources.files("subsearch_env") / "configs" / "ppo_ionian.yaml"))


@dataclass(frozen=True)
class EnvSection(Config):
    """The environment: a scenario (shipped name or YAML path), the fleet and the env's config.

    With ``generator`` (a generator YAML, e.g. ``configs/generator.yaml``, or ``shipped``)
    the episodes come from the scenario generator's ``train`` instances instead of
    ``scenario``: a pool of ``pool_size`` pre-drifted scenes, ``pool_refresh`` of them replaced
    after every rollout (:mod:`agents.scene_pool`), each searched by its instance's own device
    with SubSearch-v1's observation (the device's traits); cell actions only. ``fleet``: the
    generator's fleet instances (1-3 devices for 1-3 targets; one policy shared by every
    device, teammates in fixed slots so that one observation fits every fleet size).

    Without ``devices`` the env is SubSearch-v0, one device: ``config.device``. With
    ``devices`` (catalogue names, e.g. ``[rov, auv, sonar]``) it is multi_search_v0, searched
    by that fleet with one policy shared by every device, for ``n_targets`` submersibles lost
    together as ``convoy`` (:class:`~subsearch_env.drift.interaction.ConvoyConfig`; None: its
    defaults). The rule: the fleet is named in one place only, so with ``devices`` set
    ``config.device`` must keep its default (it is not passed to the env); ``n_targets`` > 1
    and ``convoy`` need ``devices`` (SubSearch-v0 searches for one submersible).
    """

    scenario: str = "ionian"
    devices: tuple[str, ...] | None = None
    n_targets: int = bounded(1, ge=1)
    convoy: ConvoyConfig | None = None
    config: EnvConfig = field(default_factory=EnvConfig)
    generator: str | None = None
    fleet: bool = False
    pool_size: int = bounded(256, ge=1)
    pool_refresh: int = bounded(2, ge=0)

    def validate(self) -> None:
        if self.fleet and self.generator is None:
            raise ConfigError(
                "fleet = True: draws the generator's fleet instances; needs generator set"
            )
        if self.generator is not None:
            for name, default in (("scenario", "ionian"), ("devices", None)):
                if getattr(self, name) != default:
                    raise ConfigError(
                        f"{name} = {getattr(self, name)!r}: the generator draws the scenario "
                        "and the device; leave it out with generator set"
                    )
            if self.config.device != EnvConfig().device:
                raise ConfigError(
                    f"config.device = {self.config.device!r}: the generator draws the device; "
                    "leave it out with generator set"
                )
        if self.devices is None:
            if self.n_targets != 1 or self.convoy is not None:
                field_name = "n_targets" if self.n_targets != 1 else "convoy"
                raise ConfigError(
                    f"{field_name} = {getattr(self, field_name)!r}: needs devices = [...] "
                    "(several targets are searched by the multi-device env)"
                )
            return
        if not self.devices:
            raise ConfigError("devices = (): must name at least one device, e.g. [rov, auv]")
        default_device = EnvConfig().device
        if self.config.device != default_device:
            raise ConfigError(
                f"config.device = {self.config.device!r}: conflicts with devices = "
                f"{list(self.devices)}; with devices set leave config.device out (the fleet "
                "is devices)"
            )

    @property
    def n_agents(self) -> int:
        """Devices per episode: SB3 envs per episode of the vector env (a generator's fleets:
        at most 3, the shipped generator's largest)."""
        if self.fleet:
            return 3
        return 1 if self.devices is None else len(self.devices)

    def kwargs(self) -> dict[str, Any]:
        """The env config's keyword arguments of the vector envs (besides scenario and fleet):
        SubSearch-v0's, or with ``devices`` the multi-device env's (no ``device``)."""
        kwargs = to_mapping(self.config)
        if self.devices is not None:
            del kwargs["device"]
        return kwargs


@dataclass(frozen=True)
class PPOSection(Config):
    """Stable-Baselines3 PPO: actions, policy network and the algorithm's hyper-parameters.

    ``actions``: ``waypoint`` (the policy names a point of the belief grid to head for, see
    :mod:`agents.train`), ``cell`` (it picks a cell of its observation's window or coarse
    map to head for, :mod:`agents.cells`; one device) or ``native`` (the env's own action
    space). ``pretrain_steps`` > 0
    first clones the ``teacher`` (the greedy belief search; on a generator run also the
    receding-horizon ``planner``) into the policy and value networks by DAgger:
    ``pretrain_rounds`` rounds of that many decisions, each fitted in ``pretrain_epochs``
    passes over all rounds' data in minibatches of ``batch_size`` (waypoints, one device;
    :mod:`agents.pretrain`). ``policy``: an MLP on the
    flat observation, ``net_arch`` the hidden layers of its separate policy and value
    networks. One rollout is ``n_envs`` x ``n_steps`` decisions, split into minibatches of
    ``batch_size`` for each of ``n_epochs`` passes. ``learning_rate_final`` (if set) anneals
    the rate linearly to it over ``total_timesteps``. ``seed`` seeds torch and the training
    episodes (see :class:`RunSection`).
    """

    actions: Literal["waypoint", "cell", "native"] = "cell"
    policy: Literal["MlpPolicy"] = "MlpPolicy"
    net_arch: tuple[int, ...] = bounded((128, 128), ge=1)
    activation: Literal["tanh", "relu"] = "tanh"
    log_std_init: float = 0.0  # initial log std of continuous actions (waypoints: half-extents)
    n_envs: int = bounded(64, ge=1)
    n_steps: int = bounded(256, ge=1)
    batch_size: int = bounded(2048, ge=2)
    n_epochs: int = bounded(5, ge=1)
    learning_rate: float = bounded(1e-4, gt=0.0)
    learning_rate_final: float | None = bounded(5.5e-5, gt=0.0)
    gamma: float = bounded(0.995, gt=0.0, le=1.0)
    gae_lambda: float = bounded(0.95, ge=0.0, le=1.0)
    clip_range: float = bounded(0.2, gt=0.0)
    ent_coef: float = bounded(0.0, ge=0.0)
    vf_coef: float = bounded(0.5, ge=0.0)
    max_grad_norm: float = bounded(0.5, gt=0.0)
    total_timesteps: int = bounded(5_000_000, ge=1)
    pretrain_steps: int = bounded(65_536, ge=0)
    pretrain_rounds: int = bounded(4, ge=1)
    pretrain_epochs: int = bounded(10, ge=1)
    teacher: Literal["greedy", "planner"] = "greedy"
    seed: int = bounded(1_000_000, ge=0)
    device: Literal["cpu", "cuda", "auto"] = "cpu"

    def validate(self) -> None:
        if not self.net_arch:
            raise ConfigError("net_arch = (): must list at least one hidden layer")
        rollout = self.n_envs * self.n_steps
        if rollout % self.batch_size:
            raise ConfigError(
                f"batch_size = {self.batch_size}: must divide n_envs x n_steps = {rollout}"
            )


@dataclass(frozen=True)
class RunSection(Config):
    """Run keeping: checkpoints, the held-out evaluation, threads (all counts in env steps).

    ``torch_threads`` serve the network; ``env_threads`` the env's compiled step (at most
    numba's ``NUMBA_NUM_THREADS``, by default the cores).

    Training env i draws its episodes from the stream seeded ``ppo.seed + s + i``, s the steps
    already trained when the segment (the run, or a resume) started: all below
    ``ppo.seed + ppo.total_timesteps + ppo.n_envs``. Evaluation episodes are seeded
    ``eval_seed + i``, i < ``eval_episodes``, which must lie outside that range: held out.
    The defaults also keep both clear of ``subsearch evaluate``'s seeds 0, 1, ... (up to
    500,000 episodes).
    """

    checkpoint_every_steps: int = bounded(500_000, ge=1)
    keep_checkpoints: int = bounded(2, ge=1)
    eval_every_steps: int = bounded(500_000, ge=1)
    eval_episodes: int = bounded(256, ge=1)
    eval_seed: int = bounded(500_000, ge=0)
    # the generator's runs are scored on a frozen suite's scenarios (agents.suite_eval)
    val_suite: str = "val"
    val_episodes: int = bounded(8, ge=1)
    # One thread each: on a shared 2-core machine two pools spin-waiting for each other
    # collapse under any other load (4,200 steps/s against 12,400 with one busy neighbour).
    torch_threads: int = bounded(1, ge=1)
    env_threads: int = bounded(1, ge=1)  # numba threads of the env's compiled step

    def validate(self) -> None:
        check_threads("torch_threads", self.torch_threads)
        check_threads("env_threads", self.env_threads)


@dataclass(frozen=True)
class TrainConfig(Config):
    """Everything ``subsearch train`` takes: the ``env``, ``ppo`` and ``train`` sections."""

    env: EnvSection = field(default_factory=EnvSection)
    ppo: PPOSection = field(default_factory=PPOSection)
    train: RunSection = field(default_factory=RunSection)

    def validate(self) -> None:
        if self.ppo.pretrain_steps and (
            self.ppo.actions == "native" or self.env.devices is not None
        ):
            raise ConfigError(
                f"ppo.pretrain_steps = {self.ppo.pretrain_steps}: cloning the greedy search "
                "needs ppo.actions 'waypoint' or 'cell' and one device (no env.devices); "
                "set it to 0"
            )
        if self.env.generator is not None and self.ppo.actions != "cell":
            raise ConfigError(
                f"ppo.actions = {self.ppo.actions!r}: a generator run takes cell actions (each "
                "scene's own cells); set it to 'cell'"
            )
        if self.ppo.teacher != "greedy" and self.env.generator is None:
            raise ConfigError(
                f"ppo.teacher = {self.ppo.teacher!r}: the planner teaches a generator run "
                "only (env.generator); set it to 'greedy'"
            )
        if self.ppo.actions == "cell" and self.env.devices is not None:
            raise ConfigError(
                "ppo.actions = 'cell': one device only (the cells are its own observation's); "
                "use 'waypoint' with env.devices"
            )
        if self.ppo.actions != "native" and self.env.config.action_type != "continuous":
            raise ConfigError(
                f"ppo.actions = {self.ppo.actions!r}: needs env.config.action_type = 'continuous' "
                f"(the waypoint becomes a velocity command), got {self.env.config.action_type!r}"
            )
        self._check_rollout_bytes()
        reward = self.env.config.reward
        if reward.shaping_scale > 0.0 and reward.shaping_gamma != self.ppo.gamma:
            raise ConfigError(
                f"env.config.reward.shaping_gamma = {reward.shaping_gamma}: must equal "
                f"ppo.gamma = {self.ppo.gamma} (potential-based shaping leaves the optimal "
                "policy unchanged only for the learner's own discount)"
            )
        train_seeds = (self.ppo.seed, self.ppo.seed + self.ppo.total_timesteps + self.ppo.n_envs)
        eval_seeds = (self.train.eval_seed, self.train.eval_seed + self.train.eval_episodes)
        if eval_seeds[0] < train_seeds[1] and train_seeds[0] < eval_seeds[1]:
            raise ConfigError(
                f"train.eval_seed = {self.train.eval_seed}: its seeds [{eval_seeds[0]}, "
                f"{eval_seeds[1]}) overlap the training seeds [{train_seeds[0]}, "
                f"{train_seeds[1]}): held-out episodes must come from other seeds"
            )


    def rollout_bytes(self) -> int:
        """Memory of SB3's rollout buffer: per decision of each of n_envs x devices SB3 envs,
        the observation, the action and six scalars (reward, return, value, ...), float32."""
        obs = self.env.config.observation
        obs_size = ObsLayout.of(
            obs.coarse_cells, obs.window_cells, self.env.n_agents, obs.device_traits,
            obs.teammate_slots,
        ).size  # fmt: skip
        per_decision = 4 * (obs_size + 2 + 6)
        return self.ppo.n_steps * self.ppo.n_envs * self.env.n_agents * per_decision

    def _check_rollout_bytes(self) -> None:
        p = self.ppo
        check_bytes(
            "ppo.n_steps", p.n_steps,
            f"a rollout of n_envs x n_steps = {p.n_envs * p.n_steps:.3g} decisions",
            self.rollout_bytes(), "lower ppo.n_steps or ppo.n_envs",
        )  # fmt: skip


def flat_mapping(mapping: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    """A nested mapping's leaves by dotted key (``{"ppo": {"gamma": 1}}`` -> ``ppo.gamma``)."""
    flat: dict[str, Any] = {}
    for key, value in mapping.items():
        if isinstance(value, dict):
            flat.update(flat_mapping(value, f"{prefix}{key}."))
        else:
            flat[f"{prefix}{key}"] = value
    return flat


def check_resumable(
    saved: Config, config: Config, may_change: tuple[str, ...], allowed: str, out_dir: Path
) -> None:
    """Refuse a resume whose config differs from the run's own ``saved`` in a field outside
    ``may_change`` (dotted prefixes); ``allowed`` says in words what may change."""
    before, after = flat_mapping(to_mapping(saved)), flat_mapping(to_mapping(config))
    changed = [k for k in before if before[k] != after[k] and not k.startswith(may_change)]
    if changed:
        shown = ", ".join(f"{k}: {before[k]!r} -> {after[k]!r}" for k in changed)
        raise ConfigError(
            f"{out_dir}: cannot resume with a different config ({shown}); only {allowed} may "
            "change"
        )


def load_train_config(path: str | Path = DEFAULT_CONFIG) -> TrainConfig:
    """Read and validate a training YAML; errors name the file and the dotted field."""
    data = load_yaml(path)
    try:
        return from_mapping(TrainConfig, {} if data is None else data)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
