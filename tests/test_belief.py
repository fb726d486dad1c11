"""Belief: grid and particle priors, the exact Bayesian update, and agreement with the truth."""

import numpy as np
import pytest

from subsearch_env.config import ConfigError, from_mapping
from subsearch_env.search.belief import (
    BeliefConfig,
    GridBelief,
    ParticleBelief,
    belief_prior,
    grid_covering,
    histogram,
    probabilities,
    rasterise,
    reset_belief,
    sample_targets,
    update_belief,
)
from subsearch_env.search.sensors import Sensor, detect

ROV_LIKE = Sensor(altitude_m=20.0, beam_half_angle_deg=70.0, detection_probability=0.9)
VISUAL = Sensor(model="inverse_cube", altitude_m=20.0, beam_half_angle_deg=60.0)


@pytest.fixture(scope="module")
def cloud() -> np.ndarray:
    rng = np.random.default_rng(2)
    return rng.normal([1000.0, -500.0], [300.0, 150.0], size=(5000, 2))


def _lawnmower(center, half_width_m: float, spacing_m: float, step_m: float) -> np.ndarray:
    """Parallel tracks north-south, ``spacing_m`` apart, cut into ``step_m`` steps."""
    corners = []
    for k, y in enumerate(np.arange(-half_width_m, half_width_m + 1e-9, spacing_m)):
        ends = [[-half_width_m, y], [half_width_m, y]]
        corners += ends if k % 2 == 0 else ends[::-1]
    corners = np.asarray(corners) + center
    points = [corners[0]]
    for a, b in zip(corners[:-1], corners[1:]):
        n = max(1, int(np.ceil(np.linalg.norm(b - a) / step_m)))
        points += list(a + (b - a) * (np.arange(1, n + 1) / n)[:, None])
    return np.asarray(points)


def _pod(points: np.ndarray, a, b, sensor: Sensor, *, first_step: bool = False) -> np.ndarray:
    """POD of the true target at each point for one step a -> b."""
    start, end = np.broadcast_to(a, points.shape), np.broadcast_to(b, points.shape)
    return detect(points, start, end, sensor, np.zeros(len(points)), first_step=first_step)[1]


def _search(belief, path: np.ndarray, sensor: Sensor) -> float:
    """Run every env of ``belief`` along ``path``; returns env 0's probability of success."""
    pos = np.zeros(belief.batch_size)
    for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
        start = np.broadcast_to(a, (belief.batch_size, 2))
        end = np.broadcast_to(b, (belief.batch_size, 2))
        pos += (1.0 - pos) * update_belief(belief, start, end, sensor, first_step=k == 0)
    return float(pos[0])


def test_grid_covers_the_cloud_with_its_margin(cloud):
    grid = grid_covering(cloud, cell_m=50.0, margin_m=200.0)
    assert grid.origin_x_m == pytest.approx(cloud[:, 0].min() - 200.0)
    assert grid.origin_x_m + grid.n_x * grid.cell_m >= cloud[:, 0].max() + 200.0
    assert grid.origin_y_m + grid.n_y * grid.cell_m >= cloud[:, 1].max() + 200.0
    prior = histogram(cloud, grid)
    assert prior.shape == (grid.n_x, grid.n_y) and prior.sum() == pytest.approx(1.0)
    with pytest.raises(ValueError, match="1 point.*outside the grid"):
        histogram(np.vstack([cloud, [[1e6, 0.0]]]), grid)


def test_belief_config_from_yaml_mapping():
    config = from_mapping(BeliefConfig, {"kind": "particles", "cell_m": 25, "margin_m": 100.0})
    assert config == BeliefConfig(kind="particles", cell_m=25.0, margin_m=100.0)
    with pytest.raises(ConfigError, match=r"belief\.cell_m = 0.0: must be > 0"):
        from_mapping(BeliefConfig, {"cell_m": 0.0}, "belief")
    with pytest.raises(
        ConfigError, match="kind = 'hex': must be one of 'auto', 'grid', 'particles'"
    ):
        BeliefConfig(kind="hex")
    with pytest.raises(ConfigError, match="margin_m = -1.0: must be >= 0"):
        BeliefConfig(margin_m=-1.0)
    with pytest.raises(ConfigError, match="subsamples = 0: must be >= 1"):
        BeliefConfig(subsamples=0)


