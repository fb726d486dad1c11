"""The one evaluation path: every policy scored on the same episodes, against Stone's bound.

``evaluate(["circular", "greedy", "ppo:runs/ppo/model.zip"], episodes=500, seed=0, out=DIR)``
runs each policy on episodes seeded ``seed + k`` (k = 0 .. episodes - 1): the same targets and
the same detection draws for every policy (common random numbers), so differences between
policies are paired, episode by episode. Episodes run in chunks through one
:class:`~subsearch_env.envs.SubSearchVectorEnv`; a policy is anything with SB3's ``predict``.

Per policy (``DIR/results.json``, ``DIR/summary.md``, ``DIR/pt.png``):

- time to find, in hours on the mission clock (the env's ``info["elapsed_s"]``: from the
  host ship starting to deploy the device, so deployment and transit count) at termination.
  An episode truncated without a find is censored: its time is only known to lie beyond the
  horizon T (the device's endurance or the crew's life support, whichever ends first).
  Reported: the mean over found episodes; the median, the first time by which half of all
  episodes are found (null when that never happens); and the restricted mean E[min(time, T)],
  unfound episodes counting T, which Stone's bound also bounds. All with 95 % percentile-
  bootstrap intervals (an interval's upper end is null where resamples never reach half).
- success rate by 24, 48 and 72 h, and P(t), the share of all episodes found by t, on the
  fixed grid :data:`TIME_GRID_H` (an empirical CDF; censored episodes never count), with
  pointwise 95 % Wilson intervals.
- mean cost (USD, the env's ``info["cost_usd"]``) at the episode's end.
- efficiency = int_0^T P dt / int_0^T P* dt, P* Stone's bound for the same prior and device.
- the paired difference against the circular search: the mean over episodes of the
  difference in restricted time (hours) and in success by 72 h, with bootstrap intervals from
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
:class:`EvaluationConfig`), ``device``, ``horizon_h``, ``time_grid_h``, ``wall_s``;
``stone_bound``: ``pt``, ``mean_time_h`` (its lower bound on the restricted mean),
``transit_h``, ``success_rate``; ``analytic_circular``: ``pt`` (eq 15 on the grid),
``on_station_h``, ``d_max_m``, ``swath_width_m``, ``rings``, ``logistic_fit`` (eq 16 fitted to
the simulated circular P(t) while it searches: ``a_per_h``, ``b``, ``rmse``); ``policies``,
the reference first: ``episodes``, ``found``, ``wall_s``, ``time_to_find_h`` (``mean``,
``median``, ``restricted_mean``), ``success_rate`` (``24h``, ``48h``, ``72h``),
``mean_cost_usd``, ``efficiency``, ``pt``, ``pt_ci95`` ([low, high]) and
``paired_vs_circular`` (``restricted_mean_time_h``, ``success_rate_72h``). Every statistic is
``{"value": x, "ci95": [low, high]}``, null where it does not exist.
"""

from __future__ import annotations

import json
import math
import time
import zipfile
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from tqdm.auto import tqdm

from baselines import BASELINES, CircularSearch, Policy, SearchSetup, fit_logistic, make_policy
from baselines.analytic import LogisticFit
from baselines.base import search_setup
from subsearch_env.config import Config, ConfigError, bounded, to_mapping
from subsearch_env.envs import EnvConfig, SubSearchVectorEnv
from subsearch_env.search.stone import StoneBound, stone_bound

__all__ = [
    "FLEET_OUTPUT_FILES",
    "FLEET_SCHEMA",
    "OUTPUT_FILES",
    "REFERENCE",
    "SCHEMA",
    "SUCCESS_BY_H",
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
    "stone_reference",
]

