"""subsearch: Gymnasium and PettingZoo environments for finding a lost submersible."""

from . import _numba_cache  # noqa: F401 - before any kernel: stamps caches with their imports
from .config import ConfigError
from .drift import DriftResult, simulate_drift
from .ocean import load_scenario
from .registration import register_envs
from .scenario import Scenario

register_envs()

__version__ = "0.1.0"

__all__ = [
    "ConfigError",
    "DriftResult",
    "Scenario",
    "__version__",
    "load_scenario",
    "simulate_drift",
]
