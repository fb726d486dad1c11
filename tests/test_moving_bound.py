"""Brown's moving-target bound (``search.brown``) against Stone's and against closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from subsearch_env.search.brown import brown_bound, waterfill
from subsearch_env.search.stone import stone_bound


def test_brown_equals_stone_for_a_stationary_target() -> None:
    # exponential detection, one reach time for every cell: Stone's allocation is the optimum
    rng = np.random.default_rng(0)
    n_x = n_y = 20
    points = rng.normal(10.0, 3.0, (1500, 2))
    i = np.clip(points[:, 0].astype(int), 0, n_x - 1)
    j = np.clip(points[:, 1].astype(int), 0, n_y - 1)
    cells = np.repeat((i * n_y + j)[None], 30, axis=0)
    weights = np.full(points.shape[0], 1.0 / points.shape[0])
    prior = np.bincount(cells[0], minlength=n_x * n_y).reshape(n_x, n_y) * weights[0]
    times = np.arange(0.0, 30 * 600.0 + 1.0, 300.0)
    args = (1e4, 50.0, 1.0, times)
    brown = brown_bound(cells, weights, n_x * n_y, 600.0, *args, transit_s=900.0)
    stone = stone_bound(prior, *args, "exponential", 900.0)
    np.testing.assert_allclose(brown.pos, stone.pos, rtol=0.01, atol=1e-12)
    assert brown.mean_time_lower_bound_s == pytest.approx(stone.mean_time_lower_bound_s, rel=0.01)
    assert brown.mean_time_lower_bound_s <= stone.mean_time_lower_bound_s  # a step sum: looser


def test_a_known_path_takes_all_the_effort() -> None:
    # one path, cell k at step k: every step's effort on it, POS = 1 - exp(-sum of budgets)
    cells = np.arange(10)[:, None]
    bound = brown_bound(cells, [1.0], 10, 60.0, 100.0, 1.0, 1.0, [600.0])
    assert bound.pos[0] == pytest.approx(1.0 - np.exp(-600.0 / 100.0), rel=1e-6)


def test_waterfill_spends_the_budget_on_the_likeliest_cells() -> None:
    mass = np.array([0.5, 0.3, 0.2, 0.0])
    c = waterfill(mass, 0.4)
    assert c.sum() == pytest.approx(0.4) and c[3] == 0.0 and c[0] > c[1] >= c[2] >= 0.0
    left = mass * np.exp(-c)
    assert left[c > 0].max() == pytest.approx(left[c > 0].min())  # the level mu
