"""The generalist's pieces: SubSearch-v1's traits, per-row cells, the pool of generator scenes,
the validation suite's score, and v1 models in the benchmark and the evaluation."""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import yaml
from gymnasium.utils.env_checker import check_env

from agents.cells import CellGeometry
from agents.config import TrainConfig
from agents.scene_pool import PoolVecEnv, ScenePool
from baselines.base import search_setup
from subsearch_env import ConfigError
from subsearch_env.config import from_mapping
from subsearch_env.envs import SubSearchVectorEnv
from subsearch_env.envs.generator import shipped_generator
from subsearch_env.envs.search_env import make_config
from subsearch_env.envs.suites import load_suite
from subsearch_env.envs.types import Agent, Grid, Own, Trait

PARTICLES = 500


def test_v1_is_v0_with_the_device_traits_seed_for_seed() -> None:
    v0 = gym.make("SubSearch-v0", device="auv", cloud_particles=PARTICLES).unwrapped
    v1 = gym.make("SubSearch-v1", device="auv", cloud_particles=PARTICLES).unwrapped
    layout = v1.engine.layout
    assert layout.has_traits and not v0.engine.layout.has_traits
    assert v1.observation_space.shape == (v0.observation_space.shape[0] + len(Trait),)
    o0, _ = v0.reset(seed=5)
    o1, _ = v1.reset(seed=5)
    rng = np.random.default_rng(0)
    for _ in range(30):
        np.testing.assert_array_equal(o1[: layout.traits.start], o0)
        action = rng.uniform(-1, 1, 2).astype(np.float32)
        o0, r0, t0, u0, i0 = v0.step(action)
        o1, r1, t1, u1, i1 = v1.step(action)
        assert (r0, t0, u0) == (r1, t1, u1) and i0 == i1
    params, state = v1.engine.params, v1.engine.state
    agent, grid = params.agent[0, 0], params.grid[0]
    traits = o1[layout.traits]
    cell_m = grid[Grid.CELL_M]
    speed = agent[Agent.SPEED_MPS]
    assert traits[Trait.STEP_CELLS] == pytest.approx(speed * 120.0 / cell_m, rel=1e-6)
    assert traits[Trait.SWATH_CELLS] == pytest.approx(agent[Agent.SWATH_WIDTH_M] / cell_m, 1e-6)
    assert traits[Trait.TURN_CELLS] == pytest.approx(
        speed / agent[Agent.TURN_RATE_RPS] / cell_m, rel=1e-6
    )
    assert traits[Trait.CELL_SCALE] == pytest.approx(cell_m / grid[Grid.HALF_EXTENT_M], 1e-6)
    assert 0.0 < traits[Trait.CLOCK] < 1.0 and 0.0 < traits[Trait.HOURS_LEFT]
    assert state.clock[0, 0] > 0.0
    check_env(gym.make("SubSearch-v1", cloud_particles=PARTICLES).unwrapped)
    vec = gym.make_vec("SubSearch-v1", 2, vectorization_mode="vector_entry_point",
                       cloud_particles=PARTICLES, observation={"coarse_cells": 8})  # fmt: skip
    assert vec.single_observation_space.shape == (7 + 64 + 81 + len(Trait),)


def test_stacked_cells_act_as_each_rows_own() -> None:
    envs = [
        SubSearchVectorEnv(1, scenario, device=device, cloud_particles=PARTICLES)
        for scenario, device in (("ionian", "rov"), ("caribbean", "auv"))
    ]
    geometries = [CellGeometry.of(search_setup(env)) for env in envs]
    stacked = CellGeometry.stack(geometries)
    rng = np.random.default_rng(1)
    obs = np.stack([env.reset(seed=k)[0][0] for k, env in enumerate(envs)])
    obs[:, Own.X : Own.Y + 1] = rng.uniform(-0.5, 0.5, (2, 2))
    for action in (0, 40, 80, 81, 150, 224):
        actions = np.array([action, action])
        together = stacked.waypoints(obs, actions)
        for k, g in enumerate(geometries):
            np.testing.assert_array_equal(together[k], g.waypoints(obs[k : k + 1], actions[:1])[0])
    aims = rng.uniform(-3000, 3000, (2, 2))
    together = stacked.action_of(obs, aims)
    for k, g in enumerate(geometries):
        assert together[k] == g.action_of(obs[k : k + 1], aims[k : k + 1])[0]


def _pool(size: int = 3, refresh: int = 1, teacher: str = "greedy") -> ScenePool:
    config = make_config(cloud_particles=PARTICLES)
    return ScenePool(shipped_generator(), config, size, 1_000_000, refresh, 0, teacher)


def test_pool_slots_run_generator_scenes_deterministically() -> None:
    runs = []
    for _ in range(2):
        venv = PoolVecEnv(_pool(), n_episodes=2, seed=3)
        obs = [venv.reset()]
        rng = np.random.default_rng(0)
        for step in range(40):
            obs.append(venv.step(rng.integers(0, venv.action_space.n, 2))[0])
            if step == 20:
                venv.refresh()
        runs.append((np.stack(obs), [s.seed for s in venv.pool.scenes]))
        assert venv.observation_space.shape == obs[0].shape[1:] == (7 + 144 + 81 + len(Trait),)
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    assert runs[0][1] == runs[1][1]
    assert len(runs[0][1]) == 3 and max(runs[0][1]) == 1_000_003  # one scene replaced
    devices = {s.instance.env.device for s in venv.pool.scenes}
    assert devices <= {"rov", "auv", "sonar"}


