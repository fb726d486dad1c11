"""SubSearch-v0, its vector env and the SB3 adapter: API checks, determinism, equivalence."""

from __future__ import annotations

import pickle
import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import subsearch_env  # noqa: F401 - registers the envs
from subsearch_env import ConfigError
from subsearch_env.envs import SubSearchEnv, SubSearchVecEnvSB3, SubSearchVectorEnv
from subsearch_env.envs.types import Clock, EnvState
from subsearch_env.search.belief import ParticleBelief, rasterise

FAST = {"cloud_particles": 2000}


def test_gymnasium_check_env_with_warnings_as_errors() -> None:
    for action_type in ("continuous", "discrete"):
        env = SubSearchEnv(action_type=action_type, **FAST)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            check_env(env, skip_render_check=True)


def test_sb3_check_env() -> None:
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    sb3_check_env(SubSearchEnv(**FAST), warn=True)


def test_registered_ids_work_with_and_without_import() -> None:
    env = gym.make("SubSearch-v0", scenario="ionian", device="rov", **FAST)
    assert env.observation_space.shape == env.unwrapped.observation_space.shape
    env = gym.make("subsearch_env:SubSearchDiscrete-v0", **FAST)
    assert env.action_space == gym.spaces.Discrete(9)
    vec = gym.make_vec("SubSearch-v0", num_envs=3, vectorization_mode="vector_entry_point", **FAST)
    assert isinstance(vec.unwrapped, SubSearchVectorEnv)


def _rollout(env: gym.Env, seed: int, steps: int) -> list:
    rng = np.random.default_rng(123)
    obs, _ = env.reset(seed=seed)
    out = [obs]
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(rng.uniform(-1, 1, 2))
        out.append((obs, reward, terminated, truncated, info["probability_of_success"]))
        if terminated or truncated:
            obs, _ = env.reset()
    return out


def test_seeded_determinism() -> None:
    a = _rollout(SubSearchEnv(**FAST), 5, 200)
    b = _rollout(SubSearchEnv(**FAST), 5, 200)
    for x, y in zip(a, b):
        np.testing.assert_equal(x, y)


def test_a_pickled_env_goes_on_exactly_as_the_original() -> None:
    env = SubSearchEnv(**FAST)
    env.reset(seed=4)
    for _ in range(3):
        env.step(np.array([1.0, 0.5]))
    twin = pickle.loads(pickle.dumps(env))
    for _ in range(20):
        a, b = env.step(np.array([0.3, 1.0])), twin.step(np.array([0.3, 1.0]))
        np.testing.assert_equal(a[:4], b[:4])
        if a[2] or a[3]:
            break


def test_vector_env_equals_single_envs() -> None:
    n, steps = 4, 60
    vec = SubSearchVectorEnv(num_envs=n, decision_interval_s=600.0, **FAST)
    singles = [SubSearchEnv(decision_interval_s=600.0, **FAST) for _ in range(n)]
    vobs, _ = vec.reset(seed=10)
    sobs = [env.reset(seed=10 + i)[0] for i, env in enumerate(singles)]
    np.testing.assert_array_equal(vobs, np.stack(sobs))
    rng = np.random.default_rng(0)
    pending = [False] * n  # NEXT_STEP autoreset: the step after an end resets
    for _ in range(steps):
        actions = rng.uniform(-1, 1, (n, 2))
        vobs, vrew, vterm, vtrunc, _ = vec.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:
                obs, _ = env.reset()
                reward, terminated, truncated = 0.0, False, False
            else:
                obs, reward, terminated, truncated, _ = env.step(actions[i])
            pending[i] = terminated or truncated
            np.testing.assert_allclose(vobs[i], obs, rtol=0, atol=0)
            assert vrew[i] == pytest.approx(reward, abs=0)
            assert (vterm[i], vtrunc[i]) == (terminated, truncated)


def test_a_vector_step_returns_arrays_the_next_steps_leave_alone() -> None:
    # The step hands out copies of the engine's buffers, with episodes restarting or not.
    vec = SubSearchVectorEnv(num_envs=3, decision_interval_s=3600.0, **FAST)
    vec.reset(seed=0)
    rng = np.random.default_rng(0)
    returned, snapshots, restarted = [], [], False
    for _ in range(40):
        out = vec.step(rng.uniform(-1, 1, (3, 2)))[:4]
        restarted |= bool(len(returned) and (returned[-1][2] | returned[-1][3]).any())
        returned.append(out)
        snapshots.append([a.copy() for a in out])
    assert restarted
    for out, snapshot in zip(returned, snapshots):
        for a, b in zip(out, snapshot):
            np.testing.assert_array_equal(a, b)


