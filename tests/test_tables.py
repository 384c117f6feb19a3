"""The result tables (peda.report.tables): golden files on a small synthetic results set."""

from __future__ import annotations

import csv
import json
import math
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from peda import cli
from peda.report import tables as tb

GOLDEN = Path(__file__).parent / "golden"
#: Set PEDA_UPDATE_GOLDEN=1 to rewrite the golden files (then review the diff).
UPDATE = os.environ.get("PEDA_UPDATE_GOLDEN") == "1"

ENVS = ["MO-Swimmer-v2", "MO-Hopper-v2"]  # given out of paper order on purpose
METHODS = ["my_method", "bc_p", "modt_p", "morvs_p"]  # ditto; my_method is a user's method
SEEDS = [0, 1, 2]
N_TRAJ = 100
#: Unscaled hypervolumes (seed 0), per env, quality, method; seeds 1 and 2 are +-1 %.
HV = {
    ("MO-Hopper-v2", "expert"): {"behavior": 2.09e7, "modt_p": 2.00e7, "morvs_p": 2.02e7,
                                 "bc_p": 1.23e7, "my_method": 0.5e7},
    ("MO-Hopper-v2", "amateur"): {"behavior": 1.97e7, "modt_p": 1.81e7, "morvs_p": 1.76e7,
                                  "bc_p": 1.35e7, "my_method": 1.0e7},
    ("MO-Swimmer-v2", "expert"): {"behavior": 3.25e4, "modt_p": 3.15e4, "morvs_p": 3.24e4,
                                  "bc_p": 3.24e4, "my_method": 1.0e4},
    ("MO-Swimmer-v2", "amateur"): {"behavior": 2.11e4, "modt_p": 1.67e4, "morvs_p": 2.79e4,
                                   "bc_p": 2.82e4, "my_method": 2.0e4},
}
#: Sparsity = this factor times the env's sparsity scale, times (1 + 10 % per seed).
SP = {"behavior": 1.0, "modt_p": 8.26, "morvs_p": 6.50, "bc_p": 46.2, "my_method": 0.58}
SEED_DELTA = {0: 0.0, 1: 0.01, 2: -0.01}
#: Return-following correlations of seed 0 (each later seed 0.1 lower).
RF = {"modt_p": 0.9, "morvs_p": 0.6, "bc_p": 0.3}
#: Results left out of the synthetic set: (method, env, quality, dist, seed or None for all).
ABSENT = {("bc_p", "MO-Swimmer-v2", "expert", "uniform", 2),
          ("my_method", "MO-Hopper-v2", "amateur", "uniform", None),
          ("behavior", "MO-Swimmer-v2", "amateur", "narrow", None)}


#: The datasets' per-objective trajectory-return minimum; the maximum is B's front's reach
#: (:func:`data_max`), so the targets (1.1 x each method's front) leave it at some points.
DATA_MIN = (0.0, 0.0)


def data_max(env, quality):
    return [math.sqrt(HV[(env, quality)]["behavior"])] * 2


def _absent(method, env, quality, dist, seed):
    return (method, env, quality, dist, seed) in ABSENT or (method, env, quality, dist, None) in ABSENT


def hv_value(env, quality, dist, method, seed):
    drop = 0.8 if dist == "narrow" else 1.0  # Low-H data hurts (paper, Appendix F)
    return HV[(env, quality)][method] * drop * (1 + SEED_DELTA.get(seed, 0.0))


def _front(env, hv, n=5):
    """Points of a quarter circle-ish front scaled so that the set has a given size."""
    t = np.linspace(0.05, 0.95, n) * np.pi / 2
    return math.sqrt(hv) * np.stack([np.cos(t), np.sin(t)], 1)


def write_synthetic_results(eval_dir: Path, dists=("uniform",), with_arrays: bool = True) -> Path:
    """A results tree laid out like results/eval, with known metrics (and small npz files)."""
    from peda.results import npz_bytes as _npz_bytes
    from peda.report.tables import row_scale

    for env in ENVS:
        for quality in ("expert", "amateur"):
            for dist in dists:
                ds = f"{env}_{N_TRAJ}_{quality}_{dist}"
                for method in ["behavior", *METHODS]:
                    seeds = [None] if method == "behavior" else SEEDS
                    for seed in seeds:
                        if _absent(method, env, quality, dist, seed):
                            continue
                        hv = hv_value(env, quality, dist, method, seed)
                        sp = SP[method] * row_scale("sparsity", env) * (1 + 10 * SEED_DELTA.get(seed, 0))
                        path = (eval_dir / "behavior" / f"{ds}.json" if method == "behavior"
                                else eval_dir / method / ds / f"seed{seed}.json")
                        path.parent.mkdir(parents=True, exist_ok=True)
                        rec = {"env_id": env, "method": method, "dataset": ds, "seed": seed,
                               "n_points": 5, "episodes": 1, "aggregate": "median",
                               "metrics": {"hypervolume": hv, "sparsity": sp,
                                           "expected_utility": 1.0, "cardinality": 5,
                                           "return_following_error": 0.0,
                                           "return_following_corr": RF.get(method, 0.0)
                                           - 0.1 * SEEDS.index(seed if seed is not None else 0)}}
                        if method == "behavior":
                            rec["dataset_returns"] = {"weighted_return_min": 10.0,
                                                      "weighted_return_max": 90.0,
                                                      "return_min": list(DATA_MIN),
                                                      "return_max": data_max(env, quality)}
                        path.write_text(json.dumps(rec))
                        if with_arrays:
                            prefs = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
                            agg = _front(env, hv)
                            path.with_suffix(".npz").write_bytes(_npz_bytes({
                                "prefs": prefs, "targets": agg * 1.1, "returns": agg[:, None, :],
                                "aggregated": agg, "lengths": np.full((5, 1), 500)}))
    return eval_dir


