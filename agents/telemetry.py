"""The telemetry-interval study: what a report interval and a report's content cost a search.

``telemetry_study(scenario="ionian", intervals_s=(60, 300, ...), reports=(("position",),
("position", "depth", "heading")), episodes=200, out=DIR)`` maps each interval and report set
onto the scenario (:func:`subsearch_env.telemetry.apply_telemetry`: the interval becomes the
window the failure is drawn in, each report's error the spread it narrows), drifts its Monte
Carlo cloud (cached) and, on the same episodes for every cell (seeds ``seed + k``: common
random numbers), runs greedy, the planner and the shipped generalist through the benchmark's
path (:mod:`.entries`: the env, Stone's bound, the restricted time min(time to find, T)).
With ``suite="test", scenarios=K`` the cases are the suite's first K single-device entries,
each searched by its own device on the suite's episode seeds.

Per cell (interval x report set): the resting cloud's 95 % radius (about its mean position)
and the area of its 90 % containment region (the fewest belief-grid cells holding 90 % of the
prior: what the search must cover), Stone's bound on the restricted mean, and each policy's
restricted mean with a 95 % percentile-bootstrap interval; against the shortest interval of
the same report set and against the first report set at the same interval, the paired
difference (the same seeds: the same detection draws, a target drawn from each cell's own
cloud) in hours and in the devices' money (hours x the device's hourly cost, devices.yaml).
Over several cases the intervals resample cases (each keeping its episodes), as the
leaderboard's do. Cells run in ``workers`` spawned processes (:func:`.pool.map_in_order`).

A case whose any cell cannot be built (a long interval reaching land or the grid's edge, no
life support left to search) is left out of every cell and named in ``skipped``.
"""

from __future__ import annotations

import shlex
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm.auto import tqdm

from baselines import BASELINES
from subsearch_env.config import Config, ConfigError, bounded, to_mapping
from subsearch_env.envs import EnvConfig
from subsearch_env.envs.instances import Instance, InstanceEnv, read_instance
from subsearch_env.envs.suites import load_suite
from subsearch_env.resources import check_threads
from subsearch_env.search.devices import get_device
from subsearch_env.telemetry import TelemetryConfig, apply_telemetry

from .benchmark import code_version, usable_cores
from .entries import entry_bound_s, entry_env, found_every_target, restricted_h
from .policies import MODELS, check_model_spec, is_model, load_policy, policy_names, reads_traits
from .pool import map_in_order
from .stats import bootstrap, paired_difference

__all__ = [
    "DEFAULT_INTERVALS_S",
    "DEFAULT_POLICIES",
    "DEFAULT_REPORTS",
    "ERROR_FIELDS",
    "SCHEMA",
    "TelemetryStudyConfig",
    "cloud_spread",
    "run_telemetry_study",
    "telemetry_study",
]

SCHEMA = "subsearch-telemetry/1"
DEFAULT_INTERVALS_S = (60.0, 300.0, 900.0, 1800.0, 3600.0, 10800.0)
DEFAULT_REPORTS = (("position",), ("position", "depth", "heading"))
DEFAULT_POLICIES = ("greedy", "planner", "ppo:generalist")  # the shipped generalist, by name
# the report errors, as TelemetryConfig and the command line name them
ERROR_FIELDS = (
    "position_error_m", "depth_error_m", "heading_error_deg", "speed_error_mps",
    "current_speed_error_rel", "current_dir_error_deg",
)  # fmt: skip
CONTAINMENT = 0.9
RADIUS_QUANTILE = 0.95


