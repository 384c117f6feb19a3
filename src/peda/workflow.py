"""The workflow's single source of truth: config, targets and command lines.

The Snakefile and the DVC generator (``peda dvc-yaml``) both build on :class:`Plan`, so
the two DAGs have the same jobs, the same inputs and outputs and, character for
character, the same ``peda`` command lines (docs/workflow.md).

>>> from peda.workflow import Plan
>>> plan = Plan.from_file("config/smoke.yaml")
>>> [d.name for d in plan.train_datasets()]
>>> plan.train_args("bc_p", plan.train_datasets()[0], 0)

Paths are relative to the repository root (the directory that holds ``Snakefile``,
``workflow/`` and ``config/``), which is the working directory of every job.
"""

from __future__ import annotations

import argparse
import ast
import copy
import glob
import re
import shlex
import sys
from dataclasses import dataclass, field
from pathlib import Path

SCHEMA_PATH = "workflow/schemas/config.schema.yaml"
METHOD_RULES_DIR = "workflow/rules/methods"
DEFAULT_CONFIG = "config/config.yaml"

# --- artifact paths (docs/architecture.md "Data flow") ---------------------------------
DATASET = "data/d4morl/{env}/{dataset}.h5"
RTG = "results/rtg/{dataset}.json"
MODEL_DIR = "results/models/{method}/{dataset}/seed{seed}"
MODEL_FILES = ("policy.json", "model.safetensors", "train_log.csv")
EVAL = "results/eval/{method}/{dataset}/seed{seed}"        # + .json / .npz
BEHAVIOR_EVAL = "results/eval/behavior/{dataset}"          # + .json / .npz
TABLES = "results/tables"
PLOTS = "results/plots"
DATASET_STATS = "results/dataset_stats"
LOGS = "logs"
BENCHMARKS = "logs/benchmarks"

#: The ``src/peda`` files whose code decides each stage's artifacts: they are inputs of
#: that stage's jobs, so editing one reruns those jobs (and their dependents). cli.py,
#: provenance.py and __init__.py are left out on purpose: registering a new stage, or the
#: sidecar format, must not invalidate every artifact. Patterns with ``*`` may match nothing.
STAGE_SOURCES = {
    "train_behavior": ["behavior/*.py", "envs/*.py", "preferences.py"],
    "collect": ["collect.py", "datasets.py", "preferences.py", "behavior/ensemble.py",
                "envs/*.py"],
    "variant": ["variants.py", "datasets.py"],
    "dataset_stats": ["report/dataset_stats.py", "datasets.py", "envs/tasks.py"],
    "fit_rtg": ["rtg.py", "datasets.py"],
    "train": ["train.py", "datasets.py", "rtg.py", "envs/*.py"],
    "evaluate": ["evaluate.py", "metrics.py", "preferences.py", "rtg.py", "envs/*.py"],
    "evaluate_behavior": ["evaluate.py", "collect.py", "metrics.py", "preferences.py",
                          "datasets.py", "behavior/ensemble.py", "envs/*.py"],
    "tables": ["report/tables.py", "report/cli.py", "anchors.py", "evaluate.py"],
    "plots": ["report/plots.py", "report/tables.py", "report/cli.py", "metrics.py",
              "evaluate.py"],
}
#: Stages whose jobs also depend on the method's own code (see :meth:`Plan.method_sources`).
METHOD_STAGES = ("train", "evaluate")
#: Sources every method shares unless a method rule file claims them.
METHODS_PACKAGE = "methods"

_DATASET_RE = re.compile(
    r"^(?P<env>MO-[A-Za-z0-9]+-v\d+)_(?P<n_traj>\d+)_(?P<quality>expert|amateur)_"
    r"(?P<dist>uniform|wide|narrow)(?:_(?P<variant>shattered|narrow))?$")


class ConfigError(ValueError):
    """A config, schema or method-rule problem, as one line naming the key or file."""


