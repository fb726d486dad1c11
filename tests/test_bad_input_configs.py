"""Bad configs a hostile user would write, and the env's constructors: each refused by one line
naming the file and the field, and what is allowed.

YAML that is not UTF-8, keys that are not names, integers of hundreds of digits, nesting deep
enough to overflow a recursive parser, malformed YAML; numpy's numbers where Python's belong;
an env whose episodes would need more memory than the machine has.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from agents.config import load_train_config
from subsearch_env import load_scenario
from subsearch_env.config import ConfigError, load_yaml
from subsearch_env.envs import MultiSearchVecEnvSB3, SubSearchVectorEnv
from subsearch_env.envs.types import EnvConfig
from subsearch_env.search.devices import load_devices

LOADERS: dict[str, Callable[[Path], Any]] = {
    "yaml": load_yaml,
    "scenario": load_scenario,
    "training": load_train_config,
    "devices": load_devices,
}
DIGITS_400 = "9" * 400
SHIPPED_DEVICES = (Path(__file__).parents[1] / "subsearch_env/configs/devices.yaml").read_text()
SHORT = 300  # a one-line error stays a line, whatever the value it quotes


def _one_line(message: str) -> str:
    assert "\n" not in message.strip(), message
    assert len(message) < SHORT + 200, message
    return message


def _refused(load: Callable[[Path], Any], path: Path) -> str:
    with pytest.raises(ConfigError) as err:
        load(path)
    message = _one_line(str(err.value))
    assert message.startswith(f"{path}: "), message
    return message


def _write(tmp_path: Path, data: str | bytes, name: str = "bad.yaml") -> Path:
    path = tmp_path / name
    path.write_bytes(data.encode() if isinstance(data, str) else data)
    return path


# --- bytes that are not UTF-8 text ---------------------------------------------------------


@pytest.mark.parametrize("loader", list(LOADERS))
def test_non_utf8_bytes_name_the_file_byte_and_offset(tmp_path: Path, loader: str) -> None:
    path = _write(tmp_path, b"name: caf\xe9\nsea: {}\n")
    message = _refused(LOADERS[loader], path)
    assert message == (
        f"{path}: not UTF-8 text (byte 0xe9 at offset 9); a config is a UTF-8 YAML file"
    )


def test_a_utf8_byte_order_mark_is_text(tmp_path: Path) -> None:
    assert load_yaml(_write(tmp_path, b"\xef\xbb\xbfname: x\n")) == {"name": "x"}


# --- keys that are not field names ------------------------------------------------------------


@pytest.mark.parametrize(
    ("loader", "text", "expected"),
    [
        ("scenario", "1: a\nname: x\n", "1: a key must be a field name, not the int 1"),
        ("training", "ppo:\n  n_envs: 4\n  2: x\n", "ppo.2: a key must be a field name"),
        ("training", "true: 1\nppo: {}\n", "True: a key must be a field name, not the bool"),
        ("scenario", "base: ionian\nsea:\n  wind:\n    3.5: 1\n    speed_10m_mps: 2\n",
         "sea.wind.3.5: a key must be a field name, not the float 3.5"),
        ("devices", "devices:\n  - name: rov\n    7: x\n", "devices[0].7: a key must be a field"),
    ],
)  # fmt: skip
def test_mixed_int_and_str_keys_name_the_key(
    tmp_path: Path, loader: str, text: str, expected: str
) -> None:
    message = _refused(LOADERS[loader], _write(tmp_path, text))
    assert expected in message and "(allowed: " in message


# --- numbers of hundreds of digits -----------------------------------------------------------


@pytest.mark.parametrize(
    ("loader", "text", "expected"),
    [
        ("training", f"ppo:\n  n_envs: {DIGITS_400}\n",
         "ppo.n_envs = 999999...999 (400 digits): must be an integer in [-2**63, 2**63 - 1]"),
        ("training", f"ppo:\n  seed: -{DIGITS_400}\n",
         "ppo.seed = -999999...999 (400 digits): must be an integer in [-2**63, 2**63 - 1]"),
        ("training", "train:\n  eval_episodes: 9223372036854775808\n",
         "train.eval_episodes = 9223372036854775808: must be an integer in [-2**63"),
        ("scenario", f"base: ionian\nsubmersible:\n  mass_kg: {DIGITS_400}\n",
         "submersible.mass_kg = 999999...999 (400 digits): must be finite (beyond a float's"),
        ("scenario", f"base: ionian\nloss:\n  last_known_depth_m: -{DIGITS_400}\n",
         "loss.last_known_depth_m = -999999...999 (400 digits): must be finite"),
        ("devices", SHIPPED_DEVICES.replace("speed_mps: 1.5 ", f"speed_mps: {DIGITS_400} "),
         "devices[0].cruise_speed_mps = 999999...999 (400 digits): must be finite"),
        ("scenario", f"base: ionian\nsubmersible:\n  mass_kg: {'9' * 5000}\n",
         "not valid YAML (Exceeds the limit (4300 digits) for integer string conversion"),
    ],
)  # fmt: skip
def test_a_400_digit_integer_is_one_short_line(
    tmp_path: Path, loader: str, text: str, expected: str
) -> None:
    message = _refused(LOADERS[loader], _write(tmp_path, text))
    assert expected in message and len(message) < SHORT + len(str(tmp_path)), message


# --- nesting deep enough to overflow a recursive parser ---------------------------------------


@pytest.mark.parametrize(
    ("kind", "text"),
    [
        ("flow lists, 5000 deep", "a: " + "[" * 5000 + "]" * 5000 + "\n"),
        ("flow lists, 40 deep", "a: " + "[" * 40 + "]" * 40 + "\n"),
        ("block mappings, 3000 deep",
         "".join("  " * i + f"k{i}:\n" for i in range(3000)) + "  " * 3000 + "x\n"),
        ("flow mappings, 2000 deep", "{a: " * 2000 + "1" + "}" * 2000 + "\n"),
    ],
)  # fmt: skip
def test_deep_nesting_is_refused_not_a_recursion_error(
    tmp_path: Path, kind: str, text: str
) -> None:
    path = _write(tmp_path, text)
    for load in (load_yaml, load_scenario, load_train_config):
        assert _refused(load, path) == (
            f"{path}: nested more than 32 levels deep; a config nests a few"
        ), kind


def test_an_alias_that_holds_itself_is_refused(tmp_path: Path) -> None:
    path = _write(tmp_path, "ppo: &x {n_envs: 4, self: *x}\n")
    for load in (load_yaml, load_train_config):
        assert "an alias makes a node hold itself; a config is a tree" in _refused(load, path)


def test_the_shipped_configs_nest_well_within_the_bound() -> None:
    load_train_config()
    load_scenario("ionian_random")


# --- malformed YAML: where and what, on one line ----------------------------------------------


@pytest.mark.parametrize(
    ("text", "expected"),
    [  # the words libyaml's and PyYAML's parsers share
        ("a: 1\n  b: 2\n", ("line 2, column 4: not valid YAML (", "mapping values are not")),
        ("a: [1, 2\n", ("not valid YAML (while parsing a flow sequence, ", "expected ',' or ']'")),
        ("a: \x00\n", ("position 3: not valid YAML (", "characters are not allowed)")),
        ("a:\n\t- 1\n", ("line 2, column 1: not valid YAML (while scanning for the next token",
                         "cannot start any token")),
        ("when: 2024-13-45\n", ("not valid YAML (month must be in 1..12)",)),
    ],
)  # fmt: skip
def test_malformed_yaml_is_one_line_with_its_place(
    tmp_path: Path, text: str, expected: tuple[str, ...]
) -> None:
    message = _refused(load_yaml, _write(tmp_path, text))
    assert all(part in message for part in expected), message


# --- numpy's numbers where Python's belong ----------------------------------------------------


def test_numpy_numbers_are_taken_losslessly() -> None:
    config = EnvConfig(
        cloud_seed=np.int64(3),
        cloud_particles=np.uint16(500),
        decision_interval_s=np.float32(150.5),
        life_support_h=np.int32(48),
    )
    assert config == EnvConfig(
        cloud_seed=3, cloud_particles=500, decision_interval_s=150.5, life_support_h=48.0
    )
    assert type(config.cloud_seed) is int and type(config.decision_interval_s) is float
    assert type(config.life_support_h) is float


@pytest.mark.parametrize(
    ("changes", "expected"),
    [
        ({"cloud_seed": np.bool_(True)}, "cloud_seed = np.True_: must be an integer"),
        ({"cloud_seed": True}, "cloud_seed = True: must be an integer"),
        ({"cloud_seed": np.float64(3.0)}, "cloud_seed = np.float64(3.0): must be an integer"),
        ({"decision_interval_s": np.bool_(False)}, "decision_interval_s = np.False_: must be a"),
        ({"decision_interval_s": np.float32("nan")}, "decision_interval_s = np.float32(nan): "
         "must be finite"),
        ({"life_support_h": np.float64("inf")}, "life_support_h = np.float64(inf): must be fin"),
        ({"cloud_seed": 2**63}, "cloud_seed = 9223372036854775808: must be an integer in [-2**63"),
        ({"cloud_seed": 10**5000}, "cloud_seed = an integer of about 5001 digits: must be an int"),
        ({"life_support_h": 10**400}, "life_support_h = 100000...000 (401 digits): must be fini"),
        ({"cloud_particles": np.int64(-5)}, "cloud_particles = -5: must be >= 100"),
        ({"device": np.float64(1.0)}, "device = np.float64(1.0): must be a string"),
    ],
)  # fmt: skip
def test_env_config_refuses_what_is_not_its_number(changes: dict, expected: str) -> None:
    with pytest.raises(ConfigError) as err:
        EnvConfig(**changes)
    assert _one_line(str(err.value)).startswith(expected), err.value


# --- an env whose episodes would need more memory than the machine has -------------------------


@pytest.mark.parametrize(
    ("make", "expected"),
    [
        (lambda: SubSearchVectorEnv(10**7, cloud_particles=2000),
         r"^num_envs = 10000000: episodes of a 40 x 30-cell belief \(belief\.cell_m = 100\) and "
         r"2000 particle weights each, \d+ GiB; at most [\d.]+ \wiB allowed: lower num_envs"),
        (lambda: SubSearchVectorEnv(100_000, cloud_particles=2000, belief={"cell_m": 5.0}),
         r"^num_envs = 100000: episodes of a 7\d\d x 5\d\d-cell belief \(belief\.cell_m = 5\)"),
        (lambda: MultiSearchVecEnvSB3(10**6, devices=("rov", "auv"), cloud_particles=2000),
         r"^num_envs = 1000000: episodes of a \d+ x \d+-cell belief .* GiB; at most"),
    ],
)  # fmt: skip
def test_the_engine_checks_its_memory_before_allocating(
    make: Callable[[], Any], expected: str
) -> None:
    with pytest.raises(ConfigError, match=expected) as err:
        make()
    _one_line(str(err.value))
