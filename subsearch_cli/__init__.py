"""The ``subsearch`` command line: drift, devices, evaluate, train, sensitivity, demo, scenario.

It sits above every layer it drives (the library ``subsearch_env``, ``baselines`` and
``agents``), none of which imports it. Each sub-command is a module with
``add_arguments(parser)`` and ``run(args) -> int``; ``python -m subsearch_cli ...`` runs the
same command line as the ``subsearch`` script.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from types import ModuleType

from subsearch_env import sensitivity_cli
from subsearch_env.config import ConfigError
from subsearch_env.search import devices_cli

from . import benchmark, demo, drift, evaluate, scenario, telemetry, train
from .args import positive_int, writable_dir

__all__ = [
    "EXIT_BROKEN_PIPE",
    "HelpFormatter",
    "build_parser",
    "main",
    "positive_int",
    "writable_dir",
]

EXIT_BROKEN_PIPE = 141  # the shell's status for a writer killed by SIGPIPE (128 + 13)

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


# the commands that step the numba kernels (demo warms them itself, saying so)
_KERNEL_COMMANDS = frozenset({"drift", "evaluate", "benchmark", "train", "sensitivity"})


class HelpFormatter(argparse.HelpFormatter):
    """Every option's help ends with its default, unless the text already names it (an
    option whose default is None or a flag's False says in words what happens without it)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        if (
            action.option_strings
            and not action.required
            and action.default not in (None, False, argparse.SUPPRESS)
            and "default" not in text
        ):
            text += " (default: %(default)s)"
        return text


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="subsearch", description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, formatter_class=HelpFormatter)
        module.add_arguments(p)
        p.set_defaults(run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    try:
        code = _main(argv)
        sys.stdout.flush()  # a closed pipe shows here, not in the interpreter's exit
    except SystemExit:  # argparse's --help, or a usage error
        if not _flushed():
            return EXIT_BROKEN_PIPE
        raise
    except BrokenPipeError:  # `subsearch ... | head`: the reader has gone, quietly
        _stdout_to_devnull()
        return EXIT_BROKEN_PIPE
    return code


def _main(argv: Sequence[str] | None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.command in _KERNEL_COMMANDS:
            from subsearch_env.warmup import compile_if_cold

            compile_if_cold()  # one line on stderr, only when numba's cache is cold
        return int(args.run(args))
    except BrokenPipeError:
        raise  # an OSError, but no error of the command's
    except (ConfigError, OSError) as exc:  # a bad file, a full disk: one line, not a traceback
        print(f"subsearch {args.command}: error: {exc}", file=sys.stderr)
        return 2


def _flushed() -> bool:
    """Flush stdout; False (and stdout sent to devnull) when its reader has gone."""
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        _stdout_to_devnull()
        return False
    return True


def _stdout_to_devnull() -> None:
    """Point stdout at devnull, so that the interpreter's final flush of what is still
    buffered writes nowhere instead of raising again (Python's documented recipe)."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())
