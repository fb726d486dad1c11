"""The evaluation's analyst products: flown tracks as GeoJSON, the fleet's P(t) plot."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import shape

from agents.evaluation import FLEET_OUTPUT_FILES, evaluate, evaluate_fleet
from agents.team_plot import TEAM_PT_FILE, team_pt_figure
from agents.tracks import TRACKS_FILE, TRACKS_KML
from subsearch_cli import main

FAST = {"cloud_particles": 2000, "bootstrap_resamples": 200, "progress": False}
SHIP_LON_LAT = (17.5, 39.0)  # the Ionian default's host ship


def _tracks(out: Path) -> tuple[list[dict], list[dict]]:
    features = json.loads((out / TRACKS_FILE).read_text())["features"]
    tracks = [f for f in features if f["properties"]["kind"] == "track"]
    return tracks, [f for f in features if f["properties"]["kind"] == "target"]


def _check_line(feature: dict) -> np.ndarray:
    line = shape(feature["geometry"])
    assert line.geom_type == "LineString" and line.is_valid
    coords = np.array(line.coords)
    assert coords[0] == pytest.approx(SHIP_LON_LAT, abs=1e-6)  # from the host ship, lon first
    assert np.all(np.abs(coords - SHIP_LON_LAT) < 0.5)  # a search of tens of km at most
    assert len(feature["properties"]["elapsed_h"]) == len(coords)
    return coords


def test_exported_tracks_are_the_evaluated_episodes(tmp_path: Path) -> None:
    # 2 episodes on 2 envs, both exported: one replayed batch
    result = evaluate("greedy", episodes=2, num_envs=2, out=tmp_path, export_tracks=2, **FAST)
    tracks, targets = _tracks(tmp_path)
    assert [t["properties"]["seed"] for t in targets] == [0, 1]
    assert [(t["properties"]["policy"], t["properties"]["episode"]) for t in tracks] == [
        ("circular", 0), ("circular", 1), ("greedy", 0), ("greedy", 1),
    ]  # fmt: skip
    for feature in tracks:
        p = feature["properties"]
        _check_line(feature)
        outcome = result.outcomes[p["policy"]]
        assert p["found"] == bool(outcome.found[p["episode"]]) and p["device"] == "rov"
        assert p["end_h"] == pytest.approx(outcome.time_s[p["episode"]] / 3600.0, abs=1e-4)
        assert p["elapsed_h"][-1] == p["end_h"] and np.all(np.diff(p["elapsed_h"]) >= 0.0)
    for feature in targets:
        target = shape(feature["geometry"])
        assert abs(target.x - 17.52) < 0.1 and abs(target.y - 39.01) < 0.1  # near the LKP
    # the KML twin, read back by fastkml: the same lines
    placemarks = _kml_placemarks(tmp_path / TRACKS_KML)
    features = json.loads((tmp_path / TRACKS_FILE).read_text())["features"]
    assert len(placemarks) == len(features) == len(targets) + len(tracks)
    for placemark, feature in zip(placemarks, features):
        kml_coords = np.array(shape(placemark.geometry).coords)
        np.testing.assert_allclose(kml_coords, shape(feature["geometry"]).coords, atol=1e-7)


def _kml_placemarks(path: Path) -> list:
    from fastkml import KML

    (document,) = KML.parse(path).features
    return list(document.features)


def test_fleet_draws_pt_and_exports_every_devices_track(tmp_path: Path) -> None:
    result = evaluate_fleet(
        "parallel_sweep_strips,circular_rings", devices="rov,auv", n_targets=2, episodes=2,
        out=tmp_path, export_tracks=1, **FAST,
    )  # fmt: skip
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == sorted((*FLEET_OUTPUT_FILES, TRACKS_FILE, TRACKS_KML)) and TEAM_PT_FILE in names
    tracks, targets = _tracks(tmp_path)
    assert len(targets) == 2  # the episode's two targets, once
    assert [(t["properties"]["policy"], t["properties"]["device"]) for t in tracks] == [
        ("parallel_sweep_strips", "rov_0"), ("parallel_sweep_strips", "auv_1"),
        ("circular_rings", "rov_0"), ("circular_rings", "auv_1"),
    ]  # fmt: skip
    for feature in tracks:
        _check_line(feature)
        p = feature["properties"]
        outcome = result.outcomes[p["policy"]]
        assert p["found"] == bool(outcome.found[0])

    import matplotlib.pyplot as plt

    fig = team_pt_figure(result.report)
    try:
        (ax,) = fig.axes
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        for name in ("parallel_sweep_strips", "circular_rings"):
            assert f"{name}: every target found" in labels
            assert f"{name}: first target found" in labels
        assert any(label.startswith("horizon ") for label in labels)
        assert ax.get_title() == "ionian, fleet rov, auv, 2 targets: 2 episodes per policy"
        every = ax.get_lines()[0].get_ydata()
        np.testing.assert_allclose(every, result.report["policies"]["parallel_sweep_strips"][
            "all_found"]["pt"])  # fmt: skip
    finally:
        plt.close(fig)


def test_cli_export_tracks(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    argv = ["evaluate", "--policy", "random", "--episodes", "1", "--cloud-particles", "2000"]
    argv += ["--bootstrap", "200", "--no-progress", "--export-tracks", "1", "--out", str(tmp_path)]
    assert main(argv) == 0
    assert str(tmp_path / TRACKS_FILE) in capsys.readouterr().out
    tracks, _ = _tracks(tmp_path)
    assert sorted(t["properties"]["policy"] for t in tracks) == ["circular", "random"]
    with pytest.raises(SystemExit):
        main([*argv[:-4], "--export-tracks", "-1"])
    assert "argument --export-tracks: -1: must be an integer in [0" in capsys.readouterr().err
