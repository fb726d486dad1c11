"""Flown tracks: an evaluation's first episodes replayed with every device's path recorded.

``subsearch evaluate --export-tracks N`` writes ``tracks.geojson``: for each policy and each
of the first N episodes, every device's path from the host ship to the episode's end as a
line string (WGS84 lon/lat, :mod:`subsearch_env.geo`), with the mission clock at each vertex,
and each episode's true target positions as points; ``tracks.kml`` is its KML twin for Google
Earth (:mod:`subsearch_env.kml`). An episode draws from its seed alone and
the policies act deterministically, so the replay is the evaluated episode: its end time and
its find are the evaluation's (the tests hold it to that).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from gymnasium.vector import VectorEnv
from numpy.typing import NDArray
from pettingzoo import ParallelEnv

from baselines import Policy
from subsearch_env.envs.types import XY_M
from subsearch_env.geo import (
    feature_collection,
    point_feature,
    scenario_frame,
    track_feature,
    write_geojson,
)
from subsearch_env.kml import write_kml

__all__ = [
    "TRACKS_FILE",
    "TRACKS_KML",
    "EpisodeTrack",
    "flown_tracks",
    "tracks_collection",
    "write_tracks",
]

TRACKS_FILE = "tracks.geojson"
TRACKS_KML = "tracks.kml"


@dataclass(frozen=True, eq=False)
class EpisodeTrack:
    """One episode's paths: every device's (metres from the host ship) and the targets."""

    seed: int
    devices: tuple[str, ...]
    xy_m: NDArray[np.float64]  # (steps + 1, A, 2) north, east of each device, from the reset on
    elapsed_s: NDArray[np.float64]  # (steps + 1,) the mission clock at each position
    targets_m: NDArray[np.float64]  # (K, 2)
    found: bool  # every target found
    scenario: Any  # the episode's Scenario (a randomised scenario's variant)


def _seed_episodes(policy: Any, seeds: Sequence[int]) -> None:
    hook = getattr(policy, "seed_episodes", None)  # as the runner tells a policy with draws
    if callable(hook):
        hook(list(seeds))


def _vector_tracks(env: VectorEnv, policy: Policy, seeds: list[int]) -> list[EpisodeTrack]:
    engine, width = env.engine, env.num_envs
    devices = tuple(d.name for d in engine.device_specs)
    tracks = []
    for first in range(0, len(seeds), width):
        batch = seeds[first : first + width]
        row_seeds = batch + [batch[0]] * (width - len(batch))
        _seed_episodes(policy, row_seeds)
        obs, info = env.reset(seed=row_seeds)
        s = engine.state
        targets, scenes = np.array(s.targets), np.array(s.scene)
        xy, clock = [np.array(s.device[:, :, XY_M])], [np.array(info["elapsed_s"])]
        running = np.arange(width) < len(batch)
        length, found = np.zeros(width, dtype=int), np.zeros(width, dtype=bool)
        starts, state = np.ones(width, dtype=bool), None
        while running.any():
            actions, state = policy.predict(
                obs, state=state, episode_start=starts, deterministic=True
            )
            obs, _, terminated, truncated, info = env.step(actions)
            # the next step restarts an ended episode: its end is still in the state now
            xy.append(np.array(engine.state.device[:, :, XY_M]))
            clock.append(np.array(info["elapsed_s"]))
            starts = terminated | truncated
            ended = starts & running
            length[ended], found[ended] = len(xy), terminated[ended]
            running &= ~ended
        xy_all, clock_all = np.stack(xy), np.stack(clock)
        for row, seed in enumerate(batch):
            tracks.append(
                EpisodeTrack(
                    seed=seed,
                    devices=devices,
                    xy_m=xy_all[: length[row], row],
                    elapsed_s=clock_all[: length[row], row],
                    targets_m=targets[row],
                    found=bool(found[row]),
                    scenario=engine.scene_scenarios[int(scenes[row])],
                )
            )
    return tracks


def _fleet_tracks(
    env: ParallelEnv, team: Policy | Mapping[str, Policy], seeds: list[int]
) -> list[EpisodeTrack]:
    engine = env.engine
    team = team if isinstance(team, Mapping) else dict.fromkeys(env.possible_agents, team)
    tracks = []
    for seed in seeds:
        for policy in {id(p): p for p in team.values()}.values():
            _seed_episodes(policy, [seed])
        obs, infos = env.reset(seed=seed)
        s = engine.state
        targets, scene = np.array(s.targets[0]), int(s.scene[0])
        xy = [np.array(s.device[0, :, XY_M])]
        clock = [float(next(iter(infos.values()))["elapsed_s"])]
        states: dict[str, Any] = dict.fromkeys(env.agents)
        start, info = np.ones(1, dtype=bool), {}
        while env.agents:
            actions = {}
            for agent in env.agents:
                actions[agent], states[agent] = team[agent].predict(
                    obs[agent], state=states[agent], episode_start=start, deterministic=True
                )
            obs, _, _, _, infos = env.step(actions)
            start = np.zeros(1, dtype=bool)
            info = next(iter(infos.values()))
            xy.append(np.array(engine.state.device[0, :, XY_M]))
            clock.append(float(info["elapsed_s"]))
        tracks.append(
            EpisodeTrack(
                seed=seed,
                devices=tuple(env.possible_agents),
                xy_m=np.stack(xy),
                elapsed_s=np.array(clock),
                targets_m=targets,
                found=bool(info.get("found", False)),
                scenario=engine.scene_scenarios[scene],
            )
        )
    return tracks


def flown_tracks(
    env: Any, policy: Policy | Mapping[str, Policy], seeds: Sequence[int]
) -> list[EpisodeTrack]:
    """The tracks of the episodes ``seeds`` flown by ``policy`` on ``env`` (a
    SubSearchVectorEnv, or a fleet's ParallelEnv with one policy or a team)."""
    seeds = [int(s) for s in seeds]
    if isinstance(env, VectorEnv):
        return _vector_tracks(env, policy, seeds)
    if isinstance(env, ParallelEnv):
        return _fleet_tracks(env, policy, seeds)
    raise TypeError(f"env: a {type(env).__name__}; tracks are recorded on a vector or fleet env")


def tracks_collection(tracks: Mapping[str, list[EpisodeTrack]]) -> dict[str, Any]:
    """The GeoJSON of every policy's tracks; each episode's targets once, before its tracks."""
    features, targets_done = [], set()
    for policy, episodes in tracks.items():
        for k, track in enumerate(episodes):
            frame = scenario_frame(track.scenario)
            if track.seed not in targets_done:
                targets_done.add(track.seed)
                for i, (north, east) in enumerate(track.targets_m):
                    features.append(
                        point_feature(frame, north, east, kind="target", episode=k,
                                      seed=track.seed, target=i)
                    )  # fmt: skip
            for a, device in enumerate(track.devices):
                features.append(
                    track_feature(
                        frame, track.xy_m[:, a, 0], track.xy_m[:, a, 1], kind="track",
                        policy=policy, episode=k, seed=track.seed, device=device,
                        found=track.found, end_h=round(float(track.elapsed_s[-1]) / 3600.0, 4),
                        elapsed_h=np.round(track.elapsed_s / 3600.0, 4).tolist(),
                    )
                )  # fmt: skip
    first = next((t for episodes in tracks.values() for t in episodes), None)
    name = "flown tracks" if first is None else f"{first.scenario.name}: flown tracks"
    return feature_collection(features, name=name)


def write_tracks(tracks: Mapping[str, list[EpisodeTrack]], out: str | Path) -> list[Path]:
    """Write :data:`TRACKS_FILE` of ``tracks`` (policy -> episodes) and its KML twin
    (:data:`TRACKS_KML`) into ``out``."""
    collection = tracks_collection(tracks)
    return [
        write_geojson(Path(out) / TRACKS_FILE, collection),
        write_kml(Path(out) / TRACKS_KML, collection),
    ]
