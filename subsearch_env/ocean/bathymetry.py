"""Seafloor depth on a regular lat/lon grid: the shipped ETOPO5 boxes or a user's NetCDF-3 grid."""

from __future__ import annotations

import functools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike
from scipy.io import netcdf_file

DATA_DIR = Path(__file__).resolve().parents[1] / "data"
REGIONS = ("ionian", "caribbean")

LAT_NAMES = ("lat", "latitude", "y")
LON_NAMES = ("lon", "longitude", "x")
DATA_NAMES = ("elevation", "z", "rose", "depth", "band1")
_NETCDF3_MAGIC = (b"CDF\x01", b"CDF\x02")
# Earth's relief: Everest (8,849 m) to the Challenger Deep (10,935 m), with room to spare.
MAX_HEIGHT_M = 9000.0
MAX_DEPTH_M = 11500.0
# Fill values that writers use when a file does not declare its own: NetCDF's default for
# floats, shorts and ints, and GDAL's for shorts. A grid holding one has unfilled cells.
UNDECLARED_FILLS = (9.969209968386869e36, -32767, -32768, -2147483647)
_HDF5_MAGIC = b"\x89HDF\r\n\x1a\n"


def shipped_file(stem: str, region: str) -> Path:
    """Path of the shipped ``{stem}_{region}.nc``; ValueError for an unknown region."""
    if region not in REGIONS:
        raise ValueError(f"unknown region {region!r}; known regions: {', '.join(REGIONS)}")
    return DATA_DIR / f"{stem}_{region}.nc"


def wrap_lon(lon_deg: ArrayLike) -> np.ndarray:
    """Longitude (degrees) wrapped to [-180, 180)."""
    return (np.asarray(lon_deg, dtype=np.float64) + 180.0) % 360.0 - 180.0


def frozen_array(values: ArrayLike, dtype: type = np.float64) -> np.ndarray:
    """A read-only copy of ``values``."""
    # Shipped grids are cached and shared: a caller must not be able to edit them in place.
    array = np.array(values, dtype=dtype)
    array.setflags(write=False)
    return array


def check_axis(axis: np.ndarray, name: str, owner: str) -> None:
    """ValueError, naming ``owner`` and ``name``, unless ``axis`` is 1-D, finite, ascending."""
    if axis.ndim != 1 or axis.size < 2:
        raise ValueError(
            f"{owner}: {name} must be 1-D with at least 2 nodes, got shape {axis.shape}"
        )
    if not np.all(np.isfinite(axis)):
        raise ValueError(f"{owner}: {name} has non-finite values")
    if not np.all(np.diff(axis) > 0):
        raise ValueError(f"{owner}: {name} is not strictly ascending")


def bilinear(lat_axis: np.ndarray, lon_axis: np.ndarray, grid: np.ndarray,
             lat_deg: np.ndarray, lon_deg: np.ndarray) -> np.ndarray:
    """Bilinear interpolation of ``grid[..., lat, lon]`` at points already known to be inside."""
    i = np.clip(np.searchsorted(lat_axis, lat_deg, side="right") - 1, 0, lat_axis.size - 2)
    j = np.clip(np.searchsorted(lon_axis, lon_deg, side="right") - 1, 0, lon_axis.size - 2)
    t = (lat_deg - lat_axis[i]) / (lat_axis[i + 1] - lat_axis[i])
    s = (lon_deg - lon_axis[j]) / (lon_axis[j + 1] - lon_axis[j])
    return ((1 - t) * (1 - s) * grid[..., i, j] + (1 - t) * s * grid[..., i, j + 1]
            + t * (1 - s) * grid[..., i + 1, j] + t * s * grid[..., i + 1, j + 1])


