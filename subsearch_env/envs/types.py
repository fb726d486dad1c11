"""The search episode's data, declared once (gymnax's ``EnvState``/``EnvParams``).

- :class:`EnvState`: what the compiled step reads and writes, one row per episode (E), with A
  devices and K targets each; the step's inputs (commands) and outputs (obs, reward, ...) too.
- :class:`EnvParams`: the scenes an engine's episodes are drawn from, one row per scene (S):
  a scene is a scenario (its belief grid, Monte Carlo cloud and priors) with a fleet (its
  devices' constants). Each episode reads the row ``EnvState.scene`` names, so every episode
  (every vector slot) can search its own sea with its own devices and its own belief.
- :class:`KernelParams`: the scalars every scene shares (the env's config).
- The named columns of the 2-d tables (:class:`Clock`, :class:`Device`, :class:`Agent`,
  :class:`Grid`, :class:`Budget`, :class:`RewardPart`) and the observation's layout
  (:class:`Own`, :class:`ObsLayout`).

Each array field is annotated with its dtype and shape (:func:`array`); the buffer table the
step is called with, its views in compiled code, allocation and pickling all follow from these
declarations (``envs.core``), so no list of buffers is kept by hand anywhere else. Shape
symbols: E episodes, A devices, K targets, S scenes, N particles of a scene's cloud, X and Y
cells of the belief grid, C coarse blocks a side, C1 = C + 1, M index cells + 1, D the
observation's length, T time slices of a moving target's paths (0 for still targets), G the
cells of a slice's index (X Y + 2), V the particles' changes of cell between slices; a column
enum stands for its number of columns.
"""

from __future__ import annotations

import typing
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Annotated, Any, Literal, NamedTuple

import numpy as np

from ..config import Config, ConfigError, bounded
from ..search.belief import BeliefConfig

__all__ = [
    "Agent",
    "ArraySpec",
    "Budget",
    "Clock",
    "Device",
    "EnvConfig",
    "EnvParams",
    "EnvState",
    "FLEET_SLOTS",
    "Grid",
    "KernelParams",
    "ObsLayout",
    "ObservationConfig",
    "Own",
    "TRAIT_CLIP",
    "Trait",
    "RewardConfig",
    "RewardPart",
    "XY_M",
    "allocate",
    "array_specs",
]

POSITION_CLIP = 20.0  # observed positions, in grid half-extents: room for the transit
TRAIT_CLIP = 64.0  # observed device traits, in belief cells or hours / 12
FLEET_SLOTS = 2  # the generalist fleet's teammate slots (observation.teammate_slots): fleets <= 3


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
    """A coarse map of the whole belief and a window of it around the device; with
    ``device_traits`` (SubSearch-v1) also the device's characteristics and the clock
    (:class:`Trait`), which one policy for every device and sea needs; in a fleet, the
    teammates' positions (``teammate_slots``)."""

    coarse_cells: int = bounded(12, ge=2, le=64)
    window_cells: int = bounded(9, ge=1, le=63)
    device_traits: bool = False
    # 0: every teammate's (x, y) in fleet order (the observation's length grows with the
    # fleet); k > 0: k slots of (x, y, present), the same length for fleets of up to k + 1
    teammate_slots: int = bounded(0, ge=0, le=8)

    def validate(self) -> None:
        if self.window_cells % 2 == 0:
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


# --- the columns of the step's tables -----------------------------------------------------


class Device(IntEnum):
    """``EnvState.device[e, a]``: where a device is and how it moves."""

    X_M = 0  # north of the host ship
    Y_M = 1  # east of the host ship
    HEADING_RAD = 2  # from north, clockwise
    SPEED_MPS = 3


XY_M = slice(Device.X_M, Device.Y_M + 1)  # a device's position (x, y) in its row


class Clock(IntEnum):
    """``EnvState.clock[e]``: the episode's mission clock and running totals."""

    ELAPSED_S = 0  # mission clock: from the host ship starting to deploy
    POS = 1  # probability of success so far
    COST_USD = 2
    SWEPT_M2 = 3
    UNBILLED_S = 4  # time before the first device is on station, billed with the first step


class RewardPart(IntEnum):
    """``EnvState.reward_parts[e]``: the step's reward, term by term."""

    TIME = 0  # minus the step's hours
    COST = 1  # minus cost weight x the step's cost in k$
    SHAPING = 2  # the potential-based shaping term


class Agent(IntEnum):
    """``EnvParams.agent[s, a]``: a device's constants, as the compiled step reads them."""

    SPEED_MPS = 0  # cruise speed
    TURN_RATE_RPS = 1
    SWATH_WIDTH_M = 2
    HOURLY_COST_USD = 3
    READY_AT_S = 4  # on station: launch and descent done
    LEAVES_AT_S = 5  # spent: endurance over
    SENSOR_MODEL = 6  # ``search.sensors`` model code
    SENSOR_REACH_M = 7
    SENSOR_PD = 8
    SENSOR_HAZARD_M2 = 9


