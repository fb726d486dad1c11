"""PPO training on Ray RLlib: the generalist on the generator's seas, or a fleet, on N env runners.

``train_rllib(config, out_dir)`` trains :class:`~.rllib_config.RLlibTrainConfig`'s PPO (RLlib's
new API stack) on a Ray cluster: the one ``address`` names (or ``RAY_ADDRESS``), else a local
one started here with this machine's cores and stopped at the end. A cluster already started
in this process (``ray.init`` by the caller) is used as it is and left running. The envs are
:mod:`agents.rllib_envs`'. The run is kept in ``out_dir``:

- ``config.yaml``: the resolved config; ``meta.json``: versions, the cluster's resources, one
  entry per segment, and each checkpoint's sha256 (of every file in it);
- ``checkpoints/iter_<N>/``: RLlib's checkpoint after iteration N (every
  ``train.checkpoint_every`` iterations and at the end; the newest ``keep_checkpoints``
  kept), with the policy alone beside it (:mod:`agents.rllib_policy`), for
  ``subsearch evaluate --policy rllib:DIR``;
- ``progress.jsonl``: one line of figures per iteration; ``tensorboard/``: the same figures.

RLlib's checkpoints are pickles: ``resume`` loads only one this run wrote, its files' sha256
as ``meta.json`` records them. A resumed segment's envs draw fresh episodes: their seeds
(episodes and the scenes each env holds) are offset by the iterations already done.

Before any env runner starts, the driver compiles the numba kernels (or loads them from
numba's disk cache): the runners then load them from the cache instead of each compiling.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import platform
import shutil
import sys
import time
from pathlib import Path
from typing import Any

from subsearch_env.atomic import write_text
from subsearch_env.config import ConfigError, to_mapping

from .config import check_resumable
from .rllib_config import RLlibTrainConfig, load_rllib_config
from .rllib_policy import CHECKPOINT_PREFIX, checkpoints, export_policy, module_config

__all__ = ["train_rllib"]

_RESUMABLE = (
    "rllib.iterations",
    "rllib.env_runners",
    "rllib.cpus_per_env_runner",
    "rllib.learners",
    "rllib.cpus_per_learner",
    "rllib.gpus_per_learner",
    "train.",
)
_SEED_OFFSET_PER_ITERATION = 1_000  # a resumed segment's seeds: clear of the earlier ones'
_POLICY_ID = "shared"  # the fleet's one policy, every agent mapped to it


def _policy_of_agent(agent_id: Any, *args: Any, **kwargs: Any) -> str:
    return _POLICY_ID


def _tree_sha256(directory: Path) -> str:
    """One digest of every file below ``directory``: names and contents."""
    digest = hashlib.sha256()
    for path in sorted(p for p in directory.rglob("*") if p.is_file()):
        digest.update(str(path.relative_to(directory)).encode() + b"\0")
        digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()


def _read_meta(path: Path) -> dict[str, Any]:
    try:
        meta = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ConfigError(f"{path}: unreadable run record ({exc})") from None
    if not isinstance(meta, dict) or not isinstance(meta.get("checkpoints", {}), dict):
        raise ConfigError(f"{path}: corrupt run record, not an RLlib run's meta.json")
    return meta


def _resume_point(config: RLlibTrainConfig, out_dir: Path) -> tuple[int, Path] | None:
    """The verified newest checkpoint of the run in ``out_dir`` and its iteration."""
    if not (out_dir / "config.yaml").is_file():
        raise ConfigError(f"{out_dir}: no run to resume (no config.yaml); drop --resume")
    allowed = "the iterations, the env runners, the learners and the train section"
    saved = load_rllib_config(out_dir / "config.yaml")
    check_resumable(saved, config, _RESUMABLE, allowed, out_dir)
    found = checkpoints(out_dir)
    if not found:
        raise ConfigError(f"{out_dir}: the run has no checkpoint yet; start it again without "
                          "--resume")  # fmt: skip
    iteration, path = found[-1]
    recorded = _read_meta(out_dir / "meta.json").get("checkpoints", {}).get(path.name)
    if recorded is None:
        raise ConfigError(
            f"{path}: not a checkpoint this run wrote (not recorded in meta.json); refusing to "
            "load it: RLlib checkpoints are pickles that can run code"
        )
    if _tree_sha256(path) != recorded:
        raise ConfigError(
            f"{path}: its files' sha256 is not the one this run recorded in meta.json "
            "(truncated, corrupt or replaced); refusing to load it"
        )
    return iteration, path


def _ppo_config(config: RLlibTrainConfig, seed_offset: int) -> Any:
    """RLlib's ``PPOConfig`` of the run."""
    from ray.rllib.algorithms.ppo import PPOConfig

    from .rllib_envs import FLEET_ENV, GENERATOR_ENV

    r = config.rllib
    env_config = {"env": to_mapping(config.env), "seed": r.seed + seed_offset,
                  "envs_per_env_runner": r.envs_per_env_runner,
                  "refresh_every_episodes": r.refresh_every_episodes}  # fmt: skip
    ppo = (
        PPOConfig()
        .environment(FLEET_ENV if config.fleet else GENERATOR_ENV, env_config=env_config,
                     disable_env_checking=True)
        .env_runners(
            num_env_runners=r.env_runners, num_cpus_per_env_runner=r.cpus_per_env_runner,
            num_envs_per_env_runner=r.envs_per_env_runner,
            rollout_fragment_length=r.rollout_fragment_length,
        )
        .learners(num_learners=r.learners, num_cpus_per_learner=r.cpus_per_learner,
                  num_gpus_per_learner=r.gpus_per_learner)
        .training(
            lr=r.learning_rate, gamma=r.gamma, lambda_=r.gae_lambda, clip_param=r.clip_range,
            entropy_coeff=r.ent_coef, vf_loss_coeff=r.vf_coef, grad_clip=r.max_grad_norm,
            train_batch_size_per_learner=r.train_batch_size, minibatch_size=r.minibatch_size,
            num_epochs=r.num_epochs,
        )
        .rl_module(model_config=module_config(r.net_arch, r.activation))
        .debugging(seed=r.seed + seed_offset)
    )  # fmt: skip
    if config.fleet:
        ppo = ppo.multi_agent(policies={_POLICY_ID}, policy_mapping_fn=_policy_of_agent)
    return ppo


