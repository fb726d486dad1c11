"""The Monte Carlo of resting positions (paper §7.4.1): uncertainty in, a cloud out."""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import atomic_path, write_text
from ..config import ConfigError
from ..ocean import LocalFrame, Ocean, build_ocean
from ..resources import check_bytes
from ..scenario import Scenario
from .lanes import integrate
from .physics import Constants, DriftParams
from .provenance import kernel_stamp, scenario_digest
from .step import STATUS_NAMES

__all__ = ["DriftResult", "drift_params", "release_draws", "sample_release", "simulate_drift"]

_CHUNK = 1 << 16  # particles per compiled call: bounds memory and paces the progress bar
# A particle's arrays: release, forcing, final and the kernel's copy (6 float64 each), the
# results and their copies, and numpy's temporaries while drawing the release.
PARTICLE_BYTES = 512


def _finite_or_none(value: object) -> object:
    """``value`` with every non-finite float made None: JSON has no NaN."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: _finite_or_none(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_none(v) for v in value]
    return value


@dataclass(frozen=True, eq=False)
class DriftResult:
    """Where N particles came to rest, and how (NED metres from the host ship)."""

    scenario: Scenario
    seed: int
    release_m: np.ndarray  # (N, 3) position at the failure
    final_m: np.ndarray  # (N, 3) resting (or last) position
    status: np.ndarray  # (N,) int8 index into STATUS_NAMES
    time_to_rest_s: np.ndarray  # (N,) from the failure; max_time_s if still moving
    steps: np.ndarray  # (N,) integration steps taken
    trajectories_m: np.ndarray  # (n_traj, n_samples, 3), NaN after rest
    trajectory_dt_s: float
    wall_s: float
    status_names: tuple[str, ...] = field(default=STATUS_NAMES)

    @property
    def n_particles(self) -> int:
        return int(self.final_m.shape[0])

    @property
    def particle_steps(self) -> int:
        return int(self.steps.sum())

    def rest_counts(self) -> dict[str, int]:
        counts = np.bincount(self.status, minlength=len(self.status_names))
        return {name: int(c) for name, c in zip(self.status_names, counts)}

    def summary(self) -> dict[str, object]:
        """The figures of ``summary.json``."""
        xy = self.final_m[:, :2]
        mean = self.final_m.mean(axis=0)
        radius = np.hypot(*(xy - mean[:2]).T)
        ship, loss = self.scenario.host_ship, self.scenario.loss
        mean_lat, mean_lon = LocalFrame(ship.lat_deg, ship.lon_deg).to_latlon(*mean[:2])
        lkp_lat, lkp_lon = self.scenario.last_known_latlon_deg
        return {
            "scenario": self.scenario.name,
            "n_particles": self.n_particles,
            "seed": self.seed,
            "time_utc": loss.time_utc,
            "host_ship_deg": {"lat": ship.lat_deg, "lon": ship.lon_deg},
            "last_known_position": {
                "north_m": loss.last_known_north_m,
                "east_m": loss.last_known_east_m,
                "lat_deg": lkp_lat,
                "lon_deg": lkp_lon,
            },
            "rest_counts": self.rest_counts(),
            "mean_position_m": [float(v) for v in mean],
            "mean_position_deg": {"lat": float(mean_lat), "lon": float(mean_lon)},
            "covariance_xy_m2": np.cov(xy.T).tolist() if self.n_particles > 1 else [[0, 0], [0, 0]],
            "radius_p95_m": float(np.percentile(radius, 95)),
            "median_time_to_rest_s": float(np.median(self.time_to_rest_s)),
            "wall_s": self.wall_s,
            "particle_steps": self.particle_steps,
        }

    def save(self, directory: str | Path) -> None:
        """Write ``cloud.npz`` and ``summary.json`` into ``directory``, each whole or not at all.

        ``cloud.npz`` records what the cloud was made from (:mod:`.provenance`):
        ``scenario_sha256``, ``seed``, ``n_particles`` and ``kernel_stamp``.
        """
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        with atomic_path(directory / "cloud.npz") as tmp:
            np.savez_compressed(
                tmp,
                release_m=self.release_m,
                final_m=self.final_m,
                status=self.status,
                status_names=np.array(self.status_names),
                time_to_rest_s=self.time_to_rest_s,
                trajectories_m=self.trajectories_m,
                seed=self.seed,
                n_particles=self.n_particles,
                scenario_sha256=scenario_digest(self.scenario),
                kernel_stamp=kernel_stamp(),
            )
        summary = json.dumps(_finite_or_none(self.summary()), indent=2, allow_nan=False)
        write_text(directory / "summary.json", summary + "\n")


def drift_params(scenario: Scenario, ocean: Ocean | None = None) -> DriftParams:
    """The shared kernel parameters of a scenario (the per-particle draws are separate)."""
    ocean = ocean or build_ocean(scenario)
    sub = scenario.submersible
    paper = scenario.uncertainty.mode == "paper"
    stokes, current = ocean.stokes_mps, ocean.ocean_mps
    if paper:  # eq 9: v_s and v_m constant in depth, their draws carried by the factors
        stokes = np.zeros_like(stokes)
        stokes[:, 0] = 1.0
        current = stokes
    physical = sub.dynamics == "physical"
    half_cd_area = 0.5 * sub.drag_coefficient * np.array(sub.projected_area_m2)
    added_mass = np.array(sub.added_mass_coefficient) * sub.displacement_m3 * physical
    sea, integ = scenario.sea, scenario.integration
    const = Constants(
        grid_x0_m=ocean.grid_x0_m,
        grid_dx_m=ocean.grid_dx_m,
        grid_y0_m=ocean.grid_y0_m,
        grid_dy_m=ocean.grid_dy_m,
        seabed_slope_x=float(np.abs(np.diff(ocean.depth_m, axis=0)).max() / ocean.grid_dx_m),
        seabed_slope_y=float(np.abs(np.diff(ocean.depth_m, axis=1)).max() / ocean.grid_dy_m),
        table_dz_m=float(ocean.table_depth_m[1] - ocean.table_depth_m[0]),
        density_x0_m=ocean.density_x0_m,
        density_dx_m=ocean.density_dx_m,
        density_y0_m=ocean.density_y0_m,
        density_dy_m=ocean.density_dy_m,
        density_dz_m=float(ocean.density_depth_m[1] - ocean.density_depth_m[0]),
        wind_reference_depth_m=sea.wind.reference_depth_m,
        bottom_u_star_mps=0.0 if paper else ocean.bottom_u_star_mps,
        bottom_layer_m=sea.current.bottom_layer_m,
        mass_kg=sub.mass_kg,
        displacement_m3=sub.displacement_m3,
        ingress_rate_m3ps=sub.ingress_rate_m3ps,
        ingress_limit_m3=sub.ingress_limit_m3,
        ingress_density_kgpm3=sub.ingress_density_kgpm3,
        quadratic_drag=physical,
        half_cd_area_x_m2=float(half_cd_area[0]),
        half_cd_area_y_m2=float(half_cd_area[1]),
        half_cd_area_z_m2=float(half_cd_area[2]),
        added_mass_x_m3=float(added_mass[0]),
        added_mass_y_m3=float(added_mass[1]),
        added_mass_z_m3=float(added_mass[2]),
        linear_drag_x_kgps=sub.linear_drag_kgps[0],
        linear_drag_y_kgps=sub.linear_drag_kgps[1],
        linear_drag_z_kgps=sub.linear_drag_kgps[2],
        drag_alpha=sea.drag_correction_alpha,
        current_beta_over_alpha=sea.forcing_correction_beta / sea.drag_correction_alpha,
        seafloor_friction=sea.seafloor_friction,
        dt_s=integ.dt_s,
        first_step_s=integ.first_step_s,
        max_time_s=integ.max_time_s,
        rest_speed_mps=integ.rest_speed_mps,
        noise_intensity=scenario.uncertainty.noise_intensity,
        trajectory_every=integ.trajectory_every,
    )
    return DriftParams(
        depth_m=ocean.depth_m,
        density_kgpm3=ocean.density_kgpm3,
        currents_mps=np.ascontiguousarray(np.hstack([stokes, current])),
        const=const,
    )


def _turn(vector: np.ndarray, angle_rad: np.ndarray, scale: np.ndarray) -> np.ndarray:
    """Each row of ``vector`` (2,) turned clockwise (north to east) by angle and scaled."""
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return scale[:, None] * np.stack(
        [c * vector[0] - s * vector[1], s * vector[0] + c * vector[1]], 1
    )


def sample_release(
    scenario: Scenario, ocean: Ocean, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray]:
    """Initial states (n, 6) at the failure and each particle's forcing draws (n, 6)."""
    return release_draws(scenario, ocean, n, rng)[:2]


