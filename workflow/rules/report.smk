# The report: the paper's tables and plots from every evaluation, and the dataset table.
# Each writes one directory; the `all` target asks for the three. Their files go into
# `snakemake --report report.html` (captions in workflow/report/). They are light: they run
# on the machine Snakemake runs on, also under a cluster profile.

localrules:
    dataset_stats,
    tables,
    plots,


rule dataset_stats:
    """Dataset table (md/tex/csv) and expert-vs-amateur return scatter plots per env."""
    input:
        datasets=[ds.path for ds in PLAN.all_datasets()],
        code=PLAN.sources("dataset_stats"),
    output:
        report(
            directory(DATASET_STATS),
            patterns=["{name}.csv", "{name}.png"],
            caption=caption("dataset_stats"),
            category="Datasets",
        ),
    params:
        config=CONFIG,
        resolved=resolved_args("dataset-stats", PLAN),
    log:
        log_path("report", "dataset_stats"),
    benchmark:
        benchmark_path("report", "dataset_stats")
    threads: PLAN.threads("dataset_stats")
    resources:
        **PLAN.resources("dataset_stats"),
    conda:
        PEDA_ENV
    shell:
        "peda dataset-stats --config {params.config} > {log} 2>&1"


rule tables:
    """Hypervolume, sparsity, ... tables (md/tex/csv): methods x datasets, mean +- s.e."""
    input:
        results=PLAN.eval_results((".json",)),
        code=PLAN.sources("tables"),
    output:
        report(
            directory(TABLES),
            patterns=["{name}.csv"],
            caption=caption("tables"),
            category="Tables",
        ),
    params:
        config=CONFIG,
        resolved=resolved_args("tables", PLAN),
    log:
        log_path("report", "tables"),
    benchmark:
        benchmark_path("report", "tables")
    threads: PLAN.threads("tables")
    resources:
        **PLAN.resources("tables"),
    conda:
        PEDA_ENV
    shell:
        "peda tables --config {params.config} > {log} 2>&1"


rule plots:
    """Return fronts on the lattice and the metric plots (png/pdf)."""
    input:
        results=PLAN.eval_results((".json", ".npz")),
        code=PLAN.sources("plots"),
    output:
        report(
            directory(PLOTS),
            patterns=["{name}.png"],
            caption=caption("plots"),
            category="Plots",
        ),
    params:
        config=CONFIG,
        resolved=resolved_args("plots", PLAN),
    log:
        log_path("report", "plots"),
    benchmark:
        benchmark_path("report", "plots")
    threads: PLAN.threads("plots")
    resources:
        **PLAN.resources("plots"),
    conda:
        PEDA_ENV
    shell:
        "peda plots --config {params.config} > {log} 2>&1"
