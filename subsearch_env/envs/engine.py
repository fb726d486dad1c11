"""The batch engine: E episodes' state and the calls into the compiled core.

:class:`SearchEngine` owns the state of E episodes, each with A devices and K lost submersibles
(devices, clock, shared belief, targets), and exposes ``reset(mask, rngs)`` and
``step(actions)``. SubSearch-v0 is an engine with E = 1, A = 1; its vector env and SB3 adapter
wrap one engine of E episodes; the PettingZoo env one of A devices. None computes physics.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numba
import numpy as np
from gymnasium import spaces

from ..config import ConfigError
from ..ocean import build_ocean, load_scenario
from ..scenario import Scenario
from ..search.belief import GridBelief, belief_prior, histogram, rasterise, resolve_kind
from ..search.devices import DeviceSpec, get_device
from ..search.sensors import DEFINITE_RANGE, INVERSE_CUBE
from .core import (
    AGENT_COLUMNS,
    N_FEATURES,
    POSITION_CLIP,
    buffer_table,
    discrete_actions,
    fill_coarse,
    reset_rows,
    run_batch,
    run_one,
)
from .generator import scenario_bank, scenario_variants
from .types import EnvConfig, EnvState, KernelParams

__all__ = ["SearchEngine"]


class SearchEngine:
    """E search episodes on one scenario, each with the same fleet of A devices and K targets."""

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
        if joint_targets is None:
            self.joint = None
            self.clouds = scenario_bank(self.scenario, config.cloud_particles, config.cloud_seed)
        else:
            self.joint = tuple(joint_targets(v) for v in scenario_variants(self.scenario))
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
        if self.belief_config.kind == "particles" and len(self.clouds) > 1:
            raise ConfigError(
                "belief.kind = 'particles': needs a fixed scenario (its particles are the "
                "cloud); use kind 'grid' or 'auto' with scenario randomisation"
            )
        self.belief = belief_prior(self.cloud_xy, self.belief_config, n_episodes)
        self.grid = self.belief.grid
        self.particles = not isinstance(self.belief, GridBelief)
        # Each variant's prior on the common grid (the episode's searcher knows its variant).
        self.priors = np.stack([histogram(cloud, self.grid) for cloud in self.clouds])
        ship_depth_m = float(build_ocean(self.scenario).depth_at(0.0, 0.0))
        self.deployment_s = np.array([d.deployment_time_s(ship_depth_m) for d in self.device_specs])
        life_left_s = 3600.0 * config.life_support_h - self.scenario.loss.time_since_contact_s
        if life_left_s <= self.deployment_s.min():
            raise ConfigError(
                f"life_support_h = {config.life_support_h}: no time left to search after the "
                f"loss ({self.scenario.loss.time_since_contact_s:.0f} s) and deployment "
                f"({self.deployment_s.min():.0f} s)"
            )
        self.agent = np.zeros((self.n_agents, len(AGENT_COLUMNS)))
        for a, spec in enumerate(self.device_specs):
            sensor = spec.sensor
            self.agent[a] = (
                spec.cruise_speed_mps,
                math.radians(spec.turn_rate_max_dps),
                sensor.swath_width_m,
                spec.hourly_cost_usd,
                self.deployment_s[a],
                self.deployment_s[a] + spec.endurance_s,
                DEFINITE_RANGE if sensor.model == "definite_range" else INVERSE_CUBE,
                sensor.reach_m,
                sensor.detection_probability,
                sensor.hazard_m2,
            )
        self.start_s = float(self.deployment_s.min())  # the clock starts when one is on station
        obs_cfg = config.observation
        n_c = obs_cfg.coarse_cells
        self.params = KernelParams(
            interval_s=config.decision_interval_s,
            sub_steps=config.sub_steps,
            horizon_s=life_left_s,
            initial_cost_usd=float(self.agent[:, 3].sum()) * self.start_s / 3600.0,
            cost_weight_per_kusd=config.reward.cost_weight_per_kusd,
            shaping_scale=config.reward.shaping_scale,
            shaping_gamma=config.reward.shaping_gamma,
            grid_x0_m=self.grid.origin_x_m,
            grid_y0_m=self.grid.origin_y_m,
            cell_m=self.grid.cell_m,
            half_extent_m=0.5 * self.grid.cell_m * max(self.grid.n_x, self.grid.n_y),
            coarse_cells=n_c,
            window_cells=obs_cfg.window_cells,
            subsamples=config.belief.subsamples,
            particles=self.particles,
            index_split=config.belief.index_split,
        )
        self.block_x = np.ceil(np.arange(n_c + 1) * self.grid.n_x / n_c).astype(np.int64)
        self.block_y = np.ceil(np.arange(n_c + 1) * self.grid.n_y / n_c).astype(np.int64)
        # The kernel takes both belief forms, typed alike; the unused one is a dummy.
        e = n_episodes
        self.grid_weights = np.zeros((e, 1, 1)) if self.particles else self.belief.weights
        self.particle_weights = self.belief.weights if self.particles else np.zeros((e, 1))
        self.points = self.belief.points_xy if self.particles else np.zeros((0, 2))
        self.index_start = self.belief.index_start if self.particles else np.zeros(1, np.int64)
        # (V, n_x, n_y): each variant's cell masses at the start (one for a particle belief)
        self.prior_cells = (
            rasterise(belief_prior(self.cloud_xy, self.belief_config, 1))
            if self.particles
            else self.priors
        )
        self.raster = (
            np.repeat(self.prior_cells, e, axis=0) if self.particles else self.belief.weights
        )
        self.prior_coarse = np.zeros((len(self.prior_cells), n_c, n_c))
        for v in range(len(self.prior_cells)):
            fill_coarse(self.prior_cells, self.block_x, self.block_y, v, 0, self.grid.n_x - 1,
                        0, self.grid.n_y - 1, self.prior_coarse)  # fmt: skip
        self.prior_particles = self.belief.prior if self.particles else np.zeros(1)
        self.coarse = np.repeat(self.prior_coarse[:1], e, axis=0)
        self.variant = np.zeros(e, dtype=np.int64)
        self.state = EnvState.empty(e, self.n_agents, n_targets)
        self.discrete_table = discrete_actions()

        n_obs = N_FEATURES + n_c * n_c + obs_cfg.window_cells**2 + 2 * (self.n_agents - 1)
        low = np.zeros(n_obs, dtype=np.float32)
        high = np.ones(n_obs, dtype=np.float32)
        low[:2], high[:2] = -POSITION_CLIP, POSITION_CLIP
        low[2:4] = -1.0
        low[n_obs - 2 * (self.n_agents - 1) :] = -POSITION_CLIP
        high[n_obs - 2 * (self.n_agents - 1) :] = POSITION_CLIP
        self.single_observation_space = spaces.Box(low, high, dtype=np.float32)
        if config.action_type == "discrete":
            self.single_action_space: spaces.Space = spaces.Discrete(9)
        else:
            self.single_action_space = spaces.Box(-1.0, 1.0, (2,), dtype=np.float32)
        # The step's outputs, rewritten in place by each step and reset: the adapters read them
        # and copy what they hand on, once.
        self.obs = np.zeros((e, self.n_agents, n_obs), dtype=np.float32)
        self.reward = np.zeros(e)
        self.reward_parts = np.zeros((e, 3))
        self.terminated = np.zeros(e, dtype=np.bool_)
        self.truncated = np.zeros(e, dtype=np.bool_)
        self._commands = np.zeros((e, self.n_agents, 2))
        # One episode runs serially: a parallel region would leave a worker spinning on the
        # other core for milliseconds after each call, and numba's OpenMP layer kills a forked
        # worker process (an AsyncVectorEnv's) that runs one after its parent has.
        self._kernel = run_one if e == 1 else run_batch
        st = self.state
        # Every buffer the step edits lives as long as the engine, edited in place: the step
        # reaches them through a table of their addresses, which this tuple keeps valid.
        self._buffers = (
            self._commands, st.device, st.on_station, st.clock, st.targets, st.found,
            st.found_at_s, st.key, st.steps, st.done, self.grid_weights, self.particle_weights,
            self.belief.mass, self.points, self.index_start, self.raster, self.coarse,
            self.block_x, self.block_y, self.agent, self.obs, self.reward, self.reward_parts,
            self.terminated, self.truncated,
        )  # fmt: skip
        self._table = buffer_table(self._buffers)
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
        self._table = buffer_table(self._buffers)
        self._step = self._dispatch_once

    def reset(
        self, mask: np.ndarray, rngs: np.random.Generator | Sequence[np.random.Generator]
    ) -> np.ndarray:
        """Start new episodes where ``mask`` (E,) is true; returns the obs (E, A, D) of all.

        ``rngs``: one generator for all, or one per episode (episode i draws from ``rngs[i]``
        only, so a vector env and single envs seeded alike draw the same episodes).
        """
        rows = np.flatnonzero(mask)
        s = self.state
        for i in rows:
            rng = rngs if isinstance(rngs, np.random.Generator) else rngs[i]
            v = int(rng.integers(len(self.clouds))) if len(self.clouds) > 1 else 0
            cloud = self.clouds[v]
            self.variant[i] = v
            if self.joint is not None:
                s.targets[i] = self.joint[v][rng.integers(self.joint[v].shape[0])]
            elif self.n_targets == 1:
                s.targets[i, 0] = cloud[rng.integers(cloud.shape[0])]
            else:
                s.targets[i] = cloud[rng.choice(cloud.shape[0], self.n_targets, replace=False)]
            s.key[i] = np.uint64(rng.integers(0, 2**63))
        reset_rows(self._table, self.params, rows, self.start_s, self.prior_particles,
                   self.prior_cells, self.prior_coarse, self.variant)  # fmt: skip
        return self.obs.copy()

    def commands(self, actions: np.ndarray) -> np.ndarray:
        """Actions, (E, A, 2) or (E, A) discrete, as velocity commands (E, A, 2) of float64, in
        :attr:`command_buffer`.

        Shapes and discrete values are checked here; finiteness and clipping of continuous
        actions happen in the kernel, which refuses the step if any value is not finite.
        """
        shape = (self.n_episodes, self.n_agents)
        actions = np.asarray(actions)
        if self.config.action_type == "discrete":
            if actions.shape != shape or actions.dtype.kind not in "iu":
                raise ValueError(f"action: must be integers in [0, 8] of shape {shape}")
            if actions.min() < 0 or actions.max() > 8:
                raise ValueError(
                    f"action: must be in [0, 8] (8 headings, then hold), got {actions}"
                )
            return np.take(self.discrete_table, actions, axis=0, out=self._commands)
        if actions.shape != (*shape, 2):
            raise ValueError(f"action: must have shape {(*shape, 2)}, got {actions.shape}")
        self._commands[...] = actions
        return self._commands

    def advance(self, actions: np.ndarray) -> None:
        """Step every episode in place; results stay in the engine's buffers."""
        self.run(self.commands(actions))

    def run(self, commands: np.ndarray) -> None:
        """Step every episode on velocity commands (E, A, 2), as :meth:`commands` gives them
        (their shape is not checked again); writing them into :attr:`command_buffer` first
        spares a copy."""
        if commands is not self._commands:
            self._commands[...] = commands
        if not self._step(self._table, self.params):
            raise ValueError(f"action: must be finite, got {self._commands.tolist()}")

    @property
    def command_buffer(self) -> np.ndarray:
        """The (E, A, 2) float64 array the step reads its velocity commands from."""
        return self._commands

    def info(self, rows: np.ndarray | slice = slice(None)) -> dict[str, np.ndarray]:
        """Per-episode figures, arrays over ``rows``."""
        s = self.state
        return {
            "elapsed_s": s.clock[rows, 0].copy(),
            "found": s.found[rows].all(axis=1),
            "targets_found": s.found[rows].sum(axis=1),
            "probability_of_success": s.clock[rows, 1].copy(),
            "cost_usd": s.clock[rows, 2].copy(),
            "area_swept_m2": s.clock[rows, 3].copy(),
            "reward_time": self.reward_parts[rows, 0].copy(),
            "reward_cost": self.reward_parts[rows, 1].copy(),
            "reward_shaping": self.reward_parts[rows, 2].copy(),
        }

    def info_rows(self) -> list[dict[str, Any]]:
        """:meth:`info` of every episode as a dict of Python scalars, one per episode (what an
        SB3 ``VecEnv`` hands on); written out key by key, a dict display being twice as fast
        as ``dict(zip(...))`` at 64 episodes a step."""
        s = self.state
        targets_found = s.found.sum(axis=1)
        return [
            {
                "elapsed_s": elapsed,
                "found": found,
                "targets_found": targets_found,
                "probability_of_success": pos,
                "cost_usd": cost,
                "area_swept_m2": swept,
                "reward_time": time_part,
                "reward_cost": cost_part,
                "reward_shaping": shaping_part,
            }
            for elapsed, found, targets_found, pos, cost, swept, time_part, cost_part,
            shaping_part in zip(
                s.clock[:, 0].tolist(), (targets_found == self.n_targets).tolist(),
                targets_found.tolist(), s.clock[:, 1].tolist(), s.clock[:, 2].tolist(),
                s.clock[:, 3].tolist(), self.reward_parts[:, 0].tolist(),
                self.reward_parts[:, 1].tolist(), self.reward_parts[:, 2].tolist(),
            )
        ]  # fmt: skip

    def frame(self, e: int, tracks_m: Sequence[np.ndarray], show_targets: bool):  # noqa: ANN201
        """The viewer's picture of episode ``e`` (see :mod:`.viewer`); imported lazily."""
        from .viewer import Frame

        ocean = build_ocean(self.scenario)
        g = self.grid
        s = self.state
        hours = s.clock[e, 0] / 3600.0
        return Frame(
            bathymetry_depth_m=ocean.depth_m,
            bathymetry_extent_m=ocean.extent_m,
            belief=self.raster[e] / max(self.raster[e].sum(), 1e-300),
            belief_extent_m=(
                g.origin_x_m,
                g.origin_x_m + g.n_x * g.cell_m,
                g.origin_y_m,
                g.origin_y_m + g.n_y * g.cell_m,
            ),  # fmt: skip
            tracks_m=tuple(np.asarray(t).reshape(-1, 2) for t in tracks_m),
            headings_rad=tuple(float(h) for h in s.device[e, :, 2]),
            swath_widths_m=tuple(d.sensor.swath_width_m for d in self.device_specs),
            device_names=tuple(d.name for d in self.device_specs),
            targets_m=s.targets[e].copy() if show_targets else None,
            found=tuple(bool(f) for f in s.found[e]) if show_targets else (),
            title=(f"t = {hours:.1f} h   POS = {s.clock[e, 1]:.2f}   cost = ${s.clock[e, 2]:,.0f}"),
        )
