"""Dataset statistics table (md/tex/csv) and the return scatter figures."""

from __future__ import annotations

import csv

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from peda.cli import main  # noqa: E402
from peda.datasets import Dataset, save  # noqa: E402
from peda.report.dataset_stats import (plot_returns, read_summary, scatter_data,  # noqa: E402
                                       write_dataset_stats)


def make(path, env_id, quality, dist, lengths, n_obj=2, seed=0, obs_dim=11, act_dim=3,
         variant=None):
    rng = np.random.default_rng(seed)
    L = np.asarray(lengths, np.int64)
    N = int(L.sum())
    starts = np.concatenate([[0], np.cumsum(L)[:-1]]).astype(np.int64)
    rew = rng.normal(loc=1.0, size=(N, n_obj))
    term = np.zeros(N, bool)
    term[starts + L - 1] = True
    ds = Dataset(env_id, rng.normal(size=(N, obs_dim)).astype(np.float32),
                 rng.uniform(-1, 1, (N, act_dim)).astype(np.float32), rew, term, np.zeros(N, bool),
                 rng.dirichlet(np.ones(n_obj), len(L)), np.add.reduceat(rew, starts, axis=0), L,
                 starts, np.zeros(len(L), np.int64), np.arange(len(L)),
                 rng.normal(size=(len(L), obs_dim)).astype(np.float32),
                 {"env_id": env_id, "quality": quality, "dist": dist, "variant": variant,
                  "name": path.stem})
    save(ds, path)
    return ds


@pytest.fixture
def datasets(tmp_path):
    d = {}
    d["he"] = make(tmp_path / "hop_e.h5", "MO-Hopper-v2", "expert", "uniform", [10] * 320, seed=1)
    d["ha"] = make(tmp_path / "hop_a.h5", "MO-Hopper-v2", "amateur", "uniform",
                   list(range(1, 41)), seed=2)
    d["hn"] = make(tmp_path / "hop_n.h5", "MO-Hopper-v2", "expert", "narrow", [5, 7], seed=3)
    d["3e"] = make(tmp_path / "h3_e.h5", "MO-Hopper-v3", "expert", "uniform", [4, 6, 8], 3, seed=4)
    d["3a"] = make(tmp_path / "h3_a.h5", "MO-Hopper-v3", "amateur", "uniform", [2, 3], 3, seed=5)
    return tmp_path, d


def test_tables_hold_the_dataset_numbers(datasets):
    root, d = datasets
    paths = sorted(root.glob("*.h5"))
    write_dataset_stats(paths, root / "tables", root / "plots")
    rows = list(csv.DictReader(open(root / "tables" / "dataset_stats.csv")))
    assert len(rows) == 5
    by = {(r["env_id"], r["quality"], r["dist"]): r for r in rows}
    for key, ds in [(("MO-Hopper-v2", "expert", "uniform"), d["he"]),
                    (("MO-Hopper-v2", "amateur", "uniform"), d["ha"]),
                    (("MO-Hopper-v3", "amateur", "uniform"), d["3a"])]:
        r = by[key]
        assert int(r["n_traj"]) == ds.n_traj and int(r["n_steps"]) == ds.n_steps
        assert float(r["mean_steps"]) == pytest.approx(ds.lengths.mean())
        assert int(r["max_steps"]) == ds.lengths.max()
        for k in range(ds.n_obj):
            assert float(r[f"obj{k + 1}_min"]) == pytest.approx(ds.returns[:, k].min())
            assert float(r[f"obj{k + 1}_mean"]) == pytest.approx(ds.returns[:, k].mean())
            assert float(r[f"obj{k + 1}_max"]) == pytest.approx(ds.returns[:, k].max())
    assert by[("MO-Hopper-v2", "expert", "uniform")]["obj1_name"] == "speed"
    assert by[("MO-Hopper-v2", "expert", "uniform")]["obj3_name"] == ""
    assert by[("MO-Hopper-v3", "expert", "uniform")]["obj3_name"] == "energy"

    md = (root / "tables" / "dataset_stats.md").read_text()
    # the paper-like row: max steps, expert and amateur mean steps, trajectories
    assert "| MO-Hopper-v2 | High-H | 40 | 10.00 | 20.50 | 320 / 40 |" in md
    assert "| MO-Hopper-v2 | Low-H | 7 | 6.00 | -- | 2 |" in md
    e = d["he"].returns[:, 1]
    assert f"| MO-Hopper-v2 | High-H | expert | jump | {e.min():.1f} | {e.mean():.1f} | {e.max():.1f} |" in md
    tex = (root / "tables" / "dataset_stats.tex").read_text()
    assert tex.count(r"\toprule") == 2 and tex.count(r"\bottomrule") == 2
    assert r"MO-Hopper-v2 & High-H & 40 & 10.00 & 20.50 & 320 / 40 \\" in tex
    assert (root / "tables" / "dataset_stats.provenance.json").is_file()
    for env in ("MO-Hopper-v2", "MO-Hopper-v3"):
        for ext in ("png", "pdf"):
            assert (root / "plots" / f"dataset_returns_{env}.{ext}").stat().st_size > 1000


