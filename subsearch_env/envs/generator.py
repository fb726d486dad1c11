"""Scenario sampling and the scenario generator.

Sampling: an episode's lost submersible is one particle of the Monte Carlo cloud and the
searcher's prior is the cloud itself, so belief and truth agree. The cloud is simulated once per
(scenario, particles, seed) and reused across resets and envs: a reset only draws a particle
index.

The generator (Jumanji style): :func:`generate` takes a :class:`GeneratorConfig`
(``configs/generator.yaml``, :func:`load_generator`) and a seed and returns a validated
:class:`~.instances.Instance`, a scenario and the device or fleet that searches it. From one
``numpy.random.default_rng(seed)``, in this order, it draws:

1. the sea (by ``weight``) and its density mode (uniform over the sea's ``density_modes``);
2. the loss event: dive depth and its spread, time since contact (log-uniform, minutes to
   hours), heading and its spread (or unknown);
3. the host ship, rejection-sampled on the sea's bathymetry (ETOPO5 or the user grid): water
   ``seafloor_clearance_m`` below the dive at the ship and at the last known position (drawn
   at an offset and bearing from the ship), no land node under the cruise reach, and the reach
   ``edge_margin_m`` inside the grid; a sea with no such point in ``max_tries`` draws is an
   error;
4. wind (speed, direction), waves (a wind sea of the wind, a swell), current (speed,
   direction, a surface-intensified profile);
5. the hull's trim for the site's surface water and its flooding (redrawn until the flooded
   hull sinks): hulls lighter than the deep water come to neutral buoyancy above the seafloor,
   over deep basins where the water is denser (in-situ density rises ~24 kg/m^3 by 4.3 km);
6. the searcher: one device, or a fleet of distinct devices and 1-3 lost submersibles.

The other fields (hull shape, uncertainty model, integration, friction) are the sea's ``base``
scenario's. The ``train`` suite is the generator at seeds from ``TRAIN_SEEDS_FROM``
(:func:`train_instance`); the frozen suites (``configs/suites/``) were drawn below it by
``scripts/make_suites.py``. ``docs/generator.md`` explains the ranges.
"""

from __future__ import annotations

import functools
import math
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import ConfigError, to_mapping
from ..drift.cache import cached_cloud
from ..ocean.bathymetry import Bathymetry, load_bathymetry, shipped_bathymetry
from ..ocean.climatology import shipped_ts
from ..ocean.density import paper_density, teos10_density
from ..ocean.frame import LocalFrame
from ..ocean.validation import validate_scenario
from ..scenario import (
    HostShipConfig,
    LossConfig,
    Scenario,
    SeaConfig,
    SearchConfig,
    SubmersibleConfig,
    Uniform,
    WaveComponent,
    read_scenario,
)
from .generator_config import CurrentDraw, GeneratorConfig, LogUniform, SeaDraw, load_generator
from .instances import Instance, InstanceEnv
from .suites import TRAIN_SEEDS_FROM

__all__ = [
    "generate",
    "resting_cloud",
    "scenario_bank",
    "scenario_variants",
    "shipped_generator",
    "train_instance",
]


@functools.lru_cache(maxsize=8)
def resting_cloud(scenario: Scenario, n_particles: int, seed: int) -> np.ndarray:
    """Horizontal resting positions (N, 2) of the scenario's Monte Carlo, read-only.

    Particles that never came to rest (still moving at the time limit, or off the grid) are
    kept where they were last seen: the searcher's prior must hold every place the truth can be.
    Drifted once per machine: the disk cache (``drift.cache``) holds it across processes.
    """
    return cached_cloud(scenario, n_particles, seed)


def scenario_bank(scenario: Scenario, n_particles: int, seed: int) -> tuple[np.ndarray, ...]:
    """The resting clouds of every variant of a randomised scenario (one for a fixed one).

    Each variant is drawn once from the scenario's distributions and its cloud cached, so an
    episode's randomisation costs only the draw of a variant index at reset.
    """
    return tuple(resting_cloud(v, n_particles, seed) for v in scenario_variants(scenario))


