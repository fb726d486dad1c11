"""Stone's optimal-search bound: the most probability any search can have gathered by time t.

A searcher of sweep width W moving at speed v spends search effort at W v square metres per
second, starting once it is on station (``transit_s`` after the mission clock starts: the trip
from the host ship, launch and descent). The bound lets that effort fall wherever it gathers the
most probability, free of the path's continuity, so no real path can beat it:

- ``definite``: a definite-range sensor (cookie-cutter, per-pass p_d). Each pass over a piece of
  area of probability density f finds f p_d (1 - p_d)^n per unit area on its (n+1)-th pass, and
  the best allocation takes passes in decreasing order of that gain. With p_d = 1 this is the
  mass of the most probable region of area W v t. (``sweep_width_m`` is then the swath width
  2 h tan(theta) and ``pass_probability`` the p_d of a pass.)
- ``exponential``: Stone's classic allocation for the exponential detection function,
  POD_j = 1 - exp(-W z_j / a_j) for track length z_j in cell j (random search within a cell,
  Koopman). The optimum has a threshold mu: cell j receives coverage c_j = W z_j / a_j =
  ln(p_j / mu) where p_j > mu, nothing elsewhere, mu set by sum c_j = W v t / a (water-filling),
  and POS* = sum over p_j > mu of (p_j - mu). ``sweep_width_m`` is the effective W = int l(x) dx.
  It bounds searches whose looks in a cell act as random search; a tight parallel sweep with a
  sensor better than exponential can exceed it.

Effort counts swept area only: a definite-range sensor also sees its footprint disc
(pi W^2 / 4) the moment it comes on station, which the bound leaves out; that matters only
until W v t is large against W.

Cells are equal, of area ``cell_area_m2``, with probability spread uniformly within each. For
a particle belief, rasterise it first (:func:`~.belief.rasterise`).

Reachability (``definite``): ``transit_s`` may give each cell its own earliest look, the time
the searcher can first reach it (launch, then the straight run from the host ship). Effort
then falls, at every instant, on the best pass of the cells reachable by then. That myopic
plan maximises POS at every t at once. Take any plan up to t that differs: at the first moment
it makes a worse pass than the myopic one, the better pass is within reach. If the plan makes
that pass later, the two swap and both stay feasible: the better one was within reach sooner,
and a cell once within reach stays so. If it never makes it before t, putting it in place of
the worse one only gains. Any path's looks are such a plan: it ignores the path's continuity
and lets a whole cell take effort once its nearest point is within reach. So the bound still
holds, and it is tighter than one transit for all cells.

The mean time to find is bounded below by E[T] >= int_0^T (1 - POS*(t)) dt over the mission
clock up to the horizon T = max(times_s): transit (POS* = 0) plus the search's share. Dropping
the tail after T keeps it a lower bound. Both curves are integrated exactly, not on the grid.
"""

from __future__ import annotations

import heapq
import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["StoneBound", "stone_bound"]

# passes whose remaining gain is below this share of a cell's mass are not worth listing
_PASS_TOLERANCE = 1e-12


@dataclass(frozen=True, eq=False)
class StoneBound:
    """POS*(t) on the mission clock and the lower bound on mean time-to-find it implies."""

    times_s: NDArray[np.float64]
    pos: NDArray[np.float64]
    mean_time_lower_bound_s: float  # int_0^max(times_s) (1 - POS*) dt, transit included
    transit_s: float  # the part of the clock before search effort starts (on any cell)


