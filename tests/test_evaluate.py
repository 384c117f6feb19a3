"""Lattice evaluation (peda.evaluate): protocol, known-answer metrics, behaviour row, CLI."""

from __future__ import annotations

import json
import sys
import types

import numpy as np
import pytest
import torch

from peda import cli
from peda import evaluate as ev
from peda import results

torch.set_num_threads(1)


# --- scripted environments and policies ------------------------------------------------------
class LinearEnv:
    """A batched env whose reward is the action itself (plus a per-episode offset).

    Episode of slot i lasts ``lengths[i]`` steps (terminates) or ``max_episode_steps``
    (truncated); on its first step it also receives ``offset(seed)`` in every objective, so
    the per-episode returns are known exactly: ``sum_t a_t + offset(seed)``.
    """

    def __init__(self, env_id, num_envs, n_obj=2, max_episode_steps=10, lengths=None,
                 offset=lambda s: 0.0):
        self.env_id, self.num_envs, self.reward_dim = env_id, num_envs, n_obj
        self.act_dim, self.obs_dim = n_obj, 3
        self.max_episode_steps = max_episode_steps
        self.limit = np.full(num_envs, max_episode_steps) if lengths is None else np.asarray(lengths)
        self.offset = offset
        self.seeds_seen = None

    @property
    def done(self):
        return self.terminated | self.truncated

    def reset(self, seeds):
        self.seeds_seen = np.asarray(seeds).copy()
        self.t = np.zeros(self.num_envs, dtype=int)
        self.terminated = np.zeros(self.num_envs, bool)
        self.truncated = np.zeros(self.num_envs, bool)
        return self._obs()

    def _obs(self):
        return np.stack([self.t, self.seeds_seen % 1000, np.arange(self.num_envs)], 1).astype(float)

    def step(self, actions):
        active = ~self.done
        r = np.where(active[:, None], actions, 0.0)
        first = active & (self.t == 0)
        r[first] += np.array([self.offset(int(s)) for s in self.seeds_seen[first]])[:, None] \
            if first.any() else 0.0
        self.t[active] += 1
        self.terminated |= active & (self.t >= self.limit) & (self.limit < self.max_episode_steps)
        self.truncated |= active & ~self.terminated & (self.t >= self.max_episode_steps)
        return self._obs(), r, self.terminated.copy(), self.truncated.copy(), active


class PrefPolicy:
    """Acts with its preference (scaled): on LinearEnv the return is ``T * scale * w``."""

    method = "scripted"

    def __init__(self, env_id="MO-Swimmer-v2", n_obj=2, scale=1.0):
        self.env_id, self.n_obj, self.scale = env_id, n_obj, scale
        self.calls, self.live = [], []

    def reset(self, prefs, targets):
        self.prefs, self.targets = prefs.copy(), targets.copy()

    def act(self, obs, last_rewards, live=None):
        self.calls.append(last_rewards.copy())
        self.live.append(None if live is None else live.copy())
        return self.scale * self.prefs


# --- known answers ---------------------------------------------------------------------------
@pytest.mark.parametrize("d", [2, 4, 7])
def test_scripted_policy_known_metrics(d):
    """Returns T*w on the lattice of step 1/d: a straight front x + y = T whose HV,
    sparsity, expected utility and cardinality have closed forms."""
    T = 10
    prefs = ev.lattice(2, d)
    env = LinearEnv("MO-Swimmer-v2", len(prefs) * 2, max_episode_steps=T)
    res = ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", prefs, T * prefs, episodes=2,
                             progress=False, env=env)
    np.testing.assert_allclose(res.aggregated, T * prefs)
    m = res.metrics()
    # Staircase under the points (i T/d, T - i T/d): sum_i (T/d) * T (1 - i/d).
    assert m["hypervolume"] == pytest.approx(T ** 2 * (d - 1) / (2 * d))
    # d gaps of T/d in each of the 2 sorted objectives, |P| - 1 = d.
    assert m["sparsity"] == pytest.approx(2 * (T / d) ** 2 * d / d)
    # max over points of w . v is attained at an end of the segment: T * max(w).
    assert m["expected_utility"] == pytest.approx(T * prefs.max(axis=1).mean())
    assert m["cardinality"] == d + 1
    assert m["return_following_error"] == pytest.approx(0.0, abs=1e-12)
    assert m["mean_episode_length"] == T


