"""The workflow (Snakemake + DVC): config validation, the DAG's shape, and on the smoke
config the end-to-end behaviour users rely on (nothing reruns after a run; only stale
jobs rerun; a new method is a module + a config line).

Everything runs in a temporary copy of the workflow files and src/peda (on PYTHONPATH, so
edits made by a test are the code the jobs run); the checkout's results/ is never touched.
The end-to-end tests are marked ``slow``.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from peda.workflow.config import ConfigError, load_schema, validate_config
from peda.workflow.dvc import (ABLATIONS_DVC, dvc_ablation_stages, dvc_ablations_yaml,
                               dvc_metrics, dvc_plots, dvc_stages, dvc_yaml)
from peda.workflow.layout import CURVES, DATASET_STATS, PLOTS, TABLES, DatasetId
from peda.workflow.plan import METHOD_STAGES, STAGE_SOURCES, Plan
from peda.workflow.stages import (divisions, evaluate_args, evaluate_behavior_args, fit_rtg_args,
                                  flags, set_params, tables_args, train_args)

REPO = Path(__file__).resolve().parents[1]
WORKFLOW_FILES = ("Snakefile", "workflow", "config", "profiles")
SMOKE_ENVS = ("MO-Swimmer-v2", "MO-Hopper-v3")


# --- helpers ----------------------------------------------------------------------------
def make_workspace(dest: Path, envs=SMOKE_ENVS, evaluate=False) -> Path:
    """A copy of the workflow and of src/peda, with tiny behaviour ensembles for ``envs``."""
    from tests.conftest import make_tiny_ensemble

    dest.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW_FILES:
        src = REPO / name
        if src.is_dir():
            shutil.copytree(src, dest / name)
        else:
            shutil.copy2(src, dest / name)
    shutil.copytree(REPO / "src" / "peda", dest / "src" / "peda",
                    ignore=shutil.ignore_patterns("__pycache__", "*.pyc"))
    for env in envs:
        make_tiny_ensemble(env, 4, 0, evaluate=evaluate, episodes=1).save(
            dest / "data" / "behavior" / env)
    return dest


def ws_env(ws: Path) -> dict:
    env = dict(os.environ)
    env.update(PYTHONPATH=str(ws / "src"), OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
               MPLBACKEND="Agg", DVC_NO_ANALYTICS="1", PYTHONDONTWRITEBYTECODE="1")
    return env


def run(ws: Path, *args, check=True, timeout=1800) -> subprocess.CompletedProcess:
    p = subprocess.run(list(args), cwd=ws, env=ws_env(ws), capture_output=True, text=True,
                       timeout=timeout)
    if check and p.returncode != 0:
        raise AssertionError(f"{' '.join(map(str, args))} failed ({p.returncode}):\n"
                             f"{p.stdout[-4000:]}\n{p.stderr[-4000:]}")
    return p


def smk(ws: Path, *args, check=True, profile="profiles/smoke"):
    # profile=None: no profile at all (Snakemake would otherwise pick up profiles/default)
    extra = ["--profile", profile] if profile else ["--workflow-profile", "none"]
    return run(ws, sys.executable, "-m", "snakemake", *extra, *args, check=check)


def dvc(ws: Path, *args, check=True):
    return run(ws, sys.executable, "-m", "dvc", *args, check=check)


def scheduled(ws: Path, *args, profile="profiles/smoke") -> dict[str, int]:
    """Jobs per rule of a dry run (``{}`` when nothing is to be done)."""
    p = smk(ws, "-n", *args, profile=profile)
    out = p.stdout + p.stderr
    if "Nothing to be done" in out:
        return {}
    m = re.search(r"Job stats:\n(.*?)\n\s*total\s+\d+", out, re.S)
    assert m, out[-3000:]
    jobs = {}
    for line in m.group(1).splitlines():
        parts = line.split()
        if len(parts) == 2 and parts[1].isdigit():
            jobs[parts[0]] = int(parts[1])
    jobs.pop("all", None)
    return jobs


def write_config(ws: Path, name: str, edit) -> str:
    cfg = yaml.safe_load((ws / "config" / "smoke.yaml").read_text())
    edit(cfg)
    (ws / "config" / name).write_text(yaml.safe_dump(cfg, sort_keys=False))
    return f"config/{name}"


def stage_modules_present(*commands) -> bool:
    from peda.cli import build_parser

    sub = next(a for a in build_parser()._actions if a.dest == "command")
    return all(c in sub.choices for c in commands)


STAGE_COMMANDS = ("collect", "variant", "dataset-stats", "fit-rtg", "train", "evaluate",
                  "evaluate-behavior", "tables", "plots")
def test_every_stage_command_is_registered():
    assert stage_modules_present(*STAGE_COMMANDS)


# The end-to-end tests run the whole DAG: slow, but part of CI.
needs_stages = pytest.mark.slow


def throwaway_method(ws: Path) -> None:
    """A new method the way users add one: a module (the config line is the caller's).
    It is MORvS(P) under another name, so it trains like a real method."""
    (ws / "src/peda/methods/throwaway.py").write_text(
        '"""A throw-away method for tests/test_workflow.py."""\n'
        "from peda.methods.registry import register\n"
        "from peda.methods.rvs import RvSConfig, RvSLearner, RvSPolicy\n\n"
        'register("throwaway", "Throwaway(P)", RvSConfig, RvSLearner, RvSPolicy,\n'
        '         "MORvS(P) under another name", use_pref=True)\n')


def source_snapshot(ws: Path) -> dict[str, bytes]:
    """What a user edits: the workflow, configs and code (not results, logs, caches)."""
    out = {}
    for top in ("Snakefile", "workflow", "config", "profiles", "src"):
        for f in [ws / top] if (ws / top).is_file() else (ws / top).rglob("*"):
            if f.is_file() and "__pycache__" not in f.parts:
                out[f.relative_to(ws).as_posix()] = f.read_bytes()
    return out


# --- config -----------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["config.yaml", "smoke.yaml", "paper.yaml"])
def test_shipped_configs_are_valid(name):
    plan = Plan.from_file(REPO / "config" / name, REPO)
    assert plan.config_path == f"config/{name}"
    for stage in STAGE_SOURCES:
        if stage in METHOD_STAGES:
            for m in plan.method_names:
                assert plan.sources(stage, m)
        else:
            plan.sources(stage)


def test_default_smoke_and_paper_sizes():
    default = Plan.from_file(REPO / "config/config.yaml", REPO)
    assert sorted(default.envs) == sorted(
        ["MO-Ant-v2", "MO-HalfCheetah-v2", "MO-Hopper-v2", "MO-Hopper-v3", "MO-Swimmer-v2",
         "MO-Walker2d-v2"])
    assert {d.quality for d in default.train_datasets()} == {"expert", "amateur"}
    assert {d.dist for d in default.train_datasets()} == {"uniform"}
    from peda.report.tables import PAPER_METHODS

    assert set(default.method_names) == set(PAPER_METHODS) and default.seeds == [0, 1, 2]
    assert default.summary()["train"] == 6 * 2 * len(PAPER_METHODS)   # a job trains every seed

    smoke = Plan.from_file(REPO / "config/smoke.yaml", REPO)
    assert set(smoke.envs) == set(SMOKE_ENVS) and len(smoke.seeds) == 1
    assert set(smoke.summary()) == set(default.summary())
    assert all(v > 0 for v in smoke.summary().values())   # every stage, at toy size

    paper = Plan.from_file(REPO / "config/paper.yaml", REPO)
    assert paper.config["datasets"]["n_traj"] == 50000
    assert len(paper.train_datasets()) == 36
    assert divisions(paper, "MO-Hopper-v2") == 500 and divisions(paper, "MO-Hopper-v3") == 24
    assert paper.config["eval"]["episodes"] == 5
    modt = train_args(paper, "modt_p", paper.dataset("MO-Hopper-v2_50000_expert_uniform"))
    assert modt["overrides"] == {"steps": 400_000}    # Appendix E; the rest is the dataclass's
    assert paper.resources("train", "modt_p").get("gpu") == 1
    assert "gpu" not in paper.resources("train", "bc_p")
    assert "gpu" not in default.resources("train", "modt_p")


def _smoke_cfg():
    return yaml.safe_load((REPO / "config/smoke.yaml").read_text())


@pytest.mark.parametrize("edit, named", [
    (lambda c: c["datasets"].update(n_trajs=c["datasets"].pop("n_traj")), "datasets.n_trajs"),
    (lambda c: c.update(seed=1), "unknown config key seed"),
    (lambda c: c["eval"].update(episodes=0), "eval.episodes"),
    (lambda c: c.update(envs=["MO-Hoper-v2"]), "envs[0]"),
    (lambda c: c["datasets"].update(dists=["high"]), "datasets.dists[0]"),
    (lambda c: c["train"].update(device="tpu"), "train.device"),
    (lambda c: c.update(methods=["morvs_p", "nosuch"]), "'nosuch' is not a registered method"),
    (lambda c: c["method_params"]["bc_p"].update(stepz=3),
     "config key method_params.bc_p.stepz (bc_p on MO-Swimmer-v2): unknown config key"),
    (lambda c: c["method_params"].update(default={"steps": 3}),
     "config key method_params.default: no such method (known: bc, bc_p"),
    (lambda c: c.update(method_env_params={"default": {"MO-Hopper-v3": {"steps": 3}}}),
     "config key method_env_params.default: no such method"),
    (lambda c: c["method_params"].update(morvs_p_1d={"steps": 3}),
     "config key method_params.morvs_p_1d: a 1-dim RTG twin trains with its vector-RTG "
     "method's values; set them in method_params.morvs_p"),
    (lambda c: c["method_params"]["bc_p"].update(steps="lots"), "method_params.bc_p.steps"),
    (lambda c: c["method_params"]["bc_p"].update(steps=2.5), "must be int"),
    (lambda c: c["method_params"]["bc_p"].update(dropout=1.5), "dropout must be in [0, 1)"),
    (lambda c: c.update(method_env_params={"bc_p": {"MO-Hopper-v3": {"context": 0}}}),
     "method_env_params.bc_p.MO-Hopper-v3.context"),
    (lambda c: c["method_params"].update(bcp={"steps": 1}), "method_params.bcp"),
    (lambda c: c.update(method_env_params={"bc_p": {"MO-Swimmer-v2": {"amateur": {
        "steps": "x"}}}}), "method_env_params.bc_p.MO-Swimmer-v2.amateur.steps (bc_p on "
        "MO-Swimmer-v2, amateur data)"),
    (lambda c: c.update(method_env_params={"bc_p": {"MO-Swimmer-v2": {"novice": {}}}}),
     "method_env_params.bc_p.MO-Swimmer-v2.novice"),
    (lambda c: c.update(method_quality_params={"bc_p": {"amateur": {"MO-Swimmer-v2": {
        "steps": 4}}}}), "unknown config key method_quality_params"),
    (lambda c: c["method_params"]["bc_p"].update(hidden=[64]), "method_params.bc_p.hidden"),
    (lambda c: c.update(methods=["behavior"]), "methods[0]"),
    (lambda c: c["eval"].update(divisions_by_env={"MO-Walker-v2": 100}),
     "eval.divisions_by_env"),
    (lambda c: c["eval"].update(divisions_by_env={"MO-Walker2d-v2": 0}),
     "eval.divisions_by_env.MO-Walker2d-v2"),
    (lambda c: c["behavior"]["retrain"].update(out="data/behavior"), "behavior.retrain.out"),
    (lambda c: c["eval"].update(bf16_inference="sometimes"), "eval.bf16_inference"),
    # YAML's .nan / .inf pass a JSON schema's number type and its ranges: refused in code.
    (lambda c: c["method_params"]["bc_p"].update(lr=float("nan")),
     "config key method_params.bc_p.lr: nan is not a finite number"),
    (lambda c: c["method_params"]["bc_p"].update(weight_decay=float("inf")),
     "config key method_params.bc_p.weight_decay: inf is not a finite number"),
    (lambda c: c.setdefault("rtg", {}).update(best_fraction=float("nan")),
     "config key rtg.best_fraction: nan is not a finite number"),
    (lambda c: c["method_params"]["bc_p"].update(lr=10.0),
     "config key method_params.bc_p.lr (bc_p on MO-Swimmer-v2): config lr must be in (0, 1]"),
    (lambda c: c["method_params"]["bc_p"].update(lr="nan"),
     "config key method_params.bc_p.lr (bc_p on MO-Swimmer-v2): config lr must be a finite "
     "number, got nan"),
])
def test_bad_config_is_one_line_naming_the_key(tmp_path, edit, named):
    cfg = _smoke_cfg()
    edit(cfg)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError) as e:
        Plan.from_file(path, REPO)
    msg = str(e.value)
    assert named in msg and "\n" not in msg, msg
    assert str(path) in msg


def test_check_config_cli(tmp_path, capsys):
    from peda.cli import main

    assert main(["check-config", "--config", str(REPO / "config/smoke.yaml")]) == 0
    assert "valid" in capsys.readouterr().out
    cfg = _smoke_cfg()
    cfg["eval"]["divisons_2obj"] = 3
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump(cfg))
    assert main(["check-config", "--config", str(bad)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "eval.divisons_2obj" in err
    assert main(["check-config", "--config", str(tmp_path / "missing.yaml")]) == 2
    assert "not found" in capsys.readouterr().err
    # The YAML a user writes: `lr: .nan` is refused in one line naming the key.
    cfg = _smoke_cfg()
    cfg["method_params"]["bc_p"].pop("lr", None)
    text = yaml.safe_dump(cfg)
    assert "method_params:\n  bc_p:\n" in text
    nan = tmp_path / "nan.yaml"
    nan.write_text(text.replace("method_params:\n  bc_p:\n", "method_params:\n  bc_p:\n    lr: .nan\n", 1))
    assert main(["check-config", "--config", str(nan)]) == 2
    err = capsys.readouterr().err.strip()
    assert err.count("\n") == 0 and "method_params.bc_p.lr: nan is not a finite number" in err, err


def test_schema_defaults_are_filled():
    cfg = _smoke_cfg()
    cfg.pop("threads", None)
    cfg["rtg"] = {}
    out = validate_config(cfg, load_schema(REPO))
    assert out["rtg"] == {"fit_on": "expert", "best_fraction": None}
    assert out["threads"]["train"] == 1
    assert cfg["rtg"] == {}  # the caller's dict is left alone


def test_config_envs_are_checked_against_the_registry():
    """The schema lists no environments (a module of one's own adds one); the config check
    refuses an unregistered id in one line naming the key and the registered ones."""
    from peda.envs import ENV_IDS
    from peda.workflow.config import check_semantics, load_config

    schema = load_schema(REPO)
    assert "enum" not in schema["$defs"]["env_id"]
    for mutate, key in [(lambda c: c["envs"].append("MO-Foo-v0"), "envs[6]"),
                        (lambda c: c["eval"]["divisions_by_env"].update({"MO-Foo-v0": 4}),
                         "eval.divisions_by_env.MO-Foo-v0"),
                        (lambda c: c["method_env_params"].update(
                            {"bc": {"MO-Foo-v0": {"steps": 1}}}),
                         "method_env_params.bc.MO-Foo-v0")]:
        cfg = load_config(REPO / "config/config.yaml", REPO)
        assert tuple(cfg["envs"]) == ENV_IDS
        mutate(cfg)
        with pytest.raises(ConfigError) as e:
            check_semantics(cfg, methods=False)
        msg = str(e.value)
        assert len(msg.splitlines()) == 1
        assert f"config key {key}: 'MO-Foo-v0' is not a registered environment" in msg
        assert ", ".join(ENV_IDS) in msg


# --- the plan ---------------------------------------------------------------------------
def test_dataset_names_round_trip_and_reject_garbage():
    for name in ["MO-Hopper-v2_50000_expert_uniform", "MO-Ant-v2_300_amateur_narrow",
                 "MO-Hopper-v3_10_expert_narrow_trimmed", "MO-Swimmer-v2_10_expert_wide_shattered"]:
        assert DatasetId.parse(name).name == name
    ds = DatasetId.parse("MO-Hopper-v3_10_expert_narrow_shattered")
    assert (ds.env, ds.n_traj, ds.quality, ds.dist, ds.variant) == \
        ("MO-Hopper-v3", 10, "expert", "narrow", "shattered")
    assert ds.path == "data/d4morl/MO-Hopper-v3/MO-Hopper-v3_10_expert_narrow_shattered.h5"
    for bad in ["MO-Hopper-v2_expert_uniform", "MO-Hopper-v2_10_good_uniform", "x"]:
        with pytest.raises(ValueError, match="not a D4MORL dataset name"):
            DatasetId.parse(bad)


def _plan(edit=None) -> Plan:
    cfg = _smoke_cfg()
    if edit:
        edit(cfg)
    return Plan(validate_config(cfg, load_schema(REPO)), REPO)


def test_rtg_of_every_quality_is_fitted_on_the_expert_data():
    plan = _plan(lambda c: c["datasets"].update(qualities=["amateur"]))
    (ds,) = [d for d in plan.train_datasets() if d.env == "MO-Swimmer-v2"]
    assert ds.quality == "amateur"
    assert fit_rtg_args(plan, ds) == {"dataset": ds.with_quality("expert").path,
                                     "out": f"results/rtg/{ds.name}.json", "best_fraction": None}
    # the expert dataset is collected although only amateur data is trained on
    assert ds.with_quality("expert") in plan.collect_datasets()
    same = _plan(lambda c: c["rtg"].update(fit_on="same", best_fraction=0.2))
    ds = same.train_datasets()[1]
    assert flags(fit_rtg_args(same, ds)) == \
        f"--dataset {ds.path} --out results/rtg/{ds.name}.json --best-fraction 0.2"


def test_set_params_layering_and_divisions():
    def edit(c):
        c["method_params"] = {"morvs_p": {"steps": 5}, "bc_p": {"steps": 7, "lr": 0.1}}
        c["method_env_params"] = {"bc_p": {"MO-Hopper-v3": {"steps": 9, "dropout": 0.0}}}

    plan = _plan(edit)
    assert set_params(plan, "morvs_p", "MO-Hopper-v3") == {"steps": 5}
    assert set_params(plan, "bc_p", "MO-Swimmer-v2") == {"lr": 0.1, "steps": 7}
    assert set_params(plan, "bc_p", "MO-Hopper-v3") == {"dropout": 0.0, "lr": 0.1, "steps": 9}
    hop = next(d for d in plan.train_datasets() if d.env == "MO-Hopper-v3")
    args = train_args(plan, "bc_p", hop, [3])
    assert args["overrides"] == {"dropout": 0.0, "lr": 0.1, "steps": 9}
    assert "--set dropout=0.0 --set lr=0.1 --set steps=9" in flags(args)
    words = shlex.split(flags(args))
    assert args["seeds"] == [3] and "--seeds 3 " in flags(args)
    assert words[words.index("--out") + 1] == f"results/models/bc_p/{hop.name}/seed{{seed}}"
    assert train_args(plan, "bc_p", hop)["seeds"] == [0]     # the config's seeds
    assert args["no_resume"] is True and "--no-resume" in words
    assert divisions(plan, "MO-Hopper-v3") == 2 and divisions(plan, "MO-Swimmer-v2") == 4
    assert evaluate_args(plan, "bc_p", hop)["divisions"] == 2


def test_a_quality_entry_wins_for_that_quality_only(tmp_path):
    def edit(c):
        c["datasets"]["qualities"] = ["expert", "amateur"]
        c["method_env_params"] = {"bc_p": {"MO-Hopper-v3": {
            "steps": 9, "dropout": 0.0, "amateur": {"lr": 0.5, "steps": 4}}}}

    plan = _plan(edit)
    hop = {d.quality: d for d in plan.train_datasets() if d.env == "MO-Hopper-v3"}
    bc = set_params(plan, "bc_p", "MO-Swimmer-v2", "expert")
    assert set_params(plan, "bc_p", "MO-Swimmer-v2", "amateur") == bc   # no entry there
    assert set_params(plan, "bc_p", "MO-Hopper-v3", "expert") == {**bc, "dropout": 0.0,
                                                                 "steps": 9}
    # the quality's entry beats the rest of the env's entry, which beats method_params
    assert set_params(plan, "bc_p", "MO-Hopper-v3", "amateur") == \
        {**bc, "dropout": 0.0, "lr": 0.5, "steps": 4}
    assert set_params(plan, "bc_p", "MO-Hopper-v3") == {**bc, "dropout": 0.0, "steps": 9}
    assert train_args(plan, "bc_p", hop["amateur"])["overrides"]["steps"] == 4
    assert train_args(plan, "bc_p", hop["expert"])["overrides"]["steps"] == 9
    # DVC tracks the method's two entries for the train stages, and no other key
    cfg = _smoke_cfg()
    edit(cfg)
    (tmp_path / "c.yaml").write_text(yaml.safe_dump(cfg))
    shutil.copytree(REPO / "src", tmp_path / "src")
    dvc_plan = Plan(validate_config(cfg, load_schema(REPO)), tmp_path, "c.yaml")
    params = dvc_stages(dvc_plan)["train_bc_p"]["params"][0]["c.yaml"]
    assert params == ["seeds", "train", "method_params.bc_p", "method_env_params.bc_p"]


def test_divisions_by_env_override_one_environment_for_b_and_every_method():
    plan = _plan(lambda c: c["eval"].update(divisions_by_env={"MO-Swimmer-v2": 10}))
    swim = next(d for d in plan.train_datasets() if d.env == "MO-Swimmer-v2")
    hop = next(d for d in plan.train_datasets() if d.env == "MO-Hopper-v3")
    assert divisions(plan, "MO-Swimmer-v2") == 10 and divisions(plan, "MO-Hopper-v3") == 2
    for args in (evaluate_args(plan, "bc_p", swim), evaluate_behavior_args(plan, swim)):
        assert args["divisions"] == 10
    assert evaluate_args(plan, "bc_p", hop)["divisions"] == 2
    assert evaluate_behavior_args(plan, hop)["divisions"] == 2


def test_bf16_inference_reaches_only_the_methods_registered_for_it():
    hop = _plan().train_datasets()[0]
    for setting, flag in ((False, None), (True, " --precision bf16"),
                          ("auto", " --precision auto")):
        plan = _plan(lambda c: c["eval"].update(bf16_inference=setting))
        args = flags(evaluate_args(plan, "modt_p", hop))
        assert args.endswith(flag) if flag else "--precision" not in args
        assert evaluate_args(plan, "morvs_p", hop)["precision"] is None


def test_short_commands_resolve_to_the_plans_arguments():
    from peda.workflow.commands import short_call

    plan = Plan.from_file(REPO / "config/smoke.yaml", REPO)
    ds = plan.train_datasets()[0]
    cfg = str(REPO / "config/smoke.yaml")
    assert short_call(["train", "--config", cfg, "--method", "bc_p", "--dataset", ds.name]) == \
        ("train", train_args(plan, "bc_p", ds))
    assert short_call(["evaluate", "--config", cfg, "--method", "bc_p", "--dataset", ds.name,
                       "--seeds", "4", "5"]) == ("evaluate", evaluate_args(plan, "bc_p", ds, [4, 5]))
    assert short_call(["tables", "--config", cfg]) == ("tables", tables_args(plan))
    assert short_call(["collect", "--dataset", "x"]) is None  # no config: the full-flag form
    with pytest.raises(ConfigError, match="not in the methods"):
        short_call(["train", "--config", cfg, "--method", "cql", "--dataset", ds.name])
    with pytest.raises(ConfigError, match="is not made by"):
        short_call(["fit-rtg", "--config", cfg, "--dataset", "MO-Ant-v2_10_expert_uniform"])


def test_stages_without_a_method_do_not_import_torch(tmp_path):
    """collect / variant / fit-rtg / evaluate-behavior resolve their flags and write their
    provenance without importing torch (~1.4 s a job); train and evaluate still run the
    method checks, so a bad method value is refused where it is used."""
    bad = yaml.safe_load((REPO / "config/smoke.yaml").read_text())
    bad["method_params"] = {"bc_p": {"hidden": "wide"}}
    (tmp_path / "bad.yaml").write_text(yaml.safe_dump(bad))
    code = f"""
import sys
from peda.workflow.commands import short_call
from peda.workflow.plan import Plan
from peda.provenance import provenance
plan = Plan.from_file({str(REPO / 'config/smoke.yaml')!r}, {str(REPO)!r}, check_methods=False)
ds, base = plan.train_datasets()[0], plan.collect_datasets()[0]
variant = plan.variant_datasets()[0]
for stage, name in (("collect", base.name), ("variant", variant.name), ("fit-rtg", ds.name),
                    ("evaluate-behavior", ds.name)):
    short_call([stage, "--config", {str(tmp_path / 'bad.yaml')!r}, "--dataset", name])
assert "torch" not in sys.modules, "a stage without a method imported torch"
version = provenance([])["torch"]
import torch
assert version == torch.__version__, (version, torch.__version__)
try:
    short_call(["train", "--config", {str(tmp_path / 'bad.yaml')!r}, "--method", "bc_p",
            "--dataset", ds.name])
except Exception as e:
    print("refused:", e)
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=REPO)
    assert out.returncode == 0, out.stderr
    assert "refused:" in out.stdout and "method_params.bc_p.hidden" in out.stdout


def test_train_and_evaluate_cli_do_every_seed(tmp_path):
    """`--seeds` trains (evaluates) each seed into its own file, as one seed alone would:
    training to within rounding (a stack's batched matmuls may round differently from one
    seed's, CPU by CPU: `train_seeds`), evaluation to the byte."""
    import torch
    from safetensors.torch import load_file

    from peda import datasets
    from peda.cli import main
    from tests.test_methods import synthetic_dataset

    path = datasets.save(synthetic_dataset(n_traj=4, T=20), tmp_path / "d.h5")
    rtg = tmp_path / "rtg.json"
    assert main(["fit-rtg", "--dataset", str(path), "--out", str(rtg)]) == 0
    common = ["--method", "bc_p", "--dataset", str(path), "--rtg", str(rtg), "--set", "steps=3",
              "--set", "hidden=8", "--threads", "1", "--no-progress"]
    assert main(["train", *common, "--seeds", "0", "1",
                 "--out", str(tmp_path / "both/seed{seed}")]) == 0
    assert main(["train", *common, "--seed", "1", "--out", str(tmp_path / "one")]) == 0
    seed0, seed1, one = (load_file(tmp_path / d / "model.safetensors")
                         for d in ("both/seed0", "both/seed1", "one"))
    assert seed1.keys() == one.keys()
    for k in one:
        torch.testing.assert_close(seed1[k], one[k], rtol=1e-4, atol=1e-5)
    assert any(not torch.allclose(seed0[k], one[k], atol=1e-3) for k in one)
    assert main(["train", *common, "--seeds", "0", "1", "--out", str(tmp_path / "x")]) == 2
    protocol = ["--divisions", "2", "--episodes", "1", "--no-progress"]
    assert main(["evaluate", "--policy", str(tmp_path / "both/seed{seed}"), "--seeds", "0", "1",
                 "--out", str(tmp_path / "ev/seed{seed}.json"), *protocol]) == 0
    assert main(["evaluate", "--policy", str(tmp_path / "both/seed1"),
                 "--out", str(tmp_path / "one.json"), *protocol]) == 0
    assert (tmp_path / "ev/seed1.npz").read_bytes() == (tmp_path / "one.npz").read_bytes()
    assert (tmp_path / "ev/seed0.npz").is_file()


def test_sources_follow_the_code_each_stage_runs():
    plan = _plan()
    collect = plan.sources("collect")
    assert "src/peda/collect.py" in collect and "src/peda/envs/tasks.py" in collect
    assert "src/peda/train.py" not in collect and "src/peda/cli.py" not in collect
    train = plan.sources("train", "bc_p")
    assert "src/peda/methods/bc.py" in train and "src/peda/methods/registry.py" in train
    # the trainer's parts (peda.training) are inputs of every train job
    parts = sorted(p.relative_to(REPO).as_posix()
                   for p in (REPO / "src/peda/training").glob("*.py") if p.name != "__init__.py")
    assert parts and set(parts) <= set(train) and "src/peda/train.py" in train
    assert not set(parts) & set(plan.sources("evaluate", "bc_p"))
    # another family's module is not an input: editing it must not retrain BC(P)
    assert "src/peda/methods/rvs.py" not in train
    assert "src/peda/methods/bc.py" in plan.sources("evaluate", "bc_p")
    assert all((REPO / f).is_file() for f in train)


def test_missing_source_is_a_clear_error(tmp_path):
    (tmp_path / "src/peda").mkdir(parents=True)
    plan = Plan(validate_config(_smoke_cfg(), load_schema(REPO)), tmp_path)
    with pytest.raises(ConfigError, match="src/peda/collect.py does not exist"):
        plan.sources("collect")


def test_registry_declares_gpu_and_sources():
    from peda.methods import METHODS

    plan = _plan()
    assert METHODS["modt_p"].gpu and not METHODS["bc_p"].gpu
    for m, spec in METHODS.items():
        files = plan.method_sources(m)
        assert f"src/peda/methods/{spec.module.rsplit('.', 1)[1]}.py" in files
        assert all((REPO / f).is_file() for f in files)
    assert "src/peda/methods/dt.py" in plan.method_sources("modt")
    assert "src/peda/methods/dt.py" not in plan.method_sources("bc")


def test_policy_config_class_comes_from_the_registration():
    from peda.methods import base, register
    from peda.methods.bc import BCConfig, BCLearner

    class Plain(base.Policy):      # no config_cls: the registration supplies it
        pass

    from peda.methods.registry import METHODS

    class Wrong(base.Policy):
        config_cls = base.BaseConfig

    try:
        register("plain_test", "Plain", BCConfig, BCLearner, Plain)
        assert Plain.config_cls is BCConfig
        with pytest.raises(TypeError, match="config_cls"):
            register("wrong_test", "Wrong", BCConfig, BCLearner, Wrong)
        assert "wrong_test" not in METHODS
    finally:
        METHODS.pop("plain_test", None)


def test_conda_env_pins_follow_environment_txt():
    pins = {line.strip() for line in (REPO / "environment.txt").read_text().splitlines()
            if "==" in line and not line.startswith("#")}
    env = (REPO / "workflow/envs/peda.yaml").read_text()
    tools = {"snakemake", "snakemake-executor-plugin-slurm", "dvc", "pytest", "pytest-xdist"}
    missing = [p for p in pins if p.split("==")[0] not in tools and p not in env]
    assert not missing, f"workflow/envs/peda.yaml lacks {missing}"


# --- DVC ---------------------------------------------------------------------------------
def test_committed_dvc_yaml_is_the_generated_one():
    plan = Plan.from_file(REPO / "config/config.yaml", REPO)
    hint = "run `peda dvc-yaml --config config/config.yaml --out dvc.yaml`"
    assert (REPO / "dvc.yaml").read_text() == dvc_yaml(plan), f"dvc.yaml is stale: {hint}"
    assert (REPO / ABLATIONS_DVC).read_text() == dvc_ablations_yaml(plan), \
        f"{ABLATIONS_DVC} is stale: {hint}"


def test_a_value_edit_changes_no_line_of_dvc_yaml():
    def plan_with(edit):
        cfg = yaml.safe_load((REPO / "config/config.yaml").read_text())
        edit(cfg)
        return Plan(validate_config(cfg, load_schema(REPO)), REPO, "config/config.yaml")

    def texts(plan):
        return dvc_yaml(plan), dvc_ablations_yaml(plan)

    base = texts(plan_with(lambda c: None))
    assert all(len(text.splitlines()) <= 600 for text in base)
    for edit in (lambda c: c["method_params"]["bc_p"].update(steps=7),
                 lambda c: c["datasets"].update(n_traj=300, seed=4),
                 lambda c: c.update(seeds=[0, 1, 2, 3, 4]),
                 lambda c: c["eval"].update(episodes=5, divisions_2obj=500),
                 lambda c: c["train"].update(device="cuda")):
        assert texts(plan_with(edit)) == base


def dvc_jobs(plan: Plan, ablations: bool = True) -> dict[str, str]:
    """The command of every DVC job (stage@item), the matrices expanded from the config:
    both files' (``ablations``), or the main ``dvc.yaml``'s only."""
    import itertools

    cfg = plan.config

    def value(text):
        if isinstance(text, list):
            return text
        keys = text[2:-1].split(".")
        v = cfg
        for k in keys:
            v = v[k]
        return v

    def fill(text, item):
        text = text.replace("${datasets.n_traj}", str(cfg["datasets"]["n_traj"]))
        for k, v in item.items():
            text = text.replace("${item.%s}" % k, str(v))
        return text

    jobs = {}
    stages = dvc_stages(plan)
    if ablations:
        stages.update(dvc_ablation_stages(plan))
    for name, st in stages.items():
        if "matrix" not in st:
            jobs[name] = st["cmd"]
            continue
        axes = {k: value(v) for k, v in st["matrix"].items()}
        for combo in itertools.product(*axes.values()):
            item = dict(zip(axes, combo))
            jobs[f"{name}@{'-'.join(map(str, combo))}"] = fill(st["cmd"], item)
    return jobs


def test_dvc_stages_mirror_the_plan():
    plan = _plan()
    stages = dvc_stages(plan)
    jobs = dvc_jobs(plan)
    n = plan.summary()
    for stage in ("collect", "variant", "fit_rtg", "evaluate_behavior"):
        assert sum(j.split("@")[0] == stage for j in jobs) == n[stage], stage
    assert sum(j.startswith("train_") for j in jobs) == n["train"]
    do = stages["train_bc_p"]
    assert do["cmd"].startswith("peda train --config config/config.yaml --method bc_p --dataset ")
    assert "src/peda/methods/bc.py" in do["deps"] and "src/peda/methods/rvs.py" not in do["deps"]
    params = do["params"][0][plan.config_path]
    assert "method_params.bc_p" in params and "method_params.morvs_p" not in params
    assert stages["evaluate_bc_p"]["outs"] == [
        "results/eval/bc_p/${item.env}_${datasets.n_traj}_${item.quality}_${item.dist}"]
    # what `dvc metrics/plots show` read lies in the report stages' output directories
    assert dvc_metrics(plan) == [f"{TABLES}/metrics.json"]
    plots = dvc_plots(plan)
    images = [p for p in plots if isinstance(p, str)]
    assert len(images) == 2 * len(plan.train_datasets()) + len(plan.envs)
    assert all(p.startswith((PLOTS + "/", DATASET_STATS + "/")) and p.endswith(".png")
               for p in images)
    bars = [p for p in plots if isinstance(p, dict) and next(iter(p)).startswith("hv_share_")]
    d = plan.config["datasets"]
    assert len(bars) == len(d["qualities"]) * len(d["dists"]) * len(plan.method_names)
    # every run's training curves: one directory of series per y axis, in the curves stage
    curves = [p for p in plots if isinstance(p, dict) and p not in bars]
    assert [next(iter(p)) for p in curves] == [f"{CURVES}/loss", f"{CURVES}/lr"]
    assert all(list(p.values())[0]["x"] == "step" for p in curves)
    assert stages["curves"]["outs"] == [CURVES]
    assert len([d for d in stages["curves"]["deps"] if d.startswith("results/models/")]) == \
        len(plan.train_jobs())


def ran_stages(out: str) -> list[str]:
    """The stages a `dvc repro` (or its `--dry` preview) runs, from its output."""
    return sorted(re.findall(r"^Running stage '([^']+)':", out, re.M))


# --- Snakemake, without running jobs ----------------------------------------------------
@pytest.fixture(scope="module")
def dry_ws(tmp_path_factory):
    from peda.envs import ENV_IDS

    return make_workspace(tmp_path_factory.mktemp("dry"), envs=ENV_IDS)


def test_snakemake_lint_is_clean(dry_ws):
    p = smk(dry_ws, "--lint", profile=None)
    assert "Congratulations, your workflow is in a good condition!" in p.stdout + p.stderr, \
        p.stdout + p.stderr


def test_default_dry_run_schedules_the_plan(dry_ws):
    plan = Plan.from_file(dry_ws / "config/config.yaml", dry_ws)
    jobs = scheduled(dry_ws, profile="profiles/default")
    n = plan.summary()
    for stage in ("collect", "variant", "fit_rtg", "evaluate_behavior", "dataset_stats",
                  "tables", "plots"):
        assert jobs[stage] == n[stage], (stage, jobs)
    for m in plan.method_names:
        assert jobs[f"train_{m}"] == jobs[f"evaluate_{m}"] == len(plan.train_jobs(m))
    assert "train_behavior_env" not in jobs   # retraining is never part of `all`


def test_wrong_key_fails_snakemake_at_once(dry_ws):
    path = write_config(dry_ws, "bad.yaml", lambda c: c["eval"].update(episode=2))
    p = smk(dry_ws, "-n", "--configfile", path, check=False, profile=None)
    out = p.stdout + p.stderr
    assert p.returncode != 0 and "unknown config key eval.episode" in out, out[-2000:]
    assert "Building DAG" not in out


def test_an_overlay_config_runs_under_snakemake(dry_ws):
    # config/prmorl.yaml says only what it changes (`extends: config.yaml`): the DAG is the
    # default one plus PRMORL's jobs, and a bad key in an overlay fails naming the overlay.
    default = scheduled(dry_ws, profile="profiles/default")
    jobs = scheduled(dry_ws, "--configfile", "config/prmorl.yaml", profile="profiles/default")
    plan = Plan.from_file(dry_ws / "config/prmorl.yaml", dry_ws)
    for m in ("prmorl", "prmorl_nofilter", "prmorl_noadapt"):
        assert jobs.pop(f"train_{m}") == jobs.pop(f"evaluate_{m}") == len(plan.train_jobs(m))
    assert jobs == default
    (dry_ws / "config" / "mine.yaml").write_text(
        "extends: config.yaml\nmethod_params: {bc_p: {stepz: 3}}\n")
    p = smk(dry_ws, "-n", "--configfile", "config/mine.yaml", check=False, profile=None)
    out = p.stdout + p.stderr
    assert p.returncode != 0 and "config/mine.yaml" in out and "stepz" in out, out[-2000:]
    assert "Building DAG" not in out


def shell_commands(p) -> set[str]:
    """The ``peda`` commands a ``snakemake -n -p`` run printed, without their log redirect."""
    return {line[len("Shell command: "):].split(" > logs/")[0]
            for line in (p.stdout + p.stderr).splitlines()
            if line.startswith("Shell command: peda ")}


def test_snakemake_and_dvc_run_the_same_commands(dry_ws):
    shell = shell_commands(smk(dry_ws, "-n", "-p"))
    plan = Plan.from_file(dry_ws / "config/smoke.yaml", dry_ws)
    assert "peda tables --config config/smoke.yaml" in shell
    assert shell == set(dvc_jobs(plan).values())


def test_train_behavior_is_an_explicit_target(dry_ws):
    jobs = scheduled(dry_ws, "train_behavior")
    # the smoke config's two envs, plus MO-Hopper-v2, which Hopper-3obj starts from
    assert jobs == {"train_behavior": 1, "train_behavior_env": 3}
    p = smk(dry_ws, "-n", "-p", "train_behavior")
    for env in ("MO-Hopper-v3", "MO-Hopper-v2"):
        assert f"peda train-behavior --config config/smoke.yaml --env {env} " in p.stdout


def test_new_method_is_a_module_and_a_config_line(tmp_path):
    ws = make_workspace(tmp_path / "ws")
    before_files = source_snapshot(ws)
    throwaway_method(ws)
    before = scheduled(ws)
    path = write_config(ws, "new.yaml", lambda c: c["methods"].append("throwaway"))
    changed = {f for f, b in source_snapshot(ws).items() if before_files.get(f) != b}
    assert changed == {"src/peda/methods/throwaway.py", path}
    after = scheduled(ws, "--configfile", path)
    assert after.pop("train_throwaway") == after.pop("evaluate_throwaway") == 4
    assert after == before
    # The workspace's registry (its src/peda) is the one `peda dvc-yaml` sees there.
    stages = yaml.safe_load(run(ws, "peda", "dvc-yaml", "--config", path, "--out", "-").stdout)
    stages = stages["stages"]
    assert "src/peda/methods/throwaway.py" in stages["train_throwaway"]["deps"]
    # the new module is the throw-away method's code alone: the others do not depend on it
    assert "src/peda/methods/throwaway.py" not in stages["train_bc_p"]["deps"]


# --- end to end on the smoke config -------------------------------------------------------
@pytest.fixture(scope="module")
def smoke_ws(tmp_path_factory):
    ws = make_workspace(tmp_path_factory.mktemp("smoke"), evaluate=True)
    t0 = time.perf_counter()
    smk(ws)
    ws.joinpath("smoke_seconds.txt").write_text(f"{time.perf_counter() - t0:.0f}\n")
    return ws


@pytest.mark.slow
@needs_stages
def test_smoke_run_then_nothing_to_do(smoke_ws):
    plan = Plan.from_file(smoke_ws / "config/smoke.yaml", smoke_ws)
    for f in plan.eval_results((".json", ".npz")):
        assert (smoke_ws / f).is_file(), f
    for m, ds in plan.train_jobs():
        for f in plan.model_files(m, ds):
            assert (smoke_ws / f).is_file(), f
    for d in (TABLES, PLOTS, DATASET_STATS):
        assert any((smoke_ws / d).iterdir()), d
    assert "MORvS(P)" in (smoke_ws / TABLES / "tables.md").read_text()
    assert scheduled(smoke_ws) == {}


@pytest.mark.slow
@needs_stages
def test_touch_without_change_reruns_nothing(smoke_ws):
    later = time.time() + 5
    for pattern in ("data/d4morl/*/*.h5", "data/behavior/*/*", "results/rtg/*.json",
                    "results/models/*/*/*/*", "src/peda/**/*.py"):
        for f in smoke_ws.glob(pattern):
            os.utime(f, (later, later))
    assert scheduled(smoke_ws) == {}


@pytest.mark.slow
@needs_stages
def test_hyperparameter_change_reruns_that_method_only(smoke_ws):
    path = write_config(smoke_ws, "hp.yaml",
                        lambda c: c["method_params"]["bc_p"].update(hidden=48))
    assert scheduled(smoke_ws, "--configfile", path) == {
        "train_bc_p": 4, "evaluate_bc_p": 4, "tables": 1, "plots": 1, "curves": 1}


@pytest.mark.slow
@needs_stages
def test_collection_change_reruns_everything_downstream(smoke_ws):
    path = write_config(smoke_ws, "coll.yaml", lambda c: c["datasets"].update(seed=1))
    jobs = scheduled(smoke_ws, "--configfile", path)
    assert jobs == {"collect": 4, "variant": 4, "dataset_stats": 1, "fit_rtg": 4,
                    "train_morvs_p": 4, "train_bc_p": 4, "evaluate_morvs_p": 4,
                    "evaluate_bc_p": 4, "evaluate_behavior": 4, "tables": 1, "plots": 1,
                    "curves": 1}


@pytest.mark.slow
@needs_stages
def test_source_edit_reruns_its_rules_jobs(smoke_ws):
    rvs = smoke_ws / "src/peda/methods/rvs.py"
    original = rvs.read_text()
    rvs.write_text(original + "\n# an edit\n")
    try:
        assert scheduled(smoke_ws) == {"train_morvs_p": 4, "evaluate_morvs_p": 4,
                                       "tables": 1, "plots": 1, "curves": 1}
    finally:
        rvs.write_text(original)
    anchors = smoke_ws / "src/peda/anchors.py"       # the paper's numbers: tables only
    anchors.write_text(anchors.read_text() + "\n# an edit\n")
    assert scheduled(smoke_ws) == {"tables": 1}
    smk(smoke_ws)    # really rerun it; afterwards the run is complete again
    assert scheduled(smoke_ws) == {}


GATE_HOOK = """

# --- test hook (tests/test_workflow.py): block the first batch while the gate file exists
import time as _gate_time
from pathlib import Path as _GatePath

_GATE = _GatePath({gate!r})
_ungated_sample = BCLearner.sample


def _gated_sample(self, gen):
    _GATE.with_suffix(".entered").touch()
    while _GATE.exists():
        _gate_time.sleep(0.05)
    return _ungated_sample(self, gen)


BCLearner.sample = _gated_sample
"""


@pytest.mark.slow
@needs_stages
def test_killed_job_is_not_taken_as_complete(smoke_ws, tmp_path):
    plan = Plan.from_file(smoke_ws / "config/smoke.yaml", smoke_ws)
    _, ds = plan.train_jobs("bc_p")[0]
    outputs = [smoke_ws / f for f in plan.model_files("bc_p", ds)]
    saved = {f: f.read_bytes() for f in outputs}
    # The job blocks in its first training step until the gate is removed, so it is
    # provably running when it is killed, however fast the machine (no sleeps to tune).
    gate = tmp_path / "gate"
    gate.touch()
    bc = smoke_ws / "src/peda/methods/bc.py"
    original = bc.read_text()
    bc.write_text(original + GATE_HOOK.format(gate=str(gate)))
    try:
        proc = subprocess.Popen(
            [sys.executable, "-m", "snakemake", "--profile", "profiles/smoke", "--forcerun",
             "train_bc_p", "--", str(outputs[0].relative_to(smoke_ws))], cwd=smoke_ws,
            env=ws_env(smoke_ws), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True)
        deadline = time.time() + 300
        entered = gate.with_suffix(".entered")
        while time.time() < deadline and not entered.exists():
            assert proc.poll() is None, "snakemake ended before the job could be killed"
            time.sleep(0.1)
        assert entered.exists(), "the job never started training"
        # Snakemake deletes a job's old outputs right before it starts the job.
        assert not outputs[0].exists()
        os.killpg(proc.pid, signal.SIGKILL)      # snakemake and the job, mid-run
        proc.wait()
    finally:
        gate.unlink(missing_ok=True)
        bc.write_text(original)
    smk(smoke_ws, "--unlock")
    # As if the job had written its files and died before Snakemake saw it end:
    for f, data in saved.items():
        f.write_bytes(data)
    # Without rerun-incomplete Snakemake refuses to go on rather than trust the files...
    p = smk(smoke_ws, "-n", "--configfile", "config/smoke.yaml", check=False, profile=None)
    assert p.returncode != 0 and "IncompleteFilesException" in p.stdout + p.stderr
    # ... and with the profiles it reruns the job and everything after it.
    assert scheduled(smoke_ws) == {"train_bc_p": 1, "evaluate_bc_p": 1, "tables": 1,
                                   "plots": 1, "curves": 1}
    smk(smoke_ws)
    assert scheduled(smoke_ws) == {}


@pytest.mark.slow
@needs_stages
def test_report_lists_every_table_and_plot(smoke_ws, tmp_path):
    html = tmp_path / "report.html"
    smk(smoke_ws, "--report", str(html))
    text = html.read_text()
    expected = [f for d, ext in ((TABLES, ".csv"), (PLOTS, ".png"), (CURVES, ".png"),
                                 (DATASET_STATS, ".csv"), (DATASET_STATS, ".png"))
                for f in sorted((smoke_ws / d).glob("*" + ext))]
    assert len(expected) >= 4
    missing = [f.name for f in expected if f.name not in text]
    assert not missing, missing
    for category in ("Tables", "Plots", "Training", "Datasets"):
        assert category in text
    plan = Plan.from_file(smoke_ws / "config/smoke.yaml", smoke_ws)
    assert len(list((smoke_ws / CURVES).glob("*.png"))) == len(plan.train_jobs())


@pytest.mark.slow
@needs_stages
def test_throwaway_method_appears_in_the_tables(smoke_ws):
    throwaway_method(smoke_ws)
    try:
        # at the smoke config's budget (a method without an entry trains with its dataclass's)
        path = write_config(smoke_ws, "new.yaml", lambda c: (
            c["methods"].append("throwaway"),
            c["method_params"].update(throwaway={"steps": 20, "log_every": 5})))
        assert scheduled(smoke_ws, "--configfile", path) == {
            "train_throwaway": 4, "evaluate_throwaway": 4, "tables": 1, "plots": 1,
            "curves": 1}
        smk(smoke_ws, "--configfile", path)
        assert "Throwaway(P)" in (smoke_ws / TABLES / "tables.md").read_text()
        assert scheduled(smoke_ws, "--configfile", path) == {}
    finally:
        # Leave the shared workspace as the smoke run made it, so no other test depends on
        # running before this one: the method's files go, the smoke config's tables return.
        (smoke_ws / "src/peda/methods/throwaway.py").unlink(missing_ok=True)
        smk(smoke_ws)
    assert scheduled(smoke_ws) == {}


@pytest.mark.slow
@needs_stages
def test_dvc_repro_end_to_end(tmp_path):
    ws = make_workspace(tmp_path / "ws", envs=("MO-Swimmer-v2",), evaluate=True)
    # DVC runs its stages one at a time: one env and one method keep this test short
    # while every stage still runs.
    path = write_config(ws, "tiny.yaml", lambda c: (c.update(envs=["MO-Swimmer-v2"],
                                                             methods=["bc_p"])))
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    dvc_yaml = (ws / "dvc.yaml").read_text()
    run(ws, "git", "init", "-q")
    dvc(ws, "init", "-q")
    dvc(ws, "config", "core.analytics", "false")
    # A fresh clone: the preview lists every job before anything was made.
    plan = Plan.from_file(ws / path, ws)
    dry = dvc(ws, "repro", "--dry", "--force-downstream").stdout
    assert ran_stages(dry) == sorted(dvc_jobs(plan)) and "peda train --config" in dry
    # A plain `--dry` stops at the first stage whose input is not made yet: DVC 3.67 hashes
    # it for a run-cache lookup (docs/workflow.md "DVC"). Should this start to pass, DVC has
    # fixed it: drop the note and `--force-downstream` from the docs.
    plain = dvc(ws, "repro", "--dry", check=False)
    assert plain.returncode != 0 and "No such file or directory" in plain.stderr, plain.stderr
    assert "train_bc_p@MO-Swimmer-v2-expert-uniform" in dvc(ws, "status").stdout
    assert ran_stages(dvc(ws, "repro").stdout) == sorted(dvc_jobs(plan))
    for f in plan.eval_results((".json", ".npz")):
        assert (ws / f).is_file(), f
    assert "BC(P)" in (ws / TABLES / "tables.md").read_text()
    assert (ws / "dvc.lock").is_file()
    # `dvc metrics show` reads the tables' means, `dvc plots show` every declared plot.
    metrics = json.loads(dvc(ws, "metrics", "show", "--json").stdout)[""]
    assert "error" not in json.dumps(metrics), metrics
    share = metrics["data"][f"{TABLES}/metrics.json"]["data"]["hv_share_expert_uniform"]
    assert share["Swimmer"]["BC(P)"] > 0
    shown = json.loads(dvc(ws, "plots", "show", "--json", "-o", str(tmp_path / "p")).stdout)
    assert "errors" not in shown, shown["errors"]
    declared = []
    for p in dvc_plots(plan):
        name = p if isinstance(p, str) else next(iter(p))
        where = ws / name     # a directory (the training curves): each file is a plot
        declared += ([f.relative_to(ws).as_posix() for f in where.iterdir()]
                     if where.is_dir() else [name])
    assert any(name.startswith(f"{CURVES}/loss/") for name in declared)
    assert sorted(shown["data"]) == sorted(declared)
    for name, rendered in shown["data"].items():
        assert rendered and rendered[0]["type"] == ("image" if name.endswith(".png") else "vega")
        if rendered[0]["type"] == "vega":
            assert rendered[0]["content"]["data"]["values"], name
    run(ws, "git", "add", "-A")
    run(ws, "git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "run")

    def changed():
        out = dvc(ws, "status").stdout
        stages = {line.rstrip(":") for line in out.splitlines()
                  if line and not line.startswith((" ", "\t"))}
        return sorted(stages - {"Data and pipelines are up to date."})

    assert changed() == []
    later = time.time() + 5
    for f in list(ws.glob("data/**/*.h5")) + list(ws.glob("src/peda/**/*.py")):
        os.utime(f, (later, later))
    assert changed() == []
    cfg = yaml.safe_load((ws / path).read_text())
    cfg["method_params"]["bc_p"]["hidden"] = 48
    (ws / path).write_text(yaml.safe_dump(cfg, sort_keys=False))
    # The value lives in the config only: dvc.yaml is unchanged, DVC sees the edit.
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    assert (ws / "dvc.yaml").read_text() == dvc_yaml
    assert "method_params.bc_p.hidden" in dvc(ws, "params", "diff").stdout
    assert changed() == sorted(f"train_bc_p@{ds.env}-{ds.quality}-{ds.dist}"
                               for ds in plan.train_datasets())
    # The preview names exactly what the run then runs: the edited method's jobs and the
    # report built on them.
    dry = ran_stages(dvc(ws, "repro", "--dry", "--force-downstream").stdout)
    assert dry == sorted(j for j in dvc_jobs(plan) if j.split("@")[0] in
                         ("train_bc_p", "evaluate_bc_p", "tables", "plots", "curves"))
    assert ran_stages(dvc(ws, "repro").stdout) == dry
    assert changed() == []
    diff = json.loads(dvc(ws, "metrics", "diff", "--json").stdout)
    assert any("BC(P)" in key for key in diff[f"{TABLES}/metrics.json"]), diff
    tables = ws / "src/peda/report/tables.py"
    tables.write_text(tables.read_text() + "\n# an edit\n")
    assert changed() == ["curves", "plots", "tables"]   # both draw on the tables' helpers
