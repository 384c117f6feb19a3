"""``dvc.yaml`` from the plan: the same jobs as the Snakefile, in DVC 3 ``matrix`` stages.

Two files, as the Snakefile has two targets: ``dvc.yaml`` holds the jobs of ``snakemake
all`` (a plain ``dvc repro`` runs the stages of ``./dvc.yaml``), and ``ablations/dvc.yaml``
those the ``ablations`` target adds (``dvc repro ablations/dvc.yaml``), whose stages run
from the repository root (``wdir: ..``) and depend on the main file's outputs.

The matrices' axes and every value come from the config through ``vars:`` (``${envs}``,
``${datasets.n_traj}``, ...), each job runs the same short ``peda STAGE --config C ...``
command as Snakemake, and ``params:`` names the config keys a stage reads, so that
``dvc status`` / ``dvc params diff`` show a changed value and ``dvc repro`` reruns exactly
its dependents. The file changes only when the DAG's shape does (the configured methods,
the datasets made, which keys the config sets), never when a value does
(docs/workflow.md "DVC").
"""

from __future__ import annotations

import peda.vocab as vocab
from peda.workflow import layout
from peda.workflow.commands import short_command
from peda.workflow.config import EXTENDS, ConfigError
from peda.workflow.layout import (CURVES, DATASET_STATS, FRONT, OOD, PLOTS, TABLES,
                                 ablation_dir)
from peda.workflow.plan import Plan
from peda.workflow.stages import STAGES

HEADER = ("# Generated from {config} by `peda dvc-yaml --config {config} --out dvc.yaml`.\n"
          "# Values live in the config (vars:); regenerate only when the DAG's shape changes\n"
          "# (methods, envs, qualities, dists, variants, the config keys set), which\n"
          "# `peda dvc-yaml --check` and tests/test_workflow.py check.\n")
ABLATIONS_HEADER = (
    "# The ablation tables' stages (`dvc repro ablations/dvc.yaml`), the jobs of\n"
    "# `snakemake ablations`; generated with ../dvc.yaml (same command, same rules).\n"
    "# Each stage runs from the repository root (wdir), as ../dvc.yaml's do.\n")
#: Where the ablation stages live, relative to the main ``dvc.yaml``'s directory: a file
#: of their own, so that a plain ``dvc repro`` (the stages of ``./dvc.yaml``) makes what
#: ``snakemake all`` makes, and the ablations are asked for, as in Snakemake.
ABLATIONS_DVC = "ablations/dvc.yaml"

OOD_HEADER = (
    "# The OOD stages (`dvc repro ood/dvc.yaml`), the jobs of `snakemake ood`: the config's\n"
    "# `ood:` methods on the shattered / trimmed variants; generated with ../dvc.yaml.\n"
    "# Each stage runs from the repository root (wdir), as ../dvc.yaml's do.\n")
#: Where the ``ood`` target's stages live (as :data:`ABLATIONS_DVC`).
OOD_DVC = "ood/dvc.yaml"

#: A dataset name with the value of n_traj read from the config.
NAME = "${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}"
#: The matrix item's dataset, regressor, behaviour-ensemble files and B's evaluation: the
#: paths both files' stages name.
DATASET = layout.DATASET.format(env="${item.env}", dataset=NAME)
RTG = layout.RTG.format(dataset=NAME)
BEHAVIOR = ["${behavior.dir}/${item.env}/ensemble.json",
            "${behavior.dir}/${item.env}/policies.npz"]
BEHAVIOR_EVAL = layout.BEHAVIOR_EVAL.format(dataset=NAME)


def _rtg_source(plan: Plan) -> str:
    """The dataset the item's regressor is fitted on (``rtg.fit_on``)."""
    return DATASET if plan.config["rtg"]["fit_on"] == "same" else \
        "data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}.h5"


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
            raw = yaml.safe_load(f) or {}
        if isinstance(raw, dict) and EXTENDS in raw:
            # DVC's `vars:` reads one file, and a key only the base sets is not in it.
            raise ConfigError(f"{plan.config_path} extends {raw[EXTENDS]!r}: DVC reads a "
                              f"config's values from one file (vars:), so generate dvc.yaml "
                              f"from a config that extends none")
        return raw
    return plan.config


