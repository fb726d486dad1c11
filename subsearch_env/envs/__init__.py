"""The episode logic: SubSearch-v0, its vector env, the PettingZoo env and the SB3 adapters.

The SB3 adapters import stable-baselines3 (and torch) on first use, not with this package.
"""

from typing import Any

from .search_env import SubSearchEnv, make_config
from .types import EnvConfig, EnvParams, EnvState, ObservationConfig, ObsLayout, Own, RewardConfig
from .vector_env import SubSearchVectorEnv

__all__ = [
    "EnvConfig",
    "EnvParams",
    "EnvState",
    "MultiSearchVecEnvSB3",
    "ObsLayout",
    "ObservationConfig",
    "Own",
    "RewardConfig",
    "SubSearchEnv",
    "SubSearchVecEnvSB3",
    "SubSearchVectorEnv",
    "make_config",
]


def __getattr__(name: str) -> Any:
    if name in ("SubSearchVecEnvSB3", "MultiSearchVecEnvSB3"):
        from . import sb3

        return getattr(sb3, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
