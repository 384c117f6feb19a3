"""The stage records of peda.workflow.stages: the config keys each resolver reads are the
DVC params (or the DAG's shape) the record declares, and a stage added as one record and
one function reaches the DVC stages, the plan's sources and the short ``--config`` form."""

from __future__ import annotations

import argparse
import dataclasses
import shlex
from pathlib import Path

import pytest
import yaml

from peda.workflow import dvc, stages
from peda.workflow.stages import collect_args, set_params, train_args
from peda.workflow.commands import SHORT_FORMS, resolved_args, short_call, short_command
from peda.workflow.plan import STAGE_SOURCES, Plan

ROOT = Path(__file__).resolve().parents[1]
CONFIGS = ["config/config.yaml", "config/smoke.yaml"]


class Recording(dict):
    """A config mapping that records the dotted key of every value read from it (a key
    asked for with ``get`` and absent is recorded too: its default is what was used; a
    mapping iterated over is read whole)."""

    def __init__(self, data, log, prefix=""):
        super().__init__(data)
        self._log, self._prefix = log, prefix

    def _value(self, key, value):
        dotted = f"{self._prefix}{key}"
        if isinstance(value, dict):
            return Recording(value, self._log, dotted + ".")
        self._log.add(dotted)
        return value

    def __getitem__(self, key):
        return self._value(key, dict.__getitem__(self, key))

    def get(self, key, default=None):
        if key in self:
            return self[key]
        self._log.add(f"{self._prefix}{key}")
        return default

    def __iter__(self):
        # Iterating (``dict.update`` of a layer, too) reads the whole mapping.
        if self._prefix:
            self._log.add(self._prefix[:-1])
        return dict.__iter__(self)

    def keys(self):
        return list(self)

    def items(self):
        return [(k, self[k]) for k in self]

    def values(self):
        return [self[k] for k in self]


def _covers(key: str, read: str) -> bool:
    return read == key or read.startswith(key + ".")


def reads(plan: Plan, st: stages.Stage, typed: dict) -> set[str]:
    """The config keys ``st``'s resolver reads for these typed arguments."""
    log: set[str] = set()
    plain = plan.config
    plan.config = Recording(plain, log)
    try:
        st.resolve(plan, **typed)
    finally:
        plan.config = plain
    return log


def mismatches(plan: Plan, st: stages.Stage, typed: dict) -> list[str]:
    """What separates the keys the resolver reads from those the record declares: every key
    read is a DVC param or a shape key of the record, and every DVC param is read (a shape
    key need not be: the main tables read the grid's, an ablation's tables their entry)."""
    read = reads(plan, st, typed)
    params = st.dvc_params(typed["method"]) if "method" in typed else st.dvc_params()
    out = [f"{st.name} reads {r}, which its record does not declare" for r in sorted(read)
           if not any(_covers(d, r) for d in [*params, *st.shape])]
    out += [f"{st.name} declares {d}, which its resolver does not read" for d in params
            if not any(_covers(d, r) for r in read)]
    return out


def jobs(plan: Plan, name: str) -> list[dict]:
    """Typed arguments of the stage's jobs for this config (every kind of job it has)."""
    ds = plan.train_datasets()
    if name in ("collect", "export_minari"):
        return [{"ds": d} for d in plan.collect_datasets()[:2]]
    if name == "variant":
        return [{"ds": d} for d in plan.variant_datasets()[:2]]
    if name in ("fit_rtg", "evaluate_behavior"):
        return [{"ds": d} for d in ds[:2]]
    if name in ("train", "evaluate"):
        runs = plan.train_jobs() + list(plan.extra_train_jobs()) + plan.ood_train_jobs()
        firsts = {m: d for m, d in reversed(runs)}       # each method once, the twins too
        return [{"method": m, "ds": d} for m, d in firsts.items()]
    if name == "train_behavior":
        return [{"env": e} for e in plan.envs]
    if name == "tables":
        return [{"ablation": None}] + [{"ablation": a} for a in plan.ablation_names]
    if name == "ood_report":
        return [{}] if plan.ood else []
    if name in ("fit_front", "ood_evaluate_behavior"):
        return [{"ds": d} for d in plan.ood_front_datasets()[:2]]
    if name == "ood_evaluate":
        runs = {m: d for m, d in reversed(plan.ood_runs())}    # each method once
        return [{"method": m, "ds": d} for m, d in runs.items()]
    return [{}]


