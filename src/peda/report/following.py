"""Return following as the paper plots it (section 6, "Return distribution"): per lattice
preference ``w``, the normalised weighted target ``w . g~`` against the normalised weighted
achieved return ``w . G~``, next to the oracle line ``w . G~ = w . g~``.

Normalisation (paper section 5, "Multi-Objective Returns-to-Go"): every objective ``k`` of
a return vector is mapped by the dataset's own trajectory returns, ``x~_k = (x_k - lo_k) / (hi_k -
lo_k)`` with ``lo_k`` / ``hi_k`` the dataset's minimum and maximum trajectory return of that
objective (an objective constant in the data keeps scale 1). A target lies **within the
data's range** when every objective of it lies in ``[lo_k, hi_k]`` (so ``w . g~`` lies in
``[0, 1]``); the paper's claim is about those targets.

:func:`return_following_gap` is the number of that view, the mean ``|w . G~ - w . g~|``
over the in-range (or out-of-range) lattice points; ``docs/evaluation.md`` "Return
following" says how it differs from ``return_following_corr``. The range comes from the
behaviour result of the same dataset (``dataset_returns``, :func:`data_range`), so the
number is computed by the report from the result arrays, not by the evaluation.
"""

from __future__ import annotations

import numpy as np

#: The two sets of lattice points a gap is taken over (:func:`return_following_gap`).
TARGET_SETS = ("within", "outside")


def _check_range(lo, hi, n_obj: int) -> tuple[np.ndarray, np.ndarray]:
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    if lo.shape != (n_obj,) or hi.shape != (n_obj,):
        raise ValueError(f"the data's return range has shapes {lo.shape} / {hi.shape}, "
                         f"the returns have {n_obj} objectives")
    if not (np.isfinite(lo).all() and np.isfinite(hi).all()) or (hi < lo).any():
        raise ValueError(f"the data's return range is not finite with min <= max: "
                         f"min {lo.tolist()}, max {hi.tolist()}")
    return lo, hi


def normalise(returns, lo, hi) -> np.ndarray:
    """``(returns - lo) / (hi - lo)`` per objective (scale 1 where ``hi == lo``)."""
    x = np.asarray(returns, dtype=np.float64)
    lo, hi = _check_range(lo, hi, x.shape[-1])
    span = hi - lo
    return (x - lo) / np.where(span > 0, span, 1.0)


def weighted_normalised(prefs, returns, lo, hi) -> np.ndarray:
    """``w_p . x~_p`` per lattice point: the paper's "normalized and weighted value"."""
    return (np.asarray(prefs, dtype=np.float64) * normalise(returns, lo, hi)).sum(axis=-1)


def within_range(targets, lo, hi) -> np.ndarray:
    """Mask of the points whose target lies in the data's range in every objective."""
    g = np.asarray(targets, dtype=np.float64)
    lo, hi = _check_range(lo, hi, g.shape[-1])
    return ((g >= lo) & (g <= hi)).all(axis=-1)


def return_following_gap(prefs, achieved, targets, lo, hi, which: str = "within") -> float:
    """Mean over the lattice points whose target lies ``within`` (or ``outside``) the data's
    range of ``|w . G~ - w . g~|``, the distance of each point to the oracle line in
    normalised units (0: every such target achieved exactly); NaN when no point qualifies."""
    if which not in TARGET_SETS:
        raise ValueError(f"unknown target set {which!r}; expected one of {TARGET_SETS}")
    x = weighted_normalised(prefs, targets, lo, hi)
    y = weighted_normalised(prefs, achieved, lo, hi)
    inside = within_range(targets, lo, hi)
    keep = inside if which == "within" else ~inside
    if not keep.any():
        return float("nan")
    return float(np.abs(y - x)[keep].mean())


def data_range(record: dict) -> tuple[list[float], list[float]] | None:
    """The dataset's per-objective trajectory-return minimum and maximum, recorded in a
    behaviour result by ``peda evaluate-behavior --dataset`` (None when it was run without)."""
    d = record.get("dataset_returns") or {}
    if "return_min" not in d or "return_max" not in d:
        return None
    return list(d["return_min"]), list(d["return_max"])
