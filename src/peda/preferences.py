"""Preferences on the simplex: the evaluation lattice (and the D4MORL samplers)."""

from __future__ import annotations

import itertools

import numpy as np


def simplex_grid(n_obj: int, divisions: int) -> np.ndarray:
    """All points of the simplex lattice with step ``1/divisions``, shape ``(n, n_obj)``.

    ``n = C(divisions + n_obj - 1, n_obj - 1)``: 501 points for 2 objectives at 500
    divisions (the paper's evaluation grid), 325 at 24 and 351 at 25 divisions for 3.
    Rows are in lexicographic order of their integer coordinates (first component rising).
    """
    if n_obj < 1:
        raise ValueError(f"n_obj must be >= 1, got {n_obj}")
    if divisions < 1:
        raise ValueError(f"divisions must be >= 1, got {divisions}")
    rows = []
    for head in itertools.product(range(divisions + 1), repeat=n_obj - 1):
        s = sum(head)
        if s <= divisions:
            rows.append((*head, divisions - s))
    return np.asarray(rows, dtype=np.float64) / divisions
