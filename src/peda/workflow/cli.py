"""``peda dvc-yaml`` and ``peda check-config``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from peda.workflow.config import DEFAULT_CONFIG


def add_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("dvc-yaml", help="generate dvc.yaml from a workflow config",
                       description="Write the DVC pipeline equivalent to the Snakemake "
                                   "workflow for CONFIG (same stages and commands).")
    p.add_argument("--config", default=DEFAULT_CONFIG, help="workflow config (YAML)")
    p.add_argument("--out", default="dvc.yaml",
                   help="output file ('-': the main file to stdout); the ablation stages "
                        "go to ablations/dvc.yaml next to it")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit 1 if OUT differs from what would be generated")
    p.set_defaults(func=_dvc_yaml_cmd)

    c = sub.add_parser("check-config", help="validate a workflow config and count its jobs",
                       description="Validate CONFIG against workflow/schemas/config.schema.yaml, "
                                   "the registered methods and their hyperparameters; print "
                                   "the jobs per stage.")
    c.add_argument("--config", default=DEFAULT_CONFIG, help="workflow config (YAML)")
    c.add_argument("--show", action="store_true",
                   help="also print, for every training job (main grid, ablations, ood), each "
                        "hyperparameter's final value and the layer it comes from: "
                        "dataclass, method_params.M or method_env_params.M.ENV[.QUALITY]")
    c.add_argument("--method", action="append", default=None, metavar="M",
                   help="with --show: only this method's jobs (repeatable)")
    c.add_argument("--env", action="append", default=None, metavar="ENV",
                   help="with --show: only this environment's jobs (repeatable)")
    c.set_defaults(func=_check_config_cmd)


def _dvc_yaml_cmd(args) -> int:
    from peda.provenance import write_text_atomic
    from peda.workflow.dvc import (ABLATIONS_DVC, ABLATIONS_HEADER, OOD_DVC, OOD_HEADER,
                                   dvc_ablations_yaml, dvc_ood_yaml, dvc_yaml)
    from peda.workflow.plan import Plan

    plan = Plan.from_file(args.config)
    if args.out == "-":
        sys.stdout.write(dvc_yaml(plan))
        return 0
    # The ablations' file lies next to the main one; None: the config names no ablation.
    files = {Path(args.out): dvc_yaml(plan),
             Path(args.out).parent / ABLATIONS_DVC: dvc_ablations_yaml(plan),
             Path(args.out).parent / OOD_DVC: dvc_ood_yaml(plan)}
    headers = {Path(args.out).parent / ABLATIONS_DVC: (ABLATIONS_HEADER, "ablation"),
               Path(args.out).parent / OOD_DVC: (OOD_HEADER, "ood: block")}
    if args.check:
        stale = [str(f) for f, text in files.items()
                 if (f.read_text() if f.is_file() else None) != text]
        if stale:
            print(f"peda dvc-yaml: {', '.join(stale)} does not match the shape of "
                  f"{args.config}; regenerate with `peda dvc-yaml --config {args.config} "
                  f"--out {args.out}`", file=sys.stderr)
            return 1
        return 0
    for f, text in files.items():
        if text is not None:
            f.parent.mkdir(parents=True, exist_ok=True)
            write_text_atomic(f, text)
            print(f)
        elif f in headers and f.is_file() and f.read_text().startswith(headers[f][0]):
            f.unlink()   # generated for a config that named them; this one names none
            print(f"{f} removed (the config names no {headers[f][1]})")
    return 0


def _check_config_cmd(args) -> int:
    from peda.workflow.plan import METHOD_STAGES, STAGE_SOURCES, Plan

    plan = Plan.from_file(args.config)
    for stage in STAGE_SOURCES:
        if stage in METHOD_STAGES:
            for m in plan.all_method_names:
                plan.sources(stage, m)
        elif stage != "train_behavior":
            plan.sources(stage)
    counts = plan.summary()
    total = sum(counts.values())
    extra = plan.ablation_summary()
    ablations = (f"; the ablations target ({', '.join(plan.ablation_names)}) adds "
                 f"{sum(extra.values())} jobs: " + ", ".join(f"{k} {v}" for k, v in extra.items())
                 if plan.ablation_names else "")
    ood = plan.ood_summary()
    ood_text = (f"; the ood target adds {sum(ood.values())} jobs: "
                + ", ".join(f"{k} {v}" for k, v in ood.items()) if plan.ood else "")
    print(f"{args.config}: valid; {total} jobs: "
          + ", ".join(f"{k} {v}" for k, v in counts.items()) + ablations + ood_text)
    if args.show:
        sys.stdout.write(show_hyperparameters(plan, args.method, args.env))
    elif args.method or args.env:
        print("peda check-config: --method and --env select what --show prints",
              file=sys.stderr)
        return 2
    return 0


def training_jobs(plan) -> list[tuple[str, object, str]]:
    """Every training job of ``plan`` as ``(method, dataset, target)``: the main grid's
    (``all``), then those only the ablations or ``ood`` add, each once."""
    jobs = [(m, ds, "all") for m, ds in plan.train_jobs()]
    jobs += [(m, ds, f"ablations ({name})") for (m, ds), name in plan.extra_train_jobs().items()]
    return jobs + [(m, ds, "ood") for m, ds in plan.ood_train_jobs()]


def _value_text(v) -> str:
    """A value as the config's YAML writes it."""
    if isinstance(v, bool):
        return "true" if v else "false"
    return "null" if v is None else str(v)


def show_hyperparameters(plan, methods=None, envs=None) -> str:
    """``peda check-config --show``: per training job, each hyperparameter's final value and
    its layer (:func:`peda.workflow.config.job_hyperparameters`), one table per job."""
    from peda.methods import get_method
    from peda.workflow.config import job_hyperparameters

    out = []
    for m, ds, target in training_jobs(plan):
        if (methods and m not in methods) or (envs and ds.env not in envs):
            continue
        conf, layer = job_hyperparameters(plan.config, m, ds.env, ds.quality)
        fixed = get_method(m).fixed
        values = conf.to_dict()
        out.append(f"\n{m} on {ds.name} (target {target}; fixed by the method: "
                   + ", ".join(f"{k}={_value_text(v)}" for k, v in fixed.items()) + ")")
        width = max(map(len, layer))
        vwidth = max(len(_value_text(values[k])) for k in layer)
        out += [f"  {k:<{width}}  {_value_text(values[k]):<{vwidth}}  {where}"
                for k, where in layer.items()]
    return "\n".join(out) + "\n" if out else ""
