"""The paper's result tables, regenerated from ``results/eval`` (paper section 6, Tables 1-4
and Appendix F; ``docs/evaluation.md`` "Tables" for the layout and the per-row scales).

Tables (``{q}`` quality, ``{d}`` preference distribution), each as ``.tex`` (booktabs),
``.md`` and ``.csv``:

* ``hv_{q}_{d}`` -- hypervolume; environments as rows (paper order), the behaviour policy
  ``B`` first, then the methods in the paper's order, then any other method;
* ``sp_{q}_{d}`` -- sparsity (lower is better), same layout;
* ``hv_share_{q}_{d}`` -- each method's hypervolume as a percentage of B's (the figure that
  carries over between behaviour policies, ``docs/evaluation.md``);
* ``igd_{q}_{d}``, ``mul_{q}_{d}`` -- inverted generational distance and maximum utility
  loss of each method's front against B's (lower is better; :func:`reference_table`),
  from the result arrays (``.npz``), which these two tables need;
* ``rf_{q}_{d}`` -- return following: per objective the correlation over the lattice of the
  conditioned and the achieved returns, averaged (``return_following_corr``), for the
  methods whose policies condition on the return target;
* ``rf_gap_{q}_{d}`` -- return following as the paper's return-distribution figure (section
  6) shows it: the mean distance of the normalised weighted return from the normalised
  weighted target (the oracle line), one row over the targets within the data's range and
  one over those outside (:mod:`peda.report.following`, :func:`return_following_gap_table`),
  same methods;
* ``hv_dists`` -- the Med-H / Low-H ablation (paper Table "wide_narrow"), when the
  selection includes ``wide`` or ``narrow``: one row per environment, quality and
  distribution.
* ``hv_rtg_dim`` -- the 1-dim RTG ablation (paper Table "final_rtg_exp"), when the
  selection includes a method's 1-dim RTG twin (``modt_p_1d`` ...) and the method itself:
  per environment, quality and distribution a "vector RTG" and a "1-dim RTG" row, columns
  B and the base methods, the 1-dim row's cells from the twins.

A cell is the mean +- standard error (``std(ddof=1) / sqrt(n)``) over the training seeds,
divided by the row's scale (``x 10^6`` ...); B is one evaluation (no +-). The best method
of a row (highest hypervolume or share, lowest sparsity, compared at the printed
precision; B excluded) is bold. A missing result never drops a column: its cell reads
``missing`` with a footnote naming the expected file, and a cell computed from fewer seeds
than selected carries a footnote saying which are missing. The ``.csv`` holds the raw,
unscaled numbers (mean, se, n per column), and ``metrics.json`` every table's means (the
file ``dvc metrics show`` reads, docs/workflow.md "DVC").
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

import peda.vocab as vocab
from peda.vocab import (DIST_LABELS, DISTRIBUTIONS, ENV_IDS, ENV_LABELS, MAIN_DISTRIBUTION,
                        QUALITIES)

#: The paper's column order (path names); display names come from the registry.
PAPER_METHODS = ("modt_p", "morvs_p", "bc_p", "cql_p", "modt", "morvs", "bc", "cql")
#: The paper's row order and names, its distribution and quality order (``peda.vocab``).
ENV_ORDER = ENV_IDS
DIST_ORDER = DISTRIBUTIONS
BEHAVIOR = "behavior"
B_COLUMN = "B"
#: The row header of the per-environment tables.
ENV_ROW_HEADER = "Environment"
#: Every table's means in one JSON file next to the tables (:func:`to_metrics`).
METRICS_JSON = "metrics.json"


# --- names and scales ----------------------------------------------------------------------
def display_name(method: str) -> str:
    """The table name of a method: ``B`` for the behaviour row, else the ``display`` it is
    registered with (``peda.methods.register``); a result of a method no longer registered
    keeps its path name."""
    if method == BEHAVIOR:
        return B_COLUMN
    from peda.methods import METHODS

    spec = METHODS.get(method)
    return spec.display if spec is not None else method


def method_order(methods) -> list[str]:
    """The paper's methods in the paper's order, then the others in the order given."""
    methods = list(dict.fromkeys(methods))
    known = [m for m in PAPER_METHODS if m in methods]
    return known + [m for m in methods if m not in PAPER_METHODS]


def env_order(envs) -> list[str]:
    envs = list(dict.fromkeys(envs))
    return [e for e in ENV_ORDER if e in envs] + [e for e in envs if e not in ENV_ORDER]


def env_label(env_id: str) -> str:
    return ENV_LABELS.get(env_id, env_id)


def dataset_label(quality: str, dist: str) -> str:
    """The paper's dataset name, e.g. ``High-H-Expert``."""
    return vocab.dataset_label(quality, dist)


def row_scale(metric: str, env_id: str) -> float:
    """The paper's per-row scale (``docs/evaluation.md``), declared with the environment:
    HV 1e6/1e7/1e10/1e4, sparsity 1e4/1e5/1 for the six D4MORL ones."""
    from peda.envs import ENVS

    spec = ENVS.get(env_id)
    if spec is None or metric not in ("hypervolume", "sparsity"):
        return 1.0
    return spec.hv_scale if metric == "hypervolume" else spec.sparsity_scale


