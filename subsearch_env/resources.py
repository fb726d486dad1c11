"""Resource bounds: the memory, steps and threads a config asks for, checked before allocating.

An in-range value can still ask for terabytes (a belief grid of centimetre cells) or for years
of compute (a drift step of a microsecond). These checks run before anything is allocated and
raise :class:`~subsearch_env.config.ConfigError` naming the field, its value and what it would
need, e.g. ``cell_m = 0.01: a grid of 1.1e+06 x 1.1e+06 cells, 9.4 TiB a belief; ...``.
"""

from __future__ import annotations

import os

from .config import ConfigError

__all__ = [
    "MAX_ARRAY_BYTES",
    "check_bytes",
    "check_threads",
    "format_bytes",
    "memory_limit_bytes",
]

GIB = 1 << 30
# No run of the project comes near it (the largest, a 64-env rollout, takes a few hundred MiB).
MAX_ARRAY_BYTES = 64 * GIB


def format_bytes(n_bytes: float) -> str:
    """``n_bytes`` in binary units, three figures: ``193 GiB``, ``2.9 TiB``."""
    value = float(n_bytes)
    for unit in ("B", "KiB", "MiB", "GiB", "TiB", "PiB"):
        if value < 1024.0 or unit == "PiB":
            return f"{value:.3g} {unit}"
        value /= 1024.0
    raise AssertionError("unreachable")


def _physical_memory_bytes() -> int | None:
    try:
        return int(os.sysconf("SC_PAGE_SIZE")) * int(os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, OSError, ValueError):  # not a POSIX system
        return None


def memory_limit_bytes() -> int:
    """The most one array set may take: MAX_ARRAY_BYTES, or the machine's memory if less."""
    physical = _physical_memory_bytes()
    return MAX_ARRAY_BYTES if physical is None else min(MAX_ARRAY_BYTES, physical)


def check_bytes(field: str, value: object, what: str, n_bytes: float, hint: str = "") -> None:
    """ConfigError ``field = value: what, N GiB; at most M ...`` if ``n_bytes`` is too many."""
    limit = memory_limit_bytes()
    if not n_bytes <= limit:
        advice = f": {hint}" if hint else ""
        raise ConfigError(
            f"{field} = {value!r}: {what}, {format_bytes(n_bytes)}; at most "
            f"{format_bytes(limit)} allowed{advice}"
        )


def check_threads(field: str, value: int) -> None:
    """ConfigError unless ``value`` threads fit the machine's cores."""
    cores = os.cpu_count() or 1
    if value > cores:
        raise ConfigError(f"{field} = {value}: more than this machine's {cores} cores")
