"""Paired A/B of two source trees on one workload: the ratio a shared, noisy machine allows.

    python benchmarks/ab_compare.py OLD_TREE NEW_TREE [--workload drift] [--rounds 16]

Each tree runs in its own process (``PYTHONPATH`` = the tree), warmed up once; then the two
measure in turn, in alternating order, so that both see the same phases of the machine. Prints
both medians and the median of the per-round ratios new / old (> 1: the new tree is faster).
``git worktree add /tmp/old <commit>`` gives an old tree. Workloads, each a rate (higher is
better):

- ``drift``: M particle-steps/s, 100,000 particles of the default scenario to rest;
- ``single``: k steps/s of one ``SubSearchEnv``, random actions, resets included;
- ``search``: M device-steps/s of a 1,024-env vector env, every device over the cloud;
- ``ship``: the same from the host ship, as ``bench_env.py``'s random-action figure;
- ``multi``: k steps/s of ``multi_search_v0.parallel_env`` as ``bench_multi.py`` runs it;
- ``ppo``: k decisions/s of PPO training's SB3 env (64 envs, one thread), replaying 300
  decisions of the shipped model's commands (each tree records them with its own env: they
  agree while the trees' observations do);
- ``rollout``: ``ppo`` with the policy's forward pass on each observation between steps, as
  in a rollout (only the env is timed): what training leaves in the caches for the env.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np


def _drift() -> Callable[[], float]:
    from subsearch_env import load_scenario
    from subsearch_env.drift import drift_params, sample_release
    try:
        from subsearch_env.drift.lanes import integrate
    except ImportError:  # a tree from before drift/dynamics.py was split
        from subsearch_env.drift.dynamics import integrate
    from subsearch_env.ocean import build_ocean

    scenario = load_scenario("ionian")
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    state0, forcing = sample_release(scenario, ocean, 100_000, np.random.default_rng(0))

    def rate() -> float:
        start = time.perf_counter()
        steps = integrate(state0, forcing, params, seed=0)[3].sum()
        return steps / (time.perf_counter() - start) / 1e6

    return rate


def _single() -> Callable[[], float]:
    from subsearch_env.envs import SubSearchEnv

    env = SubSearchEnv()
    actions = np.random.default_rng(0).uniform(-1, 1, (5000, 2)).astype(np.float32)

    def rate() -> float:
        env.reset(seed=0)
        start = time.perf_counter()
        for action in actions:
            _, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                env.reset()
        return len(actions) / (time.perf_counter() - start) / 1e3

    return rate


def _vector(searching: bool) -> Callable[[], float]:
    sys.path.insert(0, str(Path(__file__).parent))
    from bench_env import vector_rate

    from subsearch_env.envs import SubSearchVectorEnv

    n = 1024
    venv = SubSearchVectorEnv(num_envs=n)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (n, 2)).astype(np.float32)
    return lambda: vector_rate(venv, actions, rng, searching) / 1e6


def _search() -> Callable[[], float]:
    return _vector(searching=True)


def _ship() -> Callable[[], float]:
    return _vector(searching=False)


def _multi() -> Callable[[], float]:
    sys.path.insert(0, str(Path(__file__).parent))
    from bench_multi import FLEET, GRID_CELLS, _cell_for_grid, _rate

    from subsearch_env import multi_search_v0

    cell_m = _cell_for_grid(GRID_CELLS)
    env = multi_search_v0.parallel_env(devices=FLEET, belief={"kind": "grid", "cell_m": cell_m})
    env.reset(seed=0)
    actions = np.random.default_rng(0).uniform(-1, 1, (1000, len(FLEET), 2)).astype(np.float32)
    index = {agent: i for i, agent in enumerate(env.possible_agents)}

    def step(k: int) -> None:
        row = actions[k % len(actions)]
        env.step({agent: row[index[agent]] for agent in env.agents})
        if not env.agents:
            env.reset()

    return lambda: _rate(step, 1.0) / 1e3


def _ppo(forward: bool = False) -> Callable[[], float]:
    import numba
    import torch
    from stable_baselines3 import PPO

    from agents.config import DEFAULT_CONFIG, load_train_config
    from subsearch_env.envs import SubSearchVecEnvSB3

    numba.set_num_threads(1)  # as the training config runs the env
    torch.set_num_threads(1)
    config = load_train_config(DEFAULT_CONFIG)
    n = config.ppo.n_envs

    def make() -> SubSearchVecEnvSB3:
        return SubSearchVecEnvSB3(n, config.env.scenario, config.ppo.seed, **config.env.kwargs())

    # the shipped searcher's commands for 300 decisions of its training envs, replayed
    venv = make()
    model = PPO.load(Path(__file__).parents[1] / "agents/models/ppo_ionian_rov.zip", device="cpu")
    obs, commands = venv.reset(), []
    for _ in range(300):
        commands.append(model.predict(obs, deterministic=True)[0])
        obs = venv.step(commands[-1])[0]

    def rate() -> float:
        venv.seed(config.ppo.seed)
        obs = venv.reset()
        seconds = 0.0
        for command in commands:
            if forward:  # what a rollout runs between steps, and leaves in the caches
                with torch.no_grad():
                    model.policy(torch.as_tensor(obs))
            start = time.perf_counter()
            obs = venv.step(command)[0]
            seconds += time.perf_counter() - start
        return len(commands) * n / seconds / 1e3

    return rate


WORKLOADS = {
    "drift": _drift,
    "single": _single,
    "search": _search,
    "ship": _ship,
    "multi": _multi,
    "ppo": _ppo,
    "rollout": lambda: _ppo(forward=True),
}


def serve(workload: str) -> None:
    """The child: warm up, then one measurement per line read."""
    rate = WORKLOADS[workload]()
    rate()
    print("ready", flush=True)
    for _ in sys.stdin:
        print(rate(), flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old", type=Path, help="the baseline source tree")
    parser.add_argument("new", type=Path, help="the source tree to compare")
    parser.add_argument("--workload", choices=sorted(WORKLOADS), default="drift")
    parser.add_argument("--rounds", type=int, default=16)
    parser.add_argument("--serve", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve:
        serve(args.workload)
        return
    children = []
    for tree in (args.old, args.new):
        env = {**os.environ, "PYTHONPATH": str(tree.resolve())}
        command = [sys.executable, str(Path(__file__).resolve()), str(tree), str(tree)]
        command += ["--workload", args.workload, "--serve"]
        child = subprocess.Popen(
            command, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env
        )
        if child.stdout is None or child.stdout.readline().strip() != "ready":
            raise SystemExit(f"{tree}: the {args.workload} workload did not start")
        children.append(child)
    rates: list[list[float]] = [[], []]
    for r in range(args.rounds):
        for k in (0, 1) if r % 2 == 0 else (1, 0):
            child = children[k]
            assert child.stdin is not None and child.stdout is not None
            child.stdin.write("go\n")
            child.stdin.flush()
            rates[k].append(float(child.stdout.readline()))
    for child in children:
        assert child.stdin is not None
        child.stdin.close()
        child.wait()
    ratios = [new / old for old, new in zip(*rates)]
    print(
        f"{args.workload}: old median {statistics.median(rates[0]):.3f}, new median "
        f"{statistics.median(rates[1]):.3f}; new/old per round: median "
        f"{statistics.median(ratios):.3f} (range {min(ratios):.3f}-{max(ratios):.3f}), "
        f"{args.rounds} rounds"
    )


if __name__ == "__main__":
    main()
