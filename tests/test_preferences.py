"""Preference lattice, the D4MORL samplers (High-H / Med-H / Low-H) and simplex checks."""

from __future__ import annotations

import numpy as np
import pytest

from peda.preferences import (DISTRIBUTIONS, check_preferences, sample_narrow,
                              sample_preferences, sample_uniform, sample_wide, simplex_grid)

# A 2-objective region as an ensemble gives it: w_hat on the simplex, so lo_1 = 1 - hi_0.
LO2, HI2 = np.array([0.2, 0.1]), np.array([0.9, 0.8])
SYM3_LO, SYM3_HI = np.full(3, 0.1), np.full(3, 0.6)


def ks_distance(x, cdf):
    x = np.sort(x)
    n = len(x)
    F = cdf(x)
    return max(np.max(np.arange(1, n + 1) / n - F), np.max(F - np.arange(n) / n))


# --- lattice ------------------------------------------------------------------------------

@pytest.mark.parametrize("n_obj,div,count", [(2, 500, 501), (3, 24, 325), (3, 25, 351), (1, 3, 1)])
def test_simplex_grid(n_obj, div, count):
    G = simplex_grid(n_obj, div)
    assert G.shape == (count, n_obj)
    assert np.allclose(G.sum(axis=1), 1.0) and (G >= 0).all()
    assert len(np.unique(G, axis=0)) == count
    check_preferences(G)


# --- samplers: support and shape ----------------------------------------------------------

@pytest.mark.parametrize("dist", DISTRIBUTIONS)
@pytest.mark.parametrize("lo,hi", [(LO2, HI2), (SYM3_LO, SYM3_HI)])
def test_on_simplex(dist, lo, hi):
    W = sample_preferences(dist, 2000, lo, hi, np.random.default_rng(1))
    assert W.shape == (2000, len(lo))
    assert np.allclose(W.sum(axis=1), 1.0, atol=1e-12) and (W >= 0).all()
    check_preferences(W)


def test_uniform_support_and_uniformity_2d():
    W = sample_uniform(20_000, LO2, HI2, np.random.default_rng(2))
    assert (W >= LO2).all() and (W <= HI2).all()
    # uniform on the simplex restricted to the box: w_0 ~ U(lo_0, hi_0) exactly
    d = ks_distance(W[:, 0], lambda x: (x - LO2[0]) / (HI2[0] - LO2[0]))
    assert d < 0.015


def test_uniform_full_simplex_marginal():
    W = sample_uniform(20_000, np.zeros(3), np.ones(3), np.random.default_rng(3))
    # a coordinate of a uniform point on the 2-simplex is Beta(1, 2)
    assert ks_distance(W[:, 1], lambda x: 1 - (1 - x) ** 2) < 0.015


def test_uniform_symmetric_region_3d():
    W = sample_uniform(20_000, SYM3_LO, SYM3_HI, np.random.default_rng(4))
    assert (W >= SYM3_LO).all() and (W <= SYM3_HI).all()
    assert np.allclose(W.mean(axis=0), 1 / 3, atol=0.005)
    # spread over the region, not collapsed near the centre
    assert W.min(axis=0).max() < 0.12 and W.max(axis=0).min() > 0.58


def test_wide_maps_dirichlet_ratio_into_region():
    W = sample_wide(20_000, LO2, HI2, np.random.default_rng(5))
    assert (W >= LO2 - 1e-12).all() and (W <= HI2 + 1e-12).all()
    # for an ensemble-shaped 2-D region the mapping needs no renormalisation, so
    # z = (w_0 - lo_0) / range_0 ~ U1 / (U1 + U2) with U_i ~ U(0, 1) (up to ~1e-3 of
    # Dirichlet noise at alpha ~ 1e7), whose CDF is t / (2 (1 - t)) below 1/2
    z = (W[:, 0] - LO2[0]) / (HI2[0] - LO2[0])
    cdf = lambda t: np.where(t <= 0.5, t / (2 * (1 - t)), 1 - (1 - t) / (2 * t))  # noqa: E731
    assert ks_distance(z, cdf) < 0.015


