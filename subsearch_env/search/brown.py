"""Brown's bound: the most probability any search can gather of a moving target by time t.

Brown (1980), "Optimal search for a moving target in discrete time and space", Operations
Research 28(6): the target moves along one of N paths (here the belief's particles, weight
w_n, in cell j_k(n) during time step k), effort is the exponential detection function's
coverage c_k(j) (track length in cell j during step k times the sweep width W, over the cell's
area a), and a step's coverage sums to at most B_k = W v (its time on station) / a. The chance
of missing path n is exp(-sum_k c_k(j_k(n))), and

    POS*(T) = max over c of 1 - sum_n w_n exp(-sum_{k < T} c_k(j_k(n))).

The objective is concave, so Brown's forward-and-backward sweeps reach its optimum: holding
every other step's coverage, step k's best is Stone's stationary allocation (water-filling,
c = ln(g / mu) where g > mu) on g_k(j), the mass in cell j at step k of the paths that every
other step missed. The sweeps stop at a Frank-Wolfe duality gap: for this concave objective
over a product of simplices, POS* <= POS(c) + sum_k B_k max_j d POS / d c_k(j) - grad . c,
which is what :func:`brown_bound` returns, an upper bound however few sweeps were taken.

Like Stone's bound (``stone``) it is an optimum over effort allocations that ignores the
searcher's path: effort may jump between cells from one step to the next, so no real path can
beat it. With a still target it is Stone's exponential bound (``tests/test_moving_bound.py``).
Reachability: a cell may take effort only once the searcher can be there (``reach_s``, e.g.
its launch and the run from the host ship): each step's allocation is then over the cells
reachable by its end, which any path's looks are too, so the bound holds and is tighter than
one start for every cell. Only the cells some path visits are kept (the rest never hold mass).

The mean time to find is bounded below by sum_i (t_{i+1} - t_i) (1 - POS*(t_{i+1})) over the
evaluation times: POS* cannot fall, so it is at most its value at the interval's end.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["BrownBound", "brown_bound", "waterfill"]


@dataclass(frozen=True, eq=False)
class BrownBound:
    """POS*(t) at the evaluation times and the lower bound on mean time-to-find it implies."""

    times_s: NDArray[np.float64]
    pos: NDArray[np.float64]  # upper bounds on any search's POS by each time
    mean_time_lower_bound_s: float
    transit_s: float
    sweeps: int  # forward-and-backward sweeps taken (all horizons)


def waterfill(mass: NDArray[np.float64], budget: float) -> NDArray[np.float64]:
    """Stone's exponential allocation: c_j = max(0, ln(m_j / mu)), sum c_j = budget."""
    out = np.zeros_like(mass)
    held = np.flatnonzero(mass > 0.0)  # only cells holding mass can take effort
    if budget <= 0.0 or held.size == 0:
        return out
    order = held[np.argsort(-mass[held])]
    top = mass[order]
    logs = np.log(top)
    sums = np.cumsum(logs)
    k = np.arange(1, top.size + 1)
    log_mu = (sums - budget) / k
    # k cells take effort while the k-th is above the level they set
    valid = logs > log_mu
    count = int(np.flatnonzero(valid)[-1]) + 1
    out[order[:count]] = logs[:count] - log_mu[count - 1]
    return out


def _optimum(
    local: list[NDArray[np.int64]], w: NDArray[np.float64], budgets: NDArray[np.float64],
    open_: list[NDArray[np.bool_]], c: list[NDArray[np.float64]], tolerance: float,
    max_sweeps: int,
) -> tuple[float, list[NDArray[np.float64]], int]:  # fmt: skip
    """Brown's sweeps over steps 0..m-1. Step k's cells are its own (the cells its paths lie
    in): local[k] (N,) each path's among them, open_[k] those it may search, c[k] their
    coverage (a warm start, changed in place). Returns (an upper bound on POS*, c, sweeps)."""
    m = len(local)
    survive = np.exp(-sum(c[k][local[k]] for k in range(m)))  # each path's chance of a miss
    bound = 1.0
    for sweep in range(1, max_sweeps + 1):
        for k in (*range(m), *range(m - 1, -1, -1)):
            others = survive * np.exp(c[k][local[k]])
            mass = np.bincount(local[k], w * others, c[k].size) * open_[k]
            c[k] = waterfill(mass, budgets[k])
            survive = others * np.exp(-c[k][local[k]])
        pos = 1.0 - float(w @ survive)
        # the duality gap: d POS / d c_k(j) is the mass missed so far in cell j at step k
        gap = 0.0
        for k in range(m):
            grad = np.bincount(local[k], w * survive, c[k].size) * open_[k]
            gap += budgets[k] * grad.max(initial=0.0) - float(grad @ c[k])
        bound = min(1.0, pos + max(gap, 0.0))
        if bound - pos <= tolerance:
            return bound, c, sweep
    return bound, c, max_sweeps


