"""``peda train-behavior`` and ``peda behavior-report``."""

from __future__ import annotations

import argparse
import dataclasses
import math
import types

from peda.vocab import ENV_IDS


def add_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train-behavior", help="train (or resume) a PPO behaviour ensemble",
                       description="Train, or resume, the PGMORL-style PPO ensemble of one "
                                   "environment and write it to OUT/ENV. A setting left out "
                                   "keeps the environment's own (its module's behavior=).")
    p.add_argument("--env", required=True, choices=ENV_IDS, metavar="ENV",
                   help=f"environment id: {', '.join(ENV_IDS)}")
    _config_flags(p)
    p.add_argument("--run", default=None, metavar="NAME",
                   help="train only this extra run of the env (WORK/ENV@NAME; its module's "
                        "behavior_runs=); default: the main run, then every extra run")
    p.add_argument("--work-dir", default="data/behavior_train",
                   help="checkpoints and the archive (resumable; unpacked from WORK.tar.gz "
                        "where it does not exist)")
    p.add_argument("--out", default="data/behavior", help="ensembles are written to OUT/ENV")
    p.add_argument("--build-only", action="store_true",
                   help="only rebuild the ensemble from the existing archive")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_train)

    r = sub.add_parser("behavior-report", help="write data/behavior/REPORT.md and front plots")
    r.add_argument("--root", default="data/behavior")
    r.add_argument("--envs", nargs="*", default=None)
    r.add_argument("--work-dir", default="data/behavior_train",
                   help="training state for the training curves (unpacked from WORK.tar.gz "
                        "where it does not exist; skipped where both are absent)")
    r.set_defaults(func=_report)

    k = sub.add_parser("behavior-pack", help="pack the behaviour work directory into one archive",
                       description="Write WORK.tar.gz from the work directory WORK, the one file "
                                   "that ships the training state; train-behavior and "
                                   "behavior-report unpack it where WORK does not exist.")
    k.add_argument("--work-dir", default="data/behavior_train",
                   help="the work directory to pack (default: %(default)s)")
    k.set_defaults(func=_pack)


def _weight(text: str) -> list[float]:
    try:
        w = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"bad weight {text!r}: expected numbers like 0.8,0.2")
    if not all(math.isfinite(x) for x in w) or min(w) < 0 or abs(sum(w) - 1.0) > 1e-6:
        raise argparse.ArgumentTypeError(f"bad weight {text!r}: entries must be finite, >= 0 "
                                          "and sum to 1")
    return w


def _config_flags(p: argparse.ArgumentParser) -> None:
    """One flag per :class:`BehaviorConfig` field (``--n-envs`` for ``n_envs``), typed by
    the field; every default is None, so a flag left out keeps the env's own setting."""
    import typing

    from peda.behavior.settings import BehaviorConfig

    hints = typing.get_type_hints(BehaviorConfig)
    for f in dataclasses.fields(BehaviorConfig):
        if f.name == "env_id":
            continue
        flag, hint = "--" + f.name.replace("_", "-"), hints[f.name]
        kw = {"default": None, "dest": f.name,
              "help": f"{f.metadata.get('help', '')} (base default: {f.default})"}
        if typing.get_origin(hint) in (typing.Union, types.UnionType):   # X | None
            hint = next(a for a in typing.get_args(hint) if a is not type(None))
        origin, args = typing.get_origin(hint), typing.get_args(hint)
        if hint is bool:
            kw["action"] = argparse.BooleanOptionalAction
        elif hint in (int, float, str):
            kw["type"] = hint
        elif origin is list and args == (list[float],):       # a list of weights
            kw.update(nargs="+", type=_weight, metavar="W1,W2[,W3]")
        elif origin is list and args == (float,):             # one weight
            kw.update(type=_weight, metavar="W1,W2[,W3]")
        elif origin is tuple and args[:1] == (int,):
            kw.update(nargs="+", type=int)
        else:
            raise TypeError(f"BehaviorConfig.{f.name}: no command-line form for {hint}")
        p.add_argument(flag, **kw)


