"""SIGTERM of every other stage a user runs (`collect`, `train` and `evaluate` are in
tests/test_kill.py): `fit-rtg`, `variant`, `evaluate-behavior`, `dataset-stats`,
`export-d4morl`, `import-d4morl`, `tables` and `plots`.

At toy size these stages finish in well under a second, too fast to hit mid-write from
outside. So each runs as the real command (``peda.cli.main``, its real signal handler and
writers) with one instrument: ``os.replace`` of a temporary file pauses before the rename
until a signal arrives. The test picks, with ``random.Random(0)``, one of the renames the
uninterrupted run makes, waits until that rename is reached (its temporary file is whole on
disk, the final file not yet there) and sends SIGTERM. The stage must exit 143 with the one
line docs/faults.md promises, leave no temporary file and no final file that is not whole,
and the same command again (not instrumented) must give the uninterrupted run's bytes.

The other stages that write files (`train-behavior`, `behavior-report`, `dvc-yaml`,
`budget-study`, `export-minari`, `ood-report`) are run onto a previous good output, with the
same instrument: what the interrupted run had not renamed into place must be the previous
output's bytes and modification time. `check-config` writes nothing; it is paused in its
work (``$PEDA_TEST_PAUSE_CALL``) and must stop in the same one line, writing nothing.
"""

from __future__ import annotations

import importlib.util
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from peda import datasets as D
from tests.conftest import make_tiny_ensemble
from tests.test_kill import ENV, _temporaries
from tests.test_kill import _normalised
from tests.test_kill import _snapshot as _kill_snapshot
from tests.test_methods import synthetic_dataset
from tests.test_tables import ENVS, N_TRAJ, write_synthetic_results

pytestmark = pytest.mark.slow

HOPPER = "MO-Hopper-v2"
MAIN = importlib.util.find_spec("peda.__main__").origin

#: Run ``peda ARGS`` as ``python -m peda ARGS`` would (same ``sys.argv``, so the same
#: provenance), with ``os.replace(X.tmp, NAME)`` logged to ``$PEDA_TEST_LOG`` and the
#: ``$PEDA_TEST_PAUSE_AT``-th one (1-based; 0: none) paused: it touches ``$PEDA_TEST_LOG.paused``
#: and sleeps, where Python runs the stage's signal handler.
INSTRUMENTED = r"""
import os, sys, time
log, pause_at, seen = os.environ["PEDA_TEST_LOG"], int(os.environ["PEDA_TEST_PAUSE_AT"]), [0]
_replace = os.replace
def replace(src, dst, *a, **k):
    # A temporary file, or a directory built inside a temporary one (the Minari export's).
    if any(part.endswith(".tmp") for part in str(src).split(os.sep)):
        seen[0] += 1
        with open(log, "a") as f:
            f.write(f"{dst}\n")
        if seen[0] == pause_at:
            open(log + ".paused", "w").close()
            for _ in range(6000):
                time.sleep(0.01)
    return _replace(src, dst, *a, **k)
os.replace = replace
# ``$PEDA_TEST_PAUSE_CALL`` (``module:Class.method``): pause the same way when that is first
# called, for a stage that renames nothing.
if os.environ.get("PEDA_TEST_PAUSE_CALL"):
    import functools, importlib
    mod, _, attr = os.environ["PEDA_TEST_PAUSE_CALL"].partition(":")
    owner = importlib.import_module(mod)
    *path, name = attr.split(".")
    for part in path:
        owner = getattr(owner, part)
    original = getattr(owner, name)
    @functools.wraps(original)
    def paused(*a, **k):
        open(log + ".paused", "w").close()
        for _ in range(6000):
            time.sleep(0.01)
        return original(*a, **k)
    setattr(owner, name, paused)
sys.argv[0] = os.environ["PEDA_TEST_ARGV0"]
from peda.cli import main
sys.exit(main())
"""


