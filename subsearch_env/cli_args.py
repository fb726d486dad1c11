"""argparse types of the command lines: each bad value a one-line error naming its range.

argparse turns an :class:`argparse.ArgumentTypeError` into ``PROG: error: argument --seed:
-1: must be an integer in [0, 2**63 - 1]`` and exit status 2.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

from .config import INT_MAX

__all__ = ["output_dir", "positive_int", "seed", "writable_dir"]


def _shortened(text: str) -> str:
    return text if len(text) <= 40 else f"{text[:20]}... ({len(text)} characters)"


def _integer(text: str, allowed: str) -> int:
    try:
        return int(text)
    except ValueError:  # also past Python's 4,300 digits of str -> int
        raise argparse.ArgumentTypeError(
            f"{_shortened(text)!r}: must be an integer {allowed}"
        ) from None


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    value = _integer(text, ">= 1")
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value}: must be >= 1")
    if value > INT_MAX:
        raise argparse.ArgumentTypeError(f"{_shortened(text)}: must be in [1, 2**63 - 1]")
    return value


def seed(text: str) -> int:
    """argparse type: a seed, an integer in [0, 2**63 - 1] (numpy's generators take no
    negative seed)."""
    allowed = "in [0, 2**63 - 1]"
    value = _integer(text, allowed)
    if not 0 <= value <= INT_MAX:
        raise argparse.ArgumentTypeError(f"{_shortened(text)}: must be an integer {allowed}")
    return value


def _directory_problem(path: Path) -> str | None:
    """Why ``path`` cannot be (made into) a directory to write in, or None."""
    existing = path
    while not existing.exists():
        if existing.parent == existing:
            break
        existing = existing.parent
    if existing.exists() and not existing.is_dir():
        if existing == path:
            return f"{str(path)!r} is a file, not a directory"
        return f"{str(existing)!r} is a file, so {str(path)!r} cannot be a directory"
    if existing.exists() and not os.access(existing, os.W_OK | os.X_OK):
        return f"{str(existing)!r} is not writable"
    return None


def output_dir(text: str) -> Path:
    """argparse type: a directory to write outputs in, existing or to be made; refused at once
    if it names a file or cannot be made (nothing is created here)."""
    path = Path(text)
    problem = _directory_problem(path)
    if problem:
        raise argparse.ArgumentTypeError(f"output directory {problem}")
    return path


def writable_dir(text: str) -> Path:
    """argparse type: a directory, created if need be, that can be written to."""
    path = output_dir(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise argparse.ArgumentTypeError(
            f"cannot create output directory {text!r}: {exc.strerror}"
        ) from None
    probe = path / ".write-test"
    try:
        probe.touch()
        probe.unlink()
    except OSError as exc:
        raise argparse.ArgumentTypeError(
            f"output directory {text!r} is not writable: {exc.strerror}"
        ) from None
    return path
