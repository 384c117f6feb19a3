"""Dataset statistics: the paper's dataset table (App. B, ``dataset_description_table``) and
the D4MORL return scatter (section 4, ``fig:d4morl_pareto_viz``).

``peda dataset-stats --datasets A.h5 B.h5 ... --out-dir results/tables
[--plots-dir results/plots]`` writes

* ``dataset_stats.md`` / ``.tex`` (booktabs) / ``.csv``: per environment and preference
  distribution the max and the mean steps per trajectory of the expert and the amateur
  dataset and the trajectories per dataset (the paper's table), and per dataset and
  objective the min / mean / max trajectory return;
* ``dataset_returns_{env}.png`` / ``.pdf``: trajectory returns, expert vs amateur, one
  panel per distribution (and per objective pair for 3 objectives), at most 300 randomly
  chosen trajectories per dataset as in the paper's figure (fixed seed: reproducible).

Only the per-trajectory arrays are read (``lengths``, ``returns``), so a paper-scale
dataset costs megabytes, not gigabytes.
"""

from __future__ import annotations

import csv
import io
import itertools
import os
from pathlib import Path

import numpy as np

from peda.vocab import DIST_LABELS, MAX_EPISODE_STEPS
from peda.vocab import DISTRIBUTIONS as DIST_ORDER
from peda.vocab import QUALITIES as QUALITY_ORDER

MAX_SCATTER_POINTS = 300  # paper: "we randomly plot returns for 300 trajectories"
SCATTER_SEED = 0
COLORS = {"expert": "tab:blue", "amateur": "tab:orange"}


def read_summary(path: str | os.PathLike) -> dict:
    """Per-trajectory lengths and returns plus the identity of one dataset file.

    The whole file is checked as it is read (finite values, the recorded content hash;
    :func:`peda.datasets.read_verified`), so a file every training stage would refuse is
    not summarised either.
    """
    from peda.datasets import DatasetError, read_verified

    path = Path(path)
    env_id, meta, arrays = read_verified(path, ("lengths", "returns"))
    lengths, returns = arrays["lengths"], arrays["returns"]
    if lengths.ndim != 1 or returns.ndim != 2 or returns.shape[0] != lengths.shape[0]:
        raise DatasetError(f"{path}: fields 'lengths' {lengths.shape} and 'returns' "
                           f"{returns.shape} do not match")
    if lengths.shape[0] == 0:
        raise DatasetError(f"{path}: the dataset has no trajectories")
    if not np.isfinite(returns).all():
        i = int(np.flatnonzero(~np.isfinite(returns).all(axis=1))[0])
        raise DatasetError(f"{path}: trajectory {i}: field 'returns' is not finite")
    quality, dist = meta.get("quality"), meta.get("dist")
    if quality is None or dist is None:
        try:
            from peda.d4morl_io import parse_name

            parsed = parse_name(path)
            quality, dist = quality or parsed["quality"], dist or parsed["dist"]
        except ValueError:
            pass
    if quality not in QUALITY_ORDER:
        raise DatasetError(f"{path}: unknown dataset quality {quality!r} (meta and file name)")
    if dist not in DIST_ORDER:
        raise DatasetError(f"{path}: unknown preference distribution {dist!r} (meta and file name)")
    return {"path": str(path), "name": meta.get("name") or path.stem, "env_id": env_id,
            "quality": quality, "dist": dist, "variant": meta.get("variant"),
            "content_hash": meta.get("content_hash"),
            "lengths": lengths.astype(np.int64), "returns": returns.astype(np.float64)}


def objective_names(env_id: str, n_obj: int) -> list[str]:
    try:
        from peda.envs import get_task

        names = list(get_task(env_id).objective_names)
        if len(names) == n_obj:
            return names
    except KeyError:
        pass
    return [f"objective {k + 1}" for k in range(n_obj)]


def _group_key(s: dict) -> tuple:
    return (s["env_id"], DIST_ORDER.index(s["dist"]), s["variant"] or "")


