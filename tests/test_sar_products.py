"""The analyst's products: positions in degrees, drift.png, containment regions and GeoJSON."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import shape

from subsearch_cli import main
from subsearch_env import ConfigError, load_scenario, simulate_drift
from subsearch_env.drift.containment import probability_grid
from subsearch_env.drift.plot import drift_figure
from subsearch_env.geo import drift_collection, grid_collection, scenario_frame, write_geojson
from subsearch_env.ocean import LocalFrame
from subsearch_env.scenario import LossConfig, Scenario, read_scenario


@pytest.fixture(scope="module")
def ionian() -> Scenario:
    return load_scenario("ionian")


def _yaml(tmp_path: Path, text: str, name: str = "s.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


# --- the last known position in degrees, the time of the loss ---------------------------------


def test_defaults_keep_the_position_in_metres(ionian: Scenario) -> None:
    assert (LossConfig().last_known_north_m, LossConfig().last_known_east_m) == (1500.0, 2000.0)
    assert (ionian.loss.last_known_north_m, ionian.loss.last_known_east_m) == (1500.0, 2000.0)
    assert ionian.loss.last_known_lat_deg is None and ionian.loss.time_utc is None


def test_position_in_degrees_is_the_frames_metres(tmp_path: Path, ionian: Scenario) -> None:
    ship = ionian.host_ship
    frame = LocalFrame(ship.lat_deg, ship.lon_deg)
    lat, lon = (float(v) for v in frame.to_latlon(1500.0, 2000.0))
    given = _yaml(
        tmp_path,
        f"base: ionian\nloss:\n  last_known_lat_deg: {lat!r}\n  last_known_lon_deg: {lon!r}\n"
        "  time_utc: 2023-06-18T11:45:00+02:00\n",
    )  # a base in metres, overridden in degrees; YAML reads the time as a timestamp
    scenario = read_scenario(given)
    assert scenario.loss.last_known_north_m == pytest.approx(1500.0, abs=1e-6)
    assert scenario.loss.last_known_east_m == pytest.approx(2000.0, abs=1e-6)
    assert scenario.loss.last_known_lat_deg is None  # resolved into metres
    assert scenario.last_known_latlon_deg == pytest.approx((lat, lon), abs=1e-12)
    assert scenario.loss.time_utc == "2023-06-18T09:45:00Z"
    # an independent yardstick: 1500 m north is 1500 / 111,0xx m per degree at 39 N
    assert (lat - ship.lat_deg) * 111_025.0 == pytest.approx(1500.0, rel=2e-3)
    # a base in degrees, overridden in metres
    again = _yaml(tmp_path, f"base: {given.name}\nloss:\n  last_known_north_m: 10.0\n", "t.yaml")
    assert read_scenario(again).loss.last_known_north_m == 10.0


@pytest.mark.parametrize(
    ("loss", "message"),
    [
        (
            "last_known_lat_deg: 39.01\n  last_known_lon_deg: 17.52\n  last_known_north_m: 5.0",
            "loss.last_known_lat_deg / last_known_lon_deg and last_known_north_m / "
            "last_known_east_m: give the last known position one way",
        ),
        ("last_known_lat_deg: 39.01", "loss.last_known_lat_deg / last_known_lon_deg: give both"),
        ("last_known_lat_deg: 91.0\n  last_known_lon_deg: 17.5", "last_known_lat_deg = 91.0: must"),
        ("last_known_lat_deg: 39.0\n  last_known_lon_deg: 180.0", "last_known_lon_deg = 180.0"),
        ("last_known_lat_deg: 40.5\n  last_known_lon_deg: 17.5", "km from the host ship; must be"),
        ("time_utc: yesterday", "loss.time_utc = 'yesterday': not an ISO 8601 date and time"),
        ("time_utc: 2023-06-18", "loss.time_utc = '2023-06-18': give a date and a time"),
    ],
)
def test_bad_positions_and_times_are_one_line_errors(tmp_path: Path, loss: str, message: str):
    path = _yaml(tmp_path, f"base: ionian\nloss:\n  {loss}\n")
    with pytest.raises(ConfigError) as error:
        read_scenario(path)
    assert message in str(error.value) and "\n" not in str(error.value)


# --- containment regions and the probability grid ----------------------------------------------


def test_containment_regions_follow_the_gaussian_law() -> None:
    """An isotropic Gaussian's p region is a disc of radius sigma sqrt(-2 ln(1 - p))."""
    sigma = 800.0
    xy = np.random.default_rng(3).normal([1500.0, 2000.0], sigma, size=(20_000, 2))
    grid = probability_grid(xy)
    assert grid.probability.sum() == pytest.approx(1.0) and grid.density.sum() == pytest.approx(1)
    for share in (0.5, 0.9, 0.95):
        region = grid.region(share)
        radius = sigma * math.sqrt(-2.0 * math.log(1.0 - share))
        assert region.is_valid and region.geom_type == "Polygon" and region.exterior.is_ccw
        assert region.area == pytest.approx(math.pi * radius**2, rel=0.04)
        assert grid.share_inside(region, xy[:, 0], xy[:, 1]) == pytest.approx(share, abs=0.005)
        centre = region.centroid  # x east, y north
        assert (centre.y, centre.x) == pytest.approx((1500.0, 2000.0), abs=60.0)


