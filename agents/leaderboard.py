"""The leaderboard's statistics and files: leaderboard.json, leaderboard.md, leaderboard.png.

The suite's runs (:mod:`.benchmark`) give, per scenario s and policy p, n episodes' restricted
times r[s, p, k] = min(time to find, T_s) in hours (an unfound episode counts the horizon T_s)
and whether each was found; per scenario Stone's bound b_s on the restricted mean. From them:

- ``restricted_mean_h`` of (s, p): the mean of r[s, p, :];
- ``geomean_ratio_to_bound``: exp(mean_s log(restricted_mean[s, p] / b_s)), >= 1 since b_s is
  a lower bound; a geometric mean, so that every scenario weighs alike whatever its scale;
- ``mean_restricted_h``: the mean over all episodes of the suite; ``found_fraction``: the share
  of them found;
- ``wins_vs_<reference>``: the scenarios where the policy's restricted mean is below the
  reference's (the reference never wins against itself);
- ``worse_than_circular_99`` (where ``circular`` ran): the scenarios on which the policy is
  slower than the circular search with the paired 99 % interval over that scenario's episodes
  wholly above 0 (:func:`worse_scenarios`);
- ``paired_vs_<reference>``: the mean over all episodes of r[s, p, k] - r[s, ref, k] (the same
  episodes: common random numbers), with a 95 % cluster-bootstrap interval: scenarios are
  resampled with replacement, each keeping its episodes' paired differences, so the interval
  holds the variation between scenarios as well as within them (:func:`.stats.paired_difference`
  on the scenario means; every scenario has n episodes, so their mean is the episodes' mean).

leaderboard.md and leaderboard.png are drawn from the JSON alone, so a leaderboard.json on disk
can be redrawn (:func:`write_leaderboard`).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from subsearch_env.atomic import atomic_path, write_text

from .reports import _cell, prepare_output_dir
from .stats import paired_difference, paired_interval

__all__ = [
    "LEADERBOARD_FILES",
    "SCHEMA",
    "ScenarioRun",
    "worse_scenarios",
    "leaderboard_markdown",
    "plot_ratios",
    "scenario_entry",
    "suite_statistics",
    "write_leaderboard",
]

SCHEMA = "subsearch-leaderboard/1"
_BOUND_NOTE = {
    False: "Bound: Stone's restricted-mean bound of the scenario's prior and device, Brown's "
    "for a moving target (agents/bounds.py), each an optimum over effort allocations that "
    "ignores the searcher's path: a ratio of 1 would be a search as good as any can be.",
    True: "Bound: min(1, K sum_a P*_a(t)) integrated over the horizon, a valid but loose lower "
    "bound for a fleet (agents/benchmark.py): its ratios compare policies, not distances to an "
    "optimum.",
}
LEADERBOARD_FILES = ("leaderboard.json", "leaderboard.md", "leaderboard.png")


@dataclass(frozen=True, eq=False)
class ScenarioRun:
    """One scenario's episodes: every policy's restricted times (h) and finds, the same n
    episodes for each, and Stone's bound on the restricted mean (h; None where none applies)."""

    id: str
    sea: str
    bound_h: float | None
    restricted_h: dict[str, NDArray[np.float64]]  # name -> (n,)
    found: dict[str, NDArray[np.bool_]]  # name -> (n,)
    timing_s: dict[str, Any]  # wall seconds by part: cloud, env, bound, load, episodes

    def __post_init__(self) -> None:
        sizes = {a.size for a in (*self.restricted_h.values(), *self.found.values())}
        if len(sizes) != 1:
            raise ValueError(f"scenario {self.id}: every policy must have the same episodes")


