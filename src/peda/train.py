"""The shared trainer of every PEDA method, and the ``peda train`` / ``peda fit-rtg`` commands.

Paper section 5 ("Training": random mini-batches, MSE on actions) and Appendix E (steps,
warm-up); the methods themselves live in :mod:`peda.methods`. The trainer adds:

* seeding and CPU determinism: ``torch.manual_seed(seed)`` for initialisation and dropout,
  a separate CPU ``torch.Generator`` for batch indices; same inputs + seed + thread count
  -> bit-identical ``model.safetensors`` on CPU;
* device ``auto`` (CUDA when present), a configurable number of torch threads;
* a tqdm progress bar and a loss log ``train_log.csv`` (``step,loss,lr,...,time_s``;
  ``dvc plots`` reads it with ``x: step``);
* checkpoints in ``OUT/checkpoint/state.pt`` every ``checkpoint_every`` steps holding the
  networks, optimisers, schedulers, both RNG states and the log so far (loaded with
  ``torch.load(weights_only=True)``); a run started again on the same inputs resumes from
  it and ends with the same weights as an uninterrupted run; a finished run removes it.

Outputs (docs/methods.md "Policy artifact"): ``OUT/model.safetensors``, ``OUT/policy.json``,
``OUT/train_log.csv`` (and ``OUT/checkpoint/`` while a run is unfinished).
"""

from __future__ import annotations

import csv
import io
import os
import shutil
import sys
import time
from pathlib import Path

import numpy as np

# torch is imported inside the functions: `peda --help` and the other stages build this
# module's parser and should not pay for importing torch.

CHECKPOINT_DIR = "checkpoint"
CHECKPOINT = f"{CHECKPOINT_DIR}/state.pt"
LOG = "train_log.csv"


def resolve_device(device: str = "auto"):
    import torch

    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if device not in ("cpu", "cuda") and not device.startswith("cuda:"):
        raise ValueError(f"unknown device {device!r}; expected auto, cpu or cuda")
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise ValueError("device cuda requested but CUDA is not available")
    return torch.device(device)


