"""The fleet's receding-horizon planner for multi_search_v0: the belief split among the devices.

``planner_partition``: each device flies the single-device planner (:mod:`.planner`) on its
own share of the cloud, so that the fleet spreads out instead of every device chasing the same
densest cells.

- Shares. The cloud's particles are sorted along its principal major axis and cut into
  contiguous slabs, one per device, each holding a share of the particles (of the prior's mass:
  they weigh alike) in proportion to the device's sweep rate W v (W = p_d 2 h tan(theta), the
  sweep width; v the cruise speed), to the nearest particle and at least one, so that the
  devices find mass at about the same pace. A drift cloud is long and narrow, so slabs across
  its major axis are compact, and disjoint by construction; a cut by quantile is exact and
  needs no iteration (a mass-balanced k-means would be neither).
- Which slab is whose. Of the A! orders of the devices along the axis, the one of least
  sum_a m_a (t_a + d_a / v_a): m_a the device's share, t_a when it is on station, d_a the
  distance from the host ship to its slab's centre of mass. That is the expected time at which
  the device whose share holds the target first reaches it, so a slow device takes a slab
  near the ship and a fast one a far one. Ties (alike devices) keep the first order tried,
  fleet order; a fleet of more than 6 devices skips the search and takes its slabs in the
  order the devices come on station, from the host ship's end of the axis.
- Each device's planner keeps the setup of its own device (:func:`~.base.search_setup`) with
  the prior cut to its share: the share's particles and their histogram on the same grid (the
  share lies on it). It replans on the looks along its own path only: the teammates sweep
  other shares. A randomised scenario's variants are each cut so (each episode searches one
  variant's cloud); the planner still tells the episode's variant from the observation's
  coarse map, which shows the whole prior, against the whole variants' maps.
- Leaving a share. The planner's belief on a share swept nearly bare rests on a few
  particles, and a plan then often "finds" mass that the looks miss (the plan tests planning
  cells' centres, the looks the particles), so the device would sweep the same lanes for
  ever. It leaves its share, for the rest of the episode, for :class:`~.greedy.GreedyBelief`
  on the team's belief (the observation's maps, every device's looks fused) once its share is
  spent: the mass there that its looks missed is under half the rest of the prior's that the
  team missed (the observation's probability of success), or under 1e-3 (its belief
  renormalised), or an hour has found under 1 % of it after its first find. So a device
  ahead of the others helps them, and none is idle.
- Several targets: the episode ends when every one is found; each device keeps searching its
  share after a find (its belief does not know that a target was found).

Deterministic: the cut, the order and the planners use no random numbers. With one device the
share is the whole cloud, in its order: the single-device planner's search.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from enum import IntEnum

import numpy as np
from numpy.typing import NDArray

from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.types import Own
from subsearch_env.search.belief import histogram

from .base import SearchSetup, search_setup
from .greedy import GreedyBelief
from .planner import RecedingHorizonPlanner, _Col

__all__ = ["SharePlanner", "cloud_shares", "planner_partition", "share_setups"]

_MAX_ORDERED = 6  # devices at most whose order along the axis is searched (6! = 720 orders)
_AHEAD = 0.5  # a device leaves its share when what it missed there is under this of the rest's
_STALL_S = 3600.0  # or when this long has found under _PROGRESS of what it missed there
_PROGRESS = 0.01


def _major_axis(cloud_xy: NDArray[np.float64]) -> NDArray[np.float64]:
    """The cloud's principal major axis (as :attr:`.base.SearchSetup.principal_axes`)."""
    _, vectors = np.linalg.eigh(np.cov(cloud_xy.T))
    major = vectors[:, 1]
    if major[0] < 0.0 or (major[0] == 0.0 and major[1] < 0.0):
        major = -major
    return major


