"""Training curves (peda.report.curves): the figure and the DVC series read back from real
training logs, absent logs, bad logs, ``peda curves``, and ``dvc plots show`` on them."""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
import torch

from peda import cli
from peda.report import curves as cv
from peda.train import Trainer
from peda.training.export import LOG
from tests.test_methods import synthetic_dataset, tiny

torch.set_num_threads(1)

N_TRAJ = 10
ENV = "MO-Hopper-v2"


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Two seeds of bc_p trained for 8 steps, laid out as results/models (expert, uniform)."""
    from peda import vocab
    from peda.rtg import RTGRegressor

    ds = synthetic_dataset(n_traj=N_TRAJ, T=30, seed=7)
    rtg = RTGRegressor.fit(ds.preferences, ds.returns, env_id=ds.env_id)
    root = tmp_path_factory.mktemp("models")
    name = vocab.dataset_name(ds.env_id, N_TRAJ, "expert", "uniform")
    for seed in (0, 1):
        o = tiny("bc_p", 8, warmup_steps=4, log_every=2, lr=0.01)
        Trainer("bc_p", ds, rtg, seed, root / "bc_p" / name / f"seed{seed}", o,
                progress=False).run()
    return root, ds.env_id, name


def _log(root, name, seed):
    with open(root / "bc_p" / name / f"seed{seed}" / LOG) as f:
        return list(csv.DictReader(f))


def test_figure_and_series_are_the_logs(runs, tmp_path):
    root, env, name = runs
    sel, titles = cv.selection_runs(root, [env], ["bc_p"], ["expert"], ["uniform"], N_TRAJ,
                                    [0, 1])
    written, absent = cv.write_curves(sel, tmp_path, titles)
    assert absent == []
    stem = cv.curve_stem("bc_p", name)
    assert (tmp_path / f"{stem}.png").read_bytes()[:4] == b"\x89PNG"
    for seed in (0, 1):
        rows = _log(root, name, seed)
        for y in cv.SERIES:
            with open(tmp_path / y / f"{stem}_seed{seed}.csv") as f:
                series = list(csv.DictReader(f))
            assert list(series[0]) == ["step", y]
            assert [r["step"] for r in series] == [r["step"] for r in rows] == ["2", "4", "6", "8"]
            np.testing.assert_allclose([float(r[y]) for r in series],
                                       [float(r[y]) for r in rows], rtol=1e-5)
    # The figure's lines are the logged columns: a loss and an lr line per seed.
    logs = [cv.read_log(root / "bc_p" / name / f"seed{s}" / LOG, s) for s in (0, 1)]
    fig = cv.curves_figure(titles[("bc_p", name)], logs)
    ax_loss, ax_lr = fig.axes
    lines = {line.get_label(): line for line in ax_loss.get_lines()}
    assert set(lines) == {"seed 0 loss", "seed 1 loss"}
    np.testing.assert_allclose(lines["seed 1 loss"].get_ydata(),
                               [float(r["loss"]) for r in _log(root, name, 1)], rtol=1e-5)
    lr = [line.get_ydata() for line in ax_lr.get_lines()]
    np.testing.assert_allclose(lr[0], [float(r["lr"]) for r in _log(root, name, 0)], rtol=1e-5)
    assert len(lr) == 2 and lr[0][-1] == pytest.approx(0.01)   # warmed up to the set lr
    assert "BC(P)" in fig._suptitle.get_text() and "High-H-Expert" in fig._suptitle.get_text()


def test_absent_and_bad_logs(runs, tmp_path):
    root, env, name = runs
    sel, _ = cv.selection_runs(root, [env], ["bc_p"], ["expert"], ["uniform"], N_TRAJ,
                               [0, 1, 2])
    written, absent = cv.write_curves(sel, tmp_path / "a")
    assert absent == [str(root / "bc_p" / name / "seed2" / LOG)]
    assert not any("seed2" in p.name for p in written)
    with pytest.raises(FileNotFoundError, match="no training logs"):
        cv.write_curves({("bc_p", name): {5: str(tmp_path / "none.csv")}}, tmp_path / "b")
    bad = tmp_path / "bad.csv"
    bad.write_text("step,loss,time_s\n1,0.5,0.1\n")
    with pytest.raises(ValueError, match="no column 'lr'"):
        cv.read_log(bad, 0)
    bad.write_text("step,loss,lr\n1,x,0.1\n")
    with pytest.raises(ValueError, match="column 'loss' is not numeric"):
        cv.read_log(bad, 0)


def test_cli_curves(runs, tmp_path, capsys, monkeypatch):
    root, env, name = runs
    monkeypatch.setattr(cli, "STAGE_MODULES", ["peda.report.curves"])
    args = ["curves", "--models-dir", str(root), "--out-dir", str(tmp_path / "c"), "--envs",
            env, "--methods", "bc_p", "--qualities", "expert", "--n-traj", str(N_TRAJ)]
    assert cli.main(args + ["--seeds", "0", "1", "2"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"peda curves: warning: 1 of 3 training logs missing, left out (first: "
                   f"{root / 'bc_p' / name / 'seed2' / LOG})"]
    assert cli.main(args + ["--seeds", "7"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("peda curves: error: no training logs")


@pytest.mark.skipif(shutil.which("dvc") is None or shutil.which("git") is None,
                    reason="dvc or git not installed")
def test_dvc_plots_show_renders_every_run(runs, tmp_path):
    """The generated dvc.yaml's curve entries, in a tiny repository: one vega plot per run
    and series, its values the log's."""
    import yaml

    from peda.workflow.plan import Plan
    from peda.workflow.dvc import FlowList, _dump, dvc_plots
    from peda.workflow.layout import CURVES

    root, env, name = runs
    repo = tmp_path / "repo"
    sel, _ = cv.selection_runs(root, [env], ["bc_p"], ["expert"], ["uniform"], N_TRAJ, [0, 1])
    cv.write_curves(sel, repo / CURVES)
    plan = Plan.from_file(Path(__file__).parents[1] / "config/smoke.yaml",
                          Path(__file__).parents[1])
    entries = [p for p in dvc_plots(plan) if isinstance(p, dict)
               and next(iter(p)).startswith(CURVES + "/")]
    (repo / "dvc.yaml").write_text(_dump({"plots": FlowList(entries)}))
    for args in (["git", "init", "-q"], ["dvc", "init", "-q"]):
        subprocess.run(args, cwd=repo, check=True, capture_output=True)
    p = subprocess.run(["dvc", "plots", "show", "--json", "-o", str(tmp_path / "out")],
                       cwd=repo, capture_output=True, text=True,
                       env={**__import__("os").environ, "DVC_NO_ANALYTICS": "1"})
    assert p.returncode == 0, p.stderr
    shown = json.loads(p.stdout)
    assert "errors" not in shown, shown["errors"]
    stem = cv.curve_stem("bc_p", name)
    expected = {f"{CURVES}/{y}/{stem}_seed{s}.csv" for y in cv.SERIES for s in (0, 1)}
    assert set(shown["data"]) == expected
    for plot_id, rendered in shown["data"].items():
        assert rendered[0]["type"] == "vega"
        values = rendered[0]["content"]["data"]["values"]
        y = plot_id.split("/")[-2]
        assert [float(v["step"]) for v in values] == [2, 4, 6, 8]
        seed = int(plot_id[-5])
        np.testing.assert_allclose([float(v[y]) for v in values],
                                   [float(r[y]) for r in _log(root, name, seed)], rtol=1e-5)
    assert yaml.safe_load((repo / "dvc.yaml").read_text())["plots"][0] == {
        f"{CURVES}/loss": {"x": "step", "y": "loss", "x_label": "step", "y_label": "loss"}}


