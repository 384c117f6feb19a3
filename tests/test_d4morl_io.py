"""Import/export of the original D4MORL pickles; the restricted unpickler."""

from __future__ import annotations

import io
import os
import pickle

import numpy as np
import pytest

from peda.cli import main
from peda.d4morl_io import (D4MORLFormatError, UnsafePickleError, export_d4morl, import_d4morl,
                            parse_name, read_pickle, to_original)
from peda.datasets import Dataset, DatasetError, content_hash, load, save
from tests.conftest import rerun_a_second_later_gives_the_same_bytes

HOPPER = "MO-Hopper-v2"  # obs 11, actions 3, objectives 2


def original_layout(lengths, seed=0, obs_dim=11, act_dim=3, n_obj=2):
    """A list of trajectory dicts exactly as the authors' pickles hold them."""
    rng = np.random.default_rng(seed)
    trajs = []
    for T in lengths:
        states = rng.normal(size=(T + 1, obs_dim))
        w = rng.dirichlet(np.ones(n_obj))
        term = np.zeros(T, bool)
        term[-1] = True
        trajs.append({"observations": states[:-1], "next_observations": states[1:],
                      "actions": rng.uniform(-1, 1, size=(T, act_dim)),
                      "raw_rewards": rng.normal(size=(T, n_obj)),
                      "preference": np.repeat(w[None], T, axis=0), "terminals": term})
    return trajs


def write_pickle(path, obj, protocol=4):
    with open(path, "wb") as f:
        pickle.dump(obj, f, protocol=protocol)
    return path


@pytest.mark.parametrize("protocol", [2, 3, 4, 5])
def test_import_original_layout(tmp_path, protocol):
    trajs = original_layout([500, 37, 1, 250])
    src = write_pickle(tmp_path / "MO-Hopper-v2_50000_amateur_wide.pkl", trajs, protocol)
    ds = load(import_d4morl(src, tmp_path / "x.h5"))
    assert ds.env_id == HOPPER and ds.meta["quality"] == "amateur" and ds.meta["dist"] == "wide"
    assert ds.lengths.tolist() == [500, 37, 1, 250]
    assert ds.meta["content_hash"] == content_hash(ds)
    assert ds.meta["next_observations_consistent"] == 4
    for i, t in enumerate(trajs):
        sl = ds.slice(i)
        assert np.array_equal(ds.observations[sl], t["observations"].astype(np.float32))
        assert np.array_equal(ds.actions[sl], t["actions"].astype(np.float32))
        assert np.array_equal(ds.raw_rewards[sl], t["raw_rewards"])
        assert np.array_equal(ds.preferences[i], t["preference"][0])
        assert np.allclose(ds.returns[i], t["raw_rewards"].sum(axis=0))
        assert np.array_equal(ds.final_observations[i], t["next_observations"][-1].astype(np.float32))
    # the 500-step trajectory was cut (timeout); the shorter ones terminated
    last = ds.starts + ds.lengths - 1
    assert ds.timeouts[last].tolist() == [True, False, False, False]
    assert ds.terminals[last].tolist() == [False, True, True, True]
    assert ds.terminals.sum() == 3 and ds.timeouts.sum() == 1
    assert (ds.policy_ids == -1).all() and (ds.reset_seeds == -1).all()


def _our_dataset(lengths, seed=0):
    """A dataset in our format whose terminals/timeouts follow the 500-step rule."""
    rng = np.random.default_rng(seed)
    N = sum(lengths)
    L = np.array(lengths, np.int64)
    starts = np.concatenate([[0], np.cumsum(L)[:-1]]).astype(np.int64)
    rew = rng.normal(size=(N, 2))
    term = np.zeros(N, bool)
    tout = np.zeros(N, bool)
    for s, n in zip(starts, L):
        (tout if n == 500 else term)[s + n - 1] = True
    ds = Dataset(HOPPER, rng.normal(size=(N, 11)).astype(np.float32),
                 rng.uniform(-2, 2, size=(N, 3)).astype(np.float32), rew, term, tout,
                 rng.dirichlet([1, 1], size=len(L)), np.add.reduceat(rew, starts, axis=0), L,
                 starts, np.arange(len(L)), np.arange(len(L)) + 100,
                 rng.normal(size=(len(L), 11)).astype(np.float32),
                 {"quality": "expert", "dist": "uniform"})
    return ds.validate()


