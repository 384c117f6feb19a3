"""Collection (Algorithm 1): action rules, determinism, dataset fields, bad input."""

from __future__ import annotations

import dataclasses
import json

import h5py
import numpy as np
import pytest

from peda.cli import main
from peda.behavior.policy import (BRANCH_EXPERT, BRANCH_RANDOM, BRANCH_SCALED, ActionRule,
                                 rowwise_act)
from peda.collect import CollectConfig, collect, trajectory_streams
from peda.datasets import DatasetError, content_hash, load
from tests.conftest import make_tiny_ensemble

HOPPER, SWIMMER = "MO-Hopper-v2", "MO-Swimmer-v2"


@pytest.fixture(scope="module")
def hopper_root(tmp_path_factory):
    root = tmp_path_factory.mktemp("behavior")
    make_tiny_ensemble(HOPPER, 4, seed=0).save(root / HOPPER)
    return root


@pytest.fixture(scope="module")
def hopper_ens(hopper_root):
    from peda.behavior.ensemble import load_ensemble

    return load_ensemble(HOPPER, root=hopper_root)


@pytest.fixture(scope="module")
def swimmer_ens(tmp_path_factory):
    from peda.behavior.ensemble import load_ensemble

    root = tmp_path_factory.mktemp("behavior_swimmer")
    # Random Swimmer policies barely move, so their measured G says little; give them a
    # spread of return vectors instead (only the region and the selection depend on it).
    ens = make_tiny_ensemble(SWIMMER, 3, seed=1, evaluate=False)
    ens = dataclasses.replace(ens, G=np.array([[3.0, 1.0], [2.0, 2.0], [1.0, 3.0]]),
                              G_std=np.zeros((3, 2)))
    ens.save(root / SWIMMER)
    return load_ensemble(SWIMMER, root=root)


def _collect(tmp_path, ens, quality="amateur", dist="uniform", n=12, seed=3, batch=64,
             name="d.h5", **kw):
    cfg = CollectConfig(ens.env_id, quality, dist, n, seed=seed, batch_size=batch, **kw)
    return load(collect(cfg, tmp_path / name, progress=False, ensemble=ens))


def _expert_per_step(ds, ens):
    pids = np.repeat(ds.policy_ids, ds.lengths)
    return rowwise_act(ens, ds.observations.astype(np.float64), pids)


def _clip(ens, a):
    return np.clip(a, ens.action_low, ens.action_high)


def _inside(ens, a, eps=1e-6):
    return (a > ens.action_low + eps) & (a < ens.action_high - eps)


# --- action rule -------------------------------------------------------------------------

def test_expert_rule_is_the_clipped_expert_action():
    rule = ActionRule(HOPPER, "expert")
    a = np.random.default_rng(0).normal(scale=2.0, size=(500, 3))
    assert rule.n_uniforms == 0
    out = rule(a)
    assert np.array_equal(out, np.clip(a, rule.low, rule.high))
    assert ((out >= rule.low) & (out <= rule.high)).all() and (np.abs(a) > 2).any()


def test_amateur_rule_keeps_35_percent_and_scales_the_rest_by_one_factor():
    rule = ActionRule(HOPPER, "amateur")
    rng = np.random.default_rng(1)
    n = 40_000
    expert = rng.uniform(-0.55, 0.55, size=(n, 3))  # |a * 1.65| < 1: no clipping
    noise = rng.random((n, rule.n_uniforms))
    out = rule(expert, noise)
    same = (out == expert).all(axis=1)
    assert abs(same.mean() - 0.35) < 0.01
    assert np.array_equal(rule.branches(noise) == BRANCH_EXPERT, same)
    ratio = out[~same] / expert[~same]
    # one scalar for all action dimensions
    assert np.allclose(ratio, ratio[:, :1], rtol=1e-12)
    u = ratio[:, 0]
    assert u.min() >= 0.35 and u.max() <= 1.65
    assert abs(u.mean() - 1.0) < 0.01 and abs(u.std() - 1.3 / np.sqrt(12)) < 0.01
    assert (rule.branches(noise)[~same] == BRANCH_SCALED).all()


