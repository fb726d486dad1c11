"""``subsearch evaluate``: search policies scored on the same episodes (``agents.evaluation``).

    subsearch evaluate --policy circular,greedy,ppo:runs/ppo/model.zip --scenario ionian \\
        --episodes 500 --seed 0 --out runs/evaluate

writes ``results.json``, ``summary.md`` and ``pt.png`` into ``--out`` and prints the summary.
``--cloud runs/drift/cloud.npz`` searches the cloud that ``subsearch drift`` wrote for the same
``--scenario`` instead of drifting one (``agents.cloud_file``); ``--export-tracks N`` also
writes ``tracks.geojson``, every policy's flown tracks of the first N episodes in WGS84
lon/lat, and its KML twin ``tracks.kml`` (``agents.tracks``).

With ``--devices`` the policies are a fleet's, scored by team on multi_search_v0
(``agents.evaluation.evaluate_fleet``):

    subsearch evaluate --policy circular_rings,parallel_sweep_strips,ppo:runs/multi/model.zip \\
        --devices rov,auv,sonar --targets 2 --episodes 200 --out runs/evaluate-fleet

writes ``team_results.json``, ``team_summary.md`` and ``team_pt.png`` and prints the summary;
``--cloud`` and ``--export-tracks`` as above (``--cloud`` with one target: several drift
together as a convoy).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from agents.evaluation import FLEET_OUTPUT_FILES, OUTPUT_FILES, evaluate, evaluate_fleet
from agents.tracks import TRACKS_FILE, TRACKS_KML
from baselines import BASELINES
from baselines.multi import MULTI_BASELINES
from subsearch_env.config import ConfigError
from subsearch_env.search.devices import get_device

from .args import output_dir, positive_int, seed

__all__ = ["add_arguments", "run"]


def _device_list(text: str) -> tuple[str, ...]:
    """``--devices``: comma-separated catalogue names, at least one."""
    names = tuple(name.strip() for name in text.split(",") if name.strip())
    if not names:
        raise argparse.ArgumentTypeError("must name at least one device, e.g. rov,auv,sonar")
    for name in names:
        try:
            get_device(name)
        except ConfigError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return names


def _hours_list(text: str) -> tuple[float, ...]:
    """``--at``: comma-separated hours on the mission clock, each > 0."""
    hours = []
    for item in (part.strip() for part in text.split(",")):
        try:
            value = float(item)
        except ValueError:
            value = float("nan")
        if not (value > 0.0 and math.isfinite(value)):
            raise argparse.ArgumentTypeError(
                f"{item!r}: hours must be numbers > 0, comma-separated, e.g. 2,4,8"
            )
        hours.append(value)
    return tuple(hours)


TRUST_NOTE = (
    "Model zips are pickles, to be loaded only from sources you trust. ppo:PATH is read "
    "weights-only: nothing in the zip is unpickled; its policy class must be one of this "
    "project's, its layout and spaces are checked against the env, and policy.pth is read by "
    "torch.load(weights_only=True). Still trusted: torch's weights-only loader and the "
    "weights themselves (a foreign model can search badly, not run code). rllib:DIR reads "
    "only the checkpoint's policy.json and policy.npz (numpy, no pickles allowed), never "
    "RLlib's own pickled files beside them."
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch evaluate``."""
    parser.epilog = TRUST_NOTE
    parser.add_argument(
        "--policy",
        required=True,
        metavar="NAME[,NAME...]",
        help=f"policies to compare: {', '.join(BASELINES)}, ppo:PATH (an SB3 PPO zip, read "
        "weights-only: see below) or rllib:DIR (a checkpoint of subsearch train --backend "
        "rllib, or its run directory: the newest); circular is always run, as the reference "
        f"of the paired differences. With --devices: fleet policies, "
        f"{', '.join(MULTI_BASELINES)}, ppo:PATH or rllib:DIR (a shared-policy model)",
    )
    parser.add_argument("--scenario", default="ionian", help="shipped scenario name or YAML path")
    parser.add_argument("--device", default=None, help="search device (default: rov)")
    parser.add_argument(
        "--devices",
        type=_device_list,
        default=None,
        metavar="NAME[,NAME...]",
        help="evaluate fleets on multi_search_v0 instead: the fleet's devices, e.g. rov,auv,sonar",
    )
    parser.add_argument(
        "--targets",
        type=positive_int,
        default=1,
        metavar="K",
        help="with --devices: submersibles lost together (default: 1)",
    )
    parser.add_argument("--episodes", type=int, default=500, help="episodes per policy")
    parser.add_argument("--seed", type=seed, default=0, help="episode k is seeded seed + k")
    parser.add_argument(
        "--out", type=output_dir, default=Path("runs/evaluate"), help="output folder"
    )
    parser.add_argument(
        "--num-envs", type=int, default=128, help="episodes stepped together (not with --devices)"
    )
    parser.add_argument(
        "--cloud-particles",
        type=int,
        default=None,
        help="Monte Carlo particles of the prior (default: 20000; with --cloud, the file's)",
    )
    parser.add_argument(
        "--cloud",
        type=Path,
        default=None,
        metavar="FILE",
        help="the cloud.npz of `subsearch drift` of this --scenario as the prior (a fixed "
        "scenario; with --devices, one target): no drift; its particles and seed are the env's",
    )
    parser.add_argument(
        "--export-tracks",
        type=seed,  # any integer in [0, 2**63 - 1]
        default=0,
        metavar="N",
        help="also write tracks.geojson (and tracks.kml): each policy's flown tracks of the "
        "first N episodes, WGS84 lon/lat (default: 0, none)",
    )
    parser.add_argument(
        "--bootstrap", type=int, default=2000, help="bootstrap resamples of the intervals"
    )
    parser.add_argument(
        "--at",
        type=_hours_list,
        default=(),
        metavar="H[,H...]",
        help="hours on the mission clock to report P(found) at, besides the horizon "
        "(default: 25, 50 and 75 %% of the horizon)",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    """Evaluate and write the results; 0 on success, 2 (message on stderr) for bad input."""
    if "ppo:" in args.policy or "rllib:" in args.policy:
        _one_torch_thread()
    if args.device is None and args.devices is None:
        _searcher_from_instance(args)
    if args.devices is not None:
        if args.cloud is not None and args.targets != 1:
            return _error(
                f"--cloud: not with --targets {args.targets} (several targets drift together "
                "as a convoy, not as the file's one vehicle)"
            )
        return _run_fleet(args)
    if args.targets != 1:
        return _error("--targets: needs --devices (several targets are searched by a fleet)")
    try:
        result = evaluate(
            args.policy,
            scenario=args.scenario,
            episodes=args.episodes,
            seed=args.seed,
            out=args.out,
            num_envs=args.num_envs,
            bootstrap_resamples=args.bootstrap,
            progress=not args.no_progress,
            device=args.device or "rov",
            cloud=args.cloud,
            at_h=args.at,
            export_tracks=args.export_tracks,
            **_particles(args),
        )
    except (ConfigError, ValueError, OSError) as exc:
        return _error(str(exc))
    return _report(args, "summary.md", OUTPUT_FILES, result.report["wall_s"])


def _report(args: argparse.Namespace, summary: str, files: tuple[str, ...], wall_s: float) -> int:
    out = args.out
    files += (TRACKS_FILE, TRACKS_KML) if args.export_tracks else ()
    print(Path(out, summary).read_text(), end="")
    print(f"wrote {', '.join(str(Path(out, name)) for name in files)}")
    print(f"wall time {wall_s:.0f} s")
    return 0


def _particles(args: argparse.Namespace) -> dict[str, int]:
    """``--cloud-particles`` if given: else the env's default, or the ``--cloud`` file's."""
    return {} if args.cloud_particles is None else {"cloud_particles": args.cloud_particles}


def _error(message: str) -> int:
    print(f"subsearch evaluate: error: {message}", file=sys.stderr)
    return 2


def _run_fleet(args: argparse.Namespace) -> int:
    """``--devices``: fleet policies scored by team (``evaluate_fleet``)."""
    if args.device is not None:
        return _error("--device: not with --devices (the fleet is --devices)")
    try:
        result = evaluate_fleet(
            args.policy,
            devices=args.devices,
            n_targets=args.targets,
            scenario=args.scenario,
            episodes=args.episodes,
            seed=args.seed,
            out=args.out,
            bootstrap_resamples=args.bootstrap,
            progress=not args.no_progress,
            at_h=args.at,
            cloud=args.cloud,
            export_tracks=args.export_tracks,
            **_particles(args),
        )
    except (ConfigError, ValueError, OSError) as exc:
        return _error(str(exc))
    return _report(args, "team_summary.md", FLEET_OUTPUT_FILES, result.report["wall_s"])


def _searcher_from_instance(args: argparse.Namespace) -> None:
    """An instance file's ``env:`` (``subsearch scenario``) stands in for --device, or for
    --devices and --targets (a --targets other than 1 wins)."""
    if not Path(args.scenario).suffix:
        return  # a shipped scenario's name: the default device
    from subsearch_env.envs.instances import read_instance

    env = read_instance(args.scenario).env
    if env.fleet:
        args.devices = env.devices
        args.targets = env.n_targets if args.targets == 1 else args.targets
    else:
        args.device = env.device


def _one_torch_thread() -> None:
    """A policy's forward pass is a few small matrix products a step: a second torch thread
    only contends with the env's (0.12 against 0.66 ms for a 128 x 232 -> 64 layer on 2
    loaded cores)."""
    import torch

    torch.set_num_threads(1)
