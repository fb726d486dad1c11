"""Several submersibles lost together: their coupled drift (paper §6, eqs 19-23) in one Monte Carlo.

k vehicles of the scenario's hull lose power together, cruising in line astern
(:class:`ConvoyConfig`), in the same sea: one draw of the release (``sample_release``) and of
the forcing per joint sample, each vehicle with its own white noise. Each vehicle follows the
single-vehicle SPP model of :mod:`.physics` and :mod:`.step` (its functions, called here,
not copied); while two
are in the water column, the fluid couples them through the added mass of eqs 20-21.

Our reading of eqs 19-23 (the paper states the principle, not the added masses):

* Eq 19: c = |c_vec|, c_vec = x_beta - x_alpha, the distance between the vehicles' form centres.
* Eq 20: the fluid's kinetic energy T = 1/2 sum A_{i alpha j beta} U_{i alpha} U_{j beta}. For the
  added masses we take two spheres in potential flow (Lamb, *Hydrodynamics*, §98), each of the
  vehicle's displaced volume V (radius a = (3 V / 4 pi)^(1/3)), to leading order in (a / c)^3:
  the diagonal blocks are each vehicle's own added mass (their change with c is O((a/c)^6),
  dropped; the hull's own per-axis added mass stays as :mod:`.physics` has it), and the
  coupling block is

      A_{alpha beta} = kappa (I - 3 e e^T) / c^3,  kappa = pi rho a_alpha^3 a_beta^3,  e = c_vec/c,

  i.e. -2 kappa / c^3 along the line of centres and +kappa / c^3 across it (Lamb's values: two
  hulls in tandem carry less fluid than apart, two abreast more).
* Eq 21: the fluid's force on vehicle alpha, F_alpha = -d/dt (dT/dU_alpha) + dT/dx_alpha
  (Lagrange's equations of the second kind; the paper's "+-" is the sign of dc/dx_alpha). With
  the A above this is a sum over the other vehicles beta, with r = x_beta - x_alpha, c = |r|,
  e = r / c and U = U_beta:

      F_{alpha <- beta} = -A(r) dU/dt + kappa / c^4 [6 U (e . U) + 3 e |U|^2 - 15 e (e . U)^2]

  where dU/dt is beta's acceleration under its own forces (the coupled mass matrix solved to
  first order in A, the order of T itself). Two hulls moving together in line repel, abreast
  attract; a hull at rest still feels one that accelerates or moves past it.
* Eqs 22-23: F_alpha joins the vertical and horizontal force balances (eq 23 writes it inside
  k(...), which would make it a velocity; it is a force and is added as one).

Contact is not modelled: for c below a_alpha + a_beta the series is held at its contact value.
A vehicle on the seabed (gliding or at rest) is held by the bed and leaves the coupling. The
coupling enters by Strang splitting: half a kick of F/M, the vehicle's own step, half a kick.
A kick is first order in the step, so a close encounter that a 15 s step does not resolve (the
flow term's kick larger than the hulls' speed: two hulls within contact at about 1 m/s) is
stepped again in 2, 4, ... substeps until it is; unresolved, such kicks feed on each other
(each ~U^2) and run to overflow.
At the default 15 m spacing the coupling is ~0.1 % of the hull's inertia (30 kg of 25 t); it
grows as 1/c^3 within a few hull lengths, as the paper's "interaction when close" suggests.
Hulls released together come within contact in most joint samples, so the coupling moves
resting places by metres (a median of about 10 m against the uncoupled drift in the fleet
suites' convoys), more on slopes and at neutral buoyancy.
"""

from __future__ import annotations

import functools
import json
import math
import time
from dataclasses import dataclass, field

import numba
import numpy as np
from numpy.typing import ArrayLike, NDArray

