"""The budget study: hypervolume as a share of B against training steps and CPU-seconds.

For each (environment, quality, method, architecture, seed) of a study config
(``studies/NAME/study.yaml``; schema ``workflow/schemas/budget.schema.yaml``) one training run
goes to the top of the step ladder (the study's, or an arch's own ``ladder``, for archs whose
steps cost more or less); at every rung the weights are evaluated on the study's
lattice as they are (the run is not interrupted, and the snapshot evaluation leaves the
training RNG untouched, so rung ``k`` is exactly a ``k``-step run: nothing in the trainer
depends on the total step count, except a decaying ``lr_schedule``, which a study therefore
trains with a one-rung ladder). The datasets, regressors and B are the default run's:
the same collection command and seed, the RTG fitted on the expert data (paper Appendix D).

Each finished run is one line of ``OUT/runs.jsonl`` (its identity, B's hypervolume, one row
per rung and its provenance) and B's hypervolume on the study's lattice one line of
``behavior.jsonl`` beside the study folders (shared by them), so an interrupted study
resumes where it stopped and a study with
more seeds or rungs reuses what it has. ``peda budget-study`` runs what is missing and writes
``OUT/budget.md`` (mean +- s.e. over seeds, the plateau and the smallest rung within
``plateau_fraction`` of it) and ``OUT/budget.png`` (curves against steps and CPU-seconds).
docs/methods.md "Budgets" explains how the default config's budgets come from it.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

SCHEMA = "workflow/schemas/budget.schema.yaml"
#: The workflow config whose ``method_params`` give a study's runs their base values
#: (the study key ``base_config``).
DEFAULT_BASE_CONFIG = "config/config.yaml"
#: An arch's key for values that differ by environment: ``by_env: {ENV: {key: value}}``.
BY_ENV = "by_env"
#: An arch's key for a step ladder of its own, in place of the study's ``ladder``: where a
#: step costs more or less (a batch size), equal CPU-seconds are other step counts.
LADDER = "ladder"
#: Where the studies live, one folder each: ``study.yaml`` and its outputs (``out``).
STUDIES = "studies"
#: A study's tables in its ``out``: one JSON object a line, each with its ``identity``.
RUNS = "runs.jsonl"
BEHAVIOR = "behavior.jsonl"
#: Per table, what a record is and the identity fields that name one: a new record with the
#: same values replaces the stored one (made with another identity).
TABLES = {RUNS: ("budget study run", ("env", "quality", "method", "arch", "seed")),
          BEHAVIOR: ("budget study behaviour result", ("env", "quality", "eval", "behavior_dir"))}


# --- config ----------------------------------------------------------------------------
def load_study(path: str | os.PathLike) -> dict:
    """The study config, validated against its schema (one-line errors naming the key)."""
    import yaml

    from peda.workflow.config import ConfigError, _check_finite, _error_line, repo_root

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"budget study config not found: {path}")
    try:
        cfg = yaml.safe_load(path.read_text())
    except yaml.YAMLError as e:
        raise ValueError(f"{path}: not valid YAML ({str(e).splitlines()[0]})") from None
    import jsonschema

    try:
        _check_finite(cfg, [])   # a schema's number ranges accept NaN
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None
    schema = yaml.safe_load((repo_root() / SCHEMA).read_text())
    validator = jsonschema.Draft7Validator(schema)
    errors = sorted(validator.iter_errors(cfg if cfg is not None else {}), key=lambda e: e.path)
    if errors:
        raise ConfigError(f"{path}: {_error_line(errors[0])}")
    from peda.envs import get_task
    from peda.methods import get_method

    for env in [*cfg["envs"], *(cfg["eval"].get("divisions_by_env") or {})]:
        try:
            get_task(env)
        except (KeyError, ValueError) as e:
            raise ConfigError(f"{path}: {e}") from None
    from peda.workflow.config import read_config_file

    cfg["ladder"] = sorted(set(int(k) for k in cfg["ladder"]))
    for sets in cfg["archs"].values():
        if LADDER in sets:
            sets[LADDER] = sorted(set(int(k) for k in sets[LADDER]))
    base = Path(cfg.get("base_config", DEFAULT_BASE_CONFIG))
    base = base if base.is_absolute() else repo_root() / base
    try:
        cfg["base_params"] = read_config_file(base).get("method_params", {})
    except (OSError, ValueError) as e:
        raise ConfigError(f"{path}: base_config: {e}") from None
    for arch, sets in cfg["archs"].items():
        for env in sets.get(BY_ENV) or {}:
            if env not in cfg["envs"]:
                raise ConfigError(f"{path}: archs.{arch}.{BY_ENV}: {env} is not one of the "
                                  f"study's envs ({', '.join(cfg['envs'])})")
    for m in cfg["methods"]:
        get_method(m)
        for arch in cfg["archs"]:
            for env in [None, *(cfg["archs"][arch].get(BY_ENV) or {})]:
                for q in [None] if env is None else cfg["qualities"]:
                    try:
                        conf = run_config(cfg, m, arch, env, q)
                    except ValueError as e:
                        where = f"{BY_ENV}.{env} " if env else ""
                        raise ConfigError(f"{path}: archs.{arch} {where}for {m}: {e}") \
                            from None
                    if len(arch_ladder(cfg, arch)) > 1 and conf.lr_schedule != "constant":
                        raise ConfigError(
                            f"{path}: archs.{arch}: lr_schedule depends on the run's length, so "
                            f"its rungs are not runs of their own length; give it a ladder of "
                            f"one rung")
    return cfg


def arch_ladder(cfg: dict, arch: str) -> list[int]:
    """The rungs of ``arch``'s runs: its own ``ladder`` entry, else the study's."""
    return cfg["archs"][arch].get(LADDER, cfg["ladder"])


def ladders(cfg: dict) -> list[int]:
    """Every rung of the study, over all its archs (the report's columns)."""
    return sorted(set().union(*(arch_ladder(cfg, a) for a in cfg["archs"])))


def run_overrides(cfg: dict, method: str, arch: str, env: str | None = None,
                  quality: str | None = None) -> dict:
    """What a study's run of ``method`` with ``arch`` on ``env``'s ``quality`` data sets
    over the method's config dataclass: the base config's ``method_params`` entry of the
    method (as a workflow job without per-environment entries), ``archs.ARCH`` on top, then
    the arch's ``by_env.ENV`` entry, whose ``expert:`` / ``amateur:`` entry wins on that
    quality's data (the layering of ``method_env_params``: values that differ by
    environment, such as the PRMORL authors' conservative weights), trained to the top of
    the arch's ladder (:func:`arch_ladder`)."""
    top = max(arch_ladder(cfg, arch))
    from peda.workflow.config import split_env_entry

    sets = dict(cfg["archs"][arch])
    sets.pop(LADDER, None)
    env_sets, quality_sets = split_env_entry((sets.pop(BY_ENV, None) or {}).get(env, {}),
                                             quality)
    return {**cfg["base_params"].get(method, {}), **sets, **env_sets, **quality_sets,
            "steps": top, "checkpoint_every": top}


def run_config(cfg: dict, method: str, arch: str, env: str | None = None,
               quality: str | None = None):
    """The checked config a study's run trains with (:func:`run_overrides`)."""
    from peda.methods import get_method

    return get_method(method).make_config(run_overrides(cfg, method, arch, env, quality))


def runs(cfg: dict) -> list[tuple]:
    """Every (env, quality, method, arch, seed) of the study, most informative first:
    seed-major, so a study stopped half-way has whole curves for the first seeds."""
    return [(env, q, m, a, s) for s in cfg["seeds"] for env in cfg["envs"]
            for q in cfg["qualities"] for m in cfg["methods"] for a in cfg["archs"]]


def run_identity(cfg: dict, env: str, quality: str, method: str, arch: str, seed: int) -> dict:
    """What a run's result depends on; a stored run with another identity is redone. The
    arch's own ladder counts as ``ladder``, not among its ``sets``: a run is the same run
    whether the study or the arch gives its rungs."""
    sets = {k: v for k, v in cfg["archs"][arch].items() if k != LADDER}
    return {"env": env, "quality": quality, "method": method, "arch": arch, "seed": seed,
            "sets": sets, "ladder": arch_ladder(cfg, arch), "data": cfg["data"],
            "eval": eval_identity(cfg, env)}


# --- the tables ------------------------------------------------------------------------
def read_table(out: str | os.PathLike, table: str) -> list[dict]:
    """The records of ``table`` (:data:`TABLES`) in ``out``, in file order; none when the
    file does not exist."""
    path = Path(out) / table
    what = TABLES[table][0]
    if not path.is_file():
        return []
    records = []
    for i, line in enumerate(path.read_text().splitlines(), 1):
        try:
            rec = json.loads(line)
        except json.JSONDecodeError as e:
            raise ValueError(f"corrupt {what} table {path}: line {i} is not valid JSON ({e})") \
                from None
        if not isinstance(rec, dict) or not isinstance(rec.get("identity"), dict):
            raise ValueError(f"corrupt {what} table {path}: line {i} has no identity")
        records.append(rec)
    return records


def store(out: str | os.PathLike, table: str, rec: dict) -> Path:
    """Add ``rec`` to ``table`` in ``out`` (in place of the record its key fields name, if
    any: :data:`TABLES`), written to a temporary file and renamed over the table."""
    from peda.provenance import json_default, write_text_atomic

    key = TABLES[table][1]
    name = tuple(rec["identity"][k] for k in key)
    records = read_table(out, table)
    for i, r in enumerate(records):
        if tuple(r["identity"].get(k) for k in key) == name:
            records[i] = rec
            break
    else:
        records.append(rec)
    return write_text_atomic(Path(out) / table, "".join(json.dumps(r, default=json_default) + "\n"
                                           for r in records))


# --- inputs shared with the default run ------------------------------------------------
def dataset(cfg: dict, env: str, quality: str, progress: bool) -> Path:
    """The default run's dataset file, collected with the same command when missing."""
    from peda.collect import CollectConfig, collect
    from peda.workflow.layout import DatasetId

    d = cfg["data"]
    ds = DatasetId(env, d["n_traj"], quality, d["dist"])
    path = Path(ds.path)
    if not path.is_file():
        collect(CollectConfig(env, quality, d["dist"], d["n_traj"], d["seed"],
                              batch_size=d["batch_size"], behavior_dir=d["behavior_dir"]),
                path, progress=progress)
    return path


def lattice_for(cfg: dict, env: str) -> np.ndarray:
    """``env``'s lattice, by the default run's rule (``eval.divisions_by_env`` first)."""
    from peda.envs import get_task
    from peda.evaluate import config_divisions, lattice

    return lattice(get_task(env).n_obj, config_divisions(cfg["eval"], env))


def eval_identity(cfg: dict, env: str) -> dict:
    """The evaluation protocol of ``env``'s runs as it enters their identity: the ``eval``
    block without ``divisions_by_env``, plus ``divisions`` where that names ``env``. So
    adding an entry for one environment leaves the stored runs of the others valid."""
    e = {k: v for k, v in cfg["eval"].items() if k != "divisions_by_env"}
    by_env = cfg["eval"].get("divisions_by_env") or {}
    if env in by_env:
        e["divisions"] = int(by_env[env])
    return e


def behavior_hv(cfg: dict, out: Path, env: str, quality: str, progress: bool) -> float:
    """B's hypervolume on the study's lattice (stored beside the study: :func:`behavior_roots`)."""
    from peda.behavior.ensemble import load_ensemble
    from peda.evaluate import evaluate_behavior

    e = cfg["eval"]
    identity = {"env": env, "quality": quality, "eval": eval_identity(cfg, env),
                "behavior_dir": cfg["data"]["behavior_dir"]}
    stored = _find_stored([rec for root in behavior_roots(cfg, out)
                           for rec in read_table(root, BEHAVIOR)], identity)
    if stored is not None:
        return float(stored["hv"])
    ens = load_ensemble(env, root=cfg["data"]["behavior_dir"])
    res = evaluate_behavior(ens, quality, lattice_for(cfg, env), e["episodes"], e["seed"],
                            e["aggregate"], progress=progress)
    hv = float(res.metrics()["hypervolume"])
    store(behavior_roots(cfg, out)[0], BEHAVIOR, {"identity": identity, "hv": hv})
    return hv


# --- one run ---------------------------------------------------------------------------
def study_run(cfg: dict, out: Path, env: str, quality: str, method: str, arch: str, seed: int,
              progress: bool = False) -> dict:
    """Train one run to the top of the ladder, evaluating every rung; returns its record
    (the caller stores it: :func:`store` in ``OUT/runs.jsonl``)."""
    import tempfile

    import torch

    from peda.evaluate import evaluate_policy, return_following_corr
    from peda.metrics import hypervolume, sparsity
    from peda.provenance import provenance, write_json_atomic
    from peda.rtg import DEFAULT_BINS, RTGRegressor
    from peda.train import Trainer
    from peda.training.export import policy_meta
    import peda.datasets as datasets

    identity = run_identity(cfg, env, quality, method, arch, seed)
    torch.set_num_threads(1)
    expert = dataset(cfg, env, "expert", progress)
    data = expert if quality == "expert" else dataset(cfg, env, quality, progress)
    eds = datasets.load(expert)
    reg = RTGRegressor.fit_dataset(eds, None, DEFAULT_BINS, data_hash=datasets.identity(eds),
                                   dataset=expert.stem)
    hv_b = behavior_hv(cfg, out, env, quality, progress)
    prefs = lattice_for(cfg, env)
    targets = reg.predict(prefs)
    e = cfg["eval"]
    rungs = set(arch_ladder(cfg, arch))
    rows: list[dict] = []
    clock = {"cpu": 0.0, "since": time.process_time()}

    def on_step(step, learner):
        if step not in rungs:
            return
        clock["cpu"] += time.process_time() - clock["since"]
        with torch.random.fork_rng():      # building the policy must not move the stream
            meta = policy_meta(trainer, learner, step, [])
            meta["config"] = {**meta["config"], "steps": step}
            learner.train(False)
            policy = trainer.spec.policy_cls(meta, learner.export(), "cpu")
            res = evaluate_policy(policy, env, prefs, targets, e["episodes"], e["seed"],
                                  e["aggregate"], progress=progress,
                                  desc=f"{method}/{arch} seed {seed} @ {step}")
            learner.train(True)
        points = res.aggregated
        hv = float(hypervolume(points))
        rows.append({"steps": step, "train_cpu_s": round(clock["cpu"], 2), "hv": hv,
                     "share": hv / hv_b if hv_b > 0 else float("nan"),
                     "sparsity": float(sparsity(points)),
                     "return_following_corr": return_following_corr(prefs, points, targets)})
        clock["since"] = time.process_time()

    with tempfile.TemporaryDirectory(prefix="peda-budget-") as tmp:
        trainer = Trainer(method, data, reg, seed, tmp,
                          overrides=run_overrides(cfg, method, arch, env, quality),
                          device="cpu",
                          threads=1, progress=progress, resume=False)
        trainer.run(on_step=on_step)
    return {"identity": identity, "hv_b": hv_b, "rows": rows,
            "provenance": provenance(inputs={"dataset": data}, config=identity)}


class _Stopped(BaseException):
    """A ``--jobs`` worker's SIGTERM, while it trains a run (:func:`_on_worker_stop`)."""


#: Whether this worker process is inside a run (what a SIGTERM has to unwind).
_in_run = [False]


def _run_job(job) -> dict:
    """One run of the study (a picklable unit for ``--jobs``). Stopped by SIGTERM, the run
    unwinds (its temporary directory is removed) and the worker exits at once: the pool
    would otherwise report the stop as the run's error and start the next run."""
    cfg, out, key, progress = job
    _in_run[0] = True
    try:
        return study_run(cfg, out, *key, progress=progress)
    except _Stopped as stop:
        os._exit(128 + stop.args[0])
    finally:
        _in_run[0] = False


def _on_worker_stop(signum, frame):
    import signal

    signal.signal(signal.SIGTERM, signal.SIG_IGN)    # a second one waits for the unwinding
    if not _in_run[0]:
        os._exit(128 + signum)
    raise _Stopped(signum)


def _init_worker() -> None:
    """A ``--jobs`` worker stops when the study does, and only then: a terminal's SIGINT and
    SIGHUP reach the whole process group, and the study, which handles them, stops its
    workers with SIGTERM (:func:`_stop_workers`)."""
    import signal

    for name in ("SIGINT", "SIGHUP"):
        if hasattr(signal, name):
            signal.signal(getattr(signal, name), signal.SIG_IGN)
    signal.signal(signal.SIGTERM, _on_worker_stop)


def _stop_workers(pool) -> None:
    """Stop a process pool's workers now: leaving its block would let them finish the runs
    they have started and start the queued ones."""
    stop = getattr(pool, "terminate_workers", None)    # Python 3.14
    if stop is not None:
        stop()
        return
    procs = list((getattr(pool, "_processes", None) or {}).values())
    for proc in procs:
        proc.terminate()
    for proc in procs:
        proc.join()


def _stored_roots(cfg: dict, out: Path) -> list[Path]:
    """Where stored results are looked up: ``out``, then the config's ``reuse`` directories
    (other studies' ``out``, read, not copied)."""
    return [out, *map(Path, cfg.get("reuse", []))]


def behavior_roots(cfg: dict, out: Path) -> list[Path]:
    """Where B's results are looked up, the first also where a new one is stored: the folder
    that holds the study's ``out`` (B on a lattice is the same for every study of its
    environment, quality and protocol, so the studies beside each other share one
    ``behavior.jsonl``), then ``out`` and the ``reuse`` directories."""
    return [Path(out).parent, *_stored_roots(cfg, out)]


def stored_records(cfg: dict, out: Path, table: str) -> list[dict]:
    """The records of ``table`` (:data:`TABLES`) in every root of :func:`_stored_roots`,
    ``out``'s first."""
    return [rec for root in _stored_roots(cfg, out) for rec in read_table(root, table)]


def _find_stored(records: list[dict], identity: dict) -> dict | None:
    """The first of ``records`` made with ``identity``."""
    return next((rec for rec in records if rec["identity"] == identity), None)


def _stored(cfg: dict, records: list[dict], key: tuple) -> dict | None:
    """The stored run of ``key`` with this study's identity, among ``records``
    (:func:`stored_records`)."""
    return _find_stored(records, run_identity(cfg, *key))


# --- the report ------------------------------------------------------------------------
def collect_rows(cfg: dict, out: Path) -> list[dict]:
    rows = []
    records = stored_records(cfg, out, RUNS)
    for key in runs(cfg):
        rec = _stored(cfg, records, key)
        if rec is None:
            continue
        env, q, m, a, s = key
        for r in rec["rows"]:
            rows.append({"env": env, "quality": q, "method": m, "arch": a, "seed": s,
                         "hv_b": rec["hv_b"], **r})
    return rows


def summarise(rows: list[dict], plateau_fraction: float) -> list[dict]:
    """Per (env, quality, method, arch): mean/s.e. share per rung, the plateau (best mean),
    and the smallest rung whose mean is within ``plateau_fraction`` of it."""
    import pandas as pd

    if not rows:
        return []
    df = pd.DataFrame(rows)
    # null (a run that did not measure it) is NaN: left out of the means
    df["return_following_corr"] = df["return_following_corr"].astype(float)
    out = []
    for (env, q, m, a), g in df.groupby(["env", "quality", "method", "arch"], sort=False):
        per = g.groupby("steps")
        mean = per["share"].mean()
        se = per["share"].std(ddof=1) / np.sqrt(per["share"].count())
        cpu = per["train_cpu_s"].mean()
        rf = per["return_following_corr"].mean()
        plateau = float(mean.max())
        enough = [int(k) for k, v in mean.items() if v >= plateau_fraction * plateau]
        out.append({"env": env, "quality": q, "method": m, "arch": a,
                    "seeds": int(g["seed"].nunique()),
                    "share": {int(k): float(v) for k, v in mean.items()},
                    "se": {int(k): (float(v) if np.isfinite(v) else None) for k, v in se.items()},
                    "cpu_s": {int(k): float(v) for k, v in cpu.items()},
                    "rf": {int(k): float(v) for k, v in rf.items() if np.isfinite(v)},
                    "plateau": plateau, "budget": min(enough)})
    return out


def _table(cfg: dict, summary: list[dict]) -> str:
    from peda.methods import get_method

    ladder = ladders(cfg)
    e = cfg["eval"]
    head = ["env", "quality", "method", "arch", "seeds"] + [f"{k:,}" for k in ladder] + \
        ["plateau", f"budget ({cfg['plateau_fraction']:.0%})"]
    lines = [
        "# Budget study: hypervolume as a share of B (%) against training steps",
        "",
        f"Mean over seeds (+- s.e. where 2 or more); {cfg['data']['n_traj']} trajectories per "
        f"dataset ({cfg['data']['dist']}), lattice 1/{e['divisions_2obj']} (2 objectives) and "
        f"1/{e['divisions_3obj']} (3 objectives)"
        + "".join(f", 1/{n} on {env}" for env, n in (e.get("divisions_by_env") or {}).items()
                  if env in cfg["envs"])
        + f", {e['episodes']} episodes per point "
        f"({e['aggregate']}). *budget* is the smallest rung whose mean is within "
        f"{cfg['plateau_fraction']:.0%} of the best rung's. Architectures: "
        + "; ".join(f"`{a}` = {v or 'the base values'}" for a, v in cfg["archs"].items())
        + ". Regenerate: `peda budget-study --config CONFIG`.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * 5 + "---:|" * (len(ladder) + 2),
    ]
    for s in summary:
        cells = []
        for k in ladder:
            if k not in s["share"]:
                cells.append("")
                continue
            se = s["se"].get(k)
            cells.append(f"{100 * s['share'][k]:.1f}" + (f" ± {100 * se:.1f}" if se else ""))
        lines.append("| " + " | ".join([s["env"], s["quality"], get_method(s["method"]).display,
                                         s["arch"], str(s["seeds"]), *cells,
                                         f"{100 * s['plateau']:.1f}", f"{s['budget']:,}"]) + " |")
    lines += _per_rung_table("Training CPU-seconds per run (one thread, mean over seeds)",
                             summary, ladder, "cpu_s", "{:.0f}")
    if any(s["rf"] for s in summary):
        lines += _per_rung_table("Return following (per objective, the correlation of target "
                                 "and achieved return over the lattice, averaged; mean over "
                                 "seeds)", summary, ladder, "rf", "{:.2f}")
    return "\n".join(lines) + "\n"


def _per_rung_table(title: str, summary: list[dict], ladder: list[int], key: str,
                    fmt: str) -> list[str]:
    """A report section: one row per (env, quality, method, arch), one column per rung, the
    summary's ``key`` values (blank where a rung has none)."""
    from peda.methods import get_method

    lines = ["", f"## {title}", "",
             "| env | quality | method | arch | " + " | ".join(f"{k:,}" for k in ladder) + " |",
             "|" + "---|" * 4 + "---:|" * len(ladder)]
    for s in summary:
        lines.append("| " + " | ".join([s["env"], s["quality"], get_method(s["method"]).display,
                                         s["arch"]] + [fmt.format(s[key][k]) if k in s[key]
                                                       else "" for k in ladder]) + " |")
    return lines


def _plot(cfg: dict, summary: list[dict], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from peda.methods import get_method
    from peda.provenance import write_bytes_atomic

    envs = [e for e in cfg["envs"] if any(s["env"] == e for s in summary)]
    if not envs:
        return
    fig, axes = plt.subplots(2, len(envs), figsize=(4.2 * len(envs), 7), squeeze=False)
    styles = {q: ls for q, ls in zip(cfg["qualities"], ("-", "--", ":", "-."))}
    for j, env in enumerate(envs):
        for s in (s for s in summary if s["env"] == env):
            ks = sorted(s["share"])
            label = f"{get_method(s['method']).display} {s['arch']} {s['quality']}"
            y = [100 * s["share"][k] for k in ks]
            for row, x in ((0, ks), (1, [s["cpu_s"][k] for k in ks])):
                axes[row, j].plot(x, y, styles[s["quality"]], marker="o", ms=3, label=label)
        for row, xl in ((0, "training steps"), (1, "training CPU-seconds (1 thread)")):
            ax = axes[row, j]
            ax.set_xscale("log")
            ax.set_xlabel(xl)
            ax.axhline(100, color="grey", lw=0.6)
            ax.grid(alpha=0.3)
            if j == 0:
                ax.set_ylabel("HV share of B (%)")
        axes[0, j].set_title(env)
        axes[0, j].legend(fontsize=6)
    fig.tight_layout()
    import io

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110, metadata={"Software": None})
    plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())


