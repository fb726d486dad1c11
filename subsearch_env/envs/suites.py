"""Frozen benchmark suites: lists of problem instances that never change once published.

A suite file (``configs/suites/NAME.yaml``, shipped as package data)::

    suite: test
    version: 1
    fleet: false
    episode_seed: 0            # episode k of every scenario is seeded episode_seed + k
    description: ...
    entries:
      - id: test-000
        seed: 2000000          # the generator seed that drew it
        tags: [caribbean, deep, neutral]
        scenario: {...}        # written out whole: later code defaults cannot change it
        env: {device: auv}

``test-moving`` (:data:`MOVING_SUITES`) holds moving targets (``search.target_motion:
drift``), versioned apart from the others. ``train`` is not a file: it is the generator
itself over seeds from :data:`TRAIN_SEEDS_FROM` (``generator.train_instance``). A results
table names the suite, its version and the code's version.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from ..config import ConfigError, from_mapping, load_yaml
from ..scenario import Scenario
from .instances import Instance, InstanceEnv

__all__ = [
    "MOVING_SUITES",
    "SUITES",
    "SUITE_SEEDS",
    "TRAIN_SEEDS_FROM",
    "Suite",
    "SuiteEntry",
    "load_suite",
    "suite_path",
]

SUITES = ("val", "test", "test-fleet", "val-fleet")  # the frozen suites shipped with the package
MOVING_SUITES = ("test-moving",)  # shipped too: moving targets, a benchmark of their own
TRAIN_SEEDS_FROM = 1_000_000  # the train suite: generator seeds from here up
# The generator seeds each frozen suite was drawn from (scripts/make_suites.py): disjoint,
# and all below the train seeds.
SUITE_SEEDS = {
    "val": range(100_000, 200_000),
    "test": range(200_000, 300_000),
    "test-fleet": range(300_000, 400_000),
    "val-fleet": range(400_000, 500_000),
    "test-moving": range(500_000, 600_000),
}
_SUITE_KEYS = {"suite", "version", "fleet", "episode_seed", "description", "entries"}
_ENTRY_KEYS = {"id", "seed", "tags", "scenario", "env"}


@dataclass(frozen=True)
class SuiteEntry:
    """One scenario of a suite: its id, the generator seed that drew it, tags, the instance."""

    id: str
    seed: int
    tags: tuple[str, ...]
    instance: Instance

    @property
    def sea(self) -> str:
        return self.instance.sea


@dataclass(frozen=True)
class Suite:
    """A frozen suite: its name, version, whether its instances are fleets, and entries."""

    name: str
    version: int
    fleet: bool
    episode_seed: int
    description: str
    entries: tuple[SuiteEntry, ...]
    sha256: str  # of the file's bytes: two results tables of one suite compare only if equal

    def __len__(self) -> int:
        return len(self.entries)


def _suites_dir() -> Path:
    return Path(str(resources.files("subsearch_env") / "configs" / "suites"))


def suite_path(name_or_path: str | Path) -> Path:
    """The file of a shipped suite's name (``val``, ``test``, ``test-fleet``), or the path."""
    path = Path(name_or_path)
    if path.suffix:
        return path
    if str(name_or_path) == "train":
        raise ConfigError(
            "suite 'train': is the generator itself (seeds >= "
            f"{TRAIN_SEEDS_FROM:,}), not a file; benchmark on {', '.join(SUITES)}"
        )
    if str(name_or_path) not in SUITES + MOVING_SUITES:
        shipped = ", ".join(SUITES + MOVING_SUITES)
        raise ConfigError(f"suite {str(name_or_path)!r}: unknown (shipped: {shipped})")
    return _suites_dir() / f"{name_or_path}.yaml"


def load_suite(name_or_path: str | Path) -> Suite:
    """A shipped suite by name or a suite file by path, every entry's fields checked."""
    path = suite_path(name_or_path)
    data = load_yaml(path)
    if not isinstance(data, dict):
        raise ConfigError(
            f"{path}: must be a mapping with the keys {', '.join(sorted(_SUITE_KEYS))}"
        )
    _known_keys(data, _SUITE_KEYS, str(path))
    for key in ("suite", "version", "entries"):
        if key not in data:
            raise ConfigError(f"{path}: {key}: missing")
    name, version = data["suite"], data["version"]
    if not isinstance(name, str) or not name:
        raise ConfigError(f"{path}: suite = {name!r}: must be a non-empty string")
    if isinstance(version, bool) or not isinstance(version, int) or version < 1:
        raise ConfigError(f"{path}: version = {version!r}: must be an integer >= 1")
    fleet = data.get("fleet", False)
    episode_seed = data.get("episode_seed", 0)
    if not isinstance(fleet, bool):
        raise ConfigError(f"{path}: fleet = {fleet!r}: must be true or false")
    if isinstance(episode_seed, bool) or not isinstance(episode_seed, int) or episode_seed < 0:
        raise ConfigError(f"{path}: episode_seed = {episode_seed!r}: must be an integer >= 0")
    raw = data["entries"]
    if not isinstance(raw, list) or not raw:
        raise ConfigError(f"{path}: entries: must be a non-empty list")
    entries = tuple(_entry(e, f"{path}: entries[{i}]", fleet) for i, e in enumerate(raw))
    ids = [e.id for e in entries]
    if len(set(ids)) != len(ids):
        twice = next(i for i in ids if ids.count(i) > 1)
        raise ConfigError(f"{path}: entries: id {twice!r} appears more than once")
    return Suite(
        name=name,
        version=version,
        fleet=fleet,
        episode_seed=episode_seed,
        description=str(data.get("description", "")),
        entries=entries,
        sha256=hashlib.sha256(path.read_bytes()).hexdigest(),
    )


def _known_keys(data: dict[Any, Any], allowed: set[str], where: str) -> None:
    unknown = sorted(str(k) for k in set(data) - allowed)
    if unknown:
        raise ConfigError(
            f"{where}: {unknown[0]}: unknown key (allowed: {', '.join(sorted(allowed))})"
        )


def _entry(data: Any, where: str, fleet: bool) -> SuiteEntry:
    if not isinstance(data, dict):
        raise ConfigError(
            f"{where}: must be a mapping with the keys {', '.join(sorted(_ENTRY_KEYS))}"
        )
    _known_keys(data, _ENTRY_KEYS, where)
    for key in ("id", "seed", "scenario"):
        if key not in data:
            raise ConfigError(f"{where}: {key}: missing")
    entry_id, seed, tags = data["id"], data["seed"], data.get("tags", [])
    if not isinstance(entry_id, str) or not entry_id:
        raise ConfigError(f"{where}: id = {entry_id!r}: must be a non-empty string")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ConfigError(f"{where}: seed = {seed!r}: must be an integer >= 0")
    if not isinstance(tags, list) or not all(isinstance(t, str) for t in tags):
        raise ConfigError(f"{where}: tags = {tags!r}: must be a list of strings")
    try:
        scenario = from_mapping(Scenario, data["scenario"], "scenario")
        env = from_mapping(InstanceEnv, data.get("env") or {}, "env")
    except ConfigError as exc:
        raise ConfigError(f"{where} ({entry_id}): {exc}") from None
    if env.fleet != fleet:
        kind = "a fleet" if fleet else "a single-device"
        raise ConfigError(f"{where} ({entry_id}): env: {kind} suite takes only {kind} instance")
    return SuiteEntry(entry_id, seed, tuple(tags), Instance(scenario=scenario, env=env))