from ..config import Config, ConfigError, bounded, to_mapping
from ..ocean import build_ocean
from ..scenario import Scenario
from ._jit import FASTMATH
from .cache import cached_positions, cloud_key
from .montecarlo import drift_params, sample_release
from .physics import Constants, forcing_row, inertia_kg, motion, vehicle
from .step import (
    NO_HISTORY,
    STATUS_MOVING,
    STATUS_NAMES,
    advance,
    first_step_s,
    particle_key,
    release,
    splitmix64,
    step_length,
)

__all__ = [
    "ConvoyConfig",
    "ConvoyResult",
    "added_mass_coupling",
    "equivalent_radius_m",
    "interaction_energy",
    "interaction_forces",
    "joint_resting_cloud",
    "simulate_convoy",
]

_jit = numba.njit(cache=True, nogil=True, fastmath=set(FASTMATH))
_inline = numba.njit(cache=True, nogil=True, fastmath=set(FASTMATH), inline="always")


@dataclass(frozen=True)
class ConvoyConfig(Config):
    """How k lost submersibles are released together, and whether the fluid couples them.

    They cruise in line astern, ``spacing_m`` between form centres (15 m: about two hull
    lengths), on the loss event's heading and depth, and fail at the same moment.
    ``interaction: false`` drifts them in the same sea without the coupling of eqs 19-23.
    """

    spacing_m: float = bounded(15.0, gt=0.0, le=1000.0)
    interaction: bool = True


def equivalent_radius_m(displacement_m3: float) -> float:
    """Radius a (m) of the sphere of the hull's displaced volume V: a = (3 V / 4 pi)^(1/3)."""
    return (3.0 * displacement_m3 / (4.0 * math.pi)) ** (1.0 / 3.0)


def added_mass_coupling(r_m: ArrayLike, radius_m: float, rho_kgpm3: float) -> NDArray[np.float64]:
    """The coupling block A_{alpha beta} (3, 3), kg, of two hulls ``r_m`` (3,) apart (eq 20)."""
    r = np.asarray(r_m, dtype=np.float64)
    c = max(float(np.linalg.norm(r)), 2.0 * radius_m)
    e = r / np.linalg.norm(r)
    kappa = math.pi * rho_kgpm3 * radius_m**6
    return kappa * (np.eye(3) - 3.0 * np.outer(e, e)) / c**3


def interaction_energy(
    x_m: ArrayLike, u_mps: ArrayLike, radius_m: float, rho_kgpm3: float
) -> float:
    """The coupling part of eq 20's T (J): sum over pairs of U_alpha^T A_{alpha beta} U_beta.

    ``x_m`` and ``u_mps`` (k, 3): form centres and velocities of k hulls.
    """
    x = np.asarray(x_m, dtype=np.float64)
    u = np.asarray(u_mps, dtype=np.float64)
    total = 0.0
    for a in range(x.shape[0]):
        for b in range(a + 1, x.shape[0]):
            total += float(u[a] @ added_mass_coupling(x[b] - x[a], radius_m, rho_kgpm3) @ u[b])
    return total


def interaction_forces(
    x_m: ArrayLike, u_mps: ArrayLike, du_mps2: ArrayLike, radius_m: float, rho_kgpm3: float
) -> NDArray[np.float64]:
    """Eq 21's force F_alpha (k, 3), N, on each of k hulls at ``x_m`` moving at ``u_mps`` with
    accelerations ``du_mps2`` (all (k, 3)): the kernel's own pair force, summed."""
    x = np.asarray(x_m, dtype=np.float64)
    u = np.asarray(u_mps, dtype=np.float64)
    du = np.asarray(du_mps2, dtype=np.float64)
    kappa = math.pi * rho_kgpm3 * radius_m**6
    out = np.zeros_like(x)
    for a in range(x.shape[0]):
        for b in range(x.shape[0]):
            if a != b:
                r = x[b] - x[a]
                out[a] += _pair_force(*r, *u[b], *du[b], kappa, 2.0 * radius_m)
    return out


