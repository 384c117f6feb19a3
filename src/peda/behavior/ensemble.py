"""A shipped behaviour-policy ensemble: loading, the closest-policy rule and batched acting.

The paper's behaviour policy is a PGMORL ensemble (docs/behavior.md): many single-objective
PPO policies, each with the mean undiscounted return vector ``G`` it achieves. Collection
and the behaviour (B) row of the tables only need three things from it, all here:

* :meth:`Ensemble.select` -- Appendix B: ``w_hat_b = G_b / sum(G_b)``, and for a preference
  ``w`` the policy ``argmin_b || w - w_hat_b ||_2``;
* :meth:`Ensemble.act` -- the deterministic (mean) action of many policies on a batch of
  observations, in numpy, with the policy's own observation normalisation
  ``clip((obs - mean) / sqrt(var + 1e-8), -10, 10)``;
* :attr:`Ensemble.region` -- the achievable preference region (min/max of ``w_hat``) that
  bounds the preference samplers.

On disk (``data/behavior/{env}/``): ``policies.npz`` holds every policy's weights stacked on
a leading policy axis (no pickle; loaded with ``allow_pickle=False``), ``ensemble.json`` the
per-policy records, provenance and the npz's sha256.
"""

from __future__ import annotations

import io
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from peda.provenance import read_json, sha256_file, write_bytes_atomic, write_json_atomic

FORMAT_VERSION = 1
OBS_CLIP = 10.0
OBS_EPS = 1e-8
#: Where the shipped ensembles live, relative to the repository root.
DEFAULT_ROOT = Path("data/behavior")


class EnsembleError(RuntimeError):
    """A missing, corrupt or inconsistent ensemble file (the message names the file)."""


@dataclass
class Ensemble:
    """A set of deterministic MLP policies and their measured return vectors."""

    env_id: str
    layers: list[tuple[np.ndarray, np.ndarray]]  # per layer: weight (P, out, in), bias (P, out)
    obs_mean: np.ndarray  # (P, obs_dim), float64
    obs_var: np.ndarray  # (P, obs_dim), float64
    G: np.ndarray  # (P, n_obj) mean return over the evaluation episodes
    G_std: np.ndarray  # (P, n_obj)
    records: list[dict] = field(default_factory=list)
    meta: dict = field(default_factory=dict)
    action_low: np.ndarray | None = None
    action_high: np.ndarray | None = None
    #: (P, episodes, n_obj) returns of every evaluation episode (episode e: reset seed
    #: ``meta["eval_seed"] + e``), so any episode can be replayed exactly.
    G_episodes: np.ndarray | None = None

    def __post_init__(self):
        self.G = np.asarray(self.G, dtype=np.float64)
        self.G_std = np.asarray(self.G_std, dtype=np.float64)
        total = self.G.sum(axis=1, keepdims=True)
        # A policy whose returns sum to ~0 has no meaningful preference share.
        safe = np.where(np.abs(total) < 1e-12, 1e-12, total)
        self.w_hat = self.G / safe

    @property
    def n_policies(self) -> int:
        return self.G.shape[0]

    @property
    def n_obj(self) -> int:
        return self.G.shape[1]

    @property
    def obs_dim(self) -> int:
        return self.obs_mean.shape[1]

    @property
    def act_dim(self) -> int:
        return self.layers[-1][1].shape[1]

    @property
    def region(self) -> tuple[np.ndarray, np.ndarray]:
        """``(lo, hi)``: per-objective min and max of ``w_hat`` over the ensemble."""
        return self.w_hat.min(axis=0), self.w_hat.max(axis=0)

    def select(self, prefs) -> np.ndarray:
        """Index of the closest policy for each preference row (Appendix B)."""
        prefs = np.atleast_2d(np.asarray(prefs, dtype=np.float64))
        if prefs.shape[1] != self.n_obj:
            raise ValueError(f"preferences have {prefs.shape[1]} objectives, the {self.env_id} "
                             f"ensemble has {self.n_obj}")
        d2 = ((prefs[:, None, :] - self.w_hat[None, :, :]) ** 2).sum(axis=2)
        return d2.argmin(axis=1)

    def normalize(self, obs: np.ndarray, ids: np.ndarray) -> np.ndarray:
        x = (obs - self.obs_mean[ids]) / np.sqrt(self.obs_var[ids] + OBS_EPS)
        return np.clip(x, -OBS_CLIP, OBS_CLIP)

    def act(self, obs, policy_ids, clip: bool = True) -> np.ndarray:
        """Deterministic actions of policies ``policy_ids`` (one per row) on ``obs``.

        The trained torch policy's mean action, in float32. Each row is computed on its own
        (``einsum``, not BLAS): BLAS kernels sum in an order that depends on how many rows
        share a call, and MuJoCo amplifies a last-bit difference into a different
        trajectory, so with BLAS a rollout would depend on the batch it ran in. Rows are
        grouped by policy so a group costs one small contraction per layer.
        """
        obs = np.atleast_2d(np.asarray(obs, dtype=np.float64))
        ids = np.asarray(policy_ids, dtype=np.int64).reshape(-1)
        if ids.shape[0] != obs.shape[0]:
            raise ValueError("act needs one policy id per observation row")
        if obs.shape[1] != self.obs_dim:
            raise ValueError(f"observations have {obs.shape[1]} features, the {self.env_id} "
                             f"ensemble expects {self.obs_dim}")
        x_all = self.normalize(obs, ids).astype(np.float32)
        out = np.empty((obs.shape[0], self.act_dim), dtype=np.float32)
        order = np.argsort(ids, kind="stable")
        bounds = np.flatnonzero(np.diff(ids[order])) + 1
        last = len(self.layers) - 1
        for rows in np.split(order, bounds):
            if rows.size == 0:
                continue
            pid = int(ids[rows[0]])
            h = x_all[rows]
            for k, (w, b) in enumerate(self.layers):
                h = np.einsum("ij,kj->ik", h, w[pid]) + b[pid]
                if k < last:
                    h = np.tanh(h)
            out[rows] = h
        out = out.astype(np.float64)
        if clip and self.action_low is not None:
            out = np.clip(out, self.action_low, self.action_high)
        return out

    # --- persistence ----------------------------------------------------------------------
    def save(self, directory: str | os.PathLike) -> Path:
        """Write ``policies.npz`` and ``ensemble.json`` atomically into ``directory``."""
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        arrays = {"obs_mean": self.obs_mean, "obs_var": self.obs_var,
                  "G": self.G, "G_std": self.G_std}
        if self.G_episodes is not None:
            arrays["G_episodes"] = self.G_episodes
        for k, (w, b) in enumerate(self.layers):
            arrays[f"layer{k}.weight"] = w.astype(np.float32)
            arrays[f"layer{k}.bias"] = b.astype(np.float32)
        npz = directory / "policies.npz"
        buf = io.BytesIO()
        np.savez_compressed(buf, **arrays)
        write_bytes_atomic(npz, buf.getvalue())  # a stopped run leaves no partial file
        meta = dict(self.meta)
        meta.update({
            "format_version": FORMAT_VERSION, "env_id": self.env_id,
            "n_policies": self.n_policies, "n_layers": len(self.layers),
            "activation": "tanh", "obs_clip": OBS_CLIP, "obs_eps": OBS_EPS,
            "policies_sha256": sha256_file(npz), "policies": self.records,
        })
        write_json_atomic(directory / "ensemble.json", meta)
        return directory


