"""The workaround for Snakemake's rate-limiter timers (peda.workflow.scheduler)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import threading
import time

import pytest

from peda.workflow.scheduler import coalesce_reevaluation_timers


def test_installs_on_the_pinned_snakemake():
    # False here means Snakemake's scheduler changed: revisit docs/workflow.md "Scheduler".
    assert coalesce_reevaluation_timers() is True
    from snakemake.scheduling.job_scheduler import JobScheduler

    patched = JobScheduler._schedule_reevalutation
    assert coalesce_reevaluation_timers() is True
    assert JobScheduler._schedule_reevalutation is patched       # twice is once


class _Scheduler:
    def __init__(self):
        self._open_jobs = threading.Semaphore(0)


def test_one_pending_daemon_timer_and_the_next_after_it_fires():
    coalesce_reevaluation_timers()
    from snakemake.scheduling.job_scheduler import JobScheduler

    s = _Scheduler()
    before = {t.ident for t in threading.enumerate()}
    for _ in range(5):                       # five rounds ask; one timer is started
        JobScheduler._schedule_reevalutation(s, 0.2)
    new = [t for t in threading.enumerate() if t.ident not in before]
    assert len(new) == 1 and new[0].daemon
    assert s._open_jobs.acquire(timeout=5)
    assert not s._open_jobs.acquire(timeout=0.5)   # released once, not five times
    JobScheduler._schedule_reevalutation(s, 0.05)  # the round it triggered starts the next
    assert s._open_jobs.acquire(timeout=5)


SNAKEFILE = textwrap.dedent("""
    from peda.workflow.scheduler import coalesce_reevaluation_timers
    coalesce_reevaluation_timers()          # as workflow/rules/common.smk does

    rule all:
        input: expand("out/{i}.txt", i=range(6))

    rule work:
        output: "out/{i}.txt"
        shell: "sleep 0.3; echo {wildcards.i} > {output}"
""")


def _snakemake(tmp_path, cores: int, timespan: str) -> float:
    (tmp_path / "Snakefile").write_text(SNAKEFILE)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "snakemake", "--cores", str(cores), "--quiet",
                    "--max-jobs-per-timespan", timespan, "--", "all"],
                   cwd=tmp_path, check=True, timeout=120, capture_output=True)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == \
        [f"{i}.txt" for i in range(6)]
    return time.perf_counter() - t0


def test_a_run_does_not_wait_for_the_timers_at_exit(tmp_path):
    # One core, so jobs wait and every round starts a timer; each would hold the process
    # for 60 s after the last job if it were a non-daemon thread.
    assert _snakemake(tmp_path, cores=1, timespan="1000/60s") < 30


@pytest.mark.parametrize("cores", [1, 2])
def test_the_limiter_still_releases_waiting_jobs(tmp_path, cores):
    # 2 jobs a second: the limiter holds jobs back with cores free, and only the timer's
    # round can start them; all six finish.
    assert _snakemake(tmp_path, cores=cores, timespan="2/1s") < 60
