"""Shattered and trimmed variants of a dataset (``docs/datasets.md``; MODULI 2024, whose
Shattered and Narrow datasets they are).

Trajectories are ordered by the first component of their preference (a stable sort, ties
kept in index order). **Shattered** deletes 30 % of them as 3 holes of 10 % each, evenly
spaced so that the four kept pieces are equal (17.5 % each): kept | hole | kept | hole |
kept | hole | kept. **Trimmed** (MODULI's Narrow) deletes 15 % at each end and keeps the
middle 70 %.
The kept trajectories stay in their original order. Evaluation still covers the whole
simplex, so these datasets measure generalisation to preferences the data lacks.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from peda.vocab import VARIANTS

GENERATOR = "peda.variants"
GENERATOR_VERSION = 1
SHATTERED_HOLES = 3
SHATTERED_HOLE_FRACTION = 0.10
TRIMMED_END_FRACTION = 0.15


def _round(x: float) -> int:
    return int(np.floor(x + 0.5))  # half up, not Python's half-to-even


def removed_ranges(kind: str, n: int) -> list[tuple[int, int]]:
    """Half-open ranges of sorted positions that ``kind`` deletes from ``n`` trajectories."""
    if kind not in VARIANTS:
        raise ValueError(f"unknown variant {kind!r}; expected one of {', '.join(VARIANTS)}")
    if kind == "trimmed":
        cut = _round(TRIMMED_END_FRACTION * n)
        return [(0, cut), (n - cut, n)] if cut else []
    hole = _round(SHATTERED_HOLE_FRACTION * n)
    kept_total = n - SHATTERED_HOLES * hole
    ranges = []
    for j in range(1, SHATTERED_HOLES + 1):
        # The j-th hole starts after j kept pieces of kept_total / 4 each (rounded once,
        # from the cumulative position, so the pieces differ by at most one trajectory).
        start = _round(j * kept_total / (SHATTERED_HOLES + 1)) + (j - 1) * hole
        ranges.append((start, start + hole))
    return [r for r in ranges if r[1] > r[0]]


def variant_indices(kind: str, preferences: np.ndarray) -> tuple[np.ndarray, list[tuple[int, int]]]:
    """Kept trajectory indices (ascending) and the removed sorted-position ranges."""
    prefs = np.asarray(preferences, dtype=np.float64)
    n = prefs.shape[0]
    order = np.argsort(prefs[:, 0], kind="stable")
    ranges = removed_ranges(kind, n)
    keep = np.ones(n, bool)
    for a, b in ranges:
        keep[a:b] = False
    return np.sort(order[keep]), ranges


def make_variant(ds, kind: str, source: str | None = None):
    """The ``kind`` variant of dataset ``ds`` (a new :class:`Dataset`), meta recorded."""
    from peda.datasets import content_hash

    kept, ranges = variant_indices(kind, ds.preferences)
    if kept.size == 0:
        raise ValueError(f"the {kind} variant of a {ds.n_traj}-trajectory dataset is empty")
    order = np.sort(ds.preferences[:, 0])
    out = ds.subset(kept)
    src_meta = ds.meta
    name = src_meta.get("name")
    meta = {k: src_meta[k] for k in ("env_id", "quality", "dist", "dist_label", "seed",
                                    "generator", "generator_version") if k in src_meta}
    meta.update({
        "name": f"{name}_{kind}" if name else None,
        "variant": kind, "n_traj": out.n_traj, "n_steps": out.n_steps,
        "mean_length": out.n_steps / out.n_traj,
        "variant_generator": GENERATOR, "variant_generator_version": GENERATOR_VERSION,
        "source": {"name": name, "file": source, "content_hash": src_meta.get("content_hash"),
                   "recomputed_content_hash": content_hash(ds), "n_traj": ds.n_traj},
        # The first-preference intervals the holes cut out, for plots and reports.
        "removed_pref0_intervals": [[float(order[a]), float(order[b - 1])] for a, b in ranges],
        "removed_sorted_positions": [list(r) for r in ranges],
        "source_meta": {k: src_meta[k] for k in ("config", "behavior") if k in src_meta},
    })
    out.meta = meta
    out.meta["content_hash"] = content_hash(out)
    return out


def write_variant(kind: str, dataset: str | os.PathLike, out: str | os.PathLike,
                  command: list[str] | None = None) -> Path:
    """Load ``dataset``, derive the ``kind`` variant and save it to ``out`` atomically."""
    from peda.datasets import load, save
    from peda.provenance import provenance

    if kind not in VARIANTS:
        raise ValueError(f"unknown variant {kind!r}; expected one of {', '.join(VARIANTS)}")
    ds = load(dataset)
    v = make_variant(ds, kind, source=str(dataset))
    # No time or host in the file: the same input gives the same bytes (as for a collected
    # dataset), so Snakemake's checksum and DVC's hash see no change on a rerun.
    v.meta["provenance"] = provenance(command, inputs={"dataset": dataset}, run_specific=False)
    out = Path(out)
    if out.is_dir():
        raise ValueError(f"output path {out} is a directory")
    try:
        return save(v, out)
    except OSError as e:
        from peda.provenance import path_os_error

        raise path_os_error(e, out) from None


def add_cli(sub) -> None:
    p = sub.add_parser("variant", help="derive the shattered or trimmed variant of a dataset",
                       description="Sort by the first preference component and delete "
                                   "3 x 10 % (shattered) or 15 % at each end (trimmed).")
    p.add_argument("--kind", required=True, choices=VARIANTS)
    p.add_argument("--dataset", required=True, help="input .h5")
    p.add_argument("--out", required=True, help="output .h5")
    p.set_defaults(func=_variant_cmd)


def _variant_cmd(args) -> int:
    import sys

    print(write_variant(args.kind, args.dataset, args.out, command=sys.argv))
    return 0
