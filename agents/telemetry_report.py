"""The telemetry study's files: telemetry.json, telemetry.md and telemetry.png.

Both the markdown and the figure are drawn from the JSON alone (:mod:`.telemetry` writes it),
so a telemetry.json on disk can be redrawn with :func:`write_telemetry`.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from subsearch_env.atomic import atomic_path, write_text

from .reports import prepare_output_dir

__all__ = ["TELEMETRY_FILES", "plot_telemetry", "telemetry_markdown", "write_telemetry"]

TELEMETRY_FILES = ("telemetry.json", "telemetry.md", "telemetry.png")


def _duration(seconds: float) -> str:
    """60 -> "1 min", 5400 -> "1.5 h"."""
    if seconds < 3600.0:
        return f"{seconds / 60.0:g} min"
    return f"{seconds / 3600.0:g} h"


def _stat(value: dict[str, Any], digits: int = 2) -> str:
    """``{"value", "ci95"}`` as "x [low, high]"; a dash where it does not exist."""
    if value["value"] is None:
        return "—"
    low, high = value["ci95"]
    if low is None or high is None:
        return f"{value['value']:.{digits}f}"
    return f"{value['value']:.{digits}f} [{low:.{digits}f}, {high:.{digits}f}]"


def _money(value: dict[str, Any]) -> str:
    low, high = value["ci95"]
    return f"${value['value']:,.0f} [{low:,.0f}, {high:,.0f}]"


def _cases_line(report: dict[str, Any]) -> str:
    cases = report["cases"]
    config = report["config"]
    if len(cases) == 1:
        case = cases[0]
        where = f"Scenario {case['id']} ({case['sea']}), searched by the {case['device']}"
    else:
        devices = sorted({c["device"] for c in cases})
        where = (
            f"The first {len(cases)} entries of suite {config['suite']} "
            f"({', '.join(devices)}; intervals resample scenarios)"
        )
    seeds = report["episode_seeds"]
    return (
        f"{where}; {config['episodes']} episodes a cell (seeds {seeds[0]}..{seeds[1]}, the "
        f"same in every cell), {config['cloud_particles']:,} Monte Carlo particles; position "
        f"fix error {config['position_error_m']:g} m, reported depth "
        f"{config['depth_error_m']:g} m, heading {config['heading_error_deg']:g}°, speed "
        f"{config['speed_error_mps']:g} m/s, current "
        f"{100 * config['current_speed_error_rel']:g} % and {config['current_dir_error_deg']:g}° "
        "(1 sigma; what a set does not report keeps the scenario's spread). Wall time "
        f"{report['wall_s']:.0f} s on {report['workers']} worker(s); code "
        f"{report['code_version']}."
    )


def _hourly_line(report: dict[str, Any]) -> str:
    costs = sorted({(c["device"], c["hourly_cost_usd"]) for c in report["cases"]})
    listed = ", ".join(f"the {name}'s ${usd:,.0f}/h" for name, usd in costs)
    return f"Money is search hours times the device's hourly cost (devices.yaml: {listed})."


def _plain_words(report: dict[str, Any]) -> list[str]:
    """What the longest interval costs against the shortest, and what richer reports save."""
    rows = report["rows"]
    policies = report["policies"]
    intervals = sorted({r["interval_s"] for r in rows})
    labels = list(dict.fromkeys(r["label"] for r in rows))
    shortest, longest = intervals[0], intervals[-1]
    lines = []
    for label in labels:
        row = next(r for r in rows if r["label"] == label and r["interval_s"] == longest)
        costs = "; ".join(
            f"{name} {_stat(row['vs_shortest_interval_h'][name])} h, "
            f"{_money(row['vs_shortest_interval_usd'][name])}"
            for name in policies
        )
        lines.append(
            f"- Reporting {label} every {_duration(longest)} instead of every "
            f"{_duration(shortest)} changes the restricted mean time to find by: {costs}."
        )
    for label in labels[1:]:
        gains = []
        for interval_s in intervals:
            row = next(r for r in rows if r["label"] == label and r["interval_s"] == interval_s)
            best = min(policies, key=lambda n: row["restricted_mean_h"][n]["value"] or 1e300)
            gains.append(
                f"{_duration(interval_s)}: {_stat(row['vs_first_reports_h'][best])} h ({best})"
            )
        lines.append(
            f"- Adding to the reports ({label} against {labels[0]}), at each interval, for its "
            f"fastest policy: {'; '.join(gains)}."
        )
    lines.append(
        "- Negative: faster. Intervals are paired 95 % bootstrap ones over the same seeds; an "
        "interval that holds 0 is no measured difference."
    )
    return lines


def telemetry_markdown(report: dict[str, Any]) -> str:
    """telemetry.md: provenance, the table of cells, and what an interval costs in words."""
    policies = report["policies"]
    head = (
        "| reports | interval | 95 % radius (km) | 90 % area (km²) | bound (h) | "
        + " | ".join(f"{name} (h)" for name in policies)
        + " |"
    )
    lines = [
        "# Telemetry: what the submersible reports, and how often",
        "",
        f"`{report['command']}`",
        "",
        _cases_line(report),
        "",
        "Per cell: the resting cloud's 95 % radius about its mean and the area of its 90 % "
        "containment region (the fewest belief-grid cells holding 90 % of it), Stone's bound "
        "on the restricted mean, and each policy's restricted mean time to find, "
        "E[min(time, T)] on the mission clock, with a 95 % bootstrap interval.",
        "",
        head,
        "|" + "---|" * (5 + len(policies)),
    ]
    for row in report["rows"]:
        cells = [
            row["label"], _duration(row["interval_s"]), f"{row['radius_p95_m'] / 1e3:.2f}",
            f"{row['containment90_km2']:.2f}", f"{row['bound_h']:.2f}",
            *(_stat(row["restricted_mean_h"][name]) for name in policies),
        ]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    shortest = _duration(min(r["interval_s"] for r in report["rows"]))
    lines += [
        "", "## What an interval costs", "",
        f"Each interval against reports every {shortest} (the same report set): the change in "
        "the restricted mean time to find, hours, and in the search device's money.", "",
        "| reports | interval | "
        + " | ".join(f"{name}: h | {name}: $" for name in policies) + " |",
        "|" + "---|" * (2 + 2 * len(policies)),
    ]  # fmt: skip
    for row in report["rows"]:
        cells = [row["label"], _duration(row["interval_s"])]
        for name in policies:
            cells += [
                _stat(row["vs_shortest_interval_h"][name]),
                _money(row["vs_shortest_interval_usd"][name]),
            ]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", *_plain_words(report), "", _hourly_line(report)]
    if report["skipped"]:
        lines += ["", "Left out (a cell could not be built):"]
        lines += [f"- {s['id']}: {s['error']}" for s in report["skipped"]]
    return "\n".join(lines) + "\n"


def plot_telemetry(report: dict[str, Any], path: Path) -> None:
    """Restricted mean time to find against the interval: a panel per policy, a line per
    report set with its 95 % interval, Stone's bound dashed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import NullLocator

    policies = report["policies"]
    intervals = sorted({r["interval_s"] for r in report["rows"]})
    labels = list(dict.fromkeys(r["label"] for r in report["rows"]))
    fig, axes = plt.subplots(
        1, len(policies), figsize=(4.2 * len(policies), 4.2), sharey=True, squeeze=False
    )
    for ax, name in zip(axes[0], policies):
        for k, label in enumerate(labels):
            rows = sorted(
                (r for r in report["rows"] if r["label"] == label), key=lambda r: r["interval_s"]
            )
            x = [r["interval_s"] / 60.0 for r in rows]
            stats = [r["restricted_mean_h"][name] for r in rows]
            y = [s["value"] for s in stats]
            low = [v - (s["ci95"][0] if s["ci95"][0] is not None else v) for v, s in zip(y, stats)]
            high = [(s["ci95"][1] if s["ci95"][1] is not None else v) - v for v, s in zip(y, stats)]
            color = f"C{k}"
            ax.errorbar(x, y, yerr=[low, high], marker="o", ms=4, capsize=3, color=color,
                        label=label)  # fmt: skip
            ax.plot(x, [r["bound_h"] for r in rows], ls="--", lw=1, color=color,
                    label=f"Stone's bound, {label}")  # fmt: skip
        ax.set_xscale("log")
        ax.set_xticks([s / 60.0 for s in intervals], [_duration(s) for s in intervals])
        ax.xaxis.set_minor_locator(NullLocator())
        ax.set_xlabel("report interval")
        ax.set_title(name)
        ax.tick_params(axis="x", labelrotation=45)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("restricted mean time to find (h)")
    axes[0][0].legend(fontsize=7)
    cases = report["cases"]
    suite = report["config"]["suite"]
    where = cases[0]["id"] if len(cases) == 1 else f"{len(cases)} scenarios of {suite}"
    fig.suptitle(f"telemetry interval and reports: {where}, 95 % intervals", fontsize=10)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=120)
    plt.close(fig)


def write_telemetry(report: dict[str, Any], out: str | Path) -> list[Path]:
    """Write :data:`TELEMETRY_FILES` of a telemetry.json report into ``out``."""
    out = prepare_output_dir(out)
    results, table, figure = (out / name for name in TELEMETRY_FILES)
    write_text(results, json.dumps(report, indent=2) + "\n")
    write_text(table, telemetry_markdown(report))
    plot_telemetry(report, figure)
    return [results, table, figure]
