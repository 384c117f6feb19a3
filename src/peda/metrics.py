"""Pareto-front metrics for maximisation (paper section 3 "Pareto optimality", section 6).

* :func:`hypervolume` -- Definition "Hypervolume", reference point 0 by default
  (``docs/evaluation.md``, "Metrics"); computed by pymoo.
* :func:`sparsity` -- Definition "Sparsity" on the non-dominated points.
* :func:`expected_utility`, :func:`cardinality` -- standard MORL metrics beyond the
  paper's two (``docs/evaluation.md``; EUM = mean over w of max over the evaluated points
  v of w . v).
* :func:`pareto_mask`, :func:`non_dominated` -- non-dominated filtering.

All functions take the raw (unnormalised) return vectors, shape ``(n, n_obj)``, larger is
better in every objective.
"""

from __future__ import annotations

import numpy as np

from peda.vocab import EVAL_LATTICE_DIVISIONS

#: Lattice divisions :func:`all_metrics` uses for the expected-utility weights when none
#: are given: the paper's evaluation grids (peda.vocab.EVAL_LATTICE_DIVISIONS).
DEFAULT_EU_DIVISIONS = {1: 1, **EVAL_LATTICE_DIVISIONS}
_FALLBACK_EU_DIVISIONS = 10

# Bound on the boolean elements of one pairwise-comparison block in pareto_mask (memory).
_BLOCK_ELEMENTS = 1 << 22
_ND_BLOCK = 256


def _as_points(points, allow_empty: bool = True) -> np.ndarray:
    """``points`` as a float64 ``(n, n_obj)`` array; one-line ``ValueError`` otherwise."""
    P = np.asarray(points, dtype=np.float64)
    if P.ndim == 1 and P.size == 0:
        P = P.reshape(0, 0)
    if P.ndim != 2:
        raise ValueError(f"points must be a 2-D array (n, n_obj), got shape {P.shape}")
    if P.shape[0] and P.shape[1] < 1:
        raise ValueError(f"points must have at least one objective, got shape {P.shape}")
    if not allow_empty and P.shape[0] == 0:
        raise ValueError("points is empty: the metric is undefined without points")
    bad = ~np.isfinite(P).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"point row {i} {P[i].tolist()} is not finite")
    return P


def _mask_1d(P: np.ndarray) -> np.ndarray:
    return P[:, 0] == P[:, 0].max()


def _mask_2d(P: np.ndarray) -> np.ndarray:
    """Sort-based O(n log n) mask for two objectives.

    Sorted by x descending then y descending, a point is non-dominated iff it has the
    largest y among the points sharing its x and that y beats every point of strictly
    larger x (an equal y there would dominate it through the larger x).
    """
    x, y = P[:, 0], P[:, 1]
    order = np.lexsort((-y, -x))
    xs, ys = x[order], y[order]
    new_group = np.r_[True, xs[1:] != xs[:-1]]
    group = np.cumsum(new_group) - 1
    group_best = ys[new_group]  # first of each group has its largest y
    best_before = np.r_[-np.inf, np.maximum.accumulate(group_best)[:-1]]
    keep_sorted = (ys == group_best[group]) & (ys > best_before[group])
    mask = np.empty(len(P), dtype=bool)
    mask[order] = keep_sorted
    return mask