# --- the TensorBoard switch ----------------------------------------------------------------

def _has_tensorboard() -> bool:
    try:
        import torch.utils.tensorboard  # noqa: F401
    except ImportError:
        return False
    return True


def _tiny_trainer(out, **kw):
    from peda.rtg import RTGRegressor

    ds = synthetic_dataset(n_traj=N_TRAJ, T=30, seed=7)
    rtg = RTGRegressor.fit(ds.preferences, ds.returns, env_id=ds.env_id)
    return Trainer("bc_p", ds, rtg, 0, out, tiny("bc_p", 6, log_every=2), progress=False, **kw)


def test_tensorboard_is_off_by_default(tmp_path):
    from peda.training.export import TENSORBOARD_DIR
    from peda.workflow.plan import Plan
    from peda.workflow.stages import flags, train_args
    from peda.workflow.commands import resolved_args

    out = _tiny_trainer(tmp_path / "r").run()
    assert (out / LOG).is_file() and not (out / TENSORBOARD_DIR).exists()
    repo = Path(__file__).parents[1]
    plan = Plan.from_file(repo / "config/config.yaml", repo)
    m, ds = plan.train_jobs()[0]
    args = train_args(plan, m, ds)
    assert args["tensorboard"] is False
    assert "--tensorboard" not in flags(args)     # the recorded command line is as before
    assert "--tensorboard" not in resolved_args("train", plan, method=m, dataset=ds.name)
    on = Plan(dict(plan.config, train={**plan.config["train"], "tensorboard": True}), repo,
              plan.config_path)
    assert flags(train_args(on, m, ds)).endswith(" --tensorboard")


@pytest.mark.skipif(_has_tensorboard(), reason="tensorboard is installed")
def test_tensorboard_without_the_package_is_one_line(tmp_path):
    with pytest.raises(ValueError, match="needs the tensorboard package"):
        _tiny_trainer(tmp_path / "r", tensorboard=True)
    assert not (tmp_path / "r").exists()      # refused before any training


@pytest.mark.skipif(not _has_tensorboard(), reason="tensorboard is not installed")
def test_tensorboard_scalars_are_the_log(tmp_path):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    from peda.training.export import TENSORBOARD_DIR

    out = _tiny_trainer(tmp_path / "r", tensorboard=True).run()
    with open(out / LOG) as f:
        rows = list(csv.DictReader(f))
    acc = EventAccumulator(str(out / TENSORBOARD_DIR))
    acc.Reload()
    for tag in ("loss", "lr"):
        events = acc.Scalars(f"train/{tag}")
        assert [e.step for e in events] == [int(r["step"]) for r in rows]
        np.testing.assert_allclose([e.value for e in events], [float(r[tag]) for r in rows],
                                   rtol=1e-5)
