"""The shared trainer: determinism, checkpoint/resume, the loss log, ``peda train`` and its
errors (issue 5 "How it is checked")."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
import torch

from peda.methods import load_policy
from peda.train import Trainer
from tests.test_methods import synthetic_dataset, tiny

torch.set_num_threads(1)


@pytest.fixture(scope="module")
def ds():
    return synthetic_dataset(n_traj=10, T=30, seed=7)


@pytest.fixture(scope="module")
def rtg(ds):
    from peda.rtg import RTGRegressor

    return RTGRegressor.fit(ds.preferences, ds.returns, env_id=ds.env_id)


def _weights(out):
    return (out / "model.safetensors").read_bytes()


@pytest.mark.parametrize("method", ["modt_p", "morvs_p", "bc", "cql_p"])
def test_same_seed_same_weights_other_seed_other_weights(method, ds, rtg, tmp_path):
    o = tiny(method, 20)
    for name, seed in (("a", 0), ("b", 0), ("c", 1)):
        Trainer(method, ds, rtg, seed, tmp_path / name, o, progress=False, device="cpu").run()
    assert _weights(tmp_path / "a") == _weights(tmp_path / "b")
    assert _weights(tmp_path / "a") != _weights(tmp_path / "c")


@pytest.mark.parametrize("method", ["modt_p", "morvs", "bc_p", "cql"])
def test_interrupted_and_resumed_training_equals_uninterrupted(method, ds, rtg, tmp_path):
    N = 24
    o = tiny(method, N, checkpoint_every=5, log_every=4)
    Trainer(method, ds, rtg, 3, tmp_path / "full", o, progress=False).run()
    # "Killed" after step 12 (last checkpoint there), then a fresh trainer resumes.
    Trainer(method, ds, rtg, 3, tmp_path / "cut", o, progress=False).run(stop_at=12)
    assert not (tmp_path / "cut" / "model.safetensors").exists()
    state = torch.load(tmp_path / "cut" / "checkpoint" / "state.pt", weights_only=True)
    assert state["step"] == 12
    Trainer(method, ds, rtg, 3, tmp_path / "cut", o, progress=False).run()
    assert _weights(tmp_path / "full") == _weights(tmp_path / "cut")

    def rows(d):
        with open(d / "train_log.csv") as f:
            return [{k: v for k, v in r.items() if k != "time_s"} for r in csv.DictReader(f)]

    assert rows(tmp_path / "full") == rows(tmp_path / "cut")


def test_checkpoint_of_another_config_is_refused(ds, rtg, tmp_path):
    o = tiny("morvs_p", 10, checkpoint_every=2)
    Trainer("morvs_p", ds, rtg, 0, tmp_path / "r", o, progress=False).run(stop_at=4)
    o2 = dict(o, lr="0.5")
    with pytest.raises(ValueError, match="another method, seed, dataset or config"):
        Trainer("morvs_p", ds, rtg, 0, tmp_path / "r", o2, progress=False).run()
    # Bookkeeping fields do not change the weights: still resumable.
    Trainer("morvs_p", ds, rtg, 0, tmp_path / "r", dict(o, log_every="3"), progress=False).run()
    # --no-resume starts afresh.
    Trainer("morvs_p", ds, rtg, 0, tmp_path / "r", o2, progress=False, resume=False).run()
    (tmp_path / "r" / "checkpoint").mkdir(exist_ok=True)  # finished runs remove it
    (tmp_path / "r" / "checkpoint" / "state.pt").write_bytes(b"garbage")
    with pytest.raises(ValueError, match="unreadable"):
        Trainer("morvs_p", ds, rtg, 0, tmp_path / "r", o2, progress=False).run()


def test_policy_json_records_the_contract_fields(ds, rtg, tmp_path):
    Trainer("modt_p", ds, rtg, 4, tmp_path / "m", tiny("modt_p", 10), progress=False).run()
    meta = json.loads((tmp_path / "m" / "policy.json").read_text())
    for key in ("method", "display", "env_id", "dims", "config", "normalisation", "rtg", "data",
                "steps", "seed", "weights", "optimizer", "provenance"):
        assert key in meta, key
    assert meta["method"] == "modt_p" and meta["steps"] == 10 and meta["seed"] == 4
    assert meta["config"]["use_pref"] is True and meta["config"]["hidden"] == 32
    assert len(meta["normalisation"]["reward_min"]) == 2
    assert meta["rtg"]["format"] == "peda-rtg"
    assert len(meta["data"]["hash"]) == 64
    assert "fused" in meta["optimizer"]
    pol = load_policy(tmp_path / "m")
    np.testing.assert_allclose(pol.rtg.predict(ds.preferences), rtg.predict(ds.preferences))
    with open(tmp_path / "m" / "train_log.csv") as f:
        header = f.readline().strip().split(",")
    assert header[:3] == ["step", "loss", "lr"] and header[-1] == "time_s"


def test_the_dataset_identity_is_one_definition_for_a_file_and_for_arrays(ds, rtg, tmp_path):
    # policy.json's data.hash is datasets.identity: a file's recorded content hash, the
    # content hash of arrays given in memory, and a subset's own (not its source's).
    import peda.datasets as datasets

    path = datasets.save(ds, tmp_path / "MO-Hopper-v2_12_expert_uniform.h5")
    loaded = datasets.load(path)
    part = loaded.subset([0, 2, 5])
    o = tiny("bc_p", 2)
    hashes = {}
    for name, data in (("file", path), ("arrays", ds), ("subset", part)):
        Trainer("bc_p", data, rtg, 0, tmp_path / name, o, progress=False).run()
        meta = json.loads((tmp_path / name / "policy.json").read_text())
        hashes[name] = meta["data"]["hash"]
    assert hashes["file"] == hashes["arrays"] == datasets.content_hash(ds) == \
        loaded.meta["content_hash"] == datasets.identity(loaded)
    assert hashes["subset"] == datasets.content_hash(part) == datasets.identity(part)
    assert hashes["subset"] != hashes["file"] and "content_hash" not in part.meta


def test_warmup_schedule_follows_appendix_e(ds, rtg, tmp_path):
    o = tiny("bc_p", 8, warmup_steps=4, log_every=1, lr=0.01)
    Trainer("bc_p", ds, rtg, 0, tmp_path / "w", o, progress=False).run()
    with open(tmp_path / "w" / "train_log.csv") as f:
        lrs = [float(r["lr"]) for r in csv.DictReader(f)]
    np.testing.assert_allclose(lrs, [0.01 * min((s + 1) / 4, 1) for s in range(8)], rtol=1e-5)


def test_bad_inputs_are_clear_errors(ds, rtg, tmp_path):
    from peda.rtg import RTGRegressor

    with pytest.raises(ValueError, match="unknown method 'dt'"):
        Trainer("dt", ds, rtg, 0, tmp_path / "x")
    with pytest.raises(ValueError, match="unknown config key 'stepz'"):
        Trainer("bc", ds, rtg, 0, tmp_path / "x", ["stepz=3"])
    wrong = RTGRegressor.fit(ds.preferences, ds.returns, env_id="MO-Ant-v2")
    with pytest.raises(ValueError, match="RTG regressor is for MO-Ant-v2"):
        Trainer("bc", ds, wrong, 0, tmp_path / "x")
    other_env = synthetic_dataset(n_traj=3, T=10)
    other_env.env_id = "MO-HalfCheetah-v2"  # Hopper-shaped data claiming to be HalfCheetah
    with pytest.raises(ValueError, match="dataset says env MO-HalfCheetah-v2 but has obs_dim 11"):
        Trainer("bc", other_env, None, 0, tmp_path / "x")
    nan = synthetic_dataset(n_traj=3, T=10)
    nan.observations[5, 2] = np.nan
    with pytest.raises(ValueError, match="trajectory 0: field 'observations' is not finite"):
        Trainer("bc", nan, None, 0, tmp_path / "x")


def test_cli_train_end_to_end_and_one_line_errors(ds, rtg, tmp_path, capsys):
    from peda import datasets
    from peda.cli import main

    data = datasets.save(ds, tmp_path / "MO-Hopper-v2_10_expert_uniform.h5")
    rtg_path = rtg.save(tmp_path / "rtg.json")
    out = tmp_path / "models" / "bc_p" / "seed0"
    sets = [a for k, v in tiny("bc_p", 15).items() for a in ("--set", f"{k}={v}")]
    argv = ["train", "--method", "bc_p", "--dataset", str(data), "--rtg", str(rtg_path),
            "--seed", "0", "--out", str(out), "--device", "cpu", "--threads", "1", "--no-progress",
            *sets]
    assert main(argv) == 0
    meta = json.loads((out / "policy.json").read_text())
    assert meta["data"]["name"] == "MO-Hopper-v2_10_expert_uniform"
    assert meta["provenance"]["inputs"]["dataset"] is not None
    first = _weights(out)
    # A finished run keeps no resume state, so the same command again trains afresh and,
    # being deterministic, ends with the same weights.
    assert not (out / "checkpoint").exists()
    assert main(argv) == 0 and _weights(out) == first
    capsys.readouterr()

    bad = [("--method", "nope", "unknown method 'nope'"),
           ("--set", "batchsize=3", "unknown config key 'batchsize'"),
           ("--dataset", str(tmp_path / "missing.h5"), "dataset file not found"),
           ("--rtg", str(tmp_path / "missing.json"), "RTG regressor file not found")]
    def tree(d):  # bytes and modification time of every file: 'nothing written' when equal
        return {p: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted(d.rglob("*"))
                if p.is_file()}

    before = tree(tmp_path)
    for flag, value, msg in bad:
        args = list(argv)
        args[args.index(flag) + 1] = value
        assert main(args) == 2  # into the good run's directory: it must stay as it was
        err = capsys.readouterr().err.strip()
        assert msg in err and len(err.splitlines()) == 1, err
        assert tree(tmp_path) == before


def test_policy_drives_the_real_environment(tmp_path):
    """A dataset rolled out in the real env with a tiny behaviour ensemble, a trained
    MODT(P), and batched acting in :class:`peda.envs.BatchedEnv`."""
    from peda import datasets
    from peda.collect import CollectConfig, collect
    from peda.envs import BatchedEnv
    from peda.rtg import RTGRegressor
    from tests.conftest import make_tiny_ensemble

    env_id = "MO-Swimmer-v2"
    ens = make_tiny_ensemble(env_id, n_policies=3, seed=0, episodes=1)
    # Med-H: the tiny ensemble's region is narrow, High-H rejection sampling would be slow.
    cfg = CollectConfig(env_id, "expert", "wide", n_traj=4, seed=0, batch_size=4,
                        max_episode_steps=40)
    path = collect(cfg, tmp_path / "d.h5", progress=False, ensemble=ens)
    reg = RTGRegressor.fit_dataset(datasets.load(path))
    reg.save(tmp_path / "r.json")
    Trainer("modt_p", path, tmp_path / "r.json", 0, tmp_path / "m", tiny("modt_p", 10),
            progress=False).run()
    pol = load_policy(tmp_path / "m")
    B = 6
    env = BatchedEnv(env_id, B, max_episode_steps=30)
    obs = env.reset(np.arange(B))
    w = np.stack([np.linspace(0, 1, B), 1 - np.linspace(0, 1, B)], 1)
    pol.reset(w, reg.predict(w))
    last = np.zeros((B, 2))
    for _ in range(30):
        a = pol.act(obs, last)
        assert a.shape == (B, 2) and np.isfinite(a).all() and np.abs(a).max() <= 1
        obs, last, *_ = env.step(a)


@pytest.mark.parametrize("method", ["morvs_p", "modt_p", "cql_p"])
def test_weight_average_is_what_the_policy_stores_and_resumes(method, ds, rtg, tmp_path):
    """``ema``: the artifact holds the exponential moving average of the actor's iterates
    (decay ``min(ema, (1+t)/(10+t))``), recomputed here from the live weights after every
    update; a killed and resumed run ends at the same bytes."""
    from safetensors.torch import load_file

    from peda.methods.base import ema_decay

    N, decay = 24, 0.9
    o = tiny(method, N, checkpoint_every=5, log_every=4, ema=decay)
    tr = Trainer(method, ds, rtg, 3, tmp_path / "full", o, progress=False)
    avg = {}

    def track(step, learner):
        if not avg:
            # The average starts at the weights before the first update: the initial
            # weights, which the same seed rebuilds exactly (off the run's random stream).
            with torch.random.fork_rng():
                torch.manual_seed(3)
                fresh = tr.spec.learner_cls(tr.cfg, learner.data, "cpu")
            avg.update({k: v.detach().clone() for k, v in fresh.nets["actor"].named_parameters()})
        d = ema_decay(step - 1, decay)
        for k, live in learner.nets["actor"].named_parameters():
            avg[k] = d * avg[k] + (1 - d) * live.detach()

    tr.run(on_step=track)
    stored = load_file(tmp_path / "full" / "model.safetensors")
    for k, v in avg.items():
        torch.testing.assert_close(stored[k], v, rtol=1e-5, atol=1e-6)
    Trainer(method, ds, rtg, 3, tmp_path / "cut", o, progress=False).run(stop_at=12)
    Trainer(method, ds, rtg, 3, tmp_path / "cut", o, progress=False).run()
    assert _weights(tmp_path / "full") == _weights(tmp_path / "cut")
    Trainer(method, ds, rtg, 3, tmp_path / "plain", tiny(method, N, ema=0),
            progress=False).run()  # without the average
    assert _weights(tmp_path / "full") != _weights(tmp_path / "plain")


# --- several seeds in one process (train_seeds) ---------------------------------------------
def _tensors(out):
    from safetensors.torch import load_file

    return load_file(out / "model.safetensors")


@pytest.mark.parametrize("method,ema", [("morvs_p", 0), ("bc", 0), ("bc_p", 0.9)])
def test_stacked_seeds_train_like_each_seed_alone(method, ema, ds, rtg, tmp_path):
    """Seed-stacked training keeps each seed's own initialisation and batch stream (and
    weight average): seed k of the stack ends where seed k trained alone ends (up to matmul
    rounding), not elsewhere."""
    from peda.training.seeds import train_seeds

    o = tiny(method, 20, dropout="0", ema=ema)
    dirs = train_seeds(method, ds, rtg, [4, 5, 6], str(tmp_path / "st" / "seed{seed}"),
                       overrides=o, progress=False, device="cpu")
    assert [d.name for d in dirs] == ["seed4", "seed5", "seed6"]
    for s in (4, 6):
        Trainer(method, ds, rtg, s, tmp_path / f"solo{s}", o, progress=False).run()
    for s, other in ((4, 6), (6, 4)):
        st, solo, wrong = (_tensors(tmp_path / "st" / f"seed{s}"), _tensors(tmp_path / f"solo{s}"),
                           _tensors(tmp_path / f"solo{other}"))
        assert st.keys() == solo.keys()
        for k in st:
            torch.testing.assert_close(st[k], solo[k], rtol=1e-4, atol=1e-5)
        assert any(not torch.allclose(st[k], wrong[k], atol=1e-3) for k in st)
        meta = json.loads((tmp_path / "st" / f"seed{s}" / "policy.json").read_text())
        assert meta["seed"] == s and meta["trained_with_seeds"] == [4, 5, 6]
        with open(tmp_path / "st" / f"seed{s}" / "train_log.csv") as f:
            assert [int(r["step"]) for r in csv.DictReader(f)] == [10, 20]
        assert not (tmp_path / "st" / f"seed{s}" / "checkpoint").exists()
        load_policy(tmp_path / "st" / f"seed{s}")  # a loadable artifact


@pytest.mark.parametrize("method,ema", [("morvs_p", 0), ("bc_p", 0), ("modt", 0), ("morvs", 0.9)])
def test_train_seeds_is_deterministic_and_resumes_to_the_same_bytes(method, ema, ds, rtg,
                                                                   tmp_path):
    from peda.training.seeds import train_seeds

    N = 24
    o = tiny(method, N, checkpoint_every=5, log_every=4, dropout="0.1", ema=ema)
    kw = dict(overrides=o, progress=False, device="cpu")
    train_seeds(method, ds, rtg, [0, 1], str(tmp_path / "a" / "s{seed}"), **kw)
    train_seeds(method, ds, rtg, [0, 1], str(tmp_path / "b" / "s{seed}"), **kw)
    train_seeds(method, ds, rtg, [0, 1], str(tmp_path / "cut" / "s{seed}"), stop_at=12, **kw)
    assert not (tmp_path / "cut" / "s0" / "model.safetensors").exists()
    train_seeds(method, ds, rtg, [0, 1], str(tmp_path / "cut" / "s{seed}"), **kw)

    def rows(d):
        with open(d / "train_log.csv") as f:
            return [{k: v for k, v in r.items() if k != "time_s"} for r in csv.DictReader(f)]

    for s in ("s0", "s1"):
        assert _weights(tmp_path / "a" / s) == _weights(tmp_path / "b" / s)
        assert _weights(tmp_path / "a" / s) == _weights(tmp_path / "cut" / s)
        assert rows(tmp_path / "a" / s) == rows(tmp_path / "cut" / s)
    assert _weights(tmp_path / "a" / "s0") != _weights(tmp_path / "a" / "s1")


def test_stacked_checkpoint_of_other_seeds_is_refused(ds, rtg, tmp_path):
    from peda.training.seeds import train_seeds

    o = tiny("morvs_p", 10, checkpoint_every=2)
    kw = dict(overrides=o, progress=False, device="cpu")
    train_seeds("morvs_p", ds, rtg, [0, 1], str(tmp_path / "s{seed}"), stop_at=4, **kw)
    with pytest.raises(ValueError, match="another method, seeds, dataset or config"):
        train_seeds("morvs_p", ds, rtg, [0, 2], str(tmp_path / "s{seed}"), **kw)
    with pytest.raises(ValueError, match="no {seed} placeholder"):
        train_seeds("morvs_p", ds, rtg, [0, 1], str(tmp_path / "flat"), **kw)
    with pytest.raises(ValueError, match="seeds repeat"):
        train_seeds("morvs_p", ds, rtg, [1, 1], str(tmp_path / "s{seed}"), **kw)


def test_cli_train_seeds(ds, rtg, tmp_path, capsys):
    from peda import datasets
    from peda.cli import main

    data = datasets.save(ds, tmp_path / "MO-Hopper-v2_10_expert_uniform.h5")
    rtg_path = rtg.save(tmp_path / "rtg.json")
    sets = [a for k, v in tiny("morvs_p", 6).items() for a in ("--set", f"{k}={v}")]
    argv = ["train", "--method", "morvs_p", "--dataset", str(data), "--rtg", str(rtg_path),
            "--seeds", "0", "1", "2", "--out", str(tmp_path / "m" / "seed{seed}"),
            "--device", "cpu", "--threads", "1", "--no-progress", *sets]
    assert main(argv) == 0
    for s in range(3):
        assert json.loads((tmp_path / "m" / f"seed{s}" / "policy.json").read_text())["seed"] == s
    argv[argv.index("--out") + 1] = str(tmp_path / "m" / "flat")
    capsys.readouterr()
    assert main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert "no {seed} placeholder" in err and len(err.splitlines()) == 1


def _poison_after(monkeypatch, at: int):
    """Make every learner's weights NaN after its update number ``at`` (1-based), as a
    non-finite gradient does through AdamW: the test's stand-in for a diverging run."""
    from peda.methods.base import Learner

    original = Learner.update

    def update(self, batch):
        out = original(self, batch)
        if self.step == at:
            with torch.no_grad():
                next(iter(self.nets.parameters())).fill_(float("nan"))
        return out

    monkeypatch.setattr(Learner, "update", update)


