"""Pareto-front metrics for maximisation (placeholder: pareto_mask only; extended by the metrics work)."""

from __future__ import annotations

import numpy as np


def pareto_mask(points) -> np.ndarray:
    """Boolean mask of the non-dominated rows of ``points`` (maximisation).

    A row is dominated when another row is >= in every objective and > in at least one.
    Exact duplicates do not dominate each other: all copies are kept.
    """
    P = np.asarray(points, dtype=np.float64)
    if P.ndim != 2:
        raise ValueError(f"points must be a 2-D array (n, n_obj), got shape {P.shape}")
    n = P.shape[0]
    mask = np.ones(n, dtype=bool)
    for i in range(n):
        if not mask[i]:
            continue
        ge = (P >= P[i]).all(axis=1) & (P > P[i]).any(axis=1)
        if ge.any():
            mask[i] = False
    return mask
