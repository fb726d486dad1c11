"""The SPP drift model (paper eqs 7-10) as compiled, batch-first kernels.

Per axis the equations of motion share one form,

    dv/dt = a - c (v - u_c),

with a the buoyancy acceleration (z only), c the drag rate and u_c the current (x, y only).
The paper's mode has a constant c = alpha k / M (linear drag, eqs 9-10 and 17); the physical
mode linearises quadratic drag, c = alpha rho C_d A |v_rel| / (2 M), with added mass in M.
:func:`environment` (what the sea does: density, current, weight) and :func:`drag_rates` give
(a, c, u_c); the reference right-hand side (for scipy's solve_ivp) and the integrator both
call them, so they cannot drift apart.

The integrator takes trapezoidal (Crank-Nicolson) steps with midpoint coefficients: the drag
rates from the velocity predicted at the midpoint, the environment extrapolated there from the
last two step starts (one table lookup a step). Second order, and unconditionally stable for
the stiff drag. Particles are independent; the Monte Carlo steps them LANES at a time so that
the arithmetic of a step runs in SIMD lanes, a lane taking the next particle when its own
rests, in parallel over blocks of particles.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

__all__ = [
    "FORCING_COLUMNS",
    "STATUS_NAMES",
    "Constants",
    "DriftParams",
    "integrate",
    "rhs",
]

GRAVITY_MPS2 = 9.80665
STEP_GROWTH = 1.3
KINEMATIC_VISCOSITY_M2PS = 1.35e-6  # seawater near 13 C, the deep Mediterranean
STATUS_MOVING, STATUS_SEAFLOOR, STATUS_NEUTRAL, STATUS_SURFACED, STATUS_LEFT_GRID = 0, 1, 2, 3, 4
STATUS_NAMES = ("moving", "seafloor", "neutral", "surfaced", "left_grid")
NO_HISTORY = (0.0,) * 8  # a free step's environment history (see _free_step): none yet
CLEARANCE_MARGIN_M = 1.0  # beyond the rounding of a clearance bound summed over many steps


class Constants(NamedTuple):
    """The scalars all particles share (SI units). Scalars only: numba passes a tuple of arrays
    with a reference-count update per array per call, which costs more than the physics."""

    grid_x0_m: float  # bathymetry node (0, 0) is at (grid_x0_m, grid_y0_m)
    grid_dx_m: float  # node spacing north
    grid_y0_m: float
    grid_dy_m: float  # node spacing east
    seabed_slope_x: float  # max |d depth / dx| of the bathymetry: how fast the seabed can rise
    seabed_slope_y: float  # max |d depth / dy|
    table_dz_m: float  # depth step of the current tables
    density_x0_m: float  # density column (0, 0) is at (density_x0_m, density_y0_m)
    density_dx_m: float  # column spacing north (a single column: any value)
    density_y0_m: float
    density_dy_m: float
    density_dz_m: float
    wind_reference_depth_m: float  # d0 of eq 4
    bottom_u_star_mps: float  # u* of eq 6's log layer; 0 turns it off
    bottom_layer_m: float
    mass_kg: float
    displacement_m3: float
    ingress_rate_m3ps: float
    ingress_limit_m3: float
    ingress_density_kgpm3: float  # rho_0 of eq 10
    quadratic_drag: bool  # physical mode; False: the paper's linear drag
    half_cd_area_x_m2: float  # C_d A / 2 per axis
    half_cd_area_y_m2: float
    half_cd_area_z_m2: float
    added_mass_x_m3: float  # C_a V per axis (times rho: kg); zero in the paper's mode
    added_mass_y_m3: float
    added_mass_z_m3: float
    linear_drag_x_kgps: float  # k per axis, the paper's mode
    linear_drag_y_kgps: float
    linear_drag_z_kgps: float
    drag_alpha: float  # eq 17's alpha
    current_beta_over_alpha: float  # eq 17's beta / alpha
    seafloor_friction: float
    dt_s: float  # the step, reached from first_step_s by STEP_GROWTH per step
    first_step_s: float  # the release transient (coasting, onset of sinking) needs short steps
    max_time_s: float
    rest_speed_mps: float
    noise_intensity: float  # m s^-3/2, white-noise forcing r on horizontal velocity
    trajectory_every: int


class DriftParams(NamedTuple):
    """A scenario's shared kernel inputs: the sea's tables and the constants."""

    depth_m: np.ndarray  # (n_x, n_y) seafloor depth at grid_x0 + i dx, grid_y0 + j dy
    density_kgpm3: np.ndarray  # (n_dx, n_dy, n_dz) rho columns; (1, 1, n_dz) for one profile
    currents_mps: np.ndarray  # (n_z, 4) nominal Stokes (north, east), ocean (north, east)
    const: Constants


# Per-particle forcing, an (N, 6) array of the Monte Carlo draws: v_w(0) (north, east), then
# the complex factors (re, im) that turn and scale the Stokes and the ocean tables,
# (n, e) -> (re n - im e, im n + re e).
FORCING_COLUMNS = (
    "wind_north_mps",
    "wind_east_mps",
    "stokes_re",
    "stokes_im",
    "ocean_re",
    "ocean_im",
)

# error_model="numpy": IEEE division, without the branch per division that Python's
# ZeroDivisionError needs, which would also keep the lane loop from vectorising.
_jit = numba.njit(cache=True, nogil=True, fastmath=True, error_model="numpy")
_inline = numba.njit(cache=True, nogil=True, fastmath=True, inline="always", error_model="numpy")


@_inline
def _lerp_index(dz: float, n: int, z: float) -> tuple[int, float]:
    f = max(z, 0.0) * (1.0 / dz)  # a loop-invariant reciprocal: a multiplication a lookup
    k = min(int(f), n - 2)
    return k, min(f - k, 1.0)


@_inline
def forcing_row(forcing: np.ndarray, n: int) -> tuple:
    """Particle n's forcing (FORCING_COLUMNS) as a tuple: scalars, no array per call."""
    return (
        forcing[n, 0], forcing[n, 1], forcing[n, 2], forcing[n, 3], forcing[n, 4], forcing[n, 5]
    )  # fmt: skip