# --- datasets ---------------------------------------------------------------------------
@dataclass(frozen=True, order=True)
class DatasetId:
    """One D4MORL dataset, ``{env}_{n_traj}_{quality}_{dist}[_{variant}]``."""

    env: str
    n_traj: int
    quality: str
    dist: str
    variant: str | None = None

    @property
    def name(self) -> str:
        base = f"{self.env}_{self.n_traj}_{self.quality}_{self.dist}"
        return f"{base}_{self.variant}" if self.variant else base

    @property
    def path(self) -> str:
        return DATASET.format(env=self.env, dataset=self.name)

    @property
    def base(self) -> "DatasetId":
        return DatasetId(self.env, self.n_traj, self.quality, self.dist)

    def with_quality(self, quality: str) -> "DatasetId":
        return DatasetId(self.env, self.n_traj, quality, self.dist, self.variant)

    @classmethod
    def parse(cls, name: str) -> "DatasetId":
        m = _DATASET_RE.match(name)
        if m is None:
            raise ValueError(f"not a D4MORL dataset name: {name!r} "
                             f"(expected ENV_NTRAJ_QUALITY_DIST[_VARIANT])")
        return cls(m["env"], int(m["n_traj"]), m["quality"], m["dist"], m["variant"])


def n_obj(env_id: str) -> int:
    from peda.envs import get_task

    return get_task(env_id).n_obj


# --- config -----------------------------------------------------------------------------
def repo_root(start: str | Path | None = None) -> Path:
    """The directory holding the workflow schema: ``start`` or a parent of it (default the
    working directory), else the checkout this package was installed from."""
    here = Path(start or Path.cwd()).resolve()
    for d in (here, *here.parents):
        if (d / SCHEMA_PATH).is_file():
            return d
    src_checkout = Path(__file__).resolve().parents[2]
    if (src_checkout / SCHEMA_PATH).is_file():
        return src_checkout
    raise ConfigError(f"cannot find {SCHEMA_PATH} above {here}; run from the repository root")


def load_schema(root: str | Path | None = None) -> dict:
    import yaml

    path = Path(root or repo_root()) / SCHEMA_PATH
    with open(path) as f:
        return yaml.safe_load(f)


def _key_path(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out or "(top level)"


def _error_line(err) -> str:
    """One line naming the offending key, for the most specific of the schema's errors."""
    where = _key_path(err.absolute_path)
    if err.validator == "additionalProperties" and isinstance(err.instance, dict):
        allowed = sorted(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - set(allowed))
        keys = ", ".join(f"{where + '.' if err.absolute_path else ''}{k}" for k in extra)
        hint = f" (allowed here: {', '.join(allowed)})" if allowed else ""
        return f"unknown config key {keys}{hint}"
    if err.validator == "required":
        return f"config {where}: {err.message}"
    if err.validator == "propertyNames":
        return f"config {where}: key {err.instance!r} is not allowed here ({err.message})"
    return f"config key {where}: {err.message}"


def validate_config(cfg, schema: dict | None = None) -> dict:
    """``cfg`` checked against the schema with its defaults filled in (as
    ``snakemake.utils.validate`` does); raises :class:`ConfigError` naming the key."""
    import jsonschema
    from jsonschema import validators

    if not isinstance(cfg, dict):
        raise ConfigError(f"config must be a mapping, got {type(cfg).__name__}")
    schema = schema if schema is not None else load_schema()
    cfg = copy.deepcopy(cfg)
    base = validators.validator_for(schema, default=jsonschema.Draft202012Validator)

    def set_defaults(validator, properties, instance, sub):
        if isinstance(instance, dict):
            for prop, subschema in properties.items():
                if "default" in subschema:
                    instance.setdefault(prop, copy.deepcopy(subschema["default"]))
        yield from base.VALIDATORS["properties"](validator, properties, instance, sub)

    cls = validators.extend(base, {"properties": set_defaults})
    errors = list(cls(schema).iter_errors(cfg))
    if errors:
        # A misspelt key also makes its correct spelling "missing": name the misspelling.
        def rank(e):
            return (e.validator != "additionalProperties", e.validator == "required",
                    [str(p) for p in e.absolute_path], e.message)

        raise ConfigError(_error_line(min(errors, key=rank)))
    return cfg


def load_config(path: str | Path, root: str | Path | None = None) -> dict:
    import yaml

    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"config file not found: {path}")
    try:
        with open(path) as f:
            cfg = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: not valid YAML: {str(e).splitlines()[0]}") from None
    try:
        return validate_config(cfg or {}, load_schema(root))
    except ConfigError as e:
        raise ConfigError(f"{path}: {e}") from None


