"""The one evaluation path: every policy scored on the same episodes, against Stone's bound.

``evaluate(["circular", "greedy", "ppo:runs/ppo/model.zip"], episodes=500, seed=0, out=DIR)``
runs each policy on episodes seeded ``seed + k`` (k = 0 .. episodes - 1): the same targets and
the same detection draws for every policy (common random numbers), so differences between
policies are paired, episode by episode. Episodes run in batches through one
:class:`~subsearch_env.envs.SubSearchVectorEnv` (:func:`.runner.run_episodes`); a policy is
anything with SB3's ``predict``. The statistics are :mod:`.stats`', the files :mod:`.reports`'.

- time to find, in hours on the mission clock (the env's ``info["elapsed_s"]``: from the
  host ship starting to deploy the device, so deployment and transit count) at termination.
  An episode truncated without a find is censored: its time is only known to lie beyond the
  horizon T (the device's endurance or the crew's life support, whichever ends first).
  Reported: the mean over found episodes; the median, the first time by which half of all
  episodes are found (null when that never happens); and the restricted mean E[min(time, T)],
  unfound episodes counting T, which Stone's bound also bounds. All with 95 % percentile-
  bootstrap intervals (an interval's upper end is null where resamples never reach half).
- success rate (P(found)) by the horizon T and by 25, 50 and 75 % of it, or by the hours
  ``at_h`` (``--at 2,4,8``) and T; and P(t), the share of all episodes found by t, on the fixed
  grid :data:`TIME_GRID_H` (an empirical CDF; censored episodes never count), with pointwise
  95 % Wilson intervals.
- mean cost (USD, the env's ``info["cost_usd"]``) at the episode's end.
- efficiency = int_0^T P dt / int_0^T P* dt, P* Stone's bound for the same prior and device
  (:data:`~.reports.EFFICIENCY_NOTE`: P* bounds the expected P, so a sample's interval can
  pass 1).
- the paired difference against the circular search: the mean over episodes of the
  difference in restricted time (hours) and in success by T, with bootstrap intervals from
  resampling episodes (the same resamples for every policy). The circular search is always
  run as the reference.

Stone's bound (``subsearch_env.search.stone``): the prior is the cloud's histogram on the
belief grid; a definite-range sensor sweeps its swath 2 h tan(theta) with p_d per pass, an
inverse-cube one is bounded by the exponential law at its sweep width; speed is the cruise
speed. A cell can take effort only once the device can have reached it: after the deployment
and the straight run from the host ship until the sensor's reach first touches the cell (one
time for all cells, the nearest holding mass, for an inverse-cube sensor). No path looks
sooner. P* stops growing at T, when the device must stop.

results.json (``schema`` :data:`SCHEMA`): ``command``, ``config`` (an
:class:`EvaluationConfig`), ``scenario_name``, ``device``, ``horizon_h``, ``success_times_h``
(the times of ``success_rate`` by key, ``"3.23h"``: hours rounded to two decimals, the horizon
last), ``time_grid_h``, ``wall_s``; ``stone_bound``: ``pt``, ``mean_time_h`` (its lower bound
on the restricted mean), ``transit_h``, ``success_rate``; ``analytic_circular``: ``pt`` (eq 15
on the grid, the probability spread evenly over the d_max circle),
``on_station_h``, ``d_max_m``, ``swath_width_m``, ``rings``, ``logistic_fit`` (eq 16 fitted to
the simulated circular P(t) while it searches: ``a_per_h``, ``b``, ``rmse``); ``policies``,
the reference first: ``episodes``, ``found``, ``wall_s``, ``time_to_find_h`` (``mean``,
``median``, ``restricted_mean``), ``success_rate`` (by the keys of ``success_times_h``),
``mean_cost_usd``, ``efficiency``, ``pt``, ``pt_ci95`` ([low, high]) and
``paired_vs_circular`` (``restricted_mean_time_h``, ``success_rate_horizon``). Every statistic is
``{"value": x, "ci95": [low, high]}``, null where it does not exist. A policy's key is its
:func:`~.policies.short_name`: the spec as given, a model by its file name (``ppo:model.zip``).
"""

from __future__ import annotations

import shlex
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from tqdm.auto import tqdm

from baselines import BASELINES, CircularSearch, Policy, fit_logistic
from baselines.base import search_setup
from subsearch_env.config import Config, ConfigError, bounded, to_mapping
from subsearch_env.envs import EnvConfig, SubSearchVectorEnv
from subsearch_env.envs.search_env import v1_config
from subsearch_env.search.stone import StoneBound