def scenario_variants(scenario: Scenario) -> tuple[Scenario, ...]:
    """Every variant of a randomised scenario, in index order (the scenario itself if fixed)."""
    if not scenario.randomisation.fields:
        return (scenario,)
    return tuple(scenario.variant(v) for v in range(scenario.randomisation.variants))


# --- The scenario generator: a seed in, a validated problem instance out ---------------------

# Wind sea of a 10-m wind U10 (Pierson-Moskowitz, fully developed): H = 0.0226 U10^2 (H_s =
# 0.21 U19.5^2 / g with U19.5 = 1.026 U10), T = 0.75 U10 (omega_p = 0.877 g / U19.5).
_PM_HEIGHT_PER_U2 = 0.0226
_PM_PERIOD_PER_U = 0.75
_MIN_WAVE_PERIOD_S = 0.5


@dataclass(frozen=True, eq=False)
class _SeaData:
    """What the draws read of one sea: its base scenario, grid and T/S box (read once)."""

    base: Scenario
    bathymetry: Bathymetry
    ts_box: tuple[float, float, float, float] | None  # lat_min, lat_max, lon_min, lon_max


@functools.lru_cache(maxsize=16)
def _sea_data(sea: SeaDraw) -> _SeaData:
    base = read_scenario(sea.base)
    if sea.bathymetry_file is not None:
        try:
            bathymetry = _user_grid(sea.bathymetry_file)
        except (ValueError, OSError) as exc:
            raise ConfigError(f"seas ({sea.bathymetry_file}): bathymetry_file: {exc}") from None
    else:
        bathymetry = shipped_bathymetry(sea.region)
    ts = shipped_ts(sea.region)
    box = (float(ts.lat_deg[0]), float(ts.lat_deg[-1]), float(ts.lon_deg[0]), float(ts.lon_deg[-1]))
    return _SeaData(base, bathymetry, box)


@functools.lru_cache(maxsize=4)
def _user_grid(path: str) -> Bathymetry:
    return load_bathymetry(path)


@functools.lru_cache(maxsize=1)
def shipped_generator() -> GeneratorConfig:
    """The shipped ``configs/generator.yaml``."""
    return load_generator("generator")


_MOTION_STREAM = 0x6D6F7665  # the target motion's draw: default_rng([seed, _MOTION_STREAM])


def generate(config: GeneratorConfig, seed: int, fleet: bool = False) -> Instance:
    """The problem instance of ``seed``: a scenario drawn from ``config`` and its searcher.

    ``fleet=False``: one device drawn from ``config.devices``; ``fleet=True``: a fleet of
    ``config.fleet_size`` distinct devices for ``config.fleet_targets`` lost submersibles. The
    scenario is drawn first, so a seed gives the same scenario either way. Every draw comes from
    one ``numpy.random.default_rng(seed)``: the same seed gives the same instance, bit for bit.
    The scenario passes :func:`~subsearch_env.ocean.validation.validate_scenario`.
    """
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigError(f"seed = {seed!r}: must be an integer >= 0")
    rng = np.random.default_rng(int(seed))
    weights = np.array([sea.weight for sea in config.seas])
    i_sea = int(rng.choice(len(config.seas), p=weights / weights.sum()))
    sea = config.seas[i_sea]
    data = _sea_data(sea)
    mode = sea.density_modes[int(rng.integers(len(sea.density_modes)))]
    loss = _draw_loss(config, data.base, rng)
    lat, lon, north, east, seafloor_m = _draw_position(config, i_sea, data, mode, loss, rng)
    loss = loss.replace(last_known_north_m=north, last_known_east_m=east)
    surface_kgpm3 = _surface_density(mode, sea.region, data.base, lat, lon)
    scenario = data.base.replace(
        name=f"gen-{int(seed)}",
        description=(
            f"Drawn by the scenario generator ({config.name}) with seed {int(seed)}: "
            f"{_sea_label(sea)}, {mode} density, a dive to {loss.last_known_depth_m:.0f} m over "
            f"{seafloor_m:.0f} m of water, {loss.time_since_contact_s / 3600.0:.2f} h since "
            "contact."
        ),
        host_ship=HostShipConfig(lat_deg=lat, lon_deg=lon),
        sea=_draw_sea(sea, data.base, mode, rng),
        submersible=_draw_hull(config, data.base, surface_kgpm3, rng),
        loss=loss,
    )
    if config.drift_probability > 0.0:  # its own stream: the seed's other draws stay as they are
        motion_rng = np.random.default_rng([int(seed), _MOTION_STREAM])
        if motion_rng.random() < config.drift_probability:
            scenario = scenario.replace(search=SearchConfig(target_motion="drift"))
    env = _draw_fleet(config, rng) if fleet else InstanceEnv(device=_pick(config.devices, rng))
    with warnings.catch_warnings():  # the paper fit's depth limit: drawn on purpose
        warnings.filterwarnings("ignore", message="paper density fit", category=UserWarning)
        try:
            validate_scenario(scenario)
        except ConfigError as exc:  # a generator bug: the draws must make valid scenarios
            raise ConfigError(f"generator seed {int(seed)}: invalid draw: {exc}") from None
    return Instance(scenario=scenario, env=env)


