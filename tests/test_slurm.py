"""profiles/slurm against a real SLURM: a one-node cluster on this machine
(scripts/slurm_local.sh), the smoke config through the profile as shipped.

It installs Debian packages and runs daemons, so it needs root on a Debian-like machine and
runs only when asked: ``PEDA_SLURM_TEST=1 pytest tests/test_slurm.py`` (``.ci/run`` does).
Asked for where the cluster cannot come up, it fails with the script's one-line reason.

One SLURM run (module fixture) feeds every test: next to it the same workflow runs locally
(profiles/smoke) for the comparison, and a job of the SLURM run is killed with ``scancel``.
The only command-line options besides the smoke config make Snakemake poll job states every
few seconds instead of every 40 (the profile's resources, retries and status command are
the ones a cluster user gets).
"""

from __future__ import annotations

import os
import re
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest
import yaml

from peda.workflow.config import load_schema, validate_config
from peda.workflow.layout import DATASET_STATS, TABLES
from peda.workflow.plan import Plan
from tests.test_workflow import REPO, make_workspace, scheduled, ws_env

SCRIPT = REPO / "scripts" / "slurm_local.sh"
SLURM_ARGS = ("--profile", "profiles/slurm", "--configfile", "config/smoke.yaml")
POLL_ARGS = ("--slurm-init-seconds-before-status-checks", "5")
RUN_TIMEOUT = 900

needs_cluster = pytest.mark.skipif(
    os.environ.get("PEDA_SLURM_TEST") != "1",
    reason="needs a SLURM cluster it may install (root, Debian): PEDA_SLURM_TEST=1, as "
           ".ci/run sets")


# --- what the profile submits (no cluster needed) ----------------------------------------
def _plan(edit=None) -> Plan:
    cfg = yaml.safe_load((REPO / "config/paper.yaml").read_text())
    if edit:
        edit(cfg)
    return Plan(validate_config(cfg, load_schema(REPO)), REPO)


def _per_attempt(plan, stage, method=None, attempts=(1, 2, 3)):
    res = plan.resources(stage, method)
    return [(res["mem_mb"](None, a), res["runtime"](None, a)) for a in attempts]


def test_retries_ask_for_more_memory_and_time_within_the_limit():
    plan = _plan()
    mem, runtime = (plan.config["resources"]["train"][k] for k in ("mem_mb", "runtime"))
    cap = plan.config["slurm"]["max_runtime"]
    assert _per_attempt(plan, "train", "bc_p") == [
        (mem, runtime), (2 * mem, min(2 * runtime, cap)), (3 * mem, min(3 * runtime, cap))]
    # a stage asking for more than the limit gets the limit, on every attempt
    long = _plan(lambda c: c["resources"].update(collect={"mem_mb": 100, "runtime": 99999}))
    assert [t for _, t in _per_attempt(long, "collect")] == [cap] * 3


def test_gpu_account_and_partition_only_where_the_config_asks():
    plain = _plan().base_resources("train", "modt_p")
    assert plain["gpu"] == 1
    assert "slurm_partition" not in plain and "slurm_account" not in plain   # site defaults
    cpu_only = _plan(lambda c: c["train"].update(gpu=False))
    assert "gpu" not in cpu_only.base_resources("train", "modt_p")
    named = _plan(lambda c: c.update(slurm={"account": "proj", "partition": "cpu",
                                            "gpu_partition": "a100"}))
    assert named.base_resources("train", "modt_p")["slurm_partition"] == "a100"
    assert named.base_resources("train", "bc_p")["slurm_partition"] == "cpu"
    assert named.base_resources("collect")["slurm_account"] == "proj"
    only_cpu = _plan(lambda c: c.update(slurm={"partition": "cpu"}))
    assert only_cpu.base_resources("train", "modt_p")["slurm_partition"] == "cpu"


def test_profile_sets_no_rule_resources():
    """Per-rule resources in the profile would override the config's (docs/workflow.md)."""
    profile = yaml.safe_load((REPO / "profiles/slurm/config.yaml").read_text())
    assert not {"set-resources", "default-resources", "set-threads"} & set(profile)
    assert profile["slurm-status-command"] == "squeue"