SCHEMA = "subsearch-evaluation/1"
OUTPUT_FILES = ("results.json", "summary.md", "pt.png")
TIME_GRID_H = np.linspace(0.0, 72.0, 289)  # every 15 min over the crew's 72 h (paper Table 1)
SUCCESS_BY_H = (24.0, 48.0, 72.0)
REFERENCE = "circular"  # the paper's search: the base of the paired differences
_PPO_PREFIX = "ppo:"
_Z95 = 1.959963984540054  # two-sided 95 % normal quantile
_BOOTSTRAP_CHUNK = 250  # resamples drawn at once: bounds memory to 250 x episodes indices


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

    def validate(self) -> None:
        if not self.policies:
            raise ConfigError("policies: must name at least one policy")
        allowed = f"{', '.join(BASELINES)} or {_PPO_PREFIX}PATH"
        for name in self.policies:
            if name.startswith(_PPO_PREFIX):
                if not name[len(_PPO_PREFIX) :].strip():
                    raise ConfigError(f"policy {name!r}: give the model's path, ppo:PATH")
            elif name not in BASELINES:
                raise ConfigError(f"policy {name!r}: unknown policy (allowed: {allowed})")
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")

    @property
    def run_order(self) -> tuple[str, ...]:
        """The policies to run: the reference first, then the others as given."""
        return (REFERENCE, *(p for p in self.policies if p != REFERENCE))

    @property
    def command(self) -> str:
        """The ``subsearch evaluate`` command line that runs this config."""
        return (
            f"subsearch evaluate --policy {','.join(self.policies)} --scenario {self.scenario} "
            f"--device {self.env.device} --episodes {self.episodes} --seed {self.seed}"
        )


@dataclass(frozen=True, eq=False)
class EpisodeOutcomes:
    """One policy's episodes, in seed order (episode k was seeded ``seed + k``)."""

    found: NDArray[np.bool_]  # (n,)
    time_s: NDArray[np.float64]  # (n,) mission clock at the find, or at truncation
    cost_usd: NDArray[np.float64]  # (n,) at the episode's end
    wall_s: float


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
        out = prepare_output_dir(out)
        results, summary, figure = (out / name for name in OUTPUT_FILES)
        results.write_text(json.dumps(self.report, indent=2) + "\n")
        summary.write_text(summary_markdown(self.report))
        plot_pt(self.report, figure)
        return [results, summary, figure]


def prepare_output_dir(out: str | Path) -> Path:
    """``out`` created if need be and proven writable; ConfigError saying why not."""
    path = Path(out)
    try:
        path.mkdir(parents=True, exist_ok=True)
        probe = path / ".write-test"
        probe.touch()
        probe.unlink()
    except OSError as exc:
        raise ConfigError(f"out = {str(path)!r}: cannot write there ({exc.strerror})") from None
    return path


def load_policy(name: str, env: SubSearchVectorEnv, seed: int = 0) -> Policy:
    """A baseline by name, or ``ppo:PATH``: an SB3 PPO model, checked against the env."""
    if not name.startswith(_PPO_PREFIX):
        return make_policy(name, env, seed=seed)
    from .cells import CellGeometry, CellPolicy

    model = _load_ppo(name, env.single_observation_space, env.single_action_space)
    if isinstance(model.policy, CellPolicy):  # its cells are this env's observation's
        model.policy.bind(CellGeometry.of(search_setup(env)))
    return model


def run_episodes(
    env: SubSearchVectorEnv, policy: Policy, seeds: Sequence[int], bar: tqdm | None = None
) -> EpisodeOutcomes:
    """Run one episode per seed, ``env.num_envs`` at a time; outcomes in the seeds' order.

    A chunk resets its envs with its seeds and steps until each has ended once; an env whose
    episode has ended is ignored until the chunk is over (the vector env restarts it on its
    next step, NEXT_STEP autoreset). The last chunk fills its spare envs with repeats of its
    first seed, and ignores them.
    """
    started = time.perf_counter()
    n, width = len(seeds), env.num_envs
    found = np.zeros(n, dtype=bool)
    time_s = np.zeros(n)
    cost_usd = np.zeros(n)
    for first in range(0, n, width):
        chunk = list(seeds[first : first + width])
        size = len(chunk)
        obs, _ = env.reset(seed=chunk + [chunk[0]] * (width - size))
        running = np.arange(width) < size
        starts = np.ones(width, dtype=bool)
        state = None
        while running.any():
            actions, state = policy.predict(
                obs, state=state, episode_start=starts, deterministic=True
            )
            obs, _, terminated, truncated, info = env.step(actions)
            ended = (terminated | truncated) & running
            rows = np.flatnonzero(ended)
            found[first + rows] = terminated[rows]
            time_s[first + rows] = info["elapsed_s"][rows]
            cost_usd[first + rows] = info["cost_usd"][rows]
            running &= ~ended
            starts = terminated | truncated
            if bar is not None:
                bar.update(rows.size)
    return EpisodeOutcomes(found, time_s, cost_usd, time.perf_counter() - started)


