"""Training speed of every PEDA method: steps/s and samples/s per method and config.

    python benchmarks/train_speed.py                       # config/config.yaml's sizes, 1 thread
    python benchmarks/train_speed.py --config config/paper.yaml   # the paper's sizes (batch 64)
    python benchmarks/train_speed.py --methods morvs_p --set bf16=true --threads 1
    python benchmarks/train_speed.py --dataset data/d4morl/ENV/NAME.h5
    python benchmarks/train_speed.py --jobs --dataset data/d4morl/ENV/NAME.h5   # whole jobs
    python benchmarks/train_speed.py --bf16-ab --methods modt_p morvs_p         # fp32 vs bf16
    python benchmarks/train_speed.py --stack-ab --methods morvs_p bc_p          # alone vs stacked

Times ``learner.update(learner.sample(gen))`` (sampling included, as the trainer runs it)
after a few warm-up steps, on a synthetic dataset of the environment's shapes (or a real
dataset with ``--dataset``); also reports the share of each step spent sampling and the
time of one batched ``policy.act`` over ``--act-rows`` episodes (the evaluator's call).
Prints a markdown table (for docs/benchmarks.md) and, with ``--json``, writes the numbers.

``--jobs`` instead times whole ``peda`` processes as the workflow runs them, per seed of
``--seeds``: training each seed in its own process (``peda train --seed S``, one job per
seed) against all seeds in one (``peda train --seeds ...``), and evaluating each seed in
its own process against all seeds in one roll-out (``peda evaluate --policy D0 D1 ...``,
with the ``--precision`` the default workflow's config gives each method, from its
``eval.bf16_inference``),
at the default budget (``--set`` as the workflow's ``method_params``). Figures are
per seed: CPU-seconds of the child processes (robust on a shared machine) and wall
seconds, process start, imports, data loading and artifact writing included.
"""

from __future__ import annotations

import argparse
import json
import platform
import time

import numpy as np


#: The baseline budgets (steps) where not 1,000: what ``--jobs`` and
#: benchmarks/per_seed_cost.py train at.
BASELINE_STEPS = {"modt_p": 200, "modt": 200, "cql_p": 500, "cql": 500}


def synthetic_dataset(env_id: str, n_traj: int = 200, length: int = 200, seed: int = 0):
    """Random trajectories with ``env_id``'s shapes (speed depends on shapes only)."""
    from peda.datasets import Dataset
    from peda.envs import get_task
    from peda.methods.data import env_action_bounds

    task = get_task(env_id)
    low, high = env_action_bounds(env_id)
    rng = np.random.default_rng(seed)
    N = n_traj * length
    lengths = np.full(n_traj, length, np.int64)
    starts = np.arange(n_traj, dtype=np.int64) * length
    prefs = rng.dirichlet(np.ones(task.n_obj), n_traj)
    rew = rng.normal(size=(N, task.n_obj))
    term = np.zeros(N, bool)
    term[starts + length - 1] = True
    return Dataset(env_id, rng.normal(size=(N, task.obs_dim)).astype(np.float32),
                   rng.uniform(low, high, (N, low.shape[0])).astype(np.float32), rew, term,
                   np.zeros(N, bool), prefs, np.add.reduceat(rew, starts, axis=0), lengths, starts,
                   np.zeros(n_traj, np.int64), np.arange(n_traj, dtype=np.int64),
                   np.zeros((n_traj, task.obs_dim), np.float32), {"name": "synthetic"})


def config_sets(args, method: str) -> list[str]:
    """``KEY=VALUE`` of ``method``'s values in the workflow config ``args.config`` (its
    layers for the expert data of ``args.env``, peda.workflow.config.hyperparameter_layers),
    then ``--set``."""
    from peda.workflow.config import hyperparameter_layers, read_config_file, resolve_layers

    cfg = read_config_file(args.config)
    sets = resolve_layers(hyperparameter_layers(cfg, method, args.env, "expert"))
    return [f"{k}={v}" for k, v in sets.items()] + list(args.overrides)


