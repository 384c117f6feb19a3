"""The eight PEDA methods behind one interface: shapes, learning, round trips, conditioning,
auto-discovery of a new method (docs/methods.md)."""

from __future__ import annotations


import numpy as np
import pytest
import torch

from peda.datasets import Dataset
from peda.methods import METHODS, get_method, load_policy

torch.set_num_threads(1)

#: Every registered method (the registry is the one list of methods).
ALL = list(METHODS)
PAPER_EIGHT = ["modt_p", "modt", "morvs_p", "morvs", "bc_p", "bc", "cql_p", "cql"]
#: Tiny sizes so every method trains in well under a second per hundred steps.
TINY = {
    "dt": {"hidden": "32", "n_inner": "64", "context": "5", "eval_context": "5", "n_layer": "2",
           "batch_size": "32", "warmup_steps": "10", "lr": "3e-3", "dropout": "0"},
    "mlp": {"hidden": "64", "n_layer": "2", "batch_size": "64", "lr": "3e-3", "dropout": "0",
            "warmup_steps": "10"},
    "cql": {"hidden": "32", "n_layer": "2", "batch_size": "32", "n_action_samples": "2",
            "bc_steps": "10"},
}


def tiny(method: str, steps: int, **extra) -> dict:
    module = get_method(method).module.rsplit(".", 1)[-1]
    fam = module if module in ("dt", "cql") else "mlp"
    o = dict(TINY[fam], steps=str(steps), log_every="10")
    if method.startswith("morvs"):
        o.pop("warmup_steps")
    if method.startswith("bc"):
        o["context"] = "3"
    o.update({k: str(v) for k, v in extra.items()})
    return o


def expert_action(obs, prefs, act_high):
    """A smooth preference-dependent expert: what BC(P) should learn to imitate."""
    W = np.random.default_rng(123).normal(size=(obs.shape[1] + prefs.shape[1], act_high.shape[0]))
    x = np.concatenate([obs, 3 * prefs], axis=1)
    return (act_high * np.tanh(x @ W / np.sqrt(x.shape[1]))).astype(np.float32)