def test_forked_workers_of_an_async_vector_env_run_after_a_parallel_parent() -> None:
    # numba's OpenMP layer kills a forked child that runs a parallel kernel once its parent
    # has (Gymnasium's AsyncVectorEnv forks on Linux): a single env's kernels are serial.
    parent = SubSearchVectorEnv(num_envs=2, **FAST)
    parent.reset(seed=0)
    parent.step(parent.action_space.sample())  # the parent's parallel step
    envs = gym.vector.AsyncVectorEnv([lambda: gym.make("SubSearch-v0", **FAST)] * 2, context="fork")
    try:
        envs.reset(seed=0)
        for _ in range(3):
            envs.step(envs.action_space.sample())
    finally:
        envs.close()


def test_random_policy_many_episodes_stay_finite() -> None:
    env = SubSearchEnv(decision_interval_s=900.0, **FAST)
    env.reset(seed=0)
    episodes, found = 0, 0
    for _ in range(3000):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert np.all(np.isfinite(obs)) and np.isfinite(reward)
        assert env.observation_space.contains(obs)
        assert 0.0 <= info["probability_of_success"] <= 1.0
        if terminated or truncated:
            episodes += 1
            found += terminated
            env.reset()
    assert episodes > 5


def test_detection_ends_the_episode_and_rewards_are_time_plus_cost() -> None:
    env = SubSearchEnv(decision_interval_s=300.0, **FAST)
    obs, info = env.reset(seed=3)
    target = env.engine.state.targets[0, 0].copy()
    total = 0.0
    for _ in range(400):  # steer straight at the (peeked) target, then circle over it
        here = env.engine.state.device[0, 0, :2]
        heading = target - here
        action = heading / max(np.linalg.norm(heading), 1e-9)
        obs, reward, terminated, truncated, info = env.step(action)
        total += reward
        assert reward == pytest.approx(info["reward_time"] + info["reward_cost"])
        if terminated or truncated:
            break
    assert terminated and info["found"]
    hours = info["elapsed_s"] / 3600.0
    weight = env.config.reward.cost_weight_per_kusd
    assert total == pytest.approx(-hours - weight * info["cost_usd"] / 1000.0, rel=1e-9)


def test_an_episode_starts_at_the_host_ship_and_its_first_step_bills_the_deployment() -> None:
    # The clock starts when the device is on station; the launch and descent before it are
    # search time too, billed with the first decision.
    env = SubSearchEnv(**FAST)
    _, info = env.reset(seed=0)
    engine = env.engine
    deployment_s = engine.deployment_s[0]
    assert deployment_s > 0.0
    np.testing.assert_array_equal(engine.state.device[0], 0.0)  # at the ship, at rest
    assert info["elapsed_s"] == deployment_s
    assert info["probability_of_success"] == info["cost_usd"] == info["area_swept_m2"] == 0.0
    _, reward, *_, info = env.step(np.zeros(2, dtype=np.float32))  # hold: no look, no find
    billed_h = (deployment_s + env.config.decision_interval_s) / 3600.0
    cost_usd = engine.device_specs[0].hourly_cost_usd * billed_h
    assert info["elapsed_s"] == pytest.approx(3600.0 * billed_h)
    assert info["reward_time"] == pytest.approx(-billed_h)
    assert info["cost_usd"] == pytest.approx(cost_usd)
    weight = env.config.reward.cost_weight_per_kusd
    assert reward == pytest.approx(-billed_h - weight * cost_usd / 1000.0)


def test_potential_based_shaping_sums_to_its_telescope() -> None:
    env = SubSearchEnv(reward={"shaping_scale": 10.0, "shaping_gamma": 1.0}, **FAST)
    env.reset(seed=1)
    shaping, pos = 0.0, 0.0
    for _ in range(50):
        _, _, terminated, truncated, info = env.step(np.array([0.0, 1.0]))
        shaping += info["reward_shaping"]
        pos = info["probability_of_success"]
        if terminated or truncated:
            break
    expected = -0.0 if terminated else 10.0 * pos  # gamma = 1: Phi(last) - Phi(first = 0)
    assert shaping == pytest.approx(expected, abs=1e-9)