@dataclass(frozen=True)
class TelemetryStudyConfig(Config):
    """What ``subsearch telemetry`` runs: every interval x report set on every case."""

    scenario: str = "ionian"  # a shipped scenario, a YAML or an instance file (unused w/ suite)
    suite: str | None = None  # a shipped single-device suite or a suite file
    scenarios: int = bounded(10, ge=1)  # the suite's first entries
    device: str | None = None  # the scenario's searcher (default: the instance file's, rov)
    intervals_s: tuple[float, ...] = bounded(DEFAULT_INTERVALS_S, gt=0.0)
    reports: tuple[tuple[str, ...], ...] = DEFAULT_REPORTS
    position_error_m: float = TelemetryConfig().position_error_m
    depth_error_m: float = TelemetryConfig().depth_error_m
    heading_error_deg: float = TelemetryConfig().heading_error_deg
    speed_error_mps: float = TelemetryConfig().speed_error_mps
    current_speed_error_rel: float = TelemetryConfig().current_speed_error_rel
    current_dir_error_deg: float = TelemetryConfig().current_dir_error_deg
    policies: tuple[str, ...] = DEFAULT_POLICIES
    episodes: int = bounded(200, ge=1)
    seed: int = bounded(0, ge=0)  # the scenario's first episode seed (a suite's: its own)
    workers: int = bounded(default_factory=usable_cores, ge=1)
    cloud_particles: int = bounded(20000, ge=100)
    bootstrap_resamples: int = bounded(2000, ge=100)

    def validate(self) -> None:
        check_threads("workers", self.workers)
        if not self.intervals_s:
            raise ConfigError("intervals_s: must give at least one interval")
        if len(set(self.intervals_s)) != len(self.intervals_s):
            raise ConfigError(f"intervals_s = {list(self.intervals_s)}: must not repeat")
        if not self.reports:
            raise ConfigError("reports: must give at least one report set")
        for reports in self.reports:
            self.telemetry(self.intervals_s[0], reports)  # an unknown name: one line
        if len(set(self.reports)) != len(self.reports):
            raise ConfigError(f"reports = {[list(r) for r in self.reports]}: must not repeat")
        if self.device is not None:
            get_device(self.device)
        if not self.policies:
            raise ConfigError("policies: must name at least one policy")
        for name in self.policies:
            if is_model(name):
                check_model_spec(name)
            elif name not in BASELINES:
                allowed = f"{', '.join(BASELINES)}, {MODELS}"
                raise ConfigError(f"policy {name!r}: unknown policy (allowed: {allowed})")
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")
        policy_names(self.policies)

    def telemetry(self, interval_s: float, reports: Sequence[str]) -> TelemetryConfig:
        """The telemetry of one cell."""
        errors = {name: getattr(self, name) for name in ERROR_FIELDS}
        return TelemetryConfig(report_interval_s=interval_s, reports=tuple(reports), **errors)

    @property
    def command(self) -> str:
        """The ``subsearch telemetry`` command line that reproduces these results."""
        words = ["subsearch", "telemetry"]
        if self.suite is not None:
            words += ["--suite", self.suite, "--scenarios", str(self.scenarios)]
        else:
            words += ["--scenario", self.scenario, "--seed", str(self.seed)]
            words += ["--device", self.device] if self.device is not None else []
        words += ["--intervals", ",".join(f"{s:g}" for s in self.intervals_s)]
        for reports in self.reports:
            words += ["--reports", ",".join(reports)]
        defaults = TelemetryStudyConfig()
        for name in ERROR_FIELDS:
            if getattr(self, name) != getattr(defaults, name):
                words += [f"--{name.replace('_', '-')}", f"{getattr(self, name):g}"]
        words += ["--policy", ",".join(self.policies), "--episodes", str(self.episodes)]
        words += ["--cloud-particles", str(self.cloud_particles)]
        return shlex.join(words + ["--bootstrap", str(self.bootstrap_resamples)])


def cloud_spread(
    cloud_xy: np.ndarray, prior: np.ndarray, cell_area_m2: float
) -> tuple[float, float]:
    """(the 95 % radius about the cloud's mean, m; the 90 % containment area, km^2): the
    radius holding 95 % of the particles, and the fewest grid cells of ``prior`` (the cloud's
    histogram) holding 90 % of its mass, the area a search must cover to have that chance."""
    distance_m = np.hypot(*(cloud_xy - cloud_xy.mean(axis=0)).T)
    radius_m = float(np.quantile(distance_m, RADIUS_QUANTILE))
    mass = np.sort(prior.ravel())[::-1]
    # a relative slack: nine cells of 0.1 sum to 0.8999..., and hold 90 %
    need = CONTAINMENT * mass.sum() * (1.0 - 1e-12)
    cells = int(np.searchsorted(np.cumsum(mass), need)) + 1
    return radius_m, cells * cell_area_m2 / 1e6


# --- one cell of one case: what a worker runs --------------------------------------------------


@dataclass(frozen=True)
class _Cell:
    case: int
    interval_s: float
    reports: tuple[str, ...]
    instance: Instance  # the case with the cell's telemetry applied
    policies: tuple[str, ...]
    seeds: tuple[int, ...]
    cloud_particles: int


