"""The evaluation path: results.json schema, common random numbers, paired intervals, Stone's
bound, the CLI and its bad-input errors."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pytest

from agents.evaluation import (
    FLEET_OUTPUT_FILES,
    FLEET_SCHEMA,
    OUTPUT_FILES,
    SCHEMA,
    TIME_GRID_H,
    bootstrap,
    evaluate,
    evaluate_fleet,
    load_policy,
    paired_difference,
    run_episodes,
)
from baselines import make_policy
from baselines.multi import make_team
from subsearch_cli import evaluate as evaluate_cli
from subsearch_env import ConfigError, multi_search_v0
from subsearch_env.envs import MultiSearchVecEnvSB3, SubSearchVecEnvSB3, SubSearchVectorEnv

FAST = {"cloud_particles": 2000, "bootstrap_resamples": 200, "progress": False}


@pytest.fixture(scope="module")
def report(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path]:
    out = tmp_path_factory.mktemp("evaluate")
    # 6 episodes on 4 envs: two chunks, the second with spare envs
    result = evaluate("greedy,sector", episodes=6, num_envs=4, out=out, **FAST)
    return result.report, out


def test_results_json_schema(report: tuple[dict, Path]) -> None:
    data, out = report
    assert sorted(p.name for p in out.iterdir()) == sorted(OUTPUT_FILES)
    assert json.loads((out / "results.json").read_text()) == data
    assert data["schema"] == SCHEMA
    assert list(data["policies"]) == ["circular", "greedy", "sector"]  # the reference first
    assert data["time_grid_h"] == TIME_GRID_H.tolist()
    n_grid = len(TIME_GRID_H)
    stone = data["stone_bound"]
    assert len(stone["pt"]) == n_grid and np.all(np.diff(stone["pt"]) >= 0.0)
    assert 0.0 < stone["transit_h"] < stone["mean_time_h"] < data["horizon_h"]
    # P(found) at 25, 50, 75 and 100 % of the horizon, keyed by the hours
    times = data["success_times_h"]
    horizon = list(times)[-1]
    assert list(times.values()) == pytest.approx(
        [f * data["horizon_h"] for f in (0.25, 0.5, 0.75, 1)]
    )
    assert horizon == f"{round(data['horizon_h'], 2):g}h"
    assert list(stone["success_rate"]) == list(times)
    circular = data["analytic_circular"]
    assert len(circular["pt"]) == n_grid and circular["rings"] >= 1
    assert set(circular["logistic_fit"]) == {"a_per_h", "b", "rmse"}
    for name, p in data["policies"].items():
        assert p["episodes"] == 6 and 0 <= p["found"] <= 6
        assert set(p["time_to_find_h"]) == {"mean", "median", "restricted_mean"}
        assert list(p["success_rate"]) == list(times)
        for entry in (*p["time_to_find_h"].values(), *p["success_rate"].values()):
            assert set(entry) == {"value", "ci95"} and len(entry["ci95"]) == 2
        pt = np.array(p["pt"])
        low, high = np.array(p["pt_ci95"])
        assert pt.shape == (n_grid,) and np.all(np.diff(pt) >= 0.0)
        assert np.all((low <= pt) & (pt <= high))
        assert p["success_rate"][horizon]["value"] == pytest.approx(pt[-1])
        restricted = p["time_to_find_h"]["restricted_mean"]["value"]
        assert stone["mean_time_h"] <= restricted <= data["horizon_h"]
        assert 0.0 <= p["efficiency"]["value"] <= 1.0
        assert p["mean_cost_usd"]["value"] > 0.0
        paired = p["paired_vs_circular"]
        assert set(paired) == {"restricted_mean_time_h", "success_rate_horizon"}
        if name == "circular":
            assert paired["restricted_mean_time_h"] == {"value": 0.0, "ci95": [0.0, 0.0]}
    summary = (out / "summary.md").read_text()
    assert data["command"] in summary and "| greedy |" in summary and "Stone bound" in summary


def test_same_seeds_give_the_same_episodes_whatever_the_chunking() -> None:
    """Common random numbers: episode k is seed + k, in any chunk and after any autoreset."""
    seeds = list(range(5, 12))
    wide = SubSearchVectorEnv(7, cloud_particles=2000)
    narrow = SubSearchVectorEnv(3, cloud_particles=2000)
    a = run_episodes(wide, make_policy("circular", wide), seeds)
    b = run_episodes(narrow, make_policy("circular", narrow), seeds)
    np.testing.assert_array_equal(a.found, b.found)
    np.testing.assert_array_equal(a.time_s, b.time_s)
    np.testing.assert_array_equal(a.cost_usd, b.cost_usd)


def test_one_runner_drives_the_vector_env_and_its_sb3_twin_alike() -> None:
    """The same episodes through the Gymnasium vector env and the SB3 VecEnv: one table."""
    seeds = list(range(3, 8))
    vector = SubSearchVectorEnv(3, cloud_particles=2000)
    sb3 = SubSearchVecEnvSB3(5, cloud_particles=2000)
    a = run_episodes(vector, make_policy("circular", vector), seeds)
    b = run_episodes(sb3, make_policy("circular", sb3), seeds)
    assert a.episodes == b.episodes == 5 and a.found_at_s.shape == (5, 1)
    for column in ("found", "time_s", "found_at_s", "cost_usd", "pos", "unshaped_return"):
        np.testing.assert_array_equal(getattr(a, column), getattr(b, column))
    # the SB3 adapter hands its rewards on as float32
    np.testing.assert_allclose(a.episode_return, b.episode_return, rtol=1e-6)
    np.testing.assert_array_equal(a.first_find_s, np.where(a.found, a.time_s, np.inf))
    with pytest.raises(ValueError, match="must be consecutive"):
        run_episodes(sb3, make_policy("circular", sb3), [0, 2])
    with pytest.raises(TypeError, match="the runner drives"):
        run_episodes(object(), make_policy("circular", vector), seeds)


def test_paired_difference_interval() -> None:
    rng = np.random.default_rng(0)
    base = rng.exponential(5.0, 400)
    # a constant shift: every pair differs by 1, so the paired interval has no width
    shifted = paired_difference(base + 1.0, base, resamples=500)
    assert shifted["value"] == pytest.approx(1.0) and shifted["ci95"] == pytest.approx([1, 1])
    # noisy pairs: the interval covers the true mean difference and has the normal width
    other = base + rng.normal(0.5, 1.0, 400)
    noisy = paired_difference(other, base, resamples=2000, seed=1)
    low, high = noisy["ci95"]
    assert low < 0.5 < high
    assert high - low == pytest.approx(2 * 1.96 / np.sqrt(400), rel=0.2)
    # far narrower than what the two means' own intervals would suggest
    alone = bootstrap(lambda idx: base[idx].mean(axis=1), 400, 2000, 1)["ci95"]
    assert high - low < 0.5 * (alone[1] - alone[0])


def test_bootstrap_of_an_unreached_median_is_null() -> None:
    never = np.full(10, np.inf)
    entry = bootstrap(lambda idx: np.median(never[idx], axis=1), 10, 200, 0)
    assert entry == {"value": None, "ci95": [None, None]}


def test_ppo_model_runs_and_bad_models_are_refused(tmp_path: Path) -> None:
    from stable_baselines3 import PPO

    env = SubSearchVecEnvSB3(num_envs=1, cloud_particles=2000)
    model_path = tmp_path / "model.zip"
    PPO("MlpPolicy", env, n_steps=8, batch_size=8, policy_kwargs={"net_arch": [8]}).save(model_path)
    result = evaluate(f"ppo:{model_path}", episodes=2, **FAST)
    assert result.report["policies"][f"ppo:{model_path.name}"]["episodes"] == 2

    vector_env = SubSearchVectorEnv(1, cloud_particles=2000)
    with pytest.raises(FileNotFoundError, match="no such model file"):
        load_policy(f"ppo:{tmp_path / 'missing.zip'}", vector_env)
    garbage = tmp_path / "garbage.zip"
    garbage.write_text("not a model")
    with pytest.raises(ValueError, match="not a stable-baselines3 PPO model"):
        load_policy(f"ppo:{garbage}", vector_env)
    small = SubSearchVecEnvSB3(num_envs=1, cloud_particles=2000, observation={"coarse_cells": 4})
    other_path = tmp_path / "other.zip"
    PPO("MlpPolicy", small, n_steps=8, batch_size=8, policy_kwargs={"net_arch": [8]}).save(
        other_path
    )
    with pytest.raises(ValueError, match="incompatible with this env"):
        load_policy(f"ppo:{other_path}", vector_env)


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"policies": "circular,spiral"}, ConfigError, "policy 'spiral': unknown policy.*ppo:PATH"),
        ({"policies": "ppo:"}, ConfigError, "give the model's path"),
        ({"policies": "greedy,greedy"}, ConfigError, "must not repeat"),
        ({"episodes": 0}, ConfigError, "episodes = 0: must be >= 1"),
        ({"device": "uav"}, ConfigError, "sees only surfaced targets"),
    ],
)
def test_bad_input_is_refused_before_any_episode(
    kwargs: dict, error: type[Exception], message: str
) -> None:
    kwargs = {"policies": "circular", "episodes": 2, **FAST, **kwargs}
    with pytest.raises(error, match=message):
        evaluate(**kwargs)


def test_unwritable_output_directory(tmp_path: Path) -> None:
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    with pytest.raises(ConfigError, match="cannot write there"):
        evaluate("circular", episodes=1, out=blocker / "results", **FAST)


def _cli(*argv: str) -> int:
    parser = argparse.ArgumentParser()
    evaluate_cli.add_arguments(parser)
    return evaluate_cli.run(parser.parse_args(list(argv)))


def test_cli_writes_results_and_reports_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fast = ["--cloud-particles", "2000", "--bootstrap", "200", "--no-progress"]
    assert _cli("--policy", "random", "--episodes", "2", "--out", str(tmp_path), *fast) == 0
    assert "| random |" in capsys.readouterr().out
    assert (tmp_path / "results.json").is_file()
    assert _cli("--policy", "circular", "--episodes", "0", *fast) == 2
    assert "subsearch evaluate: error: episodes = 0: must be >= 1" in capsys.readouterr().err
    assert _cli("--policy", "nope", *fast) == 2
    assert "policy 'nope': unknown policy" in capsys.readouterr().err
    assert _cli("--policy", f"ppo:{tmp_path / 'none.zip'}", "--episodes", "1", *fast) == 2
    assert "no such model file" in capsys.readouterr().err


FLEET = ("rov", "auv")


def test_fleet_report_schema_and_common_seeds(tmp_path: Path) -> None:
    names = ["circular_rings", "parallel_sweep_strips"]
    result = evaluate_fleet(
        names, devices="rov,auv", n_targets=2, episodes=4, seed=3, out=tmp_path, **FAST
    )
    data = result.report
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(FLEET_OUTPUT_FILES)
    assert json.loads((tmp_path / "team_results.json").read_text()) == data
    assert data["schema"] == FLEET_SCHEMA and data["n_targets"] == 2
    assert data["agents"] == ["rov_0", "auv_1"] and list(data["policies"]) == names
    assert data["time_grid_h"] == TIME_GRID_H.tolist()
    env = multi_search_v0.parallel_env(devices=list(FLEET), n_targets=2, cloud_particles=2000)
    for name, p in data["policies"].items():
        assert p["episodes"] == 4
        # the same episodes as a plain loop over the ParallelEnv on seeds seed + k
        direct = _all_found_s(env, make_team(name, env), 4, seed=3)
        np.testing.assert_array_equal(result.outcomes[name].all_found_s, direct)
        every, first = p["all_found"], p["first_find"]
        assert every["found"] == int(np.isfinite(direct).sum())
        assert every["rate"]["value"] == pytest.approx(every["found"] / 4)
        for kind in (every, first):
            assert set(kind) == {
                "found", "rate", "mean_h", "median_h", "success_rate", "pt", "pt_ci95",
            }  # fmt: skip
            assert list(kind["success_rate"]) == list(data["success_times_h"])
            at_horizon = kind["success_rate"][list(data["success_times_h"])[-1]]["value"]
            assert at_horizon == pytest.approx(kind["pt"][-1])
            pt = np.array(kind["pt"])
            low, high = np.array(kind["pt_ci95"])
            assert pt.shape == TIME_GRID_H.shape and np.all(np.diff(pt) >= 0.0)
            assert np.all((low <= pt) & (pt <= high))
        # the first find comes no later than the last
        assert np.all(np.array(first["pt"]) >= np.array(every["pt"]))
        if every["found"]:
            assert first["mean_h"]["value"] <= every["mean_h"]["value"]
        assert p["mean_cost_usd"]["value"] > 0.0
    summary = (tmp_path / "team_summary.md").read_text()
    assert data["command"] in summary and "| parallel_sweep_strips |" in summary


def test_fleet_shared_ppo_model_runs_and_bad_models_are_refused(tmp_path: Path) -> None:
    from stable_baselines3 import PPO

    venv = MultiSearchVecEnvSB3(1, devices=list(FLEET), cloud_particles=2000)
    model_path = tmp_path / "model.zip"
    PPO("MlpPolicy", venv, n_steps=8, batch_size=8, policy_kwargs={"net_arch": [8]}).save(
        model_path
    )
    name = f"ppo:{model_path}"
    result = evaluate_fleet(name, devices=FLEET, episodes=2, **FAST)
    assert result.report["policies"]["ppo:model.zip"]["episodes"] == 2
    # a model of a three-device fleet sees more teammates than this one has
    with pytest.raises(ValueError, match="incompatible with this env"):
        evaluate_fleet(name, devices="rov,auv,sonar", episodes=1, **FAST)
    with pytest.raises(FileNotFoundError, match="no such model file"):
        evaluate_fleet(f"ppo:{tmp_path / 'none.zip'}", devices=FLEET, episodes=1, **FAST)


def test_shipped_fleet_model_drives_its_fleet() -> None:
    """agents/models/ppo_multi_fleet.zip: configs/ppo_multi.yaml's fleet and two targets."""
    model = Path(__file__).resolve().parents[1] / "agents" / "models" / "ppo_multi_fleet.zip"
    name = f"ppo:{model}"
    result = evaluate_fleet(name, devices="rov,auv,sonar", n_targets=2, episodes=2, **FAST)
    assert result.report["policies"][f"ppo:{model.name}"]["episodes"] == 2


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"policies": "circular"}, "policy 'circular': unknown fleet policy.*circular_rings"),
        ({"policies": "circular_rings,circular_rings"}, "must not repeat"),
        ({"devices": ""}, "devices: must name at least one device"),
        ({"devices": "rov,submarine"}, "device 'submarine': unknown device"),
        ({"n_targets": 0}, "n_targets = 0: must be >= 1"),
    ],
)
def test_fleet_bad_input_is_refused(kwargs: dict, message: str) -> None:
    kwargs = {"policies": "circular_rings", "devices": FLEET, "episodes": 1, **FAST, **kwargs}
    with pytest.raises(ConfigError, match=message):
        evaluate_fleet(**kwargs)


