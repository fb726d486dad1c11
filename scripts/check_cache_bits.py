"""Same seed, same bits across compilation: a fresh numba cache and a cached run must agree.

    python scripts/check_cache_bits.py [--particles 4096] [--envs 256] [--steps 60]
                                       [--only drift,convoy,env]

Runs the seeded workloads twice, each in its own process, sharing one new, empty
``NUMBA_CACHE_DIR``: the first process compiles every kernel (and writes the cache), the
second loads them from it. A fresh compile and a cached load need not run the same machine
code (a kernel that calls another compiled function carries its own copy of it, and which
copy runs depends on what was loaded first), so the results agree only where the kernels'
floating-point semantics leave the optimiser no choice. Workloads:

- ``drift``: ``simulate_drift`` of the default scenario: final positions, status, times, steps;
- ``convoy``: ``simulate_convoy`` of three coupled vehicles;
- ``env``: a ``SubSearch-v0`` vector env (particle and grid beliefs) stepped with seeded
  random actions: every step's observations, rewards and flags.

Exits 1 if any array differs in a single bit, or if the second run compiled a kernel
instead of loading it.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

WORKLOADS = ("drift", "convoy", "env")


def _drift(args: argparse.Namespace) -> dict[str, np.ndarray]:
    from subsearch_env import load_scenario, simulate_drift

    result = simulate_drift(load_scenario("ionian"), args.particles, seed=0)
    return {
        "final_m": result.final_m,
        "status": result.status,
        "time_to_rest_s": result.time_to_rest_s,
        "steps": result.steps,
    }


def _convoy(args: argparse.Namespace) -> dict[str, np.ndarray]:
    from subsearch_env import load_scenario
    from subsearch_env.drift.interaction import simulate_convoy

    result = simulate_convoy(load_scenario("ionian"), max(args.particles // 16, 1), 3, seed=0)
    return {"final_m": result.final_m, "status": result.status, "t_rest": result.time_to_rest_s}


def _episodes(args: argparse.Namespace, belief: str) -> dict[str, np.ndarray]:
    import gymnasium as gym

    import subsearch_env  # noqa: F401 - registers SubSearch-v0

    env = gym.make_vec(
        "SubSearch-v0",
        num_envs=args.envs,
        vectorization_mode="vector_entry_point",
        belief={"kind": belief},
    )
    rng = np.random.default_rng(0)
    obs, _ = env.reset(seed=0)
    digests = [hashlib.sha256(np.ascontiguousarray(obs).tobytes()).digest()]
    rewards, flags = [], []
    space = env.action_space
    for _ in range(args.steps):
        actions = rng.uniform(space.low, space.high).astype(space.dtype)
        obs, reward, terminated, truncated, _ = env.step(actions)
        digests.append(hashlib.sha256(np.ascontiguousarray(obs).tobytes()).digest())
        rewards.append(reward)
        flags.append(np.stack([terminated, truncated]))
    env.close()
    return {
        "obs_sha256_per_step": np.frombuffer(b"".join(digests), dtype=np.uint8).reshape(-1, 32),
        "last_obs": obs,
        "rewards": np.stack(rewards),
        "flags": np.stack(flags),
    }


def _env(args: argparse.Namespace) -> dict[str, np.ndarray]:
    out = {}
    for belief in ("particles", "grid"):
        out.update({f"{belief}.{k}": v for k, v in _episodes(args, belief).items()})
    return out


def _compile_stats() -> tuple[int, int]:
    """(cache hits, cache misses) over every compiled function of the package."""
    from numba.core.registry import CPUDispatcher

    hits = misses = 0
    for name, module in list(sys.modules.items()):
        if not name.startswith("subsearch_env") or module is None:
            continue
        for value in vars(module).values():
            if isinstance(value, CPUDispatcher) and value._cache is not None:
                hits += sum(value.stats.cache_hits.values())
                misses += sum(value.stats.cache_misses.values())
    return hits, misses


def _child(args: argparse.Namespace) -> None:
    arrays: dict[str, np.ndarray] = {}
    start = time.perf_counter()
    for workload in args.only:
        began = time.perf_counter()
        part = {"drift": _drift, "convoy": _convoy, "env": _env}[workload](args)
        arrays.update({f"{workload}.{k}": np.asarray(v) for k, v in part.items()})
        arrays[f"_wall_s.{workload}"] = np.array(time.perf_counter() - began)
    hits, misses = _compile_stats()
    arrays["_compile_stats"] = np.array([hits, misses])
    arrays["_wall_s"] = np.array(time.perf_counter() - start)
    np.savez(args.child, **arrays)


def _run(args: argparse.Namespace, cache_dir: str, out: Path) -> dict[str, np.ndarray]:
    command = [
        sys.executable, __file__, "--child", str(out), "--particles", str(args.particles),
        "--envs", str(args.envs), "--steps", str(args.steps), "--only", ",".join(args.only),
    ]  # fmt: skip
    subprocess.run(command, check=True, env={**os.environ, "NUMBA_CACHE_DIR": cache_dir})
    with np.load(out) as data:
        return {k: data[k] for k in data.files}


def _differences(fresh: dict[str, np.ndarray], cached: dict[str, np.ndarray]) -> list[str]:
    problems = []
    for key in sorted(k for k in fresh if not k.startswith("_")):
        a, b = fresh[key], cached.get(key)
        if b is None or a.dtype != b.dtype or a.shape != b.shape:
            problems.append(f"{key}: shape or dtype differs")
        elif a.tobytes() != b.tobytes():
            if key.endswith("sha256_per_step"):
                first = int(np.flatnonzero((a != b).any(axis=1))[0])
                problems.append(f"{key}: observations differ from step {first} on")
                continue
            rows = (a != b).reshape(a.shape[0], -1).any(axis=1) if a.ndim else np.array([True])
            detail = ""
            if a.dtype.kind == "f":
                detail = f", by up to {float(np.nanmax(np.abs(a - b))):.3g}"
            problems.append(f"{key}: {int(rows.sum())} of {rows.size} rows differ{detail}")
    return problems


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--particles", type=int, default=4096, help="drift particles")
    parser.add_argument("--envs", type=int, default=256, help="vector env width")
    parser.add_argument("--steps", type=int, default=60, help="env steps after the reset")
    parser.add_argument(
        "--only", type=lambda s: tuple(s.split(",")), default=WORKLOADS, help="drift,convoy,env"
    )
    parser.add_argument("--child", type=Path, help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if unknown := set(args.only) - set(WORKLOADS):
        parser.error(f"--only: unknown workloads {sorted(unknown)} (known: {WORKLOADS})")
    if args.child is not None:
        _child(args)
        return 0
    with tempfile.TemporaryDirectory(prefix="numba-cache-") as cache_dir:
        fresh = _run(args, cache_dir, Path(cache_dir) / "fresh.npz")
        cached = _run(args, cache_dir, Path(cache_dir) / "cached.npz")
    problems = _differences(fresh, cached)
    for name, run in (("fresh", fresh), ("cached", cached)):
        hits, misses = run["_compile_stats"]
        parts = ", ".join(f"{w} {float(run[f'_wall_s.{w}']):.0f} s" for w in args.only)
        print(
            f"{name}: {float(run['_wall_s']):.0f} s ({parts}), {hits} kernels loaded, "
            f"{misses} compiled"
        )
    if cached["_compile_stats"][1] > 0:
        problems.append("the cached run compiled kernels instead of loading them")
    if fresh["_compile_stats"][1] == 0:
        problems.append("the fresh run loaded kernels: the cache was not empty")
    for problem in problems:
        print(f"FAIL {problem}")
    if not problems:
        print(f"ok, the same bits compiled fresh and loaded cached: {', '.join(args.only)}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
