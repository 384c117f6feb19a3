"""peda: D4MORL regenerated from the shipped behaviour ensembles, the eight PEDA methods
trained and evaluated, the paper's tables and plots; one DAG (docs/workflow.md).

    snakemake --profile profiles/default            # config/config.yaml, this 2-core box
    snakemake --profile profiles/smoke              # config/smoke.yaml, minutes (CI)
    snakemake --profile profiles/slurm              # config/paper.yaml on a SLURM cluster
    snakemake --profile profiles/default train_behavior   # retrain the ensembles (hours)

Targets, paths and command lines come from src/peda/workflow.py, which also generates
dvc.yaml, so both tools run the same jobs.
"""

from snakemake.utils import min_version, validate

min_version("9.0")


# A --configfile (or a profile's configfile:) replaces the default config instead of being
# merged into it, so that a run sees exactly one file, the same one `peda dvc-yaml` reads.
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


# common.smk checks the config first, so that a bad key is reported on one line naming it.
include: "workflow/rules/common.smk"


validate(config, "workflow/schemas/config.schema.yaml")


include: "workflow/rules/behavior.smk"
include: "workflow/rules/collect.smk"
include: "workflow/rules/rtg.smk"
include: "workflow/rules/train.smk"
include: "workflow/rules/evaluate.smk"
include: "workflow/rules/report.smk"


# One file per method; a new method is a new file here plus its module and config line.
for _method_rule_file in method_rule_files():

    include: _method_rule_file


rule all:
    """Everything the config asks for: the paper's tables, the plots, the dataset table."""
    input:
        TABLES,
        PLOTS,
        DATASET_STATS,
    default_target: True


# Seconds of work each: under a cluster executor they run on the submitting machine rather
# than wait in the queue (profiles/slurm).
localrules:
    all,
    train_behavior,
    tables,
    plots,
