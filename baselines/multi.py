"""Fleet versions of the baselines for multi_search_v0.

Each device gets its share of one pattern and flies it with the single-device waypoint
follower (:class:`~.waypoints.PatternPolicy`), through SB3's ``predict`` per agent:

- ``circular_rings``: the paper's circular search (§5.3.2, §7.4.2) split into rings. The
  search circle (diameter d_max, eq 14, centre O) is cut into concentric annuli, one per
  device, their areas in proportion to the devices' sweep rates W v (W = 2 h tan(theta), the
  swath; v the cruise speed), so that all finish together; the device on station first takes
  the central disc. Each flies rings outward through its annulus, spread evenly at most its
  own W apart (so no ring reaches into a neighbour's annulus), each starting on the line from
  O toward the most probable position, as the single-device search does.
- ``parallel_sweep_strips``: IAMSAR's parallel sweep split into strips. The rectangle of the
  principal frame that holds ``COVERAGE`` of the cloud along each axis (shrunk, keeping its
  shape, to what the fleet can sweep before its devices are spent) is cut across its minor
  axis into strips, one per device, their widths in proportion to the sweep rates W v
  (W = p_d 2 h tan(theta), the sweep width); each device sweeps its strip with legs along the
  major axis, W apart, from the strip's corner nearest the host ship.
- ``planner_partition``: the receding-horizon planner on each device's share of the cloud,
  slabs across its major axis in proportion to the sweep rates (:mod:`.fleet_planner`).

:func:`make_team` gives one policy per agent; ``agents.runner.run_episodes`` scores a team.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from subsearch_env.config import ConfigError
from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.multi_env import MultiSearchEnv

from .base import BaselinePolicy, Policy, search_setup
from .circular import search_circle
from .fleet_planner import planner_partition
from .iamsar import COVERAGE
from .waypoints import PatternPolicy, WaypointPath

__all__ = [
    "MULTI_BASELINES",
    "OwnObservation",
    "circular_rings",
    "make_team",
    "parallel_sweep_strips",
]

_MIN_CHORDS = 16  # per ring, however small (as the single-device circular search)


class OwnObservation:
    """A single-device policy driven in the multi env: it is given the agent's own part of the
    observation (the teammates' positions, which come last, are cut off)."""

    def __init__(self, policy: BaselinePolicy) -> None:
        self.policy = policy

    def predict(
        self,
        observation: ArrayLike,
        state: Any = None,
        episode_start: ArrayLike | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], Any]:
        own = np.asarray(observation)[..., : self.policy.setup.obs_size]
        return self.policy.predict(own, state, episode_start, deterministic)


def _shares(rates: NDArray[np.float64]) -> NDArray[np.float64]:
    return rates / rates.sum()


def circular_rings(engine: SearchEngine) -> list[PatternPolicy]:
    """The circular search split into one annulus per device (see the module docstring)."""
    setups = [search_setup(engine, agent=a) for a in range(engine.n_agents)]
    centre, d_max = search_circle(setups[0].cloud_xy)
    swaths = np.array([s.device.sensor.swath_width_m for s in setups])
    speeds = np.array([s.device.cruise_speed_mps for s in setups])
    offset = setups[0].most_probable_xy - centre
    norm = math.hypot(*offset)
    # a cloud whose mode sits on O has no most probable side: start north of O
    outward = offset / norm if norm > 1e-9 else np.array([1.0, 0.0])
    phase = math.atan2(outward[1], outward[0])
    order = np.argsort([s.deployment_s for s in setups], kind="stable")
    # annulus areas pi (r_out^2 - r_in^2) in proportion to the sweep rates
    outer_sq = np.cumsum(_shares(swaths * speeds)[order]) * (0.5 * d_max) ** 2
    inner = np.sqrt(np.concatenate(([0.0], outer_sq[:-1])))
    policies: dict[int, PatternPolicy] = {}
    for a, r_in, r_out in zip(order.tolist(), inner, np.sqrt(outer_sq)):
        swath = swaths[a]
        chord_m = 0.25 * min(swath, setups[a].step_m)
        rings = max(1, math.ceil((r_out - r_in) / swath))
        waypoints = []
        for ring in range(1, rings + 1):
            # spread evenly, at most W apart: the rings keep to the annulus and cover it
            radius = r_in + (ring - 0.5) * (r_out - r_in) / rings
            chords = max(_MIN_CHORDS, math.ceil(2.0 * math.pi * radius / chord_m))
            angles = phase + 2.0 * math.pi * np.arange(chords + 1) / chords
            waypoints.append(centre + radius * np.column_stack([np.cos(angles), np.sin(angles)]))
        policies[a] = PatternPolicy(setups[a], WaypointPath(np.concatenate(waypoints)))
    return [policies[a] for a in range(len(setups))]


