"""Evaluation speed against raw ``mj_step`` on one core.

For each environment, in the same run: the raw rate (one MjData, ``mj_step`` x frame_skip,
no Python env around it) and the rate of :func:`peda.evaluate.evaluate_policy` (BatchedEnv
lockstep over points x episodes, one batched policy call per env step, returns
bookkeeping all included) for

* ``mlp``: the behaviour ensemble as a policy (:class:`peda.behavior.policy.BehaviorPolicy`, 64-64
  tanh MLPs, a random-weight ensemble of the paper's size, expert action rule);
* ``modt_p`` (and any ``--methods``): a freshly initialised policy artifact of that method
  (one training step on a synthetic dataset, so the network is the real one; its speed
  does not depend on the weights), when ``peda.methods`` / ``peda.train`` are available.

Env steps are the steps actually taken (finished episodes are not counted). Target: the
MLP evaluation at >= 50 % of raw on one core.

    python benchmarks/eval_speed.py [--envs MO-HalfCheetah-v2 MO-Hopper-v2] [--points 51]
        [--episodes 5] [--max-steps 200] [--methods modt_p morvs_p]
        [--config config/config.yaml]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")  # one core, as the target says

import numpy as np  # noqa: E402

from peda.envs import get_task  # noqa: E402
from peda.behavior.policy import BehaviorPolicy  # noqa: E402
from peda.evaluate import evaluate_policy  # noqa: E402
from _raw import PAPER_ENSEMBLE, random_ensemble, raw_rate  # noqa: E402  (benchmarks/_raw.py)



def method_policy(method: str, env_id: str, config: str, tmp: str):
    """A real policy artifact of ``method`` after one training step (the real network, with
    the workflow config ``config``'s values for the expert data of ``env_id``; its speed does
    not depend on the weights)."""
    from peda.datasets import Dataset
    from peda.methods import load_policy
    from peda.methods.data import env_action_bounds
    from peda.train import Trainer
    from peda.workflow.config import hyperparameter_layers, read_config_file, resolve_layers

    task = get_task(env_id)
    low, high = env_action_bounds(env_id)
    rng = np.random.default_rng(0)
    n_traj, length = 8, 50
    N = n_traj * length
    starts = np.arange(n_traj, dtype=np.int64) * length
    rew = rng.normal(size=(N, task.n_obj))
    term = np.zeros(N, bool)
    term[starts + length - 1] = True
    ds = Dataset(env_id, rng.normal(size=(N, task.obs_dim)).astype(np.float32),
                 rng.uniform(low, high, (N, low.shape[0])).astype(np.float32), rew, term,
                 np.zeros(N, bool), rng.dirichlet(np.ones(task.n_obj), n_traj),
                 np.add.reduceat(rew, starts, axis=0), np.full(n_traj, length, np.int64), starts,
                 np.zeros(n_traj, np.int64), np.arange(n_traj, dtype=np.int64),
                 np.zeros((n_traj, task.obs_dim), np.float32), {"name": "synthetic"})
    out = os.path.join(tmp, method)
    sets = resolve_layers(hyperparameter_layers(read_config_file(config), method, env_id,
                                                "expert"))
    tr = Trainer(method, ds, None, 0, out, {**sets, "steps": 1}, "cpu", 1, False, False)
    tr.run()
    return load_policy(out), tr.cfg


def eval_rate(policy, env_id: str, points: int, episodes: int,
              max_steps: int) -> tuple[float, int, float]:
    """(env steps/s, env steps, wall seconds) of one lattice evaluation."""
    n_obj = get_task(env_id).n_obj
    rng = np.random.default_rng(1)
    prefs = rng.dirichlet(np.ones(n_obj), size=points)
    targets = 1000.0 * prefs
    t0 = time.perf_counter()
    res = evaluate_policy(policy, env_id, prefs, targets, episodes, seed=0, progress=False,
                          max_episode_steps=max_steps)
    dt = time.perf_counter() - t0
    steps = int(res.lengths.sum())
    return steps / dt, steps, dt


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", nargs="+", default=["MO-HalfCheetah-v2", "MO-Hopper-v2"])
    ap.add_argument("--points", type=int, default=51, help="preference points")
    ap.add_argument("--episodes", type=int, default=5)
    ap.add_argument("--max-steps", type=int, default=200, help="episode cap (speed only)")
    ap.add_argument("--methods", nargs="*", default=["modt_p"],
                    help="policy-artifact methods to time besides the MLP ensemble")
    ap.add_argument("--config", default="config/config.yaml",
                    help="the workflow config whose method values the policies have")
    ap.add_argument("--raw-seconds", type=float, default=3.0)
    args = ap.parse_args()
    import torch

    torch.set_num_threads(1)
    print(f"one thread; {args.points} points x {args.episodes} episodes = "
          f"{args.points * args.episodes} envs in lockstep, episodes capped at {args.max_steps}")
    print("| env | policy | raw mj_step steps/s | eval steps/s | eval / raw | env steps |")
    print("|---|---|---:|---:|---:|---:|")
    for env_id in args.envs:
        raw = raw_rate(env_id, args.raw_seconds)
        ens = random_ensemble(env_id, PAPER_ENSEMBLE.get(env_id, 100))
        rate, steps, _ = eval_rate(BehaviorPolicy(ens, "expert"), env_id, args.points,
                                   args.episodes, args.max_steps)
        print(f"| {env_id} | MLP ensemble ({ens.n_policies} x 64-64) | {raw:,.0f} | {rate:,.0f} | "
              f"{rate / raw:.0%} | {steps:,} |", flush=True)
        for method in args.methods:
            try:
                with tempfile.TemporaryDirectory() as tmp:
                    pol, cfg = method_policy(method, env_id, args.config, tmp)
                    rate, steps, _ = eval_rate(pol, env_id, args.points, args.episodes,
                                               args.max_steps)
            except ImportError as e:
                print(f"| {env_id} | {method} | - | skipped ({e}) | - | - |")
                continue
            print(f"| {env_id} | {method} ({args.config}, hidden {cfg.hidden}) | {raw:,.0f} | "
                  f"{rate:,.0f} | {rate / raw:.0%} | {steps:,} |", flush=True)


if __name__ == "__main__":
    main()