@pytest.mark.parametrize("teacher", ["greedy", "planner"])
def test_pool_teachers_choose_cells_of_each_slot(teacher: str) -> None:
    venv = PoolVecEnv(_pool(teacher=teacher), n_episodes=2, seed=0)
    obs = venv.reset()
    for _ in range(5):
        actions = venv.teacher_actions(obs)
        assert actions.shape == (2,) and ((0 <= actions) & (actions < venv.action_space.n)).all()
        obs = venv.step(actions)[0]


def test_pool_refuses_more_slots_than_scenes() -> None:
    with pytest.raises(ConfigError, match="pool_size = 1: too few idle scenes"):
        PoolVecEnv(_pool(size=1), n_episodes=2, seed=0).reset()


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"env": {"generator": "shipped", "scenario": "caribbean"}}, "scenario = 'caribbean'"),
        ({"env": {"generator": "shipped", "config": {"device": "auv"}}}, "draws the device"),
        ({"env": {"generator": "shipped"}, "ppo": {"actions": "waypoint"}}, "cell actions"),
        ({"ppo": {"teacher": "planner"}}, "teaches a generator run only"),
        ({"ppo": {"teacher": "oracle"}}, "teacher"),
        ({"env": {"pool_size": 0}}, "pool_size"),
    ],
)
def test_generator_configs_name_the_field(change: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        from_mapping(TrainConfig, change)


def test_shipped_generalist_config_is_valid() -> None:
    path = Path(__file__).resolve().parents[1] / "configs" / "ppo_generalist.yaml"
    config = from_mapping(TrainConfig, yaml.safe_load(path.read_text()))
    assert config.env.generator == "shipped" and config.env.config.observation.device_traits
    assert config.train.val_suite == "val"


def test_val_score_of_a_policy_is_the_benchmarks_headline(tmp_path: Path) -> None:
    from agents.suite_eval import SuiteScenes, read_val_history, suite_score

    suite = load_suite("val")
    from subsearch_env.envs.suites import suite_path

    data = yaml.safe_load(suite_path("val").read_text())
    data["entries"] = data["entries"][:2]
    small = tmp_path / "small.yaml"
    small.write_text(yaml.safe_dump(data))
    scenes = SuiteScenes(str(small), 2, PARTICLES)
    assert [e.id for e in scenes.entries] == [e.id for e in suite.entries[:2]]

    class Still:
        def bind(self, geometry):  # noqa: ANN001, ANN202
            self.geometry = geometry

        def predict(self, obs, state=None, episode_start=None, deterministic=False):  # noqa: ANN001, ANN202
            return np.zeros((*np.shape(obs)[:-1], 2), dtype=np.float32), state

    score = suite_score(Still(), scenes)
    ratios = [e.horizon_s / 3600.0 / e.bound_h for e in scenes.entries]  # never found
    assert score["found_fraction"] == 0.0
    assert score["geomean_ratio_to_bound"] == pytest.approx(math.sqrt(ratios[0] * ratios[1]))
    fleet_data = yaml.safe_load(suite_path("val-fleet").read_text())
    fleet_data["entries"] = fleet_data["entries"][:1]
    (tmp_path / "fleet.yaml").write_text(yaml.safe_dump(fleet_data))
    fleet = SuiteScenes(str(tmp_path / "fleet.yaml"), 1, PARTICLES)
    assert fleet.fleet and fleet.entries[0].bound_h > 0.0
    fleet_score = suite_score(Still(), fleet)
    assert fleet_score["found_fraction"] == 0.0
    assert fleet_score["geomean_ratio_to_bound"] == pytest.approx(
        fleet.entries[0].horizon_s / 3600.0 / fleet.entries[0].bound_h
    )
    bad = tmp_path / "val_history.json"
    bad.write_text('[{"timesteps": 1}]')
    with pytest.raises(ConfigError, match="corrupt validation history"):
        read_val_history(bad)


def test_the_shipped_generalists_run_on_v1_beside_v0_baselines() -> None:
    from agents.evaluation import evaluate
    from agents.policies import reads_traits

    models = Path(__file__).resolve().parents[1] / "agents" / "models"
    assert reads_traits(f"ppo:{models / 'ppo_generalist.zip'}")
    assert reads_traits(f"ppo:{models / 'ppo_generalist_fleet.zip'}")
    assert not reads_traits(f"ppo:{models / 'ppo_ionian_rov.zip'}")
    assert not reads_traits("greedy") and not reads_traits("ppo:/no/such.zip")
    result = evaluate(
        f"greedy,ppo:{models / 'ppo_generalist.zip'}", scenario="caribbean", device="sonar",
        episodes=2, cloud_particles=PARTICLES, bootstrap_resamples=100, progress=False,
    )  # fmt: skip
    generalist = result.outcomes["ppo:ppo_generalist.zip"]
    assert generalist.episodes == 2 and np.isfinite(generalist.time_s).all()
