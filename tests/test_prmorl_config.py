"""config/prmorl.yaml: the default config plus PRMORL, an overlay (`extends:`) of
config/config.yaml; and `extends:` itself: how an overlay merges over its base, its errors,
and that after a default run the PRMORL config reruns no job of the other methods (each
job's resolved flags are what Snakemake compares, docs/workflow.md)."""

from __future__ import annotations

import copy
from pathlib import Path

import pytest
import yaml

from peda.workflow.commands import resolved_args
from peda.workflow.config import ConfigError, load_schema, read_config_file, validate_config
from peda.workflow.dvc import dvc_yaml
from peda.workflow.plan import Plan
from peda.methods.prmorl import PRMORLConfig

REPO = Path(__file__).resolve().parents[1]
PRMORL_METHODS = ["prmorl", "prmorl_nofilter", "prmorl_noadapt"]


def _load(name: str) -> dict:
    return read_config_file(REPO / "config" / name)


@pytest.fixture(scope="module")
def plans():
    return (Plan.from_file(REPO / "config/config.yaml", REPO),
            Plan.from_file(REPO / "config/prmorl.yaml", REPO))


def test_prmorl_config_is_the_default_plus_prmorl():
    with open(REPO / "config/prmorl.yaml") as f:
        raw = yaml.safe_load(f)
    # It says only what it changes: the method list and PRMORL's budgets.
    assert raw.pop("extends") == "config.yaml"
    assert set(raw) == {"methods", "method_params"}
    assert set(raw["method_params"]) == set(PRMORL_METHODS)
    default, prmorl = _load("config.yaml"), _load("prmorl.yaml")
    assert prmorl["methods"] == default["methods"] + PRMORL_METHODS
    rest = copy.deepcopy(prmorl)
    rest["methods"] = default["methods"]
    for m in PRMORL_METHODS:
        rest["method_params"].pop(m)
    assert rest == default


def test_prmorl_ablations_train_with_the_full_methods_values():
    # The ablations differ from PRMORL only in their registration's fixed values.
    params = _load("prmorl.yaml")["method_params"]
    assert all(params[m] == params["prmorl"] for m in PRMORL_METHODS)
    assert params["prmorl"]["steps"] < PRMORLConfig().steps   # CPU-sized, not the paper's


def test_prmorl_config_is_valid(plans):
    _, plan = plans
    assert plan.config_path == "config/prmorl.yaml"
    for m in PRMORL_METHODS:
        assert m in plan.method_names
        assert plan.sources("train", m) and plan.sources("evaluate", m)


def test_prmorl_config_leaves_the_other_jobs_unchanged(plans):
    default, prmorl = plans
    datasets = [ds.name for ds in default.train_datasets()]
    assert datasets == [ds.name for ds in prmorl.train_datasets()]
    for stage in ("fit-rtg", "evaluate-behavior"):
        for name in datasets:
            assert resolved_args(stage, default, dataset=name) == \
                resolved_args(stage, prmorl, dataset=name), (stage, name)
    for name in [ds.name for ds in default.collect_datasets()]:
        assert resolved_args("collect", default, dataset=name) == \
            resolved_args("collect", prmorl, dataset=name)
    for stage in ("train", "evaluate"):
        for method in default.method_names:
            for name in datasets:
                assert resolved_args(stage, default, method=method, dataset=name) == \
                    resolved_args(stage, prmorl, method=method, dataset=name), \
                    (stage, method, name)
    # The tables read the new methods' results, so that job does rerun.
    assert resolved_args("tables", default) != resolved_args("tables", prmorl)


def test_prmorl_jobs_are_the_new_ones(plans):
    default, prmorl = plans
    new = set(prmorl.train_jobs()) - set(default.train_jobs())
    assert {m for m, _ in new} == set(PRMORL_METHODS)
    assert len(new) == len(PRMORL_METHODS) * len(default.train_datasets())


def test_schema_rejects_an_unknown_prmorl_key():
    cfg = _load("prmorl.yaml")
    cfg["method_params"]["prmorl"] = {"stepz": 10}
    with pytest.raises(ConfigError, match="stepz"):
        Plan(validate_config(cfg, load_schema(REPO)), REPO)


# --- extends: ---------------------------------------------------------------------------
def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_extends_merges_mappings_and_replaces_lists(tmp_path):
    _write(tmp_path / "base.yaml", "a: {x: 1, y: [1, 2]}\nb: [1, 2]\nc: 3\n")
    _write(tmp_path / "mid.yaml", "extends: base.yaml\na: {y: [3]}\nc: 4\n")
    top = _write(tmp_path / "top.yaml", "extends: mid.yaml\na: {z: 5}\nb: []\n")
    assert read_config_file(top) == {"a": {"x": 1, "y": [3], "z": 5}, "b": [], "c": 4}


def test_extends_is_relative_to_the_overlay(tmp_path, monkeypatch):
    (tmp_path / "sub").mkdir()
    _write(tmp_path / "sub" / "base.yaml", "seeds: [7]\n")
    top = _write(tmp_path / "sub" / "top.yaml", "extends: base.yaml\n")
    monkeypatch.chdir(REPO)
    assert read_config_file(top) == {"seeds": [7]}


@pytest.mark.parametrize("files, match", [
    ({"top.yaml": "extends: nothere.yaml\n"}, r"extends names 'nothere.yaml'.*not a file"),
    ({"top.yaml": "extends: 3\n"}, r"extends must be a config file's path, got 3"),
    ({"top.yaml": "extends: a.yaml\n", "a.yaml": "extends: top.yaml\n"}, r"extends itself"),
    ({"top.yaml": "extends: top.yaml\n"}, r"extends itself"),
    ({"top.yaml": "extends: a.yaml\n", "a.yaml": "[1, 2]\n"}, r"a.yaml: config must be a mapping"),
])
def test_extends_errors_name_the_file(tmp_path, files, match):
    for name, text in files.items():
        _write(tmp_path / name, text)
    with pytest.raises(ConfigError, match=match):
        read_config_file(tmp_path / "top.yaml")


def test_an_overlay_is_validated_after_the_merge(tmp_path):
    _write(tmp_path / "config.yaml", (REPO / "config/config.yaml").read_text())
    bad = _write(tmp_path / "mine.yaml", "extends: config.yaml\nmethod_params: {bc_p: {stepz: 3}}\n")
    with pytest.raises(ConfigError, match=r"mine.yaml: .*stepz"):
        Plan.from_file(bad, REPO)
    ok = _write(tmp_path / "ok.yaml", "extends: config.yaml\nseeds: [0]\n")
    plan = Plan.from_file(ok, REPO)
    assert plan.seeds == [0] and plan.method_names == _load("config.yaml")["methods"]


def test_dvc_refuses_an_overlay(plans):
    _, prmorl = plans
    with pytest.raises(ConfigError, match="extends 'config.yaml': DVC reads"):
        dvc_yaml(prmorl)