@_inline
def _grid_position(
    x: float, y: float, depth_m: np.ndarray, c: Constants
) -> tuple[float, float, bool]:
    """(x, y) in bathymetry node units, and whether it lies inside the grid."""
    fi = (x - c.grid_x0_m) * (1.0 / c.grid_dx_m)
    fj = (y - c.grid_y0_m) * (1.0 / c.grid_dy_m)
    n_x, n_y = depth_m.shape
    return fi, fj, 0.0 <= fi <= n_x - 1.0 and 0.0 <= fj <= n_y - 1.0


@_inline
def seabed(
    x: float, y: float, depth_m: np.ndarray, c: Constants
) -> tuple[float, float, float, bool]:
    """(depth_m, d depth/dx, d depth/dy, inside grid) by bilinear interpolation at (x, y)."""
    fi, fj, inside = _grid_position(x, y, depth_m, c)
    n_x, n_y = depth_m.shape
    if not inside:
        return 0.0, 0.0, 0.0, False
    i = min(int(fi), n_x - 2)
    j = min(int(fj), n_y - 2)
    t = fi - i
    s = fj - j
    d00 = depth_m[i, j]
    d01 = depth_m[i, j + 1]
    d10 = depth_m[i + 1, j]
    d11 = depth_m[i + 1, j + 1]
    depth = (1 - t) * ((1 - s) * d00 + s * d01) + t * ((1 - s) * d10 + s * d11)
    ddx = ((1 - s) * (d10 - d00) + s * (d11 - d01)) / c.grid_dx_m
    ddy = ((1 - t) * (d01 - d00) + t * (d11 - d10)) / c.grid_dy_m
    return depth, ddx, ddy, True


@_inline
def _density(x: float, y: float, z: float, density: np.ndarray, c: Constants) -> float:
    """rho(x, y, z): linear in depth; bilinear between columns when there are several (eq 18)."""
    k, s = _lerp_index(c.density_dz_m, density.shape[2], z)
    n_x, n_y = density.shape[0], density.shape[1]
    if n_x == 1 and n_y == 1:
        return density[0, 0, k] * (1.0 - s) + density[0, 0, k + 1] * s
    fi = min(max((x - c.density_x0_m) / c.density_dx_m, 0.0), n_x - 1.0)
    fj = min(max((y - c.density_y0_m) / c.density_dy_m, 0.0), n_y - 1.0)
    i = min(int(fi), n_x - 2)
    j = min(int(fj), n_y - 2)
    ti, tj = fi - i, fj - j
    r00 = density[i, j, k] * (1.0 - s) + density[i, j, k + 1] * s
    r01 = density[i, j + 1, k] * (1.0 - s) + density[i, j + 1, k + 1] * s
    r10 = density[i + 1, j, k] * (1.0 - s) + density[i + 1, j, k + 1] * s
    r11 = density[i + 1, j + 1, k] * (1.0 - s) + density[i + 1, j + 1, k + 1] * s
    return (1.0 - ti) * ((1.0 - tj) * r00 + tj * r01) + ti * ((1.0 - tj) * r10 + tj * r11)


