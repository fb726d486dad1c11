"""The benchmark and its leaderboard: statistics against a direct computation, the files' keys,
Stone's bound below every policy, the same results for any number of workers, fleet suites,
the one rule for policy names and the CLI's bad-input errors."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from agents.benchmark import LEADERBOARD_FILES, BenchmarkConfig, BenchmarkResult, benchmark
from agents.evaluation import EvaluationConfig
from agents.leaderboard import suite_statistics
from agents.policies import policy_names, short_name
from subsearch_cli import main
from subsearch_env import ConfigError
from subsearch_env.config import to_mapping
from subsearch_env.scenario import read_scenario

FAST = {"cloud_particles": 2000, "bootstrap_resamples": 200, "progress": False}
POLICIES = "circular,greedy,random"
EPISODES = 8
# the provenance that may differ between two runs of the same results
RUN_KEYS = ("wall_s", "workers", "timing_s", "command")


def _write_suite(path: Path, entries: list[tuple[str, dict]], fleet: bool = False) -> Path:
    suite = {
        "suite": path.stem,
        "version": 1,
        "fleet": fleet,
        "episode_seed": 7,
        "entries": [
            {
                "id": f"{path.stem}-{i:03d}",
                "seed": i,
                "tags": [sea],
                "scenario": to_mapping(read_scenario(sea)),
                "env": env,
            }
            for i, (sea, env) in enumerate(entries)
        ],
    }
    path.write_text(yaml.safe_dump(suite, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def suite_file(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("suite")
    return _write_suite(
        folder / "tiny.yaml", [("ionian", {"device": "rov"}), ("caribbean", {"device": "auv"})]
    )


@pytest.fixture(scope="module")
def leaderboard(suite_file: Path, tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path]:
    out = tmp_path_factory.mktemp("leaderboard")
    result = benchmark(POLICIES, suite=suite_file, episodes=EPISODES, workers=1, out=out, **FAST)
    return result, out


def test_statistics_agree_with_a_direct_computation() -> None:
    rng = np.random.default_rng(3)
    n_scenarios, n, resamples = 5, 4, 400
    bound = rng.uniform(1.0, 3.0, n_scenarios)
    restricted = {
        name: bound[:, None] * rng.uniform(1.0, 4.0, (n_scenarios, n))
        for name in ("greedy", "a", "b")
    }
    found = {name: rng.random((n_scenarios, n)) < 0.8 for name in restricted}
    table = suite_statistics(restricted, found, list(bound), "greedy", resamples, seed=11)
    # the cluster bootstrap by hand: scenarios drawn with replacement, 250 resamples at a time
    draw = np.random.default_rng(11)
    idx = np.concatenate(
        [draw.integers(0, n_scenarios, (min(250, resamples - d), n_scenarios)) for d in (0, 250)]
    )
    for name, r in restricted.items():
        means = r.mean(axis=1)
        entry = table[name]
        assert entry["geomean_ratio_to_bound"] == pytest.approx(
            np.prod(means / bound) ** (1.0 / n_scenarios)
        )
        assert entry["mean_restricted_h"] == pytest.approx(r.mean())
        assert entry["found_fraction"] == pytest.approx(found[name].sum() / found[name].size)
        wins = sum(means[s] < restricted["greedy"][s].mean() for s in range(n_scenarios))
        assert entry["wins_vs_greedy"] == wins
        difference = r - restricted["greedy"]  # paired: episode k of scenario s against itself
        paired = entry["paired_vs_greedy"]
        assert paired["value"] == pytest.approx(difference.mean())
        resampled = difference.mean(axis=1)[idx].mean(axis=1)
        low, high = np.quantile(resampled, [0.025, 0.975], method="inverted_cdf")
        assert paired["ci95"] == pytest.approx([low, high])
    assert table["greedy"]["wins_vs_greedy"] == 0
    assert table["greedy"]["paired_vs_greedy"] == {"value": 0.0, "ci95": [0.0, 0.0]}
    # a scenario without a bound: no ratio, the rest still there
    missing = suite_statistics(restricted, found, [None, *bound[1:]], "greedy", 100, 0)
    assert missing["a"]["geomean_ratio_to_bound"] is None
    assert missing["a"]["mean_restricted_h"] == table["a"]["mean_restricted_h"]


def _below_every_mean(bound_h: float, restricted_h: np.ndarray) -> bool:
    """Stone's bound holds for the expected restricted time: below a sample's mean, give or
    take three standard errors (a few episodes' mean may come out below it by chance)."""
    error_h = restricted_h.std(ddof=1) / np.sqrt(restricted_h.size)
    return 0.0 < bound_h < restricted_h.mean() + 3.0 * error_h


def test_leaderboard_files_and_keys(leaderboard: tuple[BenchmarkResult, Path]) -> None:
    result, out = leaderboard
    data = result.report
    assert sorted(p.name for p in out.iterdir()) == sorted(LEADERBOARD_FILES)
    assert json.loads((out / "leaderboard.json").read_text()) == data
    assert data["suite"] == "tiny" and data["suite_version"] == 1
    assert data["episodes_per_scenario"] == EPISODES and data["episode_seeds"] == [7, 14]
    assert len(data["suite_sha256"]) == 64 and data["code_version"]
    assert data["cloud_particles"] == 2000 and data["command"].startswith("subsearch benchmark")
    assert [s["id"] for s in data["scenarios"]] == ["tiny-000", "tiny-001"]
    assert [s["sea"] for s in data["scenarios"]] == ["ionian", "caribbean"]
    names = ["greedy", "circular", "random"]  # the reference first
    for scenario, run in zip(data["scenarios"], result.runs, strict=True):
        assert set(scenario) == {"id", "sea", "bound_h", "policies"}
        assert list(scenario["policies"]) == names
        for name, p in scenario["policies"].items():
            assert set(p) == {"restricted_mean_h", "found", "episodes", "restricted_h"}
            assert p["episodes"] == EPISODES and 0 <= p["found"] <= EPISODES
            np.testing.assert_allclose(p["restricted_h"], run.restricted_h[name], atol=1e-6)
            assert p["restricted_mean_h"] == run.restricted_h[name].mean()
            # Stone's bound holds for every policy, scenario by scenario
            assert _below_every_mean(scenario["bound_h"], run.restricted_h[name])
    for p in data["policies"].values():
        assert set(p) == {
            "geomean_ratio_to_bound",
            "mean_restricted_h",
            "found_fraction",
            "wins_vs_greedy",
            "paired_vs_greedy",
            "worse_than_circular_99",
        }
        assert set(p["worse_than_circular_99"]) <= {"tiny-000", "tiny-001"}
        assert p["geomean_ratio_to_bound"] > 1.0
        assert set(p["paired_vs_greedy"]) == {"value", "ci95"}
    assert data["policies"]["circular"]["worse_than_circular_99"] == []
    table = (out / "leaderboard.md").read_text()
    assert data["command"] in table and data["code_version"] in table
    rows = [line.split("|")[2].strip() for line in table.splitlines() if line.startswith("| ")]
    ratios = {name: data["policies"][name]["geomean_ratio_to_bound"] for name in names}
    assert rows[1:] == sorted(names, key=ratios.get)  # best first, after the header


def test_workers_do_not_change_the_results(
    leaderboard: tuple[BenchmarkResult, Path], suite_file: Path, tmp_path: Path, capsys
) -> None:
    single = dict(leaderboard[0].report)
    argv = ["benchmark", "--suite", str(suite_file), "--policy", POLICIES]
    argv += ["--episodes", str(EPISODES)]
    argv += ["--workers", "2", "--cloud-particles", "2000", "--bootstrap", "200"]
    assert main([*argv, "--out", str(tmp_path), "--no-progress"]) == 0
    assert "| rank | policy |" in capsys.readouterr().out
    pooled = json.loads((tmp_path / "leaderboard.json").read_text())
    assert pooled["workers"] == 2 and single["workers"] == 1
    assert pooled["command"] == single["command"]
    for key in RUN_KEYS:
        pooled.pop(key), single.pop(key)
    assert pooled == single


def test_fleet_suite(tmp_path: Path) -> None:
    path = _write_suite(
        tmp_path / "fleet.yaml", [("ionian", {"devices": ["rov", "sonar"], "n_targets": 2})], True
    )
    policies = "circular_rings,parallel_sweep_strips"
    result = benchmark(policies, suite=path, episodes=4, workers=1, out=tmp_path, **FAST)
    data = result.report
    assert data["fleet"] and data["reference"] == "circular_rings"
    (scenario,), (run,) = data["scenarios"], result.runs
    for name in scenario["policies"]:
        assert _below_every_mean(scenario["bound_h"], run.restricted_h[name])
    assert set(data["policies"]["parallel_sweep_strips"]) == {
        "geomean_ratio_to_bound",
        "mean_restricted_h",
        "found_fraction",
        "wins_vs_circular_rings",
        "paired_vs_circular_rings",
    }
    assert (tmp_path / "leaderboard.png").is_file()


def test_one_rule_for_policy_names(tmp_path: Path) -> None:
    assert short_name("ppo:runs/a/ppo_generalist.zip") == "ppo:ppo_generalist.zip"
    assert short_name("ppo:model.zip") == "ppo:model.zip" and short_name("greedy") == "greedy"
    assert policy_names(["greedy", "ppo:a/m.zip"]) == {
        "greedy": "greedy",
        "ppo:a/m.zip": "ppo:m.zip",
    }
    twins = ("ppo:a/model.zip", "ppo:b/model.zip")
    with pytest.raises(ConfigError, match="both would be reported as 'ppo:model.zip'"):
        EvaluationConfig(policies=twins)
    with pytest.raises(ConfigError, match="both would be reported as 'ppo:model.zip'"):
        BenchmarkConfig(suite="test", policies=("greedy", *twins), workers=1)


@pytest.mark.parametrize(
    ("flags", "message"),
    [
        (["--policy", "greedy,spiral"], "policy 'spiral': unknown policy"),
        (["--policy", "circular_rings"], "policy 'circular_rings': unknown policy"),
        (["--policy", "ppo:none.zip"], "no such model file"),
        (["--policy", "greedy", "--workers", "999"], "workers = 999: more than"),
        (["--policy", "greedy", "--suite", "nope"], "suite 'nope': unknown"),
        (["--policy", "greedy", "--suite", "train"], "suite 'train': is the generator"),
    ],
)
def test_bad_input_is_one_line(
    flags: list[str], message: str, suite_file: Path, tmp_path: Path, capsys
) -> None:
    argv = [
        "benchmark",
        "--suite",
        str(suite_file),
        *flags,
        "--no-progress",
        "--out",
        str(tmp_path),
    ]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert message in err and err.count("\n") == 1


def test_worse_scenarios_need_the_whole_paired_interval_above_zero() -> None:
    from agents.leaderboard import worse_scenarios

    rng = np.random.default_rng(0)
    circular = rng.uniform(1.0, 3.0, (3, 20))
    clearly_slower = circular + 1.0  # every episode an hour later
    mixed = circular + rng.normal(0.0, 1.0, (3, 20))  # no clear difference
    mixed[1] = circular[1] + 0.5
    worse = worse_scenarios(
        {"circular": circular, "slow": clearly_slower, "mixed": mixed}, ["s0", "s1", "s2"],
        "circular",
    )  # fmt: skip
    assert worse == {"circular": [], "slow": ["s0", "s1", "s2"], "mixed": ["s1"]}