def _near(lon_lat: np.ndarray, lkp: tuple[float, float], km: float) -> bool:
    lat, lon = lkp
    d_north = (lon_lat[:, 1] - lat) * 111.0
    d_east = (lon_lat[:, 0] - lon) * 111.0 * math.cos(math.radians(lat))
    return bool((np.hypot(d_north, d_east) < km).all())


def test_geojson_round_trip(tmp_path: Path, ionian: Scenario) -> None:
    rng = np.random.default_rng(5)
    xy = rng.normal([1000.0, 3000.0], [500.0, 900.0], size=(5000, 2))
    grid = probability_grid(xy)
    lkp = ionian.last_known_latlon_deg
    path = write_geojson(tmp_path / "c.geojson", drift_collection(ionian, grid, xy))
    collection = json.loads(path.read_text())
    assert collection["type"] == "FeatureCollection" and "crs" not in collection  # RFC 7946
    kinds = [f["properties"]["kind"] for f in collection["features"]]
    assert kinds == ["host_ship", "last_known_position", *["containment"] * 3]
    ship, point = (shape(f["geometry"]) for f in collection["features"][:2])
    assert (ship.x, ship.y) == pytest.approx((17.5, 39.0))  # lon first
    assert (point.y, point.x) == pytest.approx(lkp, abs=1e-7)
    frame = scenario_frame(ionian)
    lat, lon = frame.to_latlon(xy[:, 0], xy[:, 1])
    areas = []
    for feature in collection["features"][2:]:
        region = shape(feature["geometry"])
        assert region.is_valid and not region.is_empty
        for polygon in getattr(region, "geoms", [region]):
            ring = np.array(polygon.exterior.coords)
            assert (ring[0] == ring[-1]).all() and polygon.exterior.is_ccw
            assert _near(ring, lkp, 10.0)
        share = feature["properties"]["share"]
        inside = np.mean([region.contains(p) for p in map(_point, lon[::10], lat[::10])])
        assert inside == pytest.approx(share, abs=0.02)  # the points, through the frame
        assert feature["properties"]["particles_inside"] == pytest.approx(share, abs=0.005)
        areas.append(feature["properties"]["area_km2"])
    assert areas == sorted(areas, reverse=True)  # 95 % first, widest

    cells = json.loads(
        write_geojson(tmp_path / "g.geojson", grid_collection(ionian, grid)).read_text()
    )
    probabilities = [f["properties"]["probability"] for f in cells["features"]]
    assert sum(probabilities) == pytest.approx(1.0) and min(probabilities) > 0.0
    assert cells["cell_m"] == grid.cell_m
    for feature in cells["features"][:50]:
        cell = shape(feature["geometry"])
        assert cell.is_valid and cell.exterior.is_ccw and len(cell.exterior.coords) == 5
        area_m2 = cell.area * frame.metres_per_deg_lat * frame.metres_per_deg_lon
        assert area_m2 == pytest.approx(grid.cell_m**2, rel=1e-3)
        assert _near(np.array(cell.exterior.coords), lkp, 10.0)