def check_inside(lat_axis: np.ndarray, lon_axis: np.ndarray, lat_deg: np.ndarray,
                 lon_deg: np.ndarray, owner: str) -> None:
    """Raise ValueError naming the first point outside the grid and the grid bounds."""
    inside = ((lat_deg >= lat_axis[0]) & (lat_deg <= lat_axis[-1])
              & (lon_deg >= lon_axis[0]) & (lon_deg <= lon_axis[-1]))
    if not np.all(inside):
        bad = np.argwhere(~inside)[0]
        lat_bad, lon_bad = lat_deg[tuple(bad)], lon_deg[tuple(bad)]
        raise ValueError(
            f"point ({lat_bad:g}N, {lon_bad:g}E) is outside {owner}: lat {lat_axis[0]:g}.."
            f"{lat_axis[-1]:g}, lon {lon_axis[0]:g}..{lon_axis[-1]:g} deg"
        )


@dataclass(frozen=True, eq=False)
class Bathymetry:
    """A regular lat/lon grid of seafloor depth."""

    lat_deg: np.ndarray  # (n_lat,) strictly ascending, degrees north
    lon_deg: np.ndarray  # (n_lon,) strictly ascending, degrees east in [-180, 180)
    depth_m: np.ndarray  # (n_lat, n_lon) float64, positive DOWN; <= 0 on land
    source: str  # file path or description

    def __post_init__(self) -> None:
        for name in ("lat_deg", "lon_deg", "depth_m"):
            object.__setattr__(self, name, frozen_array(getattr(self, name)))
        check_axis(self.lat_deg, "lat_deg", self.source)
        check_axis(self.lon_deg, "lon_deg", self.source)
        if self.lat_deg[0] < -90 or self.lat_deg[-1] > 90:
            raise ValueError(f"{self.source}: lat_deg outside [-90, 90]")
        if self.lon_deg[0] < -180 or self.lon_deg[-1] >= 180:
            raise ValueError(f"{self.source}: lon_deg outside [-180, 180)")
        expected = (self.lat_deg.size, self.lon_deg.size)
        if self.depth_m.shape != expected:
            raise ValueError(
                f"{self.source}: depth_m has shape {self.depth_m.shape}, expected {expected}"
            )
        if not np.all(np.isfinite(self.depth_m)):
            raise ValueError(
                f"{self.source}: depth_m has {np.count_nonzero(~np.isfinite(self.depth_m))} "
                "non-finite values"
            )
        check_depth_range(self.depth_m, self.source, "depth_m")

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """(lat_min, lat_max, lon_min, lon_max) in degrees."""
        return (float(self.lat_deg[0]), float(self.lat_deg[-1]),
                float(self.lon_deg[0]), float(self.lon_deg[-1]))

    def contains(self, lat_deg: ArrayLike, lon_deg: ArrayLike) -> np.ndarray:
        """Whether each point (degrees; any longitude convention) lies on the grid."""
        lat, lon = np.broadcast_arrays(np.asarray(lat_deg, dtype=np.float64), wrap_lon(lon_deg))
        lat_min, lat_max, lon_min, lon_max = self.bounds
        return (lat >= lat_min) & (lat <= lat_max) & (lon >= lon_min) & (lon <= lon_max)

    def depth_at(self, lat_deg: ArrayLike, lon_deg: ArrayLike) -> np.ndarray:
        """Bilinear depth (m, positive down) at points in degrees; ValueError if any is outside."""
        lat, lon = np.broadcast_arrays(np.asarray(lat_deg, dtype=np.float64), wrap_lon(lon_deg))
        check_inside(self.lat_deg, self.lon_deg, lat, lon, f"the bathymetry grid {self.source}")
        return np.asarray(bilinear(self.lat_deg, self.lon_deg, self.depth_m, lat, lon))


def check_depth_range(depth_m: np.ndarray, source: str, name: str) -> None:
    """ValueError, naming ``source`` and ``name``, unless every depth (m, positive down) lies
    between MAX_HEIGHT_M above the sea and MAX_DEPTH_M below it."""
    bad = (depth_m < -MAX_HEIGHT_M) | (depth_m > MAX_DEPTH_M)
    if bad.any():
        first = tuple(int(k) for k in np.argwhere(bad)[0])
        raise ValueError(
            f"{source}: {name} has {int(bad.sum())} cells outside Earth's relief "
            f"({MAX_HEIGHT_M:.0f} m high to {MAX_DEPTH_M:.0f} m deep), e.g. a depth of "
            f"{float(depth_m[first]):.6g} m at index {first}; check its units, sign and fill values"
        )


