"""Scenarios: the sea, the submersible, the loss event and the uncertainty, as frozen configs.

A scenario YAML (``configs/ionian.yaml`` is the default) maps 1:1 onto :class:`Scenario`;
unknown keys, wrong types, non-finite numbers and out-of-range values raise
:class:`~subsearch_env.config.ConfigError` naming the field. The dataclasses' defaults are the
Ionian scenario's, so a field a YAML leaves out takes its ``ionian.yaml`` value. Directions are
degrees clockwise from north; positions are metres in the local NED frame at the host ship
(x north, y east, z down), the last known position optionally given in degrees (LossConfig).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from datetime import date, datetime, timezone
from importlib import resources
from pathlib import Path
from typing import Literal

import numpy as np

from .config import Config, ConfigError, bounded, from_mapping, load_yaml
from .resources import format_bytes

__all__ = [
    "RANDOMISABLE",
    "CurrentConfig",
    "DensityConfig",
    "HostShipConfig",
    "IntegrationConfig",
    "LossConfig",
    "RandomisationConfig",
    "Scenario",
    "SeaConfig",
    "SearchConfig",
    "SubmersibleConfig",
    "UncertaintyConfig",
    "Uniform",
    "WaveComponent",
    "WindConfig",
    "read_scenario",
    "scenario_path",
    "shipped_scenarios",
]


# Physical bounds of a scenario's fields: no real vehicle or drift comes near them, and past
# them the drift overflows or asks for more steps than it could take.
MAX_HULL_LENGTH_M = 200.0
MAX_HULL_WIDTH_M = 50.0
VEHICLE_DENSITY_KGPM3 = (300.0, 8000.0)  # mass / displacement: foam-filled hull .. solid steel
MAX_REST_SPEED_MPS = 0.1  # "at rest" below it; the vehicle cruises at 1 m/s
MAX_DRIFT_TIME_S = 30 * 86400.0
MAX_DRIFT_STEPS = 1_000_000  # a particle's steps to max_time_s (12 h at 15 s: 2,880)


@dataclass(frozen=True)
class DensityConfig(Config):
    """Seawater density.

    ``teos10``: in-situ rho(z) from the Levitus T/S profile nearest the host ship through
    TEOS-10 (``gsw``). ``teos10_xyz``: rho(x, y, z) from every Levitus column of the region
    (paper eq 18, for seas whose water masses vary across the search area). ``paper``: the
    quartic fit of eq 1, valid only to ``paper_max_depth_m`` (the fit peaks near 1,640 m and
    falls below its surface value past about 2,330 m); deeper water takes the value at that
    depth, with a warning.
    """

    mode: Literal["teos10", "teos10_xyz", "paper"] = "teos10"
    paper_max_depth_m: float = bounded(1640.0, gt=0.0, le=1640.0)


@dataclass(frozen=True)
class WindConfig(Config):
    """10-m wind driving the surface current of eqs 4-5 (v_w(0) = 0.02 v10, zero below d0)."""

    speed_10m_mps: float = bounded(7.0, ge=0.0, le=60.0)
    from_deg: float = bounded(315.0, ge=0.0, lt=360.0)
    reference_depth_m: float = bounded(50.0, gt=0.0)
    current_factor: float = bounded(0.02, ge=0.0, le=0.1)


@dataclass(frozen=True)
class WaveComponent(Config):
    """One wave train of the Stokes drift sum (eq 3); amplitude A is half the wave height."""

    height_m: float = bounded(1.2, ge=0.0, le=30.0)
    period_s: float = bounded(5.5, gt=0.0, le=30.0)
    toward_deg: float = bounded(135.0, ge=0.0, lt=360.0)
    wavelength_m: float | None = bounded(None, gt=0.0)

    @property
    def resolved_wavelength_m(self) -> float:
        """The given wavelength, else the deep-water dispersion relation lambda = g T^2 / 2 pi."""
        if self.wavelength_m is not None:
            return self.wavelength_m
        return 9.80665 * self.period_s**2 / (2.0 * math.pi)


@dataclass(frozen=True)
class CurrentConfig(Config):
    """Ocean current v_m: a direction, a surface speed and a depth profile of speed factors.

    The profile is piecewise linear in depth (constant beyond its ends). Within
    ``bottom_layer_m`` of the seabed the current follows the smooth-wall log law of eq 6,
    u(h) = 2.5 u* ln(9 u* h / nu), matched to the profile at the top of the layer.
    """

    speed_mps: float = bounded(0.25, ge=0.0, le=5.0)
    toward_deg: float = bounded(160.0, ge=0.0, lt=360.0)
    profile_depth_m: tuple[float, ...] = bounded((0.0, 100.0, 300.0, 1000.0, 3000.0), ge=0.0)
    profile_factor: tuple[float, ...] = bounded((1.0, 0.8, 0.45, 0.25, 0.2), ge=0.0, le=10.0)
    bottom_layer_m: float = bounded(20.0, ge=0.0, le=500.0)

    def validate(self) -> None:
        if len(self.profile_depth_m) != len(self.profile_factor) or not self.profile_depth_m:
            raise ConfigError(
                "profile_depth_m / profile_factor: must be non-empty lists of equal length"
            )
        if any(b <= a for a, b in zip(self.profile_depth_m, self.profile_depth_m[1:])):
            raise ConfigError(f"profile_depth_m = {self.profile_depth_m}: must increase strictly")


@dataclass(frozen=True)
class SeaConfig(Config):
    """The sea: bathymetry, density, forcing and the seabed."""

    region: Literal["ionian", "caribbean"] = "ionian"
    bathymetry_file: str | None = None
    density: DensityConfig = DensityConfig()
    wind: WindConfig = WindConfig()
    waves: tuple[WaveComponent, ...] = (WaveComponent(),)
    current: CurrentConfig = CurrentConfig()
    seafloor_friction: float = bounded(0.1, ge=0.0, le=2.0)
    drag_correction_alpha: float = bounded(1.0, gt=0.0, le=10.0)
    forcing_correction_beta: float = bounded(1.0, ge=0.0, le=10.0)


@dataclass(frozen=True)
class SubmersibleConfig(Config):
    """The vehicle (paper Table 1) and its hull; the hull is a cylinder with hemispherical ends.

    The hull envelope V = pi R^2 (4R/3 + L_b) of Table 1's dimensions is ~33 m^3, twice the
    vehicle's mass in seawater: real vehicles are trimmed near neutral with foam and ballast, so
    the displaced volume is its own parameter. Water ingress (eq 10) fills at
    ``ingress_rate_m3ps`` up to ``ingress_limit_m3``.
    """

    mass_kg: float = bounded(17000.0, gt=0.0)
    length_m: float = bounded(7.1, gt=0.0, le=MAX_HULL_LENGTH_M)
    width_m: float = bounded(2.6, gt=0.0, le=MAX_HULL_WIDTH_M)
    height_m: float = bounded(3.7, gt=0.0, le=MAX_HULL_WIDTH_M)
    displacement_m3: float = bounded(16.53, gt=0.0)
    ingress_rate_m3ps: float = bounded(0.002, ge=0.0, le=100.0)
    ingress_limit_m3: float = bounded(0.3, ge=0.0)
    ingress_density_kgpm3: float = bounded(1028.0, ge=900.0, le=1100.0)
    dynamics: Literal["physical", "paper"] = "physical"
    drag_coefficient: float = bounded(1.0, gt=0.0, le=5.0)
    added_mass_coefficient: tuple[float, float, float] = bounded((0.5, 0.5, 0.9), ge=0.0, le=5.0)
    linear_drag_kgps: tuple[float, float, float] = bounded((2000.0, 2000.0, 5000.0), gt=0.0)

    def validate(self) -> None:
        if self.width_m > self.length_m:
            raise ConfigError(f"width_m = {self.width_m}: must be <= length_m = {self.length_m}")
        # A hull displaces at most its envelope; the mean density lies between a foam-filled
        # hull and solid steel. Outside these the dynamics overflow to NaN or mean nothing.
        envelope_m3 = self.hull_envelope_m3
        if self.displacement_m3 > envelope_m3:
            raise ConfigError(
                f"displacement_m3 = {self.displacement_m3}: must be <= the hull envelope "
                f"{envelope_m3:.4g} m^3 of length_m and width_m"
            )
        if self.ingress_limit_m3 > self.displacement_m3:
            raise ConfigError(
                f"ingress_limit_m3 = {self.ingress_limit_m3}: must be <= displacement_m3 = "
                f"{self.displacement_m3} (the water fills the hull at most)"
            )
        low, high = VEHICLE_DENSITY_KGPM3
        density = self.mass_kg / self.displacement_m3
        if not low <= density <= high:
            raise ConfigError(
                f"mass_kg = {self.mass_kg}: a mean density of {density:.4g} kg/m^3 with "
                f"displacement_m3 = {self.displacement_m3}; must be in [{low:g}, {high:g}] "
                f"(mass_kg in [{low * self.displacement_m3:.4g}, "
                f"{high * self.displacement_m3:.4g}])"
            )

    @property
    def radius_m(self) -> float:
        return self.width_m / 2.0

    @property
    def hull_envelope_m3(self) -> float:
        """V = pi R^2 (4R/3 + L_b) of the paper's hull shape."""
        r = self.radius_m
        return math.pi * r**2 * (4.0 * r / 3.0 + (self.length_m - 2.0 * r))

    @property
    def projected_area_m2(self) -> tuple[float, float, float]:
        """Areas facing flow along x, y (unknown heading: mean of end-on and broadside) and z."""
        r = self.radius_m
        end_on = math.pi * r**2
        broadside = 2.0 * r * (self.length_m - 2.0 * r) + math.pi * r**2
        horizontal = 0.5 * (end_on + broadside)
        return (horizontal, horizontal, broadside)


