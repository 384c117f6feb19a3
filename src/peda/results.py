"""Evaluation result files: ``PATH.json`` and its arrays ``PATH.npz``.

The JSON holds the run's identity (environment, method, dataset, seeds), a flat numeric
``metrics`` dict (for ``dvc metrics show``) and the provenance; the npz holds
:data:`RESULT_ARRAYS`. The schema is in ``docs/evaluation.md`` and ``docs/architecture.md``.
The npz is written byte-reproducibly (fixed zip timestamps), so the same inputs and seed
give the same file, and before the JSON, so a JSON always has its arrays.

The evaluation protocol (``peda.evaluate``) writes these files; the report
(``peda.report``) only reads them, through :func:`load_result`, and checks each with
:func:`check_result` before a table uses it.
"""

from __future__ import annotations

import io
import os
import zipfile
from pathlib import Path

import numpy as np

from peda.provenance import json_bytes, read_json, write_files_atomic

RESULT_FORMAT_VERSION = 1
#: Arrays of the ``.npz`` next to every result JSON.
RESULT_ARRAYS = ("prefs", "targets", "returns", "aggregated", "lengths")


class EvaluationError(ValueError):
    """Bad evaluation input (wrong environment, empty lattice, inconsistent shapes) or a
    missing, corrupt or inconsistent result file."""


def npz_bytes(arrays: dict[str, np.ndarray]) -> bytes:
    """An ``.npz`` (loadable by ``np.load``) with fixed zip timestamps, for reproducibility."""
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", compression=zipfile.ZIP_DEFLATED) as zf:
        for name, arr in arrays.items():
            info = zipfile.ZipInfo(f"{name}.npy", date_time=(1980, 1, 1, 0, 0, 0))
            info.compress_type = zipfile.ZIP_DEFLATED
            item = io.BytesIO()
            np.lib.format.write_array(item, np.ascontiguousarray(arr), allow_pickle=False)
            zf.writestr(info, item.getvalue())
    return buf.getvalue()


def npz_path(json_path: str | os.PathLike) -> Path:
    return Path(json_path).with_suffix(".npz")


def write_result(path: str | os.PathLike, result, *, method: str, dataset: str | None,
                 seed: int | None, extra: dict | None = None, extra_metrics: dict | None = None,
                 prov: dict | None = None) -> Path:
    """Write ``PATH.json`` and ``PATH.npz`` of an :class:`peda.evaluate.EvalResult` as one
    change (:func:`peda.provenance.write_files_atomic`): a failed write keeps both earlier
    files, and a JSON always has its arrays."""
    path = Path(path)
    if path.suffix != ".json":
        raise EvaluationError(f"--out must end in .json, got {path}")
    metrics = result.metrics()
    metrics.update(extra_metrics or {})
    record = {
        "format_version": RESULT_FORMAT_VERSION,
        "env_id": result.env_id, "method": method, "dataset": dataset, "seed": seed,
        "eval_seed": result.seed, "n_points": result.n_points, "episodes": result.episodes,
        "aggregate": result.aggregate, "metrics": metrics,
    }
    record.update(extra or {})
    record["provenance"] = prov or {}
    write_files_atomic([(npz_path(path), npz_bytes(result.arrays())), (path, json_bytes(record))])
    return path


