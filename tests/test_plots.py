"""Pareto and return-following figures (peda.report.plots): the plotted data, not only files."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from peda import cli
from peda.report import plots as pl
from peda.report import tables as tb
from tests.test_tables import (ENVS, HV, METHODS, N_TRAJ, SEEDS, _front, hv_value,
                               write_synthetic_results)


@pytest.fixture
def results(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return write_synthetic_results(Path("eval"))


def _sel(results, qualities=("expert",)):
    return tb.Selection(results, ENVS, METHODS, list(qualities), ["uniform"], N_TRAJ, SEEDS)


def _axis(fig, prefix):
    return next(ax for ax in fig.axes if ax.get_title().startswith(prefix))


def _scatter(ax, label):
    return next(c for c in ax.collections if c.get_label() == label)


def test_tolerant_dominance():
    P = np.array([[0, 10], [5, 5], [10, 0], [4, 4], [4.9, 4.9]], dtype=float)
    # Range 10 per objective, 5 %: beaten by >= 0.5 in both objectives counts as dominated.
    np.testing.assert_array_equal(pl.dominated_with_tolerance(P, 0.05),
                                  [False, False, False, True, False])
    np.testing.assert_array_equal(pl.dominated_with_tolerance(P, 0.0),
                                  [False, False, False, True, True])
    for bad in (-0.1, float("nan"), float("inf"), 1.5):
        with pytest.raises(ValueError, match=r"tolerance must be a finite fraction of the "
                                             r"range in \[0, 1\], got"):
            pl.dominated_with_tolerance(P, bad)


def test_pareto_figure_colours_points_over_the_behavior_front():
    pts = np.array([[0, 10], [5, 5], [10, 0], [4, 4], [4.9, 4.9]], dtype=float)
    prefs = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
    s = pl.SeriesData("MODT(P)", prefs, pts, pts, 3, 3)
    gone = pl.SeriesData("CQL(P)", None, None, None, 0, 3)
    B = np.array([[11, 1], [1, 11], [7, 7], [6, 6]], dtype=float)  # (6, 6) is dominated
    fig = pl.pareto_figure("Hopper, High-H-Expert", [s, gone], B, tolerance=0.05)
    ax = _axis(fig, "MODT(P)")
    np.testing.assert_allclose(_scatter(ax, "dominated").get_offsets(), [[4, 4]])
    np.testing.assert_allclose(_scatter(ax, "non-dominated").get_offsets(), pts[[0, 1, 2, 4]])
    line = next(ln for ln in ax.lines if ln.get_label() == "B front")
    np.testing.assert_allclose(np.c_[line.get_xdata(), line.get_ydata()], [[1, 11], [7, 7], [11, 1]])
    assert "4/5 non-dominated" in ax.get_title()
    assert "missing" in _axis(fig, "CQL(P)").get_title()  # shown, not dropped
    assert "5%" in fig.get_suptitle()  # the tolerance is stated


def test_pareto_figure_three_objectives():
    rng = np.random.default_rng(0)
    pts = rng.uniform(0, 1, (20, 3))
    s = pl.SeriesData("MORvS(P)", np.full((20, 3), 1 / 3), pts, pts, 1, 1)
    fig = pl.pareto_figure("Hopper-3obj", [s], pts, tolerance=0.0)
    ax = _axis(fig, "MORvS(P)")
    assert ax.name == "3d"
    dom = _scatter(ax, "dominated")
    from peda.metrics import pareto_mask

    got = np.stack([np.asarray(a) for a in dom._offsets3d], 1)
    np.testing.assert_allclose(got, pts[~pareto_mask(pts)])


def test_return_following_figure_data():
    """The paper's view: normalised weighted target against normalised weighted return, the
    oracle line, the data's range shaded, out-of-range targets apart, the gap in the title."""
    prefs = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
    targets = np.array([[100.0, 0.0], [50.0, 60.0], [0.0, 120.0]])   # the last: out of range
    achieved = np.array([[90.0, 5.0], [40.0, 40.0], [0.0, 100.0]])
    lo, hi = [0.0, 0.0], [100.0, 100.0]
    s = pl.SeriesData("MORvS(P)", prefs, targets, achieved, 3, 3)
    fig = pl.return_following_figure("Walker2d", [s], (lo, hi))
    ax = _axis(fig, "MORvS(P)")
    np.testing.assert_allclose(_scatter(ax, "target in range").get_offsets(),
                               [[1.0, 0.9], [0.55, 0.4]])
    np.testing.assert_allclose(_scatter(ax, "target out of range").get_offsets(), [[1.2, 1.0]])
    oracle = next(ln for ln in ax.lines if ln.get_label() == "oracle")
    np.testing.assert_allclose(oracle.get_xdata(), oracle.get_ydata())   # y = x
    band = next(p for p in ax.patches if p.get_label() == "data's range")
    assert (band.get_x(), band.get_x() + band.get_width()) == (0.0, 1.0)
    assert "gap within 0.125, outside 0.200" in ax.get_title()   # (0.1 + 0.15) / 2; 0.2
    fig = pl.return_following_figure("Walker2d", [s], None)
    assert "dataset range unknown" in fig.get_suptitle()
    assert not any(p.get_label() == "data's range" for p in fig.axes[0].patches)
    fig = pl.return_following_figure("Walker2d", [], (lo, hi))
    assert "no return-conditioned method" in fig.axes[0].texts[0].get_text()