def test_return_following_error_is_mean_weighted_gap():
    prefs = ev.lattice(2, 4)
    env = LinearEnv("MO-Swimmer-v2", len(prefs), max_episode_steps=5)
    # Targets 3 above the achieved return in each objective: w . (+3, +3) = 3 at every point.
    res = ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", prefs, 5 * prefs + 3, episodes=1,
                             progress=False, env=env)
    assert res.metrics()["return_following_error"] == pytest.approx(3.0)
    gaps = np.array([0.0, 1.0, -2.0, 4.0, 0.5])
    res.targets = res.aggregated + gaps[:, None]
    assert res.metrics()["return_following_error"] == pytest.approx(np.abs(gaps).mean())


@pytest.mark.parametrize("how", ["median", "mean"])
def test_aggregate_over_episodes_with_common_seeds(how):
    prefs = ev.lattice(2, 3)
    E, seed = 3, 11
    offset = lambda s: float(s % 97)  # noqa: E731 - a per-episode "random" return shift
    env = LinearEnv("MO-Swimmer-v2", len(prefs) * E, max_episode_steps=4, offset=offset)
    res = ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", prefs, None, episodes=E, seed=seed,
                             aggregate=how, progress=False, env=env)
    seeds = ev.reset_seeds(seed, E)
    # Episode e of every point starts from the same seed (common random numbers).
    np.testing.assert_array_equal(env.seeds_seen.reshape(len(prefs), E), np.tile(seeds, (len(prefs), 1)))
    offs = np.array([offset(int(s)) for s in seeds])
    assert len(set(offs)) == E  # the test needs distinct episodes
    expected = 4 * prefs + (np.median(offs) if how == "median" else offs.mean())
    np.testing.assert_allclose(res.aggregated, expected)
    np.testing.assert_allclose(res.returns[:, :, 0], 4 * prefs[:, :1] + offs[None, :])


class AdaptingPolicy(PrefPolicy):
    """Asks for two adaptation rounds; records the seeds of every round and what it is told."""

    adaptation_rounds = 2

    def __init__(self, env, **kw):
        super().__init__(**kw)
        self.env, self.observed, self.round_seeds = env, [], []

    def reset(self, prefs, targets):
        super().reset(prefs, targets)
        self.round_seeds.append(self.env.seeds_seen.copy())

    def observe_returns(self, returns):
        self.observed.append(np.asarray(returns).copy())


def test_adapting_policy_gets_its_rounds_on_other_seeds_before_the_measured_one():
    prefs = ev.lattice(2, 2)
    E, seed = 2, 5
    offset = lambda s: float(s % 89)  # noqa: E731
    env = LinearEnv("MO-Swimmer-v2", len(prefs) * E, max_episode_steps=3, offset=offset)
    pol = AdaptingPolicy(env)
    res = ev.evaluate_policy(pol, "MO-Swimmer-v2", prefs, None, episodes=E, seed=seed,
                             progress=False, env=env)
    assert len(pol.round_seeds) == 3 and len(pol.observed) == 2
    measured = np.tile(ev.reset_seeds(seed, E), len(prefs))
    np.testing.assert_array_equal(pol.round_seeds[-1], measured)
    for k in range(2):
        np.testing.assert_array_equal(pol.round_seeds[k],
                                      np.tile(ev.adaptation_seeds(seed, k, E), len(prefs)))
        assert not set(pol.round_seeds[k]) & set(measured)
        # each round's returns are that round's episodes
        offs = np.array([offset(int(s)) for s in pol.round_seeds[k]])
        np.testing.assert_allclose(pol.observed[k], 3 * np.repeat(prefs, E, 0) + offs[:, None])
    plain = ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", prefs, None, episodes=E, seed=seed,
                               progress=False, env=env)
    np.testing.assert_allclose(res.returns, plain.returns)


def test_reset_seeds_depend_on_seed_and_episode():
    a, b = ev.reset_seeds(0, 5), ev.reset_seeds(1, 5)
    assert len(set(a.tolist())) == 5 and not set(a.tolist()) & set(b.tolist())
    np.testing.assert_array_equal(ev.reset_seeds(0, 3), a[:3])


