"""Baselines: each drives the env and finds targets; the circular search against its analytic
curve (eqs 11-15); the random walk against Koopman's random-search law; SB3 predict semantics."""

from __future__ import annotations

import math
from collections.abc import Callable

import gymnasium as gym
import numpy as np
import pytest

import subsearch_env  # noqa: F401 - registers the envs
import subsearch_env.envs.generator as generator
from agents.evaluation import run_episodes
from baselines import (
    BASELINES,
    CircularSearch,
    WaypointPath,
    detection_probability,
    fit_logistic,
    make_policy,
    search_circle,
    search_setup,
    swept_area_m2,
)
from baselines.analytic import circling_time_s
from subsearch_env import ConfigError
from subsearch_env.envs import SubSearchEnv, SubSearchVecEnvSB3, SubSearchVectorEnv
from subsearch_env.search.devices import get_device

FAST = {"cloud_particles": 2000}


@pytest.fixture(scope="module")
def vector_env() -> SubSearchVectorEnv:
    return SubSearchVectorEnv(16, **FAST)


@pytest.fixture
def inject_cloud(monkeypatch: pytest.MonkeyPatch) -> Callable[[np.ndarray], None]:
    """Envs built after calling it in a test rest the target in the given cloud (N, 2), m."""

    def use(cloud: np.ndarray) -> None:
        monkeypatch.setattr(generator, "resting_cloud", lambda *args: cloud)

    return use


@pytest.mark.parametrize("name", list(BASELINES))
def test_every_baseline_drives_the_vector_env_and_finds_targets(
    name: str, vector_env: SubSearchVectorEnv
) -> None:
    policy = make_policy(name, vector_env, seed=0)
    obs, _ = vector_env.reset(seed=0)
    actions, state = policy.predict(obs, episode_start=np.ones(16, dtype=bool))
    assert actions.shape == (16, 2) and actions.dtype == np.float32
    assert np.all(np.isfinite(actions)) and np.all(np.hypot(*actions.T) <= 1.0 + 1e-6)
    outcomes = run_episodes(vector_env, policy, list(range(16)))
    assert outcomes.found.any(), f"{name} found no target in 16 episodes"
    assert np.all(outcomes.time_s > 0.0) and np.all(outcomes.cost_usd > 0.0)


def test_predict_follows_sb3_conventions() -> None:
    env = SubSearchEnv(**FAST)
    policy = make_policy("parallel_sweep", env)
    obs, _ = env.reset(seed=3)
    action, state = policy.predict(obs)
    assert action.shape == (2,) and state.shape == (1, 1)
    assert state[0, 0] == 0.0  # in transit from the ship: no progress along the route yet
    # a batch of two: the env starting an episode is reset, the other keeps its progress
    both = np.stack([obs, obs])
    _, state = policy.predict(both, state=np.full((2, 1), 500.0), episode_start=[True, False])
    assert state[0, 0] == 0.0 and state[1, 0] >= 500.0
    # stateless: greedy returns no state, like a feed-forward SB3 policy
    assert make_policy("greedy", env).predict(obs)[1] is None


def test_baselines_accept_every_env_form() -> None:
    wrapped = gym.make("SubSearch-v0", **FAST)
    sb3 = SubSearchVecEnvSB3(num_envs=2, **FAST)
    for env in (wrapped, sb3, sb3.engine):
        assert search_setup(env).device.name == "rov"
    obs = sb3.reset()
    actions, _ = make_policy("circular", sb3).predict(obs)
    assert actions.shape == (2, 2)


def test_bad_input_is_refused_clearly(vector_env: SubSearchVectorEnv) -> None:
    with pytest.raises(ConfigError, match="unknown baseline.*allowed: circular"):
        make_policy("spiral", vector_env)
    with pytest.raises(ConfigError, match="not a SubSearch env"):
        make_policy("circular", object())
    with pytest.raises(ConfigError, match="command velocities"):
        make_policy("circular", SubSearchEnv(action_type="discrete", **FAST))
    with pytest.raises(ValueError, match="observation: must have shape"):
        make_policy("circular", vector_env).predict(np.zeros((2, 5), dtype=np.float32))


