"""The baselines by name: ``make_policy(name, env)`` builds one to drive that env."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from subsearch_env.config import ConfigError

from .base import BaselinePolicy, SearchSetup, search_setup
from .circular import CircularSearch
from .greedy import GreedyBelief
from .iamsar import ExpandingSquare, ParallelSweep, SectorSearch
from .planner import RecedingHorizonPlanner
from .random_walk import RandomWalk

__all__ = ["BASELINES", "make_policy"]

# name -> factory(setup, seed); only the random walk draws random numbers
BASELINES: dict[str, Callable[[SearchSetup, int], BaselinePolicy]] = {
    "circular": lambda setup, seed: CircularSearch(setup),
    "expanding_square": lambda setup, seed: ExpandingSquare(setup),
    "sector": lambda setup, seed: SectorSearch(setup),
    "parallel_sweep": lambda setup, seed: ParallelSweep(setup),
    "greedy": lambda setup, seed: GreedyBelief(setup),
    "planner": lambda setup, seed: RecedingHorizonPlanner(setup),
    "random": lambda setup, seed: RandomWalk(setup, seed),
}


def make_policy(name: str, env_or_engine: Any, *, seed: int = 0) -> BaselinePolicy:
    """The baseline ``name`` for a SubSearch env, vector env, SB3 adapter or engine.

    ``seed`` seeds the random walk's generator; the other baselines are deterministic.
    """
    factory = BASELINES.get(name)
    if factory is None:
        raise ConfigError(f"policy {name!r}: unknown baseline (allowed: {', '.join(BASELINES)})")
    return factory(search_setup(env_or_engine), seed)
