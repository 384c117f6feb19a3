"""Training curves of every run, from its ``train_log.csv`` (``peda curves``).

The trainer's loss log (:mod:`peda.training.export`: ``step,loss,lr,...,time_s``, one row every
``log_every`` steps) stays the record; this stage only draws it. For every method and
dataset of the selection, in ``OUT`` (``results/curves``):

* ``train_{method}_{dataset}.png`` -- the Snakemake report's figure: the training loss and
  any further logged losses over the steps (one colour per seed) above the learning rate;
* ``loss/train_{method}_{dataset}_seed{S}.csv`` (``step,loss``) and
  ``lr/train_{method}_{dataset}_seed{S}.csv`` (``step,lr``) -- the series ``dvc plots show``
  draws, one directory per y axis (dvc.yaml's top-level ``plots:``, docs/workflow.md "DVC").

A run whose log is absent is left out, and the command says how many were, in one line.
"""

from __future__ import annotations

import csv
import io
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: The log's step and learning-rate columns; every other column but ``time_s`` is a loss.
STEP, LR, TIME = "step", "lr", "time_s"
#: The subdirectories of the DVC series, one per y column (:func:`write_curves`).
SERIES = ("loss", LR)


@dataclass
class RunLog:
    """One run's logged columns, as float arrays by column name."""

    seed: int
    columns: dict[str, np.ndarray]

    @property
    def losses(self) -> list[str]:
        return [k for k in self.columns if k not in (STEP, LR, TIME)]


