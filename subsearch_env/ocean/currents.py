"""The current v_c of eq 2, as profiles in depth: wind-driven, Stokes drift and ocean current.

Vectors are (north, east) in m/s; ``toward`` angles are degrees clockwise from north. Tidal,
set-up and thermal terms of eq 2 are not modelled (the paper drops them too).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike

from ..scenario import CurrentConfig, WaveComponent, WindConfig

__all__ = [
    "KINEMATIC_VISCOSITY_M2PS",
    "bottom_friction_velocity_mps",
    "log_law_factor",
    "ocean_current_profile",
    "stokes_drift_profile",
    "unit_vector",
    "wind_current_profile",
    "wind_surface_current",
]

KINEMATIC_VISCOSITY_M2PS = 1.35e-6  # seawater near 13 C, the deep Mediterranean


def unit_vector(toward_deg: float) -> np.ndarray:
    """(north, east) unit vector pointing toward ``toward_deg``."""
    a = math.radians(toward_deg)
    return np.array([math.cos(a), math.sin(a)])


def wind_surface_current(wind: WindConfig) -> np.ndarray:
    """v_w(0) = 0.02 v10 (eq 5), flowing downwind (the paper neglects Ekman turning)."""
    return wind.current_factor * wind.speed_10m_mps * unit_vector((wind.from_deg + 180.0) % 360.0)


def wind_current_profile(depth_m: ArrayLike, reference_depth_m: float) -> np.ndarray:
    """Eq 4's shape (d0 - z)/d0 above d0, zero below: multiply by v_w(0)."""
    z = np.asarray(depth_m, dtype=float)
    return np.clip((reference_depth_m - z) / reference_depth_m, 0.0, 1.0)


def stokes_drift_profile(depth_m: ArrayLike, waves: tuple[WaveComponent, ...]) -> np.ndarray:
    """Eq 3: sum_i 4 pi^2 A_i^2 / (T_i lambda_i) exp(-4 pi z / lambda_i), shape (nz, 2).

    A_i is the amplitude (half the wave height): eq 3 calls it wave height, but k omega A^2 is
    Stokes' result for amplitude.
    """
    z = np.asarray(depth_m, dtype=float)[:, None]
    drift = np.zeros((z.shape[0], 2))
    for wave in waves:
        amplitude_m = wave.height_m / 2.0
        wavelength_m = wave.resolved_wavelength_m
        surface_mps = 4.0 * math.pi**2 * amplitude_m**2 / (wave.period_s * wavelength_m)
        decay = np.exp(-4.0 * math.pi * z / wavelength_m)
        drift += surface_mps * decay * unit_vector(wave.toward_deg)
    return drift


def ocean_current_profile(depth_m: ArrayLike, current: CurrentConfig) -> np.ndarray:
    """v_m(z) above the bottom layer: speed times the piecewise-linear factor, shape (nz, 2)."""
    z = np.asarray(depth_m, dtype=float)
    factor = np.interp(z, current.profile_depth_m, current.profile_factor)
    return (current.speed_mps * factor)[:, None] * unit_vector(current.toward_deg)


def bottom_friction_velocity_mps(speed_mps: float, layer_m: float) -> float:
    """u* of the smooth-wall log law (eq 6) that gives ``speed_mps`` at ``layer_m`` above bed.

    Eq 6 reads v = 2.5 u* ln(6.34e6 u* h): 6.34e6 is 9/nu, the smooth-wall roughness
    z0 = nu / (9 u*). Solved by fixed-point iteration (it contracts: ln varies slowly).
    """
    if speed_mps <= 0.0 or layer_m <= 0.0:
        return 0.0
    u_star = 0.03 * speed_mps
    for _ in range(50):
        reach = 9.0 * u_star * layer_m / KINEMATIC_VISCOSITY_M2PS
        if reach <= 1.0:  # a current too slow for a log layer (under a um/s): none
            return 0.0
        u_star = speed_mps / (2.5 * math.log(reach))
    return u_star


def log_law_factor(height_above_bed_m: ArrayLike, u_star_mps: float, layer_m: float) -> np.ndarray:
    """u(h) / u(layer) in the bottom layer (eq 6), 1 above it and 0 at the bed."""
    h = np.asarray(height_above_bed_m, dtype=float)
    if u_star_mps <= 0.0 or layer_m <= 0.0:
        return np.ones_like(h)
    scale = 9.0 * u_star_mps / KINEMATIC_VISCOSITY_M2PS
    inside = np.log(np.maximum(scale * h, 1.0)) / math.log(scale * layer_m)
    return np.where(h >= layer_m, 1.0, np.clip(inside, 0.0, 1.0))