def _stage_builders(plan: Plan, wdir: str | None = None):
    """``(stage, record)``: a stage's mapping, and the ``params:`` entry of a stage's
    record."""
    raw = _raw_config(plan)
    cfg_path = plan.config_path

    def params(*keys):
        # DVC refuses a key the file does not set; the schema's default applies then.
        present = [k for k in keys if _present(raw, k)]
        return [{cfg_path: present}] if present else []

    def record(name, *methods):
        """The config keys the stage's record (:mod:`peda.workflow.stages`) says its
        resolver reads as values."""
        return params(*STAGES[name].dvc_params(*methods))

    def stage(cmd, deps, matrix=None, params_=(), outs=()):
        st = {}
        if matrix:
            st["matrix"] = matrix
        if wdir:
            st["wdir"] = wdir
        st["cmd"] = cmd
        st["deps"] = list(deps)
        if params_:
            st["params"] = list(params_)
        if outs:
            st["outs"] = list(outs)
        return st

    return stage, record


def dvc_stages(plan: Plan) -> dict:
    """The main DVC pipeline: one stage per Snakemake rule of ``all``, the same short
    commands (the ablations': :func:`dvc_ablation_stages`)."""
    stage, record = _stage_builders(plan)
    cfg_path = plan.config_path
    d = plan.config["datasets"]
    train_axes = {"env": "${envs}", "quality": "${datasets.qualities}",
                  "dist": "${datasets.dists}"}
    collect_qualities = sorted({ds.quality for ds in plan.collect_datasets()},
                               key=vocab.QUALITIES.index)
    collect_axes = dict(train_axes)
    if collect_qualities != list(d["qualities"]):
        collect_axes["quality"] = collect_qualities   # the RTG's expert data, too
    path, beh = DATASET, BEHAVIOR
    stages = {}
    stages["collect"] = stage(
        short_command("collect", cfg_path, dataset=NAME),
        plan.sources("collect") + beh, collect_axes,
        record("collect"), [path])
    if d["variants"]:
        stages["variant"] = stage(
            short_command("variant", cfg_path, dataset=NAME + "_${item.kind}"),
            plan.sources("variant") + [path], {**collect_axes, "kind": "${datasets.variants}"},
            outs=["data/d4morl/${item.env}/" + NAME + "_${item.kind}.h5"])
    literal = {ds: literal_name(ds, ds.path)
               for ds in plan.all_datasets()}
    stages["dataset_stats"] = stage(
        short_command("dataset-stats", cfg_path),
        plan.sources("dataset_stats") + list(literal.values()),
        params_=record("dataset_stats"), outs=[DATASET_STATS])
    rtg_src, rtg = _rtg_source(plan), RTG
    stages["fit_rtg"] = stage(
        short_command("fit-rtg", cfg_path, dataset=NAME),
        plan.sources("fit_rtg") + [rtg_src], train_axes, record("fit_rtg"), [rtg])
    for m in plan.method_names:
        models = f"results/models/{m}/{NAME}"
        stages[f"train_{m}"] = stage(
            short_command("train", cfg_path, method=m, dataset=NAME),
            plan.sources("train", m) + [path, rtg], train_axes,
            record("train", m),
            # persist: the trainer's checkpoint survives a killed run (train.resume)
            [{models: {"persist": True}}])
        stages[f"evaluate_{m}"] = stage(
            short_command("evaluate", cfg_path, method=m, dataset=NAME),
            plan.sources("evaluate", m) + [models], train_axes, record("evaluate"),
            [f"results/eval/{m}/{NAME}"])
    behavior_eval = BEHAVIOR_EVAL
    stages["evaluate_behavior"] = stage(
        short_command("evaluate-behavior", cfg_path, dataset=NAME),
        plan.sources("evaluate_behavior") + beh + [path], train_axes,
        record("evaluate_behavior"), [behavior_eval + ".npz", behavior_eval + ".json"])

    evals = [f"results/eval/{m}/{literal_name(ds)}" for m, ds in plan.train_jobs()]
    behavior = [f"results/eval/behavior/{literal_name(ds)}" for ds in plan.train_datasets()]
    report = record("tables")
    stages["tables"] = stage(short_command("tables", cfg_path),
                             plan.sources("tables") + evals
                             + [b + x for b in behavior for x in (".json", ".npz")],
                             params_=report, outs=[TABLES])
    stages["plots"] = stage(short_command("plots", cfg_path),
                            plan.sources("plots") + evals
                            + [b + x for b in behavior for x in (".json", ".npz")],
                            params_=record("plots"), outs=[PLOTS])
    models = [f"results/models/{m}/{literal_name(ds)}" for m, ds in plan.train_jobs()]
    stages["curves"] = stage(short_command("curves", cfg_path), plan.sources("curves") + models,
                             params_=record("curves"), outs=[CURVES])
    for st in STAGES.values():
        if st.name not in OWN_BUILDERS:
            stages[st.name] = _generic_stage(plan, st, stage, record, train_axes)
    return stages


