"""Sensor models: swath and sweep width, lateral-range curves, step-size independence, Koopman."""

import math

import numpy as np
import pytest
from scipy import integrate

from subsearch_env.config import ConfigError
from subsearch_env.search.sensors import (
    Sensor,
    detect,
    inverse_cube_sweep_width_m,
    numeric_sweep_width_m,
)

ROV_LIKE = Sensor(altitude_m=20.0, beam_half_angle_deg=70.0, detection_probability=0.95)
VISUAL = Sensor(model="inverse_cube", altitude_m=10.0, beam_half_angle_deg=45.0)


def _along(targets: np.ndarray, path: np.ndarray, sensor: Sensor, *, first: bool = True):
    """POD of each target per step of a polyline path: (n_steps, n_targets)."""
    return np.array(
        [
            _pod(targets, a, b, sensor, first_step=first and k == 0)
            for k, (a, b) in enumerate(zip(path[:-1], path[1:]))
        ]
    )


def _pod(targets: np.ndarray, a, b, sensor: Sensor, *, first_step: bool = False) -> np.ndarray:
    """POD of each target for one step a -> b shared by all of them."""
    n = targets.shape[0]
    start, end = np.broadcast_to(a, (n, 2)), np.broadcast_to(b, (n, 2))
    return detect(targets, start, end, sensor, np.zeros(n), first_step=first_step)[1]


def test_swath_and_sweep_width():
    assert ROV_LIKE.swath_width_m == pytest.approx(2 * 20.0 * math.tan(math.radians(70.0)))
    assert ROV_LIKE.sweep_width_m == pytest.approx(0.95 * ROV_LIKE.swath_width_m)
    assert numeric_sweep_width_m(ROV_LIKE) == pytest.approx(ROV_LIKE.sweep_width_m, rel=1e-9)
    assert ROV_LIKE.reach_m == pytest.approx(ROV_LIKE.swath_width_m / 2)


@pytest.mark.parametrize("detection_probability", [0.3, 1.0])
@pytest.mark.parametrize("cutoff_factor", [1.5, 3.0, 20.0])
def test_cut_inverse_cube_curve_has_the_devices_sweep_width(detection_probability, cutoff_factor):
    sensor = VISUAL.replace(detection_probability=detection_probability)
    sensor = sensor.replace(cutoff_factor=cutoff_factor)
    assert numeric_sweep_width_m(sensor) == pytest.approx(sensor.sweep_width_m, rel=1e-9)
    assert sensor.reach_m == pytest.approx(cutoff_factor * sensor.swath_width_m / 2)
    assert sensor.lateral_range(0.0) == 1.0
    assert sensor.lateral_range(sensor.reach_m) == 0.0


def test_uncut_inverse_cube_sweep_width_analytic_and_numeric():
    q = 123.0
    numeric = 2 * integrate.quad(lambda x: -math.expm1(-2 * q / x**2), 0, np.inf)[0]
    assert inverse_cube_sweep_width_m(q) == pytest.approx(numeric, rel=1e-8)
    # the calibrated hazard tends to the uncut law's as the cut-off moves out
    uncut = [
        inverse_cube_sweep_width_m(VISUAL.replace(cutoff_factor=f).hazard_m2)
        for f in (2.0, 10.0, 100.0)
    ]
    gaps = np.abs(np.array(uncut) / VISUAL.sweep_width_m - 1.0)
    assert gaps[0] > gaps[1] > gaps[2] and gaps[2] < 0.01


@pytest.mark.parametrize("sensor", [ROV_LIKE, VISUAL], ids=["definite", "inverse_cube"])
@pytest.mark.parametrize("step_m", [0.7, 13.0, 400.0])
def test_a_straight_track_gives_the_lateral_range_curve_at_any_step(sensor, step_m):
    lateral = np.linspace(-1.2 * sensor.reach_m, 1.2 * sensor.reach_m, 97)
    targets = np.column_stack([np.full_like(lateral, 3.1), lateral])
    half_length_m = 2.0 * sensor.reach_m + 1000.0
    x = np.linspace(-half_length_m, half_length_m, round(2 * half_length_m / step_m) + 1)
    pods = _along(targets, np.column_stack([x, np.zeros_like(x)]), sensor)
    found = 1.0 - np.prod(1.0 - pods, axis=0)
    np.testing.assert_allclose(found, sensor.lateral_range(lateral), atol=1e-12)
    if sensor.model == "definite_range":  # one look per pass, never two
        assert ((pods > 0).sum(axis=0) == (np.abs(lateral) <= sensor.reach_m)).all()


