"""A workaround for the timers of Snakemake's job-rate limiter (docs/workflow.md "Scheduler").

Snakemake's scheduler (9.x; read and measured on 9.27.1, the version ``environment.txt``
pins) starts a ``threading.Timer`` after every scheduling round that leaves jobs waiting, so
that a round runs again once the rate limiter's timespan has passed. The round that timer
triggers starts a timer of its own, and so does every round a finished job triggers: each
finished job adds one more chain, and while jobs wait for cores the scheduler runs about one
round per finished job per timespan, each re-evaluating every waiting job. The timers are
also non-daemon threads, which Python waits for at exit, so a run ends up to one timespan
after its last job.

:func:`coalesce_reevaluation_timers` replaces the scheduler's ``_schedule_reevalutation``
(Snakemake's spelling) with one that keeps at most one timer pending per scheduler, as a
daemon thread. One pending timer is all the limiter needs: it fires no later than any timer
a later round would have started, and the round it triggers starts the next one, so rounds
still come at least once per timespan while jobs wait. The Snakefile installs it
(``workflow/rules/common.smk``); ``benchmarks/scheduler_overhead.py`` measures it.
"""

from __future__ import annotations

import threading

#: Marks the replacement, so that installing twice is a no-op.
_MARK = "_peda_coalesced"


def _coalesced(self, delay) -> None:
    lock = self.__dict__.setdefault("_peda_timer_lock", threading.Lock())
    with lock:
        if self.__dict__.get("_peda_timer_pending"):
            return
        self._peda_timer_pending = True

    def fire():
        # Cleared before the release, so the round it triggers may start the next timer.
        with lock:
            self._peda_timer_pending = False
        self._open_jobs.release()

    timer = threading.Timer(delay, fire)
    timer.daemon = True
    timer.start()


setattr(_coalesced, _MARK, True)


def coalesce_reevaluation_timers() -> bool:
    """Install the workaround in this process's Snakemake; True if it is installed.

    False, changing nothing, where Snakemake is not importable or its scheduler has no
    ``_schedule_reevalutation`` (another version: ``tests/test_scheduler.py`` then fails,
    naming this workaround to revisit)."""
    try:
        from snakemake.scheduling.job_scheduler import JobScheduler
    except ImportError:
        return False
    current = getattr(JobScheduler, "_schedule_reevalutation", None)
    if current is None:
        return False
    if not getattr(current, _MARK, False):
        JobScheduler._schedule_reevalutation = _coalesced
    return True