@pytest.fixture(scope="module", params=CONFIGS)
def plan(request):
    return Plan.from_file(ROOT / request.param, ROOT)


def test_every_stage_declares_exactly_the_keys_its_resolver_reads(plan):
    checked = 0
    for st in stages.STAGES.values():
        for typed in jobs(plan, st.name):
            assert mismatches(plan, st, typed) == []
            checked += 1
    assert checked > len(stages.STAGES)


def test_a_key_missing_from_a_record_is_caught(plan):
    fit = stages.STAGES["fit_rtg"]
    typed = jobs(plan, "fit_rtg")[0]
    assert mismatches(plan, dataclasses.replace(fit, params=()), typed) == [
        "fit_rtg reads rtg.best_fraction, which its record does not declare",
        "fit_rtg reads rtg.fit_on, which its record does not declare"]
    extra = dataclasses.replace(fit, params=("rtg", "eval"))
    assert mismatches(plan, extra, typed) == [
        "fit_rtg declares eval, which its resolver does not read"]


def _generated_stages(plan):
    out = dict(dvc.dvc_stages(plan))
    out.update(dvc.dvc_ablation_stages(plan))
    if plan.ood:
        out.update(dvc.dvc_ood_stages(plan))
    return out


def test_dvc_params_are_the_records_keys_the_config_sets(plan):
    raw = yaml.safe_load((ROOT / plan.config_path).read_text())
    generated = _generated_stages(plan)
    assert generated
    for name, st in generated.items():
        record = stages.by_command(st["cmd"].split()[1])
        methods = st.get("matrix", {}).get("method") or [
            w for w in st["cmd"].split() if w in plan.all_method_names][:1]
        expected = [k for k in record.dvc_params(*methods) if dvc._present(raw, k)]
        got = st["params"][0][plan.config_path] if st.get("params") else []
        assert got == expected, name


def _toy_args(plan, ds):
    # The toy stage's function: the selection in, its command's typed arguments out.
    return {"dataset": ds.path, "seed": plan.config["datasets"]["seed"]}


def _toy_select(plan, sel):
    return {"ds": plan.dataset(sel["dataset"], ("train",))}


def toy_record():
    """The whole of the toy stage besides its function: one record."""
    return stages.Stage("toy_count", ("dataset",), _toy_select, _toy_args, ("vocab.py",),
                        params=("datasets.seed",), inputs=("data/d4morl/{env}/{dataset}.h5",),
                        outputs=("results/toy/{dataset}.json",))


@pytest.fixture
def toy_stage():
    st = stages.register(toy_record())
    yield st
    stages.unregister("toy_count")


def test_a_new_stage_is_one_record_and_one_function(toy_stage):
    plan = Plan.from_file(ROOT / "config/smoke.yaml", ROOT)
    ds = plan.train_datasets()[0]
    assert mismatches(plan, toy_stage, {"ds": ds}) == []

    assert "toy-count" in SHORT_FORMS
    argv = ["toy-count", "--config", str(ROOT / "config/smoke.yaml"), "--dataset", ds.name]
    seed = plan.config["datasets"]["seed"]
    assert short_call(argv) == ("toy-count", {"dataset": ds.path, "seed": seed})
    assert resolved_args("toy-count", plan, dataset=ds.name) == f"--dataset {ds.path} --seed {seed}"
    assert STAGE_SOURCES["toy_count"] == ["vocab.py"]
    assert plan.sources("toy_count") == ["src/peda/vocab.py"]

    made = dvc.dvc_stages(plan)["toy_count"]
    assert made["cmd"] == short_command("toy-count", plan.config_path, dataset=dvc.NAME)
    assert made["matrix"] == {"env": "${envs}", "quality": "${datasets.qualities}",
                              "dist": "${datasets.dists}"}
    assert made["deps"] == ["src/peda/vocab.py", dvc.DATASET]
    assert made["params"] == [{plan.config_path: ["datasets.seed"]}]
    assert made["outs"] == ["results/toy/" + dvc.NAME + ".json"]
    assert "toy_count" in yaml.safe_load(dvc.dvc_yaml(plan))["stages"]