def test_amateur_rule_clips_after_scaling():
    rule = ActionRule(HOPPER, "amateur")
    assert rule.high.tolist() == [2.0, 2.0, 4.0]  # PGMORL's Hopper action range
    out = rule(np.full((1, 3), 1.8), np.array([[0.9, 1.0]]))  # scale u = 1.65
    assert np.allclose(out, [[2.0, 2.0, 2.97]])
    out = rule(np.full((1, 3), 6.0), np.array([[0.9, 0.0]]))  # u = 0.35: 2.1, not clip(6)*0.35
    assert np.allclose(out, [[2.0, 2.0, 2.1]])


def test_swimmer_amateur_rule_has_a_uniform_random_branch():
    rule = ActionRule(SWIMMER, "amateur")
    assert rule.n_uniforms == 2 + 2
    rng = np.random.default_rng(2)
    n = 40_000
    expert = rng.uniform(-0.5, 0.5, size=(n, 2))
    noise = rng.random((n, rule.n_uniforms))
    out = rule(expert, noise)
    br = rule.branches(noise)
    assert abs((br == BRANCH_RANDOM).mean() - 0.35) < 0.01
    assert not (out == expert).all(axis=1).any()
    rand = out[br == BRANCH_RANDOM]
    # uniform on the action box [-1, 1]^2: mean 0, variance 1/3, independent of the expert
    assert (np.abs(rand) <= 1).all()
    assert np.allclose(rand.mean(axis=0), 0, atol=0.02)
    assert np.allclose(rand.var(axis=0), 1 / 3, atol=0.02)
    assert abs(np.corrcoef(rand[:, 0], expert[br == BRANCH_RANDOM][:, 0])[0, 1]) < 0.03
    ratio = out[br == BRANCH_SCALED] / expert[br == BRANCH_SCALED]
    assert np.allclose(ratio, ratio[:, :1]) and ratio.min() >= 0.35 and ratio.max() <= 1.65


def test_action_rule_bad_input():
    with pytest.raises(ValueError, match="unknown quality"):
        ActionRule(HOPPER, "novice")
    rule = ActionRule(HOPPER, "amateur")
    with pytest.raises(ValueError, match="needs noise"):
        rule(np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"shape \(2, 2\)"):
        rule(np.zeros((2, 3)), np.zeros((2, 5)))
    out = rule(np.zeros((4, 3)) + 0.1, np.random.default_rng(0))  # a Generator works too
    assert out.shape == (4, 3)


def test_rowwise_act_is_the_ensemble_network_and_batch_independent(hopper_ens):
    rng = np.random.default_rng(0)
    obs = rng.normal(size=(50, hopper_ens.obs_dim))
    ids = rng.integers(0, hopper_ens.n_policies, 50)
    a = rowwise_act(hopper_ens, obs, ids)
    assert np.allclose(a, hopper_ens.act(obs, ids, clip=False), atol=1e-5)
    for k in (1, 3, 7):
        assert np.array_equal(rowwise_act(hopper_ens, obs[k:k + 1], ids[k:k + 1]), a[k:k + 1])
        assert np.array_equal(rowwise_act(hopper_ens, obs[:k], ids[:k]), a[:k])


# --- collected datasets ------------------------------------------------------------------

