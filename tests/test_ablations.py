"""The ablation tables as a workflow target (config ``ablations:``, docs/workflow.md
"Ablations"): validation, the extra jobs and their deduplication with the main grid, the
1-dim RTG twins' budgets, Snakemake's `ablations` target and DVC's stages; and, marked
``slow``, the toy-size ablations run end to end.

The workspaces are the ones tests/test_workflow.py builds (a copy of the workflow and
src/peda); the checkout's results/ is never touched.
"""

from __future__ import annotations

import shlex

import pytest
import yaml

from peda.workflow.config import ConfigError, load_schema, validate_config
from peda.workflow.dvc import ABLATIONS_DVC, dvc_ablation_stages, dvc_stages
from peda.workflow.layout import TABLES, DatasetId
from peda.workflow.plan import Plan
from peda.workflow.stages import flags, set_params, tables_args, train_args
from tests.test_workflow import (REPO, dvc_jobs, make_workspace, scheduled, shell_commands, smk,
                                 write_config)

#: Toy ablations on the smoke config (MO-Swimmer-v2 + MO-Hopper-v3, uniform, morvs_p + bc_p,
#: seed 0): a Low-H table for BC(P) on the amateur data, a 1-dim RTG table for MORvS(P).
TOY = {"dists": {"envs": ["MO-Swimmer-v2"], "qualities": ["amateur"], "dists": ["narrow"],
                 "methods": ["bc_p"]},
       "rtg_1dim": {"envs": ["MO-Swimmer-v2"], "qualities": ["expert"], "dists": ["uniform"],
                    "methods": ["morvs_p_1d"]}}


def _cfg(edit=None) -> dict:
    cfg = yaml.safe_load((REPO / "config/smoke.yaml").read_text())
    cfg["ablations"] = yaml.safe_load(yaml.safe_dump(TOY))
    if edit:
        edit(cfg)
    return cfg


def _plan(edit=None) -> Plan:
    return Plan(validate_config(_cfg(edit), load_schema(REPO)), REPO)


def _add_toy(cfg):
    cfg["ablations"] = yaml.safe_load(yaml.safe_dump(TOY))


def _ds(quality, dist, env="MO-Swimmer-v2"):
    return DatasetId(env, 10, quality, dist)


# --- config ------------------------------------------------------------------------------
@pytest.mark.parametrize("edit, named", [
    (lambda c: c["ablations"]["dists"].update(methods=["nosuch"]),
     "config key ablations.dists.methods[0]: 'nosuch' is not a registered method"),
    (lambda c: c["ablations"]["dists"].update(dists=["narrow", "low"]),
     "config key ablations.dists.dists[1]: 'low' is not one of"),
    (lambda c: c["ablations"]["dists"].update(dist=["narrow"]),
     "unknown config key ablations.dists.dist"),
    (lambda c: c["ablations"]["rtg_1dim"].pop("envs"),
     "config ablations.rtg_1dim: 'envs' is a required property"),
    (lambda c: c["ablations"]["dists"].update(envs=["MO-Hoper-v2"]), "ablations.dists.envs[0]"),
    (lambda c: c["ablations"].update({"Bad-Name": TOY["dists"]}),
     "config key ablations: 'Bad-Name' does not match"),
    # an ablation's method is checked on the ablation's envs, with the config's values
    (lambda c: c.update(method_env_params={"morvs_p": {"MO-Ant-v2": {"dropout": 2.0}}},
                        ablations={"rtg_1dim": {**TOY["rtg_1dim"], "envs": ["MO-Ant-v2"]}}),
     "method_env_params.morvs_p.MO-Ant-v2.dropout (morvs_p"),
])
def test_bad_ablation_config_is_one_line_naming_the_key(tmp_path, edit, named):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_cfg(edit)))
    with pytest.raises(ConfigError) as e:
        Plan.from_file(path, REPO)
    msg = str(e.value)
    assert named in msg and "\n" not in msg and str(path) in msg, msg


