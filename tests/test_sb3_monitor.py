"""SB3's episode figures without a wrapper: the native VecEnv reports a finished episode in
``info["episode"]`` as Monitor/VecMonitor do, and the single env through SB3's own wrapping."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import subsearch_env  # noqa: F401 - registers the envs
from subsearch_env.envs import SubSearchVecEnvSB3

SHORT = {"cloud_particles": 2000, "life_support_h": 2.0}  # episodes of a few decisions


def test_finished_episodes_carry_monitors_r_l_t() -> None:
    env = SubSearchVecEnvSB3(2, **SHORT)
    env.reset()
    rng = np.random.default_rng(0)
    returns, lengths, seen = np.zeros(2), np.zeros(2, dtype=int), []
    for _ in range(200):
        _, rewards, dones, infos = env.step(rng.uniform(-1, 1, (2, 2)).astype(np.float32))
        returns += rewards
        lengths += 1
        for slot in range(2):
            if dones[slot]:
                episode = infos[slot]["episode"]
                assert set(episode) == {"r", "l", "t"} and episode["t"] >= 0.0
                assert episode["l"] == lengths[slot]
                assert episode["r"] == pytest.approx(returns[slot], rel=1e-9)
                seen.append(slot)
                returns[slot], lengths[slot] = 0.0, 0
            else:
                assert "episode" not in infos[slot]
        if len(seen) >= 4:
            break
    assert len(seen) >= 4


@pytest.mark.filterwarnings("ignore:.*is out of date")
@pytest.mark.parametrize("native", [True, False], ids=["SubSearchVecEnvSB3", "gym.make"])
def test_ppo_logs_ep_rew_mean_without_a_wrapper(tmp_path: Path, native: bool) -> None:
    from stable_baselines3 import PPO
    from stable_baselines3.common.logger import configure

    env = SubSearchVecEnvSB3(2, **SHORT) if native else gym.make("SubSearch-v0", **SHORT)
    model = PPO("MlpPolicy", env, n_steps=32, batch_size=32, n_epochs=1, seed=0,
                policy_kwargs={"net_arch": [8]})  # fmt: skip
    model.set_logger(configure(str(tmp_path), ["csv"]))
    model.learn(64)
    header = (tmp_path / "progress.csv").read_text().splitlines()[0].split(",")
    assert "rollout/ep_rew_mean" in header and "rollout/ep_len_mean" in header
    assert len(model.ep_info_buffer) > 0
