"""The lower bounds the evaluation and the benchmark compare policies with (metres, seconds).

- :func:`stone_reference`: Stone's optimal-search bound of one device on the env's prior, on
  the mission clock: the device's deployment, then the transit at cruise speed to each cell
  (nothing is found before the sensor reaches it), then Stone's allocation of the effort
  (``search.stone``). ``subsearch evaluate`` plots its P(t); the benchmark divides each
  scenario's restricted mean time by its mean-time bound.
- :func:`fleet_bound_s`: a fleet's lower bound on the restricted mean time to find every
  target (the definition is in :mod:`.benchmark`'s docstring).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from baselines import SearchSetup
from baselines.base import search_setup
from subsearch_env.search.stone import StoneBound, stone_bound

__all__ = ["FLEET_BOUND_STEP_S", "fleet_bound_s", "stone_reference"]

FLEET_BOUND_STEP_S = 60.0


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