def test_a_new_stage_gets_its_snakemake_rule(toy_stage):
    # Snakemake in a process where the toy record is registered (as a plugin module would
    # register it): the workflow makes its rule from the record alone.
    import subprocess
    import sys

    plan = Plan.from_file(ROOT / "config/smoke.yaml", ROOT)
    ds = plan.train_datasets()[0]
    target = f"results/toy/{ds.name}.json"
    code = ("import sys; sys.path.insert(0, sys.argv[1]); import test_stages; "
            "from peda.workflow import stages; stages.register(test_stages.toy_record()); "
            "from snakemake.cli import main; sys.argv = ['snakemake', *sys.argv[2:]]; main()")
    p = subprocess.run([sys.executable, "-c", code, str(ROOT / "tests"), "-n", "-p", "-F",
                        "--nolock", "--workflow-profile", "none", "--cores", "1",
                        "--configfile", "config/smoke.yaml", "--", target],
                       cwd=ROOT, capture_output=True, text=True, timeout=600)
    out = p.stdout + p.stderr
    assert p.returncode == 0, out[-3000:]
    block = out[out.index("rule toy_count:"):].split("\n\n")[0]
    assert f"input: {ds.path}, src/peda/vocab.py" in block, block
    assert f"output: {target}" in block and f"log: logs/toy_count/{ds.name}.log" in block
    assert f"benchmark: logs/benchmarks/toy_count/{ds.name}.tsv" in block
    assert (f"peda toy-count --config config/smoke.yaml --dataset {ds.name} > "
            f"logs/toy_count/{ds.name}.log 2>&1") in block, block
    assert "rule collect:" in out     # its input is the main grid's dataset


def test_a_stage_without_a_command_is_one_line(toy_stage, capsys):
    from peda.cli import main

    plan = Plan.from_file(ROOT / "config/smoke.yaml", ROOT)
    argv = ["toy-count", "--config", str(ROOT / "config/smoke.yaml"), "--dataset",
            plan.train_datasets()[0].name]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err == ("peda toy-count: error: stage toy-count has no command (a module of "
                   "peda.cli.STAGE_MODULES adds it)\n")


def test_a_dataset_the_config_does_not_make_is_one_line(toy_stage):
    from peda.workflow.config import ConfigError

    argv = ["toy-count", "--config", str(ROOT / "config/smoke.yaml"), "--dataset",
            "MO-Hopper-v2_7_expert_uniform"]
    with pytest.raises(ConfigError, match="MO-Hopper-v2_7_expert_uniform is not made by"):
        short_call(argv)


def test_the_toy_stage_is_gone_after_unregistering():
    assert "toy_count" not in stages.STAGES and "toy-count" not in SHORT_FORMS


# --- the short form calls the stage with typed arguments -------------------------------
def _same_arguments(plan, st, values, parser) -> None:
    """The namespace the short form gives the stage is the one its parser gives for the full
    flags written from the same values (the training overrides: the same method config)."""
    from peda.cli import stage_namespace

    typed = stage_namespace(parser, values)
    parsed = parser.parse_args(shlex.split(stages.flags(values)))
    if st.name == "train":
        from peda.methods import get_method

        spec = get_method(values["method"])
        assert isinstance(typed.overrides, dict)
        assert spec.make_config(typed.overrides) == spec.make_config(parsed.overrides)
        typed.overrides = parsed.overrides
    assert vars(typed) == vars(parsed), st.name


