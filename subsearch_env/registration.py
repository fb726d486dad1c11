"""Gymnasium registration, run on ``import subsearch_env``."""

from __future__ import annotations

from gymnasium.envs.registration import register, registry

ENV_IDS = ("SubSearch-v0", "SubSearchDiscrete-v0", "SubSearch-v1")


def register_envs() -> None:
    """Register SubSearch-v0 (continuous), SubSearchDiscrete-v0 and SubSearch-v1 (v0 with the
    device's traits in the observation), each with the native vector env."""
    for env_id, action_type in zip(ENV_IDS[:2], ("continuous", "discrete")):
        if env_id in registry:
            continue
        register(
            id=env_id,
            entry_point="subsearch_env.envs.search_env:SubSearchEnv",
            vector_entry_point="subsearch_env.envs.vector_env:SubSearchVectorEnv",
            kwargs={"action_type": action_type},
            disable_env_checker=False,
        )
    if "SubSearch-v1" not in registry:
        register(
            id="SubSearch-v1",
            entry_point="subsearch_env.envs.search_env:make_v1",
            vector_entry_point="subsearch_env.envs.vector_env:make_vector_v1",
            disable_env_checker=False,
        )