def train_instance(
    seed: int, config: GeneratorConfig | None = None, fleet: bool = False
) -> Instance:
    """An instance of the ``train`` suite: the generator at a seed >= ``TRAIN_SEEDS_FROM``
    (the seeds below it hold the frozen val and test suites)."""
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < TRAIN_SEEDS_FROM:
        raise ConfigError(
            f"seed = {seed!r}: train seeds are integers >= {TRAIN_SEEDS_FROM:,} (the seeds "
            "below are the frozen val and test suites')"
        )
    return generate(config or shipped_generator(), seed, fleet)


def _sea_label(sea: SeaDraw) -> str:
    return Path(sea.bathymetry_file).stem if sea.bathymetry_file else sea.region


def _uniform(dist: Uniform, rng: np.random.Generator) -> float:
    if isinstance(dist, LogUniform):
        return float(np.exp(rng.uniform(np.log(dist.low), np.log(dist.high))))
    return float(rng.uniform(dist.low, dist.high))


def _direction(dist: Uniform, rng: np.random.Generator) -> float:
    """A direction (deg) drawn on a range that may run past 360, rounded to 0.1 deg."""
    return round(_uniform(dist, rng) % 360.0, 1) % 360.0


def _pick(names: tuple[str, ...], rng: np.random.Generator) -> str:
    return names[int(rng.integers(len(names)))]


def _draw_loss(config: GeneratorConfig, base: Scenario, rng: np.random.Generator) -> LossConfig:
    d = config.loss
    dive_m = round(_uniform(d.dive_depth_m, rng))
    depth_std_m = round(_uniform(d.depth_std_m, rng))
    contact_s = max(1.0, float(round(_uniform(d.time_since_contact_s, rng))))
    heading = _direction(Uniform(0.0, 360.0), rng)
    heading_std = round(_uniform(d.heading_std_deg, rng), 1)
    unknown = bool(rng.random() < d.unknown_heading_probability)
    return base.loss.replace(
        last_known_depth_m=float(dive_m),
        depth_std_m=float(depth_std_m),
        time_since_contact_s=contact_s,
        heading_deg=None if unknown else heading,
        heading_std_deg=heading_std,
    )


