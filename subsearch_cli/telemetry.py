"""``subsearch telemetry``: what a report interval and a report's content cost a search
(``agents.telemetry``).

    subsearch telemetry --scenario ionian --intervals 60,300,900,1800,3600,10800 \\
        --reports position --reports position,depth,heading --episodes 200 --out DIR
    subsearch telemetry --suite test --scenarios 10 --episodes 20 --out DIR

writes ``telemetry.json``, ``telemetry.md`` and ``telemetry.png`` into ``--out`` and prints the
markdown. ``--reports`` is repeatable: one report set each (position always; depth, heading,
speed as named).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from agents.benchmark import usable_cores
from agents.telemetry import (
    DEFAULT_INTERVALS_S,
    DEFAULT_POLICIES,
    DEFAULT_REPORTS,
    ERROR_FIELDS,
    telemetry_study,
)
from agents.telemetry_report import TELEMETRY_FILES
from subsearch_env.config import ConfigError
from subsearch_env.telemetry import REPORTS, TelemetryConfig, parse_reports

from .args import positive_int, seed
from .evaluate import TRUST_NOTE

__all__ = ["add_arguments", "run"]


def _intervals(text: str) -> tuple[float, ...]:
    """``--intervals 60,300``: seconds, each > 0."""
    values = []
    for word in (w.strip() for w in text.split(",")):
        try:
            value = float(word)
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{word!r}: an interval is a number of seconds > 0"
            ) from None
        if not value > 0.0 or value == float("inf"):
            raise argparse.ArgumentTypeError(f"{word}: an interval must be a number of seconds > 0")
        values.append(value)
    return tuple(values)


def _reports(text: str) -> tuple[str, ...]:
    try:
        return parse_reports(text)
    except ConfigError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _non_negative(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be a number >= 0") from None
    if not 0.0 <= value < float("inf"):
        raise argparse.ArgumentTypeError(f"{text}: must be a number >= 0")
    return value


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch telemetry``."""
    parser.epilog = TRUST_NOTE
    defaults = TelemetryConfig()
    where = parser.add_mutually_exclusive_group()
    where.add_argument(
        "--scenario", default="ionian",
        help="a shipped scenario, a scenario YAML or an instance file (subsearch scenario; "
        "default: %(default)s)",
    )  # fmt: skip
    where.add_argument("--suite", default=None, help="a single-device suite (val, test) or file")
    parser.add_argument(
        "--scenarios", type=positive_int, default=10,
        help="with --suite: its first N entries (default: %(default)s)",
    )
    parser.add_argument(
        "--device", default=None, help="with --scenario: the searcher (default: the file's, rov)"
    )
    parser.add_argument(
        "--intervals", type=_intervals, default=DEFAULT_INTERVALS_S, metavar="S[,S...]",
        help="report intervals, seconds (default: 60,300,900,1800,3600,10800)",
    )  # fmt: skip
    parser.add_argument(
        "--reports", type=_reports, action="append", default=None, metavar="NAME[,NAME...]",
        help=f"one report set (repeatable): {', '.join(REPORTS)}; position always "
        f"(default: {' and '.join(','.join(r) for r in DEFAULT_REPORTS)})",
    )  # fmt: skip
    for name, unit, value in (
        ("position-error-m", "the position fix's error, m (1 sigma)", defaults.position_error_m),
        ("depth-error-m", "a depth report's error, m", defaults.depth_error_m),
        ("heading-error-deg", "a heading report's error, degrees", defaults.heading_error_deg),
        ("speed-error-mps", "a speed report's error, m/s", defaults.speed_error_mps),
        (
            "current-speed-error-rel", "a current report's speed error, relative",
            defaults.current_speed_error_rel,
        ),
        (
            "current-dir-error-deg", "a current report's direction error, degrees",
            defaults.current_dir_error_deg,
        ),
    ):
        parser.add_argument(
            f"--{name}", type=_non_negative, default=value, help=f"{unit} (default: %(default)s)"
        )
    parser.add_argument(
        "--policy", default=",".join(DEFAULT_POLICIES), metavar="NAME[,NAME...]",
        help="the policies to run (default: %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--episodes", type=positive_int, default=200,
        help="episodes per cell and policy (default: %(default)s)",
    )
    parser.add_argument(
        "--seed", type=seed, default=0, help="with --scenario: first episode seed (default: 0)"
    )
    parser.add_argument(
        "--out", type=Path, default=Path("runs/telemetry"),
        help="output folder (default: %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--workers", type=positive_int, default=None,
        help=f"worker processes, one cell each at a time (default: the usable cores, "
        f"{usable_cores()} here)",
    )  # fmt: skip
    parser.add_argument(
        "--cloud-particles", type=positive_int, default=20000,
        help="Monte Carlo particles of each cell's prior (default: %(default)s)",
    )  # fmt: skip
    parser.add_argument(
        "--bootstrap", type=positive_int, default=2000,
        help="bootstrap resamples of the intervals (default: %(default)s)",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Run the study and write its files; 0 on success, 2 (message on stderr) for bad input."""
    try:
        result = telemetry_study(
            scenario=args.scenario,
            suite=args.suite,
            scenarios=args.scenarios,
            out=args.out,
            progress=not args.no_progress,
            device=args.device,
            intervals_s=args.intervals,
            reports=tuple(args.reports) if args.reports else DEFAULT_REPORTS,
            **{name: getattr(args, name) for name in ERROR_FIELDS},
            policies=tuple(p.strip() for p in args.policy.split(",") if p.strip()),
            episodes=args.episodes,
            seed=args.seed,
            workers=args.workers if args.workers is not None else usable_cores(),
            cloud_particles=args.cloud_particles,
            bootstrap_resamples=args.bootstrap,
        )
    except (ConfigError, ValueError, OSError) as exc:
        print(f"subsearch telemetry: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("subsearch telemetry: interrupted; nothing written", file=sys.stderr)
        return 130
    print(Path(args.out, "telemetry.md").read_text(), end="")
    print(f"wrote {', '.join(str(Path(args.out, name)) for name in TELEMETRY_FILES)}")
    print(f"wall time {result.report['wall_s']:.0f} s")
    return 0
