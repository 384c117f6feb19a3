"""The shared trainer of every PEDA method: its loop.

Paper section 5 ("Training": random mini-batches, MSE on actions) and Appendix E (steps,
warm-up); the methods themselves live in :mod:`peda.methods`, and the trainer's other
parts in :mod:`peda.training` (its inputs and device, checkpoints, the artifact it
exports, several seeds in one process, ``peda train``). The loop adds:

* seeding and CPU determinism: ``torch.manual_seed(seed)`` for initialisation and dropout,
  a separate CPU ``torch.Generator`` for batch indices; same inputs + seed + thread count
  -> bit-identical ``model.safetensors`` on CPU;
* a tqdm progress bar and a loss log, with ``tensorboard`` also as TensorBoard scalars
  (:mod:`peda.training.export`);
* a checkpoint every ``checkpoint_every`` steps (:mod:`peda.training.checkpoint`); a run
  started again on the same inputs resumes from it and ends with the same weights as an
  uninterrupted run; a finished run removes it.

Outputs (docs/methods.md "Policy artifact"): ``OUT/model.safetensors``, ``OUT/policy.json``,
``OUT/train_log.csv`` (and ``OUT/checkpoint/`` while a run is unfinished).
"""

from __future__ import annotations

import math
import time
from pathlib import Path

# torch is imported inside the functions: `peda --help` and the other stages should not
# pay for importing torch.


class Trainer:
    """Train ``method`` on ``dataset`` (a path or a :class:`peda.datasets.Dataset`).

    ``rtg``: an :class:`peda.rtg.RTGRegressor`, a path to one, or ``None`` (the artifact
    then carries no regressor; the evaluator must supply targets). ``overrides``:
    ``["key=value", ...]`` or a dict, typed by the method's config dataclass.
    """

    def __init__(self, method: str, dataset, rtg=None, seed: int = 0, out_dir=None,
                 overrides=None, device: str = "auto",
                 threads: int | None = None, progress: bool = True, resume: bool = True,
                 tensorboard: bool = False):
        from peda.methods import get_method
        from peda.methods.data import Normaliser, TrainData, env_action_bounds
        from peda.training.inputs import load_inputs, resolve_device, set_threads

        if out_dir is None:
            raise ValueError("an output directory is required")
        self.spec = get_method(method)
        self.out = Path(out_dir)
        self.seed = int(seed)
        self.progress, self.resume = progress, resume
        self.tensorboard = bool(tensorboard)
        if self.tensorboard:
            from peda.training.export import tensorboard_writer

            tensorboard_writer()   # a missing package is one line before any training
        set_threads(threads)
        self.device = resolve_device(device)
        inputs = load_inputs(dataset, rtg)
        self.ds, self.data_hash, self.dataset_path = (inputs.ds, inputs.data_hash,
                                                      inputs.dataset_path)
        self.rtg, self.rtg_path = inputs.rtg, inputs.rtg_path
        self.cfg = self.spec.make_config(overrides)
        low, high = env_action_bounds(self.ds.env_id)
        # The method's normalisation choices (BaseConfig.state_norm, reward_norm; docs/methods.md
        # "Normalisation"), recorded in the artifact with the statistics they gave.
        self.norm = Normaliser.from_dataset(self.ds, low, high, self.cfg.state_norm,
                                            self.cfg.reward_norm)
        self.data = TrainData(self.ds, self.norm, self.device)

    def for_seed(self, seed: int, out_dir) -> "Trainer":
        """A trainer of another seed sharing this one's loaded dataset, regressor and config."""
        import copy

        other = copy.copy(self)
        other.seed, other.out = int(seed), Path(out_dir)
        return other

    def identity(self) -> dict:
        """What a checkpoint of this run must have been made with to be resumed."""
        from peda.training.checkpoint import jsonable

        return jsonable({"method": self.spec.name, "seed": self.seed,
                         "data_hash": self.data_hash, "config": self.cfg.weights_dict()})

    def run(self, stop_at: int | None = None, on_step=None) -> Path:
        """Train to ``cfg.steps`` (or stop after ``stop_at`` steps, checkpointed, as if
        killed there) and write the artifact; returns the output directory.

        ``on_step(step, learner)``, when given, is called after every update (the budget
        study evaluates snapshots there, :mod:`peda.budget`); it must leave the global
        torch RNG as it found it, or the run would no longer match an unhooked one."""
        import torch

        from peda.training import checkpoint, export

        torch.manual_seed(self.seed)
        gen = torch.Generator().manual_seed(sampler_seed(self.seed))
        learner = self.spec.learner_cls(self.cfg, self.data, self.device)
        ckpt, identity = self.out / checkpoint.CHECKPOINT, self.identity()
        step, log, acc, n_acc = 0, [], {}, 0
        if self.resume:
            step, log, acc, n_acc = checkpoint.load_run(ckpt, identity, learner, gen,
                                                        self.device)

        def save(step: int, acc: dict, n_acc: int) -> None:
            checkpoint.save_run(ckpt, identity, learner, gen, step, log, acc, n_acc,
                                self.device)

        learner.train(True)
        step = train_loop(self, lambda: learner.update(learner.sample(gen)), step, stop_at,
                          [log], acc, n_acc, save, f"{self.spec.name} {self.ds.env_id}",
                          None if on_step is None else (lambda k: on_step(k, learner)),
                          weights=learner.nets.parameters)
        export.write_log(self.out, log, self.tensorboard)
        if step >= self.cfg.steps:
            export.export(self, learner, step, log)
            checkpoint.remove(self.out)
        return self.out