def test_finished_episodes_stop_counting_and_last_rewards():
    prefs = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0]])
    env = LinearEnv("MO-Swimmer-v2", 3, max_episode_steps=6, lengths=[2, 6, 4])
    pol = PrefPolicy()
    res = ev.evaluate_policy(pol, "MO-Swimmer-v2", prefs, None, episodes=1, progress=False, env=env)
    np.testing.assert_allclose(res.aggregated, prefs * np.array([[2], [6], [4]]))
    np.testing.assert_array_equal(res.lengths[:, 0], [2, 6, 4])
    np.testing.assert_array_equal(pol.calls[0], 0.0)  # nothing received before the first step
    np.testing.assert_allclose(pol.calls[1], prefs)  # then the previous step's raw reward
    np.testing.assert_allclose(pol.calls[3][0], 0.0)  # a finished episode receives nothing
    assert len(pol.calls) == 6  # one batched call per env step, stops when all are done
    # each call is told which episodes still run, so a policy may skip the finished ones
    want = [[t < n for n in (2, 6, 4)] for t in range(6)]
    np.testing.assert_array_equal(np.array(pol.live), want)


# --- real environments -----------------------------------------------------------------------
def _single_env_return(env_id, act_fn, seed, steps):
    from peda.envs import make

    env = make(env_id, max_episode_steps=steps)
    obs, _ = env.reset(seed=int(seed))
    G = np.zeros(env.unwrapped.reward_dim)
    while True:
        obs, r, term, trunc, _ = env.step(act_fn(obs))
        G += r
        if term or trunc:
            return G


def test_lockstep_matches_single_env_rollouts():
    """The batched evaluator equals independent single-env roll-outs with the same seeds."""
    env_id, steps, E = "MO-Swimmer-v2", 60, 2

    class Sine:
        env_id, n_obj, method = "MO-Swimmer-v2", 2, "sine"

        def reset(self, prefs, targets):
            self.w = prefs[:, :1]

        def act(self, obs, last, live=None):
            return np.concatenate([np.sin(3 * obs[:, :1] + self.w), 2 * self.w - 1], 1)

    prefs = ev.lattice(2, 2)
    res = ev.evaluate_policy(Sine(), env_id, prefs, None, episodes=E, seed=5, progress=False,
                             max_episode_steps=steps)
    seeds = ev.reset_seeds(5, E)
    for p, w in enumerate(prefs):
        for e in range(E):
            G = _single_env_return(env_id, lambda o: np.array(
                [np.sin(3 * o[0] + w[0]), 2 * w[0] - 1]), seeds[e], steps)
            np.testing.assert_allclose(res.returns[p, e], G, rtol=1e-9, atol=1e-9)
    # The policy depends on the preference, so the points differ.
    assert not np.allclose(res.aggregated[0], res.aggregated[-1])


@pytest.fixture(scope="module")
def swimmer_ens():
    sys.path.insert(0, str(__import__("pathlib").Path(__file__).parent))
    from conftest import make_tiny_ensemble

    return make_tiny_ensemble("MO-Swimmer-v2", n_policies=3, seed=1, episodes=1)


def test_behavior_expert_is_closest_policy_rollout(swimmer_ens):
    from peda.behavior.policy import rowwise_act

    ens, steps = swimmer_ens, 50
    prefs = ev.lattice(2, 3)
    res = ev.evaluate_behavior(ens, "expert", prefs, episodes=1, seed=2, progress=False,
                               max_episode_steps=steps)
    ids = ens.select(prefs)
    np.testing.assert_allclose(res.targets, ens.G[ids])  # conditioned on the recorded G
    seed = ev.reset_seeds(2, 1)[0]
    for p in range(len(prefs)):
        G = _single_env_return("MO-Swimmer-v2",
                               lambda o: np.clip(rowwise_act(ens, o[None], [ids[p]])[0], -1, 1),
                               seed, steps)
        np.testing.assert_allclose(res.returns[p, 0], G, rtol=1e-9, atol=1e-9)


def test_behavior_amateur_is_seeded_and_noisy(swimmer_ens):
    prefs = ev.lattice(2, 2)
    kw = dict(episodes=2, progress=False, max_episode_steps=40)
    a = ev.evaluate_behavior(swimmer_ens, "amateur", prefs, seed=0, **kw)
    b = ev.evaluate_behavior(swimmer_ens, "amateur", prefs, seed=0, **kw)
    c = ev.evaluate_behavior(swimmer_ens, "amateur", prefs, seed=1, **kw)
    x = ev.evaluate_behavior(swimmer_ens, "expert", prefs, seed=0, **kw)
    np.testing.assert_array_equal(a.returns, b.returns)
    assert not np.allclose(a.returns, c.returns)
    assert not np.allclose(a.returns, x.returns)


