"""The device catalogue: loading, specs, derived quantities, bad input and ``subsearch devices``."""

import argparse
import copy
import json
import math
import re
from importlib import resources

import pytest
import yaml

from subsearch_env.config import ConfigError, from_mapping
from subsearch_env.search import devices_cli
from subsearch_env.search.devices import CRITERIA, DeviceCatalogue, get_device, load_devices

SHIPPED = resources.files("subsearch_env") / "configs" / "devices.yaml"


@pytest.fixture(scope="module")
def raw() -> dict:
    return yaml.safe_load(SHIPPED.read_text())


def test_the_shipped_catalogue_has_the_papers_eight_devices_with_search_specs():
    catalogue = load_devices()
    assert len(catalogue.devices) == 8
    for device in catalogue.devices:
        assert device.cruise_speed_mps > 0 and device.endurance_h > 0
        assert device.sensor.swath_width_m > 0 and device.hourly_cost_usd > 0
    # the env searches a seafloor target with these three; the rest only see a surfaced one
    assert {d.name for d in catalogue.devices if d.seafloor_capable} == {"rov", "sonar", "auv"}


def test_realistic_speeds_of_the_three_underwater_devices():
    assert 0.5 <= get_device("rov").cruise_speed_mps <= 1.0  # tethered work-class ROV
    assert 1.5 <= get_device("sonar").cruise_speed_mps <= 2.5  # towed side-scan
    assert 1.5 <= get_device("auv").cruise_speed_mps <= 2.0
    assert get_device("auv").endurance_h > get_device("rov").endurance_h
    assert get_device("sonar").sensor.swath_width_m > get_device("auv").sensor.swath_width_m
    assert get_device("auv").sensor.swath_width_m > get_device("rov").sensor.swath_width_m


def test_every_number_in_the_yaml_says_where_it_comes_from():
    tags = re.compile(r"#.*\b(paper|public|estimate)\b")
    numbers = [
        line.strip()
        for line in SHIPPED.read_text().splitlines()
        if re.match(r"\s*[a-z_]+: -?[0-9.]+\s*(#|$)", line)
    ]
    # 11 figures a device, its sensor's 3 and a descent speed for the 3 seafloor devices
    assert len(numbers) == 8 * (11 + 3) + 3
    assert [line for line in numbers if not tags.search(line)] == []


def test_swath_is_2h_tan_theta():
    sensor = get_device("sonar").sensor
    expected = 2 * sensor.altitude_m * math.tan(math.radians(sensor.beam_half_angle_deg))
    assert sensor.swath_width_m == pytest.approx(expected)


def test_derived_cost_turn_and_deployment():
    rov = get_device("rov")
    # purchase written off over its life plus maintenance, per operating hour
    per_year = rov.purchase_cost_usd / rov.service_life_years + rov.maintenance_cost_usd_per_year
    assert rov.hourly_cost_usd == pytest.approx(per_year / rov.operating_hours_per_year)
    assert rov.turn_radius_min_m == pytest.approx(
        rov.cruise_speed_mps / math.radians(rov.turn_rate_max_dps)
    )
    depth_m = 3000.0
    descent_s = (depth_m - rov.sensor.altitude_m) / rov.descent_speed_mps
    assert rov.deployment_time_s(depth_m) == pytest.approx(rov.launch_time_s + descent_s)
    assert get_device("uav").deployment_time_s(depth_m) == get_device("uav").launch_time_s
    with pytest.raises(ValueError, match="seafloor_depth_m = 10.0: must be > the working altitude"):
        rov.deployment_time_s(10.0)
    assert get_device("auv").endurance_s == 3600.0 * get_device("auv").endurance_h


def test_unknown_device_names_the_known_ones():
    with pytest.raises(ConfigError, match=r"device 'sub': unknown device \(allowed: sonar, uav"):
        get_device("sub")


def _with(raw: dict, device: int, path: str, value) -> dict:
    data = copy.deepcopy(raw)
    node = data["devices"][device]
    *parents, leaf = path.split(".")
    for key in parents:
        node = node[key]
    node[leaf] = value
    return data


@pytest.mark.parametrize(
    ("path", "value", "message"),
    [
        ("cruise_speed_mps", -1.0, r"devices\[0\]\.cruise_speed_mps = -1.0: must be > 0"),
        ("cruise_speed_mps", 0.0, r"cruise_speed_mps = 0.0: must be > 0"),
        ("turn_rate_max_dps", 0.0, r"turn_rate_max_dps = 0.0: must be > 0"),
        ("endurance_h", 0.0, r"endurance_h = 0.0: must be > 0"),
        ("purchase_cost_usd", 0.0, r"purchase_cost_usd = 0.0: must be > 0"),
        ("maintenance_cost_usd_per_year", -5.0, r"maintenance_cost_usd_per_year = -5.0"),
        ("availability", 1.5, r"availability = 1.5: must be <= 1"),
        ("descent_speed_mps", 0.0, r"descent_speed_mps = 0.0: must be > 0"),
        ("launch_time_s", -1.0, r"launch_time_s = -1.0: must be >= 0"),
        ("sensor.altitude_m", 0.0, r"devices\[0\]\.sensor\.altitude_m = 0.0: must be > 0"),
        ("sensor.beam_half_angle_deg", 0.0, r"beam_half_angle_deg = 0.0: must be > 0"),
        ("sensor.beam_half_angle_deg", 90.0, r"beam_half_angle_deg = 90.0: must be < 90"),
        ("sensor.detection_probability", 1.2, r"detection_probability = 1.2: must be <= 1"),
        ("sensor.model", "laser", r"sensor\.model = 'laser': must be one of"),
        ("cruise_speed_mps", "fast", r"cruise_speed_mps = 'fast': must be a number"),
        ("colour", "red", r"devices\[0\]\.colour: unknown key"),
        ("descent_speed_mps", None, r"descent_speed_mps = None: a seafloor device needs"),
    ],
)
def test_bad_device_values_name_the_field_and_range(raw, path, value, message):
    with pytest.raises(ConfigError, match=message):
        from_mapping(DeviceCatalogue, _with(raw, 0, path, value))


