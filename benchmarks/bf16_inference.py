"""Does acting under bf16 keep a trained policy's results, and what does it save? The
artifacts of a workflow run, each evaluated in float32 and under bf16 autocast (same
lattice, same reset seeds), HV as a share of the run's B, and the CPU-seconds of both.

    python benchmarks/bf16_inference.py --root . --methods modt_p modt      # a default run
    python benchmarks/bf16_inference.py --datasets MO-Ant-v2_200_expert_uniform --timing

The lattice of each dataset is the one its stored B result used (``results/eval/behavior``),
so the shares are comparable with the run's tables. Roll-outs are cached under ``--cache``
(one JSON per seed and precision), so an interrupted study resumes. ``--timing`` also rolls
each job out once more in each precision, interleaved, and reports the CPU-seconds of the
whole ``evaluate_seeds`` call (environment stepping included, one thread).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np


def divisions_of(record: dict) -> int:
    """The lattice step of a stored result (its provenance records it)."""
    return int(record["provenance"]["config"]["divisions"])


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--root", default=".", help="a workflow run (results/models, results/eval)")
    p.add_argument("--methods", nargs="+", default=["modt_p", "modt"])
    p.add_argument("--datasets", nargs="+", default=None,
                   help="dataset names (default: every one the run has for the methods)")
    p.add_argument("--cache", default="/tmp/bf16_inference")
    p.add_argument("--timing", action="store_true")
    a = p.parse_args(argv)

    import torch

    from peda.evaluate import evaluate_seeds

    torch.set_num_threads(1)
    root, cache = Path(a.root), Path(a.cache)
    rows = ["| method | dataset | HV % of B, fp32 (per seed) | bf16 (per seed) | mean fp32 | "
            "mean bf16 |", "|---|---|---|---|---:|---:|"]
    timing = ["| method | dataset | fp32 CPU-s | bf16 CPU-s | speed-up |", "|---|---|---:|---:|---:|"]
    diffs = []
    for method in a.methods:
        names = a.datasets or sorted(d.name for d in (root / "results/models" / method).iterdir()
                                     if d.is_dir())
        for name in names:
            dirs = sorted((root / "results/models" / method / name).glob("seed*"))
            b_json = root / "results/eval/behavior" / f"{name}.json"
            if not dirs or not b_json.is_file():
                continue
            b = json.loads(b_json.read_text())
            div, eps = divisions_of(b), int(b["episodes"])
            share = {}
            for precision in ("fp32", "bf16"):
                outs = [cache / method / name / precision / f"{d.name}.json" for d in dirs]
                if not all(o.is_file() for o in outs):
                    evaluate_seeds(dirs, outs, divisions=div, episodes=eps, progress=False,
                                   precision=precision)
                share[precision] = [100 * json.loads(o.read_text())["metrics"]["hypervolume"]
                                    / b["metrics"]["hypervolume"] for o in outs]
            f, h = share["fp32"], share["bf16"]
            diffs.append(np.mean(h) - np.mean(f))
            rows.append(f"| {method} | {name} | {', '.join(f'{x:.1f}' for x in f)} | "
                        f"{', '.join(f'{x:.1f}' for x in h)} | {np.mean(f):.1f} | "
                        f"{np.mean(h):.1f} |")
            print(rows[-1], flush=True)
            if a.timing:
                cpu = {"fp32": [], "bf16": []}
                for _ in range(2):
                    for precision in cpu:
                        outs = [cache / "timing" / f"{d.name}.json" for d in dirs]
                        t0 = time.process_time()
                        evaluate_seeds(dirs, outs, divisions=div, episodes=eps, progress=False,
                                       precision=precision)
                        cpu[precision].append(time.process_time() - t0)
                f32, b16 = np.mean(cpu["fp32"]), np.mean(cpu["bf16"])
                timing.append(f"| {method} | {name} | {f32:.1f} | {b16:.1f} | {f32 / b16:.2f}x |")
                print(timing[-1], flush=True)
    print("\n".join(rows))
    if diffs:
        print(f"\nmean bf16 - fp32 over {len(diffs)} jobs: {np.mean(diffs):+.2f} points "
              f"(min {min(diffs):+.1f}, max {max(diffs):+.1f})")
    if a.timing:
        print("\n" + "\n".join(timing))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