def test_round_trip_export_then_import(tmp_path):
    ds = _our_dataset([12, 500, 3, 77])
    save(ds, tmp_path / "ours.h5")
    pkl = export_d4morl(tmp_path / "ours.h5", tmp_path / "MO-Hopper-v2_4_expert_uniform.pkl")
    back = load(import_d4morl(pkl, tmp_path / "back.h5"))
    for name in ("observations", "actions", "raw_rewards", "terminals", "timeouts", "preferences",
                 "lengths", "starts", "final_observations"):
        assert np.array_equal(getattr(back, name), getattr(ds, name)), name
    # returns are not in the original layout: recomputed, equal up to summation order
    assert np.allclose(back.returns, ds.returns, rtol=1e-12, atol=1e-12)
    # the exported file is the original layout, readable by plain pickle, in float64
    with open(pkl, "rb") as f:
        raw = pickle.load(f)  # our own file, written just above
    assert isinstance(raw, list) and len(raw) == 4
    t = raw[1]
    assert set(t) == {"observations", "next_observations", "actions", "raw_rewards",
                      "preference", "terminals", "timeouts"}
    assert t["timeouts"][-1] and not raw[0]["timeouts"].any()
    for k in ("observations", "next_observations", "actions", "raw_rewards", "preference"):
        assert t[k].dtype == np.float64 and t[k].shape[0] == 500
    assert np.array_equal(t["next_observations"][:-1], t["observations"][1:])
    assert t["terminals"][-1] and not t["terminals"][:-1].any()
    assert (t["preference"] == t["preference"][0]).all()


def test_export_of_imported_file_reproduces_the_original(tmp_path):
    trajs = original_layout([20, 500], seed=3)
    trajs = [{**t, **{k: t[k].astype(np.float32).astype(np.float64)
                      for k in ("observations", "next_observations", "actions")}} for t in trajs]
    src = write_pickle(tmp_path / "MO-Hopper-v2_2_expert_narrow.pkl", trajs)
    h5 = import_d4morl(src, tmp_path / "a.h5")
    again = to_original(load(h5))
    for a, b in zip(trajs, again):
        for k in a:
            assert np.array_equal(a[k], b[k]), k


def test_a_termination_at_step_500_survives_the_round_trip(tmp_path):
    """The exported ``timeouts`` carry the recorded flag; length alone would call a real
    termination on step 500 a timeout."""
    ds = _our_dataset([500, 500, 9])
    last = ds.starts + ds.lengths - 1
    ds.timeouts[last[0]], ds.terminals[last[0]] = False, True  # terminated on step 500
    save(ds, tmp_path / "ours.h5")
    pkl = export_d4morl(tmp_path / "ours.h5", tmp_path / "MO-Hopper-v2_3_expert_uniform.pkl")
    back = load(import_d4morl(pkl, tmp_path / "back.h5"))
    assert back.terminals[last].tolist() == [True, False, True]
    assert back.timeouts[last].tolist() == [False, True, False]
    assert back.meta["terminal_rule"] == "recorded 'timeouts' flags"
    # The authors' own files have no timeouts key: the length rule, said so in the meta.
    trajs = [{k: v for k, v in t.items() if k != "timeouts"} for t in read_pickle(pkl)]
    orig = load(import_d4morl(write_pickle(tmp_path / "MO-Hopper-v2_3_expert_wide.pkl", trajs),
                              tmp_path / "orig.h5"))
    assert orig.timeouts[last].tolist() == [True, True, False]
    assert orig.meta["terminal_rule"].startswith("length >= 500")


def test_bad_timeouts_key_is_a_format_error(tmp_path):
    trajs = original_layout([5, 7], seed=1)
    trajs[1]["timeouts"] = np.array([False, True, False, False, False, False, False])
    with pytest.raises(D4MORLFormatError, match="trajectory 1: 'timeouts' must have shape"):
        import_d4morl(write_pickle(tmp_path / "MO-Hopper-v2_2_expert_uniform.pkl", trajs),
                      tmp_path / "x.h5")
    assert not (tmp_path / "x.h5").exists()


class _RecordingUnpickler(pickle.Unpickler):
    """Resolves globals as numpy 1.x could: ``numpy.ndarray``, ``numpy.dtype`` and the
    ``numpy.core`` reconstructors; never ``numpy._core`` (absent before numpy 2)."""

    NUMPY1 = {("numpy", "ndarray"), ("numpy", "dtype"), ("numpy.core.multiarray", "_reconstruct"),
              ("numpy.core.multiarray", "scalar")}

    def __init__(self, f):
        super().__init__(f)
        self.seen = set()

    def find_class(self, module, name):
        self.seen.add((module, name))
        if (module, name) not in self.NUMPY1:
            raise ModuleNotFoundError(f"No module named {module!r} (or no {name!r} in it)")
        return super().find_class(module, name)