def test_definite_range_leaves_no_gaps_at_turns_and_looks_once_per_pass():
    rng = np.random.default_rng(5)
    sensor = ROV_LIKE.replace(detection_probability=1.0)
    # a jagged path: straight runs and hairpin turns, steps from 1 m to 80 m
    headings = np.cumsum(rng.choice([0.0, 2.6, -2.6, 1.2], size=60))
    legs = np.column_stack([np.cos(headings), np.sin(headings)]) * rng.uniform(1, 80, (60, 1))
    path = np.vstack([[0.0, 0.0], np.cumsum(legs, axis=0)])
    targets = rng.uniform(path.min(0) - 80.0, path.max(0) + 80.0, size=(1500, 2))
    looks = (_along(targets, path, sensor) > 0).sum(axis=0)
    # the footprint's centre along the path, finely: each entry into the footprint is a pass
    t = np.linspace(0.0, 1.0, 50, endpoint=False)
    dense = path[:-1, None, :] + t[None, :, None] * np.diff(path, axis=0)[:, None, :]
    dense = np.vstack([dense.reshape(-1, 2), path[-1:]])
    inside = np.linalg.norm(targets[None, :, :] - dense[:, None, :], axis=2) <= sensor.reach_m
    passes = inside[0] + (~inside[:-1] & inside[1:]).sum(axis=0)
    assert (looks[passes == 0] == 0).all()
    assert (looks[passes > 0] > 0).all()  # no gaps
    assert np.mean(looks == passes) > 0.995  # one look per pass (bar grazing passes)


@pytest.mark.parametrize(
    "sensor",
    [
        Sensor(altitude_m=10.0, beam_half_angle_deg=45.0, detection_probability=1.0),
        Sensor(altitude_m=10.0, beam_half_angle_deg=45.0, detection_probability=0.6),
        VISUAL.replace(detection_probability=0.8),
    ],
    ids=["definite", "definite_pd0.6", "inverse_cube"],
)
def test_koopman_random_search(sensor):
    """Random search of a uniform prior: POD = 1 - exp(-W L / A) (torus, no edges)."""
    rng = np.random.default_rng(11)
    side_m, leg_m, n = 2000.0, 400.0, 10000
    legs = round(side_m**2 / (sensor.sweep_width_m * leg_m))  # W L / A = 1
    targets = rng.uniform(0.0, side_m, size=(n, 2))
    missed = np.ones(n)
    for _ in range(legs):
        start = rng.uniform(0.0, side_m, 2)
        heading = rng.uniform(0.0, 2.0 * math.pi)
        end = start + leg_m * np.array([math.cos(heading), math.sin(heading)])
        middle = 0.5 * (start + end)
        nearest = (targets - middle + side_m / 2) % side_m - side_m / 2 + middle
        missed *= 1.0 - _pod(nearest, start, end, sensor)
    effort = legs * sensor.sweep_width_m * leg_m / side_m**2
    assert 1.0 - missed.mean() == pytest.approx(1.0 - math.exp(-effort), abs=0.015)


def test_detect_draws_against_the_pod():
    n = 5
    targets = np.column_stack([np.zeros(n), [0.0, 10.0, 50.0, 60.0, 200.0]])
    start, end = np.full((n, 2), [-100.0, 0.0]), np.full((n, 2), [100.0, 0.0])
    detected, pod = detect(targets, start, end, ROV_LIKE, np.array([0.9, 0.96, 0.5, 0.0, 0.0]))
    np.testing.assert_allclose(pod, [0.95, 0.95, 0.95, 0.0, 0.0])
    assert detected.tolist() == [True, False, True, False, False]


