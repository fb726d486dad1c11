"""The main job on the default scenario: drift cloud -> device ranking -> policy comparison.

    subsearch demo --out runs/demo

runs the drift Monte Carlo of the Ionian default (``drift.png``, ``cloud.npz``,
``summary.json``), the EWM-TOPSIS device ranking (``devices.json``), then ``subsearch
evaluate`` of the paper's circular search, the IAMSAR patterns, greedy, the receding-horizon
planner and the shipped generalist PPO policy (``ppo_generalist.zip``, one policy for every
sea and device, on SubSearch-v1) on common episodes (``results.json``, ``pt.png``,
``summary.md``), and prints where they are and the headline comparison.
"""

from __future__ import annotations

import json
from pathlib import Path

from subsearch_env import load_scenario, simulate_drift
from subsearch_env.atomic import write_text
from subsearch_env.drift.plot import plot_drift
from subsearch_env.search.devices import rank_devices

from .evaluation import evaluate
from .policies import short_name

__all__ = ["SHIPPED_PPO", "run_demo"]

SHIPPED_PPO = Path(__file__).resolve().parent / "models" / "ppo_generalist.zip"
HEURISTICS = ("circular", "expanding_square", "sector", "parallel_sweep", "greedy", "planner")


def run_demo(out: Path, *, particles: int = 100_000, episodes: int = 500, seed: int = 0) -> dict:
    """The whole story into ``out``; returns the headline figures."""
    out.mkdir(parents=True, exist_ok=True)
    scenario = load_scenario("ionian")
    print(f"== 1/3 drift Monte Carlo: {particles:,} particles, scenario {scenario.name} ==")
    cloud = simulate_drift(scenario, particles, seed, n_trajectories=12, progress=True)
    cloud.save(out)
    plot_drift(cloud, out / "drift.png")
    drift = cloud.summary()
    print(
        f"   at rest: {drift['rest_counts']}, 95 % radius {drift['radius_p95_m']:.0f} m, "
        f"{drift['wall_s']:.2f} s"
    )

    print("== 2/3 search devices by EWM-TOPSIS (paper §4) ==")
    ranking = rank_devices()
    closeness = dict(zip(ranking.alternatives, ranking.closeness.tolist()))
    ranked = [{"device": name, "closeness": closeness[name]} for name in ranking.ranking]
    write_text(out / "devices.json", json.dumps(ranked, indent=2) + "\n")
    print("   " + ", ".join(f"{r['device']} {r['closeness']:.3f}" for r in ranked[:3]))

    policies = list(HEURISTICS)
    if SHIPPED_PPO.is_file():
        policies.append(f"ppo:{SHIPPED_PPO}")
    print(f"== 3/3 evaluation: {', '.join(p.split(':')[0] for p in policies)} x {episodes} ==")
    result = evaluate(",".join(policies), scenario="ionian", episodes=episodes, seed=seed, out=out)
    report = result.report
    circular = report["policies"]["circular"]["time_to_find_h"]["restricted_mean"]["value"]
    horizon = list(report["success_times_h"])[-1]  # the horizon's key, the last
    headline = {
        name: {
            "restricted_mean_h": entry["time_to_find_h"]["restricted_mean"]["value"],
            "found_by_horizon": entry["success_rate"][horizon]["value"],
            "vs_circular": entry["time_to_find_h"]["restricted_mean"]["value"] / circular,
        }
        for name, entry in report["policies"].items()
    }
    bound = report["stone_bound"]
    print(
        f"\nwrote {out}/: drift.png, cloud.npz, summary.json, devices.json, results.json, "
        "pt.png, summary.md"
    )
    horizon_h = report["horizon_h"]
    print(
        f"headline (restricted mean time-to-find over the device's horizon T = {horizon_h:.1f} h;"
        " x circular):"
    )
    for name, figures in headline.items():
        print(
            f"   {short_name(name):>22}: {figures['restricted_mean_h']:5.2f} h "
            f"({figures['vs_circular']:.2f}x), found by T {figures['found_by_horizon']:.0%}"
        )
    print(f"   {'Stone bound':>22}: >= {bound['mean_time_h']:.2f} h")
    return headline