def sampler_seed(seed: int) -> int:
    """Seed of a run's batch-index generator: apart from ``seed`` itself, which seeds the
    initialisation and dropout (global torch RNG), so the two streams do not coincide."""
    return int(seed) + 1_000_003


class TrainingDiverged(ValueError):
    """The loss or the weights turned non-finite: the run stops before it writes anything
    more (no checkpoint of the diverged state, no artifact, no log)."""


class _Divergence:
    """Watches a run for a non-finite logged value (the loss, and whatever else the update
    returns) at every step, and for non-finite weights wherever the loop syncs anyway (a
    log row, a checkpoint, the end).

    On the CPU each step's values are tested at once; on another device the test stays
    there, as tensors (no sync per step on CUDA): the first step whose values are not all
    finite, and those values, are kept until :meth:`check` reads them. A non-finite
    gradient makes AdamW's weights NaN, so it shows in the weights (and in the next step's
    loss)."""

    def __init__(self, weights, step: int):
        self.weights = weights
        self.first = None          # the first bad step (on a device: a tensor, -1 while none)
        self.values = None         # tensors: the logged values at that step
        self.checked = step        # the last step whose weights were seen finite

    def observe(self, step: int, out: dict) -> None:
        import torch

        if self.first is not None and not isinstance(self.first, torch.Tensor):
            return   # already diverged (on the CPU): check() reports the first step
        # The logged floats (the lr) come from the config, which check() keeps finite.
        tensors = [v for v in out.values() if isinstance(v, torch.Tensor)]
        if not tensors:
            return
        if all(v.device.type == "cpu" and v.dim() <= 1 for v in tensors):
            # No device to wait for: test now, as Python floats (no tensor op per step).
            if not all(_finite(v.tolist()) for v in tensors):
                self.first = step
                self.values = {k: v.detach().clone() for k, v in out.items()
                               if isinstance(v, torch.Tensor)}
            return
        tensors = {k: v.detach() for k, v in out.items() if isinstance(v, torch.Tensor)}
        bad = torch.stack([~torch.isfinite(v).all() for v in tensors.values()]).any()
        if self.first is None:
            self.first = torch.full((), -1, dtype=torch.int64, device=bad.device)
            self.values = {k: v.clone() for k, v in tensors.items()}
        new = bad & (self.first < 0)
        self.first = torch.where(new, torch.full_like(self.first, step), self.first)
        self.values = {k: torch.where(new, v, self.values[k]) for k, v in tensors.items()}

    def check(self, step: int) -> None:
        """Raise :class:`TrainingDiverged` naming the step and the values, if the run has
        diverged by ``step``."""
        import torch

        if self.first is not None and int(self.first) >= 0:   # a step, or its tensor
            at = int(self.first)
            vals = ", ".join(f"{k} {_fmt(v)}" for k, v in self.values.items())
            raise TrainingDiverged(f"training diverged at step {at}: {vals} (not finite); "
                                   f"no artifact was written (a checkpoint before it is "
                                   f"kept): lower lr, set grad_clip, or check the dataset")
        if self.weights is not None and step > self.checked:
            with torch.no_grad():
                ok = all(bool(torch.isfinite(p).all()) for p in self.weights())
            if not ok:
                raise TrainingDiverged(f"training diverged between step {self.checked} and "
                                       f"step {step}: the weights are not finite (a non-finite "
                                       f"gradient); no artifact was written (a checkpoint "
                                       f"before it is kept): lower lr, set grad_clip, or "
                                       f"check the dataset")
            self.checked = step