def synthetic_dataset(env_id: str = "MO-Hopper-v2", n_traj: int = 12, T: int = 40,
                      seed: int = 0) -> Dataset:
    """Trajectories of ``env_id``'s shapes: random states, the :func:`expert_action`,
    rewards that grow with the preference of their objective; varying lengths."""
    from peda.envs import get_task
    from peda.methods.data import env_action_bounds

    task = get_task(env_id)
    _, high = env_action_bounds(env_id)
    rng = np.random.default_rng(seed)
    prefs = rng.dirichlet(np.ones(task.n_obj), size=n_traj)
    lengths = rng.integers(T // 2, T + 1, size=n_traj).astype(np.int64)
    N = int(lengths.sum())
    traj = np.repeat(np.arange(n_traj), lengths)
    obs = rng.normal(size=(N, task.obs_dim)).astype(np.float32)
    act = expert_action(obs, prefs[traj], high)
    rew = 2 * prefs[traj] + 0.1 * rng.normal(size=(N, task.n_obj))
    starts = np.concatenate([[0], np.cumsum(lengths)[:-1]]).astype(np.int64)
    term = np.zeros(N, bool)
    term[starts + lengths - 1] = lengths < T
    timeouts = np.zeros(N, bool)
    timeouts[starts + lengths - 1] = lengths == T
    return Dataset(env_id, obs, act, rew, term, timeouts, prefs,
                   np.add.reduceat(rew, starts, axis=0), lengths, starts,
                   np.zeros(n_traj, np.int64), np.arange(n_traj, dtype=np.int64),
                   rng.normal(size=(n_traj, task.obs_dim)).astype(np.float32), {})


@pytest.fixture(scope="module")
def ds():
    return synthetic_dataset()


@pytest.fixture(scope="module")
def rtg(ds):
    from peda.rtg import RTGRegressor

    return RTGRegressor.fit(ds.preferences, ds.returns, env_id=ds.env_id)


def _train(method, ds, rtg, out, steps, seed=0, **extra):
    from peda.train import Trainer

    t = Trainer(method, ds, rtg, seed, out, tiny(method, steps, **extra), progress=False,
                device="cpu")
    t.run()
    return t


def _log(out):
    import csv

    with open(out / "train_log.csv") as f:
        return list(csv.DictReader(f))


def test_registry_has_the_papers_eight_methods():
    assert set(PAPER_EIGHT) <= set(METHODS)
    names = {m: get_method(m).display for m in PAPER_EIGHT}
    assert names["modt_p"] == "MODT(P)" and names["cql"] == "CQL"
    # Twins are one family in two configurations, not copies.
    for p, u in (("modt_p", "modt"), ("morvs_p", "morvs"), ("bc_p", "bc"), ("cql_p", "cql")):
        assert get_method(p).learner_cls is get_method(u).learner_cls
        assert get_method(p).fixed == {"use_pref": True}
        assert get_method(u).fixed == {"use_pref": False}
    with pytest.raises(ValueError, match="unknown method 'nope'.*modt_p"):
        get_method("nope")


def test_config_dataclass_defaults_carry_appendix_e():
    c = get_method("modt_p").make_config()
    assert (c.batch_size, c.hidden, c.n_layer, c.dropout, c.lr, c.weight_decay) == \
        (64, 512, 3, 0.1, 1e-4, 1e-3)
    assert (c.warmup_steps, c.n_head, c.n_inner, c.context, c.max_timestep, c.grad_clip) == \
        (10_000, 1, 2048, 20, 500, 0.25)
    b = get_method("bc_p").make_config()
    assert (b.warmup_steps, b.context, b.steps) == (4000, 20, 200_000)
    r = get_method("morvs").make_config()
    assert (r.warmup_steps, r.steps, r.use_pref) == (0, 200_000, False)


def test_overrides_are_typed_and_unknown_or_fixed_keys_are_errors():
    spec = get_method("modt_p")
    c = spec.make_config(["steps=2e3", "bf16=false", "lr=0.5"])
    assert c.steps == 2000 and c.bf16 is False and c.lr == 0.5
    with pytest.raises(ValueError, match="unknown config key 'hiden'.*valid keys:.*hidden"):
        spec.make_config(["hiden=3"])
    with pytest.raises(ValueError, match="cannot read 'maybe' as bool"):
        spec.make_config(["bf16=maybe"])
    with pytest.raises(ValueError, match="fixed"):
        spec.make_config(["use_pref=false"])
    with pytest.raises(ValueError, match="eval_context"):
        spec.make_config(["eval_context=50"])
    with pytest.raises(ValueError, match="key=value"):
        spec.make_config(["steps"])


@pytest.mark.parametrize("method,overrides,key,message", [
    ("modt_p", ["hiden=3"], "hiden", "unknown config key 'hiden' for method modt_p; "),
    ("modt_p", ["bf16=maybe"], "bf16", "config key 'bf16': cannot read 'maybe' as bool"),
    ("modt_p", ["use_pref=false"], "use_pref", "config key 'use_pref' is fixed to True"),
    ("modt_p", ["eval_context=50"], "eval_context", "config eval_context must be in [1, "),
    ("modt_p", ["activation=tanh"], "activation", "config activation must be one of relu"),
    ("bc_p", ["dropout=1"], "dropout", "config dropout must be in [0, 1), got 1.0"),
    ("cql_p", ["critic_lr=0"], "critic_lr", "config critic_lr must be in (0, 1], got 0.0"),
    # Every float field finite (NaN passes every `<` / `>` check), every rate in (0, 1].
    ("modt_p", ["lr=nan"], "lr", "config lr must be a finite number, got nan"),
    ("bc_p", ["weight_decay=nan"], "weight_decay", "config weight_decay must be a finite"),
    ("bc_p", ["weight_decay=2"], "weight_decay", "config weight_decay must be in [0, 1], got 2.0"),
    ("bc_p", ["lr=5"], "lr", "config lr must be in (0, 1], got 5.0"),
    ("cql_p", ["alpha_lr=-inf"], "alpha_lr", "config alpha_lr must be a finite number"),
    ("cql_p", ["cql_alpha=-1"], "cql_alpha", "config cql_alpha must be >= 0, got -1.0"),
    ("cql_p", ["tau=nan"], "tau", "config tau must be a finite number"),
    ("prmorl", ["adapt_lr=20"], "adapt_lr", "config adapt_lr must be in (0, 1], got 20.0"),
    ("prmorl", ["policy_noise=inf"], "policy_noise", "config policy_noise must be a finite"),
    ("modt_p", ["rtg_scale=nan"], "rtg_scale", "config rtg_scale must be a finite number"),
    ("modt_p", ["grad_clip=inf"], "grad_clip", "config grad_clip must be a finite number"),
])
def test_a_bad_config_value_carries_its_key(method, overrides, key, message):
    # The workflow's check names the config entry that set the key from e.key, not the text.
    from peda.errors import ConfigKeyError

    with pytest.raises(ConfigKeyError) as e:
        get_method(method).make_config(overrides)
    assert e.value.key == key and str(e.value).startswith(message)
    assert isinstance(e.value, ValueError)          # what `peda train` reports in one line


@pytest.mark.parametrize("sets", [{}, {"hidden": 64, "n_inner": 256}])
def test_modt_activation_is_relu_by_default_and_a_validated_field(sets, ds):
    from peda.methods.dt import DecisionTransformer, DTConfig

    spec = get_method("modt_p")

    def block_activations(cfg):
        net = DecisionTransformer(cfg, ds.obs_dim, ds.act_dim, ds.n_obj)
        return {type(m) for blk in net.blocks for m in blk.mlp if not isinstance(
            m, (torch.nn.Linear, torch.nn.Dropout))}

    cfg = spec.make_config(sets)
    assert cfg.activation == "relu"
    assert block_activations(cfg) == {torch.nn.ReLU}
    gelu = spec.make_config({**sets, "activation": "gelu"})
    assert block_activations(gelu) == {torch.nn.GELU}
    with pytest.raises(ValueError, match="config activation must be one of relu, gelu; got 'tanh'"):
        spec.make_config({**sets, "activation": "tanh"})
    assert DTConfig.from_dict(gelu.to_dict()) == gelu


def test_rvs_orthogonal_init_is_the_authors_and_default_is_torchs():
    spec = get_method("morvs_p")
    from peda.methods.rvs import rvs_net

    cfg = spec.make_config(["init=orthogonal"])
    net = rvs_net(cfg, 11, 3, 2)
    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    for lin in linears[:-1]:  # hidden layers: orthogonal with gain sqrt 2, zero bias
        W = lin.weight.detach().double()
        rows, cols = W.shape
        gram = W @ W.T if rows <= cols else W.T @ W
        torch.testing.assert_close(gram, 2 * torch.eye(min(rows, cols), dtype=torch.float64),
                                   atol=1e-5, rtol=0)
        assert (lin.bias == 0).all()
    assert (linears[-1].bias != 0).any()  # the output layer keeps PyTorch's default
    default = rvs_net(spec.make_config(), 11, 3, 2)
    assert all((m.bias != 0).any() for m in default if isinstance(m, torch.nn.Linear))
    with pytest.raises(ValueError, match="config init must be one of torch, orthogonal"):
        spec.make_config(["init=xavier"])
    with pytest.raises(ValueError, match="config avg_rtg_steps must be one of horizon, remaining"):
        spec.make_config(["avg_rtg_steps=500"])
    for key in ("state_norm", "reward_norm"):
        with pytest.raises(ValueError, match=f"config {key} must be one of"):
            get_method("bc_p").make_config([f"{key}=none"])


def test_rvs_training_average_over_the_horizon_or_the_steps_left(ds, rtg, tmp_path):
    """On a trajectory that terminated early the two averages differ by the ratio of the
    steps left; the learner's input carries exactly that average, weighted by w."""
    from peda.methods.data import HORIZON
    from peda.train import Trainer

    for choice in ("horizon", "remaining"):
        t = Trainer("morvs_p", ds, rtg, 0, tmp_path / choice,
                    tiny("morvs_p", 1, avg_rtg_steps=choice), progress=False, device="cpu")
        learner = t.spec.learner_cls(t.cfg, t.data, "cpu")
        d = t.data
        gen = torch.Generator().manual_seed(0)
        i = d.random_steps(t.cfg.batch_size, gen)
        x = learner.sample(torch.Generator().manual_seed(0))["x"]
        n = (d.end[i] - i) if choice == "remaining" else (HORIZON - d.t[i])
        assert (d.end[i] - d.start[i] < HORIZON).any()  # some sampled trajectories ended early
        torch.testing.assert_close(x[:, -ds.n_obj:], d.rtg[i] / n[:, None] * d.pref[i])


def _shipped_sha(env_id):
    import json
    from pathlib import Path

    root = Path(__file__).resolve().parents[1] / "data" / "behavior"
    return root, json.loads((root / env_id / "ensemble.json").read_text())["policies_sha256"]


def test_state_and_reward_normalisation_choices_reach_the_artifact(ds, rtg, tmp_path,
                                                                   monkeypatch):
    import dataclasses

    from peda.behavior.ensemble import load_ensemble
    from peda.methods.data import REWARD_SCALE

    root, sha = _shipped_sha(ds.env_id)
    monkeypatch.chdir(root.parents[1])  # the ensembles are read from data/behavior
    ds_b = dataclasses.replace(ds, meta={"behavior": {"policies_sha256": sha}})
    t = _train("morvs_p", ds_b, rtg, tmp_path / "b", steps=3, state_norm="behavior",
               reward_norm="scale")
    pol = load_policy(tmp_path / "b")
    ens = load_ensemble(ds.env_id, root=root)
    mean = ens.obs_mean.mean(axis=0)
    std = np.sqrt((ens.obs_var + ens.obs_mean**2).mean(axis=0) - mean**2)
    np.testing.assert_allclose(pol.norm.state_mean.numpy(), mean, rtol=1e-6)
    np.testing.assert_allclose(pol.norm.state_std.numpy(), std, rtol=1e-5)
    assert not np.allclose(mean, ds.observations.mean(axis=0), atol=0.1)
    # raw / 1000: a raw return target G becomes G / 1000, the training RTG sums r / 1000
    np.testing.assert_allclose(pol.norm.reward_min.numpy(), 0)
    np.testing.assert_allclose(pol.norm.reward_max.numpy(), REWARD_SCALE)
    G = torch.tensor([[300.0, 2000.0]])
    torch.testing.assert_close(pol.norm.target(G), G / REWARD_SCALE)
    s0 = int(ds.starts[0])
    np.testing.assert_allclose(t.data.rtg[s0].numpy(), ds.returns[0] / REWARD_SCALE, rtol=1e-5)
    # the training states were normalised with the same statistics the artifact records
    np.testing.assert_allclose(t.data.obs[0].numpy(),
                               np.clip((ds.observations[0] - mean) / std, -10, 10), rtol=1e-4,
                               atol=1e-5)
    # defaults: the data's statistics and per-objective min-max, as before
    d = _train("morvs_p", ds, rtg, tmp_path / "d", steps=3)
    np.testing.assert_allclose(d.norm.state_mean.numpy(), ds.observations.mean(axis=0),
                               rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(d.norm.reward_min.numpy(), ds.raw_rewards.min(axis=0), rtol=1e-6)
    # a dataset collected by another ensemble is refused, naming the choice
    other = dataclasses.replace(ds, meta={"behavior": {"policies_sha256": "0" * 64}})
    with pytest.raises(ValueError, match="state_norm=behavior: dataset MO-Hopper-v2 was "
                                         "collected by another behaviour ensemble"):
        _train("bc_p", other, rtg, tmp_path / "o", steps=1, state_norm="behavior")


@pytest.mark.parametrize("method", ALL)
def test_training_reduces_loss_and_the_artifact_round_trips(method, ds, rtg, tmp_path):
    out = tmp_path / method
    t = _train(method, ds, rtg, out, steps=120)
    log = _log(out)
    assert [int(r["step"]) for r in log][-1] == 120
    first, last = float(log[0]["loss"]), float(log[-1]["loss"])
    assert np.isfinite(last) and last < first, (first, last)

    B = 7
    pol = load_policy(out)
    assert (pol.env_id, pol.method, pol.n_obj) == (ds.env_id, method, 2)
    pol2 = load_policy(out)
    prefs = ds.preferences[:B]
    targets = rtg.predict(prefs)
    acts = []
    for p in (pol, pol2):
        p.reset(prefs, targets)
        seq = []
        for k in range(4):
            seq.append(p.act(ds.observations[k * B:(k + 1) * B],
                             ds.raw_rewards[k * B:(k + 1) * B] if k else np.zeros((B, 2))))
        acts.append(np.stack(seq))
    assert acts[0].shape == (4, B, ds.act_dim) and acts[0].dtype == np.float32
    np.testing.assert_array_equal(acts[0], acts[1])
    low, high = t.norm.act_low.numpy(), t.norm.act_high.numpy()
    assert (acts[0] >= low - 1e-6).all() and (acts[0] <= high + 1e-6).all()


def _first_actions(pol, prefs, targets, obs):
    pol.reset(prefs, targets)
    return pol.act(obs, np.zeros_like(prefs))


def _same_weighted_target(pol, w_old, G_old, w_new):
    """Raw targets for ``w_new`` whose w-weighted normalised RTG equals that of
    (``w_old``, ``G_old``): then only a direct w input can tell them apart."""
    n = pol.norm
    g_old = n.target(torch.as_tensor(G_old, dtype=torch.float32)).numpy()
    g_new = w_old * g_old / w_new
    return g_new * n.reward_range.numpy() + n.horizon * n.reward_min.numpy()


@pytest.mark.parametrize("method", ALL)
def test_p_variants_use_w_and_unconditioned_ones_do_not_see_it(method, ds, rtg, tmp_path):
    out = tmp_path / method
    _train(method, ds, rtg, out, steps=30)
    pol = load_policy(out)
    B = 5
    obs = ds.observations[:B]
    w1 = np.tile([[0.2, 0.8]], (B, 1))
    w2 = np.tile([[0.7, 0.3]], (B, 1))
    G1 = rtg.predict(w1)
    G2 = _same_weighted_target(pol, w1, G1, w2)
    a1 = _first_actions(pol, w1, G1, obs)
    a2 = _first_actions(pol, w2, G2, obs)
    if get_method(method).fixed["use_pref"]:
        assert np.abs(a1 - a2).max() > 1e-4
    else:
        np.testing.assert_allclose(a1, a2, atol=1e-5)


@pytest.mark.parametrize("method", ["modt_p", "modt", "morvs_p", "morvs"])
def test_return_conditioned_methods_use_the_target(method, ds, rtg, tmp_path):
    out = tmp_path / method
    _train(method, ds, rtg, out, steps=30)
    pol = load_policy(out)
    B = 5
    w = np.tile([[0.5, 0.5]], (B, 1))
    a1 = _first_actions(pol, w, rtg.predict(w), ds.observations[:B])
    a2 = _first_actions(pol, w, 3 * rtg.predict(w), ds.observations[:B])
    assert np.abs(a1 - a2).max() > 1e-4


def test_target_is_decremented_by_the_normalised_reward(ds, rtg, tmp_path):
    out = tmp_path / "morvs_p"
    _train("morvs_p", ds, rtg, out, steps=5)
    pol = load_policy(out)
    w = ds.preferences[:3]
    G = rtg.predict(w)
    pol.reset(w, G)
    g0 = pol.g.clone()
    pol.act(ds.observations[:3], np.zeros((3, 2)))
    r = ds.raw_rewards[:3]
    pol.act(ds.observations[3:6], r)
    expected = g0 - pol.norm.reward(torch.as_tensor(r, dtype=torch.float32))
    torch.testing.assert_close(pol.g, expected)


def test_trained_bc_p_imitates_the_expert_better_than_untrained(tmp_path):
    from peda.methods.data import env_action_bounds
    from peda.rtg import RTGRegressor

    train = synthetic_dataset(n_traj=40, T=40, seed=1)
    test = synthetic_dataset(n_traj=6, T=30, seed=2)
    rtg = RTGRegressor.fit(train.preferences, train.returns, train.env_id)
    _, high = env_action_bounds(train.env_id)

    def imitation_error(out):
        pol = load_policy(out)
        errs = []
        for i in range(test.n_traj):
            tr = test.trajectory(i)
            w = tr["preference"][None]
            pol.reset(w, rtg.predict(w))
            last = np.zeros((1, 2))
            for t in range(tr["length"]):
                a = pol.act(tr["observations"][t:t + 1], last)
                errs.append(((a - tr["actions"][t]) / high) ** 2)
                last = tr["raw_rewards"][t:t + 1]
        return float(np.mean(errs))

    _train("bc_p", train, rtg, tmp_path / "untrained", steps=1)
    _train("bc_p", train, rtg, tmp_path / "trained", steps=600)
    e0, e1 = imitation_error(tmp_path / "untrained"), imitation_error(tmp_path / "trained")
    assert e1 < 0.5 * e0, (e0, e1)


def test_policy_rejects_bad_shapes_and_act_before_reset(ds, rtg, tmp_path):
    _train("bc", ds, rtg, tmp_path / "bc", steps=2)
    pol = load_policy(tmp_path / "bc")
    with pytest.raises(RuntimeError, match="reset"):
        pol.act(ds.observations[:2], np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"prefs must have shape \(B, 2\)"):
        pol.reset(np.ones((2, 3)) / 3, np.zeros((2, 3)))
    pol.reset(ds.preferences[:2], np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"obs must have shape \(2, 11\)"):
        pol.act(np.zeros((3, 11)), np.zeros((3, 2)))


def test_load_policy_detects_tampered_weights(ds, rtg, tmp_path):
    _train("morvs", ds, rtg, tmp_path / "m", steps=2)
    w = tmp_path / "m" / "model.safetensors"
    blob = bytearray(w.read_bytes())
    blob[-1] ^= 0xFF
    w.write_bytes(bytes(blob))
    with pytest.raises(ValueError, match="sha256"):
        load_policy(tmp_path / "m")
    with pytest.raises(FileNotFoundError):
        load_policy(tmp_path / "nowhere")


def test_three_objective_environment(tmp_path):
    from peda.rtg import RTGRegressor

    ds3 = synthetic_dataset("MO-Hopper-v3", n_traj=6, T=20, seed=3)
    rtg3 = RTGRegressor.fit(ds3.preferences, ds3.returns, ds3.env_id)
    for m in ("modt_p", "morvs_p", "cql_p"):
        _train(m, ds3, rtg3, tmp_path / m, steps=5)
        pol = load_policy(tmp_path / m)
        pol.reset(ds3.preferences[:4], rtg3.predict(ds3.preferences[:4]))
        assert pol.act(ds3.observations[:4], np.zeros((4, 3))).shape == (4, ds3.act_dim)


def docs_example_method() -> str:
    """The module of docs/tutorials/add-method.md, as a user would save it."""
    from pathlib import Path

    text = (Path(__file__).resolve().parents[1] / "docs/tutorials/add-method.md").read_text()
    section = text[text.index("## 1. The module"):]
    return section.split("```python\n", 1)[1].split("```", 1)[0]


def test_a_new_module_in_the_package_is_discovered_and_trainable(ds, rtg, tmp_path):
    import sys

    import peda.methods as pkg
    from peda.methods import registry
    from peda.train import Trainer

    extra = tmp_path / "extra_methods"
    extra.mkdir()
    (extra / "linear_example.py").write_text(docs_example_method())
    pkg.__path__.append(str(extra))  # as if the file were dropped into src/peda/methods/
    try:
        registry.discover(refresh=True)
        assert get_method("linear_p").display == "Linear(P)"
        t = Trainer("linear_p", ds, rtg, 0, tmp_path / "lin", ["log_every=10", "scale=2"],
                    progress=False)
        t.run()
        log = _log(tmp_path / "lin")
        assert float(log[-1]["loss"]) < float(log[0]["loss"])
        pol = load_policy(tmp_path / "lin")
        assert pol.cfg.scale == 2.0     # the policy reads the method's own config fields
        pol.reset(ds.preferences[:3], rtg.predict(ds.preferences[:3]))
        assert pol.act(ds.observations[:3], np.zeros((3, 2))).shape == (3, ds.act_dim)
    finally:
        pkg.__path__.remove(str(extra))
        registry.METHODS.pop("linear_p", None)
        sys.modules.pop("peda.methods.linear_example", None)


def test_fused_adamw_equals_torch_optim_fused_adamw_bitwise():
    from peda.methods.optim import FusedAdamW, make_adamw

    torch.manual_seed(0)
    a = torch.nn.Sequential(torch.nn.Linear(5, 8), torch.nn.ReLU(), torch.nn.Linear(8, 2))
    b = torch.nn.Sequential(torch.nn.Linear(5, 8), torch.nn.ReLU(), torch.nn.Linear(8, 2))
    b.load_state_dict(a.state_dict())
    ours = FusedAdamW(a.parameters(), 1e-2, 1e-3)
    ref = torch.optim.AdamW(b.parameters(), lr=1e-2, weight_decay=1e-3, fused=True)
    x, y = torch.randn(16, 5), torch.randn(16, 2)
    for k in range(5):
        ours.lr = 1e-2 * (k + 1) / 5
        for g in ref.param_groups:
            g["lr"] = ours.lr
        for net, opt in ((a, ours), (b, ref)):
            opt.zero_grad()
            ((net(x) - y) ** 2).mean().backward()
            opt.step()
    for p, q in zip(a.parameters(), b.parameters()):
        assert torch.equal(p, q)
    assert make_adamw(a.parameters(), 1e-3, 0.0, "cpu")[1] == "fused"


def test_dt_training_forward_equals_every_token_through_every_block():
    """The last block computes the state tokens' outputs only (``queries``); the actions and
    the gradients are those of running every token through every block."""
    from peda.methods.dt import DecisionTransformer, DTConfig

    def reference(net, g, s, a, t):
        x = net.embed(g, s, a, t)
        for blk in net.blocks:
            x = blk(x)
        B, L = t.shape
        return net.head(net.ln_f(x).reshape(B, L, 3, -1)[:, :, 1])

    torch.manual_seed(0)
    cfg = DTConfig(hidden=32, n_inner=64, n_layer=3, n_head=2, dropout=0.0)
    net = DecisionTransformer(cfg, 11, 3, 2)
    B, n = 5, 6
    g, s, a = torch.randn(B, n, 4), torch.randn(B, n, 13), torch.randn(B, n, 5)
    t = torch.randint(0, 500, (B, n))
    grads = []
    for f in (net.forward, lambda *x: reference(net, *x)):
        net.zero_grad()
        out = f(g, s, a, t)
        (out ** 2).sum().backward()
        grads.append((out.detach(), [p.grad.clone() for p in net.parameters()]))
    (fast, fast_g), (ref, ref_g) = grads
    assert fast.shape == (B, n, 3)
    torch.testing.assert_close(fast, ref, rtol=1e-6, atol=1e-6)
    for x, y in zip(fast_g, ref_g):
        torch.testing.assert_close(x, y, rtol=1e-5, atol=1e-6)
    # Causal: a later step's tokens do not move an earlier step's action.
    g2 = g.clone()
    g2[:, -1] += 10.0
    torch.testing.assert_close(net(g2, s, a, t)[:, :-1], fast[:, :-1])


def test_dt_forward_last_equals_the_full_forward_at_the_last_step():
    from peda.methods.dt import DecisionTransformer, DTConfig

    torch.manual_seed(0)
    cfg = DTConfig(hidden=32, n_inner=64, n_layer=3, dropout=0.0)
    net = DecisionTransformer(cfg, 11, 3, 2).eval()
    B, n = 4, 7
    g, s, a = torch.randn(B, n, 4), torch.randn(B, n, 13), torch.randn(B, n, 5)
    t = torch.randint(0, 500, (B, n))
    with torch.inference_mode():
        full = net(g, s, a, t)[:, -1]
        last = net.forward_last(g, s, a, t)
        a2 = a.clone()
        a2[:, -1] = 100.0  # the current action token is invisible to the state token
        torch.testing.assert_close(net.forward_last(g, s, a2, t), last)
    torch.testing.assert_close(last, full, rtol=1e-5, atol=1e-6)


def test_bf16_inference_is_close_to_float32(ds, rtg, tmp_path):
    _train("modt_p", ds, rtg, tmp_path / "m", steps=5)
    pol = load_policy(tmp_path / "m")
    w = ds.preferences[:6]
    a32 = _first_actions(pol, w, rtg.predict(w), ds.observations[:6])
    pol.bf16 = True
    a16 = _first_actions(pol, w, rtg.predict(w), ds.observations[:6])
    assert not np.array_equal(a32, a16) and np.abs(a32 - a16).max() < 0.1 * 4


def test_modt_recipe_fields_change_what_they_say_and_default_to_the_old_weights(ds):
    """``init``, ``timestep_std`` and ``rtg_scale`` (docs/methods.md "Budgets"): the GPT-2
    initialisation's stds, the timestep embedding's std, the return condition divided; the
    defaults draw exactly the weights the model had before the fields existed."""
    from peda.methods.dt import DecisionTransformer, DTConfig, tokens

    base = dict(hidden=64, n_inner=256, n_layer=3, dropout=0.0)
    torch.manual_seed(0)
    old = DecisionTransformer(DTConfig(**base), 11, 3, 2)
    torch.manual_seed(0)
    same = DecisionTransformer(DTConfig(**base, init="torch", timestep_std=1.0), 11, 3, 2)
    for (k, x), (_, y) in zip(old.state_dict().items(), same.state_dict().items()):
        assert torch.equal(x, y), k
    assert 0.9 < old.embed_t.weight.std().item() < 1.1   # PyTorch's N(0, 1)

    torch.manual_seed(0)
    net = DecisionTransformer(DTConfig(**base, init="gpt2", timestep_std=0.02), 11, 3, 2)
    assert abs(net.embed_t.weight.std().item() - 0.02) < 0.002
    resid = 0.02 / np.sqrt(2 * 3)
    for blk in net.blocks:
        assert abs(blk.attn.qkv.weight.std().item() - 0.02) < 0.002
        assert abs(blk.mlp[0].weight.std().item() - 0.02) < 0.002
        assert abs(blk.attn.proj.weight.std().item() - resid) < 0.1 * resid
        assert abs(blk.mlp[2].weight.std().item() - resid) < 0.1 * resid
        assert all((m.bias == 0).all() for m in blk.modules() if isinstance(m, torch.nn.Linear))
    # The embeddings and the head keep PyTorch's default, as in the authors' code.
    assert (net.embed_s.bias != 0).any() and (net.head[0].bias != 0).any()

    s, a = torch.randn(4, 5, 11), torch.randn(4, 5, 3)
    g, w = torch.rand(4, 5, 2) * 300, torch.full((4, 5, 2), 0.5)
    g1, _, _ = tokens(s, a, g, w, True)
    g500, _, _ = tokens(s, a, g, w, True, rtg_scale=500.0)
    torch.testing.assert_close(g500[..., :2], g1[..., :2] / 500)
    torch.testing.assert_close(g500[..., 2:], w)           # the appended w is not scaled

    spec = get_method("modt_p")
    for bad, msg in (("init=xavier", "config init must be one of torch, gpt2"),
                     ("timestep_std=0", "config timestep_std must be > 0"),
                     ("rtg_scale=-1", "config rtg_scale must be > 0")):
        with pytest.raises(ValueError, match=msg):
            spec.make_config([bad])
    # An artifact written before the fields existed reads as the recipe it was trained with.
    cfg = spec.make_config()
    legacy = {k: v for k, v in cfg.to_dict().items()
              if k not in ("init", "timestep_std", "rtg_scale")}
    back = DTConfig.from_dict(legacy)
    assert (back.init, back.timestep_std, back.rtg_scale) == ("torch", 1.0, 1.0)


def test_modt_rtg_scale_reaches_acting(ds, rtg, tmp_path):
    """Acting divides the decremented target by ``rtg_scale`` as training did: a policy with
    ``rtg_scale`` s acts on target G as the same weights with scale 1 act on G / s."""
    from peda.methods import load_policy

    _train("modt_p", ds, rtg, tmp_path / "a", 20, rtg_scale=500)
    pol = load_policy(tmp_path / "a")
    assert pol.cfg.rtg_scale == 500.0
    w, G = np.array([[0.3, 0.7]]), np.array([[400.0, 300.0]])
    obs, zero = ds.observations[:1], np.zeros((1, 2))
    pol.reset(w, G)
    a_scaled = pol.act(obs, zero)
    pol.cfg.rtg_scale = 1.0
    pol.reset(w, G)
    pol.g = pol.g / 500.0
    unscaled = pol.act(obs, zero)
    np.testing.assert_allclose(unscaled, a_scaled, rtol=1e-5, atol=1e-6)
    pol.reset(w, G)                      # and the scale matters: G itself acts otherwise
    assert np.abs(pol.act(obs, zero) - a_scaled).max() > 1e-4


def test_modt_rtg_average_divides_the_condition_by_the_steps_left(ds, rtg, tmp_path):
    """``rtg_average``: training feeds ``w * g_t / (T_max - t)`` for every token of a window,
    and acting feeds the decremented target over the steps left at each step, so the token
    of step 0 is ``w * g / 500`` and that of step 1 ``w * g' / 499``."""
    from peda.methods import load_policy
    from peda.methods.data import Normaliser, TrainData, env_action_bounds
    from peda.methods.dt import DTConfig, DTLearner

    low, high = env_action_bounds(ds.env_id)
    data = TrainData(ds, Normaliser.from_dataset(ds, low, high))
    horizon = data.norm.horizon
    cfg = DTConfig(hidden=16, n_inner=32, n_layer=1, context=5, eval_context=5,
                   rtg_average=True)
    avg = DTLearner(cfg, data, torch.device("cpu")).sample(torch.Generator().manual_seed(3))
    cfg.rtg_average = False
    total = DTLearner(cfg, data, torch.device("cpu")).sample(torch.Generator().manual_seed(3))
    left = (horizon - avg["t"]).to(torch.float32)[..., None]
    torch.testing.assert_close(avg["g"][..., :2] * left, total["g"][..., :2])
    torch.testing.assert_close(avg["s"], total["s"])
    assert (avg["t"] > 0).any()          # windows past the first step: the divisor varies

    _train("modt_p", ds, rtg, tmp_path / "a", 20, rtg_average=True)
    pol = load_policy(tmp_path / "a")
    assert pol.cfg.rtg_average is True
    w, G = np.array([[0.3, 0.7]]), np.array([[400.0, 300.0]])
    pol.reset(w, G)
    g0 = pol.g.clone()
    pol.act(ds.observations[:1], np.zeros((1, 2)))
    pol.act(ds.observations[1:2], ds.raw_rewards[:1])
    wt = torch.as_tensor(w, dtype=torch.float32)
    torch.testing.assert_close(pol.G[:, -2, :2], wt * g0 / horizon)
    torch.testing.assert_close(pol.G[:, -1, :2], wt * pol.g / (horizon - 1))
    assert not torch.allclose(pol.g, g0)


def test_cql_backup_entropy_switch_removes_the_entropy_term_from_the_target(ds, rtg):
    """``backup_entropy=false`` backs up ``min Q_target(s', a')`` alone (the CQL authors'
    default); on: minus ``alpha log pi(a'|s')``. Checked on the Bellman error of one update."""
    from peda.methods.cql import CQLConfig, CQLLearner
    from peda.methods.data import Normaliser, TrainData, env_action_bounds

    low, high = env_action_bounds(ds.env_id)
    data = TrainData(ds, Normaliser.from_dataset(ds, low, high))
    losses = {}
    for on in (True, False):
        torch.manual_seed(0)
        cfg = CQLConfig(hidden=32, n_layer=2, batch_size=32, n_action_samples=2,
                        backup_entropy=on, cql_alpha=0.0, init_log_alpha=2.0)
        learner = CQLLearner(cfg, data, torch.device("cpu"))
        batch = learner.sample(torch.Generator().manual_seed(1))
        torch.manual_seed(2)
        losses[on] = float(learner.update(batch)["bellman"])
    # alpha = e^2 and log pi of a fresh tanh-Gaussian are large: the targets differ a lot.
    assert abs(losses[True] - losses[False]) > 1.0
    assert get_method("cql_p").make_config().backup_entropy is True


def test_cql_warm_start_without_its_entropy_term_clones_whatever_the_temperature(ds, rtg):
    """``bc_entropy=false``: the warm start minimises the data actions' negative
    log-likelihood alone, so the actor it trains does not depend on the temperature; with
    the term (the default, as the CQL authors' warm start) it does."""
    from peda.methods.cql import CQLConfig, CQLLearner
    from peda.methods.data import Normaliser, TrainData, env_action_bounds

    low, high = env_action_bounds(ds.env_id)
    data = TrainData(ds, Normaliser.from_dataset(ds, low, high))

    def actor_after_warm_start(bc_entropy, init_log_alpha):
        torch.manual_seed(0)
        cfg = CQLConfig(hidden=32, n_layer=2, batch_size=32, n_action_samples=2, bc_steps=5,
                        backup_entropy=False, bc_entropy=bc_entropy,
                        init_log_alpha=init_log_alpha)
        learner = CQLLearner(cfg, data, torch.device("cpu"))
        learner.build_optimizers()
        gen = torch.Generator().manual_seed(1)
        for _ in range(5):
            learner.update(learner.sample(gen))
        return torch.cat([p.detach().flatten() for p in learner.nets["actor"].parameters()])

    assert torch.equal(actor_after_warm_start(False, 0.0), actor_after_warm_start(False, -5.0))
    assert not torch.allclose(actor_after_warm_start(True, 0.0), actor_after_warm_start(True, -5.0))
    assert get_method("cql_p").make_config().bc_entropy is True


def test_cosine_schedule_decays_from_the_end_of_the_warm_up_to_zero():
    from peda.errors import ConfigKeyError
    from peda.methods.base import lr_factor

    cos = get_method("modt_p").make_config({"steps": 110, "warmup_steps": 10,
                                             "lr_schedule": "cosine"})
    const = get_method("modt_p").make_config({"steps": 110, "warmup_steps": 10})
    assert const.lr_schedule == "constant"
    f = [lr_factor(t, cos) for t in range(110)]
    assert f[:10] == [lr_factor(t, const) for t in range(10)]        # the same warm-up
    assert f[10] == 1.0 and abs(f[60] - 0.5) < 1e-12 and f[109] < 1e-3
    assert all(a >= b for a, b in zip(f[10:], f[11:]))
    assert [lr_factor(t, const) for t in range(10, 110)] == [1.0] * 100
    with pytest.raises(ConfigKeyError, match="lr_schedule"):
        get_method("bc_p").make_config({"lr_schedule": "linear"})


def test_the_optimiser_follows_the_cosine_schedule(ds, rtg, tmp_path):
    """The trainer's log records each window's mean learning rate: the schedule's."""
    from peda.methods.base import lr_factor

    t = _train("bc_p", ds, rtg, tmp_path / "m", 20, lr_schedule="cosine", warmup_steps=4)
    logged = [float(r["lr"]) for r in _log(tmp_path / "m")]
    expected = [np.mean([t.cfg.lr * lr_factor(s, t.cfg) for s in range(a, a + 10)])
                for a in (0, 10)]
    np.testing.assert_allclose(logged, expected, rtol=1e-5)
