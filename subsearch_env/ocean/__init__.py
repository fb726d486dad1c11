"""The sea as fields in the local NED frame: bathymetry, density and currents.

:func:`build_ocean` (:mod:`.sea`) turns a scenario into an :class:`Ocean`, the grid and depth
tables the drift kernels interpolate; :func:`load_scenario` (:mod:`.validation`) reads a
scenario and checks it against the data, so a scenario that loads is one the drift can run.
"""

from .bathymetry import Bathymetry, load_bathymetry
from .frame import LocalFrame
from .sea import Ocean, build_ocean
from .validation import load_scenario, validate_scenario

__all__ = [
    "Bathymetry",
    "LocalFrame",
    "Ocean",
    "build_ocean",
    "load_bathymetry",
    "load_scenario",
    "validate_scenario",
]