@_inline
def _vehicle(
    t: float, x: float, y: float, z: float, density: np.ndarray, c: Constants
) -> tuple[float, float, float]:
    """(wet mass kg, water density kg/m^3, net weight N positive down) at time t, (x, y, z)."""
    ingress_m3 = min(c.ingress_rate_m3ps * t, c.ingress_limit_m3)
    wet_mass_kg = c.mass_kg + c.ingress_density_kgpm3 * ingress_m3
    rho = _density(x, y, z, density, c)
    return wet_mass_kg, rho, (wet_mass_kg - rho * c.displacement_m3) * GRAVITY_MPS2


@_inline
def water(
    x: float,
    y: float,
    z: float,
    seabed_m: float,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
) -> tuple[float, float, float, float, float]:
    """The tables at (x, y, z): (rho, Stokes north, east, ocean current north, east), nominal,
    the ocean current under eq 6's log law near the seabed. All of a step's table lookups."""
    rho = _density(x, y, z, density, c)
    k, s = _lerp_index(c.table_dz_m, currents.shape[0], z)
    sn = currents[k, 0] * (1.0 - s) + currents[k + 1, 0] * s
    se = currents[k, 1] * (1.0 - s) + currents[k + 1, 1] * s
    on = currents[k, 2] * (1.0 - s) + currents[k + 1, 2] * s
    oe = currents[k, 3] * (1.0 - s) + currents[k + 1, 3] * s
    height_m = seabed_m - z
    if c.bottom_u_star_mps > 0.0 and height_m < c.bottom_layer_m:
        scale = 9.0 * c.bottom_u_star_mps / KINEMATIC_VISCOSITY_M2PS
        law = math.log(max(scale * height_m, 1.0)) / math.log(scale * c.bottom_layer_m)
        on *= law
        oe *= law
    return rho, sn, se, on, oe


@_inline
def environment_from(
    t: float, z: float, tables: tuple, fp: tuple, c: Constants
) -> tuple[float, float, float, float, float, float, float]:
    """What the sea does to a particle at depth z at time t, whatever its velocity, from its
    ``water`` tables and forcing ``fp``: (rho, 1/M_x, 1/M_y, 1/M_z, a_z, u_cx, u_cy) of
    dv/dt = a - c (v - u_c). Arithmetic only, so the lanes of a block vectorise.

    Eq 10 with its two readings fixed (d^2z/dt^2 on the left, rho_0 V_w g on the right) and,
    horizontally, eq 9 with the wet mass m + rho_0 V_w of eq 23; M adds the added mass. The
    current is v_c(z) of eq 2: the wind's (eqs 4-5), the Stokes and the ocean tables turned
    and scaled by the particle's factors.
    """
    rho, sn, se, on, oe = tables
    wet_mass_kg = c.mass_kg + c.ingress_density_kgpm3 * min(
        c.ingress_rate_m3ps * t, c.ingress_limit_m3
    )
    net_weight_n = (wet_mass_kg - rho * c.displacement_m3) * GRAVITY_MPS2
    wind_shape = max(0.0, 1.0 - z * (1.0 / c.wind_reference_depth_m))
    north = wind_shape * fp[0] + fp[2] * sn - fp[3] * se + fp[4] * on - fp[5] * oe
    east = wind_shape * fp[1] + fp[3] * sn + fp[2] * se + fp[5] * on + fp[4] * oe
    # three inverse masses from one division: divisions dominate the vectorised lane pass
    m_x = wet_mass_kg + rho * c.added_mass_x_m3
    m_y = wet_mass_kg + rho * c.added_mass_y_m3
    m_z = wet_mass_kg + rho * c.added_mass_z_m3
    inv_product = 1.0 / (m_x * m_y * m_z)
    inv_mz = m_x * m_y * inv_product
    return (
        rho,
        m_y * m_z * inv_product,
        m_x * m_z * inv_product,
        inv_mz,
        net_weight_n * inv_mz,
        c.current_beta_over_alpha * north,
        c.current_beta_over_alpha * east,
    )


@_inline
def environment(
    t: float,
    x: float,
    y: float,
    z: float,
    seabed_m: float,
    fp: tuple,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
) -> tuple[float, float, float, float, float, float, float]:
    """``environment_from`` at (t, x, y, z), looking the tables up."""
    return environment_from(t, z, water(x, y, z, seabed_m, density, currents, c), fp, c)


