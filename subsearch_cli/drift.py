"""``subsearch drift``: the Monte Carlo of the submersible's resting positions.

    subsearch drift --scenario ionian --particles 100000 --seed 0 --out runs/drift [--geojson]

writes ``cloud.npz``, ``summary.json`` and ``drift.png`` into ``--out`` and prints a summary;
with ``--geojson`` also ``containment.geojson`` (the last known position, the host ship and the
50/90/95 % containment regions) and ``probability_grid.geojson`` (the cloud's probability
grid), in WGS84 lon/lat (:mod:`subsearch_env.geo`), each with its KML twin for Google Earth
(:mod:`subsearch_env.kml`). ``cloud.npz`` records the scenario's
sha256, the seed, the particle count and the drift code's stamp, so that ``subsearch evaluate
--scenario ionian --cloud runs/drift/cloud.npz`` can search it without drifting again.
"""

from __future__ import annotations

import argparse
import json

from .args import positive_int, seed, writable_dir

__all__ = ["add_arguments", "run"]


def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The options of ``subsearch drift``."""
    parser.add_argument("--scenario", default="ionian", help="shipped scenario name or YAML path")
    parser.add_argument(
        "--particles", type=positive_int, default=100_000, help="Monte Carlo particles"
    )
    parser.add_argument("--seed", type=seed, default=0, help="the Monte Carlo's seed")
    parser.add_argument("--trajectories", type=int, default=12, help="tracks kept for the map")
    parser.add_argument(
        "--out", type=writable_dir, required=True, help="folder for cloud.npz and the map"
    )
    parser.add_argument(
        "--geojson",
        action="store_true",
        help="also write containment.geojson and probability_grid.geojson (WGS84 lon/lat) "
        "and their KML twins",
    )


def run(args: argparse.Namespace) -> int:
    from subsearch_env import load_scenario
    from subsearch_env.drift import simulate_drift
    from subsearch_env.drift.containment import probability_grid
    from subsearch_env.drift.plot import plot_drift

    scenario = load_scenario(args.scenario)
    result = simulate_drift(
        scenario,
        args.particles,
        args.seed,
        n_trajectories=args.trajectories,
        progress=args.particles >= 200_000,
    )
    result.save(args.out)
    grid = probability_grid(result.final_m)
    written = [args.out / name for name in ("cloud.npz", "summary.json", "drift.png")]
    plot_drift(result, written[-1], grid=grid)
    if args.geojson:
        written += _write_geojson(result, grid, args.out)
    summary = result.summary()
    shown = ("n_particles", "last_known_position", "mean_position_deg", "rest_counts")
    shown += ("radius_p95_m", "wall_s", "particle_steps")
    print(json.dumps({k: summary[k] for k in shown}))
    print(f"wrote {', '.join(map(str, written))}")
    return 0


def _write_geojson(result, grid, out):  # noqa: ANN001, ANN202
    """The GeoJSON products and their KML twins."""
    from subsearch_env.geo import drift_collection, grid_collection, write_geojson
    from subsearch_env.kml import write_kml

    written = []
    for name, collection in (
        ("containment", drift_collection(result.scenario, grid, result.final_m)),
        ("probability_grid", grid_collection(result.scenario, grid)),
    ):
        written.append(write_geojson(out / f"{name}.geojson", collection))
        written.append(write_kml(out / f"{name}.kml", collection))
    return written
