"""The lower bounds the evaluation and the benchmark compare policies with (metres, seconds).

- :func:`stone_reference`: Stone's optimal-search bound of one device on the env's prior, on
  the mission clock: the device's deployment, then the transit at cruise speed to each cell
  (nothing is found before the sensor reaches it), then Stone's allocation of the effort
  (``search.stone``). ``subsearch evaluate`` plots its P(t); the benchmark divides each
  scenario's restricted mean time by its mean-time bound. For a moving target
  (``search.target_motion: drift``) it is :func:`brown_reference` instead.
- :func:`brown_reference`: Brown's moving-target bound (``search.brown``) on the grid, from the
  belief's particle paths, exponential detection with the sensor's effective sweep width,
  effort in each cell from the device's deployment and transit to it, as Stone's. Like
  Stone's, it is an optimum over effort allocations that ignores the path: no search can
  beat it.
- :func:`fleet_bound_s`: a fleet's lower bound on the restricted mean time to find every
  target (the definition is in :mod:`.benchmark`'s docstring).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from baselines import SearchSetup
from baselines.base import search_setup
from subsearch_env.search.brown import brown_bound
from subsearch_env.search.stone import StoneBound, stone_bound

__all__ = ["FLEET_BOUND_STEP_S", "brown_reference", "fleet_bound_s", "stone_reference"]

FLEET_BOUND_STEP_S = 60.0
# the times Brown's bound is optimised for: the transit, then BROWN_HORIZONS more up to the
# horizon, closer together early, where POS* rises fastest and the step sum loses most
BROWN_HORIZONS = 24
BROWN_PARTICLES = 2000  # paths the bound is computed on: every k-th particle


def _cell_distances_m(setup: SearchSetup) -> NDArray[np.float64]:
    """From the host ship (the origin) to the nearest point of each grid cell (n_x, n_y), m."""
    g = setup.grid
    low_x = g.origin_x_m + g.cell_m * np.arange(g.n_x)[:, None]
    low_y = g.origin_y_m + g.cell_m * np.arange(g.n_y)[None, :]
    dx = np.maximum(np.maximum(low_x, -(low_x + g.cell_m)), 0.0)
    dy = np.maximum(np.maximum(low_y, -(low_y + g.cell_m)), 0.0)
    return np.hypot(dx, dy)


def stone_reference(setup: SearchSetup, times_s: NDArray[np.float64]) -> StoneBound:
    """Stone's bound of the env's prior and device on the mission clock (module docstring).

    A randomised scenario's episodes each draw a variant, which the env shows the searcher: the
    bound is then the mean of the variants' bounds (P*, mean time), its transit the earliest.
    """
    if setup.paths is not None:
        return brown_reference(setup, times_s)
    sensor = setup.device.sensor
    speed = setup.device.cruise_speed_mps
    clock = np.minimum(times_s, setup.horizon_s)
    # a definite-range sensor: its swath with p_d per pass; otherwise the exponential law
    definite = sensor.model == "definite_range"
    width_m = sensor.swath_width_m if definite else sensor.sweep_width_m
    detection = "definite" if definite else "exponential"
    extra = {"pass_probability": sensor.detection_probability} if definite else {}
    reached_s = (
        setup.deployment_s + np.maximum(_cell_distances_m(setup) - sensor.reach_m, 0.0) / speed
    )
    bounds = []
    for prior in setup.priors:
        transit_s = reached_s if definite else float(reached_s[prior > 0.0].min())
        bound = stone_bound(
            prior, setup.grid.cell_area_m2, width_m, speed, clock, detection, transit_s, **extra
        )
        bounds.append(bound)
    return StoneBound(
        times_s=clock,
        pos=np.mean([b.pos for b in bounds], axis=0),
        mean_time_lower_bound_s=float(np.mean([b.mean_time_lower_bound_s for b in bounds])),
        transit_s=min(b.transit_s for b in bounds),
    )


def brown_reference(setup: SearchSetup, times_s: NDArray[np.float64]) -> StoneBound:
    """Brown's bound of the env's moving target and device on the mission clock (module
    docstring), as a :class:`StoneBound`: POS* at ``times_s`` (interpolated between the
    horizons it is optimised for, each taking the value of the next: still an upper bound) and
    the mean-time bound of those horizons' step sum, a lower bound."""
    paths, g, sensor = setup.paths, setup.grid, setup.device.sensor
    speed = setup.device.cruise_speed_mps
    clock = np.minimum(times_s, setup.horizon_s)
    every = max(1, paths.positions_m.shape[1] // BROWN_PARTICLES)
    xy = paths.positions_m[:, ::every].astype(np.float64)
    i = np.floor((xy[..., 0] - g.origin_x_m) / g.cell_m).astype(np.int64)
    j = np.floor((xy[..., 1] - g.origin_y_m) / g.cell_m).astype(np.int64)
    inside = (i >= 0) & (i < g.n_x) & (j >= 0) & (j < g.n_y)
    cells = np.where(inside, i * g.n_y + j, g.n_x * g.n_y)
    visited = np.zeros(g.n_x * g.n_y + 1, dtype=bool)
    visited[cells.ravel()] = True
    gap_m = np.maximum(_cell_distances_m(setup) - sensor.reach_m, 0.0)
    reach_s = setup.deployment_s + gap_m / speed
    transit_s = float(reach_s.ravel()[visited[:-1]].min()) if visited[:-1].any() else np.inf
    start_s = min(transit_s, setup.horizon_s)
    spread = (np.arange(1, BROWN_HORIZONS + 1) / BROWN_HORIZONS) ** 2
    horizons = np.concatenate(([0.0, start_s], start_s + (setup.horizon_s - start_s) * spread))
    weights = np.full(cells.shape[1], 1.0 / cells.shape[1])
    bound = brown_bound(
        cells, weights, g.n_x * g.n_y, paths.slice_s, g.cell_area_m2, sensor.sweep_width_m,
        speed, horizons, start_s, reach_s=reach_s, tolerance=1e-4,
        max_sweeps=40,
    )  # fmt: skip
    at = np.minimum(np.searchsorted(horizons, clock, side="left"), horizons.size - 1)
    return StoneBound(
        times_s=clock,
        pos=bound.pos[at],
        mean_time_lower_bound_s=bound.mean_time_lower_bound_s,
        transit_s=bound.transit_s,
    )


def fleet_bound_s(env: Any) -> float:
    """The fleet's lower bound on the restricted mean time to find every target, seconds
    (module docstring); its horizon the latest device's."""
    engine = env.engine
    setups = [search_setup(engine, agent=a) for a in range(engine.n_agents)]
    horizon_s = max(s.horizon_s for s in setups)
    ends_s = np.append(np.arange(FLEET_BOUND_STEP_S, horizon_s, FLEET_BOUND_STEP_S), horizon_s)
    pos = sum(stone_reference(s, ends_s).pos for s in setups)
    chance = np.minimum(engine.n_targets * pos, 1.0)  # at each step's right end
    return float(np.sum(np.diff(ends_s, prepend=0.0) * (1.0 - chance)))
