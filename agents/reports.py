"""The evaluation's reports: results.json's content, the Markdown summaries and the P(t) plots.

The JSON reports are built here from the episodes' outcomes (:mod:`.runner`) with the
statistics of :mod:`.stats`; their schema is described in :mod:`.evaluation`. The Markdown and
the plot are read from the JSON report alone, so a results.json on disk can be redrawn.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from baselines import CircularSearch, SearchSetup
from baselines.analytic import LogisticFit
from subsearch_env.atomic import atomic_path, write_text
from subsearch_env.config import Config, ConfigError, to_mapping
from subsearch_env.search.stone import StoneBound

from .policies import short_name
from .runner import EpisodeOutcomes
from .stats import bootstrap, mean_found, paired_difference, wilson
from .team_plot import TEAM_PT_FILE, plot_team_pt

__all__ = [
    "FLEET_OUTPUT_FILES",
    "FLEET_SCHEMA",
    "OUTPUT_FILES",
    "REFERENCE",
    "SCHEMA",
    "SUCCESS_BY_H",
    "TIME_GRID_H",
    "Columns",
    "evaluation_report",
    "plot_pt",
    "prepare_output_dir",
    "summary_markdown",
    "team_report",
    "team_summary_markdown",
    "write_evaluation",
    "write_fleet_evaluation",
]

SCHEMA = "subsearch-evaluation/1"
OUTPUT_FILES = ("results.json", "summary.md", "pt.png")
FLEET_SCHEMA = "subsearch-team-evaluation/1"
FLEET_OUTPUT_FILES = ("team_results.json", "team_summary.md", TEAM_PT_FILE)
TIME_GRID_H = np.linspace(0.0, 72.0, 289)  # every 15 min over the crew's 72 h (paper Table 1)
SUCCESS_BY_H = (24.0, 48.0, 72.0)
REFERENCE = "circular"  # the paper's search: the base of the paired differences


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


@dataclass(frozen=True, eq=False)
class Columns:
    """One policy's episodes as the columns the statistics read (hours)."""

    found_h: NDArray[np.float64]  # time of the find; inf where censored
    restricted_h: NDArray[np.float64]  # min(time of the find, T)
    cost_usd: NDArray[np.float64]
    area_h: NDArray[np.float64]  # int_0^T 1{found by t} dt: T minus the time of the find

    @classmethod
    def of(cls, outcome: EpisodeOutcomes, horizon_s: float) -> Columns:
        horizon_h = horizon_s / 3600.0
        found_h = np.where(outcome.found, outcome.time_s / 3600.0, np.inf)
        restricted_h = np.minimum(found_h, horizon_h)
        return cls(found_h, restricted_h, outcome.cost_usd, horizon_h - restricted_h)

    def pt(self, hours: NDArray) -> NDArray[np.float64]:
        """The share of episodes found by each time (h)."""
        return (self.found_h[None, :] <= hours[:, None]).mean(axis=1)


def _policy_report(
    outcome: EpisodeOutcomes,
    columns: Columns,
    reference: Columns,
    stone_area_h: float,
    resamples: int,
    seed: int,
) -> dict[str, Any]:
    """One policy's entry of results.json."""
    n = columns.found_h.size

    def boot(statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]]) -> dict[str, Any]:
        return bootstrap(statistic, n, resamples, seed)

    c = columns
    found_by = c.pt(TIME_GRID_H) * n
    low, high = wilson(found_by, n)
    success = {h: (c.found_h <= h).astype(float) for h in SUCCESS_BY_H}
    return {
        "episodes": n,
        "found": int(np.isfinite(c.found_h).sum()),
        "wall_s": round(outcome.wall_s, 2),
        "time_to_find_h": {
            "mean": boot(lambda idx: mean_found(c.found_h[idx])),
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


def evaluation_report(
    config: Config,
    outcomes: dict[str, EpisodeOutcomes],
    setup: SearchSetup,
    stone: StoneBound,
    circular: CircularSearch,
    analytic_pt: NDArray,
    logistic: LogisticFit,
    wall_s: float,
) -> dict[str, Any]:
    """The results.json content (schema in :mod:`.evaluation`); ``config`` an EvaluationConfig."""
    columns = {name: Columns.of(o, setup.horizon_s) for name, o in outcomes.items()}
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


def _finds_report(times_h: NDArray[np.float64], resamples: int, seed: int) -> dict[str, Any]:
    """One kind of find (the first, or all) over episodes: times (h, inf where never)."""
    n = times_h.size

    def boot(statistic: Callable[[NDArray[np.intp]], NDArray[np.float64]]) -> dict[str, Any]:
        return bootstrap(statistic, n, resamples, seed)

    found_by = (times_h[None, :] <= TIME_GRID_H[:, None]).sum(axis=1).astype(float)
    low, high = wilson(found_by, n)
    return {
        "found": int(np.isfinite(times_h).sum()),
        "rate": boot(lambda idx: np.isfinite(times_h[idx]).mean(axis=1)),
        "mean_h": boot(lambda idx: mean_found(times_h[idx])),
        "median_h": boot(lambda idx: np.quantile(times_h[idx], 0.5, axis=1, method="inverted_cdf")),
        "pt": (found_by / n).tolist(),
        "pt_ci95": [low.tolist(), high.tolist()],
    }


def team_report(outcomes: EpisodeOutcomes, resamples: int, seed: int) -> dict[str, Any]:
    """One fleet policy's entry of team_results.json."""
    n = outcomes.episodes
    cost, team_return = outcomes.cost_usd, outcomes.episode_return
    return {
        "episodes": n,
        "wall_s": round(outcomes.wall_s, 2),
        "all_found": _finds_report(outcomes.all_found_s / 3600.0, resamples, seed),
        "first_find": _finds_report(outcomes.first_find_s / 3600.0, resamples, seed),
        "mean_cost_usd": bootstrap(lambda idx: cost[idx].mean(axis=1), n, resamples, seed),
        "mean_team_return": bootstrap(
            lambda idx: team_return[idx].mean(axis=1), n, resamples, seed
        ),
    }


def write_evaluation(report: dict[str, Any], out: str | Path) -> list[Path]:
    """Write :data:`OUTPUT_FILES` of a results.json report into ``out``; returns their paths."""
    out = prepare_output_dir(out)
    results, summary, figure = (out / name for name in OUTPUT_FILES)
    write_text(results, json.dumps(report, indent=2) + "\n")
    write_text(summary, summary_markdown(report))
    plot_pt(report, figure)
    return [results, summary, figure]


def write_fleet_evaluation(report: dict[str, Any], out: str | Path) -> list[Path]:
    """Write :data:`FLEET_OUTPUT_FILES` of a team_results.json report into ``out``."""
    out = prepare_output_dir(out)
    results, summary, figure = (out / name for name in FLEET_OUTPUT_FILES)
    write_text(results, json.dumps(report, indent=2) + "\n")
    write_text(summary, team_summary_markdown(report))
    plot_team_pt(report, figure)
    return [results, summary, figure]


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
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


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
