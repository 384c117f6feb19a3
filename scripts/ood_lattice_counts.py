"""How many lattice points MODULI's rule makes OOD, per environment, quality and variant of a
config's ``ood:`` block, on the main grid's lattice and on the ood target's (``ood.eval``):
the table of docs/evaluation.md "Out-of-distribution preferences".

    PYTHONPATH=src python scripts/ood_lattice_counts.py [--config config/config.yaml]
        [--data-dir data/d4morl]

Reads the complete datasets' preferences (collected as the workflow collects them: ``peda
collect``); the removed preferences come from the variants' construction on them
(:func:`peda.ood.dropped_w1`), so the variant files need not exist. A dataset that is
absent is reported as such.
"""

from __future__ import annotations

import argparse
from pathlib import Path


def main() -> int:
    from peda.datasets import read_verified
    from peda.envs import get_task
    from peda.ood import dropped_w1, ood_mask, ood_region
    from peda.preferences import simplex_grid
    from peda.workflow.plan import Plan
    from peda.workflow.stages import divisions

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--config", default="config/config.yaml")
    p.add_argument("--data-dir", default="data/d4morl")
    args = p.parse_args()
    plan = Plan.from_file(args.config, check_methods=False)
    if plan.ood is None:
        raise SystemExit(f"{args.config} has no ood: block")
    variants = plan.ood["variants"]
    print("| environment | quality | " + " | ".join(
        f"{v} (main / ood lattice)" for v in variants) + " | points (main / ood) |")
    print("|---|---|" + "---:|" * (len(variants) + 1))
    for ds in plan.ood_front_datasets():
        path = Path(args.data_dir) / ds.env / f"{ds.name}.h5"
        if not path.is_file():
            print(f"| {ds.env} | {ds.quality} | " + " | ".join("absent" for _ in variants)
                  + " | |")
            continue
        _, _, arrays = read_verified(str(path), ("preferences",))
        n_obj = get_task(ds.env).n_obj
        grids = [simplex_grid(n_obj, divisions(plan, ds.env, e))
                 for e in (plan.config["eval"], plan.ood_protocol)]
        cells = []
        for v in variants:
            region = ood_region(dropped_w1(v, arrays["preferences"]))
            cells.append(" / ".join(str(int(ood_mask(g, region).sum())) for g in grids))
        print(f"| {ds.env} | {ds.quality} | " + " | ".join(cells)
              + f" | {len(grids[0])} / {len(grids[1])} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
