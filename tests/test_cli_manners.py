"""The command line's manners: every option's help and default, a quiet end into a closed
pipe, and the one line a cold numba cache prints."""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

import pytest

from subsearch_cli import EXIT_BROKEN_PIPE, HelpFormatter, build_parser
from subsearch_env import warmup

ROOT = Path(__file__).resolve().parents[1]


def _subparsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    (sub,) = (a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def test_every_option_of_every_command_has_help_and_shows_its_default() -> None:
    formatter = HelpFormatter("subsearch")
    missing, no_default = [], []
    for name, parser in _subparsers().items():
        for action in parser._actions:
            if isinstance(action, argparse._HelpAction):
                continue
            flag = f"{name} {'/'.join(action.option_strings) or action.dest}"
            if not (action.help or "").strip():
                missing.append(flag)
            shown = formatter._get_help_string(action)
            if action.default not in (None, False) and not action.required:
                if "default" not in shown:
                    no_default.append(flag)
    assert not missing, f"options without help: {missing}"
    assert not no_default, f"options whose help hides their default: {no_default}"
    text = _subparsers()["evaluate"].format_help()
    assert "(default: 500)" in " ".join(text.split())  # --episodes
    assert "(default: None)" not in text and "(default: False)" not in text


def test_a_closed_pipe_ends_the_command_quietly() -> None:
    """`subsearch devices | head -0`: the reader is gone before the first write."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "subsearch_cli", "devices"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        cwd=ROOT,
    )
    proc.stdout.close()  # the reader goes away at once
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == EXIT_BROKEN_PIPE
    assert err.decode() == ""


def test_a_cold_cache_says_it_compiles_and_how_long(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    ran = []

    def slow_compile() -> None:
        time.sleep(0.3)
        ran.append(1)

    monkeypatch.setattr(warmup, "_run_kernels", slow_compile)
    monkeypatch.setattr(warmup, "_SAY_AFTER_S", 0.05)  # a compile outlasts a load
    monkeypatch.setattr(warmup, "_warmed", False)
    monkeypatch.setattr(warmup, "_cache_looks_stale", lambda kernels: True)
    assert warmup.compile_if_cold() is not None and ran == [1]
    err = capsys.readouterr().err
    assert err.count("\n") == 1
    assert err.startswith(f"compiling the kernels once ({warmup.COLD_COMPILE})... done in ")
    assert err.rstrip().endswith(" s")
    assert warmup.compile_if_cold() is None and ran == [1]  # once per process
    monkeypatch.setattr(warmup, "_warmed", False)
    monkeypatch.setattr(warmup, "_cache_looks_stale", lambda kernels: False)
    assert warmup.compile_if_cold() is None and ran == [1]
    assert capsys.readouterr().err == ""


def test_a_stale_guess_that_loads_at_once_says_nothing(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    monkeypatch.setattr(warmup, "_run_kernels", lambda: None)
    monkeypatch.setattr(warmup, "_warmed", False)
    monkeypatch.setattr(warmup, "_cache_looks_stale", lambda kernels: True)
    assert warmup.compile_if_cold() is None
    assert capsys.readouterr().err == ""