def test_the_short_form_gives_each_stage_what_its_full_flags_give(plan):
    from peda.cli import build_parser

    parsers = build_parser().stage_parsers
    checked = set()
    for st in stages.STAGES.values():
        for typed in jobs(plan, st.name):
            _same_arguments(plan, st, st.resolve(plan, **typed), parsers[st.cli_command])
            checked.add(st.name)
    # smoke.yaml has no ood: block
    assert checked >= set(stages.STAGES) - {"ood_report", "fit_front", "ood_evaluate",
                                            "ood_evaluate_behavior"}


def test_the_short_form_calls_the_stage_with_the_resolved_values(monkeypatch):
    """`peda train --config C ...` hands the train command the values the resolver made
    (the hyperparameters as a typed mapping): no command line is written and parsed."""
    import peda.cli
    import peda.training.cli

    plan = Plan.from_file(ROOT / "config/smoke.yaml", ROOT)
    ds = plan.train_datasets()[0]
    want = train_args(plan, "bc_p", ds)
    got = []
    monkeypatch.setattr(peda.training.cli, "_cli_train", lambda args: got.append(args) or 0)
    built = peda.cli.build_parser

    def no_reparse(*a, **k):
        raise AssertionError("the stage's flags were parsed again")

    def parser_without_reparse():
        p = built()
        monkeypatch.setattr(p.stage_parsers["train"], "parse_known_args", no_reparse)
        return p

    monkeypatch.setattr(peda.cli, "build_parser", parser_without_reparse)
    monkeypatch.setattr(shlex, "split", no_reparse)
    assert peda.cli.main(["train", "--config", str(ROOT / "config/smoke.yaml"), "--method",
                          "bc_p", "--dataset", ds.name]) == 0
    (args,) = got
    assert {k: getattr(args, k) for k in want} == want
    assert args.overrides == set_params(plan, "bc_p", ds.env, ds.quality) == {
        "steps": 20, "hidden": 64, "dropout": 0.0, "lr": 0.001, "warmup_steps": 20,
        "log_every": 5}
    assert args.seeds == [0] and args.threads == plan.threads("train")
    assert args.command == "train" and args.seed == 0    # the defaults of the flags left out


def test_a_value_outside_a_flags_choices_is_one_line():
    from peda.cli import build_parser, stage_namespace
    from peda.errors import CLIError

    parser = build_parser().stage_parsers["collect"]
    plan = Plan.from_file(ROOT / "config/smoke.yaml", ROOT)
    values = collect_args(plan, plan.collect_datasets()[0])
    with pytest.raises(CLIError, match=r"argument --quality: invalid choice: 'great'"):
        stage_namespace(parser, {**values, "quality": "great"})
    with pytest.raises(CLIError, match="has no flag for the argument 'colour'"):
        stage_namespace(parser, {**values, "colour": "red"})
    assert isinstance(stage_namespace(parser, values), argparse.Namespace)


def test_every_stage_has_its_threads_and_resources_keys():
    # A rule takes its stage's `threads:` / `resources:` entries; the schema offers exactly
    # the stages there are (plus `default`), so none is missing and none is stale.
    from peda.workflow.config import load_schema

    props = load_schema(ROOT)["properties"]
    assert set(props["threads"]["properties"]) == set(stages.STAGES)
    assert set(props["resources"]["properties"]) == {"every_stage", *stages.STAGES}


def test_a_workflow_only_command_without_a_config_says_how_to_call_it(capsys):
    """``peda ood-evaluate`` runs ``peda evaluate`` under the ood target's protocol and has
    no parser of its own: without ``--config`` it is one line naming both forms."""
    from peda.cli import main

    assert main(["ood-evaluate", "--help"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "peda ood-evaluate --config CONFIG --method METHOD" in err[0]
    assert "call `peda evaluate`" in err[0]
    assert main(["nope-stage"]) == 2            # an unknown command: argparse's own error
    assert "invalid choice" in capsys.readouterr().err
