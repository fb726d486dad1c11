"""GeoJSON of the search products, in WGS84 longitude/latitude (RFC 7946), for QGIS or GIS tools.

Positions are metres in the host ship's local frame everywhere else; here they become
(lon, lat) through that frame (:class:`~.ocean.frame.LocalFrame`), rounded to 1e-7 degrees
(about a centimetre). Polygons follow RFC 7946's winding (exteriors counter-clockwise, holes
clockwise) and their rings are closed. The files:

- the drift's containment regions (:func:`drift_collection`): the last known position and the
  host ship as points, and the 50, 90 and 95 % containment regions of the resting positions
  (:mod:`.drift.containment`) as (multi)polygons with their share, their area in km^2 and the
  share of the simulated particles that lie inside;
- the cloud's probability grid (:func:`grid_collection`): every cell holding particles as a
  polygon with its probability, its centre in metres and in degrees;
- flown tracks (:func:`track_feature`): a device's path through an episode as a line string.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from .atomic import write_text
from .drift.containment import CONTAINMENT_SHARES, ProbabilityGrid
from .ocean.frame import LocalFrame
from .scenario import Scenario

__all__ = [
    "drift_collection",
    "feature_collection",
    "grid_collection",
    "point_feature",
    "scenario_frame",
    "track_feature",
    "write_geojson",
]

DIGITS = 7  # decimal places of a degree: about 1 cm


def scenario_frame(scenario: Scenario) -> LocalFrame:
    """The local frame of ``scenario``: its host ship's position."""
    return LocalFrame(scenario.host_ship.lat_deg, scenario.host_ship.lon_deg)


def _lonlat(frame: LocalFrame, north_m: ArrayLike, east_m: ArrayLike) -> np.ndarray:
    """(n, 2) rounded (lon, lat) of points in metres."""
    lat, lon = frame.to_latlon(north_m, east_m)
    return np.round(np.column_stack([np.ravel(lon), np.ravel(lat)]), DIGITS)


def _geometry_lonlat(geometry, frame: LocalFrame) -> dict[str, Any]:  # noqa: ANN001
    """The GeoJSON geometry of a shapely geometry in metres (x east, y north)."""
    import shapely
    from shapely.geometry import mapping

    def to_lonlat(xy: np.ndarray) -> np.ndarray:
        return _lonlat(frame, xy[:, 1], xy[:, 0])

    # two contour vertices may round to one point: kept once
    return mapping(shapely.remove_repeated_points(shapely.transform(geometry, to_lonlat)))


def _feature(geometry: dict[str, Any], properties: dict[str, Any]) -> dict[str, Any]:
    return {"type": "Feature", "geometry": geometry, "properties": properties}


def point_feature(frame: LocalFrame, north_m: float, east_m: float, **properties: Any) -> dict:
    """A point in metres as a GeoJSON Feature; its metres and degrees among its properties."""
    ((lon, lat),) = _lonlat(frame, north_m, east_m).tolist()
    properties = {**properties, "north_m": round(float(north_m), 2)}
    properties.update(east_m=round(float(east_m), 2), lat_deg=lat, lon_deg=lon)
    return _feature({"type": "Point", "coordinates": [lon, lat]}, properties)


def track_feature(
    frame: LocalFrame, north_m: ArrayLike, east_m: ArrayLike, **properties: Any
) -> dict[str, Any]:
    """A path in metres (at least one point) as a GeoJSON LineString Feature."""
    coordinates = _lonlat(frame, north_m, east_m).tolist()
    if len(coordinates) == 1:
        coordinates *= 2  # a device that never moved: a line of length zero
    return _feature({"type": "LineString", "coordinates": coordinates}, properties)


def feature_collection(features: Iterable[dict[str, Any]], **members: Any) -> dict[str, Any]:
    """A FeatureCollection; ``members`` (a name, the scenario, ...) as foreign members."""
    return {"type": "FeatureCollection", **members, "features": list(features)}


def write_geojson(path: str | Path, collection: dict[str, Any]) -> Path:
    """Write ``collection`` to ``path``, whole or not at all."""
    path = Path(path)
    write_text(path, json.dumps(collection, allow_nan=False, separators=(",", ":")) + "\n")
    return path


def _about(scenario: Scenario) -> dict[str, Any]:
    loss = scenario.loss
    lat, lon = scenario.last_known_latlon_deg
    return {
        "scenario": scenario.name,
        "time_utc": loss.time_utc,
        "host_ship": {"lat_deg": scenario.host_ship.lat_deg, "lon_deg": scenario.host_ship.lon_deg},
        "last_known_position": {
            "north_m": loss.last_known_north_m,
            "east_m": loss.last_known_east_m,
            "lat_deg": lat,
            "lon_deg": lon,
        },
    }


def drift_collection(
    scenario: Scenario,
    grid: ProbabilityGrid,
    positions_m: np.ndarray,
    shares: Sequence[float] = CONTAINMENT_SHARES,
) -> dict[str, Any]:
    """The containment regions of a drift, with the last known position and the host ship."""
    frame = scenario_frame(scenario)
    loss = scenario.loss
    features = [
        point_feature(frame, 0.0, 0.0, kind="host_ship", name="host ship"),
        point_feature(
            frame,
            loss.last_known_north_m,
            loss.last_known_east_m,
            kind="last_known_position",
            name="last known position",
            time_utc=loss.time_utc,
        ),
    ]
    for share in sorted(shares, reverse=True):  # the widest first: drawn beneath
        region = grid.region(share)
        inside = grid.share_inside(region, positions_m[:, 0], positions_m[:, 1])
        properties = {
            "kind": "containment",
            "name": f"{share:.0%} containment",
            "share": share,
            "area_km2": round(region.area / 1e6, 4),
            "particles_inside": round(inside, 4),
        }
        features.append(_feature(_geometry_lonlat(region, frame), properties))
    return feature_collection(
        features, name=f"{scenario.name}: containment of the resting positions",
        n_particles=grid.n_particles, **_about(scenario),
    )  # fmt: skip


def grid_collection(scenario: Scenario, grid: ProbabilityGrid) -> dict[str, Any]:
    """The cloud's probability grid: every cell holding particles, as a polygon."""
    frame = scenario_frame(scenario)
    rows, cols = np.nonzero(grid.probability)
    n0, e0 = grid.north_edges_m[rows], grid.east_edges_m[cols]
    n1, e1 = grid.north_edges_m[rows + 1], grid.east_edges_m[cols + 1]
    # each cell counter-clockwise from its south-west corner, closed
    ring_n = np.stack([n0, n0, n1, n1, n0], axis=1)
    ring_e = np.stack([e0, e1, e1, e0, e0], axis=1)
    rings = _lonlat(frame, ring_n, ring_e).reshape(-1, 5, 2).tolist()
    centres = _lonlat(frame, 0.5 * (n0 + n1), 0.5 * (e0 + e1)).tolist()
    features = [
        _feature(
            {"type": "Polygon", "coordinates": [ring]},
            {
                "probability": float(grid.probability[r, c]),
                "north_m": float(0.5 * (n0[i] + n1[i])),
                "east_m": float(0.5 * (e0[i] + e1[i])),
                "lon_deg": centre[0],
                "lat_deg": centre[1],
            },
        )
        for i, (r, c, ring, centre) in enumerate(zip(rows, cols, rings, centres))
    ]
    return feature_collection(
        features, name=f"{scenario.name}: probability grid of the resting positions",
        cell_m=grid.cell_m, n_particles=grid.n_particles, **_about(scenario),
    )  # fmt: skip
