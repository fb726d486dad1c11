"""Sensor models: what one time step of a search path detects (batch-first).

A time step moves the searcher's sensor footprint in a straight line from ``seg_start`` to
``seg_end`` (metres, local NED frame: x north, y east). Detection is judged against that whole
segment, not its end point, so no gaps open between steps at any speed.

Definite range ("cookie-cutter"). A sensor looking down from altitude h with beam half-angle theta
sees a disc of radius h tan(theta): the paper's swath W = 2 h tan(theta) (§5.3.2, eq 11). A
target inside it is detected with probability p_d per *pass*. The region a step newly covers is
the capsule of the segment (points within h tan(theta) of it) less the disc at ``seg_start``,
which the previous step already had in view. Consecutive steps therefore tile the swept strip
exactly, turns included: a target gets one look each time it enters the footprint, however
finely the path is cut into steps. On the first step after the sensor comes on station there is
no previous step, and ``first_step=True`` lets the disc at ``seg_start`` count too.

Inverse cube (Koopman). The glimpse rate on a target at slant range r goes as r^-3 (the solid
angle a target subtends from height). Search effort is track length, as in Koopman's W*L: the
hazard per metre of track is q / r^3 out to a cut-off range R, zero beyond, and a step detects
with POD = 1 - exp(-q * integral ds / r^3) along its segment. Hazards add, so any split of a path
into steps gives the same POD. A straight track at lateral distance x gives the lateral-range
curve l(x) = 1 - exp(-2 q sqrt(R^2 - x^2) / (x^2 R)), which tends to Koopman's
1 - exp(-2 q / x^2) (sweep width 2 sqrt(2 pi q)) as R grows. We cut the tail at
R = ``cutoff_factor`` * h tan(theta) to keep env.step local, and calibrate q so that the cut
curve still has sweep width p_d * 2 h tan(theta): both models of a device then spend the same
search effort and differ only in shape (for this model p_d scales the sweep width; l(0) = 1).

Sweep width W = integral l(x) dx is p_d * 2 h tan(theta) for both models by construction;
:func:`numeric_sweep_width_m` integrates the curve to check it, and
:func:`inverse_cube_sweep_width_m` gives the closed form of the uncut law.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Literal, NamedTuple

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import integrate, optimize

from ..config import Config, bounded

__all__ = [
    "DEFINITE_RANGE",
    "INVERSE_CUBE",
    "Sensor",
    "SensorKernel",
    "detect",
    "inverse_cube_sweep_width_m",
    "newly_covered",
    "numeric_sweep_width_m",
    "point_pod",
]

DEFINITE_RANGE = 0
INVERSE_CUBE = 1
_MODEL_CODES = {"definite_range": DEFINITE_RANGE, "inverse_cube": INVERSE_CUBE}
# every division in the kernels is guarded, so numpy's error model spares the checks
_jit = numba.njit(cache=True, error_model="numpy")
# per particle or cell: inlined into the loops that call them, where a call costs as much as
# the arithmetic
_inline = numba.njit(cache=True, error_model="numpy", inline="always")


class SensorKernel(NamedTuple):
    """A sensor as the compiled kernels see it."""

    model: int
    reach_m: float  # no detection beyond this distance from the segment
    detection_probability: float  # p_d per pass (definite range)
    hazard_m2: float  # q of the hazard q / r^3 per metre of track (inverse cube)


@dataclass(frozen=True)
class Sensor(Config):
    """A downward-looking search sensor and its lateral-range model (module docstring)."""

    model: Literal["definite_range", "inverse_cube"] = "definite_range"
    altitude_m: float = bounded(20.0, gt=0.0)
    beam_half_angle_deg: float = bounded(60.0, gt=0.0, lt=90.0)
    # below 1 % per pass a sensor is no search sensor (and the inverse-cube fit degenerates)
    detection_probability: float = bounded(1.0, ge=0.01, le=1.0)
    cutoff_factor: float = bounded(3.0, ge=1.5, le=100.0)  # inverse cube only: R / (h tan theta)

    @property
    def swath_width_m(self) -> float:
        """W = 2 h tan(theta), the footprint's diameter (§5.3.2)."""
        return 2.0 * self.altitude_m * math.tan(math.radians(self.beam_half_angle_deg))

    @property
    def sweep_width_m(self) -> float:
        """Effective sweep width, integral of l(x) dx = p_d * 2 h tan(theta) (both models)."""
        return self.detection_probability * self.swath_width_m

    @property
    def reach_m(self) -> float:
        """The largest distance from the track at which a target can be detected."""
        half_swath_m = 0.5 * self.swath_width_m
        return half_swath_m if self.model == "definite_range" else self.cutoff_factor * half_swath_m

    @functools.cached_property
    def hazard_m2(self) -> float:
        """q of the inverse-cube hazard q / r^3 per metre of track; 0 for definite range."""
        if self.model == "definite_range":
            return 0.0
        # Sweep width over reach depends only on kappa = 2 q / R^2, so one root in kappa does.
        kappa = _inverse_cube_kappa(self.detection_probability / self.cutoff_factor)
        return 0.5 * kappa * self.reach_m**2

    @functools.cached_property
    def kernel(self) -> SensorKernel:
        """The parameters the compiled kernels take."""
        return SensorKernel(
            _MODEL_CODES[self.model], self.reach_m, self.detection_probability, self.hazard_m2
        )

    def lateral_range(self, lateral_m: ArrayLike) -> NDArray[np.float64]:
        """l(x): POD of one pass of an infinite straight track at lateral distance x (m)."""
        x = np.abs(np.asarray(lateral_m, dtype=np.float64))
        reach = self.reach_m
        if self.model == "definite_range":
            return np.where(x <= reach, self.detection_probability, 0.0)
        inside = x < reach
        xs = np.where(inside, x, reach)
        with np.errstate(divide="ignore"):
            exponent = 2.0 * self.hazard_m2 * np.sqrt(reach**2 - xs**2) / (xs**2 * reach)
        return np.where(inside, -np.expm1(-exponent), 0.0)


