"""Soak: does the process's memory stay flat over millions of env steps?

    python benchmarks/soak.py [--vector-steps 10000000] [--num-envs 64]
                              [--single-steps 1000000] [--samples 200] [--json FILE]

Steps SubSearchVectorEnv (``--num-envs`` episodes a call; ``--vector-steps`` counts device
steps, calls x num_envs) and then SubSearch-v0 alone, random actions, episodes reset as they
end, and samples the resident set size (``VmRSS`` of ``/proc/self/status``) ``--samples``
times over each phase. Per phase: RSS after a warm-up (the first 5 % of its steps: kernels
loaded, buffers and caches at their size), its peak and its end, and the slope of a
least-squares line through the samples after the warm-up, in MiB per million steps. A leak
of a few bytes a step shows there as a slope that the noise of the allocator does not.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from subsearch_env.envs import SubSearchEnv, SubSearchVectorEnv

MIB = 1 << 20
WARM_UP = 0.05  # of a phase's steps, before its start RSS


def rss_bytes() -> int:
    """The resident set size now (``/proc/self/status``), or the peak where there is none."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    except OSError:
        pass
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # KiB on Linux, B on macOS
    return peak if platform.system() == "Darwin" else peak * 1024


def cpu_name() -> str:
    """The processor's model name (``/proc/cpuinfo``), or the platform's word for it."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.partition(":")[2].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


@dataclass(frozen=True)
class Phase:
    """The RSS figures of one phase, MiB, and its steps."""

    name: str
    steps: int  # device steps
    episodes: int  # episodes ended
    wall_s: float
    start_mib: float  # after the warm-up
    peak_mib: float
    end_mib: float
    slope_mib_per_million_steps: float
    samples: list[tuple[int, float]]  # (steps, MiB)

    def line(self) -> str:
        return (
            f"{self.name:<7} {self.steps:>11,} steps {self.episodes:>8,} episodes "
            f"{self.wall_s:>7.0f} s  RSS start {self.start_mib:7.1f}  peak {self.peak_mib:7.1f}"
            f"  end {self.end_mib:7.1f} MiB  slope {self.slope_mib_per_million_steps:+.3f} "
            "MiB / 10^6 steps"
        )


def _summary(
    name: str, steps: int, episodes: int, wall_s: float, samples: list[tuple[int, float]]
) -> Phase:
    warm = [(s, m) for s, m in samples if s >= WARM_UP * steps]
    x = np.array([s for s, _ in warm], dtype=float)
    y = np.array([m for _, m in warm])
    slope = float(np.polyfit(x / 1e6, y, 1)[0]) if len(warm) >= 2 else float("nan")
    return Phase(
        name, steps, episodes, round(wall_s, 1), round(float(y[0]), 2),
        round(max(m for _, m in samples), 2), round(float(y[-1]), 2), round(slope, 4),
        [(s, round(m, 2)) for s, m in samples],
    )  # fmt: skip


def soak_vector(num_envs: int, device_steps: int, n_samples: int, particles: int) -> Phase:
    """``device_steps`` / ``num_envs`` calls of the vector env (autoreset does the resets)."""
    venv = SubSearchVectorEnv(num_envs, cloud_particles=particles)
    rng = np.random.default_rng(0)
    calls = max(device_steps // num_envs, 1)
    every = max(calls // n_samples, 1)
    venv.reset(seed=0)
    venv.step(np.zeros((num_envs, 2), np.float32))  # loads the compiled step: not timed
    samples, episodes = [], 0
    started = time.perf_counter()
    for call in range(calls):
        actions = rng.uniform(-1.0, 1.0, (num_envs, 2)).astype(np.float32)
        _, _, terminated, truncated, _ = venv.step(actions)
        episodes += int(np.count_nonzero(terminated | truncated))
        if call % every == 0 or call == calls - 1:
            samples.append(((call + 1) * num_envs, rss_bytes() / MIB))
    return _summary("vector", calls * num_envs, episodes, time.perf_counter() - started, samples)


def soak_single(steps: int, n_samples: int, particles: int) -> Phase:
    """``steps`` steps of one SubSearch-v0, reset when an episode ends."""
    env = SubSearchEnv(cloud_particles=particles)
    rng = np.random.default_rng(1)
    every = max(steps // n_samples, 1)
    env.reset(seed=0)
    env.step(np.zeros(2, np.float32))  # loads the compiled step: not timed
    samples, episodes = [], 0
    started = time.perf_counter()
    for step in range(steps):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1.0, 1.0, 2).astype(np.float32))
        if terminated or truncated:
            episodes += 1
            env.reset()
        if step % every == 0 or step == steps - 1:
            samples.append((step + 1, rss_bytes() / MIB))
    return _summary("single", steps, episodes, time.perf_counter() - started, samples)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--vector-steps", type=int, default=10_000_000, help="device steps")
    parser.add_argument("--num-envs", type=int, default=64)
    parser.add_argument("--single-steps", type=int, default=1_000_000)
    parser.add_argument("--samples", type=int, default=200, help="RSS samples a phase")
    parser.add_argument("--cloud-particles", type=int, default=20_000)
    parser.add_argument("--json", type=Path, help="write the figures and samples here")
    args = parser.parse_args()

    phases = [
        soak_vector(args.num_envs, args.vector_steps, args.samples, args.cloud_particles),
        soak_single(args.single_steps, args.samples, args.cloud_particles),
    ]
    report = {
        "command": "python benchmarks/soak.py "
        f"--vector-steps {args.vector_steps} --num-envs {args.num_envs} "
        f"--single-steps {args.single_steps} --samples {args.samples} "
        f"--cloud-particles {args.cloud_particles}",
        "machine": f"{cpu_name()}, {os.cpu_count()} cores",
        "python": platform.python_version(),
        "phases": [asdict(p) for p in phases],
    }
    for phase in phases:
        print(phase.line())
    if args.json is not None:
        args.json.write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
