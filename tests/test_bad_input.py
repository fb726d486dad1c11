"""Bad input a hostile user would try: each refused by a one-line error naming the file or field.

Model files (crafted zips loaded weights-only by the evaluation, checkpoints a run did not write
on resume), YAML that would quietly mean something else (empty, duplicate keys), and reports
that reproduce (the random walk's draws follow the episode, the recorded command reruns it).
"""

from __future__ import annotations

import base64
import io
import json
import pickle
import pickletools
import shlex
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
import yaml

from agents.config import load_train_config
from agents.evaluation import EvaluationConfig, FleetEvaluationConfig
from agents.model_files import (
    ModelFileError,
    load_weights_only,
    model_layout,
    record_checkpoint,
    sha256_hex,
)
from agents.policies import load_policy
from agents.runner import run_episodes
from agents.train import train
from baselines import make_policy
from subsearch_cli import main
from subsearch_env import load_scenario
from subsearch_env.config import ConfigError, load_yaml, to_mapping
from subsearch_env.envs import SubSearchVectorEnv

MODELS = Path(__file__).resolve().parents[1] / "agents" / "models"
CELL_MODEL = MODELS / "ppo_ionian_rov.zip"  # cell actions, net_arch [128, 128], 2,000,128 steps
WAYPOINT_MODEL = MODELS / "ppo_ionian_rov_waypoint.zip"
FLEET_MODEL = MODELS / "ppo_multi_fleet.zip"
FAST_ENV = {"cloud_particles": 2000}


def _one_line(message: str) -> str:
    assert "\n" not in message.strip(), message
    return message


@pytest.fixture(scope="module")
def env() -> SubSearchVectorEnv:
    return SubSearchVectorEnv(4, **FAST_ENV)


# --- a model zip, taken apart and put back together ----------------------------------------


def _members(path: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(path) as archive:
        return {name: archive.read(name) for name in archive.namelist()}


def _write_zip(path: Path, members: dict[str, bytes]) -> Path:
    with zipfile.ZipFile(path, "w") as archive:
        for name, data in members.items():
            archive.writestr(name, data)
    return path


def _crafted(
    tmp_path: Path, name: str = "crafted.zip", source: Path = CELL_MODEL, **data: Any
) -> Path:
    """A copy of ``source`` with entries of its ``data`` JSON replaced (None: removed)."""
    members = _members(source)
    content = json.loads(members["data"])
    for key, value in data.items():
        if value is None:
            content.pop(key, None)
        else:
            content[key] = value
    members["data"] = json.dumps(content).encode()
    return _write_zip(tmp_path / name, members)


class _Touch:
    """Unpickling this creates ``path``: a stand-in for a crafted model's code."""

    def __init__(self, path: Path) -> None:
        self.path = path

    def __reduce__(self) -> tuple[Any, ...]:
        return (Path.touch, (self.path,))


def _pickled(obj: Any) -> dict[str, str]:
    return {
        ":type:": "<class 'type'>",
        ":serialized:": base64.b64encode(pickle.dumps(obj)).decode(),
    }


def _policy_pth(state: Any) -> bytes:
    buffer = io.BytesIO()
    torch.save(state, buffer)
    return buffer.getvalue()


def test_a_crafted_pickle_is_never_run_by_evaluate(tmp_path: Path, env: SubSearchVectorEnv) -> None:
    """The code a crafted zip carries in its pickles runs under PPO.load, not under evaluate."""
    marker = tmp_path / "pwned"
    space = json.loads(_members(CELL_MODEL)["data"])["observation_space"]
    path = _crafted(tmp_path, observation_space={**space, **_pickled(_Touch(marker))})
    model = load_policy(f"ppo:{path}", env)  # the JSON copies are fine: it loads ...
    assert not marker.exists()  # ... and ran nothing
    obs, _ = env.reset(seed=[0, 1, 2, 3])
    assert model.predict(obs, deterministic=True)[0].shape == (4, 2)
    from stable_baselines3 import PPO

    with pytest.raises(Exception):  # noqa: B017, PT011 - whatever SB3 makes of the result
        PPO.load(path, device="cpu")
    assert marker.exists()  # the threat is real: SB3 ran the pickle


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"policy_class": "__CODE__"}, "policy_class: not a plain reference to a policy class"),
        ({"policy_class": "__OS__"}, r"policy class \w+\.system: not one of this project's"),
        ({"policy_class": None}, "data: no policy_class"),
        ({"policy_kwargs": {"features_extractor_class": "x"}}, "features_extractor_class"),
        ({"policy_kwargs": {"net_arch": [10**6]}}, r"net_arch = \[1000000\]: must list"),
        (
            {"policy_kwargs": {"net_arch": [8192] * 32}},
            "holds 121,826 numbers, its net_arch needs at least 4,165,074,944",
        ),
        ({"policy_kwargs": {"activation_fn": "<class 'os.system'>"}}, "activation_fn"),
        ({"policy_kwargs": {"log_std_init": "nan"}}, "log_std_init = 'nan': not a number"),
        ({"use_sde": True}, "use_sde"),
        ({"num_timesteps": -5}, "num_timesteps = -5"),
    ],
)
def test_crafted_data_is_refused_with_one_line(
    tmp_path: Path, env: SubSearchVectorEnv, change: dict[str, Any], message: str
) -> None:
    marker = tmp_path / "pwned"
    special = {
        "__CODE__": _pickled(_Touch(marker)),
        "__OS__": {
            ":serialized:": base64.b64encode(pickle.dumps(__import__("os").system)).decode()
        },
    }
    data = {k: special.get(v, v) if isinstance(v, str) else v for k, v in change.items()}
    if "policy_kwargs" in data:  # keep the cells, change one keyword
        kwargs = json.loads(_members(CELL_MODEL)["data"])["policy_kwargs"]
        data["policy_kwargs"] = {**kwargs, **data["policy_kwargs"]}
    path = _crafted(tmp_path, **data)
    with pytest.raises(ModelFileError, match=message) as err:
        load_policy(f"ppo:{path}", env)
    assert str(path) in _one_line(str(err.value))
    assert not marker.exists()