# --- a real cluster -----------------------------------------------------------------------


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _squeue(*args) -> list[list[str]]:
    p = subprocess.run(["squeue", "-h", *args], capture_output=True, text=True, timeout=30)
    assert p.returncode == 0, p.stderr
    return [line.split("|") for line in p.stdout.splitlines() if line.strip()]


def _cancel_a_running_job(proc, deadline) -> str | None:
    """scancel a job while it runs; the id of one that SLURM then reports CANCELLED (a job
    that ended on its own before scancel reached it is passed over for the next). None if
    Snakemake ended first."""
    tried = set()
    while time.time() < deadline and proc.poll() is None:
        for job_id, state in _squeue("--states=RUNNING", "-o", "%i|%T"):
            if job_id in tried:
                continue
            tried.add(job_id)
            subprocess.run(["scancel", job_id], check=True, timeout=30)
            while time.time() < deadline:
                rows = _squeue("--states=all", "-j", job_id, "-o", "%i|%T")
                final = rows[0][1] if rows else "GONE"
                if final not in ("RUNNING", "COMPLETING", "PENDING"):
                    break
                time.sleep(0.1)
            if final == "CANCELLED":
                return job_id
        time.sleep(0.2)
    return None


def _jobcomp(path: Path) -> dict[str, dict[str, str]]:
    """SLURM's job-completion log: job id -> its fields (JobState, WorkDir, Tres, ...)."""
    jobs = {}
    for line in path.read_text().splitlines():
        fields = dict(kv.split("=", 1) for kv in line.split() if "=" in kv)
        jobs[fields["JobId"]] = fields
    return jobs


@pytest.fixture(scope="module")
def cluster():
    state = Path(tempfile.mkdtemp(prefix="peda-slurm-"))
    env = dict(os.environ, PEDA_SLURM_DIR=str(state),
               PEDA_SLURM_CTLD_PORT=str(_free_port()),
               PEDA_SLURM_SLURMD_PORT=str(_free_port()))
    old_conf = os.environ.get("SLURM_CONF")
    t0 = time.perf_counter()
    p = subprocess.run(["bash", str(SCRIPT), "start"], env=env, capture_output=True,
                       text=True, timeout=600)
    seconds = time.perf_counter() - t0
    try:
        if p.returncode != 0:
            pytest.fail(f"the SLURM cluster did not come up: {p.stderr.strip()}", False)
        print(f"\nSLURM cluster up in {seconds:.0f} s: {p.stdout.splitlines()[0]}")
        os.environ["SLURM_CONF"] = str(state / "slurm.conf")    # for squeue/scancel here
        yield state
    finally:
        subprocess.run(["bash", str(SCRIPT), "stop"], env=env, timeout=120)
        if old_conf is None:
            os.environ.pop("SLURM_CONF", None)
        else:
            os.environ["SLURM_CONF"] = old_conf


@pytest.fixture(scope="module")
def runs(cluster, tmp_path_factory):
    """The smoke workflow through profiles/slurm, a local run of it alongside, and the
    job cancelled on the way."""
    base = tmp_path_factory.mktemp("slurm")
    slurm_ws = make_workspace(base / "slurm", evaluate=True)
    local_ws = make_workspace(base / "local", evaluate=True)
    expected = scheduled(slurm_ws, *SLURM_ARGS[2:], profile=SLURM_ARGS[1])
    t0 = time.perf_counter()
    logs = {name: open(base / f"{name}.log", "w") for name in ("slurm", "local")}
    slurm = subprocess.Popen([sys.executable, "-m", "snakemake", *SLURM_ARGS, *POLL_ARGS],
                             cwd=slurm_ws, env=ws_env(slurm_ws), stdout=logs["slurm"],
                             stderr=subprocess.STDOUT, start_new_session=True)
    local = subprocess.Popen([sys.executable, "-m", "snakemake", "--profile",
                              "profiles/smoke"], cwd=local_ws, env=ws_env(local_ws),
                             stdout=logs["local"], stderr=subprocess.STDOUT)
    try:
        cancelled = _cancel_a_running_job(slurm, time.time() + RUN_TIMEOUT)
        rcs = {"slurm": slurm.wait(RUN_TIMEOUT), "local": local.wait(RUN_TIMEOUT)}
    finally:
        for proc in (slurm, local):
            if proc.poll() is None:
                proc.kill()
        for f in logs.values():
            f.close()
    seconds = time.perf_counter() - t0
    out = {name: (base / f"{name}.log").read_text() for name in logs}
    for name, rc in rcs.items():
        assert rc == 0, f"the {name} run failed ({rc}):\n{out[name][-6000:]}"
    assert cancelled, "no job of the SLURM run could be cancelled while it ran"
    print(f"\nsmoke through SLURM and locally, side by side: {seconds:.0f} s")
    return dict(slurm_ws=slurm_ws, local_ws=local_ws, expected=expected, log=out["slurm"],
                cancelled=cancelled, jobcomp=_jobcomp(cluster / "jobcomp.log"))


