"""multi_search_v0: a fleet of devices searching for one or several lost submersibles (PettingZoo).

The same :class:`~.engine.SearchEngine` as SubSearch-v0, with A devices (one agent each) and K
targets per episode: no dynamics, sensing or belief code here. With K > 1 the targets are one
joint sample of the convoy Monte Carlo (:mod:`..drift.interaction`, paper §6, eqs 19-23).
Besides the ParallelEnv, :class:`~.sb3.MultiSearchVecEnvSB3` runs E episodes x A agents as one
Stable-Baselines3 VecEnv, for a policy shared by every device.
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from pettingzoo import ParallelEnv

from ..config import ConfigError, from_mapping
from ..drift.interaction import ConvoyConfig, joint_resting_cloud
from ..scenario import Scenario
from .engine import SearchEngine
from .inputs import as_seed
from .render import Rendered
from .search_env import make_config
from .types import XY_M, Agent, Clock, EnvConfig

__all__ = ["DEFAULT_FLEET", "MultiSearchEnv", "env_config", "make_engine"]

DEFAULT_FLEET = ("rov", "auv", "sonar")  # the paper's three selected devices (§7.3, Table 2)


def make_engine(
    scenario: Scenario | str | Path,
    config: EnvConfig,
    n_episodes: int,
    devices: Sequence[str],
    n_targets: int,
    convoy: ConvoyConfig | Mapping[str, Any] | None = None,
) -> SearchEngine:
    """The engine of E episodes of a fleet (device names of the catalogue) and K targets.

    One target: drawn from the scenario's cloud, exactly as in SubSearch-v0. Several: released
    together as a convoy (``convoy``: a :class:`ConvoyConfig` or its fields as a mapping).
    """
    if isinstance(devices, str) or not isinstance(devices, Sequence):
        raise ConfigError(
            f"devices = {devices!r}: must be a list of device names, e.g. ['rov', 'auv']"
        )
    if not isinstance(convoy, ConvoyConfig):
        convoy = from_mapping(ConvoyConfig, dict(convoy or {}))
    joint_targets = None
    if isinstance(n_targets, int) and not isinstance(n_targets, bool) and n_targets > 1:
        # As many vehicles in all as the single-vehicle cloud has particles.
        n_samples = -(-config.cloud_particles // n_targets)

        def joint_targets(variant: Scenario) -> np.ndarray:
            return joint_resting_cloud(variant, n_samples, n_targets, config.cloud_seed, convoy)

    return SearchEngine(
        scenario, config, n_episodes, devices=devices, n_targets=n_targets,
        joint_targets=joint_targets,
    )  # fmt: skip


def env_config(config: dict[str, Any]) -> EnvConfig:
    """The EnvConfig of a multi-device env's keyword arguments (``devices``, not ``device``)."""
    if "device" in config:
        raise ConfigError(
            f"device = {config['device']!r}: the multi-device env takes devices=[...], a list"
        )
    return make_config(**config)