# --- collecting results --------------------------------------------------------------------
@dataclass
class Selection:
    """Which results a table set covers; paths follow ``docs/architecture.md``."""

    eval_dir: Path
    envs: list[str]
    methods: list[str]
    qualities: list[str] = field(default_factory=lambda: list(QUALITIES))
    dists: list[str] = field(default_factory=lambda: [MAIN_DISTRIBUTION])
    n_traj: int = 50000
    seeds: list[int] = field(default_factory=lambda: [0, 1, 2])

    def __post_init__(self):
        self.eval_dir = Path(self.eval_dir)
        for name in ("envs", "methods", "qualities", "dists", "seeds"):
            if not getattr(self, name):
                raise ValueError(f"the selection has no {name}")
        if BEHAVIOR in self.methods:
            raise ValueError("'behavior' is the B column, not a method; leave it out of --methods")
        from peda.envs import get_task

        for e in self.envs:
            get_task(e)  # an unknown environment id is a clear error here
        bad = [q for q in self.qualities if q not in QUALITIES]
        if bad:
            raise ValueError(f"unknown quality {bad[0]!r}; expected one of {', '.join(QUALITIES)}")
        bad = [d for d in self.dists if d not in DIST_LABELS]
        if bad:
            raise ValueError(f"unknown preference distribution {bad[0]!r}; expected one of "
                             f"{', '.join(DIST_ORDER)}")
        self.envs = env_order(self.envs)
        self.methods = method_order(self.methods)
        for m in self.methods:
            if not _is_known_method(m, self.eval_dir):
                raise ValueError(f"unknown method {m!r}: not a registered method and no results "
                                 f"under {self.eval_dir / m}")
        self.dists = [d for d in DIST_ORDER if d in self.dists]
        self.qualities = [q for q in QUALITIES if q in self.qualities]
        self.seeds = list(dict.fromkeys(int(s) for s in self.seeds))

    def dataset(self, env_id: str, quality: str, dist: str) -> str:
        return vocab.dataset_name(env_id, self.n_traj, quality, dist)

    def result_path(self, method: str, dataset: str, seed: int | None = None) -> Path:
        if method == BEHAVIOR:
            return self.eval_dir / BEHAVIOR / f"{dataset}.json"
        return self.eval_dir / method / dataset / f"seed{seed}.json"

    def missing_files(self) -> list[Path]:
        return [p for p in self.expected_files() if not p.is_file()]

    def expected_files(self) -> list[Path]:
        out = []
        for env in self.envs:
            for q in self.qualities:
                for d in self.dists:
                    ds = self.dataset(env, q, d)
                    out.append(self.result_path(BEHAVIOR, ds))
                    out += [self.result_path(m, ds, s) for m in self.methods for s in self.seeds]
        return out


def _is_known_method(method: str, eval_dir: Path) -> bool:
    """Registered in ``peda.methods``, or a user's method with results of its own."""
    if method in PAPER_METHODS or (eval_dir / method).is_dir():
        return True
    try:
        from peda.methods import get_method

        get_method(method)
    except ValueError:
        return False
    return True


@dataclass
class Cell:
    """One table cell: the per-seed values found and what is missing."""

    values: list[float]
    expected: int
    missing: list[str] = field(default_factory=list)  # what is missing, human-readable
    seeds: list[int] = field(default_factory=list)  # the training seeds of ``values``
    #: What a cell without values reads: "missing", or "none" where there is nothing to
    #: measure (a return-following gap of a run with no target outside the data's range).
    empty: str = "missing"

    @property
    def n(self) -> int:
        return len(self.values)

    @property
    def mean(self) -> float:
        return float(np.mean(self.values)) if self.values else math.nan

    @property
    def se(self) -> float:
        """Standard error of the mean over seeds; NaN with fewer than two."""
        if self.n < 2:
            return math.nan
        return float(np.std(self.values, ddof=1) / math.sqrt(self.n))

    @property
    def status(self) -> str:
        if not self.values:
            return "missing"
        return "partial" if self.n < self.expected else "ok"


def _read_metric(path: Path, metric: str, env_id: str, method: str, dataset: str,
                 seed: int | None = None) -> float | None:
    """The ``metric`` of the result at ``path``, checked (:func:`peda.results.check_result`:
    the run it claims, a finite value in range); None when there is no file."""
    from peda.results import check_result, load_result

    if not path.is_file():
        return None
    rec, _ = load_result(path, arrays=False)
    check_result(path, rec, env_id=env_id, method=method, dataset=dataset, seed=seed,
                 metric=metric)
    return float(rec["metrics"][metric])


