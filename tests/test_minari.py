"""The Minari export (``peda export-minari``, src/peda/minari_export.py) and the loader for
users' own code (``peda.load_d4morl``, src/peda/loader.py); docs/datasets.md, "Using the
datasets in your own code"."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

from peda.datasets import ALL_FIELDS, Dataset, DatasetError, content_hash

REPO = Path(__file__).resolve().parents[1]
ENV = "MO-Swimmer-v2"
MINARI_ID = f"d4morl-peda/{ENV}/expert-uniform-3traj-v0"    # toy_dataset()
NO_MINARI = "minari is an optional dependency (pip install 'd4morl-peda[minari]')"


@pytest.fixture(scope="module")
def minari():
    return pytest.importorskip("minari", reason=NO_MINARI)


def toy_dataset() -> Dataset:
    """Three short trajectories of Swimmer's shapes: one terminated, two cut by a timeout,
    a reset seed above 2**62 (Minari's episode ``seed`` must keep all 63 bits)."""
    from peda.envs import get_task

    task = get_task(ENV)
    rng = np.random.default_rng(0)
    lengths = np.array([5, 7, 4], np.int64)
    n, N = len(lengths), int(lengths.sum())
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    ends = starts + lengths - 1
    rewards = rng.normal(size=(N, task.n_obj))
    terminals = np.zeros(N, bool)
    terminals[ends[0]] = True
    timeouts = np.zeros(N, bool)
    timeouts[ends[1:]] = True
    ds = Dataset(ENV, rng.normal(size=(N, task.obs_dim)).astype(np.float32),
                 rng.uniform(-1, 1, (N, 2)).astype(np.float32), rewards, terminals, timeouts,
                 rng.dirichlet(np.ones(task.n_obj), n), np.add.reduceat(rewards, starts, axis=0),
                 lengths, starts, np.array([0, 2, 1], np.int64),
                 np.array([11, 2**62 + 5, 7], np.int64),
                 rng.normal(size=(n, task.obs_dim)).astype(np.float32),
                 {"name": f"{ENV}_3_expert_uniform", "quality": "expert", "dist": "uniform",
                  "variant": None, "seed": 0, "config": {"batch_size": 3}})
    ds.meta["content_hash"] = content_hash(ds)
    return ds


@pytest.fixture()
def exported(minari, tmp_path, monkeypatch):
    from peda import minari_export

    # Anything Minari wrote outside the root it was given would land in this empty HOME.
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    monkeypatch.delenv("MINARI_DATASETS_PATH", raising=False)
    ds = toy_dataset()
    path = minari_export.export(ds, tmp_path / "minari")
    return ds, tmp_path / "minari", path


def test_minari_id_names_quality_dist_variant_and_count():
    from peda.minari_export import minari_id

    assert minari_id("MO-Hopper-v2", "expert", "uniform", 200) == \
        "d4morl-peda/MO-Hopper-v2/expert-uniform-200traj-v0"
    # a 50,000-trajectory export does not collide with a 200-trajectory one
    assert minari_id("MO-Hopper-v2", "expert", "uniform", 50000) == \
        "d4morl-peda/MO-Hopper-v2/expert-uniform-50000traj-v0"
    assert minari_id("MO-Hopper-v2", "amateur", "wide", 10, "shattered") == \
        "d4morl-peda/MO-Hopper-v2/amateur-wide-shattered-10traj-v0"
    with pytest.raises(ValueError, match="unknown quality 'pro'"):
        minari_id("MO-Hopper-v2", "pro", "uniform", 200)
    with pytest.raises(ValueError, match="n_traj must be a positive integer, got 0"):
        minari_id("MO-Hopper-v2", "expert", "uniform", 0)


def test_round_trip_gives_the_same_arrays_and_metadata(exported):
    from peda import minari_export
    from peda.envs import get_task

    ds, root, path = exported
    assert path == root / MINARI_ID and (path / "data" / "main_data.hdf5").is_file()
    # nothing under ~/.minari, MINARI_DATASETS_PATH left as it was, no temporary root left
    assert not (root.parent / "home").exists()
    assert "MINARI_DATASETS_PATH" not in os.environ
    assert sorted(p.name for p in root.iterdir()) == ["d4morl-peda"]

    mds = minari_export.load(MINARI_ID, root)
    assert (mds.total_episodes, mds.total_steps) == (ds.n_traj, ds.n_steps)
    ep = mds[1]
    sl = ds.slice(1)
    assert ep.rewards.shape == (7, 2) and np.array_equal(ep.rewards, ds.raw_rewards[sl])
    assert ep.observations.shape == (8, ds.obs_dim)
    assert np.array_equal(ep.observations[-1], ds.final_observations[1])
    assert not ep.terminations.any() and ep.truncations[-1] and ep.truncations.sum() == 1
    assert mds[0].terminations[-1] and not mds[0].truncations.any()
    extra = list(mds.storage.get_episode_metadata([0, 1, 2]))
    assert [m["seed"] for m in extra] == [11, 2**62 + 5, 7]
    assert np.array_equal(np.stack([m["preference"] for m in extra]), ds.preferences)

    meta = mds.storage.metadata
    task = get_task(ENV)
    from minari.serialization import deserialize_space

    reward_space = deserialize_space(meta["reward_space"])
    assert reward_space.shape == (task.n_obj,)
    assert meta["objective_names"] == list(task.objective_names) and meta["n_obj"] == 2
    assert meta["max_episode_steps"] == 500
    assert meta["content_hash"] == ds.meta["content_hash"]
    assert meta["peda_version"] == __import__("peda").__version__
    assert meta["peda_meta"] == ds.meta

    back = minari_export.to_dataset(mds)
    assert back.env_id == ds.env_id and back.meta == ds.meta
    for name in ALL_FIELDS:
        a, b = getattr(back, name), getattr(ds, name)
        assert a.dtype == b.dtype and np.array_equal(a, b), name
    assert content_hash(back) == ds.meta["content_hash"]


def test_the_export_names_its_package_card_and_namespaces(exported):
    """Ready to share: requirements that name this package (and mujoco), a card that says
    the data is a regeneration and how to cite it, namespace descriptions."""
    import gymnasium
    import mujoco

    from peda import minari_export
    from peda.version import DISTRIBUTION, __version__

    ds, root, path = exported
    meta = minari_export.load(MINARI_ID, root).storage.metadata
    assert meta["requirements"] == [f"{DISTRIBUTION}=={__version__}",
                                    f"mujoco=={mujoco.__version__}",
                                    f"gymnasium=={gymnasium.__version__}"]
    card = meta["description"]
    for words in [f"{ENV}_3_expert_uniform", "3 trajectories", "not the files the D4MORL "
                  "authors released", "own behaviour ensemble", "Licence: MIT",
                  "arXiv:2305.00567", "speed, energy"]:
        assert words in card, words
    # the toy data names no ensemble that exists: no share is claimed
    assert meta["behavior_share_of_paper_B"] is None and "REPORT.md" in card
    cff = yaml.safe_load((REPO / "CITATION.cff").read_text())["preferred-citation"]
    assert cff["title"] in minari_export.CITATION and str(cff["year"]) in minari_export.CITATION
    assert (REPO / "LICENSE").read_text().startswith(f"{minari_export.LICENSE} License")
    for ns in ("d4morl-peda", f"d4morl-peda/{ENV}"):
        desc = json.loads((root / ns / "namespace_metadata.json").read_text())["description"]
        assert desc == minari_export.namespace_descriptions(ENV)[ns]
    assert "not the datasets the paper's authors released" in \
        minari_export.namespace_descriptions(ENV)["d4morl-peda"]


def test_recover_environment_without_the_package_names_it(exported):
    # A fresh process in which the package is not installed: Minari's requirement check
    # names the distribution and the pip line before the entry point's import fails.
    _, root, _ = exported
    code = (
        "import importlib.metadata as md, sys, warnings, minari\n"
        "sys.modules['peda'] = None\n"          # the import fails as if not installed
        "real = md.version\n"
        "def version(name):\n"
        "    if name == 'd4morl-peda':\n"
        "        raise md.PackageNotFoundError(name)\n"
        "    return real(name)\n"
        "md.version = version\n"
        f"d = minari.load_dataset({MINARI_ID!r})\n"
        "with warnings.catch_warnings(record=True) as w:\n"
        "    warnings.simplefilter('always')\n"
        "    try:\n"
        "        d.recover_environment()\n"
        "    except ModuleNotFoundError as e:\n"
        "        print('error:', e)\n"
        "print('\\n'.join(str(x.message) for x in w))\n")
    env = {**os.environ, "MINARI_DATASETS_PATH": str(root), "OMP_NUM_THREADS": "1",
           "PYTHONPATH": str(REPO / "src")}
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    from peda.version import __version__

    assert "error: No module named 'peda" in p.stdout, p.stdout
    assert (f'Package d4morl-peda is not installed. Install it with `pip install '
            f'"d4morl-peda=={__version__}"`') in p.stdout, p.stdout


@pytest.mark.parametrize("version", [3, 0, "1"])
def test_an_export_of_an_unknown_content_hash_version_is_refused_in_one_line(exported, version):
    """The export records the hash definition it was made with; ``to_dataset`` refuses
    another one before comparing hashes, naming the export's metadata file and the version;
    an export that records none is refused too."""
    from peda import minari_export
    from peda.datasets import CONTENT_HASH_VERSION

    ds, root, path = exported
    meta_file = path / "data" / "metadata.json"
    meta = json.loads(meta_file.read_text())
    assert meta["content_hash_version"] == CONTENT_HASH_VERSION == 2
    meta["content_hash_version"] = version
    meta_file.write_text(json.dumps(meta))
    with pytest.raises(DatasetError) as e:
        minari_export.to_dataset(minari_export.load(MINARI_ID, root))
    assert str(e.value) == (f"{meta_file}: content hash format version {version!r} is not one "
                            f"this peda knows (it reads versions 1, 2); re-create the file with "
                            f"this peda, or read it with the peda that wrote it")
    del meta["content_hash_version"]
    meta_file.write_text(json.dumps(meta))
    with pytest.raises(DatasetError, match=f"{meta_file}: no content_hash_version"):
        minari_export.to_dataset(minari_export.load(MINARI_ID, root))


def test_the_same_export_a_second_later_has_the_same_bytes(exported, tmp_path):
    """No time inside the files Minari and the export write: the same dataset exported
    again a second later gives the same bytes, file for file."""
    import time

    from peda import minari_export

    ds, _, path = exported

    def files(d: Path) -> dict:
        return {str(f.relative_to(d)): f.read_bytes() for f in sorted(d.rglob("*"))
                if f.is_file()}

    first = files(path)
    assert "data/main_data.hdf5" in first
    time.sleep(1.1)  # a timestamp with one-second resolution would now differ
    assert files(minari_export.export(ds, tmp_path / "again")) == first


def test_minari_load_dataset_and_recover_environment_in_a_fresh_process(exported):
    # What a user runs: only minari imported; the env spec's entry point brings our class.
    _, root, _ = exported
    code = (
        "import sys, minari\n"
        f"d = minari.load_dataset({MINARI_ID!r})\n"
        "assert 'peda' not in sys.modules\n"
        "env = d.recover_environment()\n"
        "obs, _ = env.reset(seed=0)\n"
        "_, reward, *_ = env.step(env.action_space.sample())\n"
        "print(env.spec.id, type(env.unwrapped).__name__, env.spec.max_episode_steps, "
        "reward.shape, d.total_episodes)\n")
    env = {**os.environ, "MINARI_DATASETS_PATH": str(root), "OMP_NUM_THREADS": "1",
           "PYTHONPATH": str(REPO / "src")}
    p = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=300)
    assert p.returncode == 0, p.stderr[-2000:]
    assert p.stdout.split() == [ENV, "MOMujocoEnv", "500", "(2,)", "3"]


