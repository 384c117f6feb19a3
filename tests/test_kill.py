"""kill -9 and SIGTERM of real `peda collect`, `peda train` and `peda evaluate` processes.

Each case starts the stage command a user runs and kills it at a seeded-random moment
(``random.Random(0)``) after the stage has provably begun its work (its temporary dataset
file, its first checkpoint, its progress bar): a fraction of the uninterrupted run's time
from that sign to its end, so the kill lands anywhere from the first written row to the
final rename (or just after the run ended). It then checks what the killed run left
and runs the same command again: the final files must equal an uninterrupted run's (bytes;
in JSON files only the creation time and the run time may differ) and no temporary file may
stay (docs/faults.md, "Stages and commands").

Training checkpoints after every step (``checkpoint_every=1``), so most kills of a training
run land during or next to a checkpoint write; the rerun resumes from ``OUT/checkpoint/``.
"""

from __future__ import annotations

import csv
import io
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from peda import datasets as D
from tests.conftest import make_tiny_ensemble
from tests.test_methods import synthetic_dataset, tiny

pytestmark = pytest.mark.slow

HOPPER, SWIMMER = "MO-Hopper-v2", "MO-Swimmer-v2"
SRC = Path(__file__).resolve().parents[1] / "src"
ENV = {**os.environ, "PYTHONPATH": str(SRC), "OMP_NUM_THREADS": "1"}
TRAIN_STEPS = 600

_rng = random.Random(0)
#: Where each kill -9 lands: a fraction of the uninterrupted run's time from the sign that
#: the stage works (READY) to its end.
#: (The window's last part is the process's exit, after the final rename.)
KILL_AT = {"collect": [_rng.uniform(0.05, 0.9) for _ in range(3)],
           "train": [_rng.uniform(0.05, 0.9) for _ in range(4)],
           "evaluate": [_rng.uniform(0.05, 0.9) for _ in range(3)]}
CASES = [(stage, i) for stage, fr in KILL_AT.items() for i in range(len(fr))]


def _peda(*argv) -> list[str]:
    return [sys.executable, "-m", "peda", *map(str, argv)]


class Work:
    """The inputs, the three stage commands (fixed output paths, so the provenance's command
    line is the same in every run) and each command's uninterrupted result."""

    def __init__(self, root: Path):
        self.root = root
        ds = root / "ds.h5"
        D.save(synthetic_dataset(HOPPER, n_traj=20, T=30, seed=2), ds)
        make_tiny_ensemble(HOPPER, 3, seed=0, episodes=1).save(root / "behavior" / HOPPER)
        # Evaluated on MO-Swimmer-v2: its episodes never end early, so the rollouts last.
        sw = root / "swimmer.h5"
        D.save(synthetic_dataset(SWIMMER, n_traj=20, T=30, seed=2), sw)
        self.policy = root / "policy"
        sets = [a for k, v in tiny("bc_p", TRAIN_STEPS, checkpoint_every=1).items()
                for a in ("--set", f"{k}={v}")]
        train = ["train", "--method", "bc_p", "--dataset", ds, "--device", "cpu",
                 "--threads", "1", "--no-progress", *sets]
        self.out = {s: root / f"out_{s}" for s in KILL_AT}
        self.cmd = {
            "collect": _peda("collect", "--env", HOPPER, "--quality", "amateur", "--dist",
                             "uniform", "--n-traj", 80, "--seed", 0, "--batch-size", 4,
                             "--out", self.out["collect"] / "x.h5", "--behavior-dir",
                             root / "behavior", "--no-progress"),
            "train": _peda(*train, "--out", self.out["train"] / "model"),
            # With its progress bar on stderr: the sign that the rollouts run.
            "evaluate": _peda("evaluate", "--policy", self.policy, "--rtg", root / "rtg.json",
                              "--out", self.out["evaluate"] / "r.json", "--divisions", 4,
                              "--episodes", 1),
        }
        out = self.out
        #: stage -> ready(stderr so far): the stage has begun writing or rolling out
        self.ready = {
            "collect": lambda _: out["collect"].is_dir() and any(out["collect"].glob(".*.tmp")),
            "train": lambda _: (out["train"] / "model" / "checkpoint" / "state.pt").exists(),
            "evaluate": lambda err: "evaluate " in err,
        }
        _ok(_peda("fit-rtg", "--dataset", sw, "--out", root / "rtg.json"))
        _ok(_peda("train", "--method", "bc_p", "--dataset", sw, "--device", "cpu", "--threads",
                  1, "--no-progress", "--out", self.policy,
                  *[a for k, v in tiny("bc_p", 20).items() for a in ("--set", f"{k}={v}")]))
        self.ref, self.duration = {}, {}
        for stage in KILL_AT:
            # Uninterrupted, timed from the ready sign to the end (where the kills go).
            rc, err, seen, self.duration[stage] = _run_until(self.cmd[stage], None,
                                                             ready=self.ready[stage])
            assert rc == 0 and seen, err
            self.ref[stage] = _snapshot(self.out[stage])
            assert self.ref[stage] and not _temporaries(self.out[stage])

    def fresh(self, stage: str) -> Path:
        shutil.rmtree(self.out[stage], ignore_errors=True)
        return self.out[stage]


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    return Work(tmp_path_factory.mktemp("kill"))


