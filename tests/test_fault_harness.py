"""The fault campaign: every case of tests/fault_catalogue.py through the real command line.

A small workspace is built once per session (a 4-trajectory Swimmer dataset, its pickle,
its RTG regressor, a 2-step bc_p model, a tiny behaviour ensemble, a results tree, a workflow
config, a 10-trajectory dataset with its variants and their results for ood-report, a
one-run budget study config, a behaviour work directory) and every writing stage is run once
onto it, so each stage's output is there as an earlier output. Each case copies that
workspace, does its damage, runs ``python -m peda STAGE ...`` in it and asserts: the exit
status, exactly one stderr line ``peda STAGE: error: ...`` matching the case and naming no
temporary file (a signalled stage: the interrupted line last), no traceback, no temporary
file, and every file of the workspace as it was, bytes and modification time, with nothing
added. OS errors other than EFBIG, ENOTDIR and EISDIR, and a flush or close that fails
inside HDF5, are injected by tests/faultinject/sitecustomize.py in the subprocess only. A
signal at a random point (``signal-random``) first runs the stage uninterrupted in the same
workspace to learn its renames and files, then stops a fresh copy at a seeded one of those
renames: a file renamed before it must be the uninterrupted run's, every other file as it
was.
"""

from __future__ import annotations

import json
import os
import pickle
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from tests import fault_catalogue as C

REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src"
INJECT = Path(__file__).resolve().parent / "faultinject"


def _env(ws: Path, base: Path, **extra) -> dict:
    env = {**os.environ, "PYTHONPATH": str(SRC), "OMP_NUM_THREADS": "1",
           "MPLCONFIGDIR": str(base / "mpl"), "HOME": str(ws / "home"),
           "TMPDIR": str(ws / "tmp")}
    for k in ("PEDA_FAULT_ERRNO", "PEDA_FAULT_DIR", "PEDA_FAULT_HDF5_CLOSE",
              "MINARI_DATASETS_PATH"):
        env.pop(k, None)
    env.update(extra)
    return env


def _stage_argv(stage: str, out: str | None = None) -> list[str]:
    st = C.STAGES[stage]
    out = out or st.out or ""
    return [a.replace("{out}", out).replace("{work}", out.removesuffix(".tar.gz"))
            for a in st.argv]