def _cell_distances_m(setup: SearchSetup) -> NDArray[np.float64]:
    """From the host ship (the origin) to the nearest point of each grid cell (n_x, n_y), m."""
    g = setup.grid
    low_x = g.origin_x_m + g.cell_m * np.arange(g.n_x)[:, None]
    low_y = g.origin_y_m + g.cell_m * np.arange(g.n_y)[None, :]
    dx = np.maximum(np.maximum(low_x, -(low_x + g.cell_m)), 0.0)
    dy = np.maximum(np.maximum(low_y, -(low_y + g.cell_m)), 0.0)
    return np.hypot(dx, dy)


def stone_reference(setup: SearchSetup, times_s: NDArray[np.float64]) -> StoneBound:
    """Stone's bound of the env's prior and device on the mission clock (module docstring).

    A randomised scenario's episodes each draw a variant, which the env shows the searcher: the
    bound is then the mean of the variants' bounds (P*, mean time), its transit the earliest.
    """
    sensor = setup.device.sensor
    speed = setup.device.cruise_speed_mps
    clock = np.minimum(times_s, setup.horizon_s)
    # a definite-range sensor: its swath with p_d per pass; otherwise the exponential law
    definite = sensor.model == "definite_range"
    width_m = sensor.swath_width_m if definite else sensor.sweep_width_m
    detection = "definite" if definite else "exponential"
    extra = {"pass_probability": sensor.detection_probability} if definite else {}
    reached_s = (
        setup.deployment_s + np.maximum(_cell_distances_m(setup) - sensor.reach_m, 0.0) / speed
    )
    bounds = []
    for prior in setup.priors:
        transit_s = reached_s if definite else float(reached_s[prior > 0.0].min())
        bound = stone_bound(
            prior, setup.grid.cell_area_m2, width_m, speed, clock, detection, transit_s, **extra
        )
        bounds.append(bound)
    return StoneBound(
        times_s=clock,
        pos=np.mean([b.pos for b in bounds], axis=0),
        mean_time_lower_bound_s=float(np.mean([b.mean_time_lower_bound_s for b in bounds])),
        transit_s=min(b.transit_s for b in bounds),
    )


def _value(x: float) -> float | None:
    """A JSON number, or null where the statistic does not exist (no finds, median unreached)."""
    return float(x) if math.isfinite(x) else None


def _interval(point: float, resampled: NDArray) -> dict[str, Any]:
    """A statistic and the 2.5 and 97.5 % points of its resampled values."""
    finite = resampled[~np.isnan(resampled)]
    if finite.size == 0:
        return {"value": _value(point), "ci95": [None, None]}
    # no interpolation: resampled medians may be infinite (fewer than half found)
    low, high = np.quantile(finite, [0.025, 0.975], method="inverted_cdf")
    return {"value": _value(point), "ci95": [_value(low), _value(high)]}


def bootstrap(
    statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]],
    n: int,
    resamples: int,
    seed: int,
) -> dict[str, Any]:
    """A statistic of n episodes and its 95 % percentile-bootstrap interval.

    ``statistic`` maps episode indices (k, n) to k values. Every call with the same ``n`` and
    ``seed`` draws the same resamples, so the statistics of different policies on the same
    episodes are resampled alike.
    """
    point = float(statistic(np.arange(n)[None])[0])
    rng = np.random.default_rng(seed)
    values = [
        statistic(rng.integers(0, n, (min(_BOOTSTRAP_CHUNK, resamples - done), n)))
        for done in range(0, resamples, _BOOTSTRAP_CHUNK)
    ]
    return _interval(point, np.concatenate(values))


def paired_difference(
    values: NDArray, reference: NDArray, resamples: int = 2000, seed: int = 0
) -> dict[str, Any]:
    """Mean over episodes of ``values - reference`` ((n,) each, the same episodes), with its
    bootstrap interval: resampling episodes, not policies, keeps each pair together."""
    difference = np.asarray(values, dtype=np.float64) - np.asarray(reference, dtype=np.float64)
    return bootstrap(lambda idx: difference[idx].mean(axis=1), difference.size, resamples, seed)


def _wilson(found: NDArray, n: int) -> tuple[NDArray, NDArray]:
    """Pointwise 95 % Wilson score interval of the proportions found / n."""
    p = found / n
    z2 = _Z95 * _Z95
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = _Z95 * np.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # the interval holds p itself; min and max keep rounding at p = 0 or 1 from moving it off
    return np.minimum(centre - half, p).clip(0.0), np.maximum(centre + half, p).clip(max=1.0)


