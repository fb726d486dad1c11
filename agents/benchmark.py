"""The benchmark: every policy on every scenario of a frozen suite, in worker processes.

``benchmark(suite="test", policies="circular,greedy,ppo:model.zip", episodes=20, out=DIR)``
runs, for each entry of the suite (:mod:`subsearch_env.envs.suites`), each policy on the same
episodes, seeded ``suite.episode_seed + k`` (k < episodes: the same targets and detection
draws for every policy, common random numbers, through :func:`.runner.run_episodes`), and
Stone's bound on the entry's restricted mean; :mod:`.leaderboard` turns them into the
leaderboard's statistics and files.

- A single-device entry is one :class:`~subsearch_env.envs.SubSearchVectorEnv` of its device
  (its episodes stepped together); its restricted time is min(time to find, T), T the device's
  horizon, and its bound Stone's (:func:`.bounds.stone_reference`).
- A fleet entry is a :class:`~subsearch_env.envs.multi_env.MultiSearchEnv` of its devices and
  lost submersibles, as ``subsearch evaluate --devices`` runs it; its restricted time is
  min(time to find every submersible, T), T the latest device's horizon. Its bound (no tight
  one is known for a fleet): before the first find every look is a miss, so a deterministic
  fleet's looks up to t are one fixed plan; the chance that they have found some one of the K
  targets by t is at most the sum over targets and devices of each device's chance of finding
  that target alone, and the targets' pooled prior gives P_all(t) <= P_first(t) <=
  min(1, K sum_a P*_a(t)), P*_a Stone's bound of device a on the pooled prior. Its integral
  over [0, T] (right end of each minute: P* only grows, so the sum stays a lower bound) bounds
  the restricted mean. It is loose (by up to K times the fleet's size early on): a fleet's
  ratio to it compares policies scenario by scenario, not with an optimum.

The reference of the paired statistics is ``greedy`` (fleets: ``circular_rings``, no fleet
greedy exists); it is run, first, whether or not the policies name it, as ``subsearch
evaluate`` runs the circular search. Policy names follow :func:`.policies.short_name`.

Scenarios run in ``workers`` spawned processes (:func:`.pool.map_in_order`: one task per
scenario, each worker on one torch and one numba thread), gathered in suite order: the results
do not depend on the number of workers. Every policy is checked in this process before any
scenario runs (a baseline's name, a model against the suite's spaces), and again by each
worker on its env.
"""

from __future__ import annotations

import os
import shlex
import subprocess
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm.auto import tqdm

from baselines import BASELINES
from subsearch_env.config import Config, ConfigError, bounded
from subsearch_env.envs import EnvConfig
from subsearch_env.envs.suites import Suite, SuiteEntry, load_suite
from subsearch_env.resources import check_threads

from .bounds import fleet_bound_s
from .entries import entry_bound_s, entry_env, found_every_target, restricted_h
from .leaderboard import (
    LEADERBOARD_FILES,
    SCHEMA,
    ScenarioRun,
    scenario_entry,
    suite_statistics,
    worse_scenarios,
)
from .leaderboard import write_leaderboard as _write
from .policies import (
    MODELS,
    PPO_PREFIX,
    check_model_spec,
    is_model,
    load_policy,
    load_team,
    model_path,
    policy_names,
    reads_traits,
)
from .pool import map_in_order

__all__ = [
    "BenchmarkConfig",
    "BenchmarkResult",
    "LEADERBOARD_FILES",
    "benchmark",
    "code_version",
    "fleet_bound_s",
    "reference_of",
    "run_benchmark",
    "usable_cores",
]



def usable_cores() -> int:
    """The cores this process may run on (its affinity), the default number of workers."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def reference_of(fleet: bool) -> str:
    """The policy the paired statistics compare against (module docstring)."""
    return "circular_rings" if fleet else "greedy"


@dataclass(frozen=True)
class BenchmarkConfig(Config):
    """What ``subsearch benchmark`` runs: policies on a suite's scenarios."""

    suite: str  # a shipped suite's name or a suite file's path
    policies: tuple[str, ...]
    episodes: int = bounded(20, ge=1)  # per scenario and policy
    workers: int = bounded(default_factory=usable_cores, ge=1)  # processes
    cloud_particles: int = bounded(20000, ge=100)
    bootstrap_resamples: int = bounded(2000, ge=100)

    def validate(self) -> None:
        check_threads("workers", self.workers)
        if not self.policies:
            raise ConfigError("policies: must name at least one policy")
        for name in self.policies:
            if is_model(name):
                check_model_spec(name)
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")
        policy_names(self.policies)  # two models of one file name: refused

    def run_order(self, fleet: bool) -> tuple[str, ...]:
        """The policies to run: the reference first, then the others as given."""
        reference = reference_of(fleet)
        return (reference, *(p for p in self.policies if p != reference))

    @property
    def command(self) -> str:
        """The ``subsearch benchmark`` command line that reproduces these results."""
        words = ["subsearch", "benchmark", "--suite", self.suite]
        words += ["--policy", ",".join(self.policies), "--episodes", str(self.episodes)]
        words += ["--cloud-particles", str(self.cloud_particles)]
        return shlex.join(words + ["--bootstrap", str(self.bootstrap_resamples)])


