"""Configs and batch-first state of the search episode (shapes in comments, B = envs)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, NamedTuple

import numpy as np

from ..config import Config, bounded
from ..search.belief import BeliefConfig

__all__ = ["EnvConfig", "EnvState", "KernelParams", "ObservationConfig", "RewardConfig"]


@dataclass(frozen=True)
class RewardConfig(Config):
    """Reward = -(hours of the step) - cost weight x its cost in k$ (+ optional shaping).

    ``shaping_scale`` > 0 adds the potential-based term gamma Phi(s') - Phi(s) with
    Phi = shaping_scale x POS (probability of success so far), and Phi = 0 at the find: by Ng,
    Harada and Russell (1999) it leaves the optimal policy unchanged for a learner whose
    discount is ``shaping_gamma``.
    """

    cost_weight_per_kusd: float = bounded(0.05, ge=0.0)
    shaping_scale: float = bounded(0.0, ge=0.0)
    shaping_gamma: float = bounded(0.99, gt=0.0, le=1.0)


@dataclass(frozen=True)
class ObservationConfig(Config):
    """A coarse map of the whole belief and a window of it around the device."""

    coarse_cells: int = bounded(12, ge=2, le=64)
    window_cells: int = bounded(9, ge=1, le=63)

    def validate(self) -> None:
        if self.window_cells % 2 == 0:
            from ..config import ConfigError

            raise ConfigError(f"window_cells = {self.window_cells}: must be odd")


@dataclass(frozen=True)
class EnvConfig(Config):
    """Everything ``SubSearch-v0`` takes besides the scenario (see the env's docstring)."""

    device: str = "rov"
    decision_interval_s: float = bounded(120.0, gt=0.0, le=3600.0)
    sub_steps: int = bounded(4, ge=1, le=64)
    action_type: Literal["continuous", "discrete"] = "continuous"
    belief: BeliefConfig = field(default_factory=BeliefConfig)
    observation: ObservationConfig = field(default_factory=ObservationConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    cloud_particles: int = bounded(20000, ge=100)
    cloud_seed: int = bounded(0, ge=0)
    life_support_h: float = bounded(72.0, gt=0.0)  # paper Table 1


class KernelParams(NamedTuple):
    """The scalars of the step kernel (scalars only: cheap to pass into numba)."""

    interval_s: float
    sub_steps: int
    horizon_s: float  # life support left after the loss
    initial_cost_usd: float  # all devices' cost until the first is on station
    cost_weight_per_kusd: float
    shaping_scale: float
    shaping_gamma: float
    grid_x0_m: float
    grid_y0_m: float
    cell_m: float
    half_extent_m: float
    coarse_cells: int
    window_cells: int
    subsamples: int
    particles: bool  # belief kind
    index_split: int  # particle belief: index cells per cell axis


@dataclass(frozen=True, eq=False)
class EnvState:
    """Mutable, batch-first state of E episodes of A devices and K targets (kernels edit it)."""

    device: np.ndarray  # (E, A, 4) x_m, y_m, heading_rad, speed_mps
    on_station: np.ndarray  # (E, A) bool: the device's sensor has looked since deployment
    clock: np.ndarray  # (E, 5) elapsed_s, pos, cost_usd, swept_m2, unbilled_s
    targets: np.ndarray  # (E, K, 2) the true resting positions (never observed)
    found: np.ndarray  # (E, K) bool
    found_at_s: np.ndarray  # (E, K) mission clock of each find, inf until then
    key: np.ndarray  # (E,) uint64 per-episode key of the detection draws
    steps: np.ndarray  # (E,) int64 decisions taken this episode
    done: np.ndarray  # (E,) bool

    @classmethod
    def empty(cls, n_episodes: int, n_agents: int, n_targets: int) -> EnvState:
        return cls(
            device=np.zeros((n_episodes, n_agents, 4)),
            on_station=np.zeros((n_episodes, n_agents), dtype=np.bool_),
            clock=np.zeros((n_episodes, 5)),
            targets=np.zeros((n_episodes, n_targets, 2)),
            found=np.zeros((n_episodes, n_targets), dtype=np.bool_),
            found_at_s=np.full((n_episodes, n_targets), np.inf),
            key=np.zeros(n_episodes, dtype=np.uint64),
            steps=np.zeros(n_episodes, dtype=np.int64),
            done=np.ones(n_episodes, dtype=np.bool_),  # nothing to step before a reset
        )
