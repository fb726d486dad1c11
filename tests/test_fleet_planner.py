"""planner_partition: the cloud cut into shares by sweep rate, one planner per share, a share
left for the team's belief once spent, one device's search the single planner's."""

from __future__ import annotations

import numpy as np
import pytest

from agents.runner import run_episodes
from baselines.base import search_setup
from baselines.fleet_planner import _Share, cloud_shares, share_setups
from baselines.multi import make_team
from baselines.planner import RecedingHorizonPlanner
from subsearch_env import multi_search_v0
from subsearch_env.envs.types import Clock
from subsearch_env.search.belief import histogram

FAST = {"cloud_particles": 2000}


def _fleet_of(engine):  # noqa: ANN001, ANN202
    setups = [search_setup(engine, agent=a) for a in range(engine.n_agents)]
    rates = np.array([s.device.sensor.sweep_width_m * s.device.cruise_speed_mps for s in setups])
    on_station_s = np.array([s.deployment_s for s in setups])
    speeds = np.array([s.device.cruise_speed_mps for s in setups])
    return rates, on_station_s, speeds


def _check_partition(cloud: np.ndarray, shares: list[np.ndarray], rates: np.ndarray) -> None:
    n = cloud.shape[0]
    # disjoint and covering: every particle in exactly one share
    np.testing.assert_array_equal(np.sort(np.concatenate(shares)), np.arange(n))
    sizes = np.array([s.size for s in shares])
    assert sizes.min() >= 1
    np.testing.assert_allclose(sizes, n * rates / rates.sum(), atol=1.0)
    # contiguous slabs across the major axis: their spans along it do not overlap
    _, vectors = np.linalg.eigh(np.cov(cloud.T))
    along = cloud @ vectors[:, 1]
    spans = sorted((along[s].min(), along[s].max()) for s in shares)
    for (_, hi), (lo, _) in zip(spans, spans[1:]):
        assert hi <= lo


def test_the_shares_partition_the_cloud_by_sweep_rate() -> None:
    env = multi_search_v0.parallel_env(**FAST)  # rov, auv, sonar
    engine = env.engine
    rates, on_station_s, speeds = _fleet_of(engine)
    shares = cloud_shares(engine.cloud_xy, rates, on_station_s, speeds)
    _check_partition(engine.cloud_xy, shares, rates)
    assert cloud_shares(engine.cloud_xy, rates, on_station_s, speeds)[1].tolist() == (
        shares[1].tolist()
    )  # deterministic
    for a, setup in enumerate(share_setups(engine)):
        assert setup.device is engine.device_specs[a]
        np.testing.assert_array_equal(setup.cloud_xy, engine.cloud_xy[shares[a]])
        np.testing.assert_array_equal(setup.prior, histogram(setup.cloud_xy, engine.grid))
        assert setup.variant_priors is None
    # a fleet of 7 (its slabs in the order the devices come on station), a share of almost
    # nothing (still a particle), more devices than particles would need
    rng = np.random.default_rng(0)
    cloud = rng.normal(size=(500, 2)) * [3000.0, 800.0] + [4000.0, 1000.0]
    for rates in (rng.uniform(1.0, 5.0, 7), np.array([1.0, 1e-6, 2.0])):
        shares = cloud_shares(cloud, rates, rng.uniform(0, 3600, rates.size), np.ones(rates.size))
        _check_partition(cloud, shares, rates)


def test_one_device_searches_as_the_planner() -> None:
    env = multi_search_v0.parallel_env(devices=["auv"], **FAST)
    planner = RecedingHorizonPlanner(search_setup(env.engine, agent=0))
    mine = run_episodes(env, make_team("planner_partition", env), seeds=range(3))
    alone = run_episodes(env, dict.fromkeys(env.possible_agents, planner), seeds=range(3))
    np.testing.assert_array_equal(mine.time_s, alone.time_s)
    np.testing.assert_array_equal(mine.found_at_s, alone.found_at_s)


@pytest.mark.parametrize("n_targets", [1, 2])
def test_a_small_fleet_finds_the_targets_the_same_way_twice(n_targets: int) -> None:
    env = multi_search_v0.parallel_env(devices=["rov", "auv"], n_targets=n_targets, **FAST)
    outcomes = run_episodes(env, make_team("planner_partition", env), seeds=range(4))
    found = np.isfinite(outcomes.all_found_s)
    assert found.mean() >= 0.75
    assert np.median(outcomes.all_found_s[found]) / 3600.0 < 6.0
    again = run_episodes(env, make_team("planner_partition", env), seeds=range(4))
    np.testing.assert_array_equal(outcomes.found_at_s, again.found_at_s)


def test_a_spent_share_is_left_for_the_teams_belief() -> None:
    """With nothing to find, each device leaves its share once spent and keeps searching the
    team's belief (no device circles in place) until the whole cloud is swept bare."""
    env = multi_search_v0.parallel_env(devices=["rov", "auv"], **FAST)
    team = make_team("planner_partition", env)
    obs, _ = env.reset(seed=3)
    env.engine.state.targets[0] = -1e5  # behind the ship
    states: dict = dict.fromkeys(team)
    track, start = [], True
    while env.agents:
        actions = {}
        for agent in env.agents:
            actions[agent], states[agent] = team[agent].predict(
                obs[agent], state=states[agent], episode_start=start
            )
        start = False
        obs, *_ = env.step(actions)
        track.append(env.engine.state.device[0, 1, :2].copy())  # the AUV
    assert all(states[agent][0, _Share.LEFT] == 1.0 for agent in team)
    late = np.round(np.array(track[-40:]))
    assert len({tuple(p) for p in late}) > 30
    assert 1.0 - env.engine.state.clock[0, Clock.POS] < 1e-6


def test_a_randomised_scenario_cuts_each_variant_and_tells_them_apart() -> None:
    env = multi_search_v0.parallel_env(scenario="ionian_random", devices=["rov", "auv"], **FAST)
    team = make_team("planner_partition", env)
    setups = [p.policy.setup for p in team.values()]
    priors = env.engine.priors
    # each variant's prior is the sum of its shares', by sweep rate
    shares = np.stack([s.variant_priors for s in setups])  # (A, V, n_x, n_y)
    rates, on_station_s, speeds = _fleet_of(env.engine)
    for v, cloud in enumerate(env.engine.clouds):
        sizes = [s.size for s in cloud_shares(cloud, rates, on_station_s, speeds)]
        mixed = sum(n * shares[a, v] for a, n in enumerate(sizes)) / cloud.shape[0]
        np.testing.assert_allclose(mixed, priors[v], rtol=0, atol=1e-12)
    obs, _ = env.reset(seed=5)
    for agent, policy in team.items():
        policy.predict(obs[agent], episode_start=True)
        scene = int(env.engine.state.scene[0])
        np.testing.assert_array_equal(
            policy.policy._coarse_rows[0], policy.policy.setup.priors[scene]
        )
    outcomes = run_episodes(env, team, seeds=range(4))
    assert np.isfinite(outcomes.all_found_s).mean() >= 0.75