def report(cfg: dict, out: Path) -> list[Path]:
    """Write ``budget.md`` and ``budget.png`` from the stored runs (``runs.jsonl`` is the
    table of every rung of every run)."""
    from peda.provenance import write_text_atomic

    summary = summarise(collect_rows(cfg, out), cfg["plateau_fraction"])
    paths = [write_text_atomic(out / "budget.md", _table(cfg, summary))]
    _plot(cfg, summary, out / "budget.png")
    return paths + [out / "budget.png"]


# --- CLI -------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("budget-study", help="HV share of B against training steps (budgets)",
                       description="Train each method of a study config at a ladder of step "
                                   "counts, evaluate every rung and write a table and a plot "
                                   "(docs/methods.md, 'Budgets').")
    p.add_argument("study", nargs="?", default=None,
                   help=f"a study's name: its config is {STUDIES}/NAME/study.yaml "
                        f"(or give --config)")
    p.add_argument("--config", default=None, help="study config (a YAML file)")
    p.add_argument("--out", default=None, help="output directory (default: the config's out)")
    p.add_argument("--jobs", type=int, default=1, help="runs in parallel (one thread each)")
    p.add_argument("--report-only", action="store_true", help="only rewrite the report")
    p.add_argument("--max-runs", type=int, default=None,
                   help="stop after this many new runs (the rest resume next time)")
    p.add_argument("--progress", action="store_true", help="progress bars per run")
    p.set_defaults(func=_cli_study)