def _check_fills(raw: np.ndarray, attrs: dict, path: Path, name: str) -> None:
    """ValueError if ``raw`` holds a common fill value that ``attrs`` does not declare."""
    keys = [key for key in ("_FillValue", "missing_value") if key in attrs]
    declared_values = np.concatenate([np.atleast_1d(attrs[key]) for key in keys] or [[]])
    for fill in dict.fromkeys(UNDECLARED_FILLS):
        if np.isin(fill, declared_values):
            continue
        if np.issubdtype(raw.dtype, np.integer):
            info = np.iinfo(raw.dtype)
            if not info.min <= fill <= info.max or isinstance(fill, float):
                continue
            hits = raw == fill
        else:
            hits = np.isclose(raw, fill, rtol=1e-6, atol=0.0)
        if hits.any():
            raise ValueError(
                f"{path}: {name} has {int(hits.sum())} cells of {fill:g}, a fill value its "
                "attributes do not declare; declare it as _FillValue (and fill the gaps) or "
                "cut a box without them"
            )


def _text(attrs: dict, key: str) -> str | None:
    value = attrs.get(key)
    if value is None:
        return None
    return (value.decode(errors="replace") if isinstance(value, bytes) else str(value)).strip()


def _find(variables: dict, names: tuple[str, ...], units: tuple[str, ...], path: Path,
          field: str) -> str:
    by_lower = {name.lower(): name for name in variables}
    for name in names:
        if name in by_lower and len(variables[by_lower[name]].shape) == 1:
            return by_lower[name]
    # Fall back on CF units so grids with unusual axis names (e.g. Ferret's ETOPO05_Y) load too.
    for name, var in variables.items():
        if len(var.shape) == 1 and (_text(var._attributes, "units") or "").lower() in units:
            return name
    raise ValueError(
        f"{path}: no {field} coordinate variable (looked for {', '.join(names)} or units "
        f"{units[0]}); variables are {', '.join(variables) or 'none'}"
    )


def _open_netcdf3(path: Path) -> netcdf_file:
    if not path.is_file():
        raise FileNotFoundError(f"bathymetry file {path} not found")
    with path.open("rb") as handle:
        magic = handle.read(8)
    if magic == _HDF5_MAGIC or magic[:4] == b"CDF\x05":
        raise ValueError(
            f"{path} is NetCDF-4/HDF5 (or CDF-5), which scipy cannot read; convert it to NetCDF-3 "
            f"classic first, e.g. `nccopy -k classic {path.name} {path.stem}_classic.nc`"
        )
    if magic[:4] not in _NETCDF3_MAGIC:
        raise ValueError(f"{path} is not a NetCDF file (starts with {magic[:4]!r})")
    try:
        return netcdf_file(path, mmap=False)
    except Exception as err:  # scipy raises assorted types on corrupt headers
        raise ValueError(f"{path}: cannot read as NetCDF-3: {err}") from err


def _unpack(var: object, path: Path, name: str) -> np.ndarray:
    """Data as float64 with fill/missing values as NaN and scale_factor/add_offset applied."""
    raw = np.asarray(var.data)
    data = raw.astype(np.float64)
    attrs = var._attributes
    _check_fills(raw, attrs, path, name)
    for key in ("_FillValue", "missing_value"):
        if key in attrs:
            for fill in np.atleast_1d(attrs[key]):
                data[raw == fill] = np.nan
    scale = float(np.ravel(attrs.get("scale_factor", 1.0))[0])
    offset = float(np.ravel(attrs.get("add_offset", 0.0))[0])
    data = data * scale + offset
    n_bad = np.count_nonzero(~np.isfinite(data))
    if n_bad:
        first = tuple(int(k) for k in np.argwhere(~np.isfinite(data))[0])
        raise ValueError(
            f"{path}: {name} has {n_bad} missing or non-finite values (first at index {first}); "
            "fill the gaps or cut a box without them"
        )
    return data