@dataclass(frozen=True)
class HostShipConfig(Config):
    """The host ship: the origin of the local NED frame."""

    lat_deg: float = bounded(39.0, ge=-89.0, le=89.0)
    lon_deg: float = bounded(17.5, ge=-180.0, lt=180.0)


@dataclass(frozen=True)
class LossConfig(Config):
    """The loss event: where and when the submersible was last heard from.

    The last known position is given either in metres north and east of the host ship
    (``last_known_north_m``, ``last_known_east_m``; 1500 and 2000 when neither way is given) or
    in degrees (``last_known_lat_deg``, ``last_known_lon_deg``, WGS84), which the scenario turns
    into metres in the host ship's frame (:class:`~subsearch_env.ocean.frame.LocalFrame`);
    giving both ways is an error. ``time_utc``, optional, is the time of the last contact
    (ISO 8601; without an offset it is read as UTC), kept as ``YYYY-MM-DDTHH:MM:SSZ``; the
    drift does not read it, the products show it.

    The vehicle kept cruising at ``cruise_speed_mps`` (3.7 km/h, Table 1) on a heading known to
    within ``heading_std_deg`` (``heading_deg: null`` for unknown) until it failed, at a time
    uniform in [0, time_since_contact_s]; it then drifts powerless.
    """

    last_known_north_m: float | None = None
    last_known_east_m: float | None = None
    last_known_lat_deg: float | None = bounded(None, ge=-89.0, le=89.0)
    last_known_lon_deg: float | None = bounded(None, ge=-180.0, lt=180.0)
    last_known_depth_m: float = bounded(150.0, ge=0.0)
    depth_std_m: float = bounded(20.0, ge=0.0)
    time_since_contact_s: float = bounded(1800.0, ge=0.0)
    cruise_speed_mps: float = bounded(1.0278, ge=0.0, le=20.0)  # 3.7 km/h
    heading_deg: float | None = bounded(120.0, ge=0.0, lt=360.0)
    heading_std_deg: float = bounded(20.0, ge=0.0, le=180.0)
    time_utc: str | None = None

    def validate(self) -> None:
        degrees = (self.last_known_lat_deg, self.last_known_lon_deg)
        metres = (self.last_known_north_m, self.last_known_east_m)
        if any(v is not None for v in degrees):
            if any(v is None for v in degrees):
                raise ConfigError("last_known_lat_deg / last_known_lon_deg: give both, or neither")
            if any(v is not None for v in metres):
                raise ConfigError(
                    "last_known_lat_deg / last_known_lon_deg and last_known_north_m / "
                    "last_known_east_m: give the last known position one way, in degrees or "
                    "in metres from the host ship"
                )
        else:
            for name, default in _DEFAULT_LKP_M.items():
                if getattr(self, name) is None:
                    object.__setattr__(self, name, default)
        if self.time_utc is not None:
            object.__setattr__(self, "time_utc", _utc_text(self.time_utc))