def lattice_note(sel: Selection, qualities, dists) -> str:
    """"Evaluated on N points x E episodes (envs); ..." from the result records the table
    reads (``n_points`` and ``episodes``), so a caption says what its numbers used."""
    from peda.results import load_result

    used: dict[tuple, list[str]] = {}
    for env in sel.envs:
        for quality, d in ((q, d) for q in qualities for d in dists):
            ds = sel.dataset(env, quality, d)
            paths = [sel.result_path(BEHAVIOR, ds)] + [sel.result_path(m, ds, s)
                                                       for m in sel.methods for s in sel.seeds]
            for path in paths:
                if path.is_file():
                    rec, _ = load_result(path, arrays=False)
                    key = (int(rec["n_points"]), int(rec["episodes"]))
                    if env_label(env) not in used.setdefault(key, []):
                        used[key].append(env_label(env))
    if not used:
        return ""
    parts = [f"{n} preferences x {e} episode{'s' if e > 1 else ''}"
             + (f" ({', '.join(envs)})" if len(used) > 1 else "")
             for (n, e), envs in sorted(used.items())]
    return f" Evaluated on {'; '.join(parts)}."


def _seed_list(seeds) -> str:
    return ", ".join(str(s) for s in seeds)


def method_cell(sel: Selection, method: str, env_id: str, quality: str, dist: str,
                metric: str) -> Cell:
    ds = sel.dataset(env_id, quality, dist)
    values, absent, present = [], [], []
    for s in sel.seeds:
        v = _read_metric(sel.result_path(method, ds, s), metric, env_id, method, ds, s)
        if v is None:
            absent.append(s)
        else:
            values.append(v)
            present.append(s)
    return Cell(values, len(sel.seeds), _missing_seeds(sel, method, env_id, quality, dist, absent),
                present)


def _missing_seeds(sel: Selection, method: str, env_id: str, quality: str, dist: str,
                   absent: list[int]) -> list[str]:
    """The note of a cell whose seeds ``absent`` have no result (none when all are there)."""
    if not absent:
        return []
    pattern = sel.result_path(method, sel.dataset(env_id, quality, dist), "{S}")
    where = f"{env_label(env_id)} {dataset_label(quality, dist)}"
    plural = "s" if len(absent) > 1 else ""
    return [f"{display_name(method)}, {where}: no result for seed{plural} "
            f"{_seed_list(absent)} ({pattern})"]


def behavior_cell(sel: Selection, env_id: str, quality: str, dist: str, metric: str) -> Cell:
    path = sel.result_path(BEHAVIOR, sel.dataset(env_id, quality, dist))
    v = _read_metric(path, metric, env_id, BEHAVIOR, sel.dataset(env_id, quality, dist))
    if v is None:
        return Cell([], 1, [f"B, {env_label(env_id)} {dataset_label(quality, dist)}: no "
                            f"behaviour result ({path})"])
    return Cell([v], 1)


def share_cell(method: Cell, b: Cell) -> Cell:
    """Per-seed ``100 * HV / HV_B``: missing when either side is."""
    if b.status == "missing" or b.mean == 0:
        why = b.missing or ["B hypervolume is 0: no share"]
        return Cell([], method.expected, method.missing + why)  # no seeds: nothing shown
    return Cell([100.0 * v / b.mean for v in method.values], method.expected, list(method.missing),
                list(method.seeds))


#: The tables against B's front: metric -> (table key, title, caption's definition), each
#: a function ``f(points, reference, weights)`` of :mod:`peda.metrics` (:func:`_reference_fn`).
REFERENCE_METRICS = {
    "igd": ("igd", "Inverted generational distance to B",
            "inverted generational distance (IGD) to the behaviour policy's (B) front, the mean "
            "over B's non-dominated points of the distance to the method's nearest "
            "non-dominated point"),
    "maximum_utility_loss": ("mul", "Maximum utility loss against B",
                             "maximum utility loss (MUL) against the behaviour policy (B), the "
                             "largest shortfall over the lattice's preferences w of the "
                             "method's best w . G behind B's (negative: ahead of B at every w)"),
}


#: The arrays of a result a front metric reads: the lattice and the aggregated returns.
_FRONT = ("prefs", "aggregated")


def _reference_fn(metric: str):
    from peda.metrics import igd, maximum_utility_loss

    if metric == "igd":
        return lambda points, reference, weights: igd(points, reference)
    return maximum_utility_loss


def _checked_arrays(path: Path, keys: tuple[str, ...], env_id: str, method: str,
                    dataset: str, seed: int | None = None):
    """The arrays ``keys`` of a result, checked (:func:`peda.results.load_checked`), or None
    when its record is absent."""
    from peda.results import load_checked

    got = load_checked(path, keys, env_id=env_id, method=method, dataset=dataset, seed=seed)
    return None if got is None else tuple(got[1][k] for k in keys)


def _seed_runs(sel: Selection, method: str, env_id: str, dataset: str,
               keys: tuple[str, ...]) -> tuple[list, list[int]]:
    """``([(seed, path, arrays), ...], absent seeds)``: the method's checked result arrays
    ``keys`` per seed of the selection (:func:`_checked_arrays`)."""
    runs, absent = [], []
    for s in sel.seeds:
        path = sel.result_path(method, dataset, s)
        got = _checked_arrays(path, keys, env_id, method, dataset, s)
        if got is None:
            absent.append(s)
        else:
            runs.append((s, path, got))
    return runs, absent


