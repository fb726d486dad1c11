"""The scenario generator, problem-instance files, and the frozen suites' files."""

from __future__ import annotations

import argparse
import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest
import yaml
from scipy.io import netcdf_file

from subsearch_cli import main
from subsearch_cli.evaluate import _searcher_from_instance
from subsearch_env import ConfigError, load_scenario, simulate_drift
from subsearch_env.config import to_mapping
from subsearch_env.drift import STATUS_NAMES
from subsearch_env.envs.generator import generate, shipped_generator, train_instance
from subsearch_env.envs.generator_config import load_generator
from subsearch_env.envs.instances import read_instance, write_instance
from subsearch_env.envs.suites import (
    SUITE_SEEDS,
    SUITES,
    TRAIN_SEEDS_FROM,
    load_suite,
    suite_path,
)
from subsearch_env.ocean import build_ocean, validate_scenario

GENERATOR_YAML = Path(__file__).resolve().parents[1] / "configs" / "generator.yaml"


@pytest.fixture(scope="module")
def config():
    return shipped_generator()


def test_a_thousand_seeds_draw_only_valid_scenarios(config) -> None:
    seas, modes, devices, fleets = set(), set(), set(), set()
    for seed in range(1000):
        fleet = seed % 4 == 0
        instance = generate(config, seed, fleet=fleet)
        scenario, env = instance.scenario, instance.env
        validate_scenario(scenario)  # generate validated it: its ocean is cached
        assert scenario.name == f"gen-{seed}" and f"seed {seed}" in scenario.description
        loss = scenario.loss
        assert 300.0 <= loss.time_since_contact_s <= 21600.0
        assert 50.0 <= loss.last_known_depth_m <= 1000.0
        ocean = build_ocean(scenario)
        ship_m, lkp_m = ocean.depth_at(
            [0.0, loss.last_known_north_m], [0.0, loss.last_known_east_m]
        )
        assert min(ship_m, lkp_m) >= loss.last_known_depth_m + config.seafloor_clearance_m
        assert env.fleet == fleet
        if fleet:
            assert 1 <= len(env.devices) <= 3 and len(set(env.devices)) == len(env.devices)
            fleets.add((len(env.devices), env.n_targets))
        devices.update(env.devices or (env.device,))
        seas.add(instance.sea)
        modes.add((instance.sea, scenario.sea.density.mode))
    assert seas == {"ionian", "caribbean"} and devices == {"rov", "auv", "sonar"}
    assert len(modes) == 5  # paper density in the Ionian only (eq 1 is an Ionian fit)
    assert fleets == set(itertools.product((1, 2, 3), (1, 2, 3)))


def test_the_same_seed_gives_the_same_instance(config) -> None:
    a, b = generate(config, 17), generate(load_generator(GENERATOR_YAML), 17)
    assert a == b and to_mapping(a) == to_mapping(b)
    assert generate(config, 18) != a
    fleet = generate(config, 17, fleet=True)
    assert fleet.scenario == a.scenario and fleet.env.fleet  # the env is drawn last


def test_train_val_and_test_seeds_are_disjoint(config) -> None:
    ranges = [SUITE_SEEDS[name] for name in SUITES]
    for r, s in itertools.combinations(ranges, 2):
        assert not set(range(max(r.start, s.start), min(r.stop, s.stop)))
    assert all(r.start >= 0 and r.stop <= TRAIN_SEEDS_FROM for r in ranges)
    assert train_instance(TRAIN_SEEDS_FROM) == generate(config, TRAIN_SEEDS_FROM)
    with pytest.raises(ConfigError, match="train seeds are integers >= 1,000,000"):
        train_instance(TRAIN_SEEDS_FROM - 1)
    with pytest.raises(ConfigError, match="seed = -1: must be an integer >= 0"):
        generate(config, -1)


@pytest.fixture(scope="module")
def suites():
    return {name: load_suite(name) for name in SUITES}


def test_the_shipped_suites_lie_in_their_seed_ranges_with_their_sizes(suites) -> None:
    sizes = {"val": 50, "test": 100, "test-fleet": 50, "val-fleet": 24}
    seen: set[int] = set()
    for name, suite in suites.items():
        assert suite.name == name and suite.version == 1 and len(suite) == sizes[name]
        assert suite.fleet == name.endswith("-fleet")
        seeds = [e.seed for e in suite.entries]
        assert all(s in SUITE_SEEDS[name] for s in seeds) and not seen & set(seeds)
        seen |= set(seeds)
        for entry in suite.entries:
            assert entry.instance.scenario.name == f"gen-{entry.seed}"
            assert entry.tags[0] == entry.sea
    path = suite_path("test")
    assert "never changes once published" in path.read_text()[:400]


@pytest.mark.parametrize(
    ("name", "per_sea", "quotas"),
    [
        ("test", 30, {"shallow": 8, "deep": 15, "slope": 10, "neutral": 10, "long_contact": 12}),
        ("test-fleet", 15, {"shallow": 4, "deep": 8, "slope": 5, "neutral": 5, "long_contact": 6}),
    ],
)
def test_the_test_suites_spread_over_seas_depths_slopes_and_neutral_cases(
    suites, name, per_sea, quotas
) -> None:
    suite = suites[name]
    for sea in ("ionian", "caribbean"):
        entries = [e for e in suite.entries if e.sea == sea]
        assert len(entries) >= per_sea
        for tag, least in quotas.items():
            assert sum(tag in e.tags for e in entries) >= least, (sea, tag)
    if name == "test":
        for device in ("rov", "auv", "sonar"):
            assert sum(e.instance.env.device == device for e in suite.entries) >= 24


