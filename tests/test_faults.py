"""Fault injection: tampered and non-finite datasets, signals, broken method modules and
re-collection (docs/faults.md lists every fault tried and what the user sees)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from peda import datasets as D
from peda.cli import main
from tests.conftest import make_tiny_ensemble, rerun_a_second_later_gives_the_same_bytes
from tests.test_methods import synthetic_dataset, tiny

HOPPER = "MO-Hopper-v2"
SRC = Path(__file__).resolve().parents[1] / "src"


def _one_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    return lines[0]


@pytest.fixture
def dataset(tmp_path):
    ds = synthetic_dataset(HOPPER, n_traj=20, T=30, seed=2)
    return D.save(ds, tmp_path / "data" / f"{HOPPER}_20_expert_uniform.h5")


def _edit(path, field, index, value, rehash=False):
    """Change one value of ``field`` in place; ``rehash`` also records the new content hash,
    so only the value itself (not the hash check) can catch it."""
    with h5py.File(path, "r+") as f:
        d = f[field]
        a = d[()]
        a[index] = value
        d[...] = a
    if rehash:
        env_id, meta, arrays = D.read_fields(path, D.ALL_FIELDS, check_finite=False)
        meta["content_hash"] = D.content_hash(arrays, D.identity_fields(env_id, meta))
        with h5py.File(path, "r+") as f:
            f.attrs["meta"] = json.dumps(meta, sort_keys=True)


def _stage_argv(stage: str, dataset: Path, out: Path) -> list[str]:
    return {
        "fit-rtg": ["fit-rtg", "--dataset", str(dataset), "--out", str(out / "rtg.json")],
        "dataset-stats": ["dataset-stats", "--datasets", str(dataset), "--out-dir", str(out)],
        "variant": ["variant", "--kind", "trimmed", "--dataset", str(dataset), "--out",
                    str(out / "v.h5")],
        "export-d4morl": ["export-d4morl", str(dataset), "--out", str(out / "d.pkl")],
        "train": ["train", "--method", "bc_p", "--dataset", str(dataset), "--out",
                  str(out / "model"), "--device", "cpu", "--threads", "1", "--no-progress",
                  *[a for k, v in tiny("bc_p", 2).items() for a in ("--set", f"{k}={v}")]],
    }[stage]


STAGES = ["fit-rtg", "dataset-stats", "variant", "export-d4morl", "train"]


# --- content hash and non-finite values --------------------------------------------------

def test_save_records_the_hash_of_what_it_writes(tmp_path):
    ds = synthetic_dataset(HOPPER, n_traj=5, T=10)
    ds.meta["content_hash"] = "stale"
    path = D.save(ds, tmp_path / "d.h5")
    assert D.load(path).meta["content_hash"] == D.content_hash(ds)
    assert D.verify_file(path)["content_hash"] == D.content_hash(ds)


def test_save_clears_a_killed_writers_temporary_file_and_keeps_a_live_ones(tmp_path):
    ds = synthetic_dataset(HOPPER, n_traj=5, T=10)
    out = tmp_path / "d.h5"
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()  # a pid that no longer runs, as a writer killed by -9 leaves behind
    killed = tmp_path / f".d.h5.{dead.pid}.tmp"
    killed.write_bytes(b"torn")
    live = tmp_path / f".d.h5.{os.getppid()}.tmp"  # a running process: a concurrent writer
    live.write_bytes(b"in progress")
    D.save(ds, out)
    assert not killed.exists()
    assert live.read_bytes() == b"in progress"
    assert D.load(out).meta["content_hash"] == D.content_hash(ds)
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["d.h5", live.name])


def test_load_refuses_a_file_changed_after_it_was_written(dataset):
    _edit(dataset, "actions", (3, 1), 0.123)  # a valid, finite value: only the hash sees it
    with pytest.raises(D.DatasetError, match="content hash mismatch") as e:
        D.load(dataset)
    assert str(dataset) in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(D.DatasetError, match="content hash mismatch"):
        D.verify_file(dataset, rows_per_read=7)  # streamed in pieces: same hash, same refusal


def test_load_refuses_a_file_without_a_content_hash(dataset):
    with h5py.File(dataset, "r+") as f:
        meta = json.loads(f.attrs["meta"])
        del meta["content_hash"]
        f.attrs["meta"] = json.dumps(meta)
    with pytest.raises(D.DatasetError, match="no content_hash"):
        D.load(dataset)


@pytest.mark.parametrize("stage", STAGES)
def test_every_stage_refuses_a_tampered_dataset(stage, dataset, tmp_path, capsys):
    _edit(dataset, "actions", (3, 1), 0.123)
    out = tmp_path / "out"
    assert main(_stage_argv(stage, dataset, out)) == 2
    line = _one_line(capsys.readouterr().err)
    assert "content hash mismatch" in line and str(dataset) in line
    assert not out.exists() or not any(out.rglob("*"))


@pytest.mark.parametrize("stage", STAGES)
@pytest.mark.parametrize("field,index,value", [
    ("observations", (4, 2), np.nan), ("actions", (7, 0), np.inf),
    ("final_observations", (1, 0), -np.inf)])
def test_every_stage_refuses_non_finite_values(stage, field, index, value, dataset, tmp_path,
                                               capsys):
    """Even with a matching content hash (a file written by other software)."""
    _edit(dataset, field, index, value, rehash=True)
    out = tmp_path / "out"
    assert main(_stage_argv(stage, dataset, out)) == 2
    line = _one_line(capsys.readouterr().err)
    assert f"field {field!r} is not finite" in line and str(dataset) in line
    assert not out.exists() or not any(out.rglob("*"))


def test_partial_readers_refuse_non_finite_fields(dataset):
    _edit(dataset, "returns", (2, 1), np.nan, rehash=True)
    with pytest.raises(D.DatasetError, match="field 'returns' is not finite"):
        D.read_fields(dataset, ("returns", "preferences"))


# --- signals -----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def behavior_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("behavior")
    make_tiny_ensemble(HOPPER, 3, seed=0, episodes=1).save(root / HOPPER)
    return root


# SIGHUP: a dropped ssh connection.
@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT, signal.SIGHUP])
def test_a_signal_ends_collect_in_one_line_and_leaves_no_file(signum, behavior_root, tmp_path):
    root = behavior_root
    out_dir = tmp_path / "d4morl"
    out = out_dir / f"{HOPPER}_100000_amateur_uniform.h5"
    env = {**os.environ, "PYTHONPATH": str(SRC), "OMP_NUM_THREADS": "1"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "peda", "collect", "--env", HOPPER, "--quality", "amateur",
         "--dist", "uniform", "--n-traj", "100000", "--seed", "0", "--out", str(out),
         "--behavior-dir", str(root), "--no-progress"],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        # The writer's temporary file exists from before the first step until the rename:
        # once it is there, the stage is provably mid-collection (100,000 trajectories
        # take minutes).
        deadline = time.monotonic() + 120
        while not (out_dir.is_dir() and any(out_dir.glob(".*.tmp"))):
            assert proc.poll() is None, proc.communicate()
            assert time.monotonic() < deadline, "collect never started writing"
            time.sleep(0.05)
        proc.send_signal(signum)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == 128 + signum
    line = _one_line(err)
    assert line == (f"peda collect: interrupted by {signal.Signals(signum).name}; stopped "
                    f"before finishing, temporary files removed")
    assert list(out_dir.iterdir()) == []


def test_an_interrupt_while_the_writer_sets_up_leaves_no_file(tmp_path, monkeypatch):
    """The window the signal test can hit: the temporary file exists, the fields do not."""
    def interrupted(self, *args):
        raise KeyboardInterrupt

    monkeypatch.setattr(D.DatasetWriter, "_create_fields", interrupted)
    with pytest.raises(KeyboardInterrupt):
        D.DatasetWriter(tmp_path / "out" / "d.h5", HOPPER, 11, 3, 2)
    assert list((tmp_path / "out").iterdir()) == []


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
def test_a_signal_python_swallows_still_ends_the_stage_with_its_status(capsys):
    """A signal whose exception lands in a weakref callback (where Python prints and ignores
    exceptions) is not lost: the stage runs to its end and exits 128 + signal, saying so."""
    import argparse
    import weakref

    from peda.cli import run_stage

    class Thing:
        pass

    def stage(args):
        thing = Thing()
        ref = weakref.ref(thing, lambda _: os.kill(os.getpid(), signal.SIGTERM))
        del thing  # the callback runs here, and the handler's exception is ignored in it
        assert ref() is None
        return 0

    assert run_stage(argparse.Namespace(func=stage), "peda toy") == 128 + signal.SIGTERM
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1] == "peda toy: interrupted by SIGTERM as it finished; its outputs are complete"
    assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL  # the handler is put back


def test_an_interrupt_ends_the_progress_bar_line_before_its_message(capsys):
    """SIGTERM while a progress bar is drawn: the message is a line of its own, not the
    tail of the bar's line."""
    import argparse

    from tqdm import tqdm

    from peda.cli import run_stage

    def stage(args):
        bar = tqdm(total=10, desc="toy", file=sys.stderr, disable=False)  # left open, as
        bar.update(3)                                   # a rollout loop's bar is on a signal
        os.kill(os.getpid(), signal.SIGTERM)
        bar.update(1)
        return 0

    assert run_stage(argparse.Namespace(func=stage), "peda toy") == 128 + signal.SIGTERM
    lines = capsys.readouterr().err.replace("\r", "\n").splitlines()
    assert lines[-1] == ("peda toy: interrupted by SIGTERM; stopped before finishing, "
                         "temporary files removed")


