"""Telemetry: the mapping onto the scenario, the cloud's growth with the interval, bad values,
and the study end to end (``subsearch telemetry``)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import subsearch_env as ss
from agents.telemetry import TelemetryStudyConfig, cloud_spread
from subsearch_cli import main
from subsearch_env.config import ConfigError, from_mapping
from subsearch_env.drift.montecarlo import simulate_drift
from subsearch_env.scenario import read_scenario
from subsearch_env.telemetry import REPORTS, TelemetryConfig, apply_telemetry


def _today(scenario: ss.Scenario, reports: tuple[str, ...]) -> TelemetryConfig:
    """The telemetry that is the scenario as it stands: its window, its spreads, no fix error."""
    loss, unc = scenario.loss, scenario.uncertainty
    return TelemetryConfig(
        report_interval_s=loss.time_since_contact_s, reports=reports, position_error_m=0.0,
        depth_error_m=loss.depth_std_m, heading_error_deg=loss.heading_std_deg,
        speed_error_mps=0.0, current_speed_error_rel=unc.current_speed_rel_std,
        current_dir_error_deg=unc.current_dir_std_deg,
    )  # fmt: skip


@pytest.mark.parametrize("name", ["ionian", "caribbean"])
@pytest.mark.parametrize("reports", [("position",), REPORTS])
def test_todays_window_and_spreads_are_todays_scenario_bit_for_bit(name, reports) -> None:
    scenario = read_scenario(name)
    mapped = apply_telemetry(scenario, _today(scenario, reports))
    assert mapped == scenario
    a = simulate_drift(ss.load_scenario(name), 300, seed=5)
    b = simulate_drift(mapped, 300, seed=5)
    assert np.array_equal(a.final_m, b.final_m) and np.array_equal(a.release_m, b.release_m)


def test_the_mapping_names_each_field_it_sets() -> None:
    scenario = read_scenario("ionian")
    telemetry = TelemetryConfig(
        report_interval_s=300.0, reports=("position", "depth", "heading", "speed", "current"),
        position_error_m=12.0, depth_error_m=0.5, heading_error_deg=2.0, speed_error_mps=0.03,
        current_speed_error_rel=0.05, current_dir_error_deg=3.0,
    )  # fmt: skip
    mapped = apply_telemetry(scenario, telemetry)
    assert mapped.loss.time_since_contact_s == 300.0
    assert (mapped.loss.depth_std_m, mapped.loss.heading_std_deg) == (0.5, 2.0)
    assert mapped.uncertainty.position_std_m == 12.0
    assert mapped.uncertainty.cruise_speed_std_mps == 0.0  # the planned speed, known: kept
    assert (mapped.uncertainty.current_speed_rel_std, mapped.uncertainty.current_dir_std_deg) == (
        0.05, 3.0,
    )  # fmt: skip
    # what is not reported keeps the scenario's own spread
    plain = apply_telemetry(scenario, telemetry.replace(reports=("position",)))
    assert plain.loss.depth_std_m == scenario.loss.depth_std_m
    assert plain.loss.heading_std_deg == scenario.loss.heading_std_deg
    assert plain.uncertainty.cruise_speed_std_mps == 0.0
    assert plain.uncertainty.current_dir_std_deg == scenario.uncertainty.current_dir_std_deg
    assert plain.replace(loss=scenario.loss, uncertainty=scenario.uncertainty) == scenario


def test_a_report_narrows_a_spread_never_widens_it() -> None:
    scenario = read_scenario("ionian")
    scenario = scenario.replace(uncertainty=scenario.uncertainty.replace(cruise_speed_std_mps=0.2))
    speed = TelemetryConfig(reports=("position", "speed"), speed_error_mps=0.03)
    assert apply_telemetry(scenario, speed).uncertainty.cruise_speed_std_mps == 0.03
    coarse = TelemetryConfig(reports=("position", "depth"), depth_error_m=50.0)
    assert apply_telemetry(scenario, coarse).loss.depth_std_m == scenario.loss.depth_std_m


def test_the_fix_error_spreads_the_release_points_by_its_sigma() -> None:
    scenario = ss.load_scenario("ionian")
    telemetry = TelemetryConfig(report_interval_s=1.0, position_error_m=50.0)
    release = simulate_drift(apply_telemetry(scenario, telemetry), 2000, seed=1).release_m
    # a 1-s window: the cruise moves ~1 m, the fix's error is the spread
    assert np.std(release[:, :2], axis=0) == pytest.approx([50.0, 50.0], rel=0.1)


def test_the_resting_cloud_spreads_as_the_interval_grows() -> None:
    scenario = ss.load_scenario("ionian")
    intervals = (60.0, 900.0, 3600.0, 10800.0)
    radii = []
    for interval in intervals:
        mapped = apply_telemetry(scenario, TelemetryConfig(report_interval_s=interval))
        final = simulate_drift(mapped, 600, seed=2).final_m[:, :2]
        radii.append(np.quantile(np.hypot(*(final - final.mean(0)).T), 0.95))
    # monotone within the Monte Carlo's noise (a few per cent at 600 particles), and far wider
    assert all(b > 0.95 * a for a, b in zip(radii, radii[1:])), radii
    assert radii[-1] > 5.0 * radii[0], radii


def test_cloud_spread_of_a_known_cloud() -> None:
    rng = np.random.default_rng(0)
    ring = rng.uniform(0.0, 2.0 * np.pi, 20000)
    cloud = 1000.0 * np.sqrt(rng.uniform(0.0, 1.0, 20000))[:, None] * np.stack(
        [np.cos(ring), np.sin(ring)], 1
    )
    prior = np.zeros((10, 10))
    prior[:3, :3] = 0.1  # 90 % in 9 cells, the rest in one
    prior[9, 9] = 0.1
    radius_m, area_km2 = cloud_spread(cloud, prior, cell_area_m2=1e6)
    assert radius_m == pytest.approx(1000.0 * np.sqrt(0.95), rel=0.02)
    assert area_km2 == 9.0


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"report_interval_s": -60.0}, "report_interval_s = -60.0: must be > 0.0"),
        ({"report_interval_s": 0.0}, "report_interval_s = 0.0: must be > 0.0"),
        ({"position_error_m": -1.0}, "position_error_m = -1.0: must be >= 0.0"),
        (
            {"reports": ["position", "sped"]},
            "reports = ['position', 'sped']: unknown report 'sped' (allowed: position, depth, "
            "heading, speed, current)",
        ),
        ({"reports": ["depth"]}, "reports = ['depth']: must include position"),
    ],
)
def test_bad_telemetry_is_a_one_line_error_naming_the_field(fields, message) -> None:
    with pytest.raises(ConfigError) as info:
        from_mapping(TelemetryConfig, fields)
    assert message in str(info.value) and "\n" not in str(info.value)


def test_a_randomised_window_has_no_one_interval() -> None:
    with pytest.raises(ConfigError, match="randomisation.time_since_contact_s"):
        apply_telemetry(read_scenario("ionian_random"), TelemetryConfig())


def test_the_study_refuses_repeated_intervals_and_unknown_policies() -> None:
    with pytest.raises(ConfigError, match="intervals_s = \\[60.0, 60.0\\]: must not repeat"):
        TelemetryStudyConfig(intervals_s=(60.0, 60.0), workers=1)
    with pytest.raises(ConfigError, match="policy 'greed': unknown policy"):
        TelemetryStudyConfig(policies=("greed",), workers=1)


def _error_line(capsys: pytest.CaptureFixture[str]) -> str:
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    lines = [line for line in lines if not line.startswith((" ", "usage:"))]
    assert len(lines) == 1, lines
    return lines[0]


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--intervals", "60,-300"], "argument --intervals: -300: an interval must be a number"),
        (["--intervals", "60,x"], "argument --intervals: 'x': an interval is a number of seconds"),
        (["--reports", "position,sped"], "argument --reports: reports = ['position', 'sped']: "),
        (["--depth-error-m", "-1"], "argument --depth-error-m: -1: must be a number >= 0"),
    ],
)
def test_bad_values_on_the_command_line_are_one_line_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], message: str
) -> None:
    with pytest.raises(SystemExit) as info:
        main(["telemetry", *argv, "--out", str(tmp_path / "out")])
    assert info.value.code == 2
    line = _error_line(capsys)
    assert line.startswith("subsearch telemetry: error: ") and message in line, line
    assert not (tmp_path / "out").exists()


def test_a_tiny_study_writes_its_three_files(tmp_path: Path) -> None:
    out = tmp_path / "study"
    argv = [
        "telemetry", "--scenario", "ionian", "--intervals", "300,1800", "--reports", "position",
        "--reports", "position,depth,heading", "--policy", "greedy", "--episodes", "3",
        "--cloud-particles", "400", "--workers", "1", "--bootstrap", "100", "--no-progress",
        "--out", str(out),
    ]  # fmt: skip
    assert main(argv) == 0
    assert sorted(p.name for p in out.iterdir()) == [
        "telemetry.json", "telemetry.md", "telemetry.png",
    ]  # fmt: skip
    report = json.loads((out / "telemetry.json").read_text())
    assert [(r["interval_s"], r["label"]) for r in report["rows"]] == [
        (300.0, "position"), (1800.0, "position"),
        (300.0, "position+depth+heading"), (1800.0, "position+depth+heading"),
    ]  # fmt: skip
    for row in report["rows"]:
        assert row["radius_p95_m"] > 0 and row["containment90_km2"] > 0 and row["bound_h"] > 0
        assert set(row["restricted_mean_h"]) == {"greedy"}
    assert report["rows"][0]["vs_shortest_interval_h"]["greedy"]["value"] == 0.0
    text = (out / "telemetry.md").read_text()
    assert "instead of every 5 min" in text and "$" in text


@pytest.mark.parametrize("shape", [(11, 30), (5, 3), (40, 12)])
def test_the_planners_coarse_blocks_of_a_grid_narrower_than_the_map(shape) -> None:
    # a short interval with a heading report leaves a cloud a few cells wide
    from baselines.planner import _block_sums
    from subsearch_env.envs.scenes import coarse_blocks

    p = np.random.default_rng(0).random(shape)
    bx, by = coarse_blocks(shape[0], 12), coarse_blocks(shape[1], 12)
    expected = np.array(
        [[p[bx[i] : bx[i + 1], by[j] : by[j + 1]].sum() for j in range(12)] for i in range(12)]
    )
    assert np.allclose(_block_sums(p, bx, by), expected, rtol=1e-12, atol=0.0)
    if min(shape) >= 12:  # no empty block: reduceat's own bits, as before
        old = np.add.reduceat(np.add.reduceat(p, bx[:-1], 0), by[:-1], 1)
        assert np.array_equal(_block_sums(p, bx, by), old)
