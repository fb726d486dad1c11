"""One particle's step of the drift: in the water column, on the seabed, and the rest tests.

The integrator takes trapezoidal (Crank-Nicolson) steps with midpoint coefficients: the drag
rates from the velocity predicted at the midpoint, the environment extrapolated there from the
last two step starts (one table lookup a step). Second order, and unconditionally stable for
the stiff drag. :func:`advance` is the whole step of one particle; the lane scheduler of
:mod:`.lanes` runs its free steps through :func:`extrapolated_step`, the same arithmetic, a
block of particles at a time.
"""

from __future__ import annotations

import math

import numpy as np

from ._jit import inline
from .physics import (
    Constants,
    drag_rates,
    environment,
    environment_from,
    inertia_kg,
    seabed,
    vehicle,
)

__all__ = [
    "NO_HISTORY",
    "STATUS_LEFT_GRID",
    "STATUS_MOVING",
    "STATUS_NAMES",
    "STATUS_NEUTRAL",
    "STATUS_SEAFLOOR",
    "STATUS_SURFACED",
    "STEP_GROWTH",
    "advance",
    "extrapolated_step",
    "first_step_s",
    "free_step",
    "particle_key",
    "release",
    "rest_status",
    "settle",
    "splitmix64",
    "step_length",
]

STEP_GROWTH = 1.3
STATUS_MOVING, STATUS_SEAFLOOR, STATUS_NEUTRAL, STATUS_SURFACED, STATUS_LEFT_GRID = 0, 1, 2, 3, 4
STATUS_NAMES = ("moving", "seafloor", "neutral", "surfaced", "left_grid")
NO_HISTORY = (0.0,) * 8  # a free step's environment history (see free_step): none yet


@inline
def splitmix64(x: np.uint64) -> np.uint64:
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@inline
def particle_key(root: np.uint64, index: int) -> np.uint64:
    """Particle ``index``'s white-noise key: its draws depend on (seed, index) alone."""
    return splitmix64(root ^ np.uint64(index))


@inline
def release(
    x: float, y: float, z: float, depth_m: np.ndarray, c: Constants
) -> tuple[float, bool, float]:
    """A particle released at (x, y, z): (z, on the bed, seabed depth), z held to the seabed."""
    depth = seabed(x, y, depth_m, c)[0]
    on_bed = z >= depth
    return (depth if on_bed else z), on_bed, depth


@inline
def first_step_s(c: Constants) -> float:
    return min(c.first_step_s, c.dt_s)


@inline
def step_length(step_s: float, t: float, c: Constants) -> tuple[float, float]:
    """(this step's dt, the next step's length) for a step of ``step_s`` nominal at time t."""
    return min(step_s, c.max_time_s - t), min(step_s * STEP_GROWTH, c.dt_s)


@inline
def _unit_kicks(key: np.uint64, counter: int) -> tuple[float, float]:
    """Two zero-mean, unit-variance increments from one counter-based hash (thread-count proof).

    Each is the sum of two 16-bit uniforms, rescaled (a triangular law): the white-noise
    forcing only needs independent increments of the right variance, the velocity's random
    walk is Gaussian by the central limit theorem, and this is a tenth of Box-Muller's cost.
    """
    h = splitmix64(key ^ np.uint64(counter))
    mask = np.uint64(0xFFFF)
    u1 = float(h & mask)
    u2 = float((h >> np.uint64(16)) & mask)
    u3 = float((h >> np.uint64(32)) & mask)
    u4 = float(h >> np.uint64(48))
    scale = math.sqrt(6.0) / 65536.0
    return (u1 + u2 - 65535.0) * scale, (u3 + u4 - 65535.0) * scale


@inline
def _trapezoid(state: tuple, env: tuple, rates: tuple, dt: float) -> tuple:
    """``state`` (x, y, z, u, v, w) a step dt on, under ``env`` and drag ``rates``: per axis
    the trapezoidal step of dx/dt = v, dv/dt = accel - c (v - v0), dv = dt accel / (1 + c dt/2),
    the three denominators inverted with one division."""
    x, y, z, u, v, w = state
    cx, cy, cz = rates
    d_x = 1.0 + 0.5 * cx * dt
    d_y = 1.0 + 0.5 * cy * dt
    d_z = 1.0 + 0.5 * cz * dt
    inv_product = 1.0 / (d_x * d_y * d_z)
    du = dt * (-cx * (u - env[5])) * (d_y * d_z * inv_product)
    dv = dt * (-cy * (v - env[6])) * (d_x * d_z * inv_product)
    dw = dt * (env[4] - cz * w) * (d_x * d_y * inv_product)
    return (
        x + dt * (u + 0.5 * du), y + dt * (v + 0.5 * dv), z + dt * (w + 0.5 * dw),
        u + du, v + dv, w + dw,
    )  # fmt: skip


@inline
def _half_step(state: tuple, now: tuple, dt: float, c: Constants) -> tuple:
    """``state`` half a step dt on under the environment ``now`` at its start: the predictor."""
    return _trapezoid(state, now, drag_rates(now, state[3], state[4], state[5], c), 0.5 * dt)


