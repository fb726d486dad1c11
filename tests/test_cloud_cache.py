"""The clouds' disk cache, cloud.npz's provenance and ``subsearch evaluate --cloud``."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest

from agents.evaluation import evaluate, evaluate_fleet
from subsearch_cli import main
from subsearch_env import load_scenario, simulate_drift
from subsearch_env.drift import cache
from subsearch_env.drift.cache import (
    CacheWarning,
    cache_dir,
    cached_cloud,
    cloud_key,
    kernel_stamp,
    scenario_digest,
)
from subsearch_env.envs.generator import resting_cloud

PARTICLES = 300
SEED = 5
FAST = {"bootstrap_resamples": 200, "progress": False}


@pytest.fixture
def folder(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """An empty cache dir of the test's own."""
    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path / "cache"))
    return tmp_path / "cache" / "clouds"


@pytest.fixture(scope="module")
def ionian():
    return load_scenario("ionian")


@pytest.fixture(scope="module")
def fresh(ionian) -> np.ndarray:
    return simulate_drift(ionian, PARTICLES, SEED).final_m[:, :2]


def _no_drift(monkeypatch: pytest.MonkeyPatch) -> None:
    def refuse(*args: object, **kwargs: object) -> None:
        raise AssertionError("drifted although the cloud was cached")

    monkeypatch.setattr(cache, "simulate_drift", refuse)


def test_a_second_call_reads_the_disk_and_gives_a_fresh_drifts_bits(
    folder: Path, ionian, fresh: np.ndarray, monkeypatch: pytest.MonkeyPatch
) -> None:
    first = cached_cloud(ionian, PARTICLES, SEED)
    assert first.dtype == np.float64 and first.tobytes() == fresh.tobytes()
    assert [p.name for p in folder.iterdir()] == [f"{cloud_key(ionian, PARTICLES, SEED)}.npz"]
    _no_drift(monkeypatch)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        second = cached_cloud(ionian, PARTICLES, SEED)
    assert second.tobytes() == fresh.tobytes() and not second.flags.writeable


