"""The Monte Carlo's scheduler: particles stepped LANES at a time, in parallel over blocks.

Particles are independent; a block steps LANES of them together so that the arithmetic of a
free step (:func:`.step.extrapolated_step`) runs in SIMD lanes, a lane taking the next particle
when its own rests, and the blocks run in parallel.
"""

from __future__ import annotations

import numba
import numpy as np

from ._jit import inline, jit, parallel_jit
from .physics import Constants, DriftParams, grid_position, seabed, water
from .step import (
    STATUS_MOVING,
    advance,
    extrapolated_step,
    first_step_s,
    particle_key,
    release,
    rest_status,
    settle,
    splitmix64,
    step_length,
)

__all__ = ["BLOCK", "LANES", "integrate"]

LANES = 32  # particles a block steps together; a multiple of the widest vector (8 doubles)
BLOCK = 1024  # particles a parallel task feeds through its lanes
CLEARANCE_MARGIN_M = 1.0  # beyond the rounding of a clearance bound summed over many steps


@inline
def _lane6(columns: np.ndarray, lane: int) -> tuple:
    """Column ``lane`` of a (6, LANES) array as a tuple of scalars."""
    return (
        columns[0, lane], columns[1, lane], columns[2, lane],
        columns[3, lane], columns[4, lane], columns[5, lane],
    )  # fmt: skip


@inline
def _lane8(columns: np.ndarray, lane: int) -> tuple:
    """Column ``lane`` of an (8, LANES) array as a tuple of scalars."""
    return _lane6(columns, lane) + (columns[6, lane], columns[7, lane])


@inline
def _load_lane(
    lane: int, n: int, final: np.ndarray, forcing: np.ndarray, depth_m: np.ndarray,
    c: Constants, root: np.uint64, first_index: int, lane_state: np.ndarray,
    history: np.ndarray, lane_forcing: np.ndarray, t: np.ndarray, next_step_s: np.ndarray,
    step: np.ndarray, key: np.ndarray, particle: np.ndarray, on_bed: np.ndarray,
    depth: np.ndarray, known: np.ndarray,
) -> None:  # fmt: skip
    """Put particle n, at its release, into ``lane``."""
    for i in range(6):
        lane_state[i, lane] = final[n, i]
        lane_forcing[i, lane] = forcing[n, i]
    history[7, lane] = 0.0
    key[lane] = particle_key(root, first_index + n)
    lane_state[2, lane], on_bed[lane], depth[lane] = release(
        final[n, 0], final[n, 1], final[n, 2], depth_m, c
    )
    known[lane] = True
    t[lane] = 0.0
    next_step_s[lane] = first_step_s(c)
    step[lane] = 0
    particle[lane] = n


@inline
def _look_up(
    lane: int, lane_state: np.ndarray, depth: np.ndarray, known: np.ndarray,
    clearance: np.ndarray, start: np.ndarray, tables: np.ndarray, density: np.ndarray,
    currents: np.ndarray, c: Constants,
) -> None:  # fmt: skip
    """The lane's ``water`` tables and start (x0, y0, z0) for a free step.

    Where the seabed was not looked up (``known`` false), its clearance bound puts the particle
    above the log layer, so ``water`` needs no exact depth.
    """
    x, y, z = lane_state[0, lane], lane_state[1, lane], lane_state[2, lane]
    start[0, lane], start[1, lane], start[2, lane] = x, y, z
    seabed_m = depth[lane]
    if known[lane]:
        clearance[lane] = seabed_m - z
    else:
        seabed_m = z + clearance[lane]  # shallower than the seabed, still below the layer
    w = water(x, y, z, seabed_m, density, currents, c)
    for i in range(5):
        tables[i, lane] = w[i]


@inline
def _recycle_lane(
    lane: int, state: int, reached: float, queued: int, hi: int, final: np.ndarray,
    status: np.ndarray, t_rest: np.ndarray, steps: np.ndarray, forcing: np.ndarray,
    depth_m: np.ndarray, c: Constants, root: np.uint64, first_index: int,
    lane_state: np.ndarray, history: np.ndarray, lane_forcing: np.ndarray, t: np.ndarray,
    next_step_s: np.ndarray, step: np.ndarray, key: np.ndarray, particle: np.ndarray,
    on_bed: np.ndarray, depth: np.ndarray, known: np.ndarray,
) -> int:  # fmt: skip
    """Write the lane's particle out (at rest, or still moving at max_time_s) and load the
    next queued one, if any; returns the next queued particle."""
    n = particle[lane]
    for i in range(6):
        final[n, i] = lane_state[i, lane]
    status[n] = state
    t_rest[n] = reached if state != STATUS_MOVING else c.max_time_s
    steps[n] = step[lane]
    particle[lane] = -1
    if queued < hi:
        _load_lane(
            lane, queued, final, forcing, depth_m, c, root, first_index, lane_state, history,
            lane_forcing, t, next_step_s, step, key, particle, on_bed, depth, known,
        )  # fmt: skip
        queued += 1
    return queued


