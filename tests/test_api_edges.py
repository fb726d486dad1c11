"""The envs' API at its edges (odd actions, seeds, order of calls, headless rendering) and output
files that are written whole or not at all."""

from __future__ import annotations

import errno
import json
import os
import pathlib
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

import subsearch_env  # noqa: F401 - registers the envs
from subsearch_env import atomic
from subsearch_env.envs import SubSearchEnv, SubSearchVecEnvSB3, SubSearchVectorEnv, viewer
from subsearch_env.envs.multi_env import MultiSearchEnv
from subsearch_env.envs.viewer import NoDisplayError, Viewer

FAST = {"cloud_particles": 2000}
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def env() -> SubSearchEnv:
    return SubSearchEnv(**FAST)


@pytest.fixture(scope="module")
def discrete() -> SubSearchEnv:
    return SubSearchEnv(action_type="discrete", **FAST)


@pytest.mark.parametrize(
    ("action", "shown"),
    [
        ("ab", "'ab'"),
        (True, "True"),
        (np.array([True, False]), r"\[ True, False\]"),
        (1 + 2j, r"\(1\+2j\)"),
        (np.array([1 + 0j, 0j]), r"\[1\.\+0\.j, 0\.\+0\.j\]"),
        (np.datetime64("2020-01-01"), r"np\.datetime64\('2020-01-01'\)"),
        (np.array(["0.5", "0.1"]), r"\['0\.5', '0\.1'\]"),
        ([None, 0.5], r"\[None, 0\.5\]"),
    ],
)
def test_continuous_env_refuses_actions_that_are_not_real_numbers(
    env: SubSearchEnv, action: object, shown: str
) -> None:
    env.reset(seed=0)
    with pytest.raises(ValueError, match=rf"^action = {shown}.*: must be finite real numbers") as e:
        env.step(action)
    assert "\n" not in str(e.value) and "of shape (2,)" in str(e.value)


def test_continuous_env_takes_ints_and_floats_as_before(env: SubSearchEnv) -> None:
    env.reset(seed=0)
    for action in (
        [1, 0],
        np.array([0.2, -0.4], np.float32),
        (0.5, 3.0),
        np.array([1, 1], np.uint8),
    ):
        env.step(action)
    with pytest.raises(
        ValueError, match=r"^action = \[0\.1, 0\.2, 0\.3\]: .* of shape \(2,\), got"
    ):
        env.step([0.1, 0.2, 0.3])


@pytest.mark.parametrize("action", [True, np.bool_(False), 3.0, np.float64(2.0), "3", 1j])
def test_discrete_env_takes_only_integers(discrete: SubSearchEnv, action: object) -> None:
    discrete.reset(seed=0)
    with pytest.raises(ValueError, match=r"^action = .*: must be integers in \[0, 8\]"):
        discrete.step(action)


def test_discrete_env_takes_integers_in_range(discrete: SubSearchEnv) -> None:
    discrete.reset(seed=0)
    for action in (3, np.int64(4), np.array(8), np.uint8(0)):
        discrete.step(action)
    with pytest.raises(ValueError, match=r"\[0, 8\]"):
        discrete.step(9)


def test_numpy_integer_seeds_are_taken_everywhere(env: SubSearchEnv) -> None:
    a, _ = env.reset(seed=np.int64(5))
    b, _ = env.reset(seed=5)
    np.testing.assert_array_equal(a, b)
    vec = SubSearchVectorEnv(num_envs=2, **FAST)
    np.testing.assert_array_equal(vec.reset(seed=np.int32(5))[0], vec.reset(seed=5)[0])
    np.testing.assert_array_equal(
        vec.reset(seed=np.array([5, 6]))[0], vec.reset(seed=[np.uint16(5), 6])[0]
    )
    sb3 = SubSearchVecEnvSB3(num_envs=2, seed=np.int64(3), **FAST)
    assert sb3.seed(np.int64(7)) == [7, 8] and all(type(s) is int for s in sb3.seed(np.int64(7)))
    fleet = MultiSearchEnv(devices=["rov", "auv"], **FAST)
    first = fleet.reset(seed=np.int64(2))[0]
    again = fleet.reset(seed=2)[0]
    for agent in first:
        np.testing.assert_array_equal(first[agent], again[agent])


@pytest.mark.parametrize("seed", [-1, 1.5, True, "3", np.float64(2.0)])
def test_bad_seeds_are_one_line_errors(env: SubSearchEnv, seed: object) -> None:
    with pytest.raises(ValueError, match=r"^seed = .*: must be an integer >= 0, or None$"):
        env.reset(seed=seed)
    with pytest.raises(ValueError, match=r"^seed = .*: must be an integer >= 0"):
        SubSearchVecEnvSB3(num_envs=1, **FAST).seed(seed)
    with pytest.raises(ValueError, match=r"^seed\[1\] = .*: must be an integer >= 0"):
        SubSearchVectorEnv(num_envs=2, **FAST).reset(seed=[0, seed])