def _finite(x) -> bool:
    """Whether a scalar's or a vector's ``tolist()`` is all finite."""
    return all(map(math.isfinite, x)) if isinstance(x, list) else math.isfinite(x)


def _fmt(v) -> str:
    vals = v.detach().float().reshape(-1).tolist()
    return f"{vals[0]:.4g}" if len(vals) == 1 else "[" + ", ".join(f"{x:.4g}" for x in vals) + "]"


def train_loop(first: Trainer, update, step: int, stop_at: int | None, logs: list,
               acc: dict, n_acc: int, save, desc: str, on_step=None, weights=None) -> int:
    """The training loop of :meth:`Trainer.run` (``logs`` holds one log) and of a
    seed-stacked run (:mod:`peda.training.seeds`: one log per seed; the update's values
    are then per-seed vectors).

    Runs ``update()`` from ``step`` to ``cfg.steps`` (or ``stop_at``), sums its values
    between log rows (as tensors: no device sync per step on CUDA), appends each seed's
    means every ``log_every`` steps and at the last step, and calls ``save(step, acc,
    n_acc)`` every ``checkpoint_every`` steps (default a fifth of the run) and where it
    stops. Returns the step reached.

    A non-finite value of the update, or non-finite ``weights()`` (the learner's
    parameters), raises :class:`TrainingDiverged` before the next log row or checkpoint
    (:class:`_Divergence`)."""
    import torch
    from tqdm.auto import tqdm

    cfg = first.cfg
    every = cfg.checkpoint_every or max(1, cfg.steps // 5)
    end = cfg.steps if stop_at is None else min(cfg.steps, int(stop_at))
    t0 = time.perf_counter()
    elapsed0 = logs[0][-1]["time_s"] if logs[0] else 0.0
    bar = tqdm(total=cfg.steps, initial=step, disable=not first.progress, desc=desc,
               unit="step", leave=False, dynamic_ncols=True)
    watch = _Divergence(weights, step)
    try:
        while step < end:
            out = update()
            step += 1
            watch.observe(step, out)
            if on_step is not None:
                on_step(step)
            for k, v in out.items():
                v = v.detach().float() if isinstance(v, torch.Tensor) else torch.tensor(float(v))
                acc[k] = acc[k] + v.to(acc[k].device) if k in acc else v
            n_acc += 1
            if step % cfg.log_every == 0 or step == cfg.steps:
                watch.check(step)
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
                watch.check(step)
                save(step, acc, n_acc)
    finally:
        bar.close()
    return step


def train(method: str, dataset, rtg, seed: int, out_dir, **kwargs) -> Path:
    """Function form of :class:`Trainer`: ``train(...)`` == ``Trainer(...).run()``."""
    stop_at = kwargs.pop("stop_at", None)
    return Trainer(method, dataset, rtg, seed, out_dir, **kwargs).run(stop_at=stop_at)
