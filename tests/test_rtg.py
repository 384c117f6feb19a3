"""The linear return regressor G = f(w) (paper Appendix D) and ``peda fit-rtg``."""

from __future__ import annotations

import json

import numpy as np
import pytest

from peda.rtg import RTGError, RTGRegressor, best_per_bin


def _simplex(n, n_obj, rng):
    return rng.dirichlet(np.ones(n_obj), size=n)


@pytest.mark.parametrize("n_obj", [2, 3])
def test_recovers_a_known_linear_map_without_exploding_coefficients(n_obj):
    rng = np.random.default_rng(1)
    A = rng.uniform(500, 3000, size=(n_obj, n_obj))  # G = A w on the simplex
    w = _simplex(400, n_obj, rng)
    G = w @ A.T + rng.normal(0, 1.0, size=(400, n_obj))
    reg = RTGRegressor.fit(w, G, env_id="MO-Hopper-v2")
    np.testing.assert_allclose(reg.coef_simplex, A, rtol=0.01)
    # The collinear [w, 1] design made the authors' coefficients 1e11-1e14; ours stay at
    # the scale of the map itself.
    assert np.abs(reg.coef).max() < 10 * np.abs(A).max()
    w_new = _simplex(50, n_obj, rng)
    np.testing.assert_allclose(reg.predict(w_new), w_new @ A.T, rtol=0.01)
    assert all(r > 0.99 for r in reg.r2)


def test_predictions_on_the_whole_simplex_are_finite_and_of_the_data_scale():
    from peda.preferences import simplex_grid

    rng = np.random.default_rng(2)
    # Data only in the middle of the simplex (like an achievable region), noisy returns.
    w0 = rng.uniform(0.3, 0.7, 300)
    w = np.stack([w0, 1 - w0], 1)
    G = np.stack([2000 * w0 + 500, 3000 * (1 - w0) + 200], 1) + rng.normal(0, 50, (300, 2))
    reg = RTGRegressor.fit(w, G)
    pred = reg.predict(simplex_grid(2, 500))
    assert pred.shape == (501, 2) and np.isfinite(pred).all()
    scale = np.abs(G).max()
    assert np.abs(pred).max() < 3 * scale


def test_single_preference_falls_back_to_the_mean_return():
    w = np.tile([[0.3, 0.7]], (20, 1))
    G = np.random.default_rng(0).normal([100, 200], 5, (20, 2))
    reg = RTGRegressor.fit(w, G)
    np.testing.assert_allclose(reg.predict([[0.3, 0.7]])[0], G.mean(0), rtol=1e-6)
    assert np.isfinite(reg.coef).all()


def test_best_per_bin_keeps_the_top_utility_in_every_bin():
    rng = np.random.default_rng(3)
    w0 = rng.uniform(0, 1, 1000)
    w = np.stack([w0, 1 - w0], 1)
    G = rng.uniform(0, 1000, (1000, 2))
    keep = best_per_bin(w, G, 0.2, n_bins=10)
    util = (w * G).sum(1)
    bins = np.minimum((w0 * 10).astype(int), 9)
    for b in range(10):
        in_bin = np.flatnonzero(bins == b)
        kept = np.intersect1d(keep, in_bin)
        assert len(kept) == int(np.ceil(0.2 * len(in_bin)))
        # Everything kept beats everything dropped in this bin.
        dropped = np.setdiff1d(in_bin, kept)
        assert util[kept].min() >= util[dropped].max()


def test_best_fraction_fit_raises_the_targets_on_mixed_quality_data():
    rng = np.random.default_rng(4)
    w0 = rng.uniform(0, 1, 2000)
    w = np.stack([w0, 1 - w0], 1)
    good = np.stack([1000 * w0, 1000 * (1 - w0)], 1)
    quality = rng.uniform(0.2, 1.0, (2000, 1))  # amateur-like: most trajectories fall short
    G = good * quality
    all_fit = RTGRegressor.fit(w, G)
    idx = best_per_bin(w, G, 0.1)
    best_fit = RTGRegressor.fit(w[idx], G[idx])
    probe = np.array([[0.5, 0.5]])
    assert (best_fit.predict(probe) > all_fit.predict(probe) * 1.3).all()