def _submissions(log: str) -> list[tuple[str, str, str]]:
    """(rule, wildcards, SLURM job id) of every sbatch, in order, from Snakemake's log."""
    # a rule without wildcards logs to rule_RULE/JOBID.log
    return re.findall(r"has been submitted with SLURM jobid (\d+) \(log: \S*/slurm_logs/"
                      r"rule_([^/]+)/(?:([^/]+)/)?\d+\.log\)", log)


@pytest.mark.slow
@needs_cluster
def test_every_job_went_through_sbatch(runs):
    subs = _submissions(runs["log"])
    submitted = {}
    for job_id, rule, wildcards in subs:
        submitted.setdefault(rule, set()).add(wildcards)
    local = set(re.findall(r"^localrule (\w+):", runs["log"], re.M)) - {"all"}
    assert submitted and not local & set(submitted)
    assert {r: len(w) for r, w in submitted.items()} == \
        {r: n for r, n in runs["expected"].items() if r not in local}
    assert local <= set(runs["expected"])
    # SLURM's own record: each of those jobs ran in this workspace and completed (the one
    # the test cancelled excepted), and nothing else ran.
    jobs = runs["jobcomp"]
    assert sorted(jobs, key=int) == sorted((j for j, _, _ in subs), key=int)
    for job_id, job in jobs.items():
        assert job["WorkDir"] == str(runs["slurm_ws"]), job
        assert job["JobState"] == ("CANCELLED" if job_id == runs["cancelled"]
                                   else "COMPLETED"), job
    # and left its SLURM log where the docs say
    for job_id, rule, wildcards in subs:
        assert (runs["slurm_ws"] / ".snakemake/slurm_logs" / f"rule_{rule}" / wildcards /
                f"{job_id}.log").is_file(), (rule, wildcards, job_id)


@pytest.mark.slow
@needs_cluster
def test_cancelled_job_is_retried_with_more_memory(runs):
    subs = _submissions(runs["log"])
    first = next((r, w) for j, r, w in subs if j == runs["cancelled"])
    attempts = [j for j, r, w in subs if (r, w) == first]
    assert len(attempts) == 2 and attempts[0] == runs["cancelled"], attempts
    mem = [re.search(r"mem=(\d+)M", runs["jobcomp"][j]["Tres"]).group(1) for j in attempts]
    assert int(mem[1]) == 2 * int(mem[0]), mem
    assert runs["jobcomp"][attempts[1]]["JobState"] == "COMPLETED"
    assert re.search(rf"SLURM-job '{attempts[0]}' failed, SLURM status is: 'CANCELLED'",
                     runs["log"])


@pytest.mark.slow
@needs_cluster
def test_tables_are_those_of_a_local_run(runs):
    for d in (TABLES, DATASET_STATS):
        files = sorted(p.relative_to(runs["local_ws"] / d)
                       for p in (runs["local_ws"] / d).rglob("*")
                       if p.is_file() and p.suffix in (".md", ".csv", ".tex"))
        assert files, d
        for f in files:
            assert (runs["slurm_ws"] / d / f).read_bytes() == \
                (runs["local_ws"] / d / f).read_bytes(), f


@pytest.mark.slow
@needs_cluster
def test_rerun_schedules_nothing(runs):
    assert scheduled(runs["slurm_ws"], *SLURM_ARGS[2:], profile=SLURM_ARGS[1]) == {}
