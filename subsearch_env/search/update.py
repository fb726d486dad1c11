"""The compiled Bayesian updates of a belief after a missed look (``belief``'s model).

Per env: w_j <- w_j (1 - POD_j) over the cells (grid) or particles a step can reach, and
Z <- Z - sum_j w_j POD_j, with the same sensor model as the true target's detection
(``sensors``). :mod:`.belief` states the model, its exactness and its limits; this module is
its hot path, inlined into the env's step (``envs.core``).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .sensors import DEFINITE_RANGE, SensorKernel, newly_covered, point_pod

__all__ = [
    "CHUNK",
    "MAX_POD",
    "cell_mass",
    "sum_cells",
    "update_grid",
    "update_grid_row",
    "update_particle_row",
    "update_particles",
]

MAX_POD = 1.0 - 1e-12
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
def update_grid(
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
                pod = min(pod, MAX_POD)
                found_weight += w * pod
                weights_row[i, j] = w * (1.0 - pod)
    return _settle_mass(weights_row, mass, k, found_weight)


# particles tested per pass of the definite-range update, whose newly covered ones are listed
# first: the test then has no branch to mispredict, and a weight is read only when looked at
CHUNK = 64


@_jit
def update_particles(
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
    pod_definite = min(sensor.detection_probability, MAX_POD)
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
                    pod = min(pod, MAX_POD)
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
def sum_cells(
    weights: np.ndarray, mass: np.ndarray, index_start: np.ndarray, split: int, out: np.ndarray
) -> None:
    for k in range(weights.shape[0]):
        scale = 1.0 / mass[k]
        for c in range(out.shape[1]):
            out[k, c] = cell_mass(weights, k, index_start, split, c) * scale