# --- method rule files ------------------------------------------------------------------
@dataclass(frozen=True)
class MethodRule:
    """What a method rule file declares: ``method_rules(name, sources=[...], gpu=...)``.

    ``sources`` are the method's own files under ``src/peda`` (e.g. ``methods/dt.py``);
    ``gpu`` asks for a GPU when the config's ``train.gpu`` is on.
    """

    name: str
    sources: tuple[str, ...] = ()
    gpu: bool = False
    path: str = ""

    def __post_init__(self):
        if not re.fullmatch(r"[a-z][a-z0-9_]*", self.name) or self.name == "behavior":
            raise ConfigError(f"{self.path or 'method rule'}: bad method name {self.name!r} "
                              f"(lower case letters, digits, _; not 'behavior')")
        for s in self.sources:
            if not isinstance(s, str) or s.startswith("/") or ".." in Path(s).parts:
                raise ConfigError(f"{self.path}: source {s!r} must be a path under src/peda")


def parse_method_rule(path: str | Path) -> MethodRule:
    """Read a method rule file without Snakemake: it is one ``method_rules(...)`` call
    with literal arguments (comments and a docstring allowed), named after the method."""
    path = Path(path)
    try:
        tree = ast.parse(path.read_text(), filename=str(path))
    except SyntaxError as e:
        raise ConfigError(f"{path}: a method rule file must be one method_rules(...) call "
                          f"({e.msg}, line {e.lineno})") from None
    calls = [n.value for n in tree.body
             if isinstance(n, ast.Expr) and isinstance(n.value, ast.Call)]
    other = [n for n in tree.body if not (isinstance(n, ast.Expr) and
                                         isinstance(n.value, (ast.Call, ast.Constant)))]
    if len(calls) != 1 or other or not (isinstance(calls[0].func, ast.Name) and
                                         calls[0].func.id == "method_rules"):
        raise ConfigError(f"{path}: a method rule file must be exactly one method_rules(...) call")
    call = calls[0]
    try:
        args = [ast.literal_eval(a) for a in call.args]
        kwargs = {k.arg: ast.literal_eval(k.value) for k in call.keywords}
    except ValueError:
        raise ConfigError(f"{path}: method_rules(...) arguments must be literals") from None
    try:
        rule = method_rule_from_args(*args, path=str(path), **kwargs)
    except TypeError as e:
        raise ConfigError(f"{path}: {e}") from None
    if rule.name != path.stem:
        raise ConfigError(f"{path}: declares method {rule.name!r}; the file must be named "
                          f"{rule.name}.smk")
    return rule


def method_rule_from_args(name, sources=(), gpu=False, *, path="") -> MethodRule:
    """The one signature of ``method_rules`` (common.smk calls this too)."""
    if isinstance(sources, str):
        sources = [sources]
    return MethodRule(str(name), tuple(sources), bool(gpu), path)


def read_method_rules(root: str | Path | None = None) -> dict[str, MethodRule]:
    root = Path(root or repo_root())
    rules = {}
    for p in sorted((root / METHOD_RULES_DIR).glob("*.smk")):
        rule = parse_method_rule(p)
        rules[rule.name] = rule
    return rules


# --- the plan ---------------------------------------------------------------------------
def _q(x) -> str:
    return shlex.quote(str(x))


def _set_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if v is None:
        return "none"
    return str(v)


