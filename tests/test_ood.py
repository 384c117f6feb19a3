"""Out-of-distribution evaluation on the dataset variants (peda.ood, config ``ood:``, the
``ood`` target): the removed bands, RD, the tables from hand-made results, the config block
and a Snakemake dry run on a tiny config."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from peda import ood
from peda.workflow.config import ConfigError, load_schema, validate_config
from peda.workflow.dvc import OOD_DVC, dvc_ood_yaml
from peda.workflow.layout import TABLES, DatasetId
from peda.workflow.plan import Plan
from peda.workflow.stages import flags, ood_report_args
from tests.test_workflow import REPO, make_workspace, scheduled, write_config

TOY_OOD = {"envs": ["MO-Swimmer-v2"], "qualities": ["expert"], "methods": ["bc_p"]}


# --- RD -----------------------------------------------------------------------------------
def test_return_deviation_hand_computed():
    prefs = np.array([[0.0, 1.0], [0.25, 0.75], [0.5, 0.5], [0.75, 0.25], [1.0, 0.0]])
    ref = np.array([[0.0, 10.0], [2.0, 8.0], [4.0, 6.0], [6.0, 4.0], [8.0, 2.0]])
    got = ref.copy()
    got[1] = [2.0 + 4.0, 8.0 - 3.0]     # in band: dx / 8 = 0.5, dy / 8 = -0.375 -> 0.625
    got[4] = [0.0, 0.0]                 # outside every band: ignored
    # B's ranges: 8 and 8; band [0.2, 0.5] holds points 1 (0.625) and 2 (0)
    rd = ood.return_deviation(prefs, got, prefs, ref, [(0.2, 0.5)])
    assert rd == pytest.approx((0.625 + 0.0) / 2)
    assert math.isnan(ood.return_deviation(prefs, got, prefs, ref, [(0.3, 0.4)]))
    with pytest.raises(ood.OODError, match="different lattices"):
        ood.return_deviation(prefs, got, prefs[::-1], ref, [(0.2, 0.5)])


# --- bands --------------------------------------------------------------------------------
def test_removed_bands_from_a_variant_of_a_tiny_dataset():
    from peda.variants import removed_ranges, variant_indices

    n = 20
    w0 = (np.arange(n) / (n - 1))[np.random.default_rng(0).permutation(n)]   # 0, 1/19, ...
    prefs = np.stack([w0, 1 - w0], 1)
    s = np.sort(w0)
    # the variant's own cuts (not retyped here): trimmed 3 at each end, shattered 3 x 2
    nr, sr = removed_ranges("trimmed", n), removed_ranges("shattered", n)
    assert nr == [(0, 3), (17, 20)] and len(sr) == 3
    trimmed = ood.removed_bands("trimmed", prefs)
    # by hand: up to the midpoint of sorted positions 2 and 3, from that of 16 and 17
    assert trimmed == [(0.0, pytest.approx(2.5 / 19)), (pytest.approx(16.5 / 19), 1.0)]
    shattered = ood.removed_bands("shattered", prefs)
    assert shattered == [(pytest.approx((a - 0.5) / 19), pytest.approx((b - 0.5) / 19))
                         for a, b in sr]
    # every removed trajectory's preference lies in a band, no kept one does
    for kind, bands in (("trimmed", trimmed), ("shattered", shattered)):
        kept, _ = variant_indices(kind, prefs)
        mask = ood.in_band(prefs, bands)
        assert not mask[kept].any()
        assert mask.sum() == n - len(kept)


def test_bands_of_a_variant_file_come_from_its_construction(tmp_path):
    from peda.datasets import save
    from peda.variants import make_variant
    from tests.test_variants import synthetic

    ds = synthetic(20, seed=1)
    save(ds, tmp_path / "full.h5")
    for kind in ("shattered", "trimmed"):
        v = make_variant(ds, kind, source=str(tmp_path / "full.h5"))
        bands = ood.bands_for_variant(v.meta, ds.preferences)
        assert bands == ood.removed_bands(kind, ds.preferences)
        # each band holds the recorded removed interval of first preferences
        for (lo, hi), (rlo, rhi) in zip(bands, v.meta["removed_pref0_intervals"]):
            assert lo <= rlo <= rhi <= hi
    with pytest.raises(ood.OODError, match="no removed bands"):
        ood.bands_for_variant({"name": "x"}, ds.preferences, "some.h5")
    # a variant made from other data than the complete dataset given: one-line refusal
    other = make_variant(synthetic(30, seed=2), "trimmed")
    with pytest.raises(ood.OODError, match="regenerate the variant") as e:
        ood.bands_for_variant(other.meta, ds.preferences, "v.h5")
    assert "\n" not in str(e.value)


# --- the table from hand-made results -------------------------------------------------------
ENV, N = "MO-Swimmer-v2", 10
PREFS = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
B_RET = np.array([[0.0, 10.0], [2.0, 8.0], [4.0, 6.0], [6.0, 4.0], [8.0, 2.0]])
HV = {None: 50.0, "shattered": 40.0, "trimmed": 30.0}
BANDS = {f"{ENV}_{N}_expert_uniform_shattered": [[0.2, 0.3]],
         f"{ENV}_{N}_expert_uniform_trimmed": [[0.0, 0.1], [0.9, 1.0]]}


def _write(path: Path, method, hv, agg):
    from peda.results import npz_bytes

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"env_id": ENV, "method": method, "n_points": 5, "episodes": 1,
                                "metrics": {"hypervolume": hv, "sparsity": hv / 10}}))
    path.with_suffix(".npz").write_bytes(npz_bytes({
        "prefs": PREFS, "targets": agg, "returns": agg[:, None, :], "aggregated": agg,
        "lengths": np.full((5, 1), 500)}))


def _results(root: Path):
    _write(root / "behavior" / f"{ENV}_{N}_expert_uniform.json", "behavior", 60.0, B_RET)
    for v, hv in HV.items():
        agg = B_RET.copy()
        if v == "shattered":
            agg[1] += [4.0, 0.0]            # point w0 = 0.25 in its band: RD 0.5
        if v == "trimmed":
            agg[0] += [0.0, -8.0]           # w0 = 0 in its band: 1.0; w0 = 1 exact: 0
        name = f"{ENV}_{N}_expert_uniform" + (f"_{v}" if v else "")
        _write(root / "bc_p" / name / "seed0.json", "bc_p", hv, agg)


def test_ood_table_from_hand_made_results(tmp_path):
    from peda.report.tables import Selection

    _results(tmp_path / "eval")
    sel = Selection(tmp_path / "eval", [ENV], ["bc_p"], ["expert"], ["uniform"], N, [0])
    written = ood.write_report(sel, ["shattered", "trimmed"], tmp_path / "out", bands=BANDS)
    names = {p.name for p in written}
    assert {"ood_hv_expert.csv", "ood_rd_expert.md", "ood_sp_expert.tex", "bands.json",
            f"ood_{ENV}_expert.png"} <= names
    import csv

    rows = list(csv.DictReader((tmp_path / "out" / "ood_rd_expert.csv").open()))
    assert len(rows) == 1 and rows[0]["environment / method"].endswith("BC(P)")
    assert float(rows[0]["shattered mean"]) == pytest.approx(0.5)
    assert float(rows[0]["trimmed mean"]) == pytest.approx((1.0 + 0.0) / 2)
    assert float(rows[0]["complete mean"]) == pytest.approx(0.0)   # the complete run is B
    hv = list(csv.DictReader((tmp_path / "out" / "ood_hv_expert.csv").open()))[0]
    assert [float(hv[f"{c} mean"]) for c in ("complete", "shattered", "trimmed")] == [50, 40, 30]
    md = (tmp_path / "out" / "ood_hv_expert.md").read_text()
    assert "| complete | shattered | trimmed |" in md
    assert json.loads((tmp_path / "out" / "bands.json").read_text()) == BANDS


def test_ood_table_notes_a_missing_run(tmp_path):
    from peda.report.tables import Selection

    _results(tmp_path / "eval")
    (tmp_path / "eval/bc_p" / f"{ENV}_{N}_expert_uniform_trimmed/seed0.json").unlink()
    sel = Selection(tmp_path / "eval", [ENV], ["bc_p"], ["expert"], ["uniform"], N, [0])
    ood.write_report(sel, ["shattered", "trimmed"], tmp_path / "out", bands=BANDS)
    md = (tmp_path / "out" / "ood_hv_expert.md").read_text()
    assert "missing" in md and "trimmed: seed 0: no result" in md


# --- config -----------------------------------------------------------------------------
def _cfg(edit=None) -> dict:
    cfg = yaml.safe_load((REPO / "config/smoke.yaml").read_text())
    cfg["ood"] = dict(TOY_OOD)
    if edit:
        edit(cfg)
    return cfg


@pytest.mark.parametrize("edit, named", [
    (lambda c: c["ood"].update(method=["bc_p"]), "unknown config key ood.method"),
    (lambda c: c["ood"].update(methods=["nosuch"]),
     "config key ood.methods[0]: 'nosuch' is not a registered method"),
    (lambda c: c["ood"].update(variants=["broken"]), "ood.variants[0]"),
    (lambda c: c["ood"].pop("envs"), "'envs' is a required property"),
])
def test_bad_ood_config_is_one_line_naming_the_key(tmp_path, edit, named):
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(_cfg(edit)))
    with pytest.raises(ConfigError) as e:
        Plan.from_file(path, REPO)
    msg = str(e.value)
    assert named in msg and "\n" not in msg, msg


def test_ood_jobs_reuse_the_main_grid():
    plan = Plan(validate_config(_cfg(), load_schema(REPO)), REPO)
    full = DatasetId("MO-Swimmer-v2", 10, "expert", "uniform")
    assert plan.ood_datasets() == [full,
                                   DatasetId("MO-Swimmer-v2", 10, "expert", "uniform", "shattered"),
                                   DatasetId("MO-Swimmer-v2", 10, "expert", "uniform", "trimmed")]
    # bc_p on the complete Swimmer data is a main-grid run: only the variants are new
    assert plan.ood_train_jobs() == [("bc_p", ds) for ds in plan.ood_datasets()[1:]]
    assert "--variants shattered trimmed --n-traj 10 --seeds 0" in flags(ood_report_args(plan))
    assert plan.dataset(f"{full.name}_trimmed", ("train",)).variant == "trimmed"


# --- Snakemake --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def ood_ws(tmp_path_factory):
    ws = make_workspace(tmp_path_factory.mktemp("ood"), evaluate=True)
    write_config(ws, "ood.yaml", lambda c: c.update(ood=dict(TOY_OOD)))
    return ws


def test_ood_target_dry_run_lists_the_expected_jobs(ood_ws):
    jobs = scheduled(ood_ws, "ood", "--configfile", "config/ood.yaml")
    # smoke: collect Swimmer + Hopper-3obj expert/amateur is not needed; only Swimmer expert
    # (collected), its two variants, their RTG fits, bc_p on all three, B on the complete one
    assert jobs == {"ood": 1, "ood_report": 1, "collect": 1, "variant": 2, "fit_rtg": 3,
                    "train_bc_p": 3, "evaluate_bc_p": 3, "evaluate_behavior": 1}, jobs
    # `all` does not change with an ood block
    assert scheduled(ood_ws, "--configfile", "config/ood.yaml") == scheduled(ood_ws)


def test_check_config_counts_the_ood_jobs(tmp_path, capsys):
    from peda.cli import main

    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(_cfg()))
    assert main(["check-config", "--config", str(good)]) == 0
    out = capsys.readouterr().out
    assert "the ood target adds 8 jobs: collect 0, variant 1, fit_rtg 2, train 2, " \
           "evaluate 2, evaluate_behavior 0, ood_report 1" in out, out


# --- DVC ----------------------------------------------------------------------------------
def test_committed_ood_dvc_yaml_is_the_generated_one():
    plan = Plan.from_file(REPO / "config/config.yaml", REPO)
    assert (REPO / OOD_DVC).read_text() == dvc_ood_yaml(plan), \
        f"{OOD_DVC} is stale: peda dvc-yaml --config config/config.yaml --out dvc.yaml"


def test_dvc_repro_runs_the_ood_stages_only_when_asked(tmp_path):
    from tests.test_workflow import dvc, ran_stages, run

    ws = make_workspace(tmp_path / "ws")
    path = write_config(ws, "ood.yaml", lambda c: c.update(ood=dict(TOY_OOD)))
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml", "--check")
    text = (ws / "ood/dvc.yaml").read_text()
    assert text.startswith("# The OOD stages")
    assert "peda ood-report --config config/ood.yaml" in text
    run(ws, "git", "init", "-q")
    dvc(ws, "init", "-q")
    main = ran_stages(dvc(ws, "repro", "--dry", "--force-downstream").stdout)
    assert not any("ood" in s for s in main)
    ran = ran_stages(dvc(ws, "repro", "--dry", "--force-downstream", "ood/dvc.yaml").stdout)
    ood_stages = {s for s in ran if s.startswith("ood/dvc.yaml:")}
    # smoke makes only the shattered variant: trimmed comes from ood/dvc.yaml, and the RTG
    # fits, bc_p training and evaluation on both variants, and the report
    assert ood_stages == {
        "ood/dvc.yaml:ood_variant@MO-Swimmer-v2-expert-uniform-trimmed",
        *{f"ood/dvc.yaml:ood_{st}@{pre}MO-Swimmer-v2-expert-uniform-{k}"
          for st, pre in (("fit_rtg", ""), ("train_bc", "bc_p-"), ("evaluate_bc", "bc_p-"))
          for k in ("shattered", "trimmed")},
        "ood/dvc.yaml:ood_report"}, sorted(ood_stages)
    # a config without ood: the generated file goes
    write_config(ws, "ood.yaml", lambda c: None)
    run(ws, "peda", "dvc-yaml", "--config", path, "--out", "dvc.yaml")
    assert not (ws / "ood/dvc.yaml").exists()


# --- end to end (smoke size) --------------------------------------------------------------
@pytest.mark.slow
def test_toy_ood_end_to_end(tmp_path):
    ws = make_workspace(tmp_path / "ws", envs=("MO-Swimmer-v2",), evaluate=True)
    path = write_config(ws, "ood.yaml", lambda c: c.update(envs=["MO-Swimmer-v2"],
                                                           ood=dict(TOY_OOD)))
    from tests.test_workflow import smk

    smk(ws, "ood", "--configfile", path)
    out = ws / "results/ood"
    for name in ("ood_hv_expert.md", "ood_sp_expert.csv", "ood_rd_expert.tex", "bands.json",
                 "ood_MO-Swimmer-v2_expert.png", "provenance.json"):
        assert (out / name).is_file(), name
    bands = json.loads((out / "bands.json").read_text())
    assert set(bands) == {"MO-Swimmer-v2_10_expert_uniform_shattered",
                          "MO-Swimmer-v2_10_expert_uniform_trimmed"}
    assert bands["MO-Swimmer-v2_10_expert_uniform_trimmed"][0][0] == 0.0
    assert len(bands["MO-Swimmer-v2_10_expert_uniform_shattered"]) == 3
    for name in ("ood_hv_expert.md", "ood_rd_expert.md"):
        text = (out / name).read_text()
        line = next(x for x in text.splitlines() if "BC(P)" in x and x.startswith("| "))
        assert line.count("|") == 5, line
        assert "missing" not in line or name == "ood_rd_expert.md", line
    assert (ws / "logs/ood_report/ood.log").is_file()
    assert (ws / "logs/benchmarks/ood_report/ood.tsv").is_file()
    assert not (ws / TABLES).exists()
    assert scheduled(ws, "ood", "--configfile", path) == {}


def test_ood_figure_shades_each_removed_band():
    series = {"complete": (PREFS, B_RET), "shattered": (PREFS, B_RET + 1), "trimmed": None}
    bands = {"shattered": [(0.2, 0.3)], "trimmed": [(0.0, 0.1), (0.9, 1.0)]}
    fig = ood.ood_figure("t", [{"name": "BC(P)", "series": series}], (PREFS, B_RET), bands)
    top, bottom = fig.axes[:2]
    spans = [p for p in top.patches]
    assert len(spans) == 3
    labels = [line.get_label() for line in top.get_lines()]
    assert labels == ["B", "complete", "shattered"]       # the missing trimmed run: no line
    # the shattered run's point at w_1 = 0.25 lies in its band: drawn as a cross
    crosses = [c for c in bottom.collections if c.get_label() == "shattered: in a removed band"]
    assert len(crosses) == 1 and np.allclose(crosses[0].get_offsets(), [B_RET[1] + 1])