def _selection(eval_dir, dists=("uniform",), methods=METHODS):
    return tb.Selection(eval_dir, ENVS, list(methods), ["expert", "amateur"], list(dists),
                        N_TRAJ, SEEDS)


@pytest.fixture
def results(tmp_path, monkeypatch):
    # Relative, as a user passes it: footnotes print the paths as given.
    monkeypatch.chdir(tmp_path)
    return write_synthetic_results(Path("eval"), dists=("uniform", "narrow"))


def _compare_golden(out_dir: Path, names):
    GOLDEN.mkdir(exist_ok=True)
    for name in names:
        got = (out_dir / name).read_text()
        gold = GOLDEN / name
        if UPDATE:
            gold.write_text(got)
        assert gold.is_file(), f"golden file {gold} missing (run with PEDA_UPDATE_GOLDEN=1)"
        assert got == gold.read_text(), f"{name} differs from {gold}"


GOLDEN_TABLES = ["hv_expert_uniform", "sp_amateur_uniform", "hv_share_expert_uniform", "hv_dists"]


def test_tables_match_golden_files(results, tmp_path):
    out = tmp_path / "tables"
    tb.write_tables(_selection(results, ("uniform", "narrow")), out)
    _compare_golden(out, [f"{t}.{ext}" for t in GOLDEN_TABLES for ext in ("tex", "md", "csv")])


def _csv_rows(path):
    with open(path, newline="") as f:
        return {r[next(iter(r))]: r for r in csv.DictReader(f)}


def test_layout_order_scales_and_standard_errors(results, tmp_path):
    out = tmp_path / "tables"
    tb.write_tables(_selection(results), out)
    md = (out / "hv_expert_uniform.md").read_text().splitlines()
    header = next(line for line in md if line.startswith("| Environment"))
    # B first, the paper's methods in the paper's order, then the user's method.
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "Environment", "B", "MODT(P)", "MORvS(P)", "BC(P)", "my_method"]
    rows = [line for line in md if line.startswith("| Hopper") or line.startswith("| Swimmer")]
    assert rows[0].startswith("| Hopper (×10^7)") and rows[1].startswith("| Swimmer (×10^4)")
    # The CSV holds the raw numbers: mean and standard error over the three seeds.
    r = _csv_rows(out / "hv_expert_uniform.csv")["Hopper"]
    vals = [hv_value("MO-Hopper-v2", "expert", "uniform", "morvs_p", s) for s in SEEDS]
    assert float(r["MORvS(P) mean"]) == pytest.approx(np.mean(vals))
    assert float(r["MORvS(P) se"]) == pytest.approx(np.std(vals, ddof=1) / math.sqrt(3))
    assert r["MORvS(P) n"] == "3" and r["B n"] == "1" and r["B se"] == ""
    # Scaled cell: 2.02e7 / 1e7 = 2.02, se 2.02 * 0.01 / sqrt(3) = 0.0117 -> 0.01; best: bold.
    assert "**2.02 ± 0.01**" in rows[0]
    sp = (out / "sp_expert_uniform.md").read_text()
    # Sparsity: lower is better -> my_method (0.58, +-10 % per seed) is bold; Swimmer is x1.
    assert "| Swimmer (×1) |" in sp and "**0.58 ± 0.03**" in sp


def test_missing_results_are_shown_not_dropped(results, tmp_path):
    out = tmp_path / "tables"
    tb.write_tables(_selection(results), out)
    md = (out / "hv_amateur_uniform.md").read_text()
    hopper = next(line for line in md.splitlines() if line.startswith("| Hopper"))
    assert hopper.rstrip().endswith("missing (a) |")
    assert "(a) my_method, Hopper High-H-Amateur: no result for seeds 0, 1, 2" in md
    assert "my_method/MO-Hopper-v2_100_amateur_uniform/seed{S}.json" in md
    # A cell from fewer seeds than selected says so, and uses the seeds it has.
    ex = (out / "hv_expert_uniform.md").read_text()
    swim = next(line for line in ex.splitlines() if line.startswith("| Swimmer"))
    assert "**3.26 ± 0.02** (a)" in swim  # bc_p seeds 0, 1 only: (3.24 + 3.2724) / 2
    assert "no result for seed 2" in ex
    tex = (out / "hv_amateur_uniform.tex").read_text()
    assert r"missing$^{a}$" in tex and r"my\_method" in tex
    # Share of B is missing where B is.
    sh = (out / "hv_share_amateur_uniform.csv").read_text()
    assert "Hopper" in sh