def ensemble_dir(env_id: str, root: str | os.PathLike | None = None) -> Path:
    return Path(root if root is not None else DEFAULT_ROOT) / env_id


def load_ensemble(env_id: str, root: str | os.PathLike | None = None,
                  directory: str | os.PathLike | None = None) -> Ensemble:
    """Load the ensemble of ``env_id`` (from ``root/env_id`` or an explicit ``directory``).

    Raises :class:`EnsembleError` naming the file when it is missing, corrupt (sha256 does
    not match the one recorded) or inconsistent with the environment.
    """
    from peda.envs import get_task
    from peda.envs.models import build_model

    task = get_task(env_id)
    d = Path(directory) if directory is not None else ensemble_dir(env_id, root)
    meta_path, npz_path = d / "ensemble.json", d / "policies.npz"
    for p in (meta_path, npz_path):
        if not p.is_file():
            raise EnsembleError(f"behaviour ensemble file missing: {p} "
                                f"(train it with `peda train-behavior --env {env_id}`)")
    meta = read_json(meta_path, "ensemble file", EnsembleError, missing=EnsembleError)
    if meta.get("env_id") != env_id:
        raise EnsembleError(f"{meta_path} is for {meta.get('env_id')!r}, not {env_id!r}")
    if meta.get("policies_sha256") != sha256_file(npz_path):
        raise EnsembleError(f"corrupt ensemble file {npz_path}: sha256 differs from the one "
                            f"recorded in {meta_path}")
    try:
        with np.load(npz_path, allow_pickle=False) as z:
            arrays = {k: z[k] for k in z.files}
    except Exception as e:  # zipfile/ValueError on a damaged archive
        raise EnsembleError(f"corrupt ensemble file {npz_path}: {e}") from None
    n_layers = int(meta["n_layers"])
    layers = [(arrays[f"layer{k}.weight"], arrays[f"layer{k}.bias"]) for k in range(n_layers)]
    model = build_model(env_id)
    ens = Ensemble(env_id, layers, arrays["obs_mean"], arrays["obs_var"], arrays["G"],
                   arrays["G_std"], records=meta.get("policies", []), meta=meta,
                   action_low=model.actuator_ctrlrange[:, 0].copy(),
                   action_high=model.actuator_ctrlrange[:, 1].copy(),
                   G_episodes=arrays.get("G_episodes"))
    if ens.obs_dim != task.obs_dim or ens.n_obj != task.n_obj or ens.act_dim != model.nu:
        raise EnsembleError(f"{npz_path} does not fit {env_id}: obs {ens.obs_dim}, objectives "
                            f"{ens.n_obj}, actions {ens.act_dim}")
    return ens


def pareto_thin(G: np.ndarray, max_points: int) -> np.ndarray:
    """Indices of at most ``max_points`` of ``G`` spread evenly along the front.

    Keeps the extremes of every objective, then greedily adds the point farthest (in
    range-normalised return space) from those already kept: dense coverage where the
    closest-policy rule needs it, bounded file size.
    """
    n = G.shape[0]
    if n <= max_points:
        return np.arange(n)
    scale = np.ptp(G, axis=0)
    X = (G - G.min(axis=0)) / np.where(scale > 0, scale, 1.0)
    kept = list(dict.fromkeys(int(i) for i in np.argmax(X, axis=0)))
    dist = np.min(((X[:, None, :] - X[kept][None]) ** 2).sum(-1), axis=1)
    while len(kept) < max_points:
        i = int(np.argmax(dist))
        kept.append(i)
        dist = np.minimum(dist, ((X - X[i]) ** 2).sum(-1))
    return np.array(sorted(kept))