def test_scatter_plots_the_dataset_returns(datasets):
    root, d = datasets
    summaries = [read_summary(root / f) for f in ("hop_e.h5", "hop_a.h5", "hop_n.h5")]
    data = scatter_data(summaries)
    panels = data["MO-Hopper-v2"]
    assert list(panels) == ["High-H", "Low-H"]
    idx_e, R_e = panels["High-H"]["expert"]
    assert len(idx_e) == 300 and len(np.unique(idx_e)) == 300  # 320 trajectories -> 300
    assert np.array_equal(R_e, d["he"].returns[idx_e])
    idx_a, R_a = panels["High-H"]["amateur"]
    assert np.array_equal(idx_a, np.arange(40))
    fig = plot_returns("MO-Hopper-v2", panels)
    ax = fig.axes[0]
    offsets = {c.get_label(): np.asarray(c.get_offsets()) for c in ax.collections}
    assert np.allclose(offsets["expert"], d["he"].returns[idx_e])
    assert np.allclose(offsets["amateur"], d["ha"].returns)
    assert "speed" in ax.get_xlabel() and "jump" in ax.get_ylabel()
    low = {c.get_label(): np.asarray(c.get_offsets()) for c in fig.axes[1].collections}
    assert list(low) == ["expert"] and np.allclose(low["expert"], d["hn"].returns)
    plt.close(fig)
    # same inputs, same points
    again = scatter_data(summaries)["MO-Hopper-v2"]["High-H"]["expert"][0]
    assert np.array_equal(again, idx_e)


def test_three_objectives_get_one_row_per_pair(datasets):
    root, d = datasets
    panels = scatter_data([read_summary(root / "h3_e.h5"), read_summary(root / "h3_a.h5")])
    fig = plot_returns("MO-Hopper-v3", panels["MO-Hopper-v3"])
    assert len(fig.axes) == 3
    pts = {c.get_label(): np.asarray(c.get_offsets()) for c in fig.axes[2].collections}
    assert np.allclose(pts["amateur"], d["3a"].returns[:, [1, 2]])
    plt.close(fig)


def test_cli_and_errors(datasets, capsys):
    root, _ = datasets
    out = root / "t"
    assert main(["dataset-stats", "--datasets", str(root / "hop_e.h5"), str(root / "hop_a.h5"),
                 "--out-dir", str(out)]) == 0
    assert (out / "dataset_stats.md").is_file() and not (root / "plots").exists()
    capsys.readouterr()
    # the same dataset twice cannot fill one table row
    assert main(["dataset-stats", "--datasets", str(root / "hop_e.h5"), str(root / "hop_e.h5"),
                 "--out-dir", str(out)]) == 2
    assert "two expert datasets" in capsys.readouterr().err
    bad = root / "bad.h5"
    bad.write_bytes(b"\x89HDF not really")
    assert main(["dataset-stats", "--datasets", str(bad), "--out-dir", str(out)]) == 2
    assert "bad.h5" in capsys.readouterr().err
    assert main(["dataset-stats", "--datasets", str(root / "missing.h5"), "--out-dir",
                 str(out)]) == 2
    assert "not found" in capsys.readouterr().err
