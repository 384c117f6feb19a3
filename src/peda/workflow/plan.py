"""The plan: the config of one run and every job of its DAG: the datasets, the jobs of each
stage, their paths, code dependencies and resources. The Snakefile and the DVC generator
(``peda dvc-yaml``) both build on :class:`Plan`; each job's typed arguments come from its
stage's resolver in :mod:`peda.workflow.stages`, which reads the plan, and the jobs run
the short ``peda STAGE --config ...`` form, which calls the stage with the same typed
arguments (:mod:`peda.workflow.commands`).

>>> from peda.workflow import stages
>>> from peda.workflow.plan import Plan
>>> plan = Plan.from_file("config/smoke.yaml")
>>> [d.name for d in plan.train_datasets()]
>>> stages.train_args(plan, "bc_p", plan.train_datasets()[0])
"""

from __future__ import annotations

import functools
import glob
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from peda.workflow import layout
from peda.workflow.config import (DEFAULT_CONFIG, ConfigError, check_semantics, load_config,
                                  repo_root)
from peda.workflow.layout import DatasetId
from peda.workflow.stages import STAGES


class _SourcesView(Mapping):
    """stage name -> its ``sources`` patterns, read from :data:`STAGES` (a registered stage
    included)."""

    def __getitem__(self, name):
        return list(STAGES[name].sources)

    def __iter__(self):
        return iter(STAGES)

    def __len__(self):
        return len(STAGES)


#: The ``src/peda`` files whose code decides each stage's artifacts (each stage's record in
#: :mod:`peda.workflow.stages` lists them): they are inputs of that stage's jobs, so editing
#: one reruns those jobs (and their dependents). cli.py, provenance.py and __init__.py are
#: left out on purpose: registering a new stage, or the sidecar format, must not invalidate
#: every artifact. Patterns with ``*`` may match nothing. The train and evaluate jobs also
#: depend on their method's modules (:meth:`Plan.sources`).
STAGE_SOURCES = _SourcesView()
#: Stages whose jobs also depend on the method's own code.
METHOD_STAGES = tuple(s.name for s in STAGES.values() if s.method)