def test_a_suite_case_tagged_neutral_comes_to_rest_above_the_seafloor(suites) -> None:
    entry = next(e for e in suites["test"].entries if "neutral" in e.tags and "deep" in e.tags)
    result = simulate_drift(entry.instance.scenario, 200, 1)
    neutral = result.status == STATUS_NAMES.index("neutral")
    assert neutral.mean() >= 0.5
    seafloor_m = build_ocean(entry.instance.scenario).depth_at(*result.final_m[neutral, :2].T)
    assert np.all(result.final_m[neutral, 2] < seafloor_m - 1.0)


def test_an_instance_file_reads_back_equal(tmp_path, config) -> None:
    for fleet in (False, True):
        instance = generate(config, 5, fleet=fleet)
        path = write_instance(instance, tmp_path / f"i{fleet:d}.yaml", "a comment\nover lines")
        assert path.read_text().startswith("# a comment\n# over lines\nscenario:")
        assert read_instance(path) == instance
        assert load_scenario(path) == instance.scenario


def test_subsearch_scenario_writes_a_file_that_evaluate_and_load_take(tmp_path, capsys, config):
    out = tmp_path / "s17.yaml"
    assert main(["scenario", "--generator", str(GENERATOR_YAML), "--seed", "17",
                 "--out", str(out)]) == 0  # fmt: skip
    printed = capsys.readouterr().out
    assert printed.count("\n") == 1 and printed.startswith(f"wrote {out}: gen-17, ")
    assert read_instance(out) == generate(config, 17)
    assert load_scenario(out) == generate(config, 17).scenario
    args = argparse.Namespace(scenario=str(out), device=None, devices=None, targets=1)
    _searcher_from_instance(args)
    assert args.device == generate(config, 17).env.device and args.devices is None
    assert main(["scenario", "--seed", "17", "--fleet", "--out", str(out)]) == 0
    env = read_instance(out).env
    args = argparse.Namespace(scenario=str(out), device=None, devices=None, targets=1)
    _searcher_from_instance(args)
    assert env.fleet and args.devices == env.devices and args.targets == env.n_targets


@pytest.mark.parametrize(
    ("dotted", "value", "message"),
    [
        ("loss.time_since_contact_s", {"low": 0.0, "high": 60.0},
         "loss.time_since_contact_s.low = 0.0: must be > 0 (a log-uniform range)"),
        ("loss.offset_m", {"low": 0.0, "high": 1.0e6},
         "loss.offset_m.high = 1000000.0: must be in [0, 50000]"),
        ("seas.0.wind.speed_10m_mps", {"low": 1.0, "high": 40.0},
         "seas[0].wind.speed_10m_mps.high = 40.0: must be in [0, 30]"),
        ("seas.1.current.toward_deg", {"low": 240.0, "high": 700.0},
         "seas[1].current.toward_deg.high = 700.0: must be in [low, low + 360] = [240, 600]"),
        ("seas.1.density_modes", ["teos10", "teos10"], "seas[1].density_modes = ['teos10', "),
        ("fleet_size", {"low": 1, "high": 4}, "fleet_size.high = 4: must be in [1, 3]"),
        ("devices", ["rov", "drone"], "devices: device 'drone': unknown device"),
        ("max_tries", 0, "max_tries = 0: must be >= 1"),
        ("colour", "red", "colour: unknown key"),
    ],
)  # fmt: skip
def test_a_bad_generator_config_is_a_one_line_error_naming_the_field(
    tmp_path, capsys, dotted, value, message
) -> None:
    data = yaml.safe_load(GENERATOR_YAML.read_text())
    *parents, last = dotted.split(".")
    node = data
    for key in parents:
        node = node[int(key)] if key.isdigit() else node[key]
    node[last] = value
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ConfigError) as info:
        load_generator(path)
    assert str(info.value).startswith(f"{path}: ") and message in str(info.value)
    assert "\n" not in str(info.value)
    assert main(["scenario", "--generator", str(path), "--seed", "1", "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("subsearch scenario: error: ") and err.count("\n") == 1


def _flat_grid(path: Path, depth_m: float, lat=(38.0, 40.0), lon=(17.0, 19.5)) -> Path:
    with netcdf_file(path, "w", version=1) as nc:
        lats, lons = (
            np.arange(lat[0], lat[1] + 1e-9, 1 / 12),
            np.arange(lon[0], lon[1] + 1e-9, 1 / 12),
        )
        nc.createDimension("lat", lats.size)
        nc.createDimension("lon", lons.size)
        nc.createVariable("lat", "f8", ("lat",))[:] = lats
        nc.createVariable("lon", "f8", ("lon",))[:] = lons
        elevation = nc.createVariable("elevation", "f4", ("lat", "lon"))
        elevation[:, :] = np.full((lats.size, lons.size), -depth_m)
    return path


def test_a_user_grid_in_the_config_is_drawn_from_and_named(tmp_path) -> None:
    _flat_grid(tmp_path / "my_basin.nc", 2500.0)
    config = load_generator(GENERATOR_YAML)
    sea = dataclasses.replace(config.seas[0], bathymetry_file=str(tmp_path / "my_basin.nc"))
    mine = dataclasses.replace(config, seas=(sea,), edge_margin_m=5000.0)
    for seed in range(20):
        instance = generate(mine, seed)
        assert instance.sea == "my_basin"
        assert 38.0 < instance.scenario.host_ship.lat_deg < 40.0
    # A grid too shallow for any dive is a clear error, not an endless loop.
    _flat_grid(tmp_path / "shoal.nc", 60.0)
    sea = dataclasses.replace(config.seas[0], bathymetry_file=str(tmp_path / "shoal.nc"))
    shallow = dataclasses.replace(config, seas=(sea,), max_tries=50)
    with pytest.raises(ConfigError, match=r"seas\[0\] \(shoal\): no admissible host-ship"):
        generate(shallow, 0)