@dataclass(frozen=True, eq=False)
class _Columns:
    """One policy's episodes as the columns the statistics read (hours)."""

    found_h: NDArray[np.float64]  # time of the find; inf where censored
    restricted_h: NDArray[np.float64]  # min(time of the find, T)
    cost_usd: NDArray[np.float64]
    area_h: NDArray[np.float64]  # int_0^T 1{found by t} dt: T minus the time of the find

    @classmethod
    def of(cls, outcome: EpisodeOutcomes, horizon_s: float) -> _Columns:
        horizon_h = horizon_s / 3600.0
        found_h = np.where(outcome.found, outcome.time_s / 3600.0, np.inf)
        restricted_h = np.minimum(found_h, horizon_h)
        return cls(found_h, restricted_h, outcome.cost_usd, horizon_h - restricted_h)

    def pt(self, hours: NDArray) -> NDArray[np.float64]:
        """The share of episodes found by each time (h)."""
        return (self.found_h[None, :] <= hours[:, None]).mean(axis=1)


def _mean_found_h(found_h: NDArray) -> NDArray[np.float64]:
    """Mean time of the finds in each row; NaN for a row without one."""
    found = np.isfinite(found_h)
    count = found.sum(axis=1)
    total = np.where(found, found_h, 0.0).sum(axis=1)
    return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def _policy_report(
    outcome: EpisodeOutcomes,
    columns: _Columns,
    reference: _Columns,
    stone_area_h: float,
    resamples: int,
    seed: int,
) -> dict[str, Any]:
    """One policy's entry of results.json (module docstring)."""
    n = columns.found_h.size

    def boot(statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]]) -> dict[str, Any]:
        return bootstrap(statistic, n, resamples, seed)

    c = columns
    found_by = c.pt(TIME_GRID_H) * n
    low, high = _wilson(found_by, n)
    success = {h: (c.found_h <= h).astype(float) for h in SUCCESS_BY_H}
    return {
        "episodes": n,
        "found": int(np.isfinite(c.found_h).sum()),
        "wall_s": round(outcome.wall_s, 2),
        "time_to_find_h": {
            "mean": boot(lambda idx: _mean_found_h(c.found_h[idx])),
            "median": boot(
                lambda idx: np.quantile(c.found_h[idx], 0.5, axis=1, method="inverted_cdf")
            ),
            "restricted_mean": boot(lambda idx: c.restricted_h[idx].mean(axis=1)),
        },
        "success_rate": {
            f"{h:g}h": boot(lambda idx, hit=hit: hit[idx].mean(axis=1))
            for h, hit in success.items()
        },
        "mean_cost_usd": boot(lambda idx: c.cost_usd[idx].mean(axis=1)),
        "efficiency": boot(lambda idx: c.area_h[idx].mean(axis=1) / stone_area_h),
        "pt": (found_by / n).tolist(),
        "pt_ci95": [low.tolist(), high.tolist()],
        f"paired_vs_{REFERENCE}": {
            "restricted_mean_time_h": paired_difference(
                c.restricted_h, reference.restricted_h, resamples, seed
            ),
            "success_rate_72h": paired_difference(
                success[72.0], (reference.found_h <= 72.0).astype(float), resamples, seed
            ),
        },
    }


def _report(
    config: EvaluationConfig,
    outcomes: dict[str, EpisodeOutcomes],
    setup: SearchSetup,
    stone: StoneBound,
    circular: CircularSearch,
    analytic_pt: NDArray,
    logistic: LogisticFit,
    wall_s: float,
) -> dict[str, Any]:
    """The results.json content (module docstring)."""
    columns = {name: _Columns.of(o, setup.horizon_s) for name, o in outcomes.items()}
    horizon_h = setup.horizon_s / 3600.0
    stone_area_h = horizon_h - stone.mean_time_lower_bound_s / 3600.0
    policies = {
        name: _policy_report(
            outcomes[name],
            columns[name],
            columns[REFERENCE],
            stone_area_h,
            config.bootstrap_resamples,
            config.seed,
        )
        for name in outcomes
    }
    return {
        "schema": SCHEMA,
        "command": config.command,
        "config": to_mapping(config),
        "device": setup.device.name,
        "horizon_h": horizon_h,
        "time_grid_h": TIME_GRID_H.tolist(),
        "wall_s": round(wall_s, 2),
        "stone_bound": {
            "pt": stone.pos.tolist(),
            "mean_time_h": stone.mean_time_lower_bound_s / 3600.0,
            "transit_h": stone.transit_s / 3600.0,
            "success_rate": {
                f"{h:g}h": float(np.interp(h, TIME_GRID_H, stone.pos)) for h in SUCCESS_BY_H
            },
        },
        "analytic_circular": {
            "pt": analytic_pt.tolist(),
            "on_station_h": circular.on_station_s / 3600.0,
            "d_max_m": circular.d_max_m,
            "swath_width_m": circular.swath_m,
            "rings": circular.rings,
            "logistic_fit": {"a_per_h": logistic.a_per_h, "b": logistic.b, "rmse": logistic.rmse},
        },
        "policies": policies,
    }