def test_policy_pth_must_be_weights_of_the_declared_architecture(
    tmp_path: Path, env: SubSearchVectorEnv
) -> None:
    members = _members(CELL_MODEL)
    state = torch.load(io.BytesIO(members["policy.pth"]), weights_only=True)
    cases = [
        ("not a weights-only state_dict", _policy_pth({"w": _Touch(tmp_path / "pwned")})),
        ("not a weights-only state_dict", b"garbage"),
        ("not a state_dict of named tensors", _policy_pth([1, 2])),
        (
            "does not fit the architecture.*mlp_extractor",
            _policy_pth({**state, "mlp_extractor.policy_net.0.weight": torch.zeros(128, 300)}),
        ),
        (
            "does not fit the architecture.*missing action_net.bias",
            _policy_pth({k: v for k, v in state.items() if k != "action_net.bias"}),
        ),
        (
            "action_net.bias holds non-finite weights",
            _policy_pth(
                {
                    **state,
                    "action_net.bias": torch.full_like(state["action_net.bias"], float("inf")),
                }
            ),
        ),
    ]
    for index, (message, blob) in enumerate(cases):
        path = _write_zip(tmp_path / f"m{index}.zip", {**members, "policy.pth": blob})
        with pytest.raises(ModelFileError, match=message) as err:
            load_policy(f"ppo:{path}", env)
        assert f"m{index}.zip" in _one_line(str(err.value))
    assert not (tmp_path / "pwned").exists()
    del members["policy.pth"]
    path = _write_zip(tmp_path / "none.zip", members)
    with pytest.raises(ModelFileError, match="no 'policy.pth' in it"):
        load_policy(f"ppo:{path}", env)