from .bounds import stone_reference
from .cloud_file import cloud_env, given_cloud
from .policies import (
    MODELS,
    check_model_spec,
    is_model,
    load_policy,
    load_team,
    policy_names,
    reads_traits,
    short_name,
)
from .reports import (
    FLEET_OUTPUT_FILES,
    FLEET_SCHEMA,
    HORIZON_FRACTIONS,
    OUTPUT_FILES,
    REFERENCE,
    SCHEMA,
    TIME_GRID_H,
    Columns,
    check_report_times,
    evaluation_report,
    prepare_output_dir,
    report_times_h,
    team_report,
    write_evaluation,
    write_fleet_evaluation,
)
from .runner import EpisodeOutcomes, run_episodes
from .stats import bootstrap, paired_difference
from .tracks import flown_tracks, write_tracks

__all__ = [
    "FLEET_OUTPUT_FILES",
    "FLEET_SCHEMA",
    "HORIZON_FRACTIONS",
    "OUTPUT_FILES",
    "REFERENCE",
    "SCHEMA",
    "TIME_GRID_H",
    "EpisodeOutcomes",
    "EvaluationConfig",
    "EvaluationResult",
    "FleetEvaluationConfig",
    "FleetEvaluationResult",
    "bootstrap",
    "evaluate",
    "evaluate_fleet",
    "load_policy",
    "load_team",
    "paired_difference",
    "run_episodes",
    "run_evaluation",
    "run_fleet_evaluation",
    "short_name",
    "stone_reference",
]


@dataclass(frozen=True)
class EvaluationConfig(Config):
    """What ``subsearch evaluate`` runs: policies, scenario, episodes and the env's config."""

    policies: tuple[str, ...]
    scenario: str = "ionian"  # a shipped scenario's name or a YAML path
    episodes: int = bounded(500, ge=1)
    seed: int = bounded(0, ge=0)
    num_envs: int = bounded(128, ge=1, le=4096)  # episodes stepped together
    bootstrap_resamples: int = bounded(2000, ge=100)
    env: EnvConfig = field(default_factory=EnvConfig)
    cloud: str | None = None  # a subsearch drift cloud.npz as the prior (.cloud_file)
    # hours P(found) is reported at (and at the horizon); () for 25/50/75 % of the horizon
    at_h: tuple[float, ...] = bounded((), gt=0.0, le=float(TIME_GRID_H[-1]))

    def validate(self) -> None:
        if not self.policies:
            raise ConfigError("policies: must name at least one policy")
        allowed = f"{', '.join(BASELINES)}, {MODELS}"
        for name in self.policies:
            if is_model(name):
                check_model_spec(name)
            elif name not in BASELINES:
                raise ConfigError(f"policy {name!r}: unknown policy (allowed: {allowed})")
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")
        policy_names(self.policies)  # two models of one file name: refused

    @property
    def run_order(self) -> tuple[str, ...]:
        """The policies to run: the reference first, then the others as given."""
        return (REFERENCE, *(p for p in self.policies if p != REFERENCE))

    @property
    def command(self) -> str:
        """The ``subsearch evaluate`` command line that reproduces this config's results."""
        return _command(
            ["--policy", ",".join(self.policies), "--scenario", self.scenario],
            ["--device", self.env.device, "--episodes", self.episodes, "--seed", self.seed],
            ["--num-envs", self.num_envs, "--bootstrap", self.bootstrap_resamples],
            ["--cloud", self.cloud] if self.cloud is not None else [],
            _at_flag(self.at_h),
            env=self.env,
        )


def _at_flag(at_h: tuple[float, ...]) -> list[str]:
    """``--at`` as given, or nothing for the default times."""
    return ["--at", ",".join(f"{h:g}" for h in at_h)] if at_h else []


def _command(*flags: list[Any], env: EnvConfig) -> str:
    """``subsearch evaluate`` with every flag that changes the results, the env's particle
    count included; env fields that no flag sets (the Python API's ``env_config``) and that
    differ from their defaults follow as a shell comment."""
    words = ["subsearch", "evaluate"] + [str(w) for group in flags for w in group]
    words += ["--cloud-particles", str(env.cloud_particles)]
    ours, defaults = to_mapping(env), to_mapping(EnvConfig())
    flagged = ("cloud_particles", "device")
    others = [f"{k}={ours[k]!r}" for k in ours if k not in flagged and ours[k] != defaults[k]]
    note = f"  # and env settings no flag sets: {', '.join(others)}" if others else ""
    return shlex.join(words) + note


