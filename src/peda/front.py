"""The front approximator ``f(w)``: the return vector a preference should reach, learnt from
the complete dataset (``docs/evaluation.md`` "Out-of-distribution preferences"; MODULI 2024,
its Return Deviation).

An MLP from a preference ``w`` (``n_obj`` inputs) to a raw return vector (``n_obj`` outputs),
``n_obj -> 128 -> 512 -> 512 -> n_obj`` with Mish activations, fitted by mean squared error
(AdamW, lr 1e-3, batches of 512) on the non-dominated trajectories of one dataset: inputs
their behaviour preference, targets their undiscounted raw return vector. MODULI fits it on
the complete dataset of an environment and quality and compares every policy's achieved
returns with it at the preferences a variant removed (:func:`peda.ood.return_deviation`).

File (``results/front/{dataset}.safetensors``): the weights (safetensors, no pickle) and, in
its metadata under ``peda``, a JSON record::

    {"format": "peda-front", "version": 1, "env_id", "dataset", "n_obj", "hidden",
     "activation": "mish", "config" (FrontConfig), "n_trajectories", "n_fit" (non-dominated),
     "fit_rmse" (per objective, raw units), "fit_rel_rmse" (RMSE / target range),
     "data_hash", "provenance"}

The same dataset, config and seed give the same bytes on CPU.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FORMAT = "peda-front"
VERSION = 1
ACTIVATION = "mish"


class FrontError(ValueError):
    """A front approximator file or fit input that is unusable (the message names it)."""


@dataclass(frozen=True)
class FrontConfig:
    """The fit's settings; the defaults are MODULI's (its released code). The workflow sets
    ``steps`` from the config's ``front.steps`` (docs/evaluation.md gives the CPU value's
    measurement)."""

    steps: int = 100_000
    batch_size: int = 512
    lr: float = 1e-3
    #: AdamW's decoupled weight decay (torch's default, which MODULI keeps).
    weight_decay: float = 0.01
    hidden: tuple[int, ...] = (128, 512, 512)
    seed: int = 0

    def __post_init__(self):
        for name in ("steps", "batch_size"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise FrontError(f"front approximator: {name} must be an integer >= 1, got {v!r}")
        for name in ("lr", "weight_decay"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise FrontError(f"front approximator: {name} must be a finite number >= 0, "
                                 f"got {v!r}")
        if not self.hidden or any(not isinstance(h, int) or h < 1 for h in self.hidden):
            raise FrontError(f"front approximator: hidden must be widths >= 1, got {self.hidden!r}")


def _network(n_obj: int, hidden):
    import torch.nn as nn

    layers, width = [], n_obj
    for h in hidden:
        layers += [nn.Linear(width, h), nn.Mish()]
        width = h
    layers.append(nn.Linear(width, n_obj))
    return nn.Sequential(*layers)


def fit_points(prefs, returns) -> tuple[np.ndarray, np.ndarray]:
    """The trajectories the front is fitted on: the non-dominated ones by their return
    vectors (:func:`peda.metrics.pareto_mask`), as ``(preferences, returns)``."""
    from peda.metrics import pareto_mask

    prefs = np.asarray(prefs, dtype=np.float64)
    returns = np.asarray(returns, dtype=np.float64)
    if prefs.ndim != 2 or returns.shape != prefs.shape or prefs.shape[1] < 2:
        raise FrontError(f"preferences {prefs.shape} and returns {returns.shape} must both have "
                         f"shape (n_traj, n_obj) with n_obj >= 2")
    if prefs.shape[0] == 0:
        raise FrontError("no trajectories to fit the front approximator on")
    for name, a in (("preferences", prefs), ("returns", returns)):
        if not np.isfinite(a).all():
            i = int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])
            raise FrontError(f"trajectory {i}: {name} contain NaN or inf")
    mask = pareto_mask(returns)
    return prefs[mask], returns[mask]


@dataclass
class FrontApproximator:
    """``predict(prefs (n, n_obj)) -> (n, n_obj)`` raw return vectors."""

    net: object
    n_obj: int
    info: dict

    def predict(self, prefs) -> np.ndarray:
        import torch

        prefs = np.asarray(prefs, dtype=np.float64)
        if prefs.ndim == 1:
            prefs = prefs[None]
        if prefs.ndim != 2 or prefs.shape[1] != self.n_obj:
            raise FrontError(f"preferences must have shape (n, {self.n_obj}), got {prefs.shape}")
        if not np.isfinite(prefs).all():
            raise FrontError("preferences contain NaN or inf")
        with torch.no_grad():
            out = self.net(torch.as_tensor(prefs, dtype=torch.float32))
        return out.double().numpy()

    # --- fitting ---------------------------------------------------------------------
    @classmethod
    def fit(cls, prefs, returns, config: FrontConfig = FrontConfig(), env_id: str = "",
            **info) -> "FrontApproximator":
        """Fit on the non-dominated rows of ``(prefs, returns)`` (:func:`fit_points`): full
        batches where there are at most ``batch_size`` of them, else a random batch of
        distinct rows per step, all drawn from ``config.seed``."""
        import torch

        X, Y = fit_points(prefs, returns)
        n, n_obj = X.shape
        gen = torch.Generator().manual_seed(config.seed)
        with _seeded(config.seed):
            net = _network(n_obj, config.hidden)
        xt = torch.as_tensor(X, dtype=torch.float32)
        yt = torch.as_tensor(Y, dtype=torch.float32)
        opt = torch.optim.AdamW(net.parameters(), lr=config.lr,
                                weight_decay=config.weight_decay)
        for _ in range(config.steps):
            if n <= config.batch_size:
                xb, yb = xt, yt
            else:
                idx = torch.randperm(n, generator=gen)[:config.batch_size]
                xb, yb = xt[idx], yt[idx]
            loss = torch.nn.functional.mse_loss(net(xb), yb)
            opt.zero_grad(set_to_none=True)
            loss.backward()
            opt.step()
        net.eval()
        out = cls(net, n_obj, {})
        err = out.predict(X) - Y
        rmse = np.sqrt((err ** 2).mean(axis=0))
        span = Y.max(axis=0) - Y.min(axis=0)
        rel = [float(r / s) if s > 0 else None for r, s in zip(rmse, span)]
        out.info = {"env_id": env_id, "n_obj": n_obj, "hidden": list(config.hidden),
                    "activation": ACTIVATION, "config": _config_json(config),
                    "n_trajectories": int(np.asarray(prefs).shape[0]), "n_fit": int(n),
                    "fit_rmse": rmse.tolist(), "fit_rel_rmse": rel, **info}
        return out

    # --- file format -----------------------------------------------------------------
    def save(self, path: str | os.PathLike, provenance: dict | None = None) -> Path:
        from safetensors.torch import save

        from peda.provenance import path_os_error, write_bytes_atomic

        record = {"format": FORMAT, "version": VERSION, **self.info}
        if provenance is not None:
            record["provenance"] = provenance
        state = {k: v.detach().contiguous() for k, v in self.net.state_dict().items()}
        data = save(state, metadata={"peda": json.dumps(record, sort_keys=True)})
        try:
            return write_bytes_atomic(path, data)
        except OSError as e:
            raise path_os_error(e, Path(path)) from None

    @classmethod
    def load(cls, path: str | os.PathLike) -> "FrontApproximator":
        from safetensors import SafetensorError
        from safetensors.torch import load

        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(2, "front approximator file not found", str(path))
        raw = path.read_bytes()
        try:
            state = load(raw)
            record = json.loads(_metadata(raw).get("peda", "null"))
        except (SafetensorError, ValueError, json.JSONDecodeError) as e:
            raise FrontError(f"{path}: not a readable safetensors file ({e})") from None
        if not isinstance(record, dict) or record.get("format") != FORMAT:
            raise FrontError(f"{path}: not a peda front approximator (format is not "
                             f"{FORMAT!r})")
        if record.get("version") != VERSION:
            raise FrontError(f"{path}: unsupported version {record.get('version')!r}")
        try:
            n_obj, hidden = int(record["n_obj"]), [int(h) for h in record["hidden"]]
        except (KeyError, TypeError, ValueError):
            raise FrontError(f"{path}: 'n_obj' / 'hidden' missing or not integers") from None
        net = _network(n_obj, hidden)
        try:
            net.load_state_dict(state)
        except RuntimeError as e:
            first = str(e).strip().splitlines()[0]
            raise FrontError(f"{path}: weights do not match n_obj {n_obj}, hidden {hidden} "
                             f"({first})") from None
        if not all(bool(t.isfinite().all()) for t in state.values()):
            raise FrontError(f"{path}: weights are not finite")
        net.eval()
        info = {k: v for k, v in record.items() if k not in ("format", "version")}
        return cls(net, n_obj, info)


def _metadata(raw: bytes) -> dict:
    """The ``__metadata__`` of a safetensors file (its JSON header)."""
    if len(raw) < 8:
        raise ValueError("file too short")
    size = int.from_bytes(raw[:8], "little")
    if size > len(raw) - 8:
        raise ValueError("header longer than the file")
    return json.loads(raw[8:8 + size]).get("__metadata__") or {}


def _config_json(config: FrontConfig) -> dict:
    d = dataclasses.asdict(config)
    d["hidden"] = list(config.hidden)
    return d


class _seeded:
    """Draw the initial weights from ``seed`` without touching torch's global generator
    for the caller."""

    def __init__(self, seed: int):
        self.seed = seed

    def __enter__(self):
        import torch

        self.state = torch.random.get_rng_state()
        torch.manual_seed(self.seed)

    def __exit__(self, *exc):
        import torch

        torch.random.set_rng_state(self.state)
        return False


def fit_dataset(path: str | os.PathLike, config: FrontConfig = FrontConfig()
                ) -> FrontApproximator:
    """The front approximator of the dataset file ``path`` (verified on reading)."""
    from peda.datasets import read_verified

    env_id, meta, arrays = read_verified(path, ("preferences", "returns"))
    return FrontApproximator.fit(arrays["preferences"], arrays["returns"], config, env_id=env_id,
                                 dataset=Path(path).stem, data_hash=meta.get("content_hash"))


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("fit-front", help="fit the front approximator f(w) on a dataset's "
                                         "non-dominated trajectories",
                       description="Fit the MLP w -> raw return vector on the non-dominated "
                                   "trajectories of a (complete) dataset, the target of the "
                                   "Return Deviation (docs/evaluation.md).")
    d = FrontConfig()
    p.add_argument("--dataset", required=True, help="dataset .h5 (the complete one)")
    p.add_argument("--out", required=True, help="output, e.g. results/front/NAME.safetensors")
    p.add_argument("--steps", type=int, default=d.steps, help=f"optimiser steps (MODULI {d.steps})")
    p.add_argument("--batch-size", type=int, default=d.batch_size)
    p.add_argument("--lr", type=float, default=d.lr)
    p.add_argument("--seed", type=int, default=d.seed)
    p.add_argument("--threads", type=int, default=1, help="torch threads")
    p.set_defaults(func=_cli_fit)


def _cli_fit(args) -> int:
    import torch

    from peda.provenance import check_writable, provenance

    if args.threads < 1:
        raise FrontError(f"--threads must be >= 1, got {args.threads}")
    check_writable(args.out)          # before the fit, not after it
    torch.set_num_threads(args.threads)
    config = FrontConfig(steps=args.steps, batch_size=args.batch_size, lr=args.lr,
                         seed=args.seed)
    front = fit_dataset(args.dataset, config)
    # No time or host: the same inputs give the same bytes (a rerun changes nothing).
    prov = provenance(inputs={"dataset": args.dataset}, config=_config_json(config),
                      run_specific=False)
    front.save(args.out, prov)
    rel = ", ".join("n/a" if r is None else f"{r:.3f}" for r in front.info["fit_rel_rmse"])
    print(f"{args.out}: fitted on {front.info['n_fit']}/{front.info['n_trajectories']} "
          f"non-dominated trajectories, RMSE / range per objective [{rel}]")
    return 0
