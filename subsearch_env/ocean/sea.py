"""One scenario's sea on its local NED frame: the grid and the depth tables the kernels read.

:func:`build_ocean` turns a scenario into an :class:`Ocean` (cached per scenario): the
bathymetry resampled onto the local frame, and depth tables of density and current that the
drift kernels interpolate. It checks the scenario against the data as it builds: host ship and
loss point inside the grid, at sea, and above the seafloor.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from ..config import ConfigError
from ..scenario import Scenario
from .bathymetry import Bathymetry, load_bathymetry, shipped_bathymetry
from .climatology import shipped_ts
from .currents import (
    bottom_friction_velocity_mps,
    ocean_current_profile,
    stokes_drift_profile,
    wind_surface_current,
)
from .density import paper_density, teos10_density
from .frame import LocalFrame

__all__ = ["TABLE_DZ_M", "Ocean", "build_ocean"]

TABLE_DZ_M = 1.0


@dataclass(frozen=True, eq=False)
class Ocean:
    """One scenario's sea: the grid on the local frame and depth tables (SI units)."""

    frame: LocalFrame
    bathymetry: Bathymetry
    depth_m: np.ndarray  # (n_x, n_y): n_x along north (latitude), n_y along east
    grid_x0_m: float
    grid_dx_m: float
    grid_y0_m: float
    grid_dy_m: float
    table_depth_m: np.ndarray  # (n_z,) 0, dz, 2 dz, ... of the current tables
    density_depth_m: np.ndarray  # (n_dz,) depths of the density columns
    density_kgpm3: np.ndarray  # (n_dx, n_dy, n_dz): one column per T/S node, or (1, 1, n_dz)
    density_x0_m: float  # column (0, 0) lies at (density_x0_m, density_y0_m)
    density_dx_m: float
    density_y0_m: float
    density_dy_m: float
    stokes_mps: np.ndarray  # (n_z, 2) nominal Stokes drift
    ocean_mps: np.ndarray  # (n_z, 2) nominal ocean current above the bottom layer
    wind_surface_mps: np.ndarray  # (2,) v_w(0)
    bottom_u_star_mps: float

    def depth_at(self, x_m: ArrayLike, y_m: ArrayLike) -> np.ndarray:
        """Seafloor depth (m, positive down) at local points; raises outside the grid."""
        lat, lon = self.frame.to_latlon(x_m, y_m)
        return self.bathymetry.depth_at(lat, lon)

    def density_at(self, x_m: ArrayLike, y_m: ArrayLike, z_m: ArrayLike) -> np.ndarray:
        """rho (kg/m^3) at local points, interpolated as the drift kernel does."""
        x, y, z = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (x_m, y_m, z_m)))
        n_x, n_y, _ = self.density_kgpm3.shape
        fi = np.clip((x - self.density_x0_m) / self.density_dx_m, 0, n_x - 1)
        fj = np.clip((y - self.density_y0_m) / self.density_dy_m, 0, n_y - 1)
        rho = np.zeros(x.shape)
        for i_node in range(n_x):
            wi = np.clip(1.0 - np.abs(fi - i_node), 0.0, 1.0)
            for j_node in range(n_y):
                wj = np.clip(1.0 - np.abs(fj - j_node), 0.0, 1.0)
                column = self.density_kgpm3[i_node, j_node]
                rho += wi * wj * np.interp(z, self.density_depth_m, column)
        return rho

    @property
    def extent_m(self) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) of the grid in the local frame."""
        n_x, n_y = self.depth_m.shape
        return (
            self.grid_x0_m,
            self.grid_x0_m + (n_x - 1) * self.grid_dx_m,
            self.grid_y0_m,
            self.grid_y0_m + (n_y - 1) * self.grid_dy_m,
        )


def _uniform_step(axis: np.ndarray, name: str, source: str) -> float:
    steps = np.diff(axis)
    if not np.allclose(steps, steps[0], rtol=1e-4, atol=0.0):
        raise ConfigError(
            f"{source}: {name} spacing is not uniform (the drift needs a regular grid)"
        )
    return float(steps.mean())


def _check_point(
    frame: LocalFrame, bathymetry: Bathymetry, field: str, x_m: float, y_m: float, depth_m: float
) -> None:
    lat, lon = frame.to_latlon(x_m, y_m)
    if not bool(bathymetry.contains(lat, lon)):
        b = bathymetry.bounds
        raise ConfigError(
            f"{field}: {float(lat):.3f}N {float(lon):.3f}E lies outside the bathymetry grid "
            f"({b[0]:.2f}..{b[1]:.2f}N, {b[2]:.2f}..{b[3]:.2f}E)"
        )
    seafloor_m = float(bathymetry.depth_at(lat, lon))
    if seafloor_m <= 0.0:
        raise ConfigError(f"{field}: {float(lat):.3f}N {float(lon):.3f}E is on land")
    if depth_m >= seafloor_m:
        raise ConfigError(
            f"{field}: depth {depth_m:.0f} m must be above the seafloor ({seafloor_m:.0f} m there)"
        )


@dataclass(frozen=True, eq=False)
class _DensityColumns:
    depth_m: np.ndarray
    rho: np.ndarray  # (n_dx, n_dy, n_dz)
    x0_m: float = 0.0
    dx_m: float = 1.0
    y0_m: float = 0.0
    dy_m: float = 1.0


def _density_columns(scenario: Scenario, frame: LocalFrame, max_depth_m: float) -> _DensityColumns:
    """rho(z) at the ship (modes paper, teos10) or rho(x, y, z) on the T/S grid (teos10_xyz)."""
    sea, host = scenario.sea, scenario.host_ship
    if sea.density.mode == "paper":
        depth = np.arange(0.0, max_depth_m + 101.0, 1.0)
        rho = paper_density(depth, sea.density.paper_max_depth_m)
        return _DensityColumns(depth, np.ascontiguousarray(rho[None, None]))
    try:
        ts = shipped_ts(sea.region)
        profile = ts.profile_at(host.lat_deg, host.lon_deg)  # also: the ship lies in the box
    except ValueError as exc:
        raise ConfigError(f"sea.density: mode {sea.density.mode} needs T/S data: {exc}") from None
    if sea.density.mode == "teos10":
        depth = np.arange(0.0, max_depth_m + 101.0, 1.0)
        rho = teos10_density(depth, *profile, host.lat_deg, host.lon_deg)
        return _DensityColumns(depth, np.ascontiguousarray(rho[None, None]))
    depth, rho = _node_columns(sea.region, max_depth_m)
    x0, y0 = frame.to_ned(ts.lat_deg[0], ts.lon_deg[0])
    return _DensityColumns(
        depth,
        rho,
        float(x0),
        float(np.diff(ts.lat_deg).mean()) * frame.metres_per_deg_lat,
        float(y0),
        float(np.diff(ts.lon_deg).mean()) * frame.metres_per_deg_lon,
    )


@functools.lru_cache(maxsize=4)
def _node_columns(region: str, max_depth_m: float) -> tuple[np.ndarray, np.ndarray]:
    """Eq 18's rho(z) at every T/S node of ``region``: the same for every scenario there
    (only the frame moves), so computed once (0.6 s for the Caribbean's 594 columns) and
    shared by their oceans, which only read it."""
    ts = shipped_ts(region)
    # A column per climatology node; 5-m steps keep the table small over deep basins.
    depth = np.arange(0.0, max_depth_m + 105.0, 5.0)
    n_lat, n_lon = ts.lat_deg.size, ts.lon_deg.size
    rho = np.empty((n_lat, n_lon, depth.size))
    for i in range(n_lat):
        for j in range(n_lon):
            # Land nodes borrow the nearest wet column, so coasts interpolate from the sea.
            lat, lon = ts.lat_deg[i], ts.lon_deg[j]
            profile = ts.profile_at(lat, lon)
            rho[i, j] = teos10_density(depth, *profile, float(lat), float(lon))
    depth.setflags(write=False)  # (rho stays writable: the kernels are compiled for that)
    return depth, rho


@functools.lru_cache(maxsize=16)
def build_ocean(scenario: Scenario) -> Ocean:
    """The scenario's sea on its local frame, validated against the data."""
    sea = scenario.sea
    host = scenario.host_ship
    frame = LocalFrame(host.lat_deg, host.lon_deg)
    if sea.bathymetry_file is not None:
        try:
            bathymetry = load_bathymetry(sea.bathymetry_file)
        except (ValueError, OSError) as exc:
            raise ConfigError(f"sea.bathymetry_file: {exc}") from None
    else:
        bathymetry = shipped_bathymetry(sea.region)
    loss = scenario.loss
    _check_point(frame, bathymetry, "host_ship", 0.0, 0.0, 0.0)
    _check_point(
        frame,
        bathymetry,
        "loss.last_known",
        loss.last_known_north_m,
        loss.last_known_east_m,
        loss.last_known_depth_m,
    )
    dlat = _uniform_step(bathymetry.lat_deg, "latitude", bathymetry.source)
    dlon = _uniform_step(bathymetry.lon_deg, "longitude", bathymetry.source)
    grid_x0, grid_y0 = frame.to_ned(bathymetry.lat_deg[0], bathymetry.lon_deg[0])
    max_depth_m = max(float(np.nanmax(bathymetry.depth_m)), 1.0)
    table_depth_m = np.arange(0.0, max_depth_m + 100.0 + TABLE_DZ_M, TABLE_DZ_M)

    density = _density_columns(scenario, frame, max_depth_m)
    current = sea.current
    ocean_mps = ocean_current_profile(table_depth_m, current)
    bottom_speed_mps = float(np.hypot(*ocean_mps[-1]))
    ocean = Ocean(
        frame=frame,
        bathymetry=bathymetry,
        depth_m=np.ascontiguousarray(bathymetry.depth_m, dtype=np.float64),
        grid_x0_m=float(grid_x0),
        grid_dx_m=dlat * frame.metres_per_deg_lat,
        grid_y0_m=float(grid_y0),
        grid_dy_m=dlon * frame.metres_per_deg_lon,
        table_depth_m=table_depth_m,
        density_depth_m=density.depth_m,
        density_kgpm3=density.rho,
        density_x0_m=density.x0_m,
        density_dx_m=density.dx_m,
        density_y0_m=density.y0_m,
        density_dy_m=density.dy_m,
        stokes_mps=np.ascontiguousarray(stokes_drift_profile(table_depth_m, sea.waves)),
        ocean_mps=np.ascontiguousarray(ocean_mps),
        wind_surface_mps=wind_surface_current(sea.wind),
        bottom_u_star_mps=bottom_friction_velocity_mps(bottom_speed_mps, current.bottom_layer_m),
    )
    reach_m = loss.cruise_speed_mps * loss.time_since_contact_s
    x_min, x_max, y_min, y_max = ocean.extent_m
    if not (
        x_min < loss.last_known_north_m - reach_m
        and loss.last_known_north_m + reach_m < x_max
        and y_min < loss.last_known_east_m - reach_m
        and loss.last_known_east_m + reach_m < y_max
    ):
        raise ConfigError(
            f"loss: the vehicle may have cruised {reach_m:.0f} m from its last known position, "
            "past the edge of the bathymetry grid"
        )
    if not math.isfinite(ocean.bottom_u_star_mps):
        raise ConfigError("sea.current: the bottom log layer has no finite friction velocity")
    return ocean
