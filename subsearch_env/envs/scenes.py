"""The scene table (:class:`~.types.EnvParams`): scenarios and their fleets, for the step.

A scene is one sea to search (its Monte Carlo cloud of resting positions, the belief grid and
prior over it, the clock's limits) with one fleet (each device's constants). An engine's
episodes each search one scene, drawn at reset; every scene of an engine shares the grid's
shape X x Y (the arrays are batch-first), not its origin or cell size, and the particle count
N of its cloud.

A scene's moving target (``search.target_motion: drift``) brings its particles' paths
(``drift.paths``) and each slice's index of them (``search.moving``); an engine with one moving
scene searches all its scenes so, a still one's paths standing still.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from ..config import ConfigError
from ..drift.paths import TargetPaths
from ..ocean import build_ocean
from ..scenario import Scenario
from ..search.belief import (
    BeliefConfig,
    GridSpec,
    histogram,
    particle_belief,
    rasterise,
)
from ..search.devices import DeviceSpec
from ..search.moving import slice_index
from .core import fill_coarse
from .types import Agent, Budget, EnvParams, Grid, allocate

__all__ = ["Scene", "agent_table", "build_params", "coarse_blocks"]


def agent_table(specs: Sequence[DeviceSpec], deployment_s: np.ndarray) -> np.ndarray:
    """(A, len(Agent)) the fleet's constants, each device on station after its deployment."""
    table = np.zeros((len(specs), len(Agent)))
    for a, spec in enumerate(specs):
        sensor = spec.sensor.kernel
        row = table[a]
        row[Agent.SPEED_MPS] = spec.cruise_speed_mps
        row[Agent.TURN_RATE_RPS] = math.radians(spec.turn_rate_max_dps)
        row[Agent.SWATH_WIDTH_M] = spec.sensor.swath_width_m
        row[Agent.HOURLY_COST_USD] = spec.hourly_cost_usd
        row[Agent.READY_AT_S] = deployment_s[a]
        row[Agent.LEAVES_AT_S] = deployment_s[a] + spec.endurance_s
        row[Agent.SENSOR_MODEL] = sensor.model
        row[Agent.SENSOR_REACH_M] = sensor.reach_m
        row[Agent.SENSOR_PD] = sensor.detection_probability
        row[Agent.SENSOR_HAZARD_M2] = sensor.hazard_m2
    return table


def coarse_blocks(n_cells: int, coarse_cells: int) -> np.ndarray:
    """(C + 1,) the first fine cell of each of C coarse blocks along an axis, then n_cells."""
    return np.ceil(np.arange(coarse_cells + 1) * n_cells / coarse_cells).astype(np.int64)


class Scene(NamedTuple):
    """One row of the scene table before it is laid out: a sea and the fleet that searches it."""

    scenario: Scenario
    cloud_xy: np.ndarray  # (N, 2) resting positions: the truth's and the prior's cloud
    grid: GridSpec  # the belief grid over it
    fleet: tuple[DeviceSpec, ...]  # A devices


def _still(cloud_xy: np.ndarray, slice_s: float) -> TargetPaths:
    """The paths of a cloud that does not move: two slices, both the resting positions."""
    positions = np.repeat(cloud_xy[None].astype(np.float32), 2, axis=0)
    return TargetPaths(slice_s, positions, np.zeros(cloud_xy.shape[0], dtype=np.int32))


