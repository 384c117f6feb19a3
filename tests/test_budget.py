"""The budget study (peda budget-study) at toy size: a rung is exactly a run of that many
steps, a rerun reproduces the table, stored runs are reused, bad configs are one line; and
every committed study's report is what its tables give."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
ENV = "MO-Swimmer-v2"


def toy_config(tmp: Path, behavior_root: Path, **changes) -> Path:
    cfg = {
        "out": str(tmp / "study"),
        "envs": [ENV],
        "qualities": ["expert", "amateur"],
        "methods": ["morvs_p"],
        "archs": {"cpu": {}, "small": {"hidden": 16}},
        "ladder": [6, 3],
        "seeds": [0, 1],
        "plateau_fraction": 0.95,
        "data": {"n_traj": 6, "dist": "uniform", "seed": 0, "batch_size": 6,
                 "behavior_dir": str(behavior_root)},
        "eval": {"divisions_2obj": 2, "divisions_3obj": 2, "episodes": 1,
                 "aggregate": "median", "seed": 0},
    }
    cfg.update(changes)
    path = tmp / "budget.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def study(cwd: Path, config: Path, *args, check=True):
    p = subprocess.run([sys.executable, "-m", "peda", "budget-study", "--config", str(config),
                        *args], cwd=cwd, capture_output=True, text=True, timeout=900)
    if check:
        assert p.returncode == 0, p.stderr[-3000:]
    return p


def table(out: Path, name: str = "runs.jsonl") -> list[dict]:
    from peda.budget import read_table

    return read_table(out, name)


def run_names(out: Path) -> list[str]:
    return sorted("{quality}_{method}_{arch}_seed{seed}".format(**r["identity"])
                  for r in table(out))


def workspace(tmp: Path) -> None:
    """What a study reads besides its config: the schemas and the workflow configs (its
    runs' base values are config/config.yaml's method_params)."""
    shutil.copytree(REPO / "workflow" / "schemas", tmp / "workflow" / "schemas")
    shutil.copytree(REPO / "config", tmp / "config")


def hv_table(md: str) -> str:
    """The share table of budget.md (the CPU-seconds table below it is timing)."""
    return md.split("## Training CPU-seconds")[0]


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    from tests.conftest import make_tiny_ensemble

    tmp = tmp_path_factory.mktemp("budget")
    make_tiny_ensemble(ENV, 3, 0, episodes=1).save(tmp / "behavior" / ENV)
    workspace(tmp)
    config = toy_config(tmp, tmp / "behavior")
    study(tmp, config)
    return tmp, config


def test_study_writes_every_run_and_the_report(toy):
    tmp, _ = toy
    out = tmp / "study"
    assert run_names(out) == sorted(f"{q}_morvs_p_{a}_seed{s}" for q in ("expert", "amateur")
                                    for a in ("cpu", "small") for s in (0, 1))
    assert {r["identity"]["env"] for r in table(out)} == {ENV}
    assert all(len(r["rows"]) == 2 for r in table(out))
    # B's table is shared by the studies beside this one
    assert sorted(b["identity"]["quality"] for b in table(tmp, "behavior.jsonl")) == \
        ["amateur", "expert"]
    assert sorted(p.name for p in out.iterdir()) == ["budget.md", "budget.png", "runs.jsonl"]
    rows = [(rec["hv_b"], row) for rec in table(out) for row in rec["rows"]]
    assert len(rows) == 8 * 2                     # 8 runs x 2 rungs
    assert sorted({row["steps"] for _, row in rows}) == [3, 6]
    for hv_b, row in rows:
        assert row["share"] == pytest.approx(row["hv"] / hv_b, rel=1e-5)
        assert -1.0 <= row["return_following_corr"] <= 1.0
    md = (out / "budget.md").read_text()
    assert "| MO-Swimmer-v2 | amateur | MORvS(P) | small | 2 |" in md
    assert "## Return following" in md
    assert (out / "budget.png").stat().st_size > 1000
    # the datasets are the default run's names, collected in the working directory
    assert (tmp / f"data/d4morl/{ENV}/{ENV}_6_amateur_uniform.h5").is_file()


def test_rerun_reuses_stored_runs_and_reproduces_the_table(toy):
    tmp, config = toy
    out = tmp / "study"
    before = (out / "budget.md").read_text()
    p = study(tmp, config)
    assert "8 runs stored, 0 to run" in p.stderr
    assert (out / "budget.md").read_text() == before
    # from scratch: the same numbers
    (out / "runs.jsonl").unlink()
    study(tmp, config, "--max-runs", "3")
    assert len(table(out)) == 3
    assert "3 runs stored, 5 to run" in study(tmp, config).stderr
    assert len(table(out)) == 8
    assert hv_table((out / "budget.md").read_text()) == hv_table(before)


def test_a_study_reuses_another_studys_runs_without_copying_them(toy):
    tmp, _ = toy
    config = toy_config(tmp, tmp / "behavior", out=str(tmp / "study2"), reuse=[str(tmp / "study")],
                        qualities=["expert"], seeds=[0], archs={"cpu": {}, "tiny": {"hidden": 8}})
    p = study(tmp, config)
    assert "1 runs stored, 1 to run" in p.stderr
    assert run_names(tmp / "study2") == ["expert_morvs_p_tiny_seed0"]
    assert not (tmp / "study2" / "behavior.jsonl").exists()     # B is shared, stored once
    assert len(table(tmp, "behavior.jsonl")) == 2
    md = (tmp / "study2" / "budget.md").read_text()
    assert "| MO-Swimmer-v2 | expert | MORvS(P) | cpu | 1 |" in md
    assert "| MO-Swimmer-v2 | expert | MORvS(P) | tiny | 1 |" in md


def test_a_rung_is_a_run_of_that_many_steps(toy):
    """The snapshot evaluated at rung 3 of a 6-step run is a 3-step run's policy."""
    from peda import budget
    from peda.evaluate import evaluate_policy
    from peda.methods import load_policy
    from peda.metrics import hypervolume
    from peda.rtg import RTGRegressor
    from peda.train import train

    tmp, config = toy
    rec = next(r for r in table(tmp / "study") if r["identity"]["quality"] == "amateur"
               and r["identity"]["arch"] == "small" and r["identity"]["seed"] == 1)
    import os

    cwd = os.getcwd()
    os.chdir(tmp)
    try:
        cfg = budget.load_study(config)
        data = tmp / f"data/d4morl/{ENV}/{ENV}_6_amateur_uniform.h5"
        reg = RTGRegressor.fit_dataset(
            __import__("peda.datasets", fromlist=["load"]).load(
                tmp / f"data/d4morl/{ENV}/{ENV}_6_expert_uniform.h5"), None)
        cfg["archs"] = {"small": rec["identity"]["sets"]}    # the run's arch
        sets = {**budget.run_overrides(cfg, "morvs_p", "small"), "steps": 3}
        assert sets["hidden"] == 16 and sets["lr"] == 0.001    # the arch over the base values
        out = train("morvs_p", data, reg, 1, tmp / "solo", overrides=sets, device="cpu",
                    threads=1, progress=False)
        prefs = budget.lattice_for(cfg, ENV)
        res = evaluate_policy(load_policy(out), ENV, prefs, reg.predict(prefs), 1, 0, "median",
                              progress=False)
    finally:
        os.chdir(cwd)
    rung3 = next(r for r in rec["rows"] if r["steps"] == 3)
    assert hypervolume(res.aggregated) == pytest.approx(rung3["hv"], rel=1e-9, abs=1e-9)
    assert np.isfinite(rec["hv_b"]) and rec["hv_b"] > 0