def run_evaluation(
    config: EvaluationConfig, out: str | Path | None = None, progress: bool = True
) -> EvaluationResult:
    """Run ``config``'s policies on its episodes; write the results into ``out`` if given."""
    started = time.perf_counter()
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    env = SubSearchVectorEnv(
        min(config.num_envs, config.episodes), config.scenario, **to_mapping(config.env)
    )
    setup = search_setup(env)
    circular = CircularSearch(setup)
    # every policy is loaded (and a bad model refused) before any episode runs
    policies: dict[str, Policy] = {REFERENCE: circular}
    policies.update((name, load_policy(name, env, config.seed)) for name in config.run_order[1:])
    seeds = [config.seed + k for k in range(config.episodes)]
    outcomes = {}
    for name, policy in policies.items():
        with tqdm(total=config.episodes, desc=name, unit="ep", disable=not progress) as bar:
            outcomes[name] = run_episodes(env, policy, seeds, bar)
    times_s = 3600.0 * TIME_GRID_H
    stone = stone_reference(setup, times_s)
    analytic_pt = circular.analytic_pt(times_s)
    # eq 16 fitted to the simulated circular search while it searches, S'/S from eq 15
    searching = (times_s >= circular.on_station_s) & (times_s <= setup.horizon_s)
    simulated_pt = _Columns.of(outcomes[REFERENCE], setup.horizon_s).pt(TIME_GRID_H)
    logistic = fit_logistic(TIME_GRID_H[searching], analytic_pt[searching], simulated_pt[searching])
    wall_s = time.perf_counter() - started
    report = _report(config, outcomes, setup, stone, circular, analytic_pt, logistic, wall_s)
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
    **env_config: Any,
) -> EvaluationResult:
    """The Python face of ``subsearch evaluate``: policies as "a,b" or a list of names.

    ``env_config`` holds :class:`~subsearch_env.envs.EnvConfig` fields (``device="auv"``,
    ``cloud_particles=2000``, ...).
    """
    names = policies.split(",") if isinstance(policies, str) else list(policies)
    config = EvaluationConfig(
        policies=tuple(name.strip() for name in names),
        scenario=str(scenario),
        episodes=episodes,
        seed=seed,
        num_envs=num_envs,
        bootstrap_resamples=bootstrap_resamples,
        env=env_config,
    )
    return run_evaluation(config, out, progress)


def _cell(entry: dict[str, Any], scale: float = 1.0, digits: int = 2) -> str:
    """A statistic and its interval as table text: — where none exists, ∞ for an open end."""
    value, (low, high) = entry["value"], entry["ci95"]

    def number(x: float | None, missing: str) -> str:
        return missing if x is None else f"{x * scale:.{digits}f}"

    if low is None and high is None:
        return number(value, "—")
    return f"{number(value, '—')} [{number(low, '—')}, {number(high, '∞')}]"


