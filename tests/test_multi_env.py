"""multi_search_v0: PettingZoo checks, SubSearch-v0 equivalence, agents leaving, several targets,
the SB3 VecEnv over episodes x agents, shared-policy PPO, fleet baselines and bad input."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import torch
from pettingzoo.test import api_test, parallel_api_test, parallel_seed_test

from agents.runner import run_episodes
from baselines.circular import search_circle
from baselines.multi import MULTI_BASELINES, make_team
from subsearch_env import ConfigError, multi_search_v0
from subsearch_env.config import from_mapping, load_yaml
from subsearch_env.envs import SubSearchEnv
from subsearch_env.envs.core import fill_coarse, observe_rows
from subsearch_env.envs.multi_env import MultiSearchEnv
from subsearch_env.envs.sb3 import MultiSearchVecEnvSB3
from subsearch_env.envs.types import Agent, Device

FAST = {"cloud_particles": 2000}
QUICK = {**FAST, "decision_interval_s": 900.0}  # whole episodes in a few hundred steps
PPO_CONFIG = Path(__file__).resolve().parents[1] / "configs" / "ppo_multi.yaml"


def _steer(env: MultiSearchEnv, targets: np.ndarray) -> dict[str, np.ndarray]:
    """Every live device heads for its nearest target not yet found (peeking at the truth)."""
    state = env.engine.state
    actions = {}
    for agent in env.agents:
        here = state.device[0, env.possible_agents.index(agent), :2]
        left = targets[~state.found[0]]
        aim = left[np.argmin(np.linalg.norm(left - here, axis=1))] - here
        actions[agent] = aim / max(np.linalg.norm(aim), 1e-9)
    return actions


@pytest.mark.parametrize("action_type", ["continuous", "discrete"])
def test_pettingzoo_api_and_seed_tests(action_type: str) -> None:
    kwargs = {**QUICK, "action_type": action_type}
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(multi_search_v0.parallel_env(**kwargs), num_cycles=1000)
        parallel_seed_test(lambda: multi_search_v0.parallel_env(**kwargs))
        api_test(multi_search_v0.env(**kwargs), num_cycles=200)
    assert multi_search_v0.raw_env is MultiSearchEnv


def test_several_targets_pass_the_api_tests_too() -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        parallel_api_test(multi_search_v0.parallel_env(n_targets=3, **QUICK), num_cycles=300)
        api_test(multi_search_v0.env(n_targets=3, **QUICK), num_cycles=100)


def test_one_device_is_subsearch_v0_with_the_same_seed() -> None:
    multi = multi_search_v0.parallel_env(devices=["auv"], **QUICK)
    single = SubSearchEnv(device="auv", **QUICK)
    rng = np.random.default_rng(7)
    steps = 0
    for seed in (3, 4, 5):  # a find at once, a find after a day, the AUV spent
        obs, info = multi.reset(seed=seed)
        obs_1, info_1 = single.reset(seed=seed)
        np.testing.assert_array_equal(obs["auv_0"], obs_1)
        while multi.agents:
            action = rng.uniform(-1, 1, 2).astype(np.float32)
            obs, rewards, terms, truncs, infos = multi.step({"auv_0": action})
            obs_1, reward_1, term_1, trunc_1, info_1 = single.step(action)
            np.testing.assert_array_equal(obs["auv_0"], obs_1)
            assert (rewards["auv_0"], terms["auv_0"], truncs["auv_0"]) == (
                reward_1,
                term_1,
                trunc_1,
            )
            assert {k: infos["auv_0"][k] for k in info_1} == info_1
            steps += 1
        assert term_1 or trunc_1
    assert steps > 200


def test_spent_devices_leave_and_team_rewards_are_shared() -> None:
    env = multi_search_v0.parallel_env(**QUICK)  # rov 12 h, auv and sonar 48 h endurance
    env.reset(seed=11)
    env.engine.state.targets[0] = -1e5  # behind the ship: nobody finds it, all are spent
    leaves_at = dict(zip(env.possible_agents, env.engine.params.agent[0, :, Agent.LEAVES_AT_S]))
    left: dict[str, float] = {}
    total, cost_weight = 0.0, env.config.reward.cost_weight_per_kusd
    while env.agents:
        acting = list(env.agents)
        obs, rewards, terms, truncs, infos = env.step(dict.fromkeys(acting, np.ones(2)))
        assert set(obs) == set(rewards) == set(truncs) == set(infos) == set(acting)
        assert len(set(rewards.values())) == 1  # one team reward, given to every live agent
        info = infos[acting[0]]
        total += rewards[acting[0]]
        assert rewards[acting[0]] == pytest.approx(info["reward_time"] + info["reward_cost"])
        for agent in acting:
            assert infos[agent]["device"] == agent.rsplit("_", 1)[0]
            if truncs[agent]:
                left[agent] = info["elapsed_s"]
                assert agent not in env.agents
        assert not any(terms.values())
    assert left["rov_0"] == pytest.approx(leaves_at["rov_0"], abs=env.config.decision_interval_s)
    assert left["rov_0"] < left["auv_1"] <= left["sonar_2"]
    hours = info["elapsed_s"] / 3600.0  # from the loss's search start, deployment billed
    assert total == pytest.approx(-hours - cost_weight * info["cost_usd"] / 1000.0, rel=1e-9)
    with pytest.raises(RuntimeError, match="call reset"):
        env.step({})


def test_one_belief_fuses_every_devices_looks() -> None:
    """Looks are independent: the team's probability of success is at least each device's alone
    on the same track, since the unfound mass is sum_i p_i prod_looks (1 - POD)."""
    team = multi_search_v0.parallel_env(devices=["rov", "rov"], **FAST)
    alone = [multi_search_v0.parallel_env(devices=["rov"], **FAST) for _ in range(2)]
    for env in (team, *alone):
        env.reset(seed=2)
        env.engine.state.targets[0] = -1e5
    headings = (np.array([0.6, 0.8]), np.array([0.2, 1.0]))
    for _ in range(120):
        _, _, _, _, infos = team.step(dict(zip(team.agents, headings)))
        solo = [env.step({"rov_0": h})[4]["rov_0"] for env, h in zip(alone, headings)]
    pos = infos["rov_0"]["probability_of_success"]
    singles = [info["probability_of_success"] for info in solo]
    assert min(singles) > 0.0
    assert pos >= max(singles) - 1e-12
    assert pos > max(singles)  # the two swept different water


def test_each_device_observes_the_team_map_and_its_own_window() -> None:
    """The observation's maps against the raster read directly, for windows inside, across and
    beyond the grid's edges: the coarse map is each block's mass over the largest, the same for
    every device; the window each cell's mass scaled to a block's, clipped at 1, zero off the
    grid."""
    env = multi_search_v0.parallel_env(devices=("rov", "auv", "sonar", "rov"), **FAST)
    env.reset(seed=0)
    engine, s = env.engine, env.engine.state
    grid, q, layout = engine.grid, engine.params, engine.layout
    n_c, w, cell = layout.coarse_cells, layout.window_cells, grid.cell_m
    # a raster with mass everywhere, so that windows at the edges mix cells and zeros
    s.raster[0] = np.random.default_rng(0).random(grid.shape)
    fill_coarse(s.raster, q.block_x, q.block_y, 0, 0, grid.n_x - 1, 0, grid.n_y - 1, s.coarse)
    cells = np.array(
        [  # each device's cell (i, j)
            (grid.n_x // 2, grid.n_y // 2),  # inside
            (1, grid.n_y - 3),  # across two edges
            (-4, grid.n_y // 2),  # straddling the first row
            (-40, -40),  # far off the grid
        ]
    )
    s.device[0, :, Device.X_M] = grid.origin_x_m + (cells[:, 0] + 0.5) * cell
    s.device[0, :, Device.Y_M] = grid.origin_y_m + (cells[:, 1] + 0.5) * cell
    observe_rows(s, q, engine.kernel_params, np.arange(engine.n_episodes))

    top = s.coarse[0].max()
    cell_scale = grid.n_x * grid.n_y / (n_c * n_c) / top
    pad = 64  # cells of zeros around the grid: more than any window here reaches past it
    padded = np.zeros((grid.n_x + 2 * pad, grid.n_y + 2 * pad))
    padded[pad:-pad, pad:-pad] = np.minimum(s.raster[0] * cell_scale, 1.0)
    for a, (i, j) in enumerate(cells):
        row = s.obs[0, a]
        np.testing.assert_allclose(row[layout.coarse], (s.coarse[0] / top).ravel(), rtol=1e-6)
        i0, j0 = i - w // 2 + pad, j - w // 2 + pad
        window = padded[i0 : i0 + w, j0 : j0 + w]
        np.testing.assert_allclose(row[layout.window], window.ravel(), rtol=1e-6)
    windows = s.obs[0, :, layout.window]
    assert (windows[:3] > 0).any(axis=1).all() and (windows[1:3] == 0).any(axis=1).all()
    assert (windows[3] == 0).all() and (windows == 1.0).any()  # clipped somewhere


def test_several_targets_end_the_episode_only_when_all_are_found() -> None:
    # one ROV (a 110-m swath) and hulls 300 m apart: one find at a time
    env = multi_search_v0.parallel_env(
        devices=["rov"], n_targets=2, convoy={"spacing_m": 300.0}, decision_interval_s=300.0,
        **FAST,
    )  # fmt: skip
    env.reset(seed=5)
    targets = env.engine.state.targets[0].copy()
    assert not np.allclose(targets[0], targets[1])
    found_counts = []
    for _ in range(2000):
        obs, rewards, terms, truncs, infos = env.step(_steer(env, targets))
        found_counts.append(infos[next(iter(infos))]["targets_found"])
        if not env.agents:
            break
    info = infos[next(iter(infos))]
    assert all(terms.values()) and info["found"] and info["targets_found"] == 2
    assert 1 in found_counts  # the first find did not end it
    assert all(np.isfinite(info["found_at_s"])) and max(info["found_at_s"]) <= info["elapsed_s"]


def test_several_targets_are_one_joint_sample_of_the_convoy_cloud() -> None:
    env = multi_search_v0.parallel_env(n_targets=3, **FAST)
    joint = env.engine.joint[0]  # (S, 3, 2), drawn whole
    for seed in range(5):
        env.reset(seed=seed)
        drawn = env.engine.state.targets[0]
        assert np.any(np.all(np.isclose(joint, drawn), axis=(1, 2)))
    assert env.engine.cloud_xy.shape == (joint.shape[0] * 3, 2)  # the prior: the pooled cloud
    prior = env.engine.params.prior_cells[0]
    assert prior.sum() == pytest.approx(1.0)
    off = multi_search_v0.parallel_env(n_targets=3, convoy={"interaction": False}, **FAST)
    assert not np.array_equal(off.engine.joint[0], joint)


def test_render_draws_every_device() -> None:
    env = multi_search_v0.parallel_env(render_mode="rgb_array", render_target=True, **QUICK)
    env.reset(seed=0)
    for _ in range(5):
        env.step({a: np.array([0.7, 0.7]) for a in env.agents})
    assert np.stack(env._tracks, axis=1).shape == (3, 6, 2)  # every device's track so far
    image = env.render()
    assert image.ndim == 3 and image.shape[2] == 3 and image.dtype == np.uint8
    env.close()


@pytest.mark.parametrize(
    ("action_type", "hold", "east"),
    [("continuous", np.zeros(2), np.array([0.0, 1.0])), ("discrete", 8, 2)],
)
def test_the_live_devices_act_once_one_is_spent(action_type: str, hold: Any, east: Any) -> None:
    env = multi_search_v0.parallel_env(devices=["rov", "auv"], action_type=action_type, **QUICK)
    env.reset(seed=0)
    env.engine.state.targets[0] = -1e5  # nobody finds it
    while "rov_0" in env.agents:
        env.step(dict.fromkeys(env.agents, hold))
    device = env.engine.state.device[0]
    rov_before, auv_before = device[0].copy(), device[1].copy()
    with pytest.raises(ValueError, match="action of auv_1"):
        env.step({"auv_1": np.array([True, False]) if action_type == "continuous" else True})
    env.step({"auv_1": east})
    assert np.array_equal(device[0], rov_before)  # back aboard: it no longer moves
    moved = device[1, :2] - auv_before[:2]
    assert moved[1] > 0.0 and abs(moved[0]) < moved[1]  # the AUV turns and runs east


def test_bad_actions_fail_clearly() -> None:
    env = multi_search_v0.parallel_env(**QUICK)
    env.reset(seed=0)
    go = np.array([1.0, 0.0])
    with pytest.raises(ValueError, match=r"no action for \['sonar_2'\]"):
        env.step({"rov_0": go, "auv_1": go})
    with pytest.raises(ValueError, match=r"unknown agents: \['uav_9'\]"):
        env.step({"rov_0": go, "auv_1": go, "sonar_2": go, "uav_9": go})
    with pytest.raises(ValueError, match=r"action of auv_1: must have shape \(2,\)"):
        env.step({"rov_0": go, "auv_1": np.zeros(3), "sonar_2": go})
    with pytest.raises(ValueError, match="must be finite"):
        env.step({"rov_0": go, "auv_1": np.array([np.nan, 0.0]), "sonar_2": go})
    env.engine.state.targets[0] = -1e5
    while "rov_0" in env.agents:
        env.step(dict.fromkeys(env.agents, go))
    with pytest.raises(ValueError, match=r"not alive: \['rov_0'\]"):
        env.step(dict.fromkeys(["rov_0", *env.agents], go))
    with pytest.raises(ValueError, match=r"action of auv_1: must have shape \(2,\)"):
        env.step({"auv_1": np.zeros(3), "sonar_2": go})
    with pytest.raises(ValueError, match="action of auv_1: must be two numbers"):
        env.step({"auv_1": np.array([True, False]), "sonar_2": np.array([False, True])})
    fleet = multi_search_v0.parallel_env(action_type="discrete", **QUICK)
    fleet.reset(seed=0)
    with pytest.raises(ValueError, match=r"of types \['int64', 'uint64'\], which make no integer"):
        fleet.step({"rov_0": np.uint64(1), "auv_1": np.int64(2), "sonar_2": np.int64(3)})
    discrete = multi_search_v0.parallel_env(action_type="discrete", devices=["rov"], **QUICK)
    discrete.reset(seed=0)
    with pytest.raises(ValueError, match="action of rov_0: must be an integer"):
        discrete.step({"rov_0": 1.5})
    with pytest.raises(ValueError, match=r"must be in \[0, 8\]"):
        discrete.step({"rov_0": 9})


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"devices": []}, "devices: must name at least one device"),
        ({"devices": ["rov", "submarine"]}, "device 'submarine': unknown device"),
        ({"devices": "rov"}, "devices = 'rov': must be a list of device names"),
        ({"devices": ["rov", "uav"]}, "device = 'uav': sees only surfaced targets"),
        ({"device": "rov"}, "the multi-device env takes devices="),
        ({"n_targets": 0}, r"n_targets = 0: must be an integer in \[1, 64\]"),
        ({"n_targets": 65}, r"n_targets = 65: must be an integer in \[1, 64\]"),
        (
            {"n_targets": 64, "convoy": {"spacing_m": 1000.0}},
            "a convoy 1000 m apart reaches land or the edge",
        ),
        ({"n_targets": 2, "convoy": {"spacing": 5.0}}, "spacing: unknown key"),
        ({"render_mode": "ansi"}, "render_mode = 'ansi': must be one of"),
    ],
)
def test_bad_configuration_fails_clearly(kwargs: dict[str, Any], message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        multi_search_v0.parallel_env(**{**FAST, **kwargs})


def test_sb3_vec_env_is_episodes_by_agents_of_the_parallel_env() -> None:
    n, seed = 3, 20
    vec = MultiSearchVecEnvSB3(n, devices=["rov", "sonar"], seed=seed, **QUICK)
    assert vec.num_envs == n * 2
    envs = [multi_search_v0.parallel_env(devices=["rov", "sonar"], **QUICK) for _ in range(n)]
    first = [env.reset(seed=seed + e)[0] for e, env in enumerate(envs)]
    obs = vec.reset()
    np.testing.assert_array_equal(obs, np.stack([o[a] for o in first for a in o]))
    rng = np.random.default_rng(0)
    slot = {a: i for i, a in enumerate(envs[0].possible_agents)}
    for _ in range(80):  # past the ROV's endurance: its slot stays, the ParallelEnv drops it
        actions = rng.uniform(-1, 1, (n * 2, 2)).astype(np.float32)
        obs, rewards, dones, infos = vec.step(actions)
        for e, env in enumerate(envs):
            if not env.agents:
                continue  # ended, and reset in the VecEnv
            observations, team, _, _, _ = env.step(
                {a: actions[2 * e + slot[a]] for a in env.agents}
            )
            reward = next(iter(team.values()))
            assert rewards[2 * e] == rewards[2 * e + 1] == pytest.approx(reward, rel=1e-6)
            assert dones[2 * e] == dones[2 * e + 1] == (not env.agents)
            if env.agents:
                for agent, o in observations.items():
                    np.testing.assert_array_equal(obs[2 * e + slot[agent]], o)
            else:
                assert "terminal_observation" in infos[2 * e]
    assert any(len(env.agents) == 1 for env in envs)  # some ROV has left its episode


def test_shared_policy_ppo_trains_from_ppo_multi_yaml_and_is_evaluated_as_a_team() -> None:
    """A smoke test: SB3 PPO, one policy for every device, on the VecEnv over episodes x agents,
    from the shipped config shrunk to a few thousand decisions; then the team's metrics."""
    from agents.config import TrainConfig
    from agents.train import make_vec_env, new_model

    torch.set_num_threads(1)
    data = load_yaml(PPO_CONFIG)
    data["env"]["config"].update(FAST)
    data["ppo"].update(n_envs=8, n_steps=64, batch_size=256, n_epochs=2, total_timesteps=4608)
    train_config = from_mapping(TrainConfig, data)  # the shipped file, shrunk, is valid
    ppo, spec = train_config.ppo, train_config.env
    vec = make_vec_env(spec, ppo.n_envs, ppo.seed, ppo.actions)  # what `subsearch train` uses
    assert isinstance(vec.unwrapped, MultiSearchVecEnvSB3) and vec.num_envs == 8 * 3
    model = new_model(train_config, vec)
    before = [p.detach().clone() for p in model.policy.parameters()]
    model.learn(ppo.total_timesteps)
    assert model.num_timesteps >= ppo.total_timesteps
    after = list(model.policy.parameters())
    assert all(torch.isfinite(p).all() for p in after)
    assert any(not torch.equal(b, p) for b, p in zip(before, after))

    env = multi_search_v0.parallel_env(
        scenario=spec.scenario, devices=spec.devices, n_targets=spec.n_targets,
        convoy=spec.convoy, **{**spec.kwargs(), "decision_interval_s": 900.0},
    )  # fmt: skip
    outcomes = run_episodes(env, dict.fromkeys(env.possible_agents, model), seeds=range(2))
    assert outcomes.episode_return.shape == (2,) and np.all(outcomes.episode_return < 0.0)
    assert np.all(outcomes.first_find_s <= outcomes.all_found_s)