@_inline
def drag_rates(
    env: tuple, u: float, v: float, w: float, c: Constants
) -> tuple[float, float, float]:
    """(c_x, c_y, c_z) for velocity (u, v, w) in the ``environment`` env."""
    if c.quadratic_drag:
        k = c.drag_alpha * env[0] * math.sqrt((u - env[5]) ** 2 + (v - env[6]) ** 2 + w**2)
        return (
            k * c.half_cd_area_x_m2 * env[1],
            k * c.half_cd_area_y_m2 * env[2],
            k * c.half_cd_area_z_m2 * env[3],
        )
    return (
        c.drag_alpha * c.linear_drag_x_kgps * env[1],
        c.drag_alpha * c.linear_drag_y_kgps * env[2],
        c.drag_alpha * c.linear_drag_z_kgps * env[3],
    )


@_inline
def coefficients(
    t: float,
    x: float,
    y: float,
    z: float,
    u: float,
    v: float,
    w: float,
    seabed_m: float,
    fp: tuple,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
) -> tuple[float, float, float, float, float, float]:
    """(c_x, c_y, c_z, a_z, u_cx, u_cy) of dv/dt = a - c (v - u_c) for one particle."""
    env = environment(t, x, y, z, seabed_m, fp, density, currents, c)
    cx, cy, cz = drag_rates(env, u, v, w, c)
    return cx, cy, cz, env[4], env[5], env[6]


@_inline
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


@_inline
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


@_inline
def _midpoint_step(state: tuple, now: tuple, mid: tuple, dt: float, c: Constants) -> tuple:
    """A step dt from ``state`` with the environment ``now`` at its start and ``mid`` at its
    midpoint: the drag rates of the velocity predicted at the midpoint, applied from the start.

    Predicting the midpoint velocity keeps the stiff quadratic drag damped; the coefficients'
    change enters at second order.
    """
    half = _trapezoid(state, now, drag_rates(now, state[3], state[4], state[5], c), 0.5 * dt)
    return _trapezoid(state, mid, drag_rates(mid, half[3], half[4], half[5], c), dt)


@_jit
def _rhs(
    t: float,
    state: np.ndarray,
    forcing: np.ndarray,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
) -> np.ndarray:
    out = np.empty_like(state)
    for n in range(state.shape[1]):
        x, y, z, u, v, w = state[:, n]
        fp = forcing_row(forcing, n)
        depth = seabed(x, y, depth_m, c)[0]
        cx, cy, cz, az, ucx, ucy = coefficients(
            t, x, y, z, u, v, w, depth, fp, density, currents, c
        )
        out[0, n], out[1, n], out[2, n] = u, v, w
        out[3, n] = -cx * (u - ucx)
        out[4, n] = -cy * (v - ucy)
        out[5, n] = az - cz * w
    return out


def rhs(t: float, state: np.ndarray, forcing: np.ndarray, params: DriftParams) -> np.ndarray:
    """d/dt of (x, y, z, u, v, w), state (6, N), for particles in the water column.

    The reference for scipy's ``solve_ivp``: the same coefficients as the integrator.
    """
    return _rhs(
        t, state, forcing, params.depth_m, params.density_kgpm3, params.currents_mps, params.const
    )


@_inline
def _splitmix64(x: np.uint64) -> np.uint64:
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@_inline
def _unit_kicks(key: np.uint64, counter: int) -> tuple[float, float]:
    """Two zero-mean, unit-variance increments from one counter-based hash (thread-count proof).

    Each is the sum of two 16-bit uniforms, rescaled (a triangular law): the white-noise
    forcing only needs independent increments of the right variance, the velocity's random
    walk is Gaussian by the central limit theorem, and this is a tenth of Box-Muller's cost.
    """
    h = _splitmix64(key ^ np.uint64(counter))
    mask = np.uint64(0xFFFF)
    u1 = float(h & mask)
    u2 = float((h >> np.uint64(16)) & mask)
    u3 = float((h >> np.uint64(32)) & mask)
    u4 = float(h >> np.uint64(48))
    scale = math.sqrt(6.0) / 65536.0
    return (u1 + u2 - 65535.0) * scale, (u3 + u4 - 65535.0) * scale


@_inline
def _free_step(
    t: float,
    s: np.ndarray,
    depth: float,
    fp: tuple,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    dt: float,
    history: tuple,
) -> tuple:
    """One step of a particle in the water column, on s (6,); returns the history for the next.

    ``history`` is the environment at the previous step's start and that step's length (its
    8th value; zero where there is none). With history the midpoint's environment (density,
    current, weight: smooth along the track) is extrapolated from the last two step starts,
    which costs one table lookup a step and keeps the scheme second order; without, it is
    looked up at the midpoint predicted by a half step.
    """
    state = (s[0], s[1], s[2], s[3], s[4], s[5])
    now = environment(t, s[0], s[1], s[2], depth, fp, density, currents, c)
    if history[7] > 0.0:
        mid = _extrapolate(now, history, 0.5 * dt)
    else:
        half = _trapezoid(state, now, drag_rates(now, s[3], s[4], s[5], c), 0.5 * dt)
        mid = environment(t + 0.5 * dt, half[0], half[1], half[2], depth, fp, density, currents, c)
    s[0], s[1], s[2], s[3], s[4], s[5] = _midpoint_step(state, now, mid, dt, c)
    return (now[0], now[1], now[2], now[3], now[4], now[5], now[6], dt)


