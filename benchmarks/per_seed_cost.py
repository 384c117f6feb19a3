"""Per-seed CPU cost of a default run's train and evaluate jobs: a baseline checkout against
this one, same machine, same run.

    git worktree add /tmp/baseline 4e4b80a      # e.g. the code before the per-seed work
    python benchmarks/per_seed_cost.py --baseline-src /tmp/baseline/src \\
        --datasets data/d4morl/MO-*/MO-*_200_expert_uniform.h5 --log /tmp/cost.jsonl

Both sides train and evaluate every ``--methods`` method on every dataset at one budget
(``--steps``, default the baseline budgets: MLP methods 1,000 steps,
MODT(P)/MODT 200, CQL(P)/CQL 500) and on one lattice (``--divisions`` for two objectives,
``--divisions-3obj`` for three, x ``--episodes``; default 21 x 2 and 21 x 2, the baseline's),
seeds ``--seeds``, one thread:

* the baseline as its workflow ran it, a process per seed: ``peda train --seed S`` and
  ``peda evaluate --policy D`` with ``PYTHONPATH`` at ``--baseline-src`` (any checkout whose
  CLI has those flags);
* this checkout as its workflow runs it, a process per (method, dataset): ``peda train
  --seeds ...`` (seed-stacked where the method allows) and ``peda evaluate --policy D0 D1
  ...`` with the ``--precision`` the default config gives the method.

Figures are CPU-seconds of the child processes per seed (process start, imports, data
loading and artifact writing included), the two sides alternating which goes first.
``--log`` keeps each finished (dataset, method) so an interrupted run resumes. Prints a
markdown table per dataset and the totals (docs/benchmarks.md "Jobs").

``--floor`` instead prints this checkout's process floor: the CPU-s of ``import torch``
alone and of each method's train (1 step) and evaluate (2 points x 1 episode) jobs on the
first dataset, all seeds, the cost a job pays however little it computes.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

from train_speed import BASELINE_STEPS, _timed

REPO = Path(__file__).resolve().parents[1]


def _train_eval(py, env, method, dataset, rtg, seeds, out, args, precision, per_seed) -> dict:
    """CPU-s per seed of training then evaluating ``method`` on ``dataset``, one way."""
    from peda.envs import get_task
    from peda.vocab import parse_dataset_name

    steps = args.steps.get(method, BASELINE_STEPS.get(method, 1000))
    three = get_task(parse_dataset_name(Path(dataset).stem).env).n_obj == 3
    train = py + ["train", "--method", method, "--dataset", dataset, "--rtg", rtg,
                  "--threads", "1", "--no-progress", "--set", f"steps={steps}"]
    evaluate = py + ["evaluate", "--divisions",
                     str(args.divisions_3obj if three else args.divisions), "--episodes",
                     str(args.episodes), "--no-progress"]
    dirs = [str(out / f"seed{s}") for s in seeds]
    evals = [str(out / f"eval{s}.json") for s in seeds]
    if per_seed:
        t = sum(_timed(train + ["--seed", str(s), "--out", d], env)[0]
                for s, d in zip(seeds, dirs))
        e = sum(_timed(evaluate + ["--policy", d, "--out", o], env)[0]
                for d, o in zip(dirs, evals))
    else:
        t = _timed(train + ["--seeds", *map(str, seeds), "--out", str(out / "seed{seed}")],
                   env)[0]
        e = _timed(evaluate + (["--precision", precision] if precision else [])
                   + ["--policy", *dirs, "--out", *evals], env)[0]
    return {"train": t / len(seeds), "evaluate": e / len(seeds)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--baseline-src", type=Path,
                    help="the baseline checkout's src/ (its peda package)")
    ap.add_argument("--datasets", nargs="+", required=True, help="dataset .h5 files")
    ap.add_argument("--methods", nargs="+", default=None,
                    help="default: the default config's methods")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--steps", nargs="*", default=[], metavar="METHOD=N",
                    help="training steps per method (default: the baseline budgets)")
    ap.add_argument("--divisions", type=int, default=20)
    ap.add_argument("--divisions-3obj", type=int, default=5)
    ap.add_argument("--episodes", type=int, default=2)
    ap.add_argument("--log", type=Path, default=None, help="JSON lines; resumes from it")
    ap.add_argument("--floor", action="store_true", help="this checkout's process floor")
    args = ap.parse_args(argv)
    from peda.workflow.plan import Plan
    from peda.workflow.stages import evaluate_precision

    plan = Plan.from_file(REPO / "config" / "config.yaml", REPO)
    args.methods = args.methods or plan.method_names
    if args.floor:
        return floor(args)
    try:
        args.steps = {k: int(v) for k, v in (x.split("=", 1) for x in args.steps)}
    except ValueError:
        raise SystemExit(f"--steps {' '.join(args.steps)}: expected METHOD=N pairs") from None
    if args.baseline_src is None or not (args.baseline_src / "peda" / "__init__.py").is_file():
        raise SystemExit(f"--baseline-src {args.baseline_src}: no peda package there")
    py = [sys.executable, "-m", "peda"]
    sides = {"baseline": {"PYTHONPATH": str(args.baseline_src.resolve())}, "this": {}}
    done = {}
    if args.log and args.log.exists():
        for line in args.log.read_text().splitlines():
            r = json.loads(line)
            done[(r["dataset"], r["method"])] = r
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for dataset in args.datasets:
            name = Path(dataset).stem
            if all((name, m) in done for m in args.methods):
                continue  # resumed: nothing left to time on this dataset
            rtgs = {}
            for side, env in sides.items():
                rtgs[side] = str(tmp / f"{name}_{side}_rtg.json")
                _timed(py + ["fit-rtg", "--dataset", dataset, "--out", rtgs[side]], env)
            for i, method in enumerate(args.methods):
                if (name, method) in done:
                    continue
                row = {"dataset": name, "method": method}
                order = list(sides) if i % 2 == 0 else list(sides)[::-1]
                for side in order:
                    row[side] = _train_eval(py, sides[side], method, dataset, rtgs[side],
                                            args.seeds, tmp / side / name / method, args,
                                            evaluate_precision(plan, method),
                                            per_seed=side == "baseline")
                done[(name, method)] = row
                print(f"{name} {method}: baseline {sum(row['baseline'].values()):.1f}, "
                      f"this {sum(row['this'].values()):.1f} CPU-s per seed", flush=True)
                if args.log:
                    with args.log.open("a") as f:
                        f.write(json.dumps(row) + "\n")
    _report([done[(Path(d).stem, m)] for d in args.datasets for m in args.methods], args)
    return 0


def floor(args) -> int:
    """CPU-s of jobs that do (almost) no work, best of 3 (see the module docstring)."""
    py = [sys.executable, "-m", "peda"]
    seeds = list(map(str, args.seeds))

    def best(cmd: list) -> float:
        return min(_timed(cmd)[0] for _ in range(3))

    print(f"python: {best([sys.executable, '-c', 'pass']):.2f} CPU-s; import torch: "
          f"{best([sys.executable, '-c', 'import torch']):.2f} CPU-s")
    print("| method | train job, 1 step | evaluate job, 2 points x 1 episode |")
    print("|---|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        rtg = str(tmp / "rtg.json")
        _timed(py + ["fit-rtg", "--dataset", args.datasets[0], "--out", rtg])
        for m in args.methods:
            out = tmp / m
            t = best(py + ["train", "--method", m, "--dataset", args.datasets[0], "--rtg", rtg,
                           "--threads", "1", "--no-progress", "--no-resume", "--set",
                           "steps=1", "--seeds", *seeds, "--out", str(out / "seed{seed}")])
            e = best(py + ["evaluate", "--divisions", "1", "--episodes", "1", "--no-progress",
                           "--policy", *[str(out / f"seed{s}") for s in seeds],
                           "--out", *[str(out / f"eval{s}.json") for s in seeds]])
            print(f"| {m} | {t:.2f} | {e:.2f} |", flush=True)
    return 0


def _report(rows: list, args) -> None:
    print(f"\nCPU-s per seed (seeds {' '.join(map(str, args.seeds))}; lattice "
          f"{args.divisions} divisions (3 objectives: {args.divisions_3obj}) x "
          f"{args.episodes} episodes)\n")
    print("| dataset | method | baseline train | baseline evaluate | this train | "
          "this evaluate | baseline / this |")
    print("|---|---|---:|---:|---:|---:|---:|")
    totals: dict = {}
    for r in rows:
        b, t = sum(r["baseline"].values()), sum(r["this"].values())
        acc = totals.setdefault(r["dataset"], [0.0, 0.0])
        acc[0], acc[1] = acc[0] + b, acc[1] + t
        print(f"| {r['dataset']} | {r['method']} | {r['baseline']['train']:.1f} | "
              f"{r['baseline']['evaluate']:.1f} | {r['this']['train']:.1f} | "
              f"{r['this']['evaluate']:.1f} | {b / t:.2f}x |")
    for name, (b, t) in totals.items():
        print(f"| {name} | all | | | | | {b:.1f} / {t:.1f} = {b / t:.2f}x |")
    b, t = (sum(v[i] for v in totals.values()) for i in (0, 1))
    print(f"| **all** | all | | | | | **{b:.1f} / {t:.1f} = {b / t:.2f}x** |")


if __name__ == "__main__":
    raise SystemExit(main())
