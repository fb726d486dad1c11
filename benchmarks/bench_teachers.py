"""Candidate teachers for PPO's cloning against greedy: does any heuristic search better?

    python benchmarks/bench_teachers.py [--episodes 256] [--seed 0]

The shipped PPO is cloned from ``baselines.greedy.GreedyBelief`` and holds its level (issue 6).
A better teacher would be a way to the 1.15x-Stone target; these are the variants tried, each
read from the observation alone like greedy, on the same episodes (seeds seed..seed+n-1):

- ``greedy pP tauT``: greedy's rate m / (d / v + T tau)^P, the exponent and the sweep time
  varied (P = 1, T = 1 is greedy);
- ``path``: a cell is worth the mass swept on the straight way to it, not its own mass alone;
- ``lookahead K``: of greedy's K best cells, the one whose best next cell makes the best pair.

Prints each variant's finds and restricted mean time to find E[min(T, horizon)], hours.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from agents.runner import run_episodes
from baselines.base import SearchSetup, search_setup
from baselines.greedy import GreedyBelief
from subsearch_env.envs import SubSearchVectorEnv


class PoweredGreedy(GreedyBelief):
    """Greedy with its rate's denominator raised to ``power`` and its sweep time scaled."""

    def __init__(self, setup: SearchSetup, power: float, sweep_scale: float) -> None:
        super().__init__(setup)
        self.power = power
        self._cell_sweep_s *= sweep_scale

    def _cells(self) -> NDArray[np.float64]:
        x, y = np.meshgrid(self._centre_x[0, :, 0], self._centre_y[0, 0, :], indexing="ij")
        return np.column_stack([x.ravel(), y.ravel()])

    def _pick(self, xy: NDArray, cells: NDArray, rate: NDArray) -> NDArray[np.float64]:
        best = np.argmax(rate, axis=1)
        aim = cells[best]
        aim[rate[np.arange(len(best)), best] <= 0.0] = self.setup.most_probable_xy
        return aim

    def aim(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        cells = self._cells()
        mass = self.belief(xy, obs).reshape(len(xy), -1)
        distance = np.hypot(cells[None, :, 0] - xy[:, 0, None], cells[None, :, 1] - xy[:, 1, None])
        rate = (
            np.where(distance > self._reach_m, mass, 0.0)
            / (distance / self._speed + self._cell_sweep_s) ** self.power
        )
        return self._pick(xy, cells, rate)


class PathGreedy(PoweredGreedy):
    """Each cell worth the mass on the straight way to it (12 samples), over the travel time."""

    def aim(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        g = self.setup.grid
        cells = self._cells()
        belief = self.belief(xy, obs)
        dx = cells[None, :, 0] - xy[:, 0, None]
        dy = cells[None, :, 1] - xy[:, 1, None]
        distance = np.hypot(dx, dy)
        along = np.linspace(0.0, 1.0, 13)[1:]
        px = xy[:, 0, None, None] + dx[:, :, None] * along
        py = xy[:, 1, None, None] + dy[:, :, None] * along
        i = np.clip(((px - g.origin_x_m) // g.cell_m).astype(np.int64), 0, g.n_x - 1)
        j = np.clip(((py - g.origin_y_m) // g.cell_m).astype(np.int64), 0, g.n_y - 1)
        mass = belief[np.arange(len(xy))[:, None, None], i, j]
        share = np.minimum(distance / 12.0 / g.cell_m, 1.0)[:, :, None]  # of a cell per sample
        out_of_view = np.hypot(px - xy[:, 0, None, None], py - xy[:, 1, None, None]) > self._reach_m
        swept = (mass * share * out_of_view).sum(axis=2)
        rate = swept / (distance / self._speed + self._cell_sweep_s) ** self.power
        rate[distance <= self._reach_m] = 0.0
        return self._pick(xy, cells, rate)


class Lookahead(PoweredGreedy):
    """Of greedy's ``k`` best cells, the one that opens the best pair of cells in a row."""

    def __init__(self, setup: SearchSetup, k: int) -> None:
        super().__init__(setup, 1.0, 1.0)
        self.k = k

    def aim(self, xy: NDArray, obs: NDArray) -> NDArray[np.float64]:
        cells = self._cells()
        mass = self.belief(xy, obs).reshape(len(xy), -1)
        d1 = np.hypot(cells[None, :, 0] - xy[:, 0, None], cells[None, :, 1] - xy[:, 1, None])
        m1 = np.where(d1 > self._reach_m, mass, 0.0)
        t1 = d1 / self._speed + self._cell_sweep_s
        top = np.argsort(-m1 / t1, axis=1)[:, : self.k]
        first = cells[top]  # (E, K, 2)
        d12 = np.hypot(
            cells[None, None, :, 0] - first[..., 0, None],
            cells[None, None, :, 1] - first[..., 1, None],
        )
        m2 = np.where(d12 > self._reach_m, mass[:, None, :], 0.0)
        t12 = d12 / self._speed + self._cell_sweep_s
        pair = (np.take_along_axis(m1, top, 1)[..., None] + m2) / (
            np.take_along_axis(t1, top, 1)[..., None] + t12
        )
        aim = first[np.arange(len(xy)), np.argmax(pair.max(axis=2), axis=1)]
        aim[m1.max(axis=1) <= 0.0] = self.setup.most_probable_xy
        return aim


TEACHERS: dict[str, Callable[[SearchSetup], GreedyBelief]] = {
    "greedy (shipped)": GreedyBelief,
    **{
        f"greedy p{p} tau x{t}": (lambda s, p=p, t=t: PoweredGreedy(s, p, t))
        for p in (0.7, 1.0, 1.3, 2.0)
        for t in (1.0, 3.0)
    },
    "path p1": lambda s: PathGreedy(s, 1.0, 1.0),
    "path p1.5": lambda s: PathGreedy(s, 1.5, 1.0),
    "lookahead 4": lambda s: Lookahead(s, 4),
    "lookahead 16": lambda s: Lookahead(s, 16),
}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=256)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    env = SubSearchVectorEnv(num_envs=64)
    setup = search_setup(env)
    seeds = list(range(args.seed, args.seed + args.episodes))
    for name, make in TEACHERS.items():
        start = time.perf_counter()
        out = run_episodes(env, make(setup), seeds)
        restricted_h = np.where(out.found, out.time_s, setup.horizon_s).mean() / 3600.0
        print(
            f"{name:22s} found {out.found.sum():4d}/{args.episodes}  restricted mean "
            f"{restricted_h:.3f} h  ({time.perf_counter() - start:.0f} s)",
            flush=True,
        )


if __name__ == "__main__":
    main()