def test_priors(cloud):
    grid_belief = belief_prior(cloud, BeliefConfig(kind="grid", cell_m=50.0), batch_size=3)
    assert isinstance(grid_belief, GridBelief) and grid_belief.weights.shape[0] == 3
    np.testing.assert_allclose(probabilities(grid_belief)[2], histogram(cloud, grid_belief.grid))
    particles = belief_prior(cloud, BeliefConfig(kind="particles", cell_m=50.0), batch_size=3)
    assert isinstance(particles, ParticleBelief) and particles.weights.shape == (3, 5000)
    np.testing.assert_allclose(rasterise(particles)[1], histogram(cloud, particles.grid))
    assert sorted(map(tuple, particles.points_xy)) == sorted(map(tuple, cloud))


def _reference_cell_pod(points, a, b, sensor: Sensor, first_step: bool) -> np.ndarray:
    """Each cell's POD from its sub-sample points (n_cells, n_sub, 2), written out plainly."""
    n_cells, n_sub, _ = points.shape
    flat = points.reshape(-1, 2)
    if sensor.model == "inverse_cube":  # the mean POD of the points
        return _pod(flat, a, b, sensor).reshape(n_cells, n_sub).mean(axis=1)
    # definite range: one look per pass of the cell, p_d times its share within the swath
    reach = sensor.reach_m
    d = b - a
    r = points - a
    t = np.clip((r @ d) / (d @ d), 0.0, 1.0) if d @ d > 0 else np.zeros(r.shape[:2])
    touched = (np.linalg.norm(r - t[..., None] * d, axis=2) <= reach).any(axis=1)
    ongoing = (np.linalg.norm(r, axis=2) <= reach).any(axis=1) & (not first_step)
    if d @ d > 0:
        lateral = np.abs(r[..., 0] * d[1] - r[..., 1] * d[0]) / np.linalg.norm(d)
    else:
        lateral = np.linalg.norm(r, axis=2)
    share = (lateral <= reach).mean(axis=1)
    return np.where(touched & ~ongoing, sensor.detection_probability * share, 0.0)


def test_grid_update_is_bayes_rule_with_the_pod_of_each_cell(cloud):
    rng = np.random.default_rng(7)
    for sensor in (ROV_LIKE, VISUAL):
        belief = belief_prior(
            cloud, BeliefConfig(kind="grid", cell_m=40.0, subsamples=3), batch_size=6
        )
        grid = belief.grid
        start = rng.normal([1000.0, -500.0], 200.0, size=(6, 2))
        end = start + rng.normal(0.0, 60.0, size=(6, 2))
        end[0] = start[0]  # hovering
        first = np.array([True, False, True, False, False, False])
        before = probabilities(belief)
        found = update_belief(belief, start, end, sensor, first_step=first)
        xs, ys = grid.centres()
        offsets = (np.arange(3) + 0.5) / 3 * grid.cell_m - grid.cell_m / 2
        sub = np.stack(np.meshgrid(offsets, offsets, indexing="ij"), -1).reshape(-1, 2)
        centres = np.stack(np.meshgrid(xs, ys, indexing="ij"), -1).reshape(-1, 1, 2)
        for k in range(6):
            pod = _reference_cell_pod(centres + sub, start[k], end[k], sensor, first[k])
            cell_pod = np.minimum(pod.reshape(grid.shape), 1 - 1e-12)
            looked = (before[k] * cell_pod).sum()
            assert found[k] == pytest.approx(looked, rel=1e-12, abs=1e-15)
            expected = before[k] * (1 - cell_pod) / (1 - looked)
            np.testing.assert_allclose(probabilities(belief)[k], expected, rtol=1e-10, atol=1e-16)
        assert found.max() > 0.0


def test_the_update_touches_only_cells_the_swath_can_reach(cloud):
    belief = belief_prior(cloud, BeliefConfig(kind="grid", cell_m=40.0), batch_size=1)
    before = belief.weights.copy()
    start, end = np.array([[900.0, -500.0]]), np.array([[1100.0, -500.0]])
    update_belief(belief, start, end, ROV_LIKE)
    changed = np.argwhere(belief.weights[0] != before[0])
    xs, ys = belief.grid.centres()
    reach = ROV_LIKE.reach_m + belief.grid.cell_m
    assert changed.size > 0
    assert (np.abs(xs[changed[:, 0]] - 1000.0) <= 100.0 + reach).all()
    assert (np.abs(ys[changed[:, 1]] + 500.0) <= reach).all()


