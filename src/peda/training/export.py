"""What a finished (or stopped) run writes besides its resume state (docs/methods.md
"Policy artifact"): ``OUT/train_log.csv`` (``step,loss,lr,...,time_s``; the record, which
``peda curves`` draws, :mod:`peda.report.curves`), with ``tensorboard`` the same rows as
TensorBoard scalars in ``OUT/tensorboard/`` (when the ``tensorboard`` package is installed),
and ``OUT/policy.json`` with ``OUT/model.safetensors``
(:func:`peda.methods.artifact.save_policy`)."""

from __future__ import annotations

import csv
import io
import shutil
from pathlib import Path

LOG = "train_log.csv"
#: The TensorBoard event directory of a run trained with ``tensorboard=True``.
TENSORBOARD_DIR = "tensorboard"


def write_log(out, log: list, tensorboard: bool = False) -> None:
    """The loss log: one row per ``log_every`` steps, the learner's values in the order
    they first appear, ``time_s`` last; with ``tensorboard`` also as TensorBoard scalars."""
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
    write_text_atomic(out / LOG, buf.getvalue())
    if tensorboard:
        write_tensorboard(Path(out) / TENSORBOARD_DIR, log)


def tensorboard_writer():
    """``torch.utils.tensorboard.SummaryWriter``; one-line error without the package."""
    try:
        from torch.utils.tensorboard import SummaryWriter
    except ImportError:
        raise ValueError("TensorBoard logging needs the tensorboard package "
                         "(pip install tensorboard); train_log.csv is written without it") from None
    return SummaryWriter


def write_tensorboard(directory: Path, log: list) -> None:
    """Every logged row as scalars (tag = column, global step = ``step``), in a fresh event
    directory: the whole log each time, so a resumed run holds each step once."""
    SummaryWriter = tensorboard_writer()
    shutil.rmtree(directory, ignore_errors=True)
    with SummaryWriter(log_dir=str(directory)) as w:
        for row in log:
            for k, v in row.items():
                if k != "step" and isinstance(v, (int, float)):
                    w.add_scalar(f"train/{k}", float(v), int(row["step"]))


def export(trainer, learner, step: int, log: list, tensors: dict | None = None,
           extra: dict | None = None) -> None:
    """Write ``trainer``'s policy artifact: ``tensors`` (default: the learner's own, taken
    in eval mode) and :func:`policy_meta`."""
    from peda.methods.artifact import save_policy

    if tensors is None:
        learner.train(False)
        tensors = learner.export()
    save_policy(trainer.out, policy_meta(trainer, learner, step, log, extra), tensors)


def policy_meta(trainer, learner, step: int, log: list, extra: dict | None = None) -> dict:
    """``policy.json``'s fields for ``trainer``'s run after ``step`` updates of ``learner``."""
    import torch

    from peda.provenance import provenance

    t, ds = trainer, trainer.ds
    return {
        "method": t.spec.name, "display": t.spec.display, "env_id": ds.env_id,
        "dims": {"obs_dim": ds.obs_dim, "act_dim": ds.act_dim, "n_obj": ds.n_obj},
        "config": t.cfg.to_dict(),
        "normalisation": t.norm.to_json(),
        "rtg": t.rtg.to_json() if t.rtg is not None else None,
        "data": {"name": ds.meta.get("name") or (t.dataset_path.stem if t.dataset_path
                                                  else ""),
                 "hash": t.data_hash, "n_traj": ds.n_traj, "n_steps": ds.n_steps},
        "steps": step, "seed": t.seed, "optimizer": f"AdamW ({learner.optimizer_kind})",
        "final_loss": log[-1]["loss"] if log else None,
        "train_time_s": log[-1]["time_s"] if log else None,
        "provenance": provenance(
            inputs={k: v for k, v in (("dataset", t.dataset_path), ("rtg", t.rtg_path))
                    if v is not None},
            config=t.cfg.to_dict(), device=str(t.device),
            torch_threads=torch.get_num_threads()),
        **(extra or {}),
    }
