"""D4MORL datasets as Minari datasets (HDF5 storage), and back (docs/datasets.md, "Using the
datasets in your own code").

One of our dataset files becomes the Minari dataset
``d4morl-peda/{env}/{quality}-{dist}-{n_traj}traj-v0`` (``-{variant}`` before the count for
a variant): the namespace says the data is this package's regeneration, not the files the
D4MORL authors released, and the count keeps a 200- and a 50,000-trajectory export apart.
One Minari episode per trajectory, with

* ``observations`` ``(T + 1, obs_dim)``: the trajectory's observations and its final one;
* ``actions`` ``(T, act_dim)``, ``rewards`` ``(T, n_obj)``: the objective vectors, not a
  scalar (Minari stores whatever array it is given);
* ``terminations`` / ``truncations``: our ``terminals`` / ``timeouts`` (the 500-step cut);
* the episode's reset seed as Minari's episode ``seed``, and its ``preference``,
  ``return`` and ``policy_id`` as episode metadata
  (``dataset.storage.get_episode_metadata``).

What Minari has no field for goes into the dataset's metadata: ``reward_space`` (serialized
like Minari's own spaces), ``objective_names``, ``n_obj``, ``max_episode_steps`` (the
horizon), ``content_hash`` (this project's hash of the arrays, ``meta["content_hash"]`` of
the source file), ``content_hash_version`` (the definition of that hash it was made with;
:func:`to_dataset` refuses one it does not know), ``peda_version`` and ``peda_meta`` (the
source file's metadata: how it was collected, with which ensemble and seed),
``behavior_share_of_paper_B`` (the behaviour ensemble's hypervolume over the paper's B, when
the ensemble is at hand). Minari's ``description`` is the dataset card (:func:`dataset_card`:
what the data is, how it was made, the behaviour policy's quality, licence, citation), its
``requirements`` name this package, mujoco and gymnasium at the versions that made it, so
that ``recover_environment`` in an environment without them warns with the ``pip install``
line before the import fails; the namespaces ``d4morl-peda`` and ``d4morl-peda/{env}`` carry
a description of their own (Minari's ``namespace_metadata.json``).

Minari is an optional dependency (``pip install 'd4morl-peda[minari]'``); it is imported
only when an export or an import runs.
"""

from __future__ import annotations

import contextlib
import json
import os
import shutil
from pathlib import Path

import numpy as np

from peda.provenance import json_default
from peda.version import DISTRIBUTION

#: The datasets are named after the package that regenerates them.
NAMESPACE = DISTRIBUTION
#: The Minari version suffix of every exported dataset; bump it when the export's content
#: changes for the same source file.
EXPORT_VERSION = 0
#: Episode metadata keys of an exported episode (besides Minari's ``id`` and ``seed``).
EPISODE_KEYS = ("preference", "return", "policy_id")


def _require_minari():
    try:
        import minari
    except ImportError:
        raise ImportError("the Minari export needs the optional dependency minari: "
                          f"pip install '{DISTRIBUTION}[minari]'") from None
    return minari


def minari_id(env_id: str, quality: str, dist: str, n_traj: int, variant: str | None = None,
              version: int = EXPORT_VERSION) -> str:
    """The Minari id of a D4MORL dataset, e.g.
    ``d4morl-peda/MO-Hopper-v2/expert-uniform-200traj-v0``."""
    import peda.vocab as vocab

    vocab.dataset_name(env_id, n_traj, quality, dist, variant)   # one-line error for bad words
    name = f"{quality}-{dist}" + (f"-{variant}" if variant else "") + f"-{int(n_traj)}traj"
    return f"{NAMESPACE}/{env_id}/{name}-v{int(version)}"


