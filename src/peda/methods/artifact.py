"""The policy artifact: a directory with ``policy.json`` and ``model.safetensors``.

``policy.json`` (docs/methods.md, "Policy artifact"): ``format``, ``version``, ``method``,
``display``, ``env_id``, ``dims`` (obs_dim, act_dim, n_obj), ``config`` (the full
dataclass), ``normalisation`` (state mean/std, reward min/max, action range, horizon),
``rtg`` (the regressor's JSON), ``data`` (dataset name, hash, counts), ``steps``, ``seed``,
``weights`` (file name and sha256), ``optimizer``, ``provenance``. Weights are safetensors
(no pickle). ``model.safetensors`` is written first and ``policy.json`` last, so a
directory with a ``policy.json`` is complete.
"""

from __future__ import annotations

import os
from pathlib import Path

from peda.provenance import read_json

FORMAT = "peda-policy"
VERSION = 1
WEIGHTS = "model.safetensors"
META = "policy.json"


def save_policy(out_dir: str | os.PathLike, meta: dict, tensors: dict) -> Path:
    from safetensors.torch import save

    from peda.provenance import sha256_bytes, write_bytes_atomic, write_json_atomic

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    blob = save({k: v.contiguous() for k, v in sorted(tensors.items())})
    write_bytes_atomic(out / WEIGHTS, blob)
    meta = {"format": FORMAT, "version": VERSION, **meta,
            "weights": {"file": WEIGHTS, "sha256": sha256_bytes(blob)}}
    return write_json_atomic(out / META, meta)


def read_policy_json(path: str | os.PathLike) -> dict:
    path = Path(path)
    p = path / META if path.is_dir() else path
    meta = read_json(p, "policy artifact")
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise ValueError(f"{p}: not a peda policy artifact (format is not {FORMAT!r})")
    if meta.get("version") != VERSION:
        raise ValueError(f"{p}: unsupported policy artifact version {meta.get('version')!r}")
    for key in ("method", "env_id", "dims", "config", "normalisation"):
        if key not in meta:
            raise ValueError(f"{p}: field {key!r} is missing")
    return meta


def load_policy(path: str | os.PathLike, device: str = "cpu"):
    """Load a policy directory (or its ``policy.json``) -> :class:`peda.methods.base.Policy`.

    The weights' sha256 is checked against ``policy.json``; ``device="auto"`` picks CUDA
    when present.
    """
    import torch
    from safetensors.torch import load

    from peda.methods.registry import get_method
    from peda.provenance import sha256_bytes

    path = Path(path)
    meta = read_policy_json(path)
    d = path if path.is_dir() else path.parent
    wfile = d / meta.get("weights", {}).get("file", WEIGHTS)
    if not wfile.is_file():
        raise FileNotFoundError(f"policy weights not found: {wfile}")
    blob = wfile.read_bytes()
    want = meta.get("weights", {}).get("sha256")
    if want and sha256_bytes(blob) != want:
        raise ValueError(f"{wfile}: sha256 does not match {META} (weights changed or corrupt)")
    try:
        tensors = load(blob)
    except Exception as e:  # safetensors raises its own error type
        raise ValueError(f"{wfile}: not a safetensors file ({e})") from None
    if device == "auto":
        device = "cuda" if torch.cuda.is_available() else "cpu"
    spec = get_method(meta["method"])
    return spec.policy_cls(meta, tensors, device)
