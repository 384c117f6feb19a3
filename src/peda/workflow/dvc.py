"""``dvc.yaml`` from the plan: the same jobs as the Snakefile, in DVC 3 ``matrix`` stages.

The matrices' axes and every value come from the config through ``vars:`` (``${envs}``,
``${datasets.n_traj}``, ...), each job runs the same short ``peda STAGE --config C ...``
command as Snakemake, and ``params:`` names the config keys a stage reads, so that
``dvc status`` / ``dvc params diff`` show a changed value and ``dvc repro`` reruns exactly
its dependents. The file changes only when the DAG's shape does (the configured methods,
the datasets made, which keys the config sets), never when a value does
(docs/workflow.md "DVC").
"""

from __future__ import annotations

from peda.workflow.commands import short_command
from peda.workflow.layout import DATASET_STATS, PLOTS, TABLES
from peda.workflow.plan import Plan

HEADER = ("# Generated from {config} by `peda dvc-yaml --config {config} --out dvc.yaml`.\n"
          "# Values live in the config (vars:); regenerate only when the DAG's shape changes\n"
          "# (methods, envs, qualities, dists, variants, the config keys set), which\n"
          "# `peda dvc-yaml --check` and tests/test_workflow.py check.\n")

#: A dataset name with the value of n_traj read from the config.
NAME = "${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}"


def _present(raw: dict, dotted: str) -> bool:
    for part in dotted.split("."):
        if not isinstance(raw, dict) or part not in raw:
            return False
        raw = raw[part]
    return True


def _raw_config(plan: Plan) -> dict:
    import yaml

    p = plan.root / plan.config_path
    if p.is_file():
        with open(p) as f:
            return yaml.safe_load(f) or {}
    return plan.config


def dvc_stages(plan: Plan) -> dict:
    """The DVC pipeline: one stage per Snakemake rule, the same short commands."""
    raw = _raw_config(plan)
    cfg_path = plan.config_path

    def params(*keys):
        # DVC refuses a key the file does not set; the schema's default applies then.
        present = [k for k in keys if _present(raw, k)]
        return [{cfg_path: present}] if present else []

    def stage(cmd, deps, matrix=None, params_=(), outs=()):
        st = {}
        if matrix:
            st["matrix"] = matrix
        st["cmd"] = cmd
        st["deps"] = list(deps)
        if params_:
            st["params"] = list(params_)
        if outs:
            st["outs"] = list(outs)
        return st

    d = plan.config["datasets"]
    train_axes = {"env": "${envs}", "quality": "${datasets.qualities}",
                  "dist": "${datasets.dists}"}
    collect_qualities = sorted({ds.quality for ds in plan.collect_datasets()},
                               key=["expert", "amateur"].index)
    collect_axes = dict(train_axes)
    if collect_qualities != list(d["qualities"]):
        collect_axes["quality"] = collect_qualities   # the RTG's expert data, too
    path = "data/d4morl/${item.env}/" + NAME + ".h5"
    beh = ["${behavior.dir}/${item.env}/ensemble.json", "${behavior.dir}/${item.env}/policies.npz"]
    stages = {}
    stages["collect"] = stage(
        short_command("collect", cfg_path, dataset=NAME),
        plan.sources("collect") + beh, collect_axes,
        params("behavior.dir", "datasets.seed", "datasets.batch_size"), [path])
    if d["variants"]:
        stages["variant"] = stage(
            short_command("variant", cfg_path, dataset=NAME + "_${item.kind}"),
            plan.sources("variant") + [path], {**collect_axes, "kind": "${datasets.variants}"},
            outs=["data/d4morl/${item.env}/" + NAME + "_${item.kind}.h5"])
    literal = {ds: ds.path.replace(f"_{ds.n_traj}_", "_${datasets.n_traj}_")
               for ds in plan.all_datasets()}
    stages["dataset_stats"] = stage(
        short_command("dataset-stats", cfg_path),
        plan.sources("dataset_stats") + list(literal.values()),
        params_=params("datasets.variants"), outs=[DATASET_STATS])
    rtg_src = path if plan.config["rtg"]["fit_on"] == "same" else \
        "data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}.h5"
    rtg = "results/rtg/" + NAME + ".json"
    stages["fit_rtg"] = stage(
        short_command("fit-rtg", cfg_path, dataset=NAME),
        plan.sources("fit_rtg") + [rtg_src], train_axes, params("rtg"), [rtg])
    for m in plan.method_names:
        models = f"results/models/{m}/{NAME}"
        stages[f"train_{m}"] = stage(
            short_command("train", cfg_path, method=m, dataset=NAME),
            plan.sources("train", m) + [path, rtg], train_axes,
            params("seeds", "train", "threads.train", "method_params.default",
                   f"method_params.{m}", "method_env_params.default",
                   f"method_env_params.{m}"),
            # persist: the trainer's checkpoint survives a killed run (train.resume)
            [{models: {"persist": True}}])
        stages[f"evaluate_{m}"] = stage(
            short_command("evaluate", cfg_path, method=m, dataset=NAME),
            plan.sources("evaluate", m) + [models], train_axes, params("seeds", "eval"),
            [f"results/eval/{m}/{NAME}"])
    behavior_eval = "results/eval/behavior/" + NAME
    stages["evaluate_behavior"] = stage(
        short_command("evaluate-behavior", cfg_path, dataset=NAME),
        plan.sources("evaluate_behavior") + beh + [path], train_axes,
        params("behavior.dir", "eval"), [behavior_eval + ".npz", behavior_eval + ".json"])

    def literal_name(ds):
        return ds.name.replace(f"_{ds.n_traj}_", "_${datasets.n_traj}_")

    evals = [f"results/eval/{m}/{literal_name(ds)}" for m, ds in plan.train_jobs()]
    behavior = [f"results/eval/behavior/{literal_name(ds)}" for ds in plan.train_datasets()]
    report = params("seeds", "datasets.n_traj")
    stages["tables"] = stage(short_command("tables", cfg_path),
                             plan.sources("tables") + evals + [b + ".json" for b in behavior],
                             params_=report, outs=[TABLES])
    stages["plots"] = stage(short_command("plots", cfg_path),
                            plan.sources("plots") + evals
                            + [b + x for b in behavior for x in (".json", ".npz")],
                            params_=report, outs=[PLOTS])
    return stages


