"""Stable-Baselines3 callbacks of a training run: progress, episode figures, held-out evaluation,
checkpoints, and a clean stop on SIGINT/SIGTERM.

Every figure is read from SubSearch-v0's ``info``: ``elapsed_s`` (the mission clock: seconds
since the search began at the host ship, the device's deployment included), ``found``,
``probability_of_success`` and the reward's parts. Times are logged in hours, as the reward
counts them.

On the multi-device env (``MultiSearchVecEnvSB3``: A SB3 envs per episode, one per device) the
figures are the team's, one per episode, not per device: ``found`` = every target found, so the
success rate is all found and the time to find is the time to find them all; the return is the
team's (each device's slot receives the same team reward).
"""

from __future__ import annotations

import json
import math
import signal
import time
from collections import deque
from dataclasses import asdict, dataclass
from pathlib import Path
from types import FrameType
from typing import Any

import numpy as np
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv
from tqdm import tqdm

from baselines import Policy
from subsearch_env.atomic import atomic_path, write_bytes
from subsearch_env.config import ConfigError

from .model_files import record_checkpoint, sha256_hex
from .runner import EpisodeOutcomes, agents_per_episode, episodes_per_batch, run_episodes

__all__ = [
    "checkpoint_steps",
    "Checkpointer",
    "EpisodeStats",
    "EvalResult",
    "HeldOutEval",
    "ProgressBar",
    "StopOnSignal",
    "agents_per_episode",
    "held_out",
    "latest_checkpoint",
    "planned_steps",
    "read_history",
    "rollout_steps",
    "save_atomic",
]

CHECKPOINT_PREFIX = "ppo_"
CHECKPOINT_SUFFIX = "_steps.zip"


@dataclass(frozen=True)
class EvalResult:
    """Figures of a batch of episodes (one per env), means over the episodes.

    ``mean_time_h`` is the restricted mean E[min(T, end)]: an episode that ends unfound (the
    device's endurance or life support) counts its end, a lower bound of its time-to-find, as
    in the return and in Stone's bound.
    """

    timesteps: int  # training steps when evaluated
    episodes: int
    mean_return: float  # the env's return without shaping: -hours - weighted cost
    mean_time_h: float
    mean_time_to_find_h: float  # over found episodes only (nan if none)
    success_rate: float
    mean_pos: float  # probability of success at the episode's end

    @classmethod
    def of(cls, outcomes: EpisodeOutcomes, timesteps: int = 0) -> EvalResult:
        """The means of the runner's outcomes (on a multi-device env: the team's figures)."""
        time_h = outcomes.time_s / 3600.0
        found = outcomes.found
        return cls(
            timesteps=timesteps,
            episodes=outcomes.episodes,
            # unshaped: the objective itself, comparable across shaping settings
            mean_return=float(outcomes.unshaped_return.mean()),
            mean_time_h=float(time_h.mean()),
            mean_time_to_find_h=float(time_h[found].mean()) if found.any() else math.nan,
            success_rate=float(found.mean()),
            mean_pos=float(outcomes.pos.mean()),
        )


def held_out(policy: Policy, venv: VecEnv, seed: int, timesteps: int = 0) -> EvalResult:
    """One deterministic episode per episode of ``venv`` (seeded ``seed + e``), by the runner.

    On a multi-device env one episode per A envs (its devices' slots, which end together and
    share the team's figures): the means are over episodes, of the team's figures.
    """
    seeds = range(seed, seed + episodes_per_batch(venv))
    return EvalResult.of(run_episodes(venv, policy, seeds), timesteps)


def rollout_steps(model: Any) -> int:
    """The env steps of one rollout: ``n_steps`` of every env (what PPO collects at a time)."""
    return int(model.n_steps) * model.get_env().num_envs


