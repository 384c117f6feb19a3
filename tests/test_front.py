"""The front approximator f(w) (peda.front) and ``peda fit-front``: the points it is fitted
on, determinism, the file format and one-line errors."""

from __future__ import annotations

import numpy as np
import pytest

from peda.front import FrontApproximator, FrontConfig, FrontError, fit_points


def _dataset(tmp_path, n=30, seed=0):
    from peda.datasets import save
    from tests.test_variants import synthetic

    ds = synthetic(n, seed=seed)
    path = tmp_path / "MO-Swimmer-v2_30_expert_uniform.h5"
    save(ds, path)
    return ds, path


def test_fitted_on_the_non_dominated_trajectories_only():
    prefs = np.array([[0.1, 0.9], [0.5, 0.5], [0.9, 0.1], [0.5, 0.5]])
    returns = np.array([[1.0, 9.0], [5.0, 5.0], [9.0, 1.0], [4.0, 4.0]])   # the last dominated
    X, Y = fit_points(prefs, returns)
    assert Y.tolist() == returns[:3].tolist() and X.tolist() == prefs[:3].tolist()
    front = FrontApproximator.fit(prefs, returns, FrontConfig(steps=400))
    assert front.info["n_fit"] == 3 and front.info["n_trajectories"] == 4
    assert front.predict(prefs).shape == (4, 2)
    # it learns the map: far better than predicting the mean return
    err = np.abs(front.predict(X) - Y).max()
    assert err < np.abs(Y - Y.mean(0)).max() / 2, err


@pytest.mark.parametrize("prefs, returns, match", [
    (np.zeros((0, 2)), np.zeros((0, 2)), "no trajectories"),
    (np.ones((3, 2)) / 2, np.ones((3, 3)), "must both have shape"),
    (np.array([[0.5, 0.5], [np.nan, 0.5]]), np.ones((2, 2)), "trajectory 1: preferences"),
])
def test_bad_fit_input_is_one_line(prefs, returns, match):
    with pytest.raises(FrontError, match=match) as e:
        fit_points(prefs, returns)
    assert "\n" not in str(e.value)


def test_bad_config_is_one_line():
    with pytest.raises(FrontError, match="steps must be an integer >= 1"):
        FrontConfig(steps=0)
    assert FrontConfig().steps == 100_000 and FrontConfig().hidden == (128, 512, 512)


def test_cli_is_deterministic_and_round_trips(tmp_path, capsys):
    from peda.cli import main

    ds, path = _dataset(tmp_path)
    out = tmp_path / "front" / "f.safetensors"
    argv = ["fit-front", "--dataset", str(path), "--out", str(out), "--steps", "30"]
    assert main(argv) == 0
    first = out.read_bytes()
    assert "non-dominated trajectories" in capsys.readouterr().out
    assert main(argv) == 0
    assert out.read_bytes() == first          # same dataset, config and seed: same bytes
    assert not list(out.parent.glob("*.tmp*"))
    front = FrontApproximator.load(out)
    assert front.info["dataset"] == path.stem and front.info["env_id"] == ds.env_id
    assert front.info["config"]["steps"] == 30
    prov = front.info["provenance"]
    assert len(prov["inputs"]["dataset"]) == 64         # the dataset file's sha256
    assert "created_utc" not in prov
    # another seed, other weights
    assert main([*argv[:-2], "--steps", "30", "--seed", "1", "--out", str(tmp_path / "g.st")]) == 0
    g = FrontApproximator.load(tmp_path / "g.st")
    assert not np.allclose(g.predict(ds.preferences), front.predict(ds.preferences))


def test_cli_one_line_errors(tmp_path, capsys):
    from peda.cli import main

    out = tmp_path / "f.safetensors"
    bad = tmp_path / "bad.h5"
    bad.write_bytes(b"not hdf5")
    for argv, words in (
            (["--dataset", str(bad)], "bad.h5"),
            (["--dataset", str(tmp_path / "nope.h5")], "not found"),
    ):
        assert main(["fit-front", *argv, "--out", str(out), "--steps", "2"]) == 2
        err = capsys.readouterr().err
        assert err.startswith("peda fit-front: error:") and words in err, err
        assert err.count("\n") == 1, err
        assert not out.exists()
    # a tampered dataset (its content hash no longer matches) is refused too
    from tests.test_variants import synthetic
    from peda.datasets import save

    ds = synthetic(20, seed=2)
    save(ds, tmp_path / "d.h5")
    import h5py

    with h5py.File(tmp_path / "d.h5", "r+") as f:
        f["returns"][0, 0] += 1.0
    assert main(["fit-front", "--dataset", str(tmp_path / "d.h5"), "--out", str(out),
                 "--steps", "2"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("peda fit-front: error:") and err.count("\n") == 1, err


def test_load_refuses_a_foreign_or_damaged_file(tmp_path):
    from safetensors.torch import save_file
    import torch

    p = tmp_path / "x.safetensors"
    save_file({"w": torch.zeros(2)}, str(p))
    with pytest.raises(FrontError, match="not a peda front approximator"):
        FrontApproximator.load(p)
    p.write_bytes(b"garbage")
    with pytest.raises(FrontError, match="not a readable safetensors file") as e:
        FrontApproximator.load(p)
    assert "\n" not in str(e.value)
    with pytest.raises(FileNotFoundError):
        FrontApproximator.load(tmp_path / "none.safetensors")