def test_share_of_b_per_seed(results, tmp_path):
    out = tmp_path / "tables"
    tb.write_tables(_selection(results), out)
    r = _csv_rows(out / "hv_share_expert_uniform.csv")["Hopper"]
    b = hv_value("MO-Hopper-v2", "expert", "uniform", "behavior", None)
    shares = [100 * hv_value("MO-Hopper-v2", "expert", "uniform", "modt_p", s) / b for s in SEEDS]
    assert float(r["MODT(P) mean"]) == pytest.approx(np.mean(shares))
    assert float(r["MODT(P) se"]) == pytest.approx(np.std(shares, ddof=1) / math.sqrt(3))
    assert "B mean" not in r  # no B column in the share table


def test_dists_table_only_with_wide_or_narrow(results, tmp_path):
    names = [t.name for t in tb.build_tables(_selection(results))]
    assert "hv_dists" not in names and "hv_expert_uniform" in names
    t = tb.dists_table(_selection(results, ("uniform", "narrow")))
    assert [r.label for r in t.rows][:4] == ["Hopper High-H-Expert", "Hopper Low-H-Expert",
                                            "Hopper High-H-Amateur", "Hopper Low-H-Amateur"]
    low = t.rows[1].cells["MORvS(P)"].mean
    assert low == pytest.approx(0.8 * np.mean([hv_value("MO-Hopper-v2", "expert", "uniform",
                                                          "morvs_p", s) for s in SEEDS]))


def test_display_name_of_a_registered_new_method(monkeypatch):
    from peda.methods import registry
    from peda.methods.bc import BCConfig, BCLearner, BCPolicy

    monkeypatch.setitem(registry.METHODS, "newm_p", registry.MethodSpec(
        "newm_p", "NewM(P)", BCConfig, BCLearner, BCPolicy))
    assert tb.display_name("newm_p") == "NewM(P)"
    assert tb.display_name("other") == "other"      # a result of an unregistered method
    assert tb.display_name("morvs_p") == "MORvS(P)"
    assert tb.display_name("behavior") == "B"
    assert tb.method_order(["newm_p", "cql", "modt_p"]) == ["modt_p", "cql", "newm_p"]


def test_bad_selection_and_inconsistent_results(tmp_path, results):
    with pytest.raises(FileNotFoundError, match="no evaluation results under"):
        tb.write_tables(_selection(tmp_path / "nothing", methods=["bc_p", "modt_p"]),
                        tmp_path / "t")
    # A name neither registered nor with results of its own (a typo) is refused; a user's
    # unregistered method with results (my_method) is not.
    with pytest.raises(ValueError, match="unknown method 'nope': not a registered method"):
        _selection(results, methods=["modt_p", "nope"])
    with pytest.raises(ValueError, match="unknown method 'my_method'"):
        _selection(tmp_path / "nothing")
    with pytest.raises(ValueError, match="'behavior' is the B column"):
        _selection(results, methods=["behavior", "modt_p"])
    with pytest.raises(ValueError, match="unknown preference distribution 'flat'"):
        _selection(results, ("flat",))
    # A result file of another environment placed under this dataset's name.
    p = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed0.json"
    rec = json.loads(p.read_text())
    rec["env_id"] = "MO-Swimmer-v2"
    p.write_text(json.dumps(rec))
    with pytest.raises(ValueError, match="holds env_id 'MO-Swimmer-v2', but its path is that of "
                                         "env_id 'MO-Hopper-v2'"):
        tb.write_tables(_selection(results), tmp_path / "t")


