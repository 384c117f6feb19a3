"""Behaviour ensembles: the shipped files, the closest-policy rule, acting, training."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import numpy as np
import pytest

from peda.behavior.ensemble import Ensemble, EnsembleError, load_ensemble, pareto_thin
from peda.envs import ENV_IDS, BatchedEnv
from peda.metrics import hypervolume

ROOT = Path(__file__).resolve().parents[1] / "data" / "behavior"
REPO = Path(__file__).resolve().parents[1]


def set_extra_runs(monkeypatch, env_id: str, runs: dict) -> None:
    """Give ``env_id`` these extra behaviour-training runs for one test (its registration's
    ``behavior_runs``)."""
    import dataclasses

    from peda.envs import registry

    monkeypatch.setitem(registry.ENVS, env_id,
                        dataclasses.replace(registry.ENVS[env_id], behavior_runs=runs))


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_shipped_ensemble_loads_and_is_documented(env_id):
    ens = load_ensemble(env_id, root=ROOT)
    assert ens.n_policies >= 2
    meta = ens.meta
    assert meta["env_id"] == env_id
    assert len(meta["policies"]) == ens.n_policies
    for rec, g, s in zip(meta["policies"], ens.G, ens.G_std):
        assert set(rec) >= {"weight", "G", "G_std", "train_steps"}
        np.testing.assert_allclose(rec["G"], g)
        np.testing.assert_allclose(rec["G_std"], s)
        assert abs(sum(rec["weight"]) - 1) < 1e-9
    for key in ("total_env_steps", "training_wall_s", "config", "provenance"):
        assert key in meta, key
    # the shipped members are mutually non-dominated
    from peda.metrics import pareto_mask

    assert pareto_mask(ens.G).all()
    assert (ROOT / env_id / "policies.npz").stat().st_size < 6_000_000


@pytest.mark.parametrize("env_id", ENV_IDS)
def test_shipped_policies_reproduce_their_recorded_returns(env_id):
    """Replay evaluation episode 0 of a few shipped policies, in a different batch.

    ``G_episodes[:, e]`` was measured with reset seed ``eval_seed + e``; acting is row-
    independent and MuJoCo deterministic, so the replay must match to rounding. A stale or
    mismatched artifact (weights, normalisation, model or reward changed) fails.
    """
    ens = load_ensemble(env_id, root=ROOT)
    assert ens.G_episodes is not None
    np.testing.assert_allclose(ens.G_episodes.mean(axis=1), ens.G, rtol=1e-12, atol=1e-9)
    ids = np.unique(np.linspace(0, ens.n_policies - 1, 3).round().astype(int))
    env = BatchedEnv(env_id, len(ids))
    obs = env.reset(np.full(len(ids), ens.meta["eval_seed"]))
    ret = np.zeros((len(ids), ens.n_obj))
    while not env.done.all():
        obs, r, *_ = env.step(ens.act(obs, ids))
        ret += r
    np.testing.assert_allclose(ret, ens.G_episodes[ids, 0], rtol=1e-9, atol=1e-6)
    # and within the recorded spread of the 5-episode mean (|x - mean| <= 2 std for 5 samples)
    assert (np.abs(ret - ens.G[ids]) <= 2 * ens.G_std[ids] + 1e-6).all()


def _hand_ensemble(G):
    G = np.asarray(G, float)
    P = len(G)
    layers = [(np.zeros((P, 1, 2), np.float32), np.zeros((P, 1), np.float32))]
    return Ensemble("MO-Swimmer-v2", layers, np.zeros((P, 2)), np.ones((P, 2)), G, np.zeros_like(G))


def test_select_closest_policy_rule():
    # w_hat = G / sum(G): (0.9, 0.1), (0.5, 0.5), (0.2, 0.8)
    ens = _hand_ensemble([[90, 10], [50, 50], [40, 160]])
    np.testing.assert_allclose(ens.w_hat, [[0.9, 0.1], [0.5, 0.5], [0.2, 0.8]])
    prefs = [[1, 0], [0.71, 0.29], [0.69, 0.31], [0.5, 0.5], [0.34, 0.66], [0, 1]]
    assert ens.select(prefs).tolist() == [0, 0, 1, 1, 2, 2]
    lo, hi = ens.region
    np.testing.assert_allclose(lo, [0.2, 0.1])
    np.testing.assert_allclose(hi, [0.9, 0.8])
    # the rule uses the share of the return, not its size
    big = _hand_ensemble([[900, 100], [10, 10]])
    assert big.select([[0.55, 0.45]]).tolist() == [1]
    with pytest.raises(ValueError, match="objectives"):
        ens.select([[0.2, 0.3, 0.5]])


def test_pareto_thin_keeps_extremes_and_spreads():
    t = np.linspace(0, 1, 200)
    G = np.stack([t, 1 - t**2], axis=1)
    keep = pareto_thin(G, 11)
    assert len(keep) == 11 and 0 in keep and 199 in keep
    gaps = np.diff(np.sort(t[keep]))
    assert gaps.max() < 3 * gaps.min() + 0.05
    assert len(pareto_thin(G[:5], 11)) == 5


def test_missing_and_corrupt_ensemble_files(tmp_path, tiny_behavior_root):
    root = tiny_behavior_root("MO-Swimmer-v2", 3)
    d = root / "MO-Swimmer-v2"
    load_ensemble("MO-Swimmer-v2", root=root)
    with pytest.raises(EnsembleError, match=r"missing: .*MO-Hopper-v2.*ensemble.json"):
        load_ensemble("MO-Hopper-v2", root=root)
    npz = d / "policies.npz"
    data = npz.read_bytes()
    npz.write_bytes(data[: len(data) // 2])
    with pytest.raises(EnsembleError, match=r"corrupt ensemble file .*policies.npz"):
        load_ensemble("MO-Swimmer-v2", root=root)
    npz.write_bytes(data)
    (d / "ensemble.json").write_text("{not json")
    with pytest.raises(EnsembleError, match=r"corrupt ensemble file .*ensemble.json"):
        load_ensemble("MO-Swimmer-v2", root=root)


def test_ensemble_for_another_env_is_refused(tiny_behavior_root, tmp_path):
    root = tiny_behavior_root("MO-Swimmer-v2", 2)
    (root / "MO-Swimmer-v2").rename(root / "MO-Hopper-v2")
    with pytest.raises(EnsembleError, match="is for 'MO-Swimmer-v2', not 'MO-Hopper-v2'"):
        load_ensemble("MO-Hopper-v2", root=root)


def test_tiny_training_run_end_to_end(tmp_path, monkeypatch):
    """Seconds of PPO: archive, checkpoints, resume, ensemble, and exact numpy acting."""
    import tempfile

    from peda.behavior.train import (BehaviorConfig, BehaviorTrainer, ensemble_from_arrays,
                                     pack_work_dir, policy_arrays)

    scratch = tmp_path / "tmpdir"       # where SB3's default logger would make its folders
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    monkeypatch.delenv("SB3_LOGDIR", raising=False)

    cfg = BehaviorConfig.for_env("MO-Swimmer-v2", steps_per_weight=512, round_steps=256,
                                 snapshot_every=256, n_envs=2, n_steps=64, batch_size=64,
                                 n_epochs=1, eval_episodes=2, weights=[[1.0, 0.0], [0.0, 1.0]])
    log = []
    trainer = BehaviorTrainer(cfg, tmp_path / "work", tmp_path / "out", log=log.append)
    trainer.train(progress=False)
    state = json.loads((tmp_path / "work" / "MO-Swimmer-v2" / "state.json").read_text())
    assert [w["steps"] for w in state["weights"].values()] == [512, 512]
    assert len(state["archive"]) == 4
    assert state["weights"]["1"]["parent"] == 0  # warm start from the trained neighbour
    ens = load_ensemble("MO-Swimmer-v2", root=tmp_path / "out")
    assert 1 <= ens.n_policies <= 4
    assert ens.meta["total_env_steps"] == 1024

    # Resume with a larger budget continues from the checkpoints, not from scratch; a denser
    # archive (snapshot_every) is an allowed change.
    cfg2 = dataclasses.replace(cfg, steps_per_weight=768, snapshot_every=128)
    trainer2 = BehaviorTrainer(cfg2, tmp_path / "work", tmp_path / "out", log=log.append)
    trainer2.train(progress=False)
    assert [w["steps"] for w in trainer2.state["weights"].values()] == [768, 768]
    assert len(trainer2.state["archive"]) == 8
    assert any("512 -> 768" in line for line in log)
    assert list(scratch.glob("SB3-*")) == []    # no empty SB3-<timestamp> folders left behind

    # A changed PPO setting cannot silently reuse the work directory.
    cfg3 = dataclasses.replace(cfg, gamma=0.9)
    with pytest.raises(ValueError, match="another config"):
        BehaviorTrainer(cfg3, tmp_path / "work", tmp_path / "out")

    # The work directory as one archive: packed twice, the same bytes; where the directory
    # is absent, a trainer unpacks it and resumes from the same state.
    archive = pack_work_dir(tmp_path / "work")
    assert archive == tmp_path / "work.tar.gz"
    packed = archive.read_bytes()
    assert pack_work_dir(tmp_path / "work").read_bytes() == packed
    (tmp_path / "work").rename(tmp_path / "trained")
    trainer4 = BehaviorTrainer(cfg2, tmp_path / "work", tmp_path / "out", log=log.append)
    assert trainer4.state == trainer2.state
    assert sorted(p.relative_to(tmp_path / "work") for p in (tmp_path / "work").rglob("*")) == \
        sorted(p.relative_to(tmp_path / "trained") for p in (tmp_path / "trained").rglob("*"))
    assert pack_work_dir(tmp_path / "work").read_bytes() == packed
    assert [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")] == []

    # numpy acting == SB3's deterministic action of the same checkpoint
    model, venv = trainer2._make_model(0)
    trainer2._load_ckpt(trainer2._ckpt_path(0), model, venv, with_optimizer=False)
    single = ensemble_from_arrays("MO-Swimmer-v2", [policy_arrays(model, venv)])
    obs = np.random.default_rng(0).normal(size=(16, 8)) * 3
    sb3, _ = model.predict(venv.normalize_obs(obs), deterministic=True)
    np.testing.assert_allclose(single.act(obs, np.zeros(16, int)), sb3, atol=1e-5)


def test_the_shipped_work_state_resumes_at_the_envs_settings(tmp_path):
    """data/behavior_train.tar.gz is the training state of the shipped ensembles: unpacked,
    each environment's main run and extra runs resume at its own settings
    (peda.behavior.settings), every stored config key a behaviour setting."""
    import shutil

    from peda.behavior.settings import extra_runs
    from peda.behavior.train import BehaviorConfig, BehaviorTrainer, main_trainer, work_archive

    shipped = REPO / "data" / "behavior_train.tar.gz"
    assert work_archive(REPO / "data" / "behavior_train") == shipped
    shutil.copy(shipped, tmp_path / "work.tar.gz")
    work, out = tmp_path / "work", tmp_path / "out"
    fields = {f.name for f in dataclasses.fields(BehaviorConfig)} - {"env_id"}
    for env in ENV_IDS:
        trainer = main_trainer(env, work, out, log=lambda m: None)
        assert trainer.state["archive"], env
        assert set(trainer.state["config"]) - {"env_id"} == fields, env
        BehaviorTrainer(BehaviorConfig.for_env(env), work, out, log=lambda m: None)
        for run in extra_runs(env):
            BehaviorTrainer(BehaviorConfig.for_env(env, run=run), work, out, run=run,
                            log=lambda m: None)
    assert not out.exists()          # nothing built, nothing trained


def test_a_work_archive_is_unpacked_only_where_the_directory_is_absent(tmp_path):
    from peda.behavior.train import unpack_work_dir

    (tmp_path / "work.tar.gz").write_bytes(b"not a tar archive")
    with pytest.raises(ValueError, match=r"work\.tar\.gz: not a readable behaviour work archive"):
        unpack_work_dir(tmp_path / "work")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["work.tar.gz"]
    (tmp_path / "work").mkdir()          # an existing directory is the state itself
    assert unpack_work_dir(tmp_path / "work") == tmp_path / "work"
    assert list((tmp_path / "work").iterdir()) == []


def test_cross_env_warm_start_picks_best_source_policy(tmp_path, monkeypatch):
    """init_from: every weight starts from the source policy with the best ``w . G`` here."""
    from peda.behavior import train as tr

    tiny = dict(steps_per_weight=128, round_steps=128, snapshot_every=128, n_envs=2, n_steps=64,
                batch_size=64, n_epochs=1, eval_episodes=1)
    src = tr.BehaviorConfig.for_env("MO-Hopper-v2", weights=[[1.0, 0.0], [0.0, 1.0]], **tiny)
    tr.BehaviorTrainer(src, tmp_path / "work", tmp_path / "out", log=lambda m: None).train(False)

    cfg = tr.BehaviorConfig.for_env("MO-Hopper-v3", weights=[[1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
                                    **tiny)
    assert cfg.init_from == "MO-Hopper-v2"
    # Hand-made G of the two source policies on the 3-objective env: w00 is fast and
    # wasteful, w01 is frugal, so the speed weight takes w00 and the energy weight w01.
    monkeypatch.setattr(tr, "evaluate_policies",
                        lambda ens, episodes: (np.array([[900.0, 50, 10], [10.0, 50, 900]]), None))
    log = []
    trainer = tr.BehaviorTrainer(cfg, tmp_path / "work", tmp_path / "out", log=log.append)
    assert trainer.cross_env_parents() == {0: "MO-Hopper-v2/w00", 1: "MO-Hopper-v2/w01"}
    monkeypatch.undo()
    trainer.train(progress=False)
    assert any("0 -> 128 steps (warm start: MO-Hopper-v2/w01)" in line for line in log)
    state = json.loads((tmp_path / "work" / "MO-Hopper-v3" / "state.json").read_text())
    assert state["cross_env_parents"] == {"0": "MO-Hopper-v2/w00", "1": "MO-Hopper-v2/w01"}
    assert [w["steps"] for w in state["weights"].values()] == [128, 128]


def test_cross_env_warm_start_without_source_names_it(tmp_path):
    from peda.behavior.train import BehaviorConfig, BehaviorTrainer

    cfg = BehaviorConfig.for_env("MO-Hopper-v3", steps_per_weight=64)
    trainer = BehaviorTrainer(cfg, tmp_path / "work", tmp_path / "out")
    with pytest.raises(FileNotFoundError, match=r"MO-Hopper-v2.*state.json; train MO-Hopper-v2"):
        trainer.train(progress=False)


def test_report_marks_targets_and_draws_the_training_curve(tiny_behavior_root, tmp_path):
    from peda.anchors import paper_hypervolume
    from peda.behavior.report import target_share, training_curve, write_report

    root = tiny_behavior_root("MO-Swimmer-v2", 3)
    ens = load_ensemble("MO-Swimmer-v2", root=root)
    share = hypervolume(ens.G) / paper_hypervolume("MO-Swimmer-v2", "expert", "B")
    assert share < target_share("MO-Swimmer-v2")  # random policies do not swim

    work = tmp_path / "work"
    archive = [{"weight_index": 0, "steps": 100, "G": [10.0, 100.0]},
               {"weight_index": 1, "steps": 100, "G": [50.0, 50.0]},
               {"weight_index": 0, "steps": 200, "G": [5.0, 90.0]},   # dominated: no gain
               {"weight_index": 1, "steps": 300, "G": [60.0, 60.0]}]
    (work / "MO-Swimmer-v2").mkdir(parents=True)
    (work / "MO-Swimmer-v2" / "state.json").write_text(json.dumps({"archive": archive}))
    steps, hv = training_curve("MO-Swimmer-v2", work)
    np.testing.assert_array_equal(steps, [100, 200, 300, 500])
    np.testing.assert_allclose(hv, [1000, 1000 + 40 * 50, 1000 + 40 * 50,
                                    10 * 100 + 50 * 60])
    assert training_curve("MO-Hopper-v2", work) is None

    text = write_report(root, ["MO-Swimmer-v2", "MO-Hopper-v2"], work).read_text()
    row = next(line for line in text.splitlines() if line.startswith("| MO-Swimmer-v2"))
    assert f"{100 * share:.0f}% | 50% (not met)" in row
    assert "- MO-Hopper-v2: behaviour ensemble file missing" in text
    assert (root / "training_curves.png").stat().st_size > 0


def test_per_env_ppo_settings_reach_the_model(tmp_path):
    """Swimmer's Zoo setting (no reward normalisation, 1 env x 2048) is what PPO gets."""
    from peda.behavior.train import BehaviorConfig, BehaviorTrainer

    swim = BehaviorTrainer(BehaviorConfig.for_env("MO-Swimmer-v2"), tmp_path / "w", tmp_path / "o")
    model, venv = swim._make_model(0)
    assert (venv.norm_reward, venv.num_envs, model.n_steps, model.batch_size) == (False, 1, 2048, 64)
    assert model.gamma == 0.9999
    hop = BehaviorTrainer(BehaviorConfig.for_env("MO-Hopper-v2", norm_reward=False, n_envs=2),
                          tmp_path / "w", tmp_path / "o")
    _, venv = hop._make_model(0)
    assert (venv.norm_reward, venv.num_envs) == (False, 2)
    model, venv = BehaviorTrainer(BehaviorConfig.for_env("MO-Hopper-v2", n_envs=2), tmp_path / "w2",
                                  tmp_path / "o")._make_model(0)
    assert venv.norm_reward
    assert float(model.policy.log_std.detach().abs().max()) == 0.0
    cfg = BehaviorConfig.for_env("MO-Hopper-v2", n_envs=2, log_std_init=-1.0, vf_coef=0.8,
                                 n_epochs=3, clip_range=0.1, learning_rate=5e-5)
    model, _ = BehaviorTrainer(cfg, tmp_path / "w3", tmp_path / "o")._make_model(0)
    assert model.policy.log_std.detach().numpy().tolist() == [-1.0] * 3
    assert (model.vf_coef, model.n_epochs, model.clip_range(1.0), model.learning_rate) == (0.8, 3, 0.1, 5e-5)