def stone_bound(
    probabilities: ArrayLike,
    cell_area_m2: float,
    sweep_width_m: float,
    speed_mps: float,
    times_s: ArrayLike,
    detection: Literal["definite", "exponential"] = "definite",
    transit_s: float | ArrayLike = 0.0,
    *,
    pass_probability: float = 1.0,
) -> StoneBound:
    """The optimal-search bound of a prior over equal cells (module docstring).

    ``probabilities`` of any shape must be finite, >= 0 and sum to 1; ``times_s`` is a
    non-decreasing grid on the mission clock, seconds from the searcher leaving the host ship.
    ``transit_s``: when effort can start, one time for every cell or, ``definite`` only, one
    per cell (the shape of ``probabilities``: each cell's earliest look).
    """
    p = np.asarray(probabilities, dtype=np.float64).ravel()
    if p.size == 0 or not np.isfinite(p).all() or (p < 0.0).any():
        raise ValueError("probabilities: must be a non-empty array of finite numbers >= 0")
    if abs(p.sum() - 1.0) > 1e-6:
        raise ValueError(f"probabilities: must sum to 1, got {p.sum():.9g}")
    for name, value in (
        ("cell_area_m2", cell_area_m2),
        ("sweep_width_m", sweep_width_m),
        ("speed_mps", speed_mps),
    ):
        if not (math.isfinite(value) and value > 0.0):
            raise ValueError(f"{name} = {value!r}: must be > 0")
    release_s = np.asarray(transit_s, dtype=np.float64)
    if release_s.ndim == 0:
        if not (math.isfinite(transit_s) and transit_s >= 0.0):
            raise ValueError(f"transit_s = {transit_s!r}: must be >= 0")
    elif detection != "definite":
        raise ValueError(
            "transit_s: one time per cell applies to detection='definite' only; give one time"
        )
    elif release_s.shape != np.shape(probabilities):
        raise ValueError(
            f"transit_s: one time for all cells or one per cell, shape "
            f"{np.shape(probabilities)}, got shape {release_s.shape}"
        )
    elif not np.isfinite(release_s).all() or (release_s < 0.0).any():
        raise ValueError("transit_s: every cell's time must be finite and >= 0")
    times = np.asarray(times_s, dtype=np.float64)
    if times.ndim != 1 or times.size == 0 or not np.isfinite(times).all() or (times < 0).any():
        raise ValueError("times_s: must be a non-empty 1-D array of finite times >= 0")
    if (np.diff(times) < 0.0).any():
        raise ValueError("times_s: must be non-decreasing")
    if not 0.0 < pass_probability <= 1.0:
        raise ValueError(f"pass_probability = {pass_probability!r}: must be in (0, 1]")

    if detection not in ("definite", "exponential"):
        raise ValueError(f"detection = {detection!r}: must be 'definite' or 'exponential'")
    if detection == "exponential" and pass_probability != 1.0:
        raise ValueError(
            "pass_probability: applies to detection='definite' only; for 'exponential' "
            "put imperfect detection into sweep_width_m"
        )
    # effort in cell areas swept: c(t) = W v (t - transit)+ / a
    cells_per_s = sweep_width_m * speed_mps / cell_area_m2
    if release_s.ndim > 0:
        held = p > 0.0
        return _reachable(p[held], release_s.ravel()[held], pass_probability, cells_per_s, times)
    coverage = cells_per_s * np.maximum(times - transit_s, 0.0)
    horizon_s = float(times[-1])
    horizon_coverage = cells_per_s * max(horizon_s - transit_s, 0.0)
    p = np.sort(p[p > 0.0])[::-1]
    if detection == "definite":
        pos, missed = _definite(p, pass_probability, coverage, horizon_coverage)
    else:
        pos, missed = _exponential(p, coverage, horizon_coverage)
    search_s = missed / cells_per_s
    return StoneBound(
        times_s=times,
        pos=pos,
        mean_time_lower_bound_s=min(transit_s, horizon_s) + search_s,
        transit_s=float(transit_s),
    )


def _useful_passes(miss: float) -> int:
    """Passes over a cell until what is left to find there falls below ``_PASS_TOLERANCE``."""
    return math.ceil(math.log(_PASS_TOLERANCE) / math.log(miss)) if miss > 0.0 else 1


def _definite(
    p: NDArray, pass_probability: float, coverage: NDArray, horizon: float
) -> tuple[NDArray, float]:
    """Greedy passes: POS*(c) piecewise linear in coverage c; also int_0^horizon (1 - POS*) dc."""
    miss = 1.0 - pass_probability
    passes = max(1, min(_useful_passes(miss), math.ceil(horizon) + 1))
    # gain of pass n over cell j, per cell area: p_j p_d (1 - p_d)^n
    gains = np.outer(p, pass_probability * miss ** np.arange(passes)).ravel()
    curve = np.concatenate(([0.0], np.cumsum(np.sort(gains)[::-1])))
    units = np.arange(curve.size, dtype=np.float64)
    pos = np.interp(coverage, units, curve)
    # trapezoids over the breakpoints are exact for a piecewise-linear curve
    knots = np.append(units[units < horizon], horizon)
    unfound = 1.0 - np.interp(knots, units, curve)
    missed = float(0.5 * np.sum((unfound[1:] + unfound[:-1]) * np.diff(knots)))
    return np.minimum(pos, 1.0), missed