@jit
def _drift_block(
    lo: int,
    hi: int,
    final: np.ndarray,
    status: np.ndarray,
    t_rest: np.ndarray,
    steps: np.ndarray,
    forcing: np.ndarray,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    root: np.uint64,
    first_index: int,
    trajectories: np.ndarray,
) -> None:
    """Drift particles lo..hi of ``final`` (N, 6, from their release) to rest, LANES at a time.

    A lane holds one particle and takes the next one when its particle rests. A step has three
    passes over the lanes: a scalar one that steps the particles on the bed or without history
    with ``advance``, a branch-free one that the compiler vectorises (``extrapolated_step``,
    the free steps' arithmetic), and a scalar one that ``settle``s those and looks up their
    tables for the next step. While a lower bound on a particle's clearance (the last
    looked-up clearance less the step's descent and the seabed's steepest rise along it) keeps
    it above the log layer, no touchdown is possible and the seabed lookup, a seventh of a
    step's cost, is skipped. Each particle's arithmetic depends on it alone, so the bits do not
    depend on which lane or block it went through.
    """
    n_traj, n_samples = trajectories.shape[0], trajectories.shape[1]
    lane_state = np.zeros((6, LANES))
    history = np.ones((8, LANES))  # ones: idle lanes compute finite garbage
    tables = np.ones((5, LANES))
    lane_forcing = np.zeros((6, LANES))
    start = np.zeros((3, LANES))  # x0, y0, z0 at the step's start
    t = np.zeros(LANES)
    dt = np.ones(LANES)
    next_step_s = np.zeros(LANES)
    step = np.zeros(LANES, dtype=np.int64)
    key = np.zeros(LANES, dtype=np.uint64)
    particle = np.full(LANES, -1, dtype=np.int64)
    on_bed = np.zeros(LANES, dtype=np.bool_)
    depth = np.zeros(LANES)  # the seabed's depth under the particle, where ``known``
    known = np.zeros(LANES, dtype=np.bool_)
    clearance = np.zeros(LANES)  # a lower bound on seabed depth - z
    free = np.zeros(LANES, dtype=np.bool_)
    looked_up = np.zeros(LANES, dtype=np.bool_)  # tables and start hold this step's
    s = np.empty(6)
    queued = lo
    for lane in range(min(LANES, hi - lo)):
        _load_lane(
            lane, queued, final, forcing, depth_m, c, root, first_index, lane_state, history,
            lane_forcing, t, next_step_s, step, key, particle, on_bed, depth, known,
        )  # fmt: skip
        queued += 1
    retired = 0
    while retired < hi - lo:
        for lane in range(LANES):
            free[lane] = False
            n = particle[lane]
            if n < 0:
                continue
            k = step[lane]
            if n < n_traj and k % c.trajectory_every == 0 and k // c.trajectory_every < n_samples:
                row = k // c.trajectory_every
                for i in range(3):
                    trajectories[n, row, i] = lane_state[i, lane]
            dt[lane], next_step_s[lane] = step_length(next_step_s[lane], t[lane], c)
            if on_bed[lane] or history[7, lane] == 0.0:
                for i in range(6):
                    s[i] = lane_state[i, lane]
                state, on_bed[lane], depth[lane], reached, hist = advance(
                    t[lane], dt[lane], k, s, _lane6(lane_forcing, lane), key[lane], on_bed[lane],
                    depth[lane], depth_m, density, currents, c, _lane8(history, lane),
                )  # fmt: skip
                for i in range(6):
                    lane_state[i, lane] = s[i]
                for i in range(8):
                    history[i, lane] = hist[i]
                known[lane] = True
                looked_up[lane] = False
            else:
                free[lane] = True
                if not looked_up[lane]:  # its last step was not a free one
                    _look_up(
                        lane, lane_state, depth, known, clearance, start, tables, density,
                        currents, c,
                    )  # fmt: skip
                continue
            t[lane] += dt[lane]
            step[lane] += 1
            if state != STATUS_MOVING or t[lane] >= c.max_time_s:
                retired += 1
                queued = _recycle_lane(
                    lane, state, reached, queued, hi, final, status, t_rest, steps, forcing,
                    depth_m, c, root, first_index, lane_state, history, lane_forcing, t,
                    next_step_s, step, key, particle, on_bed, depth, known,
                )  # fmt: skip
        for lane in range(LANES):  # vectorised: no calls, no early exits
            w = (tables[0, lane], tables[1, lane], tables[2, lane], tables[3, lane],
                 tables[4, lane])  # fmt: skip
            old = _lane6(lane_state, lane)
            hist = _lane8(history, lane)
            new, now = extrapolated_step(
                t[lane], old, w, _lane6(lane_forcing, lane), hist, dt[lane], key[lane],
                step[lane], c,
            )  # fmt: skip
            keep = free[lane]
            for i in range(6):
                lane_state[i, lane] = new[i] if keep else old[i]
            for i in range(8):
                history[i, lane] = now[i] if keep else hist[i]
        for lane in range(LANES):
            if not free[lane]:
                continue
            t_next = t[lane] + dt[lane]
            x, y, z = lane_state[0, lane], lane_state[1, lane], lane_state[2, lane]
            x0, y0, z0 = start[0, lane], start[1, lane], start[2, lane]
            # Along the step the seabed rose by at most its slope bounds times the step.
            bound = (
                clearance[lane] - (z - z0)
                - c.seabed_slope_x * abs(x - x0) - c.seabed_slope_y * abs(y - y0)
            )  # fmt: skip
            far = bound > c.bottom_layer_m + CLEARANCE_MARGIN_M
            if far and grid_position(x, y, depth_m, c)[2]:
                # Far above the seabed: no touchdown, and above the log layer. settle's
                # answer without its lookup, so the bits are the same.
                state = rest_status(t_next, x, y, z, lane_state[5, lane], density, c)
                clearance[lane] = bound
                known[lane] = False
            else:
                if known[lane]:  # the clearance at the start is exact: z0 - seabed, negated
                    gap0 = -clearance[lane]
                else:  # the start's seabed was not looked up: now it is needed
                    gap0 = z0 - seabed(x0, y0, depth_m, c)[0]
                settled, state, on_bed[lane], depth[lane] = settle(
                    t_next, _lane6(lane_state, lane), x0, y0, gap0, depth_m, density, c
                )
                for i in range(6):
                    lane_state[i, lane] = settled[i]
                known[lane] = True
            t[lane] = t_next
            step[lane] += 1
            looked_up[lane] = state == STATUS_MOVING and not on_bed[lane]
            if looked_up[lane]:  # the next step's tables, while the particle is at hand
                _look_up(
                    lane, lane_state, depth, known, clearance, start, tables, density, currents,
                    c,
                )  # fmt: skip
            if state != STATUS_MOVING or t_next >= c.max_time_s:
                retired += 1
                queued = _recycle_lane(
                    lane, state, t_next, queued, hi, final, status, t_rest, steps, forcing,
                    depth_m, c, root, first_index, lane_state, history, lane_forcing, t,
                    next_step_s, step, key, particle, on_bed, depth, known,
                )  # fmt: skip