def study_config_path(name: str | None, config: str | None) -> Path:
    """The config of ``peda budget-study [NAME] [--config FILE]``: exactly one of the two."""
    if (name is None) == (config is None):
        raise ValueError("give a study name (a folder of studies/) or --config FILE, not "
                         + ("both" if name else "neither"))
    if config is not None:
        return Path(config)
    path = Path(STUDIES) / name / "study.yaml"
    if not path.is_file():
        known = sorted(d.name for d in Path(STUDIES).glob("*/") if (d / "study.yaml").is_file())
        raise FileNotFoundError(f"no study {name!r}: {path} does not exist; known studies: "
                                f"{', '.join(known) or 'none'}")
    return path


def _cli_study(args) -> int:
    cfg = load_study(study_config_path(args.study, args.config))
    out = Path(args.out or cfg["out"])
    if args.jobs < 1:
        raise ValueError(f"--jobs must be >= 1, got {args.jobs}")
    if not args.report_only:
        records = stored_records(cfg, out, RUNS)
        todo = [k for k in runs(cfg) if _stored(cfg, records, k) is None]
        if args.max_runs is not None:
            todo = todo[:max(0, args.max_runs)]
        print(f"budget study: {len(runs(cfg)) - len(todo)} runs stored, {len(todo)} to run",
              file=sys.stderr)
        # B first, here: the parallel runs then only read behavior.jsonl, never write it
        for env, quality in dict.fromkeys(k[:2] for k in todo):
            behavior_hv(cfg, out, env, quality, args.progress)
        work = [(cfg, out, k, args.progress) for k in todo]
        from concurrent.futures import ProcessPoolExecutor
        from contextlib import nullcontext

        t0 = time.perf_counter()
        with ProcessPoolExecutor(args.jobs, initializer=_init_worker) if args.jobs > 1 \
                else nullcontext() as pool:
            try:
                # Futures, not pool.map: map's iterator cancels the queued runs when a signal
                # lands inside it, and Python 3.11's pool then fails on them as it stops.
                futures = [pool.submit(_run_job, w) for w in work] if pool is not None else None
                done = (f.result() for f in futures) if futures is not None \
                    else map(_run_job, work)
                for i, (key, rec) in enumerate(zip(todo, done), 1):
                    path = store(out, RUNS, rec)
                    print(f"[{i}/{len(todo)}] {' '.join(map(str, key))} -> {path} "
                          f"({time.perf_counter() - t0:.0f} s)", file=sys.stderr)
                    report(cfg, out)   # the table so far, so a stopped study still has one
            except BaseException:
                if pool is not None:
                    _stop_workers(pool)
                raise
    for p in report(cfg, out):
        print(p)
    return 0
