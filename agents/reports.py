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
    "ANALYTIC_NOTE",
    "EFFICIENCY_NOTE",
    "FLEET_OUTPUT_FILES",
    "FLEET_SCHEMA",
    "HORIZON_FRACTIONS",
    "OUTPUT_FILES",
    "REFERENCE",
    "SCHEMA",
    "TIME_GRID_H",
    "Columns",
    "check_report_times",
    "evaluation_report",
    "hours_label",
    "plot_pt",
    "prepare_output_dir",
    "pt_figure",
    "report_times_h",
    "summary_markdown",
    "team_report",
    "team_summary_markdown",
    "write_evaluation",
    "write_fleet_evaluation",
]

SCHEMA = "subsearch-evaluation/2"
OUTPUT_FILES = ("results.json", "summary.md", "pt.png")
FLEET_SCHEMA = "subsearch-team-evaluation/2"
FLEET_OUTPUT_FILES = ("team_results.json", "team_summary.md", TEAM_PT_FILE)
TIME_GRID_H = np.linspace(0.0, 72.0, 289)  # every 15 min over the crew's 72 h (paper Table 1)
# P(found) is reported at these shares of the horizon unless the user names hours (--at)
HORIZON_FRACTIONS = (0.25, 0.5, 0.75, 1.0)
REFERENCE = "circular"  # the paper's search: the base of the paired differences
EFFICIENCY_NOTE = (
    "Efficiency = ∫₀ᵀ P(t) dt / ∫₀ᵀ P*(t) dt: the area under the policy's P(found by t) over "
    "the area under Stone's bound P*, up to the horizon T (1: as fast as any search can be). "
    "P* bounds the expected P(t), not a finite sample's, so on few episodes, or for a policy "
    "near the bound, a lucky sample or resample can exceed it: an interval passing 1 says the "
    "policy is indistinguishable from the bound on these episodes."
)


def hours_label(hours: float) -> str:
    """A time as a report key: ``2h``, ``3.23h``, ``12.9h`` (two decimals at most)."""
    return f"{round(hours, 2):g}h"


def report_times_h(horizon_h: float, at_h: tuple[float, ...] = ()) -> dict[str, float]:
    """The times P(found) is reported at, by label: the hours ``at_h`` (a user's ``--at``) or
    :data:`HORIZON_FRACTIONS` of the horizon, in increasing order, the horizon always last."""
    times = [h for h in sorted(set(at_h)) if h < horizon_h] if at_h else None
    if times is None:
        times = [f * horizon_h for f in HORIZON_FRACTIONS[:-1]]
    labels: dict[str, float] = {}
    for hours in [*times, horizon_h]:
        labels[hours_label(hours)] = hours  # times within 0.005 h of each other: the later
    return labels


