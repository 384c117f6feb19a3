"""Preferences on the simplex: the evaluation lattice and the D4MORL samplers.

* :func:`simplex_grid` -- the evaluation lattice (paper section 6: 501 points for two
  objectives, 325 / 351 for three).
* :func:`sample_preferences` and the three samplers behind it -- the D4MORL preference
  distributions of the paper's section 4 / Appendix B (``docs/datasets.md``,
  "Preference distributions"): High-H (``"uniform"``), Med-H (``"wide"``) and
  Low-H (``"narrow"``), each bounded by the achievable preference region ``[lo, hi]``
  (per-objective min / max of the behaviour ensemble's ``w_hat``).
* :func:`check_preferences` -- validation of user-supplied preferences.

Determinism: every sampler is a pure function of its arguments and the state of the
``np.random.Generator`` it is given, so the collector can hand each trajectory its own
Generator and call ``sample_preferences(dist, 1, lo, hi, rng)``.
"""

from __future__ import annotations

import itertools

import numpy as np

from peda.vocab import DISTRIBUTIONS

#: Upper bound of the Dirichlet concentrations (the authors' code; the appendix says 1e6).
DEFAULT_ALPHA_MAX = 1e7

#: Tolerance on the row sum in :func:`check_preferences`.
SUM_ATOL = 1e-6

# High-H rejection batches grow on a fixed schedule (never depending on ``n``) so the
# accepted stream for a given Generator state is the same whatever ``n`` is: the first row
# of an ``n=5`` call equals the single row of an ``n=1`` call. The first batch is small
# because the collector calls with ``n=1``.
_FIRST_BATCH = 64
_MAX_BATCH = 1 << 18
#: Default cap on High-H candidates before giving up (the region is then hopelessly small).
DEFAULT_MAX_CANDIDATES = 20_000_000
# Rounding slack on the region-meets-simplex test.
_REGION_ATOL = 1e-9
# Once this many candidates were drawn, extrapolate the acceptance rate and fail early.
_EARLY_CHECK = 1_000_000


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


def check_preferences(prefs, n_obj: int | None = None, atol: float = SUM_ATOL) -> np.ndarray:
    """Validate preferences on the simplex; return them as a float64 ``(n, n_obj)`` array.

    A 1-D input is one preference. Raises ``ValueError`` naming the first bad row when an
    entry is negative or not finite, or a row does not sum to 1 within ``atol``, or when
    the number of objectives differs from ``n_obj`` (if given).
    """
    P = np.asarray(prefs, dtype=np.float64)
    if P.ndim == 1:
        P = P[None, :]
    if P.ndim != 2 or P.shape[1] < 1:
        raise ValueError(f"preferences must have shape (n, n_obj), got {np.shape(prefs)}")
    if n_obj is not None and P.shape[1] != n_obj:
        raise ValueError(f"preferences have {P.shape[1]} objectives, expected {n_obj}")
    bad = ~np.isfinite(P).all(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"preference row {i} {P[i].tolist()} is not finite")
    bad = (P < 0).any(axis=1)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"preference row {i} {P[i].tolist()} has a negative entry "
                         "(not on the simplex)")
    sums = P.sum(axis=1)
    bad = np.abs(sums - 1.0) > atol
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        raise ValueError(f"preference row {i} {P[i].tolist()} sums to {sums[i]!r}, not 1 "
                         f"(tolerance {atol:g}; not on the simplex)")
    return P


