"""The three hyperparameter layers (peda.workflow.config.hyperparameter_layers): what
``peda check-config --show`` prints for every training job of every shipped config is what
the job's ``peda train --config ...`` trains with, and each value's layer is the method's
config dataclass, its ``method_params`` entry or its ``method_env_params`` entry."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from peda.methods import get_method
from peda.workflow.plan import Plan
from peda.workflow import config as pw
from peda.workflow.cli import show_hyperparameters, training_jobs
from peda.workflow.commands import short_call

REPO = Path(__file__).resolve().parents[1]
CONFIGS = sorted(p.name for p in (REPO / "config").glob("*.yaml"))


def test_every_shipped_config_is_checked():
    assert {"config.yaml", "smoke.yaml", "paper.yaml", "prmorl.yaml"} <= set(CONFIGS)


def _printed(text: str) -> dict[tuple[str, str], tuple[dict, dict[str, tuple[str, str]]]]:
    """``--show``'s output -> {(method, dataset): (fixed, {key: (value, layer)})}."""
    jobs: dict = {}
    rows = None
    for line in text.splitlines():
        if not line.strip():
            continue
        if not line.startswith(" "):
            head, _, fixed = line.partition(" (target ")
            method, _, dataset = head.partition(" on ")
            fixed = fixed.split("fixed by the method: ", 1)[1].rstrip(")")
            rows = {}
            jobs[(method, dataset)] = (dict(kv.split("=") for kv in fixed.split(", ")), rows)
        else:
            key, value, layer = line.split()
            rows[key] = (value, layer)
    return jobs


def _text(v) -> str:
    return ("true" if v else "false") if isinstance(v, bool) else str(v)


@pytest.mark.parametrize("name", CONFIGS)
def test_show_prints_what_each_job_trains_with_and_its_layer(name, monkeypatch):
    monkeypatch.chdir(REPO)
    path = f"config/{name}"
    plan = Plan.from_file(path, REPO)
    printed = _printed(show_hyperparameters(plan))
    jobs = training_jobs(plan)
    assert len(printed) == len(jobs) == len({(m, ds.name) for m, ds, _ in jobs})
    assert len(jobs) == (len(plan.train_jobs()) + len(plan.extra_train_jobs())
                         + len(plan.ood_train_jobs()))
    for method, ds, _ in jobs:
        spec = get_method(method)
        # What the job's command (`peda train --config C --method M --dataset D`) builds:
        # the typed arguments of its short form, then the trainer's make_config.
        stage, args = short_call(["train", "--config", path, "--method", method,
                                  "--dataset", ds.name])
        trained = spec.make_config(args["overrides"]).to_dict()
        fixed, rows = printed[(method, ds.name)]
        assert fixed == {k: _text(v) for k, v in spec.fixed.items()}
        assert set(rows) == set(trained) - set(spec.fixed), (method, ds.name)
        assert all(_text(trained[k]) == rows[k][0] for k in rows), (method, ds.name)
        assert all(trained[k] == v for k, v in spec.fixed.items())
        # Each value is its layer's: the dataclass default, or the strongest entry setting it.
        base = pw.vector_rtg_base(method) or method
        layers = dict(pw.hyperparameter_layers(plan.config, method, ds.env, ds.quality))
        allowed = {pw.DATACLASS_LAYER, f"method_params.{base}",
                   f"method_env_params.{base}.{ds.env}",
                   f"method_env_params.{base}.{ds.env}.{ds.quality}"}
        default = spec.config_cls().to_dict()
        for key, (_, layer) in rows.items():
            assert layer in allowed, (method, ds.name, key, layer)
            setters = [w for w, entry in layers.items() if key in entry]
            if layer == pw.DATACLASS_LAYER:
                assert not setters and trained[key] == default[key], (method, ds.name, key)
            else:
                assert setters[-1] == layer and trained[key] == layers[layer][key]