def _dominates_any(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """For each row of ``B``: is it dominated by some row of ``A``? (blocked over ``B``)."""
    out = np.zeros(len(B), dtype=bool)
    if len(A) == 0:
        return out
    step = max(1, _BLOCK_ELEMENTS // len(A))
    for s in range(0, len(B), step):
        b = B[s:s + step]
        # One objective at a time: numpy reduces a short trailing axis slowly.
        ge = A[None, :, 0] >= b[:, None, 0]
        gt = A[None, :, 0] > b[:, None, 0]
        for j in range(1, B.shape[1]):
            ge &= A[None, :, j] >= b[:, None, j]
            gt |= A[None, :, j] > b[:, None, j]
        out[s:s + step] = (ge & gt).any(axis=1)
    return out


def _mask_nd(P: np.ndarray) -> np.ndarray:
    """Blocked mask for three or more objectives.

    Points are visited in lexicographically decreasing order, in which a dominator always
    comes before the points it dominates; each block is compared with the front found so
    far (enough by transitivity: whoever dominates a dominated point dominates what it
    dominates) and with itself. Small blocks keep the cost near ``n * |front|``.
    """
    n, m = P.shape
    order = np.lexsort(tuple(-P[:, j] for j in reversed(range(m))))
    S = P[order]
    keep = np.zeros(n, dtype=bool)
    front = np.empty((0, m))
    for s in range(0, n, _ND_BLOCK):
        B = S[s:s + _ND_BLOCK]
        dominated = _dominates_any(front, B)
        rest = ~dominated
        dominated[rest] = _dominates_any(B[rest], B[rest])
        keep[s:s + _ND_BLOCK] = ~dominated
        front = np.concatenate([front, B[~dominated]])
    mask = np.empty(n, dtype=bool)
    mask[order] = keep
    return mask


def pareto_mask(points) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``points`` (maximisation).

    A row is dominated when another row is >= in every objective and > in at least one.
    Exact duplicates do not dominate each other: all copies are kept. Sort-based for one
    and two objectives (milliseconds for 10^4 points), blocked pairwise comparison against
    the running front otherwise (milliseconds for 10^4 random 3-D points, about 0.5 s when
    all 10^4 lie on the front).
    """
    P = _as_points(points)
    n = P.shape[0]
    if n == 0:
        return np.zeros(0, dtype=bool)
    m = P.shape[1]
    if m == 1:
        return _mask_1d(P)
    if m == 2:
        return _mask_2d(P)
    return _mask_nd(P)


def non_dominated(points, unique: bool = False) -> np.ndarray:
    """The non-dominated rows of ``points``, in their original order.

    With ``unique`` each distinct point appears once (first occurrence kept).
    """
    P = _as_points(points)
    F = P[pareto_mask(P)]
    if unique and len(F):
        _, first = np.unique(F, axis=0, return_index=True)
        F = F[np.sort(first)]
    return F


def hypervolume(points, ref=None) -> float:
    """Volume dominated by ``points`` and dominating ``ref`` (maximisation; default ref 0).

    Paper section 3, Definition "Hypervolume"; ``docs/evaluation.md``: reference point 0, raw
    returns of all evaluated points. Points that do not strictly dominate ``ref`` in every
    objective contribute nothing; an empty set gives 0.0. Computed by pymoo's ``HV`` (which
    minimises, so points and reference are negated).
    """
    from pymoo.indicators.hv import HV

    P = _as_points(points)
    m = P.shape[1]
    r = np.zeros(m) if ref is None else np.asarray(ref, dtype=np.float64).reshape(-1)
    if P.shape[0] == 0:
        return 0.0
    if r.shape != (m,) or not np.isfinite(r).all():
        raise ValueError(f"reference point must be {m} finite numbers, "
                         f"got {np.asarray(ref).tolist()}")
    P = P[(P > r).all(axis=1)]
    if P.shape[0] == 0:
        return 0.0
    # Filtering first keeps pymoo's work to the front itself.
    P = P[pareto_mask(P)]
    return float(HV(ref_point=-r, norm_ref_point=False)(-P))


def sparsity(points, drop_negative: bool = False, unique: bool = True) -> float:
    """Sparsity of the non-dominated points P (lower is better).

    Paper section 3, Definition "Sparsity" (``docs/evaluation.md``, "Metrics"):
    ``S = 1/(|P|-1) * sum_j sum_k (P~_j(k) - P~_j(k+1))^2``, P~_j the j-th objective of P
    sorted; 0 when ``|P| < 2``.

    Duplicates: the paper defines P as the Pareto *set* ("only undominated solutions (i.e.,
    the Pareto set) are used"), so by default (``unique=True``) each distinct point counts
    once; copies would add zero gaps but inflate ``|P| - 1``. ``unique=False`` counts every
    copy. ``drop_negative=True`` first drops points with any negative objective, as the
    authors' code does.
    """
    P = _as_points(points)
    if drop_negative and len(P):
        P = P[(P >= 0).all(axis=1)]
    F = non_dominated(P, unique=unique)
    if len(F) < 2:
        return 0.0
    gaps = np.diff(np.sort(F, axis=0), axis=0)
    return float((gaps ** 2).sum() / (len(F) - 1))


def expected_utility(points, weights) -> float:
    """Expected utility ``mean_w max_v w . v`` over the preference rows ``weights``.

    The expected utility metric (EUM; ``docs/evaluation.md``, "Metrics") with linear utilities. The
    weights are checked to be on the simplex; empty ``points`` is an error.
    """
    from peda.preferences import check_preferences

    P = _as_points(points, allow_empty=False)
    W = check_preferences(weights, n_obj=P.shape[1])
    if len(W) == 0:
        raise ValueError("weights is empty: expected utility needs at least one weight")
    # Only non-dominated points can be the best for a non-negative weight.
    F = P[pareto_mask(P)]
    return float((W @ F.T).max(axis=1).mean())


def cardinality(points) -> int:
    """Number of distinct non-dominated points."""
    return int(len(non_dominated(points, unique=True)))


def default_weights(n_obj: int) -> np.ndarray:
    """The expected-utility weights :func:`all_metrics` uses by default (the paper's grid)."""
    from peda.preferences import simplex_grid

    return simplex_grid(n_obj, DEFAULT_EU_DIVISIONS.get(n_obj, _FALLBACK_EU_DIVISIONS))


def all_metrics(points, weights=None, ref=None, drop_negative: bool = False,
                unique: bool = True) -> dict:
    """``{"hypervolume", "sparsity", "expected_utility", "cardinality"}`` of ``points``.

    The keys of the evaluation schema (``docs/architecture.md``). ``weights`` defaults
    to :func:`default_weights`; ``ref``, ``drop_negative`` and ``unique`` are passed to
    :func:`hypervolume` and :func:`sparsity`. Empty ``points`` is an error.
    """
    P = _as_points(points, allow_empty=False)
    W = default_weights(P.shape[1]) if weights is None else weights
    return {
        "hypervolume": hypervolume(P, ref=ref),
        "sparsity": sparsity(P, drop_negative=drop_negative, unique=unique),
        "expected_utility": expected_utility(P, W),
        "cardinality": cardinality(P),
    }
