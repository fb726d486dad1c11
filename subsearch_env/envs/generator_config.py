"""The scenario generator's ranges (``configs/generator.yaml``), as frozen validated configs.

Every range is a ``{low, high}`` mapping: :class:`~subsearch_env.scenario.Uniform`, or
:class:`LogUniform` (drawn uniformly in log space) for quantities spread over decades. A range
whose ends fall outside what the field allows raises :class:`~subsearch_env.config.ConfigError`
naming the field and the allowed range, as for scenarios. :mod:`.generator` draws from it.
"""

from __future__ import annotations

from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, ClassVar, Literal

from ..config import Config, ConfigError, bounded, from_mapping, load_yaml
from ..scenario import Uniform
from ..search.devices import get_device
from .instances import MAX_FLEET, MAX_TARGETS

__all__ = [
    "CurrentDraw",
    "GeneratorConfig",
    "IntRange",
    "LogUniform",
    "LossDraw",
    "SeaDraw",
    "SubmersibleDraw",
    "WavesDraw",
    "WindDraw",
    "generator_path",
    "load_generator",
]

DensityMode = Literal["teos10", "teos10_xyz", "paper"]


@dataclass(frozen=True)
class LogUniform(Uniform):
    """A log-uniform distribution on [low, high], low > 0 (equal bounds: a fixed value)."""

    def validate(self) -> None:
        super().validate()
        if not self.low > 0.0:
            raise ConfigError(f"low = {self.low}: must be > 0 (a log-uniform range)")


@dataclass(frozen=True)
class IntRange(Config):
    """Integers drawn uniformly from low..high, both included."""

    low: int
    high: int

    def validate(self) -> None:
        if not self.low <= self.high:
            raise ConfigError(f"low = {self.low}, high = {self.high}: low must be <= high")


class _Ranges(Config):
    """A config whose range fields must lie within ``_RANGES[name] = (min, max)``."""

    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {}

    def validate(self) -> None:
        for name, (lo, hi) in self._RANGES.items():
            dist = getattr(self, name)
            for end in ("low", "high"):
                value = getattr(dist, end)
                if not lo <= value <= hi:
                    raise ConfigError(f"{name}.{end} = {value!r}: must be in [{lo:g}, {hi:g}]")


def _check_direction(name: str, dist: Uniform) -> None:
    """A direction range: low in [0, 360), high in [low, low + 360] (drawn modulo 360, so
    ``{low: 300, high: 420}`` spans north-west through north to east-north-east)."""
    if not 0.0 <= dist.low < 360.0:
        raise ConfigError(f"{name}.low = {dist.low!r}: must be in [0, 360)")
    if not dist.high <= dist.low + 360.0:
        raise ConfigError(
            f"{name}.high = {dist.high!r}: must be in [low, low + 360] = "
            f"[{dist.low:g}, {dist.low + 360.0:g}]"
        )


@dataclass(frozen=True)
class LossDraw(_Ranges):
    """The loss event: the dive, where and when contact was lost, the heading."""

    dive_depth_m: LogUniform = LogUniform(50.0, 1000.0)
    depth_std_m: Uniform = Uniform(10.0, 40.0)
    offset_m: Uniform = Uniform(0.0, 5000.0)
    time_since_contact_s: LogUniform = LogUniform(300.0, 21600.0)
    heading_std_deg: Uniform = Uniform(10.0, 45.0)
    unknown_heading_probability: float = bounded(0.1, ge=0.0, le=1.0)

    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {
        "dive_depth_m": (1.0, 11000.0),
        "depth_std_m": (0.0, 1000.0),
        "offset_m": (0.0, 50000.0),
        "time_since_contact_s": (1.0, 86400.0),
        "heading_std_deg": (0.0, 180.0),
    }