@dataclass
class Plan:
    """Every job of the DAG, its inputs, outputs and command line, for one config."""

    config: dict
    methods: dict[str, MethodRule] = field(default_factory=dict)
    root: Path = field(default_factory=Path)
    config_path: str = DEFAULT_CONFIG

    def __post_init__(self):
        self.root = Path(self.root)
        cfg = self.config
        for m in cfg["methods"]:
            if m not in self.methods:
                raise ConfigError(f"config key methods: {m!r} has no rule file "
                                  f"{METHOD_RULES_DIR}/{m}.smk")
        for key in ("method_params", "method_env_params"):
            for m in cfg.get(key, {}):
                if m != "default" and m not in self.methods:
                    raise ConfigError(f"config key {key}.{m}: no such method (no rule file "
                                      f"{METHOD_RULES_DIR}/{m}.smk)")
        beh = cfg["behavior"]
        retrain_out = beh.get("retrain", {}).get("out", "data/behavior_retrained")
        if Path(retrain_out) == Path(beh["dir"]):
            # The shipped ensembles are source files: a rule that writes them would make
            # every code edit under src/peda/behavior look like a reason to retrain.
            raise ConfigError("config key behavior.retrain.out must differ from behavior.dir "
                              "(retrained ensembles are used by pointing behavior.dir at them)")

    @classmethod
    def from_file(cls, config_path: str | Path, root: str | Path | None = None) -> "Plan":
        root = Path(root) if root is not None else repo_root(Path(config_path).resolve().parent)
        cfg = load_config(config_path, root)
        try:
            rel = Path(config_path).resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            rel = str(config_path)
        try:
            return cls(cfg, read_method_rules(root), root, rel)
        except ConfigError as e:
            raise ConfigError(f"{config_path}: {e}") from None

    # -- selections ----------------------------------------------------------------------
    @property
    def envs(self) -> list[str]:
        return list(self.config["envs"])

    @property
    def method_names(self) -> list[str]:
        return list(self.config["methods"])

    @property
    def seeds(self) -> list[int]:
        return list(self.config["seeds"])

    def train_datasets(self) -> list[DatasetId]:
        """The datasets every method is trained on (env x quality x dist)."""
        d = self.config["datasets"]
        return [DatasetId(env, d["n_traj"], q, dist)
                for env in self.envs for q in d["qualities"] for dist in d["dists"]]

    def rtg_source(self, ds: DatasetId) -> DatasetId:
        """The dataset the RTG regressor of ``ds`` is fitted on (paper: the expert one)."""
        return ds.with_quality("expert") if self.config["rtg"]["fit_on"] == "expert" else ds

    def collect_datasets(self) -> list[DatasetId]:
        out = {ds: None for ds in self.train_datasets()}
        for ds in self.train_datasets():
            out.setdefault(self.rtg_source(ds).base, None)
        return list(out)

    def variant_datasets(self) -> list[DatasetId]:
        return [DatasetId(ds.env, ds.n_traj, ds.quality, ds.dist, v)
                for ds in self.collect_datasets() for v in self.config["datasets"]["variants"]]

    def all_datasets(self) -> list[DatasetId]:
        return self.collect_datasets() + self.variant_datasets()

    def train_jobs(self, method: str | None = None) -> list[tuple[str, DatasetId, int]]:
        methods = [method] if method else self.method_names
        return [(m, ds, s) for m in methods for ds in self.train_datasets() for s in self.seeds]

    # -- paths ---------------------------------------------------------------------------
    def behavior_files(self, env: str, directory: str | None = None) -> list[str]:
        d = directory or self.config["behavior"]["dir"]
        return [f"{d}/{env}/ensemble.json", f"{d}/{env}/policies.npz"]

    @staticmethod
    def model_dir(method: str, ds: DatasetId | str, seed) -> str:
        name = ds.name if isinstance(ds, DatasetId) else ds
        return MODEL_DIR.format(method=method, dataset=name, seed=seed)

    def model_files(self, method, ds, seed) -> list[str]:
        d = self.model_dir(method, ds, seed)
        return [f"{d}/{f}" for f in MODEL_FILES]

    @staticmethod
    def eval_stem(method: str, ds: DatasetId | str, seed) -> str:
        name = ds.name if isinstance(ds, DatasetId) else ds
        return EVAL.format(method=method, dataset=name, seed=seed)

    @staticmethod
    def behavior_eval_stem(ds: DatasetId | str) -> str:
        name = ds.name if isinstance(ds, DatasetId) else ds
        return BEHAVIOR_EVAL.format(dataset=name)

    @staticmethod
    def rtg_path(ds: DatasetId | str) -> str:
        return RTG.format(dataset=ds.name if isinstance(ds, DatasetId) else ds)

    def eval_results(self, suffixes=(".json",)) -> list[str]:
        """Everything the report reads: each method's runs and the behaviour rows."""
        out = [self.eval_stem(m, ds, s) + x for m, ds, s in self.train_jobs() for x in suffixes]
        out += [self.behavior_eval_stem(ds) + x for ds in self.train_datasets() for x in suffixes]
        return out

    # -- code dependencies ---------------------------------------------------------------
    def _expand(self, patterns) -> list[str]:
        out = []
        for pat in patterns:
            rel = f"src/peda/{pat}"
            if any(c in pat for c in "*?["):
                hits = sorted(Path(p).relative_to(self.root).as_posix()
                              for p in glob.glob(str(self.root / rel)))
                out += hits
            elif (self.root / rel).is_file():
                out.append(rel)
            else:
                raise ConfigError(f"workflow source {rel} does not exist (listed for a stage in "
                                  f"peda.workflow.STAGE_SOURCES or a method rule file)")
        return list(dict.fromkeys(out))

    def sources(self, stage: str, method: str | None = None) -> list[str]:
        """The ``src/peda`` files whose edits rerun ``stage``'s jobs (for ``method``)."""
        files = self._expand(STAGE_SOURCES[stage])
        if stage in METHOD_STAGES:
            if method is None:
                raise ValueError(f"stage {stage} needs a method")
            files += [f for f in self.method_sources(method) if f not in files]
        return files

    def method_sources(self, method: str) -> list[str]:
        """The method's declared files plus every ``src/peda/methods`` module no method
        rule file claims (the registry, shared networks, ...)."""
        rule = self.methods[method]
        own = self._expand(rule.sources)
        claimed = set()
        for r in self.methods.values():
            claimed.update(f"src/peda/{s}" for s in r.sources)
        shared = [f for f in self._expand([f"{METHODS_PACKAGE}/*.py"]) if f not in claimed]
        return own + shared

    # -- resources -----------------------------------------------------------------------
    def threads(self, stage: str) -> int:
        return int(self.config.get("threads", {}).get(stage, 1))

    def base_resources(self, stage: str, method: str | None = None) -> dict:
        """One job's first attempt (docs/workflow.md, "SLURM"): ``mem_mb`` and ``runtime``
        from the config's ``resources:``, ``gpu`` only when ``train.gpu`` is on and the
        method's rule file asks for one, and the ``slurm:`` account/partition the config
        names (none: the site's default)."""
        res = self.config.get("resources", {})
        out = {"mem_mb": 2000, "runtime": 60}
        out.update(res.get("default", {}))
        out.update(res.get(stage, {}))
        slurm = self.config.get("slurm", {})
        out["runtime"] = min(out["runtime"], self.max_runtime)
        gpu = (method is not None and stage == "train" and self.config["train"]["gpu"]
               and self.methods[method].gpu)
        if gpu:
            out["gpu"] = 1
        partition = (slurm.get("gpu_partition") if gpu else None) or slurm.get("partition")
        if partition:
            out["slurm_partition"] = partition
        if slurm.get("account"):
            out["slurm_account"] = slurm["account"]
        return out

    def resources(self, stage: str, method: str | None = None) -> dict:
        """Snakemake's ``resources:`` of a rule: :meth:`base_resources`, with memory and wall
        time growing with the attempt (a retry after running out of either asks for twice,
        then three times, as much; wall time at most ``slurm.max_runtime``)."""
        out = self.base_resources(stage, method)
        mem_mb, runtime, cap = out["mem_mb"], out["runtime"], self.max_runtime
        out["mem_mb"] = lambda wildcards, attempt: mem_mb * attempt
        out["runtime"] = lambda wildcards, attempt: min(runtime * attempt, cap)
        return out

    @property
    def max_runtime(self) -> float:
        """Minutes; the most wall time a job asks for (``slurm.max_runtime``)."""
        return self.config.get("slurm", {}).get("max_runtime", float("inf"))

    # -- command lines (the same text for Snakemake and DVC) -------------------------------
    def collect_args(self, ds: DatasetId) -> str:
        d = self.config["datasets"]
        return (f"--env {ds.env} --quality {ds.quality} --dist {ds.dist} --n-traj {ds.n_traj} "
                f"--seed {d['seed']} --batch-size {d['batch_size']} "
                f"--behavior-dir {_q(self.config['behavior']['dir'])} --out {_q(ds.path)} "
                f"--no-progress")

    def variant_args(self, ds: DatasetId) -> str:
        return f"--kind {ds.variant} --dataset {_q(ds.base.path)} --out {_q(ds.path)}"

    def fit_rtg_args(self, ds: DatasetId) -> str:
        bf = self.config["rtg"]["best_fraction"]
        extra = f" --best-fraction {bf}" if bf is not None else ""
        return f"--dataset {_q(self.rtg_source(ds).path)} --out {_q(self.rtg_path(ds))}{extra}"

    def set_params(self, method: str, env: str) -> dict:
        """The ``--set`` values of one training job: default < method < per-env entries."""
        mp, mep = self.config.get("method_params", {}), self.config.get("method_env_params", {})
        out = {}
        for layer in (mp.get("default", {}), mp.get(method, {}),
                      mep.get("default", {}).get(env, {}), mep.get(method, {}).get(env, {})):
            out.update(layer)
        return dict(sorted(out.items()))

    def train_args(self, method: str, ds: DatasetId, seed) -> str:
        t = self.config["train"]
        sets = "".join(f" --set {_q(f'{k}={_set_value(v)}')}"
                       for k, v in self.set_params(method, ds.env).items())
        # Without resume a rerun always trains afresh: the trainer's checkpoint of a finished
        # run would otherwise be taken as the result of changed code (docs/workflow.md).
        resume = "" if t["resume"] else " --no-resume"
        return (f"--method {method} --dataset {_q(ds.path)} --rtg {_q(self.rtg_path(ds))} "
                f"--seed {seed} --out {_q(self.model_dir(method, ds, seed))} "
                f"--profile {t['profile']}{sets} --device {t['device']} "
                f"--threads {self.threads('train')}{resume} --no-progress")

    def divisions(self, env: str) -> int:
        e = self.config["eval"]
        return e["divisions_3obj"] if n_obj(env) == 3 else e["divisions_2obj"]

    def _protocol(self, env: str) -> str:
        e = self.config["eval"]
        return (f"--divisions {self.divisions(env)} --episodes {e['episodes']} "
                f"--aggregate {e['aggregate']} --seed {e['seed']} --no-progress")

    def evaluate_args(self, method: str, ds: DatasetId, seed) -> str:
        return (f"--policy {_q(self.model_dir(method, ds, seed))} "
                f"--out {_q(self.eval_stem(method, ds, seed) + '.json')} {self._protocol(ds.env)}")

    def evaluate_behavior_args(self, ds: DatasetId) -> str:
        return (f"--env {ds.env} --quality {ds.quality} --dataset {_q(ds.path)} "
                f"--behavior-dir {_q(self.config['behavior']['dir'])} "
                f"--out {_q(self.behavior_eval_stem(ds) + '.json')} {self._protocol(ds.env)}")

    def dataset_stats_args(self) -> str:
        paths = " ".join(_q(ds.path) for ds in self.all_datasets())
        return f"--datasets {paths} --out-dir {DATASET_STATS} --plots-dir {DATASET_STATS}"

    def _selection(self) -> str:
        d = self.config["datasets"]
        return (f"--envs {' '.join(self.envs)} --methods {' '.join(self.method_names)} "
                f"--qualities {' '.join(d['qualities'])} --dists {' '.join(d['dists'])} "
                f"--n-traj {d['n_traj']} --seeds {' '.join(map(str, self.seeds))}")

    def tables_args(self) -> str:
        return f"--eval-dir results/eval --out-dir {TABLES} {self._selection()}"

    def plots_args(self) -> str:
        return f"--eval-dir results/eval --out-dir {PLOTS} {self._selection()}"

    def train_behavior_args(self, env: str) -> str:
        r = self.config["behavior"].get("retrain", {})
        args = f"--env {env}"
        for key in ("steps_per_weight", "round_steps", "snapshot_every", "seed"):
            if r.get(key) is not None:
                args += f" --{key.replace('_', '-')} {r[key]}"
        return (f"{args} --work-dir {_q(r.get('work_dir', 'data/behavior_train'))} "
                f"--out {_q(r.get('out', 'data/behavior_retrained'))} --no-progress")

    def train_behavior_sources(self, env: str) -> list[str]:
        """Ensembles another environment's retraining must finish first (``init_from``)."""
        from peda.behavior.train import ENV_OVERRIDES

        source = ENV_OVERRIDES.get(env, {}).get("init_from")
        if source is None:
            return []
        out = self.config["behavior"].get("retrain", {}).get("out", "data/behavior_retrained")
        return [f"{out}/{source}/ensemble.json"]

    def summary(self) -> dict:
        """Jobs per stage (what ``peda check-config`` prints)."""
        return {
            "collect": len(self.collect_datasets()),
            "variant": len(self.variant_datasets()),
            "dataset_stats": 1,
            "fit_rtg": len(self.train_datasets()),
            "train": len(self.train_jobs()),
            "evaluate": len(self.train_jobs()),
            "evaluate_behavior": len(self.train_datasets()),
            "tables": 1,
            "plots": 1,
        }


