"""Random walk: run-and-tumble search of the cloud's bounding box, for Koopman's check.

Koopman's random search: a track of length L, sweep width W, laid at random over an area A,
detects a target uniform on A with POD = 1 - exp(-W L / A). This walk approximates it with a
run-and-tumble: it runs straight, tumbles to a uniformly random heading at rate one per
``mean_run_m`` of track (half the box's shorter side: runs long against the sweep width, so the
track rarely re-sweeps itself), and at the box's edge turns to a random heading that keeps it
in. From outside the box (the transit from the host ship) it heads for the box's centre.
The box is the cloud's north-east bounding box: where the target can be.

Each episode draws from its own generator, seeded by the episode's seed (and the walk's
``seed``), which the runner announces through :meth:`RandomWalk.seed_episodes` before a batch
starts: an episode walks the same whatever batch it runs in and however many episodes step
together. Without an announced seed (``predict`` called by other code) a starting row draws
from a generator spawned from the walk's ``seed``: reproducible for the same batch layout.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from .base import BaselinePolicy, SearchSetup

__all__ = ["RandomWalk"]

_TRIES = 16  # random headings tried at the edge before heading for the centre
# spawn keys that keep the walk's streams apart from the env's: the env draws an episode from
# default_rng(seed), and SeedSequence(seed) equals SeedSequence([seed, 0])
_EPISODE_STREAM, _SPARE_STREAM = 0x52570001, 0x52570002


def _bearing(angle_rad: NDArray) -> NDArray[np.float64]:
    return np.stack([np.cos(angle_rad), np.sin(angle_rad)], axis=-1)


class RandomWalk(BaselinePolicy):
    """Run-and-tumble in the cloud's bounding box; SB3 state: each env's heading (E, 1), rad."""

    state_size = 1

    def __init__(self, setup: SearchSetup, seed: int = 0) -> None:
        super().__init__(setup)
        self.seed = int(seed)
        self._spawner = np.random.SeedSequence(self.seed, spawn_key=(_SPARE_STREAM,))
        self._episode_seeds: list[int] = []  # row -> the seed of the episode it starts next
        self._rngs: list[np.random.Generator] = []  # row -> its episode's generator
        self.low = setup.cloud_xy.min(axis=0)
        self.high = setup.cloud_xy.max(axis=0)
        self.mean_run_m = max(0.5 * float(np.min(self.high - self.low)), setup.step_m)

    def seed_episodes(self, seeds: Sequence[int]) -> None:
        """The seeds of the episodes that rows 0, 1, ... start next (the runner's hook)."""
        self._episode_seeds = [int(s) for s in seeds]

    def _row_rng(self, row: int) -> np.random.Generator:
        if row < len(self._episode_seeds):
            episode = self._episode_seeds[row]
            return np.random.default_rng(
                np.random.SeedSequence(episode, spawn_key=(_EPISODE_STREAM, self.seed))
            )
        return np.random.default_rng(self._spawner.spawn(1)[0])

    def initial_state(self, rows: NDArray[np.intp], n: int) -> NDArray[np.float64]:
        if len(self._rngs) != n:
            self._rngs = [np.random.default_rng(self._spawner.spawn(1)[0]) for _ in range(n)]
        for row in rows:
            self._rngs[row] = self._row_rng(int(row))
        return np.array([[self._rngs[r].uniform(0.0, 2.0 * np.pi)] for r in rows]).reshape(-1, 1)

    def _inside(self, xy: NDArray) -> NDArray[np.bool_]:
        return np.all((xy >= self.low) & (xy <= self.high), axis=-1)

    def act(
        self, xy: NDArray, heading: NDArray, obs: NDArray, state: NDArray
    ) -> NDArray[np.float64]:
        rngs = self._rngs
        if len(rngs) != xy.shape[0]:  # state given without a start: rows not seeded here
            self.initial_state(np.arange(0), xy.shape[0])
            rngs = self._rngs
        run = self.setup.step_m
        course = state[:, 0].copy()
        # every row draws from its own episode's generator, in the same order each step
        tumble = np.array([g.random() for g in rngs]) < run / self.mean_run_m
        for row in np.flatnonzero(tumble):
            course[row] = rngs[row].uniform(0.0, 2.0 * np.pi)
        inside = self._inside(xy)
        leaving = inside & ~self._inside(xy + run * _bearing(course))
        if leaving.any():
            tries = np.array(
                [rngs[r].uniform(0.0, 2.0 * np.pi, _TRIES) for r in np.flatnonzero(leaving)]
            )
            stays = self._inside(xy[leaving, None] + run * _bearing(tries))
            first = np.argmax(stays, axis=1)
            inward = self._towards_centre(xy[leaving])
            picked = tries[np.arange(first.size), first]
            course[leaving] = np.where(stays.any(axis=1), picked, inward)
        course[~inside] = self._towards_centre(xy[~inside])
        state[:, 0] = course
        return _bearing(course)

    def _towards_centre(self, xy: NDArray) -> NDArray[np.float64]:
        to_centre = 0.5 * (self.low + self.high) - xy
        return np.arctan2(to_centre[:, 1], to_centre[:, 0])