#: The stages with a builder of their own here (matrices, literal dependencies, the
#: ablations' and the ood target's files) or none in DVC (``train_behavior``, an explicit
#: Snakemake target, and ``export_minari``); any other registered stage gets
#: :func:`_generic_stage` in the main file.
OWN_BUILDERS = frozenset({"train_behavior", "collect", "variant", "export_minari",
                          "dataset_stats", "fit_rtg", "train", "evaluate", "evaluate_behavior",
                          "tables", "plots", "curves", "fit_front", "ood_evaluate",
                          "ood_evaluate_behavior", "ood_report"})


def _generic_stage(plan: Plan, st, stage, record, train_axes) -> dict:
    """A registered stage from its record alone: one job, or with a ``dataset`` wildcard one
    job per trained dataset (the train grid's matrix); its inputs and outputs are the
    record's patterns with the item's dataset."""
    if set(st.wildcards) - {"dataset"}:
        raise ValueError(f"stage {st.name}: DVC stages are generated for the wildcard "
                         f"dataset only (it has {', '.join(st.wildcards)})")
    per_dataset = "dataset" in st.wildcards
    fill = {"env": "${item.env}", "dataset": NAME} if per_dataset else {}
    return stage(short_command(st.command, plan.config_path,
                               **({"dataset": NAME} if per_dataset else {})),
                 plan.sources(st.name) + [p.format(**fill) for p in st.inputs],
                 train_axes if per_dataset else None, record(st.name),
                 [p.format(**fill) for p in st.outputs])


def dvc_ablation_stages(plan: Plan) -> dict:
    """The stages of :data:`ABLATIONS_DVC`: what the ``ablations`` target adds to the main
    grid, run from the repository root (empty when the config names no ablation)."""
    stage, record = _stage_builders(plan, wdir=_up(ABLATIONS_DVC))
    return _ablation_stages(plan, stage, record)


def _up(relpath: str) -> str:
    """The path from the directory of ``relpath`` back to where it is relative to."""
    return "/".join([".."] * (len(relpath.split("/")) - 1)) or "."


def literal_name(ds, text: str | None = None) -> str:
    """A dataset's name (or ``text`` naming it, e.g. its path) with its trajectory count as
    the DVC variable: a value, not the DAG's shape."""
    return (ds.name if text is None else text).replace(f"_{ds.n_traj}_", "_${datasets.n_traj}_")


class FlowList(list):
    """A list written on one (wrapped) line (the figures of ``plots:``)."""


class FlowMap(dict):
    """A mapping written on one (wrapped) line, like the lists of paths: the file stays
    short (ablation matrices of literal lists, plot definitions)."""


def _blocks(items, axes: int) -> list[list[list]]:
    """``items`` (tuples of ``axes`` values) as few-ish exact products, each one list of
    values per axis: merge along each axis in turn the items that agree on the others."""
    blocks = [[[v] for v in it] for it in dict.fromkeys(items)]
    for axis in range(axes):
        merged: dict = {}
        for b in blocks:
            key = tuple(tuple(v) for i, v in enumerate(b) if i != axis)
            merged.setdefault(key, [*b[:axis], [], *b[axis + 1:]])[axis].extend(b[axis])
        blocks = list(merged.values())
    return blocks