class MultiSearchEnv(Rendered, ParallelEnv):
    """Search for one or several submersibles lost in the sea with a fleet launched from the
    host ship: one agent per device (PettingZoo ``ParallelEnv``).

    ## Description
    SubSearch-v0's mission with a heterogeneous fleet, e.g. an ROV, an AUV and a towed sonar at
    once, each with its catalogue speed, turn rate, endurance, swath and hourly cost. The host
    ship fuses every device's looks into one shared belief: after each device's leg, Bayes'
    update for that leg's swath (looks are independent, so fusing them in turn is exact). With
    ``n_targets`` = K > 1 the submersibles were lost together: their resting places are one
    joint sample of the convoy Monte Carlo, whose drift includes the added-mass interaction of
    eqs 19-23 (:mod:`subsearch_env.drift.interaction`); the belief is then the pooled cloud of
    all K, i.e. the posterior of any one target not yet found.

    ## Agents
    ``possible_agents``: ``"<device>_<i>"`` in fleet order, e.g. ``["rov_0", "auv_1",
    "sonar_2"]``. An agent leaves ``agents`` (truncated) at the step its device is spent, its
    endurance over; every agent leaves when the episode ends.

    ## Action Space
    Per agent SubSearch-v0's: ``Box(-1, 1, (2,))``, the commanded velocity (north, east) in
    cruise speeds, or ``Discrete(9)`` (8 headings, then 8 = hold) with ``action_type=
    "discrete"``. ``step`` takes one action for every agent in ``agents`` and nothing else:
    a missing action, or one for an agent not alive, raises ``ValueError``.

    ## Observation Space
    Per agent ``Box`` of 7 + C^2 + w^2 + 2 (A - 1) float32: its own SubSearch-v0 observation
    (position, heading, speed, its time left, the team's probability of success; the coarse
    map of the shared belief and the window around itself), then its teammates' positions in
    fleet order (grid half-extents from the grid's centre, clipped to [-20, 20]). With
    ``observation.device_traits`` each agent also sees its own device's traits and the clock
    (SubSearch-v1's :class:`~subsearch_env.envs.types.Trait` columns, before the teammates);
    with ``observation.teammate_slots`` = k the teammates fill k slots of (x, y, 1) in fleet
    order, empty slots (0, 0, 0): 7 + C^2 + w^2 (+ 7) + 3 k values for every fleet of up to
    k + 1 devices, so that one policy can drive fleets of any size.

    ## Rewards
    The team's: each step costs its duration in hours plus ``cost_weight_per_kusd`` times the
    cost in k$ of every device still deployed (so the team's return is minus time-to-find-all
    minus weighted cost). Per-agent split: every agent alive at a step receives the whole team
    reward of that step (fully cooperative; the team's return is the sum over steps of that one
    reward, not the sum over agents).

    ## Starting State
    Every device at the host ship, each on station after its own deployment time; the belief
    the cloud's histogram; the targets drawn as above.

    ## Episode End
    ``terminated`` for every agent alive when the last target is detected. ``truncated`` for
    every agent alive when life support runs out (72 h from the loss, Table 1) or every device
    is spent, and for one agent when its own device is spent.

    ## Arguments
    ``subsearch_env.multi_search_v0.parallel_env(scenario="ionian", devices=("rov", "auv",
    "sonar"), n_targets=1, convoy=None, render_mode=None, render_target=False, **config)``;
    ``env(...)`` is the same as an AEC env. ``convoy``: :class:`ConvoyConfig` fields
    (``spacing_m``, ``interaction``); config: the fields of :class:`EnvConfig` except
    ``device``. ``render_mode``: ``rgb_array`` or ``human`` (all devices, tracks, swaths);
    ``render_target=True`` draws the true positions.

    ## Info
    Per agent, the team's figures as in SubSearch-v0 (``elapsed_s``, ``found`` = all found,
    ``targets_found``, ``probability_of_success``, ``cost_usd``, ``area_swept_m2``,
    ``reward_time``, ``reward_cost``, ``reward_shaping``), ``found_at_s`` (per target, the
    mission clock of its find, inf until then) and the agent's ``device``.

    ## Version History
    * v0: initial release.
    """

    metadata = {
        "name": "multi_search_v0",
        "render_modes": list(Rendered.RENDER_MODES),
        "render_fps": 10,
        "is_parallelizable": True,
    }

    def __init__(
        self,
        scenario: Scenario | str | Path = "ionian",
        devices: Sequence[str] = DEFAULT_FLEET,
        n_targets: int = 1,
        convoy: ConvoyConfig | Mapping[str, Any] | None = None,
        render_mode: str | None = None,
        render_target: bool = False,
        **config: Any,
    ) -> None:
        self._set_render_mode(render_mode, render_target)
        self.config = env_config(config)
        self.engine = make_engine(scenario, self.config, 1, devices, n_targets, convoy)
        engine = self.engine
        self.possible_agents = [f"{d.name}_{i}" for i, d in enumerate(engine.device_specs)]
        self.agents: list[str] = []
        self._index = {agent: i for i, agent in enumerate(self.possible_agents)}
        self._device_names = {a: d.name for a, d in zip(self.possible_agents, engine.device_specs)}
        # spent from then on (one scene: one fleet's constants)
        self._leaves_at_s = engine.params.agent[0, :, Agent.LEAVES_AT_S].tolist()
        # One space object per agent, so each can be seeded on its own.
        self.observation_spaces = {
            a: copy.deepcopy(engine.single_observation_space) for a in self.possible_agents
        }
        self.action_spaces = {
            a: copy.deepcopy(engine.single_action_space) for a in self.possible_agents
        }
        self._discrete = self.config.action_type == "discrete"
        # the engine's action layout, (1, A) or (1, A, 2), written whole by every step;
        # continuous actions go straight into the commands the step reads
        n = engine.n_agents
        self._actions = np.zeros((1, n), np.int64) if self._discrete else engine.command_buffer
        # A spent device's slot in the team's array, so that it fills the layout in one go:
        # bool, the type every other promotes over, so the array keeps the live actions' type
        # (a team of bool actions is refused). The kernel skips the slot.
        self._idle_action = np.False_ if self._discrete else np.zeros(2, dtype=bool)
        self._team_shape = self._actions.shape[1:]
        self._action_kinds = "iu" if self._discrete else "fiu"  # numpy dtype kinds accepted
        self._all = np.ones(1, dtype=bool)
        # episode 0's rows of the engine's buffers, which live as long as it: views made once
        st = engine.state
        self._obs_row, self._clock_row = st.obs[0], st.clock[0]
        self._np_random: np.random.Generator | None = None
        self._next_leave_s = 0.0
        self._tracks: list[np.ndarray] = []

    def observation_space(self, agent: str) -> gym.spaces.Box:
        return self.observation_spaces[agent]

    def action_space(self, agent: str) -> gym.spaces.Space:
        return self.action_spaces[agent]

    @property
    def np_random(self) -> np.random.Generator:
        """The episodes' generator: seeded by ``reset(seed=...)``, else from OS entropy."""
        if self._np_random is None:
            self._np_random, _ = seeding.np_random()
        return self._np_random

    def reset(
        self, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, dict[str, Any]]]:
        if seed is not None:
            self._np_random, _ = seeding.np_random(as_seed(seed))
        obs = self.engine.reset(self._all, self.np_random)[0]
        self.agents = self.possible_agents.copy()
        self._next_leave_s = min(self._leaves_at_s)  # the first device to be spent leaves then
        self._tracks = [self.engine.state.device[0, :, XY_M].copy()]
        infos = self._infos(self.agents)
        return {a: obs[i] for i, a in enumerate(self.agents)}, infos

    def step(
        self, actions: Mapping[str, Any]
    ) -> tuple[
        dict[str, np.ndarray],
        dict[str, float],
        dict[str, bool],
        dict[str, bool],
        dict[str, dict[str, Any]],
    ]:
        if not self.agents:
            raise RuntimeError(
                "step() called before reset() or after the episode ended: call reset() first"
            )
        acting = self.agents
        engine = self.engine
        engine.run(self._commands_of(actions, acting))
        if self.render_mode is not None:
            self._tracks.append(engine.state.device[0, :, XY_M].copy())
        rows = self._obs_row.copy()
        st = engine.state
        reward = st.reward.item(0)
        terminated = st.terminated.item(0)
        truncated = st.truncated.item(0)
        elapsed_s = self._clock_row.item(Clock.ELAPSED_S)
        index, leaves_at_s = self._index, self._leaves_at_s
        if len(acting) == len(rows):
            observations = dict(zip(acting, rows))
        else:
            observations = {a: rows[index[a]] for a in acting}
        rewards = dict.fromkeys(acting, reward)
        terminations = dict.fromkeys(acting, terminated)
        if terminated:
            truncations = dict.fromkeys(acting, False)
            self.agents = []
        elif truncated:
            truncations = dict.fromkeys(acting, True)
            self.agents = []
        elif elapsed_s < self._next_leave_s:
            truncations = terminations.copy()  # all False
        else:
            truncations = {a: elapsed_s >= leaves_at_s[index[a]] for a in acting}
            self.agents = [a for a in acting if not truncations[a]]
            self._next_leave_s = min((leaves_at_s[index[a]] for a in self.agents), default=0.0)
        return observations, rewards, terminations, truncations, self._infos(acting)

    def _commands_of(self, actions: Mapping[str, Any], acting: list[str]) -> np.ndarray:
        """The engine's velocity commands (1, A, 2) for ``actions``: one per live agent, nothing
        else. The kernel skips a spent device's entry."""
        try:
            if len(acting) == len(self.possible_agents):  # ``agents`` keeps the fleet's order
                values = [actions[a] for a in acting]
            else:  # the fleet's layout whole: one assignment, no scatter into it
                alive, idle = set(acting), self._idle_action
                values = [actions[a] if a in alive else idle for a in self.possible_agents]
        except (KeyError, TypeError):
            values = None
        if values is None or len(actions) != len(acting):
            self._refuse_agents(actions, acting)
        # One array conversion for the whole team, checked as a whole; the per-agent checks
        # run only to name the agent whose action is wrong.
        try:
            stacked = np.asarray(values)
        except ValueError:  # ragged: some action has the wrong shape
            stacked = None
        if (
            stacked is None
            or stacked.shape != self._team_shape
            or stacked.dtype.kind not in self._action_kinds
        ):
            self._refuse_actions([actions[a] for a in acting], acting)
        self._actions[...] = stacked
        # discrete: the engine checks the range and looks the headings up
        return self.engine.commands(self._actions) if self._discrete else self._actions

    def _refuse_agents(self, actions: Mapping[str, Any], acting: list[str]) -> None:
        """Raise the error that names what is wrong with the keys of ``actions``."""
        if not isinstance(actions, Mapping):
            raise ValueError(
                f"actions: must be a dict of agent name to action, got {type(actions).__name__}"
            )
        extra = sorted(set(actions) - set(acting))
        not_alive = [a for a in extra if a in self._index]
        if not_alive:
            raise ValueError(
                f"actions for agents that are not alive: {not_alive} (their devices are "
                f"spent or the episode ended); alive: {acting}"
            )
        if extra:
            raise ValueError(f"actions for unknown agents: {extra} (agents: {acting})")
        raise ValueError(
            f"no action for {sorted(set(acting) - set(actions))}: every live agent acts each step"
        )

    def _refuse_actions(self, values: list[Any], acting: list[str]) -> None:
        """Raise the error that names the first agent whose action is malformed."""
        for agent, action in zip(acting, values):
            a = np.asarray(action)
            if self._discrete:
                if a.shape != () or a.dtype.kind not in "iu":
                    raise ValueError(
                        f"action of {agent}: must be an integer in [0, 8], got {action!r}"
                    )
            elif a.shape != (2,):
                raise ValueError(f"action of {agent}: must have shape (2,), got {a.shape}")
            elif a.dtype.kind not in "fiu":
                raise ValueError(
                    f"action of {agent}: must be two numbers (north, east velocity in cruise "
                    f"speeds), got {action!r}"
                )
        kinds = sorted({np.asarray(action).dtype.name for action in values})
        raise ValueError(
            f"actions: of types {kinds}, which make no {'integer' if self._discrete else 'numeric'}"
            " array together: give every agent's action the same type"
        )

    def _infos(self, agents: list[str]) -> dict[str, dict[str, Any]]:
        """Per agent the team's figures (the engine's info) and its device's name."""
        team = self.engine.info_rows()[0]
        infos, names = {}, self._device_names
        for agent in agents:
            infos[agent] = info = team.copy()
            info["device"] = names[agent]
        return infos

    def _tracks_m(self) -> list[np.ndarray]:
        return list(np.stack(self._tracks, axis=1))  # (A, T, 2)