def reference_cell(sel: Selection, method: str, env_id: str, quality: str, dist: str,
                   metric: str) -> Cell:
    """Per seed, ``metric`` (:data:`REFERENCE_METRICS`) of the method's aggregated returns
    against B's on the same lattice, the lattice as the weights; missing when B is."""
    ds = sel.dataset(env_id, quality, dist)
    b_path = sel.result_path(BEHAVIOR, ds)
    b = _checked_arrays(b_path, _FRONT, env_id, BEHAVIOR, ds)
    fn = _reference_fn(metric)
    runs, absent = _seed_runs(sel, method, env_id, ds, _FRONT)
    values, present = [], [s for s, _, _ in runs]
    for _, path, (prefs, points) in runs if b is not None else ():
        if prefs.shape != b[0].shape or not np.allclose(prefs, b[0]):
            raise ValueError(f"{path} was evaluated on another preference lattice than {b_path}")
        values.append(fn(points, b[1], prefs))
    missing = _missing_seeds(sel, method, env_id, quality, dist, absent)
    if b is None:
        missing.append(f"B, {env_label(env_id)} {dataset_label(quality, dist)}: no behaviour "
                       f"result ({b_path})")
        present = []
    return Cell(values, len(sel.seeds), missing, present)


def reference_table(sel: Selection, metric: str, quality: str, dist: str) -> Table:
    """IGD or MUL (:data:`REFERENCE_METRICS`) of every environment and method against B's
    front, each objective in units of the range of B's front (:func:`peda.metrics.igd`)."""
    key, title, definition = REFERENCE_METRICS[metric]
    cols = _columns(sel, with_b=False)
    rows = []
    for env in sel.envs:
        cells = {display_name(m): reference_cell(sel, m, env, quality, dist, metric)
                 for m in sel.methods}
        rows.append(Row(env_label(env), 1.0, *_scale_labels(1.0), cells))
    label = dataset_label(quality, dist)
    caption = (f"{definition[0].upper()}{definition[1:]}, on the {label} datasets, each "
               f"objective in units of the range of B's front (lower is better): mean $\\pm$ "
               f"standard error over {_seeds_shown(sel, rows)}; best method in bold."
               + lattice_note(sel, [quality], [dist]))
    return Table(f"{key}_{quality}_{dist}", f"{title}, {label}", caption, ENV_ROW_HEADER, cols,
                 rows, "min", has_b=False, decimals=3)


# --- the table model -----------------------------------------------------------------------
@dataclass
class Row:
    label: str
    scale: float
    scale_tex: str
    scale_md: str
    cells: dict[str, Cell]  # column name -> cell


@dataclass
class Table:
    name: str
    title: str
    caption: str
    row_header: str
    columns: list[str]
    rows: list[Row]
    better: str  # "max" or "min"
    has_b: bool = True
    #: Fixed decimals (the share table's percentages); None: three significant figures.
    decimals: int | None = None


def _seeds_shown(sel: Selection, rows: list[Row]) -> str:
    """The seeds whose results the table shows (only those really found), for captions."""
    found = {s for r in rows for c in r.cells.values() for s in c.seeds}
    shown = [s for s in sel.seeds if s in found]
    if not shown:
        return "seeds (none found)"
    absent = [s for s in sel.seeds if s not in found]
    text = f"seed{'s' if len(shown) > 1 else ''} {_seed_list(shown)}"
    return text + (f" (no results for seed{'s' if len(absent) > 1 else ''} "
                   f"{_seed_list(absent)})" if absent else "")


def _scale_labels(scale: float) -> tuple[str, str]:
    if scale == 1:
        return r"$\times 1$", "×1"
    e = math.log10(scale)
    if abs(e - round(e)) < 1e-9:
        return rf"$\times 10^{{{int(round(e))}}}$", f"×10^{int(round(e))}"
    return rf"$\times {scale:g}$", f"×{scale:g}"


def _columns(sel: Selection, with_b: bool = True) -> list[str]:
    cols = [display_name(m) for m in sel.methods]
    dup = {c for c in cols if cols.count(c) > 1}
    if dup:
        raise ValueError(f"two methods share the display name {sorted(dup)[0]!r}")
    return ([B_COLUMN] if with_b else []) + cols


def metric_table(sel: Selection, metric: str, quality: str, dist: str) -> Table:
    """Hypervolume or sparsity of every environment and method for one dataset kind."""
    key = {"hypervolume": "hv", "sparsity": "sp"}[metric]
    cols = _columns(sel)
    rows = []
    for env in sel.envs:
        scale = row_scale(metric, env)
        cells = {B_COLUMN: behavior_cell(sel, env, quality, dist, metric)}
        for m in sel.methods:
            cells[display_name(m)] = method_cell(sel, m, env, quality, dist, metric)
        rows.append(Row(env_label(env), scale, *_scale_labels(scale), cells))
    label = dataset_label(quality, dist)
    what = "Hypervolume" if metric == "hypervolume" else "Sparsity (lower is better)"
    caption = (f"{what} on the {label} datasets: mean $\\pm$ standard error over "
               f"{_seeds_shown(sel, rows)}, each row divided by its scale; best method in bold. "
               f"(B: behaviour policy, one evaluation.)" + lattice_note(sel, [quality], [dist]))
    return Table(f"{key}_{quality}_{dist}", f"{what}, {label}", caption, ENV_ROW_HEADER, cols, rows,
                 "max" if metric == "hypervolume" else "min")


