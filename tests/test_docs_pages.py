"""The documentation cannot drift from the code and the configs (docs/index.md).

- The generated reference pages (docs/reference/) equal what ``peda docs-reference`` makes.
- Every number a page states about a config is marked, ``<!--n FILE EXPR-->VALUE``, and
  equals what the config (read by the package, job counts by ``Plan``) gives; ``<!--n code
  MODULE.NAME-->VALUE`` marks a constant of the package; a run time is marked
  ``<!--r-->TEXT<!--/r-->`` and must be what docs/results.md says. On the pages that
  describe the configs (the README, the tutorials, the reference pages written by hand),
  a count of episodes, trajectories, jobs, seeds or preferences without a marker fails;
  the explanation pages recount measurements at the settings of their own studies.
- No date and no commit hash outside docs/results.md (and a CHANGELOG.md).
- The tutorials' short commands run as written: the Python snippets of "use the datasets in
  your own code" (at a toy size; the trained-policy one on a tiny trained policy), every
  ``peda check-config`` line on a shipped config, every ``snakemake -n`` line, and the
  module and overlay of "add a method" (the toy environment's: tests/test_toy_env.py).
- A section a page or a docstring names (``page.md "Section"``) exists.
- A step count docs/decisions.md states is a budget of a shipped config or a study's rung.
"""

from __future__ import annotations

import functools
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[1]
PAGES = [REPO / "README.md", *sorted((REPO / "docs").rglob("*.md"))]
#: The pages that may carry dates and commit hashes: the run history lives there.
HISTORY = {REPO / "docs/results.md", REPO / "CHANGELOG.md"}
TUTORIALS = sorted((REPO / "docs/tutorials").glob("*.md"))

_NUMBER_MARK = re.compile(r"<!--n (\S+) (\S+)-->\s*([0-9][0-9,.]*)")
_RESULT_MARK = re.compile(r"<!--r-->(.+?)<!--/r-->", re.S)
_ANY_MARK = re.compile(r"<!--n \S+ \S+-->\s*[0-9][0-9,.]*|<!--r-->.+?<!--/r-->", re.S)
#: A count of one of the config's quantities, written in prose.
_COUNTED = re.compile(r"(?<![\w.\-/`])([0-9][0-9,]*)(?: [a-z()-]+){0,2}? "
                      r"(episodes?|trajector(?:y|ies)|jobs?|seeds?|points?|preferences?)\b")
_DATE = re.compile(r"\b20[0-9]{2}-[01][0-9]-[0-3][0-9]\b|\b(?:January|February|March|April|"
                   r"May|June|July|August|September|October|November|December) 20[0-9]{2}\b")
#: A commit hash: 7-40 lowercase hex characters with a letter and a digit, or 7-12 hex
#: characters in backticks (a short hash may be all digits).
_HASH = re.compile(r"(?<![\w./#-])(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}(?![\w-])"
                   r"|(?<=`)[0-9a-f]{7,12}(?=`)")
#: The pages that describe the configs, where every count of a config quantity is marked.
CONFIG_PAGES = [REPO / "README.md", REPO / "docs/index.md", *TUTORIALS,
                *(REPO / "docs" / n for n in ("workflow.md", "evaluation.md", "datasets.md",
                                              "architecture.md"))]
_FENCE = re.compile(r"```(\w*)\n(.*?)```", re.S)


def _rel(p: Path) -> str:
    return p.relative_to(REPO).as_posix()


# --- (1) the generated reference pages ---------------------------------------------------

def test_reference_pages_equal_freshly_generated_ones():
    from peda.reference.cli import generate

    stale = [name for name, text in generate().items()
             if (REPO / "docs/reference" / name).read_text() != text]
    assert not stale, (f"docs/reference/{', '.join(stale)} out of date: run "
                       f"`peda docs-reference`")


def test_the_config_reference_names_every_schema_key():
    from peda.reference.cli import generate
    from peda.workflow.config import load_schema

    page = generate()["config.md"]
    for key in load_schema()["properties"]:
        assert f"| `{key}` |" in page


def test_docs_reference_check_flags_a_stale_page(tmp_path, capsys):
    from peda.cli import main

    assert main(["docs-reference", "--out", str(tmp_path)]) == 0
    assert main(["docs-reference", "--out", str(tmp_path), "--check"]) == 0
    (tmp_path / "cli.md").write_text("old\n")
    assert main(["docs-reference", "--out", str(tmp_path), "--check"]) == 1
    assert "cli.md out of date" in capsys.readouterr().err


# --- (2) config-derived numbers ----------------------------------------------------------

@functools.lru_cache(maxsize=None)
def _config(name: str) -> dict:
    from peda.workflow.config import read_config_file, validate_config

    return validate_config(read_config_file(REPO / "config" / name))


