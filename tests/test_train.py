"""PPO training: config validation, smoke training, resume, interruption, CLI, waypoints."""

from __future__ import annotations

import argparse
import json
import signal
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback

from agents.callbacks import held_out, latest_checkpoint
from agents.cells import CellPolicy
from agents.config import TrainConfig, load_train_config
from agents.pretrain import clone, greedy_demonstrations, policy_actions
from agents.train import (
    TrainingInterrupted,
    WaypointPolicy,
    load_model,
    make_vec_env,
    new_model,
    train,
    waypoint_commands,
)
from subsearch_env.config import ConfigError, from_mapping, load_yaml, to_mapping

ROLLOUT = 8 * 32  # n_envs x n_steps of the tiny config
MULTI_CONFIG = Path(__file__).resolve().parents[1] / "configs" / "ppo_multi.yaml"


def tiny(total_timesteps: int = 2048, **ppo: Any) -> TrainConfig:
    """The shipped config (cell actions, cloning greedy first), shrunk to seconds: small
    cloud, 8 envs, short rollouts, one round of 256 cloned decisions."""
    data = to_mapping(load_train_config())
    data["env"]["config"]["cloud_particles"] = 2000
    shrunk = {"pretrain_steps": 256, "pretrain_rounds": 1, "pretrain_epochs": 1, **ppo}
    data["ppo"].update(
        n_envs=8, n_steps=32, batch_size=128, n_epochs=1, total_timesteps=total_timesteps, **shrunk
    )
    data["train"].update(checkpoint_every_steps=512, eval_every_steps=1024, eval_episodes=4)
    return from_mapping(TrainConfig, data)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("run")
    train(tiny(), out, progress=False)
    return out


def test_shipped_config_is_valid_and_maps_1_to_1() -> None:
    config = load_train_config()
    assert from_mapping(TrainConfig, to_mapping(config)) == config
    assert config.env.config.reward.shaping_gamma == config.ppo.gamma
    assert (config.ppo, config.train) == (TrainConfig().ppo, TrainConfig().train)
    # the env the evaluation builds by default: only the reward may differ from the defaults
    defaults = to_mapping(TrainConfig().env.config)
    trained = to_mapping(config.env.config)
    assert {k: v for k, v in trained.items() if k != "reward"} == {
        k: v for k, v in defaults.items() if k != "reward"
    }


def test_unknown_keys_fail_clearly(tmp_path: Path) -> None:
    for text, field in (
        ("ppo:\n  n_env: 4\n", "ppo.n_env: unknown key"),
        ("env:\n  config:\n    reward:\n      shaping: 1.0\n", "env.config.reward.shaping"),
        ("trian: {}\n", "trian: unknown key"),
    ):
        path = tmp_path / "bad.yaml"
        path.write_text(text)
        with pytest.raises(ConfigError, match=field.replace(".", r"\.")) as err:
            load_train_config(path)
        assert str(path) in str(err.value)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"ppo": {"batch_size": 1000}}, r"ppo\.batch_size = 1000: must divide"),
        ({"ppo": {"gamma": 0.9}}, r"shaping_gamma = 0\.995: must equal ppo\.gamma = 0\.9"),
        ({"ppo": {"learning_rate": -1.0}}, r"ppo\.learning_rate = -1\.0: must be > 0"),
        ({"ppo": {"net_arch": []}}, "at least one hidden layer"),
        ({"train": {"eval_seed": 1_000_010}}, r"train\.eval_seed = 1000010: .* overlap"),
        ({"env": {"config": {"action_type": "discrete"}}}, "needs env.config.action_type"),
        ({"env": {"config": {"decision_interval_s": 0}}}, "decision_interval_s = 0"),
        ({"ppo": {"pretrain_steps": -1}}, r"ppo\.pretrain_steps = -1: must be >= 0"),
        ({"ppo": {"pretrain_steps": 64, "actions": "native"}}, r"pretrain_steps = 64: cloning"),
    ],
)
def test_invalid_configs_name_the_field(change: dict[str, Any], message: str) -> None:
    data = to_mapping(load_train_config())
    for section, values in change.items():
        if section == "env":
            data["env"]["config"].update(values["config"])
        else:
            data[section].update(values)
    with pytest.raises(ConfigError, match=message):
        from_mapping(TrainConfig, data)