@dataclass(frozen=True, eq=False)
class EvaluationResult:
    """Outcomes per policy, the reference curves and the report written as results.json."""

    config: EvaluationConfig
    outcomes: dict[str, EpisodeOutcomes]
    stone: StoneBound  # on TIME_GRID_H
    analytic_pt: NDArray[np.float64]  # eq 15's circular P(t) on TIME_GRID_H
    report: dict[str, Any]

    def write(self, out: str | Path) -> list[Path]:
        """Write :data:`OUTPUT_FILES` into ``out``; returns their paths."""
        return write_evaluation(self.report, out)


def run_evaluation(
    config: EvaluationConfig,
    out: str | Path | None = None,
    progress: bool = True,
    export_tracks: int = 0,
) -> EvaluationResult:
    """Run ``config``'s policies on its episodes; write the results into ``out`` if given, and
    with ``export_tracks`` = N the first N episodes' flown tracks (:mod:`.tracks`)."""
    started = time.perf_counter()
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    with given_cloud(config.scenario, config.cloud, config.env):
        env = SubSearchVectorEnv(
            min(config.num_envs, config.episodes), config.scenario, **to_mapping(config.env)
        )
    setup = search_setup(env)
    check_report_times(config.at_h, setup.horizon_s / 3600.0)
    circular = CircularSearch(setup)
    # every policy is loaded (and a bad model refused) before any episode runs
    policies: dict[str, Policy] = {REFERENCE: circular}
    envs = {REFERENCE: env}
    # a model reading the device's traits runs on SubSearch-v1, the same episodes seed for seed
    v1 = [n for n in config.run_order[1:] if reads_traits(n)]
    if v1:
        with given_cloud(config.scenario, config.cloud, config.env):
            env_v1 = SubSearchVectorEnv(
                min(config.num_envs, config.episodes), config.scenario,
                **v1_config(to_mapping(config.env)),
            )  # fmt: skip
    for n in config.run_order[1:]:
        envs[short_name(n)] = env_v1 if n in v1 else env
        # a random policy's draws follow each episode's seed alone (the runner announces them)
        policies[short_name(n)] = load_policy(n, envs[short_name(n)])
    seeds = [config.seed + k for k in range(config.episodes)]
    outcomes = {}
    for name, policy in policies.items():
        with tqdm(total=config.episodes, desc=name, unit="ep", disable=not progress) as bar:
            outcomes[name] = run_episodes(envs[name], policy, seeds, bar)
    if export_tracks and out is not None:
        first = seeds[:export_tracks]
        write_tracks({n: flown_tracks(envs[n], p, first) for n, p in policies.items()}, out)
    times_s = 3600.0 * TIME_GRID_H
    stone = stone_reference(setup, times_s)
    analytic_pt = circular.analytic_pt(times_s)
    # eq 16 fitted to the simulated circular search while it searches, S'/S from eq 15
    searching = (times_s >= circular.on_station_s) & (times_s <= setup.horizon_s)
    simulated_pt = Columns.of(outcomes[REFERENCE], setup.horizon_s).pt(TIME_GRID_H)
    logistic = fit_logistic(TIME_GRID_H[searching], analytic_pt[searching], simulated_pt[searching])
    wall_s = time.perf_counter() - started
    report = evaluation_report(
        config, outcomes, setup, stone, circular, analytic_pt, logistic, wall_s,
        env.engine.scenario.name,
    )  # fmt: skip
    result = EvaluationResult(config, outcomes, stone, analytic_pt, report)
    if out is not None:
        result.write(out)
    return result