def test_latex_compiles_when_tex_is_installed(results, tmp_path):
    engine = shutil.which("pdflatex") or shutil.which("lualatex")
    if engine is None:
        pytest.skip("no TeX engine installed")
    out = tmp_path / "tables"
    tb.write_tables(_selection(results, ("uniform", "narrow")), out)
    r = subprocess.run([engine, "-interaction=nonstopmode", "-halt-on-error", "tables.tex"],
                       cwd=out, capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout[-2000:]


@pytest.fixture
def tables_cli(monkeypatch):
    """``peda tables`` with only the report's stage module (faster parser)."""
    monkeypatch.setattr(cli, "STAGE_MODULES", ["peda.report.cli"])

    def run(results, out, *extra):
        return cli.main(["tables", "--eval-dir", str(results), "--out-dir", str(out), "--envs",
                         *ENVS, *extra])

    return run


def _tree(d) -> dict:
    """Every file under ``d``: bytes and modification time ('nothing written' when equal)."""
    return {str(p.relative_to(d)): (p.read_bytes(), p.stat().st_mtime_ns)
            for p in sorted(d.rglob("*")) if p.is_file()}


FULL_SELECTION = ("--methods", *METHODS, "--qualities", "expert", "--dists", "uniform",
                  "--n-traj", str(N_TRAJ), "--seeds", "0", "1", "2")


def test_cli_tables(results, tmp_path, capsys, tables_cli):
    out = tmp_path / "t"
    assert tables_cli(results, out, *FULL_SELECTION) == 0
    assert {p.name for p in out.iterdir()} >= {"hv_expert_uniform.tex", "tables.tex",
                                              "tables.md", "provenance.json"}
    assert not (out / "hv_amateur_uniform.md").exists()  # quality not selected
    # metrics.json: the .csv means, unscaled, missing cells left out
    metrics = json.loads((out / "metrics.json").read_text())
    with open(out / "hv_share_expert_uniform.csv") as f:
        for row in csv.DictReader(f):
            for col, value in row.items():
                if col.endswith(" mean"):
                    got = metrics["hv_share_expert_uniform"][row["environment"]].get(col[:-5])
                    assert got == (float(value) if value else None), (row["environment"], col)
    prov = json.loads((out / "provenance.json").read_text())
    # each result's .json and .npz; one bc_p seed is absent
    assert len(prov["inputs"]) == 2 * (2 * (1 + 4 * 3) - 1)
    before = _tree(out)  # the tables of the good run above: an error must not touch them
    capsys.readouterr()
    rc = tables_cli(tmp_path / "none", out, "--methods", "modt_p")
    err = capsys.readouterr().err
    assert rc == 2 and len(err.strip().splitlines()) == 1, err
    assert err.startswith("peda tables: error: no evaluation results under ")
    assert _tree(out) == before


def test_missing_seeds_are_named_truthfully(results, tmp_path, capsys, tables_cli):
    """Seed 2 removed everywhere: captions name seeds 0, 1 only, and the command says how
    many files are missing, in one line."""
    for p in results.rglob("seed2.json"):
        p.unlink()
    out = tmp_path / "t"
    assert tables_cli(results, out, *FULL_SELECTION) == 0
    err = capsys.readouterr().err.strip().splitlines()
    n_missing = 2 * 4  # seed 2 of 4 methods x 2 envs (bc_p's absent one among them)
    assert err == [f"peda tables: warning: {n_missing} of {2 * (1 + 4 * 3)} result files "
                   f"missing, shown as notes (first: "
                   f"{results / 'modt_p' / f'MO-Hopper-v2_{N_TRAJ}_expert_uniform' / 'seed2.json'})"]
    md = (out / "hv_expert_uniform.md").read_text()
    assert "over seeds 0, 1 (no results for seed 2)," in md
    assert "seeds 0, 1, 2" not in md
    before = _tree(out)
    assert tables_cli(results, out, "--methods", "modt_p", "nope") == 2
    assert _tree(out) == before  # the earlier tables neither overwritten nor removed
    assert capsys.readouterr().err.strip().splitlines() == [
        f"peda tables: error: unknown method 'nope': not a registered method and no "
        f"results under {results / 'nope'}"]


def test_stage_modules_registered():
    assert "peda.evaluate" in cli.STAGE_MODULES and "peda.report.cli" in cli.STAGE_MODULES


# --- the ablation tables: Med-H / Low-H and 1-dim RTG (paper appendices) -------------------
CHEETAH = "MO-HalfCheetah-v2"


def _write_hv(eval_dir: Path, env: str, quality: str, dist: str, method: str, hv: float,
              seeds=SEEDS, n_points: int = 21, episodes: int = 2) -> None:
    """Hand-made result records of one (method, dataset): seed s has ``hv * (1 + s / 100)``."""
    ds = f"{env}_{N_TRAJ}_{quality}_{dist}"
    for seed in [None] if method == "behavior" else seeds:
        path = (eval_dir / "behavior" / f"{ds}.json" if method == "behavior"
                else eval_dir / method / ds / f"seed{seed}.json")
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps({
            "env_id": env, "method": method, "dataset": ds, "seed": seed, "n_points": n_points,
            "episodes": episodes, "aggregate": "median",
            "metrics": {"hypervolume": hv * (1 + (seed or 0) / 100), "sparsity": 1.0,
                        "return_following_corr": 1.0}}))
        _write_arrays(path, _front(env, hv * (1 + (seed or 0) / 100), n_points))


def _write_arrays(path: Path, agg: np.ndarray) -> None:
    """The ``.npz`` next to a hand-made record (what the IGD and MUL tables read)."""
    from peda.results import npz_bytes

    w = np.linspace(0, 1, len(agg))
    path.with_suffix(".npz").write_bytes(npz_bytes({
        "prefs": np.stack([w, 1 - w], 1), "targets": agg, "returns": agg[:, None, :],
        "aggregated": agg, "lengths": np.full((len(agg), 1), 500)}))