def test_content_is_independent_of_batch_size(tmp_path, hopper_ens):
    hashes = set()
    for b in (1, 7, 64):
        ds = _collect(tmp_path, hopper_ens, n=10, batch=b, name=f"b{b}.h5")
        assert ds.meta["content_hash"] == content_hash(ds)
        assert ds.meta["config"]["batch_size"] == b
        hashes.add(ds.meta["content_hash"])
    assert len(hashes) == 1
    # ... but the seed matters, and so does the quality
    other = _collect(tmp_path, hopper_ens, n=10, seed=4, name="s4.h5")
    expert = _collect(tmp_path, hopper_ens, quality="expert", n=10, name="e.h5")
    assert other.meta["content_hash"] not in hashes
    assert expert.meta["content_hash"] not in hashes
    # same seed: same preferences and reset seeds for expert and amateur (paired datasets)
    ref = _collect(tmp_path, hopper_ens, n=10, batch=5, name="b5.h5")
    assert np.array_equal(ref.preferences, expert.preferences)
    assert np.array_equal(ref.reset_seeds, expert.reset_seeds)


def test_streaming_chunks_do_not_change_content(tmp_path, hopper_ens):
    a = _collect(tmp_path, hopper_ens, n=10, batch=4, name="a.h5", chunk_steps=50)
    b = _collect(tmp_path, hopper_ens, n=10, batch=4, name="b.h5")
    assert a.meta["content_hash"] == b.meta["content_hash"]
    with h5py.File(tmp_path / "a.h5") as f:
        assert f["observations"].chunks is not None and f["observations"].maxshape[0] is None


def test_dataset_fields_follow_algorithm_1(tmp_path, hopper_ens, hopper_root):
    from peda.envs import make

    ds = _collect(tmp_path, hopper_ens, quality="expert", n=12)
    lo, hi = hopper_ens.region
    lo, hi = np.clip(lo, 0, 1), np.clip(hi, 0, 1)
    assert ds.n_traj == 12 and ds.n_steps == ds.lengths.sum()
    assert (ds.preferences >= lo - 1e-9).all() and (ds.preferences <= hi + 1e-9).all()
    assert np.array_equal(ds.policy_ids, hopper_ens.select(ds.preferences))
    for i in range(ds.n_traj):
        sl = ds.slice(i)
        assert np.allclose(ds.raw_rewards[sl].sum(axis=0), ds.returns[i])
        term, tout = ds.terminals[sl], ds.timeouts[sl]
        assert not term[:-1].any() and not tout[:-1].any()
        assert term[-1] != tout[-1]
        assert tout[-1] == (ds.lengths[i] == 500)
        # the stored reset seed reproduces the first observation on the single env
        obs0, _ = make(HOPPER).reset(seed=int(ds.reset_seeds[i]))
        assert np.allclose(ds.observations[sl][0], obs0, atol=1e-6)
        pref_rng, reset_seed, _ = trajectory_streams(3, i)
        assert reset_seed == ds.reset_seeds[i]
    # expert: every stored action is the selected policy's clipped deterministic action
    assert np.allclose(ds.actions, _clip(hopper_ens, _expert_per_step(ds, hopper_ens)), atol=1e-6)
    # replaying the stored actions on the single env gives the stored rewards and final obs
    env = make(HOPPER)
    obs, _ = env.reset(seed=int(ds.reset_seeds[0]))
    for t, a in enumerate(ds.actions[ds.slice(0)]):
        obs, r, terminated, truncated, _ = env.step(a)
        assert np.allclose(r, ds.raw_rewards[ds.starts[0] + t], atol=1e-5)
    assert terminated == ds.terminals[ds.slice(0)][-1]
    assert np.allclose(obs, ds.final_observations[0], atol=1e-5)
    m = ds.meta
    assert m["env_id"] == HOPPER and m["quality"] == "expert" and m["dist"] == "uniform"
    assert m["n_traj"] == 12 and m["n_steps"] == ds.n_steps
    assert m["n_terminated"] + m["n_timeouts"] == 12
    sha = json.loads((hopper_root / HOPPER / "ensemble.json").read_text())["policies_sha256"]
    assert m["behavior"]["policies_sha256"] == sha
    assert m["generator_version"] >= 1 and m["seed"] == 3


