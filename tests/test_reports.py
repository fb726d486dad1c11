"""The evaluation's reports: P(found) at times within the horizon, the efficiency's note,
pt.png's artists, shipped models by short name and the model/env mismatch line."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from agents.evaluation import TIME_GRID_H, evaluate, load_policy
from agents.policies import MODELS_DIR, model_path, shipped_models, short_name
from agents.reports import EFFICIENCY_NOTE, hours_label, pt_figure, report_times_h
from subsearch_cli import evaluate as evaluate_cli
from subsearch_env import ConfigError
from subsearch_env.envs import SubSearchVectorEnv

FAST = {"cloud_particles": 2000, "bootstrap_resamples": 200, "progress": False}


def test_report_times_are_shares_of_the_horizon_or_the_hours_named() -> None:
    assert report_times_h(12.9) == pytest.approx(
        {"3.23h": 3.225, "6.45h": 6.45, "9.68h": 9.675, "12.9h": 12.9}
    )
    # named hours, sorted, then the horizon; one at the horizon is the horizon's
    assert report_times_h(10.0, (8.0, 2.0, 4.0, 10.0)) == {"2h": 2, "4h": 4, "8h": 8, "10h": 10}
    assert hours_label(2.0) == "2h" and hours_label(3.14159) == "3.14h"


def test_evaluate_at_named_hours_and_its_refusals(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fast = ["--cloud-particles", "2000", "--bootstrap", "100", "--no-progress"]
    args = ["--policy", "greedy", "--episodes", "1", "--num-envs", "1", "--at", "1,2.5"]
    code = evaluate_cli.run(_parse([*args, "--out", str(tmp_path), *fast]))
    assert code == 0
    printed = capsys.readouterr().out
    data = json.loads((tmp_path / "results.json").read_text())
    horizon = hours_label(data["horizon_h"])
    assert list(data["success_times_h"]) == ["1h", "2.5h", horizon]
    assert data["config"]["at_h"] == [1.0, 2.5] and "--at 1,2.5" in data["command"]
    for p in data["policies"].values():
        assert list(p["success_rate"]) == ["1h", "2.5h", horizon]
    assert f"| P(1 h) | P(2.5 h) | P(T = {data['horizon_h']:.3g} h) |" in printed
    assert EFFICIENCY_NOTE in printed and "whole d_max circle" in printed
    # bad hours: one line each, before any episode runs
    for bad in ("0", "-1", "2,x", "nan"):
        with pytest.raises(SystemExit):
            _parse([*args[:-1], bad])
        err = capsys.readouterr().err
        assert "argument --at:" in err and "hours must be numbers > 0" in err
    with pytest.raises(ConfigError, match=r"at = 70 h: past the episodes' horizon of"):
        evaluate("greedy", episodes=1, at_h=(1.0, 70.0), **FAST)
    with pytest.raises(ConfigError, match=r"at_h = \(100.0,\): must be <= 72"):
        evaluate("greedy", episodes=1, at_h=(100.0,), **FAST)


def _parse(argv: list[str]):  # noqa: ANN202 - an argparse Namespace
    import argparse

    parser = argparse.ArgumentParser()
    evaluate_cli.add_arguments(parser)
    return parser.parse_args(argv)


def _report() -> dict:
    """A results.json of two policies, without running episodes (what plot_pt reads)."""
    n = TIME_GRID_H.size
    rise = np.clip((TIME_GRID_H - 1.0) / 10.0, 0.0, 1.0)
    policy = {
        "pt": (0.6 * rise).tolist(),
        "pt_ci95": [(0.5 * rise).tolist(), (0.7 * rise).tolist()],
    }
    return {
        "scenario_name": "ionian",
        "device": "rov",
        "horizon_h": 12.9,
        "config": {"scenario": "/some/where/ionian.yaml", "episodes": 6},
        "time_grid_h": TIME_GRID_H.tolist(),
        "policies": {"circular": policy, "ppo:runs/a/model.zip": policy},
        "stone_bound": {"pt": rise.tolist()},
        "analytic_circular": {"pt": np.zeros(n).tolist(), "on_station_h": 0.8},
    }


def test_pt_png_marks_the_horizon_and_on_station_and_notes_eq_15() -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = pt_figure(_report(), plt)
    try:
        (ax,) = fig.axes
        assert ax.get_title() == "ionian: rov, 6 episodes per policy"  # no path in it
        marks = {line.get_gid(): line.get_xdata() for line in ax.lines if line.get_gid()}
        assert list(marks["horizon"]) == [12.9, 12.9]
        assert list(marks["on_station"]) == [0.8, 0.8]
        texts = {t.get_gid(): t.get_text() for t in ax.texts}
        assert texts["horizon"] == "horizon T = 12.9 h"
        assert texts["on_station"] == "on station 0.8 h"
        notes = [t.get_text() for t in fig.texts if t.get_gid() == "analytic_note"]
        assert notes and "spreads the probability evenly over the whole d_max circle" in notes[0]
        legend = [t.get_text() for t in ax.get_legend().get_texts()]
        assert "ppo:model.zip" in legend and "Stone bound P*" in legend
        assert ax.get_xlim()[1] >= 12.9
    finally:
        plt.close(fig)


def test_shipped_models_by_short_name_from_any_directory(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.chdir(tmp_path)
    shipped = shipped_models()
    assert set(shipped) >= {"generalist", "generalist_fleet", "ionian_rov", "multi_fleet"}
    for short, path in shipped.items():
        assert path == MODELS_DIR / f"ppo_{short}.zip" and path.is_file()
        assert model_path(f"ppo:{short}") == path
    assert short_name("ppo:generalist") == "ppo:ppo_generalist.zip"
    assert short_name("ppo:runs/a/model.zip") == "ppo:model.zip"
    # a file of that name, where it is given, wins
    (tmp_path / "generalist").write_bytes(b"")
    assert model_path("ppo:generalist") == Path("generalist")
    env = SubSearchVectorEnv(1, cloud_particles=2000)
    with pytest.raises(FileNotFoundError, match=r"no such model file.*shipped models: generalist"):
        load_policy("ppo:nope", env)


def test_a_fleet_model_on_one_device_is_one_line_naming_devices() -> None:
    from subsearch_env.envs.search_env import v1_config

    env = SubSearchVectorEnv(1, cloud_particles=2000, **v1_config({}))
    with pytest.raises(ValueError) as err:
        load_policy("ppo:generalist_fleet", env)
    message = str(err.value)
    assert "\n" not in message
    assert "the model's observation space is Box(shape=(245,), dtype=float32)" in message
    assert "the env's Box(shape=(239,), dtype=float32)" in message
    assert message.endswith("a fleet model; evaluate it with --devices")
    with pytest.raises(ValueError, match=r"incompatible with this env") as err:
        load_policy("ppo:ionian_rov", env)  # one device's model, without traits: no hint
    assert "--devices" not in str(err.value) and "\n" not in str(err.value)
