"""Receding-horizon planner: the best few legs ahead on the searcher's own exact belief.

Greedy (:mod:`.greedy`) heads for one cell at a time on the belief it reads back from the
observation's coarse map, and is blind to its own turning circle. This planner looks a few
legs ahead on the belief it keeps itself, and flies those legs as the device flies them.

Belief. The searcher knows where it swept and that it found nothing, so it keeps the belief as
the env does: weights on the cloud's particles, exact (``search.belief``), and after each
decision the non-detection update along the legs it flew. It replays them from the position
and heading it saw and the command it gave, with the env's turn-rate model leg by leg, so its
belief is the env's to rounding (``tests/test_planner.py``). A randomised scenario shows its
episode's variant in the first observation's coarse map, which the planner matches against
each variant's; it then keeps that variant's histogram on cells up to 4 a side finer than the
env's grid, so that a pass over part of a cell is remembered as such. Only the observation
passes through ``predict``: the beliefs live in the policy, one per row of the batch (made
afresh when the batch's size changes), and a row starts again at its prior where
``episode_start`` says so or where the observed time left grows (a vector env restarts an
ended episode one step later). The SB3 ``state`` holds the rest, a row per env.

Plan. A leg holds one heading for one or two decisions, flown as the env flies a command
(turning within the turn-rate limit, sub-step by sub-step), and sweeps the planning cells it
passes: a cell whose centre comes newly into the sensor's reach loses p_d of its mass, the
env's one look per pass. The first leg heads for one of greedy's three best cells, holds the
heading, or takes one of 8 compass headings; each is followed by legs that each find the
most, for a plan of 1 + 2 + 2 decisions. A plan scores what it finds, each leg's share
weighted by 1 - t / H (t its middle, H the plan's length): of two plans finding as much, the
sooner shortens the time to find more. The device flies the first decision of the best plan,
then plans again; where no plan finds anything (in transit) it heads for greedy's best cell.

Planning cells are the belief grid's scaled by a power of 2 (1/4 to 4) to at most 1/2.5 of
the reach, so that the centre test errs by at most a fifth of a pass's width at each edge, and
only those a plan can reach are filled from the belief.

Why: a wide swath turned slowly (the deep-tow sonar's 950 m on a 430 m turning radius) wastes
greedy's cell-by-cell aims on turns and overlaps; a plan of flown legs sweeps lanes instead.
With a narrow swath (the ROV) greedy's aims are near the best path already, and the plan keeps
them among its first legs.

Cost: each plan flies 12 first legs and 10 more legs behind each of them, some 250 legs of
tens to a few hundred cells each; ~0.5-1 ms per decision on one core, against greedy's ~0.1
(``benchmarks/bench_planner.py``).
"""

from __future__ import annotations

import math
from enum import IntEnum
from typing import NamedTuple

import numba
import numpy as np
from numpy.typing import NDArray

from subsearch_env.envs.types import Own
from subsearch_env.search.belief import (
    Belief,
    GridBelief,
    GridSpec,
    ParticleBelief,
    particle_belief,
    update_belief,
)
from subsearch_env.search.sensors import newly_covered
from subsearch_env.search.update import sum_cells, update_particles

from .base import BaselinePolicy, SearchSetup

__all__ = ["RecedingHorizonPlanner"]

_jit = numba.njit(cache=True, error_model="numpy")
_ON_HEADING_RAD = 1e-12  # as the env's step: a heading error below this is no turn
_SYNC_M = 0.5  # a decision ending farther than this from where the env shows the device
_INDEX_SPLIT = 4  # the own particle belief's index cells per cell axis
_GRID_SUBSAMPLES = 4  # the env's grid belief's sample points per cell axis
_CELLS_PER_REACH = 2.5  # planning cells across the sensor's reach, at least
_MAX_PLAN_CELLS = 1 << 18  # planning cells at most: a finer belief than the env's costs memory


