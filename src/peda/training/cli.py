"""``peda train``: one method on one dataset, one seed or several (paper sections 5-6)."""

from __future__ import annotations

import sys


def add_cli(sub) -> None:
    p = sub.add_parser("train", help="train one PEDA method on one dataset",
                       description="Train a PEDA method (paper sections 5-6) and write "
                                   "OUT/policy.json, OUT/model.safetensors, OUT/train_log.csv.")
    p.add_argument("--method", required=True,
                   help="modt_p, modt, morvs_p, morvs, bc_p, bc, cql_p, cql (or a discovered one)")
    p.add_argument("--dataset", required=True, help="dataset .h5")
    p.add_argument("--rtg", default=None, help="RTG regressor JSON (peda fit-rtg)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--seeds", type=int, nargs="+", default=None,
                   help="train these seeds in one process (stacked where the method allows; "
                        "--out then needs a {seed} placeholder)")
    p.add_argument("--out", required=True,
                   help="output directory (with --seeds: a pattern such as DIR/seed{seed})")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="KEY=VALUE",
                   help="a config field over the method's dataclass default, the paper's "
                        "value (repeatable), e.g. --set steps=500")
    p.add_argument("--device", default="auto", help="auto (CUDA when present), cpu or cuda")
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint")
    p.add_argument("--tensorboard", action="store_true",
                   help="also write the logged rows as TensorBoard scalars to OUT/tensorboard/ "
                        "(needs the tensorboard package; train_log.csv stays the record)")
    p.set_defaults(func=_cli_train)


def _cli_train(args) -> int:
    from peda.training.seeds import train_seeds

    from peda.paths import seed_out_dirs
    from peda.provenance import check_writable, refuse_output_over_input

    seeds = args.seeds if args.seeds is not None else [args.seed]
    # Before the data is read and any step runs: each seed's directory can be written and
    # is not one of the inputs (docs/faults.md).
    outs = seed_out_dirs(seeds, args.out)
    refuse_output_over_input([("--out", o) for o in outs],
                             [("--dataset", args.dataset, True)]
                             + ([("--rtg", args.rtg, True)] if args.rtg else []))
    for o in outs:
        check_writable(o / "policy.json")
    dirs = train_seeds(args.method, args.dataset, args.rtg, seeds, args.out,
                       overrides=args.overrides, device=args.device,
                       threads=args.threads, progress=not args.no_progress,
                       resume=not args.no_resume, tensorboard=args.tensorboard)
    print(f"{', '.join(map(str, dirs))}: {args.method} trained, seed"
          f"{'s' if len(seeds) > 1 else ''} {' '.join(map(str, seeds))}", file=sys.stderr)
    return 0
