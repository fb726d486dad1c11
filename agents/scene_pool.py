"""Training on many seas: a pool of pre-drifted generator scenes and the VecEnv that draws them.

A generalist trains on the scenario generator's ``train`` instances (seeds from
:data:`~subsearch_env.envs.suites.TRAIN_SEEDS_FROM` on, clear of the frozen suites). Drifting an
instance's Monte Carlo cloud costs 0.1-2 s, far more than the episode it serves, so episodes
draw from a pool of scenes whose clouds are drifted ahead of need:

- :class:`ScenePool` holds ``size`` scenes, each a one-episode
  :class:`~subsearch_env.envs.engine.SearchEngine` of its instance (its sea, its device) with
  the observation of SubSearch-v1 (the device's traits: one policy drives every device). It
  starts from the first ``size`` train seeds, drifted by worker processes, and after every
  rollout (:meth:`ScenePool.refresh`) replaces its ``refresh`` oldest idle scenes by the next
  seeds, whose clouds a background process drifts into the disk cache
  (:mod:`subsearch_env.drift.cache`) while the policy trains. Which scenes the pool holds after
  rollout k depends on k alone (the next seeds wait for their drift if it is late), so a run
  is the same, bit for bit, however fast the background is.
- :class:`PoolVecEnv` is the SB3 ``VecEnv`` of ``n_envs`` slots; each slot runs one episode of
  a scene drawn from the idle ones at its reset, and takes cell actions (:mod:`.cells`) on its
  scene's own grid. Slot i draws from the stream seeded ``seed + i``, as the engine's own SB3
  adapter. ``teacher_actions`` gives a teacher's choices (greedy or the planner) in the same
  cells, each slot's on its own scene, for the DAgger warm start (:mod:`.pretrain`).
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from gymnasium import spaces
from stable_baselines3.common.vec_env.base_vec_env import VecEnvStepReturn

from baselines.base import BaselinePolicy, search_setup
from subsearch_env.config import ConfigError, from_mapping, to_mapping
from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.generator import train_instance
from subsearch_env.envs.generator_config import GeneratorConfig
from subsearch_env.envs.instances import Instance
from subsearch_env.envs.sb3 import OneObjectVecEnv
from subsearch_env.envs.types import FLEET_SLOTS, EnvConfig

from .cells import CellGeometry

__all__ = [
    "PoolVecEnv",
    "Scene",
    "ScenePool",
    "TEACHERS",
    "scene_config",
    "scene_engine",
]

TEACHERS = ("greedy", "planner")
_AHEAD = 16  # background drifts queued ahead of the pool's need
_SPAWN = multiprocessing.get_context("spawn")  # numba's threads do not survive a fork


def scene_config(config: EnvConfig, fleet: bool = False) -> EnvConfig:
    """The env config of a pool's scenes: ``config`` with the device's traits (and, for fleets,
    teammates in fixed slots: one observation's length for every fleet size)."""
    mapping = to_mapping(config)
    observation = mapping["observation"]
    observation["device_traits"] = True
    if fleet:
        observation["teammate_slots"] = observation["teammate_slots"] or FLEET_SLOTS
    return from_mapping(EnvConfig, mapping)


def scene_engine(instance: Instance, config: EnvConfig) -> SearchEngine:
    """The one-episode engine of ``instance`` (its device, or its fleet and targets)."""
    env = instance.env
    if not env.fleet:
        return SearchEngine(
            instance.scenario, config.replace(device=env.device), n_episodes=1
        )
    from subsearch_env.envs.multi_env import make_engine

    return make_engine(instance.scenario, config, 1, env.devices, env.n_targets)


def _drift(task: tuple[GeneratorConfig, int, bool, EnvConfig]) -> int:
    """A worker's task (generator, seed, fleet, config): the seed's instance drifted into the
    disk cache."""
    generator, seed, fleet, config = task
    scene_engine(train_instance(seed, generator, fleet), config)
    return seed


@dataclass(eq=False)
class Scene:
    """One scene of the pool: its instance, its one-episode engine and the cells it shows."""

    seed: int
    instance: Instance
    engine: SearchEngine
    geometry: CellGeometry
    teachers: list[Any] | None = None  # one per device
    busy: bool = False  # a slot is running an episode of it

    @property
    def n_agents(self) -> int:
        return self.engine.n_agents


@dataclass(eq=False)
class ScenePool:
    """``size`` scenes of the generator's train instances, refreshed ahead of need (module
    docstring). ``first_seed`` >= TRAIN_SEEDS_FROM, the seeds ``stride`` apart (pools that
    share the train seeds between them); ``fleet``: the generator's fleet instances;
    ``workers`` processes drift the first pool (0: this process drifts every scene, the
    refreshes too)."""

    generator: GeneratorConfig
    config: EnvConfig
    size: int
    first_seed: int
    refresh_per_rollout: int = 2
    workers: int = 2
    teacher: str = "planner"
    fleet: bool = False
    stride: int = 1
    scenes: list[Scene] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.size < 1:
            raise ConfigError(f"env.pool_size = {self.size}: must be >= 1")
        if self.teacher not in TEACHERS:
            raise ConfigError(f"ppo.teacher = {self.teacher!r}: must be one of {TEACHERS}")
        self.config = scene_config(self.config, self.fleet)
        self._next_seed = self.first_seed + self.size * self.stride
        seeds = list(range(self.first_seed, self._next_seed, self.stride))
        if self.workers == 0:  # in this process: small pools (tests)
            self.scenes = [self._scene(seed) for seed in seeds]
        else:
            with ProcessPoolExecutor(self.workers, mp_context=_SPAWN) as first:
                drifted = first.map(_drift, [self._task(seed) for seed in seeds])
                self.scenes = [self._scene(seed) for seed in drifted]
        self._background: ProcessPoolExecutor | None = None
        self._queued: list[tuple[int, Future | None]] = []

    def _task(self, seed: int) -> tuple[GeneratorConfig, int, bool, EnvConfig]:
        return self.generator, seed, self.fleet, self.config

    def _scene(self, seed: int) -> Scene:
        instance = train_instance(seed, self.generator, self.fleet)
        engine = scene_engine(instance, self.config)
        return Scene(seed, instance, engine, CellGeometry.of(search_setup(engine, agent=0)))

    @property
    def layout_engine(self) -> SearchEngine:
        return self.scenes[0].engine

    def take(self, rng: np.random.Generator, n_agents: int = 1) -> Scene:
        """An idle scene of ``n_agents`` devices, drawn uniformly, marked busy."""
        idle = [s for s in self.scenes if not s.busy and s.n_agents == n_agents]
        if not idle:
            raise ConfigError(
                f"env.pool_size = {self.size}: too few idle scenes of {n_agents} device(s) for "
                "ppo.n_envs episodes; raise pool_size"
            )
        scene = idle[int(rng.integers(len(idle)))]
        scene.busy = True
        return scene

    def refresh(self) -> None:
        """Replace the ``refresh_per_rollout`` oldest idle scenes by the next train seeds."""
        if self.refresh_per_rollout == 0:
            return
        if self._background is None and self.workers > 0:
            self._background = ProcessPoolExecutor(1, mp_context=_SPAWN)
        while len(self._queued) < self.refresh_per_rollout + _AHEAD:
            seed = self._next_seed
            self._next_seed += self.stride
            background = self._background
            future = None if background is None else background.submit(_drift, self._task(seed))
            self._queued.append((seed, future))
        old = [s for s in self.scenes if not s.busy][: self.refresh_per_rollout]
        for scene in old:
            seed, future = self._queued.pop(0)
            if future is not None:
                future.result()  # its cloud is in the cache now
            self.scenes[self.scenes.index(scene)] = self._scene(seed)
        self.scenes.sort(key=lambda s: s.seed)  # oldest first

    def close(self) -> None:
        if self._background is not None:
            self._background.shutdown(wait=False, cancel_futures=True)
            self._background = None

    def teachers_of(self, scene: Scene) -> list[BaselinePolicy]:
        """The scene's teachers, one per device (built once): greedy's belief search or the
        planner; a fleet's planners each on its share of the belief (``planner_partition``)."""
        if scene.teachers is None:
            engine = scene.engine
            if self.teacher == "planner" and engine.n_agents > 1:
                from baselines.fleet_planner import planner_partition

                scene.teachers = list(planner_partition(engine))
            elif self.teacher == "planner":
                from baselines.planner import RecedingHorizonPlanner

                scene.teachers = [RecedingHorizonPlanner(search_setup(engine))]
            else:
                from baselines.greedy import GreedyBelief

                scene.teachers = [
                    GreedyBelief(search_setup(engine, agent=a)) for a in range(engine.n_agents)
                ]
        return scene.teachers


class PoolVecEnv(OneObjectVecEnv):
    """Episodes of the pool's scenes as SB3 slots (module docstring): ``n_episodes`` rows,
    each an episode of one scene; a row of a fleet of A devices holds A consecutive slots
    (one policy shared by every device, each slot its episode's team reward). A fleet pool's
    rows take the generator's fleet sizes in turn (1, 2, 3, 1, ...), so the slots are fixed
    while every size trains."""

    def __init__(self, pool: ScenePool, n_episodes: int, seed: int) -> None:
        self.pool = pool
        engine = pool.layout_engine
        self.render_mode = None
        geometry = pool.scenes[0].geometry
        if pool.fleet:
            low, high = pool.generator.fleet_size.low, pool.generator.fleet_size.high
            sizes = [low + r % (high - low + 1) for r in range(n_episodes)]
        else:
            sizes = [1] * n_episodes
        self.sizes = np.array(sizes)
        self.starts = np.concatenate(([0], np.cumsum(self.sizes)[:-1]))
        n_slots = int(self.sizes.sum())
        super().__init__(
            n_slots, engine.single_observation_space, spaces.Discrete(geometry.n_actions)
        )
        self.rows: list[Scene | None] = [None] * n_episodes
        self._teacher_state: list[Any] = [None] * n_slots
        self._fresh = np.ones(n_slots, dtype=bool)  # the slot's episode has just begun
        self._obs = np.zeros((n_slots, *self.observation_space.shape), dtype=np.float32)
        self._actions: np.ndarray | None = None
        self.seed(seed)

    @property
    def geometry(self) -> CellGeometry:
        """A scene's cells, the saved policy's default (a loaded one is bound to its env's)."""
        return self.pool.scenes[0].geometry

    def seed(self, seed: int | None = None) -> list[int | None]:
        """Row r (an episode) draws from the stream seeded ``seed + r``."""
        base = 0 if seed is None else int(seed)
        self._rngs = [np.random.default_rng(base + r) for r in range(len(self.rows))]
        return [base + r for r in range(len(self.rows))]

    def _slots(self, r: int) -> slice:
        return slice(int(self.starts[r]), int(self.starts[r] + self.sizes[r]))

    def _start(self, r: int) -> None:
        old = self.rows[r]
        if old is not None:
            old.busy = False
        scene = self.pool.take(self._rngs[r], int(self.sizes[r]))
        self.rows[r] = scene
        self._obs[self._slots(r)] = scene.engine.reset(np.ones(1, dtype=bool), self._rngs[r])[0]
        self._fresh[self._slots(r)] = True

    def reset(self) -> np.ndarray:
        for r in range(len(self.rows)):
            self._start(r)
        self._stack()
        return self._obs.copy()

    def _stack(self) -> None:
        """The slots' geometries as one batch, after any row changed its scene."""
        self._geometry = CellGeometry.stack(
            [scene.geometry for scene in self.rows for _ in range(scene.n_agents)]
        )

    def refresh(self) -> None:
        """The pool's refresh (between rollouts: the rows keep their scenes)."""
        self.pool.refresh()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions).reshape(self.num_envs)

    def step_wait(self) -> VecEnvStepReturn:
        commands = self.commands(self._obs, self._actions).astype(np.float64)
        rewards = np.zeros(self.num_envs, dtype=np.float32)
        dones = np.zeros(self.num_envs, dtype=bool)
        infos: list[dict[str, Any]] = []
        restarted = False
        self._fresh[:] = False
        for r, scene in enumerate(self.rows):
            engine, slots = scene.engine, self._slots(r)
            engine.run(commands[slots].reshape(1, -1, 2))
            s = engine.state
            info = engine.info_rows()[0]
            rewards[slots] = s.reward[0]
            if s.terminated[0] or s.truncated[0]:
                dones[slots] = True
                truncated = bool(s.truncated[0] and not s.terminated[0])
                ended = [
                    {**info, "terminal_observation": s.obs[0, a].copy(),
                     "TimeLimit.truncated": truncated}
                    for a in range(scene.n_agents)
                ]  # fmt: skip
                infos.extend(ended)
                self._start(r)
                restarted = True
            else:
                self._obs[slots] = s.obs[0]
                infos.extend([info] + [dict(info) for _ in range(scene.n_agents - 1)])
        if restarted:
            self._stack()
        return self._obs.copy(), rewards, dones, infos

    def commands(self, obs: np.ndarray, actions: np.ndarray) -> np.ndarray:
        """Velocity commands (slots, 2) of cell actions, each on its scene's own grid."""
        from .actions import waypoint_commands

        return waypoint_commands(obs, self._geometry.waypoints(obs, actions))

    def teacher_actions(self, obs: np.ndarray) -> np.ndarray:
        """Each slot's teacher's choice at ``obs`` (the slots' latest), as a cell action."""
        aims = np.empty((self.num_envs, 2))
        for r, scene in enumerate(self.rows):
            for a, teacher in enumerate(self.pool.teachers_of(scene)):
                slot = int(self.starts[r]) + a
                setup = teacher.setup
                own = obs[slot : slot + 1, : setup.obs_size]
                fresh = bool(self._fresh[slot])
                command, self._teacher_state[slot] = teacher.predict(
                    own, None if fresh else self._teacher_state[slot], np.array([fresh]), True
                )
                xy, _ = setup.decode(own)
                # the heading commanded, as a point at the window's edge: the cell holding it
                # is the cell action nearest that heading
                reach_m = setup.grid.cell_m * (setup.window_cells // 2)
                aims[slot] = xy[0] + reach_m * np.asarray(command, dtype=np.float64).reshape(2)
        return self._geometry.action_of(obs, aims)

    def close(self) -> None:
        self.pool.close()
