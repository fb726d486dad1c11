"""Per-episode scenes: every episode of one engine searches its own sea with its own fleet and
its own belief, exactly as an engine of that scene alone would."""

from __future__ import annotations

import numpy as np
import pytest

from subsearch_env import ConfigError, load_scenario
from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.generator import resting_cloud
from subsearch_env.envs.scenes import Scene
from subsearch_env.envs.search_env import make_config
from subsearch_env.envs.types import Clock, EnvState
from subsearch_env.search.belief import GridSpec, grid_covering
from subsearch_env.search.devices import get_device

PARTICLES = 2000


def _scenes() -> list[Scene]:
    """The Ionian searched by an ROV and the Caribbean by an AUV, on grids of one shape but
    their own origins and cell sizes."""
    ionian, caribbean = load_scenario("ionian"), load_scenario("caribbean")
    clouds = [resting_cloud(s, PARTICLES, 0) for s in (ionian, caribbean)]
    first = grid_covering(clouds[0], 100.0, 500.0)
    cover = grid_covering(clouds[1], 100.0, 500.0)
    cell_m = 100.0 * max(cover.n_x / first.n_x, cover.n_y / first.n_y) * 1.01
    second = GridSpec(
        origin_x_m=cover.origin_x_m, origin_y_m=cover.origin_y_m, cell_m=cell_m,
        n_x=first.n_x, n_y=first.n_y,
    )  # fmt: skip
    return [
        Scene(ionian, clouds[0], first, (get_device("rov"),)),
        Scene(caribbean, clouds[1], second, (get_device("auv"),)),
    ]


@pytest.mark.parametrize("belief", ["particles", "grid"])
def test_each_episode_of_a_mixed_engine_runs_as_its_scene_alone(belief) -> None:
    config = make_config(belief={"kind": belief}, cloud_particles=PARTICLES)
    scenes = _scenes()
    mixed = SearchEngine.from_scenes(scenes, config, n_episodes=2)
    alone = [SearchEngine.from_scenes([scene], config, n_episodes=1) for scene in scenes]
    mixed.reset(np.ones(2, dtype=bool), [np.random.default_rng(k) for k in range(2)],
                scenes=np.array([0, 1]))  # fmt: skip
    for k, engine in enumerate(alone):
        engine.reset(np.ones(1, dtype=bool), np.random.default_rng(k))
    for k in range(2):  # over the clouds from the start: the beliefs change at once
        for engine, e in ((mixed, k), (alone[k], 0)):
            engine.state.device[e, 0, :2] = scenes[k].cloud_xy[0]
    commands = np.random.default_rng(9).uniform(-1, 1, (40, 2, 1, 2))
    for command in commands:
        mixed.advance(command)
        for k, engine in enumerate(alone):
            engine.advance(command[k : k + 1])
    for k, engine in enumerate(alone):
        for name, a, b in zip(EnvState._fields, mixed.state, engine.state, strict=True):
            if name != "scene":
                np.testing.assert_array_equal(a[k], b[0], err_msg=f"scene {k}: {name}")
        assert engine.state.clock[0, Clock.POS] > 0.0  # it searched
    assert mixed.params.grid[0].tolist() != mixed.params.grid[1].tolist()
    assert mixed.params.agent[0].tolist() != mixed.params.agent[1].tolist()


def test_scenes_must_share_the_arrays_shapes_and_a_named_scene_must_exist() -> None:
    scenes = _scenes()
    config = make_config(cloud_particles=PARTICLES)
    coarse = scenes[1]._replace(grid=grid_covering(scenes[1].cloud_xy, 300.0, 500.0))
    with pytest.raises(ConfigError, match="one grid shape, cloud size and fleet size"):
        SearchEngine.from_scenes([scenes[0], coarse], config, n_episodes=2)
    engine = SearchEngine.from_scenes(scenes, config, n_episodes=1)
    with pytest.raises(ValueError, match=r"scenes\[0\] = 2: must be in \[0, 1\]"):
        engine.reset(np.ones(1, dtype=bool), np.random.default_rng(0), scenes=np.array([2]))