def share_table_name(quality: str, dist: str) -> str:
    return f"hv_share_{quality}_{dist}"


def share_table(sel: Selection, quality: str, dist: str) -> Table:
    """Each method's hypervolume as a percentage of the behaviour policy's (per seed)."""
    cols = _columns(sel, with_b=False)
    rows = []
    for env in sel.envs:
        b = behavior_cell(sel, env, quality, dist, "hypervolume")
        cells = {display_name(m): share_cell(
            method_cell(sel, m, env, quality, dist, "hypervolume"), b) for m in sel.methods}
        rows.append(Row(env_label(env), 1.0, r"\%", "%", cells))
    label = dataset_label(quality, dist)
    caption = (f"Hypervolume as a share of the behaviour policy's (B) on the {label} datasets, "
               f"in percent: mean $\\pm$ standard error over {_seeds_shown(sel, rows)}; "
               f"best method in bold." + lattice_note(sel, [quality], [dist]))
    return Table(share_table_name(quality, dist), f"Hypervolume, % of B, {label}", caption,
                 ENV_ROW_HEADER, cols, rows, "max", has_b=False, decimals=1)


def return_conditioned(methods) -> list[str]:
    """The methods of ``methods`` whose policies act on the return target (the registry's
    policy class says so: ``Policy.conditions_on_return``); unknown methods are left out."""
    from peda.methods import METHODS

    return [m for m in methods
            if m in METHODS and METHODS[m].policy_cls.conditions_on_return]


def return_following_table(sel: Selection, quality: str, dist: str) -> Table | None:
    """Return following per environment and return-conditioned method: the correlation of
    ``w . g`` and ``w . G`` over the lattice, mean +- s.e. over seeds; None without such a
    method."""
    methods = return_conditioned(sel.methods)
    if not methods:
        return None
    cols = [display_name(m) for m in methods]
    rows = []
    for env in sel.envs:
        cells = {display_name(m): method_cell(sel, m, env, quality, dist, "return_following_corr")
                 for m in methods}
        rows.append(Row(env_label(env), 1.0, "$r$", "r", cells))
    label = dataset_label(quality, dist)
    caption = (f"Return following on the {label} datasets: per objective, the correlation "
               f"over the lattice of the conditioned return g and the achieved G, averaged "
               f"(1: the returns follow the targets; 0: the targets are ignored), "
               f"mean $\\pm$ standard error over {_seeds_shown(sel, rows)}; best method in bold."
               + lattice_note(sel, [quality], [dist]))
    return Table(f"rf_{quality}_{dist}", f"Return following, {label}", caption, ENV_ROW_HEADER,
                 cols, rows, "max", has_b=False, decimals=2)


#: The row labels of the return-following gap table, by its target set
#: (:data:`peda.report.following.TARGET_SETS`).
GAP_ROW_LABELS = {"within": "targets in range", "outside": "targets out of range"}


def behavior_data_range(sel: Selection, env_id: str, quality: str, dist: str):
    """``(return_min, return_max)`` of the dataset, from its behaviour result
    (:func:`peda.report.following.data_range`), checked; None without the file or range."""
    from peda.report.following import data_range
    from peda.results import check_result, load_result

    ds = sel.dataset(env_id, quality, dist)
    path = sel.result_path(BEHAVIOR, ds)
    if not path.is_file():
        return None
    rec, _ = load_result(path, arrays=False)
    check_result(path, rec, env_id=env_id, method=BEHAVIOR, dataset=ds)
    return data_range(rec)


def gap_cells(sel: Selection, method: str, env_id: str, quality: str, dist: str,
              span) -> dict[str, Cell]:
    """Per target set, per seed :func:`peda.report.following.return_following_gap` of the
    method against the data's range ``span`` (``(lo, hi)``; None: every cell missing). A
    seed with no lattice point in the set adds no value; a cell without any reads "none"."""
    from peda.report.following import TARGET_SETS, return_following_gap

    ds = sel.dataset(env_id, quality, dist)
    values = {w: [] for w in TARGET_SETS}
    present = {w: [] for w in TARGET_SETS}
    runs, absent = _seed_runs(sel, method, env_id, ds, ("prefs", "targets", "aggregated"))
    for s, path, (prefs, targets, achieved) in runs if span is not None else ():
        try:
            gaps = {w: return_following_gap(prefs, achieved, targets, *span, which=w)
                    for w in TARGET_SETS}
        except ValueError as e:
            raise ValueError(f"{path}: {e}") from None
        for w, g in gaps.items():
            if not math.isnan(g):
                values[w].append(g)
                present[w].append(s)
    missing = _missing_seeds(sel, method, env_id, quality, dist, absent)
    if span is None:
        where = f"{env_label(env_id)} {dataset_label(quality, dist)}"
        b_path = sel.result_path(BEHAVIOR, ds)
        missing.append(f"B, {where}: no dataset return range ({b_path}; evaluate-behavior "
                       f"--dataset records it)" if b_path.is_file() else
                       f"B, {where}: no behaviour result ({b_path})")
    empty = "none" if span is not None and len(absent) < len(sel.seeds) else "missing"
    return {w: Cell(values[w], len(sel.seeds), list(missing), present[w], empty)
            for w in TARGET_SETS}