def _cut_inverse_cube_integral(kappa: float) -> float:
    """integral_0^1 (1 - exp(-kappa sqrt(1 - u^2) / u^2)) du: half the sweep width over R."""

    def integrand(u: float) -> float:
        return 1.0 if u == 0.0 else -math.expm1(-kappa * math.sqrt(1.0 - u * u) / (u * u))

    # the integrand falls from 1 to 0 around u = sqrt(kappa): tell quad where
    knee = (math.sqrt(kappa),) if kappa < 1.0 else None
    return integrate.quad(integrand, 0.0, 1.0, points=knee, epsabs=0.0, epsrel=1e-11, limit=200)[0]


@functools.lru_cache(maxsize=64)
def _inverse_cube_kappa(target: float) -> float:
    """The kappa at which the cut inverse-cube curve's half sweep width over R equals target."""
    # The cut integral lies below sqrt(pi kappa) (the uncut law's) and reaches 0.98 at kappa = 8,
    # while target <= 1 / 1.5: the bracket holds the root.
    log_kappa = optimize.brentq(
        lambda lk: _cut_inverse_cube_integral(math.exp(lk)) - target,
        math.log(target * target / (4.0 * math.pi)),
        math.log(8.0),
        xtol=1e-13,
    )
    return math.exp(log_kappa)


def inverse_cube_sweep_width_m(hazard_m2: float) -> float:
    """Sweep width of the uncut inverse-cube law l(x) = 1 - exp(-2 q / x^2): 2 sqrt(2 pi q)."""
    return 2.0 * math.sqrt(2.0 * math.pi * hazard_m2)


def numeric_sweep_width_m(sensor: Sensor) -> float:
    """Sweep width W = integral of l(x) dx, by quadrature of the lateral-range curve."""
    reach = sensor.reach_m
    # the inverse-cube curve falls from 1 to 0 around x = sqrt(2 q): tell quad where
    knee = math.sqrt(2.0 * sensor.hazard_m2)
    half = integrate.quad(
        lambda x: float(sensor.lateral_range(x)),
        0.0,
        reach,
        points=(knee,) if 0.0 < knee < reach else None,
        epsabs=0.0,
        epsrel=1e-11,
        limit=200,
    )[0]
    return 2.0 * half


@_inline
def _track_integral(x2: float, s0: float, s1: float) -> float:
    """integral_{s0}^{s1} ds / (x^2 + s^2)^(3/2) for s0 < s1, without cancellation."""
    a = math.sqrt(x2 + s0 * s0)
    b = math.sqrt(x2 + s1 * s1)
    if s0 * s1 <= 0.0:  # the closest approach lies on the segment: both terms add
        if x2 == 0.0:
            return math.inf
        return (s1 / b - s0 / a) / x2
    # s1/b - s0/a rewritten so that nothing cancels when x is tiny
    return (s1 * s1 - s0 * s0) / (a * b * (s1 * a + s0 * b))


@_inline
def newly_covered(
    rx: float, ry: float, dx: float, dy: float, length_sq: float, reach_sq: float, first_step: bool
) -> bool:
    """Definite range: is offset (rx, ry) from seg_start in the region the step a -> a + (dx, dy)
    newly covers (within reach of the segment, and not in view at seg_start unless
    ``first_step``)?

    Written without division or branches: the belief's particle update runs it on every
    particle near a step, and the detection test of a true target runs the same predicate.
    """
    start_sq = rx * rx + ry * ry
    along = rx * dx + ry * dy  # |d| times the projection on the segment
    cross = rx * dy - ry * dx  # |d| times the lateral offset
    beside = (cross * cross <= reach_sq * length_sq) & (along > 0.0) & (along < length_sq)
    beyond = (start_sq - 2.0 * along + length_sq <= reach_sq) & (along >= length_sq)
    in_view = start_sq <= reach_sq  # at seg_start: the previous step counted this pass
    return (beside | beyond | (first_step & in_view)) & (first_step | (not in_view))


