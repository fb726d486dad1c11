"""Belief over the target's resting position and its exact Bayesian update after a miss.

One mechanism in two representations, picked by :class:`BeliefConfig`:

- ``grid``: probabilities of the cells of a :class:`GridSpec` covering the Monte Carlo cloud of
  resting positions (paper §7.4.1) with a margin; the prior is the cloud's histogram.
- ``particles``: weights on the cloud's points themselves, for when cells would be too coarse.

Either way the true target of an episode is drawn from the same cloud (:func:`sample_targets`),
so belief and truth agree. After a step that did not find the target, Bayes' rule gives

    p_j <- p_j (1 - POD_j) / (1 - sum_i p_i POD_i)

where POD_j is the probability that the step would have detected a target in cell (or at
particle) j. A particle's POD is that of its point (:func:`~.sensors.point_pod`), exactly what
the true target gets: the particle form is exact. A cell's POD is the expected POD of a target
uniform over it, from ``subsamples`` x ``subsamples`` points at the centres of a regular split
of the cell (4 x 4 by default). A cell, though, forgets which part of it a look covered, so
looks must not slice it:

- definite range: a step newly covers only a crescent of its footprint (one look per pass,
  see ``sensors``), so a per-step mean would cut one pass over a cell into n slices of share
  f and credit 1 - (1 - p_d f)^n instead of p_d n f (at 10 m steps and 50 m cells, POS 0.61
  where the truth is 0.86). A cell therefore takes one look per pass, in the step where the
  first of its points comes into view, for p_d times the share of its points within reach of
  the step's line: exactly what a straight pass covers of it. It is approximate only where a
  pass turns or ends within a footprint of the cell.
- inverse cube: hazards add along the path, and the per-step mean POD of the points is used.
  Hazard near the track falls on the same points step after step, so the cell overstates POS
  a little: by 0.01 with cells a fifth of the sweep width, by 0.06 with cells half of it (at
  10 m steps; less with longer ones). Keep cells small or use particles for this model.

``tests/test_belief.py`` runs both against the particle form.

State, batch-first over B envs (or agents): unnormalised weights w, (B, n_x, n_y) or (B, N), and
their total Z, (B,), with p = w / Z. The update w_j <- w_j (1 - POD_j), Z <- Z - sum_j w_j POD_j
carries the division by 1 - sum p POD in Z, so it visits only the cells the step's swath can
reach (its bounding box grown by the sensor's reach), in place: the hot path of ``env.step``.
Z is recomputed exactly, and w rescaled to sum 1, whenever it falls below 1e-3, which bounds the
rounding in Z. A look is never taken as certain (POD <= 1 - 1e-12), so a miss that the belief
says could not happen leaves it as it was instead of emptying it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..config import Config, bounded
from .sensors import (
    DEFINITE_RANGE,
    Sensor,
    SensorKernel,
    batch_flags,
    batch_points,
    newly_covered,
    point_pod,
)

__all__ = [
    "Belief",
    "BeliefConfig",
    "GridBelief",
    "GridSpec",
    "ParticleBelief",
    "belief_prior",
    "grid_covering",
    "histogram",
    "probabilities",
    "rasterise",
    "reset_belief",
    "resolve_kind",
    "sample_targets",
    "update_belief",
]

_MAX_POD = 1.0 - 1e-12
_HALF_DIAGONAL = 0.5 * math.sqrt(2.0)  # of a square cell, in cell sides
_RENORMALISE_BELOW = 1e-3
# index ranges widened past rounding; crescent sides this near parallel to x bound no row
_MARGIN_M = 1e-6
_PARALLEL = 1e-6
# every division in the kernels is guarded, so numpy's error model spares the checks
_jit = numba.njit(cache=True, error_model="numpy")
# per particle or cell: inlined into the loops that call them, where a call costs as much as
# the arithmetic
_inline = numba.njit(cache=True, error_model="numpy", inline="always")


@dataclass(frozen=True)
class BeliefConfig(Config):
    """``belief: {kind, cell_m, margin_m, subsamples}`` of a scenario or env config.

    ``auto`` (the envs' default) is the exact particle form for a fixed scenario and the grid
    for a randomised one, whose many variant clouds would make particle weights too large;
    :func:`resolve_kind` turns it into one of the two.
    """

    kind: Literal["auto", "grid", "particles"] = "auto"
    cell_m: float = bounded(100.0, gt=0.0)  # grid cell; for particles, the observation raster's
    margin_m: float = bounded(500.0, ge=0.0)  # around the cloud
    subsamples: int = bounded(4, ge=1, le=16)  # per cell axis, for the expected POD of a cell
    # particles: index cells per cell axis. An update visits the particles of the index cells
    # its swath's bounding box touches, so cells much smaller than the swath visit few others.
    index_split: int = bounded(4, ge=1, le=16)


@dataclass(frozen=True)
class GridSpec(Config):
    """A regular grid in the local NED frame; cell (i, j) spans x in origin_x + [i, i+1) cell."""

    origin_x_m: float
    origin_y_m: float
    cell_m: float = bounded(gt=0.0)
    n_x: int = bounded(ge=1)
    n_y: int = bounded(ge=1)

    @property
    def shape(self) -> tuple[int, int]:
        return (self.n_x, self.n_y)

    @property
    def cell_area_m2(self) -> float:
        return self.cell_m * self.cell_m

    def centres(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Cell centres along x (n_x,) and y (n_y,), metres."""
        x = self.origin_x_m + (np.arange(self.n_x) + 0.5) * self.cell_m
        y = self.origin_y_m + (np.arange(self.n_y) + 0.5) * self.cell_m
        return x, y

    def cell_index(self, points_xy: ArrayLike) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
        """(i, j) of the cell holding each point; ValueError if any point lies outside."""
        points = np.asarray(points_xy, dtype=np.float64)
        i = np.floor((points[:, 0] - self.origin_x_m) / self.cell_m).astype(np.int64)
        j = np.floor((points[:, 1] - self.origin_y_m) / self.cell_m).astype(np.int64)
        outside = (i < 0) | (i >= self.n_x) | (j < 0) | (j >= self.n_y)
        if outside.any():
            raise ValueError(
                f"points_xy: {int(outside.sum())} point(s) outside the grid, e.g. "
                f"{points[np.argmax(outside)].tolist()}"
            )
        return i, j


def _cloud(points_xy: ArrayLike) -> NDArray[np.float64]:
    points = np.asarray(points_xy, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 2 or points.shape[0] == 0:
        raise ValueError(f"points_xy: must have shape (N, 2) with N >= 1, got {points.shape}")
    if not np.isfinite(points).all():
        raise ValueError("points_xy: must be finite")
    return points


def grid_covering(points_xy: ArrayLike, cell_m: float, margin_m: float) -> GridSpec:
    """The smallest grid of ``cell_m`` cells holding every point with ``margin_m`` to spare."""
    points = _cloud(points_xy)
    lo = points.min(axis=0) - margin_m
    hi = points.max(axis=0) + margin_m
    n_x, n_y = (np.floor((hi - lo) / cell_m).astype(int) + 1).tolist()
    return GridSpec(
        origin_x_m=float(lo[0]), origin_y_m=float(lo[1]), cell_m=cell_m, n_x=n_x, n_y=n_y
    )


def histogram(points_xy: ArrayLike, grid: GridSpec) -> NDArray[np.float64]:
    """The fraction of the points in each cell, (n_x, n_y); every point must lie on the grid."""
    i, j = grid.cell_index(_cloud(points_xy))
    counts = np.bincount(i * grid.n_y + j, minlength=grid.n_x * grid.n_y)
    return (counts / counts.sum()).reshape(grid.shape)


@dataclass(frozen=True, eq=False)
class GridBelief:
    """Cell probabilities w / Z for B envs; ``weights`` and ``mass`` change in place."""

    grid: GridSpec
    subsamples: int
    prior: NDArray[np.float64]  # (n_x, n_y), sums to 1
    weights: NDArray[np.float64]  # (B, n_x, n_y)
    mass: NDArray[np.float64]  # (B,) = weights.sum over cells

    @property
    def batch_size(self) -> int:
        return int(self.mass.shape[0])


@dataclass(frozen=True, eq=False)
class ParticleBelief:
    """Particle probabilities w / Z for B envs; ``weights`` and ``mass`` change in place.

    The particles are indexed by the cells of a finer grid, ``index_split`` of them along each
    axis of a cell of ``grid``, and stored sorted by (cell of ``grid``, index cell in it, row
    major): the particles of index cell (si, sj) of cell c = i * n_y + j start at
    ``index_start[(c * S + si) * S + sj]`` (S = index_split). An update visits only the
    particles of the index cells a step can reach; a cell's particles are one run, for rasters.
    """

    grid: GridSpec
    index_split: int
    points_xy: NDArray[np.float64]  # (N, 2), sorted by index cell
    index_start: NDArray[np.int64]  # (n_x * n_y * S * S + 1,)
    prior: NDArray[np.float64]  # (N,) = 1 / N
    weights: NDArray[np.float64]  # (B, N)
    mass: NDArray[np.float64]  # (B,)

    @property
    def batch_size(self) -> int:
        return int(self.mass.shape[0])


Belief = GridBelief | ParticleBelief


def resolve_kind(config: BeliefConfig, randomised: bool) -> BeliefConfig:
    """``config`` with ``kind: auto`` made particles (fixed scenario) or grid (randomised)."""
    if config.kind != "auto":
        return config
    return config.replace(kind="grid" if randomised else "particles")


def belief_prior(particles_xy: ArrayLike, config: BeliefConfig, batch_size: int) -> Belief:
    """The prior of B envs from a cloud of resting positions (N, 2), metres (kind ``auto``:
    particles, the exact form)."""
    if batch_size < 1:
        raise ValueError(f"batch_size = {batch_size}: must be >= 1")
    points = _cloud(particles_xy)
    grid = grid_covering(points, config.cell_m, config.margin_m)
    mass = np.ones(batch_size)
    if config.kind == "grid":  # "auto" means particles here: a lone cloud is a fixed scenario
        prior = histogram(points, grid)
        weights = np.repeat(prior[None], batch_size, axis=0)  # writable, even for B = 1
        return GridBelief(grid, config.subsamples, prior, weights, mass)
    split = config.index_split
    # each point in its cell as the histogram has it, whatever the split (a point on a cell's
    # edge would otherwise change cells with it), then in the index cell of its offset there
    i, j = grid.cell_index(points)
    along_x = (points[:, 0] - grid.origin_x_m) / grid.cell_m - i
    along_y = (points[:, 1] - grid.origin_y_m) / grid.cell_m - j
    si = np.clip(np.floor(along_x * split).astype(np.int64), 0, split - 1)
    sj = np.clip(np.floor(along_y * split).astype(np.int64), 0, split - 1)
    key = ((i * grid.n_y + j) * split + si) * split + sj
    order = np.argsort(key, kind="stable")
    counts = np.bincount(key, minlength=grid.n_x * grid.n_y * split * split)
    index_start = np.concatenate(([0], np.cumsum(counts))).astype(np.int64)
    prior = np.full(points.shape[0], 1.0 / points.shape[0])
    weights = np.repeat(prior[None], batch_size, axis=0)
    return ParticleBelief(
        grid, split, np.ascontiguousarray(points[order]), index_start, prior, weights, mass
    )


def sample_targets(
    particles_xy: ArrayLike, n: int, rng: np.random.Generator
) -> NDArray[np.float64]:
    """n true targets (n, 2) drawn uniformly from the cloud that made the prior."""
    points = _cloud(particles_xy)
    return points[rng.integers(points.shape[0], size=n)]


def reset_belief(belief: Belief, mask: ArrayLike) -> None:
    """Put the envs where ``mask`` (B,) is true back to the prior, in place."""
    rows = batch_flags("mask", mask, belief.batch_size)
    belief.weights[rows] = belief.prior
    belief.mass[rows] = 1.0


def probabilities(belief: Belief) -> NDArray[np.float64]:
    """p = w / Z per env: (B, n_x, n_y) for a grid, (B, N) for particles (sorted by cell)."""
    scale = 1.0 / belief.mass
    return belief.weights * scale.reshape((-1,) + (1,) * (belief.weights.ndim - 1))


def rasterise(belief: Belief) -> NDArray[np.float64]:
    """The belief as cell probabilities on ``belief.grid``, (B, n_x, n_y), e.g. for observations."""
    if isinstance(belief, GridBelief):
        return probabilities(belief)
    cells = np.empty((belief.batch_size, belief.grid.n_x * belief.grid.n_y))
    _sum_cells(belief.weights, belief.mass, belief.index_start, belief.index_split, cells)
    return cells.reshape((belief.batch_size, *belief.grid.shape))


def update_belief(
    belief: Belief,
    seg_start: ArrayLike,
    seg_end: ArrayLike,
    sensor: Sensor,
    *,
    first_step: bool | ArrayLike = False,
) -> NDArray[np.float64]:
    """Bayes' update of each env's belief after its step ``seg_start -> seg_end`` missed.

    Segments are (B, 2) metres; ``first_step`` as in :func:`~.sensors.detect`. Changes the
    belief in place and returns, per env, the probability mass the step looked at,
    sum_i p_i POD_i = P(detect on this step | not detected before), from which a caller tracks
    the probability of success so far: POS <- POS + (1 - POS) * returned.
    """
    batch = belief.batch_size
    start = batch_points("seg_start", seg_start, batch)
    end = batch_points("seg_end", seg_end, batch)
    first = batch_flags("first_step", first_step, batch)
    grid = belief.grid
    found = np.empty(batch)
    if isinstance(belief, GridBelief):
        _update_grid(
            belief.weights,
            belief.mass,
            grid.origin_x_m,
            grid.origin_y_m,
            grid.cell_m,
            belief.subsamples,
            start,
            end,
            first,
            sensor.kernel,
            found,
        )
    else:
        _update_particles(
            belief.weights,
            belief.mass,
            belief.points_xy,
            belief.index_start,
            belief.index_split,
            grid.origin_x_m,
            grid.origin_y_m,
            grid.cell_m,
            grid.n_y,
            start,
            end,
            first,
            sensor.kernel,
            found,
            np.empty((batch, 0, 0)),
        )
    return found


@_inline
def _segment_distance_sq(rx: float, ry: float, dx: float, dy: float, length_sq: float) -> float:
    """Squared distance of offset (rx, ry) from the segment 0 -> (dx, dy)."""
    t = 0.0
    if length_sq > 0.0:
        t = min(max((rx * dx + ry * dy) / length_sq, 0.0), 1.0)
    return (rx - t * dx) ** 2 + (ry - t * dy) ** 2


@_inline
def _line_distance_sq(rx: float, ry: float, dx: float, dy: float, length_sq: float) -> float:
    """Squared distance of offset (rx, ry) from the line along (dx, dy) (from 0 if no line)."""
    if length_sq == 0.0:
        return rx * rx + ry * ry
    return (rx * dy - ry * dx) ** 2 / length_sq


@_inline
def _cell_pod(
    cx: float,
    cy: float,
    cell_m: float,
    sub: int,
    ax: float,
    ay: float,
    dx: float,
    dy: float,
    length_sq: float,
    sensor: SensorKernel,
    first_step: bool,
) -> float:
    """POD of this step for the cell centred at (cx, cy), from sub x sub points in it."""
    rx, ry = cx - ax, cy - ay  # the centre's offset from seg_start
    if sensor.model == DEFINITE_RANGE:
        return _cell_pass_pod(rx, ry, cell_m, sub, dx, dy, length_sq, sensor, first_step)
    far_sq = (sensor.reach_m + _HALF_DIAGONAL * cell_m) ** 2
    if _segment_distance_sq(rx, ry, dx, dy, length_sq) > far_sq:
        return 0.0
    step = cell_m / sub
    x0 = cx - 0.5 * cell_m + 0.5 * step
    y0 = cy - 0.5 * cell_m + 0.5 * step
    total = 0.0
    for a in range(sub):
        for b in range(sub):
            total += point_pod(
                x0 + a * step, y0 + b * step, ax, ay, dx, dy, length_sq, sensor, first_step
            )
    return total / (sub * sub)


@_inline
def _cell_pass_pod(
    rx: float,
    ry: float,
    cell_m: float,
    sub: int,
    dx: float,
    dy: float,
    length_sq: float,
    sensor: SensorKernel,
    first_step: bool,
) -> float:
    """Definite range on a cell whose centre is (rx, ry) from seg_start: its pass's POD.

    A per-point look in each step would split one pass over a cell into thin crescents, and
    the cell, forgetting which part of it each covered, would be credited 1 - (1 - p_d f)^n for
    n slices of share f instead of p_d n f. So the cell takes one look per pass: when the first
    of its points comes into view (none was at seg_start), for p_d times the share of its points
    within reach of the step's line, which is what a straight pass covers of it.
    """
    reach_m = sensor.reach_m
    reach_sq = reach_m * reach_m
    step = cell_m / sub
    x0 = rx - 0.5 * cell_m + 0.5 * step  # offset of the first sub-sample point
    y0 = ry - 0.5 * cell_m + 0.5 * step
    if not first_step:
        # the sub-sample point nearest seg_start: in view means the cell's pass goes on, the
        # commonest case in a box, so it comes first
        per_m = sub / cell_m
        nx = x0 + step * min(max(int(math.floor(0.5 - x0 * per_m)), 0), sub - 1)
        ny = y0 + step * min(max(int(math.floor(0.5 - y0 * per_m)), 0), sub - 1)
        if nx * nx + ny * ny <= reach_sq:
            return 0.0
    half_diagonal = _HALF_DIAGONAL * cell_m
    centre_sq = _segment_distance_sq(rx, ry, dx, dy, length_sq)
    if centre_sq > (reach_m + half_diagonal) ** 2:
        return 0.0
    inner = reach_m - half_diagonal  # a cell whose centre is this near lies wholly in reach
    near = inner >= 0.0 and centre_sq <= inner * inner
    if near and _line_distance_sq(rx, ry, dx, dy, length_sq) <= inner * inner:
        return sensor.detection_probability
    # within reach of the line: |cross| <= reach |d|, or of the point where there is no line
    line = length_sq > 0.0
    bound_sq = reach_sq * length_sq if line else reach_sq
    touched = near
    covered = 0
    for a in range(sub):
        px = x0 + a * step
        for b in range(sub):
            py = y0 + b * step
            lateral_sq = (px * dy - py * dx) ** 2 if line else px * px + py * py
            if lateral_sq <= bound_sq:
                covered += 1
                # a point near the segment is near its line: only those need the test
                if not touched:
                    touched = _segment_distance_sq(px, py, dx, dy, length_sq) <= reach_sq
    return sensor.detection_probability * covered / (sub * sub) if touched else 0.0


@_inline
def _cell_range(lo: float, hi: float, origin: float, cell_m: float, n: int) -> tuple[int, int]:
    """First and last cell index along one axis overlapping [lo, hi], clipped to the grid."""
    first = max(int(math.floor((lo - origin) / cell_m)), 0)
    last = min(int(math.floor((hi - origin) / cell_m)), n - 1)
    return first, last


@_inline
def _span(lo: float, hi: float, origin: float, cell_m: float, n: int) -> tuple[int, int]:
    """:func:`_cell_range` of [lo, hi], or the empty range (1, 0) if lo > hi."""
    if lo > hi:
        return 1, 0
    return _cell_range(lo, hi, origin, cell_m, n)


@_jit
def _settle_mass(weights_row: np.ndarray, mass: np.ndarray, k: int, found_weight: float) -> float:
    """Z <- Z - found; returns the found probability. Renormalises the row when Z gets small."""
    before = mass[k]
    after = before - found_weight
    if after < _RENORMALISE_BELOW:
        weights_row /= weights_row.sum()
        after = 1.0
    mass[k] = after
    return found_weight / before


@_jit
def _update_grid(
    weights: np.ndarray,
    mass: np.ndarray,
    origin_x: float,
    origin_y: float,
    cell_m: float,
    sub: int,
    seg_start: np.ndarray,
    seg_end: np.ndarray,
    first_step: np.ndarray,
    sensor: SensorKernel,
    found: np.ndarray,
) -> None:
    for k in range(weights.shape[0]):
        found[k] = update_grid_row(
            weights[k], mass, k, origin_x, origin_y, cell_m, sub, seg_start[k, 0],
            seg_start[k, 1], seg_end[k, 0], seg_end[k, 1], first_step[k], sensor,
        )  # fmt: skip


@_jit
def update_grid_row(
    weights_row: np.ndarray,  # (n_x, n_y) env k's weights
    mass: np.ndarray,  # (B,)
    k: int,
    origin_x: float,
    origin_y: float,
    cell_m: float,
    sub: int,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    first_step: bool,
    sensor: SensorKernel,
) -> float:
    """One env's update for the step (ax, ay) -> (bx, by); returns the found probability."""
    n_x, n_y = weights_row.shape
    reach_m = sensor.reach_m
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    i0, i1 = _cell_range(min(ax, bx) - reach_m, max(ax, bx) + reach_m, origin_x, cell_m, n_x)
    j0, j1 = _cell_range(min(ay, by) - reach_m, max(ay, by) + reach_m, origin_y, cell_m, n_y)
    found_weight = 0.0
    for i in range(i0, i1 + 1):
        cx = origin_x + (i + 0.5) * cell_m
        for j in range(j0, j1 + 1):
            cy = origin_y + (j + 0.5) * cell_m
            # geometry first: most cells of the box are out of reach or mid-pass, and
            # leaving their weights untouched spares the memory traffic
            pod = _cell_pod(cx, cy, cell_m, sub, ax, ay, dx, dy, length_sq, sensor, first_step)
            if pod > 0.0:
                w = weights_row[i, j]
                pod = min(pod, _MAX_POD)
                found_weight += w * pod
                weights_row[i, j] = w * (1.0 - pod)
    return _settle_mass(weights_row, mass, k, found_weight)


# particles tested per pass of the definite-range update, whose newly covered ones are listed
# first: the test then has no branch to mispredict, and a weight is read only when looked at
CHUNK = 64


@_jit
def _update_particles(
    weights: np.ndarray,
    mass: np.ndarray,
    points: np.ndarray,
    index_start: np.ndarray,
    split: int,
    origin_x: float,
    origin_y: float,
    cell_m: float,
    n_y: int,
    seg_start: np.ndarray,
    seg_end: np.ndarray,
    first_step: np.ndarray,
    sensor: SensorKernel,
    found: np.ndarray,
    raster: np.ndarray,
) -> None:
    """``raster`` (B, n_x, n_y) of cell masses is kept up to date with the weights, or is a
    (B, 0, 0) dummy: the envs observe it, and subtracting what a step found is cheaper than
    summing the cells again."""
    scratch = np.empty(CHUNK, dtype=np.int64)
    for k in range(weights.shape[0]):
        found[k] = update_particle_row(
            weights[k], mass, k, raster[k], points, index_start, split, origin_x, origin_y,
            cell_m, n_y, seg_start[k, 0], seg_start[k, 1], seg_end[k, 0], seg_end[k, 1],
            first_step[k], sensor, scratch,
        )  # fmt: skip


@_jit
def update_particle_row(
    weights_row: np.ndarray,  # (N,) env k's weights
    mass: np.ndarray,  # (B,)
    k: int,
    raster_row: np.ndarray,  # (n_x, n_y) env k's cell masses, or (0, 0): not kept
    points: np.ndarray,
    index_start: np.ndarray,
    split: int,
    origin_x: float,
    origin_y: float,
    cell_m: float,
    n_y: int,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    first_step: bool,
    sensor: SensorKernel,
    scratch: np.ndarray,  # (CHUNK,) int64 workspace
) -> float:
    """One env's update for the step (ax, ay) -> (bx, by); returns the found probability.

    A definite-range step after the first newly covers only a crescent (``sensors``): its
    index rows are cut to the parts of the rectangle {0 < s <= |d| + R, |l| <= R} (s along the
    step from seg_start, l across it) outside the disc at seg_start: half the particles of the
    step's bounding box, for the shipped policy's legs. Other steps visit the whole box.
    """
    n_fine_x = (index_start.shape[0] - 1) // (n_y * split)
    n_fine_y = n_y * split
    fine_m = cell_m / split
    reach_m = sensor.reach_m
    dx, dy = bx - ax, by - ay
    length_sq = dx * dx + dy * dy
    found_weight = 0.0
    if sensor.model != DEFINITE_RANGE or first_step:
        reach_out = reach_m + _MARGIN_M
        i0, i1 = _cell_range(
            min(ax, bx) - reach_out, max(ax, bx) + reach_out, origin_x, fine_m, n_fine_x
        )
        j0, j1 = _cell_range(
            min(ay, by) - reach_out, max(ay, by) + reach_out, origin_y, fine_m, n_fine_y
        )
        for i in range(i0, i1 + 1):
            found_weight += _visit_row(
                weights_row, raster_row, points, index_start, split, n_y, i, j0, j1, ax, ay,
                dx, dy, length_sq, sensor, first_step, scratch,
            )  # fmt: skip
        return _settle_mass(weights_row, mass, k, found_weight)
    if length_sq == 0.0:
        return _settle_mass(weights_row, mass, k, 0.0)  # hovering: nothing comes into view
    # Offsets from seg_start. The rectangle's corners, and its top and bottom edges as lines
    # y = a + b x: the pair of sides across the step (s = 0, s = |d| + R) and the pair along it
    # (l = +-R). A pair nearly parallel to x bounds only the rows, which the corners give.
    length = math.sqrt(length_sq)
    ux, uy = dx / length, dy / length
    front = length + reach_m
    x_min, x_max, x_top, x_bottom = math.inf, -math.inf, 0.0, 0.0
    y_top, y_bottom = -math.inf, math.inf
    for corner in range(4):
        s = front if corner < 2 else 0.0
        lat = reach_m if corner % 2 == 0 else -reach_m
        cx, cy = s * ux - lat * uy, s * uy + lat * ux
        x_min, x_max = min(x_min, cx), max(x_max, cx)
        if cy > y_top:
            x_top, y_top = cx, cy
        if cy < y_bottom:
            x_bottom, y_bottom = cx, cy
    top_a, top_b, bottom_a, bottom_b = _edge_lines(ux, uy, front, 0.0)
    side_top_a, side_top_b, side_bottom_a, side_bottom_b = _edge_lines(-uy, ux, reach_m, -reach_m)
    i0, i1 = _cell_range(
        ax + x_min - _MARGIN_M, ax + x_max + _MARGIN_M, origin_x, fine_m, n_fine_x
    )
    for i in range(i0, i1 + 1):
        xa = origin_x + i * fine_m - ax - _MARGIN_M  # the row's x range, from seg_start
        xb = xa + fine_m + 2.0 * _MARGIN_M
        # the edges are concave (top) and convex (bottom): their extremes over the row lie
        # at its point nearest the corner that tops (bottoms) the rectangle
        at = min(max(x_top, xa), xb)
        y_hi = min(top_a + top_b * at, side_top_a + side_top_b * at) + _MARGIN_M
        at = min(max(x_bottom, xa), xb)
        y_lo = max(bottom_a + bottom_b * at, side_bottom_a + side_bottom_b * at) - _MARGIN_M
        # the chord of the disc at seg_start that the row holds at every x of it: in view
        far = max(abs(xa), abs(xb))
        gap = math.sqrt(reach_m * reach_m - far * far) - _MARGIN_M if far < reach_m else 0.0
        # the row's cells left and right of the chord (one range where there is none)
        if gap > 0.0:
            j0, j1 = _span(ay + y_lo, ay + min(y_hi, -gap), origin_y, fine_m, n_fine_y)
            k0, k1 = _span(ay + max(y_lo, gap), ay + y_hi, origin_y, fine_m, n_fine_y)
            if j0 <= j1 and k0 <= k1 and k0 <= j1 + 1:  # they meet: each cell visited once
                j1, k0, k1 = k1, 1, 0
        else:
            j0, j1 = _span(ay + y_lo, ay + y_hi, origin_y, fine_m, n_fine_y)
            k0, k1 = 1, 0
        found_weight += _visit_row(
            weights_row, raster_row, points, index_start, split, n_y, i, j0, j1, ax, ay, dx,
            dy, length_sq, sensor, first_step, scratch,
        )  # fmt: skip
        found_weight += _visit_row(
            weights_row, raster_row, points, index_start, split, n_y, i, k0, k1, ax, ay, dx,
            dy, length_sq, sensor, first_step, scratch,
        )  # fmt: skip
    return _settle_mass(weights_row, mass, k, found_weight)


@_inline
def _edge_lines(
    along_x: float, along_y: float, upper: float, lower: float
) -> tuple[float, float, float, float]:
    """Two parallel sides along_x x + along_y y = c (c = upper, lower) as the rectangle's top
    and bottom lines y = a + b x: (top a, b, bottom a, b); unbounded if along_y is ~0."""
    if abs(along_y) < _PARALLEL:
        return math.inf, 0.0, -math.inf, 0.0
    if along_y < 0.0:
        upper, lower = lower, upper
    return upper / along_y, -along_x / along_y, lower / along_y, -along_x / along_y


@_inline
def _visit_row(
    weights_row: np.ndarray, raster_row: np.ndarray, points: np.ndarray,
    index_start: np.ndarray, split: int, n_y: int, i: int, j0: int, j1: int, ax: float,
    ay: float, dx: float, dy: float, length_sq: float, sensor: SensorKernel, first_step: bool,
    scratch: np.ndarray,
) -> float:  # fmt: skip
    """Update the particles of index cells j0..j1 of index row i; returns the weight found."""
    if j0 > j1:
        return 0.0
    track = raster_row.shape[0] > 0
    reach_sq = sensor.reach_m * sensor.reach_m
    pod_definite = min(sensor.detection_probability, _MAX_POD)
    row = i // split * n_y
    si = i % split
    found_weight = 0.0
    for cj in range(j0 // split, j1 // split + 1):
        # the index cells of this row in cell (i // split, cj) hold one run of particles
        first = ((row + cj) * split + si) * split
        lo = index_start[first + max(j0 - cj * split, 0)]
        hi = index_start[first + min(j1 - cj * split, split - 1) + 1]
        run_found = 0.0
        if sensor.model == DEFINITE_RANGE:
            for chunk in range(lo, hi, CHUNK):
                covered = 0
                for n in range(chunk, min(chunk + CHUNK, hi)):
                    scratch[covered] = n
                    covered += newly_covered(
                        points[n, 0] - ax, points[n, 1] - ay, dx, dy, length_sq, reach_sq,
                        first_step,
                    )  # fmt: skip
                for c in range(covered):
                    n = scratch[c]
                    w = weights_row[n]
                    run_found += w * pod_definite
                    weights_row[n] = w * (1.0 - pod_definite)
        else:
            for n in range(lo, hi):
                pod = point_pod(
                    points[n, 0], points[n, 1], ax, ay, dx, dy, length_sq, sensor, first_step
                )
                if pod > 0.0:  # geometry first: a weight is read only when looked at
                    w = weights_row[n]
                    pod = min(pod, _MAX_POD)
                    run_found += w * pod
                    weights_row[n] = w * (1.0 - pod)
        found_weight += run_found
        if track:
            raster_row[i // split, cj] -= run_found
    return found_weight


@_inline
def cell_mass(weights: np.ndarray, e: int, index_start: np.ndarray, split: int, c: int) -> float:
    """The total weight of env e's particles in cell c of the belief's grid."""
    total = 0.0
    for n in range(index_start[c * split * split], index_start[(c + 1) * split * split]):
        total += weights[e, n]
    return total


@_jit
def _sum_cells(
    weights: np.ndarray, mass: np.ndarray, index_start: np.ndarray, split: int, out: np.ndarray
) -> None:
    for k in range(weights.shape[0]):
        scale = 1.0 / mass[k]
        for c in range(out.shape[1]):
            out[k, c] = cell_mass(weights, k, index_start, split, c) * scale
