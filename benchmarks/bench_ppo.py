"""The env's share of an SB3 PPO training iteration (rollout + update) on SubSearch-v0.

python benchmarks/bench_ppo.py [--config configs/ppo_ionian.yaml] [--iterations 6]
                               [--torch-threads N] [--env-threads N] [--model ZIP]

Trains the config's PPO (no evaluation or checkpoints; from ``--model``'s weights if given, so
that the devices search as a trained policy does rather than wander) and times, per
iteration: the whole iteration (from one rollout's start to the next), the rollout, the
native env's ``step_async`` + ``step_wait`` (the env's share), and within it the compiled
engine step alone; the action conversion (cells or waypoints) is counted apart. The first
iteration (kernel loading, torch warm-up) is dropped; figures are medians over the rest.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numba
import numpy as np
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from agents.config import DEFAULT_CONFIG, load_train_config
from agents.train import new_model, set_threads, wrap_actions
from subsearch_env.envs import SubSearchVecEnvSB3


class Stopwatch:
    """Seconds summed over the calls of a wrapped function."""

    def __init__(self) -> None:
        self.seconds = 0.0

    def wrap(self, function: Callable[..., Any]) -> Callable[..., Any]:
        def timed(*args: Any, **kwargs: Any) -> Any:
            start = time.perf_counter()
            try:
                return function(*args, **kwargs)
            finally:
                self.seconds += time.perf_counter() - start

        return timed


class TimedVecEnv(VecEnvWrapper):
    """Adds up the seconds spent in the wrapped VecEnv's ``step_async`` and ``step_wait``."""

    def __init__(self, venv: VecEnv) -> None:
        super().__init__(venv)
        self.watch = Stopwatch()
        self.step_async = self.watch.wrap(self.venv.step_async)
        self.step_wait = self.watch.wrap(self.venv.step_wait)

    def reset(self) -> np.ndarray:
        return self.venv.reset()

    def step_wait(self):  # noqa: ANN201 - replaced per instance by the timed call
        return self.venv.step_wait()


class IterationClock(BaseCallback):
    """Per iteration: wall seconds of the iteration and its rollout, and of each stopwatch."""

    def __init__(self, watches: dict[str, Stopwatch]) -> None:
        super().__init__()
        self.watches = watches
        self.rows: list[dict[str, float]] = []
        self._start = 0.0
        self._at_start: dict[str, float] = {}

    def _on_rollout_start(self) -> None:
        now = time.perf_counter()
        if self.rows:
            self.rows[-1]["iteration_s"] = now - self._start
        self._start = now
        self._at_start = {k: w.seconds for k, w in self.watches.items()}

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        row = {"rollout_s": time.perf_counter() - self._start}
        row.update({k: w.seconds - self._at_start[k] for k, w in self.watches.items()})
        self.rows.append(row)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--config", type=Path, default=DEFAULT_CONFIG)
    parser.add_argument("--iterations", type=int, default=6)
    parser.add_argument("--torch-threads", type=int, help="default: the config's")
    parser.add_argument("--env-threads", type=int, help="numba threads; default: the config's")
    parser.add_argument("--model", type=Path, help="start from this trained model's weights")
    args = parser.parse_args()
    config = load_train_config(args.config)
    p = config.ppo
    set_threads(
        args.torch_threads or config.train.torch_threads,
        args.env_threads or config.train.env_threads,
    )

    adapter = SubSearchVecEnvSB3(p.n_envs, config.env.scenario, p.seed, **config.env.kwargs())
    kernel = Stopwatch()
    # the adapter reaches the compiled step through its engine's advance: time it there
    adapter.engine.advance = kernel.wrap(adapter.engine.advance)
    native = TimedVecEnv(adapter)
    outer = TimedVecEnv(wrap_actions(native, p.actions))
    model = new_model(config, outer) if args.model is None else PPO.load(args.model, env=outer)
    clock = IterationClock({"env_s": native.watch, "outer_s": outer.watch, "kernel_s": kernel})
    # one extra iteration, dropped: the first loads the kernels and warms torch up
    model.learn((args.iterations + 1) * p.n_envs * p.n_steps + 1, callback=clock)
    rows = [r for r in clock.rows[1:] if "iteration_s" in r]

    def median(key: str) -> float:
        return statistics.median(r[key] for r in rows)

    iteration, rollout, env = median("iteration_s"), median("rollout_s"), median("env_s")
    kernel_s, outer_s = median("kernel_s"), median("outer_s")
    steps = p.n_envs * p.n_steps
    result = {
        "config": str(args.config),
        "model": None if args.model is None else str(args.model),
        "torch_threads": torch.get_num_threads(),
        "env_threads": numba.get_num_threads(),
        "n_envs": p.n_envs,
        "steps_per_iteration": steps,
        "iterations_timed": len(rows),
        "iteration_s": iteration,
        "rollout_s": rollout,
        "update_s": iteration - rollout,
        "env_s": env,
        "env_share": env / iteration,
        "kernel_s": kernel_s,
        "kernel_share": kernel_s / iteration,
        "adapter_python_s": env - kernel_s,
        "action_wrapper_s": outer_s - env,
        "policy_and_buffer_s": rollout - outer_s,
        "training_steps_per_s": steps / iteration,
        "env_us_per_step": 1e6 * env / steps,
        "kernel_us_per_step": 1e6 * kernel_s / steps,
    }
    print(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