@_inline
def _pair_force_parts(
    rx: float, ry: float, rz: float, ux: float, uy: float, uz: float, ax: float, ay: float,
    az: float, kappa: float, contact_m: float,
) -> tuple[float, float, float, float, float, float]:  # fmt: skip
    """F_{alpha <- beta} (N) for beta at r = x_beta - x_alpha, moving at U, accelerating at a,
    in its two parts: -A a (x, y, z), then the flow term kappa / c^4 [...] (x, y, z)."""
    dist = math.sqrt(rx * rx + ry * ry + rz * rz)
    if dist == 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0  # no direction to push along; no contact model
    ex, ey, ez = rx / dist, ry / dist, rz / dist
    dist = max(dist, contact_m)
    e_a = ex * ax + ey * ay + ez * az
    e_u = ex * ux + ey * uy + ez * uz
    u_u = ux * ux + uy * uy + uz * uz
    mass = kappa / dist**3  # -A a = -kappa (a - 3 e (e . a)) / c^3
    flow = kappa / dist**4
    radial = 3.0 * u_u - 15.0 * e_u * e_u
    return (
        -mass * (ax - 3.0 * ex * e_a),
        -mass * (ay - 3.0 * ey * e_a),
        -mass * (az - 3.0 * ez * e_a),
        flow * (6.0 * ux * e_u + radial * ex),
        flow * (6.0 * uy * e_u + radial * ey),
        flow * (6.0 * uz * e_u + radial * ez),
    )


@_inline
def _pair_force(
    rx: float, ry: float, rz: float, ux: float, uy: float, uz: float, ax: float, ay: float,
    az: float, kappa: float, contact_m: float,
) -> tuple[float, float, float]:  # fmt: skip
    """F_{alpha <- beta} (N) for beta at r = x_beta - x_alpha, moving at U, accelerating at a."""
    mx, my, mz, fx, fy, fz = _pair_force_parts(rx, ry, rz, ux, uy, uz, ax, ay, az, kappa, contact_m)
    return mx + fx, my + fy, mz + fz


# A step of a close encounter whose flow-term kick exceeds MAX_FLOW_KICK_PER_SPEED times the
# fastest free hull's speed is redone in up to 2^MAX_HALVINGS substeps: the split kick is first
# order in the step, and a kick larger than the speed itself is no perturbation: it reverses or
# multiplies a velocity in one step, and repeated, such kicks feed on each other (~U^2 each) and
# run to overflow. Resolved at 1, a close pass deviates half as far from the uncoupled drift as
# one let through up to 2.5 times the speed.
MAX_FLOW_KICK_PER_SPEED = 1.0
MAX_HALVINGS = 12
_UNRESOLVED = f"convoy coupling: a close encounter unresolved in {1 << MAX_HALVINGS} substeps"