@parallel_jit
def _integrate(
    state0: np.ndarray,
    forcing: np.ndarray,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    seed: int,
    first_index: int,
    trajectories: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    n_particles = state0.shape[0]
    final = state0.copy()
    status = np.zeros(n_particles, dtype=np.int8)
    t_rest = np.full(n_particles, c.max_time_s)
    steps = np.zeros(n_particles, dtype=np.int64)
    root = splitmix64(np.uint64(seed))
    for b in numba.prange((n_particles + BLOCK - 1) // BLOCK):
        _drift_block(
            b * BLOCK, min((b + 1) * BLOCK, n_particles), final, status, t_rest, steps,
            forcing, depth_m, density, currents, c, root, first_index, trajectories,
        )  # fmt: skip
    return final, status, t_rest, steps


def integrate(
    state0: np.ndarray,
    forcing: np.ndarray,
    params: DriftParams,
    seed: int,
    first_index: int = 0,
    trajectories: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Drift every particle from ``state0`` (N, 6) until it rests or time runs out.

    ``forcing`` (N, 6) holds each particle's draws (see FORCING_COLUMNS). Returns (final state
    (N, 6), status (N,) int8 indexing STATUS_NAMES, time at rest (N,) s, steps taken (N,)).
    ``trajectories`` (n_traj, n_samples, 3), NaN-filled by the caller, receives every
    ``trajectory_every``-th position of the first n_traj particles. Particle n's white noise
    depends only on (seed, first_index + n), so chunked runs give the same bits.
    """
    if trajectories is None:
        trajectories = np.empty((0, 0, 3))
    return _integrate(
        state0,
        forcing,
        params.depth_m,
        params.density_kgpm3,
        params.currents_mps,
        params.const,
        seed,
        first_index,
        trajectories,
    )
