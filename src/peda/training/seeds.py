"""Several seeds of one method on one dataset in one process (``peda train --seeds``),
seed-stacked where the method allows (docs/methods.md "Trainer")."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def train_seeds(method: str, dataset, rtg, seeds, out, *, stack: bool = True,
                stop_at: int | None = None, **kwargs) -> list[Path]:
    """Train ``method`` on ``dataset`` for every seed of ``seeds`` in this one process and
    write each seed's artifact to its own directory (``out``: see
    :func:`peda.paths.seed_out_dirs`), the same files :class:`peda.train.Trainer` writes.

    The dataset, regressor and environment checks are loaded once. With ``stack`` (the
    default) a method whose learner is ``stackable`` (MORvS(P), MORvS, BC(P), BC) trains
    all seeds as one seed-stacked network (:class:`peda.methods.nets.StackedMLP`): each
    seed keeps its own initialisation (``torch.manual_seed(seed)``, as alone) and its own
    batch stream; dropout masks come from one stream seeded by the seed list. Same
    inputs and seeds -> same bytes on CPU; an interrupted run resumes from
    ``OUT(first seed)/checkpoint/stacked.pt`` to the same weights. The weights are not
    bit-identical to training each seed alone (a batched matmul rounds differently);
    docs/methods.md "Trainer" says by how much. Other methods (MODT, CQL) train one seed
    after another, each exactly as :class:`peda.train.Trainer` alone.
    """
    from peda.paths import seed_out_dirs
    from peda.train import Trainer

    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("no seeds given")
    if len(set(seeds)) != len(seeds):
        raise ValueError(f"seeds repeat: {seeds}")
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
    from peda.train import sampler_seed, train_loop
    from peda.training import checkpoint, export

    first = trainers[0]
    cfg, spec, seeds = first.cfg, first.spec, [t.seed for t in trainers]
    learners = []
    for t in trainers:
        # As Trainer.run: the seed, then the sampler, then the networks.
        torch.manual_seed(t.seed)
        learners.append(spec.learner_cls(cfg, t.data, t.device))
    if not StackedMLP.supports(learners[0].nets["actor"]) or set(learners[0].nets) != {"actor"}:
        return False
    gens = [torch.Generator().manual_seed(sampler_seed(s)) for s in seeds]
    torch.manual_seed(_stack_seed(seeds))
    sl = StackedLearner(learners)
    identity = checkpoint.jsonable({"method": spec.name, "seeds": seeds,
                                    "data_hash": first.data_hash,
                                    "config": cfg.weights_dict()})
    ckpt = first.out / checkpoint.STACKED_CHECKPOINT
    step, logs, acc, n_acc = 0, [[] for _ in seeds], {}, 0
    state = (checkpoint.load_stacked(ckpt, identity, sl, gens, first.device)
             if first.resume else None)
    if state is not None:
        step, logs, acc, n_acc = state

    def save(step: int, acc: dict, n_acc: int) -> None:
        checkpoint.save_stacked(ckpt, identity, sl, gens, step, logs, acc, n_acc, first.device)

    sl.train(True)
    step = train_loop(first, lambda: sl.update(sl.sample(gens)), step, stop_at, logs, acc,
                      n_acc, save, f"{spec.name} {first.ds.env_id} x{len(seeds)} seeds",
                      weights=sl.nets.parameters)
    for t, log in zip(trainers, logs):
        export.write_log(t.out, log, t.tensorboard)
    if step >= cfg.steps:
        sl.train(False)
        for s, (t, log) in enumerate(zip(trainers, logs)):
            export.export(t, sl, step, log, tensors=sl.seed_export(s),
                          extra={"trained_with_seeds": seeds})
        for t in trainers:
            checkpoint.remove(t.out)
    return True