def summary_markdown(report: dict[str, Any]) -> str:
    """The report as a Markdown page: the command, then one table row per policy."""
    config = report["config"]
    lines = [
        "# Search policies compared",
        "",
        f"`{report['command']}`",
        "",
        f"Scenario {config['scenario']}, device {report['device']}, {config['episodes']} "
        f"episodes (seeds {config['seed']}..{config['seed'] + config['episodes'] - 1}, the same "
        f"for every policy), horizon {report['horizon_h']:.1f} h; wall time "
        f"{report['wall_s']:.0f} s. Times in hours on the mission clock; [95 % intervals].",
        "",
        "| policy | found | P(24 h) | P(72 h) | mean time to find | median | restricted mean | "
        "mean cost k$ | efficiency | Δ restricted mean vs circular |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, p in report["policies"].items():
        t = p["time_to_find_h"]
        paired = p[f"paired_vs_{REFERENCE}"]
        lines.append(
            f"| {name} | {p['found']}/{p['episodes']} | {_cell(p['success_rate']['24h'])} | "
            f"{_cell(p['success_rate']['72h'])} | {_cell(t['mean'])} | {_cell(t['median'])} | "
            f"{_cell(t['restricted_mean'])} | {_cell(p['mean_cost_usd'], 1e-3, 1)} | "
            f"{_cell(p['efficiency'])} | {_cell(paired['restricted_mean_time_h'])} |"
        )
    stone = report["stone_bound"]
    fit = report["analytic_circular"]["logistic_fit"]
    lines += [
        f"| Stone bound | — | {stone['success_rate']['24h']:.2f} | "
        f"{stone['success_rate']['72h']:.2f} | — | — | ≥ {stone['mean_time_h']:.2f} | — | 1 | — |",
        "",
        f"Analytic circular search (eqs 11-15): on station at "
        f"{report['analytic_circular']['on_station_h']:.2f} h, d_max = "
        f"{report['analytic_circular']['d_max_m']:.0f} m, {report['analytic_circular']['rings']} "
        f"rings of {report['analytic_circular']['swath_width_m']:.0f} m. Eq 16 fitted to the "
        f"simulated circular search: a = {fit['a_per_h']:.3f} /h, b = {fit['b']:.3f} "
        f"(RMSE {fit['rmse']:.3f}).",
        "",
    ]
    return "\n".join(lines)


def plot_pt(report: dict[str, Any], path: Path) -> None:
    """P(t) of every policy with its 95 % band, Stone's P*(t) and the analytic circular P."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    hours = np.array(report["time_grid_h"])
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, p in report["policies"].items():
        (line,) = ax.plot(hours, p["pt"], label=short_name(name), lw=1.5)
        ax.fill_between(hours, *p["pt_ci95"], color=line.get_color(), alpha=0.2, lw=0)
    ax.plot(hours, report["stone_bound"]["pt"], "k--", lw=1.5, label="Stone bound P*")
    analytic = report["analytic_circular"]["pt"]
    ax.plot(hours, analytic, "k:", lw=1.5, label="circular, analytic S'/S (eq 15)")
    ax.set_xlim(0.0, min(hours[-1], math.ceil(report["horizon_h"]) + 1.0))
    ax.set_ylim(0.0, 1.0)
    ax.set_xlabel("mission clock (h)")
    ax.set_ylabel("P(found by t)")
    ax.set_title(
        f"{report['config']['scenario']}, {report['device']}: "
        f"{report['config']['episodes']} episodes per policy"
    )
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


# --- fleets: multi_search_v0 scored by team (``subsearch evaluate --devices ...``) -----------

FLEET_SCHEMA = "subsearch-team-evaluation/1"
FLEET_OUTPUT_FILES = ("team_results.json", "team_summary.md")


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

    def validate(self) -> None:
        from baselines.multi import MULTI_BASELINES

        if not self.devices:
            raise ConfigError("devices: must name at least one device, e.g. rov,auv,sonar")
        if not self.policies:
            raise ConfigError("policies: must name at least one fleet policy")
        allowed = f"{', '.join(MULTI_BASELINES)} or {_PPO_PREFIX}PATH"
        for name in self.policies:
            if name.startswith(_PPO_PREFIX):
                if not name[len(_PPO_PREFIX) :].strip():
                    raise ConfigError(f"policy {name!r}: give the model's path, ppo:PATH")
            elif name not in MULTI_BASELINES:
                raise ConfigError(f"policy {name!r}: unknown fleet policy (allowed: {allowed})")
        if len(set(self.policies)) != len(self.policies):
            raise ConfigError(f"policies = {list(self.policies)}: names must not repeat")

    @property
    def command(self) -> str:
        """The ``subsearch evaluate`` command line that runs this config."""
        return (
            f"subsearch evaluate --policy {','.join(self.policies)} --devices "
            f"{','.join(self.devices)} --targets {self.n_targets} --scenario {self.scenario} "
            f"--episodes {self.episodes} --seed {self.seed}"
        )


def _check_spaces(name: str, model: Any, observation_space: Any, action_space: Any) -> None:
    """ValueError where an SB3 model's spaces are not the env's (by type and shape)."""
    # a waypoint or cell policy's predict speaks the env's actions, whatever it samples
    commands = getattr(model.policy, "env_action_space", model.action_space)
    for what, theirs, ours in (
        ("observation", model.observation_space, observation_space),
        ("action", commands, action_space),
    ):
        if type(theirs) is not type(ours) or theirs.shape != ours.shape:
            raise ValueError(
                f"policy {name!r}: incompatible with this env: the model's {what} space is "
                f"{theirs}, the env's {ours}"
            )


def short_name(policy: str) -> str:
    """A policy's name for plots and tables: a model by its file name (``ppo: model.zip``)."""
    kind, _, model = policy.partition(":")
    return f"{kind}: {Path(model).name}" if model else policy


def _load_ppo(name: str, observation_space: Any, action_space: Any) -> Any:
    """``ppo:PATH``: an SB3 PPO model, checked against the env's spaces."""
    path = Path(name[len(_PPO_PREFIX) :])
    if not path.is_file():
        raise FileNotFoundError(f"policy {name!r}: no such model file {str(path)!r}")
    from stable_baselines3 import PPO

    try:
        model = PPO.load(path, device="cpu")
    # SB3 reports an unreadable or foreign zip by any of these
    except (AssertionError, KeyError, TypeError, ValueError, RuntimeError, zipfile.BadZipFile):
        raise ValueError(f"policy {name!r}: not a stable-baselines3 PPO model file") from None
    _check_spaces(name, model, observation_space, action_space)
    return model


def load_team(name: str, env: Any) -> dict[str, Policy]:
    """A fleet baseline by name (:func:`baselines.multi.make_team`), or ``ppo:PATH``: one SB3
    model shared by every agent, checked against the env (a multi_search_v0 ParallelEnv)."""
    from baselines.multi import make_team

    if not name.startswith(_PPO_PREFIX):
        return make_team(name, env)
    agent = env.possible_agents[0]
    model = _load_ppo(name, env.observation_space(agent), env.action_space(agent))
    return dict.fromkeys(env.possible_agents, model)


def _finds_report(times_h: NDArray[np.float64], resamples: int, seed: int) -> dict[str, Any]:
    """One kind of find (the first, or all) over episodes: times (h, inf where never)."""
    n = times_h.size

    def boot(statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]]) -> dict[str, Any]:
        return bootstrap(statistic, n, resamples, seed)

    found_by = (times_h[None, :] <= TIME_GRID_H[:, None]).sum(axis=1).astype(float)
    low, high = _wilson(found_by, n)
    return {
        "found": int(np.isfinite(times_h).sum()),
        "rate": boot(lambda idx: np.isfinite(times_h[idx]).mean(axis=1)),
        "mean_h": boot(lambda idx: _mean_found_h(times_h[idx])),
        "median_h": boot(lambda idx: np.quantile(times_h[idx], 0.5, axis=1, method="inverted_cdf")),
        "pt": (found_by / n).tolist(),
        "pt_ci95": [low.tolist(), high.tolist()],
    }