def _point(lon: float, lat: float):  # noqa: ANN202
    from shapely.geometry import Point

    return Point(lon, lat)


# --- drift.png, read by its artists ------------------------------------------------------------


def test_drift_map_artists(ionian: Scenario) -> None:
    from matplotlib.contour import ContourSet
    from mpl_toolkits.axes_grid1.anchored_artists import AnchoredSizeBar

    scenario = ionian.replace(loss=ionian.loss.replace(time_utc="2023-06-18T09:45:00Z"))
    result = simulate_drift(scenario, 600, seed=1, n_trajectories=3)
    fig = drift_figure(result)
    try:
        (ax,) = [a for a in fig.axes if a.get_label() != "<colorbar>"]
        contours = [c for c in ax.collections if isinstance(c, ContourSet)]
        assert len(contours) == 1 and contours[0].get_gid() == "containment"
        assert len(contours[0].levels) == 3 and len(contours[0].get_paths()) == 3
        grid = probability_grid(result.final_m)
        np.testing.assert_allclose(
            sorted(contours[0].levels), sorted(grid.level(s) for s in (0.5, 0.9, 0.95))
        )
        (bar,) = [a for a in ax.artists if isinstance(a, AnchoredSizeBar)]
        assert bar.get_gid() == "scale bar" and bar.txt_label.get_text().endswith(("km", " m"))
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        wanted = ["50% containment", "90% containment", "95% containment"]
        wanted += ["drift tracks (3 particles)", "last known position", "host ship"]
        assert set(wanted) <= set(labels)
        arrows = [c.get_gid() for c in ax.texts if (c.get_gid() or "").startswith("arrow")]
        assert any("current 0.25 m/s" in a for a in arrows) and any("wind 7" in a for a in arrows)
        title = ax.get_title()
        assert title.splitlines() == [
            "ionian: where the submersible comes to rest",
            "last contact 2023-06-18 09:45 UTC",
            "600 simulated resting positions",
        ]
        lon_lo, lon_hi = ax.get_xlim()
        lat_lo, lat_hi = ax.get_ylim()
        lat, lon = scenario.last_known_latlon_deg
        assert lon_lo < lon < lon_hi and lat_lo < lat < lat_hi
        assert (lat_hi - lat_lo) < 0.2  # zoomed to the cloud, not to the bathymetry grid
    finally:
        import matplotlib.pyplot as plt

        plt.close(fig)


def test_drift_cli_writes_geojson_and_both_kinds_of_position(tmp_path: Path, capsys) -> None:
    out = tmp_path / "drift"
    argv = ["drift", "--particles", "400", "--trajectories", "2", "--geojson", "--out", str(out)]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    products = ["drift.png", "containment.geojson", "probability_grid.geojson"]
    for name in [*products, "containment.kml", "probability_grid.kml"]:
        assert (out / name).is_file() and name in printed
    summary = json.loads((out / "summary.json").read_text())
    lkp = summary["last_known_position"]
    assert (lkp["north_m"], lkp["east_m"]) == (1500.0, 2000.0)
    assert lkp["lat_deg"] == pytest.approx(39.0135, abs=1e-3)
    assert summary["mean_position_deg"]["lon"] == pytest.approx(17.52, abs=0.05)
    regions = json.loads((out / "containment.geojson").read_text())["features"][2:]
    assert all(shape(f["geometry"]).is_valid for f in regions)
    # the KML twins, read back by fastkml: the same regions, named
    from fastkml import KML

    (document,) = KML.parse(out / "containment.kml").features
    placemarks = list(document.features)
    assert [p.name for p in placemarks[2:]] == [
        "95% containment",
        "90% containment",
        "50% containment",
    ]
    for placemark, feature in zip(placemarks[2:], regions):
        assert shape(placemark.geometry).equals_exact(shape(feature["geometry"]), 1e-7)
    (cells,) = KML.parse(out / "probability_grid.kml").features
    grid = json.loads((out / "probability_grid.geojson").read_text())
    assert len(list(cells.features)) == len(grid["features"])