def release_draws(
    scenario: Scenario, ocean: Ocean, n: int, rng: np.random.Generator
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``sample_release``'s draws and each particle's failure time (n,), seconds after the last
    contact (it cruised that long): the search's clock starts ``time_since_contact_s`` after it."""
    loss, unc = scenario.loss, scenario.uncertainty
    if loss.heading_deg is None:
        heading = rng.uniform(0.0, 2.0 * math.pi, n)
    else:
        heading = np.radians(loss.heading_deg) + np.radians(
            loss.heading_std_deg
        ) * rng.standard_normal(n)
    cruise_s = rng.uniform(0.0, loss.time_since_contact_s, n)
    along = np.stack([np.cos(heading), np.sin(heading)], 1)
    speed = np.full(n, loss.cruise_speed_mps)  # the same bits as the scalar's products
    if unc.cruise_speed_std_mps > 0.0:  # drawn only where set: the other scenarios keep bits
        speed = np.maximum(0.0, speed + unc.cruise_speed_std_mps * rng.standard_normal(n))
    xy = (
        np.array([loss.last_known_north_m, loss.last_known_east_m])
        + (speed * cruise_s)[:, None] * along
    )
    if unc.position_std_m > 0.0:
        xy = xy + unc.position_std_m * rng.standard_normal((n, 2))
    seafloor_m = ocean.depth_at(xy[:, 0], xy[:, 1])
    if np.any(seafloor_m <= 0.0):
        raise ConfigError(
            "loss: some possible failure points lie on land; shorten time_since_contact_s or "
            "move last_known_*"
        )
    depth = loss.last_known_depth_m + loss.depth_std_m * rng.standard_normal(n)
    depth = np.clip(depth, 0.0, 0.99 * seafloor_m)
    state = np.zeros((n, 6))
    state[:, 0:2] = xy
    state[:, 2] = depth
    state[:, 3:5] = speed[:, None] * along  # still coasting when the power fails

    if unc.mode == "paper":

        def draw(bounds: tuple[float, float]) -> np.ndarray:
            return rng.uniform(bounds[0], bounds[1], (n, 2))

        parts = [
            draw(unc.paper_wind_range_mps),
            draw(unc.paper_stokes_range_mps),
            draw(unc.paper_current_range_mps),
        ]
    else:

        def factor(rel_std: float) -> np.ndarray:
            return np.maximum(0.0, 1.0 + rel_std * rng.standard_normal(n))

        wind_turn = np.radians(unc.wind_dir_std_deg) * rng.standard_normal(n)
        wind_scale = factor(unc.wind_speed_rel_std)
        # Waves are the wind's: they turn with it; Stokes drift scales as amplitude squared.
        wave_scale = factor(unc.wave_height_rel_std) ** 2
        current_turn = np.radians(unc.current_dir_std_deg) * rng.standard_normal(n)
        current_scale = factor(unc.current_speed_rel_std)
        parts = [
            _turn(ocean.wind_surface_mps, wind_turn, wind_scale),
            _turn(np.array([1.0, 0.0]), wind_turn, wave_scale),
            _turn(np.array([1.0, 0.0]), current_turn, current_scale),
        ]
    return state, np.hstack(parts), cruise_s


def _check_finite(scenario: Scenario, final: np.ndarray, t_rest: np.ndarray) -> None:
    """ConfigError if a particle's state overflowed: such a cloud is no result."""
    bad = ~(np.isfinite(final).all(axis=1) & np.isfinite(t_rest))
    if bad.any():
        first = int(np.argmax(bad))
        raise ConfigError(
            f"scenario {scenario.name}: {int(bad.sum())} of {bad.size} particles reached a "
            f"non-finite state (first: particle {first}); the submersible, sea or integration "
            "fields lie outside what the drift model can integrate"
        )


def simulate_drift(
    scenario: Scenario,
    n_particles: int,
    seed: int = 0,
    *,
    n_trajectories: int = 0,
    progress: bool = False,
) -> DriftResult:
    """Drift ``n_particles`` Monte Carlo particles to rest; the same seed gives the same bits.

    ``n_trajectories`` keeps the subsampled tracks of the first particles (every
    ``integration.trajectory_every`` steps).
    """
    if (
        isinstance(n_particles, bool)
        or not isinstance(n_particles, (int, np.integer))
        or n_particles < 1
    ):
        raise ConfigError(f"n_particles = {n_particles!r}: must be an integer >= 1")
    if not isinstance(n_trajectories, (int, np.integer)) or not 0 <= n_trajectories <= n_particles:
        raise ConfigError(f"n_trajectories = {n_trajectories!r}: must be in [0, n_particles]")
    integ = scenario.integration
    check_bytes(
        "n_particles", int(n_particles), "the particles' arrays",
        n_particles * PARTICLE_BYTES, "drift fewer particles",
    )  # fmt: skip
    check_bytes(
        "n_trajectories", int(n_trajectories),
        f"tracks of {integ.max_steps // integ.trajectory_every + 20} samples each",
        integ.trajectory_bytes(int(n_trajectories)),
        "keep fewer tracks, or raise integration.dt_s or integration.trajectory_every",
    )  # fmt: skip
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    rng = np.random.default_rng(seed)
    state0, forcing = sample_release(scenario, ocean, int(n_particles), rng)
    noise_seed = int(rng.integers(0, 2**62))
    n_samples = int(math.ceil(integ.max_time_s / integ.dt_s / integ.trajectory_every)) + 20
    trajectories = np.full((n_trajectories, n_samples, 3), np.nan)

    final = np.empty_like(state0)
    status = np.empty(n_particles, dtype=np.int8)
    t_rest = np.empty(n_particles)
    steps = np.empty(n_particles, dtype=np.int64)
    bar = None
    if progress:
        from tqdm.auto import tqdm

        bar = tqdm(total=n_particles, unit="particle", desc="drift")
    start = time.perf_counter()
    for lo in range(0, n_particles, _CHUNK):
        hi = min(lo + _CHUNK, n_particles)
        out = integrate(state0[lo:hi], forcing[lo:hi], params, noise_seed, lo, trajectories[lo:hi])
        final[lo:hi], status[lo:hi], t_rest[lo:hi], steps[lo:hi] = out
        if bar is not None:
            bar.update(hi - lo)
    wall_s = time.perf_counter() - start
    if bar is not None:
        bar.close()
    _check_finite(scenario, final, t_rest)
    return DriftResult(
        scenario=scenario,
        seed=seed,
        release_m=state0[:, :3].copy(),
        final_m=final[:, :3].copy(),
        status=status,
        time_to_rest_s=t_rest,
        steps=steps,
        trajectories_m=trajectories,
        trajectory_dt_s=integ.dt_s * integ.trajectory_every,
        wall_s=wall_s,
    )
