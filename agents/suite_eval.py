"""A policy's score on a frozen suite during training: the checkpoint is chosen on ``val``.

:class:`SuiteScenes` builds, once, each entry of a suite as a SubSearch vector env of its device
(with the traits of SubSearch-v1 where the policy reads them), or a fleet entry as the
multi-device env (teammates in fixed slots), its bound and its horizon, as ``subsearch
benchmark`` does (:mod:`.benchmark`); :func:`suite_score` runs
a policy on every entry's episodes (the suite's own seeds, the same each time) and returns the
benchmark's headline figures: the geometric mean over entries of the restricted mean time over
Stone's bound, the mean restricted time and the share found. :class:`SuiteEval` does so every
``every_steps`` of training, logs ``val/*`` to TensorBoard, keeps the history in a JSON list and
the best model (lowest geometric-mean ratio) as ``best_model.zip``.

Only ``val`` is for choosing: the ``test`` suite reports, and is never read during training.
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

from baselines.base import search_setup
from subsearch_env.atomic import write_bytes
from subsearch_env.config import ConfigError
from subsearch_env.envs.suites import load_suite

from .callbacks import save_atomic
from .cells import CellGeometry
from .entries import entry_bound_s, entry_env, found_every_target, restricted_h

__all__ = ["SuiteEval", "SuiteScenes", "read_val_history", "suite_score"]


@dataclass(frozen=True, eq=False)
class _Entry:
    id: str
    env: Any  # the single-device vector env, or the fleet env
    geometry: CellGeometry
    horizon_s: float
    bound_h: float


class SuiteScenes:
    """A suite's entries, each its env of ``episodes`` episodes (:func:`.entries.entry_env`)
    with its horizon and bound."""

    def __init__(
        self, suite: str, episodes: int, cloud_particles: int = 20000, traits: bool = True
    ) -> None:
        loaded = load_suite(suite)
        self.name, self.seeds = loaded.name, tuple(loaded.episode_seed + k for k in range(episodes))
        self.fleet = loaded.fleet
        self.entries: list[_Entry] = []
        for entry in loaded.entries:
            env = entry_env(entry.instance, episodes, cloud_particles, traits)
            horizon_s, bound_s = entry_bound_s(env, self.fleet)
            geometry = CellGeometry.of(search_setup(env.engine, agent=0))
            self.entries.append(_Entry(entry.id, env, geometry, horizon_s, bound_s / 3600.0))


def suite_score(policy: Any, scenes: SuiteScenes) -> dict[str, float]:
    """``policy`` (a cell policy, rebound to each entry's cells) on every entry's episodes."""
    from .runner import run_episodes

    ratios, restricted, found = [], [], []
    for entry in scenes.entries:
        policy.bind(entry.geometry)
        outcome = run_episodes(entry.env, policy, scenes.seeds)
        hours = restricted_h(outcome, entry.horizon_s, scenes.fleet)
        ratios.append(float(hours.mean()) / entry.bound_h)
        restricted.append(hours)
        found.append(found_every_target(outcome, scenes.fleet))
    return {
        "geomean_ratio_to_bound": float(np.exp(np.mean(np.log(ratios)))),
        "mean_restricted_h": float(np.mean(restricted)),
        "found_fraction": float(np.mean(found)),
    }


def read_val_history(path: Path) -> list[dict[str, Any]]:
    """The validation history in ``path`` ([] if none); ConfigError naming the file if it is
    not the list :class:`SuiteEval` writes."""
    if not path.is_file():
        return []
    try:
        history = json.loads(path.read_bytes().decode())
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise ConfigError(f"{path}: corrupt validation history, not valid JSON ({exc})") from None
    except OSError as exc:
        raise ConfigError(f"{path}: cannot read ({exc.strerror})") from None
    ok = isinstance(history, list) and all(
        isinstance(h, dict)
        and type(h.get("timesteps")) is int
        and type(h.get("geomean_ratio_to_bound")) in (int, float)
        and math.isfinite(h["geomean_ratio_to_bound"])
        for h in history
    )
    if not ok:
        raise ConfigError(
            f"{path}: corrupt validation history: each entry needs timesteps (an integer) and "
            "geomean_ratio_to_bound (a finite number)"
        )
    return history


class SuiteEval(BaseCallback):
    """Every ``every_steps``, the policy on the suite; keeps the best (module docstring)."""

    def __init__(
        self, scenes: SuiteScenes, every_steps: int, history_path: Path, best_path: Path,
        progress: Any = None,
    ) -> None:  # fmt: skip
        super().__init__()
        self.scenes, self.every_steps = scenes, every_steps
        self.history_path, self.best_path = history_path, best_path
        self._progress = progress
        self.history = read_val_history(history_path)

    @property
    def last_steps(self) -> int | None:
        return self.history[-1]["timesteps"] if self.history else None

    @property
    def best_ratio(self) -> float:
        return min((h["geomean_ratio_to_bound"] for h in self.history), default=math.inf)

    def _on_step(self) -> bool:
        if self.num_timesteps - (self.last_steps or 0) >= self.every_steps:
            self.evaluate()
        return True

    def evaluate(self) -> dict[str, float]:
        started = time.perf_counter()
        policy = self.model.policy
        kept = policy.geometry
        try:
            score = suite_score(policy, self.scenes)
        finally:
            policy.bind(kept)
        improved = score["geomean_ratio_to_bound"] < self.best_ratio
        self.history.append({
            "timesteps": int(self.num_timesteps), **score,
            "wall_s": round(time.perf_counter() - started, 1),
        })  # fmt: skip
        write_bytes(self.history_path, json.dumps(self.history, indent=1).encode())
        if improved:
            save_atomic(self.model, self.best_path)
        for key, value in score.items():
            self.logger.record(f"{self.scenes.name}/{key}", value)
        if self._progress is not None:
            self._progress.set_postfix(
                f"{self.scenes.name}: {score['geomean_ratio_to_bound']:.3f} x bound"
            )
        return score