def check_minari_id(dataset_id: str) -> str:
    """Refuse a Minari id that is not ``NAMESPACE/.../NAME-vVERSION`` made of plain names:
    one with ``..``, ``.`` or an empty part, an absolute path or a backslash would place
    the export (or the directories made for it) outside the Minari root. Checked before
    anything is created (docs/faults.md)."""
    import re

    parts = str(dataset_id).split("/")
    bad = [p for p in parts if not re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.-]*", p)]
    if bad or not re.search(r"-v\d+$", parts[-1]):
        why = (f"the part {bad[0]!r} is not a plain name (letters, digits, '_', '-', '.'; "
               f"no '..')" if bad else "it does not end in -vVERSION")
        raise ValueError(f"bad Minari id {dataset_id!r}: {why}; give NAMESPACE/NAME-vN, e.g. "
                         f"{NAMESPACE}/MO-Hopper-v2/expert-uniform-200traj-v{EXPORT_VERSION}")
    return dataset_id


def dataset_minari_id(ds) -> str:
    """:func:`minari_id` of a :class:`peda.datasets.Dataset` from its metadata."""
    meta = ds.meta
    missing = [k for k in ("quality", "dist") if k not in meta]
    if missing:
        raise ValueError(f"dataset of {ds.env_id} has no {' or '.join(missing)} in its metadata; "
                         f"pass the Minari id explicitly")
    return minari_id(ds.env_id, meta["quality"], meta["dist"], ds.n_traj, meta.get("variant"))


#: How to cite the data: the paper whose benchmark it regenerates (CITATION.cff
#: ``preferred-citation``) and this package.
CITATION = ("Zhu, Dang and Grover, \"Scaling Pareto-Efficient Decision Making via Offline "
            "Multi-Objective RL\", ICLR 2023 (arXiv:2305.00567); and the d4morl-peda software "
            "(its CITATION.cff)")
#: The licence of the exported data: that of the package that generates it.
LICENSE = "MIT"


def behavior_share(ds) -> float | None:
    """The hypervolume of the behaviour ensemble ``ds`` was collected with (its evaluated
    return vectors, reference 0) over the paper's expert B for the environment (its Table 1;
    ``data/behavior/REPORT.md``); None when that ensemble (the same ``policies_sha256``) is
    found neither where the dataset's config says nor among the copies a wheel carries."""
    from peda.anchors import paper_hypervolume
    from peda.behavior.ensemble import load_ensemble
    from peda.metrics import hypervolume
    from peda.resources import PACKAGE_DATA

    want = (ds.meta.get("behavior") or {}).get("policies_sha256")
    configured = (ds.meta.get("config") or {}).get("behavior_dir")
    for root in [configured, PACKAGE_DATA / "data" / "behavior"]:
        path = Path(root) / ds.env_id / "ensemble.json" if root else None
        if want and path is not None and path.is_file():
            try:
                if json.loads(path.read_text()).get("policies_sha256") != want:
                    continue
            except ValueError:
                continue
            ens = load_ensemble(ds.env_id, root=root)
            return float(hypervolume(ens.G) / paper_hypervolume(ds.env_id, "expert", "B"))
    return None


def dataset_card(ds, share: float | None) -> str:
    """Minari's ``description`` of an export: what the data is, how it was made, how good its
    behaviour policy is against the paper's B (``share``, :func:`behavior_share`), licence
    and citation."""
    from peda.envs import get_task
    from peda.version import __version__
    from peda.vocab import DIST_LABELS

    task, meta = get_task(ds.env_id), ds.meta
    dist = meta.get("dist")
    variant = f", variant {meta['variant']}" if meta.get("variant") else ""
    n_pol = (meta.get("behavior") or {}).get("n_policies")
    ensemble = f"{n_pol} PPO policies" if n_pol else "PPO policies"
    quality = (f"the ensemble's hypervolume is {100 * share:.0f} % of the paper's expert "
               f"behaviour-policy B for this environment (Table 1)" if share is not None else
               "the ensemble's hypervolume against the paper's B is in the package's "
               "data/behavior/REPORT.md")
    return (
        f"D4MORL dataset {meta.get('name', ds.env_id)} regenerated by {DISTRIBUTION} "
        f"{__version__}: {ds.n_traj} trajectories of {ds.env_id} ({task.n_obj} objectives: "
        f"{', '.join(task.objective_names)}), {meta.get('quality')} action rule, "
        f"{dist} preferences ({DIST_LABELS.get(dist, dist)}){variant}. "
        f"These are not the files the D4MORL authors released: the data is collected with "
        f"D4MORL's Algorithm 1 (peda.collect) from this project's own behaviour ensemble "
        f"({ensemble} trained by peda.behavior, not the paper's PGMORL policies); {quality}. "
        f"Rewards are {task.n_obj}-objective vectors; each episode's preference, return and "
        f"behaviour policy id are episode metadata. Licence: {LICENSE}. Cite: {CITATION}.")