@pytest.mark.parametrize("name", sorted(MULTI_BASELINES))
@pytest.mark.parametrize("n_targets", [1, 2])
def test_fleet_baselines_find_the_targets(name: str, n_targets: int) -> None:
    env = multi_search_v0.parallel_env(n_targets=n_targets, **FAST)
    team = make_team(name, env)
    assert set(team) == set(env.possible_agents)
    outcomes = run_episodes(env, team, seeds=range(100, 104))
    found = np.isfinite(outcomes.all_found_s)
    assert found.mean() >= 0.75
    hours = np.linspace(0.0, 72.0, 145) * 3600.0
    p_all = outcomes.pt(hours)
    p_first = (outcomes.first_find_s[None, :] <= hours[:, None]).mean(axis=1)
    assert np.all(np.diff(p_all) >= 0.0) and np.all(p_all <= p_first)
    assert p_first[0] == 0.0 and p_all[-1] == pytest.approx(found.mean())
    assert np.median(outcomes.all_found_s[found]) / 3600.0 < 6.0


def test_fleet_baselines_split_the_pattern() -> None:
    env = multi_search_v0.parallel_env(**FAST)
    rings = [p.policy.path.waypoints for p in make_team("circular_rings", env).values()]
    centre, _ = search_circle(env.engine.cloud_xy)
    radii = [np.linalg.norm(w - centre, axis=1) for w in rings]
    # nested annuli: each device's rings lie outside the previous device's (by deployment)
    order = np.argsort(env.engine.deployment_s)
    for inner, outer in zip(order, order[1:]):
        assert radii[inner].max() <= radii[outer].min() + 1e-6
    strips = [p.policy.path.waypoints for p in make_team("parallel_sweep_strips", env).values()]
    leg = strips[0][1] - strips[0][0]
    minor = np.array([-leg[1], leg[0]]) / np.linalg.norm(leg)  # across the legs
    spans = sorted((float((w @ minor).min()), float((w @ minor).max())) for w in strips)
    for (_, hi), (lo, _) in zip(spans, spans[1:]):
        assert hi < lo  # side by side, not overlapping
    with pytest.raises(ConfigError, match="unknown fleet baseline"):
        make_team("spiral", env)


def test_each_fleet_observation_equals_a_full_fill_of_the_state_the_step_leaves() -> None:
    from subsearch_env.envs.core import observe_rows

    env = multi_search_v0.parallel_env(devices=("rov", "auv"), cloud_particles=2000)
    engine = env.engine
    rng = np.random.default_rng(2)
    fill = np.zeros_like(engine.state.obs)
    env.reset(seed=0)
    engine.state.device[0, 1, :2] = engine.cloud_xy[0]  # the AUV searches, the ROV transits
    for _ in range(60):
        obs, *_ = env.step({a: rng.uniform(-1, 1, 2) for a in env.agents})
        s = engine.state
        observe_rows(s._replace(obs=fill), engine.params, engine.kernel_params, np.arange(1))
        for agent, row in obs.items():
            np.testing.assert_array_equal(row, fill[0, env.possible_agents.index(agent)])
        if not env.agents:
            break
    assert engine.state.mass[0] < 1.0