def build_params(
    scenes: Sequence[Scene], belief: BeliefConfig, coarse_cells: int, life_support_h: float,
    paths: Sequence[TargetPaths | None] | None = None,
) -> tuple[EnvParams, np.ndarray]:  # fmt: skip
    """The scene table of ``scenes`` (all of one grid shape, cloud size and fleet size), and
    each scene's deployment times (S, A).

    ``belief.kind`` is ``grid`` or ``particles`` (resolved); a scene's prior is its own cloud.
    ``paths``: each scene's moving target's paths (particles of its cloud, in order), None for
    a still one; with any, the belief must be the particles'.
    """
    shapes = {(sc.grid.shape, sc.cloud_xy.shape, len(sc.fleet)) for sc in scenes}
    if len(shapes) != 1:
        raise ConfigError(
            "scenes: every scene of an engine needs one grid shape, cloud size and fleet size, "
            f"got {sorted(shapes)}"
        )
    particles = belief.kind == "particles"
    moving = paths is not None and any(p is not None for p in paths)
    if moving and not particles:
        raise ConfigError(
            "search.target_motion = 'drift': a moving target needs the particle belief "
            "(belief.kind: particles, or auto for a fixed scenario)"
        )
    if moving:  # a still scene among moving ones stands still on its paths
        slice_any = next(p.slice_s for p in paths if p is not None)
        paths = [p or _still(sc.cloud_xy, slice_any) for p, sc in zip(paths, scenes)]
    n_x, n_y = scenes[0].grid.shape
    split = belief.index_split
    sizes = {
        "S": len(scenes), "A": len(scenes[0].fleet), "X": n_x, "Y": n_y, "C": coarse_cells,
        "C1": coarse_cells + 1, "N": scenes[0].cloud_xy.shape[0] if particles else 1,
        "M": n_x * n_y * split * split + 1 if particles else 1,
        "T": max(p.n_slices for p in paths) if moving else 0, "G": n_x * n_y + 2,
        "V": 1,
    }  # fmt: skip
    indexes = [
        slice_index(p.positions_m, sc.grid.origin_x_m, sc.grid.origin_y_m, sc.grid.cell_m, n_x,
                    n_y)
        for p, sc in zip(paths, scenes)
    ] if moving else []  # fmt: skip
    sizes["V"] = max([1] + [len(index[4]) for index in indexes])
    params = allocate(EnvParams, sizes)
    params.block_x[:] = coarse_blocks(n_x, coarse_cells)
    params.block_y[:] = coarse_blocks(n_y, coarse_cells)
    deployment_s = np.zeros((sizes["S"], sizes["A"]))
    for s, (scenario, cloud, grid, fleet) in enumerate(scenes):
        ship_depth_m = float(build_ocean(scenario).depth_at(0.0, 0.0))
        deployment_s[s] = [d.deployment_time_s(ship_depth_m) for d in fleet]
        life_left_s = 3600.0 * life_support_h - scenario.loss.time_since_contact_s
        if life_left_s <= deployment_s[s].min():
            raise ConfigError(
                f"life_support_h = {life_support_h}: no time left to search after the "
                f"loss ({scenario.loss.time_since_contact_s:.0f} s) and deployment "
                f"({deployment_s[s].min():.0f} s)"
            )
        agent = params.agent[s]
        agent[:] = agent_table(fleet, deployment_s[s])
        start_s = float(deployment_s[s].min())  # the clock starts when one is on station
        budget = params.budget[s]
        budget[Budget.HORIZON_S] = life_left_s
        budget[Budget.START_S] = start_s
        hourly_usd = float(agent[:, Agent.HOURLY_COST_USD].sum())
        budget[Budget.INITIAL_COST_USD] = hourly_usd * start_s / 3600.0
        row = params.grid[s]
        row[Grid.ORIGIN_X_M], row[Grid.ORIGIN_Y_M] = grid.origin_x_m, grid.origin_y_m
        row[Grid.CELL_M] = grid.cell_m
        row[Grid.HALF_EXTENT_M] = 0.5 * grid.cell_m * max(grid.n_x, grid.n_y)
        if moving:
            _lay_out_paths(params, s, paths[s], indexes[s], grid, start_s)
            prior = particle_belief(cloud, grid, split, 1)
            params.points[s] = prior.points_xy
            params.index_start[s] = prior.index_start
            params.prior_particles[s] = 1.0 / cloud.shape[0]  # in particle order
        elif particles:
            prior = particle_belief(cloud, grid, split, 1)
            params.points[s] = prior.points_xy
            params.index_start[s] = prior.index_start
            params.prior_particles[s] = prior.prior
            params.prior_cells[s] = rasterise(prior)[0]
        else:
            params.prior_cells[s] = histogram(cloud, grid)
        fill_coarse(params.prior_cells, params.block_x, params.block_y, s, 0, n_x - 1, 0,
                    n_y - 1, params.prior_coarse)  # fmt: skip
    return params, deployment_s


def _lay_out_paths(
    params: EnvParams, s: int, paths: TargetPaths, index: tuple, grid: GridSpec, start_s: float
) -> None:
    """Scene s's paths, their slices' ``index`` (``search.moving.slice_index``), and its
    prior's cells binned at the start's slice; a scene of fewer slices than the table's holds
    its last one."""
    k_s, n = paths.n_slices, paths.positions_m.shape[1]
    if n != params.path_xy.shape[2]:
        raise ConfigError(f"paths: {n} particles, not the cloud's {params.path_xy.shape[2]}")
    order, start, shift, mover_start, movers, cell_shift = index
    params.path_cell_shift_m[s, :k_s], params.path_cell_shift_m[s, k_s:] = cell_shift, 0.0
    params.path_mover_start[s, :k_s], params.path_mover_start[s, k_s:] = mover_start, len(movers)
    params.path_movers[s, : len(movers)] = movers
    params.path_xy[s, :k_s] = paths.positions_m
    params.path_xy[s, k_s:] = paths.positions_m[-1]
    params.path_order[s, :k_s], params.path_order[s, k_s:] = order, order[-1]
    params.path_start[s, :k_s], params.path_start[s, k_s:] = start, start[-1]
    params.path_shift_m[s, :k_s], params.path_shift_m[s, k_s:] = shift, 0.0
    params.budget[s, Budget.SLICE_S] = paths.slice_s
    n_slices = params.path_xy.shape[1]
    k0 = min(int(min(max(start_s / paths.slice_s, 0.0), n_slices - 1.0)), n_slices - 2)
    counts = np.diff(params.path_start[s, k0])[: grid.n_x * grid.n_y]
    params.prior_cells[s] = (counts / n).reshape(grid.shape)
