"""What a Monte Carlo cloud was made from: the scenario's digest and the drift code's stamp.

Same scenario, seed, particle count and stamp, same bits: these name a cloud in the disk cache
(:mod:`.cache`) and are recorded in the ``cloud.npz`` that ``subsearch drift`` writes.
"""

from __future__ import annotations

import functools
import hashlib
import json
from importlib import metadata
from pathlib import Path
from typing import Any

from .._numba_cache import source_stamp
from ..config import ConfigError, to_mapping
from ..scenario import Scenario

__all__ = ["kernel_stamp", "scenario_digest"]

# Fields the Monte Carlo never reads: scenarios that differ only here have the same cloud
# (a drifting target's paths are keyed apart, :mod:`.paths`).
_UNREAD = ("name", "description", "randomisation", "search")
_PACKAGE = Path(__file__).resolve().parents[1]
# Third-party code whose numbers reach the cloud: the RNG, the compiler, the NetCDF reader and
# the TEOS-10 density.
_DISTRIBUTIONS = ("numpy", "numba", "llvmlite", "scipy", "gsw")


def _file_sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def _with_file_digests(value: Any, name: str) -> Any:
    """``value`` with every ``*_file`` path replaced by its content's sha256: a data file read
    from another folder, or under another name, is the same data."""
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            field = f"{name}.{key}" if name else key
            if key.endswith("_file") and isinstance(item, str):
                try:
                    item = {"sha256": _file_sha256(Path(item))}
                except OSError as exc:
                    raise ConfigError(f"{field} = {item!r}: cannot be read ({exc})") from None
            out[key] = _with_file_digests(item, field)
        return out
    if isinstance(value, list):
        return [_with_file_digests(v, name) for v in value]
    return value


def scenario_digest(scenario: Scenario) -> str:
    """sha256 of what the drift reads of ``scenario``: every field but its name, description
    and randomisation, as sorted-key JSON, with the bytes of each data file it names."""
    content = {k: v for k, v in to_mapping(scenario).items() if k not in _UNREAD}
    canonical = json.dumps(_with_file_digests(content, ""), sort_keys=True, allow_nan=False)
    return hashlib.sha256(canonical.encode()).hexdigest()


@functools.cache
def kernel_stamp() -> str:
    """sha256 of everything but the scenario that a cloud's bits depend on.

    The drift's sources (``montecarlo.py`` and every package module it imports: the kernels,
    the ocean, the scenario and config), the shipped data files, the versions of the
    third-party code in :data:`_DISTRIBUTIONS`, and numba's target machine (its own cache is
    keyed by it too: the same code may compile differently for another CPU).
    """
    from numba.core.registry import cpu_target

    digest = hashlib.sha256()
    digest.update(source_stamp(_PACKAGE / "drift" / "montecarlo.py").encode() + b"\0")
    for path in sorted((_PACKAGE / "data").glob("*.nc")):
        digest.update(f"{path.name}\0{_file_sha256(path)}\0".encode())
    for name in _DISTRIBUTIONS:
        digest.update(f"{name}=={metadata.version(name)}\0".encode())
    digest.update(repr(cpu_target.target_context.codegen().magic_tuple()).encode())
    return digest.hexdigest()
