"""team_pt.png: the fleet evaluation's P(t), read from team_results.json alone.

Each fleet policy's share of episodes with every target found by t, and with the first target
found by t (the same curve when one target is lost), each with its pointwise 95 % Wilson band,
the horizon marked.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np

from subsearch_env.atomic import atomic_path

from .policies import short_name

__all__ = ["TEAM_PT_FILE", "plot_team_pt", "scenario_label", "team_pt_figure", "team_pt_title"]

TEAM_PT_FILE = "team_pt.png"


def scenario_label(scenario: str) -> str:
    """A scenario as a figure names it: a shipped name as it is, a YAML by its file's stem."""
    return Path(scenario).stem if Path(scenario).suffix else scenario


def team_pt_title(report: dict[str, Any]) -> str:
    config = report["config"]
    targets = report["n_targets"]
    return (
        f"{scenario_label(config['scenario'])}, fleet {', '.join(report['devices'])}, "
        f"{targets} target{'s' if targets != 1 else ''}: {config['episodes']} episodes per policy"
    )


def plot_team_pt(report: dict[str, Any], path: Path) -> None:
    """Write :func:`team_pt_figure` of ``report`` to ``path`` (PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig = team_pt_figure(report)
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, dpi=120)
    finally:
        plt.close(fig)


def team_pt_figure(report: dict[str, Any]):  # noqa: ANN201 - a matplotlib Figure
    """P(every target found by t) and P(first target found by t) of every fleet policy (the
    caller closes the figure)."""
    import matplotlib.pyplot as plt

    hours = np.array(report["time_grid_h"])
    several = report["n_targets"] > 1
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, p in report["policies"].items():
        every = "every target found" if several else "found"
        (line,) = ax.plot(hours, p["all_found"]["pt"], lw=1.5, label=f"{short_name(name)}: {every}")
        ax.fill_between(hours, *p["all_found"]["pt_ci95"], color=line.get_color(), alpha=0.2, lw=0)
        if several:
            ax.plot(hours, p["first_find"]["pt"], lw=1.2, ls="--", color=line.get_color(),
                    label=f"{short_name(name)}: first target found")  # fmt: skip
            ax.fill_between(hours, *p["first_find"]["pt_ci95"], color=line.get_color(),
                            alpha=0.1, lw=0)  # fmt: skip
    horizon_h = report["horizon_h"]
    ax.axvline(horizon_h, color="0.4", lw=1, ls=":", label=f"horizon {horizon_h:.1f} h")
    ax.set_xlim(0.0, min(hours[-1], math.ceil(horizon_h) + 1.0))
    ax.set_ylim(0.0, 1.0)
    ax.set_xlabel("mission clock (h)")
    ax.set_ylabel("P(found by t)")
    ax.set_title(team_pt_title(report))
    ax.grid(alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    return fig