def test_greedy_heads_for_the_dense_formulas_best_cell(inject_cloud) -> None:
    """Greedy's branch and bound picks, bit for bit, the cell the dense formula's argmax over
    the whole fine-grid belief picks: on a wide grid, and on maps full of ties."""
    rng = np.random.default_rng(5)
    inject_cloud(rng.normal(0.0, 4000.0, (2000, 2)) + [3000.0, -2000.0])
    env = SubSearchVectorEnv(8, **FAST)
    setup = search_setup(env)
    greedy = make_policy("greedy", env)
    speed, reach = setup.device.cruise_speed_mps, setup.device.sensor.reach_m
    sweep_s = setup.grid.cell_area_m2 / (setup.device.sensor.sweep_width_m * speed)
    centre_x, centre_y = setup.grid.centres()
    obs, _ = env.reset(seed=0)
    for _ in range(12):
        xy, _ = setup.decode(obs)
        uniform, empty = obs.copy(), obs.copy()
        uniform[:, setup.layout.coarse] = 1.0
        empty[:, setup.layout.coarse], empty[:, setup.layout.window] = 0.0, 0.0
        for o in (obs, uniform, empty):
            d = np.hypot(
                centre_x[None, :, None] - xy[:, 0, None, None],
                centre_y[None, None, :] - xy[:, 1, None, None],
            )
            rate = np.where(d > reach, greedy.belief(xy, o), 0.0) / (d / speed + sweep_s)
            flat = rate.reshape(len(o), -1)
            i, j = np.unravel_index(flat.argmax(axis=1), rate.shape[1:])
            dense = np.column_stack([centre_x[i], centre_y[j]])
            dense[flat.max(axis=1) <= 0.0] = setup.most_probable_xy
            assert np.array_equal(greedy.aim(xy, o), dense)
        obs = env.step(greedy.predict(obs)[0])[0]


def test_search_circle_is_the_farthest_pair() -> None:
    points = np.array([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0], [1.0, 1.0], [0.0, 3.0]])
    centre, d_max = search_circle(points)
    np.testing.assert_allclose(centre, [2.0, 1.5])
    assert d_max == pytest.approx(5.0)
    centre, d_max = search_circle(np.array([[0.0, 0.0], [1.0, 1.0], [3.0, 3.0]]))  # collinear
    np.testing.assert_allclose(centre, [1.5, 1.5])
    assert d_max == pytest.approx(3.0 * math.sqrt(2.0))


def test_waypoint_path_is_closed_and_measured_by_arc() -> None:
    path = WaypointPath([[0.0, 0.0], [3.0, 0.0], [3.0, 0.0], [3.0, 4.0]])
    assert path.length_m == pytest.approx(12.0)  # 3 + 4 + the closing 5; the repeat dropped
    np.testing.assert_allclose(path.point_at([1.5, 5.0, 12.0 + 1.5]), [[1.5, 0], [3, 2], [1.5, 0]])
    with pytest.raises(ValueError, match="two distinct"):
        WaypointPath([[1.0, 1.0], [1.0, 1.0]])


def test_analytic_swept_area_follows_eqs_11_to_13() -> None:
    w, v_rc, v_rt = 100.0, 1.0, 0.5
    ring_s = math.pi * w / v_rc  # t_i0 = ring_s i^2 (eq 13, with its factor pi)
    shift_s = w / v_rt
    # after i rings and i translations the disc of radius i W is swept
    for i in (1, 2, 5):
        t_ii = ring_s * i * i + shift_s * i
        assert swept_area_m2(t_ii, w, v_rc, v_rt) == pytest.approx(math.pi * (i * w) ** 2)
        # and it stands still during the translation before
        assert swept_area_m2(t_ii - 0.5 * shift_s, w, v_rc, v_rt) == pytest.approx(
            math.pi * (i * w) ** 2
        )
    # eq 11: on a ring it grows at s = W v_rc
    t = np.array([10.0, 20.0])
    assert np.diff(swept_area_m2(t, w, v_rc, v_rt))[0] == pytest.approx(w * v_rc * 10.0)
    assert circling_time_s(-5.0, w, v_rc, v_rt) == 0.0
    # eq 15: P = S'/S with S = pi d_max^2 / 4 (eq 14), capped at 1
    d_max = 6.0 * w
    p = detection_probability([ring_s * 9 + shift_s * 3, 1e9], w, v_rc, v_rt, d_max)
    np.testing.assert_allclose(p, [1.0, 1.0])
    with pytest.raises(ValueError, match="swath_m"):
        swept_area_m2(1.0, 0.0, v_rc, v_rt)