def test_behavior_policy_applies_the_dataset_action_rule(swimmer_ens):
    """The B row acts like the collector: ActionRule on the unclipped closest-policy action."""
    from peda.behavior.policy import BEHAVIOR_NOISE_TAG, ActionRule, BehaviorPolicy, rowwise_act

    ens = swimmer_ens
    prefs = ev.lattice(2, 4)
    obs = np.random.default_rng(0).normal(size=(len(prefs), ens.obs_dim))
    ids = ens.select(prefs)
    for quality in ("expert", "amateur"):
        pol = BehaviorPolicy(ens, quality, seed=4)
        pol.reset(prefs, None)
        a1, a2 = pol.act(obs), pol.act(obs)
        rule = ActionRule(ens.env_id, quality)
        rng = np.random.default_rng(np.random.SeedSequence([BEHAVIOR_NOISE_TAG, 4]))
        expert = rowwise_act(ens, obs, ids)
        noise = rng if quality == "amateur" else None
        np.testing.assert_allclose(a1, rule(expert, noise))
        np.testing.assert_allclose(a2, rule(expert, noise))
        assert np.abs(a1).max() <= 1.0
    assert not np.allclose(a1, a2)  # amateur noise is fresh each step


# --- bad input -------------------------------------------------------------------------------
def test_policy_of_another_environment_is_refused():
    prefs = ev.lattice(2, 2)
    with pytest.raises(ev.EvaluationError, match="trained on MO-Hopper-v2, not on the requested MO-Swimmer-v2"):
        ev.evaluate_policy(PrefPolicy("MO-Hopper-v2"), "MO-Swimmer-v2", prefs, progress=False)


def test_bad_lattice_and_shapes():
    with pytest.raises(ev.EvaluationError, match="empty preference lattice"):
        ev.lattice(2, 0)
    with pytest.raises(ev.EvaluationError, match="empty preference lattice"):
        ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", np.zeros((0, 2)), progress=False)
    with pytest.raises(ev.EvaluationError, match="targets must have the shape"):
        ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", ev.lattice(2, 2), np.zeros((2, 2)),
                           progress=False)
    with pytest.raises(ev.EvaluationError, match="3 objectives"):
        ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", ev.lattice(3, 2), progress=False)
    with pytest.raises(ev.EvaluationError, match="unknown aggregate"):
        ev.evaluate_policy(PrefPolicy(), "MO-Swimmer-v2", ev.lattice(2, 2), aggregate="max")
    assert len(ev.lattice(2)) == 501 and len(ev.lattice(3)) == 325


def test_non_finite_actions_are_reported():
    class NaN(PrefPolicy):
        def act(self, obs, last, live=None):
            return np.full_like(self.prefs, np.nan)

    env = LinearEnv("MO-Swimmer-v2", 3, max_episode_steps=3)
    with pytest.raises(ev.EvaluationError, match="non-finite actions at step 0"):
        ev.evaluate_policy(NaN(), "MO-Swimmer-v2", ev.lattice(2, 2), episodes=1,
                           progress=False, env=env)


def test_missing_and_corrupt_results(tmp_path):
    with pytest.raises(FileNotFoundError, match="evaluation result not found: .*seed0.json"):
        results.load_result(tmp_path / "seed0.json")
    (tmp_path / "bad.json").write_text("{nope")
    with pytest.raises(ev.EvaluationError, match="corrupt evaluation result"):
        results.load_result(tmp_path / "bad.json")


# --- result files ----------------------------------------------------------------------------
def test_result_roundtrip_and_reproducible_bytes(tmp_path, swimmer_ens):
    prefs = ev.lattice(2, 2)
    paths = []
    for k in range(2):
        res = ev.evaluate_behavior(swimmer_ens, "amateur", prefs, episodes=2, seed=3,
                                   progress=False, max_episode_steps=20)
        paths.append(results.write_result(tmp_path / f"r{k}.json", res, method="behavior",
                                     dataset="d", seed=None))
    a, b = (results.npz_path(p).read_bytes() for p in paths)
    assert a == b  # same seed, same inputs -> the same artifact
    rec, arr = results.load_result(paths[0])
    assert rec["n_points"] == 3 and rec["episodes"] == 2 and rec["aggregate"] == "median"
    assert all(isinstance(v, (int, float)) for v in rec["metrics"].values())
    np.testing.assert_allclose(arr["aggregated"], np.median(arr["returns"], axis=1))
    assert arr["returns"].shape == (3, 2, 2) and arr["targets"].shape == (3, 2)
    assert rec["metrics"]["hypervolume"] == pytest.approx(
        __import__("peda.metrics", fromlist=["x"]).hypervolume(arr["aggregated"]))


