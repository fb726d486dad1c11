"""Resource and physical bounds: in-range values that would ask for terabytes, hang or overflow
are one-line errors naming the field, its value and what it needs, raised before allocating.

Every check here comes before the allocation it guards, so no test allocates more than a few
megabytes (``_small_peak`` asserts it where a large array would be made).
"""

from __future__ import annotations

import dataclasses
import json
import re
import tracemalloc
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest
from scipy.io import netcdf_file

from agents.config import TrainConfig, load_train_config
from subsearch_env import ConfigError, Scenario, simulate_drift
from subsearch_env.config import from_mapping, to_mapping
from subsearch_env.drift import montecarlo
from subsearch_env.ocean.bathymetry import Bathymetry, load_bathymetry
from subsearch_env.resources import format_bytes
from subsearch_env.scenario import read_scenario, shipped_scenarios
from subsearch_env.search.belief import (
    MAX_GRID_CELLS,
    BeliefConfig,
    belief_prior,
    grid_covering,
    particle_belief,
)

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


def _small_peak(action: Callable[[], object], limit_bytes: int = 64 << 20) -> None:
    """Run ``action`` (which must raise ConfigError) and check it allocated little."""
    tracemalloc.start()
    try:
        with pytest.raises(ConfigError):
            action()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < limit_bytes


def _one_line(exc: pytest.ExceptionInfo) -> str:
    message = str(exc.value)
    assert "\n" not in message
    return message


def _scenario(**sections: dict) -> Scenario:
    """The Ionian scenario with some fields of its sections changed (parsing only)."""
    data = to_mapping(read_scenario("ionian"))
    for section, changes in sections.items():
        data[section].update(changes)
    return from_mapping(Scenario, data)


# --- drift steps and memory ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("changes", "pattern"),
    [
        ({"dt_s": 1e-6}, r"^integration\.dt_s = 1e-06: 4\.32e\+10 steps to max_time_s = 43200 s, "
         r"96\.6 GiB a tracked particle; at most 1e\+06 steps \(dt_s >= 0\.0432 s\)$"),
        ({"max_time_s": 1e13}, r"^integration\.max_time_s = 10000000000000\.0: 6\.67e\+11 steps "
         r"at dt_s = 15\.0, 1\.46 TiB a tracked particle; at most 2\.592e\+06 s"),
        ({"dt_s": 0.01, "first_step_s": 0.01}, r"^integration\.dt_s = 0\.01: 4\.32e\+06 steps"),
    ],
)
def test_drift_steps_are_bounded(changes: dict, pattern: str) -> None:
    with pytest.raises(ConfigError, match=pattern) as exc:
        _scenario(integration=changes)
    _one_line(exc)


def test_drift_steps_bound_names_the_yaml(tmp_path: Path) -> None:
    path = tmp_path / "fine.yaml"
    path.write_text("base: ionian\nname: fine\nintegration:\n  dt_s: 1.0e-6\n")
    with pytest.raises(ConfigError, match=r"fine\.yaml: integration\.dt_s = 1e-06: .* GiB"):
        read_scenario(path)


def test_a_fine_but_feasible_step_still_loads() -> None:
    scenario = _scenario(integration={"dt_s": 0.05, "first_step_s": 0.05})
    assert scenario.integration.max_steps == 864_000


def test_particles_memory_checked_before_allocating() -> None:
    scenario = read_scenario("ionian")
    with pytest.raises(ConfigError, match=r"^n_particles = 1000000000000: the particles' "
                       r"arrays, 466 TiB; at most .* allowed: drift fewer particles$"):
        simulate_drift(scenario, 10**12, 0)
    _small_peak(lambda: simulate_drift(scenario, 10**12, 0))


def test_trajectory_memory_checked_before_allocating() -> None:
    # 864,000 steps recorded at every one: 20 MiB a track, 4,000 tracks are 77 GiB
    scenario = _scenario(integration={"dt_s": 0.05, "first_step_s": 0.05, "trajectory_every": 1})
    with pytest.raises(ConfigError, match=r"^n_trajectories = 4000: tracks of 864020 samples "
                       r"each, 77\.2 GiB; at most .* allowed: keep fewer tracks"):
        simulate_drift(scenario, 4000, 0, n_trajectories=4000)
    _small_peak(lambda: simulate_drift(scenario, 4000, 0, n_trajectories=4000))