@functools.lru_cache(maxsize=None)
def _plan(name: str):
    from peda.workflow.plan import Plan

    return Plan.from_file(REPO / "config" / name, root=REPO)


def _value(config: str, expr: str):
    """What ``expr`` is in ``config``: a dotted key, ``len:KEY``, ``points:ENV`` (its
    lattice size), ``oodpoints:ENV`` (its size on the ``ood`` target's lattice), ``jobs``
    (all jobs of the default target), ``jobs:tables`` (those ``results/tables`` needs),
    ``jobs:ablations`` / ``jobs:ood`` (what those targets add; ``jobs:ablations:STAGE`` one
    stage's) or ``jobs:STAGE``."""
    if config == "code":
        import importlib

        module, _, name = expr.rpartition(".")
        return getattr(importlib.import_module(module), name)
    if "/" in config:           # another YAML file of the repository, e.g. a profile
        return _dig(yaml.safe_load((REPO / config).read_text()), expr)
    cfg = _config(config)
    kind, _, arg = expr.partition(":")
    if kind == "len":
        return len(_dig(cfg, arg))
    if kind in ("points", "oodpoints"):
        from peda.envs import get_task
        from peda.evaluate import config_divisions
        from peda.preferences import simplex_grid

        protocol = cfg["eval"] if kind == "points" else _plan(config).ood_protocol
        return len(simplex_grid(get_task(arg).n_obj, config_divisions(protocol, arg)))
    if kind == "jobs":
        plan = _plan(config)
        counts = plan.summary()
        if not arg:
            return sum(counts.values())
        if arg == "tables":
            return sum(v for k, v in counts.items() if k not in ("variant", "dataset_stats", "plots"))
        target, _, stage = arg.partition(":")
        if target in ("ablations", "ood"):
            extra = plan.ablation_summary() if target == "ablations" else plan.ood_summary()
            return extra[stage] if stage else sum(extra.values())
        return counts[arg]
    return _dig(cfg, expr)


def _dig(cfg: dict, dotted: str):
    for part in dotted.split("."):
        cfg = cfg[part]
    return cfg


def _marks():
    for page in PAGES:
        for m in _NUMBER_MARK.finditer(page.read_text()):
            yield pytest.param(page, *m.groups(), id=f"{_rel(page)}:{m.group(1)}:{m.group(2)}")


@pytest.mark.parametrize(("page", "config", "expr", "stated"), list(_marks()))
def test_a_marked_number_is_the_configs(page, config, expr, stated):
    actual = _value(config, expr)
    assert float(stated.rstrip(".").replace(",", "")) == float(actual), \
        f"{_rel(page)} states {stated} for {expr} of config/{config}, which gives {actual}"


def test_the_pages_mark_numbers():
    # The checks above have work to do: the tutorials and the README state config numbers.
    marked = {p for p in PAGES if _NUMBER_MARK.search(p.read_text())}
    assert REPO / "README.md" in marked and REPO / "docs/tutorials/first-run.md" in marked


@pytest.mark.parametrize("page", PAGES, ids=_rel)
def test_a_marked_run_time_is_the_results_pages(page):
    results = " ".join((REPO / "docs/results.md").read_text().split())
    for text in _RESULT_MARK.findall(page.read_text()):
        assert " ".join(text.split()) in results, \
            f"{_rel(page)} states {text!r}, which docs/results.md does not"


def _prose(text: str) -> str:
    """The text outside code blocks, inline code and the marked numbers."""
    return re.sub(r"`[^`\n]*`", " ", _FENCE.sub(" ", _ANY_MARK.sub(" MARKED ", text)))


@pytest.mark.parametrize("page", [p for p in CONFIG_PAGES if p.is_file()], ids=_rel)
def test_no_unmarked_count_of_a_config_quantity(page):
    stray = [m.group(0) for m in _COUNTED.finditer(" ".join(_prose(page.read_text()).split()))]
    assert not stray, (f"{_rel(page)} states config numbers without a marker "
                       f"(<!--n FILE EXPR-->VALUE, tests/test_docs_pages.py): {stray}")


def test_the_stray_number_check_catches_one():
    text = "The default run has 255 jobs and <!--n config.yaml jobs-->255 jobs; `3 seeds`."
    assert [m.group(0) for m in _COUNTED.finditer(_prose(text))] == ["255 jobs"]
    assert [m.group(0) for m in _COUNTED.finditer("41 x 2 episodes")] == ["2 episodes"]
    assert [m.group(0) for m in _COUNTED.finditer("toy size: 1 seed")] == ["1 seed"]


def test_the_datasets_tutorial_uses_the_default_size():
    text = (REPO / "docs/tutorials/datasets.md").read_text()
    assert f"n_traj={_config('config.yaml')['datasets']['n_traj']})" in text


# --- (3) no dates or hashes outside the results page -------------------------------------

