"""Pareto-front metrics for maximisation (paper section 3 "Pareto optimality", section 6).

* :func:`hypervolume` -- Definition "Hypervolume", reference point 0 by default
  (``docs/evaluation.md``, "Metrics"); computed by pymoo.
* :func:`sparsity` -- Definition "Sparsity" on the non-dominated points.
* :func:`expected_utility`, :func:`cardinality` -- standard MORL metrics beyond the
  paper's two (``docs/evaluation.md``; EUM = mean over w of max over the evaluated points
  v of w . v).
* :func:`igd`, :func:`maximum_utility_loss` -- distance and utility loss to a reference
  front (the behaviour policy's, ``docs/evaluation.md``), as MORL-Baselines reports them
  whenever a reference front exists; lower is better.
* :func:`pareto_mask`, :func:`non_dominated` -- non-dominated filtering (moocore).

All functions take the raw (unnormalised) return vectors, shape ``(n, n_obj)``, larger is
better in every objective; the two reference-front metrics rescale each objective by the
reference front's range before comparing (:func:`reference_scale`).
"""

from __future__ import annotations

import numpy as np

from peda.vocab import EVAL_LATTICE_DIVISIONS

#: Lattice divisions :func:`all_metrics` uses for the expected-utility weights when none
#: are given: the paper's evaluation grids (peda.vocab.EVAL_LATTICE_DIVISIONS).
DEFAULT_EU_DIVISIONS = {1: 1, **EVAL_LATTICE_DIVISIONS}
_FALLBACK_EU_DIVISIONS = 10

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


def pareto_mask(points) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``points`` (maximisation).

    A row is dominated when another row is >= in every objective and > in at least one.
    Exact duplicates do not dominate each other: all copies are kept. Computed by moocore's
    ``is_nondominated`` (``keep_weakly=True`` keeps the copies; a dimension sweep in
    O(n log n) for up to three objectives).
    """
    import moocore

    P = _as_points(points)
    if P.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    return np.asarray(moocore.is_nondominated(P, maximise=True, keep_weakly=True), dtype=bool)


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


def reference_scale(reference) -> np.ndarray:
    """Per objective, the range (max - min) of the reference front's non-dominated points:
    the unit :func:`igd` and :func:`maximum_utility_loss` measure in, so that no objective
    counts more for its larger returns. An objective on which the front is constant keeps
    its raw unit (scale 1)."""
    F = non_dominated(_as_points(reference, allow_empty=False), unique=True)
    scale = F.max(axis=0) - F.min(axis=0)
    return np.where(scale > 0, scale, 1.0)


def _against_reference(points, reference, normalize: bool) -> tuple[np.ndarray, np.ndarray]:
    """The distinct non-dominated rows of ``points`` and of ``reference``, each objective
    divided by :func:`reference_scale` when ``normalize``."""
    P = _as_points(points, allow_empty=False)
    R = _as_points(reference, allow_empty=False)
    if P.shape[1] != R.shape[1]:
        raise ValueError(f"points have {P.shape[1]} objectives, the reference front "
                         f"{R.shape[1]}")
    F, G = non_dominated(P, unique=True), non_dominated(R, unique=True)
    if normalize:
        s = reference_scale(G)
        F, G = F / s, G / s
    return F, G


def igd(points, reference, normalize: bool = True) -> float:
    """Inverted generational distance to the reference front (lower is better; 0 when the
    front of ``points`` covers every reference point).

    ``mean_{r in R} min_{p in P} ||r - p||``, R the distinct non-dominated reference
    points, P the non-dominated rows of ``points`` (MORL-Baselines filters the evaluated
    front first, too); computed by pymoo's ``IGD(R)``. With ``normalize`` (the tables) each
    objective is divided by :func:`reference_scale`, so the distance is in units of the
    reference front's extent, pymoo's ``zero_to_one`` normalisation; ``normalize=False`` is
    MORL-Baselines' raw-return IGD. ``docs/evaluation.md``, "Metrics".
    """
    from pymoo.indicators.igd import IGD

    F, G = _against_reference(points, reference, normalize)
    return float(IGD(G)(F))


def maximum_utility_loss(points, reference, weights, normalize: bool = True) -> float:
    """Maximum utility loss against the reference front (lower is better).

    ``max_w (max_{r in R} w . r - max_{p in P} w . p)`` over the preference rows
    ``weights`` (linear utilities, MORL-Baselines' ``maximum_utility_loss``): the largest
    shortfall of the best point of ``points`` behind the best reference point, over the
    weights. 0 when ``points`` hold the reference front; negative when they beat it at
    every weight. The tables use the evaluation lattice as the weights (the same as
    :func:`expected_utility`). With ``normalize`` each objective is first divided by
    :func:`reference_scale` (the unit :func:`igd` uses); ``normalize=False`` is in raw
    returns. ``docs/evaluation.md``, "Metrics".
    """
    from peda.preferences import check_preferences

    F, G = _against_reference(points, reference, normalize)
    W = check_preferences(weights, n_obj=F.shape[1])
    if len(W) == 0:
        raise ValueError("weights is empty: maximum utility loss needs at least one weight")
    return float(((W @ G.T).max(axis=1) - (W @ F.T).max(axis=1)).max())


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