def _check_names(policies: Sequence[str], fleet: bool) -> None:
    from baselines.multi import MULTI_BASELINES

    known = MULTI_BASELINES if fleet else BASELINES
    kind = "fleet policy" if fleet else "policy"
    for name in policies:
        if not is_model(name) and name not in known:
            allowed = f"{', '.join(known)}, {MODELS}"
            raise ConfigError(f"policy {name!r}: unknown {kind} (allowed: {allowed})")


# --- one scenario: what a worker runs ---------------------------------------------------------


@dataclass(frozen=True)
class _Task:
    entry: SuiteEntry
    policies: tuple[str, ...]  # specs, the reference first
    seeds: tuple[int, ...]
    cloud_particles: int


def _run_task(task: _Task) -> ScenarioRun:
    """One scenario: its env, its bound and every policy's episodes (a worker's task)."""
    from subsearch_env.envs.generator import scenario_bank
    from subsearch_env.ocean import build_ocean

    from .runner import run_episodes

    instance = task.entry.instance
    fleet = instance.env.fleet
    timing: dict[str, Any] = {}
    started = time.perf_counter()
    build_ocean(instance.scenario)  # cached: the env and the drift reuse it
    timing["ocean"] = time.perf_counter() - started
    if not fleet or instance.env.n_targets == 1:  # a convoy's cloud is drawn by the env
        scenario_bank(instance.scenario, task.cloud_particles, EnvConfig().cloud_seed)
    timing["cloud"] = time.perf_counter() - started - timing["ocean"]
    mark = time.perf_counter()
    env = entry_env(instance, len(task.seeds), task.cloud_particles)
    timing["env"] = time.perf_counter() - mark
    mark = time.perf_counter()
    horizon_s, bound_s = entry_bound_s(env, fleet)
    timing["bound"] = time.perf_counter() - mark
    mark = time.perf_counter()
    load = load_team if fleet else load_policy
    names = policy_names(task.policies)
    envs = {spec: env for spec in task.policies}
    v1 = [spec for spec in task.policies if reads_traits(spec)]
    if v1:
        env_v1 = entry_env(instance, len(task.seeds), task.cloud_particles, traits=True)
        envs.update(dict.fromkeys(v1, env_v1))
    loaded = {names[spec]: (load(spec, envs[spec]), envs[spec]) for spec in task.policies}
    timing["load"] = time.perf_counter() - mark
    restricted, found, episodes_s = {}, {}, {}
    for name, (policy, policy_env) in loaded.items():
        outcome = run_episodes(policy_env, policy, task.seeds)
        restricted[name] = restricted_h(outcome, horizon_s, fleet)
        found[name] = found_every_target(outcome, fleet)
        episodes_s[name] = outcome.wall_s
    timing["episodes"] = episodes_s
    entry = task.entry
    return ScenarioRun(entry.id, entry.sea, bound_s / 3600.0, restricted, found, timing)


# --- the parent: check, dispatch, gather ------------------------------------------------------


def _check_models(suite: Suite, specs: Sequence[str]) -> None:
    """Load each model against the suite's spaces (one env of each fleet size, few particles)
    before any scenario runs: a wrong file fails now, in one line."""
    models = [spec for spec in specs if is_model(spec)]
    if not models:
        return
    for spec in models:
        if not spec.startswith(PPO_PREFIX):
            continue  # an RLlib checkpoint: its loader names what is missing
        path = model_path(spec)  # a file, or a shipped model's short name
        if not path.is_file():
            raise FileNotFoundError(f"policy {spec!r}: no such model file {str(path)!r}")
    by_size = {len(e.instance.env.devices): e for e in suite.entries}  # 0: single device
    for entry in by_size.values():
        load = load_team if suite.fleet else load_policy
        for spec in models:
            env = entry_env(entry.instance, 1, 500, reads_traits(spec))
            try:
                load(spec, env)
            except ValueError as exc:
                raise ConfigError(f"{exc} (on suite entry {entry.id})") from None