@inline
def _extrapolate(now: tuple, history: tuple, ahead_s: float) -> tuple:
    """The environment ``ahead_s`` after ``now``, linear through the previous step's start."""
    r = ahead_s / history[7]
    return (
        now[0] + r * (now[0] - history[0]),
        now[1] + r * (now[1] - history[1]),
        now[2] + r * (now[2] - history[2]),
        now[3] + r * (now[3] - history[3]),
        now[4] + r * (now[4] - history[4]),
        now[5] + r * (now[5] - history[5]),
        now[6] + r * (now[6] - history[6]),
    )


@inline
def _midpoint_step(state: tuple, now: tuple, mid: tuple, dt: float, c: Constants) -> tuple:
    """A step dt from ``state`` with the environment ``now`` at its start and ``mid`` at its
    midpoint: the drag rates of the velocity predicted at the midpoint, applied from the start.

    Predicting the midpoint velocity keeps the stiff quadratic drag damped; the coefficients'
    change enters at second order.
    """
    half = _half_step(state, now, dt, c)
    return _trapezoid(state, mid, drag_rates(mid, half[3], half[4], half[5], c), dt)


@inline
def _kick_and_float(state: tuple, key: np.uint64, step: int, dt: float, c: Constants) -> tuple:
    """``state`` after a free step with its white-noise kick, held up by the surface."""
    x, y, z, u, v, w = state
    if c.noise_intensity > 0.0:
        du, dv = _unit_kicks(key, step)
        kick = c.noise_intensity * math.sqrt(dt)
        u += kick * du
        v += kick * dv
    if z < 0.0:  # afloat
        z = 0.0
        w = max(w, 0.0)
    return x, y, z, u, v, w


@inline
def _step_from(
    state: tuple, now: tuple, mid: tuple, dt: float, key: np.uint64, step: int, c: Constants
) -> tuple:
    """A free step of ``state`` (x, y, z, u, v, w) under the environment ``now`` at its start
    and ``mid`` at its midpoint, kicked and held up by the surface."""
    return _kick_and_float(_midpoint_step(state, now, mid, dt, c), key, step, dt, c)


@inline
def extrapolated_step(
    t: float,
    state: tuple,
    tables: tuple,
    fp: tuple,
    history: tuple,
    dt: float,
    key: np.uint64,
    step: int,
    c: Constants,
) -> tuple[tuple, tuple]:
    """``free_step`` with a history, from the ``water`` tables at the step's start: arithmetic
    only, so the lanes of a block vectorise. Returns (the state, the history for the next step).
    """
    now = environment_from(t, state[2], tables, fp, c)
    mid = _extrapolate(now, history, 0.5 * dt)
    return _step_from(state, now, mid, dt, key, step, c), now + (dt,)


@inline
def free_step(
    t: float,
    state: tuple,
    seabed_m: float,
    fp: tuple,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    dt: float,
    history: tuple,
    key: np.uint64,
    step: int,
) -> tuple[tuple, tuple]:
    """One step of a particle in the water column from time t; returns (the state, kicked and
    held up by the surface; the history for the next step).

    ``history`` is the environment at the previous step's start and that step's length (its
    8th value; zero where there is none). With history the midpoint's environment (density,
    current, weight: smooth along the track) is extrapolated from the last two step starts,
    which costs one table lookup a step and keeps the scheme second order; without, it is
    looked up at the midpoint predicted by a half step.
    """
    x, y, z = state[0], state[1], state[2]
    now = environment(t, x, y, z, seabed_m, fp, density, currents, c)
    if history[7] > 0.0:
        mid = _extrapolate(now, history, 0.5 * dt)
    else:
        half = _half_step(state, now, dt, c)
        t_mid = t + 0.5 * dt
        mid = environment(t_mid, half[0], half[1], half[2], seabed_m, fp, density, currents, c)
    return _step_from(state, now, mid, dt, key, step, c), now + (dt,)


@inline
def _glide_step(
    t: float, s: np.ndarray, depth_m: np.ndarray, density: np.ndarray, c: Constants, dt: float
) -> bool:
    """One step on the seabed; True once friction holds the vehicle (it is at rest).

    A block on an incline: along-slope gravity of the net weight against Coulomb friction mu
    (``seafloor_friction``) and quadratic drag; z follows the seabed. Bottom currents (cm/s in
    the log layer) cannot move a hull that friction holds, so they are left out here.
    """
    depth, gx, gy, inside = seabed(s[0], s[1], depth_m, c)
    wet_mass_kg, rho, net_weight_n = vehicle(t, s[0], s[1], depth, density, c)
    mass_kg = inertia_kg(wet_mass_kg, rho, c)[0]
    slope = math.sqrt(gx * gx + gy * gy)
    u, v = s[3], s[4]
    speed = math.sqrt(u * u + v * v)
    if speed < c.rest_speed_mps and slope <= c.seafloor_friction:
        s[3], s[4], s[5] = 0.0, 0.0, 0.0
        return True
    # Horizontal components of the along-slope forces: tan(a) cos^2(a) and mu cos^2(a).
    cos2 = 1.0 / (1.0 + slope * slope)
    g_net = net_weight_n / mass_kg
    drive = g_net * slope * cos2
    ax = drive * gx / slope if slope > 0.0 else 0.0
    ay = drive * gy / slope if slope > 0.0 else 0.0
    friction = c.seafloor_friction * g_net * cos2
    if speed > 0.0:
        ax -= friction * u / speed
        ay -= friction * v / speed
    drag = c.drag_alpha * rho * c.half_cd_area_x_m2 * speed / mass_kg
    un = (u + dt * ax) / (1.0 + dt * drag)
    vn = (v + dt * ay) / (1.0 + dt * drag)
    if un * u + vn * v < 0.0 and slope <= c.seafloor_friction:  # friction stopped it
        un, vn = 0.0, 0.0
    x = s[0] + 0.5 * (u + un) * dt
    y = s[1] + 0.5 * (v + vn) * dt
    new_depth, _, _, inside = seabed(x, y, depth_m, c)
    if inside:
        s[0], s[1], s[2] = x, y, new_depth
    s[3], s[4], s[5] = un, vn, 0.0
    return False