@pytest.mark.parametrize(
    ("env", "message"),
    [
        ({"devices": []}, r"env\.devices = \(\): must name at least one device"),
        ({"config": {"device": "auv"}}, r"env\.config\.device = 'auv': conflicts with devices"),
        ({"devices": None}, r"env\.n_targets = 2: needs devices"),
        ({"devices": None, "n_targets": 1}, r"env\.convoy = .*: needs devices"),
    ],
)
def test_invalid_multi_device_configs_name_the_field(env: dict[str, Any], message: str) -> None:
    data = load_yaml(MULTI_CONFIG)
    data["env"].update({k: v for k, v in env.items() if k != "config"})
    data["env"]["config"].update(env.get("config", {}))
    with pytest.raises(ConfigError, match=message):
        from_mapping(TrainConfig, data)


def test_multi_device_smoke_training_from_ppo_multi_yaml(tmp_path: Path) -> None:
    """One policy shared by the fleet (3 devices, 2 targets): trains, evaluates as a team,
    saves a model that loads and drives the multi-device env."""
    data = to_mapping(load_train_config(MULTI_CONFIG))
    data["env"]["config"]["cloud_particles"] = 2000
    data["ppo"].update(n_envs=4, n_steps=32, batch_size=128, n_epochs=1, total_timesteps=2304)
    data["train"].update(
        checkpoint_every_steps=10_000, eval_every_steps=10_000, eval_episodes=2, torch_threads=1
    )
    config = from_mapping(TrainConfig, data)
    assert config.env.devices == ("rov", "auv", "sonar") and config.env.n_targets == 2
    model_path = train(config, tmp_path, progress=False)

    model, loaded = load_model(model_path)
    assert loaded == config and model.num_timesteps == 2304  # 6 rollouts of 4 x 3 x 32
    assert isinstance(model.policy, WaypointPolicy)
    history = json.loads((tmp_path / "eval_history.json").read_text())
    assert [(h["timesteps"], h["episodes"]) for h in history] == [(2304, 2)]  # team episodes
    assert 0.0 <= history[0]["success_rate"] <= 1.0 and history[0]["mean_return"] < 0.0
    env = make_vec_env(loaded.env, 2, seed=123)
    assert env.num_envs == 2 * 3  # episodes x devices
    actions, _ = model.predict(env.reset(), deterministic=True)
    np.testing.assert_allclose(np.linalg.norm(actions, axis=1), 1.0, rtol=1e-5)


def test_cloning_fits_the_greedy_waypoints() -> None:
    config = tiny(actions="waypoint", pretrain_steps=1024, log_std_init=-1.0)
    venv = make_vec_env(config.env, 8, seed=77, actions="waypoint")
    demos = greedy_demonstrations(venv, 1001, config.ppo.gamma)
    assert demos.obs.shape == (1008, venv.observation_space.shape[0])  # 126 steps of 8 envs
    assert np.abs(demos.actions).max() <= 1.0 and np.isfinite(demos.returns).all()
    model = new_model(config, venv)

    def error() -> float:
        waypoints = (
            model.policy.get_distribution(model.policy.obs_to_tensor(demos.obs)[0])
            .distribution.mean.detach()
            .numpy()
        )
        return float(np.median(np.linalg.norm(waypoints - demos.actions, axis=1)))

    before = error()
    losses = clone(model, demos, epochs=40, batch_size=128, vf_coef=0.5)
    assert error() < 0.3 * before and losses["action_loss"] < 0.02


