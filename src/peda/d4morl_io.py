"""Import and export of the original D4MORL pickles (``docs/datasets.md``,
"The original D4MORL pickles").

The authors ship one pickle per dataset, ``{env}_50000_{quality}_{dist}.pkl``: a list of
dicts, one per trajectory, of float64 arrays ``observations``, ``next_observations``,
``actions``, ``raw_rewards`` and ``preference`` (the trajectory's preference on every row)
and ``terminals`` (True on the last row, also when the episode was cut at 500 steps).

A pickle runs code when it is loaded, so :func:`read_pickle` uses a restricted unpickler
that can build nothing but numpy arrays, numpy dtypes/scalars and the builtin containers
the pickle opcodes make (list, dict, tuple, str, bytes, numbers); any other global is
refused with an error naming it, before anything is called.

Mapping onto our format (``docs/datasets.md``): the original layout has no separate
timeout flag, so on import a trajectory of ``max_episode_steps`` (500) rows ends with a
timeout and a shorter one with a termination (only a termination ends an episode early);
``final_observations`` is the last ``next_observations`` row; ``policy_ids`` and
``reset_seeds`` are unknown and set to -1. Our export adds a ``timeouts`` key (the
recorded flags; the authors' loader ignores keys it does not read), and the import uses it
where present, so a real termination at step 500 survives the round trip.

The export pickles arrays as ``numpy.ndarray`` + ``numpy.dtype`` + their raw state, not
through numpy's private ``numpy.core`` / ``numpy._core`` reconstructors (numpy 2 writes
``numpy._core``, which numpy 1 cannot import), so numpy 1.x and 2.x both load it.
"""

from __future__ import annotations

import codecs
import os
import pickle
from pathlib import Path

import numpy as np

from peda.vocab import (DIST_LABELS, DISTRIBUTIONS, ENV_IDS, MAX_EPISODE_STEPS, QUALITIES,
                        parse_dataset_name)

GENERATOR_IMPORT = "peda.d4morl_io.import"
GENERATOR_EXPORT = "peda.d4morl_io.export"
GENERATOR_VERSION = 1
#: Keys of one trajectory dict in the original layout.
ORIGINAL_KEYS = ("observations", "next_observations", "actions", "raw_rewards", "preference",
                 "terminals")


class UnsafePickleError(ValueError):
    """A pickle that asks for anything but numpy arrays, dtypes and builtin containers."""


class D4MORLFormatError(ValueError):
    """A pickle whose content does not follow the original D4MORL layout."""


def _allowed_globals() -> dict[tuple[str, str], object]:
    # numpy 2 pickles from ``numpy._core``; files written under numpy 1 name ``numpy.core``.
    # Both names resolve to the same few functions, looked up here, never imported by name.
    try:
        from numpy._core import multiarray, numeric
    except ImportError:  # numpy < 2
        from numpy.core import multiarray, numeric
    allowed = {("numpy", "ndarray"): np.ndarray, ("numpy", "dtype"): np.dtype,
               # protocol 2 encodes bytes as _codecs.encode(str, "latin1")
               ("_codecs", "encode"): codecs.encode}
    for mod in ("numpy.core", "numpy._core"):
        allowed[(f"{mod}.multiarray", "_reconstruct")] = multiarray._reconstruct
        allowed[(f"{mod}.multiarray", "scalar")] = multiarray.scalar
        allowed[(f"{mod}.numeric", "_frombuffer")] = numeric._frombuffer
    return allowed


class RestrictedUnpickler(pickle.Unpickler):
    """Unpickler that resolves only the globals of :func:`_allowed_globals`."""

    def __init__(self, file, source: str = "pickle"):
        super().__init__(file)
        self._allowed = _allowed_globals()
        self._source = source

    def find_class(self, module: str, name: str):
        obj = self._allowed.get((module, name))
        if obj is None:
            raise UnsafePickleError(
                f"{self._source}: refusing to unpickle global '{module}.{name}': only numpy "
                f"arrays, dtypes and builtin containers are allowed in a D4MORL file")
        return obj

    def persistent_load(self, pid):
        raise UnsafePickleError(f"{self._source}: refusing persistent id {pid!r} in a D4MORL file")


