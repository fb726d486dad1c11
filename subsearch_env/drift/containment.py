"""The resting cloud as a search-planning product: a probability grid and containment regions.

:func:`probability_grid` bins the resting positions on square cells whose side is a 1-2-5
number of metres, chosen so the central 99 % of the cloud spans about :data:`TARGET_CELLS`
cells a side; a cell's ``probability`` is its share of the particles. The ``density`` beside
it is a binned kernel density estimate: the histogram convolved with a Gaussian whose width on
each axis is Scott's rule, h = n^(-1/6) sigma (Scott 1992), over a margin wide enough that no
mass is lost at the grid's edge.

The p containment region is the highest-density region of that density, where it exceeds the
level f_p that the density at a share p of the particles exceeds (Hyndman 1996, "Computing
and graphing highest density regions": f_p is the (1 - p) quantile of the density at the
sample points), so that it holds p of the simulated resting positions. Its outline is the
density's contour at f_p (:meth:`ProbabilityGrid.region`, contoured by ``contourpy``,
matplotlib's contouring, as shapely polygons, holes included). Regions are in metres, shapely
x east and y north of the host ship, so that they map onto (lon, lat) in that order.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["CONTAINMENT_SHARES", "TARGET_CELLS", "ProbabilityGrid", "probability_grid"]

CONTAINMENT_SHARES = (0.5, 0.9, 0.95)
TARGET_CELLS = 60  # cells across the central 99 % of the cloud
MAX_CELLS = 1500  # a side, however far a stray particle lies: coarser cells past it
_MARGIN_SIGMAS = 4.0  # the smoothing kernel's reach beyond the outermost particle


def _nice_cell_m(span_m: float) -> float:
    """The smallest 1-2-5 number of metres at least ``span_m`` / TARGET_CELLS (1 m at least)."""
    raw = max(span_m / TARGET_CELLS, 1.0)
    decade = 10.0 ** math.floor(math.log10(raw))
    return next(f * decade for f in (1.0, 2.0, 5.0, 10.0) if f * decade >= raw * (1 - 1e-12))


@dataclass(frozen=True, eq=False)
class ProbabilityGrid:
    """The cloud binned on square cells: rows run north, columns east (metres from the ship)."""

    north_edges_m: NDArray[np.float64]  # (R + 1,)
    east_edges_m: NDArray[np.float64]  # (C + 1,)
    probability: NDArray[np.float64]  # (R, C) share of the particles in each cell; sums to 1
    density: NDArray[np.float64]  # (R, C) the smoothed probability of each cell; sums to 1
    n_particles: int
    bandwidth_m: tuple[float, float]  # the kernel's width (north, east)
    point_density: NDArray[np.float64]  # (N,) the density at each particle, interpolated

    @property
    def cell_m(self) -> float:
        return float(self.north_edges_m[1] - self.north_edges_m[0])

    @property
    def north_centres_m(self) -> NDArray[np.float64]:
        return 0.5 * (self.north_edges_m[1:] + self.north_edges_m[:-1])

    @property
    def east_centres_m(self) -> NDArray[np.float64]:
        return 0.5 * (self.east_edges_m[1:] + self.east_edges_m[:-1])

    def level(self, share: float) -> float:
        """The density f_p of the ``share`` region: exceeded at that share of the particles."""
        if not 0.0 < share < 1.0:
            raise ValueError(f"share = {share!r}: must be in (0, 1)")
        return float(np.quantile(self.point_density, 1.0 - share))

    def region(self, share: float):  # noqa: ANN201 - a shapely (Multi)Polygon
        """The ``share`` containment region, a shapely (Multi)Polygon in metres (x east, y
        north), exterior rings counter-clockwise and holes clockwise."""
        import contourpy
        from shapely.geometry import MultiPolygon, Polygon
        from shapely.geometry.polygon import orient

        level = self.level(share)
        generator = contourpy.contour_generator(
            self.east_centres_m, self.north_centres_m, self.density, fill_type="OuterOffset"
        )
        points, offsets = generator.filled(level, max(float(self.density.max()), level) * 2.0)
        polygons = []
        for ring_points, ring_offsets in zip(points, offsets):
            rings = [ring_points[a:b] for a, b in zip(ring_offsets[:-1], ring_offsets[1:])]
            polygon = Polygon(rings[0], rings[1:])
            if not polygon.is_empty and polygon.area > 0.0:
                polygons.append(orient(polygon, sign=1.0))
        return polygons[0] if len(polygons) == 1 else MultiPolygon(polygons)

    def share_inside(self, region, north_m: ArrayLike, east_m: ArrayLike) -> float:  # noqa: ANN001
        """The share of the points (metres north, east) that lie in ``region``."""
        import shapely

        inside = shapely.contains_xy(region, np.asarray(east_m), np.asarray(north_m))
        return float(np.mean(inside)) if inside.size else 0.0


def probability_grid(positions_m: ArrayLike) -> ProbabilityGrid:
    """The probability grid of resting positions (N, 2+): metres north, east of the ship."""
    from scipy.interpolate import RegularGridInterpolator
    from scipy.ndimage import gaussian_filter

    xy = np.asarray(positions_m, dtype=np.float64)[:, :2]
    if xy.ndim != 2 or len(xy) < 2 or not np.isfinite(xy).all():
        raise ValueError(f"positions_m: needs at least 2 finite (north, east) rows, got {xy.shape}")
    n = len(xy)
    low, high = np.percentile(xy, [0.5, 99.5], axis=0)
    cell_m = _nice_cell_m(float(max((high - low).max(), 1.0)))
    # Scott's rule; a cloud collapsed onto a line or a point still gets a cell's width
    sigma_m = np.maximum(n ** (-1.0 / 6.0) * xy.std(axis=0), cell_m)
    margin_m = _MARGIN_SIGMAS * sigma_m + cell_m
    lo, hi = xy.min(axis=0) - margin_m, xy.max(axis=0) + margin_m
    while ((hi - lo) / cell_m).max() > MAX_CELLS:
        cell_m = _nice_cell_m(cell_m * TARGET_CELLS * 2.0)
    # edges on multiples of the cell, so grids of clouds of one sea line up
    start = np.floor(lo / cell_m) * cell_m
    cells = np.ceil((hi - start) / cell_m).astype(int)
    north_edges = start[0] + cell_m * np.arange(cells[0] + 1)
    east_edges = start[1] + cell_m * np.arange(cells[1] + 1)
    counts, _, _ = np.histogram2d(xy[:, 0], xy[:, 1], bins=[north_edges, east_edges])
    probability = counts / n
    density = gaussian_filter(probability, sigma=sigma_m / cell_m, mode="constant", truncate=4.0)
    density /= density.sum()
    north_centres = 0.5 * (north_edges[1:] + north_edges[:-1])
    east_centres = 0.5 * (east_edges[1:] + east_edges[:-1])
    # linear between the cells' centres, as the contour is drawn
    at_points = RegularGridInterpolator(
        (north_centres, east_centres), density, bounds_error=False, fill_value=0.0
    )(xy)
    return ProbabilityGrid(
        north_edges_m=north_edges,
        east_edges_m=east_edges,
        probability=probability,
        density=density,
        n_particles=n,
        bandwidth_m=(float(sigma_m[0]), float(sigma_m[1])),
        point_density=at_points,
    )