def namespace_descriptions(env_id: str) -> dict[str, str]:
    """The descriptions of the namespaces an export of ``env_id`` lives in."""
    from peda.envs import get_task

    task = get_task(env_id)
    return {
        NAMESPACE: (f"D4MORL (Zhu et al., ICLR 2023) regenerated by {DISTRIBUTION} from its own "
                    f"behaviour ensembles: not the datasets the paper's authors released. One "
                    f"dataset per environment, quality, preference distribution and trajectory "
                    f"count; rewards are objective vectors."),
        f"{NAMESPACE}/{env_id}": (f"{env_id}: {task.n_obj} objectives "
                                  f"({', '.join(task.objective_names)})."),
    }


@contextlib.contextmanager
def _datasets_root(root: Path):
    """Minari reads its root from ``MINARI_DATASETS_PATH`` only; point it at ``root`` for the
    duration, so nothing is written under the user's ``~/.minari``."""
    before = os.environ.get("MINARI_DATASETS_PATH")
    os.environ["MINARI_DATASETS_PATH"] = str(root)
    try:
        yield
    finally:
        if before is None:
            os.environ.pop("MINARI_DATASETS_PATH", None)
        else:
            os.environ["MINARI_DATASETS_PATH"] = before


def export(ds, root: str | os.PathLike, dataset_id: str | None = None) -> Path:
    """Write ``ds`` (a validated :class:`peda.datasets.Dataset`) as the Minari dataset
    ``dataset_id`` (default :func:`dataset_minari_id`) under the Minari root ``root``;
    returns the dataset's directory ``root/dataset_id``.

    The dataset is built in a temporary root inside ``root`` and renamed into place, so
    ``root/dataset_id`` never holds a half-written dataset; an existing one is refused.
    """
    if dataset_id is not None:
        check_minari_id(dataset_id)
    minari = _require_minari()
    import warnings

    import gymnasium
    import mujoco
    from minari.data_collector import EpisodeBuffer
    from minari.serialization import serialize_space

    from peda.datasets import CONTENT_HASH_VERSION, DatasetError, content_hash
    from peda.envs import get_task, make
    from peda.version import __version__

    ds.validate(f"dataset of {ds.env_id}")
    task = get_task(ds.env_id)
    dataset_id = check_minari_id(dataset_id or dataset_minari_id(ds))
    recorded = ds.meta.get("content_hash")
    # A loaded file's hash is checked by the definition it was made with.
    hash_version = (ds.meta.get("content_hash_version", CONTENT_HASH_VERSION)
                    if recorded is not None else CONTENT_HASH_VERSION)
    actual_hash = content_hash(ds, version=hash_version)
    if recorded is not None and recorded != actual_hash:
        raise DatasetError(f"dataset of {ds.env_id}: arrays hash to {actual_hash[:12]}..., its "
                           f"metadata records {str(recorded)[:12]}...; it was changed after "
                           f"loading")
    root = Path(root)
    final = root / dataset_id
    # An empty directory (one a workflow manager made for the output) is replaced.
    if final.exists() and not (final.is_dir() and not any(final.iterdir())):
        raise ValueError(f"Minari dataset {dataset_id} already exists at {final}; remove it "
                         f"first")
    root.mkdir(parents=True, exist_ok=True)
    # Absolute: Minari joins a relative root into its paths twice.
    tmp_root = root.resolve() / f".minari-export.{os.getpid()}.tmp"
    share = behavior_share(ds)
    env = make(ds.env_id)
    try:
        buffers = []
        for i in range(ds.n_traj):
            t = ds.trajectory(i)
            buffers.append(EpisodeBuffer(
                id=i, seed=int(ds.reset_seeds[i]),
                observations=np.concatenate([t["observations"], t["final_observation"][None]]),
                actions=t["actions"], rewards=t["raw_rewards"], terminations=t["terminals"],
                truncations=t["timeouts"],
                # an empty group, so that Minari's episodes have their ``infos`` dict
                infos={}))
        with _datasets_root(tmp_root), warnings.catch_warnings():
            # Minari warns about every optional field left empty (code link, e-mail); this
            # project has no public address yet, and the source file's provenance is in
            # ``peda_meta``.
            warnings.filterwarnings("ignore", category=UserWarning, module="minari")
            mds = minari.create_dataset_from_buffers(
                dataset_id, buffers, env=ds.env_id, eval_env=ds.env_id,
                algorithm_name="D4MORL Algorithm 1 (peda.collect; docs/datasets.md)",
                author=DISTRIBUTION, description=dataset_card(ds, share),
                requirements=[f"{DISTRIBUTION}=={__version__}",
                              f"mujoco=={mujoco.__version__}",
                              f"gymnasium=={gymnasium.__version__}"])
            mds.storage.update_metadata({
                "reward_space": serialize_space(env.unwrapped.reward_space),
                "objective_names": list(task.objective_names),
                "n_obj": int(task.n_obj),
                "max_episode_steps": int(env.spec.max_episode_steps),
                "content_hash": actual_hash,
                "content_hash_version": hash_version,
                "peda_version": __version__,
                "peda_meta": json.loads(json.dumps(ds.meta, default=json_default)),
                "behavior_share_of_paper_B": share,
            })
            mds.storage.update_episode_metadata(
                [{"preference": ds.preferences[i], "return": ds.returns[i],
                  "policy_id": int(ds.policy_ids[i])} for i in range(ds.n_traj)])
        built = tmp_root / dataset_id
        final.parent.mkdir(parents=True, exist_ok=True)
        _write_namespace_metadata(root.resolve(), ds.env_id)
        os.replace(built, final)
    except OSError as e:
        from peda.provenance import path_os_error

        raise path_os_error(e, final) from None
    finally:
        env.close()
        shutil.rmtree(tmp_root, ignore_errors=True)
    return final