def _group_label(s: dict) -> str:
    label = DIST_LABELS[s["dist"]]
    return f"{label} ({s['variant']})" if s["variant"] else label


def dataset_rows(summaries: list[dict]) -> list[dict]:
    """One CSV row per dataset (sorted by env, distribution, variant, quality)."""
    rows = []
    for s in sorted(summaries, key=lambda s: (*_group_key(s), QUALITY_ORDER.index(s["quality"]))):
        L, R = s["lengths"], s["returns"]
        row = {"dataset": s["name"], "file": s["path"], "env_id": s["env_id"],
               "quality": s["quality"], "dist": s["dist"], "dist_label": DIST_LABELS[s["dist"]],
               "variant": s["variant"] or "", "n_traj": int(L.size), "n_steps": int(L.sum()),
               "mean_steps": float(L.mean()), "min_steps": int(L.min()), "max_steps": int(L.max()),
               "n_obj": int(R.shape[1])}
        names = objective_names(s["env_id"], R.shape[1])
        for k in range(3):
            has = k < R.shape[1]
            row[f"obj{k + 1}_name"] = names[k] if has else ""
            for stat, fn in (("min", np.min), ("mean", np.mean), ("max", np.max)):
                row[f"obj{k + 1}_{stat}"] = float(fn(R[:, k])) if has else ""
        rows.append(row)
    return rows


def paper_table(rows: list[dict]) -> list[dict]:
    """The paper's dataset table: per (env, distribution, variant) expert vs amateur."""
    groups: dict[tuple, dict] = {}
    for r in rows:
        key = (r["env_id"], DIST_ORDER.index(r["dist"]), r["variant"])
        g = groups.setdefault(key, {"env_id": r["env_id"], "preferences": (
            f"{r['dist_label']} ({r['variant']})" if r["variant"] else r["dist_label"]),
            "max_steps": 0, "expert_mean_steps": None, "amateur_mean_steps": None,
            "expert_n_traj": None, "amateur_n_traj": None})
        if g[f"{r['quality']}_mean_steps"] is not None:
            raise ValueError(f"two {r['quality']} datasets for {r['env_id']} "
                             f"{g['preferences']}: {r['file']}")
        g["max_steps"] = max(g["max_steps"], r["max_steps"])
        g[f"{r['quality']}_mean_steps"] = r["mean_steps"]
        g[f"{r['quality']}_n_traj"] = r["n_traj"]
    return [groups[k] for k in sorted(groups)]


def _fmt_steps(x) -> str:
    return "--" if x is None else f"{x:.2f}"


def _fmt_traj(g: dict) -> str:
    e, a = g["expert_n_traj"], g["amateur_n_traj"]
    if e is not None and a is not None and e != a:
        return f"{e} / {a}"
    return str(e if e is not None else a)


def _fmt_ret(x) -> str:
    return f"{x:.1f}"


def _return_rows(rows: list[dict]):
    for r in rows:
        for k in range(r["n_obj"]):
            yield r, r[f"obj{k + 1}_name"], [r[f"obj{k + 1}_{s}"] for s in ("min", "mean", "max")]


def to_markdown(rows: list[dict]) -> str:
    out = ["# D4MORL dataset statistics", "",
           "Steps per trajectory (paper, Appendix B, dataset table). Max: the longest "
           f"trajectory in either dataset (the limit is {MAX_EPISODE_STEPS}).", "",
           "| Environment | Preferences | max steps per traj | expert avg. steps per traj | "
           "amateur avg. steps per traj | trajectories per dataset |",
           "|---|---|---:|---:|---:|---:|"]
    for g in paper_table(rows):
        out.append(f"| {g['env_id']} | {g['preferences']} | {g['max_steps']} | "
                   f"{_fmt_steps(g['expert_mean_steps'])} | {_fmt_steps(g['amateur_mean_steps'])} "
                   f"| {_fmt_traj(g)} |")
    out += ["", "Trajectory returns (raw, undiscounted) per objective.", "",
            "| Environment | Preferences | Quality | Objective | min | mean | max |",
            "|---|---|---|---|---:|---:|---:|"]
    for r, name, (lo, mean, hi) in _return_rows(rows):
        pref = f"{r['dist_label']} ({r['variant']})" if r["variant"] else r["dist_label"]
        out.append(f"| {r['env_id']} | {pref} | {r['quality']} | {name} | {_fmt_ret(lo)} | "
                   f"{_fmt_ret(mean)} | {_fmt_ret(hi)} |")
    return "\n".join(out) + "\n"