def _ablation_stages(plan: Plan, stage, record) -> dict:
    """The jobs the ablations add to the main grid (:meth:`Plan.extra_train_jobs`) as
    matrix stages over literal axes, ``ablation_{name}_{stage}[_{family}]`` after the first
    ablation that needs a job, and one ``ablation_{name}_tables`` stage per ablation
    (docs/workflow.md "Ablations")."""
    from peda.methods import get_method

    cfg_path = plan.config_path
    path, rtg, rtg_src, beh = DATASET, RTG, _rtg_source(plan), BEHAVIOR
    jobs = plan.extra_train_jobs()
    owner = {}                                    # dataset -> the first ablation needing it
    for (_, ds), ablation in jobs.items():
        owner.setdefault(ds, ablation)
        owner.setdefault(plan.rtg_source(ds).base, ablation)

    def matrices(stage_name, items, keys=("env", "quality", "dist")):
        """``{stage@ablation[_k]: matrix}``: each ablation's items as exact products."""
        groups: dict = {}
        for ablation, item in items:
            groups.setdefault(ablation, []).append(item)
        return {f"ablation_{a}_{stage_name}" + (f"_{k + 1}" if k else ""):
                FlowMap(zip(keys, b))
                for a, its in groups.items() for k, b in enumerate(_blocks(its, len(keys)))}

    def dataset_items(datasets):
        return [(owner[ds], (ds.env, ds.quality, ds.dist)) for ds in datasets]

    stages = {}
    for st, matrix in matrices("collect", dataset_items(plan.extra_collect_datasets())).items():
        stages[st] = stage(short_command("collect", cfg_path, dataset=NAME),
                           plan.sources("collect") + beh, matrix=matrix,
                           params_=record("collect"),
                           outs=[path])
    extra = dataset_items(plan.extra_train_datasets())
    for st, matrix in matrices("fit_rtg", extra).items():
        stages[st] = stage(short_command("fit-rtg", cfg_path, dataset=NAME),
                           plan.sources("fit_rtg") + [rtg_src], matrix=matrix,
                           params_=record("fit_rtg"), outs=[rtg])
    behavior_eval = BEHAVIOR_EVAL
    for st, matrix in matrices("evaluate_behavior", extra).items():
        stages[st] = stage(short_command("evaluate-behavior", cfg_path, dataset=NAME),
                           plan.sources("evaluate_behavior") + beh + [path], matrix=matrix,
                           params_=record("evaluate_behavior"), outs=[behavior_eval + ".npz",
                                                            behavior_eval + ".json"])
    # One stage per method family (the same code files) and block, with a method axis:
    # dvc.yaml stays short; its params are the entries of every method in the block.
    families: dict = {}
    for (m, ds), ablation in jobs.items():
        family = get_method(m).module.rsplit(".", 1)[1]
        families.setdefault(family, []).append((ablation, (m, ds.env, ds.quality, ds.dist)))
    models = "results/models/${item.method}/" + NAME
    keys = ("method", "env", "quality", "dist")
    for family, items in families.items():
        trains, evaluates = (matrices(f"{kind}_{family}", items, keys)
                             for kind in ("train", "evaluate"))
        for (train, matrix), evaluate in zip(trains.items(), evaluates):
            methods = matrix["method"]
            stages[train] = stage(
                short_command("train", cfg_path, method="${item.method}", dataset=NAME),
                plan.sources("train", methods[0]) + [path, rtg], matrix=matrix,
                params_=record("train", *methods),
                outs=[{models: {"persist": True}}])
            stages[evaluate] = stage(
                short_command("evaluate", cfg_path, method="${item.method}", dataset=NAME),
                plan.sources("evaluate", methods[0]) + [models], matrix=matrix,
                params_=record("evaluate"), outs=["results/eval/${item.method}/" + NAME])

    for ablation in plan.ablation_names:
        evals = [f"results/eval/{m}/{literal_name(ds)}" for m, ds in plan.ablation_runs(ablation)]
        behavior = [f"results/eval/behavior/{literal_name(ds)}{x}"
                    for ds in plan.ablation_datasets(ablation) for x in (".json", ".npz")]
        stages[f"ablation_{ablation}_tables"] = stage(
            short_command("tables", cfg_path, ablation=ablation),
            plan.sources("tables") + evals + behavior,
            params_=record("tables"), outs=[ablation_dir(ablation)])
    return stages