def _cuts(fractions: NDArray[np.float64], n: int) -> NDArray[np.int64]:
    """The first rank of each slab and the end, (A + 1,): the slabs' sizes the fractions of n
    to the nearest particle, each at least one (where n >= A)."""
    a = fractions.size
    inner = np.rint(np.cumsum(fractions)[:-1] * n).astype(np.int64)
    # at least one particle each: inner[k] >= inner[k - 1] + 1, within [k + 1, n - a + k + 1]
    steps = np.arange(1, a)
    slack = np.maximum.accumulate(np.clip(inner - steps, 0, max(n - a, 0)))
    return np.concatenate(([0], np.minimum(slack + steps, n), [n]))


def cloud_shares(
    cloud_xy: NDArray[np.float64],
    sweep_rate_m2ps: NDArray[np.float64],
    on_station_s: NDArray[np.float64],
    speed_mps: NDArray[np.float64],
) -> list[NDArray[np.intp]]:
    """Each device's share of the cloud (N, 2): the indices (ascending) of its particles, the
    slabs across the cloud's major axis of the module docstring. Devices in fleet order; the
    host ship at the origin."""
    points = np.asarray(cloud_xy, dtype=np.float64)
    rates = np.asarray(sweep_rate_m2ps, dtype=np.float64)
    n, a = points.shape[0], rates.size
    if a == 1:
        return [np.arange(n)]
    ranked = np.argsort(points @ _major_axis(points), kind="stable")
    # the slabs' centres of mass from running sums of the ranked points
    running = np.concatenate((np.zeros((1, 2)), np.cumsum(points[ranked], axis=0)))
    fractions = rates / rates.sum()

    def place(order: tuple[int, ...]) -> tuple[float, NDArray[np.int64]]:
        """The expected time the target's owner reaches its slab, and the cuts, for the
        devices ``order`` along the axis."""
        cuts = _cuts(fractions[list(order)], n)
        sizes = np.maximum(np.diff(cuts), 1)
        centres = (running[cuts[1:]] - running[cuts[:-1]]) / sizes[:, None]
        reach_s = [
            on_station_s[d] + math.hypot(*c) / speed_mps[d] for d, c in zip(order, centres)
        ]
        return float(np.dot(fractions[list(order)], reach_s)), cuts

    if a > _MAX_ORDERED:
        # from the host ship's end of the axis, in the order the devices come on station
        arrive = tuple(np.argsort(on_station_s, kind="stable").tolist())
        near_low = math.hypot(*points[ranked[0]]) <= math.hypot(*points[ranked[-1]])
        orders = [arrive if near_low else arrive[::-1]]
    else:
        orders = list(itertools.permutations(range(a)))  # fleet order first
    order = min(orders, key=lambda o: place(o)[0])  # ties keep the first
    cuts = place(order)[1]
    shares: list[NDArray[np.intp]] = [np.empty(0, dtype=np.intp)] * a
    for k, d in enumerate(order):
        shares[d] = np.sort(ranked[cuts[k] : cuts[k + 1]])
    return shares


def share_setups(engine: SearchEngine) -> list[SearchSetup]:
    """Each device's :class:`~.base.SearchSetup` with its prior cut to its share of the cloud
    (of each variant's cloud, for a randomised scenario), in fleet order."""
    setups = [search_setup(engine, agent=a) for a in range(engine.n_agents)]
    rates = np.array([s.device.sensor.sweep_width_m * s.device.cruise_speed_mps for s in setups])
    on_station_s = np.array([s.deployment_s for s in setups])
    speeds = np.array([s.device.cruise_speed_mps for s in setups])
    grid = setups[0].grid
    # per variant (one for a fixed scenario), each device's particles
    parts = []
    for cloud in engine.clouds:
        shares = cloud_shares(cloud, rates, on_station_s, speeds)
        # a share too small to hold a particle (a cloud of fewer than A): the whole cloud
        parts.append([cloud[s] if s.size else cloud for s in shares])
    out = []
    for a, setup in enumerate(setups):
        clouds = [p[a] for p in parts]
        priors = np.stack([histogram(c, grid) for c in clouds])
        out.append(
            dataclasses.replace(
                setup,
                cloud_xy=np.concatenate(clouds) if len(clouds) > 1 else clouds[0],
                prior=priors.mean(axis=0),
                variant_priors=priors if len(priors) > 1 else None,
            )
        )
    return out