def evaluate(
    policies: str | Sequence[str],
    *,
    scenario: str | Path = "ionian",
    episodes: int = 500,
    seed: int = 0,
    out: str | Path | None = None,
    num_envs: int = 128,
    bootstrap_resamples: int = 2000,
    progress: bool = True,
    cloud: str | Path | None = None,
    at_h: Sequence[float] = (),
    export_tracks: int = 0,
    **env_config: Any,
) -> EvaluationResult:
    """The Python face of ``subsearch evaluate``: policies as "a,b" or a list of names.

    ``at_h``: the hours P(found) is reported at besides the horizon (default: 25, 50 and 75 %
    of it).

    ``env_config`` holds :class:`~subsearch_env.envs.EnvConfig` fields (``device="auv"``,
    ``cloud_particles=2000``, ...). ``cloud``: a ``subsearch drift`` cloud.npz of the scenario,
    its particles and seed the env's (:mod:`.cloud_file`). ``export_tracks`` = N: the first N
    episodes' flown tracks of every policy into ``out``'s ``tracks.geojson`` (:mod:`.tracks`).
    """
    names = policies.split(",") if isinstance(policies, str) else list(policies)
    if cloud is not None:
        env_config = cloud_env(cloud, env_config)
    config = EvaluationConfig(
        policies=tuple(name.strip() for name in names),
        scenario=str(scenario),
        episodes=episodes,
        seed=seed,
        num_envs=num_envs,
        bootstrap_resamples=bootstrap_resamples,
        env=env_config,
        cloud=None if cloud is None else str(cloud),
        at_h=tuple(at_h),
    )
    return run_evaluation(config, out, progress, export_tracks)


# --- fleets: multi_search_v0 scored by team (``subsearch evaluate --devices ...``) -----------


@dataclass(frozen=True)
class FleetEvaluationConfig(Config):
    """What ``subsearch evaluate --devices ...`` runs: fleet policies on multi_search_v0."""

    policies: tuple[str, ...]
    devices: tuple[str, ...]
    n_targets: int = bounded(1, ge=1)
    scenario: str = "ionian"
    episodes: int = bounded(500, ge=1)
    seed: int = bounded(0, ge=0)
    bootstrap_resamples: int = bounded(2000, ge=100)
    env: EnvConfig = field(default_factory=EnvConfig)  # its device is unused: the fleet is devices
    at_h: tuple[float, ...] = bounded((), gt=0.0, le=float(TIME_GRID_H[-1]))  # as the above
    cloud: str | None = None  # a subsearch drift cloud.npz as the prior: one target only

    def validate(self) -> None:
        from baselines.multi import MULTI_BASELINES

        if self.cloud is not None and self.n_targets != 1:
            raise ConfigError(
                f"cloud = {self.cloud!r}: not with n_targets = {self.n_targets} (several "
                "targets drift together as a convoy, not as the file's one vehicle)"
            )
        if not self.devices:
            raise ConfigError("devices: must name at least one device, e.g. rov,auv,sonar")
        if not self.policies:
            raise ConfigError("policies: must name at least one fleet policy")
        allowed = f"{', '.join(MULTI_BASELINES)}, {MODELS}"
        for name in self.policies:
            if is_model(name):
                check_model_spec(name)
            elif name not in MULTI_BASELINES:
                raise ConfigError(f"policy {name!r}: unknown fleet policy (allowed: {allowed})")
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")
        policy_names(self.policies)  # two models of one file name: refused

    @property
    def command(self) -> str:
        """The ``subsearch evaluate`` command line that reproduces this config's results."""
        return _command(
            ["--policy", ",".join(self.policies), "--devices", ",".join(self.devices)],
            ["--targets", self.n_targets, "--scenario", self.scenario],
            ["--episodes", self.episodes, "--seed", self.seed],
            ["--bootstrap", self.bootstrap_resamples],
            _at_flag(self.at_h),
            ["--cloud", self.cloud] if self.cloud is not None else [],
            env=self.env,  # its device is unused: the fleet is devices
        )


@dataclass(frozen=True, eq=False)
class FleetEvaluationResult:
    """The team's outcomes per fleet policy and the report written as team_results.json."""

    config: FleetEvaluationConfig
    outcomes: dict[str, EpisodeOutcomes]  # the team's: an episode found = every target found
    report: dict[str, Any]

    def write(self, out: str | Path) -> list[Path]:
        """Write :data:`FLEET_OUTPUT_FILES` into ``out``; returns their paths."""
        return write_fleet_evaluation(self.report, out)


