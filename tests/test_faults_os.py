"""The operating system's errors, outputs over inputs, size bounds and signals, through the
real ``peda`` command line: one line ``peda STAGE: error: ...`` naming the path and what to
do, a non-zero exit, no traceback, no temporary file, earlier outputs untouched
(docs/faults.md, "Stages and commands")."""

from __future__ import annotations

import errno
import os
import resource
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from peda import datasets as D
from peda.cli import main
from tests.conftest import make_tiny_ensemble
from tests.test_methods import synthetic_dataset, tiny

HOPPER = "MO-Hopper-v2"
REPO = Path(__file__).resolve().parents[1]
SRC = REPO / "src"
INJECT = Path(__file__).resolve().parent / "faultinject"   # sitecustomize.py: the injection


def _one_line(err: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert "Traceback" not in err
    return lines[0]


def _kept(root: Path) -> dict:
    """Every file under ``root``: bytes and modification time."""
    return {p: (p.read_bytes(), p.stat().st_mtime_ns)
            for p in sorted(root.rglob("*")) if p.is_file()}


def _no_tmp(*roots: Path) -> None:
    for root in roots:
        assert not [p for p in root.rglob("*.tmp")], list(root.rglob("*.tmp"))


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """A small Hopper dataset, its RTG regressor, a 2-step ``bc_p`` model and its result."""
    root = tmp_path_factory.mktemp("inputs")
    ds = D.save(synthetic_dataset(HOPPER, n_traj=12, T=20, seed=1),
                root / "data" / f"{HOPPER}_12_expert_uniform.h5")
    rtg = root / "rtg.json"
    model = root / "model"
    assert main(["fit-rtg", "--dataset", str(ds), "--out", str(rtg)]) == 0
    assert main(["train", "--method", "bc_p", "--dataset", str(ds), "--rtg", str(rtg),
                 "--out", str(model), "--device", "cpu", "--threads", "1", "--no-progress",
                 *[a for k, v in tiny("bc_p", 2).items() for a in ("--set", f"{k}={v}")]]) == 0
    behavior = root / "behavior"
    make_tiny_ensemble(HOPPER, 3, seed=0, episodes=1).save(behavior / HOPPER)
    return {"dataset": ds, "rtg": rtg, "model": model, "behavior": behavior}


def _argv(stage: str, inputs: dict, out: Path) -> list[str]:
    return {
        "fit-rtg": ["fit-rtg", "--dataset", str(inputs["dataset"]), "--out", str(out / "rtg.json")],
        "variant": ["variant", "--kind", "trimmed", "--dataset", str(inputs["dataset"]),
                    "--out", str(out / "v.h5")],
        "export-d4morl": ["export-d4morl", str(inputs["dataset"]), "--out", str(out / "d.pkl")],
        "dataset-stats": ["dataset-stats", "--datasets", str(inputs["dataset"]),
                          "--out-dir", str(out)],
        "train": ["train", "--method", "bc_p", "--dataset", str(inputs["dataset"]), "--rtg",
                  str(inputs["rtg"]), "--out", str(out / "model"), "--device", "cpu",
                  "--threads", "1", "--no-progress",
                  *[a for k, v in tiny("bc_p", 2).items() for a in ("--set", f"{k}={v}")]],
        "evaluate": ["evaluate", "--policy", str(inputs["model"]), "--out", str(out / "r.json"),
                     "--divisions", "2", "--episodes", "1", "--no-progress"],
        "collect": ["collect", "--env", HOPPER, "--quality", "expert", "--dist", "uniform",
                    "--n-traj", "4", "--seed", "0", "--behavior-dir", str(inputs["behavior"]),
                    "--out", str(out / "c.h5"), "--no-progress"],
        "dvc-yaml": ["dvc-yaml", "--config", str(REPO / "config" / "smoke.yaml"), "--out",
                     str(out / "dvc.yaml")],
    }[stage]


def _run(argv, env_extra=None, preexec=None, cwd=None):
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(INJECT), str(SRC)]),
           "OMP_NUM_THREADS": "1", **(env_extra or {})}
    return subprocess.run([sys.executable, "-m", "peda", *argv], env=env, cwd=cwd,
                          capture_output=True, text=True, timeout=300, preexec_fn=preexec)


ADVICE = {"EROFS": "the file system is read-only", "ENOSPC": "no space left on the device",
          "EACCES": "permission denied"}