class _Col(IntEnum):
    """The columns of a row of the planner's SB3 state."""

    FLOWN = 0  # decisions flown this episode; -1: the episode starts now
    X_M = 1  # the device's position and heading at the last decision
    Y_M = 2
    HEADING_RAD = 3
    COMMAND_N = 4  # the command given then, as the env received it (float32)
    COMMAND_E = 5
    PLAN_LEFT = 6  # decisions the planned heading is still held for
    PLAN_HEADING_RAD = 7
    TIME_LEFT = 8  # the observed share of time left: it grows only when a new episode starts


# --- the own belief: what the device's looks along its own path have missed ----------------


@_jit
def _fly(
    x: float, y: float, heading: float, command_n: float, command_e: float, speed_mps: float,
    turn_rate_rps: float, leg_s: float, legs: np.ndarray,
) -> None:  # fmt: skip
    """The legs (n, 4: x0, y0, x1, y1) of a decision under one command, as the env flies them:
    turn toward the command within the turn-rate limit, then straight along the mean heading."""
    an = min(max(command_n, -1.0), 1.0)
    ae = min(max(command_e, -1.0), 1.0)
    command = math.sqrt(an * an + ae * ae)
    speed = min(command, 1.0) * speed_mps
    for k in range(legs.shape[0]):
        turn = 0.0
        if command > 1e-9:
            wanted = (math.atan2(ae, an) - heading + math.pi) % (2.0 * math.pi) - math.pi
            if abs(wanted) > _ON_HEADING_RAD:
                limit = turn_rate_rps * leg_s
                turn = min(max(wanted, -limit), limit)
        mean_heading = heading + 0.5 * turn
        x1 = x + speed * leg_s * math.cos(mean_heading)
        y1 = y + speed * leg_s * math.sin(mean_heading)
        legs[k, 0], legs[k, 1], legs[k, 2], legs[k, 3] = x, y, x1, y1
        x, y = x1, y1
        if turn != 0.0:
            heading = (heading + turn + math.pi) % (2.0 * math.pi) - math.pi


@_jit
def _fly_rows(
    state: np.ndarray, rows: np.ndarray, speed_mps: float, turn_rate_rps: float, leg_s: float,
    legs: np.ndarray,
) -> None:  # fmt: skip
    for r in rows:
        _fly(
            state[r, _Col.X_M], state[r, _Col.Y_M], state[r, _Col.HEADING_RAD],
            state[r, _Col.COMMAND_N], state[r, _Col.COMMAND_E], speed_mps, turn_rate_rps,
            leg_s, legs[r],
        )  # fmt: skip


# --- the plan: legs of one heading each, flown and swept on a copy of the cells ------------


class _Search(NamedTuple):
    """The planner's constants, as its compiled search takes them (metres, seconds)."""

    origin_x_m: float
    origin_y_m: float
    cell_m: float  # the planning cells'
    grid_cell_m: float  # the belief grid's, on which greedy's aims are chosen
    speed_mps: float
    turn_rate_rps: float
    leg_s: float  # one of a decision's legs (the env's sub-step)
    sub_steps: int
    reach_m: float  # of the definite-range sensor the plan assumes
    pd: float  # its detection probability per pass
    sweep_width_m: float
    chord_rad: float  # a turn is swept as chords turning at most this much each
    n_aims: int  # greedy's best cells the first leg may head for


@_jit
def _disc_span(offset_x: float, centre_y: float, reach_m: float) -> tuple[float, float]:
    """The span of y where the line x = offset_x crosses the disc of radius reach_m centred at
    (0, centre_y); (inf, -inf) where it misses it."""
    if abs(offset_x) > reach_m:
        return math.inf, -math.inf
    half = math.sqrt(reach_m * reach_m - offset_x * offset_x)
    return centre_y - half, centre_y + half