def _exponential(p: NDArray, coverage: NDArray, horizon: float) -> tuple[NDArray, float]:
    """Water-filling: POS*(c) in closed form; also int_0^horizon (1 - POS*) dc, exactly.

    With the k most probable cells active, sum_{j<=k} ln(p_j / mu) = c gives
    mu = exp((L_k - c) / k), L_k = sum_{j<=k} ln p_j, and POS* = P_k - k mu, P_k = sum p_j.
    Cell k + 1 joins at coverage c_k = L_k - k ln p_{k+1}.
    """
    k = np.arange(1, p.size + 1)
    log_cum = np.cumsum(np.log(p))
    mass_cum = np.cumsum(p)
    joins = np.append(log_cum[:-1] - k[:-1] * np.log(p[1:]), np.inf)  # c_k, k = 1..n

    def mu(c: NDArray, active: NDArray) -> NDArray:
        return np.exp((log_cum[active - 1] - c) / active)

    active = 1 + np.searchsorted(joins[:-1], coverage, side="right")
    pos = mass_cum[active - 1] - active * mu(coverage, active)
    # over piece k, int (1 - P_k + k mu) dc = (1 - P_k) dc + k^2 (mu(start) - mu(end))
    start = np.minimum(np.append(0.0, joins[:-1]), horizon)
    end = np.minimum(joins, horizon)
    used = end > start
    ka, a, b = k[used], start[used], end[used]
    missed = float(np.sum((1.0 - mass_cum[ka - 1]) * (b - a) + ka * ka * (mu(a, ka) - mu(b, ka))))
    return np.clip(pos, 0.0, 1.0), missed


def _reachable(
    p: NDArray, release_s: NDArray, pass_probability: float, cells_per_s: float, times: NDArray
) -> StoneBound:
    """The myopic plan of passes when cell j takes effort only from release_s[j] (module
    docstring). A pass gains at a constant rate, so POS is piecewise linear in time between
    the knots where the pass under way ends or a cell comes within reach."""
    miss = 1.0 - pass_probability
    passes = _useful_passes(miss)
    order = np.argsort(release_s, kind="stable")
    horizon_s = float(times[-1])
    offer: list[tuple[float, int, int, float]] = []  # (-gain per cell area, cell, pass, left)
    knots_t, knots_pos = [0.0], [0.0]
    t, pos, released = 0.0, 0.0, 0
    while t < horizon_s:
        while released < order.size and release_s[order[released]] <= t:
            j = int(order[released])
            heapq.heappush(offer, (-p[j] * pass_probability, j, 0, 1.0))
            released += 1
        next_release = float(release_s[order[released]]) if released < order.size else math.inf
        if not offer:
            if math.isinf(next_release):
                break
            t = min(next_release, horizon_s)  # nothing within reach yet: POS waits
        else:
            neg_gain, j, n, left = heapq.heappop(offer)
            finish = t + left / cells_per_s
            end = min(finish, next_release, horizon_s)
            if end < finish:  # cut short by a cell coming within reach, or by the horizon
                swept = (end - t) * cells_per_s
                heapq.heappush(offer, (neg_gain, j, n, max(left - swept, 0.0)))
            else:
                swept = left
                if n + 1 < passes:
                    heapq.heappush(offer, (neg_gain * miss, j, n + 1, 1.0))
            pos -= neg_gain * swept
            t = end
        knots_t.append(t)
        knots_pos.append(pos)
    knots_t.append(horizon_s)
    knots_pos.append(pos)
    curve_t, curve_pos = np.array(knots_t), np.minimum(np.array(knots_pos), 1.0)
    unfound = 1.0 - curve_pos
    missed = float(0.5 * np.sum((unfound[1:] + unfound[:-1]) * np.diff(curve_t)))
    return StoneBound(
        times_s=times,
        pos=np.interp(times, curve_t, curve_pos),
        mean_time_lower_bound_s=missed,
        transit_s=float(release_s.min()),
    )
