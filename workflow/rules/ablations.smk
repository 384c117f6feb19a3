# The paper's ablation tables (config `ablations:`), an explicit target, never part of `all`:
#
#     snakemake --cores 2 ablations
#
# writes results/ablations/{name}/ per ablation. The jobs it needs beyond the main grid's
# (datasets of other dists, the 1-dim RTG twins) are the main grid's rules on other
# wildcards (train.smk and evaluate.smk make a rule for every method an ablation trains).

localrules:
    ablations,
    ablation_tables,


rule ablations:
    """Every ablation's tables."""
    input:
        [ABLATION_DIR(name) for name in PLAN.ablation_names],


rule ablation_tables:
    """One ablation's tables (md/tex/csv): its datasets and methods, with what they are
    compared with (High-H next to Med-H / Low-H, the vector-RTG methods next to the twins)."""
    input:
        results=lambda wc: PLAN.ablation_eval_results(wc.ablation),
        code=PLAN.sources("tables"),
    output:
        report(
            directory(ABLATION_DIR("{ablation}")),
            patterns=["{name}.csv"],
            caption=caption("ablations"),
            category="Ablations",
            subcategory="{ablation}",
        ),
    wildcard_constraints:
        ablation=r"[a-z][a-z0-9_]*",
    params:
        config=CONFIG,
        resolved=resolved("tables"),
    log:
        log_path("ablation_tables", "{ablation}"),
    benchmark:
        benchmark_path("ablation_tables", "{ablation}")
    threads: PLAN.threads("tables")
    resources:
        **PLAN.resources("tables"),
    conda:
        PEDA_ENV
    shell:
        "peda tables --config {params.config} --ablation {wildcards.ablation} > {log} 2>&1"