_DEFAULT_LKP_M = {"last_known_north_m": 1500.0, "last_known_east_m": 2000.0}
# The local frame is a tangent plane, true to 0.1 % within 100 km (``ocean.frame``).
MAX_LKP_DISTANCE_M = 100_000.0


def _utc_text(text: str) -> str:
    """``text`` (ISO 8601, a date and a time) as UTC, ``YYYY-MM-DDTHH:MM:SS[.ffffff]Z``."""
    example = "e.g. 2023-06-18T09:45:00Z"
    try:
        when = datetime.fromisoformat(text.strip())
    except ValueError:
        raise ConfigError(
            f"time_utc = {text!r}: not an ISO 8601 date and time ({example})"
        ) from None
    if "T" not in text and " " not in text.strip():
        raise ConfigError(f"time_utc = {text!r}: give a date and a time ({example})")
    if when.tzinfo is not None:
        when = when.astimezone(timezone.utc).replace(tzinfo=None)
    return when.isoformat() + "Z"


@dataclass(frozen=True)
class UncertaintyConfig(Config):
    """How the Monte Carlo perturbs the scenario (paper §7.4.1).

    ``physical``: wind, waves and current scaled and turned around their nominal values.
    ``paper``: v_s, v_m and v_w(0) replaced per particle by uniform draws on the ranges below,
    each north and east component independently (our reading of §7.4.1). Both add the
    white-noise forcing r as a random walk of the horizontal velocity with intensity
    ``noise_intensity`` (m s^-3/2).
    """

    mode: Literal["physical", "paper"] = "physical"
    wind_speed_rel_std: float = bounded(0.25, ge=0.0, le=2.0)
    wind_dir_std_deg: float = bounded(20.0, ge=0.0, le=180.0)
    current_speed_rel_std: float = bounded(0.3, ge=0.0, le=2.0)
    current_dir_std_deg: float = bounded(15.0, ge=0.0, le=180.0)
    wave_height_rel_std: float = bounded(0.2, ge=0.0, le=2.0)
    noise_intensity: float = bounded(0.002, ge=0.0, le=1.0)
    # The last fix's horizontal error (1 sigma a component) and the cruise speed's; zero: exact
    # (drawn only where set, so a scenario without them keeps its bits). subsearch_env.telemetry
    position_std_m: float = bounded(0.0, ge=0.0, le=10000.0)
    cruise_speed_std_mps: float = bounded(0.0, ge=0.0, le=20.0)
    paper_stokes_range_mps: tuple[float, float] = (-1.0, 1.0)
    paper_current_range_mps: tuple[float, float] = (-1.0, 1.0)
    paper_wind_range_mps: tuple[float, float] = (-0.87, 1.0)

    def validate(self) -> None:
        for name in ("paper_stokes_range_mps", "paper_current_range_mps", "paper_wind_range_mps"):
            low, high = getattr(self, name)
            if not low <= high:
                raise ConfigError(f"{name} = {[low, high]}: low must be <= high")