def test_a_surface_device_has_no_descent(raw):
    with pytest.raises(ConfigError, match=r"devices\[1\]\.descent_speed_mps = 1.0: must be null"):
        from_mapping(DeviceCatalogue, _with(raw, 1, "descent_speed_mps", 1.0))


def test_duplicate_names_are_refused(raw):
    with pytest.raises(ConfigError, match=r"devices\[1\]\.name = 'sonar': duplicate"):
        from_mapping(DeviceCatalogue, _with(raw, 1, "name", "sonar"))


def test_load_devices_from_a_file(tmp_path, raw):
    path = tmp_path / "devices.yaml"
    path.write_text(yaml.safe_dump(_with(raw, 0, "cruise_speed_mps", 2.0)))
    assert load_devices(path).get("sonar").cruise_speed_mps == 2.0
    with pytest.raises(ConfigError, match="no such config file"):
        load_devices(tmp_path / "missing.yaml")


def _cli(capsys, *argv: str) -> tuple[int, str, str]:
    parser = argparse.ArgumentParser()
    devices_cli.add_arguments(parser)
    code = devices_cli.run(parser.parse_args(list(argv)))
    out, err = capsys.readouterr()
    return code, out, err


def test_cli_prints_weights_closeness_and_rank(capsys):
    code, out, _ = _cli(capsys)
    assert code == 0
    assert "sar_efficiency" in out and "weight" in out
    ranks = re.findall(r"^\s+(\d)\s+(\w+)\s+0\.\d{4}$", out, flags=re.MULTILINE)
    assert [name for _, name in ranks[:3]] == ["rov", "sonar", "auv"]


def test_cli_json(capsys):
    code, out, _ = _cli(capsys, "--json")
    data = json.loads(out)
    assert code == 0 and data["ranking"][:3] == ["rov", "sonar", "auv"]
    assert sum(c["weight"] for c in data["criteria"]) == pytest.approx(1.0)
    assert {d["name"]: d["rank"] for d in data["devices"]}["auv"] == 3
    assert [c["kind"] for c in data["criteria"]] == ["cost"] * 2 + ["benefit"] * 3


def test_cli_scores_a_csv_matrix_in_any_column_order(tmp_path, capsys):
    path = tmp_path / "m.csv"
    path.write_text(
        "device,availability,sar_efficiency,environment_perception,purchase_cost_usd,"
        "maintenance_cost_usd_per_year\n"
        "cheap,0.9,0.5,0.5,1,1\n"
        "dear,0.9,0.6,0.5,100,100\n"
        "bad,0.5,0.1,0.1,50,50\n"
    )
    code, out, _ = _cli(capsys, "--matrix", str(path), "--json")
    assert code == 0 and json.loads(out)["ranking"] == ["cheap", "dear", "bad"]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "empty"),
        ("name,a,b\nx,1,2\n", "header must be 'device'"),
        (
            "device,purchase_cost_usd,maintenance_cost_usd_per_year,availability,sar_efficiency,"
            "environment_perception\nx,1,1,0.9,0.5,abc\n",
            "criteria must be numbers",
        ),
        (
            "device,purchase_cost_usd,maintenance_cost_usd_per_year,availability,sar_efficiency,"
            "environment_perception\nx,1,1,0.9,0.5,0.5\ny,1,1,0.9,0.5,0.5\n",
            "zero spread on every one",
        ),
        (
            "device,purchase_cost_usd,maintenance_cost_usd_per_year,availability,sar_efficiency,"
            "environment_perception\nx,1,1,0.9,0.5\n",
            "5 fields, the header has 6",
        ),
    ],
)
def test_cli_reports_a_bad_matrix(tmp_path, capsys, text, message):
    path = tmp_path / "m.csv"
    path.write_text(text)
    code, out, err = _cli(capsys, "--matrix", str(path))
    assert code == 2 and out == ""
    assert message in err


def test_cli_reports_a_missing_file(tmp_path, capsys):
    code, _, err = _cli(capsys, "--matrix", str(tmp_path / "none.csv"))
    assert code == 2 and "cannot read" in err


def test_cli_ranks_the_papers_table_2_and_warns_of_its_flat_availability(tmp_path, capsys):
    """Table 2 (sonar, ROV, AUV; availability 0.3333 each) ranks, availability weighed 0."""
    fields = [c.field for c in CRITERIA]
    table_2 = {
        "sonar": (0.0074, 0.0074, 0.3333, 0.3019, 0.34),
        "rov": (0.2481, 0.2481, 0.3333, 0.3396, 0.32),
        "auv": (0.7444, 0.7444, 0.3333, 0.3585, 0.34),
    }
    rows = [",".join(["device", *fields])]
    rows += [",".join([name, *map(str, values)]) for name, values in table_2.items()]
    path = tmp_path / "table_2.csv"
    path.write_text("\n".join(rows) + "\n")
    code, out, err = _cli(capsys, "--matrix", str(path), "--json")
    assert code == 0
    assert err.startswith("subsearch devices: warning: criterion availability: zero spread")
    assert err.count("\n") == 1
    data = json.loads(out)
    weights = {c["name"]: c["weight"] for c in data["criteria"]}
    assert weights["availability"] == 0.0 and sum(weights.values()) == pytest.approx(1.0)
    assert sorted(data["ranking"]) == sorted(table_2)
