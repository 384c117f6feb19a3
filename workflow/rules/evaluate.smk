# Lattice evaluation of every trained policy: evaluate_{method}, one job per dataset that
# evaluates every seed. The behaviour ensemble's (the B column) is in behavior.smk.


def evaluate_rule(method):
    rule:
        name:
            f"evaluate_{method}"
        input:
            policy=[f for f in PLAN.model_files(method, "{dataset}")
                    if not f.endswith("train_log.csv")],
            code=PLAN.sources("evaluate", method),
        output:
            PLAN.eval_files(method, "{dataset}"),
        params:
            config=CONFIG,
            resolved=resolved("evaluate", method=method),
        log:
            log_path(f"evaluate/{method}", "{dataset}"),
        benchmark:
            benchmark_path(f"evaluate/{method}", "{dataset}")
        threads: PLAN.threads("evaluate")
        resources:
            **PLAN.resources("evaluate"),
        conda:
            PEDA_ENV
        shell:
            f"peda evaluate --config {{params.config}} --method {method} "
            "--dataset {wildcards.dataset} > {log} 2>&1"


for _method in PLAN.all_method_names:   # the ablations' too
    evaluate_rule(_method)