@_jit
def _coupling_kick(
    t: float, h: float, s: np.ndarray, status: np.ndarray, on_bed: np.ndarray, fp: tuple,
    depth: np.ndarray,
    density: np.ndarray, currents: np.ndarray, c: Constants, radius_m: float,
    own: np.ndarray, mass: np.ndarray, rho: np.ndarray,
) -> bool:  # fmt: skip
    """Add h F_alpha / M_alpha to the velocity of every free vehicle of one joint sample (still
    moving, off the bed: the bed holds the others). Returns whether the kick resolved the
    encounter: no hull's flow-term kick over MAX_FLOW_KICK_PER_SPEED times the fastest speed.

    ``own``, ``mass`` (k, 3) and ``rho`` (k,) are scratch: each vehicle's acceleration under its
    own forces (dU_beta/dt of eq 21), its inertia per axis and the water's density there.
    """
    n = s.shape[0]
    free = np.empty(n, dtype=np.bool_)
    for j in range(n):
        free[j] = status[j] == STATUS_MOVING and not on_bed[j]
    fastest_mps = 0.0
    for j in range(n):
        if not free[j]:
            continue
        x, y, z, u, v, w = s[j, 0], s[j, 1], s[j, 2], s[j, 3], s[j, 4], s[j, 5]
        own[j, 0], own[j, 1], own[j, 2] = motion(
            t, x, y, z, u, v, w, depth[j], fp, density, currents, c
        )
        wet_kg, rho_j, _ = vehicle(t, x, y, z, density, c)
        rho[j] = rho_j
        mass[j, 0], mass[j, 1], mass[j, 2] = inertia_kg(wet_kg, rho_j, c)
        fastest_mps = max(fastest_mps, math.sqrt(u * u + v * v + w * w))
    kappa_per_rho = math.pi * radius_m**6
    resolved = True
    for a in range(n):
        if not free[a]:
            continue
        flow_x, flow_y, flow_z = 0.0, 0.0, 0.0
        for b in range(n):
            if b == a or not free[b]:
                continue
            mx, my, mz, qx, qy, qz = _pair_force_parts(
                s[b, 0] - s[a, 0], s[b, 1] - s[a, 1], s[b, 2] - s[a, 2], s[b, 3], s[b, 4],
                s[b, 5], own[b, 0], own[b, 1], own[b, 2], kappa_per_rho * rho[a], 2.0 * radius_m,
            )  # fmt: skip
            s[a, 3] += h * (mx + qx) / mass[a, 0]
            s[a, 4] += h * (my + qy) / mass[a, 1]
            s[a, 5] += h * (mz + qz) / mass[a, 2]
            flow_x += qx
            flow_y += qy
            flow_z += qz
        flow_kick_mps = h * math.sqrt(
            (flow_x / mass[a, 0]) ** 2 + (flow_y / mass[a, 1]) ** 2 + (flow_z / mass[a, 2]) ** 2
        )
        if flow_kick_mps > MAX_FLOW_KICK_PER_SPEED * fastest_mps:
            resolved = False
    return resolved


@_inline
def _convoy_step(
    t: float, dt: float, counter: int, s: np.ndarray, status: np.ndarray, t_rest: np.ndarray,
    keys: np.ndarray, on_bed: np.ndarray, depth: np.ndarray, histories: list, fp: tuple,
    depth_m: np.ndarray, density: np.ndarray, currents: np.ndarray, c: Constants,
    radius_m: float, couple: bool, own: np.ndarray, mass: np.ndarray, rho: np.ndarray,
) -> tuple[int, bool]:  # fmt: skip
    """One Strang step of one joint sample from time t: half a kick, each vehicle's own step
    (white noise drawn at ``counter``), half a kick. Returns (how many vehicles came to rest,
    whether both kicks resolved the encounter)."""
    resolved = True
    if couple:
        resolved = _coupling_kick(
            t, 0.5 * dt, s, status, on_bed, fp, depth, density, currents, c, radius_m,
            own, mass, rho,
        )  # fmt: skip
    stopped = 0
    for j in range(s.shape[0]):
        if status[j] != STATUS_MOVING:
            continue
        state, bed, depth_j, reached, histories[j] = advance(
            t, dt, counter, s[j], fp, keys[j], on_bed[j], depth[j], depth_m, density,
            currents, c, histories[j],
        )  # fmt: skip
        on_bed[j], depth[j] = bed, depth_j
        if state != STATUS_MOVING:
            status[j] = state
            t_rest[j] = reached
            stopped += 1
    if couple:
        resolved &= _coupling_kick(
            t + dt, 0.5 * dt, s, status, on_bed, fp, depth, density, currents, c, radius_m,
            own, mass, rho,
        )  # fmt: skip
    return stopped, resolved


