"""Bad input through the command line: each a one-line error naming the option, file or field,
and exit status 2, never a traceback.

Seeds out of range, ``--out`` naming a file, damaged checkpoints and run records on
``train --resume``, configs that are not YAML, and a disk that fills up midway (every output
is written whole or not at all).
"""

from __future__ import annotations

import builtins
import errno
import io
import json
import os
import zipfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from agents.config import load_train_config
from agents.model_files import record_checkpoint, sha256_hex
from agents.train import train
from subsearch_cli import main
from subsearch_env.config import ConfigError, to_mapping

CELL_MODEL = Path(__file__).resolve().parents[1] / "agents" / "models" / "ppo_ionian_rov.zip"
# the cheapest run of each command that takes --seed and --out
FAST = {
    "drift": ["drift", "--particles", "50", "--trajectories", "2"],
    "evaluate": ["evaluate", "--policy", "random", "--episodes", "1", "--cloud-particles",
                 "2000", "--bootstrap", "100", "--num-envs", "1", "--no-progress"],
    "sensitivity": ["sensitivity", "--parameter", "current_speed", "--range", "-10%:+10%",
                    "--steps", "2", "--particles", "50"],
    "demo": ["demo", "--particles", "100", "--episodes", "1"],
    "train": ["train", "--no-progress"],
}  # fmt: skip
SEEDED = ("drift", "evaluate", "sensitivity", "demo", "scenario")  # scenario's --out: a file


def _error_line(capsys: pytest.CaptureFixture[str], command: str) -> str:
    """The one error line on stderr (after argparse's usage line, if any)."""
    lines = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    if lines and lines[0].startswith("usage:"):  # argparse: usage, then the error
        lines = [line for line in lines if not line.startswith((" ", "usage:"))]
    assert len(lines) == 1, lines
    assert lines[0].startswith(f"subsearch {command}: error: "), lines[0]
    return lines[0]


def _exit_status(argv: list[str]) -> int:
    try:
        return main(argv)
    except SystemExit as exc:  # argparse refuses an argument by exiting
        return int(exc.code)  # type: ignore[arg-type]


# --- --seed --------------------------------------------------------------------------------


@pytest.mark.parametrize("command", SEEDED)
def test_a_negative_seed_is_refused_with_its_range(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str
) -> None:
    argv = [*FAST.get(command, [command]), "--seed", "-1", "--out", str(tmp_path / "out")]
    assert _exit_status(argv) == 2
    assert _error_line(capsys, command).endswith(
        "argument --seed: -1: must be an integer in [0, 2**63 - 1]"
    )
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize(
    ("command", "seed", "expected"),
    [
        ("drift", "x", "argument --seed: 'x': must be an integer in [0, 2**63 - 1]"),
        ("evaluate", "9223372036854775808", "--seed: 9223372036854775808: must be an integer in"),
        ("sensitivity", "9" * 400, "--seed: 99999999999999999999... (400 characters): must be"),
        ("demo", "1.5", "argument --seed: '1.5': must be an integer in [0, 2**63 - 1]"),
        ("scenario", "-7", "argument --seed: -7: must be an integer in [0, 2**63 - 1]"),
    ],
)
def test_a_seed_that_is_no_seed_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str, seed: str, expected: str
) -> None:
    argv = [*FAST.get(command, [command]), "--seed", seed, "--out", str(tmp_path / "o")]
    assert _exit_status(argv) == 2
    assert expected in _error_line(capsys, command)


# --- --out naming a file --------------------------------------------------------------------


@pytest.mark.parametrize("command", list(FAST))
def test_out_naming_an_existing_file_is_refused_at_once(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str
) -> None:
    target = tmp_path / "results.txt"
    target.write_text("mine, keep it\n")
    assert _exit_status([*FAST[command], "--out", str(target)]) == 2
    assert _error_line(capsys, command).endswith(
        f"argument --out: output directory {str(target)!r} is a file, not a directory"
    )
    assert target.read_text() == "mine, keep it\n"


@pytest.mark.parametrize("command", ["drift", "train"])
def test_out_below_a_file_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], command: str
) -> None:
    target = tmp_path / "results.txt"
    target.write_text("")
    assert _exit_status([*FAST[command], "--out", str(target / "run")]) == 2
    assert f"{str(target)!r} is a file, so " in _error_line(capsys, command)


# --- configs that are not YAML, through the commands ------------------------------------------


