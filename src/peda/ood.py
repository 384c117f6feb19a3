"""Out-of-distribution evaluation on the shattered and trimmed variants (``docs/evaluation.md``
"Out-of-distribution preferences"; the workflow target ``ood``, ``docs/workflow.md``).

A method trained on a variant is evaluated on the full lattice like any other; this module
says which lattice points lie in a preference band the variant removed from the data and
scores them:

* :func:`removed_bands` -- the first-preference bands ``[lo, hi]`` a variant deleted,
  derived from the construction itself (:func:`peda.variants.variant_indices` on the
  complete dataset's preferences): the preferences nearer (in ``w_1``) to a removed
  trajectory's than to a kept one's, so a band runs between the midpoints to the kept
  neighbours and extends to 0 or 1 where it reaches an end of the sorted order.
  :func:`bands_for_variant` checks them against a variant file's recorded
  ``removed_sorted_positions``.
* :func:`return_deviation` -- RD: the mean, over the in-band lattice points, of the
  Euclidean distance between the achieved return vector and the behaviour policy's at the
  same preference, each objective divided by the behaviour returns' range on the lattice.
* :func:`write_report` -- tables ``ood_{hv,sp,rd}_{quality}`` (md/tex/csv, the layout of
  :mod:`peda.report.tables`: rows environment x method, columns complete / shattered /
  trimmed), ``bands.json`` (every variant's bands) and figures ``ood_{env}_{quality}``
  (per method the weighted return ``w . G`` over ``w_1``, bands shaded).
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


# --- bands -----------------------------------------------------------------------------
def _bands(sorted_pref0: np.ndarray, ranges) -> list[tuple[float, float]]:
    """Each removed range ``[a, b)`` of sorted positions as the first-preference interval
    nearer to a removed trajectory than to a kept one: from the midpoint between the last
    kept and the first removed preference to the midpoint between the last removed and the
    next kept one (0 or 1 where the range reaches an end of the order)."""
    s, n = np.asarray(sorted_pref0, dtype=np.float64), len(sorted_pref0)
    out = []
    for a, b in ranges:
        lo = 0.0 if a == 0 else float((s[a - 1] + s[a]) / 2)
        hi = 1.0 if b == n else float((s[b - 1] + s[b]) / 2)
        out.append((lo, hi))
    return out


def removed_bands(kind: str, preferences) -> list[tuple[float, float]]:
    """The first-preference bands ``[lo, hi]`` the ``kind`` variant removes from a dataset
    with these trajectory ``preferences`` (``peda.variants``' own selection, :func:`_bands`)."""
    from peda.variants import variant_indices

    prefs = np.asarray(preferences, dtype=np.float64)
    _, ranges = variant_indices(kind, prefs)
    return _bands(np.sort(prefs[:, 0]), ranges)


def bands_for_variant(variant_meta: dict, complete_preferences, source: str = "variant"):
    """The bands of a variant file, from its complete dataset's preferences; the variant's
    recorded ``removed_sorted_positions`` must be what :mod:`peda.variants` selects there."""
    from peda.variants import variant_indices

    kind = variant_meta.get("variant")
    recorded = variant_meta.get("removed_sorted_positions")
    if kind is None or recorded is None:
        raise OODError(f"{source}: no removed bands recorded (not a dataset written by "
                       f"peda variant)")
    prefs = np.asarray(complete_preferences, dtype=np.float64)
    _, ranges = variant_indices(kind, prefs)
    if [list(r) for r in ranges] != [list(r) for r in recorded]:
        raise OODError(f"{source}: its removed positions {recorded} are not what the {kind} "
                       f"construction removes from the complete dataset ({ranges}); "
                       f"regenerate the variant")
    return _bands(np.sort(prefs[:, 0]), ranges)


def in_band(prefs, bands) -> np.ndarray:
    """Boolean mask of the preferences whose first component lies in one of ``bands``."""
    w0 = np.asarray(prefs, dtype=np.float64)[:, 0]
    mask = np.zeros(w0.shape, bool)
    for lo, hi in bands:
        mask |= (w0 >= lo - EDGE_TOL) & (w0 <= hi + EDGE_TOL)
    return mask


# --- return deviation ------------------------------------------------------------------
def return_deviation(prefs, achieved, ref_prefs, ref_achieved, bands) -> float:
    """RD: mean over the in-band lattice points of ``|| (G(w) - G_B(w)) / r ||_2``, with
    ``G_B`` the reference (behaviour) return at the same preference and ``r`` the reference
    returns' per-objective range (max - min) over the lattice (1 where it is 0). NaN when no
    lattice point lies in a band."""
    prefs, achieved = np.asarray(prefs, float), np.asarray(achieved, float)
    ref_prefs, ref_achieved = np.asarray(ref_prefs, float), np.asarray(ref_achieved, float)
    if prefs.shape != ref_prefs.shape or not np.allclose(prefs, ref_prefs, atol=1e-9):
        raise OODError("the result and the reference were evaluated on different lattices")
    if achieved.shape != ref_achieved.shape:
        raise OODError(f"achieved returns {achieved.shape} and reference {ref_achieved.shape} "
                       f"differ in shape")
    mask = in_band(prefs, bands)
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


def read_bands(envs, qualities, n_traj: int, variants) -> dict[str, list]:
    """``{variant dataset name: bands}`` from the complete datasets' preferences and the
    variant files' records (``data/d4morl``, :func:`bands_for_variant`)."""
    from peda.datasets import read_verified

    out = {}
    for env in envs:
        for q in qualities:
            full = variant_dataset(env, n_traj, q, None)
            _, _, arrays = read_verified(full.path, ("preferences",))
            for v in variants:
                ds = variant_dataset(env, n_traj, q, v)
                _, meta, _ = read_verified(ds.path)
                out[ds.name] = [list(b) for b in bands_for_variant(meta, arrays["preferences"],
                                                                   ds.path)]
    return out


def _load(path: Path, env_id: str, method: str, dataset: str, seed: int | None = None):
    """``(record, arrays)`` of a result, checked (:func:`peda.results.check_result`: the run
    it claims, finite arrays), or None when there is no file."""
    from peda.results import check_result, load_result

    if not path.is_file():
        return None
    rec, arrays = load_result(path)
    check_result(path, rec, env_id=env_id, method=method, dataset=dataset, seed=seed,
                 arrays={"prefs": arrays["prefs"], "aggregated": arrays["aggregated"]})
    return rec, arrays


def _columns(variants) -> list[str]:
    return [COMPLETE, *variants]


def build_tables(sel, variants, bands: dict) -> list:
    """``ood_hv_{q}``, ``ood_sp_{q}``, ``ood_rd_{q}``: rows environment x method, columns
    complete and each variant. RD of the complete column: over the union of every variant's
    bands (the same preferences, present in its data)."""
    from peda.report.tables import (BEHAVIOR, Cell, Row, Table, _scale_labels, display_name,
                                    env_label, row_scale)

    from peda.results import check_result

    cols = _columns(variants)
    tables = []
    for q in sel.qualities:
        for key, metric in (("hv", "hypervolume"), ("sp", "sparsity"), ("rd", "rd")):
            rows = []
            for env in sel.envs:
                full = variant_dataset(env, sel.n_traj, q, None).name
                ref = _load(sel.result_path(BEHAVIOR, full), env, BEHAVIOR, full)
                for m in sel.methods:
                    cells = {}
                    for col in cols:
                        ds = full if col == COMPLETE else variant_dataset(env, sel.n_traj, q,
                                                                          col).name
                        col_bands = ([b for v in variants for b in
                                      bands[variant_dataset(env, sel.n_traj, q, v).name]]
                                     if col == COMPLETE else bands[ds])
                        values, seeds, absent = [], [], []
                        for s in sel.seeds:
                            got = _load(sel.result_path(m, ds, s), env, m, ds, s)
                            if got is None:
                                absent.append(s)
                                continue
                            rec, arr = got
                            if metric == "rd":
                                if ref is None:
                                    absent.append(s)
                                    continue
                                v = return_deviation(arr["prefs"], arr["aggregated"],
                                                     ref[1]["prefs"], ref[1]["aggregated"],
                                                     col_bands)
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
                            if metric == "rd" and ref is None:
                                why = f"no behaviour result ({sel.result_path(BEHAVIOR, full)})"
                            elif metric == "rd" and all(sel.result_path(m, ds, s).is_file()
                                                        for s in absent):
                                why = "no lattice point in a removed band"
                            else:
                                why = f"no result ({path})"
                            plural = "s" if len(absent) > 1 else ""
                            missing.append(f"{display_name(m)}, {env_label(env)} {col}: seed"
                                           f"{plural} {', '.join(map(str, absent))}: {why}")
                        cells[col] = Cell(values, len(sel.seeds), missing, seeds)
                    scale = 1.0 if metric == "rd" else row_scale(metric, env)
                    rows.append(Row(f"{env_label(env)} {display_name(m)}", scale,
                                    *_scale_labels(scale), cells))
            what = {"hv": "Hypervolume", "sp": "Sparsity (lower is better)",
                    "rd": "Return deviation RD in the removed bands (lower is better)"}[key]
            caption = (f"{what}, {q} data: each method trained on the complete dataset and on "
                       f"its {' and '.join(variants)} variants, evaluated on the full lattice; "
                       f"mean $\\pm$ standard error over seeds {', '.join(map(str, sel.seeds))}"
                       f", each row divided by its scale; best column in bold."
                       + (" RD: mean normalised distance to the behaviour return at the same "
                          "preference over the lattice points in the variant's removed bands "
                          "(complete: all variants' bands)." if key == "rd" else ""))
            tables.append(Table(f"ood_{key}_{q}", f"{what}, {q}: complete vs "
                                + " vs ".join(variants), caption, "Environment / method",
                                cols, rows, "min" if key in ("sp", "rd") else "max",
                                has_b=False))
    return tables


# --- figures ---------------------------------------------------------------------------
def ood_figure(title: str, panels: list[dict], behavior, bands: dict[str, list]):
    """Per method a column. Top: ``w . G`` over ``w_1`` for the complete dataset and each
    variant (mean over seeds), the behaviour policy's (grey line), each variant's removed
    bands shaded. Bottom: the fronts in return space (objectives 1 and 2) over B's, a
    variant's lattice points in its removed bands drawn as crosses."""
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
                            label=f"{v}: removed" if j == 0 else None)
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
            mask = in_band(p, bands.get(col, [])) if col != COMPLETE else np.zeros(len(p), bool)
            bottom.scatter(g[~mask, 0], g[~mask, 1], s=8, color=c, label=col)
            if mask.any():
                bottom.scatter(g[mask, 0], g[mask, 1], s=30, marker="x", color=c,
                               label=f"{col}: in a removed band")
        top.set_title(panel["name"], fontsize=9)
        top.set_xlabel("w_1 (first preference component)")
        top.set_ylabel("w . G (achieved)")
        bottom.set_xlabel("objective 1")
        bottom.set_ylabel("objective 2")
    axes[0][0].legend(fontsize=7, loc="best")
    axes[1][0].legend(fontsize=7, loc="best")
    fig.suptitle(title, fontsize=10)
    return fig