def test_first_step_and_hovering():
    here = np.zeros((1, 2))
    near = np.array([[5.0, 0.0]])
    assert detect(near, here, here, ROV_LIKE, [0.0], first_step=True)[1][0] == 0.95
    assert detect(near, here, here, ROV_LIKE, [0.0])[1][0] == 0.0  # already looked at
    assert detect(near, here, here, VISUAL, [0.0], first_step=True)[1][0] == 0.0  # no track


def test_a_definite_range_step_newly_covers_its_capsule_less_the_disc_at_its_start():
    # the reference is the geometry itself: distance to the segment through its clamped
    # projection, and to seg_start
    rng = np.random.default_rng(5)
    reach = ROV_LIKE.reach_m
    for _ in range(200):
        a = rng.normal(0.0, 50.0, 2)
        kind = rng.integers(4)
        d = {0: rng.normal(0.0, 40.0, 2), 1: np.array([rng.normal(0.0, 40.0), 0.0]),
             2: np.array([0.0, rng.normal(0.0, 40.0)]), 3: np.zeros(2)}[kind]  # fmt: skip
        targets = a + rng.uniform(-2.0 * reach, 2.0 * reach, (500, 2)) + d * rng.random((500, 1))
        r = targets - a
        t = np.clip(r @ d / (d @ d), 0.0, 1.0) if d @ d > 0 else np.zeros(len(r))
        near = np.hypot(*(r - t[:, None] * d).T) <= reach
        in_view = np.hypot(*r.T) <= reach
        for first in (False, True):
            pod = _pod(targets, a, a + d, ROV_LIKE, first_step=first)
            expected = near & (first | ~in_view)
            np.testing.assert_array_equal(pod, np.where(expected, 0.95, 0.0))


def test_inverse_cube_on_and_near_the_track_is_finite():
    start, end = np.array([[0.0, 0.0]] * 3), np.array([[10.0, 0.0]] * 3)
    targets = np.array([[5.0, 0.0], [12.0, 0.0], [12.0, 1e-9]])
    pod = detect(targets, start, end, VISUAL, np.zeros(3))[1]
    assert pod[0] == 1.0  # the track runs through it
    assert 0.0 < pod[1] < 1.0 and pod[2] == pytest.approx(pod[1], rel=1e-9)  # no cancellation
    hazard = VISUAL.hazard_m2 * (1 / (2 * 2.0**2) - 1 / (2 * 12.0**2))  # integral of ds / s^3
    assert pod[1] == pytest.approx(1 - math.exp(-hazard))


def test_bad_shapes_are_refused():
    with pytest.raises(ValueError, match=r"seg_start: must have shape \(2, 2\)"):
        detect(np.zeros((2, 2)), np.zeros((3, 2)), np.zeros((2, 2)), ROV_LIKE, np.zeros(2))
    with pytest.raises(ValueError, match=r"u: must have shape \(2,\)"):
        detect(np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 2)), ROV_LIKE, np.zeros(3))
    with pytest.raises(ValueError, match="target_xy: must be finite"):
        detect(np.full((1, 2), np.nan), np.zeros((1, 2)), np.zeros((1, 2)), ROV_LIKE, [0.0])


@pytest.mark.parametrize(
    ("field", "value", "message"),
    [
        ("altitude_m", 0.0, "altitude_m = 0.0: must be > 0"),
        ("altitude_m", -3.0, "altitude_m = -3.0: must be > 0"),
        ("beam_half_angle_deg", 0.0, "beam_half_angle_deg = 0.0: must be > 0"),
        ("beam_half_angle_deg", 90.0, "beam_half_angle_deg = 90.0: must be < 90"),
        ("detection_probability", 0.0, "detection_probability = 0.0: must be >= 0.01"),
        ("cutoff_factor", 1.0, "cutoff_factor = 1.0: must be >= 1.5"),
        ("model", "radar", "model = 'radar': must be one of"),
    ],
)
def test_bad_sensor_values(field, value, message):
    with pytest.raises(ConfigError, match=message):
        Sensor(**{field: value})
