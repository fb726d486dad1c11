"""The resting clouds on disk: a scenario drifted once is read back, bit for bit, ever after.

``cached_cloud(scenario, n_particles, seed)`` is the (N, 2) resting positions of
``simulate_drift`` (particles still moving at the time limit where last seen), kept in
``<cache dir>/clouds/<key>.npz``; the key hashes the scenario's digest, the seed, the particle
count and the drift code's stamp (:mod:`.provenance`), so a change to any of them drifts anew
and a stale file is never read.

The cache dir is ``$SUBSEARCH_CACHE_DIR``, else ``$XDG_CACHE_HOME/subsearch``, else
``~/.cache/subsearch``; ``SUBSEARCH_CACHE_DIR=off`` turns the cache off. Deleting the folder
clears it. Files are written whole or not at all (:mod:`..atomic`), so processes drifting the
same scenario at once never tear one; a file that cannot be read as the cloud its name
promises (torn, truncated, edited) is reported by a warning and drifted anew.

:func:`read_cloud_file` reads the ``cloud.npz`` of ``subsearch drift`` and
:func:`supplied_cloud` lends it to :func:`cached_cloud` for a while (``subsearch evaluate
--cloud``); it is never copied into the disk cache, which holds only clouds drifted here.
"""

from __future__ import annotations

import hashlib
import os
import warnings
import zipfile
import zlib
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..atomic import atomic_path
from ..config import ConfigError
from ..scenario import Scenario
from .montecarlo import simulate_drift
from .paths import TargetPaths, simulate_paths
from .provenance import kernel_stamp, scenario_digest

__all__ = [
    "CACHE_ENV",
    "CacheWarning",
    "CloudFile",
    "cache_dir",
    "cached_cloud",
    "cached_paths",
    "cached_positions",
    "cloud_key",
    "kernel_stamp",
    "read_cloud_file",
    "scenario_digest",
    "supplied_cloud",
]

CACHE_ENV = "SUBSEARCH_CACHE_DIR"
OFF = "off"
_FORMAT = "subsearch-cloud-1"  # bump when the file's layout changes
# what subsearch drift's cloud.npz records beside the arrays, with their kinds
_PROVENANCE = {"scenario_sha256": "U", "seed": "i", "n_particles": "i", "kernel_stamp": "U"}
_READ_ERRORS = (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile, zlib.error)

_supplied: dict[str, np.ndarray] = {}


class CacheWarning(UserWarning):
    """A cache file was unusable (and is drifted anew) or the cache dir cannot be written."""


def cache_dir() -> Path | None:
    """The cache's folder (module docstring), or None when ``SUBSEARCH_CACHE_DIR=off``."""
    given = os.environ.get(CACHE_ENV, "")
    if given.strip().lower() == OFF:
        return None
    if given:
        return Path(given).expanduser()
    base = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
    return Path(base) / "subsearch"


def cloud_key(scenario: Scenario, n_particles: int, seed: int, *extra: object) -> str:
    """The name of a cloud: sha256 over the scenario, the particles, the seed, the code and
    ``extra`` (what else the cloud depends on, e.g. a convoy's config, as text)."""
    words = (_FORMAT, scenario_digest(scenario), int(n_particles), int(seed), kernel_stamp())
    return hashlib.sha256("\0".join(map(str, words + extra)).encode()).hexdigest()


def _checked(cloud: np.ndarray, n_particles: int, name: str, k: int | None = None) -> np.ndarray:
    """``cloud`` if it is (n_particles, 2) finite float64 (or (n_particles, k, 2): k vehicles
    each), read-only; ValueError otherwise."""
    point = (2,) if k is None else (k, 2)
    if cloud.dtype != np.float64 or cloud.shape[1:] != point or len(cloud) != n_particles:
        raise ValueError(
            f"{name}: {cloud.dtype} of shape {cloud.shape}, not float64 of {n_particles} "
            f"samples of shape {point}"
        )
    if not np.isfinite(cloud).all():
        raise ValueError(f"{name}: non-finite positions")
    cloud = np.ascontiguousarray(cloud)
    cloud.setflags(write=False)
    return cloud


def _open_npz(path: Path) -> np.lib.npyio.NpzFile:
    data = np.load(path, allow_pickle=False)
    if not isinstance(data, np.lib.npyio.NpzFile):
        raise ValueError("not an .npz archive")
    return data


def _read(path: Path, key: str, n_particles: int, k: int | None) -> np.ndarray | None:
    """The cloud stored at ``path``; None, with a warning, if it is not the one ``key`` names."""
    try:
        with _open_npz(path) as data:
            if str(data["key"]) != key:
                raise ValueError("it records another key")
            return _checked(data["resting_m"], n_particles, "resting_m", k)
    except (FileNotFoundError, NotADirectoryError):  # not cached yet
        return None
    except _READ_ERRORS as exc:
        warnings.warn(
            f"cloud cache {path}: unusable ({exc}); drifting anew", CacheWarning, stacklevel=2
        )
        return None


def _write(path: Path, key: str, cloud: np.ndarray) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with atomic_path(path) as tmp:
            np.savez(tmp, key=np.array(key), resting_m=cloud)
    except OSError as exc:
        warnings.warn(f"cloud cache {path.parent}: not written ({exc})", CacheWarning, stacklevel=3)