def read_pickle(path: str | os.PathLike):
    """Load a pickle with :class:`RestrictedUnpickler` (never plain ``pickle.load``)."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"D4MORL file not found: {path}")
    with open(path, "rb") as f:
        try:
            return RestrictedUnpickler(f, str(path)).load()
        except UnsafePickleError:
            raise
        except (pickle.UnpicklingError, EOFError, ValueError, TypeError, AttributeError,
                IndexError, MemoryError) as e:
            raise D4MORLFormatError(f"corrupt pickle {path}: {type(e).__name__}: {e}") from None


def parse_name(path: str | os.PathLike) -> dict:
    """``{env}_{n}_{quality}_{dist}`` of a D4MORL file name, or a clear error."""
    stem = Path(path).name
    for suffix in (".pkl", ".pickle", ".h5"):
        if stem.endswith(suffix):
            stem = stem[: -len(suffix)]
    try:
        name = parse_dataset_name(stem)
    except ValueError:
        name = None
    if name is None or name.variant is not None:
        raise ValueError(f"cannot parse env/quality/distribution from the file name {Path(path).name!r} "
                         f"(expected ENV_N_{{{'|'.join(QUALITIES)}}}_{{{'|'.join(DISTRIBUTIONS)}}}.pkl; "
                         f"pass --env)")
    return {"env_id": name.env, "n_traj": name.n_traj, "quality": name.quality, "dist": name.dist}


def _numeric(arr, source: str, key: str, i: int) -> np.ndarray:
    if not isinstance(arr, np.ndarray):
        raise D4MORLFormatError(f"{source}: trajectory {i}: {key!r} is a {type(arr).__name__}, "
                                f"expected a numpy array")
    if arr.dtype.kind not in "biuf":
        raise D4MORLFormatError(f"{source}: trajectory {i}: {key!r} has dtype {arr.dtype}, "
                                f"expected a numeric array")
    return arr


def convert_trajectory(tr, i: int, obs_dim: int, act_dim: int, n_obj: int, source: str,
                       max_steps: int = MAX_EPISODE_STEPS) -> dict:
    """One original trajectory dict -> our per-step and per-trajectory fields."""
    if not isinstance(tr, dict):
        raise D4MORLFormatError(f"{source}: trajectory {i} is a {type(tr).__name__}, expected a dict")
    missing = [k for k in ORIGINAL_KEYS if k not in tr]
    if missing:
        raise D4MORLFormatError(f"{source}: trajectory {i}: missing key(s) {missing}")
    a = {k: _numeric(tr[k], source, k, i) for k in ORIGINAL_KEYS}
    T = a["observations"].shape[0] if a["observations"].ndim == 2 else -1
    expect = {"observations": (T, obs_dim), "next_observations": (T, obs_dim),
              "actions": (T, act_dim), "raw_rewards": (T, n_obj), "preference": (T, n_obj),
              "terminals": (T,)}
    if T < 1:
        raise D4MORLFormatError(f"{source}: trajectory {i}: 'observations' must have shape "
                                f"(T >= 1, {obs_dim}), got {a['observations'].shape}")
    for k, shape in expect.items():
        if a[k].shape != shape:
            raise D4MORLFormatError(f"{source}: trajectory {i}: {k!r} has shape {a[k].shape}, "
                                    f"expected {shape}")
    pref = a["preference"].astype(np.float64)
    if not np.allclose(pref, pref[0], rtol=0, atol=1e-9):
        raise D4MORLFormatError(f"{source}: trajectory {i}: 'preference' is not the same on "
                                f"every row")
    term_in = a["terminals"].astype(bool)
    if term_in[:-1].any():
        raise D4MORLFormatError(f"{source}: trajectory {i}: 'terminals' is True before the "
                                f"last row (row {int(np.flatnonzero(term_in[:-1])[0])})")
    terminals = np.zeros(T, bool)
    timeouts = np.zeros(T, bool)
    if "timeouts" in tr:  # written by our export: the recorded flags
        cut = np.asarray(_numeric(tr["timeouts"], source, "timeouts", i)).astype(bool)
        if cut.shape != (T,) or cut[:-1].any():
            raise D4MORLFormatError(f"{source}: trajectory {i}: 'timeouts' must have shape "
                                    f"({T},) and be True at most on the last row")
        timeouts[-1] = cut[-1]
    else:
        # The original marks the 500-step cut as a terminal too; only length tells them apart.
        timeouts[-1] = T >= max_steps
    terminals[-1] = not timeouts[-1]
    rew = a["raw_rewards"].astype(np.float64)
    return {"observations": a["observations"].astype(np.float32),
            "actions": a["actions"].astype(np.float32), "raw_rewards": rew,
            "terminals": terminals, "timeouts": timeouts, "preferences": pref[0],
            "returns": rew.sum(axis=0), "lengths": T,
            "final_observations": a["next_observations"][-1].astype(np.float32),
            "next_consistent": bool(np.array_equal(
                a["next_observations"][:-1].astype(np.float32),
                a["observations"][1:].astype(np.float32)))}


def check_unshared(data: list, path: Path) -> None:
    """Refuse a pickle whose trajectories (or their arrays) are one object referenced
    several times.

    A pickle stores an object once and may reference it again for a few bytes, so a small
    file could otherwise import as far more steps than it holds: what an import
    materialises is bounded by the bytes of the file only when every trajectory and array
    in it is its own (as ``pickle.dump`` of the authors' lists gives). The message names
    the first repeat and how many steps the file would have imported as."""
    seen_traj: dict[int, int] = {}
    seen_array: dict[int, tuple[int, str]] = {}
    for i, tr in enumerate(data):
        if not isinstance(tr, dict):
            continue   # convert_trajectory names the bad entry
        first = seen_traj.setdefault(id(tr), i)
        repeat = None
        if first != i:
            repeat = f"trajectory {i} is trajectory {first} again"
        else:
            for key, v in tr.items():
                if isinstance(v, np.ndarray):
                    j, k = seen_array.setdefault(id(v), (i, key))
                    if (j, k) != (i, key):
                        repeat = (f"trajectory {i}'s {key!r} is the same array as trajectory "
                                  f"{j}'s {k!r}")
                        break
        if repeat is not None:
            steps = sum(len(t.get("observations", ())) for t in data if isinstance(t, dict))
            raise D4MORLFormatError(
                f"{path}: {repeat} (the pickle references one object several times; its "
                f"{path.stat().st_size:,} bytes would import as {steps:,} steps); a D4MORL "
                f"file holds each trajectory once")


def import_d4morl(path: str | os.PathLike, out: str | os.PathLike, env_id: str | None = None,
                  progress: bool = False, command: list[str] | None = None,
                  chunk_steps: int = 200_000) -> Path:
    """Convert an original D4MORL pickle into our HDF5 format (atomically)."""
    from tqdm import tqdm

    from peda.datasets import DatasetWriter
    from peda.envs import get_task
    from peda.envs.models import build_model
    from peda.provenance import provenance, sha256_file

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"D4MORL file not found: {path}")
    try:
        info = parse_name(path)
    except ValueError:
        if env_id is None:
            raise
        info = {"env_id": env_id, "n_traj": None, "quality": None, "dist": None}
    if env_id is not None:
        info["env_id"] = env_id
    task = get_task(info["env_id"])
    act_dim = build_model(info["env_id"]).nu
    data = read_pickle(path)
    if not isinstance(data, list):
        raise D4MORLFormatError(f"{path}: expected a list of trajectory dicts, got "
                                f"{type(data).__name__}")
    if not data:
        raise D4MORLFormatError(f"{path}: the file holds no trajectories")
    check_unshared(data, path)
    n_consistent = 0
    n_recorded = sum(isinstance(tr, dict) and "timeouts" in tr for tr in data)
    with DatasetWriter(out, info["env_id"], task.obs_dim, act_dim, task.n_obj) as writer:
        pending, steps = [], 0
        for i, tr in enumerate(tqdm(data, desc=f"import {path.name}", unit="traj",
                                    disable=not progress)):
            c = convert_trajectory(tr, i, task.obs_dim, act_dim, task.n_obj, str(path))
            n_consistent += c.pop("next_consistent")
            pending.append(c)
            steps += c["lengths"]
            if steps >= chunk_steps:
                writer.append(_stack(pending))
                pending, steps = [], 0
        writer.append(_stack(pending))
        meta = {
            "name": path.name.rsplit(".", 1)[0], "env_id": info["env_id"],
            "quality": info["quality"], "dist": info["dist"],
            "dist_label": DIST_LABELS.get(info["dist"]), "variant": None,
            "n_traj": writer.n_traj, "n_steps": writer.n_steps,
            "mean_length": writer.n_steps / writer.n_traj,
            "generator": GENERATOR_IMPORT, "generator_version": GENERATOR_VERSION,
            "source": {"file": path.name, "sha256": sha256_file(path),
                       "n_traj_in_name": info["n_traj"]},
            "terminal_rule": _terminal_rule(n_recorded, len(data)),
            "next_observations_consistent": n_consistent,
            # No time or host: the same pickle imported again gives the same bytes.
            "provenance": provenance(command, inputs={"pickle": path}, run_specific=False),
        }
        return writer.close(meta)


def _terminal_rule(n_recorded: int, n: int) -> str:
    length_rule = f"length >= {MAX_EPISODE_STEPS}: timeout, shorter: termination"
    if n_recorded == n:
        return "recorded 'timeouts' flags"
    if n_recorded == 0:
        return length_rule
    return f"recorded 'timeouts' flags in {n_recorded} of {n} trajectories, else {length_rule}"


def _stack(trajs: list[dict]) -> dict:
    out = {k: np.concatenate([t[k] for t in trajs]) if trajs else np.zeros(0)
           for k in ("observations", "actions", "raw_rewards", "terminals", "timeouts")}
    for k in ("preferences", "returns", "final_observations"):
        out[k] = np.stack([t[k] for t in trajs]) if trajs else np.zeros((0, 0))
    out["lengths"] = np.array([t["lengths"] for t in trajs], np.int64)
    out["policy_ids"] = np.full(len(trajs), -1, np.int64)
    out["reset_seeds"] = np.full(len(trajs), -1, np.int64)
    return out


def to_original(ds) -> list[dict]:
    """A :class:`peda.datasets.Dataset` as the original list of trajectory dicts."""
    trajs = []
    for i in range(ds.n_traj):
        t = ds.trajectory(i)
        obs = t["observations"].astype(np.float64)
        nxt = np.concatenate([obs[1:], t["final_observation"][None].astype(np.float64)])
        T = t["length"]
        term = np.zeros(T, bool)
        term[-1] = True  # the original marks timeouts as terminals too
        trajs.append({
            "observations": obs, "next_observations": nxt,
            "actions": t["actions"].astype(np.float64),
            "raw_rewards": t["raw_rewards"].astype(np.float64),
            "preference": np.repeat(t["preference"][None].astype(np.float64), T, axis=0),
            "terminals": term,
            # Not in the original layout: which ends were the step cut, as recorded.
            "timeouts": t["timeouts"].astype(bool),
        })
    return trajs


class PortablePickler(pickle.Pickler):
    """Pickles numpy arrays through public names only: ``numpy.ndarray((0,), dtype)`` then
    ``__setstate__`` with the array's own state, the same steps numpy's reconstructor takes.
    Both numpy 1.x and 2.x resolve ``numpy.ndarray`` and ``numpy.dtype``."""

    def reducer_override(self, obj):
        if type(obj) is np.ndarray:
            if obj.dtype.hasobject:
                raise ValueError("object arrays cannot be exported")
            return np.ndarray, ((0,), obj.dtype), obj.__reduce__()[2]
        return NotImplemented


def dump_portable(obj, f) -> None:
    """Write ``obj`` with :class:`PortablePickler` (protocol 4, Python 3.4+)."""
    PortablePickler(f, protocol=4).dump(obj)


def export_d4morl(path: str | os.PathLike, out: str | os.PathLike) -> Path:
    """Write a dataset file in the original layout (pickle protocol 4, loadable under numpy
    1.x and 2.x; :class:`PortablePickler`), atomically."""
    from peda.datasets import load

    ds = load(path)
    out = Path(out)
    if out.is_dir():
        raise ValueError(f"output path {out} is a directory")
    trajs = to_original(ds)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp = out.with_name(f".{out.name}.{os.getpid()}.tmp")
        f = open(tmp, "wb")
    except OSError as e:
        from peda.provenance import path_os_error

        raise path_os_error(e, out) from None
    try:
        with f:
            dump_portable(trajs, f)
        os.replace(tmp, out)
    except OSError as e:
        from peda.provenance import path_os_error

        raise path_os_error(e, out) from None
    finally:
        if tmp.exists():
            tmp.unlink()
    return out


# --- CLI -----------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("import-d4morl", help="convert an original D4MORL pickle to HDF5",
                       description="Read an original D4MORL .pkl with a restricted unpickler "
                                   "and write our dataset format.")
    p.add_argument("file", help="e.g. MO-Hopper-v2_50000_expert_uniform.pkl")
    p.add_argument("--out", required=True, help="output .h5")
    p.add_argument("--env", default=None, choices=ENV_IDS, metavar="ENV",
                   help="environment id (default: parsed from the name)")
    p.add_argument("--no-progress", action="store_true")
    p.set_defaults(func=_import_cmd)

    e = sub.add_parser("export-d4morl", help="write a dataset in the original D4MORL layout",
                       description="Write an HDF5 dataset as the authors' list-of-dicts pickle.")
    e.add_argument("dataset", help="input .h5")
    e.add_argument("--out", required=True, help="output .pkl")
    e.set_defaults(func=_export_cmd)


def _import_cmd(args) -> int:
    import sys

    print(import_d4morl(args.file, args.out, env_id=args.env, progress=not args.no_progress,
                        command=sys.argv))
    return 0


def _export_cmd(args) -> int:
    print(export_d4morl(args.dataset, args.out))
    return 0