@dataclass(frozen=True)
class IntegrationConfig(Config):
    """Time stepping of the drift ODE (trapezoidal steps, see docs/model.md).

    Steps start at ``first_step_s`` and grow by 30 % a step up to ``dt_s``: the release
    transient (the hull coasting to a stop, the onset of sinking) changes drag fastest.
    """

    dt_s: float = bounded(15.0, gt=0.0, le=600.0)
    first_step_s: float = bounded(0.5, gt=0.0, le=600.0)
    max_time_s: float = bounded(12 * 3600.0, gt=0.0)
    rest_speed_mps: float = bounded(0.002, gt=0.0, le=MAX_REST_SPEED_MPS)
    trajectory_every: int = bounded(10, ge=1)

    @property
    def max_steps(self) -> int:
        """Steps to ``max_time_s`` at ``dt_s``, the most a particle takes (the ramp aside)."""
        return math.ceil(self.max_time_s / self.dt_s)

    def trajectory_bytes(self, n_trajectories: int = 1) -> int:
        """Memory of ``n_trajectories`` tracks of the drift (float64 x, y, z per sample)."""
        n_samples = math.ceil(self.max_steps / self.trajectory_every) + 20
        return n_trajectories * n_samples * 3 * 8

    def validate(self) -> None:
        steps = self.max_time_s / self.dt_s
        track = format_bytes(self.trajectory_bytes())
        if self.max_time_s > MAX_DRIFT_TIME_S:
            raise ConfigError(
                f"max_time_s = {self.max_time_s!r}: {steps:.3g} steps at dt_s = {self.dt_s}, "
                f"{track} a tracked particle; at most {MAX_DRIFT_TIME_S:g} s (30 days) of drift"
            )
        if steps > MAX_DRIFT_STEPS:
            raise ConfigError(
                f"dt_s = {self.dt_s!r}: {steps:.3g} steps to max_time_s = {self.max_time_s:g} s, "
                f"{track} a tracked particle; at most {MAX_DRIFT_STEPS:.0e} steps "
                f"(dt_s >= {self.max_time_s / MAX_DRIFT_STEPS:.3g} s)"
            )