def _cmds(root: Path) -> dict[str, tuple[list[str], Path]]:
    """stage -> (its argv after ``peda``, the directory it writes)."""
    ds = root / "data" / f"{HOPPER}_20_expert_uniform.h5"
    o = {s: root / f"out_{s}" for s in ("fit-rtg", "variant", "evaluate-behavior",
                                        "dataset-stats", "export-d4morl", "import-d4morl",
                                        "tables", "plots")}
    sel = ["--envs", *ENVS, "--methods", "bc_p", "modt_p", "--qualities", "expert", "--dists",
           "uniform", "--n-traj", str(N_TRAJ), "--seeds", "0", "1", "2"]
    return {
        "fit-rtg": (["fit-rtg", "--dataset", ds, "--out", o["fit-rtg"] / "rtg.json"],
                    o["fit-rtg"]),
        "variant": (["variant", "--kind", "trimmed", "--dataset", ds, "--out",
                     o["variant"] / "v.h5"], o["variant"]),
        "evaluate-behavior": (["evaluate-behavior", "--env", HOPPER, "--quality", "expert",
                               "--behavior-dir", root / "behavior", "--dataset", ds, "--out",
                               o["evaluate-behavior"] / "behavior.json", "--divisions", "2",
                               "--episodes", "1", "--no-progress"], o["evaluate-behavior"]),
        "dataset-stats": (["dataset-stats", "--datasets", ds, "--out-dir",
                           o["dataset-stats"]], o["dataset-stats"]),
        "export-d4morl": (["export-d4morl", ds, "--out", o["export-d4morl"] / "d.pkl"],
                          o["export-d4morl"]),
        "import-d4morl": (["import-d4morl", root / f"{HOPPER}_20_expert_uniform.pkl", "--out",
                           o["import-d4morl"] / "d.h5"], o["import-d4morl"]),
        "tables": (["tables", "--eval-dir", root / "eval", "--out-dir", o["tables"], *sel],
                   o["tables"]),
        "plots": (["plots", "--eval-dir", root / "eval", "--out-dir", o["plots"], *sel],
                  o["plots"]),
    }


STAGES = list(_cmds(Path(".")))


def _run(argv, log: Path, pause_at: int, sig=None, cwd=None, env=None, pause_call=None,
         stdout=subprocess.DEVNULL):
    """Run the instrumented stage; with ``sig``, send it once the paused rename is reached.
    Returns (return code, stderr, whether the signal was sent)."""
    env = {**(env or ENV), "PEDA_TEST_LOG": str(log), "PEDA_TEST_PAUSE_AT": str(pause_at),
           "PEDA_TEST_ARGV0": MAIN, "PEDA_TEST_PAUSE_CALL": pause_call or ""}
    paused = Path(f"{log}.paused")
    proc = subprocess.Popen([sys.executable, "-c", INSTRUMENTED, *map(str, argv)], env=env,
                            cwd=cwd, stdout=stdout, stderr=subprocess.PIPE, text=True)
    sent = False
    try:
        deadline = time.monotonic() + 120
        while sig is not None and proc.poll() is None and time.monotonic() < deadline:
            if paused.exists():
                proc.send_signal(sig)
                sent = True
                break
            time.sleep(0.005)
        _, err = proc.communicate(timeout=120)  # an interrupted stage ends promptly
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    return proc.returncode, err, sent


def _snapshot(d: Path) -> dict:
    """test_kill's snapshot (a dataset's bytes), less the creation time of a provenance
    record on its own (``tables``, ``plots``, ``dataset-stats``): the one part that differs
    between two runs."""
    snap = _kill_snapshot(d)
    for rel in snap:
        if rel.endswith("provenance.json"):  # a provenance record on its own
            snap[rel].pop("created_utc", None)
    return snap


class Work:
    def __init__(self, root: Path):
        self.root = root
        ds = D.save(synthetic_dataset(HOPPER, n_traj=20, T=30, seed=2),
                    root / "data" / f"{HOPPER}_20_expert_uniform.h5")
        make_tiny_ensemble(HOPPER, 3, seed=0, episodes=1).save(root / "behavior" / HOPPER)
        write_synthetic_results(root / "eval")
        self.cmds = _cmds(root)
        exported = subprocess.run([sys.executable, "-m", "peda", "export-d4morl", str(ds),
                                   "--out", str(root / f"{HOPPER}_20_expert_uniform.pkl")],
                                  env=ENV, capture_output=True, text=True)
        assert exported.returncode == 0, exported.stderr
        #: stage -> (the uninterrupted run's files, the files its renames write, in order)
        self.ref = {}
        for stage, (argv, out) in self.cmds.items():
            log = root / f"{stage}.renames"
            rc, err, _ = _run(argv, log, 0)
            assert rc == 0, err
            renamed = log.read_text().splitlines()
            assert renamed and not _temporaries(out), stage
            self.ref[stage] = (_snapshot(out), renamed)


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return Work(tmp_path_factory.mktemp("sigterm"))


