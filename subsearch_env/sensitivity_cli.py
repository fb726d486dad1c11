"""``subsearch sensitivity``: how the resting cloud moves as one scenario parameter varies (§8).

Example::

    subsearch sensitivity --scenario ionian --parameter current_speed --range -20%:+20% \\
        --steps 9 --out runs/sensitivity

writes ``sensitivity.json`` (per step: the mean resting position, its change from the base, the
spread, the rest counts) and ``sensitivity.png`` (the changes of x, y, z as the paper's Fig 14,
and the spread), and prints the sweep as a Markdown table. Every step uses the same seed.
"""

from __future__ import annotations

import argparse
import re
import sys

from .atomic import write_text
from .cli_args import output_dir, seed
from .config import ConfigError
from .ocean import load_scenario
from .sensitivity import PARAMETERS, parse_range, sensitivity

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch sensitivity``."""
    # Python 3.11's argparse takes "-20%:+20%" for an unknown option flag, as it matches neither
    # a flag nor its narrow negative-number pattern (r'^-\d+$|^-\d*\.\d+$'). Newer argparse
    # reads any "-" + digit as a value (r'-\.?\d'); using that pattern here lets
    # ``--range -20%:+20%`` through on every version.
    parser._negative_number_matcher = re.compile(r"-\.?\d")
    parser.add_argument("--scenario", default="ionian", help="shipped scenario name or YAML path")
    parser.add_argument(
        "--parameter",
        required=True,
        help="the parameter to vary: " + ", ".join(PARAMETERS),
    )
    parser.add_argument(
        "--range",
        dest="range_text",
        required=True,
        metavar="LOW:HIGH",
        help="LOW%%:HIGH%% relative to the scenario's value (e.g. -20%%:+20%%) or LOW:HIGH in "
        "the field's unit (e.g. 0.1:0.4)",
    )
    parser.add_argument("--steps", type=int, default=9, help="points in the range, >= 2")
    parser.add_argument("--particles", type=int, default=20_000, help="particles per step")
    parser.add_argument("--seed", type=seed, default=0, help="the seed of every step")
    parser.add_argument("--out", type=output_dir, required=True, help="output directory")


def run(args: argparse.Namespace) -> int:
    """Run the sweep and write its files; 0 on success, 2 (message on stderr) for bad input."""
    try:
        sweep = parse_range(args.range_text, args.steps)
        scenario = load_scenario(args.scenario)
        # Create the directory first: a bad --out should fail before the runs, not after.
        args.out.mkdir(parents=True, exist_ok=True)
        result = sensitivity(scenario, args.parameter, sweep, args.particles, args.seed)
    except (ConfigError, OSError) as exc:
        print(f"subsearch sensitivity: error: {exc}", file=sys.stderr)
        return 2
    json_path = args.out / "sensitivity.json"
    write_text(json_path, result.to_json() + "\n")
    png_path = result.plot(args.out / "sensitivity.png")
    print(
        f"{scenario.name}: {result.parameter.name} = {result.parameter.field}, "
        f"{result.n_particles:,} particles, seed {result.seed}, {result.wall_s:.1f} s"
    )
    print(result.table())
    print(f"wrote {json_path}, {png_path}")
    return 0