def test_train_behavior_cli_passes_ppo_settings(monkeypatch, tmp_path):
    """Every PPO flag of ``peda train-behavior`` lands in the trainer's config."""
    import peda.behavior.train as tr
    from peda.cli import main

    seen = {}

    class Recorder:
        def __init__(self, cfg, work_dir, out_dir, log=print, run=None):
            seen.update(cfg=cfg, work=work_dir, run=run)

        def train(self, progress=True, build=True):
            seen.update(progress=progress, build=build)

    monkeypatch.setattr(tr, "BehaviorTrainer", Recorder)
    set_extra_runs(monkeypatch, "MO-Walker2d-v2", {})
    assert main(["train-behavior", "--env", "MO-Walker2d-v2", "--no-progress", "--work-dir",
                 str(tmp_path), "--n-epochs", "20", "--learning-rate", "5e-5", "--clip-range",
                 "0.1", "--ent-coef", "0.001", "--max-grad-norm", "1", "--vf-coef", "0.9",
                 "--log-std-init", "-1", "--weights", "1,0", "0.5,0.5"]) == 0
    cfg = seen["cfg"]
    assert seen["work"] == str(tmp_path) and seen["run"] is None
    assert seen["build"] and not seen["progress"]
    assert (cfg.n_epochs, cfg.learning_rate, cfg.clip_range, cfg.ent_coef, cfg.max_grad_norm,
            cfg.vf_coef, cfg.log_std_init) == (20, 5e-5, 0.1, 0.001, 1.0, 0.9, -1.0)
    assert cfg.weights == [[1.0, 0.0], [0.5, 0.5]]
    # Flags left out keep the environment's own settings.
    assert cfg.start_weight == tr.env_settings("MO-Walker2d-v2")["start_weight"] == [1.0, 0.0]