@pytest.mark.parametrize("stage,code", [
    ("fit-rtg", "EROFS"), ("fit-rtg", "ENOSPC"), ("fit-rtg", "EACCES"),
    ("variant", "ENOSPC"), ("export-d4morl", "EACCES"), ("dataset-stats", "EROFS"),
    ("dvc-yaml", "ENOSPC"), ("train", "EROFS"), ("evaluate", "ENOSPC"), ("collect", "EROFS"),
])
def test_an_os_error_on_the_write_path_is_one_line_and_keeps_the_earlier_output(
        stage, code, inputs, tmp_path):
    """A read-only file system, a full disk, a directory the user may not write (injected
    on the output directory): the stage's earlier output there stays as it was."""
    out = tmp_path / "out"
    argv = _argv(stage, inputs, out)
    first = _run(argv, cwd=REPO)
    assert first.returncode == 0, first.stderr
    before = _kept(out)
    assert before
    r = _run(argv, {"PEDA_FAULT_ERRNO": code, "PEDA_FAULT_DIR": str(out)}, cwd=REPO)
    assert r.returncode == 2, r.stderr
    line = _one_line(r.stderr)
    assert line.startswith(f"peda {stage}: error: cannot use {out}"), line
    assert ADVICE[code] in line
    assert _kept(out) == before
    _no_tmp(out)


@pytest.mark.parametrize("stage", ["fit-rtg", "variant", "export-d4morl", "train", "evaluate",
                                   "collect"])
def test_an_output_under_a_plain_file_or_naming_a_directory_is_one_line(stage, inputs, tmp_path,
                                                                       capsys):
    """ENOTDIR and EISDIR, the real ones: ``--out`` below a plain file, or a directory where
    the file goes."""
    blocker = tmp_path / "plain"
    blocker.write_bytes(b"a plain file")
    argv = _argv(stage, inputs, blocker / "sub")
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert line.startswith(f"peda {stage}: error:"), line
    assert "not a directory" in line or "is a file" in line or "cannot write" in line, line
    assert blocker.read_bytes() == b"a plain file"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plain"]
    if stage in ("fit-rtg", "evaluate", "variant"):
        out = tmp_path / "out"
        target = {"fit-rtg": "rtg.json", "evaluate": "r.json", "variant": "v.h5"}[stage]
        (out / target).mkdir(parents=True)
        assert main(_argv(stage, inputs, out)) == 2
        line = _one_line(capsys.readouterr().err)
        assert "directory" in line, line
        assert [p.name for p in out.iterdir()] == [target]


@pytest.mark.parametrize("stage,work", [
    ("collect", "peda.behavior.ensemble.load_ensemble"),
    ("train", "peda.training.seeds.train_seeds"),
    ("evaluate", "peda.evaluate.evaluate_policy"),
    ("evaluate-behavior", "peda.evaluate.evaluate_behavior"),
])
def test_the_long_stages_check_their_output_before_their_work(stage, work, inputs, tmp_path,
                                                              capsys, monkeypatch):
    """``collect``, ``train``, ``evaluate`` and ``evaluate-behavior`` find out that they
    cannot write before their work begins (here the work itself fails the test: it would
    end in an internal error, status 1, not the output's line)."""
    import importlib

    module, name = work.rsplit(".", 1)

    def started(*args, **kwargs):
        raise AssertionError("the long work started")

    monkeypatch.setattr(importlib.import_module(module), name, started)
    blocker = tmp_path / "plain"
    blocker.write_bytes(b"")
    if stage == "evaluate-behavior":
        argv = ["evaluate-behavior", "--env", HOPPER, "--quality", "expert", "--behavior-dir",
                str(inputs["behavior"]), "--out", str(blocker / "b.json"), "--divisions", "2",
                "--episodes", "1", "--no-progress"]
    else:
        argv = _argv(stage, inputs, blocker)
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert line.startswith(f"peda {stage}: error: cannot use {blocker}/"), line
    assert "a part of the path is a file, not a directory" in line


def _limit(kind, n):
    def preexec():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # EFBIG instead of the signal
        resource.setrlimit(kind, (n, n))
    return preexec