@dataclass(frozen=True)
class Uniform(Config):
    """A uniform distribution on [low, high] (equal bounds: a fixed value)."""

    low: float
    high: float

    def validate(self) -> None:
        if not self.low <= self.high:
            raise ConfigError(f"low = {self.low}, high = {self.high}: low must be <= high")


# Randomisable fields: their dotted path in the scenario.
RANDOMISABLE = {
    "wind_speed_10m_mps": "sea.wind.speed_10m_mps",
    "wind_from_deg": "sea.wind.from_deg",
    "current_speed_mps": "sea.current.speed_mps",
    "current_toward_deg": "sea.current.toward_deg",
    "last_known_north_m": "loss.last_known_north_m",
    "last_known_east_m": "loss.last_known_east_m",
    "time_since_contact_s": "loss.time_since_contact_s",
}


@dataclass(frozen=True)
class RandomisationConfig(Config):
    """Scenario fields drawn per episode: each episode picks one of ``variants`` scenarios,
    drawn once from these distributions (variant v from seed v), whose Monte Carlo clouds are
    simulated once and cached, so resets stay cheap. No field given: a fixed scenario."""

    variants: int = bounded(16, ge=1, le=1024)
    wind_speed_10m_mps: Uniform | None = None
    wind_from_deg: Uniform | None = None
    current_speed_mps: Uniform | None = None
    current_toward_deg: Uniform | None = None
    last_known_north_m: Uniform | None = None
    last_known_east_m: Uniform | None = None
    time_since_contact_s: Uniform | None = None

    @property
    def fields(self) -> dict[str, Uniform]:
        return {name: getattr(self, name) for name in RANDOMISABLE if getattr(self, name)}


@dataclass(frozen=True)
class SearchConfig(Config):
    """How the lost submersible behaves while it is searched for.

    ``frozen``: at its resting place (the Monte Carlo's) from the search's start. ``drift``:
    it keeps moving with the drift model during the episode (a neutrally buoyant hull with
    the deep current, a glide down the slope, a surfaced hull with wind and waves); the cloud
    it rests in is the same, so both share the Monte Carlo.
    """

    target_motion: Literal["frozen", "drift"] = "frozen"


