"""``subsearch drift``: the Monte Carlo of the submersible's resting positions.

    subsearch drift --scenario ionian --particles 100000 --seed 0 --out runs/drift

writes ``cloud.npz``, ``summary.json`` and ``drift.png`` into ``--out`` and prints a summary.
``cloud.npz`` records the scenario's sha256, the seed, the particle count and the drift code's
stamp, so that ``subsearch evaluate --scenario ionian --cloud runs/drift/cloud.npz`` can search
it without drifting again.
"""

from __future__ import annotations

import argparse
import json

from .args import positive_int, seed, writable_dir

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch drift``."""
    parser.add_argument("--scenario", default="ionian", help="shipped scenario name or YAML path")
    parser.add_argument(
        "--particles", type=positive_int, default=100_000, help="Monte Carlo particles"
    )
    parser.add_argument("--seed", type=seed, default=0, help="the Monte Carlo's seed")
    parser.add_argument("--trajectories", type=int, default=12, help="tracks kept for the map")
    parser.add_argument(
        "--out", type=writable_dir, required=True, help="folder for cloud.npz and the map"
    )


def run(args: argparse.Namespace) -> int:
    from subsearch_env import load_scenario
    from subsearch_env.drift import simulate_drift
    from subsearch_env.drift.plot import plot_drift

    scenario = load_scenario(args.scenario)
    result = simulate_drift(
        scenario,
        args.particles,
        args.seed,
        n_trajectories=args.trajectories,
        progress=args.particles >= 200_000,
    )
    result.save(args.out)
    plot_drift(result, args.out / "drift.png")
    summary = result.summary()
    print(
        json.dumps(
            {
                k: summary[k]
                for k in ("n_particles", "rest_counts", "radius_p95_m", "wall_s", "particle_steps")
            }
        )
    )
    print(f"wrote {args.out / 'cloud.npz'}, {args.out / 'summary.json'}, {args.out / 'drift.png'}")
    return 0