@pytest.mark.parametrize("sensor", [ROV_LIKE, VISUAL])
def test_the_particle_index_changes_which_particles_are_visited_not_the_update(cloud, sensor):
    rng = np.random.default_rng(4)
    beliefs = [
        belief_prior(cloud, BeliefConfig(kind="particles", index_split=split), batch_size=3)
        for split in (1, 4, 3)  # 3: index edges off the binary grid of the cells' edges
    ]
    assert beliefs[1].index_start.shape == (beliefs[1].grid.n_x * beliefs[1].grid.n_y * 16 + 1,)
    np.testing.assert_array_equal(rasterise(beliefs[0]), rasterise(beliefs[1]))
    here = rng.normal([1000.0, -500.0], 100.0, size=(3, 2))
    for _ in range(200):
        there = here + rng.normal(0.0, 30.0, size=(3, 2))
        found = [update_belief(b, here, there, sensor) for b in beliefs]
        np.testing.assert_allclose(found[1], found[0], rtol=1e-9, atol=1e-15)
        np.testing.assert_allclose(found[2], found[0], rtol=1e-9, atol=1e-15)
        here = there
    # the same weights, each split storing the particles in its own order
    for b in beliefs[1:]:
        np.testing.assert_allclose(rasterise(b), rasterise(beliefs[0]), rtol=1e-9, atol=1e-15)


@pytest.mark.parametrize("split", [1, 4, 7])
def test_the_particle_update_visits_every_particle_a_step_newly_covers(cloud, split):
    # A definite-range step after the first visits only index rows cut to its crescent; the
    # weights must be those of the look taken at every particle, to the bit.
    rng = np.random.default_rng(6)
    belief = belief_prior(cloud, BeliefConfig(kind="particles", index_split=split), 4)
    weights = belief.weights.copy()
    here = rng.normal([1000.0, -500.0], 150.0, size=(4, 2))
    for k in range(300):
        shape = k % 5  # any heading, along x, along y, nearly along x, hovering
        step = {0: rng.normal(0.0, 40.0, (4, 2)), 1: [[rng.normal(0.0, 60.0), 0.0]] * 4,
                2: [[0.0, rng.normal(0.0, 60.0)]] * 4, 3: [[50.0, 1e-8]] * 4,
                4: np.zeros((4, 2))}[shape]  # fmt: skip
        there = here + np.asarray(step)
        first = k % 50 == 0
        found = update_belief(belief, here, there, ROV_LIKE, first_step=first)
        for e in range(4):
            pod = np.minimum(_pod(belief.points_xy, here[e], there[e], ROV_LIKE, first_step=first),
                             1.0 - 1e-12)  # fmt: skip
            assert found[e] == pytest.approx(weights[e] @ pod / weights[e].sum(), rel=1e-9)
            weights[e] *= 1.0 - pod
        np.testing.assert_array_equal(belief.weights, weights)
        here = there


@pytest.mark.parametrize("kind", ["grid", "particles"])
@pytest.mark.parametrize("sensor", [ROV_LIKE.replace(detection_probability=1.0), VISUAL])
def test_total_probability_stays_one_over_thousands_of_updates(cloud, kind, sensor):
    rng = np.random.default_rng(3)
    belief = belief_prior(cloud, BeliefConfig(kind=kind, cell_m=50.0), batch_size=4)
    here = rng.normal([1000.0, -500.0], 100.0, size=(4, 2))
    for _ in range(3000):  # a random walk that keeps sweeping the same ground
        there = here + rng.normal(0.0, 40.0, size=(4, 2))
        found = update_belief(belief, here, there, sensor)
        assert ((found >= 0.0) & (found < 1.0)).all()
        here = there
    total = probabilities(belief).reshape(4, -1).sum(axis=1)
    np.testing.assert_allclose(total, 1.0, atol=1e-9)
    np.testing.assert_allclose(belief.weights.reshape(4, -1).sum(axis=1), belief.mass, rtol=1e-9)
    assert np.isfinite(belief.weights).all() and (belief.weights >= 0).all()


def test_a_miss_the_belief_calls_impossible_leaves_it_proper():
    # all the mass in one cell that a perfect sensor covers completely
    belief = belief_prior(
        np.full((10, 2), 5.0), BeliefConfig(kind="grid", cell_m=10.0, margin_m=0.0), 2
    )
    sensor = Sensor(altitude_m=50.0, beam_half_angle_deg=45.0, detection_probability=1.0)
    before = probabilities(belief).copy()
    found = update_belief(belief, np.zeros((2, 2)), np.ones((2, 2)), sensor, first_step=True)
    assert found == pytest.approx([1.0, 1.0], abs=1e-11)
    np.testing.assert_allclose(probabilities(belief), before, atol=1e-12)  # nothing to learn