@dataclass(frozen=True)
class Scenario(Config):
    """One search scenario: everything the drift model and the search need."""

    name: str = "ionian"
    description: str = ""
    host_ship: HostShipConfig = HostShipConfig()
    sea: SeaConfig = SeaConfig()
    submersible: SubmersibleConfig = SubmersibleConfig()
    loss: LossConfig = LossConfig()
    uncertainty: UncertaintyConfig = UncertaintyConfig()
    integration: IntegrationConfig = IntegrationConfig()
    randomisation: RandomisationConfig = RandomisationConfig()
    search: SearchConfig = SearchConfig()

    def validate(self) -> None:
        if self.loss.last_known_lat_deg is not None:
            object.__setattr__(self, "loss", self._loss_in_metres())
        # Both ends of every distribution must make a valid scenario (names the field).
        fields = self.randomisation.fields
        fixed = self.replace(randomisation=RandomisationConfig(variants=1)) if fields else self
        for name, dist in fields.items():
            for end in (dist.low, dist.high):
                try:
                    _with_field(fixed, RANDOMISABLE[name], end)
                except ConfigError as exc:
                    raise ConfigError(f"randomisation.{name}: {exc}") from None

    def _loss_in_metres(self) -> LossConfig:
        """The loss with its last known position in degrees turned into metres from the ship."""
        # the frame is pure geometry; imported here since the ocean package reads scenarios
        from .ocean.frame import LocalFrame

        loss, ship = self.loss, self.host_ship
        north, east = LocalFrame(ship.lat_deg, ship.lon_deg).to_ned(
            loss.last_known_lat_deg, loss.last_known_lon_deg
        )
        distance_m = math.hypot(float(north), float(east))
        if distance_m > MAX_LKP_DISTANCE_M:
            raise ConfigError(
                f"loss.last_known_lat_deg / last_known_lon_deg = {loss.last_known_lat_deg}, "
                f"{loss.last_known_lon_deg}: {distance_m / 1000:.0f} km from the host ship; must "
                f"be within {MAX_LKP_DISTANCE_M / 1000:.0f} km"
            )
        return loss.replace(
            last_known_north_m=float(north),
            last_known_east_m=float(east),
            last_known_lat_deg=None,
            last_known_lon_deg=None,
        )

    @property
    def last_known_latlon_deg(self) -> tuple[float, float]:
        """The last known position as (lat, lon) in degrees, WGS84."""
        from .ocean.frame import LocalFrame

        ship, loss = self.host_ship, self.loss
        lat, lon = LocalFrame(ship.lat_deg, ship.lon_deg).to_latlon(
            loss.last_known_north_m, loss.last_known_east_m
        )
        return float(lat), float(lon)

    def variant(self, index: int) -> Scenario:
        """Variant ``index`` of a randomised scenario (itself when nothing is randomised)."""
        fields = self.randomisation.fields
        if not fields:
            return self
        rng = np.random.default_rng([index, 0x5CE7A210])
        scenario: Config = self.replace(randomisation=RandomisationConfig(variants=1))
        for name, dist in fields.items():
            scenario = _with_field(
                scenario, RANDOMISABLE[name], float(rng.uniform(dist.low, dist.high))
            )
        return scenario.replace(name=f"{self.name}#{index}")


def _with_field(config: Config, dotted: str, value: float) -> Config:
    head, _, rest = dotted.partition(".")
    if not rest:
        return config.replace(**{head: value})
    return config.replace(**{head: _with_field(getattr(config, head), rest, value)})


