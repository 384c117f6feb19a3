"""Does bf16 autocast keep the results? One method, seeds trained fp32 and bf16 (same
seeds, same data), each evaluated on the same lattice; HV as a share of B's.

    python benchmarks/bf16_quality.py --dataset data/d4morl/MO-Hopper-v2/MO-Hopper-v2_200_expert_uniform.h5 \
        --steps 1000 10000

B is the shipped behaviour ensemble (``data/behavior``) with the dataset's quality,
evaluated on the same lattice and reset seeds (``peda.evaluate.evaluate_behavior``).
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--dataset", required=True)
    p.add_argument("--method", default="morvs_p")
    p.add_argument("--steps", type=int, nargs="+", default=[1000])
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--divisions", type=int, default=50)
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--behavior-dir", default="data/behavior")
    a = p.parse_args(argv)

    import torch

    from peda import datasets
    from peda.behavior.ensemble import load_ensemble
    from peda.evaluate import evaluate_behavior, evaluate_seeds, lattice, load_result
    from peda.rtg import RTGRegressor
    from peda.training.seeds import train_seeds

    torch.set_num_threads(1)
    ds = datasets.load(a.dataset)
    quality = "amateur" if "amateur" in Path(a.dataset).stem else "expert"
    ens = load_ensemble(ds.env_id, root=a.behavior_dir)
    b = evaluate_behavior(ens, quality, lattice(ds.n_obj, a.divisions), a.episodes, progress=False)
    hv_b = b.metrics()["hypervolume"]
    rtg = RTGRegressor.fit_dataset(ds)
    print(f"# {a.method} on {Path(a.dataset).name}, seeds {a.seeds}, lattice "
          f"{b.n_points} x {a.episodes}; HV % of B per seed")
    print("| steps | fp32 | bf16 | mean fp32 | mean bf16 |\n|---:|---|---|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for steps in a.steps:
            shares = {}
            for bf in ("false", "true"):
                out = Path(tmp) / f"{steps}_{bf}"
                dirs = train_seeds(a.method, a.dataset, rtg, a.seeds, str(out / "seed{seed}"),
                                   overrides=[f"steps={steps}", f"bf16={bf}"], device="cpu",
                                   threads=1, progress=False)
                res = evaluate_seeds(dirs, [out / f"eval{s}.json" for s in a.seeds],
                                     a.divisions, a.episodes, progress=False)
                shares[bf] = [100 * load_result(r, arrays=False)[0]["metrics"]["hypervolume"]
                              / hv_b for r in res]
            f = lambda v: ", ".join(f"{x:.1f}" for x in v)  # noqa: E731
            print(f"| {steps} | {f(shares['false'])} | {f(shares['true'])} | "
                  f"{np.mean(shares['false']):.1f} | {np.mean(shares['true']):.1f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