def test_cell_actions_head_for_the_chosen_cell_and_clone_greedy() -> None:
    config = tiny(actions="cell", pretrain_steps=1024, learning_rate=3e-4)
    venv = make_vec_env(config.env, 8, seed=77, actions="cell")
    geometry = venv.geometry
    obs = venv.reset()
    w, c = geometry.window_cells, len(geometry.block_x) - 1
    assert venv.action_space.n == w * w + c * c
    # the window's centre cell is the device's own; a block's centre lies inside the block
    centre = geometry.waypoints(obs, np.full(8, (w // 2) * w + w // 2))
    assert np.abs(centre - obs[:, :2]).max() * geometry.half_extent_m <= geometry.cell_m
    xy = np.column_stack([geometry.centre_x_m, geometry.centre_y_m]) + geometry.half_extent_m * (
        geometry.waypoints(obs, np.full(8, w * w + 5))
    )
    assert (geometry.action_of(obs, xy) == w * w + 5).all()
    demos = greedy_demonstrations(venv, 1024, config.ppo.gamma)
    assert demos.actions.dtype == np.int64 and demos.actions.max() < venv.action_space.n
    model = new_model(config, venv)
    assert isinstance(model.policy, CellPolicy)
    clone(model, demos, epochs=100, batch_size=128, vf_coef=0.5)
    agree = policy_actions(model, demos.obs) == demos.actions
    assert agree.mean() > 0.9
    commands, _ = model.predict(obs, deterministic=True)  # the env's own actions
    assert commands.shape == (8, 2)


def test_pretrained_run_evaluates_the_clone_first(tmp_path: Path) -> None:
    config = tiny(total_timesteps=256, pretrain_steps=256, pretrain_rounds=2, pretrain_epochs=2)
    train(config, tmp_path, progress=False)
    cloned = json.loads((tmp_path / "meta.json").read_text())["segments"][0]["pretrained"]
    assert cloned["decisions"] == 512 and {"action_loss", "round_1_mean_return"} <= set(cloned)
    history = json.loads((tmp_path / "eval_history.json").read_text())
    assert [h["timesteps"] for h in history] == [0, 256]  # the clone, then PPO's model


def test_waypoint_commands_head_for_the_point_at_cruise_speed() -> None:
    obs = np.zeros((3, 10), dtype=np.float32)
    obs[:, :2] = [[0.0, 0.0], [0.5, -0.5], [0.2, 0.3]]
    commands = waypoint_commands(obs, np.array([[0.0, 1.0], [-0.5, -0.5], [0.2, 0.3]]))
    np.testing.assert_allclose(commands, [[0.0, 1.0], [-1.0, 0.0], [0.0, 0.0]], atol=1e-7)
    assert commands.dtype == np.float32


def test_smoke_training_saves_a_model_that_loads_and_evaluates(run_dir: Path) -> None:
    for name in ("model.zip", "best_model.zip", "config.yaml", "meta.json", "eval_history.json"):
        assert (run_dir / name).is_file(), name
    assert any((run_dir / "tensorboard").iterdir())
    meta = json.loads((run_dir / "meta.json").read_text())
    assert meta["version"] and meta["commit"]
    assert meta["segments"][-1]["status"] == "completed"
    assert load_train_config(run_dir / "config.yaml") == tiny()
    history = json.loads((run_dir / "eval_history.json").read_text())
    assert [h["timesteps"] for h in history] == [0, 1024, 2048]  # the clone first

    model, config = load_model(run_dir / "model.zip")
    assert config == tiny() and model.num_timesteps == 2048
    assert isinstance(model.policy, CellPolicy)
    # the saved model speaks the env's own actions: it drives the unwrapped env
    env = make_vec_env(config.env, 4, seed=123)
    actions, _ = model.predict(env.reset(), deterministic=True)
    np.testing.assert_allclose(np.linalg.norm(actions, axis=1), 1.0, rtol=1e-5)
    single, _ = model.predict(env.reset()[0], deterministic=True)
    np.testing.assert_allclose(single, actions[0], rtol=1e-5)
    result = held_out(model, env, seed=123)
    assert result.episodes == 4 and 0.0 <= result.success_rate <= 1.0
    assert PPO.load(run_dir / "best_model.zip").observation_space == model.observation_space


def test_resume_continues_the_step_count(run_dir: Path) -> None:
    first = latest_checkpoint(run_dir / "checkpoints")
    assert first is not None and first.name == "ppo_2048_steps.zip"
    model_path = train(tiny(total_timesteps=3072), run_dir, resume=True, progress=False)
    model, _ = load_model(model_path)
    assert model.num_timesteps == 3072
    segments = json.loads((run_dir / "meta.json").read_text())["segments"]
    assert [(s["from_steps"], s["to_steps"]) for s in segments] == [(0, 2048), (2048, 3072)]
    history = json.loads((run_dir / "eval_history.json").read_text())
    assert [h["timesteps"] for h in history] == [0, 1024, 2048, 3072]


def test_runs_are_not_overwritten_and_resume_keeps_the_config(
    run_dir: Path, tmp_path: Path
) -> None:
    with pytest.raises(ConfigError, match="already holds a training run"):
        train(tiny(), run_dir, progress=False)
    with pytest.raises(ConfigError, match="no checkpoint to resume from"):
        train(tiny(), tmp_path / "empty", resume=True, progress=False)
    with pytest.raises(ConfigError, match=r"ppo\.learning_rate: 0\.0001 -> 0\.001"):
        train(tiny(learning_rate=1e-3), run_dir, resume=True, progress=False)


class _SendSigint(BaseCallback):
    """Sends this process a SIGINT once training has passed ``at_steps``."""

    def __init__(self, at_steps: int) -> None:
        super().__init__()
        self.at_steps = at_steps
        self.sent = False

    def _on_step(self) -> bool:
        if not self.sent and self.num_timesteps >= self.at_steps:
            self.sent = True
            signal.raise_signal(signal.SIGINT)
        return True


def test_sigint_saves_a_checkpoint_and_resume_finishes(tmp_path: Path) -> None:
    handler = signal.getsignal(signal.SIGINT)
    with pytest.raises(TrainingInterrupted) as stopped:
        train(tiny(), tmp_path, progress=False, callbacks=[_SendSigint(3 * ROLLOUT + 40)])
    assert signal.getsignal(signal.SIGINT) is handler  # restored
    # the rollout under way when the signal came was never trained on: not counted
    assert stopped.value.checkpoint.name == f"ppo_{3 * ROLLOUT}_steps.zip"
    assert PPO.load(stopped.value.checkpoint).num_timesteps == 3 * ROLLOUT
    meta = json.loads((tmp_path / "meta.json").read_text())
    assert meta["segments"][-1]["status"] == "interrupted"
    model, _ = load_model(train(tiny(), tmp_path, resume=True, progress=False))
    assert model.num_timesteps == 2048


def test_cli_trains_and_reports_bad_configs(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    from subsearch_cli import train as train_cli

    parser = argparse.ArgumentParser()
    train_cli.add_arguments(parser)
    config = tmp_path / "tiny.yaml"
    config.write_text(yaml.safe_dump(to_mapping(tiny(total_timesteps=ROLLOUT))))
    out = tmp_path / "run"
    args = parser.parse_args(["--config", str(config), "--out", str(out), "--no-progress"])
    assert train_cli.run(args) == 0
    assert "mean time" in capsys.readouterr().out
    args = parser.parse_args(["--out", str(out), "--resume", "--total-timesteps", "512"])
    assert train_cli.run(args) == 0 and load_model(out / "model.zip")[0].num_timesteps == 512
    config.write_text("ppo:\n  n_env: 4\n")
    args = parser.parse_args(["--config", str(config), "--out", str(tmp_path / "bad")])
    assert train_cli.run(args) == 2
    assert "ppo.n_env: unknown key" in capsys.readouterr().err