# --- dvc.yaml ---------------------------------------------------------------------------
DVC_CHECK_STAGE = "dvc_yaml"
DVC_STAMP = "results/.dvc_yaml_fresh"
DVC_HEADER = ("# Generated from {config} by `peda dvc-yaml --config {config} --out dvc.yaml`;\n"
              "# do not edit: change the config or src/peda/workflow.py and regenerate\n"
              "# (tests/test_workflow.py fails when this file is stale).\n")


def _params(plan: Plan, keys) -> list:
    """``params:`` entries pointing into the config file, only for keys it sets."""
    def has(cfg, dotted):
        for part in dotted.split("."):
            if not isinstance(cfg, dict) or part not in cfg:
                return False
            cfg = cfg[part]
        return True

    raw = _raw_config(plan)
    present = [k for k in keys if has(raw, k)]
    return [{plan.config_path: present}] if present else []


def _raw_config(plan: Plan) -> dict:
    import yaml

    p = plan.root / plan.config_path
    if p.is_file():
        with open(p) as f:
            return yaml.safe_load(f) or {}
    return plan.config


def dvc_stages(plan: Plan) -> dict:
    """The DVC pipeline: one ``foreach`` stage per Snakemake rule, same commands."""
    stages = {}

    def foreach(name, items, cmd, deps, outs, params=(), metrics=(), plots=()):
        if not items:
            return
        do = {"cmd": cmd, "deps": list(deps)}
        p = _params(plan, params)
        if p:
            do["params"] = p
        if outs:
            do["outs"] = list(outs)
        if metrics:
            do["metrics"] = list(metrics)
        if plots:
            do["plots"] = list(plots)
        stages[name] = {"foreach": items, "do": do}

    # dvc.yaml carries the command lines, so a config edit without regenerating it would
    # rerun stages with the old ones. This first stage (upstream of every other through
    # collect) refuses to go on then. Its stamp never changes and is kept (persist) when the
    # check fails, so the check itself makes nothing downstream stale.
    stages[DVC_CHECK_STAGE] = {
        "cmd": f"peda dvc-yaml --check --config {_q(plan.config_path)} --out dvc.yaml "
               f"--stamp {DVC_STAMP}",
        "deps": [plan.config_path, METHOD_RULES_DIR, "src/peda/workflow.py"],
        "outs": [{DVC_STAMP: {"cache": False, "persist": True}}]}
    foreach("collect",
            {ds.name: {"env": ds.env, "path": ds.path, "args": plan.collect_args(ds)}
             for ds in plan.collect_datasets()},
            "peda collect ${item.args}",
            [DVC_STAMP] + plan.sources("collect") + plan.behavior_files("${item.env}"),
            ["${item.path}"],
            params=["behavior.dir", "datasets.seed", "datasets.batch_size"])
    foreach("variant",
            {ds.name: {"src": ds.base.path, "path": ds.path, "args": plan.variant_args(ds)}
             for ds in plan.variant_datasets()},
            "peda variant ${item.args}",
            plan.sources("variant") + ["${item.src}"], ["${item.path}"])
    stages["dataset_stats"] = {
        "cmd": f"peda dataset-stats {plan.dataset_stats_args()}",
        "deps": plan.sources("dataset_stats") + [ds.path for ds in plan.all_datasets()],
        "outs": [DATASET_STATS]}
    foreach("fit_rtg",
            {ds.name: {"src": plan.rtg_source(ds).path, "path": plan.rtg_path(ds),
                       "args": plan.fit_rtg_args(ds)} for ds in plan.train_datasets()},
            "peda fit-rtg ${item.args}",
            plan.sources("fit_rtg") + ["${item.src}"], ["${item.path}"],
            params=["rtg"])
    for m in plan.method_names:
        jobs = plan.train_jobs(m)
        items = {f"{ds.name}-seed{s}": {
            "dataset": ds.path, "rtg": plan.rtg_path(ds), "dir": plan.model_dir(m, ds, s),
            "args": plan.train_args(m, ds, s)} for _, ds, s in jobs}
        foreach(f"train_{m}", items, "peda train ${item.args}",
                plan.sources("train", m) + ["${item.dataset}", "${item.rtg}"],
                ["${item.dir}/policy.json", "${item.dir}/model.safetensors"],
                params=["train", "method_params.default", f"method_params.{m}",
                        "method_env_params.default", f"method_env_params.{m}"],
                plots=["${item.dir}/train_log.csv"])
        items = {f"{ds.name}-seed{s}": {
            "dir": plan.model_dir(m, ds, s), "out": plan.eval_stem(m, ds, s),
            "args": plan.evaluate_args(m, ds, s)} for _, ds, s in jobs}
        foreach(f"evaluate_{m}", items, "peda evaluate ${item.args}",
                plan.sources("evaluate", m) + ["${item.dir}/policy.json",
                                               "${item.dir}/model.safetensors"],
                ["${item.out}.npz"], params=["eval"], metrics=["${item.out}.json"])
    foreach("evaluate_behavior",
            {ds.name: {"env": ds.env, "dataset": ds.path, "out": plan.behavior_eval_stem(ds),
                       "args": plan.evaluate_behavior_args(ds)} for ds in plan.train_datasets()},
            "peda evaluate-behavior ${item.args}",
            plan.sources("evaluate_behavior") + plan.behavior_files("${item.env}")
            + ["${item.dataset}"],
            ["${item.out}.npz"], params=["behavior.dir", "eval"], metrics=["${item.out}.json"])
    report_params = ["envs", "methods", "seeds", "datasets.n_traj", "datasets.qualities",
                     "datasets.dists"]
    stages["tables"] = {"cmd": f"peda tables {plan.tables_args()}",
                        "deps": plan.sources("tables") + plan.eval_results((".json",)),
                        "params": _params(plan, report_params), "outs": [TABLES]}
    stages["plots"] = {"cmd": f"peda plots {plan.plots_args()}",
                       "deps": plan.sources("plots") + plan.eval_results((".json", ".npz")),
                       "params": _params(plan, report_params), "outs": [PLOTS]}
    return stages