def planned_steps(start: int, total: int, rollout: int) -> int:
    """The step count ``learn`` ends at: whole rollouts from ``start`` until ``total`` is
    reached (so past it, unless the steps left are a multiple of a rollout)."""
    return start + -(-max(total - start, 0) // rollout) * rollout


class ProgressBar(BaseCallback):
    """A tqdm bar over the run's env steps, resumed runs starting where they stopped."""

    def __init__(self) -> None:
        super().__init__()
        self._bar: tqdm | None = None

    def _on_training_start(self) -> None:
        start = self.model.num_timesteps
        self._bar = tqdm(
            total=planned_steps(start, self.model._total_timesteps, rollout_steps(self.model)),
            initial=start,
            desc="PPO",
            unit="step",
            unit_scale=True,
            dynamic_ncols=True,
        )

    def _on_step(self) -> bool:
        assert self._bar is not None
        self._bar.update(self.training_env.num_envs)
        return True

    def set_postfix(self, text: str) -> None:
        """Show the latest evaluation beside the bar."""
        if self._bar is not None:
            self._bar.set_postfix_str(text)

    def _on_training_end(self) -> None:
        self.close()

    def close(self) -> None:
        """Close the bar (also after an exception, which skips ``_on_training_end``)."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None


class EpisodeStats(BaseCallback):
    """Logs the training episodes' figures to TensorBoard (``rollout/``) after each rollout.

    Means over the last ``window`` finished episodes: return with and without shaping, length
    in decisions, time (to find, or to the episode's end), success rate, final POS.
    """

    def __init__(self, window: int = 256) -> None:
        super().__init__()
        self._episodes: deque[tuple[float, float, int, float, bool, float]] = deque(maxlen=window)
        self._ret = np.zeros(0)
        self._unshaped = np.zeros(0)
        self._len = np.zeros(0, dtype=np.int64)
        self._agents = 1

    def _on_training_start(self) -> None:
        self._agents = agents_per_episode(self.training_env)
        n = self.training_env.num_envs // self._agents  # episodes
        self._ret, self._unshaped = np.zeros(n), np.zeros(n)
        self._len = np.zeros(n, dtype=np.int64)

    def _on_step(self) -> bool:
        a = self._agents  # one figure per episode: its first slot's (the team's)
        rewards, dones = self.locals["rewards"][::a], self.locals["dones"][::a]
        infos = self.locals["infos"][::a]
        self._ret += rewards
        self._unshaped += [i["reward_time"] + i["reward_cost"] for i in infos]
        self._len += 1
        for i in np.flatnonzero(dones):
            info = infos[i]
            self._episodes.append(
                (
                    float(self._ret[i]),
                    float(self._unshaped[i]),
                    int(self._len[i]),
                    info["elapsed_s"] / 3600.0,
                    bool(info["found"]),
                    info["probability_of_success"],
                )
            )
            self._ret[i] = self._unshaped[i] = 0.0
            self._len[i] = 0
        return True

    def _on_rollout_end(self) -> None:
        if not self._episodes:
            return
        ret, unshaped, length, time_h, found, pos = (np.array(c) for c in zip(*self._episodes))
        self.logger.record("rollout/ep_return", ret.mean())
        self.logger.record("rollout/ep_return_unshaped", unshaped.mean())
        self.logger.record("rollout/ep_len", length.mean())
        self.logger.record("rollout/time_h", time_h.mean())
        if found.any():
            self.logger.record("rollout/time_to_find_h", time_h[found].mean())
        self.logger.record("rollout/success_rate", found.mean())
        self.logger.record("rollout/probability_of_success", pos.mean())


class HeldOutEval(BaseCallback):
    """Every ``every_steps``, deterministic episodes on held-out seeds; keeps the best model.

    The same episodes each time (``eval_venv`` reseeded with ``seed``), so evaluations differ
    by the policy only. Best = highest mean unshaped return (minus time-to-find minus weighted
    cost: the objective). The history goes to ``history_path`` (JSON list, rewritten whole
    after each evaluation) and survives resumes.
    """

    def __init__(
        self,
        eval_venv: VecEnv,
        seed: int,
        every_steps: int,
        history_path: Path,
        best_path: Path,
        progress: ProgressBar | None = None,
    ) -> None:
        super().__init__()
        self.eval_venv, self.seed, self.every_steps = eval_venv, seed, every_steps
        self.history_path, self.best_path = history_path, best_path
        self._progress = progress
        self.history = read_history(history_path)

    @property
    def last_steps(self) -> int | None:
        """The training steps of the latest evaluation (None before the first)."""
        return self.history[-1]["timesteps"] if self.history else None

    @property
    def best_return(self) -> float:
        """The best mean unshaped return so far (-inf before the first evaluation)."""
        return max((h["mean_return"] for h in self.history), default=-math.inf)

    def _on_step(self) -> bool:
        if self.num_timesteps - (self.last_steps or 0) >= self.every_steps:
            self.evaluate()
        return True

    def evaluate(self) -> EvalResult:
        """Evaluate now, log to ``eval/``, save the history and (if better) the best model."""
        started = time.perf_counter()
        result = held_out(self.model, self.eval_venv, self.seed, self.num_timesteps)
        improved = result.mean_return > self.best_return
        record = {
            k: v if not isinstance(v, float) or math.isfinite(v) else None  # JSON has no nan
            for k, v in asdict(result).items()
        }
        self.history.append({**record, "wall_s": time.perf_counter() - started})
        write_bytes(self.history_path, json.dumps(self.history, indent=1).encode())
        if improved:
            save_atomic(self.model, self.best_path)
        for key, value in record.items():
            if key not in ("timesteps", "episodes") and value is not None:
                self.logger.record(f"eval/{key}", value)
        if self._progress is not None:
            self._progress.set_postfix(
                f"eval: {result.mean_time_h:.2f} h, found {result.success_rate:.0%}"
            )
        return result


def read_history(path: Path) -> list[dict[str, Any]]:
    """The held-out evaluations in ``path`` ([] if there is none yet); ConfigError naming the
    file if it is not the list :class:`HeldOutEval` writes."""
    if not path.is_file():
        return []
    try:
        history = json.loads(path.read_bytes().decode())
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise ConfigError(f"{path}: corrupt evaluation history, not valid JSON ({exc})") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    if not isinstance(history, list):
        raise ConfigError(f"{path}: corrupt evaluation history, not a list of evaluations")
    for k, entry in enumerate(history):
        steps = entry.get("timesteps") if isinstance(entry, dict) else None
        score = entry.get("mean_return") if isinstance(entry, dict) else None
        if (
            isinstance(steps, bool)
            or not isinstance(steps, int)
            or steps < 0
            or isinstance(score, bool)
            or not isinstance(score, (int, float))
            or not math.isfinite(score)
        ):
            raise ConfigError(
                f"{path}: corrupt evaluation history: entry {k} needs timesteps (an integer "
                ">= 0) and mean_return (a finite number)"
            )
    return history


class Checkpointer(BaseCallback):
    """Saves the model (weights, optimizer, step count) every ``every_steps`` env steps.

    Saves happen between an update and the next rollout, so a checkpoint's step count is
    exactly the steps its weights were trained on (``trained_steps``: a rollout cut short by a
    stop was never trained on and is not counted). The newest ``keep`` checkpoints are kept,
    each one's sha256 recorded in the run's ``meta_path`` (resume loads no other zip: they are
    pickles, see :mod:`.model_files`).
    """

    def __init__(self, directory: Path, every_steps: int, keep: int, meta_path: Path) -> None:
        super().__init__()
        self.directory, self.every_steps, self.keep = directory, every_steps, keep
        self.meta_path = meta_path
        self.trained_steps = 0
        self._last = 0
        self._collected = False

    def _on_training_start(self) -> None:
        self.trained_steps = self._last = self.num_timesteps

    def _on_rollout_start(self) -> None:
        # every step counted so far has been trained on: a consistent state to save
        self.trained_steps = self.num_timesteps
        self._collected = False
        if self.num_timesteps - self._last >= self.every_steps:
            self.save()

    def _on_rollout_end(self) -> None:
        self._collected = True  # SB3 trains on it next, before learn() can return

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        if self._collected:
            self.trained_steps = self.num_timesteps

    def save(self) -> Path:
        """Checkpoint at the last update (``trained_steps``) and prune older ones."""
        counted = self.model.num_timesteps
        # steps of an unfinished rollout are dropped with it: resume must not count them
        self.model.num_timesteps = self.trained_steps
        try:
            path = self.directory / f"{CHECKPOINT_PREFIX}{self.trained_steps}{CHECKPOINT_SUFFIX}"
            digest = save_atomic(self.model, path)
        finally:
            self.model.num_timesteps = counted
        self._last = self.trained_steps
        found = checkpoint_steps(self.directory)
        for old in found[: -self.keep]:
            old[1].unlink()
        kept = [p.name for _, p in found[-self.keep :]]
        record_checkpoint(self.meta_path, path.name, digest, kept)
        return path


class StopOnSignal(BaseCallback):
    """Turns the first SIGINT/SIGTERM into a clean stop at the next env step.

    While installed, the first signal only sets ``requested`` (training stops at the next
    step, and the caller saves a checkpoint); a second SIGINT raises KeyboardInterrupt at once
    (the caller still saves one, of the weights as they are).
    Use as a context manager around ``learn``; handlers are restored on exit. Outside the main
    thread signals cannot be caught, and it does nothing.
    """

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        super().__init__()
        self.requested: int | None = None
        self._previous: dict[int, Any] = {}

    def __enter__(self) -> StopOnSignal:
        try:
            for sig in self.SIGNALS:
                self._previous[sig] = signal.signal(sig, self._handle)
        except ValueError:  # not the main thread
            self._restore()
        return self

    def __exit__(self, *exc: object) -> None:
        self._restore()

    def _restore(self) -> None:
        for sig, handler in self._previous.items():
            signal.signal(sig, handler)
        self._previous.clear()

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.requested is not None and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.requested = signum
        print(
            f"\n{signal.Signals(signum).name}: stopping at the next step to save a checkpoint "
            "(Ctrl-C again: stop at once)",
            flush=True,
        )

    def _on_step(self) -> bool:
        return self.requested is None


def latest_checkpoint(directory: Path) -> Path | None:
    """The checkpoint with the most steps in ``directory``, or None."""
    found = checkpoint_steps(directory)
    return found[-1][1] if found else None


def checkpoint_steps(directory: Path) -> list[tuple[int, Path]]:
    """Checkpoints in ``directory`` by step count, oldest first."""
    if not directory.is_dir():
        return []
    found = []
    for path in directory.glob(f"{CHECKPOINT_PREFIX}*{CHECKPOINT_SUFFIX}"):
        steps = path.name[len(CHECKPOINT_PREFIX) : -len(CHECKPOINT_SUFFIX)]
        if steps.isdigit():
            found.append((int(steps), path))
    return sorted(found)


def save_atomic(model: BaseAlgorithm, path: Path) -> str:
    """``model.save`` to a temporary file, then rename: an interrupted save leaves no torn zip.
    Returns the sha256 of the bytes written."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_path(path) as tmp:
        model.save(tmp)
        digest = sha256_hex(tmp.read_bytes())
    return digest