def test_return_following_gap_in_the_title_is_the_seeds_mean():
    """Like the table: the gap of each seed, then their mean (not the gap of the mean)."""
    from peda.report.following import return_following_gap

    prefs = np.array([[1.0, 0.0], [0.0, 1.0]])
    g = np.array([[50.0, 0.0], [0.0, 50.0]])
    runs = [(g, g + 10.0), (g, g - 10.0)]   # each 0.1 off the line; their mean is on it
    s = pl.SeriesData("MODT(P)", prefs, g, g, 2, 2, runs)
    fig = pl.return_following_figure("Hopper", [s], ([0.0, 0.0], [100.0, 100.0]))
    assert return_following_gap(prefs, g, g, [0, 0], [100, 100]) == 0.0
    assert "gap within 0.100, outside none" in fig.axes[0].get_title()


def test_a_missing_method_on_three_objectives_is_a_panel():
    pts = np.random.default_rng(0).uniform(0, 1, (6, 3))
    s = pl.SeriesData("MORvS(P)", np.full((6, 3), 1 / 3), pts, pts, 1, 1)
    gone = pl.SeriesData("CQL(P)", None, None, None, 0, 3)
    fig = pl.pareto_figure("Hopper-3obj", [s, gone], pts, tolerance=0.0)
    assert "missing" in _axis(fig, "CQL(P)").get_title()


def test_series_are_averaged_over_seeds(results):
    s = pl.load_series(_sel(results), "modt_p", "MO-Hopper-v2", "expert", "uniform")
    want = np.mean([_front("MO-Hopper-v2", hv_value("MO-Hopper-v2", "expert", "uniform",
                                                     "modt_p", k)) for k in SEEDS], axis=0)
    np.testing.assert_allclose(s.achieved, want)
    assert s.n_seeds == 3 and s.name == "MODT(P)"
    partial = pl.load_series(_sel(results), "bc_p", "MO-Swimmer-v2", "expert", "uniform")
    assert (partial.n_seeds, partial.expected) == (2, 3)
    assert tb.behavior_data_range(_sel(results), "MO-Hopper-v2", "expert", "uniform") == (
        [0.0, 0.0], [math.sqrt(HV[("MO-Hopper-v2", "expert")]["behavior"])] * 2)
    assert len(s.runs) == 3