@pytest.mark.parametrize("stage", STAGES)
def test_sigterm_at_a_seeded_rename_leaves_no_partial_output(work, stage):
    ref, renamed = work.ref[stage]
    k = random.Random(f"{stage}-0").randrange(len(renamed))  # the rename SIGTERM hits
    argv, out = work.cmds[stage]
    if out.exists():
        shutil.rmtree(out)
    log = work.root / f"{stage}.sigterm"
    log.unlink(missing_ok=True)
    rc, err, sent = _run(argv, log, k + 1, signal.SIGTERM)
    assert sent and rc == 128 + signal.SIGTERM, err
    assert "Traceback" not in err, err
    assert err.strip().splitlines()[-1] == (f"peda {stage}: interrupted by SIGTERM; stopped "
                                            f"before finishing, temporary files removed"), err
    assert not _temporaries(out)
    left = _snapshot(out)
    assert not Path(renamed[k]).exists(), "the interrupted rename happened anyway"
    # What is there was renamed into place before the signal: whole files only.
    assert set(left) <= set(ref)
    for rel, content in left.items():
        assert content == ref[rel], rel
    rerun = subprocess.run([sys.executable, "-m", "peda", *map(str, argv)], env=ENV,
                           capture_output=True, text=True, timeout=300)
    assert rerun.returncode == 0, rerun.stderr
    assert _snapshot(out) == ref


# --- the other stages that write files, each run onto a previous good output ---------------
#
# Each case makes its inputs and a previous good output (``before``: the stage's command, or
# a smaller run of it), then runs ``argv`` onto it once uninterrupted (the renames it makes
# and the files it leaves: the reference), puts the previous output back (bytes and
# modification times) and runs ``argv`` again, SIGTERM at a seeded one of those renames.

REPO = Path(__file__).resolve().parents[1]
#: PPO at toy size: two weights, 128 steps a round.
TINY_PPO = ["--snapshot-every", "128", "--n-envs", "2", "--n-steps", "64", "--batch-size", "64",
            "--n-epochs", "1", "--eval-episodes", "1", "--weights", "1,0", "0,1",
            "--torch-threads", "1", "--no-progress"]
SWIMMER = "MO-Swimmer-v2"


class Case:
    def __init__(self, argv, writes, before=None, cwd=None, pause_call=None, rerun=None):
        self.argv = [str(a) for a in argv]
        self.before = [str(a) for a in (before or argv)]
        self.writes = writes  # the directories the stage writes into
        self.cwd = cwd
        self.pause_call = pause_call  # a stage that renames nothing: pause in this call
        self.rerun = rerun  # what the rerun's files must satisfy, if not the reference's


def _train_behavior(root: Path) -> Case:
    common = ["train-behavior", "--env", SWIMMER, "--work-dir", root / "work", "--out",
              root / "behavior", *TINY_PPO]

    def resumed(case, files):
        # Training resumed from whatever checkpoints the interrupted run left need not
        # retrace the uninterrupted run's floats: the rerun finishes every weight's budget
        # and ships an ensemble that loads.
        from peda.behavior.ensemble import load_ensemble

        state = json.loads((root / "work" / SWIMMER / "state.json").read_text())
        assert [w["steps"] for w in state["weights"].values()] == [256, 256]
        assert load_ensemble(SWIMMER, root=root / "behavior").meta["total_env_steps"] == 512

    return Case([*common, "--steps-per-weight", "256"], [root / "work", root / "behavior"],
                before=[*common, "--steps-per-weight", "128"], rerun=resumed)


def _behavior_report(root: Path) -> Case:
    make_tiny_ensemble(SWIMMER, 3, seed=0, episodes=1).save(root / "behavior" / SWIMMER)
    archive = [{"weight_index": 0, "steps": 100, "G": [10.0, 100.0]},
               {"weight_index": 1, "steps": 300, "G": [60.0, 60.0]}]
    (root / "work" / SWIMMER).mkdir(parents=True)
    (root / "work" / SWIMMER / "state.json").write_text(json.dumps({"archive": archive}))
    return Case(["behavior-report", "--root", root / "behavior", "--envs", SWIMMER,
                 "--work-dir", root / "work"], [root / "behavior"])