@_inline
def point_pod(
    px: float,
    py: float,
    ax: float,
    ay: float,
    dx: float,
    dy: float,
    length_sq: float,
    sensor: SensorKernel,
    first_step: bool,
) -> float:
    """POD of a target at (px, py) for the step a -> a + (dx, dy), length_sq = dx^2 + dy^2."""
    rx = px - ax
    ry = py - ay
    reach_sq = sensor.reach_m * sensor.reach_m
    if sensor.model == DEFINITE_RANGE:
        if newly_covered(rx, ry, dx, dy, length_sq, reach_sq, first_step):
            return sensor.detection_probability
        return 0.0
    if length_sq == 0.0:
        return 0.0  # effort is track length: a hovering searcher adds none
    length = math.sqrt(length_sq)
    along = (rx * dx + ry * dy) / length
    lateral = (rx * dy - ry * dx) / length
    x2 = lateral * lateral
    if x2 >= reach_sq:
        return 0.0
    half_chord = math.sqrt(reach_sq - x2)
    # searcher positions relative to the foot of the target's perpendicular, within reach
    s0 = max(-along, -half_chord)
    s1 = min(length - along, half_chord)
    if s1 <= s0:
        return 0.0
    return -math.expm1(-sensor.hazard_m2 * _track_integral(x2, s0, s1))


@_jit
def _pod_batch(
    target_xy: np.ndarray,
    seg_start: np.ndarray,
    seg_end: np.ndarray,
    first_step: np.ndarray,
    sensor: SensorKernel,
    out: np.ndarray,
) -> None:
    for k in range(target_xy.shape[0]):
        ax, ay = seg_start[k, 0], seg_start[k, 1]
        dx, dy = seg_end[k, 0] - ax, seg_end[k, 1] - ay
        out[k] = point_pod(
            target_xy[k, 0], target_xy[k, 1], ax, ay, dx, dy, dx * dx + dy * dy, sensor,
            first_step[k],
        )


def batch_points(name: str, array: ArrayLike, batch_size: int | None = None) -> NDArray:
    """``array`` as a C-contiguous float64 (B, 2) array of finite positions, else ValueError."""
    # writeable too: numba compiles read-only arrays (broadcast views) as another signature
    points = np.require(array, dtype=np.float64, requirements="CW")
    if points.ndim != 2 or points.shape[1] != 2:
        raise ValueError(f"{name}: must have shape (B, 2), got {points.shape}")
    if batch_size is not None and points.shape[0] != batch_size:
        raise ValueError(f"{name}: must have shape ({batch_size}, 2), got {points.shape}")
    if not np.isfinite(points).all():
        raise ValueError(f"{name}: must be finite")
    return points


def batch_flags(name: str, flags: ArrayLike, batch_size: int) -> NDArray[np.bool_]:
    """A bool or (B,) bools as a contiguous (B,) bool array."""
    array = np.asarray(flags, dtype=np.bool_)
    if array.ndim not in (0, 1) or (array.ndim == 1 and array.shape[0] != batch_size):
        raise ValueError(f"{name}: must be a bool or have shape ({batch_size},), got {array.shape}")
    return np.require(np.broadcast_to(array, (batch_size,)), requirements="CW")


def detect(
    target_xy: ArrayLike,
    seg_start: ArrayLike,
    seg_end: ArrayLike,
    sensor: Sensor,
    u: ArrayLike,
    *,
    first_step: bool | ArrayLike = False,
) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """Does each env's step detect its true target? Returns (detected (B,), POD used (B,)).

    ``target_xy``, ``seg_start`` and ``seg_end`` are (B, 2) metres; ``u`` holds (B,) uniform
    draws on [0, 1), and a target is detected where u < POD. ``first_step`` (bool or (B,)) marks
    envs whose sensor has just come on station (see the module docstring).
    """
    targets = batch_points("target_xy", target_xy)
    batch = targets.shape[0]
    start = batch_points("seg_start", seg_start, batch)
    end = batch_points("seg_end", seg_end, batch)
    draws = np.asarray(u, dtype=np.float64)
    if draws.shape != (batch,):
        raise ValueError(f"u: must have shape ({batch},), got {draws.shape}")
    pod = np.empty(batch)
    first = batch_flags("first_step", first_step, batch)
    _pod_batch(targets, start, end, first, sensor.kernel, pod)
    return draws < pod, pod