#: HalfCheetah High-H expert hypervolumes of the 1-dim RTG table (x 10^6 scale).
RTG_HV = {"behavior": 5.79e6, "modt_p": 5.73e6, "morvs_p": 5.78e6, "modt": 5.59e6,
          "morvs": 4.19e6, "modt_p_1d": 5.70e6, "morvs_p_1d": 5.77e6, "modt_1d": 4.43e6,
          "morvs_1d": 2.89e6}


def test_rtg_dim_table(tmp_path):
    ev = tmp_path / "eval"
    for m, hv in RTG_HV.items():
        if m != "morvs_1d":
            _write_hv(ev, CHEETAH, "expert", "uniform", m, hv)
    _write_hv(ev, CHEETAH, "expert", "uniform", "morvs_1d", RTG_HV["morvs_1d"], seeds=[0, 1])
    methods = [m for m in RTG_HV if m != "behavior"]
    sel = tb.Selection(ev, [CHEETAH], methods, ["expert"], ["uniform"], N_TRAJ, SEEDS)
    out = tmp_path / "tables"
    tb.write_tables(sel, out)
    md = (out / "hv_rtg_dim.md").read_text()
    header = next(line for line in md.splitlines() if line.startswith("| Dataset"))
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "Dataset", "B", "MODT(P)", "MORvS(P)", "MODT", "MORvS"]
    vec = next(line for line in md.splitlines() if "vector RTG (" in line)
    one = next(line for line in md.splitlines() if "1-dim RTG (" in line)
    row = "| HalfCheetah High-H-Expert, {} RTG (×10^6) | 5.79 | {} ± 0.03 |"
    assert vec.startswith(row.format("vector", "5.79"))
    # The 1-dim row reads the twins: modt_p_1d 5.70 * (1, 1.01, 1.02) -> 5.76 +- 0.03;
    # morvs_1d has seeds 0 and 1 only, and says so.
    assert one.startswith(row.format("1-dim", "5.76"))
    assert "**5.83 ± 0.03**" in one and one.rstrip().endswith("2.90 ± 0.01 (a) |")
    assert "(a) MORvS 1-dim, HalfCheetah High-H-Expert: no result for seed 2" in md
    assert "seeds 0, 1, 2" in md and "Evaluated on 21 preferences x 2 episodes." in md
    r = _csv_rows(out / "hv_rtg_dim.csv")
    row = r["HalfCheetah High-H-Expert, 1-dim RTG"]
    assert float(row["MODT mean"]) == pytest.approx(4.43e6 * 1.01)
    assert row["MORvS n"] == "2"
    assert r"1-dim RTG ($\times 10^{6}$)" in (out / "hv_rtg_dim.tex").read_text()
    # The twins are columns of the ordinary tables too, by their display names.
    assert "MORvS(P) 1-dim" in (out / "hv_expert_uniform.md").read_text()


def test_rtg_dim_table_needs_a_method_and_its_twin():
    from peda.methods import vector_rtg_method

    assert vector_rtg_method("modt_1d") == "modt" and vector_rtg_method("modt") is None
    assert vector_rtg_method("my_method") is None
    assert tb.rtg_dim_pairs(["morvs_p", "morvs_1d", "bc_p", "my_method"]) == []
    assert tb.rtg_dim_pairs(["morvs_1d", "modt_p_1d", "morvs", "modt_p", "bc"]) == [
        ("modt_p", "modt_p_1d"), ("morvs", "morvs_1d")]


def test_dists_table_of_the_paper(tmp_path):
    """HalfCheetah, expert and amateur, High-H / Med-H / Low-H (paper Appendix F)."""
    ev = tmp_path / "eval"
    methods = ["modt_p", "morvs_p", "bc_p", "modt", "morvs", "bc"]
    for q in ("expert", "amateur"):
        for k, d in enumerate(("uniform", "wide", "narrow")):
            for i, m in enumerate(["behavior", *methods]):
                _write_hv(ev, CHEETAH, q, d, m, (5.0 - 0.1 * i - 0.5 * k) * 1e6)
    sel = tb.Selection(ev, [CHEETAH], methods, ["expert", "amateur"],
                       ["narrow", "uniform", "wide"], N_TRAJ, SEEDS)
    out = tmp_path / "tables"
    tb.write_tables(sel, out)
    r = _csv_rows(out / "hv_dists.csv")
    assert list(r) == [f"HalfCheetah {d}-{q}" for q in ("Expert", "Amateur")
                       for d in ("High-H", "Med-H", "Low-H")]
    assert float(r["HalfCheetah Low-H-Amateur"]["B mean"]) == pytest.approx(4.0e6)
    assert float(r["HalfCheetah Med-H-Expert"]["BC mean"]) == pytest.approx(3.9e6 * 1.01)
    md = (out / "hv_dists.md").read_text()
    assert "(High-H, Med-H, Low-H)" in md and "Evaluated on 21 preferences x 2 episodes." in md
    assert "hv_rtg_dim.md" not in {p.name for p in out.iterdir()}