def _write_namespace_metadata(root: Path, env_id: str) -> None:
    """Minari's namespace files (``d4morl-peda/``, ``d4morl-peda/{env}/``) with their
    descriptions (:func:`namespace_descriptions`); written by rename, so concurrent exports
    of one namespace do not tear them."""
    from minari.namespace import NAMESPACE_METADATA_FILENAME

    for namespace, description in namespace_descriptions(env_id).items():
        dst = root / namespace / NAMESPACE_METADATA_FILENAME
        text = json.dumps({"description": description}, sort_keys=True)
        if dst.is_file() and dst.read_text() == text:
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        tmp = dst.with_name(f".{dst.name}.{os.getpid()}.tmp")
        tmp.write_text(text)
        os.replace(tmp, dst)


def load(dataset_id: str, root: str | os.PathLike):
    """``minari.load_dataset(dataset_id)`` from the Minari root ``root`` (not ``~/.minari``)."""
    minari = _require_minari()
    with _datasets_root(Path(root).resolve()):
        try:
            return minari.load_dataset(dataset_id)
        except FileNotFoundError:
            raise FileNotFoundError(f"no Minari dataset {dataset_id} under {root}") from None


def to_dataset(mds):
    """A :class:`peda.datasets.Dataset` from an exported Minari dataset (the inverse of
    :func:`export`: the same arrays, dtypes and metadata; the content hash is checked)."""
    from peda.datasets import Dataset, DatasetError, check_content_hash_version, content_hash

    meta = mds.storage.metadata
    if "peda_meta" not in meta or "content_hash" not in meta:
        raise DatasetError(f"Minari dataset {mds.id} was not exported by peda (no peda_meta "
                           f"or content_hash in its metadata)")
    # Before any array is read: a hash of another definition cannot be compared.
    version = check_content_hash_version(Path(mds.storage.data_path) / "metadata.json", meta)
    episodes = list(mds.iterate_episodes())
    extra = list(mds.storage.get_episode_metadata(mds.episode_indices))
    lengths = np.array([len(e) for e in episodes], np.int64)
    ds = Dataset(
        env_id=mds.env_spec.id,
        observations=np.concatenate([e.observations[:-1] for e in episodes]).astype(np.float32),
        actions=np.concatenate([e.actions for e in episodes]).astype(np.float32),
        raw_rewards=np.concatenate([e.rewards for e in episodes]).astype(np.float64),
        terminals=np.concatenate([e.terminations for e in episodes]).astype(np.bool_),
        timeouts=np.concatenate([e.truncations for e in episodes]).astype(np.bool_),
        preferences=np.stack([m["preference"] for m in extra]).astype(np.float64),
        returns=np.stack([m["return"] for m in extra]).astype(np.float64),
        lengths=lengths,
        starts=np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64),
        policy_ids=np.array([m["policy_id"] for m in extra], np.int64),
        reset_seeds=np.array([m["seed"] for m in extra], np.int64),
        final_observations=np.stack([e.observations[-1] for e in episodes]).astype(np.float32),
        meta=dict(meta["peda_meta"]),
    )
    ds.validate(f"Minari dataset {mds.id}")
    if content_hash(ds, version=version) != meta["content_hash"]:
        raise DatasetError(f"Minari dataset {mds.id}: its arrays and identity do not hash to "
                           f"the recorded "
                           f"content_hash (changed after export)")
    return ds