@dataclass(frozen=True)
class SubmersibleDraw(_Ranges):
    """The hull's trim and its flooding.

    ``trim_kgpm3``: the dry hull's mean density minus the surface water's at the ship (the
    pilot trims for the site). Flooding adds ``ingress_limit_m3`` of water at
    ``ingress_rate_m3ps``; a draw whose flooded hull is not at least
    ``min_sinking_excess_kgpm3`` denser than the surface water is drawn again (such a hull
    would float back up, out of reach of a seafloor search).
    """

    trim_kgpm3: Uniform = Uniform(-3.0, 3.0)
    ingress_limit_m3: Uniform = Uniform(0.05, 1.0)
    ingress_rate_m3ps: LogUniform = LogUniform(0.0005, 0.02)
    min_sinking_excess_kgpm3: float = bounded(2.0, ge=0.0, le=100.0)

    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {
        "trim_kgpm3": (-50.0, 50.0),
        "ingress_limit_m3": (0.0, 10.0),
        "ingress_rate_m3ps": (1e-6, 100.0),
    }


@dataclass(frozen=True)
class WindDraw(_Ranges):
    """10-m wind: speed and the direction it blows from (a direction range, see below)."""

    speed_10m_mps: Uniform = Uniform(1.0, 14.0)
    from_deg: Uniform = Uniform(0.0, 360.0)

    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {"speed_10m_mps": (0.0, 30.0)}

    def validate(self) -> None:
        super().validate()
        _check_direction("from_deg", self.from_deg)


@dataclass(frozen=True)
class WavesDraw(_Ranges):
    """Two wave trains: the wind sea and a swell.

    The wind sea runs downwind with ``development`` times the fully developed
    (Pierson-Moskowitz) height, H = 0.0226 U10^2, and period T = 0.75 U10 development^(2/3)
    (fetch-limited seas are lower and shorter, JONSWAP's H ~ X^(1/2), T ~ X^(1/3)).
    """

    development: Uniform = Uniform(0.4, 1.0)
    swell_height_m: Uniform = Uniform(0.0, 1.5)
    swell_period_s: Uniform = Uniform(6.0, 10.0)
    swell_toward_deg: Uniform = Uniform(0.0, 360.0)

    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {
        "development": (0.01, 1.0),
        "swell_height_m": (0.0, 15.0),
        "swell_period_s": (1.0, 30.0),
    }

    def validate(self) -> None:
        super().validate()
        _check_direction("swell_toward_deg", self.swell_toward_deg)


@dataclass(frozen=True)
class CurrentDraw(_Ranges):
    """Ocean current: surface speed, direction, and a surface-intensified profile.

    The speed factor at depth z is deep + (1 - deep) exp(-z / decay_depth_m), sampled at
    :data:`PROFILE_DEPTHS_M` (``deep_factor`` is the abyssal flow's share of the surface one).
    """

    speed_mps: Uniform = Uniform(0.05, 0.5)
    toward_deg: Uniform = Uniform(0.0, 360.0)
    decay_depth_m: LogUniform = LogUniform(100.0, 1000.0)
    deep_factor: Uniform = Uniform(0.05, 0.3)

    PROFILE_DEPTHS_M: ClassVar[tuple[float, ...]] = (
        0.0, 50.0, 100.0, 200.0, 500.0, 1000.0, 2000.0, 4000.0, 6000.0
    )  # fmt: skip
    _RANGES: ClassVar[dict[str, tuple[float, float]]] = {
        "speed_mps": (0.0, 5.0),
        "decay_depth_m": (1.0, 10000.0),
        "deep_factor": (0.0, 1.0),
    }

    def validate(self) -> None:
        super().validate()
        _check_direction("toward_deg", self.toward_deg)


@dataclass(frozen=True)
class SeaDraw(Config):
    """One sea the generator draws from, with its own forcing ranges.

    ``base``: the scenario (shipped name, or a path relative to the generator YAML) whose
    undrawn fields the instances keep: the hull, the uncertainty model, the integration, the
    seafloor friction and eq 17's corrections. ``region`` names the shipped ETOPO5 grid and the
    Levitus T/S box of ``teos10`` densities; ``bathymetry_file`` (a NetCDF-3 grid, path
    relative to the YAML) replaces the grid. ``weight``: the sea's share of the draws.
    """

    region: Literal["ionian", "caribbean"]
    base: str = "ionian"
    bathymetry_file: str | None = None
    weight: float = bounded(1.0, gt=0.0)
    density_modes: tuple[DensityMode, ...] = ("teos10", "teos10_xyz", "paper")
    wind: WindDraw = WindDraw()
    waves: WavesDraw = WavesDraw()
    current: CurrentDraw = CurrentDraw()

    def validate(self) -> None:
        modes = self.density_modes
        if not modes or len(set(modes)) != len(modes):
            raise ConfigError(
                f"density_modes = {list(modes)}: must name each of teos10, teos10_xyz, paper "
                "at most once, at least one"
            )


