# Training, one rule per method (train_{method}), made by train_rule() from the method's
# rule file in workflow/rules/methods/. The command line comes from the plan, so a changed
# hyperparameter (method_params) reruns exactly that method's jobs.


def train_rule(method):
    rule:
        name:
            f"train_{method}"
        input:
            dataset=lambda wc: dataset_id(wc).path,
            rtg="results/rtg/{dataset}.json",
            code=PLAN.sources("train", method),
        output:
            **{
                f.split(".")[0]: f"{pw.MODEL_DIR.format(method=method, dataset='{dataset}', seed='{seed}')}/{f}"
                for f in pw.MODEL_FILES
            },
        params:
            args=lambda wc: PLAN.train_args(method, dataset_id(wc), wc.seed),
        log:
            log_path(f"train/{method}", "{dataset}/seed{seed}"),
        benchmark:
            benchmark_path(f"train/{method}", "{dataset}/seed{seed}")
        threads: PLAN.threads("train")
        resources:
            **PLAN.resources("train", method),
        conda:
            conda_env()
        shell:
            "peda train {params.args} > {log} 2>&1"