def test_export_refuses_an_existing_dataset_and_changed_arrays(exported):
    from peda import minari_export

    ds, root, path = exported
    before = (path / "data" / "main_data.hdf5").read_bytes()
    with pytest.raises(ValueError, match=f"Minari dataset {MINARI_ID} already exists"):
        minari_export.export(ds, root)
    assert (path / "data" / "main_data.hdf5").read_bytes() == before
    changed = toy_dataset()
    changed.actions[0, 0] = 0.5
    with pytest.raises(DatasetError, match="changed after loading"):
        minari_export.export(changed, root, "d4morl-peda/MO-Swimmer-v2/other-v0")
    assert not (root / "d4morl-peda/MO-Swimmer-v2/other-v0").exists()
    assert sorted(p.name for p in root.iterdir()) == ["d4morl-peda"]


def test_export_minari_command(minari, tmp_path, capsys):
    from peda import datasets
    from peda.cli import main

    src = datasets.save(toy_dataset(), tmp_path / f"{ENV}_3_expert_uniform.h5")
    root = tmp_path / "minari"
    assert main(["export-minari", "--dataset", str(src), "--out", str(root)]) == 0
    assert capsys.readouterr().out.strip() == str(root / MINARI_ID)
    meta = json.loads((root / MINARI_ID / "data" / "metadata.json").read_text())
    assert meta["content_hash"] == datasets.load(src).meta["content_hash"]
    assert main(["export-minari", "--dataset", str(tmp_path / "missing.h5"), "--out",
                 str(root)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "dataset file not found" in err and "missing.h5" in err


def test_export_minari_short_form_resolves_the_configured_dataset():
    from peda.workflow.commands import short_call

    call = short_call(["export-minari", "--config", str(REPO / "config/smoke.yaml"), "--dataset",
                       f"{ENV}_10_expert_uniform_shattered"])
    assert call == ("export-minari", {
        "dataset": f"data/d4morl/{ENV}/{ENV}_10_expert_uniform_shattered.h5",
        "out": "data/minari"})


# --- peda.load_d4morl ---------------------------------------------------------------------
def tiny_workflow_config(tmp: Path) -> Path:
    """The default config at 2 trajectories of Swimmer, reading the shipped ensembles."""
    cfg = yaml.safe_load((REPO / "config/config.yaml").read_text())
    cfg["envs"] = [ENV]
    cfg["datasets"]["n_traj"] = 2
    cfg["behavior"]["dir"] = str(REPO / "data/behavior")
    path = tmp / "tiny.yaml"
    path.write_text(yaml.safe_dump(cfg, sort_keys=False))
    return path


TINY = f"{ENV}_2_expert_uniform"


@pytest.fixture(scope="module")
def workflow_run(tmp_path_factory):
    """``(tmp, config, dataset)``: the workflow's collect job of 2 Swimmer trajectories, as
    Snakemake and DVC run it (``peda collect --config C --dataset NAME``), in ``tmp/workflow``."""
    from peda import datasets
    from peda.cli import main

    tmp = tmp_path_factory.mktemp("loader")
    config = tiny_workflow_config(tmp)
    (tmp / "workflow").mkdir()
    cwd = os.getcwd()
    os.chdir(tmp / "workflow")
    try:
        assert main(["collect", "--config", str(config), "--dataset", TINY]) == 0
    finally:
        os.chdir(cwd)
    return tmp, config, datasets.load(tmp / "workflow" / f"data/d4morl/{ENV}/{TINY}.h5")


def test_loader_collects_the_workflows_file(workflow_run):
    import gymnasium

    import peda

    tmp, config, workflow_file = workflow_run
    ds, env_id = peda.load_d4morl(ENV, "expert", "uniform", n_traj=2, workdir=tmp / "mine",
                                  config=config)
    assert (tmp / "mine" / f"data/d4morl/{ENV}/{TINY}.h5").is_file()
    assert ds.meta["content_hash"] == workflow_file.meta["content_hash"]
    assert content_hash(ds) == content_hash(workflow_file)
    assert (ds.n_traj, ds.meta["quality"], ds.meta["dist"]) == (2, "expert", "uniform")
    assert env_id == ENV and gymnasium.make(env_id).unwrapped.reward_space.shape == (2,)
    # a second call reads the file it made
    again, _ = peda.load_d4morl(ENV, n_traj=2, workdir=tmp / "mine", config=config)
    assert again.meta == ds.meta


def test_loader_without_a_config_uses_the_default_one_and_the_shipped_ensembles(
        workflow_run, tmp_path):
    # A directory of one's own, no config there: the default config (in a wheel: its copy)
    # gives the workflow's arrays.
    import peda

    _, _, workflow_file = workflow_run
    ds, _ = peda.load_d4morl(ENV, n_traj=2, workdir=tmp_path)
    assert (tmp_path / f"data/d4morl/{ENV}/{TINY}.h5").is_file()
    assert ds.meta["content_hash"] == workflow_file.meta["content_hash"]
    assert ds.meta["config"]["behavior_dir"] == str(REPO / "data/behavior")
    # the ensemble it names is the shipped one: the card's share is data/behavior/REPORT.md's
    from peda.behavior.report import ensemble_summary
    from peda.minari_export import behavior_share

    assert behavior_share(ds) == ensemble_summary(ENV, REPO / "data/behavior")["share_of_paper_B"]


def test_export_minari_job_round_trips_a_collected_dataset(minari, workflow_run, monkeypatch,
                                                           capsys):
    # The target's job (`peda export-minari --config C --dataset NAME`) on real data.
    from peda import minari_export
    from peda.cli import main

    tmp, config, workflow_file = workflow_run
    monkeypatch.chdir(tmp / "workflow")
    assert main(["export-minari", "--config", str(config), "--dataset", TINY]) == 0
    tiny_id = f"d4morl-peda/{ENV}/expert-uniform-2traj-v0"
    assert capsys.readouterr().out.strip() == f"data/minari/{tiny_id}"
    mds = minari_export.load(tiny_id, "data/minari")
    # the data was collected with the shipped ensemble: the card says how good it is
    share = mds.storage.metadata["behavior_share_of_paper_B"]
    assert share == pytest.approx(minari_export.behavior_share(workflow_file)) and 0.5 < share < 1
    assert f"{100 * share:.0f} % of the paper's expert behaviour-policy B" in mds.storage.metadata[
        "description"]
    back = minari_export.to_dataset(mds)
    assert back.meta == workflow_file.meta
    for name in ALL_FIELDS:
        assert np.array_equal(getattr(back, name), getattr(workflow_file, name)), name


def test_minari_target_exports_every_configured_dataset(tmp_path):
    from peda.workflow.plan import Plan
    from tests.test_workflow import make_workspace, scheduled, shell_commands, smk

    ws = make_workspace(tmp_path / "ws")
    plan = Plan.from_file(ws / "config/smoke.yaml", ws)
    jobs = scheduled(ws, "minari")
    assert jobs["export_minari"] == len(plan.all_datasets()) == 8, jobs
    shell = shell_commands(smk(ws, "-n", "-p", "minari"))
    assert (f"peda export-minari --config config/smoke.yaml --dataset "
            f"{ENV}_10_amateur_uniform_shattered") in shell
    assert "export_minari" not in scheduled(ws)        # not part of `all`


@pytest.mark.parametrize("kwargs, message", [
    ({"env_id": "MO-Foo-v0"}, "unknown environment 'MO-Foo-v0'; expected one of MO-Ant-v2"),
    ({"env_id": ENV, "quality": "pro"}, "unknown quality 'pro'; expected one of expert, amateur"),
    ({"env_id": ENV, "dist": "flat"},
     "unknown preference distribution 'flat'; expected one of uniform, wide, narrow"),
    ({"env_id": ENV, "n_traj": 0}, "n_traj must be a positive integer, got 0"),
])
def test_loader_bad_input_is_a_one_line_error(tmp_path, kwargs, message):
    import peda

    with pytest.raises(ValueError) as e:
        peda.load_d4morl(**kwargs, workdir=tmp_path)
    assert message in str(e.value) and "\n" not in str(e.value)
    assert not any(tmp_path.iterdir())     # nothing collected, nothing written


def test_import_peda_stays_light():
    code = ("import sys, peda\n"
            "heavy = [m for m in ('minari', 'h5py', 'torch', 'mujoco', 'peda.datasets') "
            "if m in sys.modules]\n"
            "assert not heavy, heavy\n"
            "from peda.loader import load_d4morl\n"
            "assert peda.load_d4morl is load_d4morl\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(REPO / "src")}, timeout=120)
    assert p.returncode == 0, p.stderr[-2000:]