class Grid(IntEnum):
    """``EnvParams.grid[s]``: a scene's belief grid (its X x Y cells are every scene's)."""

    ORIGIN_X_M = 0
    ORIGIN_Y_M = 1
    CELL_M = 2
    HALF_EXTENT_M = 3  # the observation's unit of position


class Budget(IntEnum):
    """``EnvParams.budget[s]``: a scene's clock limits and its fixed cost."""

    HORIZON_S = 0  # life support left after the loss: the clock's end
    START_S = 1  # the mission clock when the first device is on station
    INITIAL_COST_USD = 2  # every device's cost until then
    SLICE_S = 3  # a moving target's time slices (``search.moving``); 0: the targets are still


# --- array declarations --------------------------------------------------------------------


@dataclass(frozen=True)
class ArraySpec:
    """A field's dtype, shape (symbols, ints or column enums) and value at allocation."""

    dtype: type
    shape: tuple[Any, ...]
    fill: float = 0.0

    @property
    def ndim(self) -> int:
        return len(self.shape)

    def resolve(self, sizes: dict[str, int]) -> tuple[int, ...]:
        """The concrete shape for the given sizes of the symbols."""
        return tuple(
            len(s) if isinstance(s, type) else s if isinstance(s, int) else sizes[s]
            for s in self.shape
        )


def array(dtype: type, *shape: Any, fill: float = 0.0) -> Any:
    """The annotation of an array field: ``np.ndarray`` carrying its :class:`ArraySpec`."""
    return Annotated[np.ndarray, ArraySpec(dtype, shape, fill)]


f8, f4, i8, i4, u8, b1 = np.float64, np.float32, np.int64, np.int32, np.uint64, np.bool_


class EnvState(NamedTuple):
    """Mutable, batch-first state of E episodes (the compiled step edits it in place)."""

    commands: array(f8, "E", "A", 2)  # in: velocity commands, cruise speeds (north, east)
    device: array(f8, "E", "A", Device)
    on_station: array(b1, "E", "A")  # the device's sensor has looked since deployment
    clock: array(f8, "E", Clock)
    targets: array(f8, "E", "K", 2)  # the true positions (never observed)
    target_index: array(i8, "E", "K")  # each target's particle of its scene's cloud; -1: none
    found: array(b1, "E", "K")
    found_at_s: array(f8, "E", "K", fill=np.inf)  # the mission clock of each find
    key: array(u8, "E")  # per-episode key of the detection draws
    steps: array(i8, "E")  # decisions taken this episode
    done: array(b1, "E", fill=True)  # nothing to step before a reset
    scene: array(i8, "E")  # the episode's row of EnvParams
    particle_weights: array(f8, "E", "N")  # particle belief, unnormalised; (E, 1) for a grid
    mass: array(f8, "E", fill=1.0)  # the belief's total weight Z
    raster: array(f8, "E", "X", "Y")  # cell masses: a grid belief's weights themselves
    coarse: array(f8, "E", "C", "C")  # unnormalised mass of each coarse block
    raster_slice: array(i8, "E")  # moving targets: the slice the raster's cells are binned at
    obs: array(f4, "E", "A", "D")  # out
    reward: array(f8, "E")  # out: the team's
    reward_parts: array(f8, "E", RewardPart)  # out
    terminated: array(b1, "E")  # out: every target found
    truncated: array(b1, "E")  # out: out of time (life support, or every device spent)


class EnvParams(NamedTuple):
    """The S scenes of an engine, read-only to the step (one row each)."""

    grid: array(f8, "S", Grid)
    budget: array(f8, "S", Budget)
    agent: array(f8, "S", "A", Agent)
    points: array(f8, "S", "N", 2)  # particle positions, sorted by index cell; (S, 0, 2): grid
    index_start: array(i8, "S", "M")  # first particle of each index cell; (S, 1): grid
    prior_particles: array(f8, "S", "N")  # particle belief's prior weights; (S, 1): grid
    prior_cells: array(f8, "S", "X", "Y")  # each scene's prior cell masses
    prior_coarse: array(f8, "S", "C", "C")  # their coarse blocks
    block_x: array(i8, "C1")  # first fine row of each coarse block, then X
    block_y: array(i8, "C1")
    # moving targets (``search.moving``): each particle's path, in particle order, and each
    # slice's index of the cells the particles lie in; (S, 0, ...) for still targets
    path_xy: array(f4, "S", "T", "N", 2)
    path_order: array(i4, "S", "T", "N")
    path_start: array(i4, "S", "T", "G")
    path_shift_m: array(f8, "S", "T")
    path_cell_shift_m: array(f4, "S", "T", "G")  # the farthest a cell's particles then move
    path_mover_start: array(i4, "S", "T")  # the particles changing cells from slice k to k + 1
    path_movers: array(i4, "S", "V", 3)  # (particle, cell at k, cell at k + 1)


class KernelParams(NamedTuple):
    """The scalars of the step that every scene shares (scalars only: cheap to pass in)."""

    interval_s: float
    sub_steps: int
    cost_weight_per_kusd: float
    shaping_scale: float
    shaping_gamma: float
    coarse_cells: int
    window_cells: int
    subsamples: int
    particles: bool  # belief kind
    index_split: int  # particle belief: index cells per cell axis
    traits: bool  # the observation carries the device's traits (SubSearch-v1)
    teammate_slots: int  # 0: teammates (x, y) each; k: k slots of (x, y, present)
    moving: bool  # the targets drift on during the episode (``search.moving``)