def measure(method: str, ds, config: str, overrides: list, steps: int, warmup: int,
            device: str, seed: int = 0, act_rows: int = 0) -> dict:
    import tempfile

    import torch

    from peda.train import Trainer

    with tempfile.TemporaryDirectory() as tmp:
        tr = Trainer(method, ds, None, seed, tmp, overrides, device, None, False, False)
    cfg = tr.cfg
    torch.manual_seed(seed)
    gen = torch.Generator().manual_seed(seed)
    learner = tr.spec.learner_cls(cfg, tr.data, tr.device)
    learner.train(True)
    sync = torch.cuda.synchronize if tr.device.type == "cuda" else (lambda: None)
    for _ in range(warmup):
        learner.update(learner.sample(gen))
    sync()
    t0 = time.perf_counter()
    for _ in range(steps):
        learner.update(learner.sample(gen))
    sync()
    dt = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(steps):
        learner.sample(gen)
    sync()
    ds_t = time.perf_counter() - t0
    act_ms = measure_act(tr, learner, act_rows) if act_rows else None
    return {"method": method, "config": config, "hidden": cfg.hidden, "batch": cfg.batch_size,
            "bf16": cfg.bf16, "steps_per_s": steps / dt, "samples_per_s": steps * cfg.batch_size / dt,
            "sample_share": ds_t / dt, "run_steps": cfg.steps,
            "est_run_s": cfg.steps / (steps / dt), "optimizer": learner.optimizer_kind,
            "act_rows": act_rows, "act_ms": act_ms}


def measure_act(tr, learner, rows: int, calls: int = 5) -> float:
    """Milliseconds per batched ``policy.act`` of ``rows`` episodes (full context)."""
    import torch

    spec, ds = tr.spec, tr.ds
    meta = {"env_id": ds.env_id, "method": spec.name,
            "dims": {"obs_dim": ds.obs_dim, "act_dim": ds.act_dim, "n_obj": ds.n_obj},
            "config": tr.cfg.to_dict(), "normalisation": tr.norm.to_json()}
    pol = spec.policy_cls(meta, learner.export(), tr.device)
    rng = np.random.default_rng(0)
    prefs = rng.dirichlet(np.ones(ds.n_obj), rows)
    pol.reset(prefs, np.full((rows, ds.n_obj), 1000.0))
    obs = rng.normal(size=(rows, ds.obs_dim)).astype(np.float32)
    last = np.zeros((rows, ds.n_obj))
    # Steady state: a full context (the buffers have their full size from reset; the
    # step count decides how much of them is used).
    pol.t = getattr(tr.cfg, "context", 0)
    pol.act(obs, last)
    t0 = time.perf_counter()
    for _ in range(calls):
        pol.act(obs, last)
    if tr.device.type == "cuda":
        torch.cuda.synchronize()
    return 1000 * (time.perf_counter() - t0) / calls


def _warm_learner(tr, warmup: int) -> list:
    """``[learner, batch generator, CPU-s so far]`` for ``tr``'s method, after ``warmup``
    updates (seed 0)."""
    import torch

    torch.manual_seed(0)
    learner = tr.spec.learner_cls(tr.cfg, tr.data, tr.device)
    gen = torch.Generator().manual_seed(0)
    for _ in range(warmup):
        learner.update(learner.sample(gen))
    return [learner, gen, 0.0]


def _interleaved(runs: dict, steps: int, rounds: int, before=lambda name: None) -> dict:
    """Milliseconds of CPU per update of each ``_warm_learner`` run, timed in ``rounds``
    interleaved rounds of ``steps`` updates (``before(name)`` runs ahead of each)."""
    for _ in range(rounds):
        for name, r in runs.items():
            before(name)
            t0 = time.process_time()
            for _ in range(steps):
                r[0].update(r[0].sample(r[1]))
            r[2] += time.process_time() - t0
    return {name: 1000 * r[2] / (rounds * steps) for name, r in runs.items()}