def test_every_behavior_setting_is_a_train_behavior_flag(monkeypatch, tmp_path):
    """The flags are derived from BehaviorConfig: each field has one, typed like the field."""
    import dataclasses

    import peda.behavior.train as tr
    from peda.behavior.settings import BehaviorConfig
    from peda.cli import main

    seen = {}

    class Recorder:
        def __init__(self, cfg, work_dir, out_dir, log=print, run=None):
            seen["cfg"] = cfg

        def train(self, progress=True, build=True):
            pass

    monkeypatch.setattr(tr, "BehaviorTrainer", Recorder)
    set_extra_runs(monkeypatch, "MO-Swimmer-v2", {})
    values = {"norm_reward": (["--no-norm-reward"], False),
              "hidden": (["--hidden", "32", "16"], (32, 16)),
              "weights": (["--weights", "1,0", "0.5,0.5"], [[1.0, 0.0], [0.5, 0.5]]),
              "start_weight": (["--start-weight", "0,1"], [0.0, 1.0]),
              "init_from": (["--init-from", "MO-Hopper-v2"], "MO-Hopper-v2"),
              # settings bounded above by 1 (checked before any work starts)
              "gamma": (["--gamma", "0.9"], 0.9),
              "gae_lambda": (["--gae-lambda", "0.8"], 0.8)}
    argv = ["train-behavior", "--env", "MO-Swimmer-v2", "--no-progress", "--work-dir",
            str(tmp_path)]
    expected = {}
    for f in dataclasses.fields(BehaviorConfig):
        if f.name == "env_id":
            continue
        flag = "--" + f.name.replace("_", "-")
        if f.name in values:
            args, value = values[f.name]
        elif isinstance(f.default, int):
            value = f.default + 3
            args = [flag, str(value)]
        else:
            assert isinstance(f.default, float), f.name
            value = f.default + 0.25
            args = [flag, repr(value)]
        argv += args
        expected[f.name] = value
    assert main(argv) == 0
    assert {k: getattr(seen["cfg"], k) for k in expected} == expected