def return_following_gap_table(sel: Selection, quality: str, dist: str) -> Table | None:
    """Return following as the paper plots it: per environment and return-conditioned
    method, the mean distance ``|w . norm(G) - w . norm(g)|`` of the lattice points to the
    oracle line, returns normalised by the dataset's per-objective range
    (:mod:`peda.report.following`), one row over the targets within the data's range and one
    over those outside; mean +- s.e. over seeds. None without a return-conditioned method."""
    methods = return_conditioned(sel.methods)
    if not methods:
        return None
    cols = [display_name(m) for m in methods]
    rows = []
    for env in sel.envs:
        span = behavior_data_range(sel, env, quality, dist)
        per = {display_name(m): gap_cells(sel, m, env, quality, dist, span) for m in methods}
        for which, text in GAP_ROW_LABELS.items():
            rows.append(Row(f"{env_label(env)}, {text}", 1.0, "normalised", "normalised",
                            {c: cells[which] for c, cells in per.items()}))
    label = dataset_label(quality, dist)
    caption = (f"Return following on the {label} datasets as the paper plots it: the mean "
               f"over the lattice points of |w . norm(G) - w . norm(g)|, the distance of the "
               f"normalised weighted return achieved from the one targeted (0: on the oracle "
               f"line), norm mapping each objective by the dataset's min and max trajectory "
               f"return to [0, 1]; a target is in the data's range when every objective of it "
               f"is (none: no such target); lower is better; mean $\\pm$ standard error over "
               f"{_seeds_shown(sel, rows)}; best method in bold."
               + lattice_note(sel, [quality], [dist]))
    return Table(f"rf_gap_{quality}_{dist}", f"Return following, gap to the oracle, {label}",
                 caption, ENV_ROW_HEADER, cols, rows, "min", has_b=False, decimals=3)


def dists_table(sel: Selection) -> Table:
    """The Med-H / Low-H ablation: hypervolume per environment, quality and distribution."""
    cols = _columns(sel)
    rows = []
    for env in sel.envs:
        scale = row_scale("hypervolume", env)
        for q in sel.qualities:
            for d in sel.dists:
                cells = {B_COLUMN: behavior_cell(sel, env, q, d, "hypervolume")}
                for m in sel.methods:
                    cells[display_name(m)] = method_cell(sel, m, env, q, d, "hypervolume")
                rows.append(Row(f"{env_label(env)} {dataset_label(q, d)}", scale,
                                *_scale_labels(scale), cells))
    dists = ", ".join(DIST_LABELS[d] for d in sel.dists)
    caption = (f"Hypervolume by preference distribution ({dists}): mean $\\pm$ "
               f"standard error over {_seeds_shown(sel, rows)}, each row divided by its "
               "scale; best method in bold. (B: behaviour policy.)"
               + lattice_note(sel, sel.qualities, sel.dists))
    return Table("hv_dists", "Hypervolume by preference distribution", caption, "Dataset", cols,
                 rows, "max")


#: The row labels of the 1-dim RTG table, by the value of the methods' ``scalar_rtg``.
RTG_SETTING_LABELS = {False: "vector RTG", True: "1-dim RTG"}


def rtg_dim_pairs(methods) -> list[tuple[str, str]]:
    """``(method, twin)`` for every 1-dim RTG twin in ``methods`` whose vector-RTG method is
    there too, in the base methods' table order."""
    from peda.methods import vector_rtg_method

    pairs = {vector_rtg_method(m): m for m in methods}
    return [(b, pairs[b]) for b in method_order(methods) if b in pairs]


def rtg_dim_table(sel: Selection, pairs: list[tuple[str, str]]) -> Table:
    """The 1-dim RTG ablation: hypervolume with the vector RTG ``w * g`` and with the 1-dim
    ``w . g`` (paper appendix "Training with 1-dim RTG")."""
    cols = [B_COLUMN] + [display_name(base) for base, _ in pairs]
    rows = []
    for env in sel.envs:
        scale = row_scale("hypervolume", env)
        for q in sel.qualities:
            for d in sel.dists:
                b = behavior_cell(sel, env, q, d, "hypervolume")
                for scalar, label in RTG_SETTING_LABELS.items():
                    cells = {B_COLUMN: b}
                    for base, twin in pairs:
                        cells[display_name(base)] = method_cell(sel, twin if scalar else base,
                                                                env, q, d, "hypervolume")
                    rows.append(Row(f"{env_label(env)} {dataset_label(q, d)}, {label}", scale,
                                    *_scale_labels(scale), cells))
    twins = ", ".join(display_name(t) for _, t in pairs)
    caption = (f"Hypervolume with the vector RTG w * g and the 1-dim RTG w . g "
               f"(the {RTG_SETTING_LABELS[True]} rows: {twins}): mean $\\pm$ standard error "
               f"over {_seeds_shown(sel, rows)}, each row divided by its scale; best "
               f"method in bold. (B: behaviour policy.)"
               + lattice_note(sel, sel.qualities, sel.dists))
    return Table("hv_rtg_dim", "Hypervolume, vector vs 1-dim RTG", caption, "Dataset", cols,
                 rows, "max")