def _tex(s: str) -> str:
    for a, b in (("\\", r"\textbackslash{}"), ("_", r"\_"), ("&", r"\&"), ("%", r"\%"),
                 ("#", r"\#")):
        s = s.replace(a, b)
    return s


def to_latex(rows: list[dict]) -> str:
    out = [r"% Generated by peda dataset-stats; needs \usepackage{booktabs}.",
           r"\begin{table}[t]", r"\centering", r"\small",
           r"\caption{D4MORL datasets: steps per trajectory (the limit is "
           f"{MAX_EPISODE_STEPS}" r").}",
           r"\label{tab:dataset_steps}", r"\begin{tabular}{llrrrr}", r"\toprule",
           r"Environment & Preferences & max steps & expert avg.\ steps & amateur avg.\ steps "
           r"& trajectories \\", r"\midrule"]
    for g in paper_table(rows):
        out.append(f"{_tex(g['env_id'])} & {_tex(g['preferences'])} & {g['max_steps']} & "
                   f"{_fmt_steps(g['expert_mean_steps'])} & {_fmt_steps(g['amateur_mean_steps'])}"
                   f" & {_tex(_fmt_traj(g))} \\\\")
    out += [r"\bottomrule", r"\end{tabular}", r"\end{table}", "",
            r"\begin{table}[t]", r"\centering", r"\small",
            r"\caption{D4MORL trajectory returns per objective (min / mean / max).}",
            r"\label{tab:dataset_returns}", r"\begin{tabular}{llllrrr}", r"\toprule",
            r"Environment & Preferences & Quality & Objective & min & mean & max \\",
            r"\midrule"]
    for r, name, (lo, mean, hi) in _return_rows(rows):
        pref = f"{r['dist_label']} ({r['variant']})" if r["variant"] else r["dist_label"]
        out.append(f"{_tex(r['env_id'])} & {_tex(pref)} & {r['quality']} & {_tex(name)} & "
                   f"{_fmt_ret(lo)} & {_fmt_ret(mean)} & {_fmt_ret(hi)} \\\\")
    out += [r"\bottomrule", r"\end{tabular}", r"\end{table}"]
    return "\n".join(out) + "\n"


def to_csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0]), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def scatter_data(summaries: list[dict], max_points: int = MAX_SCATTER_POINTS,
                 seed: int = SCATTER_SEED) -> dict[str, dict]:
    """What the return figures plot: ``{env: {panel label: {quality: (indices, returns)}}}``.

    At most ``max_points`` trajectories per dataset, chosen by a Generator seeded with
    ``(seed, quality index)`` (so reruns plot the same points).
    """
    data: dict[str, dict] = {}
    for s in sorted(summaries, key=lambda s: (*_group_key(s), QUALITY_ORDER.index(s["quality"]))):
        panel = data.setdefault(s["env_id"], {}).setdefault(_group_label(s), {})
        n = s["returns"].shape[0]
        rng = np.random.default_rng([seed, QUALITY_ORDER.index(s["quality"])])
        idx = np.arange(n) if n <= max_points else np.sort(rng.choice(n, max_points, replace=False))
        panel[s["quality"]] = (idx, s["returns"][idx])
    return data