@_inline
def _glide_step(
    t: float, s: np.ndarray, depth_m: np.ndarray, density: np.ndarray, c: Constants, dt: float
) -> bool:
    """One step on the seabed; True once friction holds the vehicle (it is at rest).

    A block on an incline: along-slope gravity of the net weight against Coulomb friction mu
    (``seafloor_friction``) and quadratic drag; z follows the seabed. Bottom currents (cm/s in
    the log layer) cannot move a hull that friction holds, so they are left out here.
    """
    depth, gx, gy, inside = seabed(s[0], s[1], depth_m, c)
    wet_mass_kg, rho, net_weight_n = _vehicle(t, s[0], s[1], depth, density, c)
    mass_kg = wet_mass_kg + rho * c.added_mass_x_m3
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


@_inline
def _at_neutral_buoyancy(
    t: float, x: float, y: float, z: float, w: float, density: np.ndarray, c: Constants
) -> bool:
    """Ingress over, barely moving vertically, and too little net weight to speed up again."""
    if c.ingress_rate_m3ps * t < c.ingress_limit_m3 or abs(w) > c.rest_speed_mps:
        return False
    _, rho, net_weight_n = _vehicle(t, x, y, z, density, c)
    if c.quadratic_drag:
        hold_n = rho * c.half_cd_area_z_m2 * c.rest_speed_mps**2
    else:
        hold_n = c.linear_drag_z_kgps * c.rest_speed_mps
    return abs(net_weight_n) <= hold_n


@_inline
def _rest_status(
    t_next: float, x: float, y: float, z: float, w: float, density: np.ndarray, c: Constants
) -> int:
    """STATUS_NEUTRAL, STATUS_SURFACED or STATUS_MOVING for a particle off the seabed."""
    if _at_neutral_buoyancy(t_next, x, y, z, w, density, c):
        return STATUS_NEUTRAL
    if z == 0.0 and c.ingress_rate_m3ps * t_next >= c.ingress_limit_m3:
        if _vehicle(t_next, x, y, 0.0, density, c)[2] < 0.0:
            return STATUS_SURFACED
    return STATUS_MOVING


@_inline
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


@_inline
def _settle(
    t_next: float,
    state: tuple,
    x0: float,
    y0: float,
    gap0: float,
    depth_m: np.ndarray,
    density: np.ndarray,
    c: Constants,
) -> tuple[tuple, int, bool, float]:
    """The end of a free step from (x0, y0) at ``gap0`` above the seabed to ``state``, after
    ``_kick_and_float``: the touchdown and rest tests. Returns (state, status, on bed, seabed
    depth)."""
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
        status = _rest_status(t_next, x, y, z, w, density, c)
    if not inside:
        status = STATUS_LEFT_GRID
    return (x, y, z, u, v, w), status, on_bed, depth