# --- broken method modules ---------------------------------------------------------------

@pytest.fixture
def broken_methods(tmp_path, monkeypatch):
    """An extra directory on ``peda.methods.__path__`` holding a module with a syntax error
    and one with a failing import."""
    import peda.methods as pkg
    from peda.methods import registry

    extra = tmp_path / "more_methods"
    extra.mkdir()
    (extra / "zz_syntax.py").write_text("def broken(:\n    pass\n")
    (extra / "zz_import.py").write_text("import peda_no_such_module_xyz\n")
    monkeypatch.setattr(pkg, "__path__", [*pkg.__path__, str(extra)])
    yield extra
    monkeypatch.undo()
    registry.discover(refresh=True)


def test_a_broken_method_module_is_one_line_and_the_others_still_work(broken_methods, capsys):
    from peda.methods import registry

    registry.discover(refresh=True)
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [
        f"peda: warning: method module skipped: {broken_methods / 'zz_import.py'}, line 1: "
        f"ModuleNotFoundError: No module named 'peda_no_such_module_xyz'",
        f"peda: warning: method module skipped: {broken_methods / 'zz_syntax.py'}, line 1: "
        f"SyntaxError: invalid syntax"]
    assert {"modt_p", "morvs_p", "bc_p", "cql_p"} <= set(registry.METHODS)
    assert registry.get_method("bc_p").name == "bc_p"
    with pytest.raises(ValueError) as e:
        registry.get_method("zz")
    assert "zz_syntax.py" in str(e.value) and "zz_import.py" in str(e.value)


