"""What every baseline shares: the searcher's prior knowledge, the observation decoder, predict.

A baseline is built from the env it will drive and reads, once, what the searcher knows before
the search starts: the Monte Carlo cloud of resting positions (paper §7.4.1) and its histogram,
the belief grid, the device's specification and the mission clock. That is prior knowledge,
not a leak; the true target is never read. Each step it decodes the device's position and
heading from the observation (features 0..3, see ``SubSearchEnv``), so one policy object
drives a single env, a vector env or the SB3 adapter alike.

Stateful baselines keep their per-env progress in SB3's ``state`` (an (E, k) array, one row per
env of the batch) and reset a row where ``episode_start`` is true, as recurrent SB3 policies do.
"""

from __future__ import annotations

import functools
from abc import ABC, abstractmethod
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import ndimage

from subsearch_env.config import ConfigError
from subsearch_env.drift.paths import TargetPaths
from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.types import Budget, ObsLayout, Own
from subsearch_env.search.belief import GridSpec
from subsearch_env.search.devices import DeviceSpec

__all__ = ["BaselinePolicy", "Policy", "SearchSetup", "search_setup", "steer", "unit_vectors"]


class Policy(Protocol):
    """Anything with SB3's ``predict``: the baselines here and a loaded SB3 model."""

    def predict(
        self,
        observation: np.ndarray,
        state: Any = None,
        episode_start: np.ndarray | None = None,
        deterministic: bool = False,
    ) -> tuple[np.ndarray, Any]: ...


