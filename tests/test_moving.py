"""Moving targets (``search.target_motion: drift``): the paths, the env and its belief."""

from __future__ import annotations

import numpy as np
import pytest

import subsearch_env as ss
from baselines import make_policy
from subsearch_env.config import ConfigError
from subsearch_env.drift.paths import simulate_paths, slice_plan
from subsearch_env.envs import SubSearchVectorEnv
from subsearch_env.envs.engine import SearchEngine
from subsearch_env.envs.types import EnvConfig
from subsearch_env.scenario import SearchConfig, WaveComponent

DRIFT = SearchConfig(target_motion="drift")


@pytest.fixture(scope="module")
def current_sea() -> ss.Scenario:
    """A light leak (neutral in the deep water) in a current of 0.1 m/s toward the east at
    every depth, without waves or spread in the current's draws."""
    sc = ss.load_scenario("ionian")
    current = sc.sea.current.replace(speed_mps=0.1, toward_deg=90.0, profile_factor=(1.0,) * 5)
    sea = sc.sea.replace(
        current=current, waves=(WaveComponent(height_m=0.0),), forcing_correction_beta=1.0,
        drag_correction_alpha=1.0,
    )  # fmt: skip
    return sc.replace(
        sea=sea,
        submersible=sc.submersible.replace(ingress_limit_m3=0.04),
        uncertainty=sc.uncertainty.replace(current_speed_rel_std=0.0, current_dir_std_deg=0.0),
        search=DRIFT,
    )


def test_neutral_hull_moves_with_a_uniform_deep_current(current_sea) -> None:
    cloud = ss.simulate_drift(current_sea, 200, seed=0)
    assert cloud.rest_counts()["neutral"] == 200
    paths = simulate_paths(current_sea, 200, 0, 1800.0, 12)
    assert (paths.rest_slice == 12).all()  # a neutral hull never stops
    pos = paths.positions_m.astype(np.float64)
    # from slice 4 (2 h: every hull neutral, its velocity the current's) to the last
    moved = pos[-1] - pos[4]
    elapsed_s = 7 * 1800.0
    noise_m = moved.std(axis=0)
    assert noise_m.max() < 0.1 * 0.1 * elapsed_s  # the white noise: a spread of tens of metres
    standard_error = noise_m / np.sqrt(200)
    assert abs(moved[:, 1].mean() - 0.1 * elapsed_s) < 4 * standard_error[1] + 1.0
    assert abs(moved[:, 0].mean()) < 4 * standard_error[0] + 1.0


def test_paths_end_where_the_monte_carlo_rests() -> None:
    sc = ss.load_scenario("caribbean")
    cloud = ss.simulate_drift(sc, 300, seed=2)
    paths = simulate_paths(sc, 300, 2, 3600.0, 10)
    rested = paths.rest_slice < paths.n_slices
    assert rested.all()  # every hull of the Caribbean default glides to a stop within 9 h
    np.testing.assert_allclose(paths.positions_m[-1], cloud.final_m[:, :2], atol=0.05)
    assert paths.at(1e9).shape == (300, 2)


def test_resting_hulls_give_the_frozen_figures_exactly() -> None:
    # Ionian default: every hull rests on the seabed, friction holding, before the ROV looks.
    frozen = ss.load_scenario("ionian")
    config = EnvConfig(cloud_particles=1000)
    engines = [SearchEngine(s, config, 16) for s in (frozen, frozen.replace(search=DRIFT))]
    assert not engines[1].moving
    infos = []
    for engine in engines:
        rng = np.random.default_rng(3)
        engine.reset(np.ones(16, bool), [np.random.default_rng(i) for i in range(16)])
        for _ in range(60):
            engine.advance(rng.uniform(-1.0, 1.0, (16, 1, 2)))
            engine.reset(engine.state.done, rng)
        infos.append(engine.info())
    for key, value in infos[0].items():
        np.testing.assert_array_equal(value, infos[1][key])


def test_drift_needs_the_particle_belief_and_a_fixed_scenario(current_sea) -> None:
    with pytest.raises(ConfigError, match="search.target_motion"):
        SearchEngine(current_sea, EnvConfig(cloud_particles=200, belief={"kind": "grid"}), 1)
    randomised = ss.load_scenario("ionian_random").replace(search=DRIFT)
    with pytest.raises(ConfigError, match="search.target_motion"):
        SearchEngine(randomised, EnvConfig(cloud_particles=200), 1)


def test_slice_plan_keeps_few_slices_covering_the_horizon() -> None:
    slice_s, n = slice_plan(71.5 * 3600.0, 120.0)
    assert slice_s % 120.0 == 0.0 and (n - 1) * slice_s >= 71.5 * 3600.0 and n <= 192
    assert slice_plan(3600.0, 120.0) == (120.0, 32)


def test_predicted_belief_is_calibrated(current_sea) -> None:
    # The belief's probability of a find on each step, summed over the steps of an episode
    # until it ends, is the expected number of finds (the counting process's compensator).
    n = 300
    venv = SubSearchVectorEnv(
        num_envs=n, scenario=current_sea, cloud_particles=1000, life_support_h=4.0,
        device="rov",
    )  # fmt: skip
    engine = venv.engine
    assert engine.moving
    policy = make_policy("greedy", venv)
    obs, _ = venv.reset(seed=11)
    done = np.zeros(n, bool)
    pos = np.zeros(n)  # each first episode's POS after its last step
    expected = np.zeros(n)  # its summed probabilities of a find on each step
    variance = np.zeros(n)
    found = np.zeros(n, bool)
    for _ in range(400):
        actions, _ = policy.predict(obs, deterministic=True)
        obs, _, terminated, truncated, info = venv.step(actions)
        live = ~done
        now = info["probability_of_success"]
        hazard = np.where(live, (now - pos) / np.maximum(1.0 - pos, 1e-300), 0.0)
        expected += hazard
        variance += hazard * (1.0 - hazard)
        pos = np.where(live, now, pos)
        ended = (terminated | truncated) & live
        found[ended] = info["found"][ended]
        done |= ended
        if done.all():
            break
        mass = engine.state.mass[~done]
        weights = engine.state.particle_weights[~done].sum(axis=1)
        np.testing.assert_allclose(weights / mass, 1.0, atol=1e-9)  # mass stays 1 +- 1e-9
    assert done.all()
    # the raster, moved cell by cell from slice to slice, is the weights binned afresh
    g, cells = engine.grid, engine.grid.n_x * engine.grid.n_y
    for e in range(0, n, 37):
        xy = engine.params.path_xy[0, engine.state.raster_slice[e]].astype(np.float64)
        i, j = np.floor((xy - [g.origin_x_m, g.origin_y_m]) / g.cell_m).astype(int).T
        inside = (i >= 0) & (i < g.n_x) & (j >= 0) & (j < g.n_y)
        binned = np.bincount((i * g.n_y + j)[inside], engine.state.particle_weights[e, inside],
                             minlength=cells)  # fmt: skip
        np.testing.assert_allclose(engine.state.raster[e].ravel(), binned, atol=1e-12)
    assert 20 < found.sum() < n - 20
    print(found.sum(), expected.sum(), np.sqrt(variance.sum()))
    assert abs(found.sum() - expected.sum()) < 2.0 * np.sqrt(variance.sum())