def test_particle_belief_matches_the_truth_it_is_drawn_from(cloud):
    rng = np.random.default_rng(4)
    path = _lawnmower(np.array([1000.0, -500.0]), 500.0, 150.0, 35.0)
    belief = belief_prior(cloud, BeliefConfig(kind="particles", cell_m=50.0), batch_size=1)
    pos = _search(belief, path, ROV_LIKE)
    # exact expectation: the mean over particles of each one's probability to be found
    steps = [
        _pod(cloud, a, b, ROV_LIKE, first_step=k == 0)
        for k, (a, b) in enumerate(zip(path[:-1], path[1:]))
    ]
    assert pos == pytest.approx(np.mean(1 - np.prod(1 - np.array(steps), axis=0)), rel=1e-10)
    # and a Monte Carlo of true targets drawn from the cloud, with uniform draws
    targets = sample_targets(cloud, 20000, rng)
    found = np.zeros(len(targets), dtype=bool)
    for k, (a, b) in enumerate(zip(path[:-1], path[1:])):
        start, end = np.broadcast_to(a, targets.shape), np.broadcast_to(b, targets.shape)
        hit, _ = detect(targets, start, end, ROV_LIKE, rng.random(len(targets)), first_step=k == 0)
        found |= hit
    assert found.mean() == pytest.approx(pos, abs=0.015)


@pytest.mark.parametrize(
    ("sensor", "cell_m", "tolerance"),
    [(ROV_LIKE, 50.0, 0.01), (ROV_LIKE, 20.0, 0.01), (VISUAL, 15.0, 0.015)],
    ids=["definite-cell-W/2", "definite-cell-W/5", "inverse_cube-cell-W/5"],
)
@pytest.mark.parametrize("step_m", [8.0, 60.0])
def test_grid_agrees_with_the_exact_particle_form(cloud, sensor, cell_m, tolerance, step_m):
    path = _lawnmower(np.array([1000.0, -500.0]), 400.0, 100.0, step_m)
    grid_pos = _search(
        belief_prior(cloud, BeliefConfig(kind="grid", cell_m=cell_m), 1), path, sensor
    )
    particle_config = BeliefConfig(kind="particles", cell_m=50.0)
    particle_pos = _search(belief_prior(cloud, particle_config, 1), path, sensor)
    assert grid_pos == pytest.approx(particle_pos, abs=tolerance)


def test_rasterise_reset_and_segments_off_the_grid(cloud):
    for kind in ("grid", "particles"):
        belief = belief_prior(cloud, BeliefConfig(kind=kind, cell_m=50.0), batch_size=2)
        prior_raster = rasterise(belief).copy()
        segment = np.array([[950.0, -500.0], [950.0, -500.0]]), np.array([[1050.0, -500.0]] * 2)
        update_belief(belief, *segment, ROV_LIKE)
        raster = rasterise(belief)
        assert raster.shape == (2, belief.grid.n_x, belief.grid.n_y)
        np.testing.assert_allclose(raster.sum(axis=(1, 2)), 1.0)
        assert not np.allclose(raster, prior_raster)
        reset_belief(belief, [True, False])
        np.testing.assert_allclose(rasterise(belief)[0], prior_raster[0])
        assert not np.allclose(rasterise(belief)[1], prior_raster[1])
        far = np.full((2, 2), 1e7)
        weights = belief.weights.copy()
        assert (update_belief(belief, far, far + 10.0, ROV_LIKE) == 0.0).all()
        np.testing.assert_array_equal(belief.weights, weights)


def test_bad_input(cloud):
    belief = belief_prior(cloud, BeliefConfig(), batch_size=2)
    with pytest.raises(ValueError, match=r"seg_end: must have shape \(2, 2\)"):
        update_belief(belief, np.zeros((2, 2)), np.zeros((3, 2)), ROV_LIKE)
    with pytest.raises(ValueError, match="seg_start: must be finite"):
        update_belief(belief, np.full((2, 2), np.inf), np.zeros((2, 2)), ROV_LIKE)
    with pytest.raises(ValueError, match=r"first_step: must be a bool or have shape \(2,\)"):
        update_belief(belief, np.zeros((2, 2)), np.zeros((2, 2)), ROV_LIKE, first_step=[True])
    with pytest.raises(ValueError, match="batch_size = 0: must be >= 1"):
        belief_prior(cloud, BeliefConfig(), batch_size=0)
    with pytest.raises(ValueError, match=r"points_xy: must have shape \(N, 2\)"):
        belief_prior(np.zeros((0, 2)), BeliefConfig(), batch_size=1)
    with pytest.raises(ValueError, match="points_xy: must be finite"):
        grid_covering(np.array([[0.0, np.nan]]), 10.0, 0.0)