#: Flag -> (test, what it must be); checked before any work starts, so a bad value is one
#: line and leaves no work directory behind (docs/faults.md).
_POSITIVE_INT = (lambda v: v > 0, "a positive integer")
_FLAG_RULES = {
    "steps_per_weight": _POSITIVE_INT, "snapshot_every": _POSITIVE_INT,
    "round_steps": _POSITIVE_INT, "n_envs": _POSITIVE_INT, "n_steps": _POSITIVE_INT,
    "batch_size": _POSITIVE_INT, "n_epochs": _POSITIVE_INT, "max_policies": _POSITIVE_INT,
    "eval_episodes": _POSITIVE_INT,
    "seed": (lambda v: v >= 0, "a non-negative integer"),
    "gamma": (lambda v: 0 < v <= 1, "in (0, 1]"),
    "learning_rate": (lambda v: v > 0, "a positive number"),
    "clip_range": (lambda v: v > 0, "a positive number"),
    "max_grad_norm": (lambda v: v > 0, "a positive number"),
    "ent_coef": (lambda v: v >= 0, "a non-negative number"),
    "vf_coef": (lambda v: v >= 0, "a non-negative number"),
    "log_std_init": (lambda v: True, "a number"),
    "gae_lambda": (lambda v: 0 <= v <= 1, "in [0, 1]"),
    "torch_threads": _POSITIVE_INT,
}


def check_flags(flags: dict) -> None:
    """Raise ``ValueError`` naming the first flag whose value cannot train: any NaN or
    infinity, and any value outside its rule in :data:`_FLAG_RULES`. ``None`` means "the
    env's default" and is not checked."""
    for name, v in flags.items():
        if v is None or isinstance(v, bool):
            continue
        ok, what = _FLAG_RULES.get(name, (lambda v: True, "a number"))
        if isinstance(v, float) and not math.isfinite(v) or \
                isinstance(v, (int, float)) and not ok(v):
            raise ValueError(f"--{name.replace('_', '-')} must be {what}, got {v!r}")


def _train(args) -> int:
    """Train the run(s), then build the ensemble from the main run and its extra runs.

    The flags set the run being trained: the main run by default (after which every extra
    run resumes at its own declared settings), or the extra run named by ``--run``.
    """
    from peda.behavior.train import BehaviorConfig, BehaviorTrainer, extra_runs, main_trainer

    flags = {}
    for f in dataclasses.fields(BehaviorConfig):
        value = getattr(args, f.name, None)
        # argparse gives a list for nargs="+"; a tuple-typed field keeps its type.
        flags[f.name] = tuple(value) if isinstance(f.default, tuple) and value else value
    flags.pop("env_id")
    check_flags(flags)
    if not args.build_only:  # the env, --run and the weights' shape, before any work starts
        BehaviorConfig.for_env(args.env, run=args.run, **flags).weight_grid()
    progress = not args.no_progress
    if args.build_only:
        main_trainer(args.env, args.work_dir, args.out,
                     max_policies=args.max_policies).build_ensemble()
        return 0
    if args.run is not None:
        cfg = BehaviorConfig.for_env(args.env, run=args.run, **flags)
        BehaviorTrainer(cfg, args.work_dir, args.out, run=args.run).train(progress, build=False)
        main_trainer(args.env, args.work_dir, args.out).build_ensemble()
        return 0
    trainer = BehaviorTrainer(BehaviorConfig.for_env(args.env, **flags), args.work_dir, args.out)
    extra = list(extra_runs(args.env))
    trainer.train(progress, build=not extra)
    for run in extra:
        BehaviorTrainer(BehaviorConfig.for_env(args.env, run=run), args.work_dir, args.out,
                        run=run).train(progress, build=False)
    if extra:
        trainer.build_ensemble()
    return 0


def _report(args) -> int:
    from peda.behavior.report import write_report

    path = write_report(args.root, args.envs, args.work_dir)
    print(path)
    return 0


def _pack(args) -> int:
    from peda.behavior.train import pack_work_dir

    print(pack_work_dir(args.work_dir))
    return 0


def main(argv=None) -> int:
    """``python -m peda.behavior.cli ...``: the behaviour commands on their own.

    Long training jobs use this entry point so they do not import (or depend on) any other
    stage's module.
    """
    from peda.cli import OneLineErrorParser, run_stage

    parser = OneLineErrorParser(prog="python -m peda.behavior.cli")
    sub = parser.add_subparsers(dest="command", required=True)
    add_cli(sub)
    args = parser.parse_args(argv)
    return run_stage(args, args.command)


if __name__ == "__main__":
    raise SystemExit(main())