def _team_report(metrics: Any, wall_s: float, resamples: int, seed: int) -> dict[str, Any]:
    """One fleet policy's entry of team_results.json."""
    n = metrics.all_found_s.size
    cost, team_return = metrics.cost_usd, metrics.team_return
    return {
        "episodes": n,
        "wall_s": round(wall_s, 2),
        "all_found": _finds_report(metrics.all_found_s / 3600.0, resamples, seed),
        "first_find": _finds_report(metrics.first_find_s / 3600.0, resamples, seed),
        "mean_cost_usd": bootstrap(lambda idx: cost[idx].mean(axis=1), n, resamples, seed),
        "mean_team_return": bootstrap(
            lambda idx: team_return[idx].mean(axis=1), n, resamples, seed
        ),
    }


@dataclass(frozen=True, eq=False)
class FleetEvaluationResult:
    """Team metrics per fleet policy and the report written as team_results.json."""

    config: FleetEvaluationConfig
    metrics: dict[str, Any]  # name -> baselines.multi.TeamMetrics
    report: dict[str, Any]

    def write(self, out: str | Path) -> list[Path]:
        """Write :data:`FLEET_OUTPUT_FILES` into ``out``; returns their paths."""
        out = prepare_output_dir(out)
        results, summary = (out / name for name in FLEET_OUTPUT_FILES)
        results.write_text(json.dumps(self.report, indent=2) + "\n")
        summary.write_text(team_summary_markdown(self.report))
        return [results, summary]