@_inline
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
    its ``_settle``.

    Returns (status, on bed, seabed depth below it, time at rest once status is set, history
    for the next step; start from NO_HISTORY). The convoy of :mod:`.interaction` steps its
    vehicles with it; the Monte Carlo with it and the lane-wise free steps of
    ``_drift_block``, which are the same arithmetic.
    """
    t_next = t + dt
    if on_bed:
        if _glide_step(t, s, depth_m, density, c, dt):
            return STATUS_SEAFLOOR, True, depth, t, NO_HISTORY
        depth, _, _, inside = seabed(s[0], s[1], depth_m, c)
        on_bed = _vehicle(t_next, s[0], s[1], depth, density, c)[2] > 0.0
        status = STATUS_MOVING if inside else STATUS_LEFT_GRID
        return status, on_bed, depth, t_next, NO_HISTORY
    x0, y0, gap0 = s[0], s[1], s[2] - depth
    history = _free_step(t, s, depth, fp, density, currents, c, dt, history)
    state = _kick_and_float((s[0], s[1], s[2], s[3], s[4], s[5]), key, step, dt, c)
    state, status, on_bed, depth = _settle(t_next, state, x0, y0, gap0, depth_m, density, c)
    s[0], s[1], s[2], s[3], s[4], s[5] = state
    return status, on_bed, depth, t_next, history


LANES = 32  # particles a block steps together; a multiple of the widest vector (8 doubles)
BLOCK = 1024  # particles a parallel task feeds through its lanes


@_inline
def _lane6(columns: np.ndarray, lane: int) -> tuple:
    """Column ``lane`` of a (6, LANES) array as a tuple of scalars."""
    return (
        columns[0, lane], columns[1, lane], columns[2, lane],
        columns[3, lane], columns[4, lane], columns[5, lane],
    )  # fmt: skip


@_inline
def _lane8(columns: np.ndarray, lane: int) -> tuple:
    """Column ``lane`` of an (8, LANES) array as a tuple of scalars."""
    return _lane6(columns, lane) + (columns[6, lane], columns[7, lane])


@_inline
def _load_lane(
    lane: int, n: int, final: np.ndarray, forcing: np.ndarray, depth_m: np.ndarray,
    c: Constants, root: np.uint64, first_index: int, lane_state: np.ndarray,
    history: np.ndarray, lane_forcing: np.ndarray, t: np.ndarray, next_step_s: np.ndarray,
    step: np.ndarray, key: np.ndarray, particle: np.ndarray, on_bed: np.ndarray,
    depth: np.ndarray, known: np.ndarray,
) -> None:  # fmt: skip
    """Put particle n, at its release, into ``lane``."""
    for i in range(6):
        lane_state[i, lane] = final[n, i]
        lane_forcing[i, lane] = forcing[n, i]
    history[7, lane] = 0.0
    key[lane] = _splitmix64(root ^ np.uint64(first_index + n))
    depth[lane] = seabed(final[n, 0], final[n, 1], depth_m, c)[0]
    known[lane] = True
    on_bed[lane] = final[n, 2] >= depth[lane]
    if on_bed[lane]:
        lane_state[2, lane] = depth[lane]
    t[lane] = 0.0
    next_step_s[lane] = min(c.first_step_s, c.dt_s)
    step[lane] = 0
    particle[lane] = n


@_inline
def _look_up(
    lane: int, lane_state: np.ndarray, depth: np.ndarray, known: np.ndarray,
    clearance: np.ndarray, start: np.ndarray, tables: np.ndarray, density: np.ndarray,
    currents: np.ndarray, c: Constants,
) -> None:  # fmt: skip
    """The lane's ``water`` tables and start (x0, y0, z0) for a free step.

    Where the seabed was not looked up (``known`` false), its clearance bound puts the particle
    above the log layer, so ``water`` needs no exact depth.
    """
    x, y, z = lane_state[0, lane], lane_state[1, lane], lane_state[2, lane]
    start[0, lane], start[1, lane], start[2, lane] = x, y, z
    seabed_m = depth[lane]
    if known[lane]:
        clearance[lane] = seabed_m - z
    else:
        seabed_m = z + clearance[lane]  # shallower than the seabed, still below the layer
    w = water(x, y, z, seabed_m, density, currents, c)
    for i in range(5):
        tables[i, lane] = w[i]


@_inline
def _recycle_lane(
    lane: int, state: int, reached: float, queued: int, hi: int, final: np.ndarray,
    status: np.ndarray, t_rest: np.ndarray, steps: np.ndarray, forcing: np.ndarray,
    depth_m: np.ndarray, c: Constants, root: np.uint64, first_index: int,
    lane_state: np.ndarray, history: np.ndarray, lane_forcing: np.ndarray, t: np.ndarray,
    next_step_s: np.ndarray, step: np.ndarray, key: np.ndarray, particle: np.ndarray,
    on_bed: np.ndarray, depth: np.ndarray, known: np.ndarray,
) -> int:  # fmt: skip
    """Write the lane's particle out (at rest, or still moving at max_time_s) and load the
    next queued one, if any; returns the next queued particle."""
    n = particle[lane]
    for i in range(6):
        final[n, i] = lane_state[i, lane]
    status[n] = state
    t_rest[n] = reached if state != STATUS_MOVING else c.max_time_s
    steps[n] = step[lane]
    particle[lane] = -1
    if queued < hi:
        _load_lane(
            lane, queued, final, forcing, depth_m, c, root, first_index, lane_state, history,
            lane_forcing, t, next_step_s, step, key, particle, on_bed, depth, known,
        )  # fmt: skip
        queued += 1
    return queued


@_jit
def _drift_block(
    lo: int,
    hi: int,
    final: np.ndarray,
    status: np.ndarray,
    t_rest: np.ndarray,
    steps: np.ndarray,
    forcing: np.ndarray,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    root: np.uint64,
    first_index: int,
    trajectories: np.ndarray,
) -> None:
    """Drift particles lo..hi of ``final`` (N, 6, from their release) to rest, LANES at a time.

    A lane holds one particle and takes the next one when its particle rests. A step has three
    passes over the lanes: a scalar one that steps the particles on the bed or without history
    with ``advance``, a branch-free one that the compiler vectorises (the free steps'
    arithmetic, as in ``_free_step``), and a scalar one that ``_settle``s those and looks up
    their tables for the next step. While a lower bound on a particle's clearance (the last
    looked-up clearance less the step's descent and the seabed's steepest rise along it) keeps
    it above the log layer, no touchdown is possible and the seabed lookup, a seventh of a
    step's cost, is skipped. Each particle's arithmetic depends on it alone, so the bits do not
    depend on which lane or block it went through.
    """
    n_traj, n_samples = trajectories.shape[0], trajectories.shape[1]
    lane_state = np.zeros((6, LANES))
    history = np.ones((8, LANES))  # ones: idle lanes compute finite garbage
    tables = np.ones((5, LANES))
    lane_forcing = np.zeros((6, LANES))
    start = np.zeros((3, LANES))  # x0, y0, z0 at the step's start
    t = np.zeros(LANES)
    dt = np.ones(LANES)
    next_step_s = np.zeros(LANES)
    step = np.zeros(LANES, dtype=np.int64)
    key = np.zeros(LANES, dtype=np.uint64)
    particle = np.full(LANES, -1, dtype=np.int64)
    on_bed = np.zeros(LANES, dtype=np.bool_)
    depth = np.zeros(LANES)  # the seabed's depth under the particle, where ``known``
    known = np.zeros(LANES, dtype=np.bool_)
    clearance = np.zeros(LANES)  # a lower bound on seabed depth - z
    free = np.zeros(LANES, dtype=np.bool_)
    looked_up = np.zeros(LANES, dtype=np.bool_)  # tables and start hold this step's
    s = np.empty(6)
    queued = lo
    for lane in range(min(LANES, hi - lo)):
        _load_lane(
            lane, queued, final, forcing, depth_m, c, root, first_index, lane_state, history,
            lane_forcing, t, next_step_s, step, key, particle, on_bed, depth, known,
        )  # fmt: skip
        queued += 1
    retired = 0
    while retired < hi - lo:
        for lane in range(LANES):
            free[lane] = False
            n = particle[lane]
            if n < 0:
                continue
            k = step[lane]
            if n < n_traj and k % c.trajectory_every == 0 and k // c.trajectory_every < n_samples:
                row = k // c.trajectory_every
                for i in range(3):
                    trajectories[n, row, i] = lane_state[i, lane]
            dt[lane] = min(next_step_s[lane], c.max_time_s - t[lane])
            next_step_s[lane] = min(next_step_s[lane] * STEP_GROWTH, c.dt_s)
            if on_bed[lane] or history[7, lane] == 0.0:
                for i in range(6):
                    s[i] = lane_state[i, lane]
                state, on_bed[lane], depth[lane], reached, hist = advance(
                    t[lane], dt[lane], k, s, _lane6(lane_forcing, lane), key[lane], on_bed[lane],
                    depth[lane], depth_m, density, currents, c, _lane8(history, lane),
                )  # fmt: skip
                for i in range(6):
                    lane_state[i, lane] = s[i]
                for i in range(8):
                    history[i, lane] = hist[i]
                known[lane] = True
                looked_up[lane] = False
            else:
                free[lane] = True
                if not looked_up[lane]:  # its last step was not a free one
                    _look_up(
                        lane, lane_state, depth, known, clearance, start, tables, density,
                        currents, c,
                    )  # fmt: skip
                continue
            t[lane] += dt[lane]
            step[lane] += 1
            if state != STATUS_MOVING or t[lane] >= c.max_time_s:
                retired += 1
                queued = _recycle_lane(
                    lane, state, reached, queued, hi, final, status, t_rest, steps, forcing,
                    depth_m, c, root, first_index, lane_state, history, lane_forcing, t,
                    next_step_s, step, key, particle, on_bed, depth, known,
                )  # fmt: skip
        for lane in range(LANES):  # vectorised: no calls, no early exits
            w = (tables[0, lane], tables[1, lane], tables[2, lane], tables[3, lane],
                 tables[4, lane])  # fmt: skip
            old = _lane6(lane_state, lane)
            hist = _lane8(history, lane)
            now = environment_from(t[lane], old[2], w, _lane6(lane_forcing, lane), c)
            mid = _extrapolate(now, hist, 0.5 * dt[lane])
            new = _midpoint_step(old, now, mid, dt[lane], c)
            new = _kick_and_float(new, key[lane], step[lane], dt[lane], c)
            keep = free[lane]
            for i in range(6):
                lane_state[i, lane] = new[i] if keep else old[i]
            for i in range(7):
                history[i, lane] = now[i] if keep else hist[i]
            history[7, lane] = dt[lane] if keep else hist[7]
        for lane in range(LANES):
            if not free[lane]:
                continue
            t_next = t[lane] + dt[lane]
            x, y, z = lane_state[0, lane], lane_state[1, lane], lane_state[2, lane]
            x0, y0, z0 = start[0, lane], start[1, lane], start[2, lane]
            # Along the step the seabed rose by at most its slope bounds times the step.
            bound = (
                clearance[lane] - (z - z0)
                - c.seabed_slope_x * abs(x - x0) - c.seabed_slope_y * abs(y - y0)
            )  # fmt: skip
            far = bound > c.bottom_layer_m + CLEARANCE_MARGIN_M
            if far and _grid_position(x, y, depth_m, c)[2]:
                # Far above the seabed: no touchdown, and above the log layer. _settle's
                # answer without its lookup, so the bits are the same.
                state = _rest_status(t_next, x, y, z, lane_state[5, lane], density, c)
                clearance[lane] = bound
                known[lane] = False
            else:
                if known[lane]:  # the clearance at the start is exact: z0 - seabed, negated
                    gap0 = -clearance[lane]
                else:  # the start's seabed was not looked up: now it is needed
                    gap0 = z0 - seabed(x0, y0, depth_m, c)[0]
                settled, state, on_bed[lane], depth[lane] = _settle(
                    t_next, _lane6(lane_state, lane), x0, y0, gap0, depth_m, density, c
                )
                for i in range(6):
                    lane_state[i, lane] = settled[i]
                known[lane] = True
            t[lane] = t_next
            step[lane] += 1
            looked_up[lane] = state == STATUS_MOVING and not on_bed[lane]
            if looked_up[lane]:  # the next step's tables, while the particle is at hand
                _look_up(
                    lane, lane_state, depth, known, clearance, start, tables, density, currents,
                    c,
                )  # fmt: skip
            if state != STATUS_MOVING or t_next >= c.max_time_s:
                retired += 1
                queued = _recycle_lane(
                    lane, state, t_next, queued, hi, final, status, t_rest, steps, forcing,
                    depth_m, c, root, first_index, lane_state, history, lane_forcing, t,
                    next_step_s, step, key, particle, on_bed, depth, known,
                )  # fmt: skip


@numba.njit(cache=True, parallel=True, fastmath=True, error_model="numpy")
def _integrate(
    state0: np.ndarray,
    forcing: np.ndarray,
    depth_m: np.ndarray,
    density: np.ndarray,
    currents: np.ndarray,
    c: Constants,
    seed: int,
    first_index: int,
    trajectories: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    n_particles = state0.shape[0]
    final = state0.copy()
    status = np.zeros(n_particles, dtype=np.int8)
    t_rest = np.full(n_particles, c.max_time_s)
    steps = np.zeros(n_particles, dtype=np.int64)
    root = _splitmix64(np.uint64(seed))
    for b in numba.prange((n_particles + BLOCK - 1) // BLOCK):
        _drift_block(
            b * BLOCK, min((b + 1) * BLOCK, n_particles), final, status, t_rest, steps,
            forcing, depth_m, density, currents, c, root, first_index, trajectories,
        )  # fmt: skip
    return final, status, t_rest, steps


def integrate(
    state0: np.ndarray,
    forcing: np.ndarray,
    params: DriftParams,
    seed: int,
    first_index: int = 0,
    trajectories: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Drift every particle from ``state0`` (N, 6) until it rests or time runs out.

    ``forcing`` (N, 6) holds each particle's draws (see FORCING_COLUMNS). Returns (final state
    (N, 6), status (N,) int8 indexing STATUS_NAMES, time at rest (N,) s, steps taken (N,)).
    ``trajectories`` (n_traj, n_samples, 3), NaN-filled by the caller, receives every
    ``trajectory_every``-th position of the first n_traj particles. Particle n's white noise
    depends only on (seed, first_index + n), so chunked runs give the same bits.
    """
    if trajectories is None:
        trajectories = np.empty((0, 0, 3))
    return _integrate(
        state0,
        forcing,
        params.depth_m,
        params.density_kgpm3,
        params.currents_mps,
        params.const,
        seed,
        first_index,
        trajectories,
    )