def test_export_loads_under_numpy_1_and_2(tmp_path):
    import pickletools

    ds = _our_dataset([12, 500, 3])
    save(ds, tmp_path / "ours.h5")
    pkl = export_d4morl(tmp_path / "ours.h5", tmp_path / "MO-Hopper-v2_3_expert_uniform.pkl")
    data = pkl.read_bytes()
    u = _RecordingUnpickler(io.BytesIO(data))
    trajs = u.load()
    assert u.seen == {("numpy", "ndarray"), ("numpy", "dtype")}
    assert b"_core" not in data and b"numpy.core" not in data
    protocol = max(op.proto for op, _, _ in pickletools.genops(data))
    assert protocol <= 4  # Python >= 3.4
    want = to_original(load(tmp_path / "ours.h5"))
    for a, b in zip(want, trajs):
        assert a.keys() == b.keys()
        for k in a:
            assert np.array_equal(a[k], b[k]) and a[k].dtype == b[k].dtype, k
            assert b[k].flags.writeable, k  # like arrays from numpy's own pickles
    assert len(read_pickle(pkl)) == 3  # and the restricted reader takes it


class _Evil:
    def __init__(self, marker):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def test_malicious_pickle_is_refused_without_running(tmp_path, capsys):
    marker = tmp_path / "PWNED"
    trajs = original_layout([3])
    trajs[0]["extra"] = _Evil(marker)
    src = write_pickle(tmp_path / "MO-Hopper-v2_1_expert_uniform.pkl", trajs)
    with pytest.raises(UnsafePickleError, match=r"refusing to unpickle global '(posix|os|nt)\.system'"):
        read_pickle(src)
    assert not marker.exists()
    out = tmp_path / "out.h5"
    assert main(["import-d4morl", str(src), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert "system" in err and "refusing" in err and len(err.strip().splitlines()) == 1
    assert not marker.exists() and not out.exists()


@pytest.mark.parametrize("payload", [
    pickle.dumps(io.BytesIO(b"x")),                       # an arbitrary class
    b"cbuiltins\neval\n(V1+1\ntR.",                       # builtins.eval call
    b"c__builtin__\ngetattr\n.",                          # py2 builtins
    pickle.dumps(np.random.default_rng(0)),               # numpy, but not an array
])
def test_other_globals_are_refused(tmp_path, payload):
    p = tmp_path / "MO-Hopper-v2_1_expert_uniform.pkl"
    p.write_bytes(payload)
    with pytest.raises(UnsafePickleError, match="refusing to unpickle global"):
        read_pickle(p)


def test_object_arrays_and_bad_layouts_are_format_errors(tmp_path):
    name = "MO-Hopper-v2_1_expert_uniform.pkl"
    cases = {
        "dict": ({"observations": np.zeros((2, 11))}, "expected a list"),
        "empty": ([], "no trajectories"),
        "missing": ([{k: v for k, v in original_layout([4])[0].items() if k != "actions"}],
                    "trajectory 0: missing key"),
        "obsdim": ([{**original_layout([4])[0], "observations": np.zeros((4, 7))}],
                   r"trajectory 0: 'observations' has shape \(4, 7\), expected \(4, 11\)"),
        "objarr": ([{**original_layout([4])[0], "actions": np.empty((4, 3), dtype=object)}],
                   "trajectory 0: 'actions' has dtype object"),
        "pref": ([{**original_layout([4])[0], "preference": np.array([[1, 0], [0, 1.0]] * 2)}],
                 "not the same on every row"),
        "early": ([{**original_layout([4])[0], "terminals": np.array([True, False, False, True])}],
                  "True before the last row"),
    }
    for key, (obj, msg) in cases.items():
        d = tmp_path / key
        d.mkdir()
        src = write_pickle(d / name, obj)
        with pytest.raises(D4MORLFormatError, match=msg):
            import_d4morl(src, d / "out.h5")
        assert not (d / "out.h5").exists(), key
        assert sorted(p.name for p in d.iterdir()) == [name], key  # no temp file left


def test_truncated_pickle_is_a_clear_error(tmp_path):
    data = pickle.dumps(original_layout([30]), protocol=4)
    p = tmp_path / "MO-Hopper-v2_1_expert_uniform.pkl"
    p.write_bytes(data[: len(data) // 2])
    with pytest.raises(D4MORLFormatError, match="corrupt pickle"):
        read_pickle(p)


def test_the_same_pickle_imported_a_second_later_has_the_same_bytes(tmp_path, capsys):
    """No time or host in the imported file: ``peda import-d4morl`` of the same pickle, a
    second later, writes the same bytes."""
    src = write_pickle(tmp_path / "MO-Hopper-v2_50000_amateur_wide.pkl",
                       original_layout([500, 37, 1]))
    out = tmp_path / "out" / "x.h5"
    rerun_a_second_later_gives_the_same_bytes(
        ["import-d4morl", str(src), "--out", str(out), "--no-progress"], out)
    assert "created_utc" not in load(out).meta["provenance"]


def test_file_name_parsing_and_env_override(tmp_path, capsys):
    assert parse_name("MO-Hopper-v3_50000_amateur_narrow.pkl") == {
        "env_id": "MO-Hopper-v3", "n_traj": 50000, "quality": "amateur", "dist": "narrow"}
    with pytest.raises(ValueError, match="pass --env"):
        parse_name("hopper_data.pkl")
    src = write_pickle(tmp_path / "data.pkl", original_layout([5]))
    assert main(["import-d4morl", str(src), "--out", str(tmp_path / "a.h5")]) == 2
    assert "cannot parse" in capsys.readouterr().err
    assert main(["import-d4morl", str(src), "--out", str(tmp_path / "a.h5"), "--env", HOPPER,
                 "--no-progress"]) == 0
    assert load(tmp_path / "a.h5").n_traj == 1
    # a file whose shapes do not fit the named env
    assert main(["import-d4morl", str(src), "--out", str(tmp_path / "b.h5"), "--env",
                 "MO-Ant-v2", "--no-progress"]) == 2
    assert "expected (5, 27)" in capsys.readouterr().err


def test_export_cli_and_errors(tmp_path, capsys):
    ds = _our_dataset([4, 6])
    save(ds, tmp_path / "d.h5")
    assert main(["export-d4morl", str(tmp_path / "d.h5"), "--out", str(tmp_path / "d.pkl")]) == 0
    assert len(read_pickle(tmp_path / "d.pkl")) == 2  # our export passes the restricted reader
    assert main(["export-d4morl", str(tmp_path / "nope.h5"), "--out", str(tmp_path / "e.pkl")]) == 2
    assert "not found" in capsys.readouterr().err
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["export-d4morl", str(tmp_path / "d.h5"), "--out", str(blocker / "e.pkl")]) == 2
    assert (f"cannot use {blocker / 'e.pkl'}: a part of the path is a file, not a directory"
            in capsys.readouterr().err)


#: The content hashes of :func:`_fixed_arrays` (with :data:`FIXED_IDENTITY` for version 2),
#: pinned: every recorded dataset hash (and what Snakemake and DVC see downstream) rests on
#: the hash's definition, so a change of its encoding must show up here, not silently
#: invalidate them. Version 1 (the arrays only) is still read, so its digest stays pinned.
PINNED_CONTENT_HASH_V1 = "a031f75a89c50088924a6581211cc3402b3bd5f087269524573f989cbbf8b2b0"
PINNED_CONTENT_HASH = "409017d1b6127af3dd07483b454002773d110c2b7a737abf7575a398c19f363a"
FIXED_IDENTITY = {"env_id": "MO-Hopper-v2", "quality": "expert", "dist": "uniform",
                  "variant": None, "n_traj": 2}


def _fixed_arrays(step_dtype=np.float32) -> dict:
    T = np.array([3, 2])
    N = int(T.sum())
    return {"observations": np.arange(N * 2, dtype=step_dtype).reshape(N, 2) / 4,
            "actions": np.linspace(-1, 1, N, dtype=step_dtype)[:, None],
            "raw_rewards": np.arange(N * 2, dtype=np.float64).reshape(N, 2) * 0.5,
            "terminals": np.array([0, 0, 1, 0, 0], bool),
            "timeouts": np.array([0, 0, 0, 0, 1], bool),
            "preferences": np.array([[0.25, 0.75], [1.0, 0.0]]),
            "returns": np.array([[3.0, 4.5], [7.0, 8.0]]), "lengths": T,
            "starts": np.array([0, 3]), "policy_ids": np.array([1, 0]),
            "reset_seeds": np.array([11, 12]),
            "final_observations": np.ones((2, 2), step_dtype)}


def test_content_hash_definition_is_pinned(tmp_path):
    """The digest of a small fixed dataset is the pinned one; it does not depend on the
    dtype the arrays arrive in (they are hashed in the format's dtypes) nor on chunking,
    and one changed value changes it."""
    from peda.datasets import ContentHasher

    ident = FIXED_IDENTITY
    assert content_hash(_fixed_arrays(), ident) == PINNED_CONTENT_HASH
    assert content_hash(_fixed_arrays(np.float64), ident) == PINNED_CONTENT_HASH
    assert content_hash(_fixed_arrays(), version=1) == PINNED_CONTENT_HASH_V1
    h, a = ContentHasher(), _fixed_arrays()
    for name, arr in a.items():
        for part in np.array_split(arr, 2):
            h.update(name, part)
    assert h.hexdigest(ident) == PINNED_CONTENT_HASH
    assert h.hexdigest(version=1) == PINNED_CONTENT_HASH_V1
    a["raw_rewards"][4, 1] += 1e-9
    assert content_hash(a, ident) != PINNED_CONTENT_HASH
    # Version 2 covers every identity field: each one changed changes the digest.
    for key, other in (("env_id", "MO-Walker2d-v2"), ("quality", "amateur"),
                       ("dist", "narrow"), ("variant", "holes"), ("n_traj", 3)):
        assert content_hash(_fixed_arrays(), {**ident, key: other}) != PINNED_CONTENT_HASH, key


def _set_meta(path, **changes):
    """Edit a file's metadata in place (``None`` deletes the key); arrays untouched."""
    import json

    import h5py

    with h5py.File(path, "r+") as f:
        meta = json.loads(f.attrs["meta"])
        for k, v in changes.items():
            if v is None:
                meta.pop(k, None)
            else:
                meta[k] = v
        f.attrs["meta"] = json.dumps(meta, sort_keys=True)


def test_both_writers_record_the_content_hash_version(tmp_path):
    from peda.datasets import CONTENT_HASH_VERSION, DatasetWriter, verify_file
    from tests.test_methods import synthetic_dataset

    ds = synthetic_dataset(HOPPER, n_traj=4, T=6)
    saved = save(ds, tmp_path / "saved.h5")
    with DatasetWriter(tmp_path / "streamed.h5", HOPPER, 11, 3, 2) as w:
        w.append({k: v for k, v in ds.arrays().items() if k != "starts"})
        streamed = w.close()
    for path in (saved, streamed):
        assert CONTENT_HASH_VERSION == 2
        assert load(path).meta["content_hash_version"] == CONTENT_HASH_VERSION
        assert verify_file(path)["content_hash"] == content_hash(ds)


def test_an_unknown_content_hash_version_is_refused_in_one_line(tmp_path, capsys):
    """A file whose hash was made by another definition (a newer peda's, or a corrupt
    entry) is named as such, by the loader and by a stage, before the hash is compared;
    so is a file that records no version."""
    from peda.datasets import DatasetError, verify_file
    from tests.test_methods import synthetic_dataset

    path = save(synthetic_dataset(HOPPER, n_traj=4, T=6), tmp_path / "d.h5")
    _set_meta(path, content_hash_version=None)
    for reader in (load, verify_file):
        with pytest.raises(DatasetError, match=r"d\.h5: no content_hash_version next to the "
                                               r"content_hash; re-create the file"):
            reader(path)
    for bad in (3, 0, "1"):
        _set_meta(path, content_hash_version=bad)
        expected = (f"{path}: content hash format version {bad!r} is not one this peda knows "
                    f"(it reads versions 1, 2); re-create the file with this peda, or read it with "
                    f"the peda that wrote it")
        for reader in (load, verify_file):
            with pytest.raises(DatasetError) as e:
                reader(path)
            assert str(e.value) == expected
        out = tmp_path / "rtg.json"
        assert main(["fit-rtg", "--dataset", str(path), "--out", str(out)]) == 2
        assert capsys.readouterr().err == f"peda fit-rtg: error: {expected}\n"
        assert not out.exists()


def _as_version_1(path):
    """Rewrite a file's recorded hash as a version-1 writer made it (the arrays only)."""
    from peda.datasets import verify_file

    arrays = load(path).arrays()
    assert verify_file(path)["content_hash_version"] == 2
    _set_meta(path, content_hash=content_hash(arrays, version=1), content_hash_version=1)


def test_a_file_of_content_hash_version_1_is_still_read(tmp_path, capsys):
    from peda.datasets import read_verified
    from tests.test_methods import synthetic_dataset

    ds = synthetic_dataset(HOPPER, n_traj=4, T=6)
    path = save(ds, tmp_path / "MO-Hopper-v2_4_expert_uniform.h5")
    _as_version_1(path)
    assert load(path).meta["content_hash_version"] == 1
    assert read_verified(path, ("returns",))[2]["returns"].tolist() == ds.returns.tolist()
    out = tmp_path / "rtg.json"
    assert main(["fit-rtg", "--dataset", str(path), "--out", str(out)]) == 0 and out.exists()
    capsys.readouterr()
    # ... and its arrays are still checked.
    import h5py

    with h5py.File(path, "r+") as f:
        f["returns"][0, 0] += 1.0
    with pytest.raises(DatasetError, match=r"content hash mismatch .*arrays hash to"):
        read_verified(path)


@pytest.mark.parametrize("key,value", [("env_id", "MO-Walker2d-v2"), ("quality", "amateur"),
                                       ("dist", "narrow"), ("variant", "holes"),
                                       ("n_traj", 40)])
def test_a_tampered_identity_field_is_refused_by_every_reader(key, value, tmp_path, capsys):
    """The identity is in the version-2 hash: a file whose environment, quality,
    distribution, variant or trajectory count was edited is refused like one whose arrays
    were, by the loader, the verified reader and a stage, which writes nothing."""
    import h5py

    from peda.datasets import read_verified
    from tests.test_methods import synthetic_dataset

    meta = {"quality": "expert", "dist": "uniform", "variant": None, "n_traj": 4}
    ds = synthetic_dataset(HOPPER, n_traj=4, T=6)
    ds.meta = dict(meta)
    path = save(ds, tmp_path / "MO-Hopper-v2_4_expert_uniform.h5")
    if key == "env_id":
        with h5py.File(path, "r+") as f:
            f.attrs["env_id"] = value
    else:
        _set_meta(path, **{key: value})
    for reader in (load, read_verified):
        with pytest.raises(DatasetError, match=r"content hash mismatch .*arrays and identity "
                                               r"hash to .*changed after it was written"):
            reader(path)
    out = tmp_path / "rtg.json"
    assert main(["fit-rtg", "--dataset", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "content hash mismatch" in err and len(err.strip().splitlines()) == 1
    assert not out.exists()


def test_a_pickle_that_references_one_trajectory_many_times_is_refused(tmp_path, capsys):
    """A pickle stores a repeated object once: 400 references to one 500-step trajectory
    are a small file that would import as 200,000 steps. Refused in one line with the
    bound, before anything is written; so is an array shared by two trajectories."""
    tr = original_layout([500])[0]
    src = write_pickle(tmp_path / "MO-Hopper-v2_400_expert_uniform.pkl", [tr] * 400)
    assert src.stat().st_size < 200_000
    out = tmp_path / "x.h5"
    with pytest.raises(D4MORLFormatError, match=r"trajectory 1 is trajectory 0 again \(the "
                                                r"pickle references one object several times; "
                                                r"its [\d,]+ bytes would import as 200,000 "
                                                r"steps\)"):
        import_d4morl(src, out)
    assert not out.exists() and not list(tmp_path.glob(".*.tmp"))
    assert main(["import-d4morl", str(src), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "would import as 200,000 steps" in err[0], err
    assert not out.exists()
    a, b = original_layout([20, 20], seed=3)
    b["preference"] = a["preference"]
    shared = write_pickle(tmp_path / "MO-Hopper-v2_2_expert_uniform.pkl", [a, b])
    with pytest.raises(D4MORLFormatError, match=r"trajectory 1's 'preference' is the same array "
                                                r"as trajectory 0's 'preference'"):
        import_d4morl(shared, out)
    # Distinct trajectories of equal content are not repeats.
    twins = write_pickle(tmp_path / "MO-Hopper-v2_3_expert_uniform.pkl",
                         [original_layout([10], seed=1)[0] for _ in range(3)])
    assert load(import_d4morl(twins, out)).n_traj == 3


def test_a_subset_records_its_own_trajectory_count():
    """The trajectory count is an identity field: a subset's metadata says its own."""
    from tests.test_methods import synthetic_dataset

    ds = synthetic_dataset(HOPPER, n_traj=6, T=5)
    ds.meta = {"n_traj": 6, "n_steps": ds.n_steps, "quality": "expert"}
    part = ds.subset([4, 1])
    assert part.meta == {"n_traj": 2, "n_steps": part.n_steps, "quality": "expert"}
    assert part.n_steps == int(ds.lengths[[4, 1]].sum())
