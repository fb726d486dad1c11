"""Classical search policies for subsearch, all with SB3's ``predict`` interface.

``make_policy(name, env)`` builds one of :data:`BASELINES` to drive a SubSearch env (single,
vector or SB3 adapter): the paper's circular search (with its analytic P(t) in
:mod:`.analytic`), the IAMSAR expanding square, sector and parallel sweep, greedy belief search,
a receding-horizon planner on the searcher's own belief, and a random walk.
"""

from .analytic import LogisticFit, detection_probability, fit_logistic, swept_area_m2
from .base import BaselinePolicy, Policy, SearchSetup, search_setup
from .circular import CircularSearch, search_circle
from .greedy import GreedyBelief
from .iamsar import ExpandingSquare, ParallelSweep, SectorSearch
from .planner import RecedingHorizonPlanner
from .random_walk import RandomWalk
from .registry import BASELINES, make_policy
from .waypoints import PatternPolicy, WaypointPath

__all__ = [
    "BASELINES",
    "BaselinePolicy",
    "CircularSearch",
    "ExpandingSquare",
    "GreedyBelief",
    "LogisticFit",
    "ParallelSweep",
    "PatternPolicy",
    "Policy",
    "RandomWalk",
    "RecedingHorizonPlanner",
    "SearchSetup",
    "SectorSearch",
    "WaypointPath",
    "detection_probability",
    "fit_logistic",
    "make_policy",
    "search_circle",
    "search_setup",
    "swept_area_m2",
]