def _start_ray(address: str | None, config: RLlibTrainConfig) -> bool:
    """Connect to the cluster (module docstring); True when this call started it."""
    import ray

    if ray.is_initialized():
        return False
    threads = str(config.train.env_threads)
    env_vars = {"NUMBA_NUM_THREADS": threads, "OMP_NUM_THREADS": str(config.train.torch_threads)}
    address = address or os.environ.get("RAY_ADDRESS") or None
    ray.init(
        address=address, num_cpus=None if address else os.cpu_count(),
        include_dashboard=False, log_to_driver=False, logging_level="ERROR",
        runtime_env={"env_vars": env_vars},
    )  # fmt: skip
    return True


def _figures(result: dict[str, Any], policy_id: str) -> dict[str, float]:
    """The iteration's figures of RLlib's result dict, by TensorBoard tag."""
    runners = result.get("env_runners", {})
    learner = result.get("learners", {}).get(policy_id, {})
    picked = {
        "rollout/ep_rew_mean": runners.get("episode_return_mean"),
        "rollout/ep_len_mean": runners.get("episode_len_mean"),
        "rollout/episodes": runners.get("num_episodes"),
        "time/env_steps": result.get("num_env_steps_sampled_lifetime"),
        "train/policy_loss": learner.get("policy_loss"),
        "train/value_loss": learner.get("vf_loss"),
        "train/entropy": learner.get("entropy"),
        "train/approx_kl": learner.get("mean_kl_loss"),
    }
    # an iteration in which no episode ended reports NaN means: nothing to show, not a figure
    return {
        k: float(v) for k, v in picked.items()
        if isinstance(v, (int, float)) and math.isfinite(v)
    }  # fmt: skip