def test_an_arch_with_its_own_ladder_trains_and_reports_its_rungs(toy):
    """An arch's ``ladder`` replaces the study's for its runs only: its run trains to its own
    top and is evaluated at its own rungs; the report has a column per rung of either ladder,
    blank where an arch has no such rung; the other arch's stored run stays valid."""
    from peda import budget

    tmp, _ = toy
    config = toy_config(tmp, tmp / "behavior", out=str(tmp / "study4"), reuse=[str(tmp / "study")],
                        qualities=["expert"], seeds=[0],
                        archs={"cpu": {}, "own": {"hidden": 16, "ladder": [4, 2]}})
    assert "1 runs stored, 1 to run" in study(tmp, config).stderr
    cfg = budget.load_study(config)
    assert budget.arch_ladder(cfg, "own") == [2, 4] and budget.arch_ladder(cfg, "cpu") == [3, 6]
    assert budget.run_config(cfg, "morvs_p", "own").steps == 4
    [own] = table(tmp / "study4")
    assert own["identity"]["ladder"] == [2, 4] and own["identity"]["sets"] == {"hidden": 16}
    assert [r["steps"] for r in own["rows"]] == [2, 4]
    md = hv_table((tmp / "study4" / "budget.md").read_text())
    assert "| env | quality | method | arch | seeds | 2 | 3 | 4 | 6 | plateau |" in md
    own_row = next(line for line in md.splitlines() if "| own |" in line).split("|")
    assert [c.strip() == "" for c in own_row[6:10]] == [False, True, False, True]