@pytest.mark.parametrize(
    ("argv", "text", "expected"),
    [
        (["drift", "--scenario"], b"name: \xff\n", "not UTF-8 text (byte 0xff at offset 6)"),
        (["train", "--config"], b"ppo:\n  n_envs: " + b"9" * 400 + b"\n",
         "ppo.n_envs = 999999...999 (400 digits): must be an integer in [-2**63, 2**63 - 1]"),
        (["sensitivity", *FAST["sensitivity"][1:], "--scenario"],
         b"a: " + b"[" * 3000 + b"]" * 3000, "nested more than 32 levels deep"),
        (["evaluate", "--policy", "random", "--scenario"], b"1: x\nname: y\n",
         "1: a key must be a field name"),
    ],
)  # fmt: skip
def test_a_bad_yaml_through_a_command_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], argv: list[str], text: bytes,
    expected: str,
) -> None:  # fmt: skip
    path = tmp_path / "bad.yaml"
    path.write_bytes(text)
    assert main([*argv, str(path), "--out", str(tmp_path / "out")]) == 2
    line = _error_line(capsys, argv[0])
    assert str(path) in line and expected in line


# --- train --resume: damaged checkpoints and run records ---------------------------------------


def _tiny_run(tmp_path: Path) -> Path:
    """A run directory by hand: the shipped config, one checkpoint recorded as the run's."""
    out = tmp_path / "run"
    (out / "checkpoints").mkdir(parents=True)
    config = to_mapping(load_train_config())
    config["ppo"]["total_timesteps"] = 5_000_000
    (out / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    target = out / "checkpoints" / "ppo_2000128_steps.zip"
    target.write_bytes(CELL_MODEL.read_bytes())
    (out / "meta.json").write_text(json.dumps({"segments": []}))
    record_checkpoint(out / "meta.json", target.name, sha256_hex(target.read_bytes()), [])
    return out


def _resume_cli(out: Path, capsys: pytest.CaptureFixture[str]) -> str:
    assert main(["train", "--out", str(out), "--resume", "--no-progress"]) == 2
    return _error_line(capsys, "train")


def _flipped(blob: bytes, at: int) -> bytes:
    return blob[:at] + bytes([blob[at] ^ 0x40]) + blob[at + 1 :]


def _damaged(blob: bytes, kind: str) -> bytes:
    return {
        "empty": b"",
        "truncated": blob[: len(blob) // 3],
        "bit-flipped": _flipped(blob, 7000),  # in the data JSON
        "bit-flipped weights": _flipped(blob, 200_000),  # in policy.pth
        "bit-flipped optimizer": _flipped(blob, 1_000_000),  # in policy.optimizer.pth
    }[kind]


@pytest.mark.parametrize("kind", ["empty", "truncated", "bit-flipped"])
def test_resume_cli_refuses_a_damaged_checkpoint(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str
) -> None:
    out = _tiny_run(tmp_path)
    (checkpoint,) = (out / "checkpoints").iterdir()
    checkpoint.write_bytes(_damaged(checkpoint.read_bytes(), kind))
    line = _resume_cli(out, capsys)
    assert str(checkpoint) in line and "sha256 is not the one this run recorded" in line


@pytest.mark.parametrize(
    "kind", ["empty", "truncated", "bit-flipped", "bit-flipped weights", "bit-flipped optimizer"]
)
def test_resume_refuses_a_damaged_checkpoint_even_with_its_sha256_recorded(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], kind: str
) -> None:
    """meta.json edited to match: the zip is still read as data first, and refused."""
    out = _tiny_run(tmp_path)
    (checkpoint,) = (out / "checkpoints").iterdir()
    checkpoint.write_bytes(_damaged(checkpoint.read_bytes(), kind))
    record_checkpoint(out / "meta.json", checkpoint.name, sha256_hex(checkpoint.read_bytes()), [])
    line = _resume_cli(out, capsys)
    assert str(checkpoint) in line


@pytest.mark.parametrize(
    "text",
    [b"{not json", b'{"segments": 7}', b"\xff\xfe", b"[" * 100_000, b'{"checkpoints": "all"}'],
)
def test_resume_cli_with_a_corrupt_meta_json_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], text: bytes
) -> None:
    out = _tiny_run(tmp_path)
    (out / "meta.json").write_bytes(text)
    line = _resume_cli(out, capsys)
    assert str(out / "meta.json") in line and "corrupt run record" in line


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (b"[{\"timesteps\": 1", "corrupt evaluation history, not valid JSON"),
        (b"\xff", "corrupt evaluation history, not valid JSON"),
        (b"[" * 100_000 + b"]" * 100_000, "corrupt evaluation history, not valid JSON"),
        (b'{"timesteps": 5}', "corrupt evaluation history, not a list of evaluations"),
        (b'[{"mean_return": -3.0}]', "entry 0 needs timesteps (an integer >= 0) and mean_return"),
        (b'[{"timesteps": 5, "mean_return": -1}, {"timesteps": 9, "mean_return": null}]',
         "entry 1 needs timesteps"),
        (b'[{"timesteps": -1, "mean_return": 0.5}]', "entry 0 needs timesteps"),
        (b"[3]", "entry 0 needs timesteps"),
    ],
)  # fmt: skip
def test_resume_with_a_corrupt_eval_history_is_one_line(
    tmp_path: Path, text: bytes, expected: str
) -> None:
    out = _tiny_run(tmp_path)
    (out / "eval_history.json").write_bytes(text)
    config = load_train_config(out / "config.yaml")
    with pytest.raises(ConfigError) as err:
        train(config, out, resume=True, progress=False)
    message = str(err.value)
    assert "\n" not in message and message.startswith(f"{out / 'eval_history.json'}: ")
    assert expected in message


