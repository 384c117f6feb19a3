"""Return following as the paper plots it (peda.report.following): the normalised weighted
gap to the oracle line, checked against a plain loop."""

from __future__ import annotations

import math

import numpy as np
import pytest

from peda.report import following as fo


def _loop_gap(prefs, achieved, targets, lo, hi, which):
    """The definition written out point by point and objective by objective."""
    total, count = 0.0, 0
    for w, G, g in zip(prefs, achieved, targets):
        inside = all(lo[k] <= g[k] <= hi[k] for k in range(len(w)))
        if inside != (which == "within"):
            continue
        x = y = 0.0
        for k in range(len(w)):
            span = hi[k] - lo[k] if hi[k] > lo[k] else 1.0
            x += w[k] * (g[k] - lo[k]) / span
            y += w[k] * (G[k] - lo[k]) / span
        total += abs(y - x)
        count += 1
    return total / count if count else math.nan


def _case(n_obj, seed=0, n=40):
    rng = np.random.default_rng(seed)
    prefs = rng.dirichlet(np.ones(n_obj), n)
    lo = rng.uniform(-50, 50, n_obj)
    hi = lo + rng.uniform(10, 500, n_obj)
    # Targets spread a fifth beyond the range on either side: some points leave it.
    targets = lo + (hi - lo) * rng.uniform(-0.2, 1.2, (n, n_obj))
    achieved = targets + rng.normal(0, 40, (n, n_obj))
    return prefs, achieved, targets, lo, hi


@pytest.mark.parametrize("n_obj", [2, 3])
def test_gap_is_the_plain_loop(n_obj):
    prefs, achieved, targets, lo, hi = _case(n_obj, seed=n_obj)
    inside = fo.within_range(targets, lo, hi)
    assert 0 < inside.sum() < len(inside)   # both sets are exercised
    for which in fo.TARGET_SETS:
        got = fo.return_following_gap(prefs, achieved, targets, lo, hi, which)
        assert got == pytest.approx(_loop_gap(prefs, achieved, targets, lo, hi, which),
                                    rel=1e-12)


def test_exact_following_scores_zero():
    prefs, _, targets, lo, hi = _case(2)
    for which in fo.TARGET_SETS:
        assert fo.return_following_gap(prefs, targets, targets, lo, hi, which) == 0.0
    # Off the line by a known amount: every achieved objective 10 % of its range above.
    off = targets + 0.1 * (hi - lo)
    assert fo.return_following_gap(prefs, off, targets, lo, hi) == pytest.approx(0.1)


def test_range_membership_and_normalisation():
    lo, hi = np.array([0.0, 10.0]), np.array([100.0, 10.0])   # objective 2 constant in the data
    targets = np.array([[0.0, 10.0], [100.0, 10.0], [50.0, 10.5], [-1.0, 10.0]])
    # The bounds belong to the range; any objective out of it puts the target out.
    np.testing.assert_array_equal(fo.within_range(targets, lo, hi), [True, True, False, False])
    np.testing.assert_allclose(fo.normalise(targets, lo, hi),
                               [[0, 0], [1, 0], [0.5, 0.5], [-0.01, 0]])   # scale 1 where constant
    w = np.array([[0.5, 0.5]] * 4)
    np.testing.assert_allclose(fo.weighted_normalised(w, targets, lo, hi),
                               [0.0, 0.5, 0.5, -0.005])


def test_a_set_without_points_is_nan():
    prefs = np.array([[1.0, 0.0], [0.0, 1.0]])
    targets = np.array([[5.0, 5.0], [6.0, 6.0]])
    lo, hi = [0.0, 0.0], [10.0, 10.0]
    assert math.isnan(fo.return_following_gap(prefs, targets + 1, targets, lo, hi, "outside"))
    assert fo.return_following_gap(prefs, targets + 1, targets, lo, hi, "within") == \
        pytest.approx(0.1)
    assert math.isnan(fo.return_following_gap(prefs, targets, targets + 20, lo, hi, "within"))


def test_bad_ranges_are_refused_in_one_line():
    prefs, achieved, targets = np.ones((2, 2)) / 2, np.zeros((2, 2)), np.zeros((2, 2))
    for lo, hi, match in (([0.0], [1.0], "shapes"), ([0.0, 2.0], [1.0, 1.0], "min <= max"),
                          ([0.0, np.nan], [1.0, 1.0], "not finite")):
        with pytest.raises(ValueError, match=match) as e:
            fo.return_following_gap(prefs, achieved, targets, lo, hi)
        assert "\n" not in str(e.value)
    with pytest.raises(ValueError, match="unknown target set 'inside'"):
        fo.return_following_gap(prefs, achieved, targets, [0, 0], [1, 1], "inside")


def test_data_range_reads_the_behaviour_record():
    rec = {"dataset_returns": {"return_min": [1.0, 2.0], "return_max": [3.0, 4.0],
                               "weighted_return_min": 0.0, "weighted_return_max": 1.0}}
    assert fo.data_range(rec) == ([1.0, 2.0], [3.0, 4.0])
    assert fo.data_range({}) is None
    assert fo.data_range({"dataset_returns": {"weighted_return_min": 0.0}}) is None