def _draw_position(
    config: GeneratorConfig,
    i_sea: int,
    data: _SeaData,
    mode: str,
    loss: LossConfig,
    rng: np.random.Generator,
) -> tuple[float, float, float, float, float]:
    """Rejection-sample the host ship on the sea's grid: (lat, lon, north_m, east_m of the
    last known position, its seafloor depth)."""
    grid = data.bathymetry
    lat_min, lat_max, lon_min, lon_max = grid.bounds
    reach_m = loss.cruise_speed_mps * loss.time_since_contact_s
    need_m = loss.last_known_depth_m + config.seafloor_clearance_m
    for _ in range(config.max_tries):
        lat = round(float(rng.uniform(lat_min, lat_max)), 4)
        lon = round(float(rng.uniform(lon_min, lon_max)), 4)
        distance_m = _uniform(config.loss.offset_m, rng)
        bearing = math.radians(float(rng.uniform(0.0, 360.0)))
        north = round(distance_m * math.cos(bearing), 1)
        east = round(distance_m * math.sin(bearing), 1)
        if mode != "paper" and data.ts_box is not None:
            t_lat0, t_lat1, t_lon0, t_lon1 = data.ts_box
            if not (t_lat0 <= lat <= t_lat1 and t_lon0 <= lon <= t_lon1):
                continue
        seafloor = _admissible(grid, lat, lon, north, east, reach_m, need_m, config.edge_margin_m)
        if seafloor is not None:
            return lat, lon, north, east, seafloor
    raise ConfigError(
        f"seas[{i_sea}] ({_sea_label(config.seas[i_sea])}): no admissible host-ship position "
        f"in max_tries = {config.max_tries} draws for a dive to {loss.last_known_depth_m:.0f} m "
        f"with {reach_m / 1000.0:.1f} km of cruise (needs {need_m:.0f} m of water at the ship "
        f"and the last known position, sea all round, edge_margin_m = "
        f"{config.edge_margin_m:g} inside the grid); give a larger or deeper grid, or narrow "
        "loss.dive_depth_m, loss.time_since_contact_s or edge_margin_m"
    )


def _admissible(
    grid: Bathymetry,
    lat: float,
    lon: float,
    north: float,
    east: float,
    reach_m: float,
    need_m: float,
    margin_m: float,
) -> float | None:
    """The seafloor depth at the last known position if the ship at (lat, lon) is admissible
    (see GeneratorConfig), else None."""
    frame = LocalFrame(lat, lon)
    m_lat, m_lon = frame.metres_per_deg_lat, frame.metres_per_deg_lon
    lk_lat, lk_lon = lat + north / m_lat, lon + east / m_lon
    lat_min, lat_max, lon_min, lon_max = grid.bounds
    for c_lat, c_lon, r_m in ((lat, lon, margin_m), (lk_lat, lk_lon, reach_m + margin_m)):
        if not (lat_min < c_lat - r_m / m_lat and c_lat + r_m / m_lat < lat_max
                and lon_min < c_lon - r_m / m_lon and c_lon + r_m / m_lon < lon_max):  # fmt: skip
            return None
    ship_m, lk_m = grid.depth_at(np.array([lat, lk_lat]), np.array([lon, lk_lon]))
    if not (ship_m >= need_m and lk_m >= need_m):
        return None
    # Every grid node of the cells under the reach is wet, so the bilinear seafloor is too.
    i0 = int(np.searchsorted(grid.lat_deg, lk_lat - reach_m / m_lat, side="right")) - 1
    i1 = int(np.searchsorted(grid.lat_deg, lk_lat + reach_m / m_lat, side="left"))
    j0 = int(np.searchsorted(grid.lon_deg, lk_lon - reach_m / m_lon, side="right")) - 1
    j1 = int(np.searchsorted(grid.lon_deg, lk_lon + reach_m / m_lon, side="left"))
    if not np.all(grid.depth_m[i0 : i1 + 1, j0 : j1 + 1] > 0.0):
        return None
    return float(lk_m)


def _surface_density(mode: str, region: str, base: Scenario, lat: float, lon: float) -> float:
    """Surface water density (kg/m^3) at the ship under ``mode``: what the pilot trims for
    (``teos10_xyz`` takes the nearest column too, as ``teos10`` does)."""
    if mode == "paper":
        return float(paper_density(np.zeros(1), base.sea.density.paper_max_depth_m)[0])
    depth, temperature, salinity = shipped_ts(region).profile_at(lat, lon)
    return float(teos10_density(np.zeros(1), depth, temperature, salinity, lat, lon)[0])