def array_specs(table: type) -> dict[str, ArraySpec]:
    """The :class:`ArraySpec` of each field of ``table`` (EnvState or EnvParams), in order."""
    hints = typing.get_type_hints(table, include_extras=True)
    return {name: hints[name].__metadata__[0] for name in table._fields}


def allocate(table: type, sizes: dict[str, int], **given: np.ndarray) -> Any:
    """A ``table`` of fresh arrays at their declared fill, the ``given`` ones checked instead."""
    arrays = {}
    for name, spec in array_specs(table).items():
        if name in given:
            a = given[name]
            if a.dtype != spec.dtype or a.ndim != spec.ndim or not a.flags.c_contiguous:
                raise ValueError(f"{name}: must be a C-contiguous {spec.ndim}-d {spec.dtype}")
            arrays[name] = a
        else:
            arrays[name] = np.full(spec.resolve(sizes), spec.fill, dtype=spec.dtype)
    return table(**arrays)


# --- the observation -----------------------------------------------------------------------


class Own(IntEnum):
    """A device's own features, the observation's first columns."""

    X = 0  # north of the grid's centre, grid half-extents, clipped to +-POSITION_CLIP
    Y = 1  # east of the grid's centre, likewise
    SIN_HEADING = 2
    COS_HEADING = 3
    SPEED = 4  # fraction of cruise speed
    TIME_LEFT = 5  # fraction of the device's time left (endurance or life support)
    POS = 6  # the team's probability of success so far


class Trait(IntEnum):
    """A device's traits and the clock (SubSearch-v1): what sets one sea and device apart
    from another, in the units the maps are read in (the belief grid's cells)."""

    STEP_CELLS = 0  # cruise speed x decision interval: one decision's run, in cells
    SWATH_CELLS = 1  # the sensor's swath width, in cells
    TURN_CELLS = 2  # the tightest turning radius (cruise speed / turn rate), in cells
    DETECTION = 3  # the sensor's probability of detection within its reach
    CELL_SCALE = 4  # a cell's side in half-extents: the scale of the window against Own.X/Y
    HOURS_LEFT = 5  # the device's time left (endurance or life support), in units of 12 h
    CLOCK = 6  # the mission clock over its limit (life support after the loss)


class ObsLayout(NamedTuple):
    """Where each part of a device's observation lies: ``obs[..., layout.coarse]``."""

    own: slice  # (len(Own),) the device's own features, Own columns
    coarse: slice  # (C * C,) the coarse map of the whole belief, row-major, in [0, 1]
    window: slice  # (w * w,) the belief's fine cells around the device, row-major, in [0, 1]
    traits: slice  # (len(Trait),) or (0,): the device's traits, Trait columns (SubSearch-v1)
    # (2 (A - 1),) teammates' positions (x, y) in fleet order, as Own.X/Y; with k teammate
    # slots (3 k,): (x, y, 1) per teammate in fleet order, then (0, 0, 0) per empty slot
    teammates: slice
    coarse_cells: int  # C
    window_cells: int  # w
    size: int  # D
    slotted: bool = False  # the teammates in fixed slots of (x, y, present)

    @classmethod
    def of(
        cls, coarse_cells: int, window_cells: int, n_agents: int = 1, traits: bool = False,
        teammate_slots: int = 0,
    ) -> ObsLayout:  # fmt: skip
        if teammate_slots and n_agents - 1 > teammate_slots:
            raise ConfigError(
                f"observation.teammate_slots = {teammate_slots}: a fleet of {n_agents} devices "
                f"needs at least {n_agents - 1}"
            )
        own = len(Own)
        window = own + coarse_cells * coarse_cells
        trait_start = window + window_cells * window_cells
        teammates = trait_start + (len(Trait) if traits else 0)
        size = teammates + (3 * teammate_slots if teammate_slots else 2 * (n_agents - 1))
        return cls(
            slice(0, own), slice(own, window), slice(window, trait_start),
            slice(trait_start, teammates), slice(teammates, size), coarse_cells, window_cells,
            size, teammate_slots > 0,
        )  # fmt: skip

    @property
    def has_traits(self) -> bool:
        return self.traits.stop > self.traits.start

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) float32 of every entry: maps in [0, 1], positions clipped."""
        low = np.zeros(self.size, dtype=np.float32)
        high = np.ones(self.size, dtype=np.float32)
        for position in (Own.X, Own.Y):
            low[position], high[position] = -POSITION_CLIP, POSITION_CLIP
        low[Own.SIN_HEADING], low[Own.COS_HEADING] = -1.0, -1.0
        low[self.teammates], high[self.teammates] = -POSITION_CLIP, POSITION_CLIP
        high[self.traits] = TRAIT_CLIP
        if self.slotted:  # (x, y, present) per slot: the flag in [0, 1]
            low[self.teammates][2::3], high[self.teammates][2::3] = 0.0, 1.0
        return low, high
