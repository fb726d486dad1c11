"""SubSearch-v0: one device searching for one lost submersible (Gymnasium)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from ..config import from_mapping, to_mapping
from ..scenario import Scenario
from .engine import SearchEngine
from .inputs import as_seed, check_actions
from .render import Rendered
from .types import XY_M, EnvConfig

__all__ = ["SubSearchEnv", "make_config", "make_v1", "v1_config"]


def make_config(**kwargs: Any) -> EnvConfig:
    """An EnvConfig from keyword arguments (nested sections as dicts), validated."""
    return from_mapping(EnvConfig, kwargs)


def v1_config(config: dict[str, Any]) -> dict[str, Any]:
    """SubSearch-v1's keyword arguments: v0's, with ``observation.device_traits`` on (the rest
    of an ``observation`` section given as it is)."""
    observation = config.get("observation")
    if observation is None:
        observation = {}
    elif not isinstance(observation, dict):
        observation = to_mapping(observation)
    return {**config, "observation": {**observation, "device_traits": True}}


def make_v1(scenario: Scenario | str | Path = "ionian", **config: Any) -> SubSearchEnv:
    """``gymnasium.make("SubSearch-v1")``: SubSearch-v0 whose observation carries the device's
    traits and the clock (the env's docstring, Version History)."""
    return SubSearchEnv(scenario, **v1_config(config))


class SubSearchEnv(Rendered, gym.Env):
    """Search for a submersible lost in the sea, with one device launched from the host ship.

    ## Description
    A tourist submersible has lost power and come to rest on the seafloor (or at neutral
    buoyancy). Its resting place is one draw of the scenario's Monte Carlo drift cloud (paper
    §7.4.1); the searcher knows the cloud, not the draw. A device (ROV, AUV or sonar, ranked by
    EWM-TOPSIS, paper §4) launched at the host ship must find it: its sensor sweeps a swath
    2 h tan(theta) wide along its path (§5.3.2), and after every unsuccessful look the belief
    over the target's position is updated by Bayes' rule.

    ## Action Space
    Continuous (default): ``Box(-1, 1, (2,))``, the commanded velocity as fractions of the
    device's cruise speed, (north, east). Its direction is the wanted heading (reached within
    the turn-rate limit), its norm (clipped to 1) the speed. Finite values outside [-1, 1] are
    clipped; non-finite values, and any but ints and floats (bools, complex numbers, dates,
    strings), raise ``ValueError``. Discrete (``action_type="discrete"``): ``Discrete(9)``,
    integers only, headings N, NE, E, SE, S, SW, W, NW at cruise speed, then 8 = hold.

    ## Observation Space
    ``Box`` of D = 7 + C^2 + w^2 float32 values (C = ``observation.coarse_cells``, default 12;
    w = ``observation.window_cells``, default 9: D = 232), laid out by
    :class:`~subsearch_env.envs.types.ObsLayout` (``layout.own``, ``.coarse``, ``.window``):

    | index             | observation                                | min | max | unit     |
    |-------------------|--------------------------------------------|-----|-----|----------|
    | 0 (``Own.X``)     | position north of the belief grid's centre | -20 | 20  | half-ext |
    | 1 (``Own.Y``)     | position east of the belief grid's centre  | -20 | 20  | half-ext |
    | 2, 3              | sin, cos of the heading (from north)       | -1  | 1   |          |
    | 4 (``Own.SPEED``) | speed                                      | 0   | 1   | cruise   |
    | 5                 | time left: endurance or life support       | 0   | 1   | fraction |
    | 6 (``Own.POS``)   | probability of success so far              | 0   | 1   |          |
    | 7 .. 7+C^2-1      | coarse map of the whole belief, row-major  | 0   | 1   | top = 1  |
    | 7+C^2 .. D-1      | w x w belief cells around the device       | 0   | 1   | top = 1  |

    A half-extent (half-ext) is half the belief grid's longer side; cruise: cruise speed. The
    maps are each block's (cell's, scaled to a block) mass over the densest block's. Nothing
    about the true position.

    SubSearch-v1 (``observation.device_traits``) adds, after the window, the device's traits
    and the clock (:class:`~subsearch_env.envs.types.Trait`, ``layout.traits``; D = 239 by
    default), so that one policy can drive every device in every sea:

    | index (after the window) | observation                                | min | max |
    |--------------------------|--------------------------------------------|-----|-----|
    | 0 (``Trait.STEP_CELLS``) | cruise speed x decision interval, in cells | 0   | 64  |
    | 1 (``SWATH_CELLS``)      | sensor swath width, in cells               | 0   | 64  |
    | 2 (``TURN_CELLS``)       | tightest turning radius, in cells          | 0   | 64  |
    | 3 (``DETECTION``)        | the sensor's probability of detection      | 0   | 1   |
    | 4 (``CELL_SCALE``)       | a cell's side, in half-extents             | 0   | 1   |
    | 5 (``HOURS_LEFT``)       | the device's time left, in units of 12 h   | 0   | 64  |
    | 6 (``CLOCK``)            | mission clock over life support's end      | 0   | 1   |

    ## Rewards
    Each step costs its duration in hours plus ``cost_weight_per_kusd`` times the device's
    TOPSIS-derived operating cost in k$ (the deployment, launch and descent at the ship, is
    billed with the first step). The return is minus time-to-find minus weighted cost. Optional
    potential-based shaping by probability of success gained (``reward.shaping_scale``) leaves
    the optimal policy unchanged. ``info`` names each component.

    ## Starting State
    The device at the host ship (the origin), ready after its deployment time; the belief is
    the cloud itself (``belief.kind: auto``: weights on the cloud's particles, exact; a grid
    histogram for a randomised scenario, whose variant is drawn first); the target a uniform
    draw from the same cloud.

    ## Episode End
    ``terminated`` when the sensor detects the target. ``truncated`` when the device's
    endurance or the crew's life support (72 h from the loss, paper Table 1) runs out.

    ## Arguments
    ``gymnasium.make("SubSearch-v0", scenario="ionian", device="rov", render_mode=None,
    **config)``: ``scenario`` a shipped name (``ionian``, ``caribbean``, ``ionian_random``), a
    YAML path or a :class:`~subsearch_env.scenario.Scenario`; ``device`` a seafloor device of
    the catalogue (``rov``, ``auv``, ``sonar``); config holds the fields of
    :class:`EnvConfig`: ``decision_interval_s``,
    ``sub_steps``, ``action_type``, ``belief``, ``observation``, ``reward``,
    ``cloud_particles``, ``cloud_seed``, ``life_support_h``. ``render_mode``: ``rgb_array`` or
    ``human`` (headless, it warns once and shows nothing); ``render_target=True`` draws the
    true position.

    ## Version History
    * v1: the device's traits and the clock in the observation (``gymnasium.make(
      "SubSearch-v1")``, or ``observation.device_traits=True``); dynamics, rewards and
      episodes are v0's, seed for seed.
    * v0: initial release.
    """

    metadata = {"render_modes": list(Rendered.RENDER_MODES), "render_fps": 10}

    def __init__(
        self,
        scenario: Scenario | str | Path = "ionian",
        render_mode: str | None = None,
        render_target: bool = False,
        **config: Any,
    ) -> None:
        self._set_render_mode(render_mode, render_target)
        self.config = make_config(**config)
        self.engine = SearchEngine(scenario, self.config, n_episodes=1)
        self.observation_space = self.engine.single_observation_space
        self.action_space = self.engine.single_action_space
        self._discrete = self.config.action_type == "discrete"
        self._track: list[tuple[float, float]] = []

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=as_seed(seed))
        obs = self.engine.reset(np.ones(1, dtype=bool), self.np_random)
        self._track = [(0.0, 0.0)]
        return obs[0, 0], self._info()

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        if self.engine.state.done[0]:
            raise RuntimeError(
                "step() called before reset() or after the episode ended: call reset() first"
            )
        action = check_actions(action, self.action_space.shape, self._discrete)
        engine = self.engine
        engine.advance(action.reshape((1, 1) + action.shape))  # the engine's (E, A[, 2]) layout
        s = engine.state
        if self.render_mode is not None:
            self._track.append(tuple(s.device[0, 0, XY_M]))
        return (
            s.obs[0, 0].copy(),
            s.reward.item(0),
            s.terminated.item(0),
            s.truncated.item(0),
            self._info(),
        )

    def _info(self) -> dict[str, Any]:
        return self.engine.info_rows()[0]

    def _tracks_m(self) -> list[np.ndarray]:
        return [np.array(self._track)]