def read_log(path: str | os.PathLike, seed: int) -> RunLog:
    """A ``train_log.csv`` as float columns; one-line ``ValueError`` for a log that is not one."""
    path = Path(path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise ValueError(f"training log {path} has no rows")
    missing = [k for k in (STEP, "loss", LR) if k not in rows[0]]
    if missing:
        raise ValueError(f"training log {path} has no column {missing[0]!r}")
    cols = {}
    for k in rows[0]:
        try:
            cols[k] = np.array([float(r[k]) if r[k] not in ("", None) else np.nan for r in rows])
        except ValueError:
            raise ValueError(f"training log {path}: column {k!r} is not numeric") from None
    return RunLog(int(seed), cols)


def curves_figure(title: str, runs: list[RunLog]):
    """Losses (log scale when all positive) above the learning rate, one colour per seed."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 5.2))
    fig.subplots_adjust(left=0.14, right=0.97, bottom=0.1, top=0.88, hspace=0.3)
    ax_loss, ax_lr = fig.add_subplot(2, 1, 1), fig.add_subplot(2, 1, 2)
    styles = ["-", "--", ":", "-."]
    positive = True
    for i, run in enumerate(runs):
        colour = f"C{i % 10}"
        x = run.columns[STEP]
        for k, name in enumerate(run.losses):
            y = run.columns[name]
            positive &= bool(np.all(y[np.isfinite(y)] > 0))
            ax_loss.plot(x, y, styles[k % len(styles)], color=colour, lw=1.2,
                         label=f"seed {run.seed} {name}")
        ax_lr.plot(x, run.columns[LR], "-", color=colour, lw=1.2, label=f"seed {run.seed}")
    if positive:
        ax_loss.set_yscale("log")
    ax_loss.set_ylabel("training loss")
    ax_lr.set_ylabel("learning rate")
    ax_lr.set_xlabel("step")
    ax_loss.legend(fontsize=7, loc="best")
    fig.suptitle(title, fontsize=10)
    return fig


def curve_stem(method: str, dataset: str) -> str:
    """The file stem of a method's figure on a dataset (its seeds' series add ``_seed{S}``)."""
    return f"train_{method}_{dataset}"


def _series_csv(x: np.ndarray, y: np.ndarray, name: str) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow([STEP, name])
    for a, b in zip(x, y):
        w.writerow([f"{a:.10g}", f"{b:.6g}"])
    return buf.getvalue()


def write_curves(runs: dict[tuple[str, str], dict[int, str]], out_dir: str | os.PathLike,
                 titles: dict[tuple[str, str], str] | None = None) -> tuple[list[Path], list[str]]:
    """For every ``(method, dataset) -> {seed: train_log.csv}``: the figure and the DVC
    series (module docstring). Returns the paths written and the logs that were absent."""
    from peda.provenance import write_bytes_atomic, write_text_atomic

    out = Path(out_dir)
    written, absent = [], []
    for (method, dataset), logs in runs.items():
        found = []
        for seed, path in logs.items():
            if not Path(path).is_file():
                absent.append(str(path))
                continue
            found.append(read_log(path, seed))
        if not found:
            continue
        stem = curve_stem(method, dataset)
        title = (titles or {}).get((method, dataset), f"{method}, {dataset}")
        fig = curves_figure(title, found)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110, metadata={"Software": None})
        written.append(write_bytes_atomic(out / f"{stem}.png", buf.getvalue()))
        for run in found:
            for name in SERIES:
                written.append(write_text_atomic(
                    out / name / f"{stem}_seed{run.seed}.csv",
                    _series_csv(run.columns[STEP], run.columns[name], name)))
    if not written:
        first = absent[0] if absent else "none selected"
        raise FileNotFoundError(f"no training logs for the selection (first: {first})")
    return written, absent


def selection_runs(models_dir: str | os.PathLike, envs, methods, qualities, dists, n_traj: int,
                   seeds) -> tuple[dict, dict]:
    """The selection's runs as ``(method, dataset) -> {seed: log path}`` (the layout of
    ``docs/architecture.md``) and their figure titles."""
    import peda.vocab as vocab
    from peda.report.tables import dataset_label, display_name, env_label
    from peda.training.export import LOG

    runs, titles = {}, {}
    for m in methods:
        for env in envs:
            for q in qualities:
                for d in dists:
                    ds = vocab.dataset_name(env, n_traj, q, d)
                    runs[(m, ds)] = {int(s): str(Path(models_dir) / m / ds / f"seed{s}" / LOG)
                                     for s in seeds}
                    titles[(m, ds)] = (f"{display_name(m)}: {env_label(env)}, "
                                       f"{dataset_label(q, d)} ({n_traj} trajectories)")
    return runs, titles


def add_cli(sub) -> None:
    from peda.vocab import DISTRIBUTIONS, MAIN_DISTRIBUTION, QUALITIES

    p = sub.add_parser("curves", help="training loss and learning-rate curves of every run",
                       description="Per method and dataset: the runs' training losses and "
                                   "learning rate from their train_log.csv (PNG), and the "
                                   "series dvc plots reads (CSV).")
    p.add_argument("--models-dir", default="results/models", help="trained runs root")
    p.add_argument("--out-dir", default="results/curves")
    p.add_argument("--envs", nargs="+", required=True)
    p.add_argument("--methods", nargs="+", required=True)
    p.add_argument("--qualities", nargs="+", default=list(QUALITIES), choices=QUALITIES)
    p.add_argument("--dists", nargs="+", default=[MAIN_DISTRIBUTION], choices=DISTRIBUTIONS)
    p.add_argument("--n-traj", type=int, default=50000, help="trajectories per dataset (its name)")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2], help="training seeds")
    p.set_defaults(func=_cmd_curves)


def _cmd_curves(args) -> int:
    import sys

    runs, titles = selection_runs(args.models_dir, args.envs, args.methods, args.qualities,
                                  args.dists, args.n_traj, args.seeds)
    written, absent = write_curves(runs, args.out_dir, titles)
    for p in written:
        print(p)
    if absent:
        n = sum(len(v) for v in runs.values())
        print(f"peda curves: warning: {len(absent)} of {n} training logs missing, left out "
              f"(first: {absent[0]})", file=sys.stderr)
    return 0
