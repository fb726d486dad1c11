"""Stone's optimal-search bound: closed forms, brute force, and a real search under it."""

import heapq
import math

import numpy as np
import pytest
from scipy import optimize

from subsearch_env.search.belief import BeliefConfig, belief_prior, histogram, update_belief
from subsearch_env.search.sensors import Sensor
from subsearch_env.search.stone import stone_bound

AREA_M2, WIDTH_M, SPEED_MPS = 100.0, 2.0, 0.5  # one cell takes 100 s to sweep once


def test_one_cell_closed_forms():
    times = np.linspace(0.0, 5000.0, 5001)
    definite = stone_bound([1.0], AREA_M2, WIDTH_M, SPEED_MPS, times, "definite")
    np.testing.assert_allclose(definite.pos, np.minimum(times / 100.0, 1.0))
    assert definite.mean_time_lower_bound_s == pytest.approx(50.0)  # a / (2 W v)
    exponential = stone_bound([1.0], AREA_M2, WIDTH_M, SPEED_MPS, times, "exponential")
    np.testing.assert_allclose(exponential.pos, 1.0 - np.exp(-times / 100.0))
    assert exponential.mean_time_lower_bound_s == pytest.approx(100.0, rel=1e-12)  # a / (W v)


def test_definite_is_the_mass_of_the_most_probable_cells():
    p = np.random.default_rng(1).dirichlet(np.ones(30))
    k = np.arange(31)
    bound = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, 100.0 * k)
    np.testing.assert_allclose(bound.pos, np.concatenate(([0.0], np.cumsum(np.sort(p)[::-1]))))


def _greedy_passes(p: np.ndarray, p_d: float, passes: int) -> list[float]:
    """POS after each whole cell-pass, choosing the best next pass one at a time."""
    heap = [(-pj * p_d, pj * p_d) for pj in p]
    heapq.heapify(heap)
    found, out = 0.0, [0.0]
    for _ in range(passes):
        _, gain = heapq.heappop(heap)
        found += gain
        out.append(found)
        heapq.heappush(heap, (-gain * (1 - p_d), gain * (1 - p_d)))
    return out


def test_definite_with_imperfect_passes_matches_a_greedy_search():
    p = np.random.default_rng(2).dirichlet(np.ones(12))
    k = np.arange(60)
    bound = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, 100.0 * k, pass_probability=0.6)
    np.testing.assert_allclose(bound.pos, _greedy_passes(p, 0.6, 59), rtol=1e-12)


def test_exponential_is_the_optimal_allocation():
    p = np.array([0.4, 0.3, 0.15, 0.1, 0.05])
    for coverage in (0.3, 1.0, 4.0):  # in cell areas swept
        bound = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, [100.0 * coverage], "exponential")
        best = optimize.minimize(
            lambda c: -np.sum(p * (1 - np.exp(-c))),
            np.full(5, coverage / 5),
            bounds=[(0, None)] * 5,
            constraints={"type": "eq", "fun": lambda c, total=coverage: c.sum() - total},
            method="SLSQP",
            options={"ftol": 1e-14},
        )
        assert bound.pos[0] == pytest.approx(-best.fun, abs=1e-8)


@pytest.mark.parametrize("detection", ["definite", "exponential"])
def test_mean_time_bound_is_the_exact_integral(detection):
    p = np.random.default_rng(3).dirichlet(np.ones(40))
    coarse = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, [0.0, 900.0, 6000.0], detection, 600.0)
    fine_t = np.linspace(0.0, 6000.0, 600001)
    fine = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, fine_t, detection, 600.0)
    unfound = 1.0 - fine.pos
    trapezoid = float(0.5 * np.sum((unfound[1:] + unfound[:-1]) * np.diff(fine_t)))
    assert coarse.mean_time_lower_bound_s == pytest.approx(trapezoid, rel=1e-7)
    assert coarse.mean_time_lower_bound_s == pytest.approx(fine.mean_time_lower_bound_s)


def test_transit_shifts_the_curve_and_adds_to_the_bound():
    p = np.random.default_rng(4).dirichlet(np.ones(20))
    times = np.linspace(0.0, 1e5, 1001)
    plain = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, times, "exponential")
    late = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, times + 1800.0, "exponential", 1800.0)
    np.testing.assert_allclose(late.pos, plain.pos)
    assert late.transit_s == 1800.0
    assert late.mean_time_lower_bound_s == pytest.approx(plain.mean_time_lower_bound_s + 1800.0)
    early = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, [0.0, 1000.0], "definite", 1800.0)
    assert (early.pos == 0.0).all() and early.mean_time_lower_bound_s == 1000.0


def test_a_horizon_short_of_certainty_truncates_the_bound():
    p = np.random.default_rng(4).dirichlet(np.ones(20))  # 2,000 s to sweep every cell
    full = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, [1e5]).mean_time_lower_bound_s
    cut = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, [0.0, 1000.0])
    assert 0.0 < cut.pos[-1] < 1.0
    assert cut.mean_time_lower_bound_s < full


