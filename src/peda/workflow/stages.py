"""Every stage of the DAG, declared once (docs/architecture.md "Adding a stage").

A :class:`Stage` says what the Snakemake rules, the DVC generator and the short
``peda STAGE --config C ...`` form each need to know about a stage: its command, the
selection flags its jobs are told apart by, its outputs (from :mod:`peda.workflow.layout`),
the ``src/peda`` files whose edits rerun it, the config keys its resolver reads and how it
resolves one job's typed arguments from the config. :mod:`peda.workflow.commands` builds the
short form from :data:`STAGES` (it calls the stage with those arguments),
:mod:`peda.workflow.plan` the code dependencies, :mod:`peda.workflow.dvc` each stage's
``params:``, and ``workflow/rules/stages.smk`` the Snakemake rules (from its
:class:`Rule` records); :func:`flags` writes the arguments as the stage's full flags where a
string is wanted (Snakemake's ``params``).

The config keys come in two kinds, and together they are exactly what the resolver reads
(``tests/test_stages.py`` resolves every stage against a config that records each key read:
every key read is declared, every DVC param is read):

* ``params``: the keys DVC tracks as the stage's ``params:`` (a value edit reruns the stage);
  ``{method}`` stands for the job's method;
* ``shape``: the keys that decide which jobs exist (envs, methods, qualities, ...), which
  DVC sees through the stage's matrix and dependencies rather than as values; a job may
  read some of them only (the main tables read the grid's, an ablation's tables its entry).
"""

from __future__ import annotations

import shlex
from collections.abc import Mapping
import dataclasses
from dataclasses import dataclass, field
from typing import Callable

import peda.vocab as vocab
from peda.minari_export import NAMESPACE as MINARI_NAMESPACE
from peda.workflow import layout
from peda.workflow.config import ConfigError, hyperparameter_layers, resolve_layers


@dataclass(frozen=True)
class Rule:
    """How Snakemake runs a stage's jobs: ``workflow/rules/stages.smk`` makes one rule of
    each, with the stage's code files as inputs, its resolved flags as ``params``, a log and
    a benchmark, and ``peda COMMAND --config C`` plus the selection flags as the command.
    In a method stage's rule ``{method}`` in :attr:`name` and :attr:`log` stands for each
    method (one rule per method), and the callables get the method. Its threads and
    resources are the stage's entries of the config's ``threads:`` and ``resources:``."""

    name: str
    #: Shown by ``snakemake --list-rules`` and in the report.
    doc: str = ""
    #: The log's name under ``logs/`` (``.log``) and ``logs/benchmarks/`` (``.tsv``); empty:
    #: ``NAME/{wildcard}_...`` (:meth:`Stage.snakemake_rules`).
    log: str = ""
    #: Output patterns; ``(plan, method) -> patterns`` where the config decides them; empty:
    #: the stage's :attr:`Stage.outputs`.
    outputs: tuple | Callable = ()
    #: ``(plan, method) -> {name: pattern, paths, or (wildcards dict) -> paths}``; ``None``:
    #: the stage's :attr:`Stage.inputs`.
    inputs: Callable | None = None
    #: Selection flag -> how a job's wildcards give it: a pattern over them (written into
    #: the command as wildcards), or ``(plan, wildcards dict) -> value`` (then a ``params``
    #: entry, which Snakemake records). ``None``: each of the stage's selection flags that
    #: is a wildcard of the outputs, as itself.
    selection: Mapping | None = None
    #: The output is one directory; with ``report`` (``report()``'s arguments, ``caption``
    #: by the name of its file in ``workflow/report/``) it goes into the HTML report.
    directory: bool = False
    report: Mapping | None = None
    wildcard_constraints: Mapping = field(default_factory=dict)
    #: Light enough to run where Snakemake runs, also under a cluster profile.
    local: bool = False