@dataclass(frozen=True)
class GeneratorConfig(Config):
    """The generator's ranges: the seas, the loss event, the hull, and who searches.

    A host ship is admissible where the seafloor lies ``seafloor_clearance_m`` below the dive
    at the ship and at the last known position, where the sea (no land node of the grid) holds
    every point the vehicle may have cruised to, and where that reach and the ship stay
    ``edge_margin_m`` inside the grid (room for the drift and the belief grid).
    ``max_tries`` positions are drawn before a sea is declared to have none.
    ``drift_probability``: the share of scenarios whose target keeps drifting while it is
    searched for (``search.target_motion: drift``), drawn from a stream of its own, so that
    the other draws of a seed do not depend on it.
    """

    seas: tuple[SeaDraw, ...]
    name: str = "generator"
    loss: LossDraw = LossDraw()
    submersible: SubmersibleDraw = SubmersibleDraw()
    devices: tuple[str, ...] = ("rov", "auv", "sonar")
    fleet_size: IntRange = IntRange(1, MAX_FLEET)
    fleet_targets: IntRange = IntRange(1, MAX_TARGETS)
    seafloor_clearance_m: float = bounded(100.0, ge=0.0, le=5000.0)
    edge_margin_m: float = bounded(20000.0, ge=0.0, le=1e6)
    max_tries: int = bounded(2000, ge=1, le=1_000_000)
    drift_probability: float = bounded(0.0, ge=0.0, le=1.0)

    def validate(self) -> None:
        if not self.seas:
            raise ConfigError("seas: must list at least one sea")
        if not self.devices or len(set(self.devices)) != len(self.devices):
            raise ConfigError(
                f"devices = {list(self.devices)}: must name at least one device, each once"
            )
        for name in self.devices:
            try:
                get_device(name)
            except ConfigError as exc:
                raise ConfigError(f"devices: {exc}") from None
        for field, top in (("fleet_size", min(MAX_FLEET, len(self.devices))),
                           ("fleet_targets", MAX_TARGETS)):  # fmt: skip
            rng = getattr(self, field)
            for end in ("low", "high"):
                value = getattr(rng, end)
                if not 1 <= value <= top:
                    raise ConfigError(f"{field}.{end} = {value!r}: must be in [1, {top}]")


def _shipped_dir() -> Path:
    return Path(str(resources.files("subsearch_env") / "configs"))


def generator_path(name_or_path: str | Path) -> Path:
    """The YAML of a shipped generator config's name (``generator``), or the path itself."""
    path = Path(name_or_path)
    return path if path.suffix else _shipped_dir() / f"{name_or_path}.yaml"


def _resolved(data: Any, folder: Path) -> Any:
    """The seas' ``base`` and ``bathymetry_file`` paths made absolute, from ``folder``."""
    if not isinstance(data, dict) or not isinstance(data.get("seas"), list):
        return data
    seas = []
    for sea in data["seas"]:
        if isinstance(sea, dict):
            sea = dict(sea)
            grid = sea.get("bathymetry_file")
            if isinstance(grid, str):
                sea["bathymetry_file"] = str((folder / grid).resolve())
            base = sea.get("base")
            if isinstance(base, str) and Path(base).suffix:
                sea["base"] = str((folder / base).resolve())
        seas.append(sea)
    return {**data, "seas": seas}


def load_generator(name_or_path: str | Path = "generator") -> GeneratorConfig:
    """A generator config by shipped name (``generator``) or path, every field checked."""
    path = generator_path(name_or_path)
    data = load_yaml(path)
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: must be a mapping of generator fields")
    try:
        return from_mapping(GeneratorConfig, _resolved(data, path.parent))
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