def test_sb3_adapter_autoresets_with_terminal_observation() -> None:
    vec = SubSearchVecEnvSB3(num_envs=3, seed=0, decision_interval_s=3600.0, **FAST)
    obs = vec.reset()
    assert obs.shape == (3, vec.observation_space.shape[0])
    for _ in range(40):
        obs, rewards, dones, infos = vec.step(np.zeros((3, 2)))
        for done, info in zip(dones, infos):
            if done:
                assert "terminal_observation" in info and "TimeLimit.truncated" in info
                return
    pytest.fail("no episode ended")


def test_the_sb3_adapter_infos_are_the_engine_info_of_each_episode() -> None:
    vec = SubSearchVecEnvSB3(num_envs=3, seed=0, **FAST)
    vec.reset()
    vec.engine.state.device[:, 0, :2] = vec.engine.cloud_xy[:3]  # searching: every figure moves
    for _ in range(30):
        _, _, dones, infos = vec.step(np.random.default_rng(0).uniform(-1, 1, (3, 2)))
        if dones.any():
            continue
        columns = vec.engine.info()
        for e, info in enumerate(infos):
            expected = {k: v[e].item() for k, v in columns.items() if k != "found_at_s"}
            expected["found_at_s"] = tuple(columns["found_at_s"][e].tolist())
            assert info == expected
            assert [type(v) for v in info.values()] == [type(v) for v in expected.values()]


def test_particle_belief_runs_the_same_api() -> None:
    env = SubSearchEnv(belief={"kind": "particles"}, **FAST)
    obs, _ = env.reset(seed=0)
    for _ in range(20):
        obs, reward, *_ = env.step(np.array([1.0, 1.0]))
    assert env.observation_space.contains(obs) and np.isfinite(reward)


def test_the_particle_raster_the_step_keeps_is_the_belief_summed_again() -> None:
    env = SubSearchEnv(belief={"kind": "particles"}, **FAST)
    env.reset(seed=3)
    engine = env.unwrapped.engine
    engine.state.device[0, 0, :2] = engine.cloud_xy[0]  # search, not transit
    engine.state.clock[0, Clock.ELAPSED_S] = engine.start_s + 1.0
    rng = np.random.default_rng(0)
    for _ in range(60):
        _, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 2))
        if terminated or truncated:
            break
    s, q = engine.state, engine.params
    assert s.mass[0] < 1.0  # it did look at the cloud
    belief = ParticleBelief(
        engine.grid, engine.kernel_params.index_split, q.points[0], q.index_start[0],
        q.prior_particles[0], s.particle_weights, s.mass,
    )  # fmt: skip
    np.testing.assert_allclose(s.raster[0] / s.mass[0], rasterise(belief)[0], atol=1e-12)


@pytest.mark.parametrize("devices", [("rov",), ("rov", "auv")])
def test_a_straight_run_looked_at_once_leaves_the_belief_of_a_look_per_leg(devices) -> None:
    # The step takes a particle belief's straight run of legs as one look; one leg a step
    # looks leg by leg. Both must leave the same weights and, to rounding, the same POS.
    from subsearch_env.envs.multi_env import make_engine
    from subsearch_env.envs.search_env import make_config

    rng = np.random.default_rng(2)
    commands = rng.uniform(-1.0, 1.0, (60, len(devices), 2))
    commands[::3] = commands[1::3]  # straight runs across decisions too
    results = []
    for interval_s, sub_steps, repeats in ((120.0, 4, 1), (30.0, 1, 4)):
        config = make_config(decision_interval_s=interval_s, sub_steps=sub_steps,
                             belief={"kind": "particles"}, **FAST)  # fmt: skip
        engine = make_engine("ionian", config, 1, devices, 1)
        engine.reset(np.ones(1, dtype=bool), np.random.default_rng(0))
        s = engine.state
        s.targets[:] = 1e6  # never found: both runs take every leg
        s.device[0, :, :2] = engine.cloud_xy[0]
        s.clock[0, Clock.ELAPSED_S] = engine.deployment_s.max()
        for command in commands:
            for _ in range(repeats):
                engine.advance(command[None])
        assert s.mass[0] < 0.9  # it searched the cloud
        results.append((s.particle_weights.copy(), s.clock[0, Clock.POS], s.device.copy()))
    (w_run, pos_run, device_run), (w_leg, pos_leg, device_leg) = results
    np.testing.assert_array_equal(device_run, device_leg)
    np.testing.assert_array_equal(w_run, w_leg)
    assert pos_run == pytest.approx(pos_leg, rel=1e-12)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"device": "submarine"}, "submarine"),
        ({"device": "uav"}, "surfaced"),
        ({"decision_interval_s": 0.0}, "decision_interval_s = 0.0: must be > 0"),
        ({"colour": "red"}, "colour: unknown key"),
        ({"scenario": "atlantis"}, "unknown"),
        ({"render_mode": "ascii"}, "render_mode"),
    ],
)
def test_bad_constructor_arguments(kwargs: dict, message: str) -> None:
    with pytest.raises((ConfigError, ValueError), match=message):
        SubSearchEnv(**{**FAST, **kwargs})