def test_train_still_runs_with_a_broken_method_module(broken_methods, dataset, tmp_path,
                                                     capsys):
    from peda.methods import registry

    registry.discover(refresh=True)
    capsys.readouterr()
    out = tmp_path / "model"
    assert main(_stage_argv("train", dataset, tmp_path)) == 0
    assert (out / "policy.json").is_file()
    capsys.readouterr()
    argv = _stage_argv("train", dataset, tmp_path / "nope")
    argv[argv.index("bc_p")] = "zz"
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert "unknown method 'zz'" in line and "zz_syntax.py, line 1: SyntaxError" in line


def test_a_syntax_error_in_a_package_method_file_names_it(tmp_path):
    """The real package (a copy of src/peda) with a broken file: one warning line, and a
    method of another file trains."""
    pkg = tmp_path / "src"
    shutil.copytree(SRC / "peda", pkg / "peda",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    broken = pkg / "peda" / "methods" / "cql.py"
    broken.write_text(broken.read_text() + "\ndef oops(:\n")
    env = {**os.environ, "PYTHONPATH": str(pkg), "OMP_NUM_THREADS": "1"}
    code = "from peda.methods import get_method; print(get_method('bc_p').name)"
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0 and r.stdout.strip() == "bc_p", r.stderr
    line = _one_line(r.stderr)
    assert line.startswith(f"peda: warning: method module skipped: {broken}, line ")
    assert "SyntaxError" in line


# --- re-collection -----------------------------------------------------------------------

def test_recollection_gives_identical_bytes(behavior_root, tmp_path, capsys):
    root = behavior_root
    out = tmp_path / "d4morl" / f"{HOPPER}_6_amateur_wide.h5"
    argv = ["collect", "--env", HOPPER, "--quality", "amateur", "--dist", "wide", "--n-traj",
            "6", "--seed", "1", "--out", str(out), "--behavior-dir", str(root), "--no-progress"]
    rerun_a_second_later_gives_the_same_bytes(argv, out)
    assert "collected in" in capsys.readouterr().err  # the run's time goes to the log


# --- the row's fault injected into the stage command, a good output already there -------

def _kept(*paths) -> dict:
    """Bytes and modification time of each path (None where absent): 'nothing written'."""
    return {p: (p.read_bytes(), p.stat().st_mtime_ns) if p.exists() else None for p in paths}


def _behavior_argv(root, dataset, out, quality="expert") -> list[str]:
    return ["evaluate-behavior", "--env", HOPPER, "--quality", quality, "--behavior-dir",
            str(root), "--dataset", str(dataset), "--out", str(out), "--divisions", "2",
            "--episodes", "1", "--no-progress"]


@pytest.fixture
def behavior_result(behavior_root, dataset, tmp_path, capsys):
    """A good ``evaluate-behavior`` result, written before the fault is tried."""
    out = tmp_path / "eval" / "behavior.json"
    assert main(_behavior_argv(behavior_root, dataset, out)) == 0
    capsys.readouterr()
    return out


def _refused(argv, capsys, kept: dict, status: int = 2) -> str:
    before = {p: v for p, v in kept.items()}
    assert main(argv) == status
    line = _one_line(capsys.readouterr().err)
    assert _kept(*kept) == before  # no output created, none changed
    return line


def test_evaluate_behavior_refuses_non_finite_returns_and_writes_nothing(
        behavior_root, dataset, behavior_result, tmp_path, capsys):
    """The partial reader of `evaluate-behavior` (returns and preferences only), run as the
    stage: exit 2, one line naming the file, field and row, the previous result untouched."""
    _edit(dataset, "returns", (2, 1), np.nan, rehash=True)
    npz = behavior_result.with_suffix(".npz")
    line = _refused(_behavior_argv(behavior_root, dataset, behavior_result), capsys,
                    _kept(behavior_result, npz))
    assert line == (f"peda evaluate-behavior: error: {dataset}: trajectory 2: field 'returns' "
                    f"is not finite")
    fresh = tmp_path / "eval" / "other.json"
    _refused(_behavior_argv(behavior_root, dataset, fresh), capsys,
             _kept(fresh, fresh.with_suffix(".npz")))


def _drop_field(path, field):
    with h5py.File(path, "r+") as f:
        del f[field]


def _set_meta(path, **changes):
    with h5py.File(path, "r+") as f:
        meta = json.loads(f.attrs["meta"])
        meta.update(changes)
        meta = {k: v for k, v in meta.items() if v is not None}
        f.attrs["meta"] = json.dumps(meta, sort_keys=True)


@pytest.mark.parametrize("damage,message", [
    (lambda p: _edit(p, "returns", (2, 1), 123.0), "content hash mismatch"),
    (lambda p: _edit(p, "preferences", (0,), [0.3, 0.7]), "content hash mismatch"),
    (lambda p: _edit(p, "observations", (5, 0), 0.5), "content hash mismatch"),
    (lambda p: _set_meta(p, quality="amateur", content_hash=None), "no content_hash"),
    (lambda p: _set_meta(p, dist="narrow"), "content hash mismatch"),
    (lambda p: _drop_field(p, "actions"), "field 'actions' is missing"),
], ids=["returns", "preferences", "observations", "no-hash", "identity", "missing-field"])
def test_evaluate_behavior_reads_the_dataset_through_the_verified_reader(
        damage, message, behavior_root, dataset, behavior_result, tmp_path, capsys):
    """Every file the other stages refuse, `evaluate-behavior` refuses too, before any
    roll-out, and its earlier result stays as it was."""
    damage(dataset)
    kept = _kept(behavior_result, behavior_result.with_suffix(".npz"))
    line = _refused(_behavior_argv(behavior_root, dataset, behavior_result), capsys, kept)
    assert line.startswith("peda evaluate-behavior: error: ") and message in line, line
    assert str(dataset) in line


def test_evaluate_behavior_refuses_a_dataset_of_another_env_or_quality(
        behavior_root, behavior_result, tmp_path, capsys):
    swimmer = D.save(synthetic_dataset("MO-Swimmer-v2", n_traj=5, T=10, seed=1),
                     tmp_path / "MO-Swimmer-v2_5_expert_uniform.h5")
    kept = _kept(behavior_result, behavior_result.with_suffix(".npz"))
    line = _refused(_behavior_argv(behavior_root, swimmer, behavior_result), capsys, kept)
    assert line == (f"peda evaluate-behavior: error: dataset {swimmer} is for MO-Swimmer-v2, "
                    f"not {HOPPER}")
    ds = synthetic_dataset(HOPPER, n_traj=5, T=10, seed=1)
    ds.meta["quality"] = "expert"
    hopper = D.save(ds, tmp_path / f"{HOPPER}_5_expert_uniform.h5")
    line = _refused(_behavior_argv(behavior_root, hopper, behavior_result, "amateur"), capsys,
                    kept)
    assert line == (f"peda evaluate-behavior: error: dataset {hopper} is expert data, "
                    f"not amateur")


@pytest.mark.parametrize("bad", ["NaN", "Infinity", "-Infinity"])
def test_a_non_finite_rtg_coefficient_stops_train_and_evaluate(bad, dataset, tmp_path, capsys):
    """An RTG JSON with NaN / +Inf / -Inf as a coefficient (Python's json reads them) given to
    the stages that read it: exit 2, one line, the previous model and result untouched."""
    rtg = tmp_path / "rtg.json"
    assert main(["fit-rtg", "--dataset", str(dataset), "--out", str(rtg)]) == 0
    model = tmp_path / "model"
    assert main(_stage_argv("train", dataset, tmp_path)) == 0
    result = tmp_path / "eval" / "seed0.json"
    evaluate = ["evaluate", "--policy", str(model), "--rtg", str(rtg), "--out", str(result),
                "--divisions", "2", "--episodes", "1", "--no-progress"]
    assert main(evaluate) == 0
    capsys.readouterr()
    d = json.loads(rtg.read_text())
    d["coef"][0][0] = float(bad.replace("Infinity", "inf"))
    rtg.write_text(json.dumps(d))  # json.dumps writes NaN / Infinity / -Infinity
    assert bad in rtg.read_text()
    want = f"{rtg}: coefficients are not finite"
    kept = _kept(*sorted(model.iterdir()), result, result.with_suffix(".npz"))
    assert _refused([*_stage_argv("train", dataset, tmp_path), "--rtg", str(rtg)], capsys,
                    kept) == f"peda train: error: {want}"
    assert _refused(evaluate, capsys, kept) == f"peda evaluate: error: {want}"


@pytest.mark.parametrize("stage", ["fit-rtg", "variant", "train"])
def test_a_truncated_dataset_file_is_one_line_and_nothing_is_written(stage, dataset, tmp_path,
                                                                     capsys):
    out = tmp_path / "out"
    assert main(_stage_argv(stage, dataset, out)) == 0  # a good output first
    capsys.readouterr()
    truncated = tmp_path / "bad.h5"
    truncated.write_bytes(dataset.read_bytes()[:500])
    kept = _kept(*sorted(p for p in out.rglob("*") if p.is_file()))
    line = _refused(_stage_argv(stage, truncated, out), capsys, kept)
    assert line.startswith(f"peda {stage}: error: corrupt dataset file {truncated}: "), line
    assert "truncated" in line or "signature" in line, line  # h5py's own reason, kept


@pytest.mark.parametrize("fault,kind", [
    ("\ndef oops(:\n", "SyntaxError"),
    ("\nimport peda_no_such_module_xyz\n", "ModuleNotFoundError")])
def test_an_import_error_in_peda_while_a_stage_runs(fault, kind, behavior_root, dataset,
                                                    behavior_result, tmp_path):
    """A copy of src/peda whose `metrics.py` (imported only once `evaluate-behavior` runs)
    is broken: exit 1, one line naming the file and the error, the previous result kept."""
    pkg = tmp_path / "src"
    shutil.copytree(SRC / "peda", pkg / "peda",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    broken = pkg / "peda" / "metrics.py"
    n_lines = len(broken.read_text().splitlines())
    broken.write_text(broken.read_text() + fault)
    env = {**os.environ, "PYTHONPATH": str(pkg), "OMP_NUM_THREADS": "1"}
    kept = _kept(behavior_result, behavior_result.with_suffix(".npz"))
    r = subprocess.run([sys.executable, "-m", "peda",
                        *_behavior_argv(behavior_root, dataset, behavior_result)],
                       env=env, capture_output=True, text=True, timeout=300)
    assert r.returncode == 1, r.stderr
    line = _one_line(r.stderr)
    where = f"line {n_lines + 2}"
    if kind == "SyntaxError":  # the file that does not parse
        assert line.startswith(f"peda evaluate-behavior: error: cannot import {broken}, "
                               f"{where}: SyntaxError: "), line
    else:  # the module that is missing, and the file and line that import it
        assert line == (f"peda evaluate-behavior: error: cannot import peda_no_such_module_xyz "
                        f"(via {broken}, {where}): ModuleNotFoundError: No module named "
                        f"'peda_no_such_module_xyz'")
    assert _kept(*kept) == kept