def test_captions_say_which_lattice_the_numbers_used(results):
    """The caption names the points x episodes of the results it reads, per environment
    when they differ (e.g. a 3-objective lattice)."""
    sel = _selection(results, dists=("uniform",))
    share = tb.share_table(sel, "expert", "uniform")
    assert share.caption.endswith("Evaluated on 5 preferences x 1 episode.")
    env = ENVS[-1]
    for path in results.rglob("*.json"):
        rec = json.loads(path.read_text())
        if rec["env_id"] == env and rec["dataset"].endswith("_expert_uniform"):
            rec.update(n_points=28, episodes=3)
            path.write_text(json.dumps(rec))
    share = tb.share_table(sel, "expert", "uniform")
    others = ", ".join(tb.env_label(e) for e in ENVS[:-1])
    assert (f"Evaluated on 5 preferences x 1 episode ({others}); 28 preferences x 3 episodes "
            f"({tb.env_label(env)}).") in share.caption


def test_return_following_table_lists_the_return_conditioned_methods(results, tmp_path):
    """``rf_{q}_{d}``: the return-following correlation per environment for the methods
    whose policies act on the target (BC(P) does not; a user's unregistered method is not
    known to), mean +- s.e. over seeds, the best in bold."""
    out = tmp_path / "tables"
    tb.write_tables(_selection(results), out)
    md = (out / "rf_expert_uniform.md").read_text()
    header = next(line for line in md.splitlines() if line.startswith("| Environment"))
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "Environment", "MODT(P)", "MORvS(P)"]
    r = _csv_rows(out / "rf_expert_uniform.csv")["Hopper"]
    assert float(r["MODT(P) mean"]) == pytest.approx(0.8)          # 0.9, 0.8, 0.7
    assert float(r["MORvS(P) se"]) == pytest.approx(0.1 / math.sqrt(3))
    hopper = next(line for line in md.splitlines() if line.startswith("| Hopper"))
    assert "**0.80 ± 0.06**" in hopper and "| Hopper (r) |" in hopper
    assert tb.return_following_table(_selection(results, methods=["bc_p"]), "expert",
                                     "uniform") is None


def _loop_gaps(env, quality, method, seed):
    """The rf_gap of one synthetic run, by the plain loop of test_following."""
    from tests.test_following import _loop_gap

    hv = hv_value(env, quality, "uniform", method, seed)
    agg = _front(env, hv)
    prefs = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
    return {w: _loop_gap(prefs, agg, agg * 1.1, DATA_MIN, data_max(env, quality), w)
            for w in ("within", "outside")}


def test_return_following_gap_table_is_the_per_seed_loop(results, tmp_path):
    """``rf_gap_{q}_{d}``: per environment a row over the targets in the data's range and one
    over those out of it, for the return-conditioned methods, mean +- s.e. over seeds of the
    plain loop; beside ``rf_{q}_{d}``."""
    out = tmp_path / "tables"
    tb.write_tables(_selection(results), out)
    names = sorted(p.stem for p in out.glob("*.csv"))
    assert [n for n in names if n.startswith("rf_")] == [
        "rf_amateur_uniform", "rf_expert_uniform", "rf_gap_amateur_uniform",
        "rf_gap_expert_uniform"]
    md = (out / "rf_gap_expert_uniform.md").read_text()
    header = next(line for line in md.splitlines() if line.startswith("| Environment"))
    assert [c.strip() for c in header.strip("|").split("|")] == [
        "Environment", "MODT(P)", "MORvS(P)"]
    counted = {"within": 0, "outside": 0}
    for quality in ("expert", "amateur"):
        rows = _csv_rows(out / f"rf_gap_{quality}_uniform.csv")
        for env in ENVS:
            for m in ("modt_p", "morvs_p"):
                per = [_loop_gaps(env, quality, m, s) for s in SEEDS]
                for which, label in tb.GAP_ROW_LABELS.items():
                    vals = [g[which] for g in per if not math.isnan(g[which])]
                    row = rows[f"{tb.env_label(env)}, {label}"]
                    col = tb.display_name(m)
                    assert row[f"{col} n"] == str(len(vals))
                    if len(vals) == 3:
                        counted[which] += 1
                        assert float(row[f"{col} mean"]) == pytest.approx(np.mean(vals))
                        assert float(row[f"{col} se"]) == pytest.approx(
                            np.std(vals, ddof=1) / math.sqrt(3))
    assert counted["within"] == 8 and counted["outside"] >= 4   # both rows are exercised
    metrics = json.loads((out / tb.METRICS_JSON).read_text())
    assert set(metrics["rf_gap_expert_uniform"]) == {
        f"{tb.env_label(e)}, {label}" for e in ENVS for label in tb.GAP_ROW_LABELS.values()}