def _children(pid: int) -> list[int]:
    try:
        return [int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()]
    except OSError:
        return []


def _running(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads /proc")
def test_a_stopped_study_stops_its_workers(tmp_path):
    """SIGTERM to a ``--jobs 2`` study mid-run (how Snakemake, DVC and SLURM stop a job): it
    ends in the one line, its two workers stop with it instead of finishing their runs,
    and no run's temporary directory is left."""
    import os
    import signal
    import time

    from tests.conftest import make_tiny_ensemble

    make_tiny_ensemble(ENV, 3, 0, episodes=1).save(tmp_path / "behavior" / ENV)
    workspace(tmp_path)
    config = toy_config(tmp_path, tmp_path / "behavior", qualities=["expert"], archs={"cpu": {}},
                        ladder=[200_000])       # minutes of training: stopped long before
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    p = subprocess.Popen([sys.executable, "-m", "peda", "budget-study", "--config", str(config),
                          "--jobs", "2"], cwd=tmp_path, stderr=subprocess.PIPE, text=True,
                         env={**os.environ, "TMPDIR": str(tmp)})
    try:
        deadline = time.monotonic() + 120
        while len(list(tmp.glob("peda-budget-*"))) < 2:      # both runs are training
            assert p.poll() is None and time.monotonic() < deadline, p.stderr.read()
            time.sleep(0.2)
        workers = _children(p.pid)
        assert len(workers) >= 2
        p.send_signal(signal.SIGTERM)
        err = p.communicate(timeout=60)[1]
    finally:
        p.kill()
    assert p.returncode == 128 + signal.SIGTERM, err
    assert err.strip().splitlines()[-1] == ("peda budget-study: interrupted by SIGTERM; stopped "
                                            "before finishing, temporary files removed"), err
    assert "Traceback" not in err, err
    deadline = time.monotonic() + 10
    while any(map(_running, workers)) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not any(map(_running, workers)), "a worker kept computing after the study stopped"
    assert not list(tmp.glob("peda-budget-*"))
    assert not (tmp_path / "study" / "runs.jsonl").exists()


def test_divisions_by_env_redoes_only_that_envs_runs(toy):
    """A per-environment lattice (as the default config's ``eval.divisions_by_env``): the
    runs of the environment it names are redone on it, the others' stored runs stay valid."""
    from peda import budget

    tmp, _ = toy
    base = {"divisions_2obj": 2, "divisions_3obj": 2, "episodes": 1, "aggregate": "median",
            "seed": 0}
    other = toy_config(tmp, tmp / "behavior", out=str(tmp / "study3"), reuse=[str(tmp / "study")],
                       qualities=["expert"], seeds=[0], archs={"cpu": {}},
                       eval={**base, "divisions_by_env": {"MO-Hopper-v2": 5}})
    assert "1 runs stored, 0 to run" in study(tmp, other).stderr
    mine = toy_config(tmp, tmp / "behavior", out=str(tmp / "study3"), reuse=[str(tmp / "study")],
                      qualities=["expert"], seeds=[0], archs={"cpu": {}},
                      eval={**base, "divisions_by_env": {ENV: 4}})
    assert "0 runs stored, 1 to run" in study(tmp, mine).stderr
    assert len(budget.lattice_for(budget.load_study(mine), ENV)) == 5
    [rec] = table(tmp / "study3")
    assert rec["identity"]["eval"]["divisions"] == 4
    assert "1/4 on MO-Swimmer-v2" in (tmp / "study3" / "budget.md").read_text()


@pytest.mark.parametrize("change, named", [
    ({"eval": {"divisions_2obj": 2, "divisions_3obj": 2, "episodes": 1, "aggregate": "median",
               "seed": 0, "divisions_by_env": {"MO-Nowhere-v0": 4}}}, "MO-Nowhere-v0"),
    ({"eval": {"divisions_2obj": 2, "divisions_3obj": 2, "episodes": 1, "aggregate": "median",
               "seed": 0, "divisions_by_env": {ENV: 0}}}, "divisions_by_env"),
    ({"ladder": [0, 5]}, "ladder"),
    ({"qualities": ["expert", "great"]}, "qualities"),
    ({"archs": {"cpu": {"stepz": 3}}}, "stepz"),
    ({"archs": {"cpu": {"hidden": "wide"}}}, "hidden"),
    ({"envs": ["MO-Nope-v1"]}, "MO-Nope-v1"),
    ({"methods": ["nope"]}, "nope"),
    ({"base_config": "config/nope.yaml"}, "base_config"),
    ({"base_config": "config/smoke.yaml", "archs": {"cpu": {"hidden": 0}}}, "hidden"),
    ({"archs": {"cpu": {"by_env": {"MO-Ant-v2": {"hidden": 8}}}}}, "MO-Ant-v2"),
    ({"archs": {"cpu": {"by_env": {ENV: {"hidden": -1}}}}}, "hidden"),
    ({"archs": {"cpu": {"lr_schedule": "cosine"}}}, "lr_schedule"),    # two rungs
    ({"archs": {"cpu": {"ladder": [0]}}}, "ladder"),
    ({"archs": {"cpu": {"ladder": []}}}, "ladder"),
    ({"ladder": [4], "archs": {"cpu": {"lr_schedule": "cosine", "ladder": [2, 4]}}},
     "lr_schedule"),                                                    # its own two rungs
])
def test_bad_study_config_is_one_line(tmp_path, change, named):
    workspace(tmp_path)
    config = toy_config(tmp_path, tmp_path / "behavior", **change)
    p = study(tmp_path, config, check=False)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0], p.stderr


