"""The paper's Pareto and return-following figures, from ``results/eval`` (PNG and PDF).

* ``pareto_{env}_{quality}_{dist}`` (paper Figures 2 and 6, Appendix F): one panel per
  method; each lattice point's achieved return vector (the per-point aggregate of
  ``peda evaluate``, averaged over the selected seeds as in the paper) coloured blue when
  non-dominated and red when dominated within the method's own set, drawn over the
  behaviour policy's front (grey). Like the paper (Appendix F: "a small tolerance (3%-8%)
  for points to be colored in blue") a point counts as dominated only when another point
  beats it by at least ``tolerance`` times the set's per-objective range in every
  objective; the tolerance is printed in the figure title. Hypervolume and sparsity use
  strict dominance.
* ``return_following_{env}_{quality}_{dist}`` (paper section 6, "Return distribution"):
  per return-conditioned method, the normalised weighted target ``w . norm(g)`` (``g`` the
  RTG regressor's target) against the normalised weighted return achieved ``w . norm(G)``,
  each lattice point averaged over the seeds, the oracle line ``y = x`` and the data's range
  shaded; ``norm`` maps each objective by the dataset's min and max trajectory return
  (stored in the behaviour result by ``peda evaluate-behavior --dataset``) to [0, 1]
  (:mod:`peda.report.following`). Targets outside the data's range are drawn as crosses;
  the panel title gives the gap of ``rf_gap_{quality}_{dist}``.

The drawing functions return a ``matplotlib.figure.Figure`` (no pyplot state) whose artists
carry labels, so tests read the plotted data back.
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peda.report.tables import (BEHAVIOR, Selection, behavior_data_range, dataset_label,
                                display_name, env_label, return_conditioned)

#: Dominance tolerance of the colouring, a fraction of each objective's range (paper: 3-8%).
DEFAULT_TOLERANCE = 0.05
NON_DOMINATED, DOMINATED, B_FRONT = "tab:blue", "tab:red", "0.55"


# --- data ----------------------------------------------------------------------------------
def check_tolerance(tolerance: float) -> None:
    """A dominance tolerance is a fraction of the range: finite, in [0, 1]."""
    if not (np.isfinite(tolerance) and 0 <= tolerance <= 1):
        raise ValueError(f"tolerance must be a finite fraction of the range in [0, 1], "
                         f"got {tolerance}")


def dominated_with_tolerance(points, tolerance: float = DEFAULT_TOLERANCE) -> np.ndarray:
    """Mask of the rows beaten by another row by at least ``tolerance * range`` in every
    objective (``range`` per objective over ``points``); ``tolerance = 0`` is strict Pareto
    dominance (:func:`peda.metrics.pareto_mask`)."""
    from peda.metrics import pareto_mask

    P = np.asarray(points, dtype=np.float64)
    check_tolerance(tolerance)
    if len(P) == 0:
        return np.zeros(0, dtype=bool)
    if tolerance == 0:
        return ~pareto_mask(P)
    margin = tolerance * np.ptp(P, axis=0)
    out = np.zeros(len(P), dtype=bool)
    for i in range(len(P)):
        out[i] = (P >= P[i] + margin).all(axis=1).any() if margin.any() else False
    return out


@dataclass
class SeriesData:
    """One method's lattice results averaged over the seeds found."""

    name: str
    prefs: np.ndarray | None
    targets: np.ndarray | None
    achieved: np.ndarray | None
    n_seeds: int
    expected: int
    #: Per seed found, its ``(targets, achieved)``: the gaps are taken per seed, then averaged.
    runs: list = field(default_factory=list)

    @property
    def missing(self) -> bool:
        return self.n_seeds == 0


def load_series(sel: Selection, method: str, env_id: str, quality: str, dist: str) -> SeriesData:
    """Mean over the selected seeds of a method's per-point results (B: its one file)."""
    from peda.results import check_result, load_result

    ds = sel.dataset(env_id, quality, dist)
    seeds = [None] if method == BEHAVIOR else sel.seeds
    paths = [sel.result_path(method, ds, s) for s in seeds]
    runs = []
    for p, s in zip(paths, seeds):
        if p.is_file():
            rec, arr = load_result(p)
            check_result(p, rec, env_id=env_id, method=method, dataset=ds, seed=s,
                         arrays={k: arr[k] for k in ("prefs", "targets", "aggregated")})
            if runs and not np.allclose(arr["prefs"], runs[0]["prefs"]):
                raise ValueError(f"{p} was evaluated on another preference lattice than {paths[0]}")
            runs.append(arr)
    name = "B" if method == BEHAVIOR else display_name(method)
    if not runs:
        return SeriesData(name, None, None, None, 0, len(paths))
    return SeriesData(name, runs[0]["prefs"], np.mean([r["targets"] for r in runs], axis=0),
                      np.mean([r["aggregated"] for r in runs], axis=0), len(runs), len(paths),
                      [(r["targets"], r["aggregated"]) for r in runs])