def write_plots(sel, variants, bands: dict, out_dir) -> list[Path]:
    from peda.report.plots import save_figure
    from peda.report.tables import BEHAVIOR, display_name, env_label

    written = []
    for env in sel.envs:
        for q in sel.qualities:
            full = variant_dataset(env, sel.n_traj, q, None).name
            ref = _load(sel.result_path(BEHAVIOR, full), env, BEHAVIOR, full)
            panels = []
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
                panels.append({"name": display_name(m), "series": series})
            vb = {v: bands[variant_dataset(env, sel.n_traj, q, v).name] for v in variants}
            fig = ood_figure(f"{env_label(env)}, {q}: complete vs {' vs '.join(variants)}",
                             panels, (ref[1]["prefs"], ref[1]["aggregated"]) if ref else None,
                             vb)
            written += save_figure(fig, Path(out_dir) / f"ood_{env}_{q}")
    return written


def write_report(sel, variants, out_dir, bands: dict | None = None) -> list[Path]:
    """Tables, ``bands.json`` and figures of the OOD evaluation under ``out_dir``."""
    from peda.provenance import provenance, write_json_atomic, write_text_atomic
    from peda.report.tables import standalone_latex, to_csv, to_latex, to_markdown

    bad = [v for v in variants if v not in VARIANTS]
    if bad:
        raise OODError(f"unknown variant {bad[0]!r}; expected one of {', '.join(VARIANTS)}")
    if bands is None:
        bands = read_bands(sel.envs, sel.qualities, sel.n_traj, variants)
    tables = build_tables(sel, variants, bands)
    out = Path(out_dir)
    written = []
    for t in tables:
        for ext, fn in (("tex", to_latex), ("md", to_markdown), ("csv", to_csv)):
            written.append(write_text_atomic(out / f"{t.name}.{ext}", fn(t)))
    written.append(write_text_atomic(out / "tables.tex", standalone_latex(tables)))
    written.append(write_text_atomic(out / "tables.md", "# Out-of-distribution preferences\n\n"
                                     + "\n".join(to_markdown(t) for t in tables)))
    written.append(write_json_atomic(out / "bands.json", bands))
    written += write_plots(sel, variants, bands, out)
    written.append(write_json_atomic(out / "provenance.json", provenance(config={
        "eval_dir": str(sel.eval_dir), "envs": sel.envs, "methods": sel.methods,
        "qualities": sel.qualities, "n_traj": sel.n_traj, "seeds": sel.seeds,
        "variants": list(variants)})))
    return written


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("ood-report", help="complete vs shattered vs trimmed: HV, sparsity, RD",
                       description="Tables and figures of the methods trained on the complete "
                                   "datasets and on their shattered / trimmed variants, "
                                   "evaluated on the full lattice (docs/evaluation.md).")
    p.add_argument("--eval-dir", default="results/eval")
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
    for path in write_report(sel, args.variants, args.out_dir):
        print(path)
    return 0