@pytest.mark.parametrize("bad", ["0.7,0.2", "a,b", "1.5,-0.5", "nan,0.5", "inf,-inf", "0.5,nan"])
def test_train_behavior_cli_rejects_bad_weights(bad, capsys, tmp_path):
    from peda.cli import main

    work = tmp_path / "work"
    assert main(["train-behavior", "--env", "MO-Walker2d-v2", "--weights", bad,
                 "--work-dir", str(work), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert f"bad weight {bad!r}" in err and len(err.strip().splitlines()) == 1
    assert not work.exists() and not (tmp_path / "out").exists()


def test_check_flags_refuses_any_non_finite_setting():
    """Also a setting without a rule of its own (a field added later) may not be NaN/Inf."""
    from peda.behavior.cli import check_flags

    check_flags({"gamma": 0.99, "n_envs": 4, "norm_reward": False, "weights": None})
    for flags, msg in [({"gae_lambda": 1.5}, "--gae-lambda must be in [0, 1]"),
                       ({"some_new_setting": float("inf")}, "--some-new-setting must be a number"),
                       ({"torch_threads": 0}, "--torch-threads must be a positive integer")]:
        with pytest.raises(ValueError, match=re.escape(msg)):
            check_flags(flags)


@pytest.mark.parametrize("flag,value,msg", [
    ("--steps-per-weight", "-5", "--steps-per-weight must be a positive integer"),
    ("--steps-per-weight", "0", "--steps-per-weight must be a positive integer"),
    ("--n-envs", "0", "--n-envs must be a positive integer"),
    ("--batch-size", "-1", "--batch-size must be a positive integer"),
    ("--seed", "-1", "--seed must be a non-negative integer"),
    ("--gamma", "nan", "--gamma must be in (0, 1]"),
    ("--gamma", "1.5", "--gamma must be in (0, 1]"),
    ("--learning-rate", "inf", "--learning-rate must be a positive number"),
    ("--learning-rate", "-1e-3", "--learning-rate must be a positive number"),
    ("--log-std-init", "nan", "--log-std-init must be a number"),
    ("--weights", "0.2,0.3,0.5", "weights of shape (1, 3) do not fit"),
    ("--run", "nosuch", "has no extra training run 'nosuch'"),
])
def test_train_behavior_cli_checks_flags_before_any_work(flag, value, msg, capsys, tmp_path):
    """A bad flag is one line, exit 2, and no work or output directory is created."""
    from peda.cli import main

    work, out = tmp_path / "work", tmp_path / "out"
    assert main(["train-behavior", "--env", "MO-Walker2d-v2", f"{flag}={value}", "--work-dir",
                 str(work), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert msg in err and len(err.strip().splitlines()) == 1, err
    assert not work.exists() and not out.exists()


def test_extra_run_joins_the_main_runs_ensemble(tmp_path, monkeypatch):
    """An env's extra run trains in WORK/ENV@NAME and its archive joins the main run's."""
    import peda.behavior.train as tr
    from peda.cli import main

    tiny = dict(snapshot_every=128, n_envs=2, n_steps=64, batch_size=64, n_epochs=1,
                eval_episodes=1)
    set_extra_runs(monkeypatch, "MO-Swimmer-v2",
                   {"mid": dict(weights=[[0.5, 0.5]], steps_per_weight=256,
                                log_std_init=-1.0, **tiny)})
    work, out = tmp_path / "work", tmp_path / "out"
    common = ["train-behavior", "--env", "MO-Swimmer-v2", "--work-dir", str(work), "--out",
              str(out), "--no-progress"]
    main_flags = ["--steps-per-weight", "128", "--snapshot-every", "128", "--n-envs", "2",
                  "--n-steps", "64", "--batch-size", "64", "--n-epochs", "1",
                  "--eval-episodes", "1", "--weights", "1,0", "0,1"]
    assert main(common + main_flags) == 0
    extra_state = json.loads((work / "MO-Swimmer-v2@mid" / "state.json").read_text())
    assert extra_state["config"]["log_std_init"] == -1.0
    assert [w["steps"] for w in extra_state["weights"].values()] == [256]
    ens = load_ensemble("MO-Swimmer-v2", root=out)
    assert ens.meta["total_env_steps"] == 2 * 128 + 256
    assert ens.meta["extra_runs"]["mid"]["total_env_steps"] == 256
    assert ens.meta["extra_runs"]["mid"]["n_archived"] == 2
    assert ens.meta["n_archived"] == 2 + 2
    assert ens.meta["complete"]
    assert {r["run"] for r in ens.records} <= {"main", "mid"}
    assert sum(r["run"] == "mid" for r in ens.records) == \
        ens.meta["extra_runs"]["mid"]["policies_shipped"]

    # --run trains only that run (its budget extended), then rebuilds from both archives.
    assert main(common + ["--run", "mid", "--steps-per-weight", "384"]) == 0
    ens = load_ensemble("MO-Swimmer-v2", root=out)
    assert ens.meta["steps_per_weight"] == {"0": 128, "1": 128}
    assert ens.meta["extra_runs"]["mid"]["steps_per_weight"] == {"0": 384}
    assert ens.meta["total_env_steps"] == 2 * 128 + 384

    from peda.behavior.report import training_curve, write_report

    steps, hv = training_curve("MO-Swimmer-v2", work)
    assert steps[-1] == 2 * 128 + 384 and len(steps) == 2 + 3  # main archive, then the extra's
    assert (np.diff(hv) >= 0).all()
    text = write_report(out, ["MO-Swimmer-v2"], work).read_text()
    assert "from the extra run `mid` (weights (0.5, 0.5); 384 env steps" in text

    # --build-only ships the union again without training; --max-policies thins it.
    assert main(common + ["--build-only", "--max-policies", "1"]) == 0
    ens = load_ensemble("MO-Swimmer-v2", root=out)
    assert ens.meta["config"]["max_policies"] == 1 and ens.meta["total_env_steps"] == 2 * 128 + 384
    assert ens.n_policies <= 2  # pareto_thin keeps the two extremes at least

    with pytest.raises(ValueError, match="no extra training run 'nope'; known: mid"):
        tr.BehaviorConfig.for_env("MO-Swimmer-v2", run="nope")
    extra = tr.BehaviorTrainer(tr.BehaviorConfig.for_env("MO-Swimmer-v2", run="mid",
                                                          steps_per_weight=384),
                               work, out, run="mid")
    with pytest.raises(ValueError, match="from the main run"):
        extra.build_ensemble()


def test_public_api_loads_without_stable_baselines3():
    """``peda.behavior.load_ensemble`` is the documented entry point; acting needs no SB3."""
    import subprocess
    import sys

    code = ("import sys, numpy as np, peda.behavior as b; "
            "e = b.load_ensemble('MO-Hopper-v2'); "
            "a = e.act(np.zeros((2, e.obs_dim)), e.select(np.array([[0.5, 0.5], [1.0, 0.0]]))); "
            "assert a.shape == (2, e.act_dim); "
            "assert 'stable_baselines3' not in sys.modules, 'SB3 imported'")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=Path(__file__).parents[1])