def test_narrow_concentrated_in_middle():
    lo, hi = np.array([0.1, 0.1]), np.array([0.9, 0.9])
    r = 0.8
    W = sample_narrow(20_000, lo, hi, np.random.default_rng(6))
    # w_0 = (lo_0 + r/3 + r d) / (1 + 2r/3) with d in [1/3, 2/3] (Dirichlet noise ~1e-3)
    lower = (0.1 + 2 * r / 3) / (1 + 2 * r / 3)
    upper = (0.1 + r) / (1 + 2 * r / 3)
    assert W[:, 0].min() > lower - 2e-3 and W[:, 0].max() < upper + 2e-3
    assert W[:, 0].min() < lower + 0.01 and W[:, 0].max() > upper - 0.01
    # inside the middle third of the region, centred
    assert (W[:, 0] > 0.1 + r / 3).all() and (W[:, 0] < 0.1 + 2 * r / 3).all()
    assert abs(W[:, 0].mean() - 0.5) < 0.003
    # narrower than Med-H on the same region (lower entropy)
    V = sample_wide(20_000, lo, hi, np.random.default_rng(6))
    assert W[:, 0].std() < 0.5 * V[:, 0].std()


def test_narrow_symmetric_3d_centred():
    W = sample_narrow(5000, SYM3_LO, SYM3_HI, np.random.default_rng(7))
    assert np.allclose(W.mean(axis=0), 1 / 3, atol=0.005)
    lo3 = SYM3_LO + (SYM3_HI - SYM3_LO) / 3
    hi3 = SYM3_LO + 2 * (SYM3_HI - SYM3_LO) / 3
    assert (W > lo3).all() and (W < hi3).all()


def test_alpha_max_controls_concentration():
    lo, hi = np.zeros(2), np.ones(2)
    # small alphas: the Dirichlet draw itself is noisy, pushing mass towards the corners
    noisy = sample_wide(5000, lo, hi, np.random.default_rng(8), alpha_max=1.0)
    sharp = sample_wide(5000, lo, hi, np.random.default_rng(8), alpha_max=1e6)
    assert (noisy[:, 0] < 0.05).mean() > 3 * (sharp[:, 0] < 0.05).mean()


@pytest.mark.parametrize("dist", DISTRIBUTIONS)
def test_region_outside_unit_box_is_clipped(dist):
    # a weak ensemble (one policy with a negative objective) gives w_hat outside [0, 1]
    lo, hi = np.array([-0.18, 0.82]), np.array([0.18, 1.18])
    W = sample_preferences(dist, 2000, lo, hi, np.random.default_rng(3))
    check_preferences(W)
    assert W[:, 0].max() <= 0.18 + 1e-9 and W[:, 1].min() >= 0.82 - 1e-9
    assert np.array_equal(W, sample_preferences(dist, 2000, np.clip(lo, 0, 1),
                                                np.clip(hi, 0, 1), np.random.default_rng(3)))


def test_degenerate_region_dirichlet_is_the_point():
    p = np.array([0.3, 0.7])
    for dist in ("wide", "narrow"):
        W = sample_preferences(dist, 4, p, p, np.random.default_rng(0))
        assert np.allclose(W, p)


# --- determinism --------------------------------------------------------------------------

@pytest.mark.parametrize("dist", DISTRIBUTIONS)
def test_deterministic(dist):
    a = sample_preferences(dist, 50, LO2, HI2, np.random.default_rng(11))
    b = sample_preferences(dist, 50, LO2, HI2, np.random.default_rng(11))
    c = sample_preferences(dist, 50, LO2, HI2, np.random.default_rng(12))
    assert np.array_equal(a, b)
    assert not np.allclose(a, c)


