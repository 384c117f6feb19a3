"""Bad values of each key type, on every key: one line naming the key, exit status 2.

Every field of every method config dataclass (one registered method per config class, as
``peda train --set KEY=VALUE``) and every key the workflow and budget-study schemas declare
(as ``peda check-config`` / ``peda budget-study`` on a config holding that value) is given
the bad values of its type, :data:`tests.fault_catalogue.BAD_VALUES`, and the values out of
its range; each run is ``peda.cli.main`` in process. tests/test_fault_harness.py runs one
key of each type through the real command line (docs/faults.md, "The fault campaign").
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
import typing
from pathlib import Path

import pytest
import yaml

from peda.cli import main
from tests import fault_catalogue as C

REPO = Path(__file__).resolve().parents[1]

#: Int fields whose 0 means "off" or "the default" (their docstrings say so): only -1 is
#: out of their range.
ZERO_MEANS_OFF = {"warmup_steps", "checkpoint_every", "bc_steps", "adapt_rounds"}
#: Float fields that may be negative (a logarithm).
NEGATIVE_OK = {"init_log_alpha"}


def _one_line(capsys, rc: int, key: str, prog: str) -> str:
    err = capsys.readouterr().err
    lines = [ln for ln in err.splitlines() if ln.strip()]
    assert rc == 2 and len(lines) == 1, (key, rc, err)
    assert lines[0].startswith(f"peda {prog}: error: "), lines[0]
    return lines[0]


# --- method config fields -------------------------------------------------------------------

def _method_per_config_class() -> dict:
    from peda.methods.registry import discover

    out = {}
    for name, spec in sorted(discover().items()):
        out.setdefault(spec.config_cls, name)
    return out


def _field_cases():
    """(method, key, text of the bad value) for every field of one method per config class."""
    from peda.methods import get_method

    cases = []
    for cls, method in _method_per_config_class().items():
        hints = typing.get_type_hints(cls)
        for f in dataclasses.fields(cls):
            kind = C.type_of(hints[f.name], choice=isinstance(f.default, str))
            values = list(C.BAD_VALUES[kind])
            if kind == "int":
                values += [-1] if f.name in ZERO_MEANS_OFF else [0, -1]
            elif kind == "float" and f.name not in NEGATIVE_OK:
                values.append(-1.0)
            fixed = get_method(method).fixed
            for v in values:
                if f.name in fixed and str(v) == str(fixed[f.name]):
                    continue
                cases.append((method, f.name, C.set_text(v)))
    return cases


FIELD_CASES = _field_cases()


@pytest.fixture(scope="module")
def inputs(tmp_path_factory):
    """A 4-trajectory Swimmer dataset and its RTG regressor (every method trains on it)."""
    from peda import datasets as D
    from tests.test_methods import synthetic_dataset

    d = tmp_path_factory.mktemp("inputs")
    ds = synthetic_dataset(C.SWIMMER, n_traj=4, T=20, seed=3)
    ds.meta.update(quality="expert", dist="uniform")
    D.save(ds, d / "data.h5")
    assert main(["fit-rtg", "--dataset", str(d / "data.h5"), "--out", str(d / "rtg.json")]) == 0
    return d


@pytest.mark.parametrize("method,key,text", FIELD_CASES,
                         ids=[f"{m}-{k}={t}" for m, k, t in FIELD_CASES])
def test_a_bad_method_config_value_is_one_line_naming_the_key(method, key, text, inputs,
                                                               tmp_path, capsys):
    out = tmp_path / "model"
    rc = main(["train", "--method", method, "--dataset", str(inputs / "data.h5"), "--rtg",
               str(inputs / "rtg.json"), "--out", str(out), "--device", "cpu",
               "--no-progress", "--set", f"{key}={text}"])
    line = _one_line(capsys, rc, key, "train")
    assert re.search(rf"\b{key}\b", line), line
    assert not out.exists(), "the refused run wrote its output directory"


def test_every_config_class_and_type_is_swept():
    """The sweep reaches every config class and every key type of theirs."""
    from peda.methods.registry import discover

    classes = {spec.config_cls for spec in discover().values()}
    assert set(_method_per_config_class()) == classes
    swept = {(m, k) for m, k, _ in FIELD_CASES}
    for cls, method in _method_per_config_class().items():
        assert {(method, f.name) for f in dataclasses.fields(cls)} <= swept, cls
    assert {C.type_of(typing.get_type_hints(c)[f.name], isinstance(f.default, str))
            for c in classes for f in dataclasses.fields(c)} == {"float", "int", "bool", "enum"}


# --- workflow and budget-study config keys --------------------------------------------------

def _schema(name: str) -> dict:
    return yaml.safe_load((REPO / "workflow" / "schemas" / name).read_text())


def _key_cases(schema: dict, env: str):
    """(dotted key, path of keys, bad value) for every leaf key the schema declares."""
    cases = []
    for path, node in C.schema_leaves(schema):
        path = tuple(env if p == C.ANY_KEY else p for p in path)
        dotted = ".".join(path)
        for v in C.bad_values_of(node):
            cases.append((dotted, path, v))
    return cases


def _put(cfg: dict, path: tuple, value) -> dict:
    cfg = copy.deepcopy(cfg)
    d = cfg
    for p in path[:-1]:
        d = d.setdefault(p, {})
    d[path[-1]] = value
    return cfg


def _ids(cases):
    return [f"{k}={v!r}" for k, _, v in cases]


SMOKE = yaml.safe_load((REPO / "config" / "smoke.yaml").read_text())
CONFIG_CASES = _key_cases(_schema("config.schema.yaml"), SMOKE["envs"][0])
STUDY = {**C.STUDY, "out": "study-out"}
STUDY_CASES = _key_cases(_schema("budget.schema.yaml"), C.SWIMMER)


@pytest.mark.parametrize("key,path,value", CONFIG_CASES, ids=_ids(CONFIG_CASES))
def test_a_bad_workflow_config_value_is_one_line_naming_the_key(key, path, value, tmp_path,
                                                                monkeypatch, capsys):
    monkeypatch.chdir(REPO)
    cfg = tmp_path / "config.yaml"
    cfg.write_text(yaml.safe_dump(_put(SMOKE, path, value)))
    line = _one_line(capsys, main(["check-config", "--config", str(cfg)]), key,
                     "check-config")
    assert key in line and str(cfg) in line, line


@pytest.mark.parametrize("key,path,value", STUDY_CASES, ids=_ids(STUDY_CASES))
def test_a_bad_budget_study_value_is_one_line_naming_the_key(key, path, value, tmp_path,
                                                             monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    cfg = tmp_path / "study.yaml"
    cfg.write_text(yaml.safe_dump(_put(STUDY, path, value)))
    line = _one_line(capsys, main(["budget-study", "--config", str(cfg), "--out", "o"]), key,
                     "budget-study")
    assert key in line and str(cfg) in line, line
    assert not (tmp_path / "o").exists()


def test_every_schema_key_type_is_swept():
    """The sweep reaches the schemas' keys of every type, the sections most of them live in,
    and a key of each range kind."""
    kinds = {C.kind_of(node) for schema in ("config.schema.yaml", "budget.schema.yaml")
             for _, node in C.schema_leaves(_schema(schema))}
    assert kinds == {"float", "int", "bool", "enum", "list", "str"}
    keys = {k for k, _, _ in CONFIG_CASES}
    assert {"eval.episodes", "datasets.n_traj", "rtg.best_fraction", "train.resume",
            "eval.aggregate", "seeds", "threads.train", "slurm.max_runtime",
            f"eval.divisions_by_env.{SMOKE['envs'][0]}"} <= keys
    assert ("rtg.best_fraction", ("rtg", "best_fraction"), 0) in CONFIG_CASES
    assert any(k == "plateau_fraction" and isinstance(v, float) and math.isnan(v)
               for k, _, v in STUDY_CASES)
