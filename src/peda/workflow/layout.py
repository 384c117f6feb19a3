"""Where every artifact of the DAG lives, and the D4MORL dataset names
(docs/architecture.md "Data flow"). Paths are relative to the repository root, the working
directory of every job."""

from __future__ import annotations

import re
from dataclasses import dataclass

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

_DATASET_RE = re.compile(
    r"^(?P<env>MO-[A-Za-z0-9]+-v\d+)_(?P<n_traj>\d+)_(?P<quality>expert|amateur)_"
    r"(?P<dist>uniform|wide|narrow)(?:_(?P<variant>shattered|narrow))?$")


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


def _name(ds) -> str:
    return ds.name if isinstance(ds, DatasetId) else str(ds)


def model_dir(method: str, ds, seed) -> str:
    return MODEL_DIR.format(method=method, dataset=_name(ds), seed=seed)


def eval_stem(method: str, ds, seed) -> str:
    return EVAL.format(method=method, dataset=_name(ds), seed=seed)


def behavior_eval_stem(ds) -> str:
    return BEHAVIOR_EVAL.format(dataset=_name(ds))


def rtg_path(ds) -> str:
    return RTG.format(dataset=_name(ds))