def test_cli_fleet_writes_team_results_and_reports_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fast = ["--cloud-particles", "2000", "--bootstrap", "200", "--no-progress", "--episodes", "2"]
    fleet = ["--devices", "rov,auv"]
    out = ["--out", str(tmp_path)]
    assert _cli("--policy", "parallel_sweep_strips", *fleet, "--targets", "2", *out, *fast) == 0
    printed = capsys.readouterr().out
    assert "| parallel_sweep_strips |" in printed and "team_summary.md" in printed
    data = json.loads((tmp_path / "team_results.json").read_text())
    assert data["n_targets"] == 2 and data["devices"] == ["rov", "auv"]
    assert _cli("--policy", "greedy", *fleet, *fast) == 2
    assert "policy 'greedy': unknown fleet policy" in capsys.readouterr().err
    assert _cli("--policy", "circular_rings", *fleet, "--device", "auv", *fast) == 2
    assert "--device: not with --devices" in capsys.readouterr().err
    assert _cli("--policy", "circular", "--targets", "2", *fast) == 2
    assert "--targets: needs --devices" in capsys.readouterr().err
    for bad, message in (
        (["--devices", ""], "argument --devices: must name at least one device"),
        (["--devices", "rov,submarine"], "argument --devices: device 'submarine': unknown"),
        ([*fleet, "--targets", "0"], "argument --targets: 0: must be >= 1"),
        ([*fleet, "--targets", "two"], "argument --targets: 'two': must be an integer"),
    ):
        with pytest.raises(SystemExit) as exit_info:
            _cli("--policy", "circular_rings", *bad, *fast)
        assert exit_info.value.code == 2
        assert message in capsys.readouterr().err


