"""Problem instances: a scenario and the env that searches it, as one file.

An instance file has two sections::

    scenario:            # an ordinary scenario (``subsearch_env.scenario.Scenario``)
      name: gen-17
      sea: {region: caribbean, ...}
      ...
    env:                 # who searches: one device, or a fleet and its lost submersibles
      device: auv        # or  devices: [rov, sonar]  and  n_targets: 2

It is what the scenario generator (:mod:`.generator`) writes and what a frozen suite
(:mod:`.suites`) lists, so every result can be reproduced from a file. ``subsearch evaluate
--scenario FILE`` reads either an instance or a plain scenario YAML (``read_scenario`` takes
the ``scenario:`` section of an instance).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import yaml

from ..atomic import write_text
from ..config import Config, ConfigError, bounded, from_mapping, load_yaml, to_mapping
from ..scenario import INSTANCE_SECTIONS, Scenario, read_scenario
from ..search.devices import get_device

__all__ = ["Instance", "InstanceEnv", "read_instance", "sea_name", "write_instance"]

MAX_FLEET = 3  # devices of a fleet instance
MAX_TARGETS = 3  # submersibles lost together


@dataclass(frozen=True)
class InstanceEnv(Config):
    """Who searches an instance: ``device`` alone, or the fleet ``devices`` (then ``device``
    is unused) for ``n_targets`` submersibles lost together."""

    device: str = "rov"
    devices: tuple[str, ...] = ()
    n_targets: int = bounded(1, ge=1, le=MAX_TARGETS)

    def validate(self) -> None:
        for name in (self.device, *self.devices):
            get_device(name)  # an unknown device names the catalogue
        if len(self.devices) > MAX_FLEET:
            raise ConfigError(
                f"devices = {list(self.devices)}: at most {MAX_FLEET} devices in a fleet"
            )
        if self.n_targets > 1 and not self.devices:
            raise ConfigError(
                f"n_targets = {self.n_targets}: several targets are searched by a fleet "
                "(give devices)"
            )

    @property
    def fleet(self) -> bool:
        """True for a fleet instance (``multi_search_v0``), False for one device."""
        return bool(self.devices)


@dataclass(frozen=True)
class Instance(Config):
    """A problem instance: the scenario and the env that searches it."""

    scenario: Scenario
    env: InstanceEnv = field(default_factory=InstanceEnv)

    @property
    def sea(self) -> str:
        return sea_name(self.scenario)


def sea_name(scenario: Scenario) -> str:
    """``ionian`` / ``caribbean``, or the stem of a user grid's bathymetry file."""
    if scenario.sea.bathymetry_file is not None:
        return Path(scenario.sea.bathymetry_file).stem
    return scenario.sea.region


def read_instance(path: str | Path) -> Instance:
    """An instance file (``scenario:`` and ``env:``), or a plain scenario YAML (or a shipped
    scenario's name) searched by the default env; every field checked."""
    path = Path(path)
    data = load_yaml(path) if path.suffix else None
    env_data = {}
    if isinstance(data, dict) and INSTANCE_SECTIONS & set(data):
        unknown = sorted(str(k) for k in set(data) - INSTANCE_SECTIONS)
        if unknown:
            allowed = ", ".join(sorted(INSTANCE_SECTIONS))
            raise ConfigError(f"{path}: {unknown[0]}: unknown key (allowed: {allowed})")
        env_data = data.get("env") or {}
    scenario = read_scenario(path)
    try:
        env = from_mapping(InstanceEnv, env_data, "env")
    except ConfigError as exc:
        raise ConfigError(f"{path}: {exc}") from None
    return Instance(scenario=scenario, env=env)


def write_instance(instance: Instance, path: str | Path, comment: str = "") -> Path:
    """Write ``instance`` as an instance file (atomically); ``comment`` heads it as # lines."""
    head = "".join(f"# {line}\n" for line in comment.splitlines())
    body = yaml.safe_dump(to_mapping(instance), sort_keys=False, default_flow_style=None)
    write_text(path, head + body)
    return Path(path)