@pytest.mark.parametrize("p_d", [0.6, 1.0])
def test_one_time_per_cell_alike_is_one_transit(p_d):
    p = np.random.default_rng(7).dirichlet(np.ones(30)).reshape(5, 6)
    times = np.linspace(0.0, 6000.0, 601)
    one = stone_bound(
        p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", 600.0, pass_probability=p_d
    )
    each = stone_bound(
        p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", np.full((5, 6), 600.0),
        pass_probability=p_d,
    )  # fmt: skip
    np.testing.assert_allclose(each.pos, one.pos, atol=1e-12)
    assert each.mean_time_lower_bound_s == pytest.approx(one.mean_time_lower_bound_s, rel=1e-12)
    assert each.transit_s == 600.0


def test_a_cell_out_of_reach_waits_for_the_searcher():
    times = [0.0, 50.0, 100.0, 150.0, 200.0, 300.0]  # 100 s a cell
    # the better cell within reach at once: it is swept first, the other one after it
    first = stone_bound([0.6, 0.4], AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", [0.0, 50.0])
    np.testing.assert_allclose(first.pos, [0.0, 0.3, 0.6, 0.8, 1.0, 1.0])
    assert first.mean_time_lower_bound_s == pytest.approx(70.0 + 20.0)
    # the better cell out of reach until 50 s: the other is swept until then, finished last
    late = stone_bound([0.4, 0.6], AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", [0.0, 50.0])
    np.testing.assert_allclose(late.pos, [0.0, 0.2, 0.5, 0.8, 1.0, 1.0])
    assert late.mean_time_lower_bound_s == pytest.approx(45.0 + 50.0 + 5.0)
    assert late.transit_s == 0.0


def test_reachability_bound_is_the_linear_programme_of_reachable_effort():
    """Brute force: at each t, the most POS of any passes with, for every reach time s, at
    most W v (t - s) of effort on the cells reached from s on (what any path obeys)."""
    rng = np.random.default_rng(9)
    times = np.array([50.0, 150.0, 250.0, 400.0, 700.0, 1000.0])
    for _ in range(10):
        p, reach_s, p_d = rng.dirichlet(np.ones(8)), rng.uniform(0.0, 300.0, 8), rng.uniform(0.5, 1)
        bound = stone_bound(
            p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", reach_s, pass_probability=p_d
        )
        passes = math.ceil(math.log(1e-12) / math.log(1.0 - p_d))  # as many as the bound's
        gains = np.outer(p, p_d * (1.0 - p_d) ** np.arange(passes)).ravel()
        cell = np.repeat(np.arange(8), passes)
        for t, pos in zip(times, bound.pos):
            starts = np.unique(reach_s)
            best = optimize.linprog(
                -gains,
                A_ub=(reach_s[cell][None, :] >= starts[:, None]).astype(float),
                b_ub=np.maximum(t - starts, 0.0) / 100.0,  # cells swept: 100 s a cell
                bounds=[(0.0, 1.0)] * gains.size,
                method="highs",
            )
            assert pos == pytest.approx(-best.fun, abs=1e-9)


def test_reachability_ends_on_rounding_and_waits_past_the_horizon():
    # a pass whose end time rounds: it must end, not be taken up again for nothing
    args = ([0.5, 0.5], 1.0 / 0.9, 1.0, 1.0, [0.0, 30200.0], "definite")
    each = stone_bound(*args, [3e4, 3e4])
    assert each.mean_time_lower_bound_s == pytest.approx(
        stone_bound(*args, 3e4).mean_time_lower_bound_s
    )
    # nothing within reach before the horizon: no search, the whole horizon unfound
    never = stone_bound(
        [0.5, 0.5], AREA_M2, WIDTH_M, SPEED_MPS, [0.0, 500.0], "definite", [600.0, 900.0]
    )
    assert (never.pos == 0.0).all()
    assert never.mean_time_lower_bound_s == 500.0 and never.transit_s == 600.0
    # a cell without mass takes no effort: the other's pass starts at once
    empty = stone_bound(
        [0.0, 1.0], AREA_M2, WIDTH_M, SPEED_MPS, [0.0, 100.0], "definite", [0.0, 0.0]
    )
    np.testing.assert_allclose(empty.pos, [0.0, 1.0])


def test_reachability_tightens_the_bound_between_the_first_and_last_reach():
    rng = np.random.default_rng(8)
    p = rng.dirichlet(np.ones(40))
    reach_s = rng.uniform(300.0, 3000.0, 40)
    times = np.linspace(0.0, 8000.0, 801)
    each = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", reach_s)
    soonest = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", reach_s.min())
    latest = stone_bound(p, AREA_M2, WIDTH_M, SPEED_MPS, times, "definite", reach_s.max())
    assert (latest.pos <= each.pos + 1e-12).all() and (each.pos <= soonest.pos + 1e-12).all()
    low, high = soonest.mean_time_lower_bound_s, latest.mean_time_lower_bound_s
    assert low < each.mean_time_lower_bound_s < high


def _lanes_from(start: np.ndarray, spacing: float) -> np.ndarray:
    """A straight run from ``start``, then parallel tracks ``spacing`` apart over the cloud,
    in 20 m steps."""
    corners = [start]
    for k, y in enumerate(np.arange(-300.0, 300.0, spacing)):
        ends = [[-600.0, y], [600.0, y]]
        corners += ends if k % 2 == 0 else ends[::-1]
    corners = np.array(corners, dtype=np.float64)
    path = [corners[0]]
    for a, b in zip(corners[:-1], corners[1:]):
        n = max(1, math.ceil(np.linalg.norm(b - a) / 20.0))
        path += list(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.array(path)


@pytest.mark.parametrize("start", [(-600.0, -300.0), (-1500.0, 400.0)])
def test_no_search_beats_the_bound(start):
    """Parallel tracks at 0.75 m/s over the cloud, starting at its edge or 1 km off; each cell
    can take effort from when the searcher's reach can first touch it."""
    rng = np.random.default_rng(6)
    cloud = rng.normal(0.0, [250.0, 120.0], size=(20000, 2))
    sensor = Sensor(altitude_m=20.0, beam_half_angle_deg=70.0, detection_probability=0.9)
    belief = belief_prior(cloud, BeliefConfig(kind="particles", cell_m=10.0), 1)
    path = _lanes_from(np.array(start), sensor.swath_width_m)
    pos, found = [0.0], 0.0
    for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
        found += (1 - found) * update_belief(belief, a[None], b[None], sensor, first_step=k == 0)[0]
        pos.append(found)
    times = np.concatenate(([0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=1)))) / 0.75
    g = belief.grid
    prior = histogram(cloud, g)
    low_x = g.origin_x_m + g.cell_m * np.arange(g.n_x)[:, None] - start[0]
    low_y = g.origin_y_m + g.cell_m * np.arange(g.n_y)[None, :] - start[1]
    gap_m = np.hypot(
        np.maximum(np.maximum(low_x, -(low_x + g.cell_m)), 0.0),
        np.maximum(np.maximum(low_y, -(low_y + g.cell_m)), 0.0),
    )
    reach_s = np.maximum(gap_m - sensor.reach_m, 0.0) / 0.75
    p_d = sensor.detection_probability
    bound = stone_bound(
        prior, g.cell_area_m2, sensor.swath_width_m, 0.75, times, "definite", reach_s,
        pass_probability=p_d,
    )  # fmt: skip
    assert pos[-1] > 0.5
    # the first step's whole footprint comes on top of the swept strip
    footprint_cells = math.pi * sensor.reach_m**2 / g.cell_area_m2
    slack = p_d * np.sort(prior.ravel())[::-1][: math.ceil(footprint_cells)].sum()
    assert (np.array(pos) <= bound.pos + slack).all()


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"probabilities": [0.5, -0.1, 0.6]}, "must be a non-empty array of finite numbers >= 0"),
        ({"probabilities": [np.nan, 1.0]}, "finite numbers"),
        ({"probabilities": [0.5, 0.4]}, "must sum to 1, got 0.9"),
        ({"cell_area_m2": 0.0}, r"cell_area_m2 = 0.0: must be > 0"),
        ({"sweep_width_m": -1.0}, r"sweep_width_m = -1.0: must be > 0"),
        ({"speed_mps": 0.0}, r"speed_mps = 0.0: must be > 0"),
        ({"speed_mps": math.inf}, r"speed_mps = inf: must be > 0"),
        ({"transit_s": -5.0}, r"transit_s = -5.0: must be >= 0"),
        ({"transit_s": [0.0, 1.0, 2.0]}, r"one per cell, shape \(2,\), got shape \(3,\)"),
        ({"transit_s": [0.0, -1.0]}, "every cell's time must be finite and >= 0"),
        (
            {"transit_s": [0.0, 1.0], "detection": "exponential"},
            "one time per cell applies to detection='definite' only",
        ),
        ({"times_s": [10.0, 5.0]}, "times_s: must be non-decreasing"),
        ({"times_s": [-1.0]}, "times >= 0"),
        ({"detection": "random"}, "detection = 'random': must be 'definite' or 'exponential'"),
        ({"pass_probability": 0.0}, r"pass_probability = 0.0: must be in \(0, 1\]"),
        ({"detection": "exponential", "pass_probability": 0.5}, "applies to detection='definite'"),
    ],
)
def test_bad_input(kwargs, message):
    arguments = {
        "probabilities": [0.5, 0.5],
        "cell_area_m2": AREA_M2,
        "sweep_width_m": WIDTH_M,
        "speed_mps": SPEED_MPS,
        "times_s": [0.0, 10.0],
    } | kwargs
    with pytest.raises(ValueError, match=message):
        stone_bound(**arguments)
