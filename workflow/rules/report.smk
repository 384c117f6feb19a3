# The report: the paper's tables and plots from every evaluation, and the dataset table.
# Each writes one directory; the `all` target asks for the three.


rule dataset_stats:
    """Dataset table (md/tex/csv) and expert-vs-amateur return scatter plots per env."""
    input:
        datasets=[ds.path for ds in PLAN.all_datasets()],
        code=PLAN.sources("dataset_stats"),
    output:
        directory(DATASET_STATS),
    params:
        args=PLAN.dataset_stats_args(),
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
        "peda dataset-stats {params.args} > {log} 2>&1"


rule tables:
    """Hypervolume, sparsity, ... tables (md/tex/csv): methods x datasets, mean +- s.e."""
    input:
        results=PLAN.eval_results((".json",)),
        code=PLAN.sources("tables"),
    output:
        directory(TABLES),
    params:
        args=PLAN.tables_args(),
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
        "peda tables {params.args} > {log} 2>&1"


rule plots:
    """Return fronts on the lattice and the metric plots (png/pdf)."""
    input:
        results=PLAN.eval_results((".json", ".npz")),
        code=PLAN.sources("plots"),
    output:
        directory(PLOTS),
    params:
        args=PLAN.plots_args(),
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
        "peda plots {params.args} > {log} 2>&1"