@dataclass
class Plan:
    """Every job of the DAG, its inputs and outputs, for one validated config (the jobs'
    typed arguments: the stages' resolvers, :mod:`peda.workflow.stages`)."""

    config: dict
    root: Path = field(default_factory=Path)
    config_path: str = DEFAULT_CONFIG
    #: False for a stage that trains or evaluates no method (:func:`check_semantics`).
    check_methods: bool = True

    def __post_init__(self):
        self.root = Path(self.root)
        check_semantics(self.config, methods=self.check_methods)

    @classmethod
    def from_file(cls, config_path: str | Path, root: str | Path | None = None,
                  check_methods: bool = True) -> "Plan":
        root = Path(root) if root is not None else repo_root(Path(config_path).resolve().parent)
        cfg = load_config(config_path, root)
        try:
            rel = Path(config_path).resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            rel = str(config_path)
        try:
            return cls(cfg, root, rel, check_methods)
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

    @functools.cached_property
    def minari_datasets(self) -> dict[str, DatasetId]:
        """The Minari directory of every configured dataset (collected and variants) -> the
        dataset (the ``minari`` target's inputs, ``export_minari``'s source)."""
        return {layout.minari_dir(ds): ds for ds in self.all_datasets()}

    def train_jobs(self, method: str | None = None) -> list[tuple[str, DatasetId]]:
        """One training (and one evaluation) job per method and dataset; it covers every
        configured seed."""
        methods = [method] if method else self.method_names
        return [(m, ds) for m in methods for ds in self.train_datasets()]

    def dataset(self, name: str, kinds=("train", "collect", "variant")) -> DatasetId:
        """The dataset called ``name`` if the config makes it (a path's stem is accepted),
        for the main grid or an ablation."""
        name = Path(str(name)).name.removesuffix(".h5")
        ds = DatasetId.parse(name)
        pools = {"train": lambda: (self.train_datasets() + self.extra_train_datasets()
                                   + self.ood_datasets()),
                 "collect": lambda: (self.collect_datasets() + self.extra_collect_datasets()
                                     + self.ood_collect_datasets()),
                 "variant": lambda: self.variant_datasets() + self.ood_variant_datasets(),
                 "front": self.ood_front_datasets, "ood": self.ood_datasets}
        if not any(ds in pools[k]() for k in kinds):
            raise ConfigError(f"dataset {name} is not made by {self.config_path} "
                              f"(as a {' or '.join(kinds)} dataset)")
        return ds

    # -- ablations (docs/workflow.md "Ablations") ----------------------------------------
    @property
    def ablation_names(self) -> list[str]:
        return list(self.config.get("ablations", {}))

    def ablation(self, name: str) -> dict:
        """What the tables of ablation ``name`` select: its envs, qualities, dists and
        methods, plus what they compare with: the main distribution (High-H) next to Med-H /
        Low-H, and each 1-dim RTG twin's vector-RTG method (paper Appendix F)."""
        from peda.workflow.config import vector_rtg_base

        a = self._ablation_entry(name)
        methods = list(dict.fromkeys(a["methods"] + [b for b in map(vector_rtg_base, a["methods"])
                                                      if b]))
        return {"envs": list(a["envs"]), "qualities": list(a["qualities"]),
                "dists": self._ablation_dists(a), "methods": methods}

    def _ablation_entry(self, name: str) -> dict:
        ablations = self.config.get("ablations", {})
        if name not in ablations:
            raise ConfigError(f"ablation {name} is not in the ablations of {self.config_path} "
                              f"(known: {', '.join(ablations) or 'none'})")
        return ablations[name]

    @staticmethod
    def _ablation_dists(a: dict) -> list[str]:
        from peda.vocab import MAIN_DISTRIBUTION

        dists = list(a["dists"])
        if set(dists) - {MAIN_DISTRIBUTION}:
            dists = list(dict.fromkeys(dists + [MAIN_DISTRIBUTION]))
        return dists

    def ablation_datasets(self, name: str) -> list[DatasetId]:
        # From the config entry, not ablation(): the methods' pairing imports the registry.
        a, n_traj = self._ablation_entry(name), self.config["datasets"]["n_traj"]
        dists = self._ablation_dists(a)
        return [DatasetId(env, n_traj, q, d)
                for env in a["envs"] for q in a["qualities"] for d in dists]

    def ablation_runs(self, name: str) -> list[tuple[str, DatasetId]]:
        """Every (method, dataset) the ablation's tables read, the main grid's included."""
        return [(m, ds) for m in self.ablation(name)["methods"]
                for ds in self.ablation_datasets(name)]

    def extra_train_jobs(self) -> dict[tuple[str, DatasetId], str]:
        """The training (and evaluation) jobs the ablations add to the main grid, each once:
        job -> the first ablation that needs it."""
        main = set(self.train_jobs())
        out: dict = {}
        for name in self.ablation_names:
            for job in self.ablation_runs(name):
                if job not in main:
                    out.setdefault(job, name)
        return out

    def extra_train_datasets(self) -> list[DatasetId]:
        """Datasets the ablations train on that the main grid does not (their RTG fit and
        behaviour evaluation are extra jobs too)."""
        main = set(self.train_datasets())
        return list(dict.fromkeys(ds for name in self.ablation_names
                                  for ds in self.ablation_datasets(name) if ds not in main))

    def extra_collect_datasets(self) -> list[DatasetId]:
        main = set(self.collect_datasets())
        out = {d: None for ds in self.extra_train_datasets()
               for d in (ds, self.rtg_source(ds).base) if d not in main}
        return list(out)

    @property
    def all_method_names(self) -> list[str]:
        """The main grid's methods, then those only the ablations or ``ood`` train."""
        return list(dict.fromkeys(self.method_names + [m for m, _ in self.extra_train_jobs()]
                                  + [m for m, _ in self.ood_train_jobs()]))

    # -- out-of-distribution preferences (docs/workflow.md "OOD") ---------------------------
    @property
    def ood(self) -> dict | None:
        """The ``ood:`` block (envs, qualities, methods, variants, front, eval), or None."""
        from peda.vocab import VARIANTS

        o = self.config.get("ood")
        if not o:
            return None
        return {"envs": list(o["envs"]), "qualities": list(o["qualities"]),
                "methods": list(o["methods"]), "variants": list(o.get("variants", VARIANTS)),
                "front": dict(o.get("front", {})), "eval": dict(o.get("eval", {}))}

    @property
    def ood_protocol(self) -> dict:
        """The ``eval`` block the ``ood`` target's evaluations run with: the main grid's,
        with the lattice (``divisions_*``, ``divisions_by_env`` never the main grid's) and
        the episodes of ``ood.eval`` (docs/evaluation.md "Out-of-distribution
        preferences")."""
        if self.ood is None:
            raise ConfigError(f"{self.config_path} has no ood: block")
        return {**self.config["eval"], "divisions_by_env": {}, **self.ood["eval"]}

    def ood_datasets(self) -> list[DatasetId]:
        """Per env and quality the complete (High-H) dataset, then each variant of it."""
        from peda.vocab import MAIN_DISTRIBUTION

        o, n = self.ood, self.config["datasets"]["n_traj"]
        if o is None:
            return []
        return [DatasetId(env, n, q, MAIN_DISTRIBUTION, v) for env in o["envs"]
                for q in o["qualities"] for v in [None, *o["variants"]]]

    def ood_front_datasets(self) -> list[DatasetId]:
        """The complete datasets whose front approximators RD compares with (``fit_front``)."""
        return [ds for ds in self.ood_datasets() if not ds.variant]

    def ood_variant_datasets(self) -> list[DatasetId]:
        """The variants ``ood`` trains on, and those their RTG regressors are fitted on."""
        out = {}
        for ds in self.ood_datasets():
            if ds.variant:
                out.setdefault(ds, None)
                out.setdefault(self.rtg_source(ds), None)
        return list(out)

    def ood_collect_datasets(self) -> list[DatasetId]:
        return list(dict.fromkeys(d for ds in self.ood_datasets()
                                  for d in (ds.base, self.rtg_source(ds).base)))

    def ood_runs(self) -> list[tuple[str, DatasetId]]:
        """Every (method, dataset) the ``ood`` report reads."""
        o = self.ood
        return [(m, ds) for m in o["methods"] for ds in self.ood_datasets()] if o else []

    def ood_train_jobs(self) -> list[tuple[str, DatasetId]]:
        """The training jobs ``ood`` adds to the main grid and the ablations (a complete
        dataset's model is reused where either has it; every run of :meth:`ood_runs` is
        evaluated again on the target's lattice, ``ood_evaluate``)."""
        have = set(self.train_jobs()) | set(self.extra_train_jobs())
        return [job for job in self.ood_runs() if job not in have]

    def ood_eval_files(self, method, ds, suffixes=(".json", ".npz")) -> list[str]:
        """A run's evaluations on the ``ood`` target's lattice (:data:`layout.OOD_EVAL`)."""
        return [layout.ood_eval_stem(method, ds, s) + x for s in self.seeds for x in suffixes]

    def ood_eval_results(self, suffixes=(".json", ".npz")) -> list[str]:
        """What the ``ood`` report reads, all on the target's lattice: every run's results
        and the behaviour rows of the complete datasets (the behaviour deviation's
        reference)."""
        out = [f for m, ds in self.ood_runs() for f in self.ood_eval_files(m, ds, suffixes)]
        out += [layout.ood_behavior_eval_stem(ds) + x for ds in self.ood_front_datasets()
                for x in suffixes]
        return out

    def ood_summary(self) -> dict:
        """Jobs the ``ood`` target adds to the main grid's and the ablations', per stage."""
        have = set(self.collect_datasets()) | set(self.extra_collect_datasets())
        trained = set(self.train_datasets()) | set(self.extra_train_datasets())
        new_ds = [ds for ds in self.ood_datasets() if ds not in trained]
        return {
            "collect": len([d for d in self.ood_collect_datasets() if d not in have]),
            "variant": len([d for d in self.ood_variant_datasets()
                            if d not in set(self.variant_datasets())]),
            "fit_rtg": len(new_ds),
            "train": len(self.ood_train_jobs()),
            "ood_evaluate": len(self.ood_runs()),
            "ood_evaluate_behavior": len(self.ood_front_datasets()),
            "fit_front": len(self.ood_front_datasets()),
            "ood_report": 1 if self.ood else 0,
        }

    def ablation_eval_results(self, name: str, suffixes=(".json",)) -> list[str]:
        """Everything the ablation's tables read: its runs and the behaviour rows."""
        out = [f for m, ds in self.ablation_runs(name) for f in self.eval_files(m, ds, suffixes)]
        out += [self.behavior_eval_stem(ds) + x for ds in self.ablation_datasets(name)
                for x in suffixes]
        return out

    # -- paths ---------------------------------------------------------------------------
    def behavior_files(self, env: str, directory: str | None = None) -> list[str]:
        d = directory or self.config["behavior"]["dir"]
        return [f"{d}/{env}/ensemble.json", f"{d}/{env}/policies.npz"]

    model_dir = staticmethod(layout.model_dir)
    eval_stem = staticmethod(layout.eval_stem)
    behavior_eval_stem = staticmethod(layout.behavior_eval_stem)
    rtg_path = staticmethod(layout.rtg_path)

    def model_files(self, method, ds, seeds=None) -> list[str]:
        return [f"{self.model_dir(method, ds, s)}/{f}" for s in (seeds or self.seeds)
                for f in layout.MODEL_FILES]

    def eval_files(self, method, ds, suffixes=(".json", ".npz")) -> list[str]:
        return [self.eval_stem(method, ds, s) + x for s in self.seeds for x in suffixes]

    def eval_results(self, suffixes=(".json",)) -> list[str]:
        """Everything the report reads: each method's runs and the behaviour rows."""
        out = [f for m, ds in self.train_jobs() for f in self.eval_files(m, ds, suffixes)]
        out += [self.behavior_eval_stem(ds) + x for ds in self.train_datasets() for x in suffixes]
        return out

    # -- code dependencies ---------------------------------------------------------------
    def _expand(self, patterns) -> list[str]:
        out = []
        for pat in patterns:
            rel = f"src/peda/{pat}"
            if any(c in pat for c in "*?["):
                out += sorted(Path(p).relative_to(self.root).as_posix()
                              for p in glob.glob(str(self.root / rel)))
            elif (self.root / rel).is_file():
                out.append(rel)
            else:
                raise ConfigError(f"workflow source {rel} does not exist (listed for a stage in "
                                  f"a stage of peda.workflow.stages or imported by a method)")
        return list(dict.fromkeys(out))

    def sources(self, stage: str, method: str | None = None) -> list[str]:
        """The ``src/peda`` files whose edits rerun ``stage``'s jobs (for ``method``)."""
        files = self._expand(STAGE_SOURCES[stage])
        if STAGES[stage].method:
            if method is None:
                raise ValueError(f"stage {stage} needs a method")
            files += [f for f in self.method_sources(method) if f not in files]
        return files

    def method_sources(self, method: str) -> list[str]:
        """The method's module and the ``peda.methods`` modules it imports (its
        registration says which module; :meth:`MethodSpec.source_modules`)."""
        from peda.methods import get_method

        mods = get_method(method).source_modules()
        return self._expand([m.split(".", 1)[1].replace(".", "/") + ".py" for m in mods])

    # -- resources -----------------------------------------------------------------------
    def threads(self, stage: str) -> int:
        return int(self.config.get("threads", {}).get(stage, 1))

    def base_resources(self, stage: str, method: str | None = None) -> dict:
        """One job's first attempt (docs/workflow.md, "SLURM"): ``mem_mb`` and ``runtime``
        from the config's ``resources:`` (``every_stage``, then the stage's), ``gpu`` only when
        ``train.gpu`` is on and the method is registered with ``gpu=True``, and the
        ``slurm:`` account/partition the config names (none: the site's default)."""
        from peda.methods import get_method

        res = self.config.get("resources", {})
        out = {"mem_mb": 2000, "runtime": 60}
        out.update(res.get("every_stage", {}))
        out.update(res.get(stage, {}))
        slurm = self.config.get("slurm", {})
        out["runtime"] = min(out["runtime"], self.max_runtime)
        gpu = (method is not None and stage == "train" and self.config["train"]["gpu"]
               and get_method(method).gpu)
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

    def train_behavior_sources(self, env: str) -> list[str]:
        """Ensembles another environment's retraining must finish first (``init_from``)."""
        from peda.behavior.settings import env_settings

        source = env_settings(env).get("init_from")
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
            "curves": 1,
        }

    def ablation_summary(self) -> dict:
        """Jobs the ``ablations`` target adds to the main grid's, per stage."""
        return {
            "collect": len(self.extra_collect_datasets()),
            "fit_rtg": len(self.extra_train_datasets()),
            "train": len(self.extra_train_jobs()),
            "evaluate": len(self.extra_train_jobs()),
            "evaluate_behavior": len(self.extra_train_datasets()),
            "ablation_tables": len(self.ablation_names),
        }

    def train_logs(self) -> list[str]:
        """The loss log of every run of the main grid (what ``peda curves`` draws)."""
        return [f for m, ds in self.train_jobs() for f in self.model_files(m, ds)
                if f.endswith("/" + layout.MODEL_FILES[-1])]

