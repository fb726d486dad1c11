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

from dataclasses import dataclass
from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..config import Config, ConfigError, bounded
from ..resources import check_bytes, format_bytes
from .sensors import Sensor, batch_flags, batch_points
from .update import sum_cells, update_grid, update_particles

__all__ = [
    "Belief",
    "BeliefConfig",
    "GridBelief",
    "GridSpec",
    "ParticleBelief",
    "belief_prior",
    "grid_covering",
    "histogram",
    "particle_belief",
    "probabilities",
    "rasterise",
    "reset_belief",
    "resolve_kind",
    "sample_targets",
    "update_belief",
]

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


# Cells of a belief grid: every env holds a float64 weight per cell and the observation
# rasters as many again, 128 MiB an env at the bound (a 10 km cloud in 2.5 m cells).
MAX_GRID_CELLS = 1 << 24


def grid_covering(points_xy: ArrayLike, cell_m: float, margin_m: float) -> GridSpec:
    """The smallest grid of ``cell_m`` cells holding every point with ``margin_m`` to spare;
    ConfigError, before anything is allocated, if it has more than MAX_GRID_CELLS cells."""
    points = _cloud(points_xy)
    lo = points.min(axis=0) - margin_m
    hi = points.max(axis=0) + margin_m
    shape = np.floor((hi - lo) / cell_m) + 1
    n_cells = float(shape[0] * shape[1])
    if not n_cells <= MAX_GRID_CELLS:
        raise ConfigError(
            f"belief.cell_m = {cell_m!r}: a grid of {shape[0]:.3g} x {shape[1]:.3g} cells over "
            f"the cloud and margin_m = {margin_m:g}, {format_bytes(8 * n_cells)} a belief; at "
            f"most {MAX_GRID_CELLS:.3g} cells (cell_m >= "
            f"{cell_m * np.sqrt(n_cells / MAX_GRID_CELLS):.3g} m)"
        )
    n_x, n_y = shape.astype(int).tolist()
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
    """The prior of B envs from a cloud of resting positions (N, 2), metres, on the grid that
    covers it (kind ``auto``: particles, the exact form)."""
    if batch_size < 1:
        raise ValueError(f"batch_size = {batch_size}: must be >= 1")
    points = _cloud(particles_xy)
    grid = grid_covering(points, config.cell_m, config.margin_m)
    per_env = grid.n_x * grid.n_y if config.kind == "grid" else points.shape[0]
    check_bytes(
        "batch_size", batch_size, f"beliefs of {per_env} weights each", 8.0 * batch_size * per_env
    )
    if config.kind == "grid":  # "auto" means particles here: a lone cloud is a fixed scenario
        prior = histogram(points, grid)
        weights = np.repeat(prior[None], batch_size, axis=0)  # writable, even for B = 1
        return GridBelief(grid, config.subsamples, prior, weights, np.ones(batch_size))
    return particle_belief(points, grid, config.index_split, batch_size)


def particle_belief(
    particles_xy: ArrayLike, grid: GridSpec, split: int, batch_size: int
) -> ParticleBelief:
    """The particle prior of B envs on ``grid``, every point of which must lie on it, indexed
    by ``split`` x ``split`` index cells a cell."""
    points = _cloud(particles_xy)
    # each point in its cell as the histogram has it, whatever the split (a point on a cell's
    # edge would otherwise change cells with it), then in the index cell of its offset there
    i, j = grid.cell_index(points)
    along_x = (points[:, 0] - grid.origin_x_m) / grid.cell_m - i
    along_y = (points[:, 1] - grid.origin_y_m) / grid.cell_m - j
    si = np.clip(np.floor(along_x * split).astype(np.int64), 0, split - 1)
    sj = np.clip(np.floor(along_y * split).astype(np.int64), 0, split - 1)
    n_index = grid.n_x * grid.n_y * split * split
    check_bytes(
        "belief.index_split", split, f"a particle index of {n_index} cells", 8.0 * n_index,
        "lower index_split or raise cell_m",
    )  # fmt: skip
    key = ((i * grid.n_y + j) * split + si) * split + sj
    order = np.argsort(key, kind="stable")
    counts = np.bincount(key, minlength=grid.n_x * grid.n_y * split * split)
    index_start = np.concatenate(([0], np.cumsum(counts))).astype(np.int64)
    prior = np.full(points.shape[0], 1.0 / points.shape[0])
    weights = np.repeat(prior[None], batch_size, axis=0)
    return ParticleBelief(
        grid, split, np.ascontiguousarray(points[order]), index_start, prior, weights,
        np.ones(batch_size),
    )  # fmt: skip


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
    sum_cells(belief.weights, belief.mass, belief.index_start, belief.index_split, cells)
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
        update_grid(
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
        update_particles(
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