def _write_meta(out_dir: Path, config: RLlibTrainConfig, update: dict[str, Any]) -> None:
    path = out_dir / "meta.json"
    if path.is_file():
        meta = _read_meta(path)
    else:
        import numpy as np
        import ray
        import torch

        import subsearch_env

        meta = {
            "package": "subsearch-env", "version": subsearch_env.__version__,
            "python": platform.python_version(), "ray": ray.__version__,
            "torch": torch.__version__, "numpy": np.__version__, "backend": "rllib",
            "segments": [], "checkpoints": {},
        }  # fmt: skip
    if "segment" in update:
        meta["segments"].append(update["segment"])
    if "checkpoint" in update:
        name, digest = update["checkpoint"]
        meta["checkpoints"][name] = digest
    for gone in update.get("removed", ()):
        meta["checkpoints"].pop(gone, None)
    write_text(path, json.dumps(meta, indent=1) + "\n")


def _save(algo: Any, config: RLlibTrainConfig, out_dir: Path, iteration: int,
          env_steps: int) -> Path:  # fmt: skip
    """RLlib's checkpoint and the policy alone, written to a temporary name then renamed."""
    from .cells import CellGeometry

    directory = out_dir / "checkpoints"
    final = directory / f"{CHECKPOINT_PREFIX}{iteration:06d}"
    partial = directory / f".{final.name}.partial"
    shutil.rmtree(partial, ignore_errors=True)
    algo.save_to_path(str(partial.resolve()))
    policy_id = _POLICY_ID if config.fleet else "default_policy"
    module = algo.get_module(policy_id)  # the local runner's: for its spaces
    weights = algo.learner_group.get_weights([policy_id])[policy_id]
    meta: dict[str, Any] = {
        "actions": config.rllib.actions, "net_arch": list(config.rllib.net_arch),
        "activation": config.rllib.activation, "fleet": config.fleet,
        "traits": bool(config.env.config.observation.device_traits) or not config.fleet,
        "iteration": iteration, "env_steps": env_steps,
    }  # fmt: skip
    if not config.fleet:
        meta["cells"] = _default_cells(config, CellGeometry)
    export_policy(weights, module.observation_space, module.action_space, partial, meta)
    shutil.rmtree(final, ignore_errors=True)
    partial.rename(final)
    _write_meta(out_dir, config, {"checkpoint": (final.name, _tree_sha256(final))})
    old = checkpoints(out_dir)[: -config.train.keep_checkpoints]
    for _, path in old:
        shutil.rmtree(path, ignore_errors=True)
    _write_meta(out_dir, config, {"removed": [p.name for _, p in old]})
    return final


def _default_cells(config: RLlibTrainConfig, geometry_class: Any) -> dict[str, Any]:
    """The cells of the first train scene (a loaded policy reads its env's own)."""
    from dataclasses import asdict

    from baselines.base import search_setup
    from subsearch_env.envs.generator import train_instance
    from subsearch_env.envs.generator_config import load_generator
    from subsearch_env.envs.suites import TRAIN_SEEDS_FROM

    from .scene_pool import scene_config, scene_engine

    name = "generator" if config.env.generator == "shipped" else config.env.generator
    instance = train_instance(TRAIN_SEEDS_FROM + config.rllib.seed, load_generator(name))
    engine = scene_engine(instance, scene_config(config.env.config))
    return asdict(geometry_class.of(search_setup(engine, agent=0)))


