"""Scenario sampling: the Monte Carlo cloud behind every episode, cached per scenario and seed.

An episode's lost submersible is one particle of the cloud and the searcher's prior is the
cloud itself, so belief and truth agree. The cloud is simulated once per (scenario, particles,
seed) and reused across resets and envs: a reset only draws a particle index.
"""

from __future__ import annotations

import functools

import numpy as np

from ..drift.cache import cached_cloud
from ..scenario import Scenario

__all__ = ["resting_cloud", "scenario_bank", "scenario_variants"]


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
