"""``subsearch scenario``: one problem instance drawn by the scenario generator, as a file.

    subsearch scenario --generator configs/generator.yaml --seed 17 --out s17.yaml [--fleet]

writes the instance (a ``scenario:`` and an ``env:`` section) that ``subsearch evaluate
--scenario s17.yaml`` and ``subsearch drift --scenario s17.yaml`` take, and prints one line.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .args import seed

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch scenario``."""
    parser.add_argument(
        "--generator",
        default="generator",
        help="generator config: the shipped name (generator) or a YAML path",
    )
    parser.add_argument("--seed", type=seed, required=True, help="the seed (train: >= 1,000,000)")
    parser.add_argument("--out", type=Path, required=True, help="instance file to write")
    parser.add_argument(
        "--fleet", action="store_true", help="a fleet instance (1-3 devices, 1-3 targets)"
    )


def run(args: argparse.Namespace) -> int:
    from subsearch_env.envs.generator import generate
    from subsearch_env.envs.generator_config import load_generator
    from subsearch_env.envs.instances import write_instance

    config = load_generator(args.generator)
    instance = generate(config, args.seed, fleet=args.fleet)
    fleet_flag = " --fleet" if args.fleet else ""
    comment = (
        f"Problem instance drawn by `subsearch scenario --generator {args.generator} --seed "
        f"{args.seed}{fleet_flag}`.\n{instance.scenario.description}"
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_instance(instance, args.out, comment)
    env = instance.env
    searcher = (
        f"fleet {','.join(env.devices)} for {env.n_targets} target(s)"
        if env.fleet
        else f"device {env.device}"
    )
    loss = instance.scenario.loss
    print(
        f"wrote {args.out}: {instance.scenario.name}, {instance.sea}, {searcher}, dive to "
        f"{loss.last_known_depth_m:.0f} m, {loss.time_since_contact_s / 3600.0:.2f} h since contact"
    )
    return 0