# --- command line ----------------------------------------------------------------------------
def main(argv):
    """``peda`` with only this stage's subcommands (other stages may be mid-development)."""
    saved = cli.STAGE_MODULES
    cli.STAGE_MODULES = ["peda.evaluate"]
    try:
        return cli.main(argv)
    finally:
        cli.STAGE_MODULES = saved


def _tiny_dataset(path, env_id="MO-Swimmer-v2", quality="expert"):
    from peda.datasets import Dataset, save

    rng = np.random.default_rng(0)
    n, T, od, ad = 4, 3, 8, 2
    rr = rng.uniform(0, 5, size=(n * T, 2))
    returns = rr.reshape(n, T, 2).sum(1)
    w = rng.dirichlet([1, 1], size=n)
    ds = Dataset(env_id, rng.normal(size=(n * T, od)).astype(np.float32),
                 rng.uniform(-1, 1, (n * T, ad)).astype(np.float32), rr,
                 np.zeros(n * T, bool), np.zeros(n * T, bool), w, returns,
                 np.full(n, T, np.int64), np.arange(0, n * T, T, dtype=np.int64),
                 np.zeros(n, np.int64), np.arange(n, dtype=np.int64),
                 np.zeros((n, od), np.float32), {"quality": quality, "env": env_id})
    save(ds, path)
    return returns, w