class Trainer:
    """Train ``method`` on ``dataset`` (a path or a :class:`peda.datasets.Dataset`).

    ``rtg``: an :class:`peda.rtg.RTGRegressor`, a path to one, or ``None`` (the artifact
    then carries no regressor; the evaluator must supply targets). ``overrides``:
    ``["key=value", ...]`` or a dict, typed by the method's config dataclass.
    """

    def __init__(self, method: str, dataset, rtg=None, seed: int = 0, out_dir=None,
                 overrides=None, profile: str = "default", device: str = "auto",
                 threads: int | None = None, progress: bool = True, resume: bool = True):
        import torch

        import peda.datasets as datasets
        from peda.methods import get_method
        from peda.methods.data import Normaliser, TrainData, check_dataset_env, env_action_bounds
        from peda.rtg import RTGRegressor, dataset_hash

        if out_dir is None:
            raise ValueError("an output directory is required")
        self.spec = get_method(method)
        self.out = Path(out_dir)
        self.seed = int(seed)
        self.progress, self.resume = progress, resume
        if threads is not None:
            if threads < 1:
                raise ValueError(f"threads must be >= 1, got {threads}")
            torch.set_num_threads(int(threads))
        self.device = resolve_device(device)

        if isinstance(dataset, (str, os.PathLike)):
            self.dataset_path = Path(dataset)
            ds = datasets.load(self.dataset_path)
            self.data_hash = dataset_hash(ds, self.dataset_path)
        else:
            ds = dataset
            ds.validate("dataset")
            self.dataset_path = None
            self.data_hash = ds.meta.get("content_hash") or _arrays_hash(ds)
        if ds.n_traj < 1:
            raise ValueError("dataset has no trajectories")
        check_dataset_env(ds)
        self.ds = ds
        self.rtg_path = None
        if isinstance(rtg, (str, os.PathLike)):
            self.rtg_path = Path(rtg)
            rtg = RTGRegressor.load(self.rtg_path)
        if rtg is not None:
            if rtg.env_id and rtg.env_id != ds.env_id:
                raise ValueError(f"RTG regressor is for {rtg.env_id}, dataset is {ds.env_id}")
            if rtg.n_obj != ds.n_obj:
                raise ValueError(f"RTG regressor has {rtg.n_obj} objectives, dataset {ds.n_obj}")
        self.rtg = rtg
        self.cfg = self.spec.make_config(ds.env_id, profile, overrides)
        self.profile = profile
        low, high = env_action_bounds(ds.env_id)
        # The method's normalisation choices (BaseConfig.state_norm, reward_norm; docs/methods.md
        # "Normalisation"), recorded in the artifact with the statistics they gave.
        self.norm = Normaliser.from_dataset(ds, low, high, self.cfg.state_norm,
                                            self.cfg.reward_norm)
        self.data = TrainData(ds, self.norm, self.device)

    # --- the run -----------------------------------------------------------------------
    def run(self, stop_at: int | None = None, on_step=None) -> Path:
        """Train to ``cfg.steps`` (or stop after ``stop_at`` steps, checkpointed, as if
        killed there) and write the artifact; returns the output directory.

        ``on_step(step, learner)``, when given, is called after every update (the budget
        study evaluates snapshots there, :mod:`peda.budget`); it must leave the global
        torch RNG as it found it, or the run would no longer match an unhooked one."""
        import torch

        torch.manual_seed(self.seed)
        gen = torch.Generator().manual_seed(_sampler_seed(self.seed))
        learner = self.spec.learner_cls(self.cfg, self.data, self.device)
        step, log, acc, n_acc = 0, [], {}, 0
        if self.resume:
            step, log, acc, n_acc = self._load_checkpoint(learner, gen)

        def save(step: int, acc: dict, n_acc: int) -> None:
            self._save_checkpoint(learner, gen, step, log, acc, n_acc)

        learner.train(True)
        step = _train_loop(self, lambda: learner.update(learner.sample(gen)), step, stop_at,
                           [log], acc, n_acc, save, f"{self.spec.name} {self.ds.env_id}",
                           None if on_step is None else (lambda k: on_step(k, learner)))
        self._write_log(log)
        if step >= self.cfg.steps:
            self._export(learner, step, log)
            # A finished artifact needs no resume state; keeping it would make a rerun (say,
            # after a code change) "resume" at the last step and re-export the old weights.
            shutil.rmtree(self.out / CHECKPOINT_DIR, ignore_errors=True)
        return self.out

    # --- checkpoints -------------------------------------------------------------------
    def _identity(self) -> dict:
        return {"method": self.spec.name, "seed": self.seed, "data_hash": self.data_hash,
                "config": self.cfg.weights_dict()}

    def _save_checkpoint(self, learner, gen, step: int, log: list, acc: dict, n_acc: int) -> None:
        # The partial loss sums go along so a resumed run logs the same rows.
        _write_state(self.out / CHECKPOINT, {
            "step": step, "identity": _jsonable(self._identity()), "learner": learner.state_dict(),
            "sampler_rng": gen.get_state(), "log": log, "n_acc": n_acc,
            "acc": {k: v.detach().cpu() for k, v in acc.items()}, **_rng_state(self.device)})

    def _load_checkpoint(self, learner, gen) -> tuple:
        state = _read_state(self.out / CHECKPOINT, _jsonable(self._identity()), self.device,
                            "method, seed, dataset or config")
        if state is None:
            return 0, [], {}, 0
        learner.load_state_dict(state["learner"])
        gen.set_state(state["sampler_rng"].cpu())
        acc = {k: v.to(self.device) for k, v in state.get("acc", {}).items()}
        return int(state["step"]), list(state["log"]), acc, int(state.get("n_acc", 0))

    # --- outputs -----------------------------------------------------------------------
    def _write_log(self, log: list) -> None:
        from peda.provenance import write_text_atomic

        keys = ["step", "loss", "lr"]
        for row in log:
            keys += [k for k in row if k not in keys and k != "time_s"]
        keys.append("time_s")
        buf = io.StringIO()
        w = csv.DictWriter(buf, fieldnames=keys, lineterminator="\n", extrasaction="ignore")
        w.writeheader()
        for row in log:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) and k != "time_s" else v)
                        for k, v in row.items()})
        write_text_atomic(self.out / LOG, buf.getvalue())

    def for_seed(self, seed: int, out_dir) -> "Trainer":
        """A trainer of another seed sharing this one's loaded dataset, regressor and config."""
        import copy

        other = copy.copy(self)
        other.seed, other.out = int(seed), Path(out_dir)
        return other

    def _export(self, learner, step: int, log: list, tensors: dict | None = None,
                extra: dict | None = None) -> None:
        from peda.methods import save_policy

        if tensors is None:
            learner.train(False)
            tensors = learner.export()
        save_policy(self.out, self.policy_meta(learner, step, log, extra), tensors)

    def policy_meta(self, learner, step: int, log: list, extra: dict | None = None) -> dict:
        """``policy.json``'s fields for the learner's weights after ``step`` updates."""
        import torch

        from peda.provenance import provenance

        ds = self.ds
        return {
            "method": self.spec.name, "display": self.spec.display, "env_id": ds.env_id,
            "dims": {"obs_dim": ds.obs_dim, "act_dim": ds.act_dim, "n_obj": ds.n_obj},
            "config": self.cfg.to_dict(), "profile": self.profile,
            "normalisation": self.norm.to_json(),
            "rtg": self.rtg.to_json() if self.rtg is not None else None,
            "data": {"name": ds.meta.get("name") or (self.dataset_path.stem if self.dataset_path
                                                      else ""),
                     "hash": self.data_hash, "n_traj": ds.n_traj, "n_steps": ds.n_steps},
            "steps": step, "seed": self.seed, "optimizer": f"AdamW ({learner.optimizer_kind})",
            "final_loss": log[-1]["loss"] if log else None,
            "train_time_s": log[-1]["time_s"] if log else None,
            "provenance": provenance(
                inputs={k: v for k, v in (("dataset", self.dataset_path), ("rtg", self.rtg_path))
                        if v is not None},
                config=self.cfg.to_dict(), device=str(self.device),
                torch_threads=torch.get_num_threads()),
            **(extra or {}),
        }