@pytest.mark.parametrize("page", [p for p in PAGES if p not in HISTORY], ids=_rel)
def test_no_date_or_commit_hash_outside_the_results_page(page):
    text = page.read_text()
    found = _DATE.findall(text) + [h for h in _HASH.findall(text)]
    assert not found, f"{_rel(page)} has dates or commit hashes (they go on docs/results.md): {found}"


def test_the_history_check_catches_a_date_and_a_hash():
    text = "Measured 2026-12-21 on a fresh clone of `6111235`, in December 2026; 1e-4, 0x5EED."
    assert _DATE.findall(text) == ["2026-12-21", "December 2026"]
    assert _HASH.findall(text) == ["6111235"]


# --- (4) the tutorials' short commands run as written ------------------------------------

def _blocks(page: Path, lang: str) -> list[str]:
    return [body for kind, body in _FENCE.findall(page.read_text()) if kind == lang]


def _commands(prefix: str) -> list[tuple[Path, str]]:
    out = []
    for page in TUTORIALS:
        for body in _blocks(page, "bash"):
            for line in body.splitlines():
                line = line.split("#", 1)[0].strip()
                if line.startswith(prefix):
                    out.append((page, line))
    return out


def test_the_tutorials_have_commands_to_check():
    assert _commands("peda check-config") and _commands("snakemake -n")


@pytest.mark.parametrize(("page", "line"), [c for c in _commands("peda check-config")
                                            if c[0].name not in ("add-method.md",
                                                                 "add-environment.md")],
                         ids=lambda v: v if isinstance(v, str) else _rel(v))
def test_a_tutorials_check_config_line_runs(page, line, monkeypatch, capsys):
    from peda.cli import main

    monkeypatch.chdir(REPO)
    args = shlex.split(line)[1:]
    assert (REPO / args[args.index("--config") + 1]).is_file(), \
        "a config the tutorial asks you to write: test_the_add_method_tutorial_checks_out"
    assert main(args) == 0, capsys.readouterr().err
    assert ": valid;" in capsys.readouterr().out


def _add_method_commands():
    return [c for c in _commands("peda check-config") if c[0].name == "add-method.md"]


@pytest.mark.slow
@pytest.mark.parametrize(("page", "line"), _commands("snakemake -n"),
                         ids=lambda v: v if isinstance(v, str) else _rel(v))
def test_a_tutorials_dry_run_runs(page, line):
    # A dry run plans the DAG and writes only Snakemake's own (git-ignored) state.
    args = shlex.split(line)[1:]
    p = subprocess.run([sys.executable, "-m", "snakemake", *args, "--nolock"],
                       cwd=REPO, capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stderr[-2000:]


def test_the_datasets_tutorial_runs_at_a_toy_size(tmp_path, monkeypatch, capsys):
    # The snippet as written, with 2 trajectories collected into a scratch workflow
    # directory whose config reads the shipped ensembles.
    snippets = [b for b in _blocks(REPO / "docs/tutorials/datasets.md", "python")
                if "load_policy" not in b]
    assert len(snippets) >= 2
    cfg = yaml.safe_load((REPO / "config/config.yaml").read_text())
    cfg["behavior"]["dir"] = str(REPO / "data/behavior")
    (tmp_path / "config").mkdir()
    (tmp_path / "config/config.yaml").write_text(yaml.safe_dump(cfg))
    n = _config("config.yaml")["datasets"]["n_traj"]
    code = "\n".join(snippets).replace(
        f"n_traj={n})", f"n_traj=2, workdir={str(tmp_path)!r})")
    assert "n_traj=2" in code
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "docs/tutorials/datasets.md", "exec"), {})
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("2 ")


