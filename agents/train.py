"""PPO training of a SubSearch-v0 searcher with Stable-Baselines3, on the native vector env.

``train(config, out_dir)`` trains :class:`~.config.TrainConfig`'s PPO on
:class:`~subsearch_env.envs.SubSearchVecEnvSB3` (one compiled engine steps all ``n_envs``
episodes) or, with ``env.devices`` set, a policy shared by the fleet on
:class:`~subsearch_env.envs.MultiSearchVecEnvSB3` (``n_envs`` episodes x A devices, each an SB3
env; step counts are device decisions), and keeps the run in ``out_dir``:

- ``model.zip``: the final model; ``best_model.zip``: the best on the held-out evaluation;
- ``checkpoints/ppo_<steps>_steps.zip``: weights, optimizer state and step count, for
  ``train(..., resume=True)``;
- ``config.yaml``: the resolved config; ``meta.json``: package version, git commit, library
  versions and one entry per training segment;
- ``eval_history.json``: every held-out evaluation; ``tensorboard/``: the logs.

Actions. The device always heads for a point of the belief at cruise speed for the decision
interval; the policy names it:
- ``ppo.actions = "cell"`` (the default): as one of the cells its observation shows
  (:mod:`agents.cells`);
- ``"waypoint"``: as a point in the observation's own frame, in grid half-extents from the
  belief grid's centre, (north, east), in [-1, 1] so that it always lies over the belief. The
  untrained policy's mean waypoint, the grid's centre, takes the device from the host ship to
  the drift cloud at once.

With the env's own velocity actions, a random policy wanders near the ship and never reaches
the cloud 2.5 km away, and PPO learns nothing (see docs/benchmarks.md). ``ppo.pretrain_steps``
first clones the greedy search into the policy (:mod:`agents.pretrain`). A model's
``predict`` turns its cells or waypoints into the env's velocity commands
(:class:`~agents.cells.CellPolicy`, :class:`WaypointPolicy`), so a saved model drives
SubSearch-v0 as any SB3 model does: ``PPO.load("model.zip").predict(obs)``.
"""

from __future__ import annotations

import datetime as dt
import io
import json
import platform
import subprocess
import time
import zipfile
import zlib
from collections.abc import Callable, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numba
import numpy as np
import stable_baselines3
import torch
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback, CallbackList
from stable_baselines3.common.logger import configure
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.utils import LinearSchedule
from stable_baselines3.common.vec_env import VecEnv

import subsearch_env
from baselines.base import search_setup
from subsearch_env.atomic import write_text
from subsearch_env.config import ConfigError, from_mapping, to_mapping
from subsearch_env.envs import MultiSearchVecEnvSB3, SubSearchVecEnvSB3

from .actions import CommandActions, CommandPolicy, waypoint_commands
from .callbacks import (
    Checkpointer,
    EpisodeStats,
    HeldOutEval,
    ProgressBar,
    StopOnSignal,
    checkpoint_steps,
    latest_checkpoint,
    planned_steps,
    read_history,
    save_atomic,
)
from .cells import CellActions, CellGeometry, CellPolicy
from .config import EnvSection, TrainConfig, check_resumable, load_train_config
from .model_files import model_layout, read_meta, verified_checkpoint
from .pretrain import dagger, decisions_per_round

__all__ = [
    "CONFIG_ATTRIBUTE",
    "TrainingInterrupted",
    "WaypointActions",
    "WaypointPolicy",
    "load_model",
    "make_vec_env",
    "new_model",
    "set_threads",
    "train",
    "waypoint_commands",
    "wrap_actions",
]

# the attribute of a saved model that carries its TrainConfig (SB3 saves it with the model)
CONFIG_ATTRIBUTE = "subsearch_train_config"
# only these may change when a run is resumed: how long it runs and how it is kept
RESUMABLE_CHANGES = ("ppo.total_timesteps", "train.")
_ACTIVATIONS = {"tanh": torch.nn.Tanh, "relu": torch.nn.ReLU}
# the policy class (agents.model_files.KNOWN_POLICIES) each ppo.actions trains
_POLICY_OF_ACTIONS = {
    "cell": "CellPolicy",
    "waypoint": "WaypointPolicy",
    "native": "ActorCriticPolicy",
}


class TrainingInterrupted(KeyboardInterrupt):
    """Training stopped on SIGINT/SIGTERM after saving ``checkpoint``; resume from it."""

    def __init__(self, checkpoint: Path) -> None:
        super().__init__(f"interrupted: checkpoint saved to {checkpoint}")
        self.checkpoint = checkpoint


