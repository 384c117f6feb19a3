# Shared by every rule file. The plan (targets, paths, command lines) for this config and
# small helpers. The plan lives in src/peda/workflow.py so that `peda dvc-yaml` builds the
# DVC pipeline from exactly the same jobs and command lines.

import glob as _glob
from pathlib import Path as _Path

import peda.workflow as pw
from peda import vocab as _vocab


def _config_path():
    files = list(workflow.overwrite_configfiles or [])
    return str(files[-1]) if files else pw.DEFAULT_CONFIG


def _make_plan():
    # The workflow's own validation first: its message names the offending key on one line.
    try:
        cfg = pw.validate_config(dict(config), pw.load_schema(workflow.basedir))
        rules = pw.read_method_rules(workflow.basedir)
        return pw.Plan(cfg, rules, _Path("."), _config_path())
    except pw.ConfigError as e:
        raise WorkflowError(f"{_config_path()}: {e}") from None


PLAN = _make_plan()
DatasetId = pw.DatasetId

TABLES = pw.TABLES
PLOTS = pw.PLOTS
DATASET_STATS = pw.DATASET_STATS

# Every job runs the `peda` CLI from the environment peda is installed in; this file pins
# the same software for `--sdm conda`.
PEDA_ENV = "../envs/peda.yaml"


# Derived from the one vocabulary (src/peda/vocab.py).
wildcard_constraints:
    env=_vocab.ENV_PATTERN,
    dataset=_vocab.BASE_DATASET_PATTERN,
    seed=r"\d+",
    n_traj=r"\d+",
    quality=_vocab.QUALITY_PATTERN,
    dist=_vocab.DIST_PATTERN,
    kind=_vocab.VARIANT_PATTERN,


def method_rule_files():
    return sorted(_glob.glob(str(_Path(workflow.basedir) / pw.METHOD_RULES_DIR / "*.smk")))


def dataset_id(wildcards):
    return DatasetId.parse(wildcards.dataset)


def log_path(stage, pattern):
    return f"{pw.LOGS}/{stage}/{pattern}.log"


def benchmark_path(stage, pattern):
    return f"{pw.BENCHMARKS}/{stage}/{pattern}.tsv"


def conda_env():
    # Absolute, because method rules are created from files in other directories.
    return str(_Path(workflow.basedir) / "workflow" / "envs" / "peda.yaml")


def method_rules(name, sources=(), gpu=False):
    """The train and evaluate rules of one method (called by its rule file in
    workflow/rules/methods/; `peda dvc-yaml` reads the same call without Snakemake)."""
    declared = pw.method_rule_from_args(name, sources, gpu)
    parsed = PLAN.methods.get(name)
    if parsed is None or (parsed.sources, parsed.gpu) != (declared.sources, declared.gpu):
        raise WorkflowError(f"method_rules({name!r}, ...) must be the only statement of "
                            f"{pw.METHOD_RULES_DIR}/{name}.smk")
    train_rule(name)
    evaluate_rule(name)