def dvc_yaml(plan: Plan) -> str:
    import yaml

    class _Dumper(yaml.SafeDumper):
        pass

    # Long command lines stay on one line so that diffs of dvc.yaml read well.
    text = yaml.dump({"stages": dvc_stages(plan)}, Dumper=_Dumper, sort_keys=False,
                     width=10_000, default_flow_style=False)
    return DVC_HEADER.format(config=plan.config_path) + text


# --- CLI --------------------------------------------------------------------------------
def add_cli(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("dvc-yaml", help="generate dvc.yaml from a workflow config",
                       description="Write the DVC pipeline equivalent to the Snakemake "
                                   "workflow for CONFIG (same stages and commands).")
    p.add_argument("--config", default=DEFAULT_CONFIG, help="workflow config (YAML)")
    p.add_argument("--out", default="dvc.yaml", help="output file ('-' for stdout)")
    p.add_argument("--check", action="store_true",
                   help="write nothing; exit 1 if OUT differs from what would be generated")
    p.add_argument("--stamp", default=None,
                   help="with --check: when OUT is current, write this file (a DVC output)")
    p.set_defaults(func=_dvc_yaml_cmd)

    c = sub.add_parser("check-config", help="validate a workflow config and count its jobs",
                       description="Validate CONFIG against workflow/schemas/config.schema.yaml "
                                   "and the method rule files; print the jobs per stage.")
    c.add_argument("--config", default=DEFAULT_CONFIG, help="workflow config (YAML)")
    c.set_defaults(func=_check_config_cmd)


def _dvc_yaml_cmd(args) -> int:
    from peda.provenance import write_text_atomic

    text = dvc_yaml(Plan.from_file(args.config))
    if args.check:
        current = Path(args.out).read_text() if Path(args.out).is_file() else None
        if current != text:
            print(f"peda dvc-yaml: {args.out} is stale; regenerate it with "
                  f"`peda dvc-yaml --config {args.config} --out {args.out}`", file=sys.stderr)
            return 1
        if args.stamp:
            write_text_atomic(args.stamp, f"{args.out} is generated from {args.config}\n")
        return 0
    if args.out == "-":
        sys.stdout.write(text)
    else:
        write_text_atomic(args.out, text)
        print(args.out)
    return 0


def _check_config_cmd(args) -> int:
    plan = Plan.from_file(args.config)
    for stage in STAGE_SOURCES:
        if stage in METHOD_STAGES:
            for m in plan.method_names:
                plan.sources(stage, m)
        elif stage != "train_behavior":
            plan.sources(stage)
    counts = plan.summary()
    total = sum(counts.values())
    print(f"{args.config}: valid; {total} jobs: "
          + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return 0
