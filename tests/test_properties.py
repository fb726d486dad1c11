"""Properties over random valid scenarios and random actions (Hypothesis).

Each example draws a shipped sea and a few of its fields within their valid ranges, and the
drift or an episode of the env on it: no particle rests below the seafloor, everything is
finite, the belief's weights sum to its mass (a normalised belief of 1 +- 1e-9), the
probability of success never falls, and a device never outruns its cruise speed. Particle
counts and examples are capped to keep the file within a few tens of seconds once compiled.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from subsearch_env import load_scenario
from subsearch_env.config import ConfigError
from subsearch_env.drift import simulate_drift
from subsearch_env.drift.step import STATUS_NAMES
from subsearch_env.envs import SubSearchEnv
from subsearch_env.envs.types import XY_M, Agent, Device
from subsearch_env.ocean import build_ocean, validate_scenario
from subsearch_env.ocean.currents import bottom_friction_velocity_mps
from subsearch_env.scenario import Scenario

LEFT_GRID = STATUS_NAMES.index("left_grid")
SHIPPED = {name: load_scenario(name) for name in ("ionian", "caribbean", "ionian_random")}
PROPERTY = settings(
    max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow], print_blob=True
)
MAX_STEPS = 300  # an episode's decisions checked (endurance ends most before)


def _angle() -> st.SearchStrategy[float]:
    return st.floats(0.0, 359.9)


@st.composite
def scenarios(draw: st.DrawFn, seas: tuple[str, ...] = ("ionian", "caribbean")) -> Scenario:
    """A shipped scenario with its weather, seabed, hull flooding and loss drawn anew."""
    base = SHIPPED[draw(st.sampled_from(seas))]
    sea = base.sea.replace(
        wind=base.sea.wind.replace(
            speed_10m_mps=draw(st.floats(0.0, 25.0)), from_deg=draw(_angle())
        ),
        current=base.sea.current.replace(
            speed_mps=draw(st.floats(0.0, 1.5)), toward_deg=draw(_angle())
        ),
        seafloor_friction=draw(st.floats(0.02, 2.0)),
    )
    scenario = base.replace(
        sea=sea,
        submersible=base.submersible.replace(ingress_limit_m3=draw(st.floats(0.0, 1.0))),
        loss=base.loss.replace(
            last_known_depth_m=draw(st.floats(0.0, 400.0)),
            heading_deg=draw(_angle()),
            time_since_contact_s=draw(st.floats(0.0, 7200.0)),
        ),
        uncertainty=base.uncertainty.replace(mode=draw(st.sampled_from(["physical", "paper"]))),
        integration=base.integration.replace(dt_s=draw(st.floats(5.0, 60.0))),
    )
    try:
        validate_scenario(scenario)
    except ConfigError:  # e.g. a loss point the drawn sea puts on land: not a valid scenario
        assume(False)
    return scenario


@PROPERTY
@given(scenario=scenarios(), particles=st.integers(50, 200), seed=st.integers(0, 2**32))
def test_drift_rests_on_or_above_the_seafloor_and_is_finite(
    scenario: Scenario, particles: int, seed: int
) -> None:
    result = simulate_drift(scenario, particles, seed, n_trajectories=2)
    assert np.isfinite(result.final_m).all() and np.isfinite(result.release_m).all()
    assert np.isfinite(result.time_to_rest_s).all() and (result.time_to_rest_s >= 0).all()
    inside = result.status != LEFT_GRID  # the bathymetry has no depth beyond its grid
    x, y, z = result.final_m[inside].T
    seafloor_m = build_ocean(scenario).depth_at(x, y)
    assert np.all(z <= seafloor_m + 1e-6), float(np.max(z - seafloor_m))
    assert np.all(z >= -1e-6)  # nor above the sea surface
    assert sum(result.rest_counts().values()) == particles


@st.composite
def env_setups(draw: st.DrawFn) -> dict[str, Any]:
    """The config of an env on a drawn scenario (a randomised one among them)."""
    randomised = draw(st.booleans()) and draw(st.booleans())  # a quarter: many variant clouds
    scenario = SHIPPED["ionian_random"] if randomised else draw(scenarios())
    if randomised:
        variants = scenario.randomisation.replace(variants=draw(st.integers(1, 4)))
        scenario = scenario.replace(randomisation=variants)
    action_type = draw(st.sampled_from(["continuous", "discrete"]))
    return {
        "scenario": scenario,
        "device": draw(st.sampled_from(["rov", "auv", "sonar"])),
        "decision_interval_s": draw(st.floats(30.0, 1800.0)),
        "sub_steps": draw(st.integers(1, 8)),
        "action_type": action_type,
        "belief": {
            "kind": draw(st.sampled_from(["auto", "grid", "particles"])),
            "cell_m": draw(st.floats(50.0, 300.0)),
        },
        "cloud_particles": draw(st.integers(100, 200)),
        "cloud_seed": draw(st.integers(0, 2**32)),
    }


def _actions(draw: st.DrawFn, discrete: bool) -> list[Any]:
    """A cycle of actions: anywhere within the space and, for velocities, finite values
    beyond it (clipped by the env)."""
    if discrete:
        return draw(st.lists(st.integers(0, 8), min_size=1, max_size=12))
    speed = st.one_of(st.floats(-1.0, 1.0), st.floats(-1e6, 1e6), st.sampled_from([0.0, -0.0]))
    pairs = st.lists(st.tuples(speed, speed), min_size=1, max_size=12)
    return [np.array(pair, dtype=np.float32) for pair in draw(pairs)]


@PROPERTY
@given(setup=env_setups(), seed=st.integers(0, 2**32), data=st.data())
def test_an_episode_keeps_its_invariants(setup: dict[str, Any], seed: int, data: Any) -> None:
    env = SubSearchEnv(**setup)
    cycle = _actions(data.draw, setup["action_type"] == "discrete")
    engine = env.engine
    s, cruise_mps = engine.state, float(engine.params.agent[0, 0, Agent.SPEED_MPS])
    interval_s = setup["decision_interval_s"]
    obs, info = env.reset(seed=seed)
    assert np.isfinite(obs).all() and info["probability_of_success"] == 0.0
    position = s.device[0, 0, XY_M].copy()
    pos = 0.0
    for step in range(MAX_STEPS):
        obs, reward, terminated, truncated, info = env.step(cycle[step % len(cycle)])
        assert np.isfinite(obs).all() and env.observation_space.contains(obs)
        assert math.isfinite(reward)
        for key, value in info.items():
            if key != "found_at_s":
                assert math.isfinite(value), (key, value)
        assert np.isfinite(s.device).all()
        # the belief's weights sum to its mass Z: normalised, 1 +- 1e-9
        weights = s.particle_weights[0] if engine.particles else s.raster[0]
        assert abs(weights.sum() / s.mass[0] - 1.0) <= 1e-9
        assert abs(s.raster[0].sum() / s.mass[0] - 1.0) <= 1e-9
        assert (weights >= 0).all() and s.mass[0] > 0
        # the probability of success never falls, and stays a probability
        assert pos <= info["probability_of_success"] <= 1.0
        pos = info["probability_of_success"]
        # the device moves at most at cruise speed
        moved_m = float(np.hypot(*(s.device[0, 0, XY_M] - position)))
        assert moved_m <= cruise_mps * interval_s * (1 + 1e-9) + 1e-6, (moved_m, cruise_mps)
        assert s.device[0, 0, Device.SPEED_MPS] <= cruise_mps * (1 + 1e-9)
        position = s.device[0, 0, XY_M].copy()
        if terminated or truncated:
            break
    found_at = info["found_at_s"][0]
    assert found_at == math.inf or (info["found"] and math.isfinite(found_at))


def test_a_current_too_slow_for_a_log_layer_has_none() -> None:
    """A current of 1e-300 m/s, which the drift strategy draws: eq 6's fixed point would take
    the log of a number below 1 and fail; there is no log layer instead."""
    assert bottom_friction_velocity_mps(1e-300, 20.0) == 0.0
    assert bottom_friction_velocity_mps(1e-6, 20.0) > 0.0
    ionian = SHIPPED["ionian"]
    still = ionian.replace(
        sea=ionian.sea.replace(current=ionian.sea.current.replace(speed_mps=1e-300))
    )
    assert np.isfinite(simulate_drift(still, 50, 0).final_m).all()
