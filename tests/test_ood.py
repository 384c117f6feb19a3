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

TOY_OOD = {"envs": ["MO-Swimmer-v2"], "qualities": ["expert"], "methods": ["bc_p"],
           "front": {"steps": 20}, "eval": {"divisions_2obj": 10, "divisions_3obj": 3}}


# --- MODULI's OOD rule and RD, against plain loops ------------------------------------------
def _plain_ood(w1_values, dropped):
    """The rule as written: OOD when the distance to the nearest dropped w1 is below half
    the median gap between consecutive distinct dropped w1 values."""
    u = sorted(set(float(x) for x in dropped))
    gaps = sorted(b - a for a, b in zip(u, u[1:]))
    m = len(gaps)
    med = (gaps[m // 2] if m % 2 else (gaps[m // 2 - 1] + gaps[m // 2]) / 2) if m else 0.0
    out = []
    for w in w1_values:
        nearest = min(abs(w - d) for d in u)
        out.append(nearest < med / 2 or nearest <= ood.EDGE_TOL)
    return out


@pytest.mark.parametrize("kind", ["shattered", "trimmed"])
@pytest.mark.parametrize("n_obj", [2, 3])
def test_ood_preferences_follow_moduli_rule(kind, n_obj):
    from peda.preferences import simplex_grid
    from peda.variants import variant_indices

    rng = np.random.default_rng(3)
    prefs = rng.dirichlet(np.ones(n_obj), size=60)
    kept, _ = variant_indices(kind, prefs)
    removed = np.setdiff1d(np.arange(60), kept)
    dropped = ood.dropped_w1(kind, prefs)
    assert sorted(dropped.tolist()) == sorted(prefs[removed, 0].tolist())
    region = ood.ood_region(dropped)
    lattice = simplex_grid(n_obj, 20 if n_obj == 2 else 8)
    mask = ood.ood_mask(lattice, region)
    assert mask.tolist() == _plain_ood(lattice[:, 0], dropped)
    assert 0 < mask.sum() < len(lattice)
    # every dropped preference is OOD, and only w1 decides (the other weights permuted)
    assert ood.ood_mask(prefs[removed], region).all()
    swapped = lattice.copy()
    swapped[:, 1:] = swapped[:, 1:][:, ::-1]
    assert (ood.ood_mask(swapped, region) == mask).all()
    # the bands are the same set: a point is OOD iff it lies strictly inside one (a band
    # clipped at 0 or 1 holds that end)
    w1 = lattice[:, 0]
    inside = np.zeros(len(w1), bool)
    for lo, hi in region["bands"]:
        inside |= ((w1 > lo) | (lo == 0.0)) & ((w1 < hi) | (hi == 1.0))
    assert ((inside | (np.abs(w1[:, None] - dropped).min(1) <= ood.EDGE_TOL)) == mask).all()


def test_half_spacing_of_a_hand_made_set():
    assert ood.half_spacing([0.1, 0.2, 0.3, 0.7]) == pytest.approx(0.05)   # gaps .1 .1 .4
    assert ood.half_spacing([0.4]) == 0.0
    region = ood.ood_region([0.1, 0.2, 0.3, 0.7])
    assert region["bands"] == [[pytest.approx(0.05), pytest.approx(0.35)],
                               [pytest.approx(0.65), pytest.approx(0.75)]]
    mask = ood.ood_mask(np.array([[0.34, 0.66], [0.36, 0.64], [0.7, 0.3], [0.0, 1.0]]), region)
    assert mask.tolist() == [True, False, True, False]


def test_return_deviation_against_a_plain_loop():
    rng = np.random.default_rng(0)
    P, E, n_obj = 7, 3, 2
    returns = rng.uniform(0, 100, (P, E, n_obj))
    front = rng.uniform(0, 100, (P, n_obj))
    mask = np.array([True, False, True, True, False, False, True])
    got = ood.return_deviation(returns, front, mask)
    want = []
    for e in range(E):
        d = [math.sqrt(sum((front[p, k] - returns[p, e, k]) ** 2 for k in range(n_obj)))
             for p in range(P) if mask[p]]
        want.append(sum(d) / len(d))
    assert got.tolist() == pytest.approx(want)
    assert ood.return_deviation(returns, front, np.zeros(P, bool)).size == 0
    with pytest.raises(ood.OODError, match="do not match"):
        ood.return_deviation(returns, front[:3], mask)


def test_behavior_deviation_hand_computed():
    prefs = np.array([[0.0, 1.0], [0.25, 0.75], [0.5, 0.5], [0.75, 0.25], [1.0, 0.0]])
    ref = np.array([[0.0, 10.0], [2.0, 8.0], [4.0, 6.0], [6.0, 4.0], [8.0, 2.0]])
    got = ref.copy()
    got[1] = [2.0 + 4.0, 8.0 - 3.0]     # OOD: dx / 8 = 0.5, dy / 8 = -0.375 -> 0.625
    got[4] = [0.0, 0.0]                 # not OOD: ignored
    mask = np.array([False, True, True, False, False])
    assert ood.behavior_deviation(prefs, got, prefs, ref, mask) == pytest.approx(0.625 / 2)
    assert math.isnan(ood.behavior_deviation(prefs, got, prefs, ref, np.zeros(5, bool)))
    with pytest.raises(ood.OODError, match="different lattices"):
        ood.behavior_deviation(prefs, got, prefs[::-1], ref, mask)


def test_region_of_a_variant_file_comes_from_its_construction(tmp_path):
    from peda.datasets import save
    from peda.variants import make_variant
    from tests.test_variants import synthetic

    ds = synthetic(20, seed=1)
    save(ds, tmp_path / "full.h5")
    for kind in ("shattered", "trimmed"):
        v = make_variant(ds, kind, source=str(tmp_path / "full.h5"))
        region = ood.variant_region(v.meta, ds.preferences)
        assert region == ood.ood_region(ood.dropped_w1(kind, ds.preferences))
        # each recorded removed interval of first preferences lies in the OOD set
        for rlo, rhi in v.meta["removed_pref0_intervals"]:
            assert ood.ood_mask(np.array([[rlo, 1 - rlo], [rhi, 1 - rhi]]), region).all()
    with pytest.raises(ood.OODError, match="no removed trajectories"):
        ood.variant_region({"name": "x"}, ds.preferences, "some.h5")
    # a variant made from other data than the complete dataset given: one-line refusal
    other = make_variant(synthetic(30, seed=2), "trimmed")
    with pytest.raises(ood.OODError, match="regenerate the variant") as e:
        ood.variant_region(other.meta, ds.preferences, "v.h5")
    assert "\n" not in str(e.value)


# --- the table from hand-made results -------------------------------------------------------
ENV, N = "MO-Swimmer-v2", 10
PREFS = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
B_RET = np.array([[0.0, 10.0], [2.0, 8.0], [4.0, 6.0], [6.0, 4.0], [8.0, 2.0]])
HV = {None: 50.0, "shattered": 40.0, "trimmed": 30.0}
FULL = f"{ENV}_{N}_expert_uniform"
# shattered drops w1 0.2, 0.25, 0.3 (OOD: the point 0.25); trimmed 0-0.1 and 0.9-1 (0 and 1)
REGIONS = {f"{FULL}_shattered": ood.ood_region([0.2, 0.25, 0.3]),
           f"{FULL}_trimmed": ood.ood_region([0.0, 0.05, 0.1, 0.9, 0.95, 1.0])}


def _write(path: Path, method, hv, agg):
    from peda.results import npz_bytes

    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps({"env_id": ENV, "method": method, "n_points": 5, "episodes": 1,
                                "metrics": {"hypervolume": hv, "sparsity": hv / 10}}))
    path.with_suffix(".npz").write_bytes(npz_bytes({
        "prefs": PREFS, "targets": agg, "returns": agg[:, None, :], "aggregated": agg,
        "lengths": np.full((5, 1), 500)}))


def _achieved(v):
    agg = B_RET.copy()
    if v == "shattered":
        agg[1] += [4.0, 0.0]            # point w0 = 0.25, OOD: behaviour deviation 0.5
    if v == "trimmed":
        agg[0] += [0.0, -8.0]           # w0 = 0, OOD: 1.0; w0 = 1 exact: 0
    return agg


def _results(root: Path):
    _write(root / "behavior" / f"{FULL}.json", "behavior", 60.0, B_RET)
    for v, hv in HV.items():
        name = FULL + (f"_{v}" if v else "")
        _write(root / "bc_p" / name / "seed0.json", "bc_p", hv, _achieved(v))


def _front(front_dir: Path):
    """A front approximator of the complete toy dataset, fitted on B's returns."""
    from peda.front import FrontApproximator, FrontConfig

    front = FrontApproximator.fit(PREFS, B_RET, FrontConfig(steps=20), env_id=ENV, dataset=FULL)
    front.save(ood.front_path(front_dir, FULL))
    return front


def test_ood_table_from_hand_made_results(tmp_path):
    import csv

    from peda.report.tables import Selection

    _results(tmp_path / "eval")
    front = _front(tmp_path / "front")
    sel = Selection(tmp_path / "eval", [ENV], ["bc_p"], ["expert"], ["uniform"], N, [0])
    written = ood.write_report(sel, ["shattered", "trimmed"], tmp_path / "out",
                               tmp_path / "front", regions=REGIONS)
    names = {p.name for p in written}
    assert {"ood_hv_expert.csv", "ood_rd_expert.md", "ood_sp_expert.tex", "ood_bd_expert.csv",
            "bands.json", "rd_episodes.json", f"ood_{ENV}_expert.png"} <= names
    f = front.predict(PREFS)

    def rd(agg, points):   # a plain loop, one episode
        return sum(math.dist(f[i], agg[i]) for i in points) / len(points)

    want = {"complete": rd(_achieved(None), [0, 1, 4]), "shattered": rd(_achieved("shattered"), [1]),
            "trimmed": rd(_achieved("trimmed"), [0, 4])}
    row = list(csv.DictReader((tmp_path / "out" / "ood_rd_expert.csv").open()))[0]
    assert row["environment / method"].endswith("BC(P)")
    for col, v in want.items():   # raw in the csv; md and tex divide Swimmer's by 1e2
        assert float(row[f"{col} mean"]) == pytest.approx(v, rel=1e-6)
    rd_md = (tmp_path / "out" / "ood_rd_expert.md").read_text()
    assert "×10^2" in rd_md and f"{want['trimmed'] / 1e2:.2f}" in rd_md, rd_md
    episodes = json.loads((tmp_path / "out" / "rd_episodes.json").read_text())
    assert episodes[f"{FULL}_trimmed"]["bc_p"]["0"] == [pytest.approx(want["trimmed"])]
    assert "$10^2$" in (tmp_path / "out" / "ood_rd_expert.tex").read_text()
    bd = list(csv.DictReader((tmp_path / "out" / "ood_bd_expert.csv").open()))[0]
    assert float(bd["shattered mean"]) == pytest.approx(0.5)
    assert float(bd["trimmed mean"]) == pytest.approx((1.0 + 0.0) / 2)
    assert float(bd["complete mean"]) == pytest.approx(0.0)   # the complete run is B
    hv = list(csv.DictReader((tmp_path / "out" / "ood_hv_expert.csv").open()))[0]
    assert [float(hv[f"{c} mean"]) for c in ("complete", "shattered", "trimmed")] == [50, 40, 30]
    md = (tmp_path / "out" / "ood_hv_expert.md").read_text()
    assert "| complete | shattered | trimmed |" in md and "Narrow" in md
    assert f"the lattice of step 1/{len(PREFS) - 1} (2 objectives)" in md, md
    assert json.loads((tmp_path / "out" / "bands.json").read_text()) == json.loads(
        json.dumps(REGIONS))


def test_ood_table_notes_a_missing_run_and_refuses_another_datasets_front(tmp_path):
    from peda.front import FrontApproximator, FrontConfig
    from peda.report.tables import Selection

    _results(tmp_path / "eval")
    _front(tmp_path / "front")
    (tmp_path / "eval/bc_p" / f"{FULL}_trimmed/seed0.json").unlink()
    sel = Selection(tmp_path / "eval", [ENV], ["bc_p"], ["expert"], ["uniform"], N, [0])
    ood.write_report(sel, ["shattered", "trimmed"], tmp_path / "out", tmp_path / "front",
                     regions=REGIONS)
    md = (tmp_path / "out" / "ood_hv_expert.md").read_text()
    assert "missing" in md and "trimmed: seed 0: no result" in md
    other = FrontApproximator.fit(PREFS, B_RET, FrontConfig(steps=2), env_id=ENV,
                                  dataset=FULL + "_trimmed")
    other.save(ood.front_path(tmp_path / "front", FULL))
    with pytest.raises(ood.OODError, match="refit it") as e:
        ood.write_report(sel, ["shattered", "trimmed"], tmp_path / "out", tmp_path / "front",
                         regions=REGIONS)
    assert "\n" not in str(e.value)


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


def test_ood_protocol_is_the_main_one_with_its_own_lattice():
    from peda.workflow.stages import evaluate_args, ood_evaluate_args, ood_evaluate_behavior_args

    def plan_of(ood_eval, by_env=None):
        def edit(c):
            c["ood"] = {**TOY_OOD, "envs": ["MO-Swimmer-v2", "MO-Hopper-v3"]}
            if ood_eval is None:
                c["ood"].pop("eval")
            else:
                c["ood"]["eval"] = ood_eval
            c["eval"]["divisions_by_env"] = by_env or {}
        return Plan(validate_config(_cfg(edit), load_schema(REPO)), REPO)

    plan = plan_of({"divisions_2obj": 10, "divisions_3obj": 3, "episodes": 3},
                   by_env={"MO-Swimmer-v2": 6})
    sw = DatasetId("MO-Swimmer-v2", 10, "expert", "uniform", "shattered")
    hop = DatasetId("MO-Hopper-v3", 10, "expert", "uniform")
    args = ood_evaluate_args(plan, "bc_p", sw)
    # the main grid's per-env lattice is not the ood target's; its other keys are
    assert (args["divisions"], args["episodes"]) == (10, 3)
    assert (args["aggregate"], args["seed"]) == (plan.config["eval"]["aggregate"],
                                                  plan.config["eval"]["seed"])
    assert args["out"] == ["results/ood_eval/bc_p/MO-Swimmer-v2_10_expert_uniform_shattered/"
                           "seed{seed}.json"]
    assert args["policy"] == evaluate_args(plan, "bc_p", sw)["policy"]
    assert evaluate_args(plan, "bc_p", sw)["divisions"] == 6
    beh = ood_evaluate_behavior_args(plan, hop)
    assert (beh["divisions"], beh["out"]) == (
        3, "results/ood_eval/behavior/MO-Hopper-v3_10_expert_uniform.json")
    # absent keys: the schema's lattice (MODULI's 1/24 for 3 objectives), eval's episodes
    plan = plan_of(None)
    assert plan.ood_protocol["divisions_3obj"] == 24
    assert ood_evaluate_args(plan, "bc_p", sw)["episodes"] == plan.config["eval"]["episodes"]
    # only the target's runs and methods
    with pytest.raises(ConfigError, match="method bc is not in the ood: methods"):
        stages_select(plan, "bc", sw)
    with pytest.raises(ConfigError, match="MO-Ant-v2_10_expert_uniform is not made by"):
        stages_select(plan, "bc_p", DatasetId("MO-Ant-v2", 10, "expert", "uniform"))


def stages_select(plan, method, ds):
    from peda.workflow.stages import STAGES

    return STAGES["ood_evaluate"].select(plan, {"method": method, "dataset": ds.name})


def test_default_ood_lattice_is_finer_than_the_main_one():
    """The default config's ood lattice (docs/evaluation.md): 1/200 and 1/24, the main
    grid's Walker2d step not inherited, so Hopper-3obj's w_1 steps hit its removed
    intervals (1/8 cannot: its steps are 0.125 apart, wider than each removed interval)."""
    from peda.workflow.stages import divisions

    plan = Plan.from_file(REPO / "config/config.yaml", REPO)
    got = {env: divisions(plan, env, plan.ood_protocol) for env in plan.ood["envs"]}
    assert got["MO-Hopper-v3"] == 24 and got["MO-Walker2d-v2"] == 200
    assert all(got[e] > divisions(plan, e) for e in got)


# --- Snakemake --------------------------------------------------------------------------
@pytest.fixture(scope="module")
def ood_ws(tmp_path_factory):
    ws = make_workspace(tmp_path_factory.mktemp("ood"), evaluate=True)
    write_config(ws, "ood.yaml", lambda c: c.update(ood=dict(TOY_OOD)))
    return ws


def test_ood_target_dry_run_lists_the_expected_jobs(ood_ws):
    jobs = scheduled(ood_ws, "ood", "--configfile", "config/ood.yaml")
    # smoke: collect Swimmer + Hopper-3obj expert/amateur is not needed; only Swimmer expert
    # (collected), its two variants, their RTG fits, bc_p on all three, B on the complete one,
    # every evaluation on the ood lattice (none of the main grid's)
    assert jobs == {"ood": 1, "ood_report": 1, "collect": 1, "variant": 2, "fit_rtg": 3,
                    "train_bc_p": 3, "ood_evaluate_bc_p": 3, "ood_evaluate_behavior": 1,
                    "fit_front": 1}, jobs
    # `all` does not change with an ood block
    assert scheduled(ood_ws, "--configfile", "config/ood.yaml") == scheduled(ood_ws)


def test_check_config_counts_the_ood_jobs(tmp_path, capsys):
    from peda.cli import main

    good = tmp_path / "good.yaml"
    good.write_text(yaml.safe_dump(_cfg()))
    assert main(["check-config", "--config", str(good)]) == 0
    out = capsys.readouterr().out
    # the complete dataset's run is the main grid's model, evaluated again on the ood lattice
    assert "the ood target adds 11 jobs: collect 0, variant 1, fit_rtg 2, train 2, " \
           "ood_evaluate 3, ood_evaluate_behavior 1, fit_front 1, ood_report 1" in out, out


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
    # fits, bc_p training and evaluation on both variants, the evaluations of the complete
    # dataset's run and of B on the ood lattice, and the report
    assert ood_stages == {
        "ood/dvc.yaml:ood_variant@MO-Swimmer-v2-expert-uniform-trimmed",
        *{f"ood/dvc.yaml:ood_{st}@{pre}MO-Swimmer-v2-expert-uniform-{k}"
          for st, pre in (("fit_rtg", ""), ("train_bc", "bc_p-"), ("evaluate_bc", "bc_p-"))
          for k in ("shattered", "trimmed")},
        "ood/dvc.yaml:ood_evaluate_bc_complete@bc_p-MO-Swimmer-v2-expert-uniform",
        "ood/dvc.yaml:ood_evaluate_behavior@MO-Swimmer-v2-expert-uniform",
        "ood/dvc.yaml:ood_fit_front@MO-Swimmer-v2-expert-uniform",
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
                 "ood_bd_expert.md", "rd_episodes.json", "ood_MO-Swimmer-v2_expert.png",
                 "provenance.json"):
        assert (out / name).is_file(), name
    front = ws / "results/front/MO-Swimmer-v2_10_expert_uniform.safetensors"
    assert front.is_file()
    assert (ws / "logs/fit_front/MO-Swimmer-v2_10_expert_uniform.log").is_file()
    assert (ws / "logs/benchmarks/fit_front/MO-Swimmer-v2_10_expert_uniform.tsv").is_file()
    regions = json.loads((out / "bands.json").read_text())
    assert set(regions) == {"MO-Swimmer-v2_10_expert_uniform_shattered",
                            "MO-Swimmer-v2_10_expert_uniform_trimmed"}
    trimmed = regions["MO-Swimmer-v2_10_expert_uniform_trimmed"]
    assert trimmed["bands"][0][0] == pytest.approx(max(0.0, trimmed["dropped_w1"][0]
                                                        - trimmed["half_spacing"]))
    assert len(regions["MO-Swimmer-v2_10_expert_uniform_shattered"]["dropped_w1"]) == 3
    for name in ("ood_hv_expert.md", "ood_rd_expert.md"):
        text = (out / name).read_text()
        line = next(x for x in text.splitlines() if "BC(P)" in x and x.startswith("| "))
        assert line.count("|") == 5, line
        assert "missing" not in line or name == "ood_rd_expert.md", line
    # every run of the target evaluated on the ood lattice (11 points, the main one has 5),
    # into results/ood_eval/: none of the main grid's evaluations is written or read
    for run in ("bc_p/MO-Swimmer-v2_10_expert_uniform/seed0",
                "bc_p/MO-Swimmer-v2_10_expert_uniform_trimmed/seed0",
                "behavior/MO-Swimmer-v2_10_expert_uniform"):
        with np.load(ws / "results/ood_eval" / f"{run}.npz") as z:
            assert z["prefs"].shape == (11, 2), run
    assert not (ws / "results/eval").exists()
    assert (ws / "logs/ood_report/ood.log").is_file()
    assert (ws / "logs/benchmarks/ood_report/ood.tsv").is_file()
    assert not (ws / TABLES).exists()
    assert scheduled(ws, "ood", "--configfile", path) == {}
    # the front is content-hashed: touching its dataset's mtime reruns nothing, and a
    # changed step count refits it (and redoes the report only)
    write_config(ws, "ood.yaml", lambda c: c.update(envs=["MO-Swimmer-v2"],
                                                    ood={**TOY_OOD, "front": {"steps": 21}}))
    assert scheduled(ws, "ood", "--configfile", path) == {"fit_front": 1, "ood_report": 1,
                                                         "ood": 1}
    # a changed ood lattice re-evaluates the target's runs and B (and redoes the report)
    write_config(ws, "ood.yaml", lambda c: c.update(
        envs=["MO-Swimmer-v2"], ood={**TOY_OOD, "eval": {"divisions_2obj": 12}}))
    assert scheduled(ws, "ood", "--configfile", path) == {
        "ood_evaluate_bc_p": 3, "ood_evaluate_behavior": 1, "ood_report": 1, "ood": 1}


def test_ood_figure_shades_each_ood_band():
    series = {"complete": (PREFS, B_RET), "shattered": (PREFS, B_RET + 1), "trimmed": None}
    bands = {"shattered": [(0.2, 0.3)], "trimmed": [(0.0, 0.1), (0.9, 1.0)]}
    fig = ood.ood_figure("t", [{"name": "BC(P)", "series": series}], (PREFS, B_RET), bands)
    top, bottom = fig.axes[:2]
    spans = [p for p in top.patches]
    assert len(spans) == 3
    labels = [line.get_label() for line in top.get_lines()]
    assert labels == ["B", "complete", "shattered"]       # the missing trimmed run: no line
    # the shattered run's point at w_1 = 0.25 lies in its band: drawn as a cross
    crosses = [c for c in bottom.collections if c.get_label() == "shattered: OOD preference"]
    assert len(crosses) == 1 and np.allclose(crosses[0].get_offsets(), [B_RET[1] + 1])


@pytest.mark.parametrize("n_obj, divisions", [(2, 200), (2, 1), (3, 24), (3, 8), (3, 1)])
def test_lattice_step_is_read_back_from_its_points(n_obj, divisions):
    from peda.evaluate import lattice

    assert ood._lattice_divisions(lattice(n_obj, divisions)) == divisions