def brown_bound(
    path_cells: ArrayLike,
    weights: ArrayLike,
    n_cells: int,
    slice_s: float,
    cell_area_m2: float,
    sweep_width_m: float,
    speed_mps: float,
    times_s: ArrayLike,
    transit_s: float = 0.0,
    *,
    reach_s: ArrayLike | None = None,
    tolerance: float = 1e-5,
    max_sweeps: int = 200,
) -> BrownBound:
    """POS*(t) of a target on N paths (module docstring) at ``times_s`` of the mission clock.

    ``path_cells`` (K, N): each path's cell (0 .. n_cells - 1; n_cells or more: off the grid,
    where no effort goes) during step k = [k slice_s, (k + 1) slice_s); the last row holds for
    all later steps. ``weights`` (N,) sum to 1. Effort starts at ``transit_s``; ``reach_s``
    (n_cells,): when each cell can first be searched (None: at ``transit_s``).
    """
    cells = np.asarray(path_cells, dtype=np.int64)
    w = np.asarray(weights, dtype=np.float64)
    times = np.asarray(times_s, dtype=np.float64)
    if cells.ndim != 2 or cells.shape[1] != w.size or w.size == 0:
        raise ValueError(f"path_cells: must be (K, {w.size}), got {cells.shape}")
    if not (slice_s > 0.0 and cell_area_m2 > 0.0 and sweep_width_m > 0.0 and speed_mps > 0.0):
        raise ValueError("slice_s, cell_area_m2, sweep_width_m and speed_mps: must be > 0")
    if times.ndim != 1 or times.size == 0 or (np.diff(times) < 0.0).any():
        raise ValueError("times_s: must be a non-empty, non-decreasing 1-d array")
    cells = np.where((cells < 0) | (cells >= n_cells), n_cells, cells)
    reach = np.full(n_cells, float(transit_s))
    if reach_s is not None:
        reach = np.maximum(reach, np.asarray(reach_s, dtype=np.float64).ravel())
    # each step's own cells: those its paths lie in (off the grid: never searched)
    local, held = [], []
    for row in cells:
        kept, inverse = np.unique(row, return_inverse=True)
        local.append(inverse.ravel())
        held.append(kept)
    rate = sweep_width_m * speed_mps / cell_area_m2  # coverage a second on station
    pos = np.zeros(times.size)
    c: list[NDArray[np.float64]] = []
    sweeps = 0
    for i, t in enumerate(times):
        m = int(np.ceil(t / slice_s))
        if t <= transit_s or m == 0:
            continue
        starts = np.arange(m) * slice_s
        budgets = rate * np.clip(np.minimum(starts + slice_s, t) - np.maximum(starts, transit_s),
                                 0.0, None)  # fmt: skip
        rows = np.minimum(np.arange(m), cells.shape[0] - 1)
        ends = np.minimum(starts + slice_s, t)
        open_ = [
            (held[r] < n_cells) & (reach[np.minimum(held[r], n_cells - 1)] <= end)
            for r, end in zip(rows, ends)
        ]
        # the last horizon's optimum: a warm start
        warm = [c[k] * open_[k] if k < len(c) else np.zeros(held[r].size)
                for k, r in enumerate(rows)]  # fmt: skip
        pos[i], c, taken = _optimum(
            [local[r] for r in rows], w, budgets, open_, warm, tolerance, max_sweeps
        )
        sweeps += taken
    pos = np.maximum.accumulate(pos)
    widths = np.diff(times, prepend=0.0)
    return BrownBound(
        times_s=times,
        pos=pos,
        mean_time_lower_bound_s=float(np.sum(widths * (1.0 - pos))),
        transit_s=float(transit_s),
        sweeps=sweeps,
    )