@pytest.mark.parametrize("kind", ["empty", "truncated", "bit-flipped"])
def test_a_damaged_model_zip_is_refused(tmp_path: Path, env: SubSearchVectorEnv, kind: str) -> None:
    blob = CELL_MODEL.read_bytes()
    damaged = {
        "empty": b"",
        "truncated": blob[: len(blob) // 2],
        "bit-flipped": blob[:1000] + bytes([blob[1000] ^ 0x10]) + blob[1001:],
    }[kind]
    path = tmp_path / "damaged.zip"
    path.write_bytes(damaged)
    with pytest.raises(ModelFileError) as err:
        load_policy(f"ppo:{path}", env)
    assert "damaged.zip" in _one_line(str(err.value))


def test_evaluate_cli_refuses_a_crafted_model_in_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _crafted(tmp_path, policy_class=_pickled(_Touch(tmp_path / "pwned")))
    argv = ["evaluate", "--policy", f"ppo:{path}", "--episodes", "1", "--no-progress"]
    assert main([*argv, "--cloud-particles", "2000", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err.strip()
    assert _one_line(err).startswith("subsearch evaluate: error:") and str(path) in err
    assert "not a plain reference" in err and not (tmp_path / "pwned").exists()


def test_help_says_model_zips_are_pickles(capsys: pytest.CaptureFixture[str]) -> None:
    for command in ("train", "evaluate"):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        text = " ".join(capsys.readouterr().out.split())
        assert "are pickles" in text and "trust" in text, command
    assert "weights-only" in text and "Still trusted" in text


def test_weights_only_predictions_are_ppo_loads_bit_for_bit(env: SubSearchVectorEnv) -> None:
    """The shipped models: cell actions, waypoints, and the fleet's shared policy."""
    from stable_baselines3 import PPO

    from agents.cells import CellGeometry, CellPolicy
    from agents.policies import load_team
    from baselines.base import search_setup
    from subsearch_env.envs.multi_env import MultiSearchEnv

    obs, _ = env.reset(seed=[0, 1, 2, 3])
    for path in (CELL_MODEL, WAYPOINT_MODEL):
        ours, ref = load_policy(f"ppo:{path}", env), PPO.load(path, device="cpu")
        if isinstance(ref.policy, CellPolicy):
            ref.policy.bind(CellGeometry.of(search_setup(env)))
        assert type(ours.policy) is type(ref.policy)
        batch = obs
        for _ in range(20):  # along the policy's own track, a batch and single observations
            actions, _ = ours.predict(batch, deterministic=True)
            np.testing.assert_array_equal(actions, ref.predict(batch, deterministic=True)[0])
            single = ours.predict(batch[1], deterministic=True)[0]
            np.testing.assert_array_equal(single, ref.predict(batch[1], deterministic=True)[0])
            batch, *_ = env.step(actions)
    fleet = MultiSearchEnv("ionian", ("rov", "auv", "sonar"), 2, **FAST_ENV)
    team, ref = load_team(f"ppo:{FLEET_MODEL}", fleet), PPO.load(FLEET_MODEL, device="cpu")
    seen = []
    for seed in range(3):
        observations, _ = fleet.reset(seed=seed)
        seen += list(observations.values())
    batch = np.stack(seen)
    model = next(iter(team.values()))
    np.testing.assert_array_equal(
        model.predict(batch, deterministic=True)[0], ref.predict(batch, deterministic=True)[0]
    )


def test_class_reference_reading_runs_nothing() -> None:
    """The policy class is read from the pickle's opcodes; a reduce is not a reference."""
    layout = model_layout(CELL_MODEL.read_bytes(), "shipped")
    assert layout.policy_class == "CellPolicy" and layout.num_timesteps == 2_000_128
    assert layout.policy_kwargs["net_arch"] == [128, 128]
    ops = [op.name for op, _, _ in pickletools.genops(pickle.dumps(_Touch(Path("x"))))]
    assert "REDUCE" in ops


# --- resume: only checkpoints the run wrote, fitting its config --------------------------------


def _tiny_run(tmp_path: Path, checkpoint: Path = CELL_MODEL, steps: int = 2_000_128) -> Path:
    """A run directory by hand: the shipped config, one checkpoint recorded as the run's."""
    out = tmp_path / "run"
    (out / "checkpoints").mkdir(parents=True)
    config = to_mapping(load_train_config())
    config["ppo"]["total_timesteps"] = 5_000_000
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    target = out / "checkpoints" / f"ppo_{steps}_steps.zip"
    target.write_bytes(checkpoint.read_bytes())
    (out / "meta.json").write_text(json.dumps({"segments": []}))
    record_checkpoint(out / "meta.json", target.name, sha256_hex(target.read_bytes()), [])
    return out


def _resume_error(out: Path, total: int = 5_000_000) -> str:
    config = load_train_config(out / "config.yaml")
    config = config.replace(ppo=config.ppo.replace(total_timesteps=total))
    with pytest.raises(ConfigError) as err:
        train(config, out, resume=True, progress=False)
    return _one_line(str(err.value))


def test_resume_refuses_a_checkpoint_the_run_did_not_write(tmp_path: Path) -> None:
    out = _tiny_run(tmp_path)
    planted = out / "checkpoints" / "ppo_3000000_steps.zip"  # newer than the run's own
    planted.write_bytes(CELL_MODEL.read_bytes())
    message = _resume_error(out)
    assert str(planted) in message and "not a checkpoint this run wrote" in message
    assert "pickles" in message


@pytest.mark.parametrize("kind", ["empty", "truncated", "bit-flipped"])
def test_resume_refuses_a_damaged_checkpoint(tmp_path: Path, kind: str) -> None:
    out = _tiny_run(tmp_path)
    (checkpoint,) = (out / "checkpoints").iterdir()
    blob = checkpoint.read_bytes()
    checkpoint.write_bytes(
        {
            "empty": b"",
            "truncated": blob[:-100],
            "bit-flipped": blob[:5000] + bytes([blob[5000] ^ 1]) + blob[5001:],
        }[kind]
    )
    message = _resume_error(out)
    assert str(checkpoint) in message and "sha256 is not the one this run recorded" in message


def test_resume_refuses_a_checkpoint_past_the_requested_total(tmp_path: Path) -> None:
    message = _resume_error(_tiny_run(tmp_path), total=1_000_000)
    assert "ppo_2000128_steps.zip: holds 2,000,128 steps" in message
    assert "more than ppo.total_timesteps = 1,000,000" in message


def test_resume_refuses_a_checkpoint_of_another_architecture(tmp_path: Path) -> None:
    kwargs = json.loads(_members(CELL_MODEL)["data"])["policy_kwargs"]
    other = _crafted(tmp_path, policy_kwargs={**kwargs, "net_arch": [64, 64]})
    message = _resume_error(_tiny_run(tmp_path, other))
    assert "its net_arch is [64, 64], but the run's ppo.net_arch = (128, 128)" in message
    waypoints = _resume_error(_tiny_run(tmp_path / "w", WAYPOINT_MODEL))
    assert "its policy is 'WaypointPolicy', but the run's ppo.actions = 'cell'" in waypoints


@pytest.mark.parametrize("text", ["{not json", '{"segments": 3}', '{"checkpoints": [1]}', "\xff"])
def test_resume_with_a_corrupt_meta_json_is_one_line(tmp_path: Path, text: str) -> None:
    out = _tiny_run(tmp_path)
    (out / "meta.json").write_bytes(text.encode("latin-1"))
    message = _resume_error(out)
    assert str(out / "meta.json") in message and "corrupt run record" in message


def test_train_cli_resume_errors_are_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = _tiny_run(tmp_path)
    planted = out / "checkpoints" / "ppo_4000000_steps.zip"
    planted.write_bytes(b"PK\x05\x06" + bytes(18))
    assert main(["train", "--out", str(out), "--resume", "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert _one_line(err).startswith("subsearch train: error:") and str(planted) in err


def test_checkpoint_records_follow_the_kept_checkpoints(tmp_path: Path) -> None:
    meta = tmp_path / "meta.json"
    meta.write_text(json.dumps({"segments": [], "version": "x"}))
    record_checkpoint(meta, "ppo_1_steps.zip", "a" * 64, [])
    record_checkpoint(meta, "ppo_2_steps.zip", "b" * 64, ["ppo_1_steps.zip"])
    record_checkpoint(meta, "ppo_3_steps.zip", "c" * 64, ["ppo_2_steps.zip"])
    saved = json.loads(meta.read_text())
    assert saved["checkpoints"] == {"ppo_2_steps.zip": "b" * 64, "ppo_3_steps.zip": "c" * 64}
    assert saved["version"] == "x"


# --- YAML that would quietly mean something else ---------------------------------------------


@pytest.mark.parametrize("text", ["", "\n\n", "# only a comment\n", "~\n"])
def test_an_empty_yaml_is_an_error_naming_the_file(tmp_path: Path, text: str) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text(text)
    for load in (load_yaml, load_scenario, load_train_config):
        with pytest.raises(ConfigError, match="empty file") as err:
            load(path)
        assert _one_line(str(err.value)).startswith(f"{path}: empty file")


@pytest.mark.parametrize(
    ("text", "key", "line", "first"),
    [
        ("ppo:\n  n_envs: 4\n  n_envs: 8\n", "n_envs", 3, 2),
        ("ppo:\n  n_envs: 4\ntrain: {}\nppo: {}\n", "ppo", 4, 1),
        ("a: {x: 1, x: 2}\n", "x", 1, 1),
        ("env:\n  config:\n    reward:\n      shaping_scale: 1\n      shaping_scale: 0\n",
         "shaping_scale", 5, 4),
    ],
)  # fmt: skip
def test_duplicate_yaml_keys_are_errors_naming_key_and_line(
    tmp_path: Path, text: str, key: str, line: int, first: int
) -> None:
    path = tmp_path / "dup.yaml"
    path.write_text(text)
    for load in (load_yaml, load_scenario, load_train_config):
        with pytest.raises(ConfigError) as err:
            load(path)
        message = _one_line(str(err.value))
        assert message.startswith(f"{path}: line {line}: duplicate key {key!r}"), message
        assert f"first at line {first}" in message


def test_yaml_merge_keys_may_still_be_overridden(tmp_path: Path) -> None:
    path = tmp_path / "merge.yaml"
    path.write_text("base: &b {x: 1, y: 2}\nz:\n  <<: *b\n  x: 5\n")
    assert load_yaml(path) == {"base": {"x": 1, "y": 2}, "z": {"x": 5, "y": 2}}


def test_train_cli_refuses_an_empty_config(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "empty.yaml"
    path.write_text("")
    assert main(["train", "--config", str(path), "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err.strip()
    assert _one_line(err) == f"subsearch train: error: {path}: empty file: a config must set " + (
        "its fields (no YAML in it)"
    )
    assert not (tmp_path / "run").exists()


# --- reports that reproduce ---------------------------------------------------------------


def _random_outcomes(num_envs: int, seeds: list[int]) -> tuple[np.ndarray, ...]:
    env = SubSearchVectorEnv(num_envs, decision_interval_s=600.0, **FAST_ENV)  # few steps
    o = run_episodes(env, make_policy("random", env), seeds)
    return o.found, o.time_s, o.cost_usd, o.pos, o.episode_return


def test_the_random_walk_depends_on_the_episode_alone() -> None:
    """The same episodes whatever the batch width, and episode s alike in any run holding it."""
    seeds = list(range(5))
    reference = _random_outcomes(5, seeds)
    for a, b in zip(reference, _random_outcomes(2, seeds), strict=True):
        np.testing.assert_array_equal(a, b)
    later = _random_outcomes(2, [3, 4])
    for a, b in zip(reference, later, strict=True):
        np.testing.assert_array_equal(a[3:], b)


def test_the_recorded_command_reruns_to_the_same_results(tmp_path: Path) -> None:
    first, second = tmp_path / "a", tmp_path / "b"
    argv = ["evaluate", "--policy", "random", "--episodes", "2", "--seed", "4", "--num-envs", "2"]
    argv += ["--cloud-particles", "2000", "--bootstrap", "150", "--no-progress"]
    assert main([*argv, "--out", str(first)]) == 0
    report = json.loads((first / "results.json").read_text())
    command = report["command"]
    for flag in ("--num-envs 2", "--cloud-particles 2000", "--bootstrap 150", "--device rov"):
        assert flag in command, flag
    words = shlex.split(command)
    assert words[:2] == ["subsearch", "evaluate"]
    assert main([*words[1:], "--no-progress", "--out", str(second)]) == 0
    rerun = json.loads((second / "results.json").read_text())

    def strip(x: Any) -> Any:
        if isinstance(x, dict):
            return {k: strip(v) for k, v in x.items() if k != "wall_s"}
        return [strip(v) for v in x] if isinstance(x, list) else x

    assert strip(rerun) == strip(report)
    assert command in (first / "summary.md").read_text()


def test_the_command_names_every_setting_that_changes_results() -> None:
    config = EvaluationConfig(
        policies=("greedy",), num_envs=7, bootstrap_resamples=300,
        env={"cloud_particles": 3000, "device": "auv", "cloud_seed": 5},
    )  # fmt: skip
    assert config.command == (
        "subsearch evaluate --policy greedy --scenario ionian --device auv --episodes 500 "
        "--seed 0 --num-envs 7 --bootstrap 300 --cloud-particles 3000"
        "  # and env settings no flag sets: cloud_seed=5"
    )
    fleet = FleetEvaluationConfig(
        policies=("circular_rings",), devices=("rov", "auv"), bootstrap_resamples=400,
        env={"cloud_particles": 2500},
    )  # fmt: skip
    assert "--bootstrap 400" in fleet.command and "--cloud-particles 2500" in fleet.command
    assert "--devices rov,auv --targets 1" in fleet.command and "#" not in fleet.command


def test_load_weights_only_names_the_file_it_cannot_read(
    tmp_path: Path, env: SubSearchVectorEnv
) -> None:
    missing = tmp_path / "gone.zip"
    with pytest.raises(ModelFileError, match="gone.zip"):
        load_weights_only(missing, env.single_observation_space, env.single_action_space, {})
