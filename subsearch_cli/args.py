"""argparse types shared by the sub-commands: each bad value a one-line error naming it."""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["positive_int", "writable_dir"]


def positive_int(text: str) -> int:
    """argparse type: an integer >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: must be an integer >= 1") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value}: must be >= 1")
    return value


def writable_dir(text: str) -> Path:
    """argparse type: a directory, created if need be, that can be written to."""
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