def test_a_study_is_found_by_its_name_in_studies(tmp_path, monkeypatch):
    """``peda budget-study NAME`` reads ``studies/NAME/study.yaml``; a wrong name is a one-line
    error listing the known studies, and a name with --config (or neither) is refused. Every
    committed study's config is valid and writes into its own folder."""
    from peda.budget import load_study, study_config_path

    monkeypatch.chdir(REPO)
    assert study_config_path("modt_recipe", None) == Path("studies/modt_recipe/study.yaml")
    with pytest.raises(FileNotFoundError, match="no study 'nope'.*known studies: .*modt_recipe"):
        study_config_path("nope", None)
    with pytest.raises(ValueError, match="not both"):
        study_config_path("modt_recipe", "x.yaml")
    with pytest.raises(ValueError, match="not neither"):
        study_config_path(None, None)
    studies = sorted(Path("studies").glob("*/study.yaml"))
    assert len(studies) >= 10
    for path in studies:
        assert load_study(path)["out"] == path.parent.as_posix(), path


def test_a_run_with_a_new_identity_replaces_the_stored_one(tmp_path):
    """The table holds one record per (env, quality, method, arch, seed): a run redone with
    another identity takes the place of the stored one, the others stay as they were, and
    no temporary file is left beside the table."""
    from peda.budget import RUNS, read_table, store

    def rec(seed, ladder):
        return {"identity": {"env": ENV, "quality": "expert", "method": "bc_p", "arch": "cpu",
                             "seed": seed, "ladder": ladder}, "hv_b": 1.0,
                "rows": [{"steps": ladder[-1], "hv": float(seed), "share": float("nan"),
                          "return_following_corr": None}]}

    for seed in (0, 1, 2):
        store(tmp_path, RUNS, rec(seed, [3]))
    store(tmp_path, RUNS, rec(1, [3, 6]))
    got = read_table(tmp_path, RUNS)
    assert [(r["identity"]["seed"], r["identity"]["ladder"]) for r in got] == \
        [(0, [3]), (1, [3, 6]), (2, [3])]
    assert np.isnan(got[0]["rows"][0]["share"]) and got[0]["rows"][0]["return_following_corr"] \
        is None
    assert sorted(p.name for p in tmp_path.iterdir()) == ["runs.jsonl"]