def _axis(var: object, path: Path, name: str) -> np.ndarray:
    axis = np.asarray(var.data, dtype=np.float64)
    if not np.all(np.isfinite(axis)):
        raise ValueError(f"{path}: coordinate {name} has non-finite values")
    step = np.diff(axis)
    if axis.size < 2 or not (np.all(step > 0) or np.all(step < 0)):
        raise ValueError(f"{path}: coordinate {name} is not strictly monotonic")
    return axis


def _positive_down(var: object, name: str, positive: str, path: Path) -> bool:
    if positive == "auto":
        positive = (_text(var._attributes, "positive") or
                    ("down" if name.lower() == "depth" else "up")).lower()
    if positive not in ("up", "down"):
        raise ValueError(f"{path}: positive must be 'up', 'down' or 'auto', got {positive!r}")
    return positive == "down"


def load_bathymetry(path: str | Path, *, variable: str | None = None,
                    positive: str = "auto") -> Bathymetry:
    """Read a NetCDF-3 lat/lon grid of elevation or depth (metres) into a Bathymetry.

    ``positive`` says which way the values point: "up" (elevation, sea floor negative), "down"
    (depth) or "auto" (the variable's ``positive`` attribute, else "down" for a variable named
    depth and "up" otherwise). Descending latitude and 0..360 longitude are reordered.
    """
    path = Path(path)
    with _open_netcdf3(path) as nc:
        variables = nc.variables
        lat_name = _find(variables, LAT_NAMES, ("degrees_north", "degree_north", "degrees_n"),
                         path, "latitude")
        lon_name = _find(variables, LON_NAMES, ("degrees_east", "degree_east", "degrees_e"),
                         path, "longitude")
        if variable is None:
            by_lower = {name.lower(): name for name in variables}
            found = [by_lower[name] for name in DATA_NAMES if name in by_lower]
            if not found:
                raise ValueError(
                    f"{path}: no bathymetry variable (looked for {', '.join(DATA_NAMES)}); "
                    f"variables are {', '.join(variables)}; pass variable=..."
                )
            variable = found[0]
        elif variable not in variables:
            raise ValueError(
                f"{path}: no variable {variable!r}; variables are {', '.join(variables)}"
            )
        var = variables[variable]
        lat = _axis(variables[lat_name], path, lat_name)
        lon = _axis(variables[lon_name], path, lon_name)
        lat_dim, lon_dim = variables[lat_name].dimensions[0], variables[lon_name].dimensions[0]
        if var.dimensions == (lat_dim, lon_dim):
            transpose = False
        elif var.dimensions == (lon_dim, lat_dim):
            transpose = True
        else:
            raise ValueError(
                f"{path}: {variable} has dimensions {var.dimensions}, expected "
                f"({lat_dim}, {lon_dim})"
            )
        down = _positive_down(var, variable, positive, path)
        values = _unpack(var, path, variable)
    if transpose:
        values = values.T
    depth = values if down else -values
    check_depth_range(depth, str(path), variable)

    if lat[0] > lat[-1]:
        lat, depth = lat[::-1], depth[::-1]
    if lon[0] > lon[-1]:
        lon, depth = lon[::-1], depth[:, ::-1]
    # A global grid repeats its seam column 360 degrees on; wrapping would duplicate it.
    if np.isclose(lon[-1] - lon[0], 360.0):
        lon, depth = lon[:-1], depth[:, :-1]
    if lon[0] < -180 or lon[-1] >= 180:
        step = np.diff(lon).max()
        wrapped = wrap_lon(lon)
        order = np.argsort(wrapped, kind="stable")
        lon, depth = wrapped[order], depth[:, order]
        if np.diff(lon).max() > 1.5 * step:
            raise ValueError(
                f"{path}: the grid crosses the 180th meridian, which Bathymetry cannot hold "
                "(its longitudes are in [-180, 180)); cut it at 180E"
            )
    return Bathymetry(lat_deg=lat, lon_deg=lon, depth_m=depth, source=str(path))


@functools.cache
def shipped_bathymetry(region: str) -> Bathymetry:
    """ETOPO5 (5 arc-minute) depth for a shipped region: "ionian" or "caribbean"."""
    return load_bathymetry(shipped_file("etopo5", region))
