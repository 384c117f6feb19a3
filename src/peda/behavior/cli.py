"""``peda train-behavior`` and ``peda behavior-report``."""

from __future__ import annotations

import argparse
import math


def add_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train-behavior", help="train (or resume) a PPO behaviour ensemble",
                       description="Train, or resume, the PGMORL-style PPO ensemble of one "
                                   "environment and write it to OUT/ENV.")
    p.add_argument("--env", required=True, help="environment id, e.g. MO-Hopper-v2")
    p.add_argument("--steps-per-weight", type=int, default=None)
    p.add_argument("--snapshot-every", type=int, default=None)
    p.add_argument("--round-steps", type=int, default=None,
                   help="train all weights in rounds of this many steps each")
    p.add_argument("--n-envs", type=int, default=None)
    p.add_argument("--n-steps", type=int, default=None)
    p.add_argument("--batch-size", type=int, default=None)
    p.add_argument("--gamma", type=float, default=None)
    p.add_argument("--n-epochs", type=int, default=None)
    p.add_argument("--learning-rate", type=float, default=None)
    p.add_argument("--clip-range", type=float, default=None)
    p.add_argument("--ent-coef", type=float, default=None)
    p.add_argument("--max-grad-norm", type=float, default=None)
    p.add_argument("--vf-coef", type=float, default=None)
    p.add_argument("--log-std-init", type=float, default=None,
                   help="initial log-std of the policy's action noise (SB3 default 0)")
    p.add_argument("--norm-reward", action=argparse.BooleanOptionalAction, default=None,
                   help="scale rewards by the running return std (default: on, except where "
                        "the env's settings say otherwise)")
    p.add_argument("--weights", nargs="+", default=None, metavar="W1,W2[,W3]",
                   help="train these preference weights instead of the env's PGMORL grid")
    p.add_argument("--max-policies", type=int, default=None)
    p.add_argument("--eval-episodes", type=int, default=None)
    p.add_argument("--seed", type=int, default=None)
    p.add_argument("--run", default=None, metavar="NAME",
                   help="train only this extra run of the env (WORK/ENV@NAME; see EXTRA_RUNS in "
                        "peda.behavior.train); default: the main run, then every extra run")
    p.add_argument("--work-dir", default="data/behavior_train",
                   help="checkpoints and the archive (resumable)")
    p.add_argument("--out", default="data/behavior", help="ensembles are written to OUT/ENV")
    p.add_argument("--build-only", action="store_true",
                   help="only rebuild the ensemble from the existing archive")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_train)

    r = sub.add_parser("behavior-report", help="write data/behavior/REPORT.md and front plots")
    r.add_argument("--root", default="data/behavior")
    r.add_argument("--envs", nargs="*", default=None)
    r.add_argument("--work-dir", default="data/behavior_train",
                   help="training state for the training curves (skipped where absent)")
    r.set_defaults(func=_report)


def _weight(text: str) -> list[float]:
    try:
        w = [float(x) for x in text.split(",")]
    except ValueError:
        raise ValueError(f"bad weight {text!r}: expected numbers like 0.8,0.2") from None
    if not all(math.isfinite(x) for x in w) or min(w) < 0 or abs(sum(w) - 1.0) > 1e-6:
        raise ValueError(f"bad weight {text!r}: entries must be finite, >= 0 and sum to 1")
    return w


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
    from peda.behavior.train import EXTRA_RUNS, BehaviorConfig, BehaviorTrainer, main_trainer

    flags = dict(
        steps_per_weight=args.steps_per_weight, snapshot_every=args.snapshot_every,
        round_steps=args.round_steps,
        n_envs=args.n_envs, n_steps=args.n_steps, batch_size=args.batch_size, gamma=args.gamma,
        norm_reward=args.norm_reward, n_epochs=args.n_epochs, learning_rate=args.learning_rate,
        clip_range=args.clip_range, ent_coef=args.ent_coef, max_grad_norm=args.max_grad_norm,
        vf_coef=args.vf_coef, log_std_init=args.log_std_init,
        weights=None if args.weights is None else [_weight(w) for w in args.weights],
        max_policies=args.max_policies, eval_episodes=args.eval_episodes, seed=args.seed)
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
    extra = list(EXTRA_RUNS.get(args.env, {}))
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


def main(argv=None) -> int:
    """``python -m peda.behavior.cli ...``: the behaviour commands on their own.

    Long training jobs use this entry point so they do not import (or depend on) any other
    stage's module.
    """
    from peda.cli import run_stage

    parser = argparse.ArgumentParser(prog="python -m peda.behavior.cli")
    sub = parser.add_subparsers(dest="command", required=True)
    add_cli(sub)
    args = parser.parse_args(argv)
    return run_stage(args, args.command)


if __name__ == "__main__":
    raise SystemExit(main())