def run_fleet_evaluation(
    config: FleetEvaluationConfig, out: str | Path | None = None, progress: bool = True
) -> FleetEvaluationResult:
    """Run ``config``'s fleet policies on the same episodes (seeds ``seed + k``) with
    :func:`baselines.multi.evaluate_team`; write the results into ``out`` if given.

    team_results.json (``schema`` :data:`FLEET_SCHEMA`): ``command``, ``config``, ``devices``,
    ``agents``, ``n_targets``, ``horizon_h``, ``time_grid_h``, ``wall_s``; ``policies``: per
    policy ``episodes``, ``wall_s``, ``all_found`` and ``first_find`` (each ``found``,
    ``rate``, ``mean_h`` over the episodes with that find, ``median_h`` over all episodes,
    null where fewer than half have it, ``pt`` on the grid and its Wilson ``pt_ci95``),
    ``mean_cost_usd`` and ``mean_team_return``; statistics as in results.json.
    """
    from baselines.multi import evaluate_team
    from subsearch_env.envs.multi_env import MultiSearchEnv

    started = time.perf_counter()
    if out is not None:
        prepare_output_dir(out)  # fail before the episodes, not after them
    env_kwargs = {k: v for k, v in to_mapping(config.env).items() if k != "device"}
    env = MultiSearchEnv(config.scenario, config.devices, config.n_targets, **env_kwargs)
    # every team is built (and a bad model refused) before any episode runs
    teams = {name: load_team(name, env) for name in config.policies}
    metrics, policies = {}, {}
    for name, team in tqdm(teams.items(), desc="fleet policies", disable=not progress):
        t0 = time.perf_counter()
        metrics[name] = evaluate_team(env, team, config.episodes, config.seed)
        policies[name] = _team_report(
            metrics[name], time.perf_counter() - t0, config.bootstrap_resamples, config.seed
        )
    horizon_s = max(search_setup(env.engine, agent=a).horizon_s for a in range(env.engine.n_agents))
    report = {
        "schema": FLEET_SCHEMA,
        "command": config.command,
        "config": to_mapping(config),
        "devices": list(config.devices),
        "agents": list(env.possible_agents),
        "n_targets": config.n_targets,
        "horizon_h": horizon_s / 3600.0,
        "time_grid_h": TIME_GRID_H.tolist(),
        "wall_s": round(time.perf_counter() - started, 2),
        "policies": policies,
    }
    result = FleetEvaluationResult(config, metrics, report)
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
    **env_config: Any,
) -> FleetEvaluationResult:
    """The Python face of ``subsearch evaluate --devices``: :func:`evaluate`'s for fleets.

    ``policies`` and ``devices`` as "a,b" or lists; ``env_config`` holds
    :class:`~subsearch_env.envs.EnvConfig` fields other than ``device``.
    """

    def names(value: str | Sequence[str]) -> tuple[str, ...]:
        items = value.split(",") if isinstance(value, str) else list(value)
        return tuple(item.strip() for item in items if item.strip())

    if "device" in env_config:
        raise ConfigError("device: a fleet is named by devices, not device")
    config = FleetEvaluationConfig(
        policies=names(policies),
        devices=names(devices),
        n_targets=n_targets,
        scenario=str(scenario),
        episodes=episodes,
        seed=seed,
        bootstrap_resamples=bootstrap_resamples,
        env=env_config,
    )
    return run_fleet_evaluation(config, out, progress)


def team_summary_markdown(report: dict[str, Any]) -> str:
    """The fleet report as a Markdown page: the command, then one table row per policy."""
    config = report["config"]
    lines = [
        "# Fleet search policies compared",
        "",
        f"`{report['command']}`",
        "",
        f"Scenario {config['scenario']}, fleet {', '.join(report['agents'])}, "
        f"{report['n_targets']} target(s), {config['episodes']} episodes (seeds "
        f"{config['seed']}..{config['seed'] + config['episodes'] - 1}, the same for every "
        f"policy), horizon {report['horizon_h']:.1f} h; wall time {report['wall_s']:.0f} s. "
        "Times in hours on the mission clock; [95 % intervals].",
        "",
        "| policy | all found | P_all(24 h) | P_all(72 h) | mean time to find all | median | "
        "P_first(24 h) | mean time to first find | median | mean cost k$ |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    grid = report["time_grid_h"]
    at_24, at_72 = grid.index(24.0), grid.index(72.0)
    for name, p in report["policies"].items():
        every, first = p["all_found"], p["first_find"]
        lines.append(
            f"| {name} | {every['found']}/{p['episodes']} | {every['pt'][at_24]:.2f} | "
            f"{every['pt'][at_72]:.2f} | {_cell(every['mean_h'])} | {_cell(every['median_h'])} | "
            f"{first['pt'][at_24]:.2f} | {_cell(first['mean_h'])} | {_cell(first['median_h'])} | "
            f"{_cell(p['mean_cost_usd'], 1e-3, 1)} |"
        )
    return "\n".join([*lines, ""])
