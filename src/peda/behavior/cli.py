"""``peda train-behavior`` and ``peda behavior-report``."""

from __future__ import annotations

import argparse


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
    p.add_argument("--max-policies", type=int, default=None)
    p.add_argument("--eval-episodes", type=int, default=None)
    p.add_argument("--seed", type=int, default=None)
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


def _train(args) -> int:
    from peda.behavior.train import BehaviorConfig, BehaviorTrainer

    cfg = BehaviorConfig.for_env(
        args.env, steps_per_weight=args.steps_per_weight, snapshot_every=args.snapshot_every,
        round_steps=args.round_steps,
        n_envs=args.n_envs, n_steps=args.n_steps, batch_size=args.batch_size, gamma=args.gamma,
        norm_reward=args.norm_reward, n_epochs=args.n_epochs, learning_rate=args.learning_rate,
        clip_range=args.clip_range, ent_coef=args.ent_coef, max_grad_norm=args.max_grad_norm,
        vf_coef=args.vf_coef, log_std_init=args.log_std_init,
        max_policies=args.max_policies, eval_episodes=args.eval_episodes, seed=args.seed)
    trainer = BehaviorTrainer(cfg, args.work_dir, args.out)
    if args.build_only:
        trainer.build_ensemble()
    else:
        trainer.train(progress=not args.no_progress)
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
    import sys

    parser = argparse.ArgumentParser(prog="python -m peda.behavior.cli")
    sub = parser.add_subparsers(dest="command", required=True)
    add_cli(sub)
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except (ValueError, FileNotFoundError, KeyError) as e:
        print(f"{args.command}: error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
