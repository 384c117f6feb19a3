"""Measured effect of the authors' choices that differ from ours (docs/methods.md, "Where we
differ from the authors' code"), at the default (CPU) budget, with the project's commands.

    OMP_NUM_THREADS=1 python benchmarks/faithful_deviations.py --work /tmp/faithful

Collects one expert High-H dataset of ``--n-traj`` trajectories (config/config.yaml's size),
fits its RTG regressor, evaluates the behaviour ensemble (B) and then, per variant and seed,
``peda train`` (config/config.yaml's ``method_params`` entry of the method, then the variant's
``--set``) and
``peda evaluate`` on the default protocol (config/config.yaml ``eval``). Prints the
hypervolume, mean +- standard error over seeds, and its share of B. Every command's output
stays in ``--work``; finished runs are reused, so a rerun only adds what is missing.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

#: name -> (method, --set overrides). The first of each method is its reference.
VARIANTS = {
    "morvs_p": ("morvs_p", []),
    "morvs_p init=orthogonal": ("morvs_p", ["init=orthogonal"]),
    "morvs_p state_norm=behavior": ("morvs_p", ["state_norm=behavior"]),
    "morvs_p reward_norm=scale": ("morvs_p", ["reward_norm=scale"]),
    "morvs_p avg_rtg_steps=remaining": ("morvs_p", ["avg_rtg_steps=remaining"]),
    # the authors' 10,000 warm-up steps of 200,000, scaled to the 1,000-step budget
    "morvs_p warmup_steps=50": ("morvs_p", ["warmup_steps=50"]),
    "morvs_p all of the authors'": ("morvs_p", ["init=orthogonal", "state_norm=behavior",
                                                "reward_norm=scale", "avg_rtg_steps=remaining",
                                                "warmup_steps=50"]),
    "modt_p": ("modt_p", []),
    "modt_p activation=gelu": ("modt_p", ["activation=gelu"]),
    "modt_p eval_context=5": ("modt_p", ["eval_context=5"]),
}


def run(cmd: list[str], log: Path) -> float:
    t0 = time.perf_counter()
    with open(log, "w") as f:
        r = subprocess.run([sys.executable, "-m", "peda", *cmd], stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise SystemExit(f"failed ({r.returncode}): peda {' '.join(cmd)}; see {log}")
    return time.perf_counter() - t0


def hv(path: Path) -> float:
    return float(json.loads(path.read_text())["metrics"]["hypervolume"])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--work", required=True, type=Path)
    p.add_argument("--env", default="MO-Hopper-v2")
    p.add_argument("--n-traj", type=int, default=200)
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--divisions", type=int, default=20)
    p.add_argument("--episodes", type=int, default=2)
    p.add_argument("--only", nargs="+", default=None, metavar="VARIANT",
                   help=f"run only these variants (default all): {', '.join(VARIANTS)}")
    args = p.parse_args(argv)
    w = args.work
    w.mkdir(parents=True, exist_ok=True)
    protocol = ["--divisions", str(args.divisions), "--episodes", str(args.episodes),
                "--no-progress"]
    data = w / f"{args.env}_expert_uniform.h5"
    rtg = w / "rtg.json"
    if not data.exists():
        run(["collect", "--env", args.env, "--quality", "expert", "--dist", "uniform",
             "--n-traj", str(args.n_traj), "--seed", "0", "--out", str(data), "--no-progress"],
            w / "collect.log")
    if not rtg.exists():
        run(["fit-rtg", "--dataset", str(data), "--out", str(rtg)], w / "fit-rtg.log")
    behavior = w / "behavior.json"
    if not behavior.exists():
        run(["evaluate-behavior", "--env", args.env, "--quality", "expert", "--out",
             str(behavior), *protocol], w / "behavior.log")
    hv_b = hv(behavior)
    print(f"{args.env}, expert High-H, {args.n_traj} trajectories, {args.divisions + 1} "
          f"preferences x {args.episodes} episodes; B = {hv_b:.4g}")
    print(f"| variant | HV (mean +- s.e., {len(args.seeds)} seeds) | share of B | per seed | "
          "train+eval s |")
    print("|---|---:|---:|---|---:|")
    from peda.workflow.config import read_config_file

    base = read_config_file(Path(__file__).resolve().parents[1] / "config/config.yaml")
    for name in args.only or VARIANTS:
        method, sets = VARIANTS[name]
        sets = [f"{k}={v}" for k, v in base["method_params"].get(method, {}).items()] + sets
        tag = name.replace(" ", "_").replace("=", "-").replace("'", "")
        hvs, secs = [], 0.0
        for seed in args.seeds:
            model, result = w / "models" / tag / f"seed{seed}", w / "eval" / f"{tag}_seed{seed}.json"
            result.parent.mkdir(parents=True, exist_ok=True)
            if not result.exists():
                cmd = ["train", "--method", method, "--dataset", str(data), "--rtg", str(rtg),
                       "--seed", str(seed), "--out", str(model), "--threads", "1",
                       "--no-progress", "--no-resume"]
                for s in sets:
                    cmd += ["--set", s]
                model.mkdir(parents=True, exist_ok=True)
                secs += run(cmd, model / "train.log")
                secs += run(["evaluate", "--policy", str(model), "--out", str(result), *protocol],
                            model / "evaluate.log")
            hvs.append(hv(result))
        a = np.array(hvs)
        se = a.std(ddof=1) / np.sqrt(len(a)) if len(a) > 1 else 0.0
        print(f"| {name} | {a.mean():.4g} +- {se:.2g} | {a.mean() / hv_b:.0%} | "
              f"{', '.join(f'{x:.3g}' for x in a)} | {secs:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    raise SystemExit(main())