def test_logistic_fit_of_eq_16_recovers_its_coefficients() -> None:
    t = np.linspace(0.5, 10.0, 40)
    x = np.minimum(t / 8.0, 1.0)
    p = 1.0 / (1.0 + np.exp(0.4 * t - 9.0 * x))
    fit = fit_logistic(t, x, p)
    assert fit.a_per_h == pytest.approx(0.4, rel=1e-4) and fit.b == pytest.approx(9.0, rel=1e-4)
    assert fit.rmse < 1e-6
    np.testing.assert_allclose(fit(t, x), p, atol=1e-6)


def test_circular_search_matches_the_analytic_curve_on_a_uniform_disk(
    inject_cloud: Callable[[np.ndarray], None],
) -> None:
    """Simulated swept share of the prior vs eq 15's S'/S: within 0.05 over the whole search.

    The prior is uniform over a disk of radius 5 W centred on the host ship, so the rings end
    on its rim. The env's POS is the exact (particle belief) probability that the track has
    detected the target, so POS / p_d is the share of the prior swept; the track is the same in
    every episode until its find, and POS is read from an episode still running. Decisions of
    30 s keep the chords of the innermost ring (radius W / 2) short.
    """
    rov = get_device("rov")
    radius = 5.0 * rov.sensor.swath_width_m
    rng = np.random.default_rng(1)
    r, a = radius * np.sqrt(rng.random(20000)), rng.uniform(0.0, 2.0 * np.pi, 20000)
    inject_cloud(np.column_stack([r * np.cos(a), r * np.sin(a)]))
    n = 128
    env = SubSearchVectorEnv(
        n,
        decision_interval_s=30.0,
        sub_steps=2,
        belief={"kind": "particles", "cell_m": 50.0},
    )
    policy = make_policy("circular", env)
    assert isinstance(policy, CircularSearch) and policy.rings == 5
    obs, _ = env.reset(seed=0)
    running = np.ones(n, dtype=bool)
    state, start = None, running.copy()
    clock, pos = [], []
    end_of_rings = policy.on_station_s + 25.0 * math.pi * radius / 5.0 / rov.cruise_speed_mps
    while running.any() and (not clock or clock[-1] < end_of_rings + 1800.0):
        actions, state = policy.predict(obs, state=state, episode_start=start)
        obs, _, terminated, truncated, info = env.step(actions)
        k = np.flatnonzero(running)[0]
        clock.append(info["elapsed_s"][k])
        pos.append(info["probability_of_success"][k])
        running &= ~(terminated | truncated)
        start = terminated | truncated
    assert clock[-1] > end_of_rings, "every episode ended before the rings did"
    swept = np.array(pos) / rov.sensor.detection_probability
    analytic = policy.analytic_pt(np.array(clock))
    assert np.max(np.abs(swept - analytic)) < 0.05
    assert analytic[-1] == 1.0 and swept[-1] > 0.95


def test_random_walk_follows_koopmans_random_search_law(
    inject_cloud: Callable[[np.ndarray], None],
) -> None:
    """POD(t) = 1 - exp(-W v t / A) on a uniform square prior, within 0.05.

    512 episodes give a binomial sigma <= 0.022; the walk's swath also spills over the box's
    edge, about W / side = 5 % of its effort, which puts the walk ~0.02-0.03 below the law.
    """
    side = 2000.0
    rng = np.random.default_rng(2)
    inject_cloud(rng.uniform(-0.5 * side, 0.5 * side, (20000, 2)))
    n = 512
    env = SubSearchVectorEnv(n)
    outcomes = run_episodes(env, make_policy("random", env, seed=0), list(range(n)))
    spec = get_device("rov")
    on_station_s = float(env.engine.deployment_s[0])
    times_s = np.linspace(on_station_s, search_setup(env).horizon_s, 12)
    found = (outcomes.found[None, :] & (outcomes.time_s[None, :] <= times_s[:, None])).mean(1)
    effort = spec.sensor.sweep_width_m * spec.cruise_speed_mps * (times_s - on_station_s)
    koopman = 1.0 - np.exp(-effort / side**2)
    assert koopman[-1] > 0.5  # the check spans most of the curve
    np.testing.assert_allclose(found, koopman, atol=0.05)
