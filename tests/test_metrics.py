"""Pareto metrics: hand-computed fronts, independent hypervolume computations, edge cases."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from peda.metrics import (all_metrics, cardinality, default_weights, expected_utility,
                          hypervolume, igd, maximum_utility_loss, non_dominated, pareto_mask,
                          reference_scale, sparsity)
from peda.preferences import simplex_grid


def brute_mask(P):
    """O(n^2) definition of non-domination, written independently of the library."""
    P = np.asarray(P, dtype=float)
    keep = []
    for i in range(len(P)):
        dominated = any(all(P[j] >= P[i]) and any(P[j] > P[i]) for j in range(len(P)))
        keep.append(not dominated)
    return np.array(keep, dtype=bool)


def grid_hypervolume(P, ref):
    """Exact hypervolume by coordinate compression: sum the grid cells that some point covers.

    The cell boundaries are the reference and every point coordinate; a cell lies inside
    the dominated region iff some point is >= its upper corner in every objective.
    """
    P = np.asarray(P, dtype=float)
    ref = np.asarray(ref, dtype=float)
    P = P[(P > ref).all(axis=1)]
    if len(P) == 0:
        return 0.0
    m = P.shape[1]
    axes = [np.unique(np.r_[ref[j], P[:, j]]) for j in range(m)]
    total = 0.0
    for idx in itertools.product(*[range(1, len(a)) for a in axes]):
        upper = np.array([axes[j][idx[j]] for j in range(m)])
        if (P >= upper).all(axis=1).any():
            total += np.prod([axes[j][idx[j]] - axes[j][idx[j] - 1] for j in range(m)])
    return total


# --- hand-computed fronts -----------------------------------------------------------------

def test_hand_front_2d():
    P = [[1, 3], [2, 2], [3, 1]]
    assert hypervolume(P) == pytest.approx(6.0)  # staircase 1*3 + 1*2 + 1*1
    # sorted columns 1,2,3 and 1,2,3: gaps 1,1 per objective -> 4 / (3 - 1)
    assert sparsity(P) == pytest.approx(2.0)
    assert cardinality(P) == 3


def test_hand_front_3d():
    P = [[2, 1, 1], [1, 2, 1], [1, 1, 2]]
    # inclusion-exclusion: 3 boxes of volume 2, pairwise and triple overlaps of volume 1
    assert hypervolume(P) == pytest.approx(3 * 2 - 3 * 1 + 1)
    # every column sorts to 1,1,2: gaps 0,1 -> 3 objectives * 1 / (3 - 1)
    assert sparsity(P) == pytest.approx(1.5)
    assert cardinality(P) == 3


def test_custom_reference_point():
    assert hypervolume([[3, 4]], ref=[1, 1]) == pytest.approx(2 * 3)
    # touching the reference in one objective encloses nothing
    assert hypervolume([[1, 4]], ref=[1, 1]) == 0.0
    with pytest.raises(ValueError, match="reference point"):
        hypervolume([[3, 4]], ref=[1, 1, 1])


def test_dominated_points_change_nothing():
    front = np.array([[1.0, 3.0], [2.0, 2.0], [3.0, 1.0]])
    with_dominated = np.vstack([front, [[0.5, 0.5], [2.0, 1.5], [1.0, 2.9]]])
    assert hypervolume(with_dominated) == pytest.approx(hypervolume(front))
    assert sparsity(with_dominated) == pytest.approx(sparsity(front))
    assert cardinality(with_dominated) == 3
    assert pareto_mask(with_dominated).tolist() == [True] * 3 + [False] * 3


def test_duplicates():
    P = [[1, 3], [1, 3], [3, 1]]
    assert pareto_mask(P).tolist() == [True, True, True]  # copies do not dominate each other
    assert hypervolume(P) == pytest.approx(hypervolume([[1, 3], [3, 1]]))
    assert cardinality(P) == 2
    # distinct set: gaps 2 and 2 -> 8 / 1; counting the copy: 8 / 2
    assert sparsity(P) == pytest.approx(8.0)
    assert sparsity(P, unique=False) == pytest.approx(4.0)
    assert non_dominated(P, unique=True).tolist() == [[1, 3], [3, 1]]


def test_empty_and_single():
    for empty in ([], np.zeros((0, 2))):
        assert hypervolume(empty) == 0.0
        assert sparsity(empty) == 0.0
        assert cardinality(empty) == 0
        assert pareto_mask(empty).shape == (0,)
    with pytest.raises(ValueError, match="empty"):
        expected_utility(np.zeros((0, 2)), [[0.5, 0.5]])
    with pytest.raises(ValueError, match="empty"):
        all_metrics(np.zeros((0, 2)))
    assert hypervolume([[2.0, 5.0]]) == pytest.approx(10.0)
    assert hypervolume([[2.0, 5.0, 0.5]]) == pytest.approx(5.0)
    assert sparsity([[2.0, 5.0]]) == 0.0
    assert cardinality([[2.0, 5.0]]) == 1


def test_points_below_reference():
    assert hypervolume([[-1.0, 5.0], [2.0, 1.0]]) == pytest.approx(2.0)
    assert hypervolume([[-1.0, -2.0], [-3.0, 4.0]]) == 0.0
    # both points are non-dominated: gaps 3 and 4
    assert sparsity([[-1.0, 5.0], [2.0, 1.0]]) == pytest.approx(9 + 16)
    assert sparsity([[-1.0, 5.0], [2.0, 1.0]], drop_negative=True) == 0.0
    # a point negative in one objective drops out before the front is taken
    P = [[-1.0, 5.0], [1.0, 3.0], [3.0, 1.0]]
    assert sparsity(P, drop_negative=True) == pytest.approx((4 + 4) / 1)


@pytest.mark.parametrize("n_obj", [2, 3])
def test_hypervolume_matches_exact_grid(n_obj):
    rng = np.random.default_rng(100 + n_obj)
    for trial in range(12):
        n = int(rng.integers(1, 25))
        P = rng.normal(1.0, 1.0, size=(n, n_obj))  # includes points below the reference
        if trial % 3 == 0:
            P = np.round(P, 1)  # ties and duplicates
        ref = np.zeros(n_obj) if trial % 2 == 0 else rng.normal(0, 0.3, size=n_obj)
        expect = grid_hypervolume(P, ref)
        assert hypervolume(P, ref=ref) == pytest.approx(expect, rel=1e-9, abs=1e-12)


def test_hypervolume_matches_monte_carlo_3d():
    rng = np.random.default_rng(7)
    P = rng.uniform(0.1, 1.0, size=(40, 3))
    z = rng.uniform(0.0, 1.0, size=(200_000, 3))
    covered = np.zeros(len(z), dtype=bool)
    for p in P:
        covered |= (z <= p).all(axis=1)
    mc = covered.mean()
    se = np.sqrt(mc * (1 - mc) / len(z))
    assert abs(hypervolume(P) - mc) < 5 * se


# --- non-dominated filtering --------------------------------------------------------------

@pytest.mark.parametrize("n_obj", [1, 2, 3, 4])
def test_pareto_mask_matches_brute_force(n_obj):
    rng = np.random.default_rng(n_obj)
    for _ in range(20):
        n = int(rng.integers(1, 80))
        P = rng.integers(0, 4, size=(n, n_obj)).astype(float)  # many ties and copies
        assert pareto_mask(P).tolist() == brute_mask(P).tolist()
    P = rng.normal(size=(300, n_obj))
    assert pareto_mask(P).tolist() == brute_mask(P).tolist()


def test_pareto_mask_large_front():
    """10,000 points, every one on the front (and one dominated point added); the speed of
    this case is a benchmark's to measure, not a test's."""
    rng = np.random.default_rng(0)
    Q = rng.exponential(size=(10_000, 2))
    Q /= np.linalg.norm(Q, axis=1, keepdims=True)  # every point on the front
    assert pareto_mask(Q).all()
    mask = pareto_mask(np.vstack([Q, 0.5 * Q[:1]]))
    assert mask[:-1].all() and not mask[-1]


def test_non_dominated_keeps_order():
    P = [[3, 1], [0, 0], [1, 3], [3, 1]]
    assert non_dominated(P).tolist() == [[3, 1], [1, 3], [3, 1]]
    assert non_dominated(P, unique=True).tolist() == [[3, 1], [1, 3]]


def test_bad_points_named():
    with pytest.raises(ValueError, match="row 1"):
        hypervolume([[1.0, 2.0], [np.nan, 1.0]])
    with pytest.raises(ValueError, match="2-D"):
        pareto_mask(np.zeros((2, 2, 2)))


# --- expected utility, cardinality, all_metrics -------------------------------------------

def test_expected_utility_by_hand():
    P = [[1.0, 0.0], [0.0, 1.0], [0.2, 0.2]]
    W = [[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]]
    assert expected_utility(P, W) == pytest.approx((1 + 0.5 + 1) / 3)


def test_expected_utility_brute_force():
    rng = np.random.default_rng(3)
    P = rng.normal(size=(50, 3))
    W = simplex_grid(3, 6)
    expect = np.mean([max(float(w @ v) for v in P) for w in W])
    assert expected_utility(P, W) == pytest.approx(expect)


def test_expected_utility_rejects_bad_weights():
    with pytest.raises(ValueError, match="row 1"):
        expected_utility([[1.0, 1.0]], [[0.5, 0.5], [0.7, 0.7]])
    with pytest.raises(ValueError, match="objectives"):
        expected_utility([[1.0, 1.0]], [[0.2, 0.3, 0.5]])


def test_all_metrics():
    P = np.array([[1.0, 3.0], [2.0, 2.0], [3.0, 1.0], [0.5, 0.5]])
    out = all_metrics(P)
    assert set(out) == {"hypervolume", "sparsity", "expected_utility", "cardinality"}
    assert out["hypervolume"] == pytest.approx(6.0)
    assert out["sparsity"] == pytest.approx(2.0)
    assert out["cardinality"] == 3
    assert out["expected_utility"] == pytest.approx(expected_utility(P, simplex_grid(2, 500)))
    assert len(default_weights(2)) == 501 and len(default_weights(3)) == 325
    W = [[0.0, 1.0]]
    assert all_metrics(P, weights=W)["expected_utility"] == pytest.approx(3.0)


def test_pareto_mask_3d_front_with_copies():
    """Three objectives, every point on the front, each one twice: all copies kept."""
    rng = np.random.default_rng(3)
    Q = rng.exponential(size=(2_000, 3))
    Q /= np.linalg.norm(Q, axis=1, keepdims=True)
    P = np.vstack([Q, Q[::-1], 0.9 * Q[:5]])
    mask = pareto_mask(P)
    assert mask[:4_000].all() and not mask[4_000:].any()
    small = P[::37]
    assert mask[::37].tolist() == brute_mask(small).tolist()


# --- IGD and maximum utility loss against a reference front -------------------------------

def _front_set(P):
    """Distinct non-dominated rows, by plain loops (brute_mask and a list of tuples)."""
    out = []
    for row, keep in zip(np.asarray(P, dtype=float).tolist(), brute_mask(P)):
        if keep and tuple(row) not in out:
            out.append(tuple(row))
    return out


def _scale(R):
    F = _front_set(R)
    out = []
    for j in range(len(F[0])):
        col = [f[j] for f in F]
        out.append((max(col) - min(col)) or 1.0)
    return out


def loop_igd(P, R, normalize):
    F, G = _front_set(P), _front_set(R)
    s = _scale(R) if normalize else [1.0] * len(G[0])
    total = 0.0
    for r in G:
        total += min(sum(((r[j] - p[j]) / s[j]) ** 2 for j in range(len(s))) ** 0.5 for p in F)
    return total / len(G)


def loop_mul(P, R, W, normalize):
    F, G = _front_set(P), _front_set(R)
    s = _scale(R) if normalize else [1.0] * len(G[0])
    loss = -np.inf
    for w in np.asarray(W, dtype=float).tolist():
        best_r = max(sum(w[j] * r[j] / s[j] for j in range(len(s))) for r in G)
        best_p = max(sum(w[j] * p[j] / s[j] for j in range(len(s))) for p in F)
        loss = max(loss, best_r - best_p)
    return loss


def test_igd_mul_hand_front():
    R = [[0, 2], [2, 0]]
    P = [[1, 1]]
    W = [[1, 0], [0, 1], [0.5, 0.5]]
    assert igd(P, R, normalize=False) == pytest.approx(np.sqrt(2))
    assert maximum_utility_loss(P, R, W, normalize=False) == pytest.approx(1.0)
    # both objectives span 2 on the reference front: half the raw numbers
    assert reference_scale(R).tolist() == [2.0, 2.0]
    assert igd(P, R) == pytest.approx(np.sqrt(0.5))
    assert maximum_utility_loss(P, R, W) == pytest.approx(0.5)


@pytest.mark.parametrize("n_obj", [2, 3])
@pytest.mark.parametrize("normalize", [True, False])
def test_igd_mul_match_loops(n_obj, normalize):
    rng = np.random.default_rng(10 + n_obj)
    W = simplex_grid(n_obj, 6)
    for _ in range(15):
        # objectives on different scales, integer-valued: ties, copies, dominated points
        scale = np.array([1.0, 100.0, 7.0][:n_obj])
        R = rng.integers(0, 6, size=(int(rng.integers(1, 25)), n_obj)) * scale
        P = rng.integers(0, 6, size=(int(rng.integers(1, 25)), n_obj)) * scale
        assert igd(P, R, normalize) == pytest.approx(loop_igd(P, R, normalize), rel=1e-12)
        assert maximum_utility_loss(P, R, W, normalize) == pytest.approx(
            loop_mul(P, R, W, normalize), rel=1e-12, abs=1e-12)


def test_igd_normalisation_is_pymoos_zero_to_one():
    from pymoo.indicators.igd import IGD

    rng = np.random.default_rng(5)
    R = non_dominated(rng.random((40, 3)) * [1, 50, 3000], unique=True)
    P = rng.random((30, 3)) * [1, 50, 3000]
    assert igd(P, R) == pytest.approx(IGD(R, zero_to_one=True)(non_dominated(P)), rel=1e-12)


def test_igd_mul_edge_cases():
    rng = np.random.default_rng(7)
    R = non_dominated(rng.random((30, 2)) * [10, 1000])
    W = simplex_grid(2, 20)
    # the reference front itself: no distance, no loss
    assert igd(R, R) == 0.0 and maximum_utility_loss(R, R, W) == 0.0
    # dominated points and copies change neither
    more = np.vstack([R, R[:5], 0.5 * R, np.zeros((3, 2))])
    assert igd(more, R) == 0.0 and maximum_utility_loss(more, R, W) == 0.0
    P = rng.random((20, 2)) * [10, 1000]
    for f in (igd, lambda a, b: maximum_utility_loss(a, b, W)):
        assert f(np.vstack([P, P, 0.1 * P]), R) == pytest.approx(f(P, R), rel=1e-12)
        assert f(P, np.vstack([R, R[:7], 0.2 * R])) == pytest.approx(f(P, R), rel=1e-12)
    # a front beating the reference everywhere: positive distance, negative loss
    better = R + [1.0, 100.0]
    assert igd(better, R) > 0 and maximum_utility_loss(better, R, W) < 0
    # an objective constant on the reference front keeps its raw unit
    flat = [[1.0, 5.0], [1.0, 5.0]]
    assert reference_scale(flat).tolist() == [1.0, 1.0]
    assert igd([[0.0, 2.0]], flat) == pytest.approx(np.hypot(1, 3))


def test_igd_mul_bad_input():
    with pytest.raises(ValueError, match="objectives"):
        igd([[1.0, 2.0]], [[1.0, 2.0, 3.0]])
    with pytest.raises(ValueError, match="empty"):
        igd(np.zeros((0, 2)), [[1.0, 2.0]])
    with pytest.raises(ValueError, match="empty"):
        maximum_utility_loss([[1.0, 2.0]], np.zeros((0, 2)), [[0.5, 0.5]])
    with pytest.raises(ValueError):
        maximum_utility_loss([[1.0, 2.0]], [[2.0, 1.0]], [[0.7, 0.7]])  # not on the simplex
