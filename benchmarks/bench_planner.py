"""Milliseconds per decision of the greedy and planning baselines, measured in the same run.

    .venv/bin/python benchmarks/bench_planner.py [--scenario ionian caribbean]
        [--device rov auv sonar] [--envs 20] [--steps 240] [--policy greedy planner]

Each policy drives a vector env of ``--envs`` episodes (20: the leaderboard's episodes per
scenario) for ``--steps`` steps from the same seeds; only ``predict`` is timed, and its time is
divided by the decisions it made (envs x steps: an ended episode restarts and keeps deciding,
as it does in the evaluation's batches). One numba thread, and one torch thread where torch is
loaded: the figure is for one core. The first step of each policy (compiling, or loading
numba's cache) is left out.
"""

from __future__ import annotations

import argparse
import sys
import time

import numba
import numpy as np

from baselines import make_policy
from subsearch_env.envs import SubSearchVectorEnv


def ms_per_decision(env: SubSearchVectorEnv, name: str, steps: int, seed: int) -> float:
    """The mean time of ``name``'s predict per env per step over ``steps`` steps, ms."""
    policy = make_policy(name, env)
    obs, _ = env.reset(seed=seed)
    state, starts = None, np.ones(env.num_envs, dtype=bool)
    actions, state = policy.predict(obs, state=state, episode_start=starts, deterministic=True)
    obs, _, terminated, truncated, _ = env.step(actions)
    starts = terminated | truncated
    spent = 0.0
    for _ in range(steps):
        started = time.perf_counter()
        actions, state = policy.predict(obs, state=state, episode_start=starts, deterministic=True)
        spent += time.perf_counter() - started
        obs, _, terminated, truncated, _ = env.step(actions)
        starts = terminated | truncated
    return 1e3 * spent / (steps * env.num_envs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", nargs="+", default=["ionian", "caribbean", "ionian_random"])
    parser.add_argument("--device", nargs="+", default=["rov", "auv", "sonar"])
    parser.add_argument("--policy", nargs="+", default=["greedy", "planner"])
    parser.add_argument("--envs", type=int, default=20)
    parser.add_argument("--steps", type=int, default=240)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    numba.set_num_threads(1)
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)
    print(f"ms per decision, {args.envs} envs x {args.steps} steps, one thread")
    print(f"{'scenario':<14} {'device':<6} " + " ".join(f"{p:>9}" for p in args.policy))
    totals = {p: [] for p in args.policy}
    for scenario in args.scenario:
        for device in args.device:
            env = SubSearchVectorEnv(args.envs, scenario, device=device)
            row = []
            for name in args.policy:
                ms = ms_per_decision(env, name, args.steps, args.seed)
                totals[name].append(ms)
                row.append(f"{ms:9.3f}")
            print(f"{scenario:<14} {device:<6} " + " ".join(row), flush=True)
    print(f"{'mean':<21} " + " ".join(f"{np.mean(totals[p]):9.3f}" for p in args.policy))


if __name__ == "__main__":
    main()
