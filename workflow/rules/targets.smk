# Targets: rules with no work of their own that ask for a set of the stages' outputs.
# `all` (the Snakefile) is the paper's tables, the plots and the dataset table; these four
# are explicit targets, never part of it. Under a cluster executor they run on the
# submitting machine rather than wait in the queue.
#
#     snakemake --cores 2 ablations        # results/ablations/{name}/, the paper's ablation tables
#     snakemake --cores 2 minari           # data/minari/d4morl-peda/{env}/{quality}-{dist}[-{variant}]-{n_traj}traj-v0
#     snakemake --cores 2 ood              # results/ood/: OOD preferences on the variants
#     snakemake --profile profiles/default train_behavior   # retrain the ensembles (hours)
#
# The ablations' and OOD jobs beyond the main grid's (datasets of other dists, the 1-dim RTG
# twins, the variants) are the same stages' rules on other wildcards; a run the main grid
# has is reused. Minari needs the optional dependency (pip install 'd4morl-peda[minari]'; read
# them with MINARI_DATASETS_PATH=data/minari, docs/datasets.md). Retraining writes
# behavior.retrain.out/{env}/ (never behavior.dir, which the plan enforces; data/behavior/
# is shipped in git and is the DAG's source): point behavior.dir at it to build everything
# from the retrained ensembles.


rule ablations:
    """Every ablation's tables."""
    input:
        [ABLATION_DIR(name) for name in PLAN.ablation_names],
    localrule: True


rule minari:
    """Every configured dataset (collected and variants) as a Minari dataset."""
    input:
        list(PLAN.minari_datasets),
    localrule: True


rule ood:
    """The OOD tables (complete vs shattered vs trimmed: HV, sparsity, RD) and figures."""
    input:
        [OOD] if PLAN.ood else [],
    localrule: True


rule train_behavior:
    """Retrain the behaviour ensembles of every configured environment."""
    input:
        expand(
            "{out}/{env}/ensemble.json",
            out=PLAN.config["behavior"]["retrain"]["out"],
            env=PLAN.envs,
        ),
    localrule: True
