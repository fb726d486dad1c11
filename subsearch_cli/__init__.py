"""The ``subsearch`` command line: drift, devices, evaluate, train, sensitivity, demo, scenario.

It sits above every layer it drives (the library ``subsearch_env``, ``baselines`` and
``agents``), none of which imports it. Each sub-command is a module with
``add_arguments(parser)`` and ``run(args) -> int``; ``python -m subsearch_cli ...`` runs the
same command line as the ``subsearch`` script.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from types import ModuleType

from subsearch_env import sensitivity_cli
from subsearch_env.config import ConfigError
from subsearch_env.search import devices_cli

from . import benchmark, demo, drift, evaluate, scenario, telemetry, train
from .args import positive_int, writable_dir

__all__ = ["build_parser", "main", "positive_int", "writable_dir"]

# name -> (module, help); the library's own commands (devices, sensitivity) need it alone
COMMANDS: dict[str, tuple[ModuleType, str]] = {
    "drift": (drift, "Monte Carlo of the submersible's resting positions"),
    "devices": (devices_cli, "EWM-TOPSIS ranking of the search devices"),
    "evaluate": (
        evaluate,
        "score policies on common episodes: time-to-find, P(t), Stone's bound",
    ),
    "benchmark": (benchmark, "rank policies over a frozen suite of scenarios: the leaderboard"),
    "train": (train, "train a PPO search policy (stable-baselines3) from a YAML config"),
    "sensitivity": (
        sensitivity_cli,
        "how the resting cloud moves as one parameter varies (paper §8)",
    ),
    "demo": (demo, "the main job on the built-in default scenario"),
    "scenario": (scenario, "draw a problem instance (scenario + device or fleet) by seed"),
    "telemetry": (telemetry, "what a report interval costs a search: cloud, bound, time to find"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="subsearch", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text)
        module.add_arguments(p)
        p.set_defaults(run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except (ConfigError, OSError) as exc:  # a bad file, a full disk: one line, not a traceback
        print(f"subsearch {args.command}: error: {exc}", file=sys.stderr)
        return 2