def bf16_ab(args, ds) -> int:
    """fp32 against bf16 autocast in one process, interleaved rounds, CPU time per step."""
    from peda.train import Trainer

    print("| method | overrides | fp32 ms/step | bf16 ms/step | bf16 speed-up |\n|---|---|---:|---:|---:|")
    for m in args.methods or ["modt_p", "morvs_p", "bc_p", "cql_p"]:
        runs = {bf: _warm_learner(Trainer(m, ds, None, 0, "/nonexistent",
                                          [*config_sets(args, m), f"bf16={bf}"],
                                          args.device, None, False, False), args.warmup)
                for bf in ("false", "true")}
        ms = _interleaved(runs, args.steps or 10, 3)
        fp, bf = ms["false"], ms["true"]
        print(f"| {m} | {' '.join(args.overrides) or '-'} | {fp:.1f} | {bf:.1f} | {fp / bf:.2f}x |",
              flush=True)
    return 0


def queries_ab(args, ds) -> int:
    """The transformers' training step with the last block run for the state tokens only
    (``DecisionTransformer.forward``) against every token through every block (the
    forward before that change), one process, interleaved rounds, CPU time per step."""
    from peda.methods.dt import DecisionTransformer
    from peda.train import Trainer

    def every_token(self, g, s, a, t):
        B, L = t.shape
        x = self.embed(g, s, a, t)
        for blk in self.blocks:
            x = blk(x)
        return self.head(self.ln_f(x).reshape(B, L, 3, -1)[:, :, 1])

    forwards = {"every token": every_token, "state tokens": DecisionTransformer.forward}
    print("| method | config | every token ms/step | last block state tokens ms/step | "
          "speed-up |\n|---|---|---:|---:|---:|")

    def use(name):
        DecisionTransformer.forward = forwards[name]

    try:
        for m in args.methods or ["modt_p", "modt"]:
            runs = {}
            for name in forwards:
                use(name)
                runs[name] = _warm_learner(Trainer(m, ds, None, 0, "/nonexistent",
                                                   config_sets(args, m), args.device,
                                                   None, False, False), args.warmup)
            big = runs[name][0].cfg.hidden >= 512
            ms = _interleaved(runs, args.steps or (2 if big else 20), 5, use)
            old, new = (ms[k] for k in forwards)
            print(f"| {m} | {args.config} | {old:.1f} | {new:.1f} | {old / new:.2f}x |",
                  flush=True)
    finally:
        DecisionTransformer.forward = forwards["state tokens"]
    return 0


def stack_ab(args, ds) -> int:
    """CPU time per seed-step: the seeds' learners one after another against one
    seed-stacked learner (``peda.methods.base.StackedLearner``), interleaved rounds."""
    import torch

    from peda.methods.base import StackedLearner
    from peda.train import Trainer

    S = len(args.seeds)
    print(f"| method | overrides | alone ms/seed-step | stacked ({S}) ms/seed-step | speed-up |\n"
          "|---|---|---:|---:|---:|")
    for m in args.methods or ["morvs_p", "bc_p"]:
        tr = Trainer(m, ds, None, 0, "/nonexistent", config_sets(args, m), args.device,
                     None, False, False)
        if not getattr(tr.spec.learner_cls, "stackable", False):
            print(f"| {m} | not stackable | | | |")
            continue

        def build():
            out = []
            for s in args.seeds:
                torch.manual_seed(s)
                out.append(tr.spec.learner_cls(tr.cfg, tr.data, tr.device))
            return out

        alone = build()
        stacked = StackedLearner(build())
        gens = [torch.Generator().manual_seed(s) for s in args.seeds]
        n = args.steps or 100
        t_alone = t_stacked = 0.0
        for _ in range(3):
            t0 = time.process_time()
            for _ in range(n):
                for lr, g in zip(alone, gens):
                    lr.update(lr.sample(g))
            t_alone += time.process_time() - t0
            t0 = time.process_time()
            for _ in range(n):
                stacked.update(stacked.sample(gens))
            t_stacked += time.process_time() - t0
        a, b = (1000 * t / (3 * n * S) for t in (t_alone, t_stacked))
        print(f"| {m} | {' '.join(args.overrides) or '-'} | {a:.2f} | {b:.2f} | {a / b:.2f}x |",
              flush=True)
    return 0