def test_step_before_reset_after_end_and_bad_actions() -> None:
    env = SubSearchEnv(decision_interval_s=3600.0, **FAST)
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(2))
    env.reset(seed=0)
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    for _ in range(1000):
        _, _, terminated, truncated, _ = env.step(np.array([5.0, -7.0]))  # clipped, fine
        if terminated or truncated:
            break
    with pytest.raises(RuntimeError, match="after the episode ended"):
        env.step(np.zeros(2))
    discrete = SubSearchEnv(action_type="discrete", **FAST)
    discrete.reset(seed=0)
    with pytest.raises(ValueError, match=r"\[0, 8\]"):
        discrete.step(9)


def test_rgb_render_and_episode_animation(tmp_path) -> None:
    from PIL import Image

    from subsearch_env.envs.viewer import save_animation

    env = SubSearchEnv(render_mode="rgb_array", render_target=True, **FAST)
    env.reset(seed=0)
    frames = []
    for heading in ([1.0, 0.0], [0.0, 1.0], [-1.0, 0.0]):
        env.step(np.array(heading))
        frames.append(env.render())
    frame = frames[0]
    assert frame.ndim == 3 and frame.shape[2] == 3 and frame.dtype == np.uint8
    assert frame.std() > 0
    path = save_animation(frames, tmp_path / "episode.gif", fps=5)
    with Image.open(path) as gif:
        assert gif.n_frames >= 2


def test_randomised_scenario_draws_a_variant_per_episode() -> None:
    from subsearch_env import load_scenario
    from subsearch_env.scenario import RandomisationConfig, Uniform

    ionian = load_scenario("ionian")
    randomised = ionian.replace(
        randomisation=RandomisationConfig(
            variants=3,
            current_toward_deg=Uniform(low=90.0, high=220.0),
            wind_speed_10m_mps=Uniform(low=3.0, high=12.0),
        )
    )
    env = SubSearchEnv(scenario=randomised, **FAST)
    engine = env.engine
    assert len(engine.clouds) == 3 and engine.priors.shape[0] == 3
    seen = set()
    for seed in range(12):
        env.reset(seed=seed)
        v = int(engine.state.scene[0])
        seen.add(v)
        np.testing.assert_array_equal(engine.state.raster[0], engine.priors[v])
        assert np.isclose(engine.priors[v].sum(), 1.0)
    assert len(seen) > 1  # episodes differ in their sea
    with pytest.raises(ConfigError, match="randomisation.current_speed_mps"):
        ionian.replace(randomisation=RandomisationConfig(current_speed_mps=Uniform(low=-1, high=1)))
    with pytest.raises(ConfigError, match="low must be <= high"):
        Uniform(low=2.0, high=1.0)


