"""The batch engine: E episodes' state and the calls into the compiled core.

:class:`SearchEngine` owns the :class:`~.types.EnvState` of E episodes, each with A devices and
K lost submersibles, and the :class:`~.types.EnvParams` of the scenes they search, and exposes
``reset(mask, rngs)``, ``advance(actions)`` and the episodes' ``info``. SubSearch-v0 is an
engine with E = 1, A = 1; its vector env and SB3 adapter wrap one engine of E episodes; the
PettingZoo env one of A devices. None computes physics.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numba
import numpy as np
from gymnasium import spaces

from ..config import ConfigError
from ..drift.cache import cached_paths
from ..drift.paths import TargetPaths, slice_plan
from ..ocean import build_ocean, load_scenario
from ..resources import check_bytes
from ..scenario import Scenario
from ..search.belief import grid_covering, histogram, resolve_kind
from ..search.devices import DeviceSpec, get_device
from .core import buffer_table, discrete_actions, reset_rows, run_batch, run_one
from .generator import scenario_bank, scenario_variants
from .inputs import check_actions
from .scenes import Scene, build_params
from .types import (
    Budget,
    Clock,
    Device,
    EnvConfig,
    EnvState,
    Grid,
    KernelParams,
    ObsLayout,
    RewardPart,
    allocate,
    array_specs,
)

__all__ = ["INFO_KEYS", "SearchEngine", "target_paths"]

# Every env's ``info``, per episode (the fleet env adds the agent's ``device``).
INFO_KEYS = (
    "elapsed_s", "found", "targets_found", "probability_of_success", "cost_usd",
    "area_swept_m2", "reward_time", "reward_cost", "reward_shaping", "found_at_s",
)  # fmt: skip


def target_paths(
    scenario: Scenario, config: EnvConfig, n_particles: int, fleet: Sequence[DeviceSpec]
) -> TargetPaths | None:
    """The paths of a moving target's cloud (``search.target_motion: drift``) over the search's
    horizon; None where the target is still (frozen, or every particle at rest for good by the
    time the fleet's first device is on station)."""
    if scenario.search.target_motion != "drift":
        return None
    ship_depth_m = float(build_ocean(scenario).depth_at(0.0, 0.0))
    deployed_s = [d.deployment_time_s(ship_depth_m) for d in fleet]
    start_s = min(deployed_s)
    # the clock ends at life support's end or when every device is spent
    horizon_s = min(
        3600.0 * config.life_support_h - scenario.loss.time_since_contact_s,
        max(t + d.endurance_s for t, d in zip(deployed_s, fleet)),
    )
    slice_s, n_slices = slice_plan(max(horizon_s, 1.0), config.decision_interval_s)
    paths = cached_paths(scenario, n_particles, config.cloud_seed, slice_s, n_slices)
    return None if paths.static_from(start_s) else paths


class SearchEngine:
    """E search episodes, each of one scene: a variant of one scenario searched by one fleet of
    A devices for K targets, or (:meth:`from_scenes`) any seas and fleets."""

    def __init__(
        self,
        scenario: Scenario | str | Path,
        config: EnvConfig,
        n_episodes: int,
        devices: Sequence[str] | None = None,
        n_targets: int = 1,
        joint_targets: Callable[[Scenario], np.ndarray] | None = None,
    ) -> None:
        """``joint_targets``: None draws the K targets independently from the scenario's cloud;
        else a function of a scenario (each variant of a randomised one) giving S joint samples
        (S, K, 2), one drawn whole per episode; the pooled S K points are the prior."""
        if isinstance(n_episodes, bool) or not isinstance(n_episodes, int) or n_episodes < 1:
            raise ConfigError(f"num_envs = {n_episodes!r}: must be an integer >= 1")
        devices = (config.device,) if devices is None else tuple(devices)
        if not devices:
            raise ConfigError("devices: must name at least one device")
        if (
            isinstance(n_targets, bool)
            or not isinstance(n_targets, int)
            or not 1 <= n_targets <= 64
        ):
            raise ConfigError(f"n_targets = {n_targets!r}: must be an integer in [1, 64]")
        self.scenario = scenario if isinstance(scenario, Scenario) else load_scenario(scenario)
        self.config = config
        self.n_episodes, self.n_agents, self.n_targets = n_episodes, len(devices), n_targets
        self.device_specs: tuple[DeviceSpec, ...] = tuple(get_device(d) for d in devices)
        for name, spec in zip(devices, self.device_specs):
            if not spec.seafloor_capable:
                raise ConfigError(
                    f"device = {name!r}: sees only surfaced targets; the lost submersible "
                    "rests underwater (choose a seafloor device, e.g. rov, auv, sonar)"
                )
        variants = scenario_variants(self.scenario)
        if joint_targets is None:
            self.joint = None
            self.clouds = scenario_bank(self.scenario, config.cloud_particles, config.cloud_seed)
        else:
            self.joint = tuple(joint_targets(v) for v in variants)
            for joint in self.joint:
                if joint.ndim != 3 or joint.shape[1:] != (n_targets, 2):
                    raise ConfigError(
                        f"joint_targets: must give (S, {n_targets}, 2) samples, got {joint.shape}"
                    )
            self.clouds = tuple(joint.reshape(-1, 2) for joint in self.joint)
        # The mixture over variants: what a searcher knows before the episode's variant.
        self.cloud_xy = np.concatenate(self.clouds) if len(self.clouds) > 1 else self.clouds[0]
        if n_targets > self.clouds[0].shape[0]:
            raise ConfigError(
                f"n_targets = {n_targets}: more than the {self.cloud_xy.shape[0]} particles "
                "of the cloud"
            )
        self.belief_config = resolve_kind(config.belief, randomised=len(self.clouds) > 1)
        self.particles = self.belief_config.kind == "particles"
        paths = None
        if self.scenario.search.target_motion == "drift":
            if len(self.clouds) > 1 or self.joint is not None:
                raise ConfigError(
                    "search.target_motion = 'drift': needs a fixed scenario (no randomisation) "
                    "and independent targets"
                )
            paths = [
                target_paths(
                    self.scenario, config, self.clouds[0].shape[0], self.device_specs
                )
            ]
        covered = self.cloud_xy
        if paths and paths[0] is not None:  # the grid holds the paths too
            covered = np.concatenate([covered, paths[0].positions_m.reshape(-1, 2)])
        # One grid over the mixture for every variant: the scenes differ in their priors only.
        self.grid = grid_covering(
            covered, self.belief_config.cell_m, self.belief_config.margin_m
        )
        self.priors = np.stack([histogram(cloud, self.grid) for cloud in self.clouds])
        self._lay_out(
            [
                Scene(variant, cloud, self.grid, self.device_specs)
                for variant, cloud in zip(variants, self.clouds, strict=True)
            ],
            paths,
        )

    @classmethod
    def from_scenes(
        cls, scenes: Sequence[Scene], config: EnvConfig, n_episodes: int
    ) -> SearchEngine:
        """E episodes of one target each, every episode searching one of ``scenes`` (drawn at
        reset, or named: :meth:`reset`'s ``scenes``), each scene with its own sea, cloud, grid
        and fleet; they share the grid's shape, the cloud's size and the fleet's size.

        ``belief.kind: auto`` is the particle belief here: each scene's prior is its own cloud.
        """
        if isinstance(n_episodes, bool) or not isinstance(n_episodes, int) or n_episodes < 1:
            raise ConfigError(f"num_envs = {n_episodes!r}: must be an integer >= 1")
        if not scenes:
            raise ConfigError("scenes: must hold at least one scene")
        engine = cls.__new__(cls)
        first = scenes[0]
        engine.scenario, engine.config = first.scenario, config
        engine.n_episodes, engine.n_agents, engine.n_targets = n_episodes, len(first.fleet), 1
        engine.device_specs = tuple(first.fleet)
        engine.joint = None
        engine.clouds = tuple(scene.cloud_xy for scene in scenes)
        engine.cloud_xy = np.concatenate(engine.clouds)
        engine.belief_config = resolve_kind(config.belief, randomised=False)
        engine.particles = engine.belief_config.kind == "particles"
        engine.grid = first.grid
        paths = [
            target_paths(sc.scenario, config, sc.cloud_xy.shape[0], sc.fleet) for sc in scenes
        ]
        engine._lay_out(scenes, paths)  # checks that the scenes share the arrays' shapes
        engine.priors = np.stack([histogram(scene.cloud_xy, scene.grid) for scene in scenes])
        return engine

    def _lay_out(
        self, scenes: Sequence[Scene], paths: Sequence[TargetPaths | None] | None = None
    ) -> None:
        """The scene table, the episodes' state, the spaces and the step's table."""
        config, obs_cfg = self.config, self.config.observation
        self.scene_scenarios = tuple(scene.scenario for scene in scenes)  # EnvParams' rows
        self.params, self.scene_deployment_s = build_params(
            scenes, self.belief_config, obs_cfg.coarse_cells, config.life_support_h, paths
        )
        self.moving = self.params.path_xy.shape[1] > 0
        self.scene_paths = tuple(paths) if paths is not None else (None,) * len(scenes)
        self.deployment_s = self.scene_deployment_s[0]
        self.start_s = float(self.params.budget[0, Budget.START_S])
        self.half_extent_m = float(self.params.grid[0, Grid.HALF_EXTENT_M])
        # each field of its declared type: an int where a float belongs (``600`` in a YAML)
        # would compile the whole step again for its own signature
        self.kernel_params = KernelParams(
            interval_s=float(config.decision_interval_s),
            sub_steps=int(config.sub_steps),
            cost_weight_per_kusd=float(config.reward.cost_weight_per_kusd),
            shaping_scale=float(config.reward.shaping_scale),
            shaping_gamma=float(config.reward.shaping_gamma),
            coarse_cells=int(obs_cfg.coarse_cells),
            window_cells=int(obs_cfg.window_cells),
            subsamples=int(self.belief_config.subsamples),
            particles=bool(self.particles),
            index_split=int(self.belief_config.index_split),
            traits=bool(obs_cfg.device_traits),
            teammate_slots=int(obs_cfg.teammate_slots),
            moving=bool(self.moving),
        )
        self.layout = ObsLayout.of(
            obs_cfg.coarse_cells, obs_cfg.window_cells, self.n_agents, obs_cfg.device_traits,
            obs_cfg.teammate_slots,
        )  # fmt: skip
        p = self.params
        sizes = {
            "E": self.n_episodes, "A": self.n_agents, "K": self.n_targets,
            "N": p.prior_particles.shape[1], "X": p.prior_cells.shape[1],
            "Y": p.prior_cells.shape[2], "C": obs_cfg.coarse_cells, "D": self.layout.size,
        }  # fmt: skip
        # each episode holds its own belief (cells and particle weights): E of them can ask
        # for more memory than the machine has
        check_bytes(
            "num_envs", self.n_episodes,
            f"episodes of a {sizes['X']} x {sizes['Y']}-cell belief (belief.cell_m = "
            f"{self.belief_config.cell_m:g}) and {sizes['N']} particle weights each",
            sum(
                np.prod(spec.resolve(sizes), dtype=np.float64) * np.dtype(spec.dtype).itemsize
                for spec in array_specs(EnvState).values()
            ),
            "lower num_envs, raise belief.cell_m or lower cloud_particles",
        )  # fmt: skip
        self.state: EnvState = allocate(EnvState, sizes)
        self.discrete_table = discrete_actions()
        low, high = self.layout.bounds()
        self.single_observation_space = spaces.Box(low, high, dtype=np.float32)
        if config.action_type == "discrete":
            self.single_action_space: spaces.Space = spaces.Discrete(9)
        else:
            self.single_action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        # One episode runs serially: a parallel region would leave a worker spinning on the
        # other core for milliseconds after each call, and numba's OpenMP layer kills a forked
        # worker process (an AsyncVectorEnv's) that runs one after its parent has.
        self._kernel = run_one if self.n_episodes == 1 else run_batch
        # The step reaches state and params through a table of their addresses; the engine
        # holds the arrays as long as it lives and edits them only in place.
        self._table = buffer_table(self.state, self.params)
        self._step = self._dispatch_once

    def _dispatch_once(self, *args: Any) -> bool:
        """The first step, through numba's dispatcher; then its compiled code directly.

        The step's argument types never change (the table and the params), so the
        dispatcher's type resolution need only happen once.
        """
        ok = self._kernel(*args)
        key = tuple(numba.typeof(a) for a in args)
        self._step = self._kernel.overloads[key].entry_point
        return ok

    def __getstate__(self) -> dict[str, Any]:
        # compiled code does not pickle, nor do addresses: both are made again on restore
        return {**self.__dict__, "_step": None, "_table": None}

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update(state)
        self._table = buffer_table(self.state, self.params)
        self._step = self._dispatch_once

    @property
    def n_scenes(self) -> int:
        return int(self.params.grid.shape[0])

    def reset(
        self,
        mask: np.ndarray,
        rngs: np.random.Generator | Sequence[np.random.Generator],
        scenes: np.ndarray | None = None,
    ) -> np.ndarray:
        """Start new episodes where ``mask`` (E,) is true; returns the obs (E, A, D) of all.

        ``rngs``: one generator for all, or one per episode (episode i draws from ``rngs[i]``
        only, so a vector env and single envs seeded alike draw the same episodes). ``scenes``
        (E,): each episode's scene, instead of a uniform draw among them (where there are
        several).
        """
        rows = np.flatnonzero(mask)
        s = self.state
        n_scenes = len(self.clouds)
        for i in rows:
            rng = rngs if isinstance(rngs, np.random.Generator) else rngs[i]
            if scenes is not None:
                v = int(scenes[i])
                if not 0 <= v < n_scenes:
                    raise ValueError(f"scenes[{i}] = {v}: must be in [0, {n_scenes - 1}]")
            else:
                v = int(rng.integers(n_scenes)) if n_scenes > 1 else 0
            cloud = self.clouds[v]
            s.scene[i] = v
            if self.joint is not None:
                s.targets[i] = self.joint[v][rng.integers(self.joint[v].shape[0])]
                s.target_index[i] = -1
            else:
                if self.n_targets == 1:
                    picks = rng.integers(cloud.shape[0], size=1)
                else:
                    picks = rng.choice(cloud.shape[0], self.n_targets, replace=False)
                s.targets[i] = cloud[picks]
                s.target_index[i] = picks
            s.key[i] = np.uint64(rng.integers(0, 2**63))
        reset_rows(self._table, self.kernel_params, rows)
        return s.obs.copy()

    def commands(self, actions: np.ndarray) -> np.ndarray:
        """Actions, (E, A, 2) or (E, A) discrete, as velocity commands (E, A, 2) of float64, in
        :attr:`command_buffer`.

        Shapes and discrete values are checked here; finiteness and clipping of continuous
        actions happen in the kernel, which refuses the step if any value is not finite.
        """
        shape = (self.n_episodes, self.n_agents)
        if self.config.action_type == "discrete":
            actions = check_actions(actions, shape, discrete=True)
            if actions.min() < 0 or actions.max() > 8:
                raise ValueError(
                    f"action: must be in [0, 8] (8 headings, then hold), got {actions}"
                )
            return np.take(self.discrete_table, actions, axis=0, out=self.state.commands)
        self.state.commands[...] = check_actions(actions, (*shape, 2), discrete=False)
        return self.state.commands

    def advance(self, actions: np.ndarray) -> None:
        """Step every episode in place; results stay in the state's output fields."""
        self.run(self.commands(actions))

    def run(self, commands: np.ndarray) -> None:
        """Step every episode on velocity commands (E, A, 2), as :meth:`commands` gives them
        (their shape is not checked again); writing them into :attr:`command_buffer` first
        spares a copy."""
        if commands is not self.state.commands:
            self.state.commands[...] = commands
        if not self._step(self._table, self.kernel_params):
            raise ValueError(f"action: must be finite, got {self.state.commands.tolist()}")

    @property
    def command_buffer(self) -> np.ndarray:
        """The (E, A, 2) float64 array the step reads its velocity commands from."""
        return self.state.commands

    def info(self, rows: np.ndarray | slice = slice(None)) -> dict[str, np.ndarray]:
        """Every env's ``info`` (:data:`INFO_KEYS`), as arrays over the episodes ``rows``."""
        s = self.state
        # copies: the buffers are rewritten in place by the next step
        found = s.found[rows]
        clock, parts = np.array(s.clock[rows]), np.array(s.reward_parts[rows])
        return dict(zip(INFO_KEYS, (
            clock[:, Clock.ELAPSED_S], found.all(axis=1), found.sum(axis=1),
            clock[:, Clock.POS], clock[:, Clock.COST_USD], clock[:, Clock.SWEPT_M2],
            parts[:, RewardPart.TIME], parts[:, RewardPart.COST], parts[:, RewardPart.SHAPING],
            np.array(s.found_at_s[rows]),  # inf until found
        ), strict=True))  # fmt: skip

    def info_rows(self) -> list[dict[str, Any]]:
        """:meth:`info` of every episode as a dict of Python scalars, one per episode (what an
        SB3 ``VecEnv`` or a single env hands on; ``found_at_s`` a tuple over the targets)."""
        columns = [column.tolist() for column in self.info().values()]
        columns[-1] = [tuple(row) for row in columns[-1]]
        return [dict(zip(INFO_KEYS, row)) for row in zip(*columns)]

    def frame(self, e: int, tracks_m: Sequence[np.ndarray], show_targets: bool):  # noqa: ANN201
        """The viewer's picture of episode ``e`` (see :mod:`.viewer`); imported lazily."""
        from .viewer import Frame

        s = self.state
        scene = int(s.scene[e])
        ocean = build_ocean(self.scene_scenarios[scene])
        raster = s.raster[e]
        grid = self.params.grid[scene]
        x0, y0, cell_m = grid[Grid.ORIGIN_X_M], grid[Grid.ORIGIN_Y_M], grid[Grid.CELL_M]
        hours = s.clock[e, Clock.ELAPSED_S] / 3600.0
        title = (
            f"t = {hours:.1f} h   POS = {s.clock[e, Clock.POS]:.2f}   "
            f"cost = ${s.clock[e, Clock.COST_USD]:,.0f}"
        )
        return Frame(
            bathymetry_depth_m=ocean.depth_m,
            bathymetry_extent_m=ocean.extent_m,
            belief=raster / max(raster.sum(), 1e-300),
            belief_extent_m=(
                x0, x0 + raster.shape[0] * cell_m, y0, y0 + raster.shape[1] * cell_m
            ),
            tracks_m=tuple(np.asarray(t).reshape(-1, 2) for t in tracks_m),
            headings_rad=tuple(float(h) for h in s.device[e, :, Device.HEADING_RAD]),
            swath_widths_m=tuple(d.sensor.swath_width_m for d in self.device_specs),
            device_names=tuple(d.name for d in self.device_specs),
            targets_m=s.targets[e].copy() if show_targets else None,
            found=tuple(bool(f) for f in s.found[e]) if show_targets else (),
            title=title,
        )