def _draw_sea(sea: SeaDraw, base: Scenario, mode: str, rng: np.random.Generator) -> SeaConfig:
    wind_mps = round(_uniform(sea.wind.speed_10m_mps, rng), 1)
    wind_from = _direction(sea.wind.from_deg, rng)
    development = _uniform(sea.waves.development, rng)
    wind_sea = WaveComponent(
        height_m=round(development * _PM_HEIGHT_PER_U2 * wind_mps**2, 2),
        period_s=round(
            max(_MIN_WAVE_PERIOD_S, _PM_PERIOD_PER_U * wind_mps * development ** (2.0 / 3.0)), 1
        ),
        toward_deg=round((wind_from + 180.0) % 360.0, 1) % 360.0,
        wavelength_m=None,
    )
    swell = WaveComponent(
        height_m=round(_uniform(sea.waves.swell_height_m, rng), 2),
        period_s=round(_uniform(sea.waves.swell_period_s, rng), 1),
        toward_deg=_direction(sea.waves.swell_toward_deg, rng),
        wavelength_m=None,
    )
    c = sea.current
    speed = round(_uniform(c.speed_mps, rng), 3)
    toward = _direction(c.toward_deg, rng)
    decay_m = _uniform(c.decay_depth_m, rng)
    deep = _uniform(c.deep_factor, rng)
    depths = CurrentDraw.PROFILE_DEPTHS_M
    factors = tuple(round(deep + (1.0 - deep) * math.exp(-z / decay_m), 3) for z in depths)
    return base.sea.replace(
        region=sea.region,
        bathymetry_file=sea.bathymetry_file,
        density=base.sea.density.replace(mode=mode),
        wind=base.sea.wind.replace(speed_10m_mps=wind_mps, from_deg=wind_from),
        waves=(wind_sea, swell),
        current=base.sea.current.replace(
            speed_mps=speed, toward_deg=toward, profile_depth_m=depths, profile_factor=factors
        ),
    )


def _draw_hull(
    config: GeneratorConfig, base: Scenario, surface_kgpm3: float, rng: np.random.Generator
) -> SubmersibleConfig:
    """The base hull trimmed for the site and flooded so that it sinks from the surface."""
    d, hull = config.submersible, base.submersible
    displacement_m3 = round(hull.mass_kg / (surface_kgpm3 + _uniform(d.trim_kgpm3, rng)), 3)
    rate = float(f"{_uniform(d.ingress_rate_m3ps, rng):.3g}")
    for _ in range(config.max_tries):
        limit_m3 = round(_uniform(d.ingress_limit_m3, rng), 3)
        flooded = (hull.mass_kg + hull.ingress_density_kgpm3 * limit_m3) / displacement_m3
        if flooded - surface_kgpm3 >= d.min_sinking_excess_kgpm3:
            return hull.replace(
                displacement_m3=displacement_m3, ingress_rate_m3ps=rate, ingress_limit_m3=limit_m3
            )
    raise ConfigError(
        f"submersible: no ingress_limit_m3 in {list(to_mapping(d.ingress_limit_m3).values())} "
        f"makes the hull sink {d.min_sinking_excess_kgpm3:g} kg/m^3 denser than the surface "
        f"water ({surface_kgpm3:.1f} kg/m^3) in {config.max_tries} draws; widen "
        "ingress_limit_m3 or lower min_sinking_excess_kgpm3"
    )


def _draw_fleet(config: GeneratorConfig, rng: np.random.Generator) -> InstanceEnv:
    size = int(rng.integers(config.fleet_size.low, config.fleet_size.high + 1))
    order = rng.permutation(len(config.devices))[:size]
    targets = int(rng.integers(config.fleet_targets.low, config.fleet_targets.high + 1))
    return InstanceEnv(devices=tuple(config.devices[i] for i in order), n_targets=targets)
