"""The particle belief of a moving target: predict by the shared paths, update by the look.

A drifting target's particles are the Monte Carlo's, each on its own path (``drift.paths``):
horizontal positions P[k, n] at the search clock's slices t_k = k slice_s, linear between
them. The paths do not depend on the search, so a scene holds them once for all its episodes;
an episode keeps only its weights w_n (in particle order) and its mass Z.

- **Predict** is reading the paths at the look's time (the env's step: the decision's
  midpoint): a particle is where its path is.
- **Update** after a missed look is Bayes' rule with each particle's POD at its position then,
  w_n <- w_n (1 - POD_n), Z <- Z - sum w_n POD_n, the same likelihood (``sensors.point_pod``)
  the true target's detection draws from, so the belief is exact for the moving target too.

To find the particles a look can reach, each slice k indexes them by the belief cell they lie
in at t_k (``order[k]``, runs ``start[k, c]``; the last run holds those off the grid), and
``shift[k]`` bounds how far any moves until t_{k+1}: a look visits the cells within its reach
plus that shift. The belief's raster (cell masses, for the observation) holds each particle
in its cell at the slice the raster is binned at: a look takes what it found from those cells,
and when the clock enters the next slice only the particles that change cells then move
(:func:`move_raster`, from the scene's list of them); :func:`bin_raster` bins it afresh.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .sensors import SensorKernel, point_pod
from .update import MAX_POD, _settle_mass

__all__ = [
    "bin_raster",
    "look_moving",
    "move_raster",
    "path_point",
    "slice_at",
    "slice_index",
]

_MARGIN_M = 1e-6
_DIAGONAL = math.sqrt(2.0)
_jit = numba.njit(cache=True, error_model="numpy")
_inline = numba.njit(cache=True, error_model="numpy", inline="always")


@_inline
def slice_at(t_s: float, slice_s: float, n_slices: int) -> tuple[int, float]:
    """(k, f): search clock t_s lies at fraction f of slice k's way to slice k + 1."""
    u = min(max(t_s / slice_s, 0.0), n_slices - 1.0)
    k = min(int(u), n_slices - 2)
    return k, u - k


@_inline
def path_point(path_xy: np.ndarray, k: int, f: float, n: int) -> tuple[float, float]:
    """Particle n's position at fraction f between slices k and k + 1 (float64)."""
    x0, y0 = float(path_xy[k, n, 0]), float(path_xy[k, n, 1])
    return (
        x0 + f * (float(path_xy[k + 1, n, 0]) - x0),
        y0 + f * (float(path_xy[k + 1, n, 1]) - y0),
    )