def _run_cell(cell: _Cell) -> dict[str, Any]:
    """A cell's cloud, bound and every policy's episodes; ``{"error": ...}`` where the cell
    cannot be built (the case is then left out)."""
    from baselines.base import search_setup
    from subsearch_env.envs.generator import scenario_bank

    from .runner import run_episodes

    started = time.perf_counter()
    try:
        scenario_bank(cell.instance.scenario, cell.cloud_particles, EnvConfig().cloud_seed)
        env = entry_env(cell.instance, len(cell.seeds), cell.cloud_particles)
    except (ConfigError, ValueError) as exc:
        return {"error": str(exc)}
    setup = search_setup(env)
    radius_m, area_km2 = cloud_spread(setup.cloud_xy, setup.prior, setup.grid.cell_area_m2)
    horizon_s, bound_s = entry_bound_s(env, False)
    envs = {spec: env for spec in cell.policies}
    v1 = [spec for spec in cell.policies if reads_traits(spec)]
    if v1:
        env_v1 = entry_env(cell.instance, len(cell.seeds), cell.cloud_particles, traits=True)
        envs.update(dict.fromkeys(v1, env_v1))
    names = policy_names(cell.policies)
    restricted, found = {}, {}
    for spec in cell.policies:
        outcome = run_episodes(envs[spec], load_policy(spec, envs[spec]), cell.seeds)
        restricted[names[spec]] = restricted_h(outcome, horizon_s, False)
        found[names[spec]] = found_every_target(outcome, False)
    return {
        "radius_p95_m": radius_m,
        "containment90_km2": area_km2,
        "bound_h": bound_s / 3600.0,
        "horizon_h": horizon_s / 3600.0,
        "restricted_h": restricted,
        "found": found,
        "wall_s": time.perf_counter() - started,
    }


# --- the parent: cases, cells, statistics ------------------------------------------------------


@dataclass(frozen=True)
class _Case:
    id: str
    instance: Instance
    seeds: tuple[int, ...]


def _cases(config: TelemetryStudyConfig) -> list[_Case]:
    if config.suite is None:
        instance = read_instance(config.scenario)
        if config.device is not None:
            instance = Instance(instance.scenario, InstanceEnv(device=config.device))
        if instance.env.fleet:
            raise ConfigError(f"scenario {config.scenario!r}: a fleet instance; give one device")
        seeds = tuple(config.seed + k for k in range(config.episodes))
        return [_Case(instance.scenario.name, instance, seeds)]
    suite = load_suite(config.suite)
    if suite.fleet:
        raise ConfigError(f"suite {config.suite!r}: a fleet suite; the study takes one device")
    if config.scenarios > len(suite):
        raise ConfigError(
            f"scenarios = {config.scenarios}: must be <= the {len(suite)} entries of {suite.name}"
        )
    seeds = tuple(suite.episode_seed + k for k in range(config.episodes))
    return [_Case(e.id, e.instance, seeds) for e in suite.entries[: config.scenarios]]


def _check_models(config: TelemetryStudyConfig, case: _Case) -> None:
    """Each model loaded against the first case's spaces before any cell runs."""
    for spec in config.policies:
        if not is_model(spec):
            continue
        env = entry_env(case.instance, 1, 500, reads_traits(spec))
        load_policy(spec, env)


def _statistic(units: np.ndarray, resamples: int, seed: int) -> dict[str, Any]:
    """The mean of the units (episodes, or cases' means) and its bootstrap interval."""
    return bootstrap(lambda idx: units[idx].mean(axis=1), units.size, resamples, seed)


def _units(per_case: list[np.ndarray]) -> np.ndarray:
    """One case: its episodes; several: each case's mean (resampled whole)."""
    if len(per_case) == 1:
        return np.asarray(per_case[0], dtype=np.float64)
    return np.array([np.mean(v) for v in per_case])


def _rows(
    config: TelemetryStudyConfig, cases: list[_Case], results: dict[tuple, dict[str, Any]]
) -> list[dict[str, Any]]:
    names = list(policy_names(config.policies).values())
    hourly = [get_device(case.instance.env.device).hourly_cost_usd for case in cases]
    resamples, seed = config.bootstrap_resamples, cases[0].seeds[0]

    def series(interval_s: float, reports: tuple[str, ...], name: str, usd: bool) -> list:
        return [
            results[c, interval_s, reports]["restricted_h"][name] * (hourly[c] if usd else 1.0)
            for c in range(len(cases))
        ]

    rows = []
    first = config.reports[0]
    shortest = min(config.intervals_s)
    for reports in config.reports:
        for interval_s in config.intervals_s:
            cell = [results[c, interval_s, reports] for c in range(len(cases))]
            row: dict[str, Any] = {
                "interval_s": interval_s,
                "reports": list(reports),
                "label": "+".join(reports),
                "radius_p95_m": float(np.mean([r["radius_p95_m"] for r in cell])),
                "containment90_km2": float(np.mean([r["containment90_km2"] for r in cell])),
                "bound_h": float(np.mean([r["bound_h"] for r in cell])),
                "horizon_h": float(np.mean([r["horizon_h"] for r in cell])),
                "restricted_mean_h": {},
                "found_fraction": {},
                "vs_shortest_interval_h": {},
                "vs_shortest_interval_usd": {},
                "vs_first_reports_h": {},
            }
            for name in names:
                units = _units(series(interval_s, reports, name, False))
                row["restricted_mean_h"][name] = _statistic(units, resamples, seed)
                row["found_fraction"][name] = float(
                    np.mean(np.concatenate([r["found"][name] for r in cell]))
                )
                for key, other, usd in (
                    ("vs_shortest_interval_h", (shortest, reports), False),
                    ("vs_shortest_interval_usd", (shortest, reports), True),
                    ("vs_first_reports_h", (interval_s, first), False),
                ):
                    ours = _units(series(interval_s, reports, name, usd))
                    theirs = _units(series(*other, name, usd))
                    row[key][name] = paired_difference(ours, theirs, resamples, seed)
            rows.append(row)
    return rows


