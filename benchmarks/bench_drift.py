"""Drift Monte Carlo speed: particle-steps/s, 100,000 particles to rest, 1,000,000 in memory.

    python benchmarks/bench_drift.py [--repeats 7] [--scenario ionian]
    python benchmarks/bench_drift.py --opendrift [--particles 20000] [--repeats 3]

Prints medians over repeats measured in this one run (the machines are shared and noisy), the
peak resident memory of a separate process that drifts 1,000,000 particles without
trajectories, and the accuracy those speeds come at: touchdown points against solve_ivp.

``--opendrift`` instead times OpenDrift's ``OceanDrift`` (``pip install -e ".[opendrift]"``)
against our Monte Carlo in turns, in this one process, on comparable work: the same particles
released at the same places and depths, the same time step, as many steps as ours take on
average to rest, under the scenario's wind and surface current as constant fields, with a
random walk each step (ours draws white noise each step). OpenDrift's physics is simpler (the
elements are advected and sink at a constant speed; ours integrate drag, added mass and the
density profile), so the ratio measures the engines, not the models.
"""

from __future__ import annotations

import argparse
import json
import platform
import resource
import statistics
import subprocess
import sys
import time

import numba
import numpy as np
from scipy.integrate import solve_ivp

from subsearch_env import Scenario, load_scenario, simulate_drift
from subsearch_env.drift import drift_params, sample_release
from subsearch_env.drift.lanes import integrate
from subsearch_env.drift.physics import rhs
from subsearch_env.ocean import build_ocean

MEMORY_PROBE = """
import resource, sys
from subsearch_env import load_scenario, simulate_drift
scenario = load_scenario(sys.argv[1])
simulate_drift(scenario, 1000, 0)
before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
result = simulate_drift(scenario, 1_000_000, 0)
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(before / 1024, peak / 1024, result.wall_s, result.particle_steps)
"""


def touchdown_errors(scenario: Scenario, n: int = 12) -> list[float]:
    """Touchdown-point error against solve_ivp (DOP853, rtol 1e-10) over distance drifted, for
    n noise-free particles that cannot glide (the deterministic ODE scipy can integrate too)."""
    quiet = scenario.replace(
        sea=scenario.sea.replace(seafloor_friction=2.0),
        uncertainty=scenario.uncertainty.replace(noise_intensity=0.0),
    )
    ocean = build_ocean(quiet)
    params = drift_params(quiet, ocean)
    state0, forcing = sample_release(quiet, ocean, n, np.random.default_rng(3))
    final = integrate(state0, forcing, params, seed=0)[0]

    def touch(t: float, y: np.ndarray) -> float:
        return y[2] - float(ocean.depth_at(y[0], y[1]))

    touch.terminal, touch.direction = True, 1
    errors = []
    for i in range(n):
        sol = solve_ivp(
            lambda t, y, f=forcing[i : i + 1]: rhs(t, y.reshape(6, 1), f, params).ravel(),
            (0.0, quiet.integration.max_time_s),
            state0[i],
            method="DOP853",
            rtol=1e-10,
            atol=1e-9,
            events=touch,
        )
        point = sol.y_events[0][0][:3]
        errors.append(np.linalg.norm(final[i, :3] - point) / np.linalg.norm(point - state0[i, :3]))
    return errors


def _opendrift_rate(scenario: Scenario, ours, steps: int) -> float:  # noqa: ANN001 - DriftResult
    """Particle-steps/s of OceanDrift on ``ours``' release: ``steps`` steps of the scenario's dt."""
    import logging
    from datetime import datetime, timedelta

    from opendrift.models.oceandrift import OceanDrift
    from opendrift.readers.reader_constant import Reader

    sea, dt_s = scenario.sea, scenario.integration.dt_s
    current, wind = sea.current, sea.wind
    toward, wind_from = np.radians(current.toward_deg), np.radians(wind.from_deg)
    release, final = ours.release_m, ours.final_m
    rested = np.isfinite(ours.time_to_rest_s)
    sink_mps = float(np.mean(final[rested, 2] - release[rested, 2]) / (steps * dt_s))
    frame = build_ocean(scenario).frame
    lat, lon = frame.to_latlon(release[:, 0], release[:, 1])
    model = OceanDrift(loglevel=logging.CRITICAL)
    model.set_config("general:use_auto_landmask", False)
    model.add_reader(
        Reader(
            {  # OpenDrift's x is east, y north
                "x_sea_water_velocity": current.speed_mps * float(np.sin(toward)),
                "y_sea_water_velocity": current.speed_mps * float(np.cos(toward)),
                "x_wind": -wind.speed_10m_mps * float(np.sin(wind_from)),
                "y_wind": -wind.speed_10m_mps * float(np.cos(wind_from)),
                "land_binary_mask": 0,
                "horizontal_diffusivity": 0.1,  # m^2/s: a random walk each step
                # below every element at the end, so that all n stay active for all the steps
                "sea_floor_depth_below_sea_level": float(final[:, 2].max()) + 1000.0,
            }
        )
    )
    model.seed_elements(
        lon=lon, lat=lat, z=-release[:, 2], time=datetime(2026, 1, 1), terminal_velocity=-sink_mps
    )
    duration = timedelta(seconds=steps * dt_s)
    start = time.perf_counter()
    model.run(duration=duration, time_step=dt_s, time_step_output=duration)
    wall_s = time.perf_counter() - start
    if model.num_elements_active() != ours.n_particles:
        raise RuntimeError("OpenDrift deactivated elements: its particle-steps are not n x steps")
    return ours.n_particles * model.steps_calculation / wall_s