def scenario_entry(run: ScenarioRun) -> dict[str, Any]:
    """A scenario's entry of leaderboard.json."""
    return {
        "id": run.id,
        "sea": run.sea,
        "bound_h": run.bound_h,
        "policies": {
            name: {
                "restricted_mean_h": float(times.mean()),
                "found": int(run.found[name].sum()),
                "episodes": int(times.size),
                "restricted_h": [round(float(t), 6) for t in times],  # episode by episode
            }
            for name, times in run.restricted_h.items()
        },
    }


def suite_statistics(
    restricted_h: Mapping[str, NDArray],
    found: Mapping[str, NDArray],
    bound_h: Sequence[float | None],
    reference: str,
    resamples: int = 2000,
    seed: int = 0,
) -> dict[str, dict[str, Any]]:
    """leaderboard.json's ``policies`` (module docstring): ``restricted_h`` and ``found`` map
    each policy to its (S, n) episodes (S scenarios, n episodes each, the same for every
    policy); ``bound_h`` (S,) each scenario's bound, None where it has none."""
    means = {name: np.asarray(r, dtype=np.float64).mean(axis=1) for name, r in restricted_h.items()}
    bounds = np.array([np.nan if b is None else b for b in bound_h], dtype=np.float64)
    if not np.all(bounds > 0.0):  # NaN too: a ratio needs every scenario's bound
        bounds = None
    ref = means[reference]
    table: dict[str, dict[str, Any]] = {}
    for name, mean in means.items():
        ratio = None if bounds is None else float(np.exp(np.mean(np.log(mean / bounds))))
        hits = np.asarray(found[name], dtype=bool)
        table[name] = {
            "geomean_ratio_to_bound": ratio,
            "mean_restricted_h": float(np.mean(restricted_h[name])),
            "found_fraction": float(hits.mean()),
            f"wins_vs_{reference}": int((mean < ref).sum()),
            f"paired_vs_{reference}": paired_difference(mean, ref, resamples, seed),
        }
    return table


def worse_scenarios(
    restricted_h: Mapping[str, NDArray], ids: Sequence[str], against: str, level: float = 0.99,
    resamples: int = 2000, seed: int = 0,
) -> dict[str, list[str]]:  # fmt: skip
    """Per policy, the scenarios on which it is slower than ``against`` with the paired
    ``level`` interval (episodes resampled, each pair together) wholly above 0."""
    reference = np.asarray(restricted_h[against], dtype=np.float64)
    worse: dict[str, list[str]] = {}
    for name, times in restricted_h.items():
        times = np.asarray(times, dtype=np.float64)
        worse[name] = [
            ids[s]
            for s in range(times.shape[0])
            if name != against
            and paired_interval(times[s], reference[s], level, resamples, seed + s)[0] > 0.0
        ]
    return worse


def _ordered(report: dict[str, Any]) -> list[str]:
    """The policies best first: by geomean ratio to the bound, else by mean restricted time."""
    policies = report["policies"]

    def key(name: str) -> tuple[float, float]:
        ratio = policies[name]["geomean_ratio_to_bound"]
        return (math.inf if ratio is None else ratio, policies[name]["mean_restricted_h"])

    return sorted(policies, key=key)


