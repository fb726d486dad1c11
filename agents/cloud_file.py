"""``subsearch evaluate --cloud FILE``: a ``subsearch drift`` cloud as the scenario's prior.

The file's resting positions stand for the env's Monte Carlo, its particle count and seed for
the env's ``cloud_particles`` and ``cloud_seed``. It is refused unless it was drifted from the
scenario evaluated (the same ``scenario_sha256``, :func:`~subsearch_env.drift.cache.
scenario_digest`); a fixed scenario only, whose one cloud it is. A cloud drifted by other code
(another ``kernel_stamp``) is used with a warning: a fresh drift here may differ in its bits.
The file is lent to the env for its construction alone, never copied into the disk cache.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from subsearch_env import load_scenario
from subsearch_env.config import ConfigError
from subsearch_env.drift.cache import (
    CacheWarning,
    kernel_stamp,
    read_cloud_file,
    scenario_digest,
    supplied_cloud,
)
from subsearch_env.envs import EnvConfig
from subsearch_env.envs.generator import resting_cloud

__all__ = ["cloud_env", "given_cloud"]


def cloud_env(cloud: str | Path, env_config: Mapping[str, Any]) -> dict[str, Any]:
    """``env_config`` with the cloud file's ``cloud_particles`` and ``cloud_seed``; ConfigError
    if it sets either otherwise."""
    file = read_cloud_file(cloud)
    out = dict(env_config)
    for name, value in (("cloud_particles", file.n_particles), ("cloud_seed", file.seed)):
        given = out.setdefault(name, value)
        if given != value:
            raise ConfigError(
                f"{name} = {given!r}: the cloud {file.path} has {value} (leave {name} out)"
            )
    return out


@contextmanager
def given_cloud(scenario: str | Path, cloud: str | Path | None, env: EnvConfig) -> Iterator[None]:
    """Within the block, envs of ``scenario`` built with ``env`` take the cloud file's positions
    (module docstring); nothing changes when ``cloud`` is None."""
    if cloud is None:
        yield
        return
    file = read_cloud_file(cloud)
    loaded = load_scenario(scenario)
    if loaded.randomisation.fields:
        raise ConfigError(
            f"cloud = '{file.path}': not with the randomised scenario {str(scenario)!r} (its "
            f"{loaded.randomisation.variants} variants each drift a cloud of their own)"
        )
    digest = scenario_digest(loaded)
    if file.scenario_sha256 != digest:
        raise ConfigError(
            f"cloud = '{file.path}': drifted from scenario sha256 {file.scenario_sha256}, "
            f"not from {str(scenario)!r} (sha256 {digest})"
        )
    if (env.cloud_particles, env.cloud_seed) != (file.n_particles, file.seed):
        raise ConfigError(
            f"cloud = '{file.path}': {file.n_particles} particles of seed {file.seed}, the env "
            f"asks for {env.cloud_particles} of seed {env.cloud_seed}"
        )
    if file.kernel_stamp != kernel_stamp():
        warnings.warn(
            f"cloud {file.path}: drifted by other code (kernel_stamp {file.kernel_stamp}, this "
            f"code's {kernel_stamp()}); a drift here may differ in its bits",
            CacheWarning,
            stacklevel=3,
        )
    resting_cloud.cache_clear()  # its memory may hold this scenario's drifted cloud
    try:
        with supplied_cloud(loaded, file):
            yield
    finally:
        resting_cloud.cache_clear()  # nor may it keep the file's past the block