def returns_figure_stem(env_id: str) -> str:
    """The file stem (``.png``/``.pdf``) of an environment's return scatter."""
    return f"dataset_returns_{env_id}"


def plot_returns(env_id: str, panels: dict[str, dict]):
    """The return scatter of one environment (a matplotlib Figure)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n_obj = next(iter(next(iter(panels.values())).values()))[1].shape[1]
    names = objective_names(env_id, n_obj)
    pairs = list(itertools.combinations(range(n_obj), 2))
    fig, axes = plt.subplots(len(pairs), len(panels), squeeze=False,
                             figsize=(3.6 * len(panels), 3.2 * len(pairs)))
    for c, (label, by_q) in enumerate(panels.items()):
        for r, (i, j) in enumerate(pairs):
            ax = axes[r][c]
            for q in reversed(QUALITY_ORDER):  # expert drawn last, on top (it is the front)
                if q in by_q:
                    R = by_q[q][1]
                    ax.scatter(R[:, i], R[:, j], s=5, alpha=0.6, color=COLORS[q], label=q,
                               linewidths=0)
            ax.set_xlabel(f"return: {names[i]}")
            ax.set_ylabel(f"return: {names[j]}")
            ax.set_title(f"{env_id} {label}", fontsize=9)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8, markerscale=2)
    fig.tight_layout()
    return fig


def _save_figure(fig, stem: Path) -> list[Path]:
    from peda.provenance import write_bytes_atomic

    paths = []
    for ext, kw in (("png", {"dpi": 150}), ("pdf", {"metadata": {"CreationDate": None}})):
        buf = io.BytesIO()
        fig.savefig(buf, format=ext, **kw)
        paths.append(write_bytes_atomic(stem.with_name(f"{stem.name}.{ext}"), buf.getvalue()))
    return paths


def write_dataset_stats(datasets: list[str | os.PathLike], out_dir: str | os.PathLike,
                        plots_dir: str | os.PathLike | None = None,
                        command: list[str] | None = None) -> list[Path]:
    """Read the datasets, write the tables (and the figures); returns the written paths."""
    import matplotlib.pyplot as plt

    from peda.provenance import provenance, write_json_atomic, write_text_atomic

    if not datasets:
        raise ValueError("no datasets given")
    summaries = [read_summary(p) for p in datasets]
    rows = dataset_rows(summaries)
    out_dir = Path(out_dir)
    written = [write_text_atomic(out_dir / "dataset_stats.md", to_markdown(rows)),
               write_text_atomic(out_dir / "dataset_stats.tex", to_latex(rows)),
               write_text_atomic(out_dir / "dataset_stats.csv", to_csv(rows))]
    if plots_dir is not None:
        for env_id, panels in scatter_data(summaries).items():
            fig = plot_returns(env_id, panels)
            written += _save_figure(fig, Path(plots_dir) / returns_figure_stem(env_id))
            plt.close(fig)
    write_json_atomic(out_dir / "dataset_stats.provenance.json", provenance(
        command, config={"max_scatter_points": MAX_SCATTER_POINTS, "scatter_seed": SCATTER_SEED},
        datasets={s["path"]: s["content_hash"] for s in summaries},
        outputs=[str(p) for p in written]))
    return written


def add_cli(sub) -> None:
    p = sub.add_parser("dataset-stats", help="dataset table (md/tex/csv) and return scatter plots",
                       description="Statistics of D4MORL datasets like the paper's dataset table, "
                                   "and expert-vs-amateur return scatter plots per environment.")
    p.add_argument("--datasets", nargs="+", required=True, help="dataset .h5 files")
    p.add_argument("--out-dir", default="results/tables")
    p.add_argument("--plots-dir", default=None, help="also write dataset_returns_{env}.png/.pdf")
    p.set_defaults(func=_stats_cmd)


def _stats_cmd(args) -> int:
    import sys

    for p in write_dataset_stats(args.datasets, args.out_dir, args.plots_dir, command=sys.argv):
        print(p)
    return 0