@_jit
def _capsule_span(
    rx: float, dx: float, dy: float, length: float, reach_m: float
) -> tuple[float, float]:
    """The span of y (from the segment's start) where the line x = rx (from its start) crosses
    the capsule of points within reach_m of the segment 0 -> (dx, dy) of the given length:
    the hull of its crossings of the end discs and of the strip between them (convex)."""
    lo, hi = _disc_span(rx, 0.0, reach_m)
    lo_b, hi_b = _disc_span(rx - dx, dy, reach_m)
    lo, hi = min(lo, lo_b), max(hi, hi_b)
    ux, uy = dx / length, dy / length
    # the strip: 0 <= rx ux + y uy <= length and |rx uy - y ux| <= reach_m
    s_lo, s_hi = -math.inf, math.inf
    if abs(uy) > 1e-12:
        a, b = -rx * ux / uy, (length - rx * ux) / uy
        s_lo, s_hi = min(a, b), max(a, b)
    elif not 0.0 <= rx * ux <= length:
        return lo, hi
    if abs(ux) > 1e-12:
        a, b = (rx * uy - reach_m) / ux, (rx * uy + reach_m) / ux
        s_lo, s_hi = max(s_lo, min(a, b)), min(s_hi, max(a, b))
    elif abs(rx * uy) > reach_m:
        return lo, hi
    if s_lo <= s_hi:
        lo, hi = min(lo, s_lo), max(hi, s_hi)
    return lo, hi


@_jit
def _sweep(
    cells: np.ndarray, ax: float, ay: float, bx: float, by: float, q: _Search,
    undo_cell: np.ndarray, undo_mass: np.ndarray, top: int,
) -> tuple[float, int]:  # fmt: skip
    """A pass a -> b over the cells (in place, logged for undoing): (mass found, log top).

    A cell whose centre comes newly into view (the sensor's per-pass predicate: within reach of
    the segment, not of its start) loses p_d of its mass."""
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    if length_sq == 0.0:
        return 0.0, top
    length = math.sqrt(length_sq)
    n_x, n_y = cells.shape
    reach_m, cell_m = q.reach_m, q.cell_m
    i0 = max(int(math.ceil((min(ax, bx) - reach_m - q.origin_x_m) / cell_m - 0.5)), 0)
    i1 = min(int(math.floor((max(ax, bx) + reach_m - q.origin_x_m) / cell_m - 0.5)), n_x - 1)
    reach_sq = reach_m * reach_m
    found = 0.0
    for i in range(i0, i1 + 1):
        rx = q.origin_x_m + (i + 0.5) * cell_m - ax
        lo, hi = _capsule_span(rx, dx, dy, length, reach_m)
        j0 = max(int(math.ceil((ay + lo - q.origin_y_m) / cell_m - 0.5)) - 1, 0)
        j1 = min(int(math.floor((ay + hi - q.origin_y_m) / cell_m - 0.5)) + 1, n_y - 1)
        for j in range(j0, j1 + 1):
            m = cells[i, j]
            if m <= 0.0:
                continue
            ry = q.origin_y_m + (j + 0.5) * cell_m - ay
            # (the log holds every cell a plan can sweep: the guard is for safety only)
            if newly_covered(rx, ry, dx, dy, length_sq, reach_sq, False) and top < undo_cell.size:
                gain = m * q.pd
                undo_cell[top] = i * n_y + j
                undo_mass[top] = m
                top += 1
                cells[i, j] = m - gain
                found += gain
    return found, top


