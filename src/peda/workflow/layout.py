"""Where every artifact of the DAG lives, and the D4MORL dataset names
(docs/architecture.md "Data flow"). Paths are relative to the repository root, the working
directory of every job."""

from __future__ import annotations

from dataclasses import dataclass

import peda.vocab as vocab

DATASET = "data/d4morl/{env}/{dataset}.h5"
#: The Minari root of ``peda export-minari`` (``MINARI_DATASETS_PATH=data/minari``).
MINARI_ROOT = "data/minari"
RTG = "results/rtg/{dataset}.json"
#: The front approximator of a complete dataset (the ood target's RD, ``peda fit-front``).
FRONT = "results/front/{dataset}.safetensors"
FRONT_DIR = "results/front"
MODEL_DIR = "results/models/{method}/{dataset}/seed{seed}"
MODEL_FILES = ("policy.json", "model.safetensors", "train_log.csv")
EVAL = "results/eval/{method}/{dataset}/seed{seed}"        # + .json / .npz
BEHAVIOR_EVAL = "results/eval/behavior/{dataset}"          # + .json / .npz
TABLES = "results/tables"
ABLATIONS = "results/ablations"                            # + /{ablation}: its tables
OOD = "results/ood"                                        # the ood target's report
#: The ood target's evaluations, on its own lattice (``ood.eval``, docs/evaluation.md
#: "Out-of-distribution preferences"): the same layout as :data:`EVAL` under its own root,
#: so that none of the main grid's is overwritten.
OOD_EVAL_DIR = "results/ood_eval"
OOD_EVAL = OOD_EVAL_DIR + "/{method}/{dataset}/seed{seed}"  # + .json / .npz
OOD_BEHAVIOR_EVAL = OOD_EVAL_DIR + "/behavior/{dataset}"    # + .json / .npz
PLOTS = "results/plots"
CURVES = "results/curves"                                  # training curves of every run
DATASET_STATS = "results/dataset_stats"
LOGS = "logs"
BENCHMARKS = "logs/benchmarks"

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
        return vocab.dataset_name(self.env, self.n_traj, self.quality, self.dist, self.variant)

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
        n = vocab.parse_dataset_name(name)
        return cls(n.env, n.n_traj, n.quality, n.dist, n.variant)


def _name(ds) -> str:
    return ds.name if isinstance(ds, DatasetId) else str(ds)


def model_dir(method: str, ds, seed) -> str:
    return MODEL_DIR.format(method=method, dataset=_name(ds), seed=seed)


def eval_stem(method: str, ds, seed) -> str:
    return EVAL.format(method=method, dataset=_name(ds), seed=seed)


def behavior_eval_stem(ds) -> str:
    return BEHAVIOR_EVAL.format(dataset=_name(ds))


def ood_eval_stem(method: str, ds, seed) -> str:
    return OOD_EVAL.format(method=method, dataset=_name(ds), seed=seed)


def ood_behavior_eval_stem(ds) -> str:
    return OOD_BEHAVIOR_EVAL.format(dataset=_name(ds))


def rtg_path(ds) -> str:
    return RTG.format(dataset=_name(ds))


def front_path(ds) -> str:
    return FRONT.format(dataset=_name(ds))


def minari_dir(ds: DatasetId) -> str:
    """The Minari dataset directory of ``ds`` under :data:`MINARI_ROOT` (its Minari id,
    :func:`peda.minari_export.minari_id`)."""
    from peda.minari_export import minari_id

    return f"{MINARI_ROOT}/{minari_id(ds.env, ds.quality, ds.dist, ds.n_traj, ds.variant)}"


def ablation_dir(name: str) -> str:
    return f"{ABLATIONS}/{name}"
