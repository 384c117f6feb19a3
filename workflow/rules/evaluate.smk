# Lattice evaluation of every trained policy: evaluate_{method}, made by evaluate_rule()
# from the method's rule file. The behaviour ensemble's (the B column) is in behavior.smk.


def evaluate_rule(method):
    rule:
        name:
            f"evaluate_{method}"
        input:
            policy=f"results/models/{method}/{{dataset}}/seed{{seed}}/policy.json",
            weights=f"results/models/{method}/{{dataset}}/seed{{seed}}/model.safetensors",
            code=PLAN.sources("evaluate", method),
        output:
            json=f"results/eval/{method}/{{dataset}}/seed{{seed}}.json",
            npz=f"results/eval/{method}/{{dataset}}/seed{{seed}}.npz",
        params:
            args=lambda wc: PLAN.evaluate_args(method, dataset_id(wc), wc.seed),
        log:
            log_path(f"evaluate/{method}", "{dataset}/seed{seed}"),
        benchmark:
            benchmark_path(f"evaluate/{method}", "{dataset}/seed{seed}")
        threads: PLAN.threads("evaluate")
        resources:
            **PLAN.resources("evaluate"),
        conda:
            conda_env()
        shell:
            "peda evaluate {params.args} > {log} 2>&1"