def test_write_plots_files_and_reproducibility(results, tmp_path):
    # One environment and two methods keep this cheap (matplotlib layout dominates).
    sel = tb.Selection(results, ["MO-Swimmer-v2"], ["bc_p", "modt_p"], ["expert"], ["uniform"],
                       N_TRAJ, SEEDS)
    a = pl.write_plots(sel, tmp_path / "p1", progress=False)
    b = pl.write_plots(sel, tmp_path / "p2", progress=False)
    names = sorted(p.name for p in a)
    assert names == ["pareto_MO-Swimmer-v2_expert_uniform.pdf",
                     "pareto_MO-Swimmer-v2_expert_uniform.png", "provenance.json",
                     "return_following_MO-Swimmer-v2_expert_uniform.pdf",
                     "return_following_MO-Swimmer-v2_expert_uniform.png"]
    for p, q in zip(sorted(a), sorted(b)):
        if p.suffix == ".json":
            continue
        data = p.read_bytes()
        assert len(data) > 5000
        assert data[:4] in (b"\x89PNG", b"%PDF")
        assert data == q.read_bytes(), f"{p.name} is not reproducible"


def test_return_following_figure_draws_the_return_conditioned_methods(results, tmp_path,
                                                                       monkeypatch):
    """From the tiny result set: the methods a target steers (not BC(P), not a user's
    unregistered method), with the dataset's per-objective range from B's result."""
    seen = []
    draw = pl.return_following_figure

    def spy(title, series, span=None):
        seen.append(([s.name for s in series], span))
        return draw(title, series, span)

    monkeypatch.setattr(pl, "return_following_figure", spy)
    sel = tb.Selection(results, ["MO-Hopper-v2"], METHODS, ["expert"], ["uniform"], N_TRAJ, SEEDS)
    pl.write_plots(sel, tmp_path / "p", progress=False)
    assert seen == [(["MODT(P)", "MORvS(P)"],
                     ([0.0, 0.0], [math.sqrt(HV[("MO-Hopper-v2", "expert")]["behavior"])] * 2))]


def test_cli_plots(results, tmp_path, capsys):
    saved = cli.STAGE_MODULES
    cli.STAGE_MODULES = ["peda.report.cli"]
    try:
        out = tmp_path / "plots"
        rc = cli.main(["plots", "--eval-dir", str(results), "--out-dir", str(out), "--envs",
                       "MO-Hopper-v2", "--methods", "modt_p", "--qualities", "amateur",
                       "--n-traj", str(N_TRAJ), "--tolerance", "0.03", "--no-progress"])
        assert rc == 0
        assert (out / "pareto_MO-Hopper-v2_amateur_uniform.pdf").is_file()
        rc = cli.main(["plots", "--eval-dir", str(results), "--envs", "MO-Nope-v0",
                       "--methods", "modt_p"])
        assert rc == 2 and "unknown environment 'MO-Nope-v0'" in capsys.readouterr().err
        fresh = tmp_path / "plots-nan"
        rc = cli.main(["plots", "--eval-dir", str(results), "--out-dir", str(fresh), "--envs",
                       "MO-Hopper-v2", "--methods", "modt_p", "--qualities", "amateur",
                       "--n-traj", str(N_TRAJ), "--tolerance", "nan", "--no-progress"])
        err = capsys.readouterr().err.strip().splitlines()
        assert rc == 2 and len(err) == 1 and "tolerance must be a finite fraction" in err[0]
        assert not fresh.exists() or not any(fresh.iterdir())
    finally:
        cli.STAGE_MODULES = saved


def test_plots_refuse_a_tampered_result_file(results, tmp_path):
    """The plots read results through the same check as the tables: non-finite arrays and
    a record of another method placed at this one's path are refused, naming the file."""
    import json

    from peda.results import EvaluationError, load_result, npz_bytes

    path = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed1.json"
    _, arrays = load_result(path)
    arrays["aggregated"][0, 1] = np.inf
    path.with_suffix(".npz").write_bytes(npz_bytes(arrays))
    with pytest.raises(EvaluationError, match=r"seed1\.npz: 'aggregated' is not finite"):
        pl.load_series(_sel(results), "modt_p", "MO-Hopper-v2", "expert", "uniform")
    b = results / "behavior" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform.json"
    rec = json.loads(b.read_text())
    rec["method"] = "modt_p"
    b.write_text(json.dumps(rec))
    with pytest.raises(EvaluationError, match=r"holds method 'modt_p', but its path is that of "
                                              r"method 'behavior'"):
        pl.load_series(_sel(results), "behavior", "MO-Hopper-v2", "expert", "uniform")