def test_a_full_disk_during_collect_is_one_line_not_a_crash(inputs, tmp_path):
    """The file size limit (``ulimit -f``) makes every write past it fail, HDF5's too, as a
    full disk does: ``collect`` ends in one line, exit 2, no temporary file (HDF5 is never
    left to fail a write when it flushes, which crashed the process)."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "keep.txt").write_text("earlier\n")
    argv = _argv("collect", inputs, out)
    argv[argv.index("--n-traj") + 1] = "40"
    r = _run(argv, preexec=_limit(resource.RLIMIT_FSIZE, 200_000))
    assert r.returncode == 2, (r.returncode, r.stderr[-2000:])
    line = _one_line(r.stderr)
    assert line.startswith(f"peda collect: error: cannot use {out / 'c.h5'}"), line
    assert "ulimit -f" in line
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_too_many_open_files_is_one_line(inputs, tmp_path):
    """RLIMIT_NOFILE below what the stage needs: EMFILE, named, with what to do."""
    out = tmp_path / "out"
    script = textwrap.dedent(f"""
        import os, resource, sys
        from peda.cli import build_parser, main
        build_parser()   # every stage module imported before the limit
        import h5py, peda.datasets
        # No descriptor above stderr's may be opened from here on (those open stay valid).
        resource.setrlimit(resource.RLIMIT_NOFILE, (3, 3))
        sys.exit(main({_argv("fit-rtg", inputs, out)!r}))
    """)
    env = {**os.environ, "PYTHONPATH": str(SRC)}
    r = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2, r.stderr[-2000:]
    line = _one_line(r.stderr)
    assert line.startswith("peda fit-rtg: error:") and "too many open files" in line, line
    assert not out.exists() or not list(out.iterdir())
    # The limit met while the command line itself is built (its modules imported).
    script = textwrap.dedent(f"""
        import resource, sys
        from peda.cli import main
        resource.setrlimit(resource.RLIMIT_NOFILE, (3, 3))
        sys.exit(main({_argv("fit-rtg", inputs, out)!r}))
    """)
    r = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 2, r.stderr[-2000:]
    line = _one_line(r.stderr)
    assert line.startswith("peda fit-rtg: error:") and "too many open files" in line, line


# --- outputs never overwrite inputs --------------------------------------------------------

@pytest.mark.parametrize("stage,flag,target", [
    ("fit-rtg", "--out", "dataset"), ("variant", "--out", "dataset"),
    ("export-d4morl", "--out", "dataset"), ("train", "--out", "dataset"),
    ("evaluate", "--out", "model/policy.json"), ("evaluate", "--out", "rtg"),
    ("dataset-stats", "--out-dir", "dataset"),
])
def test_an_output_that_is_an_input_is_refused_before_the_stage_starts(stage, flag, target,
                                                                     inputs, tmp_path, capsys):
    argv = _argv(stage, inputs, tmp_path / "unused")
    if stage == "evaluate" and target == "rtg":
        argv += ["--rtg", str(inputs["rtg"])]
    path = (inputs["model"] / "policy.json" if target == "model/policy.json"
            else inputs[target])
    argv[argv.index(flag) + 1] = str(path)
    before = _kept(path.parent)
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert line.startswith(f"peda {stage}: error: {flag} {path} is"), line
    assert "an output never replaces an input" in line
    assert _kept(path.parent) == before
    assert not (tmp_path / "unused").exists()


def test_evaluate_refuses_an_output_inside_the_policy_artifact_per_seed(inputs, tmp_path,
                                                                       capsys):
    """With ``--seeds`` the paths are patterns: each expanded path is checked."""
    model = inputs["model"]
    seeds_root = tmp_path / "models"
    seeds_root.mkdir()
    (seeds_root / "seed0").symlink_to(model, target_is_directory=True)
    before = _kept(model)
    argv = ["evaluate", "--policy", str(seeds_root / "seed{seed}"), "--seeds", "0",
            "--out", str(seeds_root / "seed{seed}" / "result.json"), "--divisions", "2",
            "--episodes", "1", "--no-progress"]
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert "is inside the input --policy" in line, line
    assert _kept(model) == before


# --- size bounds ---------------------------------------------------------------------------

def test_absurd_sizes_are_refused_with_a_memory_estimate(inputs, tmp_path, capsys):
    out = tmp_path / "out"
    argv = _argv("collect", inputs, out)
    argv[argv.index("--n-traj") + 1] = str(10 ** 9)
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert "n_traj is too large: 1,000,000,000 trajectories (at most 1,000,000)" in line, line
    assert "TB of disk" in line
    argv = _argv("collect", inputs, out) + ["--batch-size", str(10 ** 7)]
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert "batch_size is too large: 10,000,000 episodes in lockstep (at most 16,384)" in line
    assert "TB of memory" in line, line
    for flags, words in ((["--divisions", str(10 ** 6)], "the preference lattice of 1000000 "
                                                          "divisions is too large"),
                         (["--divisions", "2", "--episodes", str(10 ** 9)],
                          "the lockstep batch (3 points x 1,000,000,000 episodes) is too large")):
        argv = _argv("evaluate", inputs, out)
        argv[argv.index("--divisions"):argv.index("--divisions") + 2] = []
        argv[argv.index("--episodes"):argv.index("--episodes") + 2] = []
        assert main(argv + flags) == 2
        line = _one_line(capsys.readouterr().err)
        assert words in line and "of memory" in line, line
    assert not out.exists()


# --- the Minari id -------------------------------------------------------------------------

@pytest.mark.parametrize("bad", ["../../evil/x-v0", "d4morl-peda/../x-v0", "/abs/x-v0",
                                 "ns/./x-v0", "ns//x-v0", "ns/x"])
def test_a_minari_id_outside_the_root_is_refused_before_any_directory(bad, inputs, tmp_path,
                                                                     capsys):
    root = tmp_path / "minari" / "root"
    argv = ["export-minari", "--dataset", str(inputs["dataset"]), "--out", str(root),
            "--id", bad]
    assert main(argv) == 2
    line = _one_line(capsys.readouterr().err)
    assert line.startswith(f"peda export-minari: error: bad Minari id {bad!r}"), line
    assert list(tmp_path.iterdir()) == []


# --- the one error path and signals --------------------------------------------------------

def test_an_unexpected_exception_is_one_line_naming_it(capsys):
    import argparse

    from peda.cli import run_stage

    def stage(args):
        value = "x"
        return 1 + value   # a TypeError: a bug, not bad input

    assert run_stage(argparse.Namespace(func=stage), "peda toy") == 1
    line = _one_line(capsys.readouterr().err)
    assert line.startswith("peda toy: error: internal error (")
    assert "TypeError: unsupported operand" in line and "a bug in peda" in line


_SECOND_SIGNAL = textwrap.dedent("""
    import argparse, os, signal, sys, time
    from pathlib import Path
    from peda.cli import run_stage

    tmp = Path(sys.argv[1])

    def stage(args):
        tmp.write_text("partial")
        try:
            os.kill(os.getpid(), signal.SIG{first})
            time.sleep(5)
        finally:
            os.kill(os.getpid(), signal.SIG{second})   # a second signal during the cleanup
            time.sleep(0.2)
            tmp.unlink()
        return 0

    sys.exit(run_stage(argparse.Namespace(func=stage), "peda toy"))
