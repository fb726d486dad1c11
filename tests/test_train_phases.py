"""``subsearch train`` says what it does: each phase in a line, the cloning's and PPO's bars
over the steps they run, the warm start shortened or skipped, a resume where no run is."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import pytest

from agents.callbacks import planned_steps
from agents.config import TrainConfig, load_train_config
from agents.train import train
from subsearch_cli import train as train_cli
from subsearch_env.config import ConfigError, from_mapping, to_mapping


class Bar:
    """tqdm's face, recording what a bar was told."""

    made: list[Bar] = []

    def __init__(self, *_: Any, total: int = 0, initial: int = 0, desc: str = "", **__: Any):
        self.total, self.n, self.desc = total, initial, desc
        Bar.made.append(self)

    def update(self, n: int) -> None:
        self.n += n

    def set_postfix_str(self, _: str) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self) -> Bar:
        return self

    def __exit__(self, *_: object) -> None:
        pass


def _tiny(total_timesteps: int) -> TrainConfig:
    data = to_mapping(load_train_config())
    data["env"]["config"]["cloud_particles"] = 2000
    data["ppo"].update(n_envs=8, n_steps=32, batch_size=128, n_epochs=1, pretrain_steps=100)
    data["ppo"].update(pretrain_rounds=2, pretrain_epochs=1, total_timesteps=total_timesteps)
    data["train"].update(checkpoint_every_steps=512, eval_every_steps=1024, eval_episodes=2)
    return from_mapping(TrainConfig, data)


def test_planned_steps_are_whole_rollouts() -> None:
    assert planned_steps(0, 300, 256) == 512
    assert planned_steps(0, 512, 256) == 512
    assert planned_steps(512, 600, 256) == 768
    assert planned_steps(768, 512, 256) == 768  # nothing left to run


@pytest.mark.filterwarnings("ignore:Mean of empty slice", "ignore:invalid value encountered")
def test_each_phase_is_announced_and_the_bars_count_what_runs(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    import agents.callbacks

    monkeypatch.setattr(agents.callbacks, "tqdm", Bar)
    monkeypatch.setattr("tqdm.auto.tqdm", Bar)
    Bar.made = []
    said: list[str] = []
    train(_tiny(300), tmp_path, progress=True, announce=said.append)
    assert [line.split(" ")[0] for line in said] == [
        "building", "cloning", "evaluating", "PPO:", "evaluating",
    ]  # fmt: skip
    assert said[1].startswith("cloning the teacher (greedy) into the policy by DAgger: 2 rounds")
    assert said[3] == "PPO: 512 steps (2 rollouts of 256), from step 0 to 512"
    cloning, ppo = (b for b in Bar.made if b.desc in ("cloning the teacher", "PPO"))
    assert cloning.total == cloning.n == 2 * 104  # whole steps of the 8 envs a round
    assert ppo.total == ppo.n == 512  # not the 300 asked: PPO runs whole rollouts


def _run(argv: list[str]) -> int:
    parser = argparse.ArgumentParser()
    train_cli.add_arguments(parser)
    return train_cli.run(parser.parse_args(argv))


def test_resume_where_no_run_is_says_so_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert _run(["--out", str(tmp_path), "--resume"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert err.startswith(f"subsearch train: error: {tmp_path}: no training run to resume")
    assert _run(["--out", str(tmp_path), "--resume", "--no-pretrain"]) == 2
    assert "--no-pretrain: not with --resume" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        _run(["--out", str(tmp_path), "--no-pretrain", "--pretrain-steps", "5"])
    assert "not allowed with argument" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("flags", "steps"), [([], 65_536), (["--no-pretrain"], 0), (["--pretrain-steps", "64"], 64)]
)
def test_the_warm_start_can_be_shortened_or_skipped(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, flags: list[str], steps: int
) -> None:
    import agents.train

    seen = {}

    def fake_train(config: TrainConfig, out: Path, **kwargs: Any) -> Path:
        seen.update(config=config, **kwargs)
        raise ConfigError("stopped here")

    monkeypatch.setattr(agents.train, "train", fake_train)
    assert _run(["--out", str(tmp_path), *flags]) == 2
    assert seen["config"].ppo.pretrain_steps == steps
    assert seen["announce"] is train_cli._say
