"""What a training run is set up with before its loop: the device, the torch threads, and
the dataset and RTG regressor, loaded and checked against each other (paper section 5,
"Training"; the dataset's identity is :func:`peda.datasets.identity`)."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

# torch is imported inside the functions: `peda --help` builds the train parser and should
# not pay for importing torch.


def resolve_device(device: str = "auto"):
    """``auto`` (CUDA when present), ``cpu``, ``cuda`` or ``cuda:N`` as a torch device; a
    one-line error for another word or for CUDA asked for where there is none."""
    import torch

    if device == "auto":
        return torch.device("cuda" if torch.cuda.is_available() else "cpu")
    if device not in ("cpu", "cuda") and not device.startswith("cuda:"):
        raise ValueError(f"unknown device {device!r}; expected auto, cpu or cuda")
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise ValueError("device cuda requested but CUDA is not available")
    return torch.device(device)


def set_threads(threads: int | None) -> None:
    """Torch's (process-wide) CPU thread count; ``None`` leaves it as it is. Same inputs,
    seed and thread count give the same weights on CPU."""
    import torch

    if threads is None:
        return
    if threads < 1:
        raise ValueError(f"threads must be >= 1, got {threads}")
    torch.set_num_threads(int(threads))


@dataclass(frozen=True)
class TrainInputs:
    """A run's dataset (``dataset_path``: its file, ``None`` for one given in memory), its
    identity, and its RTG regressor (``rtg_path``: its file) or ``None``."""

    ds: object
    data_hash: str
    dataset_path: Path | None
    rtg: object
    rtg_path: Path | None


def load_inputs(dataset, rtg) -> TrainInputs:
    """``dataset``: a path or a :class:`peda.datasets.Dataset`; ``rtg``: an
    :class:`peda.rtg.RTGRegressor`, a path to one, or ``None``. One-line errors for an
    empty or invalid dataset, one of an unknown environment, and a regressor of another
    environment or objective count."""
    import peda.datasets as datasets
    from peda.methods.data import check_dataset_env
    from peda.rtg import RTGRegressor

    dataset_path = None
    if isinstance(dataset, (str, os.PathLike)):
        dataset_path = Path(dataset)
        ds = datasets.load(dataset_path)
    else:
        ds = dataset
        ds.validate("dataset")
    if ds.n_traj < 1:
        raise ValueError("dataset has no trajectories")
    check_dataset_env(ds)
    rtg_path = None
    if isinstance(rtg, (str, os.PathLike)):
        rtg_path = Path(rtg)
        rtg = RTGRegressor.load(rtg_path)
    if rtg is not None:
        if rtg.env_id and rtg.env_id != ds.env_id:
            raise ValueError(f"RTG regressor is for {rtg.env_id}, dataset is {ds.env_id}")
        if rtg.n_obj != ds.n_obj:
            raise ValueError(f"RTG regressor has {rtg.n_obj} objectives, dataset {ds.n_obj}")
    return TrainInputs(ds, datasets.identity(ds), dataset_path, rtg, rtg_path)