def load_result(path: str | os.PathLike, arrays: bool = True) -> tuple[dict, dict | None]:
    """Read a result JSON (and its npz); clear errors for a missing or inconsistent one."""
    path = Path(path)
    record = read_json(path, "evaluation result", EvaluationError)
    for key in ("env_id", "method", "metrics"):
        if key not in record:
            raise EvaluationError(f"evaluation result {path} has no {key!r}")
    if not arrays:
        return record, None
    z = npz_path(path)
    if not z.is_file():
        raise FileNotFoundError(f"evaluation arrays missing: {z} (next to {path.name})")
    try:
        with np.load(z, allow_pickle=False) as f:
            data = {k: f[k] for k in f.files}
    except Exception as e:  # zipfile / ValueError on a damaged archive
        raise EvaluationError(f"corrupt evaluation arrays {z}: {e}") from None
    missing = [k for k in RESULT_ARRAYS if k not in data]
    if missing:
        raise EvaluationError(f"evaluation arrays {z} lack {missing}")
    n = data["prefs"].shape[0]
    if data["aggregated"].shape != data["prefs"].shape or data["returns"].shape[0] != n:
        raise EvaluationError(f"evaluation arrays {z} have inconsistent shapes")
    return record, data


def load_checked(path: str | os.PathLike, keys: tuple[str, ...], *, env_id: str, method: str,
                 dataset: str | None = None, seed: int | None = None):
    """``(record, {key: array})`` of the result at ``path``, the arrays ``keys`` only, checked
    by :func:`check_result` (the run it claims, finite arrays); None when there is no file.
    What the report's tables and the ood report read."""
    path = Path(path)
    if not path.is_file():
        return None
    record, arrays = load_result(path)
    picked = {k: arrays[k] for k in keys}
    check_result(path, record, env_id=env_id, method=method, dataset=dataset, seed=seed,
                 arrays=picked)
    return record, picked


#: The least value of each metric a table reads (docs/evaluation.md, "Metrics"): a
#: hypervolume, a sparsity and a distance are never negative. A metric not named here is
#: only required to be finite.
METRIC_MINIMUM = {"hypervolume": 0.0, "sparsity": 0.0, "igd": 0.0}
#: Metrics that are NaN by definition in some runs: the return-following correlation when
#: every objective's targets or returns are constant (:func:`peda.evaluate.return_following_corr`).
METRIC_MAY_BE_NAN = frozenset({"return_following_corr"})


def check_result(path: str | os.PathLike, record: dict, *, env_id: str, method: str,
                 dataset: str | None = None, seed: int | None = None,
                 metric: str | None = None, arrays: dict | None = None) -> None:
    """Refuse, in one line naming the file, a result a table must not use: one for another
    environment, method, dataset or seed (where the record names them) than the path it
    sits at claims; ``metric`` (when given) missing, not a finite number or below its
    :data:`METRIC_MINIMUM`; ``arrays`` (when given) not finite."""
    for key, want in (("env_id", env_id), ("method", method), ("dataset", dataset),
                      ("seed", seed)):
        got = record.get(key)
        if key in ("dataset", "seed") and (want is None or got is None):
            continue   # a record that names no dataset or seed is known by its path alone
        if got != want:
            raise EvaluationError(f"evaluation result {path} holds {key} {got!r}, but its path "
                                  f"is that of {key} {want!r}; re-run its evaluation")
    if metric is not None:
        if metric not in record["metrics"]:
            raise EvaluationError(f"evaluation result {path} has no metric {metric!r}")
        value = record["metrics"][metric]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise EvaluationError(f"evaluation result {path}: metric {metric!r} is {value!r}, "
                                  f"not a number; re-run its evaluation")
        if not np.isfinite(value) and not (metric in METRIC_MAY_BE_NAN and np.isnan(value)):
            raise EvaluationError(f"evaluation result {path}: metric {metric!r} is {value!r}, "
                                  f"not a finite number; re-run its evaluation")
        low = METRIC_MINIMUM.get(metric)
        if low is not None and value < low:
            raise EvaluationError(f"evaluation result {path}: metric {metric!r} is {value!r}, "
                                  f"below its least possible value {low:g}; re-run its "
                                  f"evaluation")
    for name, a in (arrays or {}).items():
        if np.asarray(a).dtype.kind in "fc" and not np.isfinite(a).all():
            raise EvaluationError(f"evaluation arrays {npz_path(path)}: {name!r} is not finite; "
                                  f"re-run its evaluation")