# --- figures -------------------------------------------------------------------------------
def _grid(n: int, three_d: bool = False):
    from matplotlib.figure import Figure

    ncols = min(4, max(1, n))
    nrows = math.ceil(n / ncols)
    height = 3.2 * nrows + 0.8
    fig = Figure(figsize=(3.6 * ncols, height))
    # Fixed margins: constrained layout costs more than the drawing itself here.
    fig.subplots_adjust(left=0.08 if ncols > 1 else 0.2, right=0.97, bottom=0.5 / height,
                        top=1 - 0.85 / height, wspace=0.38, hspace=0.45)
    kw = {"projection": "3d"} if three_d else {}
    axes = [fig.add_subplot(nrows, ncols, i + 1, **kw) for i in range(n)]
    return fig, axes


def _seeds_note(s: SeriesData) -> str:
    return "" if s.n_seeds == s.expected else f" ({s.n_seeds}/{s.expected} seeds)"


def _missing_panel(ax, s: SeriesData) -> None:
    ax.set_title(f"{s.name}: missing")
    text = getattr(ax, "text2D", ax.text)   # a 3-D panel places text in 3-D otherwise
    text(0.5, 0.5, "missing", transform=ax.transAxes, ha="center", va="center", color="0.4")


def pareto_figure(title: str, series: list[SeriesData], behavior: np.ndarray | None,
                  tolerance: float = DEFAULT_TOLERANCE, objective_names=None):
    """Per method, achieved returns coloured by (tolerant) dominance, over B's front."""
    from peda.metrics import non_dominated

    n_obj = next((s.achieved.shape[1] for s in series if not s.missing),
                 behavior.shape[1] if behavior is not None else 2)
    three = n_obj == 3
    fig, axes = _grid(len(series), three)
    names = objective_names or [f"objective {k + 1}" for k in range(n_obj)]
    front = None
    if behavior is not None:
        front = non_dominated(behavior, unique=True)
        front = front[np.argsort(front[:, 0])]
    for ax, s in zip(axes, series):
        if front is not None:
            if three:
                ax.scatter(*front.T, s=4, c=B_FRONT, label="B front")
            else:
                ax.plot(front[:, 0], front[:, 1], "-", color=B_FRONT, lw=1.5, label="B front")
        if s.missing:
            _missing_panel(ax, s)
            continue
        dom = dominated_with_tolerance(s.achieved, tolerance)
        for mask, colour, label in ((~dom, NON_DOMINATED, "non-dominated"),
                                    (dom, DOMINATED, "dominated")):
            pts = s.achieved[mask]
            if three:
                ax.scatter(*pts.T, s=6, c=colour, label=label)
            else:
                ax.scatter(pts[:, 0], pts[:, 1], s=6, c=colour, label=label)
        ax.set_title(f"{s.name}: {int((~dom).sum())}/{len(dom)} non-dominated{_seeds_note(s)}",
                     fontsize=9)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        if three:
            ax.set_zlabel(names[2])
    if axes:
        axes[0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{title}\nred: dominated by at least {tolerance:.0%} of the range in every "
                 "objective (HV/SP use strict dominance)", fontsize=10)
    return fig


def _gap_text(s: SeriesData, span) -> str:
    """The panel's numbers: the seeds' mean gap within and outside the data's range."""
    from peda.report.following import TARGET_SETS, return_following_gap

    runs = s.runs or [(s.targets, s.achieved)]
    parts = []
    for which in TARGET_SETS:
        gaps = [return_following_gap(s.prefs, a, t, *span, which=which) for t, a in runs]
        gaps = [g for g in gaps if not math.isnan(g)]
        parts.append(f"{which} {np.mean(gaps):.3f}" if gaps else f"{which} none")
    return "gap " + ", ".join(parts)