@dataclass(frozen=True, eq=False)
class TelemetryStudyResult:
    config: TelemetryStudyConfig
    report: dict[str, Any]

    def write(self, out: str | Path) -> list[Path]:
        from .telemetry_report import write_telemetry

        return write_telemetry(self.report, out)


def run_telemetry_study(
    config: TelemetryStudyConfig, out: str | Path | None = None, progress: bool = True
) -> TelemetryStudyResult:
    """Run the study (module docstring); write telemetry.json, .md and .png into ``out``."""
    from .reports import prepare_output_dir

    started = time.perf_counter()
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    cases = _cases(config)
    for case in cases:  # every cell's telemetry must make a valid scenario: fail in one line
        for reports in config.reports:
            for interval_s in config.intervals_s:
                apply_telemetry(case.instance.scenario, config.telemetry(interval_s, reports))
    _check_models(config, cases[0])
    cells = [
        _Cell(
            c, interval_s, reports,
            Instance(
                apply_telemetry(case.instance.scenario, config.telemetry(interval_s, reports)),
                case.instance.env,
            ),
            config.policies, case.seeds, config.cloud_particles,
        )  # fmt: skip
        for c, case in enumerate(cases)
        for reports in config.reports
        for interval_s in config.intervals_s
    ]
    # the longest intervals search longest: started first, the workers end together
    order = sorted(range(len(cells)), key=lambda i: -cells[i].interval_s)
    torch_threads = any(is_model(spec) for spec in config.policies)
    workers = min(config.workers, len(cells))
    with tqdm(total=len(cells), desc="telemetry", unit="cell", disable=not progress) as bar:
        done = map_in_order(_run_cell, [cells[i] for i in order], workers, bar, torch_threads)
    by_key = {
        (cells[i].case, cells[i].interval_s, cells[i].reports): r for i, r in zip(order, done)
    }
    failed = {key[0]: r["error"] for key, r in by_key.items() if "error" in r}
    skipped = [{"id": cases[c].id, "error": error} for c, error in sorted(failed.items())]
    kept = [c for c in range(len(cases)) if c not in failed]
    if not kept:
        raise ConfigError(f"no case could be built for every cell: {skipped[0]['error']}")
    results = {(kept.index(c), i, r): v for (c, i, r), v in by_key.items() if c not in failed}
    kept_cases = [cases[c] for c in kept]
    report = {
        "schema": SCHEMA,
        "command": config.command,
        "code_version": code_version(),
        "config": to_mapping(config),
        "cases": [
            {"id": case.id, "device": case.instance.env.device, "sea": case.instance.sea,
             "hourly_cost_usd": get_device(case.instance.env.device).hourly_cost_usd}
            for case in kept_cases
        ],  # fmt: skip
        "skipped": skipped,
        "episode_seeds": [kept_cases[0].seeds[0], kept_cases[0].seeds[-1]],
        "policies": list(policy_names(config.policies).values()),
        "rows": _rows(config, kept_cases, results),
        "cell_wall_s": round(sum(r.get("wall_s", 0.0) for r in done), 2),
        "wall_s": round(time.perf_counter() - started, 2),
        "workers": workers,
    }
    result = TelemetryStudyResult(config, report)
    if out is not None:
        result.write(out)
    return result


def telemetry_study(
    *,
    scenario: str | Path = "ionian",
    suite: str | Path | None = None,
    scenarios: int = 10,
    out: str | Path | None = None,
    progress: bool = True,
    **fields: Any,
) -> TelemetryStudyResult:
    """The Python face of ``subsearch telemetry``: ``fields`` are
    :class:`TelemetryStudyConfig`'s (``intervals_s``, ``reports``, ``episodes``, ...)."""
    fields.setdefault("workers", usable_cores())
    config = TelemetryStudyConfig(
        scenario=str(scenario), suite=None if suite is None else str(suite),
        scenarios=scenarios, **fields,
    )  # fmt: skip
    return run_telemetry_study(config, out, progress)
