"""The ``subsearch`` command line: drift, devices, evaluate, train, sensitivity and demo."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from .config import ConfigError

__all__ = ["main", "positive_int"]


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 1") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value}: must be >= 1")
    return value


def _writable_dir(text: str) -> Path:
    path = Path(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise argparse.ArgumentTypeError(
            f"cannot create output directory {text!r}: {exc}"
        ) from None
    probe = path / ".write-test"
    try:
        probe.touch()
        probe.unlink()
    except OSError as exc:
        raise argparse.ArgumentTypeError(
            f"output directory {text!r} is not writable: {exc}"
        ) from None
    return path


def _run_drift(args: argparse.Namespace) -> int:
    from .drift import simulate_drift
    from .drift.plot import plot_drift
    from .ocean import load_scenario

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


def _add_drift(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("drift", help="Monte Carlo of the submersible's resting positions")
    p.add_argument("--scenario", default="ionian", help="shipped scenario name or YAML path")
    p.add_argument("--particles", type=positive_int, default=100_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--trajectories", type=int, default=12, help="tracks kept for the map")
    p.add_argument("--out", type=_writable_dir, required=True)
    p.set_defaults(run=_run_drift)


def _add_devices(sub: argparse._SubParsersAction) -> None:
    _add_module(
        sub,
        "devices",
        "subsearch_env.search.devices_cli",
        "EWM-TOPSIS ranking of the search devices",
    )


def _add_module(sub: argparse._SubParsersAction, name: str, module: str, help_text: str) -> None:
    """A sub-command whose module has ``add_arguments(parser)`` and ``run(args) -> int``."""
    import importlib

    cli = importlib.import_module(module)
    p = sub.add_parser(name, help=help_text)
    cli.add_arguments(p)
    p.set_defaults(run=cli.run)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="subsearch", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    _add_drift(sub)
    _add_devices(sub)
    _add_module(
        sub,
        "evaluate",
        "agents.evaluate_cli",
        "score policies on common episodes: time-to-find, P(t), Stone's bound",
    )
    _add_module(
        sub,
        "train",
        "agents.train_cli",
        "train a PPO search policy (stable-baselines3) from a YAML config",
    )
    _add_module(
        sub,
        "sensitivity",
        "subsearch_env.sensitivity_cli",
        "how the resting cloud moves as one parameter varies (paper §8)",
    )
    _add_module(sub, "demo", "agents.demo", "the main job on the built-in default scenario")
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return int(args.run(args))
    except (ConfigError, FileNotFoundError) as exc:
        print(f"subsearch {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