@pytest.mark.parametrize("line, named", [("{not json", "line 2 is not valid JSON"),
                                         ('{"hv": 1.0}', "line 2 has no identity")])
def test_a_corrupt_table_is_one_line(tmp_path, line, named):
    workspace(tmp_path)
    config = toy_config(tmp_path, tmp_path / "behavior")
    (tmp_path / "study").mkdir()
    (tmp_path / "study" / "runs.jsonl").write_text('{"identity": {}}\n' + line + "\n")
    p = study(tmp_path, config, "--report-only", check=False)
    assert p.returncode == 2, p.stderr
    lines = p.stderr.strip().splitlines()
    assert len(lines) == 1 and named in lines[0] and "runs.jsonl" in lines[0], p.stderr


def test_the_committed_reports_are_what_their_tables_give(tmp_path, monkeypatch):
    """Each committed study is its config, its report and its two tables (no file per run);
    its ``budget.md`` is rewritten byte for byte from the tables."""
    from peda.budget import load_study, report

    shutil.copytree(REPO / "studies", tmp_path / "studies")
    workspace(tmp_path)
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr("peda.budget._plot", lambda *a: None)   # the png: matplotlib's bytes
    studies = sorted(Path("studies").glob("*/study.yaml"))
    assert len(studies) >= 10
    for path in studies:
        folder = path.parent
        files = {p.name for p in folder.iterdir()}
        assert files == {"study.yaml", "budget.md", "budget.png", "runs.jsonl"}, folder
        cfg = load_study(path)
        before = (REPO / folder / "budget.md").read_bytes()
        (folder / "budget.md").unlink()
        report(cfg, Path(cfg["out"]))
        assert (folder / "budget.md").read_bytes() == before, folder / "budget.md"


def test_a_studys_runs_start_from_its_base_configs_method_params(tmp_path, monkeypatch):
    """A run's values: the base config's ``method_params`` entry of its method (default
    config/config.yaml; no per-environment entries), its arch on top, the ladder's top steps."""
    from peda import budget
    from peda.methods import get_method
    from peda.workflow.config import read_config_file

    workspace(tmp_path)
    monkeypatch.chdir(tmp_path)
    cfg = budget.load_study(toy_config(tmp_path, tmp_path / "behavior"))
    base = read_config_file(REPO / "config/config.yaml")["method_params"]["morvs_p"]
    small = budget.run_config(cfg, "morvs_p", "small")
    assert small == get_method("morvs_p").make_config(
        {**base, "hidden": 16, "steps": 6, "checkpoint_every": 6})
    assert budget.run_config(cfg, "morvs_p", "cpu").hidden == base["hidden"] != 16
    smoke = budget.load_study(toy_config(tmp_path, tmp_path / "behavior",
                                         base_config="config/smoke.yaml"))
    assert budget.run_config(smoke, "morvs_p", "cpu").log_every == 5   # smoke.yaml's entry
    assert budget.run_config(cfg, "morvs_p", "cpu").log_every == 50     # the dataclass's
    # An arch's by_env entry wins for its environment only, its quality entry on that data.
    per_env = budget.load_study(toy_config(tmp_path, tmp_path / "behavior", archs={
        "w": {"hidden": 16, "by_env": {ENV: {"hidden": 24, "amateur": {"hidden": 32}}}}}))
    assert budget.run_config(per_env, "morvs_p", "w", ENV, "expert").hidden == 24
    assert budget.run_config(per_env, "morvs_p", "w", ENV, "amateur").hidden == 32
    assert budget.run_config(per_env, "morvs_p", "w", "MO-Ant-v2", "amateur").hidden == 16
    # The committed PRMORL study starts from the PRMORL overlay's values.
    monkeypatch.chdir(REPO)
    prmorl = budget.load_study("studies/prmorl/study.yaml")
    assert budget.run_config(prmorl, "prmorl", "cpu").hidden == \
        read_config_file(REPO / "config/prmorl.yaml")["method_params"]["prmorl"]["hidden"]