def test_format_bytes() -> None:
    assert format_bytes(193 * 2**30) == "193 GiB"
    assert format_bytes(2.9 * 2**40) == "2.9 TiB"
    assert format_bytes(512) == "512 B"


# --- belief grid ---------------------------------------------------------------------------

CLOUD = np.array([[0.0, 0.0], [10_000.0, 8_000.0], [5_000.0, 3_000.0]])


def test_belief_cells_are_bounded() -> None:
    with pytest.raises(ConfigError, match=r"^belief\.cell_m = 0\.01: a grid of 1\.1e\+06 x "
                       r"9e\+05 cells over the cloud and margin_m = 500, 7\.2 TiB a belief; at "
                       r"most 1\.68e\+07 cells \(cell_m >= 2\.43 m\)$") as exc:
        grid_covering(CLOUD, 0.01, 500.0)
    _one_line(exc)
    _small_peak(lambda: belief_prior(CLOUD, BeliefConfig(kind="grid", cell_m=0.01), 64))
    _small_peak(lambda: belief_prior(CLOUD, BeliefConfig(kind="particles", cell_m=0.01), 1))


def test_a_huge_margin_is_bounded_too() -> None:
    with pytest.raises(ConfigError, match=r"belief\.cell_m = 100\.0: .*margin_m = 1e\+09"):
        grid_covering(CLOUD, 100.0, 1e9)


def test_the_largest_allowed_grid_is_just_under_the_bound() -> None:
    grid = grid_covering(CLOUD, 2.5, 500.0)
    assert grid.n_x * grid.n_y <= MAX_GRID_CELLS


def test_belief_batch_memory_checked_before_allocating() -> None:
    config = BeliefConfig(kind="grid", cell_m=50.0)
    with pytest.raises(ConfigError, match=r"^batch_size = 1000000000: beliefs of \d+ weights "
                       r"each, .* TiB; at most"):
        belief_prior(CLOUD, config, 10**9)
    _small_peak(lambda: belief_prior(CLOUD, config, 10**9))


def test_particle_index_memory_is_checked(monkeypatch: pytest.MonkeyPatch) -> None:
    grid = grid_covering(CLOUD, 2.5, 500.0)
    monkeypatch.setattr("subsearch_env.resources.MAX_ARRAY_BYTES", 1 << 20)
    with pytest.raises(ConfigError, match=r"^belief\.index_split = 16: a particle index of "
                       r"\d+ cells, .* GiB; at most 1 MiB allowed: lower index_split"):
        particle_belief(CLOUD, grid, 16, 1)


# --- training ------------------------------------------------------------------------------


def _train_config(**sections: dict) -> TrainConfig:
    data = to_mapping(load_train_config(CONFIGS / "ppo_ionian.yaml"))
    for section, changes in sections.items():
        data[section].update(changes)
    return from_mapping(TrainConfig, data)


def test_rollout_buffer_is_bounded() -> None:
    with pytest.raises(ConfigError, match=r"^ppo\.n_steps = 1000000000: a rollout of n_envs x "
                       r"n_steps = 6\.4e\+10 decisions, 55\.9 TiB; at most .* allowed: lower "
                       r"ppo\.n_steps or ppo\.n_envs$") as exc:
        _train_config(ppo={"n_steps": 10**9})
    _one_line(exc)


def test_the_shipped_rollouts_are_small() -> None:
    for name in ("ppo_ionian", "ppo_ionian_waypoint", "ppo_multi"):
        assert load_train_config(CONFIGS / f"{name}.yaml").rollout_bytes() < 1 << 30


@pytest.mark.parametrize("field", ["torch_threads", "env_threads"])
def test_threads_are_bounded_by_the_cores(field: str) -> None:
    with pytest.raises(ConfigError, match=rf"^train\.{field} = 100000: more than this "
                       r"machine's \d+ cores$"):
        _train_config(train={field: 100_000})


def test_threads_bound_names_the_yaml(tmp_path: Path) -> None:
    path = tmp_path / "ppo.yaml"
    path.write_text("train:\n  torch_threads: 100000\n")
    with pytest.raises(ConfigError, match=r"ppo\.yaml: train\.torch_threads = 100000"):
        load_train_config(path)


# --- non-finite physics --------------------------------------------------------------------