def _timed(cmd: list, env: dict | None = None) -> tuple[float, float]:
    """(CPU-seconds of the child, wall seconds) of one command, one thread (``env``: more
    environment variables)."""
    import os
    import resource
    import subprocess

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                   env={**os.environ, "OMP_NUM_THREADS": "1", **(env or {})})
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime), wall


def jobs(args) -> int:
    """Per-seed cost of whole train and evaluate jobs, one process per seed against one
    process for all seeds (see the module docstring)."""
    import sys
    import tempfile
    from pathlib import Path

    from peda.workflow.plan import Plan
    from peda.workflow.stages import evaluate_precision

    if not args.dataset:
        raise SystemExit("--jobs needs --dataset (a real dataset .h5)")
    repo = Path(__file__).resolve().parents[1]
    # The one-process evaluation runs as the default workflow does (its --precision).
    workflow = Plan.from_file(repo / "config" / "config.yaml", repo)
    methods = args.methods or ["morvs_p", "bc_p", "modt_p", "cql_p"]
    py = [sys.executable, "-m", "peda"]
    seeds = [str(s) for s in args.seeds]
    lattices = [(int(d), int(e)) for d, e in (x.split("x") for x in args.lattices)]
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        rtg = tmp / "rtg.json"
        _timed(py + ["fit-rtg", "--dataset", args.dataset, "--out", str(rtg)])
        print(f"# {Path(args.dataset).name}, seeds {' '.join(seeds)}; per seed: CPU-s / wall-s")
        print("| method | steps | train, a process per seed | train, one process | "
              "speed-up (CPU) | " + " | ".join(
                  f"evaluate {d}div x {e}ep, per seed / one" for d, e in lattices) + " |")
        print("|---|---:|---|---|---:|" + "---|" * len(lattices))
        for m in methods:
            base = py + ["train", "--method", m, "--dataset", args.dataset, "--rtg", str(rtg),
                         "--threads", "1", "--no-progress", "--set",
                         f"steps={BASELINE_STEPS.get(m, 1000)}", *sum((["--set", o] for o in
                                                              config_sets(args, m)), [])]
            solo = [_timed(base + ["--seed", s, "--out", str(tmp / "solo" / m / f"seed{s}")])
                    for s in seeds]
            solo_cpu, solo_wall = (sum(x[i] for x in solo) / len(seeds) for i in (0, 1))
            cpu, wall = _timed(base + ["--seeds", *seeds, "--out",
                                       str(tmp / "one" / m / "seed{seed}")])
            cpu, wall = cpu / len(seeds), wall / len(seeds)
            dirs = [str(tmp / "one" / m / f"seed{s}") for s in seeds]
            precision = evaluate_precision(workflow, m)
            workflow_precision = ["--precision", precision] if precision else []
            cells = []
            for d, e in lattices:
                ev = py + ["evaluate", "--divisions", str(d), "--episodes", str(e),
                           "--no-progress"]
                es = [_timed(ev + ["--policy", p, "--out", str(tmp / "ev" / f"{m}_{d}_{e}_{i}.json")])
                      for i, p in enumerate(dirs)]
                e_cpu = sum(x[0] for x in es) / len(seeds)
                e_wall = sum(x[1] for x in es) / len(seeds)
                o_cpu, o_wall = _timed(ev + workflow_precision + ["--policy", *dirs, "--out", *[
                    str(tmp / "ev1" / f"{m}_{d}_{e}_{i}.json") for i in range(len(dirs))]])
                cells.append(f"{e_cpu:.1f} / {e_wall:.1f} -> {o_cpu / len(seeds):.1f} / "
                             f"{o_wall / len(seeds):.1f}")
            print(f"| {m} | {BASELINE_STEPS.get(m, 1000)} | {solo_cpu:.1f} / {solo_wall:.1f} | "
                  f"{cpu:.1f} / {wall:.1f} | {solo_cpu / cpu:.2f}x | " + " | ".join(cells)
                  + " |", flush=True)
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--env", default="MO-Hopper-v2")
    ap.add_argument("--dataset", default=None, help="a real dataset .h5 instead of synthetic")
    ap.add_argument("--methods", nargs="*", default=None)
    ap.add_argument("--config", default="config/config.yaml",
                    help="the workflow config whose method values are timed")
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--steps", type=int, default=None, help="timed steps (default: per method)")
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--device", default="cpu")
    ap.add_argument("--act-rows", type=int, default=2505,
                    help="also time policy.act on this many rows (0: skip; 2505 = 501 x 5)")
    ap.add_argument("--json", default=None, help="write the rows to this JSON file")
    ap.add_argument("--jobs", action="store_true",
                    help="time whole peda train / evaluate processes per seed (needs --dataset)")
    ap.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    ap.add_argument("--stack-ab", action="store_true",
                    help="time the seeds' learners alone against one seed-stacked learner")
    ap.add_argument("--bf16-ab", action="store_true",
                    help="time fp32 against bf16 autocast in one process, interleaved")
    ap.add_argument("--queries-ab", action="store_true",
                    help="MODT: time the last block on the state tokens only against every token")
    ap.add_argument("--lattices", nargs="*", default=["20x2", "50x3"],
                    help="--jobs: evaluation lattices as DIVISIONSxEPISODES")
    args = ap.parse_args(argv)
    if args.jobs:
        return jobs(args)

    import torch

    from peda import datasets
    from peda.methods import METHODS

    torch.set_num_threads(args.threads)
    ds = datasets.load(args.dataset) if args.dataset else synthetic_dataset(args.env)
    if args.stack_ab:
        return stack_ab(args, ds)
    if args.bf16_ab:
        return bf16_ab(args, ds)
    if args.queries_ab:
        return queries_ab(args, ds)
    methods = args.methods or ["modt_p", "modt", "morvs_p", "morvs", "bc_p", "bc", "cql_p", "cql"]
    rows = []
    print(f"# {ds.env_id}, {args.config}, {args.threads} thread(s), {args.device}, "
          f"torch {torch.__version__}, {platform.processor() or platform.machine()}")
    print("| method | hidden | batch | bf16 | steps/s | samples/s | sampling | run steps | est. run s "
          f"| act ms ({args.act_rows} rows) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for m in methods:
        if m not in METHODS:
            raise SystemExit(f"unknown method {m!r}; known: {', '.join(sorted(METHODS))}")
        from peda.methods import get_method

        big = get_method(m).make_config(config_sets(args, m)).hidden >= 512
        slow = m.startswith("modt") or big and m.startswith("cql")
        n = args.steps or (10 if slow and big else 30 if slow else 200)
        r = measure(m, ds, args.config, config_sets(args, m), n, args.warmup, args.device,
                    act_rows=args.act_rows)
        rows.append(r)
        print(f"| {m} | {r['hidden']} | {r['batch']} | {r['bf16']} | {r['steps_per_s']:.1f} | "
              f"{r['samples_per_s']:.0f} | {100 * r['sample_share']:.0f}% | {r['run_steps']} | "
              f"{r['est_run_s']:.1f} | "
              f"{'-' if r['act_ms'] is None else format(r['act_ms'], '.1f')} |", flush=True)
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"env": ds.env_id, "threads": args.threads, "rows": rows}, f, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
