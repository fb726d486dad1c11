"""What the sea does to the submersible: the SPP model's forcing, drag and water (eqs 2-10).

Per axis the equations of motion share one form,

    dv/dt = a - c (v - u_c),

with a the buoyancy acceleration (z only), c the drag rate and u_c the current (x, y only).
The paper's mode has a constant c = alpha k / M (linear drag, eqs 9-10 and 17); the physical
mode linearises quadratic drag, c = alpha rho C_d A |v_rel| / (2 M), with added mass in M.
:func:`environment` (what the sea does: density, current, weight) and :func:`drag_rates` give
(a, c, u_c); the reference right-hand side (:func:`rhs`, for scipy's solve_ivp), the step of
:mod:`.step` and the convoy's coupling all call them, so they cannot drift apart.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from ..ocean.currents import KINEMATIC_VISCOSITY_M2PS
from ._jit import inline, jit

__all__ = [
    "FORCING_COLUMNS",
    "GRAVITY_MPS2",
    "Constants",
    "DriftParams",
    "accelerations",
    "drag_rates",
    "environment",
    "environment_from",
    "forcing_row",
    "grid_position",
    "inertia_kg",
    "motion",
    "rhs",
    "seabed",
    "vehicle",
    "water",
]

GRAVITY_MPS2 = 9.80665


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


@inline
def _lerp_index(dz: float, n: int, z: float) -> tuple[int, float]:
    f = max(z, 0.0) * (1.0 / dz)  # a loop-invariant reciprocal: a multiplication a lookup
    k = min(int(f), n - 2)
    return k, min(f - k, 1.0)


@inline
def forcing_row(forcing: np.ndarray, n: int) -> tuple:
    """Particle n's forcing (FORCING_COLUMNS) as a tuple: scalars, no array per call."""
    return (
        forcing[n, 0], forcing[n, 1], forcing[n, 2], forcing[n, 3], forcing[n, 4], forcing[n, 5]
    )  # fmt: skip


@inline
def grid_position(
    x: float, y: float, depth_m: np.ndarray, c: Constants
) -> tuple[float, float, bool]:
    """(x, y) in bathymetry node units, and whether it lies inside the grid."""
    fi = (x - c.grid_x0_m) * (1.0 / c.grid_dx_m)
    fj = (y - c.grid_y0_m) * (1.0 / c.grid_dy_m)
    n_x, n_y = depth_m.shape
    return fi, fj, 0.0 <= fi <= n_x - 1.0 and 0.0 <= fj <= n_y - 1.0


@inline
def seabed(
    x: float, y: float, depth_m: np.ndarray, c: Constants
) -> tuple[float, float, float, bool]:
    """(depth_m, d depth/dx, d depth/dy, inside grid) by bilinear interpolation at (x, y)."""
    fi, fj, inside = grid_position(x, y, depth_m, c)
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


@inline
def _water_density(x: float, y: float, z: float, density: np.ndarray, c: Constants) -> float:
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


@inline
def _wet_mass_kg(t: float, c: Constants) -> float:
    """The hull's mass with the water it has taken in by time t (eq 10's m + rho_0 V_w)."""
    return c.mass_kg + c.ingress_density_kgpm3 * min(c.ingress_rate_m3ps * t, c.ingress_limit_m3)


@inline
def _net_weight_n(wet_mass_kg: float, rho: float, c: Constants) -> float:
    """Weight less buoyancy in water of density rho, N positive down."""
    return (wet_mass_kg - rho * c.displacement_m3) * GRAVITY_MPS2


@inline
def inertia_kg(wet_mass_kg: float, rho: float, c: Constants) -> tuple[float, float, float]:
    """(M_x, M_y, M_z): the wet mass plus each axis's added mass in water of density rho."""
    return (
        wet_mass_kg + rho * c.added_mass_x_m3,
        wet_mass_kg + rho * c.added_mass_y_m3,
        wet_mass_kg + rho * c.added_mass_z_m3,
    )


@inline
def vehicle(
    t: float, x: float, y: float, z: float, density: np.ndarray, c: Constants
) -> tuple[float, float, float]:
    """(wet mass kg, water density kg/m^3, net weight N positive down) at time t, (x, y, z)."""
    wet_mass_kg = _wet_mass_kg(t, c)
    rho = _water_density(x, y, z, density, c)
    return wet_mass_kg, rho, _net_weight_n(wet_mass_kg, rho, c)


@inline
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
    rho = _water_density(x, y, z, density, c)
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


@inline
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
    wet_mass_kg = _wet_mass_kg(t, c)
    net_weight_n = _net_weight_n(wet_mass_kg, rho, c)
    wind_shape = max(0.0, 1.0 - z * (1.0 / c.wind_reference_depth_m))
    north = wind_shape * fp[0] + fp[2] * sn - fp[3] * se + fp[4] * on - fp[5] * oe
    east = wind_shape * fp[1] + fp[3] * sn + fp[2] * se + fp[5] * on + fp[4] * oe
    # three inverse masses from one division: divisions dominate the vectorised lane pass
    m_x, m_y, m_z = inertia_kg(wet_mass_kg, rho, c)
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


@inline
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


@inline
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


@inline
def accelerations(
    env: tuple, rates: tuple, u: float, v: float, w: float
) -> tuple[float, float, float]:
    """dv/dt = a - c (v - u_c) per axis at velocity (u, v, w), under ``env`` and drag ``rates``."""
    cx, cy, cz = rates
    return -cx * (u - env[5]), -cy * (v - env[6]), env[4] - cz * w


@inline
def motion(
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
) -> tuple[float, float, float]:
    """A particle's acceleration (m/s^2) in the water column at (x, y, z), moving at (u, v, w)."""
    env = environment(t, x, y, z, seabed_m, fp, density, currents, c)
    return accelerations(env, drag_rates(env, u, v, w, c), u, v, w)


@jit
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
        depth = seabed(x, y, depth_m, c)[0]
        out[0, n], out[1, n], out[2, n] = u, v, w
        out[3, n], out[4, n], out[5, n] = motion(
            t, x, y, z, u, v, w, depth, forcing_row(forcing, n), density, currents, c
        )
    return out


def rhs(t: float, state: np.ndarray, forcing: np.ndarray, params: DriftParams) -> np.ndarray:
    """d/dt of (x, y, z, u, v, w), state (6, N), for particles in the water column.

    The reference for scipy's ``solve_ivp``: the same coefficients as the integrator.
    """
    return _rhs(
        t, state, forcing, params.depth_m, params.density_kgpm3, params.currents_mps, params.const
    )
