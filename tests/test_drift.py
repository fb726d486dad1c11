"""The SPP drift kernel and its Monte Carlo: accuracy against scipy, physics, reproducibility."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from subsearch_env import ConfigError, load_scenario, simulate_drift
from subsearch_env.drift import drift_params, sample_release
from subsearch_env.drift.lanes import integrate
from subsearch_env.drift.physics import rhs
from subsearch_env.drift.step import STATUS_NAMES
from subsearch_env.ocean import build_ocean

SEAFLOOR, NEUTRAL = STATUS_NAMES.index("seafloor"), STATUS_NAMES.index("neutral")


@pytest.fixture(scope="module")
def ionian():
    return load_scenario("ionian")


def _quiet(scenario, **integration):
    """No white noise and no glide: the deterministic ODE that scipy can integrate too."""
    return scenario.replace(
        sea=scenario.sea.replace(seafloor_friction=2.0),
        uncertainty=scenario.uncertainty.replace(noise_intensity=0.0),
        integration=scenario.integration.replace(**integration),
    )


def _reference(params, state0, forcing, ocean, t_end, touchdown=True):
    def fun(t, y):
        return rhs(t, y.reshape(6, 1), forcing, params).ravel()

    def touch(t, y):
        return y[2] - float(ocean.depth_at(y[0], y[1]))

    touch.terminal, touch.direction = True, 1
    sol = solve_ivp(
        fun,
        (0.0, t_end),
        state0,
        method="DOP853",
        rtol=1e-10,
        atol=1e-9,
        events=touch if touchdown else None,
        dense_output=True,
    )
    return sol


@pytest.mark.parametrize("dynamics", ["physical", "paper"])
def test_touchdown_points_match_solve_ivp(ionian, dynamics: str) -> None:
    scenario = _quiet(ionian)
    scenario = scenario.replace(submersible=scenario.submersible.replace(dynamics=dynamics))
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    state0, forcing = sample_release(scenario, ocean, 4, np.random.default_rng(3))
    final, status, _, _ = integrate(state0, forcing, params, seed=0)
    assert np.all(status == SEAFLOOR)
    for n in range(4):
        sol = _reference(params, state0[n], forcing[n : n + 1], ocean, 40000.0)
        touchdown = sol.y_events[0][0][:3]
        drifted_m = np.linalg.norm(touchdown - state0[n, :3])
        assert np.linalg.norm(final[n, :3] - touchdown) < 1e-3 * drifted_m


def test_neutral_buoyancy_rest_matches_solve_ivp(ionian) -> None:
    # A light leak: heavier than water near the surface, neutral in the denser deep water.
    scenario = _quiet(ionian, dt_s=15.0)
    scenario = scenario.replace(submersible=scenario.submersible.replace(ingress_limit_m3=0.04))
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    state0, forcing = sample_release(scenario, ocean, 3, np.random.default_rng(5))
    final, status, t_rest, _ = integrate(state0, forcing, params, seed=0)
    assert np.all(status == NEUTRAL)
    sub = scenario.submersible
    for n in range(3):
        rho = float(ocean.density_at(*final[n, :3]))
        wet_mass = sub.mass_kg + sub.ingress_density_kgpm3 * sub.ingress_limit_m3
        assert rho * sub.displacement_m3 == pytest.approx(wet_mass, rel=2e-5)  # m + rho0 Vw = rho V
        sol = _reference(params, state0[n], forcing[n : n + 1], ocean, t_rest[n], touchdown=False)
        reference = sol.sol(t_rest[n])[:3]
        drifted_m = np.linalg.norm(reference - state0[n, :3])
        assert np.linalg.norm(final[n, :3] - reference) < 1e-3 * drifted_m


def test_never_below_the_seafloor_and_glides_downslope(ionian) -> None:
    held = simulate_drift(_quiet(ionian), 2000, seed=1)
    slippery = ionian.replace(sea=ionian.sea.replace(seafloor_friction=0.03))
    glided = simulate_drift(slippery.replace(uncertainty=_quiet(ionian).uncertainty), 2000, seed=1)
    ocean = build_ocean(ionian)
    for result in (held, glided):
        x, y, z = result.final_m.T
        seafloor = ocean.depth_at(x, y)
        assert np.all(z <= seafloor + 1e-6)
        on_floor = result.status == SEAFLOOR
        np.testing.assert_allclose(z[on_floor], seafloor[on_floor], atol=1e-6)
    # Same touchdowns (same seed), but a slippery seabed lets them slide into deeper water.
    assert glided.final_m[:, 2].mean() > held.final_m[:, 2].mean() + 5.0


@pytest.mark.parametrize("name", ["ionian", "caribbean"])
def test_seabed_slope_bounds_hold_between_any_two_points(name) -> None:
    """The lanes skip the seabed lookup while a clearance bound, summed from these slopes,
    keeps a particle above the log layer: the bound must hold for any two points."""
    scenario = load_scenario(name)
    ocean = build_ocean(scenario)
    c = drift_params(scenario, ocean).const
    rng = np.random.default_rng(0)
    (x_lo, x_hi), (y_lo, y_hi) = ocean.extent_m[:2], ocean.extent_m[2:]
    p = rng.uniform((x_lo, y_lo), (x_hi, y_hi), (20000, 2))
    q = p + rng.normal(0.0, 2000.0, p.shape)  # near pairs, where steep slopes matter
    q = np.clip(q, (x_lo, y_lo), (x_hi, y_hi))
    rise = np.abs(ocean.depth_at(q[:, 0], q[:, 1]) - ocean.depth_at(p[:, 0], p[:, 1]))
    bound = c.seabed_slope_x * np.abs(q[:, 0] - p[:, 0]) + c.seabed_slope_y * np.abs(
        q[:, 1] - p[:, 1]
    )
    assert np.all(rise <= bound + 1e-6)
    assert np.max(rise / np.maximum(bound, 1e-9)) > 0.5  # and it is not vacuous


def test_same_seed_same_bits_and_chunking_changes_nothing(ionian) -> None:
    a = simulate_drift(ionian, 3000, seed=7, n_trajectories=3)
    b = simulate_drift(ionian, 3000, seed=7, n_trajectories=3)
    for field in ("release_m", "final_m", "status", "time_to_rest_s", "steps"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    np.testing.assert_array_equal(a.trajectories_m, b.trajectories_m)
    c = simulate_drift(ionian, 3000, seed=8)
    assert not np.array_equal(a.final_m, c.final_m)

    ocean = build_ocean(ionian)
    params = drift_params(ionian, ocean)
    state0, forcing = sample_release(ionian, ocean, 40, np.random.default_rng(0))
    whole = integrate(state0, forcing, params, seed=11)
    part = integrate(state0[10:20], forcing[10:20], params, seed=11, first_index=10)
    for w, p in zip(whole, part):
        np.testing.assert_array_equal(w[10:20], p)


def test_result_summary_and_trajectories(ionian, tmp_path) -> None:
    result = simulate_drift(ionian, 500, seed=0, n_trajectories=4)
    summary = result.summary()
    assert summary["n_particles"] == 500 and summary["seed"] == 0
    assert sum(summary["rest_counts"].values()) == 500
    assert np.array(summary["covariance_xy_m2"]).shape == (2, 2)
    assert summary["radius_p95_m"] > 0 and summary["particle_steps"] == result.steps.sum()
    tracks = result.trajectories_m
    assert tracks.shape[0] == 4
    np.testing.assert_allclose(tracks[:, 0], result.release_m[:4])
    result.save(tmp_path)
    with np.load(tmp_path / "cloud.npz") as cloud:
        np.testing.assert_array_equal(cloud["final_m"], result.final_m)
    assert (tmp_path / "summary.json").is_file()


def test_paper_mode_monte_carlo_spreads_wider(ionian) -> None:
    paper = ionian.replace(uncertainty=ionian.uncertainty.replace(mode="paper"))
    wide = simulate_drift(paper, 2000, seed=0).summary()["radius_p95_m"]
    narrow = simulate_drift(ionian, 2000, seed=0).summary()["radius_p95_m"]
    assert wide > narrow  # currents of up to 1 m/s in any direction, per §7.4.1


@pytest.mark.parametrize("bad", [0, -5, 2.5, True])
def test_particle_count_must_be_a_positive_integer(ionian, bad) -> None:
    with pytest.raises(ConfigError, match="n_particles"):
        simulate_drift(ionian, bad)