def test_the_key_follows_the_scenario_the_run_and_the_code(
    ionian, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    key = cloud_key(ionian, PARTICLES, SEED)
    windier = ionian.replace(sea=ionian.sea.replace(wind=ionian.sea.wind.replace(from_deg=300.0)))
    assert cloud_key(windier, PARTICLES, SEED) != key
    assert cloud_key(ionian, PARTICLES + 1, SEED) != key
    assert cloud_key(ionian, PARTICLES, SEED + 1) != key
    # what the drift never reads names the same cloud
    assert cloud_key(ionian.replace(name="other", description="x"), PARTICLES, SEED) == key
    # a user grid is its bytes, wherever it lies
    grid = Path(__file__).resolve().parents[1] / "subsearch_env" / "data" / "etopo5_ionian.nc"
    copy = tmp_path / "copy.nc"
    copy.write_bytes(grid.read_bytes())

    def on(path: Path):
        return ionian.replace(sea=ionian.sea.replace(bathymetry_file=str(path)))

    assert scenario_digest(on(grid)) == scenario_digest(on(copy)) != scenario_digest(ionian)
    copy.write_bytes(grid.read_bytes()[:-1] + b"\1")
    assert scenario_digest(on(copy)) != scenario_digest(on(grid))
    monkeypatch.setattr(cache, "kernel_stamp", lambda: "edited kernels")
    assert cloud_key(ionian, PARTICLES, SEED) != key


def _corrupt(path: Path, how: str, key: str, good: np.ndarray) -> None:
    if how == "truncated":
        path.write_bytes(path.read_bytes()[:200])
    elif how == "garbage":
        path.write_bytes(b"not a zip file at all")
    elif how == "npy":
        np.save(path.with_suffix(".tmp.npy"), good)
        path.with_suffix(".tmp.npy").replace(path)
    else:
        arrays = {
            "shape": {"key": key, "resting_m": good[:-1]},
            "non-finite": {"key": key, "resting_m": np.where(good > 0, np.nan, good)},
            "dtype": {"key": key, "resting_m": good.astype(np.float32)},
            "key": {"key": "0" * 64, "resting_m": good},
            "no key": {"resting_m": good},
        }[how]
        with open(path, "wb") as f:
            np.savez(f, **arrays)


@pytest.mark.parametrize(
    "how", ["truncated", "garbage", "npy", "shape", "non-finite", "dtype", "key", "no key"]
)
def test_an_unusable_cache_file_is_drifted_anew(
    folder: Path, ionian, fresh: np.ndarray, how: str
) -> None:
    cached_cloud(ionian, PARTICLES, SEED)
    key = cloud_key(ionian, PARTICLES, SEED)
    path = folder / f"{key}.npz"
    _corrupt(path, how, key, fresh)
    with pytest.warns(CacheWarning, match="unusable"):
        again = cached_cloud(ionian, PARTICLES, SEED)
    assert again.tobytes() == fresh.tobytes()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # rewritten whole
        assert cached_cloud(ionian, PARTICLES, SEED).tobytes() == fresh.tobytes()


def test_the_cache_dir_is_the_environments(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, ionian, fresh: np.ndarray
) -> None:
    monkeypatch.setenv(cache.CACHE_ENV, "off")
    assert cache_dir() is None
    assert cached_cloud(ionian, PARTICLES, SEED).tobytes() == fresh.tobytes()
    monkeypatch.delenv(cache.CACHE_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_dir() == tmp_path / "xdg" / "subsearch"
    monkeypatch.delenv("XDG_CACHE_HOME")
    assert cache_dir() == Path.home() / ".cache" / "subsearch"
    monkeypatch.setenv(cache.CACHE_ENV, str(tmp_path / "mine"))
    cached_cloud(ionian, PARTICLES, SEED)
    assert len(list((tmp_path / "mine" / "clouds").glob("*.npz"))) == 1
    assert not (tmp_path / "xdg").exists()
    # an unwritable cache dir costs a warning, not the cloud
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv(cache.CACHE_ENV, str(blocker))
    with pytest.warns(CacheWarning, match="not written"):
        assert cached_cloud(ionian, PARTICLES, SEED).tobytes() == fresh.tobytes()


def test_a_write_cut_short_leaves_no_file(
    folder: Path, ionian, fresh: np.ndarray, monkeypatch: pytest.MonkeyPatch
) -> None:
    def cut(file: Path, **arrays: np.ndarray) -> None:
        Path(file).write_bytes(b"PK\3\4 half an archive")
        raise OSError("disk full")

    monkeypatch.setattr(cache.np, "savez", cut)
    with pytest.warns(CacheWarning, match="not written"):
        assert cached_cloud(ionian, PARTICLES, SEED).tobytes() == fresh.tobytes()
    assert list(folder.iterdir()) == []  # neither a torn cloud nor its temporary


@pytest.fixture(scope="module")
def drifted(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``subsearch drift``'s cloud.npz of the Ionian default, 500 particles, seed 3."""
    out = tmp_path_factory.mktemp("drift")
    argv = ["drift", "--particles", "500", "--seed", "3", "--trajectories", "1"]
    assert main([*argv, "--out", str(out)]) == 0
    return out / "cloud.npz"


def test_the_drift_commands_cloud_records_where_it_came_from(drifted: Path, ionian) -> None:
    with np.load(drifted) as data:
        assert str(data["scenario_sha256"]) == scenario_digest(ionian)
        assert int(data["seed"]) == 3 and int(data["n_particles"]) == 500
        assert str(data["kernel_stamp"]) == kernel_stamp()
        assert data["final_m"].shape == (500, 3)


def _policies(out: Path) -> dict:
    report = json.loads((out / "results.json").read_text())
    for policy in report["policies"].values():
        policy.pop("wall_s")
    return {"policies": report["policies"], "stone_bound": report["stone_bound"]}


def test_evaluate_with_the_cloud_gives_the_results_of_its_drift(
    drifted: Path, tmp_path: Path, folder: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    argv = ["evaluate", "--policy", "greedy", "--episodes", "3", "--num-envs", "3"]
    argv += ["--bootstrap", "200", "--no-progress"]
    resting_cloud.cache_clear()
    with monkeypatch.context() as patch:
        _no_drift(patch)
        assert main([*argv, "--cloud", str(drifted), "--out", str(tmp_path / "given")]) == 0
    assert not cache._supplied and not folder.exists()  # lent for the run, never stored
    report = json.loads((tmp_path / "given" / "results.json").read_text())
    assert f"--cloud {drifted}" in report["command"] and report["config"]["cloud"] == str(drifted)
    assert report["config"]["env"]["cloud_particles"] == 500
    result = evaluate("greedy", episodes=3, num_envs=3, cloud_particles=500, cloud_seed=3, **FAST)
    result.write(tmp_path / "drifted")
    assert _policies(tmp_path / "given") == _policies(tmp_path / "drifted")
    capsys.readouterr()


def test_fleet_evaluate_with_the_cloud_gives_the_results_of_its_drift(
    drifted: Path, tmp_path: Path, folder: Path, monkeypatch: pytest.MonkeyPatch, capsys
) -> None:
    argv = ["evaluate", "--policy", "parallel_sweep_strips", "--devices", "rov,auv"]
    argv += ["--episodes", "2", "--bootstrap", "200", "--no-progress"]
    resting_cloud.cache_clear()
    with monkeypatch.context() as patch:
        _no_drift(patch)
        assert main([*argv, "--cloud", str(drifted), "--out", str(tmp_path / "given")]) == 0
    assert not cache._supplied and not folder.exists()
    given = json.loads((tmp_path / "given" / "team_results.json").read_text())
    assert f"--cloud {drifted}" in given["command"] and given["config"]["cloud"] == str(drifted)
    result = evaluate_fleet(
        "parallel_sweep_strips", devices="rov,auv", episodes=2, cloud_particles=500,
        cloud_seed=3, **FAST,
    )  # fmt: skip
    for report in (given, result.report):
        for policy in report["policies"].values():
            policy.pop("wall_s")
    assert given["policies"] == result.report["policies"]
    capsys.readouterr()


def _one_line_error(argv: list[str], capsys) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith("subsearch evaluate: error: ") and err.count("\n") == 1
    return err


def test_evaluate_refuses_a_cloud_of_another_scenario_or_no_cloud(
    drifted: Path, tmp_path: Path, capsys, ionian
) -> None:
    argv = ["evaluate", "--policy", "greedy", "--episodes", "2", "--out", str(tmp_path / "o")]
    err = _one_line_error([*argv, "--scenario", "caribbean", "--cloud", str(drifted)], capsys)
    caribbean = scenario_digest(load_scenario("caribbean"))
    assert str(drifted) in err and scenario_digest(ionian) in err and caribbean in err
    err = _one_line_error([*argv, "--scenario", "ionian_random", "--cloud", str(drifted)], capsys)
    assert "randomised" in err
    err = _one_line_error([*argv, "--cloud", str(drifted), "--cloud-particles", "400"], capsys)
    assert "cloud_particles = 400" in err and "500" in err
    fleet = ["--devices", "rov,auv", "--targets", "2"]
    err = _one_line_error([*argv, "--cloud", str(drifted), *fleet], capsys)
    assert "--cloud: not with --targets 2" in err
    with np.load(drifted) as data:
        arrays = dict(data)
    bad = {
        "missing.npz": None,
        "torn.npz": drifted.read_bytes()[: drifted.stat().st_size // 2],
        "old.npz": {k: v for k, v in arrays.items() if k != "scenario_sha256"},
        "nan.npz": {**arrays, "final_m": np.full_like(arrays["final_m"], np.nan)},
        "flat.npz": {**arrays, "final_m": arrays["final_m"][:, :2]},
        "short.npz": {**arrays, "final_m": arrays["final_m"][:-1]},
    }
    for name, content in bad.items():
        path = tmp_path / name
        if isinstance(content, bytes):
            path.write_bytes(content)
        elif content is not None:
            np.savez(path, **content)
        err = _one_line_error([*argv, "--cloud", str(path)], capsys)
        assert f"cloud = '{path}'" in err, err


def test_a_cloud_drifted_by_other_code_is_used_with_a_warning(
    drifted: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    with np.load(drifted) as data:
        arrays = {**data, "kernel_stamp": np.array("f" * 64)}
    other = tmp_path / "cloud.npz"
    np.savez(other, **arrays)
    _no_drift(monkeypatch)
    resting_cloud.cache_clear()
    with pytest.warns(CacheWarning, match="drifted by other code"):
        result = evaluate("greedy", episodes=1, num_envs=1, cloud=other, **FAST)
    assert result.config.env.cloud_seed == 3


def test_a_convoy_cloud_is_cached_on_disk_too(monkeypatch):
    """The fleet's joint clouds (k vehicles a sample) take the same disk cache."""
    from subsearch_env.drift import interaction

    convoy = interaction.ConvoyConfig()
    scenario = load_scenario("ionian")
    first = interaction.joint_resting_cloud.__wrapped__(scenario, 64, 2, 5, convoy)

    def no_drift(*args, **kwargs):
        raise AssertionError("drifted again: the cache missed")

    monkeypatch.setattr(interaction, "simulate_convoy", no_drift)
    again = interaction.joint_resting_cloud.__wrapped__(scenario, 64, 2, 5, convoy)
    assert again.shape == (64, 2, 2) and np.array_equal(first, again)
    other = interaction.ConvoyConfig(spacing_m=30.0)
    with pytest.raises(AssertionError, match="drifted again"):
        interaction.joint_resting_cloud.__wrapped__(scenario, 64, 2, 5, other)
