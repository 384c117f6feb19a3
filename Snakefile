"""peda: D4MORL regenerated from the shipped behaviour ensembles, the eight PEDA methods
trained and evaluated, the paper's tables and plots; one DAG (docs/workflow.md).

    snakemake --profile profiles/default            # config/config.yaml, this 2-core box
    snakemake --profile profiles/smoke              # config/smoke.yaml, minutes (CI)
    snakemake --profile profiles/slurm              # config/paper.yaml on a SLURM cluster
    snakemake --profile profiles/default train_behavior   # retrain the ensembles (hours)

Targets, paths and resolved flags come from src/peda/workflow/, which also generates
dvc.yaml, so both tools run the same jobs with the same `peda STAGE --config ...` commands.

    snakemake --cores 2 --report report.html      # tables, plots and dataset statistics
    snakemake --cores 2 ablations                 # the paper's ablation tables (not in all)
    snakemake --cores 2 minari                    # the datasets as Minari datasets (not in all)
    snakemake --cores 2 ood                       # OOD preferences on the variants (not in all)
"""

from snakemake.utils import min_version

min_version("9.0")


# A --configfile (or a profile's configfile:) replaces the default config instead of being
# merged into it, so that a run sees exactly one file, the same one `peda dvc-yaml` reads.
if not workflow.overwrite_configfiles:

    configfile: "config/config.yaml"


report: "workflow/report/workflow.rst"


# common.smk validates the config (once: schema, methods, their hyperparameters), so that a
# bad key is reported on one line naming it before the DAG is built.
include: "workflow/rules/common.smk"

# Every stage's rules come from its record in src/peda/workflow/stages.py.
include: "workflow/rules/stages.smk"
include: "workflow/rules/targets.smk"


rule all:
    """Everything the config asks for: the paper's tables, the plots, the training curves,
    the dataset table."""
    input:
        TABLES,
        PLOTS,
        CURVES,
        DATASET_STATS,
    default_target: True
    localrule: True