def _shipped_dir() -> Path:
    return Path(str(resources.files("subsearch_env") / "configs"))


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped with the package."""
    return sorted(
        p.stem
        for p in _shipped_dir().glob("*.yaml")
        if p.stem not in ("devices", "generator") and not p.stem.startswith(("ppo_", "rllib_"))
    )


def scenario_path(name_or_path: str | Path) -> Path:
    """The YAML of a shipped scenario's name, or the path itself."""
    path = Path(name_or_path)
    if path.suffix:
        return path
    path = _shipped_dir() / f"{name_or_path}.yaml"
    if not path.is_file():
        known = ", ".join(shipped_scenarios())
        raise ConfigError(f"scenario {str(name_or_path)!r}: unknown (shipped: {known})")
    return path


# The top-level keys of a problem instance file: a scenario plus the env that searches it.
INSTANCE_SECTIONS = frozenset({"scenario", "env"})


def _merged(base: dict, changes: dict) -> dict:
    out = dict(base)
    for key, value in changes.items():
        both_maps = isinstance(value, dict) and isinstance(out.get(key), dict)
        out[key] = _merged(out[key], value) if both_maps else value
    return out


def _scenario_mapping(path: Path, seen: tuple[Path, ...] = ()) -> dict:
    """The YAML mapping of a scenario, with ``base: NAME_OR_PATH`` resolved (a deep merge)."""
    if path in seen:
        raise ConfigError(f"{path}: base scenarios form a cycle")
    data = load_yaml(path) or {}
    if isinstance(data, dict) and INSTANCE_SECTIONS & set(data) and "sea" not in data:
        # a problem instance (``envs.instances``): its scenario section is the scenario
        data = data.get("scenario")
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: scenario: must be a mapping of scenario fields")
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: must be a mapping of scenario fields")
    sea = data.get("sea")
    if isinstance(sea, dict) and isinstance(sea.get("bathymetry_file"), str):
        # A grid named in a YAML is found beside that YAML, wherever Python runs.
        data = {
            **data,
            "sea": {**sea, "bathymetry_file": str(path.parent / sea["bathymetry_file"])},
        }
    loss = data.get("loss")
    if isinstance(loss, dict) and isinstance(loss.get("time_utc"), date):
        # YAML reads an unquoted 2023-06-18T09:45:00Z as a timestamp: the field takes its text
        data = {**data, "loss": {**loss, "time_utc": loss["time_utc"].isoformat()}}
    if "base" not in data:
        return data
    changes = dict(data)
    base = changes.pop("base")
    if not isinstance(base, str):
        raise ConfigError(f"{path}: base = {base!r}: must be a scenario name or path")
    base_path = scenario_path(base if Path(base).suffix == "" else path.parent / base)
    return _merged(
        _without_other_lkp(_scenario_mapping(base_path, (*seen, path)), changes), changes
    )


_LKP_KEYS = (
    ("last_known_north_m", "last_known_east_m"),
    ("last_known_lat_deg", "last_known_lon_deg"),
)


def _without_other_lkp(base: dict, changes: dict) -> dict:
    """``base`` without its last known position where ``changes`` gives one the other way
    (degrees over a base's metres, or metres over its degrees)."""
    loss, base_loss = changes.get("loss"), base.get("loss")
    if not isinstance(loss, dict) or not isinstance(base_loss, dict):
        return base
    named = {key for key, value in loss.items() if value is not None}
    for given, other in (_LKP_KEYS, _LKP_KEYS[::-1]):
        if set(given) & named:
            base_loss = {k: v for k, v in base_loss.items() if k not in other}
    return {**base, "loss": base_loss}


def read_scenario(name_or_path: str | Path = "ionian") -> Scenario:
    """A shipped scenario by name (``"ionian"``) or a YAML file by path, its fields checked.

    A YAML may start from another with ``base: ionian`` and change only some fields. The
    checks that need the data are the ocean's: ``subsearch_env.load_scenario`` runs both.
    """
    path = scenario_path(name_or_path)
    try:
        return from_mapping(Scenario, _scenario_mapping(path))
    except ConfigError as exc:
        named = str(exc).startswith(f"{path}:")  # load_yaml's errors name the file already
        raise ConfigError(str(exc) if named else f"{path}: {exc}") from None