def return_following_figure(title: str, series: list[SeriesData], span=None):
    """Per method: ``w . norm(g)`` against ``w . norm(G)``, the oracle line ``y = x`` and the
    data's range (``span = (return_min, return_max)``, per objective) shaded; targets outside
    it as crosses. Without ``span`` the returns are drawn raw, with no range."""
    from peda.report.following import weighted_normalised, within_range

    fig, axes = _grid(max(1, len(series)))
    if not series:
        axes[0].set_axis_off()
        axes[0].text(0.5, 0.5, "no return-conditioned method selected", ha="center",
                     va="center", transform=axes[0].transAxes, color="0.4")
    for ax, s in zip(axes, series):
        if s.missing:
            _missing_panel(ax, s)
            continue
        n_obj = s.prefs.shape[1]
        lo, hi = span if span is not None else (np.zeros(n_obj), np.ones(n_obj))
        x = weighted_normalised(s.prefs, s.targets, lo, hi)
        y = weighted_normalised(s.prefs, s.achieved, lo, hi)
        inside = within_range(s.targets, lo, hi) if span is not None else np.ones(len(x), bool)
        if span is not None:
            ax.axvspan(0.0, 1.0, color="0.9", zorder=0, label="data's range")
        ax.scatter(x[inside], y[inside], s=8, c=s.prefs[inside, 0], cmap="viridis", vmin=0,
                   vmax=1, label="target in range")
        if (~inside).any():
            ax.scatter(x[~inside], y[~inside], s=14, marker="x", c=s.prefs[~inside, 0],
                       cmap="viridis", vmin=0, vmax=1, label="target out of range")
        lo_ax, hi_ax = min(x.min(), y.min()), max(x.max(), y.max())
        if span is not None:
            lo_ax, hi_ax = min(lo_ax, 0.0), max(hi_ax, 1.0)
        ax.plot([lo_ax, hi_ax], [lo_ax, hi_ax], "--", color="0.4", lw=1, label="oracle")
        gap = _gap_text(s, (lo, hi)) if span is not None else "no data range"
        ax.set_title(f"{s.name}: {gap}{_seeds_note(s)}", fontsize=9)
        which = "normalised " if span is not None else ""
        ax.set_xlabel(f"{which}weighted target return")
        ax.set_ylabel(f"{which}weighted return")
    drawn = [ax for ax, s in zip(axes, series) if not s.missing]
    if drawn:
        drawn[0].legend(fontsize=7, loc="best")
    note = ("shaded: the data's range; colour: w_1" if span is not None
            else "dataset range unknown: raw returns")
    fig.suptitle(f"{title}\n{note}", fontsize=10)
    return fig


# --- writing -------------------------------------------------------------------------------
def save_figure(fig, stem: str | os.PathLike) -> list[Path]:
    """``stem.png`` and ``stem.pdf``, each written atomically and without timestamps."""
    from peda.provenance import write_bytes_atomic

    out = []
    for fmt, meta in (("png", {"Software": None}), ("pdf", {"CreationDate": None, "Creator": None,
                                                         "Producer": None})):
        buf = io.BytesIO()
        fig.savefig(buf, format=fmt, dpi=130, metadata=meta)
        out.append(write_bytes_atomic(Path(f"{stem}.{fmt}"), buf.getvalue()))
    return out


def figure_stems(env: str, quality: str, dist: str) -> tuple[str, str]:
    """The file stems (``.png``/``.pdf``) of a dataset's Pareto and return-following figures."""
    tag = f"{env}_{quality}_{dist}"
    return f"pareto_{tag}", f"return_following_{tag}"


def write_plots(sel: Selection, out_dir: str | os.PathLike,
                tolerance: float = DEFAULT_TOLERANCE, progress: bool = True) -> list[Path]:
    """Both figures for every environment, quality and distribution of the selection."""
    from peda.envs import get_task
    from peda.provenance import provenance, write_json_atomic

    check_tolerance(tolerance)   # before any figure is drawn
    found = [p for p in sel.expected_files() if p.is_file()]
    if not found:
        raise FileNotFoundError(f"no evaluation results under {sel.eval_dir} for the selection "
                                f"(e.g. {sel.expected_files()[0]})")
    jobs = [(e, q, d) for e in sel.envs for q in sel.qualities for d in sel.dists]
    if progress:
        from tqdm import tqdm

        jobs = tqdm(jobs, desc="plots", unit="dataset", leave=False)
    out = Path(out_dir)
    written = []
    steered = return_conditioned(sel.methods)   # the methods a target steers
    for env, q, d in jobs:
        title = f"{env_label(env)}, {dataset_label(q, d)}"
        series = [load_series(sel, m, env, q, d) for m in sel.methods]
        b = load_series(sel, BEHAVIOR, env, q, d)
        names = list(get_task(env).objective_names)
        pareto, following = figure_stems(env, q, d)
        fig = pareto_figure(title, [b] + series, b.achieved, tolerance, names)
        written += save_figure(fig, out / pareto)
        conditioned = [s for m, s in zip(sel.methods, series) if m in steered]
        fig = return_following_figure(title, conditioned, behavior_data_range(sel, env, q, d))
        written += save_figure(fig, out / following)
    config = {"eval_dir": str(sel.eval_dir), "envs": sel.envs, "methods": sel.methods,
              "qualities": sel.qualities, "dists": sel.dists, "n_traj": sel.n_traj,
              "seeds": sel.seeds, "tolerance": tolerance}
    written.append(write_json_atomic(out / "provenance.json", provenance(
        inputs={str(p): p for p in found}, config=config)))
    return written
