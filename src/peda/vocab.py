"""The benchmark's vocabulary, declared once: everything else imports it.

* environments: the registered environment ids (the six D4MORL ones, ``docs/datasets.md``,
  and any added one: :mod:`peda.envs.registry`) and their short display names; every
  episode is cut at :data:`MAX_EPISODE_STEPS` steps;
* dataset qualities (``expert``, ``amateur``: the behaviour rule that collected them);
* preference distributions by their D4MORL names (``uniform``, ``wide``, ``narrow``) with
  the paper's labels (High-H, Med-H, Low-H; paper Section 4.1);
* dataset variants (``shattered``, ``trimmed``: MODULI's Shattered and Narrow, paper Section
  5.4, ``docs/datasets.md``; ``narrow`` is only ever the Low-H distribution);
* the dataset name ``{env}_{n_traj}_{quality}_{dist}[_{variant}]``: :func:`dataset_name`
  builds it, :func:`parse_dataset_name` reads it, :data:`DATASET_NAME_PATTERN` matches it.

This module imports nothing heavier than the environment registry (gymnasium and numpy, no
MuJoCo model), so the CLI's ``choices=``, the Snakemake ``wildcard_constraints``, the
report and the tests can all derive from it.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from peda.envs import registry as _registry
from peda.envs.registry import MAX_EPISODE_STEPS  # noqa: F401  (every episode's limit)

#: The registered environments, in table order (the paper's for the six D4MORL ones).
ENV_IDS: tuple[str, ...] = _registry.env_ids()
#: Short names for tables and plots (Hopper-v3 is the 3-objective Hopper).
ENV_LABELS: dict[str, str] = {e: _registry.get_spec(e).label for e in ENV_IDS}
#: Divisions of the evaluation's preference lattice per number of objectives (paper
#: Section 6: 501 points for two objectives, 325 for three).
EVAL_LATTICE_DIVISIONS: dict[int, int] = {2: 500, 3: 24}

#: Dataset qualities: the behaviour rule that collected the data (``docs/datasets.md``).
QUALITIES: tuple[str, ...] = ("expert", "amateur")
QUALITY_LABELS: dict[str, str] = {"expert": "Expert", "amateur": "Amateur"}

#: Preference distributions by their D4MORL names, and the paper's labels for them.
DISTRIBUTIONS: tuple[str, ...] = ("uniform", "wide", "narrow")
DIST_LABELS: dict[str, str] = {"uniform": "High-H", "wide": "Med-H", "narrow": "Low-H"}
#: The distribution of the paper's main tables; the others form its distribution ablation.
MAIN_DISTRIBUTION = "uniform"

#: Dataset variants derived from a collected dataset (paper Section 5.4).
VARIANTS: tuple[str, ...] = ("shattered", "trimmed")


def _alternatives(words) -> str:
    return "|".join(re.escape(w) for w in words)


#: Regular expressions (no anchors, no groups) for the Snakemake ``wildcard_constraints``.
ENV_PATTERN = _alternatives(ENV_IDS)
QUALITY_PATTERN = _alternatives(QUALITIES)
DIST_PATTERN = _alternatives(DISTRIBUTIONS)
VARIANT_PATTERN = _alternatives(VARIANTS)
#: A collected (base) dataset's name, ``{env}_{n_traj}_{quality}_{dist}``.
BASE_DATASET_PATTERN = (f"(?:{ENV_PATTERN})_\\d+_(?:{QUALITY_PATTERN})_(?:{DIST_PATTERN})")
#: Any dataset's name: a base name, optionally followed by ``_{variant}``.
DATASET_NAME_PATTERN = f"{BASE_DATASET_PATTERN}(?:_(?:{VARIANT_PATTERN}))?"

_DATASET_NAME_RE = re.compile(
    f"^(?P<env>{ENV_PATTERN})_(?P<n_traj>\\d+)_(?P<quality>{QUALITY_PATTERN})_"
    f"(?P<dist>{DIST_PATTERN})(?:_(?P<variant>{VARIANT_PATTERN}))?$")


def _check(kind: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ValueError(f"unknown {kind} {value!r}; expected one of {', '.join(allowed)}")


def dataset_name(env_id: str, n_traj: int, quality: str, dist: str,
                 variant: str | None = None) -> str:
    """D4MORL-style name, e.g. ``MO-Hopper-v2_50000_expert_uniform`` (+ ``_shattered``)."""
    _check("environment", env_id, ENV_IDS)
    _check("quality", quality, QUALITIES)
    _check("preference distribution", dist, DISTRIBUTIONS)
    if variant is not None:
        _check("variant", variant, VARIANTS)
    if int(n_traj) < 1 or int(n_traj) != n_traj:
        raise ValueError(f"n_traj must be a positive integer, got {n_traj!r}")
    base = f"{env_id}_{int(n_traj)}_{quality}_{dist}"
    return f"{base}_{variant}" if variant else base


@dataclass(frozen=True)
class DatasetName:
    """The parts of a dataset name (see :func:`parse_dataset_name`)."""

    env: str
    n_traj: int
    quality: str
    dist: str
    variant: str | None = None

    def __str__(self) -> str:
        return dataset_name(self.env, self.n_traj, self.quality, self.dist, self.variant)


def parse_dataset_name(name: str) -> DatasetName:
    """Split ``{env}_{n_traj}_{quality}_{dist}[_{variant}]``; a clear error if it is not one."""
    m = _DATASET_NAME_RE.match(name)
    if m is None:
        raise ValueError(
            f"not a D4MORL dataset name: {name!r} (expected ENV_NTRAJ_QUALITY_DIST[_VARIANT] "
            f"with QUALITY in {'|'.join(QUALITIES)}, DIST in {'|'.join(DISTRIBUTIONS)}, "
            f"VARIANT in {'|'.join(VARIANTS)})")
    return DatasetName(m["env"], int(m["n_traj"]), m["quality"], m["dist"], m["variant"])


def dataset_label(quality: str, dist: str) -> str:
    """The paper's dataset label, e.g. ``High-H-Expert``."""
    _check("quality", quality, QUALITIES)
    _check("preference distribution", dist, DISTRIBUTIONS)
    return f"{DIST_LABELS[dist]}-{QUALITY_LABELS[quality]}"