""")


@pytest.mark.parametrize("first,second", [("HUP", "HUP"), ("TERM", "INT"), ("INT", "TERM")])
def test_a_second_signal_during_cleanup_still_leaves_no_temporary_file(first, second, tmp_path):
    tmp = tmp_path / ".x.123.tmp"
    r = subprocess.run([sys.executable, "-c", _SECOND_SIGNAL.format(first=first, second=second),
                        str(tmp)], env={**os.environ, "PYTHONPATH": str(SRC)},
                       capture_output=True, text=True, timeout=60)
    signum = getattr(signal, f"SIG{first}")
    assert r.returncode == 128 + signum, r.stderr
    assert _one_line(r.stderr) == (f"peda toy: interrupted by SIG{first}; stopped before "
                                   f"finishing, temporary files removed")
    assert not tmp.exists()


def test_check_writable_creates_nothing_and_names_the_path(tmp_path):
    from peda.provenance import check_writable

    target = tmp_path / "a" / "b" / "x.json"
    assert check_writable(target) == target
    assert list(tmp_path.iterdir()) == []
    (tmp_path / "f").write_text("x")
    with pytest.raises(NotADirectoryError) as e:
        check_writable(tmp_path / "f" / "deeper" / "x.json")
    assert e.value.errno == errno.ENOTDIR and e.value.filename == str(tmp_path / "f" / "deeper"
                                                                       / "x.json")
    with pytest.raises(IsADirectoryError):
        check_writable(tmp_path)
