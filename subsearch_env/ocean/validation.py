"""The ocean's checks of a scenario, and loading a scenario with them.

A scenario's fields are checked as it is parsed (:mod:`..scenario`); what needs the data (the
host ship and the loss point inside the grid, at sea and above the seafloor, also at both ends
of every randomised field of the loss event) is checked here, by building its ocean.
"""

from __future__ import annotations

from pathlib import Path

from ..config import ConfigError
from ..scenario import RANDOMISABLE, Scenario, read_scenario, scenario_path
from .sea import build_ocean

__all__ = ["load_scenario", "validate_scenario"]


def validate_scenario(scenario: Scenario, source: str | Path | None = None) -> None:
    """Raise ConfigError, naming the field, unless the drift can run ``scenario`` on its data.

    ``source`` (the YAML it came from) heads the errors of its randomised fields.
    """
    build_ocean(scenario)
    prefix = f"{source}: " if source is not None else ""
    for name, dist in scenario.randomisation.fields.items():
        group, _, field = RANDOMISABLE[name].partition(".")
        if group != "loss":
            continue
        for end in (dist.low, dist.high):
            try:
                loss = scenario.loss.replace(**{field: end})
                build_ocean(scenario.variant(0).replace(loss=loss))
            except ConfigError as exc:
                raise ConfigError(f"{prefix}randomisation.{name} = {end}: {exc}") from None


def load_scenario(name_or_path: str | Path = "ionian") -> Scenario:
    """A shipped scenario by name (``"ionian"``) or a YAML file by path, validated.

    A YAML may start from another with ``base: ionian`` and change only some fields. Checks
    that need the data (host ship and loss point inside the grid and at sea, for every
    variant's extremes too) run here, so a scenario that loads is one the drift model can run.
    """
    path = scenario_path(name_or_path)
    scenario = read_scenario(path)
    validate_scenario(scenario, path)
    return scenario
