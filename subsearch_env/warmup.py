"""Compile the package's main numba kernels once, or load them from numba's on-disk cache.

    python -m subsearch_env.warmup

A cold compile of the drift Monte Carlo and the env's step takes minutes on a small machine;
this runs each on a tiny problem first, saying so, so that the first real run does not sit
silent at 0 %. Later runs load the cached machine code in seconds.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable, Iterator

import numpy as np
from numba.core.dispatcher import Dispatcher

__all__ = ["COLD_COMPILE", "compile_if_cold", "warm_kernels"]

_PACKAGE = __package__ or "subsearch_env"  # also when run as __main__
_PARTICLES = 200  # enough for a cloud, a belief and a few searching steps; types are all
# that matters to the compiler, and they do not depend on the size
_warmed = False  # compile_if_cold ran in this process
_SAY_AFTER_S = 3.0  # loading every kernel from the cache takes ~1 s on 2 cores
# an empty cache's compile of the drift and env kernels: 101-152 s on 2 cores, 4-5 min on
# heavily loaded ones (README, docs/benchmarks.md "Compiling the kernels")
COLD_COMPILE = "about 2-3 min on 2 cores"


def _package_kernels() -> Iterator[Dispatcher]:
    """The numba dispatchers defined in the package's modules imported so far."""
    for name, module in list(sys.modules.items()):
        if name != _PACKAGE and not name.startswith(_PACKAGE + "."):
            continue
        for value in list(vars(module).values()):
            if isinstance(value, Dispatcher) and value.py_func.__module__ == name:
                yield value


def _cache_looks_stale(kernels: list[Dispatcher]) -> bool:
    """True when numba will compile: a cache index of another source stamp, or none valid.

    A guess made before compiling, only to say so; the report afterwards counts what did.
    """
    any_valid = False
    for kernel in kernels:
        cache = getattr(kernel, "_cache", None)
        if not hasattr(cache, "_impl"):
            continue  # numba's NullCache: a kernel compiled without cache=True
        # numba's private cache files: where a numba version lacks them, the timer decides
        cache_file = getattr(cache, "_cache_file", None)
        index_path = getattr(cache_file, "_index_path", None)
        if index_path is None or not hasattr(cache_file, "_load_index"):
            return False
        if not os.path.exists(index_path):
            continue  # not cached, or inlined into its callers and never compiled alone
        if not cache_file._load_index():
            return True
        any_valid = True
    return not any_valid


def _counts(kernels: list[Dispatcher]) -> tuple[int, int]:
    """(compiled, loaded from the cache): numba's count of (kernel, signature) pairs."""
    compiled = sum(sum(kernel.stats.cache_misses.values()) for kernel in kernels)
    loaded = sum(sum(kernel.stats.cache_hits.values()) for kernel in kernels)
    return compiled, loaded


def _run_kernels() -> None:
    from .drift import simulate_drift
    from .envs import SubSearchEnv, SubSearchVectorEnv
    from .ocean import load_scenario

    simulate_drift(load_scenario("ionian"), _PARTICLES, 0, n_trajectories=2)
    rng = np.random.default_rng(0)
    env = SubSearchEnv(cloud_particles=_PARTICLES)  # the serial step, one episode
    env.reset(seed=0)
    for _ in range(4):
        env.step(rng.uniform(-1.0, 1.0, 2))
    vector = SubSearchVectorEnv(num_envs=2, cloud_particles=_PARTICLES)  # the threaded step
    vector.reset(seed=0)
    for _ in range(4):
        vector.step(rng.uniform(-1.0, 1.0, (2, 2)))


def _cached_kernels() -> list[Dispatcher]:
    """The package's kernels that numba caches on disk (none where the JIT is disabled)."""
    from . import drift, envs  # noqa: F401 - import the kernel modules, compiling nothing yet

    return [k for k in _package_kernels() if hasattr(getattr(k, "_cache", None), "_impl")]


def _run_kernels_saying(say: Callable[[], None], timed: bool) -> None:
    """Run the warm-up's kernels; with ``timed``, ``say`` is called once they take longer
    than loading them from the cache ever does."""
    timer = threading.Timer(_SAY_AFTER_S, say)
    if timed:
        timer.start()
    try:
        _run_kernels()
    finally:
        timer.cancel()
        if timer.is_alive():
            timer.join()


def compile_if_cold() -> float | None:
    """Where numba's cache of the kernels looks empty or stale, compile them now; when that
    takes longer than loading ever does, say so in one stderr line with the time it took.
    Returns those seconds, or None (nothing said). Once per process.

    The staleness check is a guess (a stale index may belong to a kernel the warm-up does not
    run, which loads in a second): the line is said only once the compile outlasts a load.
    """
    global _warmed
    if _warmed:
        return None
    kernels = _cached_kernels()
    if not kernels or not _cache_looks_stale(kernels):
        return None
    said = threading.Event()

    def say() -> None:
        print(f"compiling the kernels once ({COLD_COMPILE})...", end="", file=sys.stderr,
              flush=True)  # fmt: skip
        said.set()

    start = time.perf_counter()
    _run_kernels_saying(say, timed=True)
    _warmed = True
    elapsed_s = time.perf_counter() - start
    if not said.is_set():
        return None
    print(f" done in {elapsed_s:.0f} s", file=sys.stderr, flush=True)
    return elapsed_s


def warm_kernels(progress: bool = True) -> float:
    """Compile (or load from cache) the drift and env-step kernels; returns the seconds taken.

    With ``progress``, says on stderr that it compiles before it does, and how long it took;
    when everything came from the cache, one short line. Errors propagate: a kernel that does
    not compile here would fail in the first real run too.
    """
    start = time.perf_counter()
    from . import drift, envs  # noqa: F401 - import the kernel modules, compiling nothing yet

    def say_compiling() -> None:
        print("compiling the numba kernels once (cached for later runs)...", file=sys.stderr)
        sys.stderr.flush()

    # Said at once where the cache is plainly stale, else if loading takes longer than the
    # cache ever does (a kernel whose index is missing compiles without a stale one).
    kernels = list(_package_kernels())
    compiled_before, _ = _counts(kernels)
    stale = progress and _cache_looks_stale(kernels)
    if stale:
        say_compiling()
    _run_kernels_saying(say_compiling, timed=progress and not stale)
    elapsed_s = time.perf_counter() - start
    if progress:
        compiled, loaded = _counts(list(_package_kernels()))
        if compiled > compiled_before:
            print(
                f"numba kernels ready in {elapsed_s:.0f} s ({compiled - compiled_before} compiled, "
                f"{loaded} from the cache); later runs load them from the cache",
                file=sys.stderr,
            )
        else:
            print(f"numba kernels ready (cached) in {elapsed_s:.1f} s", file=sys.stderr)
    return elapsed_s


if __name__ == "__main__":
    warm_kernels()