@pytest.mark.parametrize("dist", DISTRIBUTIONS)
def test_per_trajectory_generators(dist):
    # the collector's use: one Generator per trajectory, n = 1
    seeds = np.random.SeedSequence(5).spawn(20)
    rows = [sample_preferences(dist, 1, LO2, HI2, np.random.default_rng(s))[0] for s in seeds]
    again = [sample_preferences(dist, 1, LO2, HI2, np.random.default_rng(s))[0] for s in seeds]
    assert np.array_equal(rows, again)
    assert len(np.unique(np.round(rows, 12), axis=0)) == 20


def test_uniform_prefix_consistent():
    one = sample_uniform(1, SYM3_LO, SYM3_HI, np.random.default_rng(9))
    many = sample_uniform(500, SYM3_LO, SYM3_HI, np.random.default_rng(9))
    assert np.array_equal(one[0], many[0])


# --- errors -------------------------------------------------------------------------------

def test_unknown_distribution():
    with pytest.raises(ValueError, match="'medium'"):
        sample_preferences("medium", 3, LO2, HI2, np.random.default_rng(0))


@pytest.mark.parametrize("dist", DISTRIBUTIONS)
def test_bad_regions(dist):
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match=r"lo\[1\]"):
        sample_preferences(dist, 3, [0.2, 0.9], [0.9, 0.8], rng)
    with pytest.raises(ValueError, match=r"lo\[0\], hi\[0\].*outside \[0, 1\]"):
        sample_preferences(dist, 3, [1.2, 0.0], [1.5, 1.0], rng)
    with pytest.raises(ValueError, match="does not meet the simplex"):
        sample_preferences(dist, 3, [0.6, 0.6], [0.9, 0.9], rng)
    with pytest.raises(ValueError, match="same length|one length"):
        sample_preferences(dist, 3, [0.1, 0.1], [0.9, 0.9, 0.9], rng)
    with pytest.raises(ValueError, match="non-negative integer"):
        sample_preferences(dist, -1, LO2, HI2, rng)
    with pytest.raises(TypeError, match="Generator"):
        sample_preferences(dist, 3, LO2, HI2, 0)
    assert sample_preferences(dist, 0, LO2, HI2, rng).shape == (0, 2)


def test_uniform_degenerate_and_hopeless_regions():
    rng = np.random.default_rng(0)
    with pytest.raises(ValueError, match="degenerate"):
        sample_uniform(1, [0.3, 0.7], [0.3, 0.7], rng)
    # a sliver around the centre of the 2-simplex: acceptance ~ 3e-8
    lo, hi = np.full(3, 1 / 3 - 1e-4), np.full(3, 1 / 3 + 1e-4)
    with pytest.raises(ValueError, match="accepted 0 of"):
        sample_uniform(1, lo, hi, rng, max_candidates=100_000)
    with pytest.raises(ValueError, match="too small"):
        sample_uniform(1, lo, hi, rng)  # default cap: fails after the early check


def test_alpha_max_validated():
    with pytest.raises(ValueError, match="alpha_max"):
        sample_wide(1, LO2, HI2, np.random.default_rng(0), alpha_max=0)


# --- check_preferences --------------------------------------------------------------------

def test_check_preferences():
    out = check_preferences([[0.25, 0.75], [1.0, 0.0]])
    assert out.dtype == np.float64 and out.shape == (2, 2)
    assert check_preferences([0.5, 0.5]).shape == (1, 2)
    check_preferences([[1 / 3, 1 / 3, 1 / 3 + 5e-7]])  # within 1e-6
    with pytest.raises(ValueError, match="row 1 .*negative"):
        check_preferences([[0.5, 0.5], [1.2, -0.2]])
    with pytest.raises(ValueError, match="row 2 .*sums to"):
        check_preferences([[0.5, 0.5], [0.5, 0.5], [0.5, 0.51]])
    with pytest.raises(ValueError, match="row 0 .*not finite"):
        check_preferences([[np.nan, 1.0]])
    with pytest.raises(ValueError, match="3 objectives, expected 2"):
        check_preferences([[0.2, 0.3, 0.5]], n_obj=2)
    with pytest.raises(ValueError, match="shape"):
        check_preferences(np.ones((1, 1, 2)))
