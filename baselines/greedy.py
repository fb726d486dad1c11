"""Greedy belief search: head for the most probability per unit time, re-planned every step.

Read from the observation alone, so it runs on any SubSearch env. The belief is rebuilt on the
fine grid from what the observation shows: the w x w window gives the cells around the device
as they are; every other cell gets an equal share of what its coarse block holds beyond the
cells the window shows of it. (Both maps are relative to the densest block; a window cell
holding more than the densest block's mean reads as that mean, the observation's clip.) One
scale for every cell keeps the choice from flipping between a block seen whole and the same
block seen cell by cell. A cell of mass m at distance d, which the device's sweep rate W v
clears in a / (W v), is worth

    m / (d / v + a / (W v)),

the probability it yields per second of getting there and sweeping it; the time to sweep keeps
the cell under the device from being worth infinitely much. Cells within the sensor's reach are
left out: they are in view now, and a definite-range sensor looks at a cell once per pass
(``search.sensors``), so only leaving and coming back looks again. Each step the device heads
for the best cell; after a miss there the belief has moved on, and so does the device.

The best cell is found without building the fine-grid belief (a wide cloud's grid holds 10^5
cells; building it would be most of a decision's time): outside the window a block's cells all
hold one value, so none of them can be worth more than that value over the time to the block's
nearest point. Blocks are visited best bound first and the search stops at the first bound
below the best cell found; every cell that could beat it, or tie with it, is evaluated exactly
as the dense formula would, ties going to the first cell in row-major order (``np.argmax``'s).
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from .base import BaselinePolicy, SearchSetup, steer

__all__ = ["GreedyBelief"]


class GreedyBelief(BaselinePolicy):
    """Greedy one-step look-ahead on the observed belief (module docstring); no state."""

    def __init__(self, setup: SearchSetup) -> None:
        super().__init__(setup)
        g = setup.grid
        self._speed = setup.device.cruise_speed_mps
        self._cell_sweep_s = g.cell_area_m2 / (setup.device.sensor.sweep_width_m * self._speed)
        self._reach_m = setup.device.sensor.reach_m
        self._origin = np.array([g.origin_x_m, g.origin_y_m])
        centre_x, centre_y = g.centres()
        self._centre_x, self._centre_y = centre_x[None, :, None], centre_y[None, None, :]
        # each fine row / column's coarse block, and the cells of each block
        self._row_block = np.searchsorted(setup.block_x, np.arange(g.n_x), side="right") - 1
        self._col_block = np.searchsorted(setup.block_y, np.arange(g.n_y), side="right") - 1
        self._block_cells = np.outer(np.diff(setup.block_x), np.diff(setup.block_y))
        # the observation scales window cells by the mean cells per block (core.observe_rows)
        self._cells_per_block = g.n_x * g.n_y / setup.coarse_cells**2

    def belief(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        """The fine-grid belief (E, n_x, n_y) the observation shows, relative to its top block."""
        unseen, window, corner = self._observed(xy, obs)
        rows, cols, shown = self._window_cells(corner)
        env, i, j = np.nonzero(shown)
        fine = unseen[:, self._row_block][:, :, self._col_block]
        fine[env, rows[env, i, 0], cols[env, 0, j]] = window[env, i, j]
        return fine

    def _window_cells(self, corner: NDArray) -> tuple[NDArray, NDArray, NDArray]:
        """The window's fine rows (E, w, 1) and columns (E, 1, w), and which are on the grid."""
        s, w = self.setup, self.setup.window_cells
        rows = corner[:, 0, None, None] + np.arange(w)[None, :, None]
        cols = corner[:, 1, None, None] + np.arange(w)[None, None, :]
        shown = (rows >= 0) & (rows < s.grid.n_x) & (cols >= 0) & (cols < s.grid.n_y)
        return rows, cols, shown

    def _observed(self, xy: NDArray, obs: NDArray) -> tuple[NDArray, NDArray, NDArray]:
        """The observation's belief in parts: each block's value for its cells outside the
        window (E, C, C), the window's cells (E, w, w) and the window's first cell (E, 2)."""
        s = self.setup
        n, c, w = obs.shape[0], s.coarse_cells, s.window_cells
        coarse = obs[:, s.layout.coarse].reshape(n, c, c).astype(np.float64)
        window = obs[:, s.layout.window].reshape(n, w, w) / self._cells_per_block
        # the window's cells as the observation cuts them: centred on the device's cell
        corner = np.floor((xy - self._origin) / s.grid.cell_m).astype(np.int64) - w // 2
        rows, cols, shown = self._window_cells(corner)
        env, i, j = np.nonzero(shown)
        cell_i, cell_j = rows[env, i, 0], cols[env, 0, j]
        mass = window[env, i, j]
        blocks = (env, self._row_block[cell_i], self._col_block[cell_j])
        seen_mass = np.zeros_like(coarse)
        seen_cells = np.zeros_like(coarse)
        np.add.at(seen_mass, blocks, mass)
        np.add.at(seen_cells, blocks, 1.0)
        unseen = np.maximum(coarse - seen_mass, 0.0) / np.maximum(
            self._block_cells - seen_cells, 1.0
        )
        return unseen, window.astype(np.float64), corner

    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        return steer(xy, heading, self.aim(xy, obs), self.setup.device.turn_radius_min_m)

    def aim(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        """The point (E, 2), metres, each device heads for: the best cell's centre."""
        unseen, window, corner = self._observed(xy, obs)
        best_i, best_j, best_rate = _best_cells(
            unseen, window, corner, np.ascontiguousarray(xy, dtype=np.float64),
            self.setup.block_x, self.setup.block_y, self._centre_x[0, :, 0],
            self._centre_y[0, 0, :], self._reach_m, self._speed, self._cell_sweep_s,
        )  # fmt: skip
        aim = np.column_stack([self._centre_x[0, best_i, 0], self._centre_y[0, 0, best_j]])
        # an observed belief of nothing (all swept to the floor): back to the datum
        aim[best_rate <= 0.0] = self.setup.most_probable_xy
        return aim


# a bound's margin for rounding: the distances it is compared with are computed, not exact
_BOUND_SLACK = 1e-9


@numba.njit(cache=True, inline="always")
def _offer(
    i: int, j: int, centre_x: NDArray, centre_y: NDArray, x: float, y: float, mass: float,
    rates: tuple[float, float, float], best: float, best_flat: int,
) -> tuple[float, int]:  # fmt: skip
    """Cell (i, j) holding ``mass`` at the dense formula's rate, kept if it beats the best so
    far, or ties with it earlier in row-major order; rates = (reach, speed, sweep time)."""
    reach_m, speed_mps, sweep_s = rates
    d = np.hypot(centre_x[i] - x, centre_y[j] - y)
    if d > reach_m:
        rate = mass / (d / speed_mps + sweep_s)
        flat = i * centre_y.size + j
        if rate > best or (rate == best and rate > 0.0 and flat < best_flat):
            return rate, flat
    return best, best_flat


@numba.njit(cache=True)
def _best_cells(
    unseen: NDArray, window: NDArray, corner: NDArray, xy: NDArray, block_x: NDArray,
    block_y: NDArray, centre_x: NDArray, centre_y: NDArray, reach_m: float, speed_mps: float,
    sweep_s: float,
) -> tuple[NDArray, NDArray, NDArray]:  # fmt: skip
    """Each row's best cell (i, j) and its rate m / (d / v + sweep_s) over the cells farther
    than the reach; the first in row-major order among equals; rate 0 where none is worth
    anything (module docstring: the dense argmax, exactly, by branch and bound)."""
    n, c, w = unseen.shape[0], unseen.shape[1], window.shape[1]
    n_x, n_y = centre_x.size, centre_y.size
    best_i = np.zeros(n, dtype=np.int64)
    best_j = np.zeros(n, dtype=np.int64)
    best_rate = np.zeros(n)
    bounds = np.empty(c * c)
    rates = (reach_m, speed_mps, sweep_s)
    for e in range(n):
        x, y = xy[e, 0], xy[e, 1]
        r0, c0 = corner[e, 0], corner[e, 1]
        best, best_flat = 0.0, n_x * n_y
        for a in range(max(r0, 0), min(r0 + w, n_x)):
            for b in range(max(c0, 0), min(c0 + w, n_y)):
                mass = window[e, a - r0, b - c0]
                best, best_flat = _offer(
                    a, b, centre_x, centre_y, x, y, mass, rates, best, best_flat
                )
        for k in range(c * c):
            bi, bj = k // c, k % c
            lo_i, hi_i, lo_j, hi_j = block_x[bi], block_x[bi + 1], block_y[bj], block_y[bj + 1]
            bounds[k] = -1.0
            if unseen[e, bi, bj] > 0.0 and hi_i > lo_i and hi_j > lo_j:
                dx = max(centre_x[lo_i] - x, x - centre_x[hi_i - 1], 0.0)
                dy = max(centre_y[lo_j] - y, y - centre_y[hi_j - 1], 0.0)
                nearest = max(np.sqrt(dx * dx + dy * dy), reach_m) * (1.0 - _BOUND_SLACK)
                bounds[k] = unseen[e, bi, bj] / (nearest / speed_mps + sweep_s)
        for k in np.argsort(-bounds):
            if bounds[k] <= 0.0 or bounds[k] < best:
                break
            bi, bj = k // c, k % c
            mass = unseen[e, bi, bj]
            for i in range(block_x[bi], block_x[bi + 1]):
                in_rows = r0 <= i < r0 + w
                for j in range(block_y[bj], block_y[bj + 1]):
                    if not (in_rows and c0 <= j < c0 + w):  # the window's cells hold their own
                        best, best_flat = _offer(
                            i, j, centre_x, centre_y, x, y, mass, rates, best, best_flat
                        )
        if best > 0.0:
            best_i[e], best_j[e], best_rate[e] = best_flat // n_y, best_flat % n_y, best
    return best_i, best_j, best_rate
