"""Out-of-distribution evaluation on the shattered and trimmed variants as MODULI defines it
(``docs/evaluation.md`` "Out-of-distribution preferences"; the workflow target ``ood``,
``docs/workflow.md``).

Every run the target reads, a variant's, a complete dataset's and B's, is evaluated on the
target's own lattice (``ood.eval``, ``results/ood_eval/``: ``docs/evaluation.md``); this
module says which lattice points are OOD preferences and scores them:

* :func:`ood_region` / :func:`ood_mask` -- MODULI's rule: a preference is OOD when its
  ``w_1`` lies closer than half the typical spacing of the variant's removed ("dropped")
  preferences to one of them; the dropped preferences come from the construction itself
  (:func:`dropped_w1`, :func:`peda.variants.variant_indices` on the complete dataset's
  preferences), checked against a variant file's recorded ``removed_sorted_positions``
  (:func:`variant_region`).
* :func:`return_deviation` -- RD (MODULI): per episode, the mean over the OOD preferences
  of ``|| f(w) - G(w) ||_2`` in raw returns, ``f`` the front approximator of the complete
  dataset (:mod:`peda.front`).
* :func:`behavior_deviation` -- the distance to the behaviour policy's return at the same
  preference, each objective divided by the behaviour returns' range.
* :func:`write_report` -- tables ``ood_{hv,sp,rd,bd}_{quality}`` (md/tex/csv, the layout of
  :mod:`peda.report.tables`: rows environment x method, columns complete / shattered /
  trimmed), ``bands.json`` (every variant's OOD region), ``rd_episodes.json`` (RD per
  episode) and figures ``ood_{env}_{quality}`` (per method the weighted return ``w . G``
  over ``w_1``, the OOD bands shaded).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from peda.vocab import MAIN_DISTRIBUTION, QUALITIES, VARIANTS

#: The column of the complete (unmodified) dataset.
COMPLETE = "complete"
#: Points on a band's edge count as in the band (lattice points often sit on them).
EDGE_TOL = 1e-9


class OODError(ValueError):
    """Bad OOD input: a variant without recorded bands, mismatched lattices."""


# --- OOD preferences (MODULI's rule) ---------------------------------------------------
def dropped_w1(kind: str, preferences) -> np.ndarray:
    """The sorted first preference weights of the trajectories the ``kind`` variant removes
    from a dataset with these trajectory ``preferences`` (``peda.variants``' own selection)."""
    from peda.variants import variant_indices

    prefs = np.asarray(preferences, dtype=np.float64)
    _, ranges = variant_indices(kind, prefs)
    s = np.sort(prefs[:, 0])
    return np.concatenate([s[a:b] for a, b in ranges]) if ranges else np.zeros(0)


def half_spacing(dropped) -> float:
    """Half the typical spacing of the dropped preferences: half the median gap between
    consecutive distinct dropped ``w_1`` values. With fewer than two distinct values there is
    no spacing: 0 (then no preference is OOD by distance; an exact match still counts)."""
    u = np.unique(np.asarray(dropped, dtype=np.float64))
    return float(np.median(np.diff(u)) / 2) if u.size >= 2 else 0.0


def ood_region(dropped) -> dict:
    """``{"dropped_w1", "half_spacing", "bands"}`` of a variant: ``bands`` are the merged
    intervals ``(d - h, d + h)`` around each dropped ``w_1`` ``d`` (clipped to [0, 1]), the
    set :func:`ood_mask` selects, for figures and ``bands.json``."""
    d = np.unique(np.asarray(dropped, dtype=np.float64))
    h = half_spacing(d)
    bands: list[list[float]] = []
    for x in d:
        lo, hi = max(0.0, x - h), min(1.0, x + h)
        if bands and lo <= bands[-1][1]:
            bands[-1][1] = max(bands[-1][1], hi)
        else:
            bands.append([lo, hi])
    return {"dropped_w1": d.tolist(), "half_spacing": h, "bands": bands}


def ood_mask(prefs, region: dict) -> np.ndarray:
    """The evaluation preferences that are OOD (MODULI): those whose ``w_1`` lies closer
    than :func:`half_spacing` to a dropped preference's ``w_1`` (only ``w_1`` is compared,
    for 3 objectives too), or on one (within :data:`EDGE_TOL`)."""
    w1 = np.asarray(prefs, dtype=np.float64)[:, 0]
    d = np.asarray(region["dropped_w1"], dtype=np.float64)
    if d.size == 0:
        return np.zeros(w1.shape, bool)
    dist = np.abs(w1[:, None] - d[None, :]).min(axis=1)
    return (dist < float(region["half_spacing"])) | (dist <= EDGE_TOL)


def variant_region(variant_meta: dict, complete_preferences, source: str = "variant") -> dict:
    """The OOD region of a variant file, from its complete dataset's preferences; the
    variant's recorded ``removed_sorted_positions`` must be what :mod:`peda.variants`
    selects there."""
    from peda.variants import variant_indices

    kind = variant_meta.get("variant")
    recorded = variant_meta.get("removed_sorted_positions")
    if kind is None or recorded is None:
        raise OODError(f"{source}: no removed trajectories recorded (not a dataset written "
                       f"by peda variant)")
    prefs = np.asarray(complete_preferences, dtype=np.float64)
    _, ranges = variant_indices(kind, prefs)
    if [list(r) for r in ranges] != [list(r) for r in recorded]:
        raise OODError(f"{source}: its removed positions {recorded} are not what the {kind} "
                       f"construction removes from the complete dataset ({ranges}); "
                       f"regenerate the variant")
    return ood_region(dropped_w1(kind, prefs))


# --- the two deviations ------------------------------------------------------------------
#: RD's reporting scale (MODULI's tables): divided by 1e3, Swimmer's by 1e2.
RD_SCALE = {"MO-Swimmer-v2": 1e2}
RD_SCALE_DEFAULT = 1e3


def rd_scale(env_id: str) -> float:
    return RD_SCALE.get(env_id, RD_SCALE_DEFAULT)


def return_deviation(returns, front_returns, mask) -> np.ndarray:
    """RD per episode (MODULI): for each episode ``e``, the mean over the OOD preferences
    (``mask``) of ``|| f(w) - G_e(w) ||_2`` in raw returns, ``f`` the front approximator's
    prediction (``front_returns (P, n_obj)``) and ``G_e`` the episode's return vector
    (``returns (P, E, n_obj)``, the evaluation's ``returns``). Empty when no preference is
    OOD."""
    returns = np.asarray(returns, dtype=np.float64)
    front = np.asarray(front_returns, dtype=np.float64)
    mask = np.asarray(mask, bool)
    if returns.ndim != 3 or front.shape != (returns.shape[0], returns.shape[2]):
        raise OODError(f"episode returns {returns.shape} and front returns {front.shape} do "
                       f"not match: expected (P, E, n_obj) and (P, n_obj)")
    if mask.shape != (returns.shape[0],):
        raise OODError(f"OOD mask {mask.shape} does not match {returns.shape[0]} preferences")
    if not mask.any():
        return np.zeros(0)
    d = np.linalg.norm(returns[mask] - front[mask][:, None, :], axis=2)   # (P_ood, E)
    return d.mean(axis=0)


def behavior_deviation(prefs, achieved, ref_prefs, ref_achieved, mask) -> float:
    """Behaviour deviation: mean over the OOD preferences (``mask``) of
    ``|| (G(w) - G_B(w)) / r ||_2``, with ``G`` the per-point (aggregated) return, ``G_B``
    the behaviour policy's at the same preference and ``r`` the behaviour returns'
    per-objective range over the lattice (1 where it is 0). NaN when no point is OOD."""
    prefs, achieved = np.asarray(prefs, float), np.asarray(achieved, float)
    ref_prefs, ref_achieved = np.asarray(ref_prefs, float), np.asarray(ref_achieved, float)
    if prefs.shape != ref_prefs.shape or not np.allclose(prefs, ref_prefs, atol=1e-9):
        raise OODError("the result and the reference were evaluated on different lattices")
    if achieved.shape != ref_achieved.shape:
        raise OODError(f"achieved returns {achieved.shape} and reference {ref_achieved.shape} "
                       f"differ in shape")
    mask = np.asarray(mask, bool)
    if not mask.any():
        return math.nan
    r = ref_achieved.max(axis=0) - ref_achieved.min(axis=0)
    r = np.where(r > 0, r, 1.0)
    d = np.linalg.norm((achieved[mask] - ref_achieved[mask]) / r, axis=1)
    return float(d.mean())


# --- the selection ---------------------------------------------------------------------
def variant_dataset(env: str, n_traj: int, quality: str, variant: str | None):
    from peda.workflow.layout import DatasetId

    return DatasetId(env, n_traj, quality, MAIN_DISTRIBUTION, variant)


def read_regions(envs, qualities, n_traj: int, variants) -> dict[str, dict]:
    """``{variant dataset name: OOD region}`` from the complete datasets' preferences and the
    variant files' records (``data/d4morl``, :func:`variant_region`)."""
    from peda.datasets import read_verified

    out = {}
    for env in envs:
        for q in qualities:
            full = variant_dataset(env, n_traj, q, None)
            _, _, arrays = read_verified(full.path, ("preferences",))
            for v in variants:
                ds = variant_dataset(env, n_traj, q, v)
                _, meta, _ = read_verified(ds.path)
                out[ds.name] = variant_region(meta, arrays["preferences"], ds.path)
    return out


def front_path(front_dir, dataset: str) -> Path:
    """The front approximator of a complete dataset (``results/front/{dataset}.safetensors``)."""
    return Path(front_dir) / f"{dataset}.safetensors"


def load_front(front_dir, env_id: str, dataset: str):
    """The front approximator fitted on ``dataset``, checked to be that dataset's."""
    from peda.front import FrontApproximator

    path = front_path(front_dir, dataset)
    front = FrontApproximator.load(path)
    for key, want in (("env_id", env_id), ("dataset", dataset)):
        if front.info.get(key) != want:
            raise OODError(f"{path}: fitted on {key} {front.info.get(key)!r}, not {want!r}; "
                           f"refit it (peda fit-front)")
    return front


def _load(path: Path, env_id: str, method: str, dataset: str, seed: int | None = None):
    """``(record, arrays)`` of a result, checked, or None when there is no file
    (:func:`peda.results.load_checked`)."""
    from peda.results import load_checked

    return load_checked(path, ("prefs", "aggregated", "returns"), env_id=env_id,
                        method=method, dataset=dataset, seed=seed)


def _lattice_divisions(prefs) -> int:
    """The step ``1/d`` of a simplex lattice, from its points: ``d + 1`` points for two
    objectives, ``(d + 1)(d + 2) / 2`` for three."""
    n, k = len(prefs), prefs.shape[1]
    return n - 1 if k == 2 else int(round((math.sqrt(8 * n + 1) - 3) / 2))


def _lattice_words(steps: dict) -> str:
    """``steps`` maps a number of objectives to the lattice divisions seen in a table."""
    if not steps:
        return "the lattice"
    parts = [f"{'/'.join(f'1/{d}' for d in sorted(ds))} ({k} objectives)"
             for k, ds in sorted(steps.items())]
    return "the lattice of step " + " and ".join(parts)


def _columns(variants) -> list[str]:
    return [COMPLETE, *variants]


#: The tables: key -> (metric, title, lower is better).
METRICS = {"hv": ("hypervolume", "Hypervolume", False),
           "sp": ("sparsity", "Sparsity (lower is better)", True),
           "rd": ("rd", "Return deviation RD at the OOD preferences (lower is better)", True),
           "bd": ("bd", "Behaviour deviation at the OOD preferences (lower is better)", True)}


def _column_mask(prefs, col: str, variant_regions: dict) -> np.ndarray:
    """The OOD preferences of a column: its variant's, or for the complete column every
    variant's (the same preferences, present in its data)."""
    regions = list(variant_regions.values()) if col == COMPLETE else [variant_regions[col]]
    mask = np.zeros(np.asarray(prefs).shape[0], bool)
    for r in regions:
        mask |= ood_mask(prefs, r)
    return mask


def build_tables(sel, variants, regions: dict, front_dir) -> tuple[list, dict]:
    """``ood_{hv,sp,rd,bd}_{q}`` (rows environment x method, columns complete and each
    variant) and the per-episode RD values ``{dataset: {method: {seed: [...]}}}``."""
    from peda.report.tables import (BEHAVIOR, Cell, Row, Table, _scale_labels, display_name,
                                    env_label, row_scale)

    from peda.results import check_result

    cols = _columns(variants)
    tables, per_episode = [], {}
    for q in sel.qualities:
        for key, (metric, what, lower) in METRICS.items():
            rows, steps = [], {}
            for env in sel.envs:
                full = variant_dataset(env, sel.n_traj, q, None).name
                ref = _load(sel.result_path(BEHAVIOR, full), env, BEHAVIOR, full)
                front = load_front(front_dir, env, full) if key == "rd" else None
                vregions = {v: regions[variant_dataset(env, sel.n_traj, q, v).name]
                            for v in variants}
                for m in sel.methods:
                    cells = {}
                    for col in cols:
                        ds = full if col == COMPLETE else variant_dataset(env, sel.n_traj, q,
                                                                          col).name
                        values, seeds, absent = [], [], []
                        for s in sel.seeds:
                            got = _load(sel.result_path(m, ds, s), env, m, ds, s)
                            if got is None or (key == "bd" and ref is None):
                                absent.append(s)
                                continue
                            rec, arr = got
                            steps.setdefault(arr["prefs"].shape[1], set()).add(
                                _lattice_divisions(arr["prefs"]))
                            if key in ("rd", "bd"):
                                mask = _column_mask(arr["prefs"], col, vregions)
                                if key == "rd":
                                    eps = return_deviation(arr["returns"],
                                                           front.predict(arr["prefs"]), mask)
                                    v = float(eps.mean()) if eps.size else math.nan
                                    if eps.size:
                                        per_episode.setdefault(ds, {}).setdefault(m, {})[
                                            str(s)] = eps.tolist()
                                else:
                                    v = behavior_deviation(arr["prefs"], arr["aggregated"],
                                                           ref[1]["prefs"], ref[1]["aggregated"],
                                                           mask)
                                if math.isnan(v):
                                    absent.append(s)
                                    continue
                            else:
                                check_result(sel.result_path(m, ds, s), rec, env_id=env,
                                             method=m, dataset=ds, seed=s, metric=metric)
                                v = float(rec["metrics"][metric])
                            values.append(v)
                            seeds.append(s)
                        missing = []
                        if absent:
                            path = sel.result_path(m, ds, "{S}")
                            if key == "bd" and ref is None:
                                why = f"no behaviour result ({sel.result_path(BEHAVIOR, full)})"
                            elif key in ("rd", "bd") and all(sel.result_path(m, ds, s).is_file()
                                                             for s in absent):
                                why = "no OOD preference on the lattice"
                            else:
                                why = f"no result ({path})"
                            plural = "s" if len(absent) > 1 else ""
                            missing.append(f"{display_name(m)}, {env_label(env)} {col}: seed"
                                           f"{plural} {', '.join(map(str, absent))}: {why}")
                        cells[col] = Cell(values, len(sel.seeds), missing, seeds)
                    scale = (rd_scale(env) if key == "rd" else 1.0 if key == "bd"
                             else row_scale(metric, env))
                    rows.append(Row(f"{env_label(env)} {display_name(m)}", scale,
                                    *_scale_labels(scale), cells))
            caption = (f"{what}, {q} data: each method trained on the complete dataset and on "
                       f"its {' and '.join(variants)} variants"
                       + (" (trimmed is MODULI's Narrow)" if "trimmed" in variants else "")
                       + f", evaluated on {_lattice_words(steps)}; mean $\\pm$ standard error over "
                       f"seeds {', '.join(map(str, sel.seeds))}, each row divided by its "
                       f"scale; best column in bold." + _CAPTION_MORE[key])
            tables.append(Table(f"ood_{key}_{q}", f"{what}, {q}: complete vs "
                                + " vs ".join(variants), caption, "Environment / method",
                                cols, rows, "min" if lower else "max", has_b=False))
    return tables, per_episode


_OOD_WORDS = (" OOD preferences: the lattice points whose $w_1$ lies within half the "
              "typical spacing of the variant's removed preferences (complete: every "
              "variant's).")
_CAPTION_MORE = {
    "hv": "", "sp": "",
    "rd": (" RD (MODULI): per episode the mean over the OOD preferences of the Euclidean "
           "distance, in raw returns, between the achieved return vector and the front "
           "approximator's (fitted on the complete dataset's non-dominated trajectories), "
           "averaged over the episodes of a seed; scale $10^3$, Swimmer $10^2$, as MODULI "
           "reports it." + _OOD_WORDS),
    "bd": (" Behaviour deviation: the mean distance to the behaviour policy's return at the "
           "same preference, each objective divided by the behaviour returns' range on the "
           "lattice." + _OOD_WORDS),
}


# --- figures ---------------------------------------------------------------------------
def ood_figure(title: str, panels: list[dict], behavior, bands: dict[str, list],
               masks: dict[str, np.ndarray] | None = None):
    """Per method a column. Top: ``w . G`` over ``w_1`` for the complete dataset and each
    variant (mean over seeds), the behaviour policy's (grey line), each variant's OOD bands
    (:func:`ood_region`) shaded. Bottom: the fronts in return space (objectives 1 and 2)
    over B's, a variant's OOD lattice points (``masks``, else those in its bands) drawn as
    crosses."""
    from matplotlib.figure import Figure

    colours = {COMPLETE: "tab:blue", "shattered": "tab:orange", "trimmed": "tab:green"}
    n = max(len(panels), 1)
    fig = Figure(figsize=(4.2 * n, 7.0), layout="constrained")
    axes = fig.subplots(2, n, squeeze=False)
    for k, panel in enumerate(panels):
        top, bottom = axes[0][k], axes[1][k]
        for v, vb in bands.items():
            for j, (lo, hi) in enumerate(vb):
                top.axvspan(lo, hi, color=colours.get(v, "0.8"), alpha=0.15,
                            label=f"{v}: OOD band" if j == 0 else None)
        if behavior is not None:
            p, g = behavior
            o = np.argsort(p[:, 0])
            top.plot(p[o, 0], (p * g).sum(1)[o], "-", color="0.55", lw=1.5, label="B")
            bottom.plot(g[o, 0], g[o, 1], "-", color="0.55", lw=1.5, label="B")
        for col, series in panel["series"].items():
            if series is None:
                continue
            p, g = series
            o = np.argsort(p[:, 0])
            c = colours.get(col)
            top.plot(p[o, 0], (p * g).sum(1)[o], ".-", color=c, ms=3, lw=0.8, label=col)
            if col == COMPLETE:
                mask = np.zeros(len(p), bool)
            elif masks is not None and col in masks:
                mask = masks[col]
            else:
                w0 = p[:, 0]
                mask = np.zeros(len(p), bool)
                for lo, hi in bands.get(col, []):
                    mask |= (w0 > lo - EDGE_TOL) & (w0 < hi + EDGE_TOL)
            bottom.scatter(g[~mask, 0], g[~mask, 1], s=8, color=c, label=col)
            if mask.any():
                bottom.scatter(g[mask, 0], g[mask, 1], s=30, marker="x", color=c,
                               label=f"{col}: OOD preference")
        top.set_title(panel["name"], fontsize=9)
        top.set_xlabel("w_1 (first preference component)")
        top.set_ylabel("w . G (achieved)")
        bottom.set_xlabel("objective 1")
        bottom.set_ylabel("objective 2")
    axes[0][0].legend(fontsize=7, loc="best")
    axes[1][0].legend(fontsize=7, loc="best")
    fig.suptitle(title, fontsize=10)
    return fig


def write_plots(sel, variants, regions: dict, out_dir) -> list[Path]:
    from peda.report.plots import save_figure
    from peda.report.tables import BEHAVIOR, display_name, env_label

    written = []
    for env in sel.envs:
        for q in sel.qualities:
            full = variant_dataset(env, sel.n_traj, q, None).name
            ref = _load(sel.result_path(BEHAVIOR, full), env, BEHAVIOR, full)
            vregions = {v: regions[variant_dataset(env, sel.n_traj, q, v).name]
                        for v in variants}
            panels, masks = [], {}
            for m in sel.methods:
                series = {}
                for col in _columns(variants):
                    ds = full if col == COMPLETE else variant_dataset(env, sel.n_traj, q,
                                                                      col).name
                    got = [r for r in (_load(sel.result_path(m, ds, s), env, m, ds, s)
                                       for s in sel.seeds) if r]
                    series[col] = ((got[0][1]["prefs"], np.mean([a["aggregated"]
                                                                 for _, a in got], axis=0))
                                   if got else None)
                    if got and col != COMPLETE:
                        masks[col] = ood_mask(got[0][1]["prefs"], vregions[col])
                panels.append({"name": display_name(m), "series": series})
            vb = {v: r["bands"] for v, r in vregions.items()}
            fig = ood_figure(f"{env_label(env)}, {q}: complete vs {' vs '.join(variants)}",
                             panels, (ref[1]["prefs"], ref[1]["aggregated"]) if ref else None,
                             vb, masks)
            written += save_figure(fig, Path(out_dir) / f"ood_{env}_{q}")
    return written


def write_report(sel, variants, out_dir, front_dir, regions: dict | None = None) -> list[Path]:
    """Tables, ``bands.json`` (every variant's OOD region), ``rd_episodes.json`` (RD per
    dataset, method, seed and episode) and figures of the OOD evaluation under ``out_dir``."""
    from peda.provenance import provenance, write_json_atomic, write_text_atomic
    from peda.report.tables import standalone_latex, to_csv, to_latex, to_markdown

    bad = [v for v in variants if v not in VARIANTS]
    if bad:
        raise OODError(f"unknown variant {bad[0]!r}; expected one of {', '.join(VARIANTS)}")
    if regions is None:
        regions = read_regions(sel.envs, sel.qualities, sel.n_traj, variants)
    tables, per_episode = build_tables(sel, variants, regions, front_dir)
    out = Path(out_dir)
    written = []
    for t in tables:
        for ext, fn in (("tex", to_latex), ("md", to_markdown), ("csv", to_csv)):
            written.append(write_text_atomic(out / f"{t.name}.{ext}", fn(t)))
    written.append(write_text_atomic(out / "tables.tex", standalone_latex(tables)))
    written.append(write_text_atomic(out / "tables.md", "# Out-of-distribution preferences\n\n"
                                     + "\n".join(to_markdown(t) for t in tables)))
    written.append(write_json_atomic(out / "bands.json", regions))
    written.append(write_json_atomic(out / "rd_episodes.json", per_episode))
    written += write_plots(sel, variants, regions, out)
    written.append(write_json_atomic(out / "provenance.json", provenance(config={
        "eval_dir": str(sel.eval_dir), "front_dir": str(front_dir), "envs": sel.envs,
        "methods": sel.methods, "qualities": sel.qualities, "n_traj": sel.n_traj,
        "seeds": sel.seeds, "variants": list(variants)})))
    return written


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("ood-report", help="complete vs shattered vs trimmed: HV, sparsity, RD",
                       description="Tables and figures of the methods trained on the complete "
                                   "datasets and on their shattered / trimmed variants, "
                                   "evaluated on the ood target's lattice (ood.eval, "
                                   "docs/evaluation.md).")
    p.add_argument("--eval-dir", default="results/ood_eval",
                   help="the evaluations on the ood lattice (peda evaluate, ood.eval)")
    p.add_argument("--front-dir", default="results/front",
                   help="the front approximators of the complete datasets (peda fit-front)")
    p.add_argument("--out-dir", default="results/ood")
    p.add_argument("--envs", nargs="+", required=True)
    p.add_argument("--methods", nargs="+", required=True)
    p.add_argument("--qualities", nargs="+", default=["expert"], choices=QUALITIES)
    p.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=VARIANTS)
    p.add_argument("--n-traj", type=int, required=True)
    p.add_argument("--seeds", nargs="+", type=int, default=[0])
    p.set_defaults(func=_cmd)


def _cmd(args) -> int:
    from peda.report.tables import Selection

    sel = Selection(args.eval_dir, args.envs, args.methods, args.qualities, [MAIN_DISTRIBUTION],
                    args.n_traj, args.seeds)
    for path in write_report(sel, args.variants, args.out_dir, args.front_dir):
        print(path)
    return 0