def test_return_following_gap_of_exact_following_is_zero(results):
    """A policy that achieves exactly its targets sits on the oracle line: gap 0 in both
    rows; with no target out of the data's range that row reads "none", not "missing"."""
    from peda.results import load_result, npz_bytes

    ds = f"MO-Hopper-v2_{N_TRAJ}_expert_uniform"
    for s in SEEDS:
        path = results / "modt_p" / ds / f"seed{s}.json"
        _, arrays = load_result(path)
        arrays["aggregated"] = arrays["targets"].copy()
        path.with_suffix(".npz").write_bytes(npz_bytes(arrays))
    t = tb.return_following_gap_table(_selection(results), "expert", "uniform")
    rows = {r.label: r.cells for r in t.rows}
    for label in tb.GAP_ROW_LABELS.values():
        cell = rows[f"Hopper, {label}"]["MODT(P)"]
        assert cell.values == [0.0, 0.0, 0.0]
    b = results / "behavior" / f"{ds}.json"
    rec = json.loads(b.read_text())
    rec["dataset_returns"]["return_max"] = [1e9, 1e9]   # every target now in range
    b.write_text(json.dumps(rec))
    md = tb.to_markdown(tb.return_following_gap_table(_selection(results), "expert", "uniform"))
    line = next(x for x in md.splitlines() if x.startswith("| Hopper, targets out of range"))
    assert line.split("|")[2:4] == [" none ", " none "]
    assert "missing" not in md


def test_return_following_gap_without_the_data_range_is_missing(results):
    """A behaviour result evaluated without ``--dataset`` has no range to normalise by:
    the environment's gap cells read "missing" with a footnote naming B's file; the other
    environment's are computed."""
    ds = f"MO-Swimmer-v2_{N_TRAJ}_expert_uniform"
    b = results / "behavior" / f"{ds}.json"
    rec = json.loads(b.read_text())
    del rec["dataset_returns"]
    b.write_text(json.dumps(rec))
    t = tb.return_following_gap_table(_selection(results), "expert", "uniform")
    md = tb.to_markdown(t)
    swim = next(x for x in md.splitlines() if x.startswith("| Swimmer, targets in range"))
    assert "missing" in swim
    assert f"no dataset return range ({b}; evaluate-behavior --dataset records it)" in md
    hop = next(x for x in md.splitlines() if x.startswith("| Hopper, targets in range"))
    assert "missing" not in hop
    assert tb.return_following_gap_table(_selection(results, methods=["bc_p"]), "expert",
                                         "uniform") is None
    b.unlink()
    md = tb.to_markdown(tb.return_following_gap_table(_selection(results), "expert", "uniform"))
    assert f"B, Swimmer High-H-Expert: no behaviour result ({b})" in md


def test_a_result_without_the_metric_is_refused_naming_it(results):
    """A result file lacks a metric every current one records: refused in one line naming
    the file and the metric, not worked out from its arrays."""
    path = results / "modt_p" / f"{ENVS[0]}_{N_TRAJ}_expert_uniform" / f"seed{SEEDS[0]}.json"
    rec = json.loads(path.read_text())
    del rec["metrics"]["return_following_corr"]
    path.write_text(json.dumps(rec))
    assert path.with_suffix(".npz").is_file()
    with pytest.raises(ValueError, match=rf"{re.escape(str(path))} has no metric "
                                         r"'return_following_corr'"):
        tb.return_following_table(_selection(results), "expert", "uniform")


# --- IGD and maximum utility loss against B's front ---------------------------------------

def test_igd_and_mul_tables_against_b(results, tmp_path):
    """Per seed against B's front on the same lattice, by the plain loops of test_metrics;
    B missing -> missing cells; the hypervolume tables' bytes are those of the golden files."""
    from tests.test_metrics import loop_igd, loop_mul

    out = tmp_path / "tables"
    tb.write_tables(_selection(results, ("uniform", "narrow")), out)
    _compare_golden(out, [f"{t}.{ext}" for t in GOLDEN_TABLES for ext in ("tex", "md", "csv")])
    prefs = np.stack([np.linspace(0, 1, 5), 1 - np.linspace(0, 1, 5)], 1)
    for key, loop in (("igd", lambda p, r: loop_igd(p, r, True)),
                      ("mul", lambda p, r: loop_mul(p, r, prefs, True))):
        for quality in ("expert", "amateur"):
            rows = _csv_rows(out / f"{key}_{quality}_uniform.csv")
            assert "B mean" not in rows["Hopper"]
            for env, label in (("MO-Hopper-v2", "Hopper"), ("MO-Swimmer-v2", "Swimmer")):
                b = _front(env, hv_value(env, quality, "uniform", "behavior", None))
                for m, col in (("modt_p", "MODT(P)"), ("morvs_p", "MORvS(P)")):
                    vals = [loop(_front(env, hv_value(env, quality, "uniform", m, s)), b)
                            for s in SEEDS]
                    assert float(rows[label][f"{col} mean"]) == pytest.approx(np.mean(vals))
                    assert float(rows[label][f"{col} se"]) == pytest.approx(
                        np.std(vals, ddof=1) / math.sqrt(3))
        # the seeds found are used and the absent one named; ahead of B: negative MUL
        ex = (out / f"{key}_expert_uniform.md").read_text()
        assert "no result for seed 2" in ex and "lower is better" in ex
        assert _csv_rows(out / f"{key}_expert_uniform.csv")["Swimmer"]["BC(P) n"] == "2"
        low = (out / f"{key}_amateur_narrow.md").read_text()
        swim = next(line for line in low.splitlines() if line.startswith("| Swimmer"))
        assert swim.count("missing") == 4 and "no behaviour result" in low
    am = _csv_rows(out / "mul_amateur_uniform.csv")["Swimmer"]
    assert float(am["MORvS(P) mean"]) < 0 < float(am["MODT(P) mean"])
    means = json.loads((out / "metrics.json").read_text())
    assert set(means["igd_expert_uniform"]["Hopper"]) == {"MODT(P)", "MORvS(P)", "BC(P)",
                                                          "my_method"}


