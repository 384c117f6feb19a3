"""Every stage of the DAG, declared once (docs/architecture.md "Adding a stage").

A :class:`Stage` says what the Snakemake rules, the DVC generator and the short
``peda STAGE --config C ...`` form each need to know about a stage: its command, the
selection flags its jobs are told apart by, its outputs (from :mod:`peda.workflow.layout`),
the ``src/peda`` files whose edits rerun it, the config keys its resolver reads and how it
resolves one job's typed arguments from the config. :mod:`peda.workflow.commands` builds the
short form from :data:`STAGES` (it calls the stage with those arguments),
:mod:`peda.workflow.plan` the code dependencies, :mod:`peda.workflow.dvc` each stage's
``params:``, and the rule files their outputs; :func:`flags` writes the arguments as the
stage's full flags where a string is wanted (Snakemake's ``params``).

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
from dataclasses import dataclass
from typing import Callable

from peda.workflow import layout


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
    #: Input patterns besides the code (same wildcards). The built-in stages' inputs depend
    #: on the config (the RTG's source dataset, the behaviour directory) and come from
    #: :class:`peda.workflow.plan.Plan`; a stage with fixed patterns lists them here.
    inputs: tuple[str, ...] = ()
    #: True for a stage that trains or evaluates a method: its jobs also depend on the
    #: method's modules, and only it needs the method checks of the config.
    method: bool = False

    @property
    def command(self) -> str:
        return self.name.replace("_", "-")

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
    from peda.workflow.config import ConfigError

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
    from peda.workflow.config import ConfigError

    # Not only the configured envs: a retraining may start from another env's policies.
    if sel["env"] not in ENV_IDS:
        raise ConfigError(f"unknown env {sel['env']} (known: {', '.join(ENV_IDS)})")
    return {"env": sel["env"]}


def _none(plan, sel):
    return {}


_COLLECTED = layout.DATASET.format(env="{env}", dataset="{env}_{n_traj}_{quality}_{dist}")
_REPORT_SELECTION = ("envs", "methods", "datasets.qualities", "datasets.dists")

#: The config entries of a training job's hyperparameters (``{method}``'s, after its profile).
METHOD_PARAMS = ("method_params.{method}", "method_env_params.{method}")

_STAGE_LIST = [
    Stage("train_behavior", ("env",), _env, lambda p, env: p.train_behavior_args(env),
          ("behavior/train.py", "behavior/settings.py", "behavior/vecenv.py",
           "behavior/ensemble.py", "behavior/cli.py", "envs/*.py", "preferences.py",
           "metrics.py", "vocab.py"),
          params=("behavior.retrain",)),
    Stage("collect", ("dataset",), _dataset(("collect",)), lambda p, ds: p.collect_args(ds),
          ("collect.py", "datasets.py", "preferences.py", "behavior/ensemble.py",
           "behavior/policy.py", "envs/*.py", "vocab.py"),
          params=("behavior.dir", "datasets.seed", "datasets.batch_size"),
          outputs=(_COLLECTED,)),
    Stage("variant", ("dataset",), _dataset(("variant",)), lambda p, ds: p.variant_args(ds),
          ("variants.py", "datasets.py", "vocab.py"),
          outputs=(layout.DATASET.format(env="{env}", dataset="{base}_{kind}"),)),
    Stage("export_minari", ("dataset",), _dataset(("collect", "variant")),
          lambda p, ds: p.export_minari_args(ds),
          ("minari_export.py", "datasets.py", "envs/*.py", "vocab.py"),
          outputs=(f"{layout.MINARI_ROOT}/d4morl/{{env}}/{{minari_name}}-v0",)),
    # Its datasets are literal dependencies: the shape of the grid decides them.
    Stage("dataset_stats", (), _none, lambda p: p.dataset_stats_args(),
          ("report/dataset_stats.py", "datasets.py", "envs/tasks.py", "vocab.py"),
          params=("datasets.variants",),
          shape=("envs", "datasets.qualities", "datasets.dists", "datasets.n_traj",
                 "rtg.fit_on"),
          outputs=(layout.DATASET_STATS,)),
    Stage("fit_rtg", ("dataset",), _dataset(("train",)), lambda p, ds: p.fit_rtg_args(ds),
          ("rtg.py", "datasets.py", "vocab.py"),
          params=("rtg",), outputs=(layout.RTG,)),
    Stage("train", ("method", "dataset", "seeds"), _method_dataset,
          lambda p, method, ds, seeds=None: p.train_args(method, ds, seeds),
          ("train.py", "datasets.py", "rtg.py", "envs/*.py", "vocab.py", "methods/__init__.py",
           "methods/artifact.py"),
          params=("seeds", "train", "threads.train", *METHOD_PARAMS), method=True),
    Stage("evaluate", ("method", "dataset", "seeds"), _method_dataset,
          lambda p, method, ds, seeds=None: p.evaluate_args(method, ds, seeds),
          ("evaluate.py", "results.py", "metrics.py", "preferences.py", "rtg.py", "envs/*.py",
           "vocab.py", "methods/__init__.py", "methods/artifact.py"),
          params=("seeds", "eval"), method=True),
    Stage("evaluate_behavior", ("dataset",), _dataset(("train",)),
          lambda p, ds: p.evaluate_behavior_args(ds),
          ("evaluate.py", "results.py", "behavior/policy.py", "metrics.py", "preferences.py",
           "datasets.py", "behavior/ensemble.py", "envs/*.py", "vocab.py"),
          params=("behavior.dir", "eval"),
          outputs=(layout.BEHAVIOR_EVAL + ".json", layout.BEHAVIOR_EVAL + ".npz")),
    Stage("tables", ("ablation",), _ablation,
          lambda p, ablation=None: p.tables_args(ablation),
          ("report/tables.py", "report/cli.py", "anchors.py", "results.py", "vocab.py"),
          params=("seeds", "datasets.n_traj"), shape=(*_REPORT_SELECTION, "ablations"),
          outputs=(layout.TABLES,)),
    Stage("plots", (), _none, lambda p: p.plots_args(),
          ("report/plots.py", "report/tables.py", "report/cli.py", "metrics.py", "results.py",
           "vocab.py"),
          params=("seeds", "datasets.n_traj"), shape=_REPORT_SELECTION,
          outputs=(layout.PLOTS,)),
    Stage("ood_report", (), _none, lambda p: p.ood_report_args(),
          ("ood.py", "variants.py", "report/plots.py", "report/tables.py", "results.py",
           "datasets.py", "vocab.py"),
          params=("seeds", "datasets.n_traj", "ood"), outputs=(layout.OOD,)),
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