def test_resume_cli_with_a_corrupt_eval_history_is_one_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = _tiny_run(tmp_path)
    (out / "eval_history.json").write_text('[{"timesteps": 1000, "mean_return": NaN}]')
    line = _resume_cli(out, capsys)
    assert str(out / "eval_history.json") in line and "entry 0 needs" in line


# --- a full disk: one line, exit 2, no torn file -------------------------------------------------


class _FullDisk:
    """Files opened for writing under ``root`` share ``free`` bytes: the write that would pass
    them writes what fits, then fails with ENOSPC, as a full disk does."""

    def __init__(self, root: Path, free: int) -> None:
        self.root, self.free = root.resolve(), free
        self._open = builtins.open

    def open(self, file: Any, mode: str = "r", *args: Any, **kwargs: Any) -> Any:
        handle = self._open(file, mode, *args, **kwargs)
        if isinstance(file, (str, os.PathLike)) and any(c in mode for c in "wax+"):
            if Path(file).resolve().is_relative_to(self.root):
                return _Filling(handle, self, os.fspath(file))
        return handle


class _Filling:
    def __init__(self, handle: Any, disk: _FullDisk, name: str) -> None:
        self._handle, self._disk, self._name = handle, disk, name

    def write(self, data: Any) -> int:
        size = len(data) if isinstance(data, str) else memoryview(data).nbytes
        if size > self._disk.free:
            fits, self._disk.free = self._disk.free, 0
            part = data[:fits] if isinstance(data, str) else memoryview(data).cast("B")[:fits]
            self._handle.write(part)
            self._handle.flush()
            raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), self._name)
        self._disk.free -= size
        return self._handle.write(data)

    def __getattr__(self, name: str) -> Any:
        return getattr(self._handle, name)

    def __enter__(self) -> _Filling:
        return self

    def __exit__(self, *exc: object) -> None:
        self._handle.close()

    def __iter__(self) -> Any:
        return iter(self._handle)


def _full_disk(monkeypatch: pytest.MonkeyPatch, root: Path, free: int) -> None:
    disk = _FullDisk(root, free)
    monkeypatch.setattr(builtins, "open", disk.open)
    monkeypatch.setattr(io, "open", disk.open)


def _assert_nothing_torn(out: Path) -> None:
    """Every file in ``out`` whole: no temporary left, each output readable to its end."""
    if not out.exists():
        return
    names = sorted(p.name for p in out.iterdir() if p.is_file())
    assert not [n for n in names if ".tmp" in n], names
    for path in out.iterdir():
        if path.suffix == ".json":
            json.loads(path.read_text())
        elif path.suffix == ".npz":
            with np.load(path) as archive:
                assert "final_m" in archive.files
                archive["final_m"]  # decompresses to its end
        elif path.suffix == ".zip":
            assert zipfile.ZipFile(path).testzip() is None
        elif path.suffix == ".png":
            assert path.read_bytes().endswith(b"IEND\xaeB`\x82")
        elif path.suffix in (".yaml", ".md"):
            assert path.read_text().endswith("\n")


@pytest.mark.parametrize("free", [0, 6_000, 60_000])
def test_drift_on_a_full_disk(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
    free: int,
) -> None:  # fmt: skip
    out = tmp_path / "out"
    _full_disk(monkeypatch, tmp_path, free)
    assert main([*FAST["drift"], "--out", str(out)]) == 2
    line = _error_line(capsys, "drift")
    assert "No space left on device" in line and str(out) in line
    _assert_nothing_torn(out)


@pytest.mark.parametrize("command", ["train", "evaluate", "sensitivity"])
def test_a_full_disk_is_one_line_and_leaves_nothing_torn(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch,
    command: str,
) -> None:  # fmt: skip
    out = tmp_path / "out"
    _full_disk(monkeypatch, tmp_path, 100)
    assert main([*FAST[command], "--out", str(out)]) == 2
    line = _error_line(capsys, command)
    assert "No space left on device" in line and str(out) in line
    _assert_nothing_torn(out)