def leaderboard_markdown(report: dict[str, Any]) -> str:
    """The leaderboard as a Markdown page: provenance, then one row per policy, best first."""
    reference = report["reference"]
    n_scenarios = len(report["scenarios"])
    what = "every lost submersible found" if report["fleet"] else "the find"
    lines = [
        f"# Leaderboard: suite {report['suite']} v{report['suite_version']}",
        "",
        f"`{report['command']}`",
        "",
        f"{n_scenarios} scenarios x {report['episodes_per_scenario']} episodes (the same for "
        f"every policy), {report['cloud_particles']:,} cloud particles; code "
        f"{report['code_version']}, suite file sha256 {report['suite_sha256'][:12]}; wall time "
        f"{report['wall_s']:.0f} s. Restricted mean: E[min(time to {what}, horizon)], an "
        "unfound episode counting the horizon, hours on the mission clock; [95 % intervals, "
        "resampling scenarios].",
        "",
        f"| rank | policy | geomean ratio to bound | mean restricted (h) | found | "
        f"wins vs {reference} | Δ restricted vs {reference} (h) |",
        "|---|---|---|---|---|---|---|",
    ]
    for rank, name in enumerate(_ordered(report), start=1):
        p = report["policies"][name]
        ratio = p["geomean_ratio_to_bound"]
        lines.append(
            f"| {rank} | {name} | {'—' if ratio is None else f'{ratio:.3f}'} | "
            f"{p['mean_restricted_h']:.2f} | {p['found_fraction']:.1%} | "
            f"{p[f'wins_vs_{reference}']}/{n_scenarios} | {_cell(p[f'paired_vs_{reference}'])} |"
        )
    worse = {
        name: p["worse_than_circular_99"]
        for name, p in report["policies"].items()
        if p.get("worse_than_circular_99")
    }
    if any("worse_than_circular_99" in p for p in report["policies"].values()):
        shown = "; ".join(f"{n}: {', '.join(ids)}" for n, ids in worse.items()) or "none"
        lines += ["", "Slower than circular on a scenario, its paired 99 % interval over the "
                  f"episodes wholly above 0: {shown}."]  # fmt: skip
    lines += ["", _BOUND_NOTE[report["fleet"]], ""]
    return "\n".join(lines)


def _ratios(report: dict[str, Any], name: str) -> NDArray[np.float64]:
    """A policy's restricted mean over the bound, scenario by scenario (NaN: no bound)."""
    return np.array(
        [
            np.nan if s["bound_h"] is None else s["policies"][name]["restricted_mean_h"] / bound
            for s in report["scenarios"]
            for bound in [s["bound_h"]]
        ]
    )


def plot_ratios(report: dict[str, Any], path: Path) -> None:
    """Each policy's ratio to the bound across scenarios: a box (5-95 % whiskers) over the
    scenarios' points, the policies best first."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FuncFormatter

    names = _ordered(report)
    shown = [d[np.isfinite(d)] for d in (_ratios(report, name) for name in names)]
    fig, ax = plt.subplots(figsize=(1.6 + 1.1 * len(names), 5))
    if all(d.size for d in shown):
        ax.boxplot(shown, whis=(5, 95), showfliers=False, widths=0.6)
        jitter = np.random.default_rng(0)  # the points' spread only, never a figure
        for column, d in enumerate(shown, start=1):
            ax.plot(column + jitter.uniform(-0.18, 0.18, d.size), d, ".", ms=3, alpha=0.5)
        ax.axhline(1.0, color="k", ls="--", lw=1)
        ax.set_yscale("log")
        plain = FuncFormatter(lambda value, _: f"{value:g}")
        ax.yaxis.set_major_formatter(plain)
        ax.yaxis.set_minor_formatter(plain)
    else:
        ax.text(0.5, 0.5, "no bound for these scenarios", ha="center", transform=ax.transAxes)
    ax.set_xticks(range(1, len(names) + 1), names, rotation=20, ha="right")
    ax.set_ylabel("restricted mean / Stone's bound, per scenario")
    ax.set_title(
        f"suite {report['suite']} v{report['suite_version']}: {len(report['scenarios'])} "
        f"scenarios x {report['episodes_per_scenario']} episodes, best first"
    )
    ax.grid(alpha=0.3, axis="y", which="both")
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def write_leaderboard(report: dict[str, Any], out: str | Path) -> list[Path]:
    """Write :data:`LEADERBOARD_FILES` of a leaderboard.json report into ``out``."""
    out = prepare_output_dir(out)
    results, table, figure = (out / name for name in LEADERBOARD_FILES)
    write_text(results, json.dumps(report, indent=2) + "\n")
    write_text(table, leaderboard_markdown(report))
    plot_ratios(report, figure)
    return [results, table, figure]
