"""Cost of checking a dataset when it is read (docs/faults.md, "Datasets").

Writes a Hopper-shaped dataset of ``--n-traj`` trajectories (lengths up to 500, the
paper's cut) with ``peda.datasets.save`` to a temporary directory, then times, best of
``--repeat`` on this process's CPU clock (one core):

* reading every field; ``load`` without the content-hash check (read + validate); the hash
  alone; ``load`` as the stages call it (read + validate + hash);
* ``verify_file`` (the streamed check ``peda dataset-stats`` makes) against reading only
  ``lengths`` and ``returns`` (what it read before).

    python benchmarks/dataset_load.py [--n-traj 200] [--repeat 7]
"""

from __future__ import annotations

import argparse
import os
import tempfile
import time
from pathlib import Path

for _v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import numpy as np  # noqa: E402

from peda import datasets as D  # noqa: E402

ENV_ID, OBS_DIM, ACT_DIM, N_OBJ, MAX_STEPS = "MO-Hopper-v2", 11, 3, 2, 500


def synthetic(n_traj: int, seed: int = 0) -> D.Dataset:
    rng = np.random.default_rng(seed)
    lengths = rng.integers(MAX_STEPS // 2, MAX_STEPS + 1, size=n_traj).astype(np.int64)
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    n = int(lengths.sum())
    rew = rng.normal(size=(n, N_OBJ))
    last = starts + lengths - 1
    term, tout = np.zeros(n, bool), np.zeros(n, bool)
    term[last[lengths < MAX_STEPS]] = True
    tout[last[lengths == MAX_STEPS]] = True
    return D.Dataset(ENV_ID, rng.normal(size=(n, OBS_DIM)).astype(np.float32),
                     rng.uniform(-1, 1, (n, ACT_DIM)).astype(np.float32), rew, term, tout,
                     rng.dirichlet(np.ones(N_OBJ), n_traj), np.add.reduceat(rew, starts, axis=0),
                     lengths, starts, np.zeros(n_traj, np.int64), np.arange(n_traj),
                     rng.normal(size=(n_traj, OBS_DIM)).astype(np.float32), {})


def best_ms(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t0 = time.process_time()
        fn()
        times.append(time.process_time() - t0)
    return 1e3 * min(times)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n-traj", type=int, default=200)
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    ds = synthetic(args.n_traj)
    with tempfile.TemporaryDirectory() as tmp:
        path = D.save(ds, Path(tmp) / f"{ENV_ID}_{args.n_traj}_expert_uniform.h5")
        arrays = D.read_fields(path, D.ALL_FIELDS, check_finite=False)[2]
        rows = {
            "read every field": lambda: D.read_fields(path, D.ALL_FIELDS, check_finite=False),
            "load without the hash check": lambda: D.load(path, validate=False).validate(),
            "content hash alone": lambda: D.content_hash(arrays),
            "load (read + validate + hash)": lambda: D.load(path),
            "verify_file (dataset-stats)": lambda: D.verify_file(path),
            "read lengths + returns only": lambda: D.read_fields(path, ("lengths", "returns")),
        }
        print(f"{args.n_traj} trajectories, {ds.n_steps} steps, "
              f"{path.stat().st_size / 1e6:.1f} MB on disk")
        for name, fn in rows.items():
            print(f"{name:32s} {best_ms(fn, args.repeat):8.1f} ms")


if __name__ == "__main__":
    main()