def test_a_cell_action_model_drives_any_grid_through_its_observation(tmp_path: Path) -> None:
    """Cells name cells of the observation: evaluated on another grid, the model reads them on
    that grid (here: 150-m cells where it was trained on 100-m ones)."""
    from agents.cells import CellGeometry, CellPolicy
    from agents.config import TrainConfig
    from agents.train import make_vec_env, new_model
    from baselines.base import search_setup
    from subsearch_env.config import from_mapping

    config = from_mapping(
        TrainConfig,
        {
            "env": {"config": {"cloud_particles": 2000}},
            "ppo": {"actions": "cell", "n_envs": 2, "batch_size": 64},
        },
    )
    venv = make_vec_env(config.env, 2, seed=0, actions="cell")
    model_path = tmp_path / "cells.zip"
    new_model(config, venv).save(model_path)
    coarse = SubSearchVectorEnv(2, cloud_particles=2000, belief={"cell_m": 150.0})
    policy = load_policy(f"ppo:{model_path}", coarse)
    assert isinstance(policy.policy, CellPolicy)
    assert policy.policy.geometry == CellGeometry.of(search_setup(coarse))
    commands, _ = policy.predict(coarse.reset(seed=0)[0], deterministic=True)
    assert commands.shape == (2, 2) and np.isfinite(commands).all()
    result = evaluate(f"ppo:{model_path}", episodes=2, **FAST)
    assert result.report["policies"][f"ppo:{model_path.name}"]["episodes"] == 2


def _all_found_s(env, team, episodes: int, seed: int) -> np.ndarray:
    """The reference: each episode's last find (inf: never), from PettingZoo's own loop."""
    last = []
    for i in range(episodes):
        obs, infos = env.reset(seed=seed + i)
        states = dict.fromkeys(env.agents)
        start = np.ones(1, dtype=bool)
        while env.agents:
            actions = {}
            for agent in env.agents:
                actions[agent], states[agent] = team[agent].predict(
                    obs[agent], state=states[agent], episode_start=start, deterministic=True
                )
            obs, _, _, _, infos = env.step(actions)
            start = np.zeros(1, dtype=bool)
        last.append(max(next(iter(infos.values()))["found_at_s"]))
    return np.array(last)