def _dvc_yaml(root: Path) -> Case:
    # config/config.yaml names ablations and an ood block: three files.
    return Case(["dvc-yaml", "--config", REPO / "config" / "config.yaml", "--out",
                 root / "out" / "dvc.yaml"], [root / "out"], cwd=root)


def _check_config(root: Path) -> Case:
    config = root / "config.yaml"
    config.write_bytes((REPO / "config" / "smoke.yaml").read_bytes())
    # Paused once the config is validated and the plan built, counting its jobs.
    return Case(["check-config", "--config", config], [root], cwd=root,
                pause_call="peda.workflow.plan:Plan.summary")


def _budget_study(root: Path) -> Case:
    from tests.test_budget import toy_config, workspace

    make_tiny_ensemble(SWIMMER, 3, seed=0, episodes=1).save(root / "ens" / SWIMMER)
    workspace(root)
    small = dict(qualities=["expert"], archs={"cpu": {}}, ladder=[3])
    before = toy_config(root, root / "ens", seeds=[0], **small).rename(root / "before.yaml")
    config = toy_config(root, root / "ens", seeds=[0, 1], **small)  # one more seed to train
    return Case(["budget-study", "--config", config], [root / "study"],
                before=["budget-study", "--config", before], cwd=root)


def _export_minari(root: Path) -> Case:
    from tests.test_minari import toy_dataset

    ds = D.save(toy_dataset(), root / "data" / f"{SWIMMER}_3_expert_uniform.h5")
    # The previous export lies in the same namespace: Minari's namespace files are there.
    return Case(["export-minari", "--dataset", ds, "--out", root / "minari", "--id",
                 f"d4morl-peda/{SWIMMER}/other-v0"], [root / "minari"],
                before=["export-minari", "--dataset", ds, "--out", root / "minari"])


def _ood_report(root: Path) -> Case:
    from peda.variants import write_variant
    from tests.test_ood import _front, _results

    name = f"{SWIMMER}_10_expert_uniform"
    full = D.save(synthetic_dataset(SWIMMER, n_traj=10, T=20, seed=1),
                  root / "data" / "d4morl" / SWIMMER / f"{name}.h5")
    for kind in ("shattered", "trimmed"):
        write_variant(kind, full, full.with_name(f"{name}_{kind}.h5"))
    _results(root / "eval")
    _front(root / "front")
    return Case(["ood-report", "--eval-dir", root / "eval", "--front-dir", root / "front",
                 "--out-dir", root / "out",
                 "--envs", SWIMMER, "--methods", "bc_p", "--n-traj", "10", "--seeds", "0"],
                [root / "out"], cwd=root)


OTHER = {"train-behavior": _train_behavior, "behavior-report": _behavior_report,
         "dvc-yaml": _dvc_yaml, "check-config": _check_config, "budget-study": _budget_study,
         "export-minari": _export_minari, "ood-report": _ood_report}


def _files(dirs) -> dict[str, tuple[bytes, int]]:
    """Every file under ``dirs`` (absolute path) -> (bytes, modification time in ns)."""
    return {str(p): (p.read_bytes(), p.stat().st_mtime_ns)
            for d in dirs if d.is_dir() for p in sorted(d.rglob("*")) if p.is_file()}


def _content(path: str, data: bytes):
    """A file's content less what differs between two runs of the same work: test_kill's
    (creation time, training time), the behaviour trainer's wall-clock seconds, the budget
    study's training CPU-seconds."""
    from tests.test_budget import hv_table

    if path.endswith("budget.md"):
        return hv_table(data.decode())
    if path.endswith("budget.png"):  # its lower panels plot the CPU-seconds
        return data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 1000
    if path.endswith(".jsonl"):      # the budget study's tables: one record a line
        return [_content(path[:-1], line.encode()) for line in data.decode().splitlines()]
    c = _normalised(path, data)
    if isinstance(c, dict):
        for key in ("wall_s", "training_wall_s", "created_utc"):
            c.pop(key, None)
        for row in c.get("rows", []):
            row.pop("train_cpu_s", None)
    if path.endswith(".csv"):
        c = [{k: v for k, v in r.items() if k != "train_cpu_s"} for r in c]
    return c


