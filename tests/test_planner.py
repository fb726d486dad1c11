"""The receding-horizon planner: SB3's predict semantics, its own belief against the env's,
every env form, determinism, and a small case on which it must beat greedy."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import subsearch_env  # noqa: F401 - registers the envs
from agents.evaluation import run_episodes
from baselines import RecedingHorizonPlanner, make_policy
from subsearch_env.envs import SubSearchEnv, SubSearchVecEnvSB3, SubSearchVectorEnv
from subsearch_env.search.belief import rasterise

FAST = {"cloud_particles": 2000}


def _run_episodes_h(env: SubSearchVectorEnv, name: str, seeds: list[int]) -> np.ndarray:
    """Each episode's restricted time to find (h): unfound episodes count the horizon."""
    outcomes = run_episodes(env, make_policy(name, env), seeds)
    return np.where(outcomes.found, outcomes.time_s, outcomes.time_s.max()) / 3600.0


def test_predict_follows_sb3_conventions() -> None:
    env = SubSearchEnv(device="auv", **FAST)
    policy = make_policy("planner", env)
    assert isinstance(policy, RecedingHorizonPlanner)
    obs, _ = env.reset(seed=3)
    action, state = policy.predict(obs)
    assert action.shape == (2,) and action.dtype == np.float32
    assert state.shape == (1, policy.state_size)
    assert np.hypot(*action) == pytest.approx(1.0, abs=1e-6)  # full speed
    obs, *_ = env.step(action)
    action, state = policy.predict(obs, state=state)
    # a batch of two: the env starting an episode starts afresh, the other keeps its progress
    flown = state[0, 0]
    both = np.stack([obs, obs])
    _, two = policy.predict(both, state=np.repeat(state, 2, axis=0), episode_start=[True, False])
    assert two.shape == (2, policy.state_size)
    assert two[0, 0] == 1.0 and two[1, 0] == flown + 1.0  # decisions flown this episode
    with pytest.raises(ValueError, match="observation: must have shape"):
        policy.predict(np.zeros((2, 5), dtype=np.float32))


def test_its_own_belief_is_the_envs() -> None:
    """Replaying its own commands, the planner's belief after each step is the env's, to
    rounding: the particle belief of a fixed scenario, and the grid belief of the variant a
    randomised scenario's episode drew (on the env's cells, as the sonar's wide swath needs)."""
    for scenario, device in (("ionian", "sonar"), ("ionian", "rov"), ("ionian_random", "sonar")):
        env = SubSearchVectorEnv(3, scenario, device=device, **FAST)
        policy = make_policy("planner", env)
        obs, _ = env.reset(seed=11)
        state, starts = None, np.ones(3, dtype=bool)
        for _ in range(25):
            actions, state = policy.predict(obs, state=state, episode_start=starts)
            obs, _, terminated, truncated, _ = env.step(actions)
            starts = terminated | truncated
        # the planner updates its belief for a step at the next predict
        policy.predict(obs, state=state, episode_start=starts)
        mine = rasterise(policy._belief)
        s = env.engine.state
        running = ~starts
        assert running.any()
        np.testing.assert_allclose(
            mine[running], (s.raster / s.mass[:, None, None])[running], rtol=0, atol=1e-12
        )


def test_drives_every_env_form_and_is_deterministic() -> None:
    wrapped = gym.make("SubSearch-v0", device="auv", **FAST)
    obs, _ = wrapped.reset(seed=0)
    action, _ = make_policy("planner", wrapped).predict(obs)
    assert action.shape == (2,)
    sb3 = SubSearchVecEnvSB3(num_envs=4, device="auv", **FAST)
    vector = SubSearchVectorEnv(4, device="auv", **FAST)
    seeds = list(range(4))
    on_sb3 = run_episodes(sb3, make_policy("planner", sb3), seeds)
    on_vector = run_episodes(vector, make_policy("planner", vector), seeds)
    again = run_episodes(vector, make_policy("planner", vector), seeds)
    np.testing.assert_array_equal(on_vector.time_s, again.time_s)
    np.testing.assert_array_equal(on_vector.time_s, on_sb3.time_s)
    assert on_vector.found.all()


def test_a_restart_without_episode_start_is_seen() -> None:
    """A vector env restarts an ended episode on the next step (next-step autoreset): the
    planner sees the clock go back and starts its belief afresh."""
    env = SubSearchVectorEnv(2, device="sonar", **FAST)
    policy = make_policy("planner", env)
    obs, _ = env.reset(seed=1)
    state = None
    for _ in range(400):  # never telling it an episode started
        actions, state = policy.predict(obs, state=state)
        obs, _, terminated, truncated, _ = env.step(actions)
        if (terminated | truncated).any():
            break
    else:
        pytest.fail("no episode ended")
    actions, state = policy.predict(obs, state=state)
    obs, *_ = env.step(actions)  # the restart
    _, state = policy.predict(obs, state=state)
    assert state[terminated | truncated, 0].min() == 1.0  # its first decision again


def test_beats_greedy_on_a_small_case() -> None:
    """A deep-tow sonar turns slowly: greedy's single-cell aims cost it turns; the plan's legs
    fly them. Paired over the same episodes."""
    env = SubSearchVectorEnv(16, device="sonar", **FAST)
    seeds = list(range(16))
    greedy = _run_episodes_h(env, "greedy", seeds)
    planner = _run_episodes_h(env, "planner", seeds)
    assert planner.mean() < greedy.mean()
