"""D4MORL datasets: the in-memory :class:`Dataset`, the HDF5 file format and its loader.

One HDF5 file per dataset, named like D4MORL: ``{env}_{n_traj}_{quality}_{dist}.h5``
(``docs/datasets.md`` documents every field). Steps of all trajectories are stored
back to back; per-trajectory arrays give each trajectory's ``start`` offset and ``length``.

``load(path)`` validates shapes, dtypes, finiteness and the consistency of offsets,
returns and preferences, and names the trajectory and field of any violation.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

FORMAT_VERSION = 1
QUALITIES = ("expert", "amateur")
#: D4MORL names of the preference distributions (paper: High-H, Med-H, Low-H).
DISTRIBUTIONS = ("uniform", "wide", "narrow")
DIST_LABELS = {"uniform": "High-H", "wide": "Med-H", "narrow": "Low-H"}

#: Per-step fields: name -> (dtype, trailing shape given (obs_dim, act_dim, n_obj)).
STEP_FIELDS = {
    "observations": np.float32,
    "actions": np.float32,
    "raw_rewards": np.float64,
    "terminals": np.bool_,
    "timeouts": np.bool_,
}
#: Per-trajectory fields.
TRAJ_FIELDS = {
    "preferences": np.float64,
    "returns": np.float64,
    "lengths": np.int64,
    "starts": np.int64,
    "policy_ids": np.int64,
    "reset_seeds": np.int64,
    "final_observations": np.float32,
}


class DatasetError(ValueError):
    """A dataset file that is missing, corrupt or violates the format (message names it)."""


def dataset_name(env_id: str, n_traj: int, quality: str, dist: str, variant: str | None = None) -> str:
    """D4MORL-style name, e.g. ``MO-Hopper-v2_50000_expert_uniform`` (+ ``_shattered``)."""
    if quality not in QUALITIES:
        raise ValueError(f"unknown quality {quality!r}; expected one of {QUALITIES}")
    if dist not in DISTRIBUTIONS:
        raise ValueError(f"unknown preference distribution {dist!r}; expected one of {DISTRIBUTIONS}")
    name = f"{env_id}_{n_traj}_{quality}_{dist}"
    return f"{name}_{variant}" if variant else name


@dataclass
class Dataset:
    """Trajectories of one environment, stored step-major with per-trajectory offsets.

    Step arrays (``N = sum(lengths)`` rows): ``observations (N, obs_dim)`` float32,
    ``actions (N, act_dim)`` float32 (the clipped action that was applied),
    ``raw_rewards (N, n_obj)`` float64 objective vectors, ``terminals (N,)`` (a real
    termination on that step), ``timeouts (N,)`` (the 500-step cut on that step).
    Trajectory arrays (``n_traj`` rows): ``preferences``, ``returns`` (sum of raw rewards),
    ``lengths``, ``starts``, ``policy_ids`` (behaviour policy used), ``reset_seeds``,
    ``final_observations`` (the observation after the last step).
    """

    env_id: str
    observations: np.ndarray
    actions: np.ndarray
    raw_rewards: np.ndarray
    terminals: np.ndarray
    timeouts: np.ndarray
    preferences: np.ndarray
    returns: np.ndarray
    lengths: np.ndarray
    starts: np.ndarray
    policy_ids: np.ndarray
    reset_seeds: np.ndarray
    final_observations: np.ndarray
    meta: dict = field(default_factory=dict)

    @property
    def n_traj(self) -> int:
        return int(self.lengths.shape[0])

    @property
    def n_steps(self) -> int:
        return int(self.observations.shape[0])

    @property
    def n_obj(self) -> int:
        return int(self.raw_rewards.shape[1])

    @property
    def obs_dim(self) -> int:
        return int(self.observations.shape[1])

    @property
    def act_dim(self) -> int:
        return int(self.actions.shape[1])

    def slice(self, i: int) -> slice:
        s = int(self.starts[i])
        return slice(s, s + int(self.lengths[i]))

    def trajectory(self, i: int) -> dict:
        """Trajectory ``i`` as a dict of arrays (views into the step arrays)."""
        sl = self.slice(i)
        return {
            "observations": self.observations[sl], "actions": self.actions[sl],
            "raw_rewards": self.raw_rewards[sl], "terminals": self.terminals[sl],
            "timeouts": self.timeouts[sl], "preference": self.preferences[i],
            "return": self.returns[i], "length": int(self.lengths[i]),
            "final_observation": self.final_observations[i],
        }

    def subset(self, traj_indices) -> "Dataset":
        """A new dataset with only the given trajectories (in the given order)."""
        idx = np.asarray(traj_indices, dtype=np.int64)
        steps = np.concatenate([np.arange(self.starts[i], self.starts[i] + self.lengths[i])
                                for i in idx]) if idx.size else np.zeros(0, np.int64)
        lengths = self.lengths[idx]
        starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64) if idx.size \
            else np.zeros(0, np.int64)
        return Dataset(
            self.env_id, self.observations[steps], self.actions[steps], self.raw_rewards[steps],
            self.terminals[steps], self.timeouts[steps], self.preferences[idx], self.returns[idx],
            lengths, starts, self.policy_ids[idx], self.reset_seeds[idx],
            self.final_observations[idx], dict(self.meta))

    def arrays(self) -> dict[str, np.ndarray]:
        return {k: getattr(self, k) for k in (*STEP_FIELDS, *TRAJ_FIELDS)}

    def validate(self, source: str = "dataset") -> "Dataset":
        """Check shapes, dtypes, finiteness and offsets; raise :class:`DatasetError` naming
        the field (and trajectory) of the first violation."""
        validate_arrays(self.arrays(), source)
        return self


def validate_arrays(a: dict[str, np.ndarray], source: str) -> None:
    for name, dtype in {**STEP_FIELDS, **TRAJ_FIELDS}.items():
        if name not in a:
            raise DatasetError(f"{source}: field {name!r} is missing")
        if a[name].dtype != np.dtype(dtype):
            raise DatasetError(f"{source}: field {name!r} has dtype {a[name].dtype}, expected "
                               f"{np.dtype(dtype)}")
    N = a["observations"].shape[0]
    n = a["lengths"].shape[0]
    for name in STEP_FIELDS:
        if a[name].shape[0] != N:
            raise DatasetError(f"{source}: field {name!r} has {a[name].shape[0]} rows, "
                               f"observations has {N}")
    for name in TRAJ_FIELDS:
        if a[name].shape[0] != n:
            raise DatasetError(f"{source}: field {name!r} has {a[name].shape[0]} rows, expected "
                               f"{n} trajectories")
    n_obj = a["raw_rewards"].shape[1] if a["raw_rewards"].ndim == 2 else -1
    for name in ("preferences", "returns"):
        if a[name].ndim != 2 or a[name].shape[1] != n_obj:
            raise DatasetError(f"{source}: field {name!r} must have shape (n_traj, {n_obj})")
    if a["final_observations"].ndim != 2 or a["final_observations"].shape[1] != a["observations"].shape[1]:
        raise DatasetError(f"{source}: field 'final_observations' must have shape (n_traj, obs_dim)")
    lengths, starts = a["lengths"], a["starts"]
    if n and (lengths < 1).any():
        i = int(np.flatnonzero(lengths < 1)[0])
        raise DatasetError(f"{source}: trajectory {i}: field 'lengths' is {lengths[i]} (< 1)")
    expected_starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]) if n else starts
    if n and (starts != expected_starts).any():
        i = int(np.flatnonzero(starts != expected_starts)[0])
        raise DatasetError(f"{source}: trajectory {i}: field 'starts' is {starts[i]}, expected "
                           f"{expected_starts[i]}")
    if int(lengths.sum()) != N:
        raise DatasetError(f"{source}: field 'lengths' sums to {int(lengths.sum())}, but there are "
                           f"{N} steps")
    traj_of_step = np.repeat(np.arange(n), lengths)
    for name in ("observations", "actions", "raw_rewards"):
        bad = ~np.isfinite(a[name]).reshape(N, -1).all(axis=1)
        if bad.any():
            s = int(np.flatnonzero(bad)[0])
            i = int(traj_of_step[s])
            raise DatasetError(f"{source}: trajectory {i}: field {name!r} is not finite at step "
                               f"{s - int(starts[i])}")
    for name in ("preferences", "returns", "final_observations"):
        bad = ~np.isfinite(a[name]).reshape(n, -1).all(axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise DatasetError(f"{source}: trajectory {i}: field {name!r} is not finite")
    prefs = a["preferences"]
    off = (np.abs(prefs.sum(axis=1) - 1.0) > 1e-6) | (prefs < -1e-9).any(axis=1)
    if off.any():
        i = int(np.flatnonzero(off)[0])
        raise DatasetError(f"{source}: trajectory {i}: field 'preferences' {prefs[i].tolist()} is "
                           f"not on the simplex")
    if n:
        sums = np.add.reduceat(a["raw_rewards"], starts, axis=0)
        bad = ~np.isclose(sums, a["returns"], rtol=1e-6, atol=1e-6).all(axis=1)
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            raise DatasetError(f"{source}: trajectory {i}: field 'returns' does not equal the sum "
                               f"of its raw_rewards")


def save(ds: Dataset, path: str | os.PathLike, compression: str | None = "gzip") -> Path:
    """Write ``ds`` to an HDF5 file atomically (temporary file, then rename)."""
    import h5py

    ds.validate(str(path))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    try:
        with h5py.File(tmp, "w") as f:
            f.attrs["format"] = "peda-d4morl"
            f.attrs["format_version"] = FORMAT_VERSION
            f.attrs["env_id"] = ds.env_id
            f.attrs["meta"] = json.dumps(ds.meta, sort_keys=True, default=_json_default)
            for name, arr in ds.arrays().items():
                kw = {}
                if compression and arr.size > 1024:
                    kw = {"compression": compression, "compression_opts": 4, "shuffle": True}
                f.create_dataset(name, data=arr, **kw)
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o).__name__)


def load(path: str | os.PathLike, validate: bool = True) -> Dataset:
    """Load and (by default) validate a dataset file; errors name the file and field."""
    import h5py

    path = Path(path)
    if not path.is_file():
        raise DatasetError(f"dataset file not found: {path}")
    try:
        with h5py.File(path, "r") as f:
            if f.attrs.get("format") != "peda-d4morl":
                raise DatasetError(f"{path}: not a peda D4MORL dataset (missing format attribute)")
            env_id = str(f.attrs["env_id"])
            meta = json.loads(f.attrs.get("meta", "{}"))
            arrays = {}
            for name in (*STEP_FIELDS, *TRAJ_FIELDS):
                if name not in f:
                    raise DatasetError(f"{path}: field {name!r} is missing")
                arrays[name] = f[name][()]
    except DatasetError:
        raise
    except (OSError, KeyError, ValueError) as e:
        raise DatasetError(f"corrupt dataset file {path}: {e}") from None
    if validate:
        validate_arrays(arrays, str(path))
    return Dataset(env_id=env_id, meta=meta, **arrays)