def _ok_run(case: Case, argv, env) -> None:
    r = subprocess.run([sys.executable, "-m", "peda", *argv], env=env, cwd=case.cwd,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]


def _put_back(saved: Path, dirs) -> None:
    """The directories as ``saved`` holds them, modification times included."""
    for i, d in enumerate(dirs):
        shutil.rmtree(d, ignore_errors=True)
        if (saved / str(i)).exists():
            shutil.copytree(saved / str(i), d, copy_function=shutil.copy2)


@pytest.mark.parametrize("stage", list(OTHER))
def test_sigterm_onto_a_previous_output_keeps_it(stage, tmp_path):
    root = (tmp_path / "ws").resolve()
    root.mkdir()
    logs = tmp_path / "logs"
    logs.mkdir()
    scratch = tmp_path / "tmpdir"
    scratch.mkdir()
    env = {**ENV, "HOME": str(tmp_path / "home"), "TMPDIR": str(scratch)}
    env.pop("MINARI_DATASETS_PATH", None)
    case = OTHER[stage](root)
    # Only what the stage itself writes is compared (its inputs live next to it).
    dirs = [Path(d) for d in case.writes]
    inputs = _files([root]) if root not in dirs else {}
    _ok_run(case, case.before, env)
    saved = tmp_path / "saved"
    for i, d in enumerate(dirs):
        if d.is_dir():
            shutil.copytree(d, saved / str(i), copy_function=shutil.copy2)
    # The uninterrupted run onto the previous output: its renames and its files.
    rc, err, _ = _run(case.argv, logs / "ref", 0, cwd=case.cwd, env=env)
    assert rc == 0, err
    renamed = [str(Path(case.cwd or ".", p)) for p in (logs / "ref").read_text().splitlines()] \
        if (logs / "ref").exists() else []
    ref = {p: _content(p, b) for p, (b, _) in _files(dirs).items()}
    _put_back(saved, dirs)
    before = _files(dirs)
    assert before, "no previous output to keep"

    if case.pause_call:
        assert renamed == [], renamed  # it writes nothing: paused in its work instead
        k = 0
    else:
        assert renamed, f"{stage} renamed nothing into place"
        k = random.Random(f"{stage}-0").randrange(len(renamed))
    stdout = logs / "stdout"
    with stdout.open("w") as out:
        rc, err, sent = _run(case.argv, logs / "sigterm", 0 if case.pause_call else k + 1,
                             signal.SIGTERM, cwd=case.cwd, env=env,
                             pause_call=case.pause_call, stdout=out)
    assert sent and rc == 128 + signal.SIGTERM, err
    assert "Traceback" not in err, err
    assert err.strip().splitlines()[-1] == (f"peda {stage}: interrupted by SIGTERM; stopped "
                                            f"before finishing, temporary files removed"), err
    after = _files(dirs)
    assert not [p for p in after if p.endswith(".tmp") or ".tmp/" in p], after.keys()
    # nor a temporary directory of its own (torch's compile cache is not one)
    assert [p for p in scratch.iterdir() if not p.name.startswith("torchinductor_")] == []
    if case.pause_call:
        assert stdout.read_text() == ""  # stopped before its summary line
    # A file the interrupted run renamed into place is the uninterrupted run's; every other
    # file is the previous output's, bytes and modification time, and nothing else is there.
    done = [Path(p) for p in renamed[:k]]
    for p in sorted(set(before) | set(after)):
        if any(Path(p) == d or d in Path(p).parents for d in done):
            assert p in after and _content(p, after[p][0]) == ref.get(p), p
        else:
            assert after.get(p) == before.get(p), f"{p} changed though not renamed into place"
    if inputs:
        assert {p: v for p, v in _files([root]).items() if p in inputs} == inputs
    # The same command again finishes the work.
    _ok_run(case, case.argv, env)
    if case.rerun is not None:
        case.rerun(case, _files(dirs))
    else:
        again = {p: _content(p, b) for p, (b, _) in _files(dirs).items()}
        assert sorted(again) == sorted(ref)
        assert [p for p in ref if again[p] != ref[p]] == []