def build_tables(sel: Selection) -> list[Table]:
    """Every table of the selection (see the module docstring)."""
    tables = []
    for d in sel.dists:
        for q in sel.qualities:
            tables += [metric_table(sel, "hypervolume", q, d), metric_table(sel, "sparsity", q, d),
                       share_table(sel, q, d)]
            tables += [reference_table(sel, m, q, d) for m in REFERENCE_METRICS]
            tables += [t for t in (return_following_table(sel, q, d),
                                   return_following_gap_table(sel, q, d)) if t is not None]
    if set(sel.dists) - {MAIN_DISTRIBUTION}:
        tables.append(dists_table(sel))
    pairs = rtg_dim_pairs(sel.methods)
    if pairs:
        tables.append(rtg_dim_table(sel, pairs))
    return tables


# --- formatting ----------------------------------------------------------------------------
def _decimals(x: float) -> int:
    """Three significant figures as in the paper (6.21, 46.2, 164)."""
    a = abs(x)
    return 2 if a < 10 else 1 if a < 100 else 0


def _table_decimals(table: Table, v: float) -> int:
    return _decimals(v) if table.decimals is None else table.decimals


def _best_columns(table: Table, row: Row) -> set[str]:
    """Columns of the best method at the printed precision (ties all bold; B excluded)."""
    shown = {}
    for col, cell in row.cells.items():
        if col == B_COLUMN or cell.status == "missing":
            continue
        v = cell.mean / row.scale
        shown[col] = round(v, _table_decimals(table, v))
    if not shown:
        return set()
    best = max(shown.values()) if table.better == "max" else min(shown.values())
    return {c for c, v in shown.items() if v == best}


def _marker(k: int) -> str:
    letters = "abcdefghijklmnopqrstuvwxyz"
    out = ""
    k += 1
    while k:
        k, r = divmod(k - 1, 26)
        out = letters[r] + out
    return out


@dataclass
class _Rendered:
    text: str  # the number(s), unstyled
    bold: bool
    note: str | None  # footnote marker


def _render_rows(table: Table):
    """Per row, per column: the printed number, bold flag and footnote marker; the notes."""
    notes: list[str] = []
    out = []
    for row in table.rows:
        best = _best_columns(table, row)
        cells = {}
        for col in table.columns:
            cell = row.cells[col]
            marker = None
            if cell.missing:
                notes.append("; ".join(cell.missing))
                marker = _marker(len(notes) - 1)
            if cell.status == "missing":
                cells[col] = _Rendered(cell.empty, False, marker)
                continue
            v = cell.mean / row.scale
            k = _table_decimals(table, v)
            text = f"{v:.{k}f}"
            if cell.n >= 2:
                text += f" ± {cell.se / row.scale:.{k}f}"
            cells[col] = _Rendered(text, col in best, marker)
        out.append(cells)
    return out, notes


_TEX_ESCAPES = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}",
                "^": r"\textasciicircum{}"}


def tex_escape(s: str) -> str:
    return "".join(_TEX_ESCAPES.get(c, c) for c in s)


def to_latex(table: Table) -> str:
    """A ``table`` float with a booktabs ``tabular`` (needs ``\\usepackage{booktabs}``)."""
    rendered, notes = _render_rows(table)
    spec = "l" + ("r" if table.has_b else "") + "r" * (len(table.columns) - table.has_b)
    lines = ["% Generated by `peda tables`; do not edit.", r"\begin{table}[ht]", r"\centering",
             r"\scriptsize", rf"\caption{{{tex_escape_caption(table.caption)}}}",
             rf"\label{{tab:{table.name}}}", rf"\begin{{tabular}}{{{spec}}}", r"\toprule",
             " & ".join([tex_escape(table.row_header)] + [tex_escape(c) for c in table.columns])
             + r" \\", r"\midrule"]
    for row, cells in zip(table.rows, rendered):
        parts = [f"{tex_escape(row.label)} ({row.scale_tex})"]
        for col in table.columns:
            c = cells[col]
            t = c.text.replace(" ± ", r"$\pm$")
            if c.bold:
                t = rf"\textbf{{{t}}}"
            if c.note:
                t += rf"$^{{{c.note}}}$"
            parts.append(t)
        lines.append(" & ".join(parts) + r" \\")
    lines += [r"\bottomrule", r"\end{tabular}"]
    if notes:
        lines.append(r"\par\smallskip\raggedright")
        lines += [rf"{{\footnotesize $^{{{_marker(i)}}}$ {tex_escape(n)}\par}}"
                  for i, n in enumerate(notes)]
    lines += [r"\end{table}", ""]
    return "\n".join(lines)