def _peda(ws: Path, base: Path, argv, **env):
    r = subprocess.run([sys.executable, "-m", "peda", *map(str, argv)], cwd=ws,
                       env=_env(ws, base, **env), capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, (argv, r.stderr[-3000:])
    return r


# --- the workspace ------------------------------------------------------------------------

STUDY = C.STUDY


def _build(base: Path) -> None:
    from peda import datasets as D
    from tests.conftest import make_tiny_ensemble
    from tests.test_methods import synthetic_dataset
    from tests.test_tables import write_synthetic_results

    for d in ("in", "out", "mpl"):
        (base / d).mkdir(parents=True, exist_ok=True)
    ds = synthetic_dataset(C.SWIMMER, n_traj=4, T=20, seed=3)
    ds.meta.update(quality="expert", dist="uniform")
    D.save(ds, base / C.DATASET)
    make_tiny_ensemble(C.SWIMMER, 3, seed=0, episodes=1).save(base / "in" / "behavior" / C.SWIMMER)
    write_synthetic_results(base / "in" / "eval")
    (base / "in" / "config.yaml").write_bytes((REPO / "config" / "smoke.yaml").read_bytes())
    (base / "in" / "study.yaml").write_text(yaml.safe_dump(STUDY))
    _peda(base, base, ["export-d4morl", C.DATASET, "--out", C.PICKLE])
    _peda(base, base, _stage_argv("fit-rtg"))
    shutil.copy2(base / C.STAGES["fit-rtg"].out, base / "in" / "rtg.json")
    _peda(base, base, _stage_argv("train"))
    shutil.copytree(base / C.STAGES["train"].out, base / "in" / "model")
    shutil.copytree(base / "in" / "model", base / "in" / "models" / "bc_p" / C.NAME / "seed0")
    shutil.copytree(base / "in" / "behavior", base / C.STAGES["behavior-report"].out)
    from tests.test_ood import N as OOD_N, _front as ood_front, _results as ood_results

    assert OOD_N == C.OOD_N, "the ood-report stage's --n-traj is not its results' size"

    ds = synthetic_dataset(C.SWIMMER, n_traj=C.OOD_N, T=20, seed=4)
    ds.meta.update(quality="expert", dist="uniform")
    D.save(ds, base / C.OOD_DATASET)
    for kind in ("shattered", "trimmed"):
        _peda(base, base, ["variant", "--kind", kind, "--dataset", C.OOD_DATASET, "--out",
                           C.OOD_DATASET.replace(".h5", f"_{kind}.h5")])
    ood_results(base / "in" / "ood-eval")
    ood_front(base / "in" / "ood-front")
    work = base / C.STAGES["behavior-pack"].out.removesuffix(".tar.gz") / C.SWIMMER
    work.mkdir(parents=True)
    (work / "state.json").write_text('{"done": false}\n')
    for stage in C.WRITERS:
        if stage not in ("fit-rtg", "train"):
            _peda(base, base, _stage_argv(stage))
    for p in base.rglob("*"):
        assert not p.name.endswith(".tmp"), p


@pytest.fixture(scope="session")
def base(tmp_path_factory):
    """The workspace, built once (and shared by the xdist workers of one run)."""
    from filelock import FileLock

    root = tmp_path_factory.getbasetemp()
    root = root.parent if os.environ.get("PYTEST_XDIST_WORKER") else root
    base = root / "fault-workspace"
    with FileLock(str(root / "fault-workspace.lock")):
        if not (base / "ready").exists():
            shutil.rmtree(base, ignore_errors=True)
            _build(base)
            (base / "ready").touch()
    return base


def _files(ws: Path) -> dict:
    """Every file of the workspace (its home and scratch directories aside) -> (bytes, mtime)."""
    return {str(p.relative_to(ws)): (p.read_bytes(), p.stat().st_mtime_ns)
            for p in sorted(ws.rglob("*")) if p.is_file()
            and p.relative_to(ws).parts[0] not in ("home", "tmp")}


def _dirs(ws: Path) -> set:
    return {str(p.relative_to(ws)) for p in ws.rglob("*") if p.is_dir()}


#: A line tqdm draws (``DESC:  42%|####  | 1/2 [...]``).
_PROGRESS = re.compile(r"^\s*[^:|]*:\s+\d+%\|")

# --- what each fault does ------------------------------------------------------------------

def _h5_edit(path: Path, fn, rehash: bool = False) -> None:
    import h5py

    with h5py.File(path, "r+") as f:
        fn(f)
    if rehash:
        import peda.datasets as D

        env_id, meta, arrays = D.read_fields(path, D.ALL_FIELDS, check_finite=False)
        meta["content_hash"] = D.content_hash(arrays, identity=D.identity_fields(env_id, meta))
        with h5py.File(path, "r+") as f:
            f.attrs["meta"] = json.dumps(meta, sort_keys=True)


def _set(field, index, value):
    def fn(f):
        a = f[field][()]
        a[index] = value
        f[field][...] = a
    return fn


def _meta(key, value):
    def fn(f):
        meta = json.loads(f.attrs["meta"])
        if value is None:
            meta.pop(key)
        else:
            meta[key] = value
        f.attrs["meta"] = json.dumps(meta, sort_keys=True)
        if key == "env_id":
            f.attrs["env_id"] = value
    return fn


def _dataset_fault(key: str, ds: Path) -> None:
    if key == "tampered":
        _h5_edit(ds, _set("actions", (3, 1), 0.123))
    elif key == "tampered-returns":
        _h5_edit(ds, _set("returns", 1, 7.5))
    elif key == "nan":
        _h5_edit(ds, _set("observations", (4, 2), float("nan")), rehash=True)
    elif key == "truncated":
        data = ds.read_bytes()
        ds.write_bytes(data[:len(data) // 2])
    elif key == "no-hash":
        _h5_edit(ds, _meta("content_hash", None))
    elif key == "missing-field":
        def drop(f):
            del f["actions"]
        _h5_edit(ds, drop)
    elif key == "tampered-env":
        _h5_edit(ds, _meta("env_id", "MO-Foo-v2"))
    elif key == "tampered-quality":
        _h5_edit(ds, _meta("quality", "amateur"))
    else:
        raise AssertionError(key)


DATASET_FAULTS = {"tampered", "tampered-returns", "nan", "truncated", "no-hash", "missing-field",
                  "tampered-env", "tampered-quality"}
SETS = {"lr-nan": "lr=nan", "lr-inf": "lr=inf", "lr-huge": "lr=1e9",
        "weight-decay-nan": "weight_decay=nan"}
ERRNO = {"ENOSPC", "EROFS", "EACCES", "EMFILE"}
#: The address space a stage asked for an absurd size may use, and how long it may take.
HUGE_AS = 6 << 30
TIMEOUT_S = {"n-traj-huge": 120, "divisions-huge": 120}
#: What an output onto an input means for each stage: the input it names.
OUT_IS_INPUT = {"collect": "in/behavior/MO-Swimmer-v2/ensemble.json", "fit-rtg": C.DATASET,
                "train": C.DATASET, "evaluate": "in/model/policy.json",
                "evaluate-behavior": "in/behavior/MO-Swimmer-v2/ensemble.json",
                "variant": C.DATASET, "export-d4morl": C.DATASET, "import-d4morl": C.PICKLE,
                "dvc-yaml": "in/config.yaml", "budget-study": "in/study.yaml"}


class _System:
    """A pickled object that would run a command when unpickled."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.system, (f"touch {self.marker}",))


def prepare(fault: C.Fault, stage: str, ws: Path):
    """Damage the workspace for ``fault``; returns (argv, the path the fault is about,
    extra environment, a preexec function)."""
    key = fault.key
    st = C.STAGES[stage]
    out = st.out
    argv = [*_stage_argv(stage), *st.again]
    path, env, preexec = out, {}, None
    if key in DATASET_FAULTS:
        path = C.DATASET_OF.get(stage, C.DATASET)
        _dataset_fault(key, ws / path)
    elif key.removeprefix("bad-") in C.VALUE_CASES:
        name, value = C.VALUE_CASES[key.removeprefix("bad-")][stage]
        if stage == "train":
            argv += ["--set", f"{name}={C.set_text(value)}"]
            path = name
        else:
            cfg = yaml.safe_load((ws / "in" / "config.yaml").read_text())
            d = cfg
            for p in name[:-1]:
                d = d.setdefault(p, {})
            d[name[-1]] = value
            (ws / "in" / "config.yaml").write_text(yaml.safe_dump(cfg))
            path = ".".join(name)
    elif key in SETS:
        argv += ["--set", SETS[key]]
    elif key == "gamma-nan":
        argv += ["--gamma", "nan"]
    elif key == "study-ladder-nan":
        (ws / "in" / "study.yaml").write_text(yaml.safe_dump({**STUDY, "ladder": [float("nan")]}))
        path = "in/study.yaml"
    elif key in ("config-lr-nan", "config-episodes-0"):
        cfg = yaml.safe_load((ws / "in" / "config.yaml").read_text())
        if key == "config-lr-nan":
            cfg["method_params"]["bc_p"]["lr"] = float("nan")
        else:
            cfg.setdefault("eval", {})["episodes"] = 0
        (ws / "in" / "config.yaml").write_text(yaml.safe_dump(cfg))
        path = "in/config.yaml"
    elif key == "rtg-nan":
        rtg = json.loads((ws / "in" / "rtg.json").read_text())
        rtg["coef"] = [[float("nan")] * len(r) if isinstance(r, list) else float("nan")
                       for r in rtg["coef"]]
        (ws / "in" / "rtg.json").write_text(json.dumps(rtg))
        path = "in/rtg.json"
    elif key == "n-traj-0":
        argv[argv.index("--n-traj") + 1] = "0"
    elif key == "divisions-0":
        argv[argv.index("--divisions") + 1] = "0"
    elif key in ("n-traj-huge", "divisions-huge"):
        flag = "--n-traj" if key == "n-traj-huge" else "--divisions"
        argv[argv.index(flag) + 1] = "1000000000" if key == "n-traj-huge" else "100000000"

        def preexec():  # a stage that tries instead of refusing meets a MemoryError
            resource.setrlimit(resource.RLIMIT_AS, (HUGE_AS, HUGE_AS))
    elif key in ("result-nan", "result-negative"):
        rel = C.RESULT_OF[stage]
        result = json.loads((ws / rel).read_text())
        result["metrics"]["hypervolume"] = float("nan") if key == "result-nan" else -1.0
        (ws / rel).write_text(json.dumps(result))
        path = rel
    elif key == "pickle-shared":
        with open(ws / C.PICKLE, "rb") as f:
            trajectories = pickle.load(f)  # the workspace's own export
        with open(ws / C.PICKLE, "wb") as f:
            pickle.dump([trajectories[0]] * 400, f)
        path = C.PICKLE
    elif key == "pickle-global":
        with open(ws / C.PICKLE, "rb") as f:
            trajectories = pickle.load(f)
        trajectories[0]["observations"] = _System(ws / "ran")
        with open(ws / C.PICKLE, "wb") as f:
            pickle.dump(trajectories, f)
        path = C.PICKLE
    elif key in ERRNO:
        env = {"PYTHONPATH": f"{INJECT}{os.pathsep}{SRC}", "PEDA_FAULT_ERRNO": key,
               "PEDA_FAULT_DIR": str(ws / out)}

    elif key == "hdf5-close":
        env = {"PYTHONPATH": f"{INJECT}{os.pathsep}{SRC}", "PEDA_FAULT_HDF5_CLOSE": "1"}
    elif key == "EFBIG":
        def preexec():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (0, 0))
    elif key == "ENOTDIR":
        (ws / "out" / "plain").write_text("a plain file\n")
        path = out = f"out/plain/{Path(out).name}"
        argv = [*_stage_argv(stage, out), *st.again]
    elif key == "EISDIR":
        (ws / out).unlink()
        (ws / out).mkdir()
        (ws / out / "kept.txt").write_text("a file in the directory\n")
    elif key == "out-is-input":
        path = OUT_IS_INPUT[stage]
        argv = [*_stage_argv(stage, path), *st.again]
    elif key == "minari-dotdot":
        argv += ["--id", "../../escape-v0"]
        path = "escape"
    elif fault.signal:
        pass
    else:
        raise AssertionError(f"no preparation for fault {key}")
    return argv, path, out, env, preexec


#: Run the stage as ``python -m peda`` would, pausing at its ``$PEDA_TEST_PAUSE_AT``-th
#: rename of a temporary file (default the first; 0: none) until a signal arrives
#: (tests/test_sigterm.py's instrument), logging each renamed path, and with
#: ``$PEDA_TEST_CLEANUP`` also pausing at the removal of a temporary file, for a second one.
INSTRUMENTED = r"""
import os, sys, time
log, state = os.environ["PEDA_TEST_LOG"], {"renames": 0}
pause_at = int(os.environ.get("PEDA_TEST_PAUSE_AT", "1"))
def wait(mark):
    open(log + mark, "w").close()
    for _ in range(3000):
        time.sleep(0.01)
_replace, _unlink = os.replace, os.unlink
def replace(src, dst, *a, **k):
    if any(part.endswith(".tmp") for part in str(src).split(os.sep)):
        state["renames"] += 1
        with open(log + ".renamed", "a") as f:
            f.write(f"{os.path.relpath(dst)}\n")
        if state["renames"] == pause_at:
            wait(".paused")
    return _replace(src, dst, *a, **k)
def _pause_cleanup(path, original, *a, **k):
    # A file or a directory of a temporary name removed after the signal: the cleanup.
    if os.environ.get("PEDA_TEST_CLEANUP") and str(path).endswith(".tmp") \
            and os.path.exists(log + ".paused") and not os.path.exists(log + ".cleanup"):
        open(log + ".cleanup", "w").close()
        for _ in range(100):
            time.sleep(0.01)
    return original(path, *a, **k)
_rmdir = os.rmdir
def unlink(path, *a, **k):
    return _pause_cleanup(path, _unlink, *a, **k)
def rmdir(path, *a, **k):
    return _pause_cleanup(path, _rmdir, *a, **k)
os.replace, os.unlink, os.remove, os.rmdir = replace, unlink, unlink, rmdir
sys.argv[0] = os.environ["PEDA_TEST_ARGV0"]
from peda.cli import main
sys.exit(main())
"""


def _renames(ws: Path, base: Path, argv) -> tuple[list[str], dict]:
    """The renames the uninterrupted run of ``argv`` in ``ws`` makes (its final paths,
    relative to ``ws``) and the files it leaves (path -> content less what differs between
    two runs, tests/test_sigterm.py's ``_content``)."""
    import importlib.util

    from tests.test_sigterm import _content

    log = ws / "tmp" / "reference"
    env = _env(ws, base, PEDA_TEST_LOG=str(log), PEDA_TEST_PAUSE_AT="0",
               PEDA_TEST_ARGV0=importlib.util.find_spec("peda.__main__").origin)
    r = subprocess.run([sys.executable, "-c", INSTRUMENTED, *argv], cwd=ws, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    renamed = Path(f"{log}.renamed")
    done = renamed.read_text().splitlines() if renamed.exists() else []
    renamed.unlink(missing_ok=True)
    return done, {p: _content(p, b) for p, (b, _) in _files(ws).items()}


def random_point(stage: str, n_renames: int) -> tuple[int, str]:
    """The rename (1-based) a random-point case stops at, and the signal it sends: seeded
    by the stage, so a failure is the same case again."""
    rng = random.Random(f"{stage}-1")
    return rng.randrange(n_renames) + 1, rng.choice(["SIGTERM", "SIGHUP"])


def _signalled(ws: Path, base: Path, argv, how: str, pause_at: int = 1):
    import importlib.util

    log = ws / "tmp" / "renames"
    twice = how == "SIGTERM-twice"
    sig = signal.SIGTERM if twice else getattr(signal, how)
    env = _env(ws, base, PEDA_TEST_LOG=str(log), PEDA_TEST_CLEANUP="1" if twice else "",
               PEDA_TEST_PAUSE_AT=str(pause_at),
               PEDA_TEST_ARGV0=importlib.util.find_spec("peda.__main__").origin)
    proc = subprocess.Popen([sys.executable, "-c", INSTRUMENTED, *argv], cwd=ws, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    sent = []
    try:
        deadline = time.monotonic() + 300
        while proc.poll() is None and time.monotonic() < deadline:
            if not sent and Path(f"{log}.paused").exists():
                proc.send_signal(sig)
                sent.append(sig)
            if twice and len(sent) == 1 and Path(f"{log}.cleanup").exists():
                proc.send_signal(sig)
                sent.append(sig)
            time.sleep(0.005)
        _, err = proc.communicate(timeout=300)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    for mark in (".paused", ".cleanup", ".renamed"):
        Path(f"{log}{mark}").unlink(missing_ok=True)
    assert sent, f"the stage never reached a rename: {err[-2000:]}"
    if twice:
        assert len(sent) == 2, f"the stage removed no temporary file after the signal: {err}"
    return proc.returncode, err


# --- the campaign ----------------------------------------------------------------------------

@pytest.mark.slow
@pytest.mark.parametrize("fault,stage", C.CASES, ids=[C.case_id(f, s) for f, s in C.CASES])
def test_fault(fault: C.Fault, stage: str, base: Path, tmp_path: Path):
    needs = fault.needs_of(stage)
    if needs in C.PENDING:
        pytest.skip(f"needs {needs}: its behaviour is not on this branch yet")
    ws = tmp_path / "ws"

    def workspace():
        shutil.rmtree(ws, ignore_errors=True)
        shutil.copytree(base, ws, copy_function=shutil.copy2,
                        ignore=shutil.ignore_patterns("mpl"))
        for d in ("home", "tmp"):
            (ws / d).mkdir()

    workspace()
    argv, path, out, env, preexec = prepare(fault, stage, ws)
    done, ref = [], {}
    if fault.signal == "random":
        # The uninterrupted run onto the earlier output, in the same place, then the
        # workspace again as it was.
        renamed, ref = _renames(ws, base, argv)
        assert renamed, f"{stage} renamed nothing into place"
        workspace()
        pause_at, how = random_point(stage, len(renamed))
        done = renamed[:pause_at - 1]
    before, dirs = _files(ws), _dirs(ws)
    prefix = f"peda {stage}: "
    if fault.signal == "random":
        rc, err = _signalled(ws, base, argv, how, pause_at)
        status = {"SIGTERM": 143, "SIGHUP": 129}[how]
        assert rc == status, f"exit {rc}, expected {status} ({how} at rename {pause_at}):\n" \
            f"{err[-3000:]}"
    elif fault.signal:
        rc, err = _signalled(ws, base, argv, fault.signal)
    else:
        try:
            r = subprocess.run([sys.executable, "-m", "peda", *argv], cwd=ws,
                               env=_env(ws, base, **env), preexec_fn=preexec,
                               capture_output=True, text=True,
                               timeout=TIMEOUT_S.get(fault.key, 300))
        except subprocess.TimeoutExpired:
            pytest.fail(f"still running after {TIMEOUT_S.get(fault.key, 300)} s")
        rc, err = r.returncode, r.stderr
    assert rc in fault.status, f"exit {rc}, expected {fault.status}:\n{err[-3000:]}"
    assert "Traceback" not in err, err[-3000:]
    # A progress bar drawn before the fault is not an error line.
    log = re.compile(C.STAGES[stage].log) if C.STAGES[stage].log else None
    lines = [ln for ln in err.strip().splitlines() if ln.strip() and not _PROGRESS.match(ln)
             and not (log and log.search(ln))]
    if fault.signal:
        line = lines[-1] if lines else ""
        assert line.startswith(prefix), err
    else:
        assert len(lines) == 1, f"not one line:\n{err[-3000:]}"
        line = lines[0]
        assert line.startswith(prefix + "error: "), line
    pattern = fault.see.replace("{path}", re.escape(str(path or ""))).replace(
        "{out}", re.escape(str(out or "")))
    assert re.search(pattern, line), f"{line!r} does not match {pattern!r}"
    assert not re.search(r"\.tmp\b", line), f"{line!r} names a temporary file, not the output"
    after = _files(ws)
    assert not [p for p in after if ".tmp" in Path(p).name or ".tmp/" in p], after.keys()
    assert [p for p in (ws / "tmp").rglob("*") if p.is_file()
            and not p.name.startswith("renames")
            and "torchinductor_" not in str(p)] == []
    if fault.signal == "random":
        # A file the interrupted run renamed into place is the uninterrupted run's, whole;
        # every other file is as it was, bytes and modification time.
        from tests.test_sigterm import _content

        for p in sorted(set(before) | set(after)):
            if p not in ref and "checkpoint" in Path(p).parts and p in after:
                # A training checkpoint, which the uninterrupted run removes once it has
                # written its model: the next run resumes from it, so it must load.
                import torch

                assert torch.load(ws / p, weights_only=True), p
            elif any(Path(p) == Path(d) or Path(d) in Path(p).parents for d in done):
                assert p in after and _content(p, after[p][0]) == ref.get(p), p
            else:
                assert after.get(p) == before.get(p), f"{p} changed though not renamed"
        return
    assert sorted(after) == sorted(before), "files added or removed"
    changed = [p for p in before if after[p] != before[p]]
    assert changed == [], f"changed: {changed}"
    if fault.key == "pickle-global":
        assert not (ws / "ran").exists(), "the pickle's command ran"
    if fault.key == "minari-dotdot":
        assert _dirs(ws) == dirs, "a directory was created"
        assert not list(tmp_path.rglob("escape*"))


def test_docs_page_is_the_catalogue():
    """docs/faults.md is exactly what the catalogue renders: the campaign's fault classes
    whose cases run, and the faults checked by tests of their own."""
    assert C.DOC.read_text() == C.render_page(), \
        "docs/faults.md is out of date: run python -m tests.fault_catalogue --write"


def test_every_cited_test_exists():
    """Every test a row of docs/faults.md names is one pytest collects."""
    cited = C.cited_tests()
    files = sorted({t.split("::")[0] for t in cited})
    r = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-n", "0",
                        "-p", "no:cacheprovider", *files], cwd=REPO, capture_output=True,
                       text=True, timeout=300, env={**os.environ, "PYTHONPATH": str(SRC)})
    assert r.returncode == 0, r.stdout[-3000:] + r.stderr[-3000:]
    collected = {ln.split("[")[0] for ln in r.stdout.splitlines() if "::" in ln}
    collected |= {ln for ln in r.stdout.splitlines() if "::" in ln}
    assert len(cited) > 40 and [t for t in cited if t not in collected] == []


@pytest.mark.slow
def test_every_case_can_be_prepared(base: Path, tmp_path: Path):
    """Each case's damage can be done (the skipped ones too), its command is its stage's,
    and it names a path of the workspace."""
    for fault, stage in C.CASES:
        ws = tmp_path / C.case_id(fault, stage)
        for d in ("in", "data"):  # and, of the outputs, the stage's own
            shutil.copytree(base / d, ws / d)
        out = C.STAGES[stage].out
        if out:
            copy = shutil.copy2 if C.STAGES[stage].file_output else shutil.copytree
            (ws / out).parent.mkdir(parents=True)
            copy(base / out, ws / out)
        argv, path, out, env, preexec = prepare(fault, stage, ws)
        assert argv[0] == stage and "{out}" not in argv, argv
        assert fault.signal or path, (fault.key, stage)
        shutil.rmtree(ws)
    assert set(OUT_IS_INPUT) == set(next(f for f in C.FAULTS if f.key == "out-is-input").stages)


def test_the_catalogue_has_every_command_of_the_cli():
    """A new ``peda`` subcommand is a stage the campaign must run: it cannot be forgotten."""
    from peda.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    assert set(sub.choices) == set(C.STAGES)