# --- CLI -----------------------------------------------------------------------------------
def add_cli(sub) -> None:
    p = sub.add_parser("export-minari", help="write a D4MORL dataset as a Minari dataset",
                       description="Write a dataset file as the Minari dataset "
                                   "d4morl-peda/ENV/QUALITY-DIST-Ntraj-v0 (N trajectories; "
                                   "HDF5 storage) under a Minari "
                                   "root; load it with MINARI_DATASETS_PATH=ROOT and "
                                   "minari.load_dataset(ID) (docs/datasets.md).")
    p.add_argument("--dataset", required=True, help="dataset .h5, e.g. data/d4morl/ENV/NAME.h5")
    p.add_argument("--out", required=True, metavar="ROOT",
                   help="Minari root (what MINARI_DATASETS_PATH names), e.g. data/minari")
    p.add_argument("--id", default=None, dest="dataset_id",
                   help="Minari id (default: d4morl-peda/ENV/QUALITY-DIST[-VARIANT]-Ntraj-v0 "
                        "from the dataset's metadata)")
    p.set_defaults(func=_export_cmd)


def _export_cmd(args) -> int:
    import peda.datasets as datasets
    from peda.errors import CLIError

    if args.dataset_id is not None:
        check_minari_id(args.dataset_id)
    try:
        _require_minari()
    except ImportError as e:
        raise CLIError(str(e)) from None

    path = export(datasets.load(args.dataset), args.out, args.dataset_id)
    print(path)
    return 0