def test_the_trained_policy_snippet_runs(tmp_path, capsys):
    # The snippet of "Use a trained policy" as written, on a BC(P) policy trained 2 steps on
    # a tiny Swimmer dataset in place of the workflow's artifact.
    from peda.datasets import load
    from peda.rtg import RTGRegressor
    from peda.training.seeds import train_seeds
    from tests.test_evaluate import _tiny_dataset

    [snippet] = [b for b in _blocks(REPO / "docs/tutorials/datasets.md", "python")
                 if "load_policy" in b]
    where = "results/models/bc_p/MO-Swimmer-v2_200_expert_uniform/seed0"
    assert f'"{where}"' in snippet
    h5 = tmp_path / "MO-Swimmer-v2_4_expert_uniform.h5"
    _tiny_dataset(h5)
    ds = load(h5)
    reg = RTGRegressor.fit(ds.preferences, ds.returns, env_id="MO-Swimmer-v2")
    (out,) = train_seeds("bc_p", ds, reg, [0], str(tmp_path / "m" / "seed{seed}"),
                         overrides=["steps=2"], device="cpu", threads=1, progress=False)
    exec(compile(snippet.replace(where, str(out)), "docs/tutorials/datasets.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert lines[0] == "bc_p MO-Swimmer-v2 2"
    assert len(lines[1].strip("[]").split()) == 2          # the mean return vector
    assert lines[2] == "(3, 2, 2)"


# --- (5) a section a page or a docstring names exists -----------------------------------

_SECTION_REF = re.compile(r"([a-z_/-]+\.md)\)?,? \"([^\"]+)\"")


def _headings(page: Path) -> list[str]:
    return [h.strip() for h in re.findall(r"^#+ (.+)$", page.read_text(), re.M)]


def _section_refs():
    sources = [*PAGES, *sorted((REPO / "src/peda").rglob("*.py"))]
    for src in sources:
        for target, section in _SECTION_REF.findall(src.read_text()):
            page = (REPO / target) if target.startswith("docs/") else (
                (src.parent / target) if src.suffix == ".md" else REPO / "docs" / target)
            if page.suffix == ".md" and page.is_file():
                yield src, page, " ".join(section.split())


def test_a_named_section_exists():
    assert len(list(_section_refs())) > 20     # the check has work to do
    missing = sorted({f"{_rel(src)} -> {_rel(page)} \"{section}\""
                      for src, page, section in _section_refs()
                      if not any(h.startswith(section) or h.startswith(f"`{section}`")
                                 or section in h for h in _headings(page))})
    assert not missing, "sections named but not found:\n" + "\n".join(missing)


def test_the_add_method_tutorial_checks_out(tmp_path, monkeypatch):
    # Its module added to the package (as test_methods does), its overlay written next to a
    # copy of the default config under the name its `peda check-config` line gives: the
    # config is valid, the method's hyperparameters checked, and its jobs are in the plan.
    # (check-config itself also wants the module's file under src/peda/methods.)
    import peda.methods as pkg
    from peda.methods import registry
    from peda.workflow.plan import Plan
    from peda.workflow.stages import train_args

    page = REPO / "docs/tutorials/add-method.md"
    module = _blocks(page, "python")[0]
    overlay = next(b for b in _blocks(page, "yaml") if b.startswith("# config/"))
    [(_, line)] = _add_method_commands()
    config = shlex.split(line)[shlex.split(line).index("--config") + 1]
    assert overlay.startswith(f"# {config}\n")
    (tmp_path / "methods").mkdir()
    (tmp_path / "methods/linear_tutorial.py").write_text(module)
    (tmp_path / "config").mkdir()
    (tmp_path / "config/config.yaml").write_text((REPO / "config/config.yaml").read_text())
    (tmp_path / config).write_text(overlay)
    monkeypatch.chdir(REPO)
    pkg.__path__.append(str(tmp_path / "methods"))
    try:
        registry.discover(refresh=True)
        plan = Plan.from_file(tmp_path / config, root=REPO)
        mine = plan.train_jobs("linear_p")
        args = train_args(plan, "linear_p", mine[0][1])
    finally:
        pkg.__path__.remove(str(tmp_path / "methods"))
        registry.METHODS.pop("linear_p", None)
    base = _plan("config.yaml")
    assert len(mine) == len(base.train_datasets())
    assert len(plan.train_jobs()) == len(base.train_jobs()) + len(mine)
    stated = yaml.safe_load(overlay)["method_params"]["linear_p"]
    assert {k: args["overrides"][k] for k in stated} == stated   # the overlay's values


# --- (6) the budgets decisions.md states -------------------------------------------------

def _ints(node):
    if isinstance(node, bool):
        return
    if isinstance(node, int):
        yield node
    elif isinstance(node, dict):
        for v in node.values():
            yield from _ints(v)
    elif isinstance(node, list):
        for v in node:
            yield from _ints(v)


def test_every_step_count_on_the_decisions_page_is_a_budget_or_a_rung():
    # A number of steps the page states is a budget of a shipped config or a rung of a
    # study's ladder, so the page cannot keep a budget the configs no longer have.
    known = set()
    for name in ("config.yaml", "prmorl.yaml"):
        cfg = _config(name)
        known |= set(_ints(cfg.get("method_params", {})))
        known |= set(_ints(cfg.get("method_env_params", {})))
    for study in (REPO / "studies").glob("*/study.yaml"):
        spec = yaml.safe_load(study.read_text())
        known |= set(spec.get("ladder", []))
        for sets in spec.get("archs", {}).values():
            known |= set(sets.get("ladder", []))
    text = _prose((REPO / "docs/decisions.md").read_text())
    stated = [int(n.replace(",", "")) for n in re.findall(
        r"\b([0-9][0-9,]*) (?:[A-Za-z()]+ ){0,2}steps\b(?! of context)", text)]
    assert stated, "the page states no step counts: the check has no work"
    assert not set(stated) - known, f"not a budget or a rung: {sorted(set(stated) - known)}"