@dataclass(frozen=True)
class Stage:
    """One stage: what its jobs run, read and write."""

    #: The rule and DVC stage name (``fit_rtg``); the command is :attr:`command`.
    name: str
    #: The selection flags of ``peda COMMAND --config C``: ``dataset``, ``method``, ``env``,
    #: ``seeds`` or ``ablation``.
    wildcards: tuple[str, ...]
    #: ``(plan, selection) -> keyword arguments of resolve``: the selection checked against
    #: the config (a dataset the config does not make is one line naming it).
    select: Callable
    #: ``(plan, **typed) -> dict``: the keyword arguments of the stage's command for those
    #: selections, by the ``dest`` of its parser's flags and typed as its parser types them,
    #: in command-line order (:func:`flags` writes them as a command line).
    resolve: Callable
    #: The ``src/peda`` files (globs allowed) whose code decides the stage's artifacts.
    sources: tuple[str, ...]
    params: tuple[str, ...] = ()
    shape: tuple[str, ...] = ()
    #: The output patterns (wildcards ``{env}``, ``{dataset}``, ...), from the layout; the
    #: train and evaluate stages' files per seed come from :meth:`Plan.model_files` and
    #: :meth:`Plan.eval_files`.
    outputs: tuple[str, ...] = ()
    #: Input patterns besides the code (the outputs' wildcards, and ``{env}`` ``{n_traj}``
    #: ``{quality}`` ``{dist}`` of a ``{dataset}`` wildcard: :func:`input_fields`). The
    #: built-in stages' inputs depend on the config (the RTG's source dataset, the
    #: behaviour directory) and come from their :attr:`rules`; a stage with fixed patterns
    #: lists them here.
    inputs: tuple[str, ...] = ()
    #: True for a stage that trains or evaluates a method: its jobs also depend on the
    #: method's modules, and only it needs the method checks of the config.
    method: bool = False
    #: Its Snakemake rules; empty: one rule named after the stage, its log
    #: ``NAME/{wildcard}_...`` (:meth:`snakemake_rules`).
    rules: tuple[Rule, ...] = ()
    #: The ``peda`` subcommand its short form calls, where that is another stage's (the
    #: ``ood`` target's evaluations run ``peda evaluate`` under a protocol of their own);
    #: empty: :attr:`command`.
    cli: str = ""

    @property
    def command(self) -> str:
        return self.name.replace("_", "-")

    @property
    def cli_command(self) -> str:
        """The ``peda`` subcommand whose parser and function run the stage's jobs."""
        return self.cli or self.command

    def snakemake_rules(self) -> tuple[Rule, ...]:
        """:attr:`rules`, each with its log name (a rule that gives none logs as
        ``NAME/{wildcard}_...``), or the one rule a stage without any gets."""
        names = [w for w in self.wildcards if any(f"{{{w}}}" in o for o in self.outputs)]
        default = self.name + "/" + ("_".join(f"{{{w}}}" for w in names) or self.name)
        rules = self.rules or (Rule(self.name),)
        return tuple(r if r.log else dataclasses.replace(r, log=default) for r in rules)

    def dvc_params(self, *methods: str) -> list[str]:
        """The config keys of the stage's DVC ``params:`` for jobs of ``methods``: ``{method}``
        stands for each method, or for a 1-dim RTG twin the vector-RTG method whose values
        it trains with (:func:`peda.workflow.config.hyperparameter_layers`)."""
        from peda.workflow.config import vector_rtg_base

        out: dict = {}
        for method in methods or (None,):
            names = [vector_rtg_base(method) or method] if method else []
            for p in self.params:
                for key in ([p.format(method=m) for m in names] if "{method}" in p else [p]):
                    out.setdefault(key, None)
        return list(out)


def input_fields(wildcards: Mapping) -> dict:
    """A job's wildcards, with the parts of its ``dataset`` name (env, n_traj, quality,
    dist, variant) where it has one: what an input pattern of :attr:`Stage.inputs` may use."""
    out = dict(wildcards)
    if "dataset" in out:
        ds = layout.DatasetId.parse(out["dataset"])
        for k in ("env", "n_traj", "quality", "dist", "variant"):
            out.setdefault(k, getattr(ds, k))
    return out


#: The arguments whose flag is not ``--`` followed by their name with ``-`` for ``_``.
OPTIONS = {"overrides": "--set"}