def check_report_times(at_h: tuple[float, ...], horizon_h: float) -> None:
    """ConfigError for hours past the horizon, when every episode has ended."""
    late = [h for h in at_h if h > horizon_h + 1e-9]
    if late:
        raise ConfigError(
            f"at = {', '.join(f'{h:g}' for h in late)} h: past the episodes' horizon of "
            f"{horizon_h:.2f} h (every episode has ended by then); name hours in "
            f"(0, {horizon_h:.2f}]"
        )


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
    times_h: dict[str, float],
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
    success = {label: (c.found_h <= h).astype(float) for label, h in times_h.items()}
    horizon_h = max(times_h.values())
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
            label: boot(lambda idx, hit=hit: hit[idx].mean(axis=1))
            for label, hit in success.items()
        },
        "mean_cost_usd": boot(lambda idx: c.cost_usd[idx].mean(axis=1)),
        "efficiency": boot(lambda idx: c.area_h[idx].mean(axis=1) / stone_area_h),
        "pt": (found_by / n).tolist(),
        "pt_ci95": [low.tolist(), high.tolist()],
        f"paired_vs_{REFERENCE}": {
            "restricted_mean_time_h": paired_difference(
                c.restricted_h, reference.restricted_h, resamples, seed
            ),
            "success_rate_horizon": paired_difference(
                (c.found_h <= horizon_h).astype(float),
                (reference.found_h <= horizon_h).astype(float),
                resamples,
                seed,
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
    scenario_name: str,
) -> dict[str, Any]:
    """The results.json content (schema in :mod:`.evaluation`); ``config`` an EvaluationConfig."""
    columns = {name: Columns.of(o, setup.horizon_s) for name, o in outcomes.items()}
    horizon_h = setup.horizon_s / 3600.0
    times_h = report_times_h(horizon_h, tuple(config.at_h))
    stone_area_h = horizon_h - stone.mean_time_lower_bound_s / 3600.0
    policies = {
        name: _policy_report(
            outcomes[name],
            columns[name],
            columns[REFERENCE],
            stone_area_h,
            times_h,
            config.bootstrap_resamples,
            config.seed,
        )
        for name in outcomes
    }
    return {
        "schema": SCHEMA,
        "command": config.command,
        "config": to_mapping(config),
        "scenario_name": scenario_name,
        "device": setup.device.name,
        "horizon_h": horizon_h,
        "success_times_h": times_h,
        "time_grid_h": TIME_GRID_H.tolist(),
        "wall_s": round(wall_s, 2),
        "stone_bound": {
            "pt": stone.pos.tolist(),
            "mean_time_h": stone.mean_time_lower_bound_s / 3600.0,
            "transit_h": stone.transit_s / 3600.0,
            "success_rate": {
                label: float(np.interp(h, TIME_GRID_H, stone.pos)) for label, h in times_h.items()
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


def _finds_report(
    times_h: NDArray[np.float64], by_h: dict[str, float], resamples: int, seed: int
) -> dict[str, Any]:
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
        "success_rate": {
            label: boot(lambda idx, h=h: (times_h[idx] <= h).mean(axis=1))
            for label, h in by_h.items()
        },
        "pt": (found_by / n).tolist(),
        "pt_ci95": [low.tolist(), high.tolist()],
    }


def team_report(
    outcomes: EpisodeOutcomes, times_h: dict[str, float], resamples: int, seed: int
) -> dict[str, Any]:
    """One fleet policy's entry of team_results.json; P(found) at ``times_h`` (by label)."""
    n = outcomes.episodes
    cost, team_return = outcomes.cost_usd, outcomes.episode_return
    return {
        "episodes": n,
        "wall_s": round(outcomes.wall_s, 2),
        "all_found": _finds_report(outcomes.all_found_s / 3600.0, times_h, resamples, seed),
        "first_find": _finds_report(outcomes.first_find_s / 3600.0, times_h, resamples, seed),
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


def _time_headers(times_h: dict[str, float], horizon_h: float) -> list[str]:
    """The P(found) columns' headers: ``P(3.2 h)``, the horizon's ``P(T = 12.9 h)``."""
    return [f"P(T = {h:.3g} h)" if h == horizon_h else f"P({h:.3g} h)" for h in times_h.values()]


def summary_markdown(report: dict[str, Any]) -> str:
    """The report as a Markdown page: the command, then one table row per policy."""
    config = report["config"]
    times_h, horizon_h = report["success_times_h"], report["horizon_h"]
    headers = _time_headers(times_h, horizon_h)
    lines = [
        "# Search policies compared",
        "",
        f"`{report['command']}`",
        "",
        f"Scenario {report['scenario_name']}, device {report['device']}, {config['episodes']} "
        f"episodes (seeds {config['seed']}..{config['seed'] + config['episodes'] - 1}, the same "
        f"for every policy), horizon T = {horizon_h:.1f} h (no episode runs longer); wall time "
        f"{report['wall_s']:.0f} s. Times in hours on the mission clock; [95 % intervals]; "
        "P(t): the share of episodes found by t.",
        "",
        f"| policy | found | {' | '.join(headers)} | mean time to find | median | "
        "restricted mean | mean cost k$ | efficiency | Δ restricted mean vs circular |",
        "|---|---|" + "---|" * len(headers) + "---|---|---|---|---|---|",
    ]
    for name, p in report["policies"].items():
        t = p["time_to_find_h"]
        paired = p[f"paired_vs_{REFERENCE}"]
        found_by = " | ".join(_cell(p["success_rate"][label]) for label in times_h)
        lines.append(
            f"| {name} | {p['found']}/{p['episodes']} | {found_by} | {_cell(t['mean'])} | "
            f"{_cell(t['median'])} | {_cell(t['restricted_mean'])} | "
            f"{_cell(p['mean_cost_usd'], 1e-3, 1)} | {_cell(p['efficiency'])} | "
            f"{_cell(paired['restricted_mean_time_h'])} |"
        )
    stone = report["stone_bound"]
    bound_by = " | ".join(f"{stone['success_rate'][label]:.2f}" for label in times_h)
    fit = report["analytic_circular"]["logistic_fit"]
    lines += [
        f"| Stone bound | — | {bound_by} | — | — | ≥ {stone['mean_time_h']:.2f} | — | 1 | — |",
        "",
        EFFICIENCY_NOTE,
        "",
        f"Analytic circular search (eqs 11-15): on station at "
        f"{report['analytic_circular']['on_station_h']:.2f} h, d_max = "
        f"{report['analytic_circular']['d_max_m']:.0f} m, {report['analytic_circular']['rings']} "
        f"rings of {report['analytic_circular']['swath_width_m']:.0f} m; eq 15 spreads the "
        "probability evenly over the whole d_max circle, where the simulated targets lie in "
        f"the drift cloud. Eq 16 fitted to the simulated circular search: a = "
        f"{fit['a_per_h']:.3f} /h, b = {fit['b']:.3f} (RMSE {fit['rmse']:.3f}).",
        "",
    ]
    return "\n".join(lines)


ANALYTIC_NOTE = "eq 15 spreads the probability evenly over the whole d_max circle"


def plot_pt(report: dict[str, Any], path: Path) -> None:
    """P(t) of every policy with its 95 % band, Stone's P*(t) and the analytic circular P,
    the on-station time and the horizon marked on the time axis."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = pt_figure(report, plt)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def pt_figure(report: dict[str, Any], plt: Any) -> Any:
    """:func:`plot_pt`'s figure, not saved (its artists are what the tests read)."""
    hours = np.array(report["time_grid_h"])
    horizon_h = report["horizon_h"]
    circular = report["analytic_circular"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, p in report["policies"].items():
        (line,) = ax.plot(hours, p["pt"], label=short_name(name), lw=1.5)
        ax.fill_between(hours, *p["pt_ci95"], color=line.get_color(), alpha=0.2, lw=0)
    ax.plot(hours, report["stone_bound"]["pt"], "k--", lw=1.5, label="Stone bound P*")
    ax.plot(hours, circular["pt"], "k:", lw=1.5, label="circular, analytic S'/S (eq 15)")
    marks = (
        (circular["on_station_h"], f"on station {circular['on_station_h']:.1f} h", "on_station"),
        (horizon_h, f"horizon T = {horizon_h:.1f} h", "horizon"),
    )
    for hours_at, text, gid in marks:
        ax.axvline(hours_at, color="0.45", lw=0.9, ls="-.", gid=gid)
        ax.annotate(
            text, (hours_at, 0.98), xycoords=("data", "axes fraction"), rotation=90,
            ha="right", va="top", fontsize=8, color="0.3", gid=gid,
        )  # fmt: skip
    ax.set_xlim(0.0, min(hours[-1], math.ceil(horizon_h) + 1.0))
    ax.set_ylim(0.0, 1.0)
    ax.set_xlabel("mission clock (h)")
    ax.set_ylabel("P(found by t)")
    config = report["config"]
    ax.set_title(
        f"{report['scenario_name']}: {report['device']}, {config['episodes']} episodes per policy"
    )
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.text(0.01, 0.01, f"Analytic curve: {ANALYTIC_NOTE}.", fontsize=7, color="0.3",
             gid="analytic_note")  # fmt: skip
    fig.tight_layout(rect=(0.0, 0.03, 1.0, 1.0))
    return fig


def team_summary_markdown(report: dict[str, Any]) -> str:
    """The fleet report as a Markdown page: the command, then one table row per policy."""
    config = report["config"]
    times_h = report["success_times_h"]
    headers = _time_headers(times_h, report["horizon_h"])
    horizon = list(times_h)[-1]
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
        f"| policy | all found | {' | '.join(h.replace('P(', 'P_all(') for h in headers)} | "
        f"mean time to find all | median | {headers[-1].replace('P(', 'P_first(')} | "
        "mean time to first find | median | mean cost k$ |",
        "|---|---|" + "---|" * len(headers) + "---|---|---|---|---|---|",
    ]
    for name, p in report["policies"].items():
        every, first = p["all_found"], p["first_find"]
        found_by = " | ".join(_cell(every["success_rate"][label]) for label in times_h)
        lines.append(
            f"| {name} | {every['found']}/{p['episodes']} | {found_by} | "
            f"{_cell(every['mean_h'])} | {_cell(every['median_h'])} | "
            f"{_cell(first['success_rate'][horizon])} | {_cell(first['mean_h'])} | "
            f"{_cell(first['median_h'])} | {_cell(p['mean_cost_usd'], 1e-3, 1)} |"
        )
    return "\n".join([*lines, ""])