def run_fleet_evaluation(
    config: FleetEvaluationConfig,
    out: str | Path | None = None,
    progress: bool = True,
    export_tracks: int = 0,
) -> FleetEvaluationResult:
    """Run ``config``'s fleet policies on the same episodes (seeds ``seed + k``), every device
    acting each step (:func:`.runner.run_episodes`); write the results into ``out`` if given,
    and with ``export_tracks`` = N the first N episodes' flown tracks (:mod:`.tracks`).

    team_results.json (``schema`` :data:`FLEET_SCHEMA`): ``command``, ``config``, ``devices``,
    ``agents``, ``n_targets``, ``horizon_h``, ``success_times_h`` (as results.json's),
    ``time_grid_h``, ``wall_s``; ``policies``: per policy ``episodes``, ``wall_s``,
    ``all_found`` and ``first_find`` (each ``found``, ``rate``, ``mean_h`` over the episodes
    with that find, ``median_h`` over all episodes, null where fewer than half have it,
    ``success_rate`` by the keys of ``success_times_h``, ``pt`` on the grid and its Wilson
    ``pt_ci95``),
    ``mean_cost_usd`` and ``mean_team_return``; statistics as in results.json.
    """
    from subsearch_env.envs.multi_env import MultiSearchEnv

    started = time.perf_counter()
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    env_kwargs = {k: v for k, v in to_mapping(config.env).items() if k != "device"}
    with given_cloud(config.scenario, config.cloud, config.env):
        env = MultiSearchEnv(config.scenario, config.devices, config.n_targets, **env_kwargs)
    horizon_s = max(search_setup(env.engine, agent=a).horizon_s for a in range(env.engine.n_agents))
    check_report_times(config.at_h, horizon_s / 3600.0)
    times_h = report_times_h(horizon_s / 3600.0, config.at_h)
    # every team is built (and a bad model refused) before any episode runs
    teams = {short_name(name): load_team(name, env) for name in config.policies}
    seeds = [config.seed + k for k in range(config.episodes)]
    outcomes = {}
    for name, team in teams.items():
        with tqdm(total=config.episodes, desc=name, unit="ep", disable=not progress) as bar:
            outcomes[name] = run_episodes(env, team, seeds, bar)
    if export_tracks and out is not None:
        first = seeds[:export_tracks]
        write_tracks({n: flown_tracks(env, team, first) for n, team in teams.items()}, out)
    policies = {
        name: team_report(o, times_h, config.bootstrap_resamples, config.seed)
        for name, o in outcomes.items()
    }
    report = {
        "schema": FLEET_SCHEMA,
        "command": config.command,
        "config": to_mapping(config),
        "devices": list(config.devices),
        "agents": list(env.possible_agents),
        "n_targets": config.n_targets,
        "horizon_h": horizon_s / 3600.0,
        "success_times_h": times_h,
        "time_grid_h": TIME_GRID_H.tolist(),
        "wall_s": round(time.perf_counter() - started, 2),
        "policies": policies,
    }
    result = FleetEvaluationResult(config, outcomes, report)
    if out is not None:
        result.write(out)
    return result


def evaluate_fleet(
    policies: str | Sequence[str],
    *,
    devices: str | Sequence[str],
    n_targets: int = 1,
    scenario: str | Path = "ionian",
    episodes: int = 500,
    seed: int = 0,
    out: str | Path | None = None,
    bootstrap_resamples: int = 2000,
    progress: bool = True,
    at_h: Sequence[float] = (),
    cloud: str | Path | None = None,
    export_tracks: int = 0,
    **env_config: Any,
) -> FleetEvaluationResult:
    """The Python face of ``subsearch evaluate --devices``: :func:`evaluate`'s for fleets.

    ``policies`` and ``devices`` as "a,b" or lists; ``env_config`` holds
    :class:`~subsearch_env.envs.EnvConfig` fields other than ``device``. ``cloud`` (one target
    only) and ``export_tracks`` as in :func:`evaluate`.
    """

    def names(value: str | Sequence[str]) -> tuple[str, ...]:
        items = value.split(",") if isinstance(value, str) else list(value)
        return tuple(item.strip() for item in items if item.strip())

    if "device" in env_config:
        raise ConfigError("device: a fleet is named by devices, not device")
    if cloud is not None:
        env_config = cloud_env(cloud, env_config)
    config = FleetEvaluationConfig(
        policies=names(policies),
        devices=names(devices),
        n_targets=n_targets,
        scenario=str(scenario),
        episodes=episodes,
        seed=seed,
        bootstrap_resamples=bootstrap_resamples,
        env=env_config,
        at_h=tuple(at_h),
        cloud=None if cloud is None else str(cloud),
    )
    return run_fleet_evaluation(config, out, progress, export_tracks)