# Serial: a cloud's worth of vehicles in samples of k runs in about a second, and a parallel
# build of this kernel takes twice as long to compile (~30 s) as the serial one.
@numba.njit(cache=True, fastmath=set(FASTMATH))
def _integrate_convoy(
    state0: np.ndarray, forcing: np.ndarray, depth_m: np.ndarray, density: np.ndarray,
    currents: np.ndarray, c: Constants, seed: int, radius_m: float, couple: bool,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # fmt: skip
    """Drift S joint samples of k vehicles, state0 (S, k, 6), forcing (S, 6), to rest together.

    Vehicle j of sample n draws its white noise as particle n k + j of ``lanes.integrate``
    with the same seed, so without the coupling each vehicle is that particle, step for step.
    A step that does not resolve a close encounter is taken again as 2, 4, ... substeps, each
    drawing its own white noise (the step's variance in all).
    """
    n_samples, n_vehicles = state0.shape[0], state0.shape[1]
    final = state0.copy()
    status = np.zeros((n_samples, n_vehicles), dtype=np.int8)
    t_rest = np.full((n_samples, n_vehicles), c.max_time_s)
    root = splitmix64(np.uint64(seed))
    saved_s = np.empty((n_vehicles, 6))
    saved_status = np.empty(n_vehicles, dtype=np.int8)
    saved_rest = np.empty(n_vehicles)
    saved_bed = np.empty(n_vehicles, dtype=np.bool_)
    saved_depth = np.empty(n_vehicles)
    for n in range(n_samples):
        s = final[n]
        fp = forcing_row(forcing, n)
        keys = np.empty(n_vehicles, dtype=np.uint64)
        on_bed = np.empty(n_vehicles, dtype=np.bool_)
        depth = np.empty(n_vehicles)
        own = np.empty((n_vehicles, 3))
        mass = np.empty((n_vehicles, 3))
        rho = np.empty(n_vehicles)
        histories = [NO_HISTORY] * n_vehicles
        saved_histories = [NO_HISTORY] * n_vehicles
        for j in range(n_vehicles):
            keys[j] = particle_key(root, n * n_vehicles + j)
            s[j, 2], on_bed[j], depth[j] = release(s[j, 0], s[j, 1], s[j, 2], depth_m, c)
        t = 0.0
        k = 0
        step_s = first_step_s(c)
        moving = n_vehicles
        while t < c.max_time_s and moving > 0:
            dt, step_s = step_length(step_s, t, c)
            if couple:
                saved_s[:] = s
                saved_status[:] = status[n]
                saved_rest[:] = t_rest[n]
                saved_bed[:] = on_bed
                saved_depth[:] = depth
                for j in range(n_vehicles):
                    saved_histories[j] = histories[j]
            parts = 1
            while True:
                stopped, resolved = 0, True
                sub_s = dt / parts
                for i in range(parts):
                    # substep i of `parts` draws counter (parts + i) 2^32 + k: none of them is a
                    # step's own counter k, nor another substep's
                    counter = k if parts == 1 else ((parts + i) << 32) + k
                    done, resolved = _convoy_step(
                        t + i * sub_s, sub_s, counter, s, status[n], t_rest[n], keys, on_bed,
                        depth, histories, fp, depth_m, density, currents, c, radius_m, couple,
                        own, mass, rho,
                    )  # fmt: skip
                    stopped += done
                    if not resolved:
                        break
                if resolved:
                    break
                if parts == 1 << MAX_HALVINGS:
                    raise ValueError(_UNRESOLVED)
                s[:] = saved_s
                status[n, :] = saved_status
                t_rest[n, :] = saved_rest
                on_bed[:] = saved_bed
                depth[:] = saved_depth
                for j in range(n_vehicles):
                    histories[j] = saved_histories[j]
                parts *= 2
            moving -= stopped
            t += dt
            k += 1
    return final, status, t_rest


@dataclass(frozen=True, eq=False)
class ConvoyResult:
    """Where S joint samples of k vehicles came to rest (NED metres from the host ship)."""

    scenario: Scenario
    seed: int
    convoy: ConvoyConfig
    release_m: np.ndarray  # (S, k, 3) position at the failure
    final_m: np.ndarray  # (S, k, 3) resting (or last) position
    status: np.ndarray  # (S, k) int8 index into STATUS_NAMES
    time_to_rest_s: np.ndarray  # (S, k) from the failure; max_time_s if still moving
    wall_s: float
    status_names: tuple[str, ...] = field(default=STATUS_NAMES)

    @property
    def n_samples(self) -> int:
        return int(self.final_m.shape[0])

    @property
    def n_vehicles(self) -> int:
        return int(self.final_m.shape[1])


def _line_astern(
    scenario: Scenario, state: np.ndarray, n_vehicles: int, spacing_m: float
) -> np.ndarray:
    """The convoy (S, k, 6): vehicle j  j x spacing astern of the released leader (S, 6)."""
    velocity = state[:, 3:5]
    speed = np.hypot(velocity[:, 0], velocity[:, 1])[:, None]
    # a convoy stopped in the water has no astern: it lines up southward of its leader
    ahead = np.divide(velocity, speed, out=np.tile([1.0, 0.0], (len(state), 1)), where=speed > 0)
    convoy = np.repeat(state[:, None, :], n_vehicles, axis=1)
    convoy[:, :, 0:2] -= spacing_m * np.arange(n_vehicles)[None, :, None] * ahead[:, None, :]
    too_long = ConfigError(
        f"n_vehicles = {n_vehicles}: a convoy {spacing_m:g} m apart reaches land or the edge of "
        "the bathymetry astern of some failure points; fewer vehicles or a smaller spacing_m"
    )
    try:
        seafloor_m = build_ocean(scenario).depth_at(convoy[..., 0], convoy[..., 1])
    except ValueError:  # outside the bathymetry grid
        raise too_long from None
    if np.any(seafloor_m <= 0.0):
        raise too_long
    convoy[..., 2] = np.minimum(convoy[..., 2], 0.99 * seafloor_m)
    return convoy


def simulate_convoy(
    scenario: Scenario,
    n_samples: int,
    n_vehicles: int,
    seed: int = 0,
    convoy: ConvoyConfig | None = None,
) -> ConvoyResult:
    """Drift ``n_samples`` joint releases of ``n_vehicles`` submersibles to rest (same seed, same
    bits). The leaders' releases and the forcing are those of ``simulate_drift`` with this seed.
    """
    for name, value in (("n_samples", n_samples), ("n_vehicles", n_vehicles)):
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ConfigError(f"{name} = {value!r}: must be an integer >= 1")
    convoy = convoy or ConvoyConfig()
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    rng = np.random.default_rng(seed)
    leaders, forcing = sample_release(scenario, ocean, int(n_samples), rng)
    noise_seed = int(rng.integers(0, 2**62))
    state0 = _line_astern(scenario, leaders, int(n_vehicles), convoy.spacing_m)
    radius_m = equivalent_radius_m(scenario.submersible.displacement_m3)
    start = time.perf_counter()
    final, status, t_rest = _integrate_convoy(
        state0, forcing, params.depth_m, params.density_kgpm3, params.currents_mps,
        params.const, noise_seed, radius_m, convoy.interaction and n_vehicles > 1,
    )  # fmt: skip
    return ConvoyResult(
        scenario=scenario,
        seed=seed,
        convoy=convoy,
        release_m=state0[..., :3].copy(),
        final_m=final[..., :3].copy(),
        status=status,
        time_to_rest_s=t_rest,
        wall_s=time.perf_counter() - start,
    )


@functools.lru_cache(maxsize=8)
def joint_resting_cloud(
    scenario: Scenario, n_samples: int, n_vehicles: int, seed: int, convoy: ConvoyConfig
) -> np.ndarray:
    """Horizontal resting positions (S, k, 2) of the convoy's Monte Carlo, read-only, cached.

    Like ``envs.generator.resting_cloud``, vehicles that never came to rest are kept where they
    were last seen.
    """
    convoy_text = json.dumps(to_mapping(convoy), sort_keys=True)
    key = cloud_key(scenario, n_samples, seed, "convoy", n_vehicles, convoy_text)
    return cached_positions(
        key,
        n_samples,
        n_vehicles,
        lambda: simulate_convoy(scenario, n_samples, n_vehicles, seed, convoy).final_m,
    )
