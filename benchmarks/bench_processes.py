"""Single envs in worker processes, as a process-based vector env runs them: steps/s of each.

python benchmarks/bench_processes.py [--processes 2] [--seconds 4]

Each process (``multiprocessing`` spawn, so that none inherits another's state) steps its own
``SubSearchEnv`` with uniform random actions, resets included, for ``--seconds`` after a warm-up,
and reports its steps/s and its CPU seconds per wall second: above 1, some thread spins beside
the env and the processes fight over the cores.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import statistics
import time

import numpy as np


def _run(seconds: float, seed: int) -> tuple[float, float]:
    from subsearch_env.envs import SubSearchEnv

    env = SubSearchEnv()
    env.reset(seed=seed)
    actions = np.random.default_rng(seed).uniform(-1, 1, (5000, 2)).astype(np.float32)

    def steps_for(duration_s: float) -> int:
        k, start = 0, time.perf_counter()
        while time.perf_counter() - start < duration_s:
            _, _, terminated, truncated, _ = env.step(actions[k % len(actions)])
            k += 1
            if terminated or truncated:
                env.reset()
        return k

    steps_for(0.5)
    cpu_s, wall_s = time.process_time(), time.perf_counter()
    steps = steps_for(seconds)
    wall = time.perf_counter() - wall_s
    return steps / wall, (time.process_time() - cpu_s) / wall


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--processes", type=int, default=2)
    parser.add_argument("--seconds", type=float, default=4.0)
    args = parser.parse_args()
    with mp.get_context("spawn").Pool(args.processes) as pool:
        results = pool.starmap(_run, [(args.seconds, seed) for seed in range(args.processes)])
    rates, cpu = zip(*results)
    print(
        json.dumps(
            {
                "processes": args.processes,
                "steps_per_s_each": [round(r) for r in rates],
                "steps_per_s_median": round(statistics.median(rates)),
                "cpu_s_per_wall_s_each": [round(c, 2) for c in cpu],
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
