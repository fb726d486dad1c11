"""The looks of the env's step: Bayes' update of an episode's belief after a missed look.

A look sweeps the sensor along a straight run from (x0, y0) to (x1, y1). The frozen target's
belief is updated at the particles' resting places (``search.update``), a moving target's at
their places on the decision's path slice (``search.moving``); either way the episode's
probability of success grows by the mass the look removed. Inlined into the step
(:mod:`.core`), which owns the loop over episodes, devices and legs.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..search.moving import look_moving
from ..search.sensors import SensorKernel
from ..search.update import update_grid_row, update_particle_row
from .types import Agent, Clock, Grid, KernelParams

__all__ = ["look", "look_drifting", "look_run", "sensor_of"]


@numba.njit(cache=True, inline="always")
def sensor_of(agent: np.ndarray, a: int) -> SensorKernel:
    return SensorKernel(
        int(agent[a, Agent.SENSOR_MODEL]), agent[a, Agent.SENSOR_REACH_M],
        agent[a, Agent.SENSOR_PD], agent[a, Agent.SENSOR_HAZARD_M2],
    )  # fmt: skip


@numba.njit(cache=True, inline="always")
def look(
    e: int, x0: float, y0: float, x1: float, y1: float, first: bool, sensor: SensorKernel,
    clock: np.ndarray, particle_weights: np.ndarray, mass: np.ndarray, points: np.ndarray,
    index_start: np.ndarray, raster: np.ndarray, grid: np.ndarray, p: KernelParams,
    scratch: np.ndarray, changed: np.ndarray,
) -> None:  # fmt: skip
    """Bayes' update of episode e's belief after a missed look along (x0, y0) -> (x1, y1), and
    its probability of success so far; ``changed`` (i0, i1, j0, j1) grows to the cells whose
    mass the look changed. ``points``, ``index_start`` and ``grid`` are the episode's scene's."""
    n_x, n_y = raster.shape[1], raster.shape[2]
    gx0, gy0, cell_m = grid[Grid.ORIGIN_X_M], grid[Grid.ORIGIN_Y_M], grid[Grid.CELL_M]
    reach = sensor.reach_m
    # the cells within reach of the look, unclipped
    li0 = int(math.floor((min(x0, x1) - reach - gx0) / cell_m))
    li1 = int(math.floor((max(x0, x1) + reach - gx0) / cell_m))
    lj0 = int(math.floor((min(y0, y1) - reach - gy0) / cell_m))
    lj1 = int(math.floor((max(y0, y1) + reach - gy0) / cell_m))
    if li1 < 0 or li0 >= n_x or lj1 < 0 or lj0 >= n_y:
        return  # off the grid (in transit): the belief has no mass there
    if p.particles:
        looked = update_particle_row(
            particle_weights[e], mass, e, raster[e], points, index_start, p.index_split, gx0,
            gy0, cell_m, n_y, x0, y0, x1, y1, first, sensor, scratch,
        )  # fmt: skip
    else:  # a grid belief's raster is its weights
        looked = update_grid_row(
            raster[e], mass, e, gx0, gy0, cell_m, p.subsamples, x0, y0, x1, y1, first, sensor
        )
    clock[e, Clock.POS] += (1.0 - clock[e, Clock.POS]) * looked
    if looked > 0.0:
        changed[0], changed[1] = min(changed[0], li0), max(changed[1], li1)
        changed[2], changed[3] = min(changed[2], lj0), max(changed[3], lj1)


@numba.njit(cache=True, inline="always")
def look_drifting(
    e: int, x0: float, y0: float, x1: float, y1: float, first: bool, sensor: SensorKernel,
    k: int, f: float, clock: np.ndarray, particle_weights: np.ndarray, mass: np.ndarray,
    raster: np.ndarray, raster_slice: np.ndarray, grid: np.ndarray, path_xy: np.ndarray,
    path_order: np.ndarray, path_start: np.ndarray, path_shift: np.ndarray,
    cell_shift: np.ndarray, changed: np.ndarray,
) -> None:  # fmt: skip
    """``look`` for a moving target's belief, its particles at fraction f of slice k."""
    gx0, gy0, cell_m = grid[Grid.ORIGIN_X_M], grid[Grid.ORIGIN_Y_M], grid[Grid.CELL_M]
    looked = look_moving(
        particle_weights[e], mass, e, raster[e], raster_slice[e], path_xy, path_order,
        path_start, path_shift[k], cell_shift, k, f, gx0, gy0, cell_m, x0, y0, x1, y1, first,
        sensor, changed,
    )  # fmt: skip
    clock[e, Clock.POS] += (1.0 - clock[e, Clock.POS]) * looked


@numba.njit(cache=True, inline="always")
def look_run(
    e: int, run_a: np.ndarray, first: bool, sensor: SensorKernel, clock: np.ndarray,
    particle_weights: np.ndarray, mass: np.ndarray, raster: np.ndarray, grid: np.ndarray,
    p: KernelParams, points: np.ndarray, index_start: np.ndarray, scratch: np.ndarray, k: int,
    f: float, raster_slice: np.ndarray, path_xy: np.ndarray, path_order: np.ndarray,
    path_start: np.ndarray, path_shift: np.ndarray, cell_shift: np.ndarray,
    changed: np.ndarray,
) -> None:  # fmt: skip
    """The look of a straight run that has ended (``run_a``: x0, y0, x1, y1): at the
    particles' places at fraction f of slice k for a moving target, at rest otherwise."""
    if p.moving:
        look_drifting(e, run_a[0], run_a[1], run_a[2], run_a[3], first, sensor, k, f, clock,
                       particle_weights, mass, raster, raster_slice, grid, path_xy, path_order,
                       path_start, path_shift, cell_shift, changed)  # fmt: skip
    else:
        look(e, run_a[0], run_a[1], run_a[2], run_a[3], first, sensor, clock, particle_weights,
              mass, points, index_start, raster, grid, p, scratch, changed)  # fmt: skip
