"""``peda.load_d4morl``: a D4MORL dataset for your own code (docs/datasets.md, "Using the
datasets in your own code").

The file is the workflow's: the same path (``data/d4morl/{env}/{dataset}.h5`` under the
workflow directory) and, when it is missing, the same collection (``peda.collect`` with the
workflow config's ``datasets.seed``, ``datasets.batch_size`` and ``behavior.dir``, as
``peda collect --config C --dataset NAME`` runs it), so its ``meta["content_hash"]`` equals
that of the file ``snakemake`` would make.
"""

from __future__ import annotations

import os
from pathlib import Path


def load_d4morl(env_id: str, quality: str = "expert", dist: str = "uniform", n_traj: int = 200,
                *, workdir: str | os.PathLike | None = None,
                config: str | os.PathLike | None = None, progress: bool = False):
    """``(dataset, env_id)``: the D4MORL dataset ``{env_id}_{n_traj}_{quality}_{dist}`` as a
    :class:`peda.datasets.Dataset` (arrays + ``meta``), and the gymnasium id to pass to
    ``gymnasium.make`` (registered by this call).

    ``quality`` is ``expert`` or ``amateur``, ``dist`` ``uniform`` / ``wide`` / ``narrow``
    (High-H / Med-H / Low-H, paper Section 4.1); ``n_traj=200`` is the default workflow's
    size (the paper's is 50000). ``workdir`` is the directory the file lives under, at
    ``data/d4morl/{env}/{name}.h5``; by default the directory named by the environment
    variable ``PEDA_DATA``, else the workflow checkout holding the working directory (or
    this package's checkout, for an editable install), else the user cache directory
    ``$XDG_CACHE_HOME/d4morl-peda`` (``~/.cache/d4morl-peda``). ``config`` is the workflow
    config whose collection settings apply: by default ``config/config.yaml`` under
    ``workdir``, else the default config (the checkout's, or the copy an installed wheel
    carries, read with its shipped behaviour ensembles), so that the arrays (and
    ``meta["content_hash"]``) equal those of the file the default workflow collects. A
    missing file is collected (minutes at n_traj=200).
    Unknown words are a one-line ``ValueError``.
    """
    import peda.vocab as vocab

    name = vocab.dataset_name(env_id, n_traj, quality, dist)   # one-line error for bad words
    import peda.datasets as datasets
    from peda.envs import register_all
    from peda.workflow.layout import DatasetId

    workdir = Path(workdir) if workdir is not None else _workflow_dir()
    ds_id = DatasetId.parse(name)
    path = workdir / ds_id.path
    if not path.is_file():
        _collect(ds_id, path, workdir, config, progress)
    register_all()
    return datasets.load(path), env_id


#: The environment variable naming the directory datasets are read from and collected into.
DATA_ENV = "PEDA_DATA"


def _workflow_dir() -> Path:
    """``$PEDA_DATA``, else the checkout, else the user cache directory."""
    from peda.version import DISTRIBUTION
    from peda.workflow.config import ConfigError, repo_root

    if os.environ.get(DATA_ENV):
        return Path(os.environ[DATA_ENV])
    try:
        return repo_root()
    except ConfigError:
        cache = os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache"
        return Path(cache) / DISTRIBUTION


def _collect(ds_id, path: Path, workdir: Path, config, progress: bool) -> None:
    """Collect ``ds_id`` as the workflow's ``collect`` job does
    (``peda.workflow.stages.collect_args``)."""
    from peda.collect import CollectConfig, collect
    from peda.workflow.config import DEFAULT_CONFIG, read_config_file, resource_root

    # Relative paths of a config (behavior.dir) are read from the tree the config is in.
    base = workdir
    if config is None:
        config = workdir / DEFAULT_CONFIG
        if not config.is_file():
            base = resource_root()
            config = base / DEFAULT_CONFIG
    config = Path(config)
    if not config.is_file():
        raise FileNotFoundError(f"workflow config not found: {config} (pass config=)")
    cfg = read_config_file(config)
    try:
        d, behavior_dir = cfg["datasets"], cfg["behavior"]["dir"]
        seed, batch_size = int(d["seed"]), int(d["batch_size"])
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"{config}: no usable datasets.seed / datasets.batch_size / "
                         f"behavior.dir ({e})") from None
    behavior_dir = Path(behavior_dir)
    if not behavior_dir.is_absolute():
        behavior_dir = base / behavior_dir
    collect(CollectConfig(ds_id.env, ds_id.quality, ds_id.dist, ds_id.n_traj, seed,
                          batch_size=batch_size, behavior_dir=str(behavior_dir)),
            path, progress=progress)
