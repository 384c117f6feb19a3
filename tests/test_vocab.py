"""The vocabulary (peda.vocab) is the one declaration; everything else agrees with it."""

from pathlib import Path

import pytest
import yaml

from peda import vocab

REPO = Path(__file__).resolve().parents[1]


def test_every_label_table_covers_exactly_its_vocabulary():
    assert set(vocab.ENV_LABELS) == set(vocab.ENV_IDS)
    assert set(vocab.QUALITY_LABELS) == set(vocab.QUALITIES)
    assert set(vocab.DIST_LABELS) == set(vocab.DISTRIBUTIONS)
    assert vocab.MAIN_DISTRIBUTION in vocab.DISTRIBUTIONS
    assert vocab.dataset_label("expert", "uniform") == "High-H-Expert"
    assert vocab.dataset_label("amateur", "narrow") == "Low-H-Amateur"


def _enums(node, where="$"):
    if isinstance(node, dict):
        if isinstance(node.get("enum"), list):
            yield where, node["enum"]
        for k, v in node.items():
            yield from _enums(v, f"{where}.{k}")
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _enums(v, f"{where}[{i}]")


# Not ENV_IDS: an environment is a module (peda.envs.registry), so the schema lists none and
# the config check looks every id up in the registry (tests/test_workflow.py).
VOCABULARIES = {"QUALITIES": vocab.QUALITIES, "DISTRIBUTIONS": vocab.DISTRIBUTIONS,
                "VARIANTS": vocab.VARIANTS}


def test_schema_enums_are_the_vocabulary():
    """A schema is YAML read by Snakemake's validate, so it cannot import the vocabulary:
    every enum made only of one vocabulary's words must be that whole vocabulary, in order."""
    schemas = sorted((REPO / "workflow/schemas").glob("*.yaml"))
    seen = set()
    for path in schemas:
        for where, enum in _enums(yaml.safe_load(path.read_text())):
            for name, words in VOCABULARIES.items():
                if set(enum) <= set(words):
                    assert tuple(enum) == words, f"{path.name} {where}: {enum} is not {name}"
                    seen.add(name)
    assert seen == set(VOCABULARIES)  # the main schema names every one of them


def test_environment_ids_come_from_the_registry():
    from peda.envs import ENV_IDS, MAX_EPISODE_STEPS, TASKS, registry
    from peda.methods.data import HORIZON

    # The six D4MORL environments, in the paper's table order.
    assert vocab.ENV_IDS[:6] == ("MO-Ant-v2", "MO-HalfCheetah-v2", "MO-Hopper-v2",
                                 "MO-Hopper-v3", "MO-Swimmer-v2", "MO-Walker2d-v2")
    assert tuple(TASKS) == vocab.ENV_IDS == ENV_IDS == tuple(registry.ENVS)
    assert vocab.ENV_LABELS == {e: s.label for e, s in registry.ENVS.items()}
    assert vocab.ENV_LABELS["MO-Hopper-v3"] == "Hopper-3obj"
    assert MAX_EPISODE_STEPS == HORIZON == vocab.MAX_EPISODE_STEPS


def test_every_d4morl_environment_declares_the_papers_numbers():
    from peda import anchors
    from peda.behavior.report import target_share
    from peda.envs.models import asset_path

    d4morl = [e for e, s in anchors.ENVS.items() if s.module.startswith("peda.envs.d4morl.")]
    assert len(d4morl) == 6
    assert anchors.HV_SCALE["MO-Hopper-v3"] == 1e10 and anchors.SPARSITY_SCALE["MO-Swimmer-v2"] == 1
    for env in d4morl:
        assert 0 < target_share(env) < 1
        assert asset_path(env).endswith(".xml")
        for q in vocab.QUALITIES:
            assert anchors.paper_hypervolume(env, q) > 0
    assert anchors.paper_hypervolume("MO-Hopper-v2", "amateur", "MODT(P)") == 1.81e7


@pytest.mark.parametrize("parts", [
    ("MO-Hopper-v2", 50000, "expert", "uniform", None),
    ("MO-Ant-v2", 300, "amateur", "narrow", None),
    ("MO-Hopper-v3", 10, "expert", "narrow", "trimmed"),
    ("MO-Swimmer-v2", 10, "expert", "wide", "shattered"),
])
def test_dataset_names_round_trip(parts):
    name = vocab.dataset_name(*parts)
    parsed = vocab.parse_dataset_name(name)
    assert (parsed.env, parsed.n_traj, parsed.quality, parsed.dist, parsed.variant) == parts
    assert str(parsed) == name
    import re

    assert re.fullmatch(vocab.DATASET_NAME_PATTERN, name)
    assert bool(re.fullmatch(vocab.BASE_DATASET_PATTERN, name)) == (parts[-1] is None)


@pytest.mark.parametrize("bad", ["MO-Hopper-v2_expert_uniform", "MO-Hopper-v2_10_good_uniform",
                                 "MO-Foo-v0_10_expert_uniform", "MO-Hopper-v2_10_expert_flat",
                                 "MO-Hopper-v2_10_expert_uniform_holey", "x", ""])
def test_parse_rejects_names_outside_the_vocabulary(bad):
    with pytest.raises(ValueError, match="not a D4MORL dataset name"):
        vocab.parse_dataset_name(bad)


@pytest.mark.parametrize("args,msg", [
    (("MO-Foo-v0", 1, "expert", "uniform"), "unknown environment 'MO-Foo-v0'"),
    (("MO-Hopper-v2", 1, "novice", "uniform"), "unknown quality 'novice'"),
    (("MO-Hopper-v2", 1, "expert", "flat"), "unknown preference distribution 'flat'"),
    (("MO-Hopper-v2", 0, "expert", "uniform"), "n_traj must be a positive integer"),
    (("MO-Hopper-v2", 1, "expert", "uniform", "holey"), "unknown variant 'holey'"),
])
def test_dataset_name_rejects_values_outside_the_vocabulary(args, msg):
    with pytest.raises(ValueError, match=msg):
        vocab.dataset_name(*args)


@pytest.mark.parametrize("argv,flag", [
    (["collect", "--env", "MO-Hopper-v2", "--quality", "novice", "--dist", "uniform",
      "--n-traj", "2", "--seed", "0", "--out", "x.h5"], "--quality"),
    (["collect", "--env", "MO-Hopper-v2", "--quality", "expert", "--dist", "flat",
      "--n-traj", "2", "--seed", "0", "--out", "x.h5"], "--dist"),
    (["collect", "--env", "MO-Foo-v0", "--quality", "expert", "--dist", "uniform",
      "--n-traj", "2", "--seed", "0", "--out", "x.h5"], "--env"),
    (["variant", "--kind", "holey", "--dataset", "a.h5", "--out", "b.h5"], "--kind"),
    (["tables", "--envs", "MO-Hopper-v2", "--methods", "bc", "--dists", "flat"], "--dists"),
])
def test_cli_refuses_unknown_values_in_one_line(argv, flag, capsys, tmp_path, monkeypatch):
    from peda.cli import main

    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    assert f"argument {flag}: invalid choice" in err
    assert list(tmp_path.iterdir()) == []
