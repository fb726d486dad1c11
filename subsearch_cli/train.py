"""``subsearch train``: PPO on SubSearch from a training YAML, resumable; SB3 or Ray RLlib.

``subsearch train --config configs/ppo_ionian.yaml --out runs/NAME`` trains with
Stable-Baselines3 and keeps the run in ``runs/NAME`` (see :mod:`agents.train`);
``--backend rllib --config configs/rllib_generalist.yaml`` trains with RLlib on a Ray cluster
(:mod:`agents.rllib_train`: a local one, or the one ``--address``/``RAY_ADDRESS`` names).
``--resume`` continues a run from its last checkpoint (with the run's own ``config.yaml``
unless ``--config`` is given). Ctrl-C saves a checkpoint and exits with status 130;
``--resume`` then goes on from there.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from agents.config import DEFAULT_CONFIG, load_train_config
from subsearch_env.config import ConfigError

from .args import output_dir, positive_int

__all__ = ["add_arguments", "run"]

EXIT_INTERRUPTED = 130  # the shell's status for a run stopped by SIGINT


TRUST_NOTE = (
    "Model zips (model.zip, best_model.zip, checkpoints/) are pickles: loading one with "
    "PPO.load runs any code it holds, so load them only from sources you trust. RLlib's "
    "checkpoints (checkpoints/iter_N/) are pickles too. --resume loads only a checkpoint this "
    "run wrote (its sha256 recorded in meta.json) whose architecture and step count fit the "
    "config."
)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch train``."""
    parser.epilog = TRUST_NOTE
    parser.add_argument(
        "--config",
        type=Path,
        metavar="FILE",
        help=f"training YAML (default: the shipped {DEFAULT_CONFIG.name}; with --resume: the "
        "run's own config.yaml)",
    )
    parser.add_argument(
        "--out", type=output_dir, required=True, metavar="DIR", help="run directory"
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue the run in --out from its newest checkpoint (only one the run wrote "
        "itself: see below)",
    )
    parser.add_argument(
        "--total-timesteps",
        type=positive_int,
        metavar="N",
        help="override ppo.total_timesteps (e.g. to extend a run on --resume)",
    )
    warm = parser.add_mutually_exclusive_group()
    warm.add_argument(
        "--pretrain-steps",
        type=positive_int,
        metavar="N",
        help="override ppo.pretrain_steps: decisions per round of cloning the teacher "
        "(default: the config's; fewer for a quick trial)",
    )
    warm.add_argument(
        "--no-pretrain",
        action="store_true",
        help="skip cloning the teacher: PPO from scratch (ppo.pretrain_steps = 0)",
    )
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")
    rllib = parser.add_argument_group("Ray RLlib (--backend rllib)")
    rllib.add_argument(
        "--backend",
        choices=("sb3", "rllib"),
        default="sb3",
        help="sb3: Stable-Baselines3 in this process; rllib: RLlib PPO with env runners on a Ray "
        "cluster (needs the rllib extra: pip install 'subsearch-env[rllib]'; default config "
        "rllib_generalist.yaml) (default: sb3)",
    )
    rllib.add_argument(
        "--iterations", type=positive_int, metavar="N", help="override rllib.iterations"
    )
    rllib.add_argument(
        "--env-runners", type=non_negative_int, metavar="N", help="override rllib.env_runners"
    )
    rllib.add_argument(
        "--address",
        metavar="ADDR",
        help="the Ray cluster to join, e.g. 10.0.0.1:6379 (default: $RAY_ADDRESS, else a local "
        "cluster started for the run)",
    )


def non_negative_int(text: str) -> int:
    """argparse type: an integer >= 0."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 0") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 0")
    return value


def run_rllib(args: argparse.Namespace) -> int:
    """``--backend rllib``: 0 when done, 130 when interrupted, 2 for a bad config."""
    from agents.rllib_config import DEFAULT_RLLIB_CONFIG, load_rllib_config

    try:
        if args.total_timesteps is not None:
            raise ConfigError("--total-timesteps: an RLlib run counts iterations; use --iterations")
        if args.pretrain_steps is not None or args.no_pretrain:
            raise ConfigError("--pretrain-steps, --no-pretrain: the SB3 backend's (an RLlib run "
                              "trains PPO from scratch)")  # fmt: skip
        if args.config is None and args.resume:
            if not (args.out / "config.yaml").is_file():
                raise ConfigError(f"{args.out}: no run to resume (no config.yaml); drop --resume")
            config = load_rllib_config(args.out / "config.yaml")
        else:
            config = load_rllib_config(DEFAULT_RLLIB_CONFIG if args.config is None else args.config)
        overrides = {"iterations": args.iterations, "env_runners": args.env_runners}
        overrides = {k: v for k, v in overrides.items() if v is not None}
        if overrides:
            config = config.replace(rllib=config.rllib.replace(**overrides))
        try:
            from agents.rllib_train import train_rllib
        except ImportError as exc:
            raise ConfigError(
                f"--backend rllib needs Ray RLlib ({exc.name} is missing): pip install "
                "'subsearch-env[rllib]'"
            ) from None
        from agents.train import TrainingInterrupted

        started = time.perf_counter()
        final = train_rllib(
            config, args.out, resume=args.resume, address=args.address,
            progress=not args.no_progress,
        )  # fmt: skip
    except ConfigError as exc:
        print(f"subsearch train: error: {exc}", file=sys.stderr)
        return 2
    except TrainingInterrupted as exc:
        print(
            f"subsearch train: {exc}; continue with: subsearch train --backend rllib --out "
            f"{args.out} --resume",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    print(
        f"trained {config.rllib.iterations} iterations in {time.perf_counter() - started:.0f} s: "
        f"{final}\nevaluate it with: subsearch evaluate --policy rllib:{final}"
    )
    return 0


def _say(text: str) -> None:
    print(f"subsearch train: {text}", file=sys.stderr, flush=True)


def run(args: argparse.Namespace) -> int:
    """Train; 0 when done, 130 when interrupted (checkpoint saved), 2 for a bad config."""
    if args.backend == "rllib":
        return run_rllib(args)
    for flag, value in (("--iterations", args.iterations), ("--env-runners", args.env_runners),
                        ("--address", args.address)):  # fmt: skip
        if value is not None:
            print(f"subsearch train: error: {flag}: only with --backend rllib", file=sys.stderr)
            return 2
    try:
        if args.resume and (args.pretrain_steps is not None or args.no_pretrain):
            raise ConfigError("--pretrain-steps, --no-pretrain: not with --resume (a resumed "
                              "run is past its warm start)")  # fmt: skip
        if args.resume:
            from agents.callbacks import latest_checkpoint
            from agents.train import no_run_to_resume

            if latest_checkpoint(args.out / "checkpoints") is None:
                raise ConfigError(no_run_to_resume(args.out))
        if args.config is None and args.resume:
            config = load_train_config(args.out / "config.yaml")
        else:
            config = load_train_config(DEFAULT_CONFIG if args.config is None else args.config)
        if args.total_timesteps is not None:
            config = config.replace(ppo=config.ppo.replace(total_timesteps=args.total_timesteps))
        if args.no_pretrain or args.pretrain_steps is not None:
            steps = 0 if args.no_pretrain else args.pretrain_steps
            config = config.replace(ppo=config.ppo.replace(pretrain_steps=steps))
        from agents.train import TrainingInterrupted, train  # torch and SB3: only when training

        started = time.perf_counter()
        model_path = train(
            config, args.out, resume=args.resume, progress=not args.no_progress, announce=_say
        )
    except ConfigError as exc:
        print(f"subsearch train: error: {exc}", file=sys.stderr)
        return 2
    except TrainingInterrupted as exc:
        print(
            f"subsearch train: {exc}; continue with: subsearch train --out {args.out} --resume",
            file=sys.stderr,
        )
        return EXIT_INTERRUPTED
    elapsed_s = time.perf_counter() - started
    if config.env.generator is not None:
        history = json.loads((args.out / "val_history.json").read_text())
        best = min(history, key=lambda h: h["geomean_ratio_to_bound"])
        print(
            f"trained to {history[-1]['timesteps']:,} steps in {elapsed_s:.0f} s: {model_path}\n"
            f"best on the {config.train.val_suite} suite (step {best['timesteps']:,}): "
            f"{best['geomean_ratio_to_bound']:.3f} x Stone's bound, restricted mean "
            f"{best['mean_restricted_h']:.2f} h, found {best['found_fraction']:.1%}, in "
            f"{args.out / 'best_model.zip'}"
        )
        return 0
    history = json.loads((args.out / "eval_history.json").read_text())
    best = max(history, key=lambda h: h["mean_return"])
    print(
        f"trained to {history[-1]['timesteps']:,} steps in {elapsed_s:.0f} s:"
        f" {model_path}\nbest held-out evaluation ({best['episodes']} episodes, step "
        f"{best['timesteps']:,}): mean time {best['mean_time_h']:.2f} h, found "
        f"{best['success_rate']:.1%}, in {args.out / 'best_model.zip'}"
    )
    return 0