def _check_region(lo, hi) -> tuple[np.ndarray, np.ndarray]:
    """The region bounds as float64 vectors clipped to ``[0, 1]``; one-line error if bad.

    After clipping, the box must meet the simplex (``sum(lo) <= 1 <= sum(hi)``);
    achievable regions computed from an ensemble's ``w_hat`` always do.
    """
    lo = np.asarray(lo, dtype=np.float64)
    hi = np.asarray(hi, dtype=np.float64)
    if lo.ndim != 1 or lo.shape != hi.shape or lo.size < 1:
        raise ValueError(f"region bounds lo and hi must be vectors of one length, got shapes "
                         f"{lo.shape} and {hi.shape}")
    if not (np.isfinite(lo).all() and np.isfinite(hi).all()):
        raise ValueError(f"region bounds must be finite, got lo={lo.tolist()} hi={hi.tolist()}")
    if (lo > hi).any():
        i = int(np.flatnonzero(lo > hi)[0])
        raise ValueError(f"empty preference region: lo[{i}]={lo[i]!r} > hi[{i}]={hi[i]!r}")
    # ``w_hat = G / sum(G)`` leaves [0, 1] when a policy has a negative objective (weak or
    # random-weight ensembles); only the part of the box that holds preferences counts,
    # and clipping keeps the Dirichlet mapping from producing negative weights.
    outside = (hi < 0) | (lo > 1)
    if outside.any():
        i = int(np.flatnonzero(outside)[0])
        raise ValueError(f"empty preference region: [lo[{i}], hi[{i}]] = [{lo[i]!r}, "
                         f"{hi[i]!r}] holds no preference weight (outside [0, 1])")
    lo, hi = np.clip(lo, 0.0, 1.0), np.clip(hi, 0.0, 1.0)
    if lo.sum() > 1 + _REGION_ATOL or hi.sum() < 1 - _REGION_ATOL:
        raise ValueError(f"preference region lo={lo.tolist()} hi={hi.tolist()} does not meet "
                         f"the simplex (need sum(lo) <= 1 <= sum(hi))")
    return lo, hi


def _check_rng(rng) -> np.random.Generator:
    if not isinstance(rng, np.random.Generator):
        raise TypeError(f"rng must be a numpy.random.Generator, got {type(rng).__name__}")
    return rng


def _check_n(n) -> int:
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ValueError(f"number of preferences must be a non-negative integer, got {n!r}")
    return int(n)


def sample_uniform(n: int, lo, hi, rng: np.random.Generator,
                   max_candidates: int = DEFAULT_MAX_CANDIDATES) -> np.ndarray:
    """High-H: uniform on the simplex, restricted to the region ``[lo, hi]``.

    ``docs/datasets.md``, "Preference distributions", High-H: ``k_i ~ Exponential(1)``,
    ``w = k / sum(k)`` (uniform on the simplex), rejection-sampled until
    ``lo_i <= w_i <= hi_i`` for every ``i``. Candidates are drawn in vectorised batches.
    Raises ``ValueError`` if the region has no area on the simplex (then rejection can never
    succeed) or if fewer than ``n`` candidates are accepted within ``max_candidates``.
    """
    n = _check_n(n)
    lo, hi = _check_region(lo, hi)
    rng = _check_rng(rng)
    m = lo.size
    if m > 1 and ((lo >= hi).any() or lo.sum() >= 1 or hi.sum() <= 1):
        # A zero-area slice of the simplex: the acceptance probability is exactly 0.
        raise ValueError(f"degenerate preference region lo={lo.tolist()} hi={hi.tolist()}: it "
                         "has no area on the simplex, so High-H rejection sampling cannot "
                         "accept (a single-policy ensemble gives lo == hi)")
    out = np.empty((n, m))
    got = drawn = 0
    batch = _FIRST_BATCH
    while got < n:
        k = rng.standard_exponential((batch, m))
        w = k / k.sum(axis=1, keepdims=True)
        ok = w[((w >= lo) & (w <= hi)).all(axis=1)]
        take = min(len(ok), n - got)
        out[got:got + take] = ok[:take]
        got += take
        drawn += batch
        if got < n:
            accepted = got  # everything accepted so far was used
            hopeless = drawn >= max_candidates or (
                drawn >= _EARLY_CHECK
                and (accepted == 0 or drawn * n / accepted > max_candidates))
            if hopeless:
                raise ValueError(
                    f"High-H rejection sampling accepted {accepted} of {drawn} candidates "
                    f"for {n} preferences in region lo={lo.tolist()} hi={hi.tolist()}: the "
                    f"region is too small (limit {max_candidates} candidates)")
        batch = min(2 * batch, _MAX_BATCH)
    return out