def test_bad_inputs_are_clear_errors():
    with pytest.raises(RTGError, match="NaN"):
        RTGRegressor.fit([[0.5, 0.5], [np.nan, 0.5]], [[1, 1], [2, 2]])
    with pytest.raises(RTGError, match="shape"):
        RTGRegressor.fit([[0.5, 0.5]], [[1, 1, 1]])
    reg = RTGRegressor.fit([[0.2, 0.8], [0.8, 0.2]], [[1, 4], [4, 1]])
    with pytest.raises(RTGError, match=r"shape \(n, 2\)"):
        reg.predict(np.ones((3, 3)))
    with pytest.raises(RTGError, match="best fraction"):
        best_per_bin(np.ones((2, 2)) / 2, np.ones((2, 2)), 0.0)


def test_json_round_trip_and_validation(tmp_path):
    reg = RTGRegressor.fit([[0.2, 0.8], [0.8, 0.2], [0.5, 0.5]], [[1, 4], [4, 1], [2.4, 2.6]],
                           env_id="MO-Swimmer-v2", dataset="x")
    path = reg.save(tmp_path / "r.json", {"note": "test"})
    back = RTGRegressor.load(path)
    w = np.array([[0.1, 0.9], [0.6, 0.4]])
    np.testing.assert_array_equal(back.predict(w), reg.predict(w))
    assert back.env_id == "MO-Swimmer-v2"
    d = json.loads(path.read_text())
    d["coef"] = [[1.0, 2.0]]
    (tmp_path / "bad.json").write_text(json.dumps(d))
    with pytest.raises(RTGError, match="'coef' has shape"):
        RTGRegressor.load(tmp_path / "bad.json")
    (tmp_path / "junk.json").write_text("{not json")
    with pytest.raises(RTGError, match="not valid JSON"):
        RTGRegressor.load(tmp_path / "junk.json")
    with pytest.raises(FileNotFoundError):
        RTGRegressor.load(tmp_path / "missing.json")


def test_cli_fit_rtg_writes_coefficients_r2_and_the_data_hash(tmp_path, capsys):
    from peda import datasets
    from peda.cli import main
    from peda.provenance import sha256_file
    from tests.test_methods import synthetic_dataset

    ds = synthetic_dataset("MO-Hopper-v2", n_traj=40, T=20, seed=5)
    path = datasets.save(ds, tmp_path / "MO-Hopper-v2_40_expert_uniform.h5")
    out = tmp_path / "rtg" / "r.json"
    assert main(["fit-rtg", "--dataset", str(path), "--out", str(out)]) == 0
    d = json.loads(out.read_text())
    # the recorded content hash of the arrays (datasets.save records it), not the file's bytes
    assert d["data_hash"] == datasets.content_hash(ds) != sha256_file(path)
    assert d["n_used"] == 40 and len(d["r2"]) == 2 and len(d["coef"]) == 2
    assert "provenance" in d
    reg = RTGRegressor.load(out)
    ref = RTGRegressor.fit(ds.preferences, ds.returns)
    np.testing.assert_allclose(reg.predict(ds.preferences), ref.predict(ds.preferences))

    out2 = tmp_path / "rtg" / "best.json"
    assert main(["fit-rtg", "--dataset", str(path), "--out", str(out2), "--best-fraction",
                 "0.5", "--n-bins", "4"]) == 0
    d2 = json.loads(out2.read_text())
    assert d2["best_fraction"] == 0.5 and 20 <= d2["n_used"] < 40

    assert main(["fit-rtg", "--dataset", str(tmp_path / "nope.h5"), "--out", str(out)]) == 2
    assert "not found" in capsys.readouterr().err