def parallel_sweep_strips(engine: SearchEngine) -> list[PatternPolicy]:
    """The parallel sweep split into one strip per device (see the module docstring)."""
    setups = [search_setup(engine, agent=a) for a in range(engine.n_agents)]
    spacings = np.array([s.device.sensor.sweep_width_m for s in setups])
    speeds = np.array([s.device.cruise_speed_mps for s in setups])
    frame = np.stack(setups[0].principal_axes)  # rows: major, minor
    along = setups[0].cloud_xy @ frame.T
    tail = 0.5 * (1.0 - COVERAGE)
    low, high = np.quantile(along, [tail, 1.0 - tail], axis=0)
    centre = along.mean(axis=0)
    trip_m = float(np.linalg.norm(centre))
    # the fleet's effort after the trip to the cloud, as area swept at coverage factor 1
    effort_m2 = sum(
        w * v * max(s.horizon_s - s.deployment_s - trip_m / v, 0.0)
        for w, v, s in zip(spacings, speeds, setups)
    )
    sides = np.maximum(high - low, spacings.max())
    shrink = min(1.0, math.sqrt(effort_m2 / float(np.prod(sides))))
    if shrink < 1.0:
        sides = shrink * sides
        low = np.clip(centre - 0.5 * sides, low, high - sides)
    widths = _shares(spacings * speeds) * sides[1]
    edges = low[1] + np.concatenate(([0.0], np.cumsum(widths)))
    policies = []
    for a, setup in enumerate(setups):
        strip_low = np.array([low[0], edges[a]])
        strip_sides = np.array([sides[0], widths[a]])
        route = _boustrophedon(strip_low, strip_sides, spacings[a])
        # of its four mirror images in the strip, start from the corner nearest the ship
        mirrored = 2.0 * strip_low + strip_sides - route
        options = [np.where(flip, mirrored, route) for flip in ((0, 0), (1, 0), (0, 1), (1, 1))]
        best = min(options, key=lambda r: float(np.linalg.norm(r[0] @ frame)))
        policies.append(PatternPolicy(setup, WaypointPath(best @ frame)))
    return policies


def _boustrophedon(low: NDArray, sides: NDArray, spacing: float) -> NDArray[np.float64]:
    """Legs along axis 0 of the box [low, low + sides], spread evenly across axis 1 at most
    ``spacing`` apart (so neighbouring strips neither overlap nor leave a gap)."""
    tracks = max(1, math.ceil(sides[1] / spacing))
    cross = low[1] + sides[1] * (np.arange(tracks) + 0.5) / tracks
    ends = np.array([low[0], low[0] + sides[0]])
    return np.concatenate(
        [np.column_stack([ends[:: 1 - 2 * (k % 2)], [c, c]]) for k, c in enumerate(cross)]
    )


# name -> the fleet's policies, one per device in fleet order
MULTI_BASELINES: dict[str, Callable[[SearchEngine], Sequence[BaselinePolicy]]] = {
    "circular_rings": circular_rings,
    "parallel_sweep_strips": parallel_sweep_strips,
    "planner_partition": planner_partition,
}


def make_team(name: str, env: MultiSearchEnv) -> dict[str, Policy]:
    """The fleet baseline ``name`` for a multi_search_v0 env: one policy per possible agent."""
    factory = MULTI_BASELINES.get(name)
    if factory is None:
        raise ConfigError(
            f"policy {name!r}: unknown fleet baseline (allowed: {', '.join(MULTI_BASELINES)})"
        )
    policies = factory(env.engine)
    return {agent: OwnObservation(p) for agent, p in zip(env.possible_agents, policies)}