def dvc_ood_stages(plan: Plan) -> dict:
    """The stages of :data:`OOD_DVC`: what the ``ood`` target adds to the main grid and the
    ablations (:meth:`Plan.ood_train_jobs`; every run's and the complete datasets' behaviour
    evaluations on the target's lattice, :meth:`Plan.ood_protocol`), as matrix stages over
    literal axes with the variant as an axis, and the ``ood_report`` stage (empty without an
    ``ood:`` block)."""
    from peda.methods import get_method

    if plan.ood is None:
        return {}
    stage, record = _stage_builders(plan, wdir=_up(OOD_DVC))
    cfg_path = plan.config_path
    vname = NAME + "_${item.kind}"
    vpath = "data/d4morl/${item.env}/" + vname + ".h5"
    keys = ("env", "quality", "dist", "kind")

    def matrices(name, items, keys=keys):
        blocks = _blocks(items, len(keys))
        return {f"ood_{name}" + (f"_{k + 1}" if k else ""): FlowMap(zip(keys, b))
                for k, b in enumerate(blocks)}

    def item(ds):
        return (ds.env, ds.quality, ds.dist, ds.variant)

    stages = {}
    made = set(plan.variant_datasets())
    for st, matrix in matrices("variant", [item(ds) for ds in plan.ood_variant_datasets()
                                           if ds not in made]).items():
        stages[st] = stage(short_command("variant", cfg_path, dataset=vname),
                           plan.sources("variant") + [DATASET], matrix=matrix, outs=[vpath])
    trained = set(plan.train_datasets()) | set(plan.extra_train_datasets())
    new = [ds for ds in plan.ood_datasets() if ds not in trained]
    if any(not ds.variant for ds in new):
        raise ValueError("ood: names a complete dataset the main grid and the ablations do "
                         "not train on (an env or quality the config's grid lacks); DVC "
                         "stages for it are not generated: use `snakemake ood`")
    rtg_src = vpath if plan.config["rtg"]["fit_on"] == "same" else \
        "data/d4morl/${item.env}/${item.env}_${datasets.n_traj}_expert_${item.dist}_${item.kind}.h5"
    for st, matrix in matrices("fit_rtg", [item(ds) for ds in new]).items():
        stages[st] = stage(short_command("fit-rtg", cfg_path, dataset=vname),
                           plan.sources("fit_rtg") + [rtg_src], matrix=matrix,
                           params_=record("fit_rtg"), outs=["results/rtg/" + vname + ".json"])
    # One stage per method family and block, with a method axis; the complete datasets'
    # runs in stages of their own, without the kind axis. Training: the runs the main grid
    # and the ablations lack; evaluation on the target's lattice: every run.
    def by_family(jobs):
        families: dict = {}
        for m, ds in jobs:
            family = get_method(m).module.rsplit(".", 1)[1] + ("" if ds.variant else "_complete")
            families.setdefault(family, []).append((m, *item(ds)) if ds.variant else
                                                   (m, ds.env, ds.quality, ds.dist))
        return families

    def family_axes(family):
        complete = family.endswith("_complete")
        name, path = (NAME, DATASET) if complete else (vname, vpath)
        return name, path, ("method", *keys[:3]) if complete else ("method", *keys)

    for family, items in by_family(plan.ood_train_jobs()).items():
        name, path, mkeys = family_axes(family)
        models = "results/models/${item.method}/" + name
        for train, matrix in matrices(f"train_{family}", items, mkeys).items():
            methods = matrix["method"]
            stages[train] = stage(
                short_command("train", cfg_path, method="${item.method}", dataset=name),
                plan.sources("train", methods[0]) + [path, "results/rtg/" + name + ".json"],
                matrix=matrix,
                params_=record("train", *methods),
                outs=[{models: {"persist": True}}])
    for family, items in by_family(plan.ood_runs()).items():
        name, path, mkeys = family_axes(family)
        models = "results/models/${item.method}/" + name
        for evaluate, matrix in matrices(f"evaluate_{family}", items, mkeys).items():
            stages[evaluate] = stage(
                short_command("ood-evaluate", cfg_path, method="${item.method}", dataset=name),
                plan.sources("ood_evaluate", matrix["method"][0]) + [models], matrix=matrix,
                params_=record("ood_evaluate"),
                outs=[layout.OOD_EVAL_DIR + "/${item.method}/" + name])
    behavior_eval = layout.OOD_BEHAVIOR_EVAL.format(dataset=NAME)
    for st, matrix in matrices("evaluate_behavior",
                               [item(ds)[:3] for ds in plan.ood_front_datasets()],
                               keys[:3]).items():
        stages[st] = stage(short_command("ood-evaluate-behavior", cfg_path, dataset=NAME),
                           plan.sources("ood_evaluate_behavior") + BEHAVIOR + [DATASET],
                           matrix=matrix, params_=record("ood_evaluate_behavior"),
                           outs=[behavior_eval + ".npz", behavior_eval + ".json"])
    # The front approximators of the complete datasets (RD's target), one matrix over them.
    for st, matrix in matrices("fit_front", [item(ds)[:3] for ds in plan.ood_front_datasets()],
                               keys[:3]).items():
        stages[st] = stage(short_command("fit-front", cfg_path, dataset=NAME),
                           plan.sources("fit_front") + [DATASET], matrix=matrix,
                           params_=record("fit_front"),
                           outs=[FRONT.format(dataset=NAME)])
    fronts = [literal_name(ds, FRONT.format(dataset=ds.name)) for ds in plan.ood_front_datasets()]
    evals = [f"{layout.OOD_EVAL_DIR}/{m}/{literal_name(ds)}" for m, ds in plan.ood_runs()]
    behavior = [literal_name(ds, layout.ood_behavior_eval_stem(ds)) + x
                for ds in plan.ood_front_datasets() for x in (".json", ".npz")]
    variants = [literal_name(ds, ds.path) for ds in plan.ood_datasets() if ds.variant]
    stages["ood_report"] = stage(short_command("ood-report", cfg_path),
                                 plan.sources("ood_report") + fronts + evals + behavior
                                 + variants,
                                 params_=record("ood_report"), outs=[OOD])
    return stages