def cached_cloud(scenario: Scenario, n_particles: int, seed: int) -> np.ndarray:
    """Horizontal resting positions (N, 2) of the scenario's Monte Carlo, read-only: read from
    the disk cache, else drifted (and stored). Bit-identical to ``simulate_drift``'s."""
    key = cloud_key(scenario, n_particles, seed)
    if key in _supplied:
        return _supplied[key]
    return cached_positions(
        key, n_particles, None, lambda: simulate_drift(scenario, n_particles, seed).final_m
    )


def cached_positions(
    key: str, n_samples: int, k: int | None, drift: Callable[[], np.ndarray]
) -> np.ndarray:
    """The horizontal positions, read-only, of the cloud named ``key`` (:func:`cloud_key`):
    (n_samples, 2), or (n_samples, k, 2) for k vehicles a sample; read from the disk cache,
    else ``drift()``'s final positions (their x, y kept) and stored."""
    folder = cache_dir()
    path = None if folder is None else folder / "clouds" / f"{key}.npz"
    if path is not None and (cloud := _read(path, key, n_samples, k)) is not None:
        return cloud
    cloud = np.ascontiguousarray(drift()[..., :2])
    cloud.setflags(write=False)
    if path is not None:
        _write(path, key, cloud)
    return cloud


def cached_paths(
    scenario: Scenario, n_particles: int, seed: int, slice_s: float, n_slices: int
) -> TargetPaths:
    """``simulate_paths`` of the scenario's cloud (the particles of :func:`cached_cloud`),
    read-only: read from ``<cache dir>/paths/<key>.npz``, else integrated (and stored)."""
    key = cloud_key(scenario, n_particles, seed, "paths", float(slice_s), int(n_slices))
    folder = cache_dir()
    path = None if folder is None else folder / "paths" / f"{key}.npz"
    shape = (int(n_slices), int(n_particles), 2)
    if path is not None:
        try:
            with _open_npz(path) as data:
                if str(data["key"]) != key:
                    raise ValueError("it records another key")
                positions, rest_slice = data["positions_m"], data["rest_slice"]
                if positions.dtype != np.float32 or positions.shape != shape:
                    raise ValueError(f"positions_m: {positions.dtype} {positions.shape}")
                if rest_slice.dtype != np.int32 or rest_slice.shape != shape[1:2]:
                    raise ValueError(f"rest_slice: {rest_slice.dtype} {rest_slice.shape}")
                if not np.isfinite(positions).all():
                    raise ValueError("positions_m: non-finite")
                positions.setflags(write=False)
                rest_slice.setflags(write=False)
                return TargetPaths(float(slice_s), positions, rest_slice)
        except (FileNotFoundError, NotADirectoryError):
            pass
        except _READ_ERRORS as exc:
            warnings.warn(
                f"path cache {path}: unusable ({exc}); integrating anew", CacheWarning,
                stacklevel=2,
            )  # fmt: skip
    paths = simulate_paths(scenario, n_particles, seed, slice_s, n_slices)
    if path is not None:
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            with atomic_path(path) as tmp:
                np.savez(
                    tmp, key=np.array(key), positions_m=paths.positions_m,
                    rest_slice=paths.rest_slice,
                )
        except OSError as exc:
            warnings.warn(f"path cache {path.parent}: not written ({exc})", CacheWarning,
                          stacklevel=2)  # fmt: skip
    return paths


@dataclass(frozen=True, eq=False)
class CloudFile:
    """The resting positions of a ``subsearch drift`` cloud.npz and what they were made from."""

    path: Path
    resting_m: np.ndarray  # (N, 2), read-only
    scenario_sha256: str
    seed: int
    n_particles: int
    kernel_stamp: str


def read_cloud_file(path: str | Path) -> CloudFile:
    """The ``cloud.npz`` of ``subsearch drift`` at ``path``; ConfigError naming the file if it
    is not one (missing, torn, without its provenance, or not a finite (N, 3) cloud)."""
    path = Path(path)
    try:
        with _open_npz(path) as data:
            missing = [k for k in ("final_m", *_PROVENANCE) if k not in data.files]
            if missing:
                raise ValueError(f"no {', '.join(missing)}: not a cloud written by subsearch drift")
            fields = {k: data[k] for k in _PROVENANCE}
            for name, kind in _PROVENANCE.items():
                if fields[name].shape != () or fields[name].dtype.kind != kind:
                    raise ValueError(f"{name}: not a single {'integer' if kind == 'i' else 'text'}")
            final = data["final_m"]
            n = int(fields["n_particles"])
            if final.ndim != 2 or final.shape[1] != 3:
                raise ValueError(f"final_m: shape {final.shape}, not (N, 3)")
            resting = _checked(final[:, :2].copy(), n, "final_m")
    except FileNotFoundError:
        raise ConfigError(f"cloud = '{path}': no such file") from None
    except _READ_ERRORS as exc:
        raise ConfigError(f"cloud = '{path}': not a usable cloud.npz ({exc})") from None
    return CloudFile(
        path=path,
        resting_m=resting,
        scenario_sha256=str(fields["scenario_sha256"]),
        seed=int(fields["seed"]),
        n_particles=n,
        kernel_stamp=str(fields["kernel_stamp"]),
    )


@contextmanager
def supplied_cloud(scenario: Scenario, cloud: CloudFile) -> Iterator[None]:
    """Within the block, :func:`cached_cloud` of ``scenario`` at the file's particles and seed
    returns the file's positions. The caller checks that the file is ``scenario``'s."""
    key = cloud_key(scenario, cloud.n_particles, cloud.seed)
    _supplied[key] = cloud.resting_m
    try:
        yield
    finally:
        _supplied.pop(key, None)