@_jit
def _undo(
    cells: np.ndarray, undo_cell: np.ndarray, undo_mass: np.ndarray, top: int, mark: int
) -> None:
    n_y = cells.shape[1]
    for k in range(top - 1, mark - 1, -1):
        c = undo_cell[k]
        cells[c // n_y, c % n_y] = undo_mass[k]


@_jit
def _leg(
    cells: np.ndarray, x: float, y: float, heading: float, target_rad: float, decisions: int,
    q: _Search, undo_cell: np.ndarray, undo_mass: np.ndarray, top: int,
) -> tuple[float, float, float, float, int]:  # fmt: skip
    """Fly ``decisions`` toward heading target_rad from (x, y, heading), as the env flies a
    command, sweeping the cells: (x, y, heading after, mass found, log top). A straight run
    sweeps as one pass, a turn as chords that each turn by at most chord_rad."""
    found = 0.0
    run_x, run_y, run_heading = x, y, heading  # where the current pass began
    limit = q.turn_rate_rps * q.leg_s
    step_m = q.speed_mps * q.leg_s
    for _ in range(decisions * q.sub_steps):
        wanted = (target_rad - heading + math.pi) % (2.0 * math.pi) - math.pi
        turn = 0.0
        if abs(wanted) > _ON_HEADING_RAD:
            turn = min(max(wanted, -limit), limit)
        mean_heading = heading + 0.5 * turn
        x += step_m * math.cos(mean_heading)
        y += step_m * math.sin(mean_heading)
        if turn != 0.0:
            heading = (heading + turn + math.pi) % (2.0 * math.pi) - math.pi
        if abs((heading - run_heading + math.pi) % (2.0 * math.pi) - math.pi) > q.chord_rad:
            gain, top = _sweep(cells, run_x, run_y, x, y, q, undo_cell, undo_mass, top)
            found += gain
            run_x, run_y, run_heading = x, y, heading
    if run_x != x or run_y != y:
        gain, top = _sweep(cells, run_x, run_y, x, y, q, undo_cell, undo_mass, top)
        found += gain
    return x, y, heading, found, top


@_jit
def _greedy_aims(
    coarse: np.ndarray, coarse_m: float, x: float, y: float, q: _Search, out: np.ndarray
) -> int:
    """Greedy's choice on the belief's cells: the bearings from (x, y) of the (up to) len(out)
    cells of best m / (d / v + a / (W v)) out of reach, best first, into out; how many."""
    n_x, n_y = coarse.shape
    k = out.shape[0]
    if k == 0:
        return 0
    keys = np.zeros(k)
    count = 0
    sweep_s = coarse_m * coarse_m / (q.sweep_width_m * q.speed_mps)
    for i in range(n_x):
        cx = q.origin_x_m + (i + 0.5) * coarse_m
        for j in range(n_y):
            m = coarse[i, j]
            if m <= 0.0:
                continue
            cy = q.origin_y_m + (j + 0.5) * coarse_m
            d = math.hypot(cx - x, cy - y)
            if d <= q.reach_m:
                continue
            key = m / (d / q.speed_mps + sweep_s)
            if count == k and key <= keys[k - 1]:
                continue
            p = min(count, k - 1)  # insertion into the sorted list
            while p > 0 and keys[p - 1] < key:
                keys[p] = keys[p - 1]
                out[p] = out[p - 1]
                p -= 1
            keys[p] = key
            out[p] = math.atan2(cy - y, cx - x)
            count = min(count + 1, k)
    return count


@_jit
def _plan_row(
    cells: np.ndarray, coarse: np.ndarray, x: float, y: float, heading: float, q: _Search,
    choices: np.ndarray, leg_decisions: np.ndarray, weights: np.ndarray, undo_cell: np.ndarray,
    undo_mass: np.ndarray,
) -> float:  # fmt: skip
    """The heading of the first leg of the best plan from (x, y, heading) on ``cells`` (left as
    they were). Each first leg (toward one of greedy's best cells, on, or one of ``choices``)
    is followed by the legs that each find the most (on, or one of ``choices``); a plan scores
    its finds, each leg's weighted by ``weights``."""
    depth = leg_decisions.shape[0]
    aims = np.empty(max(q.n_aims, 1))
    n_aims = _greedy_aims(coarse, q.grid_cell_m, x, y, q, aims[: q.n_aims])
    # where no plan finds anything: greedy's choice
    best_score, best_rad = 0.0, aims[0] if n_aims > 0 else heading
    for k in range(n_aims + 1 + choices.shape[0]):
        if k < n_aims:
            first_rad = aims[k]
        elif k == n_aims:
            first_rad = heading
        else:
            first_rad = choices[k - n_aims - 1]
        lx, ly, lh, found, top = _leg(
            cells, x, y, heading, first_rad, leg_decisions[0], q, undo_cell, undo_mass, 0
        )
        score = weights[0] * found
        for level in range(1, depth):
            # the rollout: the leg that finds the most, the heading held on a tie
            best_found, best_next = -1.0, lh
            for m in range(choices.shape[0] + 1):
                target = lh if m == 0 else choices[m - 1]
                mark = top
                _, _, _, found, top = _leg(
                    cells, lx, ly, lh, target, leg_decisions[level], q, undo_cell, undo_mass, top
                )
                _undo(cells, undo_cell, undo_mass, top, mark)
                top = mark
                if found > best_found + 1e-15:
                    best_found, best_next = found, target
            lx, ly, lh, found, top = _leg(
                cells, lx, ly, lh, best_next, leg_decisions[level], q, undo_cell, undo_mass, top
            )
            score += weights[level] * found
        _undo(cells, undo_cell, undo_mass, top, 0)
        if score > best_score + 1e-15:
            best_score, best_rad = score, first_rad
    return best_rad


@_jit
def _plan_rows(
    weights: np.ndarray, mass: np.ndarray, run_start: np.ndarray, run_end: np.ndarray,
    per_cell: int, coarse_rows: np.ndarray, rows: np.ndarray, xs: np.ndarray, ys: np.ndarray,
    headings: np.ndarray, q: _Search, choices: np.ndarray, leg_decisions: np.ndarray,
    leg_weights: np.ndarray, window_m: float, cells: np.ndarray, coarse: np.ndarray,
    undo_cell: np.ndarray, undo_mass: np.ndarray, out: np.ndarray,
) -> None:  # fmt: skip
    """Plan each of ``rows`` (into out[r]) on its belief: weights (B, N) over a source grid of
    cells ``per_cell`` a side to a planning cell, whose cell (i, j) holds weights
    run_start[i, j] .. run_end[i, j]; coarse_rows (B, n_x, n_y) the same on the belief's grid.

    Only the planning cells within window_m of the device, as far as a plan can sweep, are
    filled: the ``cells`` workspace is zero elsewhere, and left at zero."""
    n_sx, n_sy = run_start.shape
    source_m = q.cell_m / per_cell
    for r in rows:
        scale = 1.0 / mass[r]
        # the window, in whole planning cells
        i0 = max(int(math.floor((xs[r] - window_m - q.origin_x_m) / q.cell_m)), 0) * per_cell
        i1 = min(int(math.floor((xs[r] + window_m - q.origin_x_m) / source_m)), n_sx - 1)
        j0 = max(int(math.floor((ys[r] - window_m - q.origin_y_m) / q.cell_m)), 0) * per_cell
        j1 = min(int(math.floor((ys[r] + window_m - q.origin_y_m) / source_m)), n_sy - 1)
        i1 = min((i1 // per_cell + 1) * per_cell, n_sx) - 1
        j1 = min((j1 // per_cell + 1) * per_cell, n_sy) - 1
        for i in range(i0, i1 + 1):
            for j in range(j0, j1 + 1):
                total = 0.0
                for n in range(run_start[i, j], run_end[i, j]):
                    total += weights[r, n]
                cells[i // per_cell, j // per_cell] += total * scale
        coarse[:, :] = coarse_rows[r] * scale
        out[r] = _plan_row(cells, coarse, xs[r], ys[r], headings[r], q, choices, leg_decisions,
                           leg_weights, undo_cell, undo_mass)  # fmt: skip
        cells[i0 // per_cell : i1 // per_cell + 1, j0 // per_cell : j1 // per_cell + 1] = 0.0


def _plan_scale(cell_m: float, reach_m: float, cells: int) -> float:
    """Planning cells over belief cells, a side: the coarsest of 4, 2, 1, 1/2, 1/4 at most
    reach / _CELLS_PER_REACH, so that a pass's centre test errs by at most a fifth of its width
    at each edge, but none finer than _MAX_PLAN_CELLS allow."""
    most_m = reach_m / _CELLS_PER_REACH
    scale = next((s for s in (4.0, 2.0, 1.0, 0.5) if cell_m * s <= most_m), 0.25)
    while scale < 1.0 and cells / scale**2 > _MAX_PLAN_CELLS:
        scale *= 2.0
    return scale



def _block_sums(p: NDArray, block_x: NDArray, block_y: NDArray) -> NDArray[np.float64]:
    """The mass of each coarse block (C, C) of the fine grid ``p``. A grid narrower than the
    coarse map has empty blocks (repeated bounds, the last one the grid's size), which hold 0:
    ``reduceat`` alone would read past the grid, or count a neighbour's cell."""
    sums = p
    for axis, bounds in ((0, block_x), (1, block_y)):
        starts = np.minimum(bounds[:-1], p.shape[axis] - 1)
        sums = np.add.reduceat(sums, starts, axis)
        empty = np.diff(bounds) == 0
        if empty.any():
            sums = np.where(np.expand_dims(~empty, 1 - axis), sums, 0.0)
    return sums

class RecedingHorizonPlanner(BaselinePolicy):
    """Plans legs ahead on its own belief (module docstring); per-env state in SB3's state."""

    state_size = len(_Col)

    def __init__(
        self,
        setup: SearchSetup,
        headings: int = 8,
        leg_decisions: tuple[int, ...] = (1, 2, 2),
        time_weighting: float = 1.0,
        chord_deg: float = 20.0,
        aims: int = 3,
    ) -> None:
        super().__init__(setup)
        g, device = setup.grid, setup.device
        sensor = device.sensor
        self._sensor = sensor
        self._speed = device.cruise_speed_mps
        self._turn_rate = math.radians(device.turn_rate_max_dps)
        self._leg_s = setup.decision_interval_s / setup.sub_steps
        # the plan's sensor: definite range as it is; else a cookie cutter of its sweep width
        definite = sensor.model == "definite_range"
        reach_m = sensor.reach_m if definite else 0.5 * sensor.sweep_width_m
        scale = _plan_scale(g.cell_m, reach_m, g.n_x * g.n_y)
        self._split = max(1, round(1.0 / scale))  # an own grid belief's cells per env's, a side
        plan_cell_m = g.cell_m * scale
        self._choices = np.arange(headings) * (2.0 * math.pi / headings)
        self._choices = (self._choices + math.pi) % (2.0 * math.pi) - math.pi
        self._leg_decisions = np.asarray(leg_decisions, dtype=np.int64)
        # a find at time t of the plan's H counts 1 - w t / H: sooner is better
        ends = np.cumsum(self._leg_decisions).astype(np.float64)
        self._leg_weights = 1.0 - time_weighting * (ends - 0.5 * self._leg_decisions) / ends[-1]
        self._search = _Search(
            origin_x_m=g.origin_x_m, origin_y_m=g.origin_y_m, cell_m=plan_cell_m,
            grid_cell_m=g.cell_m, speed_mps=self._speed, turn_rate_rps=self._turn_rate,
            leg_s=self._leg_s, sub_steps=int(setup.sub_steps), reach_m=reach_m,
            pd=sensor.detection_probability if definite else 1.0,
            sweep_width_m=sensor.sweep_width_m, chord_rad=math.radians(chord_deg),
            n_aims=int(aims),
        )  # fmt: skip
        # the undo log: every cell a plan's legs (and one more being tried) sweep, at most
        leg_m = float(self._leg_decisions.max()) * setup.step_m
        box = (math.ceil((leg_m + 2.0 * reach_m) / plan_cell_m) + 2) ** 2
        sweeps = setup.sub_steps * int(self._leg_decisions.max()) + 1
        self._undo_cell = np.empty((len(leg_decisions) + 1) * sweeps * box, dtype=np.int64)
        self._undo_mass = np.empty(self._undo_cell.size)
        self._plan_grid = GridSpec(
            origin_x_m=g.origin_x_m, origin_y_m=g.origin_y_m, cell_m=plan_cell_m,
            n_x=math.ceil(g.n_x / scale), n_y=math.ceil(g.n_y / scale),
        )  # fmt: skip
        self._cells = np.zeros(self._plan_grid.shape)  # workspaces of the plan
        self._coarse = np.zeros(g.shape)
        # a randomised scenario's episode shows its variant's prior: each one's coarse map as
        # the observation shows it, and the prior on the planning cells
        blocks = [_block_sums(p, setup.block_x, setup.block_y) for p in setup.priors]
        self._variant_maps = np.stack([b.ravel() / b.max() for b in blocks])
        self._belief: Belief | None = None
        # a plan sweeps no farther from the device than this
        self._window_m = float(ends[-1]) * setup.step_m + reach_m + plan_cell_m

    def initial_state(self, rows: NDArray[np.intp], n: int) -> NDArray[np.float64]:
        state = np.zeros((rows.size, self.state_size))
        state[:, _Col.FLOWN] = -1.0
        return state

    # --- the belief: the searcher's own, one row per env of the batch --------------------

    def _beliefs(self, n: int) -> Belief:
        """The batch's beliefs: made afresh (at the prior) when the batch's size changes."""
        if self._belief is not None and self._belief.batch_size == n:
            return self._belief
        s, g, f = self.setup, self.setup.grid, self._split
        if s.variant_priors is None:
            # the cloud's particles themselves: exact, as the env's own belief; the source
            # cells of the planning cells are its index cells, each a run of particles
            belief: Belief = particle_belief(s.cloud_xy, s.grid, _INDEX_SPLIT, n)
            split = _INDEX_SPLIT
            i, j = np.divmod(np.arange(g.n_x * split * g.n_y * split), g.n_y * split)
            index = ((i // split * g.n_y + j // split) * split + i % split) * split + j % split
            starts = belief.index_start[index]
            ends = belief.index_start[index + 1]
        else:
            # the variant's histogram on cells ``split`` a side to the env's, so that a pass
            # over part of a cell is remembered as such
            own = GridSpec(
                origin_x_m=g.origin_x_m, origin_y_m=g.origin_y_m, cell_m=g.cell_m / f,
                n_x=g.n_x * f, n_y=g.n_y * f,
            )  # fmt: skip
            self._own_priors = np.repeat(np.repeat(s.priors, f, axis=1), f, axis=2) / (f * f)
            belief = GridBelief(
                own, max(1, _GRID_SUBSAMPLES // f), self._own_priors[0],
                np.repeat(self._own_priors[:1], n, axis=0), np.ones(n),
            )  # fmt: skip
            split = f
            starts = np.arange(own.n_x * own.n_y)
            ends = starts + 1
        self._runs = (starts.reshape(g.n_x * split, -1), ends.reshape(g.n_x * split, -1))
        self._per_cell = round(self._search.cell_m / (g.cell_m / split))
        self._coarse_rows = np.repeat(s.prior[None], n, axis=0)
        self._belief = belief
        return belief

    def _reset_rows(self, belief: Belief, rows: NDArray[np.intp], obs: NDArray) -> None:
        belief.mass[rows] = 1.0
        if isinstance(belief, ParticleBelief):
            belief.weights[rows] = belief.prior
            self._coarse_rows[rows] = self.setup.prior
            return
        shown = obs[rows][:, self.setup.layout.coarse].astype(np.float64)
        variant = np.argmin(np.abs(shown[:, None, :] - self._variant_maps[None]).sum(axis=2), 1)
        belief.weights[rows] = self._own_priors[variant]
        self._coarse_rows[rows] = self.setup.priors[variant]

    def _look_back(
        self, belief: Belief, state: NDArray, xy: NDArray, rows: NDArray[np.intp]
    ) -> None:
        """Bayes' update of the rows' beliefs for the decision just flown, as the env's."""
        n, legs_per = state.shape[0], self.setup.sub_steps
        legs = np.zeros((n, legs_per, 4))
        _fly_rows(state, rows, self._speed, self._turn_rate, self._leg_s, legs)
        # a decision not flown as commanded (the clock ran out, or another's command): its chord
        stray = rows[np.hypot(*(legs[rows, -1, 2:] - xy[rows]).T) > _SYNC_M]
        legs[stray] = 0.0
        legs[stray, 0, 0:2] = state[stray, _Col.X_M : _Col.Y_M + 1]
        legs[stray, 0, 2:4] = xy[stray]
        # rows not flying stay still: a still look, not the first, sees nothing new
        still = np.ones(n, dtype=bool)
        still[rows] = False
        legs[still] = np.concatenate([xy[still], xy[still]], axis=1)[:, None, :]
        first = np.zeros(n, dtype=bool)
        first[rows] = state[rows, _Col.FLOWN] == 0
        if isinstance(belief, GridBelief):
            for k in range(legs_per):
                update_belief(belief, legs[:, k, 0:2], legs[:, k, 2:4], self._sensor,
                              first_step=first & (k == 0))  # fmt: skip
            f, g = self._split, self.setup.grid
            self._coarse_rows[rows] = (
                belief.weights[rows].reshape(rows.size, g.n_x, f, g.n_y, f).sum(axis=(2, 4))
            )
            return
        # the particles' update keeps their cell masses, unnormalised, up to date
        g, found = belief.grid, np.empty(n)
        before = belief.mass.copy()
        for k in range(legs_per):
            update_particles(
                belief.weights, belief.mass, belief.points_xy, belief.index_start,
                belief.index_split, g.origin_x_m, g.origin_y_m, g.cell_m, g.n_y,
                np.ascontiguousarray(legs[:, k, 0:2]), np.ascontiguousarray(legs[:, k, 2:4]),
                first & (k == 0), self._sensor.kernel, found, self._coarse_rows,
            )  # fmt: skip
        # a belief rescaled to sum 1 (its mass ran low): its cells summed afresh
        rescaled = np.flatnonzero(belief.mass > before)
        if rescaled.size:
            cells = np.empty((rescaled.size, g.n_x * g.n_y))
            sum_cells(belief.weights[rescaled], belief.mass[rescaled], belief.index_start,
                      belief.index_split, cells)  # fmt: skip
            self._coarse_rows[rescaled] = (cells * belief.mass[rescaled, None]).reshape(
                (rescaled.size, *g.shape)
            )

    # --- the plan ------------------------------------------------------------------------

    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        n = xy.shape[0]
        belief = self._beliefs(n)
        time_left = obs[:, Own.TIME_LEFT].astype(np.float64)
        # an env that restarted without episode_start (a vector env's next-step autoreset)
        fresh = (state[:, _Col.FLOWN] < 0.0) | (time_left > state[:, _Col.TIME_LEFT] + 1e-6)
        if fresh.any():
            self._reset_rows(belief, np.flatnonzero(fresh), obs)
            state[fresh, _Col.FLOWN] = 0.0
            state[fresh, _Col.PLAN_LEFT] = 0.0
        flying = np.flatnonzero(~fresh)
        if flying.size:
            self._look_back(belief, state, xy, flying)
        replan = np.flatnonzero(state[:, _Col.PLAN_LEFT] <= 0.0)
        if replan.size:
            planned = np.zeros(n)
            _plan_rows(
                belief.weights.reshape(n, -1), belief.mass, *self._runs, self._per_cell,
                self._coarse_rows, replan, xy[:, 0].copy(), xy[:, 1].copy(), heading,
                self._search, self._choices, self._leg_decisions, self._leg_weights,
                self._window_m, self._cells, self._coarse, self._undo_cell, self._undo_mass,
                planned,
            )  # fmt: skip
            state[replan, _Col.PLAN_HEADING_RAD] = planned[replan]
            state[replan, _Col.PLAN_LEFT] = self._leg_decisions[0]
        target = state[:, _Col.PLAN_HEADING_RAD]
        commands = np.column_stack([np.cos(target), np.sin(target)])
        sent = commands.astype(np.float32).astype(np.float64)  # what the env will receive
        state[:, _Col.X_M], state[:, _Col.Y_M] = xy[:, 0], xy[:, 1]
        state[:, _Col.HEADING_RAD] = heading
        state[:, _Col.COMMAND_N], state[:, _Col.COMMAND_E] = sent[:, 0], sent[:, 1]
        state[:, _Col.TIME_LEFT] = time_left
        state[:, _Col.FLOWN] += 1.0
        state[:, _Col.PLAN_LEFT] -= 1.0
        return commands