def dvc_ood_yaml(plan: Plan) -> str | None:
    """The text of :data:`OOD_DVC`, or None when the config has no ``ood:`` block."""
    stages = dvc_ood_stages(plan)
    if not stages:
        return None
    cfg = plan.config_path
    vars_path = cfg if cfg.startswith("/") else f"{_up(OOD_DVC)}/{cfg}"
    return OOD_HEADER + _dump({"vars": [vars_path], "stages": stages})


def dvc_metrics(plan: Plan) -> list[str]:
    """Top-level ``metrics:``: the tables' means (``dvc metrics show`` / ``diff``). A file in
    the tables stage's output directory, which only a top-level entry may name."""
    from peda.report.tables import METRICS_JSON

    return [f"{TABLES}/{METRICS_JSON}"]


def dvc_plots(plan: Plan) -> list:
    """Top-level ``plots:`` (``dvc plots show`` / ``diff``): the figures the plots and dataset
    statistics stages draw, per method a bar chart of its hypervolume as a share of B
    per environment, from the share tables' ``.csv``, and every run's training loss and
    learning rate over the steps (:mod:`peda.report.curves`: one directory per series).
    Named by the report's own helpers, so the paths are the files the stages write.
    """
    from peda.report.curves import SERIES, STEP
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
                bars.append({f"hv_share_{q}_{dist}_{m}": FlowMap({
                    "template": "bar_horizontal",
                    "title": f"{display_name(m)}: hypervolume, % of B, {dataset_label(q, dist)}",
                    "x": csv_mean_column(display_name(m)),
                    "y": {table: csv_label_column(ENV_ROW_HEADER)}, "x_label": "% of B"})})
    # Every run's loss and learning rate: each CSV under these directories is one plot.
    curves = [{f"{CURVES}/{y}": FlowMap({"x": STEP, "y": y, "x_label": "step", "y_label": y})}
              for y in SERIES]
    return FlowList(images + bars + curves)


def dvc_yaml(plan: Plan) -> str:
    """The text of the main ``dvc.yaml``."""
    doc = {"vars": [plan.config_path], "stages": dvc_stages(plan),
           "metrics": dvc_metrics(plan), "plots": dvc_plots(plan)}
    return HEADER.format(config=plan.config_path) + _dump(doc)


def dvc_ablations_yaml(plan: Plan) -> str | None:
    """The text of :data:`ABLATIONS_DVC`, or None when the config names no ablation. Its
    ``vars:`` path is relative to its own directory (DVC reads it from there)."""
    stages = dvc_ablation_stages(plan)
    if not stages:
        return None
    cfg = plan.config_path
    vars_path = cfg if cfg.startswith("/") else f"{_up(ABLATIONS_DVC)}/{cfg}"
    return ABLATIONS_HEADER + _dump({"vars": [vars_path], "stages": stages})


def _dump(doc: dict) -> str:
    import yaml

    class _Dumper(yaml.SafeDumper):
        def ignore_aliases(self, data):
            return True   # every stage spelt out, no &id001 anchors

    _Dumper.add_representer(FlowMap, lambda d, data: d.represent_mapping(
        "tag:yaml.org,2002:map", data, flow_style=True))
    _Dumper.add_representer(FlowList, lambda d, data: d.represent_sequence(
        "tag:yaml.org,2002:seq", data, flow_style=True))

    # Lists of paths in flow style, wrapped: the file stays a few hundred lines.
    return yaml.dump(doc, Dumper=_Dumper, sort_keys=False, width=110, default_flow_style=None)