def _dirichlet_mapped(n: int, lo: np.ndarray, span: np.ndarray, alpha_lo: float,
                      alpha_hi: float, rng: np.random.Generator, name: str) -> np.ndarray:
    """``alpha ~ U(alpha_lo, alpha_hi)``, ``w ~ Dirichlet(alpha)``, ``w*span + lo``, renormalised.

    The Dirichlet draw is done through Gamma variates (``g_i ~ Gamma(alpha_i)``,
    ``w = g / sum(g)``) because numpy's ``Generator.dirichlet`` takes one ``alpha`` per
    call; the distribution is the same and the batch needs no Python loop.
    """
    m = lo.size
    alpha = rng.uniform(alpha_lo, alpha_hi, size=(n, m))
    g = rng.standard_gamma(alpha)
    with np.errstate(invalid="ignore", divide="ignore"):
        w = g / g.sum(axis=1, keepdims=True)
        w = w * span + lo
        w = w / w.sum(axis=1, keepdims=True)
    bad = ~np.isfinite(w).all(axis=1)
    if bad.any():
        raise ValueError(f"{name} sampling produced an undefined preference (row "
                         f"{int(np.flatnonzero(bad)[0])}) for region lo={lo.tolist()} "
                         f"span={span.tolist()}: the mapped weights sum to 0")
    return w


def _check_alpha(alpha_max) -> float:
    a = float(alpha_max)
    if not np.isfinite(a) or a <= 0:
        raise ValueError(f"alpha_max must be a positive finite number, got {alpha_max!r}")
    return a


def sample_wide(n: int, lo, hi, rng: np.random.Generator,
                alpha_max: float = DEFAULT_ALPHA_MAX) -> np.ndarray:
    """Med-H: a Dirichlet draw with random huge concentrations, mapped into the region.

    ``docs/datasets.md``, "Preference distributions", Med-H: ``alpha_i ~ U(0, alpha_max)``,
    ``w ~ Dirichlet(alpha)``, then ``w = w * range + lo`` and ``w = w / sum(w)``, with
    ``range = hi - lo``. With ``alpha_max`` this large ``w`` is nearly
    ``alpha / sum(alpha)``.
    """
    n = _check_n(n)
    lo, hi = _check_region(lo, hi)
    rng = _check_rng(rng)
    a = _check_alpha(alpha_max)
    return _dirichlet_mapped(n, lo, hi - lo, 0.0, a, rng, "Med-H")


def sample_narrow(n: int, lo, hi, rng: np.random.Generator,
                  alpha_max: float = DEFAULT_ALPHA_MAX) -> np.ndarray:
    """Low-H: as Med-H with ``alpha_i ~ U(alpha_max/3, 2*alpha_max/3)`` and a raised ``lo``.

    ``docs/datasets.md``, "Preference distributions", Low-H: ``lo`` is raised by
    ``range/3`` before the mapping, the range itself unchanged, i.e.
    ``w = w * range + lo + range/3`` and then ``w = w / sum(w)``.
    """
    n = _check_n(n)
    lo, hi = _check_region(lo, hi)
    rng = _check_rng(rng)
    a = _check_alpha(alpha_max)
    span = hi - lo
    return _dirichlet_mapped(n, lo + span / 3.0, span, a / 3.0, 2.0 * a / 3.0, rng, "Low-H")


def sample_preferences(dist: str, n: int, lo, hi, rng: np.random.Generator,
                       alpha_max: float = DEFAULT_ALPHA_MAX) -> np.ndarray:
    """``n`` preferences ``(n, n_obj)`` from a D4MORL distribution over the region ``[lo, hi]``.

    ``dist`` is ``"uniform"`` (High-H), ``"wide"`` (Med-H) or ``"narrow"`` (Low-H); see
    :func:`sample_uniform`, :func:`sample_wide`, :func:`sample_narrow`. ``alpha_max``
    only affects the Dirichlet distributions. The result depends only on the arguments and
    the Generator's state.
    """
    if dist == "uniform":
        return sample_uniform(n, lo, hi, rng)
    if dist == "wide":
        return sample_wide(n, lo, hi, rng, alpha_max=alpha_max)
    if dist == "narrow":
        return sample_narrow(n, lo, hi, rng, alpha_max=alpha_max)
    raise ValueError(f"unknown preference distribution {dist!r}; expected one of "
                     f"{', '.join(DISTRIBUTIONS)}")