def test_the_layers_win_in_order_and_the_quality_entry_only_on_its_data():
    cfg = {"method_params": {"bc_p": {"steps": 10, "hidden": 32, "lr": 0.01}},
           "method_env_params": {"bc_p": {"MO-Hopper-v2": {"steps": 20, "hidden": 48,
                                                           "amateur": {"steps": 30}}}}}
    conf, layer = pw.job_hyperparameters(cfg, "bc_p", "MO-Hopper-v2", "amateur")
    assert (conf.steps, conf.hidden, conf.lr, conf.dropout) == (30, 48, 0.01, 0.1)
    assert layer["steps"] == "method_env_params.bc_p.MO-Hopper-v2.amateur"
    assert layer["hidden"] == "method_env_params.bc_p.MO-Hopper-v2"
    assert layer["lr"] == "method_params.bc_p" and layer["dropout"] == pw.DATACLASS_LAYER
    assert "use_pref" not in layer                    # the registration's, not a layer's
    expert, _ = pw.job_hyperparameters(cfg, "bc_p", "MO-Hopper-v2", "expert")
    other, _ = pw.job_hyperparameters(cfg, "bc_p", "MO-Ant-v2", "amateur")
    assert (expert.steps, other.steps, other.hidden) == (20, 10, 32)
    # A 1-dim RTG twin trains with its vector-RTG method's entries.
    twin, layer = pw.job_hyperparameters({"method_params": {"morvs_p": {"steps": 7}}},
                                         "morvs_p_1d", "MO-Hopper-v2", "expert")
    assert twin.steps == 7 and twin.scalar_rtg and layer["steps"] == "method_params.morvs_p"


def test_paper_config_states_appendix_e_steps():
    plan = Plan.from_file(REPO / "config/paper.yaml", REPO)
    steps = {"MO-Ant-v2": 20_000, "MO-HalfCheetah-v2": 80_000, "MO-Hopper-v2": 400_000,
             "MO-Hopper-v3": 400_000, "MO-Swimmer-v2": 260_000, "MO-Walker2d-v2": 360_000}
    for m in ("modt_p", "modt", "modt_p_1d"):
        for env, n in steps.items():
            conf, layer = pw.job_hyperparameters(plan.config, m, env, "expert")
            assert conf.steps == n
            assert {k for k, v in layer.items() if v != pw.DATACLASS_LAYER} == {"steps"}
    for m in ("morvs_p", "bc", "cql_p"):
        conf, layer = pw.job_hyperparameters(plan.config, m, "MO-Hopper-v2", "amateur")
        assert set(layer.values()) == {pw.DATACLASS_LAYER} and conf.steps == 200_000


@pytest.mark.parametrize("name", CONFIGS)
def test_configs_have_no_yaml_anchors_aliases_or_merge_keys(name):
    text = (REPO / "config" / name).read_text()
    for token in yaml.scan(text, Loader=yaml.SafeLoader):
        assert not isinstance(token, (yaml.AnchorToken, yaml.AliasToken)), \
            f"{name}:{token.start_mark.line + 1}: YAML anchor or alias"
        assert not (isinstance(token, yaml.ScalarToken) and token.plain and token.value == "<<"), \
            f"{name}:{token.start_mark.line + 1}: YAML merge key"


def test_the_anchor_check_sees_anchors_and_merge_keys():
    bad = "a: &x {steps: 1}\nb: *x\nc: {<<: *x, hidden: 2}\n"
    kinds = [type(t) for t in yaml.scan(bad, Loader=yaml.SafeLoader)]
    assert yaml.AnchorToken in kinds and yaml.AliasToken in kinds
    assert any(isinstance(t, yaml.ScalarToken) and t.value == "<<"
               for t in yaml.scan(bad, Loader=yaml.SafeLoader))


def test_a_removed_profile_key_is_an_unknown_key():
    cfg = pw.read_config_file(REPO / "config/config.yaml")
    cfg["train"]["profile"] = "paper"
    with pytest.raises(pw.ConfigError, match=r"unknown config key train\.profile"):
        pw.validate_config(cfg, pw.load_schema(REPO))