@dataclass(frozen=True, eq=False)
class SearchSetup:
    """The searcher's prior knowledge of one env, read from its engine (metres, seconds)."""

    cloud_xy: NDArray[np.float64]  # (N, 2) resting positions, x north, y east of the host ship
    grid: GridSpec  # the belief grid
    prior: NDArray[np.float64]  # (n_x, n_y) cell probabilities of the cloud, sum 1
    device: DeviceSpec
    deployment_s: float  # launch and descent: the mission clock when the device is on station
    horizon_s: float  # the latest an episode's clock can reach: endurance or life support
    decision_interval_s: float
    sub_steps: int  # the legs a decision is flown in, each turning within the turn-rate limit
    half_extent_m: float  # the observation's unit of position
    block_x: NDArray[np.int64]  # (C + 1,) first fine row of each coarse block of the obs map
    block_y: NDArray[np.int64]  # (C + 1,) first fine column of each coarse block
    layout: ObsLayout  # where the parts of the device's own observation lie (no teammates)
    # (V, n_x, n_y): each variant's prior when a randomised scenario draws one per episode
    # (and shows it in the observation); ``prior`` is then their mixture. None: just ``prior``.
    variant_priors: NDArray[np.float64] | None = None
    # a moving target's paths (``drift.paths``; the first scene's): None for a still target
    paths: TargetPaths | None = None

    @property
    def priors(self) -> NDArray[np.float64]:
        """(V, n_x, n_y): the priors an episode can start from (V = 1 for a fixed scenario)."""
        return self.prior[None] if self.variant_priors is None else self.variant_priors

    @property
    def grid_centre_xy(self) -> NDArray[np.float64]:
        """The point the observation's position is measured from: the grid's centre."""
        g = self.grid
        return np.array(
            [g.origin_x_m + 0.5 * g.n_x * g.cell_m, g.origin_y_m + 0.5 * g.n_y * g.cell_m]
        )

    @property
    def step_m(self) -> float:
        """How far the device runs in one decision at cruise speed."""
        return self.device.cruise_speed_mps * self.decision_interval_s

    @property
    def coarse_cells(self) -> int:
        return self.layout.coarse_cells

    @property
    def window_cells(self) -> int:
        return self.layout.window_cells

    @property
    def obs_size(self) -> int:
        return self.layout.size

    @functools.cached_property
    def most_probable_xy(self) -> NDArray[np.float64]:
        """Centre of the densest cell of the prior smoothed over 3 x 3 cells, metres.

        Smoothing keeps the datum off a lone cell that a few particles happen to crowd.
        """
        smooth = ndimage.uniform_filter(self.prior, size=3, mode="constant")
        i, j = np.unravel_index(np.argmax(smooth), smooth.shape)
        g = self.grid
        return np.array([g.origin_x_m + (i + 0.5) * g.cell_m, g.origin_y_m + (j + 0.5) * g.cell_m])

    @functools.cached_property
    def mean_xy(self) -> NDArray[np.float64]:
        """The cloud's centre of mass: IAMSAR's datum, the expected resting position."""
        return self.cloud_xy.mean(axis=0)

    @functools.cached_property
    def principal_axes(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """The cloud's major and minor axes: unit vectors (2,), major first."""
        _, vectors = np.linalg.eigh(np.cov(self.cloud_xy.T))
        major = vectors[:, 1]
        # a fixed sign (northward, else eastward) keeps patterns independent of eigh's choice
        if major[0] < 0.0 or (major[0] == 0.0 and major[1] < 0.0):
            major = -major
        return major, np.array([-major[1], major[0]])

    def decode(self, obs: NDArray) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Device positions (E, 2) in metres and headings (E,) in radians from obs (E, D)."""
        xy = self.grid_centre_xy + self.half_extent_m * obs[:, Own.X : Own.Y + 1].astype(
            np.float64
        )
        return xy, np.arctan2(obs[:, Own.SIN_HEADING], obs[:, Own.COS_HEADING]).astype(np.float64)


def search_setup(env_or_engine: Any, agent: int | None = None) -> SearchSetup:
    """The prior knowledge of a SubSearch env, vector env, SB3 adapter (or their engine).

    Gymnasium wrappers are looked through (``unwrapped``). A baseline steers one device: that
    of a single-device engine, or device ``agent`` of a multi-device one (its own clock; the
    cloud and grid are shared).
    """
    engine = env_or_engine
    if not isinstance(engine, SearchEngine):
        engine = getattr(getattr(env_or_engine, "unwrapped", env_or_engine), "engine", None)
    if not isinstance(engine, SearchEngine):
        raise ConfigError(
            f"env: {type(env_or_engine).__name__} is not a SubSearch env, vector env, SB3 "
            "adapter or SearchEngine"
        )
    if agent is None:
        if engine.n_agents != 1:
            raise ConfigError(
                f"env: runs {engine.n_agents} devices; a baseline steers one (name its agent)"
            )
        agent = 0
    elif not 0 <= agent < engine.n_agents:
        raise ConfigError(f"agent = {agent}: the env runs devices 0 .. {engine.n_agents - 1}")
    if engine.config.action_type != "continuous":
        raise ConfigError(
            f"action_type = {engine.config.action_type!r}: the baselines command velocities "
            "(use 'continuous')"
        )
    device = engine.device_specs[agent]
    deployment_s = float(engine.deployment_s[agent])
    variant_priors = np.asarray(engine.priors, dtype=np.float64)
    return SearchSetup(
        cloud_xy=np.asarray(engine.cloud_xy, dtype=np.float64),
        grid=engine.grid,
        prior=variant_priors.mean(axis=0),
        device=device,
        deployment_s=deployment_s,
        # the latest any of its scenes' clocks can reach
        horizon_s=min(
            float(engine.params.budget[:, Budget.HORIZON_S].max()),
            deployment_s + device.endurance_s,
        ),
        decision_interval_s=engine.config.decision_interval_s,
        sub_steps=engine.config.sub_steps,
        half_extent_m=engine.half_extent_m,
        block_x=engine.params.block_x.copy(),
        block_y=engine.params.block_y.copy(),
        layout=ObsLayout.of(
            engine.layout.coarse_cells, engine.layout.window_cells,
            traits=engine.layout.has_traits,
        ),  # fmt: skip
        paths=engine.scene_paths[0] if engine.moving else None,
        variant_priors=variant_priors if len(variant_priors) > 1 else None,
    )


def unit_vectors(vectors: ArrayLike) -> NDArray[np.float64]:
    """Rows of ``vectors`` (E, 2) scaled to norm 1 (zero rows stay zero): full-speed commands."""
    v = np.asarray(vectors, dtype=np.float64)
    norm = np.hypot(v[:, 0], v[:, 1])[:, None]
    return np.divide(v, norm, out=np.zeros_like(v), where=norm > 1e-9)


def steer(xy: NDArray, heading: NDArray, aim: NDArray, turn_radius_m: float) -> NDArray[np.float64]:
    """Full-speed commands (E, 2) from ``xy`` (E, 2) toward ``aim`` (E, 2), metres.

    A device turning toward a point inside its tightest turning circle on that side circles it
    for ever; it holds its heading instead until the point has left that circle.
    """
    course = np.column_stack([np.cos(heading), np.sin(heading)])
    offset = aim - xy
    # the aim's side: +1 to the right (bearing increasing), -1 to the left
    side = np.where(course[:, 0] * offset[:, 1] - course[:, 1] * offset[:, 0] >= 0.0, 1.0, -1.0)
    right = np.column_stack([-course[:, 1], course[:, 0]])
    centre = xy + turn_radius_m * side[:, None] * right
    unreachable = np.hypot(*(aim - centre).T) < turn_radius_m
    return np.where(unreachable[:, None], course, unit_vectors(offset))


class BaselinePolicy(ABC):
    """SB3's ``predict`` over a batch, for policies that command a velocity each step.

    Subclasses give ``state_size`` (columns of per-env state, 0 for none), ``initial_state``
    and ``act``; the action is the commanded velocity (north, east) in cruise speeds.
    """

    state_size: int = 0

    def __init__(self, setup: SearchSetup) -> None:
        self.setup = setup

    def initial_state(self, rows: NDArray[np.intp], n: int) -> NDArray[np.float64]:
        """State rows (len(rows), state_size) of the envs ``rows`` of a batch of ``n`` that
        start an episode."""
        return np.zeros((rows.size, self.state_size))

    @abstractmethod
    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        """Commands (E, 2) for devices at ``xy`` (E, 2) m, ``heading`` (E,) rad; may edit state."""

    def predict(
        self,
        observation: ArrayLike,
        state: Any = None,
        episode_start: ArrayLike | None = None,
        deterministic: bool = False,
    ) -> tuple[NDArray[np.float32], NDArray[np.float64] | None]:
        """SB3's interface: obs (D,) or (E, D) -> (actions (2,) or (E, 2), next state).

        ``deterministic`` is accepted for SB3 compatibility: a heuristic's choice is its
        definition (the random walk draws from its own generator either way).
        """
        obs = np.asarray(observation)
        single = obs.ndim == 1
        batch = obs[None] if single else obs
        if batch.ndim != 2 or batch.shape[1] != self.setup.obs_size:
            raise ValueError(
                f"observation: must have shape ({self.setup.obs_size},) or (E, "
                f"{self.setup.obs_size}), got {obs.shape}"
            )
        n = batch.shape[0]
        if state is None:
            rows = self.initial_state(np.arange(n), n)
        else:
            rows = np.array(state, dtype=np.float64).reshape(n, self.state_size)
            if episode_start is not None:
                starts = np.broadcast_to(np.asarray(episode_start, dtype=bool), (n,))
                rows[starts] = self.initial_state(np.flatnonzero(starts), n)
        xy, heading = self.setup.decode(batch)
        actions = self.act(xy, heading, batch, rows).astype(np.float32)
        next_state = rows if self.state_size else None
        return (actions[0] if single else actions), next_state