@pytest.mark.parametrize(
    ("section", "changes", "pattern"),
    [
        ("submersible", {"mass_kg": 1e300}, r"^submersible\.mass_kg = 1e\+300: a mean density "
         r"of 6\.05e\+298 kg/m\^3 with displacement_m3 = 16\.53; must be in \[300, 8000\]"),
        ("submersible", {"mass_kg": 1.0}, r"^submersible\.mass_kg = 1\.0: a mean density"),
        ("submersible", {"displacement_m3": 1e9}, r"^submersible\.displacement_m3 = 1000000000\.0:"
         r" must be <= the hull envelope 33\.09 m\^3"),
        ("submersible", {"ingress_limit_m3": 20.0}, r"^submersible\.ingress_limit_m3 = 20\.0: "
         r"must be <= displacement_m3 = 16\.53"),
        ("submersible", {"length_m": 1e300}, r"^submersible\.length_m = 1e\+300: must be <= 200"),
        ("submersible", {"width_m": 1e6}, r"^submersible\.width_m = 1000000\.0: must be <= 50"),
        ("submersible", {"ingress_rate_m3ps": 1e300}, r"ingress_rate_m3ps = 1e\+300: must be <="),
        ("integration", {"rest_speed_mps": 1e9}, r"^integration\.rest_speed_mps = 1000000000\.0: "
         r"must be <= 0\.1$"),
    ],
)
def test_physical_bounds(section: str, changes: dict, pattern: str) -> None:
    with pytest.raises(ConfigError, match=pattern) as exc:
        _scenario(**{section: changes})
    _one_line(exc)


def test_non_finite_drift_is_an_error_not_a_result(monkeypatch: pytest.MonkeyPatch) -> None:
    def overflowing(state0, forcing, params, seed, first_index, trajectories):
        n = state0.shape[0]  # what a hull of 1e300 kg did: NaN positions, "left_grid"
        return np.full((n, 6), np.nan), np.full(n, 4, np.int8), np.zeros(n), np.ones(n, np.int64)

    monkeypatch.setattr(montecarlo, "integrate", overflowing)
    with pytest.raises(ConfigError, match=r"^scenario ionian: 50 of 50 particles reached a "
                       r"non-finite state \(first: particle 0\)"):
        simulate_drift(read_scenario("ionian"), 50, 0)


def test_summary_json_has_no_bare_nan(tmp_path: Path) -> None:
    n = 3
    result = montecarlo.DriftResult(
        scenario=read_scenario("ionian"), seed=0, release_m=np.zeros((n, 3)),
        final_m=np.array([[0.0, 0.0, 1.0], [np.nan, 1.0, 1.0], [1.0, 2.0, 3.0]]),
        status=np.ones(n, np.int8), time_to_rest_s=np.array([1.0, np.inf, 2.0]),
        steps=np.ones(n, np.int64), trajectories_m=np.zeros((0, 0, 3)), trajectory_dt_s=1.0,
        wall_s=0.1,
    )  # fmt: skip
    result.save(tmp_path)

    def refuse(constant: str) -> None:
        raise AssertionError(f"bare {constant} in summary.json")

    summary = json.loads((tmp_path / "summary.json").read_text(), parse_constant=refuse)
    assert summary["mean_position_m"][0] is None
    assert summary["n_particles"] == n


# --- bathymetry files ----------------------------------------------------------------------

LAT = np.arange(38.0, 39.01, 0.25)
LON = np.arange(17.0, 18.01, 0.25)


def _grid(path: Path, values: np.ndarray, name: str = "elevation", **attrs: object) -> Path:
    with netcdf_file(path, "w") as nc:
        nc.createDimension("lat", LAT.size)
        nc.createDimension("lon", LON.size)
        nc.createVariable("lat", "d", ("lat",))[:] = LAT
        nc.createVariable("lon", "d", ("lon",))[:] = LON
        var = nc.createVariable(name, values.dtype, ("lat", "lon"))
        var[:] = values
        for key, value in attrs.items():
            setattr(var, key, value)
    return path


def _sea(dtype: str = "f8") -> np.ndarray:
    return np.full((LAT.size, LON.size), -1500.0).astype(dtype)


def _with(values: np.ndarray, value: float) -> np.ndarray:
    values = values.copy()
    values[2, 3] = value
    return values


def test_a_plain_grid_loads(tmp_path: Path) -> None:
    bathy = load_bathymetry(_grid(tmp_path / "ok.nc", _sea()))
    assert float(bathy.depth_m.max()) == 1500.0