def code_version() -> str:
    """``git describe`` of the checkout this code runs from, else the package's version."""
    from importlib.metadata import PackageNotFoundError, version

    root = Path(__file__).resolve().parents[1]
    if (root / ".git").exists():  # a checkout (an installed copy has no history of its own)
        try:
            described = subprocess.run(
                ["git", "describe", "--always", "--dirty", "--tags"],
                cwd=root, capture_output=True, text=True, timeout=10, check=True,
            )  # fmt: skip
            return described.stdout.strip()
        except (OSError, subprocess.SubprocessError):
            pass  # no git to ask: the package's version
    try:
        return version("subsearch-env")
    except PackageNotFoundError:
        return "unknown"


@dataclass(frozen=True, eq=False)
class BenchmarkResult:
    """Every scenario's runs and the report written as leaderboard.json."""

    config: BenchmarkConfig
    suite: Suite
    runs: list[ScenarioRun]
    report: dict[str, Any]

    def write(self, out: str | Path) -> list[Path]:
        """Write :data:`LEADERBOARD_FILES` into ``out``; returns their paths."""
        return _write(self.report, out)


def run_benchmark(
    config: BenchmarkConfig, out: str | Path | None = None, progress: bool = True
) -> BenchmarkResult:
    """Run ``config``'s policies on its suite; write the leaderboard into ``out`` if given."""
    from .reports import prepare_output_dir

    started = time.perf_counter()
    suite = load_suite(config.suite)
    order = config.run_order(suite.fleet)
    _check_names(order, suite.fleet)
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    _check_models(suite, order)
    seeds = tuple(suite.episode_seed + k for k in range(config.episodes))
    tasks = [_Task(entry, order, seeds, config.cloud_particles) for entry in suite.entries]
    torch_threads = any(is_model(spec) for spec in order)
    workers = min(config.workers, len(tasks))
    with tqdm(total=len(tasks), desc=suite.name, unit="scenario", disable=not progress) as bar:
        runs = map_in_order(_run_task, tasks, workers, bar, torch_threads)
    reference = reference_of(suite.fleet)
    names = list(runs[0].restricted_h)
    statistics = suite_statistics(
        {name: np.stack([r.restricted_h[name] for r in runs]) for name in names},
        {name: np.stack([r.found[name] for r in runs]) for name in names},
        [r.bound_h for r in runs],
        reference,
        config.bootstrap_resamples,
        suite.episode_seed,
    )
    if "circular" in names:  # the floor: no scenario clearly slower than the paper's
        worse = worse_scenarios(
            {name: np.stack([r.restricted_h[name] for r in runs]) for name in names},
            [r.id for r in runs], "circular", 0.99, config.bootstrap_resamples,
            suite.episode_seed,
        )  # fmt: skip
        for name in names:
            statistics[name]["worse_than_circular_99"] = worse[name]
    report = {
        "schema": SCHEMA,
        "suite": suite.name,
        "suite_version": suite.version,
        "suite_sha256": suite.sha256,
        "fleet": suite.fleet,
        "episodes_per_scenario": config.episodes,
        "episode_seeds": [seeds[0], seeds[-1]],
        "cloud_particles": config.cloud_particles,
        "reference": reference,
        "code_version": code_version(),
        "command": config.command,
        "scenarios": [scenario_entry(r) for r in runs],
        "policies": statistics,
        "wall_s": round(time.perf_counter() - started, 2),
        "workers": workers,
        "timing_s": _timing_totals(runs),
    }
    result = BenchmarkResult(config, suite, runs, report)
    if out is not None:
        result.write(out)
    return result


def _timing_totals(runs: list[ScenarioRun]) -> dict[str, Any]:
    """Seconds by part summed over the scenarios (a worker's time, not the wall's)."""
    parts = ("ocean", "cloud", "env", "bound", "load")
    totals: dict[str, Any] = {p: round(sum(r.timing_s[p] for r in runs), 2) for p in parts}
    totals["episodes"] = {
        name: round(sum(r.timing_s["episodes"][name] for r in runs), 2)
        for name in runs[0].timing_s["episodes"]
    }
    return totals


def benchmark(
    policies: str | Sequence[str],
    *,
    suite: str | Path = "test",
    episodes: int = 20,
    out: str | Path | None = None,
    workers: int | None = None,
    cloud_particles: int = 20000,
    bootstrap_resamples: int = 2000,
    progress: bool = True,
) -> BenchmarkResult:
    """The Python face of ``subsearch benchmark``: policies as "a,b" or a list of specs."""
    names = policies.split(",") if isinstance(policies, str) else list(policies)
    config = BenchmarkConfig(
        suite=str(suite),
        policies=tuple(name.strip() for name in names if name.strip()),
        episodes=episodes,
        workers=usable_cores() if workers is None else workers,
        cloud_particles=cloud_particles,
        bootstrap_resamples=bootstrap_resamples,
    )
    return run_benchmark(config, out, progress)