def test_sb3_step_before_reset_raises() -> None:
    vec = SubSearchVecEnvSB3(num_envs=2, **FAST)
    with pytest.raises(RuntimeError, match=r"before reset\(\)"):
        vec.step(np.zeros((2, 2), np.float32))
    vec.reset()
    vec.step(np.zeros((2, 2), np.float32))


def test_sb3_shape_errors_name_the_expected_shape() -> None:
    vec = SubSearchVecEnvSB3(num_envs=2, **FAST)
    vec.reset()
    with pytest.raises(
        ValueError, match=r"^action = .* of shape \(2, 2\), got float64 of shape \(3, 2\)$"
    ):
        vec.step(np.zeros((3, 2)))
    with pytest.raises(
        ValueError, match=r"must be finite real numbers, .* of shape \(2, 2\), got bool"
    ):
        vec.step(np.zeros((2, 2), bool))


def test_sb3_seed_none_draws_a_fresh_seed_as_sb3_does() -> None:
    vec = SubSearchVecEnvSB3(num_envs=2, **FAST)
    drawn = [vec.seed(None)[0] for _ in range(4)]
    assert len(set(drawn)) == 4  # not seed 0 every time
    # SB3's set_random_seed seeds numpy's global generator, which seed(None) draws from
    np.random.seed(11)  # noqa: NPY002
    first = vec.seed(None)
    obs = vec.reset()
    np.random.seed(11)  # noqa: NPY002
    assert vec.seed(None) == first
    np.testing.assert_array_equal(vec.reset(), obs)


def test_reset_info_has_zero_reward_parts(env: SubSearchEnv) -> None:
    env.reset(seed=1)
    for _ in range(3):
        _, _, _, _, info = env.step(np.array([1.0, 0.0]))
    assert info["reward_time"] != 0.0 and info["reward_cost"] != 0.0
    _, info = env.reset()
    assert (info["reward_time"], info["reward_cost"], info["reward_shaping"]) == (0.0, 0.0, 0.0)


