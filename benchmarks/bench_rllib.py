"""Training throughput: RLlib PPO with 1, 2, ... env runners beside SB3's PPO, one workload.

python benchmarks/bench_rllib.py [--runners 1,2] [--iterations 6] [--batch 4096]
                                 [--envs 8] [--pool-size 4] [--out FILE.json]

The workload is the generalist's (configs/rllib_generalist.yaml: the generator's train
scenes, SubSearch-v1's observation, cell actions, a 256x256 MLP) with the same PPO iteration
for every backend: ``--batch`` decisions, then 5 epochs in minibatches of 1024. SB3 steps
``--envs`` episodes in this process (:class:`~agents.scene_pool.PoolVecEnv`); RLlib spreads
the same ``--envs`` envs over its env runners (half a CPU each) and learns in the driver.
Each backend runs one iteration untimed (kernel loading, the scenes' drift, torch's warm-up),
then ``--iterations`` timed ones; the figure is env steps per second of training, sampling and
learning together. Everything runs in one process, one backend after the other, SB3 first and
again last: the ratios to SB3 hold on a machine whose speed varies, and the two SB3 figures
show how much it varied.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

from agents.config import EnvSection, PPOSection, RunSection, TrainConfig
from agents.rllib_config import RLlibTrainConfig, load_rllib_config
from subsearch_env.config import to_mapping


def _workload(pool_size: int) -> RLlibTrainConfig:
    config = load_rllib_config("configs/rllib_generalist.yaml")
    return config.replace(env=config.env.replace(pool_size=pool_size))


def sb3_steps_per_s(config: RLlibTrainConfig, envs: int, batch: int, iterations: int) -> float:
    import torch

    from agents.train import make_vec_env, new_model

    torch.set_num_threads(1)
    r = config.rllib
    train = TrainConfig(
        env=EnvSection(**{**vars(config.env), "pool_size": max(config.env.pool_size, envs)}),
        ppo=PPOSection(
            actions="cell", net_arch=r.net_arch, n_envs=envs, n_steps=batch // envs,
            batch_size=min(r.minibatch_size, batch), n_epochs=r.num_epochs,
            learning_rate=r.learning_rate, learning_rate_final=None, pretrain_steps=0,
            seed=r.seed,
        ),
        train=RunSection(),
    )  # fmt: skip
    venv = make_vec_env(train.env, envs, r.seed, "cell")
    model = new_model(train, venv)
    model.learn(batch)  # untimed: warm-up
    start = time.perf_counter()
    model.learn(batch * iterations, reset_num_timesteps=False)
    seconds = time.perf_counter() - start
    venv.close()
    return batch * iterations / seconds


def rllib_steps_per_s(
    config: RLlibTrainConfig, runners: int, envs: int, batch: int, iterations: int
) -> float:
    from agents.rllib_train import _ppo_config

    rllib = config.rllib.replace(
        env_runners=runners,
        envs_per_env_runner=max(envs // runners, 1),
        train_batch_size=batch,
        minibatch_size=min(config.rllib.minibatch_size, batch),
    )
    algo = _ppo_config(config.replace(rllib=rllib), 0).build_algo()
    try:
        algo.train()  # untimed: warm-up
        sampled = 0
        start = time.perf_counter()
        for _ in range(iterations):
            result = algo.train()
            sampled += int(result["env_runners"]["num_env_steps_sampled"])
        seconds = time.perf_counter() - start
    finally:
        algo.stop()
    return sampled / seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--runners", default="1,2", help="env runner counts, comma-separated")
    parser.add_argument("--iterations", type=int, default=6)
    parser.add_argument("--batch", type=int, default=4096)
    parser.add_argument("--envs", type=int, default=8)
    parser.add_argument("--pool-size", type=int, default=4, help="scenes per RLlib env")
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()

    import ray

    from agents.rllib_envs import register_envs
    from subsearch_env.warmup import warm_kernels

    config = _workload(args.pool_size)
    warm_kernels()
    rows = {"sb3": sb3_steps_per_s(config, args.envs, args.batch, args.iterations)}
    print(f"sb3: {rows['sb3']:,.0f} env steps/s", flush=True)
    ray.init(
        num_cpus=os.cpu_count(), include_dashboard=False, log_to_driver=False,
        logging_level="ERROR",
        runtime_env={"env_vars": {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1"}},
    )  # fmt: skip
    register_envs()
    for runners in (int(n) for n in args.runners.split(",")):
        key = f"rllib_{runners}_runners"
        rows[key] = rllib_steps_per_s(config, runners, args.envs, args.batch, args.iterations)
        print(f"{key}: {rows[key]:,.0f} env steps/s ({rows[key] / rows['sb3']:.2f} x sb3)",
              flush=True)  # fmt: skip
    ray.shutdown()
    # SB3 again: a machine whose speed drifted during the run shows it here
    rows["sb3_again"] = sb3_steps_per_s(config, args.envs, args.batch, args.iterations)
    print(f"sb3 again: {rows['sb3_again']:,.0f} env steps/s", flush=True)
    report = {
        "steps_per_s": rows,
        "ratio_to_sb3": {k: v / rows["sb3"] for k, v in rows.items()},
        "workload": {
            "batch": args.batch,
            "envs": args.envs,
            "iterations": args.iterations,
            "env": to_mapping(config.env),
        },  # fmt: skip
        "machine": {
            "cpus": os.cpu_count(),
            "processor": platform.processor(),
            "load_average": os.getloadavg(),
        },  # fmt: skip
    }
    if args.out is not None:
        args.out.write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
