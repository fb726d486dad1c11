"""EWM-TOPSIS (paper §4.3, Algorithm 1) and the shipped device matrix against Table 2."""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from subsearch_env.search.devices import CRITERIA, load_devices, rank_devices
from subsearch_env.search.topsis import ZeroSpreadWarning, ewm_topsis

# Table 2 as printed: rows sonar, ROV, AUV; columns C_i1..C_i5 (C_i5 has two decimals)
TABLE_2 = {
    "sonar": (0.0074, 0.0074, 0.3333, 0.3019, 0.34),
    "rov": (0.2481, 0.2481, 0.3333, 0.3396, 0.32),
    "auv": (0.7444, 0.7444, 0.3333, 0.3585, 0.34),
}
TABLE_2_DECIMALS = (4, 4, 4, 4, 2)
# §4.1's eight candidates in its order
PAPER_ORDER = ("sonar", "uav", "ir_camera", "helicopter", "lifeboat", "rov", "gps_locator", "auv")


def test_shipped_raw_values_reproduce_table_2():
    # Table 2's rows are the raw values normalised to sum 1 over the three selected devices
    catalogue = load_devices()
    raw = np.array([catalogue.get(name).criteria_values for name in TABLE_2])
    shares = raw / raw.sum(axis=0)
    for row, name in zip(shares, TABLE_2):
        printed = [round(v, d) for v, d in zip(row, TABLE_2_DECIMALS)]
        assert printed == pytest.approx(TABLE_2[name], abs=1e-12), name


def test_shipped_matrix_selects_the_papers_three_in_its_order():
    result = rank_devices()
    assert result.alternatives == PAPER_ORDER
    assert result.ranking[:3] == ("rov", "sonar", "auv")  # §7.3 and the abstract
    assert result.weights.sum() == pytest.approx(1.0)
    assert (result.weights > 0).all()
    assert ((result.closeness > 0) & (result.closeness < 1)).all()
    assert result.criteria == tuple(c.field for c in CRITERIA)


def test_algorithm_1_step_by_step_on_a_small_matrix():
    # 3 alternatives; criterion 1 a cost, criterion 2 a benefit
    c = [[10.0, 1.0], [20.0, 3.0], [40.0, 2.0]]
    result = ewm_topsis(c, benefit=[False, True])
    z = np.array([[1.0, 0.0], [2.0 / 3.0, 1.0], [0.0, 0.5]])  # cost flipped: cheapest -> 1
    np.testing.assert_allclose(result.normalised, z)
    p = z / z.sum(axis=0)
    entropy = [
        -sum(v * math.log(v) for v in p[:, j] if v > 0) / math.log(3)  # 0 ln 0 = 0, m = 3
        for j in range(2)
    ]
    np.testing.assert_allclose(result.entropy, entropy)
    weights = (1 - np.array(entropy)) / (1 - np.array(entropy)).sum()
    np.testing.assert_allclose(result.weights, weights)
    d_plus = np.sqrt((weights * (z - 1) ** 2).sum(axis=1))
    d_minus = np.sqrt((weights * z**2).sum(axis=1))
    np.testing.assert_allclose(result.distance_ideal, d_plus)
    np.testing.assert_allclose(result.distance_anti_ideal, d_minus)
    np.testing.assert_allclose(result.closeness, d_minus / (d_plus + d_minus))
    assert result.ranking == ("A2", "A1", "A3")
    assert result.rank("A2") == 1


def test_a_cost_criterion_ranks_low_values_first():
    values = [[3.0], [1.0], [2.0]]
    assert ewm_topsis(values, [True], ["a", "b", "c"]).ranking == ("a", "c", "b")
    assert ewm_topsis(values, [False], ["a", "b", "c"]).ranking == ("b", "c", "a")


def test_entropy_of_a_criterion_that_singles_out_one_alternative_is_zero():
    result = ewm_topsis([[0.0, 1.0], [0.0, 2.0], [5.0, 3.0]], [True, True])
    assert result.entropy[0] == 0.0  # p = (0, 0, 1): all 0 ln 0 terms
    assert result.weights[0] > result.weights[1]


@settings(max_examples=40, deadline=None)
@given(
    st.lists(st.tuples(*(st.integers(0, 10**6) for _ in range(3))), min_size=3, max_size=8),
    st.floats(1e-3, 1e3),
    st.floats(0.0, 1e3),
)
def test_result_is_invariant_to_the_units_and_origin_of_a_criterion(rows, scale, offset):
    c = np.array(rows, dtype=float)
    assume((np.ptp(c, axis=0) > 0).all())
    rescaled = c * [scale, 1.0, 1.0] + [0.0, offset, 0.0]  # min-max normalisation forgets both
    a = ewm_topsis(c, [False, True, True])
    b = ewm_topsis(rescaled, [False, True, True])
    np.testing.assert_allclose(a.closeness, b.closeness, rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize(
    ("matrix", "benefit", "message"),
    [
        ([1.0, 2.0, 3.0], [True], "must be 2-D"),
        ([[1.0, 2.0]], [True, True], ">= 2 alternatives"),
        ([[1.0, 2.0], [3.0, 4.0]], [True], "benefit: must have 2 entries"),
        ([[1.0, np.nan], [3.0, 4.0]], [True, True], r"matrix\[A1, C2\] = nan: must be finite"),
        ([[1.0, np.inf], [3.0, 4.0]], [True, True], "must be finite"),
        ([[1.0, -2.0], [3.0, 4.0]], [True, True], r"\[A1, C2\] = -2.0: must be >= 0"),
        ([[1.0, 2.0], [1.0, 2.0]], [True, True], "criteria C1, C2: zero spread on every one"),
    ],
)
def test_bad_decision_matrices_are_refused(matrix, benefit, message):
    with pytest.raises(ValueError, match=message):
        ewm_topsis(matrix, benefit)


def test_names_must_match_the_matrix():
    with pytest.raises(ValueError, match="alternatives: must have 2 entries"):
        ewm_topsis([[1.0], [2.0]], [True], alternatives=["a"])
    with pytest.raises(ValueError, match="unknown"):
        ewm_topsis([[1.0], [2.0]], [True]).rank("nope")


def test_a_criterion_of_zero_spread_is_weighed_zero_with_a_warning():
    """The paper's own Table 2: availability is 0.3333 for all three devices."""
    matrix = np.array(list(TABLE_2.values()))
    benefit = [c.benefit for c in CRITERIA]
    names = [c.field for c in CRITERIA]
    with pytest.warns(ZeroSpreadWarning, match="criterion availability: zero spread") as caught:
        result = ewm_topsis(matrix, benefit, tuple(TABLE_2), names)
    assert len(caught) == 1
    flat = names.index("availability")
    assert result.weights[flat] == 0.0 and result.entropy[flat] == 1.0
    assert result.weights.sum() == pytest.approx(1.0)
    # the other criteria as if the flat one were not there
    kept = [j for j in range(len(names)) if j != flat]
    alone = ewm_topsis(matrix[:, kept], [benefit[j] for j in kept])
    np.testing.assert_allclose(result.weights[kept], alone.weights, rtol=1e-12)
    np.testing.assert_allclose(result.closeness, alone.closeness, rtol=1e-12)
    assert set(result.ranking) == set(TABLE_2)