def test_standard_checker_passes_headless_in_human_mode(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_display(self: Viewer) -> None:
        raise NoDisplayError(viewer._NO_DISPLAY)

    monkeypatch.setattr(Viewer, "_open_window", no_display)
    env = gym.make("SubSearch-v0", **FAST).unwrapped
    with pytest.warns(UserWarning, match="shows nothing"):
        check_env(env)  # its defaults: every render mode of the metadata, human included
    human = SubSearchEnv(render_mode="human", **FAST)
    human.reset(seed=0)
    with pytest.warns(UserWarning, match="render_mode='rgb_array'"):
        assert human.render() is None
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # warned once: later frames are quiet no-ops
        assert human.render() is None
    human.close()


def test_standard_checker_passes_on_a_headless_backend() -> None:
    script = """
import warnings
import gymnasium as gym
from gymnasium.utils.env_checker import check_env
import subsearch_env
env = gym.make("SubSearch-v0", cloud_particles=2000).unwrapped
with warnings.catch_warnings(record=True) as caught:
    warnings.simplefilter("always")
    check_env(env)
assert any("shows nothing" in str(w.message) for w in caught), [str(w.message) for w in caught]
"""
    environ = {**os.environ, "MPLBACKEND": "Agg"}
    environ.pop("DISPLAY", None)
    done = subprocess.run(
        [sys.executable, "-c", script], cwd=REPO, env=environ, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr


# -- outputs written whole or not at all ------------------------------------------------------


def _full_disk(monkeypatch: pytest.MonkeyPatch) -> None:
    """Every ``Path.write_bytes`` writes half its data, then fails as on a full disk."""

    def half_then_enospc(self: pathlib.Path, data: bytes) -> int:
        with open(self, "wb") as out:
            out.write(data[: len(data) // 2])
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(pathlib.Path, "write_bytes", half_then_enospc)


def test_a_failed_write_leaves_the_old_file_and_no_temporary(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    target = tmp_path / "summary.json"
    atomic.write_text(target, '{"old": 1}\n')
    _full_disk(monkeypatch)
    with pytest.raises(OSError, match="No space left"):
        atomic.write_text(target, '{"new": 2}\n')
    assert target.read_text() == '{"old": 1}\n'
    assert [p.name for p in tmp_path.iterdir()] == ["summary.json"]


def test_writers_taking_a_file_name_keep_the_suffix(tmp_path: Path) -> None:
    with atomic.atomic_path(tmp_path / "cloud.npz") as tmp:
        assert tmp.suffix == ".npz" and tmp.parent == tmp_path
        np.savez_compressed(tmp, x=np.arange(3))  # numpy would add .npz to another suffix
    with np.load(tmp_path / "cloud.npz") as data:
        np.testing.assert_array_equal(data["x"], np.arange(3))
    assert [p.name for p in tmp_path.iterdir()] == ["cloud.npz"]


def test_drift_outputs_are_not_torn_by_a_full_disk(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from subsearch_env import load_scenario, simulate_drift
    from subsearch_env.drift import montecarlo

    result = simulate_drift(load_scenario("ionian"), 200, seed=0)
    result.save(tmp_path)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    real_savez = np.savez_compressed

    def torn_savez(path: Path, **arrays: np.ndarray) -> None:
        real_savez(path, **arrays)
        with open(path, "r+b") as out:  # the archive cut short, as ENOSPC leaves it
            out.truncate(100)
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(montecarlo.np, "savez_compressed", torn_savez)
    with pytest.raises(OSError, match="No space left"):
        result.save(tmp_path)
    monkeypatch.undo()
    _full_disk(monkeypatch)
    with pytest.raises(OSError, match="No space left"):
        montecarlo.write_text(tmp_path / "summary.json", "{}")
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before
    with np.load(tmp_path / "cloud.npz") as cloud:
        assert cloud["final_m"].shape == (200, 3)


def test_train_config_is_not_left_empty_by_a_full_disk(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from agents.config import TrainConfig
    from agents.train import _open_run

    _full_disk(monkeypatch)
    with pytest.raises(OSError, match="No space left"):
        _open_run(TrainConfig(), tmp_path / "run", resume=False)
    assert list((tmp_path / "run").iterdir()) == []  # no 0-byte config.yaml, no temporary
    monkeypatch.undo()
    _open_run(TrainConfig(), tmp_path / "run", resume=False)
    assert yaml.safe_load((tmp_path / "run" / "config.yaml").read_text())["ppo"]


def test_a_segment_killed_outright_is_marked_interrupted_by_the_next(tmp_path: Path) -> None:
    from agents.train import _write_meta

    first = _write_meta(tmp_path, {"from_steps": 0, "status": "running"})
    # kill -9: the segment never wrote its end; the resume appends the next one
    second = _write_meta(tmp_path, {"from_steps": 2048, "status": "running"})
    segments = json.loads((tmp_path / "meta.json").read_text())["segments"]
    assert (first, second) == (0, 1)
    assert segments[0] == {"from_steps": 0, "status": "interrupted", "to_steps": 2048}
    assert segments[1]["status"] == "running"
    _write_meta(tmp_path, {"from_steps": 2048, "to_steps": 3072, "status": "completed"}, second)
    segments = json.loads((tmp_path / "meta.json").read_text())["segments"]
    assert [s["status"] for s in segments] == ["interrupted", "completed"]


def test_eval_results_are_written_atomically(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from agents import reports

    report = {"policies": {}, "time_grid_h": [0.0, 1.0], "horizon_h": 1.0, "n_targets": 1}
    report |= {"config": {"scenario": "ionian", "episodes": 1}, "devices": ["rov"]}  # team_pt.png
    monkeypatch.setattr(reports, "team_summary_markdown", lambda r: "# old\n")
    reports.write_fleet_evaluation(report, tmp_path)
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    monkeypatch.setattr(reports, "team_summary_markdown", lambda r: "# new\n")
    _full_disk(monkeypatch)
    with pytest.raises(OSError, match="No space left"):
        reports.write_fleet_evaluation({"policies": {"x": 1}}, tmp_path)
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before


def test_resume_after_kill_9_marks_the_killed_segment_interrupted(tmp_path: Path) -> None:
    from agents.train import train
    from tests.test_train import tiny

    train(tiny(total_timesteps=1024), tmp_path, progress=False)
    meta_path = tmp_path / "meta.json"
    meta = json.loads(meta_path.read_text())
    killed = {k: meta["segments"][0][k] for k in ("started", "from_steps")}
    meta["segments"][0] = {**killed, "status": "running"}  # what kill -9 leaves
    meta_path.write_text(json.dumps(meta))
    train(tiny(total_timesteps=1536), tmp_path, resume=True, progress=False)
    segments = json.loads(meta_path.read_text())["segments"]
    assert [(s["status"], s["from_steps"], s["to_steps"]) for s in segments] == [
        ("interrupted", 0, 1024),
        ("completed", 1024, 1536),
    ]
