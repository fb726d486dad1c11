"""``subsearch benchmark``: every policy on every scenario of a frozen suite (``agents.benchmark``).

    subsearch benchmark --suite test \\
        --policy circular,expanding_square,parallel_sweep,greedy,planner,ppo:MODEL \\
        --episodes 20 --out runs/leaderboard

writes ``leaderboard.json``, ``leaderboard.md`` and ``leaderboard.png`` into ``--out`` and
prints the leaderboard's table. ``--suite`` takes a shipped suite's name (val, test,
test-fleet, val-fleet, test-moving) or a suite file's path; a fleet suite takes fleet policies.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from agents.benchmark import LEADERBOARD_FILES, benchmark, usable_cores
from baselines import BASELINES
from baselines.multi import MULTI_BASELINES
from subsearch_env.config import ConfigError
from subsearch_env.envs.suites import MOVING_SUITES, SUITES

from .args import positive_int
from .evaluate import TRUST_NOTE

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch benchmark``."""
    parser.epilog = TRUST_NOTE
    parser.add_argument(
        "--suite",
        default="test",
        help=f"shipped suite ({', '.join(SUITES + MOVING_SUITES)}) or a suite file",
    )
    parser.add_argument(
        "--policy",
        required=True,
        metavar="NAME[,NAME...]",
        help=f"policies to rank: {', '.join(BASELINES)}, ppo:PATH (an SB3 PPO zip, read "
        "weights-only: see below) or rllib:DIR (an RLlib checkpoint of subsearch train "
        "--backend rllib, read weights-only); greedy is always run, as the reference of the "
        f"paired statistics. On a fleet suite: {', '.join(MULTI_BASELINES)}, ppo:PATH or "
        "rllib:DIR, the reference circular_rings",
    )
    parser.add_argument(
        "--episodes", type=positive_int, default=20, help="episodes per scenario and policy"
    )
    parser.add_argument("--out", type=Path, default=Path("runs/benchmark"), help="output folder")
    parser.add_argument(
        "--workers",
        type=positive_int,
        default=None,
        help=f"worker processes, one scenario each at a time (default: the usable cores, "
        f"{usable_cores()} here)",
    )
    parser.add_argument(
        "--cloud-particles",
        type=positive_int,
        default=20000,
        help="Monte Carlo particles of each scenario's prior",
    )
    parser.add_argument(
        "--bootstrap", type=positive_int, default=2000, help="bootstrap resamples of the intervals"
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Benchmark and write the leaderboard; 0 on success, 2 (message on stderr) for bad input."""
    try:
        result = benchmark(
            args.policy,
            suite=args.suite,
            episodes=args.episodes,
            out=args.out,
            workers=args.workers,
            cloud_particles=args.cloud_particles,
            bootstrap_resamples=args.bootstrap,
            progress=not args.no_progress,
        )
    except (ConfigError, ValueError, OSError) as exc:
        print(f"subsearch benchmark: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:  # the workers are ended by then (agents.benchmark)
        print("subsearch benchmark: interrupted; no leaderboard written", file=sys.stderr)
        return 130
    print(Path(args.out, "leaderboard.md").read_text(), end="")
    print(f"wrote {', '.join(str(Path(args.out, name)) for name in LEADERBOARD_FILES)}")
    print(f"wall time {result.report['wall_s']:.0f} s")
    return 0