@pytest.mark.parametrize(
    ("value", "name", "pattern"),
    [
        (-2e8, "elevation", r"elevation has 1 cells outside Earth's relief \(9000 m high to "
         r"11500 m deep\), e\.g\. a depth of 2e\+08 m at index \(2, 3\)"),
        (-11600.0, "elevation", r"elevation has 1 cells outside Earth's relief"),
        (9100.0, "elevation", r"elevation has 1 cells .* a depth of -9100 m"),
        (12000.0, "depth", r"depth has 1 cells outside Earth's relief"),
    ],
)
def test_depths_outside_earths_relief(tmp_path: Path, value: float, name: str,
                                      pattern: str) -> None:
    path = _grid(tmp_path / "relief.nc", _with(_sea(), value), name)
    with pytest.raises(ValueError, match=rf"^{re.escape(str(path))}: {pattern}") as exc:
        load_bathymetry(path)
    _one_line(exc)


@pytest.mark.parametrize(
    ("dtype", "fill"),
    [("f4", 9.969209968386869e36), ("f8", 9.969209968386869e36), ("i2", -32768),
     ("i2", -32767), ("i4", -2147483647)],
)
def test_undeclared_fill_values(tmp_path: Path, dtype: str, fill: float) -> None:
    path = _grid(tmp_path / "fill.nc", _with(_sea(dtype), fill))
    shown = re.escape(f"{fill:g}")
    with pytest.raises(ValueError, match=rf"fill\.nc: elevation has 1 cells of {shown}, a fill "
                       r"value its attributes do not declare; declare it as _FillValue") as exc:
        load_bathymetry(path)
    _one_line(exc)


def test_a_declared_fill_is_a_gap(tmp_path: Path) -> None:
    path = _grid(tmp_path / "gap.nc", _with(_sea("i2"), -32768), _FillValue=np.int16(-32768))
    with pytest.raises(ValueError, match=r"gap\.nc: elevation has 1 missing or non-finite "
                       r"values \(first at index \(2, 3\)\)"):
        load_bathymetry(path)


def test_nan_cells_name_the_file_and_variable(tmp_path: Path) -> None:
    path = _grid(tmp_path / "nan.nc", _with(_sea(), np.nan), "z")
    with pytest.raises(ValueError, match=r"nan\.nc: z has 1 missing or non-finite values"):
        load_bathymetry(path)


def test_a_scenario_names_the_bad_grid(tmp_path: Path) -> None:
    from subsearch_env import load_scenario

    _grid(tmp_path / "deep.nc", _with(_sea(), -2e8))
    path = tmp_path / "deep.yaml"
    path.write_text("base: ionian\nname: deep\nsea:\n  bathymetry_file: deep.nc\n")
    with pytest.raises(ConfigError, match=r"^sea\.bathymetry_file: .*deep\.nc: elevation has 1 "
                       r"cells outside Earth's relief") as exc:
        load_scenario(path)
    _one_line(exc)


def test_bathymetry_in_memory_is_checked_too() -> None:
    with pytest.raises(ValueError, match=r"^made: depth_m has 1 cells outside Earth's relief"):
        Bathymetry(LAT, LON, _with(-_sea(), 2e8), "made")


# --- the built-in defaults are the Ionian scenario -----------------------------------------


def test_the_dataclass_defaults_are_ionian_yaml() -> None:
    ionian = read_scenario("ionian")
    # the description is prose about the Ionian case: a scenario that omits it has none
    assert Scenario(description=ionian.description) == ionian
    for field in dataclasses.fields(Scenario):
        if field.name != "description":
            assert getattr(Scenario(), field.name) == getattr(ionian, field.name), field.name


def test_an_omitted_field_means_the_ionian_value(tmp_path: Path) -> None:
    path = tmp_path / "sparse.yaml"
    path.write_text("name: sparse\nsea:\n  wind:\n    speed_10m_mps: 9.0\n")
    sparse = read_scenario(path)
    ionian = read_scenario("ionian")
    assert sparse.sea.current == ionian.sea.current and sparse.sea.waves == ionian.sea.waves
    assert sparse.loss == ionian.loss and sparse.integration == ionian.integration
    assert sparse.replace(name="ionian", description=ionian.description) == ionian.replace(
        sea=ionian.sea.replace(wind=ionian.sea.wind.replace(speed_10m_mps=9.0))
    )


def test_every_shipped_scenario_parses() -> None:
    for name in shipped_scenarios():
        read_scenario(name)
