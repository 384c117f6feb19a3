# Shared by the rule files. The plan for this config (targets, paths, resolved flags; it
# lives in src/peda/workflow/ so that `peda dvc-yaml` builds the DVC pipeline from the same
# jobs) and small helpers. Every job runs the short `peda STAGE --config CONFIG ...` form;
# its resolved flags are the rule's `params`, so a changed value reruns exactly the jobs
# that read it.

from pathlib import Path as _Path

import peda.vocab as _vocab
import peda.workflow.config as _wconfig
import peda.workflow.layout as _layout
from peda.workflow.plan import Plan as _Plan
from peda.workflow.commands import resolved_args
from peda.workflow.layout import ablation_dir as _ablation_dir
from peda.workflow.stages import STAGES
from peda.workflow.scheduler import coalesce_reevaluation_timers

# Snakemake's rate limiter starts one more chain of scheduler timers per finished job, each
# round re-evaluating every waiting job, so over a long run the timers cost more CPU than
# some jobs, and Python waits for them at exit. One
# pending daemon timer does the limiter's work (docs/workflow.md "Scheduler"); installed when the
# config says `scheduler_timers: coalesce` (profiles/default does) or the environment asks.
coalesce_reevaluation_timers(config.get("scheduler_timers") == "coalesce" or None)


def _config_path():
    # Relative to the working directory when it is below it: it is part of every command.
    files = list(workflow.overwrite_configfiles or [])
    if not files:
        return _wconfig.DEFAULT_CONFIG
    path = _Path(files[-1]).resolve()
    try:
        return path.relative_to(_Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(path)


def _make_plan():
    # The one validation of the config (schema, methods, their hyperparameters), before the
    # DAG is built; its message names the offending key on one line.
    try:
        # An overlay (`extends: config.yaml`) is merged over its base here, as `peda` does.
        cfg = _wconfig.resolve_extends(dict(config), _config_path())
        cfg = _wconfig.validate_config(cfg, _wconfig.load_schema(workflow.basedir))
        return _Plan(cfg, _Path("."), _config_path())
    except _wconfig.ConfigError as e:
        raise WorkflowError(f"{_config_path()}: {e}") from None


class _Unrecorded:
    """A param Snakemake does not record between runs (it records plain values only):
    which file the config is read from is no reason to rerun a job; what the config
    resolves to is (each rule's `params.resolved`)."""

    def __init__(self, value):
        self.value = value

    def __str__(self):
        return self.value


PLAN = _make_plan()
#: The config file every job reads (`params.config` of every rule).
CONFIG = _Unrecorded(PLAN.config_path)

TABLES = _layout.TABLES
PLOTS = _layout.PLOTS
CURVES = _layout.CURVES
DATASET_STATS = _layout.DATASET_STATS
ABLATION_DIR = _ablation_dir
OOD = _layout.OOD

# Every job runs the `peda` CLI from the environment peda is installed in; this file pins
# the same software for `--sdm conda`.
PEDA_ENV = "../envs/peda.yaml"


# Derived from the one vocabulary (src/peda/vocab.py).
wildcard_constraints:
    env=_vocab.ENV_PATTERN,
    dataset=_vocab.DATASET_NAME_PATTERN,   # variants too: the ood target trains on them
    seed=r"\d+",
    n_traj=r"\d+",
    quality=_vocab.QUALITY_PATTERN,
    dist=_vocab.DIST_PATTERN,
    kind=_vocab.VARIANT_PATTERN,


def log_path(name):
    return f"{_layout.LOGS}/{name}.log"


def benchmark_path(name):
    return f"{_layout.BENCHMARKS}/{name}.tsv"


def caption(name):
    return f"../report/{name}.rst"
