"""The submersible's drift: the SPP model's dynamics and the Monte Carlo of resting positions."""

from .montecarlo import DriftResult, drift_params, sample_release, simulate_drift
from .physics import FORCING_COLUMNS, Constants, DriftParams
from .step import STATUS_NAMES

__all__ = [
    "STATUS_NAMES",
    "DriftParams",
    "DriftResult",
    "Constants",
    "FORCING_COLUMNS",
    "drift_params",
    "sample_release",
    "simulate_drift",
]