def tex_escape_caption(caption: str) -> str:
    """Captions carry a little math (``$\\pm$``); escape everything else."""
    parts = caption.split("$")
    return "$".join(p if i % 2 else tex_escape(p) for i, p in enumerate(parts))


def to_markdown(table: Table) -> str:
    rendered, notes = _render_rows(table)
    caption = table.caption.replace("$\\pm$", "±")
    lines = [f"### {table.title}", "", caption, "",
             "| " + " | ".join([table.row_header] + table.columns) + " |",
             "|" + "---|" + "---:|" * len(table.columns)]
    for row, cells in zip(table.rows, rendered):
        parts = [f"{row.label} ({row.scale_md})"]
        for col in table.columns:
            c = cells[col]
            t = f"**{c.text}**" if c.bold else c.text
            if c.note:
                t += f" ({c.note})"
            parts.append(t)
        lines.append("| " + " | ".join(parts) + " |")
    if notes:
        lines.append("")
        lines += [f"({_marker(i)}) {n}  " for i, n in enumerate(notes)]
    lines.append("")
    return "\n".join(lines)


def _num(x: float) -> str:
    return "" if x is None or (isinstance(x, float) and math.isnan(x)) else repr(float(x))


def csv_label_column(row_header: str) -> str:
    """The ``.csv`` column of the row labels (``environment``)."""
    return row_header.lower()


def csv_mean_column(column: str) -> str:
    """The ``.csv`` column of a table column's mean (``BC(P) mean``)."""
    return f"{column} mean"


def to_metrics(tables: list[Table]) -> dict:
    """Every table's means as ``{table: {row: {column: mean}}}``, unscaled as in the ``.csv``
    (missing cells left out): the file ``dvc metrics show`` / ``dvc metrics diff`` read."""
    return {t.name: {row.label: {col: c.mean for col, c in row.cells.items() if c.values}
                     for row in t.rows} for t in tables}


def to_csv(table: Table) -> str:
    """Raw (unscaled) numbers: per column its mean, standard error and number of seeds."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    head = [csv_label_column(table.row_header), "scale"]
    for col in table.columns:
        head += [csv_mean_column(col), f"{col} se", f"{col} n"]
    w.writerow(head)
    for row in table.rows:
        line = [row.label, _num(row.scale)]
        for col in table.columns:
            c = row.cells[col]
            line += [_num(c.mean), _num(c.se), str(c.n)]
        w.writerow(line)
    return buf.getvalue()


def standalone_latex(tables: list[Table]) -> str:
    """A plain ``article`` that ``\\input``s every table (compile it to check them)."""
    body = "\n".join(rf"\input{{{t.name}.tex}}" for t in tables)
    return ("% Generated by `peda tables`; do not edit.\n"
            "\\documentclass{article}\n\\usepackage[T1]{fontenc}\n\\usepackage[utf8]{inputenc}\n"
            "\\usepackage{booktabs}\n\\usepackage[margin=2cm,landscape]{geometry}\n"
            f"\\begin{{document}}\n{body}\n\\end{{document}}\n")


# --- writing -------------------------------------------------------------------------------
def write_tables(sel: Selection, out_dir: str | os.PathLike) -> list[Path]:
    """Write every table as .tex/.md/.csv, ``tables.tex``, ``tables.md``, their means as
    :data:`METRICS_JSON` (:func:`to_metrics`) and a provenance record (the result files read, with their sha256); returns the paths written."""
    from peda.provenance import provenance, write_json_atomic, write_text_atomic

    found = [p for p in sel.expected_files() if p.is_file()]
    if not found:
        raise FileNotFoundError(f"no evaluation results under {sel.eval_dir} for the selection "
                                f"(e.g. {sel.expected_files()[0]})")
    tables = build_tables(sel)
    from peda.results import npz_path

    read = [q for p in found for q in (p, npz_path(p))]   # IGD, MUL and rf_gap read both
    out = Path(out_dir)
    written = []
    for t in tables:
        for ext, fn in (("tex", to_latex), ("md", to_markdown), ("csv", to_csv)):
            written.append(write_text_atomic(out / f"{t.name}.{ext}", fn(t)))
    written.append(write_text_atomic(out / "tables.tex", standalone_latex(tables)))
    written.append(write_json_atomic(out / METRICS_JSON, to_metrics(tables)))
    written.append(write_text_atomic(out / "tables.md", "# Results\n\n" + "\n".join(
        to_markdown(t) for t in tables)))
    config = {"eval_dir": str(sel.eval_dir), "envs": sel.envs, "methods": sel.methods,
              "qualities": sel.qualities, "dists": sel.dists, "n_traj": sel.n_traj,
              "seeds": sel.seeds}
    missing = [str(p) for p in sel.expected_files() if not p.is_file()]
    written.append(write_json_atomic(out / "provenance.json", provenance(
        inputs={str(p): p for p in read}, config=config, missing=missing,
        tables=[t.name for t in tables])))
    return written