def test_check_config_counts_the_ablation_jobs_and_rejects_a_bad_one(tmp_path, capsys):
    from peda.cli import main

    good, bad = tmp_path / "good.yaml", tmp_path / "bad.yaml"
    good.write_text(yaml.safe_dump(_cfg()))
    bad.write_text(yaml.safe_dump(_cfg(lambda c: c["ablations"]["dists"].update(
        dists=["medium"]))))
    assert main(["check-config", "--config", str(good)]) == 0
    out = capsys.readouterr().out
    assert "the ablations target (dists, rtg_1dim) adds 10 jobs: collect 2, fit_rtg 1, " \
           "train 2, evaluate 2, evaluate_behavior 1, ablation_tables 2" in out, out
    assert main(["check-config", "--config", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err and "ablations.dists.dists[0]" in err, err


def test_default_config_names_the_papers_ablations():
    plan = Plan.from_file(REPO / "config/config.yaml", REPO)
    dists, rtg = plan.ablation("dists"), plan.ablation("rtg_1dim")
    # Table "wide_narrow": HalfCheetah amateur, Med-H / Low-H next to High-H, six methods
    assert dists["envs"] == rtg["envs"] == ["MO-HalfCheetah-v2"]
    assert set(dists["dists"]) == {"wide", "narrow", "uniform"}
    assert set(dists["methods"]) == {"modt_p", "morvs_p", "bc_p", "modt", "morvs", "bc"}
    # Table "final_rtg_exp": the four 1-dim twins next to their vector-RTG methods
    assert set(rtg["methods"]) == {"modt_p", "modt", "morvs_p", "morvs", "modt_p_1d",
                                   "modt_1d", "morvs_p_1d", "morvs_1d"}
    # the vector-RTG runs are the main grid's: only the twins train for this table
    assert {m for (m, ds), a in plan.extra_train_jobs().items() if a == "rtg_1dim"} == \
        {"modt_p_1d", "modt_1d", "morvs_p_1d", "morvs_1d"}


# --- the plan ----------------------------------------------------------------------------
def test_extra_jobs_are_what_the_main_grid_lacks():
    plan = _plan()
    main = set(plan.train_jobs())
    assert plan.extra_train_jobs() == {("bc_p", _ds("amateur", "narrow")): "dists",
                                       ("morvs_p_1d", _ds("expert", "uniform")): "rtg_1dim"}
    # the tables also read the main grid's runs they compare with: High-H, the vector RTG
    assert ("bc_p", _ds("amateur", "uniform")) in main
    assert set(plan.ablation_runs("dists")) == {("bc_p", _ds("amateur", "narrow")),
                                                ("bc_p", _ds("amateur", "uniform"))}
    assert ("morvs_p", _ds("expert", "uniform")) in set(plan.ablation_runs("rtg_1dim")) & main
    assert plan.extra_train_datasets() == [_ds("amateur", "narrow")]
    # the amateur data's RTG is fitted on the expert data of the same dist
    assert plan.extra_collect_datasets() == [_ds("amateur", "narrow"), _ds("expert", "narrow")]
    assert plan.all_method_names == ["morvs_p", "bc_p", "morvs_p_1d"]
    # the main grid is as without ablations
    assert plan.summary() == _plan(lambda c: c.pop("ablations")).summary()
    assert plan.train_datasets() == _plan(lambda c: c.pop("ablations")).train_datasets()


def test_two_ablations_share_their_jobs():
    def edit(c):
        c["ablations"]["again"] = dict(TOY["dists"], methods=["bc_p", "morvs_p"])

    jobs = _plan(edit).extra_train_jobs()
    assert jobs[("bc_p", _ds("amateur", "narrow"))] == "dists"     # once, the first's
    assert jobs[("morvs_p", _ds("amateur", "narrow"))] == "again"
    assert len(jobs) == 3


def test_a_1dim_twin_trains_at_its_methods_budget():
    def edit(c):
        c["method_params"]["morvs_p"] = {"steps": 7, "hidden": 32, "log_every": 5}
        c["method_env_params"] = {"morvs_p": {"MO-Swimmer-v2": {"steps": 11}}}

    plan = _plan(edit)
    ds = _ds("expert", "uniform")
    assert set_params(plan, "morvs_p_1d", ds.env) == set_params(plan, "morvs_p", ds.env) == \
        {"hidden": 32, "log_every": 5, "steps": 11}
    assert flags(train_args(plan, "morvs_p_1d", ds)) == \
        flags(train_args(plan, "morvs_p", ds)).replace("morvs_p", "morvs_p_1d")
    # the values are declared once, the method's: the twin has no entry of its own
    with pytest.raises(ConfigError, match="config key method_env_params.morvs_p_1d: a 1-dim "
                       "RTG twin trains with its vector-RTG method's values; set them in "
                       "method_env_params.morvs_p"):
        _plan(lambda c: (edit(c), c["method_env_params"].update(
            morvs_p_1d={"MO-Swimmer-v2": {"hidden": 16}})))


def test_ablation_tables_command_resolves_to_the_ablations_selection(tmp_path):
    from peda.workflow.commands import short_call

    cfg = tmp_path / "abl.yaml"
    cfg.write_text(yaml.safe_dump(_cfg()))
    plan = Plan.from_file(cfg, REPO)
    stage, args = short_call(["tables", "--config", str(cfg), "--ablation", "dists"])
    assert (stage, args) == ("tables", tables_args(plan, "dists"))
    assert args["out_dir"] == "results/ablations/dists"
    assert args["dists"] == ["narrow", "uniform"] and args["methods"] == ["bc_p"]
    assert args["qualities"] == ["amateur"] and args["envs"] == ["MO-Swimmer-v2"]
    words = shlex.split(flags(args))
    assert words[words.index("--dists") + 1:words.index("--n-traj")] == ["narrow", "uniform"]
    _, rtg = short_call(["tables", "--config", str(cfg), "--ablation", "rtg_1dim"])
    assert rtg["methods"] == ["morvs_p_1d", "morvs_p"]
    with pytest.raises(ConfigError, match="ablation nosuch is not in the ablations of"):
        short_call(["tables", "--config", str(cfg), "--ablation", "nosuch"])
    # the ablation-only method and dataset resolve in the short forms of the jobs
    assert short_call(["train", "--config", str(cfg), "--method", "morvs_p_1d", "--dataset",
                       _ds("expert", "uniform").name])[1]["method"] == "morvs_p_1d"
    assert short_call(["collect", "--config", str(cfg), "--dataset",
                       _ds("expert", "narrow").name])[1]["dist"] == "narrow"


# --- DVC ---------------------------------------------------------------------------------
def test_dvc_ablation_stages_are_the_extra_jobs_and_the_tables(tmp_path):
    cfg = tmp_path / "abl.yaml"
    cfg.write_text(yaml.safe_dump(_cfg(lambda c: c["method_params"].update(
        morvs_p={"steps": 7}))))
    plan = Plan.from_file(cfg, REPO)
    jobs = dvc_jobs(plan)
    ablation = {k: v for k, v in jobs.items() if k.startswith("ablation_")}
    c = plan.config_path
    assert {v for v in ablation.values() if v.startswith("peda train ")} == {
        f"peda train --config {c} --method {m} --dataset {ds.name}"
        for m, ds in plan.extra_train_jobs()}
    assert {v for v in ablation.values() if v.startswith("peda collect ")} == {
        f"peda collect --config {c} --dataset {ds.name}" for ds in plan.extra_collect_datasets()}
    assert {v for v in ablation.values() if v.startswith("peda tables ")} == {
        f"peda tables --config {c} --ablation {a}" for a in TOY}
    # no job twice: every command (and so every output) belongs to one stage
    assert len(set(jobs.values())) == len(jobs)
    # their own file: a plain `dvc repro` (./dvc.yaml) makes `snakemake all`'s jobs only
    assert not any(name.startswith("ablation_") for name in dvc_stages(plan))
    stages = dvc_ablation_stages(plan)
    assert {st["wdir"] for st in stages.values()} == {".."}      # run from the root
    deps = stages["ablation_dists_tables"]["deps"]
    assert "results/eval/bc_p/MO-Swimmer-v2_${datasets.n_traj}_amateur_uniform" in deps
    assert "results/eval/behavior/MO-Swimmer-v2_${datasets.n_traj}_amateur_narrow.json" in deps
    assert stages["ablation_dists_tables"]["outs"] == ["results/ablations/dists"]
    train = stages["ablation_rtg_1dim_train_rvs"]
    assert train["matrix"]["method"] == ["morvs_p_1d"]
    # the twin reads its vector-RTG method's entries: a change there retrains it
    assert "method_params.morvs_p" in train["params"][0][c]
    assert "src/peda/methods/rvs.py" in train["deps"]
    assert "src/peda/methods/bc.py" not in train["deps"]


def test_dvc_repro_runs_the_ablations_only_when_asked(tmp_path):
    from tests.test_workflow import dvc, ran_stages, run

    ws = make_workspace(tmp_path / "ws")
    path = write_config(ws, "abl.yaml", _add_toy)
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml", "--check")
    generated = (ws / ABLATIONS_DVC).read_text()
    assert generated.startswith("# The ablation tables' stages")
    (ws / ABLATIONS_DVC).write_text(generated.replace("wdir: ..", "wdir: .", 1))
    stale = run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml", "--check",
                check=False)
    assert stale.returncode == 1 and f"{ABLATIONS_DVC} does not match" in stale.stderr
    (ws / ABLATIONS_DVC).write_text(generated)
    run(ws, "git", "init", "-q")
    dvc(ws, "init", "-q")
    plan = Plan.from_file(ws / path, ws)
    main = sorted(dvc_jobs(plan, ablations=False))
    # A plain `dvc repro` is `snakemake all`: the stages of ./dvc.yaml, no ablation job.
    assert ran_stages(dvc(ws, "repro", "--dry", "--force-downstream").stdout) == main
    # `dvc repro ablations/dvc.yaml` makes every ablation job (DVC names them by their
    # file) and what they read of the main grid; the vars path resolves from ablations/.
    out = dvc(ws, "repro", "--dry", "--force-downstream", ABLATIONS_DVC).stdout
    ran = ran_stages(out)
    ablation = {f"{ABLATIONS_DVC}:{j}" for j in dvc_jobs(plan) if j not in main}
    assert ablation <= set(ran), sorted(ablation - set(ran))
    assert set(ran) - ablation <= set(main)
    assert "peda tables --config config/abl.yaml --ablation dists" in out
    # A config without ablations: the generated file goes, --check agrees.
    write_config(ws, "abl.yaml", lambda c: c.pop("ablations", None))
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    assert not (ws / ABLATIONS_DVC).exists()
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml", "--check")


# --- Snakemake ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def abl_ws(tmp_path_factory):
    ws = make_workspace(tmp_path_factory.mktemp("abl"), evaluate=True)
    write_config(ws, "abl.yaml", _add_toy)
    return ws


def test_ablations_target_schedules_the_tables_and_what_they_read(abl_ws):
    plan = Plan.from_file(abl_ws / "config/abl.yaml", abl_ws)
    jobs = scheduled(abl_ws, "ablations", "--configfile", "config/abl.yaml")
    assert jobs.pop("ablations") == 1 and jobs.pop("ablation_tables") == 2
    runs = {job for a in plan.ablation_names for job in plan.ablation_runs(a)}
    datasets = {ds for a in plan.ablation_names for ds in plan.ablation_datasets(a)}
    expected = {"fit_rtg": len(datasets), "evaluate_behavior": len(datasets),
                "collect": len(datasets | {plan.rtg_source(ds) for ds in datasets})}
    for m, _ in runs:
        expected[f"train_{m}"] = expected[f"evaluate_{m}"] = sum(r[0] == m for r in runs)
    assert jobs == expected
    # `all` is the same with and without the ablations
    assert scheduled(abl_ws, "--configfile", "config/abl.yaml") == scheduled(abl_ws)


def test_ablation_tables_job_reads_its_runs(abl_ws):
    p = smk(abl_ws, "-n", "-p", "results/ablations/dists", "--configfile", "config/abl.yaml")
    out = p.stdout + p.stderr
    assert "peda tables --config config/abl.yaml --ablation dists > " in out
    block = out[out.index("rule ablation_tables:"):]
    block = block[:block.index("\n\n")]
    inputs = next(line for line in block.splitlines() if line.strip().startswith("input:"))
    plan = Plan.from_file(abl_ws / "config/abl.yaml", abl_ws)
    for f in plan.ablation_eval_results("dists"):
        assert f in inputs, (f, block)
    assert "results/eval/morvs_p_1d" not in inputs      # the other ablation's runs


def test_snakemake_and_dvc_run_the_same_ablation_commands(abl_ws):
    shell = shell_commands(smk(abl_ws, "-n", "-p", "all", "ablations", "--configfile",
                               "config/abl.yaml"))
    plan = Plan.from_file(abl_ws / "config/abl.yaml", abl_ws)
    assert "peda tables --config config/abl.yaml --ablation rtg_1dim" in shell
    assert shell == set(dvc_jobs(plan).values())


# --- end to end --------------------------------------------------------------------------
@pytest.mark.slow
def test_toy_ablations_end_to_end(tmp_path):
    ws = make_workspace(tmp_path / "ws", envs=("MO-Swimmer-v2",), evaluate=True)
    path = write_config(ws, "abl.yaml", lambda c: (_add_toy(c), c.update(envs=["MO-Swimmer-v2"])))
    smk(ws, "ablations", "--configfile", path)
    dists = (ws / "results/ablations/dists/hv_dists.md").read_text()
    for row in ("Swimmer Low-H-Amateur", "Swimmer High-H-Amateur"):
        line = next(x for x in dists.splitlines() if x.startswith(f"| {row}"))
        assert "missing" not in line, line
    rtg = (ws / "results/ablations/rtg_1dim/hv_rtg_dim.md").read_text()
    assert "MORvS(P)" in rtg
    for setting in ("vector RTG", "1-dim RTG"):
        line = next(x for x in rtg.splitlines() if setting in x and x.startswith("| "))
        assert "missing" not in line, line
    for name in TOY:
        assert (ws / f"results/ablations/{name}/tables.tex").is_file()
        assert (ws / f"results/ablations/{name}/provenance.json").is_file()
        assert (ws / f"logs/ablation_tables/{name}.log").is_file()
        assert (ws / f"logs/benchmarks/ablation_tables/{name}.tsv").is_file()
    assert not (ws / TABLES).exists()          # the main tables are not part of it
    assert scheduled(ws, "ablations", "--configfile", path) == {}
    html = tmp_path / "report.html"
    smk(ws, "ablations", "--report", str(html), "--configfile", path)
    text = html.read_text()
    assert "Ablations" in text and "hv_dists.csv" in text and "hv_rtg_dim.csv" in text


def test_dvc_blocks_cover_the_jobs_exactly():
    import itertools

    from peda.workflow.dvc import _blocks

    items = [("a", 1, "x"), ("a", 2, "x"), ("b", 1, "x"), ("b", 2, "x"), ("a", 1, "y"),
             ("c", 3, "z"), ("a", 1, "x")]
    blocks = _blocks(items, 3)
    covered = [t for b in blocks for t in itertools.product(*b)]
    assert sorted(covered) == sorted(set(items))          # each job once, nothing else
    assert [["a", "b"], [1, 2], ["x"]] in blocks            # the product part is one block
