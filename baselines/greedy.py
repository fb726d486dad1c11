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
"""

from __future__ import annotations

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
        s = self.setup
        n, c, w = obs.shape[0], s.coarse_cells, s.window_cells
        coarse = obs[:, s.layout.coarse].reshape(n, c, c).astype(np.float64)
        window = obs[:, s.layout.window].reshape(n, w, w) / self._cells_per_block
        # the window's cells as the observation cuts them: centred on the device's cell
        corner = np.floor((xy - self._origin) / s.grid.cell_m).astype(np.int64) - w // 2
        rows = corner[:, 0, None, None] + np.arange(w)[None, :, None]
        cols = corner[:, 1, None, None] + np.arange(w)[None, None, :]
        shown = (rows >= 0) & (rows < s.grid.n_x) & (cols >= 0) & (cols < s.grid.n_y)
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
        fine = unseen[:, self._row_block][:, :, self._col_block]
        fine[env, cell_i, cell_j] = mass
        return fine

    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        return steer(xy, heading, self.aim(xy, obs), self.setup.device.turn_radius_min_m)

    def aim(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        """The point (E, 2), metres, each device heads for: the best cell's centre."""
        belief = self.belief(xy, obs)
        dx = self._centre_x - xy[:, 0, None, None]
        dy = self._centre_y - xy[:, 1, None, None]
        distance = np.hypot(dx, dy)
        rate = np.where(distance > self._reach_m, belief, 0.0) / (
            distance / self._speed + self._cell_sweep_s
        )
        flat = rate.reshape(xy.shape[0], -1)
        best = np.argmax(flat, axis=1)
        i, j = np.unravel_index(best, rate.shape[1:])
        aim = np.column_stack([self._centre_x[0, i, 0], self._centre_y[0, 0, j]])
        # an observed belief of nothing (all swept to the floor): back to the datum
        nothing = flat[np.arange(best.size), best] <= 0.0
        aim[nothing] = self.setup.most_probable_xy
        return aim