@inline
def _at_neutral_buoyancy(
    t: float, x: float, y: float, z: float, w: float, density: np.ndarray, c: Constants
) -> bool:
    """Ingress over, barely moving vertically, and too little net weight to speed up again."""
    if c.ingress_rate_m3ps * t < c.ingress_limit_m3 or abs(w) > c.rest_speed_mps:
        return False
    _, rho, net_weight_n = vehicle(t, x, y, z, density, c)
    if c.quadratic_drag:
        hold_n = rho * c.half_cd_area_z_m2 * c.rest_speed_mps**2
    else:
        hold_n = c.linear_drag_z_kgps * c.rest_speed_mps
    return abs(net_weight_n) <= hold_n


@inline
def rest_status(
    t_next: float, x: float, y: float, z: float, w: float, density: np.ndarray, c: Constants
) -> int:
    """STATUS_NEUTRAL, STATUS_SURFACED or STATUS_MOVING for a particle off the seabed."""
    if _at_neutral_buoyancy(t_next, x, y, z, w, density, c):
        return STATUS_NEUTRAL
    if z == 0.0 and c.ingress_rate_m3ps * t_next >= c.ingress_limit_m3:
        if vehicle(t_next, x, y, 0.0, density, c)[2] < 0.0:
            return STATUS_SURFACED
    return STATUS_MOVING


@inline
def settle(
    t_next: float,
    state: tuple,
    x0: float,
    y0: float,
    gap0: float,
    depth_m: np.ndarray,
    density: np.ndarray,
    c: Constants,
) -> tuple[tuple, int, bool, float]:
    """The end of a free step from (x0, y0) at ``gap0`` above the seabed to ``state``: the
    touchdown and rest tests. Returns (state, status, on bed, seabed depth)."""
    x, y, z, u, v, w = state
    status = STATUS_MOVING
    on_bed = False
    depth, _, _, inside = seabed(x, y, depth_m, c)
    if inside and z >= depth:
        # Touchdown inside the step: where the chord crosses the seabed.
        frac = gap0 / (gap0 - (z - depth))
        x = x0 + frac * (x - x0)
        y = y0 + frac * (y - y0)
        depth, _, _, inside = seabed(x, y, depth_m, c)
        z = depth
        w = 0.0
        on_bed = True
    else:
        status = rest_status(t_next, x, y, z, w, density, c)
    if not inside:
        status = STATUS_LEFT_GRID
    return (x, y, z, u, v, w), status, on_bed, depth


@inline
def advance(
    t: float,
    dt: float,
    step: int,
    s: np.ndarray,
    fp: tuple,
    key: np.uint64,
    on_bed: bool,
    depth: float,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    history: tuple,
) -> tuple[int, bool, float, float, tuple]:
    """One step of one particle, in place on s (6,): a glide on the bed, or a free step and
    its ``settle``.

    Returns (status, on bed, seabed depth below it, time at rest once status is set, history
    for the next step; start from NO_HISTORY). The convoy of :mod:`.interaction` steps its
    vehicles with it, the Monte Carlo those on the bed or without history.
    """
    t_next = t + dt
    if on_bed:
        if _glide_step(t, s, depth_m, density, c, dt):
            return STATUS_SEAFLOOR, True, depth, t, NO_HISTORY
        depth, _, _, inside = seabed(s[0], s[1], depth_m, c)
        on_bed = vehicle(t_next, s[0], s[1], depth, density, c)[2] > 0.0
        status = STATUS_MOVING if inside else STATUS_LEFT_GRID
        return status, on_bed, depth, t_next, NO_HISTORY
    x0, y0, gap0 = s[0], s[1], s[2] - depth
    state = (s[0], s[1], s[2], s[3], s[4], s[5])
    new, history = free_step(t, state, depth, fp, density, currents, c, dt, history, key, step)
    new, status, on_bed, depth = settle(t_next, new, x0, y0, gap0, depth_m, density, c)
    s[0], s[1], s[2], s[3], s[4], s[5] = new
    return status, on_bed, depth, t_next, history
