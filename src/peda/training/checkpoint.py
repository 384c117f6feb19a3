"""A training run's resume state (docs/methods.md "Trainer").

``OUT/checkpoint/state.pt`` holds a run's networks, optimisers and schedulers
(``learner.state_dict()``), both RNG states (the global torch one and the batch sampler's),
the log so far and the partial loss sums since its last row; a seed-stacked run
(:mod:`peda.training.seeds`) keeps the same for all its seeds in
``OUT(first seed)/checkpoint/stacked.pt``. Each records the identity of the run that made
it (method, seed or seeds, :func:`peda.datasets.identity`, the config fields that change
the weights) and is refused, in one line, by another. Files are read with
``torch.load(weights_only=True)`` and written to a temporary file and renamed.
"""

from __future__ import annotations

import io
import json
import shutil
from pathlib import Path

CHECKPOINT_DIR = "checkpoint"
CHECKPOINT = f"{CHECKPOINT_DIR}/state.pt"
STACKED_CHECKPOINT = f"{CHECKPOINT_DIR}/stacked.pt"


def jsonable(d: dict) -> dict:
    """An identity record as it reads back from a checkpoint (so the two compare equal)."""
    return json.loads(json.dumps(d, sort_keys=True))


def save_run(path: Path, identity: dict, learner, gen, step: int, log: list, acc: dict,
             n_acc: int, device) -> None:
    # The partial loss sums go along so a resumed run logs the same rows.
    _write_state(path, {
        "step": step, "identity": identity, "learner": learner.state_dict(),
        "sampler_rng": gen.get_state(), "log": log, "n_acc": n_acc,
        "acc": {k: v.detach().cpu() for k, v in acc.items()}, **_rng_state(device)})


def load_run(path: Path, identity: dict, learner, gen, device) -> tuple:
    """``(step, log, acc, n_acc)`` of the checkpoint at ``path``, its state loaded into
    ``learner``, ``gen`` and the global RNG; ``(0, [], {}, 0)`` where there is none."""
    state = _read_state(path, identity, device, "method, seed, dataset or config")
    if state is None:
        return 0, [], {}, 0
    learner.load_state_dict(state["learner"])
    gen.set_state(state["sampler_rng"].cpu())
    acc = {k: v.to(device) for k, v in state.get("acc", {}).items()}
    return int(state["step"]), list(state["log"]), acc, int(state.get("n_acc", 0))


def save_stacked(path: Path, identity: dict, learner, gens: list, step: int, logs: list,
                 acc: dict, n_acc: int, device) -> None:
    _write_state(path, {"step": step, "identity": identity, "learner": learner.state_dict(),
                        "sampler_rng": [g.get_state() for g in gens], "logs": logs,
                        "acc": {k: v.detach().cpu() for k, v in acc.items()},
                        "n_acc": n_acc, **_rng_state(device)})


def load_stacked(path: Path, identity: dict, learner, gens: list, device) -> tuple | None:
    """``(step, logs, acc, n_acc)`` of the stacked checkpoint at ``path``, its state loaded
    into ``learner``, ``gens`` and the global RNG; ``None`` where there is none."""
    state = _read_state(path, identity, device, "method, seeds, dataset or config")
    if state is None:
        return None
    learner.load_state_dict(state["learner"])
    for g, st in zip(gens, state["sampler_rng"]):
        g.set_state(st.cpu())
    acc = {k: v.to(device) for k, v in state["acc"].items()}
    return int(state["step"]), [list(x) for x in state["logs"]], acc, int(state["n_acc"])


def remove(out: Path) -> None:
    """Drop a finished run's resume state: kept, a rerun (say, after a code change) would
    "resume" at the last step and export the old weights again."""
    shutil.rmtree(Path(out) / CHECKPOINT_DIR, ignore_errors=True)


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
