"""The convoy Monte Carlo and the added-mass interaction of eqs 19-23."""

from __future__ import annotations

import math

import numpy as np
import pytest

import subsearch_env as ss
from subsearch_env import ConfigError
from subsearch_env.drift.interaction import (
    ConvoyConfig,
    _integrate_convoy,
    _line_astern,
    added_mass_coupling,
    equivalent_radius_m,
    interaction_energy,
    interaction_forces,
    joint_resting_cloud,
    simulate_convoy,
)
from subsearch_env.drift.lanes import integrate
from subsearch_env.drift.montecarlo import drift_params, sample_release
from subsearch_env.drift.step import STATUS_SEAFLOOR
from subsearch_env.ocean import build_ocean

RHO = 1028.0
A = equivalent_radius_m(16.53)  # the default hull: ~1.58 m
OFF = ConvoyConfig(interaction=False)


@pytest.fixture(scope="module")
def scenario() -> ss.Scenario:
    return ss.load_scenario("ionian")


def test_coupling_has_lambs_values_and_decays_as_the_cube() -> None:
    kappa = math.pi * RHO * A**6
    c = 10.0
    block = added_mass_coupling([c, 0.0, 0.0], A, RHO)
    # two spheres in tandem carry less fluid (-2 kappa / c^3), abreast more (+kappa / c^3)
    np.testing.assert_allclose(np.diag(block), kappa / c**3 * np.array([-2.0, 1.0, 1.0]))
    np.testing.assert_allclose(block, block.T)
    far = added_mass_coupling([0.0, 2 * c, 0.0], A, RHO)
    assert far[1, 1] == pytest.approx(block[0, 0] / 8.0)
    # held at its contact value inside a_alpha + a_beta
    np.testing.assert_allclose(
        added_mass_coupling([A, 0, 0], A, RHO), added_mass_coupling([2 * A, 0, 0], A, RHO)
    )


def test_forces_are_lagranges_equation_of_the_energy() -> None:
    """Eq 21, F = -d/dt dT/dU + dT/dx, by finite differences of eq 20's T along a trajectory."""
    start = np.array([[0.0, 0.0, 0.0], [6.0, 2.0, 1.0], [-3.0, 5.0, -2.0]])
    rng = np.random.default_rng(0)
    v0, acc, jerk = rng.normal(0, 1, (3, 3)), rng.normal(0, 0.3, (3, 3)), rng.normal(0, 0.1, (3, 3))

    def x(t: float) -> np.ndarray:
        return start + v0 * t + acc * t**2 / 2 + jerk * t**3 / 6

    def u(t: float) -> np.ndarray:
        return v0 + acc * t + jerk * t**2 / 2

    def gradient(t: float, of_velocity: bool) -> np.ndarray:
        h, out = 1e-5, np.zeros((3, 3))
        for idx in np.ndindex(3, 3):
            e = np.zeros((3, 3))
            e[idx] = h
            dx, du = (0.0, e) if of_velocity else (e, 0.0)
            up = interaction_energy(x(t) + dx, u(t) + du, A, RHO)
            down = interaction_energy(x(t) - dx, u(t) - du, A, RHO)
            out[idx] = (up - down) / (2 * h)
        return out

    t, dt = 0.3, 1e-4
    lagrange = -(gradient(t + dt, True) - gradient(t - dt, True)) / (2 * dt) + gradient(t, False)
    forces = interaction_forces(x(t), u(t), acc + jerk * t, A, RHO)
    np.testing.assert_allclose(forces, lagrange, rtol=1e-6, atol=1e-6 * np.abs(forces).max())


def test_hulls_moving_together_repel_in_line_and_attract_abreast() -> None:
    still = np.zeros((2, 3))
    together = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    in_line = interaction_forces([[0, 0, 0], [10, 0, 0]], together, still, A, RHO)
    abreast = interaction_forces([[0, 0, 0], [0, 10, 0]], together, still, A, RHO)
    assert in_line[0, 0] < 0.0 < in_line[1, 0]  # pushed apart along x
    assert abreast[0, 1] > 0.0 > abreast[1, 1]  # pulled together along y
    np.testing.assert_allclose(in_line.sum(axis=0), 0.0, atol=1e-12)


def test_without_coupling_each_vehicle_is_the_single_vehicle_kernel(
    scenario: ss.Scenario,
) -> None:
    n, k, seed = 64, 3, 4
    convoy = simulate_convoy(scenario, n, k, seed, OFF)
    rng = np.random.default_rng(seed)
    leaders, forcing = sample_release(scenario, build_ocean(scenario), n, rng)
    noise_seed = int(rng.integers(0, 2**62))
    state0 = _line_astern(scenario, leaders, k, OFF.spacing_m).reshape(-1, 6)
    final, status, t_rest, _ = integrate(
        state0, np.repeat(forcing, k, axis=0), drift_params(scenario), noise_seed
    )
    np.testing.assert_allclose(convoy.final_m.reshape(-1, 3), final[:, :3], rtol=0, atol=1e-6)
    np.testing.assert_array_equal(convoy.status.ravel(), status)
    np.testing.assert_allclose(convoy.time_to_rest_s.ravel(), t_rest, rtol=1e-12)
    # one vehicle is simulate_drift's particle cloud itself
    alone = simulate_convoy(scenario, n, 1, seed)
    np.testing.assert_allclose(
        alone.final_m[:, 0], ss.simulate_drift(scenario, n, seed).final_m, rtol=0, atol=1e-6
    )


