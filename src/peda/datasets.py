"""D4MORL datasets: the in-memory :class:`Dataset`, the HDF5 file format and its loader.

One HDF5 file per dataset, named like D4MORL: ``{env}_{n_traj}_{quality}_{dist}.h5``
(``docs/datasets.md`` documents every field). Steps of all trajectories are stored
back to back; per-trajectory arrays give each trajectory's ``start`` offset and ``length``.

``load(path)`` validates shapes, dtypes, finiteness and the consistency of offsets,
returns and preferences, names the trajectory and field of any violation, and checks the
arrays and the dataset's identity (environment, quality, distribution, variant,
trajectory count) against the ``content_hash`` their writer recorded (a file edited after
it was written is refused, naming the file). :func:`read_verified` checks dtypes, finiteness
and the content hash reading the file in bounded pieces, for readers that need only a few
small fields.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

FORMAT_VERSION = 1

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
        """A new dataset with only the given trajectories (in the given order); the
        metadata without the recorded ``content_hash``, which was the whole dataset's, and
        with its own trajectory and step counts where the metadata records them."""
        idx = np.asarray(traj_indices, dtype=np.int64)
        meta = {k: v for k, v in self.meta.items()
                if k not in ("content_hash", "content_hash_version")}
        steps = np.concatenate([np.arange(self.starts[i], self.starts[i] + self.lengths[i])
                                for i in idx]) if idx.size else np.zeros(0, np.int64)
        lengths = self.lengths[idx]
        starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64) if idx.size \
            else np.zeros(0, np.int64)
        for key, count in (("n_traj", int(idx.size)), ("n_steps", int(lengths.sum()))):
            if key in meta:
                meta[key] = count
        return Dataset(
            self.env_id, self.observations[steps], self.actions[steps], self.raw_rewards[steps],
            self.terminals[steps], self.timeouts[steps], self.preferences[idx], self.returns[idx],
            lengths, starts, self.policy_ids[idx], self.reset_seeds[idx],
            self.final_observations[idx], meta)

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
    """Write ``ds`` to an HDF5 file atomically (``.NAME.PID.tmp``, then rename).

    ``meta["content_hash"]`` is set to the hash of the arrays written (whatever ``ds.meta``
    said), so :func:`load` can check the file later.
    """
    import h5py

    ds.validate(str(path))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from peda.provenance import remove_stale_tmp

    remove_stale_tmp(path)  # a killed (-9) writer's leftover
    # The writer's pid in the name: concurrent writers do not share a temporary file, and
    # a leftover names the process it came from.
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    meta = {**ds.meta, "content_hash": content_hash(ds),
            "content_hash_version": CONTENT_HASH_VERSION}
    f = None
    try:
        _check_room(tmp, path, sum(a.nbytes for a in ds.arrays().values()))
        f = h5py.File(tmp, "w")
        _write_attrs(f, ds.env_id, meta)
        for name, arr in ds.arrays().items():
            kw = {}
            if compression and arr.size > 1024:
                kw = {"compression": compression, "compression_opts": 4, "shuffle": True}
            f.create_dataset(name, data=arr, track_times=False, **kw)
        f.flush()   # a failed write surfaces here, not inside close() (DatasetWriter.close)
        f.close()
        os.replace(tmp, path)
    except (OSError, RuntimeError) as e:
        from peda.provenance import path_os_error

        error = _hdf5_write_error(e)
        if error is None:
            raise
        _discard_writes(f)
        raise path_os_error(error, path) from None
    finally:
        if f is not None:
            _close_discarding(f)
        if tmp.exists():
            tmp.unlink()
    return path


def _check_room(tmp: Path, path: Path, more: int) -> None:
    """Refuse, as the operating system would (``ENOSPC``, ``EFBIG``), ``more`` bytes that
    would not fit next to ``tmp``: on the file system's free space, or under the process's
    file size limit (``ulimit -f``). HDF5 writes its cached chunks when the file is
    flushed, and a write that fails there can crash the process, so the room is checked
    before HDF5 is handed the data (docs/faults.md)."""
    import errno
    import resource

    # Plus what HDF5 may still hold unwritten: a chunk cache (1 MiB by default) per field
    # and the metadata, as an upper bound.
    need = int(more) + (len(ALL_FIELDS) + 4) * (1 << 20)
    size = tmp.stat().st_size if tmp.exists() else 0
    st = os.statvfs(tmp.parent)
    if st.f_bavail * st.f_frsize < need:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
    limit = resource.getrlimit(resource.RLIMIT_FSIZE)[0]
    if limit != resource.RLIM_INFINITY and size + need > limit:
        raise OSError(errno.EFBIG, os.strerror(errno.EFBIG), str(path))


def _read_error(e: Exception, path) -> Exception:
    """What a failed read of a dataset file is: the operating system's error where it has
    one (too many open files, permission denied, ...), else a damaged file."""
    from peda.provenance import errno_of, path_os_error

    if isinstance(e, OSError) and errno_of(e) is not None:
        return path_os_error(e, path)
    return DatasetError(f"corrupt dataset file {path}: {e}")


def _discard_writes(f) -> None:
    """Point an HDF5 file's descriptor at an anonymous in-memory file: a file being
    discarded after a failed write (a full disk, a size limit) then flushes into nothing
    that can fail when its objects are freed or it is closed, instead of failing inside
    HDF5 again, which can crash the process (docs/faults.md). Where the system has no
    in-memory files the descriptor is left as it is."""
    if f is None or not f.id.valid or not hasattr(os, "memfd_create"):
        return
    try:
        fd = f.id.get_vfd_handle()
    except Exception:   # a driver without a descriptor: nothing to redirect
        return
    sink = os.memfd_create("peda-discarded")
    try:
        os.dup2(sink, fd)
    finally:
        os.close(sink)


def _close_discarding(f) -> None:
    """Close an HDF5 file that is being discarded, without writing to it again. An error
    of the close itself (HDF5's state after a failed flush) is not reported: the file is
    deleted, and the error that made the writer discard it is the one to report."""
    if f is not None and f.id.valid:
        _discard_writes(f)
        try:
            f.close()
        except Exception:  # noqa: BLE001 - see the docstring
            pass


def _hdf5_write_error(e: Exception) -> OSError | None:
    """The operating system's error inside a failed HDF5 write: h5py raises it as an
    ``OSError`` or, from a flush or close, as a ``RuntimeError`` whose text carries the
    errno (``... errno = 27, error message = 'File too large' ...``); None for any other
    error."""
    if isinstance(e, OSError):
        return e
    import re

    m = re.search(r"errno = (\d+)", str(e)) if isinstance(e, RuntimeError) else None
    return OSError(int(m.group(1)), os.strerror(int(m.group(1)))) if m else None


def _write_attrs(f, env_id: str, meta: dict) -> None:
    # Only deterministic content: no HDF5 object timestamps (``track_times=False`` on every
    # dataset), so the same arrays and metadata give the same bytes.
    f.attrs["format"] = "peda-d4morl"
    f.attrs["format_version"] = FORMAT_VERSION
    f.attrs["env_id"] = env_id
    f.attrs["meta"] = json.dumps(meta, sort_keys=True, default=_json_default)


def _json_default(o):
    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(type(o).__name__)


def read_fields(path: str | os.PathLike, fields,
                check_finite: bool = True) -> tuple[str, dict, dict[str, np.ndarray]]:
    """``(env_id, meta, {field: array})`` for some fields of a dataset file.

    For readers that need only the small per-trajectory arrays (``returns``, ``lengths``,
    ...) of a file whose step arrays may be gigabytes; errors name the file and field. Only
    finiteness of the fields read is checked (``check_finite``); :func:`load` and
    :func:`verify_file` check the whole file.
    """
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
            for name in fields:
                if name not in f:
                    raise DatasetError(f"{path}: field {name!r} is missing")
                arrays[name] = f[name][()]
                if check_finite and arrays[name].dtype.kind == "f" and arrays[name].size \
                        and not np.isfinite(arrays[name]).all():
                    bad = ~np.isfinite(arrays[name]).reshape(arrays[name].shape[0], -1).all(axis=1)
                    raise DatasetError(f"{path}: field {name!r} is not finite (row "
                                       f"{int(np.flatnonzero(bad)[0])})")
    except DatasetError:
        raise
    except (OSError, KeyError, ValueError) as e:
        raise _read_error(e, path) from None
    return env_id, meta, arrays


def load(path: str | os.PathLike, validate: bool = True) -> Dataset:
    """Load and (by default) validate a dataset file; errors name the file and field.

    Validation includes the content hash: arrays that do not hash to the recorded
    ``meta["content_hash"]`` (a file changed after it was written) are refused.
    """
    # validate_arrays checks finiteness itself, naming the trajectory and step.
    env_id, meta, arrays = read_fields(path, (*STEP_FIELDS, *TRAJ_FIELDS), check_finite=False)
    if validate:
        validate_arrays(arrays, str(path))
        check_content_hash(path, env_id, meta, _hasher_of(arrays))
    return Dataset(env_id=env_id, meta=meta, **arrays)


def check_content_hash(path, env_id: str, meta: dict, hasher: "ContentHasher") -> None:
    """Refuse a file whose arrays (and, from version 2, identity: :data:`IDENTITY_FIELDS`)
    do not hash to the ``content_hash`` its writer recorded, by the definition it
    recorded (``content_hash_version``)."""
    recorded = meta.get("content_hash")
    if recorded is None:
        raise DatasetError(f"{path}: no content_hash in the file's metadata; it was not written "
                           f"by peda (re-create it with peda collect / import-d4morl)")
    version = check_content_hash_version(path, meta)
    actual = hasher.hexdigest(identity_fields(env_id, meta), version)
    if recorded != actual:
        raise DatasetError(f"{path}: content hash mismatch (recorded {str(recorded)[:12]}..., "
                           f"{'arrays' if version == 1 else 'arrays and identity'} hash to "
                           f"{actual[:12]}...): the file was changed after it was written")
    if meta.get("env_id") not in (None, env_id):
        raise DatasetError(f"{path}: the file's env_id attribute {env_id!r} differs from its "
                           f"metadata's {meta['env_id']!r}: the file was changed after it was "
                           f"written")



def check_content_hash_version(path, meta: dict) -> int:
    """The ``content_hash_version`` a file's writer recorded next to its ``content_hash``;
    refuse a definition this peda does not know, before comparing the hash."""
    version = meta.get("content_hash_version")
    if version is None:
        raise DatasetError(f"{path}: no content_hash_version next to the content_hash; "
                           f"re-create the file with this peda")
    if version not in KNOWN_CONTENT_HASH_VERSIONS:
        known = ", ".join(map(str, KNOWN_CONTENT_HASH_VERSIONS))
        raise DatasetError(f"{path}: content hash format version {version!r} is not one this "
                           f"peda knows (it reads versions {known}); re-create the file with "
                           f"this peda, or read it with the peda that wrote it")
    return version


def verify_file(path: str | os.PathLike, rows_per_read: int = 1 << 20) -> dict:
    """Check a whole dataset file without holding its step arrays in memory; returns the
    file's metadata (:func:`read_verified` without fields)."""
    return read_verified(path, (), rows_per_read)[1]


def read_verified(path: str | os.PathLike, fields=(), rows_per_read: int = 1 << 20
                  ) -> tuple[str, dict, dict[str, np.ndarray]]:
    """``(env_id, meta, {field: array})`` of a dataset file that passes the loader's checks.

    The one verified reader for stages that use only some fields (``dataset-stats``,
    ``evaluate-behavior``, the OOD bands): every field is read in pieces of
    ``rows_per_read`` rows, its dtype and finiteness checked, and the arrays and identity
    hashed against the recorded ``content_hash``, so a file :func:`load` would refuse is
    refused here too, naming the file; only the requested ``fields`` are kept.
    """
    import h5py

    unknown = [name for name in fields if name not in ALL_FIELDS]
    if unknown:
        raise ValueError(f"no field {unknown[0]!r} in the dataset format")
    env_id, meta, small = read_fields(path, ("lengths", "starts"))
    hasher = ContentHasher()
    kept: dict[str, list] = {name: [] for name in fields}
    try:
        with h5py.File(path, "r") as f:
            for name in ALL_FIELDS:
                if name not in f:
                    raise DatasetError(f"{path}: field {name!r} is missing")
                d = f[name]
                if d.dtype != np.dtype({**STEP_FIELDS, **TRAJ_FIELDS}[name]):
                    raise DatasetError(f"{path}: field {name!r} has dtype {d.dtype}")
                for r0 in range(0, max(d.shape[0], 1), rows_per_read):
                    piece = d[r0:r0 + rows_per_read]
                    if piece.dtype.kind == "f":
                        bad = ~np.isfinite(piece).reshape(piece.shape[0], -1).all(axis=1)
                        if bad.any():
                            raise DatasetError(f"{path}: {_where(name, r0 + int(np.flatnonzero(bad)[0]), small)}"
                                               f"field {name!r} is not finite")
                    hasher.update(name, piece)
                    if name in kept:
                        kept[name].append(piece)
    except DatasetError:
        raise
    except (OSError, KeyError, ValueError) as e:
        raise _read_error(e, path) from None
    check_content_hash(path, env_id, meta, hasher)
    return env_id, meta, {name: np.concatenate(pieces) for name, pieces in kept.items()}


def _where(name: str, row: int, small: dict) -> str:
    """``trajectory i: `` (and the step) of a row of field ``name``."""
    if name not in STEP_FIELDS:
        return f"trajectory {row}: "
    i = int(np.searchsorted(small["starts"], row, side="right")) - 1
    return f"trajectory {i}: step {row - int(small['starts'][i])}: "


# --- content hash and streaming writer (collection stage) ----------------------------------
ALL_FIELDS = (*STEP_FIELDS, *TRAJ_FIELDS)

#: The definition of :class:`ContentHasher`'s digest, recorded next to every file's
#: ``content_hash`` (``meta["content_hash_version"]``). A change of the encoding (dtypes,
#: field order, the summary JSON) is a new version, so a file hashed the old way is named
#: as such instead of being refused as tampered. Version 1 covers the arrays; version 2
#: also the dataset's identity (:data:`IDENTITY_FIELDS`), so a file whose environment or
#: quality was edited is refused like one whose arrays were. Files of every known
#: version are read; new files are written with the current one.
CONTENT_HASH_VERSION = 2
KNOWN_CONTENT_HASH_VERSIONS = (1, 2)

#: What names a dataset besides its arrays (docs/datasets.md): the environment (the file's
#: ``env_id`` attribute) and the metadata's quality, preference distribution, variant and
#: trajectory count. Labels of every output made from the file, so covered by the hash.
IDENTITY_FIELDS = ("env_id", "quality", "dist", "variant", "n_traj")


def identity_fields(env_id: str, meta: dict) -> dict:
    """The :data:`IDENTITY_FIELDS` of a dataset with environment ``env_id`` and metadata
    ``meta`` (``None`` for a key the metadata lacks)."""
    return {"env_id": str(env_id), **{k: meta.get(k) for k in IDENTITY_FIELDS[1:]}}


def _canonical_bytes(name: str, arr: np.ndarray) -> bytes:
    # Little-endian, C order, the format's dtype: the hash must not depend on how the
    # array happened to be laid out in memory or on disk.
    dtype = np.dtype({**STEP_FIELDS, **TRAJ_FIELDS}[name]).newbyteorder("<")
    a = np.ascontiguousarray(arr, dtype=dtype)
    return a.tobytes()


class ContentHasher:
    """Incremental sha256 of a dataset's arrays, independent of how they were chunked.

    Each field gets its own running sha256 over its canonical bytes; the content hash is
    the sha256 of ``{field: [dtype, shape, digest]}`` in the format's field order. Appending
    the rows of a field in several pieces gives the same digest as one piece, so a streamed
    collection and the loaded file hash alike (``meta["content_hash"]``).
    """

    def __init__(self):
        import hashlib

        self._h = {name: hashlib.sha256() for name in ALL_FIELDS}
        self._shape: dict[str, list[int]] = {}

    def update(self, name: str, arr: np.ndarray) -> None:
        arr = np.asarray(arr)
        self._h[name].update(_canonical_bytes(name, arr))
        shape = self._shape.setdefault(name, [0, *arr.shape[1:]])
        if list(arr.shape[1:]) != shape[1:]:
            raise DatasetError(f"field {name!r}: rows of shape {arr.shape[1:]} appended to rows of "
                               f"shape {tuple(shape[1:])}")
        shape[0] += int(arr.shape[0])

    def hexdigest(self, identity: dict | None = None,
                  version: int = CONTENT_HASH_VERSION) -> str:
        """The digest of definition ``version``; version 2 needs the dataset's
        :func:`identity_fields`, whose JSON is hashed after the arrays' summary."""
        import hashlib

        summary = {name: [np.dtype({**STEP_FIELDS, **TRAJ_FIELDS}[name]).str,
                          self._shape.get(name, [0]), self._h[name].hexdigest()]
                   for name in ALL_FIELDS}
        if version == 1:
            return hashlib.sha256(json.dumps(summary, sort_keys=False).encode()).hexdigest()
        if version != 2:
            raise DatasetError(f"content hash version {version!r} is not one this peda knows")
        if identity is None or set(identity) != set(IDENTITY_FIELDS):
            raise DatasetError("a version-2 content hash needs the dataset's identity fields "
                               f"({', '.join(IDENTITY_FIELDS)})")
        record = {"arrays": summary, "identity": {k: identity[k] for k in IDENTITY_FIELDS}}
        return hashlib.sha256(json.dumps(record, sort_keys=False,
                                         default=_json_default).encode()).hexdigest()


def content_hash(ds: "Dataset | dict[str, np.ndarray]", identity: dict | None = None,
                 version: int = CONTENT_HASH_VERSION) -> str:
    """sha256 of a dataset's arrays and (version 2) its identity; see
    :class:`ContentHasher`. A :class:`Dataset` gives its own identity (its ``env_id`` and
    ``meta``); a dict of arrays needs ``identity`` (:func:`identity_fields`)."""
    if isinstance(ds, Dataset):
        arrays = ds.arrays()
        identity = identity if identity is not None else identity_fields(ds.env_id, ds.meta)
    else:
        arrays = ds
    return _hasher_of(arrays).hexdigest(identity, version)


def _hasher_of(arrays: dict[str, np.ndarray]) -> ContentHasher:
    """A :class:`ContentHasher` fed every field of ``arrays``."""
    h = ContentHasher()
    for name in ALL_FIELDS:
        h.update(name, arrays[name])
    return h


def identity(ds: Dataset) -> str:
    """The one identity of a dataset, recorded by every artifact made from it (the RTG
    regressor's ``data_hash``, the policy's ``data.hash``, the trainer's checkpoints): its
    :func:`content_hash`. A loaded file's recorded ``meta["content_hash"]`` is that hash
    (:func:`load` checked it against the arrays), so it is not computed again."""
    return str(ds.meta.get("content_hash") or content_hash(ds))


class DatasetWriter:
    """Stream whole trajectories into a dataset file without holding them in memory.

    Rows go into resizable, chunked HDF5 datasets of a temporary file next to ``path``
    (``.{name}.{pid}.tmp``); :meth:`close` writes the metadata (with ``content_hash``) and
    renames the file into place, :meth:`abort` (or an exception inside ``with``) deletes it,
    so a final path never holds a partial dataset. Every appended batch is validated with
    the loader's rules, so the finished file passes :func:`load`.

    ``append`` takes a batch of complete trajectories: the step fields concatenated in
    trajectory order and the per-trajectory fields except ``starts`` (the writer assigns the
    offsets).
    """

    def __init__(self, path: str | os.PathLike, env_id: str, obs_dim: int, act_dim: int,
                 n_obj: int, compression: str | None = "gzip", chunk_rows: int = 8192):
        import h5py

        self.path = Path(path)
        if self.path.is_dir():
            raise ValueError(f"output path {self.path} is a directory")
        self.env_id = env_id
        self.tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp")
        self._f = None
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            from peda.provenance import remove_stale_tmp

            remove_stale_tmp(self.path)  # a killed (-9) collection's leftover
            self._f = h5py.File(self.tmp, "w")
            self._create_fields(obs_dim, act_dim, n_obj, compression, chunk_rows)
        except BaseException as e:
            # Also a signal arriving while the file is being set up: no temporary file stays.
            self.abort()
            if isinstance(e, OSError):
                from peda.provenance import path_os_error

                raise path_os_error(e, self.path) from None
            raise

    def _create_fields(self, obs_dim, act_dim, n_obj, compression, chunk_rows) -> None:
        self._hasher = ContentHasher()
        self.n_steps = 0
        self.n_traj = 0
        trailing = {"observations": (obs_dim,), "actions": (act_dim,), "raw_rewards": (n_obj,),
                    "terminals": (), "timeouts": (), "preferences": (n_obj,),
                    "returns": (n_obj,), "lengths": (), "starts": (), "policy_ids": (),
                    "reset_seeds": (), "final_observations": (obs_dim,)}
        self._trailing = trailing
        kw = {"compression": compression, "compression_opts": 4, "shuffle": True} \
            if compression == "gzip" else ({"compression": compression} if compression else {})
        for name in ALL_FIELDS:
            rows = chunk_rows if name in STEP_FIELDS else max(256, chunk_rows // 32)
            self._f.create_dataset(name, shape=(0, *trailing[name]),
                                   maxshape=(None, *trailing[name]),
                                   dtype=np.dtype({**STEP_FIELDS, **TRAJ_FIELDS}[name]),
                                   chunks=(rows, *trailing[name]), track_times=False, **kw)

    def append(self, batch: dict[str, np.ndarray]) -> None:
        """Append complete trajectories (see the class docstring)."""
        arrays = {name: np.asarray(batch[name], dtype={**STEP_FIELDS, **TRAJ_FIELDS}[name])
                  for name in ALL_FIELDS if name != "starts"}
        lengths = arrays["lengths"]
        if lengths.shape[0] == 0:
            return
        local = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
        arrays["starts"] = local
        validate_arrays(arrays, f"{self.path} (trajectories {self.n_traj}..."
                                f"{self.n_traj + len(lengths) - 1})")
        arrays["starts"] = local + self.n_steps
        _check_room(self.tmp, self.path, sum(a.nbytes for a in arrays.values()))
        try:
            for name in ALL_FIELDS:
                a = arrays[name]
                d = self._f[name]
                n0 = d.shape[0]
                d.resize(n0 + a.shape[0], axis=0)
                d[n0:] = a
                self._hasher.update(name, a)
        except (OSError, RuntimeError) as e:
            from peda.provenance import path_os_error

            error = _hdf5_write_error(e)
            if error is None:
                raise
            _discard_writes(self._f)   # before the failed chunks' objects are freed
            raise path_os_error(error, self.path) from None
        self.n_steps += int(lengths.sum())
        self.n_traj += int(lengths.shape[0])

    def close(self, meta: dict | None = None) -> Path:
        """Write the metadata (``content_hash`` added) and rename into place."""
        meta = dict(meta or {})
        meta["content_hash"] = self._hasher.hexdigest(identity_fields(self.env_id, meta))
        meta["content_hash_version"] = CONTENT_HASH_VERSION
        try:
            _write_attrs(self._f, self.env_id, meta)
            # A failed write of the cached chunks surfaces here, where the file can still be
            # discarded; inside close() it can crash HDF5.
            self._f.flush()
            self._f.close()
            os.replace(self.tmp, self.path)
        except (OSError, RuntimeError) as e:
            from peda.provenance import path_os_error

            error = _hdf5_write_error(e)
            _discard_writes(self._f)
            self.abort()
            if error is None:
                raise
            raise path_os_error(error, self.path) from None
        except BaseException:
            self.abort()
            raise
        return self.path

    def abort(self) -> None:
        """Discard the temporary file (nothing appears at the final path); the HDF5 file is
        closed without another write (:func:`_close_discarding`), once: a file whose close
        failed is not touched again (HDF5 can crash on it)."""
        f, self._f = self._f, None
        try:
            _close_discarding(f)
        finally:
            if self.tmp.exists():
                self.tmp.unlink()

    def __enter__(self) -> "DatasetWriter":
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None or self.tmp.exists():
            # An exception, or a ``with`` body that never called close().
            self.abort()