class _Share(IntEnum):
    """The columns a share's planner adds to the planner's SB3 state (after its own)."""

    LEFT = len(_Col)  # 1: it has left its share for the team's belief, for this episode
    UNFOUND = LEFT + 1  # the share's mass its own looks have missed, at the last decision
    REF_UNFOUND = LEFT + 2  # that mass at the last progress, and the decisions flown then
    REF_FLOWN = LEFT + 3


class SharePlanner(RecedingHorizonPlanner):
    """The planner on its share of the prior (``setup``), until it leaves the share for
    greedy on the team's belief (module docstring). ``whole``: the device's setup on the
    whole prior; ``share_mass``: the share's part of it (1: the whole, it never leaves)."""

    state_size = len(_Col) + len(_Share)

    def __init__(self, setup: SearchSetup, whole: SearchSetup, share_mass: float) -> None:
        super().__init__(setup)
        if whole.variant_priors is not None:
            shown = [
                np.add.reduceat(np.add.reduceat(p, whole.block_x[:-1], 0), whole.block_y[:-1], 1)
                for p in whole.priors
            ]
            self._variant_maps = np.stack([b.ravel() / b.max() for b in shown])
        self._greedy = GreedyBelief(whole)
        self._share_mass = float(share_mass)
        self._stall_decisions = max(1, math.ceil(_STALL_S / setup.decision_interval_s))

    def initial_state(self, rows: NDArray[np.intp], n: int) -> NDArray[np.float64]:
        state = super().initial_state(rows, n)
        state[:, _Share.UNFOUND :] = (1.0, 1.0, 0.0)
        return state

    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        commands = super().act(xy, heading, obs, state)  # the share's belief now up to date
        flown = state[:, _Col.FLOWN]
        # an episode's first decision (the planner's own restart test included)
        new = flown == 1.0
        state[new, _Share.LEFT :] = (0.0, 1.0, 1.0, 1.0)
        if self._share_mass >= 1.0:
            return commands
        unfound = self._belief.mass.copy()  # the share's mass its looks missed, to 1e-3
        # a belief renormalised (its mass below 1e-3 of the share's): the share is spent
        spent = unfound > state[:, _Share.UNFOUND]
        moved = unfound < (1.0 - _PROGRESS) * state[:, _Share.REF_UNFOUND]
        state[moved, _Share.REF_UNFOUND] = unfound[moved]
        state[moved, _Share.REF_FLOWN] = flown[moved]
        # found some of its share, then nothing for _STALL_S: the plan is stuck on its belief
        stalled = (unfound < 1.0) & (flown - state[:, _Share.REF_FLOWN] >= self._stall_decisions)
        # the rest of the prior's mass the team missed, over its prior mass
        team = 1.0 - obs[:, Own.POS].astype(np.float64)
        rest = np.maximum(team - self._share_mass * unfound, 0.0) / (1.0 - self._share_mass)
        ahead = unfound < _AHEAD * rest
        state[spent | stalled | ahead, _Share.LEFT] = 1.0
        state[:, _Share.UNFOUND] = unfound
        left = np.flatnonzero(state[:, _Share.LEFT] > 0.0)
        if left.size:
            commands[left] = self._greedy.act(xy[left], heading[left], obs[left], state[left])
        return commands


def planner_partition(engine: SearchEngine) -> list[SharePlanner]:
    """One planner per device on its share of the cloud (see the module docstring)."""
    policies = []
    for a, share in enumerate(share_setups(engine)):
        whole = search_setup(engine, agent=a)
        mass = share.cloud_xy.shape[0] / whole.cloud_xy.shape[0]
        policies.append(SharePlanner(share, whole, 1.0 if engine.n_agents == 1 else mass))
    return policies