def opendrift_report(scenario: Scenario, n: int, repeats: int) -> dict:
    """Ours and OpenDrift in turns on the same n particles; medians of particle-steps/s."""
    try:
        import opendrift
    except ImportError as exc:
        raise SystemExit(
            f"--opendrift needs OpenDrift: pip install -e '.[opendrift]' ({exc})"
        ) from None
    simulate_drift(scenario, 100, 0)  # compiles, or loads the cached machine code
    ours_rates, theirs_rates = [], []
    for repeat in range(repeats):
        ours = simulate_drift(scenario, n, repeat)
        ours_rates.append(ours.particle_steps / ours.wall_s)
        steps = round(ours.particle_steps / n)
        theirs_rates.append(_opendrift_rate(scenario, ours, steps))
    ratios = [a / b for a, b in zip(ours_rates, theirs_rates)]
    return {
        "machine": f"{platform.machine()}, {numba.get_num_threads()} numba threads",
        "scenario": scenario.name,
        "particles": n,
        "steps_per_particle": steps,
        "dt_s": scenario.integration.dt_s,
        "opendrift_version": opendrift.__version__,
        "ours_particle_steps_per_s_median": f"{statistics.median(ours_rates) / 1e6:.2f} M",
        "opendrift_particle_steps_per_s_median": f"{statistics.median(theirs_rates) / 1e6:.3f} M",
        "ours_over_opendrift_median": round(statistics.median(ratios), 1),
        "ours_over_opendrift_all": [round(r, 1) for r in ratios],
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--scenario", default="ionian")
    parser.add_argument(
        "--opendrift", action="store_true", help="time OpenDrift's OceanDrift beside ours"
    )
    parser.add_argument("--particles", type=int, default=20_000, help="for --opendrift")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario)
    if args.opendrift:
        if args.particles < 1 or args.repeats < 1:
            parser.error("--particles and --repeats: must be integers >= 1")
        print(json.dumps(opendrift_report(scenario, args.particles, args.repeats), indent=2))
        return

    compile_start = time.perf_counter()
    simulate_drift(scenario, 100, 0)  # compiles, or loads the cached machine code
    warmup_s = time.perf_counter() - compile_start

    walls, rates = [], []
    for repeat in range(args.repeats):
        result = simulate_drift(scenario, 100_000, repeat)
        walls.append(result.wall_s)
        rates.append(result.particle_steps / result.wall_s)
    rest = result.rest_counts()

    probe = subprocess.run(
        [sys.executable, "-c", MEMORY_PROBE, args.scenario],
        check=True,
        capture_output=True,
        text=True,
    )
    base_mib, peak_mib, wall_1m, steps_1m = map(float, probe.stdout.split())
    report = {
        "machine": f"{platform.machine()}, {numba.get_num_threads()} threads",
        "scenario": args.scenario,
        "first_call_s": round(warmup_s, 2),
        "100k_to_rest_wall_s_median": round(statistics.median(walls), 3),
        "100k_to_rest_wall_s_all": [round(w, 3) for w in walls],
        "particle_steps_per_s_median": round(statistics.median(rates) / 1e6, 1),
        "particle_steps_per_particle": round(result.particle_steps / result.n_particles, 1),
        "rest_counts_100k": rest,
        "1M_wall_s": round(wall_1m, 2),
        "1M_particle_steps_per_s": round(steps_1m / wall_1m / 1e6, 1),
        "1M_peak_rss_mib": round(peak_mib, 0),
        "1M_rss_before_mib": round(base_mib, 0),
        "this_process_peak_rss_mib": round(
            resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, 0
        ),
    }
    for dynamics in ("physical", "paper"):
        sub = scenario.submersible.replace(dynamics=dynamics)
        errors = touchdown_errors(scenario.replace(submersible=sub))
        report[f"touchdown_error_vs_solve_ivp_{dynamics}_pct"] = {
            "median": round(100 * float(np.median(errors)), 4),
            "max": round(100 * max(errors), 4),
        }
    report["particle_steps_per_s_median"] = f"{report['particle_steps_per_s_median']} M"
    report["1M_particle_steps_per_s"] = f"{report['1M_particle_steps_per_s']} M"
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