@pytest.mark.parametrize("belief", ["particles", "grid"])
def test_a_reset_puts_back_every_buffer_a_search_changed(belief) -> None:
    # The compiled reset: episodes reset after a search equal those of an engine that never
    # stepped, buffer for buffer; the episode not reset keeps its state.
    from subsearch_env.envs.engine import SearchEngine
    from subsearch_env.envs.search_env import make_config

    config = make_config(belief={"kind": belief}, **FAST)
    used, fresh = (SearchEngine("ionian", config, n_episodes=3) for _ in range(2))

    def rngs() -> list[np.random.Generator]:
        return [np.random.default_rng(seed) for seed in range(3)]

    used.reset(np.ones(3, dtype=bool), rngs())
    used.state.device[:, 0, :2] = used.cloud_xy[:3]  # searching: the belief changes
    rng = np.random.default_rng(0)
    for _ in range(30):
        used.advance(rng.uniform(-1, 1, (3, 1, 2)))
    kept = used.state._replace(**{k: v.copy() for k, v in used.state._asdict().items()})
    mask = np.array([True, False, True])
    obs = used.reset(mask, rngs())
    np.testing.assert_array_equal(obs[mask], fresh.reset(np.ones(3, dtype=bool), rngs())[mask])
    weights = "particle_weights" if belief == "particles" else "raster"
    assert not np.array_equal(  # it had searched
        getattr(kept, weights)[1], getattr(fresh.state, weights)[1]
    )
    outputs = {"commands", "reward", "reward_parts", "terminated", "truncated"}
    for name, a, b, before in zip(EnvState._fields, used.state, fresh.state, kept, strict=True):
        if name in outputs:
            continue  # the step's own inputs and outputs
        np.testing.assert_array_equal(a[mask], b[mask], err_msg=name)
        np.testing.assert_array_equal(a[1], before[1], err_msg=name)


@pytest.mark.parametrize("belief", ["particles", "grid"])
def test_each_observation_equals_a_full_fill_of_the_state_the_step_leaves(belief) -> None:
    # The step keeps the coarse map of a belief it did not change rather than writing it again.
    from subsearch_env.envs.core import observe_rows

    env = SubSearchEnv(belief={"kind": belief}, **FAST)
    engine = env.unwrapped.engine
    rng = np.random.default_rng(1)
    fill = np.zeros_like(engine.state.obs)
    for episode in range(2):
        env.reset(seed=episode)
        for k in range(80):
            if k == 40:  # from transit, where the belief stays as it is, to searching
                engine.state.device[0, 0, :2] = engine.cloud_xy[0]
            obs, _, terminated, truncated, _ = env.step(rng.uniform(-1, 1, 2))
            s = engine.state
            observe_rows(s._replace(obs=fill), engine.params, engine.kernel_params, np.arange(1))
            np.testing.assert_array_equal(obs, fill[0, 0])
            if terminated or truncated:
                break
    assert engine.state.mass[0] < 1.0  # some steps did change the belief


def test_the_step_buffer_table_refuses_arrays_the_step_cannot_view() -> None:
    from subsearch_env.envs.core import buffer_table

    engine = SubSearchEnv(**FAST).engine
    state, params = engine.state, engine.params
    buffer_table(state, params)
    with pytest.raises(ValueError, match="buffer device: must be a C-contiguous 3-d float64"):
        buffer_table(state._replace(device=state.device.astype(np.float32)), params)
    strided = np.zeros((1, 10))[:, ::2]
    with pytest.raises(ValueError, match="buffer clock: must be a C-contiguous 2-d float64"):
        buffer_table(state._replace(clock=strided), params)
    with pytest.raises(ValueError, match="buffer agent: must be a C-contiguous 3-d float64"):
        buffer_table(state, params._replace(agent=params.agent[0]))


def test_the_step_views_each_buffer_as_the_array_the_engine_holds() -> None:
    # run_batch and run_one see the engine's arrays through views written out from the
    # declarations: each must have its declared type and the array's own shape and memory.
    import numba

    from subsearch_env.envs.core import views
    from subsearch_env.envs.types import EnvParams, array_specs

    view = numba.njit(lambda table: views(table))
    engine = SubSearchVecEnvSB3(2, **FAST).engine
    state_views, params_views = view(engine._table)
    for table, viewed, held in ((EnvState, state_views, engine.state),
                                (EnvParams, params_views, engine.params)):  # fmt: skip
        for (name, spec), v, array in zip(array_specs(table).items(), viewed, held, strict=True):
            assert (v.dtype, v.ndim, v.shape) == (spec.dtype, spec.ndim, array.shape), name
            assert v.ctypes.data == array.ctypes.data, name


def test_an_engine_pickles_and_steps_on_as_the_original() -> None:
    engine = SubSearchVecEnvSB3(2, **FAST).engine
    engine.reset(np.ones(2, dtype=bool), np.random.default_rng(0))
    copy = pickle.loads(pickle.dumps(engine))
    commands = np.random.default_rng(1).uniform(-1, 1, (20, 2, 1, 2))
    for command in commands:
        engine.advance(command)
        copy.advance(command)
    for name, a, b in zip(EnvState._fields, engine.state, copy.state, strict=True):
        np.testing.assert_array_equal(a, b, err_msg=name)