def test_cli_evaluate_behavior(tmp_path, tiny_behavior_root, capsys):
    root = tiny_behavior_root("MO-Swimmer-v2", n_policies=2, seed=0)
    h5 = tmp_path / "MO-Swimmer-v2_4_expert_uniform.h5"
    returns, w = _tiny_dataset(h5)
    out = tmp_path / "eval" / "behavior" / "MO-Swimmer-v2_4_expert_uniform.json"
    rc = main(["evaluate-behavior", "--env", "MO-Swimmer-v2", "--quality", "expert", "--out",
               str(out), "--behavior-dir", str(root), "--dataset", str(h5), "--divisions", "2",
               "--episodes", "1", "--no-progress"])
    assert rc == 0
    rec, arr = results.load_result(out)
    from peda.metrics import hypervolume

    assert rec["method"] == "behavior" and rec["dataset"] == h5.stem and rec["seed"] is None
    assert rec["metrics"]["dataset_hypervolume"] == pytest.approx(hypervolume(returns))
    ds = rec["dataset_returns"]
    np.testing.assert_allclose(ds["return_min"], returns.min(0))
    assert ds["weighted_return_max"] == pytest.approx((w * returns).sum(1).max())
    assert len(rec["region"]["lo"]) == 2 and rec["provenance"]["config"]["divisions"] == 2
    assert arr["prefs"].shape == (3, 2)
    # Another environment's dataset, a missing ensemble: one-line errors, exit 2.
    capsys.readouterr()
    rc = main(["evaluate-behavior", "--env", "MO-Hopper-v2", "--quality", "expert", "--out",
               str(out), "--behavior-dir", str(root), "--divisions", "2", "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "ensemble file missing" in err and len(err.strip().splitlines()) == 1
    rc = main(["evaluate-behavior", "--env", "MO-Swimmer-v2", "--quality", "amateur", "--out",
               str(out), "--behavior-dir", str(root), "--dataset", str(h5), "--divisions", "2",
               "--no-progress"])
    err = capsys.readouterr().err
    assert rc == 2 and "is expert data, not amateur" in err


@pytest.fixture
def stub_methods(monkeypatch):
    """A ``peda.methods`` stand-in with the documented ``load_policy`` contract."""
    methods = types.ModuleType("peda.methods")

    class Policy(PrefPolicy):
        method = "modt_p"

        def act(self, obs, last, live=None):
            # Swimmer: speed follows the first preference component.
            return np.concatenate([np.sin(obs[:, :1]) * self.prefs[:, :1],
                                   np.full_like(self.prefs[:, :1], self.prefs[0, 0])], 1)

    def load_policy(path, device="cpu"):
        meta = json.loads((path / "policy.json").read_text())
        return Policy(meta["env_id"])

    methods.load_policy = load_policy
    monkeypatch.setitem(sys.modules, "peda.methods", methods)
    return methods


def test_cli_evaluate_with_recorded_rtg(tmp_path, stub_methods, capsys):
    pdir = tmp_path / "models" / "modt_p" / "MO-Swimmer-v2_4_expert_uniform" / "seed2"
    pdir.mkdir(parents=True)
    from peda.rtg import RTGRegressor

    w = np.random.default_rng(0).dirichlet([1, 1], size=20)
    G = w @ np.array([[30.0, 100.0], [5.0, 140.0]])
    RTGRegressor.fit(w, G, env_id="MO-Swimmer-v2").save(tmp_path / "rtg.json")
    RTGRegressor.fit(w, G, env_id="MO-Hopper-v2").save(tmp_path / "rtg_hopper.json")
    (pdir / "policy.json").write_text(json.dumps({"env_id": "MO-Swimmer-v2", "method": "modt_p",
                                                  "rtg_path": str(tmp_path / "rtg.json")}))
    out = tmp_path / "seed2.json"
    rc = main(["evaluate", "--policy", str(pdir), "--out", str(out), "--divisions", "2",
               "--episodes", "2", "--no-progress"])
    assert rc == 0
    rec, arr = results.load_result(out)
    assert rec["method"] == "modt_p" and rec["seed"] == 2
    assert rec["dataset"] == "MO-Swimmer-v2_4_expert_uniform"
    np.testing.assert_allclose(arr["targets"], arr["prefs"] @ np.array([[30.0, 100.0], [5.0, 140.0]]))
    assert arr["returns"].shape == (3, 2, 2)
    capsys.readouterr()

    def kept():  # the good result above, bytes and mtime: every refusal below leaves it
        return [(p.read_bytes(), p.stat().st_mtime_ns) for p in (out, out.with_suffix(".npz"))]

    before = kept()

    def refused(argv, msg):
        assert main(argv) == 2
        err = capsys.readouterr().err.strip()
        assert msg in err and len(err.splitlines()) == 1, err
        assert kept() == before
        assert sorted(p.name for p in out.parent.glob(".*")) == []  # no temporary file

    refused(["evaluate", "--policy", str(pdir), "--out", str(out), "--divisions", "2",
             "--rtg", str(tmp_path / "rtg_hopper.json"), "--no-progress"],
            "is for MO-Hopper-v2, the policy for MO-Swimmer-v2")
    refused(["evaluate", "--policy", str(tmp_path / "nowhere"), "--out", str(out)],
            "policy artifact not found")
    refused(["evaluate", "--policy", str(pdir), "--out", str(out), "--divisions", "0"],
            "empty preference lattice")


@pytest.mark.slow
def test_cli_evaluate_real_artifact(tmp_path):
    """End to end on a real (one-step) MORvS(P) artifact with its embedded RTG regressor."""
    from peda.datasets import load
    from peda.rtg import RTGRegressor
    from peda.train import Trainer

    h5 = tmp_path / "MO-Swimmer-v2_4_expert_uniform.h5"
    _tiny_dataset(h5)
    ds = load(h5)
    reg = RTGRegressor.fit(ds.preferences, ds.returns, env_id="MO-Swimmer-v2")
    pdir = tmp_path / "models" / "morvs_p" / h5.stem / "seed0"
    Trainer("morvs_p", ds, reg, 0, pdir, ["steps=1"], "cpu", 1, False, False).run()
    out = tmp_path / "eval" / "morvs_p" / h5.stem / "seed0.json"
    rc = main(["evaluate", "--policy", str(pdir), "--out", str(out), "--divisions", "2",
               "--episodes", "1", "--no-progress"])
    assert rc == 0
    rec, arr = results.load_result(out)
    assert (rec["method"], rec["env_id"], rec["seed"], rec["dataset"]) == \
        ("morvs_p", "MO-Swimmer-v2", 0, h5.stem)
    np.testing.assert_allclose(arr["targets"], reg.predict(arr["prefs"]))
    assert arr["lengths"].min() == 500  # Swimmer never terminates


def test_seeds_evaluated_together_give_each_seed_its_solo_result(tmp_path, capsys):
    """One roll-out of three seeds' policies writes, per seed, the bytes a solo evaluation
    writes (each policy sees exactly its own rows)."""
    from peda import results
    from peda.datasets import load
    from peda.rtg import RTGRegressor
    from peda.training.seeds import train_seeds

    h5 = tmp_path / "MO-Swimmer-v2_4_expert_uniform.h5"
    _tiny_dataset(h5)
    ds = load(h5)
    reg = RTGRegressor.fit(ds.preferences, ds.returns, env_id="MO-Swimmer-v2")
    dirs = train_seeds("morvs_p", ds, reg, [0, 1, 2], str(tmp_path / "m" / "seed{seed}"),
                       overrides=["steps=3"], device="cpu", threads=1, progress=False)
    common = ["--divisions", "1", "--episodes", "2", "--no-progress"]
    together = [tmp_path / "together" / f"seed{s}.json" for s in range(3)]
    assert main(["evaluate", "--policy", *map(str, dirs), "--out", *map(str, together),
                 *common]) == 0
    for s, d in enumerate(dirs):
        alone = tmp_path / "alone" / f"seed{s}.json"
        assert main(["evaluate", "--policy", str(d), "--out", str(alone), *common]) == 0
        assert results.npz_path(alone).read_bytes() == results.npz_path(together[s]).read_bytes()
        rec = results.load_result(together[s], arrays=False)[0]
        assert rec["seed"] == s and rec["n_points"] == 2 and rec["episodes"] == 2
    r0, r1 = (results.load_result(together[s])[1]["returns"] for s in (0, 1))
    assert not np.array_equal(r0, r1)  # each block is its own seed's policy
    capsys.readouterr()
    assert main(["evaluate", "--policy", *map(str, dirs), "--out", str(together[0]),
                 *common]) == 2
    assert "3 --policy but 1 --out" in capsys.readouterr().err


def _tiny_modt_p(tmp_path, seeds):
    """MODT(P) artifacts of ``seeds``, trained 2 steps on a tiny Swimmer dataset."""
    from peda.datasets import load
    from peda.rtg import RTGRegressor
    from peda.training.seeds import train_seeds

    h5 = tmp_path / "MO-Swimmer-v2_4_expert_uniform.h5"
    _tiny_dataset(h5)
    ds = load(h5)
    reg = RTGRegressor.fit(ds.preferences, ds.returns, env_id="MO-Swimmer-v2")
    return train_seeds("modt_p", ds, reg, seeds, str(tmp_path / "m" / "seed{seed}"),
                       overrides=["steps=2"], device="cpu", threads=1, progress=False)


def test_precision_bf16_is_recorded_and_seeds_together_stay_solo(tmp_path, capsys):
    """``--precision bf16`` runs the transformer's forward pass under bf16 autocast: the
    result records it, and several seeds rolled out together still give each its solo
    bytes; ``trained`` keeps a float32-trained artifact in float32."""
    from peda import results
    from peda.evaluate import evaluate_seeds

    dirs = _tiny_modt_p(tmp_path, [0, 1])
    common = ["--divisions", "1", "--episodes", "1", "--no-progress"]
    outs = {}
    for precision in ("trained", "bf16"):
        outs[precision] = [tmp_path / precision / f"seed{s}.json" for s in range(2)]
        assert main(["evaluate", "--policy", *map(str, dirs), "--out",
                     *map(str, outs[precision]), "--precision", precision, *common]) == 0
        for out in outs[precision]:
            rec = results.load_result(out, arrays=False)[0]
            assert rec["provenance"]["config"]["bf16"] is (precision == "bf16")
    alone = tmp_path / "alone" / "seed1.json"
    assert main(["evaluate", "--policy", str(dirs[1]), "--out", str(alone), "--precision",
                 "bf16", *common]) == 0
    assert results.npz_path(alone).read_bytes() == \
        results.npz_path(outs["bf16"][1]).read_bytes()
    capsys.readouterr()
    with pytest.raises(ev.EvaluationError, match="unknown precision 'fp16'"):
        evaluate_seeds(dirs[:1], [tmp_path / "x.json"], divisions=1, episodes=1,
                       precision="fp16", progress=False)


@pytest.mark.parametrize("native", [False, True])
def test_precision_auto_is_bf16_only_where_the_hardware_has_it(tmp_path, monkeypatch,
                                                              native):
    """``--precision auto`` acts under bf16 where :func:`native_bf16` says the hardware
    multiplies bf16 natively and in float32 elsewhere: the same bytes as naming that
    precision, and the result records which ran."""
    from peda import results

    d = _tiny_modt_p(tmp_path, [0])[0]
    monkeypatch.setattr(ev, "native_bf16", lambda device="cpu": native)
    common = ["--divisions", "1", "--episodes", "1", "--no-progress", "--policy", str(d)]
    auto, named = tmp_path / "auto.json", tmp_path / "named.json"
    assert main(["evaluate", "--out", str(auto), "--precision", "auto", *common]) == 0
    assert main(["evaluate", "--out", str(named), "--precision",
                 "bf16" if native else "fp32", *common]) == 0
    assert results.load_result(auto, arrays=False)[0]["provenance"]["config"]["bf16"] is native
    assert results.npz_path(auto).read_bytes() == results.npz_path(named).read_bytes()


def test_transformer_acts_on_the_live_rows_only(tmp_path):
    """``act(..., live)``: MODT runs its transformer on the episodes still running; their
    actions are those of acting on every row (to rounding: fewer rows may change the matmul
    blocking), the finished rows get finite actions, and the mask is checked."""
    from peda.methods import load_policy

    d = _tiny_modt_p(tmp_path, [0])[0]
    full, some = load_policy(d), load_policy(d)
    rng = np.random.default_rng(0)
    B = 6
    prefs = rng.dirichlet([1, 1], B)
    targets = prefs * 50.0
    full.reset(prefs, targets)
    some.reset(prefs, targets)
    live = np.ones(B, bool)
    last = np.zeros((B, 2))
    for t in range(8):
        if t in (2, 5):
            live[[t - 2, t]] = False  # episodes end and never restart
        obs = rng.normal(size=(B, full.obs_dim))
        a_full, a_some = full.act(obs, last, None), some.act(obs, last, live.copy())
        np.testing.assert_allclose(a_some[live], a_full[live], rtol=1e-5, atol=1e-6)
        assert np.isfinite(a_some).all()
        last = rng.normal(size=(B, 2))
    with pytest.raises(ValueError, match=r"live must be a bool mask of shape \(6,\)"):
        some.act(obs, last, np.ones(5, bool))
    with pytest.raises(ValueError, match="live must be a bool mask"):
        some.act(obs, last, np.ones(B))
    none_live = some.act(obs, last, np.zeros(B, bool))
    assert none_live.shape == (B, full.act_dim) and np.isfinite(none_live).all()


def test_native_bf16_reads_the_cpu_capabilities(monkeypatch):
    import torch

    for amx, avx512_bf16 in ((False, False), (True, False), (False, True)):
        monkeypatch.setattr(torch.cpu, "_is_amx_tile_supported", lambda v=amx: v)
        monkeypatch.setattr(torch.cpu, "_is_avx512_bf16_supported", lambda v=avx512_bf16: v)
        assert ev.native_bf16("cpu") is (amx or avx512_bf16)


def test_return_following_corr_is_the_mean_per_objective_correlation():
    """``return_following_corr``: per objective, Pearson r over the points of the targets and
    the achieved returns, averaged; an objective constant on either side is left out, NaN
    when all are."""
    from peda.evaluate import return_following_corr

    w = np.array([[1.0, 0.0], [0.5, 0.5], [0.0, 1.0], [0.25, 0.75]])
    g = np.array([[10.0, 0.0], [4.0, 6.0], [0.0, 2.0], [3.0, 5.0]])
    assert return_following_corr(w, 2 * g + 1.0, g) == pytest.approx(1.0)
    G = g.copy()
    G[:, 0] = -g[:, 0]
    r1 = np.corrcoef(g[:, 1], G[:, 1])[0, 1]
    assert return_following_corr(w, G, g) == pytest.approx((-1.0 + r1) / 2)
    G[:, 1] = 7.0                                   # objective 1 constant: left out
    assert return_following_corr(w, G, g) == pytest.approx(-1.0)
    assert np.isnan(return_following_corr(w, np.full((4, 2), 5.0), g))
