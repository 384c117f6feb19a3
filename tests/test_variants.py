"""Shattered and Narrow variants (docs/datasets.md, "Variants")."""

from __future__ import annotations

import numpy as np
import pytest

from peda.cli import main
from peda.datasets import Dataset, content_hash, load, save
from peda.variants import make_variant, removed_ranges, variant_indices
from tests.conftest import rerun_a_second_later_gives_the_same_bytes


def synthetic(n_traj: int, seed: int = 0) -> Dataset:
    rng = np.random.default_rng(seed)
    L = rng.integers(1, 6, n_traj).astype(np.int64)
    N = int(L.sum())
    starts = np.concatenate([[0], np.cumsum(L)[:-1]]).astype(np.int64)
    rew = rng.normal(size=(N, 2))
    term = np.zeros(N, bool)
    term[starts + L - 1] = True
    ds = Dataset("MO-HalfCheetah-v2", rng.normal(size=(N, 17)).astype(np.float32),
                 rng.uniform(-1, 1, (N, 6)).astype(np.float32), rew, term, np.zeros(N, bool),
                 rng.dirichlet([2, 2], n_traj), np.add.reduceat(rew, starts, axis=0), L, starts,
                 np.arange(n_traj), np.arange(n_traj) * 7, rng.normal(size=(n_traj, 17)).astype(np.float32),
                 {"name": f"MO-HalfCheetah-v2_{n_traj}_expert_uniform", "env_id": "MO-HalfCheetah-v2",
                  "quality": "expert", "dist": "uniform", "seed": 1})
    ds.meta["content_hash"] = content_hash(ds)
    return ds.validate()


@pytest.mark.parametrize("n", [100, 1000, 50000, 37])
def test_removed_ranges_sizes(n):
    sh = removed_ranges("shattered", n)
    assert len(sh) == 3
    hole = int(np.floor(0.1 * n + 0.5))
    assert all(b - a == hole for a, b in sh)
    # four kept pieces of (nearly) equal size around the three holes
    bounds = [0] + [x for r in sh for x in r] + [n]
    kept = [bounds[2 * k + 1] - bounds[2 * k] for k in range(4)]
    assert sum(kept) == n - 3 * hole and max(kept) - min(kept) <= 1
    nar = removed_ranges("trimmed", n)
    cut = int(np.floor(0.15 * n + 0.5))
    assert nar == [(0, cut), (n - cut, n)]


def test_removed_ranges_paper_scale_fractions():
    n = 50000
    assert sum(b - a for a, b in removed_ranges("shattered", n)) == 15000
    assert removed_ranges("shattered", n) == [(8750, 13750), (22500, 27500), (36250, 41250)]
    assert sum(b - a for a, b in removed_ranges("trimmed", n)) == 15000


def test_trimmed_keeps_the_middle_of_the_first_preference():
    ds = synthetic(200)
    v = make_variant(ds, "trimmed")
    w = np.sort(ds.preferences[:, 0])
    assert v.n_traj == 140
    assert v.preferences[:, 0].min() == w[30] and v.preferences[:, 0].max() == w[169]
    assert v.meta["variant"] == "trimmed"


def test_shattered_cuts_three_preference_holes_and_keeps_order():
    ds = synthetic(200, seed=1)
    v = make_variant(ds, "shattered")
    assert v.n_traj == 140
    kept, ranges = variant_indices("shattered", ds.preferences)
    assert np.all(np.diff(kept) > 0)  # original order
    assert np.array_equal(v.reset_seeds, ds.reset_seeds[kept])
    w = v.preferences[:, 0]
    holes = v.meta["removed_pref0_intervals"]
    assert len(holes) == 3
    for lo, hi in holes:
        assert not ((w >= lo) & (w <= hi)).any()
        inside = ((ds.preferences[:, 0] >= lo) & (ds.preferences[:, 0] <= hi)).sum()
        assert inside == 20
    # trajectories are copied whole
    for j, i in enumerate(kept):
        assert np.array_equal(v.observations[v.slice(j)], ds.observations[ds.slice(i)])
        assert np.array_equal(v.returns[j], ds.returns[i])
    assert v.meta["source"]["content_hash"] == ds.meta["content_hash"]
    assert v.meta["content_hash"] == content_hash(v) != ds.meta["content_hash"]
    assert v.meta["name"] == ds.meta["name"] + "_shattered"


def test_variant_cli(tmp_path, capsys):
    ds = synthetic(60)
    save(ds, tmp_path / "in.h5")
    out = tmp_path / "out" / "v.h5"
    assert main(["variant", "--kind", "shattered", "--dataset", str(tmp_path / "in.h5"),
                 "--out", str(out)]) == 0
    v = load(out)
    assert v.n_traj == 42 and v.meta["variant"] == "shattered"
    assert v.meta["source"]["file"] == str(tmp_path / "in.h5")
    assert "provenance" in v.meta and v.meta["content_hash"] == content_hash(v)
    # same input, same content
    assert main(["variant", "--kind", "shattered", "--dataset", str(tmp_path / "in.h5"),
                 "--out", str(tmp_path / "v2.h5")]) == 0
    assert load(tmp_path / "v2.h5").meta["content_hash"] == v.meta["content_hash"]
    capsys.readouterr()
    assert main(["variant", "--kind", "holey", "--dataset", str(tmp_path / "in.h5"),
                 "--out", str(tmp_path / "x.h5")]) == 2
    err = capsys.readouterr().err
    assert "argument --kind: invalid choice: 'holey'" in err and len(err.strip().splitlines()) == 1
    bad = tmp_path / "bad.h5"
    bad.write_bytes((tmp_path / "in.h5").read_bytes()[:500])
    assert main(["variant", "--kind", "trimmed", "--dataset", str(bad), "--out",
                 str(tmp_path / "y.h5")]) == 2
    err = capsys.readouterr().err
    assert "bad.h5" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "x.h5").exists() and not (tmp_path / "y.h5").exists()


def test_the_same_variant_built_twice_a_second_apart_has_the_same_bytes(tmp_path, capsys):
    """No time or host in the file: ``peda variant`` of the same input, a second later, writes
    the same bytes (so a rerun changes no checksum downstream); so does ``save`` itself."""
    import time

    src = save(synthetic(60), tmp_path / "in.h5")
    out = tmp_path / "out" / "v.h5"
    rerun_a_second_later_gives_the_same_bytes(
        ["variant", "--kind", "shattered", "--dataset", str(src), "--out", str(out)], out)
    assert "created_utc" not in load(out).meta["provenance"]
    resaved = save(load(src), tmp_path / "again.h5").read_bytes()
    time.sleep(1.1)
    assert save(load(src), tmp_path / "again.h5").read_bytes() == resaved