def _word(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if v is None:
        return "none"
    return str(v)


def flags(args: Mapping) -> str:
    """A stage's typed arguments (:attr:`Stage.resolve`) as its full flags, the one place a
    job's command line is written: ``True`` is the bare flag, ``None`` and ``False`` leave
    it out (the command's default), a list is the flag's values, a mapping one
    ``--set KEY=VALUE`` per item."""
    out = []
    for dest, v in args.items():
        if v is None or v is False:
            continue
        opt = OPTIONS.get(dest, "--" + dest.replace("_", "-"))
        if v is True:
            out.append(opt)
        elif isinstance(v, Mapping):
            out += [f"{opt} {shlex.quote(f'{k}={_word(x)}')}" for k, x in v.items()]
        elif isinstance(v, (list, tuple)):
            out.append(" ".join([opt, *(shlex.quote(str(x)) for x in v)]))
        else:
            out.append(f"{opt} {shlex.quote(str(v))}")
    return " ".join(out)


def _dataset(kinds):
    return lambda plan, sel: {"ds": plan.dataset(sel["dataset"], kinds)}


def _method_dataset(plan, sel):

    method = sel["method"]
    if method not in plan.all_method_names:
        raise ConfigError(f"method {method} is not in the methods of {plan.config_path}")
    return {"method": method, "ds": plan.dataset(sel["dataset"], ("train",)),
            "seeds": sel.get("seeds")}


def _ablation(plan, sel):
    if sel.get("ablation") is not None:
        plan.ablation(sel["ablation"])    # one line naming it, if the config has none such
    return {"ablation": sel.get("ablation")}


def _env(plan, sel):
    from peda.envs import ENV_IDS

    # Not only the configured envs: a retraining may start from another env's policies.
    if sel["env"] not in ENV_IDS:
        raise ConfigError(f"unknown env {sel['env']} (known: {', '.join(ENV_IDS)})")
    return {"env": sel["env"]}


def _none(plan, sel):
    return {}


_COLLECTED = layout.DATASET.format(env="{env}", dataset="{env}_{n_traj}_{quality}_{dist}")
_REPORT_SELECTION = ("envs", "methods", "datasets.qualities", "datasets.dists")

#: The config entries of a training job's hyperparameters (``{method}``'s, over its dataclass).
METHOD_PARAMS = ("method_params.{method}", "method_env_params.{method}")

#: ``{quality}-{dist}[-{variant}]-{n_traj}traj``, the last part of a Minari id
#: (peda.minari_export.minari_id).
MINARI_NAME_PATTERN = (f"(?:{vocab.QUALITY_PATTERN})-(?:{vocab.DIST_PATTERN})"
                       f"(?:-(?:{vocab.VARIANT_PATTERN}))?-\\d+traj")


# What the rules read besides the code, from a job's wildcards (a dict) and the config.

def _parse(wc):
    return layout.DatasetId.parse(wc["dataset"])


def _collected_name(plan, wc):
    # Through DatasetId, so that the name is the one the config makes (n_traj as a number).
    return layout.DatasetId(wc["env"], int(wc["n_traj"]), wc["quality"], wc["dist"]).name


def minari_source(plan, wc):
    """The configured dataset (collected or a variant) that the Minari directory of these
    wildcards is exported from."""
    return plan.minari_datasets[f"{layout.MINARI_ROOT}/{MINARI_NAMESPACE}/{wc['env']}/"
                                f"{wc['minari_name']}-v0"]


def _retrained(plan, method=None):
    out = plan.config["behavior"]["retrain"]["out"]
    return [f"{out}/{{env}}/ensemble.json", f"{out}/{{env}}/policies.npz"]


def _report(caption, category, *patterns, **more):
    return {"caption": caption, "category": category, "patterns": list(patterns), **more}


# --- each stage's resolver, in the DAG's order: the keyword arguments of one job's stage
# function, by the stage parser's ``dest`` names and typed as that parser would type them,
# in command-line order. The short form calls the stage with them, and :func:`flags`
# writes them as the full flags (Snakemake's ``params``).

def train_behavior_args(plan, env: str) -> dict:
    r = plan.config["behavior"].get("retrain", {})
    args = {"env": env}
    for key in ("steps_per_weight", "round_steps", "snapshot_every", "seed"):
        if r.get(key) is not None:
            args[key] = r[key]
    return {**args, "work_dir": str(r.get("work_dir", "data/behavior_train")),
            "out": str(r.get("out", "data/behavior_retrained")), "no_progress": True}


def collect_args(plan, ds: layout.DatasetId) -> dict:
    d = plan.config["datasets"]
    return {"env": ds.env, "quality": ds.quality, "dist": ds.dist, "n_traj": ds.n_traj,
            "seed": d["seed"], "batch_size": d["batch_size"],
            "behavior_dir": str(plan.config["behavior"]["dir"]), "out": ds.path,
            "no_progress": True}


def variant_args(plan, ds: layout.DatasetId) -> dict:
    return {"kind": ds.variant, "dataset": ds.base.path, "out": ds.path}


def export_minari_args(plan, ds: layout.DatasetId) -> dict:
    return {"dataset": ds.path, "out": layout.MINARI_ROOT}


def dataset_stats_args(plan) -> dict:
    return {"datasets": [ds.path for ds in plan.all_datasets()],
            "out_dir": layout.DATASET_STATS, "plots_dir": layout.DATASET_STATS}


def fit_rtg_args(plan, ds: layout.DatasetId) -> dict:
    bf = plan.config["rtg"]["best_fraction"]
    return {"dataset": plan.rtg_source(ds).path, "out": plan.rtg_path(ds),
            "best_fraction": float(bf) if bf is not None else None}


def set_params(plan, method: str, env: str, quality: str | None = None) -> dict:
    """The config's hyperparameters of one training job (``--set``, over the method's
    config dataclass): ``method_params.M`` < ``method_env_params.M.ENV`` < that entry's
    map for the quality (:func:`peda.workflow.config.hyperparameter_layers`)."""
    return resolve_layers(hyperparameter_layers(plan.config, method, env, quality))


def train_args(plan, method: str, ds: layout.DatasetId, seeds=None) -> dict:
    t = plan.config["train"]
    seeds = list(seeds) if seeds is not None else plan.seeds
    # Without resume a rerun always trains afresh: the trainer's checkpoint of a finished
    # run would otherwise be taken as the result of changed code (docs/workflow.md).
    # ``overrides``: the typed values (``--set KEY=VALUE`` on the full command line).
    return {"method": method, "dataset": ds.path, "rtg": plan.rtg_path(ds), "seeds": seeds,
            "out": plan.model_dir(method, ds, "{seed}"),
            "overrides": set_params(plan, method, ds.env, ds.quality),
            "device": t["device"], "threads": plan.threads("train"),
            "no_resume": not t["resume"], "no_progress": True,
            "tensorboard": t["tensorboard"]}


def divisions(plan, env: str, eval_cfg: dict | None = None) -> int:
    """The lattice step 1/N of ``env``'s evaluations under ``eval_cfg`` (default the main
    grid's ``eval``; ``peda.evaluate.config_divisions``)."""
    from peda.evaluate import config_divisions

    return config_divisions(plan.config["eval"] if eval_cfg is None else eval_cfg, env)


def _protocol(plan, env: str, eval_cfg: dict | None = None) -> dict:
    e = plan.config["eval"] if eval_cfg is None else eval_cfg
    return {"divisions": divisions(plan, env, e), "episodes": e["episodes"],
            "aggregate": e["aggregate"], "seed": e["seed"], "no_progress": True}


def evaluate_precision(plan, method: str) -> str | None:
    """``peda evaluate --precision`` for ``method``, or None (as trained): the config's
    ``eval.bf16_inference`` (true -> bf16, "auto" -> bf16 where the hardware has it)
    reaches the methods registered with ``bf16_inference`` only."""
    from peda.methods import get_method

    setting = plan.config["eval"].get("bf16_inference", False)
    if not (setting and get_method(method).bf16_inference):
        return None
    return "auto" if setting == "auto" else "bf16"


def evaluate_args(plan, method: str, ds: layout.DatasetId, seeds=None) -> dict:
    seeds = list(seeds) if seeds is not None else plan.seeds
    # precision None: the command's default (as trained), left off the command line
    return {"policy": [plan.model_dir(method, ds, "{seed}")], "seeds": seeds,
            "out": [plan.eval_stem(method, ds, "{seed}") + ".json"],
            **_protocol(plan, ds.env), "precision": evaluate_precision(plan, method)}


def evaluate_behavior_args(plan, ds: layout.DatasetId) -> dict:
    return {"env": ds.env, "quality": ds.quality, "dataset": ds.path,
            "behavior_dir": str(plan.config["behavior"]["dir"]),
            "out": plan.behavior_eval_stem(ds) + ".json", **_protocol(plan, ds.env)}


def _ood_method_dataset(plan, sel):
    o = plan.ood
    if o is None:
        raise ConfigError(f"{plan.config_path} has no ood: block")
    if sel["method"] not in o["methods"]:
        raise ConfigError(f"method {sel['method']} is not in the ood: methods of "
                          f"{plan.config_path}")
    return {"method": sel["method"], "ds": plan.dataset(sel["dataset"], ("ood",)),
            "seeds": sel.get("seeds")}


def ood_evaluate_args(plan, method: str, ds: layout.DatasetId, seeds=None) -> dict:
    """``peda evaluate`` of one ``ood`` run on the target's lattice (:meth:`Plan.ood_protocol`)
    into :data:`layout.OOD_EVAL`; the model is the one ``train`` wrote."""
    seeds = list(seeds) if seeds is not None else plan.seeds
    return {"policy": [plan.model_dir(method, ds, "{seed}")], "seeds": seeds,
            "out": [layout.ood_eval_stem(method, ds, "{seed}") + ".json"],
            **_protocol(plan, ds.env, plan.ood_protocol),
            "precision": evaluate_precision(plan, method)}


def ood_evaluate_behavior_args(plan, ds: layout.DatasetId) -> dict:
    """``peda evaluate-behavior`` of a complete dataset on the ``ood`` target's lattice (the
    behaviour deviation's reference) into :data:`layout.OOD_BEHAVIOR_EVAL`."""
    return {"env": ds.env, "quality": ds.quality, "dataset": ds.path,
            "behavior_dir": str(plan.config["behavior"]["dir"]),
            "out": layout.ood_behavior_eval_stem(ds) + ".json",
            **_protocol(plan, ds.env, plan.ood_protocol)}


def _selection(plan, ablation: str | None = None) -> dict:
    d = plan.config["datasets"]
    s = plan.ablation(ablation) if ablation else {
        "envs": plan.envs, "methods": plan.method_names, "qualities": d["qualities"],
        "dists": d["dists"]}
    return {"envs": list(s["envs"]), "methods": list(s["methods"]),
            "qualities": list(s["qualities"]), "dists": list(s["dists"]),
            "n_traj": d["n_traj"], "seeds": plan.seeds}


def tables_args(plan, ablation: str | None = None) -> dict:
    """The main tables, or with ``ablation`` that ablation's (``results/ablations/NAME``)."""
    out = layout.ablation_dir(ablation) if ablation else layout.TABLES
    return {"eval_dir": "results/eval", "out_dir": out, **_selection(plan, ablation)}


def plots_args(plan) -> dict:
    return {"eval_dir": "results/eval", "out_dir": layout.PLOTS, **_selection(plan)}


def curves_args(plan) -> dict:
    return {"models_dir": "results/models", "out_dir": layout.CURVES, **_selection(plan)}


def fit_front_args(plan, ds: layout.DatasetId) -> dict:
    from peda.front import FrontConfig

    front = (plan.config.get("ood") or {}).get("front") or {}
    return {"dataset": ds.path, "out": layout.front_path(ds),
            "steps": front.get("steps", FrontConfig.steps),
            "threads": plan.threads("fit_front")}


def ood_report_args(plan) -> dict:
    o, d = plan.ood, plan.config["datasets"]
    if o is None:
        raise ConfigError(f"{plan.config_path} has no ood: block")
    return {"eval_dir": layout.OOD_EVAL_DIR, "front_dir": layout.FRONT_DIR, "out_dir": layout.OOD,
            "envs": list(o["envs"]),
            "methods": list(o["methods"]), "qualities": list(o["qualities"]),
            "variants": list(o["variants"]), "n_traj": d["n_traj"], "seeds": plan.seeds}


#: The environments' code: the package and one module per environment (peda.envs.registry).
_ENV_SOURCES = ("envs/*.py", "envs/d4morl/*.py")

_EVALUATE_SOURCES = ("evaluate.py", "results.py", "metrics.py", "preferences.py", "rtg.py",
                     *_ENV_SOURCES, "vocab.py", "methods/__init__.py", "methods/artifact.py")
_EVALUATE_BEHAVIOR_SOURCES = ("evaluate.py", "results.py", "behavior/policy.py", "metrics.py",
                              "preferences.py", "datasets.py", "behavior/ensemble.py",
                              *_ENV_SOURCES, "vocab.py")


def _behavior_inputs(p) -> dict:
    """What an evaluation of the behaviour ensemble on a dataset reads: the environment's
    ensemble and the dataset (its action rule)."""
    return {"ensemble": lambda wc: p.behavior_files(_parse(wc).env),
            "dataset": lambda wc: _parse(wc).path}


def _policy_files(p, m) -> list[str]:
    """The trained policy's files an evaluation reads (its training log is not one)."""
    return [f for f in p.model_files(m, "{dataset}") if not f.endswith("train_log.csv")]

_STAGE_LIST = [
    Stage("train_behavior", ("env",), _env, train_behavior_args,
          ("behavior/train.py", "behavior/settings.py", "behavior/vecenv.py",
           "behavior/ensemble.py", "behavior/cli.py", *_ENV_SOURCES, "preferences.py",
           "metrics.py", "vocab.py"),
          params=("behavior.retrain",),
          # The `train_behavior` target asks for every configured env's (workflow/rules/targets.smk).
          rules=(Rule("train_behavior_env",
                      "PGMORL-style PPO ensemble of one environment (resumes from "
                      "behavior.retrain.work_dir).",
                      log="train_behavior/{env}", outputs=_retrained,
                      # Hopper-3obj starts from the trained MO-Hopper-v2 policies (init_from).
                      inputs=lambda p, m: {"sources": lambda wc: p.train_behavior_sources(
                          wc["env"])}),)),
    Stage("collect", ("dataset",), _dataset(("collect",)), collect_args,
          ("collect.py", "datasets.py", "preferences.py", "behavior/ensemble.py",
           "behavior/policy.py", *_ENV_SOURCES, "vocab.py"),
          params=("behavior.dir", "datasets.seed", "datasets.batch_size"),
          outputs=(_COLLECTED,),
          rules=(Rule("collect", "One dataset: n_traj preferences drawn from the dist, each "
                      "rolled out with its policy.",
                      log="collect/{env}_{n_traj}_{quality}_{dist}",
                      inputs=lambda p, m: {"ensemble": lambda wc: p.behavior_files(wc["env"])},
                      selection={"dataset": _collected_name}),)),
    Stage("variant", ("dataset",), _dataset(("variant",)), variant_args,
          ("variants.py", "datasets.py", "vocab.py"),
          outputs=(layout.DATASET.format(env="{env}", dataset="{base}_{kind}"),),
          rules=(Rule("variant", "Shattered (three 10 % holes) or trimmed (15 % cut at each "
                      "end) copy of a dataset.",
                      log="variant/{env}/{base}_{kind}",
                      inputs=lambda p, m: {"dataset": lambda wc: layout.DatasetId.parse(
                          wc["base"]).path},
                      selection={"dataset": "{base}_{kind}"},
                      wildcard_constraints={"base": vocab.BASE_DATASET_PATTERN}),)),
    Stage("export_minari", ("dataset",), _dataset(("collect", "variant")),
          export_minari_args,
          # the card's share of B: the ensemble, its hypervolume, the paper's B
          ("minari_export.py", "datasets.py", *_ENV_SOURCES, "vocab.py", "behavior/ensemble.py",
           "metrics.py", "anchors.py"),
          outputs=(f"{layout.MINARI_ROOT}/{MINARI_NAMESPACE}/{{env}}/{{minari_name}}-v0",),
          rules=(Rule("export_minari", "One dataset as the Minari dataset "
                      f"{MINARI_NAMESPACE}/{{env}}/{{quality}}-{{dist}}[-{{variant}}]-"
                      "{n_traj}traj-v0.",
                      log="export_minari/{env}/{minari_name}", directory=True,
                      inputs=lambda p, m: {"dataset": lambda wc: minari_source(p, wc).path},
                      selection={"dataset": lambda p, wc: minari_source(p, wc).name},
                      wildcard_constraints={"minari_name": MINARI_NAME_PATTERN}),)),
    # Its datasets are literal dependencies: the shape of the grid decides them.
    Stage("dataset_stats", (), _none, dataset_stats_args,
          ("report/dataset_stats.py", "datasets.py", *_ENV_SOURCES, "vocab.py"),
          params=("datasets.variants",),
          shape=("envs", "datasets.qualities", "datasets.dists", "datasets.n_traj",
                 "rtg.fit_on"),
          outputs=(layout.DATASET_STATS,),
          rules=(Rule("dataset_stats", "Dataset table (md/tex/csv) and expert-vs-amateur "
                      "return scatter plots per env.", log="report/dataset_stats",
                      inputs=lambda p, m: {"datasets": [ds.path for ds in p.all_datasets()]},
                      directory=True, local=True,
                      report=_report("dataset_stats", "Datasets", "{name}.csv",
                                     "{name}.png")),)),
    Stage("fit_rtg", ("dataset",), _dataset(("train",)), fit_rtg_args,
          ("rtg.py", "datasets.py", "vocab.py"),
          params=("rtg",), outputs=(layout.RTG,),
          rules=(Rule("fit_rtg", "Fitted on the expert dataset of the same env and dist for "
                      "every quality (the paper), or on the dataset itself with rtg.fit_on: "
                      "same.", log="fit_rtg/{dataset}",
                      inputs=lambda p, m: {"dataset": lambda wc: p.rtg_source(_parse(wc)).path}),)),
    Stage("train", ("method", "dataset", "seeds"), _method_dataset,
          train_args,
          ("train.py", "training/inputs.py", "training/checkpoint.py", "training/export.py",
           "training/seeds.py", "training/cli.py", "datasets.py", "rtg.py", *_ENV_SOURCES,
           "vocab.py", "methods/__init__.py", "methods/artifact.py"),
          params=("seeds", "train", "threads.train", *METHOD_PARAMS), method=True,
          # One job per dataset trains every configured seed.
          rules=(Rule("train_{method}", "", log="train/{method}/{dataset}",
                      outputs=lambda p, m: p.model_files(m, "{dataset}"),
                      inputs=lambda p, m: {"dataset": lambda wc: _parse(wc).path,
                                           "rtg": layout.RTG}),)),
    Stage("evaluate", ("method", "dataset", "seeds"), _method_dataset,
          evaluate_args, _EVALUATE_SOURCES,
          params=("seeds", "eval"), method=True,
          rules=(Rule("evaluate_{method}", "", log="evaluate/{method}/{dataset}",
                      outputs=lambda p, m: p.eval_files(m, "{dataset}"),
                      inputs=lambda p, m: {"policy": _policy_files(p, m)}),)),
    Stage("evaluate_behavior", ("dataset",), _dataset(("train",)),
          evaluate_behavior_args, _EVALUATE_BEHAVIOR_SOURCES,
          params=("behavior.dir", "eval"),
          outputs=(layout.BEHAVIOR_EVAL + ".json", layout.BEHAVIOR_EVAL + ".npz"),
          rules=(Rule("evaluate_behavior", "The behaviour ensemble with the dataset's action "
                      "rule, on the same lattice.", log="evaluate_behavior/{dataset}",
                      inputs=lambda p, m: _behavior_inputs(p)),)),
    Stage("tables", ("ablation",), _ablation,
          tables_args,
          ("report/tables.py", "report/following.py", "report/cli.py", "anchors.py",
           "results.py", "metrics.py", "preferences.py", "vocab.py", *_ENV_SOURCES),
          params=("seeds", "datasets.n_traj"), shape=(*_REPORT_SELECTION, "ablations"),
          outputs=(layout.TABLES,),
          rules=(Rule("tables", "Hypervolume, sparsity, IGD, ... tables (md/tex/csv): methods x "
                      "datasets, mean +- s.e.", log="report/tables", selection={},
                      inputs=lambda p, m: {"results": p.eval_results((".json", ".npz"))},
                      directory=True, local=True,
                      report=_report("tables", "Tables", "{name}.csv")),
                 # The `ablations` target asks for every configured ablation's.
                 Rule("ablation_tables", "One ablation's tables (md/tex/csv): its datasets "
                      "and methods, with what they are compared with (High-H next to Med-H / "
                      "Low-H, the vector-RTG methods next to the twins).",
                      log="ablation_tables/{ablation}",
                      outputs=(layout.ablation_dir("{ablation}"),),
                      inputs=lambda p, m: {"results": lambda wc: p.ablation_eval_results(
                          wc["ablation"], (".json", ".npz"))},
                      selection={"ablation": "{ablation}"}, directory=True, local=True,
                      report=_report("ablations", "Ablations", "{name}.csv",
                                     subcategory="{ablation}"),
                      wildcard_constraints={"ablation": r"[a-z][a-z0-9_]*"}))),
    Stage("plots", (), _none, plots_args,
          ("report/plots.py", "report/tables.py", "report/following.py", "report/cli.py",
           "metrics.py", "results.py", "vocab.py"),
          params=("seeds", "datasets.n_traj"), shape=_REPORT_SELECTION,
          outputs=(layout.PLOTS,),
          rules=(Rule("plots", "Return fronts on the lattice and the metric plots (png/pdf).",
                      log="report/plots",
                      inputs=lambda p, m: {"results": p.eval_results((".json", ".npz"))},
                      directory=True, local=True,
                      report=_report("plots", "Plots", "{name}.png")),)),
    Stage("curves", (), _none, curves_args,
          ("report/curves.py", "report/tables.py", "vocab.py", "training/export.py"),
          params=("seeds", "datasets.n_traj"), shape=_REPORT_SELECTION,
          outputs=(layout.CURVES,),
          rules=(Rule("curves", "Training loss and learning rate of every run (png; the "
                      "series dvc plots draws, csv).", log="report/curves",
                      inputs=lambda p, m: {"logs": p.train_logs()},
                      directory=True, local=True,
                      report=_report("curves", "Training", "{name}.png")),)),
    Stage("ood_evaluate", ("method", "dataset", "seeds"), _ood_method_dataset,
          ood_evaluate_args, _EVALUATE_SOURCES,
          params=("seeds", "eval", "ood.eval"), shape=("ood",), method=True, cli="evaluate",
          rules=(Rule("ood_evaluate_{method}", "A run of the ood target on its own lattice "
                      "(ood.eval) into results/ood_eval/.",
                      log="ood_evaluate/{method}/{dataset}",
                      outputs=lambda p, m: p.ood_eval_files(m, "{dataset}"),
                      inputs=lambda p, m: {"policy": _policy_files(p, m)}),)),
    Stage("ood_evaluate_behavior", ("dataset",), _dataset(("front",)),
          ood_evaluate_behavior_args, _EVALUATE_BEHAVIOR_SOURCES,
          params=("behavior.dir", "eval", "ood.eval"), shape=("ood",), cli="evaluate-behavior",
          outputs=(layout.OOD_BEHAVIOR_EVAL + ".json", layout.OOD_BEHAVIOR_EVAL + ".npz"),
          rules=(Rule("ood_evaluate_behavior", "The behaviour ensemble of a complete dataset "
                      "on the ood target's lattice.", log="ood_evaluate_behavior/{dataset}",
                      inputs=lambda p, m: _behavior_inputs(p)),)),
    Stage("fit_front", ("dataset",), _dataset(("front",)), fit_front_args,
          ("front.py", "datasets.py", "metrics.py", "vocab.py"),
          params=("ood.front", "threads.fit_front"), outputs=(layout.FRONT,),
          rules=(Rule("fit_front", "The front approximator f(w) of a complete dataset: an MLP "
                      "fitted on its non-dominated trajectories (the ood target's RD).",
                      log="fit_front/{dataset}",
                      inputs=lambda p, m: {"dataset": lambda wc: _parse(wc).path}),)),
    Stage("ood_report", (), _none, ood_report_args,
          ("ood.py", "front.py", "variants.py", "report/plots.py", "report/tables.py",
           "results.py", "datasets.py", "vocab.py"),
          params=("seeds", "datasets.n_traj", "ood"), outputs=(layout.OOD,),
          rules=(Rule("ood_report", "peda ood-report: the tables (md/tex/csv), bands.json "
                      "and one figure per env and quality.", log="ood_report/ood",
                      inputs=lambda p, m: {
                          "results": p.ood_eval_results(),
                          "fronts": [layout.front_path(ds) for ds in p.ood_front_datasets()],
                          "datasets": [ds.path for ds in p.ood_datasets() if ds.variant]},
                      directory=True,
                      report=_report("ood", "OOD", "{name}.csv", "{name}.png")),)),
]

#: name -> :class:`Stage`, in the DAG's order.
STAGES: dict[str, Stage] = {s.name: s for s in _STAGE_LIST}


def by_command(command: str) -> Stage:
    """The stage that ``peda COMMAND`` runs."""
    return STAGES[command.replace("-", "_")]


def register(stage: Stage) -> Stage:
    """Add a stage (a plugin's, or a test's); its command gets the short form too."""
    STAGES[stage.name] = stage
    return stage


def unregister(name: str) -> None:
    STAGES.pop(name, None)