def train_rllib(
    config: RLlibTrainConfig, out_dir: Path, *, resume: bool = False,
    address: str | None = None, progress: bool = True,
) -> Path:  # fmt: skip
    """Train (module docstring); returns the final checkpoint's directory. On SIGINT/SIGTERM
    the iteration under way finishes, a checkpoint is saved and TrainingInterrupted raised."""
    import ray

    from subsearch_env.warmup import warm_kernels

    from .callbacks import StopOnSignal
    from .rllib_envs import register_envs
    from .train import TrainingInterrupted

    out_dir.mkdir(parents=True, exist_ok=True)
    point = _resume_point(config, out_dir) if resume else None
    if not resume and checkpoints(out_dir):
        raise ConfigError(f"{out_dir}: holds a run already; --resume it or choose another --out")
    start = point[0] if point else 0
    if start >= config.rllib.iterations:
        raise ConfigError(
            f"rllib.iterations = {config.rllib.iterations}: the run has done {start} already; "
            "raise it (--iterations) to go on"
        )
    write_text(out_dir / "config.yaml", _yaml(config))
    warm_kernels(progress=progress)
    started_ray = _start_ray(address, config)
    from torch.utils.tensorboard import SummaryWriter

    register_envs()
    say = print if progress else (lambda *a, **k: None)
    say(f"rllib: {config.rllib.env_runners} env runner(s) of "
        f"{config.rllib.cpus_per_env_runner:g} CPU on a cluster of "
        f"{ray.cluster_resources().get('CPU', 0):g} CPUs; building the algorithm...",
        file=sys.stderr)  # fmt: skip
    algo = _ppo_config(config, start * _SEED_OFFSET_PER_ITERATION).build_algo()
    policy_id = _POLICY_ID if config.fleet else "default_policy"
    writer = SummaryWriter(str(out_dir / "tensorboard"))
    segment = {"from_iteration": start, "resources": ray.cluster_resources(),
               "started": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())}  # fmt: skip
    final: Path | None = None
    env_steps, iteration = 0, start
    try:
        if point is not None:
            algo.restore_from_path(str(point[1].resolve()))
            say(f"resumed from {point[1]} (iteration {start})", file=sys.stderr)
        with StopOnSignal() as stop, (out_dir / "progress.jsonl").open("a") as log:
            for iteration in range(start + 1, config.rllib.iterations + 1):
                result = algo.train()
                figures = _figures(result, policy_id)
                env_steps = int(figures.get("time/env_steps", 0))
                for tag, value in figures.items():
                    writer.add_scalar(tag, value, env_steps)
                log.write(json.dumps({"iteration": iteration, **figures}) + "\n")
                log.flush()
                say(_line(iteration, config.rllib.iterations, figures, result))
                last = iteration == config.rllib.iterations
                if last or iteration % config.train.checkpoint_every == 0 or stop.requested:
                    final = _save(algo, config, out_dir, iteration, env_steps)
                if stop.requested:
                    raise TrainingInterrupted(final)
    except KeyboardInterrupt as exc:
        if isinstance(exc, TrainingInterrupted):
            raise
        final = _save(algo, config, out_dir, iteration, env_steps)
        raise TrainingInterrupted(final) from None
    finally:
        writer.close()
        segment["to_env_steps"] = env_steps
        _write_meta(out_dir, config, {"segment": segment})
        algo.stop()
        if started_ray:
            ray.shutdown()
    assert final is not None
    return final


def _line(iteration: int, total: int, figures: dict[str, float], result: dict[str, Any]) -> str:
    """The iteration's progress line: steps so far, this iteration's rate, the episodes'."""
    steps = figures.get("time/env_steps", 0)
    sampled = result.get("env_runners", {}).get("num_env_steps_sampled", 0)
    seconds = result.get("time_this_iter_s", 0.0)
    parts = [f"iteration {iteration}/{total}", f"{steps:,.0f} env steps"]
    if seconds:
        parts.append(f"{sampled / seconds:,.0f} steps/s")
    if "rollout/ep_rew_mean" in figures:
        parts.append(f"return {figures['rollout/ep_rew_mean']:.2f}")
    if "rollout/ep_len_mean" in figures:
        parts.append(f"length {figures['rollout/ep_len_mean']:.1f}")
    return ", ".join(parts)


def _yaml(config: RLlibTrainConfig) -> str:
    import yaml

    return yaml.safe_dump(to_mapping(config), sort_keys=False)
