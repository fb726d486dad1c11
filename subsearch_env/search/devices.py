"""The search-device catalogue: the paper's eight candidates (§4.1), scored and specified.

Each :class:`DeviceSpec` carries the five EWM-TOPSIS criteria of §4.2 (Table 2's columns) and
what a search needs: kinematics, endurance, deployment, its sensor (§5.3.2's h and theta) and an
hourly cost. ``configs/devices.yaml`` says where every number comes from.

The hourly operating cost comes from the two cost criteria: the purchase price written off
over the service life, plus the yearly maintenance and utilisation cost, both spread over the
hours the device works a year,

    cost_per_h = purchase / (service_life_years * hours_per_year) + maintenance / hours_per_year.

It is the device's own cost; the host ship's day rate and crew come on top.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Literal, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..config import Config, ConfigError, bounded, from_mapping, load_yaml
from .sensors import Sensor
from .topsis import TopsisResult, ewm_topsis

__all__ = [
    "CRITERIA",
    "Criterion",
    "DeviceCatalogue",
    "DeviceSpec",
    "get_device",
    "load_devices",
    "rank_devices",
]


class Criterion(NamedTuple):
    """One column of the decision matrix."""

    field: str  # the DeviceSpec field holding the raw value
    label: str  # the paper's name (§4.2)
    benefit: bool  # False: a cost, lower is better


# Table 2's column order, C_i1 .. C_i5
CRITERIA: tuple[Criterion, ...] = (
    Criterion("purchase_cost_usd", "purchase cost", benefit=False),
    Criterion("maintenance_cost_usd_per_year", "maintenance and utilisation cost", benefit=False),
    Criterion("availability", "probability of availability", benefit=True),
    Criterion("sar_efficiency", "search-and-rescue efficiency", benefit=True),
    Criterion("environment_perception", "perception of environmental factors", benefit=True),
)


@dataclass(frozen=True)
class DeviceSpec(Config):
    """One search device: its TOPSIS criteria and its search specification.

    ``detects`` says where a target must be for the device to see it: ``seafloor`` devices work
    at ``sensor.altitude_m`` above the seabed and reach it at ``descent_speed_mps``;
    ``surface`` devices (aircraft, boats, ship-borne sensors) see only a surfaced target, their
    altitude is above the sea surface and they have no descent (``descent_speed_mps: null``).
    """

    name: str
    label: str
    detects: Literal["seafloor", "surface"]
    # the five criteria (§4.2)
    purchase_cost_usd: float = bounded(gt=0.0)
    maintenance_cost_usd_per_year: float = bounded(gt=0.0)
    availability: float = bounded(gt=0.0, le=1.0)
    sar_efficiency: float = bounded(ge=0.0, le=1.0)
    environment_perception: float = bounded(ge=0.0, le=1.0)
    # what the costs are spread over
    service_life_years: float = bounded(gt=0.0)
    operating_hours_per_year: float = bounded(gt=0.0, le=8766.0)
    # search
    cruise_speed_mps: float = bounded(gt=0.0)
    turn_rate_max_dps: float = bounded(gt=0.0, le=360.0)
    endurance_h: float = bounded(gt=0.0)
    launch_time_s: float = bounded(ge=0.0)  # deck to water (or air), ready to descend
    descent_speed_mps: float | None = bounded(gt=0.0)
    sensor: Sensor

    def validate(self) -> None:
        if self.detects == "seafloor" and self.descent_speed_mps is None:
            raise ConfigError(
                "descent_speed_mps = None: a seafloor device needs a descent speed (> 0)"
            )
        if self.detects == "surface" and self.descent_speed_mps is not None:
            raise ConfigError(
                f"descent_speed_mps = {self.descent_speed_mps}: must be null for a surface device"
            )

    @property
    def seafloor_capable(self) -> bool:
        """Can it find a target resting on the seabed?"""
        return self.detects == "seafloor"

    @property
    def hourly_cost_usd(self) -> float:
        """Device cost per operating hour, from the two cost criteria (module docstring)."""
        write_off = self.purchase_cost_usd / self.service_life_years
        return (write_off + self.maintenance_cost_usd_per_year) / self.operating_hours_per_year

    @property
    def endurance_s(self) -> float:
        return 3600.0 * self.endurance_h

    @property
    def turn_radius_min_m(self) -> float:
        """Tightest turn at cruise speed, v / omega."""
        return self.cruise_speed_mps / math.radians(self.turn_rate_max_dps)

    @property
    def criteria_values(self) -> tuple[float, ...]:
        """The raw criteria in :data:`CRITERIA` order."""
        return tuple(getattr(self, c.field) for c in CRITERIA)

    def deployment_time_s(self, seafloor_depth_m: float) -> float:
        """Launch, then (seafloor devices) descent to working altitude over that depth."""
        if self.detects == "surface":
            return self.launch_time_s
        altitude = self.sensor.altitude_m
        if not seafloor_depth_m > altitude:
            raise ValueError(
                f"seafloor_depth_m = {seafloor_depth_m}: must be > the working altitude "
                f"{altitude} m of {self.name}"
            )
        return self.launch_time_s + (seafloor_depth_m - altitude) / self.descent_speed_mps


@dataclass(frozen=True)
class DeviceCatalogue(Config):
    """The candidate devices, as ``configs/devices.yaml`` lists them."""

    devices: tuple[DeviceSpec, ...]

    def validate(self) -> None:
        if len(self.devices) < 2:
            raise ConfigError(f"devices: must list >= 2 devices, got {len(self.devices)}")
        seen: set[str] = set()
        for i, device in enumerate(self.devices):
            if device.name in seen:
                raise ConfigError(f"devices[{i}].name = {device.name!r}: duplicate device name")
            seen.add(device.name)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(d.name for d in self.devices)

    def get(self, name: str) -> DeviceSpec:
        """The device called ``name``; ConfigError naming the known devices otherwise."""
        for device in self.devices:
            if device.name == name:
                return device
        raise ConfigError(f"device {name!r}: unknown device (allowed: {', '.join(self.names)})")

    def decision_matrix(self) -> NDArray[np.float64]:
        """C of §4.2: one row per device, one column per criterion of :data:`CRITERIA`."""
        return np.array([d.criteria_values for d in self.devices], dtype=np.float64)


def load_devices(path: str | Path | None = None) -> DeviceCatalogue:
    """The catalogue from ``path``, or the shipped ``configs/devices.yaml``."""
    if path is None:
        return _shipped_catalogue()
    data = load_yaml(path)  # its errors name the file; so do those of the fields
    try:
        return from_mapping(DeviceCatalogue, data)
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None


@functools.lru_cache(maxsize=1)
def _shipped_catalogue() -> DeviceCatalogue:
    with resources.as_file(resources.files("subsearch_env") / "configs" / "devices.yaml") as f:
        return from_mapping(DeviceCatalogue, load_yaml(f))


def get_device(name: str, catalogue: DeviceCatalogue | None = None) -> DeviceSpec:
    """One device of ``catalogue`` (default: the shipped one) by name."""
    return (catalogue or load_devices()).get(name)


def rank_devices(catalogue: DeviceCatalogue | None = None) -> TopsisResult:
    """EWM-TOPSIS over the catalogue's decision matrix (§4.3, §7.3)."""
    catalogue = catalogue or load_devices()
    return ewm_topsis(
        catalogue.decision_matrix(),
        benefit=[c.benefit for c in CRITERIA],
        alternatives=catalogue.names,
        criteria=[c.field for c in CRITERIA],
    )