def _ok(cmd) -> subprocess.CompletedProcess:
    r = subprocess.run(cmd, env=ENV, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return r


def _normalised(rel: str, data: bytes):
    """A file's content, less what legitimately differs between two runs: the creation time
    in a JSON's provenance, the training time in ``policy.json`` and ``train_log.csv``."""
    if rel.endswith(".json"):
        d = json.loads(data)
        d.get("provenance", {}).pop("created_utc", None)
        d.pop("train_time_s", None)
        return d
    if rel.endswith(".csv"):
        return [{k: v for k, v in r.items() if k != "time_s"}
                for r in csv.DictReader(io.StringIO(data.decode()))]
    return data  # .h5, .npz, .safetensors: the bytes themselves


def _snapshot(d: Path) -> dict:
    """Every file under ``d`` (temporaries included, by relative path) -> normalised content."""
    if not d.is_dir():
        return {}
    return {str(p.relative_to(d)): _normalised(p.name, p.read_bytes())
            for p in sorted(d.rglob("*")) if p.is_file()}


def _temporaries(d: Path) -> list[Path]:
    return sorted(p for p in d.rglob("*.tmp")) if d.is_dir() else []


def _final(stage: str, d: Path) -> dict:
    """The final (non-temporary, non-checkpoint) files of a run."""
    return {k: v for k, v in _snapshot(d).items()
            if not k.endswith(".tmp") and "checkpoint" not in Path(k).parts}


def _check_killed_run_left_nothing_complete_looking(stage: str, d: Path, ref: dict) -> None:
    """What a killed run may leave: temporaries, a resumable checkpoint, and final files
    only where they are already complete (equal to the uninterrupted run's)."""
    import torch

    left = _final(stage, d)
    complete = {"collect": "x.h5", "train": "model/policy.json", "evaluate": "r.json"}[stage]
    if complete in left:
        # The completion marker is written last (an artifact's JSON after its weights or
        # arrays): everything it stands for is there and whole.
        assert left == ref, f"{stage}: a complete-looking output that is not the real one"
    else:
        for rel, content in left.items():  # written before the kill: whole files only
            assert content == ref[rel], rel
    state = d / "model" / "checkpoint" / "state.pt"
    if stage == "train" and state.exists():
        # Never torn: the checkpoint is renamed into place; it loads and is mid-run.
        s = torch.load(state, weights_only=True)
        assert 1 <= s["step"] <= TRAIN_STEPS


def _run_until(cmd, sig, *, ready, delay: float = 0.0):
    """Start ``cmd``; ``delay`` seconds after ``ready(stderr_so_far)`` is first true, send
    ``sig`` (``None``: send nothing). Returns (return code, stderr, whether the signal was
    sent (``sig`` None: whether ready was seen), seconds from ready to the end)."""
    proc = subprocess.Popen(cmd, env=ENV, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    err: list[str] = []
    reader = threading.Thread(target=lambda: err.extend(iter(lambda: proc.stderr.read(1), "")),
                              daemon=True)
    reader.start()
    sent, t_ready = False, None
    try:
        deadline = time.monotonic() + 120
        while proc.poll() is None and time.monotonic() < deadline:
            if ready("".join(err)):
                t_ready = time.monotonic()
                break
            time.sleep(0.002)
        if t_ready is not None:
            try:
                proc.wait(timeout=delay if sig is not None else 300)
            except subprocess.TimeoutExpired:
                proc.send_signal(sig)
                sent = True
            if sig is None:
                sent = True
        proc.wait(timeout=60)  # a killed or interrupted stage ends promptly, never hangs
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    reader.join(timeout=10)
    took = time.monotonic() - t_ready if t_ready is not None else 0.0
    return proc.returncode, "".join(err), sent, took


# --- kill -9 -----------------------------------------------------------------------------

@pytest.mark.parametrize("stage,case", CASES, ids=[f"{s}-{i}" for s, i in CASES])
def test_kill_9_then_the_same_command_gives_the_uninterrupted_result(work, stage, case):
    d = work.fresh(stage)
    delay = KILL_AT[stage][case] * work.duration[stage]
    rc, err, sent, _ = _run_until(work.cmd[stage], signal.SIGKILL, ready=work.ready[stage],
                                  delay=delay)
    if sent:
        assert rc == -signal.SIGKILL
    else:  # the run finished before the kill: it must be the whole result
        assert rc == 0, err
    _check_killed_run_left_nothing_complete_looking(stage, d, work.ref[stage])
    _ok(work.cmd[stage])  # the same command again (training resumes from its checkpoint)
    assert _snapshot(d) == work.ref[stage]  # same files, same bytes, no temporaries
    assert not _temporaries(d)


def test_kill_9_while_a_checkpoint_is_written(work):
    """Kill -9 the moment a checkpoint's temporary file is seen (that is, mid-write, or
    within microseconds of its rename): the checkpoint on disk is the previous whole one,
    the rerun resumes and ends with the uninterrupted run's weights."""
    d = work.fresh("train")
    ckpt = d / "model" / "checkpoint"
    rc, err, sent, _ = _run_until(work.cmd["train"], signal.SIGKILL,
                                  ready=lambda _: ckpt.is_dir() and any(ckpt.glob(".*.tmp")))
    assert sent, err
    _check_killed_run_left_nothing_complete_looking("train", d, work.ref["train"])
    _ok(work.cmd["train"])
    assert _snapshot(d) == work.ref["train"]


def test_a_dead_writers_temporary_file_is_removed_by_the_next_run(work):
    """What kill -9 leaves (``.NAME.PID.tmp`` of a process that no longer runs) is deleted
    by the next run writing NAME; a live process's temporary file is left alone."""
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    dead_pid, live_pid = int(dead.stdout), os.getpid()
    for stage, name in (("collect", "x.h5"), ("evaluate", "r.json")):
        d = work.fresh(stage)
        d.mkdir()
        stale = [d / f".{name}.{dead_pid}.tmp", d / f".{name}.{dead_pid}.k3j_x.tmp"]
        live = d / f".{name}.{live_pid}.tmp"
        for p in [*stale, live]:
            p.write_bytes(b"partial")
        _ok(work.cmd[stage])
        assert not any(p.exists() for p in stale)
        assert live.read_bytes() == b"partial"
        live.unlink()
        assert _snapshot(d) == work.ref[stage]


# --- SIGTERM -----------------------------------------------------------------------------

def _interrupted_line(err: str, stage: str) -> None:
    lines = [s for s in err.replace("\r", "\n").splitlines() if s.strip()]
    line = (f"peda {stage}: interrupted by SIGTERM; stopped before finishing, temporary "
            f"files removed")
    assert "Traceback" not in err, err
    assert lines and lines[-1].endswith(line), err
    # Before it on its line, at most a progress bar: a signal landing inside tqdm's own
    # code (seen on a loaded machine) can leave the bar's line unended.
    assert all(s.lstrip().startswith(("evaluate ", "bc_p "))
               for s in [*lines[:-1], lines[-1][:-len(line)]] if s), err


def _sigterm_mid_work(work, stage: str):
    """SIGTERM once ``stage`` is under way. On a loaded machine the signal can land after the
    stage's last write, as it exits: the stage then says so (its outputs are complete, exit
    ``128 + 15`` all the same) and the case is tried again, at most three times."""
    for _ in range(3):
        d = work.fresh(stage)
        rc, err, sent, took = _run_until(work.cmd[stage], signal.SIGTERM,
                                         ready=work.ready[stage])
        if "as it finished; its outputs are complete" not in err:
            return d, rc, err, sent
        assert sent and rc == 128 + signal.SIGTERM, err
        assert _snapshot(d) == work.ref[stage]  # what it says: the outputs are complete
    pytest.fail(f"SIGTERM landed after {stage}'s work three times in a row:\n{err}")


def test_sigterm_mid_collection(work):
    d, rc, err, sent = _sigterm_mid_work(work, "collect")
    assert sent and rc == 128 + signal.SIGTERM, err
    _interrupted_line(err, "collect")
    assert list(d.iterdir()) == []
    _ok(work.cmd["collect"])
    assert _snapshot(d) == work.ref["collect"]


def test_sigterm_mid_training(work):
    d, rc, err, sent = _sigterm_mid_work(work, "train")
    assert sent and rc == 128 + signal.SIGTERM, err
    _interrupted_line(err, "train")
    assert not (d / "model" / "policy.json").exists()
    assert not (d / "model" / "model.safetensors").exists()
    assert not _temporaries(d)
    _check_killed_run_left_nothing_complete_looking("train", d, work.ref["train"])
    _ok(work.cmd["train"])
    assert _snapshot(d) == work.ref["train"]


def test_sigterm_mid_evaluation(work):
    """Once the rollouts run (the progress bar is up), SIGTERM ends the stage with the line
    and no result file; the same command again writes the uninterrupted result."""
    d, rc, err, sent = _sigterm_mid_work(work, "evaluate")
    assert sent and rc == 128 + signal.SIGTERM, err
    _interrupted_line(err, "evaluate")
    assert not d.exists() or list(d.iterdir()) == []
    _ok(work.cmd["evaluate"])
    assert _snapshot(d) == work.ref["evaluate"]