class WaypointActions(CommandActions):
    """A SubSearch-v0 SB3 VecEnv whose actions are waypoints (module docstring)."""

    def __init__(self, venv: VecEnv) -> None:
        super().__init__(venv)
        setup = search_setup(venv, agent=0)  # the frame is the grid's, every device's alike
        self._centre_xy, self._half_extent_m = setup.grid_centre_xy, setup.half_extent_m

    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        return waypoint_commands(obs, actions)

    def action_toward(self, obs: np.ndarray, aim_xy: np.ndarray) -> np.ndarray:
        return ((aim_xy - self._centre_xy) / self._half_extent_m).astype(np.float32)


class WaypointPolicy(CommandPolicy):
    """An MLP actor-critic over waypoints whose ``predict`` returns the env's velocity commands."""

    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        return waypoint_commands(obs, actions)


def make_vec_env(
    env: EnvSection, n_envs: int, seed: int, actions: str = "native", teacher: str = "greedy"
) -> VecEnv:
    """The native SB3 VecEnv of ``n_envs`` episodes of ``env`` (episode i seeded ``seed + i``):
    SubSearch-v0's, or with ``env.devices`` the multi-device env's, taking the actions of
    ``actions`` (``ppo.actions``: the env's own, waypoints, or cells of one device's
    observation); with ``env.generator`` a pool of the generator's scenes (cell actions; its
    train instances from seed ``seed`` on, ``teacher`` the DAgger teacher of each)."""
    if env.generator is not None:
        from subsearch_env.envs.generator_config import load_generator

        from .scene_pool import PoolVecEnv, ScenePool

        name = "generator" if env.generator == "shipped" else env.generator
        pool = ScenePool(
            load_generator(name), env.config, env.pool_size, seed, env.pool_refresh,
            teacher=teacher, fleet=env.fleet,
        )  # fmt: skip
        return PoolVecEnv(pool, n_envs, seed)
    if env.devices is None:
        venv: VecEnv = SubSearchVecEnvSB3(n_envs, env.scenario, seed, **env.kwargs())
    else:
        # n_envs episodes x A devices: SB3 sees n_envs x A envs (slot e A + a: device a of
        # episode e, each with the team reward), all driven by the one shared policy
        venv = MultiSearchVecEnvSB3(
            n_envs, env.scenario, env.devices, env.n_targets, env.convoy, seed, **env.kwargs()
        )
    return wrap_actions(venv, actions)


def wrap_actions(venv: VecEnv, actions: str) -> VecEnv:
    """``venv`` (a native SB3 VecEnv of the envs) with the actions of ``ppo.actions``."""
    if actions == "cell":
        return CellActions(venv, CellGeometry.of(search_setup(venv)))
    if actions == "waypoint":
        return WaypointActions(venv)
    return venv


def load_model(path: str | Path, device: str = "cpu") -> tuple[PPO, TrainConfig]:
    """A saved model and the TrainConfig it was trained with (its env section says how to build
    the env it expects). ``model.predict`` speaks the env's own action space."""
    model = PPO.load(path, device=device)
    stored = getattr(model, CONFIG_ATTRIBUTE, None)
    if stored is None:
        raise ConfigError(f"{path}: not a subsearch training model (no {CONFIG_ATTRIBUTE})")
    return model, from_mapping(TrainConfig, stored)


def new_model(config: TrainConfig, venv: VecEnv) -> PPO:
    """An untrained PPO of ``config.ppo`` on ``venv`` (from :func:`make_vec_env`)."""
    p = config.ppo
    learning_rate: Any = p.learning_rate
    if p.learning_rate_final is not None:
        learning_rate = LinearSchedule(p.learning_rate, p.learning_rate_final, end_fraction=1.0)
    policy: type[ActorCriticPolicy] | str = p.policy
    policy_kwargs: dict[str, Any] = {
        "net_arch": list(p.net_arch),
        "activation_fn": _ACTIVATIONS[p.activation],
        "log_std_init": p.log_std_init,
    }
    if p.actions == "waypoint":
        policy = WaypointPolicy
    elif p.actions == "cell":
        policy = CellPolicy
        policy_kwargs["cells"] = asdict(venv.geometry)
    return PPO(
        policy,
        venv,
        learning_rate=learning_rate,
        n_steps=p.n_steps,
        batch_size=p.batch_size,
        n_epochs=p.n_epochs,
        gamma=p.gamma,
        gae_lambda=p.gae_lambda,
        clip_range=p.clip_range,
        ent_coef=p.ent_coef,
        vf_coef=p.vf_coef,
        max_grad_norm=p.max_grad_norm,
        policy_kwargs=policy_kwargs,
        seed=p.seed,
        device=p.device,
        verbose=0,
    )