@pytest.mark.parametrize("method", ["bc_p", "modt_p"])
def test_a_diverging_run_stops_naming_the_step_and_the_loss_and_writes_nothing(
        method, ds, rtg, tmp_path, monkeypatch):
    from peda.train import TrainingDiverged

    _poison_after(monkeypatch, 6)
    out = tmp_path / "run"
    o = tiny(method, 20, log_every=4, checkpoint_every=5)
    with pytest.raises(TrainingDiverged, match=r"training diverged at step 7: loss nan"):
        Trainer(method, ds, rtg, 0, out, o, progress=False, device="cpu").run()
    assert not (out / "model.safetensors").exists() and not (out / "policy.json").exists()
    assert not (out / "train_log.csv").exists()
    # The last checkpoint is the one before the divergence (step 5), not the NaN state.
    state = torch.load(out / "checkpoint" / "state.pt", weights_only=True)
    assert state["step"] == 5


def test_non_finite_weights_on_the_last_step_are_refused_before_the_artifact(
        ds, rtg, tmp_path, monkeypatch):
    from peda.train import TrainingDiverged

    _poison_after(monkeypatch, 10)  # the loss of step 10 was finite; the weights are not
    out = tmp_path / "run"
    with pytest.raises(TrainingDiverged, match=r"between step 8 and step 10: the weights are "
                                               r"not finite"):
        Trainer("bc_p", ds, rtg, 0, out, tiny("bc_p", 10, log_every=4), progress=False,
                device="cpu").run()
    assert not (out / "model.safetensors").exists() and not (out / "policy.json").exists()