def test_amateur_dataset_statistics(tmp_path, hopper_ens):
    ds = _collect(tmp_path, hopper_ens, quality="amateur", n=30, seed=5, batch=16)
    expert = _expert_per_step(ds, hopper_ens)
    same = (ds.actions == _clip(hopper_ens, expert).astype(np.float32)).all(axis=1)
    n = len(same)
    assert n > 800
    assert abs(same.mean() - 0.35) < 4 * np.sqrt(0.35 * 0.65 / n)
    # the others: one factor in [0.35, 1.65] shared by the unclipped dimensions
    inside = _inside(hopper_ens, ds.actions) & (np.abs(expert) > 1e-3)
    for k in np.flatnonzero(~same & inside.all(axis=1))[:200]:
        r = ds.actions[k] / expert[k]
        assert np.allclose(r, r[0], rtol=1e-6) and 0.35 - 1e-6 <= r[0] <= 1.65 + 1e-6


def test_swimmer_amateur_dataset_has_random_actions_and_timeouts(tmp_path, swimmer_ens):
    ds = _collect(tmp_path, swimmer_ens, quality="amateur", n=3, batch=3)
    assert (ds.lengths == 500).all()
    assert ds.timeouts[ds.starts + ds.lengths - 1].all() and not ds.terminals.any()
    assert ds.timeouts.sum() == 3
    expert = _expert_per_step(ds, swimmer_ens)
    r = ds.actions / np.where(np.abs(expert) > 1e-3, expert, np.nan)
    inside = (np.abs(ds.actions) < 1 - 1e-6).all(axis=1) & (np.abs(expert) > 1e-3).all(axis=1)
    scaled = inside & np.isclose(r[:, 0], r[:, 1], rtol=1e-5) & (r[:, 0] >= 0.35 - 1e-6) \
        & (r[:, 0] <= 1.65 + 1e-6)
    kept = np.isclose(ds.actions, _clip(swimmer_ens, expert), atol=1e-6).all(axis=1)
    assert kept.mean() < 0.01  # Swimmer's first branch is random, not the expert action
    # at most 65 % are scaled copies; the rest (>= 35 %) are random actions
    frac_scaled = scaled.sum() / inside.sum()
    assert 0.55 < frac_scaled < 0.72


def test_preference_distributions_on_collected_data(tmp_path, hopper_ens):
    lo, hi = np.clip(hopper_ens.region[0], 0, 1), np.clip(hopper_ens.region[1], 0, 1)
    high = _collect(tmp_path, hopper_ens, quality="expert", dist="uniform", n=40, name="u.h5")
    low = _collect(tmp_path, hopper_ens, quality="expert", dist="narrow", n=40, name="n.h5")
    w_hi, w_lo = high.preferences[:, 0], low.preferences[:, 0]
    # High-H spreads over the achievable region, Low-H is concentrated
    assert w_hi.min() < lo[0] + 0.25 * (hi[0] - lo[0]) and w_hi.max() > hi[0] - 0.25 * (hi[0] - lo[0])
    assert w_lo.std() < 0.2 * w_hi.std()
    assert high.meta["dist_label"] == "High-H" and low.meta["dist_label"] == "Low-H"


# --- bad input and interruption ----------------------------------------------------------

@pytest.mark.parametrize("args,msg", [
    (["--env", "MO-Foo-v0"], "MO-Foo-v0"),
    (["--quality", "novice"], "argument --quality: invalid choice: 'novice'"),
    (["--dist", "flat"], "argument --dist: invalid choice: 'flat'"),
    (["--n-traj", "0"], "n_traj must be a positive integer"),
    (["--batch-size", "-1"], "batch_size must be a positive integer"),
])
def test_collect_cli_rejects_bad_arguments(tmp_path, hopper_root, capsys, args, msg):
    base = {"--env": HOPPER, "--quality": "expert", "--dist": "uniform", "--n-traj": "2",
            "--seed": "0", "--out": str(tmp_path / "x.h5"), "--behavior-dir": str(hopper_root)}
    base.update(dict(zip(args[::2], args[1::2])))
    argv = ["collect", "--no-progress"] + [x for kv in base.items() for x in kv]
    previous = tmp_path / "x.h5"  # an earlier run's output: a refusal must not touch it
    previous.write_bytes(b"an earlier dataset")
    kept = previous.stat().st_mtime_ns
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert msg in err and len(err.strip().splitlines()) == 1
    assert previous.read_bytes() == b"an earlier dataset" and previous.stat().st_mtime_ns == kept
    assert [p.name for p in tmp_path.iterdir()] == ["x.h5"]  # no temporary file either


