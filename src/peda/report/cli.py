"""``peda tables`` and ``peda plots``: the paper's tables and figures from ``results/eval``.

Both read ``{eval-dir}/{method}/{dataset}/seed{S}.json`` (+ ``.npz``) and the behaviour
row ``{eval-dir}/behavior/{dataset}.json``, with ``dataset = {env}_{n_traj}_{quality}_{dist}``
(``docs/architecture.md``); see :mod:`peda.report.tables` and :mod:`peda.report.plots`.
"""

from __future__ import annotations

import argparse

from peda.vocab import DIST_LABELS, DISTRIBUTIONS, MAIN_DISTRIBUTION, QUALITIES


def _selection_args(p: argparse.ArgumentParser, out_default: str) -> None:
    p.add_argument("--eval-dir", default="results/eval", help="evaluation results root")
    p.add_argument("--out-dir", default=out_default)
    p.add_argument("--envs", nargs="+", required=True, help="environment ids (table rows)")
    p.add_argument("--methods", nargs="+", required=True,
                   help="method path names (columns; paper order first, then the others; "
                        "a method with its *_1d twin adds the 1-dim RTG table)")
    p.add_argument("--qualities", nargs="+", default=list(QUALITIES), choices=QUALITIES)
    p.add_argument("--dists", nargs="+", default=[MAIN_DISTRIBUTION], choices=DISTRIBUTIONS,
                   help="preference distributions ("
                        + ", ".join(f"{d} = {DIST_LABELS[d]}" for d in DISTRIBUTIONS)
                        + "; more than one adds the distribution ablation)")
    p.add_argument("--n-traj", type=int, default=50000, help="trajectories per dataset (its name)")
    p.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2], help="training seeds")


def _selection(args):
    from peda.report.tables import Selection

    return Selection(args.eval_dir, args.envs, args.methods, args.qualities, args.dists,
                     args.n_traj, args.seeds)


def _report_missing(sel, prog: str) -> None:
    """One stderr line when result files are missing (the tables' notes name each one)."""
    import sys

    missing = sel.missing_files()
    if missing:
        print(f"{prog}: warning: {len(missing)} of {len(sel.expected_files())} result files "
              f"missing, shown as notes (first: {missing[0]})", file=sys.stderr)


def _cmd_tables(args) -> int:
    from peda.report.tables import write_tables

    sel = _selection(args)
    for p in write_tables(sel, args.out_dir):
        print(p)
    _report_missing(sel, "peda tables")
    return 0


def _cmd_plots(args) -> int:
    from peda.report.plots import write_plots

    sel = _selection(args)
    for p in write_plots(sel, args.out_dir, args.tolerance, progress=not args.no_progress):
        print(p)
    _report_missing(sel, "peda plots")
    return 0


def add_cli(sub: argparse._SubParsersAction) -> None:
    t = sub.add_parser("tables", help="the paper's result tables (LaTeX, Markdown, CSV)",
                       description="Hypervolume, sparsity, share-of-B, IGD and maximum "
                                   "utility loss against B, (with wide/narrow) "
                                   "distribution-ablation and (with a method and its 1-dim "
                                   "RTG twin, e.g. morvs_p morvs_p_1d) 1-dim RTG tables from "
                                   "the evaluation results.")
    _selection_args(t, "results/tables")
    t.set_defaults(func=_cmd_tables)

    p = sub.add_parser("plots", help="Pareto and return-following figures (PNG and PDF)",
                       description="Per environment, quality and distribution: achieved "
                                   "returns over the behaviour front, and target vs achieved "
                                   "weighted return.")
    _selection_args(p, "results/plots")
    p.add_argument("--tolerance", type=float, default=0.05,
                   help="dominance tolerance of the colouring, fraction of the range (paper 3-8%%)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_cmd_plots)