def slice_index(
    path_xy: np.ndarray, origin_x: float, origin_y: float, cell_m: float, n_x: int, n_y: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Each slice's index of its particles: (order (K, N) int32, start (K, n_x n_y + 2) int32,
    shift (K,) metres, mover_start (K,) int32, movers (V, 3) int32). Cell c = i n_y + j holds
    order[k, start[k, c]:start[k, c + 1]]; cell n_x n_y the particles off the grid. shift[k]
    bounds any particle's move along x or y from t_k to t_{k+1} (0 for the last slice). The
    particles that change cells from slice k to k + 1 are movers[mover_start[k]:mover_start[k +
    1]], each (particle, cell at k, cell at k + 1). cell_shift (K, n_x n_y + 2) float32: the
    farthest any particle of a cell at slice k moves along x or y until slice k + 1."""
    n_slices, n = path_xy.shape[0], path_xy.shape[1]
    off = n_x * n_y
    cell_shift = np.zeros((n_slices, off + 2), dtype=np.float32)
    order = np.empty((n_slices, n), dtype=np.int32)
    start = np.empty((n_slices, off + 2), dtype=np.int32)
    mover_start = np.zeros(n_slices, dtype=np.int32)
    movers, previous = [], None
    for k in range(n_slices):
        i = np.floor((path_xy[k, :, 0].astype(np.float64) - origin_x) / cell_m).astype(np.int64)
        j = np.floor((path_xy[k, :, 1].astype(np.float64) - origin_y) / cell_m).astype(np.int64)
        cell = np.where((i >= 0) & (i < n_x) & (j >= 0) & (j < n_y), i * n_y + j, off)
        order[k] = np.argsort(cell, kind="stable")
        start[k] = np.concatenate(([0], np.cumsum(np.bincount(cell, minlength=off + 1))))
        if previous is not None:
            moved = np.flatnonzero(previous != cell)
            movers.append(np.stack([moved, previous[moved], cell[moved]], axis=1))
            mover_start[k] = mover_start[k - 1] + moved.size
        if k + 1 < n_slices:  # how far the cell's particles move until the next slice
            moved_m = np.abs(path_xy[k + 1] - path_xy[k]).max(axis=1)
            np.maximum.at(cell_shift[k], cell, moved_m)
        previous = cell
    shift = np.zeros(n_slices)
    if n_slices > 1 and n:
        step = np.abs(np.diff(path_xy.astype(np.float64), axis=0)).max(axis=(1, 2))
        shift[:-1] = step
    moves = np.concatenate(movers) if movers else np.zeros((0, 3), dtype=np.int64)
    return order, start, shift, mover_start, moves.astype(np.int32), cell_shift


@_inline
def _grow(changed: np.ndarray, i: int, j: int) -> None:
    changed[0], changed[1] = min(changed[0], i), max(changed[1], i)
    changed[2], changed[3] = min(changed[2], j), max(changed[3], j)


@_inline
def _visit_cell(
    weights_row: np.ndarray, raster_row: np.ndarray, path_xy: np.ndarray, order: np.ndarray,
    lo: int, hi: int, k: int, f: float, rk: int, origin_x: float, origin_y: float,
    cell_m: float, ax: float, ay: float, dx: float, dy: float, length_sq: float,
    sensor: SensorKernel, first: bool, changed: np.ndarray,
) -> float:  # fmt: skip
    """Update particles order[k, lo:hi] for the look, and the raster's cells (binned at slice
    rk) they lie in; returns the weight found."""
    found = 0.0
    n_x, n_y = raster_row.shape[0], raster_row.shape[1]
    for r in range(lo, hi):
        n = order[k, r]
        x, y = path_point(path_xy, k, f, n)
        pod = point_pod(x, y, ax, ay, dx, dy, length_sq, sensor, first)
        if pod > 0.0:
            w = weights_row[n]
            pod = min(pod, MAX_POD)
            found += w * pod
            weights_row[n] = w * (1.0 - pod)
            i = int(math.floor((float(path_xy[rk, n, 0]) - origin_x) / cell_m))
            j = int(math.floor((float(path_xy[rk, n, 1]) - origin_y) / cell_m))
            if 0 <= i < n_x and 0 <= j < n_y:
                raster_row[i, j] -= w * pod
                _grow(changed, i, j)
    return found


@_inline
def look_moving(
    weights_row: np.ndarray, mass: np.ndarray, e: int, raster_row: np.ndarray, rk: int,
    path_xy: np.ndarray, order: np.ndarray, start: np.ndarray, shift_m: float,
    cell_shift: np.ndarray, k: int, f: float, origin_x: float, origin_y: float, cell_m: float,
    ax: float, ay: float, bx: float, by: float, first: bool, sensor: SensorKernel,
    changed: np.ndarray,
) -> float:  # fmt: skip
    """Bayes' update of episode e's moving belief after a missed look a -> b at fraction f
    of slice k; returns P(detect on this look | not before) = sum_n p_n POD_n. The raster,
    binned at slice rk, loses what was found from its cells; ``changed`` (i0, i1, j0, j1)
    grows to them.
    """
    n_x, n_y = raster_row.shape[0], raster_row.shape[1]
    reach = sensor.reach_m + shift_m + _MARGIN_M
    fi0 = math.floor((min(ax, bx) - reach - origin_x) / cell_m)
    fi1 = math.floor((max(ax, bx) + reach - origin_x) / cell_m)
    fj0 = math.floor((min(ay, by) - reach - origin_y) / cell_m)
    fj1 = math.floor((max(ay, by) + reach - origin_y) / cell_m)
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    found = 0.0
    half = 0.5 * cell_m
    for i in range(max(int(fi0), 0), min(int(fi1), n_x - 1) + 1):
        for j in range(max(int(fj0), 0), min(int(fj1), n_y - 1) + 1):
            c = i * n_y + j
            if start[k, c] == start[k, c + 1]:
                continue
            # a cell whose particles cannot come within reach: its centre farther from the
            # look than the reach, half its diagonal and their move
            rx = origin_x + (i + 0.5) * cell_m - ax
            ry = origin_y + (j + 0.5) * cell_m - ay
            t = min(max((rx * dx + ry * dy) / length_sq, 0.0), 1.0) if length_sq > 0.0 else 0.0
            far = sensor.reach_m + _DIAGONAL * (half + float(cell_shift[k, c])) + _MARGIN_M
            if (rx - t * dx) ** 2 + (ry - t * dy) ** 2 > far * far:
                continue
            found += _visit_cell(
                weights_row, raster_row, path_xy, order, start[k, c], start[k, c + 1], k, f,
                rk, origin_x, origin_y, cell_m, ax, ay, dx, dy, length_sq, sensor, first,
                changed,
            )  # fmt: skip
    if fi0 < 0 or fj0 < 0 or fi1 >= n_x or fj1 >= n_y:  # the look reaches off the grid
        off = n_x * n_y
        found += _visit_cell(
            weights_row, raster_row, path_xy, order, start[k, off], start[k, off + 1], k, f,
            rk, origin_x, origin_y, cell_m, ax, ay, dx, dy, length_sq, sensor, first, changed,
        )  # fmt: skip
    return _settle_mass(weights_row, mass, e, found)


@_inline
def move_raster(
    weights_row: np.ndarray, movers: np.ndarray, mover_start: np.ndarray, k: int,
    raster_row: np.ndarray, changed: np.ndarray,
) -> None:  # fmt: skip
    """The raster binned at slice k, binned at k + 1: each particle that changes cells moves
    its weight; ``changed`` grows to the cells it touched."""
    n_y = raster_row.shape[1]
    off = raster_row.shape[0] * n_y
    for r in range(mover_start[k], mover_start[k + 1]):
        w = weights_row[movers[r, 0]]
        a, b = movers[r, 1], movers[r, 2]
        if a < off:
            raster_row[a // n_y, a % n_y] -= w
            _grow(changed, a // n_y, a % n_y)
        if b < off:
            raster_row[b // n_y, b % n_y] += w
            _grow(changed, b // n_y, b % n_y)


@_jit
def bin_raster(
    weights_row: np.ndarray, order: np.ndarray, start: np.ndarray, k: int, raster_row: np.ndarray
) -> None:
    """The raster (n_x, n_y) of cell masses with each particle in its cell at slice k."""
    n_y = raster_row.shape[1]
    for i in range(raster_row.shape[0]):
        for j in range(n_y):
            c = i * n_y + j
            total = 0.0
            for r in range(start[k, c], start[k, c + 1]):
                total += weights_row[order[k, r]]
            raster_row[i, j] = total
