"""SubSearch-v0 speed: single-env steps/s, vector-env device-steps/s, reset cost, memory.

python benchmarks/bench_env.py [--steps 20000] [--num-envs 1024] [--moving-scenario caribbean]

Also times Gymnasium's CartPole-v1 (unwrapped, random actions) the same way as the single env:
issue 4 sets its targets on machines where CartPole runs at about 80,000 steps/s, and the
shared machines change from one day to the next, so each run carries its own yardstick.

Moving targets (``search.target_motion: drift``): the single env and the vector env searching
on ``--moving-scenario``, and the vector env searching the same scenario frozen, in the same
run: the single env's rate against CartPole's, the vector env's against its own frozen figure.
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import time

import gymnasium as gym
import numpy as np

import subsearch_env  # noqa: F401 - registers the envs
import subsearch_env as ss
from subsearch_env.envs import SubSearchEnv, SubSearchVectorEnv
from subsearch_env.envs.types import Clock
from subsearch_env.scenario import SearchConfig


def _single(env: gym.Env, steps: int, actions: np.ndarray) -> float:
    env.reset(seed=0)
    start = time.perf_counter()
    for k in range(steps):
        _, _, terminated, truncated, _ = env.step(actions[k % len(actions)])
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def vector_rate(
    venv: SubSearchVectorEnv, actions: np.ndarray, rng: np.random.Generator, searching: bool
) -> float:
    """Device-steps/s of 30 steps after a reset: from the host ship, or ``searching`` with every
    device put over the cloud (benchmark only), where looks cost most."""
    venv.reset(seed=0)
    if searching:
        engine = venv.engine
        picks = rng.integers(engine.cloud_xy.shape[0], size=venv.num_envs)
        engine.state.device[:, 0, :2] = engine.cloud_xy[picks]
        engine.state.clock[:, Clock.ELAPSED_S] = engine.start_s + 1.0
    venv.step(actions)
    start = time.perf_counter()
    for _ in range(30):
        venv.step(actions)
    return 30 * venv.num_envs / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--num-envs", type=int, default=1024)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--moving-scenario", default="caribbean", help="its targets drift")
    args = parser.parse_args()
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (1000, 2)).astype(np.float32)

    cartpole = gym.make("CartPole-v1").unwrapped
    cartpole_actions = np.random.default_rng(1).integers(2, size=1000)  # leaves rng's draws
    cartpole_rates = [_single(cartpole, args.steps, cartpole_actions) for _ in range(args.repeats)]

    raw = SubSearchEnv()
    made = gym.make("SubSearch-v0")
    _single(raw, 200, actions)  # compile / load the cached kernels
    cpu_s, wall_s = time.process_time(), time.perf_counter()
    raw_rates = [_single(raw, args.steps, actions) for _ in range(args.repeats)]
    # above 1: some thread spins beside the env, and worker processes would fight over cores
    cpu_per_wall = (time.process_time() - cpu_s) / (time.perf_counter() - wall_s)
    made_rates = [_single(made, args.steps, actions) for _ in range(args.repeats)]

    n = args.num_envs
    venv = SubSearchVectorEnv(num_envs=n)
    batch_actions = rng.uniform(-1, 1, (n, 2)).astype(np.float32)

    vec_rates = [vector_rate(venv, batch_actions, rng, False) for _ in range(args.repeats)]
    search_rates = [vector_rate(venv, batch_actions, rng, True) for _ in range(args.repeats)]
    reset_times = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        venv.reset(seed=1)
        reset_times.append((time.perf_counter() - start) / n)
    frozen = ss.load_scenario(args.moving_scenario)
    drifting = frozen.replace(search=SearchConfig(target_motion="drift"))
    moving_raw = SubSearchEnv(scenario=drifting)
    assert moving_raw.engine.moving, f"{args.moving_scenario}: its targets do not move"
    _single(moving_raw, 200, actions)
    moving_rates = [_single(moving_raw, args.steps, actions) for _ in range(args.repeats)]
    search_pairs = []  # (frozen, moving) device-steps/s, alternating
    venvs = [SubSearchVectorEnv(num_envs=n, scenario=s) for s in (frozen, drifting)]
    for _ in range(args.repeats):
        search_pairs.append([vector_rate(v, batch_actions, rng, True) for v in venvs])
    pairs = np.array(search_pairs)
    single_reset = []
    for _ in range(args.repeats):
        start = time.perf_counter()
        for s in range(1000):
            raw.reset(seed=s)
        single_reset.append((time.perf_counter() - start) / 1000)
    print(
        json.dumps(
            {
                "cartpole_steps_per_s_median": round(statistics.median(cartpole_rates)),
                "single_env_steps_per_s_unwrapped_median": round(statistics.median(raw_rates)),
                "single_env_steps_per_s_gym_make_median": round(statistics.median(made_rates)),
                "single_env_cpu_s_per_wall_s": round(cpu_per_wall, 2),
                f"vector_env_{n}_device_steps_per_s_median": round(statistics.median(vec_rates)),
                f"vector_env_{n}_searching_device_steps_per_s_median": round(
                    statistics.median(search_rates)
                ),
                "moving_scenario": args.moving_scenario,
                "moving_single_env_steps_per_s_median": round(statistics.median(moving_rates)),
                "moving_single_env_over_cartpole": round(
                    statistics.median(moving_rates) / statistics.median(cartpole_rates), 3
                ),
                f"frozen_vector_env_{n}_searching_device_steps_per_s_median": round(
                    float(np.median(pairs[:, 0]))
                ),
                f"moving_vector_env_{n}_searching_device_steps_per_s_median": round(
                    float(np.median(pairs[:, 1]))
                ),
                "moving_vector_searching_over_frozen": round(
                    float(np.median(pairs[:, 1] / pairs[:, 0])), 3
                ),
                "vector_reset_ms_per_env_median": round(1e3 * statistics.median(reset_times), 4),
                "single_reset_ms_median": round(1e3 * statistics.median(single_reset), 4),
                "peak_rss_mib": round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024),
                "observation_dim": int(raw.observation_space.shape[0]),
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