def test_convoy_release_and_coupling_strength(scenario: ss.Scenario) -> None:
    n = 48
    coupled = simulate_convoy(scenario, n, 2, seed=1)
    assert coupled.final_m.shape == (n, 2, 3) and coupled.status.shape == (n, 2)
    gap = np.linalg.norm(np.diff(coupled.release_m[:, :, :2], axis=1)[:, 0], axis=1)
    np.testing.assert_allclose(gap, 15.0)
    np.testing.assert_allclose(coupled.release_m[:, 0, 2], coupled.release_m[:, 1, 2])
    again = simulate_convoy(scenario, n, 2, seed=1)
    np.testing.assert_array_equal(coupled.final_m, again.final_m)

    def shift_m(spacing_m: float) -> float:
        on = simulate_convoy(scenario, n, 2, 1, ConvoyConfig(spacing_m=spacing_m))
        off = simulate_convoy(scenario, n, 2, 1, ConvoyConfig(spacing_m, interaction=False))
        return float(np.linalg.norm(on.final_m - off.final_m, axis=-1).mean())

    close, apart = shift_m(5.0), shift_m(40.0)
    assert 0.0 < apart < close
    assert close < 50.0  # the coupling nudges a drift of kilometres, it does not take it over


def test_an_unresolved_close_encounter_is_substepped_not_run_away(scenario: ss.Scenario) -> None:
    """Two hulls 0.5 m apart (inside contact) sinking in tandem at 3 m/s, in full 15 s steps: a
    single split kick of the flow term is several times their speed. Unresolved, the kicks fed
    on each other to overflow (ZeroDivisionError in the kernel); resolved, the pair repels, sinks
    and rests on the seabed within tens of metres of where the uncoupled pair does."""
    ocean = build_ocean(scenario)
    params = drift_params(scenario, ocean)
    const = params.const._replace(first_step_s=params.const.dt_s)
    leader, forcing = sample_release(scenario, ocean, 1, np.random.default_rng(0))
    state0 = np.repeat(leader[:, None, :], 2, axis=1)
    state0[0, :, 3:6] = [0.0, 0.0, 3.0]
    state0[0, 1, 2] += 0.5
    tables = (params.depth_m, params.density_kgpm3, params.currents_mps, const, 7, A)
    final, status, t_rest = _integrate_convoy(state0.copy(), forcing, *tables, True)
    apart, _, apart_rest = _integrate_convoy(state0.copy(), forcing, *tables, False)
    assert np.isfinite(final).all() and np.isfinite(t_rest).all()
    np.testing.assert_array_equal(status, STATUS_SEAFLOOR)
    np.testing.assert_array_equal(final[..., 3:], 0.0)  # at rest on the bed
    seabed_m = ocean.depth_at(final[0, :, 0], final[0, :, 1])
    np.testing.assert_allclose(final[0, :, 2], seabed_m, rtol=1e-9)
    assert np.linalg.norm(final[..., :3] - apart[..., :3], axis=-1).max() < 50.0
    assert np.abs(t_rest - apart_rest).max() < 300.0


def test_joint_cloud_is_cached_and_read_only(scenario: ss.Scenario) -> None:
    cloud = joint_resting_cloud(scenario, 40, 3, 0, ConvoyConfig())
    assert cloud.shape == (40, 3, 2) and not cloud.flags.writeable
    assert joint_resting_cloud(scenario, 40, 3, 0, ConvoyConfig()) is cloud


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"n_samples": 0, "n_vehicles": 2}, r"n_samples = 0: must be an integer >= 1"),
        ({"n_samples": 4, "n_vehicles": 0}, r"n_vehicles = 0: must be an integer >= 1"),
        ({"n_samples": 4, "n_vehicles": 2.0}, r"n_vehicles = 2.0: must be an integer"),
        (
            {"n_samples": 4, "n_vehicles": 64, "convoy": ConvoyConfig(spacing_m=1000.0)},
            r"n_vehicles = 64: a convoy 1000 m apart reaches land or the edge",
        ),
    ],
)
def test_bad_input_fails_clearly(scenario: ss.Scenario, kwargs: dict, message: str) -> None:
    with pytest.raises(ConfigError, match=message):
        simulate_convoy(scenario, **kwargs)


def test_convoy_config_is_validated() -> None:
    with pytest.raises(ConfigError, match=r"spacing_m = 0.0: must be > 0"):
        ConvoyConfig(spacing_m=0.0)