def test_igd_needs_the_arrays_and_one_lattice(results, tmp_path, capsys, tables_cli):
    path = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed1.json"
    z = path.with_suffix(".npz")
    good = z.read_bytes()
    z.unlink()
    assert tables_cli(results, tmp_path / "t", *FULL_SELECTION) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "evaluation arrays missing" in err[0] and str(z) in err[0]
    z.write_bytes(good)
    from peda.results import load_result, npz_bytes

    _, arrays = load_result(path)
    arrays["prefs"] = arrays["prefs"][::-1].copy()
    z.write_bytes(npz_bytes(arrays))
    with pytest.raises(ValueError, match="another preference lattice"):
        tb.reference_table(_selection(results), "igd", "expert", "uniform")


def _tamper(path: Path, **changes) -> None:
    rec = json.loads(path.read_text())
    for k, v in changes.items():
        if k.startswith("metrics."):
            rec["metrics"][k.split(".", 1)[1]] = v
        else:
            rec[k] = v
    path.write_text(json.dumps(rec))


@pytest.mark.parametrize("change,message", [
    ({"metrics.hypervolume": float("nan")}, "metric 'hypervolume' is nan, not a finite number"),
    ({"metrics.hypervolume": float("inf")}, "metric 'hypervolume' is inf, not a finite number"),
    ({"metrics.hypervolume": -5.0}, "metric 'hypervolume' is -5.0, below its least possible "
                                    "value 0"),
    ({"metrics.sparsity": -1.0}, "metric 'sparsity' is -1.0, below its least possible value 0"),
    ({"metrics.hypervolume": "12"}, "metric 'hypervolume' is '12', not a number"),
    ({"method": "morvs_p"}, "holds method 'morvs_p', but its path is that of method 'modt_p'"),
    ({"dataset": f"MO-Hopper-v2_{N_TRAJ}_amateur_uniform"},
     f"holds dataset 'MO-Hopper-v2_{N_TRAJ}_amateur_uniform', but its path is that of dataset "
     f"'MO-Hopper-v2_{N_TRAJ}_expert_uniform'"),
    ({"seed": 7}, "holds seed 7, but its path is that of seed 1"),
], ids=["nan", "inf", "negative-hv", "negative-sp", "string", "method", "dataset", "seed"])
def test_tables_refuse_a_tampered_result_file_in_one_line(change, message, results, tmp_path,
                                                          capsys, tables_cli):
    """A result is checked before a table uses it: a NaN hypervolume prints no ``nan``
    cell, a negative one does not become the bold best, and a record of another run placed
    at this one's path is named; nothing is written."""
    path = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed1.json"
    _tamper(path, **change)
    out = tmp_path / "t"
    assert tables_cli(results, out, *FULL_SELECTION) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("peda tables: error: evaluation result "), err
    assert str(path) in err[0] and message in err[0], err[0]
    assert not out.exists() or not any(out.rglob("*"))


def test_tables_refuse_non_finite_result_arrays_and_a_tampered_behaviour_result(
        results, tmp_path, capsys, tables_cli):
    from peda.results import load_result, npz_bytes

    path = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed1.json"
    _, arrays = load_result(path)
    arrays["aggregated"][2, 0] = np.nan
    path.with_suffix(".npz").write_bytes(npz_bytes(arrays))
    with pytest.raises(ValueError, match=r"seed1\.npz: 'aggregated' is not finite"):
        tb.reference_table(_selection(results), "igd", "expert", "uniform")
    b = results / "behavior" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform.json"
    _tamper(b, **{"metrics.hypervolume": -1.0})
    out = tmp_path / "t"
    assert tables_cli(results, out, *FULL_SELECTION) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(b) in err[0] and "below its least possible value" in err[0]
    assert not out.exists() or not any(out.rglob("*"))


def test_a_nan_return_following_correlation_is_still_a_result(results):
    """NaN is the correlation's value when every objective's targets or returns are
    constant: that record is used, as before."""
    path = results / "modt_p" / f"MO-Hopper-v2_{N_TRAJ}_expert_uniform" / "seed1.json"
    _tamper(path, **{"metrics.return_following_corr": float("nan")})
    assert tb.return_following_table(_selection(results), "expert", "uniform") is not None