def _sampler_seed(seed: int) -> int:
    """Seed of a run's batch-index generator: apart from ``seed`` itself, which seeds the
    initialisation and dropout (global torch RNG), so the two streams do not coincide."""
    return int(seed) + 1_000_003


def _train_loop(first: "Trainer", update, step: int, stop_at: int | None, logs: list,
                acc: dict, n_acc: int, save, desc: str, on_step=None) -> int:
    """The training loop of :meth:`Trainer.run` (``logs`` holds one log) and of
    :func:`_run_stacked` (one log per seed; the update's values are then per-seed vectors).

    Runs ``update()`` from ``step`` to ``cfg.steps`` (or ``stop_at``), sums its values
    between log rows (as tensors: no device sync per step on CUDA), appends each seed's
    means every ``log_every`` steps and at the last step, and calls ``save(step, acc,
    n_acc)`` every ``checkpoint_every`` steps (default a fifth of the run) and where it
    stops. Returns the step reached."""
    import torch
    from tqdm.auto import tqdm

    cfg = first.cfg
    every = cfg.checkpoint_every or max(1, cfg.steps // 5)
    end = cfg.steps if stop_at is None else min(cfg.steps, int(stop_at))
    t0 = time.perf_counter()
    elapsed0 = logs[0][-1]["time_s"] if logs[0] else 0.0
    bar = tqdm(total=cfg.steps, initial=step, disable=not first.progress, desc=desc,
               unit="step", leave=False, dynamic_ncols=True)
    try:
        while step < end:
            out = update()
            step += 1
            if on_step is not None:
                on_step(step)
            for k, v in out.items():
                v = v.detach().float() if isinstance(v, torch.Tensor) else torch.tensor(float(v))
                acc[k] = acc[k] + v.to(acc[k].device) if k in acc else v
            n_acc += 1
            if step % cfg.log_every == 0 or step == cfg.steps:
                t = round(elapsed0 + time.perf_counter() - t0, 3)
                # A scalar (the lr) is every seed's; a vector has one entry per seed.
                means = {k: [x / n_acc for x in v.reshape(-1).tolist()] for k, v in acc.items()}
                for s, log in enumerate(logs):
                    log.append({"step": step, **{k: m[0] if len(m) == 1 else m[s]
                                                 for k, m in means.items()}, "time_s": t})
                acc, n_acc = {}, 0
                bar.set_postfix(loss=f"{logs[0][-1]['loss']:.4g}")
            bar.update(1)
            if step % every == 0 or step == end:
                save(step, acc, n_acc)
    finally:
        bar.close()
    return step


def _rng_state(device) -> dict:
    import torch

    state = {"torch_rng": torch.get_rng_state()}
    if device.type == "cuda":
        state["cuda_rng"] = torch.cuda.get_rng_state(device)
    return state


def _write_state(path: Path, state: dict) -> None:
    import torch

    from peda.provenance import write_bytes_atomic

    buf = io.BytesIO()
    torch.save(state, buf)
    write_bytes_atomic(path, buf.getvalue())


def _read_state(path: Path, identity: dict, device, what: str) -> dict | None:
    """The checkpoint at ``path`` (None if there is none) with the global RNG restored from
    it; a one-line error if it is unreadable or was made by another run (``what`` names
    what has to match)."""
    import torch

    if not path.is_file():
        return None
    try:
        state = torch.load(path, map_location=device, weights_only=True)
    except Exception as e:  # a truncated or foreign file: say which, do not guess
        raise ValueError(f"checkpoint {path} is unreadable ({type(e).__name__}); delete it "
                         "to start afresh") from None
    if state.get("identity") != identity:
        raise ValueError(f"checkpoint {path} was made with another {what}; delete it (or "
                         "pass --no-resume) to start afresh")
    torch.set_rng_state(state["torch_rng"].cpu())
    if "cuda_rng" in state and device.type == "cuda":
        torch.cuda.set_rng_state(state["cuda_rng"].cpu(), device)
    return state


def _jsonable(d: dict) -> dict:
    """Identity records compare equal after a round trip through the checkpoint."""
    import json

    return json.loads(json.dumps(d, sort_keys=True))


def _arrays_hash(ds) -> str:
    import hashlib

    h = hashlib.sha256(ds.env_id.encode())
    for name, a in ds.arrays().items():
        h.update(name.encode())
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


def train(method: str, dataset, rtg, seed: int, out_dir, **kwargs) -> Path:
    """Function form of :class:`Trainer`: ``train(...)`` == ``Trainer(...).run()``."""
    stop_at = kwargs.pop("stop_at", None)
    return Trainer(method, dataset, rtg, seed, out_dir, **kwargs).run(stop_at=stop_at)


# --- several seeds in one process ------------------------------------------------------
STACKED_CHECKPOINT = f"{CHECKPOINT_DIR}/stacked.pt"


def train_seeds(method: str, dataset, rtg, seeds, out, *, stack: bool = True,
                stop_at: int | None = None, **kwargs) -> list[Path]:
    """Train ``method`` on ``dataset`` for every seed of ``seeds`` in this one process and
    write each seed's artifact to its own directory (``out``: see
    :func:`peda.paths.seed_out_dirs`), the same files :class:`Trainer` writes.

    The dataset, regressor and environment checks are loaded once. With ``stack`` (the
    default) a method whose learner is ``stackable`` (MORvS(P), MORvS, BC(P), BC) trains
    all seeds as one seed-stacked network (:class:`peda.methods.nets.StackedMLP`): each
    seed keeps its own initialisation (``torch.manual_seed(seed)``, as alone) and its own
    batch stream; dropout masks come from one stream seeded by the seed list. Same
    inputs and seeds -> same bytes on CPU; an interrupted run resumes from
    ``OUT(first seed)/checkpoint/stacked.pt`` to the same weights. The weights are not
    bit-identical to training each seed alone (a batched matmul rounds differently);
    docs/methods.md "Trainer" says by how much. Other methods (MODT, CQL) train one seed
    after another, each exactly as :class:`Trainer` alone.
    """
    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("no seeds given")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds repeat: {seeds}")
    from peda.paths import seed_out_dirs

    dirs = seed_out_dirs(seeds, out)
    first = Trainer(method, dataset, rtg, seeds[0], dirs[0], **kwargs)
    trainers = [first] + [first.for_seed(s, d) for s, d in zip(seeds[1:], dirs[1:])]
    if stack and len(trainers) > 1 and getattr(first.spec.learner_cls, "stackable", False):
        if _run_stacked(trainers, stop_at):
            return dirs
    for t in trainers:
        t.run(stop_at=stop_at)
    return dirs


def _stack_seed(seeds: list[int]) -> int:
    """Seed of the shared dropout stream of a seed-stacked run (depends on all its seeds)."""
    return int(np.random.SeedSequence([0xD809, *seeds]).generate_state(1)[0])


def _run_stacked(trainers: list, stop_at: int | None) -> bool:
    """Train ``trainers`` (one per seed, same method, data and config) as one stacked run;
    False (nothing written) if the method's actor cannot be stacked."""
    import torch

    from peda.methods.base import StackedLearner
    from peda.methods.nets import StackedMLP

    first = trainers[0]
    cfg, spec, seeds = first.cfg, first.spec, [t.seed for t in trainers]
    learners = []
    for t in trainers:
        # As Trainer.run: the seed, then the sampler, then the networks.
        torch.manual_seed(t.seed)
        learners.append(spec.learner_cls(cfg, t.data, t.device))
    if not StackedMLP.supports(learners[0].nets["actor"]) or set(learners[0].nets) != {"actor"}:
        return False
    gens = [torch.Generator().manual_seed(_sampler_seed(s)) for s in seeds]
    torch.manual_seed(_stack_seed(seeds))
    sl = StackedLearner(learners)
    identity = _jsonable({"method": spec.name, "seeds": seeds, "data_hash": first.data_hash,
                          "config": cfg.weights_dict()})
    ckpt = first.out / STACKED_CHECKPOINT
    step, logs, acc, n_acc = 0, [[] for _ in seeds], {}, 0
    state = (_read_state(ckpt, identity, first.device, "method, seeds, dataset or config")
             if first.resume else None)
    if state is not None:
        sl.load_state_dict(state["learner"])
        for g, st in zip(gens, state["sampler_rng"]):
            g.set_state(st.cpu())
        step, n_acc = int(state["step"]), int(state["n_acc"])
        logs = [list(x) for x in state["logs"]]
        acc = {k: v.to(first.device) for k, v in state["acc"].items()}

    def save(step: int, acc: dict, n_acc: int) -> None:
        _write_state(ckpt, {"step": step, "identity": identity, "learner": sl.state_dict(),
                            "sampler_rng": [g.get_state() for g in gens], "logs": logs,
                            "acc": {k: v.detach().cpu() for k, v in acc.items()},
                            "n_acc": n_acc, **_rng_state(first.device)})

    sl.train(True)
    step = _train_loop(first, lambda: sl.update(sl.sample(gens)), step, stop_at, logs, acc,
                       n_acc, save, f"{spec.name} {first.ds.env_id} x{len(seeds)} seeds")
    for t, log in zip(trainers, logs):
        t._write_log(log)
    if step >= cfg.steps:
        sl.train(False)
        for s, (t, log) in enumerate(zip(trainers, logs)):
            t._export(sl, step, log, tensors=sl.seed_export(s),
                      extra={"trained_with_seeds": seeds})
        for t in trainers:
            shutil.rmtree(t.out / CHECKPOINT_DIR, ignore_errors=True)
    return True


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    from peda.rtg import add_cli as add_rtg

    add_rtg(sub)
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
                   help="override a config field (repeatable), e.g. --set steps=500")
    p.add_argument("--profile", choices=("default", "paper"), default="default",
                   help="default: CPU-sized budgets; paper: Appendix E sizes and steps")
    p.add_argument("--device", default="auto", help="auto (CUDA when present), cpu or cuda")
    p.add_argument("--threads", type=int, default=None, help="torch CPU threads")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--no-resume", action="store_true", help="ignore an existing checkpoint")
    p.set_defaults(func=_cli_train)


def _cli_train(args) -> int:
    seeds = args.seeds if args.seeds is not None else [args.seed]
    dirs = train_seeds(args.method, args.dataset, args.rtg, seeds, args.out,
                       overrides=args.overrides, profile=args.profile, device=args.device,
                       threads=args.threads, progress=not args.no_progress,
                       resume=not args.no_resume)
    print(f"{', '.join(map(str, dirs))}: {args.method} trained, seed"
          f"{'s' if len(seeds) > 1 else ''} {' '.join(map(str, seeds))}", file=sys.stderr)
    return 0