def test_collect_cli_missing_ensemble_and_unwritable_output(tmp_path, hopper_root, capsys):
    argv = ["collect", "--env", HOPPER, "--quality", "expert", "--dist", "uniform", "--n-traj",
            "2", "--seed", "0", "--no-progress"]
    assert main(argv + ["--out", str(tmp_path / "x.h5"), "--behavior-dir",
                        str(tmp_path / "nowhere")]) == 2
    err = capsys.readouterr().err
    assert "behaviour ensemble file missing" in err and "ensemble.json" in err
    assert len(err.strip().splitlines()) == 1 and not (tmp_path / "x.h5").exists()
    blocker = tmp_path / "file"
    blocker.write_text("not a directory")
    assert main(argv + ["--out", str(blocker / "x.h5"), "--behavior-dir", str(hopper_root)]) == 2
    err = capsys.readouterr().err
    assert f"cannot use {blocker / 'x.h5'}: a part of the path is a file, not a directory" in err
    assert len(err.strip().splitlines()) == 1
    assert blocker.read_text() == "not a directory"
    assert [p.name for p in tmp_path.iterdir()] == ["file"]


def test_collect_cli_writes_a_valid_dataset(tmp_path, hopper_root, capsys):
    out = tmp_path / "d4morl" / "MO-Hopper-v2_3_amateur_wide.h5"
    assert main(["collect", "--env", HOPPER, "--quality", "amateur", "--dist", "wide",
                 "--n-traj", "3", "--seed", "1", "--out", str(out), "--behavior-dir",
                 str(hopper_root), "--batch-size", "2", "--alpha-max", "1e6",
                 "--no-progress"]) == 0
    ds = load(out)
    assert ds.meta["name"] == out.stem and ds.meta["config"]["alpha_max"] == 1e6
    assert ds.meta["provenance"]["command"][0]  # the command line is recorded
    assert [p.name for p in out.parent.iterdir()] == [out.name]  # no temp file left


def test_interrupted_collection_leaves_no_file(tmp_path, hopper_ens, monkeypatch):
    from peda.envs import BatchedEnv

    real_step = BatchedEnv.step
    calls = {"n": 0}

    def flaky(self, actions):
        calls["n"] += 1
        if calls["n"] == 20:
            raise KeyboardInterrupt
        return real_step(self, actions)

    monkeypatch.setattr(BatchedEnv, "step", flaky)
    out = tmp_path / "out" / "d.h5"
    with pytest.raises(KeyboardInterrupt):
        collect(CollectConfig(HOPPER, "amateur", "uniform", 8, chunk_steps=10), out,
                progress=False, ensemble=hopper_ens)
    assert list(out.parent.iterdir()) == []


def test_truncated_dataset_file_is_a_clear_error(tmp_path, hopper_ens):
    ds = _collect(tmp_path, hopper_ens, n=3, name="full.h5")
    data = (tmp_path / "full.h5").read_bytes()
    bad = tmp_path / "bad.h5"
    bad.write_bytes(data[: len(data) // 2])
    with pytest.raises(DatasetError, match="bad.h5"):
        load(bad)
    assert ds.n_traj == 3


def test_collect_rejects_an_ensemble_of_another_env(tmp_path, hopper_ens):
    with pytest.raises(ValueError, match="MO-Walker2d-v2"):
        collect(CollectConfig("MO-Walker2d-v2", "expert", "uniform", 2), tmp_path / "x.h5",
                progress=False, ensemble=hopper_ens)