def test_a_diverging_stacked_run_is_refused_too(ds, rtg, tmp_path, monkeypatch):
    from peda.train import TrainingDiverged
    from peda.training.seeds import train_seeds

    _poison_after(monkeypatch, 5)  # checkpoints every 4 steps: the loss of step 6 is seen
    with pytest.raises(TrainingDiverged, match=r"training diverged at step 6: loss \[nan, nan\]"):
        train_seeds("bc_p", ds, rtg, [0, 1], str(tmp_path / "m" / "seed{seed}"),
                    overrides=tiny("bc_p", 20),
                    progress=False, device="cpu")
    assert not list((tmp_path / "m").rglob("model.safetensors"))


def test_cli_train_refuses_nan_and_absurd_learning_rates_in_one_line(ds, rtg, tmp_path, capsys):
    from peda import datasets
    from peda.cli import main

    data = datasets.save(ds, tmp_path / "MO-Hopper-v2_10_expert_uniform.h5")
    for key, value, msg in (("lr", "nan", "config lr must be a finite number, got nan"),
                            ("lr", "inf", "config lr must be a finite number, got inf"),
                            ("lr", "1e10", "config lr must be in (0, 1]"),
                            ("weight_decay", "nan", "config weight_decay must be a finite"),
                            ("dropout", "nan", "config dropout must be a finite")):
        out = tmp_path / "m" / key
        assert main(["train", "--method", "bc_p", "--dataset", str(data), "--seed", "0",
                     "--out", str(out), "--device", "cpu", "--no-progress",
                     "--set", f"{key}={value}"]) == 2
        err = capsys.readouterr().err.strip()
        assert msg in err and len(err.splitlines()) == 1, err
        assert not out.exists()


def test_the_on_device_divergence_watch_keeps_the_first_bad_step():
    """The tensor path (what runs on CUDA, without a sync per step), driven here by 2-D
    values that the CPU shortcut leaves to it: the first non-finite step and its values
    are reported, not a later one."""
    from peda.train import TrainingDiverged, _Divergence

    watch = _Divergence(None, 0)
    for step, x in enumerate([1.0, 2.0, float("inf"), float("nan"), 3.0], start=1):
        watch.observe(step, {"loss": torch.full((2, 1), x), "lr": 1e-3})
    assert isinstance(watch.first, torch.Tensor)
    with pytest.raises(TrainingDiverged, match=r"training diverged at step 3: loss \[inf, inf\]"):
        watch.check(5)
    fine = _Divergence(None, 0)
    for step in range(1, 4):
        fine.observe(step, {"loss": torch.ones(2, 1)})
    fine.check(3)