class _Flow(dict):
    """A mapping written on one (wrapped) line, to keep the file short."""


def dvc_metrics(plan: Plan) -> list[str]:
    """Top-level ``metrics:``: the tables' means (``dvc metrics show`` / ``diff``). A file in
    the tables stage's output directory, which only a top-level entry may name."""
    from peda.report.tables import METRICS_JSON

    return [f"{TABLES}/{METRICS_JSON}"]


def dvc_plots(plan: Plan) -> list:
    """Top-level ``plots:`` (``dvc plots show`` / ``diff``): the figures the plots and dataset
    statistics stages draw, and per method a bar chart of its hypervolume as a share of B
    per environment, from the share tables' ``.csv``. Named by the report's own helpers, so
    the paths are the files the stages write."""
    from peda.report.dataset_stats import returns_figure_stem
    from peda.report.plots import figure_stems
    from peda.report.tables import (ENV_ROW_HEADER, csv_label_column, csv_mean_column,
                                    dataset_label, display_name, share_table_name)

    images = [f"{PLOTS}/{stem}.png" for ds in plan.train_datasets()
              for stem in figure_stems(ds.env, ds.quality, ds.dist)]
    envs = dict.fromkeys(ds.env for ds in plan.all_datasets())
    images += [f"{DATASET_STATS}/{returns_figure_stem(env)}.png" for env in envs]
    d = plan.config["datasets"]
    bars = []
    for q in d["qualities"]:
        for dist in d["dists"]:
            table = f"{TABLES}/{share_table_name(q, dist)}.csv"
            for m in plan.method_names:
                bars.append({f"hv_share_{q}_{dist}_{m}": _Flow({
                    "template": "bar_horizontal",
                    "title": f"{display_name(m)}: hypervolume, % of B, {dataset_label(q, dist)}",
                    "x": csv_mean_column(display_name(m)),
                    "y": {table: csv_label_column(ENV_ROW_HEADER)}, "x_label": "% of B"})})
    return images + bars


def dvc_yaml(plan: Plan) -> str:
    import yaml

    class _Dumper(yaml.SafeDumper):
        def ignore_aliases(self, data):
            return True   # every stage spelt out, no &id001 anchors

    _Dumper.add_representer(_Flow, lambda d, data: d.represent_mapping(
        "tag:yaml.org,2002:map", data, flow_style=True))

    # Lists of paths in flow style, wrapped: the file stays a few hundred lines.
    doc = {"vars": [plan.config_path], "stages": dvc_stages(plan),
           "metrics": dvc_metrics(plan), "plots": dvc_plots(plan)}
    text = yaml.dump(doc, Dumper=_Dumper,
                     sort_keys=False, width=96, default_flow_style=None)
    return HEADER.format(config=plan.config_path) + text