def set_threads(torch_threads: int, env_threads: int) -> None:
    """Thread counts of the network (torch) and of the env's compiled step (numba)."""
    if env_threads > numba.config.NUMBA_NUM_THREADS:
        raise ConfigError(
            f"train.env_threads = {env_threads}: more than numba's NUMBA_NUM_THREADS = "
            f"{numba.config.NUMBA_NUM_THREADS}"
        )
    torch.set_num_threads(torch_threads)
    numba.set_num_threads(env_threads)


def _git_commit() -> tuple[str, bool | None]:
    """The source tree's commit and whether it has uncommitted changes, or ('unknown', None)."""
    here = Path(__file__).resolve().parent
    try:
        commit = subprocess.run(
            ["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=10
        )
        status = subprocess.run(
            ["git", "status", "--porcelain", "--untracked-files=no"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=10,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown", None
    if commit.returncode != 0:
        return "unknown", None
    return commit.stdout.strip(), bool(status.stdout.strip()) if status.returncode == 0 else None


def _check_resumable(saved: TrainConfig, config: TrainConfig, out_dir: Path) -> None:
    """Refuse a resume whose config changes more than the run's length and its keeping."""
    allowed = "ppo.total_timesteps and the train section"
    check_resumable(saved, config, RESUMABLE_CHANGES, allowed, out_dir)


def _write_meta(out_dir: Path, segment: dict[str, Any], index: int | None = None) -> int:
    """Record a training segment in ``meta.json`` (created with the versions on the first):
    appended, or replacing segment ``index``; returns its index.

    A segment still ``running`` when a new one is appended was killed outright (``kill -9``,
    power loss): it is marked ``interrupted``, its steps kept ending where the new one starts."""
    path = out_dir / "meta.json"
    if path.is_file():
        meta = read_meta(path)
    else:
        commit, dirty = _git_commit()
        meta = {
            "package": "subsearch-env",
            "version": subsearch_env.__version__,
            "commit": commit,
            "uncommitted_changes": dirty,
            "python": platform.python_version(),
            "torch": torch.__version__,
            "stable_baselines3": stable_baselines3.__version__,
            "numpy": np.__version__,
            "segments": [],
        }
    if index is None:
        for killed in meta.setdefault("segments", []):
            if isinstance(killed, dict) and killed.get("status") == "running":
                killed["status"] = "interrupted"
                killed.setdefault("to_steps", segment["from_steps"])
        meta["segments"].append(segment)
        index = len(meta["segments"]) - 1
    else:
        meta["segments"][index] = segment
    write_text(path, json.dumps(meta, indent=1) + "\n")
    return index


def _check_checkpoint(path: Path, blob: bytes, config: TrainConfig) -> None:
    """Refuse a checkpoint whose architecture or step count does not fit the run's config
    (read from its JSON, unpickling nothing), or whose members do not match their CRC-32."""
    layout, p = model_layout(blob, str(path)), config.ppo
    try:
        damaged = zipfile.ZipFile(io.BytesIO(blob)).testzip()
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError) as exc:
        raise ConfigError(f"{path}: not a readable zip ({exc})") from None
    if damaged is not None:
        raise ConfigError(f"{path}: its {damaged} is damaged (CRC-32 mismatch); cannot resume")
    kwargs = layout.policy_kwargs
    activation = _ACTIVATIONS[p.activation].__name__
    for what, found, field, wanted in (
        ("policy", layout.policy_class, "actions", _POLICY_OF_ACTIONS[p.actions]),
        ("net_arch", kwargs.get("net_arch"), "net_arch", list(p.net_arch)),
        ("activation", kwargs.get("activation_fn"), "activation", activation),
        ("log_std_init", kwargs.get("log_std_init"), "log_std_init", p.log_std_init),
    ):
        if found != wanted:
            raise ConfigError(
                f"{path}: its {what} is {found!r}, but the run's ppo.{field} = "
                f"{getattr(p, field)!r} builds {wanted!r}: not a checkpoint of this config"
            )
    if layout.num_timesteps > p.total_timesteps:
        raise ConfigError(
            f"{path}: holds {layout.num_timesteps:,} steps, more than ppo.total_timesteps = "
            f"{p.total_timesteps:,}; resume with a total of at least {layout.num_timesteps}"
        )


def _load_checkpoint(path: Path, blob: bytes, venv: VecEnv, device: str) -> PPO:
    """PPO.load of a verified checkpoint's bytes (those hashed: no second read of the file)."""
    try:
        return PPO.load(io.BytesIO(blob), env=venv, device=device)
    # SB3 reports a zip it cannot load, or spaces that differ from the env's, by any of these
    except (AssertionError, KeyError, TypeError, ValueError, RuntimeError) as exc:
        first = (str(exc).strip().splitlines() or [type(exc).__name__])[0]
        raise ConfigError(f"{path}: cannot resume from it ({first})") from None


def _open_run(config: TrainConfig, out_dir: Path, resume: bool) -> tuple[Path, bytes] | None:
    """Check ``out_dir`` for a fresh run or a resume and write the config into it; returns the
    checkpoint to resume from and its verified bytes (None for a fresh run)."""
    checkpoint = latest_checkpoint(out_dir / "checkpoints")
    if resume:
        if checkpoint is None:
            raise ConfigError(no_run_to_resume(out_dir))
        _check_resumable(load_train_config(out_dir / "config.yaml"), config, out_dir)
        blob = verified_checkpoint(checkpoint, out_dir / "meta.json")
        _check_checkpoint(checkpoint, blob, config)
        read_history(out_dir / "eval_history.json")  # a corrupt one: refused before any work
    elif checkpoint is not None or (out_dir / "model.zip").exists():
        raise ConfigError(
            f"{out_dir}: already holds a training run; resume it or choose another directory"
        )
    out_dir.mkdir(parents=True, exist_ok=True)
    write_text(out_dir / "config.yaml", yaml.safe_dump(to_mapping(config), sort_keys=False))
    return (checkpoint, blob) if resume else None


def no_run_to_resume(out_dir: Path) -> str:
    """The one line for a resume where no run is."""
    return (
        f"{out_dir}: no training run to resume (no checkpoint to resume from in "
        f"{out_dir / 'checkpoints'}); start it without --resume"
    )


def train(
    config: TrainConfig,
    out_dir: str | Path,
    resume: bool = False,
    *,
    progress: bool = True,
    callbacks: Sequence[BaseCallback] = (),
    announce: Callable[[str], None] | None = None,
) -> Path:
    """Train (or, with ``resume``, continue from the last checkpoint); return the model's path.

    A fresh run refuses a directory that already holds one. ``resume`` restores weights,
    optimizer state and step count from the newest checkpoint and trains up to
    ``config.ppo.total_timesteps``; only that and the ``train`` section may differ from the
    run's saved config. On SIGINT/SIGTERM (or KeyboardInterrupt) it saves a checkpoint and
    raises :class:`TrainingInterrupted`. ``callbacks`` run after the run's own. ``announce``
    is told each phase as it starts, in a line (the CLI prints them).
    """
    say = announce or (lambda _: None)
    out_dir = Path(out_dir)
    checkpoint = _open_run(config, out_dir, resume)  # verified: the run's own, fitting config
    set_threads(config.train.torch_threads, config.train.env_threads)

    p, run = config.ppo, config.train
    say(f"building {p.n_envs} training envs (their drift clouds: cached after the first run)")
    venv = make_vec_env(config.env, p.n_envs, p.seed + start_offset(out_dir), p.actions,
                        p.teacher)  # fmt: skip
    if (venv.num_envs * p.n_steps) % p.batch_size:  # a fleet pool's slots: its devices
        raise ConfigError(
            f"ppo.batch_size = {p.batch_size}: must divide the rollout's {venv.num_envs} slots "
            f"x n_steps = {venv.num_envs * p.n_steps}"
        )
    started = time.perf_counter()
    started_at = dt.datetime.now(dt.timezone.utc).isoformat(timespec="seconds")
    pretrained: dict[str, Any] = {}
    if checkpoint is not None:
        say(f"resuming from {checkpoint[0]}")
        model = _load_checkpoint(*checkpoint, venv, p.device)
    else:
        model = new_model(config, venv)
        if p.pretrain_steps:
            decisions = decisions_per_round(venv.num_envs, p.pretrain_steps)
            say(
                f"cloning the teacher ({p.teacher}) into the policy by DAgger: "
                f"{p.pretrain_rounds} rounds of {decisions:,} decisions, {p.pretrain_epochs} "
                "epochs each (ppo.pretrain_steps; 0 skips it)"
            )
            pretrained = dagger(model, venv, p.pretrain_steps, p.pretrain_rounds,
                                p.pretrain_epochs, progress)  # fmt: skip
    setattr(model, CONFIG_ATTRIBUTE, to_mapping(config))
    start_steps = model.num_timesteps
    # a resumed segment draws new episodes: its envs' seeds start past the steps already run
    model.set_random_seed(p.seed + start_steps)
    model.set_logger(configure(str(out_dir / "tensorboard"), ["tensorboard"]))

    bar = ProgressBar() if progress else None
    checkpointer = Checkpointer(
        out_dir / "checkpoints",
        run.checkpoint_every_steps,
        run.keep_checkpoints,
        out_dir / "meta.json",
    )
    evaluation = _evaluation(config, out_dir, bar)
    if pretrained:  # the cloned policy is the one to beat: best_model.zip until it is
        say("evaluating the clone (the model to beat)")
        evaluation.init_callback(model)
        evaluation.evaluate()
    stop = StopOnSignal()
    refresh = PoolRefresh() if config.env.generator is not None else None
    own = [
        c
        for c in (bar, EpisodeStats(), checkpointer, evaluation, refresh, stop)
        if c is not None
    ]
    segment: dict[str, Any] = {"started": started_at, "from_steps": start_steps}
    if pretrained:
        segment["pretrained"] = pretrained  # its wall time is in the segment's
    # written now so that a run killed outright still names its code and versions
    index = _write_meta(out_dir, {**segment, "status": "running"})
    rollout = p.n_steps * venv.num_envs
    end = planned_steps(start_steps, p.total_timesteps, rollout)
    say(
        f"PPO: {end - start_steps:,} steps ({(end - start_steps) // rollout} rollouts of "
        f"{rollout:,}), from step {start_steps:,} to {end:,}"
    )
    try:
        with stop:
            model.learn(
                max(p.total_timesteps - start_steps, 0),
                callback=CallbackList([*own, *callbacks]),
                reset_num_timesteps=False,
                progress_bar=False,
            )
        interrupted = stop.requested is not None
    except KeyboardInterrupt:
        interrupted = True
    finally:
        if bar is not None:
            bar.close()
    if not interrupted and evaluation.last_steps != model.num_timesteps:
        say("evaluating the final model")
        evaluation.evaluate()  # the final model is always evaluated
        model.logger.dump(model.num_timesteps)
    saved = checkpointer.save()
    if not interrupted:
        save_atomic(model, out_dir / "model.zip")
    _write_meta(
        out_dir,
        {
            **segment,
            "to_steps": checkpointer.trained_steps,
            "wall_s": round(time.perf_counter() - started, 1),
            "status": "interrupted" if interrupted else "completed",
        },
        index,
    )
    venv.close()
    if interrupted:
        raise TrainingInterrupted(saved)
    return out_dir / "model.zip"


class PoolRefresh(BaseCallback):
    """After each rollout, a generator run's pool replaces its oldest scenes."""

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        self.training_env.refresh()


def start_offset(out_dir: Path) -> int:
    """The steps a resumed run has trained (its newest checkpoint's), 0 for a fresh run: a
    generator run's pool starts from its instances past those (new scenes, new episodes)."""
    found = checkpoint_steps(out_dir / "checkpoints")
    return found[-1][0] if found else 0


def _evaluation(config: TrainConfig, out_dir: Path, bar: ProgressBar | None) -> BaseCallback:
    """The run's evaluation: a generator run's on the validation suite, else held-out seeds."""
    run = config.train
    if config.env.generator is not None:
        from .suite_eval import SuiteEval, SuiteScenes

        scenes = SuiteScenes(
            run.val_suite, run.val_episodes, config.env.config.cloud_particles, traits=True
        )
        return SuiteEval(scenes, run.eval_every_steps, out_dir / "val_history.json",
                         out_dir / "best_model.zip", bar)  # fmt: skip
    return HeldOutEval(
        make_vec_env(config.env, run.eval_episodes, run.eval_seed),
        run.eval_seed,
        run.eval_every_steps,
        out_dir / "eval_history.json",
        out_dir / "best_model.zip",
        bar,
    )
