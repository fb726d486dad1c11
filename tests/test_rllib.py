"""RLlib training (``subsearch train --backend rllib``): both envs, checkpoints, resume, evaluation.

Ray's start-up takes seconds, so every test of this module shares one local cluster
(``ray_cluster``, started once per test run, two CPUs), and each env trains once (a module
fixture): one iteration with two env runners of half a CPU each, a checkpoint, then a resume
for one more iteration (on the driver's own env runner: the resume, not the runners, is
under test there). The tiny networks and batches make the runs quick, not good.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from agents.rllib_config import RLlibTrainConfig, load_rllib_config
from subsearch_env.config import ConfigError, from_mapping

ray = pytest.importorskip("ray", reason="the rllib extra: pip install 'subsearch-env[rllib]'")

ENV_CONFIG = {
    "decision_interval_s": 120.0,
    "action_type": "continuous",
    "observation": {"coarse_cells": 12, "window_cells": 9},
    "cloud_particles": 2000,
}
TINY = {
    "net_arch": [32, 32], "train_batch_size": 128, "minibatch_size": 64, "num_epochs": 1,
    "iterations": 1, "env_runners": 2, "cpus_per_env_runner": 0.5, "envs_per_env_runner": 1,
    "rollout_fragment_length": 64,
}  # fmt: skip
GENERATOR = {
    "env": {"generator": "shipped", "pool_size": 2, "pool_refresh": 1, "config": ENV_CONFIG},
    "rllib": {**TINY, "actions": "cell"},
    "train": {"checkpoint_every": 1},
}
FLEET = {
    "env": {"scenario": "ionian", "devices": ["rov", "auv"], "config": ENV_CONFIG},
    "rllib": {**TINY, "actions": "waypoint", "rollout_fragment_length": 32},
    "train": {"checkpoint_every": 1},
}


@pytest.fixture(scope="session")
def ray_cluster():
    """One local Ray cluster for every RLlib test of the run (Ray's start-up is slow)."""
    ray.init(
        num_cpus=2, include_dashboard=False, log_to_driver=False, logging_level="ERROR",
        runtime_env={"env_vars": {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}},
    )  # fmt: skip
    yield
    ray.shutdown()


def _train_and_resume(mapping: dict, out: Path) -> RLlibTrainConfig:
    from agents.rllib_train import train_rllib

    config = from_mapping(RLlibTrainConfig, mapping)
    first = train_rllib(config, out, progress=False)
    assert first.name == "iter_000001"
    resumed = config.replace(rllib=config.rllib.replace(iterations=2, env_runners=0))
    train_rllib(resumed, out, resume=True, progress=False)
    return resumed


@pytest.fixture(scope="module")
def generator_run(ray_cluster, tmp_path_factory):
    out = tmp_path_factory.mktemp("rllib") / "generator"
    return _train_and_resume(GENERATOR, out), out


@pytest.fixture(scope="module")
def fleet_run(ray_cluster, tmp_path_factory):
    out = tmp_path_factory.mktemp("rllib") / "fleet"
    return _train_and_resume(FLEET, out), out


@pytest.mark.parametrize("run", ["generator_run", "fleet_run"])
def test_checkpoints_resume_and_records(run, request):
    _, out = request.getfixturevalue(run)
    checkpoints = sorted(p.name for p in (out / "checkpoints").iterdir())
    assert checkpoints == ["iter_000001", "iter_000002"]
    meta = json.loads((out / "meta.json").read_text())
    assert set(meta["checkpoints"]) == set(checkpoints)
    assert [s["from_iteration"] for s in meta["segments"]] == [0, 1]
    assert meta["segments"][0]["resources"]["CPU"] == 2.0
    lines = [json.loads(line) for line in (out / "progress.jsonl").read_text().splitlines()]
    assert [line["iteration"] for line in lines] == [1, 2]
    # the resumed segment continued the run's counters: 128 more steps, not 128 again
    assert [line["time/env_steps"] for line in lines] == [128.0, 256.0]
    assert any((out / "tensorboard").iterdir())
    policy = json.loads((out / "checkpoints" / "iter_000002" / "policy.json").read_text())
    assert policy["iteration"] == 2 and policy["env_steps"] == 256


def test_generator_policy_evaluates_like_any_policy(generator_run, tmp_path):
    from agents.evaluation import evaluate

    _, out = generator_run
    result = evaluate(
        f"greedy,rllib:{out}", episodes=3, num_envs=3, progress=False, bootstrap_resamples=100,
        cloud_particles=2000, out=tmp_path,
    )  # fmt: skip
    assert set(result.outcomes) == {"circular", "greedy", "rllib:generator"}
    assert len(result.outcomes["rllib:generator"].found) == 3
    assert (tmp_path / "results.json").is_file()


def test_fleet_policy_evaluates_as_a_team(fleet_run):
    from agents.evaluation import evaluate_fleet

    _, out = fleet_run
    checkpoint = out / "checkpoints" / "iter_000002"
    result = evaluate_fleet(
        f"circular_rings,rllib:{checkpoint}", devices="rov,auv", episodes=2,
        progress=False, bootstrap_resamples=100, cloud_particles=2000,
    )  # fmt: skip
    assert len(result.outcomes["rllib:iter_000002"].found) == 2


def test_restored_policy_is_the_learners(generator_run):
    """The exported weights drive RLlib's own module: its deterministic action, as commands."""
    from agents.rllib_policy import load_rllib_policy, policy_dir
    from agents.scene_pool import scene_config, scene_engine
    from subsearch_env.envs.generator import train_instance

    config, out = generator_run
    engine = scene_engine(train_instance(1_000_000), scene_config(config.env.config))
    policy = load_rllib_policy(f"rllib:{out}", engine.single_observation_space)
    assert policy_dir(f"rllib:{out}").name == "iter_000002"
    obs = engine.reset(np.ones(1, dtype=bool), np.random.default_rng(0))[0]
    commands, _ = policy.predict(obs, deterministic=True)
    again, _ = policy.predict(obs, deterministic=True)
    assert commands.shape == (1, 2) and np.array_equal(commands, again)
    assert np.allclose(np.linalg.norm(commands, axis=1), 1.0, atol=1e-6)


def test_resume_refuses_a_replaced_checkpoint(generator_run, tmp_path):
    from agents.rllib_train import train_rllib

    config, out = generator_run
    copy = tmp_path / "copy"
    shutil.copytree(out, copy)
    (copy / "checkpoints" / "iter_000002" / "algorithm_state.pkl").write_bytes(b"not ours")
    more = config.replace(rllib=config.rllib.replace(iterations=3))
    with pytest.raises(ConfigError, match="sha256 is not the one this run recorded"):
        train_rllib(more, copy, resume=True, progress=False)
    changed = more.replace(rllib=more.rllib.replace(learning_rate=1e-3))
    with pytest.raises(ConfigError, match="cannot resume with a different config"):
        train_rllib(changed, copy, resume=True, progress=False)


def test_model_files_errors_are_one_line(generator_run, tmp_path):
    from agents.rllib_policy import load_rllib_policy

    _, out = generator_run
    broken = tmp_path / "broken"
    shutil.copytree(out / "checkpoints" / "iter_000002", broken)
    space = __import__("gymnasium").spaces.Box(-np.inf, np.inf, (10,), np.float32)
    with pytest.raises(ConfigError, match=r"observations of shape \(239,\), the env gives \(10,\)"):
        load_rllib_policy(f"rllib:{broken}", space)
    with np.load(broken / "policy.npz") as weights:
        kept = {k: weights[k] for k in list(weights.files)[1:]}
    np.savez(broken / "policy.npz", **kept)
    good = __import__("gymnasium").spaces.Box(-np.inf, np.inf, (239,), np.float32)
    with pytest.raises(ConfigError, match="does not fit its policy.json: no tensor"):
        load_rllib_policy(f"rllib:{broken}", good)
    with pytest.raises(FileNotFoundError, match="neither an RLlib checkpoint"):
        load_rllib_policy(f"rllib:{tmp_path / 'nothing'}", good)


# --- configs and the command line: no cluster needed ---------------------------------------


def test_shipped_configs_load():
    assert not load_rllib_config("configs/rllib_generalist.yaml").fleet
    assert load_rllib_config("configs/rllib_fleet.yaml").fleet


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"rllib": {"actions": "waypoint"}}, "a generator run takes 'cell' actions"),
        ({"rllib": {"minibatch_size": 4096}}, "must be <= train_batch_size"),
        ({"rllib": {"cpus_per_env_runner": 0}}, "rllib.cpus_per_env_runner = 0"),
        ({"env": {"generator": None}}, "set generator"),
        ({"rllib": {"rollout_fragment_length": 0}}, "rollout_fragment_length = 0"),
    ],
)
def test_bad_configs_are_named(change, message):
    mapping = {k: dict(v) for k, v in GENERATOR.items()}
    for section, values in change.items():
        mapping[section] = {**mapping[section], **values}
    with pytest.raises(ConfigError, match=message):
        from_mapping(RLlibTrainConfig, mapping)


def test_cli_flags_of_one_backend_are_refused_by_the_other(tmp_path, capsys):
    from subsearch_cli import main

    assert main(["train", "--out", str(tmp_path / "a"), "--iterations", "2"]) == 2
    assert "--iterations: only with --backend rllib" in capsys.readouterr().err
    args = ["train", "--backend", "rllib", "--out", str(tmp_path / "b"), "--total-timesteps", "5"]
    assert main(args) == 2
    assert "use --iterations" in capsys.readouterr().err
    assert main(["train", "--backend", "rllib", "--out", str(tmp_path / "c"), "--resume"]) == 2
    assert "no run to resume" in capsys.readouterr().err
