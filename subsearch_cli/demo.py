"""``subsearch demo --out runs/demo``: the main job on the default scenario
(:func:`agents.demo.run_demo`)."""

from __future__ import annotations

import argparse

from agents.demo import run_demo
from subsearch_env.warmup import warm_kernels

from .args import output_dir, positive_int, seed

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch demo``."""
    parser.add_argument("--out", type=output_dir, default="runs/demo", help="output folder")
    parser.add_argument(
        "--particles", type=positive_int, default=100_000, help="particles of the drift map"
    )
    parser.add_argument(
        "--episodes", type=positive_int, default=500, help="evaluation episodes per policy"
    )
    parser.add_argument(
        "--seed", type=seed, default=0, help="the drift's seed; episode k is seeded seed + k"
    )


def run(args: argparse.Namespace) -> int:
    warm_kernels()  # says so when it compiles, rather than sitting at 0 %
    run_demo(args.out, particles=args.particles, episodes=args.episodes, seed=args.seed)
    return 0
