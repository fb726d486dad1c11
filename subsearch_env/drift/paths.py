"""Where each Monte Carlo particle is while the search goes on: its path in time slices.

Under ``search.target_motion: drift`` the lost submersible keeps moving during the episode
with the Monte Carlo's own dynamics (:func:`.step.advance`, the same compiled step and the
same white-noise stream, particle by particle): a neutrally buoyant hull goes on with the
current at its depth (eq 6's profile) and the noise, a hull on the bed glides down the slope
until friction holds it, a surfaced hull goes with the wind current and the Stokes drift.
The motion does not depend on the searcher, so each particle is integrated once from its
release and its horizontal position kept at the search clock's time slices,
t_k = k ``slice_s`` (k = 0 .. K - 1), float32; between slices it is interpolated linearly.
Particle n failed ``time_since_contact_s - cruise_n`` before the search clock's zero, so its
slice k lies that much further along its own drift.

Once a hull drifts at rest (neutral or surfaced), or past the Monte Carlo's ``max_time_s``,
its steps grow on to ``DRIFT_STEP_FACTOR`` x ``dt_s``: the trapezoidal step is stable at any
length, and what is left to resolve (a slow current, the noise's random walk, a hover's
vertical swing of many minutes) changes over far longer times.

A particle whose path ends (friction holds it on the seabed, or it leaves the grid) stays
where it ended, from slice ``rest_slice`` on. A scenario whose particles have all come to rest
for good by the time the first device looks is searched as a frozen one: nothing moves then.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from ..config import ConfigError
from ..ocean import build_ocean
from ..resources import check_bytes
from ..scenario import Scenario
from ._jit import jit, parallel_jit
from .montecarlo import drift_params, release_draws
from .physics import Constants, forcing_row
from .step import (
    NO_HISTORY,
    STATUS_LEFT_GRID,
    STATUS_NEUTRAL,
    STATUS_SEAFLOOR,
    STATUS_SURFACED,
    STEP_GROWTH,
    advance,
    first_step_s,
    particle_key,
    release,
    splitmix64,
)

__all__ = ["MAX_SLICES", "TargetPaths", "simulate_paths", "slice_plan"]

MAX_SLICES = 192  # slices a path keeps: 192 x 20,000 particles x 8 bytes is 31 MB
_BLOCK = 64  # particles a parallel task integrates
DRIFT_STEP_FACTOR = 4.0


def slice_plan(horizon_s: float, interval_s: float) -> tuple[float, int]:
    """(slice_s, K): slices every whole number of decision intervals, as few as that takes to
    keep K <= MAX_SLICES, covering the search clock from 0 to ``horizon_s`` and a slice more."""
    decisions = max(1, math.ceil(horizon_s / interval_s))
    every = max(1, math.ceil(decisions / (MAX_SLICES - 2)))
    slice_s = every * interval_s
    return slice_s, math.ceil(horizon_s / slice_s) + 2


@dataclass(frozen=True, eq=False)
class TargetPaths:
    """Horizontal positions (K, N, 2) float32 of N particles at t_k = k slice_s of the search
    clock, read-only; ``rest_slice`` (N,) int32: the first slice from which each is at rest
    for good (K: never)."""

    slice_s: float
    positions_m: np.ndarray
    rest_slice: np.ndarray

    @property
    def n_slices(self) -> int:
        return int(self.positions_m.shape[0])

    def static_from(self, t_s: float) -> bool:
        """No particle moves from search clock ``t_s`` on: the frozen model's targets then."""
        k = min(int(max(t_s, 0.0) // self.slice_s), self.n_slices - 1)
        return bool((self.rest_slice <= k).all())

    def at(self, t_s: float | np.ndarray) -> np.ndarray:
        """Positions (N, 2) float64 at search clock ``t_s``, interpolated between slices."""
        f = np.clip(np.asarray(t_s, dtype=np.float64) / self.slice_s, 0.0, self.n_slices - 1.0)
        k = np.minimum(f.astype(np.int64), self.n_slices - 2)
        frac = f - k
        lo = self.positions_m[k].astype(np.float64)
        return lo + frac * (self.positions_m[k + 1] - lo)


@jit
def _paths_block(
    lo: int, hi: int, state0: np.ndarray, forcing: np.ndarray, start_s: np.ndarray,
    slice_s: float, depth_m: np.ndarray, density: np.ndarray, currents: np.ndarray,
    c: Constants, root: np.uint64, out: np.ndarray, rest_slice: np.ndarray,
) -> None:  # fmt: skip
    """Integrate particles lo..hi from their release, writing their slices into out (K, N, 2).

    The steps are the Monte Carlo's (first_step_s growing by STEP_GROWTH to dt_s, the same
    noise counter), so a path passes through the particle's resting place; a slice falling
    inside a step is interpolated along it.
    """
    n_slices = out.shape[0]
    s = np.empty(6)
    for n in range(lo, hi):
        for i in range(6):
            s[i] = state0[n, i]
        s[2], on_bed, depth = release(s[0], s[1], s[2], depth_m, c)
        key = particle_key(root, n)
        fp = forcing_row(forcing, n)
        t, step_s, step, history = 0.0, first_step_s(c), 0, NO_HISTORY
        stopped = False
        longest_s = c.dt_s
        px, py, pt = s[0], s[1], 0.0
        k = 0
        rest_slice[n] = n_slices
        while k < n_slices:
            tk = start_s[n] + k * slice_s
            if stopped or t >= tk:
                x, y = s[0], s[1]
                if not stopped and t > pt:
                    f = (tk - pt) / (t - pt)
                    x, y = px + f * (x - px), py + f * (y - py)
                out[k, n, 0], out[k, n, 1] = x, y
                if stopped and rest_slice[n] == n_slices:
                    rest_slice[n] = k
                k += 1
                continue
            px, py, pt = s[0], s[1], t
            dt = step_s
            step_s = min(step_s * STEP_GROWTH, longest_s)
            status, on_bed, depth, _, history = advance(
                t, dt, step, s, fp, key, on_bed, depth, depth_m, density, currents, c, history
            )
            t += dt
            step += 1
            # neutral and surfaced hulls drift on; friction or the grid's edge ends a path
            stopped = status == STATUS_SEAFLOOR or status == STATUS_LEFT_GRID
            if status == STATUS_NEUTRAL or status == STATUS_SURFACED or t >= c.max_time_s:
                longest_s = DRIFT_STEP_FACTOR * c.dt_s


@parallel_jit
def _integrate_paths(
    state0: np.ndarray, forcing: np.ndarray, start_s: np.ndarray, slice_s: float,
    depth_m: np.ndarray, density: np.ndarray, currents: np.ndarray, c: Constants, seed: int,
    out: np.ndarray, rest_slice: np.ndarray,
) -> None:  # fmt: skip
    n = state0.shape[0]
    root = splitmix64(np.uint64(seed))
    for b in numba.prange((n + _BLOCK - 1) // _BLOCK):
        _paths_block(
            b * _BLOCK, min((b + 1) * _BLOCK, n), state0, forcing, start_s, slice_s, depth_m,
            density, currents, c, root, out, rest_slice,
        )  # fmt: skip


def simulate_paths(
    scenario: Scenario, n_particles: int, seed: int, slice_s: float, n_slices: int
) -> TargetPaths:
    """The paths of ``simulate_drift(scenario, n_particles, seed)``'s particles (the same
    draws, particle by particle) at ``n_slices`` slices ``slice_s`` apart; same seed, same bits.
    """
    if not (math.isfinite(slice_s) and slice_s > 0.0):
        raise ConfigError(f"slice_s = {slice_s!r}: must be a finite number > 0")
    if isinstance(n_slices, bool) or not isinstance(n_slices, (int, np.integer)) or n_slices < 2:
        raise ConfigError(f"n_slices = {n_slices!r}: must be an integer >= 2")
    check_bytes(
        "n_particles", int(n_particles), f"paths of {n_slices} slices each",
        8.0 * n_particles * n_slices, "search fewer particles (cloud_particles)",
    )  # fmt: skip
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    rng = np.random.default_rng(seed)
    state0, forcing, cruise_s = release_draws(scenario, ocean, int(n_particles), rng)
    noise_seed = int(rng.integers(0, 2**62))  # the Monte Carlo's next draw: its noise
    start_s = scenario.loss.time_since_contact_s - cruise_s
    out = np.empty((int(n_slices), int(n_particles), 2), dtype=np.float32)
    rest_slice = np.zeros(int(n_particles), dtype=np.int32)
    _integrate_paths(
        state0, forcing, start_s, float(slice_s), params.depth_m, params.density_kgpm3,
        params.currents_mps, params.const, noise_seed, out, rest_slice,
    )  # fmt: skip
    if not np.isfinite(out).all():
        raise ConfigError(
            f"scenario {scenario.name}: a drifting target's path reached a non-finite state; "
            "the submersible, sea or integration fields lie outside what the drift model "
            "can integrate"
        )
    out.setflags(write=False)
    rest_slice.setflags(write=False)
    return TargetPaths(float(slice_s), out, rest_slice)
